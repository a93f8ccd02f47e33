//! The 34 exported functions of the FMI 2.0 common and Co-Simulation API.
//!
//! Each function follows the same few lines (rustls-ffi style):
//! 1. the component pointer is checked (NULL or not one of ours: fmi2Error);
//! 2. the call-state table is checked (`state::check`, the one place);
//! 3. the body runs inside `catch_unwind`: a panic becomes fmi2Fatal, a log
//!    line and the state Fatal, never an unwinding across the C boundary;
//! 4. pointer arguments are checked with messages; `nvr = 0` is accepted
//!    with any pointers;
//! 5. the body delegates to `Instance` in a few lines; an `Err(message)` is
//!    logged (logStatusError) and returned as fmi2Error.
//!
//! Output arguments are written only when the function returns fmi2OK,
//! fmi2Warning or fmi2Discard.
//!
//! # Safety
//!
//! Every `unsafe { instance(c) }` and `unsafe { snapshot(p, ..) }` relies on
//! the host calling one instance (and the FMU states it made) from one
//! thread at a time (FMI 2.0.4 sec. 2.1.4), and on each export asking for
//! its instance once; the handle registry (`handles`) rules out pointers
//! the library did not give out or already freed.

#![allow(
    non_snake_case,
    reason = "the exported symbols and their parameters carry the FMI 2.0 standard's C names (fmi2DoStep, nvr, ...)"
)]
#![allow(
    clippy::missing_safety_doc,
    reason = "the exports' contract is the FMI 2.0.4 standard (valid pointers, one thread per instance), stated in the module doc"
)]

use super::guid::guid;
use super::handles::{self, Handle};
use super::instance::{Instance, Snapshot};
use super::logger::{Category, Logger};
use super::serialize;
use super::state::{self, Function, ModelState};
use super::types::*;
use fmi2Status::*;
use std::ffi::{CStr, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};

/// Text of a panic payload.
fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_string()
    }
}

/// The instance behind `c`, if `c` is a live instance of this library
/// (NULL and unregistered addresses give `None`).
///
/// # Safety
///
/// No other reference to the instance behind `c` may be alive while the
/// returned one is used: the calling thread must be the only one working on
/// this instance (the host's duty, FMI 2.0.4 sec. 2.1.4), and the caller
/// must not ask again for the same `c` while the first reference lives
/// (each export asks once). The registry lookup guarantees the rest: a
/// registered `c` is a `Box<Instance>` leaked by fmi2Instantiate and not
/// yet freed.
unsafe fn instance<'a>(c: fmi2Component) -> Option<&'a mut Instance> {
    if c.is_null() || handles::get(c as usize) != Some(Handle::Instance) {
        return None;
    }
    // SAFETY: registered, hence a live leaked `Box<Instance>`; exclusive by
    // the caller's contract (function doc).
    Some(unsafe { &mut *(c as *mut Instance) })
}

/// Steps 1 to 3 and 5 of the module doc for function `f`, on the instance
/// that `instance(c)` found (`None`: fmi2Error, no logger to reach).
fn run(
    inst: Option<&mut Instance>,
    f: Function,
    body: impl FnOnce(&mut Instance) -> Result<fmi2Status, String>,
) -> fmi2Status {
    let Some(inst) = inst else {
        // No logger can be reached without a valid instance.
        return fmi2Error;
    };
    if let Err(msg) = state::check(f, inst.state()) {
        inst.log(Category::Error, &msg);
        return fmi2Error;
    }
    match catch_unwind(AssertUnwindSafe(|| body(inst))) {
        Ok(Ok(status)) => status,
        Ok(Err(msg)) => {
            inst.log(Category::Error, &msg);
            fmi2Error
        }
        Err(payload) => {
            inst.s.state = ModelState::Fatal;
            inst.log(
                Category::Fatal,
                &format!(
                    "{}: internal error (panic: {}); the instance can only be freed",
                    f.name(),
                    panic_text(payload.as_ref())
                ),
            );
            fmi2Fatal
        }
    }
}

/// A C array argument as a slice; `n = 0` gives an empty slice whatever `p` is.
///
/// SAFETY: when `n > 0` and `p` is not NULL the host guarantees `n` elements.
unsafe fn slice<'a, T>(p: *const T, n: usize, f: Function, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(format!(
            "{}: {what} is NULL but its length is {n}",
            f.name()
        ));
    }
    // SAFETY: see the function doc.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// Mutable counterpart of `slice`.
unsafe fn slice_mut<'a, T>(
    p: *mut T,
    n: usize,
    f: Function,
    what: &str,
) -> Result<&'a mut [T], String> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(format!(
            "{}: {what} is NULL but its length is {n}",
            f.name()
        ));
    }
    // SAFETY: see `slice`.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A NUL-terminated C string argument, or an error naming it.
unsafe fn text(p: fmi2String, f: &str, what: &str) -> Result<String, String> {
    if p.is_null() {
        return Err(format!("{f}: {what} is NULL"));
    }
    // SAFETY: the host passes a NUL-terminated string.
    Ok(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

fn non_null<T>(p: *const T, f: Function, what: &str) -> Result<(), String> {
    if p.is_null() {
        Err(format!("{}: {what} is NULL", f.name()))
    } else {
        Ok(())
    }
}

/// # Safety
///
/// As for [`instance`].
unsafe fn unsupported(c: fmi2Component, f: Function, why: &str) -> fmi2Status {
    // SAFETY: the caller's contract.
    run(unsafe { instance(c) }, f, move |_| {
        Err(format!("{}: not supported: {why}", f.name()))
    })
}

// ------------------------------------------------------------- inquiry

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const F: Function = Function::SetDebugLogging;
    run(unsafe { instance(c) }, F, move |inst| {
        // SAFETY: the host passes nCategories strings.
        let ptrs = unsafe { slice(categories, nCategories, F, "categories") }?;
        let mut names = Vec::with_capacity(ptrs.len());
        for &p in ptrs {
            // SAFETY: each entry is a NUL-terminated string.
            names.push(unsafe { text(p, F.name(), "a category") }?);
        }
        inst.logger
            .set_debug_logging(loggingOn != FMI2_FALSE, &names)?;
        Ok(fmi2OK)
    })
}

// -------------------------------------------------- creation and destruction

/// Returns NULL (with a log line when a logger was given) for a wrong GUID,
/// a Model Exchange request, or a NULL name.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let _ = visible; // no user interface
    let result = catch_unwind(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: checked non-NULL; the struct is copied.
        let callbacks = unsafe { *functions };
        const F: &str = "fmi2Instantiate";
        // SAFETY: NUL-terminated strings from the host (checked for NULL).
        let name = unsafe { text(instanceName, F, "instanceName") };
        let logger = Logger::new(
            callbacks.logger,
            callbacks.component_environment,
            name.as_deref().unwrap_or(""),
            loggingOn != FMI2_FALSE,
        );
        let fail = |msg: String| {
            logger.log(Category::Error, &msg);
            std::ptr::null_mut()
        };
        if let Err(e) = name {
            return fail(e);
        }
        if fmuType != FMI2_CO_SIMULATION {
            return fail(format!(
                "{F}: gearpair is a Co-Simulation FMU; fmuType = {fmuType} (0 = fmi2ModelExchange) is not supported"
            ));
        }
        // SAFETY: as above.
        let given = match unsafe { text(fmuGUID, F, "fmuGUID") } {
            Ok(g) => g,
            Err(e) => return fail(e),
        };
        let ours = guid();
        if given != ours {
            return fail(format!(
                "{F}: fmuGUID {given} does not match this binary's GUID {ours}: the modelDescription.xml and the binary are from different builds"
            ));
        }
        let resources = if fmuResourceLocation.is_null() {
            None
        } else {
            // SAFETY: as above.
            unsafe { text(fmuResourceLocation, F, "fmuResourceLocation") }.ok()
        };
        let inst = Box::new(Instance::new(logger, resources));
        inst.log(
            Category::Events,
            &format!(
                "{F}: instance \"{}\" created, state Instantiated",
                inst.logger.instance_name()
            ),
        );
        let p = Box::into_raw(inst);
        handles::insert(p as usize, Handle::Instance);
        p as fmi2Component
    });
    result.unwrap_or(std::ptr::null_mut())
}

/// Frees the instance and the FMU states it made. NULL and pointers that
/// are not (or no longer) live instances are ignored.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    let _ = catch_unwind(|| {
        if c.is_null() || handles::remove(c as usize) != Some(Handle::Instance) {
            return;
        }
        for s in handles::remove_states_of(c as usize) {
            // SAFETY: registered states are leaked `Box<Snapshot>`s.
            drop(unsafe { Box::from_raw(s as *mut Snapshot) });
        }
        // SAFETY: registered instances are leaked `Box<Instance>`s; the
        // registry entry is gone, so this is the only free.
        drop(unsafe { Box::from_raw(c as *mut Instance) });
    });
}

// ------------------------------------------------------------- initialization

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    let _ = (toleranceDefined, tolerance); // the integrator has its own error control
    run(
        unsafe { instance(c) },
        Function::SetupExperiment,
        move |inst| {
            inst.setup_experiment(
                startTime,
                (stopTimeDefined != FMI2_FALSE).then_some(stopTime),
            )
        },
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    run(
        unsafe { instance(c) },
        Function::EnterInitializationMode,
        |inst| inst.enter_initialization_mode(),
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    run(
        unsafe { instance(c) },
        Function::ExitInitializationMode,
        |inst| inst.exit_initialization_mode(),
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    run(unsafe { instance(c) }, Function::Terminate, |inst| {
        inst.terminate()
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    run(unsafe { instance(c) }, Function::Reset, |inst| {
        inst.reset();
        Ok(fmi2OK)
    })
}

// ------------------------------------------------------------- get and set

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: Function = Function::GetReal;
    run(unsafe { instance(c) }, F, move |inst| {
        // SAFETY: the host passes nvr elements in each array.
        let (vrs, out) = unsafe { (slice(vr, nvr, F, "vr")?, slice_mut(value, nvr, F, "value")?) };
        inst.get_real(vrs, out)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    const F: Function = Function::GetInteger;
    run(unsafe { instance(c) }, F, move |inst| {
        // SAFETY: the host passes nvr elements in each array.
        let (vrs, out) = unsafe { (slice(vr, nvr, F, "vr")?, slice_mut(value, nvr, F, "value")?) };
        inst.get_integer(vrs, out)
    })
}

/// gearpair has no Boolean variables: any value reference is unknown.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const F: Function = Function::GetBoolean;
    run(unsafe { instance(c) }, F, move |_| {
        // SAFETY: the host passes nvr elements in each array.
        let vrs = unsafe { slice(vr, nvr, F, "vr")? };
        unsafe { slice_mut(value, nvr, F, "value")? };
        no_variables_of_type(F, vrs, "Boolean")
    })
}

/// gearpair has no String variables: any value reference is unknown.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    const F: Function = Function::GetString;
    run(unsafe { instance(c) }, F, move |inst| {
        // SAFETY: the host passes nvr elements in each array.
        let (vrs, out) = unsafe { (slice(vr, nvr, F, "vr")?, slice_mut(value, nvr, F, "value")?) };
        let texts = inst.get_string(vrs)?;
        for (o, t) in out.iter_mut().zip(texts) {
            *o = t.as_ptr();
        }
        Ok(fmi2OK)
    })
}

fn no_variables_of_type(f: Function, vrs: &[u32], kind: &str) -> Result<fmi2Status, String> {
    match vrs.first() {
        None => Ok(fmi2OK),
        Some(vr) => Err(format!(
            "{}: value reference {vr} is not a {kind} variable (gearpair has no {kind} variables)",
            f.name()
        )),
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    const F: Function = Function::SetReal;
    run(unsafe { instance(c) }, F, move |inst| {
        // SAFETY: the host passes nvr elements in each array.
        let (vrs, values) = unsafe { (slice(vr, nvr, F, "vr")?, slice(value, nvr, F, "value")?) };
        inst.set_real(vrs, values)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    const F: Function = Function::SetInteger;
    run(unsafe { instance(c) }, F, move |inst| {
        // SAFETY: the host passes nvr elements in each array.
        let (vrs, values) = unsafe { (slice(vr, nvr, F, "vr")?, slice(value, nvr, F, "value")?) };
        inst.set_integer(vrs, values)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    const F: Function = Function::SetBoolean;
    run(unsafe { instance(c) }, F, move |_| {
        // SAFETY: the host passes nvr elements in each array.
        let vrs = unsafe { slice(vr, nvr, F, "vr")? };
        unsafe { slice(value, nvr, F, "value")? };
        no_variables_of_type(F, vrs, "Boolean")
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    const F: Function = Function::SetString;
    run(unsafe { instance(c) }, F, move |inst| {
        // SAFETY: the host passes nvr elements in each array.
        let (vrs, ptrs) = unsafe { (slice(vr, nvr, F, "vr")?, slice(value, nvr, F, "value")?) };
        let mut texts = Vec::with_capacity(ptrs.len());
        for (&p, &r) in ptrs.iter().zip(vrs) {
            texts.push(if p.is_null() {
                None
            } else {
                // SAFETY: a non-NULL fmi2String is a NUL-terminated C string
                // that the host keeps alive during the call.
                let text = unsafe { std::ffi::CStr::from_ptr(p) };
                Some(text.to_str().map_err(|_| {
                    format!(
                        "{}: the value for value reference {r} is not UTF-8 text",
                        F.name()
                    )
                })?)
            });
        }
        inst.set_string(vrs, &texts)
    })
}

// ------------------------------------------------------------- FMU state

/// The snapshot behind an FMU state pointer, if it is a live one of ours
/// (NULL and unregistered addresses give an error naming `f`).
///
/// # Safety
///
/// No other reference to the snapshot behind `p` may be alive while the
/// returned one is used: the host uses an FMU state only through calls on
/// its instance, one thread at a time (FMI 2.0.4 secs. 2.1.4, 2.1.8), and
/// the caller must not ask for the same `p` twice at once. The registry
/// lookup guarantees the rest: a registered `p` is a `Box<Snapshot>` leaked
/// by `store_state` and not yet freed.
unsafe fn snapshot<'a>(p: fmi2FMUstate, f: Function) -> Result<&'a mut Snapshot, String> {
    if p.is_null() {
        return Err(format!("{}: FMUstate is NULL", f.name()));
    }
    match handles::get(p as usize) {
        // SAFETY: registered states are leaked, live `Box<Snapshot>`s.
        // SAFETY: registered, hence live; exclusive by the caller's contract.
        Some(Handle::State { .. }) => Ok(unsafe { &mut *(p as *mut Snapshot) }),
        _ => Err(format!(
            "{}: FMUstate {p:p} is not a live FMU state of gearpair (freed, or from another FMU)",
            f.name()
        )),
    }
}

/// Stores `snap` in `*out`: into the state already there if it is one of
/// ours (FMI 2.0.4 sec. 2.1.8), else in a new one owned by `owner`.
///
/// SAFETY: `out` is a valid, non-NULL pointer.
unsafe fn store_state(out: *mut fmi2FMUstate, snap: Snapshot, owner: usize) {
    // SAFETY: see the function doc.
    let current = unsafe { *out };
    if !current.is_null() && matches!(handles::get(current as usize), Some(Handle::State { .. })) {
        // SAFETY: a live registered snapshot.
        unsafe { *(current as *mut Snapshot) = snap };
        return;
    }
    let p = Box::into_raw(Box::new(snap));
    handles::insert(p as usize, Handle::State { owner });
    // SAFETY: see the function doc.
    unsafe { *out = p as fmi2FMUstate };
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: Function = Function::GetFMUstate;
    run(unsafe { instance(c) }, F, move |inst| {
        non_null(FMUstate, F, "FMUstate")?;
        // SAFETY: checked non-NULL.
        unsafe { store_state(FMUstate, inst.s.clone(), c as usize) };
        inst.log(
            Category::Events,
            &format!("{}: state saved at t = {} s", F.name(), inst.time()),
        );
        Ok(fmi2OK)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    const F: Function = Function::SetFMUstate;
    run(unsafe { instance(c) }, F, move |inst| {
        // SAFETY: the only reference to this state during the call.
        let snap = unsafe { snapshot(FMUstate, F) }?;
        inst.s = snap.clone();
        inst.log(
            Category::Events,
            &format!("{}: state restored at t = {} s", F.name(), inst.time()),
        );
        Ok(fmi2OK)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: Function = Function::FreeFMUstate;
    run(unsafe { instance(c) }, F, move |_| {
        non_null(FMUstate, F, "FMUstate")?;
        // SAFETY: checked non-NULL.
        let p = unsafe { *FMUstate };
        if p.is_null() {
            return Ok(fmi2OK);
        }
        // SAFETY: the only reference to this state during the call.
        unsafe { snapshot(p, F) }?;
        handles::remove(p as usize);
        // SAFETY: it was a live registered snapshot, now unregistered.
        drop(unsafe { Box::from_raw(p as *mut Snapshot) });
        // SAFETY: checked non-NULL.
        unsafe { *FMUstate = std::ptr::null_mut() };
        Ok(fmi2OK)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    const F: Function = Function::SerializedFMUstateSize;
    run(unsafe { instance(c) }, F, move |_| {
        non_null(size, F, "size")?;
        let bytes = serialize::serialize(
            // SAFETY: the only reference to this state during the call.
            unsafe { snapshot(FMUstate, F) }?,
        )
        .map_err(|e| format!("{}: {e}", F.name()))?;
        // SAFETY: checked non-NULL.
        unsafe { *size = bytes.len() };
        Ok(fmi2OK)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    const F: Function = Function::SerializeFMUstate;
    run(unsafe { instance(c) }, F, move |_| {
        non_null(serializedState, F, "serializedState")?;
        let bytes = serialize::serialize(
            // SAFETY: the only reference to this state during the call.
            unsafe { snapshot(FMUstate, F) }?,
        )
        .map_err(|e| format!("{}: {e}", F.name()))?;
        if size < bytes.len() {
            return Err(format!(
                "{}: the buffer has {size} bytes, the state needs {} (see fmi2SerializedFMUstateSize)",
                F.name(),
                bytes.len()
            ));
        }
        // SAFETY: the host's buffer has `size` >= bytes.len() bytes.
        let out =
            unsafe { std::slice::from_raw_parts_mut(serializedState as *mut u8, bytes.len()) };
        out.copy_from_slice(&bytes);
        Ok(fmi2OK)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: Function = Function::DeSerializeFMUstate;
    run(unsafe { instance(c) }, F, move |inst| {
        non_null(FMUstate, F, "FMUstate")?;
        non_null(serializedState, F, "serializedState")?;
        // SAFETY: the host's buffer has `size` bytes.
        let bytes = unsafe { std::slice::from_raw_parts(serializedState as *const u8, size) };
        let snap = serialize::deserialize(bytes, inst.s.slave.as_ref())
            .map_err(|e| format!("{}: {e}", F.name()))?;
        // SAFETY: checked non-NULL.
        unsafe { store_state(FMUstate, snap, c as usize) };
        Ok(fmi2OK)
    })
}

// ------------------------------------------------------------- unsupported

const NO_DERIVATIVES: &str = "providesDirectionalDerivative = false in modelDescription.xml";

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    let _ = (
        vUnknown_ref,
        nUnknown,
        vKnown_ref,
        nKnown,
        dvKnown,
        dvUnknown,
    );
    unsafe { unsupported(c, Function::GetDirectionalDerivative, NO_DERIVATIVES) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    const F: Function = Function::SetRealInputDerivatives;
    run(unsafe { instance(c) }, F, move |inst| {
        // SAFETY: the host passes nvr elements in each array.
        let (vrs, orders, values) = unsafe {
            (
                slice(vr, nvr, F, "vr")?,
                slice(order, nvr, F, "order")?,
                slice(value, nvr, F, "value")?,
            )
        };
        inst.set_real_input_derivatives(vrs, orders, values)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: Function = Function::GetRealOutputDerivatives;
    run(unsafe { instance(c) }, F, move |inst| {
        // SAFETY: the host passes nvr elements in each array.
        let (vrs, orders, out) = unsafe {
            (
                slice(vr, nvr, F, "vr")?,
                slice(order, nvr, F, "order")?,
                slice_mut(value, nvr, F, "value")?,
            )
        };
        inst.get_real_output_derivatives(vrs, orders, out)
    })
}

// ------------------------------------------------------------- stepping

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    let _ = noSetFMUStatePriorToCurrentPoint; // a state is a cheap copy that shares the tables either way
    run(unsafe { instance(c) }, Function::DoStep, move |inst| {
        inst.do_step(currentCommunicationPoint, communicationStepSize)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // Checked before the state table: no state ever allows it here.
    // SAFETY: one thread per instance (module doc).
    match unsafe { instance(c) } {
        Some(inst) => {
            inst.log(
                Category::Error,
                "fmi2CancelStep: not supported: fmi2DoStep is synchronous (canRunAsynchronuously = false)",
            );
            fmi2Error
        }
        None => fmi2Error,
    }
}

fn status_kind(kind: fmi2StatusKind) -> &'static str {
    match kind {
        FMI2_DO_STEP_STATUS => "fmi2DoStepStatus",
        FMI2_PENDING_STATUS => "fmi2PendingStatus",
        FMI2_LAST_SUCCESSFUL_TIME => "fmi2LastSuccessfulTime",
        FMI2_TERMINATED => "fmi2Terminated",
        _ => "an unknown status kind",
    }
}

/// A status query the FMU cannot answer: logged, fmi2Discard (FMI 2.0.4 sec. 4.2.3).
fn cannot_answer(inst: &Instance, f: Function, kind: fmi2StatusKind) -> Result<fmi2Status, String> {
    inst.log(
        Category::Discard,
        &format!(
            "{}: {} ({kind}) has no answer here: fmi2DoStep never returns fmi2Pending",
            f.name(),
            status_kind(kind)
        ),
    );
    Ok(fmi2Discard)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    const F: Function = Function::GetStatus;
    run(unsafe { instance(c) }, F, move |inst| {
        non_null(value, F, "value")?;
        cannot_answer(inst, F, s)
    })
}

/// fmi2LastSuccessfulTime: the time up to which the last step succeeded
/// (after an fmi2Discard, where it stopped).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: Function = Function::GetRealStatus;
    run(unsafe { instance(c) }, F, move |inst| {
        non_null(value, F, "value")?;
        if s != FMI2_LAST_SUCCESSFUL_TIME {
            return cannot_answer(inst, F, s);
        }
        // SAFETY: checked non-NULL.
        unsafe { *value = inst.last_successful_time() };
        Ok(fmi2OK)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    const F: Function = Function::GetIntegerStatus;
    run(unsafe { instance(c) }, F, move |inst| {
        non_null(value, F, "value")?;
        cannot_answer(inst, F, s)
    })
}

/// fmi2Terminated: true after a discarded step (the slave cannot continue
/// from there without fmi2SetFMUstate or fmi2Reset), else false.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const F: Function = Function::GetBooleanStatus;
    run(unsafe { instance(c) }, F, move |inst| {
        non_null(value, F, "value")?;
        if s != FMI2_TERMINATED {
            return cannot_answer(inst, F, s);
        }
        let terminated = inst.state() == ModelState::StepFailed;
        // SAFETY: checked non-NULL.
        unsafe { *value = if terminated { FMI2_TRUE } else { FMI2_FALSE } };
        Ok(fmi2OK)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    const F: Function = Function::GetStringStatus;
    run(unsafe { instance(c) }, F, move |inst| {
        non_null(value, F, "value")?;
        cannot_answer(inst, F, s)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The panic boundary: a panicking body gives fmi2Fatal, the Fatal
    /// state, and afterwards every call but fmi2FreeInstance is refused.
    #[test]
    fn panic_becomes_fatal() {
        let inst = Box::new(Instance::new(
            Logger::new(None, std::ptr::null_mut(), "p", false),
            None,
        ));
        let c = Box::into_raw(inst) as fmi2Component;
        handles::insert(c as usize, Handle::Instance);
        let status = run(unsafe { instance(c) }, Function::DoStep, |_| {
            panic!("injected")
        });
        // The state was Instantiated, so the table refuses DoStep first:
        assert_eq!(status, fmi2Error);
        let status = run(unsafe { instance(c) }, Function::Reset, |_| {
            panic!("injected")
        });
        assert_eq!(status, fmi2Fatal);
        // SAFETY: c is live and used by this thread only.
        assert_eq!(unsafe { instance(c) }.unwrap().state(), ModelState::Fatal);
        // SAFETY: c is a live instance.
        assert_eq!(unsafe { fmi2Reset(c) }, fmi2Error);
        unsafe { fmi2FreeInstance(c) };
        assert!(unsafe { instance(c) }.is_none());
    }
}
