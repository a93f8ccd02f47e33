//! Run-time cost of the operating map (docs/damping.md "Operating
//! map at run time"): one re-interpolation of the table in place
//! (`Dynamics::refill`), the right-hand side with dampingLoad 0 and 1, and
//! a 500 -> 4000 rpm run-up of 1 s through the slave with the map and with
//! the frozen single-point table (map range collapsed to the start values).
//!
//! Run: `cargo bench --bench map_runtime` (plain `Instant` loops; on a shared
//! machine the figures are upper bounds).

use gearpair::cosim::Slave;
use gearpair::dynamics::{Contact, Dynamics, PHASE};
use gearpair::mesh::operating_map::OperatingPoint;
use gearpair::mesh::pipeline;
use gearpair::model::io::Inputs;
use gearpair::model::params::{
    DampingLoad, DampingModel, DriveMode, DriveParameters, MapParameters, ModelParameters,
};
use std::hint::black_box;
use std::sync::Arc;
use std::time::Instant;

const RPM: f64 = std::f64::consts::PI / 30.0;

fn params(load: DampingLoad) -> ModelParameters {
    ModelParameters {
        damping_model: DampingModel::EhlFull,
        damping_load: load,
        zeta_additional: 0.02,
        nominal_speed: 500.0 * RPM,
        drive: DriveParameters {
            mode: DriveMode::SpeedHeld,
            ..DriveParameters::default()
        },
        ..ModelParameters::default()
    }
}

fn main() {
    let p = params(DampingLoad::QuasiStatic);
    let t = Instant::now();
    let (mesh, map) = pipeline::initialize_mapped(&p).unwrap();
    println!(
        "initialize_mapped (default map): {:.2} s wall",
        t.elapsed().as_secs_f64()
    );
    let map = Arc::new(map.unwrap());
    let start = pipeline::start_point(&p);
    let mut dynamics = Dynamics::new(&p, mesh).unwrap();
    dynamics.attach_map(map.clone(), &start);

    // --- refill in place, alternating two points ---
    let other = OperatingPoint {
        speed: 2345.0 * RPM,
        torque: 222.0,
        oil_temperature: 331.0,
    };
    let (la, lb) = (map.lookup(&start), map.lookup(&other));
    let n = 200;
    let t = Instant::now();
    for k in 0..n {
        let (l, at) = if k % 2 == 0 {
            (&lb, &other)
        } else {
            (&la, &start)
        };
        dynamics.refill(black_box(l), at);
    }
    println!(
        "refill (re-interpolation of {} knots in place): {:.1} us",
        map.knot_count(),
        t.elapsed().as_secs_f64() / n as f64 * 1e6
    );

    // --- right-hand side, dampingLoad 0 and 1 ---
    for load in [DampingLoad::QuasiStatic, DampingLoad::Dynamic] {
        let pl = params(load);
        let mut d = Dynamics::new(&pl, dynamics.mesh().clone()).unwrap();
        d.attach_map(map.clone(), &start);
        let inputs = Inputs {
            t1: 300.0,
            t2: 300.0,
            reference_speed: pl.nominal_speed,
            ..Inputs::default()
        };
        let st = d.initial_state(&inputs, 0.0);
        let mut y = st.y;
        let pb = d.mesh().base_pitch;
        let n_rhs = if load == DampingLoad::Dynamic {
            200_000
        } else {
            5_000_000
        };
        let t = Instant::now();
        let mut acc = 0.0;
        for i in 0..n_rhs {
            y[PHASE] = (i % 1000) as f64 * 1e-3 * 0.5 * pb;
            acc += d
                .derivatives(black_box(&y), Contact::Drive, 0, &inputs, None)
                .dy[1];
        }
        black_box(acc);
        println!(
            "right-hand side, {load:?}: {:.1} ns per evaluation",
            t.elapsed().as_secs_f64() / n_rhs as f64 * 1e9
        );
    }

    // --- 1 s run-up 500 -> 4000 rpm, map vs frozen ---
    for frozen in [false, true] {
        let mut pr = params(DampingLoad::QuasiStatic);
        if frozen {
            pr.map = MapParameters {
                speed_min: pr.nominal_speed,
                speed_max: pr.nominal_speed,
                torque_min: 300.0,
                torque_max: 300.0,
                oil_temperature_min: pr.oil_temperature,
                oil_temperature_max: pr.oil_temperature,
            };
        }
        let inputs = |rpm: f64| Inputs {
            t1: 300.0,
            t2: 300.0,
            reference_speed: rpm * RPM,
            ..Inputs::default()
        };
        let mut s = Slave::new(pr, inputs(500.0), 0.0).unwrap();
        let h = 1.0e-4;
        let t = Instant::now();
        for k in 0..10_000 {
            let time = s.time();
            s.set_inputs(inputs(500.0 + 3500.0 * k as f64 / 10_000.0))
                .unwrap();
            black_box(s.do_step(time, h).unwrap());
        }
        println!(
            "1 s run-up 500 -> 4000 rpm (h = 1e-4 s), {}: {:.3} s wall, table at {:.0} rpm at the end",
            if frozen { "frozen table" } else { "map" },
            t.elapsed().as_secs_f64(),
            s.table_point().map_or(0.0, |q| q.speed / RPM)
        );
    }
}
