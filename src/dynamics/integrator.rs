//! The time stepper used inside fmi2DoStep: classical fourth-order
//! Runge-Kutta (RK4; Hairer, Norsett & Wanner, "Solving ODEs I", 2nd ed.,
//! Table 1.2 of sec. II.1) with located events.
//!
//! # Substep rule
//!
//! A communication step H is cut into n = ceil(H / h_max) equal substeps,
//! re-evaluated after every event, with
//!
//!   h_max = min( f_mesh T_mesh, f_nat T_nat ),
//!   T_mesh = p_b / (r1 max(|w1|, |Omega1|))   (mesh period at the current speed),
//!   T_nat  = 2 pi sqrt(m_e / k_max)            (shortest natural period),
//!
//! f_mesh = `max_step_mesh_fraction` (default 1/50) and f_nat =
//! `NATURAL_PERIOD_FRACTION` = 1/40 (RK4 phase error per natural period
//! ~ (2 pi f_nat)^4 / 120 ~ 5e-6 rad). At the baseline (2000 rpm, T_mesh =
//! 600 us, T_nat = 334 us) the natural bound is the tighter one, 8.4 us
//! against 12 us; the mesh bound takes over above ~2900 rpm. Both are
//! fixed fractions, not an error estimate: the substep depends only on the
//! state's speed and the table, so a run is reproducible on every host.
//! How the outputs converge with f_mesh and f_nat (within 1e-4 of the
//! converged ones at the defaults, on the baseline, at contact loss and at
//! 6000 rpm) is in docs/performance.md, "The substep"
//! (`examples/substep_convergence.rs`).
//!
//! # Events (exact corners)
//!
//! The right-hand side is smooth inside one contact regime and one table
//! segment (`dynamics`). After a trial step the integrator checks whether
//! the state left its segment (phase beyond a jump knot or the period
//! boundary) or its regime (|x| crossed b). If so, the crossing time is
//! located on the RK4 step map h -> y(h) of the frozen (smoothly extended)
//! regime by the Illinois variant of regula falsi (Dowell & Jarratt, BIT 11,
//! 1971) to a bracket of `PHASE_EVENT_TOLERANCE` h (table jumps) or
//! `CORNER_EVENT_TOLERANCE` h (backlash corners); the step is taken to the
//! far end of the bracket (the state has crossed by at most that), the
//! segment / regime is switched and integration restarts. The corners thus
//! keep the RK4 order instead of the first-order error of a step that
//! straddles them. A crossing that enters and leaves within one substep
//! (grazing) is not seen; it is O(h^2) small by construction.
//!
//! # Time
//!
//! Substeps are measured from the communication point t0; the caller keeps
//! the communication time itself (t0 + H exactly, never a running sum of
//! substeps). The physics is autonomous (the mesh phase is a state), so the
//! substep time only affects where the step ends.
//!
//! The hot path allocates nothing; a non-finite state, or one beyond the
//! physical bounds (`Dynamics::unphysical`), stops the step at the last good
//! substep.
//!
//! # Work bound
//!
//! One call of [`advance`] takes at most `Settings::max_rk4_steps` RK4 steps
//! (regular substeps, event steps and the steps of event location together),
//! [`MAX_RK4_STEPS_PER_STEP`] by default; `cosim::Slave::do_step`, which
//! advances one communication step in chunks, gives each chunk what is left
//! of the step's bound. A step
//! that would need more is refused before it starts when the substep rule
//! already says so ([`check_work`]), and stopped where the count runs out
//! otherwise (a speed that grows within the step): the caller reports
//! fmi2Discard with the last good state, and the message names the substep,
//! the period that set it and the longest step that fits. The bound is a
//! count, not a clock, so results never depend on the machine.

use crate::dynamics::{Contact, DTE, DynState, Dynamics, OMEGA1, PHASE, STATE_LEN, StateVector};
use crate::model::io::Inputs;
use crate::model::params::DampingModel;
use nalgebra::SVector;

/// Substep bound as a fraction of the shortest natural period (see module docs).
pub const NATURAL_PERIOD_FRACTION: f64 = 1.0 / 40.0;

/// Event location, table jumps: final bracket width in units of the substep.
/// A jump of the force located dt late gives a local error ~ (dk/k) w dt, so
/// 1e-9 h keeps it ~1e-11 of the response at w h ~ 0.06 (well below the RK4
/// local error (w h)^5/120 ~ 6e-9).
pub const PHASE_EVENT_TOLERANCE: f64 = 1.0e-9;

/// Event location, backlash corners: the force is continuous there (delta =
/// 0 on both sides, eq. 2), only its slope jumps, so a corner located dt off
/// gives a local error ~ (w dt)^2 relative: 1e-6 h is ample.
pub const CORNER_EVENT_TOLERANCE: f64 = 1.0e-6;

/// Event location: iteration cap of the Illinois root finder (it converges
/// superlinearly; 60 halvings would already reach 1e-18 of the step).
const MAX_EVENT_ITERATIONS: usize = 60;

/// Relative change of |w1| that triggers a new substep bound (the bound is
/// inversely proportional to the speed; 5 % keeps it within 5 % of the rule).
const SPEED_BAND: f64 = 0.05;

/// Events allowed per communication step beyond the regular substeps
/// before the step is declared chattering (a safety net, not physics).
const MAX_EVENTS_PER_SUBSTEP: u64 = 8;

/// RK4 steps one communication step may take (module docs, "Work bound"):
/// 2e6, measured 0.47 s with dampingModel 0 and 0.52 s with the EHL map's
/// table (a 16.5 s step at 2000 rpm that runs into the bound, on the shared
/// 2-core machine at a load average of ~6). The default experiment's 1.5e-5
/// s steps need 2 substeps each (plus the events); a 1 s step at 2000 rpm
/// 1.2e5; the bound is a 16.7 s step at 2000 rpm with 50 teeth (8.4 us
/// substeps, the natural-period bound), a 0.5 s step at the fastest pinion
/// allowed (1e4 rad/s, 1/50 of its 12.6 us mesh period).
pub const MAX_RK4_STEPS_PER_STEP: u64 = 2_000_000;

/// Integrator settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// f_mesh: largest substep as a fraction of the mesh period.
    pub mesh_fraction: f64,
    /// f_nat: largest substep as a fraction of the shortest natural period.
    pub natural_fraction: f64,
    /// RK4 steps allowed per communication step (module docs, "Work bound").
    pub max_rk4_steps: u64,
}

impl Settings {
    pub fn new(mesh_fraction: f64) -> Settings {
        Settings {
            mesh_fraction,
            natural_fraction: NATURAL_PERIOD_FRACTION,
            max_rk4_steps: MAX_RK4_STEPS_PER_STEP,
        }
    }
}

/// Counters of one or more `advance` calls.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Statistics {
    /// Accepted substeps (including event steps).
    pub substeps: u64,
    /// Located events (segment or contact changes).
    pub events: u64,
    /// Right-hand-side evaluations.
    pub rhs_evaluations: u64,
    /// RK4 steps spent locating events.
    pub event_iterations: u64,
    /// Largest |mesh force| seen at the start of a substep \[N\] (the caller
    /// checks the end state).
    pub max_abs_mesh_force: f64,
}

/// Why `advance` stopped early: the state is valid `elapsed` seconds after t0.
#[derive(Clone, Debug, PartialEq)]
pub struct Failure {
    pub elapsed: f64,
    pub message: String,
    /// The state left the physical bounds (`Dynamics::unphysical`): the
    /// caller names the likely cause (an unstable coupling).
    pub unphysical: bool,
}

/// The largest substep at this state \[s\] (module docs).
pub fn max_substep(dynamics: &Dynamics, state: &DynState, settings: &Settings) -> f64 {
    substep_bound(dynamics, state, settings).0
}

/// The largest substep \[s\] and what sets it: the mesh period at a speed
/// \[rad/s\] (`Some(speed)`) or the shortest natural period (`None`).
fn substep_bound(dynamics: &Dynamics, state: &DynState, settings: &Settings) -> (f64, Option<f64>) {
    let (r1, _) = dynamics.base_radii();
    let (omega_nominal, _) = dynamics.nominal_speeds();
    let speed = state.y[OMEGA1].abs().max(omega_nominal.abs());
    let natural = settings.natural_fraction * dynamics.shortest_natural_period();
    if speed > 0.0 {
        let mesh = settings.mesh_fraction * dynamics.mesh().base_pitch / (r1 * speed);
        if mesh < natural {
            return (mesh, Some(speed));
        }
    }
    (natural, None)
}

/// The message of a step beyond the work bound (module docs): the substep,
/// the period that sets it and the longest step that fits.
fn work_message(
    dynamics: &Dynamics,
    state: &DynState,
    settings: &Settings,
    duration: f64,
    needed: f64,
) -> String {
    let (h, speed) = substep_bound(dynamics, state, settings);
    let why = match speed {
        Some(w) => format!(
            "maxStepMeshFraction = {} of the mesh period at |omega1| = {w:.6e} rad/s",
            settings.mesh_fraction
        ),
        None => format!(
            "{} of the shortest natural period {:.6e} s (from the mesh stiffness, youngsModulus and faceWidth, and the inertias J1, J2)",
            settings.natural_fraction,
            dynamics.shortest_natural_period()
        ),
    };
    format!(
        "a step of {duration} s needs about {needed:.3e} integrator substeps of {h:.6e} s ({why}), \
         more than the {} one fmi2DoStep may take: a step of at most {:.6e} s fits",
        settings.max_rk4_steps,
        settings.max_rk4_steps as f64 * h
    )
}

/// Refuses, before it starts, a step of `duration` \[s\] whose regular
/// substeps alone would pass the work bound after `done` RK4 steps already
/// taken in this communication step (module docs, "Work bound").
pub fn check_work(
    dynamics: &Dynamics,
    state: &DynState,
    settings: &Settings,
    duration: f64,
    done: u64,
) -> Result<(), Failure> {
    let h = max_substep(dynamics, state, settings);
    let needed = (duration / h).ceil();
    if needed.is_finite() && needed + done as f64 <= settings.max_rk4_steps as f64 {
        return Ok(());
    }
    Err(Failure {
        elapsed: 0.0,
        message: work_message(dynamics, state, settings, duration, needed),
        unphysical: false,
    })
}

/// The state as a fixed-size nalgebra vector (same storage, no copy cost).
type Vector = SVector<f64, STATE_LEN>;

/// y + a k.
#[inline]
fn axpy(y: &StateVector, a: f64, k: &StateVector) -> StateVector {
    (Vector::from(*y) + Vector::from(*k) * a).into()
}

/// One classical RK4 step (`rk4_step`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rk4Step {
    /// The state after the step.
    pub y: StateVector,
    /// Mesh force at the start of the step \[N\] (from the first stage).
    pub start_force: f64,
    /// The unloaded separations (e_A, e_B) \[m\] of the last stage (whose
    /// phase differs from the end state's by O(h^2)).
    pub end_ste: (f64, f64),
    /// Knot interval of the last stage: the next step's hint.
    pub interval: usize,
}

/// One classical RK4 step of length h in a frozen regime and segment.
/// `hint`: a knot interval near the start phase, or `None`
/// (`Dynamics::coefficients`; the result does not depend on it). Each
/// stage's interval is the hint of the next.
#[inline]
pub fn rk4_step(
    dynamics: &Dynamics,
    y: &StateVector,
    contact: Contact,
    segment: usize,
    inputs: &Inputs,
    h: f64,
    hint: Option<usize>,
) -> Rk4Step {
    // One copy per damping model, each with its model a constant
    // (`Dynamics::derivatives_as`).
    match dynamics.damping_model() {
        DampingModel::ConstantZeta => rk4_step_as(
            DampingModel::ConstantZeta,
            dynamics,
            y,
            contact,
            segment,
            inputs,
            h,
            hint,
        ),
        DampingModel::EhlPitch => rk4_step_as(
            DampingModel::EhlPitch,
            dynamics,
            y,
            contact,
            segment,
            inputs,
            h,
            hint,
        ),
        DampingModel::EhlFull => rk4_step_as(
            DampingModel::EhlFull,
            dynamics,
            y,
            contact,
            segment,
            inputs,
            h,
            hint,
        ),
    }
}

#[allow(clippy::too_many_arguments)] // rk4_step's arguments and the model
#[inline(always)]
fn rk4_step_as(
    model: DampingModel,
    dynamics: &Dynamics,
    y: &StateVector,
    contact: Contact,
    segment: usize,
    inputs: &Inputs,
    h: f64,
    hint: Option<usize>,
) -> Rk4Step {
    let rhs =
        |y: &StateVector, hint| dynamics.derivatives_as(model, y, contact, segment, inputs, hint);
    let s1 = rhs(y, hint);
    let y2 = axpy(y, h / 2.0, &s1.dy);
    let s2 = rhs(&y2, Some(s1.interval));
    let y3 = axpy(y, h / 2.0, &s2.dy);
    let s3 = rhs(&y3, Some(s2.interval));
    let y4 = axpy(y, h, &s3.dy);
    let s4 = rhs(&y4, Some(s3.interval));
    let [k1, k2, k3, k4] = [s1.dy, s2.dy, s3.dy, s4.dy].map(Vector::from);
    let out = Vector::from(*y) + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
    Rk4Step {
        y: out.into(),
        start_force: s1.mesh_force,
        end_ste: s4.ste,
        interval: s4.interval,
    }
}

/// Which event a trial end state shows, with its signed event function
/// (negative before the crossing, >= 0 after). Phase: distance beyond the
/// segment bound \[m\]; contact: distance of x beyond +-b \[m\].
#[derive(Clone, Copy, Debug, PartialEq)]
enum Event {
    /// Forward (true) or backward crossing of the segment bound.
    Phase { forward: bool },
    /// Crossing of x = +b (upper, true) or x = -b (false).
    Corner { upper: bool },
}

fn event_function(dynamics: &Dynamics, state: &DynState, y: &StateVector, event: Event) -> f64 {
    let ste = match event {
        Event::Corner { .. } => {
            dynamics
                .flank_coefficients(y[PHASE], state.segment, None, Contact::Separated)
                .1
        }
        Event::Phase { .. } => (0.0, 0.0),
    };
    event_function_with_ste(dynamics, state, y, event, ste)
}

/// `event_function` with given unloaded separations (e_A, e_B) \[m\] of the
/// drive and back flanks for the corner functions (`Dynamics::classify`:
/// drive side q - e_A > b, back side q + e_B < -b).
fn event_function_with_ste(
    dynamics: &Dynamics,
    state: &DynState,
    y: &StateVector,
    event: Event,
    (e_drive, e_back): (f64, f64),
) -> f64 {
    match event {
        Event::Phase { forward } => {
            let (lo, hi) = dynamics.segment_bounds(state.segment);
            if forward {
                y[PHASE] - hi
            } else {
                lo - y[PHASE]
            }
        }
        Event::Corner { upper } => {
            let q = y[DTE];
            let b = dynamics.half_backlash();
            // Inside the current regime the value is < 0.
            match (state.contact, upper) {
                (Contact::Drive, _) => b - (q - e_drive),
                (Contact::Back, _) => (q + e_back) + b,
                (Contact::Separated, true) => (q - e_drive) - b,
                (Contact::Separated, false) => -b - (q + e_back),
            }
        }
    }
}

/// Has `event` happened at `y`? (Drive/Back exits at >= 0, separated exits at > 0,
/// matching `Contact::classify`; forward phase exits at s >= upper bound,
/// backward ones at s < lower bound, matching `Dynamics::segment_of`.)
fn crossed(dynamics: &Dynamics, state: &DynState, y: &StateVector, event: Event) -> bool {
    crossed_value(state, event, event_function(dynamics, state, y, event))
}

fn crossed_value(state: &DynState, event: Event, g: f64) -> bool {
    match event {
        Event::Phase { forward: true } => g >= 0.0,
        Event::Phase { forward: false } => g > 0.0,
        Event::Corner { .. } => match state.contact {
            Contact::Separated => g > 0.0,
            _ => g >= 0.0,
        },
    }
}

/// The events (if any) seen at the trial end state `y`, with `ste` the e of
/// the last RK4 stage (no extra table look-up; a crossing missed because of
/// its O(h^2) phase offset is caught at the start of the next step, where
/// `locate` finds the state already across and switches at once).
fn detect(
    dynamics: &Dynamics,
    state: &DynState,
    y: &StateVector,
    ste: (f64, f64),
) -> [Option<Event>; 2] {
    let hit = |e: Event| {
        crossed_value(
            state,
            e,
            event_function_with_ste(dynamics, state, y, e, ste),
        )
    };
    let forward = Event::Phase { forward: true };
    let backward = Event::Phase { forward: false };
    let phase = if hit(forward) {
        Some(forward)
    } else if hit(backward) {
        Some(backward)
    } else {
        None
    };
    let upper = Event::Corner { upper: true };
    let lower = Event::Corner { upper: false };
    let corner = if hit(upper) {
        Some(upper)
    } else if state.contact == Contact::Separated && hit(lower) {
        Some(lower)
    } else {
        None
    };
    [phase, corner]
}

/// Locates the first time in (0, h] at which `event` happens on the RK4
/// step map; returns a time at which it has happened (at most
/// `PHASE_EVENT_TOLERANCE` / `CORNER_EVENT_TOLERANCE` h after the crossing, or where the event
/// function is within round-off of 0) and the state there.
fn locate(
    dynamics: &Dynamics,
    state: &DynState,
    inputs: &Inputs,
    event: Event,
    h: f64,
    y_end: &StateVector,
    stats: &mut Statistics,
) -> (f64, StateVector) {
    let y0 = state.y;
    if crossed(dynamics, state, &y0, event) {
        return (0.0, y0);
    }
    let (mut a, mut fa) = (0.0, event_function(dynamics, state, &y0, event));
    let (mut b, mut yb) = (h, *y_end);
    let mut fb = event_function(dynamics, state, &yb, event);
    let tol = match event {
        Event::Phase { .. } => PHASE_EVENT_TOLERANCE,
        Event::Corner { .. } => CORNER_EVENT_TOLERANCE,
    };
    let time_tol = tol * h;
    // Event-function tolerance: the same fraction of its change over the step.
    let value_tol = tol * (fb - fa).abs();
    let mut side = 0i8;
    for _ in 0..MAX_EVENT_ITERATIONS {
        if b - a <= 2.0 * time_tol || fb.abs() <= value_tol {
            break;
        }
        // Regula falsi with the Illinois halving; bisection when degenerate.
        let mut c = if fb != fa {
            b - fb * (b - a) / (fb - fa)
        } else {
            0.5 * (a + b)
        };
        if !(c > a && c < b) {
            c = 0.5 * (a + b);
        }
        // Converged from the not-yet-crossed side: nudge across the root.
        if fa.abs() <= value_tol || c - a <= time_tol {
            c = (a + time_tol).min(b);
        }
        let yc = rk4_step(dynamics, &y0, state.contact, state.segment, inputs, c, None).y;
        stats.rhs_evaluations += 4;
        stats.event_iterations += 1;
        let fc = event_function(dynamics, state, &yc, event);
        if crossed(dynamics, state, &yc, event) {
            b = c;
            yb = yc;
            fb = fc;
            if side == 1 {
                fa /= 2.0;
            }
            side = 1;
        } else {
            a = c;
            fa = fc;
            if side == -1 {
                fb /= 2.0;
            }
            side = -1;
        }
    }
    (b, yb)
}

fn all_finite(y: &StateVector) -> bool {
    y.iter().all(|v| v.is_finite())
}

/// Advances `state` by `duration` seconds with constant inputs. On failure
/// the state is the last good substep and `Failure::elapsed` says when.
pub fn advance(
    dynamics: &Dynamics,
    state: &mut DynState,
    inputs: &Inputs,
    duration: f64,
    settings: &Settings,
    stats: &mut Statistics,
) -> Result<(), Failure> {
    let mut elapsed = 0.0;
    if !(duration >= 0.0) {
        return Err(Failure {
            elapsed,
            message: format!("step size {duration} must be >= 0"),
            unphysical: false,
        });
    }
    // The work bound counts this call's RK4 steps (module docs).
    check_work(dynamics, state, settings, duration, 0)?;
    let rhs_at_entry = stats.rhs_evaluations;
    let h_first = max_substep(dynamics, state, settings);
    let regular = (duration / h_first).ceil() as u64;
    let event_budget = MAX_EVENTS_PER_SUBSTEP * (regular + 1) + 64;
    let mut events = 0u64;
    // Uniform substeps h = remaining / n, recomputed after an event or when
    // |w1| has left the band the bound was computed for.
    let mut h = 0.0;
    let mut pieces = 0.0;
    let mut speed_band = (f64::INFINITY, f64::NEG_INFINITY);
    // Knot interval of the last stage: the look-up hint of the next step.
    let mut hint = None;
    while elapsed < duration {
        let remaining = duration - elapsed;
        let speed = state.y[OMEGA1].abs();
        if pieces < 1.0 || !(speed >= speed_band.0 && speed <= speed_band.1) {
            let h_max = max_substep(dynamics, state, settings);
            if !(h_max > 0.0 && h_max.is_finite()) {
                return Err(Failure {
                    elapsed,
                    message: format!("internal step bound {h_max} s is not positive"),
                    unphysical: false,
                });
            }
            pieces = (remaining / h_max).ceil().max(1.0);
            h = remaining / pieces;
            speed_band = (speed * (1.0 - SPEED_BAND), speed * (1.0 + SPEED_BAND));
        }
        let last = pieces <= 1.0;
        if last {
            h = remaining;
        }
        let step = rk4_step(
            dynamics,
            &state.y,
            state.contact,
            state.segment,
            inputs,
            h,
            hint,
        );
        let (trial, start_force, end_ste) = (step.y, step.start_force, step.end_ste);
        hint = Some(step.interval);
        stats.rhs_evaluations += 4;
        stats.max_abs_mesh_force = stats.max_abs_mesh_force.max(start_force.abs());
        if !all_finite(&trial) {
            return Err(Failure {
                elapsed,
                message: format!(
                    "non-finite state after a substep of {h} s at {elapsed} s into the step \
                     (last finite state kept): dte = {}, omega1 = {}",
                    state.y[DTE], state.y[OMEGA1]
                ),
                unphysical: false,
            });
        }
        if let Some(what) = dynamics.unphysical(&trial) {
            return Err(Failure {
                elapsed,
                message: format!(
                    "unphysical state after a substep of {h:.3e} s at {elapsed:.6e} s into the \
                     step (the last physical state is kept): {what}"
                ),
                unphysical: true,
            });
        }
        let detected = detect(dynamics, state, &trial, end_ste);
        if detected.iter().all(|e| e.is_none()) {
            state.y = trial;
            elapsed = if last { duration } else { elapsed + h };
            pieces -= 1.0;
        } else {
            // Earliest of the (at most two) events.
            let mut best: Option<(f64, StateVector)> = None;
            for event in detected.into_iter().flatten() {
                let (tc, yc) = locate(dynamics, state, inputs, event, h, &trial, stats);
                if best.is_none_or(|(tb, _)| tc < tb) {
                    best = Some((tc, yc));
                }
            }
            let (tc, yc) = best.unwrap_or((h, trial));
            let forward_crossed = crossed(dynamics, state, &yc, Event::Phase { forward: true });
            let backward_crossed = crossed(dynamics, state, &yc, Event::Phase { forward: false });
            state.y = yc;
            if forward_crossed {
                dynamics.cross_boundary(state, true);
            } else if backward_crossed {
                dynamics.cross_boundary(state, false);
            }
            state.contact = dynamics.classify(&state.y, state.segment);
            pieces = 0.0; // a new substep after an event
            elapsed = if tc >= remaining {
                duration
            } else {
                elapsed + tc
            };
            events += 1;
            stats.events += 1;
            if events > event_budget {
                return Err(Failure {
                    elapsed,
                    message: format!(
                        "more than {event_budget} contact/mesh events in one step (chattering)"
                    ),
                    unphysical: false,
                });
            }
        }
        stats.substeps += 1;
        let used = (stats.rhs_evaluations - rhs_at_entry) / 4;
        if used > settings.max_rk4_steps && elapsed < duration {
            let needed = used as f64
                + ((duration - elapsed) / max_substep(dynamics, state, settings)).ceil();
            return Err(Failure {
                elapsed,
                message: work_message(dynamics, state, settings, duration, needed),
                unphysical: false,
            });
        }
    }
    Ok(())
}
