//! `gearpair efficiency` (src/commands/efficiency.rs; docs/fmu.md "Mixed
//! lubrication and efficiency"; docs/efficiency.md): the JSON contract, its
//! agreement with the FMU's cycle-mean meshPowerLoss, the FMU's friction
//! outputs, a Stribeck curve, and the friction against the published
//! formulas as plausibility bands.

use gearpair::commands::efficiency::{EfficiencyConditions, EfficiencyReport, run_efficiency};
use gearpair::cosim::Slave;
use gearpair::mesh::mixed::SMOOTH_FILM_PARAMETER;
use gearpair::model::io::Inputs;
use gearpair::model::params::{
    DampingModel, DriveMode, EyringStressLaw, MapParameters, ModelParameters, SurfaceParams,
};

mod cli_common;

fn at(speed_rpm: f64, rq: f64, law: EyringStressLaw) -> ModelParameters {
    let mut p = ModelParameters {
        surface: SurfaceParams {
            roughness1: rq,
            roughness2: rq,
            ..SurfaceParams::default()
        },
        ..ModelParameters::default()
    };
    p.eyring_stress.law = law;
    EfficiencyConditions {
        speed_rpm,
        torque_nm: 300.0,
        oil_temp_c: 50.0,
    }
    .apply(&p)
}

fn report(speed_rpm: f64, rq: f64, law: EyringStressLaw) -> EfficiencyReport {
    run_efficiency(&at(speed_rpm, rq, law)).expect("efficiency")
}

/// The JSON object has the fields of docs/fmu.md, the parts add up
/// (power_loss = sliding + rolling, efficiency = 1 - P/P_in, P_in = T1 w1;
/// round-off), the cycle holds >= 200 samples whose mean is the
/// power_loss to 1% (400 samples of a piecewise-linear function with two
/// jumps per cycle against its exact integral), and H_V is that of
/// docs/validation.md sec. 5 (4 digits).
#[test]
fn report_follows_the_contract() {
    let r = report(2000.0, 0.3e-6, EyringStressLaw::Constant);
    let json: serde_json::Value = serde_json::to_value(&r).unwrap();
    for key in [
        "conditions",
        "efficiency",
        "power_loss",
        "sliding_loss",
        "rolling_loss",
        "mean_friction_coefficient",
        "min_film_parameter",
        "asperity_load_share",
        "iso_tr_14179_2",
        "cycle",
    ] {
        assert!(json.get(key).is_some(), "missing {key}");
    }
    for key in ["H_V", "mu_mz", "power_loss"] {
        assert!(
            json["iso_tr_14179_2"].get(key).is_some(),
            "missing iso {key}"
        );
    }
    for key in [
        "roll_angle",
        "friction_coefficient",
        "power_loss",
        "film_parameter",
    ] {
        assert!(json["cycle"][0].get(key).is_some(), "missing cycle {key}");
    }
    assert!((r.power_loss - (r.sliding_loss + r.rolling_loss)).abs() < 1e-12 * r.power_loss);
    let p_in = 300.0 * 2000.0 * std::f64::consts::PI / 30.0;
    assert!((r.input_power - p_in).abs() < 1e-9 * p_in);
    assert!((r.efficiency - (1.0 - r.power_loss / p_in)).abs() < 1e-15);
    assert!(r.cycle.len() >= 200);
    let sampled = r.cycle.iter().map(|c| c.power_loss).sum::<f64>() / r.cycle.len() as f64;
    assert!(
        (sampled / r.power_loss - 1.0).abs() < 0.01,
        "{sampled} vs {}",
        r.power_loss
    );
    assert!((r.iso_tr_14179_2.h_v - 0.0986).abs() < 5e-5);
    let min_sampled = r
        .cycle
        .iter()
        .map(|c| c.film_parameter)
        .fold(f64::INFINITY, f64::min);
    assert!(r.min_film_parameter <= min_sampled + 1e-12);
    assert!(r.boundary_loss > 0.0 && r.boundary_loss < r.sliding_loss);
}

/// The report's power_loss is what the FMU's meshPowerLoss averages to at
/// the same point (docs/fmu.md): the co-simulation slave with dampingModel
/// 2, the same rough flanks and its map collapsed to the point (one tooth
/// pass, the frozen table), inertias x1000 (mesh vibration ~1e-3, as in
/// tests/damping_dynamics.rs) and T2 set so that the mean loss does not
/// decelerate the pair, over 40 mesh cycles: meshLossEnergy / time equals
/// the report's power_loss within 0.3% (the map's phase grid against the
/// single-point table: < 0.08% on zeta, docs/operating_map.md; the
/// vibration terms ~0.1%). With the smooth flanks and the
/// pressure-dependent Eyring stress too.
#[test]
fn agrees_with_the_fmu_mesh_power_loss() {
    for (rq, law) in [
        (0.3e-6, EyringStressLaw::Constant),
        (0.0, EyringStressLaw::PressureDependent),
    ] {
        let mut params = at(2000.0, rq, law);
        let expected = run_efficiency(&params).unwrap().power_loss;
        let (j1, j2) = params.inertias();
        params.j1 = 1000.0 * j1;
        params.j2 = 1000.0 * j2;
        params.damping_model = DampingModel::EhlFull;
        params.map = MapParameters {
            speed_min: params.nominal_speed,
            speed_max: params.nominal_speed,
            torque_min: params.nominal_torque,
            torque_max: params.nominal_torque,
            oil_temperature_min: params.oil_temperature,
            oil_temperature_max: params.oil_temperature,
        };
        let w1 = params.nominal_speed;
        let w2 = w1; // unity ratio
        let inputs = Inputs {
            t1: params.nominal_torque,
            t2: (params.nominal_torque * w1 - expected) / w2,
            oil_temperature: params.oil_temperature,
            ..Default::default()
        };
        let mut slave = Slave::new(params.clone(), inputs, 0.0).expect("slave");
        let period = 2.0 * std::f64::consts::PI / (w1 * 50.0);
        let cycles = 40;
        let steps = 400;
        let h = cycles as f64 * period / steps as f64;
        let mut t = 0.0;
        let start = slave.outputs().mesh_loss_energy;
        for _ in 0..steps {
            slave.do_step(t, h).expect("step");
            t += h;
        }
        let measured = (slave.outputs().mesh_loss_energy - start) / slave.physics_time();
        println!(
            "Rq {rq:e}, eyringStressLaw {}: efficiency power_loss {expected:.3} W, FMU meshPowerLoss \
             mean {measured:.3} W ({:+.3}%)",
            law.code(),
            100.0 * (measured / expected - 1.0)
        );
        assert!((measured / expected - 1.0).abs() < 3e-3);
    }
}

/// The FMU's friction outputs through the co-simulation slave (docs/fmu.md,
/// `dynamics` outputs): smooth flanks report filmParameter = 1000
/// (`SMOOTH_FILM_PARAMETER`) and no asperity share; rough ones (Rq 0.3 um,
/// 2000 rpm) filmParameter = centralFilm / sigma exactly (sigma =
/// sqrt(2) 0.3 um), an asperity share in (0, 5%) and a friction coefficient
/// equal to |frictionForce| / normal force where one pair carries the load
/// (5e-3: the two blends of the knot data, below; the friction outputs at
/// the single-pair samples).
#[test]
fn fmu_friction_outputs() {
    for rq in [0.0, 0.3e-6] {
        let mut params = at(2000.0, rq, EyringStressLaw::Constant);
        params.drive.mode = DriveMode::SpeedHeld;
        let p = params.clone();
        params.map = MapParameters {
            speed_min: p.nominal_speed,
            speed_max: p.nominal_speed,
            torque_min: p.nominal_torque,
            torque_max: p.nominal_torque,
            oil_temperature_min: p.oil_temperature,
            oil_temperature_max: p.oil_temperature,
        };
        let inputs = Inputs {
            t1: p.nominal_torque,
            t2: p.nominal_torque,
            reference_speed: p.nominal_speed,
            oil_temperature: p.oil_temperature,
            ..Default::default()
        };
        let mut slave = Slave::new(params, inputs, 0.0).expect("slave");
        let period = 2.0 * std::f64::consts::PI / (p.nominal_speed * 50.0);
        let h = period / 50.0;
        let sigma = std::f64::consts::SQRT_2 * rq;
        let (mut single, mut shares) = (0, Vec::new());
        let mut worst = 0.0f64;
        let mut t = 0.0;
        for _ in 0..200 {
            slave.do_step(t, h).unwrap();
            t += h;
            let o = slave.outputs();
            if rq == 0.0 {
                assert_eq!(o.film_parameter, SMOOTH_FILM_PARAMETER);
                assert_eq!(o.asperity_load_share, 0.0);
            } else {
                assert!(
                    (o.film_parameter - o.central_film / sigma).abs() < 1e-12 * o.film_parameter
                );
                shares.push(o.asperity_load_share);
            }
            assert!(o.friction_coefficient > 0.0 && o.friction_coefficient < 0.1);
            if o.tooth_pairs == 1 {
                single += 1;
                let normal = p.nominal_torque / slave.dynamics().base_radii().0;
                let mu = o.friction_force.abs() / normal;
                // The table's single pair carries W = T1/r_b1 (the
                // quasi-static load), so both ratios are the same quotient
                // of the same knot data, blended two ways between knots:
                // frictionCoefficient from the pair's interpolated D_n and
                // sliding factor g = R2n r1/r2 - R1n, frictionForce from
                // the interpolated products D_n R1n, D_n R2n
                // (src/dynamics/mod.rs, `Coefficients`). For linear
                // interpolation at weight t the two differ by exactly
                // t (1 - t) dD dg W per knot interval: second order, but
                // relative to D g it is (dD/D)(dg/g)/4, and g passes
                // through 0 at the pitch point, where F_sn -> 0 (measured:
                // 3e-6 away from it, 1.3e-3 at 10 mm/s sliding next to
                // it, printed); bound 5e-3.
                assert!(
                    (o.friction_coefficient - mu).abs() < 5e-3 * mu,
                    "{} vs {mu}",
                    o.friction_coefficient
                );
                worst = f64::max(worst, (o.friction_coefficient - mu).abs() / mu);
            }
        }
        assert!(single > 0);
        println!("Rq {rq:e}: frictionCoefficient vs |frictionForce|/W at one pair: {worst:.2e}");
        if rq > 0.0 {
            let max = shares.iter().cloned().fold(0.0, f64::max);
            println!("Rq {rq:e}: asperity share up to {max:.5}");
            assert!(max > 0.0 && max < 0.05);
        }
    }
}

/// A Stribeck curve (docs/efficiency.md): the mean friction coefficient
/// against pinion speed at fixed roughness (300 N m, 50 degC, 100 - 16000
/// rpm). The film's Eyring friction rises slowly with speed, the asperity
/// share falls as the film thickens, so each curve has its minimum inside
/// the range; it sits at a film parameter between 1 and 4 (the mixed to
/// full-film transition, lambda ~ 1-3 in the textbook picture) and moves to
/// higher speed with the roughness. Printed: the curves of docs/efficiency.md.
#[test]
fn stribeck_curve_has_its_minimum_inside() {
    let speeds = [100.0, 500.0, 2000.0, 8000.0, 16000.0];
    let mut minima = Vec::new();
    for rq in [0.1e-6, 0.3e-6, 0.5e-6] {
        let curve: Vec<(f64, f64, f64)> = speeds
            .iter()
            .map(|&n| {
                let r = report(n, rq, EyringStressLaw::Constant);
                (n, r.mean_friction_coefficient, r.min_film_parameter)
            })
            .collect();
        println!("Rq {rq:e}: (rpm, mean mu, min lambda) {curve:?}");
        let (k, &(n_min, mu_min, lambda_min)) = curve
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.1.total_cmp(&b.1.1))
            .unwrap();
        assert!(k > 0 && k + 1 < curve.len(), "minimum at an end: {curve:?}");
        assert!(curve[0].1 > mu_min && curve[curve.len() - 1].1 > mu_min);
        assert!(
            (1.0..=4.0).contains(&lambda_min),
            "lambda at the minimum {lambda_min}"
        );
        minima.push(n_min);
    }
    assert!(minima.windows(2).all(|w| w[1] >= w[0]), "{minima:?}");
}

/// The mean friction coefficient against the published formulas
/// (src/mesh/gear_friction.rs: ISO/TR 14179-2's mu_mz of Schlenk; Xu,
/// Kahraman et al. 2007; Benedict and Kelley 1961), each a plausibility
/// band with its own validity (ground gears, mineral or gear oils; none of
/// them for this ATF), at 500 / 2000 / 4000 rpm, 300 N m, 50 degC, Rq 0.3 um:
/// - with the Eyring stress law of Li and Kahraman 2010 (eyringStressLaw
///   1, the published constants) the model lies within a factor 3 of each;
/// - with the constant tau0 = 5 MPa (the default) it lies below all three:
///   the documented low end (docs/efficiency.md).
///
/// Printed: the table of docs/efficiency.md.
#[test]
fn friction_against_published_formulas() {
    for n in [500.0, 2000.0, 4000.0] {
        for law in [
            EyringStressLaw::Constant,
            EyringStressLaw::PressureDependent,
        ] {
            let r = report(n, 0.3e-6, law);
            let mu = r.mean_friction_coefficient;
            let refs = [
                ("ISO/TR 14179-2", r.iso_tr_14179_2.mu_mz),
                ("Xu-Kahraman 2007", r.friction_estimates.xu_kahraman_2007),
                (
                    "Benedict-Kelley 1961",
                    r.friction_estimates.benedict_kelley_1961,
                ),
            ];
            println!(
                "{n} rpm, eyringStressLaw {}: mu {mu:.4}, efficiency {:.5} (ISO {:.5}); {:?}",
                law.code(),
                r.efficiency,
                r.iso_tr_14179_2.efficiency,
                refs.iter()
                    .map(|(k, v)| format!("{k} {v:.4} (x{:.2})", mu / v))
                    .collect::<Vec<_>>()
            );
            for (name, v) in refs {
                match law {
                    EyringStressLaw::PressureDependent => {
                        assert!(mu / v > 1.0 / 3.0 && mu / v < 3.0, "{name}: {mu} vs {v}")
                    }
                    EyringStressLaw::Constant => assert!(mu < v, "{name}: {mu} vs {v}"),
                }
            }
        }
    }
}

/// The command line (docs/fmu.md "The efficiency command"): `--set` of the
/// roughness changes the result as the library's report says (the same
/// parameters, so the same numbers to the JSON's 17 digits), the text
/// report by default, and a roughness out of its range exits 2 with a
/// message naming it.
#[test]
fn command_line() {
    let run = |args: &[&str]| {
        let point = [
            "efficiency",
            "--speed-rpm",
            "2000",
            "--torque",
            "300",
            "--oil-temp",
            "50",
        ];
        cli_common::gearpair(&[&point[..], args].concat())
    };
    let out = run(&[
        "--set",
        "roughness1=3e-7",
        "--set",
        "roughness2=3e-7",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&cli_common::stdout(&out)).unwrap();
    let lib = report(2000.0, 0.3e-6, EyringStressLaw::Constant);
    assert_eq!(v["power_loss"].as_f64().unwrap(), lib.power_loss);
    assert_eq!(v["conditions"]["roughness1"].as_f64().unwrap(), 3e-7);
    let text = run(&[]);
    assert!(text.status.success());
    assert!(String::from_utf8_lossy(&text.stdout).contains("mesh efficiency"));
    let bad = run(&["--set", "roughness1=-1e-7"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("roughness1"));
}
