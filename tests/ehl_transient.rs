//! Transient line-contact EHL: squeeze response to a load step, a full tooth pass of
//! the example pair, time-step convergence (docs/model.md secs. 6, 8).
//! `cargo test --test ehl_transient -- --nocapture` prints the tables;
//! `cargo test --release --test ehl_transient -- --ignored --nocapture` runs the long
//! time-step study of the full pass.

use gearpair::ehl::*;
use gearpair::lubricant::Lubricant;
use gearpair::model::params::ModelParameters;

fn atf50() -> Lubricant {
    Lubricant::from_params(&ModelParameters::default()).unwrap()
}

/// Example pair at 300 N m, 500 rpm (docs/validation.md sec. 1): positions along the LOA \[m\].
const S_SAP: f64 = 17.882e-3;
const S_LPSTC: f64 = 24.565e-3;
const S_PITCH: f64 = 25.652e-3;
const S_HPSTC: f64 = 26.738e-3;
const S_TIP: f64 = 33.422e-3;
const T1T2: f64 = 51.303e-3;
const BASE_RADIUS: f64 = 70.4769e-3;
/// Single-pair load per unit face width, W = T1/rb over 20 mm \[N/m\] (docs/validation.md sec. 1).
const W_SINGLE: f64 = 2.128e5;
const E_PRIME: f64 = 226.4e9;

/// Conditions at LOA position s: R1 = s, R2 = T1T2 - s, u_k = R_k omega (unity ratio), and
/// a load per pair that is W/2 in the double-contact zones and W in the single zone (an
/// idealised load sharing with the jumps at LPSTC and HPSTC; the load-distribution module
/// supplies the real one).
fn conditions_at(s: f64, omega: f64) -> ContactConditions {
    let (r1, r2) = (s, T1T2 - s);
    let w = if (S_LPSTC..=S_HPSTC).contains(&s) {
        W_SINGLE
    } else {
        W_SINGLE / 2.0
    };
    ContactConditions {
        load_per_length: w,
        reduced_radius: r1 * r2 / (r1 + r2),
        surface_speed1: r1 * omega,
        surface_speed2: r2 * omega,
        e_prime: E_PRIME,
    }
}

/// The instants of one pass SAP -> tip at Courant number `courant` on an `nodes` grid.
fn tooth_pass(nodes: usize, courant: f64) -> Vec<(f64, ContactConditions)> {
    let omega = 500.0 * std::f64::consts::PI / 30.0;
    let a_max = conditions_at(S_PITCH, omega).hertz_half_width();
    let dx = (1.5 + 2.5) * a_max / (nodes - 1) as f64;
    let u_r = conditions_at(S_PITCH, omega).rolling_speed();
    let duration = (S_TIP - S_SAP) / (BASE_RADIUS * omega);
    let steps = (duration / (courant * dx / u_r)).ceil() as usize;
    (0..=steps)
        .map(|k| {
            let t = duration * k as f64 / steps as f64;
            (t, conditions_at(S_SAP + BASE_RADIUS * omega * t, omega))
        })
        .collect()
}

/// Squeeze: a sudden load step (w -> 1.5 w at fixed R, u) gives a transient in which the
/// film thins gradually (the squeeze term delays it: the central film right after the step
/// is above the new steady value) with a pressure overshoot, and relaxes to the new steady
/// solution (oracle: solve_steady at the new load; tolerance 0.5% for h_c, h_min, p_max, D
/// after 20 inlet transit times a/u_r). Both time schemes (BDF2, implicit Euler).
#[test]
fn load_step_relaxes_to_the_new_steady_solution() {
    let lub = atf50();
    let c0 =
        ContactConditions::from_rolling_sliding(W_SINGLE / 1.5, 12.826e-3, 1.343, 0.0, E_PRIME);
    let c1 = ContactConditions {
        load_per_length: W_SINGLE,
        ..c0
    };
    for scheme in [TimeScheme::Bdf2, TimeScheme::ImplicitEuler] {
        println!("{scheme:?}");
        let opts = EhlOptions {
            time_scheme: scheme,
            ..Default::default()
        };
        let steady1 = solve_steady(&lub, &c1, &opts).unwrap();
        let mut solver = TransientSolver::new(&lub, &c1, 0.0, &c0, &opts).unwrap();
        let dt = solver.default_time_step();
        let transit = c1.hertz_half_width() / c1.rolling_speed();
        let steps = (20.0 * transit / dt).ceil() as usize;
        let mut history = Vec::new();
        for k in 1..=steps {
            history.push(solver.step(k as f64 * dt, &c1).unwrap());
        }
        println!("  t/(a/u_r)   h_c [um]   h_min [um]   p_max [GPa]   D [N s/m^2]");
        for s in history.iter().step_by((steps / 20).max(1)) {
            println!(
                "{:10.2} {:10.5} {:11.5} {:12.4} {:14.5e}",
                s.time / transit,
                s.central_film * 1e6,
                s.min_film * 1e6,
                s.max_pressure * 1e-9,
                s.damping_per_length
            );
        }
        println!(
            "steady at the new load: h_c {:.5} um, h_min {:.5} um, p_max {:.4} GPa, D {:.5e}",
            steady1.central_film * 1e6,
            steady1.min_film * 1e6,
            steady1.max_pressure * 1e-9,
            steady1.damping_per_length
        );
        assert!(
            history[0].central_film > steady1.central_film * 1.01,
            "squeeze keeps the film thick at first"
        );
        let peak = history.iter().map(|s| s.max_pressure).fold(0.0, f64::max);
        assert!(
            peak > steady1.max_pressure * 1.01,
            "pressure overshoot during the squeeze"
        );
        let last = history.last().unwrap();
        for (name, a, b) in [
            ("h_c", last.central_film, steady1.central_film),
            ("h_min", last.min_film, steady1.min_film),
            ("p_max", last.max_pressure, steady1.max_pressure),
            ("D", last.damping_per_length, steady1.damping_per_length),
        ] {
            assert!(
                (a / b - 1.0).abs() < 0.005,
                "{name}: transient {a} vs steady {b}"
            );
        }
    }
}

/// A steady load held in the transient solver stays at the steady solution (no spurious
/// drift from the time discretisation; tolerance 1e-4 relative after 50 steps).
#[test]
fn constant_conditions_stay_steady() {
    let lub = atf50();
    let c = ContactConditions::from_rolling_sliding(W_SINGLE, 12.826e-3, 1.343, 0.1, E_PRIME);
    let opts = EhlOptions::default();
    let mut solver = TransientSolver::new(&lub, &c, 0.0, &c, &opts).unwrap();
    let s0 = solver.summary();
    let dt = solver.default_time_step();
    let mut last = s0;
    for k in 1..=50 {
        last = solver.step(k as f64 * dt, &c).unwrap();
    }
    assert!((last.central_film / s0.central_film - 1.0).abs() < 1e-4);
    assert!((last.damping_per_length / s0.damping_per_length - 1.0).abs() < 1e-4);
}

/// One tooth pass SAP -> tip of the example pair (300 N m, 500 rpm, 50 degC) at the default
/// grid and time step: D peaks at the pitch point (pure rolling, eta* = eta) and is much
/// lower in the double-contact zones; the load jump at LPSTC produces a pressure ripple
/// above the steady p_max of the single-pair zone (docs/model.md sec. 8).
#[test]
fn tooth_pass_shows_the_lk2011_shape() {
    let lub = atf50();
    let pass = tooth_pass(DEFAULT_NODES, transient::DEFAULT_COURANT);
    let out = transient_pass(&lub, &pass, &EhlOptions::default()).unwrap();
    let omega = 500.0 * std::f64::consts::PI / 30.0;
    let pos = |t: f64| S_SAP + BASE_RADIUS * omega * t;
    let (kmax, dmax) = out
        .iter()
        .enumerate()
        .map(|(k, s)| (k, s.damping_per_length))
        .fold((0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
    println!(
        "{} steps; D_max = {dmax:.4e} at s = {:.3} mm (pitch {:.3} mm)",
        out.len() - 1,
        pos(out[kmax].time) * 1e3,
        S_PITCH * 1e3
    );
    assert!((pos(out[kmax].time) - S_PITCH).abs() < 0.1e-3);
    let double = out
        .iter()
        .filter(|s| pos(s.time) < S_LPSTC - 0.5e-3)
        .map(|s| s.damping_per_length)
        .fold(0.0, f64::max);
    assert!(
        double < 0.2 * dmax,
        "double-contact D {double} vs pitch {dmax}"
    );
    let steady_single = solve_steady(
        &lub,
        &conditions_at(S_LPSTC + 0.01e-3, omega),
        &EhlOptions::default(),
    )
    .unwrap();
    let ripple = out
        .iter()
        .filter(|s| pos(s.time) > S_LPSTC && pos(s.time) < S_LPSTC + 0.3e-3)
        .map(|s| s.max_pressure)
        .fold(0.0, f64::max);
    println!(
        "p_max after LPSTC {ripple:.4e} Pa vs steady {:.4e} Pa",
        steady_single.max_pressure
    );
    assert!(ripple > 1.05 * steady_single.max_pressure);
}

/// One step per instant, no sub-stepping (for the time-step study).
fn pass_without_substeps(lub: &Lubricant, pass: &[(f64, ContactConditions)]) -> Vec<StepSummary> {
    let omega = 500.0 * std::f64::consts::PI / 30.0;
    let reference = conditions_at(S_PITCH, omega);
    let (t0, first) = pass[0];
    let mut solver =
        TransientSolver::new(lub, &reference, t0, &first, &EhlOptions::default()).unwrap();
    let mut out = vec![solver.summary()];
    for (t, c) in &pass[1..] {
        out.push(solver.step(*t, c).unwrap());
    }
    out
}

/// Time-step convergence of the tooth pass (the table of docs/ehl.md sec. 6; the long
/// run behind #[ignore]): mean D over the pass, the ripple peak after LPSTC, and h_c at
/// s = 25.0 mm, for Courant numbers 0.5 .. 8. Asserted, as docs/ehl.md sec. 6 states:
/// the mean D of C = 0.5, 1, 2 within 0.1% of each other (the spread the sub-stepping
/// test relies on); the squeeze features (p_max, h_c) converge as C falls (their
/// distance to the C = 0.5 value shrinks from C = 8 down to C = 1) and are within 0.5%
/// of it at the default C = 1.
#[test]
#[ignore]
fn time_step_convergence_table() {
    let lub = atf50();
    let mut rows = Vec::new();
    println!("  C   steps   mean D [N s/m^2]   p_max over pass [GPa]   h_c(25.0 mm) [um]");
    for c in [0.5, 1.0, 2.0, 4.0, 8.0] {
        let pass = tooth_pass(DEFAULT_NODES, c);
        let out = pass_without_substeps(&lub, &pass);
        let mean = out.iter().map(|s| s.damping_per_length).sum::<f64>() / out.len() as f64;
        let pmax = out.iter().map(|s| s.max_pressure).fold(0.0, f64::max);
        let k = pass
            .iter()
            .position(|(t, _)| {
                S_SAP + BASE_RADIUS * 500.0 * std::f64::consts::PI / 30.0 * t >= 25.0e-3
            })
            .unwrap();
        println!(
            "{c:4} {:6} {mean:16.6e} {:20.4} {:18.5}",
            out.len() - 1,
            pmax * 1e-9,
            out[k].central_film * 1e6
        );
        rows.push((c, mean, pmax, out[k].central_film));
    }
    let (_, mean_fine, pmax_fine, hc_fine) = rows[0];
    let spread = rows[..3]
        .iter()
        .map(|r| (r.1 / mean_fine - 1.0).abs())
        .fold(0.0, f64::max);
    assert!(
        spread < 1e-3,
        "mean D over C = 0.5..2 spreads by {spread:.2e}"
    );
    let dist =
        |r: &(f64, f64, f64, f64)| ((r.2 / pmax_fine - 1.0).abs(), (r.3 / hc_fine - 1.0).abs());
    for pair in rows[1..].windows(2) {
        let (finer, coarser) = (dist(&pair[0]), dist(&pair[1]));
        assert!(
            finer.0 < coarser.0 && finer.1 < coarser.1,
            "p_max / h_c do not converge between C = {} and {}",
            pair[0].0,
            pair[1].0
        );
    }
    let (dp, dh) = dist(&rows[1]);
    assert!(
        dp < 5e-3 && dh < 5e-3,
        "C = 1: p_max {dp:.2e}, h_c {dh:.2e} from C = 0.5 (> 0.5%)"
    );
}

/// Sparse sampling is sub-stepped: a pass given at Courant 4 (e.g. a 400-sample load table)
/// is advanced at Courant 1 internally; its mean damping matches the finely sampled pass
/// within 0.1% (the C = 0.5..2 spread of the time-step table), and profiles come back at
/// the requested stride.
#[test]
fn sparse_instants_are_sub_stepped() {
    let lub = atf50();
    let fine = transient_pass(
        &lub,
        &tooth_pass(DEFAULT_NODES, 1.0),
        &EhlOptions::default(),
    )
    .unwrap();
    let sparse_instants = tooth_pass(DEFAULT_NODES, 4.0);
    let (sparse, profiles) =
        transient_pass_with_profiles(&lub, &sparse_instants, &EhlOptions::default(), 100).unwrap();
    let mean =
        |v: &[StepSummary]| v.iter().map(|s| s.damping_per_length).sum::<f64>() / v.len() as f64;
    let (a, b) = (mean(&fine), mean(&sparse));
    println!("mean D: fine {a:.6e}, sparse + sub-steps {b:.6e}");
    assert!((a / b - 1.0).abs() < 1e-3);
    assert_eq!(profiles.len(), 1 + (sparse_instants.len() - 1) / 100);
    assert_eq!(profiles[1].1.p.len(), DEFAULT_NODES);
}

/// Position \[m\] and value \[Pa\] of the largest local pressure maximum with x in (lo, hi).
fn largest_peak(s: &EhlSolution, lo: f64, hi: f64) -> Option<(f64, f64)> {
    (1..s.p.len() - 1)
        .filter(|&i| s.x[i] > lo && s.x[i] < hi && s.p[i] > s.p[i - 1] && s.p[i] >= s.p[i + 1])
        .map(|i| (s.x[i], s.p[i]))
        .max_by(|a, b| a.1.total_cmp(&b.1))
}

/// The pressure ripple of the LPSTC load jump (W/2 -> W, SRR 0.085 as at LPSTC): a
/// pressure peak forms at the inlet, above the steady maximum, and travels through the
/// contact with the entrainment speed (the squeeze wave is convected by u_r: Venner and
/// Lubrecht 2000, transient line contacts). Asserted: the peak exceeds the steady p_max by
/// 20% at t = 0.5 a/u_r; it moves downstream at 0.75..1.25 u_r between 0.5 and 1.5 a/u_r.
#[test]
fn load_jump_ripple_travels_with_the_entrainment_speed() {
    let lub = atf50();
    let c0 =
        ContactConditions::from_rolling_sliding(W_SINGLE / 2.0, 12.826e-3, 1.343, 0.114, E_PRIME);
    let c1 = ContactConditions {
        load_per_length: W_SINGLE,
        ..c0
    };
    let opts = EhlOptions::default();
    let steady = solve_steady(&lub, &c1, &opts).unwrap();
    let mut solver = TransientSolver::new(&lub, &c1, 0.0, &c0, &opts).unwrap();
    let b = c1.hertz_half_width();
    let transit = b / c1.rolling_speed();
    let dt = solver.default_time_step();
    let mut peaks = Vec::new();
    for target in [0.5, 1.5] {
        while solver.time() < target * transit - 0.5 * dt {
            let t = solver.time() + dt;
            solver.step(t, &c1).unwrap();
        }
        let s = solver.solution();
        let (x, p) = largest_peak(&s, -b, b).expect("a pressure peak in the contact");
        println!(
            "t = {:.2} a/u_r: peak {:.3} GPa at x = {:.2} b (steady p_max {:.3} GPa)",
            solver.time() / transit,
            p * 1e-9,
            x / b,
            steady.max_pressure * 1e-9
        );
        peaks.push((solver.time(), x, p));
    }
    assert!(peaks[0].2 > 1.2 * steady.max_pressure && peaks[0].1 < 0.0);
    let speed = (peaks[1].1 - peaks[0].1) / (peaks[1].0 - peaks[0].0);
    println!("ripple speed {:.3} u_r", speed / c1.rolling_speed());
    assert!((speed / c1.rolling_speed() - 1.0).abs() < 0.25);
}

/// Grid convergence of the tooth pass (the table of docs/ehl.md sec. 6; behind #[ignore]
/// with the time-step study): mean and maximum D, and p_max over the pass for
/// N = 129, 257, 513 at C = 1. Asserted: mean and max D change by less than the EHL
/// module's 1% grid criterion (docs/ehl.md sec. 6) from 257 to 513 nodes, and by less
/// than from 129 to 257 (they converge); the ripple after LPSTC lifts p_max over the pass
/// above 1.2 x the steady Hertz pressure of the single-pair zone at every N (the squeeze
/// ripple of docs/model.md sec. 8; its height itself is not grid-converged at 513).
#[test]
#[ignore]
fn transient_grid_convergence_table() {
    let lub = atf50();
    let omega = 500.0 * std::f64::consts::PI / 30.0;
    let hertz = conditions_at(S_PITCH, omega).hertz_pressure();
    let mut rows = Vec::new();
    println!("    N   steps   mean D [N s/m^2]   max D [N s/m^2]   p_max [GPa]");
    for n in [129, 257, 513] {
        let pass = tooth_pass(n, 1.0);
        let opts = EhlOptions {
            nodes: n,
            ..Default::default()
        };
        let out = transient_pass(&lub, &pass, &opts).unwrap();
        let mean = out.iter().map(|s| s.damping_per_length).sum::<f64>() / out.len() as f64;
        let dmax = out.iter().map(|s| s.damping_per_length).fold(0.0, f64::max);
        let pmax = out.iter().map(|s| s.max_pressure).fold(0.0, f64::max);
        println!(
            "{n:5} {:7} {mean:16.6e} {dmax:16.6e} {:12.4}",
            out.len() - 1,
            pmax * 1e-9
        );
        assert!(
            pmax > 1.2 * hertz,
            "N = {n}: p_max {pmax:.4e} Pa, no squeeze ripple above 1.2 x p_h = {hertz:.4e} Pa"
        );
        rows.push((mean, dmax));
    }
    let rel = |a: f64, b: f64| (b / a - 1.0).abs();
    let (coarse, mid, fine) = (rows[0], rows[1], rows[2]);
    for (what, c, m, f) in [
        ("mean D", coarse.0, mid.0, fine.0),
        ("max D", coarse.1, mid.1, fine.1),
    ] {
        assert!(
            rel(m, f) < 0.01,
            "{what}: 257 -> 513 changes by {:.3e}",
            rel(m, f)
        );
        assert!(
            rel(m, f) < rel(c, m),
            "{what}: no convergence ({:.3e} then {:.3e})",
            rel(c, m),
            rel(m, f)
        );
    }
}
