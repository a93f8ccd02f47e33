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

/// Involute function inv(a) = tan(a) - a [rad] (standard involute geometry).
fn involute(angle: f64) -> f64 {
    angle.tan() - angle
}

fn param_error(field: &str, value: f64, allowed: &str) -> ModelError {
    ModelError(format!(
        "parameter {field} = {value} is out of range: {allowed}"
    ))
}

// INTERIM until gear::mesh_model_from_gear is merged.
//
// Builds the mesh model from the standard involute formulas of MODEL.md
// sec. 4 and a piecewise-constant ISO 6336-1 method B stiffness
// (VALIDATION.md sec. 2, shared/notes/gear-stiffness.md sec. 3):
//
//   r_b = (z m / 2) cos(phi0),  phi = acos((r_b1 + r_b2)/a),  T1T2 = a sin(phi),
//   p_b = pi m cos(phi0),  s_E = sqrt(r_a1^2 - r_b1^2),
//   s_A = T1T2 - sqrt(r_a2^2 - r_b2^2),  eps = (s_E - s_A)/p_b;
//   backlash along the LOA (operating pitch circles d_w = 2 a z/(z1 + z2)):
//   s_w = d_w (s/d + inv phi0 - inv phi),  2b = (pi d_w1/z1 - s_w1 - s_w2) cos(phi);
//   single-pair stiffness c' = c'_th C_M C_R C_B [N/(mm um)], c'_th = 1/q',
//   q' = C1 + C2/z1 + C3/z2 (no profile shift, spur), C_M = 0.8, C_R = 1,
//   C_B = [1 + 0.5 (1.2 - h_f/m)][1 - 0.02 (20 deg - phi0)], h_f the actual
//   dedendum (d - d_f)/2 (mean of both gears); k = n c' b with n pairs in
//   contact; ste e = 0; the load W = T1/r_b1 shared equally by the n pairs;
//   radii R1 = s, R2 = T1T2 - s. D_n and the tractions stay 0.
/// INTERIM mesh model (standard involute geometry + ISO 6336-1 method B
/// piecewise-constant stiffness); replaced by `gear::mesh_model_from_gear`.
pub fn build(params: &ModelParameters) -> Result<MeshModel, ModelError> {
    use crate::mesh_table::{MAX_PAIRS, MeshPoint, PairPoint};
    use std::f64::consts::PI;
    /// ISO 6336-1 method B coefficients C1, C2, C3 of q' [mm um/N].
    const ISO_C1: f64 = 0.04723;
    const ISO_C2: f64 = 0.15551;
    const ISO_C3: f64 = 0.25791;
    /// ISO 6336-1 C_M = 0.8 (theoretical to real stiffness), C_R = 1 (solid disks).
    const ISO_CM: f64 = 0.8;
    /// N/(mm um) per N/m^2.
    const N_PER_MM_UM: f64 = 1.0e9;
    /// Reference basic-rack dedendum ratio 1.2 and pressure angle 20 deg of the C_B formula.
    const CB_DEDENDUM_REF: f64 = 1.2;
    const CB_ANGLE_REF_DEG: f64 = 20.0;
    const CB_DEDENDUM_SLOPE: f64 = 0.5;
    const CB_ANGLE_SLOPE: f64 = 0.02;

    params
        .check_finite()
        .map_err(|e| ModelError(e.to_string()))?;
    let p = params;
    for (field, z) in [("z1", p.z1), ("z2", p.z2)] {
        if z < 5 {
            return Err(param_error(field, z as f64, "an integer >= 5"));
        }
    }
    let positive = [
        ("module", p.module),
        ("faceWidth", p.face_width),
        ("centerDistance", p.center_distance),
        ("youngsModulus", p.youngs_modulus),
        ("J1", p.j1),
        ("J2", p.j2),
        ("toothThickness1", p.tooth_thickness1),
        ("toothThickness2", p.tooth_thickness2),
    ];
    for (field, v) in positive {
        if !(v > 0.0) {
            return Err(param_error(field, v, "> 0"));
        }
    }
    if !(p.pressure_angle > 0.0 && p.pressure_angle < PI / 2.0) {
        return Err(param_error(
            "pressureAngle",
            p.pressure_angle,
            "0 < angle < pi/2 rad",
        ));
    }
    if !(p.poisson_ratio > -1.0 && p.poisson_ratio < 0.5) {
        return Err(param_error(
            "poissonRatio",
            p.poisson_ratio,
            "-1 < nu < 0.5",
        ));
    }
    let (z1, z2) = (p.z1 as f64, p.z2 as f64);
    let r1 = z1 * p.module / 2.0 * p.pressure_angle.cos();
    let r2 = z2 * p.module / 2.0 * p.pressure_angle.cos();
    let cos_phi = (r1 + r2) / p.center_distance;
    if !(cos_phi < 1.0) {
        return Err(param_error(
            "centerDistance",
            p.center_distance,
            &format!("> r_b1 + r_b2 = {} m", r1 + r2),
        ));
    }
    let phi = cos_phi.acos();
    let t1t2 = p.center_distance * phi.sin();
    let base_pitch = PI * p.module * p.pressure_angle.cos();
    let (ra1, ra2) = (p.outside_diameter1 / 2.0, p.outside_diameter2 / 2.0);
    if !(ra1 > r1) {
        return Err(param_error(
            "outsideDiameter1",
            p.outside_diameter1,
            "> base diameter",
        ));
    }
    if !(ra2 > r2) {
        return Err(param_error(
            "outsideDiameter2",
            p.outside_diameter2,
            "> base diameter",
        ));
    }
    let s_e = (ra1 * ra1 - r1 * r1).sqrt();
    let s_a = t1t2 - (ra2 * ra2 - r2 * r2).sqrt();
    if !(s_a > 0.0) {
        return Err(param_error(
            "outsideDiameter2",
            p.outside_diameter2,
            "small enough that the gear tip stays outside T1 (no interference)",
        ));
    }
    if !(s_e < t1t2) {
        return Err(param_error(
            "outsideDiameter1",
            p.outside_diameter1,
            "small enough that the pinion tip stays outside T2 (no interference)",
        ));
    }
    let contact_ratio = (s_e - s_a) / base_pitch;
    if !(contact_ratio >= 1.0 && contact_ratio < MAX_PAIRS as f64) {
        return Err(ModelError(format!(
            "contact ratio {contact_ratio} out of range [1, {MAX_PAIRS}): check outsideDiameter1/2, centerDistance, module"
        )));
    }
    // Backlash along the LOA from the tooth thicknesses at the operating pitch circles.
    let d1 = z1 * p.module;
    let d2 = z2 * p.module;
    let dw1 = 2.0 * p.center_distance * z1 / (z1 + z2);
    let dw2 = 2.0 * p.center_distance * z2 / (z1 + z2);
    let inv0 = involute(p.pressure_angle);
    let invw = involute(phi);
    let sw1 = dw1 * (p.tooth_thickness1 / d1 + inv0 - invw);
    let sw2 = dw2 * (p.tooth_thickness2 / d2 + inv0 - invw);
    let backlash = (PI * dw1 / z1 - sw1 - sw2) * phi.cos();
    if !(backlash >= 0.0) {
        return Err(param_error(
            "toothThickness1",
            p.tooth_thickness1,
            &format!("small enough for a non-negative backlash (2b = {backlash} m)"),
        ));
    }
    // ISO 6336-1 method B single-pair stiffness.
    let q = ISO_C1 + ISO_C2 / z1 + ISO_C3 / z2;
    let dedendum_ratio =
        ((d1 - p.root_diameter1) / 2.0 + (d2 - p.root_diameter2) / 2.0) / 2.0 / p.module;
    let c_b = (1.0 + CB_DEDENDUM_SLOPE * (CB_DEDENDUM_REF - dedendum_ratio))
        * (1.0 - CB_ANGLE_SLOPE * (CB_ANGLE_REF_DEG - p.pressure_angle.to_degrees()));
    let c_single = (1.0 / q) * ISO_CM * c_b * N_PER_MM_UM; // [N/m^2]
    if !(c_single > 0.0) {
        return Err(param_error(
            "rootDiameter1",
            p.root_diameter1,
            "a dedendum giving C_B > 0",
        ));
    }
    let k_pair = c_single * p.face_width;
    let total_load = p.nominal_torque / r1;
    // Knots: pair slot j leaves at phase (eps - j) p_b (MODEL.md sec. 4 / mesh_table docs).
    let point_at = |phase: f64, pairs_in_contact: usize| -> MeshPoint {
        let mut pt = MeshPoint::default();
        let n = pairs_in_contact.max(1) as f64;
        pt.stiffness = n * k_pair;
        pt.loaded_ste = total_load / pt.stiffness;
        for (j, pair) in pt.pairs.iter_mut().enumerate() {
            let s = s_a + phase + j as f64 * base_pitch;
            *pair = PairPoint {
                in_contact: j < pairs_in_contact,
                position: s,
                load: if j < pairs_in_contact {
                    total_load / n
                } else {
                    0.0
                },
                radius1: s,
                radius2: t1t2 - s,
                ..Default::default()
            };
        }
        pt
    };
    let pairs_at = |phase: f64| -> usize {
        (0..MAX_PAIRS)
            .filter(|&j| phase + j as f64 * base_pitch <= s_e - s_a)
            .count()
    };
    let mut breaks: Vec<f64> = (1..MAX_PAIRS)
        .map(|j| (contact_ratio - j as f64) * base_pitch)
        .filter(|&ph| ph > 0.0 && ph < base_pitch)
        .collect();
    breaks.sort_by(f64::total_cmp);
    let mut knots = Vec::new();
    let mut start = 0.0;
    for &b in breaks.iter().chain(std::iter::once(&base_pitch)) {
        let n = pairs_at((start + b) / 2.0);
        knots.push((start, point_at(start, n)));
        knots.push((b, point_at(b, n)));
        start = b;
    }
    let table = MeshTable::new(base_pitch, knots).map_err(|e| ModelError(e.to_string()))?;
    // k_m: phase average of the piecewise-linear k (exact trapezoid per interval).
    let mean_stiffness = mean_over_period(&table, |pt| pt.stiffness);
    let equivalent_mass = p.j1 * p.j2 / (p.j1 * r2 * r2 + p.j2 * r1 * r1);
    // Pitch Hertz pressure, single pair at the nominal torque (notes sec. 1):
    // p0 = sqrt(w E*/(pi R)), 1/E* = 2 (1 - nu^2)/E, R = R1 R2/(R1 + R2) at s_P.
    let e_star = p.youngs_modulus / (2.0 * (1.0 - p.poisson_ratio * p.poisson_ratio));
    let (rp1, rp2) = (r1 * phi.tan(), r2 * phi.tan());
    let reduced_radius = rp1 * rp2 / (rp1 + rp2);
    let w = total_load.abs() / p.face_width;
    let pitch_hertz_pressure = (w * e_star / (PI * reduced_radius)).sqrt();
    Ok(MeshModel {
        table,
        base_radius1: r1,
        base_radius2: r2,
        operating_pressure_angle: phi,
        base_pitch,
        contact_ratio,
        backlash,
        line_of_action_length: t1t2,
        sap_position: s_a,
        pitch_hertz_pressure,
        mean_stiffness,
        equivalent_mass,
    })
}

/// Phase average (1/p_b) int_0^p_b f ds of a quantity of the piecewise-linear
/// table: exact trapezoid rule on each knot interval (jumps have zero width).
pub fn mean_over_period(
    table: &MeshTable,
    f: impl Fn(&crate::mesh_table::MeshPoint) -> f64,
) -> f64 {
    let knots: Vec<_> = table.knots().collect();
    let mut sum = 0.0;
    for w in knots.windows(2) {
        sum += (w[1].0 - w[0].0) * (f(w[0].1) + f(w[1].1)) / 2.0;
    }
    sum / table.period()
}
