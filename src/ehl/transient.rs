//! Transient line-contact EHL along the path of contact (docs/model.md sec. 6):
//! one tooth pair followed from the SAP to the tip with R(t), u1(t), u2(t), w(t),
//! including the squeeze term d(rho h)/dt.
//!
//! Time discretisation of d(rho h)/dt at t_{n+1} (q = rho h, step dt_n, omega = dt_n/dt_{n-1}):
//! - implicit Euler: (q^{n+1} - q^n)/dt_n;
//! - variable-step BDF2 (Hairer, Norsett and Wanner, Solving ODEs I, sec. III.5):
//!   [ (1+2 omega)/(1+omega) q^{n+1} - (1+omega) q^n + omega^2/(1+omega) q^{n-1} ] / dt_n,
//!   Euler on the first step.
//!
//! The grid is fixed for the whole pass: reference scales from the instant with
//! the largest Hertz half-width a_max, domain [inlet, outlet] x a_max (default
//! -2.5 .. 1.5, docs/model.md sec. 6). The pass starts from the steady solution at the
//! first instant; each step is a Newton solve started from the previous state.

use super::reynolds::{EhlSystem, NewtonStats, Scales, Squeeze};
use super::steady::solve_on_grid;
use super::{ContactConditions, EhlError, EhlOptions, EhlSolution, TimeScheme};
use crate::lubricant::Lubricant;

/// Default Courant number u_r dt/dx of a transient pass. Over the example tooth pass
/// (N = 257, BDF2; docs/ehl.md) C = 1 is within 0.5% of C = 0.5 in the squeeze film
/// after the LPSTC jump (h_c) and the pressure-ripple peak, and within 0.02% in the
/// mean damping; C = 2 is 3% off in the ripple, C = 4 10%.
pub const DEFAULT_COURANT: f64 = 1.0;

/// The predictor keeps at least this fraction of a node's current pressure:
/// near the outlet meniscus, where P falls to zero, the linear extrapolation
/// of a decaying tail would clip nodes that are pressurised now to P = 0,
/// and Newton then moves the meniscus back by one node per iteration (a
/// cavitated node is pressurised only once its upstream neighbour is); a
/// node kept pressurised but meant to cavitate is zeroed in one iteration
/// together with all others (the min function of `reynolds`). Over the 27
/// tooth passes of the map's corners, edge middles and centre (500, 1414,
/// 4000 rpm x 50, 150, 450 N m x 25, 50, 75 degC) 0.1 took 8.06k Newton
/// iterations against 8.59k without it (0.01: 8.06k, 0.25: 8.09k, 0.5:
/// 8.12k, 0.9: 8.26k); in the 0.3 mm after the load breaks 1.85k against
/// 2.77k. Zeta's statistics unchanged to < 0.005%.
pub const PREDICTOR_KEEP_FRACTION: f64 = 0.1;

/// A start point whose film is <= 0 at some node (the predictor, or the last
/// state under the new conditions) is made feasible by raising H0 until its
/// smallest film is this fraction of the last converged state's smallest
/// film (`EhlSystem::make_feasible`). Without it such a step failed at
/// Newton iteration 0: after a load jump at a thin film (500 rpm, 75 degC)
/// the inlet rim of the widened contact constricts to ~5% of the central
/// film, and the change of R(t) over one step alone (g x^2/2 falls by ~0.5%
/// at x = -0.8 a) makes that node's film negative at the old pressure.
/// Only infeasible starts are changed (a feasible one is taken as it is).
pub const FEASIBLE_FILM_FRACTION: f64 = 0.5;

/// Parts of the continuation of a step that failed from every start
/// (`TransientSolver::load_continuation`).
pub const CONTINUATION_STEPS: usize = 8;

/// Scalar results of one instant of a transient pass (SI, per unit face width).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepSummary {
    /// Time \[s\].
    pub time: f64,
    /// Load per unit length at this instant \[N/m\].
    pub load_per_length: f64,
    /// D per unit face width, sum dx eta*/h [N s/m per m] (LK2011 eq. 8).
    pub damping_per_length: f64,
    /// F_s per unit face width \[N/m\] (LK2011 eq. 9).
    pub sliding_traction_per_length: f64,
    /// F_r per unit face width \[N/m\] (LK2011 eq. 9).
    pub rolling_traction_per_length: f64,
    /// h at x = 0 \[m\].
    pub central_film: f64,
    /// Smallest h \[m\].
    pub min_film: f64,
    /// Largest p \[Pa\].
    pub max_pressure: f64,
    /// Largest eta* \[Pa s\].
    pub max_effective_viscosity: f64,
    /// Newton iterations of this step.
    pub iterations: usize,
    /// GMRES iterations of this step (all Newton iterations together).
    pub krylov_iterations: usize,
    /// Final residual and load error of this step.
    pub residual: f64,
    pub load_error: f64,
}

/// A transient solver for one tooth pair: holds the grid, the state and the history.
#[derive(Clone, Debug)]
pub struct TransientSolver {
    system: EhlSystem,
    scheme: TimeScheme,
    q_now: Vec<f64>,
    q_prev: Vec<f64>,
    p_prev: Vec<f64>,
    p_saved: Vec<f64>,
    /// The predictor's pressure (workspace).
    p_start: Vec<f64>,
    h0_prev: f64,
    /// Extrapolate P and H0 linearly in time for the first Newton iterate (3x fewer
    /// Newton iterations over a tooth pass than starting from the last state).
    predictor: bool,
    dt_prev: Option<f64>,
    /// Smallest film H of the last converged state.
    min_film: f64,
    /// Starts made feasible so far (`FEASIBLE_FILM_FRACTION`).
    feasibility_lifts: usize,
    continuations: usize,
    /// Steps taken with implicit Euler after BDF2 failed (`step`).
    euler_fallbacks: usize,
    time: f64,
    conditions: ContactConditions,
    stats: NewtonStats,
}

impl TransientSolver {
    /// Builds the grid from `reference` (the instant with the largest Hertz half-width
    /// along the path) and solves the steady problem at the first instant (`t0`, `first`).
    pub fn new(
        lubricant: &Lubricant,
        reference: &ContactConditions,
        t0: f64,
        first: &ContactConditions,
        options: &EhlOptions,
    ) -> Result<Self, EhlError> {
        reference.validate()?;
        first.validate()?;
        options.validate()?;
        // Steady start on the pass's grid (nested iteration, see steady.rs).
        let (system, stats) = solve_on_grid(lubricant, first, options, Scales::hertz(reference))?;
        let q_now = system.q.clone();
        let min_film = system.h.iter().copied().fold(f64::INFINITY, f64::min);
        Ok(TransientSolver {
            min_film,
            feasibility_lifts: 0,
            continuations: 0,
            euler_fallbacks: 0,
            q_prev: q_now.clone(),
            p_prev: system.p.clone(),
            p_saved: system.p.clone(),
            p_start: system.p.clone(),
            h0_prev: system.h0,
            predictor: true,
            q_now,
            system,
            scheme: options.time_scheme,
            dt_prev: None,
            time: t0,
            conditions: *first,
            stats,
        })
    }

    /// Default time step \[s\]: Courant number [`DEFAULT_COURANT`] in the rolling frame,
    /// dt = C dx/u_r (see docs/ehl.md for the time-step convergence behind it).
    pub fn default_time_step(&self) -> f64 {
        DEFAULT_COURANT * self.courant_time_step()
    }

    /// Courant-1 time step in the rolling frame, dt = dx/u_r \[s\] (docs/ehl.md
    /// sec. 6), with dx the grid spacing and u_r the reference entrainment speed.
    pub fn courant_time_step(&self) -> f64 {
        let s = self.system.scales;
        self.system.grid.dx * s.a / s.u_ref
    }

    /// Grid spacing dx \[m\].
    pub fn grid_spacing(&self) -> f64 {
        self.system.grid.dx * self.system.scales.a
    }

    /// Current time \[s\].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Meters the solver's work against a budget shared with earlier
    /// solvers of the same tooth pass: `used` Newton iterations (in units of
    /// the pass's a-priori grid) were spent before this solver, each of
    /// its own iterations counts `weight` units (its grid's spacing ratio
    /// to the a-priori grid), and once `budget` units are spent every
    /// Newton solve fails with `EhlError::WorkBudget` (which no retry of
    /// `step` or `advance` catches). The steady start's iterations are
    /// counted too.
    pub fn meter_work(&mut self, used: usize, budget: usize, weight: usize) {
        let weight = weight.max(1);
        self.system.work = used.saturating_add(self.system.work.saturating_mul(weight));
        self.system.work_weight = weight;
        self.system.work_limit = budget;
    }

    /// Work spent so far by the tooth pass (`meter_work`; without a meter,
    /// the Newton iterations of this solver, converged or not).
    pub fn work(&self) -> usize {
        self.system.work
    }

    /// How many step starts had a film <= 0 somewhere and were made
    /// feasible by raising H0 (`FEASIBLE_FILM_FRACTION`).
    pub fn feasibility_lifts(&self) -> usize {
        self.feasibility_lifts
    }

    /// Advances to `t_next` with the conditions there (dt = t_next - time > 0).
    ///
    /// With BDF2, a step whose Newton solves fail from every start is tried
    /// once more with implicit Euler (`euler_fallbacks`): right after a load
    /// jump BDF2 extrapolates the film's jump response (q^n - q^(n-1)) into
    /// the next step, and at a thin film (500 rpm, 75 degC, after the HPSTC
    /// load drop) no Newton iteration found that state, at any step size;
    /// the one-step method, without that memory, converges.
    pub fn step(
        &mut self,
        t_next: f64,
        conditions: &ContactConditions,
    ) -> Result<StepSummary, EhlError> {
        match self.step_with(t_next, conditions, self.scheme) {
            Err(EhlError::NotConverged { .. })
                if self.scheme == TimeScheme::Bdf2 && self.dt_prev.is_some() =>
            {
                self.euler_fallbacks += 1;
                self.step_with(t_next, conditions, TimeScheme::ImplicitEuler)
            }
            other => other,
        }
    }

    /// How many steps were taken with implicit Euler after BDF2 failed
    /// (`step`).
    pub fn euler_fallbacks(&self) -> usize {
        self.euler_fallbacks
    }

    fn step_with(
        &mut self,
        t_next: f64,
        conditions: &ContactConditions,
        scheme: TimeScheme,
    ) -> Result<StepSummary, EhlError> {
        conditions.validate()?;
        let dt = t_next - self.time;
        if !(dt > 0.0) || !dt.is_finite() {
            return Err(EhlError::InvalidInput {
                field: "time",
                value: t_next,
                allowed: format!("> current time {} s", self.time),
            });
        }
        let s = self.system.scales;
        let dt_bar = dt * s.u_ref / s.a;
        let n = self.q_now.len();
        let mut hist = match self.system.squeeze.take() {
            Some(sq) => sq.hist,
            None => vec![0.0; n],
        };
        let beta0 = match (scheme, self.dt_prev) {
            (TimeScheme::Bdf2, Some(dtp)) => {
                let w = dt / dtp;
                for ((hi, now), prev) in hist.iter_mut().zip(&self.q_now).zip(&self.q_prev) {
                    *hi = (1.0 + w) * now - w * w / (1.0 + w) * prev;
                }
                (1.0 + 2.0 * w) / (1.0 + w)
            }
            _ => {
                hist.copy_from_slice(&self.q_now);
                1.0
            }
        };
        self.system.squeeze = Some(Squeeze {
            dt: dt_bar,
            beta0,
            hist,
        });
        self.system.set_conditions(conditions);
        // Predictor: linear extrapolation of P and H0 from the last two instants.
        self.p_saved.copy_from_slice(&self.system.p);
        let h0_saved = self.system.h0;
        let predicted = match (self.dt_prev, self.predictor) {
            (Some(dtp), true) => {
                let w = dt / dtp;
                for i in 0..n {
                    let extrapolated = self.p_saved[i] + w * (self.p_saved[i] - self.p_prev[i]);
                    self.p_start[i] = extrapolated
                        .max(PREDICTOR_KEEP_FRACTION * self.p_saved[i])
                        .max(0.0);
                }
                Some(h0_saved + w * (h0_saved - self.h0_prev))
            }
            _ => None,
        };
        // Starts, in order: the predictor, then the last converged state
        // (3x fewer Newton iterations over a pass start from the predictor);
        // a start whose film is <= 0 somewhere fails at once, and only if
        // every start failed are the infeasible ones tried again, made
        // feasible (`FEASIBLE_FILM_FRACTION`).
        let floor = FEASIBLE_FILM_FRACTION * self.min_film;
        let mut result = Err(EhlError::NotConverged {
            iterations: 0,
            residual: f64::INFINITY,
            load_error: f64::INFINITY,
        });
        let mut infeasible = [false; 2];
        'starts: for lift in [false, true] {
            for (k, start) in [predicted, Some(h0_saved)].into_iter().enumerate() {
                let Some(h0) = start else { continue };
                if lift && !infeasible[k] {
                    continue;
                }
                if k == 0 {
                    self.system.p.copy_from_slice(&self.p_start);
                } else {
                    self.system.p.copy_from_slice(&self.p_saved);
                }
                self.system.h0 = h0;
                if lift {
                    self.system.make_feasible(floor);
                    self.feasibility_lifts += 1;
                } else if self.system.min_film() <= 0.0 {
                    infeasible[k] = true;
                    continue;
                }
                result = self.system.newton();
                if !matches!(result, Err(EhlError::NotConverged { .. })) {
                    // Converged, or out of work budget: no other start.
                    break 'starts;
                }
            }
        }
        if matches!(result, Err(EhlError::NotConverged { .. })) {
            result = self.load_continuation(conditions, h0_saved, floor);
        }
        let stats = match result {
            Ok(s) => s,
            Err(e) => {
                // Leave the solver at its last converged state, so that the caller
                // (or `advance`) can retry with a smaller step.
                self.system.p.copy_from_slice(&self.p_saved);
                self.system.h0 = h0_saved;
                self.system.set_conditions(&self.conditions);
                return Err(e);
            }
        };
        std::mem::swap(&mut self.p_prev, &mut self.p_saved);
        self.h0_prev = h0_saved;
        std::mem::swap(&mut self.q_prev, &mut self.q_now);
        self.q_now.copy_from_slice(&self.system.q);
        self.dt_prev = Some(dt);
        self.min_film = self.system.h.iter().copied().fold(f64::INFINITY, f64::min);
        self.time = t_next;
        self.conditions = *conditions;
        self.stats = stats;
        Ok(self.summary())
    }

    /// The last start of a step (`step_with`): continuation in the
    /// conditions at the step's own time and history. From the last
    /// converged state, the Newton solve is repeated at conditions moved
    /// from the last instant's towards the step's in `CONTINUATION_STEPS`
    /// equal parts (load, radius, speeds, E' linearly), each solve started
    /// from the one before; the last part is the step's own problem, so a
    /// converged result is the step's solution. After a load jump (a pair
    /// taking up the load at the LPSTC at a thin film) the Newton solve from
    /// the state before the jump can stall at any step size, while each
    /// part of the way is a small change from a converged state.
    fn load_continuation(
        &mut self,
        target: &ContactConditions,
        h0_saved: f64,
        floor: f64,
    ) -> Result<NewtonStats, EhlError> {
        let from = self.conditions;
        self.system.p.copy_from_slice(&self.p_saved);
        self.system.h0 = h0_saved;
        let lerp = |a: f64, b: f64, f: f64| a + f * (b - a);
        let mut last = Err(EhlError::NotConverged {
            iterations: 0,
            residual: f64::INFINITY,
            load_error: f64::INFINITY,
        });
        for k in 1..=CONTINUATION_STEPS {
            let f = k as f64 / CONTINUATION_STEPS as f64;
            let c = if k == CONTINUATION_STEPS {
                *target
            } else {
                ContactConditions {
                    load_per_length: lerp(from.load_per_length, target.load_per_length, f),
                    reduced_radius: lerp(from.reduced_radius, target.reduced_radius, f),
                    surface_speed1: lerp(from.surface_speed1, target.surface_speed1, f),
                    surface_speed2: lerp(from.surface_speed2, target.surface_speed2, f),
                    e_prime: lerp(from.e_prime, target.e_prime, f),
                }
            };
            self.system.set_conditions(&c);
            if self.system.min_film() <= 0.0 {
                self.system.make_feasible(floor);
                self.feasibility_lifts += 1;
            }
            last = self.system.newton();
            if last.is_err() {
                break;
            }
        }
        if last.is_ok() {
            self.continuations += 1;
        }
        last
    }

    /// How many steps converged only by the continuation of
    /// `load_continuation`.
    pub fn continuations(&self) -> usize {
        self.continuations
    }

    /// Advances to `t_next` in equal sub-steps of Courant number at most `max_courant`
    /// (u_r dt/dx with the reference u_r and dx), the conditions interpolated linearly in
    /// time between the current instant and `conditions` (load, radius, speeds, E').
    /// With instants sampled at or below `max_courant` this is one [`step`](Self::step).
    /// A load jump between two samples becomes a ramp over that interval. A sub-step whose
    /// Newton solve fails is split in two, up to [`MAX_STEP_HALVINGS`] times.
    pub fn advance(
        &mut self,
        t_next: f64,
        conditions: &ContactConditions,
        max_courant: f64,
    ) -> Result<StepSummary, EhlError> {
        if !(max_courant > 0.0) {
            return Err(EhlError::InvalidInput {
                field: "max_courant",
                value: max_courant,
                allowed: "> 0".into(),
            });
        }
        let dt = t_next - self.time;
        let substeps = (dt / (max_courant * self.courant_time_step()))
            .ceil()
            .max(1.0);
        if !substeps.is_finite() || substeps > MAX_SUBSTEPS as f64 {
            return Err(EhlError::InvalidInput {
                field: "time",
                value: t_next,
                allowed: format!(
                    "a step of at most {MAX_SUBSTEPS} sub-steps after {} s",
                    self.time
                ),
            });
        }
        let (t0, c0) = (self.time, self.conditions);
        let k = substeps as usize;
        let lerp = |a: f64, b: f64, f: f64| a + f * (b - a);
        for j in 1..k {
            let f = j as f64 / k as f64;
            let c = ContactConditions {
                load_per_length: lerp(c0.load_per_length, conditions.load_per_length, f),
                reduced_radius: lerp(c0.reduced_radius, conditions.reduced_radius, f),
                surface_speed1: lerp(c0.surface_speed1, conditions.surface_speed1, f),
                surface_speed2: lerp(c0.surface_speed2, conditions.surface_speed2, f),
                e_prime: lerp(c0.e_prime, conditions.e_prime, f),
            };
            self.step_halving(lerp(t0, t_next, f), &c, MAX_STEP_HALVINGS)?;
        }
        self.step_halving(t_next, conditions, MAX_STEP_HALVINGS)
    }

    /// One step to (t_next, conditions); if Newton fails, the interval is halved (the
    /// conditions interpolated linearly) up to `halvings` times.
    fn step_halving(
        &mut self,
        t_next: f64,
        conditions: &ContactConditions,
        halvings: usize,
    ) -> Result<StepSummary, EhlError> {
        match self.step(t_next, conditions) {
            Ok(s) => Ok(s),
            Err(EhlError::NotConverged { .. }) if halvings > 0 => {
                let (t0, c0) = (self.time, self.conditions);
                let mid = |a: f64, b: f64| (a + b) / 2.0;
                let c_mid = ContactConditions {
                    load_per_length: mid(c0.load_per_length, conditions.load_per_length),
                    reduced_radius: mid(c0.reduced_radius, conditions.reduced_radius),
                    surface_speed1: mid(c0.surface_speed1, conditions.surface_speed1),
                    surface_speed2: mid(c0.surface_speed2, conditions.surface_speed2),
                    e_prime: mid(c0.e_prime, conditions.e_prime),
                };
                self.step_halving(mid(t0, t_next), &c_mid, halvings - 1)?;
                self.step_halving(t_next, conditions, halvings - 1)
            }
            Err(e) => Err(e),
        }
    }

    /// Scalar results of the current state.
    pub fn summary(&self) -> StepSummary {
        let s = self.system.summary(&self.conditions);
        StepSummary {
            time: self.time,
            load_per_length: self.conditions.load_per_length,
            damping_per_length: s.damping_per_length,
            sliding_traction_per_length: s.sliding_traction_per_length,
            rolling_traction_per_length: s.rolling_traction_per_length,
            central_film: s.central_film,
            min_film: s.min_film,
            max_pressure: s.max_pressure,
            max_effective_viscosity: s.max_effective_viscosity,
            iterations: self.stats.iterations,
            krylov_iterations: self.stats.krylov_iterations,
            residual: self.stats.residual,
            load_error: self.stats.load_error,
        }
    }

    /// Full profiles of the current state (allocates; for figures).
    pub fn solution(&self) -> EhlSolution {
        self.system.solution(&self.conditions, &self.stats)
    }
}

/// Times a failed step is split in two by [`TransientSolver::advance`] (down to 1/16).
pub const MAX_STEP_HALVINGS: usize = 4;

/// Sub-steps allowed between two instants in [`TransientSolver::advance`].
pub const MAX_SUBSTEPS: usize = 100_000;

/// Follows one tooth pair through the instants `conditions` = [(t_k, conditions_k)]
/// (t increasing): the steady solution at t_0, then [`TransientSolver::advance`] to each
/// instant with Courant number at most [`DEFAULT_COURANT`] (sub-stepping when the instants
/// are farther apart). The grid is built on the largest Hertz half-width among the instants.
/// Returns one summary per instant (the first is the steady start).
pub fn transient_pass(
    lubricant: &Lubricant,
    conditions: &[(f64, ContactConditions)],
    options: &EhlOptions,
) -> Result<Vec<StepSummary>, EhlError> {
    transient_pass_with_profiles(lubricant, conditions, options, 0).map(|(summaries, _)| summaries)
}

/// Full solutions at sampled instants of a pass: (instant index, solution) pairs.
pub type Profiles = Vec<(usize, EhlSolution)>;

/// As [`transient_pass`], and also the full profiles (p, h, eta*, tau1, tau2, ...) at every
/// `profile_stride`-th instant (0: none), as (instant index, solution) pairs, for figures.
pub fn transient_pass_with_profiles(
    lubricant: &Lubricant,
    conditions: &[(f64, ContactConditions)],
    options: &EhlOptions,
    profile_stride: usize,
) -> Result<(Vec<StepSummary>, Profiles), EhlError> {
    let Some(&(t0, first)) = conditions.first() else {
        return Err(EhlError::InvalidInput {
            field: "conditions",
            value: 0.0,
            allowed: "at least one instant".into(),
        });
    };
    let mut reference = first;
    for (_, c) in conditions {
        c.validate()?;
        if c.hertz_half_width() > reference.hertz_half_width() {
            reference = *c;
        }
    }
    let mut solver = TransientSolver::new(lubricant, &reference, t0, &first, options)?;
    let mut out = Vec::with_capacity(conditions.len());
    let mut profiles = Vec::new();
    out.push(solver.summary());
    if profile_stride > 0 {
        profiles.push((0, solver.solution()));
    }
    for (k, (t, c)) in conditions.iter().enumerate().skip(1) {
        out.push(solver.advance(*t, c, DEFAULT_COURANT)?);
        if profile_stride > 0 && k % profile_stride == 0 {
            profiles.push((k, solver.solution()));
        }
    }
    Ok((out, profiles))
}
