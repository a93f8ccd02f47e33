//! Steady isothermal line-contact EHL (docs/model.md sec. 6 without the squeeze term).
//!
//! Nested iteration (grid sequencing): the problem is first solved on a grid of
//! about half the nodes (recursively, down to [`COARSEST_NODES`]), and the coarse
//! solution, interpolated linearly, starts Newton on the finer grid. The costly
//! globalised iterations from the Hertz guess then happen on the coarsest grid
//! only, and each finer grid needs a few (locally quadratic) Newton steps, so
//! the total cost stays O(N log N) (the FFT) per solve. If a coarse level fails,
//! the finer level starts from the Hertz guess instead.

use super::reynolds::{EhlSystem, NewtonStats, Scales};
use super::{ContactConditions, EhlError, EhlOptions, EhlSolution};
use crate::lubricant::Lubricant;

/// Grids at or below this size are solved directly from the Hertz guess.
pub const COARSEST_NODES: usize = 65;

/// Residual and load tolerances of the intermediate (coarse) levels: they only
/// provide a starting point, so a moderate accuracy suffices.
const COARSE_TOLERANCE: f64 = 1.0e-3;

/// Solves one steady line contact on the domain [inlet, outlet] x b (b the Hertz
/// half-width of `conditions`) with `options.nodes` nodes.
///
/// Returns the converged solution (residual <= options.residual_tolerance and load
/// error <= options.load_tolerance) or `EhlError::NotConverged` with the residual
/// reached; never an unconverged answer.
///
/// Example (the pitch point of the LK2011 pair, 300 N m, 500 rpm, ATF at 50 degC):
/// ```
/// use gearpair::ehl::{solve_steady, ContactConditions, EhlOptions};
/// use gearpair::lubricant::Lubricant;
/// let lub = Lubricant::from_params(&gearpair::model::params::ModelParameters::default()).unwrap();
/// let c = ContactConditions::from_rolling_sliding(2.128e5, 12.826e-3, 1.343, 0.0, 226.4e9);
/// let s = solve_steady(&lub, &c, &EhlOptions::default()).unwrap();
/// assert!(s.central_film > 0.15e-6 && s.central_film < 0.25e-6);
/// ```
pub fn solve_steady(
    lubricant: &Lubricant,
    conditions: &ContactConditions,
    options: &EhlOptions,
) -> Result<EhlSolution, EhlError> {
    conditions.validate()?;
    options.validate()?;
    let scales = Scales::hertz(conditions);
    let (system, stats) = match solve_system(lubricant, conditions, options, scales) {
        Ok(ok) => ok,
        Err(error) => load_continuation(lubricant, conditions, options).ok_or(error)?,
    };
    Ok(system.solution(conditions, &stats))
}

/// Load halvings tried by the continuation fallback (down to w/2^5).
const MAX_LOAD_HALVINGS: usize = 5;
/// Load increments per halving on the way back up (factor sqrt(2) each).
const STEPS_PER_HALVING: usize = 2;

/// Fallback when the direct solve fails (heavily loaded, highly piezoviscous contacts on a
/// coarse grid): solve at a lighter load w/2^k, then march back to w in factors of
/// sqrt(2), each solve started from the previous one. P is carried over in Hertz units
/// (the same grid in x/b), and H0 so that the central film in metres is unchanged:
/// H0' = H0 + H(0) (h_s/h_s' - 1), h_s = b^2/R the film scale.
fn load_continuation(
    lubricant: &Lubricant,
    conditions: &ContactConditions,
    options: &EhlOptions,
) -> Option<(EhlSystem, NewtonStats)> {
    let with_load = |w: f64| ContactConditions {
        load_per_length: w,
        ..*conditions
    };
    let w = conditions.load_per_length;
    let (mut state, halvings) = (1..=MAX_LOAD_HALVINGS).find_map(|k| {
        let c = with_load(w / 2f64.powi(k as i32));
        solve_system(lubricant, &c, options, Scales::hertz(&c))
            .ok()
            .map(|(s, _)| (s, k))
    })?;
    let total = halvings * STEPS_PER_HALVING;
    let mut last = None;
    for j in (0..total).rev() {
        let c = with_load(w / 2f64.powf(j as f64 / STEPS_PER_HALVING as f64));
        let mut next = EhlSystem::new(lubricant, options, Scales::hertz(&c));
        next.initialize(&c);
        next.p.copy_from_slice(&state.p);
        let hc_old = state.grid.interpolate(&state.h, 0.0);
        next.h0 = state.h0 + hc_old * (state.scales.hs() / next.scales.hs() - 1.0);
        let stats = next.newton().ok()?;
        state = next;
        last = Some(stats);
    }
    last.map(|stats| (state, stats))
}

/// Largest expected film error (`resolution::film_grid_error`) at which a
/// coarser level of the nested iteration is solved first. Near 1 the
/// coarse problem has no positive-film solution (docs/ehl.md,
/// "Resolution"): its Newton iteration runs to the iteration limit before
/// the finer level starts from the Hertz guess (measured: 200 + 120-200
/// iterations at the SAP of a 25/50 pair, 500 rpm, 450 N m, 75 degC).
const NESTED_FILM_ERROR_LIMIT: f64 = 0.5;

/// The steady start of a transient pass on the pass's grid (`scales`, the
/// largest Hertz half-width of the path; `conditions` the first instant,
/// whose own contact may be much narrower). The nested iteration on that
/// grid is tried first while its coarser level resolves the film; else,
/// or if it fails, the contact is solved on its own Hertz grid (nested
/// iteration, then load continuation), carried to the pass grid (cubic
/// interpolation of p; H0 from the central film) and Newton finishes it
/// there.
pub(crate) fn solve_on_grid(
    lubricant: &Lubricant,
    conditions: &ContactConditions,
    options: &EhlOptions,
    scales: Scales,
) -> Result<(EhlSystem, NewtonStats), EhlError> {
    let dx = (options.outlet - options.inlet) * scales.a / (options.nodes - 1) as f64;
    let coarse_error = super::resolution::film_grid_error(2.0 * dx, conditions, lubricant);
    let nested = if options.nodes <= COARSEST_NODES || coarse_error <= NESTED_FILM_ERROR_LIMIT {
        match solve_system(lubricant, conditions, options, scales) {
            Ok(ok) => return Ok(ok),
            Err(e) => Some(e),
        }
    } else {
        None
    };
    let own = Scales::hertz(conditions);
    let started = match solve_system(lubricant, conditions, options, own) {
        Ok((system, _)) => Some(system),
        Err(_) => load_continuation(lubricant, conditions, options).map(|(system, _)| system),
    };
    if let Some(from) = started {
        let mut system = EhlSystem::new(lubricant, options, scales);
        system.initialize(conditions);
        system.start_from(&from);
        if let Ok(stats) = system.newton() {
            return Ok((system, stats));
        }
    }
    match nested {
        Some(e) => Err(e),
        None => solve_system(lubricant, conditions, options, scales),
    }
}

/// Nested-iteration solve of the steady problem on the scales given; returns the
/// converged system (state and workspace) and the Newton statistics of the finest level.
pub(crate) fn solve_system(
    lubricant: &Lubricant,
    conditions: &ContactConditions,
    options: &EhlOptions,
    scales: Scales,
) -> Result<(EhlSystem, NewtonStats), EhlError> {
    let mut system = EhlSystem::new(lubricant, options, scales);
    system.initialize(conditions);
    if options.nodes > COARSEST_NODES {
        let coarse_opts = EhlOptions {
            nodes: options.nodes.div_ceil(2),
            residual_tolerance: COARSE_TOLERANCE.max(options.residual_tolerance),
            load_tolerance: COARSE_TOLERANCE.max(options.load_tolerance),
            ..*options
        };
        if let Ok((coarse, _)) = solve_system(lubricant, conditions, &coarse_opts, scales) {
            for (p, &x) in system.p.iter_mut().zip(&system.grid.x) {
                *p = coarse.grid.interpolate_cubic(&coarse.p, x).max(0.0);
            }
            system.h0 = coarse.h0;
            if let Ok(stats) = system.newton() {
                return Ok((system, stats));
            }
            system.initialize(conditions);
        }
    }
    let stats = system.newton()?;
    Ok((system, stats))
}
