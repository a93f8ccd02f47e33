//! The operating map of the EHL damping (src/operating_map.rs).
//!
//! - `interpolation_error_against_direct_passes` (~3 s on an idle machine:
//!   the map and 12 passes): the default map (500-4000 rpm, 50-450 N m, 25-75 degC)
//!   against a direct tooth pass (`damping::tooth_pass` + `fill_table`,
//!   the single-point table) at the off-grid points: three in each
//!   axis (the other two at the start values 2000 rpm / 300 N m / 50 degC)
//!   and three on the diagonal. Tolerances: zeta mean, max and
//!   the first three harmonics within 3%; D_n along the cycle within 5% rms
//!   (per pair slot, rms of the difference over the rms of the direct D_n,
//!   2000 phases). Prints the table of docs/damping.md.
//!   Run: `cargo test --release --test operating_map -- --nocapture`.
//! - `interpolation_error_at_cell_middles`: the same tolerances at the
//!   middle of every cell of each axis and of the eight corner cells of the
//!   map's layout. The former default 3 x 7 x 5 map failed it (zeta max
//!   4.8% off at 841 rpm, 60 N m, 68.75 degC; docs/damping.md); the default
//!   4 x 7 x 5 passes (worst 2.78%).
//! - `map_is_bit_identical_for_any_thread_count`: a small map (2 x 2 x 2
//!   nodes) built with 1 and with 3 worker threads, compared bit for bit.
//! - `grid_point_equals_direct_pass`: at a map node the map's table gives
//!   the direct pass's zeta statistics to the table's accuracy (0.5%: the
//!   map's common phase grid against the single-point table's own refined
//!   knots).
//! - `tracker_refreshes_reports_excursions_once_and_holds_at_standstill`:
//!   the run-time look-up (`MapTracker`).
//! - `point_evaluation_equals_the_interpolated_table`: `eval_point`.
//! - `bad_ranges_are_named_errors_and_a_point_range_is_one_node`.
//!
//! The node spacing of the two error tests can be varied with the environment
//! variables MAP_SPEED_RATIO, MAP_TORQUE_RATIO, MAP_TEMPERATURE_STEP and
//! MAP_COARSE_COURANT (the coarser grids of docs/damping.md).

use gearpair::gear::{self, GearPair};
use gearpair::lubricant::Lubricant;
use gearpair::mesh::damping::{self, CycleStats, ModalData, PassOptions};
use gearpair::mesh::operating_map::{MapOptions, MapRange, OperatingMap, OperatingPoint};
use gearpair::model::mesh_table::{MAX_PAIRS, MeshTable};
use gearpair::model::params::{DampingModel, ModelParameters};

const RPM: f64 = std::f64::consts::PI / 30.0;

fn params_at(op: &OperatingPoint) -> ModelParameters {
    ModelParameters {
        nominal_speed: op.speed,
        nominal_torque: op.torque,
        oil_temperature: op.oil_temperature,
        damping_model: DampingModel::EhlPitch,
        ..ModelParameters::default()
    }
}

/// The single-point table of a direct pass at `op` (what
/// `damping::build_mesh_model` builds at these start values).
fn direct_table(op: &OperatingPoint, pass: &PassOptions) -> MeshTable {
    let p = params_at(op);
    let g = GearPair::new(&p).unwrap();
    let mut model = gear::mesh_model_from_gear(&p).unwrap();
    let lub = Lubricant::from_params(&p).unwrap();
    let tp = damping::tooth_pass(
        &g,
        &model.table,
        &lub,
        op.speed,
        g.normal_load(op.torque),
        pass,
        &[],
    )
    .unwrap();
    damping::fill_table(&mut model.table, &g, &tp);
    model.table
}

/// zeta statistics (eq. 14, pitch radii) of a table, with its own k_m.
fn zeta_stats(table: &MeshTable) -> CycleStats {
    let p = ModelParameters::default();
    let mut modal = ModalData::from_model(&gear::mesh_model_from_gear(&p).unwrap(), &p);
    modal.mean_stiffness = table.period_mean(|q| q.stiffness);
    damping::cycle_stats(table, |q| modal.zeta(DampingModel::EhlPitch, q))
}

/// Largest rms error of D_n over the pair slots, relative to the rms of the
/// direct D_n of that slot (2000 phases).
fn damping_rms_error(map: &MeshTable, direct: &MeshTable) -> f64 {
    let n = 2000;
    let pb = direct.period();
    let mut worst: f64 = 0.0;
    for j in 0..MAX_PAIRS {
        let (mut d2, mut r2) = (0.0, 0.0);
        for i in 0..n {
            let x = pb * (i as f64 + 0.5) / n as f64;
            let a = map.eval(x).pairs[j].damping;
            let b = direct.eval(x).pairs[j].damping;
            d2 += (a - b).powi(2);
            r2 += b * b;
        }
        if r2 > 0.0 {
            worst = worst.max((d2 / r2).sqrt());
        }
    }
    worst
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b) / b
}

/// Off-grid test points of the map (at least three inside the
/// range in each axis and diagonally): three per axis (at 25%, 60% and 90%
/// of the axis in its interpolation variable, ln w1, ln T1 or the
/// temperature, which is never a node of the default axes; the other two
/// axes at the start values 2000 rpm / 300 N m / 50 degC) and three on the
/// diagonal (30%, 55%, 80% of every axis at once).
fn test_points(map: &OperatingMap) -> Vec<(String, OperatingPoint)> {
    let start = OperatingPoint {
        speed: 2000.0 * RPM,
        torque: 300.0,
        oil_temperature: 323.15,
    };
    let r = &map.range;
    let lg = |(a, b): (f64, f64), f: f64| a * (b / a).powf(f);
    let ln = |(a, b): (f64, f64), f: f64| a + f * (b - a);
    let mut pts = Vec::new();
    for f in [0.25, 0.6, 0.9] {
        pts.push((
            "speed".to_string(),
            OperatingPoint {
                speed: lg(r.speed, f),
                ..start
            },
        ));
    }
    for f in [0.25, 0.6, 0.9] {
        pts.push((
            "torque".to_string(),
            OperatingPoint {
                torque: lg(r.torque, f),
                ..start
            },
        ));
    }
    for f in [0.125, 0.4, 0.8] {
        pts.push((
            "oil temperature".to_string(),
            OperatingPoint {
                oil_temperature: ln(r.oil_temperature, f),
                ..start
            },
        ));
    }
    for f in [0.3, 0.55, 0.8] {
        pts.push((
            "diagonal".to_string(),
            OperatingPoint {
                speed: lg(r.speed, f),
                torque: lg(r.torque, f),
                oil_temperature: ln(r.oil_temperature, f),
            },
        ));
    }
    pts
}

/// The off-grid points of the map's own layout, farthest from its nodes:
/// the middle of every cell of each axis (in its interpolation variable:
/// geometric for speed and torque, arithmetic for the temperature; the
/// other two axes at the start values), where a Lagrange interpolant's
/// error peaks whatever the node layout, and the middles of the eight
/// corner cells (first or last cell of every axis at once: one-sided
/// stencils on all three axes).
fn cell_points(map: &OperatingMap) -> Vec<(String, OperatingPoint)> {
    let start = OperatingPoint {
        speed: 2000.0 * RPM,
        torque: 300.0,
        oil_temperature: 323.15,
    };
    let mut pts = Vec::new();
    let geo = |a: f64, b: f64| (a * b).sqrt();
    let ari = |a: f64, b: f64| 0.5 * (a + b);
    // The middle of every cell of each axis, the other two at the start.
    type Cell = (
        &'static str,
        fn(f64, f64) -> f64,
        fn(&mut OperatingPoint, f64),
    );
    let axes: [(&[f64], Cell); 3] = [
        (
            &map.speed.nodes,
            ("speed mid-cell", geo, |p, x| p.speed = x),
        ),
        (
            &map.torque.nodes,
            ("torque mid-cell", geo, |p, x| p.torque = x),
        ),
        (
            &map.temperature.nodes,
            ("oil mid-cell", ari, |p, x| p.oil_temperature = x),
        ),
    ];
    for (nodes, (label, mid, set)) in axes {
        for w in nodes.windows(2) {
            let mut p = start;
            set(&mut p, mid(w[0], w[1]));
            pts.push((label.to_string(), p));
        }
    }
    let ends = |nodes: &[f64], mid: &dyn Fn(f64, f64) -> f64| {
        let n = nodes.len();
        [mid(nodes[0], nodes[1]), mid(nodes[n - 2], nodes[n - 1])]
    };
    for speed in ends(&map.speed.nodes, &geo) {
        for torque in ends(&map.torque.nodes, &geo) {
            for oil_temperature in ends(&map.temperature.nodes, &ari) {
                pts.push((
                    "corner cell".to_string(),
                    OperatingPoint {
                        speed,
                        torque,
                        oil_temperature,
                    },
                ));
            }
        }
    }
    pts
}

/// The default map (node spacing from the environment variables of the
/// module doc), built and timed.
fn default_map() -> (OperatingMap, MapOptions) {
    let env = |k: &str, d: f64| {
        std::env::var(k)
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(d)
    };
    let options = MapOptions {
        speed_ratio: env("MAP_SPEED_RATIO", MapOptions::default().speed_ratio),
        torque_ratio: env("MAP_TORQUE_RATIO", MapOptions::default().torque_ratio),
        temperature_step: env(
            "MAP_TEMPERATURE_STEP",
            MapOptions::default().temperature_step,
        ),
        pass: PassOptions {
            coarse_courant_number: env(
                "MAP_COARSE_COURANT",
                PassOptions::default().coarse_courant_number,
            ),
            ..PassOptions::default()
        },
        ..MapOptions::default()
    };
    let t0 = std::time::Instant::now();
    let map = OperatingMap::build(&ModelParameters::default(), &MapRange::default(), &options)
        .expect("map");
    println!(
        "map: {} x {} x {} nodes, {} knots, {:.2} MB, built in {:.2} s wall",
        map.speed.len(),
        map.torque.len(),
        map.temperature.len(),
        map.knot_count(),
        map.memory_bytes() as f64 / 1e6,
        t0.elapsed().as_secs_f64()
    );
    (map, options)
}

/// The error table of `map` against direct passes at `points` (printed);
/// returns (worst zeta statistic error, worst D_n rms error), relative.
fn error_table(
    map: &OperatingMap,
    options: &MapOptions,
    points: Vec<(String, OperatingPoint)>,
) -> (f64, f64) {
    println!(
        "| axis | speed [rpm] | torque [N m] | oil [degC] | zeta mean [%] | mean err [%] | max err [%] | a1 err [%] | a2 err [%] | a3 err [%] | D_n rms err [%] |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    let mut worst_zeta: f64 = 0.0;
    let mut worst_d: f64 = 0.0;
    for (axis, op) in points {
        let (mt, clamped) = map.table_at(&op);
        assert!(!clamped.any(), "{op:?} is inside the range");
        let dt = direct_table(&op, &options.pass);
        let (a, b) = (zeta_stats(&mt), zeta_stats(&dt));
        let errs = [
            rel(a.mean, b.mean),
            rel(a.max, b.max),
            rel(a.harmonics[0], b.harmonics[0]),
            rel(a.harmonics[1], b.harmonics[1]),
            rel(a.harmonics[2], b.harmonics[2]),
        ];
        let d = damping_rms_error(&mt, &dt);
        println!(
            "| {axis} | {:.0} | {:.1} | {:.2} | {:.4} | {:+.2} | {:+.2} | {:+.2} | {:+.2} | {:+.2} | {:.2} |",
            op.speed / RPM,
            op.torque,
            op.oil_temperature - 273.15,
            100.0 * b.mean,
            100.0 * errs[0],
            100.0 * errs[1],
            100.0 * errs[2],
            100.0 * errs[3],
            100.0 * errs[4],
            100.0 * d
        );
        worst_zeta = errs.iter().fold(worst_zeta, |m, e| m.max(e.abs()));
        worst_d = worst_d.max(d);
    }
    println!(
        "worst zeta error {:.2}%, worst D_n rms error {:.2}%",
        100.0 * worst_zeta,
        100.0 * worst_d
    );
    (worst_zeta, worst_d)
}

#[test]
fn interpolation_error_against_direct_passes() {
    let (map, options) = default_map();
    let (worst_zeta, worst_d) = error_table(&map, &options, test_points(&map));
    assert!(
        worst_zeta < 0.03,
        "zeta statistics off by {worst_zeta} (limit 3%)"
    );
    assert!(worst_d < 0.05, "D_n off by {worst_d} rms (limit 5%)");
}

/// The same tolerances at the middle of every cell and of the
/// corner cells of the map's own layout (`cell_points`), the off-grid
/// points farthest from its nodes. Failed at the former default 3 x 7 x 5
/// layout (zeta max 4.8% off in the corner cell at 841 rpm, 60 N m, 68.75
/// degC); passes with the default 4 speed nodes (worst 2.78%);
/// docs/damping.md, "Operating map".
#[test]
fn interpolation_error_at_cell_middles() {
    let (map, options) = default_map();
    let (worst_zeta, worst_d) = error_table(&map, &options, cell_points(&map));
    assert!(
        worst_zeta < 0.03,
        "zeta statistics off by {worst_zeta} (limit 3%)"
    );
    assert!(worst_d < 0.05, "D_n off by {worst_d} rms (limit 5%)");
}

/// A small map: 1000-2000 rpm, 200-300 N m, 45-50 degC, one cell per axis.
fn small_map(threads: usize) -> OperatingMap {
    let range = MapRange {
        speed: (1000.0 * RPM, 2000.0 * RPM),
        torque: (200.0, 300.0),
        oil_temperature: (318.15, 323.15),
    };
    let options = MapOptions {
        threads,
        ..MapOptions::default()
    };
    OperatingMap::build(&ModelParameters::default(), &range, &options).expect("map")
}

#[test]
fn map_is_bit_identical_for_any_thread_count() {
    let one = small_map(1);
    let three = small_map(3);
    assert_eq!(one.node_count(), 8);
    // PartialEq on f64 fields is bitwise except for NaN (none in a map) and
    // -0.0 == 0.0, so also compare the bits of the interpolated tables.
    assert!(one == three, "maps differ between 1 and 3 threads");
    let op = OperatingPoint {
        speed: 1500.0 * RPM,
        torque: 250.0,
        oil_temperature: 320.0,
    };
    let (a, _) = one.table_at(&op);
    let (b, _) = three.table_at(&op);
    for ((xa, pa), (xb, pb)) in a.knots().zip(b.knots()) {
        assert_eq!(xa.to_bits(), xb.to_bits());
        for (qa, qb) in pa.pairs.iter().zip(pb.pairs.iter()) {
            for (u, v) in qa.reals().iter().zip(qb.reals()) {
                assert_eq!(u.to_bits(), v.to_bits());
            }
        }
        assert_eq!(pa.stiffness.to_bits(), pb.stiffness.to_bits());
    }
}

#[test]
fn grid_point_equals_direct_pass() {
    let map = small_map(0);
    let op = OperatingPoint {
        speed: 2000.0 * RPM,
        torque: 300.0,
        oil_temperature: 323.15,
    };
    let (mt, clamped) = map.table_at(&op);
    assert!(!clamped.any());
    let dt = direct_table(&op, &MapOptions::default().pass);
    let (a, b) = (zeta_stats(&mt), zeta_stats(&dt));
    for (x, y, what) in [
        (a.mean, b.mean, "mean"),
        (a.max, b.max, "max"),
        (a.harmonics[0], b.harmonics[0], "a1"),
        (a.harmonics[1], b.harmonics[1], "a2"),
        (a.harmonics[2], b.harmonics[2], "a3"),
    ] {
        assert!(
            rel(x, y).abs() < 5e-3,
            "{what}: map {x} vs direct {y} at a map node"
        );
    }
}

/// The run-time tracker: it re-interpolates only when the operating point
/// moved by more than its tolerance, reports an excursion once when it
/// starts (not while it lasts), again after a return into the range, and
/// holds the speedMin table at standstill (no NaN; the stated near-zero
/// behaviour).
#[test]
fn tracker_refreshes_reports_excursions_once_and_holds_at_standstill() {
    use gearpair::mesh::operating_map::{MapTracker, TRACK_LOG_TOLERANCE};
    let map = small_map(0);
    let inside = OperatingPoint {
        speed: 1500.0 * RPM,
        torque: 250.0,
        oil_temperature: 320.0,
    };
    let (mut tr, lookup) = MapTracker::new(&map, &inside);
    let mut table = map.template().clone();
    map.fill_at(&lookup, &mut table, None);
    // A change below the tolerance keeps the table; above it refreshes.
    let tiny = OperatingPoint {
        speed: inside.speed * (1.0 + 0.5 * TRACK_LOG_TOLERANCE),
        ..inside
    };
    let u = tr.update(&map, &tiny);
    assert!(u.refresh.is_none() && u.excursion.is_none());
    let moved = OperatingPoint {
        speed: inside.speed * 1.1,
        ..inside
    };
    let u = tr.update(&map, &moved);
    assert!(u.excursion.is_none());
    map.fill_at(
        &u.refresh.expect("moved by 10%: a refresh"),
        &mut table,
        None,
    );
    assert_eq!(table, map.table_at(&moved).0);
    // Standstill: an excursion in speed, reported once, with the value.
    let still = OperatingPoint {
        speed: 0.0,
        ..inside
    };
    let u = tr.update(&map, &still);
    let msg = u.excursion.expect("excursion starts");
    assert!(
        msg.contains("pinion speed") && msg.contains("speedMin"),
        "{msg}"
    );
    map.fill_at(
        &u.refresh.expect("to the edge: a refresh"),
        &mut table,
        None,
    );
    let edge = OperatingPoint {
        speed: map.range.speed.0,
        ..inside
    };
    assert_eq!(table, map.table_at(&edge).0);
    assert_eq!(tr.operating_point(), edge);
    for (_, p) in table.knots() {
        assert!(
            p.pairs
                .iter()
                .all(|q| q.reals().iter().all(|v| v.is_finite()))
        );
    }
    // Still outside (reverse rotation): no second report; the edge is held
    // at the reverse rotation's film (a refresh to -speedMin: the tables
    // follow the direction, docs/damping.md "Four quadrants").
    let reverse = OperatingPoint {
        speed: -10.0,
        ..inside
    };
    let u = tr.update(&map, &reverse);
    assert!(u.excursion.is_none() && u.refresh.is_some());
    assert!(tr.reverse() && tr.operating_point().speed == -map.range.speed.0);
    // Within the hysteresis band about zero the direction is kept (no
    // refresh for a speed dithering about standstill); beyond it, back.
    let band = TRACK_LOG_TOLERANCE * map.range.speed.0;
    for speed in [0.5 * band, -0.5 * band, 0.0] {
        let u = tr.update(&map, &OperatingPoint { speed, ..inside });
        assert!(u.refresh.is_none() && tr.reverse(), "{speed}");
    }
    let u = tr.update(
        &map,
        &OperatingPoint {
            speed: 2.0 * band,
            ..inside
        },
    );
    assert!(u.refresh.is_some() && !tr.reverse());
    // Back inside, then out again in temperature: a new excursion.
    assert!(tr.update(&map, &inside).excursion.is_none());
    let hot = OperatingPoint {
        oil_temperature: 340.0,
        ..inside
    };
    let msg = tr.update(&map, &hot).excursion.expect("new excursion");
    assert!(msg.contains("oil temperature 340.000 K"), "{msg}");
    // A tracker created outside the range reports at its first update.
    let (mut out, _) = MapTracker::new(&map, &still);
    assert!(out.update(&map, &still).excursion.is_some());
}

/// `eval_point` (one phase, no table) is the same arithmetic as
/// `table_at(op).eval(phase)`: bit-identical at 997 phases, jumps and the
/// pitch cluster included.
#[test]
fn point_evaluation_equals_the_interpolated_table() {
    let map = small_map(0);
    let op = OperatingPoint {
        speed: 1234.0 * RPM,
        torque: 222.0,
        oil_temperature: 321.0,
    };
    let (table, _) = map.table_at(&op);
    let lookup = map.lookup(&op);
    let pb = map.period();
    for i in 0..997 {
        let x = pb * i as f64 / 997.0;
        let (a, b) = (map.eval_point(&lookup, x), table.eval(x));
        assert_eq!(a, b, "phase {x}");
    }
}

/// Bad ranges are errors that name the parameter (no pass is run), and a
/// range that collapses to one operating point is a valid one-node map
/// (the frozen single-point table) whose look-ups off the point are
/// reported as clamped.
#[test]
fn bad_ranges_are_named_errors_and_a_point_range_is_one_node() {
    let p = ModelParameters::default();
    let options = MapOptions::default();
    let ok = MapRange::default();
    let cases = [
        (
            MapRange {
                speed: (0.0, 100.0),
                ..ok
            },
            "speedMin",
        ),
        (
            MapRange {
                speed: (300.0, 100.0),
                ..ok
            },
            "speedMax",
        ),
        (
            MapRange {
                torque: (f64::NAN, 100.0),
                ..ok
            },
            "torqueMin",
        ),
        (
            MapRange {
                oil_temperature: (330.0, 320.0),
                ..ok
            },
            "oilTemperatureMax",
        ),
    ];
    for (range, name) in cases {
        let e = OperatingMap::build(&p, &range, &options)
            .expect_err("a bad range")
            .to_string();
        assert!(e.contains(name), "{name}: {e}");
    }
    let point = MapRange::point(2000.0 * RPM, 300.0, 323.15);
    let map = OperatingMap::build(&p, &point, &options).expect("one-node map");
    assert_eq!(map.node_count(), 1);
    let at = OperatingPoint {
        speed: 2000.0 * RPM,
        torque: 300.0,
        oil_temperature: 323.15,
    };
    assert!(!map.lookup(&at).clamped.any());
    let off = OperatingPoint {
        torque: 150.0,
        ..at
    };
    let c = map.lookup(&off).clamped;
    assert!(c.torque && !c.speed && !c.oil_temperature);
    assert_eq!(map.table_at(&off).0, map.table_at(&at).0);
}
