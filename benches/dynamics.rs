//! Benchmarks of the physics core:
//! ns per right-hand-side evaluation, wall time of one do_step over a 1e-4 s
//! communication step, CPU time to simulate 1 s of the baseline inside the
//! core (target: >= 20x faster than real time on one core), Slave::new time.
//!
//! Run: `cargo bench --bench dynamics`. Plain `Instant` loops; CPU time of
//! this thread from /proc/thread-self/schedstat (Linux; ns on the CPU), so
//! the real-time factor is not spoiled by other processes on a shared machine.

use gearpair::cosim::Slave;
use gearpair::dynamics::integrator::{Settings, Statistics, advance};
use gearpair::dynamics::{Contact, Dynamics, PHASE};
use gearpair::model::io::Inputs;
use gearpair::model::mesh_model::MeshModel;
use gearpair::model::mesh_table::MeshTable;
use gearpair::model::params::{DampingModel, ModelParameters};
use std::hint::black_box;
use std::time::Instant;

/// CPU time of the calling thread \[s\] (None where /proc is not available).
/// Simulated time of the real-time-factor measurement \[s\].
const SIMULATED_SECONDS: usize = 5;

fn thread_cpu_seconds() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = text.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

fn baseline(model: DampingModel) -> (ModelParameters, Inputs) {
    let p = ModelParameters {
        damping_model: model,
        ..Default::default()
    };
    let inputs = Inputs {
        t1: 300.0,
        t2: 300.0 * p.z2 as f64 / p.z1 as f64,
        ..Default::default()
    };
    (p, inputs)
}

/// The mesh model's table (gear load distribution + EHL damping) resampled
/// to 400 knots per segment scale (the `mesh_samples` default) with an extra
/// 5 % stiffness ripple and synthetic D_n, tractions: a table of the real
/// one's size whose cost does not depend on the EHL solution.
fn dense_table(p: &ModelParameters, mesh: &MeshModel) -> Dynamics {
    const KNOTS: usize = 400;
    const RIPPLE: f64 = 0.05;
    let pb = mesh.base_pitch;
    let jumps: Vec<f64> = mesh
        .table
        .knots()
        .collect::<Vec<_>>()
        .windows(2)
        .filter(|w| w[0].0 == w[1].0)
        .map(|w| w[0].0)
        .collect();
    let mut bounds = vec![0.0];
    bounds.extend(jumps);
    bounds.push(pb);
    let mut knots = Vec::new();
    for w in bounds.windows(2) {
        let n = ((w[1] - w[0]) / pb * KNOTS as f64).ceil() as usize;
        for i in 0..=n {
            let s = if i == n {
                w[1]
            } else {
                w[0] + (w[1] - w[0]) * i as f64 / n as f64
            };
            // Left limit at the segment end: evaluate just inside.
            let mut pt = mesh.table.eval(if i == n { s.next_down() } else { s });
            pt.stiffness *= 1.0 + RIPPLE * (2.0 * std::f64::consts::PI * s / pb).sin();
            for q in pt.pairs.iter_mut().filter(|q| q.in_contact) {
                q.damping = 5.0e3;
                q.sliding_traction = 10.0;
                q.rolling_traction = 1.0;
            }
            knots.push((s, pt));
        }
    }
    let table = MeshTable::new(pb, knots).unwrap();
    Dynamics::new(
        p,
        MeshModel {
            table,
            ..mesh.clone()
        },
    )
    .unwrap()
}

fn main() {
    println!(
        "gearpair dynamics benchmarks (mesh model: gear load-distribution table + EHL damping table)"
    );
    // --- Slave::new ---
    let (p, inputs) = baseline(DampingModel::ConstantZeta);
    let n_new = 200;
    let t = Instant::now();
    for _ in 0..n_new {
        black_box(Slave::new(p.clone(), inputs, 0.0).unwrap());
    }
    println!(
        "Slave::new (dampingModel 0: load-distribution table): {:.1} us",
        t.elapsed().as_secs_f64() / n_new as f64 * 1e6
    );

    for (model, dense) in [
        (DampingModel::ConstantZeta, false),
        (DampingModel::EhlFull, false),
        (DampingModel::EhlFull, true),
    ] {
        let (p, inputs) = baseline(model);
        let slave = Slave::new(p.clone(), inputs, 0.0).unwrap();
        let dense_dynamics = dense.then(|| dense_table(&p, slave.dynamics().mesh()));
        let dynamics = dense_dynamics.as_ref().unwrap_or(slave.dynamics());
        let label = if dense {
            format!("{model:?} (400-knot table)")
        } else {
            format!("{model:?}")
        };
        let model = &label;
        // --- RHS ---
        let mut y = slave.state().y;
        let pb = dynamics.mesh().base_pitch;
        let n_rhs = 20_000_000usize;
        let t = Instant::now();
        let mut acc = 0.0;
        for i in 0..n_rhs {
            // Sweep the phase through the first segment (no wrapping cost).
            y[PHASE] = (i % 1000) as f64 * 1e-3 * 0.5 * pb;
            let dy = dynamics
                .derivatives(black_box(&y), Contact::Drive, 0, &inputs, None)
                .dy;
            acc += dy[1];
        }
        let ns = t.elapsed().as_secs_f64() / n_rhs as f64 * 1e9;
        black_box(acc);
        println!("{model}: right-hand side: {ns:.1} ns per evaluation");

        // --- do_step over 1e-4 s (the Slave, its own mesh table) ---
        if !dense {
            let mut s = slave.clone();
            let h = 1.0e-4;
            let n_steps = 2000;
            let t = Instant::now();
            for _ in 0..n_steps {
                let time = s.time();
                black_box(s.do_step(time, h).unwrap());
            }
            println!(
                "{model}: do_step(h = 1e-4 s): {:.1} us wall per call",
                t.elapsed().as_secs_f64() / n_steps as f64 * 1e6
            );
        }

        // --- 1 s of the baseline inside the core ---
        let mut st = *slave.state();
        let settings = Settings::new(p.max_step_mesh_fraction);
        let mut stats = Statistics::default();
        let cpu0 = thread_cpu_seconds();
        let t = Instant::now();
        // 5 s simulated (the CPU clock here may tick at 4 ms), reported per second.
        for _ in 0..SIMULATED_SECONDS * 10_000 {
            advance(dynamics, &mut st, &inputs, 1.0e-4, &settings, &mut stats).unwrap();
        }
        let per_second = 1.0 / SIMULATED_SECONDS as f64;
        let wall = t.elapsed().as_secs_f64() * per_second;
        let cpu = cpu0.and_then(|c| thread_cpu_seconds().map(|d| (d - c) * per_second));
        println!(
            "{model}: 1 s of the baseline (2000 rpm, 300 N m): {:.1} ms wall, {} CPU -> {:.1}x real time (CPU); \
             {} substeps, {} events, {} RHS evaluations per s ({:.0} ns per RHS incl. stepping)",
            wall * 1e3,
            cpu.map(|c| format!("{:.1} ms", c * 1e3))
                .unwrap_or_else(|| "n/a".into()),
            1.0 / cpu.unwrap_or(wall),
            stats.substeps / SIMULATED_SECONDS as u64,
            stats.events / SIMULATED_SECONDS as u64,
            stats.rhs_evaluations / SIMULATED_SECONDS as u64,
            cpu.unwrap_or(wall) / (stats.rhs_evaluations as f64 * per_second) * 1e9
        );
    }
}
