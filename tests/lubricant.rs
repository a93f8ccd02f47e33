//! Lubricant model against docs/validation.md sec. 3 and docs/model.md secs. 2, 7.

use gearpair::lubricant::{ATF_TABLE, Lubricant, LubricantSpec};
use gearpair::model::params::{EyringForm, LubricantOverrides, ModelParameters};

fn atf50() -> Lubricant {
    Lubricant::from_params(&ModelParameters::default()).unwrap()
}

/// docs/validation.md sec. 3: c0 = -4.5936, c1 = 40.11429, c2 = -37.15693, c3 = 11.43994
/// (p in GPa, ATF at 50 degC). Tolerance: half a unit of the last quoted digit.
#[test]
fn cubic_coefficients_match_validation() {
    let c = atf50().cubic_coefficients_gpa().unwrap();
    let expected = [-4.5936, 40.11429, -37.15693, 11.43994];
    let half_ulp = [5e-5, 5e-6, 5e-6, 5e-6];
    for k in 0..4 {
        assert!(
            (c[k] - expected[k]).abs() < half_ulp[k],
            "c{k} = {} vs {}",
            c[k],
            expected[k]
        );
    }
}

/// docs/validation.md sec. 3: eta(0.5) = 35.7, eta(0.7) = 177, eta(0.812) = 264,
/// eta(1.0) = 415 Pa s; tolerance half a unit of the last quoted digit (relative
/// 0.2% for 3-digit values).
#[test]
fn viscosity_matches_validation() {
    let lub = atf50();
    for (p_gpa, eta) in [(0.5, 35.7), (0.7, 177.0), (0.812, 264.0), (1.0, 415.0)] {
        let v = lub.viscosity(p_gpa * 1e9);
        let tol = if eta < 100.0 { 0.05 } else { 0.5 };
        assert!((v - eta).abs() < tol, "eta({p_gpa} GPa) = {v} vs {eta}");
    }
}

/// LK2011 eq. (5): ln(eta) and its slope are continuous at pa and pb (the C1
/// conditions of the Hermite transition). Oracle: one-sided values 1 Pa apart, tolerance
/// 1e-6 relative (round-off of the GPa-scaled cubic).
#[test]
fn viscosity_is_c1_at_the_transition_pressures() {
    let lub = atf50();
    let law = *lub.two_slope().unwrap();
    for p in [law.pa, law.pb] {
        let (lo, hi) = (
            lub.log_viscosity_ratio(p - 1.0),
            lub.log_viscosity_ratio(p + 1.0),
        );
        assert!(
            (lo - hi).abs() < 1e-6 * lo.abs(),
            "ln eta jumps at {p}: {lo} vs {hi}"
        );
        let (slo, shi) = (
            lub.log_viscosity_slope(p - 1.0),
            lub.log_viscosity_slope(p + 1.0),
        );
        assert!(
            (slo - shi).abs() < 1e-6 * slo.abs(),
            "slope jumps at {p}: {slo} vs {shi}"
        );
    }
    // The derivative is the derivative (central difference, step 1 kPa; tolerance 1e-6 relative).
    for p in [0.2e9, 0.5e9, 0.9e9] {
        let d = 1e3;
        let fd = (lub.log_viscosity_ratio(p + d) - lub.log_viscosity_ratio(p - d)) / (2.0 * d);
        assert!((fd - lub.log_viscosity_slope(p)).abs() < 1e-6 * fd);
    }
}

/// Dowson-Higginson: rho/rho0 = 1 at p = 0, (5.9e8 + 1.34e9)/(5.9e8 + 1e9) = 1.21384
/// at 1 GPa, and -> 1.34 as p -> inf (analytic; tolerance 1e-12 / 1e-5).
#[test]
fn dowson_higginson_density() {
    let lub = atf50();
    assert!((lub.density_ratio(0.0) - 1.0).abs() < 1e-12);
    assert!((lub.density_ratio(1e9) - 1.93e9 / 1.59e9).abs() < 1e-12);
    assert!((lub.density_ratio(1e15) - 1.34).abs() < 1e-5);
}

/// Eyring: both forms equal eta at zero sliding; cosh form = eta/sqrt(1+X^2); secant
/// form = eta asinh(X)/X >= cosh form; X = eta|du|/(tau0 h) (docs/model.md sec. 2, analytic).
#[test]
fn eyring_effective_viscosity() {
    let mut lub = atf50();
    let (eta, h) = (100.0, 0.2e-6);
    assert_eq!(lub.effective_viscosity(eta, h, 0.0, 0.0), eta);
    let du = 0.1;
    let x = eta * du / (lub.tau0 * h);
    let cosh = lub.effective_viscosity(eta, h, du, 0.0);
    assert!((cosh - eta / (1.0 + x * x).sqrt()).abs() < 1e-12 * eta);
    lub.eyring_form = EyringForm::Secant;
    let sec = lub.effective_viscosity(eta, h, du, 0.0);
    assert!((sec - eta * x.asinh() / x).abs() < 1e-12 * eta);
    assert!(sec > cosh);
    assert_eq!(lub.effective_viscosity(eta, h, 0.0, 0.0), eta);
}

/// The ATF table rows are reproduced at 25/50/75 degC, and 37.5 degC interpolates
/// linearly in T (rho0, alpha) and in ln(eta0): eta0 = sqrt(0.0479 * 0.0178) there.
#[test]
fn atf_table_and_interpolation_rule() {
    for row in ATF_TABLE {
        let r = Lubricant::atf_row(row.temperature).unwrap();
        assert!((r.eta0 - row.eta0).abs() < 1e-12 && (r.rho0 - row.rho0).abs() < 1e-9);
    }
    let mid = Lubricant::atf_row(310.65).unwrap();
    assert!((mid.eta0 - (0.0479_f64 * 0.0178).sqrt()).abs() < 1e-12);
    assert!((mid.rho0 - (864.80 + 849.14) / 2.0).abs() < 1e-9);
    assert!((mid.alpha1 - (18.7e-9 + 15.6e-9) / 2.0).abs() < 1e-20);
}

/// Outside 298.15..348.15 K the error names oilTemperature; with eta0, rho0, alpha1 and
/// alpha2 all given any temperature is accepted.
#[test]
fn temperature_outside_the_table() {
    let mut p = ModelParameters {
        oil_temperature: 373.15,
        ..Default::default()
    };
    let e = Lubricant::from_params(&p).unwrap_err();
    assert_eq!(e.field(), "oilTemperature");
    let text = e.to_string();
    assert!(text.contains("298.15") && text.contains("348.15"));
    p.lubricant_overrides = LubricantOverrides {
        eta0: Some(0.005),
        rho0: Some(820.0),
        alpha1: Some(12e-9),
        alpha2: Some(2e-9),
        ..Default::default()
    };
    let lub = Lubricant::from_params(&p).unwrap();
    assert_eq!(lub.eta0, 0.005);
}

/// Invalid values are rejected with the field named.
#[test]
fn invalid_parameters_are_named() {
    let base = LubricantSpec {
        eta0: 0.0178,
        rho0: 849.14,
        alpha1: 15.6e-9,
        alpha2: 2.4e-9,
        pa: 0.406e9,
        pb: 0.812e9,
        pt: 0.58e9,
        tau0: 5e6,
        eyring_form: EyringForm::Cosh,
    };
    let cases: [(&str, LubricantSpec); 5] = [
        ("eta0", LubricantSpec { eta0: -1.0, ..base }),
        ("rho0", LubricantSpec { rho0: 0.0, ..base }),
        ("tau0", LubricantSpec { tau0: 0.0, ..base }),
        ("pt", LubricantSpec { pt: 0.3e9, ..base }),
        ("pb", LubricantSpec { pb: 0.5e9, ..base }),
    ];
    for (field, spec) in cases {
        assert_eq!(Lubricant::new(spec).unwrap_err().field(), field);
    }
    let p = ModelParameters {
        tau0: -1.0,
        ..Default::default()
    };
    assert_eq!(Lubricant::from_params(&p).unwrap_err().field(), "tau0");
}
