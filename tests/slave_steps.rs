//! The slave is accurate for any communication step a host chooses, and a
//! non-finite state stops a step with the state left at the last good point.

use gearpair::cosim::Slave;
use gearpair::model::io::Inputs;
use gearpair::model::params::{DampingModel, ModelParameters};

fn params(fraction: f64) -> ModelParameters {
    ModelParameters {
        damping_model: DampingModel::ConstantZeta,
        max_step_mesh_fraction: fraction,
        ..Default::default()
    }
}

/// DTE and pinion speed at t = 10 ms with host step `h`.
fn end_state(fraction: f64, h: f64) -> (f64, f64, f64) {
    let p = params(fraction);
    let inputs = Inputs {
        t1: 300.0,
        t2: 250.0,
        ..Default::default()
    }; // unbalanced: the pair accelerates
    let mut s = Slave::new(p, inputs, 0.0).unwrap();
    let end = 0.01;
    let n = (end / h).round() as usize;
    for i in 0..n {
        // Host times as t0 + i h (FMI hosts do so), the last one exactly `end`.
        let t = i as f64 * h;
        let step = if i + 1 == n { end - t } else { h };
        s.do_step(s.time(), step).unwrap();
        assert!((s.time() - (t + step)).abs() <= 1e-15);
    }
    let o = s.outputs();
    (o.dte, o.omega1, o.theta1)
}

#[test]
fn result_does_not_depend_on_the_host_step() {
    let (q_ref, w_ref, th_ref) = end_state(1.0 / 1600.0, 1.0e-4);
    println!("host step | dte - ref [m] | omega1 - ref [rad/s] | theta1 - ref [rad]");
    for h in [1.0e-3, 1.0e-4, 3.7e-5, 1.0e-6] {
        let (q, w, th) = end_state(1.0 / 200.0, h);
        println!(
            "{h:9.1e} | {:.3e} | {:.3e} | {:.3e}",
            q - q_ref,
            w - w_ref,
            th - th_ref
        );
        // The default 1/200 substep is within ~4e-7 of the DTE scale of a
        // 1/3200 run (dynamics_convergence); the host step only changes how
        // the substeps are cut. Bound: 1e-5 of the DTE (~8e-5 m here).
        assert!(
            (q - q_ref).abs() < 1e-5 * q_ref.abs(),
            "h = {h}: dte {q} vs {q_ref}"
        );
        // omega1's vibratory part is ~2e-3 of its mean (~0.5 rad/s); the same
        // 1e-5 relative bound on it is ~2e-8 of the mean speed.
        assert!(
            (w - w_ref).abs() < 2e-8 * w_ref.abs(),
            "h = {h}: omega1 {w} vs {w_ref}"
        );
    }
}

#[test]
fn non_finite_state_stops_the_step_at_the_last_good_point() {
    let p = params(1.0 / 200.0);
    let mut s = Slave::new(
        p,
        Inputs {
            t1: 300.0,
            t2: 300.0,
            ..Default::default()
        },
        0.0,
    )
    .unwrap();
    s.do_step(0.0, 1.0e-4).unwrap();
    let before = s.outputs();
    // A finite but absurd torque: the accelerations overflow to infinity.
    s.set_inputs(Inputs {
        t1: 1.0e308,
        t2: -1.0e308,
        ..Default::default()
    })
    .unwrap();
    let e = s.do_step(1.0e-4, 1.0e-4).unwrap_err();
    assert!(e.message.contains("non-finite"), "{}", e.message);
    assert_eq!(e.last_successful_time, 1.0e-4, "no substep was good");
    assert_eq!(s.time(), e.last_successful_time);
    let after = s.outputs();
    assert_eq!(
        before.dte.to_bits(),
        after.dte.to_bits(),
        "state must stay at the last good point"
    );
    assert!(after.omega1.is_finite());
}

/// A state beyond the physical bounds (`dynamics` module docs,
/// "Unphysical state") ends the step as failed, at the first substep
/// beyond them, with the cause: a pinion torque of 1e5 N m on the free pair
/// (torque mode, no load) accelerates the pinion at T1 / (J1 + J2) = 6.5e6
/// rad/s^2, so its base-circle speed r_b1 w1 passes BASE_SPEED_LIMIT =
/// 500 m/s at w1 = 500 / r_b1 = 7094 rad/s, after (7094 - 209) / 6.5e6 =
/// 1.06 ms. One step of 10 ms stops there; the state stays readable and
/// within the bound.
#[test]
fn an_unphysical_state_fails_the_step_where_it_is_reached() {
    use gearpair::dynamics::BASE_SPEED_LIMIT;
    use gearpair::model::params::DriveMode;
    let mut p = params(1.0 / 200.0);
    p.drive.mode = DriveMode::Torque;
    let inputs = Inputs {
        t1: 1.0e5,
        t2: 0.0,
        ..Default::default()
    };
    let mut s = Slave::new(p, inputs, 0.0).unwrap();
    let (j1, j2) = s.dynamics().inertias();
    let (r1, r2) = s.dynamics().base_radii();
    let alpha = 1.0e5 / (j1 + j2 * (r1 / r2).powi(2));
    let w0 = s.outputs().omega1;
    let expected = (BASE_SPEED_LIMIT / r1 - w0) / alpha;
    let e = s.do_step(0.0, 1.0e-2).unwrap_err();
    println!("{}", e.message);
    assert!(e.message.contains("unphysical state"), "{}", e.message);
    assert!(e.message.contains("base-circle speed"), "{}", e.message);
    assert!(
        e.message.contains("Likely cause: the input torques"),
        "{}",
        e.message
    );
    // Stopped at the crossing (within the mesh vibration's share of w1 and
    // one substep), not at the end of the 10 ms step.
    assert!(
        (e.last_successful_time / expected - 1.0).abs() < 0.02,
        "stopped at {} s, expected about {expected} s",
        e.last_successful_time
    );
    let o = s.outputs();
    assert!(o.omega1.is_finite() && r1 * o.omega1.abs() <= BASE_SPEED_LIMIT);
}
