//! The FMU's inputs, outputs and calculated parameters (docs/fmu.md), SI units.

use serde::{Deserialize, Serialize};

/// The FMU's continuous inputs. `Default`: zero torques and speeds, the
/// baseline oil temperature 50 degC (`params::DEFAULT_OIL_TEMPERATURE`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// Torque applied to the pinion (driving) \[N m\]; with the speed-held
    /// drive the feed-forward part of the pinion torque
    /// (`dynamics::drive`, D1).
    pub t1: f64,
    /// Torque applied to the gear (load) \[N m\].
    pub t2: f64,
    /// Reference speed of the speed-held drive [rad/s]
    /// (`dynamics::drive`, D1; unused in torque mode).
    #[serde(default)]
    pub reference_speed: f64,
    /// Angle \[rad\] and speed \[rad/s\] of the flange at the far end of the
    /// gear's shaft (`dynamics::flange`; unused in torque load mode).
    #[serde(default)]
    pub flange_angle: f64,
    #[serde(default)]
    pub flange_speed: f64,
    /// Oil temperature \[K\]: its value at initialization selects the
    /// lubricant data the tables are built with (as T1 sets the nominal
    /// torque); during the run the EHL map follows it.
    pub oil_temperature: f64,
}

impl Inputs {
    /// Every input 0: the time derivatives of inputs held constant.
    pub const fn zero() -> Inputs {
        Inputs {
            t1: 0.0,
            t2: 0.0,
            reference_speed: 0.0,
            flange_angle: 0.0,
            flange_speed: 0.0,
            oil_temperature: 0.0,
        }
    }

    /// The inputs `dt` \[s\] later when they change at the rates `rate`
    /// (their first time derivatives): u + u' dt.
    pub fn advanced(&self, rate: &Inputs, dt: f64) -> Inputs {
        Inputs {
            t1: self.t1 + rate.t1 * dt,
            t2: self.t2 + rate.t2 * dt,
            reference_speed: self.reference_speed + rate.reference_speed * dt,
            flange_angle: self.flange_angle + rate.flange_angle * dt,
            flange_speed: self.flange_speed + rate.flange_speed * dt,
            oil_temperature: self.oil_temperature + rate.oil_temperature * dt,
        }
    }

    /// Are all six values 0?
    pub fn is_zero(&self) -> bool {
        *self == Inputs::zero()
    }
}

impl Default for Inputs {
    fn default() -> Self {
        Inputs {
            t1: 0.0,
            t2: 0.0,
            reference_speed: 0.0,
            flange_angle: 0.0,
            flange_speed: 0.0,
            oil_temperature: super::params::DEFAULT_OIL_TEMPERATURE,
        }
    }
}

/// The FMU's outputs (docs/fmu.md "Outputs"), SI units.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    pub omega1: f64,
    pub omega2: f64,
    pub theta1: f64,
    pub theta2: f64,
    pub dte: f64,
    pub mesh_deflection: f64,
    pub mesh_force: f64,
    pub mesh_stiffness: f64,
    pub ste: f64,
    pub mesh_damping: f64,
    pub zeta: f64,
    pub roll_angle: f64,
    pub tooth_pairs: i32,
    pub contact_state: i32,
    pub friction_force: f64,
    pub mesh_power_loss: f64,
    /// Central film thickness of the most loaded pair \[m\].
    pub central_film: f64,
    /// Largest effective viscosity over the pairs in contact \[Pa s\].
    pub max_effective_viscosity: f64,
    /// Torque applied to the pinion [N m]: T1 (torque mode) or T_p of the
    /// speed-held drive (`dynamics::drive`, D1).
    pub drive_torque: f64,
    /// Torque of the load on the gear [N m]: T2, or the shaft torque
    /// k_s psi_s + c_s (w2 - w_f) (`dynamics::flange`).
    pub load_torque: f64,
    /// Work of the pinion torque (driveTorque) since the start \[J\].
    pub drive_work: f64,
    /// Work of the load torque (loadTorque) on the gear since the start \[J\].
    pub load_work: f64,
    /// Energy dissipated in the mesh since the start, the integral of
    /// meshPowerLoss \[J\].
    pub mesh_loss_energy: f64,
    /// Absolute rotation angles of pinion and gear since the start \[rad\].
    pub phi1: f64,
    pub phi2: f64,
    /// Angular accelerations of pinion and gear [rad/s^2].
    pub angular_acceleration1: f64,
    pub angular_acceleration2: f64,
    /// Largest |mesh force| since the start, over every substep \[N\].
    pub peak_mesh_force: f64,
    /// 1 if the last step was overloaded (`cosim` module docs), else 0.
    pub overload: i32,
    /// Overload episodes since the start.
    pub overload_count: i32,
    /// Loaded transmission error \[m\]: the dynamic transmission error
    /// with the backlash offset removed, dte - b (`dynamics` module docs,
    /// "Transmission error").
    #[serde(default)]
    pub loaded_transmission_error: f64,
    /// Film parameter lambda = central film / composite roughness at the
    /// most loaded pair [-] (1000 for smooth flanks; `mesh::mixed`).
    #[serde(default)]
    pub film_parameter: f64,
    /// Share of the mesh normal force the asperities carry [-].
    #[serde(default)]
    pub asperity_load_share: f64,
    /// Mesh friction force over mesh normal force, sum abs(F_sn) / sum W_n [-].
    #[serde(default)]
    pub friction_coefficient: f64,
}

impl Outputs {
    /// Every real output with -0 replaced by +0 (x + 0 is +0 for x = -0 in
    /// IEEE 754 round-to-nearest and x otherwise): a sum of zero terms with
    /// a minus sign, e.g. meshPowerLoss = -(w1 0 + w2 0), must not show as
    /// "-0" in a host's result file.
    pub fn without_negative_zero(mut self) -> Outputs {
        for x in self.reals_mut() {
            *x += 0.0;
        }
        self
    }

    /// Every real output NaN, the integers 0: the base of a set of output
    /// derivatives of which only some are defined.
    pub fn undefined() -> Outputs {
        let mut o = Outputs::default();
        for x in o.reals_mut() {
            *x = f64::NAN;
        }
        o
    }

    /// Every real output (add a new real output here).
    fn reals_mut(&mut self) -> impl Iterator<Item = &mut f64> {
        [
            &mut self.omega1,
            &mut self.omega2,
            &mut self.theta1,
            &mut self.theta2,
            &mut self.dte,
            &mut self.mesh_deflection,
            &mut self.mesh_force,
            &mut self.mesh_stiffness,
            &mut self.ste,
            &mut self.mesh_damping,
            &mut self.zeta,
            &mut self.roll_angle,
            &mut self.friction_force,
            &mut self.mesh_power_loss,
            &mut self.central_film,
            &mut self.max_effective_viscosity,
            &mut self.drive_torque,
            &mut self.load_torque,
            &mut self.drive_work,
            &mut self.load_work,
            &mut self.mesh_loss_energy,
            &mut self.phi1,
            &mut self.phi2,
            &mut self.angular_acceleration1,
            &mut self.angular_acceleration2,
            &mut self.loaded_transmission_error,
            &mut self.peak_mesh_force,
            &mut self.film_parameter,
            &mut self.asperity_load_share,
            &mut self.friction_coefficient,
        ]
        .into_iter()
    }
}

/// Calculated parameters (docs/fmu.md), known after initialization.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CalculatedParameters {
    pub contact_ratio: f64,
    pub base_pitch: f64,
    pub backlash: f64,
    pub pitch_hertz_pressure: f64,
    pub mean_mesh_stiffness: f64,
    pub equivalent_mass: f64,
    pub natural_frequency: f64,
    pub zeta_mean: f64,
    pub zeta_max: f64,
    pub zeta_min: f64,
    /// Polar inertias in use [kg m^2]: J1, J2 as set, or derived from the
    /// geometry when 0 (`ModelParameters::inertias`).
    pub inertia1: f64,
    pub inertia2: f64,
    /// Speed-held drive constants k_d [N m/rad], c_d [N m s/rad]
    /// (`dynamics::drive`, D5).
    pub drive_stiffness: f64,
    pub drive_damping: f64,
    /// Largest communication step at which the explicit coupling of the
    /// shaft (loadMode 1) stays stable, 2 c_s / k_s \[s\]
    /// (`dynamics::flange`, "Communication step").
    pub stable_communication_step: f64,
    /// The gear dimensions in use (given, or derived from the basic rack).
    pub geometry: GeometryInUse,
}

/// The dimensions of the pair in use (docs/fmu.md, "A user's own pair";
/// `gear::basic_rack` B1-B8, `gear::geometry` G2, G6, G8), SI units; index
/// 1 pinion, 2 gear.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct GeometryInUse {
    /// Reference diameters d = z m \[m\].
    pub reference_diameter1: f64,
    pub reference_diameter2: f64,
    /// Base diameters d_b \[m\].
    pub base_diameter1: f64,
    pub base_diameter2: f64,
    /// Tip diameters d_a \[m\].
    pub tip_diameter1: f64,
    pub tip_diameter2: f64,
    /// Root diameters d_f \[m\].
    pub root_diameter1: f64,
    pub root_diameter2: f64,
    /// Circular tooth thicknesses at the reference circle \[m\].
    pub tooth_thickness1: f64,
    pub tooth_thickness2: f64,
    /// Centre distance \[m\].
    pub center_distance: f64,
    /// Working (operating) pressure angle alpha_w \[rad\].
    pub working_pressure_angle: f64,
    /// Tip alteration k m \[m\] (<= 0: the tip shortening of derived tips).
    pub tip_alteration: f64,
    /// Tooth thicknesses at the tip circle s_a \[m\].
    pub tip_thickness1: f64,
    pub tip_thickness2: f64,
    /// Form diameters d_Ff: where the generated involute starts \[m\].
    pub form_diameter1: f64,
    pub form_diameter2: f64,
    /// Numbers of teeth spanned k and span measurements W_k \[m\].
    pub span_teeth1: f64,
    pub span_teeth2: f64,
    pub span_measurement1: f64,
    pub span_measurement2: f64,
}
