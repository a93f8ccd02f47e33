//! Cost of the four quadrants (docs/damping.md, "Four quadrants"): the
//! default operating map of the example pair (`pipeline::build_map`) and
//! one doStep of 1e-4 s with the full EHL damping and the speed-held drive
//! in each quadrant (forward drive, forward coast, reverse drive, reverse
//! coast at +-2000 rpm, +-300 N m), after 20 ms of settling.
//!
//! Run: `cargo bench --bench quadrants` (plain `Instant` loops, wall time;
//! on a shared machine the figures are upper bounds). Instruction counts,
//! which do not depend on the machine's load:
//! `valgrind --tool=callgrind --toggle-collect='*Slave*do_step*' target/release/deps/quadrants-*`
//! (doSteps only; `QUADRANTS_SKIP_MAP=1` skips the map build) and
//! `--toggle-collect='*build_map*'` (the map build).

use gearpair::cosim::Slave;
use gearpair::mesh::pipeline;
use gearpair::model::io::Inputs;
use gearpair::model::params::{DampingModel, DriveMode, DriveParameters, ModelParameters};
use std::hint::black_box;
use std::time::Instant;

const RPM: f64 = std::f64::consts::PI / 30.0;
/// doSteps timed per quadrant.
const STEPS: usize = 2000;

fn params(rpm: f64, torque: f64) -> ModelParameters {
    ModelParameters {
        damping_model: DampingModel::EhlFull,
        nominal_speed: rpm * RPM,
        nominal_torque: torque,
        drive: DriveParameters {
            mode: DriveMode::SpeedHeld,
            ..DriveParameters::default()
        },
        ..ModelParameters::default()
    }
}

fn main() {
    if std::env::var_os("QUADRANTS_SKIP_MAP").is_none() {
        let p = params(2000.0, 300.0);
        let t = Instant::now();
        let map = pipeline::build_map(&p).expect("map");
        println!(
            "default map of the example: {} passes, {} EHL steps, {:.2} s wall",
            map.passes,
            map.steps,
            t.elapsed().as_secs_f64()
        );
    }
    let h = 1.0e-4;
    for (rpm, torque) in [
        (2000.0, 300.0),
        (2000.0, -300.0),
        (-2000.0, -300.0),
        (-2000.0, 300.0),
    ] {
        let p = params(rpm, torque);
        let inputs = Inputs {
            t1: torque,
            t2: torque * f64::from(p.z2) / f64::from(p.z1),
            reference_speed: rpm * RPM,
            ..Inputs::default()
        };
        let mut s = Slave::new(p, inputs, 0.0).expect("slave");
        for _ in 0..200 {
            let t = s.time();
            s.do_step(t, h).expect("step");
        }
        let t0 = Instant::now();
        for _ in 0..STEPS {
            let t = s.time();
            black_box(s.do_step(t, h).expect("step"));
        }
        println!(
            "{rpm:+.0} rpm, {torque:+.0} N m: {:.2} us per doStep of {h} s",
            t0.elapsed().as_secs_f64() / STEPS as f64 * 1e6
        );
    }
}
