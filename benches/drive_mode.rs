//! The cost of the speed-held drive (driveMode 1) against torque mode
//! (driveMode 0): one Slave stepped over `SECONDS` at `H` communication
//! steps, the LK2011 baseline (2000 rpm, T1 = T2 = 300 N m), for the
//! constant zeta and the EHL damping. Reports CPU time of this thread
//! (schedstat), the real-time factor and the mean pinion speed; the work
//! itself is counted by valgrind (`--case`, below).
//!
//! Run: `cargo bench --bench drive_mode` (all cases, best of `REPEATS`), or
//! one case under callgrind for instruction counts, which do not depend on
//! the machine's load:
//!     valgrind --tool=callgrind target/release/deps/drive_mode-* --case 1 0
//! (`--case DRIVE DAMPING`: driveMode 0/1, dampingModel 0/2).

use gearpair::cosim::Slave;
use gearpair::model::io::Inputs;
use gearpair::model::params::{DampingModel, DriveMode, ModelParameters};
use std::time::Instant;

const SECONDS: f64 = 2.0;
const H: f64 = 1.0e-3;
const REPEATS: usize = 3;

fn thread_cpu_seconds() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = text.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

fn slave(drive: DriveMode, damping: DampingModel) -> Slave {
    let mut p = ModelParameters::default_experiment();
    p.drive.mode = drive;
    p.damping_model = damping;
    let inputs = Inputs {
        t1: 300.0,
        t2: 300.0 * p.z2 as f64 / p.z1 as f64,
        reference_speed: p.nominal_speed,
        ..Default::default()
    };
    Slave::new(p, inputs, 0.0).expect("baseline initializes")
}

/// Steps the slave over SECONDS; returns (CPU s, mean omega1 rpm).
fn run(s: &mut Slave) -> (f64, f64) {
    let n = (SECONDS / H).round() as usize;
    let c0 = thread_cpu_seconds().unwrap_or(0.0);
    let w0 = Instant::now();
    let mut sum = 0.0;
    for k in 0..n {
        s.do_step(k as f64 * H, H).expect("step");
        sum += s.outputs().omega1;
    }
    let cpu = thread_cpu_seconds().map_or(w0.elapsed().as_secs_f64(), |c| c - c0);
    (cpu, sum / n as f64 * 30.0 / std::f64::consts::PI)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if let Some(i) = args.iter().position(|a| a == "--case") {
        let drive = match args[i + 1].as_str() {
            "0" => DriveMode::Torque,
            _ => DriveMode::SpeedHeld,
        };
        let damping = match args[i + 2].as_str() {
            "0" => DampingModel::ConstantZeta,
            "1" => DampingModel::EhlPitch,
            _ => DampingModel::EhlFull,
        };
        let mut s = slave(drive, damping);
        let (cpu, rpm) = run(&mut s);
        if std::env::var_os("DRIVE_MODE_STATE").is_some() {
            println!("state {:?}", s.state().y);
        }
        println!("case driveMode {drive:?}, {damping:?}: {cpu:.3} s CPU, mean omega1 {rpm:.2} rpm");
        return;
    }
    println!("drive_mode: {SECONDS} s at h = {H} s, best of {REPEATS} (CPU of this thread)");
    for damping in [DampingModel::ConstantZeta, DampingModel::EhlFull] {
        let mut best = [f64::INFINITY; 2];
        let mut rpm = [0.0; 2];
        for _ in 0..REPEATS {
            for (k, drive) in [DriveMode::Torque, DriveMode::SpeedHeld]
                .into_iter()
                .enumerate()
            {
                let mut s = slave(drive, damping);
                let (cpu, r) = run(&mut s);
                best[k] = best[k].min(cpu);
                rpm[k] = r;
            }
        }
        println!(
            "{damping:?}: driveMode 0 {:.3} s ({:.0}x real time, mean {:.1} rpm), driveMode 1 {:.3} s \
             ({:.0}x, mean {:.1} rpm): driveMode 1 / 0 = {:.3}",
            best[0],
            SECONDS / best[0],
            rpm[0],
            best[1],
            SECONDS / best[1],
            rpm[1],
            best[1] / best[0]
        );
    }
}
