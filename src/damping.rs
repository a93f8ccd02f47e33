//! EHL mesh damping over the mesh cycle (LK2011 secs. 2.2-2.3; MODEL.md secs. 2-3).
//!
//! Equations held here:
//! - (8)   D_n = sum_i A (eta*/h)_i, the viscous damping of pair n [N s/m];
//! - (9)   F_sn = sum_i A eta*(U2 - U1)/h, F_rn = sum_i A (h/2) dp/dx [N];
//! - (10c) C_mesh = sum_n D_n [R1n^2, -R1n R2n; -R1n R2n, R2n^2] (full radii);
//! - (11c) C_mesh = tan^2(phi) sum_n D_n [r1^2, -r1 r2; -r1 r2, r2^2] (pitch radii);
//! - (12a) m_e = J1 J2 / (J1 r2^2 + J2 r1^2), the LOA damper tan^2(phi) sum D_n;
//! - (14)  zeta(t) = tan^2(phi) sum_n D_n(t) / (2 sqrt(k_m m_e)).
//!
//! **Equivalent LOA damper of the full model.** Eq. (14) is written for the
//! pitch-radii model. For the full model (10c) we use the damping that the
//! relative (mesh) vibration mode actually sees. That mode has
//! th1 = Theta m_e r1/J1, th2 = -Theta m_e r2/J2 (so r1 th1 - r2 th2 = Theta,
//! since 1/m_e = r1^2/J1 + r2^2/J2); its dissipation th'^T C th' gives
//!
//!     c_eq(t) = sum_n D_n [ m_e (R1n r1/J1 + R2n r2/J2) ]^2          (*)
//!
//! With pitch radii R_kn = r_k tan(phi), (*) reduces to tan^2(phi) sum D_n,
//! i.e. eq. (12a) exactly. For a unity-ratio pair (J1 = J2, r1 = r2) the
//! bracket is (R1n + R2n)/(2 r_b) = T1T2/(2 r_b) = tan(phi) for every n, so
//! the two models give the same mesh-mode damping and differ only in how the
//! damping couples into the rigid-body mode (the R1n - R2n part); for other
//! ratios they differ by the radius ratio along the path.

use crate::mesh_table::{MeshPoint, MeshTable};
use crate::params::DampingModel;

/// The gear data the equivalent damping needs (SI units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModalData {
    /// Base radii r1, r2 [m].
    pub base_radius1: f64,
    pub base_radius2: f64,
    /// Polar inertias J1, J2 [kg m^2].
    pub j1: f64,
    pub j2: f64,
    /// Operating pressure angle phi [rad].
    pub pressure_angle: f64,
    /// Mean mesh stiffness k_m [N/m].
    pub mean_stiffness: f64,
}

impl ModalData {
    /// m_e = J1 J2 / (J1 r2^2 + J2 r1^2) [kg], LK2011 eq. (12a).
    pub fn equivalent_mass(&self) -> f64 {
        let (r1, r2) = (self.base_radius1, self.base_radius2);
        self.j1 * self.j2 / (self.j1 * r2 * r2 + self.j2 * r1 * r1)
    }

    /// Critical damping of the mesh mode, 2 sqrt(k_m m_e) [N s/m] (eq. 14).
    pub fn critical_damping(&self) -> f64 {
        2.0 * (self.mean_stiffness * self.equivalent_mass()).sqrt()
    }

    /// Equivalent damper on the LOA at one mesh state [N s/m]:
    /// tan^2(phi) sum D_n for the pitch model (eq. 12a), (*) of the module
    /// doc for the full model. Zero for the constant-zeta model (its damper
    /// is not a table quantity).
    pub fn loa_damping(&self, model: DampingModel, point: &MeshPoint) -> f64 {
        match model {
            DampingModel::ConstantZeta => 0.0,
            DampingModel::EhlPitch => {
                let t = self.pressure_angle.tan();
                t * t * point.total_damping()
            }
            DampingModel::EhlFull => {
                let me = self.equivalent_mass();
                let (r1, r2) = (self.base_radius1, self.base_radius2);
                point
                    .pairs
                    .iter()
                    .filter(|p| p.in_contact)
                    .map(|p| {
                        let g = me * (p.radius1 * r1 / self.j1 + p.radius2 * r2 / self.j2);
                        p.damping * g * g
                    })
                    .sum()
            }
        }
    }

    /// zeta(t) of eq. (14) (for the full model with c_eq of (*)).
    pub fn zeta(&self, model: DampingModel, point: &MeshPoint) -> f64 {
        self.loa_damping(model, point) / self.critical_damping()
    }
}

/// Statistics of a periodic quantity over one mesh cycle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CycleStats {
    pub mean: f64,
    pub max: f64,
    pub min: f64,
    /// Amplitudes of the first three Fourier harmonics,
    /// q = mean + sum_k a_k cos(k w_mesh t + psi_k).
    pub harmonics: [f64; 3],
}

/// Nodes and weights of 8-point Gauss-Legendre quadrature on [-1, 1]
/// (Abramowitz & Stegun 25.4, table 25.4).
const GAUSS8: [(f64, f64); 8] = [
    (-0.960_289_856_497_536_2, 0.101_228_536_290_376_26),
    (-0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
    (-0.525_532_409_916_329_0, 0.313_706_645_877_887_3),
    (-0.183_434_642_495_649_8, 0.362_683_783_378_362_0),
    (0.183_434_642_495_649_8, 0.362_683_783_378_362_0),
    (0.525_532_409_916_329_0, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
    (0.960_289_856_497_536_2, 0.101_228_536_290_376_26),
];

/// Mean, extremes and the first three harmonic amplitudes of `f(point)`
/// over one period of `table`.
///
/// The table is piecewise linear between knots (jumps exact), so `f` of a
/// linear blend is integrated segment by segment with 8-point Gauss-Legendre
/// (exact for polynomials to degree 15 times the smooth Fourier kernel to
/// within ~1e-12 for the >= 200 knots of a mesh table). Extremes are taken
/// over the knots and the quadrature points.
pub fn cycle_stats(table: &MeshTable, f: impl Fn(&MeshPoint) -> f64) -> CycleStats {
    let period = table.period();
    let knots: Vec<(f64, MeshPoint)> = table.knots().map(|(s, p)| (s, *p)).collect();
    let mut mean = 0.0;
    let mut c = [(0.0f64, 0.0f64); 3];
    let mut max = f64::NEG_INFINITY;
    let mut min = f64::INFINITY;
    for (_, p) in &knots {
        let v = f(p);
        max = max.max(v);
        min = min.min(v);
    }
    for w in knots.windows(2) {
        let (s0, s1) = (w[0].0, w[1].0);
        if s1 <= s0 {
            continue;
        }
        let half = 0.5 * (s1 - s0);
        let mid = 0.5 * (s1 + s0);
        for (xi, wt) in GAUSS8 {
            let s = mid + half * xi;
            // Evaluate through the table so the blend matches run time.
            let v = f(&table.eval(s.min(s1 - 1e-15 * period)));
            max = max.max(v);
            min = min.min(v);
            let dw = wt * half / period;
            mean += v * dw;
            for (k, ck) in c.iter_mut().enumerate() {
                let arg = 2.0 * std::f64::consts::PI * (k + 1) as f64 * s / period;
                ck.0 += v * arg.cos() * dw;
                ck.1 += v * arg.sin() * dw;
            }
        }
    }
    let harmonics = c.map(|(a, b)| 2.0 * (a * a + b * b).sqrt());
    CycleStats {
        mean,
        max,
        min,
        harmonics,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh_table::{MeshPoint, PairPoint};

    fn example_modal() -> ModalData {
        // Unity-ratio example pair (MODEL.md sec. 7): r_b = 70.4769 mm,
        // phi = 20 deg, J from params::steel_disk_inertia.
        let j = crate::params::ModelParameters::default().j1;
        ModalData {
            base_radius1: 0.0704769,
            base_radius2: 0.0704769,
            j1: j,
            j2: j,
            pressure_angle: 20.0_f64.to_radians(),
            mean_stiffness: 4.0e8,
        }
    }

    fn one_pair(s: f64, t1t2: f64, d: f64) -> MeshPoint {
        let mut p = MeshPoint::default();
        p.pairs[0] = PairPoint {
            in_contact: true,
            position: s,
            radius1: s,
            radius2: t1t2 - s,
            damping: d,
            ..Default::default()
        };
        p
    }

    /// Module doc (*): for a unity-ratio pair the full-radii mesh-mode
    /// damping equals tan^2(phi) sum D_n at every contact position, because
    /// R1n + R2n = T1T2 = 2 r_b tan(phi). Tolerance: round-off (1e-12 rel).
    #[test]
    fn full_and_pitch_agree_for_unity_ratio() {
        let m = example_modal();
        let t1t2 = 2.0 * m.base_radius1 * m.pressure_angle.tan();
        for s in [0.0179, 0.0246, 0.0257, 0.0267, 0.0334] {
            let p = one_pair(s, t1t2, 1234.0);
            let a = m.loa_damping(DampingModel::EhlPitch, &p);
            let b = m.loa_damping(DampingModel::EhlFull, &p);
            assert!((a - b).abs() < 1e-12 * a, "s = {s}: {a} vs {b}");
        }
    }

    /// (*) with pitch radii is eq. (12a) for any ratio and inertias: a 2:1
    /// pair with unequal inertias, R_k = r_k tan(phi). Tolerance 1e-12 rel.
    #[test]
    fn full_reduces_to_pitch_with_pitch_radii() {
        let m = ModalData {
            base_radius1: 0.03,
            base_radius2: 0.06,
            j1: 0.002,
            j2: 0.03,
            pressure_angle: 0.36,
            mean_stiffness: 3e8,
        };
        let t = m.pressure_angle.tan();
        let mut p = MeshPoint::default();
        p.pairs[0] = PairPoint {
            in_contact: true,
            radius1: m.base_radius1 * t,
            radius2: m.base_radius2 * t,
            damping: 500.0,
            ..Default::default()
        };
        let a = m.loa_damping(DampingModel::EhlPitch, &p);
        let b = m.loa_damping(DampingModel::EhlFull, &p);
        assert!((a - b).abs() < 1e-12 * a);
    }

    /// A square wave of duty d between 0 and 1 has mean d and first-harmonic
    /// amplitude (2/pi) |sin(pi d)| (Fourier series of a rectangular pulse).
    /// Tolerance 1e-9: the table is exactly piecewise constant.
    #[test]
    fn harmonics_of_a_square_wave() {
        let d = 0.3;
        let pt = |k: f64| MeshPoint {
            stiffness: k,
            ..Default::default()
        };
        let t = MeshTable::new(
            1.0,
            vec![(0.0, pt(1.0)), (d, pt(1.0)), (d, pt(0.0)), (1.0, pt(0.0))],
        )
        .unwrap();
        let st = cycle_stats(&t, |p| p.stiffness);
        assert!((st.mean - d).abs() < 1e-9);
        let pi = std::f64::consts::PI;
        for k in 1..=3 {
            let expect = 2.0 / (pi * k as f64) * (pi * k as f64 * d).sin().abs();
            assert!((st.harmonics[k - 1] - expect).abs() < 1e-9, "k = {k}");
        }
        assert_eq!(st.max, 1.0);
        assert_eq!(st.min, 0.0);
    }
}
