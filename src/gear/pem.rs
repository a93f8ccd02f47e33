//! Tooth compliance on the real, rack-generated tooth (the FMU's PEM;
//! docs/stiffness.md): beam, body and contact terms per tooth, and the
//! cross-compliance that couples two loaded teeth of one gear through its body.
//!
//! All compliances here are per unit face width, in m^2/N (m of deflection
//! per N/m of line load), measured along the load line (the LOA).
//!
//! - (R1) contact point and load angle: stiffness.rs P1 (roll length l,
//!   y_c, x_c, beta = tan(alpha_c) - theta_b).
//! - (R2) beam (bending, shear, axial compression) of the tooth clamped at
//!   the root circle: stiffness.rs P2-P4 (Yang and Lin 1987, Tian 2004),
//!   integrated over the real section: the trochoid fillet from the root
//!   point to the form circle (tooth_form.rs T3-T4, parametrised by the roll
//!   angle phi, dy = y'(phi) dphi) and the involute from the form circle to
//!   the contact point. Plane strain in bending and compression
//!   (E' = E / (1 - nu^2)), G = E / (2 (1 + nu)) in shear, Timoshenko's
//!   factor 1.2 for the rectangular section. Nothing is fitted to the FE
//!   reference (docs/stiffness.md states where this beam differs from it).
//! - (R3) body (fillet foundation + rim + web), Sainsot, Velex and Duverger,
//!   J. Mech. Des. 126(4):748 (2004), stiffness.rs P5, with the real tooth's
//!   theta_f = phi_root (tooth_form.rs T5) and u_f measured from the root
//!   circle to the crossing of the load line with the centre line.
//!   Sainsot's formula models the body as an elastic ring on the bore
//!   (h_f = r_f / r_int), i.e. a **fixed bore** (`BoreCondition::Fixed`);
//!   the FE reference (bore fixed) reproduces it within 3.5 % on its own
//!   geometry (docs/stiffness.md).
//! - (R4) web torsion of the solid disk between the bore and the root circle
//!   (plane annulus in torsion, tau = T / (2 pi r^2), Timoshenko and
//!   Goodier, Theory of Elasticity, 3rd ed., sec. 32):
//!   c_w = r_b^2 / (4 pi G) (1/r_int^2 - 1/r_f^2). Part of R3 for a fixed
//!   bore; `BoreCondition::Rim` subtracts it (deflections against the rim).
//! - (R5) contact, Weber's formula for one body (Weber 1949; Weber and
//!   Banaschek 1953; as used in DIN 3990 background and e.g. Cornell, J.
//!   Mech. Des. 103:447, 1981), the approach of the contact to a point at
//!   depth h below it along the load line:
//!   c_c = 2 (1 - nu^2) / (pi E) [ln(2 h / a) - nu / (2 (1 - nu))],
//!   a = sqrt(4 w R / (pi E*)) the Hertz half-width at line load w (R the
//!   reduced radius, E* = E / (2 (1 - nu^2)) for two steel bodies). h is the
//!   distance from the contact to the tooth centre line along the load line,
//!   h = x_c / cos(beta): the point where the beam deflection (R2) is
//!   measured, so beam and contact add without overlap. Load-dependent:
//!   the pair's deflection is nonlinear in its load (load_distribution.rs L6).
//! - (R6) coupling of two loaded teeth A, B of one gear, k pitches apart:
//!   the body deflection that tooth B's load point sees from a unit load on
//!   tooth A. The tooth base is a rigid strip footing of half-width
//!   a_f = r_f theta_f on the body; on an elastic half-plane (plane strain,
//!   Johnson, Contact Mechanics, 1985, secs. 2.8 and 5.2) a footing moved
//!   by a force Q displaces a surface point at distance d from its centre by
//!   k_0 Q acosh(d / a_f) less than itself (k_0 = 2 (1 - nu^2) / (pi E)),
//!   and a footing tilted by a moment M (tilt 2 k_0 M / a_f^2) turns the
//!   surface at distance d by k_0 M / d^2 the opposite way. So
//!   `c_AB = (c_body,A + c_body,B)/2 - k_0 \[F_AB acosh(d / a_f) + M_AB (2 / a_f^2 + 1 / d^2)\]`,
//!   `F_AB = cos b_A cos b_B + sin b_A sin b_B`, `M_AB = (u_A cos b_A)(u_B cos b_B)`,
//!   with d = 2 r_f sin(k pi / z) the chord between the two tooth bases and
//!   the loads' force components (cos b, sin b) and moment arms u. The
//!   body term (R3) supplies the part that both teeth share (the ring and,
//!   for a fixed bore, the web torsion R4, the same for every tooth); the
//!   half-plane kernels remove the part that stays local to the loaded
//!   tooth. The tangential-normal coupling of the half-plane (the (1 - 2 nu)
//!   step) is left out: it is antisymmetric between the two neighbours.
//!   Clamped at zero.

use super::GearPair;
use super::geometry::{Gear, involute};
use super::tooth_form::{ToothForm, involute_point};
use crate::model::params::BoreCondition;
use crate::numerics::quadrature::gauss_legendre;
use std::f64::consts::PI;

/// Gauss-Legendre points per integration segment (25: an engineering choice for the PEM integrals; the sampling study is in docs/load_distribution.md).
pub const GAUSS_POINTS: usize = 25;

/// Timoshenko shear correction factor of a rectangular section, 1.2
/// (stiffness.rs P3).
pub(crate) const SHEAR_FACTOR: f64 = 1.2;

/// Sainsot et al. (2004) coefficients A..F of L*, M*, P*, Q* (stiffness.rs
/// P5, R3 here), as tabulated in docs/model.md sec. 5.1 (verified there
/// against three independent codes). The simple PEM of stiffness.rs uses
/// the same body term.
const SAINSOT: [[f64; 6]; 4] = [
    [-5.574e-5, -1.9986e-3, -2.3015e-4, 4.7702e-3, 0.0271, 6.8045],
    [60.111e-5, 28.100e-3, -83.431e-4, -9.9256e-3, 0.1624, 0.9086],
    [-50.952e-5, 185.50e-3, 0.0538e-4, 53.300e-3, 0.2895, 0.9236],
    [
        -6.2042e-5, 9.0889e-3, -4.0964e-4, 7.8297e-3, -0.1472, 0.6904,
    ],
];

/// Sainsot L*, M*, P*, Q* at h_f = r_f / r_int and theta_f \[rad\]
/// (stiffness.rs P5).
pub fn sainsot_coefficients(h_f: f64, theta_f: f64) -> [f64; 4] {
    SAINSOT.map(|[a, b, c, d, e, f]| {
        a / (theta_f * theta_f) + b * h_f * h_f + c * h_f / theta_f + d / theta_f + e * h_f + f
    })
}

/// Gauss-Legendre segments over the fillet (R2): the integrand varies fastest
/// near the root point; 4 x 25 points change the pitch-point beam term by
/// < 1e-9 relative against 8 x 25 (test `beam_integral_is_converged`).
pub const FILLET_SEGMENTS: usize = 4;
/// Gauss-Legendre segments over the involute part (R2).
pub const INVOLUTE_SEGMENTS: usize = 2;

/// Terms of one tooth loaded at one position, per unit face width \[m^2/N\]
/// (compliances) and the load geometry the contact and coupling need.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ToothTerms {
    pub bending: f64,
    pub shear: f64,
    pub axial: f64,
    /// Body term R3 (includes the web torsion for a fixed bore).
    pub body: f64,
    /// Web torsion R4 \[m^2/N\] (for reports; inside `body` for a fixed bore).
    pub web_torsion: f64,
    /// Weber depth h = x_c / cos(beta) (R5) \[m\].
    pub weber_depth: f64,
    /// Load angle beta (R1) \[rad\].
    pub load_angle: f64,
    /// u_f: root circle to the load line's crossing of the centre line \[m\].
    pub load_arm: f64,
    /// Radius of the contact point \[m\].
    pub contact_radius: f64,
}

impl ToothTerms {
    /// Tooth beam: bending + shear + axial (R2).
    pub fn beam(&self) -> f64 {
        self.bending + self.shear + self.axial
    }
    /// Structural compliance = body + beam (no contact near-field).
    pub fn structural(&self) -> f64 {
        self.beam() + self.body
    }
}

/// Hertz half-width of a line contact, a = sqrt(4 w R / (pi E*)) \[m\]
/// (kinematics.rs K5), E* = E / (2 (1 - nu^2)), w line load \[N/m\].
pub fn hertz_half_width(line_load: f64, reduced_radius: f64, youngs: f64, poisson: f64) -> f64 {
    let e_star = youngs / (2.0 * (1.0 - poisson * poisson));
    (4.0 * line_load * reduced_radius / (PI * e_star)).sqrt()
}

/// Weber's contact compliance of one body (R5) per unit width \[m^2/N\].
pub fn weber_compliance(depth: f64, half_width: f64, youngs: f64, poisson: f64) -> f64 {
    2.0 * (1.0 - poisson * poisson) / (PI * youngs)
        * ((2.0 * depth / half_width).ln() - poisson / (2.0 * (1.0 - poisson)))
}

/// Web torsion of the disk between bore and root (R4) per unit width \[m^2/N\].
pub fn web_torsion(
    base_radius: f64,
    bore_radius: f64,
    root_radius: f64,
    shear_modulus: f64,
) -> f64 {
    base_radius * base_radius / (4.0 * PI * shear_modulus)
        * (1.0 / (bore_radius * bore_radius) - 1.0 / (root_radius * root_radius))
}

/// The refined PEM of one material and bore condition.
#[derive(Clone, Debug)]
pub struct GeneratedToothPem {
    youngs: f64,
    poisson: f64,
    tooth_modulus: f64,
    shear_modulus: f64,
    bore: BoreCondition,
    nodes: Vec<f64>,
    weights: Vec<f64>,
}

impl GeneratedToothPem {
    pub fn new(gears: &GearPair, bore: BoreCondition) -> Self {
        let (e, nu) = (gears.youngs_modulus, gears.poisson_ratio);
        let (nodes, weights) = gauss_legendre(GAUSS_POINTS);
        GeneratedToothPem {
            youngs: e,
            poisson: nu,
            tooth_modulus: e / (1.0 - nu * nu),
            shear_modulus: e / (2.0 * (1.0 + nu)),
            bore,
            nodes,
            weights,
        }
    }

    /// Integrates f over [a, b] in `segments` Gauss-Legendre segments.
    fn integrate(&self, a: f64, b: f64, segments: usize, mut f: impl FnMut(f64, f64)) {
        let h = (b - a) / segments as f64;
        for k in 0..segments {
            let lo = a + h * k as f64;
            let (half, mid) = (0.5 * h, lo + 0.5 * h);
            for (t, w) in self.nodes.iter().zip(&self.weights) {
                f(mid + half * t, w * half);
            }
        }
    }

    /// Terms of one tooth of gear `g` loaded at roll length `l` (R1-R4),
    /// with `fillet_segments` segments over the fillet.
    pub fn tooth_with(&self, g: &Gear, l: f64, fillet_segments: usize) -> ToothTerms {
        let rb = g.base_radius;
        let theta_b = g.base_half_angle;
        // (R1)
        let alpha_c = (l / rb).atan();
        let r_c = rb.hypot(l);
        let psi_c = theta_b - involute(alpha_c);
        let (y_c, x_c) = (r_c * psi_c.cos(), r_c * psi_c.sin());
        let beta = alpha_c - psi_c;
        let (cb, sb) = (beta.cos(), beta.sin());
        let (et, gs) = (self.tooth_modulus, self.shear_modulus);
        let mut out = ToothTerms {
            weber_depth: x_c / cb,
            load_angle: beta,
            contact_radius: r_c,
            ..Default::default()
        };
        // Section (half thickness x at height y) times dy: P2-P4 per unit width.
        let mut add = |x: f64, y: f64, dy: f64| {
            let area = 2.0 * x;
            let inertia = (2.0 * x).powi(3) / 12.0;
            let arm = cb * (y_c - y) - x_c * sb;
            out.bending += arm * arm / (et * inertia) * dy;
            out.shear += SHEAR_FACTOR * cb * cb / (gs * area) * dy;
            out.axial += sb * sb / (et * area) * dy;
        };
        // (R2) fillet, then involute from the form circle to the contact.
        let form = ToothForm::of(g);
        self.integrate(
            form.root_angle,
            form.form_angle,
            fillet_segments,
            |phi, w| {
                let p = form.fillet(phi);
                add(p.x, p.y, p.dy * w);
            },
        );
        let alpha_f = (rb / form.form_radius()).min(1.0).acos();
        self.integrate(alpha_f, alpha_c, INVOLUTE_SEGMENTS, |alpha, w| {
            let p = involute_point(g, alpha);
            add(p.x, p.y, p.dy * w);
        });
        // (R3) Sainsot with the real theta_f.
        let rf = g.root_radius;
        let theta_f = form.root_angle;
        let u_f = y_c - x_c * beta.tan() - rf;
        let c = sainsot_coefficients(rf / g.bore_radius, theta_f);
        let ratio = u_f / (2.0 * rf * theta_f);
        let sainsot = cb * cb / et
            * (c[0] * ratio * ratio + c[1] * ratio + c[2] * (1.0 + c[3] * beta.tan().powi(2)));
        out.web_torsion = web_torsion(rb, g.bore_radius, rf, gs);
        out.body = match self.bore {
            BoreCondition::Fixed => sainsot,
            BoreCondition::Rim => sainsot - out.web_torsion,
        };
        out.load_arm = u_f;
        out
    }

    /// Terms of one tooth (R1-R4) with the default fillet segments.
    pub fn tooth(&self, g: &Gear, l: f64) -> ToothTerms {
        self.tooth_with(g, l, FILLET_SEGMENTS)
    }

    /// Both teeth at contact position s from T1 (the gear at T1T2 - s).
    pub fn pair(&self, gears: &GearPair, s: f64) -> PairTerms {
        let t1t2 = gears.line_of_action_length;
        PairTerms {
            pinion: self.tooth(&gears.pinion, s),
            gear: self.tooth(&gears.gear, t1t2 - s),
            reduced_radius: s * (t1t2 - s) / t1t2,
            youngs: self.youngs,
            poisson: self.poisson,
        }
    }

    /// Weber contact compliance of one tooth (R5) at line load w \[N/m\].
    pub fn contact(&self, terms: &ToothTerms, reduced_radius: f64, line_load: f64) -> f64 {
        let a = hertz_half_width(line_load, reduced_radius, self.youngs, self.poisson);
        weber_compliance(terms.weber_depth, a, self.youngs, self.poisson)
    }
}

/// Both teeth of a pair at one position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairTerms {
    pub pinion: ToothTerms,
    pub gear: ToothTerms,
    /// Reduced radius of curvature R1 R2 / (R1 + R2) \[m\].
    pub reduced_radius: f64,
    youngs: f64,
    poisson: f64,
}

impl PairTerms {
    /// Contact term of each tooth (R5) at line load w \[N/m\].
    pub fn contact(&self, line_load: f64) -> [f64; 2] {
        let a = hertz_half_width(line_load, self.reduced_radius, self.youngs, self.poisson);
        [self.pinion, self.gear]
            .map(|t| weber_compliance(t.weber_depth, a, self.youngs, self.poisson))
    }

    /// Pair compliance = both teeth's structural + contact terms at line load w \[m^2/N\].
    pub fn compliance(&self, line_load: f64) -> f64 {
        let [c1, c2] = self.contact(line_load);
        self.pinion.structural() + self.gear.structural() + c1 + c2
    }
}

/// Load geometry of one tooth for the coupling (R6).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FoundationLoad {
    /// Body term \[m^2/N\].
    pub body: f64,
    pub cos_beta: f64,
    pub sin_beta: f64,
    /// u_f \[m\].
    pub arm: f64,
}

impl FoundationLoad {
    pub fn of(t: &ToothTerms) -> Self {
        FoundationLoad {
            body: t.body,
            cos_beta: t.load_angle.cos(),
            sin_beta: t.load_angle.sin(),
            arm: t.load_arm,
        }
    }

    /// Linear interpolation between two positions.
    pub fn lerp(&self, other: &Self, f: f64) -> Self {
        let l = |a: f64, b: f64| a + f * (b - a);
        FoundationLoad {
            body: l(self.body, other.body),
            cos_beta: l(self.cos_beta, other.cos_beta),
            sin_beta: l(self.sin_beta, other.sin_beta),
            arm: l(self.arm, other.arm),
        }
    }
}

/// Body of one gear for the coupling (R6): footing half-width a_f = r_f theta_f,
/// root radius, tooth count and material.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyCoupling {
    pub footing_half_width: f64,
    pub root_radius: f64,
    pub teeth: i32,
    pub youngs: f64,
    pub poisson: f64,
}

impl BodyCoupling {
    pub fn of(g: &Gear, youngs: f64, poisson: f64) -> Self {
        BodyCoupling {
            footing_half_width: g.root_radius * ToothForm::of(g).root_angle,
            root_radius: g.root_radius,
            teeth: g.teeth,
            youngs,
            poisson,
        }
    }

    /// Cross-compliance (R6) of two teeth `pitches` apart \[m^2/N\].
    pub fn cross(&self, a: &FoundationLoad, b: &FoundationLoad, pitches: usize) -> f64 {
        if pitches == 0 {
            return a.body;
        }
        let k0 = 2.0 * (1.0 - self.poisson * self.poisson) / (PI * self.youngs);
        let af = self.footing_half_width;
        let d = 2.0 * self.root_radius * (pitches as f64 * PI / self.teeth as f64).sin();
        let force = (a.cos_beta * b.cos_beta + a.sin_beta * b.sin_beta) * (d / af).max(1.0).acosh();
        let moment = a.arm * a.cos_beta * b.arm * b.cos_beta * (2.0 / (af * af) + 1.0 / (d * d));
        (0.5 * (a.body + b.body) - k0 * (force + moment)).max(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::params::ModelParameters;

    /// Doubling the fillet segments changes the beam term at the pitch point
    /// by < 1e-9 (relative): the integral is converged.
    #[test]
    fn beam_integral_is_converged() {
        let g = GearPair::new(&ModelParameters::default()).unwrap();
        let pem = GeneratedToothPem::new(&g, BoreCondition::Fixed);
        let l = g.pitch_point;
        let a = pem.tooth_with(&g.pinion, l, FILLET_SEGMENTS).beam();
        let b = pem.tooth_with(&g.pinion, l, 2 * FILLET_SEGMENTS).beam();
        assert!((a / b - 1.0).abs() < 1e-9, "{a} vs {b}");
    }

    /// R4 for the example: r_b = 70.477 mm, r_int = 25 mm, r_f = 70 mm,
    /// G = 79.6 GPa: 0.0069 um/(N/mm), the analytic value in the FE
    /// reference (docs/stiffness.md), 2 digits.
    #[test]
    fn web_torsion_of_the_example() {
        let g = 207e9 / 2.6;
        let c = web_torsion(70.4769e-3, 25e-3, 70e-3, g) / 1e-9;
        assert!((c - 0.0069).abs() < 0.00005, "{c}");
    }

    /// Weber (R5) at the pitch point under 200 N/mm: FE reference 0.0087
    /// um/(N/mm) with the same formula (docs/stiffness.md), 2 % (its rounding
    /// and the reference's depth h, which is not stated to more digits).
    #[test]
    fn weber_at_the_pitch_point() {
        let g = GearPair::new(&ModelParameters::default()).unwrap();
        let pem = GeneratedToothPem::new(&g, BoreCondition::Fixed);
        let pair = pem.pair(&g, g.pitch_point);
        let [c1, c2] = pair.contact(200e3);
        assert!((c1 / 1e-9 / 0.0087 - 1.0).abs() < 0.02, "{}", c1 / 1e-9);
        assert!((c1 - c2).abs() < 1e-15);
    }

    /// Rim reference = fixed bore minus the web torsion.
    #[test]
    fn rim_condition_drops_the_web_torsion() {
        let g = GearPair::new(&ModelParameters::default()).unwrap();
        let fixed =
            GeneratedToothPem::new(&g, BoreCondition::Fixed).tooth(&g.pinion, g.pitch_point);
        let rim = GeneratedToothPem::new(&g, BoreCondition::Rim).tooth(&g.pinion, g.pitch_point);
        assert!((fixed.body - rim.body - fixed.web_torsion).abs() < 1e-18);
    }
}
