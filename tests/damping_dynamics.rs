//! The EHL damping tables in the dynamics (main's `dynamics` / `integrator`
//! API): the mesh power loss against the friction power of the tooth pass,
//! and the constant-damping limit.
//!
//! **Friction power of the pass** (docs/damping.md): at the nominal speeds
//! (no vibration), per pair n at contact position s with U1 = R1n w1,
//! U2 = R2n w2,
//!
//! ```text
//! P_n = F_sn (U2 - U1) + F_rn (U1 + U2)   [W]
//! ```
//!
//! = minus the power of the film's tractions on the two flanks (F1n = F_sn -
//! F_rn on the pinion, -F2n = -(F_sn + F_rn) on the gear, along the rolling
//! direction; LK2011 eqs. 6-9): F_sn (U2 - U1) = D_n (U2 - U1)^2 is the
//! Couette (sliding) shear loss, F_rn (U1 + U2) the Poiseuille (rolling)
//! loss. The dynamics' meshPowerLoss (src/dynamics/mod.rs module doc) is
//! -(w1 (tau1_d + tau1_f) + w2 (tau2_d + tau2_f)); with the actual radii
//! (dampingModel 2) and no vibration it is sum_n D_n (U2 - U1)^2 + F_rn
//! (U1 + U2): the Couette shear of the film is D_n times the sliding speed,
//! which is sum_n P_n where the table's F_sn = D_n (U2 - U1).

use gearpair::dynamics::integrator::{self, Settings, Statistics};
use gearpair::dynamics::{Contact, DTE, DTE_RATE, Dynamics, OMEGA1, WORK_LOSS};
use gearpair::mesh::{damping, pipeline};
use gearpair::model::io::Inputs;
use gearpair::model::mesh_model::MeshModel;
use gearpair::model::mesh_table::MeshPoint;
use gearpair::model::params::{DampingModel, ModelParameters};

/// sum_n P_n at a table point at pinion speed w1 (module doc).
fn pass_power(p: &MeshPoint, w1: f64, w2: f64) -> f64 {
    p.pairs
        .iter()
        .filter(|q| q.in_contact)
        .map(|q| {
            let (u1, u2) = (q.radius1 * w1, q.radius2 * w2);
            q.sliding_traction * (u2 - u1) + q.rolling_traction * (u1 + u2)
        })
        .sum()
}

/// The film's power at a table point at pinion speed w1 without vibration,
/// as the dynamics take it: the Couette shear D_n (U2 - U1) on the sliding
/// speed and the rolling traction on the entrainment, sum_n D_n (U2 -
/// U1)^2 + F_rn (U1 + U2).
fn film_power(p: &MeshPoint, w1: f64, w2: f64) -> f64 {
    p.pairs
        .iter()
        .filter(|q| q.in_contact)
        .map(|q| {
            let (u1, u2) = (q.radius1 * w1, q.radius2 * w2);
            q.damping * (u2 - u1).powi(2) + q.rolling_traction * (u1 + u2)
        })
        .sum()
}

/// Inertia scale of the time-integrated check: with J x 1000 the natural
/// frequency sqrt(k_m/m_e)/(2 pi) drops from ~2.9 kHz to ~91 Hz, far below
/// the 1.67 kHz mesh frequency, so the vibration velocity (and with it the
/// vibration terms of the power, 2 sum D_n g_n (U1 - U2) + sum D_n g_n^2,
/// g_n = R1n th1' - R2n th2') is ~1e-3 of the no-vibration value
/// (mass-controlled response, (f_nat/f_mesh)^2 ~ 4e-3 of the quasi-static
/// deflection change). The EHL tables do not depend on J.
const HEAVY: f64 = 1000.0;

/// meshPowerLoss = friction power of the pass .
/// 1. Pointwise, no vibration (w1 = Omega1, DTE rate 0), dampingModel 2: the
///    dynamics' power loss at every table knot equals sum_n D_n (U2 -
///    U1)^2 + F_rn (U1 + U2), tolerance 1e-12 of sum_n D_n (U1^2 + U2^2)
///    (the same products, the shear's power a quadratic form of them);
///    the table's sum_n P_n with its own F_sn agrees within 0.5% (F_sn and
///    D_n are interpolated separately between pass knots, and the right
///    limit of a load break is the first step after it, O(ds): measured
///    value printed).
/// 2. Over 40 mesh cycles of integration (J x HEAVY, T2 set so the mean
///    friction torque does not decelerate the pair): the dissipated energy
///    W_loss / time equals the cycle mean of that film power, tolerance 0.1%
///    (the vibration terms estimated at ~0.1% above, measured value
///    printed).
#[test]
fn mesh_power_loss_matches_the_pass_friction_power() {
    let base = ModelParameters::default();
    // HEAVY times the inertias in use (the defaults are J = 0, "from the
    // geometry": scaling the raw fields would leave them at 0).
    let (j1, j2) = base.inertias();
    let params = ModelParameters {
        damping_model: DampingModel::EhlFull,
        j1: HEAVY * j1,
        j2: HEAVY * j2,
        ..base
    };
    let mesh = pipeline::initialize(&params).expect("mesh model").mesh;
    let dynamics = Dynamics::new(&params, mesh.clone()).unwrap();
    let (w1, w2) = dynamics.nominal_speeds();
    let (r1, r2) = dynamics.base_radii();
    // 1. pointwise
    let mut state = dynamics.initial_state(
        &Inputs {
            t1: params.nominal_torque,
            t2: params.nominal_torque * r2 / r1,
            ..Default::default()
        },
        0.0,
    );
    let phases: Vec<f64> = mesh.table.knots().map(|(s, _)| s).collect();
    let mut worst_table = 0.0f64;
    for (i, (phase, point)) in mesh.table.knots().enumerate() {
        let forward = !(i + 1 < phases.len() && phases[i + 1] == phase || i + 1 == phases.len());
        let seg = dynamics.segment_of(phase, forward);
        let mut y = state.y;
        y[gearpair::dynamics::PHASE] = phase;
        y[OMEGA1] = w1;
        y[DTE_RATE] = 0.0;
        let f = dynamics.forces(&y, Contact::Drive, seg);
        let p_dyn = dynamics.power_loss(&y, &f);
        let p_film = film_power(point, w1, w2);
        // The dynamics take the shear's power as the quadratic form of the
        // tabulated C_mesh (c11 w1^2 - 2 c12 w1 w2 + c22 w2^2, src/dynamics):
        // its round-off is relative to the size of those terms,
        // sum_n D_n (U1^2 + U2^2).
        let scale: f64 = point
            .pairs
            .iter()
            .filter(|q| q.in_contact)
            .map(|q| q.damping * ((q.radius1 * w1).powi(2) + (q.radius2 * w2).powi(2)))
            .sum::<f64>()
            + p_film.abs();
        assert!(
            (p_dyn - p_film).abs() <= 1e-12 * scale,
            "phase {phase}: dynamics {p_dyn} W vs the film {p_film} W"
        );
        // The table's own F_sn is D_n (U2 - U1) where the table takes a
        // pass knot; elsewhere both are interpolated separately, and the
        // right limit of a load break is the first step after it.
        let p_pass = pass_power(point, w1, w2);
        worst_table = worst_table.max((p_pass / p_film - 1.0).abs());
    }
    println!(
        "the table's F_sn (U2 - U1) + F_rn (U1 + U2) vs D_n (U2 - U1)^2 + F_rn (U1 + U2): {:.2e} relative at worst",
        worst_table
    );
    assert!(worst_table < 5e-3, "{worst_table}");
    // 2. time-integrated
    let mean_power = mesh.table.period_mean(|p| film_power(p, w1, w2));
    let mean_table = mesh.table.period_mean(|p| pass_power(p, w1, w2));
    println!(
        "cycle mean of the film power {mean_power:.4} W, of the table's P_n {mean_table:.4} W ({:+.3e})",
        mean_table / mean_power - 1.0
    );
    let inputs = Inputs {
        t1: params.nominal_torque,
        // T1 w1 - T2 w2 = P: no mean rigid-body acceleration.
        t2: (params.nominal_torque * w1 - mean_power) / w2,
        ..Default::default()
    };
    state = dynamics.initial_state(&inputs, 0.0);
    let period = mesh.base_pitch / (r1 * w1);
    let cycles = 40.0;
    let settings = Settings::new(params.max_step_mesh_fraction);
    let mut stats = Statistics::default();
    let steps = 400;
    for _ in 0..steps {
        integrator::advance(
            &dynamics,
            &mut state,
            &inputs,
            cycles * period / steps as f64,
            &settings,
            &mut stats,
        )
        .expect("integration");
        assert_eq!(state.contact, Contact::Drive);
    }
    let measured = state.y[WORK_LOSS] / (cycles * period);
    let rel = (measured - mean_power) / mean_power;
    println!(
        "mean friction power of the pass {mean_power:.3} W; dynamics W_loss/t {measured:.3} W \
         ({:+.4}%); speed drift {:.2e}",
        100.0 * rel,
        state.y[OMEGA1] / w1 - 1.0
    );
    assert!(rel.abs() < 1e-3);
    // For the record (docs/damping.md): with dampingModel 1 the tractions act
    // at the pitch radii, where the flanks do not slide, so the sliding
    // (Couette) loss drops out of meshPowerLoss.
    let pitch = ModelParameters {
        damping_model: DampingModel::EhlPitch,
        ..params.clone()
    };
    let dyn_pitch = Dynamics::new(&pitch, mesh.clone()).unwrap();
    let y = dyn_pitch.initial_state(&inputs, 0.0).y;
    let f = dyn_pitch.forces(&y, Contact::Drive, 0);
    let p_pitch = dyn_pitch.power_loss(&y, &f);
    let p0 = pass_power(&mesh.table.eval(0.0), w1, w2);
    println!("phase 0: pass friction power {p0:.3} W; dampingModel 1 meshPowerLoss {p_pitch:.3} W");
}

/// Fills every pair in contact with D_n = c / (tan^2(phi) N) (N pairs in
/// contact), so that tan^2(phi) sum D_n = c at every phase, and zero
/// tractions.
fn constant_damping_mesh(params: &ModelParameters, c: f64) -> MeshModel {
    let mut mesh = gearpair::gear::mesh_model_from_gear(params).unwrap();
    let tan = mesh.operating_pressure_angle.tan();
    for p in mesh.table.points_mut() {
        let n = p.pair_count() as f64;
        for q in p.pairs.iter_mut().filter(|q| q.in_contact) {
            q.damping = c / (tan * tan * n);
            q.sliding_traction = 0.0;
            q.rolling_traction = 0.0;
        }
    }
    mesh
}

/// With dampingModel 0 and the same zeta the dynamics reproduces the
/// constant-damping result: an EHL-pitch table whose zeta(t) of eq. (14)
/// is the constant z at every phase (and no tractions) gives, step by step,
/// the dynamic transmission error of dampingModel 0 with zetaConstant = z.
/// Oracle: eq. (11c) with tan^2(phi) sum D_n = 2 z sqrt(k_m m_e) is the
/// classical dashpot of dampingModel 0 (src/dynamics/mod.rs module doc).
/// Tolerance 1e-9 of the DTE's range over the run (the two damping forces
/// are the same product evaluated in a different order; the contact stays
/// on the drive side, where the EHL damper acts - asserted). Written
/// against main's `Dynamics` / `integrator` API.
#[test]
fn constant_zeta_table_reproduces_damping_model_zero() {
    let z = 0.05; // a typical constant mesh damping ratio (Kahraman & Singh 1990 use 0.01-0.1)
    // 500 rpm: mesh frequency 417 Hz, far below the ~2.9 kHz natural
    // frequency, so the teeth stay in drive-side contact. (At 2000 rpm the
    // second mesh harmonic is near resonance and the teeth separate, where
    // the EHL damper is off by design - src/dynamics/mod.rs module doc - and the
    // two models rightly differ.)
    let base = ModelParameters {
        nominal_speed: 500.0 * std::f64::consts::PI / 30.0,
        ..ModelParameters::default()
    };
    let probe = gearpair::gear::mesh_model_from_gear(&base).unwrap();
    let c = 2.0 * z * (probe.mean_stiffness * probe.equivalent_mass).sqrt();
    let mesh = constant_damping_mesh(&base, c);
    let ehl = ModelParameters {
        damping_model: DampingModel::EhlPitch,
        ..base.clone()
    };
    let constant = ModelParameters {
        damping_model: DampingModel::ConstantZeta,
        zeta_constant: z,
        ..base.clone()
    };
    let d_ehl = Dynamics::new(&ehl, mesh.clone()).unwrap();
    let d_const = Dynamics::new(&constant, mesh).unwrap();
    let inputs = Inputs {
        t1: base.nominal_torque,
        t2: base.nominal_torque,
        ..Default::default()
    };
    let mut s_ehl = d_ehl.initial_state(&inputs, 0.0);
    let mut s_const = d_const.initial_state(&inputs, 0.0);
    let (r1, _) = d_ehl.base_radii();
    let period = probe.base_pitch / (r1 * d_ehl.nominal_speeds().0);
    let settings = Settings::new(base.max_step_mesh_fraction);
    let mut stats = Statistics::default();
    let (mut lo, mut hi, mut worst) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
    for step in 0..200 {
        let h = 20.0 * period / 200.0;
        integrator::advance(&d_ehl, &mut s_ehl, &inputs, h, &settings, &mut stats).unwrap();
        integrator::advance(&d_const, &mut s_const, &inputs, h, &settings, &mut stats).unwrap();
        assert_eq!(s_ehl.contact, Contact::Drive, "step {step}");
        let t = (step + 1) as f64 * h;
        let (a, b) = (s_ehl.y[DTE], s_const.y[DTE]);
        lo = lo.min(b);
        hi = hi.max(b);
        worst = worst.max((a - b).abs());
        let (o_ehl, o_const) = (
            d_ehl.outputs(t, &s_ehl, &inputs),
            d_const.outputs(t, &s_const, &inputs),
        );
        assert!((o_ehl.zeta - z).abs() < 1e-12, "zeta output {}", o_ehl.zeta);
        assert_eq!(o_const.zeta, z);
    }
    println!(
        "DTE range {:.4e} m, largest difference {:.3e} m",
        hi - lo,
        worst
    );
    assert!(worst <= 1e-9 * (hi - lo));
}

/// The FMU's calculated parameters zetaMean, zetaMax, zetaMin (Slave, via
/// `dynamics::zeta_statistics`) equal the study command's zeta statistics
/// (`damping::cycle_stats`) for dampingModel 1 at the baseline: the same
/// eq. (14) over the same piecewise-linear table, integrated two ways
/// (trapezoid on the knots vs 8-point Gauss per segment, both exact for a
/// linear function). Tolerance 1e-12 relative.
#[test]
fn fmu_zeta_parameters_equal_the_study() {
    let params = ModelParameters {
        damping_model: DampingModel::EhlPitch,
        ..ModelParameters::default()
    };
    let slave = gearpair::cosim::Slave::new(
        params.clone(),
        Inputs {
            t1: params.nominal_torque,
            t2: params.nominal_torque,
            ..Default::default()
        },
        0.0,
    )
    .expect("slave");
    let calc = slave.calculated();
    let mesh = slave.dynamics().mesh();
    // k_m of eq. (14): the cycle mean of the slave's table (the map's table
    // at the start values, `Dynamics::attach_map`).
    let modal = damping::ModalData {
        mean_stiffness: gearpair::gear::mean_mesh_stiffness(&mesh.table),
        ..damping::ModalData::from_model(mesh, &params)
    };
    let st = damping::cycle_stats(&mesh.table, |p| modal.zeta(DampingModel::EhlPitch, p));
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(b.abs());
    println!(
        "FMU zetaMean {:.6e} zetaMax {:.6e} zetaMin {:.6e}; study {:.6e} {:.6e} {:.6e}",
        calc.zeta_mean, calc.zeta_max, calc.zeta_min, st.mean, st.max, st.min
    );
    assert!(close(calc.zeta_mean, st.mean));
    assert!(close(calc.zeta_max, st.max));
    assert!(close(calc.zeta_min, st.min));
}
