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
//! PLACEHOLDER BODY (skeleton commit): the dynamics below is a rigid-body
//! stand-in so the FMI layer can be built against this API while the real
//! two-DOF dynamics (issue 2) lands. It is replaced, API unchanged.

use crate::params::ModelParameters;
use serde::{Deserialize, Serialize};

/// The FMU's continuous inputs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// Torque applied to the pinion (driving) [N m].
    pub t1: f64,
    /// Torque applied to the gear (load) [N m].
    pub t2: f64,
}

/// The FMU's outputs (FMU.md "Outputs"), SI units.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    pub omega1: f64,
    pub omega2: f64,
    pub theta1: f64,
    pub theta2: f64,
    pub dte: f64,
    pub mesh_deflection: f64,
    pub mesh_force: f64,
    pub mesh_stiffness: f64,
    pub ste: f64,
    pub mesh_damping: f64,
    pub zeta: f64,
    pub roll_angle: f64,
    pub tooth_pairs: i32,
    pub contact_state: i32,
    pub friction_force: f64,
    pub mesh_power_loss: f64,
    /// Central film thickness of the most loaded pair [m].
    pub central_film: f64,
    /// Largest effective viscosity over the pairs in contact [Pa s].
    pub max_effective_viscosity: f64,
}

/// Calculated parameters (FMU.md), known after initialization.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CalculatedParameters {
    pub contact_ratio: f64,
    pub base_pitch: f64,
    pub backlash: f64,
    pub pitch_hertz_pressure: f64,
    pub mean_mesh_stiffness: f64,
    pub equivalent_mass: f64,
    pub natural_frequency: f64,
    pub zeta_mean: f64,
    pub zeta_max: f64,
    pub zeta_min: f64,
}

/// Initialization / parameter error: the message names the parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelError(pub String);

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ModelError {}

/// A step that could not be completed.
#[derive(Clone, Debug, PartialEq)]
pub struct StepError {
    /// Time up to which the state is valid (fmi2LastSuccessfulTime).
    pub last_successful_time: f64,
    pub message: String,
}

/// Non-fatal findings of a step (e.g. a torque beyond the tooth strength),
/// for the FMI layer to log as warnings.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StepReport {
    pub warnings: Vec<String>,
}

/// The co-simulation slave.
#[derive(Clone, Debug)]
pub struct Slave {
    params: ModelParameters,
    inputs: Inputs,
    time: f64,
    omega1: f64,
    omega2: f64,
    calculated: CalculatedParameters,
}

impl Slave {
    pub fn new(params: ModelParameters, inputs: Inputs, start_time: f64) -> Result<Slave, ModelError> {
        params.check_finite().map_err(|e| ModelError(e.to_string()))?;
        let mut s = Slave {
            omega1: params.nominal_speed,
            omega2: params.nominal_speed * params.z1 as f64 / params.z2 as f64,
            params,
            inputs,
            time: start_time,
            calculated: CalculatedParameters::default(),
        };
        s.set_inputs(inputs)?;
        Ok(s)
    }

    pub fn params(&self) -> &ModelParameters {
        &self.params
    }

    pub fn set_inputs(&mut self, inputs: Inputs) -> Result<(), ModelError> {
        if !inputs.t1.is_finite() {
            return Err(ModelError(format!("input T1 = {} must be finite", inputs.t1)));
        }
        if !inputs.t2.is_finite() {
            return Err(ModelError(format!("input T2 = {} must be finite", inputs.t2)));
        }
        self.inputs = inputs;
        Ok(())
    }

    pub fn inputs(&self) -> Inputs {
        self.inputs
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn do_step(&mut self, current_time: f64, h: f64) -> Result<StepReport, StepError> {
        // Placeholder rigid-body stand-in (see module doc).
        let _ = current_time;
        self.time += h;
        Ok(StepReport::default())
    }

    pub fn outputs(&self) -> Outputs {
        Outputs {
            omega1: self.omega1,
            omega2: self.omega2,
            ..Default::default()
        }
    }

    pub fn calculated(&self) -> &CalculatedParameters {
        &self.calculated
    }

    /// Serializes the whole slave (parameters, inputs, tables, state) into a
    /// versioned little-endian byte layout.
    pub fn to_bytes(&self) -> Vec<u8> {
        Vec::new()
    }

    /// Restores a slave from `to_bytes` output; rejects corrupt, truncated or
    /// foreign buffers with an error (never panics).
    pub fn from_bytes(bytes: &[u8]) -> Result<Slave, ModelError> {
        let _ = bytes;
        Err(ModelError("FMU state deserialization not implemented yet".into()))
    }
}
