//! docs/validation.md sec. 4, cases B and C (Kahraman & Singh 1990/1991 type
//! single-DOF backlash oscillator), reproduced THROUGH THE GEARPAIR DYNAMICS
//! CODE: `Dynamics` (same backlash function, eq. 2, same ConstantZeta
//! damping) stepped by `integrator::advance` (same RK4 with located events).
//!
//! # Mapping of the dimensionless SDOF onto the two-DOF model
//!
//! Reference: x'' + 2 zeta x' + kbar(tau) g(x) = Fm + sum_j Fe_j (jW)^2 cos(jW tau),
//! g the dead zone of half-width 1, kbar = 1 - sum_j k_j cos(jW tau).
//!
//! The relative coordinate of eqs. (10a,b) obeys exactly (eq. 12a)
//!   m_e q'' + c q' + k(s) g_b(q - e(s)) = F_e,   F_e = m_e (r1 T1/J1 + r2 T2/J2),
//! with c = 2 zeta sqrt(k_m m_e) on q' = r1 w1 - r2 w2. With tau = w_n t,
//! w_n = sqrt(k_m/m_e), q^ = q/b, e^ = e/b this is
//!   q^'' + 2 zeta q^' + (k/k_m) g(q^ - e^) = F_e/(k_m b).
//! Choices: (i) a pinion inertia J1 = 1e9 J2, so w1 is constant to ~1e-9
//! and the mesh phase s = r1 w1 t advances uniformly: mesh angle
//! psi = 2 pi s/p_b = W tau with W = (2 pi r1 w1/p_b)/w_n; (ii) k(s) = k_m
//! kbar(psi); (iii) T2 = r2 Fm k_m b, T1 = T2 r1/r2 so F_e/(k_m b) = Fm;
//! (iv) the forcing enters as an ste: with x = q^ - e^ the equation becomes
//! x'' + 2 zeta x' + kbar g(x) = Fm - e^'' - 2 zeta e^', which is the
//! reference when e^ = sum_j Re(E_j exp(i j psi)), E_j = Fe_j jW/(jW - 2 i zeta)
//! (solving -e^'' - 2 zeta e^' = sum Fe_j (jW)^2 cos(j W tau)). This is exact,
//! not an approximation; the table resolves e^ and kbar with 512 knots per
//! period (interpolation error (2 pi j/512)^2/8 < 2e-4 relative).
//!
//! Sweep as in the reference: state (q, v) carried from one W to the next
//! (a new table per W), 400 forcing periods per W, the last 40 measured,
//! amplitude = half peak-to-peak of x = q^ - e^, substep = 1/400 of the
//! forcing period (the reference's 400 RK4 steps per period; the natural-
//! period bound 1/40 is looser there).

#[path = "dynamics_support.rs"]
mod support;

use gearpair::dynamics::integrator::{Settings, Statistics, advance};
use gearpair::dynamics::{DTE, DTE_RATE, Dynamics, OMEGA1, PHASE};
use gearpair::model::io::Inputs;
use gearpair::model::mesh_table::MeshPoint;
use gearpair::model::params::DampingModel;
use std::f64::consts::PI;
use support::*;

/// Dimensional scales of the mapping (any positive values give the same
/// dimensionless result): k_m \[N/m\], half backlash b \[m\], m_e \[kg\].
const K_MEAN: f64 = 4.0e8;
const HALF_BACKLASH: f64 = 68.0e-6;
const EQUIVALENT_MASS: f64 = 0.776;
/// J1 / J2 (uniform mesh phase, see the module docs).
const INERTIA_RATIO: f64 = 1.0e9;
/// Table knots per mesh period.
const KNOTS: usize = 512;
/// Reference protocol (docs/validation.md sec. 4).
const PERIODS: usize = 400;
const MEASURED: usize = 40;
const STEPS_PER_PERIOD: usize = 400;

struct Case {
    zeta: f64,
    fm: f64,
    fe: &'static [f64],
    k: &'static [f64],
}

/// docs/validation.md sec. 4, case B.
const CASE_B: Case = Case {
    zeta: 0.05,
    fm: 0.1,
    fe: &[0.05],
    k: &[],
};
/// docs/validation.md sec. 4, case C (the KS1991 set).
const CASE_C: Case = Case {
    zeta: 0.05,
    fm: 0.1,
    fe: &[0.01, 0.004, 0.002],
    k: &[0.2, 0.1, 0.05],
};

struct Oscillator {
    j1: f64,
    j2: f64,
    r: f64,
    omega_n: f64,
}

impl Oscillator {
    fn new() -> Oscillator {
        let r = BASE_RADIUS;
        // m_e = J1 J2/(J1 r^2 + J2 r^2) = EQUIVALENT_MASS with J1 = ratio J2.
        let j2 = EQUIVALENT_MASS * r * r * (1.0 + 1.0 / INERTIA_RATIO);
        Oscillator {
            j1: INERTIA_RATIO * j2,
            j2,
            r,
            omega_n: (K_MEAN / EQUIVALENT_MASS).sqrt(),
        }
    }

    /// The dynamics at forcing frequency `w` (W = w_mesh / w_n).
    fn dynamics(&self, case: &Case, w: f64) -> Dynamics {
        let p = params(self.j1, self.j2, DampingModel::ConstantZeta, case.zeta, 0.0);
        let p = gearpair::model::params::ModelParameters {
            max_step_mesh_fraction: 1.0 / STEPS_PER_PERIOD as f64,
            ..p
        };
        let mesh = mesh_model(&p, 2.0 * HALF_BACKLASH, KNOTS, |s| {
            let psi = 2.0 * PI * s / BASE_PITCH;
            let kbar = 1.0
                - case
                    .k
                    .iter()
                    .enumerate()
                    .map(|(j, kj)| kj * ((j + 1) as f64 * psi).cos())
                    .sum::<f64>();
            let e_hat: f64 = case
                .fe
                .iter()
                .enumerate()
                .map(|(j, fe)| {
                    let jw = (j + 1) as f64 * w;
                    // E_j = Fe_j jW/(jW - 2 i zeta): modulus and argument.
                    let modulus = fe * jw / (jw * jw + 4.0 * case.zeta * case.zeta).sqrt();
                    let arg = (2.0 * case.zeta).atan2(jw);
                    modulus * ((j + 1) as f64 * psi + arg).cos()
                })
                .sum();
            MeshPoint {
                stiffness: K_MEAN * kbar,
                ste: HALF_BACKLASH * e_hat,
                ..Default::default()
            }
        });
        // The table mean of kbar is 1 up to the interpolation error: use the
        // exact k_m of the mapping.
        let mesh = gearpair::model::mesh_model::MeshModel {
            mean_stiffness: K_MEAN,
            equivalent_mass: EQUIVALENT_MASS,
            ..mesh
        };
        Dynamics::new(&p, mesh).unwrap()
    }

    fn pinion_speed(&self, w: f64) -> f64 {
        w * self.omega_n * BASE_PITCH / (2.0 * PI * self.r)
    }

    fn inputs(&self, case: &Case) -> Inputs {
        let t2 = self.r * case.fm * K_MEAN * HALF_BACKLASH;
        Inputs {
            t1: t2,
            t2,
            ..Default::default()
        }
    }
}

/// How the forcing phase passes from one frequency to the next.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Protocol {
    /// The mesh phase runs on (what a gear does when its speed changes).
    PhaseContinuous,
    /// Each frequency restarts at tau = 0 with the last (x, x') as initial
    /// condition (the usual sweep script: one fresh RK4 run per W).
    PhaseReset,
}

/// e^ and de^/dtau at mesh angle psi for frequency w (module docs).
fn ste_hat(case: &Case, w: f64, psi: f64) -> (f64, f64) {
    let (mut e, mut de) = (0.0, 0.0);
    for (j, fe) in case.fe.iter().enumerate() {
        let jw = (j + 1) as f64 * w;
        let modulus = fe * jw / (jw * jw + 4.0 * case.zeta * case.zeta).sqrt();
        let arg = (2.0 * case.zeta).atan2(jw);
        let angle = (j + 1) as f64 * psi + arg;
        e += modulus * angle.cos();
        de -= modulus * jw * angle.sin();
    }
    (e, de)
}

/// Sweeps `ws` carrying the state; returns the amplitudes.
fn sweep(
    case: &Case,
    ws: &[f64],
    protocol: Protocol,
    carry: &mut Option<(f64, gearpair::dynamics::DynState)>,
) -> Vec<f64> {
    let osc = Oscillator::new();
    let inputs = osc.inputs(case);
    let mut out = Vec::new();
    let mut stats = Statistics::default();
    for &w in ws {
        let dynamics = osc.dynamics(case, w);
        let settings = Settings::new(1.0 / STEPS_PER_PERIOD as f64);
        let mut st = match carry.take() {
            Some((w_old, mut s)) => {
                if protocol == Protocol::PhaseReset {
                    // Carry x = q^ - e^ and x' exactly; restart the forcing at psi = 0.
                    let psi = 2.0 * PI * s.y[PHASE] / BASE_PITCH;
                    let (e_old, de_old) = ste_hat(case, w_old, psi);
                    let (e_new, de_new) = ste_hat(case, w, 0.0);
                    let x = s.y[DTE] / HALF_BACKLASH - e_old;
                    let dx = s.y[DTE_RATE] / (HALF_BACKLASH * osc.omega_n) - de_old;
                    s.y[DTE] = (x + e_new) * HALF_BACKLASH;
                    s.y[DTE_RATE] = (dx + de_new) * HALF_BACKLASH * osc.omega_n;
                    s.y[PHASE] = 0.0;
                    s.cycles = 0;
                }
                s.y[OMEGA1] = osc.pinion_speed(w);
                s.segment = dynamics.segment_of(s.y[PHASE], true);
                s
            }
            None => {
                // Start at rest on the static equilibrium of the mean load.
                let q = (case.fm + 1.0) * HALF_BACKLASH;
                state(&dynamics, q, 0.0, osc.pinion_speed(w))
            }
        };
        let period = 2.0 * PI / (w * osc.omega_n);
        advance(
            &dynamics,
            &mut st,
            &inputs,
            (PERIODS - MEASURED) as f64 * period,
            &settings,
            &mut stats,
        )
        .unwrap();
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        let dt = period / STEPS_PER_PERIOD as f64;
        for _ in 0..MEASURED * STEPS_PER_PERIOD {
            advance(&dynamics, &mut st, &inputs, dt, &settings, &mut stats).unwrap();
            let x = dynamics.relative_displacement(&st.y, st.segment) / HALF_BACKLASH;
            lo = lo.min(x);
            hi = hi.max(x);
        }
        out.push((hi - lo) / 2.0);
        *carry = Some((w, st));
    }
    out
}

/// Grid from `a` to `b` with step `d` (inclusive, rounded to 1e-9).
fn grid(a: f64, b: f64, d: f64) -> Vec<f64> {
    let n = ((b - a) / d).abs().round() as usize;
    (0..=n)
        .map(|i| ((a + (b - a) * i as f64 / n as f64) * 1e9).round() / 1e9)
        .collect()
}

struct Sweep {
    up: Vec<(f64, f64)>,
    down: Vec<(f64, f64)>,
}

fn up_and_down(case: &Case, a: f64, b: f64, d: f64, protocol: Protocol) -> Sweep {
    let ws = grid(a, b, d);
    let mut carry = None;
    let up: Vec<(f64, f64)> = ws
        .iter()
        .copied()
        .zip(sweep(case, &ws, protocol, &mut carry))
        .collect();
    let back: Vec<f64> = ws.iter().rev().copied().collect();
    let down: Vec<(f64, f64)> = back
        .iter()
        .copied()
        .zip(sweep(case, &back, protocol, &mut carry))
        .collect();
    Sweep { up, down }
}

/// The frequency of the largest amplitude change between neighbours: the
/// midpoint of the two grid points, and the amplitudes before / after.
fn jump(curve: &[(f64, f64)]) -> (f64, f64, f64) {
    curve
        .windows(2)
        .map(|w| ((w[0].0 + w[1].0) / 2.0, w[0].1, w[1].1))
        .max_by(|a, b| (a.2 - a.1).abs().total_cmp(&(b.2 - b.1).abs()))
        .unwrap()
}

fn print(name: &str, s: &Sweep) {
    println!("{name}: W, amplitude (up) | W, amplitude (down)");
    for (u, d) in s.up.iter().zip(s.down.iter().rev()) {
        println!("  {:.4} {:.4} | {:.4} {:.4}", u.0, u.1, d.0, d.1);
    }
}

/// An independent plain RK4 of the reference ODE itself (no event
/// location, fixed 400 steps per forcing period, tau restarting at 0 for
/// each W with the last (x, x')): the protocol of `Protocol::PhaseReset`.
fn reference_sweep(case: &Case, ws: &[f64], carry: &mut (f64, f64)) -> Vec<f64> {
    reference_sweep_timed(case, ws, carry, &mut None)
}

/// `reference_sweep`; with `global_tau = Some(tau)` the forcing time runs on
/// across frequencies (cos(W tau) with a global tau: the forcing phase
/// jumps by (W_new - W_old) tau at each change of W).
fn reference_sweep_timed(
    case: &Case,
    ws: &[f64],
    carry: &mut (f64, f64),
    global_tau: &mut Option<f64>,
) -> Vec<f64> {
    let g = |x: f64| {
        if x > 1.0 {
            x - 1.0
        } else if x < -1.0 {
            x + 1.0
        } else {
            0.0
        }
    };
    let mut out = Vec::new();
    for &w in ws {
        let f = |t: f64, x: f64, v: f64| {
            let mut kbar = 1.0;
            let mut force = case.fm;
            for (j, kj) in case.k.iter().enumerate() {
                kbar -= kj * ((j + 1) as f64 * w * t).cos();
            }
            for (j, fe) in case.fe.iter().enumerate() {
                let jw = (j + 1) as f64 * w;
                force += fe * jw * jw * (jw * t).cos();
            }
            (v, force - 2.0 * case.zeta * v - kbar * g(x))
        };
        let h = 2.0 * PI / w / STEPS_PER_PERIOD as f64;
        let (mut x, mut v) = *carry;
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        let t0 = global_tau.unwrap_or(0.0);
        for n in 0..PERIODS * STEPS_PER_PERIOD {
            let t = t0 + n as f64 * h;
            let (a1, b1) = f(t, x, v);
            let (a2, b2) = f(t + h / 2.0, x + h / 2.0 * a1, v + h / 2.0 * b1);
            let (a3, b3) = f(t + h / 2.0, x + h / 2.0 * a2, v + h / 2.0 * b2);
            let (a4, b4) = f(t + h, x + h * a3, v + h * b3);
            x += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
            v += h / 6.0 * (b1 + 2.0 * b2 + 2.0 * b3 + b4);
            if n >= (PERIODS - MEASURED) * STEPS_PER_PERIOD {
                lo = lo.min(x);
                hi = hi.max(x);
            }
        }
        *carry = (x, v);
        if let Some(tau) = global_tau.as_mut() {
            *tau = t0 + (PERIODS * STEPS_PER_PERIOD) as f64 * h;
        }
        out.push((hi - lo) / 2.0);
    }
    out
}

fn reference_up_and_down(case: &Case, a: f64, b: f64, d: f64) -> Sweep {
    let ws = grid(a, b, d);
    let mut carry = (1.0 + case.fm, 0.0);
    let up = ws
        .iter()
        .copied()
        .zip(reference_sweep(case, &ws, &mut carry))
        .collect();
    let back: Vec<f64> = ws.iter().rev().copied().collect();
    let down = back
        .iter()
        .copied()
        .zip(reference_sweep(case, &back, &mut carry))
        .collect();
    Sweep { up, down }
}

/// Amplitude of `curve` at frequency `w`.
fn at(curve: &[(f64, f64)], w: f64) -> f64 {
    curve
        .iter()
        .find(|p| (p.0 - w).abs() < 1e-9)
        .map(|p| p.1)
        .unwrap()
}

/// The checks shared by cases B and C (see the test docs).
fn check(name: &str, case: &Case, table: &[(f64, Option<f64>, f64)]) {
    let ours = up_and_down(case, 0.70, 0.85, 0.005, Protocol::PhaseReset);
    let reference = reference_up_and_down(case, 0.70, 0.85, 0.005);
    print(name, &ours);
    // (1) The gearpair core against the independent RK4 of the reference
    // ODE, same protocol: every amplitude within 1 % (the two differ only by
    // the corner location of the core, an O(h^2) effect at 400 steps per
    // period: (2 pi/400)^2 ~ 2.5e-4 relative).
    let mut worst = 0.0f64;
    for (a, b) in ours
        .up
        .iter()
        .chain(ours.down.iter())
        .zip(reference.up.iter().chain(reference.down.iter()))
    {
        worst = worst.max((a.1 - b.1).abs() / b.1);
    }
    println!("{name}: largest relative difference to the independent RK4: {worst:.2e}");
    assert!(
        worst < 0.01,
        "{name}: core and independent RK4 differ by {worst}"
    );
    let (wu, a0, a1) = jump(&ours.up);
    let (wd, b0, b1) = jump(&ours.down);
    // A change below this is branch curvature, not a jump (the branches
    // differ by > 0.15 here).
    const JUMP: f64 = 0.05;
    if (b1 - b0).abs() < JUMP {
        println!(
            "{name}: no jump down within the coarse grid (the high branch goes on below 0.70)"
        );
    }
    let (ru, _, _) = jump(&reference.up);
    let (rd, _, _) = jump(&reference.down);
    println!(
        "{name}: jump up at W = {wu:.4} ({a0:.3} -> {a1:.3}), down at W = {wd:.4} ({b0:.3} -> {b1:.3}); \
         independent RK4: up {ru:.4}, down {rd:.4}"
    );
    // (2) Jump frequencies of the same protocol within 0.01.
    assert!(
        (wu - ru).abs() <= 0.01 && (wd - rd).abs() <= 0.01,
        "{name}: jumps differ from the independent RK4"
    );
    // (3) The table's branch amplitudes: at each tabulated jump frequency
    // both branches exist and their amplitudes match the table within 3 %.
    for &(w, low, high) in table {
        let (l, h) = (at(&ours.up, w), at(&ours.down, w));
        println!(
            "{name}: W = {w}: low branch {l:.4} (table {low:?}), high branch {h:.4} (table {high})"
        );
        if let Some(low) = low {
            assert!(
                (l - low).abs() <= 0.03 * low,
                "{name}: low branch at {w}: {l} vs {low}"
            );
        }
        assert!(
            (h - high).abs() <= 0.03 * high,
            "{name}: high branch at {w}: {h} vs {high}"
        );
    }
}

/// docs/validation.md sec. 4, case B.
///
/// REFERENCE DISAGREEMENT (reported): the table's jump frequencies (up
/// 0.795, down 0.775) are not where this sweep jumps. With the state (and
/// the forcing phase, or a restarted phase) carried, the low branch lasts up
/// to W = 0.8275 and the high branch down to W = 0.7075 (their saddle-node
/// ends); an independent plain RK4 of the reference ODE with the same
/// protocol gives the same numbers to 4 digits. The table's amplitude pairs
/// at 0.795 (0.083 -> 0.288) and 0.775 (0.301 -> 0.073) ARE reproduced: they
/// are points of the two coexisting branches. A sweep whose forcing phase
/// jumps at each change of W (a global tau in cos(W tau)) leaves a branch
/// early, wherever the kick lands (we see 0.79 and 0.81): the table's jump
/// frequencies depend on that detail of the reference script, not on the
/// model. `case_b_full_sweep` prints the phase-continuous sweep as well.
#[test]
fn case_b_primary_resonance() {
    check(
        "case B",
        &CASE_B,
        &[(0.795, Some(0.083), 0.288), (0.775, Some(0.073), 0.301)],
    );
}

/// docs/validation.md sec. 4, case C (same note on the jump frequencies as case B):
/// table amplitudes at the primary jump up 0.79 (0.076 -> 0.265) and the
/// peak 0.273 at 0.78 (docs/validation.md sec. 4).
#[test]
fn case_c_primary_resonance() {
    check(
        "case C",
        &CASE_C,
        &[(0.79, Some(0.076), 0.265), (0.78, None, 0.273)],
    );
}

/// Full sweeps W = 0.25 .. 1.0 (step 0.005) of cases B and C, both
/// protocols, printed (about a minute in release). Run with
/// `cargo test --release --test dynamics_nonlinear_cases -- --ignored --nocapture`.
///
/// Asserted: (1) for both protocols the jumps up and down of the primary
/// resonance lie within 0.01 of those of the independent RK4 over the same
/// full range (the criterion of `check`); (2) case C's superharmonic
/// windows (below); (3) the reference ODE with a global tau, whose forcing
/// phase jumps at each change of W, jumps up no later and down no earlier
/// than the phase-continuous sweep (it leaves a branch early; see
/// `case_b_primary_resonance`), one grid step (0.005) allowed.
#[test]
#[ignore]
fn full_sweeps() {
    // The jumps (up, down) of the phase-continuous sweep, per case.
    let mut continuous_jumps = Vec::new();
    for (name, case) in [("case B", &CASE_B), ("case C", &CASE_C)] {
        let reference = reference_up_and_down(case, 0.25, 1.0, 0.005);
        let (ru, _, _) = jump(&reference.up);
        let (rd, _, _) = jump(&reference.down);
        println!("{name}, independent RK4: jump up {ru:.4}, down {rd:.4}");
        for protocol in [Protocol::PhaseReset, Protocol::PhaseContinuous] {
            let s = up_and_down(case, 0.25, 1.0, 0.005, protocol);
            print(&format!("{name}, {protocol:?}"), &s);
            let (wu, a0, a1) = jump(&s.up);
            let (wd, b0, b1) = jump(&s.down);
            println!(
                "{name}, {protocol:?}: jump up {wu:.4} ({a0:.3} -> {a1:.3}), down {wd:.4} ({b0:.3} -> {b1:.3})"
            );
            assert!(
                (wu - ru).abs() <= 0.01 && (wd - rd).abs() <= 0.01,
                "{name}, {protocol:?}: jumps at {wu}/{wd}, independent RK4 at {ru}/{rd}"
            );
            if protocol == Protocol::PhaseContinuous {
                continuous_jumps.push((wu, wd));
            }
            if name == "case C" {
                // docs/validation.md sec. 4, case C: superharmonic windows near
                // W = 0.32-0.35 and 0.45-0.54: the largest amplitude inside
                // each window exceeds 1.5x the amplitude just outside it
                // (a stated, loose criterion: the table gives no amplitudes).
                let peak_in = |a: f64, b: f64| {
                    s.up.iter()
                        .filter(|p| p.0 >= a - 1e-9 && p.0 <= b + 1e-9)
                        .map(|p| p.1)
                        .fold(0.0, f64::max)
                };
                for (lo, hi, left, right) in [(0.32, 0.35, 0.28, 0.39), (0.45, 0.54, 0.40, 0.58)] {
                    let inside = peak_in(lo, hi);
                    let outside = at(&s.up, left).max(at(&s.up, right));
                    println!("{name}: window {lo}-{hi}: peak {inside:.4}, outside {outside:.4}");
                    assert!(
                        inside > 1.5 * outside,
                        "{name}: no superharmonic window at {lo}-{hi}"
                    );
                }
            }
        }
    }
    // The reference ODE with a global tau (forcing phase jumps at each W).
    for (k, (name, case)) in [("case B", &CASE_B), ("case C", &CASE_C)]
        .into_iter()
        .enumerate()
    {
        let ws = grid(0.70, 0.85, 0.005);
        let back: Vec<f64> = ws.iter().rev().copied().collect();
        let (mut carry, mut tau) = ((1.0 + case.fm, 0.0), Some(0.0));
        let up: Vec<(f64, f64)> = ws
            .iter()
            .copied()
            .zip(reference_sweep_timed(case, &ws, &mut carry, &mut tau))
            .collect();
        let down: Vec<(f64, f64)> = back
            .iter()
            .copied()
            .zip(reference_sweep_timed(case, &back, &mut carry, &mut tau))
            .collect();
        let global = Sweep { up, down };
        print(
            &format!("{name}, independent RK4 with a global tau"),
            &global,
        );
        let (gu, _, _) = jump(&global.up);
        let (gd, _, _) = jump(&global.down);
        let (cu, cd) = continuous_jumps[k];
        println!(
            "{name}, global tau: jump up {gu:.4}, down {gd:.4} (phase-continuous: {cu:.4}, {cd:.4})"
        );
        const GRID_STEP: f64 = 0.005;
        assert!(
            gu <= cu + GRID_STEP + 1e-9 && gd >= cd - GRID_STEP - 1e-9,
            "{name}: the global-tau sweep stays on a branch longer than the phase-continuous one"
        );
    }
}

/// Cases B and C through the sweep engine (`commands::sweep::sweep_models`,
/// the code of `gearpair sweep`): the same mapping (`Oscillator`), one point
/// model per W (grid w_min..0.85, step 0.005), up then down, each point from
/// the previous one's state (phase continuous) and run to the sweep's own
/// steady-state criterion instead of a fixed 400 periods. Checked:
/// (1) the branch amplitudes of docs/validation.md sec. 4 (the tables of
/// `case_b_primary_resonance` / `case_c_primary_resonance`) within 3 %,
/// the low branch from the up sweep, the high one from the down sweep;
/// (2) the jumps located: the largest neighbour-to-neighbour change of each
/// direction is a jump (> 0.05; the branches differ by > 0.15) and lies
/// within one grid step (0.005, the notes' tolerance on jump frequencies)
/// of the jump of the independent RK4 of the reference ODE
/// (`reference_up_and_down`, same grid; for case B the saddle-node ends
/// 0.8275 up and 0.7075 down, see the REFERENCE DISAGREEMENT note of
/// `case_b_primary_resonance`). Case C's high branch goes on below the grid
/// in both (no down jump down to W = 0.60 either: 0.45 at 0.62), so there
/// the check is that neither jumps.
fn check_through_sweep(name: &str, case: &Case, w_min: f64, table: &[(f64, Option<f64>, f64)]) {
    use gearpair::commands::sweep::{Directions, PointModel, PointStatus, SteadyOptions};
    let osc = Oscillator::new();
    let ws = grid(w_min, 0.85, 0.005);
    let models: Vec<PointModel> = ws
        .iter()
        .map(|&w| {
            let d = osc.dynamics(case, w);
            // The held speed is the dynamics' nominal speed.
            let p = params(osc.j1, osc.j2, DampingModel::ConstantZeta, case.zeta, 0.0);
            let p = gearpair::model::params::ModelParameters {
                nominal_speed: osc.pinion_speed(w),
                max_step_mesh_fraction: 1.0 / STEPS_PER_PERIOD as f64,
                ..p
            };
            PointModel {
                dynamics: Dynamics::new(&p, d.mesh().clone()).unwrap(),
                inputs: osc.inputs(case),
                settings: Settings::new(1.0 / STEPS_PER_PERIOD as f64),
                static_force: osc.inputs(case).t1 / osc.r,
            }
        })
        .collect();
    let points = gearpair::commands::sweep::sweep_models(
        &models,
        Directions::Both,
        &SteadyOptions::default(),
        &|_, _, _| {},
    );
    for p in &points {
        assert_ne!(p.status, PointStatus::Failed, "{name}: {:?}", p.error);
    }
    let n = ws.len();
    let amp = |i: usize| points[i].relative_displacement_pp.unwrap() / (2.0 * HALF_BACKLASH);
    let up: Vec<(f64, f64)> = (0..n).map(|i| (ws[i], amp(i))).collect();
    let down: Vec<(f64, f64)> = (0..n).map(|i| (ws[n - 1 - i], amp(n + i))).collect();
    let s = Sweep { up, down };
    print(&format!("{name} through the sweep"), &s);
    for &(w, low, high) in table {
        let (l, h) = (at(&s.up, w), at(&s.down, w));
        println!("{name}, sweep: W = {w}: low {l:.4} (table {low:?}), high {h:.4} (table {high})");
        if let Some(low) = low {
            assert!(
                (l - low).abs() <= 0.03 * low,
                "{name}: low branch at {w}: {l}"
            );
        }
        assert!(
            (h - high).abs() <= 0.03 * high,
            "{name}: high branch at {w}: {h}"
        );
    }
    let reference = reference_up_and_down(case, w_min, 0.85, 0.005);
    // A change below this is branch curvature, not a jump (the branches
    // differ by > 0.15 here).
    const JUMP: f64 = 0.05;
    for (dir, ours, theirs) in [
        ("up", &s.up, &reference.up),
        ("down", &s.down, &reference.down),
    ] {
        let (w, a0, a1) = jump(ours);
        let (rw, r0, r1) = jump(theirs);
        println!(
            "{name}, sweep: largest change {dir} at W = {w:.4} ({a0:.3} -> {a1:.3}); \
             independent RK4: W = {rw:.4} ({r0:.3} -> {r1:.3})"
        );
        if (r1 - r0).abs() > JUMP {
            assert!((a1 - a0).abs() > JUMP, "{name}: no jump {dir}");
            assert!(
                (w - rw).abs() <= 0.005 + 1e-9,
                "{name}: jump {dir} at {w}, RK4 {rw}"
            );
        } else {
            // The branch goes on past the grid end in both computations.
            assert!(
                (a1 - a0).abs() <= JUMP,
                "{name}: a jump {dir} at {w} the RK4 does not have"
            );
        }
    }
    let (wu, a0, a1) = jump(&s.up);
    assert!((a1 - a0).abs() > JUMP, "{name}: no primary jump up at {wu}");
}

#[test]
fn case_b_through_the_sweep() {
    check_through_sweep(
        "case B",
        &CASE_B,
        0.70,
        &[(0.795, Some(0.083), 0.288), (0.775, Some(0.073), 0.301)],
    );
}

#[test]
fn case_c_through_the_sweep() {
    check_through_sweep(
        "case C",
        &CASE_C,
        0.70,
        &[(0.79, Some(0.076), 0.265), (0.78, None, 0.273)],
    );
}
