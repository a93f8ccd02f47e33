//! Involute geometry of an external spur pair along the line of action (LOA)
//! and the checks that a pair can actually mesh (docs/model.md sec. 4).
//!
//! Equations (s = distance along the LOA from T1, the pinion's base-circle
//! tangency; index 1 = pinion, 2 = gear; all lengths in m, angles in rad):
//!
//! - (G1) reference and base radii: r = z m / 2, r_b = r cos(alpha0)
//! - (G2) operating pressure angle: phi = acos((r_b1 + r_b2) / a)
//! - (G3) T1T2 = a sin(phi); base pitch p_b = pi m cos(alpha0)
//! - (G4) pinion tip s_E = sqrt(r_a1^2 - r_b1^2); SAP s_A = T1T2 - sqrt(r_a2^2 - r_b2^2)
//! - (G5) contact ratio eps = (s_E - s_A) / p_b; LPSTC s_B = s_E - p_b;
//!   HPSTC s_D = s_A + p_b; pitch point s_P = r_b1 tan(phi)
//! - (G6) involute function inv(alpha) = tan(alpha) - alpha; half tooth
//!   angle at the base circle theta_b = s0 / (2 r) + inv(alpha0) (s0 the
//!   circular tooth thickness at the reference circle); tooth thickness at
//!   radius r_y: s_y = 2 r_y (theta_b - inv(acos(r_b / r_y)))
//! - (G7) backlash along the LOA (normal backlash), from the operating pitch
//!   circles r_w = r_b / cos(phi): j_t = 2 pi r_w1 / z1 - s_w1 - s_w2,
//!   2b = j_n = j_t cos(phi)
//! - (G8) form circle of a rack-generated tooth: the generating rack's
//!   straight flank ends rho (1 - sin alpha0) above the rack tip line, i.e. at
//!   h_F = r - r_f - rho (1 - sin alpha0) below the reference line, which
//!   generates the involute down to the roll length
//!   s_F = r sin(alpha0) - h_F / sin(alpha0); s_F < 0 means undercut.
//!   rho is the tool tip radius (`toolTipRadius1/2`; 0 = the ISO 53 profile
//!   A value 0.38 m, or the full round rho_max of tooth_form.rs T2 where
//!   0.38 m does not fit the tooth space).
//!
//! References: standard involute geometry (e.g. Litvin and Fuentes, "Gear
//! Geometry and Applied Theory", 2nd ed., Cambridge 2004, ch. 10; ISO 21771);
//! the numbers of the example pair are docs/validation.md sec. 1.

use super::GeometryError;
use crate::model::params::ModelParameters;
use std::f64::consts::PI;

/// Fewest teeth accepted. Involute spur pinions below about 5 teeth cannot be
/// generated with a working (non-pointed, contact ratio >= 1) profile even
/// with large profile shift; the precise limits are checked geometrically
/// below (undercut, pointed tip, contact ratio), this only rejects the
/// degenerate counts first.
pub const MIN_TEETH: i32 = 5;

/// Default tip radius of the generating rack, as a fraction of the module:
/// rho_fP* = 0.38, ISO 53:1998 basic rack profile A (G8). Used when
/// `toolTipRadius` is 0, reduced to the full round rho_max (tooth_form.rs
/// T2) when 0.38 m does not fit the tooth space (the example pair: 0.38 m =
/// 1.14 mm > rho_max = 0.818 mm, so its default tool has a full-round tip).
pub const RACK_TIP_RADIUS_FACTOR: f64 = 0.38;

/// Largest contact ratio the mesh table can hold (it stores at most
/// `MAX_PAIRS` = 3 pairs, so eps must stay below 3).
pub const MAX_CONTACT_RATIO: f64 = crate::model::mesh_table::MAX_PAIRS as f64;

/// Involute function inv(alpha) = tan(alpha) - alpha (G6).
pub fn involute(alpha: f64) -> f64 {
    alpha.tan() - alpha
}

/// One gear of the pair: its own dimensions (SI).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gear {
    pub teeth: i32,
    /// Reference (generating pitch) radius r = z m / 2 \[m\].
    pub pitch_radius: f64,
    /// Base radius r_b = r cos(alpha0) \[m\].
    pub base_radius: f64,
    /// Tip (outside) radius r_a \[m\].
    pub outside_radius: f64,
    /// Root radius r_f \[m\].
    pub root_radius: f64,
    /// Bore radius r_int of the gear body \[m\].
    pub bore_radius: f64,
    /// Generating (rack) pressure angle alpha0 \[rad\].
    pub pressure_angle: f64,
    /// Tip radius rho of the generating rack (G8, tooth_form.rs) \[m\].
    pub tool_tip_radius: f64,
    /// Circular tooth thickness at the reference circle \[m\].
    pub tooth_thickness: f64,
    /// Half tooth angle at the base circle theta_b = s0/(2r) + inv(alpha0) \[rad\] (G6).
    pub base_half_angle: f64,
    /// Roll length of the tip, sqrt(r_a^2 - r_b^2) \[m\].
    pub tip_roll_length: f64,
    /// Roll length where the generated involute starts, s_F (G8) \[m\].
    pub form_roll_length: f64,
    /// Nominal profile shift coefficient x = (d_a - d)/(2 m) - 1 [-],
    /// inferred from the outside diameter assuming the standard addendum
    /// h_aP = 1 m (used by ISO 6336 method B only).
    pub profile_shift: f64,
}

impl Gear {
    /// Tooth thickness at radius `r` on the involute, s_y = 2 r (theta_b - inv(acos(r_b/r))) (G6) \[m\].
    pub fn thickness_at(&self, r: f64) -> f64 {
        let alpha = (self.base_radius / r).clamp(-1.0, 1.0).acos();
        2.0 * r * (self.base_half_angle - involute(alpha))
    }

    /// Roll angle \[rad\] of a contact at roll length `l` (distance from this gear's tangency point).
    pub fn roll_angle(&self, roll_length: f64) -> f64 {
        roll_length / self.base_radius
    }
}

/// An external spur gear pair along its line of action (SI units).
#[derive(Clone, Debug, PartialEq)]
pub struct GearPair {
    pub pinion: Gear,
    pub gear: Gear,
    /// Module m \[m\].
    pub module: f64,
    /// Standard (generating) pressure angle alpha0 \[rad\].
    pub pressure_angle: f64,
    pub face_width: f64,
    /// Operating centre distance a \[m\].
    pub center_distance: f64,
    /// Operating pressure angle phi (G2) \[rad\].
    pub operating_pressure_angle: f64,
    /// T1T2 = a sin(phi) (G3) \[m\].
    pub line_of_action_length: f64,
    /// Base pitch p_b (G3) \[m\].
    pub base_pitch: f64,
    /// Start of active profile s_A (G4) [m from T1].
    pub sap: f64,
    /// Lowest point of single tooth contact s_B (G5) \[m\].
    pub lpstc: f64,
    /// Pitch point s_P (G5) \[m\].
    pub pitch_point: f64,
    /// Highest point of single tooth contact s_D (G5) \[m\].
    pub hpstc: f64,
    /// End of contact at the pinion tip s_E (G4) \[m\].
    pub pinion_tip: f64,
    /// Transverse contact ratio eps (G5) [-].
    pub contact_ratio: f64,
    /// Backlash along the LOA 2b (G7) \[m\].
    pub backlash: f64,
    pub youngs_modulus: f64,
    pub poisson_ratio: f64,
}

fn invalid(field: &'static str, value: f64, reason: String) -> GeometryError {
    GeometryError {
        field,
        value,
        reason,
    }
}

/// Requires `value > 0`.
fn positive(field: &'static str, value: f64) -> Result<f64, GeometryError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(invalid(
            field,
            value,
            "must be a positive finite number".into(),
        ))
    }
}

/// Which FMU names belong to gear 1 or gear 2.
struct Names {
    z: &'static str,
    outside: &'static str,
    root: &'static str,
    thickness: &'static str,
    bore: &'static str,
    tool: &'static str,
}

const NAMES: [Names; 2] = [
    Names {
        z: "z1",
        outside: "outsideDiameter1",
        root: "rootDiameter1",
        thickness: "toothThickness1",
        bore: "boreDiameter1",
        tool: "toolTipRadius1",
    },
    Names {
        z: "z2",
        outside: "outsideDiameter2",
        root: "rootDiameter2",
        thickness: "toothThickness2",
        bore: "boreDiameter2",
        tool: "toolTipRadius2",
    },
];

/// One gear's own dimensions as given: tooth count, and the outside, root
/// and bore diameters and the circular tooth thickness at the pitch circle \[m\].
#[derive(Clone, Copy)]
struct GearDimensions {
    z: i32,
    outside_diameter: f64,
    root_diameter: f64,
    thickness: f64,
    bore_diameter: f64,
    tool_tip_radius: f64,
}

/// Builds and checks one gear's own dimensions (no mating data); `index`
/// 0 = pinion, 1 = gear; module \[m\], alpha0 the standard pressure angle \[rad\].
fn build_gear(
    index: usize,
    module: f64,
    alpha0: f64,
    dimensions: GearDimensions,
) -> Result<Gear, GeometryError> {
    let GearDimensions {
        z,
        outside_diameter,
        root_diameter,
        thickness,
        bore_diameter,
        tool_tip_radius,
    } = dimensions;
    let n = &NAMES[index];
    let k = index + 1;
    if z < MIN_TEETH {
        return Err(invalid(
            n.z,
            z as f64,
            format!("at least {MIN_TEETH} teeth are needed for an involute spur gear"),
        ));
    }
    let ra = positive(n.outside, outside_diameter)? / 2.0;
    let rf = positive(n.root, root_diameter)? / 2.0;
    let s0 = positive(n.thickness, thickness)?;
    let r_int = positive(n.bore, bore_diameter)? / 2.0;
    let r = z as f64 * module / 2.0;
    let rb = r * alpha0.cos();
    if rf >= ra {
        return Err(invalid(
            n.root,
            root_diameter,
            format!("root circle at or above the tip circle (r_f{k} = {rf} >= r_a{k} = {ra})"),
        ));
    }
    if r_int >= rf {
        return Err(invalid(
            n.bore,
            bore_diameter,
            format!("bore reaches the root circle (r_int{k} = {r_int} >= r_f{k} = {rf})"),
        ));
    }
    let angular_pitch = 2.0 * PI / z as f64;
    if s0 >= PI * module {
        return Err(invalid(
            n.thickness,
            s0,
            format!(
                "tooth thickness must be below the circular pitch pi m = {}",
                PI * module
            ),
        ));
    }
    if ra <= rb {
        return Err(invalid(
            n.outside,
            outside_diameter,
            format!("tip circle below the base circle (r_a{k} = {ra} < r_b{k} = {rb})"),
        ));
    }
    let base_half_angle = s0 / (2.0 * r) + involute(alpha0);
    // The tooth may not fill the whole angular pitch at its lowest point:
    // the root circle, or the base circle if the root lies below it (where
    // the flank is continued radially, see stiffness.rs).
    let r_low = rf.max(rb);
    let low_half_angle = base_half_angle - involute((rb / r_low).acos());
    if 2.0 * low_half_angle >= angular_pitch {
        return Err(invalid(
            n.thickness,
            s0,
            format!(
                "no tooth space left at the root (tooth angle {} at r = {r_low} >= angular pitch {})",
                2.0 * low_half_angle,
                angular_pitch
            ),
        ));
    }
    let mut g = Gear {
        teeth: z,
        pitch_radius: r,
        base_radius: rb,
        outside_radius: ra,
        root_radius: rf,
        bore_radius: r_int,
        pressure_angle: alpha0,
        tool_tip_radius: 0.0,
        tooth_thickness: s0,
        base_half_angle,
        tip_roll_length: (ra * ra - rb * rb).sqrt(),
        form_roll_length: 0.0,
        profile_shift: (2.0 * ra - 2.0 * r) / (2.0 * module) - 1.0,
    };
    let tip_thickness = g.thickness_at(ra);
    if tip_thickness <= 0.0 {
        return Err(invalid(
            n.outside,
            outside_diameter,
            format!("pointed tooth: tip thickness s_a{k} = {tip_thickness} <= 0 at r_a{k} = {ra}"),
        ));
    }
    // (G8) form circle of the rack-generated flank, with the tool's tip radius.
    let rho_max = super::rack::max_tip_radius(module, alpha0, s0, r - rf);
    if !(rho_max.is_finite() && rho_max > 0.0) {
        return Err(invalid(
            n.thickness,
            s0,
            format!(
                "the generating rack tooth (pi m - s = {} thick at the reference circle, flank angle {alpha0} rad) \
                 is pointed before it reaches the root circle r_f{k} = {rf}: no tool tip radius fits; \
                 use a thinner tooth or a larger root diameter",
                PI * module - s0
            ),
        ));
    }
    if !(tool_tip_radius.is_finite() && tool_tip_radius >= 0.0) {
        return Err(invalid(
            n.tool,
            tool_tip_radius,
            "must be >= 0 (0 = the default tool: 0.38 m, or the full round where that does not fit)".into(),
        ));
    }
    if tool_tip_radius > rho_max * (1.0 + 1e-12) {
        return Err(invalid(
            n.tool,
            tool_tip_radius,
            format!(
                "the tool tip radius does not fit the tooth space: the largest tip radius for this tooth \
                 (s{k} = {s0}, root circle r_f{k} = {rf}) is {rho_max} m (a full round)"
            ),
        ));
    }
    let rho = if tool_tip_radius == 0.0 {
        (RACK_TIP_RADIUS_FACTOR * module).min(rho_max)
    } else {
        tool_tip_radius.min(rho_max)
    };
    // The round's centre must lie below the rolling line (tooth_form.rs T1:
    // y_0 = r - (h - rho) < r), or the rack does not generate a fillet.
    if rho >= r - rf {
        return Err(invalid(
            if tool_tip_radius == 0.0 {
                n.root
            } else {
                n.tool
            },
            if tool_tip_radius == 0.0 {
                2.0 * rf
            } else {
                tool_tip_radius
            },
            format!(
                "the rack tip radius {rho} m reaches the reference circle: the dedendum r - r_f{k} = {} m \
                 is too small for a generating rack",
                r - rf
            ),
        ));
    }
    g.tool_tip_radius = rho;
    let rack_straight_depth = (r - rf - rho * (1.0 - alpha0.sin())).max(0.0);
    let s_form = r * alpha0.sin() - rack_straight_depth / alpha0.sin();
    if s_form < 0.0 {
        return Err(invalid(
            n.z,
            z as f64,
            format!(
                "undercut: the generating rack (root circle r_f = {rf}, tip radius {rho} m) \
                 cuts into the involute below the base circle (form roll length s_F = {s_form} < 0); \
                 use more teeth or a positive profile shift (larger {} and {})",
                n.root, n.outside
            ),
        ));
    }
    // The involute cannot start below the root circle either.
    let root_roll = if rf > rb {
        (rf * rf - rb * rb).sqrt()
    } else {
        0.0
    };
    g.form_roll_length = s_form.max(root_roll);
    Ok(g)
}

impl GearPair {
    /// Builds the pair from the FMU parameters and checks that it can mesh.
    ///
    /// Errors name the FMU variable (`GeometryError::field`): non-positive
    /// dimensions, too few teeth, tip below the base circle, pointed teeth,
    /// undercut, interference (the mating tip reaching below the usable
    /// involute, or past the tangency point), a centre distance the pair
    /// cannot run at (below r_b1 + r_b2, or tighter than zero backlash, or
    /// tip touching the mating root), contact ratio below 1 (or 3 and
    /// above), bad material constants.
    pub fn new(p: &ModelParameters) -> Result<GearPair, GeometryError> {
        let module = positive("module", p.module)?;
        let alpha0 = p.pressure_angle;
        if !(alpha0.is_finite() && alpha0 > 0.0 && alpha0 < PI / 2.0) {
            return Err(invalid(
                "pressureAngle",
                alpha0,
                "must lie in (0, pi/2) rad".into(),
            ));
        }
        let face_width = positive("faceWidth", p.face_width)?;
        let a = positive("centerDistance", p.center_distance)?;
        let youngs_modulus = positive("youngsModulus", p.youngs_modulus)?;
        let nu = p.poisson_ratio;
        if !(nu.is_finite() && (0.0..0.5).contains(&nu)) {
            return Err(invalid(
                "poissonRatio",
                nu,
                "must lie in [0, 0.5) (isotropic, compressible solid)".into(),
            ));
        }
        let g1 = build_gear(
            0,
            module,
            alpha0,
            GearDimensions {
                z: p.z1,
                outside_diameter: p.outside_diameter1,
                root_diameter: p.root_diameter1,
                thickness: p.tooth_thickness1,
                bore_diameter: p.bore_diameter1,
                tool_tip_radius: p.tool_tip_radius1,
            },
        )?;
        let g2 = build_gear(
            1,
            module,
            alpha0,
            GearDimensions {
                z: p.z2,
                outside_diameter: p.outside_diameter2,
                root_diameter: p.root_diameter2,
                thickness: p.tooth_thickness2,
                bore_diameter: p.bore_diameter2,
                tool_tip_radius: p.tool_tip_radius2,
            },
        )?;
        let (rb1, rb2) = (g1.base_radius, g2.base_radius);
        // (G2)
        let cos_phi = (rb1 + rb2) / a;
        if cos_phi >= 1.0 {
            return Err(invalid(
                "centerDistance",
                a,
                format!(
                    "centre distance at or below the sum of the base radii (a = {a} <= r_b1 + r_b2 = {}): \
                     the involutes cannot mesh",
                    rb1 + rb2
                ),
            ));
        }
        let phi = cos_phi.acos();
        // (G3)
        let t1t2 = a * phi.sin();
        let base_pitch = PI * module * alpha0.cos();
        // (G4)
        let s_e = g1.tip_roll_length;
        let s_a = t1t2 - g2.tip_roll_length;
        if s_a <= 0.0 {
            return Err(invalid(
                NAMES[1].outside,
                2.0 * g2.outside_radius,
                format!(
                    "involute interference: the gear tip reaches past the pinion's tangency point T1 \
                     (SAP s_A = {s_a} <= 0, i.e. below the pinion base circle)"
                ),
            ));
        }
        if s_e >= t1t2 {
            return Err(invalid(
                NAMES[0].outside,
                2.0 * g1.outside_radius,
                format!(
                    "involute interference: the pinion tip reaches past the gear's tangency point T2 \
                     (s_E = {s_e} >= T1T2 = {t1t2})"
                ),
            ));
        }
        // Tip-to-root clearance: a tip must not reach the mating root circle.
        for (tip, root, name_tip) in [(&g1, &g2, NAMES[0].outside), (&g2, &g1, NAMES[1].outside)] {
            let clearance = a - tip.outside_radius - root.root_radius;
            if clearance <= 0.0 {
                return Err(invalid(
                    name_tip,
                    2.0 * tip.outside_radius,
                    format!(
                        "tip circle reaches the mating root circle (tip clearance a - r_a - r_f = {clearance} <= 0)"
                    ),
                ));
            }
        }
        if s_a < g1.form_roll_length {
            return Err(invalid(
                NAMES[1].outside,
                2.0 * g2.outside_radius,
                format!(
                    "interference: the gear tip contacts the pinion below its usable involute \
                     (s_A = {s_a} < form roll length {})",
                    g1.form_roll_length
                ),
            ));
        }
        if t1t2 - s_e < g2.form_roll_length {
            return Err(invalid(
                NAMES[0].outside,
                2.0 * g1.outside_radius,
                format!(
                    "interference: the pinion tip contacts the gear below its usable involute \
                     (T1T2 - s_E = {} < form roll length {})",
                    t1t2 - s_e,
                    g2.form_roll_length
                ),
            ));
        }
        // (G7) backlash at this centre distance.
        let rw1 = rb1 / cos_phi;
        let rw2 = rb2 / cos_phi;
        let transverse =
            2.0 * PI * rw1 / g1.teeth as f64 - g1.thickness_at(rw1) - g2.thickness_at(rw2);
        let backlash = transverse * cos_phi;
        if backlash < 0.0 {
            return Err(invalid(
                "centerDistance",
                a,
                format!(
                    "the teeth (toothThickness1 = {}, toothThickness2 = {}) do not fit at this centre \
                     distance: backlash along the LOA 2b = {backlash} < 0 (tight mesh)",
                    g1.tooth_thickness, g2.tooth_thickness
                ),
            ));
        }
        // (G5)
        let eps = (s_e - s_a) / base_pitch;
        if eps < 1.0 {
            return Err(invalid(
                NAMES[0].outside,
                2.0 * g1.outside_radius,
                format!(
                    "contact ratio eps = {eps} < 1: the path of contact ({}) is shorter than the base pitch \
                     ({base_pitch}); raise outsideDiameter1/outsideDiameter2 or reduce centerDistance",
                    s_e - s_a
                ),
            ));
        }
        if eps >= MAX_CONTACT_RATIO {
            return Err(invalid(
                NAMES[0].outside,
                2.0 * g1.outside_radius,
                format!(
                    "contact ratio eps = {eps} >= {MAX_CONTACT_RATIO}: more pairs than the mesh table holds"
                ),
            ));
        }
        Ok(GearPair {
            pinion: g1,
            gear: g2,
            module,
            pressure_angle: alpha0,
            face_width,
            center_distance: a,
            operating_pressure_angle: phi,
            line_of_action_length: t1t2,
            base_pitch,
            sap: s_a,
            lpstc: s_e - base_pitch,
            pitch_point: rb1 * phi.tan(),
            hpstc: s_a + base_pitch,
            pinion_tip: s_e,
            contact_ratio: eps,
            backlash,
            youngs_modulus,
            poisson_ratio: nu,
        })
    }

    /// Length of the path of contact s_E - s_A \[m\].
    pub fn path_length(&self) -> f64 {
        self.pinion_tip - self.sap
    }

    /// Pinion roll angle at contact position s: s / r_b1 \[rad\] (docs/model.md sec. 4).
    pub fn pinion_roll_angle(&self, s: f64) -> f64 {
        s / self.pinion.base_radius
    }

    /// Gear roll angle at contact position s: (T1T2 - s) / r_b2 \[rad\].
    pub fn gear_roll_angle(&self, s: f64) -> f64 {
        (self.line_of_action_length - s) / self.gear.base_radius
    }

    /// Diameter of the pinion circle through contact position s:
    /// d1 = 2 sqrt(r_b1^2 + s^2) \[m\].
    pub fn pinion_diameter_at(&self, s: f64) -> f64 {
        2.0 * self.pinion.base_radius.hypot(s)
    }

    /// Gear ratio z2 / z1.
    pub fn ratio(&self) -> f64 {
        self.gear.teeth as f64 / self.pinion.teeth as f64
    }
}
