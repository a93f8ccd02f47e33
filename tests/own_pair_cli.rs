//! A user's own pair through the command line (README "Your own gear pair",
//! docs/cli.md): `gearpair study --params FILE` with the 23/47 pair given
//! by z, m, alpha, b and the profile shifts alone gives the study of the
//! same pair given by its explicit ISO 21771 dimensions (tests/cli.rs's
//! PAIR_23_47), and a module in mm is refused with the unit hint.

mod cli_common;
use cli_common::{gearpair, json};

const POINT: [&str; 7] = [
    "study",
    "--speed-rpm",
    "3000",
    "--torque",
    "150",
    "--oil-temp",
    "50",
];

/// The pair as a gear engineer gives it: ISO 53 profile A, 0.05 mm
/// thinning per tooth (the allowance tests/cli.rs's explicit values use).
const BY_SHIFTS: &str = "\
# the 23/47 pair by z, m, alpha, x
z1 = 23
z2 = 47
module = 0.004                        # 4 mm
pressureAngle = 0.3490658503988659    # 20 deg
faceWidth = 0.025
profileShift1 = 0.3
profileShift2 = -0.1
dedendumCoefficient = 1.25            # ISO 53 profile A
toothThicknessAllowance1 = 5e-5
toothThicknessAllowance2 = 5e-5
";

/// The same pair by its ISO 21771 dimensions (tests/cli.rs PAIR_23_47:
/// a = 140.784 mm, d_a 102.368 / 195.168 mm with the tip shortening, d_f
/// 84.4 / 177.2 mm, s = m (pi/2 + 2 x tan alpha) - 0.05 mm).
const EXPLICIT: [(&str, &str); 12] = [
    ("z1", "23"),
    ("z2", "47"),
    ("module", "0.004"),
    ("pressureAngle", "0.3490658503988659"),
    ("faceWidth", "0.025"),
    ("centerDistance", "0.14078375519122924"),
    ("outsideDiameter1", "0.10236751038245845"),
    ("outsideDiameter2", "0.19516751038245844"),
    ("rootDiameter1", "0.0844"),
    ("rootDiameter2", "0.1772"),
    ("toothThickness1", "0.007106713869418472"),
    ("toothThickness2", "0.005942009119766625"),
];

/// Same study from the shifts as from the explicit dimensions: the contact
/// ratio to 1e-12 and zeta's mean and maximum to 1e-9 (the derived tips
/// differ from the explicit decimal strings in the last bits only).
#[test]
fn study_by_profile_shifts_equals_the_explicit_pair() {
    let dir = std::env::temp_dir().join(format!("gearpair-own-pair-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("pair.txt");
    std::fs::write(&file, BY_SHIFTS).unwrap();
    let by_shifts = json(&[&POINT[..], &["--params", file.to_str().unwrap(), "--json"]].concat());
    let mut args: Vec<String> = POINT.iter().map(|s| s.to_string()).collect();
    for (k, v) in EXPLICIT {
        args.push("--set".into());
        args.push(format!("{k}={v}"));
    }
    args.push("--json".into());
    let explicit = json(&args.iter().map(String::as_str).collect::<Vec<_>>());
    let f = |r: &serde_json::Value, a: &str, b: &str| r[a][b].as_f64().unwrap();
    let (e1, e2) = (
        f(&by_shifts, "mesh", "contact_ratio"),
        f(&explicit, "mesh", "contact_ratio"),
    );
    println!("contact ratio {e1} (shifts) vs {e2} (explicit)");
    assert!((e1 - e2).abs() < 1e-12, "{e1} vs {e2}");
    for stat in ["mean", "max"] {
        let (a, b) = (f(&by_shifts, "zeta", stat), f(&explicit, "zeta", stat));
        assert!((a / b - 1.0).abs() < 1e-9, "zeta {stat}: {a} vs {b}");
    }
    // ISO 21771's contact ratio of the pair (tests/gear_basic_rack.rs
    // computes it independently: 1.58844), 0.2 %.
    assert!((e1 / 1.588437 - 1.0).abs() < 2e-3, "{e1}");
}

/// A module typed in mm is refused by the command line with the unit hint
/// of the FMU (param_spec::si_unit_hint), exit status 2.
#[test]
fn module_in_mm_is_refused_with_the_hint() {
    let out = gearpair(&[&POINT[..], &["--set", "module=4"]].concat());
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("did you mean 0.004 m = 4 mm?"), "{err}");
}
