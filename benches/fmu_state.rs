//! Cost of the FMU-state functions through the C ABI:
//! wall time and heap bytes allocated per fmi2GetFMUstate (into a fresh
//! state and into an existing one, FMI 2.0.4 sec. 2.1.8), per
//! fmi2SetFMUstate, and per fmi2SerializeFMUstate / fmi2DeSerializeFMUstate
//! with the serialized size, for the baseline instance (dampingModel 2 with
//! its operating map, the table on the map's 534-knot phase grid) after 20
//! steps of 1e-4 s.
//!
//! Run: `cargo bench --bench fmu_state`. Plain `Instant` loops (median of
//! batches); bytes from a counting global allocator, so the figures are the
//! allocations made by the call itself.

use gearpair::fmi2::exports::*;
use gearpair::fmi2::guid::guid;
use gearpair::fmi2::types::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::ffi::CString;
use std::hint::black_box;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

/// A global allocator that counts the bytes it hands out.
struct Counting;

static ALLOCATED: AtomicUsize = AtomicUsize::new(0);

// SAFETY: delegates every call to the system allocator unchanged.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATED.fetch_add(layout.size(), Ordering::Relaxed);
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATED.fetch_add(new_size, Ordering::Relaxed);
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Batches of the median and calls per batch.
const BATCHES: usize = 15;
const CALLS: usize = 20;
/// Communication step \[s\] (the DefaultExperiment stepSize) and steps before measuring.
const H: f64 = 1.0e-4;
const WARM_STEPS: u32 = 20;

/// Median wall time per call \[us\] and heap bytes allocated per call of `f`.
fn measure(mut f: impl FnMut()) -> (f64, usize) {
    f();
    let before = ALLOCATED.load(Ordering::Relaxed);
    f();
    let bytes = ALLOCATED.load(Ordering::Relaxed) - before;
    let mut times: Vec<f64> = (0..BATCHES)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..CALLS {
                f();
            }
            t.elapsed().as_secs_f64() / CALLS as f64 * 1e6
        })
        .collect();
    times.sort_by(f64::total_cmp);
    (times[BATCHES / 2], bytes)
}

fn main() {
    let name = CString::new("bench").unwrap();
    let g = CString::new(guid()).unwrap();
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    // SAFETY: valid strings and callbacks; one thread.
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            g.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    let t = Instant::now();
    // The LK2011 baseline: dampingModel 2 (the FMU's start value is 0), so
    // the state shares the operating map of the EHL damping.
    let vr = gearpair::fmi2::variables::by_name("dampingModel")
        .expect("dampingModel")
        .0;
    // SAFETY: a live instance, one thread.
    unsafe {
        assert_eq!(fmi2SetInteger(c, &vr, 1, &2), fmi2Status::fmi2OK);
        assert_eq!(
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2Status::fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::fmi2OK);
        for n in 0..WARM_STEPS {
            let s = fmi2DoStep(c, f64::from(n) * H, H, 0);
            assert!(s == fmi2Status::fmi2OK || s == fmi2Status::fmi2Warning);
        }
    }
    println!(
        "initialization + {WARM_STEPS} steps: {:.2} s",
        t.elapsed().as_secs_f64()
    );

    // fmi2GetFMUstate into a fresh state (allocated and freed each call).
    let (fresh_us, fresh_bytes) = measure(|| {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: live instance; `s` is freed right after.
        unsafe {
            assert_eq!(fmi2GetFMUstate(c, &mut s), fmi2Status::fmi2OK);
            assert_eq!(fmi2FreeFMUstate(c, &mut s), fmi2Status::fmi2OK);
        }
    });
    // fmi2GetFMUstate into an existing state (overwritten in place).
    let mut kept: fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: live instance.
    unsafe { assert_eq!(fmi2GetFMUstate(c, &mut kept), fmi2Status::fmi2OK) };
    let (reuse_us, reuse_bytes) = measure(|| {
        // SAFETY: live instance and state.
        unsafe { assert_eq!(fmi2GetFMUstate(c, black_box(&mut kept)), fmi2Status::fmi2OK) };
    });
    let (set_us, set_bytes) = measure(|| {
        // SAFETY: live instance and state.
        unsafe { assert_eq!(fmi2SetFMUstate(c, black_box(kept)), fmi2Status::fmi2OK) };
    });
    let mut size = 0usize;
    // SAFETY: live instance and state.
    unsafe {
        assert_eq!(
            fmi2SerializedFMUstateSize(c, kept, &mut size),
            fmi2Status::fmi2OK
        )
    };
    let mut buffer = vec![0 as fmi2Byte; size];
    let (ser_us, _) = measure(|| {
        // SAFETY: the buffer has `size` bytes.
        unsafe {
            assert_eq!(
                fmi2SerializeFMUstate(c, kept, buffer.as_mut_ptr(), size),
                fmi2Status::fmi2OK
            )
        };
    });
    let mut restored: fmi2FMUstate = std::ptr::null_mut();
    let (de_us, _) = measure(|| {
        // SAFETY: the buffer holds a serialized state of `size` bytes.
        unsafe {
            assert_eq!(
                fmi2DeSerializeFMUstate(c, buffer.as_ptr(), size, &mut restored),
                fmi2Status::fmi2OK
            )
        };
    });
    println!("| call | time per call | heap allocated per call |");
    println!("|---|---|---|");
    println!("| fmi2GetFMUstate (new state) | {fresh_us:.2} us | {fresh_bytes} B |");
    println!("| fmi2GetFMUstate (existing state) | {reuse_us:.2} us | {reuse_bytes} B |");
    println!("| fmi2SetFMUstate | {set_us:.2} us | {set_bytes} B |");
    println!("| fmi2SerializeFMUstate | {ser_us:.1} us | ({size} B serialized) |");
    println!("| fmi2DeSerializeFMUstate | {de_us:.1} us | |");
    // SAFETY: live instance; frees its states too.
    unsafe { fmi2FreeInstance(c) };
    body_formats();
}

/// The body format choice: the slave's record (mesh model + state, the
/// bulk of a state) encoded by postcard (the envelope's format) and by
/// serde_json (shortest round-trip reals), size and encode + decode time.
fn body_formats() {
    use gearpair::cosim::{Slave, SlaveRecord};
    use gearpair::model::io::Inputs;
    use gearpair::model::params::ModelParameters;
    let p = ModelParameters::default();
    let inputs = Inputs {
        t1: p.nominal_torque,
        t2: p.nominal_torque * f64::from(p.z2) / f64::from(p.z1),
        ..Default::default()
    };
    let s = Slave::new(p, inputs, 0.0).unwrap();
    let record = s.record();
    let (post_us, _) = measure(|| {
        let b = postcard::to_allocvec(black_box(&record)).unwrap();
        let r: SlaveRecord = postcard::from_bytes(&b).unwrap();
        black_box(r);
    });
    // JSON has no NaN (the overload record's times before an overload are
    // NaN, written as null): decoded into a generic value, which is the
    // parsing cost without the typed check.
    let (json_us, _) = measure(|| {
        let b = serde_json::to_vec(black_box(&record)).unwrap();
        let r: serde_json::Value = serde_json::from_slice(&b).unwrap();
        black_box(r);
    });
    let post = postcard::to_allocvec(&record).unwrap().len();
    let json = serde_json::to_vec(&record).unwrap().len();
    println!("| body format | bytes | encode + decode |");
    println!("|---|---|---|");
    println!("| postcard | {post} B | {post_us:.0} us |");
    println!("| serde_json | {json} B | {json_us:.0} us |");
}
