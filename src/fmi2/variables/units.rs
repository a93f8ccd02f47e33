//! `UnitDefinitions` of modelDescription.xml: every unit the variable
//! table uses, with its SI base-unit exponents and display units.

/// A unit of `UnitDefinitions`: SI base-unit exponents and display units.
pub struct UnitDef {
    pub name: &'static str,
    /// Exponents of (kg, m, s, K, rad), zero ones omitted in the XML.
    pub base: [(&'static str, i32); 5],
    /// (name, factor, offset): display = factor * value + offset.
    pub display: &'static [(&'static str, f64, f64)],
}

/// 1 rad/s in rpm: 60 / (2 pi).
const RPM_PER_RAD_PER_S: f64 = 30.0 / std::f64::consts::PI;
/// 0 degC in K (ITS-90).
const ZERO_CELSIUS_IN_KELVIN: f64 = 273.15;

const fn base(kg: i32, m: i32, s: i32, k: i32, rad: i32) -> [(&'static str, i32); 5] {
    [("kg", kg), ("m", m), ("s", s), ("K", k), ("rad", rad)]
}

/// Every unit the table uses (a test checks that none is missing).
pub static UNITS: &[UnitDef] = &[
    UnitDef {
        name: "N.m",
        base: base(1, 2, -2, 0, 0),
        display: &[],
    },
    UnitDef {
        name: "N.m/rad",
        base: base(1, 2, -2, 0, -1),
        display: &[],
    },
    UnitDef {
        name: "N.m.s/rad",
        base: base(1, 2, -1, 0, -1),
        display: &[],
    },
    UnitDef {
        name: "J",
        base: base(1, 2, -2, 0, 0),
        display: &[],
    },
    UnitDef {
        name: "rad/s2",
        base: base(0, 0, -2, 0, 1),
        display: &[],
    },
    UnitDef {
        name: "m",
        base: base(0, 1, 0, 0, 0),
        display: &[("mm", 1.0e3, 0.0), ("um", 1.0e6, 0.0)],
    },
    UnitDef {
        name: "rad",
        base: base(0, 0, 0, 0, 1),
        display: &[("deg", 180.0 / std::f64::consts::PI, 0.0)],
    },
    UnitDef {
        name: "Pa",
        base: base(1, -1, -2, 0, 0),
        display: &[("MPa", 1.0e-6, 0.0), ("GPa", 1.0e-9, 0.0)],
    },
    UnitDef {
        name: "kg.m2",
        base: base(1, 2, 0, 0, 0),
        display: &[],
    },
    UnitDef {
        name: "K",
        base: base(0, 0, 0, 1, 0),
        display: &[("degC", 1.0, -ZERO_CELSIUS_IN_KELVIN)],
    },
    UnitDef {
        name: "Pa.s",
        base: base(1, -1, -1, 0, 0),
        display: &[],
    },
    UnitDef {
        name: "kg/m3",
        base: base(1, -3, 0, 0, 0),
        display: &[],
    },
    UnitDef {
        name: "1/Pa",
        base: base(-1, 1, 2, 0, 0),
        display: &[("1/GPa", 1.0e9, 0.0)],
    },
    UnitDef {
        name: "rad/s",
        base: base(0, 0, -1, 0, 1),
        display: &[("rpm", RPM_PER_RAD_PER_S, 0.0)],
    },
    UnitDef {
        name: "N/m",
        base: base(1, 0, -2, 0, 0),
        display: &[("N/um", 1.0e-6, 0.0)],
    },
    UnitDef {
        name: "kg",
        base: base(1, 0, 0, 0, 0),
        display: &[],
    },
    UnitDef {
        name: "Hz",
        base: base(0, 0, -1, 0, 0),
        display: &[],
    },
    UnitDef {
        name: "N",
        base: base(1, 1, -2, 0, 0),
        display: &[],
    },
    UnitDef {
        name: "N.s/m",
        base: base(1, 0, -1, 0, 0),
        display: &[],
    },
    UnitDef {
        name: "W",
        base: base(1, 2, -3, 0, 0),
        display: &[],
    },
    UnitDef {
        name: "s",
        base: base(0, 0, 1, 0, 0),
        display: &[("ms", 1.0e3, 0.0)],
    },
];
