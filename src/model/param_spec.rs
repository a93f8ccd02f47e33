//! THE parameter specification: one row per model parameter, read by the
//! FMI variable table (`fmi2::variables`: names, units, descriptions, start
//! values, setters) and by the parameter checks here
//! ([`ModelParameters::check_finite`], [`ModelParameters::check_ranges`]).
//!
//! A row holds the FMU name (docs/fmu.md; names are a contract: add, never
//! rename), the description, the SI unit and display unit, the Integer
//! bounds of enumeration codes, and the accessors into [`ModelParameters`]:
//! `get` reads the value in use, `set` stores a value after checking it
//! against the parameter's own range ([`RealRange`]: a range that holds
//! whatever the other parameters are; combinations are checked at
//! initialization by the layer they belong to).
//!
//! Derived rules, each written once:
//! - a parameter's start value is `get` of `ModelParameters::default()`
//!   (the LK2011 example pair, docs/model.md sec. 7);
//! - the lubricant values: the user's override, else the ATF table at
//!   oilTemperature (`ModelParameters::lubricant_in_use`, `model::atf`);
//! - the input start values T1 = the nominal torque, T2 = T1 z2/z1
//!   ([`start_inputs`]).
//!
//! **Adding a parameter**: a field in `ModelParameters` with its default,
//! and one row in [`PARAMETERS`] (at the end: the row order is the value
//! reference order of the FMU, and a new row changes the GUID). The FMI
//! table, modelDescription.xml, the table of docs/parameters.md, fmi2GetReal/SetReal and
//! the finiteness and range checks follow from the row.

use super::io::Inputs;
use super::params::{
    BARUS_ALPHA_ALLOWED, BoreCondition, DampingLoad, DampingModel, DriveMode, EyringForm, LoadMode,
    ModelParameters, ParamError, ROELANDS_REFERENCE_TEMPERATURE_ALLOWED,
    ROELANDS_REFERENCE_VISCOSITY_ALLOWED, ROELANDS_S0_ALLOWED, ROELANDS_Z_ALLOWED, ReliefShape,
    StiffnessModel, ViscosityModel, barus_alpha_in_range, roelands_reference_temperature_in_range,
    roelands_reference_viscosity_in_range, roelands_s0_in_range, roelands_z_in_range,
};

/// The range of a Real parameter on its own, checked when it is set. The
/// bounds are often exclusive (> 0, < 0.5), which FMI 2.0 min/max
/// (inclusive) cannot express, so modelDescription.xml carries none: the
/// code is the check.
#[derive(Clone, Copy)]
pub struct RealRange {
    /// Human-readable range for the error message.
    pub allowed: &'static str,
    pub contains: fn(f64) -> bool,
}

impl RealRange {
    /// `Ok(v)` inside the range, else the range's text for the message.
    pub fn check(self, v: f64) -> Result<f64, &'static str> {
        if (self.contains)(v) {
            Ok(v)
        } else {
            Err(self.allowed)
        }
    }
}

/// No range of its own (NaN and infinities are rejected for every Real
/// before a setter is called; combinations are checked at initialization).
pub const ANY: RealRange = RealRange {
    allowed: "any finite number",
    contains: |_| true,
};

/// Dimensions, inertias, moduli, lubricant constants, the absolute oil
/// temperature: strictly positive by definition.
pub const POSITIVE: RealRange = RealRange {
    allowed: "> 0",
    contains: |x| x > 0.0,
};

/// A damping ratio: >= 0 (a negative one would feed energy into the mesh).
pub const NON_NEGATIVE: RealRange = RealRange {
    allowed: ">= 0",
    contains: |x| x >= 0.0,
};

/// The integrator's largest step as a fraction of the mesh period: in
/// (0, 1] (a step longer than the period would skip a mesh cycle's
/// stiffness and damping variation).
pub const STEP_FRACTION: RealRange = RealRange {
    allowed: "0 < fraction <= 1",
    contains: |x| x > 0.0 && x <= 1.0,
};

/// The bounds of the EHL operating map: > 0 as set, or 0 = derived from
/// the start point (`mesh::pipeline::map_range`, docs/fmu.md).
pub const MAP_BOUND: RealRange = RealRange {
    allowed: ">= 0 (0 = derived from the start point)",
    contains: |x| x >= 0.0,
};

/// J1, J2: > 0 as set, or 0 = derived from the geometry
/// (`ModelParameters::inertias`).
pub const INERTIA: RealRange = RealRange {
    allowed: ">= 0 (0 = derived from the geometry)",
    contains: |x| x >= 0.0,
};

/// Poisson's ratio of an isotropic material whose Young's modulus is > 0:
/// nu in (-1, 0.5) by thermodynamic stability (bulk and shear moduli > 0);
/// the model takes [0, 0.5), as gear steels (0.3) and every common
/// engineering metal have nu > 0.
pub const POISSON: RealRange = RealRange {
    allowed: "[0, 0.5)",
    contains: |x| (0.0..0.5).contains(&x),
};

/// The constants of the viscosity laws (`params`, where the lubricant
/// checks them too).
pub const BARUS_ALPHA: RealRange = RealRange {
    allowed: BARUS_ALPHA_ALLOWED,
    contains: barus_alpha_in_range,
};
pub const ROELANDS_Z: RealRange = RealRange {
    allowed: ROELANDS_Z_ALLOWED,
    contains: roelands_z_in_range,
};
pub const ROELANDS_S0: RealRange = RealRange {
    allowed: ROELANDS_S0_ALLOWED,
    contains: roelands_s0_in_range,
};
pub const ROELANDS_REFERENCE_TEMPERATURE: RealRange = RealRange {
    allowed: ROELANDS_REFERENCE_TEMPERATURE_ALLOWED,
    contains: roelands_reference_temperature_in_range,
};
pub const ROELANDS_REFERENCE_VISCOSITY: RealRange = RealRange {
    allowed: ROELANDS_REFERENCE_VISCOSITY_ALLOWED,
    contains: roelands_reference_viscosity_in_range,
};

// --- Geometry: plausible SI ranges (a value outside is refused with the
// unit hint of `si_unit_hint`: a module of 4 is 4 m, not 4 mm) ---

/// Module: 0.01 mm to 100 mm. Fine-pitch and micro gears go down to about
/// 0.05 mm (ISO 54 lists 0.05-50 mm for general engineering); the largest
/// mill and kiln girth gears run at 40-50 mm; a factor of 2-5 beyond either
/// end is left for unusual pairs.
pub const MODULE: RealRange = RealRange {
    allowed: "> 0 and within 1e-5..0.1 m (0.01-100 mm)",
    contains: |x| (1.0e-5..=0.1).contains(&x),
};

/// Face width: > 0, at most 2 m (the widest gear faces, mill and marine
/// drives, are about 1.5 m).
pub const FACE_WIDTH: RealRange = RealRange {
    allowed: "> 0 and <= 2 m",
    contains: |x| x > 0.0 && x <= 2.0,
};

/// A diameter or centre distance that may be derived: 0 = derived from the
/// profile shifts and the basic rack (`gear::basic_rack`), else > 0 and at
/// most 20 m (the largest girth gears are about 15 m across).
pub const DERIVED_LENGTH: RealRange = RealRange {
    allowed: "0 (derived) or > 0 and <= 20 m",
    contains: |x| (0.0..=20.0).contains(&x),
};

/// A tooth thickness at the reference circle: 0 = derived, else > 0 and at
/// most 0.2 m (pi/2 x the largest module, 0.157 m, plus the largest shift).
pub const DERIVED_THICKNESS: RealRange = RealRange {
    allowed: "0 (derived) or > 0 and <= 0.2 m",
    contains: |x| (0.0..=0.2).contains(&x),
};

/// The standard pressure angle: (0, pi/2) rad (the involute exists for
/// these; common values are 14.5-30 deg).
pub const PRESSURE_ANGLE: RealRange = RealRange {
    allowed: "0 < pressureAngle < pi/2 rad",
    contains: |x| x > 0.0 && x < std::f64::consts::FRAC_PI_2,
};

/// A profile shift coefficient: [-3, 3]. Gears are cut with -1 to +1.5 or
/// so; beyond +-3 the shift exceeds the whole tooth depth (2.25 m) by a
/// factor of more than 1.3 and no cutting practice knows it.
pub const PROFILE_SHIFT: RealRange = RealRange {
    allowed: "-3 <= x <= 3",
    contains: |x| (-3.0..=3.0).contains(&x),
};

/// A basic rack addendum or dedendum coefficient: (0, 3]. Stub teeth have
/// h_aP* = 0.8, high-contact-ratio teeth up to about 1.4, rack dedenda
/// 1.1-1.7 (ISO 53: 1.25 and 1.4).
pub const RACK_COEFFICIENT: RealRange = RealRange {
    allowed: "> 0 and <= 3",
    contains: |x| x > 0.0 && x <= 3.0,
};

/// A tooth thickness allowance: 0 = the default (0.0241 x module), else
/// between -0.01 m and 0.01 m (negative: a thicker tooth, for a given
/// centre distance larger than the tight-mesh one; DIN 3967 allowances are
/// 0.01-1 mm).
pub const ALLOWANCE: RealRange = RealRange {
    allowed: "0 (the default, 0.0241 x module) or -0.01 m <= A <= 0.01 m",
    contains: |x| (-0.01..=0.01).contains(&x),
};

/// A unit a value may be typed in: (factor to SI, offset to SI, name);
/// SI = value x factor + offset.
pub type TypedUnit = (f64, f64, &'static str);

/// Units a value meant in SI is commonly typed in instead, per SI unit of
/// the variable table: (factor to SI, offset to SI, name). A value outside
/// its parameter's range that is inside it once converted gets the hint
/// "SI units are expected: did you mean ...?" (`si_unit_hint`). Extend it
/// with the units of new variables.
pub const TYPED_UNITS: &[(&str, &[TypedUnit])] = &[
    ("m", &[(1.0e-3, 0.0, "mm"), (1.0e-6, 0.0, "um")]),
    ("rad", &[(std::f64::consts::PI / 180.0, 0.0, "deg")]),
    ("rad/s", &[(std::f64::consts::PI / 30.0, 0.0, "rpm")]),
    ("K", &[(1.0, 273.15, "degC")]),
    ("Pa", &[(1.0e6, 0.0, "MPa"), (1.0e9, 0.0, "GPa")]),
    ("1/Pa", &[(1.0e-9, 0.0, "1/GPa")]),
    ("Pa.s", &[(1.0e-3, 0.0, "mPa.s")]),
];

/// `x` to 6 significant digits, printed shortest (0.004, 0.349066).
fn six_digits(x: f64) -> String {
    format!("{x:.5e}")
        .parse::<f64>()
        .map_or_else(|_| x.to_string(), |v| v.to_string())
}

/// The hint for a value `value` of a variable with SI unit `unit` that its
/// range refused: the first typed unit of `TYPED_UNITS` whose conversion of
/// `value` the range `accepts`, as "SI units are expected: did you mean
/// 0.004 m = 4 mm?"; `None` when no conversion is accepted (then the value
/// is wrong in any unit). THE one place of the unit hint: the FMI layer,
/// the geometry checks and the command line use it.
pub fn si_unit_hint(
    unit: Option<&str>,
    value: f64,
    accepts: impl Fn(f64) -> bool,
) -> Option<String> {
    let unit = unit?;
    let (_, typed) = TYPED_UNITS.iter().find(|(u, _)| *u == unit)?;
    typed.iter().find_map(|&(factor, offset, name)| {
        let si = value * factor + offset;
        accepts(si).then(|| {
            format!(
                "SI units are expected: did you mean {} {unit} = {} {name}?",
                six_digits(si),
                six_digits(value)
            )
        })
    })
}

impl ParamSpec {
    /// The unit hint (`si_unit_hint`) for `value` of this Real parameter in
    /// the parameter set `params`: a conversion its setter accepts.
    pub fn unit_hint(&self, params: &ModelParameters, value: f64) -> Option<String> {
        let ParamAccess::Real { set, .. } = self.access else {
            return None;
        };
        si_unit_hint(self.unit, value, |v| set(&mut params.clone(), v).is_ok())
    }
}

/// How a row reads and writes `ModelParameters`. `set` rejects a value
/// outside the parameter's own range (Real) or allowed codes (Integer) with
/// the message `<allowed>` and stores nothing.
#[derive(Clone, Copy)]
pub enum ParamAccess {
    Real {
        get: fn(&ModelParameters) -> f64,
        set: fn(&mut ModelParameters, f64) -> Result<(), &'static str>,
    },
    Integer {
        get: fn(&ModelParameters) -> i32,
        set: fn(&mut ModelParameters, i32) -> Result<(), &'static str>,
    },
    /// A String parameter (a file path).
    String {
        get: fn(&ModelParameters) -> &str,
        set: fn(&mut ModelParameters, &str) -> Result<(), &'static str>,
    },
}

/// One model parameter.
pub struct ParamSpec {
    /// FMU variable name (docs/fmu.md).
    pub name: &'static str,
    pub description: &'static str,
    /// SI unit; `None` for dimensionless.
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    /// Smallest / largest allowed Integer (enumeration codes).
    pub min: Option<i32>,
    pub max: Option<i32>,
    pub access: ParamAccess,
}

/// The start values of the inputs: T1 = the nominal torque (the baseline
/// 300 N m, docs/model.md sec. 7), T2 = T1 z2 / z1 so the torques balance
/// and the pair runs at nominalSpeed on average (moment balance of the
/// rigid pair: T1 / r_b1 = T2 / r_b2, r_b2 / r_b1 = z2 / z1).
/// The drive's reference speed starts at nominalSpeed, the flange inputs
/// at rest (angle 0, speed Omega1 z1/z2 of the gear, so a shaft starts
/// untwisted beyond psi_0).
pub fn start_inputs(p: &ModelParameters) -> Inputs {
    Inputs {
        t1: p.nominal_torque,
        t2: balancing_t2(p, p.nominal_torque),
        reference_speed: p.nominal_speed,
        flange_angle: 0.0,
        flange_speed: p.nominal_speed * f64::from(p.z1) / f64::from(p.z2),
        oil_temperature: p.oil_temperature,
    }
}

/// The gear torque that balances the pinion torque `t1` \[N m\]: T2 = T1
/// z2 / z1 (moment balance of the rigid pair, as `start_inputs`). The FMU's
/// T2 follows it until the host sets T2 (`fmi2::instance`). For z1 <= 0,
/// which the geometry rejects by name, T1 itself (finite, so the error is
/// the geometry's).
pub fn balancing_t2(p: &ModelParameters, t1: f64) -> f64 {
    if p.z1 > 0 {
        t1 * f64::from(p.z2) / f64::from(p.z1)
    } else {
        t1
    }
}

macro_rules! param_real {
    ($name:literal, $($field:ident).+, $unit:expr, $display:expr, $desc:literal) => {
        param_real!($name, $($field).+, $unit, $display, $desc, ANY)
    };
    ($name:literal, $($field:ident).+, $unit:expr, $display:expr, $desc:literal, $range:expr) => {
        ParamSpec {
            name: $name,
            description: $desc,
            unit: $unit,
            display_unit: $display,
            min: None,
            max: None,
            access: ParamAccess::Real {
                get: |p| p.$($field).+,
                set: |p, v| {
                    p.$($field).+ = $range.check(v)?;
                    Ok(())
                },
            },
        }
    };
}

/// A lubricant constant: reads the value in use (the override, else the
/// ATF table at oilTemperature, `ModelParameters::lubricant_in_use`);
/// setting it stores an override. Every lubricant constant is > 0
/// (viscosity, density, pressure-viscosity coefficients, pressures).
macro_rules! lubricant {
    ($name:literal, $field:ident, $unit:expr, $display:expr, $desc:literal) => {
        ParamSpec {
            name: $name,
            description: $desc,
            unit: $unit,
            display_unit: $display,
            min: None,
            max: None,
            access: ParamAccess::Real {
                get: |p| p.lubricant_in_use().$field,
                set: |p, v| {
                    p.lubricant_overrides.$field = Some(POSITIVE.check(v)?);
                    Ok(())
                },
            },
        }
    };
}

macro_rules! param_code {
    ($name:literal, $($field:ident).+, $ty:ident, $min:literal, $max:literal, $allowed:literal, $desc:literal) => {
        ParamSpec {
            name: $name,
            description: $desc,
            unit: None,
            display_unit: None,
            min: Some($min),
            max: Some($max),
            access: ParamAccess::Integer {
                get: |p| p.$($field).+.code(),
                set: |p, v| match $ty::from_code(v) {
                    Some(code) => {
                        p.$($field).+ = code;
                        Ok(())
                    }
                    None => Err($allowed),
                },
            },
        }
    };
}

macro_rules! param_count {
    ($name:literal, $field:ident, $desc:literal) => {
        ParamSpec {
            name: $name,
            description: $desc,
            unit: None,
            display_unit: None,
            min: Some(1),
            max: None,
            access: ParamAccess::Integer {
                get: |p| i32::try_from(p.$field).unwrap_or(i32::MAX),
                set: |p, v| match usize::try_from(v) {
                    Ok(n) if n >= 1 => {
                        p.$field = n;
                        Ok(())
                    }
                    _ => Err("an integer >= 1"),
                },
            },
        }
    };
}

/// Unit and display-unit names of the rows (the FMI variable rows use
/// the same ones; `fmi2::variables::units` defines each).
pub mod unit {
    pub const M: Option<&str> = Some("m");
    pub const MM: Option<&str> = Some("mm");
    pub const UM: Option<&str> = Some("um");
    pub const RAD: Option<&str> = Some("rad");
    pub const DEG: Option<&str> = Some("deg");
    pub const PA: Option<&str> = Some("Pa");
    pub const MPA: Option<&str> = Some("MPa");
    pub const GPA: Option<&str> = Some("GPa");
    pub const NONE: Option<&str> = None;
}
use unit::{DEG, GPA, M, MM, MPA, NONE, PA, RAD, UM};

/// Every model parameter, in the FMU's value-reference order (after the
/// inputs). Append new rows at the end.
pub static PARAMETERS: &[ParamSpec] = &[
    ParamSpec {
        name: "z1",
        description: "Number of teeth of the pinion",
        unit: None,
        display_unit: None,
        min: None,
        max: None,
        access: ParamAccess::Integer {
            get: |p| p.z1,
            set: |p, v| {
                p.z1 = v;
                Ok(())
            },
        },
    },
    ParamSpec {
        name: "z2",
        description: "Number of teeth of the gear",
        unit: None,
        display_unit: None,
        min: None,
        max: None,
        access: ParamAccess::Integer {
            get: |p| p.z2,
            set: |p, v| {
                p.z2 = v;
                Ok(())
            },
        },
    },
    param_real!("module", module, M, MM, "Normal module", MODULE),
    param_real!(
        "pressureAngle",
        pressure_angle,
        RAD,
        DEG,
        "Standard (generating) pressure angle",
        PRESSURE_ANGLE
    ),
    param_real!("faceWidth", face_width, M, MM, "Face width", FACE_WIDTH),
    param_real!(
        "centerDistance",
        center_distance,
        M,
        MM,
        "Operating centre distance; 0 (the start value) = derived: the zero-backlash centre distance of the profile shifts, a = m (z1 + z2)/2 cos(alpha)/cos(alpha_w); set it and the backlash follows from it; the value in use is the calculated parameter centerDistanceInUse",
        DERIVED_LENGTH
    ),
    param_real!(
        "outsideDiameter1",
        outside_diameter1,
        M,
        MM,
        "Outside (tip) diameter of the pinion; 0 (the start value) = derived from the basic rack, d + 2 m (addendumCoefficient + profileShift1) with the tip shortening k m that keeps the bottom clearance; the value in use is the calculated parameter tipDiameter1",
        DERIVED_LENGTH
    ),
    param_real!(
        "outsideDiameter2",
        outside_diameter2,
        M,
        MM,
        "Outside (tip) diameter of the gear; 0 (the start value) = derived from the basic rack, d + 2 m (addendumCoefficient + profileShift2) with the tip shortening k m that keeps the bottom clearance; the value in use is the calculated parameter tipDiameter2",
        DERIVED_LENGTH
    ),
    param_real!(
        "rootDiameter1",
        root_diameter1,
        M,
        MM,
        "Root diameter of the pinion; 0 (the start value) = derived from the basic rack, d - 2 m (dedendumCoefficient - profileShift1); the value in use is the calculated parameter rootDiameterInUse1",
        DERIVED_LENGTH
    ),
    param_real!(
        "rootDiameter2",
        root_diameter2,
        M,
        MM,
        "Root diameter of the gear; 0 (the start value) = derived from the basic rack, d - 2 m (dedendumCoefficient - profileShift2); the value in use is the calculated parameter rootDiameterInUse2",
        DERIVED_LENGTH
    ),
    param_real!(
        "toothThickness1",
        tooth_thickness1,
        M,
        MM,
        "Circular tooth thickness of the pinion at the standard pitch circle; 0 (the start value) = derived, m (pi/2 + 2 profileShift1 tan(alpha)) - toothThicknessAllowance1; the value in use is the calculated parameter toothThicknessInUse1",
        DERIVED_THICKNESS
    ),
    param_real!(
        "toothThickness2",
        tooth_thickness2,
        M,
        MM,
        "Circular tooth thickness of the gear at the standard pitch circle; 0 (the start value) = derived, m (pi/2 + 2 profileShift2 tan(alpha)) - toothThicknessAllowance2; the value in use is the calculated parameter toothThicknessInUse2",
        DERIVED_THICKNESS
    ),
    param_real!(
        "boreDiameter1",
        bore_diameter1,
        M,
        MM,
        "Bore diameter of the pinion body (fillet foundation)"
    ),
    param_real!(
        "boreDiameter2",
        bore_diameter2,
        M,
        MM,
        "Bore diameter of the gear body (fillet foundation)"
    ),
    param_real!(
        "youngsModulus",
        youngs_modulus,
        PA,
        GPA,
        "Young's modulus of the gear material",
        POSITIVE
    ),
    param_real!(
        "poissonRatio",
        poisson_ratio,
        NONE,
        NONE,
        "Poisson's ratio of the gear material",
        POISSON
    ),
    param_real!(
        "J1",
        j1,
        Some("kg.m2"),
        NONE,
        "Polar moment of inertia of the pinion; 0 (the start value) = derived from the geometry: the steel disk (7850 kg/m3) from the bore to the standard pitch circle m z over the face width; the value in use is the calculated parameter inertia1",
        INERTIA
    ),
    param_real!(
        "J2",
        j2,
        Some("kg.m2"),
        NONE,
        "Polar moment of inertia of the gear; 0 (the start value) = derived from the geometry: the steel disk (7850 kg/m3) from the bore to the standard pitch circle m z over the face width; the value in use is the calculated parameter inertia2",
        INERTIA
    ),
    lubricant!(
        "eta0",
        eta0,
        Some("Pa.s"),
        NONE,
        "Ambient viscosity (default: ATF table at oilTemperature; start shows 50 degC); setting it overrides the table"
    ),
    lubricant!(
        "rho0",
        rho0,
        Some("kg/m3"),
        NONE,
        "Ambient density (default: ATF table at oilTemperature; start shows 50 degC); setting it overrides the table"
    ),
    lubricant!(
        "alpha1",
        alpha1,
        Some("1/Pa"),
        Some("1/GPa"),
        "Pressure-viscosity coefficient below pt (default: ATF table; start shows 50 degC); setting it overrides the table"
    ),
    lubricant!(
        "alpha2",
        alpha2,
        Some("1/Pa"),
        Some("1/GPa"),
        "Pressure-viscosity coefficient above pt (default: ATF table; start shows 50 degC); setting it overrides the table"
    ),
    lubricant!(
        "pa",
        pa,
        PA,
        GPA,
        "Start pa of the cubic transition of the two-slope viscosity, LK2011 eq. 5 (default: ATF table; start shows 50 degC); setting it overrides the table"
    ),
    lubricant!(
        "pb",
        pb,
        PA,
        GPA,
        "End pb of the cubic transition of the two-slope viscosity, LK2011 eq. 5 (default: ATF table; start shows 50 degC); setting it overrides the table"
    ),
    lubricant!(
        "pt",
        pt,
        PA,
        GPA,
        "Transition pressure of the viscosity law (default: ATF table; start shows 50 degC); setting it overrides the table"
    ),
    param_real!(
        "tau0",
        tau0,
        PA,
        MPA,
        "Eyring reference stress of the lubricant",
        POSITIVE
    ),
    param_real!(
        "nominalSpeed",
        nominal_speed,
        Some("rad/s"),
        Some("rpm"),
        "Pinion speed for the kinematic surface velocities and the initial rigid-body speed"
    ),
    param_code!(
        "dampingModel",
        damping_model,
        DampingModel,
        0,
        2,
        "0 (constant zeta), 1 (EHL, pitch-point radii) or 2 (EHL, full)",
        "Mesh damping: 0 constant zeta, 1 EHL with pitch-point radii (LK2011 eq. 11), 2 EHL full (LK2011 eq. 10)"
    ),
    param_real!(
        "zetaConstant",
        zeta_constant,
        NONE,
        NONE,
        "Damping ratio used when dampingModel = 0",
        NON_NEGATIVE
    ),
    param_code!(
        "stiffnessModel",
        stiffness_model,
        StiffnessModel,
        0,
        2,
        "0 (potential energy), 1 (ISO 6336) or 2 (simple potential energy)",
        "Tooth-pair stiffness: 0 potential energy method on the rack-generated tooth (beam, body, Weber contact, coupled teeth), 1 ISO 6336-1 method B, 2 the simple potential energy method (radial root flank, linear Hertz)"
    ),
    param_real!(
        "tipRelief1",
        tip_relief1.amount,
        M,
        UM,
        "Tip relief of the pinion at the tip, along the LOA (0 = none)"
    ),
    param_real!(
        "tipReliefStart1",
        tip_relief1.start_roll_angle,
        RAD,
        DEG,
        "Pinion roll angle at which the pinion tip relief starts"
    ),
    param_code!(
        "tipReliefShape1",
        tip_relief1.shape,
        ReliefShape,
        0,
        1,
        "0 (linear) or 1 (parabolic)",
        "Shape of the pinion tip relief: 0 linear, 1 parabolic"
    ),
    param_real!(
        "tipRelief2",
        tip_relief2.amount,
        M,
        UM,
        "Tip relief of the gear at the tip, along the LOA (0 = none)"
    ),
    param_real!(
        "tipReliefStart2",
        tip_relief2.start_roll_angle,
        RAD,
        DEG,
        "Gear roll angle at which the gear tip relief starts"
    ),
    param_code!(
        "tipReliefShape2",
        tip_relief2.shape,
        ReliefShape,
        0,
        1,
        "0 (linear) or 1 (parabolic)",
        "Shape of the gear tip relief: 0 linear, 1 parabolic"
    ),
    param_real!(
        "rootRelief1",
        root_relief1.amount,
        M,
        UM,
        "Root relief of the pinion at the SAP, along the LOA (0 = none)"
    ),
    param_real!(
        "rootReliefStart1",
        root_relief1.start_roll_angle,
        RAD,
        DEG,
        "Pinion roll angle at which the pinion root relief starts"
    ),
    param_code!(
        "rootReliefShape1",
        root_relief1.shape,
        ReliefShape,
        0,
        1,
        "0 (linear) or 1 (parabolic)",
        "Shape of the pinion root relief: 0 linear, 1 parabolic"
    ),
    param_real!(
        "rootRelief2",
        root_relief2.amount,
        M,
        UM,
        "Root relief of the gear at the SAP, along the LOA (0 = none)"
    ),
    param_real!(
        "rootReliefStart2",
        root_relief2.start_roll_angle,
        RAD,
        DEG,
        "Gear roll angle at which the gear root relief starts"
    ),
    param_code!(
        "rootReliefShape2",
        root_relief2.shape,
        ReliefShape,
        0,
        1,
        "0 (linear) or 1 (parabolic)",
        "Shape of the gear root relief: 0 linear, 1 parabolic"
    ),
    param_real!(
        "pitchError1",
        pitch_error1,
        M,
        UM,
        "Amplitude of a sinusoidal adjacent-pitch error of the pinion (0 = none)"
    ),
    param_real!(
        "pitchError2",
        pitch_error2,
        M,
        UM,
        "Amplitude of a sinusoidal adjacent-pitch error of the gear (0 = none)"
    ),
    param_code!(
        "eyringForm",
        eyring_form,
        EyringForm,
        0,
        1,
        "0 (cosh) or 1 (secant)",
        "Eyring effective viscosity: 0 eta/cosh(tau/tau0) (tangent), 1 secant"
    ),
    param_count!(
        "ehlNodes",
        ehl_nodes,
        "Number of EHL grid nodes per contact"
    ),
    param_count!(
        "meshSamples",
        mesh_samples,
        "Samples of the mesh-cycle tables over one base pitch"
    ),
    param_real!(
        "maxStepMeshFraction",
        max_step_mesh_fraction,
        NONE,
        NONE,
        "Largest internal integrator step as a fraction of the mesh period",
        STEP_FRACTION
    ),
    param_real!(
        "profileSlopeError1",
        profile_slope_error1,
        M,
        UM,
        "Profile slope deviation f_Halpha of every pinion tooth (ISO 1328-1): linear in the roll angle over the active profile, + = more material at the tip (0 = none; |value| <= 0.05 module)"
    ),
    param_real!(
        "profileSlopeError2",
        profile_slope_error2,
        M,
        UM,
        "Profile slope deviation f_Halpha of every gear tooth (ISO 1328-1): linear in the roll angle over the active profile, + = more material at the tip (0 = none; |value| <= 0.05 module)"
    ),
    param_code!(
        "driveMode",
        drive.mode,
        DriveMode,
        0,
        1,
        "0 (torque) or 1 (speed-held)",
        "Pinion drive: 0 the torque T1 (co-simulation: motor and load set the speeds), 1 held near referenceSpeed: T1 + a torsional spring-damper to the reference (driveFrequency, driveDampingRatio) on the pair's rigid-body speed, which the mesh force does not act on"
    ),
    param_real!(
        "driveFrequency",
        drive.frequency,
        Some("Hz"),
        NONE,
        "Natural frequency f_d of the speed-held drive with the rigid pair, k_d = J_eff (2 pi f_d)^2 with J_eff = J1 + J2 (z1/z2)^2; keep it far below the mesh frequency and the mesh natural frequency (default 20 Hz)",
        POSITIVE
    ),
    param_real!(
        "driveDampingRatio",
        drive.damping_ratio,
        NONE,
        NONE,
        "Damping ratio zeta_d of the speed-held drive with the rigid pair, c_d = 2 zeta_d J_eff 2 pi f_d (default 1/sqrt(2))",
        NON_NEGATIVE
    ),
    param_code!(
        "loadMode",
        load.mode,
        LoadMode,
        0,
        1,
        "0 (torque) or 1 (shaft)",
        "Gear load: 0 the torque T2, 1 a torsional shaft (shaftStiffness, shaftDamping) from the gear to the flange given by the inputs flangeAngle and flangeSpeed; the shaft torque is the output loadTorque; at the start the shaft carries T2"
    ),
    param_real!(
        "shaftStiffness",
        load.shaft_stiffness,
        Some("N.m/rad"),
        NONE,
        "Torsional stiffness k_s of the gear's shaft (loadMode 1); default a 30 mm x 200 mm steel shaft, G pi d^4/(32 L)",
        POSITIVE
    ),
    param_real!(
        "shaftDamping",
        load.shaft_damping,
        Some("N.m.s/rad"),
        NONE,
        "Torsional damping c_s of the gear's shaft (loadMode 1)",
        NON_NEGATIVE
    ),
    param_real!(
        "toolTipRadius1",
        tool_tip_radius1,
        M,
        MM,
        "Tip radius of the rack cutter of the pinion (trochoid fillet, form circle); 0 = 0.38 module (ISO 53 A), or the full round where that does not fit"
    ),
    param_real!(
        "toolTipRadius2",
        tool_tip_radius2,
        M,
        MM,
        "Tip radius of the rack cutter of the gear (trochoid fillet, form circle); 0 = 0.38 module (ISO 53 A), or the full round where that does not fit"
    ),
    param_code!(
        "boreCondition",
        bore_condition,
        BoreCondition,
        0,
        1,
        "0 (fixed bore) or 1 (rim reference)",
        "Body term of stiffnessModel 0: 0 bore fixed (web torsion in the mesh compliance), 1 deflection against the rim (web torsion left to the host)"
    ),
    param_code!(
        "viscosityModel",
        viscosity.model,
        ViscosityModel,
        0,
        3,
        "0 (two-slope), 1 (Barus), 2 (Roelands) or 3 (measured table)",
        "Pressure-viscosity law: 0 two-slope LK2011 eq. (5), 1 Barus, 2 Roelands with its temperature term, 3 measured table (viscosityTable)"
    ),
    ParamSpec {
        name: "viscosityTable",
        description: "Measured viscosity table for viscosityModel = 3: path of a CSV file with the header temperature_K,pressure_Pa,viscosity_Pa_s (PCHIP in pressure, linear in temperature, of ln eta)",
        unit: None,
        display_unit: None,
        min: None,
        max: None,
        access: ParamAccess::String {
            get: |p| &p.viscosity.table_path,
            set: |p, v| {
                p.viscosity.table_path = v.to_string();
                Ok(())
            },
        },
    },
    ParamSpec {
        name: "barusAlpha",
        description: "Barus pressure-viscosity coefficient for viscosityModel = 1 (default: alpha1 in use)",
        unit: Some("1/Pa"),
        display_unit: Some("1/GPa"),
        min: None,
        max: None,
        access: ParamAccess::Real {
            get: |p| {
                p.viscosity
                    .barus_alpha
                    .unwrap_or_else(|| p.lubricant_in_use().alpha1)
            },
            set: |p, v| {
                p.viscosity.barus_alpha = Some(BARUS_ALPHA.check(v)?);
                Ok(())
            },
        },
    },
    param_real!(
        "roelandsZ",
        viscosity.roelands_z,
        NONE,
        NONE,
        "Roelands pressure-viscosity index Z for viscosityModel = 2 (default: the ATF's alpha1 at 50 degC)",
        ROELANDS_Z
    ),
    param_real!(
        "roelandsS0",
        viscosity.roelands_s0,
        NONE,
        NONE,
        "Roelands temperature-viscosity index S0 for viscosityModel = 2 (default: fit to the ATF's eta0 at 25/75 degC)",
        ROELANDS_S0
    ),
    param_real!(
        "roelandsReferenceTemperature",
        viscosity.roelands_reference_temperature,
        Some("K"),
        Some("degC"),
        "Temperature at which the Roelands fluid has roelandsReferenceViscosity (viscosityModel = 2)",
        ROELANDS_REFERENCE_TEMPERATURE
    ),
    param_real!(
        "roelandsReferenceViscosity",
        viscosity.roelands_reference_viscosity,
        Some("Pa.s"),
        NONE,
        "Ambient viscosity of the Roelands fluid at roelandsReferenceTemperature (viscosityModel = 2)",
        ROELANDS_REFERENCE_VISCOSITY
    ),
    param_real!(
        "speedMin",
        map.speed_min,
        Some("rad/s"),
        Some("rpm"),
        "Lowest pinion speed of the EHL operating map; 0 = 0.25 x nominalSpeed (widened to include nominalSpeed; below it the map's edge is used)",
        MAP_BOUND
    ),
    param_real!(
        "speedMax",
        map.speed_max,
        Some("rad/s"),
        Some("rpm"),
        "Highest pinion speed of the EHL operating map; 0 = 2 x nominalSpeed (widened to include nominalSpeed)",
        MAP_BOUND
    ),
    param_real!(
        "torqueMin",
        map.torque_min,
        Some("N.m"),
        NONE,
        "Lowest pinion torque abs(T1) of the EHL operating map; 0 = 0.15 x abs(T1) (widened to include the start value of T1)",
        MAP_BOUND
    ),
    param_real!(
        "torqueMax",
        map.torque_max,
        Some("N.m"),
        NONE,
        "Highest pinion torque abs(T1) of the EHL operating map; 0 = 1.5 x abs(T1) (widened to include the start value of T1)",
        MAP_BOUND
    ),
    param_real!(
        "oilTemperatureMin",
        map.oil_temperature_min,
        Some("K"),
        Some("degC"),
        "Lowest oil temperature of the EHL operating map; 0 = oilTemperature - 25 K within the lubricant data (widened to include the start value of oilTemperature)",
        MAP_BOUND
    ),
    param_real!(
        "oilTemperatureMax",
        map.oil_temperature_max,
        Some("K"),
        Some("degC"),
        "Highest oil temperature of the EHL operating map; 0 = oilTemperature + 25 K within the lubricant data (widened to include the start value of oilTemperature)",
        MAP_BOUND
    ),
    param_code!(
        "dampingLoad",
        damping_load,
        DampingLoad,
        0,
        1,
        "0 (quasi-static pair loads) or 1 (dynamic mesh force)",
        "Pair loads of the EHL damping look-up: 0 the quasi-static pair loads at the current torque T1 (LK2011), 1 each pair's share of the instantaneous dynamic mesh force"
    ),
    param_real!(
        "zetaAdditional",
        zeta_additional,
        NONE,
        NONE,
        "Damping ratio on the line of action added to the mesh damping for bearings and structure (c = 2 zeta sqrt(k_m m_e) at the start values); 0 = the model's damping alone",
        NON_NEGATIVE
    ),
    param_real!(
        "profileShift1",
        profile_shift1,
        NONE,
        NONE,
        "Profile shift coefficient x1 of the pinion (ISO 21771); with the basic rack it gives the derived tip and root diameters, tooth thickness and centre distance",
        PROFILE_SHIFT
    ),
    param_real!(
        "profileShift2",
        profile_shift2,
        NONE,
        NONE,
        "Profile shift coefficient x2 of the gear (ISO 21771); with the basic rack it gives the derived tip and root diameters, tooth thickness and centre distance",
        PROFILE_SHIFT
    ),
    param_real!(
        "addendumCoefficient",
        addendum_coefficient,
        NONE,
        NONE,
        "Addendum coefficient h_aP* of the basic rack (ISO 53: 1); derived tip diameter d + 2 m (h_aP* + x) + 2 k m",
        RACK_COEFFICIENT
    ),
    param_real!(
        "dedendumCoefficient",
        dedendum_coefficient,
        NONE,
        NONE,
        "Dedendum coefficient h_fP* of the basic rack: derived root diameter d - 2 m (h_fP* - x). The start value 1.667 is the LK2011 example's (its 140 mm root at m 3 mm); ISO 53 profiles A, B, C have 1.25 and D 1.4: set your tool's value",
        RACK_COEFFICIENT
    ),
    param_real!(
        "toothThicknessAllowance1",
        tooth_thickness_allowance1,
        M,
        UM,
        "Tooth thickness allowance of the pinion: the thinning of each tooth at the reference circle that gives the backlash; 0 (the start value) = 0.0241 module, the LK2011 example's 72 um (its 4.64 mm teeth), which scales with the module",
        ALLOWANCE
    ),
    param_real!(
        "toothThicknessAllowance2",
        tooth_thickness_allowance2,
        M,
        UM,
        "Tooth thickness allowance of the gear: the thinning of each tooth at the reference circle that gives the backlash; 0 (the start value) = 0.0241 module, the LK2011 example's 72 um (its 4.64 mm teeth), which scales with the module",
        ALLOWANCE
    ),
];

/// The message of a Real value outside its parameter's (or input's) own
/// range, `allowed` the row's text: fmi2SetReal's and the command line's.
pub fn out_of_range_real(name: &str, value: f64, allowed: &str) -> String {
    format!("{name} = {value} is out of range: allowed is {allowed}")
}

/// The message of an Integer outside its parameter's allowed codes:
/// fmi2SetInteger's and the command line's.
pub fn out_of_range_integer(name: &str, value: i32, allowed: &str) -> String {
    format!("{name} = {value} is out of range: allowed are {allowed}")
}

/// The row with this FMU name.
pub fn by_name(name: &str) -> Option<&'static ParamSpec> {
    PARAMETERS.iter().find(|p| p.name == name)
}

impl ModelParameters {
    /// Rejects NaN and infinite reals (every Real row, and the nominal
    /// torque, reported as T1), naming the first one.
    pub fn check_finite(&self) -> Result<(), ParamError> {
        for spec in PARAMETERS {
            if let ParamAccess::Real { get, .. } = spec.access {
                let value = get(self);
                if !value.is_finite() {
                    return Err(ParamError {
                        field: spec.name,
                        value,
                        allowed: "a finite number".into(),
                    });
                }
            }
        }
        if !self.nominal_torque.is_finite() {
            return Err(ParamError {
                field: "T1",
                value: self.nominal_torque,
                allowed: "a finite number".into(),
            });
        }
        // The start value of the input oilTemperature (the tables are built
        // at it, as at T1).
        if !(self.oil_temperature.is_finite() && self.oil_temperature > 0.0) {
            return Err(ParamError {
                field: "oilTemperature",
                value: self.oil_temperature,
                allowed: "> 0".into(),
            });
        }
        Ok(())
    }

    /// Every Real parameter finite and inside its own range (the check of
    /// fmi2SetReal, for parameter sets built in Rust), naming the first
    /// offender.
    pub fn check_ranges(&self) -> Result<(), ParamError> {
        self.check_finite()?;
        for spec in PARAMETERS {
            if let ParamAccess::Real { get, set } = spec.access {
                let value = get(self);
                let mut probe = self.clone();
                if let Err(allowed) = set(&mut probe, value) {
                    let hint = spec.unit_hint(self, value);
                    return Err(ParamError {
                        field: spec.name,
                        value,
                        allowed: match hint {
                            Some(h) => format!("{allowed}; {h}"),
                            None => allowed.into(),
                        },
                    });
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn nan_is_rejected_by_name() {
        let p = ModelParameters {
            tau0: f64::NAN,
            ..Default::default()
        };
        assert_eq!(p.check_finite().unwrap_err().field, "tau0");
        // A NaN lubricant override is a NaN value in use.
        let mut p = ModelParameters::default();
        p.lubricant_overrides.pt = Some(f64::INFINITY);
        assert_eq!(p.check_finite().unwrap_err().field, "pt");
    }

    /// Every Real row is in the finiteness check (the list used to be
    /// counted by hand, and missed maxStepMeshFraction): a row whose setter
    /// admits NaN (no range of its own) stores it and `check_finite` names
    /// the row; a row with a range rejects NaN in the setter already.
    #[test]
    fn a_nan_in_any_real_row_is_named() {
        let mut admitted = 0;
        for spec in PARAMETERS {
            if let ParamAccess::Real { set, .. } = spec.access {
                let mut p = ModelParameters::default();
                if set(&mut p, f64::NAN).is_ok() {
                    assert_eq!(p.check_finite().unwrap_err().field, spec.name);
                    admitted += 1;
                } else {
                    assert!(p.check_finite().is_ok(), "{} stored NaN", spec.name);
                }
            }
        }
        assert!(admitted > 0);
        let p = ModelParameters {
            max_step_mesh_fraction: f64::NAN,
            ..Default::default()
        };
        assert_eq!(p.check_finite().unwrap_err().field, "maxStepMeshFraction");
    }

    #[test]
    fn defaults_are_inside_every_range_and_names_unique() {
        ModelParameters::default().check_ranges().unwrap();
        let mut seen = HashSet::new();
        for spec in PARAMETERS {
            assert!(seen.insert(spec.name), "duplicate {}", spec.name);
        }
        let p = ModelParameters {
            zeta_constant: -0.1,
            ..Default::default()
        };
        let e = p.check_ranges().unwrap_err();
        assert_eq!((e.field, e.allowed.as_str()), ("zetaConstant", ">= 0"));
    }

    /// docs/model.md sec. 7: eta0 = 0.0178 Pa s at 50 degC (the default
    /// temperature), 0.0479 Pa s at 25 degC; an override wins.
    #[test]
    fn lubricant_rows_read_the_value_in_use() {
        let ParamAccess::Real { get, set } = by_name("eta0").unwrap().access else {
            panic!()
        };
        let mut p = ModelParameters::default();
        assert_eq!(get(&p), 0.0178);
        p.oil_temperature = 298.15;
        assert!((get(&p) - 0.0479).abs() < 1e-12);
        set(&mut p, 0.02).unwrap();
        assert_eq!(get(&p), 0.02);
    }

    /// T2 = T1 z2/z1 (moment balance): 300 N m x 60/30 = 600 N m.
    #[test]
    fn start_inputs_balance_the_torques() {
        let p = ModelParameters {
            z1: 30,
            z2: 60,
            ..Default::default()
        };
        let i = start_inputs(&p);
        assert_eq!((i.t1, i.t2), (300.0, 600.0));
    }
}
