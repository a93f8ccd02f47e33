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
//! - (2) backlash, with q = r1 th1 - r2 th2 \[m\] and each flank's unloaded
//!   separation e_A(s) (drive flanks), e_B(s) (back flanks; see "Four
//!   quadrants"): delta = q - e_A - b (q - e_A > b, drive side), 0
//!   (separated), q + e_B + b (q + e_B < -b, back side). For one table
//!   (e_B = -e_A, a table built by hand) this is LK2011's x = q - e.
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
//! - `DampingModel::EhlFull`, eq. (10c) with eq. (7): each pair's Couette
//!   shear D_n (u2n - u1n) on its actual sliding speed (see "Full EHL
//!   damping" below), split for the outputs into the damper (the part of
//!   the vibration) and the sliding traction (the part of the rigid-body
//!   rotation);
//! - in addition, for the EHL models, `zetaAdditional`: a dashpot c_add =
//!   2 zetaAdditional sqrt(k_m m_e) on v (k_m at the start values), always
//!   active, for the bearings and the structure that the film does not
//!   cover (docs/fmu.md, "Operating map"); 0 in `ModelParameters::default`,
//!   0.02 in the FMU's default experiment. Not added to the constant model,
//!   whose zetaConstant is the whole mesh damping;
//!
//! and the traction torques of eq. (10a,b) (EHL models only, either flank in
//! contact): tau1_f = sum_n R1n (F_sn - F_rn), tau2_f = -sum_n R2n (F_sn +
//! F_rn) (`EhlPitch` uses the pitch-point radii R1 = r1 tan(phi), R2 = r2
//! tan(phi) as in eq. (12a); `EhlFull` the radii of each pair from the
//! table), with F_rn signed by the pair's entrainment (its table value is
//! the magnitude in the direction of entrainment).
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
//! rotation when the speed changes. s = 0 at t_0 is the table's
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
//!   for |x| <= b (zetaAdditional stays active). In back-side contact the
//!   back flanks' own table acts (next section).
//!
//! # Four quadrants (docs/damping.md, "Four quadrants")
//!
//! Which flank carries the load is decided by the sign of the mesh force
//! (the regime of eq. 2: the torque's sign in a steady run), which contact
//! history its film has by the direction of rotation: the driving member's
//! flank meets the contact from its root to its tip. With the pinion driving
//! (forward drive on the drive flanks, reverse drive on the back flanks)
//! the contact runs from the pinion's root to its tip, with the gear driving
//! (forward coast on the back flanks, reverse coast on the drive flanks)
//! from the gear's root to its tip. The mesh model holds the drive flanks'
//! table with the pinion-driven film (`MeshModel::table`) and with the
//! gear-driven one (`reverse_table`; `mesh::damping`, "Pass families").
//! Here:
//!
//! - the drive flanks take `table` in forward rotation, `reverse_table` in
//!   reverse rotation;
//! - the back flanks at phase s are in the drive flanks' configuration at
//!   c_B - s (`gear::flanks` F1, from the involutes and the pinion's tooth
//!   thickness): their table is the drive flanks' read backwards from c_B
//!   (`flanks::Mirror`; k, e, the loads and radii of those pairs) with the
//!   other film (`reverse_table` in forward rotation, `table` in reverse);
//!   the teeth are symmetric (one tooth form and one set of modifications
//!   per gear, on both flanks), so their load sharing is the drive flanks'
//!   at the same contact positions;
//! - both flanks' right-hand-side coefficients are one table on the union of
//!   both knot sets (`flanks::Merge`): a jump of either table is a segment
//!   bound, and one look-up serves either flank;
//! - the direction is the one of the operating map's tracked point (its
//!   speed's sign, with a hysteresis band about zero), set at a refill
//!   (`refill`, `attach_map`), or `set_reverse`; without a map the sign of
//!   nominalSpeed.
//!
//! # Full EHL damping: the film's shear on the actual sliding speeds
//!
//! LK2011's eq. (7) splits the Couette traction of pair n on the pinion into
//! D_n (R2n th2' - R1n th1') + D_n (U2 - U1): the damping of eq. (10c) and
//! the sliding traction of eq. (9) (F_sn = D_n (U2 - U1): the same sum of
//! eta*/h, the film does not know the split). Together they are D_n (u2n -
//! u1n), D_n times the pair's actual sliding speed u1n - u2n = R1n w1 - R2n
//! w2 (eq. 3), and that is how the dynamics apply them: with a_n = (R1n,
//! -R2n), tau_shear = -C_mesh (w1, w2), C_mesh = sum_n D_n a_n a_n^T of eq.
//! (10c) acting on the absolute speeds. C_mesh is symmetric positive
//! semi-definite (D_n >= 0: clamped at 0 where an interpolated table
//! undershoots), so the shear's power (w1, w2) C_mesh (w1, w2)^T = sum_n
//! D_n (u1n - u2n)^2 is >= 0: the film cannot give energy back in any
//! direction of rotation, on either flank, at any speed. It needs no
//! nominal rotation: a run-up, a speed change or reverse rotation change the
//! sliding speeds themselves. At the table's speed and without vibration it
//! is eq. (9)'s F_sn exactly; its vibration part (the speeds less those of
//! the rigid-body rotation W, `drive` D3) is the damper of eq. (10c) with
//! th1', th2' of the mesh mode, reported as `damping_torque` (meshForce);
//! the rest, D_n (R2n r1/r2 - R1n) W, as the sliding traction
//! (frictionForce = its sum).
//!
//! The rolling (Poiseuille) traction acts against the entrainment: f_rn =
//! F_rn sat(u_n / u_ref,n) on each flank, with u_n = u1n + u2n, F_rn >= 0
//! the table's value (the pass's, in the direction of entrainment; clamped
//! at 0 where the transient, compressible film gives a value below it:
//! down to -1.4e-5 of the pair load at the pitch point of the slowest, most
//! loaded map corner) and sat(z) = max(-1, min(1, z)); u_ref,n is u_n at the
//! reference speed w_ref (below, "Near standstill"). Its power f_rn u_n is
//! >= 0.
//!
//! `EhlPitch` keeps LK2011's eqs. (11c) and (12a): the damper c v on the LOA
//! velocity (power c v^2 >= 0), the rolling traction at the pitch radii as
//! above, and the sliding traction sum_n F_sn (the table's, scaled to the
//! rigid-body speed) at the pitch radii, where the flanks do not slide: it
//! does no work on the rigid-body rotation and excites the mesh mode, its
//! power -tan(phi) sum F_sn v has either sign. Model 1 is therefore not
//! dissipative sample by sample (tests/dissipation.rs measures it); model
//! 2 is.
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
//! 2 knots x 42 fields).
//!
//! **Near standstill.** Below speedMin (start-up, w1 -> 0, reverse
//! rotation) the full-film EHL model does not hold. The film damping holds
//! the map's speedMin value (bounded, the slowest film mapped; the film of
//! the direction of rotation, which changes when the tracked speed passes
//! through a band of the tracking tolerance about zero). Its shear acts on
//! the actual sliding speeds as above, so the sliding friction falls
//! linearly to 0 with the speed; the rolling traction scales with each
//! pair's entrainment speed below its value at w_ref = speedMin (without a
//! map: abs(nominalSpeed), the table's speed), sat(u_n / u_ref,n). Both stay
//! bounded and dissipative through zero speed (a stated regularization).
//! On rough flanks the boundary friction of the asperity contact acts on
//! the actual sliding speeds too, regularized below
//! [`BOUNDARY_SLIDING_SPEED`]; below speedMin its asperity load is the
//! speedMin film's, held like the film.
//!
//! # Mesh power loss (definition)
//!
//! P_loss = -(w1 (tau1_d + tau1_f) + w2 (tau2_d + tau2_f)) \[W\]: minus the
//! power that the non-elastic mesh forces (damper and tractions) deliver to
//! the two bodies. The dynamics evaluate it as a sum of terms, each >= 0 in
//! floating point, for ConstantZeta (c v^2) and EhlFull:
//!
//! ```text
//! P_loss = w^T C_mesh w + sum_n f_rn (u1n + u2n) + c_add v^2     (EhlFull)
//! ```
//!
//! with w = (w1, w2) and w^T C_mesh w = sum_n D_n (u1n - u2n)^2 taken as
//! c11 (w1 - (c12/c11) w2)^2 + max(c22 - c12^2/c11, 0) w2^2
//! (`Coefficients::shear_power`; C_mesh's entries are tabulated per knot
//! and blended, and a blend of positive semi-definite matrices is one), and
//! each f_rn (u1n + u2n) with f_rn of the sign of u1n + u2n (where every
//! pair's entrainment is beyond its reference the tabulated sums sum_n R1n
//! F_rn, sum_n R2n F_rn serve, times sign(W), w1 and w2 having that sign
//! then; below it the pairs' own values). So it is >= 0 with no tolerance,
//! and W_loss, its RK4 integral with positive weights, never falls
//! (tests/dissipation.rs); the torque form above agrees with it to
//! round-off (~1e-16 of its terms). For EhlPitch
//! it is c v^2 + c_add v^2 plus the tractions' power (above). The time
//! integral W_loss closes the energy balance: W_in = Delta(J1 w1^2/2 + J2
//! w2^2/2) + Delta(k delta^2/2) + W_loss (for constant k and e; a varying
//! k(s), e(s) adds the parametric work; `tests/dynamics_energy.rs` checks
//! the balance).
//!
//! # Mesh force (output)
//!
//! meshForce = k delta - tau1_d / r1: the LOA force that gives the pinion its
//! spring + damper torque (= k delta + c v for ConstantZeta and EhlPitch;
//! tractions are reported separately as frictionForce = sum F_sn).
//!
//! # Transmission error (outputs)
//!
//! All along the line of action, + where the gear lags the pinion: dte =
//! r1 th1 - r2 th2 (the state q), which carries the backlash offset (the
//! drive flanks touch at x = q - e = b); ste = e(s), the unloaded geometric
//! error of the profiles (0 for unmodified teeth); the loaded transmission
//! error is q - b = e + delta in drive-side contact (e plus the mesh
//! deflection of eq. 2), what a transmission-error rig measures with the
//! drive flanks as its zero.
//!
//! # Unphysical state
//!
//! A state no gear pair can reach means the host is feeding the FMU
//! something that is not a drivetrain, most often an explicit coupling that
//! has gone unstable at its communication step (`flange`, "Communication
//! step"). The integrator stops a step at the first substep beyond either
//! bound (`Dynamics::unphysical`): a base-circle speed of either gear above
//! `BASE_SPEED_LIMIT` (the burst speed of a steel rim), or |q| beyond the
//! backlash plus half a base pitch (the loaded teeth would have passed
//! through each other: a mesh force of hundreds of times the tooth
//! strength). The slave returns the step as failed (fmi2Discard) with the
//! likely cause and the communication step that would be safe.

pub mod drive;
pub mod flange;
pub mod flanks;
pub mod integrator;

use crate::mesh::damping::ModalData;
use crate::mesh::mixed::SMOOTH_FILM_PARAMETER;
use crate::mesh::operating_map::{Lookup, OperatingMap, OperatingPoint};
use crate::model::error::{ModelError, ParamError, TableError};
use crate::model::io::{Inputs, Outputs};
use crate::model::mesh_model::MeshModel;
use crate::model::mesh_table::{MAX_PAIRS, MeshPoint, MeshTable};
use crate::model::params::{DampingLoad, DampingModel, LoadMode, ModelParameters};
use crate::numerics::periodic::{KnotError, PeriodicTable};
use drive::Drive;
use flange::Flange;
use flanks::{Merge, Mirror, planned_point};
use nalgebra::Matrix2;
use std::f64::consts::PI;
use std::sync::Arc;

/// Number of reals in the state vector (see the module docs).
pub const STATE_LEN: usize = 9;

/// Largest base-circle speed of either gear a state may show \[m/s\]
/// (module docs, "Unphysical state"): the hoop stress rho v^2 of a thin
/// rotating steel ring (rho = 7850 kg/m^3) reaches 2 GPa, the tensile
/// strength of the strongest gear steels, at sqrt(2e9 / 7850) = 505 m/s.
/// The fastest gears in service run below 200 m/s at the pitch line.
pub const BASE_SPEED_LIMIT: f64 = 500.0;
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
    /// x of eq. (2) \[m\]: q - e_A (drive flanks; also while separated) or
    /// q + e_B (back flanks: delta = x + b), e_A, e_B the two flanks'
    /// unloaded separations (module docs, "Four quadrants").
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
    /// sum_n F_sn of the acting pairs \[N\]: eq. (9) at the rigid-body
    /// speed, D_n (U2 - U1) with U1 = R1n W, U2 = R2n W r1/r2.
    pub friction_force: f64,
    /// Power taken by the damper and the tractions \[W\] (module docs,
    /// "Mesh power loss"): for ConstantZeta and EhlFull a sum of terms each
    /// >= 0 in floating point.
    pub power_loss: f64,
}

/// The right-hand side at one state (`Dynamics::derivatives`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rhs {
    /// dy/dt in the state layout of the module docs.
    pub dy: StateVector,
    /// Mesh force along the LOA, `Dynamics::mesh_force` \[N\].
    pub mesh_force: f64,
    /// The unloaded separations (e_A, e_B) of the drive and back flanks at
    /// the phase \[m\] (`Dynamics::flank_coefficients`).
    pub ste: (f64, f64),
    /// The knot interval used: the hint of a nearby evaluation.
    pub interval: usize,
}

/// Reals per pair slot in `Coefficients` (the rolling traction's and the
/// boundary friction's).
const PAIR_COEF: usize = 5;

/// Reals before the pairs in `Coefficients`' array.
const HEAD_COEF: usize = 15;

/// Number of interpolated coefficients of one flank per knot (`Coefficients`).
const N_COEF: usize = HEAD_COEF + PAIR_COEF * MAX_PAIRS;

/// One pair's rolling traction at one phase (SI units).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PairCoefficients {
    /// R1n, R2n \[m\].
    pub radius1: f64,
    pub radius2: f64,
    /// F_rn >= 0 in the direction of entrainment \[N\] (eq. 9; module docs,
    /// "Full EHL damping", for the clamp).
    pub rolling_traction: f64,
    /// 1/u_ref = 1 / ((R1n + R2n r1/r2) w_ref), u_ref the sum of the
    /// surface speeds u1 + u2 of the pair at the reference speed w_ref: the
    /// rolling traction scales with the pair's entrainment speed below it
    /// (module docs, "Near standstill") \[s/m\].
    pub inverse_entrainment: f64,
    /// mu_b W_an: the boundary friction of the pair's asperity contact
    /// (`mesh::mixed`; 0 for smooth flanks) \[N\].
    pub boundary: f64,
}

/// The sliding speed below which the boundary friction of the asperity
/// contact, mu_b W_a sign(u2 - u1) (`mesh::mixed`), grows linearly with it
/// instead of jumping (a regularization of the Coulomb law, so that the
/// force is a continuous, dissipative function of the state through zero
/// sliding at the pitch point and at standstill) \[m/s\]. It is below the
/// kinematic sliding speed 2.4 um from the pitch point at 2000 rpm
/// (0.42 m/s per mm there), and the slope mu_b W_a / v it gives, at most
/// 0.1 x the pair load per mm/s, leaves the explicit RK4 step well inside
/// its stability region (h x tan^2(phi) mu_b W / (v m_e) < 0.3 at the
/// example's substep and full load on the asperities).
pub const BOUNDARY_SLIDING_SPEED: f64 = 1.0e-3;

/// What the right-hand side needs from the table of one flank at one phase
/// (SI units). Tabulated once per knot from the `MeshTable` and
/// interpolated linearly between knots like the table itself (products
/// such as D_n R1n^2 are tabulated, then interpolated: the same O(ds^2)
/// accuracy as the table; a blend of positive semi-definite C_mesh is
/// positive semi-definite).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Coefficients {
    /// k \[N/m\].
    pub stiffness: f64,
    /// e of the flank (e_A, or e_B of the back flanks) \[m\].
    pub ste: f64,
    /// tan^2(phi) sum D_n, LOA damping of eq. (11c) \[N s/m\].
    pub pitch_damping: f64,
    /// sum_n F_sn of the table (eq. 9 at the table's speed and direction),
    /// the sliding traction of eq. (12a) (EhlPitch) \[N\].
    pub sliding_traction: f64,
    /// sum_n D_n >= 0 (D_n clamped at 0: an interpolated table may
    /// undershoot) \[N s/m\].
    pub damping: f64,
    /// C_mesh of eq. (10c): sum D_n R1n^2, sum D_n R1n R2n, sum D_n R2n^2
    /// \[N m s\].
    pub c11: f64,
    pub c12: f64,
    pub c22: f64,
    /// sum D_n R1n, sum D_n R2n \[N s\] (the sliding traction at the
    /// rigid-body speed W: sum_n D_n (R2n r1/r2 - R1n) W).
    pub d1: f64,
    pub d2: f64,
    /// The number of pairs in contact (a real, for the blend), whose
    /// rolling tractions come first in `pairs` (the rest zero). The same
    /// pairs are in contact at both ends of a knot interval (contact
    /// changes at jumps only), so the blend keeps them apart.
    pub active: f64,
    /// sum_n F_rn, sum_n R1n F_rn, sum_n R2n F_rn \[N\], \[N m\]: the
    /// rolling traction where every pair's entrainment is beyond its
    /// reference (`Dynamics::rolling_saturated`).
    pub rolling: f64,
    pub rolling1: f64,
    pub rolling2: f64,
    /// sum_n mu_b W_an \[N\] (0 for smooth flanks: no boundary friction).
    pub boundary: f64,
    /// Each pair's rolling traction (needed below the reference speed
    /// only; zero when the look-up left them out).
    pub pairs: [PairCoefficients; MAX_PAIRS],
}

impl Coefficients {
    /// sum_n D_n \[N s/m\].
    pub fn damping_sum(&self) -> f64 {
        self.damping
    }

    /// The entries of C_mesh of eq. (10c) \[N m s\].
    pub fn c11(&self) -> f64 {
        self.c11
    }
    pub fn c12(&self) -> f64 {
        self.c12
    }
    pub fn c22(&self) -> f64 {
        self.c22
    }

    /// C_mesh of eq. (10c), [c11, -c12; -c12, c22] \[N m s\]: symmetric
    /// positive semi-definite, sum_n D_n a_n a_n^T with a_n = (R1n, -R2n).
    pub fn c_mesh(&self) -> Matrix2<f64> {
        Matrix2::new(self.c11, -self.c12, -self.c12, self.c22)
    }

    /// The power (w1, w2) C_mesh (w1, w2)^T of the Couette shear, sum_n D_n
    /// (R1n w1 - R2n w2)^2 \[W\], as c11 (w1 - (c12/c11) w2)^2 + s w2^2 with
    /// the Schur complement s = c22 - c12^2/c11 (>= 0 for a positive
    /// semi-definite C_mesh; taken as max(s, 0), which differs from it by
    /// round-off for one pair, where s = 0): a sum of non-negative
    /// floating-point terms, >= 0 with no tolerance.
    #[inline(always)]
    pub fn shear_power(&self, w1: f64, w2: f64) -> f64 {
        if self.c11 > 0.0 {
            let r = self.c12 / self.c11;
            let a = w1 - r * w2;
            self.c11 * a * a + (self.c22 - self.c12 * r).max(0.0) * w2 * w2
        } else {
            self.c22.max(0.0) * w2 * w2
        }
    }

    fn to_array(self) -> [f64; N_COEF] {
        let mut a = [0.0; N_COEF];
        a[..HEAD_COEF].copy_from_slice(&[
            self.stiffness,
            self.ste,
            self.pitch_damping,
            self.sliding_traction,
            self.damping,
            self.c11,
            self.c12,
            self.c22,
            self.d1,
            self.d2,
            self.active,
            self.rolling,
            self.rolling1,
            self.rolling2,
            self.boundary,
        ]);
        for (j, p) in self.pairs.iter().enumerate() {
            let o = HEAD_COEF + PAIR_COEF * j;
            a[o..o + PAIR_COEF].copy_from_slice(&[
                p.radius1,
                p.radius2,
                p.rolling_traction,
                p.inverse_entrainment,
                p.boundary,
            ]);
        }
        a
    }

    #[inline(always)]
    fn from_slice(a: &[f64]) -> Coefficients {
        let mut c = Coefficients {
            stiffness: a[0],
            ste: a[1],
            pitch_damping: a[2],
            sliding_traction: a[3],
            damping: a[4],
            c11: a[5],
            c12: a[6],
            c22: a[7],
            d1: a[8],
            d2: a[9],
            active: a[10],
            rolling: a[11],
            rolling1: a[12],
            rolling2: a[13],
            boundary: a[14],
            ..Default::default()
        };
        if a.len() < N_COEF {
            return c;
        }
        for (j, p) in c.pairs.iter_mut().enumerate() {
            let o = HEAD_COEF + PAIR_COEF * j;
            *p = PairCoefficients {
                radius1: a[o],
                radius2: a[o + 1],
                rolling_traction: a[o + 2],
                inverse_entrainment: a[o + 3],
                boundary: a[o + 4],
            };
        }
        c
    }
}

/// The knots of both flanks' `Coefficients` (drive, then back), on the
/// union of both tables' knots (`flanks::Merge`).
type CoefficientTable = PeriodicTable<[f64; 2 * N_COEF]>;

/// The right-hand-side coefficients of one mesh-table point (the pairs in
/// contact), with the rolling traction's reference speed `reference_speed`
/// (`PairCoefficients::inverse_entrainment`), the speed ratio r1/r2 and
/// the boundary friction coefficient mu_b of the asperity contact.
fn point_coefficients(
    p: &MeshPoint,
    tan2_phi: f64,
    reference_speed: f64,
    speed_ratio: f64,
    boundary_friction: f64,
) -> Coefficients {
    let mut c = Coefficients {
        stiffness: p.stiffness,
        ste: p.ste,
        ..Default::default()
    };
    for q in p.pairs.iter().filter(|q| q.in_contact) {
        let d = q.damping.max(0.0);
        c.damping += d;
        c.c11 += d * q.radius1 * q.radius1;
        c.c12 += d * q.radius1 * q.radius2;
        c.c22 += d * q.radius2 * q.radius2;
        c.d1 += d * q.radius1;
        c.d2 += d * q.radius2;
        c.sliding_traction += q.sliding_traction;
        let fr = q.rolling_traction.max(0.0);
        c.rolling += fr;
        c.rolling1 += q.radius1 * fr;
        c.rolling2 += q.radius2 * fr;
        let entrainment = (q.radius1 + q.radius2 * speed_ratio) * reference_speed;
        c.pairs[c.active as usize] = PairCoefficients {
            radius1: q.radius1,
            radius2: q.radius2,
            rolling_traction: q.rolling_traction.max(0.0),
            inverse_entrainment: if entrainment > 0.0 {
                1.0 / entrainment
            } else {
                f64::MAX
            },
            boundary: boundary_friction * q.asperity_load.abs(),
        };
        c.boundary += c.pairs[c.active as usize].boundary;
        c.active += 1.0;
    }
    c.pitch_damping = tan2_phi * c.damping;
    c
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
    /// Both flanks' coefficients on the union of their knots (`flanks`).
    coefficients: CoefficientTable,
    /// The back flanks' table for the current direction of rotation
    /// (module docs, "Four quadrants"), from `mirror`.
    back_table: MeshTable,
    mirror: Mirror,
    merge: Merge,
    /// The tables' film is that of reverse rotation (the tracked rigid-body
    /// speed is negative): the drive flanks take `MeshModel::reverse_table`,
    /// the back flanks `MeshModel::table`.
    reverse: bool,
    /// The start value of T1 is negative: the back flanks carry the start
    /// load (`zeta_statistics`).
    start_on_back: bool,
    /// W = rigid_weights.0 w1 + rigid_weights.1 w2, the rigid-body speed
    /// (`drive`, D3) \[-\].
    rigid_weights: (f64, f64),
    /// r1/r2 \[-\].
    speed_ratio: f64,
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
    /// The reference speed of the rolling traction w_ref (module docs,
    /// "Near standstill"): speedMin of the map, or abs(nominalSpeed) of a
    /// table without one \[rad/s\].
    traction_speed: f64,
    damping_load: DampingLoad,
    /// Speed and oil temperature of the current table (for the dynamic-load
    /// look-up) \[rad/s\], \[K\].
    table_speed: f64,
    table_temperature: f64,
    /// Composite RMS roughness sigma of the flanks \[m\] (0 = smooth), for
    /// the output filmParameter.
    roughness: f64,
    /// mu_b, the boundary friction coefficient of the asperity contact
    /// (`mesh::mixed`; acts where the table has asperity load).
    boundary_friction: f64,
}

/// An existing drive-table knot within this fraction of p_b of c_B is
/// taken as the start of the back flanks' table (`gear::flanks` F1); a
/// shift of ~1e-11 m, far below any table spacing.
const BACK_PHASE_SNAP: f64 = 1.0e-9;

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
        let mut mesh = mesh;
        for (phase, point) in mesh.table.knots() {
            if !(point.stiffness >= 0.0) {
                return Err(TableError::NegativeStiffness {
                    phase,
                    stiffness: point.stiffness,
                }
                .into());
            }
        }
        if let Some(r) = &mesh.reverse_table
            && !r.phases().iter().eq(mesh.table.phases().iter())
        {
            return Err(TableError::Knots(KnotError::Ends).into());
        }
        // The back flanks' table starts at c_B (`gear::flanks` F1): a knot
        // of the drive table (an existing one within round-off, else one
        // inserted there; the map's tables have it).
        let back_phase = match mesh.back_flank_phase {
            Some(c) => {
                let pb = mesh.base_pitch;
                let c = crate::gear::flanks::wrap_phase(c, pb);
                let tol = BACK_PHASE_SNAP * pb;
                let near = mesh
                    .table
                    .phases()
                    .iter()
                    .copied()
                    .find(|x| (x - c).abs() <= tol);
                if near.is_none() {
                    mesh.table = crate::mesh::damping::insert_knots(&mesh.table, vec![c])?;
                    if let Some(r) = &mesh.reverse_table {
                        mesh.reverse_table = Some(crate::mesh::damping::insert_knots(r, vec![c])?);
                    }
                }
                Some(near.unwrap_or(c).min(pb.next_down()))
            }
            None => None,
        };
        let mirror = Mirror::new(mesh.table.phases(), back_phase)?;
        let reverse = params.nominal_speed < 0.0;
        let back_source = if reverse {
            &mesh.table
        } else {
            mesh.reverse_table.as_ref().unwrap_or(&mesh.table)
        };
        let back_table = mirror.table(back_source)?;
        let merge = Merge::new(mesh.table.phases(), back_table.phases());
        let mut boundaries = vec![0.0];
        boundaries.extend(merge.jumps());
        boundaries.push(mesh.table.period());
        let (r1, r2) = (mesh.base_radius1, mesh.base_radius2);
        let ratio = r1 / r2;
        let j_eff = j1 + j2 * ratio * ratio;
        let mode_shape = (j2 * ratio / (r2 * j_eff), -j1 / (r2 * j_eff));
        let rigid_weights = (j1 / j_eff, j2 * ratio / j_eff);
        let critical_scale = (mesh.mean_stiffness * mesh.equivalent_mass).sqrt();
        // zetaAdditional adds to the EHL damping only: zetaConstant is the
        // whole mesh damping of dampingModel 0 (film, bearings, structure).
        let zeta_additional = match params.damping_model {
            DampingModel::ConstantZeta => 0.0,
            _ => params.zeta_additional,
        };
        let tan2_phi = phi.tan().powi(2);
        let pitch_radii = (r1 * phi.tan(), r2 * phi.tan());
        let coefficients = CoefficientTable::new(
            mesh.table.period(),
            merge
                .phases
                .iter()
                .map(|&x| (x, [0.0; 2 * N_COEF]))
                .collect(),
        )?;
        let drive = Drive::new(&params.drive, j1, j2, r1, r2)?;
        let flange = Flange::new(&params.load)?;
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
        let mut dynamics = Dynamics {
            clamp_bounds,
            segment_intervals,
            shortest_natural_period: 0.0,
            coefficients,
            back_table,
            mirror,
            merge,
            reverse,
            start_on_back: params.nominal_torque < 0.0,
            rigid_weights,
            speed_ratio: ratio,
            drive,
            flange,
            inv_j1: 1.0 / j1,
            inv_j2: 1.0 / j2,
            inv_r2: 1.0 / r2,
            mode_shape,
            pitch_radii,
            additional_damping: 2.0 * zeta_additional * critical_scale,
            zeta_additional,
            roughness: params.surface.composite_roughness(),
            boundary_friction: params.surface.boundary_friction,
            map: None,
            traction_speed: params.nominal_speed.abs(),
            damping_load: params.damping_load,
            table_speed: params.nominal_speed.abs(),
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
        };
        dynamics.derive_from_table();
        // k_m of zeta stays the mesh model's (derive_from_table takes the
        // table's, which is the same number for the model's own table).
        dynamics.modal.mean_stiffness = dynamics.mesh.mean_stiffness;
        Ok(dynamics)
    }

    pub fn mesh(&self) -> &MeshModel {
        &self.mesh
    }

    /// Attaches the operating map (module docs, "Operating map") to
    /// dynamics whose tables are the map's tables at `at` (built by
    /// `pipeline::initialize_mapped`, or restored from an FMU state; the
    /// sign of `at.speed` is the direction of rotation the tables are for),
    /// and derives the tables' modal data. Nothing is re-interpolated, so a
    /// restored table continues bit-identically.
    pub fn attach_map(&mut self, map: Arc<OperatingMap>, at: &OperatingPoint) {
        self.traction_speed = map.range.speed.0;
        self.map = Some(map);
        self.table_speed = at.speed.abs();
        self.table_temperature = at.oil_temperature;
        self.reverse = at.speed < 0.0;
        self.derive_from_table();
    }

    /// The operating map, if the table follows one.
    pub fn map(&self) -> Option<&Arc<OperatingMap>> {
        self.map.as_ref()
    }

    /// Re-interpolates the tables at `lookup` (the clamped point `at`,
    /// whose sign of speed is the direction of rotation) in place, with
    /// their coefficients and modal data. No allocation.
    pub fn refill(&mut self, lookup: &Lookup, at: &OperatingPoint) {
        let Some(map) = self.map.clone() else {
            return;
        };
        map.fill_at(
            lookup,
            &mut self.mesh.table,
            self.mesh.reverse_table.as_mut(),
        );
        self.table_speed = at.speed.abs();
        self.table_temperature = at.oil_temperature;
        self.reverse = at.speed < 0.0;
        self.derive_from_table();
    }

    /// Is the film that of reverse rotation (module docs, "Four quadrants")?
    pub fn reverse(&self) -> bool {
        self.reverse
    }

    /// Sets the direction of rotation of the film (reverse: the drive
    /// flanks take the gear-driven film, the back flanks the pinion-driven
    /// one) without a map (the slave's tracker sets it with the map, at a
    /// refill). No allocation.
    pub fn set_reverse(&mut self, reverse: bool) {
        if reverse != self.reverse {
            self.reverse = reverse;
            self.derive_from_table();
        }
    }

    /// The drive flanks' table of the current direction.
    pub fn drive_table(&self) -> &MeshTable {
        match (&self.mesh.reverse_table, self.reverse) {
            (Some(r), true) => r,
            _ => &self.mesh.table,
        }
    }

    /// The back flanks' table of the current direction (module docs,
    /// "Four quadrants").
    pub fn back_table(&self) -> &MeshTable {
        &self.back_table
    }

    /// The back table, both flanks' coefficient tables, the modal k_m and
    /// the shortest natural period from the current mesh tables and
    /// direction (the same function of the tables at initialization, after
    /// a refill, a change of direction and a restore). No allocation.
    fn derive_from_table(&mut self) {
        let source = match (&self.mesh.reverse_table, self.reverse) {
            (Some(r), false) => r,
            _ => &self.mesh.table,
        };
        self.mirror.fill(source, &mut self.back_table);
        let (tan2, speed, ratio, mu) = (
            self.tan2_phi,
            self.traction_speed,
            self.speed_ratio,
            self.boundary_friction,
        );
        let drive = match (&self.mesh.reverse_table, self.reverse) {
            (Some(r), true) => r,
            _ => &self.mesh.table,
        };
        for (i, c) in self.coefficients.points_mut().iter_mut().enumerate() {
            let a = planned_point(drive, self.merge.drive[i]);
            let b = planned_point(&self.back_table, self.merge.back[i]);
            c[..N_COEF].copy_from_slice(&point_coefficients(&a, tan2, speed, ratio, mu).to_array());
            c[N_COEF..].copy_from_slice(&point_coefficients(&b, tan2, speed, ratio, mu).to_array());
        }
        let max_stiffness = self
            .mesh
            .table
            .knots()
            .map(|(_, p)| p.stiffness)
            .fold(0.0, f64::max);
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
            // A phase within round-off below 0 (a pair at rest at the
            // period boundary, w1 ~ 1e-14 rad/s) would round to exactly
            // p_b, which the last segment counts as crossed forward: the
            // next step would wrap it back, and so on at every substep
            // (the "chattering" abort of a start from standstill). It is
            // kept inside the segment, at most one ulp from p_b.
            state.y[PHASE] =
                (state.y[PHASE] + self.mesh.base_pitch).min(self.clamp_bounds[n - 1].1);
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

    /// The full drive-flank table point at `phase` in `segment` (outputs
    /// only; the table of the current direction).
    pub fn mesh_point(&self, phase: f64, segment: usize) -> MeshPoint {
        self.drive_table().eval(self.clamp_phase(phase, segment))
    }

    /// The full table point of the flank of `contact` (the back flanks for
    /// `Contact::Back`, the drive flanks otherwise) at `phase` in `segment`.
    pub fn flank_point(&self, phase: f64, segment: usize, contact: Contact) -> MeshPoint {
        let phase = self.clamp_phase(phase, segment);
        match contact {
            Contact::Back => self.back_table.eval(phase),
            _ => self.drive_table().eval(phase),
        }
    }

    /// The knot interval of the coefficient table holding `phase` in
    /// `segment`, and the phase to evaluate it at.
    ///
    /// `hint` is the knot interval found for a nearby phase (e.g. the
    /// previous RK4 stage), or `None`. If that interval or the next one
    /// holds `phase` it is used directly; otherwise the full look-up runs,
    /// of the phase itself when it is inside the segment, of the phase
    /// clamped into the segment when it is not. (Knot intervals never
    /// straddle a segment bound and clamping a phase inside the segment
    /// leaves it unchanged, so every path gives the same interval and
    /// phase.) An RK4 stage at the default substep lies several knot
    /// intervals from the previous one (a substep spans ~10 of the ~800
    /// intervals of both flanks' table at 2000 rpm); the hint serves the
    /// stages at the same time (the second and third, the fourth and the
    /// next step's first).
    #[inline(always)]
    fn interval(&self, phase: f64, segment: usize, hint: Option<usize>) -> (usize, f64) {
        // Only intervals of this segment qualify (a stage may overshoot the
        // segment; the full look-up then clamps).
        let t = &self.coefficients;
        let (first, last) = self.segment_intervals[segment];
        if let Some(hint) = hint
            && hint >= first
            && hint <= last
        {
            if t.holds(hint, phase) {
                return (hint, phase);
            }
            if hint < last && t.holds(hint + 1, phase) {
                return (hint + 1, phase);
            }
        }
        let (lo, hi) = self.clamp_bounds[segment];
        if phase >= lo && phase <= hi {
            return (t.interval(phase), phase);
        }
        let clamped = self.clamp_phase(phase, segment);
        (t.interval(clamped), clamped)
    }

    /// The drive flanks' right-hand-side coefficients at `phase` in
    /// `segment`, and the knot interval they come from (`interval`).
    #[inline(always)]
    pub fn coefficients(
        &self,
        phase: f64,
        segment: usize,
        hint: Option<usize>,
    ) -> (Coefficients, usize) {
        let (c, _, k) = self.flank_coefficients(phase, segment, hint, Contact::Drive);
        (c, k)
    }

    /// The right-hand-side coefficients of the flank of `contact` (the back
    /// flanks for `Contact::Back`, the drive flanks otherwise) at `phase` in
    /// `segment` (each pair's rolling traction only `with_pairs`), both
    /// flanks' unloaded separations (e_A, e_B) there, and the knot interval
    /// (`interval`; the blend is the table's `eval_at`).
    #[inline(always)]
    pub fn flank_coefficients(
        &self,
        phase: f64,
        segment: usize,
        hint: Option<usize>,
        contact: Contact,
    ) -> (Coefficients, (f64, f64), usize) {
        self.flank_lookup(self.model, phase, segment, hint, contact, true)
    }

    /// `flank_coefficients` with the damping model given (`self.model`;
    /// a constant at an inlined call site, `derivatives_as`).
    #[inline(always)]
    fn flank_lookup(
        &self,
        model: DampingModel,
        phase: f64,
        segment: usize,
        hint: Option<usize>,
        contact: Contact,
        with_pairs: bool,
    ) -> (Coefficients, (f64, f64), usize) {
        let (k, phase) = self.interval(phase, segment, hint);
        let t = &self.coefficients;
        let f = t.weight(k, phase);
        let (a, b) = (t.point(k), t.point(k + 1));
        let offset = if contact == Contact::Back { N_COEF } else { 0 };
        let ste = |i: usize| a[i] + f * (b[i] - a[i]);
        if model == DampingModel::ConstantZeta {
            // The constant damping reads only k and e of the flank (the
            // same arithmetic as the blend below, so bit-identical; the
            // film's coefficients stay 0).
            let c = Coefficients {
                stiffness: ste(offset),
                ste: ste(offset + 1),
                ..Coefficients::default()
            };
            return (c, (ste(1), ste(N_COEF + 1)), k);
        }
        // Two blends of fixed length (the head, then the pairs if asked).
        fn blend<const N: usize>(a: &[f64], b: &[f64], f: f64, out: &mut [f64]) {
            let (a, b): (&[f64; N], &[f64; N]) = match (a.try_into(), b.try_into()) {
                (Ok(a), Ok(b)) => (a, b),
                _ => return,
            };
            for i in 0..N {
                out[i] = a[i] + f * (b[i] - a[i]);
            }
        }
        let mut out = [0.0; N_COEF];
        let (head, pairs) = (
            offset..offset + HEAD_COEF,
            offset + HEAD_COEF..offset + N_COEF,
        );
        blend::<HEAD_COEF>(&a[head.clone()], &b[head], f, &mut out[..HEAD_COEF]);
        let n = if with_pairs || out[14] > 0.0 {
            blend::<{ N_COEF - HEAD_COEF }>(&a[pairs.clone()], &b[pairs], f, &mut out[HEAD_COEF..]);
            N_COEF
        } else {
            HEAD_COEF
        };
        (
            Coefficients::from_slice(&out[..n]),
            (ste(1), ste(N_COEF + 1)),
            k,
        )
    }

    /// Is every pair's entrainment speed at state (w1, w2) beyond its
    /// reference u_ref,n with the sign of the rigid-body speed W (module
    /// docs, "Full EHL damping")? Then each rolling traction is F_rn sign(W)
    /// and their sums do. The pair's entrainment is u_n = (R1n + R2n r1/r2)
    /// W + R1n (w1 - W) + R2n (w2 - W r1/r2), so abs(W) - max(abs(w1 - W),
    /// abs(w2 - W r1/r2) r2/r1) >= w_ref (and > 0) is enough.
    #[inline(always)]
    fn rolling_saturated(&self, w1: f64, w2: f64) -> bool {
        let w = self.rigid_weights.0 * w1 + self.rigid_weights.1 * w2;
        let vibration = (w1 - w)
            .abs()
            .max((w2 - w * self.speed_ratio).abs() / self.speed_ratio);
        let margin = w.abs() - vibration;
        margin > 0.0 && margin >= self.traction_speed
    }

    /// x = q - e(s) \[m\] of the drive flanks in the given segment.
    #[inline]
    pub fn relative_displacement(&self, y: &StateVector, segment: usize) -> f64 {
        y[DTE]
            - self
                .flank_coefficients(y[PHASE], segment, None, Contact::Drive)
                .1
                .0
    }

    /// The regime of eq. (2) at state `y` in `segment`, with each flank's
    /// own unloaded separation (module docs, "Four quadrants"): drive side
    /// if q - e_A > b, back side if q + e_B < -b, separated otherwise (for
    /// a table without back flanks, e_B = -e_A: `Contact::classify` of x =
    /// q - e).
    pub fn classify(&self, y: &StateVector, segment: usize) -> Contact {
        let (_, (e_a, e_b), _) = self.flank_coefficients(y[PHASE], segment, None, Contact::Drive);
        let b = self.half_backlash;
        if y[DTE] - e_a > b {
            Contact::Drive
        } else if y[DTE] + e_b < -b {
            Contact::Back
        } else {
            Contact::Separated
        }
    }

    /// All mesh forces at state `y`, with the force law of `contact` (eq. 2,
    /// applied without re-checking |x| vs b) and the table segment `segment`.
    #[inline(always)]
    pub fn forces(&self, y: &StateVector, contact: Contact, segment: usize) -> MeshForces {
        let (c, stes, _, saturated) = self.rhs_coefficients(self.model, y, segment, None, contact);
        self.forces_with(self.model, y, contact, segment, c, stes, saturated)
    }

    /// The coefficients of `flank_lookup` for the right-hand side at `y`,
    /// and whether every pair's rolling traction is saturated
    /// (`rolling_saturated`): only then are the pairs' own rolling
    /// tractions left out of the blend (EhlFull in contact otherwise
    /// needs them; the dynamic load takes them from the map).
    #[inline(always)]
    fn rhs_coefficients(
        &self,
        model: DampingModel,
        y: &StateVector,
        segment: usize,
        hint: Option<usize>,
        contact: Contact,
    ) -> (Coefficients, (f64, f64), usize, bool) {
        let w1 = y[OMEGA1];
        let w2 = (self.r1 * w1 - y[DTE_RATE]) * self.inv_r2;
        // Only the full EHL damping reads whether the rolling tractions
        // are saturated (`forces_with`).
        let saturated = model == DampingModel::EhlFull && self.rolling_saturated(w1, w2);
        let pairs = !saturated
            && model == DampingModel::EhlFull
            && contact != Contact::Separated
            && self.damping_load != DampingLoad::Dynamic;
        let (c, stes, k) = self.flank_lookup(model, y[PHASE], segment, hint, contact, pairs);
        (c, stes, k, saturated)
    }

    /// The mesh-table point whose film acts at state `y` in `contact`: the
    /// flank's table at the phase, or with `DampingLoad::Dynamic` the map's
    /// at the dynamic load of `spring_force` (module docs, "Dynamic load").
    pub fn acting_point(
        &self,
        y: &StateVector,
        segment: usize,
        contact: Contact,
        spring_force: f64,
    ) -> MeshPoint {
        match (&self.map, self.damping_load) {
            (Some(map), DampingLoad::Dynamic) => {
                self.dynamic_point(map, y[PHASE], segment, contact, spring_force)
            }
            _ => self.flank_point(y[PHASE], segment, contact),
        }
    }

    /// The map's point at the dynamic load of `spring_force` on the flank
    /// of `contact`, at the current table's speed, oil temperature and
    /// direction (module docs, "Dynamic load"). No allocation.
    #[inline]
    fn dynamic_point(
        &self,
        map: &OperatingMap,
        phase: f64,
        segment: usize,
        contact: Contact,
        spring_force: f64,
    ) -> MeshPoint {
        let lookup = map.lookup(&OperatingPoint {
            speed: self.table_speed,
            torque: self.r1 * spring_force.abs(),
            oil_temperature: self.table_temperature,
        });
        let phase = self.clamp_phase(phase, segment);
        if contact == Contact::Back {
            // The back table's knots are drive knots (`flanks::Mirror`).
            let t = &self.back_table;
            let k = t.interval(phase);
            let (ka, kb) = (self.mirror.source(k), self.mirror.source(k + 1));
            map.eval_pair(&lookup, ka, kb, t.weight(k, phase), !self.reverse)
        } else {
            let t = &self.mesh.table;
            let k = t.interval(phase);
            map.eval_pair(&lookup, k, k + 1, t.weight(k, phase), self.reverse)
        }
    }

    /// `forces` with the flank's table coefficients `c` and the flanks'
    /// unloaded separations `stes` already evaluated.
    #[allow(clippy::too_many_arguments)] // the state, the regime and the looked-up table values
    #[inline(always)]
    fn forces_with(
        &self,
        model: DampingModel,
        y: &StateVector,
        contact: Contact,
        segment: usize,
        mut c: Coefficients,
        stes: (f64, f64),
        saturated: bool,
    ) -> MeshForces {
        let b = self.half_backlash;
        let q = y[DTE];
        let (x, deflection) = match contact {
            Contact::Drive => (q - c.ste, q - c.ste - b),
            Contact::Separated => (q - stes.0, 0.0),
            Contact::Back => (q + c.ste, q + c.ste + b),
        };
        let spring_force = c.stiffness * deflection;
        let w1 = y[OMEGA1];
        let in_contact = contact != Contact::Separated;
        if self.damping_load == DampingLoad::Dynamic
            && in_contact
            && let Some(map) = &self.map
        {
            // The film's fields at the dynamic load; k and e stay the
            // quasi-static table's (module docs, "Dynamic load").
            let point = self.dynamic_point(map, y[PHASE], segment, contact, spring_force);
            let d = point_coefficients(
                &point,
                self.tan2_phi,
                self.traction_speed,
                self.speed_ratio,
                self.boundary_friction,
            );
            c = Coefficients {
                stiffness: c.stiffness,
                ste: c.ste,
                ..d
            };
        }
        let v = y[DTE_RATE];
        let omega2 = (self.r1 * w1 - v) * self.inv_r2;
        let (mut damping_torque1, mut damping_torque2) = (0.0, 0.0);
        let (mut traction_torque1, mut traction_torque2) = (0.0, 0.0);
        let (mut acting_damping, mut friction_force, mut power_loss) = (0.0, 0.0, 0.0);
        match model {
            DampingModel::ConstantZeta => {
                let f = self.constant_damping * v;
                damping_torque1 = -self.r1 * f;
                damping_torque2 = self.r2 * f;
                power_loss = f * v;
            }
            DampingModel::EhlPitch if in_contact => {
                // Eq. (11c) on the LOA velocity, the tractions of eq. (12a)
                // at the pitch radii (module docs).
                let f = c.pitch_damping * v;
                damping_torque1 = -self.r1 * f;
                damping_torque2 = self.r2 * f;
                let w = self.rigid_weights.0 * w1 + self.rigid_weights.1 * omega2;
                // The table's F_sn at the rigid-body speed (linear in it,
                // F_sn = D_n (U2 - U1)); the rolling traction with the sign
                // of the entrainment at the pitch radii.
                let sliding = c.sliding_traction * self.sliding_scale(w);
                let rolling = c.rolling;
                let z = (self.r1 * w1 + self.r2 * omega2) * self.pitch_inverse_entrainment();
                let rolling = rolling * z.clamp(-1.0, 1.0);
                let (p1, p2) = self.pitch_radii;
                traction_torque1 = p1 * (sliding - rolling);
                traction_torque2 = -p2 * (sliding + rolling);
                acting_damping = c.damping;
                friction_force = sliding;
                power_loss = f * v - (w1 * traction_torque1 + omega2 * traction_torque2);
            }
            DampingModel::EhlFull if in_contact => {
                // The film's Couette shear D_n (u2n - u1n) on the actual
                // sliding speeds: -C_mesh (w1, w2) (eqs. 7-9, 10c on the
                // absolute speeds), and each pair's rolling traction with
                // the sign of its entrainment (module docs, "Full EHL
                // damping"). Reported split into the damper (C_mesh on the
                // mesh mode's speeds (th1', th2') = mode_shape v) and the
                // tractions (the rest: the shear of the rigid-body
                // rotation, and the rolling traction).
                let (c11, c12, c22) = (c.c11, c.c12, c.c22);
                let shear1 = -(c11 * w1 - c12 * omega2);
                let shear2 = c12 * w1 - c22 * omega2;
                let (m1, m2) = self.mode_shape;
                damping_torque1 = -(c11 * m1 - c12 * m2) * v;
                damping_torque2 = (c12 * m1 - c22 * m2) * v;
                let (mut rolling1, mut rolling2, mut rolling_power) = (0.0, 0.0, 0.0);
                if saturated {
                    // Every pair at F_rn sign(W) (`rolling_saturated`): w1
                    // and w2 have the sign of W there, so each product
                    // below has the sign of sign(W) and the power is >= 0.
                    let sign = if self.rigid_weights.0 * w1 + self.rigid_weights.1 * omega2 < 0.0 {
                        -1.0
                    } else {
                        1.0
                    };
                    rolling1 = sign * c.rolling1;
                    rolling2 = sign * c.rolling2;
                    rolling_power = sign * (w1 * c.rolling1 + omega2 * c.rolling2);
                } else {
                    // Every slot: one out of contact is all zeros (no branch).
                    for p in &c.pairs {
                        let u = p.radius1 * w1 + p.radius2 * omega2;
                        let f = p.rolling_traction * (u * p.inverse_entrainment).clamp(-1.0, 1.0);
                        rolling1 += p.radius1 * f;
                        rolling2 += p.radius2 * f;
                        rolling_power += f * u;
                    }
                }
                traction_torque1 = shear1 - damping_torque1 - rolling1;
                traction_torque2 = shear2 - damping_torque2 - rolling2;
                let w = self.rigid_weights.0 * w1 + self.rigid_weights.1 * omega2;
                friction_force = (self.speed_ratio * c.d2 - c.d1) * w;
                acting_damping = c.damping;
                power_loss = c.shear_power(w1, omega2) + rolling_power;
                if c.boundary > 0.0 {
                    // The boundary friction of the asperity contact, mu_b
                    // W_an sat((u2n - u1n) / v_b) on the pinion (minus on
                    // the gear): power mu_b W_an sat(.) (u2n - u1n) >= 0.
                    for p in &c.pairs {
                        let slide = p.radius2 * omega2 - p.radius1 * w1;
                        let f = p.boundary * (slide / BOUNDARY_SLIDING_SPEED).clamp(-1.0, 1.0);
                        traction_torque1 += p.radius1 * f;
                        traction_torque2 -= p.radius2 * f;
                        power_loss += f * slide;
                        let rigid = (p.radius2 * self.speed_ratio - p.radius1) * w;
                        friction_force +=
                            p.boundary * (rigid / BOUNDARY_SLIDING_SPEED).clamp(-1.0, 1.0);
                    }
                }
            }
            _ => {}
        }
        if self.additional_damping > 0.0 {
            // zetaAdditional: a dashpot on the LOA, always active (module docs).
            let f = self.additional_damping * v;
            damping_torque1 -= self.r1 * f;
            damping_torque2 += self.r2 * f;
            power_loss += f * v;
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
            power_loss,
        }
    }

    /// The factor from the table's sliding traction to that at the
    /// rigid-body speed `w`: w / w_table in the table's direction (F_sn is
    /// linear in the speed), 1 for a table without a speed.
    #[inline(always)]
    fn sliding_scale(&self, w: f64) -> f64 {
        if self.table_speed > 0.0 {
            let w = if self.reverse { -w } else { w };
            w / self.table_speed
        } else {
            1.0
        }
    }

    /// 1/u_ref of the rolling traction at the pitch radii (EhlPitch):
    /// 1 / ((r1 w1 + r2 w2) at w_ref) = 1/(2 r1 w_ref) (module docs, "Near
    /// standstill"); f64::MAX without a reference speed.
    #[inline(always)]
    fn pitch_inverse_entrainment(&self) -> f64 {
        let u = 2.0 * self.r1 * self.traction_speed;
        if u > 0.0 { 1.0 / u } else { f64::MAX }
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
        self.derivatives_as(self.model, y, contact, segment, inputs, hint)
    }

    /// `derivatives` with the damping model given, which must be
    /// `damping_model()`: the integrator calls it with the model as a
    /// constant (one copy of its RK4 step per model), so that the
    /// compiler drops the other models' branches from the hot loop. The
    /// same arithmetic as `derivatives`, so bit-identical.
    #[inline(always)]
    pub fn derivatives_as(
        &self,
        model: DampingModel,
        y: &StateVector,
        contact: Contact,
        segment: usize,
        inputs: &Inputs,
        hint: Option<usize>,
    ) -> Rhs {
        debug_assert!(model == self.model);
        let (c, stes, k, saturated) = self.rhs_coefficients(model, y, segment, hint, contact);
        let f = self.forces_with(model, y, contact, segment, c, stes, saturated);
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
            f.power_loss,
            twist_rate,
            shaft_rate,
            tl * w2,
        ];
        Rhs {
            dy,
            mesh_force: self.mesh_force(&f),
            ste: stes,
            interval: k,
        }
    }

    /// Mesh force along the LOA \[N\]: spring plus damper, the force that
    /// gives the pinion its mesh torque, F = k delta - tau1_d / r1
    /// (= k delta + c v for ConstantZeta and EhlPitch).
    pub fn mesh_force(&self, f: &MeshForces) -> f64 {
        f.spring_force - f.damping_torque1 / self.r1
    }

    /// Mesh power loss \[W\] (module docs): `MeshForces::power_loss`,
    /// which equals -(w1 (tau1_d + tau1_f) + w2 (tau2_d + tau2_f)) up to
    /// round-off.
    pub fn power_loss(&self, _y: &StateVector, f: &MeshForces) -> f64 {
        f.power_loss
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
        let tp = self.pinion_torque(&y, inputs);
        let tl = self.load_torque(&y, inputs);
        let m_e = 1.0 / (self.r1 * self.r1 / self.j1 + self.r2 * self.r2 / self.j2);
        // The flank that carries the applied torques, then the force with
        // its tractions.
        let applied = m_e * (self.r1 * tp / self.j1 + self.r2 * tl / self.j2);
        let flank = if applied < 0.0 {
            Contact::Back
        } else {
            Contact::Drive
        };
        let probe = self.forces(&y, flank, segment);
        let force = m_e
            * (self.r1 * (tp + probe.traction_torque1) / self.j1
                + self.r2 * (tl - probe.traction_torque2) / self.j2);
        let b = self.half_backlash;
        let c = probe.coefficients;
        let k = c.stiffness;
        // Eq. (2) solved for q: drive side q - e_A - b = F/k, back side
        // q + e_B + b = F/k; without a force, x = q - e_A = 0.
        y[DTE] = if force > 0.0 && k > 0.0 {
            force / k + b + c.ste
        } else if force < 0.0 && k > 0.0 {
            force / k - b - c.ste
        } else {
            self.flank_coefficients(0.0, segment, None, Contact::Drive)
                .1
                .0
        };
        DynState {
            contact: self.classify(&y, segment),
            y,
            cycles: 0,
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
    ///   friction coefficient of the contacts, weighted by their loads), F_sn
    ///   each pair's sliding traction at the rigid-body speed W (the film's
    ///   D_n (U2 - U1) and the boundary friction, as the dynamics apply
    ///   them); 0 while separated and for the constant-zeta model (no
    ///   tractions).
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
        let point = self.acting_point(y, state.segment, state.contact, f.spring_force);
        // zeta of the damping that acts (0 while separated): eq. (14), or
        // for EhlFull the mesh-mode projection (`damping::ModalData::zeta`),
        // plus zetaAdditional (EHL models, always active).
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
            self.friction_outputs(&point, separated, most_loaded, self.rigid_body_speed(y));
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
            // e of the loaded flank in the DTE's sign (back flanks: q + e_B
            // = x, so -e_B).
            ste: if state.contact == Contact::Back {
                -f.coefficients.ste
            } else {
                f.coefficients.ste
            },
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
            loaded_transmission_error: y[DTE] - self.half_backlash,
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
        w: f64,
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
        // Each pair's sliding traction at the rigid-body speed W: the film's
        // D_n (U2 - U1) and the boundary friction (module docs).
        let (mut load, mut asperity, mut friction) = (0.0, 0.0, 0.0);
        for p in point.pairs.iter().filter(|p| p.in_contact) {
            load += p.load.abs();
            asperity += p.asperity_load.abs();
            let slide = (p.radius2 * self.speed_ratio - p.radius1) * w;
            friction += (p.damping.max(0.0) * slide
                + self.boundary_friction
                    * p.asperity_load.abs()
                    * (slide / BOUNDARY_SLIDING_SPEED).clamp(-1.0, 1.0))
            .abs();
        }
        if !(load > 0.0) {
            return (film_parameter, 0.0, 0.0);
        }
        (film_parameter, asperity / load, friction / load)
    }

    /// (mean, max, min) of zeta(t) of eq. (14) over one mesh cycle of the
    /// table of the flank that carries the start value of T1 (the back
    /// flanks for T1 < 0), in the current direction (all pairs of the table
    /// in contact); ConstantZeta: zetaConstant.
    pub fn zeta_statistics(&self) -> (f64, f64, f64) {
        let za = self.zeta_additional;
        if self.model == DampingModel::ConstantZeta {
            let z = self.zeta_constant + za;
            return (z, z, z);
        }
        let table = if self.start_on_back {
            &self.back_table
        } else {
            self.drive_table()
        };
        let st = crate::mesh::damping::cycle_stats(table, |p| self.modal.zeta(self.model, p));
        (st.mean + za, st.max + za, st.min + za)
    }

    /// The first time derivatives of the outputs that have one (the angles,
    /// speeds and transmission errors, the drive and load torques and the
    /// works), in an `Outputs` whose other fields are NaN: at `state` with
    /// the inputs `inputs` changing at the rates `rates`
    /// (fmi2GetRealOutputDerivatives; `cosim` module docs, "Input
    /// derivatives").
    pub fn output_rates(&self, state: &DynState, inputs: &Inputs, rates: &Inputs) -> Outputs {
        let y = &state.y;
        let dy = self
            .derivatives(y, state.contact, state.segment, inputs, None)
            .dy;
        let w1 = y[OMEGA1];
        let w2 = (self.r1 * w1 - y[DTE_RATE]) * self.inv_r2;
        let w1_dot = dy[OMEGA1];
        let w2_dot = (self.r1 * w1_dot - dy[DTE_RATE]) * self.inv_r2;
        let drive_torque = self.pinion_torque(y, inputs);
        let load_torque = self.load_torque(y, inputs);
        Outputs {
            omega1: w1_dot,
            omega2: w2_dot,
            theta1: w1 - self.omega1_nominal,
            theta2: w2 - self.omega1_nominal * self.r1 * self.inv_r2,
            dte: y[DTE_RATE],
            loaded_transmission_error: y[DTE_RATE],
            phi1: w1,
            phi2: w2,
            drive_torque: self.drive.torque_rate(
                rates.t1,
                inputs.reference_speed,
                rates.reference_speed,
                w1,
                w2,
                w1_dot,
                w2_dot,
            ),
            load_torque: self.flange.torque_rate(
                rates.t2,
                w2,
                w2_dot,
                inputs.flange_speed,
                rates.flange_speed,
            ),
            drive_work: drive_torque * w1,
            load_work: load_torque * w2,
            mesh_loss_energy: dy[WORK_LOSS],
            roll_angle: dy[PHASE] / self.r1,
            ..Outputs::undefined()
        }
    }

    /// Why the state `y` is unphysical (module docs, "Unphysical state"),
    /// `None` while it is within the bounds. Cheap: three comparisons.
    #[inline]
    pub fn unphysical(&self, y: &StateVector) -> Option<String> {
        let v1 = self.r1 * y[OMEGA1];
        let v2 = v1 - y[DTE_RATE];
        let deflection_limit = self.half_backlash + 0.5 * self.mesh.base_pitch;
        if v1.abs() > BASE_SPEED_LIMIT || v2.abs() > BASE_SPEED_LIMIT {
            let (which, v) = if v1.abs() >= v2.abs() {
                ("pinion", v1)
            } else {
                ("gear", v2)
            };
            Some(format!(
                "the {which}'s base-circle speed reached {:.0} m/s (omega1 = {:.6e} rad/s, \
                 omega2 = {:.6e} rad/s), beyond the {BASE_SPEED_LIMIT} m/s at which the hoop \
                 stress rho v^2 of a steel rim reaches 2 GPa",
                v.abs(),
                y[OMEGA1],
                v2 * self.inv_r2
            ))
        } else if y[DTE].abs() > deflection_limit {
            Some(format!(
                "the dynamic transmission error reached {:.6e} m, beyond the backlash plus half a \
                 base pitch ({deflection_limit:.6e} m): the teeth would have passed through each \
                 other",
                y[DTE]
            ))
        } else {
            None
        }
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
