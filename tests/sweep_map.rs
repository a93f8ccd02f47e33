//! The EHL sweep through the operating map (src/commands/sweep.rs, module
//! docs "EHL damping"): the sweep's per-speed tables come from one map over
//! its speed range (torque and oil temperature collapsed to one node).
//!
//! `sweep_point_at_a_map_node_equals_the_direct_pass`: the example pair at
//! 300 N m, 50 degC, full model, 550-800 rpm in 6 speeds (the teeth stay in
//! contact there, so the cycle-mean zeta depends on the table only; at
//! 500 rpm the 7th mesh harmonic meets f_n, tests/sweep_cli.rs). The map's
//! speed nodes are 550 and 800 rpm (ratio 1.45 < `DEFAULT_SPEED_RATIO`).
//! Each point is run from the quasi-static equilibrium twice: with the
//! map's table and with a direct tooth pass at its speed
//! (`direct_point_models`, the sweep's former path), the same dynamics,
//! steady-state criterion and samples.
//!
//! - At the nodes the map's table is the node's pass on the map's common
//!   phase grid, so the sweep's zeta_mean equals the direct one to the
//!   table's accuracy: 0.5 % (tests/operating_map.rs,
//!   `grid_point_equals_direct_pass`: the map's phase grid against the
//!   single-point table's own refined knots; docs/damping.md measures
//!   < 0.08 % for the grid alone).
//! - Between the nodes the damping is interpolated in speed: within the
//!   3 % of the map's interpolation-error tolerance on zeta mean (the
//!   measured errors are printed).
//!
//! `map_tables_between_the_nodes_of_the_default_sweep`: the sweep's default
//! range, 500-4500 rpm (5 speed nodes, ratio 1.73), at 300 N m, 50 degC: the
//! map's table against a direct tooth pass at the geometric midpoints of
//! the node intervals (where the cubic's error peaks) and at two quarter
//! points; zeta (eq. 14, the full model) mean, max and the first three
//! harmonics within the map's 3 %, the errors printed.

use gearpair::commands::sweep::{
    Direction, Directions, PointModel, SteadyOptions, SweepConditions, direct_mesh_model,
    direct_point_models, map_mesh_model, point_models, run_point, sweep_map,
};
use gearpair::mesh::damping::{CycleStats, ModalData, cycle_stats};
use gearpair::model::mesh_model::MeshModel;
use gearpair::model::params::DampingModel;

fn conditions() -> SweepConditions {
    SweepConditions {
        from_rpm: 550.0,
        to_rpm: 800.0,
        steps: 6,
        torque_nm: 300.0,
        oil_temp_c: 50.0,
        model: DampingModel::EhlFull,
        directions: Directions::Up,
        threads: 2,
        ..Default::default()
    }
}

/// The point's cycle-mean zeta and separation fraction, run from the
/// quasi-static equilibrium.
fn zeta_mean(model: &PointModel, opts: &SteadyOptions) -> (f64, f64) {
    let start = model.dynamics.initial_state(&model.inputs, 0.0);
    let (point, end) = run_point(model, Direction::Up, start, opts);
    assert!(end.is_some(), "{:?}", point.error);
    (
        point.zeta_mean.expect("measured"),
        point.separation_fraction.expect("measured"),
    )
}

#[test]
fn sweep_point_at_a_map_node_equals_the_direct_pass() {
    let c = conditions();
    let speeds = c.speeds_rpm();
    let map = sweep_map(&c).expect("map");
    let nodes_rpm: Vec<f64> = map
        .speed
        .nodes
        .iter()
        .map(|w| w * 30.0 / std::f64::consts::PI)
        .collect();
    assert_eq!(map.torque.len(), 1, "torque axis collapsed");
    assert_eq!(map.temperature.len(), 1, "temperature axis collapsed");
    let is_node = |rpm: f64| nodes_rpm.iter().any(|n| (n / rpm - 1.0).abs() < 1e-12);
    assert!(is_node(speeds[0]) && is_node(speeds[speeds.len() - 1]));
    let via_map = point_models(&c).expect("models");
    let direct = direct_point_models(&c).expect("models");
    let mut nodes_checked = 0;
    for ((rpm, m), d) in speeds.iter().zip(&via_map).zip(&direct) {
        let (m, d) = (m.as_ref().expect("map model"), d.as_ref().expect("direct"));
        let (ours, sep_ours) = zeta_mean(m, &c.steady);
        let (theirs, sep_theirs) = zeta_mean(d, &c.steady);
        assert_eq!(sep_ours, 0.0, "{rpm} rpm separates (map)");
        assert_eq!(sep_theirs, 0.0, "{rpm} rpm separates (direct)");
        let err = ours / theirs - 1.0;
        let node = is_node(*rpm);
        println!(
            "{rpm} rpm{}: zeta_mean map {ours:.6e}, direct pass {theirs:.6e}, {:+.4} %",
            if node { " (map node)" } else { "" },
            100.0 * err
        );
        let tol = if node { 5e-3 } else { 3e-2 };
        assert!(err.abs() < tol, "{rpm} rpm: {ours} vs {theirs} (tol {tol})");
        nodes_checked += node as usize;
    }
    assert_eq!(nodes_checked, 2);
}

/// zeta statistics of a mesh model's table (eq. 14, its own k_m and m_e).
fn zeta_stats(c: &SweepConditions, model: &MeshModel, rpm: f64) -> CycleStats {
    let params = c.parameters(rpm).expect("parameters");
    let modal = ModalData::from_model(model, &params);
    cycle_stats(&model.table, |p| modal.zeta(c.model, p))
}

#[test]
fn map_tables_between_the_nodes_of_the_default_sweep() {
    let c = SweepConditions {
        threads: 2,
        ..Default::default()
    };
    assert_eq!((c.from_rpm, c.to_rpm, c.torque_nm), (500.0, 4500.0, 300.0));
    let map = sweep_map(&c).expect("map");
    let nodes: Vec<f64> = map
        .speed
        .nodes
        .iter()
        .map(|w| w * 30.0 / std::f64::consts::PI)
        .collect();
    // 500-4500 rpm at the default ratio 2.0 (`DEFAULT_SPEED_RATIO`): 5 nodes.
    assert_eq!(nodes.len(), 5, "{nodes:?}");
    let mut speeds: Vec<f64> = nodes.windows(2).map(|w| (w[0] * w[1]).sqrt()).collect();
    speeds.push(nodes[0] * (nodes[1] / nodes[0]).powf(0.25));
    speeds.push(nodes[3] * (nodes[4] / nodes[3]).powf(0.75));
    let base = direct_mesh_model(
        &SweepConditions {
            model: DampingModel::ConstantZeta,
            ..c.clone()
        },
        c.from_rpm,
    )
    .expect("load table");
    for rpm in speeds {
        let a = zeta_stats(&c, &map_mesh_model(&c, &map, &base, rpm), rpm);
        let b = zeta_stats(&c, &direct_mesh_model(&c, rpm).expect("direct"), rpm);
        let rows = [
            ("mean", a.mean, b.mean),
            ("max", a.max, b.max),
            ("a1", a.harmonics[0], b.harmonics[0]),
            ("a2", a.harmonics[1], b.harmonics[1]),
            ("a3", a.harmonics[2], b.harmonics[2]),
        ];
        let errs: Vec<String> = rows
            .iter()
            .map(|(n, x, y)| format!("{n} {:+.3} %", 100.0 * (x / y - 1.0)))
            .collect();
        println!("{rpm:.0} rpm: {}", errs.join(", "));
        for (n, x, y) in rows {
            assert!(
                (x / y - 1.0).abs() < 0.03,
                "{rpm:.0} rpm, zeta {n}: map {x} vs direct {y}"
            );
        }
    }
}
