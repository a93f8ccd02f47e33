//! Line-contact elastohydrodynamic lubrication (EHL), steady and transient
//! (docs/model.md sec. 6; LK2010a as used by LK2011).
//!
//! Per unit face width, x in the rolling direction, z across the film:
//!
//! ```text
//! (R)  d/dx( rho h^3/(12 eta_f) dp/dx ) = u_r d(rho h)/dx + d(rho h)/dt,  u_r = (u1 + u2)/2
//! (F)  h(x,t) = h0(t) + x^2/(2 R(t)) - (4/(pi E')) int p(x') ln|x - x'| dx'
//! (W)  int p dx = w(t)
//! (C)  p >= 0 and the Reynolds residual <= 0 where p = 0 (cavitation), p = 0 at both ends
//! ```
//!
//! eta_f is the Eyring flow viscosity eta/sqrt(1 + X^2), X = eta|u1 - u2|/(tau0 h)
//! ([`crate::lubricant::Lubricant::flow_viscosity`]), rho the Dowson-Higginson
//! density, eta the two-slope viscosity of LK2011 eq. (5).
//!
//! **E' and the deformation coefficient.** With E' = 2/((1-nu1^2)/E1 + (1-nu2^2)/E2)
//! (docs/model.md sec. 6) the half-space line-load solution (Johnson, Contact
//! Mechanics, eq. 2.25) gives the coefficient 4/(pi E') in (F): each body
//! contributes 2(1-nu^2)/(pi E). 2/(pi E') is the coefficient for the other
//! convention E* = E'/2 (the "pitfall" of docs/model.md sec. 6); with it the
//! Hertz half-width would not be
//! b = sqrt(8 w R/(pi E')) as docs/model.md and docs/validation.md use. The Hertz-limit
//! test (tests/ehl_steady.rs) checks the coefficient used here.
//!
//! Outputs (LK2011 eqs. 4, 6-9, per unit face width, A = dx):
//! tau1 = tau(x,0) = eta*(u2-u1)/h - (h/2) dp/dx, tau2 = tau(x,h) = eta*(u2-u1)/h + (h/2) dp/dx,
//! D = sum dx eta*/h [N s/m per m], F_s = sum dx eta*(u2-u1)/h, F_r = sum dx (h/2) dp/dx \[N/m\].
//!
//! Numerical method: see [`reynolds`] (discretisation, semismooth Newton-Krylov)
//! and docs/ehl.md.

pub mod banded;
pub mod deformation;
pub mod film_formulas;
pub mod grid;
pub mod krylov;
pub mod resolution;
pub mod reynolds;
pub mod steady;
pub mod transient;

pub use steady::solve_steady;
pub use transient::{
    DEFAULT_COURANT, StepSummary, TransientSolver, transient_pass, transient_pass_with_profiles,
};

pub use crate::model::error::EhlError;

/// Operating conditions of one line contact at one instant, SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactConditions {
    /// Normal load per unit face width w \[N/m\], > 0.
    pub load_per_length: f64,
    /// Reduced radius of curvature R, 1/R = 1/R1 + 1/R2 \[m\], > 0.
    pub reduced_radius: f64,
    /// Surface speed of body 1 (pinion) in the rolling direction u1 \[m/s\].
    pub surface_speed1: f64,
    /// Surface speed of body 2 (gear) u2 \[m/s\]; u1 + u2 > 0.
    pub surface_speed2: f64,
    /// Effective modulus E' = 2/((1-nu1^2)/E1 + (1-nu2^2)/E2) \[Pa\], > 0.
    pub e_prime: f64,
}

impl ContactConditions {
    /// From the entrainment speed u_r = (u1+u2)/2 and the sliding speed u_s = u1 - u2 \[m/s\].
    pub fn from_rolling_sliding(
        load_per_length: f64,
        reduced_radius: f64,
        rolling_speed: f64,
        sliding_speed: f64,
        e_prime: f64,
    ) -> Self {
        ContactConditions {
            load_per_length,
            reduced_radius,
            surface_speed1: rolling_speed + sliding_speed / 2.0,
            surface_speed2: rolling_speed - sliding_speed / 2.0,
            e_prime,
        }
    }

    /// Entrainment (rolling) speed u_r = (u1 + u2)/2 \[m/s\].
    pub fn rolling_speed(&self) -> f64 {
        (self.surface_speed1 + self.surface_speed2) / 2.0
    }

    /// Sliding speed u1 - u2 \[m/s\].
    pub fn sliding_speed(&self) -> f64 {
        self.surface_speed1 - self.surface_speed2
    }

    /// Hertz half-width b = sqrt(8 w R/(pi E')) \[m\] (Johnson, Contact Mechanics eq. 4.43
    /// with E* = E'/2; docs/validation.md sec. 3).
    pub fn hertz_half_width(&self) -> f64 {
        (8.0 * self.load_per_length * self.reduced_radius / (std::f64::consts::PI * self.e_prime))
            .sqrt()
    }

    /// Maximum Hertz pressure p_h = 2 w/(pi b) = sqrt(w E'/(2 pi R)) \[Pa\].
    pub fn hertz_pressure(&self) -> f64 {
        (self.load_per_length * self.e_prime / (2.0 * std::f64::consts::PI * self.reduced_radius))
            .sqrt()
    }

    /// Checks every field; the error names it, its value and the allowed range.
    pub fn validate(&self) -> Result<(), EhlError> {
        let checks: [(&'static str, f64, bool, &str); 5] = [
            (
                "load_per_length",
                self.load_per_length,
                self.load_per_length > 0.0,
                "> 0 N/m",
            ),
            (
                "reduced_radius",
                self.reduced_radius,
                self.reduced_radius > 0.0,
                "> 0 m",
            ),
            ("e_prime", self.e_prime, self.e_prime > 0.0, "> 0 Pa"),
            ("surface_speed1", self.surface_speed1, true, "finite"),
            (
                "rolling_speed",
                self.rolling_speed(),
                self.rolling_speed() > 0.0,
                "(u1 + u2)/2 > 0 m/s (the lubricant must be entrained)",
            ),
        ];
        for (field, value, ok, allowed) in checks {
            if !ok || !value.is_finite() || !self.surface_speed2.is_finite() {
                return Err(EhlError::InvalidInput {
                    field,
                    value,
                    allowed: allowed.to_string(),
                });
            }
        }
        Ok(())
    }
}

/// Time discretisation of the squeeze term d(rho h)/dt.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TimeScheme {
    /// First-order implicit (backward) Euler.
    ImplicitEuler,
    /// Second-order backward differences (BDF2); the first step is Euler.
    Bdf2,
}

/// Numerical options of the EHL solvers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EhlOptions {
    /// Number of grid nodes N (>= 17). 2^k + 1 puts a node at x = 0 on the default domain.
    pub nodes: usize,
    /// Domain inlet in units of the Hertz half-width (default -2.5, docs/model.md sec. 6).
    /// Below Moes M ~ 5 the inlet meniscus is longer than that: widen it (docs/ehl.md).
    pub inlet: f64,
    /// Domain outlet in units of the Hertz half-width (default 1.5).
    pub outlet: f64,
    /// Convergence: max-norm of the scaled complementarity residual (see [`reynolds`]).
    pub residual_tolerance: f64,
    /// Convergence: |int p dx - w| / w.
    pub load_tolerance: f64,
    /// Newton iterations allowed per solve (per time step in the transient).
    pub max_iterations: usize,
    /// Elastic deformation on (off: rigid surfaces).
    pub elastic: bool,
    /// Pressure-dependent viscosity on (off: eta = eta0).
    pub piezoviscous: bool,
    /// Pressure-dependent density on (off: rho = rho0).
    pub compressible: bool,
    /// Time scheme of the transient solver.
    pub time_scheme: TimeScheme,
    /// Half bandwidth of the banded preconditioner (number of kernel diagonals kept each side).
    pub preconditioner_half_band: usize,
}

/// Default half bandwidth of the banded preconditioner
/// (`EhlOptions::preconditioner_half_band`; docs/ehl.md sec. 3).
pub const DEFAULT_PRECONDITIONER_HALF_BAND: usize = 4;

/// Default grid size for one contact (the FMU's `ehl_nodes` default is 257; see docs/ehl.md
/// for the grid convergence that supports it).
pub const DEFAULT_NODES: usize = 257;

impl Default for EhlOptions {
    fn default() -> Self {
        EhlOptions {
            nodes: DEFAULT_NODES,
            inlet: -2.5,
            outlet: 1.5,
            residual_tolerance: 1.0e-6,
            load_tolerance: 1.0e-8,
            max_iterations: 200,
            elastic: true,
            piezoviscous: true,
            compressible: true,
            time_scheme: TimeScheme::Bdf2,
            preconditioner_half_band: DEFAULT_PRECONDITIONER_HALF_BAND,
        }
    }
}

/// Smallest grid the solver accepts (a few nodes across the contact).
pub const MIN_NODES: usize = 17;
/// Largest grid the solver accepts (2^16 + 1; about 60 MB of workspace, most of it the
/// GMRES basis), so that a mistyped parameter cannot exhaust memory.
pub const MAX_NODES: usize = 65537;

impl EhlOptions {
    pub fn validate(&self) -> Result<(), EhlError> {
        let bad = |field: &'static str, value: f64, allowed: &str| {
            Err(EhlError::InvalidInput {
                field,
                value,
                allowed: allowed.to_string(),
            })
        };
        if !(MIN_NODES..=MAX_NODES).contains(&self.nodes) {
            return bad("nodes", self.nodes as f64, "17 ..= 65537");
        }
        if !(self.inlet.is_finite() && self.inlet < 0.0) {
            return bad("inlet", self.inlet, "< 0 (units of the Hertz half-width)");
        }
        if !(self.outlet.is_finite() && self.outlet > 0.0) {
            return bad("outlet", self.outlet, "> 0 (units of the Hertz half-width)");
        }
        if !(self.residual_tolerance > 0.0) {
            return bad("residual_tolerance", self.residual_tolerance, "> 0");
        }
        if !(self.load_tolerance > 0.0) {
            return bad("load_tolerance", self.load_tolerance, "> 0");
        }
        if self.max_iterations == 0 {
            return bad("max_iterations", 0.0, ">= 1");
        }
        if self.preconditioner_half_band < 2 {
            return bad(
                "preconditioner_half_band",
                self.preconditioner_half_band as f64,
                ">= 2",
            );
        }
        Ok(())
    }
}

/// A converged line-contact solution, dimensional (SI), per unit face width.
#[derive(Clone, Debug, PartialEq)]
pub struct EhlSolution {
    /// Node positions x \[m\] (x = 0 at the line of centres).
    pub x: Vec<f64>,
    /// Pressure p \[Pa\].
    pub p: Vec<f64>,
    /// Film thickness h \[m\].
    pub h: Vec<f64>,
    /// Effective viscosity eta* \[Pa s\] (the lubricant's selected Eyring form).
    pub eta_star: Vec<f64>,
    /// Shear stress on surface 1, tau(x,0) of LK2011 eq. (4) \[Pa\].
    pub tau1: Vec<f64>,
    /// Shear stress on surface 2, tau(x,h) \[Pa\].
    pub tau2: Vec<f64>,
    /// Film thickness at x = 0 \[m\].
    pub central_film: f64,
    /// Smallest film thickness \[m\].
    pub min_film: f64,
    /// Largest pressure \[Pa\].
    pub max_pressure: f64,
    /// Hertz pressure of the conditions \[Pa\].
    pub hertz_pressure: f64,
    /// Hertz half-width of the conditions \[m\].
    pub hertz_half_width: f64,
    /// D per unit face width, sum dx eta*/h [N s/m per m] (LK2011 eq. 8).
    pub damping_per_length: f64,
    /// F_s per unit face width, sum dx eta*(u2 - u1)/h \[N/m\] (LK2011 eq. 9).
    pub sliding_traction_per_length: f64,
    /// F_r per unit face width, sum dx (h/2) dp/dx \[N/m\] (LK2011 eq. 9).
    pub rolling_traction_per_length: f64,
    /// Largest eta* \[Pa s\].
    pub max_effective_viscosity: f64,
    /// Newton iterations used.
    pub iterations: usize,
    /// Final residual (max-norm, scaled; see [`reynolds`]).
    pub residual: f64,
    /// Final |int p dx - w|/w.
    pub load_error: f64,
    /// Always true for a returned solution (a failed solve is an error).
    pub converged: bool,
}
