//! Convergence of the FMU's outputs with the integrator's substep
//! (docs/performance.md, "The substep"): the figures behind the default
//! `maxStepMeshFraction` and the natural-period fraction.
//!
//! Each case runs the dynamics exactly as fmi2DoStep does (`integrator::
//! advance` over communication steps of 1e-4 s, the inputs held), once per
//! substep rule, and compares the outputs sampled at the communication
//! points with a reference run at 1/6400 of the mesh period (natural-period
//! bound off). Errors are the largest over every sample of the run (the
//! start transient included):
//!
//! - dte: |dte - dte_ref| \[nm\] (the DTE's dynamic range, max - min over
//!   the run, is printed as its scale);
//! - force: |meshForce - ref| / the mean mesh force;
//! - omega1: |omega1 - ref| \[rad/s\];
//! - loss: |meshLossEnergy - ref| / ref at the end of the run;
//! - peak: |peakMeshForce - ref| / ref at the end of the run (the largest
//!   |mesh force| at the substep starts: a sampled maximum, which converges
//!   with the square of the substep only).
//!
//! Beside them, the model's own resolution: the same outputs with the mesh
//! table sampled at 800 instead of 400 points per cycle (`meshSamples`), at
//! the reference substep. Run:
//!
//!     cargo run --release --example substep_convergence
//!
//! (a few seconds; the EHL case builds its tooth-pass table first).

use gearpair::dynamics::integrator::{NATURAL_PERIOD_FRACTION, Settings, Statistics, advance};
use gearpair::dynamics::{Contact, Dynamics};
use gearpair::mesh::pipeline;
use gearpair::model::io::Outputs;
use gearpair::model::param_spec::start_inputs;
use gearpair::model::params::{
    DEFAULT_MAX_STEP_MESH_FRACTION, DampingModel, DriveMode, ModelParameters,
};

/// Communication step \[s\] (the soak's and the default experiment's order).
const STEP: f64 = 1.0e-4;
/// Reference substep: 1/6400 of the mesh period.
const REFERENCE: f64 = 6400.0;

struct Case {
    name: &'static str,
    params: ModelParameters,
    /// Simulated time \[s\].
    stop: f64,
}

struct Run {
    samples: Vec<Outputs>,
    stats: Statistics,
    separated: usize,
}

fn run(case: &Case, mesh_samples: usize, mesh_fraction: f64, natural_fraction: f64) -> Run {
    let mut p = case.params.clone();
    p.mesh_samples = mesh_samples;
    let mesh = pipeline::initialize(&p).expect("pipeline").mesh;
    let dynamics = Dynamics::new(&p, mesh).expect("dynamics");
    let inputs = start_inputs(&case.params);
    let mut state = dynamics.initial_state(&inputs, 0.0);
    let settings = Settings {
        mesh_fraction,
        natural_fraction,
        ..Settings::new(mesh_fraction)
    };
    let mut stats = Statistics::default();
    let n = (case.stop / STEP).round() as usize;
    let mut samples = Vec::with_capacity(n);
    let mut separated = 0;
    for i in 0..n {
        advance(&dynamics, &mut state, &inputs, STEP, &settings, &mut stats).expect("step");
        if state.contact != Contact::Drive {
            separated += 1;
        }
        samples.push(dynamics.outputs((i + 1) as f64 * STEP, &state, &inputs));
    }
    Run {
        samples,
        stats,
        separated,
    }
}

/// (dte \[nm\], force / mean force, omega1 \[rad/s\], loss energy relative,
/// peak force relative).
fn errors(run: &Run, reference: &Run) -> [f64; 5] {
    let mean_force = reference.samples.iter().map(|o| o.mesh_force).sum::<f64>()
        / reference.samples.len() as f64;
    let max = |f: &dyn Fn(&Outputs, &Outputs) -> f64| {
        run.samples
            .iter()
            .zip(&reference.samples)
            .map(|(a, b)| f(a, b))
            .fold(0.0, f64::max)
    };
    let (a, b) = (
        run.samples.last().unwrap(),
        reference.samples.last().unwrap(),
    );
    [
        max(&|a, b| (a.dte - b.dte).abs() * 1e9),
        max(&|a, b| (a.mesh_force - b.mesh_force).abs()) / mean_force.abs(),
        max(&|a, b| (a.omega1 - b.omega1).abs()),
        (a.mesh_loss_energy - b.mesh_loss_energy).abs() / b.mesh_loss_energy.abs(),
        (run.stats.max_abs_mesh_force - reference.stats.max_abs_mesh_force).abs()
            / reference.stats.max_abs_mesh_force,
    ]
}

fn row(label: &str, run: &Run, reference: &Run, steps: usize) {
    let [dte, force, omega, loss, peak] = errors(run, reference);
    println!(
        "| {label} | {:.1} | {:.2} | {dte:.2e} | {force:.2e} | {omega:.2e} | {loss:.2e} | {peak:.2e} |",
        run.stats.substeps as f64 / steps as f64,
        run.stats.events as f64 / steps as f64,
    );
}

fn study(case: &Case) {
    let steps = (case.stop / STEP).round() as usize;
    let reference = run(case, 400, 1.0 / REFERENCE, 1.0);
    let mesh = pipeline::initialize(&case.params).expect("pipeline").mesh;
    let dynamics = Dynamics::new(&case.params, mesh).expect("dynamics");
    let (r1, _) = dynamics.base_radii();
    let mesh_period = dynamics.mesh().base_pitch / (r1 * case.params.nominal_speed.abs());
    let dte: Vec<f64> = reference.samples.iter().map(|o| o.dte).collect();
    let (lo, hi) = dte
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &x| {
            (l.min(x), h.max(x))
        });
    println!(
        "\n### {}\n\n{} steps of {STEP} s; reference 1/{REFERENCE} of the mesh period: DTE range {:.1} nm \
         ({:.3} .. {:.3} um), {} of {steps} samples off the drive flanks, {:.2} events per step; \
         mesh period {:.1} us, shortest natural period {:.1} us\n",
        case.name,
        steps,
        (hi - lo) * 1e9,
        lo * 1e6,
        hi * 1e6,
        reference.separated,
        reference.stats.events as f64 / steps as f64,
        mesh_period * 1e6,
        dynamics.shortest_natural_period() * 1e6,
    );
    println!(
        "| substep rule | substeps / step | events / step | dte error [nm] | force error / mean | omega1 error [rad/s] | loss energy error | peak force error |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for n in [25.0, 50.0, 100.0, 200.0, 400.0, 800.0] {
        row(
            &format!("mesh 1/{n}, natural off"),
            &run(case, 400, 1.0 / n, 1.0),
            &reference,
            steps,
        );
    }
    for n in [10.0, 20.0, 40.0, 80.0] {
        row(
            &format!("natural 1/{n}, mesh off"),
            &run(case, 400, 1.0, 1.0 / n),
            &reference,
            steps,
        );
    }
    for n in [25.0, 50.0, 100.0, 200.0] {
        let default = if n == 1.0 / DEFAULT_MAX_STEP_MESH_FRACTION {
            " (default)"
        } else {
            ""
        };
        row(
            &format!(
                "mesh 1/{n} + natural 1/{}{default}",
                1.0 / NATURAL_PERIOD_FRACTION
            ),
            &run(case, 400, 1.0 / n, NATURAL_PERIOD_FRACTION),
            &reference,
            steps,
        );
    }
    row(
        "mesh 1/50 + natural 1/20",
        &run(case, 400, 1.0 / 50.0, 1.0 / 20.0),
        &reference,
        steps,
    );
    row(
        "model: meshSamples 800 (reference substep)",
        &run(case, 800, 1.0 / REFERENCE, 1.0),
        &reference,
        steps,
    );
}

fn main() {
    let base = ModelParameters {
        damping_model: DampingModel::ConstantZeta,
        ..ModelParameters::default_experiment()
    };
    let soak = Case {
        name: "soak: the default experiment with dampingModel 0 (zeta 0.05, speed-held drive, 300 N m, 2000 rpm)",
        params: base.clone(),
        stop: 0.05,
    };
    let ehl_params = ModelParameters::default_experiment();
    let ehl = Case {
        name: "default experiment: dampingModel 2, zetaAdditional 0.02",
        params: ehl_params,
        stop: 0.05,
    };
    // Contact loss: torque-driven at the primary resonance (f_n = 2880 Hz,
    // 3456 rpm; docs/frequency_response.md): the teeth leave the drive
    // flanks in every mesh cycle (backlash corners as located events).
    let light = ModelParameters {
        damping_model: DampingModel::ConstantZeta,
        nominal_speed: 3450.0 * std::f64::consts::PI / 30.0,
        drive: gearpair::model::params::DriveParameters {
            mode: DriveMode::Torque,
            ..Default::default()
        },
        ..ModelParameters::default_experiment()
    };
    let rattle = Case {
        name: "contact loss at the primary resonance: dampingModel 0, zeta 0.05, torque-driven, 300 N m, 3450 rpm",
        params: light,
        stop: 0.1,
    };
    let fast_params = ModelParameters {
        nominal_speed: 6000.0 * std::f64::consts::PI / 30.0,
        ..base.clone()
    };
    let fast = Case {
        name: "high speed: the soak's case at 6000 rpm (the mesh bound sets the substep)",
        params: fast_params,
        stop: 0.05,
    };
    for case in [&soak, &rattle, &ehl, &fast] {
        study(case);
    }
}
