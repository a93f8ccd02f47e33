//! The `gearpair stiffness` command line (docs/fmu.md "The stiffness
//! command"): one JSON object with the contract's sections, the labelled
//! points, structural = body + beam, and bad arguments exit 2.

mod cli_common;
use cli_common::{gearpair, json};

/// The contract: conditions echo the arguments; positions hold SAP, LPSTC,
/// pitch, HPSTC, tip in order along the LOA; each tooth has structural =
/// body + beam (rounding 1e-12 relative); pair_stiffness = 1 / (sum of
/// both teeth's structural + contact); k_min <= k_mean <= k_max.
#[test]
fn stiffness_prints_the_contract_json() {
    let v = json(&["stiffness", "--torque", "200", "--model", "pem", "--json"]);
    assert_eq!(v["conditions"]["torque_nm"], 200.0);
    assert_eq!(v["conditions"]["model"], "pem");
    let positions = v["positions"].as_array().unwrap();
    let labels: Vec<&str> = positions
        .iter()
        .map(|p| p["label"].as_str().unwrap())
        .filter(|l| !l.is_empty())
        .collect();
    assert_eq!(labels, ["SAP", "LPSTC", "pitch", "HPSTC", "tip"]);
    let mut last = f64::NEG_INFINITY;
    for p in positions {
        let s = p["s"].as_f64().unwrap();
        assert!(s > last);
        last = s;
        let mut sum = 0.0;
        for tooth in ["tooth1", "tooth2"] {
            let t = &p[tooth];
            let f = |k: &str| t[k].as_f64().unwrap();
            assert!((f("structural") / (f("body") + f("beam")) - 1.0).abs() < 1e-12);
            sum += f("structural") + f("contact");
        }
        assert!((p["pair_stiffness"].as_f64().unwrap() * sum - 1.0).abs() < 1e-12);
    }
    let m = &v["mesh"];
    let k = |key: &str| m[key].as_f64().unwrap();
    assert!(k("k_min") <= k("k_mean") && k("k_mean") <= k("k_max"));
}

/// ISO has no per-tooth terms (null) and a constant pair stiffness c'
/// (11.05 N/(mm um) for the example, notes sec. 3, 2 decimals).
#[test]
fn iso_model_has_only_the_pair() {
    let v = json(&["stiffness", "--model", "iso", "--json"]);
    for p in v["positions"].as_array().unwrap() {
        assert!(p["tooth1"]["body"].is_null());
        assert!((p["pair_stiffness"].as_f64().unwrap() / 1e9 - 11.05).abs() < 0.01);
    }
}

#[test]
fn bad_arguments_exit_2() {
    for args in [
        &["stiffness", "--torque", "abc"][..],
        &["stiffness", "--torque", "nan"],
        &["stiffness", "--model", "fem"],
        &["stiffness", "--bogus"],
        &["stiffness", "--torque"],
    ] {
        let out = gearpair(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(!out.stderr.is_empty());
    }
}
