//! The safe co-simulation slave: parameters in, steps, outputs out.
//!
//! This is the only thing the FMI layer (`fmi2`) talks to. It has no FFI
//! types and no `unsafe`. Its API is the contract between the physics core
//! and the C ABI:
//!
//! - `Slave::new(params, inputs, start_time)` does all the initialization
//!   work (geometry, load distribution, EHL damping tables) and fails with a
//!   `ModelError` whose message names the offending parameter;
//! - `set_inputs` rejects NaN / infinite torques;
//! - `do_step(current_time, h)` advances exactly to `current_time + h` or
//!   returns a `StepError` that says where it stopped (the state stays
//!   readable there);
//! - `outputs()` / `calculated()` read the state;
//! - `Clone` is the FMU state; `to_bytes` / `from_bytes` its serialization.
//!
//! The physics is `dynamics` (eqs. 2, 10-14) stepped by `integrator`.
//!
//! **Initial state.** w1 = nominalSpeed, w2 = nominalSpeed z1/z2, mesh
//! phase 0, the mesh at the quasi-static equilibrium deflection for the
//! input torques (`Dynamics::initial_state`), so a host starts smoothly.
//!
//! **Overloads are information, not failures** (`Overloads`,
//! `StepReport`; the status policy of the FMI layer is in docs/hosts.md):
//! the tooth strength criterion is a pitch-point Hertz pressure of
//! `HERTZ_PRESSURE_LIMIT` = 2.5 GPa for one pair carrying the whole load,
//! i.e. a LOA force F_lim = pi R b p_lim^2 / E* (Hertz line contact p0 =
//! sqrt(w E*/(pi R)), w = F/b, R the reduced pitch radius, 1/E* = 2(1 -
//! nu^2)/E). A step is overloaded when the input torques (|T1|/r1,
//! |T2|/r2) or the largest dynamic mesh force of the step (every substep's
//! start and the end) exceed F_lim. The slave keeps the peak |mesh force|
//! so far, the number of overload episodes (maximal runs of overloaded
//! steps) and the time spent overloaded; the step report carries one
//! message, for the first episode of the run only, and `overload_summary`
//! one line for the end of the run. The computation itself is as accurate
//! in an overload as outside it.
//!
//! **Operating map.** For the EHL damping models the slave builds the
//! operating map at initialization (`pipeline::initialize_mapped`) and the
//! table follows the operating point (`operating_point`: the pair's
//! rigid-body speed, the quasi-static mesh torque of the applied torques,
//! the input oilTemperature), sampled at the start of every step and every
//! `MAP_UPDATE_TICKS` of physics time; `MapTracker` says when to
//! re-interpolate (0.5% in speed or torque, 0.05 K) and when an excursion
//! beyond the range starts (reported once in the `StepReport`, never an
//! error).
//!
//! **Shared tables.** The slave holds the dynamics (the mesh model with its
//! load-distribution and EHL fields, the coefficient tables `Dynamics`
//! derives from it, and the map) behind an `Arc`, so `Clone` (an FMU state,
//! `fmi2GetFMUstate`) copies only the dynamic state and shares the tables.
//! Only a re-interpolation changes them, in place; it copies them first
//! (`Arc::make_mut`) only while a saved state shares them, and the map
//! itself is never copied.
//!
//! **Serialization** (`to_bytes` / `from_bytes`): the one envelope of
//! `model::envelope` (kind `Slave`) around a `SlaveBytes` body: the
//! parameters, the inputs and a [`SlaveRecord`] (serde derives, postcard).
//! The record stores the mesh model by value (with its table at the
//! tracked operating point) and the tracked point, so a fresh slave in
//! another process continues bit-identically: `Dynamics::new` rebuilds its
//! derived tables from the stored mesh model exactly as at initialization,
//! the table itself is validated on decoding (`MeshTable::new`), and the
//! map is rebuilt from the parameters (deterministic) or shared with a live
//! slave of the same parameters (`restore`).
//!
//! **Input derivatives** (`set_input_rates`, fmi2SetRealInputDerivatives
//! of order 1): the inputs change linearly over a step, u(t) = u(t_c) +
//! u'(t_c) (t - t_c), and at its end they are u(t_c + h), where the next
//! step starts. The step is then integrated in pieces of at most one
//! integrator substep with the inputs at each piece's midpoint (second
//! order in the substep, as the substep rule's own error); the flange's
//! far end (`dynamics::flange`, F2) moves with the speed flangeSpeed(t),
//! i.e. its angle follows a parabola. Zero rates (the default) hold the
//! inputs constant. `output_rates` gives the first time derivatives of the
//! coupling outputs (`Dynamics::output_rates`, fmi2GetRealOutputDerivatives).
//! Feeding one FMU's output derivatives into the next one's input
//! derivatives does not help the shaft of a gear chain: the rigid-body
//! analysis promises four times the stable step, but the coupled signals
//! carry the mesh vibration, which a first-order extrapolation amplifies
//! (measured: docs/drivetrain.md, "Communication step"), so the FMU does
//! not advertise its output derivatives (maxOutputDerivativeOrder 0). The
//! rates are not part of a serialized state.
//!
//! **Communication points.** One rule, [`check_communication_point`], used
//! by `do_step` and by the FMI layer: the host's current time must match
//! the slave's within a relative 1e-9 (absolute 1e-12 s near 0). The step
//! then starts from the slave's own time.
//!
//! **Time grid.** The host's step size h still carries its rounding (fmusim
//! passes h_n = t_{n+1} - t_n with t_n = t0 + n h, which varies by a few
//! ulps; the FMU Compliance Checker passes h and accumulates t += h). So
//! the physics runs on a grid of `TIME_QUANTUM` = 1 ns ticks counted from
//! the start time: a step ends at the tick nearest to the slave's time + h
//! and integrates over a whole number of ticks, computed from integers. Two
//! hosts whose communication points differ only by round-off give the same
//! tick counts, the same substeps and bit-identical results
//! (tests/time_rounding.rs); without the grid, at an operating point where
//! the teeth rattle, the difference grew to 29 % on omega1 within 0.1 s.
//! The price: the physics time differs from the host's by at most half a
//! tick, 0.5 ns (a phase error of 0.5 ns x w1 ~ 1e-7 rad at 2000 rpm, not
//! accumulated, as the end tick is computed from the absolute time), and
//! only for steps that are not a whole number of nanoseconds.

use crate::dynamics::integrator::{Settings, Statistics, advance, check_work};
use crate::dynamics::{DynState, Dynamics};
use crate::gear::{GearPair, GeometryNotes};
use crate::lubricant::table;
use crate::mesh::operating_map::{MapTracker, OperatingPoint};
use crate::mesh::pipeline;
use crate::model::envelope::{self, Kind};
use crate::model::error::ModelError;
use crate::model::io::{CalculatedParameters, Inputs, Outputs};
use crate::model::mesh_model::MeshModel;
use crate::model::param_spec::OIL_TEMPERATURE;
use crate::model::params::ModelParameters;
use serde::{Deserialize, Serialize};
use std::borrow::Cow;
use std::sync::Arc;

/// A step that could not be completed.
#[derive(Clone, Debug, PartialEq)]
pub struct StepError {
    /// Time up to which the state is valid (fmi2LastSuccessfulTime).
    pub last_successful_time: f64,
    pub message: String,
}

/// Information from a step for the FMI layer to log (never an error).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StepReport {
    /// The first overload of the run (module docs), described once; later
    /// episodes are only counted (`Overloads`).
    pub first_overload: Option<String>,
    /// The operating point left the EHL map's range in this step (module
    /// docs, "Operating map"): the first excursion that started in it.
    pub map_excursion: Option<String>,
}

/// The overload record of a run (module docs): information about the
/// operating point, reported through outputs, never an error.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Overloads {
    /// Largest |mesh force| since the start, over every substep \[N\].
    pub peak_force: f64,
    /// Was the last step overloaded?
    pub active: bool,
    /// Overload episodes so far (maximal runs of overloaded steps).
    pub episodes: u64,
    /// End time of the first overloaded step \[s\] (NaN before one).
    pub first_time: f64,
    /// Total duration of the overloaded steps \[s\].
    pub duration: f64,
    /// End time of the last overloaded step \[s\] (NaN before one).
    pub last_time: f64,
}

impl Default for Overloads {
    fn default() -> Self {
        Overloads {
            peak_force: 0.0,
            active: false,
            episodes: 0,
            first_time: f64::NAN,
            duration: 0.0,
            last_time: f64::NAN,
        }
    }
}

/// Excursion lines per simulated second (module docs, "Operating map"): an
/// operating point that crosses the map's edge back and forth (an oil
/// temperature alternating between two values every step, a torque ripple
/// across torqueMax) would otherwise report every crossing; the rest are
/// counted and summarized at the end of the run (`excursion_summary`).
pub const EXCURSION_LINES_PER_SECOND: u32 = 3;

/// The rate limit of the excursion lines: the simulated second (in whole
/// seconds of physics time since the state's origin) and its lines so far,
/// and the lines suppressed in the whole run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LineLimit {
    second: i64,
    lines: u32,
    /// Excursions not reported since the start of the run.
    pub suppressed: u64,
}

impl LineLimit {
    /// May a line be sent at physics time `ticks`? Counts it either way.
    fn allow(&mut self, ticks: i64) -> bool {
        let second = ticks.div_euclid(1_000_000_000);
        if second != self.second {
            self.second = second;
            self.lines = 0;
        }
        if self.lines < EXCURSION_LINES_PER_SECOND {
            self.lines += 1;
            true
        } else {
            self.suppressed += 1;
            false
        }
    }
}

/// The physics time grid (module docs, "Time grid") \[s\].
pub const TIME_QUANTUM: f64 = 1.0e-9;

/// How often the EHL table follows the operating point within a step, in
/// `TIME_QUANTUM` ticks from the start (module docs, "Operating map"):
/// every 0.1 ms of physics time, and at every communication point. A
/// 500 -> 4000 rpm run-up in 1 s moves the speed by 0.2% in 0.1 ms at its
/// fastest (d ln w1/dt = 3500/(500 x 1 s) = 7/s), below the tracker's 0.5%.
pub const MAP_UPDATE_TICKS: i64 = 100_000;

/// Largest tick count the grid allows (2^62 ticks = 146 years at 1 ns;
/// far from the i64 limit so that differences never overflow).
const MAX_TICKS: f64 = 4.611_686_018_427_388e18;

/// Tooth strength criterion: pitch-point Hertz pressure of one pair
/// carrying the whole load \[Pa\] (2.5 GPa: about 1.7x the allowable contact
/// stress sigma_Hlim ~ 1.5 GPa of case-hardened steel, ISO 6336-5, i.e.
/// a static overload beyond which flank damage is expected).
pub const HERTZ_PRESSURE_LIMIT: f64 = 2.5e9;

/// Communication points are compared with a relative tolerance (the
/// Reference-FMUs `isClose` idea). 1e-9 relative is about 1e4 ulp: it
/// accepts the round-off of a host that accumulates t += h for 1e6 steps
/// (1e6 * 2^-52 = 2.2e-10) and rejects any mismatch a host could mean.
pub const TIME_RELATIVE_TOLERANCE: f64 = 1.0e-9;
/// Absolute floor of the comparison near t = 0 \[s\].
pub const TIME_ABSOLUTE_TOLERANCE: f64 = 1.0e-12;

/// Two times equal within the tolerances above (the one rule of the crate
/// for communication points and stop times).
pub fn times_match(a: f64, b: f64) -> bool {
    let d = (a - b).abs();
    d <= TIME_ABSOLUTE_TOLERANCE || d <= TIME_RELATIVE_TOLERANCE * a.abs().max(b.abs())
}

/// Checks a host's current communication point `given` against the
/// slave's time `expected` ([`times_match`]); the message names both.
pub fn check_communication_point(expected: f64, given: f64) -> Result<(), String> {
    if times_match(expected, given) {
        Ok(())
    } else {
        Err(format!(
            "currentCommunicationPoint = {given} s does not match the time of the FMU: expected {expected} s (relative tolerance {TIME_RELATIVE_TOLERANCE})"
        ))
    }
}

/// The co-simulation slave.
#[derive(Clone, Debug)]
pub struct Slave {
    params: ModelParameters,
    inputs: Inputs,
    time: f64,
    /// The immutable tables, shared by every clone (module doc).
    dynamics: Arc<Dynamics>,
    state: DynState,
    settings: Settings,
    calculated: CalculatedParameters,
    /// LOA force at the Hertz pressure limit \[N\].
    force_limit: f64,
    /// Physics time in `TIME_QUANTUM` ticks since the state's origin time.
    ticks: i64,
    overloads: Overloads,
    /// The operating point of the EHL table (`None` without a map).
    tracker: Option<MapTracker>,
    /// The first time derivatives of the inputs (module docs, "Input
    /// derivatives"); zero: the inputs are held over a step.
    input_rates: Inputs,
    /// The rate limit of the excursion lines.
    excursion_lines: LineLimit,
}

fn calculated_parameters(dynamics: &Dynamics) -> CalculatedParameters {
    let mesh = dynamics.mesh();
    let (zeta_mean, zeta_max, zeta_min) = dynamics.zeta_statistics();
    CalculatedParameters {
        contact_ratio: mesh.contact_ratio,
        base_pitch: mesh.base_pitch,
        backlash: mesh.backlash,
        pitch_hertz_pressure: mesh.pitch_hertz_pressure,
        mean_mesh_stiffness: mesh.mean_stiffness,
        equivalent_mass: mesh.equivalent_mass,
        natural_frequency: (mesh.mean_stiffness / mesh.equivalent_mass).sqrt()
            / (2.0 * std::f64::consts::PI),
        zeta_mean,
        zeta_max,
        zeta_min,
        inertia1: dynamics.inertias().0,
        inertia2: dynamics.inertias().1,
        drive_stiffness: dynamics.drive().stiffness,
        drive_damping: dynamics.drive().damping,
        stable_communication_step: dynamics.flange().stable_communication_step(),
        // The dimensions come from the parameters, not the tables: set by
        // `Slave::new` (and restored with the record).
        geometry: Default::default(),
    }
}

/// F_lim = pi R b p_lim^2 / E* (module docs) \[N\].
fn hertz_force_limit(params: &ModelParameters, mesh: &MeshModel) -> f64 {
    let e_star =
        params.youngs_modulus / (2.0 * (1.0 - params.poisson_ratio * params.poisson_ratio));
    let tan_phi = mesh.operating_pressure_angle.tan();
    let (rp1, rp2) = (mesh.base_radius1 * tan_phi, mesh.base_radius2 * tan_phi);
    let reduced = rp1 * rp2 / (rp1 + rp2);
    std::f64::consts::PI * reduced * params.face_width * HERTZ_PRESSURE_LIMIT.powi(2) / e_star
}

fn check_inputs(inputs: &Inputs) -> Result<(), ModelError> {
    if !inputs.t1.is_finite() {
        return Err(ModelError::NonFinite {
            name: "input T1",
            value: inputs.t1,
        });
    }
    if !inputs.t2.is_finite() {
        return Err(ModelError::NonFinite {
            name: "input T2",
            value: inputs.t2,
        });
    }
    for (name, value) in [
        ("input referenceSpeed", inputs.reference_speed),
        ("input flangeAngle", inputs.flange_angle),
        ("input flangeSpeed", inputs.flange_speed),
        ("input oilTemperature", inputs.oil_temperature),
    ] {
        if !value.is_finite() {
            return Err(ModelError::NonFinite { name, value });
        }
    }
    if !OIL_TEMPERATURE.contains(inputs.oil_temperature) {
        return Err(crate::model::error::ParamError {
            field: "oilTemperature",
            value: inputs.oil_temperature,
            allowed: OIL_TEMPERATURE.allowed("oilTemperature", Some("K")),
        }
        .into());
    }
    Ok(())
}

impl Slave {
    /// The slave of `params` (module docs); the viscosity table, if any, is
    /// read relative to the working directory (`initialize` for the FMU's
    /// resources folder and the notes).
    pub fn new(
        params: ModelParameters,
        inputs: Inputs,
        start_time: f64,
    ) -> Result<Slave, ModelError> {
        Self::initialize(params, inputs, start_time, None).map(|(slave, _)| slave)
    }

    /// The slave of `params`, with the notes of the initialization for the
    /// log (a viscosity table's warnings, a table that is set but unused).
    /// Every parameter is checked first (`ModelParameters::validate`), then
    /// the viscosity table is read once (`lubricant::table::with_table`: a
    /// relative path is looked for in `resources`, the FMU's resources
    /// folder URI, then in the working directory) and kept in the
    /// parameters, so the FMU state carries it.
    pub fn initialize(
        params: ModelParameters,
        inputs: Inputs,
        start_time: f64,
        resources: Option<&str>,
    ) -> Result<(Slave, Vec<String>), ModelError> {
        params.validate()?;
        let (loaded, notes) = table::with_table(&params, resources)
            .map_err(crate::lubricant::LubricantError::from)?;
        let params = loaded.into_owned();

        check_inputs(&inputs)?;
        if !start_time.is_finite() {
            return Err(ModelError::NonFinite {
                name: "start time",
                value: start_time,
            });
        }
        let geometry = GearPair::new(&params)?.in_use();
        let (mesh, map) = pipeline::initialize_mapped(&params)?;
        let mut dynamics = Dynamics::new(&params, mesh)?;
        let tracker = map.map(|map| {
            let map = Arc::new(map);
            // The table of `initialize_mapped` is the map's at the start point.
            let (tracker, _) = MapTracker::new(&map, &pipeline::start_point(&params));
            dynamics.attach_map(map, &tracker.operating_point());
            tracker
        });
        let dynamics = Arc::new(dynamics);
        let state = dynamics.initial_state(&inputs, start_time);
        let mut slave = Self::assemble(params, inputs, start_time, dynamics, state);
        slave.tracker = tracker;
        slave.calculated.geometry = geometry;
        Ok((slave, notes))
    }

    /// The summary of the geometry in use and the gear engineer's warnings
    /// (`GearPair::notes`: nearly pointed tips, a backlash far beyond the
    /// recommended minimum, the example's rack kept for another pair), for
    /// the log at initialization; `None` if the parameters do not build a
    /// pair (a slave always has parameters that do).
    pub fn geometry_notes(&self) -> Option<GeometryNotes> {
        GearPair::new(&self.params)
            .ok()
            .map(|g| g.notes(&self.params))
    }

    /// The operating point the EHL table follows (module docs, "Operating
    /// map"): the pinion speed of the pair's rigid-body rotation W (`drive`,
    /// D3: w1 without the mesh vibration, which the dynamics resolve
    /// themselves), the quasi-static mesh torque of the applied torques
    /// (`Dynamics::quasi_static_torque`: T1 in a steady torque-driven run; it
    /// follows the speed-held drive's torque and a shaft's load torque, so a
    /// drive fed with T1 = 0 still maps the torque it transmits, and a
    /// run-up the torque the mesh carries) and the input oilTemperature.
    pub fn operating_point(&self) -> OperatingPoint {
        OperatingPoint {
            speed: self.dynamics.rigid_body_speed(&self.state.y),
            torque: self
                .dynamics
                .quasi_static_torque(&self.state.y, &self.inputs),
            oil_temperature: self.inputs.oil_temperature,
        }
    }

    /// The operating point the current EHL table was interpolated at (the
    /// clamped one; `None` without a map).
    pub fn table_point(&self) -> Option<OperatingPoint> {
        self.tracker.map(|t| t.operating_point())
    }

    /// Moves the EHL table to the current operating point (module docs):
    /// re-interpolates in place when it moved by more than the tracker's
    /// tolerance (copying the tables first only if an FMU state shares
    /// them), and returns the message of an excursion that starts.
    fn follow_operating_point(&mut self) -> Option<String> {
        let op = self.operating_point();
        let tracker = self.tracker.as_mut()?;
        let map = Arc::clone(self.dynamics.map()?);
        let update = tracker.update(&map, &op);
        if let Some(lookup) = update.refresh {
            Arc::make_mut(&mut self.dynamics).refill(&lookup, &tracker.operating_point());
        }
        update.excursion
    }

    fn assemble(
        params: ModelParameters,
        inputs: Inputs,
        time: f64,
        dynamics: Arc<Dynamics>,
        state: DynState,
    ) -> Slave {
        Slave {
            settings: Settings::new(params.max_step_mesh_fraction),
            calculated: calculated_parameters(&dynamics),
            force_limit: hertz_force_limit(&params, dynamics.mesh()),
            params,
            inputs,
            time,
            dynamics,
            state,
            ticks: 0,
            overloads: Overloads::default(),
            tracker: None,
            input_rates: Inputs::zero(),
            excursion_lines: LineLimit::default(),
        }
    }

    pub fn params(&self) -> &ModelParameters {
        &self.params
    }

    pub fn set_inputs(&mut self, inputs: Inputs) -> Result<(), ModelError> {
        check_inputs(&inputs)?;
        self.inputs = inputs;
        Ok(())
    }

    pub fn inputs(&self) -> Inputs {
        self.inputs
    }

    /// Sets the first time derivatives of the inputs (module docs, "Input
    /// derivatives"): from the next step on the inputs change at these
    /// rates, u(t) = u + u' (t - t_c), until this is called again
    /// (`set_inputs` sets the values and keeps the rates). Rejects NaN or
    /// infinite rates.
    pub fn set_input_rates(&mut self, rates: Inputs) -> Result<(), ModelError> {
        for (name, value) in [
            ("the derivative of input T1", rates.t1),
            ("the derivative of input T2", rates.t2),
            (
                "the derivative of input referenceSpeed",
                rates.reference_speed,
            ),
            ("the derivative of input flangeAngle", rates.flange_angle),
            ("the derivative of input flangeSpeed", rates.flange_speed),
            (
                "the derivative of input oilTemperature",
                rates.oil_temperature,
            ),
        ] {
            if !value.is_finite() {
                return Err(ModelError::NonFinite { name, value });
            }
        }
        self.input_rates = rates;
        Ok(())
    }

    pub fn input_rates(&self) -> Inputs {
        self.input_rates
    }

    /// The first time derivatives of the outputs that have one
    /// (`Dynamics::output_rates`; the others NaN), at the physics time.
    pub fn output_rates(&self) -> Outputs {
        self.dynamics
            .output_rates(&self.state, &self.inputs, &self.input_rates)
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    /// The safe physics core (for tests, benches and the study command).
    pub fn dynamics(&self) -> &Dynamics {
        &self.dynamics
    }

    /// The dynamic state (for tests and diagnostics).
    pub fn state(&self) -> &DynState {
        &self.state
    }

    /// LOA force at the tooth-strength limit (module docs) \[N\].
    pub fn force_limit(&self) -> f64 {
        self.force_limit
    }

    /// Advances from `current_time` (must be the slave's time) to
    /// `current_time + h`. Allocation-free unless a warning or an error is
    /// reported.
    pub fn do_step(&mut self, current_time: f64, h: f64) -> Result<StepReport, StepError> {
        if !(h > 0.0 && h.is_finite()) {
            return Err(StepError {
                last_successful_time: self.time,
                message: format!("communication step size must be > 0 and finite but was {h}"),
            });
        }
        if let Err(message) = check_communication_point(self.time, current_time) {
            return Err(StepError {
                last_successful_time: self.time,
                message,
            });
        }
        // From the slave's own time: the host's rounding of its
        // communication point does not enter the result (module doc).
        let current_time = self.time;
        let target = ((current_time + h - self.state.origin_time) / TIME_QUANTUM).round();
        if !(target.abs() < MAX_TICKS) {
            return Err(StepError {
                last_successful_time: self.time,
                message: format!(
                    "the step to t = {} s is beyond the FMU's time grid of {TIME_QUANTUM} s ticks \
                     from the start time {} s",
                    current_time + h,
                    self.state.origin_time
                ),
            });
        }
        // target >= ticks for h > 0 (both rounded from increasing times);
        // max() guards a restored state.
        let target = (target as i64).max(self.ticks);
        let (r1, r2) = self.dynamics.base_radii();
        let input_force = (self.inputs.t1 / r1).abs().max((self.inputs.t2 / r2).abs());
        let mut stats = Statistics::default();
        let mut excursion = None;
        // The work bound of the whole step, before anything moves
        // (integrator module docs, "Work bound").
        let duration = (target - self.ticks) as f64 * TIME_QUANTUM;
        if let Err(failure) = check_work(&self.dynamics, &self.state, &self.settings, duration, 0) {
            return Err(StepError {
                last_successful_time: self.time,
                message: failure.message,
            });
        }
        self.dynamics.rebase_shaft(&mut self.state, &self.inputs);
        // Whole chunks of ticks; with a map they end at the multiples of
        // MAP_UPDATE_TICKS too, and the table follows the operating point
        // at the start of each (module docs, "Operating map").
        let start_ticks = self.ticks;
        let mut tick = self.ticks;
        // With input derivatives the step is cut into pieces of at most one
        // integrator substep, each with the inputs at its midpoint (module
        // docs, "Input derivatives"); without, the inputs are the held ones.
        let rates = self.input_rates;
        let interpolate = !rates.is_zero();
        let held = self.inputs;
        while tick < target {
            let mut end = if self.tracker.is_some() {
                ((tick / MAP_UPDATE_TICKS + 1) * MAP_UPDATE_TICKS).min(target)
            } else {
                target
            };
            if interpolate {
                let piece = crate::dynamics::integrator::max_substep(
                    &self.dynamics,
                    &self.state,
                    &self.settings,
                );
                let piece_ticks = ((piece / TIME_QUANTUM).floor() as i64).max(1);
                end = end.min(tick + piece_ticks);
                let mid = 0.5 * (tick + end - 2 * start_ticks) as f64 * TIME_QUANTUM;
                self.inputs = held.advanced(&rates, mid);
            }
            if let Some(m) = self.follow_operating_point() {
                // One line per step at most, and at most
                // EXCURSION_LINES_PER_SECOND per simulated second; the rest
                // are counted (`excursion_summary`).
                if excursion.is_some() {
                    self.excursion_lines.suppressed += 1;
                } else if self.excursion_lines.allow(tick) {
                    excursion = Some(m);
                }
            }
            // What is left of the step's work bound for this chunk.
            let settings = Settings {
                max_rk4_steps: self
                    .settings
                    .max_rk4_steps
                    .saturating_sub(stats.rhs_evaluations / 4),
                ..self.settings
            };
            let result = advance(
                &self.dynamics,
                &mut self.state,
                &self.inputs,
                (end - tick) as f64 * TIME_QUANTUM,
                &settings,
                &mut stats,
            );
            if let Err(failure) = result {
                let before = (tick - start_ticks) as f64 * TIME_QUANTUM;
                self.time = current_time + before + failure.elapsed;
                self.ticks = tick + (failure.elapsed / TIME_QUANTUM).round() as i64;
                if interpolate {
                    self.inputs = held.advanced(&rates, self.time - current_time);
                }
                let message = if failure.unphysical {
                    format!("{}. {}", failure.message, self.runaway_cause(h))
                } else {
                    failure.message
                };
                return Err(StepError {
                    last_successful_time: self.time,
                    message,
                });
            }
            tick = end;
        }
        if interpolate {
            // The inputs at the end of the step, where the next one starts.
            self.inputs = held.advanced(&rates, h);
        }
        self.time = current_time + h;
        self.ticks = target;
        // The mesh force of the end state (the outputs' meshForce), for the
        // peak: the forces alone, not every output.
        let y = &self.state.y;
        let end_force = self.dynamics.mesh_force(&self.dynamics.forces(
            y,
            self.state.contact,
            self.state.segment,
        ));
        let peak = stats.max_abs_mesh_force.max(end_force.abs());
        let mut report = self.record_overload(input_force, peak, h);
        report.map_excursion = excursion;
        Ok(report)
    }

    /// The likely cause of an unphysical state reached in a communication
    /// step of `h` \[s\] (`dynamics` module docs, "Unphysical state"), with
    /// the step that would be safe.
    fn runaway_cause(&self, h: f64) -> String {
        use crate::model::params::LoadMode;
        let safe = self.calculated.stable_communication_step;
        let (r1, r2) = self.dynamics.base_radii();
        let input_force = (self.inputs.t1 / r1).abs().max((self.inputs.t2 / r2).abs());
        if input_force > self.force_limit {
            return format!(
                "Likely cause: the input torques T1 = {} N m and T2 = {} N m (a force of {:.1} N \
                 along the line of action, beyond the tooth strength {:.1} N) drive the pair \
                 far beyond its strength",
                self.inputs.t1, self.inputs.t2, input_force, self.force_limit
            );
        }
        match self.dynamics.flange().mode {
            LoadMode::Shaft if h > safe => format!(
                "Likely cause: the explicit coupling of the shaft (loadMode 1: flangeAngle and \
                 flangeSpeed in, loadTorque out) is unstable at this communication step, h = {h} \
                 s: it is stable below stableCommunicationStep = 2 shaftDamping / shaftStiffness \
                 = {safe:.3e} s for any far end (up to (1 + J_far/J_gear) times that; \
                 docs/drivetrain.md, \"Communication step\"). Use a step below {safe:.3e} s, or \
                 more shaft damping (shaftDamping)"
            ),
            LoadMode::Shaft => format!(
                "Likely cause: the host's model at the far end of the shaft (flangeAngle, \
                 flangeSpeed) or at the pinion (T1) is unstable or not a drivetrain; the shaft's \
                 own coupling is stable at this step (h = {h} s <= stableCommunicationStep = \
                 {safe:.3e} s)"
            ),
            LoadMode::Torque => format!(
                "Likely cause: the torques T1 and T2 come from a host model that feeds the \
                 speeds back explicitly and is unstable at this communication step, h = {h} s \
                 (a shaft or a motor model on the other side of the coupling). Reduce the \
                 communication step: if T1 is the shaft torque (loadTorque) of another gearpair \
                 with loadMode 1, below that one's stableCommunicationStep; docs/drivetrain.md, \
                 \"Communication step\""
            ),
        }
    }

    /// Updates the overload record after a step of length `h` whose input
    /// force is `input_force` and whose peak |mesh force| is `peak` \[N\].
    fn record_overload(&mut self, input_force: f64, peak: f64, h: f64) -> StepReport {
        let o = &mut self.overloads;
        o.peak_force = o.peak_force.max(peak);
        let over = peak > self.force_limit || input_force > self.force_limit;
        let mut report = StepReport::default();
        if over {
            if !o.active {
                o.episodes += 1;
                if o.episodes == 1 {
                    o.first_time = self.time;
                    let cause = if input_force > self.force_limit {
                        format!(
                            "the input torques T1 = {} N m, T2 = {} N m give a mesh force of \
                             {input_force:.1} N",
                            self.inputs.t1, self.inputs.t2
                        )
                    } else {
                        format!("the dynamic mesh force reached {peak:.1} N")
                    };
                    report.first_overload = Some(format!(
                        "overload in the step ending at t = {} s: {cause}, beyond the \
                         tooth-strength limit {:.1} N (pitch Hertz pressure {} GPa). The \
                         computation continues; further overloads are counted in the outputs \
                         overloadCount and peakMeshForce and summarized at the end of the run",
                        self.time,
                        self.force_limit,
                        HERTZ_PRESSURE_LIMIT / 1e9
                    ));
                }
            }
            o.duration += h;
            o.last_time = self.time;
        }
        o.active = over;
        report
    }

    /// The overload record of the run so far.
    pub fn overloads(&self) -> &Overloads {
        &self.overloads
    }

    /// One line for the end of a run whose excursion lines were rate
    /// limited (`EXCURSION_LINES_PER_SECOND`), `None` without.
    pub fn excursion_summary(&self) -> Option<String> {
        let n = self.excursion_lines.suppressed;
        (n > 0).then(|| {
            format!(
                "{n} further excursion(s) of the operating point beyond the EHL map's range were \
                 not logged (at most {EXCURSION_LINES_PER_SECOND} lines per simulated second)"
            )
        })
    }

    /// One line for the end of a run with overloads, `None` without.
    pub fn overload_summary(&self) -> Option<String> {
        let o = &self.overloads;
        (o.episodes > 0).then(|| {
            format!(
                "{} overload episode(s) between t = {} s and t = {} s, {:.6} s in overload in \
                 total; peak mesh force {:.1} N against the tooth-strength limit {:.1} N",
                o.episodes, o.first_time, o.last_time, o.duration, o.peak_force, self.force_limit
            )
        })
    }

    /// The physics time: the start time plus the whole ticks integrated
    /// (module docs, "Time grid") \[s\].
    pub fn physics_time(&self) -> f64 {
        self.state.origin_time + self.ticks as f64 * TIME_QUANTUM
    }

    /// The outputs at the physics time, with the overload record.
    pub fn outputs(&self) -> Outputs {
        let mut o = self
            .dynamics
            .outputs(self.physics_time(), &self.state, &self.inputs);
        o.peak_mesh_force = self.overloads.peak_force.max(o.mesh_force.abs());
        o.overload = self.overloads.active as i32;
        o.overload_count = i32::try_from(self.overloads.episodes).unwrap_or(i32::MAX);
        o
    }

    pub fn calculated(&self) -> &CalculatedParameters {
        &self.calculated
    }

    /// The slave's record for a serialized state (without the parameters
    /// and inputs, which the caller stores once beside it).
    pub fn record(&self) -> SlaveRecord<'_> {
        SlaveRecord {
            mesh: Cow::Borrowed(self.dynamics.mesh()),
            time: self.time,
            ticks: self.ticks,
            state: self.state,
            overloads: self.overloads,
            tracker: self.tracker,
            calculated: self.calculated,
            excursion_lines: self.excursion_lines,
        }
    }

    /// Rebuilds a slave from its parameters, inputs and record: the derived
    /// tables are rebuilt from the stored mesh model (`Dynamics::new`,
    /// deterministic, so identical to the original's); the operating map is
    /// shared with `reuse` when that slave has the same parameters (its map
    /// is then the same), else rebuilt (`pipeline::build_map`, bit-identical
    /// for any thread count); everything is validated, nothing panics.
    pub fn restore(
        params: ModelParameters,
        inputs: Inputs,
        record: SlaveRecord<'_>,
        reuse: Option<&Slave>,
    ) -> Result<Slave, ModelError> {
        let bad = |what: &str| ModelError::state(what);
        params
            .validate()
            .map_err(|e| ModelError::state_because("parameters", e))?;
        check_inputs(&inputs).map_err(|e| ModelError::state_because("the inputs", e))?;
        let mut dynamics = Dynamics::new(&params, record.mesh.into_owned())
            .map_err(|e| ModelError::state_because("the mesh model", e))?;
        match (&record.tracker, pipeline::uses_map(&params)) {
            (Some(tracker), true) => {
                let at = tracker.operating_point();
                if !(at.speed.is_finite()
                    && at.torque.is_finite()
                    && at.oil_temperature.is_finite())
                {
                    return Err(bad("non-finite operating point of the map"));
                }
                let shared = reuse
                    .filter(|s| s.params == params)
                    .and_then(|s| s.dynamics.map().cloned());
                let map = match shared {
                    Some(map) => map,
                    None => Arc::new(
                        pipeline::build_map(&params)
                            .map_err(|e| ModelError::state_because("the operating map", e))?,
                    ),
                };
                if map.template().knots().count() != dynamics.mesh().table.knots().count() {
                    return Err(bad("the mesh table does not match the operating map"));
                }
                dynamics.attach_map(map, &at);
            }
            (None, false) => {}
            _ => {
                return Err(bad(
                    "the operating-map record does not match the damping model",
                ));
            }
        }
        let state = record.state;
        if state.segment >= dynamics.segment_count() {
            return Err(bad(&format!("segment {} out of range", state.segment)));
        }
        if !(record.time.is_finite()
            && state.origin_time.is_finite()
            && state.origin_dte.is_finite()
            && state.shaft_origin_twist.is_finite()
            && state.y.iter().all(|v| v.is_finite()))
        {
            return Err(bad("non-finite time or state"));
        }
        if !(0..=MAX_TICKS as i64).contains(&record.ticks) {
            return Err(bad(&format!("tick count {} out of range", record.ticks)));
        }
        let o = &record.overloads;
        if !(o.peak_force.is_finite() && o.peak_force >= 0.0 && o.duration >= 0.0) {
            return Err(bad("overload record out of range"));
        }
        let mut slave = Self::assemble(params, inputs, record.time, Arc::new(dynamics), state);
        slave.ticks = record.ticks;
        slave.overloads = record.overloads;
        slave.tracker = record.tracker;
        slave.calculated = record.calculated;
        slave.excursion_lines = record.excursion_lines;
        Ok(slave)
    }

    /// Serializes the whole slave (parameters, inputs, tables, state) in the
    /// one envelope (module doc).
    pub fn to_bytes(&self) -> Vec<u8> {
        let body = SlaveBytes {
            params: Cow::Borrowed(&self.params),
            inputs: self.inputs,
            record: self.record(),
        };
        // Encoding into a Vec fails only for a type postcard cannot express,
        // which none of these is; an empty buffer then fails `from_bytes`.
        envelope::seal(Kind::Slave, 0, &body).unwrap_or_default()
    }

    /// Restores a slave from `to_bytes` output; rejects corrupt, truncated or
    /// foreign buffers with an error (never panics).
    pub fn from_bytes(bytes: &[u8]) -> Result<Slave, ModelError> {
        let body: SlaveBytes = envelope::open(Kind::Slave, 0, bytes)?;
        Slave::restore(body.params.into_owned(), body.inputs, body.record, None)
    }
}

/// What a serialized slave holds beyond its parameters and inputs (serde
/// body; field order is the wire order, a change bumps
/// `envelope::LAYOUT_VERSION`).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SlaveRecord<'a> {
    /// The mesh model the slave was initialized with (the tables).
    pub mesh: Cow<'a, MeshModel>,
    /// Slave time \[s\].
    pub time: f64,
    /// Physics time in ticks since the origin (module doc, "Time grid").
    pub ticks: i64,
    pub state: DynState,
    /// The overload record of the run.
    pub overloads: Overloads,
    /// The operating point of the EHL table (the map itself is rebuilt or
    /// shared on restore, `Slave::restore`).
    pub tracker: Option<MapTracker>,
    /// The calculated parameters of the initialization (zetaMean.. at the
    /// start values, whatever table the state holds now).
    pub calculated: CalculatedParameters,
    /// The rate limit of the excursion lines.
    pub excursion_lines: LineLimit,
}

/// The body of `Slave::to_bytes`.
#[derive(Serialize, Deserialize)]
struct SlaveBytes<'a> {
    params: Cow<'a, ModelParameters>,
    inputs: Inputs,
    record: SlaveRecord<'a>,
}
