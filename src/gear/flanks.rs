//! The two flanks of the teeth and the two directions of contact
//! (docs/damping.md, "Four quadrants").
//!
//! Each tooth has a drive flank and a back (coast) flank; with the pinion
//! turning forward the drive flanks mesh along one line of action (LOA_A,
//! the one of docs/model.md sec. 4) and the back flanks along its mirror
//! image about the line of centres (LOA_B). Positions along either line are
//! measured from the pinion's base-circle tangency point (T1 of that line),
//! so a contact at s has the radii of curvature R1 = s, R2 = T1T2 - s on
//! both lines, and the path of contact runs from s_A to s_E on both (the
//! teeth are symmetric: one tooth form and one set of modifications per
//! gear, applied to both flanks).
//!
//! - (F1) **Back-flank phase.** Turning the pinion forward moves a contact
//!   on LOA_A towards the pinion tip (s grows, r_b1 per radian) and one on
//!   LOA_B towards the pinion root (s falls). For one pinion tooth the two
//!   contacts add up to a constant, s_A' + s_B' = 2 s_P + r_b1 t_w1, with
//!   t_w1 = s_w1 / r_w1 the pinion's angular tooth thickness at the
//!   operating pitch circle (tooth thickness s_w1 there) and s_P the pitch
//!   point (symmetry of the tooth about its centre line; the unit test
//!   below checks it against the involutes themselves). With the mesh phase
//!   x of the drive flanks (pairs at s_A + x + j p_b), the back flanks' pairs
//!   are therefore at s_A + (c_B - x) + j p_b, modulo p_b, with
//!   c_B = 2 (s_P - s_A) + r_b1 t_w1 (mod p_b): the back flanks at phase x
//!   are in the configuration of the drive flanks at phase c_B - x, and
//!   their quasi-static load sharing, stiffness and unloaded separations
//!   are the drive flanks' there (`GearPair::back_flank_phase`).
//! - (F2) **Exchanged pair.** Seen from the gear (`GearPair::swapped`: the
//!   gear as the pinion), a contact at s on the pair's line is at
//!   T1T2 - s: pinion and gear exchange their radii of curvature and surface
//!   speeds, and the contact runs from the gear's root to its tip when the
//!   pair's contact runs from the pinion's tip to its root. The tooth pass
//!   of the gear-driven contact history is the ordinary pass of the
//!   exchanged pair (`mesh::damping`).

use super::GearPair;

impl GearPair {
    /// The pair with pinion and gear exchanged (F2): the same line of action
    /// seen from the gear, so that positions become T1T2 - s. The start and
    /// end of the path are computed from the tips as `GearPair::new` does
    /// (s_A = T1T2 - sqrt(r_a2^2 - r_b2^2), s_E = sqrt(r_a1^2 - r_b1^2)), so
    /// a pair that is its own exchange (equal gears) compares equal,
    /// bit for bit, to its `swapped()`.
    pub fn swapped(&self) -> GearPair {
        let t1t2 = self.line_of_action_length;
        let (pinion, gear) = (self.gear, self.pinion);
        let sap = t1t2 - gear.tip_roll_length;
        let pinion_tip = pinion.tip_roll_length;
        GearPair {
            pinion,
            gear,
            sap,
            lpstc: pinion_tip - self.base_pitch,
            pitch_point: pinion.base_radius * self.operating_pressure_angle.tan(),
            hpstc: sap + self.base_pitch,
            pinion_tip,
            ..self.clone()
        }
    }

    /// c_B of (F1) in \[0, p_b): the back flanks at the drive flanks' mesh
    /// phase x are in the configuration of the drive flanks at phase
    /// c_B - x \[m\].
    pub fn back_flank_phase(&self) -> f64 {
        let cos_phi = self.operating_pressure_angle.cos();
        let rw1 = self.pinion.base_radius / cos_phi;
        // r_b1 t_w1 = s_w1 r_b1 / r_w1 = s_w1 cos(phi).
        let thickness = self.pinion.thickness_at(rw1) * cos_phi;
        let c = 2.0 * (self.pitch_point - self.sap) + thickness;
        wrap_phase(c, self.base_pitch)
    }
}

/// The phase c - x of the back flanks at the drive flanks' phase `x` (F1),
/// in \[0, p_b\] (x <= c: c - x; x > c: c + (p_b - x)): the one expression
/// for it, so that a knot inserted at it into the drive flanks' table and
/// the back flanks' table (`dynamics::flanks::Mirror`) agree bit for bit.
pub fn mirror_phase(c: f64, x: f64, period: f64) -> f64 {
    if x <= c {
        c - x
    } else {
        (c + (period - x)).min(period)
    }
}

/// `x` reduced into \[0, period).
pub fn wrap_phase(x: f64, period: f64) -> f64 {
    let r = x.rem_euclid(period);
    if r >= period { 0.0 } else { r }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gear::involute;
    use crate::model::params::ModelParameters;

    /// A 23/47 pair of module 4 (standard proportions, 40/60 mm bores).
    fn pair_23_47() -> GearPair {
        let m = 4.0e-3;
        let (z1, z2) = (23, 47);
        let (d1, d2) = (m * z1 as f64, m * z2 as f64);
        let p = ModelParameters {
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
            ..ModelParameters::default()
        };
        GearPair::new(&p).unwrap()
    }

    /// The exchange is an involution, and the example (equal gears) is its
    /// own exchange, bit for bit.
    #[test]
    fn swapping_twice_is_the_identity_and_the_example_is_symmetric() {
        let g = GearPair::new(&ModelParameters::default()).unwrap();
        assert_eq!(g.swapped(), g);
        let h = pair_23_47();
        let s = h.swapped();
        assert_ne!(s, h);
        assert_eq!(s.pinion.teeth, 47);
        // Positions map to T1T2 - s: the SAP of one is T1T2 minus the tip of
        // the other (1e-15 m round-off), and the pitch point likewise.
        let t = h.line_of_action_length;
        assert!((s.sap - (t - h.pinion_tip)).abs() < 1e-15);
        assert!((s.pinion_tip - (t - h.sap)).abs() < 1e-15);
        assert!((s.pitch_point - (t - h.pitch_point)).abs() < 1e-15);
        let back = s.swapped();
        assert!((back.sap - h.sap).abs() < 1e-15 && back.pinion == h.pinion);
    }

    /// Point of the involute flank of a pinion tooth centred at angle
    /// `gamma` (counter-clockwise from the line of centres, +y), on the
    /// clockwise (`side` = -1) or counter-clockwise (+1) side, at radius r:
    /// polar angle gamma + side (theta_b - inv(alpha_r)) (G6).
    fn flank_point(g: &GearPair, gamma: f64, side: f64, r: f64) -> (f64, f64) {
        let p = &g.pinion;
        let alpha = (p.base_radius / r).acos();
        let theta = gamma + side * (p.base_half_angle - involute(alpha));
        (-r * theta.sin(), r * theta.cos())
    }

    /// Position along a line of action (tangent to the pinion base circle at
    /// T, direction d) where the flank meets it: bisection on the radius of
    /// the signed distance of the flank point from the line.
    fn contact_on_line(g: &GearPair, gamma: f64, side: f64, t: (f64, f64), d: (f64, f64)) -> f64 {
        let dist = |r: f64| {
            let (x, y) = flank_point(g, gamma, side, r);
            d.0 * (y - t.1) - d.1 * (x - t.0)
        };
        let (mut lo, mut hi) = (
            g.pinion.base_radius * (1.0 + 1e-12),
            2.0 * g.pinion.outside_radius,
        );
        assert!(dist(lo) * dist(hi) < 0.0, "no crossing");
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if dist(lo) * dist(mid) <= 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        let (x, y) = flank_point(g, gamma, side, 0.5 * (lo + hi));
        d.0 * (x - t.0) + d.1 * (y - t.1)
    }

    /// (F1) against the involutes themselves. The drive line LOA_A touches
    /// the pinion base circle at T = r_b1 (-sin phi, cos phi) (direction
    /// (cos phi, sin phi), through the pitch point on +y), the back line is
    /// its mirror. For pinion teeth at several angles, the contact of the
    /// clockwise flank with LOA_A and of the counter-clockwise flank with
    /// LOA_B (found by bisection on the involute, not from the string
    /// construction of (F1)):
    /// - add up to 2 s_P + s_w1 cos(phi) (1e-12 m, the bisection's round-off);
    /// - move by -/+ r_b1 per radian of pinion rotation (the forward
    ///   direction, clockwise, advances the drive contact);
    /// - the back contact is at s_A + (c_B - x) modulo p_b when the drive
    ///   contact is at s_A + x (`back_flank_phase`).
    #[test]
    fn back_flank_phase_follows_from_the_involutes() {
        for g in [
            GearPair::new(&ModelParameters::default()).unwrap(),
            pair_23_47(),
        ] {
            let (rb, phi) = (g.pinion.base_radius, g.operating_pressure_angle);
            let ta = (-rb * phi.sin(), rb * phi.cos());
            let da = (phi.cos(), phi.sin());
            let tb = (rb * phi.sin(), rb * phi.cos());
            let db = (-phi.cos(), phi.sin());
            let rw = rb / phi.cos();
            let sum = 2.0 * g.pitch_point + g.pinion.thickness_at(rw) * phi.cos();
            let c_b = g.back_flank_phase();
            let pb = g.base_pitch;
            let mut previous: Option<(f64, f64, f64)> = None;
            for k in 0..7 {
                let gamma = -0.05 + 0.016 * k as f64;
                let a = contact_on_line(&g, gamma, -1.0, ta, da);
                let b = contact_on_line(&g, gamma, 1.0, tb, db);
                assert!((a + b - sum).abs() < 1e-12, "sum {} vs {sum}", a + b);
                if let Some((g0, a0, b0)) = previous {
                    let turn = gamma - g0;
                    assert!((a - a0 + rb * turn).abs() < 1e-12, "drive rate");
                    assert!((b - b0 - rb * turn).abs() < 1e-12, "back rate");
                }
                previous = Some((gamma, a, b));
                let x = wrap_phase(a - g.sap, pb);
                let expected = g.sap + wrap_phase(c_b - x, pb);
                let off = wrap_phase(b - expected + 0.5 * pb, pb) - 0.5 * pb;
                assert!(
                    off.abs() < 1e-12,
                    "back contact {b} vs {expected} (mod p_b)"
                );
            }
        }
    }
}
