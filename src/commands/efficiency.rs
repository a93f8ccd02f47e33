//! `gearpair efficiency` (docs/fmu.md "Mixed lubrication and efficiency";
//! docs/efficiency.md): the mesh power loss of one tooth pass at an
//! operating point, split into its sliding and rolling parts, the mesh
//! efficiency, the friction coefficient, film parameter and asperity share
//! over the mesh cycle, and beside them the ISO/TR 14179-2 estimate and two
//! published friction regressions. A library function returning a
//! serializable report; `src/bin/gearpair.rs` prints it.
//!
//! **Power loss** of the pairs in contact at the nominal speeds (U1 =
//! R1n w1, U2 = R2n w2; docs/damping.md "Friction power and meshPowerLoss"):
//!
//! ```text
//! P(t) = sum_n [ F_sn (U2 - U1) + F_rn (U1 + U2) ]     sliding + rolling
//! ```
//!
//! F_sn includes the boundary friction of the asperities (`mesh::mixed`), so
//! the sliding loss includes mu_b W_a abs(U2 - U1) (reported on its own as
//! `boundary_loss`). `power_loss` is the cycle mean of P over the
//! piecewise-linear mesh table (the exact integral, `damping::cycle_stats`),
//! which is what the FMU's `meshPowerLoss` averages to with dampingModel 2
//! at the same operating point (tests/efficiency.rs). Efficiency = 1 -
//! P_loss/P_in, P_in = T1 w1: the mesh alone (no bearings, seals,
//! churning, windage).
//!
//! **Cycle statistics**: `mean_friction_coefficient` is the cycle mean of
//! the FMU's frictionCoefficient, sum abs(F_sn) / sum W_n; `min_film_parameter`
//! the smallest filmParameter over the cycle (central film / composite
//! roughness at the most loaded contact); `asperity_load_share` the cycle
//! mean of sum W_a / sum W_n.

use serde::Serialize;

use crate::gear::GearPair;
use crate::lubricant::Lubricant;
use crate::mesh::damping::{self, DampingError};
use crate::mesh::gear_friction::{self, IsoFrictionInputs};
use crate::mesh::mixed::SMOOTH_FILM_PARAMETER;
use crate::mesh::pipeline;
use crate::model::error::ModelError;
use crate::model::mesh_table::MeshPoint;
use crate::model::params::{DampingModel, ModelParameters};

/// Samples of the mesh cycle in the report (as `gearpair study`).
pub const CYCLE_SAMPLES: usize = 400;

/// rpm -> rad/s.
const RPM: f64 = std::f64::consts::PI / 30.0;
/// 0 degC in K.
const CELSIUS_OFFSET: f64 = 273.15;

/// Ra of a Gaussian surface over its Rq: sqrt(2/pi) (the mean absolute
/// deviation of a normal distribution over its standard deviation), for the
/// ISO friction coefficient, which takes Ra.
pub const RA_OVER_RQ: f64 = 0.797_884_560_802_865_4;

/// Lubricant factor X_L of the ISO friction coefficient used here: 1.0,
/// mineral oil (the ATF of LK2011 is taken as mineral-based).
pub const ISO_LUBRICANT_FACTOR: f64 = 1.0;

/// Benedict and Kelley's formula is evaluated only where the slide-to-roll
/// ratio is at least this (it diverges at the pitch point, where the
/// sliding speed vanishes; `gear_friction::benedict_kelley_friction`).
pub const BENEDICT_KELLEY_MIN_SLIDE_TO_ROLL: f64 = 0.1;

/// The operating point of the command, in its display units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EfficiencyConditions {
    pub speed_rpm: f64,
    pub torque_nm: f64,
    pub oil_temp_c: f64,
}

impl EfficiencyConditions {
    /// `params` at this operating point (nominalSpeed, the start value of T1
    /// and oilTemperature), the EHL full model unless an EHL model is set.
    pub fn apply(&self, params: &ModelParameters) -> ModelParameters {
        let mut p = params.clone();
        p.nominal_speed = self.speed_rpm * RPM;
        p.nominal_torque = self.torque_nm;
        p.oil_temperature = self.oil_temp_c + CELSIUS_OFFSET;
        if p.damping_model == DampingModel::ConstantZeta {
            p.damping_model = DampingModel::EhlFull;
        }
        p
    }
}

#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct ConditionsJson {
    pub speed_rpm: f64,
    pub torque_nm: f64,
    pub oil_temp_c: f64,
    /// Rq of the flanks \[m\], the boundary friction coefficient and the
    /// Eyring stress law code (docs/fmu.md) in use.
    pub roughness1: f64,
    pub roughness2: f64,
    pub boundary_friction: f64,
    pub eyring_stress_law: i32,
}

/// ISO/TR 14179-2 beside the model (`gear_friction`).
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct IsoJson {
    #[serde(rename = "H_V")]
    pub h_v: f64,
    pub mu_mz: f64,
    /// mu_mz H_V P_in \[W\].
    pub power_loss: f64,
    pub efficiency: f64,
}

/// The published friction regressions at the same contacts, load-weighted
/// cycle means (`gear_friction`): plausibility bands, not references.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct EstimatesJson {
    pub xu_kahraman_2007: f64,
    /// Over the contacts with slide-to-roll >= 0.1 only.
    pub benedict_kelley_1961: f64,
}

#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct CycleSampleJson {
    /// Pinion roll angle of the newest pair \[rad\] (as `gearpair study`).
    pub roll_angle: f64,
    pub friction_coefficient: f64,
    /// P(t) \[W\] and its sliding and rolling parts.
    pub power_loss: f64,
    pub sliding_loss: f64,
    pub rolling_loss: f64,
    pub film_parameter: f64,
    pub asperity_load_share: f64,
}

/// The largest Blok flash temperature over the cycle
/// (`gear_friction::flash_temperature`, gear steel on both flanks,
/// `gear_friction::STEEL_EFFUSIVITY`), at the contact where it occurs: the
/// size of the thermal effect the isothermal model leaves out.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct FlashJson {
    /// Temperature rise of the flanks over the bulk \[K\].
    pub max_temperature_rise: f64,
    /// Its cycle mean weighted by each contact's power loss \[K\] (the
    /// temperature the loss is dissipated at, above the bulk).
    pub loss_weighted_rise: f64,
    /// Pinion roll angle \[rad\] and slide-to-roll ratio there.
    pub roll_angle: f64,
    pub slide_to_roll: f64,
}

/// The JSON object of `gearpair efficiency` (docs/fmu.md), SI units.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct EfficiencyReport {
    pub conditions: ConditionsJson,
    pub efficiency: f64,
    /// Cycle-mean mesh power loss \[W\] and its parts; `boundary_loss` is
    /// the boundary-friction part of `sliding_loss`.
    pub power_loss: f64,
    pub sliding_loss: f64,
    pub rolling_loss: f64,
    pub boundary_loss: f64,
    /// T1 w1 \[W\].
    pub input_power: f64,
    pub mean_friction_coefficient: f64,
    pub min_film_parameter: f64,
    pub asperity_load_share: f64,
    pub iso_tr_14179_2: IsoJson,
    pub friction_estimates: EstimatesJson,
    pub flash_temperature: FlashJson,
    pub cycle: Vec<CycleSampleJson>,
}

impl crate::commands::Report for EfficiencyReport {
    fn text(&self) -> String {
        let c = &self.conditions;
        let iso = &self.iso_tr_14179_2;
        let e = &self.friction_estimates;
        format!(
            "mesh efficiency at {} rpm, {} N m, {} degC (Rq {:.3} / {:.3} um, eyringStressLaw {})\n\
             input power                 {:.1} W\n\
             mesh power loss             {:.3} W (sliding {:.3} W, of it boundary {:.3} W; rolling {:.3} W)\n\
             mesh efficiency             {:.5}\n\
             mean friction coefficient   {:.4}\n\
             smallest film parameter     {:.3}\n\
             asperity share of the load  {:.4}\n\
             ISO/TR 14179-2              H_V {:.4}, mu_mz {:.4}, loss {:.2} W, efficiency {:.5}\n\
             published friction formulas Xu-Kahraman 2007 {:.4}, Benedict-Kelley 1961 {:.4}\n\
             flash temperature           {:.1} K largest, {:.1} K loss-weighted\n\
             ({} samples of the mesh cycle with --json)\n",
            c.speed_rpm,
            c.torque_nm,
            c.oil_temp_c,
            c.roughness1 * 1e6,
            c.roughness2 * 1e6,
            c.eyring_stress_law,
            self.input_power,
            self.power_loss,
            self.sliding_loss,
            self.boundary_loss,
            self.rolling_loss,
            self.efficiency,
            self.mean_friction_coefficient,
            self.min_film_parameter,
            self.asperity_load_share,
            iso.h_v,
            iso.mu_mz,
            iso.power_loss,
            iso.efficiency,
            e.xu_kahraman_2007,
            e.benedict_kelley_1961,
            self.flash_temperature.max_temperature_rise,
            self.flash_temperature.loss_weighted_rise,
            self.cycle.len()
        )
    }
}

/// The instantaneous quantities of one table point at the nominal speeds.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Instant {
    sliding: f64,
    rolling: f64,
    boundary: f64,
    friction_coefficient: f64,
    asperity_share: f64,
    film_parameter: f64,
}

/// P(t), its parts and the friction figures at table point `p` (module docs).
fn instant(p: &MeshPoint, w1: f64, w2: f64, roughness: f64, boundary_friction: f64) -> Instant {
    let mut i = Instant::default();
    let (mut load, mut friction, mut asperity) = (0.0, 0.0, 0.0);
    let mut most_loaded = (f64::NEG_INFINITY, 0.0);
    for q in p.pairs.iter().filter(|q| q.in_contact) {
        let (u1, u2) = (q.radius1 * w1, q.radius2 * w2);
        i.sliding += q.sliding_traction * (u2 - u1);
        i.rolling += q.rolling_traction * (u1 + u2);
        i.boundary += boundary_friction * q.asperity_load * (u2 - u1).abs();
        load += q.load.abs();
        friction += q.sliding_traction.abs();
        asperity += q.asperity_load;
        if q.load > most_loaded.0 {
            most_loaded = (q.load, q.central_film);
        }
    }
    if load > 0.0 {
        i.friction_coefficient = friction / load;
        i.asperity_share = asperity / load;
    }
    i.film_parameter = if roughness > 0.0 {
        (most_loaded.1 / roughness).min(SMOOTH_FILM_PARAMETER)
    } else {
        SMOOTH_FILM_PARAMETER
    };
    i
}

/// Runs the efficiency study of `params` at its operating point
/// (nominalSpeed, the start value of T1, oilTemperature; `EfficiencyConditions::apply`
/// sets them from the command line): one tooth pass through the pipeline,
/// then the module docs' figures.
pub fn run_efficiency(params: &ModelParameters) -> Result<EfficiencyReport, ModelError> {
    if params.damping_model == DampingModel::ConstantZeta {
        return Err(DampingError::Parameter {
            field: "dampingModel",
            value: 0.0,
            reason: "the efficiency needs the EHL tractions (dampingModel 1 or 2)".into(),
        }
        .into());
    }
    let init = pipeline::initialize(params)?;
    let gear = &init.gears;
    let table = &init.mesh.table;
    let w1 = params.nominal_speed;
    let w2 = gear.gear_speed(w1);
    let roughness = params.surface.composite_roughness();
    let mu_b = params.surface.boundary_friction;
    let at = |p: &MeshPoint| instant(p, w1, w2, roughness, mu_b);
    let mean = |f: &dyn Fn(&Instant) -> f64| damping::cycle_stats(table, |p| f(&at(p))).mean;
    let sliding = mean(&|i| i.sliding);
    let rolling = mean(&|i| i.rolling);
    let boundary = mean(&|i| i.boundary);
    let power_loss = sliding + rolling;
    let input_power = params.nominal_torque * w1;
    let film = damping::cycle_stats(table, |p| at(p).film_parameter);
    let lubricant = Lubricant::from_params(params)?;
    let pb = gear.base_pitch;
    let cycle = (0..CYCLE_SAMPLES)
        .map(|k| {
            let phase = pb * k as f64 / CYCLE_SAMPLES as f64;
            let i = at(&table.eval(phase));
            CycleSampleJson {
                roll_angle: (gear.sap + phase) / gear.pinion.base_radius,
                friction_coefficient: i.friction_coefficient,
                power_loss: i.sliding + i.rolling,
                sliding_loss: i.sliding,
                rolling_loss: i.rolling,
                film_parameter: i.film_parameter,
                asperity_load_share: i.asperity_share,
            }
        })
        .collect();
    let iso = iso_estimate(params, gear, lubricant.eta0, input_power);
    Ok(EfficiencyReport {
        conditions: ConditionsJson {
            speed_rpm: w1 / RPM,
            torque_nm: params.nominal_torque,
            oil_temp_c: params.oil_temperature - CELSIUS_OFFSET,
            roughness1: params.surface.roughness1,
            roughness2: params.surface.roughness2,
            boundary_friction: mu_b,
            eyring_stress_law: params.eyring_stress.law.code(),
        },
        efficiency: 1.0 - power_loss / input_power,
        power_loss,
        sliding_loss: sliding,
        rolling_loss: rolling,
        boundary_loss: boundary,
        input_power,
        mean_friction_coefficient: mean(&|i| i.friction_coefficient),
        min_film_parameter: film.min,
        asperity_load_share: mean(&|i| i.asperity_share),
        iso_tr_14179_2: iso,
        friction_estimates: estimates(
            table,
            gear,
            w1,
            lubricant.eta0,
            (roughness, mean_rq(params)),
        ),
        flash_temperature: flash(table, gear, w1),
        cycle,
    })
}

/// The largest Blok flash temperature over the contacts of the table's
/// knots and its loss-weighted cycle mean (`FlashJson`), with each
/// contact's own friction coefficient abs(F_sn)/W_n.
fn flash(table: &crate::model::mesh_table::MeshTable, gear: &GearPair, w1: f64) -> FlashJson {
    let w2 = gear.gear_speed(w1);
    // (flash temperature rise, power loss) of one pair in contact.
    let contact = |q: &crate::model::mesh_table::PairPoint| {
        let s = q.position;
        let load = q.load.abs();
        if !(load > 0.0) {
            return (0.0, 0.0);
        }
        let rise = gear_friction::flash_temperature(
            q.sliding_traction.abs() / load,
            load / gear.face_width,
            gear.hertz(s, load).half_width,
            gear.surface_speeds(s, w1),
            gear_friction::STEEL_EFFUSIVITY,
        );
        let (u1, u2) = (q.radius1 * w1, q.radius2 * w2);
        let loss = q.sliding_traction * (u2 - u1) + q.rolling_traction * (u1 + u2);
        (rise, loss)
    };
    let mut best = FlashJson {
        max_temperature_rise: 0.0,
        loss_weighted_rise: 0.0,
        roll_angle: 0.0,
        slide_to_roll: 0.0,
    };
    for (_, p) in table.knots() {
        for q in p.pairs.iter().filter(|q| q.in_contact) {
            let (rise, _) = contact(q);
            if rise > best.max_temperature_rise {
                best.max_temperature_rise = rise;
                best.roll_angle = q.position / gear.pinion.base_radius;
                best.slide_to_roll = gear.slide_to_roll_ratio(q.position);
            }
        }
    }
    let sum = |f: &dyn Fn((f64, f64)) -> f64| {
        damping::cycle_stats(table, |p| {
            p.pairs
                .iter()
                .filter(|q| q.in_contact)
                .map(|q| f(contact(q)))
                .sum()
        })
        .mean
    };
    let loss = sum(&|(_, l)| l);
    if loss > 0.0 {
        best.loss_weighted_rise = sum(&|(r, l)| r * l) / loss;
    }
    best
}

/// The ISO/TR 14179-2 estimate of `params` (`gear_friction`): H_V from the
/// contact ratios, mu_mz of Schlenk at the pitch point with Ra = sqrt(2/pi)
/// times the mean Rq of the flanks (Gaussian surfaces), the oil's eta0 at
/// the oil temperature and X_L = `ISO_LUBRICANT_FACTOR`.
fn iso_estimate(params: &ModelParameters, gear: &GearPair, eta0: f64, input_power: f64) -> IsoJson {
    let pb = gear.base_pitch;
    let h_v = gear_friction::gear_loss_factor(
        f64::from(gear.pinion.teeth),
        f64::from(gear.gear.teeth),
        0.0,
        gear.contact_ratio,
        (gear.pinion_tip - gear.pitch_point) / pb,
        (gear.pitch_point - gear.sap) / pb,
    );
    let (u1, u2) = gear.surface_speeds(gear.pitch_point, params.nominal_speed);
    let rq = mean_rq(params);
    let mu_mz = gear_friction::iso_mean_friction(&IsoFrictionInputs {
        load_per_width: params.nominal_torque.abs() / (gear.pinion.base_radius * gear.face_width),
        sum_speed: u1 + u2,
        reduced_radius: gear.reduced_radius(gear.pitch_point),
        viscosity: eta0,
        mean_roughness: RA_OVER_RQ * rq,
        lubricant_factor: ISO_LUBRICANT_FACTOR,
    });
    let power_loss = mu_mz * h_v * input_power;
    IsoJson {
        h_v,
        mu_mz,
        power_loss,
        efficiency: 1.0 - power_loss / input_power,
    }
}

/// The mean Rq of the two flanks \[m\].
fn mean_rq(params: &ModelParameters) -> f64 {
    0.5 * (params.surface.roughness1 + params.surface.roughness2)
}

/// Load-weighted cycle means of the Xu-Kahraman and Benedict-Kelley
/// friction coefficients at the table's contacts (`gear_friction`), with
/// the composite RMS roughness (Xu) and the mean Ra = sqrt(2/pi) mean Rq
/// (Benedict-Kelley).
fn estimates(
    table: &crate::model::mesh_table::MeshTable,
    gear: &GearPair,
    w1: f64,
    eta0: f64,
    (roughness, rq): (f64, f64),
) -> EstimatesJson {
    let weighted = |f: &dyn Fn(f64, f64) -> Option<f64>| {
        let num = damping::cycle_stats(table, |p| {
            p.pairs
                .iter()
                .filter(|q| q.in_contact)
                .filter_map(|q| f(q.position, q.load.abs()).map(|mu| mu * q.load.abs()))
                .sum()
        })
        .mean;
        let den = damping::cycle_stats(table, |p| {
            p.pairs
                .iter()
                .filter(|q| q.in_contact)
                .filter(|q| f(q.position, q.load.abs()).is_some())
                .map(|q| q.load.abs())
                .sum()
        })
        .mean;
        if den > 0.0 { num / den } else { 0.0 }
    };
    let mean_ra = RA_OVER_RQ * rq;
    EstimatesJson {
        xu_kahraman_2007: weighted(&|s, load| {
            (load > 0.0).then(|| {
                gear_friction::xu_kahraman_friction(
                    gear.hertz(s, load).max_pressure,
                    gear.slide_to_roll_ratio(s),
                    gear.entrainment_speed(s, w1),
                    eta0,
                    gear.reduced_radius(s),
                    roughness,
                )
            })
        }),
        benedict_kelley_1961: weighted(&|s, load| {
            (load > 0.0 && gear.slide_to_roll_ratio(s).abs() >= BENEDICT_KELLEY_MIN_SLIDE_TO_ROLL)
                .then(|| {
                    let (u1, u2) = gear.surface_speeds(s, w1);
                    gear_friction::benedict_kelley_friction(
                        load / gear.face_width,
                        u1 - u2,
                        u1 + u2,
                        eta0,
                        mean_ra,
                    )
                })
        }),
    }
}
