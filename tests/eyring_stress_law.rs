//! The pressure-dependent Eyring reference stress of Li and Kahraman,
//! Tribol. Trans. 53:554-563 (2010) (`eyringStressLaw` 1; src/lubricant.rs
//! module docs): the law against its check values, its derivative, the
//! default left unchanged, and LK2011's figures with both laws side by side
//! (docs/efficiency.md, "The Eyring stress and LK2011").

use gearpair::commands::study::{StudyConditions, study_report};
use gearpair::lubricant::{Lubricant, PressureEyringStress};
use gearpair::mesh::damping::Side;
use gearpair::mesh::pipeline;
use gearpair::model::params::{DampingModel, EyringStressLaw, EyringStressParams, ModelParameters};

/// docs/validation.md "Mixed lubrication": with tau0a 5 MPa, ps 0.5 GPa,
/// pe 3.5 GPa, kappa 0.035 the law gives 25.4 / 27.9 / 31.1 / 35.6 MPa at
/// 0.45 / 0.6 / 0.775 / 1.0 GPa (computed outside the project); tolerance
/// half a unit of the last printed digit (0.05 MPa). The slope d ln tau0/dp
/// against a central difference of step 1 MPa (truncation ~1e-7 relative),
/// tolerance 1e-6.
#[test]
fn law_meets_its_check_values() {
    let law = PressureEyringStress::new(&EyringStressParams::default()).unwrap();
    for (p, expected) in [
        (0.45e9, 25.4e6),
        (0.6e9, 27.9e6),
        (0.775e9, 31.1e6),
        (1.0e9, 35.6e6),
    ] {
        let (tau0, slope) = law.eval(p);
        assert!(
            (tau0 - expected).abs() < 0.05e6,
            "tau0({p:e}) = {tau0:e}, expected {expected:e}"
        );
        let d = 1.0e6;
        let fd = (law.eval(p + d).0.ln() - law.eval(p - d).0.ln()) / (2.0 * d);
        assert!(
            (slope - fd).abs() < 1e-6 * fd.abs(),
            "slope {slope:e} vs {fd:e}"
        );
    }
}

/// The law's constants are checked by name (tau0PressureEnd > tau0PressureStart).
#[test]
fn bad_constants_are_named() {
    let p = ModelParameters {
        eyring_stress: EyringStressParams {
            law: EyringStressLaw::PressureDependent,
            pressure_end: 0.4e9,
            ..Default::default()
        },
        ..Default::default()
    };
    let e = Lubricant::from_params(&p).unwrap_err();
    assert_eq!(e.field(), "tau0PressureEnd", "{e}");
}

/// The default (law 0) is the constant tau0, whatever the pressure: the
/// lubricant's (tau0, 0) at every pressure (the Reynolds flow factor and
/// eta* then are those of before the law existed; bit-identity of the
/// study output was checked against the previous build, docs/efficiency.md).
#[test]
fn default_is_the_constant_stress() {
    let lub = Lubricant::from_params(&ModelParameters::default()).unwrap();
    assert!(lub.tau0_pressure.is_none());
    for p in [0.0, 0.5e9, 2.0e9] {
        assert_eq!(lub.eyring_stress(p), (5.0e6, 0.0));
    }
}

/// zeta mean, max and harmonics and the HPSTC / pitch-point eta* ratio of
/// the study (dampingModel 1, LK2011's figures) with both laws, at 500 and
/// 2000 rpm, 300 N m, 50 degC (printed: the table of docs/efficiency.md).
/// What the law must do, from the model's structure (docs/sensitivity.md:
/// zeta mean is an Eyring quantity, d ln(zeta mean)/d ln(tau0) = +0.76;
/// zeta max a viscosity quantity, |S| < 0.01): with tau0 ~ 25-31 MPa in the
/// contacts instead of 5 MPa the mean rises at least twice ((25/5)^0.76 =
/// 3.4 for a uniform 25 MPa, the local slope extrapolated), the pitch-point
/// peak (pure rolling, eta* = eta) moves by less than 10%, and the HPSTC /
/// pitch eta* ratio (~ tau0 in the Eyring limit) rises by more than 3x.
#[test]
fn lk2011_figures_with_both_laws() {
    let mut rows = Vec::new();
    for rpm in [500.0, 2000.0] {
        let c = StudyConditions {
            speed_rpm: rpm,
            torque_nm: 300.0,
            oil_temp_c: 50.0,
            model: DampingModel::EhlPitch,
        };
        let mut results = Vec::new();
        for law in [
            EyringStressLaw::Constant,
            EyringStressLaw::PressureDependent,
        ] {
            let mut params = c.parameters();
            params.eyring_stress.law = law;
            let init = pipeline::initialize(&params).unwrap();
            let pass = init.pass.as_ref().unwrap();
            let report = study_report(&c, &params, &init.gears, &init.mesh, pass).unwrap();
            let hpstc = pass
                .eval(init.gears.hpstc, Side::Left)
                .max_effective_viscosity;
            let pitch = pass
                .eval(init.gears.pitch_point, Side::Right)
                .max_effective_viscosity;
            println!(
                "{rpm} rpm, eyringStressLaw {}: zeta mean {:.4}% max {:.4}% min {:.5}% a1..a3 \
                 {:.4} {:.4} {:.4}%; eta* HPSTC / pitch {:.3} ({:.2} / {:.1} Pa s)",
                law.code(),
                100.0 * report.zeta.mean,
                100.0 * report.zeta.max,
                100.0 * report.zeta.min,
                100.0 * report.zeta.harmonics[0],
                100.0 * report.zeta.harmonics[1],
                100.0 * report.zeta.harmonics[2],
                hpstc / pitch,
                hpstc,
                pitch
            );
            results.push((report.zeta.mean, report.zeta.max, hpstc / pitch));
        }
        let (constant, pressure) = (results[0], results[1]);
        assert!(pressure.0 > 2.0 * constant.0, "mean {results:?}");
        assert!(
            (pressure.1 / constant.1 - 1.0).abs() < 0.1,
            "max {results:?}"
        );
        assert!(pressure.2 > 3.0 * constant.2, "HPSTC/pitch {results:?}");
        rows.push(results);
    }
    let ratio = |k: usize| rows[0][k].0 / rows[1][k].0;
    println!(
        "zeta mean 500 / 2000 rpm: {:.3} (constant), {:.3} (pressure-dependent); LK2011 3.75",
        ratio(0),
        ratio(1)
    );
}
