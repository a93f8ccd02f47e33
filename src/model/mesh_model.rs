//! The mesh model built at initialization: the mesh-cycle table plus the
//! scalar gear data the dynamics and the calculated parameters need.
//!
//! It is built by `crate::mesh::pipeline::initialize` (geometry, load table, EHL
//! fill) and read by the dynamics.

use super::mesh_table::MeshTable;

/// Everything known about the mesh after initialization (SI units).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MeshModel {
    /// k, e, e_hat, pair loads and radii, D_n and tractions over one mesh
    /// period: the drive flanks, the film of the pinion-driven contact
    /// history (forward rotation; docs/damping.md, "Four quadrants").
    pub table: MeshTable,
    /// The drive flanks with the film of the gear-driven contact history
    /// (the same knots and quasi-static fields as `table`): reverse
    /// rotation on the drive flanks, forward rotation on the back flanks.
    /// `None`: no film (the constant-zeta model) or a table built by hand;
    /// `table`'s film is used for both directions.
    #[serde(default)]
    pub reverse_table: Option<MeshTable>,
    /// c_B of `gear::flanks` (F1) \[m\]: the back flanks at mesh phase x are
    /// in the drive flanks' configuration at phase c_B - x. `None`: the
    /// back flanks are taken at the drive flanks' phase (the classical
    /// one-table backlash model, for tables built by hand).
    #[serde(default)]
    pub back_flank_phase: Option<f64>,
    /// Base radii r1, r2 \[m\].
    pub base_radius1: f64,
    pub base_radius2: f64,
    /// Operating pressure angle phi \[rad\].
    pub operating_pressure_angle: f64,
    /// Base pitch p_b \[m\] (= table period).
    pub base_pitch: f64,
    pub contact_ratio: f64,
    /// Backlash along the LOA, 2b \[m\].
    pub backlash: f64,
    /// Distance T1T2 along the LOA \[m\].
    pub line_of_action_length: f64,
    /// Start of active profile s_A from T1 \[m\].
    pub sap_position: f64,
    /// Pitch-point Hertz pressure, single pair at the nominal torque \[Pa\].
    pub pitch_hertz_pressure: f64,
    /// Mean mesh stiffness k_m over a cycle \[N/m\].
    pub mean_stiffness: f64,
    /// m_e = J1 J2 / (J1 r2^2 + J2 r1^2) \[kg\] (LK2011 eq. 12a).
    pub equivalent_mass: f64,
}
