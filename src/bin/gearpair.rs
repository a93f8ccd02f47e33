//! The `gearpair` command line (docs/cli.md): parses the arguments, builds
//! the model parameters by the FMU's names (`--set`, `--params`, through
//! `gearpair::commands::params`), runs a command of `gearpair::commands`
//! and prints its report: text by default, `--json` for machines (the
//! contract of docs/fmu.md), `--csv` for the sweep's points.
//!
//! Exit status: 0 done (also `--help`, `--version`, and a reader that
//! closed the pipe early), 2 bad arguments or parameters, 1 a run that
//! failed.
//!
//! Adding a command: an `Args` struct, a variant of `Command`, and a match
//! arm that calls the library function and `print`.

use clap::{Args, Parser, Subcommand, ValueEnum};
use gearpair::commands::params::{self, Assignment};
use gearpair::commands::sensitivity::{Input, SensitivityOptions, run_sensitivity};
use gearpair::commands::stiffness::{ReportModel, stiffness_report};
use gearpair::commands::study::{StudyConditions, run_profiles, run_study, run_study_map};
use gearpair::commands::sweep::{Directions, PointStatus, SteadyOptions, SweepConditions};
use gearpair::commands::{Report, ehl};
use gearpair::ehl::{DEFAULT_NODES, EhlError};
use gearpair::model::error::{DampingError, ModelError, report};
use gearpair::model::params::{DampingModel, ModelParameters};
use std::io::{IsTerminal, Write};
use std::path::PathBuf;
use std::process::ExitCode;

/// Exit status for bad arguments (the usual "usage" status, as clap's).
const EXIT_USAGE: u8 = 2;
/// Exit status for a failed run.
const EXIT_FAILURE: u8 = 1;
/// 0 degC in K.
const CELSIUS_OFFSET: f64 = 273.15;

#[derive(Parser)]
#[command(
    name = "gearpair",
    version,
    propagate_version = true,
    about = "Spur gear pair with EHL-derived mesh damping (Li & Kahraman 2011): the model of gearpair.fmu on the command line",
    after_help = "Every command takes the FMU's parameters by name: --set NAME=VALUE (SI units) and \
                  --params FILE; `gearpair params` lists them. Reports are text; --json prints the \
                  JSON of docs/fmu.md. See docs/cli.md."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// The EHL damping ratio over one mesh cycle at an operating point
    Study(StudyArgs),
    /// Path quantities and p, h, eta* profiles along the path of contact
    Profiles(ProfilesArgs),
    /// d ln(zeta) / d ln(x) for the lubricant, inertia and stiffness inputs
    Sensitivity(SensitivityArgs),
    /// Frequency response: the dynamics at steady state over a speed range
    Sweep(SweepArgs),
    /// Tooth compliances along the path and the mesh stiffness at a torque
    Stiffness(StiffnessArgs),
    /// One steady EHL line contact
    Ehl(EhlArgs),
    /// Mesh power loss, efficiency and friction over one mesh cycle, beside ISO/TR 14179-2
    Efficiency(EfficiencyArgs),
    /// The parameters by name: their values in use, types, units and meanings
    #[command(visible_alias = "parameters")]
    Params(ParamsArgs),
}

/// The FMU's parameters by name (every command).
#[derive(Args)]
struct Pair {
    /// Set a parameter of the FMU by its name, in SI units (repeatable),
    /// e.g. --set module=0.004 --set z1=23
    #[arg(
        long = "set",
        value_name = "NAME=VALUE",
        help_heading = "Parameters (the FMU's names, SI units)"
    )]
    set: Vec<String>,
    /// Read parameters from a file: TOML if the name ends in .toml, else
    /// one NAME = VALUE a line (repeatable; the files first, then --set)
    #[arg(
        long = "params",
        value_name = "FILE",
        help_heading = "Parameters (the FMU's names, SI units)"
    )]
    files: Vec<PathBuf>,
}

/// `--json` (every command).
#[derive(Args)]
struct Output {
    /// Print the report as one JSON object (docs/fmu.md) instead of text
    #[arg(long)]
    json: bool,
}

/// The operating point of the EHL commands.
#[derive(Args)]
struct Point {
    /// Pinion speed [rpm] (nominalSpeed)
    #[arg(long, value_name = "RPM", value_parser = finite)]
    speed_rpm: f64,
    /// Pinion torque [N m] (T1)
    #[arg(long, value_name = "NM", value_parser = finite)]
    torque: f64,
    /// Oil temperature [degC] (oilTemperature, in K as a parameter)
    #[arg(long = "oil-temp", value_name = "DEGC", value_parser = finite)]
    oil_temp: f64,
}

/// An EHL damping model (dampingModel 2 or 1).
#[derive(Clone, Copy, ValueEnum)]
enum EhlModel {
    /// LK2011 eq. (10): the damping matrix from each contact's radii (dampingModel 2)
    Full,
    /// LK2011 eq. (11): pitch-point radii (dampingModel 1)
    Pitch,
}

impl EhlModel {
    fn damping_model(self) -> DampingModel {
        match self {
            EhlModel::Full => DampingModel::EhlFull,
            EhlModel::Pitch => DampingModel::EhlPitch,
        }
    }
}

const MODEL_HELP: &str =
    "Damping model; default: the parameter dampingModel (2 = full for the example pair)";

#[derive(Args)]
#[command(allow_negative_numbers = true)]
struct StudyArgs {
    #[command(flatten)]
    point: Point,
    #[arg(long, value_enum, help = MODEL_HELP)]
    model: Option<EhlModel>,
    /// Through the operating map (interpolated) instead of a direct tooth pass
    #[arg(long)]
    map: bool,
    #[command(flatten)]
    pair: Pair,
    #[command(flatten)]
    output: Output,
}

#[derive(Args)]
#[command(allow_negative_numbers = true)]
struct ProfilesArgs {
    #[command(flatten)]
    point: Point,
    #[command(flatten)]
    pair: Pair,
    #[command(flatten)]
    output: Output,
}

#[derive(Args)]
#[command(allow_negative_numbers = true)]
struct SensitivityArgs {
    #[command(flatten)]
    point: Point,
    #[arg(long, value_enum, help = MODEL_HELP)]
    model: Option<EhlModel>,
    /// The inputs, comma-separated (default all): tau0, eta0, alpha1,
    /// alpha2, pt, J, meanMeshStiffness, faceWidth, youngsModulus
    #[arg(long, value_name = "A,B,..", value_delimiter = ',', value_parser = input)]
    inputs: Vec<Input>,
    /// Threads across the initializations (0 = all cores)
    #[arg(long, value_name = "N", default_value_t = 0)]
    threads: usize,
    /// Also zeta at each input's plausible range ends, and all together
    #[arg(long)]
    ranges: bool,
    /// No progress on stderr
    #[arg(long, short)]
    quiet: bool,
    #[command(flatten)]
    pair: Pair,
    #[command(flatten)]
    output: Output,
}

/// The sweep's damping model (dampingModel 0, 1, 2).
#[derive(Clone, Copy, ValueEnum)]
enum SweepModel {
    /// Constant damping ratio --zeta (dampingModel 0)
    Const,
    /// LK2011 eq. (11) (dampingModel 1)
    Pitch,
    /// LK2011 eq. (10) (dampingModel 2)
    Full,
}

#[derive(Clone, Copy, ValueEnum)]
enum DirectionArg {
    Up,
    Down,
    Both,
}

#[derive(Args)]
#[command(allow_negative_numbers = true)]
struct SweepArgs {
    /// First pinion speed [rpm]
    #[arg(long, value_name = "RPM", value_parser = finite)]
    from_rpm: f64,
    /// Last pinion speed [rpm]
    #[arg(long, value_name = "RPM", value_parser = finite)]
    to_rpm: f64,
    /// Number of speeds, evenly spaced
    #[arg(long, value_name = "N")]
    steps: usize,
    /// Pinion torque [N m] (T1)
    #[arg(long, value_name = "NM", value_parser = finite)]
    torque: f64,
    /// Oil temperature [degC] (oilTemperature, in K as a parameter)
    #[arg(long = "oil-temp", value_name = "DEGC", value_parser = finite)]
    oil_temp: f64,
    #[arg(long, value_enum, help = MODEL_HELP)]
    model: Option<SweepModel>,
    /// Damping ratio of --model const (default: the parameter zetaConstant, 0.05)
    #[arg(long, value_name = "ZETA", value_parser = finite)]
    zeta: Option<f64>,
    /// Sweep up, down, or up then down from the up sweep's last state
    #[arg(long, value_enum, default_value = "both")]
    direction: DirectionArg,
    /// Linear tip relief of both gears over the double-contact zone [um]
    /// (0: the parameters' tipRelief1/2)
    #[arg(long, value_name = "UM", default_value_t = 0.0, value_parser = finite)]
    tip_relief: f64,
    /// Threads for the EHL tables (default: all cores; results do not depend on it)
    #[arg(long, value_name = "N")]
    threads: Option<usize>,
    /// Steady-state tolerance (relative distance to the periodic orbit)
    #[arg(long, value_name = "TOL", value_parser = finite)]
    tolerance: Option<f64>,
    /// Cap on the settling mesh cycles of a point
    #[arg(long, value_name = "N")]
    max_cycles: Option<usize>,
    /// Mesh cycles measured after the steady state
    #[arg(long, value_name = "N")]
    measure_cycles: Option<usize>,
    /// The points as CSV
    #[arg(long, conflicts_with = "json")]
    csv: bool,
    /// No progress on stderr
    #[arg(long, short)]
    quiet: bool,
    #[command(flatten)]
    pair: Pair,
    #[command(flatten)]
    output: Output,
}

#[derive(Clone, Copy, ValueEnum)]
enum StiffnessArg {
    /// The refined potential energy method (stiffnessModel 0)
    Pem,
    /// ISO 6336-1 method B (stiffnessModel 1)
    Iso,
    /// The simple potential energy method (stiffnessModel 2)
    Simple,
}

#[derive(Args)]
#[command(allow_negative_numbers = true)]
struct StiffnessArgs {
    /// Pinion torque [N m] (default: the parameter T1, 300 N m)
    #[arg(long, value_name = "NM", value_parser = finite)]
    torque: Option<f64>,
    /// Stiffness model (default: the parameter stiffnessModel, 0 = pem)
    #[arg(long, value_enum)]
    model: Option<StiffnessArg>,
    #[command(flatten)]
    pair: Pair,
    #[command(flatten)]
    output: Output,
}

#[derive(Args)]
#[command(allow_negative_numbers = true)]
struct EhlArgs {
    /// Load per unit length [N/m]
    #[arg(long, value_name = "N_PER_M", value_parser = finite)]
    load: f64,
    /// Reduced radius of curvature [m]
    #[arg(long, value_name = "M", value_parser = finite)]
    radius: f64,
    /// Entrainment speed (u1 + u2)/2 [m/s]
    #[arg(long, value_name = "M_PER_S", value_parser = finite)]
    rolling_speed: f64,
    /// Sliding speed u1 - u2 [m/s]
    #[arg(long, value_name = "M_PER_S", default_value_t = 0.0, value_parser = finite)]
    sliding_speed: f64,
    /// Oil temperature [degC] (default: the parameter oilTemperature, 50 degC)
    #[arg(long = "oil-temp", value_name = "DEGC", value_parser = finite)]
    oil_temp: Option<f64>,
    /// Grid nodes of the steady solve
    #[arg(long, value_name = "N", default_value_t = DEFAULT_NODES)]
    nodes: usize,
    /// Contact modulus E' [Pa] (default: E/(1 - nu^2) of youngsModulus, poissonRatio)
    #[arg(long, value_name = "PA", value_parser = finite)]
    e_prime: Option<f64>,
    /// Eyring stress [Pa] (the parameter tau0)
    #[arg(long, value_name = "PA", value_parser = finite)]
    tau0: Option<f64>,
    #[command(flatten)]
    pair: Pair,
    #[command(flatten)]
    output: Output,
}

#[derive(Args)]
#[command(allow_negative_numbers = true)]
struct EfficiencyArgs {
    #[command(flatten)]
    point: Point,
    #[command(flatten)]
    pair: Pair,
    #[command(flatten)]
    output: Output,
}

#[derive(Args)]
struct ParamsArgs {
    #[command(flatten)]
    pair: Pair,
    #[command(flatten)]
    output: Output,
}

/// A finite number (NaN and infinities are refused, as by fmi2SetReal).
fn finite(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err("not a finite number".into()),
        Err(e) => Err(e.to_string()),
    }
}

fn input(text: &str) -> Result<Input, String> {
    Input::from_name(text.trim()).ok_or_else(|| {
        let names: Vec<&str> = Input::ALL.iter().map(|i| i.name()).collect();
        format!("unknown input '{text}' ({})", names.join(", "))
    })
}

/// Why a command stopped.
enum Fail {
    /// Bad arguments or parameters (exit 2).
    Usage(String),
    /// A run that failed (exit 1).
    Run(String),
}

impl From<params::SetError> for Fail {
    fn from(e: params::SetError) -> Self {
        Fail::Usage(e.to_string())
    }
}

/// A model error: an argument's fault (a parameter out of range, bad
/// geometry, a lubricant outside its data, an invalid EHL input) exits 2,
/// a solve that fails exits 1.
fn model_fail(e: &ModelError) -> Fail {
    match e {
        ModelError::Parameter(_)
        | ModelError::Geometry(_)
        | ModelError::Lubricant(_)
        | ModelError::Damping(DampingError::Parameter { .. })
        | ModelError::Ehl(EhlError::InvalidInput { .. }) => Fail::Usage(report(e)),
        _ => Fail::Run(report(e)),
    }
}

/// A parameter that the command sets from one of its options: (the
/// option was given, the parameter's name, the option).
type Owned = (bool, &'static str, &'static str);

impl Pair {
    /// The parameters: the LK2011 example pair (`ModelParameters::default`),
    /// then the files in order, then `--set` in order (a later value wins).
    /// A `--set` of a parameter in `owned` (one the command sets from an
    /// option that was given) is refused: one value, one place.
    fn resolve(&self, owned: &[Owned]) -> Result<(ModelParameters, Vec<Assignment>), Fail> {
        let mut all = Vec::new();
        for file in &self.files {
            all.extend(params::read_file(file)?);
        }
        for text in &self.set {
            let a = params::parse_set(text)?;
            if let Some((_, name, option)) = owned.iter().find(|o| o.0 && o.1 == a.name) {
                return Err(Fail::Usage(format!(
                    "{}: {name} is given by {option}; remove the --set",
                    a.origin
                )));
            }
            all.push(a);
        }
        let mut p = ModelParameters::default();
        params::apply(&mut p, &all)?;
        Ok((p, all))
    }
}

/// The parameters the operating point sets.
const POINT_OWNS: [Owned; 3] = [
    (true, "nominalSpeed", "--speed-rpm"),
    (true, "T1", "--torque"),
    (true, "oilTemperature", "--oil-temp"),
];

impl Point {
    fn conditions(&self, model: DampingModel) -> Result<StudyConditions, Fail> {
        if self.speed_rpm <= 0.0 {
            return Err(Fail::Usage(format!(
                "--speed-rpm = {}: the EHL damping needs a positive pinion speed",
                self.speed_rpm
            )));
        }
        if self.torque <= 0.0 {
            return Err(Fail::Usage(format!(
                "--torque = {}: the study needs a positive (driving) pinion torque",
                self.torque
            )));
        }
        Ok(StudyConditions {
            speed_rpm: self.speed_rpm,
            torque_nm: self.torque,
            oil_temp_c: self.oil_temp,
            model,
        })
    }
}

/// Writes `text` on stdout; a reader that closed the pipe (`| head`) ends
/// the output quietly.
fn write_stdout(text: &str) -> Result<(), Fail> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(Fail::Run(format!("cannot write the output: {e}"))),
    }
}

/// Prints a report: one JSON line with `--json`, else its text.
fn print<R: Report>(report: &R, output: &Output) -> Result<(), Fail> {
    let text = if output.json {
        let mut t = serde_json::to_string(report)
            .map_err(|e| Fail::Run(format!("cannot write JSON: {e}")))?;
        t.push('\n');
        t
    } else {
        report.text()
    };
    write_stdout(&text)
}

/// A progress line on stderr: on a terminal one updating line, else a
/// line each (a closed stderr is ignored).
struct Progress {
    command: &'static str,
    quiet: bool,
    terminal: bool,
}

impl Progress {
    fn new(command: &'static str, quiet: bool) -> Self {
        Progress {
            command,
            quiet,
            terminal: std::io::stderr().is_terminal(),
        }
    }
    fn line(&self, text: &str) {
        if self.quiet {
            return;
        }
        let mut err = std::io::stderr().lock();
        let _ = if self.terminal {
            write!(err, "\r\x1b[2Kgearpair {}: {text}", self.command)
        } else {
            writeln!(err, "gearpair {}: {text}", self.command)
        };
    }
    fn end(&self) {
        if self.terminal && !self.quiet {
            let _ = writeln!(std::io::stderr());
        }
    }
}

fn study(a: &StudyArgs) -> Result<(), Fail> {
    let owned = [
        &POINT_OWNS[..],
        &[(a.model.is_some(), "dampingModel", "--model")],
    ]
    .concat();
    let (base, _) = a.pair.resolve(&owned)?;
    let model = a.model.map_or(base.damping_model, EhlModel::damping_model);
    let c = a.point.conditions(model)?;
    let r = if a.map {
        run_study_map(&base, &c)
    } else {
        run_study(&base, &c)
    };
    print(&r.map_err(|e| model_fail(&e))?, &a.output)
}

fn profiles(a: &ProfilesArgs) -> Result<(), Fail> {
    let (base, _) = a.pair.resolve(&POINT_OWNS)?;
    let c = a.point.conditions(DampingModel::EhlPitch)?;
    print(
        &run_profiles(&base, &c).map_err(|e| model_fail(&e))?,
        &a.output,
    )
}

fn sensitivity(a: &SensitivityArgs) -> Result<(), Fail> {
    let owned = [
        &POINT_OWNS[..],
        &[(a.model.is_some(), "dampingModel", "--model")],
    ]
    .concat();
    let (base, _) = a.pair.resolve(&owned)?;
    let model = a.model.map_or(base.damping_model, EhlModel::damping_model);
    let c = a.point.conditions(model)?;
    let options = SensitivityOptions {
        inputs: if a.inputs.is_empty() {
            Input::ALL.to_vec()
        } else {
            a.inputs.clone()
        },
        threads: a.threads,
        ranges: a.ranges,
    };
    let progress = Progress::new("sensitivity", a.quiet);
    let r = run_sensitivity(&base, &c, &options, &|done, total| {
        progress.line(&format!("{done}/{total} initializations"))
    });
    progress.end();
    let r = r.map_err(|e| match &e {
        gearpair::commands::sensitivity::SensitivityError::Model(m) => model_fail(m),
        _ => Fail::Run(report(&e)),
    })?;
    print(&r, &a.output)
}

fn sweep(a: &SweepArgs) -> Result<(), Fail> {
    let owned = [
        (true, "nominalSpeed", "--from-rpm, --to-rpm"),
        (true, "T1", "--torque"),
        (true, "oilTemperature", "--oil-temp"),
        (
            true,
            "driveMode",
            "the sweep (each speed is held: driveMode 1)",
        ),
        (a.model.is_some(), "dampingModel", "--model"),
        (a.zeta.is_some(), "zetaConstant", "--zeta"),
    ];
    let (base, _) = a.pair.resolve(&owned)?;
    let model = match a.model {
        None => base.damping_model,
        Some(SweepModel::Const) => DampingModel::ConstantZeta,
        Some(SweepModel::Pitch) => DampingModel::EhlPitch,
        Some(SweepModel::Full) => DampingModel::EhlFull,
    };
    if a.zeta.is_some() && model != DampingModel::ConstantZeta {
        return Err(Fail::Usage(
            "--zeta applies to --model const (dampingModel 0) only".into(),
        ));
    }
    let defaults = SteadyOptions::default();
    let c = SweepConditions {
        from_rpm: a.from_rpm,
        to_rpm: a.to_rpm,
        steps: a.steps,
        torque_nm: a.torque,
        oil_temp_c: a.oil_temp,
        model,
        zeta: a.zeta.unwrap_or(base.zeta_constant),
        directions: match a.direction {
            DirectionArg::Up => Directions::Up,
            DirectionArg::Down => Directions::Down,
            DirectionArg::Both => Directions::Both,
        },
        tip_relief: a.tip_relief * 1e-6,
        steady: SteadyOptions {
            tolerance: a.tolerance.unwrap_or(defaults.tolerance),
            max_cycles: a.max_cycles.unwrap_or(defaults.max_cycles),
            measure_cycles: a.measure_cycles.unwrap_or(defaults.measure_cycles),
            ..defaults
        },
        threads: a
            .threads
            .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get())),
        base,
    };
    c.validate().map_err(Fail::Usage)?;
    let progress = Progress::new("sweep", a.quiet);
    let report = gearpair::commands::sweep::run_sweep(&c, &|done, total, p| {
        let status = match (&p.status, &p.error) {
            (PointStatus::Steady, _) => format!("steady after {} cycles", p.settle_cycles),
            (_, Some(e)) => e.clone(),
            (s, None) => format!("{s:?}"),
        };
        progress.line(&format!(
            "{done}/{total} {} {:.0} rpm: {status}",
            p.direction.name(),
            p.speed_rpm
        ));
    });
    progress.end();
    let report = report.map_err(|e| model_fail(&e))?;
    let failed = report
        .points
        .iter()
        .filter(|p| p.status == PointStatus::Failed)
        .count();
    if failed > 0 {
        let _ = writeln!(
            std::io::stderr(),
            "gearpair sweep: {failed} point(s) failed (see their \"error\")"
        );
    }
    if a.csv {
        write_stdout(&gearpair::commands::sweep::to_csv(&report))
    } else {
        print(&report, &a.output)
    }
}

fn stiffness(a: &StiffnessArgs) -> Result<(), Fail> {
    let owned = [
        (a.torque.is_some(), "T1", "--torque"),
        (a.model.is_some(), "stiffnessModel", "--model"),
    ];
    let (base, _) = a.pair.resolve(&owned)?;
    let model = match a.model {
        None => ReportModel::of(base.stiffness_model),
        Some(StiffnessArg::Pem) => ReportModel::Pem,
        Some(StiffnessArg::Iso) => ReportModel::Iso,
        Some(StiffnessArg::Simple) => ReportModel::Simple,
    };
    let torque = a.torque.unwrap_or(base.nominal_torque);
    let r = stiffness_report(&base, torque, model).map_err(|e| Fail::Usage(report(&e)))?;
    print(&r, &a.output)
}

fn ehl_command(a: &EhlArgs) -> Result<(), Fail> {
    let owned = [
        (a.oil_temp.is_some(), "oilTemperature", "--oil-temp"),
        (a.tau0.is_some(), "tau0", "--tau0"),
    ];
    let (mut base, _) = a.pair.resolve(&owned)?;
    // The options through the parameters' own setters (their range checks).
    let mut options = Vec::new();
    if let Some(t) = a.oil_temp {
        options.push(("--oil-temp", "oilTemperature", t + CELSIUS_OFFSET));
    }
    if let Some(t) = a.tau0 {
        options.push(("--tau0", "tau0", t));
    }
    for (option, name, value) in options {
        params::apply(
            &mut base,
            &[Assignment {
                name: name.into(),
                value: params::Value::Float(value),
                origin: option.into(),
            }],
        )?;
    }
    let c = ehl::EhlConditions {
        load: a.load,
        radius: a.radius,
        rolling_speed: a.rolling_speed,
        sliding_speed: a.sliding_speed,
        nodes: a.nodes,
        e_prime: a.e_prime,
    };
    print(
        &ehl::run_ehl(&base, &c).map_err(|e| model_fail(&e))?,
        &a.output,
    )
}

/// `gearpair params`: every settable name with its value in use.
#[derive(serde::Serialize)]
struct ParamsReport {
    parameters: Vec<ParamRow>,
}

#[derive(serde::Serialize)]
struct ParamRow {
    name: &'static str,
    #[serde(rename = "type")]
    kind: &'static str,
    unit: Option<&'static str>,
    value: serde_json::Value,
    /// Set by --params or --set.
    set: bool,
    description: &'static str,
}

impl Report for ParamsReport {
    fn text(&self) -> String {
        let mut s = String::from(
            "name (* = set here)             value            unit      description\n",
        );
        for r in &self.parameters {
            let value = match &r.value {
                serde_json::Value::String(t) => format!("{t:?}"),
                v => v.to_string(),
            };
            s.push_str(&format!(
                "{:<32} {:<16} {:<9} {}\n",
                format!("{}{}", r.name, if r.set { " *" } else { "" }),
                value,
                r.unit.unwrap_or("-"),
                r.description
            ));
        }
        s
    }
}

/// `gearpair efficiency`: the parameters at the operating point (an EHL
/// damping model: dampingModel 2 unless 1 is set), then
/// `commands::efficiency::run_efficiency`.
fn efficiency(a: &EfficiencyArgs) -> Result<(), Fail> {
    use gearpair::commands::efficiency::{EfficiencyConditions, run_efficiency};
    let (base, _) = a.pair.resolve(&POINT_OWNS)?;
    // The checks of the EHL commands' operating point (speed, torque > 0).
    a.point.conditions(DampingModel::EhlFull)?;
    let c = EfficiencyConditions {
        speed_rpm: a.point.speed_rpm,
        torque_nm: a.point.torque,
        oil_temp_c: a.point.oil_temp,
    };
    print(
        &run_efficiency(&c.apply(&base)).map_err(|e| model_fail(&e))?,
        &a.output,
    )
}

fn params_command(a: &ParamsArgs) -> Result<(), Fail> {
    use gearpair::model::param_spec::ParamAccess;
    let (p, set) = a.pair.resolve(&[])?;
    let parameters = params::settable()
        .map(|spec| ParamRow {
            name: spec.name,
            kind: params::type_name(spec),
            unit: spec.unit,
            value: match spec.access {
                ParamAccess::Real { get, .. } => serde_json::json!(get(&p)),
                ParamAccess::Integer { get, .. } => serde_json::json!(get(&p)),
                ParamAccess::String { get, .. } => serde_json::json!(get(&p)),
            },
            set: set.iter().any(|s| s.name == spec.name),
            description: spec.description,
        })
        .collect();
    print(&ParamsReport { parameters }, &a.output)
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let (name, result) = match &cli.command {
        Command::Study(a) => ("study", study(a)),
        Command::Profiles(a) => ("profiles", profiles(a)),
        Command::Sensitivity(a) => ("sensitivity", sensitivity(a)),
        Command::Sweep(a) => ("sweep", sweep(a)),
        Command::Stiffness(a) => ("stiffness", stiffness(a)),
        Command::Ehl(a) => ("ehl", ehl_command(a)),
        Command::Efficiency(a) => ("efficiency", efficiency(a)),
        Command::Params(a) => ("params", params_command(a)),
    };
    let (code, message) = match result {
        Ok(()) => return ExitCode::SUCCESS,
        Err(Fail::Usage(m)) => (EXIT_USAGE, format!("{m}\nTry 'gearpair {name} --help'.")),
        Err(Fail::Run(m)) => (EXIT_FAILURE, m),
    };
    let _ = writeln!(std::io::stderr(), "gearpair {name}: {message}");
    ExitCode::from(code)
}
