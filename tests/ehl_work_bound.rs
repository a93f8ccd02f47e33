//! The work bound of a tooth pass (docs/damping.md, "Work bound"): every
//! Newton iteration of a pass, converged or not, over all its retries
//! (starts, implicit Euler, step splits, continuation, finer grids), is
//! counted against a budget fixed before the pass from its own a-priori
//! size (`damping::pass_work_budget`), and a pass that spends it stops with
//! `EhlError::WorkBudget`, which no retry catches. The assertions are on
//! the work counts, never on time.

use gearpair::ehl::EhlError;
use gearpair::gear::{self, GearPair};
use gearpair::lubricant::Lubricant;
use gearpair::mesh::damping::{self, DampingError, PASS_WORK_MULTIPLE, PassOptions, ToothPass};
use gearpair::mesh::operating_map::{MapOptions, MapRange, OperatingMap};
use gearpair::mesh::pipeline;
use gearpair::model::params::{DampingModel, ModelParameters};

fn example() -> ModelParameters {
    ModelParameters {
        damping_model: DampingModel::EhlPitch,
        ..ModelParameters::default()
    }
}

/// The example's tooth pass at its start values with `options`.
fn pass(params: &ModelParameters, options: &PassOptions) -> Result<ToothPass, DampingError> {
    let g = GearPair::new(params).unwrap();
    let model = gear::mesh_model_from_gear(params).unwrap();
    let lub = Lubricant::from_params(params).unwrap();
    damping::tooth_pass(
        &g,
        &model.table,
        &lub,
        params.nominal_speed,
        g.normal_load(params.nominal_torque),
        options,
        &[],
    )
}

/// A converging pass stays inside its budget, and its work counts at
/// least the iterations of its converged steps (oracle: the definition of
/// the work, every Newton iteration on the a-priori grid counted once).

#[test]
fn a_converging_pass_stays_inside_its_budget() {
    let params = example();
    let options = pipeline::pass_options(&params);
    let p = pass(&params, &options).expect("the example's pass converges");
    assert!(p.work_budget > 0);
    assert!(
        p.work >= p.newton_iterations,
        "{} < {}",
        p.work,
        p.newton_iterations
    );
    assert!(p.work <= p.work_budget, "{} > {}", p.work, p.work_budget);
    // Measured headroom (docs/damping.md): the example's pass uses about 3%
    // of the budget; a tenth of it is the bound asserted here.
    assert!(
        10 * p.work <= p.work_budget,
        "the example's pass used {} of its {} budget",
        p.work,
        p.work_budget
    );
}

/// With a budget of a fifth of the work the converging pass took, the
/// example's pass runs out of work: it stops with `WorkBudget` at no more
/// than its budget (`pass_work_budget` is linear in the multiple, to the
/// integer rounding), on its a-priori grid (the budget error is not
/// retried on a finer one).
#[test]
fn a_pass_out_of_work_stops_within_its_budget() {
    let params = example();
    let options = pipeline::pass_options(&params);
    let full = pass(&params, &options).expect("the example's pass converges");
    // A budget of a fifth of the converged pass's work.
    let tiny = PassOptions {
        work_multiple: PASS_WORK_MULTIPLE * 0.2 * full.work as f64 / full.work_budget as f64,
        ..options
    };
    let e = pass(&params, &tiny).expect_err("the pass runs out of work");
    let DampingError::Ehl { source, nodes, .. } = &e else {
        panic!("expected an EHL failure, got {e:?}")
    };
    let EhlError::WorkBudget { work, budget } = **source else {
        panic!("expected the work budget to stop the pass, got {source:?}")
    };
    // Linear in the multiple (to the integer rounding).
    let expected = 0.2 * full.work as f64;
    assert!(
        (budget as f64 - expected).abs() <= 1.0,
        "{budget} vs {expected}"
    );
    assert!(work <= budget, "{work} > {budget}");
    assert_eq!(*nodes, full.nodes, "a finer grid was tried");
}

/// A map whose pass runs out of work fails with a message that names the
/// parameter to change and the work budget; on a one-node map at the
/// start point the parameter is ehlNodes (`node_failure`), the same for
/// one and two threads.
#[test]
fn a_map_out_of_work_names_the_parameter() {
    let params = example();
    let point = pipeline::start_point(&params);
    let range = MapRange::point(point.speed, point.torque, point.oil_temperature);
    for threads in [1, 2] {
        let options = MapOptions {
            threads,
            pass: PassOptions {
                work_multiple: 0.1,
                ..pipeline::pass_options(&params)
            },
            ..MapOptions::default()
        };
        let e = OperatingMap::build(&params, &range, &options).expect_err("out of work");
        let DampingError::Parameter { field, reason, .. } = &e else {
            panic!("{e:?}")
        };
        assert_eq!(*field, "ehlNodes", "{e}");
        assert!(reason.contains("work budget"), "{reason}");
        assert!(reason.contains("raise ehlNodes (now 129)"), "{reason}");
        // The one remedy of a node inside the range is named once.
        assert_eq!(reason.matches("raise ehlNodes").count(), 1, "{reason}");
    }
}
