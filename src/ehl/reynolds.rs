//! The discrete EHL system and its semismooth Newton-Krylov solver.
//!
//! **Scaling.** Reference scales fixed for a solve (or a whole transient pass):
//! half-width a \[m\], pressure p_s \[Pa\], radius R_ref \[m\], speed u_ref \[m/s\];
//! x = a X, p = p_s P, h = h_s H with h_s = a^2/R_ref, t = (a/u_ref) T. The
//! equations of [`super`] become
//!
//! ```text
//! (R)  d/dX( eps dP/dX ) - c_u d(rho H)/dX - d(rho H)/dT = 0,
//!      eps = rho H^3/(eta_f lambda),  lambda = 12 eta0 u_ref R_ref^2/(a^3 p_s),  c_u = u_r/u_ref
//! (F)  H = H0 + g X^2/2 + kappa sum_j K_{i-j} P_j,  g = R_ref/R,  kappa = 4 p_s R_ref/(pi E' a)
//! (W)  dX sum_i P_i = w/(p_s a)
//! ```
//!
//! rho = rho/rho0 and eta = eta/eta0 (dimensionless), with the Hertz scales
//! of the conditions (a = b, p_s = p_h, R_ref = R, u_ref = u_r) giving the
//! classical form of Venner and Lubrecht (2000): kappa = 1/pi, load pi/2.
//!
//! **Discretisation** (finite volume on a uniform grid): Poiseuille flux
//! eps_{i+1/2} (P_{i+1} - P_i)/dX with eps_{i+1/2} = (eps_i + eps_{i+1})/2
//! (second order); wedge term by second-order upwind differences
//! (3 q_i - 4 q_{i-1} + q_{i-2})/(2 dX), q = rho H (first order at i = 1);
//! squeeze term by implicit Euler or variable-step BDF2 on q. Each Reynolds
//! row is multiplied by dX, so F_i is a flux balance of cell i.
//!
//! **Cavitation** as a complementarity problem (the Reynolds / Swift-Stieber
//! exit condition): P_i >= 0, F_i <= 0, P_i F_i = 0, written with the
//! semismooth function Phi_i = min(P_i, -s F_i) = 0, s = 1/(dX H_c0) making
//! both arguments O(1) (H_c0 the initial central film). The reported
//! **residual** is max_i |Phi_i| over the interior nodes, the **load error**
//! |dX sum P - W|/W.
//!
//! **Newton-Krylov.** Unknowns [P_0..P_{N-1}, H0]; semismooth Newton on
//! (Phi, load), each linear system solved by restarted GMRES with an exact
//! Jacobian-vector product (the deformation part by FFT, O(N log N)) and a
//! right preconditioner: the exact Jacobian truncated to the diagonals
//! |i-j| <= m, bordered by the H0 column and the load row, factorised by
//! banded LU in O(N m^2). Steps are damped by backtracking on ||Phi||_2 and
//! projected on P >= 0.

use super::banded::BandedLu;
use super::deformation::Deformation;
use super::film_formulas;
use super::grid::Grid;
use super::krylov::{Gmres, LinearOperator};
use super::{
    ContactConditions, DEFAULT_PRECONDITIONER_HALF_BAND, EhlError, EhlOptions, EhlSolution,
};
use crate::lubricant::Lubricant;

/// Second-order upwind weights of q_i, q_{i-1}, q_{i-2} (times 1/dX).
const UPWIND2: [f64; 3] = [1.5, -2.0, 0.5];
/// First-order upwind weights used at the first interior node.
const UPWIND1: [f64; 3] = [1.0, -1.0, 0.0];
/// Weight sigma of the Reynolds residual inside the complementarity function
/// Phi = min(P, -s F), s = sigma/(dX H_c0). At the root the weight is
/// immaterial (complementarity is scale invariant); away from it it decides
/// which branch a node takes: a small weight keeps a node whose pressure is
/// positive on the Reynolds branch, instead of letting a large transient
/// flux imbalance (e.g. near the pressure spike after a load break) switch
/// it to p = 0, while a cavitated node with a flux surplus (F > 0) takes the
/// Reynolds branch and is pressurised in one Newton step. Chosen from the 27
/// tooth passes of the map's corners, edge middles and centre (500, 1414,
/// 4000 rpm x 50, 150, 450 N m x 25, 50, 75 degC; Newton / GMRES iterations):
/// sigma = 1e-2: 11.1k / 41.4k; 1e-3: 9.2k / 32.9k; 1e-4: 8.6k / 30.5k;
/// 1e-5: 8.6k / 30.7k; >= 1e-1 did not converge after a load break. The
/// Fischer-Burmeister function phi(a, b) = a + b - sqrt(a^2 + b^2) used
/// before (sigma = 1e-3) took 10.4k / 39.8k: it is smooth but degenerate at
/// the outlet meniscus, where P and F vanish together, and it pressurises a
/// node ahead of a moving meniscus only by ~2 s F per iteration, so after a
/// load break the meniscus moved about one node per Newton iteration.
/// Zeta's statistics of the 27 passes agree to < 0.005% between the two.
const COMPLEMENTARITY_WEIGHT: f64 = 1.0e-4;
/// 1 / `COMPLEMENTARITY_WEIGHT` (the row scale of a Reynolds row).
const INVERSE_COMPLEMENTARITY_WEIGHT: f64 = 1.0 / COMPLEMENTARITY_WEIGHT;
/// GMRES restart length (Krylov vectors kept).
const GMRES_RESTART: usize = 40;
/// GMRES inner iterations allowed per Newton step.
const GMRES_MAX_ITERATIONS: usize = 200;
/// Forcing term of the inexact Newton method: GMRES stops at a relative residual
/// GMRES_FORCING x ||D Phi|| (D the row scaling), clamped to the two limits below
/// (Eisenstat and Walker, SIAM J. Sci. Comput. 17:16 (1996), choice "eta = c ||F||").
const GMRES_FORCING: f64 = 0.1;
/// Safeguard factor against oversolving the last Newton iterations (Kelley
/// 1995, eq. 6.20, factor 0.5; see `newton`). Over the 27 passes of the
/// map's corners, edge middles and centre it cut the GMRES iterations by
/// 21% (50.6k to 39.8k) at the same Newton iterations, zeta's statistics
/// unchanged to < 0.005%.
const TERMINAL_SAFEGUARD: f64 = 0.5;
/// Loosest GMRES relative tolerance (early Newton steps; Eisenstat-Walker style forcing).
const GMRES_TOL_MAX: f64 = 1.0e-2;
/// Tightest GMRES relative tolerance (final Newton steps).
const GMRES_TOL_MIN: f64 = 1.0e-10;
/// Backtracking halvings tried per Newton step.
const MAX_BACKTRACKS: usize = 12;
/// Armijo sufficient-decrease constant of the backtracking line search.
const ARMIJO: f64 = 1.0e-4;
/// The watchdog of `newton`: this many Newton steps in a row cut by the
/// line search to at most `WATCHDOG_SHORT_STEP` start a watch of this many
/// whole steps. Not a sensitive choice: the tooth pass of stage 2 of the
/// two-stage gearbox at its slowest, hottest, most loaded map corner
/// (250 rpm, 900 N m, 75 degC), which stalled without the watchdog,
/// converges on its a-priori grid with 2, 3, 4, 6, 8 or 12 (work 3183,
/// 3029, 2629, 2591, 2738, 2543 of its 20340 budget, measured without the
/// doubling after a failed watch; 2570 with it at 4). The example's map is
/// bit-identical with and without the watchdog (docs/ehl.md sec. 3).
const WATCHDOG_STALL: usize = 4;
/// A line-search step of at most this fraction of the Newton step (three
/// halvings or more) counts as short for `WATCHDOG_STALL`.
const WATCHDOG_SHORT_STEP: f64 = 0.125;

/// Above this Eyring ratio X = eta |du| / (tau0 h), X^2 / (1 + X^2) is 1
/// and sqrt(1 + X^2) is X in floating point (X^2 > 2^106), and X^2 would
/// overflow beyond ~1e154.
const HUGE_EYRING_RATIO: f64 = 1.0e150;

/// sqrt(a^2 + b^2) by the direct formula (a few times faster than the
/// libm `hypot`, to ~1 ulp), with `f64::hypot` where a^2 + b^2 would
/// overflow or underflow.
#[inline]
fn hypot(a: f64, b: f64) -> f64 {
    let s = a * a + b * b;
    if s.is_finite() && s >= f64::MIN_POSITIVE {
        s.sqrt()
    } else {
        a.hypot(b)
    }
}

/// Reference scales of the dimensionless problem.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Scales {
    /// x scale a \[m\].
    pub a: f64,
    /// Pressure scale p_s \[Pa\].
    pub ps: f64,
    /// Radius scale R_ref \[m\].
    pub r_ref: f64,
    /// Speed scale u_ref \[m/s\].
    pub u_ref: f64,
}

impl Scales {
    /// The Hertz scales of one contact: a = b, p_s = p_h, R_ref = R, u_ref = u_r.
    pub fn hertz(c: &ContactConditions) -> Self {
        Scales {
            a: c.hertz_half_width(),
            ps: c.hertz_pressure(),
            r_ref: c.reduced_radius,
            u_ref: c.rolling_speed(),
        }
    }
    /// Film scale h_s = a^2/R_ref \[m\].
    pub fn hs(&self) -> f64 {
        self.a * self.a / self.r_ref
    }
}

/// Coefficients of one instant (see the module header).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Instant {
    geometry: f64,
    kappa: f64,
    lambda: f64,
    speed_ratio: f64,
    load: f64,
    sliding: f64,
}

/// The squeeze term of one time step: (dX/dT)(beta0 q - hist).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Squeeze {
    /// Time step in units of a/u_ref.
    pub dt: f64,
    /// Coefficient of q^{n+1}.
    pub beta0: f64,
    /// History part (the BDF combination of earlier q).
    pub hist: Vec<f64>,
}

/// Newton outcome.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct NewtonStats {
    pub iterations: usize,
    pub residual: f64,
    pub load_error: f64,
    pub krylov_iterations: usize,
}

/// The discrete system, its state and all workspace (allocated once).
#[derive(Clone, Debug)]
pub(crate) struct EhlSystem {
    lub: Lubricant,
    opts: EhlOptions,
    pub grid: Grid,
    deformation: Deformation,
    pub scales: Scales,
    inst: Instant,
    /// Pressure P (dimensionless).
    pub p: Vec<f64>,
    /// Rigid-body film constant H0.
    pub h0: f64,
    /// Film H (dimensionless), consistent with p and h0 after `evaluate`.
    pub h: Vec<f64>,
    /// q = rho H at the last evaluation.
    pub q: Vec<f64>,
    eps: Vec<f64>,
    deps_dp: Vec<f64>,
    deps_dh: Vec<f64>,
    rho: Vec<f64>,
    dq_dp: Vec<f64>,
    f: Vec<f64>,
    phi: Vec<f64>,
    active: Vec<bool>,
    phi_da: Vec<f64>,
    phi_db: Vec<f64>,
    row_scale: Vec<f64>,
    l_stencil: Vec<[f64; 4]>,
    b_stencil: Vec<[f64; 4]>,
    s_scale: f64,
    residual_scale: f64,
    pub squeeze: Option<Squeeze>,
    band: BandedLu,
    band_ok: bool,
    /// The preconditioner's h0 column c, and M^-1 c once solved in place.
    h0_column: Vec<f64>,
    load_row_dot_h0: f64,
    /// `h0_column` holds c, still to be solved (with the next vector
    /// `precondition` is given).
    h0_column_pending: bool,
    /// The vector `precondition` was given, kept while the Schur
    /// complement is checked.
    precondition_input: Vec<f64>,
    /// GMRES workspace (an Option so that it can be taken out while `self` is the operator).
    gmres: Option<Gmres>,
    dh: Vec<f64>,
    kv: Vec<f64>,
    rhs: Vec<f64>,
    step: Vec<f64>,
    saved_p: Vec<f64>,
    /// P at the start of the watchdog's watch (`newton`).
    watch_p: Vec<f64>,
    /// Work meter: Newton iterations taken by `newton` (converged or not),
    /// each counted `work_weight` times, and the count at which `newton`
    /// stops with `EhlError::WorkBudget` (`usize::MAX`: no limit).
    pub work: usize,
    pub work_limit: usize,
    pub work_weight: usize,
}

impl EhlSystem {
    /// Grid, kernel and workspace for `opts.nodes` nodes on [inlet, outlet] (units of `scales.a`).
    pub fn new(lub: &Lubricant, opts: &EhlOptions, scales: Scales) -> Self {
        let n = opts.nodes;
        let grid = Grid::new(n, opts.inlet, opts.outlet);
        let deformation = Deformation::new(n, grid.dx);
        let m = opts.preconditioner_half_band.min(n - 1);
        let inst = Instant {
            geometry: 1.0,
            kappa: 0.0,
            lambda: 1.0,
            speed_ratio: 1.0,
            load: 1.0,
            sliding: 0.0,
        };
        EhlSystem {
            lub: lub.clone(),
            opts: *opts,
            deformation,
            scales,
            inst,
            p: vec![0.0; n],
            h0: 0.0,
            h: vec![0.0; n],
            q: vec![0.0; n],
            eps: vec![0.0; n],
            deps_dp: vec![0.0; n],
            deps_dh: vec![0.0; n],
            rho: vec![1.0; n],
            dq_dp: vec![0.0; n],
            f: vec![0.0; n],
            phi: vec![0.0; n + 1],
            active: vec![false; n],
            phi_da: vec![0.0; n],
            phi_db: vec![1.0; n],
            row_scale: vec![1.0; n],
            l_stencil: vec![[0.0; 4]; n],
            b_stencil: vec![[0.0; 4]; n],
            s_scale: 1.0,
            residual_scale: 1.0,
            squeeze: None,
            band: BandedLu::new(n, m, m),
            band_ok: false,
            h0_column: vec![0.0; n],
            load_row_dot_h0: 0.0,
            h0_column_pending: false,
            precondition_input: vec![0.0; n],
            gmres: Some(Gmres::new(n + 1, GMRES_RESTART)),
            dh: vec![0.0; n],
            kv: vec![0.0; n],
            rhs: vec![0.0; n + 1],
            step: vec![0.0; n + 1],
            saved_p: vec![0.0; n],
            watch_p: vec![0.0; n],
            work: 0,
            work_limit: usize::MAX,
            work_weight: 1,
            grid,
        }
    }

    /// Sets the conditions of the current instant (coefficients of the module header).
    pub fn set_conditions(&mut self, c: &ContactConditions) {
        let s = &self.scales;
        let kappa = if self.opts.elastic {
            4.0 * s.ps * s.r_ref / (std::f64::consts::PI * c.e_prime * s.a)
        } else {
            0.0
        };
        self.inst = Instant {
            geometry: s.r_ref / c.reduced_radius,
            kappa,
            lambda: 12.0 * self.lub.eta0 * s.u_ref * s.r_ref * s.r_ref / (s.a.powi(3) * s.ps),
            speed_ratio: c.rolling_speed() / s.u_ref,
            load: c.load_per_length / (s.ps * s.a),
            sliding: c.sliding_speed(),
        };
    }

    /// Initial guess: the Hertz pressure of `c` and h0 from the Moes central film
    /// (film_formulas::moes_central_film); sets the complementarity scale s.
    pub fn initialize(&mut self, c: &ContactConditions) {
        self.set_conditions(c);
        let (bt, pht) = (c.hertz_half_width(), c.hertz_pressure());
        let s = self.scales;
        for (pi, &xi) in self.p.iter_mut().zip(&self.grid.x) {
            let r = xi * s.a / bt;
            *pi = if r.abs() < 1.0 {
                pht / s.ps * (1.0 - r * r).sqrt()
            } else {
                0.0
            };
        }
        let n = self.p.len();
        self.p[0] = 0.0;
        self.p[n - 1] = 0.0;
        let alpha = if self.opts.piezoviscous {
            self.lub.film_pressure_viscosity()
        } else {
            0.0
        };
        let hc = film_formulas::moes_central_film(c, self.lub.eta0, alpha);
        let hc_bar = hc / s.hs();
        self.deformation.apply(&self.p, &mut self.kv);
        let def0 = self.inst.kappa * self.grid.interpolate(&self.kv, 0.0);
        self.h0 = hc_bar - def0;
        self.residual_scale = 1.0 / (self.grid.dx * hc_bar);
        self.s_scale = COMPLEMENTARITY_WEIGHT * self.residual_scale;
    }

    /// Starts this system from the solution `from` of the same contact on
    /// another grid (other scales): p interpolated (cubic) onto these nodes,
    /// zero outside `from`'s domain, and H0 such that the central film in
    /// metres is `from`'s.
    pub fn start_from(&mut self, from: &EhlSystem) {
        let (a_to, a_from) = (self.scales.a, from.scales.a);
        let (lo, hi) = (from.grid.x[0], from.grid.x[from.grid.len() - 1]);
        let ratio = from.scales.ps / self.scales.ps;
        for (p, &x) in self.p.iter_mut().zip(&self.grid.x) {
            let xf = x * a_to / a_from;
            *p = if xf > lo && xf < hi {
                (ratio * from.grid.interpolate_cubic(&from.p, xf)).max(0.0)
            } else {
                0.0
            };
        }
        let n = self.p.len();
        self.p[0] = 0.0;
        self.p[n - 1] = 0.0;
        let hc = from.grid.interpolate(&from.h, 0.0) * from.scales.hs();
        self.deformation.apply(&self.p, &mut self.kv);
        let def0 = self.inst.kappa * self.grid.interpolate(&self.kv, 0.0);
        self.h0 = hc / self.scales.hs() - def0;
    }

    /// The smallest film H over the nodes for the current P and H0 (one
    /// deformation product; H itself is not stored).
    pub fn min_film(&mut self) -> f64 {
        let inst = self.inst;
        if inst.kappa != 0.0 {
            self.deformation.apply(&self.p, &mut self.kv);
        } else {
            self.kv.iter_mut().for_each(|v| *v = 0.0);
        }
        self.grid
            .x
            .iter()
            .zip(&self.kv)
            .map(|(&x, &k)| self.h0 + inst.geometry * x * x / 2.0 + inst.kappa * k)
            .fold(f64::INFINITY, f64::min)
    }

    /// Makes a start point feasible: if the film H of the current P and H0
    /// is <= 0 at some node (no Reynolds residual exists there), raises the
    /// rigid-body film H0 until the smallest film is `floor` (> 0). The
    /// pressure is kept; the load equation pulls H0 back in the Newton
    /// iterations. Returns whether H0 was raised.
    pub fn make_feasible(&mut self, floor: f64) -> bool {
        let min = self.min_film();
        if min.is_finite() && min <= 0.0 && floor > 0.0 {
            self.h0 += floor - min;
            true
        } else {
            false
        }
    }

    /// Fills H, node coefficients, F, Phi, the active set and the stencils.
    /// Returns ||Phi||_2 (infinite if some H <= 0 or a value is not finite).
    pub fn evaluate(&mut self) -> f64 {
        let n = self.p.len();
        let dx = self.grid.dx;
        let inst = self.inst;
        let s = self.scales;
        if inst.kappa != 0.0 {
            self.deformation.apply(&self.p, &mut self.kv);
        } else {
            self.kv.iter_mut().for_each(|v| *v = 0.0);
        }
        let hs = s.hs();
        let lub = &self.lub;
        let (piezoviscous, compressible, h0) =
            (self.opts.piezoviscous, self.opts.compressible, self.h0);
        // The per-node arrays as slices of n (no bounds checks in the loops).
        let (xs, kv, pv) = (&self.grid.x[..n], &self.kv[..n], &self.p[..n]);
        let (hv, eps_v, rho_v, q_v) = (
            &mut self.h[..n],
            &mut self.eps[..n],
            &mut self.rho[..n],
            &mut self.q[..n],
        );
        let (deps_dp, deps_dh, dq_dp) = (
            &mut self.deps_dp[..n],
            &mut self.deps_dh[..n],
            &mut self.dq_dp[..n],
        );
        for i in 0..n {
            let x = xs[i];
            let h = h0 + inst.geometry * x * x / 2.0 + inst.kappa * kv[i];
            hv[i] = h;
            if !(h > 0.0) {
                return f64::INFINITY;
            }
            let pd = s.ps * pv[i].max(0.0);
            let positive = pv[i] > 0.0;
            let (ln_eta, dln_eta) = if piezoviscous {
                let (ratio, slope) = lub.log_viscosity(pd);
                (ratio, if positive { slope * s.ps } else { 0.0 })
            } else {
                (0.0, 0.0)
            };
            let (rho, dln_rho) = if compressible {
                let d = if positive {
                    lub.log_density_slope(pd) * s.ps
                } else {
                    0.0
                };
                (lub.density_ratio(pd), d)
            } else {
                (1.0, 0.0)
            };
            let eta = ln_eta.exp();
            // Eyring X = eta |du| / (tau0(p) h); chi = X^2/(1 + X^2) without
            // overflow; d ln tau0/dP for the pressure-dependent tau0 (0 for
            // the constant law).
            let (tau0, dln_tau0) = lub.eyring_stress(pd);
            let dln_tau0 = if positive { dln_tau0 * s.ps } else { 0.0 };
            // Written so that few divisions wait for one another (they are
            // the latency of this loop): eps = rho h^3 sqrt(1 + X^2) /
            // (eta lambda) (eta_flow = eta / sqrt(1 + X^2)) and 1/h do not
            // wait for X; chi = X^2/(1 + X^2) is the only division after X.
            let inverse_h = 1.0 / h;
            let newtonian_eps = rho * h * h * h / (eta * inst.lambda);
            let xe = lub.eta0 * eta * inst.sliding.abs() / (tau0 * hs * h);
            let (chi, root) = if xe <= HUGE_EYRING_RATIO {
                let x2 = xe * xe;
                (x2 / (1.0 + x2), hypot(1.0, xe))
            } else {
                // chi = 1 and sqrt(1 + X^2) = X to round-off (X^2 would
                // overflow).
                (1.0, xe)
            };
            let eps = newtonian_eps * root;
            eps_v[i] = eps;
            // d ln eps/dP = d ln rho - d ln eta_flow, d ln eta_flow = (1 - chi)
            // d ln eta + chi d ln tau0 (eta_flow = eta/sqrt(1 + X^2)).
            deps_dp[i] = eps * (dln_rho - dln_eta * (1.0 - chi) - chi * dln_tau0);
            deps_dh[i] = eps * (3.0 - chi) * inverse_h;
            rho_v[i] = rho;
            q_v[i] = rho * h;
            dq_dp[i] = rho * dln_rho * h;
        }
        let (sq_coef, hist) = match &self.squeeze {
            Some(sq) => (dx * sq.beta0 / sq.dt, Some((&sq.hist, dx / sq.dt))),
            None => (0.0, None),
        };
        let cu = inst.speed_ratio;
        let ss = self.s_scale;
        let mut norm2 = 0.0;
        let beta0 = self.squeeze.as_ref().map_or(0.0, |s| s.beta0);
        let hist = hist.map(|(h, c)| (&h[..n], c));
        let (pv, eps_v, q_v, rho_v) = (&self.p[..n], &self.eps[..n], &self.q[..n], &self.rho[..n]);
        let (deps_dp, deps_dh, dq_dp) = (&self.deps_dp[..n], &self.deps_dh[..n], &self.dq_dp[..n]);
        let (fv, phi_v, phi_da, phi_db) = (
            &mut self.f[..n],
            &mut self.phi[..n],
            &mut self.phi_da[..n],
            &mut self.phi_db[..n],
        );
        let (row_scale, active, l_stencil, b_stencil) = (
            &mut self.row_scale[..n],
            &mut self.active[..n],
            &mut self.l_stencil[..n],
            &mut self.b_stencil[..n],
        );
        // Multiplies by 1/dX and 1/(2 dX) instead of divisions (a dozen
        // per node, the bulk of this loop's latency otherwise).
        let (inv_dx, half_inv_dx) = (1.0 / dx, 0.5 / dx);
        phi_v[0] = pv[0];
        phi_v[n - 1] = pv[n - 1];
        for i in 1..n - 1 {
            let w = if i >= 2 { UPWIND2 } else { UPWIND1 };
            let dpp = pv[i + 1] - pv[i];
            let dpm = pv[i] - pv[i - 1];
            let ep = 0.5 * (eps_v[i] + eps_v[i + 1]);
            let em = 0.5 * (eps_v[i] + eps_v[i - 1]);
            let q2 = if i >= 2 { q_v[i - 2] } else { 0.0 };
            let wedge = w[0] * q_v[i] + w[1] * q_v[i - 1] + w[2] * q2;
            let squeeze = match hist {
                Some((h, c)) => c * (beta0 * q_v[i] - h[i]),
                None => 0.0,
            };
            let fi = (ep * dpp - em * dpm) * inv_dx - cu * wedge - squeeze;
            fv[i] = fi;
            // Phi = min(a, b), a = P, b = -s F; its derivative takes the
            // branch of the smaller argument (the P branch at a tie).
            let (a, b) = (pv[i], -ss * fi);
            phi_v[i] = a.min(b);
            // Row scaling of the linear system (not of Phi): 1 / (da +
            // COMPLEMENTARITY_WEIGHT db) makes the dominant coefficient of
            // each row O(1), so that the GMRES tolerance measures the
            // physical (s0-scaled) Reynolds imbalance on pressurised nodes.
            let (da, db, scale) = if a <= b {
                (1.0, 0.0, 1.0)
            } else {
                (0.0, 1.0, INVERSE_COMPLEMENTARITY_WEIGHT)
            };
            phi_da[i] = da;
            phi_db[i] = db;
            row_scale[i] = scale;
            active[i] = db == 0.0;
            // Stencils (offsets -2, -1, 0, +1) of dF_i/dP and dF_i/dH.
            let qp2 = if i >= 2 { dq_dp[i - 2] } else { 0.0 };
            let r2 = if i >= 2 { rho_v[i - 2] } else { 0.0 };
            let c0 = cu * w[0] + sq_coef;
            l_stencil[i] = [
                -cu * w[2] * qp2,
                em * inv_dx - deps_dp[i - 1] * dpm * half_inv_dx - cu * w[1] * dq_dp[i - 1],
                -(ep + em) * inv_dx + deps_dp[i] * (dpp - dpm) * half_inv_dx - c0 * dq_dp[i],
                ep * inv_dx + deps_dp[i + 1] * dpp * half_inv_dx,
            ];
            b_stencil[i] = [
                -cu * w[2] * r2,
                -deps_dh[i - 1] * dpm * half_inv_dx - cu * w[1] * rho_v[i - 1],
                deps_dh[i] * (dpp - dpm) * half_inv_dx - c0 * rho_v[i],
                deps_dh[i + 1] * dpp * half_inv_dx,
            ];
        }
        let load: f64 = dx * self.p.iter().sum::<f64>();
        self.phi[n] = (load - inst.load) / inst.load;
        for v in &self.phi {
            norm2 += v * v;
        }
        let norm = norm2.sqrt();
        if norm.is_finite() {
            norm
        } else {
            f64::INFINITY
        }
    }

    /// The reported residual: max over the interior nodes of |min(P_i, -F_i/(dX H_c0))|,
    /// the complementarity residual with the Reynolds flux imbalance of each cell
    /// relative to the convected flux scale dX H_c0 (H_c0 the initial central film).
    pub fn residual(&self) -> f64 {
        let n = self.p.len();
        (1..n - 1).fold(0.0, |m, i| {
            m.max(self.p[i].min(-self.residual_scale * self.f[i]).abs())
        })
    }

    /// |dX sum P - W| / W.
    pub fn load_error(&self) -> f64 {
        self.phi[self.p.len()].abs()
    }

    /// Assembles and factorises the bordered banded preconditioner.
    fn build_preconditioner(&mut self) {
        let n = self.p.len();
        let (m, _) = self.band.half_bands();
        let kappa = self.inst.kappa;
        let s_scale = self.s_scale;
        self.band.clear();
        for i in 0..n {
            let reynolds = i > 0 && i < n - 1 && !self.active[i];
            if !reynolds {
                self.band.add(i, i, 1.0);
                self.h0_column[i] = 0.0;
                continue;
            }
            let d = self.row_scale[i];
            let ss = d * s_scale * self.phi_db[i];
            let l = self.l_stencil[i];
            let b = self.b_stencil[i];
            let kernel = self.deformation.kernel_values();
            let (row, first) = self.band.row_mut(i);
            // (i >= m and i + m < n give N >= 2m + 1 >= m + 3: the kernel
            // has the m + 3 values this row reads.)
            if m == DEFAULT_PRECONDITIONER_HALF_BAND && i >= m && i + m < n {
                // An interior row of the default band: the same operations
                // in the same order as the general form below, on
                // fixed-size arrays (unrolled, no bounds checks). Band
                // column r (j = i + r - m) of stencil offset o (column
                // k = i + o - 2) takes K(|k - j|) = K(|o + m - 2 - r|).
                const W: usize = 2 * DEFAULT_PRECONDITIONER_HALF_BAND + 1;
                let row: &mut [f64; W] = (&mut row[..W]).try_into().expect("band row");
                let kernel: &[f64; DEFAULT_PRECONDITIONER_HALF_BAND + 3] = kernel
                    [..DEFAULT_PRECONDITIONER_HALF_BAND + 3]
                    .try_into()
                    .expect("kernel");
                row[m] += d * self.phi_da[i];
                let mut col = 0.0;
                for o in 0..4 {
                    row[o + m - 2] -= ss * l[o];
                    col += b[o];
                    if kappa != 0.0 && b[o] != 0.0 {
                        let c = -ss * kappa * b[o];
                        for (r, x) in row.iter_mut().enumerate() {
                            *x += c * kernel[(o + m - 2).abs_diff(r)];
                        }
                    }
                }
                self.h0_column[i] = -ss * col;
                continue;
            }
            // Columns i - m ..= i + m of the row (inside the band storage).
            let lo_j = i.saturating_sub(m);
            let hi_j = (i + m).min(n - 1);
            let at = |j: usize| (j as isize - first) as usize;
            row[at(i)] += d * self.phi_da[i];
            let mut col = 0.0;
            for (o, (&lo, &bo)) in l.iter().zip(b.iter()).enumerate() {
                let k = i + o;
                if k < 2 || k - 2 >= n {
                    continue;
                }
                let k = k - 2;
                row[at(k)] -= ss * lo;
                col += bo;
                if kappa != 0.0 && bo != 0.0 {
                    // Columns lo_j ..= hi_j (k among them: |k - i| <= 2 <= m)
                    // get c K(|k - j|): in two contiguous runs, j <= k with
                    // the kernel read backwards and j > k forwards.
                    let c = -ss * kappa * bo;
                    let (left, right) = row[at(lo_j)..=at(hi_j)].split_at_mut(k - lo_j + 1);
                    for (x, kv) in left.iter_mut().zip(kernel[..=k - lo_j].iter().rev()) {
                        *x += c * kv;
                    }
                    for (x, kv) in right.iter_mut().zip(&kernel[1..=hi_j - k]) {
                        *x += c * kv;
                    }
                }
            }
            self.h0_column[i] = -ss * col;
        }
        self.band_ok = self.band.factor();
        // M^-1 c is solved together with the first vector GMRES
        // preconditions (`precondition`): two interleaved chains of banded
        // solves in about the time of one.
        self.h0_column_pending = self.band_ok;
    }

    /// The line search's trial point P = saved P + alpha dP, H0 = saved H0
    /// + alpha dH0 (`step` = (dP, dH0)), evaluated: its merit ||Phi||.
    fn try_step(&mut self, step: &[f64], saved_h0: f64, alpha: f64) -> f64 {
        let n = self.p.len();
        for ((p, s), d) in self.p.iter_mut().zip(&self.saved_p).zip(&step[..n]) {
            *p = s + alpha * d;
        }
        self.h0 = saved_h0 + alpha * step[n];
        self.evaluate()
    }

    /// One semismooth Newton solve from the current state.
    pub fn newton(&mut self) -> Result<NewtonStats, EhlError> {
        let n = self.p.len();
        let mut merit = self.evaluate();
        let mut krylov = 0;
        if !merit.is_finite() {
            return Err(EhlError::NotConverged {
                iterations: 0,
                residual: f64::INFINITY,
                load_error: f64::INFINITY,
            });
        }
        // The watchdog (see the comment at the line search): short steps in
        // a row, how many trigger it (doubled after each failed watch), and
        // the watch under way (the merit and H0 of its start point, whose P
        // is in `watch_p`, and the full steps left).
        let mut stall = 0usize;
        let mut need = WATCHDOG_STALL;
        let mut watch: Option<(f64, f64, usize)> = None;
        let transient = self.squeeze.is_some();
        for it in 0..self.opts.max_iterations {
            let (res, lerr) = (self.residual(), self.load_error());
            if res <= self.opts.residual_tolerance && lerr <= self.opts.load_tolerance {
                return Ok(NewtonStats {
                    iterations: it,
                    residual: res,
                    load_error: lerr,
                    krylov_iterations: krylov,
                });
            }
            if self.work.saturating_add(self.work_weight) > self.work_limit {
                return Err(EhlError::WorkBudget {
                    work: self.work,
                    budget: self.work_limit,
                });
            }
            self.work += self.work_weight;
            // The preconditioner is assembled and factorised at every Newton
            // iterate (O(N m^2), a few GMRES iterations' worth): reusing it
            // while GMRES stayed fast was tried and saved nothing. Over the 27
            // passes of the map's corners, edge middles and centre (500, 1414,
            // 4000 rpm x 50, 150, 450 N m x 25, 50, 75 degC) reuse for up to 6
            // GMRES iterations took 75.0k GMRES iterations and 0.47 s, reuse
            // up to 3 56.6k and 0.44 s, a fresh one at every iterate 50.6k
            // and 0.43 s (idle machine, best of 5).
            self.build_preconditioner();
            for k in 0..=n {
                self.rhs[k] = -self.phi[k]
                    * if k > 0 && k < n - 1 {
                        self.row_scale[k]
                    } else {
                        1.0
                    };
            }
            let scaled_norm = self.rhs.iter().map(|v| v * v).sum::<f64>().sqrt();
            // No oversolving in the terminal phase (Kelley, Iterative Methods
            // for Linear and Nonlinear Equations, SIAM 1995, eq. 6.20): a
            // linear solve need not reduce the residual much below what
            // brings it to the Newton tolerance, so GMRES may stop at
            // TERMINAL_SAFEGUARD times the ratio of tolerance to residual
            // (of the scaled complementarity residual and of the load error,
            // the tighter), within the clamp.
            let to_tolerance = (self.opts.residual_tolerance / res)
                .min(self.opts.load_tolerance / lerr)
                .min(1.0);
            let tol = (GMRES_FORCING * scaled_norm)
                .max(TERMINAL_SAFEGUARD * to_tolerance)
                .clamp(GMRES_TOL_MIN, GMRES_TOL_MAX);
            let rhs = std::mem::take(&mut self.rhs);
            let mut step = std::mem::take(&mut self.step);
            let mut gmres = self
                .gmres
                .take()
                .unwrap_or_else(|| Gmres::new(n + 1, GMRES_RESTART));
            let stats = gmres.solve(self, &rhs, &mut step, tol, GMRES_MAX_ITERATIONS);
            self.gmres = Some(gmres);
            self.rhs = rhs;
            krylov += stats.iterations;
            // Backtracking line search on ||Phi||, with projection on P >= 0.
            self.saved_p.copy_from_slice(&self.p);
            let saved_h0 = self.h0;
            let mut best = (f64::INFINITY, 0.0);
            let mut alpha = 1.0;
            let mut accepted = false;
            // Watchdog (Chamberlain, Powell, Lemarechal and Pedersen, Math.
            // Programming Study 16 (1982) 1-17): when the line search has
            // cut `WATCHDOG_STALL` Newton steps in a row to at most
            // `WATCHDOG_SHORT_STEP`, the next `WATCHDOG_STALL` steps are
            // taken whole (halved only to a finite merit, i.e. a positive
            // film), whatever the merit does on the way. If the merit then
            // falls below the watch's start by the Armijo fraction the
            // iteration goes on from there; if not, it returns to the start
            // point and goes on with the line search, and the next watch
            // needs twice as many short steps in a row. The short steps
            // are the semismooth Newton's known stall at a moving free
            // boundary: after a load break at a thin film (Moes M ~ 100-250)
            // the cavitated zones (the inlet's after a load drop, whose
            // squeeze opens the film) change by one node per damped step,
            // as each step that would switch more nodes raises ||Phi|| on
            // the way; whole steps switch them all at once, as the
            // primal-dual active set method does (Hintermueller, Ito and
            // Kunisch, SIAM J. Optim. 13 (2002) 865-888). A watch that fails
            // costs `WATCHDOG_STALL` iterations and leaves the line search's
            // path unchanged. Only in a time step (with a squeeze term): the
            // steady solver has its own globalization (nested iteration,
            // load continuation), and on the Moes chart the watchdog lost
            // two points that converged just inside the iteration limit
            // without it (M = 1000, L = 10 and M = 3000, L = 5 at 4097
            // nodes, 169 and 167 iterations; docs/ehl_convergence.md).
            if transient && watch.is_none() && stall >= need {
                self.watch_p.copy_from_slice(&self.p);
                watch = Some((merit, self.h0, WATCHDOG_STALL));
            }
            if let Some((start_merit, start_h0, left)) = watch {
                for _ in 0..=MAX_BACKTRACKS {
                    let trial = self.try_step(&step, saved_h0, alpha);
                    if trial.is_finite() {
                        merit = trial;
                        accepted = true;
                        break;
                    }
                    alpha *= 0.5;
                }
                watch = Some((start_merit, start_h0, left - 1));
                if accepted && merit <= (1.0 - ARMIJO) * start_merit {
                    watch = None;
                    stall = 0;
                } else if left == 1 || !accepted {
                    self.p.copy_from_slice(&self.watch_p);
                    self.h0 = start_h0;
                    merit = self.evaluate();
                    watch = None;
                    stall = 0;
                    need *= 2;
                }
                self.step = step;
                continue;
            }
            for _ in 0..=MAX_BACKTRACKS {
                let trial = self.try_step(&step, saved_h0, alpha);
                if trial < best.0 {
                    best = (trial, alpha);
                }
                if trial <= (1.0 - ARMIJO * alpha) * merit {
                    accepted = true;
                    merit = trial;
                    break;
                }
                alpha *= 0.5;
            }
            if !accepted {
                if !best.0.is_finite() {
                    self.step = step;
                    self.p.copy_from_slice(&self.saved_p);
                    self.h0 = saved_h0;
                    self.evaluate();
                    return Err(EhlError::NotConverged {
                        iterations: it + 1,
                        residual: self.residual(),
                        load_error: self.load_error(),
                    });
                }
                merit = self.try_step(&step, saved_h0, best.1);
            }
            if accepted && alpha >= WATCHDOG_SHORT_STEP {
                stall = 0;
            } else {
                stall += 1;
            }
            self.step = step;
        }
        Err(EhlError::NotConverged {
            iterations: self.opts.max_iterations,
            residual: self.residual(),
            load_error: self.load_error(),
        })
    }

    /// Dimensional values at node i: (x \[m\], p \[Pa\], h \[m\], eta* \[Pa s\], dp/dx \[Pa/m\]).
    fn node_values(&self, du: f64, i: usize) -> (f64, f64, f64, f64, f64) {
        let s = self.scales;
        let n = self.p.len();
        let p = self.p[i] * s.ps;
        let h = self.h[i] * s.hs();
        let eta = if self.opts.piezoviscous {
            self.lub.viscosity(p)
        } else {
            self.lub.eta0
        };
        let eta_star = self.lub.effective_viscosity(eta, h, du, p);
        let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
        let dpdx = (self.p[b] - self.p[a]) * s.ps / ((self.grid.x[b] - self.grid.x[a]) * s.a);
        (self.grid.x[i] * s.a, p, h, eta_star, dpdx)
    }

    /// Scalar outputs of the current state at conditions `c` (no allocation).
    pub fn summary(&self, c: &ContactConditions) -> Summary {
        let n = self.p.len();
        let dx = self.grid.dx * self.scales.a;
        let du = c.sliding_speed();
        let mut out = Summary {
            central_film: self.grid.interpolate(&self.h, 0.0) * self.scales.hs(),
            min_film: f64::INFINITY,
            max_pressure: 0.0,
            damping_per_length: 0.0,
            sliding_traction_per_length: 0.0,
            rolling_traction_per_length: 0.0,
            max_effective_viscosity: 0.0,
        };
        for i in 0..n {
            let (_, p, h, eta_star, dpdx) = self.node_values(du, i);
            // LK2011 eqs. (8), (9) per unit face width; LK2011 eq. (4) Couette part.
            out.damping_per_length += dx * eta_star / h;
            out.sliding_traction_per_length += dx * eta_star * (-du) / h;
            out.rolling_traction_per_length += dx * h / 2.0 * dpdx;
            out.min_film = out.min_film.min(h);
            out.max_pressure = out.max_pressure.max(p);
            out.max_effective_viscosity = out.max_effective_viscosity.max(eta_star);
        }
        out
    }

    /// The dimensional solution at conditions `c` (after a converged `newton`).
    pub fn solution(&self, c: &ContactConditions, stats: &NewtonStats) -> EhlSolution {
        let n = self.p.len();
        let du = c.sliding_speed();
        let mut x = Vec::with_capacity(n);
        let mut p = Vec::with_capacity(n);
        let mut h = Vec::with_capacity(n);
        let mut eta_star = Vec::with_capacity(n);
        let mut tau1 = Vec::with_capacity(n);
        let mut tau2 = Vec::with_capacity(n);
        for i in 0..n {
            let (xi, pi, hi, ei, dpdx) = self.node_values(du, i);
            // LK2011 eq. (4): tau(x,z) = eta*(u2 - u1)/h + (z - h/2) dp/dx at z = 0 and z = h.
            let couette = ei * (-du) / hi;
            x.push(xi);
            p.push(pi);
            h.push(hi);
            eta_star.push(ei);
            tau1.push(couette - hi / 2.0 * dpdx);
            tau2.push(couette + hi / 2.0 * dpdx);
        }
        let s = self.summary(c);
        EhlSolution {
            central_film: s.central_film,
            min_film: s.min_film,
            max_pressure: s.max_pressure,
            hertz_pressure: c.hertz_pressure(),
            hertz_half_width: c.hertz_half_width(),
            damping_per_length: s.damping_per_length,
            sliding_traction_per_length: s.sliding_traction_per_length,
            rolling_traction_per_length: s.rolling_traction_per_length,
            max_effective_viscosity: s.max_effective_viscosity,
            iterations: stats.iterations,
            residual: stats.residual,
            load_error: stats.load_error,
            converged: true,
            x,
            p,
            h,
            eta_star,
            tau1,
            tau2,
        }
    }
}

/// Scalar outputs of one state (SI, per unit face width).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Summary {
    pub central_film: f64,
    pub min_film: f64,
    pub max_pressure: f64,
    pub damping_per_length: f64,
    pub sliding_traction_per_length: f64,
    pub rolling_traction_per_length: f64,
    pub max_effective_viscosity: f64,
}

impl LinearOperator for EhlSystem {
    /// y = J_Phi v for v = [dP; dH0].
    fn apply(&mut self, v: &[f64], y: &mut [f64]) {
        let n = self.p.len();
        let kappa = self.inst.kappa;
        if kappa != 0.0 {
            self.deformation.apply(&v[..n], &mut self.dh);
            for d in self.dh.iter_mut() {
                *d = kappa * *d + v[n];
            }
        } else {
            self.dh.iter_mut().for_each(|d| *d = v[n]);
        }
        let ss = self.s_scale;
        y[0] = v[0];
        y[n - 1] = v[n - 1];
        // The per-node arrays as slices of n (no bounds checks in the loop).
        let (v, y) = (&v[..=n], &mut y[..=n]);
        let dh = &self.dh[..n];
        let (active, row_scale, phi_da, phi_db) = (
            &self.active[..n],
            &self.row_scale[..n],
            &self.phi_da[..n],
            &self.phi_db[..n],
        );
        let (l_stencil, b_stencil) = (&self.l_stencil[..n], &self.b_stencil[..n]);
        for i in 1..n - 1 {
            if active[i] {
                y[i] = v[i];
                continue;
            }
            let d = row_scale[i];
            let (da, db) = (d * phi_da[i], d * phi_db[i]);
            let l = &l_stencil[i];
            let b = &b_stencil[i];
            let mut acc = l[1] * v[i - 1] + l[2] * v[i] + l[3] * v[i + 1];
            acc += b[1] * dh[i - 1] + b[2] * dh[i] + b[3] * dh[i + 1];
            if i >= 2 {
                acc += l[0] * v[i - 2] + b[0] * dh[i - 2];
            }
            y[i] = da * v[i] - ss * db * acc;
        }
        let wl = self.grid.dx / self.inst.load;
        y[n] = wl * v[..n].iter().sum::<f64>();
    }

    /// Bordered banded solve: [M c; r^T 0] [y; z] = [f; g].
    fn precondition(&mut self, x: &mut [f64]) {
        if !self.band_ok {
            return;
        }
        let n = self.p.len();
        let g = x[n];
        let wl = self.grid.dx / self.inst.load;
        if self.h0_column_pending {
            // The first application after `build_preconditioner`: M^-1 c
            // and M^-1 x together. A bordered system whose Schur complement
            // r^T M^-1 c is zero or not finite is no preconditioner: x is
            // left as it was (the identity), as for a singular band.
            self.h0_column_pending = false;
            self.precondition_input.copy_from_slice(&x[..n]);
            self.band.solve_pair(&mut self.h0_column, &mut x[..n]);
            self.load_row_dot_h0 = wl * self.h0_column.iter().sum::<f64>();
            if !(self.load_row_dot_h0.abs() > 0.0) || !self.load_row_dot_h0.is_finite() {
                self.band_ok = false;
                x[..n].copy_from_slice(&self.precondition_input);
                return;
            }
        } else {
            self.band.solve(&mut x[..n]);
        }
        let rt = wl * x[..n].iter().sum::<f64>();
        let z = (rt - g) / self.load_row_dot_h0;
        for (xi, ui) in x[..n].iter_mut().zip(&self.h0_column) {
            *xi -= z * ui;
        }
        x[n] = z;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::params::EyringForm;

    /// The Jacobian-vector product equals central finite differences of Phi (row-scaled)
    /// (oracle: (Phi(x + d v) - Phi(x - d v))/(2 d), d = 1e-7; tolerance 1e-5
    /// relative to max |J v|, the truncation + round-off level of the difference).
    #[test]
    fn jacobian_matches_finite_differences() {
        let lub = Lubricant::new(crate::lubricant::LubricantSpec {
            eta0: 0.0178,
            rho0: 849.14,
            alpha1: 15.6e-9,
            alpha2: 2.4e-9,
            pa: 0.406e9,
            pb: 0.812e9,
            pt: 0.58e9,
            tau0: 5.0e6,
            eyring_form: EyringForm::Cosh,
        })
        .unwrap();
        let c = ContactConditions::from_rolling_sliding(2.128e5, 12.826e-3, 1.343, 0.3, 226.4e9);
        let opts = EhlOptions {
            nodes: 65,
            ..Default::default()
        };
        let mut sys = EhlSystem::new(&lub, &opts, Scales::hertz(&c));
        sys.initialize(&c);
        let n = sys.p.len();
        for i in 1..n - 1 {
            sys.p[i] += 0.05 + 0.02 * (i as f64).sin();
        }
        sys.squeeze = Some(Squeeze {
            dt: 0.1,
            beta0: 1.5,
            hist: vec![0.05; n],
        });
        sys.evaluate();
        let v: Vec<f64> = (0..=n)
            .map(|i| {
                if i == 0 || i == n - 1 {
                    0.0
                } else {
                    ((i * 13 % 7) as f64 - 3.0) * 1e-2
                }
            })
            .collect();
        let mut jv = vec![0.0; n + 1];
        sys.apply(&v, &mut jv);
        let (p0, h00) = (sys.p.clone(), sys.h0);
        let d = 1e-7;
        let mut fd = vec![0.0; n + 1];
        for (sign, out) in [(1.0, 0), (-1.0, 1)] {
            for k in 0..n {
                sys.p[k] = p0[k] + sign * d * v[k];
            }
            sys.h0 = h00 + sign * d * v[n];
            sys.evaluate();
            for (f, phi) in fd.iter_mut().zip(&sys.phi) {
                if out == 0 {
                    *f = *phi;
                } else {
                    *f = (*f - phi) / (2.0 * d);
                }
            }
        }
        // apply() returns the row-scaled Jacobian D J_Phi (D = row_scale on interior rows).
        for (f, scale) in fd[1..n - 1].iter_mut().zip(&sys.row_scale[1..n - 1]) {
            *f *= scale;
        }
        let scale = jv.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        for k in 0..=n {
            assert!(
                (jv[k] - fd[k]).abs() < 1e-5 * scale,
                "row {k}: J v = {} vs FD {}",
                jv[k],
                fd[k]
            );
        }
    }
}
