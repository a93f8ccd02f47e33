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
//! the test states the accuracy of the default substep (1/200) instead. The substep is set by the mesh fraction alone (natural-
//! period bound switched off) and halved from 1/25 to 1/400 of the mesh
//! period; the error is measured against a 1/3200 run. Oracle: the order of
//! classical RK4 (4; Hairer, Norsett & Wanner, Solving ODEs I, sec. II.1),
//! which the event location is designed to keep.

use gearpair::dynamics::integrator::{Settings, Statistics, advance};
use gearpair::dynamics::{DTE, DTE_RATE, Dynamics};
use gearpair::mesh::pipeline;
use gearpair::model::io::Inputs;
use gearpair::model::params::{DampingModel, ModelParameters, StiffnessModel};

/// Mesh cycles simulated.
const CYCLES: f64 = 20.0;
/// Communication steps per mesh cycle (host steps do not align with substeps).
const COMM_PER_CYCLE: f64 = 7.0;

fn run(fraction: f64, stiffness_model: StiffnessModel) -> (Vec<(f64, f64)>, Statistics) {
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
    let settings = Settings {
        mesh_fraction: fraction,
        natural_fraction: 1.0,
        ..Settings::new(fraction)
    };
    let mut stats = Statistics::default();
    let h = mesh_period / COMM_PER_CYCLE;
    let mut out = Vec::new();
    for _ in 0..(CYCLES * COMM_PER_CYCLE) as usize {
        advance(&dynamics, &mut st, &inputs, h, &settings, &mut stats).unwrap();
        out.push((st.y[DTE], st.y[DTE_RATE]));
    }
    (out, stats)
}

/// Runs the halving sequence; returns (max |dte error| per fraction, DTE scale).
fn errors(model: StiffnessModel) -> (Vec<f64>, f64) {
    let (reference, ref_stats) = run(1.0 / 3200.0, model);
    println!(
        "{model:?}: reference 1/3200: {} substeps, {} events",
        ref_stats.substeps, ref_stats.events
    );
    let scale = reference.iter().map(|p| p.0.abs()).fold(0.0, f64::max);
    println!("fraction | max |dte error| [m] | relative | observed order | events");
    let mut errors = Vec::new();
    for n in [25.0, 50.0, 100.0, 200.0, 400.0] {
        let (r, stats) = run(1.0 / n, model);
        let err = r
            .iter()
            .zip(reference.iter())
            .map(|(a, b)| (a.0 - b.0).abs())
            .fold(0.0, f64::max);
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
fn default_substep_is_accurate_on_the_pem_table() {
    let (errors, scale) = errors(StiffnessModel::PotentialEnergy);
    // The default 1/200 is within 1e-6 of the DTE amplitude.
    assert!(
        errors[3] / scale < 1e-6,
        "1/200 error {:.3e} of the DTE",
        errors[3] / scale
    );
}
