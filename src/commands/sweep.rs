//! Frequency response sweeps (docs/fmu.md "The frequency response command"):
//! the dynamics core of the FMU (`Dynamics` stepped by `integrator::advance`)
//! run to a steady state at each speed of a sweep, measured over whole mesh
//! cycles.
//!
//! # Steady state (a choice)
//!
//! The response is sampled stroboscopically, once per mesh period
//! T = p_b / (r_b1 Omega) at the held speed Omega: P_k = (q, v / w_ref,
//! (w1 - Omega) r_b1 / w_ref) at t = k T, with q the DTE, v its rate and
//! w_ref = min(w_mesh, w_n) (so a velocity error counts at least as much as
//! the displacement it would make at either frequency). For each candidate
//! period p = 1..`SteadyOptions::max_period` mesh cycles the cycle-to-cycle
//! change is d_k(p) = |P_k - P_(k-p)|_inf / A_k, A_k the peak-to-peak DTE of
//! the last cycle (floored at `SCALE_FLOOR`). Near a stable periodic orbit d
//! falls geometrically, d_k ~ lambda^k (lambda = the Floquet multiplier,
//! ~ exp(-zeta w_n T) for light damping), so the distance to the orbit is
//! bounded by the geometric tail d_k / (1 - lambda). lambda is estimated
//! from the data over `CONTRACTION_WINDOW` cycles (ratio of the largest d of
//! the last `CONTRACTION_BLOCK` cycles to that of the block one window
//! earlier); the point is steady when d_k / (1 - lambda) <
//! `SteadyOptions::tolerance` for the smallest such p (after
//! `SteadyOptions::min_cycles`). A point that is still changing after
//! `SteadyOptions::max_cycles` is measured anyway and reported with status
//! "cap" (chaotic, quasi-periodic or very lightly damped; "growing" in the
//! error text when the amplitude envelope still grows, `GROWTH_FACTOR`,
//! e.g. a parametric instability of the time-varying stiffness that the
//! light EHL damping alone does not bound). This needs no
//! fixed settling time: at zeta = 0.05 near resonance lambda ~ 0.73 and a
//! point settles in ~30 cycles; at the EHL film's zeta ~ 1e-3, lambda ~
//! 0.994 and it takes ~1000-1500 cycles.
//!
//! # Measurement
//!
//! Over M whole mesh cycles after the steady state (M =
//! `SteadyOptions::measure_cycles` rounded up to a multiple of the period
//! p), sampled at every integrator substep (the sampling interval is T/n,
//! n = ceil(T / h_max) with the integrator's own substep bound, so the
//! samples are the substep ends; the sweep runs at most
//! [`SWEEP_MESH_FRACTION`] of the mesh period per substep, finer than the
//! FMU's default, because a sampled peak converges only with the square of
//! the sampling interval): dte mean, RMS of its alternating part,
//! peak-to-peak; the largest |mesh force| (spring + damper, the FMU's
//! `meshForce`); the dynamic factor = that / the static mesh force T1 / r_b1;
//! the fractions of samples with contactState 0 / -1; the mean of the FMU's
//! `zeta` output (0 while separated for the EHL models); `periodic` = the
//! steady state repeats after one mesh cycle (p = 1); `period_cycles` = p.
//!
//! # Continuation
//!
//! Each point starts from the previous point's state (DTE, its rate and the
//! mesh phase), with the pinion speed set to the new one, so the branches of
//! the backlash nonlinearity are followed and the jumps between them show.
//! The pinion speed is set such that the rigid-body speed (`dynamics::drive`
//! eq. D3, on which the mesh force does not act) is the new Omega exactly,
//! and the speed-held drive keeps it there (`point_model`). The first point of a sweep (and a point
//! after a failed one) starts from the quasi-static equilibrium
//! (`Dynamics::initial_state`). With `Direction::Both` the down sweep starts
//! from the up sweep's last state.
//!
//! # EHL damping: one operating map per sweep
//!
//! For the EHL damping models the per-speed mesh tables come from one
//! operating map (`mesh::operating_map`, docs/damping.md "Operating map")
//! built over the sweep's speed range at its torque and oil temperature
//! (those two axes collapsed: `MapRange` with min == max, one node each), the
//! speed nodes log-spaced at most `operating_map::DEFAULT_SPEED_RATIO`
//! apart (500-4500 rpm: 5 nodes, ratio 1.73); each point's table is
//! `OperatingMap::table_at` at its speed (`sweep_map`, `map_mesh_model`).
//! What this changes against one direct tooth pass per speed (the former
//! path, `direct_point_models`):
//!
//! - **Accuracy.** At a map node (the first and last speed of the sweep,
//!   and every node between) the table is that node's direct pass on the
//!   map's phase grid: zeta within the table's accuracy (0.5 %,
//!   tests/sweep_map.rs). Between the nodes the damping is interpolated in
//!   ln w1 (cubic Lagrange, ln of D_n and the films): over 500-4500 rpm
//!   zeta mean, max and a1..a3 are within 0.14 %, 0.41 % and 0.18 % of a
//!   direct pass at the interval midpoints and quarter points
//!   (tests/sweep_map.rs, 3 % asserted; the map's error table of
//!   docs/damping.md has <= 0.17 % / 0.53 % rms on D_n along its speed
//!   axis). The load table (k(t), e(t), the pair loads, k_m, m_e) is the
//!   sweep torque's, exactly as before.
//! - **Cost.** A 41-speed sweep over 500-4500 rpm runs 4 tooth passes
//!   instead of 41 (benches/sweep.rs: 0.15 s CPU against 1.6-1.7 s); the
//!   interpolated table and the dynamics of one speed take < 1 ms.
//!
//! # Threads
//!
//! The points of one direction depend on each other; the map's tooth passes
//! (and the per-speed models built from it) do not, and are built on
//! `threads` threads, each by the same deterministic code whatever thread
//! builds it (the map stores each pass at its node's index): the results do
//! not depend on the thread count (bit-identical; tests/sweep_cli.rs).

use super::Report;
use crate::dynamics::drive::{DriveMode, DriveParameters};
use crate::dynamics::integrator::{Settings, Statistics, advance, max_substep};

/// The sweep's largest substep as a fraction of the mesh period (module
/// docs, "Measurement"): 1/200, or maxStepMeshFraction if that is finer.
/// Its statistics are sampled at the substep ends, and the largest value
/// of a sinusoid sampled h apart is low by up to (pi f h)^2 / 2 of its
/// amplitude: at the primary resonance (2880 Hz, 3456 rpm) 1.2e-4 with
/// 1/200 of the mesh period there (1.7 us), 2.0e-3 with the FMU's default
/// 1/50 (6.9 us).
/// The sweep's convergence with it is in docs/frequency_response.md.
pub const SWEEP_MESH_FRACTION: f64 = 1.0 / 200.0;
use crate::dynamics::{Contact, DTE, DTE_RATE, DynState, Dynamics, OMEGA1, PHASE};
use crate::gear::GearPair;
use crate::mesh::operating_map::{MapOptions, MapRange, OperatingMap, OperatingPoint};
use crate::mesh::pipeline;
use crate::model::error::{ModelError, ParamError, report};
use crate::model::io::Inputs;
use crate::model::mesh_model::MeshModel;
use crate::model::params::{DampingModel, ModelParameters, Relief, ReliefShape, STEEL_DENSITY};
use serde::Serialize;
use std::collections::VecDeque;
use std::f64::consts::PI;

/// rad/s per rpm.
const RPM: f64 = PI / 30.0;
/// 0 degC in K.
const CELSIUS_OFFSET: f64 = 273.15;
/// Floor of the amplitude scale A_k of the convergence measure \[m\] (1 pm:
/// far below any physical DTE amplitude, far above the round-off of q ~
/// 1e-5 m x 1e-16).
pub const SCALE_FLOOR: f64 = 1.0e-12;
/// Cycles between the two blocks of the contraction estimate (module docs).
pub const CONTRACTION_WINDOW: usize = 8;
/// Cycles per block of the contraction estimate (the largest d of a block
/// smooths the beating of a complex Floquet pair).
pub const CONTRACTION_BLOCK: usize = 4;
/// A period p > 1 is accepted only when the orbit's points one divisor
/// period apart differ by more than this fraction of the peak-to-peak DTE:
/// a subharmonic orbit has visibly distinct points, while a period-1 orbit
/// still settling through a flip-like transient (Floquet multiplier near -1)
/// shows a small d(2) first and must go on settling.
pub const SUBHARMONIC_SEPARATION: f64 = 1.0e-2;
/// A point at the cap whose largest cycle amplitude in the second half of
/// the settling run exceeds that of the first half by more than this factor
/// is reported as growing (a bounded chaotic or quasi-periodic response
/// keeps its envelope; 2x is far beyond its cycle-to-cycle scatter).
pub const GROWTH_FACTOR: f64 = 2.0;
/// Samples per mesh cycle while settling (for the amplitude scale A_k only;
/// the substeps are the integrator's own): 16 samples catch the
/// peak-to-peak of the mesh harmonic within 1 - cos(pi/16) = 2 %.
const SETTLE_SAMPLES: usize = 16;

/// Sweep direction of one point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Direction {
    Up,
    Down,
}

impl Direction {
    pub fn name(self) -> &'static str {
        match self {
            Direction::Up => "up",
            Direction::Down => "down",
        }
    }
}

/// Which sweeps to run (`--direction up|down|both`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Directions {
    Up,
    Down,
    /// Up, then down starting from the up sweep's last state.
    Both,
}

impl Directions {
    pub fn name(self) -> &'static str {
        match self {
            Directions::Up => "up",
            Directions::Down => "down",
            Directions::Both => "both",
        }
    }

    fn list(self) -> &'static [Direction] {
        match self {
            Directions::Up => &[Direction::Up],
            Directions::Down => &[Direction::Down],
            Directions::Both => &[Direction::Up, Direction::Down],
        }
    }
}

/// The steady-state criterion and the measurement (module docs).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SteadyOptions {
    /// Bound on the estimated distance to the periodic orbit, relative to
    /// the peak-to-peak DTE.
    pub tolerance: f64,
    /// Mesh cycles run before the criterion is tested (at least
    /// CONTRACTION_WINDOW + CONTRACTION_BLOCK + max_period are needed).
    pub min_cycles: usize,
    /// Cap on the settling cycles; reached = status "cap".
    pub max_cycles: usize,
    /// Mesh cycles measured after the steady state.
    pub measure_cycles: usize,
    /// Longest period tested, in mesh cycles.
    pub max_period: usize,
}

impl Default for SteadyOptions {
    /// tolerance 1e-4 (amplitudes to 0.01 %, far inside the 2 % of the
    /// linear validation); cap 5000 cycles (the EHL film's zeta ~ 1e-3 at
    /// resonance needs ~1500 from a nearby state: ln(1e4) / (2 pi zeta));
    /// 10 measured cycles; periods up to 4 cycles (the period-2 orbits of
    /// the backlash oscillator, docs/validation.md sec. 4: case B at W = 1.6, and a margin).
    fn default() -> Self {
        SteadyOptions {
            tolerance: 1.0e-4,
            min_cycles: 24,
            max_cycles: 5000,
            measure_cycles: 10,
            max_period: 4,
        }
    }
}

impl SteadyOptions {
    fn check(&self) -> Result<(), ParamError> {
        let bad = |field, value, allowed: String| {
            Err(ParamError {
                field,
                value,
                allowed,
            })
        };
        if !(self.tolerance > 0.0 && self.tolerance < 1.0) {
            return bad("--tolerance", self.tolerance, "0 < tolerance < 1".into());
        }
        if self.max_period == 0 || self.measure_cycles == 0 {
            return bad(
                "--measure-cycles",
                self.measure_cycles as f64,
                format!(">= 1 (and the longest period {} >= 1)", self.max_period),
            );
        }
        if self.max_cycles < self.min_cycles {
            return bad(
                "--max-cycles",
                self.max_cycles as f64,
                format!(
                    ">= {} (the cycles the criterion needs first)",
                    self.min_cycles
                ),
            );
        }
        Ok(())
    }

    /// Cycles of history the criterion needs.
    fn history(&self) -> usize {
        CONTRACTION_WINDOW + CONTRACTION_BLOCK + self.max_period
    }
}

/// One operating point of a sweep: the dynamics at one held speed (its
/// nominal speed) with their inputs and settings.
#[derive(Clone, Debug)]
pub struct PointModel {
    pub dynamics: Dynamics,
    pub inputs: Inputs,
    pub settings: Settings,
    /// Static mesh force the dynamic factor refers to \[N\].
    pub static_force: f64,
}

impl PointModel {
    /// The held pinion speed Omega \[rad/s\] (the nominal speed of the dynamics).
    pub fn speed(&self) -> f64 {
        self.dynamics.nominal_speeds().0
    }

    /// Mesh frequency r_b1 Omega / p_b \[Hz\].
    pub fn mesh_frequency(&self) -> f64 {
        let (r1, _) = self.dynamics.base_radii();
        r1 * self.speed().abs() / self.dynamics.mesh().base_pitch
    }
}

/// How a point ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum PointStatus {
    /// The steady-state criterion was met.
    Steady,
    /// `max_cycles` reached without meeting it; measured anyway.
    Cap,
    /// The integration failed (see `error`); no measurement.
    Failed,
}

/// One point of the sweep (docs/fmu.md), SI units; the measured fields are
/// null for a failed point.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepPoint {
    pub direction: Direction,
    pub speed_rpm: f64,
    pub mesh_frequency: f64,
    pub dte_mean: Option<f64>,
    pub dte_rms: Option<f64>,
    pub dte_pp: Option<f64>,
    pub force_max: Option<f64>,
    pub dynamic_factor: Option<f64>,
    pub separation_fraction: Option<f64>,
    pub backside_fraction: Option<f64>,
    pub zeta_mean: Option<f64>,
    pub periodic: bool,
    /// Period of the steady state in mesh cycles (null: none found within the cap).
    pub period_cycles: Option<usize>,
    /// Peak-to-peak of x = dte - ste, the relative displacement of eq. (2) \[m\].
    pub relative_displacement_pp: Option<f64>,
    /// Mesh cycles run before the measurement.
    pub settle_cycles: usize,
    /// Estimated distance to the steady state at the end of settling (module docs).
    pub residual: Option<f64>,
    pub status: PointStatus,
    /// Why the point failed, or why it did not settle.
    pub error: Option<String>,
}

/// The stroboscopic convergence test of the module docs.
struct Convergence {
    /// Poincare points P_k, newest last.
    points: VecDeque<[f64; 3]>,
    /// d_k(p) for p = 1..=max_period, newest last.
    changes: Vec<VecDeque<f64>>,
    history: usize,
}

impl Convergence {
    fn new(opts: &SteadyOptions) -> Self {
        Convergence {
            points: VecDeque::new(),
            changes: vec![VecDeque::new(); opts.max_period],
            history: opts.history(),
        }
    }

    fn push(&mut self, point: [f64; 3], scale: f64) {
        self.points.push_back(point);
        if self.points.len() > self.history + 1 {
            self.points.pop_front();
        }
        let n = self.points.len();
        for (i, changes) in self.changes.iter_mut().enumerate() {
            let p = i + 1;
            if n > p {
                let (a, b) = (&self.points[n - 1], &self.points[n - 1 - p]);
                let d = (0..3).map(|j| (a[j] - b[j]).abs()).fold(0.0, f64::max) / scale;
                changes.push_back(d);
                if changes.len() > self.history {
                    changes.pop_front();
                }
            }
        }
    }

    /// The estimated distance to a period-p orbit, if enough history.
    fn residual(&self, p: usize) -> Option<f64> {
        let d = &self.changes[p - 1];
        let need = CONTRACTION_WINDOW + CONTRACTION_BLOCK;
        if d.len() < need {
            return None;
        }
        let n = d.len();
        let block_max = |end: usize| {
            (end - CONTRACTION_BLOCK..end)
                .map(|i| d[i])
                .fold(0.0, f64::max)
        };
        let recent = block_max(n);
        let earlier = block_max(n - CONTRACTION_WINDOW);
        if recent == 0.0 {
            return Some(0.0);
        }
        if earlier.is_nan() || earlier <= 0.0 {
            return Some(f64::INFINITY);
        }
        let lambda = (recent / earlier).powf(1.0 / CONTRACTION_WINDOW as f64);
        if lambda >= 1.0 {
            Some(f64::INFINITY)
        } else {
            Some(recent / (1.0 - lambda))
        }
    }

    /// The smallest period whose residual is below `tol`, and the residual
    /// of period 1 (or the best one) for the report.
    fn steady(&self, tol: f64) -> (Option<usize>, Option<f64>) {
        let mut best: Option<f64> = None;
        let recent = |q: usize| {
            let d = &self.changes[q - 1];
            d.iter()
                .rev()
                .take(CONTRACTION_BLOCK)
                .fold(0.0, |a: f64, &b| a.max(b))
        };
        for p in 1..=self.changes.len() {
            if (1..p).any(|q| p % q == 0 && recent(q) <= SUBHARMONIC_SEPARATION) {
                continue;
            }
            let r = self.residual(p);
            if let Some(r) = r {
                best = Some(best.map_or(r, |b: f64| b.min(r)));
                if r < tol {
                    return (Some(p), Some(r));
                }
            }
        }
        (None, best)
    }
}

/// Running statistics of the measured cycles.
#[derive(Default)]
struct Measure {
    /// The DTE samples \[m\].
    dte: Vec<f64>,
    x_min: f64,
    x_max: f64,
    force_max: f64,
    separated: usize,
    back: usize,
    zeta_sum: f64,
}

impl Measure {
    fn new() -> Self {
        Measure {
            x_min: f64::INFINITY,
            x_max: f64::NEG_INFINITY,
            ..Default::default()
        }
    }
}

/// Runs one point to its steady state from `start` and measures it; returns
/// the point and the end state (`None` after a failure).
pub fn run_point(
    model: &PointModel,
    direction: Direction,
    start: DynState,
    opts: &SteadyOptions,
) -> (SweepPoint, Option<DynState>) {
    let d = &model.dynamics;
    let omega = model.speed();
    let f_mesh = model.mesh_frequency();
    // Failed until measured.
    let mut point = failed_point(direction, omega / RPM, f_mesh, String::new());
    point.error = None;
    if !(f_mesh > 0.0 && f_mesh.is_finite()) {
        point.error = Some(format!(
            "pinion speed {omega} rad/s gives no mesh period (a sweep needs a speed > 0)"
        ));
        return (point, None);
    }
    if let Err(e) = opts.check() {
        point.error = Some(e.to_string());
        return (point, None);
    }
    let period = 1.0 / f_mesh;
    let (r1, _) = d.base_radii();
    let omega_n = 2.0 * PI / d.shortest_natural_period();
    let w_ref = (2.0 * PI * f_mesh).min(omega_n);
    let mut state = start;
    let mut stats = Statistics::default();
    let mut time = 0.0;
    let fail = |point: &mut SweepPoint, msg: String, time: f64| {
        point.error = Some(format!(
            "integration failed {time:.6e} s into the point: {msg}"
        ));
    };
    // Settling: whole mesh cycles, SETTLE_SAMPLES chunks each.
    let chunk = period / SETTLE_SAMPLES as f64;
    let mut conv = Convergence::new(opts);
    let mut found: Option<usize> = None;
    let mut residual = None;
    let mut cycles = 0usize;
    // Peak-to-peak DTE of every settling cycle (for the growth report).
    let mut amplitudes: Vec<f64> = Vec::new();
    while cycles < opts.max_cycles {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for _ in 0..SETTLE_SAMPLES {
            if let Err(e) = advance(
                d,
                &mut state,
                &model.inputs,
                chunk,
                &model.settings,
                &mut stats,
            ) {
                fail(&mut point, e.message, time + e.elapsed);
                point.settle_cycles = cycles;
                return (point, None);
            }
            time += chunk;
            lo = lo.min(state.y[DTE]);
            hi = hi.max(state.y[DTE]);
        }
        cycles += 1;
        amplitudes.push(hi - lo);
        let y = &state.y;
        conv.push(
            [
                y[DTE],
                y[DTE_RATE] / w_ref,
                (y[OMEGA1] - omega) * r1 / w_ref,
            ],
            (hi - lo).max(SCALE_FLOOR),
        );
        if cycles >= opts.min_cycles {
            let (p, r) = conv.steady(opts.tolerance);
            residual = r;
            if p.is_some() {
                found = p;
                break;
            }
        }
    }
    point.settle_cycles = cycles;
    point.residual = residual;
    point.period_cycles = found;
    point.periodic = found == Some(1);
    point.status = if found.is_some() {
        PointStatus::Steady
    } else {
        // Growth of the largest cycle amplitude from the first to the second
        // half of the settling run (module docs, "Steady state").
        let half = amplitudes.len() / 2;
        let peak = |a: &[f64]| a.iter().fold(0.0, |m: f64, &v| m.max(v));
        let growth = peak(&amplitudes[half..]) / peak(&amplitudes[..half]).max(SCALE_FLOOR);
        let why = if growth > GROWTH_FACTOR {
            format!(
                "the DTE peak-to-peak grew {growth:.1}x from the first to the second half: \
                 an unbounded (e.g. parametric) growth, not a steady state"
            )
        } else {
            "chaotic, quasi-periodic or too lightly damped".to_string()
        };
        point.error = Some(format!(
            "no steady state within {} mesh cycles (estimated residual {:.2e} > tolerance \
             {:.1e}); {why}; measured anyway",
            opts.max_cycles,
            residual.unwrap_or(f64::INFINITY),
            opts.tolerance
        ));
        PointStatus::Cap
    };
    // Measurement over whole periods, one sample per integrator substep.
    let p = found.unwrap_or(1);
    let measured = opts.measure_cycles.div_ceil(p) * p;
    let h_max = max_substep(d, &state, &model.settings);
    let per_cycle = (period / h_max).ceil().max(1.0) as usize;
    let dt = period / per_cycle as f64;
    let mut m = Measure::new();
    m.dte.reserve(measured * per_cycle);
    for _ in 0..measured * per_cycle {
        if let Err(e) = advance(
            d,
            &mut state,
            &model.inputs,
            dt,
            &model.settings,
            &mut stats,
        ) {
            fail(&mut point, e.message, time + e.elapsed);
            point.status = PointStatus::Failed;
            return (point, None);
        }
        time += dt;
        let out = d.outputs(time, &state, &model.inputs);
        let q = out.dte;
        let x = q - out.ste;
        m.dte.push(q);
        m.x_min = m.x_min.min(x);
        m.x_max = m.x_max.max(x);
        m.force_max = m.force_max.max(out.mesh_force.abs());
        match state.contact {
            Contact::Separated => m.separated += 1,
            Contact::Back => m.back += 1,
            Contact::Drive => {}
        }
        m.zeta_sum += out.zeta;
    }
    let n = m.dte.len() as f64;
    let mean = m.dte.iter().sum::<f64>() / n;
    let rms = (m.dte.iter().map(|q| (q - mean).powi(2)).sum::<f64>() / n).sqrt();
    let (lo, hi) = m
        .dte
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &q| {
            (a.min(q), b.max(q))
        });
    point.dte_mean = Some(mean);
    point.dte_rms = Some(rms);
    point.dte_pp = Some(hi - lo);
    point.relative_displacement_pp = Some(m.x_max - m.x_min);
    point.force_max = Some(m.force_max);
    point.dynamic_factor = Some(m.force_max / model.static_force);
    point.separation_fraction = Some(m.separated as f64 / n);
    point.backside_fraction = Some(m.back as f64 / n);
    point.zeta_mean = Some(m.zeta_sum / n);
    (point, Some(state))
}

/// The state `prev` carried to the dynamics `next` (module docs,
/// "Continuation"): DTE, rate, mesh phase and the drive's twist kept, the
/// pinion speed set so that the rigid-body speed W (`dynamics::drive`,
/// eq. D3) is the new held speed Omega: w1 - W depends on the LOA velocity
/// v only (w1 - W = J2 v / (r2^2 (J1/r1 + J2 r1/r2^2))), so
/// w1 = Omega + (w1 - W) of the carried state.
pub fn carry_state(prev: &DynState, next: &Dynamics) -> DynState {
    let mut s = *prev;
    let (omega, _) = next.nominal_speeds();
    let (r1, r2) = next.base_radii();
    let w1 = s.y[OMEGA1];
    let w2 = (r1 * w1 - s.y[DTE_RATE]) / r2;
    s.y[OMEGA1] = omega + (w1 - next.drive().rigid_body_speed(w1, w2));
    s.segment = next.segment_of(s.y[PHASE], omega >= 0.0);
    s.contact = next.classify(&s.y, s.segment);
    s
}

/// Runs the sweeps over `models` (given in increasing speed): up in the
/// given order, down in reverse, each point from the previous one's state
/// (module docs). `progress(done, total, point)` is called after each point.
pub fn sweep_models(
    models: &[PointModel],
    directions: Directions,
    opts: &SteadyOptions,
    progress: &(dyn Fn(usize, usize, &SweepPoint) + Sync),
) -> Vec<SweepPoint> {
    let entries: Vec<Entry> = models
        .iter()
        .map(|model| Entry::Model {
            model,
            rpm: model.speed() / RPM,
        })
        .collect();
    sweep_entries(&entries, directions, opts, progress)
}

/// A speed of the sweep: its model, or why it could not be built.
enum Entry<'a> {
    /// `rpm`: the speed as reported (the grid value, exact).
    Model { model: &'a PointModel, rpm: f64 },
    Failed {
        rpm: f64,
        mesh_frequency: f64,
        reason: String,
    },
}

fn sweep_entries(
    entries: &[Entry],
    directions: Directions,
    opts: &SteadyOptions,
    progress: &(dyn Fn(usize, usize, &SweepPoint) + Sync),
) -> Vec<SweepPoint> {
    let total = entries.len() * directions.list().len();
    let mut out = Vec::with_capacity(total);
    let mut carried: Option<DynState> = None;
    for &direction in directions.list() {
        let order: Vec<&Entry> = match direction {
            Direction::Up => entries.iter().collect(),
            Direction::Down => entries.iter().rev().collect(),
        };
        for entry in order {
            let point = match entry {
                Entry::Model { model, rpm } => {
                    let start = match &carried {
                        Some(s) => carry_state(s, &model.dynamics),
                        None => model.dynamics.initial_state(&model.inputs, 0.0),
                    };
                    let (mut point, end) = run_point(model, direction, start, opts);
                    point.speed_rpm = *rpm;
                    carried = end;
                    point
                }
                Entry::Failed {
                    rpm,
                    mesh_frequency,
                    reason,
                } => {
                    carried = None;
                    failed_point(direction, *rpm, *mesh_frequency, reason.clone())
                }
            };
            out.push(point);
            progress(out.len(), total, &out[out.len() - 1]);
        }
    }
    out
}

/// ISO 6336-1 method B main resonance of the pair (docs/fmu.md
/// `iso_resonance_speed_rpm`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct IsoResonance {
    /// Mean mesh stiffness c_gamma_alpha per unit face width \[N/m^2\].
    pub c_gamma_alpha: f64,
    /// Reduced mass per unit face width m_red \[kg/m\].
    pub reduced_mass: f64,
    /// n_E1 \[rpm\].
    pub speed_rpm: f64,
    /// The mesh frequency at n_E1, sqrt(c_gamma_alpha / m_red) / (2 pi) \[Hz\].
    pub mesh_frequency: f64,
}

/// ISO 6336-1 method B: n_E1 = 30000/(pi z1) sqrt(c_gamma_alpha / m_red)
/// \[rpm\] with c_gamma_alpha \[N/(mm um)\] and m_red \[kg/mm\], i.e. in SI
/// n_E1 = 60/(2 pi z1) sqrt(c_gamma_alpha / m_red) with both per metre of
/// face width. The reduced mass of the two gear bodies on the base circle,
/// m_red = m1 m2 / (m1 + m2), m_i = rho pi d_mi^4 (1 - q_i^4) / (8 d_bi^2),
/// d_m = (d_a + d_f)/2 the mean diameter, q = d_bore / d_m (ISO 6336-1
/// method B for ring gears; q = 0 gives ISO's solid-gear formula
/// pi rho u^2 d_m1^4 / (8 (u^2 + 1) d_b1^2)). c_gamma_alpha from
/// `gear::iso6336` (ISO's c' (0.75 eps_alpha + 0.25), C_M = 0.8, C_R = 1,
/// C_B from the actual dedendum). Not applied: ISO's low-load reduction of
/// c' below F_t / b = 100 N/mm. Density: `params::STEEL_DENSITY`.
pub fn iso_resonance(params: &ModelParameters) -> Result<IsoResonance, ModelError> {
    let gears = GearPair::new(params)?;
    let iso = crate::gear::iso6336(&gears);
    let body = |g: &crate::gear::Gear| {
        let dm = g.outside_radius + g.root_radius;
        let db = 2.0 * g.base_radius;
        let q = 2.0 * g.bore_radius / dm;
        STEEL_DENSITY * PI * dm.powi(4) * (1.0 - q.powi(4)) / (8.0 * db * db)
    };
    let (m1, m2) = (body(&gears.pinion), body(&gears.gear));
    let reduced_mass = m1 * m2 / (m1 + m2);
    let omega = (iso.mesh / reduced_mass).sqrt();
    Ok(IsoResonance {
        c_gamma_alpha: iso.mesh,
        reduced_mass,
        speed_rpm: 60.0 * omega / (2.0 * PI * gears.pinion.teeth as f64),
        mesh_frequency: omega / (2.0 * PI),
    })
}

/// A sweep of the pair of `base` (by default the LK2011 example,
/// `ModelParameters::default`) in the command line's units.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepConditions {
    /// The pair, its lubricant and every parameter the sweep does not set
    /// itself (it sets nominalSpeed, T1, oilTemperature, dampingModel,
    /// zetaConstant, the drive, and the tip reliefs when `tip_relief` > 0).
    pub base: ModelParameters,
    pub from_rpm: f64,
    pub to_rpm: f64,
    pub steps: usize,
    pub torque_nm: f64,
    pub oil_temp_c: f64,
    pub model: DampingModel,
    /// Damping ratio of `DampingModel::ConstantZeta`.
    pub zeta: f64,
    pub directions: Directions,
    /// Tip relief of both gears \[m\] (0 = none; module docs of `tip_relief`).
    pub tip_relief: f64,
    pub steady: SteadyOptions,
    /// Threads for the per-speed mesh models (>= 1).
    pub threads: usize,
}

impl Default for SweepConditions {
    fn default() -> Self {
        SweepConditions {
            base: ModelParameters::default(),
            from_rpm: 500.0,
            to_rpm: 4500.0,
            steps: 41,
            torque_nm: 300.0,
            oil_temp_c: 50.0,
            model: DampingModel::EhlFull,
            zeta: 0.05,
            directions: Directions::Both,
            tip_relief: 0.0,
            steady: SteadyOptions::default(),
            threads: 1,
        }
    }
}

/// The linear tip relief of amount `amount` \[m\] on both gears, starting at
/// the highest (pinion) and lowest (gear) point of single tooth contact, so
/// the relief covers the double-contact zone at each tip ("short" relief;
/// gear::modifications M1).
pub fn tip_relief(params: &mut ModelParameters, amount: f64) -> Result<(), ModelError> {
    if amount == 0.0 {
        return Ok(());
    }
    let g = GearPair::new(params)?;
    params.tip_relief1 = Relief {
        amount,
        start_roll_angle: g.pinion.roll_angle(g.hpstc),
        shape: ReliefShape::Linear,
    };
    params.tip_relief2 = Relief {
        amount,
        start_roll_angle: g.gear.roll_angle(g.line_of_action_length - g.lpstc),
        shape: ReliefShape::Linear,
    };
    Ok(())
}

impl SweepConditions {
    /// The pinion speeds of the sweep \[rpm\], increasing.
    pub fn speeds_rpm(&self) -> Vec<f64> {
        if self.steps <= 1 {
            return vec![self.from_rpm];
        }
        let n = (self.steps - 1) as f64;
        // (a (n - i) + b i) / n: exact at both ends and at round grid values.
        (0..self.steps)
            .map(|i| (self.from_rpm * (n - i as f64) + self.to_rpm * i as f64) / n)
            .collect()
    }

    /// The model parameters at pinion speed `rpm` (the pair of `base` at
    /// the sweep's torque, oil temperature, damping and tip relief).
    pub fn parameters(&self, rpm: f64) -> Result<ModelParameters, ModelError> {
        let mut p = ModelParameters {
            nominal_speed: rpm * RPM,
            nominal_torque: self.torque_nm,
            oil_temperature: self.oil_temp_c + CELSIUS_OFFSET,
            damping_model: self.model,
            zeta_constant: self.zeta,
            ..self.base.clone()
        };
        tip_relief(&mut p, self.tip_relief)?;
        Ok(p)
    }

    /// The arguments' ranges (errors name the command-line flag).
    fn check(&self) -> Result<(), ParamError> {
        let bad = |field, value, allowed: String| {
            Err(ParamError {
                field,
                value,
                allowed,
            })
        };
        if !(self.from_rpm > 0.0 && self.from_rpm.is_finite()) {
            return bad("--from-rpm", self.from_rpm, "a finite speed > 0 rpm".into());
        }
        if !(self.to_rpm >= self.from_rpm && self.to_rpm.is_finite()) {
            return bad(
                "--to-rpm",
                self.to_rpm,
                format!("finite and >= --from-rpm = {}", self.from_rpm),
            );
        }
        if self.steps == 0 {
            return bad("--steps", 0.0, ">= 1".into());
        }
        if self.steps > 1 && self.to_rpm == self.from_rpm {
            return bad(
                "--steps",
                self.steps as f64,
                "1 when --to-rpm = --from-rpm".into(),
            );
        }
        if !(self.torque_nm > 0.0 && self.torque_nm.is_finite()) {
            return bad(
                "--torque",
                self.torque_nm,
                "a finite driving pinion torque > 0 N m".into(),
            );
        }
        if !(self.zeta >= 0.0 && self.zeta.is_finite()) {
            return bad("--zeta", self.zeta, "a finite number >= 0".into());
        }
        if !(self.tip_relief >= 0.0 && self.tip_relief.is_finite()) {
            return bad(
                "--tip-relief",
                self.tip_relief * 1e6,
                "a finite amount >= 0 um".into(),
            );
        }
        if self.threads == 0 {
            return bad("--threads", 0.0, ">= 1".into());
        }
        self.steady.check()
    }

    /// The parameters at the first speed, checked through the lubricant for
    /// the EHL models (an oil temperature outside the data is an argument
    /// error, not a failure of every point).
    fn check_model(&self) -> Result<ModelParameters, ModelError> {
        let p = self.parameters(self.from_rpm)?;
        if self.model != DampingModel::ConstantZeta {
            crate::lubricant::Lubricant::from_params(&p)?;
        }
        Ok(p)
    }
}

/// Builds the point model at `rpm` from its mesh model `mesh` (the load
/// table of the sweep torque with, for the EHL models, the damping fields at
/// this speed): the speed-held drive (`dynamics::drive`, default f_d =
/// 20 Hz, zeta_d = 1/sqrt 2) with reference speed Omega and the
/// feed-forward torque T1 = torque, the load T2 = T1 r_b2 / r_b1. The drive
/// acts on the rigid-body speed only (not on the mesh mode) and makes up the
/// mean traction losses of the EHL models, so the pair stays at Omega.
pub fn point_model(
    c: &SweepConditions,
    rpm: f64,
    mesh: MeshModel,
) -> Result<PointModel, ModelError> {
    let mut p = c.parameters(rpm)?;
    p.drive = DriveParameters {
        mode: DriveMode::SpeedHeld,
        ..DriveParameters::default()
    };
    let (r1, r2) = (mesh.base_radius1, mesh.base_radius2);
    let dynamics = Dynamics::new(&p, mesh)?;
    Ok(PointModel {
        dynamics,
        inputs: Inputs {
            t1: c.torque_nm,
            t2: c.torque_nm * r2 / r1,
            reference_speed: rpm * RPM,
            // loadMode 0 (torque): the flange inputs are unused.
            flange_angle: 0.0,
            flange_speed: rpm * RPM * r1 / r2,
            oil_temperature: p.oil_temperature,
        },
        settings: Settings::new(p.max_step_mesh_fraction.min(SWEEP_MESH_FRACTION)),
        static_force: c.torque_nm / r1,
    })
}

/// The operating map of an EHL sweep (module docs, "EHL damping"): the
/// sweep's speed range, its torque and oil temperature (those two axes
/// collapsed to one node), the default node spacing
/// (`MapOptions::default`: neighbouring speed nodes at most
/// `operating_map::DEFAULT_SPEED_RATIO` apart), the tooth-pass options of
/// the sweep's parameters, built on `c.threads` threads (bit-identical for
/// any number).
pub fn sweep_map(c: &SweepConditions) -> Result<OperatingMap, ModelError> {
    let speeds = c.speeds_rpm();
    let params = c.parameters(speeds[0])?;
    let (torque, temperature) = (c.torque_nm, params.oil_temperature);
    let range = MapRange {
        speed: (speeds[0] * RPM, speeds[speeds.len() - 1] * RPM),
        torque: (torque, torque),
        oil_temperature: (temperature, temperature),
    };
    let options = MapOptions {
        threads: c.threads,
        pass: pipeline::pass_options(&params),
        ..MapOptions::default()
    };
    Ok(OperatingMap::build(&params, &range, &options)?)
}

/// The mesh model at `rpm` from the map: `base` (the load table at the
/// sweep torque: its geometry, k_m of eq. L5 and m_e) with the map's
/// interpolated table at (rpm, torque, oil temperature). The map's table
/// has the load table's k(t), e(t) and loads (its torque is a node) on the
/// map's phase grid, with D_n, F_sn, F_rn, film and max eta* interpolated
/// in speed.
pub fn map_mesh_model(
    c: &SweepConditions,
    map: &OperatingMap,
    base: &MeshModel,
    rpm: f64,
) -> MeshModel {
    let op = OperatingPoint {
        speed: rpm * RPM,
        torque: c.torque_nm,
        oil_temperature: c.oil_temp_c + CELSIUS_OFFSET,
    };
    // The range is the sweep's own: no speed of the sweep is clamped.
    let (table, reverse, _) = map.tables_at(&op);
    MeshModel {
        table,
        reverse_table: Some(reverse),
        ..base.clone()
    }
}

/// The mesh model at `rpm` from a direct tooth pass at that speed
/// (`pipeline::initialize`: what the map approximates; the sweep's former
/// path, kept as the reference for tests/sweep_map.rs and benches/sweep.rs).
pub fn direct_mesh_model(c: &SweepConditions, rpm: f64) -> Result<MeshModel, ModelError> {
    Ok(pipeline::initialize(&c.parameters(rpm)?)?.mesh)
}

/// `f(i)` for i in 0..n on `threads` threads (round robin by index), each
/// result at its index; a panicked worker leaves its slots as `panicked`.
fn on_threads<T: Clone + Send>(
    n: usize,
    threads: usize,
    panicked: T,
    f: &(dyn Fn(usize) -> T + Sync),
) -> Vec<T> {
    let threads = threads.min(n).max(1);
    let mut slots: Vec<Option<T>> = vec![None; n];
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                scope.spawn(move || {
                    (t..n)
                        .step_by(threads)
                        .map(|i| (i, f(i)))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        for list in handles.into_iter().filter_map(|h| h.join().ok()) {
            for (i, m) in list {
                slots[i] = Some(m);
            }
        }
    });
    slots
        .into_iter()
        .map(|s| s.unwrap_or_else(|| panicked.clone()))
        .collect()
}

/// The point models of all speeds (module docs, "EHL damping"): for
/// ConstantZeta the one load table; for the EHL models the tables of one
/// operating map over the sweep's speeds (`sweep_map`, `map_mesh_model`).
/// A speed whose model cannot be built gets the reason (the error chain as
/// one line); if the map cannot be built, every speed gets the map's error.
pub fn point_models(c: &SweepConditions) -> Result<Vec<Result<PointModel, String>>, ModelError> {
    let speeds = c.speeds_rpm();
    let base = pipeline::initialize(&ModelParameters {
        damping_model: DampingModel::ConstantZeta,
        ..c.parameters(speeds[0])?
    })?
    .mesh;
    let map = if c.model == DampingModel::ConstantZeta {
        None
    } else {
        match sweep_map(c) {
            Ok(map) => Some(map),
            Err(e) => {
                let reason = format!("operating map: {}", report(&e));
                return Ok(speeds.iter().map(|_| Err(reason.clone())).collect());
            }
        }
    };
    let build = |i: usize| {
        let mesh = match &map {
            Some(map) => map_mesh_model(c, map, &base, speeds[i]),
            None => base.clone(),
        };
        point_model(c, speeds[i], mesh).map_err(|e| report(&e))
    };
    Ok(on_threads(
        speeds.len(),
        c.threads,
        Err("the mesh model build panicked".to_string()),
        &build,
    ))
}

/// The point models of all speeds with the EHL damping of a direct tooth
/// pass at each speed (`direct_mesh_model`, on `c.threads` threads): the
/// reference the map's models are measured against (tests, benches/sweep.rs).
pub fn direct_point_models(
    c: &SweepConditions,
) -> Result<Vec<Result<PointModel, String>>, ModelError> {
    let speeds = c.speeds_rpm();
    let build = |i: usize| {
        direct_mesh_model(c, speeds[i])
            .and_then(|mesh| point_model(c, speeds[i], mesh))
            .map_err(|e| report(&e))
    };
    Ok(on_threads(
        speeds.len(),
        c.threads,
        Err("the mesh model build panicked".to_string()),
        &build,
    ))
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepConditionsJson {
    pub torque_nm: f64,
    pub oil_temp_c: f64,
    pub model: &'static str,
    pub zeta: Option<f64>,
    pub from_rpm: f64,
    pub to_rpm: f64,
    pub steps: usize,
    pub direction: &'static str,
    pub tip_relief: f64,
}

/// Mesh data of the sweep's pair (at the sweep torque).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepMeshJson {
    pub mean_stiffness: f64,
    pub equivalent_mass: f64,
    pub contact_ratio: f64,
    pub backlash: f64,
    pub static_force: f64,
    /// Pinion speed at which f_mesh = f_n \[rpm\].
    pub natural_frequency_speed_rpm: f64,
}

/// The JSON object of `gearpair sweep` (docs/fmu.md), SI units.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepReport {
    pub conditions: SweepConditionsJson,
    /// f_n = sqrt(k_m / m_e) / (2 pi) \[Hz\] (the FMU's naturalFrequency).
    pub natural_frequency: f64,
    /// ISO 6336-1 method B n_E1 \[rpm\].
    pub iso_resonance_speed_rpm: f64,
    pub iso: IsoResonance,
    pub mesh: SweepMeshJson,
    pub steady_state: SteadyOptions,
    pub points: Vec<SweepPoint>,
}

/// The name of a damping model on the command line.
pub fn model_flag(model: DampingModel) -> &'static str {
    match model {
        DampingModel::ConstantZeta => "const",
        DampingModel::EhlPitch => "pitch",
        DampingModel::EhlFull => "full",
    }
}

/// Runs the sweep of the example pair (module docs). A point whose mesh
/// model cannot be built, or whose integration fails, is reported in the
/// points with its reason; the sweep goes on (the next point starts from
/// the quasi-static equilibrium). Errors: bad conditions, or a pair whose
/// geometry is invalid.
pub fn run_sweep(
    c: &SweepConditions,
    progress: &(dyn Fn(usize, usize, &SweepPoint) + Sync),
) -> Result<SweepReport, ModelError> {
    c.check()?;
    let speeds = c.speeds_rpm();
    let p0 = c.check_model()?;
    let reference = crate::gear::mesh_model(&GearPair::new(&p0)?, &p0)?;
    let iso = iso_resonance(&p0)?;
    let models = point_models(c)?;
    let f_mesh_per_rpm = reference.base_radius1 * RPM / reference.base_pitch;
    let entries: Vec<Entry> = models
        .iter()
        .zip(&speeds)
        .map(|(m, &rpm)| match m {
            Ok(model) => Entry::Model { model, rpm },
            Err(e) => Entry::Failed {
                rpm,
                mesh_frequency: rpm * f_mesh_per_rpm,
                reason: format!("mesh model: {e}"),
            },
        })
        .collect();
    let points = sweep_entries(&entries, c.directions, &c.steady, progress);
    let f_n = (reference.mean_stiffness / reference.equivalent_mass).sqrt() / (2.0 * PI);
    Ok(SweepReport {
        conditions: SweepConditionsJson {
            torque_nm: c.torque_nm,
            oil_temp_c: c.oil_temp_c,
            model: model_flag(c.model),
            zeta: (c.model == DampingModel::ConstantZeta).then_some(c.zeta),
            from_rpm: c.from_rpm,
            to_rpm: c.to_rpm,
            steps: c.steps,
            direction: c.directions.name(),
            tip_relief: c.tip_relief,
        },
        natural_frequency: f_n,
        iso_resonance_speed_rpm: iso.speed_rpm,
        iso,
        mesh: SweepMeshJson {
            mean_stiffness: reference.mean_stiffness,
            equivalent_mass: reference.equivalent_mass,
            contact_ratio: reference.contact_ratio,
            backlash: reference.backlash,
            static_force: c.torque_nm / reference.base_radius1,
            natural_frequency_speed_rpm: f_n / f_mesh_per_rpm,
        },
        steady_state: c.steady,
        points,
    })
}

fn failed_point(direction: Direction, rpm: f64, mesh_frequency: f64, error: String) -> SweepPoint {
    SweepPoint {
        direction,
        speed_rpm: rpm,
        mesh_frequency,
        dte_mean: None,
        dte_rms: None,
        dte_pp: None,
        force_max: None,
        dynamic_factor: None,
        separation_fraction: None,
        backside_fraction: None,
        zeta_mean: None,
        periodic: false,
        period_cycles: None,
        relative_displacement_pp: None,
        settle_cycles: 0,
        residual: None,
        status: PointStatus::Failed,
        error: Some(error),
    }
}

/// Column names of `--csv`, in order (the point fields).
pub const CSV_COLUMNS: [&str; 18] = [
    "direction",
    "speed_rpm",
    "mesh_frequency",
    "dte_mean",
    "dte_rms",
    "dte_pp",
    "force_max",
    "dynamic_factor",
    "separation_fraction",
    "backside_fraction",
    "zeta_mean",
    "periodic",
    "period_cycles",
    "relative_displacement_pp",
    "settle_cycles",
    "residual",
    "status",
    "error",
];

/// The points as CSV: a header line of `CSV_COLUMNS`, one row per point,
/// empty cells for null, the error text quoted (RFC 4180).
pub fn to_csv(report: &SweepReport) -> String {
    let mut s = CSV_COLUMNS.join(",");
    s.push('\n');
    let num = |v: Option<f64>| v.map(|x| format!("{x:e}")).unwrap_or_default();
    for p in &report.points {
        let row = [
            p.direction.name().to_string(),
            format!("{}", p.speed_rpm),
            format!("{:e}", p.mesh_frequency),
            num(p.dte_mean),
            num(p.dte_rms),
            num(p.dte_pp),
            num(p.force_max),
            num(p.dynamic_factor),
            num(p.separation_fraction),
            num(p.backside_fraction),
            num(p.zeta_mean),
            p.periodic.to_string(),
            p.period_cycles.map(|v| v.to_string()).unwrap_or_default(),
            num(p.relative_displacement_pp),
            p.settle_cycles.to_string(),
            num(p.residual),
            match p.status {
                PointStatus::Steady => "steady",
                PointStatus::Cap => "cap",
                PointStatus::Failed => "failed",
            }
            .to_string(),
            p.error
                .as_ref()
                .map(|e| format!("\"{}\"", e.replace('"', "\"\"")))
                .unwrap_or_default(),
        ];
        s.push_str(&row.join(","));
        s.push('\n');
    }
    s
}

impl SweepConditions {
    /// The checks of the command line before a run (errors name the
    /// flag): the ranges of the arguments, and for the EHL models the
    /// lubricant at the oil temperature.
    pub fn validate(&self) -> Result<(), String> {
        self.check().map_err(|e| e.to_string())?;
        self.check_model()
            .map_err(|e| format!("--oil-temp = {}: {}", self.oil_temp_c, report(&e)))?;
        Ok(())
    }
}

impl Report for SweepReport {
    /// The conditions, the resonance speeds and a line per point.
    fn text(&self) -> String {
        let c = &self.conditions;
        let zeta = c.zeta.map(|z| format!(" (zeta {z})")).unwrap_or_default();
        let mut s = format!(
            "frequency response at {} N m, {} degC, model {}{zeta}\n\
             natural frequency {:.1} Hz (mesh frequency = f_n at {:.0} rpm); \
             ISO 6336-1 n_E1 {:.0} rpm\n\
             dir   speed[rpm] f_mesh[Hz] dyn.factor dte rms[um] dte pp[um] separated  status\n",
            c.torque_nm,
            c.oil_temp_c,
            c.model,
            self.natural_frequency,
            self.mesh.natural_frequency_speed_rpm,
            self.iso_resonance_speed_rpm
        );
        let num = |v: Option<f64>, scale: f64, prec: usize| {
            v.map_or("-".to_string(), |x| format!("{:.prec$}", x * scale))
        };
        for p in &self.points {
            let separated = p
                .separation_fraction
                .zip(p.backside_fraction)
                .map(|(a, b)| format!("{:.3}", a + b))
                .unwrap_or_else(|| "-".into());
            let status = match (&p.status, &p.error) {
                (PointStatus::Failed, Some(e)) => format!("failed: {e}"),
                (PointStatus::Cap, _) => "cap".into(),
                (PointStatus::Steady, _) => match p.period_cycles {
                    Some(n) if n > 1 => format!("steady, period {n}"),
                    _ => "steady".into(),
                },
                (s, None) => format!("{s:?}").to_lowercase(),
            };
            s.push_str(&format!(
                "{:<5} {:>10.1} {:>10.1} {:>10} {:>11} {:>10} {:>9}  {status}\n",
                p.direction.name(),
                p.speed_rpm,
                p.mesh_frequency,
                num(p.dynamic_factor, 1.0, 4),
                num(p.dte_rms, 1e6, 4),
                num(p.dte_pp, 1e6, 4),
                separated,
            ));
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn feed(conv: &mut Convergence, points: impl Iterator<Item = [f64; 3]>) {
        for p in points {
            conv.push(p, 1.0);
        }
    }

    /// A geometric approach P_k = P* + a lambda^k: d_k = a lambda^(k-1)
    /// (1 - lambda) and the module's tail bound d_k / (1 - lambda) is the
    /// distance a lambda^(k-1) to the fixed point, exactly (the estimate
    /// of lambda from the data is exact for a geometric sequence; 1e-9
    /// relative for the round-off of the 8th root).
    #[test]
    fn geometric_approach_gives_the_distance_to_the_orbit() {
        let opts = SteadyOptions::default();
        let (a, lambda) = (0.3, 0.9f64);
        let mut conv = Convergence::new(&opts);
        let n = 40;
        feed(
            &mut conv,
            (0..n).map(|k| [1.0 + a * lambda.powi(k), 0.0, 0.0]),
        );
        let r = conv.residual(1).unwrap();
        // The largest d of the last block is the oldest one, k = n - 4.
        let expect = a * lambda.powi(n - 1 - CONTRACTION_BLOCK as i32);
        assert!((r / expect - 1.0).abs() < 1e-9, "{r} vs {expect}");
        assert_eq!(conv.steady(0.1 * expect).0, None);
        assert_eq!(conv.steady(10.0 * expect).0, Some(1));
    }

    /// A period-2 orbit (points alternating by 0.5 of the amplitude) is
    /// found as period 2, not 1; a period-1 approach through a flip
    /// transient (multiplier -0.9: P_k - P* alternates in sign) is not
    /// taken for period 2 while its d(1) is below SUBHARMONIC_SEPARATION.
    #[test]
    fn period_two_is_told_from_a_flip_transient() {
        let opts = SteadyOptions::default();
        let mut conv = Convergence::new(&opts);
        feed(
            &mut conv,
            (0..40).map(|k| [if k % 2 == 0 { 0.5 } else { 0.0 }, 0.0, 0.0]),
        );
        assert_eq!(conv.steady(1e-4).0, Some(2));
        let mut conv = Convergence::new(&opts);
        feed(
            &mut conv,
            (0..40).map(|k| [1e-4 * (-0.9f64).powi(k), 0.0, 0.0]),
        );
        // d(1) = 1.9e-4 0.9^(k-1), d(2) = 0.19e-4 0.9^(k-2): at tolerance
        // 1e-5 only period 2 would pass, and the rule rejects it (d(1) < 1e-2).
        let (r1, r2) = (conv.residual(1).unwrap(), conv.residual(2).unwrap());
        assert!(r2 < 1e-5 && r1 > 1e-5, "{r1} {r2}");
        assert_eq!(conv.steady(1e-5).0, None);
    }

    /// A response that does not contract (a constant change per cycle, a
    /// drift) never meets the criterion.
    #[test]
    fn a_drift_is_not_steady() {
        let opts = SteadyOptions::default();
        let mut conv = Convergence::new(&opts);
        feed(&mut conv, (0..100).map(|k| [1e-3 * k as f64, 0.0, 0.0]));
        assert_eq!(conv.steady(1e-2).0, None);
        assert_eq!(conv.residual(1), Some(f64::INFINITY));
    }
}
