//! Bounded in time and memory for every input (docs/robustness.md,
//! "Bounds fuzz"): each risky case, and a seeded random parameter fuzz,
//! runs in a child process of this test binary with its address space
//! limited to `MEMORY_LIMIT` (setrlimit RLIMIT_AS) and a wall-clock
//! `TIMEOUT`. The parent asserts that every child exits normally within
//! the timeout: no abort (an allocation beyond the limit aborts a Rust
//! process), no hang, no panic, and every assertion of the child held.
//!
//! Each child asserts that every call ends in a legal FMI status (never
//! fmi2Fatal), that a refusal is logged with a message that names the
//! problem, and that afterwards the instance resets and runs (reset,
//! dampingModel 0, initialize, one step).
//!
//! - `bounded_cases_end_in_a_status`: the cases that took a host down or
//!   ran without bound (one child each);
//! - `random_parameter_fuzz_ends_in_a_status`: `RANDOM_CHILDREN` children
//!   of `RANDOM_CALLS` seeded random calls each (random parameters in,
//!   at, just outside and far outside their ranges, NaN and infinities,
//!   random table files, then initialization, random steps and inputs, FMU
//!   state round trips and the reset), seed `GEARPAIR_FUZZ_SEED`;
//! - `long_random_fuzz` (ignored; docs/robustness.md names it): the same
//!   with `GEARPAIR_FUZZ_CHILDREN` children (default 400).

mod fmi_common;
use fmi_common::*;
use gearpair::fmi2::serialize::FmuStateBody;
use gearpair::fmi2::variables::{Causality, VARIABLES, VarType};
use gearpair::model::envelope::{self, Kind};
use gearpair::model::param_spec::Range;
use gearpair::model::params::DampingModel;
use std::ffi::CString;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The child's address space \[bytes\]: 1 GiB. The library, the test
/// harness, two map threads and their malloc arenas fit in a few hundred
/// MB; the allocations that used to abort asked for 4 GB.
const MEMORY_LIMIT: u64 = 1 << 30;
/// Wall-clock limit of one child (a shared 2-core machine; every case
/// ends in a few seconds, most in well under one).
const TIMEOUT: Duration = Duration::from_secs(90);
/// What the child runs: "case:<name>" or "random:<seed>:<calls>".
const CHILD_ENV: &str = "GEARPAIR_BOUNDS_CHILD";
const RANDOM_CHILDREN: u64 = 24;
const RANDOM_CALLS: usize = 130;

// ------------------------------------------------------------ the parent

struct Outcome {
    spec: String,
    ok: bool,
    elapsed: Duration,
    stdout: String,
    stderr: String,
    why: String,
}

fn run_child(spec: &str) -> Outcome {
    let dir = std::env::temp_dir().join(format!(
        "gearpair-bounds-out-{}-{}",
        std::process::id(),
        spec.replace([':', '/'], "_")
    ));
    std::fs::create_dir_all(&dir).unwrap();
    let (out_path, err_path) = (dir.join("stdout"), dir.join("stderr"));
    let mut cmd = Command::new(std::env::current_exe().unwrap());
    cmd.args([
        "--exact",
        "child",
        "--ignored",
        "--nocapture",
        "--test-threads=1",
    ])
    .env(CHILD_ENV, spec)
    .stdin(Stdio::null())
    .stdout(std::fs::File::create(&out_path).unwrap())
    .stderr(std::fs::File::create(&err_path).unwrap());
    // SAFETY: between fork and exec only setrlimit, an async-signal-safe
    // system call, runs.
    unsafe {
        use std::os::unix::process::CommandExt;
        cmd.pre_exec(|| {
            let limit = libc::rlimit {
                rlim_cur: MEMORY_LIMIT,
                rlim_max: MEMORY_LIMIT,
            };
            if libc::setrlimit(libc::RLIMIT_AS, &limit) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            Ok(())
        });
    }
    let start = Instant::now();
    let mut child = cmd.spawn().expect("spawn the child");
    let (ok, why) = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break (
                status.success(),
                format!("exit status {status} (a signal means an abort or a crash)"),
            );
        }
        if start.elapsed() > TIMEOUT {
            child.kill().ok();
            child.wait().ok();
            break (false, format!("no end within {TIMEOUT:?}: killed"));
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let elapsed = start.elapsed();
    let read = |p: &Path| std::fs::read_to_string(p).unwrap_or_default();
    let outcome = Outcome {
        spec: spec.to_string(),
        ok,
        elapsed,
        stdout: read(&out_path),
        stderr: read(&err_path),
        why,
    };
    std::fs::remove_dir_all(&dir).ok();
    outcome
}

fn tail(text: &str, lines: usize) -> String {
    let v: Vec<&str> = text.lines().collect();
    v[v.len().saturating_sub(lines)..].join("\n")
}

fn assert_all_ok(outcomes: &[Outcome]) {
    let failed: Vec<String> = outcomes
        .iter()
        .filter(|o| !o.ok)
        .map(|o| {
            format!(
                "{} after {:.1?}: {}\n--- stdout\n{}\n--- stderr\n{}",
                o.spec,
                o.elapsed,
                o.why,
                tail(&o.stdout, 15),
                tail(&o.stderr, 25)
            )
        })
        .collect();
    assert!(
        failed.is_empty(),
        "{} of {} children failed:\n{}",
        failed.len(),
        outcomes.len(),
        failed.join("\n\n")
    );
}

/// The calls a random child reports ("calls=<n>" on stdout).
fn calls_of(o: &Outcome) -> usize {
    o.stdout
        .lines()
        .find_map(|l| l.split("calls=").nth(1))
        .and_then(|n| n.split_whitespace().next())
        .and_then(|n| n.parse().ok())
        .unwrap_or(0)
}

#[test]
fn bounded_cases_end_in_a_status() {
    let outcomes: Vec<Outcome> = CASES
        .iter()
        .map(|(name, _)| run_child(&format!("case:{name}")))
        .collect();
    for o in &outcomes {
        println!("{:<40} {:>7.2?}", o.spec, o.elapsed);
    }
    assert_all_ok(&outcomes);
}

fn fuzz(children: u64) {
    let seed: u64 = std::env::var("GEARPAIR_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(23);
    let outcomes: Vec<Outcome> = (0..children)
        .map(|k| run_child(&format!("random:{}:{RANDOM_CALLS}", seed.wrapping_add(k))))
        .collect();
    let calls: usize = outcomes.iter().map(calls_of).sum();
    let slowest = outcomes.iter().map(|o| o.elapsed).max().unwrap_or_default();
    println!("seed {seed}: {children} children, {calls} FMI calls, slowest child {slowest:.2?}");
    assert_all_ok(&outcomes);
    assert!(
        calls >= children as usize * RANDOM_CALLS,
        "only {calls} calls made"
    );
}

#[test]
fn random_parameter_fuzz_ends_in_a_status() {
    fuzz(RANDOM_CHILDREN);
}

/// The long fuzz: `GEARPAIR_FUZZ_CHILDREN` (default 400) children of
/// `RANDOM_CALLS` calls, seed `GEARPAIR_FUZZ_SEED` (default 23):
///     GEARPAIR_FUZZ_CHILDREN=2000 cargo test --release --test fmi_bounds_fuzz -- --ignored long_random_fuzz --nocapture
#[test]
#[ignore = "long fuzz (minutes): run by hand, docs/robustness.md"]
fn long_random_fuzz() {
    let n = std::env::var("GEARPAIR_FUZZ_CHILDREN")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(400);
    fuzz(n);
}

/// The child's entry (run by the tests above in a child process, with
/// `CHILD_ENV` naming what to run; by hand without it, one random child).
#[test]
#[ignore = "the child process of the bounds fuzz"]
fn child() {
    let spec = std::env::var(CHILD_ENV).unwrap_or_else(|_| "random:1:130".into());
    let api = Api::load();
    if let Some(name) = spec.strip_prefix("case:") {
        let (_, case) = CASES
            .iter()
            .find(|(n, _)| *n == name)
            .unwrap_or_else(|| panic!("no case {name}"));
        case(&api, &Scratch::new(name));
    } else if let Some(rest) = spec.strip_prefix("random:") {
        let (seed, calls) = rest.split_once(':').unwrap();
        let n = random_child(&api, seed.parse().unwrap(), calls.parse().unwrap());
        println!("calls={n}");
    } else {
        panic!("unknown child spec {spec}");
    }
}

// ------------------------------------------------------------ helpers

/// A scratch directory of one child, removed at the end.
struct Scratch(PathBuf);

impl Scratch {
    fn new(name: &str) -> Scratch {
        let d =
            std::env::temp_dir().join(format!("gearpair-bounds-{}-{}", std::process::id(), name));
        std::fs::create_dir_all(&d).unwrap();
        Scratch(d)
    }
    fn path(&self, name: &str) -> PathBuf {
        self.0.join(name)
    }
    fn write(&self, name: &str, text: &str) -> String {
        let p = self.path(name);
        std::fs::write(&p, text).unwrap();
        p.to_str().unwrap().to_string()
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        std::fs::remove_dir_all(&self.0).ok();
    }
}

/// A valid table: three isotherms of a Barus-like oil (the ATF's eta0 at
/// 25, 50, 75 degC, LK2011 Table 2; alpha 15 1/GPa), 6 pressures to 1 GPa;
/// `slope` scales alpha (a negative one makes the viscosity fall).
fn table_text(slope: f64) -> String {
    let mut t = String::from("temperature_K,pressure_Pa,viscosity_Pa_s\n");
    for (temp, eta0) in [(298.15, 0.0479), (323.15, 0.0178), (348.15, 0.0086)] {
        for k in 0..6 {
            let p = k as f64 * 0.2e9;
            let eta = eta0 * (slope * 15.0e-9 * p).exp();
            t.push_str(&format!("{temp},{p},{eta}\n"));
        }
    }
    t
}

/// The status is legal and not fmi2Fatal; an error was logged by name.
fn legal(i: &Instance, status: Status, what: &str) {
    assert!(
        (OK..=ERROR).contains(&status),
        "{what}: status {status} ({})",
        i.env.last()
    );
    if status == ERROR {
        let line = i.env.messages().last().cloned();
        assert!(
            line.as_ref()
                .is_some_and(|l| l.category == "logStatusError" && !l.message.is_empty()),
            "{what}: fmi2Error without a logStatusError line: {line:?}"
        );
    }
}

/// The instance resets and runs: fmi2Reset, dampingModel 0, initialize,
/// one step.
fn recovers(i: &Instance) {
    assert_eq!(i.reset(), OK, "reset: {}", i.env.last());
    assert_eq!(i.set_integer("dampingModel", 0), OK);
    i.init(None);
    assert_eq!(i.step(0.0, 1e-4), OK, "step after reset: {}", i.env.last());
}

fn expect_error(i: &Instance, status: Status, needles: &[&str]) {
    let msg = i.env.last();
    assert_eq!(status, ERROR, "{msg}");
    for n in needles {
        assert!(msg.contains(n), "'{n}' not in: {msg}");
    }
}

fn init_status(i: &Instance) -> Status {
    assert_eq!(i.setup(0.0, None), OK);
    assert_eq!(i.enter(), OK);
    i.exit()
}

/// Collapses the EHL map's speed and torque axes (and with `temperature`
/// its temperature axis: one pass) to the start values, for a cheap EHL
/// initialization.
fn collapse_map(i: &Instance, temperature: bool) {
    let w = i.real("nominalSpeed");
    let mut ends = vec![
        ("speedMin", w),
        ("speedMax", w),
        ("torqueMin", 300.0),
        ("torqueMax", 300.0),
    ];
    if temperature {
        ends.extend([("oilTemperatureMin", 323.15), ("oilTemperatureMax", 323.15)]);
    }
    for (name, v) in ends {
        assert_eq!(i.set_real(name, v), OK, "{name}: {}", i.env.last());
    }
}

/// A serialized FMU state of `i`, its body changed by `edit` and sealed
/// again with a valid checksum (what a crafted or corrupted-and-fixed
/// state looks like).
fn crafted_state(i: &Instance, edit: impl FnOnce(&mut FmuStateBody<'static>)) -> Vec<u8> {
    let s = i.get_state();
    let bytes = i.serialize(s).unwrap();
    let hash = gearpair::fmi2::serialize::guid_hash();
    let mut body: FmuStateBody<'static> = envelope::open(Kind::FmuState, hash, &bytes).unwrap();
    edit(&mut body);
    envelope::seal(Kind::FmuState, hash, &body).unwrap()
}

// ------------------------------------------------------------ the cases

type Case = fn(&Api, &Scratch);

const CASES: &[(&str, Case)] = &[
    (
        "set_values_that_hung_or_aborted",
        set_values_that_hung_or_aborted,
    ),
    (
        "crafted_state_is_refused_by_name",
        crafted_state_is_refused_by_name,
    ),
    (
        "inverted_range_names_both_ends",
        inverted_range_names_both_ends,
    ),
    ("map_beyond_budget_is_refused", map_beyond_budget_is_refused),
    ("long_step_is_discarded", long_step_is_discarded),
    ("stiff_pair_step_is_discarded", stiff_pair_step_is_discarded),
    ("fifo_table_does_not_block", fifo_table_does_not_block),
    ("device_table_is_refused", device_table_is_refused),
    ("big_table_is_refused", big_table_is_refused),
    ("many_isotherms_parse_fast", many_isotherms_parse_fast),
    ("unphysical_tables", unphysical_tables),
    (
        "table_checked_with_constant_damping",
        table_checked_with_constant_damping,
    ),
    ("unused_table_is_logged", unused_table_is_logged),
    ("table_resolves_in_resources", table_resolves_in_resources),
    ("state_carries_the_table", state_carries_the_table),
    (
        "excursion_lines_are_rate_limited",
        excursion_lines_are_rate_limited,
    ),
    (
        "logging_off_sends_only_errors",
        logging_off_sends_only_errors,
    ),
];

/// The values that made fmi2ExitInitializationMode abort (4 GB allocation)
/// or fmi2DoStep never return are refused by the set, by name.
fn set_values_that_hung_or_aborted(api: &Api, _: &Scratch) {
    let i = Instance::new(api, "values");
    assert_eq!(i.set_integer("dampingModel", 1), OK);
    for (name, x) in [
        ("oilTemperatureMax", 1e12),
        ("youngsModulus", 1e300),
        ("J2", 1e-300),
        ("maxStepMeshFraction", 1e-300),
        ("speedMax", 1e300),
        ("speedMax", 104_720.0),
        ("faceWidth", 1e300),
    ] {
        expect_error(&i, i.set_real(name, x), &[name, "allowed is"]);
    }
    for (name, n) in [("meshSamples", 100_000), ("ehlNodes", 65537)] {
        expect_error(&i, i.set_integer(name, n), &[name, "allowed is"]);
    }
    recovers(&i);
}

/// A state whose parameters were edited outside the FMU (checksum fixed)
/// is refused by fmi2DeSerializeFMUstate, naming the parameter: the
/// oilTemperatureMax = 1e12 that aborted in the map's allocation, and the
/// faceWidth = 1e300 that was reported as "meshSamples".
fn crafted_state_is_refused_by_name(api: &Api, _: &Scratch) {
    let i = Instance::fast(api, "crafted");
    i.init(None);
    let bytes = crafted_state(&i, |b| {
        let p = b.params.to_mut();
        p.damping_model = DampingModel::EhlPitch;
        p.map.oil_temperature_max = 1e12;
    });
    assert!(i.deserialize(&bytes).is_err());
    expect_error(&i, ERROR, &["oilTemperatureMax", "1e12"]);
    let bytes = crafted_state(&i, |b| b.params.to_mut().face_width = 1e300);
    assert!(i.deserialize(&bytes).is_err());
    expect_error(&i, ERROR, &["faceWidth = 1e300"]);
    // The instance itself is untouched and steps.
    assert_eq!(i.step(0.0, 1e-4), OK, "{}", i.env.last());
    recovers(&i);
}

/// speedMin 400 > speedMax 100 rad/s used to give a one-speed map.
fn inverted_range_names_both_ends(api: &Api, _: &Scratch) {
    let i = Instance::new(api, "inverted");
    assert_eq!(i.set_real("speedMin", 400.0), OK);
    assert_eq!(i.set_real("speedMax", 100.0), OK);
    expect_error(&i, init_status(&i), &["speedMin = 400", "speedMax = 100"]);
    recovers(&i);
}

/// ehlNodes 1025 on the default map: refused at once, naming the node count.
fn map_beyond_budget_is_refused(api: &Api, _: &Scratch) {
    let i = Instance::new(api, "budget");
    assert_eq!(i.set_integer("dampingModel", 2), OK);
    assert_eq!(i.set_integer("ehlNodes", 1025), OK);
    let t0 = Instant::now();
    expect_error(&i, init_status(&i), &["ehlNodes = 1025", "budget"]);
    println!("refused in {:.3?}", t0.elapsed());
    recovers(&i);
}

/// A 100 s step (3.3e7 substeps) is discarded before it starts; the last
/// successful time is the step's start.
fn long_step_is_discarded(api: &Api, _: &Scratch) {
    let i = Instance::logging(api, "long-step");
    assert_eq!(i.set_integer("dampingModel", 0), OK);
    i.init(None);
    assert_eq!(i.step(0.0, 100.0), DISCARD, "{}", i.env.last());
    assert_eq!(i.last_successful_time(), Ok(0.0));
    assert!(i.env.contains("fits"), "{}", i.env.last());
    recovers(&i);
}

/// Inertias at the lower end of their range: ~1e8 substeps for 0.1 ms.
fn stiff_pair_step_is_discarded(api: &Api, _: &Scratch) {
    let i = Instance::fast(api, "stiff");
    assert_eq!(i.set_real("J1", 1e-16), OK);
    assert_eq!(i.set_real("J2", 1e-16), OK);
    i.init(None);
    assert_eq!(i.step(0.0, 1e-4), DISCARD);
    assert_eq!(i.last_successful_time(), Ok(0.0));
    recovers(&i);
}

fn table_instance<'a>(api: &'a Api, name: &str, path: &str, damping: i32) -> Instance<'a> {
    let i = Instance::new(api, name);
    assert_eq!(i.set_integer("dampingModel", damping), OK);
    assert_eq!(i.set_integer("viscosityModel", 3), OK);
    assert_eq!(i.set_string("viscosityTable", Some(path)), OK);
    i
}

/// A FIFO without a writer used to block fmi2ExitInitializationMode in
/// open(); now it is refused as not a regular file.
fn fifo_table_does_not_block(api: &Api, s: &Scratch) {
    let fifo = s.path("oil.fifo");
    let c = CString::new(fifo.to_str().unwrap()).unwrap();
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
    let i = table_instance(api, "fifo", fifo.to_str().unwrap(), 0);
    expect_error(&i, init_status(&i), &["FIFO", "oil.fifo"]);
    recovers(&i);
}

/// /dev/zero used to grow to gigabytes.
fn device_table_is_refused(api: &Api, _: &Scratch) {
    let i = table_instance(api, "zero", "/dev/zero", 0);
    expect_error(&i, init_status(&i), &["character device", "/dev/zero"]);
    recovers(&i);
}

/// A file beyond the size limit (8 MiB) is refused before it is read.
fn big_table_is_refused(api: &Api, s: &Scratch) {
    let path = s.path("big.csv");
    let mut f = std::fs::File::create(&path).unwrap();
    f.write_all(table_text(1.0).as_bytes()).unwrap();
    let filler = format!("#{}\n", "x".repeat(1023));
    for _ in 0..(9 * 1024) {
        f.write_all(filler.as_bytes()).unwrap();
    }
    drop(f);
    let i = table_instance(api, "big", path.to_str().unwrap(), 0);
    expect_error(&i, init_status(&i), &["beyond the limit of 8388608 bytes"]);
    recovers(&i);
}

/// 100,000 isotherms of 3 points (7 MB, within the limit) parse in
/// O(n log n): the initialization (dampingModel 0, the table checked)
/// ends within the child's timeout (it took 623 s for 333k isotherms with
/// the quadratic grouping). The time is printed, not asserted.
fn many_isotherms_parse_fast(api: &Api, s: &Scratch) {
    let mut t = String::from("temperature_K,pressure_Pa,viscosity_Pa_s\n");
    for k in 0..100_000 {
        let temp = 200.0 + k as f64 * 0.004;
        for p in ["0", "1e8", "2e8"] {
            t.push_str(&format!("{temp:.3},{p},0.05\n"));
        }
    }
    let path = s.write("many.csv", &t);
    let i = table_instance(api, "many", &path, 0);
    let t0 = Instant::now();
    let status = init_status(&i);
    println!("{} bytes, initialization {:.3?}", t.len(), t0.elapsed());
    assert!(status == OK || status == WARNING, "{}", i.env.last());
    recovers(&i);
}

/// Temperatures and viscosities outside their physical ranges are errors
/// naming the line; a viscosity that falls with pressure is a warning line.
fn unphysical_tables(api: &Api, s: &Scratch) {
    let hot = s.write(
        "hot.csv",
        "temperature_K,pressure_Pa,viscosity_Pa_s\n1e300,0,0.01\n1e300,1e8,0.02\n1e300,2e8,0.03\n",
    );
    let i = table_instance(api, "hot", &hot, 0);
    expect_error(&i, init_status(&i), &["line 2", "temperature_K = 1e300"]);
    recovers(&i);
    let thick = s.write(
        "thick.csv",
        "temperature_K,pressure_Pa,viscosity_Pa_s\n300,0,1e20\n300,1e8,1e21\n300,2e8,1e22\n",
    );
    let i = table_instance(api, "thick", &thick, 0);
    expect_error(&i, init_status(&i), &["viscosity_Pa_s = 1e20"]);
    recovers(&i);
    let falling = s.write("falling.csv", &table_text(-0.1));
    let i = table_instance(api, "falling", &falling, 0);
    // An advisory: the call returns fmi2OK (strict hosts stop at anything
    // above it, docs/hosts.md), the line has status fmi2Warning.
    assert_eq!(init_status(&i), OK, "{}", i.env.last());
    let line = i
        .env
        .messages()
        .into_iter()
        .find(|l| l.category == "logStatusWarning")
        .expect("a warning line (sent with loggingOn = false too)");
    assert!(
        line.message.contains("falls with pressure"),
        "{}",
        line.message
    );
    assert_eq!(line.status, WARNING);
    recovers(&i);
}

/// With dampingModel 0 (no film) a set table is still checked: a missing
/// one is an error.
fn table_checked_with_constant_damping(api: &Api, s: &Scratch) {
    let missing = s.path("missing.csv");
    let i = table_instance(api, "missing", missing.to_str().unwrap(), 0);
    expect_error(&i, init_status(&i), &["missing.csv", "does not exist"]);
    recovers(&i);
}

/// A table set with a viscosity model that does not use it: a warning line
/// says so (sent with loggingOn = false too).
fn unused_table_is_logged(api: &Api, s: &Scratch) {
    let path = s.write("oil.csv", &table_text(1.0));
    let i = Instance::fast(api, "unused");
    assert_eq!(i.set_string("viscosityTable", Some(&path)), OK);
    assert_eq!(init_status(&i), OK);
    let line = i
        .env
        .messages()
        .into_iter()
        .find(|l| l.message.contains("does not use it"))
        .expect("the unused-table line");
    assert_eq!(
        (line.category.as_str(), line.status),
        ("logStatusWarning", WARNING)
    );
    recovers(&i);
}

/// A relative path (or `file:` URI) is looked for in the FMU's resources
/// folder first; a name found nowhere lists where it was looked for.
fn table_resolves_in_resources(api: &Api, s: &Scratch) {
    std::fs::create_dir_all(s.path("resources")).unwrap();
    s.write("resources/shipped oil.csv", &table_text(1.0));
    let uri = CString::new(format!(
        "file://{}/resources",
        s.0.to_str().unwrap().replace(' ', "%20")
    ))
    .unwrap();
    for (k, name) in ["shipped oil.csv", "file:shipped%20oil.csv"]
        .iter()
        .enumerate()
    {
        let i =
            Instance::try_new_with(api, &format!("res{k}"), &guid(), CO_SIMULATION, &uri, false)
                .unwrap_or_else(|e| panic!("{:?}", e.messages()));
        assert_eq!(i.set_integer("dampingModel", 0), OK);
        assert_eq!(i.set_integer("viscosityModel", 3), OK);
        assert_eq!(i.set_string("viscosityTable", Some(name)), OK);
        assert_eq!(init_status(&i), OK, "{name}: {}", i.env.last());
        recovers(&i);
    }
    let i = Instance::try_new_with(api, "res-missing", &guid(), CO_SIMULATION, &uri, false)
        .unwrap_or_else(|e| panic!("{:?}", e.messages()));
    assert_eq!(i.set_integer("dampingModel", 0), OK);
    assert_eq!(i.set_integer("viscosityModel", 3), OK);
    assert_eq!(i.set_string("viscosityTable", Some("nowhere.csv")), OK);
    expect_error(
        &i,
        init_status(&i),
        &["resources/nowhere.csv", "then nowhere.csv"],
    );
    recovers(&i);
}

/// A state serialized with viscosityModel 3 carries the table: it is
/// restored after the file is deleted, and a file edited afterwards does
/// not change the restored instance (it continues bit-identically with the
/// original).
fn state_carries_the_table(api: &Api, s: &Scratch) {
    let path = s.write("oil.csv", &table_text(1.0));
    let a = table_instance(api, "table-a", &path, 1);
    collapse_map(&a, true);
    a.init(None);
    let h = 1e-4;
    for n in 0..3 {
        assert_eq!(a.step(n as f64 * h, h), OK);
    }
    let state = a.get_state();
    let bytes = a.serialize(state).unwrap();
    let names = real_outputs();
    let continue_a: Vec<Vec<f64>> = (3..6)
        .map(|n| {
            assert_eq!(a.step(n as f64 * h, h), OK);
            a.get_real(&names).unwrap()
        })
        .collect();
    for edit in ["deleted", "edited"] {
        if edit == "deleted" {
            std::fs::remove_file(&path).unwrap();
        } else {
            s.write("oil.csv", &table_text(3.0));
        }
        let b = Instance::new(api, &format!("table-b-{edit}"));
        let restored = b
            .deserialize(&bytes)
            .unwrap_or_else(|st| panic!("{edit}: deserialize status {st}: {}", b.env.last()));
        assert_eq!(b.set_state(restored), OK, "{}", b.env.last());
        for (k, n) in (3..6).enumerate() {
            assert_eq!(b.step(n as f64 * h, h), OK, "{}", b.env.last());
            let out = b.get_real(&names).unwrap();
            for ((name, x), y) in names.iter().zip(&out).zip(&continue_a[k]) {
                assert_eq!(x.to_bits(), y.to_bits(), "{edit}: {name} after step {n}");
            }
        }
    }
    recovers(&a);
}

/// oilTemperature alternating between 323.15 K (inside the map) and
/// 400 K (beyond its 348.15 K edge) every 0.1 ms step for 0.5 s: 2500
/// excursions, at most 3 lines per simulated second
/// (`cosim::EXCURSION_LINES_PER_SECOND`), and the rest counted in one line
/// at fmi2Terminate.
fn excursion_lines_are_rate_limited(api: &Api, _: &Scratch) {
    let i = Instance::logging(api, "flood");
    assert_eq!(i.set_integer("dampingModel", 1), OK);
    collapse_map(&i, false);
    i.init(None);
    let h = 1e-4;
    let steps = 5000;
    for n in 0..steps {
        let t = if n % 2 == 1 { 400.0 } else { 323.15 };
        assert_eq!(i.set_real("oilTemperature", t), OK);
        assert_eq!(i.step(n as f64 * h, h), OK, "{}", i.env.last());
    }
    let map_lines = |i: &Instance| {
        i.env
            .messages()
            .into_iter()
            .filter(|l| l.category == "logOperatingMap")
            .collect::<Vec<_>>()
    };
    assert_eq!(map_lines(&i).len(), 3, "{:?}", map_lines(&i));
    assert_eq!(i.terminate(), OK);
    let lines = map_lines(&i);
    assert_eq!(lines.len(), 4);
    let expected = format!("{} further excursion(s)", steps / 2 - 3);
    assert!(lines[3].message.contains(&expected), "{}", lines[3].message);
}

/// loggingOn = false: no line of information (logEvents, logOverload,
/// logOperatingMap) or discard, but errors are sent.
fn logging_off_sends_only_errors(api: &Api, _: &Scratch) {
    let i = Instance::fast(api, "quiet");
    i.init(None);
    assert_eq!(i.step(0.0, 100.0), DISCARD);
    assert_eq!(i.reset(), OK);
    assert!(i.env.messages().is_empty(), "{:?}", i.env.messages());
    assert_eq!(i.set_real("faceWidth", -1.0), ERROR);
    let lines = i.env.messages();
    assert_eq!(lines.len(), 1);
    assert_eq!(lines[0].category, "logStatusError");
    recovers(&i);
}

// ------------------------------------------------------------ random fuzz

/// xorshift64* (Vigna 2016): a small, seeded generator.
struct Rng(u64);

impl Rng {
    fn new(seed: u64) -> Rng {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn pick<T: Copy>(&mut self, v: &[T]) -> T {
        v[self.below(v.len())]
    }
}

const WILD: &[f64] = &[
    0.0,
    -0.0,
    -1.0,
    1.0,
    1e300,
    -1e300,
    1e-300,
    -1e-300,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::MAX,
    f64::MIN_POSITIVE,
];

fn random_real(rng: &mut Rng, range: Option<Range>) -> f64 {
    let Some(Range::Real(r)) = range else {
        return rng.pick(WILD) * rng.unit() * 10f64.powi(rng.below(20) as i32 - 10);
    };
    let (lo, hi) = (r.lower(), r.upper());
    match rng.below(10) {
        0..=3 => {
            if lo > 0.0 {
                (lo.ln() + rng.unit() * (hi / lo).ln()).exp()
            } else {
                lo + rng.unit() * (hi - lo)
            }
        }
        4 => rng.pick(&[lo, hi]),
        5 | 6 => {
            let end = rng.pick(&[lo, hi]);
            let f = rng.pick(&[1.0 - 1e-6, 1.0 + 1e-6, 0.5, 2.0, 10.0]);
            if end == 0.0 {
                rng.pick(&[-1e-9, 1e-9])
            } else {
                end * f
            }
        }
        7 => 10f64.powi(rng.below(600) as i32 - 300) * rng.pick(&[1.0, -1.0]),
        _ => rng.pick(WILD),
    }
}

fn random_integer(rng: &mut Rng, range: Option<Range>) -> i32 {
    let (lo, hi) = match range {
        Some(Range::Integer(r)) => (r.min, r.max),
        _ => (0, 10),
    };
    match rng.below(6) {
        0..=2 => lo + (rng.next() % (hi - lo + 1) as u64) as i32,
        3 => rng.pick(&[lo - 1, hi.saturating_add(1), 0, -1]),
        _ => rng.pick(&[i32::MIN, i32::MAX, 1, 2, 3, 1_000_000, lo, hi]),
    }
}

/// The table paths a random child may set (made in its scratch folder).
fn random_paths(s: &Scratch) -> Vec<String> {
    let fifo = s.path("pipe");
    let c = CString::new(fifo.to_str().unwrap()).unwrap();
    unsafe { libc::mkfifo(c.as_ptr(), 0o600) };
    let good = s.write("good.csv", &table_text(1.0));
    let falling = s.write("falling.csv", &table_text(-0.1));
    let garbage = s.write(
        "garbage.csv",
        "temperature_K,pressure_Pa,viscosity_Pa_s\nx,y,z\n",
    );
    vec![
        String::new(),
        "/nonexistent/oil.csv".into(),
        "/dev/zero".into(),
        "/dev/null".into(),
        "/".into(),
        fifo.to_str().unwrap().into(),
        good.clone(),
        format!("file://{good}"),
        falling,
        garbage,
        "relative-nowhere.csv".into(),
        "x".repeat(5000),
    ]
}

/// One random child: at least `calls` FMI calls from `seed` (module docs),
/// in rounds of random sets, an initialization, random steps and a reset.
/// Returns the number of calls made.
fn random_child(api: &Api, seed: u64, calls: usize) -> usize {
    let mut rng = Rng::new(seed);
    let scratch = Scratch::new(&format!("random-{seed}"));
    let paths = random_paths(&scratch);
    let i = Instance::try_new_with(
        api,
        "fuzz",
        &guid(),
        CO_SIMULATION,
        c"file:///tmp/resources",
        rng.below(2) == 0,
    )
    .unwrap_or_else(|e| panic!("{:?}", e.messages()));
    let mut n = 1usize;
    while n < calls {
        n += random_round(&i, &mut rng, &paths, calls - n);
        // The instance resets and runs after every round.
        recovers(&i);
        n += 5;
        assert_eq!(i.reset(), OK);
        n += 1;
    }
    n
}

/// One round of at most about `budget` calls; returns the calls made.
fn random_round(i: &Instance, rng: &mut Rng, paths: &[String], budget: usize) -> usize {
    let settable: Vec<_> = VARIABLES
        .iter()
        .filter(|v| matches!(v.causality(), Causality::Parameter | Causality::Input))
        .collect();
    let mut n = 0usize;
    // 1. random sets.
    let sets = 5 + rng.below(budget.clamp(6, 60));
    while n < sets {
        let v = settable[rng.below(settable.len())];
        let status = match v.var_type() {
            VarType::Real => i.set_real(v.name, random_real(rng, v.range)),
            VarType::Integer => i.set_integer(v.name, random_integer(rng, v.range)),
            VarType::String => i.set_string(v.name, Some(&paths[rng.below(paths.len())])),
            VarType::Boolean => OK,
        };
        legal(i, status, &format!("set {}", v.name));
        n += 1;
    }
    // 2. keep the initialization cheap: mostly no film; else one pass at
    // the start values (the EHL grid as the random sets left it).
    if rng.below(4) != 0 {
        assert_eq!(i.set_integer("dampingModel", 0), OK);
        n += 1;
    } else {
        assert_eq!(i.set_real("nominalSpeed", 209.4), OK);
        assert_eq!(i.set_real("T1", 300.0), OK);
        assert_eq!(i.set_real("oilTemperature", 323.15), OK);
        collapse_map(i, true);
        n += 9;
    }
    // 3. initialize; on success steps with random sizes and inputs, reads,
    // and an FMU state round trip.
    let start = rng.pick(&[0.0, 1.0, -5.0, 1e6]);
    legal(i, i.setup(start, None), "setup");
    legal(i, i.enter(), "enter");
    let status = i.exit();
    legal(i, status, "exit");
    n += 3;
    if status > WARNING {
        return n;
    }
    let inputs = [
        "T1",
        "T2",
        "oilTemperature",
        "referenceSpeed",
        "flangeSpeed",
    ];
    let names = real_outputs();
    let mut t = start;
    let steps = 3 + rng.below(20);
    for _ in 0..steps {
        match rng.below(5) {
            0 => {
                let name = rng.pick(&inputs);
                let range = VARIABLES
                    .iter()
                    .find(|v| v.name == name)
                    .and_then(|v| v.range);
                legal(i, i.set_real(name, random_real(rng, range)), "input");
            }
            1 => {
                if let Err(st) = i.get_real(&names) {
                    legal(i, st, "get");
                }
            }
            2 if rng.below(3) == 0 => {
                let s = i.get_state();
                let b = i.serialize(s).expect("serialize");
                let mut r = i.deserialize(&b).expect("deserialize our own state");
                legal(i, i.set_state(r), "set state");
                legal(i, i.free_state(&mut r), "free state");
                n += 4;
            }
            _ => {
                let h = 10f64.powf(-7.0 + 8.0 * rng.unit());
                let st = i.step(t, h);
                legal(i, st, "step");
                if st > WARNING {
                    return n + 1;
                }
                t += h;
            }
        }
        n += 1;
    }
    n
}
