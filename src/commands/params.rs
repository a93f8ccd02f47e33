//! The FMU's parameters by name for the command line (`--set NAME=VALUE`,
//! `--params FILE`), through the one parameter specification
//! (`model::param_spec::PARAMETERS`: the names, the types and the checked
//! setters of fmi2SetReal / SetInteger / SetString). A parameter added to
//! the specification is settable here with no change.
//!
//! Besides the parameters, two inputs of the FMU whose value at
//! initialization the tables are built at: `T1` (the nominal torque) and
//! `oilTemperature` (K). The other inputs (T2, referenceSpeed, flange
//! angle and speed) are the run's, which the commands set themselves.
//!
//! Files: a name ending in `.toml` is TOML (tables only group, keys are
//! the names); any other file has one `NAME = VALUE` a line, `#` starts a
//! comment, a value may be quoted. Every value is in SI units, as in the
//! FMU (a module of 4 mm is `module = 0.004`).

use crate::model::param_spec::{
    MAP_TORQUE, OIL_TEMPERATURE, PARAMETERS, ParamAccess, ParamSpec, Range, out_of_range_integer,
    out_of_range_real, range,
};
use crate::model::params::ModelParameters;
use crate::model::range::RealRange;
use std::path::Path;

/// The start value of T1 (the torque the tables are built at): |T1| within
/// the map's torque bound (`ModelParameters::check_ranges`).
const START_TORQUE: RealRange = range(-1.0e7, 1.0e7, MAP_TORQUE.reason);

/// The inputs settable by name (module docs): their value at initialization.
pub static INPUTS: &[ParamSpec] = &[
    ParamSpec {
        name: "T1",
        description: "Pinion torque at which the load and EHL tables are built (the start value of the FMU's input T1)",
        unit: Some("N.m"),
        display_unit: None,
        range: Range::Real(START_TORQUE),
        access: ParamAccess::Real {
            get: |p| p.nominal_torque,
            set: |p, v| {
                p.nominal_torque = START_TORQUE.check(v, "T1", Some("N.m"))?;
                Ok(())
            },
        },
    },
    ParamSpec {
        name: "oilTemperature",
        description: "Oil temperature at which the lubricant data and the tables are taken (the start value of the FMU's input oilTemperature)",
        unit: Some("K"),
        display_unit: Some("degC"),
        range: Range::Real(OIL_TEMPERATURE),
        access: ParamAccess::Real {
            get: |p| p.oil_temperature,
            set: |p, v| {
                p.oil_temperature = OIL_TEMPERATURE.check(v, "oilTemperature", Some("K"))?;
                Ok(())
            },
        },
    },
];

/// Inputs of the FMU that no command takes, with the reason.
const RUN_INPUTS: &[(&str, &str)] = &[
    (
        "T2",
        "the commands load the gear with T2 = T1 z2/z1 (the pair in balance)",
    ),
    (
        "referenceSpeed",
        "the commands hold the pinion at their own speed (--speed-rpm, --from-rpm)",
    ),
    ("flangeAngle", "the commands run the gear without a shaft"),
    ("flangeSpeed", "the commands run the gear without a shaft"),
];

/// Every name settable from the command line: the parameters, then `INPUTS`.
pub fn settable() -> impl Iterator<Item = &'static ParamSpec> {
    PARAMETERS.iter().chain(INPUTS.iter())
}

/// The settable row with this name.
pub fn lookup(name: &str) -> Option<&'static ParamSpec> {
    settable().find(|p| p.name == name)
}

/// A value as written: text (from `--set` or a line file, typed by the
/// parameter it is for) or a typed TOML value.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Text(String),
    Integer(i64),
    Float(f64),
    String(String),
    Boolean(bool),
    /// A TOML array, table or date: never a parameter value (its type name).
    Other(&'static str),
}

/// One `NAME = VALUE` and where it was written (for the messages).
#[derive(Clone, Debug, PartialEq)]
pub struct Assignment {
    pub name: String,
    pub value: Value,
    /// `--set module=4`, `pair.txt:3` or `pair.toml`.
    pub origin: String,
}

/// A parameter that cannot be set: where it was written and why.
#[derive(Clone, Debug, PartialEq)]
pub struct SetError {
    pub origin: String,
    pub message: String,
}

impl std::fmt::Display for SetError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.origin, self.message)
    }
}

impl std::error::Error for SetError {}

/// Parses `NAME=VALUE` of `--set`.
pub fn parse_set(text: &str) -> Result<Assignment, SetError> {
    let origin = format!("--set {text}");
    match text.split_once('=') {
        Some((name, value)) if !name.trim().is_empty() => Ok(Assignment {
            name: name.trim().to_string(),
            value: Value::Text(unquote(value.trim()).to_string()),
            origin,
        }),
        _ => Err(SetError {
            origin,
            message: "expected NAME=VALUE, e.g. --set module=0.004 (SI units)".into(),
        }),
    }
}

/// `"text"` or `'text'` without its quotes; anything else as it is.
fn unquote(v: &str) -> &str {
    for q in ['"', '\''] {
        if let Some(inner) = v.strip_prefix(q).and_then(|r| r.strip_suffix(q)) {
            return inner;
        }
    }
    v
}

/// Largest parameter file read \[bytes\]: a parameter set is a few kB; a
/// larger file is not one (and is not read into memory).
pub const MAX_FILE_BYTES: u64 = 1 << 20;

/// Reads a parameter file (module docs: TOML for `.toml`, else one
/// `NAME = VALUE` a line).
pub fn read_file(path: &Path) -> Result<Vec<Assignment>, SetError> {
    let shown = path.display().to_string();
    let fail = |message: String| SetError {
        origin: format!("--params {shown}"),
        message,
    };
    let size = std::fs::metadata(path)
        .map_err(|e| fail(format!("cannot read the file: {e}")))?
        .len();
    if size > MAX_FILE_BYTES {
        return Err(fail(format!(
            "{size} bytes: a parameter file is at most {MAX_FILE_BYTES} bytes"
        )));
    }
    let text =
        std::fs::read_to_string(path).map_err(|e| fail(format!("cannot read the file: {e}")))?;
    if path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("toml"))
    {
        parse_toml(&text, &shown)
    } else {
        parse_lines(&text, &shown)
    }
}

/// The `NAME = VALUE` lines of `text` (`file` names it in the messages).
pub fn parse_lines(text: &str, file: &str) -> Result<Vec<Assignment>, SetError> {
    let mut out: Vec<Assignment> = Vec::new();
    // A byte-order mark (some editors write one) is not part of a name.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    for (i, raw) in text.lines().enumerate() {
        let origin = format!("{file}:{}", i + 1);
        let line = strip_comment(raw).trim();
        if line.is_empty() {
            continue;
        }
        let Some((name, value)) = line.split_once('=') else {
            return Err(SetError {
                origin,
                message: format!("'{line}': expected NAME = VALUE (SI units)"),
            });
        };
        let name = name.trim();
        if name.is_empty() {
            return Err(SetError {
                origin,
                message: format!("'{line}': the name is missing before '='"),
            });
        }
        if let Some(first) = out.iter().find(|a| a.name == name) {
            return Err(SetError {
                origin,
                message: format!(
                    "{name} is set twice in this file (first at {})",
                    first.origin
                ),
            });
        }
        out.push(Assignment {
            name: name.to_string(),
            value: Value::Text(unquote(value.trim()).to_string()),
            origin,
        });
    }
    Ok(out)
}

/// The line without a `#` comment (a `#` inside quotes stays).
fn strip_comment(line: &str) -> &str {
    let mut quote = None;
    for (i, c) in line.char_indices() {
        match (quote, c) {
            (None, '"' | '\'') => quote = Some(c),
            (Some(q), _) if c == q => quote = None,
            (None, '#') => return &line[..i],
            _ => {}
        }
    }
    line
}

/// The keys of a TOML document as assignments; tables only group (their
/// keys are the names), a name in two tables is an error.
pub fn parse_toml(text: &str, file: &str) -> Result<Vec<Assignment>, SetError> {
    let table: toml::Table = toml::from_str(text).map_err(|e| SetError {
        origin: file.to_string(),
        message: format!("not valid TOML: {}", e.message()),
    })?;
    let mut out = Vec::new();
    flatten(&table, file, "", &mut out)?;
    Ok(out)
}

fn flatten(
    table: &toml::Table,
    file: &str,
    prefix: &str,
    out: &mut Vec<Assignment>,
) -> Result<(), SetError> {
    for (key, value) in table {
        let path = if prefix.is_empty() {
            key.clone()
        } else {
            format!("{prefix}.{key}")
        };
        let value = match value {
            toml::Value::Table(t) => {
                flatten(t, file, &path, out)?;
                continue;
            }
            toml::Value::Integer(i) => Value::Integer(*i),
            toml::Value::Float(f) => Value::Float(*f),
            toml::Value::String(s) => Value::String(s.clone()),
            toml::Value::Boolean(b) => Value::Boolean(*b),
            toml::Value::Array(_) => Value::Other("an array"),
            toml::Value::Datetime(_) => Value::Other("a date"),
        };
        let origin = format!("{file} ({path})");
        if let Some(first) = out.iter().find(|a| &a.name == key) {
            return Err(SetError {
                origin,
                message: format!(
                    "{key} is set twice in this file (first as {})",
                    first.origin
                ),
            });
        }
        out.push(Assignment {
            name: key.clone(),
            value,
            origin,
        });
    }
    Ok(())
}

/// The settable names nearest to `name` (a misspelling, another case, a
/// missing index), best first, at most `n`.
pub fn nearest_names(name: &str, n: usize) -> Vec<&'static str> {
    let lower = name.to_ascii_lowercase();
    let mut scored: Vec<(usize, &'static str)> = settable()
        .filter_map(|p| {
            let candidate = p.name.to_ascii_lowercase();
            let distance = strsim::levenshtein(&lower, &candidate);
            // Case only, or a prefix (profileShift -> profileShift1, 2):
            // nearest; else an edit distance of about a third of the name.
            let score = if candidate == lower {
                0
            } else if candidate.starts_with(&lower) && lower.len() >= 3 {
                1
            } else if distance <= (candidate.len().max(lower.len()) / 3).max(2) {
                1 + distance
            } else {
                return None;
            };
            Some((score, p.name))
        })
        .collect();
    scored.sort();
    scored.into_iter().take(n).map(|(_, name)| name).collect()
}

/// The message for a name that is not settable.
fn unknown_name(name: &str) -> String {
    if let Some((_, why)) = RUN_INPUTS.iter().find(|(n, _)| *n == name) {
        return format!("{name} is an input of the FMU that the commands do not take: {why}");
    }
    let near = nearest_names(name, 3);
    let hint = if near.is_empty() {
        String::new()
    } else {
        format!("; did you mean {}?", near.join(", "))
    };
    format!("unknown parameter '{name}'{hint} (`gearpair params` lists every name)")
}

/// The unit hint of a row for a message: " [m]" or "".
fn unit_hint(spec: &ParamSpec) -> String {
    spec.unit
        .map(|u| format!(" (SI unit: {u})"))
        .unwrap_or_default()
}

/// Sets one parameter by its row's checked setter (the checks and messages
/// of fmi2SetReal / SetInteger / SetString).
fn set_value(p: &mut ModelParameters, spec: &ParamSpec, value: &Value) -> Result<(), String> {
    let name = spec.name;
    let kind = |v: &Value| match v {
        Value::Text(_) => "text",
        Value::Integer(_) => "an integer",
        Value::Float(_) => "a number",
        Value::String(_) => "a string",
        Value::Boolean(_) => "a boolean",
        Value::Other(k) => k,
    };
    match spec.access {
        ParamAccess::Real { set, .. } => {
            let x = match value {
                Value::Text(t) => t
                    .parse::<f64>()
                    .map_err(|_| format!("{name} = '{t}' is not a number{}", unit_hint(spec)))?,
                Value::Integer(i) => *i as f64,
                Value::Float(f) => *f,
                other => {
                    return Err(format!(
                        "{name} is a Real parameter: a number is required, not {}",
                        kind(other)
                    ));
                }
            };
            if !x.is_finite() {
                return Err(format!(
                    "{name} = {x} is not allowed: a finite number is required"
                ));
            }
            set(p, x).map_err(|allowed| {
                let hint = spec
                    .unit_hint(p, x)
                    .map(|h| format!("; {h}"))
                    .unwrap_or_else(|| unit_hint(spec));
                format!("{}{hint}", out_of_range_real(name, x, &allowed))
            })
        }
        ParamAccess::Integer { set, .. } => {
            let n = match value {
                Value::Text(t) => t
                    .parse::<i32>()
                    .map_err(|_| format!("{name} = '{t}' is not an integer"))?,
                Value::Integer(i) => i32::try_from(*i)
                    .map_err(|_| format!("{name} = {i} is outside the 32-bit integers"))?,
                other => {
                    return Err(format!(
                        "{name} is an Integer parameter: an integer is required, not {}",
                        kind(other)
                    ));
                }
            };
            set(p, n).map_err(|allowed| out_of_range_integer(name, n, &allowed))
        }
        ParamAccess::String { set, .. } => {
            let text = match value {
                Value::Text(t) | Value::String(t) => t.as_str(),
                other => {
                    return Err(format!(
                        "{name} is a String parameter: a string is required, not {}",
                        kind(other)
                    ));
                }
            };
            set(p, text).map_err(|allowed| format!("{name} = '{text}' is not allowed: {allowed}"))
        }
    }
}

/// Applies the assignments in order (a later one wins) to `p`; the first
/// that fails is the error, and `p` is then partly set (the caller drops it).
pub fn apply(p: &mut ModelParameters, assignments: &[Assignment]) -> Result<(), SetError> {
    for a in assignments {
        let spec = lookup(&a.name).ok_or_else(|| SetError {
            origin: a.origin.clone(),
            message: unknown_name(&a.name),
        })?;
        set_value(p, spec, &a.value).map_err(|message| SetError {
            origin: a.origin.clone(),
            message,
        })?;
    }
    Ok(())
}

/// A parameter's value in use, as text (SI units).
pub fn value_text(p: &ModelParameters, spec: &ParamSpec) -> String {
    match spec.access {
        ParamAccess::Real { get, .. } => format!("{}", get(p)),
        ParamAccess::Integer { get, .. } => format!("{}", get(p)),
        ParamAccess::String { get, .. } => format!("{:?}", get(p)),
    }
}

/// The FMI type name of a row.
pub fn type_name(spec: &ParamSpec) -> &'static str {
    match spec.access {
        ParamAccess::Real { .. } => "Real",
        ParamAccess::Integer { .. } => "Integer",
        ParamAccess::String { .. } => "String",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn set(p: &mut ModelParameters, text: &str) -> Result<(), SetError> {
        apply(p, &[parse_set(text)?])
    }

    /// A Real, an Integer and a String parameter by name, and the two
    /// inputs; the values land in the fields the FMU's setters write.
    #[test]
    fn sets_every_kind_by_name() {
        let mut p = ModelParameters::default();
        set(&mut p, "module=0.004").unwrap();
        set(&mut p, "z1 = 23").unwrap();
        set(&mut p, "viscosityTable=\"a b.csv\"").unwrap();
        set(&mut p, "T1=150").unwrap();
        set(&mut p, "oilTemperature=343.15").unwrap();
        assert_eq!(p.module, 0.004);
        assert_eq!(p.z1, 23);
        assert_eq!(p.viscosity.table_path, "a b.csv");
        assert_eq!(p.nominal_torque, 150.0);
        assert_eq!(p.oil_temperature, 343.15);
    }

    /// fmi2SetReal's range message (the row's own `allowed` text); NaN is
    /// refused as there; an Integer code outside its set names the set.
    #[test]
    fn bad_values_get_the_fmu_messages() {
        let mut p = ModelParameters::default();
        let e = set(&mut p, "faceWidth=-1").unwrap_err();
        assert!(
            e.message.starts_with(
                "faceWidth = -1 is out of range: allowed is 1e-5 m <= faceWidth <= 2 m"
            ),
            "{e}"
        );
        assert_eq!(e.origin, "--set faceWidth=-1");
        let e = set(&mut p, "tau0=nan").unwrap_err();
        assert!(e.message.contains("a finite number is required"), "{e}");
        let e = set(&mut p, "dampingModel=7").unwrap_err();
        assert!(
            e.message.contains("dampingModel = 7 is out of range"),
            "{e}"
        );
        let e = set(&mut p, "z1=23.5").unwrap_err();
        assert!(e.message.contains("not an integer"), "{e}");
        let e = set(&mut p, "module=4mm").unwrap_err();
        assert!(e.message.contains("not a number (SI unit: m)"), "{e}");
        assert!(parse_set("module").is_err());
        assert_eq!(p, ModelParameters::default(), "nothing stored");
    }

    /// A misspelt name suggests the nearest ones; another case, a missing
    /// index; an input the commands do not take says why.
    #[test]
    fn unknown_names_suggest_the_nearest() {
        assert_eq!(nearest_names("modul", 3)[0], "module");
        assert_eq!(nearest_names("FaceWidth", 3)[0], "faceWidth");
        let near = nearest_names("tipRelief", 3);
        assert!(
            near.contains(&"tipRelief1") && near.contains(&"tipRelief2"),
            "{near:?}"
        );
        let e = set(&mut ModelParameters::default(), "modlue=0.004").unwrap_err();
        assert!(
            e.message
                .contains("unknown parameter 'modlue'; did you mean module"),
            "{e}"
        );
        let e = set(&mut ModelParameters::default(), "T2=600").unwrap_err();
        assert!(e.message.contains("T2 is an input"), "{e}");
        assert!(nearest_names("qqqqqqqq", 3).is_empty());
    }

    /// The line format: comments, blank lines, quotes; line numbers in the
    /// messages; a name twice is an error.
    #[test]
    fn line_files() {
        let a = parse_lines(
            "\u{feff}# the 23/47 pair\r\nz1 = 23   # pinion\n\n module=0.004\nviscosityTable = 'x#y.csv'\n",
            "pair.txt",
        )
        .unwrap();
        let names: Vec<&str> = a.iter().map(|a| a.name.as_str()).collect();
        assert_eq!(names, ["z1", "module", "viscosityTable"]);
        assert_eq!(a[2].value, Value::Text("x#y.csv".into()));
        assert_eq!(a[1].origin, "pair.txt:4");
        let e = parse_lines("z1 = 23\nz1 = 24\n", "f").unwrap_err();
        assert_eq!(e.origin, "f:2");
        let e = parse_lines("z1 23\n", "f").unwrap_err();
        assert!(e.message.contains("expected NAME = VALUE"), "{e}");
    }

    /// TOML: typed values, tables as groups, a float for an Integer refused.
    #[test]
    fn toml_files() {
        let a = parse_toml(
            "z1 = 23\n[geometry]\nmodule = 4e-3\n[lubricant]\nviscosityTable = \"v.csv\"\n",
            "pair.toml",
        )
        .unwrap();
        let mut p = ModelParameters::default();
        apply(&mut p, &a).unwrap();
        assert_eq!((p.z1, p.module), (23, 0.004));
        assert_eq!(p.viscosity.table_path, "v.csv");
        let a = parse_toml("z1 = 23.0\n", "f.toml").unwrap();
        let e = apply(&mut p, &a).unwrap_err();
        assert!(
            e.message.contains("an integer is required, not a number"),
            "{e}"
        );
        assert!(parse_toml("z1 = = 3", "f.toml").is_err());
        let e = parse_toml("[a]\nz1 = 1\n[b]\nz1 = 2\n", "f.toml").unwrap_err();
        assert!(e.message.contains("set twice"), "{e}");
    }

    /// Every row of the specification is settable by its name with its own
    /// value (what a parameter added later gets with no change here).
    #[test]
    fn every_row_round_trips_by_name() {
        let base = ModelParameters::default();
        for spec in settable() {
            let mut p = base.clone();
            let text = value_text(&base, spec);
            let a = Assignment {
                name: spec.name.into(),
                value: Value::Text(unquote(&text).to_string()),
                origin: "test".into(),
            };
            apply(&mut p, &[a]).unwrap_or_else(|e| panic!("{}: {e}", spec.name));
            assert_eq!(value_text(&p, spec), text, "{}", spec.name);
        }
    }
}
