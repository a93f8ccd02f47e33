//! The corpus of real gear pairs (docs/corpus.md): each pair, entered as a
//! user enters it (`tests/corpus_pairs/mod.rs`), initializes with the EHL
//! damping (dampingModel 2) on the default map range derived from its start
//! point, every tooth pass of its operating map converged, and it runs
//! 20 ms with finite outputs.
//!
//! The default suite runs the LK2011 example, stage 1 of the two-stage
//! gearbox, the 23/47 pair with x 0.3/-0.1 and the example with 10 um gear
//! tip relief (about 20 s on 2 busy cores), and stage 2 of the gearbox
//! (`two_stage_stage_2`, about a minute: its map's low-speed, high-torque
//! passes run on 513 nodes); `all_corpus_pairs` (ignored, about a minute)
//! runs every other pair of the corpus:
//! `cargo test --release --test corpus -- --ignored`. The work bound of a
//! pass that does not converge is checked on stage 2's slowest, hottest,
//! most loaded corner with its Newton solves capped
//! (`a_pass_that_does_not_converge_ends_within_its_work_budget`).

mod corpus_pairs;

use corpus_pairs::CorpusPair;
use gearpair::cosim::Slave;
use gearpair::ehl::EhlOptions;
use gearpair::mesh::damping::{
    DampingError, PASS_LOAD_TOLERANCE, PASS_RESIDUAL_TOLERANCE, PassOptions,
};
use gearpair::mesh::operating_map::{MapOptions, MapRange, OperatingMap};
use gearpair::mesh::pipeline;
use gearpair::model::param_spec::start_inputs;

/// The pairs of the default suite.
const REQUIRED: [&str; 4] = [
    "LK2011 example",
    "two-stage, stage 1",
    "23/47 shifted",
    "example, 10 um gear tip relief",
];

/// Stage 2 of the two-stage gearbox, its own test (docs/corpus.md).
const STAGE_2: &str = "two-stage, stage 2";

/// Communication step and steps of the run (20 ms).
const STEP: f64 = 1.0e-4;
const STEPS: usize = 200;

/// Initializes `pair` as the FMU does and checks its map and a 20 ms run.
///
/// Oracles: the map range is the one derived from the start point
/// (`pipeline::map_range`, docs/fmu.md "Operating map"); every node has a
/// pass; every step of every pass ended within the tolerances the pass
/// solves to (`PassOptions::default`: `PASS_RESIDUAL_TOLERANCE` 1e-4 on the
/// scaled complementarity residual, `PASS_LOAD_TOLERANCE` 1e-6 on the load
/// balance; the Newton solve of `ehl::reynolds` returns a step only when
/// both hold), so a pass that accepted an unconverged step fails here; the
/// outputs of the run are finite and the mesh carries load (the pair is in
/// contact under its own torque).
fn check(pair: &CorpusPair) {
    let p = &pair.params;
    let name = pair.name;
    let derived = pipeline::map_range(p).unwrap_or_else(|e| panic!("{name}: map range: {e}"));
    let mut slave = Slave::new(p.clone(), start_inputs(p), 0.0)
        .unwrap_or_else(|e| panic!("{name} ({}): initialization failed: {e}", pair.source));
    let map = slave.dynamics().map().expect("dampingModel 2 builds a map");
    assert_eq!(map.range, derived.collapsed(), "{name}: the derived range");
    // A pass per node, and a gear-driven one per node unless the pair is its
    // own exchange (docs/damping.md, "Four quadrants").
    let n = map.node_count();
    assert!(
        map.reports.len() == n || map.reports.len() == 2 * n,
        "{name}: {} passes for {n} nodes",
        map.reports.len()
    );
    for (i, r) in map.reports.iter().enumerate() {
        let at = map.node_point(i);
        assert!(r.steps > 0, "{name}: node {at:?} ran no step");
        assert!(
            r.max_residual <= PASS_RESIDUAL_TOLERANCE,
            "{name}: node {at:?}: residual {:.3e} > {PASS_RESIDUAL_TOLERANCE:e}",
            r.max_residual
        );
        assert!(
            r.max_load_error <= PASS_LOAD_TOLERANCE,
            "{name}: node {at:?}: load error {:.3e} > {PASS_LOAD_TOLERANCE:e}",
            r.max_load_error
        );
    }
    let mut peak_force = 0.0f64;
    for k in 0..STEPS {
        let t = k as f64 * STEP;
        slave
            .do_step(t, STEP)
            .unwrap_or_else(|e| panic!("{name}: step at {t:.4} s: {}", e.message));
        let o = slave.outputs();
        for (label, x) in [
            ("omega1", o.omega1),
            ("meshForce", o.mesh_force),
            ("meshDamping", o.mesh_damping),
            ("zeta", o.zeta),
            ("meshPowerLoss", o.mesh_power_loss),
            ("meshLossEnergy", o.mesh_loss_energy),
            ("centralFilm", o.central_film),
        ] {
            assert!(x.is_finite(), "{name}: {label} = {x} at {t:.4} s");
        }
        peak_force = peak_force.max(o.mesh_force.abs());
    }
    assert!(peak_force > 0.0, "{name}: the mesh never carried load");
}

fn pairs_named(names: &[&str]) -> Vec<CorpusPair> {
    let all = corpus_pairs::pairs();
    for n in names {
        assert!(all.iter().any(|p| p.name == *n), "no corpus pair {n}");
    }
    all.into_iter()
        .filter(|p| names.contains(&p.name))
        .collect()
}

#[test]
fn required_corpus_pairs_initialize_converge_and_run() {
    for pair in pairs_named(&REQUIRED) {
        check(&pair);
    }
}

/// Every other pair of the corpus (docs/corpus.md; ignored: about a
/// minute).
#[test]
#[ignore]
fn all_corpus_pairs() {
    for pair in corpus_pairs::pairs() {
        if !REQUIRED.contains(&pair.name) && pair.name != STAGE_2 {
            check(&pair);
        }
    }
}

/// Stage 2 of the two-stage gearbox (30/60, 1000 rpm, 600 N m) on its
/// derived range 250-2000 rpm, 90-900 N m, 25-75 degC: the map's corner at
/// 250 rpm, 900 N m, 75 degC (Moes M up to about 230, L about 5) converges
/// with the Newton solver's watchdog (`ehl::reynolds`, docs/ehl.md
/// sec. 3).
#[test]
fn two_stage_stage_2() {
    check(&pairs_named(&[STAGE_2])[0]);
}

/// A pass that does not converge ends within its work budget
/// (`damping::pass_work_budget`, docs/damping.md "Work bound"): stage 2's
/// corner (250 rpm, 900 N m, 75 degC) as a one-node map, with every Newton
/// solve capped at 25 iterations. The first step after the SAP needs more
/// than that from every start and at every split (measured: with the
/// default budget the pass ends not converged on 513, 1025 and 2049
/// nodes), so no retry can converge; with a budget of 2 Newton iterations
/// per a-priori step the retries stop at the budget. The initialization
/// fails with an error that names the parameter to change (ehlNodes for a
/// one-node map, `operating_map::node_failure`), the operating point, and
/// the work spent, at most the budget. Oracle: the work bound's definition
/// (the counts in the message), not a time. (No physical case of the
/// corpus fails; the physical failure found, stage 2 at 1 rpm, fails at
/// the SAP beyond the grid cap after minutes, docs/corpus.md.)
#[test]
fn a_pass_that_does_not_converge_ends_within_its_work_budget() {
    let mut p = pairs_named(&[STAGE_2])[0].params.clone();
    p.nominal_speed = 250.0 * corpus_pairs::RPM;
    p.nominal_torque = 900.0;
    p.oil_temperature = 75.0 + corpus_pairs::CELSIUS;
    let range = MapRange::point(p.nominal_speed, p.nominal_torque, p.oil_temperature);
    let pass = pipeline::pass_options(&p);
    let options = MapOptions {
        threads: 1,
        pass: PassOptions {
            ehl: EhlOptions {
                max_iterations: 25,
                ..pass.ehl
            },
            work_multiple: 2.0,
            ..pass
        },
        ..MapOptions::default()
    };
    let e = match OperatingMap::build(&p, &range, &options) {
        Ok(_) => panic!("the capped pass converged: find a case that does not"),
        Err(e) => e,
    };
    let DampingError::Parameter { field, reason, .. } = &e else {
        panic!("{e:?}")
    };
    assert_eq!(*field, "ehlNodes", "{e}");
    for part in [
        "250.0 rpm, 900.0 N m, 75.00 degC",
        "raise ehlNodes",
        "work budget (",
    ] {
        assert!(reason.contains(part), "{part:?} missing in: {reason}");
    }
    // "work budget (W of B Newton iterations ...)": W <= B.
    let counts = reason.split("work budget (").nth(1).unwrap_or_default();
    let mut words = counts.split(' ');
    let work: usize = words
        .next()
        .and_then(|w| w.parse().ok())
        .expect("work count");
    assert_eq!(words.next(), Some("of"));
    let budget: usize = words.next().and_then(|w| w.parse().ok()).expect("budget");
    assert!(work <= budget && budget > 0, "work {work}, budget {budget}");
}
