//! Steady line-contact EHL: analytic limits, film formulas, properties, grid
//! convergence (docs/validation.md sec. 3; docs/validation.md sec. 3).
//! Run with `cargo test --test ehl_steady -- --nocapture` to see the tables.

use gearpair::ehl::film_formulas::*;
use gearpair::ehl::*;
use gearpair::lubricant::Lubricant;
use gearpair::model::params::{EyringForm, ModelParameters};

/// The example pitch point (300 N m, 500 rpm, ATF 50 degC, E' = 226.4 GPa), docs/validation.md sec. 3.
fn pitch_point() -> ContactConditions {
    ContactConditions::from_rolling_sliding(2.128e5, 12.826e-3, 1.343, 0.0, 226.4e9)
}

fn atf50() -> Lubricant {
    Lubricant::from_params(&ModelParameters::default()).unwrap()
}

/// A Barus contact at Moes (M, L): U = 1e-11 fixed, W = M sqrt(2U), G = L (2U)^(-1/4),
/// R = 20 mm, E' = 226.4 GPa, eta0 = 0.04 Pa s.
fn moes_case(m: f64, l: f64) -> (Lubricant, ContactConditions, f64, f64) {
    let (r, ep, eta0, two_u): (f64, f64, f64, f64) = (0.02, 226.4e9, 0.04, 2.0e-11);
    let u_r = two_u / 2.0 * ep * r / eta0;
    let w = m * two_u.sqrt() * ep * r;
    let alpha = l * two_u.powf(-0.25) / ep;
    let lub = Lubricant::barus(eta0, 850.0, alpha, 5e6).unwrap();
    (
        lub,
        ContactConditions::from_rolling_sliding(w, r, u_r, 0.0, ep),
        eta0,
        alpha,
    )
}

/// docs/validation.md sec. 3: rigid, isoviscous, incompressible -> Martin w = 4.89 eta0 u_r R/h0.
/// Tolerance 1%. The domain is widened to -40..2 Hertz half-widths (about
/// -40..2 sqrt(2 R h0) here): Martin's inlet is at infinity and the pressure decays like
/// 1/x^3 upstream, so the truncated load is below 0.1%.
#[test]
fn rigid_isoviscous_limit_matches_martin() {
    let lub = Lubricant::barus(0.01, 850.0, 0.0, 5e6).unwrap();
    let c = ContactConditions::from_rolling_sliding(1.0e4, 0.01, 1.0, 0.0, 226.4e9);
    let opts = EhlOptions {
        nodes: 4097,
        inlet: -40.0,
        outlet: 2.0,
        elastic: false,
        piezoviscous: false,
        compressible: false,
        ..Default::default()
    };
    let s = solve_steady(&lub, &c, &opts).unwrap();
    let h0 = martin_min_gap(c.load_per_length, 0.01, 1.0, 0.01);
    println!(
        "rigid-isoviscous: h0 = {:.5e} m, Martin {:.5e} m, ratio {:.5}",
        s.min_film,
        h0,
        s.min_film / h0
    );
    assert!(
        (s.min_film / h0 - 1.0).abs() < 0.01,
        "h0 {} vs Martin {}",
        s.min_film,
        h0
    );
}

const MOES_M: [f64; 6] = [5.0, 10.0, 20.0, 50.0, 100.0, 200.0];
const MOES_L: [f64; 4] = [2.0, 5.0, 10.0, 15.0];
/// Grid for the film-formula sweep: 1025 nodes resolve the inlet and the spike up to
/// M = 200 (at 257 nodes h_c is 20-40% low for M >= 100: docs/ehl.md).
const SWEEP_NODES: usize = 1025;

/// Central film vs Moes (1992) on 24 (M, L) points, incompressible (Moes' formula is a fit
/// to incompressible Barus solutions, Venner and Lubrecht 2000): within 10% everywhere
/// (acceptance of docs/validation.md sec. 3). Dowson-Toyoda h_c and Dowson h_min
/// are printed; they are asserted within 15% for L >= 5 (they were fitted at G of a few
/// thousand, i.e. L >= 5 in this range; at L = 2 they overestimate the piezoviscous effect).
#[test]
fn film_thickness_vs_formulas_incompressible() {
    println!("incompressible Barus, N = {SWEEP_NODES}");
    println!("   M     L   hc/Moes  hc/D-T  hmin/Dowson  hmin/hc  pmax/ph");
    let mut worst = 0.0_f64;
    for m in MOES_M {
        for l in MOES_L {
            let (lub, c, eta0, alpha) = moes_case(m, l);
            let opts = EhlOptions {
                nodes: SWEEP_NODES,
                compressible: false,
                ..Default::default()
            };
            let s = solve_steady(&lub, &c, &opts).unwrap_or_else(|e| panic!("M {m} L {l}: {e}"));
            let g = DimensionlessGroups::new(&c, eta0, alpha);
            let r = c.reduced_radius;
            let moes = s.central_film / moes_central_film(&c, eta0, alpha);
            let dt = s.central_film / dowson_toyoda_central_film(&g, r);
            let dm = s.min_film / dowson_min_film(&g, r);
            println!(
                "{m:5} {l:5} {moes:8.3} {dt:7.3} {dm:10.3} {:9.3} {:8.3}",
                s.min_film / s.central_film,
                s.max_pressure / s.hertz_pressure
            );
            worst = worst.max((moes - 1.0).abs());
            assert!((moes - 1.0).abs() < 0.10, "M {m} L {l}: h_c/Moes = {moes}");
            if l >= 5.0 {
                assert!(
                    (dt - 1.0).abs() < 0.15,
                    "M {m} L {l}: h_c/Dowson-Toyoda = {dt}"
                );
                assert!((dm - 1.0).abs() < 0.15, "M {m} L {l}: h_min/Dowson = {dm}");
            }
        }
    }
    println!("largest |h_c/Moes - 1| = {worst:.3}");
}

/// Pan and Hamrock (1989) fitted compressible (Dowson-Higginson) solutions: h_min and h_c
/// printed on the same 24 points with the density model on; h_min asserted within 15% for
/// L >= 5 ("about 10-15% where the formulas are valid").
#[test]
fn film_thickness_vs_pan_hamrock_compressible() {
    println!("compressible (Dowson-Higginson) Barus, N = {SWEEP_NODES}");
    println!("   M     L  hc/P-H  hmin/P-H  hc/Moes");
    for m in MOES_M {
        for l in MOES_L {
            let (lub, c, eta0, alpha) = moes_case(m, l);
            let opts = EhlOptions {
                nodes: SWEEP_NODES,
                ..Default::default()
            };
            let s = solve_steady(&lub, &c, &opts).unwrap_or_else(|e| panic!("M {m} L {l}: {e}"));
            let g = DimensionlessGroups::new(&c, eta0, alpha);
            let r = c.reduced_radius;
            let hc = s.central_film / pan_hamrock_central_film(&g, r);
            let hm = s.min_film / pan_hamrock_min_film(&g, r);
            let moes = s.central_film / moes_central_film(&c, eta0, alpha);
            println!("{m:5} {l:5} {hc:7.3} {hm:9.3} {moes:8.3}");
            if l >= 5.0 {
                assert!(
                    (hm - 1.0).abs() < 0.15,
                    "M {m} L {l}: h_min/Pan-Hamrock = {hm}"
                );
            }
        }
    }
}

/// Hertzian limit: as M grows the pressure approaches the Hertz ellipse
/// p = p_h sqrt(1 - (x/b)^2). Oracle: Hertz (Johnson, Contact Mechanics eq. 4.45). The
/// RMS deviation over |x| < 0.9 b must fall with M and be below 3% of p_h at M = 200;
/// max pressure within 3% of p_h at M = 200 (the spike has merged into the Hertz zone), and
/// the loaded width (p > 1% p_h) within 3% of b at the outlet and 5% at the inlet.
#[test]
fn hertzian_limit_at_high_load() {
    let mut last = f64::INFINITY;
    for m in [20.0, 50.0, 200.0] {
        let (lub, c, _, _) = moes_case(m, 10.0);
        let s = solve_steady(
            &lub,
            &c,
            &EhlOptions {
                nodes: SWEEP_NODES,
                compressible: false,
                ..Default::default()
            },
        )
        .unwrap();
        let (b, ph) = (s.hertz_half_width, s.hertz_pressure);
        let mut sum = 0.0;
        let mut count = 0;
        for (x, p) in s.x.iter().zip(&s.p) {
            let r = x / b;
            if r.abs() < 0.9 {
                sum += ((p - ph * (1.0 - r * r).sqrt()) / ph).powi(2);
                count += 1;
            }
        }
        let rms = (sum / count as f64).sqrt();
        // Contact width: the extent of p > 1% p_h, against the Hertz -b .. b.
        let loaded: Vec<f64> =
            s.x.iter()
                .zip(&s.p)
                .filter(|(_, p)| **p > 0.01 * ph)
                .map(|(x, _)| x / b)
                .collect();
        let (start, end) = (loaded[0], loaded[loaded.len() - 1]);
        println!(
            "M {m:5}: rms(p - Hertz)/p_h = {rms:.4}, p_max/p_h = {:.4}, p > 1% p_h on {start:.3} b .. {end:.3} b",
            s.max_pressure / ph
        );
        assert!(rms < last, "deviation from Hertz must fall with load");
        last = rms;
        if m == 200.0 {
            assert!(rms < 0.03);
            assert!(
                (end - 1.0).abs() < 0.03 && (start + 1.0).abs() < 0.05,
                "width {start} .. {end}"
            );
            assert!((s.max_pressure / ph - 1.0).abs() < 0.03);
        }
    }
}

/// The pressure spike near the outlet (Petrusevich): a local pressure maximum in
/// 0.7 b < x < 1.1 b, separated from the central pressure by a local minimum, above the
/// Hertz pressure at its position, with the minimum film under it. Oracle: the classical
/// EHL shape (Dowson and Higginson 1966; Venner and Lubrecht 2000 ch. 9). At the example
/// pitch point (M = 18, L = 7.1) the spike is below the central pressure; at M = 20,
/// L = 10 it is the global maximum (p_max/p_h = 1.45 in the film-formula table).
#[test]
fn pressure_spike_near_the_outlet() {
    let (lub_moes, c_moes, _, _) = moes_case(20.0, 10.0);
    for (lub, c, global) in [(atf50(), pitch_point(), false), (lub_moes, c_moes, true)] {
        // The M = 20, L = 10 case as in the incompressible film-formula table.
        let opts = EhlOptions {
            nodes: 1025,
            compressible: !global,
            ..Default::default()
        };
        let s = solve_steady(&lub, &c, &opts).unwrap();
        let b = s.hertz_half_width;
        let n = s.p.len();
        let spike = (1..n - 1)
            .filter(|&i| {
                s.x[i] > 0.7 * b && s.x[i] < 1.1 * b && s.p[i] >= s.p[i - 1] && s.p[i] >= s.p[i + 1]
            })
            .max_by(|&i, &j| s.p[i].total_cmp(&s.p[j]))
            .expect("a local pressure maximum near the outlet");
        let dip = (1..spike)
            .filter(|&i| s.x[i] > 0.3 * b)
            .min_by(|&i, &j| s.p[i].total_cmp(&s.p[j]))
            .unwrap();
        let r = s.x[spike] / b;
        let hertz_there = s.hertz_pressure * (1.0 - r * r).max(0.0).sqrt();
        println!(
            "spike at x/b = {r:.3}: p = {:.3e} Pa, dip before it {:.3e} Pa at x/b = {:.3}, Hertz there {hertz_there:.3e}",
            s.p[spike],
            s.p[dip],
            s.x[dip] / b
        );
        assert!(s.p[dip] < s.p[spike] && s.p[spike] > hertz_there);
        if global {
            assert_eq!(s.max_pressure, s.p[spike]);
        }
        let imin = (0..n).min_by(|&i, &j| s.h[i].total_cmp(&s.h[j])).unwrap();
        assert!(s.x[imin] > 0.7 * b && s.x[imin] < 1.2 * b);
    }
}

/// Grid convergence at the example pitch point (criterion: h_c, h_min and D change
/// by less than 1% from N to 2N at the default grid N = 257). The table shows the rest.
#[test]
fn grid_convergence_at_the_default_grid() {
    let lub = atf50();
    let c = pitch_point();
    println!("    N      h_c [um]   h_min [um]   p_max [GPa]   D [N s/m^2]");
    let mut rows = Vec::new();
    for n in [129, 257, 513, 1025, 2049] {
        let s = solve_steady(
            &lub,
            &c,
            &EhlOptions {
                nodes: n,
                ..Default::default()
            },
        )
        .unwrap();
        println!(
            "{n:5} {:12.5} {:12.5} {:12.4} {:14.5e}",
            s.central_film * 1e6,
            s.min_film * 1e6,
            s.max_pressure * 1e-9,
            s.damping_per_length
        );
        rows.push((n, s));
    }
    let (a, b) = (&rows[1].1, &rows[2].1);
    assert_eq!(
        (rows[1].0, rows[2].0),
        (DEFAULT_NODES, 2 * DEFAULT_NODES - 1)
    );
    for (name, x, y) in [
        ("h_c", a.central_film, b.central_film),
        ("h_min", a.min_film, b.min_film),
        ("D", a.damping_per_length, b.damping_per_length),
    ] {
        assert!(
            (x / y - 1.0).abs() < 0.01,
            "{name}: {x} at N = 257 vs {y} at N = 513"
        );
    }
}

/// Load balance: int p dx = w to the stated tolerance (recomputed from the returned profile
/// with the same element rule dx sum p_i).
#[test]
fn load_balance_holds_to_the_tolerance() {
    let opts = EhlOptions::default();
    let c = pitch_point();
    let s = solve_steady(&atf50(), &c, &opts).unwrap();
    let dx = s.x[1] - s.x[0];
    let load: f64 = s.p.iter().sum::<f64>() * dx;
    let err = (load / c.load_per_length - 1.0).abs();
    assert!(
        err <= opts.load_tolerance * 1.0001 + 1e-14,
        "load error {err}"
    );
    assert!(s.residual <= opts.residual_tolerance && s.converged);
}

/// Film thickness rises with speed (about u^0.7, Dowson) and falls weakly with load
/// (|d ln h_c / d ln w| < 0.2; Dowson-Toyoda: -0.10, Pan-Hamrock: -0.166).
#[test]
fn film_rises_with_speed_and_falls_weakly_with_load() {
    let lub = atf50();
    let c0 = pitch_point();
    let solve = |w: f64, u: f64| {
        let c = ContactConditions::from_rolling_sliding(w, c0.reduced_radius, u, 0.0, c0.e_prime);
        solve_steady(&lub, &c, &EhlOptions::default())
            .unwrap()
            .central_film
    };
    let (w, u) = (c0.load_per_length, c0.rolling_speed());
    let speeds = [solve(w, u / 2.0), solve(w, u), solve(w, 2.0 * u)];
    assert!(speeds[0] < speeds[1] && speeds[1] < speeds[2], "{speeds:?}");
    let loads = [solve(w / 2.0, u), solve(w, u), solve(2.0 * w, u)];
    assert!(loads[0] > loads[1] && loads[1] > loads[2], "{loads:?}");
    let slope = (loads[2] / loads[0]).ln() / 4.0_f64.ln();
    let speed_slope = (speeds[2] / speeds[0]).ln() / 4.0_f64.ln();
    println!("d ln h_c/d ln w = {slope:.3}, d ln h_c/d ln u = {speed_slope:.3}");
    assert!(slope.abs() < 0.2);
}

/// At the pitch point (u1 = u2) eta* = eta(p) at every node and D = sum dx eta(p)/h
/// (docs/model.md sec. 8; both Eyring forms reduce to eta at zero sliding).
#[test]
fn pitch_point_damping_uses_the_newtonian_viscosity() {
    let lub = atf50();
    let s = solve_steady(&lub, &pitch_point(), &EhlOptions::default()).unwrap();
    let dx = s.x[1] - s.x[0];
    let mut d = 0.0;
    for i in 0..s.p.len() {
        let eta = lub.viscosity(s.p[i]);
        assert!((s.eta_star[i] - eta).abs() <= 1e-12 * eta);
        d += dx * eta / s.h[i];
    }
    assert!((d / s.damping_per_length - 1.0).abs() < 1e-12);
    assert_eq!(s.sliding_traction_per_length, 0.0);
}

/// With sliding, eta* < eta (shear thinning) and the secant form gives a larger eta* than
/// the tangent form (docs/model.md sec. 2), so a larger D.
#[test]
fn sliding_thins_the_film_viscosity() {
    let base = pitch_point();
    let c = ContactConditions::from_rolling_sliding(
        base.load_per_length,
        base.reduced_radius,
        1.343,
        0.114,
        base.e_prime,
    );
    let mut lub = atf50();
    let cosh = solve_steady(&lub, &c, &EhlOptions::default()).unwrap();
    lub.eyring_form = EyringForm::Secant;
    let sec = solve_steady(&lub, &c, &EhlOptions::default()).unwrap();
    let rolling = solve_steady(&lub, &base, &EhlOptions::default()).unwrap();
    println!(
        "D: rolling {:.4e}, sliding cosh {:.4e}, secant {:.4e}; max eta*: {:.1} / {:.1} / {:.1} Pa s",
        rolling.damping_per_length,
        cosh.damping_per_length,
        sec.damping_per_length,
        rolling.max_effective_viscosity,
        cosh.max_effective_viscosity,
        sec.max_effective_viscosity
    );
    assert!(cosh.damping_per_length < sec.damping_per_length);
    assert!(sec.damping_per_length < rolling.damping_per_length);
    // Sliding traction opposes u1 > u2 on surface 1: F_s = sum dx eta*(u2 - u1)/h < 0.
    assert!(cosh.sliding_traction_per_length < 0.0);
    // LK2011 eqs. (6), (7): sum dx tau1 = F_s - F_r and sum dx tau2 = F_s + F_r
    // (tau from LK2011 eq. 4; identity up to round-off, 1e-9 relative).
    let dx = cosh.x[1] - cosh.x[0];
    let f1: f64 = cosh.tau1.iter().sum::<f64>() * dx;
    let f2: f64 = cosh.tau2.iter().sum::<f64>() * dx;
    let (fs, fr) = (
        cosh.sliding_traction_per_length,
        cosh.rolling_traction_per_length,
    );
    assert!((f1 - (fs - fr)).abs() < 1e-9 * fs.abs() && (f2 - (fs + fr)).abs() < 1e-9 * fs.abs());
}

/// A solve that cannot converge in the allowed iterations is an error, never an answer;
/// bad inputs are named.
#[test]
fn failures_are_errors() {
    let opts = EhlOptions {
        max_iterations: 1,
        ..Default::default()
    };
    match solve_steady(&atf50(), &pitch_point(), &opts) {
        Err(EhlError::NotConverged {
            iterations,
            residual,
            ..
        }) => {
            assert!(iterations >= 1 && residual > opts.residual_tolerance)
        }
        other => panic!("expected NotConverged, got {other:?}"),
    }
    let bad = ContactConditions {
        load_per_length: 0.0,
        ..pitch_point()
    };
    match solve_steady(&atf50(), &bad, &EhlOptions::default()) {
        Err(EhlError::InvalidInput { field, .. }) => assert_eq!(field, "load_per_length"),
        other => panic!("expected InvalidInput, got {other:?}"),
    }
    let few = EhlOptions {
        nodes: 5,
        ..Default::default()
    };
    assert!(matches!(
        solve_steady(&atf50(), &pitch_point(), &few),
        Err(EhlError::InvalidInput { field: "nodes", .. })
    ));
}

/// Convergence over the whole required range at the default grid (Moes M 5..200,
/// L 2..15): every point converges to the stated residual and load error. (Accuracy at
/// N = 257 degrades for M >= 100: the film-formula tests use N = 1025; docs/ehl.md.)
#[test]
fn converges_over_the_moes_range_at_the_default_grid() {
    for m in MOES_M {
        for l in MOES_L {
            for compressible in [false, true] {
                let (lub, c, _, _) = moes_case(m, l);
                let opts = EhlOptions {
                    compressible,
                    ..Default::default()
                };
                let s =
                    solve_steady(&lub, &c, &opts).unwrap_or_else(|e| panic!("M {m} L {l}: {e}"));
                assert!(
                    s.residual <= opts.residual_tolerance && s.load_error <= opts.load_tolerance
                );
            }
        }
    }
}

/// The gear's operating envelope at the default grid: ATF at 25/50/75 degC, Hertz pressure
/// 0.45/0.8/1.0 GPa at the pitch radius, 500..2000 rpm, slide-to-roll ratio 0..0.606 (the
/// ends of the path, docs/validation.md sec. 1): all 108 contacts converge.
#[test]
fn converges_over_the_gear_operating_envelope() {
    let (r, ep) = (12.826e-3, 226.4e9);
    for temp in [298.15, 323.15, 348.15] {
        let lub = Lubricant::from_params(&ModelParameters {
            oil_temperature: temp,
            ..Default::default()
        })
        .unwrap();
        for ph in [0.45e9, 0.8e9, 1.0e9] {
            let w = 2.0 * std::f64::consts::PI * r * ph * ph / ep;
            for rpm in [500.0, 1000.0, 2000.0] {
                let u = 1.343 * rpm / 500.0;
                for srr in [0.0, 0.085, 0.3, 0.606] {
                    let c = ContactConditions::from_rolling_sliding(w, r, u, srr * u, ep);
                    let s = solve_steady(&lub, &c, &EhlOptions::default()).unwrap_or_else(|e| {
                        panic!("T {temp} K, p_h {ph} Pa, {rpm} rpm, SRR {srr}: {e}")
                    });
                    assert!((s.hertz_pressure / ph - 1.0).abs() < 1e-9);
                }
            }
        }
    }
}

/// The steady solver on the grid `ehl::resolution::steady_options` chooses
/// (expected film error 2%, at most 4097 nodes; docs/ehl_convergence.md)
/// against Moes' central film on four points of the Moes-plane chart from
/// the light-load to the heavy-load end: within 10%, the acceptance of
/// docs/validation.md sec. 3 for the film formulas (Moes' formula is a fit
/// with errors of a few percent itself).
#[test]
fn resolved_grid_agrees_with_moes_across_the_plane() {
    for (m, l) in [(3.0, 5.0), (30.0, 5.0), (300.0, 5.0), (1000.0, 25.0)] {
        let (lub, c, eta0, alpha) = moes_case(m, l);
        let base = EhlOptions {
            compressible: false,
            ..Default::default()
        };
        let (opts, _) = resolution::steady_options(&c, &lub, &base, 0.02, 4097);
        let s = solve_steady(&lub, &c, &opts).unwrap_or_else(|e| panic!("M {m} L {l}: {e}"));
        let ratio = s.central_film / moes_central_film(&c, eta0, alpha);
        assert!(
            (ratio - 1.0).abs() < 0.10,
            "M {m} L {l}, {} nodes: h_c/Moes = {ratio}",
            opts.nodes
        );
    }
}
