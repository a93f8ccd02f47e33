//! `gearpair sweep` (docs/fmu.md "The frequency response command"): the
//! JSON contract, CSV, bad arguments, thread-count independence, and the
//! example pair's frequency response with constant zeta against its f_n and
//! ISO 6336-1's n_E1.

use std::process::Command;

mod cli_common;

/// `gearpair sweep ARGS...`.
fn gearpair(args: &[&str]) -> std::process::Output {
    cli_common::gearpair(&[&["sweep"], args].concat())
}

fn json(args: &[&str]) -> serde_json::Value {
    serde_json::from_str(&cli_common::stdout(&gearpair(args))).expect("one JSON object")
}

fn num(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

const POINT_KEYS: [&str; 12] = [
    "direction",
    "speed_rpm",
    "mesh_frequency",
    "dte_mean",
    "dte_rms",
    "dte_pp",
    "force_max",
    "dynamic_factor",
    "separation_fraction",
    "backside_fraction",
    "zeta_mean",
    "periodic",
];

/// The docs/fmu.md object: conditions echo the arguments, every point key,
/// 2 x steps points with `both` (up in increasing speed, then down from the
/// top), f_mesh = z1 n / 60 (z1 = 50), dynamic factor = force_max /
/// (T1 / r_b1), pp >= 2 rms (Popoviciu's inequality on variances:
/// var <= (max - min)^2 / 4 for any bounded samples).
#[test]
fn sweep_prints_the_contract_json() {
    let v = json(&[
        "--from-rpm",
        "1000",
        "--to-rpm",
        "2000",
        "--steps",
        "3",
        "--torque",
        "300",
        "--oil-temp",
        "50",
        "--model",
        "const",
        "--zeta",
        "0.05",
        "--direction",
        "both",
        "--json",
    ]);
    assert_eq!(v["conditions"]["model"], "const");
    assert_eq!(num(&v["conditions"]["zeta"]), 0.05);
    assert_eq!(num(&v["conditions"]["torque_nm"]), 300.0);
    assert_eq!(num(&v["conditions"]["oil_temp_c"]), 50.0);
    assert!(num(&v["natural_frequency"]) > 0.0);
    assert!(num(&v["iso_resonance_speed_rpm"]) > 0.0);
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 6);
    let speeds: Vec<f64> = points.iter().map(|p| num(&p["speed_rpm"])).collect();
    assert_eq!(speeds, [1000.0, 1500.0, 2000.0, 2000.0, 1500.0, 1000.0]);
    for (i, p) in points.iter().enumerate() {
        for k in POINT_KEYS {
            assert!(!p[k].is_null(), "point {i}: {k} missing");
        }
        assert_eq!(p["direction"], if i < 3 { "up" } else { "down" });
        let f = num(&p["mesh_frequency"]);
        assert!((f - 50.0 * speeds[i] / 60.0).abs() < 1e-9 * f);
        assert_eq!(p["status"], "steady");
        assert!(p["error"].is_null());
        // ConstantZeta: the zeta output is zetaConstant at every sample.
        assert!((num(&p["zeta_mean"]) - 0.05).abs() < 1e-12);
        // dynamic factor = largest |mesh force| / static force T1 / r_b1.
        let static_force = num(&v["mesh"]["static_force"]);
        let k = num(&p["force_max"]) / static_force;
        assert!((num(&p["dynamic_factor"]) - k).abs() < 1e-12 * k);
        assert!(num(&p["dte_pp"]) >= 2.0 * num(&p["dte_rms"]));
    }
}

/// Bad arguments exit 2 with a message naming the problem.
#[test]
fn bad_arguments_exit_2() {
    let base = [
        "--from-rpm",
        "1000",
        "--to-rpm",
        "2000",
        "--steps",
        "3",
        "--torque",
        "300",
        "--oil-temp",
        "50",
    ];
    let with = |extra: &[&str], drop: Option<&str>| {
        let mut a: Vec<&str> = Vec::new();
        let mut i = 0;
        while i < base.len() {
            if Some(base[i]) != drop {
                a.push(base[i]);
                a.push(base[i + 1]);
            }
            i += 2;
        }
        a.extend_from_slice(extra);
        gearpair(&a)
    };
    let cases: Vec<(std::process::Output, &str)> = vec![
        (with(&[], Some("--steps")), "--steps"),
        (with(&["--model", "magic"], None), "--model"),
        (with(&["--model", "full", "--zeta", "0.1"], None), "--zeta"),
        (with(&["--direction", "sideways"], None), "--direction"),
        (with(&["--json", "--csv"], None), "--csv"),
        (with(&["--torque", "-5"], Some("--torque")), "--torque"),
        (with(&["--to-rpm", "500"], Some("--to-rpm")), "--to-rpm"),
        (with(&["--steps", "x"], Some("--steps")), "--steps"),
        (
            with(&["--from-rpm", "nan"], Some("--from-rpm")),
            "--from-rpm",
        ),
        (with(&["--bogus", "1"], None), "--bogus"),
        (with(&["--threads", "0"], None), "--threads"),
        (with(&["--max-cycles", "3"], None), "--max-cycles"),
        (with(&["--tolerance", "2"], None), "--tolerance"),
        (
            with(
                &["--oil-temp", "500", "--model", "pitch"],
                Some("--oil-temp"),
            ),
            "--oil-temp",
        ),
    ];
    for (out, needle) in cases {
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{needle}: {err}");
        assert!(err.contains(needle), "{needle} not named in: {err}");
        assert!(out.stdout.is_empty());
    }
}

/// `--csv`: a header of the point fields and one row per point.
#[test]
fn csv_has_a_header_and_a_row_per_point() {
    let out = gearpair(&[
        "--from-rpm",
        "1000",
        "--to-rpm",
        "1500",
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
        "--csv",
    ]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 3);
    let header: Vec<&str> = lines[0].split(',').collect();
    for k in POINT_KEYS {
        assert!(header.contains(&k), "{k} not in the header");
    }
    assert!(lines[1].starts_with("up,1000,"));
    assert!(lines[2].starts_with("up,1500,"));
}

/// Results do not depend on the thread count: the JSON of an EHL sweep
/// (the operating map's tooth passes and the per-speed models built in
/// parallel) is byte-identical with 1 and 2 threads.
#[test]
fn results_do_not_depend_on_the_thread_count() {
    let run = |threads: &str| {
        let out = gearpair(&[
            "--from-rpm",
            "1000",
            "--to-rpm",
            "2500",
            "--steps",
            "4",
            "--torque",
            "300",
            "--oil-temp",
            "50",
            "--model",
            "pitch",
            "--direction",
            "both",
            "--max-cycles",
            "300",
            "--threads",
            threads,
            "--json",
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        out.stdout
    };
    let one = run("1");
    let two = run("2");
    assert!(!one.is_empty());
    assert!(one == two, "1 and 2 threads differ");
}

/// The example pair, constant zeta 0.05, 300 N m, 1000-5000 rpm (step 50):
///
/// - ISO 6336-1 method B: c_gamma_alpha and m_red as computed independently
///   in the project's stiffness notes (c_gamma_alpha = 17.31 N/(mm um) for
///   the actual 5 mm dedendum; m_red = 0.03722 kg/mm for solid bodies, here
///   times (1 - q^4), q = 50/148, for the 50 mm bore), n_E1 from them to
///   0.1 %; and the project's speed of f_mesh = f_n differs from n_E1 by
///   exactly the stiffness ratio and the mass ratio:
///   n(f_n)/n_E1 = sqrt((k_m / b) / c_gamma_alpha * m_red / (m_e / b)).
/// - Primary resonance near f_mesh = f_n: the mesh at f_n is on the
///   resonant (separating) branch of the up sweep, and the largest dynamic
///   factor of the primary resonance (0.7-1.3 f_n) lies within 20 % below
///   f_n and not above it (the backlash nonlinearity softens: case B of
///   docs/validation.md sec. 4 jumps up at W = 0.80-0.83).
/// - The superharmonic near f_n/2 (the second STE harmonic at f_n): the
///   largest dynamic factor for 0.40-0.55 f_n exceeds 1.5 x the smallest one
///   between it and the primary resonance (0.55-0.75 f_n) (a stated, loose
///   criterion as for case C's superharmonic windows), with separation.
/// - Hysteresis: somewhere the up and down sweeps differ by > 10 % in the
///   dynamic factor (coexisting branches).
#[test]
fn example_pair_constant_zeta_resonances() {
    let v = json(&[
        "--from-rpm",
        "1000",
        "--to-rpm",
        "5000",
        "--steps",
        "81",
        "--torque",
        "300",
        "--oil-temp",
        "50",
        "--model",
        "const",
        "--zeta",
        "0.05",
        "--direction",
        "both",
        "--json",
    ]);
    let f_n = num(&v["natural_frequency"]);
    let iso = &v["iso"];
    let c_ga = num(&iso["c_gamma_alpha"]);
    let m_red = num(&iso["reduced_mass"]);
    let q4 = (50.0f64 / 148.0).powi(4);
    assert!((c_ga / 17.31e9 - 1.0).abs() < 1e-3, "c_gamma_alpha {c_ga}");
    assert!(
        (m_red / (37.22 * (1.0 - q4)) - 1.0).abs() < 1e-3,
        "m_red {m_red}"
    );
    let n_e1 = num(&v["iso_resonance_speed_rpm"]);
    let expect = 30000.0 / (std::f64::consts::PI * 50.0) * (c_ga * 1e-9 / (m_red * 1e-3)).sqrt();
    assert!(
        (n_e1 / expect - 1.0).abs() < 1e-9,
        "n_E1 {n_e1} vs {expect}"
    );
    let b = 0.020;
    let k_m = num(&v["mesh"]["mean_stiffness"]);
    let m_e = num(&v["mesh"]["equivalent_mass"]);
    let n_fn = num(&v["mesh"]["natural_frequency_speed_rpm"]);
    let ratio = ((k_m / b) / c_ga * m_red / (m_e / b)).sqrt();
    println!(
        "f_n = {f_n:.1} Hz at {n_fn:.0} rpm; n_E1 = {n_e1:.0} rpm; ratio {:.4} = \
         sqrt(stiffness {:.4} x mass {:.4})",
        n_fn / n_e1,
        (k_m / b) / c_ga,
        m_red / (m_e / b)
    );
    assert!((n_fn / n_e1 / ratio - 1.0).abs() < 1e-9);
    let points = v["points"].as_array().unwrap();
    let n = points.len() / 2;
    let at = |i: usize| {
        let p = &points[i];
        (
            num(&p["mesh_frequency"]) / f_n,
            num(&p["dynamic_factor"]),
            num(&p["separation_fraction"]),
        )
    };
    let up: Vec<(f64, f64, f64)> = (0..n).map(at).collect();
    let down: Vec<(f64, f64, f64)> = (0..n).map(|i| at(2 * n - 1 - i)).collect();
    let nearest = up
        .iter()
        .min_by(|a, b| (a.0 - 1.0).abs().total_cmp(&(b.0 - 1.0).abs()))
        .unwrap();
    assert!(nearest.2 > 0.0, "no separation at f_n: {nearest:?}");
    let max_in = |c: &[(f64, f64, f64)], lo: f64, hi: f64| {
        c.iter()
            .filter(|p| p.0 >= lo && p.0 <= hi)
            .copied()
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap()
    };
    let min_in = |c: &[(f64, f64, f64)], lo: f64, hi: f64| {
        c.iter()
            .filter(|p| p.0 >= lo && p.0 <= hi)
            .map(|p| p.1)
            .fold(f64::INFINITY, f64::min)
    };
    let primary = max_in(&up, 0.7, 1.3);
    println!("primary resonance (up): {primary:?}");
    assert!(
        primary.0 >= 0.8 && primary.0 <= 1.0,
        "primary peak at {} f_n",
        primary.0
    );
    let superharmonic = max_in(&up, 0.40, 0.55);
    let trough = min_in(&up, 0.55, 0.75);
    println!("superharmonic (up): {superharmonic:?}, trough {trough:.3}");
    assert!(superharmonic.1 > 1.5 * trough && superharmonic.2 > 0.0);
    let hysteresis = up
        .iter()
        .zip(&down)
        .map(|(a, b)| (b.1 / a.1 - 1.0).abs())
        .fold(0.0, f64::max);
    println!("largest up/down difference of the dynamic factor: {hysteresis:.3}");
    assert!(hysteresis > 0.1);
}

/// EHL damping (full model): zeta_mean falls with speed as in `gearpair
/// study`, and while the teeth never separate (550-800 rpm at 300 N m; at
/// 500 rpm the 7th mesh harmonic, 7 x 416.7 = 2917 Hz, meets the refined
/// PEM's mesh natural frequency of 2879 Hz and the teeth separate 4.5 % of
/// the time, docs/stiffness.md) it is
/// the study's zeta mean: the time mean of zeta(t) over whole mesh cycles at
/// a held speed is the phase mean of the table's zeta (the study's exact
/// cycle integral) up to the pinion's speed ripple (~1e-4) and the
/// rectangle rule of the substep samples across the LPSTC/HPSTC jumps
/// (O(1/n) of the jump with n ~ 200-350 samples per cycle): tolerance 1 %.
/// The sweep's tables come from one operating map over 550-800 rpm (nodes
/// at 550 and 800 rpm); between the nodes the map's interpolation error in
/// speed adds to that (<= 0.06 % here against a direct pass,
/// tests/sweep_map.rs), inside the same 1 %.
#[test]
fn ehl_zeta_mean_falls_with_speed_as_in_the_study() {
    let v = json(&[
        "--from-rpm",
        "550",
        "--to-rpm",
        "800",
        "--steps",
        "6",
        "--torque",
        "300",
        "--oil-temp",
        "50",
        "--model",
        "full",
        "--direction",
        "up",
        "--json",
    ]);
    let mut previous = (f64::INFINITY, f64::INFINITY);
    for p in v["points"].as_array().unwrap() {
        let rpm = num(&p["speed_rpm"]);
        let out = Command::new(env!("CARGO_BIN_EXE_gearpair"))
            .args(["study", "--speed-rpm", &rpm.to_string()])
            .args([
                "--torque",
                "300",
                "--oil-temp",
                "50",
                "--model",
                "full",
                "--json",
            ])
            .output()
            .unwrap();
        assert!(out.status.success());
        let study: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let (ours, theirs) = (num(&p["zeta_mean"]), num(&study["zeta"]["mean"]));
        println!(
            "{rpm} rpm: sweep zeta_mean {ours:.6e}, study {theirs:.6e}, separated {}",
            num(&p["separation_fraction"])
        );
        assert_eq!(num(&p["separation_fraction"]), 0.0, "{rpm} rpm separates");
        assert_eq!(num(&p["backside_fraction"]), 0.0);
        assert!(
            (ours / theirs - 1.0).abs() < 0.01,
            "{rpm} rpm: {ours} vs {theirs}"
        );
        assert!(
            ours < previous.0 && theirs < previous.1,
            "{rpm} rpm: does not fall"
        );
        previous = (ours, theirs);
    }
}
