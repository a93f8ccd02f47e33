//! The drivetrain coupling outputs: absolute angles phi1, phi2
//! since the start, angular accelerations, and no negative zero.

use gearpair::cosim::Slave;
use gearpair::model::io::{Inputs, Outputs};
use gearpair::model::params::{DampingModel, ModelParameters};

fn slave(t1: f64, t2: f64) -> Slave {
    let p = ModelParameters {
        damping_model: DampingModel::ConstantZeta,
        ..Default::default()
    };
    Slave::new(
        p,
        Inputs {
            t1,
            t2,
            ..Default::default()
        },
        0.0,
    )
    .unwrap()
}

fn reals(o: &Outputs) -> [f64; 12] {
    [
        o.omega1,
        o.omega2,
        o.theta1,
        o.theta2,
        o.dte,
        o.mesh_deflection,
        o.mesh_force,
        o.mesh_power_loss,
        o.friction_force,
        o.drive_torque,
        o.phi1,
        o.phi2,
    ]
}

/// phi1 = phi2 = 0 at the start; then the trapezoidal integral of the
/// sampled speeds matches the angle increments (oracle: phi' = w; the
/// trapezoid's error over a step of length h is h^3 |w''| / 12, bounded
/// here by h^3 max|alpha'| / 12 with alpha' estimated from the sampled
/// accelerations, plus 1e-12 rad of round-off).
#[test]
fn absolute_angles_start_at_zero_and_integrate_the_speeds() {
    // Unbalanced torques: the pair accelerates, so phi is not Omega t.
    let mut s = slave(300.0, 250.0);
    let o = s.outputs();
    assert_eq!((o.phi1, o.phi2), (0.0, 0.0));
    let h = 1.0e-5;
    let mut prev = o;
    let mut worst: [f64; 2] = [0.0; 2];
    let mut bound: f64 = 0.0;
    for _ in 0..2000 {
        s.do_step(s.time(), h).unwrap();
        let o = s.outputs();
        let d1 = o.phi1 - prev.phi1 - 0.5 * h * (o.omega1 + prev.omega1);
        let d2 = o.phi2 - prev.phi2 - 0.5 * h * (o.omega2 + prev.omega2);
        worst[0] = worst[0].max(d1.abs());
        worst[1] = worst[1].max(d2.abs());
        let jerk = ((o.angular_acceleration1 - prev.angular_acceleration1).abs())
            .max((o.angular_acceleration2 - prev.angular_acceleration2).abs())
            / h;
        bound = bound.max(h.powi(3) * jerk / 12.0);
        prev = o;
    }
    println!("trapezoid residuals {worst:?}, bound {bound:.3e} (+1e-12)");
    // The largest jerk sample bounds the step's w''' only approximately:
    // a factor 4 of margin on the trapezoid bound.
    assert!(worst[0] <= 4.0 * bound + 1e-12, "{worst:?} vs {bound}");
    assert!(worst[1] <= 4.0 * bound + 1e-12, "{worst:?} vs {bound}");
    // The mesh kinematics: r1 phi1 - r2 phi2 = q - q(0) (the DTE change).
    let (r1, r2) = s.dynamics().base_radii();
    let o = s.outputs();
    let q0 = slave(300.0, 250.0).outputs().dte;
    let lhs = r1 * o.phi1 - r2 * o.phi2;
    assert!(
        (lhs - (o.dte - q0)).abs() < 1e-12 * r1 * o.phi1.abs(),
        "{lhs} vs {}",
        o.dte - q0
    );
}

/// The accelerations are the derivatives of the speeds: the central
/// difference (w(t + h) - w(t - h)) / 2h of the sampled speeds matches
/// alpha(t) to O(h^2) (bound h^2 max|alpha''| / 6 from the sampled
/// accelerations, with a factor 4 of margin as above).
#[test]
fn angular_accelerations_are_the_speed_derivatives() {
    let mut s = slave(300.0, 250.0);
    let h = 2.0e-6;
    let mut samples = vec![s.outputs()];
    for _ in 0..3000 {
        s.do_step(s.time(), h).unwrap();
        samples.push(s.outputs());
    }
    let mut worst: f64 = 0.0;
    let mut bound: f64 = 0.0;
    let mut scale: f64 = 0.0;
    for w in samples.windows(3) {
        // Skip windows with a contact change (the acceleration jumps there).
        if w[0].contact_state != w[2].contact_state || w[0].tooth_pairs != w[2].tooth_pairs {
            continue;
        }
        for (a, b, c, acc) in [
            (
                w[0].omega1,
                w[1].omega1,
                w[2].omega1,
                w[1].angular_acceleration1,
            ),
            (
                w[0].omega2,
                w[1].omega2,
                w[2].omega2,
                w[1].angular_acceleration2,
            ),
        ] {
            let _ = b;
            worst = worst.max(((c - a) / (2.0 * h) - acc).abs());
            scale = scale.max(acc.abs());
        }
        let second = (w[2].angular_acceleration1 - 2.0 * w[1].angular_acceleration1
            + w[0].angular_acceleration1)
            .abs()
            .max(
                (w[2].angular_acceleration2 - 2.0 * w[1].angular_acceleration2
                    + w[0].angular_acceleration2)
                    .abs(),
            )
            / (h * h);
        bound = bound.max(h * h * second / 6.0);
    }
    println!(
        "central difference vs alpha: {worst:.3e} rad/s^2 (bound {bound:.3e}, |alpha| up to {scale:.3e})"
    );
    assert!(scale > 0.0);
    assert!(worst <= 4.0 * bound + 1e-9 * scale, "{worst} vs {bound}");
}

/// No "-0" in a host's CSV (it showed for meshPowerLoss). At the start state the
/// LOA velocity is 0, so the damper torques are -r1 c 0 = -0 and r2 c 0 =
/// +0 and the loss -(w1 (-0) + w2 (+0)) would be -0; every real output
/// must be +0 where it is zero.
#[test]
fn no_negative_zero_in_the_outputs() {
    for (t1, t2) in [(300.0, 300.0), (0.0, 0.0)] {
        let s = slave(t1, t2);
        let o = s.outputs();
        for (k, x) in reals(&o).into_iter().enumerate() {
            assert!(
                !(x == 0.0 && x.is_sign_negative()),
                "output {k} is -0 (T1 = {t1})"
            );
        }
        assert_eq!(o.mesh_power_loss, 0.0);
        assert!(o.mesh_power_loss.is_sign_positive());
    }
}

/// LoadMode::Shaft (`dynamics::flange`): the gear drives, through the
/// shaft, a flange that the host turns at the constant speed Omega2 =
/// Omega1 z1/z2 (flangeAngle = Omega2 t at every communication point). The
/// shaft starts twisted by psi_0 = T2/k_s. Oracles over the window 0.1 to
/// 0.2 s (dt):
/// - moment balance of the rigid pair (eq. D4 of `dynamics::drive` on the
///   gear side; ConstantZeta has no traction torques):
///   mean T_L = T1 r2/r1 - J_g (W(t_b) - W(t_a))/dt with
///   J_g = J1 (r2/r1)^2 + J2 and W the gear-side rigid-body speed, to 1e-9
///   relative (integration error);
/// - no wind-up: mean w2 - Omega2 = (psi_s(t_b) - psi_s(t_a))/dt (F2), and
///   the twist stays within 2 % of psi_0 (the shaft holds the torque), so
///   |mean w2 - Omega2| <= 2 max|psi_s - psi_0| / dt.
#[test]
fn shaft_to_a_flange_at_constant_speed_carries_the_torque() {
    use gearpair::model::params::{LoadMode, LoadParameters};
    let p = ModelParameters {
        damping_model: DampingModel::ConstantZeta,
        load: LoadParameters {
            mode: LoadMode::Shaft,
            ..Default::default()
        },
        ..Default::default()
    };
    let k_s = p.load.shaft_stiffness;
    let omega2 = p.nominal_speed * p.z1 as f64 / p.z2 as f64;
    let t1 = 300.0;
    let t2 = t1 * p.z2 as f64 / p.z1 as f64;
    let mut inputs = Inputs {
        t1,
        t2,
        flange_speed: omega2,
        ..Default::default()
    };
    let mut s = Slave::new(p, inputs, 0.0).unwrap();
    let o = s.outputs();
    assert!((o.load_torque - t2).abs() < 1e-9 * t2, "{}", o.load_torque);
    let (j1, j2) = s.dynamics().inertias();
    let (r1, r2) = s.dynamics().base_radii();
    let j_g = j1 * (r2 / r1).powi(2) + j2;
    // Gear-side rigid-body speed: (J1 (r2/r1) w1 + J2 w2) / J_g.
    let w_rb = |o: &Outputs| (j1 * (r2 / r1) * o.omega1 + j2 * o.omega2) / j_g;
    // 1e-5 s: 60 samples per mesh period (at 1e-4 s the 6 samples per
    // period alias the 6th ripple harmonic into the mean).
    let h = 1.0e-5;
    let psi0 = t2 / k_s;
    let (mut sum_t, mut n, mut dev) = (0.0, 0, 0.0_f64);
    let (mut start, mut w_a) = (0.0, 0.0);
    let mut psi_a = 0.0;
    for k in 1..=20000 {
        s.do_step(s.time(), h).unwrap();
        let o = s.outputs();
        let psi = o.phi2 - omega2 * k as f64 * h + psi0;
        if k == 10000 {
            start = o.phi2;
            w_a = w_rb(&o);
            psi_a = psi;
        }
        if k > 10000 {
            // Trapezoid over the step of the (smooth) load torque.
            sum_t += o.load_torque;
            n += 1;
            dev = dev.max((psi - psi0).abs());
        }
        inputs.flange_angle = omega2 * k as f64 * h;
        s.set_inputs(inputs).unwrap();
    }
    let o = s.outputs();
    let dt = 10000.0 * h;
    let mean_t = sum_t / n as f64;
    let expected_t = t1 * r2 / r1 - j_g * (w_rb(&o) - w_a) / dt;
    let mean_w2 = (o.phi2 - start) / dt;
    let psi_b = o.phi2 - omega2 * 20000.0 * h + psi0;
    println!(
        "shaft: mean load torque {mean_t:.6} N m, moment balance {expected_t:.6} N m; \
         mean w2 - Omega2 = {:.3e} rad/s, (psi_b - psi_a)/dt = {:.3e}, max |psi - psi0| = {dev:.3e} rad (psi0 {psi0:.3e})",
        mean_w2 - omega2,
        (psi_b - psi_a) / dt
    );
    // The sampled mean of a load torque with a mesh-frequency ripple: the
    // rectangle rule's error over 10000 samples of a ripple of amplitude A is
    // <= A / 1000 (one sample's worth); A <= k_s max|psi - psi0| + c_s |dw|.
    let ripple = k_s * dev;
    assert!(
        (mean_t - expected_t).abs() <= ripple / 5000.0 + 1e-9 * t2,
        "{mean_t} vs {expected_t}"
    );
    assert!(dev < 0.02 * psi0, "twist deviation {dev}");
    assert!((mean_w2 - omega2).abs() <= 2.0 * dev / dt, "{mean_w2}");
}

/// loadedTransmissionError (`dynamics` module docs, "Transmission error"):
/// dte - b at every output, and, in a quasi-static run (10 rpm: the mesh
/// frequency 8.3 Hz is 1/350 of the mesh natural frequency; zeta 0.5), the
/// loaded static transmission error e_hat(s) of the load distribution at
/// the same mesh phase (`MeshTable`, the independent quasi-static
/// solution; docs/load_distribution.md): the means within 0.5 % of e_hat's
/// peak-to-peak and 95 % of the samples within 1 % of it (the rest lie
/// next to the LPSTC/HPSTC jumps of e_hat, which the dynamics follows
/// within a few natural periods, overshooting the jump by a few percent).
#[test]
fn loaded_transmission_error_is_the_loaded_ste_when_quasi_static() {
    use gearpair::model::params::DriveMode;
    let mut p = ModelParameters {
        damping_model: DampingModel::ConstantZeta,
        zeta_constant: 0.5,
        nominal_speed: 10.0 * std::f64::consts::PI / 30.0,
        ..Default::default()
    };
    p.drive.mode = DriveMode::SpeedHeld;
    let inputs = Inputs {
        t1: 300.0,
        t2: 300.0,
        reference_speed: p.nominal_speed,
        ..Default::default()
    };
    let mut s = Slave::new(p.clone(), inputs, 0.0).unwrap();
    let mesh = s.dynamics().mesh().clone();
    let (r1, _) = s.dynamics().base_radii();
    let mesh_period = 2.0 * std::f64::consts::PI / (p.z1 as f64 * p.nominal_speed);
    let h = mesh_period / 400.0;
    let (mut te, mut e_hat) = (Vec::new(), Vec::new());
    for k in 0..1200 {
        s.do_step(s.time(), h).unwrap();
        let o = s.outputs();
        assert_eq!(o.loaded_transmission_error, o.dte - mesh.backlash / 2.0);
        if k >= 400 {
            let phase = (o.roll_angle * r1 - mesh.sap_position).rem_euclid(mesh.base_pitch);
            te.push(o.loaded_transmission_error);
            e_hat.push(mesh.table.eval(phase).loaded_ste);
        }
    }
    let pp = |x: &[f64]| {
        x.iter().cloned().fold(f64::MIN, f64::max) - x.iter().cloned().fold(f64::MAX, f64::min)
    };
    let (pp_te, pp_hat) = (pp(&te), pp(&e_hat));
    let close = te
        .iter()
        .zip(&e_hat)
        .filter(|(a, b)| (*a - *b).abs() <= 0.01 * pp_hat)
        .count();
    println!(
        "quasi-static loaded TE against e_hat (p-p {:.4} um): {close} of {} samples within 1 %",
        pp_hat * 1e6,
        te.len()
    );
    let mean = |x: &[f64]| x.iter().sum::<f64>() / x.len() as f64;
    println!(
        "means {:.5} um and {:.5} um (p-p including the jump transients {:.4} um)",
        mean(&te) * 1e6,
        mean(&e_hat) * 1e6,
        pp_te * 1e6
    );
    assert!((mean(&te) - mean(&e_hat)).abs() < 0.005 * pp_hat);
    assert!(close as f64 >= 0.95 * te.len() as f64);
}
