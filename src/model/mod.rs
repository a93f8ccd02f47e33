//! The shared bottom types: parameters, inputs and outputs, the mesh-cycle
//! table and the mesh model, the error type.
//!
//! Layer 1: imports nothing from the crate but `numerics`; every other module
//! builds on these.

pub mod atf;
pub mod envelope;
pub mod error;
pub mod io;
pub mod mesh_model;
pub mod mesh_table;
pub mod param_spec;
pub mod params;
pub mod range;
pub mod table_data;
