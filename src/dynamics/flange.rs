//! The gear's shaft to the next flange (`LoadMode::Shaft`), for chains of
//! FMUs such as a two-stage gearbox (examples/two_stage_gearbox.py).
//!
//! # Equations
//!
//! The gear (2) drives, through a torsional shaft of stiffness k_s
//! [N m/rad] and damping c_s [N m s/rad], a flange of another FMU (e.g. the
//! next stage's pinion) whose angle phi_f \[rad\] and speed w_f \[rad/s\]
//! arrive as the inputs flangeAngle and flangeSpeed at each communication
//! point t_c. The load torque on the gear is
//!
//!   T_L = k_s psi_s + c_s (w2 - w_f),                                    (F1)
//!
//! with the shaft twist psi_s \[rad\] a state:
//!
//!   psi_s' = w2 - w_f,   psi_s(t_c) = phi2(t_c) - phi_f(t_c) + psi_0.    (F2)
//!
//! Within a communication step this is a first-order hold of the far end
//! (phi_f(t) = phi_f(t_c) + w_f (t - t_c)); at every communication point the
//! twist is re-based on the angles the two FMUs report, so the co-simulation
//! error of the hold never accumulates in the twist. psi_0 = T2 / k_s with
//! T2 the value of the input T2 at initialization: the shaft starts twisted
//! to carry the torque the user announces (both angles start at 0). The
//! torque T_L is the output loadTorque, the next FMU's driving torque (T1).
//! The energy balance counts T_L as the load torque (W_in gets -T_L w2).
//!
//! # Communication step
//!
//! The shaft and the inertias at its ends form a torsional mode that the
//! host couples explicitly: this FMU holds the far end's speed over a step
//! (F2, the angle follows it linearly), and the next FMU holds the torque
//! T_L it received at the step's start. At the shaft mode's frequencies
//! both pairs turn as rigid bodies: J_a this pair's inertia at the gear,
//! J2 + J1 (z2/z1)^2, and J_b the far end's, reflected to the flange. A
//! torque held over h acts on average h/2 late, T(t - h/2) ~ T - (h/2) T'
//! with T' = k_s (w2 - w_f): on the far end alone, a damper of -k_s h/2,
//! whose share in the relative motion of the mode is J_a / (J_a + J_b).
//! The held speed of (F2) costs only O(h^2). The mode stays stable while
//! the shaft's damper outweighs it, c_s > (k_s h/2) J_a/(J_a + J_b):
//!
//!   h < h_s = (2 c_s / k_s) (1 + J_b / J_a),                              (F3)
//!
//! independent of the mode's frequency. For the FMU's parameter
//! `stableCommunicationStep` the far end is unknown, so it reports the
//! bound for J_b -> 0, 2 c_s / k_s, below (F3) for any far end. Checked against the spectral radius of the exact one-step map of
//! the coupled linear two-mass model (rigid pairs, Jacobi exchange as
//! libcosim and a plain fmpy loop do it; scripts/coupling_stability.py): at J_b/J_a = 0.1 / 0.5 / 1 the
//! largest stable step is 1.10 / 1.50 / 2.00 x 2 c_s/k_s at zeta_a =
//! c_s / (2 sqrt(k_s J_a)) = 0.005 ((F3): 1.1 / 1.5 / 2), 1.09 / 1.47 /
//! 1.94 at 0.05 and 1.07 / 1.41 / 1.80 at 0.1 (the O((w h)^2) terms); (F3)
//! overestimates at a heavy far end (8.1 instead of 11 at J_b/J_a = 10,
//! zeta_a = 0.05). 2 c_s / k_s itself is stable for J_b >= 0.1 J_a and
//! zeta_a <= 0.1. Outside that, a light far end with a heavily damped shaft,
//! the explicitly held damper torque limits the step as well, h < ~2 J_b /
//! c_s. Without shaft damping the explicit coupling is unstable at every
//! step (the held torque feeds energy into the mode each cycle): c_s > 0
//! is what makes a stable step exist. docs/drivetrain.md, "Communication
//! step", gives the figures of the two-stage example (J_b/J_a = 0.53,
//! zeta_a = 0.037: (F3) 1.21e-4 s, the map's largest stable step 1.20e-4 s).
//!
//! # Choosing k_s and c_s
//!
//! The defaults are a 30 mm x 200 mm steel shaft (k_s = 3.18e4 N m/rad),
//! f_s = 400 Hz on the 5e-3 kg m^2 of the two-stage example's second stage,
//! damped to zeta = 0.05 (c_s = 1.26 N m s/rad): 2 c_s / k_s = 7.9e-5 s.

use crate::model::error::ParamError;
use crate::model::params::{LoadMode, LoadParameters};

/// The load side with its constants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Flange {
    pub mode: LoadMode,
    /// k_s [N m/rad].
    pub stiffness: f64,
    /// c_s [N m s/rad].
    pub damping: f64,
}

impl Flange {
    /// Checks k_s > 0 and c_s >= 0 (finite), naming the parameter.
    pub fn new(p: &LoadParameters) -> Result<Flange, ParamError> {
        if !(p.shaft_stiffness > 0.0 && p.shaft_stiffness.is_finite()) {
            return Err(ParamError {
                field: "shaftStiffness",
                value: p.shaft_stiffness,
                allowed: "a finite number > 0 N m/rad".into(),
            });
        }
        if !(p.shaft_damping >= 0.0 && p.shaft_damping.is_finite()) {
            return Err(ParamError {
                field: "shaftDamping",
                value: p.shaft_damping,
                allowed: "a finite number >= 0 N m s/rad".into(),
            });
        }
        Ok(Flange {
            mode: p.mode,
            stiffness: p.shaft_stiffness,
            damping: p.shaft_damping,
        })
    }

    /// The communication step below which the explicit coupling of the
    /// shaft is stable for any far end, 2 c_s / k_s \[s\] (module docs, F3
    /// with J_b -> 0).
    pub fn stable_communication_step(&self) -> f64 {
        2.0 * self.damping / self.stiffness
    }

    /// The time derivative of T_L (F1) \[N m/s\] for the rates of the inputs
    /// T2 and w_f and the gear's speed and acceleration: k_s (w2 - w_f) +
    /// c_s (w2' - w_f'). Torque mode: T2'.
    pub fn torque_rate(
        &self,
        t2_rate: f64,
        w2: f64,
        w2_dot: f64,
        flange_speed: f64,
        flange_rate: f64,
    ) -> f64 {
        match self.mode {
            LoadMode::Torque => t2_rate,
            LoadMode::Shaft => {
                self.stiffness * (w2 - flange_speed) + self.damping * (w2_dot - flange_rate)
            }
        }
    }

    /// The load torque T_L (F1) [N m] and the twist rate psi_s' (F2)
    /// \[rad/s\] for the input T2 \[N m\], the twist psi_s \[rad\], the gear
    /// speed w2 and the flange speed w_f [rad/s]. Torque mode: (T2, 0).
    #[inline(always)]
    pub fn torque(&self, t2: f64, twist: f64, w2: f64, flange_speed: f64) -> (f64, f64) {
        match self.mode {
            LoadMode::Torque => (t2, 0.0),
            LoadMode::Shaft => {
                let rate = w2 - flange_speed;
                (self.stiffness * twist + self.damping * rate, rate)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn torque_mode_passes_t2_and_shaft_mode_is_a_spring_damper() {
        let mut p = LoadParameters::default();
        let f = Flange::new(&p).unwrap();
        assert_eq!(f.torque(7.0, 1.0, 2.0, 3.0), (7.0, 0.0));
        p.mode = LoadMode::Shaft;
        p.shaft_stiffness = 100.0;
        p.shaft_damping = 2.0;
        let f = Flange::new(&p).unwrap();
        // F1: 100 * 0.01 + 2 * (5 - 4) = 3 N m; F2: 1 rad/s.
        assert_eq!(f.torque(7.0, 0.01, 5.0, 4.0), (3.0, 1.0));
        p.shaft_stiffness = 0.0;
        assert!(Flange::new(&p).unwrap_err().field == "shaftStiffness");
    }
}
