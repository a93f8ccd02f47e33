//! Numerical building blocks with no physics in them: quadrature rules,
//! the bucket-indexed periodic table and the Greenwood-Tripp integrals.
//!
//! The bottom layer: imports nothing from the crate.

pub mod greenwood_tripp;
pub mod periodic;
pub mod quadrature;
