//! Model parameters: the physics inputs of one gear-pair instance, in SI units.
//!
//! This struct is the contract between the FMI layer (which fills it from the
//! variable table) and the physics core (which validates and uses it). The
//! defaults are the example pair of LK2011 Tables 1 and 2 (docs/model.md sec. 7);
//! every value that LK2011 does not give is documented at its constant.
//!
//! Validation of individual modules lives with the module (geometry in
//! `gear`, lubricant in `lubricant`). The specification of each parameter
//! (FMU name, unit, range, accessors) is `model::param_spec`, which also
//! holds `ModelParameters::check_finite` (NaN and infinities, so that no
//! module ever sees them) and `check_ranges`.

pub use super::error::ParamError;
use super::range::{RealRange, range};
use super::table_data::TableData;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// Steel density used to derive the default gear inertias \[kg/m^3\]
/// (typical carbon / case-hardening steel, e.g. 16MnCr5: 7850 kg/m^3).
pub const STEEL_DENSITY: f64 = 7850.0;

/// Default bore diameter of both gear bodies \[m\]. Not given by LK2011; a
/// 50 mm bore is a plausible shaft seat for a 150 mm pitch-diameter gear and
/// gives m_e = 0.776 kg, the value of docs/validation.md sec. 4.
pub const DEFAULT_BORE_DIAMETER: f64 = 0.050;

/// Young's modulus of steel \[Pa\]. docs/model.md sec. 7: 206-207 GPa reproduce the
/// pitch-line Hertz pressures of LK2011; docs/validation.md sec. 1 uses 207 GPa.
pub const DEFAULT_YOUNGS_MODULUS: f64 = 207.0e9;

/// Poisson's ratio of steel [-] (docs/model.md sec. 7).
pub const DEFAULT_POISSON_RATIO: f64 = 0.3;

/// Eyring reference stress tau0 \[Pa\]. No published value exists for the
/// LK2011 ATF (docs/model.md sec. 7); a few MPa is typical of
/// mineral oils and ATFs. We take 5 MPa, the middle of that range; it is a
/// parameter so a user with measured traction data can set it.
pub const DEFAULT_EYRING_STRESS: f64 = 5.0e6;

/// Baseline pinion speed: 2000 rpm (docs/model.md sec. 7) in rad/s.
pub const DEFAULT_NOMINAL_SPEED: f64 = 2000.0 * std::f64::consts::PI / 30.0;

/// Baseline pinion torque \[N m\] (docs/model.md sec. 7).
pub const DEFAULT_TORQUE: f64 = 300.0;

/// The default `maxStepMeshFraction`, f_mesh of the integrator's substep
/// rule (`dynamics::integrator`): 1/50 of the mesh period. With the
/// natural-period bound 1/40 beside it, every output of the four cases of
/// `examples/substep_convergence.rs` (2000 rpm with the constant and the
/// EHL damping, contact loss at the primary resonance, 6000 rpm) stays
/// within 1e-4 of the converged one (docs/performance.md, "The substep");
/// 1/25 does not where the mesh bound sets the substep.
pub const DEFAULT_MAX_STEP_MESH_FRACTION: f64 = 1.0 / 50.0;

/// Baseline oil temperature: 50 degC in K (docs/model.md sec. 7).
pub const DEFAULT_OIL_TEMPERATURE: f64 = 323.15;

/// How the mesh damping is modelled (docs/fmu.md `dampingModel`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum DampingModel {
    /// 0: classical constant damping ratio on the LOA, c = 2 zeta sqrt(k_m m_e).
    ConstantZeta,
    /// 1: EHL damping with pitch-point radii, LK2011 eq. (11c).
    EhlPitch,
    /// 2: EHL damping with the actual radii of each pair, LK2011 eq. (10c).
    EhlFull,
}

impl DampingModel {
    /// Maps the FMU Integer to the enum; `None` for an unknown code.
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            0 => Some(Self::ConstantZeta),
            1 => Some(Self::EhlPitch),
            2 => Some(Self::EhlFull),
            _ => None,
        }
    }
    pub fn code(self) -> i32 {
        match self {
            Self::ConstantZeta => 0,
            Self::EhlPitch => 1,
            Self::EhlFull => 2,
        }
    }
}

/// Which tooth-pair stiffness model feeds the load distribution (docs/model.md sec. 5).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum StiffnessModel {
    /// 0: potential energy method with the Sainsot fillet-foundation term and Hertz.
    PotentialEnergy,
    /// 1: ISO 6336-1 method B single-pair stiffness c' (constant along the path).
    Iso6336,
    /// 2: the simple PEM kept for comparison: radial flank below the base
    /// circle, Sainsot fillet term, linear Yang-Sun Hertz, no coupling of
    /// the loaded teeth (docs/stiffness.md).
    SimplePotentialEnergy,
}

impl StiffnessModel {
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            0 => Some(Self::PotentialEnergy),
            1 => Some(Self::Iso6336),
            2 => Some(Self::SimplePotentialEnergy),
            _ => None,
        }
    }
    pub fn code(self) -> i32 {
        match self {
            Self::PotentialEnergy => 0,
            Self::Iso6336 => 1,
            Self::SimplePotentialEnergy => 2,
        }
    }
}

/// Boundary condition of the gear body at the bore, for the body term of
/// the tooth compliance (gear::pem, docs/stiffness.md).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum BoreCondition {
    /// 0: the bore is held fixed (a rigid shaft seat); tooth deflections are
    /// measured against the bore, so the web torsion between bore and root
    /// is part of the mesh compliance. The FMU's rotational degrees of
    /// freedom are the shafts, so this is the default.
    Fixed,
    /// 1: deflections measured against the rim: the web torsion is left out
    /// of the mesh compliance, for a host that models the gear web as its
    /// own torsional spring between the shaft and the rim inertia.
    Rim,
}

impl BoreCondition {
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            0 => Some(Self::Fixed),
            1 => Some(Self::Rim),
            _ => None,
        }
    }
    pub fn code(self) -> i32 {
        match self {
            Self::Fixed => 0,
            Self::Rim => 1,
        }
    }
}

/// Shape of a profile relief (docs/model.md sec. 5).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ReliefShape {
    /// 0: relief grows linearly with roll angle from its start.
    Linear,
    /// 1: relief grows with the square of the roll angle from its start.
    Parabolic,
}

impl ReliefShape {
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            0 => Some(Self::Linear),
            1 => Some(Self::Parabolic),
            _ => None,
        }
    }
    pub fn code(self) -> i32 {
        match self {
            Self::Linear => 0,
            Self::Parabolic => 1,
        }
    }
}

/// A tip or root relief of one gear's profile.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Relief {
    /// Amount of material removed at the tip (or at the SAP for root relief),
    /// measured along the LOA \[m\]. 0 = no relief.
    pub amount: f64,
    /// Roll angle of this gear at which the relief starts \[rad\].
    pub start_roll_angle: f64,
    pub shape: ReliefShape,
}

impl Relief {
    pub const NONE: Relief = Relief {
        amount: 0.0,
        start_roll_angle: 0.0,
        shape: ReliefShape::Linear,
    };
}

/// Lubricant values a user set explicitly; `None` = take it from the ATF
/// table at the oil temperature (docs/model.md sec. 7, docs/fmu.md).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LubricantOverrides {
    pub eta0: Option<f64>,
    pub rho0: Option<f64>,
    pub alpha1: Option<f64>,
    pub alpha2: Option<f64>,
    pub pa: Option<f64>,
    pub pb: Option<f64>,
    pub pt: Option<f64>,
}

/// Pressure-viscosity law of the lubricant (FMU `viscosityModel`;
/// `lubricant` module header for the equations).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ViscosityModel {
    /// 0: two-slope law, LK2011 eq. (5) (default).
    TwoSlope,
    /// 1: Barus, ln(eta/eta0) = alpha p.
    Barus,
    /// 2: Roelands with its temperature term (Roelands 1966; Houpert 1985).
    Roelands,
    /// 3: a measured table eta(p, T) from the CSV file `viscosityTable`.
    Table,
}

impl ViscosityModel {
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            0 => Some(Self::TwoSlope),
            1 => Some(Self::Barus),
            2 => Some(Self::Roelands),
            3 => Some(Self::Table),
            _ => None,
        }
    }
    pub fn code(self) -> i32 {
        match self {
            Self::TwoSlope => 0,
            Self::Barus => 1,
            Self::Roelands => 2,
            Self::Table => 3,
        }
    }
}

/// Roelands pressure-viscosity index Z \[-\] of the default: the value whose
/// low-pressure slope Z (ln eta_R + 9.67)/p0 equals alpha1 = 15.6 1/GPa of
/// the LK2011 ATF at 50 degC (eta_R = 0.0178 Pa s, p0 = 1.96e8 Pa):
/// Z = 15.6e-9 * 1.96e8 / (ln 0.0178 + 9.67) = 0.542. Typical mineral oils
/// have 0.4-0.8 (Hamrock, Schmid and Jacobson, "Fundamentals of Fluid Film
/// Lubrication", 2nd ed. 2004, ch. 4).
pub const DEFAULT_ROELANDS_Z: f64 = 0.542;

/// Roelands temperature-viscosity index S0 \[-\] of the default: the least
/// squares fit of the Roelands temperature term to the ATF's eta0 at 25 and
/// 75 degC about 50 degC (LK2011 Table 2: S0 = 1.115 and 1.090 from the two
/// rows alone). Mineral oils: about 1.0-1.5 (Hamrock et al. 2004, ch. 4).
pub const DEFAULT_ROELANDS_S0: f64 = 1.107;

/// Reference temperature of the default Roelands fluid \[K\]: 50 degC, the
/// ATF row whose eta0 is the reference viscosity.
pub const DEFAULT_ROELANDS_REFERENCE_TEMPERATURE: f64 = 323.15;

/// Reference viscosity of the default Roelands fluid \[Pa s\]: the ATF's
/// eta0 at 50 degC (LK2011 Table 2).
pub const DEFAULT_ROELANDS_REFERENCE_VISCOSITY: f64 = 0.0178;

/// ln(eta_inf / (1 Pa s)) of the Roelands law: eta_inf = 6.31e-5 Pa s, the
/// viscosity all mineral oils approach at high temperature (Roelands 1966).
pub const ROELANDS_LN_ETA_INF: f64 = -9.67;

/// Temperature \[K\] at which the Roelands temperature term is singular
/// (T - 138 K; Roelands 1966).
pub const ROELANDS_TEMPERATURE_INF: f64 = 138.0;

// The ranges of the viscosity-law constants on their own (each checked when
// set through the FMU and when the lubricant is built): the declared range
// (`model::range`) and the text of the lubricant's message.

/// Barus alpha \[1/Pa\]: 0 (isoviscous) to 100 1/GPa (mineral oils and ATFs
/// have 10-35 1/GPa; LK2011 Table 2: 13.5-18.7 1/GPa).
pub const BARUS_ALPHA: RealRange = range(
    0.0,
    1.0e-7,
    "isoviscous to 100 1/GPa; mineral oils and ATFs have 10-35 1/GPa (LK2011 Table 2: 13.5-18.7)",
);
pub fn barus_alpha_in_range(alpha: f64) -> bool {
    BARUS_ALPHA.contains(alpha)
}
pub const BARUS_ALPHA_ALLOWED: &str = "0 <= barusAlpha <= 1e-7 1/Pa";

/// Roelands Z \[-\]: (0, 1.5] (typical 0.4-0.8, Hamrock et al. 2004, ch. 4).
pub const ROELANDS_Z: RealRange = range(
    0.0,
    1.5,
    "typical 0.4-0.8 (Hamrock, Schmid and Jacobson 2004, ch. 4)",
)
.above();
pub fn roelands_z_in_range(z: f64) -> bool {
    ROELANDS_Z.contains(z)
}
pub const ROELANDS_Z_ALLOWED: &str = "0 < roelandsZ <= 1.5";

/// Roelands S0 \[-\]: [0, 5] (typical 1.0-1.5, Hamrock et al. 2004, ch. 4).
pub const ROELANDS_S0: RealRange = range(
    0.0,
    5.0,
    "typical 1.0-1.5 (Hamrock, Schmid and Jacobson 2004, ch. 4)",
);
pub fn roelands_s0_in_range(s0: f64) -> bool {
    ROELANDS_S0.contains(s0)
}
pub const ROELANDS_S0_ALLOWED: &str = "0 <= roelandsS0 <= 5";

/// Roelands reference temperature \[K\]: above the singular 138 K, at most
/// 1000 K (far above any oil).
pub const ROELANDS_REFERENCE_TEMPERATURE: RealRange = range(
    ROELANDS_TEMPERATURE_INF,
    1000.0,
    "the Roelands temperature term is singular at 138 K; 1000 K is far above any oil",
)
.above();
pub fn roelands_reference_temperature_in_range(t: f64) -> bool {
    ROELANDS_REFERENCE_TEMPERATURE.contains(t)
}
pub const ROELANDS_REFERENCE_TEMPERATURE_ALLOWED: &str = "138 K < roelandsReferenceTemperature <= 1000 K (the Roelands temperature term is singular at 138 K)";

/// eta_inf = exp(`ROELANDS_LN_ETA_INF`) \[Pa s\], written out for the
/// constant range below (a test checks it against the exponential).
pub const ROELANDS_ETA_INF: f64 = 6.314_985_533_411_063e-5;

/// Roelands reference viscosity \[Pa s\]: above eta_inf = 6.31e-5 Pa s
/// (below it the Roelands viscosity would fall with pressure), at most 1e5
/// Pa s (gear oils are below 10 Pa s at ambient pressure).
pub const ROELANDS_REFERENCE_VISCOSITY: RealRange = range(
    ROELANDS_ETA_INF,
    1.0e5,
    "below eta_inf = 6.31e-5 Pa s the Roelands viscosity would fall with pressure; gear oils are below 10 Pa s at ambient pressure",
)
.above();
pub fn roelands_reference_viscosity_in_range(eta: f64) -> bool {
    ROELANDS_REFERENCE_VISCOSITY.contains(eta)
}
pub const ROELANDS_REFERENCE_VISCOSITY_ALLOWED: &str = "6.31e-5 Pa s < roelandsReferenceViscosity <= 1e5 Pa s (below eta_inf = 6.31e-5 Pa s the Roelands viscosity would fall with pressure)";

/// The pressure-viscosity law and its constants (docs/fmu.md "Lubricant models").
/// The two-slope law takes its constants from the ATF table and
/// `LubricantOverrides`; so does Barus for eta0 (and for alpha when
/// `barus_alpha` is unset).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ViscosityParams {
    pub model: ViscosityModel,
    /// Barus alpha \[1/Pa\]; `None` = alpha1 (the override, else the ATF
    /// table at the oil temperature).
    pub barus_alpha: Option<f64>,
    /// Roelands pressure-viscosity index Z \[-\].
    pub roelands_z: f64,
    /// Roelands temperature-viscosity index S0 \[-\].
    pub roelands_s0: f64,
    /// Temperature \[K\] at which the Roelands fluid has `roelands_reference_viscosity`.
    pub roelands_reference_temperature: f64,
    /// Ambient viscosity \[Pa s\] of the Roelands fluid at its reference temperature.
    pub roelands_reference_viscosity: f64,
    /// Path of the measured table (CSV; `lubricant::table`), used by `ViscosityModel::Table`.
    pub table_path: String,
    /// The table's data, read from `table_path` once per initialization
    /// (`lubricant::table::load`) and kept in the FMU state, so a restore
    /// never reads the file (`model::table_data`); `None` until read.
    #[serde(default)]
    pub table: Option<Arc<TableData>>,
}

impl ViscosityParams {
    /// Sets the table path (FMU `viscosityTable`); the data read from the
    /// previous path are dropped.
    pub fn set_table_path(&mut self, path: &str) {
        self.table_path = path.to_string();
        self.table = None;
    }
}

impl Default for ViscosityParams {
    fn default() -> Self {
        ViscosityParams {
            model: ViscosityModel::TwoSlope,
            barus_alpha: None,
            roelands_z: DEFAULT_ROELANDS_Z,
            roelands_s0: DEFAULT_ROELANDS_S0,
            roelands_reference_temperature: DEFAULT_ROELANDS_REFERENCE_TEMPERATURE,
            roelands_reference_viscosity: DEFAULT_ROELANDS_REFERENCE_VISCOSITY,
            table_path: String::new(),
            table: None,
        }
    }
}

/// Form of the Eyring effective viscosity (docs/model.md sec. 2).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum EyringForm {
    /// 0: eta* = eta / cosh(tau_m / tau0) (tangent; default).
    Cosh,
    /// 1: eta_s = tau_m h / |u1 - u2| (secant).
    Secant,
}

impl EyringForm {
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            0 => Some(Self::Cosh),
            1 => Some(Self::Secant),
            _ => None,
        }
    }
    pub fn code(self) -> i32 {
        match self {
            Self::Cosh => 0,
            Self::Secant => 1,
        }
    }
}

/// The law of the Eyring reference stress tau0 (FMU `eyringStressLaw`;
/// `lubricant` module docs).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum EyringStressLaw {
    /// 0: the constant `tau0` (LK2011's fluid model, the default).
    #[default]
    Constant,
    /// 1: the pressure-dependent law of Li and Kahraman, Tribol. Trans.
    /// 53:554-563 (2010): tau0(p) = tau0a + (tau_e/2)(1 + tanh(Theta
    /// (2p/(ps + pe) - 1))), tau_e = tau0a + kappa (pe - ps), Theta =
    /// kappa (pe - ps)/tau_e.
    PressureDependent,
}

impl EyringStressLaw {
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            0 => Some(Self::Constant),
            1 => Some(Self::PressureDependent),
            _ => None,
        }
    }
    pub fn code(self) -> i32 {
        match self {
            Self::Constant => 0,
            Self::PressureDependent => 1,
        }
    }
}

/// tau0a of the pressure-dependent Eyring law \[Pa\]: 5 MPa, Li and
/// Kahraman 2010 for their 75W90 gear oil (the values of this law are
/// quoted from the issue that asked for it; the paper itself was not
/// available to the project).
pub const DEFAULT_TAU0_AMBIENT: f64 = 5.0e6;
/// kappa of the pressure-dependent Eyring law [-]: 0.035 (Li and Kahraman 2010).
pub const DEFAULT_TAU0_PRESSURE_SLOPE: f64 = 0.035;
/// ps of the pressure-dependent Eyring law \[Pa\]: 0.5 GPa (Li and Kahraman 2010).
pub const DEFAULT_TAU0_PRESSURE_START: f64 = 0.5e9;
/// pe of the pressure-dependent Eyring law \[Pa\]: 3.5 GPa (Li and Kahraman 2010).
pub const DEFAULT_TAU0_PRESSURE_END: f64 = 3.5e9;

/// The Eyring reference stress law and the constants of its
/// pressure-dependent form (FMU `eyringStressLaw`, `tau0Ambient`,
/// `tau0PressureSlope`, `tau0PressureStart`, `tau0PressureEnd`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct EyringStressParams {
    pub law: EyringStressLaw,
    /// tau0a \[Pa\], > 0.
    pub ambient: f64,
    /// kappa [-], >= 0.
    pub pressure_slope: f64,
    /// ps \[Pa\], >= 0.
    pub pressure_start: f64,
    /// pe \[Pa\], > ps.
    pub pressure_end: f64,
}

impl Default for EyringStressParams {
    fn default() -> Self {
        EyringStressParams {
            law: EyringStressLaw::Constant,
            ambient: DEFAULT_TAU0_AMBIENT,
            pressure_slope: DEFAULT_TAU0_PRESSURE_SLOPE,
            pressure_start: DEFAULT_TAU0_PRESSURE_START,
            pressure_end: DEFAULT_TAU0_PRESSURE_END,
        }
    }
}

/// Boundary friction coefficient of the asperity contacts [-]: 0.1, the
/// value of boundary-lubricated steel with additive oils commonly used in
/// gear friction models (e.g. the mixed-film formula of Matsumoto in the
/// FEUP gear code GEARpie, `mubl = 0.1`, checked in its source). A
/// parameter: measured boundary friction of the user's oil replaces it.
pub const DEFAULT_BOUNDARY_FRICTION: f64 = 0.1;

/// eta beta sigma of the Greenwood-Tripp asperity model [-]: 0.04, inside
/// the range 0.03-0.05 that Greenwood and Tripp (Proc. IMechE 185:625,
/// 1970) give for engineering surfaces (the range as quoted in the
/// mixed-lubrication literature; the paper was located but its text not
/// read), and the value public mixed-lubrication codes take for ground
/// and honed steel (docs/efficiency.md, "Asperity contact").
pub const DEFAULT_ETA_BETA_SIGMA: f64 = 0.04;

/// sigma/beta of the Greenwood-Tripp asperity model [-]: 1e-3 (composite
/// roughness over the asperity summit radius; the pair with
/// `DEFAULT_ETA_BETA_SIGMA` in the same codes; docs/efficiency.md).
pub const DEFAULT_SIGMA_OVER_BETA: f64 = 1.0e-3;

/// Surface roughness and asperity contact (docs/efficiency.md; FMU
/// `roughness1`, `roughness2`, `boundaryFriction`, `asperityEtaBetaSigma`,
/// `asperitySigmaOverBeta`). Both roughnesses 0 (the default) = smooth
/// surfaces, LK2011's model exactly.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SurfaceParams {
    /// RMS roughness Rq of the pinion and gear flanks \[m\], >= 0.
    pub roughness1: f64,
    pub roughness2: f64,
    /// Friction coefficient of the asperity contacts [-].
    pub boundary_friction: f64,
    /// eta beta sigma [-] and sigma/beta [-] of the Greenwood-Tripp model.
    pub eta_beta_sigma: f64,
    pub sigma_over_beta: f64,
}

impl Default for SurfaceParams {
    fn default() -> Self {
        SurfaceParams {
            roughness1: 0.0,
            roughness2: 0.0,
            boundary_friction: DEFAULT_BOUNDARY_FRICTION,
            eta_beta_sigma: DEFAULT_ETA_BETA_SIGMA,
            sigma_over_beta: DEFAULT_SIGMA_OVER_BETA,
        }
    }
}

impl SurfaceParams {
    /// Composite RMS roughness sigma = sqrt(Rq1^2 + Rq2^2) \[m\] (the
    /// standard deviation of the gap of two independent Gaussian surfaces).
    pub fn composite_roughness(&self) -> f64 {
        (self.roughness1 * self.roughness1 + self.roughness2 * self.roughness2).sqrt()
    }
}

/// How the pinion is driven (FMU `driveMode`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum DriveMode {
    /// 0: the pinion torque is the input T1.
    #[default]
    Torque,
    /// 1: T1 plus a spring-damper to the reference speed (`dynamics::drive`, D1).
    SpeedHeld,
}

impl DriveMode {
    /// Maps the FMU Integer to the enum; `None` for an unknown code.
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            0 => Some(Self::Torque),
            1 => Some(Self::SpeedHeld),
            _ => None,
        }
    }
    pub fn code(self) -> i32 {
        match self {
            Self::Torque => 0,
            Self::SpeedHeld => 1,
        }
    }
}

/// Default drive natural frequency f_d \[Hz\] (`dynamics::drive` module docs, "Choosing").
pub const DEFAULT_DRIVE_FREQUENCY: f64 = 20.0;

/// Default drive damping ratio zeta_d [-] (1/sqrt(2), `dynamics::drive` module docs).
pub const DEFAULT_DRIVE_DAMPING_RATIO: f64 = std::f64::consts::FRAC_1_SQRT_2;

/// The drive parameters of `ModelParameters`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DriveParameters {
    pub mode: DriveMode,
    /// f_d \[Hz\], > 0.
    pub frequency: f64,
    /// zeta_d [-], >= 0.
    pub damping_ratio: f64,
}

impl Default for DriveParameters {
    fn default() -> Self {
        DriveParameters {
            mode: DriveMode::Torque,
            frequency: DEFAULT_DRIVE_FREQUENCY,
            damping_ratio: DEFAULT_DRIVE_DAMPING_RATIO,
        }
    }
}

/// How the gear is loaded (FMU `loadMode`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum LoadMode {
    /// 0: the gear torque is the input T2.
    #[default]
    Torque,
    /// 1: the gear drives a flange through a torsional shaft (spring k_s,
    /// damper c_s) whose far end is the flange of the next FMU, given by
    /// the inputs flangeAngle and flangeSpeed (`dynamics::flange`).
    Shaft,
}

impl LoadMode {
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            0 => Some(Self::Torque),
            1 => Some(Self::Shaft),
            _ => None,
        }
    }
    pub fn code(self) -> i32 {
        match self {
            Self::Torque => 0,
            Self::Shaft => 1,
        }
    }
}

/// Default shaft stiffness k_s [N m/rad]: a solid steel shaft of 30 mm
/// diameter and 200 mm length, k = G pi d^4 / (32 L) with G = 80 GPa:
/// 3.18e4 N m/rad (`dynamics::flange` docs on choosing it).
pub const DEFAULT_SHAFT_STIFFNESS: f64 =
    80.0e9 * std::f64::consts::PI * 0.030 * 0.030 * 0.030 * 0.030 / (32.0 * 0.200);

/// Default shaft damping c_s [N m s/rad]: 2 zeta sqrt(k_s J) with zeta =
/// 0.05 (structural damping of a steel shaft with its couplings, the value
/// used for the mesh in the classical model) and J = 5e-3 kg m^2, the
/// 30-tooth pinion of the two-stage example with its gear reflected
/// (`dynamics::flange`).
pub const DEFAULT_SHAFT_DAMPING: f64 = 1.26;

/// The load parameters of `ModelParameters`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LoadParameters {
    pub mode: LoadMode,
    /// k_s [N m/rad], > 0.
    pub shaft_stiffness: f64,
    /// c_s [N m s/rad], >= 0.
    pub shaft_damping: f64,
}

impl Default for LoadParameters {
    fn default() -> Self {
        LoadParameters {
            mode: LoadMode::Torque,
            shaft_stiffness: DEFAULT_SHAFT_STIFFNESS,
            shaft_damping: DEFAULT_SHAFT_DAMPING,
        }
    }
}

/// Which pair loads the EHL damping is looked up at (FMU `dampingLoad`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum DampingLoad {
    /// 0: the quasi-static pair loads at the current torque T1 (LK2011).
    #[default]
    QuasiStatic,
    /// 1: each pair's share of the instantaneous dynamic mesh force
    /// (`dynamics` module docs, "Dynamic load").
    Dynamic,
}

impl DampingLoad {
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            0 => Some(Self::QuasiStatic),
            1 => Some(Self::Dynamic),
            _ => None,
        }
    }
    pub fn code(self) -> i32 {
        match self {
            Self::QuasiStatic => 0,
            Self::Dynamic => 1,
        }
    }
}

/// The declared operating range of the EHL map (FMU `speedMin` ..
/// `oilTemperatureMax`; `mesh::operating_map`), SI units. A bound left at
/// 0 (the start value) is derived from the start point
/// (`mesh::pipeline::map_range`: 0.25-2 x nominalSpeed, 0.15-1.5 x abs(T1),
/// oilTemperature -/+ 25 K within the lubricant data; for the example pair
/// 500-4000 rpm, 45-450 N m, 25-75 degC); a value > 0 is used as set.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MapParameters {
    /// Pinion speed range \[rad/s\].
    pub speed_min: f64,
    pub speed_max: f64,
    /// Pinion torque range, abs(T1) \[N m\].
    pub torque_min: f64,
    pub torque_max: f64,
    /// Oil temperature range \[K\].
    pub oil_temperature_min: f64,
    pub oil_temperature_max: f64,
}

impl Default for MapParameters {
    fn default() -> Self {
        MapParameters {
            speed_min: 0.0,
            speed_max: 0.0,
            torque_min: 0.0,
            torque_max: 0.0,
            oil_temperature_min: 0.0,
            oil_temperature_max: 0.0,
        }
    }
}

/// Every physics parameter of one gear-pair instance, SI units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModelParameters {
    // --- gear geometry (docs/model.md sec. 4, 7) ---
    pub z1: i32,
    pub z2: i32,
    /// Normal module \[m\].
    pub module: f64,
    /// Standard (generating) pressure angle \[rad\].
    pub pressure_angle: f64,
    pub face_width: f64,
    /// Operating centre distance \[m\].
    pub center_distance: f64,
    pub outside_diameter1: f64,
    pub outside_diameter2: f64,
    pub root_diameter1: f64,
    pub root_diameter2: f64,
    /// Circular tooth thickness at the standard pitch circle \[m\].
    pub tooth_thickness1: f64,
    pub tooth_thickness2: f64,
    /// Bore diameter of each gear body \[m\] (fillet foundation, inertia).
    pub bore_diameter1: f64,
    pub bore_diameter2: f64,
    /// Tip radius of the generating rack (the cutting tool) of each gear \[m\];
    /// it shapes the trochoid fillet and decides where the usable involute
    /// ends. 0 = the ISO 53 profile A tool, 0.38 m, reduced to a full-round
    /// tip (the largest radius that fits the tooth space) where 0.38 m does
    /// not fit (gear::geometry G8, gear::tooth_form).
    #[serde(default)]
    pub tool_tip_radius1: f64,
    #[serde(default)]
    pub tool_tip_radius2: f64,
    /// Boundary condition at the bore for the body term of the tooth
    /// compliance (refined PEM only).
    #[serde(default = "default_bore_condition")]
    pub bore_condition: BoreCondition,
    /// Profile shift coefficients x1, x2 [-] (ISO 21771; + = away from the
    /// gear centre). With the basic rack they give the diameters, tooth
    /// thicknesses and centre distance that are 0 (= derived) above
    /// (`gear::basic_rack`).
    #[serde(default)]
    pub profile_shift1: f64,
    #[serde(default)]
    pub profile_shift2: f64,
    /// Addendum coefficient h_aP* of the basic rack [-] (tip diameter
    /// d_a = d + 2 m (h_aP* + x) + 2 k m).
    #[serde(default = "default_addendum_coefficient")]
    pub addendum_coefficient: f64,
    /// Dedendum coefficient h_fP* of the basic rack [-] (root diameter
    /// d_f = d - 2 m (h_fP* - x)); [`DEFAULT_DEDENDUM_COEFFICIENT`] says
    /// why the start value is not ISO 53's 1.25.
    #[serde(default = "default_dedendum_coefficient")]
    pub dedendum_coefficient: f64,
    /// Tooth thickness allowance of each gear: the thinning of the tooth at
    /// the reference circle that gives the backlash \[m\]; 0 = the default
    /// [`DEFAULT_ALLOWANCE_COEFFICIENT`] x module, as the other derived
    /// dimensions (a host that writes every start value back keeps the
    /// default; zero backlash is a negligible value such as 1e-9 m;
    /// `tooth_thickness_allowances` gives the values in use).
    #[serde(default)]
    pub tooth_thickness_allowance1: f64,
    #[serde(default)]
    pub tooth_thickness_allowance2: f64,
    // --- material ---
    pub youngs_modulus: f64,
    pub poisson_ratio: f64,
    // --- inertias [kg m^2] ---
    /// Polar inertias of pinion and gear [kg m^2]; 0 (the default) = derived
    /// from the geometry, the steel disk of `steel_disk_inertia` between the
    /// bore and the standard pitch circle m z (`inertias` gives the values in
    /// use): a fixed default would give every pair the LK2011
    /// example's 7.66e-3 kg m^2.
    pub j1: f64,
    pub j2: f64,
    // --- tooth stiffness and micro-geometry (docs/model.md sec. 5) ---
    pub stiffness_model: StiffnessModel,
    pub tip_relief1: Relief,
    pub tip_relief2: Relief,
    pub root_relief1: Relief,
    pub root_relief2: Relief,
    /// Amplitude of a sinusoidal per-tooth pitch error (adjacent pitch
    /// deviation), pinion and gear \[m\]; 0 = none.
    pub pitch_error1: f64,
    pub pitch_error2: f64,
    /// Profile slope deviation f_H,alpha of pinion and gear (ISO 1328-1),
    /// the same on every tooth: the flank deviates from the involute
    /// linearly in its roll angle over the active profile, by +f/2 at the
    /// tip and -f/2 at the lowest active point (+ = more material at the
    /// tip; gear::modifications M5) \[m\]; 0 = none.
    pub profile_slope_error1: f64,
    pub profile_slope_error2: f64,
    // --- lubricant (docs/model.md sec. 2, 7) ---
    /// Oil temperature \[K\]; selects / interpolates the ATF table.
    pub oil_temperature: f64,
    pub lubricant_overrides: LubricantOverrides,
    /// The pressure-viscosity law (two-slope eq. 5 by default).
    pub viscosity: ViscosityParams,
    /// Eyring reference stress tau0 \[Pa\] (the constant law).
    pub tau0: f64,
    pub eyring_form: EyringForm,
    /// The Eyring reference stress law (constant `tau0` by default).
    #[serde(default)]
    pub eyring_stress: EyringStressParams,
    /// Flank roughness and asperity contact (smooth by default).
    #[serde(default)]
    pub surface: SurfaceParams,
    // --- operating point ---
    /// Pinion speed for the kinematic surface velocities and the initial
    /// rigid-body speed \[rad/s\].
    pub nominal_speed: f64,
    /// Pinion torque at which the load distribution and EHL tables are built
    /// \[N m\] (the start value of the input T1).
    pub nominal_torque: f64,
    // --- damping ---
    pub damping_model: DampingModel,
    /// Damping ratio for `DampingModel::ConstantZeta` [-].
    pub zeta_constant: f64,
    /// Damping ratio on the LOA added to the EHL damping models (bearings,
    /// structure), c = 2 zeta sqrt(k_m m_e) at the start values [-]; 0 = the
    /// film alone. Not added to `DampingModel::ConstantZeta`, whose
    /// zetaConstant is the whole mesh damping.
    #[serde(default)]
    pub zeta_additional: f64,
    /// The pair loads the EHL damping is looked up at.
    #[serde(default)]
    pub damping_load: DampingLoad,
    /// The operating range of the EHL map.
    #[serde(default)]
    pub map: MapParameters,
    // --- numerics ---
    /// Number of EHL grid nodes per contact.
    pub ehl_nodes: usize,
    /// Samples of the mesh-cycle tables over one base pitch.
    pub mesh_samples: usize,
    /// Largest internal integrator step as a fraction of the mesh period.
    pub max_step_mesh_fraction: f64,
    // --- drive (`dynamics::drive` module docs) ---
    /// How the pinion is driven: torque T1, or held near the reference speed.
    #[serde(default)]
    pub drive: DriveParameters,
    // --- load (`dynamics::flange` module docs) ---
    /// How the gear is loaded: torque T2, or a shaft to the next flange.
    #[serde(default)]
    pub load: LoadParameters,
}

fn default_bore_condition() -> BoreCondition {
    BoreCondition::Fixed
}

fn default_addendum_coefficient() -> f64 {
    DEFAULT_ADDENDUM_COEFFICIENT
}

fn default_dedendum_coefficient() -> f64 {
    DEFAULT_DEDENDUM_COEFFICIENT
}

/// Module \[m\], tooth count, reference-circle tooth thickness \[m\], tip,
/// root diameters and centre distance \[m\] of the LK2011 example pair
/// (docs/model.md sec. 7), from which the basic rack's defaults below are
/// derived.
pub mod example_pair {
    pub const MODULE: f64 = 3.0e-3;
    pub const TEETH: i32 = 50;
    pub const TOOTH_THICKNESS: f64 = 4.64e-3;
    pub const TIP_DIAMETER: f64 = 156.0e-3;
    pub const ROOT_DIAMETER: f64 = 140.0e-3;
    pub const REFERENCE_DIAMETER: f64 = 150.0e-3;
}

/// Addendum coefficient h_aP* of the default basic rack: 1, ISO 53:1998
/// (all four profiles A-D), and the LK2011 example's
/// (d_a - d)/(2 m) = (156 - 150)/(2 x 3) = 1.
pub const DEFAULT_ADDENDUM_COEFFICIENT: f64 = 1.0;

/// Dedendum coefficient h_fP* of the default basic rack: the LK2011
/// example's (d - d_f)/(2 m) = (150 - 140)/(2 x 3) = 1.667, evaluated in
/// floating point from those data so that the derived root diameter of the
/// example is its 140 mm to the last bit (every result of the example
/// stands). ISO 53:1998 profiles A, B and C have 1.25, profile D 1.4; no
/// standard rack has 1.667 (a deep pre-grinding or full-round hob). A
/// gear engineer's own pair should set `dedendumCoefficient` to the tool's
/// value (1.25 for ISO 53 A); the FMU's log says which rack is in use and
/// warns when a pair other than the example keeps this start value
/// (docs/fmu.md, "A user's own pair").
pub const DEFAULT_DEDENDUM_COEFFICIENT: f64 =
    (example_pair::REFERENCE_DIAMETER - example_pair::ROOT_DIAMETER) / (2.0 * example_pair::MODULE);

/// Default tooth thickness allowance as a multiple of the module [-]: the
/// LK2011 example's (pi m / 2 - s) / m = (4.712 - 4.64) / 3 = 0.02413
/// (each tooth 72 um thinner than the zero-backlash tooth), evaluated from
/// those data so that the example's derived thickness is its 4.64 mm to the
/// last bit. It gives a normal backlash 2 x 0.02413 m cos(alpha) = 0.0454 m
/// (136 um for the example), and scales with the module, so a pair of
/// another size keeps the same relative backlash (the FMU's earlier fixed
/// 4.64 mm gave a 4 mm module pair 3.1 mm of backlash).
pub const DEFAULT_ALLOWANCE_COEFFICIENT: f64 = (example_pair::MODULE * std::f64::consts::PI / 2.0
    - example_pair::TOOTH_THICKNESS)
    / example_pair::MODULE;

/// Polar moment of inertia of a steel disk \[kg m^2\]:
/// J = rho pi b (r_o^4 - r_i^4) / 2, the annulus between the bore and the
/// pitch circle (the teeth and the rim below the pitch circle roughly
/// balance; an assumption stated in docs/physics.md).
pub fn steel_disk_inertia(outer_diameter: f64, bore_diameter: f64, width: f64) -> f64 {
    let ro = outer_diameter / 2.0;
    let ri = bore_diameter / 2.0;
    STEEL_DENSITY * std::f64::consts::PI * width * (ro.powi(4) - ri.powi(4)) / 2.0
}

impl Default for ModelParameters {
    /// The LK2011 example pair (docs/model.md sec. 7) at the baseline operating
    /// point (300 N m, 2000 rpm, 50 degC).
    fn default() -> Self {
        let module = example_pair::MODULE;
        let z = example_pair::TEETH;
        let face_width = 20.0e-3;
        ModelParameters {
            z1: z,
            z2: z,
            module,
            pressure_angle: 20.0_f64.to_radians(),
            face_width,
            // 0 = derived from z, m, alpha, the profile shifts and the basic
            // rack (`gear::basic_rack`): 150, 156, 140 and 4.64 mm for the
            // example, bit for bit.
            center_distance: 0.0,
            outside_diameter1: 0.0,
            outside_diameter2: 0.0,
            root_diameter1: 0.0,
            root_diameter2: 0.0,
            tooth_thickness1: 0.0,
            tooth_thickness2: 0.0,
            bore_diameter1: DEFAULT_BORE_DIAMETER,
            bore_diameter2: DEFAULT_BORE_DIAMETER,
            tool_tip_radius1: 0.0,
            tool_tip_radius2: 0.0,
            bore_condition: BoreCondition::Fixed,
            profile_shift1: 0.0,
            profile_shift2: 0.0,
            addendum_coefficient: DEFAULT_ADDENDUM_COEFFICIENT,
            dedendum_coefficient: DEFAULT_DEDENDUM_COEFFICIENT,
            tooth_thickness_allowance1: 0.0,
            tooth_thickness_allowance2: 0.0,
            youngs_modulus: DEFAULT_YOUNGS_MODULUS,
            poisson_ratio: DEFAULT_POISSON_RATIO,
            j1: 0.0,
            j2: 0.0,
            stiffness_model: StiffnessModel::PotentialEnergy,
            tip_relief1: Relief::NONE,
            tip_relief2: Relief::NONE,
            root_relief1: Relief::NONE,
            root_relief2: Relief::NONE,
            pitch_error1: 0.0,
            pitch_error2: 0.0,
            profile_slope_error1: 0.0,
            profile_slope_error2: 0.0,
            oil_temperature: DEFAULT_OIL_TEMPERATURE,
            lubricant_overrides: LubricantOverrides::default(),
            viscosity: ViscosityParams::default(),
            tau0: DEFAULT_EYRING_STRESS,
            eyring_form: EyringForm::Cosh,
            eyring_stress: EyringStressParams::default(),
            surface: SurfaceParams::default(),
            nominal_speed: DEFAULT_NOMINAL_SPEED,
            nominal_torque: DEFAULT_TORQUE,
            damping_model: DampingModel::EhlFull,
            zeta_constant: 0.05,
            zeta_additional: 0.0,
            damping_load: DampingLoad::QuasiStatic,
            map: MapParameters::default(),
            ehl_nodes: DEFAULT_PASS_NODES,
            mesh_samples: 400,
            max_step_mesh_fraction: DEFAULT_MAX_STEP_MESH_FRACTION,
            drive: DriveParameters::default(),
            load: LoadParameters::default(),
        }
    }
}

impl ModelParameters {
    /// The FMU's start values: the LK2011 example at its baseline operating
    /// point (`Default`: the EHL damping of LK2011 eq. 10, dampingModel 2),
    /// with two additions for a stand-alone run that every host reproduces
    /// (docs/drivetrain.md, "The default experiment"):
    /// - `zeta_additional` = [`DEFAULT_EXPERIMENT_ZETA_ADDITIONAL`] for the
    ///   bearings and the structure. The film alone damps the mesh mode with
    ///   a cycle-mean zeta of 3.8e-4: its free vibration decays with the
    ///   time constant 1/(zeta w_n) = 0.15 s, about 240 mesh cycles, so a run
    ///   of a few dozen cycles would show the start transient beating
    ///   against the mesh harmonics, not the pair's response. With 0.02 the
    ///   time constant is 2.8 ms (5 mesh cycles), and the film's own zeta(t)
    ///   still varies over the cycle on top of it (by +8e-3 at the pitch
    ///   point);
    /// - the speed-held drive, so the run stays at 2000 rpm.
    pub fn default_experiment() -> ModelParameters {
        ModelParameters {
            damping_model: DampingModel::EhlFull,
            zeta_additional: DEFAULT_EXPERIMENT_ZETA_ADDITIONAL,
            drive: DriveParameters {
                mode: DriveMode::SpeedHeld,
                ..Default::default()
            },
            ..Default::default()
        }
    }
}

/// zetaAdditional of the default experiment: a damping ratio on the line of
/// action for everything but the film (bearings, shafts, housing). An
/// assumption, not a measurement of the example pair: below the classical
/// total of 0.05 (Kahraman and Singh, JSV 142(1), 1990), which includes
/// the film, so that the film's share stays visible; the run-up example
/// uses the same value.
pub const DEFAULT_EXPERIMENT_ZETA_ADDITIONAL: f64 = 0.02;

impl ModelParameters {
    /// The polar inertias in use (J1, J2) \[kg m^2\]: a value > 0 as set, 0 =
    /// the steel disk between the bore and the standard pitch circle m z of
    /// that gear (`steel_disk_inertia`); a negative value is passed on for
    /// the checks to reject by name.
    pub fn inertias(&self) -> (f64, f64) {
        let derived = |j: f64, z: i32, bore: f64| {
            if j == 0.0 {
                steel_disk_inertia(self.module * f64::from(z), bore, self.face_width)
            } else {
                j
            }
        };
        (
            derived(self.j1, self.z1, self.bore_diameter1),
            derived(self.j2, self.z2, self.bore_diameter2),
        )
    }
}

impl ModelParameters {
    /// The tooth thickness allowances in use (A1, A2) \[m\]: the value set,
    /// or for 0 the default [`DEFAULT_ALLOWANCE_COEFFICIENT`] x module.
    pub fn tooth_thickness_allowances(&self) -> (f64, f64) {
        let in_use = |a: f64| {
            if a == 0.0 {
                DEFAULT_ALLOWANCE_COEFFICIENT * self.module
            } else {
                a
            }
        };
        (
            in_use(self.tooth_thickness_allowance1),
            in_use(self.tooth_thickness_allowance2),
        )
    }
}

/// Default EHL grid of the tooth pass (`ehl_nodes`): 129 nodes on
/// [-2.5, 1.5] a_max. With the pass's step placement (Courant 2 after the
/// load breaks, graded to Courant 8 elsewhere, graded at the pitch point)
/// zeta's mean and harmonics are within 1% of 257 nodes at uniform
/// Courant 2 over the example's range (docs/damping.md, "Pass time").
pub const DEFAULT_PASS_NODES: usize = 129;

#[cfg(test)]
mod tests {
    use super::*;

    /// The written-out eta_inf is exp(-9.67) (to round-off, 1e-15 relative).
    #[test]
    fn roelands_eta_inf_is_the_exponential() {
        assert!((ROELANDS_ETA_INF / ROELANDS_LN_ETA_INF.exp() - 1.0).abs() < 1e-15);
    }

    /// docs/validation.md sec. 4: m_e = 0.776 kg for the example
    /// pair with a 50 mm bore; m_e = J/(2 rb^2) for identical gears.
    #[test]
    fn default_inertia_gives_documented_equivalent_mass() {
        let (j1, j2) = ModelParameters::default().inertias();
        let rb = 0.075 * 20.0_f64.to_radians().cos();
        let me = j1 * j2 / (j1 * rb * rb + j2 * rb * rb);
        assert!((me - 0.776).abs() < 0.005, "m_e = {me}");
    }
}
