//! A-priori domain and grid of a line contact from its conditions
//! (docs/ehl.md, "Resolution").
//!
//! Two lengths decide whether a uniform grid on [inlet, outlet] x a solves
//! a contact well, both measured on the steady solver over the Moes plane
//! (`examples/moes_chart.rs`, docs/ehl.md):
//!
//! - **Inlet.** The pressure builds up in the inlet over a few
//!   sqrt(2 R h) (the distance at which the undeformed gap x^2/(2R) is the
//!   film h): a domain that starts at xi sqrt(2 R h_c) upstream loses a
//!   load of ~1/xi^2 of the rigid-inlet pressure, and the film comes out
//!   thinner as if the contact were starved (M = 1, L = 5: h_c is 20% low
//!   with the inlet at 1.3 sqrt(2 R h_c), 6% at 2.5, 1.4% at 5, 0.24% at
//!   10). In heavily loaded contacts sqrt(2 R h_c) is far below the Hertz
//!   half-width b and the usual -2.5 b inlet is wide enough; at light loads
//!   (Moes M below ~10) it is not. [`inlet_extent`] is the inlet length of
//!   [`INLET_FILM_LENGTHS`] sqrt(2 R h_c).
//! - **Spacing.** The film is a small difference of the gap x^2/(2R) and
//!   the elastic deformation, both O(b^2/R); a grid of spacing dx misses
//!   the converged central film by about C(M) dx^2/(R h_c) (relative),
//!   with C growing slowly with the load (measured 0.6 at M = 1, 1.6-1.8
//!   at M = 2-5, 1.5-3.1 at M = 20, 4.8 at M = 100, 5.3 at M = 200, 8-10.5
//!   at M = 1000; [`film_grid_error`] uses the upper envelope
//!   1.2 M^(1/3)). Where that error nears 1 the discrete problem has no
//!   solution with a positive film: Newton then drives the film at the
//!   constriction to zero and stalls (M = 100, L = 10: no solution at
//!   dx = b/16, C dx^2/(R h) = 1.1; M = 200, L = 5 at b/32, 1.05).
//!
//! h_c is estimated by Moes' formula (`film_formulas::moes_central_film`)
//! with the lubricant's eta0 and initial pressure-viscosity slope: the
//! estimates only size the domain and the grid.

use super::ContactConditions;
use super::film_formulas::{DimensionlessGroups, moes_central_film};
use crate::lubricant::Lubricant;

/// Inlet length in units of sqrt(2 R h_c) (module docs): the film is then
/// within ~0.5% of the one of an infinite inlet (0.35/xi^2, measured at
/// M = 1 and 5; docs/ehl.md, "Resolution").
pub const INLET_FILM_LENGTHS: f64 = 8.0;

/// C(M) = FILM_GRID_ERROR_COEFFICIENT M^FILM_GRID_ERROR_EXPONENT bounds the
/// measured relative film error per unit dx^2/(R h_c) (module docs).
pub const FILM_GRID_ERROR_COEFFICIENT: f64 = 1.2;
/// See [`FILM_GRID_ERROR_COEFFICIENT`].
pub const FILM_GRID_ERROR_EXPONENT: f64 = 1.0 / 3.0;

/// The estimated central film of `c` \[m\] (Moes, with the lubricant's
/// eta0 and its pressure-viscosity slope at p = 0).
pub fn estimated_film(c: &ContactConditions, lubricant: &Lubricant) -> f64 {
    moes_central_film(c, lubricant.eta0, lubricant.film_pressure_viscosity())
}

/// Moes' load parameter M of `c` with the lubricant's eta0.
pub fn moes_load(c: &ContactConditions, lubricant: &Lubricant) -> f64 {
    DimensionlessGroups::new(c, lubricant.eta0, lubricant.film_pressure_viscosity()).moes_m
}

/// Inlet length the contact needs upstream of x = 0 \[m\]:
/// `INLET_FILM_LENGTHS` sqrt(2 R h_c).
pub fn inlet_extent(c: &ContactConditions, lubricant: &Lubricant) -> f64 {
    INLET_FILM_LENGTHS * (2.0 * c.reduced_radius * estimated_film(c, lubricant)).sqrt()
}

/// The expected relative error of the central film on a grid of spacing
/// `dx` \[m\]: C(M) dx^2/(R h_c) (module docs).
pub fn film_grid_error(dx: f64, c: &ContactConditions, lubricant: &Lubricant) -> f64 {
    let m = moes_load(c, lubricant).max(1.0);
    let coefficient = FILM_GRID_ERROR_COEFFICIENT * m.powf(FILM_GRID_ERROR_EXPONENT);
    coefficient * dx * dx / (c.reduced_radius * estimated_film(c, lubricant))
}

/// The largest spacing \[m\] at which `film_grid_error` is `target`.
pub fn spacing_for_film_error(target: f64, c: &ContactConditions, lubricant: &Lubricant) -> f64 {
    let unit = film_grid_error(1.0, c, lubricant);
    (target / unit).sqrt()
}

/// Options for a steady solve of `c` resolved a priori (module docs): the
/// inlet of `base` widened to `inlet_extent`, the nodes of `base` doubled
/// (2^k (N - 1) + 1) until `film_grid_error` is within `target`, at most
/// `max_nodes`. Returns the options and the expected film error of the
/// grid chosen.
pub fn steady_options(
    c: &ContactConditions,
    lubricant: &Lubricant,
    base: &super::EhlOptions,
    target: f64,
    max_nodes: usize,
) -> (super::EhlOptions, f64) {
    let b = c.hertz_half_width();
    let inlet = (-inlet_extent(c, lubricant) / b).min(base.inlet);
    let dx = |n: usize| (base.outlet - inlet) * b / (n - 1) as f64;
    let mut nodes = base.nodes;
    while film_grid_error(dx(nodes), c, lubricant) > target && 2 * nodes - 1 <= max_nodes {
        nodes = 2 * nodes - 1;
    }
    (
        super::EhlOptions {
            nodes,
            inlet,
            ..*base
        },
        film_grid_error(dx(nodes), c, lubricant),
    )
}
