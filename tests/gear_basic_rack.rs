//! The geometry from the basic rack (gear::basic_rack, docs/fmu.md "A
//! user's own pair") against published worked values and against the
//! ISO 21771 formulas evaluated independently here; the gear engineer's
//! checks on pairs given by z, m, alpha, x.
//!
//! Every expected number names its source. "Computed independently" means
//! the formula is written out again in this file (with a bisection for the
//! inverse involute where the crate uses Newton's method), not taken from
//! the crate.

use gearpair::gear::basic_rack::{Source, inverse_involute, pair_dimensions, span_measurement};
use gearpair::gear::{GearPair, build_mesh_table, mesh_model_from_gear};
use gearpair::mesh::pipeline;
use gearpair::model::param_spec::{by_name, si_unit_hint};
use gearpair::model::params::{DEFAULT_DEDENDUM_COEFFICIENT, DampingModel, ModelParameters};
use std::f64::consts::PI;

const MM: f64 = 1.0e-3;

/// ISO 53:1998 profile A: h_aP* = 1, h_fP* = 1.25 (the rack of the
/// published examples below).
const ISO_53_DEDENDUM: f64 = 1.25;

fn involute(a: f64) -> f64 {
    a.tan() - a
}

/// inv^-1 by bisection on [0, 1.5] rad (an independent solver: the crate
/// uses Newton's method), to 1e-15 rad.
fn inverse_involute_bisection(value: f64) -> f64 {
    let (mut lo, mut hi) = (0.0_f64, 1.5_f64);
    while hi - lo > 1e-15 {
        let mid = 0.5 * (lo + hi);
        if involute(mid) < value {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The ISO 21771 / DIN 3960 dimensions of an external spur pair, computed
/// independently (SI): zero-backlash working pressure angle
/// inv(alpha_w) = inv(alpha) + 2 tan(alpha) (x1 + x2)/(z1 + z2), centre
/// distance a = a_d cos(alpha)/cos(alpha_w), tip alteration
/// k m = min(0, a - a_d - (x1 + x2) m), tip diameters
/// d_a = z m + 2 m (h_aP* + x) + 2 k m, root diameters
/// d_f = z m - 2 m (h_fP* - x), and the transverse contact ratio
/// eps = (sqrt(r_a1^2 - r_b1^2) + sqrt(r_a2^2 - r_b2^2) - a sin(alpha_w)) / (pi m cos(alpha)).
struct Oracle {
    alpha_w: f64,
    a: f64,
    tip_alteration: f64,
    d_a: [f64; 2],
    d_f: [f64; 2],
    d_b: [f64; 2],
    eps: f64,
}

fn oracle(z: [i32; 2], m: f64, alpha_deg: f64, x: [f64; 2], h_ap: f64, h_fp: f64) -> Oracle {
    let alpha = alpha_deg.to_radians();
    let (z1, z2) = (f64::from(z[0]), f64::from(z[1]));
    let a_d = m * (z1 + z2) / 2.0;
    let alpha_w =
        inverse_involute_bisection(involute(alpha) + 2.0 * alpha.tan() * (x[0] + x[1]) / (z1 + z2));
    let a = a_d * alpha.cos() / alpha_w.cos();
    let km = (a - a_d - (x[0] + x[1]) * m).min(0.0);
    let d_a = [0, 1].map(|i| f64::from(z[i]) * m + 2.0 * m * (h_ap + x[i]) + 2.0 * km);
    let d_f = [0, 1].map(|i| f64::from(z[i]) * m - 2.0 * m * (h_fp - x[i]));
    let d_b = [0, 1].map(|i| f64::from(z[i]) * m * alpha.cos());
    let roll = |i: usize| ((d_a[i] / 2.0).powi(2) - (d_b[i] / 2.0).powi(2)).sqrt();
    let eps = (roll(0) + roll(1) - a * alpha_w.sin()) / (PI * m * alpha.cos());
    Oracle {
        alpha_w,
        a,
        tip_alteration: km,
        d_a,
        d_f,
        d_b,
        eps,
    }
}

/// A pair given by z, m, alpha, x and the ISO 53 A rack alone.
fn own_pair(z: [i32; 2], m: f64, alpha_deg: f64, x: [f64; 2], face_width: f64) -> ModelParameters {
    ModelParameters {
        z1: z[0],
        z2: z[1],
        module: m,
        pressure_angle: alpha_deg.to_radians(),
        face_width,
        profile_shift1: x[0],
        profile_shift2: x[1],
        dedendum_coefficient: ISO_53_DEDENDUM,
        bore_diameter1: 0.3 * f64::from(z[0]) * m,
        bore_diameter2: 0.3 * f64::from(z[1]) * m,
        ..Default::default()
    }
}

fn close(name: &str, value: f64, expected: f64, tol: f64) {
    assert!(
        (value - expected).abs() <= tol,
        "{name}: {value} vs {expected} (|diff| {:.3e} > {tol:.1e})",
        (value - expected).abs()
    );
}

/// The LK2011 example given by z, m, alpha alone derives its former
/// explicit dimensions to the last bit (docs/model.md sec. 7: 156, 140,
/// 4.64 and 150 mm), and its mesh model (load distribution, k(t), e(t))
/// and its EHL damping table are identical to those of the explicit
/// dimensions: every earlier result of the example stands.
#[test]
fn example_pair_is_unchanged_bit_for_bit() {
    let derived = ModelParameters::default();
    let explicit = ModelParameters {
        center_distance: 150.0e-3,
        outside_diameter1: 156.0e-3,
        outside_diameter2: 156.0e-3,
        root_diameter1: 140.0e-3,
        root_diameter2: 140.0e-3,
        tooth_thickness1: 4.64e-3,
        tooth_thickness2: 4.64e-3,
        ..Default::default()
    };
    let d = pair_dimensions(&derived).unwrap();
    assert!(d.all_derived());
    for g in d.gears {
        assert_eq!(
            (g.tip_diameter, g.root_diameter, g.tooth_thickness),
            (156.0e-3, 140.0e-3, 4.64e-3)
        );
    }
    assert_eq!(d.center_distance, 150.0e-3);
    let (gd, ge) = (
        GearPair::new(&derived).unwrap(),
        GearPair::new(&explicit).unwrap(),
    );
    for (a, b) in [(&gd.pinion, &ge.pinion), (&gd.gear, &ge.gear)] {
        assert_eq!(a.outside_radius, b.outside_radius);
        assert_eq!(a.root_radius, b.root_radius);
        assert_eq!(a.tooth_thickness, b.tooth_thickness);
        assert_eq!(a.form_roll_length, b.form_roll_length);
        assert_eq!(a.tool_tip_radius, b.tool_tip_radius);
    }
    assert_eq!(gd.contact_ratio, ge.contact_ratio);
    assert_eq!(gd.backlash, ge.backlash);
    assert_eq!(
        mesh_model_from_gear(&derived).unwrap(),
        mesh_model_from_gear(&explicit).unwrap()
    );
    // The EHL damping table (one transient tooth pass, eq. 10c) of the
    // frozen single-point table: zeta(t) and D_n(t) identical.
    let frozen = |p: ModelParameters| ModelParameters {
        damping_model: DampingModel::EhlFull,
        ..p
    };
    let (md, me) = (
        pipeline::initialize(&frozen(derived)).unwrap(),
        pipeline::initialize(&frozen(explicit)).unwrap(),
    );
    assert_eq!(md.mesh, me.mesh);
}

/// KHK Gear Technical Reference, "Calculation of profile shifted spur
/// gears", the worked example m 3 mm, 20 deg, z 12/24, x 0.6/0.36, as
/// reproduced at bolsover.com "Profile Shifted External Spur Gears" (items
/// 1-20; checked in that source): working centre distance 56.500 mm (a
/// design input there), a_d 54.000 mm, inv(alpha_w) 0.034317, alpha_w
/// 26.0888 deg, y 0.83333, d_b 33.8289/67.6579 mm, addenda 4.420/3.700 mm
/// (h_a1 = (1 + y - x2) m: the tip shortening of B5), d_a 44.840/79.400
/// mm, d_f 32.100/66.660 mm, contact ratio 1.202. Tolerances: half a unit
/// of the last printed digit. With the centre distance derived from the
/// shifts the pair runs at the zero-backlash 56.49987 mm (the oracle
/// below, computed independently; 56.500 to the table's 3 decimals) and
/// has the same tips and roots to the table's digits.
#[test]
fn khk_profile_shifted_example() {
    let derived = own_pair([12, 24], 3.0 * MM, 20.0, [0.6, 0.36], 20.0 * MM);
    let given = ModelParameters {
        center_distance: 56.5 * MM,
        ..derived.clone()
    };
    let g = GearPair::new(&given).unwrap_or_else(|e| panic!("{e}"));
    let u = g.in_use();
    let d = &g.dimensions;
    close("a_d", d.reference_center_distance / MM, 54.000, 5e-4);
    close(
        "inv(alpha_w)",
        involute(u.working_pressure_angle),
        0.034317,
        5e-7,
    );
    close(
        "alpha_w",
        u.working_pressure_angle.to_degrees(),
        26.0888,
        5e-5,
    );
    close(
        "y",
        (u.center_distance - d.reference_center_distance) / given.module,
        0.83333,
        5e-6,
    );
    close("d_b1", u.base_diameter1 / MM, 33.8289, 5e-5);
    close("d_b2", u.base_diameter2 / MM, 67.6579, 5e-5);
    close(
        "h_a1",
        (u.tip_diameter1 - u.reference_diameter1) / 2.0 / MM,
        4.420,
        5e-4,
    );
    close(
        "h_a2",
        (u.tip_diameter2 - u.reference_diameter2) / 2.0 / MM,
        3.700,
        5e-4,
    );
    close("d_a1", u.tip_diameter1 / MM, 44.840, 5e-4);
    close("d_a2", u.tip_diameter2 / MM, 79.400, 5e-4);
    close("d_f1", u.root_diameter1 / MM, 32.100, 5e-4);
    close("d_f2", u.root_diameter2 / MM, 66.660, 5e-4);
    close("eps", g.contact_ratio, 1.202, 5e-4);
    assert_eq!(d.gears[0].tip, Source::Derived);
    // The centre distance derived from the shifts.
    let g = GearPair::new(&derived).unwrap_or_else(|e| panic!("{e}"));
    let u = g.in_use();
    let o = oracle([12, 24], 3.0 * MM, 20.0, [0.6, 0.36], 1.0, ISO_53_DEDENDUM);
    close("a (derived)", u.center_distance, o.a, 1e-12);
    close("a (derived, table)", u.center_distance / MM, 56.500, 5e-4);
    close("d_a1 (derived)", u.tip_diameter1 / MM, 44.840, 5e-4);
    close("d_a2 (derived)", u.tip_diameter2 / MM, 79.400, 5e-4);
    close("eps (derived)", g.contact_ratio, 1.202, 5e-4);
    close("eps (derived) vs oracle", g.contact_ratio, o.eps, 1e-9);
}

/// FZG test gear type C (ISO 14635-1; FZG Munich, the pitting and scuffing
/// test gear): z 16/24, m 4.5 mm, 20 deg, x 0.1817/0.1715, a 91.5 mm,
/// d_a 82.46/118.36 mm, eps 1.44. These values could not be retrieved from
/// a stored source here; they are the commonly quoted data of the gear,
/// and they are consistent with each other: by the formulas of ISO 21771
/// (the independent oracle below) the published shifts give the published
/// centre distance to 0.0001 mm and, with the tip shortening k m =
/// -0.089 mm, the published tips to 0.005 mm. Asserted: the crate against
/// the published values (printed rounding: a 0.001 mm, d_a 0.005 mm, eps
/// 0.005) and against the oracle (1e-9 mm, 1e-9).
#[test]
fn fzg_type_c_test_gear() {
    let (z, m, x) = ([16, 24], 4.5 * MM, [0.1817, 0.1715]);
    let p = own_pair(z, m, 20.0, x, 14.0 * MM);
    let g = GearPair::new(&p).unwrap_or_else(|e| panic!("{e}"));
    let u = g.in_use();
    close("a", u.center_distance / MM, 91.5, 1e-3);
    close("d_a1", u.tip_diameter1 / MM, 82.46, 5e-3);
    close("d_a2", u.tip_diameter2 / MM, 118.36, 5e-3);
    close("eps", g.contact_ratio, 1.44, 5e-3);
    let o = oracle(z, m, 20.0, x, 1.0, ISO_53_DEDENDUM);
    close("a vs oracle", u.center_distance, o.a, 1e-12);
    close("d_a1 vs oracle", u.tip_diameter1, o.d_a[0], 1e-12);
    close("d_a2 vs oracle", u.tip_diameter2, o.d_a[1], 1e-12);
    close("k m vs oracle", u.tip_alteration, o.tip_alteration, 1e-12);
    close("eps vs oracle", g.contact_ratio, o.eps, 1e-9);
}

/// The done-when pair of the own-pair work: 23/47 teeth, m 4 mm, 20 deg,
/// x 0.3/-0.1, b 25 mm, given by nothing else. Against the ISO 21771
/// oracle computed independently (`oracle`): contact ratio within 0.2%,
/// tip diameters within 0.05 mm (the bounds), measured to 1e-12.
/// With the start value of the rack's dedendum (the LK2011 example's) and
/// with ISO 53 A's: the tips and the contact ratio do not depend on it.
#[test]
fn pair_23_47_matches_iso_21771() {
    let (z, m, x) = ([23, 47], 4.0 * MM, [0.3, -0.1]);
    for hf in [DEFAULT_DEDENDUM_COEFFICIENT, ISO_53_DEDENDUM] {
        let p = ModelParameters {
            dedendum_coefficient: hf,
            ..own_pair(z, m, 20.0, x, 25.0 * MM)
        };
        let g = GearPair::new(&p).unwrap_or_else(|e| panic!("h_fP* {hf}: {e}"));
        let u = g.in_use();
        let o = oracle(z, m, 20.0, x, 1.0, hf);
        println!(
            "h_fP* {hf}: eps {} (oracle {}), d_a {} / {} mm (oracle {} / {}), a {} mm, k m {} mm",
            g.contact_ratio,
            o.eps,
            u.tip_diameter1 / MM,
            u.tip_diameter2 / MM,
            o.d_a[0] / MM,
            o.d_a[1] / MM,
            u.center_distance / MM,
            u.tip_alteration / MM
        );
        assert!((g.contact_ratio / o.eps - 1.0).abs() < 2e-3);
        assert!((u.tip_diameter1 - o.d_a[0]).abs() < 0.05 * MM);
        assert!((u.tip_diameter2 - o.d_a[1]).abs() < 0.05 * MM);
        close("eps (1e-12)", g.contact_ratio, o.eps, 1e-12);
        close("d_a1 (1e-12)", u.tip_diameter1, o.d_a[0], 1e-12);
        close("d_a2 (1e-12)", u.tip_diameter2, o.d_a[1], 1e-12);
        close("d_f1", u.root_diameter1, o.d_f[0], 1e-12);
        close("d_f2", u.root_diameter2, o.d_f[1], 1e-12);
        close("d_b1", u.base_diameter1, o.d_b[0], 1e-12);
        close("alpha_w", u.working_pressure_angle, o.alpha_w, 1e-12);
        close("a", u.center_distance, o.a, 1e-12);
        // The backlash of the derived centre distance is the allowances'
        // alone, j_n = (A1 + A2) cos(alpha) (basic_rack module docs): with
        // the default 0.02413 m each, 2 x 0.02413 x 4 mm x cos 20 deg =
        // 0.1814 mm (first order in A: 1e-3 relative).
        let (a1, a2) = p.tooth_thickness_allowances();
        let expected = (a1 + a2) * 20f64.to_radians().cos();
        assert!((g.backlash / expected - 1.0).abs() < 1e-3, "{}", g.backlash);
    }
}

/// The span measurement of machinecalcs.com "Span Measurement Over Teeth
/// Calculator", its worked example: z 20, m 2 mm, 20 deg, x 0: k = 3,
/// W = 15.321 mm (checked in the source; the nominal tooth pi m / 2).
/// Independently: a shift x adds 2 x m sin(alpha) to W at the same k
/// (W = m cos(alpha) ((k - 0.5) pi + z inv(alpha)) + 2 x m sin(alpha)),
/// and an allowance A removes A cos(alpha).
#[test]
fn span_measurement_matches_worked_example() {
    let (m, alpha) = (2.0 * MM, 20f64.to_radians());
    let (k, w) = span_measurement(20, m, alpha, 0.0, PI * m / 2.0);
    assert_eq!(k, 3);
    close("W_3", w / MM, 15.321, 5e-4);
    let x = 0.2;
    let s = m * (PI / 2.0 + 2.0 * x * alpha.tan());
    let (kx, wx) = span_measurement(20, m, alpha, x, s);
    assert_eq!(kx, 3);
    close("W_3(x)", wx - w, 2.0 * x * m * alpha.sin(), 1e-15);
    let allowance = 50e-6;
    let (_, wa) = span_measurement(20, m, alpha, x, s - allowance);
    close("W_3(A)", wx - wa, allowance * alpha.cos(), 1e-15);
    // The example pair as the FMU reports it: z 50 spans k = 6 teeth
    // (round(50 x 20/180 + 0.5) = 6), W_6 = 3 cos 20 (5.5 pi + 50 inv 20)
    // - 0.0724 cos 20 = 50.743 mm.
    let u = GearPair::new(&ModelParameters::default()).unwrap().in_use();
    assert_eq!(u.span_teeth1, 6.0);
    let c = alpha.cos();
    let nominal = 3.0 * MM * c * (5.5 * PI + 50.0 * involute(alpha));
    close(
        "W_6",
        u.span_measurement1,
        nominal - (3.0 * MM * PI / 2.0 - 4.64 * MM) * c,
        1e-12,
    );
}

/// inverse_involute against the bisection over the working pressure
/// angles of shifted pairs (5-45 deg).
#[test]
fn newton_inverse_involute_agrees_with_bisection() {
    for deg in 5..=45 {
        let v = involute(f64::from(deg).to_radians());
        close(
            "inv^-1",
            inverse_involute(v).unwrap(),
            inverse_involute_bisection(v),
            2e-15,
        );
    }
}

/// A given centre distance with both shifts: the shifts are nominal and
/// the backlash follows from the centre distance (basic_rack module docs):
/// opening the KHK pair's tight-mesh 56.4999 mm by 0.1 mm opens the normal
/// backlash by 2 da sin(alpha_w) to first order, with alpha_w = 26.09 deg
/// (0.0880 mm + the allowances' (A1 + A2) cos(alpha)), and the tip
/// shortening follows the centre distance (k m = a - a_d - (x1 + x2) m,
/// still < 0: -0.280 mm instead of -0.380 mm). 0.2 mm below the tight
/// mesh (the allowances' 0.136 mm of backlash less 2 x 0.2 mm x sin 26.1
/// deg = 0.176 mm) the pair is refused naming centerDistance.
#[test]
fn given_centre_distance_sets_the_backlash() {
    let base = own_pair([12, 24], 3.0 * MM, 20.0, [0.6, 0.36], 20.0 * MM);
    let tight = GearPair::new(&base).unwrap();
    let da = 0.1 * MM;
    let wider = GearPair::new(&ModelParameters {
        center_distance: tight.center_distance + da,
        ..base.clone()
    })
    .unwrap();
    let increment = wider.backlash - tight.backlash;
    let alpha_w = tight.operating_pressure_angle;
    assert!(
        (increment / (2.0 * da * alpha_w.sin()) - 1.0).abs() < 0.02,
        "{increment}"
    );
    close(
        "k m",
        wider.dimensions.tip_alteration - tight.dimensions.tip_alteration,
        da,
        1e-12,
    );
    assert_eq!(wider.dimensions.center, Source::Given);
    let e = GearPair::new(&ModelParameters {
        center_distance: tight.center_distance - 0.2 * MM,
        ..base
    })
    .unwrap_err();
    assert_eq!(e.field, "centerDistance", "{e}");
    assert!(e.reason.contains("backlash"), "{e}");
}

/// The tooth thickness default scales with the module: the 23/47
/// pair (m 4 mm, here unshifted) gets 0.0241 x 4 mm thinning per tooth and
/// the allowances' backlash (A1 + A2) cos(alpha) = 0.18 mm; the former
/// fixed 4.64 mm teeth gave it (pi m - 2 x 4.64 mm) cos(alpha) = 3.09 mm
/// (the standard centre distance, G7), and given explicitly they get a
/// warning (W2: more than 4 x the ISO/TR 10064-2 minimum 2/3 (0.06 + 0.0005
/// a + 0.03 m) = 0.167 mm at a = 140 mm, m = 4 mm).
#[test]
fn tooth_thickness_default_scales_with_the_module() {
    let p = own_pair([23, 47], 4.0 * MM, 20.0, [0.0, 0.0], 25.0 * MM);
    let g = GearPair::new(&p).unwrap();
    let c = 20f64.to_radians().cos();
    close("2b", g.backlash, 2.0 * 0.02413 * 4.0 * MM * c, 1e-4 * MM);
    assert!(g.notes(&p).warnings.iter().all(|w| !w.contains("backlash")));
    let thin = ModelParameters {
        tooth_thickness1: 4.64 * MM,
        tooth_thickness2: 4.64 * MM,
        ..p
    };
    let g = GearPair::new(&thin).unwrap();
    close(
        "2b with 4.64 mm",
        g.backlash,
        (PI * 4.0 * MM - 2.0 * 4.64 * MM) * c,
        1e-12,
    );
    assert!((g.backlash / MM - 3.09).abs() < 0.005, "{}", g.backlash);
    let notes = g.notes(&thin);
    assert!(
        notes.warnings.iter().any(|w| w.contains("backlash")),
        "{notes:?}"
    );
}

/// Undercut is an error naming the profile shift and the smallest shift
/// without undercut: with the ISO 53 A rack (h_fP* 1.25, rho 0.38 m) the
/// rack's straight flank reaches (1.25 - 0.38 (1 - sin 20) - x) m below the
/// rolling line, which must not exceed r sin^2(alpha) = z m sin^2(alpha)/2:
/// x_min = 1.25 - 0.38 (1 - sin 20 deg) - z sin^2(20 deg)/2 = 0.2984 for
/// z = 12 (the textbook 1 - z sin^2(alpha)/2 with the rack's effective
/// addendum 1.0; computed independently). x = 0.30 is accepted.
#[test]
fn undercut_names_the_profile_shift_and_its_limit() {
    let a = 20f64.to_radians();
    let x_min = 1.25 - 0.38 * (1.0 - a.sin()) - 12.0 * a.sin().powi(2) / 2.0;
    let e = GearPair::new(&own_pair([12, 40], 3.0 * MM, 20.0, [0.0, 0.0], 20.0 * MM)).unwrap_err();
    assert_eq!(e.field, "profileShift1", "{e}");
    assert!(e.reason.contains("undercut"), "{e}");
    assert!(e.reason.contains(&format!("{x_min:.4}")), "{e} vs {x_min}");
    GearPair::new(&own_pair([12, 40], 3.0 * MM, 20.0, [0.30, 0.0], 20.0 * MM))
        .unwrap_or_else(|e| panic!("x = 0.30 > x_min = {x_min}: {e}"));
}

/// Pointed tips: a warning below 0.2 m of tip thickness (the design
/// minimum of Niemann and Winter), an error at 0. A 12-tooth pinion with
/// x = 0.6 (the KHK example's) has s_a = 0.2 m or so; with x = 1.0 and an
/// uncorrected addendum its tip comes to a point. The tip thickness is
/// checked against the involute formula s_a = d_a (s/d + inv(alpha) -
/// inv(alpha_a)), computed independently.
#[test]
fn pointed_tips_warn_then_fail() {
    let p = own_pair([12, 24], 3.0 * MM, 20.0, [0.8, 0.0], 20.0 * MM);
    let g = GearPair::new(&p).unwrap_or_else(|e| panic!("{e}"));
    let u = g.in_use();
    let alpha = 20f64.to_radians();
    let (d, d_a) = (12.0 * p.module, u.tip_diameter1);
    let alpha_a = (d * alpha.cos() / d_a).acos();
    let s = u.tooth_thickness1;
    let s_a = d_a * (s / d + involute(alpha) - involute(alpha_a));
    close("s_a", u.tip_thickness1, s_a, 1e-12);
    println!("s_a1 = {} m", s_a / p.module);
    assert!(s_a < 0.2 * p.module && s_a > 0.0, "{}", s_a / p.module);
    let notes = g.notes(&p);
    assert!(
        notes.warnings.iter().any(|w| w.contains("nearly pointed")),
        "{notes:?}"
    );
    let e = GearPair::new(&own_pair([12, 24], 3.0 * MM, 20.0, [1.3, 0.0], 20.0 * MM)).unwrap_err();
    assert_eq!(e.field, "profileShift1", "{e}");
    assert!(e.reason.contains("pointed"), "{e}");
}

/// Contact ratio below 1 is an error naming the rack's addendum
/// coefficient when the tips are derived: stub teeth h_aP* = 0.5 on the
/// example pair give eps = 0.89 (G5 with d_a = d + m).
#[test]
fn contact_ratio_below_one_is_an_error() {
    let e = GearPair::new(&ModelParameters {
        addendum_coefficient: 0.5,
        ..Default::default()
    })
    .unwrap_err();
    assert_eq!(e.field, "addendumCoefficient", "{e}");
    assert!(e.reason.contains("contact ratio"), "{e}");
}

/// Interference of the gear tip with the pinion's trochoid (contact below
/// its usable involute) is an error naming the rack's addendum coefficient
/// when the geometry is derived. A 25/200 pair, m 3 mm, x 0/0, with a long
/// addendum h_aP* = 1.1 on the ISO 53 A rack (h_fP* 1.25, rho 0.38 m):
/// the cutter's straight flank reaches only (1.25 - 0.38 (1 - sin 20 deg))
/// m = 1.0 m below the rolling line, so the pinion's involute starts at the
/// roll length s_F = r1 sin(alpha) - 1.0 m / sin(alpha) = 4.055 mm, while
/// the gear's 1.1 m addendum reaches down to s_A = a sin(alpha) -
/// sqrt(r_a2^2 - r_b2^2) = 3.544 mm (both computed independently). A
/// cutter with a 0.2 m tip radius (straight flank 1.25 - 0.2 (1 - sin 20
/// deg) = 1.118 m deep) clears it: s_F = 3.45 mm.
#[test]
fn interference_names_the_addendum() {
    let long_addendum = |rho: f64| ModelParameters {
        addendum_coefficient: 1.1,
        tool_tip_radius1: rho,
        ..own_pair([25, 200], 3.0 * MM, 20.0, [0.0, 0.0], 20.0 * MM)
    };
    let a = 20f64.to_radians();
    let (m, r1, r2) = (3.0 * MM, 37.5 * MM, 300.0 * MM);
    let s_f = |rho: f64| r1 * a.sin() - (1.25 * m - rho * (1.0 - a.sin())) / a.sin();
    let s_a = (r1 + r2) * a.sin() - ((r2 + 1.1 * m).powi(2) - (r2 * a.cos()).powi(2)).sqrt();
    println!(
        "s_A {} mm, s_F {} mm (rho 0.38 m), {} mm (0.2 m)",
        s_a / MM,
        s_f(0.38 * m) / MM,
        s_f(0.2 * m) / MM
    );
    assert!(s_a < s_f(0.38 * m) && s_a > s_f(0.2 * m));
    let e = GearPair::new(&long_addendum(0.0)).unwrap_err();
    assert_eq!(e.field, "addendumCoefficient", "{e}");
    assert!(e.reason.contains("usable involute"), "{e}");
    assert!(e.reason.contains(&format!("{s_a}")[..5]), "{e}");
    GearPair::new(&long_addendum(0.2 * m)).unwrap_or_else(|e| panic!("rho 0.2 m: {e}"));
}

/// A value outside its plausible SI range is refused with the unit hint
/// (param_spec::si_unit_hint): module = 4 (meant as mm) and faceWidth = 25,
/// both by the parameter's setter and by the geometry; pressureAngle = 20
/// (meant as deg).
#[test]
fn implausible_values_get_the_si_hint() {
    let p = ModelParameters::default();
    for (name, value, hint) in [
        ("module", 4.0, "did you mean 0.004 m = 4 mm?"),
        ("faceWidth", 25.0, "did you mean 0.025 m = 25 mm?"),
        ("pressureAngle", 20.0, "did you mean 0.349066 rad = 20 deg?"),
        (
            "toothThicknessAllowance1",
            72.0,
            "did you mean 0.000072 m = 72 um?",
        ),
    ] {
        let spec = by_name(name).unwrap();
        assert_eq!(
            spec.unit_hint(&p, value)
                .as_deref()
                .map(|h| h.contains(hint)),
            Some(true),
            "{name}"
        );
    }
    let e = GearPair::new(&ModelParameters {
        module: 4.0,
        ..Default::default()
    })
    .unwrap_err();
    assert_eq!(e.field, "module");
    assert!(e.reason.contains("did you mean 0.004 m = 4 mm?"), "{e}");
    let e = GearPair::new(&ModelParameters {
        face_width: 25.0,
        damping_model: DampingModel::ConstantZeta,
        ..Default::default()
    })
    .unwrap_err();
    assert_eq!(e.field, "faceWidth");
    assert!(e.reason.contains("0.025 m = 25 mm"), "{e}");
    // A value wrong in any unit gets no hint.
    assert_eq!(si_unit_hint(Some("m"), 1e9, |v| v < 1.0), None);
    // check_ranges (parameter sets built in Rust) carries it too.
    let e = ModelParameters {
        module: 4.0,
        ..Default::default()
    }
    .check_ranges()
    .unwrap_err();
    assert!(
        e.to_string().contains("did you mean 0.004 m = 4 mm?"),
        "{e}"
    );
}

/// The rack in use is told: a pair other than the example that keeps the
/// start value of dedendumCoefficient (the example's 1.667, not ISO 53's
/// 1.25) gets a warning; the example itself, and a pair with its own
/// rack, do not.
#[test]
fn the_example_rack_on_another_pair_is_warned_about() {
    let example = ModelParameters::default();
    let g = GearPair::new(&example).unwrap();
    assert!(
        g.notes(&example).warnings.is_empty(),
        "{:?}",
        g.notes(&example)
    );
    assert!(g.notes(&example).summary.contains("h_fP* 1.6667"));
    let own = ModelParameters {
        dedendum_coefficient: DEFAULT_DEDENDUM_COEFFICIENT,
        ..own_pair([23, 47], 4.0 * MM, 20.0, [0.3, -0.1], 25.0 * MM)
    };
    let g = GearPair::new(&own).unwrap();
    let w = g.notes(&own).warnings;
    assert!(w.iter().any(|w| w.contains("dedendumCoefficient")), "{w:?}");
    let iso = own_pair([23, 47], 4.0 * MM, 20.0, [0.3, -0.1], 25.0 * MM);
    let g = GearPair::new(&iso).unwrap();
    assert!(g.notes(&iso).warnings.is_empty(), "{:?}", g.notes(&iso));
}

/// The load distribution runs on a derived pair (the 23/47 pair): loads sum
/// to the normal load W = T1 / r_b1 at every knot.
#[test]
fn derived_pair_builds_its_mesh_table() {
    let p = own_pair([23, 47], 4.0 * MM, 20.0, [0.3, -0.1], 25.0 * MM);
    let g = GearPair::new(&p).unwrap();
    let t = build_mesh_table(&g, &p, 150.0, 64).unwrap();
    let w = g.normal_load(150.0);
    for (_, k) in t.knots() {
        let sum: f64 = k.pairs.iter().map(|q| q.load).sum();
        assert!((sum / w - 1.0).abs() < 1e-6, "{sum} vs {w}");
    }
}
