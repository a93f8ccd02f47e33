//! THE variable table: the one source of truth for the FMU interface.
//!
//! Every ScalarVariable of modelDescription.xml is one row of [`VARIABLES`]:
//! its name (fixed by docs/fmu.md), causality, variability, initial, unit
//! and display unit, description and an accessor into the safe core's
//! structs (`ModelParameters`, `Inputs`, `Outputs`, `CalculatedParameters`).
//! The value reference of a row is its index in the table, the XML is
//! rendered from it (`xml`), get/set go through it (`instance`) and the GUID
//! is a hash of it (`guid`). Nothing about a variable is written twice.
//!
//! The table is assembled, in value-reference order, from
//! - the inputs ([`rows::INPUTS`]),
//! - the parameters: the core's parameter specification
//!   (`model::param_spec::PARAMETERS`, names, units, ranges, accessors),
//! - the calculated parameters and the outputs ([`rows::CALCULATED`],
//!   [`rows::OUTPUTS`]).
//!
//! Start values are not written anywhere: a parameter's start is its getter
//! applied to `ModelParameters::default_experiment()` (the LK2011 example
//! with the FMU's default damping and drive, docs/drivetrain.md),
//! an input's start its getter applied to `param_spec::start_inputs`.
//!
//! **Adding a variable** (one place each; a new row changes the GUID and
//! the regenerated modelDescription.xml):
//! - a parameter: a field in `ModelParameters` with its default and a row
//!   at the end of `model::param_spec::PARAMETERS`;
//! - an output: a field in `model::io::Outputs` (filled by the dynamics)
//!   and a row at the end of [`rows::OUTPUTS`];
//! - a calculated parameter: a field in `CalculatedParameters` and a row
//!   at the end of [`rows::CALCULATED`];
//! - a unit not yet used: an entry in [`units::UNITS`] (a test checks).
//!
//! Rows are never reordered: the value references of the existing
//! variables stay (only appending rows of a group shifts the later groups).

mod markdown;
pub mod rows;
pub mod units;

pub use markdown::markdown_table;
pub use units::{UNITS, UnitDef};

use crate::model::io::{CalculatedParameters, Inputs, Outputs};
use crate::model::param_spec::{PARAMETERS, ParamAccess, ParamSpec, Range, start_inputs};
use crate::model::params::ModelParameters;
use std::sync::LazyLock;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

impl VarType {
    pub fn xml_name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
}

impl Causality {
    pub fn xml_name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Variability {
    pub fn xml_name(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
}

impl Initial {
    pub fn xml_name(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Calculated => "calculated",
        }
    }
}

/// How a row reads and writes the core's structs.
#[derive(Clone, Copy)]
pub enum Access {
    /// Parameters: the accessors of the core's parameter specification
    /// (`model::param_spec::ParamAccess`). Their `set` rejects a value
    /// outside the parameter's own range (Real) or an unknown code
    /// (Integer) with the message `<allowed ...>` and stores nothing;
    /// ranges that involve several parameters are checked at initialization.
    Param(ParamAccess),
    /// Real inputs: `set` rejects a value outside the input's own range
    /// (oilTemperature > 0 K) with the message `<allowed range>`; `field`
    /// is the input's place in an `Inputs`, unchecked (for its time
    /// derivative, fmi2SetRealInputDerivatives).
    InputReal {
        get: fn(&Inputs) -> f64,
        set: fn(&mut Inputs, f64) -> Result<(), String>,
        field: fn(&mut Inputs) -> &mut f64,
    },
    CalculatedReal(fn(&CalculatedParameters) -> f64),
    OutputReal(fn(&Outputs) -> f64),
    OutputInteger(fn(&Outputs) -> i32),
}

/// Range where a real is written in plain decimal notation (else exponent).
const PLAIN_MIN: f64 = 1.0e-3;
const PLAIN_MAX: f64 = 1.0e7;

/// A real in a form xs:double accepts that round-trips exactly (Rust's
/// shortest round-trip formatting): the start values of modelDescription.xml
/// and of the variable table.
pub fn format_real(x: f64) -> String {
    let a = x.abs();
    if a == 0.0 || (PLAIN_MIN..PLAIN_MAX).contains(&a) {
        let s = format!("{x}");
        if s.contains('.') { s } else { format!("{s}.0") }
    } else {
        format!("{x:e}")
    }
}

/// A start value, typed.
#[derive(Clone, Debug, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    String(String),
}

/// One ScalarVariable.
pub struct Variable {
    pub name: &'static str,
    pub description: &'static str,
    /// SI unit (a `UnitDefinitions` entry); `None` for dimensionless.
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    /// The declared range (parameters: `model::param_spec`; the input
    /// oilTemperature), for the checks, the XML min/max and the docs.
    pub range: Option<Range>,
    pub access: Access,
}

impl From<&'static ParamSpec> for Variable {
    fn from(p: &'static ParamSpec) -> Variable {
        Variable {
            name: p.name,
            description: p.description,
            unit: p.unit,
            display_unit: p.display_unit,
            range: Some(p.range),
            access: Access::Param(p.access),
        }
    }
}

impl Variable {
    /// FMI `min`/`max` (inclusive; `model::range` module docs).
    pub fn xml_bounds(&self) -> (Option<f64>, Option<f64>) {
        self.range.map_or((None, None), |r| r.xml_bounds())
    }

    pub fn var_type(&self) -> VarType {
        match self.access {
            Access::Param(ParamAccess::Real { .. })
            | Access::InputReal { .. }
            | Access::CalculatedReal(_)
            | Access::OutputReal(_) => VarType::Real,
            Access::Param(ParamAccess::Integer { .. }) | Access::OutputInteger(_) => {
                VarType::Integer
            }
            Access::Param(ParamAccess::String { .. }) => VarType::String,
        }
    }

    pub fn causality(&self) -> Causality {
        match self.access {
            Access::Param(_) => Causality::Parameter,
            Access::InputReal { .. } => Causality::Input,
            Access::CalculatedReal(_) => Causality::CalculatedParameter,
            Access::OutputReal(_) | Access::OutputInteger(_) => Causality::Output,
        }
    }

    /// Parameters are fixed: the mesh tables are built from them at
    /// initialization. Real inputs and outputs are continuous; Integer
    /// outputs change only at events of the contact state: discrete.
    pub fn variability(&self) -> Variability {
        match self.access {
            Access::Param(_) | Access::CalculatedReal(_) => Variability::Fixed,
            Access::InputReal { .. } | Access::OutputReal(_) => Variability::Continuous,
            Access::OutputInteger(_) => Variability::Discrete,
        }
    }

    /// FMI 2.0.4 sec. 2.2.7 table of legal combinations: parameters are
    /// exact, calculated parameters and outputs calculated, inputs have no
    /// `initial` attribute.
    pub fn initial(&self) -> Option<Initial> {
        match self.causality() {
            Causality::Parameter => Some(Initial::Exact),
            Causality::CalculatedParameter | Causality::Output => Some(Initial::Calculated),
            Causality::Input => None,
        }
    }

    /// The start value (from the defaults of the core), `None` for
    /// calculated variables.
    pub fn start(&self) -> Option<Start> {
        let p = ModelParameters::default_experiment();
        match self.access {
            Access::Param(ParamAccess::Real { get, .. }) => Some(Start::Real(get(&p))),
            Access::Param(ParamAccess::Integer { get, .. }) => Some(Start::Integer(get(&p))),
            Access::Param(ParamAccess::String { get, .. }) => {
                Some(Start::String(get(&p).to_string()))
            }
            Access::InputReal { get, .. } => Some(Start::Real(get(&start_inputs(&p)))),
            _ => None,
        }
    }
}

/// The value reference of a row: its index.
pub fn value_reference(index: usize) -> u32 {
    index as u32
}

/// The row of a value reference.
pub fn lookup(vr: u32) -> Option<&'static Variable> {
    VARIABLES.get(vr as usize)
}

/// The row with this name.
pub fn by_name(name: &str) -> Option<(u32, &'static Variable)> {
    VARIABLES
        .iter()
        .enumerate()
        .find(|(_, v)| v.name == name)
        .map(|(i, v)| (value_reference(i), v))
}

/// Every variable of the FMU, in value-reference order (module doc).
pub static VARIABLES: LazyLock<Vec<Variable>> = LazyLock::new(|| {
    let mut v = Vec::with_capacity(
        rows::INPUTS.len() + PARAMETERS.len() + rows::CALCULATED.len() + rows::OUTPUTS.len(),
    );
    v.extend(rows::INPUTS.iter().map(Variable::clone_row));
    v.extend(PARAMETERS.iter().map(Variable::from));
    v.extend(rows::CALCULATED.iter().map(Variable::clone_row));
    v.extend(rows::OUTPUTS.iter().map(Variable::clone_row));
    v
});

impl Variable {
    fn clone_row(row: &Variable) -> Variable {
        Variable { ..*row }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::params::DampingModel;
    use std::collections::HashSet;

    /// docs/fmu.md "Variables (minimum set)": every fixed name is in the table
    /// with the documented causality.
    #[test]
    fn every_fmu_md_name_is_present() {
        // oilTemperature became an input with the operating map (docs/fmu.md,
        // "Operating map").
        let inputs = ["T1", "T2", "oilTemperature"];
        let params = [
            "z1",
            "z2",
            "module",
            "pressureAngle",
            "faceWidth",
            "centerDistance",
            "outsideDiameter1",
            "outsideDiameter2",
            "rootDiameter1",
            "rootDiameter2",
            "toothThickness1",
            "toothThickness2",
            "youngsModulus",
            "poissonRatio",
            "J1",
            "J2",
            "eta0",
            "rho0",
            "alpha1",
            "alpha2",
            "pa",
            "pb",
            "pt",
            "tau0",
            "nominalSpeed",
            "dampingModel",
            "zetaConstant",
        ];
        let calc = [
            "contactRatio",
            "basePitch",
            "backlash",
            "pitchHertzPressure",
            "meanMeshStiffness",
            "equivalentMass",
            "naturalFrequency",
            "zetaMean",
            "zetaMax",
            "zetaMin",
        ];
        let outputs = [
            "omega1",
            "omega2",
            "theta1",
            "theta2",
            "dte",
            "meshDeflection",
            "meshForce",
            "meshStiffness",
            "ste",
            "meshDamping",
            "zeta",
            "rollAngle",
            "toothPairs",
            "contactState",
            "frictionForce",
            "meshPowerLoss",
        ];
        for (names, causality) in [
            (&inputs[..], Causality::Input),
            (&params[..], Causality::Parameter),
            (&calc[..], Causality::CalculatedParameter),
            (&outputs[..], Causality::Output),
        ] {
            for name in names {
                let (_, v) = by_name(name).unwrap_or_else(|| panic!("{name} missing"));
                assert_eq!(v.causality(), causality, "{name}");
            }
        }
        for name in ["z1", "z2", "dampingModel", "toothPairs", "contactState"] {
            assert_eq!(
                by_name(name).unwrap().1.var_type(),
                VarType::Integer,
                "{name}"
            );
        }
    }

    #[test]
    fn names_are_unique_and_units_defined() {
        let mut seen = HashSet::new();
        for v in VARIABLES.iter() {
            assert!(seen.insert(v.name), "duplicate {}", v.name);
            if let Some(u) = v.unit {
                let def = UNITS.iter().find(|d| d.name == u);
                let def = def.unwrap_or_else(|| panic!("unit {u} of {} undefined", v.name));
                if let Some(d) = v.display_unit {
                    assert!(def.display.iter().any(|x| x.0 == d), "{d} not under {u}");
                }
            } else {
                assert!(v.display_unit.is_none(), "{}", v.name);
            }
        }
    }

    /// docs/model.md sec. 7 baseline: T1 = 300 N m; for the unity ratio T2
    /// = T1. The default experiment (`ModelParameters::default_experiment`,
    /// docs/drivetrain.md): dampingModel 2 (the EHL film, LK2011 eq. 10)
    /// with zetaAdditional 0.02, the speed-held drive at nominalSpeed;
    /// J1 = J2 = 0 (from the geometry).
    #[test]
    fn start_values_are_the_baseline() {
        let start = |n| by_name(n).unwrap().1.start();
        assert_eq!(start("T1"), Some(Start::Real(300.0)));
        assert_eq!(start("T2"), Some(Start::Real(300.0)));
        assert_eq!(start("dampingModel"), Some(Start::Integer(2)));
        assert_eq!(start("zetaAdditional"), Some(Start::Real(0.02)));
        assert_eq!(start("zetaConstant"), Some(Start::Real(0.05)));
        assert_eq!(start("driveMode"), Some(Start::Integer(1)));
        assert_eq!(start("loadMode"), Some(Start::Integer(0)));
        assert_eq!(start("J1"), Some(Start::Real(0.0)));
        let nominal = start("nominalSpeed");
        assert_eq!(start("referenceSpeed"), nominal);
        assert_eq!(start("eta0"), Some(Start::Real(0.0178)));
        assert_eq!(start("omega1"), None);
    }

    #[test]
    fn lubricant_set_is_an_override() {
        let (_, v) = by_name("eta0").unwrap();
        let Access::Param(ParamAccess::Real { get, set }) = v.access else {
            panic!()
        };
        let mut p = ModelParameters::default();
        set(&mut p, 0.02).unwrap();
        assert_eq!(p.lubricant_overrides.eta0, Some(0.02));
        assert_eq!(get(&p), 0.02);
        // Outside the range (> 0): rejected, the override stays.
        assert!(set(&mut p, 0.0).unwrap_err().contains("eta0"));
        assert_eq!(p.lubricant_overrides.eta0, Some(0.02));
    }

    /// Without an override a get reports the value in use: the ATF table at
    /// oilTemperature (docs/model.md sec. 7: eta0 = 0.0479 Pa s at 25 degC).
    #[test]
    fn lubricant_get_follows_the_oil_temperature() {
        let (_, v) = by_name("eta0").unwrap();
        let Access::Param(ParamAccess::Real { get, .. }) = v.access else {
            panic!()
        };
        let p = ModelParameters {
            oil_temperature: 298.15,
            ..Default::default()
        };
        assert!((get(&p) - 0.0479).abs() < 1e-12);
    }

    #[test]
    fn enum_codes_are_checked() {
        let (_, v) = by_name("dampingModel").unwrap();
        let Access::Param(ParamAccess::Integer { set, .. }) = v.access else {
            panic!()
        };
        let mut p = ModelParameters::default();
        assert!(set(&mut p, 3).is_err());
        assert!(set(&mut p, 0).is_ok());
        assert_eq!(p.damping_model, DampingModel::ConstantZeta);
        let (_, v) = by_name("ehlNodes").unwrap();
        let Access::Param(ParamAccess::Integer { set, .. }) = v.access else {
            panic!()
        };
        assert!(set(&mut p, -1).is_err());
    }
}
