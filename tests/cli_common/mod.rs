//! Running the `gearpair` binary from the command-line tests: one place for
//! the process call and the checks every JSON test makes (a zero exit, one
//! JSON object on stdout).

#![allow(dead_code)] // each test crate uses its own subset

use std::process::{Command, Output};

/// `gearpair ARGS...`, its exit status and both streams.
pub fn gearpair(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gearpair"))
        .args(args)
        .output()
        .expect("run gearpair")
}

/// The stdout of a run that must have succeeded (the exit code and stderr
/// in the failure message otherwise).
pub fn stdout(out: &Output) -> String {
    assert!(
        out.status.success(),
        "exit {:?}: {}",
        out.status.code(),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout.clone()).expect("UTF-8")
}

/// `gearpair ARGS...` that must succeed and print one JSON object.
pub fn json(args: &[&str]) -> serde_json::Value {
    serde_json::from_str(&stdout(&gearpair(args))).expect("one JSON object")
}
