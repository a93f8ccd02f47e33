//! Cost of the four quadrants (docs/damping.md, "Four quadrants"): the
//! default operating map of the example pair (`pipeline::build_map`) and
//! one doStep of 1e-4 s with the full EHL damping and the speed-held drive
//! in each quadrant (forward drive, forward coast, reverse drive, reverse
//! coast at +-2000 rpm, +-300 N m), after 20 ms of settling; one refill of
//! the tables in place (`Dynamics::refill`).
//!
//! Run: `cargo bench --bench quadrants` (plain `Instant` loops, wall time;
//! on a shared machine the figures are upper bounds). Instruction counts,
//! which do not depend on the machine's load:
//! `valgrind --tool=callgrind --toggle-collect='*timed_steps*' target/release/deps/quadrants-*`
//! counts the timed doSteps only (`QUADRANTS_SKIP_MAP=1` skips the map
//! build, `QUADRANTS_ONLY=k` runs quadrant k = 0..3 alone,
//! `QUADRANTS_POINT_MAP=1` shrinks each slave's map to the default
//! speedMin .. the quadrant's speed (3 nodes) at its torque and oil
//! temperature: the same look-up, reference speed and steady doStep as on
//! the default map, without its build) and `--toggle-collect='*timed_refills*'` the refills;
//! `QUADRANTS_MAP_ONLY=1` stops after the map and the refills (callgrind
//! without a toggle then counts the map build on all its threads, plus
//! the refills).

use gearpair::cosim::Slave;
use gearpair::dynamics::Dynamics;
use gearpair::mesh::operating_map::{Lookup, OperatingPoint};
use gearpair::mesh::pipeline;
use gearpair::model::io::Inputs;
use gearpair::model::params::{
    DampingModel, DriveMode, DriveParameters, MapParameters, ModelParameters,
};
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

/// Refills timed (callgrind: `--toggle-collect='*timed_refills*'`).
const REFILLS: usize = 200;

/// The timed refills, alternating the points `a` and `b`.
#[inline(never)]
fn timed_refills(d: &mut Dynamics, a: (&Lookup, &OperatingPoint), b: (&Lookup, &OperatingPoint)) {
    for k in 0..REFILLS {
        let (l, at) = if k % 2 == 0 { b } else { a };
        d.refill(black_box(l), at);
    }
}

/// The timed doSteps (a function of its own for callgrind's toggle).
#[inline(never)]
fn timed_steps(s: &mut Slave, h: f64) {
    for _ in 0..STEPS {
        let t = s.time();
        black_box(s.do_step(t, h).expect("step"));
    }
}

fn main() {
    let only: Option<usize> = std::env::var("QUADRANTS_ONLY")
        .ok()
        .and_then(|v| v.parse().ok());
    let point_map = std::env::var_os("QUADRANTS_POINT_MAP").is_some();
    if std::env::var_os("QUADRANTS_SKIP_MAP").is_none() {
        let p = params(2000.0, 300.0);
        let t = Instant::now();
        let (mesh, map) = pipeline::initialize_mapped(&p).expect("map");
        let map = std::sync::Arc::new(map.expect("an EHL model has a map"));
        println!(
            "default map of the example: {} passes, {} EHL steps, {:.2} s wall, {:.1} MB",
            map.passes,
            map.steps,
            t.elapsed().as_secs_f64(),
            map.memory_bytes() as f64 / 1e6
        );
        // Refills of the slave's tables in place, alternating two points.
        let start = pipeline::start_point(&p);
        let mut d = Dynamics::new(&p, mesh).expect("dynamics");
        d.attach_map(map.clone(), &start);
        let other = OperatingPoint {
            speed: 2345.0 * RPM,
            torque: 222.0,
            oil_temperature: 331.0,
        };
        let (la, lb) = (map.lookup(&start), map.lookup(&other));
        let t = Instant::now();
        timed_refills(&mut d, (&la, &start), (&lb, &other));
        println!(
            "refill of the tables in place: {:.1} us",
            t.elapsed().as_secs_f64() / REFILLS as f64 * 1e6
        );
        if std::env::var_os("QUADRANTS_MAP_ONLY").is_some() {
            return;
        }
    }
    let h = 1.0e-4;
    for (k, (rpm, torque)) in [
        (2000.0, 300.0),
        (2000.0, -300.0),
        (-2000.0, -300.0),
        (-2000.0, 300.0),
    ]
    .into_iter()
    .enumerate()
    {
        if only.is_some_and(|o| o != k) {
            continue;
        }
        let mut p = params(rpm, torque);
        if point_map {
            p.map = MapParameters {
                speed_min: MapParameters::default().speed_min,
                speed_max: (rpm * RPM).abs(),
                torque_min: torque.abs(),
                torque_max: torque.abs(),
                oil_temperature_min: p.oil_temperature,
                oil_temperature_max: p.oil_temperature,
            };
        }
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
        timed_steps(&mut s, h);
        println!(
            "{rpm:+.0} rpm, {torque:+.0} N m: {:.2} us per doStep of {h} s",
            t0.elapsed().as_secs_f64() / STEPS as f64 * 1e6
        );
    }
}
