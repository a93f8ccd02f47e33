//! The command-line entry points of the `gearpair` binary (`study`, ...):
//! library functions that take the model parameters (`ModelParameters`,
//! set by name through `params`) and the command's own options, and return
//! a report; the binary parses the arguments and prints the report.
//!
//! A report prints as JSON (`--json`, the contract of docs/fmu.md) or as
//! text for a person ([`Report::text`]).
//!
//! Top layer: builds on everything below.

pub mod efficiency;
pub mod ehl;
pub mod params;
pub mod sensitivity;
pub mod stiffness;
pub mod study;
pub mod sweep;

/// A command's result: serializable for `--json`, and readable as text.
pub trait Report: serde::Serialize {
    /// The report for a person: a few aligned lines, display units.
    fn text(&self) -> String;
}
