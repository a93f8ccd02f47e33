//! EHL benchmarks (the solver's performance targets; plain std::time::Instant loops).
//! `cargo bench --bench ehl` prints:
//! 1. one steady solve at the example pitch point (300 N m, 500 rpm, ATF 50 degC,
//!    w = 2.128e5 N/m, R = 12.826 mm, u_r = 1.343 m/s, E' = 226.4 GPa) at N = 1025
//!    (target < 20 ms on one core);
//! 2. time vs N for N = 257 .. 4097 with the fitted exponent of t ~ N^k;
//! 3. one transient tooth pass SAP -> tip at the default grid and time step (target < 1 s).

use gearpair::ehl::*;
use gearpair::lubricant::Lubricant;
use gearpair::model::params::ModelParameters;
use std::time::Instant;

/// CPU time of this thread \[s\] from /proc/thread-self/schedstat (first field: ns on the
/// CPU, Linux), so that other processes sharing the cores do not inflate the figures;
/// falls back to wall-clock time elsewhere.
fn cpu_time(start: Instant) -> f64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| {
            s.split_whitespace()
                .next()
                .and_then(|v| v.parse::<f64>().ok())
        })
        .map(|ns| ns * 1e-9)
        .unwrap_or_else(|| start.elapsed().as_secs_f64())
}

/// Timings of `reps` runs of `f` \[s\]: (mean CPU time, median wall time). The CPU time is
/// taken over all runs together (schedstat advances in scheduler ticks).
fn median_time<F: FnMut()>(reps: usize, mut f: F) -> (f64, f64) {
    let origin = Instant::now();
    let c0 = cpu_time(origin);
    let mut wall: Vec<f64> = (0..reps)
        .map(|_| {
            let w0 = Instant::now();
            f();
            w0.elapsed().as_secs_f64()
        })
        .collect();
    let cpu = (cpu_time(origin) - c0) / reps as f64;
    wall.sort_by(f64::total_cmp);
    (cpu, wall[reps / 2])
}

fn main() {
    let lub = Lubricant::from_params(&ModelParameters::default()).unwrap();
    let c = ContactConditions::from_rolling_sliding(2.128e5, 12.826e-3, 1.343, 0.0, 226.4e9);

    println!("steady solve at the example pitch point");
    println!("     N   CPU median [ms]   wall [ms]   Newton its (finest)");
    let mut points = Vec::new();
    for n in [257, 513, 1025, 2049, 4097] {
        let opts = EhlOptions {
            nodes: n,
            ..Default::default()
        };
        let its = solve_steady(&lub, &c, &opts).unwrap().iterations;
        let reps = 200_000 / n;
        let t = median_time(reps, || {
            std::hint::black_box(solve_steady(&lub, &c, &opts).unwrap());
        });
        println!("{n:6} {:16.3} {:11.3} {:12}", t.0 * 1e3, t.1 * 1e3, its);
        points.push(((n as f64).ln(), t.0.ln()));
    }
    // Least-squares slope of ln t vs ln N.
    let m = points.len() as f64;
    let (sx, sy) = points
        .iter()
        .fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
    let (sxx, sxy) = points
        .iter()
        .fold((0.0, 0.0), |a, p| (a.0 + p.0 * p.0, a.1 + p.0 * p.1));
    let k = (m * sxy - sx * sy) / (m * sxx - sx * sx);
    println!(
        "fitted exponent of CPU time t ~ N^k: k = {k:.2} (N log N over this range: about 1.1)"
    );

    // Transient tooth pass (same idealised pass as tests/ehl_transient.rs).
    let (sa, sb, sp, sd, se, t1t2, rb) = (
        17.882e-3, 24.565e-3, 25.652e-3, 26.738e-3, 33.422e-3, 51.303e-3, 70.4769e-3,
    );
    let omega = 500.0 * std::f64::consts::PI / 30.0;
    let at = |s: f64| {
        let (r1, r2) = (s, t1t2 - s);
        let w = if (sb..=sd).contains(&s) {
            2.128e5
        } else {
            1.064e5
        };
        ContactConditions {
            load_per_length: w,
            reduced_radius: r1 * r2 / (r1 + r2),
            surface_speed1: r1 * omega,
            surface_speed2: r2 * omega,
            e_prime: 226.4e9,
        }
    };
    let a_max = at(sp).hertz_half_width();
    let dx = 4.0 * a_max / (DEFAULT_NODES - 1) as f64;
    let dt = DEFAULT_COURANT * dx / at(sp).rolling_speed();
    let duration = (se - sa) / (rb * omega);
    let steps = (duration / dt).ceil() as usize;
    let pass: Vec<(f64, ContactConditions)> = (0..=steps)
        .map(|k| {
            let t = duration * k as f64 / steps as f64;
            (t, at(sa + rb * omega * t))
        })
        .collect();
    let opts = EhlOptions::default();
    let t = median_time(3, || {
        std::hint::black_box(transient_pass(&lub, &pass, &opts).unwrap());
    });
    println!(
        "transient tooth pass SAP -> tip: N = {DEFAULT_NODES}, C = {DEFAULT_COURANT}, {steps} steps: CPU {:.3} s (wall {:.3} s)",
        t.0, t.1
    );
}
