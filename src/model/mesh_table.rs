//! The mesh-cycle table: everything the dynamics needs at a mesh position,
//! tabulated once at initialization over one mesh period and interpolated at
//! run time.
//!
//! **Mesh phase.** The table's abscissa is the mesh phase `phase` in
//! `[0, base_pitch)` [m of travel along the line of action (LOA)], i.e. the
//! pinion's base-circle travel `r_b1 phi_1` modulo the base pitch. Phase 0 is
//! the instant a new tooth pair enters contact at the start of active
//! profile s_A (docs/model.md sec. 4). Pair slot `j` (j = 0 the newest pair) sits
//! at `s_j = s_A + phase + j p_b` along the LOA and is in contact while
//! `s_j <= s_E`. Slots are therefore fixed in the table: slot 0 always
//! carries load, slot 1 does for `phase <= (eps - 1) p_b` when 1 < eps < 2.
//!
//! **Jumps.** Quantities that jump where a pair enters or leaves (load per
//! pair, D_n, e_hat slope...) are represented by two knots at the same phase,
//! the left and the right limit. Interpolation is linear between knots, and
//! never across a jump, so the corners at LPSTC / HPSTC are exact whatever
//! the sampling density.
//!
//! Who fills what: `gear` fills stiffness, ste, loaded ste and each pair's
//! position, load and radii (docs/model.md sec. 5); `damping` fills D_n, F_sn,
//! F_rn, the film outputs (docs/model.md sec. 2, LK2011 eqs. 8-9) and the
//! asperity load of rough flanks (`mesh::mixed`). With
//! `DampingModel::ConstantZeta` the damping fields stay zero.

pub use crate::numerics::periodic::KnotError;
use crate::numerics::periodic::{Knot, PeriodicTable};
use serde::{Deserialize, Serialize};

/// Largest number of tooth pairs in contact that the table stores
/// (spur contact ratios stay below 3; docs/model.md's example has 1.75).
pub const MAX_PAIRS: usize = 3;

/// One tooth pair's state at a mesh position (SI units).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PairPoint {
    /// Is this pair in contact (loaded or within the path of contact)?
    pub in_contact: bool,
    /// Contact position s along the LOA from T1 \[m\].
    pub position: f64,
    /// Normal load W_n carried by the pair at the table's torque \[N\].
    pub load: f64,
    /// Radii of curvature R1n = s, R2n = T1T2 - s \[m\].
    pub radius1: f64,
    pub radius2: f64,
    /// Viscous damping D_n of the pair's film, LK2011 eq. (8) \[N s/m\].
    pub damping: f64,
    /// Sliding (Couette) traction F_sn, LK2011 eq. (9) \[N\].
    pub sliding_traction: f64,
    /// Rolling (Poiseuille) traction F_rn, LK2011 eq. (9) \[N\].
    pub rolling_traction: f64,
    /// Central film thickness \[m\] (0 when not computed).
    pub central_film: f64,
    /// Largest effective viscosity eta* in the contact \[Pa s\].
    pub max_effective_viscosity: f64,
    /// The share of `load` the asperities carry \[N\] (0 for smooth flanks;
    /// `mesh::mixed`).
    pub asperity_load: f64,
}

/// Number of real fields of a `PairPoint` (see `PairPoint::reals`).
pub const PAIR_REALS: usize = 10;

impl PairPoint {
    /// The real fields in a fixed order: position, load, radius1, radius2,
    /// damping, sliding_traction, rolling_traction, central_film,
    /// max_effective_viscosity, asperity_load (for checks and the FMU-state
    /// layout).
    pub fn reals(&self) -> [f64; PAIR_REALS] {
        [
            self.position,
            self.load,
            self.radius1,
            self.radius2,
            self.damping,
            self.sliding_traction,
            self.rolling_traction,
            self.central_film,
            self.max_effective_viscosity,
            self.asperity_load,
        ]
    }

    /// The inverse of `reals`.
    pub fn from_reals(in_contact: bool, v: [f64; PAIR_REALS]) -> PairPoint {
        let [
            position,
            load,
            radius1,
            radius2,
            damping,
            sliding_traction,
            rolling_traction,
            central_film,
            max_effective_viscosity,
            asperity_load,
        ] = v;
        PairPoint {
            in_contact,
            position,
            load,
            radius1,
            radius2,
            damping,
            sliding_traction,
            rolling_traction,
            central_film,
            max_effective_viscosity,
            asperity_load,
        }
    }
}

/// The mesh state at one phase.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct MeshPoint {
    /// Mesh stiffness k = T1 / (r1 (e_hat - e)) \[N/m\] (docs/model.md sec. 1).
    pub stiffness: f64,
    /// Unloaded static transmission error e(t) \[m\].
    pub ste: f64,
    /// Loaded static transmission error e_hat(t) at the table's torque \[m\].
    pub loaded_ste: f64,
    pub pairs: [PairPoint; MAX_PAIRS],
}

impl MeshPoint {
    /// Number of pairs in contact.
    pub fn pair_count(&self) -> usize {
        self.pairs.iter().filter(|p| p.in_contact).count()
    }

    /// sum_n D_n \[N s/m\].
    pub fn total_damping(&self) -> f64 {
        self.pairs.iter().map(|p| p.damping).sum()
    }
}

impl Knot for MeshPoint {
    /// Linear blend `(1 - f) a + f b`; contact flags come from `a` (the left
    /// knot of the interval, i.e. the right limit at a jump).
    fn lerp(a: &MeshPoint, b: &MeshPoint, f: f64) -> MeshPoint {
        let l = |x: f64, y: f64| x + f * (y - x);
        let mut out = *a;
        out.stiffness = l(a.stiffness, b.stiffness);
        out.ste = l(a.ste, b.ste);
        out.loaded_ste = l(a.loaded_ste, b.loaded_ste);
        for (o, (pa, pb)) in out.pairs.iter_mut().zip(a.pairs.iter().zip(b.pairs.iter())) {
            o.position = l(pa.position, pb.position);
            o.load = l(pa.load, pb.load);
            o.radius1 = l(pa.radius1, pb.radius1);
            o.radius2 = l(pa.radius2, pb.radius2);
            o.damping = l(pa.damping, pb.damping);
            o.sliding_traction = l(pa.sliding_traction, pb.sliding_traction);
            o.rolling_traction = l(pa.rolling_traction, pb.rolling_traction);
            o.central_film = l(pa.central_film, pb.central_film);
            o.max_effective_viscosity = l(pa.max_effective_viscosity, pb.max_effective_viscosity);
            o.asperity_load = l(pa.asperity_load, pb.asperity_load);
        }
        out
    }

    fn is_finite(&self) -> bool {
        [self.stiffness, self.ste, self.loaded_ste]
            .iter()
            .all(|v| v.is_finite())
            && self
                .pairs
                .iter()
                .all(|q| q.reals().iter().all(|v| v.is_finite()))
    }
}

/// The mesh-cycle table: a periodic, piecewise-linear table of `MeshPoint`s
/// over one mesh period (period = base pitch p_b \[m\]; the knot rules and
/// the look-up are those of `numerics::periodic`).
pub type MeshTable = PeriodicTable<MeshPoint>;

#[cfg(test)]
mod tests {
    use super::*;

    fn point(k: f64) -> MeshPoint {
        MeshPoint {
            stiffness: k,
            ..Default::default()
        }
    }

    #[test]
    fn interpolates_linearly_and_keeps_jumps() {
        // A unit-period table: k rises 1 -> 2 on [0, 0.5], jumps to 5, flat to 1.
        let t = MeshTable::new(
            1.0,
            vec![
                (0.0, point(1.0)),
                (0.5, point(2.0)),
                (0.5, point(5.0)),
                (1.0, point(5.0)),
            ],
        )
        .unwrap();
        assert!((t.eval(0.25).stiffness - 1.5).abs() < 1e-15);
        assert!((t.eval(0.4999999).stiffness - 2.0).abs() < 1e-6);
        assert_eq!(t.eval(0.5).stiffness, 5.0);
        assert_eq!(t.eval(0.75).stiffness, 5.0);
        // periodic wrap
        assert!((t.eval(1.25).stiffness - 1.5).abs() < 1e-12);
        assert!((t.eval(-0.75).stiffness - 1.5).abs() < 1e-12);
    }

    #[test]
    fn rejects_bad_knots() {
        assert!(MeshTable::new(1.0, vec![(0.0, point(1.0))]).is_err());
        assert!(MeshTable::new(1.0, vec![(0.0, point(1.0)), (0.9, point(1.0))]).is_err());
        assert!(MeshTable::new(1.0, vec![(0.0, point(f64::NAN)), (1.0, point(1.0))]).is_err());
    }
}
