//! Rough flanks: the Greenwood-Tripp integrals and asperity pressure, the
//! load sharing of film and asperities in the tooth pass, the smooth and the
//! boundary limits (src/mesh/mixed.rs, src/numerics/greenwood_tripp.rs;
//! docs/efficiency.md).

use gearpair::mesh::damping::{self, MAX_FILM_PASSES, ModalData, SHARE_TOLERANCE};
use gearpair::mesh::mixed::{AsperityContact, FILM_SHARE_EXPONENT, GREENWOOD_TRIPP_CONSTANT};
use gearpair::mesh::pipeline;
use gearpair::model::params::{DampingModel, ModelParameters, SurfaceParams};
use gearpair::numerics::greenwood_tripp::{f52, greenwood_tripp};

/// Adaptive Simpson on [a, b] to `tol` (absolute), the classical recursion
/// with Richardson's correction (Lyness 1969): an independent quadrature
/// of the integrals in their original variable s.
fn simpson(f: &dyn Fn(f64) -> f64, a: f64, b: f64, tol: f64) -> f64 {
    #[allow(clippy::too_many_arguments)]
    fn step(
        f: &dyn Fn(f64) -> f64,
        a: f64,
        b: f64,
        fa: f64,
        fm: f64,
        fb: f64,
        whole: f64,
        tol: f64,
        depth: u32,
    ) -> f64 {
        let m = 0.5 * (a + b);
        let (lm, rm) = (0.5 * (a + m), 0.5 * (m + b));
        let (flm, frm) = (f(lm), f(rm));
        let left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
        let right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
        let delta = left + right - whole;
        if depth == 0 || delta.abs() <= 15.0 * tol {
            return left + right + delta / 15.0;
        }
        step(f, a, m, fa, flm, fm, left, tol / 2.0, depth - 1)
            + step(f, m, b, fm, frm, fb, right, tol / 2.0, depth - 1)
    }
    let (fa, fb, fm) = (f(a), f(b), f(0.5 * (a + b)));
    let whole = (b - a) / 6.0 * (fa + 4.0 * fm + fb);
    step(f, a, b, fa, fm, fb, whole, tol, 50)
}

/// F_n(H) = (2 pi)^-1/2 int_H^inf (s - H)^n exp(-s^2/2) ds by adaptive
/// Simpson in s on 48 panels of [H, H + 12] (the tail beyond is below
/// e^-72 of the integrand's peak; the panels keep the adaptive rule from
/// stopping on three samples of a vanishing tail).
fn f_reference(n: f64, h: f64) -> f64 {
    let g = |s: f64| (s - h).max(0.0).powf(n) * (-s * s / 2.0).exp();
    let panels = 48;
    let width = 12.0 / panels as f64;
    let scale = (-h.max(0.0) * h.max(0.0) / 2.0).exp();
    (0..panels)
        .map(|k| {
            let a = h + k as f64 * width;
            simpson(&g, a, a + width, 1e-14 * scale / panels as f64)
        })
        .sum::<f64>()
        / (2.0 * std::f64::consts::PI).sqrt()
}

/// The crate's F_2 and F_5/2 (Gauss-Legendre in u, s = H + u^2) against
/// adaptive Simpson in s (relative 1e-8; Simpson's own error at the
/// (s - H)^(5/2) end is ~1e-10), and the check values of
/// docs/validation.md "Mixed lubrication" to their printed digits. The
/// popular fit 4.4086e-5 (4 - H)^6.804, which the crate does not use,
/// misses the integral by 11% at H = 0 and by a factor 3.9 at H = 3.
#[test]
fn greenwood_tripp_integrals_against_quadrature() {
    for h in [0.0, 0.5, 1.0, 2.0, 3.0, 4.0] {
        for n in [2.0, 2.5] {
            let (ours, reference) = (greenwood_tripp(n, h), f_reference(n, h));
            assert!(
                (ours / reference - 1.0).abs() < 1e-8,
                "F_{n}({h}) = {ours:e}, quadrature {reference:e}"
            );
        }
    }
    // (H, F_2, F_5/2) printed in docs/validation.md; tolerance half a unit
    // of the last printed digit.
    let table = [
        (0.0, Some((0.5000, 5e-5)), (0.6166, 5e-5)),
        (1.0, Some((0.0753, 5e-5)), (0.0806, 5e-5)),
        (2.0, Some((5.77e-3, 5e-6)), (5.42e-3, 5e-6)),
        (3.0, None, (1.71e-4, 5e-7)),
        (4.0, None, (2.35e-6, 5e-9)),
    ];
    for (h, f2, (f52_value, tol)) in table {
        if let Some((v, t)) = f2 {
            assert!((greenwood_tripp(2.0, h) - v).abs() <= t, "F_2({h})");
        }
        assert!(
            (greenwood_tripp(2.5, h) - f52_value).abs() <= tol,
            "F_5/2({h})"
        );
        assert!((f52(h) - f52_value).abs() <= tol, "fast F_5/2({h})");
    }
    let fit = |h: f64| 4.4086e-5 * (4.0 - h).powf(6.804);
    assert!((fit(0.0) / greenwood_tripp(2.5, 0.0) - 0.893).abs() < 0.005);
    assert!((greenwood_tripp(2.5, 3.0) / fit(3.0) - 3.88).abs() < 0.05);
}

/// The asperity pressure p_a = K E* F_5/2(d/sigma), K = (16 sqrt(2) pi/15)
/// (eta beta sigma)^2 sqrt(sigma/beta), against the two-surface model it
/// comes from (src/mesh/mixed.rs module docs), integrated numerically: two
/// surfaces of summit density eta, radius beta and summit height deviation
/// sigma_s; a summit pair offset laterally by r with sum height z touches
/// with interference z - d - r^2/(4 beta) and carries the Hertz force
/// (4/3) E* (beta/2)^(1/2) delta^(3/2), so
///
/// ```text
/// p = eta^2 int phi_sigma(z) int 2 pi r (4/3) E* (beta/2)^(1/2) (z - d - r^2/(4 beta))^(3/2) dr dz
/// ```
///
/// with sigma = sqrt(2) sigma_s. Both integrals by adaptive Simpson;
/// tolerance 1e-6 relative. This pins the convention E* = E'/2.
#[test]
fn asperity_pressure_from_the_two_surface_model() {
    let e_prime = 2.274e11;
    let e_star = e_prime / 2.0;
    let (eta, beta, sigma_s) = (3.0e10_f64, 40e-6_f64, 0.2e-6_f64);
    let sigma = std::f64::consts::SQRT_2 * sigma_s;
    let contact = AsperityContact {
        roughness: sigma,
        eta_beta_sigma: eta * beta * sigma,
        sigma_over_beta: sigma / beta,
        boundary_friction: 0.1,
    };
    let pi = std::f64::consts::PI;
    for d_over_sigma in [0.0, 0.8, 2.0] {
        let d = d_over_sigma * sigma;
        let inner = |z: f64| {
            let a = z - d;
            if a <= 0.0 {
                return 0.0;
            }
            let force = |r: f64| {
                let delta = (a - r * r / (4.0 * beta)).max(0.0);
                2.0 * pi * r * 4.0 / 3.0 * e_star * (beta / 2.0).sqrt() * delta.powf(1.5)
            };
            // Tolerance: 1e-10 of the integral's scale E* beta^(3/2) a^(5/2).
            let scale = e_star * beta.powf(1.5) * a.powf(2.5);
            simpson(&force, 0.0, (4.0 * beta * a).sqrt(), 1e-10 * scale)
        };
        let outer = |z: f64| {
            (-z * z / (2.0 * sigma * sigma)).exp() / ((2.0 * pi).sqrt() * sigma) * inner(z)
        };
        let scale = e_star * beta.powf(1.5) * sigma.powf(2.5);
        let p_model = eta * eta * simpson(&outer, d, d + 12.0 * sigma, 1e-10 * scale);
        let p = contact.pressure(d, e_prime);
        assert!(
            (p / p_model - 1.0).abs() < 1e-6,
            "d/sigma {d_over_sigma}: K E* F_5/2 = {p:e} Pa, two-surface integral {p_model:e} Pa"
        );
    }
    // 16 sqrt(2) pi / 15 = 4.739075...
    assert!((GREENWOOD_TRIPP_CONSTANT - 4.739075).abs() < 1e-6);
}

fn rough(rq: f64) -> ModelParameters {
    ModelParameters {
        damping_model: DampingModel::EhlFull,
        surface: SurfaceParams {
            roughness1: rq,
            roughness2: rq,
            ..SurfaceParams::default()
        },
        ..ModelParameters::default()
    }
}

/// The load balance of the settled passes: at every knot of a rough pass
/// (Rq 0.3 um each, 500 rpm, 300 N m, 50 degC: lambda 0.4-1.3), the
/// asperity load W_a equals 2 b L K E* F_5/2(h_c/sigma) at the knot's
/// central film, to the share tolerance (the film ran with a share that
/// differs from the settled one by < SHARE_TOLERANCE, which moves h by
/// FILM_SHARE_EXPONENT times that) plus 1e-6 of W; the passes settled in
/// more than one and at most MAX_FILM_PASSES film passes.
#[test]
fn load_sharing_settles_on_the_greenwood_tripp_balance() {
    let params = ModelParameters {
        nominal_speed: 500.0 * std::f64::consts::PI / 30.0,
        ..rough(0.3e-6)
    };
    let init = pipeline::initialize(&params).unwrap();
    let pass = init.pass.as_ref().unwrap();
    let gear = &init.gears;
    let contact = AsperityContact::from_params(&params.surface).unwrap();
    println!("film passes {}, EHL steps {}", pass.film_passes, pass.steps);
    assert!(pass.film_passes > 1 && pass.film_passes <= MAX_FILM_PASSES);
    let e_prime = gear.contact_modulus();
    let mut largest_share: f64 = 0.0;
    for (s, v) in pass.knots() {
        let w = v.load / gear.face_width;
        let b = (8.0 * w * gear.reduced_radius(*s) / (std::f64::consts::PI * e_prime)).sqrt();
        let expected = contact.load_per_length(v.central_film, e_prime, b) * gear.face_width;
        let tol = (SHARE_TOLERANCE * FILM_SHARE_EXPONENT * 3.0 + 1e-3) * expected + 1e-6 * v.load;
        assert!(
            (v.asperity_load - expected).abs() <= tol,
            "s = {s}: W_a {} N, Greenwood-Tripp {expected} N",
            v.asperity_load
        );
        largest_share = largest_share.max(v.asperity_load / v.load);
    }
    println!("largest asperity share of a contact {largest_share:.4}");
    assert!(largest_share > 0.0);
}

/// The smooth limit: flanks of Rq 1 nm and 20 nm (lambda > 10 at 2000 rpm,
/// 300 N m, 50 degC) reproduce the smooth model's zeta mean, max and mesh
/// power loss within 0.5% (docs/efficiency.md); Rq 0 is the smooth model
/// itself (one pass, no asperity load).
#[test]
fn smooth_limit() {
    let figures = |params: &ModelParameters| {
        let init = pipeline::initialize(params).unwrap();
        let modal = ModalData::from_model(&init.mesh, params);
        let zeta = damping::cycle_stats(&init.mesh.table, |p| modal.zeta(DampingModel::EhlFull, p));
        let report = gearpair::commands::efficiency::run_efficiency(params).unwrap();
        (
            zeta.mean,
            zeta.max,
            report.power_loss,
            init.pass.unwrap().film_passes,
        )
    };
    let smooth = figures(&rough(0.0));
    assert_eq!(smooth.3, 1);
    for rq in [1e-9, 20e-9] {
        let r = figures(&rough(rq));
        println!("Rq {rq:e}: {r:?} against smooth {smooth:?}");
        for (a, b) in [(r.0, smooth.0), (r.1, smooth.1), (r.2, smooth.2)] {
            assert!((a / b - 1.0).abs() < 5e-3, "{a} vs {b}");
        }
    }
}

/// The boundary limit of the load sharing (src/mesh/mixed.rs module docs):
/// 1. where the asperities can carry the contact's load at a positive
///    separation (p_a(0) = K E* F_5/2(0) above the mean contact pressure
///    w/(2b)), the film's share falls to 0 as the film parameter falls to 0,
///    so a contact's friction (F_film f + mu_b W (1 - f))/W tends to
///    boundaryFriction mu_b: below 1e-3 of mu_b off at lambda = 1e-4;
/// 2. where they cannot (the default eta beta sigma 0.04, sigma/beta 1e-3 at
///    a Hertz pressure of 0.78 GPa), the asperity share is bounded by
///    2 b K E* F_5/2(0)/w (to 1e-3) as lambda -> 0, and the boundary
///    friction's part of the friction coefficient by mu_b times it.
///
/// The film exponent is FILM_SHARE_EXPONENT (the converged share does not
/// depend on it, the root's equation does: h(f) = h_k (f_k/f)^e).
#[test]
fn boundary_limit_of_the_load_sharing() {
    let e_prime = 2.274e11;
    let (w, b) = (2.13e5, 175e-6); // the example's pitch point at 300 N m
    let mean_pressure = w / (2.0 * b);
    let stiff = AsperityContact {
        roughness: 0.5e-6,
        eta_beta_sigma: 0.1,
        sigma_over_beta: 0.1,
        boundary_friction: 0.1,
    };
    assert!(stiff.pressure(0.0, e_prime) > mean_pressure);
    let mu_film = 0.01;
    let mut last_mu = 0.0;
    for lambda in [1.0, 0.3, 0.1, 0.01, 1e-4] {
        let h = lambda * stiff.roughness;
        let f = stiff.film_share(w, e_prime, b, h, 1.0, FILM_SHARE_EXPONENT);
        let mu = mu_film * f + stiff.boundary_friction * (1.0 - f);
        println!("stiff asperities, lambda {lambda}: film share {f:.5}, mu {mu:.5}");
        assert!(mu >= last_mu);
        last_mu = mu;
    }
    assert!((last_mu - stiff.boundary_friction).abs() < 1e-3 * stiff.boundary_friction);
    let default = AsperityContact::from_params(&SurfaceParams {
        roughness1: 0.35e-6,
        roughness2: 0.35e-6,
        ..SurfaceParams::default()
    })
    .unwrap();
    let bound = 2.0 * b * default.pressure(0.0, e_prime) / w;
    let f = default.film_share(
        w,
        e_prime,
        b,
        1e-6 * default.roughness,
        1.0,
        FILM_SHARE_EXPONENT,
    );
    println!(
        "default asperities: share bound {bound:.4}, share at lambda 1e-6 {:.4}",
        1.0 - f
    );
    assert!(((1.0 - f) / bound - 1.0).abs() < 1e-3);
}
