//! The FMI contract through the exported C functions of the built
//! libgearpair.so (dlopen + dlsym, as a C host): call sequence, arguments,
//! GUID, logging, variability rules, reset, FMU state, several instances.
//! Oracle: the FMI 2.0.4 standard (sections named per test) and docs/fmu.md.

mod fmi_common;
use gearpair::model::range::number;

use fmi_common::*;
use std::ffi::{CString, c_char};
use std::sync::OnceLock;

fn api() -> &'static Api {
    static API: OnceLock<Api> = OnceLock::new();
    API.get_or_init(Api::load)
}

/// Communication step of the tests \[s\]: the DefaultExperiment stepSize.
const H: f64 = 1.0e-4;

#[test]
fn inquiry_functions_answer_the_standard_strings() {
    let a = api();
    // FMI 2.0.4 sec. 2.1.4: "default" and "2.0".
    let platform = unsafe { std::ffi::CStr::from_ptr((a.fmi2GetTypesPlatform)()) };
    let version = unsafe { std::ffi::CStr::from_ptr((a.fmi2GetVersion)()) };
    assert_eq!(platform.to_str().unwrap(), "default");
    assert_eq!(version.to_str().unwrap(), "2.0");
}

/// A baseline run with every start value, as `fmpy simulate` does it.
#[test]
fn basic_run_with_start_values() {
    let i = Instance::new(api(), "baseline");
    i.init(Some(0.01));
    let mut t = 0.0;
    for n in 1..=20 {
        assert!(i.step(t, H) <= WARNING, "step {n}: {}", i.env.last());
        t = f64::from(n) * H;
    }
    for name in real_outputs() {
        assert!(i.real(name).is_finite(), "{name} not finite");
    }
    let omega1 = i.real("omega1");
    // The pair starts at nominalSpeed (docs/fmu.md); a 2 ms run cannot leave it by
    // more than a few percent at balanced torques.
    let nominal = i.real("nominalSpeed");
    assert!(
        (omega1 / nominal - 1.0).abs() < 0.05,
        "omega1 = {omega1}, nominal {nominal}"
    );
    assert!(i.integer("toothPairs") >= 0);
    // The slave's time after 20 steps of H: 20 H up to round-off.
    let last = i.last_successful_time().unwrap();
    assert!(
        (last - t).abs() <= 1e-12 * t,
        "last successful time {last}, expected {t}"
    );
    assert_eq!(i.terminate(), OK);
}

/// FMI 2.0.4 sec. 2.1.5: a wrong GUID gives NULL, with a log message.
#[test]
fn wrong_guid_model_exchange_and_null_arguments_give_null() {
    let a = api();
    let bad = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    let env = Instance::try_new(a, "bad", &bad, CO_SIMULATION)
        .err()
        .expect("NULL expected");
    assert!(env.contains("does not match"), "{:?}", env.messages());
    assert_eq!(env.messages()[0].status, ERROR);
    assert_eq!(env.messages()[0].category, "logStatusError");
    assert_eq!(env.messages()[0].instance, "bad");

    let env = Instance::try_new(a, "me", &guid(), 0)
        .err()
        .expect("NULL expected");
    assert!(env.contains("Co-Simulation"), "{:?}", env.messages());

    let c = unsafe {
        (a.fmi2Instantiate)(
            c"x".as_ptr(),
            CO_SIMULATION,
            guid().as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
        )
    };
    assert!(c.is_null(), "NULL callbacks");
}

#[test]
fn instance_name_is_copied() {
    let a = api();
    let i = {
        let name = String::from("temporary name");
        Instance::new(a, &name)
    };
    assert_eq!(i.set_real("omega1", 1.0), ERROR);
    assert_eq!(i.env.messages().last().unwrap().instance, "temporary name");
}

/// FMI 2.0.4 sec. 4.2.4: every call out of order is fmi2Error with
/// "expected state X, was Y".
#[test]
fn call_order_errors() {
    let i = Instance::fast(api(), "order");
    assert_eq!(i.step(0.0, H), ERROR);
    assert!(
        i.env
            .last()
            .contains("fmi2DoStep: expected state StepComplete, was Instantiated"),
        "{}",
        i.env.last()
    );
    assert_eq!(i.exit(), ERROR);
    assert!(
        i.env
            .last()
            .contains("expected state InitializationMode, was Instantiated")
    );
    assert_eq!(i.terminate(), ERROR);
    let mut t = 0.0;
    assert_eq!(
        unsafe { (i.api.fmi2GetRealStatus)(i.c, LAST_SUCCESSFUL_TIME, &mut t) },
        ERROR
    );
    assert_eq!(i.enter(), OK);
    assert_eq!(
        i.setup(0.0, None),
        ERROR,
        "SetupExperiment only in Instantiated"
    );
    assert_eq!(i.enter(), ERROR);
    assert_eq!(i.exit(), OK);
    assert_eq!(i.exit(), ERROR);
    assert_eq!(i.terminate(), OK);
    assert_eq!(i.step(0.0, H), ERROR);
    assert!(i.env.last().contains("was Terminated"));
    assert_eq!(i.reset(), OK);
    i.init(None);
    assert_eq!(i.step(0.0, H), OK);
}

/// Null pointers are rejected with a message; nvr = 0 is fine with any pointer.
#[test]
fn null_pointers_and_nvr_zero() {
    let a = api();
    let i = Instance::fast(a, "nulls");
    i.init(None);
    let vr = vr("omega1");
    let mut x = 0.0;
    unsafe {
        assert_eq!((a.fmi2GetReal)(i.c, std::ptr::null(), 1, &mut x), ERROR);
        assert!(i.env.last().contains("vr is NULL"), "{}", i.env.last());
        assert_eq!((a.fmi2GetReal)(i.c, &vr, 1, std::ptr::null_mut()), ERROR);
        assert!(i.env.last().contains("value is NULL"));
        assert_eq!((a.fmi2SetReal)(i.c, std::ptr::null(), 1, &x), ERROR);
        assert_eq!(
            (a.fmi2GetReal)(i.c, std::ptr::null(), 0, std::ptr::null_mut()),
            OK
        );
        assert_eq!(
            (a.fmi2SetReal)(i.c, std::ptr::null(), 0, std::ptr::null()),
            OK
        );
        assert_eq!(
            (a.fmi2GetInteger)(i.c, std::ptr::null(), 0, std::ptr::null_mut()),
            OK
        );
        assert_eq!(
            (a.fmi2SetInteger)(i.c, std::ptr::null(), 0, std::ptr::null()),
            OK
        );
        assert_eq!(
            (a.fmi2GetBoolean)(i.c, std::ptr::null(), 0, std::ptr::null_mut()),
            OK
        );
        assert_eq!(
            (a.fmi2SetBoolean)(i.c, std::ptr::null(), 0, std::ptr::null()),
            OK
        );
        assert_eq!(
            (a.fmi2GetString)(i.c, std::ptr::null(), 0, std::ptr::null_mut()),
            OK
        );
        assert_eq!(
            (a.fmi2SetString)(i.c, std::ptr::null(), 0, std::ptr::null()),
            OK
        );
        assert_eq!((a.fmi2GetFMUstate)(i.c, std::ptr::null_mut()), ERROR);
        assert_eq!((a.fmi2SetFMUstate)(i.c, std::ptr::null_mut()), ERROR);
        assert_eq!((a.fmi2FreeFMUstate)(i.c, std::ptr::null_mut()), ERROR);
        assert_eq!(
            (a.fmi2SerializedFMUstateSize)(i.c, std::ptr::null_mut(), std::ptr::null_mut()),
            ERROR
        );
        assert_eq!(
            (a.fmi2DeSerializeFMUstate)(i.c, std::ptr::null(), 10, std::ptr::null_mut()),
            ERROR
        );
        assert_eq!(
            (a.fmi2GetRealStatus)(i.c, LAST_SUCCESSFUL_TIME, std::ptr::null_mut()),
            ERROR
        );
        assert_eq!((a.fmi2SetDebugLogging)(i.c, 1, 2, std::ptr::null()), ERROR);
        // A NULL component: fmi2Error from every function, no crash.
        let n = std::ptr::null_mut();
        assert_eq!((a.fmi2DoStep)(n, 0.0, H, 0), ERROR);
        assert_eq!((a.fmi2GetReal)(n, &vr, 1, &mut x), ERROR);
        assert_eq!((a.fmi2Reset)(n), ERROR);
        assert_eq!((a.fmi2SetupExperiment)(n, 0, 0.0, 0.0, 0, 0.0), ERROR);
        assert_eq!((a.fmi2CancelStep)(n), ERROR);
        (a.fmi2FreeInstance)(n);
    }
}

/// FMI 2.0.4 sec. 4.2.2: h > 0, the communication point must be the FMU's
/// time (within a relative tolerance), no step past a defined stopTime.
#[test]
fn step_arguments_are_checked() {
    let i = Instance::fast(api(), "steps");
    i.init(Some(3.0 * H));
    for h in [0.0, -H, f64::NAN, f64::INFINITY] {
        assert_eq!(i.step(0.0, h), ERROR, "h = {h}");
        assert!(
            i.env.last().contains("communicationStepSize"),
            "{}",
            i.env.last()
        );
    }
    assert_eq!(i.step(1.0e-3, H), ERROR);
    assert!(i.env.last().contains("does not match"), "{}", i.env.last());
    assert_eq!(i.step(f64::NAN, H), ERROR);
    // Round-off of t is accepted: 1e-15 relative is far inside the tolerance.
    assert_eq!(i.step(0.0, H), OK);
    assert_eq!(i.step(H * (1.0 + 1.0e-15), H), OK, "{}", i.env.last());
    assert_eq!(i.step(2.0 * H, 2.0 * H), ERROR, "past stopTime");
    assert!(i.env.last().contains("stopTime"), "{}", i.env.last());
    // Exactly to stopTime (up to round-off) is allowed.
    assert_eq!(i.step(2.0 * H, H), OK, "{}", i.env.last());
    // Without a defined stopTime there is no limit.
    assert_eq!(i.reset(), OK);
    assert_eq!(i.set_integer("dampingModel", 0), OK);
    i.init(None);
    assert_eq!(i.step(0.0, 10.0 * H), OK);
}

/// FMI 2.0.4 sec. 2.2.7 (causality / variability): what may be set when.
#[test]
fn variability_rules_and_bad_values() {
    let i = Instance::fast(api(), "rules");
    assert_eq!(i.set_real("omega1", 1.0), ERROR);
    assert!(
        i.env.last().contains("omega1") && i.env.last().contains("output"),
        "{}",
        i.env.last()
    );
    assert_eq!(i.set_real("contactRatio", 1.0), ERROR);
    assert!(i.env.last().contains("calculatedParameter"));
    assert_eq!(i.set_real("faceWidth", f64::NAN), ERROR);
    assert!(
        i.env.last().contains("faceWidth") && i.env.last().contains("NaN"),
        "{}",
        i.env.last()
    );
    assert_eq!(i.set_real("T1", f64::INFINITY), ERROR);
    assert!(i.env.last().contains("T1"));
    assert_eq!(i.set_integer("dampingModel", 7), ERROR);
    assert!(
        i.env.last().contains("dampingModel = 7"),
        "{}",
        i.env.last()
    );
    assert_eq!(i.set_integer("ehlNodes", -1), ERROR);
    // Unknown value reference, and a Real asked as Integer.
    let unknown: Vr = 100_000;
    let mut x = 0.0;
    assert_eq!(
        unsafe { (i.api.fmi2GetReal)(i.c, &unknown, 1, &mut x) },
        ERROR
    );
    assert!(
        i.env.last().contains("unknown value reference 100000"),
        "{}",
        i.env.last()
    );
    let mut n = 0;
    let module = vr("module");
    assert_eq!(
        unsafe { (i.api.fmi2GetInteger)(i.c, &module, 1, &mut n) },
        ERROR
    );
    assert!(i.env.last().contains("module"));
    // Parameters and inputs are readable and settable before initialization.
    assert_eq!(i.set_real("faceWidth", 0.025), OK);
    assert_eq!(i.real("faceWidth"), 0.025);
    // Calculated values are not known before fmi2EnterInitializationMode.
    assert_eq!(i.get_real(&["contactRatio"]), Err(ERROR));
    i.init(None);
    assert_eq!(
        i.set_real("faceWidth", 0.02),
        ERROR,
        "fixed after initialization"
    );
    assert!(i.env.last().contains("StepComplete"));
    assert_eq!(i.set_real("T1", 250.0), OK);
    assert_eq!(i.real("T1"), 250.0);
    assert!(i.real("contactRatio").is_finite());
}

/// A bad combination of parameters (a pinion tip circle of 140 mm,
/// not above its 140 mm root circle) gives fmi2Error at initialization, the
/// call that can detect it, with a message naming a parameter of the
/// combination; the instance can be reset, corrected, initialized and freed.
#[test]
fn bad_parameter_fails_initialization_and_instance_recovers() {
    let i = Instance::fast(api(), "bad");
    assert_eq!(
        i.set_real("outsideDiameter1", 0.14),
        OK,
        "> 0 on its own: the combination is checked at initialization"
    );
    assert_eq!(i.setup(0.0, None), OK);
    assert_eq!(i.enter(), OK);
    assert_eq!(i.exit(), ERROR);
    let msg = i.env.last();
    assert!(
        msg.contains("outsideDiameter1") || msg.contains("rootDiameter1"),
        "message names the parameter: {msg}"
    );
    assert_eq!(i.step(0.0, H), ERROR, "no step in state Error");
    assert_eq!(i.real("outsideDiameter1"), 0.14, "values stay readable");
    assert_eq!(i.reset(), OK);
    assert_eq!(i.set_integer("dampingModel", 0), OK);
    assert_eq!(
        i.real("outsideDiameter1"),
        0.0,
        "reset restores the start (0 = derived)"
    );
    i.init(None);
    assert_eq!(i.step(0.0, H), OK);
}

/// Each bad value gives fmi2Error from the call that can detect it: a value
/// outside the parameter's declared physical range (docs/parameter_ranges.md:
/// dimensions, inertias, moduli, lubricant constants, the oil temperature,
/// Poisson's ratio, the map's ranges, the step fraction) is rejected by
/// fmi2SetReal itself, with a logStatusError message naming the variable,
/// the value and the interval with its reason; the parameter keeps its
/// value, and the instance initializes and steps normally afterwards. The
/// last rows are the inputs that used to pass and hang or abort a host
/// (youngsModulus = 1e300, J2 = 1e-300, maxStepMeshFraction = 1e-300,
/// speedMax = 1e300, oilTemperatureMax = 1e12, faceWidth = 1e300).
#[test]
fn out_of_range_parameter_is_rejected_by_set_real() {
    let a = api();
    let cases: &[(&str, f64)] = &[
        ("module", 0.0),
        ("module", -3.0e-3),
        ("faceWidth", 0.0),
        ("faceWidth", -0.02),
        ("centerDistance", -0.15),
        // Diameters, thicknesses and the centre distance: 0 = derived from
        // the basic rack (docs/fmu.md "A user's own pair").
        ("outsideDiameter1", -1.0e-3),
        ("outsideDiameter2", -0.156),
        ("rootDiameter1", -1.0e-3),
        ("rootDiameter2", 25.0),
        ("toothThickness1", -1.0e-6),
        ("toothThickness2", -4.64e-3),
        ("youngsModulus", 0.0),
        // J = 0 means "from the geometry": negative and tiny are out of range.
        ("J1", -1.0e-3),
        ("J2", -1.0),
        ("eta0", 0.0),
        ("eta0", -0.01),
        ("rho0", 0.0),
        ("tau0", -5.0e6),
        ("alpha1", 0.0),
        ("alpha2", -2.4e-9),
        ("pa", 0.0),
        ("pb", -0.8e9),
        ("pt", 0.0),
        ("oilTemperature", 0.0),
        ("oilTemperature", -20.0), // a degC value given as K
        ("poissonRatio", 0.5),
        ("poissonRatio", 0.6),
        ("poissonRatio", -0.1),
        ("toolTipRadius2", -1.0e-3),
        ("youngsModulus", 1.0e300),
        ("J2", 1.0e-300),
        ("maxStepMeshFraction", 1.0e-300),
        ("speedMax", 1.0e300),
        ("oilTemperatureMax", 1.0e12),
        ("faceWidth", 1.0e300),
    ];
    let mut failures = Vec::new();
    for &(name, x) in cases {
        let i = Instance::fast(a, &format!("range-{name}"));
        let before = i.real(name);
        let status = i.set_real(name, x);
        let line = i.env.messages().last().cloned();
        // "... = <value> is out of range: allowed is <lo> <= name <= <hi> (why)".
        let ok_message = line.as_ref().is_some_and(|l| {
            l.category == "logStatusError"
                && l.message.contains(&format!("{name} = {}", number(x)))
                && l.message.contains("allowed is ")
                && (l.message.contains(&format!(" {name} <="))
                    || l.message.contains(&format!(" {name} <")))
        });
        if status != ERROR || !ok_message {
            failures.push(format!("{name} = {x}: status {status}, log: {line:?}"));
            continue;
        }
        assert_eq!(i.real(name).to_bits(), before.to_bits(), "{name} unchanged");
        // Not a sticky error: the instance goes on with the start value.
        i.init(None);
        assert_eq!(i.step(0.0, H), OK, "after the rejected {name}");
    }
    assert!(
        failures.is_empty(),
        "out-of-range values not rejected by fmi2SetReal:\n{}",
        failures.join("\n")
    );
    // Integers outside their range: counts and teeth.
    for (name, n) in [
        ("z1", 0),
        ("z2", -5),
        ("z1", 3),
        ("meshSamples", 100_000),
        ("ehlNodes", 65537),
        ("ehlNodes", 1),
    ] {
        let i = Instance::fast(a, &format!("range-{name}"));
        let before = i.integer(name);
        assert_eq!(i.set_integer(name, n), ERROR, "{name} = {n}");
        let msg = i.env.last();
        assert!(
            msg.contains(&format!("{name} = {n}")) && msg.contains(&format!("<= {name} <=")),
            "{msg}"
        );
        assert_eq!(i.integer(name), before);
    }
    // The bounds themselves are allowed (their combination with the others
    // is checked at initialization).
    let i = Instance::fast(a, "range-edges");
    assert_eq!(i.set_real("poissonRatio", 0.0), OK);
    assert_eq!(i.set_real("faceWidth", 1.0e-4), OK);
    assert_eq!(i.set_real("oilTemperature", 173.15), OK);
    assert_eq!(i.set_real("oilTemperature", 673.15), OK);
}

/// FMI 2.0.4 sec. 2.1.6: fmi2Reset restores every start value and the
/// state Instantiated (Reference-FMUs#204, FMPy#162).
#[test]
fn reset_restores_every_start_value() {
    use gearpair::fmi2::variables::{Access, Start, VARIABLES};
    use gearpair::model::param_spec::ParamAccess;
    let i = Instance::fast(api(), "reset");
    assert_eq!(i.set_real("faceWidth", 0.025), OK);
    assert_eq!(i.set_real("T1", 111.0), OK);
    assert_eq!(i.set_real("eta0", 0.05), OK);
    i.init(None);
    assert_eq!(i.step(0.0, H), OK);
    assert_eq!(i.reset(), OK);
    for (k, v) in VARIABLES.iter().enumerate() {
        let vr = k as Vr;
        match (v.start(), v.access) {
            (Some(Start::Real(x)), _) => {
                let mut y = f64::NAN;
                assert_eq!(unsafe { (i.api.fmi2GetReal)(i.c, &vr, 1, &mut y) }, OK);
                assert_eq!(y, x, "{} after reset", v.name);
            }
            (Some(Start::Integer(n)), Access::Param(ParamAccess::Integer { .. })) => {
                assert_eq!(i.integer(v.name), n, "{} after reset", v.name);
            }
            _ => {}
        }
    }
    // State Instantiated: SetupExperiment is legal again, time starts anew.
    assert_eq!(i.set_integer("dampingModel", 0), OK);
    i.init(None);
    assert_eq!(i.step(0.0, H), OK);
}

/// FMI 2.0.4 sec. 2.1.8: a saved state restored continues identically.
#[test]
fn fmu_state_get_set_continues_identically() {
    let i = Instance::fast(api(), "state");
    i.init(None);
    let outs = real_outputs();
    for n in 0..5 {
        assert_eq!(i.step(f64::from(n) * H, H), OK);
    }
    let mut s = i.get_state();
    let run = |i: &Instance| -> Vec<Vec<f64>> {
        (5..10)
            .map(|n| {
                assert_eq!(i.step(f64::from(n) * H, H), OK, "{}", i.env.last());
                i.get_real(&outs).unwrap()
            })
            .collect()
    };
    let first = run(&i);
    assert_eq!(i.set_state(s), OK);
    let second = run(&i);
    assert_eq!(first, second, "bit-identical continuation");
    // Reusing the state: GetFMUstate into an existing state overwrites it.
    let before = s;
    assert_eq!(unsafe { (i.api.fmi2GetFMUstate)(i.c, &mut s) }, OK);
    assert_eq!(s, before);
    assert_eq!(i.free_state(&mut s), OK);
    assert!(s.is_null(), "FreeFMUstate sets the pointer to NULL");
    assert_eq!(i.free_state(&mut s), OK, "freeing NULL again is fine");
    // A pointer that is no FMU state of ours.
    let mut junk = 0u64;
    assert_eq!(i.set_state(&mut junk as *mut u64 as State), ERROR);
    assert!(
        i.env.last().contains("not a live FMU state"),
        "{}",
        i.env.last()
    );
}

/// Serialized state before initialization: parameters and inputs survive
/// the byte round trip into another instance (works with any Slave).
#[test]
fn serialized_state_before_initialization_round_trips() {
    let a = api();
    let i = Instance::fast(a, "ser1");
    assert_eq!(i.set_real("faceWidth", 0.0234), OK);
    assert_eq!(i.set_real("T1", 123.0), OK);
    let mut s = i.get_state();
    let bytes = i.serialize(s).unwrap();
    let j = Instance::new(a, "ser2");
    let mut t = j.deserialize(&bytes).unwrap();
    assert_eq!(j.set_state(t), OK);
    assert_eq!(j.real("faceWidth"), 0.0234);
    assert_eq!(j.real("T1"), 123.0);
    assert_eq!(j.integer("dampingModel"), 0);
    assert_eq!(j.free_state(&mut t), OK);
    assert_eq!(i.free_state(&mut s), OK);
}

/// Checklist sec. 7: bytes serialized mid-run, restored in a fresh
/// instance, continue bit-identically.
#[test]
fn serialized_state_continues_identically_in_a_fresh_instance() {
    let a = api();
    let outs = real_outputs();
    let i = Instance::fast(a, "ser-a");
    i.init(None);
    for n in 0..5 {
        assert_eq!(i.step(f64::from(n) * H, H), OK);
    }
    let mut s = i.get_state();
    let bytes = i.serialize(s).unwrap();
    let j = Instance::new(a, "ser-b");
    let mut t = j.deserialize(&bytes).unwrap();
    assert_eq!(j.set_state(t), OK);
    for n in 5..10 {
        let tn = f64::from(n) * H;
        assert_eq!(i.step(tn, H), OK);
        assert_eq!(j.step(tn, H), OK, "{}", j.env.last());
        assert_eq!(
            i.get_real(&outs).unwrap(),
            j.get_real(&outs).unwrap(),
            "step {n}"
        );
    }
    assert_eq!(j.free_state(&mut t), OK);
    assert_eq!(i.free_state(&mut s), OK);
}

/// Corrupt, truncated or foreign buffers give fmi2Error.
#[test]
fn corrupt_truncated_and_foreign_buffers_are_rejected() {
    let i = Instance::fast(api(), "corrupt");
    let mut s = i.get_state();
    let good = i.serialize(s).unwrap();
    assert!(i.deserialize(&good).is_ok());
    for n in [0, 1, 8, 20, 36, good.len() / 2, good.len() - 1] {
        assert_eq!(i.deserialize(&good[..n]), Err(ERROR), "truncated to {n}");
    }
    assert!(
        i.env.last().contains("fmi2DeSerializeFMUstate"),
        "{}",
        i.env.last()
    );
    let mut padded = good.clone();
    padded.push(0);
    assert_eq!(i.deserialize(&padded), Err(ERROR));
    let mut rng = 0x2545_f491_4f6c_dd1d_u64; // xorshift64 seed
    for _ in 0..200 {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        let mut c = good.clone();
        let k = (rng as usize) % c.len();
        c[k] ^= 1 << (rng >> 61);
        assert_eq!(i.deserialize(&c), Err(ERROR), "bit flipped in byte {k}");
    }
    let mut foreign = good.clone();
    foreign[..8].copy_from_slice(b"OTHERFMU");
    assert_eq!(i.deserialize(&foreign), Err(ERROR));
    assert!(i.env.last().contains("magic"), "{}", i.env.last());
    assert_eq!(i.serialize(std::ptr::null_mut()), Err(ERROR));
    // A buffer too small for SerializeFMUstate.
    let mut small = vec![0 as c_char; 4];
    assert_eq!(
        unsafe { (i.api.fmi2SerializeFMUstate)(i.c, s, small.as_mut_ptr(), small.len()) },
        ERROR
    );
    assert_eq!(i.free_state(&mut s), OK);
}

/// FMI 2.0.4 sec. 4.2.3: status queries.
#[test]
fn status_queries() {
    let i = Instance::fast(api(), "status");
    i.init(None);
    assert_eq!(i.step(0.0, H), OK);
    assert_eq!(i.step(H, H), OK);
    let last = i.last_successful_time().unwrap();
    assert!((last - 2.0 * H).abs() <= 1e-12 * H, "{last}"); // 2 H up to round-off
    let mut st = 0;
    assert_eq!(
        unsafe { (i.api.fmi2GetStatus)(i.c, 0, &mut st) },
        DISCARD,
        "fmi2DoStepStatus"
    );
    let mut b = 7;
    assert_eq!(
        unsafe { (i.api.fmi2GetBooleanStatus)(i.c, TERMINATED, &mut b) },
        OK
    );
    assert_eq!(b, 0);
    let mut n = 0;
    assert_eq!(
        unsafe { (i.api.fmi2GetIntegerStatus)(i.c, 0, &mut n) },
        DISCARD
    );
    let mut p: *const c_char = std::ptr::null();
    assert_eq!(
        unsafe { (i.api.fmi2GetStringStatus)(i.c, 1, &mut p) },
        DISCARD
    );
}

/// docs/fmu.md: unsupported functions log why and return fmi2Error.
#[test]
fn unsupported_functions_log_why() {
    let a = api();
    let i = Instance::fast(a, "unsupported");
    i.init(None);
    let v = vr("omega1");
    let mut x = 0.0;
    unsafe {
        assert_eq!(
            (a.fmi2GetDirectionalDerivative)(i.c, &v, 1, &v, 1, &x, &mut x),
            ERROR
        );
        assert!(i.env.last().contains("not supported"), "{}", i.env.last());
        assert_eq!((a.fmi2CancelStep)(i.c), ERROR);
        assert!(i.env.last().contains("not supported"));
        let mut b = 0;
        assert_eq!((a.fmi2GetBoolean)(i.c, &v, 1, &mut b), ERROR);
        assert!(i.env.last().contains("no Boolean variables"));
        let s = c"x".as_ptr();
        assert_eq!((a.fmi2SetString)(i.c, &v, 1, &s), ERROR);
    }
}

/// canInterpolateInputs (`cosim` module docs, "Input derivatives"): first
/// derivatives of Real inputs are taken; an output, order 2 or NaN is an
/// error naming it. fmi2GetRealOutputDerivatives answers for the coupling
/// outputs: d phi1/dt = omega1 exactly (the state's speed), and an error
/// naming an output without one (meshForce).
#[test]
fn input_and_output_derivatives() {
    let a = api();
    let i = Instance::fast(a, "derivatives");
    i.init(None);
    assert_eq!(i.step(0.0, H), OK);
    let (t1, omega1, phi1, force) = (vr("T1"), vr("omega1"), vr("phi1"), vr("meshForce"));
    let (one, two) = (1, 2);
    let mut x = 10.0;
    unsafe {
        assert_eq!((a.fmi2SetRealInputDerivatives)(i.c, &t1, 1, &one, &x), OK);
        assert_eq!(
            (a.fmi2SetRealInputDerivatives)(i.c, &omega1, 1, &one, &x),
            ERROR
        );
        assert!(i.env.last().contains("omega1") && i.env.last().contains("not a Real input"));
        assert_eq!(
            (a.fmi2SetRealInputDerivatives)(i.c, &t1, 1, &two, &x),
            ERROR
        );
        assert!(i.env.last().contains("order 2"));
        let nan = f64::NAN;
        assert_eq!(
            (a.fmi2SetRealInputDerivatives)(i.c, &t1, 1, &one, &nan),
            ERROR
        );
        assert_eq!(
            (a.fmi2GetRealOutputDerivatives)(i.c, &phi1, 1, &one, &mut x),
            OK
        );
        assert_eq!(x, i.real("omega1"));
        assert_eq!(
            (a.fmi2GetRealOutputDerivatives)(i.c, &force, 1, &one, &mut x),
            ERROR
        );
        assert!(i.env.last().contains("meshForce has no derivative"));
    }
    assert_eq!(i.step(H, H), OK);
}

/// Checklist sec. 4: fmi2SetDebugLogging is honoured, unknown categories
/// are an error, messages are ("%s", text) with a declared category.
#[test]
fn debug_logging() {
    let a = api();
    let i = Instance::fast(a, "log");
    let cats = [c"logEvents".as_ptr()];
    let bad = [c"logNonsense".as_ptr()];
    unsafe {
        assert_eq!((a.fmi2SetDebugLogging)(i.c, 1, 1, bad.as_ptr()), ERROR);
        assert!(i.env.last().contains("logNonsense"));
        i.env.clear();
        i.init(None);
        assert!(
            i.env.messages().is_empty(),
            "logEvents is off by default: {:?}",
            i.env.messages()
        );
        assert_eq!((a.fmi2SetDebugLogging)(i.c, 1, 1, cats.as_ptr()), OK);
        assert_eq!(i.reset(), OK);
        assert!(
            i.env
                .messages()
                .iter()
                .any(|l| l.category == "logEvents" && l.status == OK)
        );
        assert_eq!((a.fmi2SetDebugLogging)(i.c, 0, 0, std::ptr::null()), OK);
        i.env.clear();
        assert_eq!(i.reset(), OK);
        assert!(i.env.messages().is_empty());
        // Errors are always logged; a "%" in a message is harmless ("%s" format).
        assert_eq!(i.set_real("omega1", 1.0), ERROR);
        assert_eq!(i.env.messages().len(), 1);
    }
    let declared: Vec<&str> = gearpair::fmi2::logger::CATEGORIES
        .iter()
        .map(|c| c.0)
        .collect();
    for l in i.env.messages() {
        assert!(declared.contains(&l.category.as_str()), "{}", l.category);
    }
}

/// FreeInstance(NULL), freeing twice, calls on a freed instance.
#[test]
fn free_null_twice_and_after_free() {
    let a = api();
    let i = Instance::fast(a, "free");
    i.init(None);
    let mut s = i.get_state();
    let _ = &mut s;
    assert_eq!(i.reset(), OK);
    assert_eq!(i.reset(), OK);
    let c = i.c;
    unsafe {
        (a.fmi2FreeInstance)(c);
        (a.fmi2FreeInstance)(c);
        (a.fmi2FreeInstance)(std::ptr::null_mut());
        assert_eq!((a.fmi2Reset)(c), ERROR, "a freed instance is refused");
        assert_eq!((a.fmi2DoStep)(c, 0.0, H, 0), ERROR);
    }
    // A third free, by Drop: also ignored.
    drop(i);
    // The state died with its instance: a new instance refuses it.
    let j = Instance::fast(a, "other");
    assert_eq!(j.set_state(s), ERROR);
}

/// Several instances in one process on several threads give the same
/// results as the same runs one after the other (fmi-standard#2151).
#[test]
fn instances_on_threads_match_sequential_runs() {
    let a = api();
    let torques = [50.0, 100.0, 150.0, 200.0, 250.0, 300.0, 350.0, 400.0]; // 8 instances
    let run = |t1: f64| -> Vec<f64> {
        let i = Instance::fast(a, &format!("thread-{t1}"));
        assert_eq!(i.set_real("T1", t1), OK);
        i.init(None);
        for n in 0..50 {
            assert_eq!(i.step(f64::from(n) * H, H), OK);
        }
        i.get_real(&real_outputs()).unwrap()
    };
    let sequential: Vec<Vec<f64>> = torques.iter().map(|&t| run(t)).collect();
    let parallel: Vec<Vec<f64>> = std::thread::scope(|scope| {
        let handles: Vec<_> = torques
            .iter()
            .map(|&t| scope.spawn(move || run(t)))
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(sequential, parallel);
}

/// A step the integrator cannot complete is fmi2Discard;
/// fmi2GetRealStatus(fmi2LastSuccessfulTime) says where it stopped, the
/// state there is readable and can be saved; the instance can be reset.
/// A torque of 1e300 N m (finite, so accepted as an input) overflows the
/// state in the first substep.
#[test]
fn discarded_step_reports_the_last_successful_time() {
    // loggingOn: the discard line is debug logging (FMI 2.0.4 sec. 2.1.3).
    let i = Instance::fast_logging(api(), "discard");
    i.init(None);
    for n in 0..3 {
        assert_eq!(i.step(f64::from(n) * H, H), OK);
    }
    let t = 3.0 * H;
    assert_eq!(i.set_real("T1", 1e300), OK);
    assert_eq!(i.step(t, H), DISCARD, "{}", i.env.last());
    let line = i.env.messages().last().cloned().unwrap();
    assert_eq!(line.category, "logStatusDiscard");
    let last = i.last_successful_time().unwrap();
    assert!(
        last >= t - 1e-12 && last < t + H,
        "last successful time {last}"
    );
    assert!(
        i.real("dte").is_finite(),
        "the state at the last successful time is readable"
    );
    let mut s = i.get_state();
    let mut b = 0;
    assert_eq!(
        unsafe { (i.api.fmi2GetBooleanStatus)(i.c, TERMINATED, &mut b) },
        OK
    );
    assert_eq!(b, 1, "the slave cannot continue from a failed step");
    assert_eq!(i.step(last, H), ERROR, "no step from StepFailed");
    assert!(i.env.last().contains("was StepFailed"));
    assert_eq!(i.free_state(&mut s), OK);
    assert_eq!(i.terminate(), OK);
    assert_eq!(i.reset(), OK);
}

/// FMI 2.0.4 sec. 4.2.1: the first communication point is the startTime of
/// fmi2SetupExperiment; a start time that is not finite, or a stop time
/// before it, is refused.
#[test]
fn start_time_of_setup_experiment_is_the_first_communication_point() {
    let i = Instance::fast(api(), "start");
    assert_eq!(i.setup(f64::NAN, None), ERROR);
    assert_eq!(i.setup(2.0, Some(1.0)), ERROR);
    assert!(i.env.last().contains("stopTime"), "{}", i.env.last());
    assert_eq!(i.setup(1.5, None), OK);
    assert_eq!(i.enter(), OK);
    assert_eq!(i.exit(), OK);
    assert_eq!(i.step(0.0, H), ERROR);
    assert_eq!(i.step(1.5, H), OK, "{}", i.env.last());
    let last = i.last_successful_time().unwrap();
    assert!((last - (1.5 + H)).abs() < 1e-12, "{last}"); // 1.5 + H up to round-off
}

/// An input torque beyond the tooth strength is still
/// stepped, and as information: the step returns fmi2OK (strict hosts such
/// as fmusim stop at any status above fmi2OK), one logOverload line with
/// status fmi2OK describes the first overload, later steps add no line, and
/// fmi2Terminate logs one summary. 5000 N m on the 70.5 mm base radius is a
/// mesh force of about 71 kN, far above the few 10 kN the teeth of the
/// LK2011 pair carry (pitch Hertz pressure of several GPa).
#[test]
fn overload_is_stepped_as_information() {
    // loggingOn: the overload lines are information (status fmi2OK), sent
    // only when the host turns logging on (FMI 2.0.4 sec. 2.1.5).
    let i = Instance::fast_logging(api(), "overload");
    i.init(None);
    assert_eq!(i.set_real("T1", 5000.0), OK);
    assert_eq!(i.set_real("T2", 5000.0), OK);
    i.env.clear();
    assert_eq!(i.step(0.0, H), OK, "{}", i.env.last());
    let lines = i.env.messages();
    assert_eq!(lines.len(), 1, "{lines:?}");
    assert_eq!(lines[0].category, "logOverload");
    assert_eq!(lines[0].status, OK);
    for n in 1..20 {
        assert_eq!(i.step(n as f64 * H, H), OK, "{}", i.env.last());
    }
    assert_eq!(i.env.messages().len(), 1, "one line for the whole episode");
    assert!(i.real("meshForce").is_finite());
    assert_eq!(i.terminate(), OK);
    let lines = i.env.messages();
    assert_eq!(lines.len(), 2, "{lines:?}");
    assert!(
        lines[1].message.contains("1 overload episode(s)"),
        "{lines:?}"
    );
}

/// The FMU takes
/// profileSlopeError1/2 (M5 of gear::modifications). With f_H = 10 um on the
/// pinion the unloaded STE output at the start (phase 0: a pair enters at
/// the SAP, another is at s_A + p_b) differs from the error-free instance's
/// 0 (oracle: e = min_n -f_H (s_n - s_mid)/(s_E - s_A) != 0); a value beyond
/// the bound 0.05 module fails initialization by name (in
/// bad_parameter_matrix).
#[test]
fn profile_slope_error_parameter_is_accepted() {
    let a = api();
    let plain = Instance::fast(a, "slope-plain");
    plain.init(None);
    let i = Instance::fast(a, "slope");
    assert_eq!(i.set_real("profileSlopeError1", 10.0e-6), OK);
    assert_eq!(i.set_real("profileSlopeError2", -2.0e-6), OK);
    i.init(None);
    assert_eq!(i.real("profileSlopeError1"), 10.0e-6);
    assert_eq!(i.real("profileSlopeError2"), -2.0e-6);
    assert_eq!(plain.real("ste"), 0.0, "no modification: e = 0");
    let e = i.real("ste");
    assert!(e.is_finite() && e != 0.0, "ste = {e}");
    // |e| is at most the larger pair separation, f_H/2 + |f_2|/2 (the ramps' ends).
    assert!(e.abs() <= 0.5 * (10.0e-6 + 2.0e-6), "ste = {e}");
    assert_eq!(i.step(0.0, H), OK, "{}", i.env.last());
    assert!(i.real("dte").is_finite());
}

/// Each bad combination (a value that is in its
/// own range but impossible with the others) gives fmi2Error from
/// fmi2ExitInitializationMode (the call that can detect it, the core
/// checking at construction) with a message naming the variable; the
/// instance is reset, and a correct run follows. Returns the cases that
/// were not rejected by name. Values outside their own range are rejected
/// earlier, by fmi2SetReal (`out_of_range_parameter_is_rejected_by_set_real`).
/// A message naming a variable of `also` counts too (an inconsistency of
/// two parameters may be reported under either name).
fn bad_parameter_cases(
    reals: &[(&str, f64)],
    integers: &[(&str, i32)],
    also: &[(&str, &str)],
    damping_model: i32,
) -> Vec<String> {
    let a = api();
    let mut failures = Vec::new();
    let mut check = |name: &str, value: String, set: &dyn Fn(&Instance) -> Status| {
        let i = Instance::new(a, &format!("bad-{name}"));
        assert_eq!(i.set_integer("dampingModel", damping_model), OK);
        assert_eq!(
            set(&i),
            OK,
            "{name} = {value} is accepted by the set (combinations are checked at initialization)"
        );
        assert_eq!(i.setup(0.0, None), OK);
        assert_eq!(i.enter(), OK);
        let status = i.exit();
        let msg = i.env.last();
        let named = msg.contains(name)
            || also
                .iter()
                .any(|(n, other)| *n == name && msg.contains(other));
        if status != ERROR || !named {
            failures.push(format!("{name} = {value}: status {status}, log: {msg}"));
        }
        assert_eq!(i.reset(), OK);
        assert_eq!(i.set_integer("dampingModel", 0), OK);
        i.init(None);
        assert_eq!(i.step(0.0, H), OK, "after reset, {name}");
    };
    for &(name, x) in reals {
        check(name, x.to_string(), &|i: &Instance| i.set_real(name, x));
    }
    for &(name, n) in integers {
        check(name, n.to_string(), &|i: &Instance| i.set_integer(name, n));
    }
    failures
}

/// Geometry combinations and the profile slope bound (0.05 module).
#[test]
fn bad_parameter_matrix() {
    let reals: &[(&str, f64)] = &[
        ("centerDistance", 0.10),        // impossible geometry: below r_b1 + r_b2
        ("outsideDiameter1", 0.14),      // impossible geometry: tip inside the root
        ("rootDiameter2", 0.16),         // impossible geometry: root above the tip
        ("module", 1.0e-3),              // the derived 46.7 mm root no longer fits the 50 mm bore
        ("profileSlopeError1", 1.0e-3),  // beyond 0.05 module = 150 um
        ("profileSlopeError2", -1.0e-3), // beyond 0.05 module = 150 um
        ("toolTipRadius1", 0.918e-3),    // larger than the 0.818 mm full round that fits
    ];
    // Teeth outside 5..2000 are rejected by fmi2SetInteger
    // (out_of_range_parameter_is_rejected_by_set_real); 5 teeth on the
    // example's module do not fit its bore.
    let integers: &[(&str, i32)] = &[("z1", 5)];
    // A tip circle inside the root circle is the pair (outside, root)
    // diameter; a module too small for the explicit teeth is reported under
    // the tooth thickness that no longer fits the circular pitch pi m, and
    // for the derived teeth under the bore that no longer fits the root (so
    // are 5 teeth on the example's module: their root circle is 15 mm).
    let also = [
        ("outsideDiameter1", "rootDiameter1"),
        ("rootDiameter2", "outsideDiameter2"),
        ("module", "toothThickness1"),
        ("module", "boreDiameter1"),
        ("z1", "boreDiameter1"),
    ];
    let failures = bad_parameter_cases(reals, integers, &also, 0);
    assert!(
        failures.is_empty(),
        "bad parameters not rejected by name:\n{}",
        failures.join("\n")
    );
}

/// Lubricant: an oil temperature outside the ATF data
/// (25..75 degC, docs/model.md sec. 7), with the default dampingModel = 2 (the
/// EHL damping uses the lubricant; with dampingModel = 0 it is unused).
#[test]
fn bad_lubricant_parameter_matrix() {
    let reals: &[(&str, f64)] = &[
        ("oilTemperature", 200.0), // -73 degC, outside the ATF data
        ("oilTemperature", 500.0), // 227 degC, outside the ATF data
    ];
    let failures = bad_parameter_cases(reals, &[], &[], 2);
    assert!(
        failures.is_empty(),
        "bad parameters not rejected by name:\n{}",
        failures.join("\n")
    );
}
