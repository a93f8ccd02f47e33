//! Benchmark of `gearpair sweep`: a 41-point up-and-down
//! sweep over 500-4500 rpm of the example pair at 300 N m, 50 degC, with
//! constant zeta 0.05 and with the EHL damping (full model, the tables of
//! one operating map over the sweep's speeds), on all available threads.
//! Reports the wall time (one run each: the sweep is deterministic, and the
//! machine is shared) and the process CPU time, the time of the per-speed
//! mesh models alone, the settling cycles and how many points reached the
//! cap; for the EHL sweep also the cost of the former path, one direct
//! tooth pass per speed (`direct_point_models`), against the map's.
//!
//! Run: `cargo bench --bench sweep`.

use gearpair::commands::sweep::{
    Directions, PointStatus, SweepConditions, direct_point_models, point_models, run_sweep,
    sweep_map,
};
use gearpair::model::params::DampingModel;
use std::time::Instant;

/// CPU time of the process, user + system [s] (getrusage).
fn cpu_seconds() -> f64 {
    let mut u = std::mem::MaybeUninit::<libc::rusage>::zeroed();
    // SAFETY: getrusage writes a rusage into the pointer it is given.
    let ok = unsafe { libc::getrusage(libc::RUSAGE_SELF, u.as_mut_ptr()) } == 0;
    if !ok {
        return f64::NAN;
    }
    // SAFETY: initialized by the successful call above.
    let u = unsafe { u.assume_init() };
    let t = |v: libc::timeval| v.tv_sec as f64 + v.tv_usec as f64 * 1e-6;
    t(u.ru_utime) + t(u.ru_stime)
}

fn main() {
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    println!(
        "sweep bench: 41 points up and down, 500-4500 rpm, 300 N m, 50 degC, {threads} threads"
    );
    for (name, model) in [
        ("constant zeta 0.05", DampingModel::ConstantZeta),
        ("EHL full (operating map)", DampingModel::EhlFull),
    ] {
        let c = SweepConditions {
            from_rpm: 500.0,
            to_rpm: 4500.0,
            steps: 41,
            torque_nm: 300.0,
            oil_temp_c: 50.0,
            model,
            zeta: 0.05,
            directions: Directions::Both,
            threads,
            ..Default::default()
        };
        let (start, cpu) = (Instant::now(), cpu_seconds());
        let built = point_models(&c).map(|m| m.len());
        let (build_wall, build_cpu) = (start.elapsed().as_secs_f64(), cpu_seconds() - cpu);
        println!(
            "{name}: mesh models of the {:?} speeds: {build_wall:.2} s wall, {build_cpu:.2} s CPU",
            built
        );
        if model != DampingModel::ConstantZeta {
            let (start, cpu) = (Instant::now(), cpu_seconds());
            let map = sweep_map(&c);
            let (wall, cpu) = (start.elapsed().as_secs_f64(), cpu_seconds() - cpu);
            match map {
                Ok(m) => println!(
                    "{name}: the map alone: {} passes ({} speed nodes), {wall:.2} s wall, \
                     {cpu:.2} s CPU, {:.1} MB",
                    m.passes,
                    m.speed.len(),
                    m.memory_bytes() as f64 / 1e6
                ),
                Err(e) => println!("{name}: map failed: {e}"),
            }
            let (start, cpu) = (Instant::now(), cpu_seconds());
            let built = direct_point_models(&c).map(|m| m.len());
            let (wall, cpu) = (start.elapsed().as_secs_f64(), cpu_seconds() - cpu);
            println!(
                "{name}: former path, a direct tooth pass per speed, {:?} speeds: \
                 {wall:.2} s wall, {cpu:.2} s CPU",
                built
            );
        }
        let (start, cpu) = (Instant::now(), cpu_seconds());
        let report = match run_sweep(&c, &|_, _, _| {}) {
            Ok(r) => r,
            Err(e) => {
                println!("{name}: failed: {e}");
                continue;
            }
        };
        let (wall, cpu) = (start.elapsed().as_secs_f64(), cpu_seconds() - cpu);
        let cycles: usize = report.points.iter().map(|p| p.settle_cycles).sum();
        let capped = report
            .points
            .iter()
            .filter(|p| p.status == PointStatus::Cap)
            .count();
        let failed = report
            .points
            .iter()
            .filter(|p| p.status == PointStatus::Failed)
            .count();
        println!(
            "{name}: whole sweep {wall:.2} s wall, {cpu:.2} s CPU, {} points, {cycles} settling \
             cycles, {capped} at the cap, {failed} failed",
            report.points.len()
        );
    }
}
