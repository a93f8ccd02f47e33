//! The sweep in the linear limit: constant mesh stiffness k, a
//! small sinusoidal static transmission error e(s) = e0 cos(2 pi s / p_b),
//! the backlash never reached. The relative coordinate of eqs. (10a,b) then
//! obeys exactly m_e q'' + c q' + k q = k e(t) + const (eq. 12a; c = 2 zeta
//! sqrt(k m_e)), whose steady response at the mesh frequency w is the
//! single-DOF one (e.g. Inman, "Engineering Vibration", sec. 2.2):
//!
//!   |Q| = e0 / sqrt((1 - r^2)^2 + (2 zeta r)^2),  r = w / w_n,  w_n = sqrt(k / m_e),
//!
//! so dte_rms = |Q| / sqrt(2) and dte_pp = 2 |Q|; the peak is at
//! r = sqrt(1 - 2 zeta^2) with |Q|max = e0 / (2 zeta sqrt(1 - zeta^2)).
//! The two disks have the example pair's inertias (J1 = J2), so the mesh
//! phase is modulated by the pinion's share of the vibration, q / (2 r_b)
//! ~ 5e-7 m against p_b = 8.9 mm: a 1e-4 effect, far inside the 2 %.

#[path = "dynamics_support.rs"]
mod support;

use gearpair::commands::sweep::{Directions, PointModel, SteadyOptions, sweep_models};
use gearpair::dynamics::Dynamics;
use gearpair::dynamics::integrator::Settings;
use gearpair::model::io::Inputs;
use gearpair::model::mesh_table::MeshPoint;
use gearpair::model::params::{DampingModel, ModelParameters};
use std::f64::consts::PI;
use support::*;

/// Mesh stiffness [N/m] (about the example pair's k_m, docs/validation.md sec. 4).
const STIFFNESS: f64 = 4.0e8;
/// STE amplitude [m]: the peak response e0 / (2 zeta) = 5 um at zeta = 0.01
/// stays below the static deflection F / k = 10.6 um: no separation.
const STE_AMPLITUDE: f64 = 0.1e-6;
/// Backlash 2b [m] (the example pair's, docs/validation.md sec. 1).
const BACKLASH: f64 = 136.0e-6;
/// Pinion torque [N m].
const TORQUE: f64 = 300.0;
/// Knots of the STE table per period (linear interpolation of the cosine:
/// first-harmonic error (pi/512)^2/3 ~ 1e-5).
const KNOTS: usize = 512;

fn models(zeta: f64, ratios: &[f64]) -> (Vec<PointModel>, f64) {
    // The example pair's inertias, derived from its geometry (J = 0 in the defaults).
    let (j1, j2) = ModelParameters::default().inertias();
    let p = params(j1, j2, DampingModel::ConstantZeta, zeta, 0.0);
    let mesh = mesh_model(&p, BACKLASH, KNOTS, |s| MeshPoint {
        stiffness: STIFFNESS,
        ste: STE_AMPLITUDE * (2.0 * PI * s / BASE_PITCH).cos(),
        ..Default::default()
    });
    let mesh = gearpair::model::mesh_model::MeshModel {
        mean_stiffness: STIFFNESS,
        ..mesh
    };
    let omega_n = (STIFFNESS / mesh.equivalent_mass).sqrt();
    let list = ratios
        .iter()
        .map(|&r| {
            // Mesh frequency r w_n = 2 pi r_b Omega / p_b.
            let speed = r * omega_n * BASE_PITCH / (2.0 * PI * BASE_RADIUS);
            let p = ModelParameters {
                nominal_speed: speed,
                ..p.clone()
            };
            PointModel {
                dynamics: Dynamics::new(&p, mesh.clone()).unwrap(),
                inputs: Inputs {
                    t1: TORQUE,
                    t2: TORQUE,
                    ..Default::default()
                },
                settings: Settings::new(p.max_step_mesh_fraction),
                static_force: TORQUE / BASE_RADIUS,
            }
        })
        .collect();
    (list, omega_n)
}

fn analytic(zeta: f64, r: f64) -> f64 {
    STE_AMPLITUDE / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2)).sqrt()
}

/// Every point within 2 % of |Q| (dte_rms and dte_pp / 2 sqrt 2), no
/// separation, periodic; the peak of the grid (step 0.0025 in r around
/// r = 1: the grid maximum is within (0.00125)^2 / (2 zeta^2) < 0.8 % of
/// the true peak at zeta = 0.01) within 2 % in frequency and amplitude;
/// up and down agree (a linear system has one branch).
fn check(zeta: f64) {
    let ratios: Vec<f64> = (0..=120).map(|i| 0.85 + 0.0025 * i as f64).collect();
    let (list, omega_n) = models(zeta, &ratios);
    let points = sweep_models(
        &list,
        Directions::Both,
        &SteadyOptions::default(),
        &|_, _, _| {},
    );
    let n = ratios.len();
    let mut worst = 0.0f64;
    let mut peak = (0.0, 0.0);
    for (i, p) in points.iter().enumerate() {
        let r = 2.0 * PI * p.mesh_frequency / omega_n;
        let q = analytic(zeta, r);
        let rms = p.dte_rms.unwrap() * 2f64.sqrt();
        let pp = p.dte_pp.unwrap() / 2.0;
        worst = worst.max((rms / q - 1.0).abs()).max((pp / q - 1.0).abs());
        assert_eq!(p.separation_fraction, Some(0.0), "r = {r}: separated");
        assert!(p.periodic, "r = {r}: not periodic ({:?})", p.status);
        if i < n && rms > peak.1 {
            peak = (r, rms);
        }
        if i >= n {
            // The down sweep visits ratios in reverse.
            let up = &points[2 * n - 1 - i];
            let d = (p.dte_rms.unwrap() / up.dte_rms.unwrap() - 1.0).abs();
            assert!(d < 1e-3, "r = {r}: up and down differ by {d}");
        }
    }
    let r_peak = (1.0 - 2.0 * zeta * zeta).sqrt();
    let q_peak = STE_AMPLITUDE / (2.0 * zeta * (1.0 - zeta * zeta).sqrt());
    println!(
        "zeta {zeta}: worst pointwise error {worst:.2e}; peak at r = {:.4} (analytic {r_peak:.4}), \
         amplitude {:.4e} m (analytic {q_peak:.4e})",
        peak.0, peak.1
    );
    assert!(worst < 0.02, "zeta {zeta}: pointwise error {worst}");
    assert!((peak.0 / r_peak - 1.0).abs() < 0.02, "peak frequency");
    assert!((peak.1 / q_peak - 1.0).abs() < 0.02, "peak amplitude");
}

#[test]
fn linear_limit_matches_single_dof_zeta_005() {
    check(0.05);
}

#[test]
fn linear_limit_matches_single_dof_zeta_001() {
    check(0.01);
}

/// A failed point is reported with its reason and the sweep goes on: the
/// second of three points has a NaN pinion torque (its integration fails on
/// the first substep) and the fourth a zero speed (no mesh period). The
/// failed points are "failed" with their reason and no measurement; the
/// others are measured, the point after a failure starting from the
/// quasi-static equilibrium, and their response equals the same points
/// swept alone (the linear response has one branch; each run is within the
/// steady-state tolerance 1e-4 of the orbit, so 2e-4 relative).
#[test]
fn a_failed_point_is_reported_and_the_sweep_goes_on() {
    use gearpair::commands::sweep::PointStatus;
    let (mut list, _) = models(0.05, &[0.9, 1.0, 1.1, 0.0, 1.2]);
    list[1].inputs.t1 = f64::NAN;
    let points = sweep_models(
        &list,
        Directions::Up,
        &SteadyOptions::default(),
        &|_, _, _| {},
    );
    assert_eq!(points.len(), 5);
    for i in [1, 3] {
        assert_eq!(points[i].status, PointStatus::Failed, "point {i}");
        assert!(points[i].dte_rms.is_none());
        let e = points[i].error.as_deref().unwrap_or("");
        println!("point {i}: {e}");
        assert!(
            if i == 1 {
                e.contains("non-finite")
            } else {
                e.contains("speed")
            },
            "point {i}: {e}"
        );
    }
    let (alone, _) = models(0.05, &[0.9, 1.1, 1.2]);
    let reference = sweep_models(
        &alone,
        Directions::Up,
        &SteadyOptions::default(),
        &|_, _, _| {},
    );
    for (i, j) in [(0, 0), (2, 1), (4, 2)] {
        assert_eq!(points[i].status, PointStatus::Steady);
        let (a, b) = (points[i].dte_rms.unwrap(), reference[j].dte_rms.unwrap());
        assert!((a / b - 1.0).abs() < 2e-4, "point {i}: {a} vs {b}");
    }
}
