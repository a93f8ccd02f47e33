//! THE parameter specification: one row per model parameter, read by the
//! FMI variable table (`fmi2::variables`: names, units, descriptions, start
//! values, min/max, setters), by the parameter checks here
//! ([`ModelParameters::check_finite`], [`ModelParameters::check_ranges`])
//! and by the generated range table of docs/parameter_ranges.md
//! ([`range_table`]).
//!
//! A row holds the FMU name (docs/fmu.md; names are a contract: add, never
//! rename), the description, the SI unit and display unit, the declared
//! physical [`Range`] with its reason (`model::range`), and the accessors
//! into [`ModelParameters`]: `get` reads the value in use, `set` stores a
//! value after checking it against the row's range (the message names the
//! parameter, the interval and the reason) and stores nothing otherwise.
//!
//! **Ranges.** Every row declares the values that are physical for it on
//! its own (a Young's modulus between gear polymers and diamond, a module
//! between fine-pitch and mill gears, a count that bounds the work). They
//! are checked when a value is set (fmi2Set*), and all together by
//! [`ModelParameters::check_ranges`] at the start of every initialization
//! and restore, before anything is allocated or computed: a parameter set
//! built in Rust or read from a crafted FMU state meets the same checks,
//! and the first offender is named with the value it has. `check_ranges`
//! also checks the ranges that span two rows (speedMin <= speedMax, ...),
//! naming both. Combinations the physics decides (a root above the tip,
//! interference, a contact ratio) are checked at initialization by the
//! layer they belong to. Work and memory beyond the ranges (the operating
//! map's passes, nodes and samples together) have their own budget
//! (`mesh::operating_map::MapCost`).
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
//! reference order of the FMU, and a new row changes the GUID) that
//! declares its range: `range(min, max, "why")`, with `.or_zero("meaning")`
//! where 0 selects a default, `.above()` / `.below()` for an exclusive end.
//! The FMI table, modelDescription.xml (min/max), the tables of
//! docs/parameters.md and docs/parameter_ranges.md,
//! fmi2GetReal/SetReal and the finiteness and range checks follow from the
//! row.

use super::error::{LubricantError, ModelError, ViscosityTableError};
use super::io::Inputs;
use super::params::{
    BARUS_ALPHA, BoreCondition, DampingLoad, DampingModel, DriveMode, EyringForm, EyringStressLaw,
    LoadMode, ModelParameters, ParamError, ROELANDS_REFERENCE_TEMPERATURE,
    ROELANDS_REFERENCE_VISCOSITY, ROELANDS_S0, ROELANDS_Z, ReliefShape, StiffnessModel,
    ViscosityModel,
};
pub use super::range::{Bound, IntRange, Range, RealRange, TextRange, range};

/// Teeth of either gear. 5 = `gear::geometry::MIN_TEETH`: below it no
/// working involute can be generated; the largest spur gears (mill girth
/// gears) have a few hundred teeth.
pub const TEETH: IntRange = IntRange {
    min: 5,
    max: 2000,
    reason: "below 5 teeth no working involute can be generated; the largest spur gears (mill girth gears) have a few hundred",
};

/// EHL grid nodes per contact. 17 = `ehl::MIN_NODES` (a few nodes across
/// the Hertz zone); 1025 is 8 times the default's resolution and the finest
/// grid of the convergence study (docs/damping.md); a pass costs up to the
/// square of the node ratio (`mesh::operating_map::MAP_WORK_BUDGET`).
pub const EHL_NODES: IntRange = IntRange {
    min: 17,
    max: 1025,
    reason: "17 nodes resolve the Hertz zone a few times; 1025 is 8 times the default 129 and the finest grid of the convergence study; a pass costs up to the square of the node ratio (measured 3.1 times the default's at 257 nodes)",
};

/// Samples of the mesh-cycle tables over one base pitch. 8 =
/// `gear::load_distribution::MIN_SAMPLES`; 10000 is 25 times the default
/// 400, beyond which k_m changes by < 1e-6 (docs/load_distribution.md).
pub const MESH_SAMPLES: IntRange = IntRange {
    min: 8,
    max: 10_000,
    reason: "8 samples resolve the single- and double-contact zones; 10000 is 25 times the default 400, beyond which the mean stiffness changes by < 1e-6",
};

/// Pinion speeds of the operating map \[rad/s\] (speedMin, speedMax).
pub const MAP_SPEED: RealRange = range(
    1.0e-2,
    1.0e4,
    "0.01 rad/s (a crawling mill drive) to 1e4 rad/s (95,000 rpm, as nominalSpeed); the map's speed axis is logarithmic",
);

/// Pinion torques of the operating map \[N m\] (torqueMin, torqueMax), and
/// the bound of the start value of T1 (the nominal torque).
pub const MAP_TORQUE: RealRange = range(
    1.0e-3,
    1.0e7,
    "1 mN m (instrument gears) to 1e7 N m (the largest mill and wind-turbine gear stages)",
);

/// Oil temperatures \[K\] (`range::OIL_TEMPERATURE`: a viscosity table's
/// reader checks them too).
pub use super::range::OIL_TEMPERATURE;

/// RMS roughness Rq of a flank \[m\]: 0 = smooth (LK2011); ground gear
/// flanks have 0.2-0.5 um, hobbed or shaved ones up to a few um (Ra 3.2 um
/// is about Rq 4 um); 10 um bounds every machined flank.
pub const ROUGHNESS: RealRange = range(
    0.0,
    1.0e-5,
    "0 (smooth) to 10 um: ground flanks have 0.2-0.5 um, hobbed or shaved ones up to a few um",
);

/// The path of a viscosity table: at most 4096 bytes (Linux PATH_MAX).
pub const TABLE_PATH: TextRange = TextRange {
    max_len: 4096,
    reason: "PATH_MAX of Linux",
};

// --- Geometry: plausible SI ranges (a value outside is refused with the
// unit hint of `si_unit_hint`: a module of 4 is 4 m, not 4 mm) ---

/// Module: 0.01 mm to 100 mm.
pub const MODULE: RealRange = range(
    1.0e-5,
    0.1,
    "micro and fine-pitch gears go down to about 0.05 mm (ISO 54 lists 0.05-50 mm), the largest mill and kiln girth gears run at 40-50 mm; a factor of 2-5 beyond either end is left for unusual pairs",
);

/// Face width: 10 um to 2 m.
pub const FACE_WIDTH: RealRange = range(
    1.0e-5,
    2.0,
    "10 um (MEMS and watch gears) to 2 m (the widest gear faces, mill and marine drives, are about 1.5 m)",
);

/// A diameter or centre distance that may be derived (`gear::basic_rack`).
pub const DERIVED_LENGTH: RealRange = range(
    1.0e-5,
    20.0,
    "a micro gear's 0.05 mm to the largest girth gears, about 15 m across",
)
.or_zero("derived from the profile shifts and the basic rack");

/// A tooth thickness at the reference circle that may be derived.
pub const DERIVED_THICKNESS: RealRange = range(
    1.0e-6,
    0.2,
    "pi/2 x the module plus the shift: 0.016 mm at the smallest module, 0.157 m plus the largest shift at the largest",
)
.or_zero("derived from the profile shift and the allowance");

/// The standard (generating) pressure angle: 10 to 35 deg.
pub const PRESSURE_ANGLE: RealRange = range(
    0.174_532_925_199_432_95,
    0.610_865_238_198_015_3,
    "10 to 35 deg: 20 deg standard, 14.5 deg legacy, 25-30 deg high-load racks; below 10 deg the teeth undercut, above 35 deg they point",
);

/// A profile shift coefficient: [-3, 3].
pub const PROFILE_SHIFT: RealRange = range(
    -3.0,
    3.0,
    "gears are cut with -1 to +1.5 or so; beyond +-3 the shift exceeds the whole tooth depth (2.25 m) by a factor of more than 1.3 and no cutting practice knows it",
);

/// A basic rack addendum or dedendum coefficient: (0, 3].
pub const RACK_COEFFICIENT: RealRange = range(
    0.0,
    3.0,
    "stub teeth have h_aP* = 0.8, high-contact-ratio teeth up to about 1.4, rack dedenda 1.1-1.7 (ISO 53: 1.25 and 1.4)",
)
.above();

/// A tooth thickness allowance: -10 mm to 10 mm, 0 = the default.
pub const ALLOWANCE: RealRange = range(
    -0.01,
    0.01,
    "negative: a thicker tooth, for a given centre distance larger than the tight-mesh one; DIN 3967 allowances are 0.01-1 mm",
)
.or_zero("the default, 0.0241 x module");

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
/// outside the row's range (Real, Integer) with the message text (the
/// interval and its reason) and stores nothing.
#[derive(Clone, Copy)]
pub enum ParamAccess {
    Real {
        get: fn(&ModelParameters) -> f64,
        set: fn(&mut ModelParameters, f64) -> Result<(), String>,
    },
    Integer {
        get: fn(&ModelParameters) -> i32,
        set: fn(&mut ModelParameters, i32) -> Result<(), String>,
    },
    /// A String parameter (a file path).
    String {
        get: fn(&ModelParameters) -> &str,
        set: fn(&mut ModelParameters, &str) -> Result<(), String>,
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
    /// The declared range (module docs).
    pub range: Range,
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
    ($name:literal, $($field:ident).+, $unit:expr, $display:expr, $desc:literal, $range:expr) => {
        ParamSpec {
            name: $name,
            description: $desc,
            unit: $unit,
            display_unit: $display,
            range: Range::Real($range),
            access: ParamAccess::Real {
                get: |p| p.$($field).+,
                set: |p, v| {
                    p.$($field).+ = $range.check(v, $name, $unit)?;
                    Ok(())
                },
            },
        }
    };
}

/// A lubricant constant: reads the value in use (the override, else the
/// ATF table at oilTemperature, `ModelParameters::lubricant_in_use`);
/// setting it stores an override.
macro_rules! lubricant {
    ($name:literal, $field:ident, $unit:expr, $display:expr, $desc:literal, $range:expr) => {
        ParamSpec {
            name: $name,
            description: $desc,
            unit: $unit,
            display_unit: $display,
            range: Range::Real($range),
            access: ParamAccess::Real {
                get: |p| p.lubricant_in_use().$field,
                set: |p, v| {
                    p.lubricant_overrides.$field = Some($range.check(v, $name, $unit)?);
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
            range: Range::Integer(IntRange {
                min: $min,
                max: $max,
                reason: $allowed,
            }),
            access: ParamAccess::Integer {
                get: |p| p.$($field).+.code(),
                set: |p, v| match $ty::from_code(v) {
                    Some(code) => {
                        p.$($field).+ = code;
                        Ok(())
                    }
                    None => Err($allowed.to_string()),
                },
            },
        }
    };
}

/// An Integer parameter stored as `i32` (teeth).
macro_rules! param_int {
    ($name:literal, $field:ident, $desc:literal, $range:expr) => {
        ParamSpec {
            name: $name,
            description: $desc,
            unit: None,
            display_unit: None,
            range: Range::Integer($range),
            access: ParamAccess::Integer {
                get: |p| p.$field,
                set: |p, v| {
                    if !$range.contains(v) {
                        return Err($range.allowed($name));
                    }
                    p.$field = v;
                    Ok(())
                },
            },
        }
    };
}

/// A count stored as `usize` (grid nodes, samples).
macro_rules! param_count {
    ($name:literal, $field:ident, $desc:literal, $range:expr) => {
        ParamSpec {
            name: $name,
            description: $desc,
            unit: None,
            display_unit: None,
            range: Range::Integer($range),
            access: ParamAccess::Integer {
                get: |p| i32::try_from(p.$field).unwrap_or(i32::MAX),
                set: |p, v| match usize::try_from(v) {
                    Ok(n) if $range.contains(v) => {
                        p.$field = n;
                        Ok(())
                    }
                    _ => Err($range.allowed($name)),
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
    param_int!("z1", z1, "Number of teeth of the pinion", TEETH),
    param_int!("z2", z2, "Number of teeth of the gear", TEETH),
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
        "Bore diameter of the pinion body (fillet foundation)",
        range(
            1.0e-5,
            20.0,
            "a sub-millimetre arbor to the bore of the largest gear bodies"
        )
    ),
    param_real!(
        "boreDiameter2",
        bore_diameter2,
        M,
        MM,
        "Bore diameter of the gear body (fillet foundation)",
        range(
            1.0e-5,
            20.0,
            "a sub-millimetre arbor to the bore of the largest gear bodies"
        )
    ),
    param_real!(
        "youngsModulus",
        youngs_modulus,
        PA,
        GPA,
        "Young's modulus of the gear material",
        range(
            1.0e8,
            1.2e12,
            "gear polymers (PA, POM, PEEK: 1-4 GPa) to diamond (1.2 TPa), the stiffest solid"
        )
    ),
    param_real!(
        "poissonRatio",
        poisson_ratio,
        NONE,
        NONE,
        "Poisson's ratio of the gear material",
        range(
            0.0,
            0.49,
            "every gear material: cast iron 0.21-0.26, steel 0.3, bronze 0.34, polymers 0.35-0.44; 0.5 is an incompressible solid"
        )
    ),
    param_real!(
        "J1",
        j1,
        Some("kg.m2"),
        NONE,
        "Polar moment of inertia of the pinion; 0 (the start value) = derived from the geometry: the steel disk (7850 kg/m3) from the bore to the standard pitch circle m z over the face width; the value in use is the calculated parameter inertia1",
        range(
            1.0e-16,
            1.0e8,
            "a 0.25 mm steel pinion (3e-16 kg m2) to a 15 m girth gear (about 6e7 kg m2)"
        )
        .or_zero("derived from the geometry")
    ),
    param_real!(
        "J2",
        j2,
        Some("kg.m2"),
        NONE,
        "Polar moment of inertia of the gear; 0 (the start value) = derived from the geometry: the steel disk (7850 kg/m3) from the bore to the standard pitch circle m z over the face width; the value in use is the calculated parameter inertia2",
        range(
            1.0e-16,
            1.0e8,
            "a 0.25 mm steel pinion (3e-16 kg m2) to a 15 m girth gear (about 6e7 kg m2)"
        )
        .or_zero("derived from the geometry")
    ),
    lubricant!(
        "eta0",
        eta0,
        Some("Pa.s"),
        NONE,
        "Ambient viscosity (default: ATF table at oilTemperature; start shows 50 degC); setting it overrides the table",
        range(
            1.0e-4,
            1.0e3,
            "light oils when hot (about 1 mPa s) to heavy gear oils when cold (ISO VG 1500 near 0 degC: about 20 Pa s), with margin"
        )
    ),
    lubricant!(
        "rho0",
        rho0,
        Some("kg/m3"),
        NONE,
        "Ambient density (default: ATF table at oilTemperature; start shows 50 degC); setting it overrides the table",
        range(
            500.0,
            2500.0,
            "hydrocarbon oils 800-950, polyglycols about 1050, perfluoropolyethers about 1900 kg/m3"
        )
    ),
    lubricant!(
        "alpha1",
        alpha1,
        Some("1/Pa"),
        Some("1/GPa"),
        "Pressure-viscosity coefficient below pt (default: ATF table; start shows 50 degC); setting it overrides the table",
        range(
            1.0e-10,
            1.0e-7,
            "0.1 1/GPa (water-based fluids) to 100 1/GPa; mineral oils and ATFs have 2-35 1/GPa (LK2011 Table 2: 2.2-18.7)"
        )
    ),
    lubricant!(
        "alpha2",
        alpha2,
        Some("1/Pa"),
        Some("1/GPa"),
        "Pressure-viscosity coefficient above pt (default: ATF table; start shows 50 degC); setting it overrides the table",
        range(
            1.0e-10,
            1.0e-7,
            "0.1 1/GPa (water-based fluids) to 100 1/GPa; mineral oils and ATFs have 2-35 1/GPa (LK2011 Table 2: 2.2-18.7)"
        )
    ),
    lubricant!(
        "pa",
        pa,
        PA,
        GPA,
        "Start pa of the cubic transition of the two-slope viscosity, LK2011 eq. 5 (default: ATF table; start shows 50 degC); setting it overrides the table",
        range(
            1.0e6,
            1.0e10,
            "a transition pressure inside the EHL range, 1 MPa to 10 GPa (LK2011 Table 2: 0.41-0.81 GPa)"
        )
    ),
    lubricant!(
        "pb",
        pb,
        PA,
        GPA,
        "End pb of the cubic transition of the two-slope viscosity, LK2011 eq. 5 (default: ATF table; start shows 50 degC); setting it overrides the table",
        range(
            1.0e6,
            1.0e10,
            "a transition pressure inside the EHL range, 1 MPa to 10 GPa (LK2011 Table 2: 0.41-0.81 GPa)"
        )
    ),
    lubricant!(
        "pt",
        pt,
        PA,
        GPA,
        "Transition pressure of the viscosity law (default: ATF table; start shows 50 degC); setting it overrides the table",
        range(
            1.0e6,
            1.0e10,
            "a transition pressure inside the EHL range, 1 MPa to 10 GPa (LK2011 Table 2: 0.41-0.81 GPa)"
        )
    ),
    param_real!(
        "tau0",
        tau0,
        PA,
        MPA,
        "Eyring reference stress of the lubricant",
        range(
            1.0e5,
            1.0e8,
            "Eyring stresses reported for oils are 1-20 MPa (Johnson and Tevaarwerk 1977; Evans and Johnson 1986)"
        )
    ),
    param_real!(
        "nominalSpeed",
        nominal_speed,
        Some("rad/s"),
        Some("rpm"),
        "Pinion speed for the kinematic surface velocities and the initial rigid-body speed",
        range(
            -1.0e4,
            1.0e4,
            "up to 1e4 rad/s (95,000 rpm) either way: turbo-gear pinions run up to about 60,000 rpm"
        )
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
        "Damping ratio used when dampingModel = 0: the whole mesh damping (film, bearings, structure; zetaAdditional is not added)",
        range(
            0.0,
            1.0,
            "0 to critical damping; measured mesh damping ratios are 0.01-0.1"
        )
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
        "Tip relief of the pinion at the tip, along the LOA (0 = none)",
        range(
            0.0,
            5.0e-3,
            "0 = none; reliefs are 0.01-0.02 module (5-50 um), 5 mm is 0.05 module at the largest module"
        )
    ),
    param_real!(
        "tipReliefStart1",
        tip_relief1.start_roll_angle,
        RAD,
        DEG,
        "Pinion roll angle at which the pinion tip relief starts",
        range(
            0.0,
            std::f64::consts::PI,
            "a roll angle tan(alpha_y) on the involute: 0 at the base circle, below pi for any tip pressure angle under 72 deg"
        )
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
        "Tip relief of the gear at the tip, along the LOA (0 = none)",
        range(
            0.0,
            5.0e-3,
            "0 = none; reliefs are 0.01-0.02 module (5-50 um), 5 mm is 0.05 module at the largest module"
        )
    ),
    param_real!(
        "tipReliefStart2",
        tip_relief2.start_roll_angle,
        RAD,
        DEG,
        "Gear roll angle at which the gear tip relief starts",
        range(
            0.0,
            std::f64::consts::PI,
            "a roll angle tan(alpha_y) on the involute: 0 at the base circle, below pi for any tip pressure angle under 72 deg"
        )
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
        "Root relief of the pinion at the SAP, along the LOA (0 = none)",
        range(
            0.0,
            5.0e-3,
            "0 = none; reliefs are 0.01-0.02 module (5-50 um), 5 mm is 0.05 module at the largest module"
        )
    ),
    param_real!(
        "rootReliefStart1",
        root_relief1.start_roll_angle,
        RAD,
        DEG,
        "Pinion roll angle at which the pinion root relief starts",
        range(
            0.0,
            std::f64::consts::PI,
            "a roll angle tan(alpha_y) on the involute: 0 at the base circle, below pi for any tip pressure angle under 72 deg"
        )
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
        "Root relief of the gear at the SAP, along the LOA (0 = none)",
        range(
            0.0,
            5.0e-3,
            "0 = none; reliefs are 0.01-0.02 module (5-50 um), 5 mm is 0.05 module at the largest module"
        )
    ),
    param_real!(
        "rootReliefStart2",
        root_relief2.start_roll_angle,
        RAD,
        DEG,
        "Gear roll angle at which the gear root relief starts",
        range(
            0.0,
            std::f64::consts::PI,
            "a roll angle tan(alpha_y) on the involute: 0 at the base circle, below pi for any tip pressure angle under 72 deg"
        )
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
        "Amplitude of a sinusoidal adjacent-pitch error of the pinion (0 = none)",
        range(
            -1.0e-3,
            1.0e-3,
            "single pitch deviations f_pt of ISO 1328-1 stay below 0.2 mm even in the coarsest grades at the largest sizes"
        )
    ),
    param_real!(
        "pitchError2",
        pitch_error2,
        M,
        UM,
        "Amplitude of a sinusoidal adjacent-pitch error of the gear (0 = none)",
        range(
            -1.0e-3,
            1.0e-3,
            "single pitch deviations f_pt of ISO 1328-1 stay below 0.2 mm even in the coarsest grades at the largest sizes"
        )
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
        "Number of EHL grid nodes per contact",
        EHL_NODES
    ),
    param_count!(
        "meshSamples",
        mesh_samples,
        "Samples of the mesh-cycle tables over one base pitch",
        MESH_SAMPLES
    ),
    param_real!(
        "maxStepMeshFraction",
        max_step_mesh_fraction,
        NONE,
        NONE,
        "Largest internal integrator step as a fraction of the mesh period",
        range(
            1.0e-4,
            1.0,
            "the default 1/50 keeps the outputs within 1e-4 of the converged ones (with the natural-period bound 1/40, docs/performance.md); 1e-4 is 200 times finer, 1 is one substep per mesh period"
        )
    ),
    param_real!(
        "profileSlopeError1",
        profile_slope_error1,
        M,
        UM,
        "Profile slope deviation f_Halpha of every pinion tooth (ISO 1328-1): linear in the roll angle over the active profile, + = more material at the tip (0 = none; |value| <= 0.05 module)",
        range(
            -5.0e-3,
            5.0e-3,
            "ISO 1328-1 f_Halpha; also |value| <= 0.05 module (checked at initialization), 5 mm at the largest module"
        )
    ),
    param_real!(
        "profileSlopeError2",
        profile_slope_error2,
        M,
        UM,
        "Profile slope deviation f_Halpha of every gear tooth (ISO 1328-1): linear in the roll angle over the active profile, + = more material at the tip (0 = none; |value| <= 0.05 module)",
        range(
            -5.0e-3,
            5.0e-3,
            "ISO 1328-1 f_Halpha; also |value| <= 0.05 module (checked at initialization), 5 mm at the largest module"
        )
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
        range(
            1.0e-2,
            1.0e4,
            "a speed loop of 0.01 Hz to 10 kHz; keep it far below the mesh frequency"
        )
    ),
    param_real!(
        "driveDampingRatio",
        drive.damping_ratio,
        NONE,
        NONE,
        "Damping ratio zeta_d of the speed-held drive with the rigid pair, c_d = 2 zeta_d J_eff 2 pi f_d (default 1/sqrt(2))",
        range(
            0.0,
            10.0,
            "0 (undamped) to strongly overdamped; the default is 1/sqrt(2)"
        )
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
        range(
            1.0e-2,
            1.0e11,
            "a 1 mm x 10 mm steel pin (0.8 N m/rad) to a 1 m x 1 m steel shaft (8e9 N m/rad), with margin"
        )
    ),
    param_real!(
        "shaftDamping",
        load.shaft_damping,
        Some("N.m.s/rad"),
        NONE,
        "Torsional damping c_s of the gear's shaft (loadMode 1)",
        range(
            0.0,
            1.0e9,
            "up to critical damping of the stiffest shaft on the largest gear"
        )
    ),
    param_real!(
        "toolTipRadius1",
        tool_tip_radius1,
        M,
        MM,
        "Tip radius of the rack cutter of the pinion (trochoid fillet, form circle); 0 = 0.38 module (ISO 53 A), or the full round where that does not fit",
        range(
            1.0e-6,
            0.1,
            "a rack cutter tip radius, up to about 0.4 module (0.04 m at m = 100 mm), with margin"
        )
        .or_zero("0.38 module, ISO 53 profile A, or the full round")
    ),
    param_real!(
        "toolTipRadius2",
        tool_tip_radius2,
        M,
        MM,
        "Tip radius of the rack cutter of the gear (trochoid fillet, form circle); 0 = 0.38 module (ISO 53 A), or the full round where that does not fit",
        range(
            1.0e-6,
            0.1,
            "a rack cutter tip radius, up to about 0.4 module (0.04 m at m = 100 mm), with margin"
        )
        .or_zero("0.38 module, ISO 53 profile A, or the full round")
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
        description: "Measured viscosity table for viscosityModel = 3: path of a CSV file with the header temperature_K,pressure_Pa,viscosity_Pa_s (PCHIP in pressure, linear in temperature, of ln eta); a relative path or file: URI is looked up in the FMU's resources folder first, then in the working directory; read once per initialization and kept in the FMU state",
        unit: None,
        display_unit: None,
        range: Range::Text(TABLE_PATH),
        access: ParamAccess::String {
            get: |p| &p.viscosity.table_path,
            set: |p, v| {
                p.viscosity
                    .set_table_path(TABLE_PATH.check(v, "viscosityTable")?);
                Ok(())
            },
        },
    },
    ParamSpec {
        name: "barusAlpha",
        description: "Barus pressure-viscosity coefficient for viscosityModel = 1 (default: alpha1 in use)",
        unit: Some("1/Pa"),
        display_unit: Some("1/GPa"),
        range: Range::Real(BARUS_ALPHA),
        access: ParamAccess::Real {
            get: |p| {
                p.viscosity
                    .barus_alpha
                    .unwrap_or_else(|| p.lubricant_in_use().alpha1)
            },
            set: |p, v| {
                p.viscosity.barus_alpha = Some(BARUS_ALPHA.check(v, "barusAlpha", Some("1/Pa"))?);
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
        MAP_SPEED.or_zero("derived from nominalSpeed")
    ),
    param_real!(
        "speedMax",
        map.speed_max,
        Some("rad/s"),
        Some("rpm"),
        "Highest pinion speed of the EHL operating map; 0 = 2 x nominalSpeed (widened to include nominalSpeed)",
        MAP_SPEED.or_zero("derived from nominalSpeed")
    ),
    param_real!(
        "torqueMin",
        map.torque_min,
        Some("N.m"),
        NONE,
        "Lowest pinion torque abs(T1) of the EHL operating map; 0 = 0.15 x abs(T1) (widened to include the start value of T1)",
        MAP_TORQUE.or_zero("derived from the start value of T1")
    ),
    param_real!(
        "torqueMax",
        map.torque_max,
        Some("N.m"),
        NONE,
        "Highest pinion torque abs(T1) of the EHL operating map; 0 = 1.5 x abs(T1) (widened to include the start value of T1)",
        MAP_TORQUE.or_zero("derived from the start value of T1")
    ),
    param_real!(
        "oilTemperatureMin",
        map.oil_temperature_min,
        Some("K"),
        Some("degC"),
        "Lowest oil temperature of the EHL operating map; 0 = oilTemperature - 25 K within the lubricant data (widened to include the start value of oilTemperature)",
        OIL_TEMPERATURE.or_zero("derived from the start value of oilTemperature")
    ),
    param_real!(
        "oilTemperatureMax",
        map.oil_temperature_max,
        Some("K"),
        Some("degC"),
        "Highest oil temperature of the EHL operating map; 0 = oilTemperature + 25 K within the lubricant data (widened to include the start value of oilTemperature)",
        OIL_TEMPERATURE.or_zero("derived from the start value of oilTemperature")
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
        "Damping ratio on the line of action added to the EHL damping (dampingModel 1, 2) for bearings and structure (c = 2 zeta sqrt(k_m m_e) at the start values); 0 = the film alone; not added to dampingModel 0, whose zetaConstant is the whole mesh damping",
        range(
            0.0,
            1.0,
            "0 to critical damping; measured mesh damping ratios are 0.01-0.1"
        )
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
    param_real!(
        "roughness1",
        surface.roughness1,
        M,
        UM,
        "RMS roughness Rq of the pinion flanks; 0 (both flanks) = smooth surfaces (LK2011); with roughness the asperities share the load with the film (Greenwood-Tripp, Johnson-Greenwood-Poon load sharing)",
        ROUGHNESS
    ),
    param_real!(
        "roughness2",
        surface.roughness2,
        M,
        UM,
        "RMS roughness Rq of the gear flanks; 0 (both flanks) = smooth surfaces (LK2011)",
        ROUGHNESS
    ),
    param_real!(
        "boundaryFriction",
        surface.boundary_friction,
        NONE,
        NONE,
        "Friction coefficient of the asperity contacts (boundary friction on the load the asperities carry)",
        range(
            0.0,
            1.0,
            "boundary friction of lubricated steel is 0.05-0.15; 1 bounds it far above any lubricated contact"
        )
    ),
    param_real!(
        "asperityEtaBetaSigma",
        surface.eta_beta_sigma,
        NONE,
        NONE,
        "Greenwood-Tripp roughness parameter eta beta sigma (asperity density x summit radius x composite roughness); default 0.04 for ground steel",
        range(
            1.0e-3,
            1.0,
            "0.02-0.06 for ground, lapped and run-in steel (docs/efficiency.md); a decade and more either side for unusual finishes"
        )
        .above()
    ),
    param_real!(
        "asperitySigmaOverBeta",
        surface.sigma_over_beta,
        NONE,
        NONE,
        "Greenwood-Tripp ratio sigma/beta of the composite roughness to the asperity summit radius; default 0.001",
        range(
            1.0e-5,
            0.1,
            "1e-4 to 1e-2 for engineering surfaces (docs/efficiency.md); a decade either side"
        )
    ),
    param_code!(
        "eyringStressLaw",
        eyring_stress.law,
        EyringStressLaw,
        0,
        1,
        "0 (constant tau0) or 1 (pressure-dependent, Li and Kahraman 2010)",
        "Eyring reference stress: 0 the constant tau0, 1 the pressure-dependent law of Li and Kahraman (Tribol. Trans. 53, 2010): tau0 = tau0a + (tau_e/2)(1 + tanh(Theta (2p/(ps+pe) - 1))), tau_e = tau0a + kappa (pe - ps), Theta = kappa (pe - ps)/tau_e"
    ),
    param_real!(
        "tau0Ambient",
        eyring_stress.ambient,
        PA,
        MPA,
        "tau0a of the pressure-dependent Eyring stress (eyringStressLaw 1); published 5 MPa for a 75W90 gear oil",
        range(
            1.0e5,
            1.0e8,
            "Eyring stresses reported for oils are 1-20 MPa at low pressure (as tau0)"
        )
    ),
    param_real!(
        "tau0PressureSlope",
        eyring_stress.pressure_slope,
        NONE,
        NONE,
        "kappa, the slope d tau0/dp of the pressure-dependent Eyring stress (eyringStressLaw 1); published 0.035",
        range(
            0.0,
            1.0,
            "a limiting-shear-stress pressure coefficient: 0.02-0.1 for oils (published 0.035); 1 bounds it far above"
        )
    ),
    param_real!(
        "tau0PressureStart",
        eyring_stress.pressure_start,
        PA,
        GPA,
        "ps of the pressure-dependent Eyring stress (eyringStressLaw 1); published 0.5 GPa",
        range(
            0.0,
            1.0e10,
            "0 to 10 GPa: every pressure of a lubricated steel contact"
        )
    ),
    param_real!(
        "tau0PressureEnd",
        eyring_stress.pressure_end,
        PA,
        GPA,
        "pe of the pressure-dependent Eyring stress (eyringStressLaw 1), > ps; published 3.5 GPa",
        range(
            0.0,
            1.0e10,
            "0 to 10 GPa: every pressure of a lubricated steel contact (pe > ps is checked at initialization)"
        )
        .above()
    ),
];

/// The message of a Real value outside its parameter's (or input's) own
/// range, `allowed` the row's text: fmi2SetReal's and the command line's.
pub fn out_of_range_real(name: &str, value: f64, allowed: &str) -> String {
    format!(
        "{name} = {} is out of range: allowed is {allowed}",
        super::range::number(value)
    )
}

/// The message of an Integer outside its parameter's allowed codes:
/// fmi2SetInteger's and the command line's.
pub fn out_of_range_integer(name: &str, value: i32, allowed: &str) -> String {
    format!("{name} = {value} is out of range: allowed is {allowed}")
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

    /// Every parameter inside its declared range, then the ranges that span
    /// two rows, then the start values of T1 and oilTemperature that the
    /// tables are built at (module docs, "Ranges"). The first offender is
    /// named with its value; a two-row range names both. The check of every
    /// initialization and restore, before anything is allocated.
    pub fn check_ranges(&self) -> Result<(), ParamError> {
        self.check_finite()?;
        for spec in PARAMETERS {
            match (spec.range, spec.access) {
                (Range::Real(r), ParamAccess::Real { get, .. }) => {
                    let value = get(self);
                    if !r.contains(value) {
                        let allowed = r.allowed(spec.name, spec.unit);
                        return Err(ParamError {
                            field: spec.name,
                            value,
                            allowed: match spec.unit_hint(self, value) {
                                Some(h) => format!("{allowed}; {h}"),
                                None => allowed,
                            },
                        });
                    }
                }
                (Range::Integer(r), ParamAccess::Integer { get, .. }) => {
                    let value = get(self);
                    if !r.contains(value) {
                        return Err(ParamError {
                            field: spec.name,
                            value: f64::from(value),
                            allowed: r.allowed(spec.name),
                        });
                    }
                }
                (Range::Text(r), ParamAccess::String { get, .. }) => {
                    let value = get(self);
                    if r.check(value, spec.name).is_err() {
                        return Err(ParamError {
                            field: spec.name,
                            value: value.len() as f64,
                            allowed: r.allowed(spec.name),
                        });
                    }
                }
                _ => {
                    return Err(ParamError {
                        field: spec.name,
                        value: f64::NAN,
                        allowed: "internal error: the row's range does not match its type".into(),
                    });
                }
            }
        }
        let m = &self.map;
        for (lo, hi, (a, b), unit, axis) in [
            (
                "speedMin",
                "speedMax",
                (m.speed_min, m.speed_max),
                "rad/s",
                "speed",
            ),
            (
                "torqueMin",
                "torqueMax",
                (m.torque_min, m.torque_max),
                "N m",
                "torque",
            ),
            (
                "oilTemperatureMin",
                "oilTemperatureMax",
                (m.oil_temperature_min, m.oil_temperature_max),
                "K",
                "oil temperature",
            ),
        ] {
            // 0 = derived from the pair: the derived end is checked where it
            // is derived (`MapRange::check`).
            if a != 0.0 && b != 0.0 && a > b {
                return Err(ParamError {
                    field: lo,
                    value: a,
                    allowed: format!(
                        "<= {hi} = {b} {unit} (the map's {axis} range needs {lo} <= {hi}; equal values give one node)"
                    ),
                });
            }
        }
        // The tables are built at the start values of T1 and oilTemperature.
        let t1 = self.nominal_torque;
        if !(t1.abs() <= MAP_TORQUE.upper()) {
            return Err(ParamError {
                field: "T1",
                value: t1,
                allowed: format!(
                    "the start value of T1 (the torque the tables are built at) must have |T1| <= {} N m ({})",
                    super::range::number(MAP_TORQUE.upper()),
                    MAP_TORQUE.reason
                ),
            });
        }
        let t = self.oil_temperature;
        if !OIL_TEMPERATURE.contains(t) {
            return Err(ParamError {
                field: "oilTemperature",
                value: t,
                allowed: OIL_TEMPERATURE.allowed("oilTemperature", Some("K")),
            });
        }
        Ok(())
    }
}

impl ModelParameters {
    /// [`ModelParameters::check_ranges`], then the data of a viscosity
    /// table kept in the parameters (`model::table_data`): the check of
    /// every initialization and restore.
    pub fn validate(&self) -> Result<(), ModelError> {
        self.check_ranges()?;
        if let Some(table) = &self.viscosity.table {
            table.validate().map_err(|problem| {
                LubricantError::Table(ViscosityTableError {
                    path: table.source.clone(),
                    line: None,
                    problem,
                })
            })?;
        }
        Ok(())
    }
}

/// The range table of docs/parameter_ranges.md (markdown, generated): one
/// line per parameter with its allowed values in SI units and the reason.
pub fn range_table() -> String {
    let mut s = String::from("| parameter | allowed (SI) | why |\n|---|---|---|\n");
    for spec in PARAMETERS {
        let allowed = match spec.range {
            Range::Real(r) => r.interval("x", spec.unit),
            Range::Integer(r) => format!("{} <= x <= {}", r.min, r.max),
            Range::Text(r) => format!("at most {} bytes", r.max_len),
        };
        s.push_str(&format!(
            "| `{}` | {} | {} |\n",
            spec.name,
            allowed,
            spec.range.reason()
        ));
    }
    s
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

    /// Every Real row rejects NaN in its setter (NaN is in no range) and
    /// stores nothing; `check_finite` names a NaN stored directly.
    #[test]
    fn a_nan_in_any_real_row_is_rejected_and_named() {
        for spec in PARAMETERS {
            if let ParamAccess::Real { set, .. } = spec.access {
                let mut p = ModelParameters::default();
                let e = set(&mut p, f64::NAN).unwrap_err();
                assert!(e.contains(spec.name), "{}: {e}", spec.name);
                assert!(p.check_finite().is_ok(), "{} stored NaN", spec.name);
            }
        }
        let p = ModelParameters {
            max_step_mesh_fraction: f64::NAN,
            ..Default::default()
        };
        assert_eq!(p.check_finite().unwrap_err().field, "maxStepMeshFraction");
    }

    #[test]
    fn defaults_are_inside_every_range_and_names_unique() {
        ModelParameters::default().check_ranges().unwrap();
        ModelParameters::default_experiment()
            .check_ranges()
            .unwrap();
        let mut seen = HashSet::new();
        for spec in PARAMETERS {
            assert!(seen.insert(spec.name), "duplicate {}", spec.name);
        }
        let p = ModelParameters {
            zeta_constant: -0.1,
            ..Default::default()
        };
        let e = p.check_ranges().unwrap_err();
        assert_eq!(e.field, "zetaConstant");
        assert!(
            e.allowed.starts_with("0 <= zetaConstant <= 1 ("),
            "{}",
            e.allowed
        );
    }

    /// Every row's start value is inside its range, every value its
    /// setter accepts is inside the range and every end written to the XML
    /// is accepted by the setter (model::range module docs).
    #[test]
    fn setters_follow_the_declared_ranges() {
        for spec in PARAMETERS {
            let mut p = ModelParameters::default();
            match (spec.range, spec.access) {
                (Range::Real(r), ParamAccess::Real { get, set }) => {
                    assert!(r.contains(get(&p)), "{} start", spec.name);
                    let (lo, hi) = r.xml_bounds();
                    for v in [lo, hi].into_iter().flatten() {
                        assert!(set(&mut p, v).is_ok(), "{} = {v} (XML bound)", spec.name);
                    }
                    for v in [
                        r.lower() * (1.0 - 1e-9) - 1e-300,
                        r.upper() * (1.0 + 1e-9) + 1e-300,
                    ] {
                        if !r.contains(v) {
                            assert!(set(&mut p, v).is_err(), "{} = {v} accepted", spec.name);
                        }
                    }
                }
                (Range::Integer(r), ParamAccess::Integer { get, set }) => {
                    assert!(r.contains(get(&p)), "{} start", spec.name);
                    assert!(set(&mut p, r.min).is_ok() && set(&mut p, r.max).is_ok());
                    assert!(set(&mut p, r.min - 1).is_err(), "{}", spec.name);
                    assert!(
                        set(&mut p, r.max.saturating_add(1)).is_err(),
                        "{}",
                        spec.name
                    );
                }
                (Range::Text(r), ParamAccess::String { set, .. }) => {
                    assert!(set(&mut p, &"x".repeat(r.max_len)).is_ok());
                    assert!(set(&mut p, &"x".repeat(r.max_len + 1)).is_err());
                }
                _ => panic!("{}: range and type differ", spec.name),
            }
        }
    }

    /// A value stored past the setter (a crafted FMU state, a Rust caller)
    /// is named by `check_ranges` with its value: faceWidth = 1e300 is
    /// reported as faceWidth, not as the first computation that fails.
    #[test]
    fn check_ranges_names_the_offender() {
        let p = ModelParameters {
            face_width: 1e300,
            ..Default::default()
        };
        let e = p.check_ranges().unwrap_err();
        assert_eq!((e.field, e.value), ("faceWidth", 1e300));
        let mut p = ModelParameters::default();
        p.map.oil_temperature_max = 1e12;
        assert_eq!(p.check_ranges().unwrap_err().field, "oilTemperatureMax");
        p.map.oil_temperature_max = 348.15;
        p.mesh_samples = 100_000;
        assert_eq!(p.check_ranges().unwrap_err().field, "meshSamples");
        let p = ModelParameters {
            nominal_torque: 1e300,
            ..Default::default()
        };
        assert_eq!(p.check_ranges().unwrap_err().field, "T1");
    }

    /// An inverted range names both ends and their values; equal ends (one
    /// node) and 0 (derived) are allowed.
    #[test]
    fn inverted_map_ranges_name_both_parameters() {
        let mut p = ModelParameters::default();
        p.map.speed_min = 400.0;
        p.map.speed_max = 100.0;
        let e = p.check_ranges().unwrap_err();
        let text = e.to_string();
        assert!(
            text.contains("speedMin = 400") && text.contains("speedMax = 100"),
            "{text}"
        );
        p.map.speed_max = 400.0;
        p.check_ranges().unwrap();
    }

    /// The generated table has one line per parameter.
    #[test]
    fn range_table_lists_every_parameter() {
        let t = range_table();
        assert_eq!(t.lines().count(), PARAMETERS.len() + 2);
        assert!(
            t.contains("| `youngsModulus` | 1e8 Pa <= x <= 1.2e12 Pa |"),
            "{t}"
        );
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
