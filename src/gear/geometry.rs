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
use super::basic_rack::{
    GearDimensions, PairDimensions, Source, pair_dimensions, span_measurement,
};
use crate::model::io::GeometryInUse;
use crate::model::param_spec::{FACE_WIDTH, MODULE, RealRange, si_unit_hint};
use crate::model::params::ModelParameters;
use crate::model::params::{DEFAULT_BORE_DIAMETER, DEFAULT_DEDENDUM_COEFFICIENT};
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

pub use super::basic_rack::involute;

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

/// Smallest tip thickness without a warning, as a multiple of the module
/// (W1): s_a >= 0.2 m is the usual design minimum for through-hardened
/// teeth, 0.4 m for case-hardened ones (Niemann and Winter,
/// "Maschinenelemente" vol. II, 2003, ch. 21; ISO 21771 sets no limit).
pub const MIN_TIP_THICKNESS: f64 = 0.2;

/// Backlash beyond this multiple of the recommended minimum is warned
/// about (W2): the allowances and centre distance tolerances of DIN 3967 /
/// ISO/TR 10064-2 add at most a few times the minimum; the LK2011 example
/// has 0.9 x, its former fixed 4.64 mm teeth on a 4 mm module pair 18 x.
pub const BACKLASH_WARNING_FACTOR: f64 = 4.0;

/// Recommended minimum normal backlash of ISO/TR 10064-2:1996 (and ANSI/AGMA
/// 2002-B88) for steel gears in a steel or cast iron housing,
/// j_bn,min = 2/3 (0.06 + 0.0005 a + 0.03 m) with a and m in mm \[m\].
pub fn minimum_backlash(center_distance: f64, module: f64) -> f64 {
    const MM: f64 = 1.0e-3;
    2.0 / 3.0 * (0.06 + 0.0005 * center_distance / MM + 0.03 * module / MM) * MM
}

/// The notes of [`GearPair::notes`]: the summary line and the warnings
/// (W1 nearly pointed tips below [`MIN_TIP_THICKNESS`] m, W2 backlash above
/// [`BACKLASH_WARNING_FACTOR`] x the recommended minimum, W3 the LK2011
/// example's dedendum coefficient kept for another pair).
#[derive(Clone, Debug, PartialEq)]
pub struct GeometryNotes {
    pub summary: String,
    pub warnings: Vec<String>,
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
    /// The dimensions in use and where each came from (`basic_rack`).
    pub dimensions: PairDimensions,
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

/// Requires `value > 0` of a dimension the user gave (0 = derived is
/// handled before, `basic_rack`): a negative value is refused by name.
fn given_positive(field: &'static str, value: f64) -> Result<f64, GeometryError> {
    positive(field, value).map_err(|mut e| {
        e.reason
            .push_str(" (0 = derived from the profile shift and the basic rack)");
        e
    })
}

/// `"; <hint>"` for a dimension derived from the profile shifts, nothing for
/// a given one.
fn derived_hint(source: Source, hint: &str) -> String {
    match source {
        Source::Derived => format!("; {hint}"),
        Source::Given => String::new(),
    }
}

/// A module or face width inside its plausible SI range
/// (`param_spec::MODULE`, `FACE_WIDTH`), else an error naming it, with the
/// unit hint when the value reads as mm (`param_spec::si_unit_hint`).
fn plausible(field: &'static str, value: f64, range: RealRange) -> Result<f64, GeometryError> {
    positive(field, value)?;
    range.check(value, field, Some("m")).map_err(|allowed| {
        let hint = si_unit_hint(Some("m"), value, |v| range.contains(v));
        invalid(
            field,
            value,
            format!(
                "must be {allowed}{}",
                hint.map(|h| format!("; {h}")).unwrap_or_default()
            ),
        )
    })
}

/// Which FMU names belong to gear 1 or gear 2.
struct Names {
    z: &'static str,
    outside: &'static str,
    root: &'static str,
    thickness: &'static str,
    bore: &'static str,
    tool: &'static str,
    shift: &'static str,
    allowance: &'static str,
}

const NAMES: [Names; 2] = [
    Names {
        z: "z1",
        outside: "outsideDiameter1",
        root: "rootDiameter1",
        thickness: "toothThickness1",
        bore: "boreDiameter1",
        tool: "toolTipRadius1",
        shift: "profileShift1",
        allowance: "toothThicknessAllowance1",
    },
    Names {
        z: "z2",
        outside: "outsideDiameter2",
        root: "rootDiameter2",
        thickness: "toothThickness2",
        bore: "boreDiameter2",
        tool: "toolTipRadius2",
        shift: "profileShift2",
        allowance: "toothThicknessAllowance2",
    },
];

/// The parameter a message about gear `index`'s tip names, with its value:
/// the outside diameter when the user gave it, else the profile shift it
/// was derived from (the input the user can change).
fn tip_field(index: usize, d: &GearDimensions) -> (&'static str, f64) {
    match d.tip {
        Source::Given => (NAMES[index].outside, d.tip_diameter),
        Source::Derived => (NAMES[index].shift, d.profile_shift),
    }
}

/// As `tip_field`, for the tooth thickness.
fn thickness_field(index: usize, d: &GearDimensions) -> (&'static str, f64) {
    match d.thickness {
        Source::Given => (NAMES[index].thickness, d.tooth_thickness),
        Source::Derived => (NAMES[index].shift, d.profile_shift),
    }
}

/// Builds and checks one gear's own dimensions (no mating data); `index`
/// 0 = pinion, 1 = gear; module \[m\], alpha0 the standard pressure angle
/// \[rad\], the dimensions in use `dims` (`basic_rack`), the bore diameter
/// and the tool tip radius as set, the rack's addendum coefficient.
fn build_gear(
    index: usize,
    module: f64,
    alpha0: f64,
    dims: &GearDimensions,
    bore_diameter: f64,
    tool_tip_radius: f64,
    rack: (f64, f64),
) -> Result<Gear, GeometryError> {
    let (addendum_coefficient, dedendum_coefficient) = rack;
    let z = dims.teeth;
    let n = &NAMES[index];
    let k = index + 1;
    if z < MIN_TEETH {
        return Err(invalid(
            n.z,
            z as f64,
            format!("at least {MIN_TEETH} teeth are needed for an involute spur gear"),
        ));
    }
    let ra = given_positive(n.outside, dims.tip_diameter)? / 2.0;
    let rf = given_positive(n.root, dims.root_diameter)? / 2.0;
    let s0 = match dims.thickness {
        Source::Given => given_positive(n.thickness, dims.tooth_thickness)?,
        Source::Derived if dims.tooth_thickness > 0.0 => dims.tooth_thickness,
        Source::Derived => {
            return Err(invalid(
                n.allowance,
                dims.allowance,
                format!(
                    "the tooth thickness allowance leaves no tooth: s{k} = m (pi/2 + 2 x \
                     tan(alpha)) - A = {} <= 0",
                    dims.tooth_thickness
                ),
            ));
        }
    };
    let r_int = positive(n.bore, bore_diameter)? / 2.0;
    let r = z as f64 * module / 2.0;
    let rb = r * alpha0.cos();
    if rf >= ra {
        // Name the dimension the user gave: the root, else the tip, else
        // the rack's dedendum they were both derived with.
        let (field, value) = match (dims.root, dims.tip) {
            (Source::Given, _) => (n.root, dims.root_diameter),
            (Source::Derived, Source::Given) => (n.outside, dims.tip_diameter),
            (Source::Derived, Source::Derived) => ("dedendumCoefficient", dedendum_coefficient),
        };
        return Err(invalid(
            field,
            value,
            format!("root circle at or above the tip circle (r_f{k} = {rf} >= r_a{k} = {ra})"),
        ));
    }
    if r_int >= rf {
        return Err(invalid(
            n.bore,
            bore_diameter,
            format!(
                "bore reaches the root circle (r_int{k} = {r_int} >= r_f{k} = {rf}){}",
                if bore_diameter == DEFAULT_BORE_DIAMETER {
                    format!(
                        "; {} = {DEFAULT_BORE_DIAMETER} m is the start value (the LK2011 example's \
                         bore): set it for this pair",
                        n.bore
                    )
                } else {
                    String::new()
                }
            ),
        ));
    }
    let angular_pitch = 2.0 * PI / z as f64;
    if s0 >= PI * module {
        let (field, value) = thickness_field(index, dims);
        return Err(invalid(
            field,
            value,
            format!(
                "tooth thickness s{k} = {s0} must be below the circular pitch pi m = {}",
                PI * module
            ),
        ));
    }
    if ra <= rb {
        let (field, value) = tip_field(index, dims);
        return Err(invalid(
            field,
            value,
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
        let (field, value) = thickness_field(index, dims);
        return Err(invalid(
            field,
            value,
            format!(
                "no tooth space left at the root (tooth angle {} at r = {r_low} >= angular pitch {})",
                2.0 * low_half_angle,
                angular_pitch
            ),
        ));
    }
    // The profile shift in use: as given, or, for a gear given by its
    // outside diameter with profileShift 0 (the explicit geometry of
    // earlier versions), inferred from the tip: x = (d_a - d)/(2 m) - h_aP*
    // (used by ISO 6336 method B only).
    let profile_shift = if dims.tip == Source::Given && dims.profile_shift == 0.0 {
        (2.0 * ra - 2.0 * r) / (2.0 * module) - addendum_coefficient
    } else {
        dims.profile_shift
    };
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
        profile_shift,
    };
    let tip_thickness = g.thickness_at(ra);
    if tip_thickness <= 0.0 {
        let (field, value) = tip_field(index, dims);
        return Err(invalid(
            field,
            value,
            format!(
                "pointed tooth: tip thickness s_a{k} = {tip_thickness} <= 0 at r_a{k} = {ra}{}",
                derived_hint(dims.tip, "reduce the profile shift")
            ),
        ));
    }
    // (G8) form circle of the rack-generated flank, with the tool's tip radius.
    let rho_max = super::basic_rack::max_tip_radius(module, alpha0, s0, r - rf);
    if !(rho_max.is_finite() && rho_max > 0.0) {
        let (field, value) = thickness_field(index, dims);
        return Err(invalid(
            field,
            value,
            format!(
                "the generating rack tooth (pi m - s = {} thick at the reference circle, flank angle {alpha0} rad) \
                 is pointed before it reaches the root circle r_f{k} = {rf}: no tool tip radius fits; \
                 use a thinner tooth or a larger root diameter (a smaller dedendumCoefficient)",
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
        let (field, value) = if tool_tip_radius == 0.0 {
            match dims.root {
                Source::Given => (n.root, 2.0 * rf),
                Source::Derived => ("dedendumCoefficient", dedendum_coefficient),
            }
        } else {
            (n.tool, tool_tip_radius)
        };
        return Err(invalid(
            field,
            value,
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
        // The smallest shift without undercut, s_F = 0: the rack's straight
        // depth (h_fP* - x) m - rho (1 - sin alpha) equals r sin^2(alpha) (G8).
        let x_min = profile_shift
            + (r - rf - rho * (1.0 - alpha0.sin()) - r * alpha0.sin().powi(2)) / module;
        let (field, value, hint) = match dims.root {
            Source::Given => (
                n.z,
                z as f64,
                format!(
                    "use more teeth or a positive profile shift (larger {} and {})",
                    n.root, n.outside
                ),
            ),
            Source::Derived => (
                n.shift,
                dims.profile_shift,
                format!(
                    "with z{k} = {z} the smallest profile shift without undercut is x_min = {x_min:.4}: \
                     set {} >= {x_min:.4}, or use more teeth",
                    n.shift
                ),
            ),
        };
        return Err(invalid(
            field,
            value,
            format!(
                "undercut: the generating rack (root circle r_f = {rf}, tip radius {rho} m) \
                 cuts into the involute below the base circle (form roll length s_F = {s_form} < 0); \
                 {hint}"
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

/// Whether a tip and the mating flank it meets (that gear's root and
/// thickness) all come from the basic rack: then an interference between
/// them is the rack's or the shifts' doing, and the error names those.
fn tip_and_flank_derived(tip: &GearDimensions, other: &GearDimensions) -> bool {
    tip.tip == Source::Derived
        && other.root == Source::Derived
        && other.thickness == Source::Derived
}

/// The field and value an interference error between the tip of one gear
/// (`tip_index`, `tip`) and the flank of the other (`other`) names: the
/// other gear's profile shift when the tip and that flank's root and
/// thickness are all derived from the shifts (raising it lengthens the
/// flank's involute), else the outside diameter with its value in use.
fn tip_or_shift(
    tip_index: usize,
    tip: &GearDimensions,
    other_index: usize,
    other: &GearDimensions,
) -> (&'static str, f64) {
    if tip_and_flank_derived(tip, other) {
        (NAMES[other_index].shift, other.profile_shift)
    } else {
        (NAMES[tip_index].outside, tip.tip_diameter)
    }
}

/// The field and value an interference of the tip of gear `tip_index`
/// with the trochoid of the other gear (`other`) names: the rack's addendum
/// coefficient when that tip and the other's root and thickness are all
/// derived, else the outside diameter with its value in use.
fn trochoid_field(
    p: &ModelParameters,
    tip_index: usize,
    tip: &GearDimensions,
    other: &GearDimensions,
) -> (&'static str, f64) {
    if tip_and_flank_derived(tip, other) {
        ("addendumCoefficient", p.addendum_coefficient)
    } else {
        (NAMES[tip_index].outside, tip.tip_diameter)
    }
}

impl GearPair {
    /// Builds the pair from the FMU parameters and checks that it can mesh.
    /// The dimensions are those in use (`basic_rack::pair_dimensions`: the
    /// ones given, the rest derived from the profile shifts and the basic
    /// rack).
    ///
    /// Errors name the FMU variable (`GeometryError::field`; for a derived
    /// dimension the profile shift or rack coefficient it came from, the
    /// input the user can change): an implausible module or face width (SI
    /// units expected), non-positive dimensions, too few teeth, tip below
    /// the base circle, pointed teeth, undercut, interference (the mating
    /// tip reaching below the usable involute, or past the tangency point),
    /// a centre distance the pair cannot run at (below r_b1 + r_b2, or
    /// tighter than zero backlash, or tip touching the mating root),
    /// contact ratio below 1 (or 3 and above), bad material constants.
    pub fn new(p: &ModelParameters) -> Result<GearPair, GeometryError> {
        let module = plausible("module", p.module, MODULE)?;
        let alpha0 = p.pressure_angle;
        if !(alpha0.is_finite() && alpha0 > 0.0 && alpha0 < PI / 2.0) {
            return Err(invalid(
                "pressureAngle",
                alpha0,
                "must lie in (0, pi/2) rad".into(),
            ));
        }
        let face_width = plausible("faceWidth", p.face_width, FACE_WIDTH)?;
        if p.center_distance != 0.0 {
            given_positive("centerDistance", p.center_distance)?;
        }
        let youngs_modulus = positive("youngsModulus", p.youngs_modulus)?;
        let nu = p.poisson_ratio;
        if !(nu.is_finite() && (0.0..0.5).contains(&nu)) {
            return Err(invalid(
                "poissonRatio",
                nu,
                "must lie in [0, 0.5) (isotropic, compressible solid)".into(),
            ));
        }
        for (name, z) in [("z1", p.z1), ("z2", p.z2)] {
            if z < MIN_TEETH {
                return Err(invalid(
                    name,
                    z as f64,
                    format!("at least {MIN_TEETH} teeth are needed for an involute spur gear"),
                ));
            }
        }
        let dims = pair_dimensions(p)?;
        let a = dims.center_distance;
        let [d1, d2] = &dims.gears;
        let g1 = build_gear(
            0,
            module,
            alpha0,
            d1,
            p.bore_diameter1,
            p.tool_tip_radius1,
            (p.addendum_coefficient, p.dedendum_coefficient),
        )?;
        let g2 = build_gear(
            1,
            module,
            alpha0,
            d2,
            p.bore_diameter2,
            p.tool_tip_radius2,
            (p.addendum_coefficient, p.dedendum_coefficient),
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
            let (field, value) = tip_or_shift(1, d2, 0, d1);
            return Err(invalid(
                field,
                value,
                format!(
                    "involute interference: the gear tip reaches past the pinion's tangency point T1 \
                     (SAP s_A = {s_a} <= 0, i.e. below the pinion base circle){}",
                    derived_hint(d2.tip, "raise profileShift1 or lower profileShift2")
                ),
            ));
        }
        if s_e >= t1t2 {
            let (field, value) = tip_or_shift(0, d1, 1, d2);
            return Err(invalid(
                field,
                value,
                format!(
                    "involute interference: the pinion tip reaches past the gear's tangency point T2 \
                     (s_E = {s_e} >= T1T2 = {t1t2}){}",
                    derived_hint(d1.tip, "raise profileShift2 or lower profileShift1")
                ),
            ));
        }
        // Tip-to-root clearance: a tip must not reach the mating root circle.
        for (tip, root, (name_tip, value_tip)) in
            [(&g1, &g2, tip_field(0, d1)), (&g2, &g1, tip_field(1, d2))]
        {
            let clearance = a - tip.outside_radius - root.root_radius;
            if clearance <= 0.0 {
                return Err(invalid(
                    name_tip,
                    value_tip,
                    format!(
                        "tip circle reaches the mating root circle (tip clearance a - r_a - r_f \
                         = {clearance} <= 0)"
                    ),
                ));
            }
        }
        // Interference with the trochoid: the mating tip reaches below the
        // involute the cutter generated. The cutter's straight flank ends
        // (h_fP* - x) m - rho (1 - sin alpha) below the rolling line (G8);
        // the mating addendum must not reach deeper. Remedies: a shorter
        // mating tip, a smaller cutter tip radius or a deeper cutter.
        const TROCHOID_REMEDY: &str = "lower addendumCoefficient (the mating tip), use a smaller \
             toolTipRadius or a larger dedendumCoefficient (a longer straight cutter flank)";
        if s_a < g1.form_roll_length {
            let (field, value) = trochoid_field(p, 1, d2, d1);
            return Err(invalid(
                field,
                value,
                format!(
                    "interference: the gear tip contacts the pinion below its usable involute \
                     (s_A = {s_a} < form roll length {} of the pinion, form diameter {}){}",
                    g1.form_roll_length,
                    2.0 * rb1.hypot(g1.form_roll_length),
                    derived_hint(d2.tip, TROCHOID_REMEDY)
                ),
            ));
        }
        if t1t2 - s_e < g2.form_roll_length {
            let (field, value) = trochoid_field(p, 0, d1, d2);
            return Err(invalid(
                field,
                value,
                format!(
                    "interference: the pinion tip contacts the gear below its usable involute \
                     (T1T2 - s_E = {} < form roll length {} of the gear, form diameter {}){}",
                    t1t2 - s_e,
                    g2.form_roll_length,
                    2.0 * rb2.hypot(g2.form_roll_length),
                    derived_hint(d1.tip, TROCHOID_REMEDY)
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
                    "the teeth (toothThickness1 = {}, toothThickness2 = {} in use) do not fit at this centre \
                     distance: backlash along the LOA 2b = {backlash} < 0 (tight mesh){}",
                    g1.tooth_thickness,
                    g2.tooth_thickness,
                    derived_hint(
                        dims.center,
                        "the centre distance was derived for the nominal teeth of the profile shifts: \
                         thicker given teeth need a larger given centerDistance (or a positive \
                         toothThicknessAllowance)"
                    )
                ),
            ));
        }
        // (G5)
        let eps = (s_e - s_a) / base_pitch;
        let (eps_field, eps_value) = match d1.tip {
            Source::Given => tip_field(0, d1),
            Source::Derived => ("addendumCoefficient", p.addendum_coefficient),
        };
        if eps < 1.0 {
            return Err(invalid(
                eps_field,
                eps_value,
                format!(
                    "contact ratio eps = {eps} < 1: the path of contact ({}) is shorter than the base pitch \
                     ({base_pitch}); {}",
                    s_e - s_a,
                    match d1.tip {
                        Source::Given =>
                            "raise outsideDiameter1/outsideDiameter2 or reduce centerDistance",
                        Source::Derived =>
                            "raise addendumCoefficient, lower the pressure angle or the sum of the \
                             profile shifts, or reduce centerDistance",
                    }
                ),
            ));
        }
        if eps >= MAX_CONTACT_RATIO {
            return Err(invalid(
                eps_field,
                eps_value,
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
            dimensions: dims,
        })
    }

    /// The dimensions in use, for the calculated parameters (docs/fmu.md).
    pub fn in_use(&self) -> GeometryInUse {
        let (g1, g2) = (&self.pinion, &self.gear);
        let span = |g: &Gear| {
            span_measurement(
                g.teeth,
                self.module,
                self.pressure_angle,
                g.profile_shift,
                g.tooth_thickness,
            )
        };
        let ((k1, w1), (k2, w2)) = (span(g1), span(g2));
        GeometryInUse {
            reference_diameter1: 2.0 * g1.pitch_radius,
            reference_diameter2: 2.0 * g2.pitch_radius,
            base_diameter1: 2.0 * g1.base_radius,
            base_diameter2: 2.0 * g2.base_radius,
            tip_diameter1: 2.0 * g1.outside_radius,
            tip_diameter2: 2.0 * g2.outside_radius,
            root_diameter1: 2.0 * g1.root_radius,
            root_diameter2: 2.0 * g2.root_radius,
            tooth_thickness1: g1.tooth_thickness,
            tooth_thickness2: g2.tooth_thickness,
            center_distance: self.center_distance,
            working_pressure_angle: self.operating_pressure_angle,
            tip_alteration: self.dimensions.tip_alteration,
            tip_thickness1: g1.thickness_at(g1.outside_radius),
            tip_thickness2: g2.thickness_at(g2.outside_radius),
            form_diameter1: 2.0 * g1.base_radius.hypot(g1.form_roll_length),
            form_diameter2: 2.0 * g2.base_radius.hypot(g2.form_roll_length),
            span_teeth1: f64::from(k1),
            span_teeth2: f64::from(k2),
            span_measurement1: w1,
            span_measurement2: w2,
        }
    }

    /// What a gear engineer would want told about this pair (logged at
    /// initialization, never an error): a one-line summary of the
    /// dimensions in use and where they came from, and the warnings of
    /// [`GeometryNotes`].
    pub fn notes(&self, p: &ModelParameters) -> GeometryNotes {
        let mm = |x: f64| format!("{:.3}", x * 1e3);
        let dims = &self.dimensions;
        let src = |s: Source| match s {
            Source::Given => "given",
            Source::Derived => "derived",
        };
        let [d1, d2] = &dims.gears;
        let (g1, g2) = (&self.pinion, &self.gear);
        let summary = format!(
            "geometry in use: z {}/{}, m {} mm, alpha {:.3} deg, x {}/{}; basic rack h_aP* {}, \
             h_fP* {:.4}, tool tip radius {}/{} mm; tip diameters {}/{} mm ({}/{}, tip \
             alteration k m = {} mm), root diameters {}/{} mm ({}/{}), tooth thicknesses {}/{} \
             mm ({}/{}), centre distance {} mm ({}), working pressure angle {:.4} deg, contact \
             ratio {:.4}, backlash 2b {:.1} um",
            g1.teeth,
            g2.teeth,
            mm(self.module),
            self.pressure_angle.to_degrees(),
            d1.profile_shift,
            d2.profile_shift,
            dims.addendum_coefficient,
            dims.dedendum_coefficient,
            mm(g1.tool_tip_radius),
            mm(g2.tool_tip_radius),
            mm(d1.tip_diameter),
            mm(d2.tip_diameter),
            src(d1.tip),
            src(d2.tip),
            mm(dims.tip_alteration),
            mm(d1.root_diameter),
            mm(d2.root_diameter),
            src(d1.root),
            src(d2.root),
            mm(d1.tooth_thickness),
            mm(d2.tooth_thickness),
            src(d1.thickness),
            src(d2.thickness),
            mm(self.center_distance),
            src(dims.center),
            self.operating_pressure_angle.to_degrees(),
            self.contact_ratio,
            self.backlash * 1e6,
        );
        let mut warnings = Vec::new();
        // (W1) pointed tips.
        for (k, g) in [(1, g1), (2, g2)] {
            let s_a = g.thickness_at(g.outside_radius);
            if s_a < MIN_TIP_THICKNESS * self.module {
                warnings.push(format!(
                    "the tip of gear {k} is nearly pointed: tip thickness s_a{k} = {} mm = {:.3} \
                     m, below the usual minimum {MIN_TIP_THICKNESS} m (0.4 m for case-hardened \
                     teeth); lower profileShift{k} or the tip diameter",
                    mm(s_a),
                    s_a / self.module
                ));
            }
        }
        // (W2) backlash far beyond the recommended minimum.
        let minimum = minimum_backlash(self.center_distance, self.module);
        if self.backlash > BACKLASH_WARNING_FACTOR * minimum {
            warnings.push(format!(
                "backlash 2b = {} mm is more than {BACKLASH_WARNING_FACTOR} times the \
                 recommended minimum {} mm of ISO/TR 10064-2 for this centre distance and \
                 module: are the tooth thicknesses (or toothThicknessAllowance) and \
                 centerDistance meant for this module?",
                mm(self.backlash),
                mm(minimum)
            ));
        }
        // (W3) the example's rack kept for another pair.
        let example = ModelParameters::default();
        let is_example = p.z1 == example.z1
            && p.z2 == example.z2
            && p.module == example.module
            && p.profile_shift1 == 0.0
            && p.profile_shift2 == 0.0;
        let root_derived = dims.gears.iter().any(|g| g.root == Source::Derived);
        if root_derived && p.dedendum_coefficient == DEFAULT_DEDENDUM_COEFFICIENT && !is_example {
            warnings.push(format!(
                "the root diameters are derived with dedendumCoefficient = {:.4}, the start \
                 value that reproduces the LK2011 example's 140 mm root (m 3 mm); ISO 53 \
                 profiles A, B and C have 1.25, profile D 1.4: set dedendumCoefficient to your \
                 tool's value",
                DEFAULT_DEDENDUM_COEFFICIENT
            ));
        }
        GeometryNotes { summary, warnings }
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
