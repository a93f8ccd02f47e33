//! A minimal FMI 2.0 host for the integration tests: loads the built
//! `libgearpair.so` with dlopen (libc), resolves all 34 functions with
//! dlsym and calls them through function pointers, as a C host would.

#![allow(
    dead_code,
    reason = "shared by several test crates; each uses only part of the host"
)]
#![allow(
    non_snake_case,
    reason = "the function-pointer fields carry the FMI 2.0 C names (fmi2DoStep, ...)"
)]
#![allow(
    clippy::type_complexity,
    reason = "the fields spell out the FMI 2.0 C signatures, as the standard's headers do"
)]

use std::ffi::{CStr, CString, c_char, c_int, c_uint, c_void};
use std::path::PathBuf;
use std::sync::Mutex;

pub type Component = *mut c_void;
pub type State = *mut c_void;
pub type Vr = c_uint;
pub type Status = c_int;

pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;
pub const ERROR: Status = 3;
pub const FATAL: Status = 4;
pub const CO_SIMULATION: c_int = 1;
pub const LAST_SUCCESSFUL_TIME: c_int = 2;
pub const TERMINATED: c_int = 3;

/// What the logger callback received.
#[derive(Clone, Debug)]
pub struct LogLine {
    pub instance: String,
    pub status: Status,
    pub category: String,
    pub message: String,
}

/// The host's componentEnvironment: where the logger writes.
#[derive(Default)]
pub struct Env {
    pub lines: Mutex<Vec<LogLine>>,
}

impl Env {
    pub fn messages(&self) -> Vec<LogLine> {
        self.lines.lock().unwrap().clone()
    }
    pub fn clear(&self) {
        self.lines.lock().unwrap().clear();
    }
    pub fn contains(&self, needle: &str) -> bool {
        self.messages().iter().any(|l| l.message.contains(needle))
    }
    pub fn last(&self) -> String {
        self.messages()
            .last()
            .map(|l| l.message.clone())
            .unwrap_or_default()
    }
}

/// The logger. FMI declares it variadic; stable Rust cannot define a
/// variadic function, so this one takes the single vararg the FMU passes
/// ("%s", message) as a sixth pointer argument. On x86_64 System V both
/// conventions put the first six pointer arguments in the same registers.
/// It also checks the logger rules (checklist sec. 4): format "%s",
/// non-NULL category, non-NULL instance name.
unsafe extern "C" fn logger(
    env: *mut c_void,
    instance: *const c_char,
    status: Status,
    category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    unsafe {
        let env = &*(env as *const Env);
        assert!(!category.is_null(), "NULL category");
        assert!(!instance.is_null(), "NULL instance name");
        assert_eq!(
            CStr::from_ptr(format).to_str().unwrap(),
            "%s",
            "format must be %s"
        );
        env.lines.lock().unwrap().push(LogLine {
            instance: CStr::from_ptr(instance).to_string_lossy().into_owned(),
            status,
            category: CStr::from_ptr(category).to_string_lossy().into_owned(),
            message: CStr::from_ptr(message).to_string_lossy().into_owned(),
        });
    }
}

#[repr(C)]
pub struct CallbackFunctions {
    pub logger: *const c_void,
    pub allocate_memory: *const c_void,
    pub free_memory: *const c_void,
    pub step_finished: *const c_void,
    pub component_environment: *mut c_void,
}

macro_rules! api {
    ($($name:ident : $ty:ty),* $(,)?) => {
        /// The 34 functions, resolved by name.
        pub struct Api { handle: *mut c_void, $(pub $name: $ty),* }
        impl Api {
            fn resolve(handle: *mut c_void) -> Api {
                Api {
                    handle,
                    $($name: unsafe {
                        let name = CString::new(stringify!($name)).unwrap();
                        let p = libc::dlsym(handle, name.as_ptr());
                        assert!(!p.is_null(), "missing export {}", stringify!($name));
                        std::mem::transmute::<*mut c_void, $ty>(p)
                    }),*
                }
            }
        }
    };
}

type C = Component;
api! {
    fmi2GetTypesPlatform: unsafe extern "C" fn() -> *const c_char,
    fmi2GetVersion: unsafe extern "C" fn() -> *const c_char,
    fmi2SetDebugLogging: unsafe extern "C" fn(C, c_int, usize, *const *const c_char) -> Status,
    fmi2Instantiate: unsafe extern "C" fn(*const c_char, c_int, *const c_char, *const c_char, *const CallbackFunctions, c_int, c_int) -> C,
    fmi2FreeInstance: unsafe extern "C" fn(C),
    fmi2SetupExperiment: unsafe extern "C" fn(C, c_int, f64, f64, c_int, f64) -> Status,
    fmi2EnterInitializationMode: unsafe extern "C" fn(C) -> Status,
    fmi2ExitInitializationMode: unsafe extern "C" fn(C) -> Status,
    fmi2Terminate: unsafe extern "C" fn(C) -> Status,
    fmi2Reset: unsafe extern "C" fn(C) -> Status,
    fmi2GetReal: unsafe extern "C" fn(C, *const Vr, usize, *mut f64) -> Status,
    fmi2GetInteger: unsafe extern "C" fn(C, *const Vr, usize, *mut c_int) -> Status,
    fmi2GetBoolean: unsafe extern "C" fn(C, *const Vr, usize, *mut c_int) -> Status,
    fmi2GetString: unsafe extern "C" fn(C, *const Vr, usize, *mut *const c_char) -> Status,
    fmi2SetReal: unsafe extern "C" fn(C, *const Vr, usize, *const f64) -> Status,
    fmi2SetInteger: unsafe extern "C" fn(C, *const Vr, usize, *const c_int) -> Status,
    fmi2SetBoolean: unsafe extern "C" fn(C, *const Vr, usize, *const c_int) -> Status,
    fmi2SetString: unsafe extern "C" fn(C, *const Vr, usize, *const *const c_char) -> Status,
    fmi2GetFMUstate: unsafe extern "C" fn(C, *mut State) -> Status,
    fmi2SetFMUstate: unsafe extern "C" fn(C, State) -> Status,
    fmi2FreeFMUstate: unsafe extern "C" fn(C, *mut State) -> Status,
    fmi2SerializedFMUstateSize: unsafe extern "C" fn(C, State, *mut usize) -> Status,
    fmi2SerializeFMUstate: unsafe extern "C" fn(C, State, *mut c_char, usize) -> Status,
    fmi2DeSerializeFMUstate: unsafe extern "C" fn(C, *const c_char, usize, *mut State) -> Status,
    fmi2GetDirectionalDerivative: unsafe extern "C" fn(C, *const Vr, usize, *const Vr, usize, *const f64, *mut f64) -> Status,
    fmi2SetRealInputDerivatives: unsafe extern "C" fn(C, *const Vr, usize, *const c_int, *const f64) -> Status,
    fmi2GetRealOutputDerivatives: unsafe extern "C" fn(C, *const Vr, usize, *const c_int, *mut f64) -> Status,
    fmi2DoStep: unsafe extern "C" fn(C, f64, f64, c_int) -> Status,
    fmi2CancelStep: unsafe extern "C" fn(C) -> Status,
    fmi2GetStatus: unsafe extern "C" fn(C, c_int, *mut Status) -> Status,
    fmi2GetRealStatus: unsafe extern "C" fn(C, c_int, *mut f64) -> Status,
    fmi2GetIntegerStatus: unsafe extern "C" fn(C, c_int, *mut c_int) -> Status,
    fmi2GetBooleanStatus: unsafe extern "C" fn(C, c_int, *mut c_int) -> Status,
    fmi2GetStringStatus: unsafe extern "C" fn(C, c_int, *mut *const c_char) -> Status,
}

// The library handle is only used to resolve symbols; the functions are
// thread-safe per instance (that is what the thread tests check).
unsafe impl Send for Api {}
unsafe impl Sync for Api {}

/// The library under test. `GEARPAIR_LIBRARY`, when set, names it: the
/// shipped binary, as scripts/test-all.sh extracts it from gearpair.fmu
/// for the soak stage. Otherwise the cdylib cargo built for this test run:
/// target/<profile>/deps/libgearpair.so, next to the test executable (cargo
/// test builds it there but copies it up to target/<profile>/ only on cargo
/// build, so that copy may be stale).
pub fn library_path() -> PathBuf {
    if let Some(path) = std::env::var_os(LIBRARY_ENV) {
        let path = PathBuf::from(path);
        assert!(
            path.is_file(),
            "{LIBRARY_ENV}={} is not a file",
            path.display()
        );
        return path;
    }
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap();
    let fresh = deps.join("libgearpair.so");
    if fresh.is_file() {
        fresh
    } else {
        deps.parent().unwrap().join("libgearpair.so")
    }
}

/// The environment variable that names the library under test.
pub const LIBRARY_ENV: &str = "GEARPAIR_LIBRARY";

impl Api {
    pub fn load() -> Api {
        let path = library_path();
        eprintln!("loading {}", path.display());
        let c = CString::new(path.to_str().unwrap()).unwrap();
        let handle = unsafe { libc::dlopen(c.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        assert!(!handle.is_null(), "dlopen {} failed", path.display());
        Api::resolve(handle)
    }
}

/// The GUID the library expects (from the same crate, rlib side).
pub fn guid() -> CString {
    CString::new(gearpair::fmi2::guid::guid()).unwrap()
}

pub fn vr(name: &str) -> Vr {
    gearpair::fmi2::variables::by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .0
}

/// One instance with its environment (logger sink) and callbacks, which
/// must outlive it.
pub struct Instance<'a> {
    pub api: &'a Api,
    pub c: Component,
    pub env: Box<Env>,
    _callbacks: Box<CallbackFunctions>,
}

impl<'a> Instance<'a> {
    /// fmi2Instantiate; on NULL, the environment with what was logged.
    pub fn try_new(
        api: &'a Api,
        name: &str,
        guid: &CStr,
        fmu_type: c_int,
    ) -> Result<Instance<'a>, Box<Env>> {
        Self::try_new_with(api, name, guid, fmu_type, c"file:///tmp/resources", false)
    }

    /// fmi2Instantiate with a resource location URI and loggingOn.
    pub fn try_new_with(
        api: &'a Api,
        name: &str,
        guid: &CStr,
        fmu_type: c_int,
        resources: &CStr,
        logging_on: bool,
    ) -> Result<Instance<'a>, Box<Env>> {
        let env = Box::new(Env::default());
        let callbacks = Box::new(CallbackFunctions {
            logger: logger as *const c_void,
            allocate_memory: std::ptr::null(),
            free_memory: std::ptr::null(),
            step_finished: std::ptr::null(),
            component_environment: &*env as *const Env as *mut c_void,
        });
        let name = CString::new(name).unwrap();
        let c = unsafe {
            (api.fmi2Instantiate)(
                name.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                resources.as_ptr(),
                &*callbacks,
                0,
                logging_on as c_int,
            )
        };
        if c.is_null() {
            return Err(env);
        }
        Ok(Instance {
            api,
            c,
            env,
            _callbacks: callbacks,
        })
    }

    /// An instance with every start value.
    pub fn new(api: &'a Api, name: &str) -> Instance<'a> {
        match Self::try_new(api, name, &guid(), CO_SIMULATION) {
            Ok(i) => i,
            Err(env) => panic!("fmi2Instantiate returned NULL: {:?}", env.messages()),
        }
    }

    /// An instance with loggingOn = fmi2True: every log category on (the
    /// categories of information are off otherwise, FMI 2.0.4 sec. 2.1.5).
    pub fn logging(api: &'a Api, name: &str) -> Instance<'a> {
        match Self::try_new_with(
            api,
            name,
            &guid(),
            CO_SIMULATION,
            c"file:///tmp/resources",
            true,
        ) {
            Ok(i) => i,
            Err(env) => panic!("fmi2Instantiate returned NULL: {:?}", env.messages()),
        }
    }

    /// An instance with dampingModel = 0 (constant zeta): the cheapest
    /// initialization, for tests of the FMI layer rather than the physics.
    pub fn fast(api: &'a Api, name: &str) -> Instance<'a> {
        let i = Self::new(api, name);
        assert_eq!(i.set_integer("dampingModel", 0), OK);
        i
    }

    /// `fast` with loggingOn = fmi2True (every log category on).
    pub fn fast_logging(api: &'a Api, name: &str) -> Instance<'a> {
        let i = Self::logging(api, name);
        assert_eq!(i.set_integer("dampingModel", 0), OK);
        i
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> Status {
        unsafe {
            (self.api.fmi2SetupExperiment)(
                self.c,
                0,
                0.0,
                start,
                stop.is_some() as c_int,
                stop.unwrap_or(0.0),
            )
        }
    }
    pub fn enter(&self) -> Status {
        unsafe { (self.api.fmi2EnterInitializationMode)(self.c) }
    }
    pub fn exit(&self) -> Status {
        unsafe { (self.api.fmi2ExitInitializationMode)(self.c) }
    }
    /// SetupExperiment(0, stop) + Enter + Exit, all asserted OK.
    pub fn init(&self, stop: Option<f64>) {
        assert_eq!(self.setup(0.0, stop), OK, "{}", self.env.last());
        assert_eq!(self.enter(), OK, "{}", self.env.last());
        assert_eq!(self.exit(), OK, "{}", self.env.last());
    }
    pub fn step(&self, t: f64, h: f64) -> Status {
        unsafe { (self.api.fmi2DoStep)(self.c, t, h, 1) }
    }
    pub fn reset(&self) -> Status {
        unsafe { (self.api.fmi2Reset)(self.c) }
    }
    pub fn terminate(&self) -> Status {
        unsafe { (self.api.fmi2Terminate)(self.c) }
    }
    pub fn get_real(&self, names: &[&str]) -> Result<Vec<f64>, Status> {
        let vrs: Vec<Vr> = names.iter().map(|n| vr(n)).collect();
        let mut out = vec![0.0; vrs.len()];
        let s =
            unsafe { (self.api.fmi2GetReal)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        if s <= WARNING { Ok(out) } else { Err(s) }
    }
    pub fn real(&self, name: &str) -> f64 {
        self.get_real(&[name])
            .unwrap_or_else(|s| panic!("get {name}: status {s}: {}", self.env.last()))[0]
    }
    pub fn set_real(&self, name: &str, x: f64) -> Status {
        let v = vr(name);
        unsafe { (self.api.fmi2SetReal)(self.c, &v, 1, &x) }
    }
    pub fn integer(&self, name: &str) -> i32 {
        let v = vr(name);
        let mut x = 0;
        let s = unsafe { (self.api.fmi2GetInteger)(self.c, &v, 1, &mut x) };
        assert_eq!(s, OK, "get {name}: {}", self.env.last());
        x
    }
    pub fn set_integer(&self, name: &str, x: i32) -> Status {
        let v = vr(name);
        unsafe { (self.api.fmi2SetInteger)(self.c, &v, 1, &x) }
    }
    /// fmi2SetString of one variable; `None` passes a NULL string pointer.
    pub fn set_string(&self, name: &str, x: Option<&str>) -> Status {
        let v = vr(name);
        let text = x.map(|t| CString::new(t).unwrap());
        let ptr = text.as_ref().map_or(std::ptr::null(), |t| t.as_ptr());
        unsafe { (self.api.fmi2SetString)(self.c, &v, 1, &ptr) }
    }
    /// fmi2GetString of one variable, copied out (the FMU owns the text
    /// until its next call).
    pub fn string(&self, name: &str) -> Result<String, Status> {
        let v = vr(name);
        let mut ptr: *const c_char = std::ptr::null();
        let s = unsafe { (self.api.fmi2GetString)(self.c, &v, 1, &mut ptr) };
        if s > WARNING || ptr.is_null() {
            return Err(s);
        }
        Ok(unsafe { CStr::from_ptr(ptr) }
            .to_string_lossy()
            .into_owned())
    }
    pub fn get_state(&self) -> State {
        let mut s: State = std::ptr::null_mut();
        assert_eq!(
            unsafe { (self.api.fmi2GetFMUstate)(self.c, &mut s) },
            OK,
            "{}",
            self.env.last()
        );
        s
    }
    pub fn set_state(&self, s: State) -> Status {
        unsafe { (self.api.fmi2SetFMUstate)(self.c, s) }
    }
    pub fn free_state(&self, s: &mut State) -> Status {
        unsafe { (self.api.fmi2FreeFMUstate)(self.c, s) }
    }
    pub fn serialize(&self, s: State) -> Result<Vec<u8>, Status> {
        let mut n = 0usize;
        let st = unsafe { (self.api.fmi2SerializedFMUstateSize)(self.c, s, &mut n) };
        if st != OK {
            return Err(st);
        }
        let mut b = vec![0u8; n];
        let st = unsafe {
            (self.api.fmi2SerializeFMUstate)(self.c, s, b.as_mut_ptr() as *mut c_char, n)
        };
        if st != OK { Err(st) } else { Ok(b) }
    }
    pub fn deserialize(&self, b: &[u8]) -> Result<State, Status> {
        let mut s: State = std::ptr::null_mut();
        let st = unsafe {
            (self.api.fmi2DeSerializeFMUstate)(self.c, b.as_ptr() as *const c_char, b.len(), &mut s)
        };
        if st != OK { Err(st) } else { Ok(s) }
    }
    pub fn last_successful_time(&self) -> Result<f64, Status> {
        let mut t = f64::NAN;
        let s = unsafe { (self.api.fmi2GetRealStatus)(self.c, LAST_SUCCESSFUL_TIME, &mut t) };
        if s == OK { Ok(t) } else { Err(s) }
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        unsafe { (self.api.fmi2FreeInstance)(self.c) };
    }
}

/// The real-valued outputs, in table order.
pub fn real_outputs() -> Vec<&'static str> {
    use gearpair::fmi2::variables::{Causality, VARIABLES, VarType};
    VARIABLES
        .iter()
        .filter(|v| v.causality() == Causality::Output && v.var_type() == VarType::Real)
        .map(|v| v.name)
        .collect()
}
