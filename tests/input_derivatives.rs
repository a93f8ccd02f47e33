//! Input interpolation (fmi2SetRealInputDerivatives, first order) and the
//! output derivatives (fmi2GetRealOutputDerivatives), on the slave
//! (`cosim` module docs, "Input derivatives").
//!
//! Oracles:
//! - a linear input u(t) = u0 + u' t given as (u0, u') to steps of 1 ms
//!   gives the state that steps of 1 us with u set to its exact value at
//!   each step's midpoint give (the midpoint rule is exact for a linear
//!   input; both differ from the exact solution by O(piece^2)): within 1 %
//!   of the same input held over each 1 ms step, whose error is O(h);
//! - the output derivatives equal central differences of the outputs over
//!   +-20 ns along the trajectory (to 2e-4 relative: the difference's
//!   truncation, which the kinks of the piecewise-linear k(s) make O(dt),
//!   and round-off).

use gearpair::cosim::Slave;
use gearpair::model::io::{Inputs, Outputs};
use gearpair::model::params::{DampingModel, DriveMode, LoadMode, LoadParameters, ModelParameters};

fn params(load: LoadMode) -> ModelParameters {
    let mut p = ModelParameters {
        damping_model: DampingModel::ConstantZeta,
        load: LoadParameters {
            mode: load,
            ..Default::default()
        },
        ..Default::default()
    };
    p.drive.mode = DriveMode::Torque;
    p
}

fn start_inputs(p: &ModelParameters) -> Inputs {
    let ratio = p.z1 as f64 / p.z2 as f64;
    Inputs {
        t1: 300.0,
        t2: 300.0 / ratio,
        reference_speed: p.nominal_speed,
        flange_speed: p.nominal_speed * ratio,
        ..Default::default()
    }
}

/// The state after `end` seconds with the inputs u(t) = u0 + rate t:
/// `Given` hands (u0, rate) to steps of `h`; `Midpoint` sets u at each
/// step's midpoint (held over the step); `Held` sets u at each step's
/// start (held). The flange angle follows its speed (F2) in all three.
#[derive(Clone, Copy, PartialEq)]
enum Feed {
    Given,
    Midpoint,
    Held,
}

fn run(load: LoadMode, rate: Inputs, feed: Feed, h: f64, end: f64) -> Outputs {
    let p = params(load);
    let u0 = start_inputs(&p);
    let mut s = Slave::new(p, u0, 0.0).unwrap();
    let n = (end / h).round() as usize;
    let at = |t: f64| {
        let mut u = u0.advanced(&rate, t);
        // The flange angle at t of a flange whose speed ramps: the integral.
        u.flange_angle = u0.flange_speed * t + 0.5 * rate.flange_speed * t * t;
        u
    };
    if feed == Feed::Given {
        s.set_input_rates(rate).unwrap();
    }
    for k in 0..n {
        let t = k as f64 * h;
        match feed {
            Feed::Given => {
                // The host sets the values at each point (as it must for the
                // angle, which the FMU re-bases the twist on) and keeps the rates.
                s.set_inputs(at(t)).unwrap();
            }
            Feed::Midpoint => {
                let mut u = at(t + 0.5 * h);
                u.flange_angle = at(t).flange_angle;
                u.flange_speed = at(t + 0.5 * h).flange_speed;
                s.set_inputs(u).unwrap();
            }
            Feed::Held => s.set_inputs(at(t)).unwrap(),
        }
        s.do_step(s.time(), h).unwrap();
    }
    s.outputs()
}

fn check(load: LoadMode, rate: Inputs, what: &str) {
    let end = 5.0e-3;
    let reference = run(load, rate, Feed::Midpoint, 1.0e-6, end);
    let given = run(load, rate, Feed::Given, 1.0e-3, end);
    let held = run(load, rate, Feed::Held, 1.0e-3, end);
    let constant = run(load, Inputs::zero(), Feed::Held, 1.0e-3, end);
    for (name, f) in [
        ("omega1", (|o: &Outputs| o.omega1) as fn(&Outputs) -> f64),
        ("dte", |o| o.dte),
        ("loadTorque", |o| o.load_torque),
    ] {
        if load == LoadMode::Torque && name == "loadTorque" {
            continue; // T2, constant
        }
        let e_given = (f(&given) - f(&reference)).abs();
        let e_held = (f(&held) - f(&reference)).abs();
        let effect = (f(&reference) - f(&constant)).abs();
        println!(
            "{what}, {name}: reference {:.9e}, derivatives given {e_given:.3e} off, held {e_held:.3e} off \
             (the ramp's own effect {effect:.3e})",
            f(&reference)
        );
        assert!(
            e_given <= 0.01 * e_held,
            "{what}: {name} with the derivatives {e_given:e} off, held {e_held:e}"
        );
    }
}

/// A pinion torque ramping at 2e4 N m/s (300 -> 400 N m in 5 ms), torque mode.
#[test]
fn a_torque_ramp_given_as_a_derivative_is_followed_within_each_step() {
    let rate = Inputs {
        t1: 2.0e4,
        ..Inputs::zero()
    };
    check(LoadMode::Torque, rate, "T1 ramp");
}

/// The flange at the far end of the shaft accelerating at 2000 rad/s^2
/// (loadMode 1): its speed ramps, its angle follows a parabola.
#[test]
fn an_accelerating_flange_given_as_a_derivative_is_followed_within_each_step() {
    let rate = Inputs {
        flange_speed: 2.0e3,
        ..Inputs::zero()
    };
    check(LoadMode::Shaft, rate, "flange ramp");
}

/// The output derivatives against central differences of the outputs along
/// the trajectory, mid-run (2 ms, teeth in contact), with input rates set.
#[test]
fn output_derivatives_are_the_rates_of_the_outputs() {
    for (load, drive) in [
        (LoadMode::Shaft, DriveMode::Torque),
        (LoadMode::Torque, DriveMode::SpeedHeld),
    ] {
        let mut p = params(load);
        p.drive.mode = drive;
        let u0 = start_inputs(&p);
        let mut s = Slave::new(p, u0, 0.0).unwrap();
        let rate = Inputs {
            t1: 1.0e4,
            t2: -3.0e3,
            reference_speed: 50.0,
            flange_speed: 500.0,
            ..Inputs::zero()
        };
        s.set_input_rates(rate).unwrap();
        // The host's flange angle follows the ramping flange speed; it is
        // set at every communication point (the FMU re-bases the twist on it).
        let angle = |t: f64| u0.flange_speed * t + 0.5 * rate.flange_speed * t * t;
        let step = |s: &mut Slave, dt: f64| {
            let mut u = s.inputs();
            u.flange_angle = angle(s.time());
            s.set_inputs(u).unwrap();
            s.do_step(s.time(), dt).unwrap();
        };
        for _ in 0..20 {
            step(&mut s, 1.0e-4);
        }
        // Outputs at t, t + dt and t + 2 dt: the central difference of the
        // outer two against the derivatives at the middle.
        let dt = 2.0e-8;
        let mut mid = s.clone();
        step(&mut mid, dt);
        let mut after = mid.clone();
        step(&mut after, dt);
        let rates = mid.output_rates();
        let (a, b) = (s.outputs(), after.outputs());
        for (name, f) in [
            ("phi1", (|o: &Outputs| o.phi1) as fn(&Outputs) -> f64),
            ("phi2", |o| o.phi2),
            ("omega1", |o| o.omega1),
            ("omega2", |o| o.omega2),
            ("dte", |o| o.dte),
            ("loadedTransmissionError", |o| o.loaded_transmission_error),
            ("driveTorque", |o| o.drive_torque),
            ("loadTorque", |o| o.load_torque),
            ("driveWork", |o| o.drive_work),
            ("loadWork", |o| o.load_work),
            ("meshLossEnergy", |o| o.mesh_loss_energy),
        ] {
            let difference = (f(&b) - f(&a)) / (2.0 * dt);
            let derivative = f(&rates);
            let scale = derivative.abs().max(difference.abs()).max(1e-12);
            println!("{name}: derivative {derivative:.9e}, central difference {difference:.9e}");
            assert!(
                (derivative - difference).abs() <= 2e-4 * scale,
                "{name}: {derivative:e} against the central difference {difference:e}"
            );
        }
        // Outputs without a derivative are NaN (the FMI layer names them).
        assert!(rates.mesh_force.is_nan() && rates.zeta.is_nan());
    }
}
