//! The viscosity laws of `viscosityModel` (src/lubricant.rs header) against
//! their closed forms, the measured-table interpolation against the law it
//! was sampled from, and the bad-file matrix of `viscosityTable`.

use gearpair::ehl::{ContactConditions, EhlOptions, solve_steady};
use gearpair::lubricant::table::TABLE_HEADER;
use gearpair::lubricant::{
    ATF_TABLE, Lubricant, LubricantError, LubricantModel, ROELANDS_LN_ETA_INF, ROELANDS_PRESSURE,
    ROELANDS_TEMPERATURE_INF, TableProblem, ViscosityLaw,
};
use gearpair::model::params::{ModelParameters, ViscosityModel, ViscosityParams};

/// A file in the system temp directory, unique to this process and `name`.
fn temp_file(name: &str, contents: &[u8]) -> String {
    let path = std::env::temp_dir().join(format!(
        "gearpair-lubricant-{}-{name}.csv",
        std::process::id()
    ));
    std::fs::write(&path, contents).unwrap();
    path.to_string_lossy().into_owned()
}

fn params_with(viscosity: ViscosityParams, oil_temperature: f64) -> ModelParameters {
    ModelParameters {
        viscosity,
        oil_temperature,
        ..Default::default()
    }
}

/// Pressures at which the laws are compared [Pa]: 0 to 1.5 GPa in 10 MPa steps.
fn pressures() -> impl Iterator<Item = f64> {
    (0..=150).map(|i| i as f64 * 1.0e7)
}

/// Eq. (5) in Hermite form equals the monomial cubic c0 + c1 p + c2 p^2 +
/// c3 p^3 of the same four conditions (the expansion in
/// `TwoSlope::cubic_coefficients_gpa`) at every pressure of the transition,
/// and the straight lines outside it. Tolerance 1e-12 of ln(eta/eta0)
/// (round-off of the GPa-scaled cubic).
#[test]
fn two_slope_matches_its_closed_form() {
    for row in ATF_TABLE {
        let lub = Lubricant::from_params(&params_with(ViscosityParams::default(), row.temperature))
            .unwrap();
        let c = lub.cubic_coefficients_gpa().unwrap();
        for p in pressures() {
            let g = p / 1e9;
            let expected = if p < row.pa {
                row.alpha1 * p
            } else if p <= row.pb {
                c[0] + g * (c[1] + g * (c[2] + g * c[3]))
            } else {
                row.alpha1 * row.pt + row.alpha2 * (p - row.pt)
            };
            let got = lub.log_viscosity_ratio(p);
            assert!(
                (got - expected).abs() < 1e-12 * expected.abs().max(1.0),
                "T = {} K, p = {p}: {got} vs {expected}",
                row.temperature
            );
        }
    }
}

/// Barus: eta = eta0 exp(alpha p), slope alpha (closed form; tolerance
/// 1e-13 relative, round-off of exp). alpha = barusAlpha when given, else alpha1.
#[test]
fn barus_matches_its_closed_form() {
    let alpha = 22.0e-9;
    let v = ViscosityParams {
        model: ViscosityModel::Barus,
        barus_alpha: Some(alpha),
        ..Default::default()
    };
    let lub = Lubricant::from_params(&params_with(v.clone(), 323.15)).unwrap();
    assert!(matches!(lub.law, ViscosityLaw::Barus { .. }));
    assert_eq!(lub.eta0, 0.0178);
    for p in pressures() {
        let expected = 0.0178 * (alpha * p).exp();
        assert!((lub.viscosity(p) - expected).abs() < 1e-13 * expected);
        assert_eq!(lub.log_viscosity_slope(p), alpha);
    }
    let default_alpha = Lubricant::from_params(&params_with(
        ViscosityParams {
            barus_alpha: None,
            ..v
        },
        298.15,
    ))
    .unwrap();
    assert_eq!(default_alpha.law, ViscosityLaw::Barus { alpha: 18.7e-9 });
}

/// Roelands with its temperature term (Houpert 1985; module header):
/// eta = eta_R exp{(ln eta_R + 9.67)[(1 + p/p0)^Z ((T - 138)/(T_R - 138))^(-S0) - 1]},
/// evaluated here independently, at the reference temperature and 30 K off
/// it. Tolerance 1e-12 relative (round-off of powf/exp). The slope equals a
/// central difference (step 1 kPa; 1e-6 relative, truncation + round-off).
#[test]
fn roelands_matches_its_closed_form() {
    let (eta_r, t_r, z, s0) = (0.05, 313.15, 0.65, 1.3);
    let v = ViscosityParams {
        model: ViscosityModel::Roelands,
        roelands_z: z,
        roelands_s0: s0,
        roelands_reference_temperature: t_r,
        roelands_reference_viscosity: eta_r,
        ..Default::default()
    };
    for t in [t_r, t_r + 30.0, t_r - 15.0] {
        let lub = Lubricant::from_params(&params_with(v.clone(), t)).unwrap();
        let theta = (t - ROELANDS_TEMPERATURE_INF) / (t_r - ROELANDS_TEMPERATURE_INF);
        let closed = |p: f64| {
            eta_r
                * ((eta_r.ln() - ROELANDS_LN_ETA_INF)
                    * ((1.0 + p / ROELANDS_PRESSURE).powf(z) * theta.powf(-s0) - 1.0))
                    .exp()
        };
        assert!((lub.eta0 - closed(0.0)).abs() < 1e-12 * lub.eta0);
        for p in pressures() {
            let expected = closed(p);
            let got = lub.viscosity(p);
            assert!(
                (got - expected).abs() < 1e-12 * expected,
                "T = {t}, p = {p}: {got} vs {expected}"
            );
        }
        for p in [1e8, 5e8, 1e9] {
            let d = 1e3;
            let fd = (lub.log_viscosity_ratio(p + d) - lub.log_viscosity_ratio(p - d)) / (2.0 * d);
            assert!((fd - lub.log_viscosity_slope(p)).abs() < 1e-6 * fd);
        }
    }
}

/// The default Roelands constants (params::DEFAULT_ROELANDS_*) reproduce
/// the ATF of LK2011 Table 2 at low pressure: the equivalent alpha
/// Z (ln eta0 + 9.67)/p0 equals alpha1 = 15.6 1/GPa at 50 degC (Z rounded
/// to 3 digits: 1e-4 relative), and eta0 at 25 and 75 degC within the
/// residual of the S0 fit (0.7% and 1.1%; tolerance 1.5%).
#[test]
fn default_roelands_fluid_is_the_atf_at_low_pressure() {
    let v = ViscosityParams {
        model: ViscosityModel::Roelands,
        ..Default::default()
    };
    let at50 = Lubricant::from_params(&params_with(v.clone(), 323.15)).unwrap();
    assert!((at50.film_pressure_viscosity() - 15.6e-9).abs() < 1e-4 * 15.6e-9);
    for row in [ATF_TABLE[0], ATF_TABLE[2]] {
        let lub = Lubricant::from_params(&params_with(v.clone(), row.temperature)).unwrap();
        let rel = (lub.eta0 - row.eta0).abs() / row.eta0;
        assert!(
            rel < 0.015,
            "T = {}: eta0 {} vs {}",
            row.temperature,
            lub.eta0,
            row.eta0
        );
    }
}

/// Step of the sampled table [Pa] and its pressure range [Pa].
const TABLE_STEP: f64 = 0.05e9;
const TABLE_MAX_PRESSURE: f64 = 1.2e9;

/// eq. (5) at the three ATF temperatures, sampled every 50 MPa to 1.2 GPa.
fn two_slope_samples() -> String {
    let mut text = format!("# eq. (5), LK2011 ATF\n{TABLE_HEADER}\n");
    for row in ATF_TABLE {
        let lub = Lubricant::from_params(&params_with(ViscosityParams::default(), row.temperature))
            .unwrap();
        let n = (TABLE_MAX_PRESSURE / TABLE_STEP).round() as usize;
        for i in 0..=n {
            let p = i as f64 * TABLE_STEP;
            text.push_str(&format!(
                "{},{p:e},{:e}\n",
                row.temperature,
                lub.viscosity(p)
            ));
        }
    }
    text
}

/// The table model fed eq. (5)'s own samples (25/50/75 degC, every 50 MPa)
/// reproduces eq. (5):
/// - exactly at the samples and on the straight branches one sample away
///   from pa and pb (PCHIP keeps lines; linear extrapolation beyond 1.2 GPa
///   continues the alpha2 line): 1e-9;
/// - in between, ln(eta) within the linear-interpolation bound
///   h^2/8 max|f''| = 0.0174 (h = 50 MPa, max|f''| = 55.6 1/GPa^2 at pa,
///   25 degC, from the cubic's coefficients); measured: printed;
/// - between temperatures (37.5, 62.5 degC) with the same bound: ln(eta) of
///   eq. (5) is linear in T between ATF rows (`Lubricant::atf_row`: ln eta0,
///   alpha1, alpha2 linear; pa, pb, pt equal), as the table's T rule is.
#[test]
fn table_reproduces_the_two_slope_law_from_its_samples() {
    let path = temp_file("two-slope", two_slope_samples().as_bytes());
    let table_params = |t| {
        params_with(
            ViscosityParams {
                model: ViscosityModel::Table,
                table_path: path.clone(),
                ..Default::default()
            },
            t,
        )
    };
    let mut bound: f64 = 0.0;
    for row in ATF_TABLE {
        let c = Lubricant::from_params(&params_with(ViscosityParams::default(), row.temperature))
            .unwrap()
            .cubic_coefficients_gpa()
            .unwrap();
        let second = |g: f64| (2.0 * c[2] + 6.0 * c[3] * g).abs();
        let max_curvature = second(row.pa / 1e9).max(second(row.pb / 1e9)) / 1e18;
        bound = bound.max(TABLE_STEP * TABLE_STEP / 8.0 * max_curvature);
    }
    assert!((bound - 0.0174).abs() < 0.0005, "bound {bound}");
    let mut worst: f64 = 0.0;
    for t in [298.15, 310.65, 323.15, 335.65, 348.15] {
        let table = Lubricant::from_params(&table_params(t)).unwrap();
        let law = Lubricant::from_params(&params_with(ViscosityParams::default(), t)).unwrap();
        assert!((table.eta0 - law.eta0).abs() < 1e-9 * law.eta0);
        for i in 0..=1500 {
            let p = i as f64 * 1.0e6;
            let err = (table.viscosity(p).ln() - law.viscosity(p).ln()).abs();
            let on_sample = (p / TABLE_STEP - (p / TABLE_STEP).round()).abs() < 1e-9;
            // Straight where both neighbouring samples' secants are lines of eq. (5).
            let straight = p <= 0.35e9 || p >= 0.9e9;
            if on_sample || straight {
                assert!(err < 1e-9, "T = {t}, p = {p}: {err}");
            } else {
                assert!(err < bound, "T = {t}, p = {p}: {err} > {bound}");
            }
            worst = worst.max(err);
        }
    }
    println!("table vs eq. (5): max |d ln eta| = {worst:.3e} (bound {bound:.4})");
    std::fs::remove_file(&path).ok();
}

/// The EHL solver takes the selected law: one steady pitch-point contact of
/// the baseline (LK2011 example, 300 N m; load, radius and speed from the
/// worked example of docs/validation.md) solved with eq. (5) and with the table of its
/// samples gives the same film and damping, to the table's viscosity error
/// (up to 1.7% in eta inside the transition; tolerance 1%).
#[test]
fn ehl_solver_uses_the_table_law() {
    let path = temp_file("ehl", two_slope_samples().as_bytes());
    let law = Lubricant::from_params(&ModelParameters::default()).unwrap();
    let table = Lubricant::from_params(&params_with(
        ViscosityParams {
            model: ViscosityModel::Table,
            table_path: path.clone(),
            ..Default::default()
        },
        323.15,
    ))
    .unwrap();
    let c = ContactConditions::from_rolling_sliding(2.128e5, 12.826e-3, 1.343, 0.0, 226.4e9);
    let opts = EhlOptions::default();
    let a = solve_steady(&law, &c, &opts).unwrap();
    let b = solve_steady(&table, &c, &opts).unwrap();
    let rel = |x: f64, y: f64| (x - y).abs() / x.abs();
    println!(
        "pitch point: D {} vs {} ({:.2e}), h_c {} vs {}",
        a.damping_per_length,
        b.damping_per_length,
        rel(a.damping_per_length, b.damping_per_length),
        a.central_film,
        b.central_film
    );
    assert!(rel(a.damping_per_length, b.damping_per_length) < 0.01);
    assert!(rel(a.central_film, b.central_film) < 0.01);
    std::fs::remove_file(&path).ok();
}

/// Reads `contents` as a table and returns the error.
fn table_error(name: &str, contents: &[u8], oil_temperature: f64) -> (String, LubricantError) {
    let path = temp_file(name, contents);
    let e = LubricantModel::from_params(&params_with(
        ViscosityParams {
            model: ViscosityModel::Table,
            table_path: path.clone(),
            ..Default::default()
        },
        oil_temperature,
    ))
    .and_then(|m| m.at(oil_temperature))
    .unwrap_err();
    std::fs::remove_file(&path).ok();
    (path, e)
}

/// The bad-file matrix: every problem is named with the file and the line
/// (none for the whole file), as a typed `TableProblem`.
#[test]
fn bad_table_files_are_named_with_file_and_line() {
    let h = TABLE_HEADER;
    let good_rows = "323.15,0,0.0178\n323.15,1e8,0.08\n323.15,2e8,0.4\n";
    type Check = fn(&TableProblem) -> bool;
    let cases: Vec<(&str, String, Option<usize>, Check)> = vec![
        (
            "non-monotonic",
            format!("{h}\n323.15,0,0.0178\n323.15,2e8,0.4\n323.15,1e8,0.08\n"),
            Some(4),
            |p| {
                matches!(
                    p,
                    TableProblem::NonMonotonicPressure {
                        previous_line: 3,
                        ..
                    }
                )
            },
        ),
        (
            "repeated-pressure",
            format!("{h}\n323.15,0,0.0178\n323.15,0,0.0178\n323.15,1e8,0.08\n"),
            Some(3),
            |p| matches!(p, TableProblem::NonMonotonicPressure { .. }),
        ),
        (
            "zero-viscosity",
            format!("{h}\n323.15,0,0.0178\n323.15,1e8,0\n323.15,2e8,0.4\n"),
            Some(3),
            |p| matches!(p, TableProblem::NonPositiveViscosity(v) if *v == 0.0),
        ),
        (
            "negative-viscosity",
            format!("{h}\n# comment\n\n323.15,0,-0.0178\n"),
            Some(4),
            |p| matches!(p, TableProblem::NonPositiveViscosity(_)),
        ),
        (
            "too-few",
            format!("{h}\n{good_rows}348.15,0,0.0086\n348.15,1e8,0.03\n"),
            Some(5),
            |p| matches!(p, TableProblem::TooFewPoints { count: 2, .. }),
        ),
        ("no-rows", format!("{h}\n"), Some(1), |p| {
            matches!(p, TableProblem::TooFewPoints { count: 0, .. })
        }),
        (
            "bad-header",
            format!("T,p,eta\n{good_rows}"),
            Some(1),
            |p| matches!(p, TableProblem::BadHeader { .. }),
        ),
        ("empty", String::new(), None, |p| {
            matches!(p, TableProblem::NoHeader)
        }),
        ("field-count", format!("{h}\n323.15,0\n"), Some(2), |p| {
            matches!(p, TableProblem::FieldCount { found: 2 })
        }),
        (
            "not-a-number",
            format!("{h}\n323.15,zero,0.0178\n"),
            Some(2),
            |p| {
                matches!(
                    p,
                    TableProblem::NotANumber {
                        column: "pressure_Pa",
                        ..
                    }
                )
            },
        ),
        ("nan", format!("{h}\n323.15,0,NaN\n"), Some(2), |p| {
            matches!(
                p,
                TableProblem::NotANumber {
                    column: "viscosity_Pa_s",
                    ..
                }
            )
        }),
        (
            "negative-pressure",
            format!("{h}\n323.15,-1e5,0.0178\n"),
            Some(2),
            |p| matches!(p, TableProblem::NegativePressure(_)),
        ),
        (
            "zero-temperature",
            format!("{h}\n0,0,0.0178\n"),
            Some(2),
            |p| matches!(p, TableProblem::NonPositiveTemperature(_)),
        ),
        (
            "temperature-outside",
            format!("{h}\n{good_rows}"),
            None,
            |p| matches!(p, TableProblem::TemperatureOutside { .. }),
        ),
    ];
    for (name, contents, line, check) in cases {
        // 60 degC against a 50 degC-only table; the others fail before the temperature.
        let (path, e) = table_error(name, contents.as_bytes(), 333.15);
        let LubricantError::Table(t) = &e else {
            panic!("{name}: {e}")
        };
        assert!(check(&t.problem), "{name}: {e}");
        assert_eq!(t.line, line, "{name}: {e}");
        assert_eq!(t.path, path);
        let text = e.to_string();
        assert!(text.contains(&path), "{name}: {text}");
        if let Some(l) = line {
            assert!(text.contains(&format!("line {l}:")), "{name}: {text}");
        }
        assert_eq!(e.field(), "viscosityTable");
    }
    // Not UTF-8 text: unreadable, naming the file.
    let (path, e) = table_error("binary", &[0xff, 0xfe, 0x00, 0x80, b'\n'], 323.15);
    assert!(
        matches!(&e, LubricantError::Table(t) if matches!(t.problem, TableProblem::Unreadable(_))),
        "{e}"
    );
    assert!(e.to_string().contains(&path));
    // A directory is not a regular file: refused before it is opened.
    let dir = std::env::temp_dir().to_string_lossy().into_owned();
    let e = LubricantModel::from_params(&params_with(
        ViscosityParams {
            model: ViscosityModel::Table,
            table_path: dir.clone(),
            ..Default::default()
        },
        323.15,
    ))
    .unwrap_err();
    assert!(e.to_string().contains(&dir), "{e}");
    assert!(
        matches!(&e, LubricantError::Table(t) if matches!(t.problem, TableProblem::NotRegularFile { kind: "a directory" })),
        "{e}"
    );
    // Missing file, and no file name at all.
    for missing in ["/nonexistent/gearpair/oil.csv", ""] {
        let e = LubricantModel::from_params(&params_with(
            ViscosityParams {
                model: ViscosityModel::Table,
                table_path: missing.into(),
                ..Default::default()
            },
            323.15,
        ))
        .unwrap_err();
        assert!(
            matches!(&e, LubricantError::Table(t) if t.problem == TableProblem::Missing && t.path == missing),
            "{e}"
        );
    }
}

/// A one-temperature table is usable at that temperature (within 1 uK) and
/// names the temperature range otherwise; a good file with isotherms out of
/// order and comments is accepted and interpolates between neighbours.
#[test]
fn table_temperature_rules() {
    let text = format!(
        "{TABLE_HEADER}\n348.15,0,0.0086\n348.15,1e8,0.03\n348.15,3e8,0.2\n\
         # the cold isotherm\n298.15,0,0.0479\n298.15,1e8,0.3\n298.15,3e8,5.0\n"
    );
    let path = temp_file("two-isotherms", text.as_bytes());
    let model = LubricantModel::from_params(&params_with(
        ViscosityParams {
            model: ViscosityModel::Table,
            table_path: path.clone(),
            ..Default::default()
        },
        323.15,
    ))
    .unwrap();
    // Halfway in T: ln eta is the mean of the isotherms' (linear rule), at a sample pressure.
    let mid = model.at(323.15).unwrap();
    let expected = (0.03f64.ln() + 0.3f64.ln()) / 2.0;
    assert!((mid.viscosity(1e8).ln() - expected).abs() < 1e-12);
    assert!((model.at(298.15).unwrap().eta0 - 0.0479).abs() < 1e-15);
    let e = model.at(350.0).unwrap_err();
    assert!(e.to_string().contains("298.15..348.15"), "{e}");
    std::fs::remove_file(&path).ok();
}

/// Out-of-range constants of each law are named (FMU variable) with the range.
#[test]
fn law_constants_are_range_checked() {
    let cases: [(&str, ViscosityParams); 6] = [
        (
            "barusAlpha",
            ViscosityParams {
                model: ViscosityModel::Barus,
                barus_alpha: Some(-1e-9),
                ..Default::default()
            },
        ),
        (
            "barusAlpha",
            ViscosityParams {
                model: ViscosityModel::Barus,
                barus_alpha: Some(2e-7),
                ..Default::default()
            },
        ),
        (
            "roelandsZ",
            ViscosityParams {
                model: ViscosityModel::Roelands,
                roelands_z: 0.0,
                ..Default::default()
            },
        ),
        (
            "roelandsS0",
            ViscosityParams {
                model: ViscosityModel::Roelands,
                roelands_s0: -0.5,
                ..Default::default()
            },
        ),
        (
            "roelandsReferenceTemperature",
            ViscosityParams {
                model: ViscosityModel::Roelands,
                roelands_reference_temperature: 120.0,
                ..Default::default()
            },
        ),
        (
            "roelandsReferenceViscosity",
            ViscosityParams {
                model: ViscosityModel::Roelands,
                roelands_reference_viscosity: 1e-5,
                ..Default::default()
            },
        ),
    ];
    for (field, v) in cases {
        let e = Lubricant::from_params(&params_with(v, 323.15)).unwrap_err();
        assert_eq!(e.field(), field, "{e}");
        assert!(e.to_string().contains("out of range"), "{e}");
    }
}

/// The initialization pipeline (load table, tooth pass, EHL fill; what the
/// FMU and `gearpair study` run) takes the selected law: the table of eq.
/// (5)'s samples gives the baseline's zeta mean and max as eq. (5) does, to
/// the table's viscosity error (tolerance 1%, as the single contact above),
/// and Barus with alpha = alpha1 (which overestimates eta above pa, module
/// header) raises the pitch-point peak.
#[test]
fn initialization_uses_the_selected_law() {
    use gearpair::mesh::damping::{self, ModalData};
    use gearpair::mesh::pipeline;
    use gearpair::model::params::DampingModel;
    let path = temp_file("pipeline", two_slope_samples().as_bytes());
    let zeta = |viscosity: ViscosityParams| {
        let params = ModelParameters {
            viscosity,
            damping_model: DampingModel::EhlPitch,
            ..Default::default()
        };
        let model = pipeline::initialize(&params).unwrap().mesh;
        let modal = ModalData::from_model(&model, &params);
        damping::cycle_stats(&model.table, |p| modal.zeta(DampingModel::EhlPitch, p))
    };
    let law = zeta(ViscosityParams::default());
    let table = zeta(ViscosityParams {
        model: ViscosityModel::Table,
        table_path: path.clone(),
        ..Default::default()
    });
    let barus = zeta(ViscosityParams {
        model: ViscosityModel::Barus,
        ..Default::default()
    });
    println!(
        "zeta mean / max: eq. (5) {:.5e} / {:.5e}, table {:.5e} / {:.5e}, Barus {:.5e} / {:.5e}",
        law.mean, law.max, table.mean, table.max, barus.mean, barus.max
    );
    assert!((table.mean - law.mean).abs() < 0.01 * law.mean);
    assert!((table.max - law.max).abs() < 0.01 * law.max);
    assert!(barus.max > 1.5 * law.max);
    std::fs::remove_file(&path).ok();
}
