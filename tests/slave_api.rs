//! The co-simulation slave (`cosim::Slave`): baseline run, inputs,
//! communication points, calculated parameters, warnings and the FMU-state
//! serialization (round trip bit-identical; corrupt, truncated and foreign
//! buffers rejected without panicking).

use gearpair::cosim::Slave;
use gearpair::model::error::{ModelError, ParamError};
use gearpair::model::io::Inputs;
use gearpair::model::params::{DampingModel, ModelParameters};

fn baseline_params() -> ModelParameters {
    // dampingModel 0 (constant zeta): the fast baseline of these API tests;
    // the EHL tables (dampingModel 1, 2) are round-tripped in
    // tests/slave_serialization.rs.
    ModelParameters {
        damping_model: DampingModel::ConstantZeta,
        ..Default::default()
    }
}

/// The default start values: T2 balances T1 (T2 = T1 z2/z1), docs/model.md sec. 7 baseline.
fn balanced(p: &ModelParameters, t1: f64) -> Inputs {
    Inputs {
        t1,
        t2: t1 * p.z2 as f64 / p.z1 as f64,
        ..Default::default()
    }
}

fn run(slave: &mut Slave, h: f64, n: usize) {
    for _ in 0..n {
        let t = slave.time();
        slave.do_step(t, h).unwrap();
    }
}

#[test]
fn baseline_runs_at_nominal_speed_on_average() {
    let p = baseline_params();
    let inputs = balanced(&p, 300.0);
    let mut s = Slave::new(p.clone(), inputs, 0.0).unwrap();
    let start = s.outputs();
    // Starts smoothly: at the quasi-static equilibrium the mesh force is
    // T1/r_b1 (rigid-body balance, eqs. 10a,b); exact up to round-off.
    let w = 300.0 / s.dynamics().base_radii().0;
    assert!(
        (start.mesh_force - w).abs() < 1e-9 * w,
        "start force {} vs {w}",
        start.mesh_force
    );
    assert_eq!(start.contact_state, 1);
    let h = 1.0e-4;
    let n = 500; // 50 ms, 83 mesh cycles
    run(&mut s, h, n);
    let o = s.outputs();
    // Mean pinion speed over the run = nominal + (theta1(T) - theta1(0))/T.
    // Oracle: rigid-body balance T2 = T1 z2/z1 -> no mean acceleration; the
    // alternating rotation is bounded by DTE-sized amplitudes (~1e-4 rad), so
    // the mean speed is nominal to ~1e-5 relative. Tolerance 1e-4.
    let mean = p.nominal_speed + o.theta1 / s.time();
    assert!(
        ((mean - p.nominal_speed) / p.nominal_speed).abs() < 1e-4,
        "mean omega1 {mean} vs nominal {}",
        p.nominal_speed
    );
    for v in [
        o.omega1,
        o.omega2,
        o.dte,
        o.mesh_force,
        o.mesh_stiffness,
        o.mesh_power_loss,
        o.theta2,
    ] {
        assert!(v.is_finite());
    }
    assert!((s.time() - n as f64 * h).abs() < 1e-12);
}

#[test]
fn calculated_parameters_follow_the_mesh_model() {
    let p = baseline_params();
    let s = Slave::new(p.clone(), balanced(&p, 300.0), 0.0).unwrap();
    let c = *s.calculated();
    let m = s.dynamics().mesh();
    // docs/fmu.md: naturalFrequency = sqrt(k_m/m_e)/(2 pi).
    let f = (m.mean_stiffness / m.equivalent_mass).sqrt() / (2.0 * std::f64::consts::PI);
    assert_eq!(c.natural_frequency, f);
    // The FMU's k_m is the refined PEM's with the loaded teeth coupled; its
    // oracle is the finite-element reference (docs/validation.md sec. 2: k_mean =
    // 13.62 N/(mm um) with the interaction through rim and web) within the
    // issue's 10 %, x 20 mm face, with m_e = 0.776 kg (docs/validation.md sec. 4):
    // 2.83-3.13 kHz (ours: 2.88 kHz at 300 N m, docs/stiffness.md).
    let band = |k_per_mm_um: f64| {
        (k_per_mm_um * 1e9 * 0.020 / 0.776).sqrt() / (2.0 * std::f64::consts::PI)
    };
    assert!(
        f > band(0.9 * 13.62) && f < band(1.1 * 13.62),
        "natural frequency {f} Hz"
    );
    // dampingModel 0: zeta mean = max = min = zetaConstant (eq. 14 not used).
    assert_eq!((c.zeta_mean, c.zeta_max, c.zeta_min), (0.05, 0.05, 0.05));
    assert_eq!(c.contact_ratio, m.contact_ratio);
    assert_eq!(c.backlash, m.backlash);
    // Output zeta and meshDamping agree through eq. (14) for every model.
    let o = s.outputs();
    let tan2 = m.operating_pressure_angle.tan().powi(2);
    let z = tan2 * o.mesh_damping / (2.0 * (m.mean_stiffness * m.equivalent_mass).sqrt());
    assert!((z - o.zeta).abs() < 1e-12, "eq. 14: {z} vs {}", o.zeta);
}

#[test]
fn serialization_round_trip_continues_bit_identically() {
    let p = baseline_params();
    let mut a = Slave::new(p.clone(), balanced(&p, 300.0), 0.0).unwrap();
    run(&mut a, 1.0e-4, 37);
    let bytes = a.to_bytes();
    let mut b = Slave::from_bytes(&bytes).unwrap();
    assert_eq!(b.to_bytes(), bytes, "re-serialization must be identical");
    let mut c = a.clone();
    for _ in 0..100 {
        let (ta, tb, tc) = (a.time(), b.time(), c.time());
        a.do_step(ta, 7.3e-5).unwrap();
        b.do_step(tb, 7.3e-5).unwrap();
        c.do_step(tc, 7.3e-5).unwrap();
        let (oa, ob, oc) = (a.outputs(), b.outputs(), c.outputs());
        // Bit-identical: compare the raw bits of every output.
        assert_eq!(format!("{oa:?}"), format!("{ob:?}"));
        assert_eq!(oa.dte.to_bits(), ob.dte.to_bits());
        assert_eq!(oa.omega1.to_bits(), ob.omega1.to_bits());
        assert_eq!(oa.dte.to_bits(), oc.dte.to_bits());
    }
    assert_eq!(a.to_bytes(), b.to_bytes());
}

#[test]
fn corrupt_truncated_and_foreign_buffers_are_rejected() {
    let p = baseline_params();
    let mut a = Slave::new(p.clone(), balanced(&p, 300.0), 0.0).unwrap();
    run(&mut a, 1.0e-4, 5);
    let bytes = a.to_bytes();
    // Every truncation.
    for len in 0..bytes.len() {
        assert!(
            Slave::from_bytes(&bytes[..len]).is_err(),
            "truncated to {len} accepted"
        );
    }
    // A flipped bit at many positions (header, JSON, table, state).
    let step = (bytes.len() / 997).max(1);
    for i in (0..bytes.len()).step_by(step) {
        let mut c = bytes.clone();
        c[i] ^= 0x10;
        assert!(Slave::from_bytes(&c).is_err(), "flipped byte {i} accepted");
    }
    // Extra trailing bytes.
    let mut longer = bytes.clone();
    longer.push(0);
    assert!(Slave::from_bytes(&longer).is_err());
    // Foreign buffers: zeros, text, pseudo-random (xorshift64), a wrong version.
    assert!(Slave::from_bytes(&vec![0u8; 4096]).is_err());
    assert!(Slave::from_bytes(b"{\"not\": \"a gearpair state\"}").is_err());
    let mut x = 0x9E37_79B9_7F4A_7C15u64;
    let random: Vec<u8> = (0..10_000)
        .map(|_| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x as u8
        })
        .collect();
    assert!(Slave::from_bytes(&random).is_err());
    let mut wrong_version = bytes.clone();
    wrong_version[8] = 99;
    let err = Slave::from_bytes(&wrong_version).unwrap_err();
    assert!(
        matches!(&err, ModelError::State { reason, .. } if reason.contains("version")),
        "{err:?}"
    );
}

#[test]
fn non_finite_inputs_and_bad_steps_are_rejected() {
    let p = baseline_params();
    let mut s = Slave::new(p.clone(), balanced(&p, 300.0), 0.0).unwrap();
    let err = s
        .set_inputs(Inputs {
            t1: f64::NAN,
            t2: 0.0,
            ..Default::default()
        })
        .unwrap_err();
    assert!(
        matches!(err, ModelError::NonFinite { name: "input T1", value } if value.is_nan()),
        "{err:?}"
    );
    assert!(matches!(
        s.set_inputs(Inputs {
            t1: 0.0,
            t2: f64::INFINITY,
            ..Default::default()
        })
        .unwrap_err(),
        ModelError::NonFinite {
            name: "input T2",
            ..
        }
    ));
    assert_eq!(
        s.inputs(),
        balanced(&p, 300.0),
        "rejected inputs must not be applied"
    );
    assert!(
        Slave::new(
            p.clone(),
            Inputs {
                t1: f64::NAN,
                t2: 0.0,
                ..Default::default()
            },
            0.0
        )
        .is_err()
    );
    // Wrong communication point, h <= 0.
    let e = s.do_step(1.0, 1e-4).unwrap_err();
    assert_eq!(e.last_successful_time, 0.0);
    assert!(e.message.contains("expected"), "{}", e.message);
    assert!(s.do_step(0.0, 0.0).is_err());
    assert!(s.do_step(0.0, -1e-4).is_err());
    assert!(s.do_step(0.0, f64::NAN).is_err());
    // A bad parameter names the field (its declared range, checked first).
    let bad = ModelParameters {
        j1: -1.0,
        ..p.clone()
    };
    assert_eq!(
        Slave::new(bad, balanced(&p, 300.0), 0.0)
            .unwrap_err()
            .field(),
        Some("J1")
    );
    let bad = ModelParameters {
        zeta_constant: f64::NAN,
        ..p
    };
    assert!(matches!(
        Slave::new(
            bad,
            Inputs {
                t1: 0.0,
                t2: 0.0,
                ..Default::default()
            },
            0.0
        )
        .unwrap_err(),
        ModelError::Parameter(ParamError {
            field: "zetaConstant",
            ..
        })
    ));
}

/// An overload is information. The first one of a run is
/// described once in the step report; later steps and later episodes only
/// count: overload = 1 while the steps are overloaded, overloadCount the
/// episodes, peakMeshForce the largest |mesh force| so far (>= the limit
/// once overloaded, never decreasing).
#[test]
fn overload_is_information_counted_in_the_outputs() {
    let p = baseline_params();
    let mut s = Slave::new(p.clone(), balanced(&p, 300.0), 0.0).unwrap();
    let r = s.do_step(0.0, 1e-4).unwrap();
    assert_eq!(r.first_overload, None);
    let o = s.outputs();
    assert_eq!((o.overload, o.overload_count), (0, 0));
    assert!(o.peak_mesh_force < s.force_limit());
    // 2.5 GPa pitch Hertz pressure: F_lim = pi R b p^2/E*; with 775 MPa at
    // 300 N m (docs/validation.md sec. 1) the limit torque is 300 (2500/775)^2 ~ 3.1 kN m.
    s.set_inputs(balanced(&p, 5000.0)).unwrap();
    let r = s.do_step(s.time(), 1e-4).unwrap();
    let text = r.first_overload.expect("the first overload is described");
    assert!(text.contains("tooth-strength"), "{text}");
    let o = s.outputs();
    assert_eq!((o.overload, o.overload_count), (1, 1));
    // Described once: the episode goes on silently.
    let r = s.do_step(s.time(), 1e-4).unwrap();
    assert_eq!(r.first_overload, None);
    assert_eq!(s.outputs().overload_count, 1);
    // Back below the limit (the released mesh spring rings down first, so
    // a few steps), then a second episode: counted, not described.
    s.set_inputs(balanced(&p, 300.0)).unwrap();
    for _ in 0..1000 {
        s.do_step(s.time(), 1e-4).unwrap();
        if s.outputs().overload == 0 {
            break;
        }
    }
    let o = s.outputs();
    assert_eq!((o.overload, o.overload_count), (0, 1));
    let peak = o.peak_mesh_force;
    assert!(peak > s.force_limit(), "{peak}");
    s.set_inputs(balanced(&p, 5000.0)).unwrap();
    let r = s.do_step(s.time(), 1e-4).unwrap();
    assert_eq!(r.first_overload, None);
    let o = s.outputs();
    assert_eq!((o.overload, o.overload_count), (1, 2));
    assert!(o.peak_mesh_force >= peak);
    assert!(o.mesh_force.is_finite());
    let summary = s.overload_summary().unwrap();
    assert!(summary.starts_with("2 overload episode(s)"), "{summary}");
}
