//! The `gearpair` command line as a whole (docs/cli.md): `--help` on every
//! command, `--version`, the FMU's parameters by name (`--set`, `--params`
//! in both formats) changing the result, the messages for an unknown name
//! and a value out of range, text output by default, and a reader that
//! closes the pipe early.

use gearpair::model::param_spec::{ParamAccess, by_name, out_of_range_real};
use gearpair::model::params::ModelParameters;
use std::io::Read;
use std::process::{Command, Output, Stdio};

mod cli_common;
use cli_common::{gearpair, json, stdout};

/// The commands that `gearpair --help` lists (so a command added later is
/// covered by the tests below with no change here).
fn commands() -> Vec<String> {
    let help = stdout(&gearpair(&["--help"]));
    let list = help
        .split("Commands:")
        .nth(1)
        .expect("a Commands: section")
        .split("\n\n")
        .next()
        .unwrap();
    list.lines()
        .filter_map(|l| l.split_whitespace().next())
        .filter(|c| *c != "help")
        .map(str::to_string)
        .collect()
}

/// `--help` and `-h` exit 0 on every command with its usage on stdout, and
/// every command takes the parameters by name (`--set`, `--params`).
#[test]
fn help_works_on_every_command() {
    let commands = commands();
    for c in [
        "study",
        "profiles",
        "sensitivity",
        "sweep",
        "stiffness",
        "ehl",
        "params",
    ] {
        assert!(commands.iter().any(|x| x == c), "{c} not in {commands:?}");
    }
    for c in &commands {
        for flag in ["--help", "-h"] {
            let text = stdout(&gearpair(&[c, flag]));
            assert!(
                text.contains(&format!("Usage: gearpair {c}")),
                "{c}: {text}"
            );
            assert!(text.contains("--set <NAME=VALUE>"), "{c} {flag}: no --set");
            assert!(text.contains("--params <FILE>"), "{c} {flag}: no --params");
            assert!(text.contains("--json"), "{c} {flag}: no --json");
        }
        let text = stdout(&gearpair(&["help", c]));
        assert!(text.contains(&format!("Usage: gearpair {c}")), "help {c}");
    }
}

/// `gearpair --version` (and on a command) prints the crate's version.
#[test]
fn version() {
    let expected = format!("gearpair {}\n", env!("CARGO_PKG_VERSION"));
    assert_eq!(stdout(&gearpair(&["--version"])), expected);
    assert_eq!(stdout(&gearpair(&["-V"])), expected);
    // A command's own --version names the command (clap): "gearpair-study 0.1.0".
    let text = stdout(&gearpair(&["study", "--version"]));
    assert!(
        text.ends_with(&format!(" {}\n", env!("CARGO_PKG_VERSION"))),
        "{text}"
    );
}

const POINT: [&str; 7] = [
    "study",
    "--speed-rpm",
    "2000",
    "--torque",
    "300",
    "--oil-temp",
    "50",
];

/// A cheap sweep: two speeds up, constant zeta.
const SWEEP: [&str; 15] = [
    "sweep",
    "--from-rpm",
    "1000",
    "--to-rpm",
    "2000",
    "--steps",
    "2",
    "--torque",
    "300",
    "--oil-temp",
    "50",
    "--model",
    "const",
    "--direction",
    "up",
];

fn study_with(extra: &[&str]) -> Output {
    let mut args = POINT.to_vec();
    args.extend_from_slice(extra);
    gearpair(&args)
}

/// An unknown name exits 2 before any run, naming it and the nearest
/// names; an input of the FMU that no command takes says why.
#[test]
fn unknown_parameter_names_suggest_the_nearest() {
    for (set, needles) in [
        (
            "modlue=0.004",
            &["unknown parameter 'modlue'", "did you mean module"][..],
        ),
        ("FaceWidth=0.02", &["did you mean faceWidth"]),
        ("tipRelief=1e-5", &["tipRelief1", "tipRelief2"]),
        ("T2=600", &["T2 is an input of the FMU"]),
    ] {
        let out = study_with(&["--set", set, "--json"]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{set}: {err}");
        assert!(out.stdout.is_empty());
        for n in needles {
            assert!(err.contains(n), "{set}: '{err}' lacks '{n}'");
        }
    }
}

/// A value outside the row's own range gets fmi2SetReal's message (the
/// row's `allowed` text through `param_spec::out_of_range_real`, the
/// function the FMU formats it with) and the SI unit; a value that is not
/// a number and an Integer code outside its set are refused too; exit 2.
#[test]
fn bad_values_get_the_range_message() {
    let ParamAccess::Real { set, .. } = by_name("faceWidth").unwrap().access else {
        panic!("faceWidth is Real")
    };
    let allowed = set(&mut ModelParameters::default(), -0.02).unwrap_err();
    let expected = out_of_range_real("faceWidth", -0.02, &allowed);
    for (args, needle) in [
        (vec!["--set", "faceWidth=-0.02"], expected.as_str()),
        (vec!["--set", "faceWidth=-0.02"], "(SI unit: m)"),
        (vec!["--set", "faceWidth=20mm"], "'20mm' is not a number"),
        // A module typed in mm gets the FMU's SI hint (param_spec::si_unit_hint).
        (vec!["--set", "module=4"], "did you mean 0.004 m = 4 mm?"),
        (vec!["--set", "tau0=inf"], "a finite number is required"),
        (
            vec!["--set", "dampingModel=5"],
            "dampingModel = 5 is out of range",
        ),
        (vec!["--set", "z1=23.5"], "'23.5' is not an integer"),
        (vec!["--set", "module"], "expected NAME=VALUE"),
        (vec!["--params", "/nonexistent/pair.toml"], "cannot read"),
        (
            vec!["--set", "nominalSpeed=100"],
            "nominalSpeed is given by --speed-rpm",
        ),
    ] {
        let out = study_with(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: '{err}' lacks '{needle}'");
    }
}

/// A pair other than the example by explicit geometry (23/47, m 4 mm,
/// x1 0.3, x2 -0.1; the values of ISO 21771 for the basic rack of ISO 53
/// profile A: working centre distance from inv alpha_w = inv alpha +
/// 2 tan alpha (x1 + x2)/(z1 + z2), tip diameters with the tip shortening
/// k m, root diameters d - 2 m (1.25 - x), tooth thicknesses m (pi/2 +
/// 2 x tan alpha) less 0.05 mm each for backlash).
const PAIR_23_47: [(&str, &str); 12] = [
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

/// The transverse contact ratio of ISO 21771 from the pair's own values:
/// eps = (sqrt(ra1^2 - rb1^2) + sqrt(ra2^2 - rb2^2) - a sin alpha_w) /
/// (pi m cos alpha), cos alpha_w = (rb1 + rb2) / a.
fn iso_contact_ratio(values: &[(&str, &str)]) -> f64 {
    let v = |n: &str| -> f64 {
        values
            .iter()
            .find(|(k, _)| *k == n)
            .unwrap()
            .1
            .parse()
            .unwrap()
    };
    let (m, alpha, a) = (v("module"), v("pressureAngle"), v("centerDistance"));
    let rb1 = 0.5 * m * v("z1") * alpha.cos();
    let rb2 = 0.5 * m * v("z2") * alpha.cos();
    let (ra1, ra2) = (0.5 * v("outsideDiameter1"), 0.5 * v("outsideDiameter2"));
    let alpha_w = ((rb1 + rb2) / a).acos();
    ((ra1 * ra1 - rb1 * rb1).sqrt() + (ra2 * ra2 - rb2 * rb2).sqrt() - a * alpha_w.sin())
        / (std::f64::consts::PI * m * alpha.cos())
}

fn temp_file(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("gearpair-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

/// `--set`, a `NAME = VALUE` file and a TOML file of the same pair give the
/// same study, one that is not the example's: the contact ratio is the
/// 23/47 pair's of ISO 21771 (computed above from the same values, 0.2 %
/// as the tolerance; the example pair's is 1.75), and zeta moves.
#[test]
fn set_and_params_files_change_the_pair() {
    let example = json(&[&POINT[..], &["--json"]].concat());
    let mut args: Vec<String> = POINT.iter().map(|s| s.to_string()).collect();
    for (k, v) in PAIR_23_47 {
        args.push("--set".into());
        args.push(format!("{k}={v}"));
    }
    args.push("--json".into());
    let by_set = json(&args.iter().map(String::as_str).collect::<Vec<_>>());

    let lines: String = std::iter::once("# the 23/47 pair of tests/cli.rs\n".to_string())
        .chain(
            PAIR_23_47
                .iter()
                .map(|(k, v)| format!("{k} = {v}   # SI\n")),
        )
        .collect();
    let line_file = temp_file("pair.txt", &lines);
    let mut toml = String::from("[pinion]\n");
    for (k, v) in PAIR_23_47 {
        if k == "z2" {
            toml.push_str("[gear]\n");
        }
        toml.push_str(&format!("{k} = {v}\n"));
    }
    let toml_file = temp_file("pair.toml", &toml);
    let mut reports = vec![by_set];
    for file in [&line_file, &toml_file] {
        let path = file.to_str().unwrap();
        reports.push(json(&[&POINT[..], &["--params", path, "--json"]].concat()));
    }
    for r in &reports[1..] {
        assert_eq!(r, &reports[0], "a file gives the same study as --set");
    }
    let eps = reports[0]["mesh"]["contact_ratio"].as_f64().unwrap();
    let expected = iso_contact_ratio(&PAIR_23_47);
    assert!(
        (eps / expected - 1.0).abs() < 2e-3,
        "{eps} vs ISO {expected}"
    );
    let example_eps = example["mesh"]["contact_ratio"].as_f64().unwrap();
    assert!(
        (eps - example_eps).abs() > 0.1,
        "{eps} vs example {example_eps}"
    );
    assert_ne!(reports[0]["zeta"]["mean"], example["zeta"]["mean"]);

    // --set after a file wins (files first, then --set), and a later file
    // over an earlier one.
    let path = line_file.to_str().unwrap();
    let other = temp_file("width.txt", "faceWidth = 0.028\n");
    let v = json(&[
        "params",
        "--params",
        path,
        "--params",
        other.to_str().unwrap(),
        "--json",
    ]);
    let width = |v: &serde_json::Value| {
        v["parameters"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| r["name"] == "faceWidth")
            .unwrap()["value"]
            .clone()
    };
    assert_eq!(width(&v), 0.028);
    let v = json(&[
        "params",
        "--set",
        "faceWidth=0.03",
        "--params",
        path,
        "--json",
    ]);
    assert_eq!(width(&v), 0.03);
}

/// Without `--json` every command prints text for a person (not JSON)
/// with the report's numbers; with it the JSON of the contract.
#[test]
fn text_output_by_default() {
    let text = stdout(&study_with(&[]));
    assert!(serde_json::from_str::<serde_json::Value>(&text).is_err());
    let v = json(&[&POINT[..], &["--json"]].concat());
    let eps = v["mesh"]["contact_ratio"].as_f64().unwrap();
    assert!(
        text.contains(&format!("contact ratio               {eps:.4}")),
        "{text}"
    );
    let cheap: [&[&str]; 4] = [
        &["stiffness"],
        &[
            "ehl",
            "--load",
            "2e5",
            "--radius",
            "0.0128",
            "--rolling-speed",
            "1.3",
        ],
        &["params"],
        &[&SWEEP[..], &["--quiet"]].concat(),
    ];
    for args in cheap {
        let text = stdout(&gearpair(args));
        assert!(
            serde_json::from_str::<serde_json::Value>(&text).is_err(),
            "{args:?} printed JSON by default"
        );
        assert!(text.lines().count() >= 3, "{args:?}: {text}");
    }
}

/// `gearpair params` lists every row of the specification with its value
/// in use; what a file or --set gave is marked and shown.
#[test]
fn params_lists_every_name() {
    let v = json(&["params", "--set", "module=0.004", "--json"]);
    let rows = v["parameters"].as_array().unwrap();
    for spec in gearpair::model::param_spec::PARAMETERS {
        assert!(
            rows.iter().any(|r| r["name"] == spec.name),
            "{} not listed",
            spec.name
        );
    }
    let module = rows.iter().find(|r| r["name"] == "module").unwrap();
    assert_eq!(module["value"], 0.004);
    assert_eq!(module["set"], true);
    assert_eq!(module["unit"], "m");
    let z1 = rows.iter().find(|r| r["name"] == "z1").unwrap();
    assert_eq!(
        (z1["value"].as_i64(), &z1["set"]),
        (Some(50), &false.into())
    );
}

/// A reader that closes the pipe (`gearpair ... | head`): before the
/// output (study) or in the middle of it (profiles' JSON, larger than a
/// pipe buffer), the command ends with status 0 and no panic.
#[test]
fn a_closed_pipe_is_not_a_panic() {
    let run = |args: &[&str], read: usize| {
        let mut child = Command::new(env!("CARGO_BIN_EXE_gearpair"))
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let mut out = child.stdout.take().unwrap();
        let mut buf = vec![0u8; read];
        out.read_exact(&mut buf).unwrap();
        drop(out);
        let result = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&result.stderr).to_string();
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        assert_eq!(result.status.code(), Some(0), "{args:?}: {err}");
    };
    run(&POINT, 0);
    let mut profiles = POINT.to_vec();
    profiles[0] = "profiles";
    profiles.push("--json");
    run(&profiles, 100);
}

/// The long commands report progress on stderr (a line per step when
/// stderr is not a terminal) and keep stdout for the report; `--quiet`
/// silences it.
#[test]
fn progress_goes_to_stderr() {
    let sensitivity = [
        "sensitivity",
        "--speed-rpm",
        "2000",
        "--torque",
        "300",
        "--oil-temp",
        "50",
        "--inputs",
        "J",
        "--threads",
        "1",
        "--json",
    ];
    let sweep = [&SWEEP[..], &["--json"]].concat();
    // Sensitivity: the default point and 4 per input; sweep: 2 points.
    for (args, last) in [
        (
            &sensitivity[..],
            "gearpair sensitivity: 5/5 initializations",
        ),
        (&sweep, "gearpair sweep: 2/2 up 2000 rpm"),
    ] {
        let out = gearpair(args);
        let text = stdout(&out);
        serde_json::from_str::<serde_json::Value>(&text).expect("stdout is the report");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.lines().last().unwrap().starts_with(last), "{err}");
        let quiet = gearpair(&[args, &["--quiet"]].concat());
        assert_eq!(stdout(&quiet), text);
        assert!(quiet.stderr.is_empty());
    }
}

/// The done-when case of the own-pair work: the 23/47 pair given only by
/// z1, z2, module, pressureAngle, faceWidth and the profile shifts runs
/// through `study --set` and `--params`, with the contact ratio of
/// ISO 21771 computed here from z, m, alpha, x alone (0.2 %, the issue's
/// tolerance): inv alpha_w = inv alpha + 2 tan alpha (x1 + x2)/(z1 + z2),
/// a = m (z1 + z2)/2 cos alpha / cos alpha_w, tip diameters
/// d + 2 m (h_aP* + x) + 2 k m with h_aP* = 1 and the tip shortening
/// k m = a - m (z1 + z2)/2 - (x1 + x2) m where negative (DIN 3960).
#[test]
fn pair_by_profile_shift_runs_through_study() {
    let pair = [
        ("z1", "23"),
        ("z2", "47"),
        ("module", "0.004"),
        ("pressureAngle", "0.3490658503988659"),
        ("faceWidth", "0.025"),
        ("profileShift1", "0.3"),
        ("profileShift2", "-0.1"),
    ];
    let (z1, z2, m, alpha, x1, x2) = (23.0_f64, 47.0_f64, 0.004, 20.0_f64.to_radians(), 0.3, -0.1);
    let inv = |a: f64| a.tan() - a;
    let target = inv(alpha) + 2.0 * alpha.tan() * (x1 + x2) / (z1 + z2);
    // Newton on inv(a) = target (d inv/da = tan^2 a).
    let mut aw = alpha;
    for _ in 0..50 {
        aw -= (inv(aw) - target) / aw.tan().powi(2);
    }
    let a0 = m * (z1 + z2) / 2.0;
    let a = a0 * alpha.cos() / aw.cos();
    let km = (a - a0 - (x1 + x2) * m).min(0.0);
    let ra = |z: f64, x: f64| 0.5 * (z * m + 2.0 * m * (1.0 + x) + 2.0 * km);
    let rb = |z: f64| 0.5 * z * m * alpha.cos();
    let (ra1, ra2, rb1, rb2) = (ra(z1, x1), ra(z2, x2), rb(z1), rb(z2));
    let expected = ((ra1 * ra1 - rb1 * rb1).sqrt() + (ra2 * ra2 - rb2 * rb2).sqrt() - a * aw.sin())
        / (std::f64::consts::PI * m * alpha.cos());

    let mut args: Vec<String> = POINT.iter().map(|s| s.to_string()).collect();
    for (k, v) in pair {
        args.push("--set".into());
        args.push(format!("{k}={v}"));
    }
    args.push("--json".into());
    let by_set = json(&args.iter().map(String::as_str).collect::<Vec<_>>());
    let lines: String = pair.iter().map(|(k, v)| format!("{k} = {v}\n")).collect();
    let file = temp_file("pair-by-shift.txt", &lines);
    let by_file = json(&[&POINT[..], &["--params", file.to_str().unwrap(), "--json"]].concat());
    assert_eq!(by_set, by_file, "a file gives the same study as --set");
    let eps = by_set["mesh"]["contact_ratio"].as_f64().unwrap();
    assert!(
        (eps / expected - 1.0).abs() < 2e-3,
        "contact ratio {eps} vs ISO 21771 {expected}"
    );
    assert!(by_set["zeta"]["mean"].as_f64().unwrap() > 0.0);
}
