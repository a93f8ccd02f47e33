//! Tooth-pair stiffness versus contact position (docs/model.md sec. 5):
//! the potential energy method (PEM) and ISO 6336-1 method B.
//!
//! ## Simple potential energy method (`stiffnessModel = 2`; the FMU default is pem.rs)
//!
//! (docs/model.md sec. 5.1)
//!
//! A tooth is a cantilever on the tooth centre line, coordinate y from the
//! gear centre, half thickness x(y), face width L, area A = 2 x L, second
//! moment I = (2x)^3 L / 12. The normal load F acts along the LOA at the
//! contact point (x_c, y_c) on the involute:
//!
//! - (P1) contact point at roll length l (this gear's distance from its own
//!   tangency point along the LOA): r_c = sqrt(r_b^2 + l^2),
//!   alpha_c = atan(l / r_b), psi_c = theta_b - inv(alpha_c),
//!   y_c = r_c cos(psi_c), x_c = r_c sin(psi_c); load angle to the normal of
//!   the centre line beta = alpha_c - psi_c = tan(alpha_c) - theta_b.
//! - (P2) bending 1/k_b = int [cos(beta)(y_c - y) - x_c sin(beta)]^2 / (E_t I) dy
//! - (P3) shear 1/k_s = int 1.2 cos^2(beta) / (G A) dy, G = E / (2 (1 + nu))
//! - (P4) axial compression 1/k_a = int sin^2(beta) / (E_t A) dy
//!   (integrals from the root circle to the contact point; Yang and Lin
//!   1987, Tian 2004)
//! - (P5) fillet foundation (Sainsot, Velex and Duverger, J. Mech. Des.
//!   126(4):748, 2004):
//!   1/k_f = cos^2(beta)/(E_t L) [L*(u_f/S_f)^2 + M*(u_f/S_f) + P*(1 + Q* tan^2(beta))],
//!   u_f = y_c - x_c tan(beta) - r_f (root circle to the crossing of the load
//!   line with the centre line), S_f = 2 r_f theta_f, and for
//!   X* in {L*, M*, P*, Q*}: X* = A/theta_f^2 + B h_f^2 + C h_f/theta_f + D/theta_f + E h_f + F
//!   with h_f = r_f / r_int and theta_f the half tooth angle at the root circle.
//! - (P6) Hertz (Yang and Sun 1985): 1/k_h = 4 (1 - nu^2) / (pi E L),
//!   constant along the path (a linearised line contact).
//! - (P7) pair: 1/k_pair(s) = 1/k_h + sum over both teeth of
//!   (1/k_b + 1/k_s + 1/k_a + 1/k_f), the gear tooth at roll length T1T2 - s.
//!
//! **Gear body and state of stress (choices).** Each gear is a solid disk
//! with a bore of radius r_int (params.bore_diameter); the bore enters only
//! through h_f in (P5). The tooth is taken in **plane strain**,
//! E_t = E / (1 - nu^2), because the face is wide: b / m = 6.7 and b is
//! about 4 tooth thicknesses for the example. The usual switch between plane
//! stress and plane strain in the PEM literature is a face width that is large
//! compared with the tooth thickness (Chen and Shao 2011 and others; this is
//! recalled, not checked against the papers). `PlaneState::Stress` is kept for
//! comparison: it reproduces the "simple PEM" of docs/validation.md sec. 2 to 0.3 %.
//! G stays E / (2 (1 + nu)) in both states.
//!
//! **Root below the base circle (choice).** When r_f < r_b (the example:
//! r_f = 70 mm < r_b = 70.48 mm) the flank between the root and the base
//! circle is taken **radial** (x = y tan(theta_b)), so theta_f = theta_b
//! (the "simple PEM" of docs/validation.md sec. 2). The rack-generated trochoidal
//! fillet would add a little material at the root; the radial flank is the
//! simpler, slightly softer choice and brackets the result together with
//! ISO (see docs/load_distribution.md). When r_f > r_b the integration starts
//! at the root circle on the involute and theta_f = theta_b - inv(acos(r_b/r_f)).
//!
//! Integration: Gauss-Legendre, `GAUSS_POINTS` per segment (radial root part
//! and involute part).
//!
//! ## ISO 6336-1:2019 method B (docs/model.md sec. 5.2, docs/validation.md sec. 2)
//!
//! - (I1) q' = C1 + C2/z_n1 + C3/z_n2 + C4 x1 + C5 x1/z_n1 + C6 x2 + C7 x2/z_n2 + C8 x1^2 + C9 x2^2
//!   \[mm um / N\], c'_th = 1/q', z_n = z for spur gears
//! - (I2) c' = c'_th C_M C_R C_B cos(beta), C_M = 0.8, C_R = 1 (solid disks), beta = 0
//! - (I3) C_B = [1 + 0.5 (1.2 - h_fP/m)] [1 - 0.02 (20 deg - alpha_Pn)], mean of both gears
//! - (I4) c_gamma_alpha = c' (0.75 eps + 0.25)
//!
//! The ISO low-load correction (c' scaled by (F_t/b / 100 N/mm)^0.25 below
//! 100 N/mm) is NOT applied: its form is a recollection, not checked in the
//! standard (docs/model.md sec. 5.2).

use super::GearPair;
use super::geometry::{Gear, involute};
use super::pem::{
    BodyCoupling, FoundationLoad, GAUSS_POINTS, GeneratedToothPem, SHEAR_FACTOR, hertz_half_width,
    sainsot_coefficients, weber_compliance,
};
use crate::model::params::BoreCondition;
use crate::numerics::quadrature::gauss_legendre;

/// ISO 6336-1 method B coefficients C1..C9 of q' (I1), \[mm um / N\].
const ISO_Q_COEFFICIENTS: [f64; 9] = [
    0.04723, 0.15551, 0.25791, -0.00635, -0.11654, -0.00193, -0.24188, 0.00529, 0.00182,
];

/// ISO 6336-1 theoretical-to-real correction C_M = 0.8 (I2).
const ISO_CM: f64 = 0.8;
/// ISO 6336-1 gear blank factor C_R = 1 for solid disk gears (I2).
const ISO_CR: f64 = 1.0;
/// ISO reference dedendum factor 1.2 in C_B (I3).
const ISO_CB_DEDENDUM_REF: f64 = 1.2;
/// ISO slope 0.5 of C_B in the dedendum (I3).
const ISO_CB_DEDENDUM_SLOPE: f64 = 0.5;
/// ISO slope 0.02 per degree of C_B in the pressure angle (I3).
const ISO_CB_ANGLE_SLOPE: f64 = 0.02;
/// ISO reference pressure angle 20 deg in C_B (I3).
const ISO_CB_ANGLE_REF_DEG: f64 = 20.0;
/// c_gamma_alpha = c' (0.75 eps + 0.25) (I4).
const ISO_MESH_SLOPE: f64 = 0.75;
const ISO_MESH_OFFSET: f64 = 0.25;
/// 1 N/(mm um) = 1e9 N/m^2 (ISO stiffness per face width to SI).
const N_PER_MM_UM: f64 = 1.0e9;

/// Compliance contributions of one tooth loaded at one position \[m/N\]
/// (for the whole face width).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ToothCompliance {
    pub bending: f64,
    pub shear: f64,
    pub axial: f64,
    pub fillet: f64,
}

impl ToothCompliance {
    pub fn total(&self) -> f64 {
        self.bending + self.shear + self.axial + self.fillet
    }
}

/// Compliance of a tooth pair at one contact position, split by mechanism \[m/N\].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PairCompliance {
    pub pinion: ToothCompliance,
    pub gear: ToothCompliance,
    pub hertz: f64,
}

impl PairCompliance {
    /// 1/k_pair (P7) \[m/N\].
    pub fn total(&self) -> f64 {
        self.pinion.total() + self.gear.total() + self.hertz
    }
}

/// State of stress of the tooth slices (see the module doc).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlaneState {
    /// E_t = E (thin disks).
    Stress,
    /// E_t = E / (1 - nu^2) (wide faces; the default).
    Strain,
}

/// Tooth beam integrator of the PEM for a given material and face width.
#[derive(Clone, Debug)]
pub struct PotentialEnergyModel {
    /// E_t: plane-strain modulus E / (1 - nu^2) \[Pa\].
    tooth_modulus: f64,
    shear_modulus: f64,
    face_width: f64,
    /// Hertz compliance 1/k_h (P6) \[m/N\].
    hertz: f64,
    nodes: Vec<f64>,
    weights: Vec<f64>,
}

impl PotentialEnergyModel {
    /// The simple PEM as `stiffnessModel = 2` uses it: plane strain (module doc).
    pub fn new(gears: &GearPair) -> Self {
        Self::with_plane_state(gears, PlaneState::Strain)
    }

    pub fn with_plane_state(gears: &GearPair, state: PlaneState) -> Self {
        let (e, nu, l) = (gears.youngs_modulus, gears.poisson_ratio, gears.face_width);
        let (nodes, weights) = gauss_legendre(GAUSS_POINTS);
        let tooth_modulus = match state {
            PlaneState::Stress => e,
            PlaneState::Strain => e / (1.0 - nu * nu),
        };
        PotentialEnergyModel {
            tooth_modulus,
            shear_modulus: e / (2.0 * (1.0 + nu)),
            face_width: l,
            hertz: hertz_compliance(e, nu, l),
            nodes,
            weights,
        }
    }

    /// Compliance of one tooth loaded at roll length `l` \[m\] (P1-P5).
    pub fn tooth(&self, g: &Gear, l: f64) -> ToothCompliance {
        let rb = g.base_radius;
        let theta_b = g.base_half_angle;
        // (P1) contact point and load angle.
        let alpha_c = (l / rb).atan();
        let r_c = rb.hypot(l);
        let psi_c = theta_b - involute(alpha_c);
        let (y_c, x_c) = (r_c * psi_c.cos(), r_c * psi_c.sin());
        let beta = alpha_c - psi_c;
        let (cb, sb) = (beta.cos(), beta.sin());
        let (et, gs, lw) = (self.tooth_modulus, self.shear_modulus, self.face_width);
        let mut out = ToothCompliance::default();
        // Integrand at a section (y, half thickness x), times dy.
        let mut add = |y: f64, x: f64, dy: f64| {
            let area = 2.0 * x * lw;
            // rectangular section I = (2x)^3 L / 12 (module doc)
            let inertia = (2.0 * x).powi(3) * lw / 12.0;
            let arm = cb * (y_c - y) - x_c * sb;
            out.bending += arm * arm / (et * inertia) * dy;
            out.shear += SHEAR_FACTOR * cb * cb / (gs * area) * dy;
            out.axial += sb * sb / (et * area) * dy;
        };
        let rf = g.root_radius;
        // Segment 1: radial flank from the root circle to the base circle.
        let (alpha_start, theta_f) = if rf < rb {
            let (y0, y1) = (rf * theta_b.cos(), rb * theta_b.cos());
            let (half, mid) = (0.5 * (y1 - y0), 0.5 * (y1 + y0));
            for (t, w) in self.nodes.iter().zip(&self.weights) {
                let y = mid + half * t;
                add(y, y * theta_b.tan(), w * half);
            }
            (0.0, theta_b)
        } else {
            let a = (rb / rf).acos();
            (a, theta_b - involute(a))
        };
        // Segment 2: involute from alpha_start to alpha_c, parametrised by the
        // profile pressure angle alpha: r = r_b / cos(alpha), psi = theta_b - inv(alpha),
        // dy/dalpha = (r_b / cos(alpha)) tan(alpha) (sin(psi) tan(alpha) + cos(psi)).
        let (half, mid) = (0.5 * (alpha_c - alpha_start), 0.5 * (alpha_c + alpha_start));
        for (t, w) in self.nodes.iter().zip(&self.weights) {
            let alpha = mid + half * t;
            let (ca, ta) = (alpha.cos(), alpha.tan());
            let psi = theta_b - involute(alpha);
            let r = rb / ca;
            let dy_dalpha = r * ta * (psi.sin() * ta + psi.cos());
            add(r * psi.cos(), r * psi.sin(), dy_dalpha * w * half);
        }
        // (P5) fillet foundation.
        let h_f = rf / g.bore_radius;
        let s_f = 2.0 * rf * theta_f;
        let u_f = y_c - x_c * beta.tan() - rf;
        let c = sainsot_coefficients(h_f, theta_f);
        let ratio = u_f / s_f;
        out.fillet = cb * cb / (et * lw)
            * (c[0] * ratio * ratio + c[1] * ratio + c[2] * (1.0 + c[3] * beta.tan().powi(2)));
        out
    }

    /// Pair compliance at contact position s from T1 (P7).
    pub fn pair(&self, gears: &GearPair, s: f64) -> PairCompliance {
        PairCompliance {
            pinion: self.tooth(&gears.pinion, s),
            gear: self.tooth(&gears.gear, gears.line_of_action_length - s),
            hertz: self.hertz,
        }
    }
}

/// Hertz compliance of Yang and Sun, 1/k_h = 4 (1 - nu^2) / (pi E L) \[m/N\] (P6).
pub fn hertz_compliance(youngs_modulus: f64, poisson_ratio: f64, face_width: f64) -> f64 {
    4.0 * (1.0 - poisson_ratio * poisson_ratio)
        / (std::f64::consts::PI * youngs_modulus * face_width)
}

/// ISO 6336-1 method B stiffness values, per unit face width \[N/m^2\]
/// (multiply by the face width for N/m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IsoStiffness {
    /// Theoretical single-pair stiffness c'_th (I1).
    pub theoretical_single: f64,
    /// Basic rack factor C_B, mean of both gears (I3).
    pub basic_rack_factor: f64,
    /// Single-pair stiffness c' (I2).
    pub single: f64,
    /// Mean mesh stiffness c_gamma_alpha (I4).
    pub mesh: f64,
}

/// ISO 6336-1 method B for the pair (I1-I4). Profile shifts come from the
/// outside diameters (`Gear::profile_shift`), the rack dedendum from the root
/// diameters: h_fP = r - r_f + x m.
pub fn iso6336(gears: &GearPair) -> IsoStiffness {
    let c = ISO_Q_COEFFICIENTS;
    let (g1, g2) = (&gears.pinion, &gears.gear);
    let (z1, z2) = (g1.teeth as f64, g2.teeth as f64);
    let (x1, x2) = (g1.profile_shift, g2.profile_shift);
    let q = c[0]
        + c[1] / z1
        + c[2] / z2
        + c[3] * x1
        + c[4] * x1 / z1
        + c[5] * x2
        + c[6] * x2 / z2
        + c[7] * x1 * x1
        + c[8] * x2 * x2;
    let theoretical = 1.0 / q;
    let cb = |g: &Gear| {
        let dedendum = (g.pitch_radius - g.root_radius) / gears.module + g.profile_shift;
        (1.0 + ISO_CB_DEDENDUM_SLOPE * (ISO_CB_DEDENDUM_REF - dedendum))
            * (1.0
                - ISO_CB_ANGLE_SLOPE * (ISO_CB_ANGLE_REF_DEG - gears.pressure_angle.to_degrees()))
    };
    let basic_rack_factor = 0.5 * (cb(g1) + cb(g2));
    let single = theoretical * ISO_CM * ISO_CR * basic_rack_factor;
    let mesh = single * (ISO_MESH_SLOPE * gears.contact_ratio + ISO_MESH_OFFSET);
    IsoStiffness {
        theoretical_single: theoretical * N_PER_MM_UM,
        basic_rack_factor,
        single: single * N_PER_MM_UM,
        mesh: mesh * N_PER_MM_UM,
    }
}

/// Pair terms along the path, tabulated on a uniform grid over \[s_A, s_E\]
/// and interpolated linearly (fast lookups during the load distribution).
///
/// - `PotentialEnergy` (the refined PEM, pem.rs): per node the structural
///   compliance of both teeth, the Weber depths and reduced radius (the
///   contact term is evaluated at the pair's load, pem.rs R5) and the
///   foundation loads of both teeth for the coupling (R6).
/// - `SimplePotentialEnergy` (this file, P1-P7): the pair compliance with
///   the linear Yang-Sun Hertz term; no load dependence, no coupling.
/// - `Iso6336`: the constant 1/(c' b).
#[derive(Clone, Debug, PartialEq)]
pub struct ComplianceTable {
    start: f64,
    step: f64,
    face_width: f64,
    nodes: Vec<NodeTerms>,
    /// Weber contact and body coupling (refined PEM only).
    refined: Option<Refined>,
}

/// Refined-PEM data shared by all nodes.
#[derive(Clone, Debug, PartialEq)]
struct Refined {
    youngs: f64,
    poisson: f64,
    bodies: [BodyCoupling; 2],
    /// Whether the cross-compliance (pem.rs R6) couples the loaded pairs.
    coupled: bool,
}

/// Tabulated values at one node (per unit face width).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct NodeTerms {
    /// Load-independent part of the pair compliance \[m^2/N\].
    structural: f64,
    /// Weber depths of pinion and gear tooth \[m\].
    depth: [f64; 2],
    reduced_radius: f64,
    foundation: [FoundationLoad; 2],
}

impl NodeTerms {
    fn lerp(&self, o: &Self, f: f64) -> Self {
        let l = |a: f64, b: f64| a + f * (b - a);
        NodeTerms {
            structural: l(self.structural, o.structural),
            depth: [l(self.depth[0], o.depth[0]), l(self.depth[1], o.depth[1])],
            reduced_radius: l(self.reduced_radius, o.reduced_radius),
            foundation: [
                self.foundation[0].lerp(&o.foundation[0], f),
                self.foundation[1].lerp(&o.foundation[1], f),
            ],
        }
    }
}

/// Intervals of the compliance grid over the path of contact. The pair
/// compliance is smooth, so linear interpolation on 512 intervals (30 um
/// apart for the example) stays within 2.4e-6 (relative) of the direct
/// evaluation, largest near the path ends where the bending term curves most
/// (test `compliance_table_interpolates_direct_pem`; 256 intervals gave
/// 9.5e-6, the O(h^2) behaviour of linear interpolation).
pub const COMPLIANCE_GRID_INTERVALS: usize = 512;

/// Line load at which the contact term of the refined PEM is evaluated in
/// the zero-load (linear) limit of the load distribution \[N/m\]: 100 N/mm,
/// the line load below which ISO 6336-1 itself stops treating the mesh
/// stiffness as load-independent. Weber's term has a logarithmic
/// singularity at zero load, so some reference load is needed.
pub const LINEAR_LIMIT_LINE_LOAD: f64 = 100.0e3;

/// Smallest line load at which the Weber term is evaluated \[N/m\] (1 N/mm:
/// a Hertz half-width of about 12 um for the example, the scale of the
/// surface roughness below which a smooth-contact law has no meaning).
pub const MIN_CONTACT_LINE_LOAD: f64 = 1.0e3;

impl ComplianceTable {
    fn grid(gears: &GearPair, f: impl Fn(f64) -> NodeTerms) -> (f64, f64, Vec<NodeTerms>) {
        let n = COMPLIANCE_GRID_INTERVALS;
        let start = gears.sap;
        let step = gears.path_length() / n as f64;
        (
            start,
            step,
            (0..=n).map(|i| f(start + step * i as f64)).collect(),
        )
    }

    /// The simple PEM (P1-P7): plane strain, radial flank, Sainsot, Yang-Sun.
    pub fn simple_potential_energy(gears: &GearPair) -> Self {
        let pem = PotentialEnergyModel::new(gears);
        let l = gears.face_width;
        let (start, step, nodes) = Self::grid(gears, |s| NodeTerms {
            structural: pem.pair(gears, s).total() * l,
            ..Default::default()
        });
        ComplianceTable {
            start,
            step,
            face_width: l,
            nodes,
            refined: None,
        }
    }

    /// The refined PEM (pem.rs R1-R6) with the bore condition `bore`.
    pub fn potential_energy(gears: &GearPair, bore: BoreCondition) -> Self {
        let pem = GeneratedToothPem::new(gears, bore);
        let (start, step, nodes) = Self::grid(gears, |s| {
            let p = pem.pair(gears, s);
            NodeTerms {
                structural: p.pinion.structural() + p.gear.structural(),
                depth: [p.pinion.weber_depth, p.gear.weber_depth],
                reduced_radius: p.reduced_radius,
                foundation: [FoundationLoad::of(&p.pinion), FoundationLoad::of(&p.gear)],
            }
        });
        let (e, nu) = (gears.youngs_modulus, gears.poisson_ratio);
        ComplianceTable {
            start,
            step,
            face_width: gears.face_width,
            nodes,
            refined: Some(Refined {
                youngs: e,
                poisson: nu,
                bodies: [
                    BodyCoupling::of(&gears.pinion, e, nu),
                    BodyCoupling::of(&gears.gear, e, nu),
                ],
                coupled: true,
            }),
        }
    }

    pub fn iso6336(gears: &GearPair) -> Self {
        let c = 1.0 / iso6336(gears).single;
        let node = NodeTerms {
            structural: c,
            ..Default::default()
        };
        ComplianceTable {
            start: gears.sap,
            step: gears.path_length(),
            face_width: gears.face_width,
            nodes: vec![node, node],
            refined: None,
        }
    }

    /// The table of `model` with a fixed bore.
    pub fn new(gears: &GearPair, model: crate::model::params::StiffnessModel) -> Self {
        Self::with_bore(gears, model, BoreCondition::Fixed)
    }

    /// The table of `model` and bore condition `bore` (refined PEM only).
    pub fn with_bore(
        gears: &GearPair,
        model: crate::model::params::StiffnessModel,
        bore: BoreCondition,
    ) -> Self {
        use crate::model::params::StiffnessModel as M;
        match model {
            M::PotentialEnergy => Self::potential_energy(gears, bore),
            M::SimplePotentialEnergy => Self::simple_potential_energy(gears),
            M::Iso6336 => Self::iso6336(gears),
        }
    }

    /// The same table with the cross-compliance switched off (independent
    /// pairs; for comparisons, docs/stiffness.md).
    pub fn without_coupling(mut self) -> Self {
        if let Some(r) = &mut self.refined {
            r.coupled = false;
        }
        self
    }

    /// Face width b \[m\].
    pub fn face_width(&self) -> f64 {
        self.face_width
    }

    /// Whether the pair compliance depends on the load (Weber contact).
    pub fn is_load_dependent(&self) -> bool {
        self.refined.is_some()
    }

    fn node(&self, s: f64) -> NodeTerms {
        let n = self.nodes.len() - 1;
        let u = ((s - self.start) / self.step).clamp(0.0, n as f64);
        let i = (u as usize).min(n - 1);
        self.nodes[i].lerp(&self.nodes[i + 1], u - i as f64)
    }

    /// Pair compliance at s \[m/N\] (whole face) under the pair's normal load
    /// `load` \[N\] (clamped to the path ends). Load-independent models
    /// ignore `load`; the refined PEM evaluates Weber's term (pem.rs R5) at
    /// the line load max(load / b, `MIN_CONTACT_LINE_LOAD`).
    pub fn compliance_at(&self, s: f64, load: f64) -> f64 {
        let node = self.node(s);
        let mut c = node.structural;
        if let Some(r) = &self.refined {
            let w = (load / self.face_width).max(MIN_CONTACT_LINE_LOAD);
            let a = hertz_half_width(w, node.reduced_radius, r.youngs, r.poisson);
            c += node
                .depth
                .iter()
                .map(|&h| weber_compliance(h, a, r.youngs, r.poisson))
                .sum::<f64>();
        }
        c / self.face_width
    }

    /// Pair compliance at s \[m/N\] in the linear limit (the contact term of
    /// the refined PEM at `LINEAR_LIMIT_LINE_LOAD`).
    pub fn compliance(&self, s: f64) -> f64 {
        self.compliance_at(s, LINEAR_LIMIT_LINE_LOAD * self.face_width)
    }

    /// Pair stiffness 1/compliance at s \[N/m\] in the linear limit.
    pub fn stiffness(&self, s: f64) -> f64 {
        1.0 / self.compliance(s)
    }

    /// Cross-compliance \[m/N\] (whole face) between the pairs at s_a and s_b
    /// (pem.rs R6, both gears), `pitches` base pitches apart; 0 for the
    /// models without coupling.
    pub fn cross_compliance(&self, s_a: f64, s_b: f64, pitches: usize) -> f64 {
        let Some(r) = self.refined.as_ref().filter(|r| r.coupled) else {
            return 0.0;
        };
        let (a, b) = (self.node(s_a), self.node(s_b));
        (0..2)
            .map(|i| r.bodies[i].cross(&a.foundation[i], &b.foundation[i], pitches))
            .sum::<f64>()
            / self.face_width
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::params::ModelParameters;

    /// Sainsot coefficients of the example (h_f = 70/25 = 2.8, theta_f =
    /// theta_b = 0.045838): L* 6.928, M* 1.144, P* 4.109, Q* 0.466
    /// (docs/validation.md sec. 2, computed independently; 3-decimal rounding).
    #[test]
    fn sainsot_coefficients_match_notes() {
        let c = sainsot_coefficients(2.8, 0.045838);
        for (v, e) in c.iter().zip([6.928, 1.144, 4.109, 0.466]) {
            assert!((v - e).abs() < 1e-3, "{v} vs {e}");
        }
    }

    /// theta_b of the example: s_t / (2 r) + inv(20 deg) = 0.045838 rad (docs/validation.md sec. 2).
    #[test]
    fn base_half_angle_matches_notes() {
        let g = GearPair::new(&ModelParameters::default()).unwrap();
        assert!((g.pinion.base_half_angle - 0.045838).abs() < 1e-6);
    }

    /// The tabulated compliance equals the direct PEM at the grid nodes and
    /// stays within 1e-5 (relative) between them; the linear interpolation
    /// error h^2 |c''| / 8 is measured at 2.4e-6 for h = 30 um (and 9.5e-6 at
    /// h = 61 um, confirming the h^2 order), so 1e-5 leaves a 4x margin.
    #[test]
    fn compliance_table_interpolates_direct_pem() {
        let g = GearPair::new(&ModelParameters::default()).unwrap();
        let pem = PotentialEnergyModel::new(&g);
        let t = ComplianceTable::simple_potential_energy(&g);
        let n = COMPLIANCE_GRID_INTERVALS;
        let h = g.path_length() / n as f64;
        let mut worst: f64 = 0.0;
        for i in 0..n {
            let s = g.sap + h * (i as f64 + 0.5);
            let direct = pem.pair(&g, s).total();
            worst = worst.max((t.compliance(s) / direct - 1.0).abs());
        }
        eprintln!("worst interpolation error {worst:e}");
        assert!(worst < 1e-5, "worst interpolation error {worst}");
        let s = g.sap + 7.0 * h;
        assert!((t.compliance(s) / pem.pair(&g, s).total() - 1.0).abs() < 1e-12);
    }

    /// Symmetric pair (identical gears): k_pair(s) = k_pair(T1T2 - s), so
    /// the compliance at s_A equals that at s_E and LPSTC equals HPSTC.
    #[test]
    fn identical_gears_give_symmetric_pair_stiffness() {
        let g = GearPair::new(&ModelParameters::default()).unwrap();
        let pem = PotentialEnergyModel::new(&g);
        let c = |s: f64| pem.pair(&g, s).total();
        assert!((c(g.sap) / c(g.pinion_tip) - 1.0).abs() < 1e-12);
        assert!((c(g.lpstc) / c(g.hpstc) - 1.0).abs() < 1e-12);
    }

    /// Plane strain is stiffer than plane stress by less than 1/(1 - nu^2)
    /// (the shear and Hertz terms do not change).
    #[test]
    fn plane_strain_is_stiffer_than_plane_stress() {
        let g = GearPair::new(&ModelParameters::default()).unwrap();
        let strain = PotentialEnergyModel::with_plane_state(&g, PlaneState::Strain);
        let stress = PotentialEnergyModel::with_plane_state(&g, PlaneState::Stress);
        let ratio = stress.pair(&g, g.pitch_point).total() / strain.pair(&g, g.pitch_point).total();
        assert!(ratio > 1.0 && ratio < 1.0 / (1.0 - 0.3 * 0.3), "{ratio}");
    }
}
