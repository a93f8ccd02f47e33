//! The mesh model built at initialization: the mesh-cycle table plus the
//! scalar gear data the dynamics and the calculated parameters need.
//!
//! `build` is the glue between the load distribution (`gear`, MODEL.md
//! sec. 5), the EHL damping (`damping`, MODEL.md sec. 2) and the dynamics.

use crate::cosim::ModelError;
use crate::mesh_table::MeshTable;
use crate::params::ModelParameters;

/// Everything known about the mesh after initialization (SI units).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MeshModel {
    /// k, e, e_hat, pair loads and radii, D_n and tractions over one mesh period.
    pub table: MeshTable,
    /// Base radii r1, r2 [m].
    pub base_radius1: f64,
    pub base_radius2: f64,
    /// Operating pressure angle phi [rad].
    pub operating_pressure_angle: f64,
    /// Base pitch p_b [m] (= table period).
    pub base_pitch: f64,
    pub contact_ratio: f64,
    /// Backlash along the LOA, 2b [m].
    pub backlash: f64,
    /// Distance T1T2 along the LOA [m].
    pub line_of_action_length: f64,
    /// Start of active profile s_A from T1 [m].
    pub sap_position: f64,
    /// Pitch-point Hertz pressure, single pair at the nominal torque [Pa].
    pub pitch_hertz_pressure: f64,
    /// Mean mesh stiffness k_m over a cycle [N/m].
    pub mean_stiffness: f64,
    /// m_e = J1 J2 / (J1 r2^2 + J2 r1^2) [kg] (LK2011 eq. 12a).
    pub equivalent_mass: f64,
}

/// Builds the mesh model of `params`: the load-distribution table of
/// `gear::mesh_model_from_gear` (MODEL.md secs. 4-5) and, for the EHL
/// damping models, the D_n / traction fields from one transient tooth pass
/// (`damping::build_mesh_model`, MODEL.md secs. 2, 6).
pub fn build(params: &ModelParameters) -> Result<MeshModel, ModelError> {
    crate::damping::build_mesh_model(params).map(|(model, _pass)| model)
}
