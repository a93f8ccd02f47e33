//! The corpus table of docs/corpus.md: every pair of the corpus
//! (`tests/corpus_pairs/mod.rs`) initialized as the FMU does it
//! (dampingModel = 2, the map range derived from the start point) and run
//! for 20 ms; per pair the init time, the map, and how its tooth passes
//! converged (the grid, the retries, the largest residual and load error).
//!
//! Run: `cargo run --release --example corpus` (prints the markdown table;
//! times are wall clock on the machine it runs on).

#[path = "../tests/corpus_pairs/mod.rs"]
mod corpus_pairs;

use gearpair::cosim::Slave;
use gearpair::model::param_spec::start_inputs;
use std::time::Instant;

fn main() {
    println!(
        "| pair | map range [rpm, N m, degC] | init [s] | passes | grid nodes | passes retried (split / feasible start / Euler / continuation / finer grid) | largest residual | largest load error | work of budget (median / largest) | 20 ms run |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    // CORPUS_PAIRS: a semicolon-separated list of pair names to run (all by default).
    let only = std::env::var("CORPUS_PAIRS").ok();
    for pair in corpus_pairs::pairs() {
        if let Some(only) = &only
            && !only.split(';').any(|n| n == pair.name)
        {
            continue;
        }
        let p = pair.params;
        let t0 = Instant::now();
        let mut slave = match Slave::new(p.clone(), start_inputs(&p), 0.0) {
            Ok(s) => s,
            Err(e) => {
                let init = t0.elapsed().as_secs_f64();
                println!(
                    "| {} | | FAILED after {init:.1} s: {e} | | | | | | | |",
                    pair.name
                );
                eprintln!("{}: {}", pair.name, pair.source);
                continue;
            }
        };
        let init = t0.elapsed().as_secs_f64();
        eprintln!("{} ({}): {init:.2} s", pair.name, pair.source);
        let map = slave.dynamics().map().expect("a map").clone();
        let r = map.range;
        let reports = &map.reports;
        let count = |f: fn(&gearpair::mesh::damping::PassReport) -> bool| {
            reports.iter().filter(|x| f(x)).count()
        };
        let nodes_min = reports.iter().map(|x| x.nodes).min().unwrap_or(0);
        let nodes_max = reports.iter().map(|x| x.nodes).max().unwrap_or(0);
        let res = reports.iter().map(|x| x.max_residual).fold(0.0, f64::max);
        let lerr = reports.iter().map(|x| x.max_load_error).fold(0.0, f64::max);
        // Work of each pass over its budget (`damping::pass_work_budget`).
        let mut share: Vec<f64> = reports
            .iter()
            .map(|x| x.work as f64 / x.work_budget.max(1) as f64)
            .collect();
        share.sort_by(f64::total_cmp);
        let median = share.get(share.len() / 2).copied().unwrap_or(0.0);
        let largest = share.last().copied().unwrap_or(0.0);
        let h = 1e-4;
        let mut run = "ok".to_string();
        for k in 0..200 {
            if let Err(e) = slave.do_step(k as f64 * h, h) {
                run = format!("stopped at {:.4} s: {}", k as f64 * h, e.message);
                break;
            }
        }
        let rpm = corpus_pairs::RPM;
        println!(
            "| {} | {:.0}-{:.0}, {:.1}-{:.1}, {:.1}-{:.1} | {init:.2} | {} | {nodes_min}-{nodes_max} | {} ({} / {} / {} / {} / {}) | {res:.1e} | {lerr:.1e} | {:.1}% / {:.1}% | {run} |",
            pair.name,
            r.speed.0 / rpm,
            r.speed.1 / rpm,
            r.torque.0,
            r.torque.1,
            r.oil_temperature.0 - corpus_pairs::CELSIUS,
            r.oil_temperature.1 - corpus_pairs::CELSIUS,
            reports.len(),
            count(|x| x.retried()),
            count(|x| x.step_splits > 0),
            count(|x| x.feasibility_lifts > 0),
            count(|x| x.euler_fallbacks > 0),
            count(|x| x.continuations > 0),
            count(|x| x.refinements > 0),
            100.0 * median,
            100.0 * largest,
        );
    }
}
