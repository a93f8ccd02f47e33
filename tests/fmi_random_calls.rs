//! Seeded random sequences of FMI calls with random arguments through the
//! exported C functions: asserts that no call crashes, that every
//! status is one the standard defines (fmi2OK .. fmi2Fatal; fmi2Pending is
//! never returned by a synchronous FMU), and that fmi2Fatal never occurs
//! (it would mean a panic inside the FMU).
//!
//! GEARPAIR_RANDOM_CALLS (default 3000) and GEARPAIR_RANDOM_SEED set the
//! length and the seed; run it under valgrind with
//!     cargo test --release --test fmi_random_calls --no-run
//!     valgrind --error-exitcode=1 --leak-check=full \
//!         --suppressions=tests/valgrind-libtest.supp \
//!         target/release/deps/fmi_random_calls-<hash> --test-threads=1
//! (the suppression covers one block of the test harness, not gearpair;
//! the recorded runs and their summaries are in docs/robustness.md).

mod fmi_common;

use fmi_common::*;
use std::ffi::c_char;

/// xorshift64* (Vigna 2016), enough to pick calls and arguments.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn chance(&mut self, percent: u64) -> bool {
        self.next() % 100 < percent
    }
    /// A real that is often sensible, sometimes extreme or not a number.
    fn real(&mut self, sensible: f64) -> f64 {
        match self.below(10) {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => -sensible,
            3 => 0.0,
            4 => sensible * 1e6,
            _ => sensible * (0.5 + (self.next() % 1000) as f64 / 1000.0),
        }
    }
    fn vr(&mut self, n_vars: usize) -> Vr {
        if self.chance(5) {
            1_000_000 + self.below(10) as Vr
        } else {
            self.below(n_vars) as Vr
        }
    }
}

fn env_number(name: &str, default: u64) -> u64 {
    std::env::var(name)
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

#[test]
fn random_call_sequences_never_crash() {
    let api = Api::load();
    let calls = env_number("GEARPAIR_RANDOM_CALLS", 3000);
    let seed = env_number("GEARPAIR_RANDOM_SEED", 0x6765_6172_7061_6972); // "gearpair"
    let mut rng = Rng(seed | 1);
    let n_vars = gearpair::fmi2::variables::VARIABLES.len();
    let mut instances: Vec<Instance> = Vec::new();
    let mut states: Vec<(usize, State)> = Vec::new();
    let mut buffers: Vec<Vec<u8>> = Vec::new();
    let mut counts = [0u64; 6];
    // Communication point each instance expects (a host that tracks time).
    let mut times: Vec<f64> = Vec::new();
    for k in 0..calls {
        if instances.is_empty() || rng.chance(2) && instances.len() < 4 {
            instances.push(Instance::fast(&api, &format!("random-{k}")));
            times.push(0.0);
            continue;
        }
        let which = rng.below(instances.len());
        let i = &instances[which];
        let c = i.c;
        let status = unsafe {
            match rng.below(24) {
                0 => i.setup(
                    rng.real(0.0),
                    if rng.chance(50) {
                        Some(rng.real(0.01))
                    } else {
                        None
                    },
                ),
                1 => i.enter(),
                2 => {
                    let s = i.exit();
                    times[which] = 0.0;
                    s
                }
                3..=7 => {
                    let t = if rng.chance(90) {
                        times[which]
                    } else {
                        rng.real(1e-3)
                    };
                    let h = if rng.chance(90) { 1e-4 } else { rng.real(1e-4) };
                    let s = i.step(t, h);
                    if s == OK || s == WARNING {
                        times[which] = t + h;
                    }
                    s
                }
                8 => {
                    let s = i.reset();
                    if s == OK {
                        i.set_integer("dampingModel", 0);
                        times[which] = 0.0;
                    }
                    s
                }
                9 => i.terminate(),
                10 | 11 => {
                    let n = rng.below(4);
                    let vrs: Vec<Vr> = (0..n).map(|_| rng.vr(n_vars)).collect();
                    let mut out = vec![0.0; n];
                    let p = if rng.chance(5) {
                        std::ptr::null()
                    } else {
                        vrs.as_ptr()
                    };
                    (api.fmi2GetReal)(c, p, n, out.as_mut_ptr())
                }
                12 | 13 => {
                    let n = rng.below(3);
                    let vrs: Vec<Vr> = (0..n).map(|_| rng.vr(n_vars)).collect();
                    let vals: Vec<f64> = (0..n).map(|_| rng.real(300.0)).collect();
                    (api.fmi2SetReal)(c, vrs.as_ptr(), n, vals.as_ptr())
                }
                14 => {
                    let vr = rng.vr(n_vars);
                    let x = rng.below(5) as i32 - 1;
                    (api.fmi2SetInteger)(c, &vr, 1, &x)
                }
                15 => {
                    let vr = rng.vr(n_vars);
                    let mut x = 0;
                    (api.fmi2GetInteger)(c, &vr, 1, &mut x)
                }
                16 => {
                    let mut s: State = std::ptr::null_mut();
                    let st = (api.fmi2GetFMUstate)(c, &mut s);
                    if st == OK {
                        states.push((which, s));
                    }
                    st
                }
                17 if !states.is_empty() => {
                    let (_, s) = states[rng.below(states.len())];
                    (api.fmi2SetFMUstate)(c, s)
                }
                18 if !states.is_empty() => {
                    let k = rng.below(states.len());
                    let (owner, mut s) = states.swap_remove(k);
                    // Free through the owner (a state of another instance is refused).
                    (api.fmi2FreeFMUstate)(instances[owner.min(instances.len() - 1)].c, &mut s)
                }
                19 if !states.is_empty() => {
                    let (_, s) = states[rng.below(states.len())];
                    match i.serialize(s) {
                        Ok(b) => {
                            buffers.push(b);
                            OK
                        }
                        Err(st) => st,
                    }
                }
                20 if !buffers.is_empty() => {
                    let mut b = buffers[rng.below(buffers.len())].clone();
                    if rng.chance(50) && !b.is_empty() {
                        let at = rng.below(b.len());
                        b[at] ^= 1 << rng.below(8);
                    }
                    if rng.chance(30) {
                        b.truncate(rng.below(b.len() + 1));
                    }
                    let mut s: State = std::ptr::null_mut();
                    let st = (api.fmi2DeSerializeFMUstate)(
                        c,
                        b.as_ptr() as *const c_char,
                        b.len(),
                        &mut s,
                    );
                    if st == OK {
                        states.push((which, s));
                    }
                    st
                }
                21 => {
                    let mut t = 0.0;
                    (api.fmi2GetRealStatus)(c, rng.below(5) as i32, &mut t)
                }
                22 => {
                    let cats = [c"logAll".as_ptr(), c"logBogus".as_ptr()];
                    (api.fmi2SetDebugLogging)(c, rng.below(2) as i32, rng.below(3), cats.as_ptr())
                }
                _ => {
                    // Free an instance (its states die with it).
                    let dead = instances.swap_remove(which);
                    times.swap_remove(which);
                    states.retain(|(o, _)| *o != which);
                    // Owner indices moved by swap_remove: states of the moved
                    // instance now belong to index `which`.
                    let moved = instances.len();
                    for (o, _) in states.iter_mut() {
                        if *o == moved {
                            *o = which;
                        }
                    }
                    drop(dead);
                    OK
                }
            }
        };
        assert!(
            (OK..=FATAL).contains(&status),
            "call {k}: status {status} is not an fmi2Status"
        );
        assert_ne!(
            status,
            FATAL,
            "call {k}: fmi2Fatal (a panic inside the FMU): {:?}",
            instances.get(which).map(|i| i.env.last())
        );
        counts[status as usize] += 1;
    }
    eprintln!(
        "{calls} random calls (seed {seed:#x}): OK {}, Warning {}, Discard {}, Error {}, Fatal {}",
        counts[0], counts[1], counts[2], counts[3], counts[4]
    );
    // The sequence must exercise both success and rejection paths.
    assert!(
        counts[0] > calls / 10 && counts[3] > calls / 10,
        "{counts:?}"
    );
}
