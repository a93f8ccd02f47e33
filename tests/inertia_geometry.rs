//! J1 and J2 follow the geometry unless the user sets them.
//! Tried as a new user would with a 25/50 pair (m = 3 mm, a = 112.5 mm),
//! the FMU used to keep the LK2011 example's 7.66e-3 kg m^2 for both.

use gearpair::cosim::Slave;
use gearpair::model::io::Inputs;
use gearpair::model::params::{DampingModel, ModelParameters, STEEL_DENSITY};
use std::f64::consts::PI;

/// A standard 25/50 pair, m = 3 mm, 20 deg, a = m (z1 + z2)/2 = 112.5 mm,
/// tip diameters m (z + 2), root diameters m (z - 2.5) (ISO 53 profile A:
/// addendum m, dedendum 1.25 m), the LK2011 example's tooth thickness
/// 4.64 mm (pi m/2 less a backlash allowance).
fn pair_25_50() -> ModelParameters {
    let m = 3.0e-3;
    ModelParameters {
        z1: 25,
        z2: 50,
        module: m,
        center_distance: m * 75.0 / 2.0,
        outside_diameter1: m * 27.0,
        outside_diameter2: m * 52.0,
        root_diameter1: m * 22.5,
        root_diameter2: m * 47.5,
        damping_model: DampingModel::ConstantZeta,
        ..Default::default()
    }
}

/// The documented steel disk (ModelParameters::j1 docs): an annulus of
/// density rho between the bore and the standard pitch circle m z, of the
/// face width b: J = rho pi b (r_o^4 - r_i^4) / 2.
fn disk(m: f64, z: i32, bore: f64, b: f64) -> f64 {
    let (ro, ri) = (m * f64::from(z) / 2.0, bore / 2.0);
    STEEL_DENSITY * PI * b * (ro.powi(4) - ri.powi(4)) / 2.0
}

#[test]
fn inertias_follow_the_geometry_unless_set() {
    let p = pair_25_50();
    let inputs = Inputs {
        t1: 150.0,
        t2: 300.0,
        ..Default::default()
    };
    let s = Slave::new(p.clone(), inputs, 0.0).unwrap();
    let c = s.calculated();
    let j1 = disk(p.module, 25, p.bore_diameter1, p.face_width);
    let j2 = disk(p.module, 50, p.bore_diameter2, p.face_width);
    println!(
        "25/50 pair: J1 = {:.4e}, J2 = {:.4e} kg m^2",
        c.inertia1, c.inertia2
    );
    assert!(
        (c.inertia1 - j1).abs() <= 1e-12 * j1,
        "{} vs {j1}",
        c.inertia1
    );
    assert!(
        (c.inertia2 - j2).abs() <= 1e-12 * j2,
        "{} vs {j2}",
        c.inertia2
    );
    // Not the example pair's value: the 75 mm pinion is much lighter.
    assert!(c.inertia1 < 0.2 * 7.66e-3, "{}", c.inertia1);
    // m_e = J1 J2 / (J1 r2^2 + J2 r1^2) (LK2011 eq. 12a) with these values.
    let (r1, r2) = s.dynamics().base_radii();
    let me = j1 * j2 / (j1 * r2 * r2 + j2 * r1 * r1);
    assert!((c.equivalent_mass - me).abs() <= 1e-12 * me);
    // A value the user sets is used as it is.
    let set = ModelParameters { j1: 1.0e-3, ..p };
    let s = Slave::new(set, inputs, 0.0).unwrap();
    assert_eq!(s.calculated().inertia1, 1.0e-3);
    assert!((s.calculated().inertia2 - j2).abs() <= 1e-12 * j2);
}

/// The LK2011 example keeps its inertia, now derived rather than fixed:
/// the 150 mm pitch circle and 50 mm bore give rho pi b (0.075^4 -
/// 0.025^4)/2 = 7.707e-3 kg m^2 each (the earlier "7.66e-3" was a
/// rounded reading; m_e = 0.776 kg is checked in model::params).
#[test]
fn example_pair_keeps_its_inertia() {
    let p = ModelParameters::default();
    let (j1, j2) = p.inertias();
    let j = disk(p.module, p.z1, p.bore_diameter1, p.face_width);
    assert!((j1 - j).abs() <= 1e-12 * j, "{j1} vs {j}");
    assert_eq!(j1, j2);
}
