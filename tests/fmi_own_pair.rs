//! A user's own pair through the C ABI (docs/fmu.md, "A user's own pair"):
//! the 23/47 pair given by z, m, alpha, b and x alone initializes with the
//! ISO 21771 contact ratio and tip diameters; a module in mm (4) or a face
//! width in mm (25) is refused by fmi2SetReal with the SI unit hint; T2
//! follows T1 z2/z1 until the host sets it, across fmi2Reset and FMU states.

#[path = "fmi_common/mod.rs"]
mod fmi_common;

use fmi_common::*;
use std::f64::consts::PI;

const MM: f64 = 1.0e-3;

fn involute(a: f64) -> f64 {
    a.tan() - a
}

/// The 23/47 pair: z 23/47, m 4 mm, 20 deg, b 25 mm, x 0.3/-0.1; nothing
/// else is set (the rack, the allowances, the bores are the start values).
fn pair_23_47(i: &Instance) {
    assert_eq!(i.set_integer("z1", 23), OK);
    assert_eq!(i.set_integer("z2", 47), OK);
    for (n, x) in [
        ("module", 4.0 * MM),
        ("pressureAngle", 20f64.to_radians()),
        ("faceWidth", 25.0 * MM),
        ("profileShift1", 0.3),
        ("profileShift2", -0.1),
    ] {
        assert_eq!(i.set_real(n, x), OK, "{n}: {}", i.env.last());
    }
}

/// ISO 21771 (DIN 3960) for the 23/47 pair, computed independently here:
/// inv(alpha_w) = inv(alpha) + 2 tan(alpha) (x1 + x2)/(z1 + z2) (bisection),
/// a = a_d cos(alpha)/cos(alpha_w), k m = min(0, a - a_d - (x1 + x2) m),
/// d_a = z m + 2 m (1 + x) + 2 k m, eps = (sqrt(r_a1^2 - r_b1^2) +
/// sqrt(r_a2^2 - r_b2^2) - a sin(alpha_w)) / (pi m cos(alpha)).
/// Returns (eps, d_a1, d_a2, a).
fn iso_21771_oracle() -> (f64, f64, f64, f64) {
    let (z1, z2, m, x1, x2) = (23.0, 47.0, 4.0 * MM, 0.3, -0.1);
    let alpha = 20f64.to_radians();
    let target = involute(alpha) + 2.0 * alpha.tan() * (x1 + x2) / (z1 + z2);
    let (mut lo, mut hi) = (0.0_f64, 1.5_f64);
    while hi - lo > 1e-15 {
        let mid = 0.5 * (lo + hi);
        if involute(mid) < target {
            lo = mid
        } else {
            hi = mid
        }
    }
    let alpha_w = 0.5 * (lo + hi);
    let a_d = m * (z1 + z2) / 2.0;
    let a = a_d * alpha.cos() / alpha_w.cos();
    let km = (a - a_d - (x1 + x2) * m).min(0.0);
    let (da1, da2) = (
        z1 * m + 2.0 * m * (1.0 + x1) + 2.0 * km,
        z2 * m + 2.0 * m * (1.0 + x2) + 2.0 * km,
    );
    let roll = |da: f64, z: f64| ((da / 2.0).powi(2) - (z * m * alpha.cos() / 2.0).powi(2)).sqrt();
    let eps = (roll(da1, z1) + roll(da2, z2) - a * alpha_w.sin()) / (PI * m * alpha.cos());
    (eps, da1, da2, a)
}

/// The done-when: the pair initializes (constant zeta and EHL
/// damping) with the contact ratio within 0.2% and the tip diameters within
/// 0.05 mm of ISO 21771; the derived values are the calculated parameters.
#[test]
fn pair_23_47_initializes_with_the_iso_21771_geometry() {
    let api = Api::load();
    let (eps, da1, da2, a) = iso_21771_oracle();
    let i = Instance::fast(&api, "own-23-47");
    // Every log category on (the geometry summary is a logEvents line).
    let on = unsafe { (api.fmi2SetDebugLogging)(i.c, 1, 0, std::ptr::null()) };
    assert_eq!(on, OK);
    pair_23_47(&i);
    i.init(None);
    let got = i
        .get_real(&[
            "contactRatio",
            "tipDiameter1",
            "tipDiameter2",
            "centerDistanceInUse",
        ])
        .unwrap();
    println!(
        "eps {} (ISO {eps}), d_a {} / {} mm (ISO {} / {}), a {} mm",
        got[0],
        got[1] / MM,
        got[2] / MM,
        da1 / MM,
        da2 / MM,
        got[3] / MM
    );
    assert!((got[0] / eps - 1.0).abs() < 2e-3, "eps {} vs {eps}", got[0]);
    assert!((got[1] - da1).abs() < 0.05 * MM, "d_a1 {} vs {da1}", got[1]);
    assert!((got[2] - da2).abs() < 0.05 * MM, "d_a2 {} vs {da2}", got[2]);
    assert!((got[3] - a).abs() < 1e-9, "a {} vs {a}", got[3]);
    // The parameters still read 0 = derived.
    assert_eq!(i.real("outsideDiameter1"), 0.0);
    // It runs.
    let mut t = 0.0;
    for _ in 0..100 {
        assert_eq!(i.step(t, 1e-5), OK, "{}", i.env.last());
        t += 1e-5;
    }
    // The log says which rack is in use, and warns that the rack is the
    // example's (dedendumCoefficient not set for this pair).
    assert!(
        i.env.contains("basic rack h_aP* 1, h_fP* 1.6667"),
        "{:?}",
        i.env.messages()
    );
    assert!(
        i.env
            .messages()
            .iter()
            .any(|l| l.status == WARNING && l.message.contains("dedendumCoefficient")),
        "{:?}",
        i.env.messages()
    );
}

/// The same pair with the EHL damping (dampingModel 2, a single-point map
/// at 3000 rpm and 150 N m: the user's operating point): it initializes,
/// and zetaMean is a film damping ratio (positive, below 0.1).
#[test]
fn pair_23_47_initializes_with_the_ehl_damping() {
    let api = Api::load();
    let i = Instance::new(&api, "own-23-47-ehl");
    pair_23_47(&i);
    assert_eq!(i.set_real("dedendumCoefficient", 1.25), OK);
    assert_eq!(i.set_integer("dampingModel", 2), OK);
    let w = 3000.0 * PI / 30.0;
    for (n, x) in [
        ("nominalSpeed", w),
        ("speedMin", w),
        ("speedMax", w),
        ("T1", 150.0),
        ("torqueMin", 150.0),
        ("torqueMax", 150.0),
        ("oilTemperatureMin", 323.15),
        ("oilTemperatureMax", 323.15),
    ] {
        assert_eq!(i.set_real(n, x), OK, "{n}: {}", i.env.last());
    }
    i.init(None);
    let zeta = i.real("zetaMean");
    println!("zetaMean {zeta}");
    assert!(zeta > 0.0 && zeta < 0.1, "{zeta}");
    assert!(
        !i.env.messages().iter().any(|l| l.status == WARNING),
        "{:?}",
        i.env.messages()
    );
}

/// module = 4 and faceWidth = 25 (mm meant) are refused by fmi2SetReal with
/// the hint that SI units are expected; the parameter keeps its value.
#[test]
fn millimetres_are_refused_with_the_unit_hint() {
    let api = Api::load();
    let i = Instance::fast(&api, "own-units");
    for (name, value, hint, kept) in [
        ("module", 4.0, "did you mean 0.004 m = 4 mm?", 3.0 * MM),
        (
            "faceWidth",
            25.0,
            "did you mean 0.025 m = 25 mm?",
            20.0 * MM,
        ),
        (
            "centerDistance",
            141.0,
            "did you mean 0.141 m = 141 mm?",
            0.0,
        ),
    ] {
        assert_eq!(i.set_real(name, value), ERROR, "{name}");
        let msg = i.env.last();
        assert!(msg.contains(name) && msg.contains(hint), "{msg}");
        assert!(msg.contains("SI units are expected"), "{msg}");
        assert_eq!(i.real(name), kept, "{name} unchanged");
    }
    // The values meant are accepted.
    assert_eq!(i.set_real("module", 0.004), OK);
    assert_eq!(i.set_real("faceWidth", 0.025), OK);
}

/// T2 follows T1 z2/z1 until the host sets T2 (docs/fmu.md): before and
/// during the run, when z changes, after fmi2Reset, and an FMU state keeps
/// whether T2 was set (get/set and serialize/deserialize). Setting T1 alone
/// sets the mesh load: in the speed-held default experiment at 2000 rpm,
/// the mean mesh force over whole mesh cycles is T1 / r_b1 (moment balance
/// of the pinion; r_b1 = 23 x 4 mm x cos 20 deg / 2 = 43.23 mm), 3470 N for
/// 150 N m, within 1% (the friction's torque and the rattle-free mesh
/// vibration around the mean).
#[test]
fn t2_follows_t1_until_set() {
    let api = Api::load();
    let i = Instance::fast(&api, "own-t2");
    pair_23_47(&i);
    assert_eq!(i.set_real("dedendumCoefficient", 1.25), OK);
    assert_eq!(i.set_real("T1", 150.0), OK);
    assert_eq!(i.real("T2"), 150.0 * 47.0 / 23.0);
    i.init(None);
    let rb1 = 23.0 * 4.0 * MM * 20f64.to_radians().cos() / 2.0;
    // 2000 rpm, 23 teeth: mesh period 1.304 ms; 40 periods from 0.1 s on.
    let h = 1.0e-5;
    let mut t = 0.0;
    let mut forces = Vec::new();
    while t < 0.1 + 40.0 * 60.0 / (2000.0 * 23.0) {
        assert_eq!(i.step(t, h), OK, "{}", i.env.last());
        t += h;
        if t > 0.1 {
            forces.push(i.real("meshForce"));
        }
    }
    let mean = forces.iter().sum::<f64>() / forces.len() as f64;
    println!("mean mesh force {mean} N vs T1/r_b1 {} N", 150.0 / rb1);
    assert!((mean / (150.0 / rb1) - 1.0).abs() < 0.01, "{mean}");
    // During the run T2 still follows T1.
    assert_eq!(i.set_real("T1", 100.0), OK);
    assert_eq!(i.real("T2"), 100.0 * 47.0 / 23.0);
    // An FMU state saved before T2 is set.
    let mut following = i.get_state();
    let bytes = i.serialize(following).unwrap();
    // Setting T2 stops the following.
    assert_eq!(i.set_real("T2", 50.0), OK);
    assert_eq!(i.set_real("T1", 120.0), OK);
    assert_eq!(i.real("T2"), 50.0);
    let mut fixed = i.get_state();
    // Restoring the earlier state restores the following...
    assert_eq!(i.set_state(following), OK);
    assert_eq!(i.set_real("T1", 110.0), OK);
    assert_eq!(i.real("T2"), 110.0 * 47.0 / 23.0);
    // ...and the later one its fixed T2.
    assert_eq!(i.set_state(fixed), OK);
    assert_eq!(i.set_real("T1", 90.0), OK);
    assert_eq!(i.real("T2"), 50.0);
    // Through serialization as well.
    let mut restored = i.deserialize(&bytes).unwrap();
    assert_eq!(i.set_state(restored), OK);
    assert_eq!(i.set_real("T1", 80.0), OK);
    assert_eq!(i.real("T2"), 80.0 * 47.0 / 23.0);
    for s in [&mut following, &mut fixed, &mut restored] {
        assert_eq!(i.free_state(s), OK);
    }
    // fmi2Reset: every variable back to its start value, T2 follows again,
    // also when z changes.
    assert_eq!(i.set_real("T2", 10.0), OK);
    assert_eq!(i.reset(), OK);
    assert_eq!(i.set_integer("z2", 100), OK);
    assert_eq!(i.set_real("T1", 200.0), OK);
    assert_eq!(i.real("T2"), 200.0 * 100.0 / 50.0);
}
