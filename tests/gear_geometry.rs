//! Geometry, kinematics and Hertz of the example pair against
//! docs/validation.md sec. 1, and every invalid-geometry case with its named
//! error.

use gearpair::gear::{GearPair, GeometryError, build_mesh_table, mesh_model_from_gear};
use gearpair::model::params::{ModelParameters, Relief, ReliefShape};

const MM: f64 = 1.0e-3;
const UM: f64 = 1.0e-6;
const MPA: f64 = 1.0e6;

/// |value/expected - 1| <= rel, with a readable failure.
fn assert_rel(name: &str, value: f64, expected: f64, rel: f64) {
    let err = (value / expected - 1.0).abs();
    assert!(
        err <= rel,
        "{name}: {value} vs {expected} (rel. error {err:.2e} > {rel:.1e})"
    );
}

fn example() -> GearPair {
    GearPair::new(&ModelParameters::default()).expect("the example pair is valid")
}

/// docs/validation.md sec. 1, standard involute formulas; the issue asks for
/// contact ratio and contact points within 0.1 %.
#[test]
fn example_pair_matches_validation_geometry() {
    let g = example();
    let tol = 1.0e-3;
    assert_rel("r_b", g.pinion.base_radius, 70.4769 * MM, tol);
    assert_rel("r_b2", g.gear.base_radius, 70.4769 * MM, tol);
    assert_rel("T1T2", g.line_of_action_length, 51.303 * MM, tol);
    assert_rel("p_b", g.base_pitch, 8.8564 * MM, tol);
    assert_rel("path of contact", g.path_length(), 15.540 * MM, tol);
    assert_rel("contact ratio", g.contact_ratio, 1.7547, tol);
    assert_rel("s_A", g.sap, 17.882 * MM, tol);
    assert_rel("s_B", g.lpstc, 24.565 * MM, tol);
    assert_rel("s_P", g.pitch_point, 25.652 * MM, tol);
    assert_rel("s_D", g.hpstc, 26.738 * MM, tol);
    assert_rel("s_E", g.pinion_tip, 33.422 * MM, tol);
    // Pinion diameters through the contact points (same table).
    for (s, d) in [
        (g.sap, 145.42),
        (g.lpstc, 149.27),
        (g.pitch_point, 150.00),
        (g.hpstc, 150.76),
        (g.pinion_tip, 156.00),
    ] {
        assert_rel("d1(s)", g.pinion_diameter_at(s), d * MM, tol);
    }
    // R1 = R2 = 25.652 mm, R = 12.826 mm at the pitch point.
    assert_rel("R1(P)", g.radius1(g.pitch_point), 25.652 * MM, tol);
    assert_rel("R2(P)", g.radius2(g.pitch_point), 25.652 * MM, tol);
    assert_rel("R(P)", g.reduced_radius(g.pitch_point), 12.826 * MM, tol);
    // Unity ratio at the standard centre distance: phi = alpha0 exactly.
    assert!((g.operating_pressure_angle - 20f64.to_radians()).abs() < 1e-12);
}

/// Backlash along the LOA: docs/validation.md sec. 1 "about 136 um", and
/// j_n = (pi m - 2 s_t) cos(alpha) = 0.1360 mm. At the
/// standard centre distance (G7) reduces to that formula, so the only
/// difference is that table's rounding to 0.1 um: tolerance 0.1 um.
#[test]
fn backlash_is_136_um() {
    let g = example();
    assert!(
        (g.backlash - 136.0 * UM).abs() <= 0.1 * UM,
        "2b = {}",
        g.backlash
    );
    // Independent closed form at the standard centre distance.
    let m = 3.0 * MM;
    let closed = (std::f64::consts::PI * m - 2.0 * 4.64 * MM) * 20f64.to_radians().cos();
    assert!((g.backlash - closed).abs() < 1e-12);
}

/// Opening the centre distance by da opens the normal backlash by about
/// 2 da sin(phi) (first-order involute geometry); a 0.1 mm larger a must
/// give 2b + 2 * 0.1 mm * sin(20 deg) = 136 + 68.4 um within 2 % of the
/// increment (second-order terms in da).
#[test]
fn backlash_grows_with_centre_distance() {
    let p = ModelParameters::default();
    let da = 0.1 * MM;
    // The start value 0 = derived: the example runs at 150 mm.
    let wider = GearPair::new(&ModelParameters {
        center_distance: example().center_distance + da,
        ..p.clone()
    })
    .unwrap();
    let increment = wider.backlash - example().backlash;
    assert_rel(
        "d(2b)",
        increment,
        2.0 * da * 20f64.to_radians().sin(),
        0.02,
    );
}

/// docs/validation.md sec. 1 Hertz table (single pair, W = T1/r_b, E = 207 GPa,
/// nu = 0.3): pressures and half-widths within 1 %.
#[test]
fn pitch_point_hertz_matches_validation() {
    let g = example();
    for (torque, w, ph, a) in [
        (100.0, 1418.9, 447.5, 100.9),
        (200.0, 2837.8, 632.9, 142.7),
        (300.0, 4256.7, 775.1, 174.8),
    ] {
        let load = g.normal_load(torque);
        assert_rel("W", load, w, 1e-3);
        let h = g.hertz(g.pitch_point, load);
        assert_rel("p_h", h.max_pressure, ph * MPA, 0.01);
        assert_rel("a", h.half_width, a * UM, 0.01);
    }
    // E' = 2 E* = 227.5 GPa (docs/validation.md sec. 1: E* = 113.7 GPa), 0.1 %.
    assert_rel("E'", g.contact_modulus(), 2.0 * 113.7e9, 1e-3);
}

/// docs/validation.md sec. 1 kinematics at 2000 rpm: f_mesh = 1666.7 Hz,
/// u_r = 5.371 m/s constant (unity ratio), SRR -0.606 / -0.085 / 0 /
/// +0.085 / +0.606 at A / B / P / D / E. Tolerance: 0.1 % on speeds and
/// frequencies, 0.001 absolute on SRR (table rounding to 3 decimals).
#[test]
fn kinematics_match_validation() {
    let g = example();
    let w1 = 2000.0 * std::f64::consts::PI / 30.0;
    assert_rel("f_mesh", g.mesh_frequency(w1), 1666.7, 1e-3);
    for s in [g.sap, g.lpstc, g.pitch_point, g.hpstc, g.pinion_tip] {
        assert_rel("u_r", g.entrainment_speed(s, w1), 5.371, 1e-3);
    }
    for (s, srr) in [
        (g.sap, -0.606),
        (g.lpstc, -0.085),
        (g.pitch_point, 0.0),
        (g.hpstc, 0.085),
        (g.pinion_tip, 0.606),
    ] {
        let v = g.slide_to_roll_ratio(s);
        assert!((v - srr).abs() <= 1e-3, "SRR({s}) = {v}, expected {srr}");
    }
    // Sliding speed vanishes at the pitch point and changes sign there.
    assert!(g.sliding_speed(g.pitch_point, w1).abs() < 1e-12);
    assert!(g.sliding_speed(g.sap, w1) < 0.0 && g.sliding_speed(g.pinion_tip, w1) > 0.0);
    // Roll angle definition s / r_b1 (docs/model.md sec. 4).
    assert_eq!(
        g.pinion_roll_angle(g.pitch_point),
        g.pitch_point / g.pinion.base_radius
    );
}

fn err_of(p: ModelParameters) -> GeometryError {
    GearPair::new(&p).expect_err("the pair must be rejected")
}

fn assert_field(p: ModelParameters, field: &str, reason_contains: &str) {
    let e = err_of(p);
    assert_eq!(e.field, field, "wrong field: {e}");
    assert!(
        e.reason.contains(reason_contains),
        "reason of {e} should mention '{reason_contains}'"
    );
    // Display names the field and the value (a typed error that says which input is wrong).
    let msg = e.to_string();
    assert!(msg.starts_with(&format!("parameter {field} = ")), "{msg}");
}

#[test]
fn error_message_format() {
    let e = err_of(ModelParameters {
        outside_diameter1: 140.5 * MM,
        ..Default::default()
    });
    let msg = e.to_string();
    assert!(
        msg.starts_with("parameter outsideDiameter1 = 0.1405 is invalid: tip circle below the base circle (r_a1 = "),
        "{msg}"
    );
    assert!(msg.contains("< r_b1 = "), "{msg}");
}

/// A dimension that may be derived is 0 = derived (docs/fmu.md, "A user's
/// own pair"), so a negative one is the invalid given value.
#[test]
fn rejects_non_positive_dimensions() {
    let d = ModelParameters::default;
    assert_field(ModelParameters { module: 0.0, ..d() }, "module", "positive");
    assert_field(
        ModelParameters {
            face_width: -1.0,
            ..d()
        },
        "faceWidth",
        "positive",
    );
    assert_field(
        ModelParameters {
            center_distance: -1.0e-3,
            ..d()
        },
        "centerDistance",
        "positive",
    );
    assert_field(
        ModelParameters {
            outside_diameter2: -1.0e-3,
            ..d()
        },
        "outsideDiameter2",
        "positive",
    );
    assert_field(
        ModelParameters {
            root_diameter1: -0.1,
            ..d()
        },
        "rootDiameter1",
        "positive",
    );
    assert_field(
        ModelParameters {
            tooth_thickness2: -1.0e-3,
            ..d()
        },
        "toothThickness2",
        "positive",
    );
    assert_field(
        ModelParameters {
            bore_diameter1: 0.0,
            ..d()
        },
        "boreDiameter1",
        "positive",
    );
    assert_field(
        ModelParameters {
            youngs_modulus: 0.0,
            ..d()
        },
        "youngsModulus",
        "positive",
    );
    assert_field(
        ModelParameters {
            module: f64::NAN,
            ..d()
        },
        "module",
        "positive",
    );
}

#[test]
fn rejects_bad_material_and_angle() {
    let d = ModelParameters::default;
    assert_field(
        ModelParameters {
            poisson_ratio: 0.5,
            ..d()
        },
        "poissonRatio",
        "[0, 0.5)",
    );
    assert_field(
        ModelParameters {
            poisson_ratio: -0.1,
            ..d()
        },
        "poissonRatio",
        "[0, 0.5)",
    );
    assert_field(
        ModelParameters {
            pressure_angle: 0.0,
            ..d()
        },
        "pressureAngle",
        "(0, pi/2)",
    );
}

#[test]
fn rejects_too_few_teeth() {
    assert_field(
        ModelParameters {
            z1: 4,
            ..Default::default()
        },
        "z1",
        "at least 5 teeth",
    );
    assert_field(
        ModelParameters {
            z2: 0,
            ..Default::default()
        },
        "z2",
        "at least 5 teeth",
    );
}

#[test]
fn rejects_inconsistent_diameters_and_thickness() {
    let d = ModelParameters::default;
    // Root at or above the tip.
    assert_field(
        ModelParameters {
            root_diameter1: 156.0 * MM,
            ..d()
        },
        "rootDiameter1",
        "root circle",
    );
    // Bore reaching the root circle.
    assert_field(
        ModelParameters {
            bore_diameter2: 141.0 * MM,
            ..d()
        },
        "boreDiameter2",
        "bore",
    );
    // Tooth as thick as the circular pitch pi m = 9.42 mm.
    assert_field(
        ModelParameters {
            tooth_thickness1: 9.5 * MM,
            ..d()
        },
        "toothThickness1",
        "circular pitch",
    );
}

/// Tip circle below the base circle: d_a1 = 140.5 mm < d_b = 140.954 mm
/// (root 140 mm stays below it).
#[test]
fn rejects_tip_below_base_circle() {
    assert_field(
        ModelParameters {
            outside_diameter1: 140.5 * MM,
            ..Default::default()
        },
        "outsideDiameter1",
        "tip circle below the base circle",
    );
}

/// Pointed teeth: on the 50-tooth gear the involutes meet near r = 80.2 mm
/// (inv(alpha_a) = theta_b = 0.0458); a 170 mm tip is beyond that.
#[test]
fn rejects_pointed_teeth() {
    assert_field(
        ModelParameters {
            outside_diameter2: 170.0 * MM,
            ..Default::default()
        },
        "outsideDiameter2",
        "pointed tooth",
    );
}

/// A standard 12-tooth pinion (d = 36, d_a = 42, d_f = 28.5 mm, no profile
/// shift) is undercut: the textbook limit for 20 deg without shift is
/// 2 / sin^2(20 deg) = 17 teeth.
#[test]
fn rejects_undercut_pinion() {
    let m = 3.0 * MM;
    assert_field(
        ModelParameters {
            z1: 12,
            outside_diameter1: 42.0 * MM,
            root_diameter1: 28.5 * MM,
            tooth_thickness1: std::f64::consts::PI * m / 2.0,
            bore_diameter1: 10.0 * MM,
            center_distance: 93.0 * MM,
            ..Default::default()
        },
        "z1",
        "undercut",
    );
}

/// Involute interference: an 18-tooth pinion with a 100-tooth gear whose
/// tip (d_a2 = 308 mm, standard 306) reaches past T1: s_A = T1T2 -
/// sqrt(r_a2^2 - r_b2^2) = 60.5 - 62.0 mm < 0.
#[test]
fn rejects_gear_tip_past_pinion_tangency_point() {
    let m = 3.0 * MM;
    assert_field(
        ModelParameters {
            z1: 18,
            z2: 100,
            outside_diameter1: 60.0 * MM,
            root_diameter1: 46.5 * MM,
            tooth_thickness1: std::f64::consts::PI * m / 2.0,
            bore_diameter1: 20.0 * MM,
            outside_diameter2: 308.0 * MM,
            root_diameter2: 292.5 * MM,
            tooth_thickness2: std::f64::consts::PI * m / 2.0,
            center_distance: 177.0 * MM,
            ..Default::default()
        },
        "outsideDiameter2",
        "involute interference",
    );
}

/// The gear tip contacting the pinion below its usable (generated)
/// involute: a shallower pinion root (d_f1 = 143.5 mm) leaves the rack's
/// straight flank ending higher, form roll length 18.3 mm > s_A = 17.9 mm.
#[test]
fn rejects_contact_below_usable_involute() {
    assert_field(
        ModelParameters {
            root_diameter1: 143.5 * MM,
            ..Default::default()
        },
        "outsideDiameter2",
        "usable involute",
    );
}

/// Tip reaching the mating root circle: a - r_a2 - r_f1 <= 0.
#[test]
fn rejects_tip_touching_mating_root() {
    assert_field(
        ModelParameters {
            outside_diameter2: 160.0 * MM,
            ..Default::default()
        },
        "outsideDiameter2",
        "mating root",
    );
}

/// Contact ratio below 1: 153 mm tips give eps = 0.93 (G5).
#[test]
fn rejects_contact_ratio_below_one() {
    assert_field(
        ModelParameters {
            outside_diameter1: 153.0 * MM,
            outside_diameter2: 153.0 * MM,
            ..Default::default()
        },
        "outsideDiameter1",
        "contact ratio",
    );
}

/// Centre distance below r_b1 + r_b2 = 140.95 mm: acos argument above 1.
#[test]
fn rejects_centre_distance_below_base_radii() {
    assert_field(
        ModelParameters {
            center_distance: 140.0 * MM,
            ..Default::default()
        },
        "centerDistance",
        "sum of the base radii",
    );
}

/// Centre distance too small for the tooth thicknesses: at a = 149.5 mm
/// the 4.64 mm teeth would need about -0.26 mm of backlash.
#[test]
fn rejects_tight_mesh() {
    assert_field(
        ModelParameters {
            center_distance: 149.5 * MM,
            ..Default::default()
        },
        "centerDistance",
        "backlash",
    );
}

fn relief(amount: f64, start: f64) -> Relief {
    Relief {
        amount,
        start_roll_angle: start,
        shape: ReliefShape::Linear,
    }
}

/// Relief amounts must be >= 0 and start inside the active profile.
#[test]
fn rejects_bad_reliefs() {
    let p = ModelParameters::default();
    let g = GearPair::new(&p).unwrap();
    let check = |q: ModelParameters, field: &str| {
        let e = build_mesh_table(&g, &q, 300.0, 64).expect_err("must be rejected");
        assert_eq!(e.field, field, "{e}");
    };
    let inside = g.pinion_roll_angle(g.hpstc);
    check(
        ModelParameters {
            tip_relief1: relief(-UM, inside),
            ..p.clone()
        },
        "tipRelief1",
    );
    check(
        ModelParameters {
            tip_relief2: relief(10.0 * UM, 0.1),
            ..p.clone()
        },
        "tipReliefStart2",
    );
    check(
        ModelParameters {
            root_relief1: relief(10.0 * UM, 1.0),
            ..p.clone()
        },
        "rootReliefStart1",
    );
    check(
        ModelParameters {
            pitch_error2: f64::INFINITY,
            ..p.clone()
        },
        "pitchError2",
    );
    // Too few samples.
    assert_eq!(
        build_mesh_table(&g, &p, 300.0, 2).unwrap_err().field,
        "meshSamples"
    );
}

/// The FMU's entry point returns the same named error, and it converts to
/// the crate's ModelError::Geometry with the full message (FMU turns it into fmi2Error).
#[test]
fn mesh_model_reports_geometry_errors() {
    let p = ModelParameters {
        outside_diameter1: 140.5 * MM,
        ..Default::default()
    };
    let e = mesh_model_from_gear(&p).unwrap_err();
    assert_eq!(e.field, "outsideDiameter1");
    let model_error: gearpair::model::error::ModelError = e.clone().into();
    assert_eq!(
        model_error,
        gearpair::model::error::ModelError::Geometry(e.clone())
    );
    assert_eq!(model_error.to_string(), e.to_string());
    // J2 = 0 means "from the geometry" (ModelParameters::inertias); a
    // negative inertia is the invalid one, rejected by name.
    let p = ModelParameters {
        j2: -1.0,
        ..Default::default()
    };
    assert_eq!(mesh_model_from_gear(&p).unwrap_err().field, "J2");
}
