//! Timing of the EHL damping initialization (`pipeline::initialize`,
//! what `fmi2Instantiate`/`Slave::new` runs for dampingModel 1 and 2):
//! the load table plus one transient tooth pass at the default grid
//! (129 nodes, Courant 2 after the load breaks graded to 8 elsewhere).
//! The target was under 1 s; the operating map (benches/operating_map.rs)
//! needs it far below.
//!
//! Run: `cargo bench --bench damping_init` (plain Instant loop, no criterion).

use gearpair::mesh::pipeline;
use gearpair::model::params::{DampingModel, ModelParameters};
use std::hint::black_box;
use std::time::Instant;

/// Repetitions per measurement (each is ~1 s).
const REPS: usize = 3;

fn main() {
    for rpm in [500.0, 2000.0] {
        for model in [DampingModel::EhlPitch, DampingModel::EhlFull] {
            let p = ModelParameters {
                nominal_speed: rpm * std::f64::consts::PI / 30.0,
                damping_model: model,
                ..ModelParameters::default()
            };
            let mut best = f64::INFINITY;
            let mut steps = 0;
            for _ in 0..REPS {
                let t0 = Instant::now();
                let pass = black_box(pipeline::initialize(black_box(&p)).unwrap()).pass;
                best = best.min(t0.elapsed().as_secs_f64());
                steps = pass.map(|q| q.steps).unwrap_or(0);
            }
            println!(
                "pipeline::initialize {rpm:>6.0} rpm {model:?}: best of {REPS} {:>8.1} ms ({steps} EHL steps)",
                best * 1e3
            );
        }
    }
}
