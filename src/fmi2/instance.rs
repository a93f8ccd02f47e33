//! One FMU instance: the FMI-side state around a `cosim::Slave`.
//!
//! Everything here is safe Rust; `exports` turns C arguments into calls of
//! these methods. A method returns `Err(message)` for an fmi2Error; the
//! export logs the message (category logStatusError) and returns fmi2Error.
//!
//! Life cycle (FMI 2.0.4 sec. 4.2.4): parameters and inputs live in the
//! instance from fmi2Instantiate (start values of the variable table) until
//! initialization; the slave is built from them in InitializationMode (when
//! a calculated value is first asked for) or at fmi2ExitInitializationMode
//! at the latest, with the nominal torque = the value of T1 at that moment
//! (docs/fmu.md: the tables are built at the start value of T1).

use super::logger::{Category, Logger};
use super::state::ModelState;
use super::types::fmi2Status;
use super::variables::{Access, Causality, VARIABLES, lookup};
use crate::cosim::{self, Slave};
use crate::model::error::report;
use crate::model::io::Inputs;
use crate::model::param_spec::{
    ParamAccess, balancing_t2, out_of_range_integer, out_of_range_real, si_unit_hint, start_inputs,
};
use crate::model::params::ModelParameters;
use crate::model::range::number;

/// The outputs whose first derivative fmi2GetRealOutputDerivatives gives
/// (`Dynamics::output_rates`).
const OUTPUTS_WITH_RATES: &str = "omega1, omega2, theta1, theta2, dte, loadedTransmissionError, \
    rollAngle, phi1, phi2, driveTorque, loadTorque, driveWork, loadWork, meshLossEnergy";

/// What an FMU state (fmi2GetFMUstate) holds: everything but the logger.
#[derive(Clone, Debug)]
pub struct Snapshot {
    pub state: ModelState,
    pub params: ModelParameters,
    pub inputs: Inputs,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub last_successful_time: f64,
    pub slave: Option<Slave>,
    /// The first time derivatives of the inputs (fmi2SetRealInputDerivatives;
    /// `cosim` module docs, "Input derivatives"); not serialized.
    pub input_rates: Inputs,
    /// Which inputs the host has set since fmi2Instantiate / fmi2Reset
    /// (an FMU state keeps them, so a restored state follows as before).
    pub set_by_host: SetByHost,
}

/// Inputs whose default follows another variable until the host sets them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct SetByHost {
    /// referenceSpeed: until set, the speed-held drive holds nominalSpeed
    /// (a user who sets only nominalSpeed gets that speed held, not the
    /// start value's).
    pub reference_speed: bool,
    /// T2: until set, T2 = T1 z2/z1 (`param_spec::balancing_t2`), so a host
    /// that sets only T1 loads the mesh with T1 (docs/fmu.md).
    pub t2: bool,
}

impl Snapshot {
    /// The state right after fmi2Instantiate / fmi2Reset.
    pub fn initial() -> Snapshot {
        let params = ModelParameters::default_experiment();
        Snapshot {
            state: ModelState::Instantiated,
            inputs: start_inputs(&params),
            params,
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
            slave: None,
            input_rates: Inputs::zero(),
            set_by_host: SetByHost::default(),
        }
    }
}

pub struct Instance {
    pub logger: Logger,
    pub resource_location: Option<String>,
    pub s: Snapshot,
    /// The texts of the last fmi2GetString: the host may read them until
    /// its next call on this instance (FMI 2.0.4 sec. 2.1.7).
    strings: Vec<std::ffi::CString>,
}

fn name_of(vr: u32) -> String {
    match lookup(vr) {
        Some(v) => v.name.to_string(),
        None => format!("value reference {vr}"),
    }
}

/// The message of a Real value outside its variable's own range, with the
/// SI unit hint when the value reads as another unit
/// (`param_spec::si_unit_hint`).
fn out_of_range(
    function: &str,
    vr: u32,
    x: f64,
    allowed: &str,
    hint: Option<String>,
    kind: &str,
    kept: f64,
) -> String {
    format!(
        "{function}: {}{}; the {kind} keeps its value {} (value reference {vr})",
        out_of_range_real(&name_of(vr), x, allowed),
        hint.map(|h| format!("; {h}")).unwrap_or_default(),
        number(kept)
    )
}

fn unknown(function: &str, vr: u32, kind: &str) -> String {
    match lookup(vr) {
        Some(v) => format!(
            "{function}: {} (value reference {vr}) is a {} variable, not {kind}",
            v.name,
            v.var_type().xml_name()
        ),
        None => format!(
            "{function}: unknown value reference {vr} (this FMU has value references 0 to {})",
            VARIABLES.len() - 1
        ),
    }
}

impl Instance {
    pub fn new(logger: Logger, resource_location: Option<String>) -> Instance {
        Instance {
            logger,
            resource_location,
            s: Snapshot::initial(),
            strings: Vec::new(),
        }
    }

    pub fn state(&self) -> ModelState {
        self.s.state
    }

    /// Current simulation time: the slave's, or the start time before it exists.
    pub fn time(&self) -> f64 {
        self.s.slave.as_ref().map_or(self.s.start_time, Slave::time)
    }

    pub fn log(&self, category: Category, text: &str) {
        self.logger.log(category, text);
    }

    pub fn reset(&mut self) {
        self.s = Snapshot::initial();
        self.log(
            Category::Events,
            "fmi2Reset: every variable back to its start value, state Instantiated",
        );
    }

    pub fn setup_experiment(
        &mut self,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<fmi2Status, String> {
        if !start_time.is_finite() {
            return Err(format!(
                "fmi2SetupExperiment: startTime = {start_time} must be finite"
            ));
        }
        if let Some(stop) = stop_time
            && !(stop.is_finite() && stop >= start_time)
        {
            return Err(format!(
                "fmi2SetupExperiment: stopTime = {stop} must be finite and >= startTime = {start_time}"
            ));
        }
        self.s.start_time = start_time;
        self.s.stop_time = stop_time;
        self.s.last_successful_time = start_time;
        Ok(fmi2Status::fmi2OK)
    }

    pub fn enter_initialization_mode(&mut self) -> Result<fmi2Status, String> {
        self.s.state = ModelState::InitializationMode;
        Ok(fmi2Status::fmi2OK)
    }

    /// Builds the slave from the current parameters and inputs if it is not
    /// built yet (InitializationMode) or returns the existing one.
    fn ensure_slave(&mut self, function: &str) -> Result<&mut Slave, String> {
        if self.s.slave.is_none() {
            match self.s.state {
                ModelState::InitializationMode => {}
                ModelState::Instantiated => {
                    return Err(format!(
                        "{function}: calculated values are known only from fmi2EnterInitializationMode on"
                    ));
                }
                _ => {
                    return Err(format!(
                        "{function}: no model (the initialization failed or did not happen)"
                    ));
                }
            }
            // The tables are built at T1 (docs/fmu.md); the instance keeps
            // the parameters the slave has (with a viscosity table's data),
            // so an FMU state stores them once.
            self.s.params.nominal_torque = self.s.inputs.t1;
            if !self.s.set_by_host.reference_speed {
                self.s.inputs.reference_speed = self.s.params.nominal_speed;
            }
            let (mut slave, table_notes) = Slave::initialize(
                self.s.params.clone(),
                self.s.inputs,
                self.s.start_time,
                self.resource_location.as_deref(),
            )
            .map_err(|e| format!("{function}: initialization failed: {}", report(&e)))?;
            slave
                .set_input_rates(self.s.input_rates)
                .map_err(|e| format!("{function}: {}", report(&e)))?;
            // A viscosity table's warnings, a table that is set but unused:
            // advisories like the geometry's below (logStatusWarning, always
            // sent; the call returns fmi2OK, since strict hosts stop at any
            // status above it, docs/hosts.md).
            for note in &table_notes {
                self.log(Category::Warning, &format!("{function}: {note}"));
            }
            // The geometry in use (one line with the initialization's, so a
            // run's log stays a handful of lines), and what a gear engineer
            // should be told about it (warnings, never errors: the pair runs).
            let notes = slave.geometry_notes();
            self.log(
                Category::Events,
                &format!(
                    "{function}: model initialized at nominal torque T1 = {} N.m, T2 = {} N.m{}, start time {} s; {}",
                    self.s.inputs.t1,
                    self.s.inputs.t2,
                    if self.s.set_by_host.t2 {
                        ""
                    } else {
                        " (T1 z2/z1: T2 not set)"
                    },
                    self.s.start_time,
                    notes.as_ref().map_or("", |n| n.summary.as_str())
                ),
            );
            for w in notes.iter().flat_map(|n| &n.warnings) {
                self.log(Category::Warning, &format!("{function}: {w}"));
            }
            // The parameters with the viscosity table's data (FMU states
            // carry them, so a restore never reads the file).
            self.s.params = slave.params().clone();
            self.s.slave = Some(slave);
        }
        // The branch above either set the slave or returned.
        self.s
            .slave
            .as_mut()
            .ok_or_else(|| format!("{function}: no model"))
    }

    /// On failure the instance goes to state Error (FMI 2.0.4 sec. 2.1.3): it
    /// can be reset, corrected and initialized again, or freed.
    pub fn exit_initialization_mode(&mut self) -> Result<fmi2Status, String> {
        match self.ensure_slave("fmi2ExitInitializationMode") {
            Ok(_) => {
                self.s.state = ModelState::StepComplete;
                self.s.last_successful_time = self.time();
                Ok(fmi2Status::fmi2OK)
            }
            Err(e) => {
                self.s.state = ModelState::Error;
                Err(e)
            }
        }
    }

    pub fn terminate(&mut self) -> Result<fmi2Status, String> {
        if let Some(summary) = self.s.slave.as_ref().and_then(Slave::overload_summary) {
            self.log(Category::Overload, &format!("fmi2Terminate: {summary}"));
        }
        if let Some(summary) = self.s.slave.as_ref().and_then(Slave::excursion_summary) {
            self.log(Category::OperatingMap, &format!("fmi2Terminate: {summary}"));
        }
        self.s.state = ModelState::Terminated;
        Ok(fmi2Status::fmi2OK)
    }

    // ------------------------------------------------------------ get / set

    /// Reads Real variables into `out` (same length as `vrs`).
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<fmi2Status, String> {
        const F: &str = "fmi2GetReal";
        let needs_slave = vrs.iter().any(|&vr| {
            matches!(
                lookup(vr).map(|v| v.access),
                Some(Access::OutputReal(_) | Access::CalculatedReal(_))
            )
        });
        if needs_slave {
            self.ensure_slave(F)?;
        }
        let outputs = self.s.slave.as_ref().map(Slave::outputs);
        let calculated = self.s.slave.as_ref().map(|s| *s.calculated());
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            let v = lookup(vr).ok_or_else(|| unknown(F, vr, "Real"))?;
            *o = match v.access {
                Access::Param(ParamAccess::Real { get, .. }) => get(&self.s.params),
                Access::InputReal { get, .. } => get(&self.s.inputs),
                Access::OutputReal(get) => get(outputs.as_ref().ok_or("no model")?),
                Access::CalculatedReal(get) => get(calculated.as_ref().ok_or("no model")?),
                _ => return Err(unknown(F, vr, "Real")),
            };
        }
        Ok(fmi2Status::fmi2OK)
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<fmi2Status, String> {
        const F: &str = "fmi2GetInteger";
        let needs_slave = vrs
            .iter()
            .any(|&vr| matches!(lookup(vr).map(|v| v.access), Some(Access::OutputInteger(_))));
        if needs_slave {
            self.ensure_slave(F)?;
        }
        let outputs = self.s.slave.as_ref().map(Slave::outputs);
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            let v = lookup(vr).ok_or_else(|| unknown(F, vr, "Integer"))?;
            *o = match v.access {
                Access::Param(ParamAccess::Integer { get, .. }) => get(&self.s.params),
                Access::OutputInteger(get) => get(outputs.as_ref().ok_or("no model")?),
                _ => return Err(unknown(F, vr, "Integer")),
            };
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// Checks that variable `vr` may be set now (causality, variability, state).
    fn check_settable(&self, function: &str, vr: u32) -> Result<Causality, String> {
        let v = lookup(vr).ok_or_else(|| unknown(function, vr, "settable"))?;
        match v.causality() {
            Causality::Input => Ok(Causality::Input),
            Causality::Parameter => match self.s.state {
                ModelState::Instantiated | ModelState::InitializationMode => {
                    Ok(Causality::Parameter)
                }
                s => Err(format!(
                    "{function}: {} is a fixed parameter: it can be set only in Instantiated or InitializationMode, the state is {} (use fmi2Reset to change it)",
                    name_of(vr),
                    s.name()
                )),
            },
            c => Err(format!(
                "{function}: {} is a {} and cannot be set",
                name_of(vr),
                c.xml_name()
            )),
        }
    }

    /// Sets Real variables, all or none: every value is checked before any
    /// is stored.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<fmi2Status, String> {
        const F: &str = "fmi2SetReal";
        let mut params = self.s.params.clone();
        let mut inputs = self.s.inputs;
        let mut rates = self.s.input_rates;
        let mut params_changed = false;
        let mut set_now = SetByHost::default();
        for (&vr, &x) in vrs.iter().zip(values) {
            self.check_settable(F, vr)?;
            if !x.is_finite() {
                return Err(format!(
                    "{F}: {} = {x} is not allowed: a finite number is required (value reference {vr})",
                    name_of(vr)
                ));
            }
            let unit = lookup(vr).and_then(|v| v.unit);
            match lookup(vr).map(|v| v.access) {
                // A value outside the variable's own range is an error of
                // this call; nothing is stored (all or none). A value that
                // reads as another unit gets the SI hint.
                Some(Access::Param(ParamAccess::Real { get, set })) => {
                    set(&mut params, x).map_err(|allowed| {
                        let hint =
                            si_unit_hint(unit, x, |v| set(&mut self.s.params.clone(), v).is_ok());
                        out_of_range(F, vr, x, &allowed, hint, "parameter", get(&self.s.params))
                    })?;
                    params_changed = true;
                }
                Some(Access::InputReal { get, set, field }) => {
                    set(&mut inputs, x).map_err(|allowed| {
                        let hint =
                            si_unit_hint(unit, x, |v| set(&mut { self.s.inputs }, v).is_ok());
                        out_of_range(F, vr, x, &allowed, hint, "input", get(&self.s.inputs))
                    })?;
                    // A new value without a derivative is held (the host sets
                    // the derivative after the value).
                    *field(&mut rates) = 0.0;
                    let name = lookup(vr).map_or("", |v| v.name);
                    set_now.reference_speed |= name == "referenceSpeed";
                    set_now.t2 |= name == "T2";
                }
                _ => return Err(unknown(F, vr, "Real")),
            }
        }
        self.s.set_by_host.reference_speed |= set_now.reference_speed;
        self.s.set_by_host.t2 |= set_now.t2;
        let status = self.commit(F, params, params_changed, inputs)?;
        self.set_rates(F, rates)?;
        Ok(status)
    }

    /// Stores the input derivatives (and gives them to the model, if built).
    fn set_rates(&mut self, function: &str, rates: Inputs) -> Result<(), String> {
        if let Some(slave) = self.s.slave.as_mut() {
            slave
                .set_input_rates(rates)
                .map_err(|e| format!("{function}: {}", report(&e)))?;
        }
        self.s.input_rates = rates;
        Ok(())
    }

    /// fmi2SetRealInputDerivatives: first derivatives (order 1) of Real
    /// inputs (canInterpolateInputs; `cosim` module docs, "Input
    /// derivatives"). Valid until the input's value or derivative is set
    /// again; all or none are stored.
    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<fmi2Status, String> {
        const F: &str = "fmi2SetRealInputDerivatives";
        let mut rates = self.s.input_rates;
        for ((&vr, &order), &x) in vrs.iter().zip(orders).zip(values) {
            let Some(Access::InputReal { field, .. }) = lookup(vr).map(|v| v.access) else {
                return Err(format!(
                    "{F}: value reference {vr} ({}) is not a Real input: derivatives can be set for the inputs only",
                    name_of(vr)
                ));
            };
            if order != 1 {
                return Err(format!(
                    "{F}: order {order} of {} is not supported: the FMU interpolates its inputs to first order (order 1)",
                    name_of(vr)
                ));
            }
            if !x.is_finite() {
                return Err(format!(
                    "{F}: the derivative of {} = {x} is not allowed: a finite number is required",
                    name_of(vr)
                ));
            }
            *field(&mut rates) = x;
        }
        self.set_rates(F, rates)?;
        Ok(fmi2Status::fmi2OK)
    }

    /// fmi2GetRealOutputDerivatives: first derivatives (order 1) of the
    /// outputs that have one (`Dynamics::output_rates`).
    pub fn get_real_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Result<fmi2Status, String> {
        const F: &str = "fmi2GetRealOutputDerivatives";
        let rates = self.ensure_slave(F)?.output_rates();
        for ((&vr, &order), o) in vrs.iter().zip(orders).zip(out.iter_mut()) {
            let Some(Access::OutputReal(get)) = lookup(vr).map(|v| v.access) else {
                return Err(format!(
                    "{F}: value reference {vr} ({}) is not a Real output",
                    name_of(vr)
                ));
            };
            if order != 1 {
                return Err(format!(
                    "{F}: order {order} of {} is not supported (maxOutputDerivativeOrder = 1)",
                    name_of(vr)
                ));
            }
            let x = get(&rates);
            if x.is_nan() {
                return Err(format!(
                    "{F}: {} has no derivative here; the outputs with one are {}",
                    name_of(vr),
                    OUTPUTS_WITH_RATES
                ));
            }
            *o = x;
        }
        Ok(fmi2Status::fmi2OK)
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<fmi2Status, String> {
        const F: &str = "fmi2SetInteger";
        let mut params = self.s.params.clone();
        for (&vr, &n) in vrs.iter().zip(values) {
            self.check_settable(F, vr)?;
            match lookup(vr).map(|v| v.access) {
                Some(Access::Param(ParamAccess::Integer { set, .. })) => set(&mut params, n)
                    .map_err(|allowed| {
                        format!("{F}: {}", out_of_range_integer(&name_of(vr), n, &allowed))
                    })?,
                _ => return Err(unknown(F, vr, "Integer")),
            }
        }
        let inputs = self.s.inputs;
        self.commit(F, params, !vrs.is_empty(), inputs)
    }

    /// Reads String variables; the texts stay valid until the next call
    /// (they live in the instance).
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<&[std::ffi::CString], String> {
        const F: &str = "fmi2GetString";
        let mut out = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            let v = lookup(vr).ok_or_else(|| unknown(F, vr, "String"))?;
            let Access::Param(ParamAccess::String { get, .. }) = v.access else {
                return Err(unknown(F, vr, "String"));
            };
            out.push(
                std::ffi::CString::new(get(&self.s.params))
                    .map_err(|_| format!("{F}: {} holds a NUL character", name_of(vr)))?,
            );
        }
        self.strings = out;
        Ok(&self.strings)
    }

    /// Sets String variables, all or none; `None` is a NULL string pointer
    /// from the host, an error (FMI 2.0.4 has no NULL string value).
    pub fn set_string(
        &mut self,
        vrs: &[u32],
        values: &[Option<&str>],
    ) -> Result<fmi2Status, String> {
        const F: &str = "fmi2SetString";
        let mut params = self.s.params.clone();
        for (&vr, value) in vrs.iter().zip(values) {
            self.check_settable(F, vr)?;
            let Some(Access::Param(ParamAccess::String { get, set })) =
                lookup(vr).map(|v| v.access)
            else {
                return Err(unknown(F, vr, "String"));
            };
            let text = value.ok_or_else(|| {
                format!(
                    "{F}: the value for {} is a NULL pointer: a string is required; the parameter keeps its value '{}' (value reference {vr})",
                    name_of(vr),
                    get(&self.s.params)
                )
            })?;
            set(&mut params, text).map_err(|allowed| {
                format!("{F}: {} = '{text}' is not allowed: {allowed}", name_of(vr))
            })?;
        }
        let inputs = self.s.inputs;
        self.commit(F, params, !vrs.is_empty(), inputs)
    }

    fn commit(
        &mut self,
        function: &str,
        params: ModelParameters,
        params_changed: bool,
        mut inputs: Inputs,
    ) -> Result<fmi2Status, String> {
        // T2 follows T1 z2/z1 until the host sets it (docs/fmu.md), also
        // when z1 or z2 change and during the run.
        if !self.s.set_by_host.t2 {
            inputs.t2 = balancing_t2(&params, inputs.t1);
        }
        let inputs_changed = inputs != self.s.inputs;
        if self.s.state == ModelState::StepComplete {
            if let Some(slave) = self.s.slave.as_mut() {
                slave
                    .set_inputs(inputs)
                    .map_err(|e| format!("{function}: {}", report(&e)))?;
            }
        } else if params_changed || inputs_changed {
            // A model built early in InitializationMode is out of date.
            self.s.slave = None;
        }
        self.s.params = params;
        self.s.inputs = inputs;
        if self.s.slave.is_none() {
            // Before the model exists the start value of oilTemperature is
            // the parameter set's (the lubricant getters follow it).
            self.s.params.oil_temperature = inputs.oil_temperature;
        }
        Ok(fmi2Status::fmi2OK)
    }

    // ---------------------------------------------------------------- step

    pub fn do_step(&mut self, current: f64, h: f64) -> Result<fmi2Status, String> {
        const F: &str = "fmi2DoStep";
        if !current.is_finite() {
            return Err(format!(
                "{F}: currentCommunicationPoint = {current} must be finite"
            ));
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(format!(
                "{F}: communicationStepSize = {h} must be > 0 and finite"
            ));
        }
        let now = self.time();
        cosim::check_communication_point(now, current).map_err(|e| format!("{F}: {e}"))?;
        let end = now + h;
        if let Some(stop) = self.s.stop_time
            && end > stop
            && !cosim::times_match(end, stop)
        {
            return Err(format!(
                "{F}: a step to t = {end} s would pass stopTime = {stop} s set by fmi2SetupExperiment"
            ));
        }
        let slave = self
            .s
            .slave
            .as_mut()
            .ok_or_else(|| format!("{F}: no model"))?;
        let result = slave.do_step(now, h);
        // With input derivatives the inputs moved with the step.
        self.s.inputs = slave.inputs();
        match result {
            Ok(report) => {
                self.s.last_successful_time = slave.time();
                // An overload is information, not a failure: fmi2OK, one
                // line for the first of the run (docs/hosts.md).
                if let Some(text) = &report.first_overload {
                    self.logger
                        .log(Category::Overload, &format!("{F} at t = {now} s: {text}"));
                }
                // Leaving the EHL map's range is information too: fmi2OK,
                // one line per excursion (cosim module docs).
                if let Some(text) = &report.map_excursion {
                    self.logger.log(
                        Category::OperatingMap,
                        &format!("{F} in the step from t = {now} s: {text}"),
                    );
                }
                Ok(fmi2Status::fmi2OK)
            }
            Err(e) => {
                self.s.last_successful_time = e.last_successful_time;
                self.s.state = ModelState::StepFailed;
                self.logger.log(
                    Category::Discard,
                    &format!(
                        "{F} from t = {now} s with h = {h} s discarded: {}; last successful time {} s",
                        e.message, e.last_successful_time
                    ),
                );
                Ok(fmi2Status::fmi2Discard)
            }
        }
    }

    pub fn last_successful_time(&self) -> f64 {
        self.s.last_successful_time
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::variables::by_name;

    fn instance() -> Instance {
        Instance::new(Logger::new(None, std::ptr::null_mut(), "t", false), None)
    }

    fn vr(name: &str) -> u32 {
        by_name(name).unwrap().0
    }

    /// The one time rule (cosim::times_match): relative 1e-9, absolute 1e-12 s.
    #[test]
    fn times_match_is_reference_fmus_is_close() {
        assert!(cosim::times_match(0.0, 0.0));
        assert!(cosim::times_match(1.0, 1.0 + 1e-12));
        assert!(!cosim::times_match(1.0, 1.0 + 1e-6));
        assert!(!cosim::times_match(0.0, 1e-9));
    }

    #[test]
    fn set_real_is_all_or_nothing() {
        let mut i = instance();
        let err = i
            .set_real(&[vr("module"), vr("faceWidth")], &[4e-3, f64::NAN])
            .unwrap_err();
        assert!(err.contains("faceWidth"), "{err}");
        assert_eq!(i.s.params.module, 3e-3, "nothing stored on error");
    }

    /// A value outside a parameter's own range is rejected by
    /// fmi2SetReal, naming the variable, the value and the range; the
    /// parameter keeps its value. Bounds: > 0 for dimensions, nu in [0, 0.5).
    #[test]
    fn set_real_rejects_values_outside_the_own_range() {
        let mut i = instance();
        for (name, bad, allowed) in [
            ("faceWidth", 0.0, "1e-5 m <= faceWidth <= 2 m"),
            ("faceWidth", 1e300, "faceWidth <= 2 m"),
            (
                "J2",
                -1.0,
                "0 (derived from the geometry) or 1e-16 kg.m2 <= J2",
            ),
            ("J2", 1e-300, "1e-16 kg.m2 <= J2"),
            ("eta0", -0.01, "eta0 <= 1000 Pa.s"),
            (
                "oilTemperature",
                -10.0,
                "173.15 K <= oilTemperature <= 673.15 K",
            ),
            ("poissonRatio", 0.5, "0 <= poissonRatio <= 0.49"),
            ("poissonRatio", -0.1, "0 <= poissonRatio <= 0.49"),
            ("youngsModulus", 1e300, "youngsModulus <= 1.2e12 Pa"),
            (
                "maxStepMeshFraction",
                1e-300,
                "1e-4 <= maxStepMeshFraction <= 1",
            ),
            ("speedMax", 1e300, "speedMax <= 10000 rad/s"),
            ("oilTemperatureMax", 1e12, "oilTemperatureMax <= 673.15 K"),
        ] {
            let read = |i: &mut Instance| {
                let mut out = [0.0];
                i.get_real(&[vr(name)], &mut out).unwrap();
                out[0]
            };
            let before = read(&mut i);
            let err = i.set_real(&[vr(name)], &[bad]).unwrap_err();
            assert!(
                err.contains(name) && err.contains(&number(bad)) && err.contains(allowed),
                "{err}"
            );
            assert_eq!(read(&mut i), before, "{name} unchanged");
        }
        for (name, bad) in [("meshSamples", 100_000), ("ehlNodes", 65537), ("z1", 3)] {
            let err = i.set_integer(&[vr(name)], &[bad]).unwrap_err();
            assert!(
                err.contains(name) && err.contains(&bad.to_string()),
                "{err}"
            );
        }
        assert!(i.set_real(&[vr("poissonRatio")], &[0.0]).is_ok());
        assert!(i.set_real(&[vr("faceWidth")], &[1e-4]).is_ok());
    }

    #[test]
    fn outputs_cannot_be_set_and_fixed_params_only_before_init() {
        let mut i = instance();
        let err = i.set_real(&[vr("omega1")], &[1.0]).unwrap_err();
        assert!(err.contains("omega1") && err.contains("output"), "{err}");
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        let err = i.set_real(&[vr("module")], &[4e-3]).unwrap_err();
        assert!(
            err.contains("module") && err.contains("StepComplete"),
            "{err}"
        );
        assert!(i.set_real(&[vr("T1")], &[250.0]).is_ok());
        assert_eq!(i.s.slave.as_ref().unwrap().inputs().t1, 250.0);
    }

    #[test]
    fn nominal_torque_is_t1_at_initialization() {
        let mut i = instance();
        i.set_real(&[vr("T1")], &[200.0]).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        assert_eq!(i.s.slave.as_ref().unwrap().params().nominal_torque, 200.0);
    }

    /// The speed-held drive holds nominalSpeed unless the host sets
    /// referenceSpeed (a user who changes only nominalSpeed must not get
    /// the start value's 2000 rpm held).
    #[test]
    fn reference_speed_follows_nominal_speed_unless_set() {
        let mut i = instance();
        i.set_integer(&[vr("dampingModel")], &[0]).unwrap();
        i.set_real(&[vr("nominalSpeed")], &[314.0]).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        assert_eq!(i.s.slave.as_ref().unwrap().inputs().reference_speed, 314.0);
        i.reset();
        i.set_integer(&[vr("dampingModel")], &[0]).unwrap();
        i.set_real(&[vr("nominalSpeed"), vr("referenceSpeed")], &[314.0, 300.0])
            .unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        assert_eq!(i.s.slave.as_ref().unwrap().inputs().reference_speed, 300.0);
    }
}
