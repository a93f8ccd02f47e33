//! Lubricant model (docs/model.md secs. 2 and 7): the pressure-viscosity,
//! pressure-density and shear-thinning laws that the EHL solver uses.
//!
//! **Viscosity laws** (FMU `viscosityModel`; one enum, [`ViscosityLaw`],
//! used by the EHL solver, the damping study and the operating map), p the
//! gauge pressure \[Pa\], eta \[Pa s\]:
//!
//! - 0, LK2011 eq. (5), two-slope viscosity (Allen; Goglia, Cusano and Conry,
//!   J. Tribol. 106:104 (1984)):
//!
//!   ```text
//!   ln(eta/eta0) = alpha1 p                               p < pa
//!                = H(p)                                   pa <= p <= pb
//!                = alpha1 pt + alpha2 (p - pt)            p > pb
//!   ```
//!
//!   H is the cubic Hermite interpolant between the two lines: value
//!   alpha1 pa and slope alpha1 at pa, value alpha1 pt + alpha2 (pb - pt)
//!   and slope alpha2 at pb, so ln(eta) and d ln(eta)/dp are continuous
//!   (LK2011's C1 transition; the unique cubic with these four conditions,
//!   in closed form, `table::hermite`). `cubic_coefficients_gpa` expands it to
//!   c0 + c1 p + c2 p^2 + c3 p^3 (p in GPa) for comparison with the
//!   literature. Constants: the ATF table (below) or the user's overrides.
//! - 1, Barus (Barus, Am. J. Sci. 45:87 (1893)): ln(eta/eta0) = alpha p,
//!   alpha = `barusAlpha` \[1/Pa\] (default alpha1), 0..1e-7 1/Pa. Valid to a
//!   few hundred MPa for mineral oils; it overestimates eta above (the
//!   two-slope law exists for that reason).
//! - 2, Roelands with its temperature term (C.J.A. Roelands, "Correlational
//!   aspects of the viscosity-temperature-pressure relationship of
//!   lubricating oils", PhD thesis, TU Delft, 1966; in this combined form
//!   L. Houpert, J. Tribol. 107:241 (1985), and Hamrock, Schmid and
//!   Jacobson, "Fundamentals of Fluid Film Lubrication", 2nd ed. 2004, ch. 4):
//!
//!   ```text
//!   ln(eta/eta_R) = (ln eta_R + 9.67) [ (1 + p/p0)^Z ((T - 138)/(T_R - 138))^(-S0) - 1 ]
//!   ```
//!
//!   p0 = 1.96e8 Pa, 9.67 = -ln(6.31e-5 Pa s), T and T_R in K; eta_R
//!   (`roelandsReferenceViscosity`) is the ambient viscosity at T_R
//!   (`roelandsReferenceTemperature`), Z = `roelandsZ`, S0 = `roelandsS0`.
//!   At one temperature it is the isothermal Roelands law about
//!   eta0(T) = eta(0, T): ln(eta/eta0) = (ln eta0 + 9.67)\[(1 + p/p0)^Z - 1\].
//!   The defaults (`params::DEFAULT_ROELANDS_*`) are fitted to the ATF of
//!   LK2011 Table 2 at p -> 0 (slope alpha1 at 50 degC, eta0 at 25/75 degC);
//!   they are not fitted to its high-pressure branch.
//! - 3, a measured table eta(p, T) from the CSV file `viscosityTable`,
//!   interpolated monotonically in ln(eta) (PCHIP in p, linear in T; format,
//!   checks and interpolation in the [`table`] module).
//!
//! **Density**: Dowson-Higginson, rho/rho0 = (5.9e8 + 1.34 p)/(5.9e8 + p), p in Pa
//! (Dowson and Higginson, "Elasto-hydrodynamic lubrication", 1966; an
//! assumption: LK2011 does not give its density law), for every viscosity law.
//!
//! **Shear thinning**: Eyring effective viscosity (docs/model.md sec. 2):
//! X = eta |u1 - u2| / (tau0 h),
//! tangent ("cosh") form eta* = eta / cosh(asinh X) = eta / sqrt(1 + X^2),
//! secant form eta_s = tau_m h / |u1 - u2| = eta asinh(X) / X.
//!
//! **The Eyring reference stress tau0** (FMU `eyringStressLaw`): 0, the
//! constant `tau0` (LK2011 gives no value; docs/model.md sec. 7), or 1, the
//! pressure-dependent law of Li and Kahraman, Tribol. Trans. 53:554-563
//! (2010), to which LK2011 refer for their Eyring fluid
//! ([`PressureEyringStress`]):
//!
//! ```text
//! tau0(p) = tau0a + (tau_e/2) (1 + tanh(Theta (2p/(ps + pe) - 1)))
//! tau_e = tau0a + kappa (pe - ps),   Theta = kappa (pe - ps)/tau_e
//! ```
//!
//! (tau0a = 5 MPa, kappa = 0.035, ps = 0.5 GPa, pe = 3.5 GPa published
//! for a 75W90 gear oil: 25.4 / 27.9 / 31.1 / 35.6 MPa at 0.45 / 0.6 /
//! 0.775 / 1.0 GPa; tested in tests/mixed_lubrication.rs.) tau0 is taken
//! at the local pressure of each film node, in the Reynolds flow factor
//! as in eta*, D_n and the tractions.
//!
//! **The ATF of LK2011 Table 2** is tabulated at 25, 50 and 75 degC
//! (docs/model.md sec. 7). Between rows we interpolate **linearly in
//! temperature for rho0, alpha1, alpha2, pa, pb, pt and linearly in
//! temperature for ln(eta0)** (an Arrhenius-like, exponential-in-T viscosity
//! between rows; the viscosity of mineral oils falls roughly exponentially
//! with temperature over a 25 K span, so interpolating ln(eta0) is closer
//! than eta0 itself). Outside 298.15..348.15 K there is no data:
//! [`LubricantModel::at`] reports an error unless the user gives every
//! constant the selected law takes from the table.

pub mod table;

pub use crate::model::error::LubricantError;

use std::sync::Arc;

pub use table::{TableAtTemperature, TableProblem, ViscosityTable, ViscosityTableError};

use crate::model::params::{
    EyringForm, EyringStressLaw, EyringStressParams, LubricantOverrides, ModelParameters,
    ViscosityModel, ViscosityParams,
};

/// Dowson-Higginson constant A \[Pa\] in rho/rho0 = (A + B p)/(A + p).
const DOWSON_HIGGINSON_A: f64 = 5.9e8;
/// Dowson-Higginson constant B \[-\] (the limiting density ratio at p -> inf).
const DOWSON_HIGGINSON_B: f64 = 1.34;

/// Pressure unit in which the cubic transition coefficients are reported (1 GPa).
const GIGAPASCAL: f64 = 1.0e9;

/// Below this |X| the secant ratio asinh(X)/X is evaluated by its Taylor
/// series 1 - X^2/6 (relative error < 1e-17 there).
const SECANT_SERIES_LIMIT: f64 = 1.0e-4;

/// Largest ln(eta/eta0) the model returns. exp(700) is near the largest f64;
/// no converged EHL state comes near it (ln(eta/eta0) <= ~130 at Moes L = 15,
/// M = 200), it only keeps an overshooting Newton iterate finite.
const MAX_LOG_VISCOSITY_RATIO: f64 = 690.0;

// The ATF data (LK2011 Table 2) and its interpolation rule sit at the bottom
// layer (`model::atf`): the parameter specification reads the values in use
// from them too.
pub use crate::model::atf::{ATF_TABLE, AtfRow};

/// Roelands pressure p0 \[Pa\] of (1 + p/p0)^Z (Roelands 1966; the 5.1e-9
/// 1/Pa = 1/p0 of Hamrock et al. 2004, ch. 4).
pub const ROELANDS_PRESSURE: f64 = 1.96e8;

pub use crate::model::params::{
    BARUS_ALPHA_ALLOWED, ROELANDS_LN_ETA_INF, ROELANDS_REFERENCE_TEMPERATURE_ALLOWED,
    ROELANDS_REFERENCE_VISCOSITY_ALLOWED, ROELANDS_S0_ALLOWED, ROELANDS_TEMPERATURE_INF,
    ROELANDS_Z_ALLOWED, barus_alpha_in_range, roelands_reference_temperature_in_range,
    roelands_reference_viscosity_in_range, roelands_s0_in_range, roelands_z_in_range,
};

/// The inputs of [`Lubricant::new`] (a two-slope fluid), SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LubricantSpec {
    /// Ambient viscosity eta0 \[Pa s\], > 0.
    pub eta0: f64,
    /// Ambient density rho0 \[kg/m^3\], > 0.
    pub rho0: f64,
    /// Pressure-viscosity coefficient below pa \[1/Pa\], >= 0.
    pub alpha1: f64,
    /// Pressure-viscosity coefficient above pb \[1/Pa\], >= 0.
    pub alpha2: f64,
    /// Start of the transition \[Pa\], 0 < pa < pt.
    pub pa: f64,
    /// End of the transition \[Pa\], pb > pt.
    pub pb: f64,
    /// Intersection of the two lines \[Pa\], pa < pt < pb.
    pub pt: f64,
    /// Eyring reference stress tau0 \[Pa\], > 0.
    pub tau0: f64,
    /// Which effective viscosity is reported (the Reynolds flow factor always
    /// uses the tangent form, see [`Lubricant::flow_viscosity`]).
    pub eyring_form: EyringForm,
}

fn require(ok: bool, field: &'static str, value: f64, allowed: &str) -> Result<(), LubricantError> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(LubricantError::Parameter {
            field,
            value,
            allowed: allowed.to_string(),
        })
    }
}

/// The two-slope law of LK2011 eq. (5) (module header), SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TwoSlope {
    /// Slope of ln(eta) below pa \[1/Pa\].
    pub alpha1: f64,
    /// Slope of ln(eta) above pb \[1/Pa\].
    pub alpha2: f64,
    /// Start, end of the cubic transition and intersection of the lines \[Pa\].
    pub pa: f64,
    pub pb: f64,
    pub pt: f64,
}

impl TwoSlope {
    /// ln(eta/eta0) at pa and pb, the ends of the transition.
    fn transition_ends(&self) -> (f64, f64) {
        (
            self.alpha1 * self.pa,
            self.alpha1 * self.pt + self.alpha2 * (self.pb - self.pt),
        )
    }

    /// (ln(eta/eta0), d ln(eta)/dp) at p \[Pa\]: the lines of eq. (5) outside
    /// \[pa, pb\], the closed-form C1 Hermite cubic inside (module header).
    pub fn eval(&self, p: f64) -> (f64, f64) {
        if p < self.pa {
            (self.alpha1 * p, self.alpha1)
        } else if p <= self.pb {
            let (fa, fb) = self.transition_ends();
            table::hermite(self.pa, self.pb, fa, fb, self.alpha1, self.alpha2, p)
        } else {
            (
                self.alpha1 * self.pt + self.alpha2 * (p - self.pt),
                self.alpha2,
            )
        }
    }

    /// The transition cubic as c0 + c1 p + c2 p^2 + c3 p^3 with p in GPa,
    /// expanded from the Hermite form f_a + d_a q + C q^2 + D q^3, q = p - pa,
    /// Delta = pb - pa, s = (f_b - f_a)/Delta:
    /// C = (3 s - 2 d_a - d_b)/Delta, D = (d_a + d_b - 2 s)/Delta^2.
    pub fn cubic_coefficients_gpa(&self) -> [f64; 4] {
        let (fa, fb) = self.transition_ends();
        let (pa, pb) = (self.pa / GIGAPASCAL, self.pb / GIGAPASCAL);
        let (da, db) = (self.alpha1 * GIGAPASCAL, self.alpha2 * GIGAPASCAL);
        let delta = pb - pa;
        let s = (fb - fa) / delta;
        let c = (3.0 * s - 2.0 * da - db) / delta;
        let d = (da + db - 2.0 * s) / (delta * delta);
        [
            fa - da * pa + c * pa * pa - d * pa * pa * pa,
            da - 2.0 * c * pa + 3.0 * d * pa * pa,
            c - 3.0 * d * pa,
            d,
        ]
    }
}

/// The Roelands law at one temperature T (module header): ln(eta/eta0(T)) =
/// `log_ratio_at_ambient` \[(1 + p/p0)^Z - 1\], log_ratio_at_ambient =
/// ln eta0(T) + 9.67 = (ln eta_R + 9.67) ((T - 138)/(T_R - 138))^(-S0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Roelands {
    /// Pressure-viscosity index Z \[-\].
    pub z: f64,
    /// ln(eta0(T)) - ln(eta_inf) \[-\].
    pub log_ratio_at_ambient: f64,
}

impl Roelands {
    /// (ln(eta/eta0), d ln(eta)/dp) at p \[Pa\].
    pub fn eval(&self, p: f64) -> (f64, f64) {
        let base = 1.0 + p.max(0.0) / ROELANDS_PRESSURE;
        let pz = base.powf(self.z);
        let a = self.log_ratio_at_ambient;
        (a * (pz - 1.0), a * self.z * pz / (base * ROELANDS_PRESSURE))
    }
}

/// The pressure-viscosity law of a [`Lubricant`] at its temperature: one
/// enum the EHL solver, the damping study and the operating map all use.
#[derive(Clone, Debug, PartialEq)]
pub enum ViscosityLaw {
    /// LK2011 eq. (5).
    TwoSlope(TwoSlope),
    /// Barus: ln(eta/eta0) = alpha p, alpha \[1/Pa\].
    Barus { alpha: f64 },
    /// Roelands with its temperature term (module header).
    Roelands(Roelands),
    /// A measured table, PCHIP in p and linear in T of ln(eta) (`table`).
    Table(TableAtTemperature),
}

/// A validated lubricant at one temperature: its viscosity law, the
/// Dowson-Higginson density, Eyring shear thinning.
#[derive(Clone, Debug, PartialEq)]
pub struct Lubricant {
    /// Ambient viscosity eta(p = 0) at the lubricant's temperature \[Pa s\].
    pub eta0: f64,
    /// Ambient density \[kg/m^3\] (only rho/rho0 enters the Reynolds equation).
    pub rho0: f64,
    /// Eyring reference stress \[Pa\] of the constant law.
    pub tau0: f64,
    /// The pressure-dependent Eyring stress law, if selected (then `tau0`
    /// is unused).
    pub tau0_pressure: Option<PressureEyringStress>,
    pub eyring_form: EyringForm,
    /// ln(eta/eta0) against p.
    pub law: ViscosityLaw,
}

/// The pressure-dependent Eyring reference stress of Li and Kahraman,
/// Tribol. Trans. 53:554-563 (2010) (module docs), SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PressureEyringStress {
    /// tau0a \[Pa\], > 0.
    pub ambient: f64,
    /// kappa [-], >= 0: the slope d tau0/dp of the law's middle.
    pub slope: f64,
    /// ps \[Pa\], >= 0.
    pub start: f64,
    /// pe \[Pa\], > ps.
    pub end: f64,
}

impl PressureEyringStress {
    /// The law of `params`; each constant checked, the message naming the
    /// FMU parameter.
    pub fn new(params: &EyringStressParams) -> Result<Self, LubricantError> {
        require(
            params.ambient > 0.0,
            "tau0Ambient",
            params.ambient,
            "tau0Ambient > 0 Pa",
        )?;
        require(
            params.pressure_slope >= 0.0,
            "tau0PressureSlope",
            params.pressure_slope,
            "tau0PressureSlope >= 0",
        )?;
        require(
            params.pressure_start >= 0.0,
            "tau0PressureStart",
            params.pressure_start,
            "tau0PressureStart >= 0 Pa",
        )?;
        require(
            params.pressure_end > params.pressure_start,
            "tau0PressureEnd",
            params.pressure_end,
            &format!(
                "tau0PressureEnd > tau0PressureStart = {} Pa",
                params.pressure_start
            ),
        )?;
        Ok(PressureEyringStress {
            ambient: params.ambient,
            slope: params.pressure_slope,
            start: params.pressure_start,
            end: params.pressure_end,
        })
    }

    /// (tau0 \[Pa\], d ln tau0/dp \[1/Pa\]) at pressure p \[Pa\]: the law of
    /// the module docs and its derivative,
    /// d tau0/dp = (tau_e/2) Theta (2/(ps + pe)) / cosh^2(Theta (2p/(ps + pe) - 1)).
    pub fn eval(&self, p: f64) -> (f64, f64) {
        let span = self.end - self.start;
        let tau_e = self.ambient + self.slope * span;
        let theta = self.slope * span / tau_e;
        let mid = self.start + self.end;
        let arg = theta * (2.0 * p / mid - 1.0);
        let th = arg.tanh();
        let tau0 = self.ambient + tau_e / 2.0 * (1.0 + th);
        let dtau = tau_e / 2.0 * theta * (2.0 / mid) * (1.0 - th * th);
        (tau0, dtau / tau0)
    }
}

impl Lubricant {
    /// A two-slope fluid (LK2011 eq. 5): validates the inputs.
    pub fn new(spec: LubricantSpec) -> Result<Self, LubricantError> {
        require(spec.eta0 > 0.0, "eta0", spec.eta0, "eta0 > 0 Pa s")?;
        require(spec.rho0 > 0.0, "rho0", spec.rho0, "rho0 > 0 kg/m3")?;
        require(
            spec.alpha1 >= 0.0,
            "alpha1",
            spec.alpha1,
            "alpha1 >= 0 1/Pa",
        )?;
        require(
            spec.alpha2 >= 0.0,
            "alpha2",
            spec.alpha2,
            "alpha2 >= 0 1/Pa",
        )?;
        require(spec.pa > 0.0, "pa", spec.pa, "pa > 0 Pa")?;
        require(
            spec.pt > spec.pa,
            "pt",
            spec.pt,
            &format!("pt > pa = {} Pa", spec.pa),
        )?;
        require(
            spec.pb > spec.pt,
            "pb",
            spec.pb,
            &format!("pb > pt = {} Pa", spec.pt),
        )?;
        require(spec.tau0 > 0.0, "tau0", spec.tau0, "tau0 > 0 Pa")?;
        Ok(Lubricant {
            eta0: spec.eta0,
            rho0: spec.rho0,
            tau0: spec.tau0,
            tau0_pressure: None,
            eyring_form: spec.eyring_form,
            law: ViscosityLaw::TwoSlope(TwoSlope {
                alpha1: spec.alpha1,
                alpha2: spec.alpha2,
                pa: spec.pa,
                pb: spec.pb,
                pt: spec.pt,
            }),
        })
    }

    /// A Barus fluid, ln(eta/eta0) = alpha p at all pressures; alpha = 0 gives
    /// an isoviscous fluid (the film-formula checks, which are fitted to
    /// Barus fluids). Cosh Eyring form.
    pub fn barus(eta0: f64, rho0: f64, alpha: f64, tau0: f64) -> Result<Self, LubricantError> {
        require(eta0 > 0.0, "eta0", eta0, "eta0 > 0 Pa s")?;
        require(rho0 > 0.0, "rho0", rho0, "rho0 > 0 kg/m3")?;
        require(
            barus_alpha_in_range(alpha),
            "barusAlpha",
            alpha,
            BARUS_ALPHA_ALLOWED,
        )?;
        require(tau0 > 0.0, "tau0", tau0, "tau0 > 0 Pa")?;
        Ok(Lubricant {
            eta0,
            rho0,
            tau0,
            tau0_pressure: None,
            eyring_form: EyringForm::Cosh,
            law: ViscosityLaw::Barus { alpha },
        })
    }

    /// The ATF table interpolated at `temperature` \[K\] (rule in the module
    /// header). Errors outside 298.15..348.15 K.
    pub fn atf_row(temperature: f64) -> Result<AtfRow, LubricantError> {
        crate::model::atf::row_at(temperature).ok_or_else(|| {
            let (lo, hi) = crate::model::atf::TEMPERATURE_RANGE;
            LubricantError::Parameter {
                field: "oilTemperature",
                value: temperature,
                allowed: format!(
                    "{lo}..{hi} K (the ATF data of LK2011 Table 2), unless the lubricant constants \
                     of the viscosity model are all given (eta0, rho0, alpha1 and alpha2; eta0, \
                     rho0 and barusAlpha or alpha1 for Barus)"
                ),
            }
        })
    }

    /// The lubricant of a parameter set at `params.oil_temperature`
    /// ([`LubricantModel::from_params`], then [`LubricantModel::at`]).
    pub fn from_params(params: &ModelParameters) -> Result<Self, LubricantError> {
        LubricantModel::from_params(params)?.at(params.oil_temperature)
    }

    /// The two-slope law, if that is the law.
    pub fn two_slope(&self) -> Option<&TwoSlope> {
        match &self.law {
            ViscosityLaw::TwoSlope(t) => Some(t),
            _ => None,
        }
    }

    /// Cubic transition coefficients c0..c3 of eq. (5) for p in GPa
    /// (`None` unless the law is the two-slope law).
    pub fn cubic_coefficients_gpa(&self) -> Option<[f64; 4]> {
        self.two_slope().map(TwoSlope::cubic_coefficients_gpa)
    }

    /// (ln(eta/eta0), d ln(eta)/dp \[1/Pa\]) at pressure p \[Pa\] of the law,
    /// before the `MAX_LOG_VISCOSITY_RATIO` clamp.
    fn law_eval(&self, p: f64) -> (f64, f64) {
        match &self.law {
            ViscosityLaw::TwoSlope(t) => t.eval(p),
            ViscosityLaw::Barus { alpha } => (alpha * p, *alpha),
            ViscosityLaw::Roelands(r) => r.eval(p),
            ViscosityLaw::Table(t) => {
                let (ln_eta, slope) = t.eval(p);
                (ln_eta - self.eta0.ln(), slope)
            }
        }
    }

    /// (ln(eta/eta0), d ln(eta)/dp \[1/Pa\]) at pressure p \[Pa\] in one
    /// evaluation of the law (the EHL solver needs both at every node).
    pub fn log_viscosity(&self, p: f64) -> (f64, f64) {
        let (ratio, slope) = self.law_eval(p);
        (ratio.min(MAX_LOG_VISCOSITY_RATIO), slope)
    }

    /// ln(eta/eta0) at pressure p \[Pa\] of the selected law.
    pub fn log_viscosity_ratio(&self, p: f64) -> f64 {
        self.law_eval(p).0.min(MAX_LOG_VISCOSITY_RATIO)
    }

    /// Viscosity eta(p) \[Pa s\] of the selected law.
    pub fn viscosity(&self, p: f64) -> f64 {
        self.eta0 * self.log_viscosity_ratio(p).exp()
    }

    /// d ln(eta)/dp \[1/Pa\] of the selected law (continuous for every law).
    pub fn log_viscosity_slope(&self, p: f64) -> f64 {
        self.law_eval(p).1
    }

    /// The pressure-viscosity coefficient for the film-thickness formulas,
    /// d ln(eta)/dp at p = 0 \[1/Pa\]: alpha1 for eq. (5), alpha for Barus,
    /// Z (ln eta0 + 9.67)/p0 for Roelands (its usual "equivalent alpha";
    /// shared EHL practice, e.g. Hamrock et al. 2004 ch. 4), the table's
    /// initial slope. Only the solver's initial guess uses it.
    pub fn film_pressure_viscosity(&self) -> f64 {
        self.law_eval(0.0).1.max(0.0)
    }

    /// Dowson-Higginson density ratio rho/rho0 = (5.9e8 + 1.34 p)/(5.9e8 + p), p \[Pa\].
    pub fn density_ratio(&self, p: f64) -> f64 {
        (DOWSON_HIGGINSON_A + DOWSON_HIGGINSON_B * p) / (DOWSON_HIGGINSON_A + p)
    }

    /// d ln(rho)/dp \[1/Pa\] of the Dowson-Higginson law.
    pub fn log_density_slope(&self, p: f64) -> f64 {
        DOWSON_HIGGINSON_B / (DOWSON_HIGGINSON_A + DOWSON_HIGGINSON_B * p)
            - 1.0 / (DOWSON_HIGGINSON_A + p)
    }

    /// The Eyring reference stress at pressure p \[Pa\] and its logarithmic
    /// slope: (tau0 \[Pa\], d ln tau0/dp \[1/Pa\]); (the constant `tau0`, 0)
    /// for the constant law.
    #[inline]
    pub fn eyring_stress(&self, p: f64) -> (f64, f64) {
        match &self.tau0_pressure {
            None => (self.tau0, 0.0),
            Some(law) => law.eval(p),
        }
    }

    /// Eyring shear-rate parameter X = eta |du| / (tau0(p) h) \[-\]: the
    /// Newtonian shear stress over tau0. eta \[Pa s\], h film \[m\], du = u1 -
    /// u2 \[m/s\], p the local pressure \[Pa\] (for the pressure-dependent tau0).
    pub fn eyring_ratio(&self, eta: f64, h: f64, du: f64, p: f64) -> f64 {
        eta * du.abs() / (self.eyring_stress(p).0 * h)
    }

    /// Flow (Poiseuille) viscosity of the Reynolds equation: the tangent form
    /// eta / sqrt(1 + X^2), X = eta |du| / (tau0 h) (docs/model.md
    /// sec. 2: linearising sinh about the mid-plane stress tau_m gives the flow
    /// factor h^3 cosh(tau_m/tau0)/(12 eta); valid while h |dp/dx| / 2 << tau0).
    pub fn flow_viscosity(&self, eta: f64, h: f64, du: f64, p: f64) -> f64 {
        let x = self.eyring_ratio(eta, h, du, p);
        eta / (1.0 + x * x).sqrt()
    }

    /// Effective viscosity eta* \[Pa s\] in the selected Eyring form (docs/model.md sec. 2):
    /// cosh (default) eta/sqrt(1 + X^2); secant eta asinh(X)/X = tau_m h/|du|.
    /// Both equal eta at du = 0 (pure rolling). p: the local pressure \[Pa\].
    pub fn effective_viscosity(&self, eta: f64, h: f64, du: f64, p: f64) -> f64 {
        match self.eyring_form {
            EyringForm::Cosh => self.flow_viscosity(eta, h, du, p),
            EyringForm::Secant => {
                let x = self.eyring_ratio(eta, h, du, p);
                if x < SECANT_SERIES_LIMIT {
                    eta * (1.0 - x * x / 6.0)
                } else {
                    eta * x.asinh() / x
                }
            }
        }
    }
}

/// The lubricant as a function of temperature, built once from the
/// parameters (the table file is read and checked here): `at(T)` gives the
/// [`Lubricant`] at an oil temperature (module header for each law's rule).
#[derive(Clone, Debug, PartialEq)]
pub struct LubricantModel {
    overrides: LubricantOverrides,
    viscosity: ViscosityParams,
    tau0: f64,
    tau0_pressure: Option<PressureEyringStress>,
    eyring_form: EyringForm,
    table: Option<Arc<ViscosityTable>>,
}

impl LubricantModel {
    /// Checks the constants of the selected viscosity law (each named, with
    /// its range) and reads the table file for `ViscosityModel::Table`.
    pub fn from_params(params: &ModelParameters) -> Result<Self, LubricantError> {
        require(params.tau0 > 0.0, "tau0", params.tau0, "tau0 > 0 Pa")?;
        let tau0_pressure = match params.eyring_stress.law {
            EyringStressLaw::Constant => None,
            EyringStressLaw::PressureDependent => {
                Some(PressureEyringStress::new(&params.eyring_stress)?)
            }
        };
        let v = &params.viscosity;
        let mut table = None;
        match v.model {
            ViscosityModel::TwoSlope => {}
            ViscosityModel::Barus => {
                if let Some(alpha) = v.barus_alpha {
                    require(
                        barus_alpha_in_range(alpha),
                        "barusAlpha",
                        alpha,
                        BARUS_ALPHA_ALLOWED,
                    )?;
                }
            }
            ViscosityModel::Roelands => {
                require(
                    roelands_z_in_range(v.roelands_z),
                    "roelandsZ",
                    v.roelands_z,
                    ROELANDS_Z_ALLOWED,
                )?;
                require(
                    roelands_s0_in_range(v.roelands_s0),
                    "roelandsS0",
                    v.roelands_s0,
                    ROELANDS_S0_ALLOWED,
                )?;
                let tr = v.roelands_reference_temperature;
                require(
                    roelands_reference_temperature_in_range(tr),
                    "roelandsReferenceTemperature",
                    tr,
                    ROELANDS_REFERENCE_TEMPERATURE_ALLOWED,
                )?;
                let eta_r = v.roelands_reference_viscosity;
                require(
                    roelands_reference_viscosity_in_range(eta_r),
                    "roelandsReferenceViscosity",
                    eta_r,
                    ROELANDS_REFERENCE_VISCOSITY_ALLOWED,
                )?;
            }
            ViscosityModel::Table => {
                if v.table_path.is_empty() {
                    return Err(LubricantError::Table(ViscosityTableError {
                        path: String::new(),
                        line: None,
                        problem: TableProblem::Missing,
                    }));
                }
                // The data read once per initialization (`table::with_table`),
                // else (a parameter set built in Rust) the file itself.
                table = Some(Arc::new(match &v.table {
                    Some(data) => ViscosityTable::from_data(data)?,
                    None => ViscosityTable::read(&v.table_path)?,
                }));
            }
        }
        Ok(LubricantModel {
            overrides: params.lubricant_overrides,
            viscosity: v.clone(),
            tau0: params.tau0,
            tau0_pressure,
            eyring_form: params.eyring_form,
            table,
        })
    }

    /// The viscosity law in use.
    pub fn viscosity_model(&self) -> ViscosityModel {
        self.viscosity.model
    }

    /// The oil temperatures \[K\] the data cover when they are limited by
    /// a measured table (`ViscosityModel::Table`: its first and last
    /// temperature); `None` for the closed-form laws (their limits are
    /// checked by `at`).
    pub fn temperature_range(&self) -> Option<(f64, f64)> {
        self.table.as_ref().map(|t| t.temperature_range())
    }

    /// Whether the lubricant takes constants from the ATF rows (25, 50,
    /// 75 degC), i.e. the two-slope or Barus law without all of its
    /// temperature-dependent constants given (`at`).
    fn needs_atf_rows(&self) -> bool {
        let o = &self.overrides;
        match self.viscosity.model {
            ViscosityModel::TwoSlope => {
                !(o.eta0.is_some() && o.rho0.is_some() && o.alpha1.is_some() && o.alpha2.is_some())
            }
            ViscosityModel::Barus => {
                let alpha = self.viscosity.barus_alpha.or(o.alpha1);
                !(o.eta0.is_some() && o.rho0.is_some() && alpha.is_some())
            }
            ViscosityModel::Roelands | ViscosityModel::Table => false,
        }
    }

    /// The oil temperatures \[K\] the lubricant data cover, where they
    /// are limited: a measured table's first and last temperature, or the
    /// ATF rows' 25-75 degC for a law that takes its constants from them
    /// (`needs_atf_rows`); `None` for a law valid at any temperature (the
    /// Roelands temperature term, or all constants given).
    pub fn data_temperature_range(&self) -> Option<(f64, f64)> {
        self.temperature_range().or_else(|| {
            self.needs_atf_rows().then(|| {
                (
                    ATF_TABLE[0].temperature,
                    ATF_TABLE[ATF_TABLE.len() - 1].temperature,
                )
            })
        })
    }

    /// The lubricant at oil temperature `temperature` \[K\].
    ///
    /// - two-slope: the ATF row at T (`Lubricant::atf_row`), overridden by
    ///   the user's values; outside 25-75 degC eta0, rho0, alpha1 and alpha2
    ///   must all be given.
    /// - Barus: eta0 and rho0 likewise, alpha = barusAlpha, else alpha1.
    /// - Roelands: eta0(T) from the temperature term; rho0 as above.
    /// - table: eta0 = the table's eta(p = 0, T); rho0 as above.
    ///
    /// For the Roelands and table laws, rho0 outside the ATF range is the
    /// nearest row's unless given: only rho/rho0 enters the Reynolds
    /// equation, so rho0 has no effect on any result.
    pub fn at(&self, temperature: f64) -> Result<Lubricant, LubricantError> {
        let o = &self.overrides;
        let v = &self.viscosity;
        require(
            temperature > 0.0,
            "oilTemperature",
            temperature,
            "oilTemperature > 0 K",
        )?;
        let row = Lubricant::atf_row(temperature);
        let nearest_row = || {
            if temperature < ATF_TABLE[0].temperature {
                ATF_TABLE[0]
            } else {
                ATF_TABLE[2]
            }
        };
        let rho0 = match (&row, o.rho0) {
            (_, Some(r)) => r,
            (Ok(row), None) => row.rho0,
            (Err(_), None) => nearest_row().rho0,
        };
        match v.model {
            ViscosityModel::TwoSlope => {
                let all_given = !self.needs_atf_rows();
                let row = match row {
                    Ok(row) => row,
                    Err(e) if !all_given => return Err(e),
                    // pa, pb, pt are the same in every row of the table; the others are overridden.
                    Err(_) => ATF_TABLE[crate::model::atf::REFERENCE_ROW],
                };
                let v = o.apply(&row);
                Lubricant::new(LubricantSpec {
                    eta0: v.eta0,
                    rho0: v.rho0,
                    alpha1: v.alpha1,
                    alpha2: v.alpha2,
                    pa: v.pa,
                    pb: v.pb,
                    pt: v.pt,
                    tau0: self.tau0,
                    eyring_form: self.eyring_form,
                })
                .map(|mut lub| {
                    lub.tau0_pressure = self.tau0_pressure;
                    lub
                })
            }
            ViscosityModel::Barus => {
                let alpha = v.barus_alpha.or(o.alpha1);
                let all_given = !self.needs_atf_rows();
                let row = match row {
                    Ok(row) => row,
                    Err(e) if !all_given => return Err(e),
                    Err(_) => ATF_TABLE[crate::model::atf::REFERENCE_ROW],
                };
                let mut lub = Lubricant::barus(
                    o.eta0.unwrap_or(row.eta0),
                    o.rho0.unwrap_or(row.rho0),
                    alpha.unwrap_or(row.alpha1),
                    self.tau0,
                )?;
                lub.eyring_form = self.eyring_form;
                lub.tau0_pressure = self.tau0_pressure;
                Ok(lub)
            }
            ViscosityModel::Roelands => {
                require(
                    temperature > ROELANDS_TEMPERATURE_INF,
                    "oilTemperature",
                    temperature,
                    "oilTemperature > 138 K for the Roelands temperature term",
                )?;
                let theta = (temperature - ROELANDS_TEMPERATURE_INF)
                    / (v.roelands_reference_temperature - ROELANDS_TEMPERATURE_INF);
                let a_ref = v.roelands_reference_viscosity.ln() - ROELANDS_LN_ETA_INF;
                let a = a_ref * theta.powf(-v.roelands_s0);
                Ok(Lubricant {
                    eta0: (a + ROELANDS_LN_ETA_INF).exp(),
                    rho0,
                    tau0: self.tau0,
                    tau0_pressure: self.tau0_pressure,
                    eyring_form: self.eyring_form,
                    law: ViscosityLaw::Roelands(Roelands {
                        z: v.roelands_z,
                        log_ratio_at_ambient: a,
                    }),
                })
            }
            ViscosityModel::Table => {
                let table = self
                    .table
                    .as_ref()
                    .expect("from_params reads the table for ViscosityModel::Table");
                let at = table.at_temperature(temperature)?;
                Ok(Lubricant {
                    eta0: at.eval(0.0).0.exp(),
                    rho0,
                    tau0: self.tau0,
                    tau0_pressure: self.tau0_pressure,
                    eyring_form: self.eyring_form,
                    law: ViscosityLaw::Table(at),
                })
            }
        }
    }
}
