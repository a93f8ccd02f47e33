//! The `gearpair study` / `gearpair profiles` command line (docs/fmu.md "The
//! damping study command"): one JSON object on stdout, and bad arguments
//! exit non-zero with a message on stderr.

mod cli_common;
use cli_common::gearpair;

/// docs/fmu.md: `gearpair study --speed-rpm 500 --torque 300 --oil-temp 50
/// --model full --json` prints one JSON object with the contract's
/// sections; "model" echoes the choice; at least 200 cycle samples.
#[test]
fn study_prints_the_contract_json() {
    let out = gearpair(&[
        "study",
        "--speed-rpm",
        "500",
        "--torque",
        "300",
        "--oil-temp",
        "50",
        "--model",
        "full",
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    assert_eq!(v["conditions"]["model"], "full");
    assert_eq!(v["conditions"]["speed_rpm"], 500.0);
    for key in ["zeta", "mesh", "pitch", "cycle"] {
        assert!(!v[key].is_null(), "missing {key}");
    }
    assert!(v["cycle"].as_array().unwrap().len() >= 200);
    let zeta = &v["zeta"];
    let (min, mean, max) = (
        zeta["min"].as_f64().unwrap(),
        zeta["mean"].as_f64().unwrap(),
        zeta["max"].as_f64().unwrap(),
    );
    assert!(0.0 < min && min < mean && mean < max);
}

/// Each bad invocation exits non-zero, prints nothing on stdout and names
/// the offending argument on stderr.
#[test]
fn bad_arguments_exit_nonzero_with_a_message() {
    let cases: [(&[&str], &str); 8] = [
        (
            &["study", "--torque", "300", "--oil-temp", "50", "--json"],
            "--speed-rpm",
        ),
        (
            &[
                "study",
                "--speed-rpm",
                "fast",
                "--torque",
                "300",
                "--oil-temp",
                "50",
                "--json",
            ],
            "--speed-rpm",
        ),
        (
            &[
                "study",
                "--speed-rpm",
                "-5",
                "--torque",
                "300",
                "--oil-temp",
                "50",
                "--json",
            ],
            "--speed-rpm",
        ),
        (
            &[
                "study",
                "--speed-rpm",
                "500",
                "--torque",
                "0",
                "--oil-temp",
                "50",
                "--json",
            ],
            "--torque",
        ),
        (
            &[
                "study",
                "--speed-rpm",
                "500",
                "--torque",
                "300",
                "--oil-temp",
                "50",
                "--model",
                "soft",
                "--json",
            ],
            "--model",
        ),
        (
            &[
                "study",
                "--speed-rpm",
                "500",
                "--torque",
                "300",
                "--oil-temp",
                "50",
                "--bogus",
                "--json",
            ],
            "--bogus",
        ),
        // outside the ATF table of docs/model.md sec. 7 (25..75 degC): a model error
        (
            &[
                "study",
                "--speed-rpm",
                "500",
                "--torque",
                "300",
                "--oil-temp",
                "150",
                "--json",
            ],
            "oilTemperature",
        ),
        (&["frobnicate"], "frobnicate"),
    ];
    for (args, needle) in cases {
        let out = gearpair(args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{args:?} succeeded");
        assert!(out.stdout.is_empty(), "{args:?} printed on stdout");
        assert!(
            err.contains(needle),
            "{args:?}: stderr '{err}' lacks '{needle}'"
        );
    }
}

/// `gearpair profiles` prints the path and the five snapshots of the
/// contact-point figure, in path order.
#[test]
fn profiles_prints_path_and_five_snapshots() {
    let out = gearpair(&[
        "profiles",
        "--speed-rpm",
        "2000",
        "--torque",
        "300",
        "--oil-temp",
        "50",
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let labels: Vec<&str> = v["snapshots"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["label"].as_str().unwrap())
        .collect();
    assert_eq!(
        labels,
        ["SAP", "SAP-LPSTC", "LPSTC", "pitch point", "HPSTC"]
    );
    assert!(v["path"].as_array().unwrap().len() > 100);
}

/// `gearpair study --map` reports through the operating map. At a map node
/// (500 rpm, 150 N m, 50 degC: nodes of the default axes, docs/damping.md
/// "Operating map") it equals the direct pass to the table's accuracy:
/// zeta mean, max and a1..a3 within 0.5% (the map's common phase grid
/// against the single-point table's own refined knots, measured < 0.1%).
#[test]
fn study_through_the_map_equals_the_direct_pass_at_a_node() {
    let args = [
        "study",
        "--speed-rpm",
        "500",
        "--torque",
        "150",
        "--oil-temp",
        "50",
        "--json",
    ];
    let direct = gearpair(&args);
    let mut with_map = args.to_vec();
    with_map.push("--map");
    let mapped = gearpair(&with_map);
    for out in [&direct, &mapped] {
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let a: serde_json::Value = serde_json::from_slice(&direct.stdout).unwrap();
    let b: serde_json::Value = serde_json::from_slice(&mapped.stdout).unwrap();
    let rel = |x: &serde_json::Value, y: &serde_json::Value| {
        let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
        ((x - y) / y).abs()
    };
    for key in ["mean", "max"] {
        let e = rel(&b["zeta"][key], &a["zeta"][key]);
        assert!(e < 5e-3, "zeta {key}: map vs direct {e}");
    }
    for k in 0..3 {
        let e = rel(&b["zeta"]["harmonics"][k], &a["zeta"]["harmonics"][k]);
        assert!(e < 5e-3, "a{}: map vs direct {e}", k + 1);
    }
}
