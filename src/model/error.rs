//! The crate's error type: one enum, [`ModelError`], with a typed variant per
//! kind of failure, and the typed errors of the layers it wraps.
//!
//! Each layer returns its own narrow error (`gear` a [`GeometryError`],
//! `lubricant` a [`LubricantError`], `ehl` an [`EhlError`], the EHL damping a
//! [`DampingError`], the mesh table a [`KnotError`] or [`TableError`], the parameter checks a
//! [`ParamError`]); `?` converts each into a [`ModelError`] through `From`.
//! They are defined here, at the bottom of the layers, so that the crate
//! error can hold them without an upward import; `gear`, `lubricant` and
//! `ehl` re-export theirs.
//!
//! **Formatting.** A variant that only wraps a layer's error is transparent
//! (its message is the wrapped error's); a variant that adds context (the
//! EHL failure's contact position, the rejected FMU state) prints the context
//! only and returns the cause from `source()`. [`report`] joins the chain
//! into one line; the FMI layer and the command line call it once, where the
//! message leaves the library.

pub use crate::numerics::periodic::KnotError;
use std::error::Error as StdError;
use std::fmt;

/// A parameter outside its allowed range: names the field (the FMU variable
/// name, docs/fmu.md), the value and the range.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    pub field: &'static str,
    pub value: f64,
    pub allowed: String,
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "parameter {} = {} is out of range: {}",
            self.field,
            super::range::number(self.value),
            self.allowed
        )
    }
}

impl StdError for ParamError {}

/// A geometry (or gear-related) parameter for which the pair cannot work.
/// `field` is the FMU variable name (docs/fmu.md), e.g. "outsideDiameter1".
#[derive(Clone, Debug, PartialEq)]
pub struct GeometryError {
    pub field: &'static str,
    pub value: f64,
    pub reason: String,
}

impl fmt::Display for GeometryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "parameter {} = {} is invalid: {}",
            self.field, self.value, self.reason
        )
    }
}

impl StdError for GeometryError {}

/// The viscosity table file format (`lubricant::table`): its header and
/// the fewest points per isotherm, here because the messages below name them.
/// The header line a table file must start with (FMU `viscosityTable`).
pub const TABLE_HEADER: &str = "temperature_K,pressure_Pa,viscosity_Pa_s";

/// Fewest pressures per isotherm: the PCHIP end slopes use three points.
pub const MIN_POINTS_PER_ISOTHERM: usize = 3;

/// What is wrong with a viscosity table file.
#[derive(Clone, Debug, PartialEq)]
pub enum TableProblem {
    /// The file does not exist (or no path is set).
    Missing,
    /// A relative path found in none of the places it is looked up in
    /// (the FMU's resources folder, then the working directory).
    MissingIn { tried: Vec<String> },
    /// The path is not a regular file (a FIFO, a device, a directory):
    /// reading it could block or never end, so it is not opened for reading.
    NotRegularFile { kind: &'static str },
    /// The file is larger than the limit (`lubricant::table::MAX_TABLE_BYTES`).
    TooLarge { bytes: u64, limit: u64 },
    /// A value outside its physical range (`model::table_data`).
    OutOfRange {
        column: &'static str,
        value: f64,
        allowed: String,
    },
    /// Stored table data (an FMU state) that are not a valid table.
    Stored(String),
    /// The file exists but cannot be read as UTF-8 text (the I/O error).
    Unreadable(String),
    /// No header line (the file is empty or holds only comments).
    NoHeader,
    /// The first line is not [`TABLE_HEADER`].
    BadHeader { found: String },
    /// A data line does not hold exactly three comma-separated fields.
    FieldCount { found: usize },
    /// A field is not a finite number.
    NotANumber { column: &'static str, text: String },
    /// A temperature at or below 0 K.
    NonPositiveTemperature(f64),
    /// A negative (gauge) pressure.
    NegativePressure(f64),
    /// A viscosity at or below 0 Pa s.
    NonPositiveViscosity(f64),
    /// Within one isotherm, a pressure not above the previous one.
    NonMonotonicPressure {
        temperature: f64,
        pressure: f64,
        previous: f64,
        previous_line: usize,
    },
    /// An isotherm with fewer than [`MIN_POINTS_PER_ISOTHERM`] points (`line`
    /// of the error is its first row), or a file without data rows (count 0).
    TooFewPoints { temperature: f64, count: usize },
    /// The oil temperature lies outside the table's temperatures.
    TemperatureOutside {
        temperature: f64,
        lowest: f64,
        highest: f64,
    },
}

impl fmt::Display for TableProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TableProblem::Missing => write!(f, "the file does not exist"),
            TableProblem::MissingIn { tried } => write!(
                f,
                "the file does not exist; looked for it at {}",
                tried.join(", then ")
            ),
            TableProblem::NotRegularFile { kind } => write!(
                f,
                "not a regular file but {kind}: a table must be a regular file (a FIFO or a device could block or never end)"
            ),
            TableProblem::TooLarge { bytes, limit } => write!(
                f,
                "the file has {bytes} bytes or more, beyond the limit of {limit} bytes for a viscosity table"
            ),
            TableProblem::OutOfRange {
                column,
                value,
                allowed,
            } => write!(
                f,
                "{column} = {} is out of range: {allowed}",
                super::range::number(*value)
            ),
            TableProblem::Stored(what) => write!(f, "the stored table is invalid: {what}"),
            TableProblem::Unreadable(e) => write!(f, "cannot read the file: {e}"),
            TableProblem::NoHeader => write!(
                f,
                "no header line: the file must start with '{TABLE_HEADER}'"
            ),
            TableProblem::BadHeader { found } => {
                write!(f, "the header is '{found}', expected '{TABLE_HEADER}'")
            }
            TableProblem::FieldCount { found } => write!(
                f,
                "{found} comma-separated fields, expected 3 (temperature_K, pressure_Pa, viscosity_Pa_s)"
            ),
            TableProblem::NotANumber { column, text } => {
                write!(f, "{column} = '{text}' is not a finite number")
            }
            TableProblem::NonPositiveTemperature(t) => {
                write!(
                    f,
                    "non-positive temperature {t} K (absolute temperature expected)"
                )
            }
            TableProblem::NegativePressure(p) => {
                write!(f, "negative pressure {p} Pa (gauge pressure >= 0 expected)")
            }
            TableProblem::NonPositiveViscosity(v) => {
                write!(f, "non-positive viscosity {v} Pa s")
            }
            TableProblem::NonMonotonicPressure {
                temperature,
                pressure,
                previous,
                previous_line,
            } => write!(
                f,
                "non-monotonic pressure: {pressure} Pa at {temperature} K is not above the \
                 previous pressure {previous} Pa of that temperature (line {previous_line}); \
                 pressures must rise strictly within each temperature"
            ),
            TableProblem::TooFewPoints { temperature, count } if *count == 0 => write!(
                f,
                "too few points: no data rows (temperature {temperature})"
            ),
            TableProblem::TooFewPoints { temperature, count } => write!(
                f,
                "too few points: temperature {temperature} K has {count} pressure(s), at least \
                 {MIN_POINTS_PER_ISOTHERM} are needed"
            ),
            TableProblem::TemperatureOutside {
                temperature,
                lowest,
                highest,
            } => write!(
                f,
                "oil temperature {temperature} K is outside the table's temperatures \
                 {lowest}..{highest} K"
            ),
        }
    }
}

/// A viscosity table that cannot be used: the file, the line (1-based; none
/// for problems of the whole file) and the problem.
#[derive(Clone, Debug, PartialEq)]
pub struct ViscosityTableError {
    pub path: String,
    pub line: Option<usize>,
    pub problem: TableProblem,
}

impl fmt::Display for ViscosityTableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(line) => write!(
                f,
                "viscosityTable '{}', line {line}: {}",
                self.path, self.problem
            ),
            None => write!(f, "viscosityTable '{}': {}", self.path, self.problem),
        }
    }
}

impl StdError for ViscosityTableError {}

/// A lubricant that cannot be built: a parameter outside its range, or a
/// viscosity table that cannot be used.
#[derive(Clone, Debug, PartialEq)]
pub enum LubricantError {
    /// `field` is the FMU variable name (docs/fmu.md) of the offending parameter.
    Parameter {
        field: &'static str,
        value: f64,
        allowed: String,
    },
    /// The `viscosityTable` file: which file, which line, what is wrong.
    Table(ViscosityTableError),
}

impl LubricantError {
    /// The FMU variable the error is about.
    pub fn field(&self) -> &'static str {
        match self {
            LubricantError::Parameter { field, .. } => field,
            LubricantError::Table(_) => "viscosityTable",
        }
    }
}

impl fmt::Display for LubricantError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LubricantError::Parameter {
                field,
                value,
                allowed,
            } => write!(
                f,
                "lubricant parameter {field} = {value} is out of range: {allowed}"
            ),
            LubricantError::Table(e) => write!(f, "{e}"),
        }
    }
}

impl StdError for LubricantError {
    fn source(&self) -> Option<&(dyn StdError + 'static)> {
        match self {
            LubricantError::Parameter { .. } => None,
            // Transparent: the message is the table error's own, so its
            // cause (none) is ours; a chain printer shows it once.
            LubricantError::Table(e) => e.source(),
        }
    }
}

impl From<ViscosityTableError> for LubricantError {
    fn from(e: ViscosityTableError) -> Self {
        LubricantError::Table(e)
    }
}

/// Why an EHL solve gave no answer.
#[derive(Clone, Debug, PartialEq)]
pub enum EhlError {
    /// An input outside its range.
    InvalidInput {
        field: &'static str,
        value: f64,
        allowed: String,
    },
    /// The lubricant could not be built.
    Lubricant(LubricantError),
    /// Newton did not reach the tolerances within the iteration limit.
    NotConverged {
        iterations: usize,
        residual: f64,
        load_error: f64,
    },
    /// A tooth pass used up its work budget (Newton iterations on its
    /// a-priori grid, over all its retries; `mesh::damping::pass_work_budget`)
    /// before it reached its end.
    WorkBudget { work: usize, budget: usize },
}

impl fmt::Display for EhlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EhlError::InvalidInput {
                field,
                value,
                allowed,
            } => {
                write!(f, "EHL input {field} = {value} is out of range: {allowed}")
            }
            EhlError::Lubricant(e) => write!(f, "{e}"),
            EhlError::NotConverged {
                iterations,
                residual,
                load_error,
            } => write!(
                f,
                "EHL solve did not converge after {iterations} iterations (residual {residual:.3e}, load error {load_error:.3e})"
            ),
            EhlError::WorkBudget { work, budget } => write!(
                f,
                "the tooth pass's retries used up its work budget ({work} of {budget} Newton \
                 iterations on its a-priori grid) without converging"
            ),
        }
    }
}

impl StdError for EhlError {}

impl From<LubricantError> for EhlError {
    fn from(e: LubricantError) -> Self {
        EhlError::Lubricant(e)
    }
}

/// Failure of the EHL damping tables.
#[derive(Clone, Debug, PartialEq)]
pub enum DampingError {
    /// A parameter makes the EHL damping impossible (names it).
    Parameter {
        field: &'static str,
        value: f64,
        reason: String,
    },
    /// The EHL solver failed at a contact position s along the LOA \[m\],
    /// on a grid of `nodes` nodes (the finest the pass reached).
    Ehl {
        position: f64,
        source: Box<EhlError>,
        nodes: usize,
    },
    /// A failure of the implementation, not of an input (a worker thread
    /// that panicked, a table the map built itself that is inconsistent).
    Internal(String),
    /// The tables would need more work or memory than their budget
    /// (`mesh::operating_map::MapCost`); the message names the parameters.
    Budget { message: String },
}

impl fmt::Display for DampingError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DampingError::Parameter {
                field,
                value,
                reason,
            } => {
                write!(
                    f,
                    "parameter {field} = {value} is invalid for the EHL damping: {reason}"
                )
            }
            DampingError::Ehl {
                position, nodes, ..
            } => write!(
                f,
                "EHL solution failed at contact position s = {:.4} mm along the line of action \
                 (on {nodes} grid nodes)",
                position * 1e3
            ),
            DampingError::Internal(reason) => write!(
                f,
                "internal error of the EHL damping ({reason}); please report it; \
                 dampingModel 0 runs without the EHL tables"
            ),
            DampingError::Budget { message } => f.write_str(message),
        }
    }
}

impl StdError for DampingError {
    fn source(&self) -> Option<&(dyn StdError + 'static)> {
        match self {
            DampingError::Parameter { .. }
            | DampingError::Internal(_)
            | DampingError::Budget { .. } => None,
            DampingError::Ehl { source, .. } => Some(source.as_ref()),
        }
    }
}

/// A mesh-cycle table that cannot be used: its knots
/// (`MeshTable::new`), or its consistency with the mesh model
/// (`Dynamics::new`). Phases in \[m\].
#[derive(Clone, Debug, PartialEq)]
pub enum TableError {
    /// The knots do not form a periodic table.
    Knots(KnotError),
    /// The table period differs from the base pitch of the mesh model.
    PeriodMismatch { period: f64, base_pitch: f64 },
    /// A negative stiffness \[N/m\] at a phase.
    NegativeStiffness { phase: f64, stiffness: f64 },
}

impl fmt::Display for TableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("mesh table: ")?;
        match self {
            // The knot error is rendered here in full (no `source()`).
            TableError::Knots(e) => e.fmt(f),
            TableError::PeriodMismatch { period, base_pitch } => {
                write!(
                    f,
                    "period {period} differs from the base pitch {base_pitch}"
                )
            }
            TableError::NegativeStiffness { phase, stiffness } => {
                write!(f, "stiffness {stiffness} at phase {phase} must be >= 0")
            }
        }
    }
}

impl From<KnotError> for TableError {
    fn from(e: KnotError) -> Self {
        TableError::Knots(e)
    }
}

impl From<KnotError> for ModelError {
    fn from(e: KnotError) -> Self {
        ModelError::Table(e.into())
    }
}

impl StdError for TableError {}

/// The crate error.
#[derive(Clone, Debug, PartialEq)]
pub enum ModelError {
    /// A model parameter outside its range.
    Parameter(ParamError),
    /// Gear geometry for which the pair cannot work.
    Geometry(GeometryError),
    /// A lubricant parameter outside its range.
    Lubricant(LubricantError),
    /// An EHL solve outside the damping tables (invalid input, no convergence).
    Ehl(EhlError),
    /// The EHL damping tables (a parameter, or an EHL failure at a position).
    Damping(DampingError),
    /// The mesh-cycle table.
    Table(TableError),
    /// An input (torque, start time) that is NaN or infinite.
    NonFinite { name: &'static str, value: f64 },
    /// FMU-state bytes that cannot be restored (`reason`), with the error
    /// that rejected their content, if any.
    State {
        reason: String,
        source: Option<Box<ModelError>>,
    },
}

impl ModelError {
    /// An FMU state rejected for `reason` (no underlying error).
    pub fn state(reason: impl Into<String>) -> ModelError {
        ModelError::State {
            reason: reason.into(),
            source: None,
        }
    }

    /// An FMU state rejected for `reason` because of `cause`.
    pub fn state_because(reason: impl Into<String>, cause: impl Into<ModelError>) -> ModelError {
        ModelError::State {
            reason: reason.into(),
            source: Some(Box::new(cause.into())),
        }
    }

    /// The FMU variable name of the offending parameter or input, where the
    /// error names one.
    pub fn field(&self) -> Option<&'static str> {
        match self {
            ModelError::Parameter(e) => Some(e.field),
            ModelError::Geometry(e) => Some(e.field),
            ModelError::Lubricant(e) => Some(e.field()),
            ModelError::Ehl(EhlError::InvalidInput { field, .. }) => Some(field),
            ModelError::Ehl(EhlError::Lubricant(e)) => Some(e.field()),
            ModelError::Damping(DampingError::Parameter { field, .. }) => Some(field),
            ModelError::Damping(DampingError::Ehl { source, .. }) => match source.as_ref() {
                EhlError::Lubricant(e) => Some(e.field()),
                _ => None,
            },
            ModelError::NonFinite { name, .. } => Some(name),
            ModelError::State {
                source: Some(e), ..
            } => e.field(),
            _ => None,
        }
    }
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::Parameter(e) => e.fmt(f),
            ModelError::Geometry(e) => e.fmt(f),
            ModelError::Lubricant(e) => e.fmt(f),
            ModelError::Ehl(e) => e.fmt(f),
            ModelError::Damping(e) => e.fmt(f),
            ModelError::Table(e) => e.fmt(f),
            ModelError::NonFinite { name, value } => write!(f, "{name} = {value} must be finite"),
            ModelError::State { reason, .. } => write!(f, "FMU state rejected: {reason}"),
        }
    }
}

impl StdError for ModelError {
    fn source(&self) -> Option<&(dyn StdError + 'static)> {
        match self {
            // Transparent wrappers: the wrapped error's own cause.
            ModelError::Parameter(e) => e.source(),
            ModelError::Geometry(e) => e.source(),
            ModelError::Lubricant(e) => e.source(),
            ModelError::Ehl(e) => e.source(),
            ModelError::Damping(e) => e.source(),
            ModelError::Table(e) => e.source(),
            ModelError::NonFinite { .. } => None,
            ModelError::State { source, .. } => source.as_deref().map(|e| e as &dyn StdError),
        }
    }
}

macro_rules! from_layer_error {
    ($($ty:ident => $variant:ident),* $(,)?) => {
        $(impl From<$ty> for ModelError {
            fn from(e: $ty) -> Self {
                ModelError::$variant(e)
            }
        })*
    };
}

from_layer_error!(
    ParamError => Parameter,
    GeometryError => Geometry,
    LubricantError => Lubricant,
    EhlError => Ehl,
    DampingError => Damping,
    TableError => Table,
);

/// The whole chain of `error` in one line: its message, then each
/// `source()` after ": ". The one place an error becomes text (FMI log
/// messages, command-line diagnostics).
pub fn report(error: &dyn StdError) -> String {
    let mut out = error.to_string();
    let mut cause = error.source();
    while let Some(e) = cause {
        out.push_str(": ");
        out.push_str(&e.to_string());
        cause = e.source();
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The EHL failure keeps its cause as `source()`, and `report` prints the
    /// context once and the cause once.
    #[test]
    fn damping_failure_reports_its_cause_once() {
        let cause = EhlError::NotConverged {
            iterations: 40,
            residual: 1e-3,
            load_error: 2e-2,
        };
        let e: ModelError = DampingError::Ehl {
            position: 0.0123,
            source: Box::new(cause.clone()),
            nodes: 129,
        }
        .into();
        let src = e.source().expect("the EHL error is the source");
        assert_eq!(src.to_string(), cause.to_string());
        let text = report(&e);
        assert_eq!(
            text,
            format!(
                "EHL solution failed at contact position s = 12.3000 mm along the line of action \
                 (on 129 grid nodes): {cause}"
            )
        );
        assert_eq!(text.matches("did not converge").count(), 1);
    }

    /// A rejected FMU state names the reason and keeps the rejecting error.
    #[test]
    fn state_error_chains_the_rejecting_error() {
        let e = ModelError::state_because(
            "the mesh model is inconsistent",
            TableError::PeriodMismatch {
                period: 1.0,
                base_pitch: 2.0,
            },
        );
        assert!(matches!(
            e.source().and_then(|s| s.downcast_ref::<ModelError>()),
            Some(ModelError::Table(TableError::PeriodMismatch { .. }))
        ));
        assert_eq!(
            report(&e),
            "FMU state rejected: the mesh model is inconsistent: mesh table: period 1 differs from the base pitch 2"
        );
    }
}
