//! Work and memory are bounded by design (docs/robustness.md, "Bounded work
//! and memory"):
//! - the operating map's cost (passes x EHL nodes x phase knots) is
//!   estimated from the parameters before anything is built and a map
//!   beyond `MAP_WORK_BUDGET` or `MAP_MEMORY_BUDGET` is refused with a
//!   message naming the parameters (`mesh::operating_map::MapCost`);
//! - one communication step takes at most `MAX_RK4_STEPS_PER_STEP` RK4
//!   steps; a longer one is refused before it starts (the state stays where
//!   it was and the next, shorter step runs) with a message that names the
//!   substep, the period that sets it and the longest step that fits.

use gearpair::cosim::Slave;
use gearpair::mesh::operating_map::{
    MAP_MEMORY_BUDGET, MAP_WORK_BUDGET, MapCost, MapOptions, OperatingMap,
};
use gearpair::mesh::pipeline;
use gearpair::model::error::{DampingError, ModelError};
use gearpair::model::param_spec::start_inputs;
use gearpair::model::params::{DampingModel, ModelParameters};

fn options(p: &ModelParameters) -> MapOptions {
    MapOptions {
        pass: pipeline::pass_options(p),
        ..MapOptions::default()
    }
}

/// The estimate of the default map is the map that is built: 4 speeds x 7
/// torques x 5 temperatures = 140 passes (docs/damping.md, "Operating
/// map"), and the knot estimate is an upper bound of the built phase grid.
/// Its work is 140 default passes; its memory is an upper bound of the
/// built tables' (`OperatingMap::memory_bytes`, the node tables) and within
/// 1.5 times it (the estimate adds the load tables and their phase grids,
/// 2 x 7 tables, and bounds the pitch cluster from above).
#[test]
fn the_estimate_of_the_default_map_is_the_built_map() {
    let p = ModelParameters::default();
    let range = pipeline::map_range(&p).unwrap();
    let cost = MapCost::estimate(&p, &range, &options(&p)).unwrap();
    assert_eq!(
        (cost.speeds, cost.torques, cost.temperatures, cost.passes),
        (4.0, 7.0, 5.0, 140.0)
    );
    assert!((cost.work - 140.0).abs() < 1e-9, "work {}", cost.work);
    let map = OperatingMap::build(&p, &range, &options(&p)).unwrap();
    assert_eq!(map.node_count() as f64, cost.passes);
    assert_eq!(
        (map.speed.len(), map.torque.len(), map.temperature.len()),
        (4, 7, 5)
    );
    assert!(
        (map.knot_count() as f64) <= cost.knots,
        "{} knots built, {} estimated",
        map.knot_count(),
        cost.knots
    );
    let built = map.memory_bytes() as f64;
    assert!(
        cost.bytes >= built && cost.bytes <= 1.5 * built,
        "estimate {} bytes, built {built}",
        cost.bytes
    );
    assert!(cost.work < MAP_WORK_BUDGET && cost.bytes < MAP_MEMORY_BUDGET);
}

fn budget_message(e: ModelError) -> String {
    match e {
        ModelError::Damping(DampingError::Budget { message }) => message,
        other => panic!("not a budget error: {other}"),
    }
}

/// A map beyond the work budget is refused before the first pass: the
/// default ranges with ehlNodes = 1025 are 140 passes of about 90 default
/// passes each ((1025/129)^2 ln 1025 / ln 129); the message names the
/// ranges, the node count and the budget.
#[test]
fn a_map_beyond_the_work_budget_is_refused_before_any_pass() {
    let p = ModelParameters {
        ehl_nodes: 1025,
        ..Default::default()
    };
    let m = budget_message(pipeline::build_map(&p).unwrap_err());
    assert!(
        m.contains("ehlNodes = 1025")
            && m.contains("140 tooth passes")
            && m.contains("budget 2048")
            && m.contains("speedMin..speedMax"),
        "{m}"
    );
    // The same grid on a collapsed map (one pass) is within the budget.
    let mut p = p;
    p.map.speed_min = p.nominal_speed;
    p.map.speed_max = p.nominal_speed;
    p.map.torque_min = p.nominal_torque;
    p.map.torque_max = p.nominal_torque;
    p.map.oil_temperature_min = p.oil_temperature;
    p.map.oil_temperature_max = p.oil_temperature;
    let range = pipeline::map_range(&p).unwrap();
    let cost = MapCost::estimate(&p, &range, &options(&p)).unwrap();
    assert_eq!(cost.passes, 1.0);
    assert!(cost.check(&p, &range).is_ok());
}

/// meshSamples = 10000 (its upper end) over a wide speed range: 15 speeds
/// (1 to 1e4 rad/s at ratio 2: ceil(log2 1e4) = 14 intervals) x 7 x 5 = 525
/// passes of 10,000+ knots of 168 bytes = 0.9 GB, beyond the memory budget; refused by name (the
/// case that aborted a host with meshSamples = 100000 and speedMax =
/// 104720 rad/s; both values are outside their ranges now).
#[test]
fn a_map_beyond_the_memory_budget_is_refused() {
    let mut p = ModelParameters {
        mesh_samples: 10_000,
        ..Default::default()
    };
    p.map.speed_min = 1.0;
    p.map.speed_max = 1.0e4;
    let m = budget_message(pipeline::build_map(&p).unwrap_err());
    assert!(
        m.contains("meshSamples = 10000") && m.contains("memory") && m.contains("(15 nodes)"),
        "{m}"
    );
}

fn constant_zeta() -> ModelParameters {
    ModelParameters {
        damping_model: DampingModel::ConstantZeta,
        ..Default::default()
    }
}

/// A step longer than the work bound is refused before it starts: at 2000
/// rpm with 50 teeth and maxStepMeshFraction = 1/200 the substep is 1/200
/// of the 0.6 ms mesh period, 3 us (the mesh bound, below the natural
/// period's 8.4 us), so a 100 s step needs 3.3e7 substeps (> 2e6). The
/// slave stays at t = 0, the message names the substep rule and the longest
/// step that fits (2e6 x 3 us = 6 s), and a normal step runs afterwards.
#[test]
fn a_step_beyond_the_work_bound_is_refused_and_the_slave_goes_on() {
    let p = ModelParameters {
        max_step_mesh_fraction: 1.0 / 200.0,
        ..constant_zeta()
    };
    let mut s = Slave::new(p.clone(), start_inputs(&p), 0.0).unwrap();
    let e = s.do_step(0.0, 100.0).unwrap_err();
    assert_eq!(e.last_successful_time, 0.0);
    assert_eq!(s.time(), 0.0);
    assert!(
        e.message.contains("maxStepMeshFraction = 0.005")
            && e.message.contains("more than the 2000000")
            && e.message.contains("fits"),
        "{}",
        e.message
    );
    s.do_step(0.0, 1e-4).unwrap();
    // A long step within the bound runs: 0.1 s = 3.3e4 substeps.
    s.do_step(1e-4, 0.1).unwrap();
}

/// Inertias at the small end of their range on the example's stiff mesh
/// give a natural period of ~4e-11 s: a 0.1 ms step needs ~1e8 substeps.
/// The step is refused by the natural-period rule, naming the inertias
/// (the in-range counterpart of J2 = 1e-300, which used to hang).
#[test]
fn a_stiff_pair_is_refused_by_the_natural_period_rule() {
    let p = ModelParameters {
        j1: 1.0e-16,
        j2: 1.0e-16,
        ..constant_zeta()
    };
    let mut s = Slave::new(p.clone(), start_inputs(&p), 0.0).unwrap();
    let e = s.do_step(0.0, 1e-4).unwrap_err();
    assert!(
        e.message.contains("shortest natural period") && e.message.contains("J1, J2"),
        "{}",
        e.message
    );
    assert_eq!(s.time(), 0.0);
}
