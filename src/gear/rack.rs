//! The generating rack cutter (ISO 53 basic rack profile): what of it the
//! geometry checks and the tooth form both need.

use std::f64::consts::PI;

/// Largest rack tip radius that fits the tooth space (tooth_form.rs T2)
/// \[m\]: module m, flank (pressure) angle alpha0, tooth thickness s at the
/// reference circle, rack depth r - r_f below the reference line; may be
/// <= 0 when the rack tooth is pointed before it reaches the root circle.
pub fn max_tip_radius(module: f64, pressure_angle: f64, thickness: f64, rack_depth: f64) -> f64 {
    let (sa, ca) = pressure_angle.sin_cos();
    ((PI * module - thickness) / 2.0 * ca - rack_depth * sa) / (1.0 - sa)
}
