//! Involute geometry, kinematics along the line of action, tooth-pair
//! stiffness and the quasi-static load distribution (docs/model.md secs. 4-5).
//!
//! - `basic_rack`: the involute function, the rack cutter's largest tip radius, the dimensions in use from z, m, alpha, the profile shifts,
//!   the basic rack and the allowances (ISO 21771; B1-B8)
//! - `geometry`: involute pair along the LOA, contact points, backlash, checks (G1-G8)
//! - `flanks`: the back flanks' mesh phase and the pair seen from the gear (F1-F2)
//! - `kinematics`: radii of curvature, surface / sliding speeds, SRR, Hertz (K1-K5)
//! - `tooth_form`: the rack-generated tooth, trochoid fillet and form circle (T1-T5)
//! - `pem`: the refined PEM on that tooth (the FMU default): beam, Sainsot
//!   body, web torsion, Weber contact, cross-compliance of the loaded teeth (R1-R6)
//! - `stiffness`: the simple potential energy method with the Sainsot fillet
//!   term and Yang-Sun Hertz (P1-P7), ISO 6336-1 method B (I1-I4), and the
//!   compliance table of every model
//! - `modifications`: tip / root relief, pitch errors -> pair separations (M1-M4)
//! - `load_distribution`: compatibility (coupled, load-dependent: L6), e(t),
//!   e_hat(t), k(t), the mesh table (L1-L6)
//!
//! `mesh_model` assembles a complete `MeshModel` (damping fields zero) for a
//! built pair; the initialization pipeline (`crate::mesh::pipeline`) calls it.

pub mod basic_rack;
pub mod flanks;
pub mod geometry;
pub mod kinematics;
pub mod load_distribution;
pub mod modifications;
pub mod pem;
pub mod stiffness;
pub mod tooth_form;

pub use geometry::{Gear, GearPair, GeometryNotes, involute};
pub use kinematics::{HertzLineContact, contact_modulus, hertz_line_contact};
pub use load_distribution::{
    IterationRecord, LoadSharing, MeshSummary, build_mesh_table, build_mesh_table_with,
    mean_mesh_stiffness, share_load, share_load_coupled, share_load_table, summarize,
};
pub use modifications::ProfileModifications;
pub use pem::{GeneratedToothPem, PairTerms, ToothTerms};
pub use stiffness::{
    ComplianceTable, IsoStiffness, PairCompliance, PlaneState, PotentialEnergyModel,
    ToothCompliance, iso6336,
};

pub use crate::model::error::GeometryError;
use crate::model::mesh_model::MeshModel;
use crate::model::params::ModelParameters;

/// Equivalent mass along the LOA, m_e = J1 J2 / (J1 r2^2 + J2 r1^2) \[kg\]
/// (LK2011 eq. 12a); J \[kg m^2\], r base radii \[m\].
pub fn equivalent_mass(j1: f64, j2: f64, r1: f64, r2: f64) -> f64 {
    j1 * j2 / (j1 * r2 * r2 + j2 * r1 * r1)
}

/// Builds the complete mesh model from the parameters: geometry
/// (`GearPair::new`), then `mesh_model` of that pair.
pub fn mesh_model_from_gear(params: &ModelParameters) -> Result<MeshModel, GeometryError> {
    mesh_model(&GearPair::new(params)?, params)
}

/// The mesh model of a built pair `gears` (of `params`): the
/// load-distribution table at abs(`params.nominal_torque`) with
/// `params.mesh_samples` samples (for T1 < 0 the back flanks carry the
/// load: their table is this one at the phase of `flanks` F1,
/// `back_flank_phase`), k_m (L5), m_e (LK2011 eq. 12a) and the
/// pitch-point Hertz pressure of a single pair carrying W = |T1| / r_b1
/// (K5). The damping fields of the table stay zero (no `reverse_table`).
pub fn mesh_model(gears: &GearPair, params: &ModelParameters) -> Result<MeshModel, GeometryError> {
    let (j1, j2) = params.inertias();
    for (name, j) in [("J1", j1), ("J2", j2)] {
        if !(j.is_finite() && j > 0.0) {
            return Err(GeometryError {
                field: name,
                value: j,
                reason: "an inertia must be positive (0 = derived from the geometry)".into(),
            });
        }
    }
    let table = build_mesh_table(
        gears,
        params,
        params.nominal_torque.abs(),
        params.mesh_samples,
    )?;
    let mean_stiffness = mean_mesh_stiffness(&table);
    let pitch = gears.hertz(
        gears.pitch_point,
        gears.normal_load(params.nominal_torque.abs()),
    );
    Ok(MeshModel {
        table,
        reverse_table: None,
        back_flank_phase: Some(gears.back_flank_phase()),
        base_radius1: gears.pinion.base_radius,
        base_radius2: gears.gear.base_radius,
        operating_pressure_angle: gears.operating_pressure_angle,
        base_pitch: gears.base_pitch,
        contact_ratio: gears.contact_ratio,
        backlash: gears.backlash,
        line_of_action_length: gears.line_of_action_length,
        sap_position: gears.sap,
        pitch_hertz_pressure: pitch.max_pressure,
        mean_stiffness,
        equivalent_mass: equivalent_mass(j1, j2, gears.pinion.base_radius, gears.gear.base_radius),
    })
}
