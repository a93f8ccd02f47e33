//! Build time and memory of the operating map (`mesh::operating_map`,
//! docs/operating_map.md) over the default range (500-4000 rpm, 50-450 N m, 25-75 degC),
//! and the cost of one tooth pass at the default pass options, at the map's
//! corners and centre.
//!
//! Wall time and the CPU time of the whole process (all threads, from
//! /proc/self/stat fields utime + stime, Linux; clock ticks of 10 ms) are
//! printed: on a shared machine the wall time is an upper bound, and
//! CPU / cores is what an idle machine would take.
//!
//! Run: `cargo bench --bench operating_map` (plain Instant loop, no criterion).

use gearpair::gear::{self, GearPair};
use gearpair::lubricant::Lubricant;
use gearpair::mesh::damping::{PassOptions, tooth_pass};
use gearpair::mesh::operating_map::{MapOptions, OperatingMap};
use gearpair::mesh::pipeline;
use gearpair::model::params::ModelParameters;
use std::time::Instant;

/// CPU time of this process, all threads \[s\] (utime + stime of /proc/self/stat).
fn process_cpu() -> f64 {
    let s = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    // Fields after the parenthesised command name: state is field 3; utime 14, stime 15.
    let rest = s.rsplit(')').next().unwrap_or("");
    let f: Vec<&str> = rest.split_whitespace().collect();
    let tick = 100.0; // USER_HZ on Linux
    let v = |i: usize| f.get(i).and_then(|x| x.parse::<f64>().ok()).unwrap_or(0.0);
    (v(11) + v(12)) / tick
}

fn main() {
    const RPM: f64 = std::f64::consts::PI / 30.0;
    let params = ModelParameters::default();
    let g = GearPair::new(&params).unwrap();
    println!("one tooth pass, default pass options (129 nodes, Courant 2 graded to 8):");
    for (rpm, torque, oil) in [
        (500.0, 300.0, 50.0),
        (2000.0, 300.0, 50.0),
        (4000.0, 450.0, 25.0),
        (500.0, 50.0, 75.0),
    ] {
        let p = ModelParameters {
            nominal_speed: rpm * RPM,
            nominal_torque: torque,
            oil_temperature: oil + 273.15,
            ..ModelParameters::default()
        };
        let model = gear::mesh_model_from_gear(&p).unwrap();
        let lub = Lubricant::from_params(&p).unwrap();
        let (c0, w0) = (process_cpu(), Instant::now());
        let reps = 5;
        let mut counts = (0, 0, 0);
        for _ in 0..reps {
            let pass = tooth_pass(
                &g,
                &model.table,
                &lub,
                p.nominal_speed,
                g.normal_load(torque),
                &PassOptions::default(),
                &[],
            )
            .unwrap();
            counts = (pass.steps, pass.newton_iterations, pass.krylov_iterations);
        }
        let (steps, newton, krylov) = counts;
        println!(
            "  {rpm:>5.0} rpm {torque:>4.0} N m {oil:>3.0} degC: {steps} steps, {newton} Newton, {krylov} GMRES iterations, CPU {:.1} ms, wall {:.1} ms per pass",
            (process_cpu() - c0) / reps as f64 * 1e3,
            w0.elapsed().as_secs_f64() / reps as f64 * 1e3
        );
    }
    // The map the FMU builds for the example: its range derived from the
    // start point (pipeline::map_range: 500-4000 rpm, 45-450 N m, 25-75 degC).
    let range = pipeline::map_range(&params).unwrap();
    println!("default map:");
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    // One build on one thread, then REPEATS on all threads: the wall time of
    // a build varies by tens of percent on a shared machine, so the minimum
    // and the median of the repeats are reported.
    const REPEATS: usize = 5;
    let mut walls = Vec::new();
    for (run, threads) in std::iter::once(1)
        .chain(std::iter::repeat_n(0, REPEATS))
        .enumerate()
    {
        let options = MapOptions {
            threads,
            ..MapOptions::default()
        };
        let (c0, w0) = (process_cpu(), Instant::now());
        let map = OperatingMap::build(&params, &range, &options).unwrap();
        let wall = w0.elapsed().as_secs_f64();
        let cpu = process_cpu() - c0;
        let used = if threads == 0 { cores } else { threads };
        if threads == 0 {
            walls.push(wall);
        }
        println!(
            "  build {run}, threads {used}: {} x {} x {} = {} passes ({} EHL steps), {} knots, memory {:.2} MB: wall {:.2} s, CPU {:.2} s",
            map.speed.len(),
            map.torque.len(),
            map.temperature.len(),
            map.node_count(),
            map.steps,
            map.knot_count(),
            map.memory_bytes() as f64 / 1e6,
            wall,
            cpu,
        );
    }
    walls.sort_by(f64::total_cmp);
    println!(
        "  {REPEATS} builds on {cores} threads: wall min {:.2} s, median {:.2} s, max {:.2} s",
        walls[0],
        walls[REPEATS / 2],
        walls[REPEATS - 1]
    );
}
