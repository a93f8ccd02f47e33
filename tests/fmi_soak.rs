//! Long runs without memory growth:
//! - 10^6 doSteps in one instance;
//! - 1,000 instantiate / initialize / step / free cycles.
//!
//! The resident set size (RSS, /proc/self/statm) is printed before and
//! after, after a warm-up that lets the allocator reach its working size.
//! Ignored by default (minutes); run with
//!     cargo test --release --test fmi_soak -- --ignored --nocapture
//! GEARPAIR_SOAK_STEPS / GEARPAIR_SOAK_CYCLES change the counts.

mod fmi_common;

use fmi_common::*;
use std::time::Instant;

fn rss_bytes() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap();
    let pages: u64 = statm.split_whitespace().nth(1).unwrap().parse().unwrap();
    // SAFETY: sysconf has no preconditions.
    let page = unsafe { libc::sysconf(libc::_SC_PAGESIZE) } as u64;
    pages * page
}

fn count(name: &str, default: u64) -> u64 {
    std::env::var(name)
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

/// A leak of even 64 bytes per step (or per cycle) would add 64 MB over
/// 10^6 steps; 8 MiB is a bound far below any per-step leak and above the
/// allocator's noise (arena growth, page rounding).
const RSS_GROWTH_LIMIT: u64 = 8 << 20;

#[test]
#[ignore = "soak: minutes; cargo test --release --test fmi_soak -- --ignored --nocapture"]
fn a_million_steps_without_memory_growth() {
    let api = Api::load();
    let steps = count("GEARPAIR_SOAK_STEPS", 1_000_000);
    let h = 1.0e-4;
    let i = Instance::fast(&api, "soak");
    i.init(None);
    let outs: Vec<Vr> = real_outputs().iter().map(|n| vr(n)).collect();
    let mut values = vec![0.0; outs.len()];
    let warm_up = steps / 100;
    let mut rss0 = 0;
    let start = Instant::now();
    for n in 0..steps {
        if n == warm_up {
            rss0 = rss_bytes();
        }
        let s = i.step(n as f64 * h, h);
        assert!(s <= WARNING, "step {n}: {}", i.env.last());
        let s = unsafe { (api.fmi2GetReal)(i.c, outs.as_ptr(), outs.len(), values.as_mut_ptr()) };
        assert_eq!(s, OK);
    }
    let rss1 = rss_bytes();
    let secs = start.elapsed().as_secs_f64();
    eprintln!(
        "{steps} doSteps (h = {h} s, simulated {} s) in {secs:.1} s ({:.2} us per step + GetReal): RSS {} kB after warm-up, {} kB at the end",
        steps as f64 * h,
        secs / steps as f64 * 1e6,
        rss0 / 1024,
        rss1 / 1024
    );
    assert!(values.iter().all(|x| x.is_finite()));
    assert!(
        rss1 <= rss0 + RSS_GROWTH_LIMIT,
        "RSS grew by {} kB",
        (rss1 - rss0) / 1024
    );
}

#[test]
#[ignore = "soak: cargo test --release --test fmi_soak -- --ignored --nocapture"]
fn a_thousand_instantiate_free_cycles_without_memory_growth() {
    let api = Api::load();
    let cycles = count("GEARPAIR_SOAK_CYCLES", 1000);
    let warm_up = cycles / 10;
    let mut rss0 = 0;
    let start = Instant::now();
    for k in 0..cycles {
        if k == warm_up {
            rss0 = rss_bytes();
        }
        let i = Instance::fast(&api, &format!("cycle-{k}"));
        i.init(None);
        assert_eq!(i.step(0.0, 1.0e-4), OK);
        let mut s = i.get_state();
        let bytes = i.serialize(s).unwrap();
        assert_eq!(i.free_state(&mut s), OK);
        assert!(!bytes.is_empty());
        // Dropping `i` calls fmi2FreeInstance.
    }
    let rss1 = rss_bytes();
    eprintln!(
        "{cycles} instantiate/init/step/serialize/free cycles in {:.1} s: RSS {} kB after warm-up, {} kB at the end",
        start.elapsed().as_secs_f64(),
        rss0 / 1024,
        rss1 / 1024
    );
    assert!(
        rss1 <= rss0 + RSS_GROWTH_LIMIT,
        "RSS grew by {} kB",
        (rss1 - rss0) / 1024
    );
}
