//! Timing of the mesh-table build that runs at FMU initialization
//! (well under 50 ms at the default 400 samples).
//!
//! Run: `cargo bench --bench mesh_table` (plain Instant loop, no criterion).

use gearpair::gear::{ComplianceTable, GearPair, build_mesh_table, mesh_model_from_gear};
use gearpair::model::params::{ModelParameters, StiffnessModel};
use std::hint::black_box;
use std::time::Instant;

/// Repetitions per measurement.
const REPS: usize = 200;

fn time<F: FnMut()>(name: &str, mut f: F) {
    f(); // warm-up
    let t0 = Instant::now();
    for _ in 0..REPS {
        f();
    }
    let per = t0.elapsed().as_secs_f64() / REPS as f64;
    println!("{name:<48} {:>9.3} ms", per * 1e3);
}

fn main() {
    let p = ModelParameters::default();
    let g = GearPair::new(&p).unwrap();
    time("GearPair::new", || {
        black_box(GearPair::new(black_box(&p)).unwrap());
    });
    time("ComplianceTable (refined PEM, 513 nodes)", || {
        black_box(ComplianceTable::new(&g, StiffnessModel::PotentialEnergy));
    });
    time("ComplianceTable (simple PEM, 513 nodes)", || {
        black_box(ComplianceTable::new(
            &g,
            StiffnessModel::SimplePotentialEnergy,
        ));
    });
    let simple = ModelParameters {
        stiffness_model: StiffnessModel::SimplePotentialEnergy,
        ..p.clone()
    };
    time("build_mesh_table (simple PEM, 400 samples)", || {
        black_box(build_mesh_table(&g, &simple, 300.0, 400).unwrap());
    });
    for samples in [100, 400, 1600] {
        time(&format!("build_mesh_table ({samples} samples)"), || {
            black_box(build_mesh_table(&g, &p, 300.0, samples).unwrap());
        });
    }
    time("mesh_model_from_gear (defaults)", || {
        black_box(mesh_model_from_gear(&p).unwrap());
    });
    let t = build_mesh_table(&g, &p, 300.0, 400).unwrap();
    let n = 1_000_000;
    let t0 = Instant::now();
    let mut acc = 0.0;
    for i in 0..n {
        acc += t.eval(black_box(i as f64 * 1.37e-5)).stiffness;
    }
    black_box(acc);
    println!(
        "{:<48} {:>9.1} ns",
        "MeshTable::eval",
        t0.elapsed().as_secs_f64() / n as f64 * 1e9
    );
}
