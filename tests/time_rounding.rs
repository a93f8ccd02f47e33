//! Results do not depend on the host's rounding of communication points
//!. Two hosts that mean the same grid t0 + n h compute it in two
//! ways: fmusim (Reference-FMUs 0.0.39, FMI2CSSimulation.c) takes
//! t_n = t0 + n h and passes h_n = t_{n+1} - t_n (which varies by a few
//! ulps), the FMU Compliance Checker accumulates t += h and passes h. At
//! the LK2011 baseline with the film's damping alone (`ModelParameters::
//! default()`: dampingModel 2, torque mode) the teeth rattled with the
//! simple PEM, and before the FMU's time was quantized a round-off
//! difference grew to 5e-3 on omega1 within 0.05 s; with the refined PEM
//! they stay in contact, and the test asserts the same bit-identity. The
//! FMU integrates over whole ticks of
//! `cosim::TIME_QUANTUM` counted from the start time, so both sequences
//! give the same ticks and bit-identical outputs.

use gearpair::cosim::Slave;
use gearpair::model::io::{Inputs, Outputs};
use gearpair::model::params::ModelParameters;

fn baseline() -> (ModelParameters, Inputs) {
    let p = ModelParameters::default();
    let inputs = Inputs {
        t1: 300.0,
        t2: 300.0,
        reference_speed: p.nominal_speed,
        ..Default::default()
    };
    (p, inputs)
}

/// The outputs after every step of the two hosts' sequences.
fn run(t0: f64, h: f64, steps: usize) -> (Vec<Outputs>, Vec<Outputs>) {
    let (p, inputs) = baseline();
    let mut a = Slave::new(p.clone(), inputs, t0).unwrap();
    let mut b = Slave::new(p, inputs, t0).unwrap();
    let (mut out_a, mut out_b) = (Vec::new(), Vec::new());
    let mut t_b = t0;
    for n in 0..steps {
        // fmusim: t0 + n h, step = next point - this point.
        let t_n = t0 + n as f64 * h;
        let t_next = t0 + (n + 1) as f64 * h;
        a.do_step(t_n, t_next - t_n).unwrap();
        out_a.push(a.outputs());
        // FMU Compliance Checker: t += h.
        b.do_step(t_b, h).unwrap();
        t_b += h;
        out_b.push(b.outputs());
    }
    (out_a, out_b)
}

/// Bit-identical outputs over 0.1 s (past the 0.023 s where the unquantized
/// runs parted) for two start times and two steps, the second start time
/// (1000.3 s) making t0 + n h and t += h differ in many steps. The oracle
/// is equality: both hosts mean the same grid.
#[test]
fn two_hosts_rounding_gives_identical_results() {
    for (t0, h) in [(0.0_f64, 1.0e-4_f64), (1000.3, 2.0e-5)] {
        let steps = (0.1 / h).round() as usize;
        let (a, b) = run(t0, h, steps);
        let mut host_time_differences = 0usize;
        let mut t_b = t0;
        for n in 0..steps {
            let t_next = t0 + (n + 1) as f64 * h;
            t_b += h;
            if t_next != t_b {
                host_time_differences += 1;
            }
        }
        let first = a.iter().zip(&b).position(|(x, y)| x != y);
        let worst = a
            .iter()
            .zip(&b)
            .map(|(x, y)| (x.omega1 - y.omega1).abs() / x.omega1.abs())
            .fold(0.0, f64::max);
        println!(
            "t0 = {t0} s, h = {h} s, {steps} steps: host times differ in {host_time_differences} \
             steps; first differing output at step {first:?}; max |d omega1|/omega1 = {worst:.3e}"
        );
        assert!(host_time_differences > 0, "the two sequences must differ");
        assert_eq!(first, None, "outputs differ");
    }
}
