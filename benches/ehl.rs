//! EHL benchmarks (issue 4 performance targets; plain std::time::Instant loops).
//! `cargo bench --bench ehl` prints:
//! 1. one steady solve at the example pitch point (300 N m, 500 rpm, ATF 50 degC,
//!    w = 2.128e5 N/m, R = 12.826 mm, u_r = 1.343 m/s, E' = 226.4 GPa) at N = 1025
//!    (target < 20 ms on one core);
//! 2. time vs N for N = 257 .. 4097 with the fitted exponent of t ~ N^k;
//! 3. one transient tooth pass SAP -> tip at the default grid and time step (target < 1 s).

use gearpair::ehl::*;
use gearpair::lubricant::Lubricant;
use gearpair::params::ModelParameters;
use std::time::Instant;

/// Median of `reps` timings of `f` [s].
fn median_time<F: FnMut()>(reps: usize, mut f: F) -> f64 {
    let mut t: Vec<f64> = (0..reps)
        .map(|_| {
            let s = Instant::now();
            f();
            s.elapsed().as_secs_f64()
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[reps / 2]
}

fn main() {
    let lub = Lubricant::from_params(&ModelParameters::default()).unwrap();
    let c = ContactConditions::from_rolling_sliding(2.128e5, 12.826e-3, 1.343, 0.0, 226.4e9);

    println!("steady solve at the example pitch point");
    println!("     N    median [ms]   Newton its (finest)");
    let mut points = Vec::new();
    for n in [257, 513, 1025, 2049, 4097] {
        let opts = EhlOptions {
            nodes: n,
            ..Default::default()
        };
        let its = solve_steady(&lub, &c, &opts).unwrap().iterations;
        let reps = if n <= 1025 { 21 } else { 7 };
        let t = median_time(reps, || {
            std::hint::black_box(solve_steady(&lub, &c, &opts).unwrap());
        });
        println!("{n:6} {:13.3} {:12}", t * 1e3, its);
        points.push(((n as f64).ln(), t.ln()));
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
    println!("fitted exponent t ~ N^k: k = {k:.2} (N log N over this range: about 1.1)");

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
        "transient tooth pass SAP -> tip: N = {DEFAULT_NODES}, C = {DEFAULT_COURANT}, {steps} steps: {:.3} s",
        t
    );
}
