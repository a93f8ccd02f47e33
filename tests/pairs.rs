//! Gear pairs of the tests beyond the example (included with `#[path]`).

use gearpair::model::params::{MapParameters, ModelParameters};

/// A 23/47 pair of module 4: standard proportions (addendum 1 m, dedendum
/// 1.25 m), centre distance m (z1 + z2)/2 = 140 mm, circular tooth
/// thickness pi m/2 - 0.1 mm (backlash), 40 and 60 mm bores, the example's
/// face width, material and lubricant; the map range `map`.
pub fn pair_23_47(map: MapParameters) -> ModelParameters {
    let m = 4.0e-3;
    let (z1, z2) = (23, 47);
    let (d1, d2) = (m * f64::from(z1), m * f64::from(z2));
    ModelParameters {
        z1,
        z2,
        module: m,
        center_distance: 0.5 * (d1 + d2),
        outside_diameter1: d1 + 2.0 * m,
        outside_diameter2: d2 + 2.0 * m,
        root_diameter1: d1 - 2.5 * m,
        root_diameter2: d2 - 2.5 * m,
        tooth_thickness1: std::f64::consts::PI * m / 2.0 - 0.1e-3,
        tooth_thickness2: std::f64::consts::PI * m / 2.0 - 0.1e-3,
        bore_diameter1: 0.040,
        bore_diameter2: 0.060,
        map,
        ..ModelParameters::default()
    }
}
