//! The Greenwood-Tripp integrals of a Gaussian height distribution
//! (Greenwood and Tripp, Proc. IMechE 185:625-633, 1970; docs/efficiency.md
//! "Asperity contact"):
//!
//! ```text
//! F_n(H) = (2 pi)^(-1/2) int_H^inf (s - H)^n exp(-s^2/2) ds,   n >= 0, H = h/sigma
//! ```
//!
//! **Method.** With s = H + u^2 the integrand becomes analytic on the whole
//! range (the (s - H)^n branch point at s = H disappears):
//!
//! ```text
//! F_n(H) = (2/sqrt(2 pi)) int_0^inf u^(2n+1) exp(-(u^2 + H)^2/2) du
//! ```
//!
//! which composite Gauss-Legendre integrates to round-off: the interval is
//! cut where the exponent has fallen by `TAIL_EXPONENT` (e^-60 ~ 1e-26
//! relative) below its largest value, and for H > 0 the factor
//! exp(-H^2/2) is taken out so that nothing underflows before the result
//! does. Accuracy (tests in this module): F_0 = Q(H), F_1(0) = 1/sqrt(2 pi),
//! F_2(0) = 1/2, F_n(0) = 2^((n-1)/2) Gamma((n+1)/2)/sqrt(2 pi) and the
//! recurrence dF_n/dH = -n F_(n-1) to 1e-13, the large-H asymptote
//! Gamma(n+1) phi(H)/H^(n+1) to its own O(1/H^2).
//!
//! **The fast F_5/2.** The load-sharing solve of `mesh::mixed` evaluates
//! F_5/2 thousands of times per tooth pass, so [`f52`] interpolates a table
//! of ln F_5/2 (cubic Hermite with the exact slope -5/2 F_3/2/F_5/2, step
//! `TABLE_STEP` = 0.05 on [`TABLE_MIN`, `TABLE_MAX`]): relative error
//! < 1e-8 against the quadrature (tested on 4000 points), exact quadrature
//! outside the table below, 0 above (F_5/2(38) ~ 1e-318).
//!
//! **Not used**: the popular fit F_5/2 ~ 4.4086e-5 (4 - H)^6.804 (0 for
//! H >= 4). Against these integrals it is 11% low at H = 0, 4x low at
//! H = 3 and 0 at H = 4 (docs/efficiency.md, the table of check values).

use std::sync::OnceLock;

/// Panels of the composite Gauss-Legendre rule over the cut interval.
const PANELS: usize = 12;
/// Gauss-Legendre points per panel.
const PANEL_POINTS: usize = 16;
/// The integrand is cut where its exponent is this far below its largest
/// value (e^-60 ~ 9e-27: far below round-off relative to the integral).
const TAIL_EXPONENT: f64 = 60.0;

/// F_n(H) of the module header, by composite Gauss-Legendre quadrature
/// (relative error ~1e-14 wherever the result is a normal number).
/// `order` = n >= 0; any finite `h`. Returns 0 once exp(-H^2/2) underflows.
pub fn greenwood_tripp(order: f64, h: f64) -> f64 {
    if !(order >= 0.0 && h.is_finite()) {
        return f64::NAN;
    }
    // Exponent -(t + H)^2/2 with t = u^2 >= 0. For H > 0 take out
    // exp(-H^2/2): what is left, -(H t + t^2/2), is largest (0) at t = 0 and
    // falls to -TAIL_EXPONENT at t = -H + sqrt(H^2 + 2 TAIL_EXPONENT). For
    // H <= 0 the exponent is largest (0) at t = -H and falls to
    // -TAIL_EXPONENT at t = -H + sqrt(2 TAIL_EXPONENT).
    let (scale_log, t_max) = if h > 0.0 {
        (-h * h / 2.0, -h + (h * h + 2.0 * TAIL_EXPONENT).sqrt())
    } else {
        (0.0, -h + (2.0 * TAIL_EXPONENT).sqrt())
    };
    let scale = scale_log.exp();
    if scale == 0.0 {
        return 0.0;
    }
    let u_max = t_max.sqrt();
    let (nodes, weights) = rule();
    let width = u_max / PANELS as f64;
    let mut sum = 0.0;
    for panel in 0..PANELS {
        let mid = (panel as f64 + 0.5) * width;
        for (&x, &w) in nodes.iter().zip(weights.iter()) {
            let u = mid + 0.5 * width * x;
            let t = u * u;
            let exponent = if h > 0.0 {
                -(h * t + t * t / 2.0)
            } else {
                -(t + h) * (t + h) / 2.0
            };
            sum += w * u.powf(2.0 * order + 1.0) * exponent.exp();
        }
    }
    2.0 / (2.0 * std::f64::consts::PI).sqrt() * scale * sum * 0.5 * width
}

/// The Gauss-Legendre rule of the panels (computed once).
fn rule() -> &'static (Vec<f64>, Vec<f64>) {
    static RULE: OnceLock<(Vec<f64>, Vec<f64>)> = OnceLock::new();
    RULE.get_or_init(|| super::quadrature::gauss_legendre(PANEL_POINTS))
}

/// Lowest H of the F_5/2 table (below: the quadrature; H = -10 is a
/// separation of ten roughnesses into each other, far past any contact the
/// model meets).
pub const TABLE_MIN: f64 = -10.0;
/// Highest H of the F_5/2 table; above it F_5/2 < 1e-300 and `f52` returns 0.
pub const TABLE_MAX: f64 = 38.0;
/// Step of the F_5/2 table in H.
pub const TABLE_STEP: f64 = 0.05;

/// (ln F_5/2, d ln F_5/2 / dH) at the table's nodes.
fn table() -> &'static Vec<(f64, f64)> {
    static TABLE: OnceLock<Vec<(f64, f64)>> = OnceLock::new();
    TABLE.get_or_init(|| {
        let n = ((TABLE_MAX - TABLE_MIN) / TABLE_STEP).round() as usize;
        (0..=n)
            .map(|i| {
                let h = TABLE_MIN + i as f64 * TABLE_STEP;
                let f = greenwood_tripp(2.5, h);
                // dF_n/dH = -n F_(n-1) (differentiate under the integral).
                let slope = -2.5 * greenwood_tripp(1.5, h) / f;
                (f.ln(), slope)
            })
            .collect()
    })
}

/// F_5/2(H), fast: cubic Hermite interpolation of ln F_5/2 on the table
/// (module header; relative error < 1e-8), the quadrature below
/// `TABLE_MIN`, 0 above `TABLE_MAX`.
pub fn f52(h: f64) -> f64 {
    f52_with_slope(h).0
}

/// (F_5/2(H), dF_5/2/dH) as [`f52`]; the slope is that of the
/// interpolant (below `TABLE_MIN` the exact -5/2 F_3/2; 0 above the table).
pub fn f52_with_slope(h: f64) -> (f64, f64) {
    if !h.is_finite() {
        return (f64::NAN, f64::NAN);
    }
    if h < TABLE_MIN {
        return (greenwood_tripp(2.5, h), -2.5 * greenwood_tripp(1.5, h));
    }
    if h >= TABLE_MAX {
        return (0.0, 0.0);
    }
    let t = table();
    let x = (h - TABLE_MIN) / TABLE_STEP;
    let i = (x.floor() as usize).min(t.len() - 2);
    let s = x - i as f64;
    let (y0, d0) = t[i];
    let (y1, d1) = t[i + 1];
    // Cubic Hermite basis on [0, 1]; slopes scaled to the unit interval.
    let (m0, m1) = (d0 * TABLE_STEP, d1 * TABLE_STEP);
    let s2 = s * s;
    let s3 = s2 * s;
    let y = (2.0 * s3 - 3.0 * s2 + 1.0) * y0
        + (s3 - 2.0 * s2 + s) * m0
        + (-2.0 * s3 + 3.0 * s2) * y1
        + (s3 - s2) * m1;
    let dy_ds = (6.0 * s2 - 6.0 * s) * (y0 - y1)
        + (3.0 * s2 - 4.0 * s + 1.0) * m0
        + (3.0 * s2 - 2.0 * s) * m1;
    let f = y.exp();
    (f, f * dy_ds / TABLE_STEP)
}

#[cfg(test)]
mod tests {
    use super::*;

    const SQRT_2PI: f64 = 2.506_628_274_631_000_7;

    /// F_n(0) = (2 pi)^-1/2 int_0^inf s^n e^(-s^2/2) ds
    /// = 2^((n-1)/2) Gamma((n+1)/2) / sqrt(2 pi) (substitute s^2/2 = v).
    /// Gamma(1/2) = sqrt(pi), Gamma(1) = 1, Gamma(3/2) = sqrt(pi)/2,
    /// Gamma(7/4) = 0.919062526848883 (Abramowitz and Stegun, Table 6.1).
    /// Tolerance 1e-13 relative.
    #[test]
    fn values_at_zero_separation() {
        let pi = std::f64::consts::PI;
        let cases = [
            (0.0, 2f64.powf(-0.5) * pi.sqrt() / SQRT_2PI), // Q(0) = 1/2
            (1.0, 1.0 / SQRT_2PI),
            (2.0, 2f64.powf(0.5) * pi.sqrt() / 2.0 / SQRT_2PI), // = 1/2
            (2.5, 2f64.powf(0.75) * 0.919_062_526_848_883 / SQRT_2PI),
        ];
        for (n, exact) in cases {
            let f = greenwood_tripp(n, 0.0);
            assert!(
                (f - exact).abs() < 1e-13 * exact,
                "F_{n}(0) = {f} vs {exact}"
            );
        }
        assert!((greenwood_tripp(2.0, 0.0) - 0.5).abs() < 1e-14);
    }

    /// Closed form F_2(H) = (1 + H^2) Q(H) - H phi(H) (integrate by parts),
    /// with Q from F_0 itself; and dF_n/dH = -n F_(n-1), by a central
    /// difference of step 1e-4 (truncation ~1e-9 relative). Tolerances
    /// 1e-13 of the closed form's terms (it cancels at large H) and 1e-7.
    #[test]
    fn closed_form_and_recurrence() {
        for h in [-2.0, -0.5, 0.0, 0.3, 1.0, 2.0, 3.0, 4.0, 6.0] {
            let q = greenwood_tripp(0.0, h);
            let phi = (-h * h / 2.0_f64).exp() / SQRT_2PI;
            let f2 = greenwood_tripp(2.0, h);
            let closed = (1.0 + h * h) * q - h * phi;
            let terms = (1.0 + h * h) * q + h.abs() * phi;
            assert!(
                (f2 - closed).abs() < 1e-13 * terms,
                "F_2({h}) {f2} vs {closed}"
            );
            for n in [1.0, 1.5, 2.0, 2.5] {
                let d = 1e-4;
                let fd = (greenwood_tripp(n, h + d) - greenwood_tripp(n, h - d)) / (2.0 * d);
                let exact = -n * greenwood_tripp(n - 1.0, h);
                assert!(
                    (fd - exact).abs() < 1e-7 * exact.abs(),
                    "dF_{n}/dH at {h}: {fd} vs {exact}"
                );
            }
        }
    }

    /// Large H: F_n(H) ~ Gamma(n+1) phi(H)/H^(n+1) (1 - (n+1)(n+2)/(2 H^2)
    /// plus higher terms), Laplace's method at the lower limit. At H = 30
    /// the first correction is 8.8e-3 and the next 8.7e-5 for n = 5/2:
    /// tolerance 2e-4. Gamma(7/2) = 15 sqrt(pi)/8.
    #[test]
    fn large_separation_asymptote() {
        let h: f64 = 30.0;
        let n = 2.5;
        let phi = (-h * h / 2.0).exp() / SQRT_2PI;
        let gamma = 15.0 * std::f64::consts::PI.sqrt() / 8.0;
        let lead = gamma * phi / h.powf(n + 1.0) * (1.0 - (n + 1.0) * (n + 2.0) / (2.0 * h * h));
        let f = greenwood_tripp(n, h);
        assert!((f / lead - 1.0).abs() < 2e-4, "{f} vs {lead}");
    }

    /// The table of `f52` against the quadrature on 4000 points over
    /// [-10, 36] (relative 1e-8, the module header's statement), exact at
    /// the nodes, 0 above the table.
    #[test]
    fn fast_table_matches_the_quadrature() {
        let mut worst: f64 = 0.0;
        for i in 0..4000 {
            let h = TABLE_MIN + (36.0 - TABLE_MIN) * (i as f64 + 0.37) / 4000.0;
            let exact = greenwood_tripp(2.5, h);
            worst = worst.max((f52(h) / exact - 1.0).abs());
        }
        assert!(worst < 1e-8, "worst relative error {worst:e}");
        // The interpolant's slope against dF_5/2/dH = -5/2 F_3/2 (1e-5:
        // one order of the step less accurate than the values).
        for h in [-3.3, 0.01, 0.77, 2.5, 7.1] {
            let (_, slope) = f52_with_slope(h);
            let exact = -2.5 * greenwood_tripp(1.5, h);
            assert!(
                (slope / exact - 1.0).abs() < 1e-5,
                "slope at {h}: {slope} vs {exact}"
            );
        }
        assert!((f52(1.0) / greenwood_tripp(2.5, 1.0) - 1.0).abs() < 1e-14);
        assert_eq!(f52(40.0), 0.0);
        assert!((f52(-11.0) / greenwood_tripp(2.5, -11.0) - 1.0).abs() < 1e-14);
    }
}
