//! The `gearpair` command line: `gearpair study ...`, `gearpair ehl ...` (FMU.md).
//!
//! Subcommands:
//! - `study --speed-rpm N --torque T --oil-temp C [--model full|pitch] --json`:
//!   the EHL damping over one mesh cycle (FMU.md "The damping study command");
//! - `profiles --speed-rpm N --torque T --oil-temp C --json`: the contact-point
//!   study (path quantities and p, h, eta* snapshots) behind LK2011's
//!   contact-point figure.
//!
//! Bad arguments exit with status 2 and a message on stderr; a model failure
//! (e.g. an EHL solve that does not converge) exits with status 1.

use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("study") => study_command(&args[1..], false),
        Some("profiles") => study_command(&args[1..], true),
        Some(other) => {
            eprintln!("gearpair: unknown subcommand '{other}' (expected: study, profiles)");
            ExitCode::from(2)
        }
        None => {
            eprintln!(
                "usage: gearpair study --speed-rpm N --torque T --oil-temp C [--model full|pitch] --json\n       \
                 gearpair profiles --speed-rpm N --torque T --oil-temp C --json"
            );
            ExitCode::from(2)
        }
    }
}

/// `gearpair study` / `gearpair profiles`: parses the operating point, runs
/// `gearpair::study::run_study` (or `run_profiles`) and prints the report as
/// one JSON object on stdout.
fn study_command(args: &[String], profiles: bool) -> ExitCode {
    let name = if profiles { "profiles" } else { "study" };
    let conditions = match parse_study_args(args, !profiles) {
        Ok(c) => c,
        Err(msg) => {
            eprintln!("gearpair {name}: {msg}");
            return ExitCode::from(2);
        }
    };
    let json = if profiles {
        gearpair::study::run_profiles(&conditions).map(|r| serde_json::to_string(&r))
    } else {
        gearpair::study::run_study(&conditions).map(|r| serde_json::to_string(&r))
    };
    match json {
        Ok(Ok(text)) => {
            println!("{text}");
            ExitCode::SUCCESS
        }
        Ok(Err(e)) => {
            eprintln!("gearpair {name}: cannot write JSON: {e}");
            ExitCode::from(1)
        }
        Err(e) => {
            eprintln!("gearpair {name}: {e}");
            ExitCode::from(1)
        }
    }
}

/// Parses `--speed-rpm N --torque T --oil-temp C [--model full|pitch] --json`
/// (`--model` only when `allow_model`). Every value must be a finite number;
/// the physical ranges are checked by the model itself.
fn parse_study_args(
    args: &[String],
    allow_model: bool,
) -> Result<gearpair::study::StudyConditions, String> {
    use gearpair::params::DampingModel;
    let (mut speed, mut torque, mut temp) = (None, None, None);
    let mut model = DampingModel::EhlPitch;
    let mut json = false;
    let mut it = args.iter();
    while let Some(flag) = it.next() {
        let mut value = |flag: &str| {
            it.next()
                .ok_or_else(|| format!("{flag} needs a value"))
                .cloned()
        };
        let number = |flag: &str, text: String| -> Result<f64, String> {
            match text.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(format!("{flag} = '{text}' is not a finite number")),
            }
        };
        match flag.as_str() {
            "--speed-rpm" => speed = Some(number(flag, value(flag)?)?),
            "--torque" => torque = Some(number(flag, value(flag)?)?),
            "--oil-temp" => temp = Some(number(flag, value(flag)?)?),
            "--model" if allow_model => {
                model = match value(flag)?.as_str() {
                    "pitch" => DampingModel::EhlPitch,
                    "full" => DampingModel::EhlFull,
                    other => return Err(format!("--model = '{other}': expected full or pitch")),
                }
            }
            "--json" => json = true,
            other => return Err(format!("unknown argument '{other}'")),
        }
    }
    let speed_rpm = speed.ok_or("--speed-rpm is required")?;
    let torque_nm = torque.ok_or("--torque is required")?;
    let oil_temp_c = temp.ok_or("--oil-temp is required")?;
    if !json {
        return Err("--json is required (JSON is the only output format)".into());
    }
    if !(speed_rpm > 0.0) {
        return Err(format!(
            "--speed-rpm = {speed_rpm}: the EHL damping needs a positive pinion speed"
        ));
    }
    if !(torque_nm > 0.0) {
        return Err(format!(
            "--torque = {torque_nm}: the study needs a positive (driving) pinion torque"
        ));
    }
    Ok(gearpair::study::StudyConditions {
        speed_rpm,
        torque_nm,
        oil_temp_c,
        model,
    })
}
