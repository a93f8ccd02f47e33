//! The pair's dimensions from what a gear engineer specifies: tooth counts,
//! module, pressure angle, profile shifts, the basic rack and the tooth
//! thickness allowances (ISO 21771:2007 / DIN 3960:1987 for external spur
//! gears; the rack is ISO 53:1998's, with its coefficients as parameters).
//!
//! Each of the tip and root diameters, the tooth thicknesses and the centre
//! distance is either given (the parameter `outsideDiameter1`, ... is > 0:
//! an override) or derived here (the parameter is 0).
//!
//! Equations (index i = 1 pinion, 2 gear; m module, alpha the rack's
//! pressure angle, x_i profile shift coefficients, h_aP*, h_fP* the rack's
//! addendum and dedendum coefficients, A_i the tooth thickness allowances;
//! lengths in m, angles in rad):
//!
//! - (B1) reference and base diameters d_i = z_i m, d_bi = d_i cos(alpha);
//!   reference centre distance a_d = m (z1 + z2) / 2
//! - (B2) tooth thickness at the reference circle
//!   s_i = m (pi/2 + 2 x_i tan(alpha)) - A_i (the rack tooth space is
//!   pi m / 2 wide on its datum line; a shift x m widens the gear tooth by
//!   2 x m tan(alpha); the allowance thins it for backlash)
//! - (B3) working pressure angle of the pair without backlash (the
//!   nominal teeth, A_i = 0, in tight mesh):
//!   inv(alpha_w) = inv(alpha) + 2 tan(alpha) (x1 + x2) / (z1 + z2),
//!   inv(a) = tan(a) - a, solved by [`inverse_involute`]
//! - (B4) its centre distance a = a_d cos(alpha) / cos(alpha_w) (the
//!   derived one; a given centre distance is used as given, and the
//!   operating pressure angle follows from it, G2 of `geometry`)
//! - (B5) tip alteration k m = a - a_d - (x1 + x2) m, applied when < 0: the
//!   tip shortening that keeps the bottom clearance of the rack,
//!   c = a - r_a1 - r_f2 = (h_fP* - h_aP*) m, when the shifted pair runs at
//!   a centre distance below a_d + (x1 + x2) m (always so for x1 + x2 > 0);
//!   no tip is lengthened for x1 + x2 < 0 (DIN 3960 sec. 3.6; the KHK
//!   worked example: h_a1 = (1 + y - x2) m with y m = a - a_d)
//! - (B6) tip diameter d_ai = d_i + 2 m (h_aP* + x_i) + 2 k m
//! - (B7) root diameter d_fi = d_i - 2 m (h_fP* - x_i)
//! - (B8) span measurement over k_i teeth (ISO 21771 base tangent length):
//!   W_k = (k - 1) p_b + d_b (s / d + inv(alpha)), p_b = pi m cos(alpha);
//!   k = round(z/pi (tan(alpha_M) - inv(alpha)) - 2 x tan(alpha)/pi + 1/2)
//!   with cos(alpha_M) = d_b / (d + 2 x m), the anvils touching the flank
//!   at the diameter d + 2 x m (mid-height of the tooth)
//!
//! **Backlash with a given centre distance.** When the centre distance is
//! given together with both profile shifts, the shifts are taken as the
//! nominal ones (ISO 21771, DIN 3960: x of the zero-backlash tooth) and the
//! backlash follows from the tooth thicknesses in use at that centre
//! distance by the involute (G7 of `geometry`): j = (2 pi r_w1 / z1 - s_w1 -
//! s_w2) cos(alpha_w). No shift is adjusted to the centre distance: both
//! are the user's data, as in KISSsoft with "centre distance given" and the
//! shifts fixed, and as DIN 3967 composes the backlash from the thickness
//! allowances and the centre distance deviation. A centre distance below
//! the tight-mesh one is refused (negative backlash). With the centre
//! distance derived (B4) the backlash is the allowances' alone:
//! j_n = (A1 + A2) cos(alpha).
//!
//! References: ISO 21771:2007 "Gears - Cylindrical involute gears and gear
//! pairs - Concepts and geometry"; DIN 3960:1987; G. Niemann, H. Winter,
//! "Maschinenelemente" vol. II, 2nd ed., Springer 2003, ch. 21; KHK Gear
//! Technical Reference, "Calculation of gear dimensions" (the profile
//! shifted spur pair 12/24, the worked example tests/gear_basic_rack.rs
//! checks).

use super::GeometryError;

/// Involute function inv(alpha) = tan(alpha) - alpha (G6 of `geometry`;
/// here for B3, and re-exported by `geometry`).
pub fn involute(alpha: f64) -> f64 {
    alpha.tan() - alpha
}

/// Largest tip radius of the generating rack cutter that fits the tooth
/// space (tooth_form.rs T2) \[m\]: module m, flank (pressure) angle alpha0,
/// tooth thickness s at the reference circle, rack depth r - r_f below the
/// reference line; may be <= 0 when the rack tooth is pointed before it
/// reaches the root circle.
pub fn max_tip_radius(module: f64, pressure_angle: f64, thickness: f64, rack_depth: f64) -> f64 {
    let (sa, ca) = pressure_angle.sin_cos();
    ((std::f64::consts::PI * module - thickness) / 2.0 * ca - rack_depth * sa) / (1.0 - sa)
}
use crate::model::params::ModelParameters;
use std::f64::consts::PI;

/// Newton iterations of [`inverse_involute`]: from the upper estimate it
/// converges monotonically (inv is convex on [0, pi/2)), quadratically,
/// in 4-6 iterations to 1e-16 for pressure angles of 5-60 deg; 60 is a
/// bound that is never reached.
const INVERSE_INVOLUTE_ITERATIONS: usize = 60;

/// The angle phi in [0, pi/2) with inv(phi) = tan(phi) - phi = `value`
/// (value >= 0) \[rad\]. Newton's method from the smaller of two upper
/// bounds, (3 value)^(1/3) (inv(phi) >= phi^3/3) and atan(value + pi/2)
/// (inv(phi) = value + pi/2 - phi > value there), so the iterates fall
/// monotonically onto the root. `None` for a negative or non-finite value.
pub fn inverse_involute(value: f64) -> Option<f64> {
    if !(value.is_finite() && value >= 0.0) {
        return None;
    }
    if value == 0.0 {
        return Some(0.0);
    }
    let mut phi = (3.0 * value).cbrt().min((value + PI / 2.0).atan());
    for _ in 0..INVERSE_INVOLUTE_ITERATIONS {
        let t = phi.tan();
        let step = (t - phi - value) / (t * t);
        phi -= step;
        if step.abs() <= 1e-16 * phi {
            break;
        }
    }
    Some(phi)
}

/// Where a dimension in use comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    /// The parameter was set (> 0): used as given.
    Given,
    /// The parameter is 0: derived from the basic rack (B2-B7).
    Derived,
}

impl Source {
    fn of(value: f64) -> Source {
        if value == 0.0 {
            Source::Derived
        } else {
            Source::Given
        }
    }
}

/// One gear's dimensions in use (SI).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GearDimensions {
    pub teeth: i32,
    /// Profile shift coefficient x [-] as given.
    pub profile_shift: f64,
    /// Reference diameter d = z m \[m\] (B1).
    pub reference_diameter: f64,
    /// Base diameter d_b \[m\] (B1).
    pub base_diameter: f64,
    /// Tip diameter d_a \[m\] (B6, or given).
    pub tip_diameter: f64,
    pub tip: Source,
    /// Root diameter d_f \[m\] (B7, or given).
    pub root_diameter: f64,
    pub root: Source,
    /// Circular tooth thickness at the reference circle s \[m\] (B2, or given).
    pub tooth_thickness: f64,
    pub thickness: Source,
    /// Tooth thickness allowance A in use \[m\] (enters s only when derived).
    pub allowance: f64,
}

/// The pair's dimensions in use (SI).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairDimensions {
    pub gears: [GearDimensions; 2],
    pub module: f64,
    pub pressure_angle: f64,
    /// Basic rack h_aP*, h_fP* [-].
    pub addendum_coefficient: f64,
    pub dedendum_coefficient: f64,
    /// Reference centre distance a_d \[m\] (B1).
    pub reference_center_distance: f64,
    /// Working pressure angle of the nominal teeth in tight mesh (B3) \[rad\].
    pub tight_mesh_pressure_angle: f64,
    /// Centre distance in use \[m\] (B4, or given).
    pub center_distance: f64,
    pub center: Source,
    /// Tip alteration k m \[m\] (B5): <= 0, applied to derived tips only.
    pub tip_alteration: f64,
}

fn invalid(field: &'static str, value: f64, reason: String) -> GeometryError {
    GeometryError {
        field,
        value,
        reason,
    }
}

/// FMU names of gear 1 and 2's basic-rack inputs.
const SHIFT: [&str; 2] = ["profileShift1", "profileShift2"];
const ALLOWANCE: [&str; 2] = ["toothThicknessAllowance1", "toothThicknessAllowance2"];

/// The dimensions in use for the parameters `p` (B1-B7). Checks only what
/// the derivation itself needs (a module, pressure angle and tooth counts
/// that make sense, a working pressure angle that exists); whether the pair
/// can mesh is `GearPair::new`'s to check.
pub fn pair_dimensions(p: &ModelParameters) -> Result<PairDimensions, GeometryError> {
    let m = p.module;
    let alpha = p.pressure_angle;
    let (z1, z2) = (f64::from(p.z1), f64::from(p.z2));
    let shifts = [p.profile_shift1, p.profile_shift2];
    for (name, x) in SHIFT.iter().zip(shifts) {
        if !x.is_finite() {
            return Err(invalid(name, x, "must be a finite number".into()));
        }
    }
    let (ha, hf) = (p.addendum_coefficient, p.dedendum_coefficient);
    for (name, h) in [("addendumCoefficient", ha), ("dedendumCoefficient", hf)] {
        if !(h.is_finite() && h > 0.0) {
            return Err(invalid(name, h, "must be a positive number".into()));
        }
    }
    let (a1, a2) = p.tooth_thickness_allowances();
    for (name, a) in ALLOWANCE.iter().zip([a1, a2]) {
        if !a.is_finite() {
            return Err(invalid(name, a, "must be a finite number".into()));
        }
    }
    let reference_center_distance = m * (z1 + z2) / 2.0;
    let sum = shifts[0] + shifts[1];
    // (B3); for x1 + x2 = 0 exactly alpha_w = alpha (no round-off of the
    // Newton iteration: the unshifted pair runs at a_d to the last bit).
    let tight_mesh_pressure_angle = if sum == 0.0 {
        alpha
    } else {
        let target = involute(alpha) + 2.0 * alpha.tan() * sum / (z1 + z2);
        match inverse_involute(target) {
            Some(phi) if phi > 0.0 && phi < PI / 2.0 => phi,
            _ => {
                return Err(invalid(
                    "profileShift2",
                    shifts[1],
                    format!(
                        "the profile shifts x1 + x2 = {sum} give no working pressure angle: \
                         inv(alpha_w) = inv(alpha) + 2 tan(alpha) (x1 + x2)/(z1 + z2) = {target} \
                         must be positive; raise profileShift1 or profileShift2"
                    ),
                ));
            }
        }
    };
    let center = Source::of(p.center_distance);
    let center_distance = match center {
        Source::Given => p.center_distance,
        // (B4)
        Source::Derived => {
            reference_center_distance * alpha.cos() / tight_mesh_pressure_angle.cos()
        }
    };
    // (B5), at the centre distance in use; a given one below the tight-mesh
    // centre distance cannot be run at (`GearPair::new` refuses it by its
    // backlash), so the shortening is not taken beyond the tight mesh's.
    let tight_mesh_center_distance =
        reference_center_distance * alpha.cos() / tight_mesh_pressure_angle.cos();
    let tip_alteration =
        (center_distance.max(tight_mesh_center_distance) - reference_center_distance - sum * m)
            .min(0.0);
    let gear = |i: usize| {
        let (z, x, allowance) = [(p.z1, shifts[0], a1), (p.z2, shifts[1], a2)][i];
        let d = f64::from(z) * m;
        let given = [
            [p.outside_diameter1, p.root_diameter1, p.tooth_thickness1],
            [p.outside_diameter2, p.root_diameter2, p.tooth_thickness2],
        ][i];
        let (tip, root, thickness) = (
            Source::of(given[0]),
            Source::of(given[1]),
            Source::of(given[2]),
        );
        // Radii first, as the geometry uses them: r + h is exact where
        // d + 2h would round differently from the given diameters.
        let r = d / 2.0;
        GearDimensions {
            teeth: z,
            profile_shift: x,
            reference_diameter: d,
            base_diameter: d * alpha.cos(),
            // (B6)
            tip_diameter: match tip {
                Source::Given => given[0],
                Source::Derived => 2.0 * (r + m * (ha + x) + tip_alteration),
            },
            tip,
            // (B7)
            root_diameter: match root {
                Source::Given => given[1],
                Source::Derived => 2.0 * (r - m * (hf - x)),
            },
            root,
            // (B2)
            tooth_thickness: match thickness {
                Source::Given => given[2],
                Source::Derived => m * (PI / 2.0 + 2.0 * x * alpha.tan()) - allowance,
            },
            thickness,
            allowance,
        }
    };
    Ok(PairDimensions {
        gears: [gear(0), gear(1)],
        module: m,
        pressure_angle: alpha,
        addendum_coefficient: ha,
        dedendum_coefficient: hf,
        reference_center_distance,
        tight_mesh_pressure_angle,
        center_distance,
        center,
        tip_alteration,
    })
}

impl PairDimensions {
    /// True when every dimension is derived and the rack is the default
    /// one: the pair the user gave by z, m, alpha, x alone.
    pub fn all_derived(&self) -> bool {
        self.center == Source::Derived
            && self.gears.iter().all(|g| {
                g.tip == Source::Derived
                    && g.root == Source::Derived
                    && g.thickness == Source::Derived
            })
    }
}

/// Span measurement of one gear (B8): the number of teeth k spanned and the
/// base tangent length W_k \[m\], for the tooth thickness `s` in use at the
/// reference circle.
pub fn span_measurement(
    z: i32,
    module: f64,
    pressure_angle: f64,
    profile_shift: f64,
    s: f64,
) -> (u32, f64) {
    let (zf, m, alpha, x) = (f64::from(z), module, pressure_angle, profile_shift);
    let d = zf * m;
    let db = d * alpha.cos();
    let alpha_m = (db / (d + 2.0 * x * m)).clamp(-1.0, 1.0).acos();
    let k_exact = zf / PI * (alpha_m.tan() - involute(alpha)) - 2.0 * x * alpha.tan() / PI + 0.5;
    let k = k_exact.round().max(1.0);
    let base_pitch = PI * m * alpha.cos();
    let base_thickness = db * (s / d + involute(alpha));
    (k as u32, (k - 1.0) * base_pitch + base_thickness)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// inverse_involute inverts inv(phi) = tan(phi) - phi to round-off over
    /// 1-80 deg (the identity is its own oracle).
    #[test]
    fn inverse_involute_inverts_the_involute() {
        for deg in 1..=80 {
            let phi = f64::from(deg).to_radians();
            let back = inverse_involute(involute(phi)).unwrap();
            assert!((back - phi).abs() < 1e-14, "{deg} deg: {back} vs {phi}");
        }
        assert_eq!(inverse_involute(0.0), Some(0.0));
        assert_eq!(inverse_involute(-1e-3), None);
        assert_eq!(inverse_involute(f64::NAN), None);
    }

    /// The example pair's derived dimensions equal its former explicit
    /// ones to the last bit: 156, 140, 4.64 and 150 mm (docs/model.md sec. 7).
    #[test]
    fn example_pair_is_derived_bit_for_bit() {
        let d = pair_dimensions(&ModelParameters::default()).unwrap();
        for g in d.gears {
            assert_eq!(g.tip_diameter, 156.0e-3);
            assert_eq!(g.root_diameter / 2.0, 70.0e-3);
            assert_eq!(g.root_diameter, 140.0e-3);
            assert_eq!(g.tooth_thickness, 4.64e-3);
        }
        assert_eq!(d.center_distance, 150.0e-3);
        assert_eq!(d.tip_alteration, 0.0);
        assert!(d.all_derived());
    }
}
