//! The film never gives energy back (docs/damping.md, "Four quadrants",
//! "Dissipation"): sample by sample, the power taken by the film damping
//! and the tractions (meshPowerLoss) is >= 0 and meshLossEnergy never falls,
//! on every branch of the model: forward and reverse rotation x drive and
//! coast, separation, back-flank contact, table refills, dampingLoad 1 and
//! below speedMin (a start from standstill through zero speed into reverse),
//! and on rough flanks, where the asperity contact's boundary friction acts
//! on every pair's sliding speed (through zero sliding and zero speed).
//!
//! **The bound.** With dampingModel 2 the dynamics take the power as
//! sum_n [D_n g_n^2 + f_rn u_n + f_bn s_n] + c v^2 (src/dynamics/mod.rs,
//! "Mesh power loss"; f_bn = mu_b W_an sat(s_n / v_b) the boundary friction
//! on the sliding speed s_n): D_n >= 0, g_n^2 >= 0, f_rn has the sign of
//! u_n, f_bn that of s_n and c >= 0, so
//! every term, and the sum, is >= 0 in floating point: the bound is 0, no
//! tolerance. The energy integral adds h/6 (P1 + 2 P2 + 2 P3 + P4) >= 0 per
//! RK4 step, so meshLossEnergy is non-decreasing exactly. That this power
//! is the power of the torques the dynamics apply, -(w1 tau1 + w2 tau2), is
//! checked at every sample and at perturbed velocities (the speed near and
//! through zero, the sliding speed through zero) to 1e-12 of the sum of
//! the magnitudes of its terms (round-off: the two sums differ only in the
//! order of ~10 roundings).
//!
//! dampingModel 1 applies the sliding traction of eq. (12a) at the pitch
//! radii, where the flanks do not slide: it does no work on the rigid-body
//! rotation and excites the mesh mode (LK2011's model, kept); its power
//! -tan(phi) sum F_sn v has either sign. The test checks that this is the
//! only part of model 1's power that can be negative.

use gearpair::cosim::Slave;
use gearpair::dynamics::{DTE_RATE, Dynamics, OMEGA1};
use gearpair::model::io::Inputs;
use gearpair::model::params::{
    DampingLoad, DampingModel, DriveMode, DriveParameters, MapParameters, ModelParameters,
    SurfaceParams,
};

const RPM: f64 = std::f64::consts::PI / 30.0;

/// Relative round-off bound of -(w1 tau1 + w2 tau2) against the power sum.
const POWER_ROUND_OFF: f64 = 1e-12;

/// The example with `model` and the speed-held drive at (rpm, torque), on
/// the default map's speeds and torques with the oil at 50 degC (one
/// temperature node: the branches are about speed and load).
fn params(model: DampingModel, rpm: f64, torque: f64) -> ModelParameters {
    ModelParameters {
        damping_model: model,
        map: MapParameters {
            oil_temperature_min: 323.15,
            oil_temperature_max: 323.15,
            ..MapParameters::default()
        },
        nominal_speed: rpm * RPM,
        nominal_torque: torque,
        drive: DriveParameters {
            mode: DriveMode::SpeedHeld,
            ..DriveParameters::default()
        },
        ..ModelParameters::default()
    }
}

fn inputs(p: &ModelParameters, torque: f64, rpm: f64) -> Inputs {
    Inputs {
        t1: torque,
        t2: torque * f64::from(p.z2) / f64::from(p.z1),
        reference_speed: rpm * RPM,
        ..Inputs::default()
    }
}

/// What a run saw, per branch.
#[derive(Debug)]
struct Seen {
    samples: usize,
    drive: usize,
    separated: usize,
    back: usize,
    reverse: usize,
    below_speed_min: usize,
    refills: usize,
    /// Samples with a boundary friction (asperity contact) in the table.
    boundary: usize,
    /// Smallest meshPowerLoss and smallest step of meshLossEnergy.
    min_power: f64,
    min_step: f64,
    /// Largest |P - (-(w1 tau1 + w2 tau2))| / scale.
    worst_round_off: f64,
}

impl Default for Seen {
    fn default() -> Self {
        Seen {
            samples: 0,
            drive: 0,
            separated: 0,
            back: 0,
            reverse: 0,
            below_speed_min: 0,
            refills: 0,
            boundary: 0,
            min_power: f64::INFINITY,
            min_step: f64::INFINITY,
            worst_round_off: 0.0,
        }
    }
}

/// A tiny deterministic generator (no test depends on its values).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The power of the film forces at `y` in the slave's regime and segment,
/// against the power of the torques: returns (P, relative difference).
fn power_check(
    d: &Dynamics,
    y: &gearpair::dynamics::StateVector,
    st: &gearpair::dynamics::DynState,
) -> (f64, f64) {
    let f = d.forces(y, st.contact, st.segment);
    let (t1, t2) = (
        f.damping_torque1 + f.traction_torque1,
        f.damping_torque2 + f.traction_torque2,
    );
    let from_torques = -(y[OMEGA1] * t1 + f.omega2 * t2);
    let scale = y[OMEGA1].abs() * (f.damping_torque1.abs() + f.traction_torque1.abs())
        + f.omega2.abs() * (f.damping_torque2.abs() + f.traction_torque2.abs())
        + f.power_loss.abs();
    let diff = if scale > 0.0 {
        (f.power_loss - from_torques).abs() / scale
    } else {
        0.0
    };
    (f.power_loss, diff)
}

/// Steps `slave` for `steps` steps of `h`, the inputs from `input(t)`, and
/// checks every sample (module docs). `strict`: the power must be >= 0
/// (models 0 and 2).
fn run(
    slave: &mut Slave,
    steps: usize,
    h: f64,
    mut input: impl FnMut(f64) -> Inputs,
    strict: bool,
    seen: &mut Seen,
    rng: &mut Lcg,
) {
    let speed_min = slave.dynamics().map().map_or(0.0, |m| m.range.speed.0);
    let mut last = slave.outputs().mesh_loss_energy;
    let mut table = slave.table_point();
    for _ in 0..steps {
        let t = slave.time();
        slave.set_inputs(input(t)).expect("finite inputs");
        slave.do_step(t, h).expect("the step completes");
        let o = slave.outputs();
        let d = slave.dynamics();
        let st = *slave.state();
        seen.samples += 1;
        match o.contact_state {
            1 => seen.drive += 1,
            0 => seen.separated += 1,
            _ => seen.back += 1,
        }
        seen.reverse += usize::from(d.reverse());
        let w = d.rigid_body_speed(&st.y);
        seen.below_speed_min += usize::from(w.abs() < speed_min);
        if slave.table_point() != table {
            seen.refills += 1;
            table = slave.table_point();
        }
        let f = d.forces(&st.y, st.contact, st.segment);
        seen.boundary += usize::from(f.coefficients.boundary > 0.0);
        seen.min_power = seen.min_power.min(o.mesh_power_loss);
        seen.min_step = seen.min_step.min(o.mesh_loss_energy - last);
        if strict {
            assert!(
                o.mesh_power_loss >= 0.0,
                "meshPowerLoss {} at t = {t}",
                o.mesh_power_loss
            );
            assert!(o.mesh_loss_energy >= last, "meshLossEnergy fell at t = {t}");
        }
        last = o.mesh_loss_energy;
        // The state itself and three perturbed velocities: the vibration
        // velocity up to +-1 m/s, the pinion speed scaled by -1..2 (through
        // zero, and the sliding speed through zero at every phase).
        let mut ys = vec![st.y];
        for _ in 0..3 {
            let mut y = st.y;
            y[DTE_RATE] += 2.0 * rng.next() - 1.0;
            y[OMEGA1] *= 3.0 * rng.next() - 1.0;
            ys.push(y);
        }
        for y in &ys {
            let (p, diff) = power_check(d, y, &st);
            if strict {
                assert!(p >= 0.0, "power {p} at a perturbed state, t = {t}");
            }
            assert!(
                diff <= POWER_ROUND_OFF,
                "power vs torques: {diff:e} at t = {t}"
            );
            seen.worst_round_off = seen.worst_round_off.max(diff);
        }
    }
}

fn report(name: &str, s: &Seen) {
    println!(
        "{name}: {} samples (drive {}, separated {}, back {}, reverse-film {}, below speedMin {}), \
         {} refills, {} with boundary friction; min meshPowerLoss {:.3e} W, min meshLossEnergy step {:.3e} J, \
         power vs torques {:.1e}",
        s.samples,
        s.drive,
        s.separated,
        s.back,
        s.reverse,
        s.below_speed_min,
        s.refills,
        s.boundary,
        s.min_power,
        s.min_step,
        s.worst_round_off
    );
}

/// A torque reversal +150 -> -150 N m at +-2000 rpm (speed-held drive, h =
/// 1e-5 s): drive side, the teeth crossing the backlash (separation), the
/// back flanks, in either direction of rotation; with dampingLoad 0 and 1.
/// The start-up case of `start_from_standstill_through_zero_speed_dissipates`
/// and its rough-flank twin: `p` from standstill, its reference speed ramped
/// to 800 rpm in 0.15 s and then through zero to -800 rpm in 0.3 s, at
/// 150 N m, 5000 steps of 1e-4 s, every sample checked (`run`).
fn run_start_up_ramp(p: &ModelParameters, rng: &mut Lcg) -> Seen {
    let mut slave = Slave::new(p.clone(), inputs(p, 150.0, 0.0), 0.0).expect("slave");
    let reference = |t: f64| {
        if t < 0.15 {
            800.0 * t / 0.15
        } else {
            800.0 - 1600.0 * ((t - 0.15) / 0.3).min(1.0)
        }
    };
    let mut seen = Seen::default();
    run(
        &mut slave,
        5000,
        1.0e-4,
        |t| inputs(p, 150.0, reference(t)),
        true,
        &mut seen,
        rng,
    );
    seen
}

#[test]
fn torque_reversals_in_both_directions_dissipate() {
    let mut rng = Lcg(1);
    for (rpm, load) in [
        (2000.0, DampingLoad::QuasiStatic),
        (-2000.0, DampingLoad::QuasiStatic),
        (2000.0, DampingLoad::Dynamic),
    ] {
        let p = ModelParameters {
            damping_load: load,
            ..params(DampingModel::EhlFull, rpm, 150.0)
        };
        let mut slave = Slave::new(p.clone(), inputs(&p, 150.0, rpm), 0.0).expect("slave");
        let mut seen = Seen::default();
        let torque = |t: f64| if t < 0.01 { 150.0 } else { -150.0 };
        run(
            &mut slave,
            3000,
            1.0e-5,
            |t| inputs(&p, torque(t), rpm),
            true,
            &mut seen,
            &mut rng,
        );
        report(&format!("{rpm:+} rpm, {load:?}"), &seen);
        assert!(
            seen.drive > 100 && seen.back > 100 && seen.separated > 0,
            "every regime: {seen:?}"
        );
        assert_eq!(
            seen.reverse > 0,
            rpm < 0.0,
            "the film of the direction of rotation"
        );
    }
}

/// From standstill (nominalSpeed = 0) the speed-held drive ramps to +800
/// rpm in 0.15 s, then through zero to -800 rpm in 0.3 s, at 150 N m: the
/// film held at speedMin below it, the tables refilled along the ramp and
/// switched to the reverse film after zero (h = 1e-4 s).
#[test]
fn start_from_standstill_through_zero_speed_dissipates() {
    let mut rng = Lcg(2);
    let p = params(DampingModel::EhlFull, 0.0, 150.0);
    let seen = run_start_up_ramp(&p, &mut rng);
    report("standstill -> 800 -> -800 rpm", &seen);
    assert!(
        seen.below_speed_min > 100 && seen.reverse > 100 && seen.refills > 50,
        "{seen:?}"
    );
}

/// The constant damping ratio (c v^2) and dampingModel 1. Model 1's power
/// less its sliding excitation -tan(phi) sum F_sn v (module docs) is >= 0
/// at every sample; the excitation itself is reported.
#[test]
fn constant_zeta_and_the_pitch_model() {
    let mut rng = Lcg(3);
    for model in [DampingModel::ConstantZeta, DampingModel::EhlPitch] {
        let p = params(model, 2000.0, 150.0);
        let mut slave = Slave::new(p.clone(), inputs(&p, 150.0, 2000.0), 0.0).expect("slave");
        let torque = |t: f64| if t < 0.01 { 150.0 } else { -150.0 };
        let mut seen = Seen::default();
        let strict = model == DampingModel::ConstantZeta;
        let mut excitation = (0.0f64, 0.0f64);
        let tan = slave.dynamics().mesh().operating_pressure_angle.tan();
        for _ in 0..3000 {
            run(
                &mut slave,
                1,
                1.0e-5,
                |t| inputs(&p, torque(t), 2000.0),
                strict,
                &mut seen,
                &mut rng,
            );
            if model == DampingModel::EhlPitch {
                let st = *slave.state();
                let f = slave.dynamics().forces(&st.y, st.contact, st.segment);
                let sliding = -tan * f.friction_force * st.y[DTE_RATE];
                assert!(
                    f.power_loss - sliding >= -1e-12 * f.power_loss.abs().max(sliding.abs()),
                    "model 1 beyond its sliding excitation: {} - {sliding}",
                    f.power_loss
                );
                excitation = (excitation.0.min(sliding), excitation.1.max(sliding));
            }
        }
        report(&format!("{model:?}"), &seen);
        if model == DampingModel::EhlPitch {
            println!(
                "dampingModel 1: sliding excitation -tan(phi) sum F_sn v in {:.3e} .. {:.3e} W",
                excitation.0, excitation.1
            );
        }
    }
}

/// Rough flanks (Rq 0.35 um on both, composite 0.49 um against a central
/// film of ~0.5 um at 2000 rpm and less at speedMin: lambda ~ 1, the mixed
/// regime): the boundary friction mu_b W_an of the asperity contact acts
/// with the film on every pair. A torque reversal at 2000 rpm (drive,
/// separation, back flanks) and the ramp from standstill through zero
/// speed of `start_from_standstill_through_zero_speed_dissipates`: the
/// same strict bound, at every sample and at the perturbed velocities
/// (through zero sliding, where the regularized friction turns).
#[test]
fn rough_flanks_with_boundary_friction_dissipate() {
    let mut rng = Lcg(4);
    let rough = |p: ModelParameters| ModelParameters {
        surface: SurfaceParams {
            roughness1: 0.35e-6,
            roughness2: 0.35e-6,
            ..SurfaceParams::default()
        },
        ..p
    };
    let p = rough(params(DampingModel::EhlFull, 2000.0, 150.0));
    let mut slave = Slave::new(p.clone(), inputs(&p, 150.0, 2000.0), 0.0).expect("slave");
    let mut seen = Seen::default();
    let torque = |t: f64| if t < 0.01 { 150.0 } else { -150.0 };
    run(
        &mut slave,
        3000,
        1.0e-5,
        |t| inputs(&p, torque(t), 2000.0),
        true,
        &mut seen,
        &mut rng,
    );
    report("rough flanks, +2000 rpm reversal", &seen);
    assert!(
        seen.drive > 100 && seen.back > 100 && seen.separated > 0 && seen.boundary > 1000,
        "every regime with boundary friction: {seen:?}"
    );

    let p = rough(params(DampingModel::EhlFull, 0.0, 150.0));
    let seen = run_start_up_ramp(&p, &mut rng);
    report("rough flanks, standstill -> 800 -> -800 rpm", &seen);
    assert!(
        seen.below_speed_min > 100 && seen.reverse > 100 && seen.boundary > 1000,
        "{seen:?}"
    );
}
