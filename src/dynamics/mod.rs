//! The two-DOF torsional equations of motion of the gear pair with backlash
//! (LK2011 eqs. 1, 2, 10, 11, 12, 14; docs/model.md secs. 1 and 3).
//!
//! # Equations
//!
//! Pinion (1) and gear (2) are rigid disks with polar inertias J1, J2 \[kg m^2\]
//! and base radii r1, r2 \[m\], coupled along the line of action (LOA) by the
//! mesh spring k(s) \[N/m\] with the unloaded static transmission error e(s)
//! \[m\] and a backlash 2b \[m\]; s is the mesh phase (see below).
//!
//! - (2) backlash, x = r1 th1 - r2 th2 - e(s) \[m\]:
//!   delta = x - b (x > b, drive side), 0 (|x| <= b, separated), x + b (x < -b, back side).
//! - (10a) J1 w1' = T_p - r1 k delta + tau1_d + tau1_f, with the pinion
//!   torque T_p = T1 (torque-driven) or T_p of the speed-held drive
//!   (`drive`, eq. D1)
//! - (10b) J2 w2' = -T2 + r2 k delta + tau2_d + tau2_f
//!
//! with the damping torques tau_d \[N m\]:
//! - `DampingModel::ConstantZeta` (classical, Kahraman & Singh 1990):
//!   a dashpot c = 2 zeta sqrt(k_m m_e) \[N s/m\] on the LOA relative velocity
//!   v = r1 w1 - r2 w2: tau1_d = -r1 c v, tau2_d = +r2 c v;
//! - `DampingModel::EhlPitch`, eq. (11c): the same with c = tan^2(phi) sum_n D_n;
//! - `DampingModel::EhlFull`, eq. (10c): with g_n = R1n th1' - R2n th2',
//!   tau1_d = -sum_n D_n R1n g_n, tau2_d = +sum_n D_n R2n g_n, where th1',
//!   th2' are the speeds of the mesh mode (see "Full EHL damping" below);
//! - in addition, for every model, `zetaAdditional`: a dashpot c_add =
//!   2 zetaAdditional sqrt(k_m m_e) on v (k_m at the start values), always
//!   active, for the bearings and the structure that the film does not
//!   cover (docs/fmu.md, "Operating map"); 0 by default;
//!
//! and the traction torques of eq. (10a,b) (EHL models only, drive-side contact):
//! tau1_f = sum_n R1n (F_sn - F_rn), tau2_f = -sum_n R2n (F_sn + F_rn)
//! (`EhlPitch` uses the pitch-point radii R1 = r1 tan(phi), R2 = r2 tan(phi)
//! as in eq. (12a); `EhlFull` the radii of each pair from the table).
//!
//! m_e = J1 J2 / (J1 r2^2 + J2 r1^2) (eq. 12a); zeta(t) = tan^2(phi) sum D_n /
//! (2 sqrt(k_m m_e)) (eq. 14) for `EhlPitch`; for `EhlFull` the mesh-mode
//! projection of eq. (10c) (`damping::ModalData`, equal to eq. 14 for a
//! unity-ratio pair).
//!
//! # Formulation (state vector)
//!
//! The alternating rotations th1, th2 \[rad\] are measured from a rigid
//! rotation at the nominal speeds: th1 = phi1 - phi1(t_0) - Omega1 (t - t_0),
//! th2 likewise with Omega2 = Omega1 r1/r2 (= Omega1 z1/z2), so that
//! r1 th1 - r2 th2 = r1 phi1 - r2 phi2 (+ const) is the dynamic transmission
//! error (DTE). The state integrated is
//!
//! | index | symbol | meaning |
//! |---|---|---|
//! | 0 | q = r1 th1 - r2 th2 | DTE \[m\] |
//! | 1 | v = q' = r1 w1 - r2 w2 | LOA relative velocity \[m/s\] |
//! | 2 | s | pinion base-circle travel within the current mesh cycle \[m\] |
//! | 3 | w1 | pinion absolute speed \[rad/s\] |
//! | 4 | W_in | work of the pinion torque T_p and of T2 since t_0 \[J\] |
//! | 5 | W_loss | energy dissipated in the mesh since t_0 \[J\] |
//! | 6 | psi | twist of the speed-held drive's spring \[rad\] (`drive`, D2; 0 in torque mode) |
//! | 7 | psi_s | twist of the gear's shaft \[rad\] (`flange`, F2; 0 in torque load mode) |
//! | 8 | W_L | work of the load torque T_L on the gear since t_0 \[J\] |
//!
//! plus an integer count of completed mesh cycles. Integrating the relative
//! coordinate q directly (instead of two absolute angles whose difference is
//! taken) keeps the DTE at full precision over arbitrarily long runs: q never
//! suffers the cancellation r1 phi1 - r2 phi2 of two growing numbers.
//!
//! **Mesh phase.** The table abscissa is s = r1 phi1 (mod p_b), the
//! pinion's actual base-circle travel, so k, e, D_n follow the real
//! rotation when the speed changes (issue 2). s = 0 at t_0 is the table's
//! phase 0 (a new pair enters at the SAP). s is kept in [0, p_b] and
//! wrapped by the integrator exactly at the period boundary.
//!
//! **Segments.** The table's jumps (LPSTC/HPSTC) and the period boundary
//! split [0, p_b] into smooth segments. The right-hand side is always
//! evaluated inside one given segment (the phase is clamped to it), so an
//! integrator step never straddles a jump; the integrator locates the
//! crossing and switches segment (see `integrator`).
//!
//! **Contact regime.** Likewise the regime of eq. (2) is an explicit part of
//! the state (`Contact`), and the force law of the current regime is applied
//! unchanged (extended smoothly) inside a step; the integrator locates the
//! corners |x| = b.
//!
//! # Damping during tooth separation (a choice)
//!
//! - `ConstantZeta`: the dashpot stays active for |x| <= b, as in the
//!   classical model of Kahraman & Singh (JSV 142(1), 1990) and in the
//!   reference cases of docs/validation.md sec. 4 (x'' + 2 zeta x' + ... with the
//!   damping on at all times), so those cases run through this very code.
//! - `EhlPitch`, `EhlFull`: D_n is the viscous damping of the oil film of a
//!   loaded contact (LK2011 eq. 8). When the teeth separate the gap is of the
//!   order of the backlash (tens of um) against a film of < 1 um: the film
//!   breaks, no EHL film force acts. Damping and tractions are therefore 0
//!   for |x| <= b (zetaAdditional stays active). In back-side contact the drive-flank D_n table is used
//!   (a mirror approximation: the back flanks are not tabulated) and the
//!   tractions are 0 (they belong to the drive flanks' EHL solution).
//!
//! # Full EHL damping: vibration measured from the rigid-body rotation
//!
//! LK2011 write eq. (10c) for a pair at a constant nominal speed: th1', th2'
//! are the speeds relative to the nominal rotation. When the speed changes
//! (a run-up, a torque-driven pair slowing under its own friction: 35 rpm
//! in 0.5 s at the LK2011 baseline) the distance to a fixed nominal grows
//! and eq. (10c) would brake or drive the rigid rotation itself. Here th1',
//! th2' are measured from the pair's current rigid-body rotation
//! W = (J1 w1 + J2 (r1/r2) w2)/(J1 + J2 (r1/r2)^2) (`drive`, D3), which no
//! mesh force can change: th1' = w1 - W, th2' = w2 - W r1/r2, i.e.
//! th1' = J2 (r1/r2) v / (r2 J_eff), th2' = -J1 v / (r2 J_eff) with
//! J_eff = J1 + J2 (r1/r2)^2, so r1 th1' - r2 th2' = v. The film damps the
//! mesh mode only, as the mesh-mode projection of zeta does
//! (`damping::ModalData`). At a constant speed with no rigid-body motion
//! this is eq. (10c) with the nominal rotation.
//!
//! # Operating map
//!
//! With the EHL models the co-simulation slave attaches the operating map
//! (`mesh::operating_map`): the table (k, e, D_n, F_sn, F_rn, films) is the
//! map interpolated at the current operating point, re-filled in place
//! (`refill`) when the slave's tracker says the point moved; the
//! coefficient table, k_m of zeta (eq. 14) and the shortest natural period
//! follow from the table (`derive_from_table`). The slave owns the dynamics
//! behind an `Arc`; a refill copies it first only while an FMU state
//! shares it.
//!
//! **Dynamic load** (`dampingLoad` = 1): D_n, F_sn and F_rn are taken from
//! the map at the dynamic load instead of the quasi-static one, at every
//! right-hand-side evaluation: the torque T_eq = r1 abs(k delta) of the
//! instantaneous spring force, with the table's speed and oil temperature,
//! and each pair's share of it from the map's load sharing at T_eq (T_eq
//! is clamped to the map's torque range without a log line: when the teeth
//! rattle it crosses the edges every cycle). k(s)
//! and e(s) stay the quasi-static table's (the spring force must be known
//! first). This captures the film's dependence on the instantaneous load
//! (LK2011's "next step") and gives no film damping while the teeth are
//! apart (delta = 0); it does not capture the film's squeeze history: each
//! D_n is that of a film in quasi-steady transient EHL at that load, not the
//! film left behind by a fast load change (the map's passes run at constant
//! load). The cost is one map evaluation per right-hand side (~ 48 nodes x
//! 2 knots x 21 fields).
//!
//! **Near standstill.** Below speedMin (start-up, w1 -> 0, reverse
//! rotation) the full-film EHL model does not hold. The film damping holds
//! the map's speedMin value (bounded, the slowest film mapped), and the
//! tractions, which belong to the sliding of the running pair, are scaled by
//! w1 / speedMin in [-1, 1], so they vanish at standstill and change sign
//! with the rotation (a stated choice: a running-in friction law of the
//! mixed regime is not modelled).
//!
//! # Mesh power loss (definition)
//!
//! P_loss = -(w1 (tau1_d + tau1_f) + w2 (tau2_d + tau2_f)) \[W\]: minus the
//! power that the non-elastic mesh forces (damper and tractions) deliver to
//! the two bodies. For ConstantZeta it is c v^2 >= 0, for EhlPitch
//! c v^2 + the traction power; for EhlFull sum_n D_n g_n (R1n w1 - R2n w2)
//! plus the traction power, where the damper part = sum D_n g_n^2 + sum D_n
//! g_n (R1n W - R2n W r1/r2) can be locally negative (the cross term of
//! the vibration with the rigid-body sliding, as eq. 7 splits the traction). The
//! traction power is -(w1 tau1_f + w2 tau2_f) = sum_n [F_sn (R2n w2 - R1n w1) +
//! F_rn (R1n w1 + R2n w2)] (sliding + rolling loss, eq. 10 signs). The
//! time integral W_loss closes the energy balance exactly:
//! W_in = Delta(J1 w1^2/2 + J2 w2^2/2) + Delta(k delta^2/2) + W_loss
//! (for constant k and e; a varying k(s), e(s) adds the parametric work), so
//! the friction work over a mesh cycle is the cycle integral of P_loss minus
//! the damper part (`tests/dynamics_energy.rs` checks the balance).
//!
//! # Mesh force (output)
//!
//! meshForce = k delta - tau1_d / r1: the LOA force that gives the pinion its
//! spring + damper torque (= k delta + c v for ConstantZeta and EhlPitch;
//! tractions are reported separately as frictionForce = sum F_sn).

pub mod drive;
pub mod flange;
pub mod integrator;

use crate::mesh::damping::ModalData;
use crate::mesh::mixed::SMOOTH_FILM_PARAMETER;
use crate::mesh::operating_map::{Lookup, OperatingMap, OperatingPoint};
use crate::model::error::{ModelError, ParamError, TableError};
use crate::model::io::{Inputs, Outputs};
use crate::model::mesh_model::MeshModel;
use crate::model::mesh_table::MeshPoint;
use crate::model::params::{DampingLoad, DampingModel, LoadMode, ModelParameters};
use crate::numerics::periodic::{KnotError, PeriodicTable};
use drive::Drive;
use flange::Flange;
use nalgebra::{Matrix2, Vector2};
use std::f64::consts::PI;
use std::sync::Arc;

/// Number of reals in the state vector (see the module docs).
pub const STATE_LEN: usize = 9;
/// q = r1 th1 - r2 th2, the DTE \[m\].
pub const DTE: usize = 0;
/// v = q' \[m/s\].
pub const DTE_RATE: usize = 1;
/// s, base-circle travel within the mesh cycle \[m\].
pub const PHASE: usize = 2;
/// w1, pinion speed \[rad/s\].
pub const OMEGA1: usize = 3;
/// W_in, input work \[J\].
pub const WORK_IN: usize = 4;
/// W_loss, mesh dissipation \[J\].
pub const WORK_LOSS: usize = 5;
/// psi, twist of the speed-held drive's spring \[rad\] (`drive`, D2).
pub const DRIVE_TWIST: usize = 6;
/// psi_s, twist of the gear's shaft to the next flange \[rad\] (`flange`, F2).
pub const SHAFT_TWIST: usize = 7;
/// W_L, work of the load torque T_L on the gear since t_0 \[J\] (so that the
/// pinion torque's work is W_in + W_L).
pub const LOAD_WORK: usize = 8;

pub type StateVector = [f64; STATE_LEN];

/// Contact regime of eq. (2).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Contact {
    /// x > b: drive-side flanks in contact.
    Drive,
    /// |x| <= b: teeth separated.
    Separated,
    /// x < -b: back-side flanks in contact.
    Back,
}

impl Contact {
    /// FMU `contactState`: 1 drive side, 0 separated, -1 back side.
    pub fn code(self) -> i32 {
        match self {
            Contact::Drive => 1,
            Contact::Separated => 0,
            Contact::Back => -1,
        }
    }

    pub fn from_code(code: i32) -> Option<Contact> {
        match code {
            1 => Some(Contact::Drive),
            0 => Some(Contact::Separated),
            -1 => Some(Contact::Back),
            _ => None,
        }
    }

    /// The regime of eq. (2) for the relative displacement x \[m\] and the half backlash b \[m\].
    pub fn classify(x: f64, half_backlash: f64) -> Contact {
        if x > half_backlash {
            Contact::Drive
        } else if x < -half_backlash {
            Contact::Back
        } else {
            Contact::Separated
        }
    }
}

/// The complete dynamic state: continuous part, mesh-cycle count, regime, segment.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct DynState {
    pub y: StateVector,
    /// Completed mesh cycles; total pinion base travel = cycles p_b + y[PHASE] \[m\].
    pub cycles: i64,
    pub contact: Contact,
    /// Index of the smooth table segment that contains y[PHASE].
    pub segment: usize,
    /// t_0 of the nominal rigid rotation that th1, th2 are measured from \[s\].
    pub origin_time: f64,
    /// The DTE q(t_0) \[m\], so that phi2 = (r1 phi1 - (q - q(t_0)))/r2
    /// starts at 0.
    pub origin_dte: f64,
    /// psi_0 of the gear's shaft (`flange`, F2) \[rad\]; 0 in torque load mode.
    pub shaft_origin_twist: f64,
}

/// Everything the right-hand side computes at one state (SI units).
#[derive(Clone, Copy, Debug)]
pub struct MeshForces {
    /// The interpolated coefficients at the clamped phase.
    pub coefficients: Coefficients,
    /// x = q - e \[m\].
    pub relative_displacement: f64,
    /// delta of eq. (2) \[m\].
    pub deflection: f64,
    /// k delta \[N\].
    pub spring_force: f64,
    /// Gear speed w2 = (r1 w1 - v)/r2 \[rad/s\].
    pub omega2: f64,
    /// Damper torques on pinion and gear \[N m\].
    pub damping_torque1: f64,
    pub damping_torque2: f64,
    /// Traction torques on pinion and gear \[N m\].
    pub traction_torque1: f64,
    pub traction_torque2: f64,
    /// sum_n D_n of the pairs whose film acts \[N s/m\] (0 when separated for EHL models).
    pub acting_damping: f64,
    /// sum_n F_sn of the acting pairs \[N\].
    pub friction_force: f64,
}

/// The right-hand side at one state (`Dynamics::derivatives`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rhs {
    /// dy/dt in the state layout of the module docs.
    pub dy: StateVector,
    /// Mesh force along the LOA, `Dynamics::mesh_force` \[N\].
    pub mesh_force: f64,
    /// The ste e(s) used \[m\].
    pub ste: f64,
    /// The knot interval used: the hint of a nearby evaluation.
    pub interval: usize,
}

/// Number of interpolated coefficients per knot (`Coefficients`).
const N_COEF: usize = 10;

/// What the right-hand side needs from the mesh table at one phase, summed
/// over the pairs in contact (SI units). Tabulated once per knot from the
/// `MeshTable` and interpolated linearly between knots like the table
/// itself (products such as D_n R1n^2 are tabulated, then interpolated:
/// the same O(ds^2) accuracy as the table, and 10 numbers instead of 33).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Coefficients {
    /// k \[N/m\].
    pub stiffness: f64,
    /// e \[m\].
    pub ste: f64,
    /// tan^2(phi) sum D_n, LOA damping of eq. (11c) \[N s/m\].
    pub pitch_damping: f64,
    /// C_mesh of eq. (10c): sum D_n R1n^2, sum D_n R1n R2n, sum D_n R2n^2 \[N m s\].
    pub c11: f64,
    pub c12: f64,
    pub c22: f64,
    /// Traction torques at drive-side contact \[N m\]: sum R1 (F_s - F_r), -sum R2 (F_s + F_r)
    /// (EhlPitch: pitch radii; EhlFull: pair radii).
    pub traction_torque1: f64,
    pub traction_torque2: f64,
    /// sum D_n \[N s/m\] and sum F_sn \[N\].
    pub damping_sum: f64,
    pub sliding_traction_sum: f64,
}

impl Coefficients {
    /// C_mesh of eq. (10c), [c11, -c12; -c12, c22] \[N m s\].
    #[inline(always)]
    pub fn c_mesh(&self) -> Matrix2<f64> {
        Matrix2::new(self.c11, -self.c12, -self.c12, self.c22)
    }

    fn to_array(self) -> [f64; N_COEF] {
        [
            self.stiffness,
            self.ste,
            self.pitch_damping,
            self.c11,
            self.c12,
            self.c22,
            self.traction_torque1,
            self.traction_torque2,
            self.damping_sum,
            self.sliding_traction_sum,
        ]
    }

    fn from_array(a: [f64; N_COEF]) -> Coefficients {
        Coefficients {
            stiffness: a[0],
            ste: a[1],
            pitch_damping: a[2],
            c11: a[3],
            c12: a[4],
            c22: a[5],
            traction_torque1: a[6],
            traction_torque2: a[7],
            damping_sum: a[8],
            sliding_traction_sum: a[9],
        }
    }
}

/// The knots of `Coefficients` (as arrays), periodic and bucket-indexed like
/// the `MeshTable` they come from.
type CoefficientTable = PeriodicTable<[f64; N_COEF]>;

/// The right-hand-side coefficients of one mesh-table point for `model`
/// (sums over the pairs in contact).
fn point_coefficients(
    p: &MeshPoint,
    model: DampingModel,
    tan2_phi: f64,
    pitch_radii: (f64, f64),
) -> Coefficients {
    let mut c = Coefficients {
        stiffness: p.stiffness,
        ste: p.ste,
        ..Default::default()
    };
    for q in p.pairs.iter().filter(|q| q.in_contact) {
        c.damping_sum += q.damping;
        c.sliding_traction_sum += q.sliding_traction;
        c.c11 += q.damping * q.radius1 * q.radius1;
        c.c12 += q.damping * q.radius1 * q.radius2;
        c.c22 += q.damping * q.radius2 * q.radius2;
        let (ra, rb) = match model {
            DampingModel::EhlPitch => pitch_radii,
            _ => (q.radius1, q.radius2),
        };
        c.traction_torque1 += ra * (q.sliding_traction - q.rolling_traction);
        c.traction_torque2 -= rb * (q.sliding_traction + q.rolling_traction);
    }
    c.pitch_damping = tan2_phi * c.damping_sum;
    c
}

/// The coefficient table of `mesh` for `model` (one knot per table knot).
fn coefficient_table(
    mesh: &MeshModel,
    model: DampingModel,
    tan2_phi: f64,
    pitch_radii: (f64, f64),
) -> Result<CoefficientTable, KnotError> {
    let knots = mesh
        .table
        .knots()
        .map(|(phase, p)| {
            (
                phase,
                point_coefficients(p, model, tan2_phi, pitch_radii).to_array(),
            )
        })
        .collect();
    PeriodicTable::new(mesh.table.period(), knots)
}

/// The gear-pair dynamics: constants, the mesh model and the segment map.
#[derive(Clone, Debug, PartialEq)]
pub struct Dynamics {
    mesh: MeshModel,
    model: DampingModel,
    /// Modal data for zeta(t): eq. (14) for EhlPitch, the mesh-mode
    /// projection of eq. (10c) for EhlFull (`damping` module doc), so that
    /// the FMU's zeta and `gearpair study` are one computation.
    modal: ModalData,
    r1: f64,
    r2: f64,
    j1: f64,
    j2: f64,
    /// Half backlash b \[m\].
    half_backlash: f64,
    /// Nominal speeds Omega1, Omega2 = Omega1 r1/r2 \[rad/s\].
    omega1_nominal: f64,
    omega2_nominal: f64,
    /// tan^2(phi) [-].
    tan2_phi: f64,
    /// sqrt(k_m m_e) \[N s/m\].
    critical_scale: f64,
    zeta_constant: f64,
    /// c = 2 zeta sqrt(k_m m_e) for ConstantZeta \[N s/m\].
    constant_damping: f64,
    /// 2 pi sqrt(m_e / k_max) with the largest stiffness k_max of the cycle \[s\].
    shortest_natural_period: f64,
    /// Segment boundaries in phase: 0 = b_0 < b_1 < ... < b_n = p_b.
    boundaries: Vec<f64>,
    /// Per segment: (lower bound, next_down(upper bound)) \[m\].
    clamp_bounds: Vec<(f64, f64)>,
    /// Per segment: first and last knot-interval index inside it.
    segment_intervals: Vec<(usize, usize)>,
    coefficients: CoefficientTable,
    /// The pinion drive (`drive`).
    drive: Drive,
    /// The gear's load (`flange`).
    flange: Flange,
    /// 1/J1, 1/J2 \[1/(kg m^2)\], 1/r2 \[1/m\].
    inv_j1: f64,
    inv_j2: f64,
    inv_r2: f64,
    /// The mesh-mode shape (th1', th2') per unit LOA velocity v, measured
    /// from the pair's rigid-body rotation W (module docs, "Full EHL
    /// damping") \[rad/m\].
    mode_shape: (f64, f64),
    /// Pitch-point radii r1 tan(phi), r2 tan(phi) \[m\].
    pitch_radii: (f64, f64),
    /// c_add = 2 zetaAdditional sqrt(k_m m_e) \[N s/m\] (module docs).
    additional_damping: f64,
    zeta_additional: f64,
    /// The operating map the table follows (module docs, "Operating map");
    /// `None`: the single-point table of initialization.
    map: Option<Arc<OperatingMap>>,
    /// speedMin of the map: the tractions scale with w1/speedMin below it
    /// \[rad/s\] (0 without a map).
    traction_speed: f64,
    damping_load: DampingLoad,
    /// Speed and oil temperature of the current table (for the dynamic-load
    /// look-up) \[rad/s\], \[K\].
    table_speed: f64,
    table_temperature: f64,
    /// Composite RMS roughness sigma of the flanks \[m\] (0 = smooth), for
    /// the output filmParameter.
    roughness: f64,
}

fn range_error(field: &'static str, value: f64, allowed: &str) -> ModelError {
    ParamError {
        field,
        value,
        allowed: allowed.into(),
    }
    .into()
}

impl Dynamics {
    /// Validates the dynamic parameters and the mesh model and prepares the
    /// constants. Errors name the field, its value and the allowed range.
    pub fn new(params: &ModelParameters, mesh: MeshModel) -> Result<Dynamics, ModelError> {
        // Finite, and each parameter inside its own range (J1, J2 >= 0,
        // zetaConstant >= 0, 0 < maxStepMeshFraction <= 1, ...): the
        // parameter specification, model::param_spec.
        params.check_ranges()?;
        // The inertias in use (0 = derived from the geometry) are > 0.
        let (j1, j2) = params.inertias();
        if !(j1 > 0.0) {
            return Err(range_error("J1", j1, "> 0 kg m^2 (0 = from the geometry)"));
        }
        if !(j2 > 0.0) {
            return Err(range_error("J2", j2, "> 0 kg m^2 (0 = from the geometry)"));
        }
        let checks = [
            ("baseRadius1", mesh.base_radius1),
            ("baseRadius2", mesh.base_radius2),
            ("meanMeshStiffness", mesh.mean_stiffness),
            ("equivalentMass", mesh.equivalent_mass),
            ("basePitch", mesh.base_pitch),
        ];
        for (field, v) in checks {
            if !(v.is_finite() && v > 0.0) {
                return Err(range_error(field, v, "a finite number > 0 (mesh model)"));
            }
        }
        if !(mesh.backlash.is_finite() && mesh.backlash >= 0.0) {
            return Err(range_error(
                "backlash",
                mesh.backlash,
                "a finite number >= 0",
            ));
        }
        let phi = mesh.operating_pressure_angle;
        if !(phi > 0.0 && phi < PI / 2.0) {
            return Err(range_error(
                "operatingPressureAngle",
                phi,
                "0 < phi < pi/2 rad",
            ));
        }
        if (mesh.table.period() - mesh.base_pitch).abs() > 1e-9 * mesh.base_pitch {
            return Err(TableError::PeriodMismatch {
                period: mesh.table.period(),
                base_pitch: mesh.base_pitch,
            }
            .into());
        }
        let mut max_stiffness: f64 = 0.0;
        let mut boundaries = vec![0.0];
        let mut previous: Option<f64> = None;
        for (phase, point) in mesh.table.knots() {
            if !(point.stiffness >= 0.0) {
                return Err(TableError::NegativeStiffness {
                    phase,
                    stiffness: point.stiffness,
                }
                .into());
            }
            max_stiffness = max_stiffness.max(point.stiffness);
            if previous == Some(phase) && phase > 0.0 && phase < mesh.base_pitch {
                boundaries.push(phase);
            }
            previous = Some(phase);
        }
        boundaries.push(mesh.table.period());
        let (r1, r2) = (mesh.base_radius1, mesh.base_radius2);
        let ratio = r1 / r2;
        let j_eff = j1 + j2 * ratio * ratio;
        let mode_shape = (j2 * ratio / (r2 * j_eff), -j1 / (r2 * j_eff));
        let critical_scale = (mesh.mean_stiffness * mesh.equivalent_mass).sqrt();
        let tan2_phi = phi.tan().powi(2);
        let pitch_radii = (r1 * phi.tan(), r2 * phi.tan());
        let coefficients = coefficient_table(&mesh, params.damping_model, tan2_phi, pitch_radii)?;
        let drive = Drive::new(&params.drive, j1, j2, r1, r2)?;
        let flange = Flange::new(&params.load)?;
        let shortest_natural_period =
            2.0 * PI * (mesh.equivalent_mass / max_stiffness.max(f64::MIN_POSITIVE)).sqrt();
        let clamp_bounds = boundaries
            .windows(2)
            .map(|w| (w[0], w[1].next_down()))
            .collect();
        let segment_intervals = boundaries
            .windows(2)
            .map(|w| {
                let phases = coefficients.phases();
                let inside: Vec<usize> = (0..phases.len() - 1)
                    .filter(|&k| {
                        let (a, b) = (phases[k], phases[k + 1]);
                        b > a && a >= w[0] && b <= w[1]
                    })
                    .collect();
                (
                    inside.first().copied().unwrap_or(0),
                    inside.last().copied().unwrap_or(0),
                )
            })
            .collect();
        Ok(Dynamics {
            clamp_bounds,
            segment_intervals,
            shortest_natural_period,
            coefficients,
            drive,
            flange,
            inv_j1: 1.0 / j1,
            inv_j2: 1.0 / j2,
            inv_r2: 1.0 / r2,
            mode_shape,
            pitch_radii,
            additional_damping: 2.0 * params.zeta_additional * critical_scale,
            zeta_additional: params.zeta_additional,
            roughness: params.surface.composite_roughness(),
            map: None,
            traction_speed: 0.0,
            damping_load: params.damping_load,
            table_speed: params.nominal_speed,
            table_temperature: params.oil_temperature,
            model: params.damping_model,
            modal: ModalData::from_model(&mesh, params),
            r1,
            r2,
            j1,
            j2,
            half_backlash: mesh.backlash / 2.0,
            omega1_nominal: params.nominal_speed,
            omega2_nominal: params.nominal_speed * r1 / r2,
            tan2_phi,
            critical_scale,
            zeta_constant: params.zeta_constant,
            constant_damping: 2.0 * params.zeta_constant * critical_scale,
            boundaries,
            mesh,
        })
    }

    pub fn mesh(&self) -> &MeshModel {
        &self.mesh
    }

    /// Attaches the operating map (module docs, "Operating map") to
    /// dynamics whose table is the map's table at `at` (built by
    /// `pipeline::initialize_mapped`, or restored from an FMU state), and
    /// derives the table's modal data. Nothing is re-interpolated, so a
    /// restored table continues bit-identically.
    pub fn attach_map(&mut self, map: Arc<OperatingMap>, at: &OperatingPoint) {
        self.traction_speed = map.range.speed.0;
        self.map = Some(map);
        self.table_speed = at.speed;
        self.table_temperature = at.oil_temperature;
        self.derive_from_table();
    }

    /// The operating map, if the table follows one.
    pub fn map(&self) -> Option<&Arc<OperatingMap>> {
        self.map.as_ref()
    }

    /// Re-interpolates the table at `lookup` (the clamped point `at`) in
    /// place, with its coefficients and modal data. No allocation.
    pub fn refill(&mut self, lookup: &Lookup, at: &OperatingPoint) {
        let Some(map) = self.map.clone() else {
            return;
        };
        map.fill_at(lookup, &mut self.mesh.table);
        self.table_speed = at.speed;
        self.table_temperature = at.oil_temperature;
        self.derive_from_table();
    }

    /// The coefficient table, the modal k_m and the shortest natural period
    /// from the current mesh table (the same function of the table at
    /// initialization, after a refill and after a restore).
    fn derive_from_table(&mut self) {
        let (model, tan2, radii) = (self.model, self.tan2_phi, self.pitch_radii);
        let mut max_stiffness: f64 = 0.0;
        for (c, (_, p)) in self
            .coefficients
            .points_mut()
            .iter_mut()
            .zip(self.mesh.table.knots())
        {
            *c = point_coefficients(p, model, tan2, radii).to_array();
            max_stiffness = max_stiffness.max(p.stiffness);
        }
        self.modal.mean_stiffness = crate::gear::mean_mesh_stiffness(&self.mesh.table);
        self.shortest_natural_period =
            2.0 * PI * (self.mesh.equivalent_mass / max_stiffness.max(f64::MIN_POSITIVE)).sqrt();
    }

    pub fn damping_model(&self) -> DampingModel {
        self.model
    }

    /// Half backlash b \[m\].
    pub fn half_backlash(&self) -> f64 {
        self.half_backlash
    }

    pub fn base_radii(&self) -> (f64, f64) {
        (self.r1, self.r2)
    }

    pub fn inertias(&self) -> (f64, f64) {
        (self.j1, self.j2)
    }

    /// The pinion drive (`drive`): mode, k_d, c_d.
    pub fn drive(&self) -> &Drive {
        &self.drive
    }

    /// The gear's load (`flange`): mode, k_s, c_s.
    pub fn flange(&self) -> &Flange {
        &self.flange
    }

    /// The load torque T_L on the gear \[N m\] at state `y` (T2, or eq. F1).
    pub fn load_torque(&self, y: &StateVector, inputs: &Inputs) -> f64 {
        let w2 = (self.r1 * y[OMEGA1] - y[DTE_RATE]) * self.inv_r2;
        self.flange
            .torque(inputs.t2, y[SHAFT_TWIST], w2, inputs.flange_speed)
            .0
    }

    /// The quasi-static mesh torque on the pinion \[N m\] at state `y`: r1 F
    /// with the LOA force F = m_e (r1 T_p / J1 + r2 T_L / J2) that gives both
    /// rigid gears the same base-circle acceleration under the pinion torque
    /// T_p and the load torque T_L (eqs. 10a,b without the mesh vibration;
    /// the force of `initial_state`). In a steady run F = T1/r1; in a run-up
    /// it lies between T_p and T_L r1/r2 by the inertias. The tractions'
    /// torques are left out: they vary within the mesh cycle, the operating
    /// point of the map should not.
    pub fn quasi_static_torque(&self, y: &StateVector, inputs: &Inputs) -> f64 {
        let m_e = 1.0 / (self.r1 * self.r1 * self.inv_j1 + self.r2 * self.r2 * self.inv_j2);
        let force = m_e
            * (self.r1 * self.pinion_torque(y, inputs) * self.inv_j1
                + self.r2 * self.load_torque(y, inputs) * self.inv_j2);
        self.r1 * force
    }

    /// The pair's rigid-body speed W \[rad/s\] at state `y` (`drive`, D3):
    /// the pinion speed without the mesh vibration, which the mesh forces
    /// cannot change.
    pub fn rigid_body_speed(&self, y: &StateVector) -> f64 {
        let w2 = (self.r1 * y[OMEGA1] - y[DTE_RATE]) * self.inv_r2;
        self.drive.rigid_body_speed(y[OMEGA1], w2)
    }

    /// The pinion torque T_p \[N m\] at state `y` (T1, or eq. D1 of `drive`).
    pub fn pinion_torque(&self, y: &StateVector, inputs: &Inputs) -> f64 {
        let w2 = (self.r1 * y[OMEGA1] - y[DTE_RATE]) * self.inv_r2;
        let (tp, _) = self.drive.torque(
            inputs.t1,
            inputs.reference_speed,
            y[DRIVE_TWIST],
            y[OMEGA1],
            w2,
        );
        tp
    }

    /// Nominal speeds (Omega1, Omega2) \[rad/s\].
    pub fn nominal_speeds(&self) -> (f64, f64) {
        (self.omega1_nominal, self.omega2_nominal)
    }

    /// Shortest undamped natural period 2 pi sqrt(m_e / k_max) \[s\] (eq. 12a
    /// with the largest stiffness of the cycle).
    pub fn shortest_natural_period(&self) -> f64 {
        self.shortest_natural_period
    }

    /// Segment boundaries (phases of the table jumps plus 0 and p_b) \[m\].
    pub fn segment_boundaries(&self) -> &[f64] {
        &self.boundaries
    }

    pub fn segment_count(&self) -> usize {
        self.boundaries.len() - 1
    }

    /// (lower, upper) phase of a segment \[m\].
    pub fn segment_bounds(&self, segment: usize) -> (f64, f64) {
        (self.boundaries[segment], self.boundaries[segment + 1])
    }

    /// The segment holding `phase` in [0, p_b]: lower <= phase < upper when
    /// moving forward, lower < phase <= upper when moving backward.
    pub fn segment_of(&self, phase: f64, forward: bool) -> usize {
        let n = self.segment_count();
        for i in 0..n {
            let (lo, hi) = self.segment_bounds(i);
            let inside = if forward {
                phase >= lo && phase < hi
            } else {
                phase > lo && phase <= hi
            };
            if inside {
                return i;
            }
        }
        if forward { n - 1 } else { 0 }
    }

    /// Moves the state across the upper (forward) or lower (backward)
    /// boundary of its segment, wrapping the phase at the period boundary
    /// (the cycle count changes, the travel cycles p_b + s is unchanged).
    pub fn cross_boundary(&self, state: &mut DynState, forward: bool) {
        let n = self.segment_count();
        if forward {
            if state.segment + 1 >= n {
                state.segment = 0;
                state.y[PHASE] -= self.mesh.base_pitch;
                state.cycles += 1;
            } else {
                state.segment += 1;
            }
        } else if state.segment == 0 {
            state.segment = n - 1;
            state.y[PHASE] += self.mesh.base_pitch;
            state.cycles -= 1;
        } else {
            state.segment -= 1;
        }
    }

    /// `phase` clamped into `segment`: [lower, next_down(upper)], so that a
    /// phase just beyond a jump still gets the segment's own side of it.
    #[inline(always)]
    fn clamp_phase(&self, phase: f64, segment: usize) -> f64 {
        let (lo, hi) = self.clamp_bounds[segment];
        phase.max(lo).min(hi)
    }

    /// The full table point at `phase` in `segment` (outputs only).
    pub fn mesh_point(&self, phase: f64, segment: usize) -> MeshPoint {
        self.mesh.table.eval(self.clamp_phase(phase, segment))
    }

    /// The right-hand-side coefficients at `phase` in `segment`, and the
    /// knot interval they come from.
    ///
    /// `hint` is the knot interval found for a nearby phase (e.g. the
    /// previous RK4 stage), or `None`. If that interval or a neighbour holds
    /// `phase` it is used directly (knot intervals never straddle a segment
    /// bound, so no clamping is needed and the result is bit-identical to the
    /// full look-up); otherwise the full look-up of the phase clamped into
    /// the segment runs.
    #[inline(always)]
    pub fn coefficients(
        &self,
        phase: f64,
        segment: usize,
        hint: Option<usize>,
    ) -> (Coefficients, usize) {
        // Only intervals of this segment qualify (a stage may overshoot the
        // segment; the full look-up then clamps).
        let t = &self.coefficients;
        let (first, last) = self.segment_intervals[segment];
        if let Some(hint) = hint
            && hint >= first
            && hint <= last
        {
            for k in [hint, hint + 1, hint.wrapping_sub(1)] {
                if k >= first && k <= last && t.holds(k, phase) {
                    return (Coefficients::from_array(t.eval_at(k, phase)), k);
                }
            }
        }
        let clamped = self.clamp_phase(phase, segment);
        let k = t.interval(clamped);
        (Coefficients::from_array(t.eval_at(k, clamped)), k)
    }

    /// x = q - e(s) \[m\] in the given segment.
    #[inline]
    pub fn relative_displacement(&self, y: &StateVector, segment: usize) -> f64 {
        y[DTE] - self.coefficients(y[PHASE], segment, None).0.ste
    }

    /// All mesh forces at state `y`, with the force law of `contact` (eq. 2,
    /// applied without re-checking |x| vs b) and the table segment `segment`.
    #[inline(always)]
    pub fn forces(&self, y: &StateVector, contact: Contact, segment: usize) -> MeshForces {
        self.forces_with(
            y,
            contact,
            segment,
            self.coefficients(y[PHASE], segment, None).0,
        )
    }

    /// The mesh-table point whose film acts at state `y`: the table's at
    /// the phase, or with `DampingLoad::Dynamic` the map's at the dynamic
    /// load of `spring_force` (module docs, "Dynamic load").
    pub fn acting_point(&self, y: &StateVector, segment: usize, spring_force: f64) -> MeshPoint {
        let phase = self.clamp_phase(y[PHASE], segment);
        match (&self.map, self.damping_load) {
            (Some(map), DampingLoad::Dynamic) => {
                map.eval_point(&self.dynamic_lookup(map, spring_force), phase)
            }
            _ => self.mesh.table.eval(phase),
        }
    }

    /// The map look-up at the current table's speed and oil temperature and
    /// the torque T_eq = r1 abs(k delta) of the dynamic load.
    #[inline]
    fn dynamic_lookup(&self, map: &OperatingMap, spring_force: f64) -> Lookup {
        map.lookup(&OperatingPoint {
            speed: self.table_speed,
            torque: self.r1 * spring_force.abs(),
            oil_temperature: self.table_temperature,
        })
    }

    /// The traction factor of the map below speedMin: w1 / speedMin in
    /// [-1, 1] (module docs, "Near standstill"); 1 without a map.
    #[inline(always)]
    fn traction_factor(&self, w1: f64) -> f64 {
        if self.traction_speed > 0.0 {
            (w1 / self.traction_speed).clamp(-1.0, 1.0)
        } else {
            1.0
        }
    }

    /// `forces` with the table coefficients already evaluated.
    #[inline(always)]
    fn forces_with(
        &self,
        y: &StateVector,
        contact: Contact,
        segment: usize,
        mut c: Coefficients,
    ) -> MeshForces {
        let b = self.half_backlash;
        let x = y[DTE] - c.ste;
        let deflection = match contact {
            Contact::Drive => x - b,
            Contact::Separated => 0.0,
            Contact::Back => x + b,
        };
        let spring_force = c.stiffness * deflection;
        let w1 = y[OMEGA1];
        if self.damping_load == DampingLoad::Dynamic
            && contact != Contact::Separated
            && let Some(map) = &self.map
        {
            // The film's fields at the dynamic load; k and e stay the
            // quasi-static table's (module docs, "Dynamic load").
            let phase = self.clamp_phase(y[PHASE], segment);
            let point = map.eval_point(&self.dynamic_lookup(map, spring_force), phase);
            let d = point_coefficients(&point, self.model, self.tan2_phi, self.pitch_radii);
            c = Coefficients {
                stiffness: c.stiffness,
                ste: c.ste,
                ..d
            };
        }
        let v = y[DTE_RATE];
        let omega2 = (self.r1 * w1 - v) * self.inv_r2;
        let in_contact = contact != Contact::Separated;
        let drive = contact == Contact::Drive;
        let (mut damping_torque1, mut damping_torque2) = (0.0, 0.0);
        let (mut traction_torque1, mut traction_torque2) = (0.0, 0.0);
        let (mut acting_damping, mut friction_force) = (0.0, 0.0);
        match self.model {
            DampingModel::ConstantZeta => {
                let f = self.constant_damping * v;
                damping_torque1 = -self.r1 * f;
                damping_torque2 = self.r2 * f;
            }
            DampingModel::EhlPitch if in_contact => {
                let f = c.pitch_damping * v;
                damping_torque1 = -self.r1 * f;
                damping_torque2 = self.r2 * f;
                acting_damping = c.damping_sum;
            }
            DampingModel::EhlFull if in_contact => {
                // th1', th2' of the mesh mode, from the rigid-body rotation
                // (module docs, "Full EHL damping").
                let th1_rate = self.mode_shape.0 * v;
                let th2_rate = self.mode_shape.1 * v;
                // tau_d = -C_mesh (th1', th2') (eq. 10a,b with 10c).
                let tau = -(c.c_mesh() * Vector2::new(th1_rate, th2_rate));
                damping_torque1 = tau.x;
                damping_torque2 = tau.y;
                acting_damping = c.damping_sum;
            }
            _ => {}
        }
        if self.additional_damping > 0.0 {
            // zetaAdditional: a dashpot on the LOA, always active (module docs).
            let f = self.additional_damping * v;
            damping_torque1 -= self.r1 * f;
            damping_torque2 += self.r2 * f;
        }
        if drive && self.model != DampingModel::ConstantZeta {
            let s = self.traction_factor(w1);
            traction_torque1 = s * c.traction_torque1;
            traction_torque2 = s * c.traction_torque2;
            friction_force = s * c.sliding_traction_sum;
        }
        MeshForces {
            coefficients: c,
            relative_displacement: x,
            deflection,
            spring_force,
            omega2,
            damping_torque1,
            damping_torque2,
            traction_torque1,
            traction_torque2,
            acting_damping,
            friction_force,
        }
    }

    /// The right-hand side dy/dt of eqs. (10a,b) in the state of the module
    /// docs (derivatives of q, v, s, w1, W_in, W_loss, psi, psi_s), with the mesh force
    /// along the LOA (`mesh_force`) and the ste e(s) used. `hint`: a knot
    /// interval near `y[PHASE]` or `None` (see `coefficients`; the result
    /// does not depend on it); the interval used is returned as the next
    /// evaluation's hint.
    #[inline(always)]
    pub fn derivatives(
        &self,
        y: &StateVector,
        contact: Contact,
        segment: usize,
        inputs: &Inputs,
        hint: Option<usize>,
    ) -> Rhs {
        let (c, k) = self.coefficients(y[PHASE], segment, hint);
        let f = self.forces_with(y, contact, segment, c);
        let w1 = y[OMEGA1];
        let w2 = f.omega2;
        let tau1 = f.damping_torque1 + f.traction_torque1;
        let tau2 = f.damping_torque2 + f.traction_torque2;
        let (tp, twist_rate) =
            self.drive
                .torque(inputs.t1, inputs.reference_speed, y[DRIVE_TWIST], w1, w2);
        let (tl, shaft_rate) =
            self.flange
                .torque(inputs.t2, y[SHAFT_TWIST], w2, inputs.flange_speed);
        let w1_dot = (tp - self.r1 * f.spring_force + tau1) * self.inv_j1;
        let w2_dot = (-tl + self.r2 * f.spring_force + tau2) * self.inv_j2;
        let dy = [
            y[DTE_RATE],
            self.r1 * w1_dot - self.r2 * w2_dot,
            self.r1 * w1,
            w1_dot,
            tp * w1 - tl * w2,
            -(w1 * tau1 + w2 * tau2),
            twist_rate,
            shaft_rate,
            tl * w2,
        ];
        Rhs {
            dy,
            mesh_force: self.mesh_force(&f),
            ste: f.coefficients.ste,
            interval: k,
        }
    }

    /// Mesh force along the LOA \[N\]: spring plus damper, the force that
    /// gives the pinion its mesh torque, F = k delta - tau1_d / r1
    /// (= k delta + c v for ConstantZeta and EhlPitch).
    pub fn mesh_force(&self, f: &MeshForces) -> f64 {
        f.spring_force - f.damping_torque1 / self.r1
    }

    /// Mesh power loss \[W\] (module docs).
    pub fn power_loss(&self, y: &StateVector, f: &MeshForces) -> f64 {
        -(y[OMEGA1] * (f.damping_torque1 + f.traction_torque1)
            + f.omega2 * (f.damping_torque2 + f.traction_torque2))
    }

    /// The state at rest relative to the nominal rotation, at the quasi-static
    /// equilibrium deflection for the inputs (no relative acceleration:
    /// F = m_e [r1 (T1 + tau1_f)/J1 + r2 (T2 - tau2_f)/J2], from eqs. 10a,b
    /// with r1 w1' = r2 w2'; for balanced T2 = T1 r2/r1 this is F = T1/r1),
    /// at mesh phase 0, w1 = Omega1, w2 = Omega2, the drive spring relaxed
    /// (psi = 0; T1 is the pinion torque T_p of eq. D1 there when the
    /// reference speed is the nominal one).
    pub fn initial_state(&self, inputs: &Inputs, start_time: f64) -> DynState {
        let forward = self.omega1_nominal >= 0.0;
        let segment = self.segment_of(0.0, forward);
        let mut y = [0.0; STATE_LEN];
        y[OMEGA1] = self.omega1_nominal;
        // The shaft starts twisted to carry T2 (`flange`, psi_0).
        let shaft_origin_twist = match self.flange.mode {
            LoadMode::Shaft => inputs.t2 / self.flange.stiffness,
            LoadMode::Torque => 0.0,
        };
        y[SHAFT_TWIST] = shaft_origin_twist;
        let probe = self.forces(&y, Contact::Drive, segment);
        let tp = self.pinion_torque(&y, inputs);
        let tl = self.load_torque(&y, inputs);
        let m_e = 1.0 / (self.r1 * self.r1 / self.j1 + self.r2 * self.r2 / self.j2);
        let force = m_e
            * (self.r1 * (tp + probe.traction_torque1) / self.j1
                + self.r2 * (tl - probe.traction_torque2) / self.j2);
        let b = self.half_backlash;
        let k = probe.coefficients.stiffness;
        let x = if force > 0.0 && k > 0.0 {
            force / k + b
        } else if force < 0.0 && k > 0.0 {
            force / k - b
        } else {
            0.0
        };
        y[DTE] = x + probe.coefficients.ste;
        DynState {
            y,
            cycles: 0,
            contact: Contact::classify(x, b),
            segment,
            origin_time: start_time,
            origin_dte: y[DTE],
            shaft_origin_twist,
        }
    }

    /// Re-bases the shaft twist on the angles at a communication point
    /// (`flange`, F2): psi_s = phi2 - phi_f + psi_0. No-op in torque load
    /// mode.
    pub fn rebase_shaft(&self, state: &mut DynState, inputs: &Inputs) {
        if self.flange.mode == LoadMode::Shaft {
            let phi1 = self.travel(state) / self.r1;
            let phi2 = (self.r1 * phi1 - (state.y[DTE] - state.origin_dte)) * self.inv_r2;
            state.y[SHAFT_TWIST] = phi2 - inputs.flange_angle + state.shaft_origin_twist;
        }
    }

    /// Total pinion base travel cycles p_b + s since the origin \[m\].
    pub fn travel(&self, state: &DynState) -> f64 {
        state.cycles as f64 * self.mesh.base_pitch + state.y[PHASE]
    }

    /// The FMU outputs at time `time` (docs/fmu.md "Outputs"; the overload
    /// outputs are the slave's and left 0 here).
    ///
    /// - phi1 = (cycles p_b + s)/r1, the pinion's absolute rotation since
    ///   t_0; phi2 = (r1 phi1 - (q - q(t_0)))/r2, the gear's (both 0 at t_0);
    /// - angularAcceleration1 = w1', angularAcceleration2 = w2' = (r1 w1' -
    ///   v')/r2 from the right-hand side at the state (eqs. 10a,b; they jump
    ///   where the contact regime or the table does);
    /// - theta1 = phi1 - phi1(t_0) - Omega1 (t - t_0), theta2 = (r1 theta1 - dte)/r2;
    /// - meshDamping = sum_n D_n acting (for ConstantZeta the equivalent
    ///   2 zeta sqrt(k_m m_e)/tan^2(phi), so that eq. 14 holds for every model);
    /// - zeta: eq. (14) (ConstantZeta: zetaConstant);
    /// - rollAngle = (s_A + s)/r1, the newest pair's pinion roll angle;
    /// - toothPairs: pairs on the path of contact, 0 while separated;
    /// - centralFilm / maxEffectiveViscosity from the table, 0 while separated;
    /// - filmParameter = centralFilm / sigma at the most loaded pair
    ///   (`mixed::SMOOTH_FILM_PARAMETER` for smooth flanks, and while
    ///   separated: no asperity contact);
    /// - asperityLoadShare = sum W_a / sum W_n of the acting pairs' table
    ///   loads, frictionCoefficient = sum abs(F_sn) / sum W_n (the mean
    ///   friction coefficient of the contacts, weighted by their loads; the
    ///   traction scale of the standstill factor included); 0 while
    ///   separated and for the constant-zeta model (no tractions).
    pub fn outputs(&self, time: f64, state: &DynState, inputs: &Inputs) -> Outputs {
        let y = &state.y;
        let f = self.forces(y, state.contact, state.segment);
        let theta1 =
            self.travel(state) / self.r1 - self.omega1_nominal * (time - state.origin_time);
        let theta2 = (self.r1 * theta1 - y[DTE]) / self.r2;
        let separated = state.contact == Contact::Separated;
        let (mesh_damping, zeta) = match self.model {
            DampingModel::ConstantZeta => {
                (self.constant_damping / self.tan2_phi, self.zeta_constant)
            }
            _ => (f.acting_damping, 0.0),
        };
        let point = self.acting_point(y, state.segment, f.spring_force);
        // zeta of the damping that acts (0 while separated): eq. (14), or
        // for EhlFull the mesh-mode projection (`damping::ModalData::zeta`),
        // plus zetaAdditional (always active).
        let zeta = if self.model == DampingModel::ConstantZeta || f.acting_damping == 0.0 {
            zeta
        } else {
            self.modal.zeta(self.model, &point)
        } + self.zeta_additional;
        let mesh_damping = mesh_damping + self.additional_damping / self.tan2_phi;
        let pairs = point.pairs.iter().filter(|p| p.in_contact);
        let most_loaded = pairs
            .clone()
            .max_by(|a, b| a.load.total_cmp(&b.load))
            .map(|p| p.central_film)
            .unwrap_or(0.0);
        let max_visc = pairs
            .clone()
            .map(|p| p.max_effective_viscosity)
            .fold(0.0, f64::max);
        let (film_parameter, asperity_load_share, friction_coefficient) =
            self.friction_outputs(&point, separated, most_loaded, y[OMEGA1]);
        let phi1 = self.travel(state) / self.r1;
        let dy = self
            .derivatives(y, state.contact, state.segment, inputs, None)
            .dy;
        let w1_dot = dy[OMEGA1];
        Outputs {
            omega1: y[OMEGA1],
            omega2: f.omega2,
            theta1,
            theta2,
            dte: y[DTE],
            mesh_deflection: f.deflection,
            mesh_force: self.mesh_force(&f),
            mesh_stiffness: f.coefficients.stiffness,
            ste: f.coefficients.ste,
            mesh_damping,
            zeta,
            roll_angle: (self.mesh.sap_position + y[PHASE]) / self.r1,
            tooth_pairs: if separated {
                0
            } else {
                point.pair_count() as i32
            },
            contact_state: state.contact.code(),
            friction_force: f.friction_force,
            mesh_power_loss: self.power_loss(y, &f),
            central_film: if separated { 0.0 } else { most_loaded },
            max_effective_viscosity: if separated { 0.0 } else { max_visc },
            film_parameter,
            asperity_load_share,
            friction_coefficient,
            drive_torque: self.pinion_torque(y, inputs),
            load_torque: self.load_torque(y, inputs),
            drive_work: y[WORK_IN] + y[LOAD_WORK],
            load_work: y[LOAD_WORK],
            mesh_loss_energy: y[WORK_LOSS],
            phi1,
            phi2: (self.r1 * phi1 - (y[DTE] - state.origin_dte)) * self.inv_r2,
            angular_acceleration1: w1_dot,
            angular_acceleration2: (self.r1 * w1_dot - dy[DTE_RATE]) * self.inv_r2,
            ..Outputs::default()
        }
        .without_negative_zero()
    }

    /// (filmParameter, asperityLoadShare, frictionCoefficient) of `outputs`
    /// at the acting table point (see there).
    fn friction_outputs(
        &self,
        point: &MeshPoint,
        separated: bool,
        most_loaded_film: f64,
        w1: f64,
    ) -> (f64, f64, f64) {
        if separated {
            return (SMOOTH_FILM_PARAMETER, 0.0, 0.0);
        }
        let film_parameter = if self.roughness > 0.0 {
            (most_loaded_film / self.roughness).min(SMOOTH_FILM_PARAMETER)
        } else {
            SMOOTH_FILM_PARAMETER
        };
        if self.model == DampingModel::ConstantZeta {
            return (film_parameter, 0.0, 0.0);
        }
        let (mut load, mut asperity, mut friction) = (0.0, 0.0, 0.0);
        for p in point.pairs.iter().filter(|p| p.in_contact) {
            load += p.load.abs();
            asperity += p.asperity_load.abs();
            friction += p.sliding_traction.abs();
        }
        if !(load > 0.0) {
            return (film_parameter, 0.0, 0.0);
        }
        let scale = self.traction_factor(w1).abs();
        (film_parameter, asperity / load, scale * friction / load)
    }

    /// (mean, max, min) of zeta(t) of eq. (14) over one mesh cycle of the
    /// table (all pairs of the table in contact); ConstantZeta: zetaConstant.
    pub fn zeta_statistics(&self) -> (f64, f64, f64) {
        let za = self.zeta_additional;
        if self.model == DampingModel::ConstantZeta {
            let z = self.zeta_constant + za;
            return (z, z, z);
        }
        let st =
            crate::mesh::damping::cycle_stats(&self.mesh.table, |p| self.modal.zeta(self.model, p));
        (st.mean + za, st.max + za, st.min + za)
    }

    /// Kinetic energy J1 w1^2/2 + J2 w2^2/2 \[J\].
    pub fn kinetic_energy(&self, state: &DynState) -> f64 {
        let f = self.forces(&state.y, state.contact, state.segment);
        0.5 * self.j1 * state.y[OMEGA1].powi(2) + 0.5 * self.j2 * f.omega2.powi(2)
    }

    /// Strain energy k delta^2 / 2 of the mesh spring \[J\].
    pub fn strain_energy(&self, state: &DynState) -> f64 {
        let f = self.forces(&state.y, state.contact, state.segment);
        0.5 * f.coefficients.stiffness * f.deflection * f.deflection
    }
}
