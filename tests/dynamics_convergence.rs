//! Convergence of the two-DOF response with the internal substep.
//!
//! The example pair at the baseline operating point, dampingModel 0
//! (zeta 0.05): the response crosses the table jumps (LPSTC/HPSTC) and
//! separates the teeth, so both kinds of located events are in the run.
//!
//! Two tables. With ISO 6336 stiffness (`stiffnessModel = 1`) k is constant
//! between the located jumps, the right-hand side is smooth between events,
//! and the oracle is the order of RK4. With the default PEM table k(s) is
//! piecewise linear with a kink at each of ~400 knots that the integrator
//! does not locate (only jumps are): the right-hand side is then only C0 at
//! the kinks and the observed order falls towards 2 at fine substeps; for it
//! the tests state the accuracy of 1/200 and of the default substep rule
//! (1/50 of the mesh period and 1/40 of the natural period) instead. The
//! substep is set by the mesh fraction alone (natural-period bound switched
//! off) and halved from 1/25 to 1/400 of the mesh period; the error is
//! measured against a 1/3200 run. Oracle: the order of classical RK4 (4;
//! Hairer, Norsett & Wanner, Solving ODEs I, sec. II.1), which the event
//! location is designed to keep. The outputs' convergence on more cases
//! (the speed-held drive, the EHL damping, contact loss, 6000 rpm) is
//! `examples/substep_convergence.rs` (docs/performance.md, "The substep").

use gearpair::dynamics::integrator::{NATURAL_PERIOD_FRACTION, Settings, Statistics, advance};
use gearpair::dynamics::{DTE, DTE_RATE, Dynamics};
use gearpair::mesh::pipeline;
use gearpair::model::io::Inputs;
use gearpair::model::params::{DampingModel, ModelParameters, StiffnessModel};

/// Mesh cycles simulated.
const CYCLES: f64 = 20.0;
/// Communication steps per mesh cycle (host steps do not align with substeps).
const COMM_PER_CYCLE: f64 = 7.0;

fn run(fraction: f64, stiffness_model: StiffnessModel) -> (Vec<(f64, f64)>, Statistics) {
    let settings = Settings {
        mesh_fraction: fraction,
        natural_fraction: 1.0,
        ..Settings::new(fraction)
    };
    run_with(&settings, stiffness_model)
}

fn run_with(settings: &Settings, stiffness_model: StiffnessModel) -> (Vec<(f64, f64)>, Statistics) {
    let p = ModelParameters {
        damping_model: DampingModel::ConstantZeta,
        zeta_constant: 0.05,
        stiffness_model,
        ..Default::default()
    };
    let mesh = pipeline::initialize(&p).unwrap().mesh;
    let mesh_period = mesh.base_pitch / (mesh.base_radius1 * p.nominal_speed);
    let dynamics = Dynamics::new(&p, mesh).unwrap();
    let inputs = Inputs {
        t1: 300.0,
        t2: 300.0,
        ..Default::default()
    };
    let mut st = dynamics.initial_state(&inputs, 0.0);
    let mut stats = Statistics::default();
    let h = mesh_period / COMM_PER_CYCLE;
    let mut out = Vec::new();
    for _ in 0..(CYCLES * COMM_PER_CYCLE) as usize {
        advance(&dynamics, &mut st, &inputs, h, settings, &mut stats).unwrap();
        out.push((st.y[DTE], st.y[DTE_RATE]));
    }
    (out, stats)
}

/// The largest |dte - dte_ref| of a run against the reference.
fn max_error(run: &[(f64, f64)], reference: &[(f64, f64)]) -> f64 {
    run.iter()
        .zip(reference.iter())
        .map(|(a, b)| (a.0 - b.0).abs())
        .fold(0.0, f64::max)
}

/// The DTE scale of a run: its largest |dte|.
fn scale(run: &[(f64, f64)]) -> f64 {
    run.iter().map(|p| p.0.abs()).fold(0.0, f64::max)
}

/// Runs the halving sequence; returns (max |dte error| per fraction, DTE scale).
fn errors(model: StiffnessModel) -> (Vec<f64>, f64) {
    let (reference, ref_stats) = run(1.0 / 3200.0, model);
    println!(
        "{model:?}: reference 1/3200: {} substeps, {} events",
        ref_stats.substeps, ref_stats.events
    );
    let scale = scale(&reference);
    println!("fraction | max |dte error| [m] | relative | observed order | events");
    let mut errors = Vec::new();
    for n in [25.0, 50.0, 100.0, 200.0, 400.0] {
        let (r, stats) = run(1.0 / n, model);
        let err = max_error(&r, &reference);
        let order = errors.last().map(|&e: &f64| (e / err).log2());
        println!(
            "1/{n:<5} | {err:.3e} | {:.3e} | {} | {}",
            err / scale,
            order
                .map(|o| format!("{o:.2}"))
                .unwrap_or_else(|| "-".into()),
            stats.events
        );
        errors.push(err);
    }
    (errors, scale)
}

#[test]
fn substep_convergence_is_fourth_order() {
    let (errors, _) = errors(StiffnessModel::Iso6336);
    // Observed order between 1/100 and 1/400 (two halvings): RK4 gives 4;
    // we assert >= 3.5 (the asymptotic range starts near 1/100 here).
    let order = (errors[2] / errors[4]).log2() / 2.0;
    assert!(
        order >= 3.5,
        "observed order {order:.2} from 1/100 to 1/400"
    );
}

#[test]
fn substep_of_a_200th_is_accurate_on_the_pem_table() {
    let (errors, scale) = errors(StiffnessModel::PotentialEnergy);
    // 1/200 (natural-period bound off) is within 1e-6 of the DTE amplitude.
    assert!(
        errors[3] / scale < 1e-6,
        "1/200 error {:.3e} of the DTE",
        errors[3] / scale
    );
}

/// The default substep rule (`ModelParameters::default()`'s
/// maxStepMeshFraction 1/50 with the natural-period bound 1/40, which sets
/// the substep at this speed: 8.4 us against 12 us) on the PEM table: within
/// 1e-5 of the DTE amplitude of the 1/3200 run (measured 3.2e-6, 0.3 nm).
#[test]
fn default_substep_rule_is_accurate_on_the_pem_table() {
    let model = StiffnessModel::PotentialEnergy;
    let fraction = ModelParameters::default().max_step_mesh_fraction;
    let settings = Settings::new(fraction);
    assert_eq!(settings.natural_fraction, NATURAL_PERIOD_FRACTION);
    let (reference, _) = run(1.0 / 3200.0, model);
    let (r, stats) = run_with(&settings, model);
    let err = max_error(&r, &reference) / scale(&reference);
    println!(
        "default rule: {} substeps, error {err:.3e} of the DTE",
        stats.substeps
    );
    assert!(err < 1e-5, "default rule error {err:.3e} of the DTE");
}
