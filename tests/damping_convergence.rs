//! Convergence of zeta's mean and first three harmonics with the EHL grid
//! (nodes) and the tooth pass's time step (Courant number):
//! "under 2% change on refinement".
//!
//! - `default_settings_are_converged_to_two_percent` (default suite): the
//!   baseline (2000 rpm, 300 N m, 50 degC) and the same at 25 degC (the
//!   sharpest pitch-point peak of the study) at the default settings
//!   (`params::DEFAULT_PASS_NODES` = 129, `damping::DEFAULT_COURANT_NUMBER`
//!   = 2 after the load breaks, `DEFAULT_COARSE_COURANT_NUMBER` = 8
//!   elsewhere) against one refinement in time (both Courant numbers
//!   halved) and one in space (257 nodes, same Courant numbers, so dt
//!   halves too). Criterion: the 2% on mean and a1..a3.
//! - `convergence_table` (#[ignore], minutes): the full table of
//!   docs/damping.md, 500 and 2000 rpm, nodes 129..1025, Courant 4..0.5
//!   (uniform steps: coarse = fine Courant number) and the default graded
//!   steps.
//!   `convergence_cold_oil` (#[ignore]): the same at 25 degC, the sharpest
//!   pitch-point peak of the study.
//!   Run with `cargo test --test damping_convergence -- --ignored --nocapture`.
//! - `pass_cost_settings_move_zeta_by_less_than_half_a_percent` (default
//!   suite, ~3 s): the settings that make the pass cheap without refining
//!   or coarsening its grids (the far time-step cap
//!   `DEFAULT_FAR_COURANT_NUMBER` and the pass tolerances
//!   `PASS_RESIDUAL_TOLERANCE`, `PASS_LOAD_TOLERANCE`), each undone in turn
//!   over the 27 passes of the operating map's corners, edge middles and
//!   centre (500, 1414, 4000 rpm x 50, 150, 450 N m x 25, 50, 75 degC).
//!   Criterion: zeta's mean, a1..a3 and max within 0.5% (a quarter of issue
//!   5's 2%, which the whole numerical error must meet).

use gearpair::ehl::EhlOptions;
use gearpair::gear::{self, GearPair};
use gearpair::lubricant::Lubricant;
use gearpair::mesh::damping::{self, CycleStats, ModalData, PassOptions, ToothPass};
use gearpair::model::params::{DEFAULT_PASS_NODES, DampingModel, ModelParameters};

struct Row {
    nodes: usize,
    courant: f64,
    coarse: f64,
    seconds: f64,
    steps: usize,
    stats: CycleStats,
}

/// One tooth pass at the start values of `params` with `options`, filled
/// into the mesh table: zeta's statistics (the damping model of `params`),
/// the pass (for its counts) and its wall time [s].
fn filled_pass(params: &ModelParameters, options: &PassOptions) -> (CycleStats, ToothPass, f64) {
    let g = GearPair::new(params).unwrap();
    let mut model = gear::mesh_model_from_gear(params).unwrap();
    let lub = Lubricant::from_params(params).unwrap();
    let t0 = std::time::Instant::now();
    let pass = damping::tooth_pass(
        &g,
        &model.table,
        &lub,
        params.nominal_speed,
        g.normal_load(params.nominal_torque),
        options,
        &[],
    )
    .expect("tooth pass");
    let seconds = t0.elapsed().as_secs_f64();
    damping::fill_table(&mut model.table, &g, &pass);
    let modal = ModalData::from_model(&model, params);
    let stats = damping::cycle_stats(&model.table, |p| modal.zeta(params.damping_model, p));
    (stats, pass, seconds)
}

/// Uniform steps at `courant`.
fn run(speed_rpm: f64, nodes: usize, courant: f64) -> Row {
    run_at(speed_rpm, 50.0, nodes, (courant, courant))
}

/// (fine, coarse) Courant numbers of the pass.
fn run_at(speed_rpm: f64, oil_temp_c: f64, nodes: usize, (courant, coarse): (f64, f64)) -> Row {
    let params = ModelParameters {
        nominal_speed: speed_rpm * std::f64::consts::PI / 30.0,
        oil_temperature: oil_temp_c + 273.15,
        damping_model: DampingModel::EhlPitch,
        ..ModelParameters::default()
    };
    let options = PassOptions {
        ehl: PassOptions::ehl_options(nodes),
        courant_number: courant,
        coarse_courant_number: coarse,
        // The far cap scales with the coarse one (halved with it); uniform
        // steps (coarse = fine) stay uniform.
        far_courant_number: if coarse > courant {
            coarse * damping::DEFAULT_FAR_COURANT_NUMBER / damping::DEFAULT_COARSE_COURANT_NUMBER
        } else {
            coarse
        },
        ..PassOptions::default()
    };
    let (stats, pass, seconds) = filled_pass(&params, &options);
    Row {
        nodes,
        courant,
        coarse,
        seconds,
        steps: pass.steps,
        stats,
    }
}

fn values(s: &CycleStats) -> [f64; 4] {
    [s.mean, s.harmonics[0], s.harmonics[1], s.harmonics[2]]
}

/// Largest relative change of (mean, a1, a2, a3) from `a` to `b`.
fn change(a: &CycleStats, b: &CycleStats) -> f64 {
    values(a)
        .iter()
        .zip(values(b))
        .map(|(x, y)| ((y - x) / x).abs())
        .fold(0.0, f64::max)
}

fn print_row(speed: f64, r: &Row, reference: &CycleStats) {
    let s = &r.stats;
    println!(
        "| {speed:.0} | {} | {}/{} | {} | {:.3} | {:.5e} | {:.5e} | {:.5e} | {:.5e} | {:.5e} | {:.3} |",
        r.nodes,
        r.courant,
        r.coarse,
        r.steps,
        r.seconds,
        s.mean,
        s.harmonics[0],
        s.harmonics[1],
        s.harmonics[2],
        s.max,
        100.0 * change(reference, s)
    );
}

const HEADER: &str = "| rpm | nodes | Courant fine/coarse | steps | pass [s] | zeta mean | a1 | a2 | a3 | zeta max | max change vs default [%] |\n|---|---|---|---|---|---|---|---|---|---|---|";

/// Convergence criterion: < 2% change of zeta's mean and harmonics on
/// refinement, at the default settings (see the module doc).
#[test]
fn default_settings_are_converged_to_two_percent() {
    let nodes = DEFAULT_PASS_NODES;
    let steps = (
        damping::DEFAULT_COURANT_NUMBER,
        damping::DEFAULT_COARSE_COURANT_NUMBER,
    );
    println!("{HEADER}");
    // The baseline, and 25 degC: the sharpest pitch-point peak of the study.
    for oil in [50.0, 25.0] {
        let default = run_at(2000.0, oil, nodes, steps);
        let finer_time = run_at(2000.0, oil, nodes, (steps.0 / 2.0, steps.1 / 2.0));
        let finer_grid = run_at(2000.0, oil, 2 * (nodes - 1) + 1, steps);
        for r in [&default, &finer_time, &finer_grid] {
            print_row(2000.0, r, &default.stats);
        }
        let dt = change(&default.stats, &finer_time.stats);
        let dx = change(&default.stats, &finer_grid.stats);
        assert!(
            dt < 0.02,
            "{oil} degC: time-step refinement changes zeta by {dt}"
        );
        assert!(
            dx < 0.02,
            "{oil} degC: grid refinement changes zeta by {dx}"
        );
    }
}

/// The convergence criterion applied to a printed row: mean, a1..a3 and the peak
/// zeta within 2% of the default settings' values.
fn assert_within_two_percent(label: &str, r: &Row, reference: &CycleStats) {
    let moved = change(reference, &r.stats);
    let peak = (r.stats.max / reference.max - 1.0).abs();
    assert!(
        moved < 0.02 && peak < 0.02,
        "{label}, {} nodes, Courant {}: zeta mean/harmonics move {:.3}%, zeta max {:.3}% (> 2%)",
        r.nodes,
        r.courant,
        100.0 * moved,
        100.0 * peak
    );
}

/// The convergence table of docs/damping.md (long; see the module doc).
/// Asserted: every refinement or coarsening of the table moves zeta's mean,
/// harmonics and peak by less than the 2% criterion from the default settings.
#[test]
#[ignore]
fn convergence_table() {
    println!("{HEADER}");
    let graded = (
        damping::DEFAULT_COURANT_NUMBER,
        damping::DEFAULT_COARSE_COURANT_NUMBER,
    );
    for speed in [2000.0, 500.0] {
        // Reference: the former default (257 nodes, uniform Courant 2).
        let default = run(speed, 257, damping::DEFAULT_COURANT_NUMBER);
        let reference = default.stats;
        print_row(speed, &default, &reference);
        for nodes in [129, 257, 513] {
            print_row(speed, &run_at(speed, 50.0, nodes, graded), &reference);
        }
        for (nodes, courant) in [
            (129, 2.0),
            (129, 1.0),
            (257, 4.0),
            (257, 1.0),
            (257, 0.5),
            (513, 2.0),
            (513, 1.0),
            (1025, 2.0),
        ] {
            let row = run(speed, nodes, courant);
            print_row(speed, &row, &reference);
            assert_within_two_percent(&format!("{speed} rpm"), &row, &reference);
        }
    }
}

/// The sharpest pitch-point peak of the study (25 degC, 2000 rpm, 300 N m:
/// zeta max / mean ~ 120) at the default and refined settings (long).
/// Asserted: each refinement within the 2% criterion (mean, harmonics, peak).
#[test]
#[ignore]
fn convergence_cold_oil() {
    println!("25 degC\n{HEADER}");
    let default = run_at(2000.0, 25.0, 257, (2.0, 2.0));
    let reference = default.stats;
    print_row(2000.0, &default, &reference);
    for (nodes, courant, coarse) in [
        (257, 1.0, 1.0),
        (513, 2.0, 2.0),
        (513, 1.0, 1.0),
        (129, 2.0, 8.0),
        (257, 2.0, 8.0),
    ] {
        let row = run_at(2000.0, 25.0, nodes, (courant, coarse));
        print_row(2000.0, &row, &reference);
        assert_within_two_percent("25 degC, 2000 rpm", &row, &reference);
    }
}

/// The 27 operating points of `pass_cost_settings_move_zeta_by_less_than_half_a_percent`.
fn map_corner_points() -> Vec<(f64, f64, f64)> {
    let mut points = Vec::new();
    for rpm in [500.0, 1414.0, 4000.0] {
        for torque in [50.0, 150.0, 450.0] {
            for oil in [25.0, 50.0, 75.0] {
                points.push((rpm, torque, oil));
            }
        }
    }
    points
}

/// Zeta's statistics (EhlFull) of one pass at (rpm, N m, degC) with `options`,
/// and the pass's step and Newton counts.
fn pass_stats(
    (rpm, torque, oil): (f64, f64, f64),
    options: &PassOptions,
) -> (CycleStats, usize, usize) {
    let params = ModelParameters {
        nominal_speed: rpm * std::f64::consts::PI / 30.0,
        nominal_torque: torque,
        oil_temperature: oil + 273.15,
        damping_model: DampingModel::EhlFull,
        ..ModelParameters::default()
    };
    let (stats, pass, _) = filled_pass(&params, options);
    (stats, pass.steps, pass.newton_iterations)
}

/// See the module doc. Prints, per setting undone, the largest change of
/// each statistic over the 27 points and the steps and Newton iterations
/// of all passes (the table of docs/damping.md, "Pass time").
#[test]
fn pass_cost_settings_move_zeta_by_less_than_half_a_percent() {
    let default = PassOptions::default();
    let no_far = PassOptions {
        far_courant_number: default.coarse_courant_number,
        ..default
    };
    let tight = PassOptions {
        ehl: EhlOptions {
            residual_tolerance: EhlOptions::default().residual_tolerance,
            load_tolerance: EhlOptions::default().load_tolerance,
            ..default.ehl
        },
        ..default
    };
    let points = map_corner_points();
    let base: Vec<_> = points.iter().map(|&p| pass_stats(p, &default)).collect();
    let total = |rows: &[(CycleStats, usize, usize)]| {
        rows.iter().fold((0, 0), |(s, n), r| (s + r.1, n + r.2))
    };
    let (steps, newton) = total(&base);
    println!(
        "| setting | steps | Newton | mean | a1 | a2 | a3 | max [% change, worst of 27] |\n|---|---|---|---|---|---|---|---|"
    );
    println!("| default | {steps} | {newton} | | | | | |");
    for (label, options) in [
        ("no far cap (coarse cap everywhere)", &no_far),
        ("steady tolerances 1e-6 / 1e-8", &tight),
    ] {
        let rows: Vec<_> = points.iter().map(|&p| pass_stats(p, options)).collect();
        let (steps, newton) = total(&rows);
        let mut worst = [0.0_f64; 5];
        for ((a, ..), (b, ..)) in base.iter().zip(&rows) {
            let va = [
                a.mean,
                a.harmonics[0],
                a.harmonics[1],
                a.harmonics[2],
                a.max,
            ];
            let vb = [
                b.mean,
                b.harmonics[0],
                b.harmonics[1],
                b.harmonics[2],
                b.max,
            ];
            for k in 0..5 {
                worst[k] = worst[k].max((vb[k] / va[k] - 1.0).abs());
            }
        }
        println!(
            "| {label} | {steps} | {newton} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} |",
            100.0 * worst[0],
            100.0 * worst[1],
            100.0 * worst[2],
            100.0 * worst[3],
            100.0 * worst[4]
        );
        for (k, w) in worst.iter().enumerate() {
            assert!(
                *w < 0.005,
                "{label}: statistic {k} (mean, a1, a2, a3, max) moves {:.3}% (> 0.5%)",
                100.0 * w
            );
        }
    }
}
