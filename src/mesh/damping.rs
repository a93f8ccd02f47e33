//! EHL mesh damping over the mesh cycle (LK2011 secs. 2.2-2.3; docs/model.md secs. 2-3).
//!
//! Equations held here:
//! - (8)   D_n = sum_i A (eta*/h)_i, the viscous damping of pair n \[N s/m\];
//! - (9)   F_sn = sum_i A eta*(U2 - U1)/h, F_rn = sum_i A (h/2) dp/dx \[N\];
//! - (10c) C_mesh = sum_n D_n [R1n^2, -R1n R2n; -R1n R2n, R2n^2] (full radii);
//! - (11c) C_mesh = tan^2(phi) sum_n D_n [r1^2, -r1 r2; -r1 r2, r2^2] (pitch radii);
//! - (12a) m_e = J1 J2 / (J1 r2^2 + J2 r1^2), the LOA damper tan^2(phi) sum D_n;
//! - (14)  zeta(t) = tan^2(phi) sum_n D_n(t) / (2 sqrt(k_m m_e)).
//!
//! **Equivalent LOA damper of the full model.** Eq. (14) is written for the
//! pitch-radii model. For the full model (10c) we use the damping that the
//! relative (mesh) vibration mode actually sees. That mode has
//! th1 = Theta m_e r1/J1, th2 = -Theta m_e r2/J2 (so r1 th1 - r2 th2 = Theta,
//! since 1/m_e = r1^2/J1 + r2^2/J2); its dissipation th'^T C th' gives
//!
//! ```text
//! c_eq(t) = sum_n D_n [ m_e (R1n r1/J1 + R2n r2/J2) ]^2          (*)
//! ```
//!
//! With pitch radii R_kn = r_k tan(phi), (*) reduces to tan^2(phi) sum D_n,
//! i.e. eq. (12a) exactly. For a unity-ratio pair (J1 = J2, r1 = r2) the
//! bracket is (R1n + R2n)/(2 r_b) = T1T2/(2 r_b) = tan(phi) for every n, so
//! the two models give the same mesh-mode damping and differ only in how the
//! damping couples into the rigid-body mode (the R1n - R2n part); for other
//! ratios they differ by the radius ratio along the path.

//!
//! **Friction power of the pass** (docs/damping.md), per pair at the
//! nominal speeds, U1 = R1n w1, U2 = R2n w2:
//! P_n = F_sn (U2 - U1) + F_rn (U1 + U2) \[W\], minus the power of the film
//! tractions on the flanks (F1n = F_sn - F_rn, -F2n = -(F_sn + F_rn) along
//! the rolling direction, eqs. 6-9). With the tangent Eyring form
//! F_sn = D_n (U2 - U1) exactly, so the sliding part is D_n (U2 - U1)^2.
//!
//! **Pass families** (docs/damping.md, "Four quadrants"). A pass follows
//! one contact's history; the film at a position depends on where the
//! contact came from (the squeeze after each load break), so it depends on
//! the direction the contact runs along the path. The driving member's
//! flank meets the contact from its root to its tip: with the pinion
//! driving (forward drive, reverse drive) from the pinion's root to its tip
//! (`tooth_pass`), with the gear driving (forward coast, reverse coast) from
//! the gear's root to its tip (`reversed_tooth_pass`: the ordinary pass of
//! the exchanged pair, `GearPair::swapped`, on the drive flanks' loads in
//! its frame, `gear::load_distribution::build_reversed_mesh_table`). The
//! quasi-static inputs at a position (radii, surface speeds, load) are the
//! same for both; only their order in time differs. Which flank carries the
//! load does not add a family: the teeth are symmetric (one tooth form and
//! one set of modifications per gear, on both flanks), so the back flanks'
//! loads at a contact position are the drive flanks' (`gear::flanks` F1),
//! and forward drive and reverse drive (or coast) are mirror images.
//! One family serves both exactly when the pair is its own exchange: equal
//! gears (every dimension), equal modifications and errors on both, so the
//! exchanged pair's geometry and loads equal the pair's
//! (`is_own_exchange`); the gear-driven pass is then the pinion-driven one
//! read backwards (`ToothPass::mirrored`), and no second pass runs (the
//! example pair: 140 passes for the default map, as before). Otherwise the
//! second family is solved (twice the passes).
//!
//! **Effective viscosity.** D_n and the tractions use the lubricant's
//! selected eta* (`EyringForm`: tangent/cosh by default, docs/model.md sec. 2);
//! at the pitch point both forms equal eta.
//!
//! **Rough flanks** (`PassOptions::asperity`; `mixed` module docs): the
//! pass is repeated with each position's film share of the load until the
//! film and the Greenwood-Tripp asperity pressure agree on the separation;
//! D_n, F_rn and the film outputs are the film's, F_sn adds the boundary
//! friction of the asperity share. Smooth flanks run the one pass as before.

use super::mixed::{AsperityContact, FILM_SHARE_EXPONENT};
use crate::ehl::{
    ContactConditions, EhlError, EhlOptions, EhlSolution, StepSummary, TransientSolver, resolution,
};
use crate::gear::GearPair;
use crate::lubricant::Lubricant;
pub use crate::model::error::DampingError;
use crate::model::mesh_model::MeshModel;
use crate::model::mesh_table::{MeshPoint, MeshTable};
use crate::model::params::{DampingModel, ModelParameters};
use crate::numerics::periodic::KnotError;

/// The gear data the equivalent damping needs (SI units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModalData {
    /// Base radii r1, r2 \[m\].
    pub base_radius1: f64,
    pub base_radius2: f64,
    /// Polar inertias J1, J2 \[kg m^2\].
    pub j1: f64,
    pub j2: f64,
    /// Operating pressure angle phi \[rad\].
    pub pressure_angle: f64,
    /// Mean mesh stiffness k_m \[N/m\].
    pub mean_stiffness: f64,
}

impl ModalData {
    /// The modal data of a built mesh model with the inertias of `params`.
    pub fn from_model(model: &MeshModel, params: &ModelParameters) -> Self {
        ModalData {
            base_radius1: model.base_radius1,
            base_radius2: model.base_radius2,
            j1: params.inertias().0,
            j2: params.inertias().1,
            pressure_angle: model.operating_pressure_angle,
            mean_stiffness: model.mean_stiffness,
        }
    }

    /// m_e = J1 J2 / (J1 r2^2 + J2 r1^2) \[kg\], LK2011 eq. (12a).
    pub fn equivalent_mass(&self) -> f64 {
        crate::gear::equivalent_mass(self.j1, self.j2, self.base_radius1, self.base_radius2)
    }

    /// Critical damping of the mesh mode, 2 sqrt(k_m m_e) \[N s/m\] (eq. 14).
    pub fn critical_damping(&self) -> f64 {
        2.0 * (self.mean_stiffness * self.equivalent_mass()).sqrt()
    }

    /// Equivalent damper on the LOA at one mesh state \[N s/m\]:
    /// tan^2(phi) sum D_n for the pitch model (eq. 12a), (*) of the module
    /// doc for the full model. Zero for the constant-zeta model (its damper
    /// is not a table quantity).
    pub fn loa_damping(&self, model: DampingModel, point: &MeshPoint) -> f64 {
        match model {
            DampingModel::ConstantZeta => 0.0,
            DampingModel::EhlPitch => {
                let t = self.pressure_angle.tan();
                t * t * point.total_damping()
            }
            DampingModel::EhlFull => {
                let me = self.equivalent_mass();
                let (r1, r2) = (self.base_radius1, self.base_radius2);
                point
                    .pairs
                    .iter()
                    .filter(|p| p.in_contact)
                    .map(|p| {
                        let g = me * (p.radius1 * r1 / self.j1 + p.radius2 * r2 / self.j2);
                        p.damping * g * g
                    })
                    .sum()
            }
        }
    }

    /// zeta(t) of eq. (14) (for the full model with c_eq of (*)).
    pub fn zeta(&self, model: DampingModel, point: &MeshPoint) -> f64 {
        self.loa_damping(model, point) / self.critical_damping()
    }
}

/// Statistics of a periodic quantity over one mesh cycle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CycleStats {
    pub mean: f64,
    pub max: f64,
    pub min: f64,
    /// Amplitudes of the first three Fourier harmonics,
    /// q = mean + sum_k a_k cos(k w_mesh t + psi_k).
    pub harmonics: [f64; 3],
}

/// Gauss-Legendre points per knot interval in `cycle_stats`.
const QUADRATURE_POINTS: usize = 8;

/// Mean, extremes and the first three harmonic amplitudes of `f(point)`
/// over one period of `table`.
///
/// The table is piecewise linear between knots (jumps exact), so `f` of a
/// linear blend is integrated segment by segment with 8-point Gauss-Legendre
/// (exact for polynomials to degree 15 times the smooth Fourier kernel to
/// within ~1e-12 for the >= 200 knots of a mesh table). Extremes are taken
/// over the knots and the quadrature points.
pub fn cycle_stats(table: &MeshTable, f: impl Fn(&MeshPoint) -> f64) -> CycleStats {
    let period = table.period();
    let knots: Vec<(f64, MeshPoint)> = table.knots().map(|(s, p)| (s, *p)).collect();
    let mut mean = 0.0;
    let mut c = [(0.0f64, 0.0f64); 3];
    let mut max = f64::NEG_INFINITY;
    let mut min = f64::INFINITY;
    for (_, p) in &knots {
        let v = f(p);
        max = max.max(v);
        min = min.min(v);
    }
    let (nodes, weights) = crate::numerics::quadrature::gauss_legendre(QUADRATURE_POINTS);
    for w in knots.windows(2) {
        let (s0, s1) = (w[0].0, w[1].0);
        if s1 <= s0 {
            continue;
        }
        let half = 0.5 * (s1 - s0);
        let mid = 0.5 * (s1 + s0);
        for (&xi, &wt) in nodes.iter().zip(weights.iter()) {
            let s = mid + half * xi;
            // Evaluate through the table so the blend matches run time.
            let v = f(&table.eval(s.min(s1 - 1e-15 * period)));
            max = max.max(v);
            min = min.min(v);
            let dw = wt * half / period;
            mean += v * dw;
            for (k, ck) in c.iter_mut().enumerate() {
                let arg = 2.0 * std::f64::consts::PI * (k + 1) as f64 * s / period;
                ck.0 += v * arg.cos() * dw;
                ck.1 += v * arg.sin() * dw;
            }
        }
    }
    let harmonics = c.map(|(a, b)| 2.0 * (a * a + b * b).sqrt());
    CycleStats {
        mean,
        max,
        min,
        harmonics,
    }
}

// ---------------------------------------------------------------------------
// The transient tooth pass (LK2011 sec. 2.2; docs/model.md sec. 6): one tooth pair
// followed from the SAP to the pinion tip with R(t), u1(t), u2(t), w(t).
// ---------------------------------------------------------------------------

/// Smallest load per unit face width handed to the EHL solver, as a fraction
/// of the nominal total load W/b. With tip or root relief a pair's load
/// goes to zero at the ends of the path, where the line-contact EHL problem
/// (a loaded, elastic film) no longer applies: the film is then a wide
/// hydrodynamic gap whose damping is negligible next to the loaded pairs.
/// Clamping at 1% keeps the solver in its validated range (M >= ~0.3 at the
/// example's slowest case). The pass's values at the floor are not used as
/// such: `fill_table` scales D_n, F_sn and F_rn by load/floor for a pair
/// below it (zero for an unloaded pair), since the floor film's D_n
/// (~sqrt(0.01/0.4) = 16% of a loaded pair's, D ~ Hertz width in the Eyring
/// regime) would otherwise be charged to a pair that carries nothing.
pub const MIN_LOAD_FRACTION: f64 = 0.01;

/// Default fine time step of the tooth pass in Courant steps dx/u_r: at the
/// SAP and right after each load break (the squeeze transient), and the
/// scale of the graded steps at the pitch point. The convergence tables of
/// docs/damping.md (500 and 2000 rpm, 25 and 50 degC) show zeta's mean and
/// first three harmonics within 0.5% of Courant 1 and of the doubled grid.
pub const DEFAULT_COURANT_NUMBER: f64 = 2.0;

/// Default coarse time step of the tooth pass
/// (`PassOptions::coarse_courant_number`): away from the load breaks and
/// the pitch point D_n varies slowly, and BDF2 is second order, so the
/// steps grow (ratio `GRADING_RATIO`) from Courant 2 to Courant 8 there.
/// At 129 nodes this moves zeta's mean and harmonics by < 1% against
/// uniform Courant 2 (docs/damping.md, "Pass time"), at a third of the steps.
pub const DEFAULT_COARSE_COURANT_NUMBER: f64 = 8.0;

/// Default far time step of the tooth pass (`PassOptions::far_courant_number`):
/// more than one transit of the EHL domain (N - 1 Courant-1 steps) after
/// the SAP or a load break, the squeeze transient has left the contact and
/// the film follows the slowly varying R(s), u(s), w(s) quasi-statically,
/// so the steps grow on (ratio `GRADING_RATIO`) from the coarse cap to
/// Courant 32 there, still bounded by the grading towards the pitch point.
/// Over the 27 passes of the map's corners, edge middles and centre (500,
/// 1414, 4000 rpm x 50, 150, 450 N m x 25, 50, 75 degC) this moved zeta's
/// mean, a1..a3 and max by at most 0.07% against the coarse cap everywhere
/// (0.04% at Courant 64), at 39% fewer steps and 20% fewer Newton iterations
/// (docs/damping.md, "Pass time").
pub const DEFAULT_FAR_COURANT_NUMBER: f64 = 32.0;

/// Convergence tolerances of the tooth pass's EHL steps (scaled
/// complementarity residual, relative load error; see `ehl::reynolds`).
/// Looser than the steady solver's (1e-6, 1e-8): over the 27 passes above,
/// 1e-4/1e-6 moved zeta's mean, a1..a3 and max by < 0.005% against 1e-6/1e-8
/// at 20% fewer Newton iterations; 1e-3 moved zeta max by 0.38%
/// (docs/damping.md, "Pass time").
pub const PASS_RESIDUAL_TOLERANCE: f64 = 1.0e-4;
/// See [`PASS_RESIDUAL_TOLERANCE`].
pub const PASS_LOAD_TOLERANCE: f64 = 1.0e-6;

/// Numerical options of the tooth pass.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PassOptions {
    pub ehl: EhlOptions,
    /// Time step as a multiple of the Courant step dx/u_r (1 = Courant 1 in
    /// the rolling frame; docs/ehl.md sec. 6).
    pub courant_number: f64,
    /// Largest time step, in Courant steps, away from the load breaks and
    /// the pitch point, reached by geometric growth (`GRADING_RATIO`) from
    /// the fine steps; a value <= `courant_number` gives uniform steps.
    pub coarse_courant_number: f64,
    /// Largest time step, in Courant steps, more than one domain transit
    /// after the SAP or a load break (`DEFAULT_FAR_COURANT_NUMBER`); a value
    /// <= `coarse_courant_number` keeps the coarse cap everywhere.
    pub far_courant_number: f64,
    /// The asperity contact of rough flanks (`None`: smooth, one pass). The
    /// pipeline and the operating map set it from the parameters
    /// (`AsperityContact::from_params`).
    pub asperity: Option<AsperityContact>,
    /// The pass's work budget in Newton iterations per a-priori step
    /// (`pass_work_budget`; `PASS_WORK_MULTIPLE`).
    pub work_multiple: f64,
}

impl PassOptions {
    /// The pass's EHL options for an N-node grid (the pass tolerances
    /// `PASS_RESIDUAL_TOLERANCE`, `PASS_LOAD_TOLERANCE`).
    pub fn ehl_options(nodes: usize) -> EhlOptions {
        EhlOptions {
            nodes,
            residual_tolerance: PASS_RESIDUAL_TOLERANCE,
            load_tolerance: PASS_LOAD_TOLERANCE,
            ..EhlOptions::default()
        }
    }
}

impl Default for PassOptions {
    fn default() -> Self {
        PassOptions {
            ehl: PassOptions::ehl_options(crate::model::params::DEFAULT_PASS_NODES),
            courant_number: DEFAULT_COURANT_NUMBER,
            coarse_courant_number: DEFAULT_COARSE_COURANT_NUMBER,
            far_courant_number: DEFAULT_FAR_COURANT_NUMBER,
            asperity: None,
            work_multiple: PASS_WORK_MULTIPLE,
        }
    }
}

/// Which limit to take at a position where the load jumps.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    Left,
    Right,
}

/// Results of the pass at one contact position, whole face width (SI).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PassValues {
    /// Normal load W_n \[N\] (film and asperities together).
    pub load: f64,
    /// The share of W_n the asperities carry \[N\] (0 for smooth flanks).
    pub asperity_load: f64,
    /// D_n = b sum dx eta*/h \[N s/m\] (eq. 8).
    pub damping: f64,
    /// F_sn \[N\] (eq. 9, plus the boundary friction of the asperity share),
    /// F_rn \[N\] (eq. 9).
    pub sliding_traction: f64,
    pub rolling_traction: f64,
    pub central_film: f64,
    pub min_film: f64,
    pub max_pressure: f64,
    pub max_effective_viscosity: f64,
}

impl PassValues {
    fn from_summary(s: &StepSummary, face_width: f64) -> Self {
        PassValues {
            load: s.load_per_length * face_width,
            asperity_load: 0.0,
            damping: s.damping_per_length * face_width,
            sliding_traction: s.sliding_traction_per_length * face_width,
            rolling_traction: s.rolling_traction_per_length * face_width,
            central_film: s.central_film,
            min_film: s.min_film,
            max_pressure: s.max_pressure,
            max_effective_viscosity: s.max_effective_viscosity,
        }
    }

    fn lerp(a: &Self, b: &Self, f: f64) -> Self {
        let l = |x: f64, y: f64| x + f * (y - x);
        PassValues {
            load: l(a.load, b.load),
            asperity_load: l(a.asperity_load, b.asperity_load),
            damping: l(a.damping, b.damping),
            sliding_traction: l(a.sliding_traction, b.sliding_traction),
            rolling_traction: l(a.rolling_traction, b.rolling_traction),
            central_film: l(a.central_film, b.central_film),
            min_film: l(a.min_film, b.min_film),
            max_pressure: l(a.max_pressure, b.max_pressure),
            max_effective_viscosity: l(a.max_effective_viscosity, b.max_effective_viscosity),
        }
    }
}

/// The EHL results of one tooth pair along its path, piecewise linear in
/// the contact position s, with exact jumps where the load per pair jumps.
#[derive(Clone, Debug, PartialEq)]
pub struct ToothPass {
    /// (s \[m\], values); a repeated s is a jump, left limit first.
    knots: Vec<(f64, PassValues)>,
    /// Number of transient EHL steps taken.
    pub steps: usize,
    /// Largest Newton iteration count of a step.
    pub max_iterations: usize,
    /// Newton and GMRES iterations of all steps together (cost figures).
    pub newton_iterations: usize,
    pub krylov_iterations: usize,
    /// Full EHL profiles at the requested positions (the pass lands on each,
    /// or takes the first step after it when it is within half a step of a
    /// load break; `pass_stops`), for figures; empty unless asked for.
    pub snapshots: Vec<(f64, EhlSolution)>,
    /// The load floor of the pass \[N\] (`MIN_LOAD_FRACTION` of the nominal load).
    pub load_floor: f64,
    /// Steps whose Newton solve failed and that were split in halves
    /// (`MAX_STEP_SPLITS`), and step starts made feasible by raising the
    /// rigid-body film (`ehl::transient::FEASIBLE_FILM_FRACTION`).
    pub step_splits: usize,
    pub feasibility_lifts: usize,
    /// Steps taken with implicit Euler after BDF2 failed
    /// (`ehl::TransientSolver::step`).
    pub euler_fallbacks: usize,
    /// Steps that converged only by continuation in the conditions
    /// (`ehl::TransientSolver`, `CONTINUATION_STEPS`).
    pub continuations: usize,
    /// Times the pass was run again on a grid with twice the nodes
    /// (`MAX_PASS_REFINEMENTS`).
    pub refinements: usize,
    /// EHL grid nodes of the pass (the largest over its loaded intervals;
    /// `pass_nodes`, then the refinements).
    pub nodes: usize,
    /// Largest final residual and load error of the pass's steps (each
    /// within the pass tolerances `PASS_RESIDUAL_TOLERANCE`,
    /// `PASS_LOAD_TOLERANCE`).
    pub max_residual: f64,
    pub max_load_error: f64,
    /// Film passes run: 1 for smooth flanks, the load-sharing passes for
    /// rough ones (`tooth_pass`).
    pub film_passes: usize,
    /// Work of the pass over all its retries (Newton iterations, converged
    /// or not, in units of the a-priori grid; `pass_work_budget`) and its
    /// budget (of the last film pass with rough flanks).
    pub work: usize,
    pub work_budget: usize,
}

/// The convergence record of one tooth pass: its cost, the grid it ran on,
/// the globalization it needed (`tooth_pass`) and the largest final
/// residual and load error of its steps.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PassReport {
    pub steps: usize,
    pub newton_iterations: usize,
    /// Largest Newton iteration count of a step.
    pub max_iterations: usize,
    pub nodes: usize,
    pub refinements: usize,
    pub step_splits: usize,
    pub feasibility_lifts: usize,
    pub euler_fallbacks: usize,
    pub continuations: usize,
    pub max_residual: f64,
    pub max_load_error: f64,
    /// Film passes of the load sharing with rough flanks (1 when smooth).
    pub film_passes: usize,
    /// Work over all retries and its budget (`ToothPass::work`).
    pub work: usize,
    pub work_budget: usize,
}

impl PassReport {
    /// Whether the pass needed any of the retries of `tooth_pass` (a
    /// feasible start, implicit Euler, a step split or a finer grid).
    pub fn retried(&self) -> bool {
        self.refinements
            + self.step_splits
            + self.feasibility_lifts
            + self.euler_fallbacks
            + self.continuations
            > 0
    }
}

impl ToothPass {
    /// The pass's convergence record.
    pub fn report(&self) -> PassReport {
        PassReport {
            steps: self.steps,
            newton_iterations: self.newton_iterations,
            max_iterations: self.max_iterations,
            nodes: self.nodes,
            refinements: self.refinements,
            step_splits: self.step_splits,
            feasibility_lifts: self.feasibility_lifts,
            euler_fallbacks: self.euler_fallbacks,
            continuations: self.continuations,
            max_residual: self.max_residual,
            max_load_error: self.max_load_error,
            film_passes: self.film_passes,
            work: self.work,
            work_budget: self.work_budget,
        }
    }

    /// The pass values at contact position `s` (clamped to the path).
    pub fn eval(&self, s: f64, side: Side) -> PassValues {
        eval_knots(&self.knots, s, side, PassValues::lerp)
    }

    pub fn knots(&self) -> &[(f64, PassValues)] {
        &self.knots
    }

    /// Appends the pass over a later loaded interval (`tooth_pass`).
    fn absorb(&mut self, part: ToothPass) {
        self.knots.extend(part.knots);
        self.steps += part.steps;
        self.max_iterations = self.max_iterations.max(part.max_iterations);
        self.newton_iterations += part.newton_iterations;
        self.krylov_iterations += part.krylov_iterations;
        self.snapshots.extend(part.snapshots);
        self.step_splits += part.step_splits;
        self.feasibility_lifts += part.feasibility_lifts;
        self.euler_fallbacks += part.euler_fallbacks;
        self.continuations += part.continuations;
        self.max_residual = self.max_residual.max(part.max_residual);
        self.max_load_error = self.max_load_error.max(part.max_load_error);
    }

    /// The pass in the coordinate t1t2 - s: a pass of the exchanged pair
    /// (`reversed_tooth_pass`) seen on the pair's own line, or the pass of
    /// a pair that is its own exchange read backwards. The knots are
    /// reversed, so at a load break the left limit (first knot) is the old
    /// right limit: the limit before the break in the coordinate's
    /// direction. The values are unchanged (D_n, F_rn and the films do not
    /// depend on the labels; F_sn = D_n (U2 - U1) of the exchanged pair is
    /// D_n (|u1| - |u2|), eq. (9) of the pair turning backwards).
    /// Snapshots are dropped.
    pub fn mirrored(&self, t1t2: f64) -> ToothPass {
        ToothPass {
            knots: self
                .knots
                .iter()
                .rev()
                .map(|(s, v)| (t1t2 - s, *v))
                .collect(),
            snapshots: Vec::new(),
            ..self.clone()
        }
    }
}

/// The tooth pass of the gear-driven contact history (docs/damping.md,
/// "Four quadrants"): the pair's drive flanks turning backwards, so that the
/// contact runs from the gear's root to its tip, at pinion speed
/// abs(`omega1`). It is the ordinary pass (`tooth_pass`) of the exchanged
/// pair (`GearPair::swapped`) at the gear's speed on `reversed_table`
/// (`gear::load_distribution::build_reversed_mesh_table`), in the exchanged
/// pair's coordinate T1T2 - s (`ToothPass::mirrored` brings it back). An
/// EHL failure names the position on the pair's own line.
pub fn reversed_tooth_pass(
    gear: &GearPair,
    reversed_table: &MeshTable,
    lubricant: &Lubricant,
    omega1: f64,
    nominal_load: f64,
    options: &PassOptions,
) -> Result<ToothPass, DampingError> {
    let t1t2 = gear.line_of_action_length;
    tooth_pass(
        &gear.swapped(),
        reversed_table,
        lubricant,
        gear.gear_speed(omega1.abs()),
        nominal_load,
        options,
        &[],
    )
    .map_err(|e| match e {
        DampingError::Ehl {
            position,
            source,
            nodes,
        } => DampingError::Ehl {
            position: t1t2 - position,
            source,
            nodes,
        },
        other => other,
    })
}

/// Largest difference of a pair load between a load table and the reversed
/// one, relative to the largest load, for which a pair counts as its own
/// exchange (`is_own_exchange`): far above the round-off of the mirrored
/// positions (~1e-16), far below any real asymmetry (a 0.1 um relief moves
/// loads by ~1e-3).
pub const EXCHANGE_LOAD_TOLERANCE: f64 = 1.0e-9;

/// Is the pair its own exchange (docs/damping.md, "Four quadrants")? Then
/// the gear-driven pass is the pinion-driven pass read backwards
/// (`ToothPass::mirrored`) and needs no EHL solution of its own. True when
/// the exchanged pair's geometry equals the pair's (`GearPair::swapped`,
/// exactly) and `reversed_table` (`build_reversed_mesh_table`) has the load
/// table's knots (1e-12 p_b) and pair loads (`EXCHANGE_LOAD_TOLERANCE`):
/// what the tooth pass reads is then the same.
pub fn is_own_exchange(
    gear: &GearPair,
    load_table: &MeshTable,
    reversed_table: &MeshTable,
) -> bool {
    if gear.swapped() != *gear {
        return false;
    }
    let scale = load_table
        .knots()
        .flat_map(|(_, p)| p.pairs.iter().map(|q| q.load.abs()))
        .fold(0.0, f64::max);
    let tol = 1e-12 * load_table.period();
    load_table.knots().count() == reversed_table.knots().count()
        && load_table
            .knots()
            .zip(reversed_table.knots())
            .all(|((a, p), (b, q))| {
                (a - b).abs() <= tol
                    && p.pairs.iter().zip(q.pairs.iter()).all(|(x, y)| {
                        x.in_contact == y.in_contact
                            && (x.load - y.load).abs() <= EXCHANGE_LOAD_TOLERANCE * scale
                    })
            })
}

/// Where `s` \[m\] lies on the path of contact, for messages: its distance
/// from the nearest of the SAP, LPSTC, pitch point, HPSTC and pinion tip,
/// and the pinion diameter there.
pub fn describe_position(gear: &GearPair, s: f64) -> String {
    let points = [
        (gear.sap, "the SAP"),
        (gear.lpstc, "the LPSTC"),
        (gear.pitch_point, "the pitch point"),
        (gear.hpstc, "the HPSTC"),
        (gear.pinion_tip, "the pinion tip"),
    ];
    let (at, name) = points
        .iter()
        .min_by(|a, b| (a.0 - s).abs().total_cmp(&(b.0 - s).abs()))
        .copied()
        .unwrap_or((gear.sap, "the SAP"));
    let d = (s - at) * 1e3;
    let relative = if d.abs() < 5e-4 {
        format!("at {name}")
    } else if d > 0.0 {
        format!("{d:.3} mm after {name}")
    } else {
        format!("{:.3} mm before {name}", -d)
    };
    format!(
        "{relative}, pinion diameter {:.2} mm",
        gear.pinion_diameter_at(s) * 1e3
    )
}

/// The value of piecewise-linear knots `k` (a repeated position is a jump,
/// left limit first) at `s`, clamped to the knots' range, one-sided at a
/// jump.
fn eval_knots<T: Copy>(k: &[(f64, T)], s: f64, side: Side, lerp: fn(&T, &T, f64) -> T) -> T {
    let s = s.clamp(k[0].0, k[k.len() - 1].0);
    // First index with position > s (Left: >= s).
    let i = match side {
        Side::Right => k.partition_point(|(x, _)| *x <= s),
        Side::Left => k.partition_point(|(x, _)| *x < s),
    };
    if i == 0 {
        return k[0].1;
    }
    if i >= k.len() {
        return k[k.len() - 1].1;
    }
    let (s0, a) = (&k[i - 1].0, &k[i - 1].1);
    let (s1, b) = (&k[i].0, &k[i].1);
    if side == Side::Left && (*s1 - s).abs() == 0.0 {
        return *b;
    }
    let f = if s1 > s0 { (s - s0) / (s1 - s0) } else { 0.0 };
    lerp(a, b, f)
}

/// Load W_n \[N\] of the pair at contact position `s` from the load table
/// (slot j at phase s - s_A - j p_b; see `mesh_table`), one-sided at jumps.
pub fn pair_load(gear: &GearPair, table: &MeshTable, s: f64, side: Side) -> f64 {
    let pb = gear.base_pitch;
    let eps = 1e-9 * pb;
    let probe = match side {
        Side::Left => s - eps,
        Side::Right => s + eps,
    };
    let rel = (probe - gear.sap).clamp(0.0, gear.path_length());
    let j = ((rel / pb).floor() as usize).min(crate::model::mesh_table::MAX_PAIRS - 1);
    let phase = (rel - j as f64 * pb).clamp(0.0, pb);
    table.eval(phase.min(pb * (1.0 - 1e-12))).pairs[j].load
}

/// Positions in (s_A, s_E) where the load of a pair can jump: where another
/// pair enters (s_A + j p_b) or leaves (s_E - j p_b).
fn load_breaks(gear: &GearPair) -> Vec<f64> {
    let (sa, se, pb) = (gear.sap, gear.pinion_tip, gear.base_pitch);
    let tol = 1e-9 * pb;
    let mut b: Vec<f64> = (1..=crate::model::mesh_table::MAX_PAIRS)
        .flat_map(|j| [sa + j as f64 * pb, se - j as f64 * pb])
        .filter(|&s| s > sa + tol && s < se - tol)
        .collect();
    b.sort_by(f64::total_cmp);
    b.dedup_by(|a, c| (*a - *c).abs() <= tol);
    b
}

/// Smallest pass step at the pitch point, per unit Courant number, as a
/// fraction of the Eyring width `eyring_width` (default Courant 2: a quarter
/// of it). Near pure rolling D_n ~ 1/sqrt(1 + X^2) with X growing linearly
/// in |s - s_P|, a peak as narrow as ~1 um at 25 degC (against a regular
/// step of ~15 um); without grading its integral, and with it zeta's mean
/// and harmonics, depended on the step by ~6% there (docs/damping.md).
pub const PITCH_STEP_FRACTION: f64 = 0.125;

/// Ratio of successive steps when grading towards the pitch point; below
/// the variable-step BDF2 zero-stability limit 1 + sqrt(2) (Hairer, Norsett
/// and Wanner, Solving ODEs I, sec. III.5) with a margin.
const GRADING_RATIO: f64 = 1.5;

/// The steps next to a load break (LPSTC, HPSTC), as a fraction of the
/// fine step (`PassOptions::courant_number`): the right limit of a jump is
/// the first step after it, held over that step (an O(ds) choice), and the
/// squeeze transient follows, so the steps on both sides are half the fine
/// step (Courant 1 by default), grown by `GRADING_RATIO` from there.
pub const BREAK_STEP_FRACTION: f64 = 0.5;

/// Ratio of successive steps when grading towards and away from the pitch
/// point: the steps stay below (r - 1) |s - s_P|, so that the 1/|s - s_P|
/// tail of the pitch-point peak of D_n (Eyring regime) is resolved to
/// about (r - 1)^2/4 relative (the chord error of a linear interpolation).
pub const PITCH_GRADING_RATIO: f64 = 1.1;

/// Eyring width near the pitch point \[m\]: the distance |s - s_P| at which
/// X = eta |u1 - u2|/(tau0 h) reaches 1, with eta = eta(p_max) and h = h_c
/// of the current state and d|u1 - u2|/ds = w1 + w2 (K3: u1 - u2 =
/// s w1 - (T1T2 - s) w2). Infinite if the state gives no finite estimate.
fn eyring_width(lubricant: &Lubricant, now: &StepSummary, gear: &GearPair, omega1: f64) -> f64 {
    let eta = lubricant.viscosity(now.max_pressure);
    let x_per_speed = lubricant.eyring_ratio(eta, now.central_film, 1.0, now.max_pressure);
    let slope = omega1 + gear.gear_speed(omega1);
    let w = 1.0 / (x_per_speed * slope);
    if w.is_finite() && w > 0.0 {
        w
    } else {
        f64::INFINITY
    }
}

/// The step end points of one segment (s0, s1], s1 last. The steps start
/// at `h_start`, end at `h_end` and are capped at `h_max`, or at
/// `far.1` (if larger) from position `far.0` on; in between they grow (and
/// shrink towards the end) by at most `GRADING_RATIO` per step: step k from
/// position s is min(cap(s), h_start + (r - 1)(s - s0),
/// (h_end + (r - 1)(s1 - s))/r, r_g h_(k-1)), i.e. geometric grading from
/// either end and into the far cap.
/// A last step that overshoots s1 by more than half of it is dropped, then
/// all steps are scaled uniformly to fit the segment exactly (scaling keeps
/// the step ratios). With h_start = h_end = h_max the steps are uniform.
fn segment_points(
    s0: f64,
    s1: f64,
    (h_start, r_start): (f64, f64),
    (h_end, r_end): (f64, f64),
    h_max: f64,
    far: (f64, f64),
) -> Vec<f64> {
    let len = s1 - s0;
    let floor = 1e-6 * h_max;
    let mut steps: Vec<f64> = Vec::new();
    let mut total = 0.0;
    let mut previous = f64::INFINITY;
    while total < len {
        let to_go = len - total;
        let cap = if s0 + total >= far.0 {
            far.1.max(h_max)
        } else {
            h_max
        };
        let h = cap
            .min(h_start + (r_start - 1.0) * total)
            .min((h_end + (r_end - 1.0) * to_go) / r_end)
            .min(GRADING_RATIO * previous)
            .max(floor);
        steps.push(h);
        previous = h;
        total += h;
    }
    if steps.len() > 1 && total - len > 0.5 * steps[steps.len() - 1] {
        total -= steps.pop().unwrap_or(0.0);
    }
    let scale = len / total;
    let mut points = Vec::with_capacity(steps.len());
    let mut s = s0;
    for (i, h) in steps.iter().enumerate() {
        s += h * scale;
        points.push(if i + 1 == steps.len() { s1 } else { s });
    }
    points
}

/// The positions the pass's time grid lands on, sorted, ending at s_E, each
/// flagged `true` for a load break (a jump, `load_breaks`). Besides the
/// breaks: the pitch point (so the pass has a knot at pure rolling, where
/// eta* = eta and D peaks) and the snapshot positions (so each snapshot is
/// taken exactly there). A non-break position closer than half a step
/// `ds` \[m\] to another stop is dropped (a snapshot there is then taken at
/// the first step after it): a very short step next to a normal one would
/// push the variable-step BDF2 ratio past its zero-stability limit
/// 1 + sqrt(2) (Hairer, Norsett and Wanner, Solving ODEs I, sec. III.5).
fn pass_stops(gear: &GearPair, (sa, se): (f64, f64), ds: f64, extra: &[f64]) -> Vec<(f64, bool)> {
    let tol = 1e-9 * gear.base_pitch;
    let mut stops: Vec<(f64, bool)> = load_breaks(gear)
        .into_iter()
        .filter(|&s| s > sa + tol && s < se - tol)
        .map(|s| (s, true))
        .collect();
    stops.push((se, true));
    let mut candidates: Vec<f64> = std::iter::once(gear.pitch_point)
        .chain(extra.iter().copied())
        .filter(|&s| s.is_finite() && s > sa && s < se)
        .collect();
    candidates.sort_by(f64::total_cmp);
    for s in candidates {
        let clear =
            (s - sa).abs() >= 0.5 * ds && stops.iter().all(|&(t, _)| (t - s).abs() >= 0.5 * ds);
        if clear {
            stops.push((s, false));
        }
    }
    stops.sort_by(|a, b| a.0.total_cmp(&b.0));
    stops
}

/// EHL contact conditions of the pair at `s` carrying `load` \[N\] at pinion
/// speed `omega1` \[rad/s\] (docs/model.md secs. 4, 6): R = R1 R2/(R1 + R2),
/// u1 = R1 w1, u2 = R2 w2, w = max(|load|, floor)/b. The magnitude: with
/// T1 < 0 the table's loads act on the back flanks, whose film is taken as
/// the mirror image of the drive flanks' (as in `dynamics`).
fn conditions(gear: &GearPair, s: f64, load: f64, floor: f64, omega1: f64) -> ContactConditions {
    let (u1, u2) = gear.surface_speeds(s, omega1);
    ContactConditions {
        load_per_length: load.abs().max(floor) / gear.face_width,
        reduced_radius: gear.reduced_radius(s),
        surface_speed1: u1,
        surface_speed2: u2,
        e_prime: gear.contact_modulus(),
    }
}

/// Follows one tooth pair from the SAP to the pinion tip with the transient
/// EHL solver (LK2011 sec. 2.2): the pair's contact moves along the LOA at
/// r_b1 w1, so t = (s - s_A)/(r_b1 w1). Loads come from the load table at
/// its torque; the time step is `courant_number` dx/u_r, and the time grid
/// lands exactly on every load jump (LPSTC, HPSTC), on the pitch point and
/// on the snapshot positions (`pass_stops`).
///
/// **Jumps.** Landing on a load break, the step uses the load before it, so
/// that knot is the left limit. The right limit is the first transient step
/// after the load change (one step ds later), stored as a second knot at the
/// break: over [s_b, s_b + ds] the pass holds that value, an O(ds) choice
/// that converges with the time step (docs/damping.md). The squeeze term
/// keeps h continuous across the jump while p (and with it eta, eta*)
/// follows the new load at once, which is what that first step resolves.
///
/// **Unloaded positions.** The pass runs only where the pair carries at
/// least the load floor `MIN_LOAD_FRACTION` of `nominal_load`
/// (`loaded_intervals`; the whole path without relief): where relief
/// unloads a pair there is no film to solve. `fill_table` scales the
/// forces of a pair below the floor by load/floor from the nearest
/// solved position, so an unloaded pair gets zero film forces.
///
/// **Grid** (`pass_nodes`): the node count is raised where
/// `options.ehl.nodes` would not resolve the film (`ehl::resolution`),
/// judged a priori from the conditions along the path; `options.ehl.nodes`
/// is the least.
///
/// **Globalization** (docs/ehl.md, "Robustness"): a step whose Newton
/// solve fails is split in halves, up to `MAX_STEP_SPLITS` times, and the
/// steps grow back by at most `GRADING_RATIO` (`PassStepper`); a pass that
/// still fails is run again on a grid with twice the nodes, up to
/// `MAX_PASS_REFINEMENTS` times. `ToothPass` counts both.
///
/// **Rough flanks** (`options.asperity`): the load-sharing passes of the
/// `mixed` module docs. The first pass is the smooth one; from each pass's
/// central film and share every knot gets a new film share
/// (`AsperityContact::film_share`), the next pass runs the film at that
/// share of the load and E' (interpolated between the knots), until no
/// share changes by more than `SHARE_TOLERANCE` (at most
/// `MAX_FILM_PASSES`). The knots of the last pass then carry the asperity
/// load W_n (1 - f) of the settled share f and, in F_sn, its boundary
/// friction mu_b W_a sign(U2 - U1); `steps` and the iteration counts add up
/// all passes. Where the asperities carry less than `SHARE_TOLERANCE`
/// everywhere (thick films), the smooth pass is the only one.
pub fn tooth_pass(
    gear: &GearPair,
    table: &MeshTable,
    lubricant: &Lubricant,
    omega1: f64,
    nominal_load: f64,
    options: &PassOptions,
    snapshot_at: &[f64],
) -> Result<ToothPass, DampingError> {
    let run = |shares: Option<&[(f64, f64)]>| {
        film_pass(
            gear,
            table,
            lubricant,
            omega1,
            nominal_load,
            options,
            snapshot_at,
            shares,
        )
    };
    let mut pass = run(None)?;
    let Some(asperity) = options.asperity else {
        return Ok(pass);
    };
    let e_prime = gear.contact_modulus();
    // The film's exponent d ln h / d ln(1/f), measured between passes
    // (`measured_film_exponent`), `FILM_SHARE_EXPONENT` until then.
    let mut exponent = FILM_SHARE_EXPONENT;
    let mut previous: Option<ToothPass> = None;
    loop {
        if let Some(p) = &previous
            && let Some(e) = measured_film_exponent(p, &pass)
        {
            exponent = e;
        }
        // The share each knot's film had, and the one the load balance asks for.
        let mut shares = Vec::with_capacity(pass.knots.len());
        let mut largest_change = 0.0f64;
        for (s, v) in &pass.knots {
            let used = film_share_of(v);
            let w = v.load / gear.face_width;
            let half_width =
                (8.0 * w * gear.reduced_radius(*s) / (std::f64::consts::PI * e_prime)).sqrt();
            let next = asperity
                .film_share(w, e_prime, half_width, v.central_film, used, exponent)
                // At most halve the film's share per pass: the EHL problem
                // of the next pass stays near the last one.
                .max(MIN_SHARE_STEP * used);
            largest_change = largest_change.max((next - used).abs());
            shares.push((*s, next));
        }
        if largest_change < SHARE_TOLERANCE {
            // Settled: the asperities carry what the load balance gives at
            // the last film (the film carried the share it ran with, which
            // differs from it by < SHARE_TOLERANCE).
            for ((_, v), (_, f)) in pass.knots.iter_mut().zip(&shares) {
                v.asperity_load = v.load * (1.0 - f);
            }
            break;
        }
        if pass.film_passes >= MAX_FILM_PASSES {
            return Err(DampingError::Parameter {
                field: "roughness1",
                value: asperity.roughness,
                reason: format!(
                    "the load sharing of film and asperities did not settle in \
                     {MAX_FILM_PASSES} film passes (a film share of the load still changes by \
                     {largest_change:.2e}; composite roughness {:.3e} m)",
                    asperity.roughness
                ),
            });
        }
        let least = shares.iter().map(|(_, f)| *f).fold(1.0, f64::min);
        let next = run(Some(&shares)).map_err(|e| DampingError::Parameter {
            field: "roughness1",
            value: asperity.roughness,
            reason: format!(
                "the EHL of the film's share of the load failed in load-sharing pass {} \
                 (the asperities carry up to {:.1}% of a contact's load; composite roughness \
                 {:.3e} m): {e}",
                pass.film_passes + 1,
                100.0 * (1.0 - least),
                asperity.roughness
            ),
        })?;
        let last = pass.clone();
        pass = ToothPass {
            steps: pass.steps + next.steps,
            max_iterations: pass.max_iterations.max(next.max_iterations),
            newton_iterations: pass.newton_iterations + next.newton_iterations,
            krylov_iterations: pass.krylov_iterations + next.krylov_iterations,
            film_passes: pass.film_passes + 1,
            step_splits: pass.step_splits + next.step_splits,
            feasibility_lifts: pass.feasibility_lifts + next.feasibility_lifts,
            euler_fallbacks: pass.euler_fallbacks + next.euler_fallbacks,
            continuations: pass.continuations + next.continuations,
            refinements: pass.refinements + next.refinements,
            nodes: pass.nodes.max(next.nodes),
            work: pass.work + next.work,
            max_residual: pass.max_residual.max(next.max_residual),
            max_load_error: pass.max_load_error.max(next.max_load_error),
            ..next
        };
        previous = Some(last);
    }
    // Boundary friction of the asperity share, in the sliding direction of
    // F_sn (sign of U2 - U1; 0 at the pitch point).
    for (s, v) in pass.knots.iter_mut() {
        let (u1, u2) = gear.surface_speeds(*s, omega1);
        let direction = if u2 > u1 {
            1.0
        } else if u2 < u1 {
            -1.0
        } else {
            0.0
        };
        v.sliding_traction += asperity.boundary_friction * v.asperity_load * direction;
    }
    Ok(pass)
}

/// Largest change of a knot's film share (fraction of the load) that ends
/// the load-sharing passes of `tooth_pass`: 1e-4 of the load, i.e. the
/// boundary friction is settled to 1e-4 mu_b of the friction coefficient.
pub const SHARE_TOLERANCE: f64 = 1.0e-4;

/// Most film passes of `tooth_pass` with rough flanks (the first, smooth,
/// one included). The example's passes settle in 3-4 (docs/efficiency.md).
pub const MAX_FILM_PASSES: usize = 12;

/// Smallest ratio of a knot's next film share to its last one in the
/// load-sharing passes of `tooth_pass`.
const MIN_SHARE_STEP: f64 = 0.5;

/// Bounds of the film exponent d ln h / d ln(1/f) measured between two
/// passes (`measured_film_exponent`): from nearly rigid (0) to the rigid-isoviscous
/// limit h ~ 1/f (1, Martin's h = 4.89 eta0 u R/w at load w f), with margin.
const FILM_EXPONENT_RANGE: (f64, f64) = (0.02, 2.0);

/// The film's exponent d ln h / d ln(1/f) between two passes: the median,
/// over the knots of `now` whose share moved by more than 1% since `before`
/// (where the ratio is not dominated by the EHL tolerance), of
/// ln(h_now/h_before)/ln(f_before/f_now), in `FILM_EXPONENT_RANGE`; `None`
/// with fewer than `MIN_EXPONENT_KNOTS` such knots. One exponent for the
/// whole pass: it changes slowly along the path, and a per-knot ratio
/// between passes with different knots is noisy.
fn measured_film_exponent(before: &ToothPass, now: &ToothPass) -> Option<f64> {
    let mut ratios: Vec<f64> = now
        .knots
        .iter()
        .zip(knot_sides(&now.knots))
        .filter_map(|((s, v), side)| {
            let b = before.eval(*s, side);
            let d = (film_share_of(&b) / film_share_of(v)).ln();
            (d.abs() > 0.01 && b.central_film > 0.0 && v.central_film > 0.0)
                .then(|| (v.central_film / b.central_film).ln() / d)
        })
        .collect();
    if ratios.len() < MIN_EXPONENT_KNOTS {
        return None;
    }
    ratios.sort_by(f64::total_cmp);
    Some(ratios[ratios.len() / 2].clamp(FILM_EXPONENT_RANGE.0, FILM_EXPONENT_RANGE.1))
}

/// Knots a measured film exponent needs (`measured_film_exponent`).
const MIN_EXPONENT_KNOTS: usize = 5;

/// The side of each knot: `Left` for the first of two knots at one
/// position (a jump's left limit), else `Right`.
fn knot_sides<T>(knots: &[(f64, T)]) -> Vec<Side> {
    (0..knots.len())
        .map(|i| {
            if i + 1 < knots.len() && knots[i + 1].0 == knots[i].0 {
                Side::Left
            } else {
                Side::Right
            }
        })
        .collect()
}

/// The film share f of the load a knot's film carried: 1 - W_a/W_n.
fn film_share_of(v: &PassValues) -> f64 {
    if v.load > 0.0 {
        1.0 - v.asperity_load / v.load
    } else {
        1.0
    }
}

/// The share of a knot list (s, f) at `s` (linear between knots, one-sided
/// at a jump).
fn share_at(shares: &[(f64, f64)], s: f64, side: Side) -> f64 {
    eval_knots(shares, s, side, |a, b, f| a + f * (b - a))
}

/// One transient tooth pass (`tooth_pass`); with `shares`, the film at
/// each position carries the share f of the load, with modulus f E'
/// (`mixed` module docs), and each knot records W_n and W_a = W_n (1 - f).
#[allow(clippy::too_many_arguments)]
fn film_pass(
    gear: &GearPair,
    table: &MeshTable,
    lubricant: &Lubricant,
    omega1: f64,
    nominal_load: f64,
    options: &PassOptions,
    snapshot_at: &[f64],
    shares: Option<&[(f64, f64)]>,
) -> Result<ToothPass, DampingError> {
    if !(omega1.is_finite() && omega1 > 0.0) {
        return Err(DampingError::Parameter {
            field: "nominalSpeed",
            value: omega1,
            reason:
                "the EHL damping needs a positive pinion speed (the film is formed by entrainment)"
                    .into(),
        });
    }
    if !(options.courant_number.is_finite() && options.courant_number > 0.0) {
        return Err(DampingError::Parameter {
            field: "courantNumber",
            value: options.courant_number,
            reason: "must be positive".into(),
        });
    }
    let floor = MIN_LOAD_FRACTION * nominal_load.abs().max(f64::MIN_POSITIVE);
    let intervals = loaded_intervals(gear, table, floor);
    let grids: Vec<usize> = intervals
        .iter()
        .map(|&interval| pass_nodes(gear, table, lubricant, omega1, floor, interval, options))
        .collect();
    let budget = pass_work_budget(gear, table, omega1, floor, &intervals, &grids, options);
    let mut pass = ToothPass {
        knots: Vec::new(),
        steps: 0,
        max_iterations: 0,
        newton_iterations: 0,
        krylov_iterations: 0,
        snapshots: Vec::new(),
        load_floor: floor,
        step_splits: 0,
        feasibility_lifts: 0,
        euler_fallbacks: 0,
        continuations: 0,
        refinements: 0,
        nodes: 0,
        max_residual: 0.0,
        max_load_error: 0.0,
        film_passes: 1,
        work: 0,
        work_budget: budget,
    };
    if intervals.is_empty() {
        // A pair that never carries the floor: no film anywhere.
        pass.knots = vec![
            (gear.sap, PassValues::default()),
            (gear.pinion_tip, PassValues::default()),
        ];
        return Ok(pass);
    }
    let mut meter = WorkMeter {
        used: 0,
        budget,
        weight: 1,
    };
    for (&interval, &nodes) in intervals.iter().zip(&grids) {
        let mut ehl = EhlOptions {
            nodes,
            ..options.ehl
        };
        let mut refinements = 0;
        let part = loop {
            let opts = PassOptions { ehl, ..*options };
            // An iteration on the refined grid costs (N - 1)/(N0 - 1) of the
            // a-priori grid's (the steps follow the grid, and so does each
            // Newton iteration's linear solve).
            meter.weight = (ehl.nodes - 1) / (nodes - 1).max(1);
            match pass_interval(
                gear,
                table,
                lubricant,
                omega1,
                floor,
                interval,
                &opts,
                snapshot_at,
                shares,
                &mut meter,
            ) {
                Ok(part) => break part,
                Err(DampingError::Ehl { source, .. })
                    if matches!(*source, EhlError::NotConverged { .. })
                        && refinements < MAX_PASS_REFINEMENTS =>
                {
                    refinements += 1;
                    ehl.nodes = 2 * ehl.nodes - 1;
                }
                Err(e) => return Err(e),
            }
        };
        pass.refinements += refinements;
        pass.nodes = pass.nodes.max(ehl.nodes);
        pass.absorb(part);
    }
    pass.work = meter.used;
    Ok(pass)
}

/// Work of a tooth pass so far (`used`, Newton iterations in units of the
/// a-priori grid), its budget, and the weight of one iteration on the
/// grid now solved (`film_pass`).
struct WorkMeter {
    used: usize,
    budget: usize,
    weight: usize,
}

/// Newton iterations per a-priori step a tooth pass may spend over all its
/// retries (`pass_work_budget`). A pass that converges without a retry
/// takes about 2-4 iterations per step from the predictor; a grid
/// refinement reruns the pass at 4 times its work (twice the steps, each
/// iteration on twice the nodes), so a pass that converges only on its
/// second refinement costs 1 + 4 + 16 = 21 unretried passes plus the
/// failed Newton solves before each refinement. 100 leaves that case a
/// margin of about 2 (the corpus's most expensive pass, docs/damping.md
/// "Work bound"), and bounds a pass that cannot converge to about 30
/// unretried passes instead of the product of all the retries (each failed
/// Newton solve up to 200 iterations, x 2 starts x implicit Euler x 6 step
/// splits x 8 continuation parts x 2 refinements).
pub const PASS_WORK_MULTIPLE: f64 = 20.0;

/// The work budget of a tooth pass over `intervals` with the a-priori
/// grids `grids` (`pass_nodes`): `options.work_multiple` Newton iterations
/// per a-priori step, the a-priori steps being the interval's length over
/// the fine step (`courant_number` Courant steps of the interval's grid,
/// dx/u_r of its reference instant, the largest Hertz half-width), plus
/// one per interval. Deterministic: it depends on the pass's inputs only,
/// not on the machine, the thread count or the time taken.
pub fn pass_work_budget(
    gear: &GearPair,
    table: &MeshTable,
    omega1: f64,
    floor: f64,
    intervals: &[(f64, f64)],
    grids: &[usize],
    options: &PassOptions,
) -> usize {
    let v_loa = gear.pinion.base_radius * omega1;
    let steps: f64 = intervals
        .iter()
        .zip(grids)
        .map(|(&(s_on, s_off), &nodes)| {
            let probes = path_conditions(gear, table, omega1, floor, (s_on, s_off));
            let reference = grid_reference(&probes);
            let dx = (options.ehl.outlet - options.ehl.inlet) / (nodes.max(2) - 1) as f64;
            let ds = options.courant_number * dx * reference.hertz_half_width()
                / reference.rolling_speed()
                * v_loa;
            let n = ((s_off - s_on) / ds).ceil();
            if n.is_finite() { n.max(0.0) + 1.0 } else { 1.0 }
        })
        .sum();
    let budget = options.work_multiple * steps;
    if budget.is_finite() && budget > 0.0 {
        budget.min(usize::MAX as f64 / 2.0) as usize
    } else {
        0
    }
}

/// The grid reference of a pass interval: the instant with the largest
/// Hertz half-width among `probes` (`path_conditions`).
fn grid_reference(probes: &[ContactConditions]) -> ContactConditions {
    let mut reference = probes[0];
    for c in probes {
        if c.hertz_half_width() > reference.hertz_half_width() {
            reference = *c;
        }
    }
    reference
}

/// Times a tooth pass that failed is run again on a grid with twice the
/// nodes (129 -> 257 -> 513 by default; each costs about four times the
/// pass, as the time step follows the grid).
pub const MAX_PASS_REFINEMENTS: usize = 2;

/// Times one planned step of the pass is halved when its Newton solve fails
/// (down to 1/64 of it).
pub const MAX_STEP_SPLITS: usize = 6;

/// The largest relative central-film error the pass grid may have anywhere
/// along the path by `ehl::resolution::film_grid_error` (judged a priori
/// from the conditions). The discrete problem loses its positive-film
/// solution near 1; at the map corners of the example pair the default
/// grid is at most ~0.2 (no refinement there).
pub const PASS_FILM_ERROR_TARGET: f64 = 0.25;

/// Nodes of the pass grid over `interval` (`tooth_pass`):
/// `options.ehl.nodes` or more (2^k (N - 1) + 1), so that the spacing keeps
/// the expected film error (`ehl::resolution::film_grid_error`) of every
/// position of the path within `PASS_FILM_ERROR_TARGET`.
pub fn pass_nodes(
    gear: &GearPair,
    table: &MeshTable,
    lubricant: &Lubricant,
    omega1: f64,
    floor: f64,
    interval: (f64, f64),
    options: &PassOptions,
) -> usize {
    let probes = path_conditions(gear, table, omega1, floor, interval);
    let a_max = probes
        .iter()
        .map(ContactConditions::hertz_half_width)
        .fold(0.0, f64::max);
    let dx_needed = probes
        .iter()
        .map(|c| resolution::spacing_for_film_error(PASS_FILM_ERROR_TARGET, c, lubricant))
        .fold(f64::INFINITY, f64::min);
    let length = (options.ehl.outlet - options.ehl.inlet) * a_max;
    let mut nodes = options.ehl.nodes;
    while length / (nodes - 1) as f64 > dx_needed && 2 * nodes - 1 <= MAX_PASS_NODES {
        nodes = 2 * nodes - 1;
    }
    nodes
}

/// Largest grid the a-priori choice of `pass_nodes` gives a pass (the
/// refinements of `tooth_pass` may double it once more).
pub const MAX_PASS_NODES: usize = 2049;

/// The conditions at `n_probe + 1` positions of `interval` and at both
/// limits of every load jump on the way (the grid reference takes the
/// largest Hertz half-width among them).
fn path_conditions(
    gear: &GearPair,
    table: &MeshTable,
    omega1: f64,
    floor: f64,
    (s_on, s_off): (f64, f64),
) -> Vec<ContactConditions> {
    let n_probe = 64;
    let mut out = Vec::with_capacity(2 * n_probe + 2);
    for i in 0..=n_probe {
        let s = s_on + (s_off - s_on) * i as f64 / n_probe as f64;
        for side in [Side::Left, Side::Right] {
            out.push(conditions(
                gear,
                s,
                pair_load(gear, table, s, side),
                floor,
                omega1,
            ));
        }
    }
    out
}

/// The intervals of the path [s_A, s_E] on which the pair carries at least
/// `floor` \[N\], from the load table (piecewise linear between its knots,
/// jumps exact): each (s_on, s_off) with the load >= floor inside. The
/// whole path when the pair never drops below the floor (no relief).
pub fn loaded_intervals(gear: &GearPair, table: &MeshTable, floor: f64) -> Vec<(f64, f64)> {
    let (sa, se, pb) = (gear.sap, gear.pinion_tip, gear.base_pitch);
    let tol = 1e-9 * pb;
    // The pair's load at every table knot along its path, in path order
    // (a jump is two entries at one position, left limit first).
    let mut samples: Vec<(f64, f64)> = Vec::new();
    for j in 0..crate::model::mesh_table::MAX_PAIRS {
        for (phase, point) in table.knots() {
            let s = sa + phase + j as f64 * pb;
            let pair = &point.pairs[j];
            if pair.in_contact && s >= sa - tol && s <= se + tol {
                samples.push((s.clamp(sa, se), pair.load.abs()));
            }
        }
    }
    samples.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut intervals = Vec::new();
    let mut start: Option<f64> = None;
    let mut previous: Option<(f64, f64)> = None;
    for &(s, load) in &samples {
        let loaded = load >= floor;
        let crossing = |(s0, l0): (f64, f64)| {
            if s > s0 && (load - l0).abs() > 0.0 {
                s0 + (floor - l0) / (load - l0) * (s - s0)
            } else {
                s
            }
        };
        match (start, loaded) {
            (None, true) => start = Some(previous.map_or(s, crossing)),
            (Some(on), false) => {
                let off = previous.map_or(s, crossing);
                if off > on + tol {
                    intervals.push((on, off));
                }
                start = None;
            }
            _ => {}
        }
        previous = Some((s, load));
    }
    if let Some(on) = start.filter(|&on| se > on + tol) {
        intervals.push((on, se));
    }
    intervals
}

/// One planned step of the pass with the globalization of `tooth_pass`:
/// the solver's position `s` and the last step taken.
struct PassStepper {
    solver: TransientSolver,
    /// Position of the solver \[m\] and of its time origin.
    s: f64,
    s0: f64,
    v_loa: f64,
    last_step: f64,
    /// A step was split since the last planned step taken in one piece:
    /// the next steps grow by at most `GRADING_RATIO` from the last one.
    recovering: bool,
    splits: usize,
}

impl PassStepper {
    /// Advances to the planned position `s1` with `c1` there; `at(s)` gives
    /// the conditions at an intermediate position. Appends every step taken
    /// (position, summary): one unless the step had to be split.
    fn advance(
        &mut self,
        s1: f64,
        c1: &ContactConditions,
        at: &dyn Fn(f64) -> ContactConditions,
        out: &mut Vec<(f64, StepSummary)>,
    ) -> Result<(), EhlError> {
        let grown = |remaining: f64, last: f64| {
            let h = GRADING_RATIO * last;
            if remaining <= h {
                remaining
            } else if remaining < 2.0 * h {
                0.5 * remaining
            } else {
                h
            }
        };
        let mut h = s1 - self.s;
        if self.recovering && h > GRADING_RATIO * self.last_step {
            h = grown(h, self.last_step);
        }
        let whole = h >= s1 - self.s;
        let mut splits = 0;
        loop {
            let land = h >= (s1 - self.s) * (1.0 - 1e-12);
            let target = if land { s1 } else { self.s + h };
            let c = if land { *c1 } else { at(target) };
            match self.solver.step((target - self.s0) / self.v_loa, &c) {
                Ok(summary) => {
                    out.push((target, summary));
                    self.last_step = target - self.s;
                    self.s = target;
                    if land {
                        if splits == 0 && whole {
                            self.recovering = false;
                        }
                        return Ok(());
                    }
                    h = grown(s1 - self.s, self.last_step);
                }
                Err(EhlError::NotConverged { .. }) if splits < MAX_STEP_SPLITS => {
                    splits += 1;
                    self.splits += 1;
                    self.recovering = true;
                    h *= 0.5;
                }
                Err(e) => return Err(e),
            }
        }
    }
}

/// The pass over one loaded interval (`tooth_pass`) with the grid of
/// `options`.
#[allow(clippy::too_many_arguments)]
fn pass_interval(
    gear: &GearPair,
    table: &MeshTable,
    lubricant: &Lubricant,
    omega1: f64,
    floor: f64,
    (s_on, s_off): (f64, f64),
    options: &PassOptions,
    snapshot_at: &[f64],
    shares: Option<&[(f64, f64)]>,
    meter: &mut WorkMeter,
) -> Result<ToothPass, DampingError> {
    let v_loa = gear.pinion.base_radius * omega1;
    let nodes = options.ehl.nodes;
    let ehl_err = |s: f64| {
        move |e: EhlError| DampingError::Ehl {
            position: s,
            source: Box::new(e),
            nodes,
        }
    };
    // Reference for the grid: the largest Hertz half-width along the path.
    let probes = path_conditions(gear, table, omega1, floor, (s_on, s_off));
    let reference = grid_reference(&probes);
    // The film's share of the load and of E' at s (1 for smooth flanks:
    // the conditions are then exactly the smooth pass's).
    let share = |s: f64, side: Side| shares.map_or(1.0, |k| share_at(k, s, side));
    let film = |c: ContactConditions, f: f64| {
        if shares.is_some() {
            ContactConditions {
                load_per_length: c.load_per_length * f,
                e_prime: c.e_prime * f,
                ..c
            }
        } else {
            c
        }
    };
    // A knot's values: with shares, W_n is the whole load and W_a its
    // asperity share.
    let b = gear.face_width;
    let values_at = |summary: &StepSummary, f: f64| {
        let mut v = PassValues::from_summary(summary, b);
        if shares.is_some() {
            v.load /= f;
            v.asperity_load = v.load * (1.0 - f);
        }
        v
    };
    let first_share = share(s_on, Side::Right);
    let first = film(
        conditions(
            gear,
            s_on,
            pair_load(gear, table, s_on, Side::Right),
            floor,
            omega1,
        ),
        first_share,
    );
    let mut solver = TransientSolver::new(lubricant, &reference, 0.0, &first, &options.ehl)
        .map_err(ehl_err(s_on))?;
    solver.meter_work(meter.used, meter.budget, meter.weight);
    meter.used = solver.work();
    if meter.used > meter.budget {
        return Err(ehl_err(s_on)(EhlError::WorkBudget {
            work: meter.used,
            budget: meter.budget,
        }));
    }
    let ds_target = options.courant_number * solver.courant_time_step() * v_loa;
    let mut knots = vec![(s_on, values_at(&solver.summary(), first_share))];
    let mut wanted: Vec<f64> = snapshot_at.to_vec();
    wanted.sort_by(f64::total_cmp);
    let mut wanted = wanted.into_iter().peekable();
    let mut snapshots = Vec::new();
    while wanted.peek().is_some_and(|&w| w <= s_on) {
        snapshots.push((s_on, solver.solution()));
        wanted.next();
    }
    let mut steps = 0usize;
    let mut max_iterations = solver.summary().iterations;
    let (mut newton_iterations, mut krylov_iterations) = (0usize, 0usize);
    let (mut max_residual, mut max_load_error) =
        (solver.summary().residual, solver.summary().load_error);
    let stops = pass_stops(gear, (s_on, s_off), ds_target, snapshot_at);
    let mut s_prev = s_on;
    let mut after_break = false;
    let tol = 1e-9 * gear.base_pitch;
    let to_pitch = |x: f64| (x - gear.pitch_point).abs() <= tol;
    // Step sizes: fine (`courant_number`) at the start, half of it on both
    // sides of a load break (`BREAK_STEP_FRACTION`), graded down towards the pitch
    // point and up from it (`PITCH_STEP_FRACTION`), growing by at most
    // `GRADING_RATIO` per step to the coarse cap (`coarse_courant_number`)
    // elsewhere.
    let ds_coarse = ds_target * (options.coarse_courant_number / options.courant_number).max(1.0);
    let ds_far = ds_target * options.far_courant_number / options.courant_number;
    // One transit of the EHL domain: N - 1 Courant-1 steps, along the LOA.
    let transit = (options.ehl.nodes as f64 - 1.0) * solver.courant_time_step() * v_loa;
    let mut last_break = s_on;
    let mut last_step = ds_target / GRADING_RATIO;
    let mut stepper = PassStepper {
        solver,
        s: s_on,
        s0: s_on,
        v_loa,
        last_step,
        recovering: false,
        splits: 0,
    };
    let at = |x: f64| {
        film(
            conditions(
                gear,
                x,
                pair_load(gear, table, x, Side::Right),
                floor,
                omega1,
            ),
            share(x, Side::Right),
        )
    };
    let mut taken = Vec::new();
    for &(stop, is_break) in &stops {
        let pitch_step = |solver: &TransientSolver| {
            let now = solver.summary();
            let width = eyring_width(lubricant, &now, gear, omega1);
            (PITCH_STEP_FRACTION * options.courant_number * width).min(ds_target)
        };
        let mut h_start = if s_prev == s_on {
            ds_target
        } else if after_break {
            BREAK_STEP_FRACTION * ds_target
        } else {
            ds_coarse
        };
        if to_pitch(s_prev) {
            h_start = pitch_step(&stepper.solver);
        }
        let h_start = h_start.min(last_step * GRADING_RATIO);
        let r_start = if to_pitch(s_prev) {
            PITCH_GRADING_RATIO
        } else {
            GRADING_RATIO
        };
        let end = if to_pitch(stop) {
            (pitch_step(&stepper.solver), PITCH_GRADING_RATIO)
        } else if is_break {
            (BREAK_STEP_FRACTION * ds_target, GRADING_RATIO)
        } else {
            (ds_coarse, GRADING_RATIO)
        };
        if after_break {
            last_break = s_prev;
        }
        let far = (last_break + transit, ds_far);
        let points = segment_points(s_prev, stop, (h_start, r_start), end, ds_coarse, far);
        last_step = match points.len() {
            0 => last_step,
            1 => points[0] - s_prev,
            k => points[k - 1] - points[k - 2],
        };
        let n = points.len();
        for (i, &s) in points.iter().enumerate() {
            let i = i + 1;
            // Landing on a load break: the left limit (the load before it).
            let side = if i == n && is_break {
                Side::Left
            } else {
                Side::Right
            };
            let f = share(s, side);
            let c = film(
                conditions(gear, s, pair_load(gear, table, s, side), floor, omega1),
                f,
            );
            taken.clear();
            let advanced = stepper.advance(s, &c, &at, &mut taken);
            meter.used = stepper.solver.work();
            advanced.map_err(ehl_err(s))?;
            for (x, summary) in &taken {
                steps += 1;
                max_iterations = max_iterations.max(summary.iterations);
                newton_iterations += summary.iterations;
                krylov_iterations += summary.krylov_iterations;
                max_residual = max_residual.max(summary.residual);
                max_load_error = max_load_error.max(summary.load_error);
                // A split step's intermediate positions take the share there.
                let fx = if *x == s { f } else { share(*x, Side::Right) };
                let values = values_at(summary, fx);
                if after_break {
                    // Right limit of the previous break: the first step after it.
                    let s_break = knots[knots.len() - 1].0;
                    knots.push((s_break, values));
                    after_break = false;
                }
                knots.push((*x, values));
            }
            while wanted.peek().is_some_and(|&w| w <= s) {
                snapshots.push((s, stepper.solver.solution()));
                wanted.next();
            }
        }
        after_break = is_break;
        s_prev = stop;
    }
    Ok(ToothPass {
        knots,
        steps,
        max_iterations,
        newton_iterations,
        krylov_iterations,
        snapshots,
        load_floor: floor,
        step_splits: stepper.splits,
        feasibility_lifts: stepper.solver.feasibility_lifts(),
        euler_fallbacks: stepper.solver.euler_fallbacks(),
        continuations: stepper.solver.continuations(),
        refinements: 0,
        nodes: options.ehl.nodes,
        max_residual,
        max_load_error,
        film_passes: 1,
        work: 0,
        work_budget: meter.budget,
    })
}

/// Writes D_n, F_sn, F_rn and the film outputs of `pass` into every pair
/// slot of `table` that is in contact (slot j at s = s_A + phase + j p_b),
/// using the left limit on the first and the right limit on the second of
/// two knots at one phase, and the left limit at phase p_b (the end of the
/// period). The table's jump phases are exactly the images of the pass's
/// load breaks (pair j leaves at s_E, enters at s_A), so each jump of the
/// table takes both limits from the pass. Between knots the table is linear
/// in phase; first `refine_table` adds the pass's own (denser, about
/// ds = 2 dx r_b1/u_r) knots where the table would miss the pass by more
/// than `TABLE_REFINE_TOLERANCE`, so the cycle statistics of the filled
/// table agree with the exact path integral of the pass (< 1e-4 at the
/// baseline; tests/damping_models.rs).
pub fn fill_table(table: &mut MeshTable, gear: &GearPair, pass: &ToothPass) {
    refine_table(table, gear, pass);
    fill_from_pass(table, gear, pass);
}

/// `fill_table` for both contact histories (docs/damping.md, "Four
/// quadrants"): `table` gets the pass's own knots of both passes where its
/// chords would miss them, then the film of the pinion-driven `forward`
/// pass; the returned table (the same knots and quasi-static fields) the
/// film of the gear-driven `reverse` pass (`reversed_tooth_pass`, or
/// `forward` itself for a pair that is its own exchange), read on the
/// pair's own line (`ToothPass::mirrored`): `MeshModel::reverse_table`.
pub fn fill_tables(
    table: &mut MeshTable,
    gear: &GearPair,
    forward: &ToothPass,
    reverse: &ToothPass,
) -> MeshTable {
    let reverse = reverse.mirrored(gear.line_of_action_length);
    refine_table(table, gear, forward);
    refine_table(table, gear, &reverse);
    let mut out = table.clone();
    fill_from_pass(table, gear, forward);
    fill_from_pass(&mut out, gear, &reverse);
    out
}

/// The filling step of `fill_table` on the table's own knots (no
/// refinement): D_n, F_sn, F_rn (scaled below the load floor), the central
/// film and max eta* of every pair slot in contact from `pass`.
pub fn fill_from_pass(table: &mut MeshTable, gear: &GearPair, pass: &ToothPass) {
    let phases: Vec<f64> = table.knots().map(|(s, _)| s).collect();
    let n = phases.len();
    let pb = gear.base_pitch;
    for (i, point) in table.points_mut().iter_mut().enumerate() {
        let side = if i + 1 < n && phases[i + 1] == phases[i] || i + 1 == n {
            Side::Left
        } else {
            Side::Right
        };
        for (j, pair) in point.pairs.iter_mut().enumerate() {
            if !pair.in_contact {
                continue;
            }
            let s = gear.sap + phases[i] + j as f64 * pb;
            let v = pass.eval(s, side);
            // Below the load floor the film carries (nearly) nothing: scale
            // the floor film's forces down to zero (MIN_LOAD_FRACTION).
            let share = if pass.load_floor > 0.0 {
                (pair.load.abs() / pass.load_floor).min(1.0)
            } else {
                1.0
            };
            pair.damping = share * v.damping;
            pair.sliding_traction = share * v.sliding_traction;
            pair.rolling_traction = share * v.rolling_traction;
            pair.asperity_load = share * v.asperity_load;
            pair.central_film = v.central_film;
            pair.max_effective_viscosity = v.max_effective_viscosity;
        }
    }
}

/// Smallest distance between an inserted knot and an existing one, as a
/// fraction of the base pitch (well below the p_b/400 table spacing, well
/// above round-off).
const KNOT_MERGE_FRACTION: f64 = 1.0e-9;

/// Largest deviation of the pass from the table's linear interpolation that
/// `refine_table` accepts: relative to the local D_n, and to the largest
/// |F_rn| of the pass for the rolling traction (which changes sign).
pub const TABLE_REFINE_TOLERANCE: f64 = 1.0e-3;

/// Inserts the pass's own knots (as table phases) into every table interval
/// where the table's chord misses the pass by more than
/// `TABLE_REFINE_TOLERANCE` at a pass knot, for any pair slot. That is where
/// D_n is sharply curved: the pitch-point peak (pure rolling, eta* = eta;
/// half-width ~0.05 mm against the table's p_b/400 = 22 um spacing) and the
/// squeeze transients just after LPSTC and HPSTC. Elsewhere the table keeps
/// its load-distribution knots. The load-table fields are linear between
/// their knots, so the new knots (`MeshTable::eval` there) leave them
/// unchanged; jump phases are never touched (the pass has no knot strictly
/// inside a table interval at a jump). Without this the table's peak
/// (zetaMax) was ~0.8% below the pass's.
fn refine_table(table: &mut MeshTable, gear: &GearPair, pass: &ToothPass) {
    let pb = gear.base_pitch;
    let tol = KNOT_MERGE_FRACTION * pb;
    let knots: Vec<(f64, MeshPoint)> = table.knots().map(|(x, p)| (x, *p)).collect();
    let fr_scale = pass
        .knots
        .iter()
        .map(|(_, v)| v.rolling_traction.abs())
        .fold(0.0, f64::max);
    let mut extra: Vec<f64> = Vec::new();
    for w in knots.windows(2) {
        let (x0, x1) = (w[0].0, w[1].0);
        if x1 - x0 <= 2.0 * tol {
            continue;
        }
        for j in 0..crate::model::mesh_table::MAX_PAIRS {
            if !(w[0].1.pairs[j].in_contact && w[1].1.pairs[j].in_contact) {
                continue;
            }
            let offset = gear.sap + j as f64 * pb;
            let (s0, s1) = (offset + x0, offset + x1);
            let a = pass.eval(s0, Side::Right);
            let b = pass.eval(s1, Side::Left);
            let lo = pass.knots.partition_point(|(s, _)| *s <= s0 + tol);
            let hi = pass.knots.partition_point(|(s, _)| *s < s1 - tol);
            if lo >= hi {
                continue;
            }
            let inside = &pass.knots[lo..hi];
            let off = inside.iter().any(|(s, v)| {
                let f = (s - s0) / (s1 - s0);
                let d = a.damping + f * (b.damping - a.damping);
                let r = a.rolling_traction + f * (b.rolling_traction - a.rolling_traction);
                (v.damping - d).abs() > TABLE_REFINE_TOLERANCE * v.damping.abs()
                    || (v.rolling_traction - r).abs() > TABLE_REFINE_TOLERANCE * fr_scale
            });
            if off {
                extra.extend(inside.iter().map(|(s, _)| s - offset));
            }
        }
    }
    if extra.is_empty() {
        return;
    }
    if let Ok(t) = insert_knots(table, extra) {
        *table = t;
    }
}

/// `table` with knots added at the phases `extra` (sorted and deduplicated
/// here; a phase within `KNOT_MERGE_FRACTION` p_b of an existing knot is
/// skipped), their values `MeshTable::eval` there. The load-table fields
/// are linear between their knots, so they are unchanged; jumps (two knots
/// at one phase) are kept as they are.
pub fn insert_knots(table: &MeshTable, mut extra: Vec<f64>) -> Result<MeshTable, KnotError> {
    let pb = table.period();
    let tol = KNOT_MERGE_FRACTION * pb;
    extra.retain(|x| x.is_finite() && *x > tol && *x < pb - tol);
    extra.sort_by(f64::total_cmp);
    extra.dedup_by(|a, b| (*a - *b).abs() <= tol);
    let knots: Vec<(f64, MeshPoint)> = table.knots().map(|(x, p)| (x, *p)).collect();
    let mut merged = Vec::with_capacity(knots.len() + extra.len());
    let mut extra = extra.into_iter().peekable();
    for (x, p) in knots {
        while let Some(&e) = extra.peek() {
            if e < x - tol {
                merged.push((e, table.eval(e)));
                extra.next();
            } else {
                if e <= x + tol {
                    extra.next(); // coincides with a table knot
                }
                break;
            }
        }
        merged.push((x, p));
    }
    MeshTable::new(pb, merged)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::mesh_table::{MeshPoint, PairPoint};

    fn example_modal() -> ModalData {
        // Unity-ratio example pair (docs/model.md sec. 7): r_b = 70.4769 mm,
        // phi = 20 deg, J from params::steel_disk_inertia.
        let j = crate::model::params::ModelParameters::default()
            .inertias()
            .0;
        ModalData {
            base_radius1: 0.0704769,
            base_radius2: 0.0704769,
            j1: j,
            j2: j,
            pressure_angle: 20.0_f64.to_radians(),
            mean_stiffness: 4.0e8,
        }
    }

    fn one_pair(s: f64, t1t2: f64, d: f64) -> MeshPoint {
        let mut p = MeshPoint::default();
        p.pairs[0] = PairPoint {
            in_contact: true,
            position: s,
            radius1: s,
            radius2: t1t2 - s,
            damping: d,
            ..Default::default()
        };
        p
    }

    /// Module doc (*): for a unity-ratio pair the full-radii mesh-mode
    /// damping equals tan^2(phi) sum D_n at every contact position, because
    /// R1n + R2n = T1T2 = 2 r_b tan(phi). Tolerance: round-off (1e-12 rel).
    #[test]
    fn full_and_pitch_agree_for_unity_ratio() {
        let m = example_modal();
        let t1t2 = 2.0 * m.base_radius1 * m.pressure_angle.tan();
        for s in [0.0179, 0.0246, 0.0257, 0.0267, 0.0334] {
            let p = one_pair(s, t1t2, 1234.0);
            let a = m.loa_damping(DampingModel::EhlPitch, &p);
            let b = m.loa_damping(DampingModel::EhlFull, &p);
            assert!((a - b).abs() < 1e-12 * a, "s = {s}: {a} vs {b}");
        }
    }

    /// (*) with pitch radii is eq. (12a) for any ratio and inertias: a 2:1
    /// pair with unequal inertias, R_k = r_k tan(phi). Tolerance 1e-12 rel.
    #[test]
    fn full_reduces_to_pitch_with_pitch_radii() {
        let m = ModalData {
            base_radius1: 0.03,
            base_radius2: 0.06,
            j1: 0.002,
            j2: 0.03,
            pressure_angle: 0.36,
            mean_stiffness: 3e8,
        };
        let t = m.pressure_angle.tan();
        let mut p = MeshPoint::default();
        p.pairs[0] = PairPoint {
            in_contact: true,
            radius1: m.base_radius1 * t,
            radius2: m.base_radius2 * t,
            damping: 500.0,
            ..Default::default()
        };
        let a = m.loa_damping(DampingModel::EhlPitch, &p);
        let b = m.loa_damping(DampingModel::EhlFull, &p);
        assert!((a - b).abs() < 1e-12 * a);
    }

    /// A square wave of duty d between 0 and 1 has mean d and first-harmonic
    /// amplitude (2/pi) |sin(pi d)| (Fourier series of a rectangular pulse).
    /// Tolerance 1e-9: the table is exactly piecewise constant.
    #[test]
    fn harmonics_of_a_square_wave() {
        let d = 0.3;
        let pt = |k: f64| MeshPoint {
            stiffness: k,
            ..Default::default()
        };
        let t = MeshTable::new(
            1.0,
            vec![(0.0, pt(1.0)), (d, pt(1.0)), (d, pt(0.0)), (1.0, pt(0.0))],
        )
        .unwrap();
        let st = cycle_stats(&t, |p| p.stiffness);
        assert!((st.mean - d).abs() < 1e-9);
        let pi = std::f64::consts::PI;
        for k in 1..=3 {
            let expect = 2.0 / (pi * k as f64) * (pi * k as f64 * d).sin().abs();
            assert!((st.harmonics[k - 1] - expect).abs() < 1e-9, "k = {k}");
        }
        assert_eq!(st.max, 1.0);
        assert_eq!(st.min, 0.0);
    }
}
