//! Mixed lubrication: the asperities of rough flanks share each tooth
//! contact's load with the EHL film (docs/efficiency.md, "Asperity contact"
//! and "Load sharing").
//!
//! **Asperity pressure** (Greenwood and Tripp, Proc. IMechE 185:625-633,
//! 1970), two rough Gaussian surfaces, mean-plane separation h \[m\]:
//!
//! ```text
//! p_a(h) = K E* F_5/2(h/sigma),   K = (16 sqrt(2) pi / 15) (eta beta sigma)^2 sqrt(sigma/beta)
//! ```
//!
//! sigma = sqrt(Rq1^2 + Rq2^2) the composite RMS roughness \[m\], eta the
//! asperity density per surface \[1/m^2\], beta the summit radius \[m\],
//! F_5/2 the Greenwood-Tripp integral (`numerics::greenwood_tripp`).
//! **E\* = E'/2** = 1/((1 - nu1^2)/E1 + (1 - nu2^2)/E2), the modulus of the
//! Hertz law of one asperity pair, F = (4/3) E* (beta/2)^(1/2) delta^(3/2):
//! integrating that law over the Gaussian sum height z1 + z2 (standard
//! deviation sigma) and the lateral offset r of two summits (gap
//! r^2/(4 beta)) gives exactly K E* F_5/2 (docs/efficiency.md derives it).
//! The literature also writes the same law with E' and half the
//! coefficient; K with the crate's E' (docs/model.md sec. 6) would double
//! the asperity pressure.
//!
//! **Load sharing** (Johnson, Greenwood and Poon, Wear 19:91-108, 1972; as
//! used for spur gears by Akbarzadeh and Khonsari, J. Tribol. 130:021503,
//! 2008). The load per unit length w splits into a film share w/gamma1 and
//! an asperity share w/gamma2, 1/gamma1 + 1/gamma2 = 1. The film part is a
//! smooth EHL contact with load w/gamma1 and modulus E'/gamma1 (the same
//! Hertz width b as the whole contact, its deformation that of the whole
//! pressure); the asperity part carries w/gamma2 = 2 b p_a(h) over the
//! Hertz band, at the film's central thickness h. Both must give the same
//! h: the tooth pass (`damping::tooth_pass`) runs the transient EHL with
//! the film share f = 1/gamma1 of every position and updates f from
//! [`AsperityContact::film_share`] until it no longer changes. The update
//! models the film's response to its share by h ~ gamma1^`FILM_SHARE_EXPONENT`
//! (a Newton-like step; the converged share does not depend on the
//! exponent, only the number of passes does).
//!
//! **Why load sharing and not a deterministic asperity pressure in the
//! Reynolds equation.** The statistical pressure p_a(h(x)) could be added to
//! the load balance of the EHL solver node by node (the "deterministic"
//! coupling), at the cost of changing the solver's system, its Jacobian and
//! its convergence. The load sharing keeps the Reynolds solver as it is: the
//! film part is the same smooth transient EHL problem at a scaled load and
//! modulus, and the asperities enter through one scalar equation per
//! position. The price: the separation is the central film of the film
//! part, so it stays positive, and the asperity share is bounded by
//! 2 b K E* F_5/2(0)/w (2.7% at the example's 300 N m with the default
//! parameters; docs/efficiency.md, "What the asperities carry").
//!
//! **Friction.** The asperity share carries Coulomb friction
//! `boundaryFriction` mu_b: F_b = mu_b W_a sign(U2 - U1), added to the
//! sliding traction F_sn (the film's part of F_sn is that of the film
//! share). **Damping**: D_n is the film's (eq. 8 at the film's share of the
//! load). The boundary friction adds none: its force does not depend on
//! the sliding speed's magnitude (d F_b / d(u2 - u1) = 0 for u2 != u1), so
//! it has no viscous part for eq. (7) to split off; the asperities lower
//! D_n through the film's smaller load (lower pressure, lower viscosity).

use crate::model::params::SurfaceParams;
use crate::numerics::greenwood_tripp;

/// 16 sqrt(2) pi / 15, the Greenwood-Tripp constant of two rough surfaces
/// (module docs).
pub const GREENWOOD_TRIPP_CONSTANT: f64 =
    16.0 * std::f64::consts::SQRT_2 * std::f64::consts::PI / 15.0;

/// Exponent of the film's central thickness against gamma1 in the share
/// update (module docs): a smooth EHL film at load w/gamma1 and modulus
/// E'/gamma1 has U -> gamma1 U, G -> G/gamma1 and W unchanged in the
/// dimensionless groups of docs/validation.md sec. 3, so the Dowson-Toyoda
/// central film H_c = 3.06 U^0.69 G^0.56 W^-0.10 scales as
/// gamma1^(0.69 - 0.56) = gamma1^0.13.
pub const FILM_SHARE_EXPONENT: f64 = 0.69 - 0.56;

/// The film parameter reported for smooth surfaces (sigma = 0): lambda =
/// h/sigma is unbounded there; 1000 is far beyond full film (lambda > 3).
pub const SMOOTH_FILM_PARAMETER: f64 = 1000.0;

/// Iterations of the share solve (safeguarded Newton; converges in a few).
const SHARE_ITERATIONS: usize = 100;

/// The asperity contact of two rough flanks (module docs), SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AsperityContact {
    /// Composite RMS roughness sigma = sqrt(Rq1^2 + Rq2^2) \[m\], > 0.
    pub roughness: f64,
    /// eta beta sigma [-] and sigma/beta [-] (Greenwood-Tripp).
    pub eta_beta_sigma: f64,
    pub sigma_over_beta: f64,
    /// Boundary friction coefficient mu_b of the asperity contacts [-].
    pub boundary_friction: f64,
}

impl AsperityContact {
    /// The asperity contact of `surface`; `None` for smooth flanks (both
    /// roughnesses 0: LK2011's smooth-film model, unchanged).
    pub fn from_params(surface: &SurfaceParams) -> Option<Self> {
        let roughness = surface.composite_roughness();
        (roughness > 0.0).then_some(AsperityContact {
            roughness,
            eta_beta_sigma: surface.eta_beta_sigma,
            sigma_over_beta: surface.sigma_over_beta,
            boundary_friction: surface.boundary_friction,
        })
    }

    /// K = (16 sqrt(2) pi / 15) (eta beta sigma)^2 sqrt(sigma/beta) [-].
    pub fn pressure_coefficient(&self) -> f64 {
        GREENWOOD_TRIPP_CONSTANT
            * self.eta_beta_sigma
            * self.eta_beta_sigma
            * self.sigma_over_beta.sqrt()
    }

    /// Asperity pressure p_a = K E* F_5/2(h/sigma) \[Pa\] at mean-plane
    /// separation `separation` \[m\]; `e_prime` is the crate's E' \[Pa\]
    /// (E* = E'/2, module docs).
    pub fn pressure(&self, separation: f64, e_prime: f64) -> f64 {
        self.pressure_coefficient()
            * (e_prime / 2.0)
            * greenwood_tripp::f52(separation / self.roughness)
    }

    /// Asperity load per unit face width over the Hertz band, w_a = 2 b p_a
    /// \[N/m\] (`half_width` b \[m\]).
    pub fn load_per_length(&self, separation: f64, e_prime: f64, half_width: f64) -> f64 {
        2.0 * half_width * self.pressure(separation, e_prime)
    }

    /// The film parameter lambda = h/sigma [-].
    pub fn film_parameter(&self, film: f64) -> f64 {
        film / self.roughness
    }

    /// The film share f = 1/gamma1 in (0, 1] of a contact with load per
    /// unit length `load_per_length` w \[N/m\], modulus E' \[Pa\] and Hertz
    /// half-width b \[m\], given a film solution with central thickness
    /// `film` h_k \[m\] at film share `share` f_k: the root of
    ///
    /// ```text
    /// w (1 - f) = 2 b K E* F_5/2(h(f)/sigma),   h(f) = h_k (f_k/f)^FILM_SHARE_EXPONENT
    /// ```
    ///
    /// (module docs). The left side rises from 0 as f falls from 1, the
    /// right falls, so the root is unique; safeguarded Newton on a bracket
    /// [lo, hi] of (0, 1], to 1e-13 in f.
    pub fn film_share(
        &self,
        load_per_length: f64,
        e_prime: f64,
        half_width: f64,
        film: f64,
        share: f64,
        exponent: f64,
    ) -> f64 {
        let w = load_per_length;
        if !(w > 0.0 && film > 0.0 && share > 0.0) {
            return 1.0;
        }
        let e = exponent;
        let scale = 2.0 * half_width * self.pressure_coefficient() * (e_prime / 2.0);
        // g(f) and dg/df: dF_5/2/dH = -5/2 F_3/2, dh/df = -e h/f.
        let residual = |f: f64| {
            let h = film * (share / f).powf(e);
            let big_h = h / self.roughness;
            let (f52, df52) = greenwood_tripp::f52_with_slope(big_h);
            let g = w * (1.0 - f) - scale * f52;
            let dg = -w - scale * df52 * (-e * big_h / f);
            (g, dg)
        };
        let (mut lo, mut hi) = (0.0, 1.0);
        let mut f = share.clamp(1e-6, 1.0);
        for _ in 0..SHARE_ITERATIONS {
            let (g, dg) = residual(f);
            if g > 0.0 {
                lo = f;
            } else {
                hi = f;
            }
            if g == 0.0 || hi - lo < 1e-13 {
                break;
            }
            let newton = f - g / dg;
            let next = if newton > lo && newton < hi {
                newton
            } else {
                0.5 * (lo + hi)
            };
            if (next - f).abs() < 1e-13 {
                f = next;
                break;
            }
            f = next;
        }
        f.clamp(f64::MIN_POSITIVE, 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn example() -> AsperityContact {
        AsperityContact::from_params(&SurfaceParams {
            roughness1: 0.3e-6,
            roughness2: 0.4e-6,
            ..SurfaceParams::default()
        })
        .unwrap()
    }

    /// sigma = sqrt(0.3^2 + 0.4^2) um = 0.5 um; smooth flanks give `None`.
    #[test]
    fn composite_roughness_and_smooth_limit() {
        assert!((example().roughness - 0.5e-6).abs() < 1e-18);
        assert!(AsperityContact::from_params(&SurfaceParams::default()).is_none());
    }

    /// The root of `film_share` satisfies its equation (1e-10 of w), and a
    /// film much thicker than the roughness leaves the film all the load.
    #[test]
    fn film_share_solves_the_load_balance() {
        let a = example();
        let (w, e_prime, b) = (2.1e5, 2.27e11, 175e-6);
        for (film, share) in [
            (0.05e-6, 1.0),
            (0.2e-6, 0.99),
            (0.5e-6, 1.0),
            (0.01e-6, 0.9),
        ] {
            let f = a.film_share(w, e_prime, b, film, share, FILM_SHARE_EXPONENT);
            let h = film * (share / f).powf(FILM_SHARE_EXPONENT);
            let balance = w * (1.0 - f) - a.load_per_length(h, e_prime, b);
            assert!(
                balance.abs() < 1e-10 * w,
                "h {film}: f {f}, residual {balance}"
            );
            assert!(f > 0.0 && f <= 1.0);
        }
        assert!(a.film_share(w, e_prime, b, 20e-6, 1.0, FILM_SHARE_EXPONENT) > 1.0 - 1e-12);
    }
}
