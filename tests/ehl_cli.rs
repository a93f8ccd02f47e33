//! The `gearpair ehl` command of docs/fmu.md: its JSON keys, and bad arguments.

mod cli_common;
use cli_common::gearpair;

/// docs/fmu.md: one JSON object with exactly these keys; the pitch-point film lies in the
/// 0.18-0.22 um band of docs/validation.md sec. 3.
#[test]
fn ehl_command_prints_the_documented_json() {
    let out = gearpair(&[
        "ehl",
        "--load",
        "2.13e5",
        "--radius",
        "0.012826",
        "--rolling-speed",
        "1.343",
        "--sliding-speed",
        "0",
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
    let obj = v.as_object().unwrap();
    let keys: Vec<&str> = obj.keys().map(|k| k.as_str()).collect();
    let mut expected = vec![
        "central_film",
        "min_film",
        "max_pressure",
        "hertz_pressure",
        "damping_per_length",
        "iterations",
        "residual",
        "converged",
    ];
    let mut sorted = keys.clone();
    sorted.sort();
    expected.sort();
    assert_eq!(sorted, expected);
    assert_eq!(obj["converged"], serde_json::Value::Bool(true));
    let hc = obj["central_film"].as_f64().unwrap();
    assert!(hc > 0.18e-6 && hc < 0.22e-6, "h_c = {hc}");
}

/// Bad arguments: non-zero exit and a message on stderr; `study` is not there yet.
#[test]
fn bad_arguments_fail_with_a_message() {
    for args in [
        vec![
            "ehl",
            "--load",
            "-1",
            "--radius",
            "0.01",
            "--rolling-speed",
            "1",
        ],
        vec!["ehl", "--load", "abc"],
        vec!["ehl", "--radius", "0.01"],
        vec![
            "ehl",
            "--load",
            "1e5",
            "--radius",
            "0.01",
            "--rolling-speed",
            "1",
            "--oil-temp",
            "100",
        ],
        vec!["ehl", "--frobnicate", "1"],
        vec!["nonsense"],
        vec!["study", "--speed-rpm", "500"],
    ] {
        let out = gearpair(&args);
        assert!(!out.status.success(), "{args:?} should fail");
        assert!(!out.stderr.is_empty(), "{args:?} should explain on stderr");
    }
}
