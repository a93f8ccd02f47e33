//! The speed-held drive (`gearpair::dynamics::drive`): its rigid-body response is the
//! analytic second-order one, and it holds the LK2011 baseline at its
//! reference speed where the torque-driven pair wanders.

use gearpair::cosim::Slave;
use gearpair::dynamics::drive::{DriveMode, DriveParameters};
use gearpair::model::io::Inputs;
use gearpair::model::params::{DampingModel, ModelParameters};
use std::f64::consts::PI;

fn speed_held(mut p: ModelParameters) -> ModelParameters {
    p.drive = DriveParameters {
        mode: DriveMode::SpeedHeld,
        ..Default::default()
    };
    p
}

/// Rigid-body speed W (drive eq. D3) of the slave's current state [rad/s].
fn rigid_body_speed(s: &Slave) -> f64 {
    let o = s.outputs();
    s.dynamics().drive().rigid_body_speed(o.omega1, o.omega2)
}

/// Step of the reference speed by Delta at t = 0 (balanced torques, no
/// tractions with ConstantZeta, so eq. D4 has no load on W): with
/// e = w_ref - W, e'' + 2 zeta w e' + w^2 e = 0, e(0) = Delta,
/// e'(0) = -2 zeta w Delta (the damper's step torque), so
/// e(t) = Delta exp(-zeta w t) [cos(w_d t) - (zeta w / w_d) sin(w_d t)],
/// w_d = w sqrt(1 - zeta^2). The mesh force does not act on W (drive module
/// docs), so the only error is the integrator's: bound 1e-6 Delta.
#[test]
fn reference_step_follows_the_analytic_second_order_response() {
    let p = speed_held(ModelParameters {
        damping_model: DampingModel::ConstantZeta,
        ..Default::default()
    });
    let omega_n = p.nominal_speed;
    let delta = 0.05 * omega_n;
    let inputs = Inputs {
        t1: 300.0,
        t2: 300.0 * p.z2 as f64 / p.z1 as f64,
        reference_speed: omega_n + delta,
        ..Default::default()
    };
    let (f, z) = (p.drive.frequency, p.drive.damping_ratio);
    let mut s = Slave::new(p, inputs, 0.0).unwrap();
    let w = 2.0 * PI * f;
    let wd = w * (1.0 - z * z).sqrt();
    let h = 1.0e-4;
    let mut worst: f64 = 0.0;
    for n in 1..=1000 {
        s.do_step(s.time(), h).unwrap();
        let t = n as f64 * h;
        let e = delta * (-z * w * t).exp() * ((wd * t).cos() - z * w / wd * (wd * t).sin());
        let err = (inputs.reference_speed - rigid_body_speed(&s)) - e;
        worst = worst.max(err.abs());
    }
    println!("reference step {delta:.3} rad/s: max |e - e_analytic| = {worst:.3e} rad/s");
    assert!(worst < 1e-6 * delta, "worst {worst}");
}

/// Mean pinion speed and mean rigid-body speed W over the window [t_a,
/// t_b] from the absolute angles (theta + Omega t) at its ends, and the
/// range of the pinion speed in it.
fn mean_speed(s: &mut Slave, h: f64, t_a: f64, t_b: f64) -> (f64, f64, f64, f64, f64) {
    let (o1, o2) = s.dynamics().nominal_speeds();
    let angles = |s: &Slave| {
        let o = s.outputs();
        let (p1, p2) = (o.theta1 + o1 * s.time(), o.theta2 + o2 * s.time());
        (p1, s.dynamics().drive().rigid_body_speed(p1, p2))
    };
    while s.time() < t_a - 0.5 * h {
        s.do_step(s.time(), h).unwrap();
    }
    let a0 = angles(s);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut q_max = s.outputs().dte.abs();
    while s.time() < t_b - 0.5 * h {
        s.do_step(s.time(), h).unwrap();
        let w = s.outputs().omega1;
        lo = lo.min(w);
        hi = hi.max(w);
        q_max = q_max.max(s.outputs().dte.abs());
    }
    let a1 = angles(s);
    let dt = t_b - t_a;
    ((a1.0 - a0.0) / dt, (a1.1 - a0.1) / dt, lo, hi, q_max)
}

/// The LK2011 baseline (EHL full damping, 2000 rpm, 300 N m balanced):
/// torque-driven, the mesh losses and the free rigid-body mode let the speed
/// wander (2000 -> 2064 -> 1916 rpm over 1 s); speed-held, over
/// 0.2 to 0.5 s (after 18 drive time constants of 11 ms):
/// - the mean rigid-body speed W equals the reference to 1e-6 (the spring's
///   integral action leaves no steady-state error, drive D1, D2; the mesh
///   force does not act on W);
/// - the mean pinion speed differs from the mean W only by the change of
///   the DTE q over the window (w1 - W = J2 (r1/r2)^2 q' / (r1 J_eff),
///   drive module docs), bounded by 2 max|q| J2 (r1/r2)^2 / (r1 J_eff dt).
///   At the baseline the teeth may rattle (docs/drivetrain.md), so
///   this bound is of the backlash's size, ~3e-5 relative.
#[test]
fn baseline_speed_is_held_at_the_reference() {
    let base = ModelParameters::default();
    let omega_n = base.nominal_speed;
    let inputs = Inputs {
        t1: 300.0,
        t2: 300.0,
        reference_speed: omega_n,
        ..Default::default()
    };
    let h = 1.0e-4;
    let (t_a, t_b) = (0.2, 0.5);
    let mut held = Slave::new(speed_held(base.clone()), inputs, 0.0).unwrap();
    let (mean, mean_w, lo, hi, q_max) = mean_speed(&mut held, h, t_a, t_b);
    let rpm = 30.0 / PI;
    println!(
        "speed-held: mean pinion speed {:.6} rpm (reference {:.6}), relative error {:.2e}; \
         mean W relative error {:.2e}; pinion speed range {:.3}..{:.3} rpm",
        mean * rpm,
        omega_n * rpm,
        mean / omega_n - 1.0,
        mean_w / omega_n - 1.0,
        lo * rpm,
        hi * rpm
    );
    assert!((mean_w / omega_n - 1.0).abs() < 1e-6, "mean W {mean_w}");
    let (j1, j2) = held.dynamics().inertias();
    let (r1, r2) = held.dynamics().base_radii();
    let share = j2 * (r1 / r2).powi(2) / (j1 + j2 * (r1 / r2).powi(2));
    let bound = 2.0 * q_max * share / (r1 * (t_b - t_a));
    println!("kinematic bound on |mean w1 - mean W|: {bound:.3e} rad/s");
    assert!((mean - mean_w).abs() <= bound, "mean {mean}, W {mean_w}");
    let mut free = Slave::new(base, inputs, 0.0).unwrap();
    let (mean_free, _, _, _, _) = mean_speed(&mut free, h, t_a, t_b);
    println!(
        "torque-driven: mean {:.3} rpm over the same window",
        mean_free * rpm
    );
    // The torque-driven run has left the operating point by more than
    // 10 times the held run's bound (a run saw -4 % within 1 s).
    assert!(
        (mean_free - omega_n).abs() > 10.0 * bound,
        "free {mean_free}"
    );
}
