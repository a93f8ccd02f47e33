//! Quasi-static load distribution over one mesh cycle and the mesh-cycle
//! table (docs/model.md secs. 1 and 5).
//!
//! Equations, at one mesh position with the pairs n in the path of contact:
//!
//! - (L1) compatibility: for each loaded pair, c_n W_n + e_n = e_hat, W_n > 0;
//!   for an unloaded pair e_n >= e_hat and W_n = 0; sum_n W_n = W = T1 / r_b1.
//!   c_n = 1/k_n(s_n) the pair compliance (stiffness.rs), e_n the unloaded
//!   separation (modifications.rs). With k_n linear in the deflection
//!   (Yang-Sun Hertz, stiffness.rs P6) this is solved exactly: sorting the
//!   pairs by e_n, the first m carry load and
//!   e_hat = (W + sum_{n<m} k_n e_n) / sum_{n<m} k_n, with m the smallest count
//!   for which the next pair's separation exceeds e_hat.
//! - (L2) unloaded STE e = min_n e_n; loaded STE e_hat.
//! - (L3) mesh stiffness k = T1 / (r_b1 (e_hat - e)) = W / (e_hat - e)
//!   (LK2011, docs/model.md sec. 1).
//! - (L4) linear limit for T1 <= 0 (choice): the table must still give a
//!   finite k, so e_hat = e, all W_n = 0 and k = sum of k_n over the pairs
//!   whose separation equals e (within `SEPARATION_TOLERANCE`) - the slope
//!   dW/de_hat of (L1) at zero load.
//! - (L5) mean mesh stiffness k_m = (1/p_b) int_0^{p_b} k d(phase)
//!   (trapezoidal rule, exact for the piecewise-linear table).
//! - (L6) refined PEM (pem.rs): the pairs are coupled through the gear
//!   bodies and the contact term depends on the load. Compatibility for the
//!   loaded set S: sum_{j in S} C_nj W_j + e_n = e_hat (n in S),
//!   sum_{j in S} W_j = W, W_n >= 0; an unloaded pair n is carried along by
//!   the others' body deflection and must stay open:
//!   e_n + sum_{j in S} C_nj W_j >= e_hat. C_nn = c_n(W_n) is the pair's
//!   secant compliance (structural + Weber at its own load), C_nj (n != j)
//!   the cross-compliance of R6 (both gears). For up to 3 pairs every
//!   loaded set is tried (the compliance matrix is positive definite, so
//!   one set satisfies all conditions). The load dependence is solved by
//!   fixed-point iteration on the loads: start from the loads of the linear
//!   limit, evaluate c_n(W_n), solve, repeat until
//!   max_n |W_n^(i) - W_n^(i-1)| <= `LOAD_TOLERANCE` W (convergence table
//!   in docs/stiffness.md; the iteration contracts because d ln c / d ln W
//!   of Weber's term is small). In the linear limit (L4) the refined
//!   model uses the contact at `LINEAR_LIMIT_LINE_LOAD` and
//!   k = sum of the entries of C^-1 over the closest pairs.
//!
//! Table layout: see `crate::model::mesh_table` (phase 0 = a new pair enters at
//! s_A, slot j at s_A + phase + j p_b, in contact while s <= s_E). A pair
//! leaves at phase (eps - j) p_b: there the table has two knots, the left
//! limit (pair still in contact at s_E) and the right limit (pair gone). The
//! pair entering at phase 0 is the right limit of the wrap, the knot at
//! phase p_b its left limit. Relief start points (kinks of e_n) get knots too.

use super::modifications::ProfileModifications;
use super::stiffness::{ComplianceTable, LINEAR_LIMIT_LINE_LOAD};
use super::{GearPair, GeometryError};
use crate::model::mesh_table::{MAX_PAIRS, MeshPoint, MeshTable, PairPoint};
use crate::model::params::ModelParameters;

/// Two separations closer than this count as equal in the linear limit (L4) \[m\]
/// (1 pm: far below any profile modification, far above rounding of um values).
pub const SEPARATION_TOLERANCE: f64 = 1.0e-12;

/// Fewest uniform samples accepted for a mesh table (a base pitch must at
/// least resolve the single- and double-contact zones a few times).
pub const MIN_SAMPLES: usize = 8;

/// Most uniform samples accepted: beyond this the table only costs memory
/// (k_m changes by < 1e-6 from 400 samples on, docs/load_distribution.md).
pub const MAX_SAMPLES: usize = 100_000;

/// Convergence tolerance of the load iteration (L6), relative to W.
pub const LOAD_TOLERANCE: f64 = 1.0e-10;

/// Iteration cap of (L6); the measured count is 4-7 (docs/stiffness.md).
pub const MAX_LOAD_ITERATIONS: usize = 50;

/// Relative tolerance on phases (fraction of the base pitch) to decide that a
/// knot coincides with a jump or kink.
const PHASE_TOLERANCE: f64 = 1.0e-9;

/// Load sharing at one mesh position (L1-L4).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LoadSharing {
    /// e_hat \[m\].
    pub loaded_ste: f64,
    /// e \[m\].
    pub ste: f64,
    /// k \[N/m\].
    pub stiffness: f64,
    /// W_n per pair, in the order given \[N\].
    pub loads: [f64; MAX_PAIRS],
}

/// Solves (L1-L4) for up to `MAX_PAIRS` pairs with stiffnesses `k` \[N/m\]
/// and separations `e` \[m\] under total normal load `total_load` \[N\].
/// Pairs beyond `k.len()` get zero load. `k` must be non-empty and positive.
pub fn share_load(k: &[f64], e: &[f64], total_load: f64) -> LoadSharing {
    let n = k.len().min(e.len()).min(MAX_PAIRS);
    let mut order: [usize; MAX_PAIRS] = [0, 1, 2];
    order[..n].sort_by(|&a, &b| e[a].total_cmp(&e[b]));
    let ste = e[order[0]];
    let mut out = LoadSharing {
        ste,
        loaded_ste: ste,
        ..Default::default()
    };
    if !(total_load > 0.0) {
        // (L4) linear limit.
        out.stiffness = order[..n]
            .iter()
            .filter(|&&i| e[i] - ste <= SEPARATION_TOLERANCE)
            .map(|&i| k[i])
            .sum();
        return out;
    }
    let (mut sum_k, mut sum_ke) = (0.0, 0.0);
    let mut e_hat = ste;
    let mut loaded = 0;
    for m in 0..n {
        let i = order[m];
        sum_k += k[i];
        sum_ke += k[i] * e[i];
        e_hat = (total_load + sum_ke) / sum_k;
        loaded = m + 1;
        if m + 1 == n || e_hat <= e[order[m + 1]] {
            break;
        }
    }
    for &i in &order[..loaded] {
        out.loads[i] = (k[i] * (e_hat - e[i])).max(0.0);
    }
    out.loaded_ste = e_hat;
    out.stiffness = total_load / (e_hat - ste);
    out
}

/// Solves A x = b for n <= 4 unknowns by Gaussian elimination with partial
/// pivoting; `None` for a singular matrix.
fn solve_small(
    a: &mut [[f64; MAX_PAIRS + 1]; MAX_PAIRS + 1],
    b: &mut [f64; MAX_PAIRS + 1],
    n: usize,
) -> Option<()> {
    for col in 0..n {
        let piv = (col..n).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[piv][col].abs() < f64::MIN_POSITIVE {
            return None;
        }
        a.swap(col, piv);
        b.swap(col, piv);
        let pivot_row = a[col];
        for row in col + 1..n {
            let f = a[row][col] / pivot_row[col];
            for (x, p) in a[row][col..n].iter_mut().zip(&pivot_row[col..n]) {
                *x -= f * p;
            }
            b[row] -= f * b[col];
        }
    }
    for col in (0..n).rev() {
        let mut v = b[col];
        for k in col + 1..n {
            v -= a[col][k] * b[k];
        }
        b[col] = v / a[col][col];
    }
    Some(())
}

/// Compatibility with coupled pairs (L6) for a given compliance matrix
/// `c` \[m/N\] (symmetric, positive definite), separations `e` \[m\] and total
/// load `total_load` \[N\] > 0: the loads of the one loaded set that meets
/// all conditions. Falls back to the uncoupled `share_load` if none does
/// (not reached for a positive definite matrix; kept so that the FMU never
/// panics).
pub fn share_load_coupled(
    c: &[[f64; MAX_PAIRS]; MAX_PAIRS],
    e: &[f64],
    total_load: f64,
) -> LoadSharing {
    let n = e.len().min(MAX_PAIRS);
    let ste = e[..n].iter().copied().fold(f64::INFINITY, f64::min);
    let tol = SEPARATION_TOLERANCE;
    let mut best: Option<(usize, LoadSharing)> = None;
    for mask in 1usize..(1 << n) {
        let set: Vec<usize> = (0..n).filter(|i| mask & (1 << i) != 0).collect();
        let m = set.len();
        // Unknowns W_set, e_hat: rows sum_j C_ij W_j - e_hat = -e_i; sum W = W.
        let mut a = [[0.0; MAX_PAIRS + 1]; MAX_PAIRS + 1];
        let mut b = [0.0; MAX_PAIRS + 1];
        for (r, &i) in set.iter().enumerate() {
            for (q, &j) in set.iter().enumerate() {
                a[r][q] = c[i][j];
            }
            a[r][m] = -1.0;
            b[r] = -e[i];
            a[m][r] = 1.0;
        }
        b[m] = total_load;
        if solve_small(&mut a, &mut b, m + 1).is_none() {
            continue;
        }
        let e_hat = b[m];
        let mut loads = [0.0; MAX_PAIRS];
        for (r, &i) in set.iter().enumerate() {
            loads[i] = b[r];
        }
        let load_ok = set.iter().all(|&i| loads[i] >= -1e-12 * total_load);
        let open_ok = (0..n).filter(|i| mask & (1 << i) == 0).all(|i| {
            let carried: f64 = set.iter().map(|&j| c[i][j] * loads[j]).sum();
            e[i] + carried >= e_hat - tol
        });
        if load_ok && open_ok {
            let sharing = LoadSharing {
                loaded_ste: e_hat,
                ste,
                stiffness: total_load / (e_hat - ste),
                loads: loads.map(|w| w.max(0.0)),
            };
            // Prefer the largest valid set (a pair exactly at contact
            // with zero load is valid in both).
            if best.as_ref().is_none_or(|(size, _)| m > *size) {
                best = Some((m, sharing));
            }
        }
    }
    match best {
        Some((_, s)) => s,
        None => {
            let k: Vec<f64> = (0..n).map(|i| 1.0 / c[i][i]).collect();
            share_load(&k, &e[..n], total_load)
        }
    }
}

/// Result of the load iteration (L6) at one mesh position.
#[derive(Clone, Debug, PartialEq)]
pub struct IterationRecord {
    pub sharing: LoadSharing,
    /// max_n |W_n^(i) - W_n^(i-1)| / W after each iteration.
    pub changes: Vec<f64>,
    pub converged: bool,
}

/// The compliance matrix \[m/N\] of the pairs at positions `s` (pair n in
/// slot `slots[n]`, slots one base pitch apart) at loads `loads` \[N\].
fn compliance_matrix(
    table: &ComplianceTable,
    s: &[f64],
    slots: &[usize],
    loads: &[f64],
) -> [[f64; MAX_PAIRS]; MAX_PAIRS] {
    let mut c = [[0.0; MAX_PAIRS]; MAX_PAIRS];
    for i in 0..s.len() {
        c[i][i] = table.compliance_at(s[i], loads[i]);
        for j in 0..i {
            let x = table.cross_compliance(s[i], s[j], slots[i].abs_diff(slots[j]));
            c[i][j] = x;
            c[j][i] = x;
        }
    }
    c
}

/// Load sharing at one mesh position for any compliance table: pairs at
/// positions `s` \[m\] in slots `slots`, separations `e` \[m\], total normal
/// load `total_load` \[N\]. Load-independent, uncoupled tables use the exact
/// `share_load` (L1-L4); the refined PEM iterates (L6).
pub fn share_load_table(
    table: &ComplianceTable,
    s: &[f64],
    slots: &[usize],
    e: &[f64],
    total_load: f64,
) -> IterationRecord {
    let n = s.len();
    if !table.is_load_dependent() {
        let k: Vec<f64> = s.iter().map(|&x| table.stiffness(x)).collect();
        return IterationRecord {
            sharing: share_load(&k, e, total_load),
            changes: vec![],
            converged: true,
        };
    }
    let linear = [LINEAR_LIMIT_LINE_LOAD * table.face_width(); MAX_PAIRS];
    if total_load.is_nan() || total_load <= 0.0 {
        // (L4) with coupling: k = sum of the entries of C^-1 over the closest pairs.
        let ste = e.iter().copied().fold(f64::INFINITY, f64::min);
        let closest: Vec<usize> = (0..n)
            .filter(|&i| e[i] - ste <= SEPARATION_TOLERANCE)
            .collect();
        let c = compliance_matrix(table, s, slots, &linear[..n]);
        let m = closest.len();
        let mut a = [[0.0; MAX_PAIRS + 1]; MAX_PAIRS + 1];
        let mut b = [0.0; MAX_PAIRS + 1];
        for (r, &i) in closest.iter().enumerate() {
            for (q, &j) in closest.iter().enumerate() {
                a[r][q] = c[i][j];
            }
            b[r] = 1.0;
        }
        let stiffness = if solve_small(&mut a, &mut b, m).is_some() {
            b[..m].iter().sum()
        } else {
            closest.iter().map(|&i| 1.0 / c[i][i]).sum()
        };
        return IterationRecord {
            sharing: LoadSharing {
                loaded_ste: ste,
                ste,
                stiffness,
                loads: [0.0; MAX_PAIRS],
            },
            changes: vec![],
            converged: true,
        };
    }
    let c = compliance_matrix(table, s, slots, &linear[..n]);
    let mut sharing = share_load_coupled(&c, e, total_load);
    let mut changes = Vec::new();
    let mut converged = false;
    for _ in 0..MAX_LOAD_ITERATIONS {
        let c = compliance_matrix(table, s, slots, &sharing.loads[..n]);
        let next = share_load_coupled(&c, e, total_load);
        let change = (0..n)
            .map(|i| (next.loads[i] - sharing.loads[i]).abs())
            .fold(0.0, f64::max)
            / total_load;
        sharing = next;
        changes.push(change);
        if change <= LOAD_TOLERANCE {
            converged = true;
            break;
        }
    }
    IterationRecord {
        sharing,
        changes,
        converged,
    }
}

/// Which side of a jump a knot represents.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Side {
    /// Left limit: a pair exactly at s_E is still in contact.
    Left,
    /// Right limit (or an ordinary point): a pair at s_E has left.
    Right,
}

/// Everything needed to evaluate the mesh state at a phase.
struct MeshCycle<'a> {
    gears: &'a GearPair,
    compliance: ComplianceTable,
    modifications: ProfileModifications,
    total_load: f64,
}

impl MeshCycle<'_> {
    fn point(&self, phase: f64, side: Side) -> Result<MeshPoint, GeometryError> {
        let g = self.gears;
        let tol = PHASE_TOLERANCE * g.base_pitch;
        let mut e = [0.0; MAX_PAIRS];
        let mut slot_of = [0usize; MAX_PAIRS];
        let mut s_of = [0.0; MAX_PAIRS];
        let mut n = 0;
        for j in 0..MAX_PAIRS {
            let s = g.sap + phase + j as f64 * g.base_pitch;
            let inside = s < g.pinion_tip - tol || (side == Side::Left && s <= g.pinion_tip + tol);
            if !inside {
                continue;
            }
            let s = s.min(g.pinion_tip);
            let tooth = -(j as i64);
            e[n] = self.modifications.separation(g, s, tooth, tooth);
            slot_of[n] = j;
            s_of[n] = s;
            n += 1;
        }
        let record = share_load_table(
            &self.compliance,
            &s_of[..n],
            &slot_of[..n],
            &e[..n],
            self.total_load,
        );
        if !record.converged {
            return Err(GeometryError {
                field: "T1",
                value: self.total_load * g.pinion.base_radius,
                reason: format!(
                    "the load distribution did not converge at mesh phase {phase} m \
                     ({MAX_LOAD_ITERATIONS} iterations, last load change {:e} of W)",
                    record.changes.last().copied().unwrap_or(f64::NAN)
                ),
            });
        }
        let sharing = record.sharing;
        let mut point = MeshPoint {
            stiffness: sharing.stiffness,
            ste: sharing.ste,
            loaded_ste: sharing.loaded_ste,
            ..Default::default()
        };
        for i in 0..n {
            let s = s_of[i];
            point.pairs[slot_of[i]] = PairPoint {
                in_contact: true,
                position: s,
                load: sharing.loads[i],
                radius1: g.radius1(s),
                radius2: g.radius2(s),
                ..Default::default()
            };
        }
        Ok(point)
    }
}

/// The checks of the table builders: the sample count and a finite torque.
fn check_table_arguments(samples: usize, torque: f64) -> Result<(), GeometryError> {
    if !(MIN_SAMPLES..=MAX_SAMPLES).contains(&samples) {
        return Err(GeometryError {
            field: "meshSamples",
            value: samples as f64,
            reason: format!("must lie in [{MIN_SAMPLES}, {MAX_SAMPLES}] samples per mesh cycle"),
        });
    }
    if !torque.is_finite() {
        return Err(GeometryError {
            field: "T1",
            value: torque,
            reason: "the table torque must be finite".into(),
        });
    }
    Ok(())
}

/// The tooth compliance table of the parameters' stiffness model and bore
/// condition. It does not depend on the torque: a map builds it once for
/// all its torque nodes and both flanks' histories (`build_mesh_table_with`,
/// `build_reversed_mesh_table_with`).
pub fn compliance_table(gear: &GearPair, params: &ModelParameters) -> ComplianceTable {
    ComplianceTable::with_bore(gear, params.stiffness_model, params.bore_condition)
}

/// Builds the mesh-cycle table at pinion torque `torque` \[N m\] with
/// `samples` uniform intervals over one base pitch, plus the jump and kink
/// knots (see the module doc). Uses `params.stiffness_model` and the
/// reliefs / pitch errors of `params` (checked here; errors name the field).
/// Damping fields stay zero (the `damping` module fills them).
pub fn build_mesh_table(
    gear: &GearPair,
    params: &ModelParameters,
    torque: f64,
    samples: usize,
) -> Result<MeshTable, GeometryError> {
    check_table_arguments(samples, torque)?;
    let compliance = compliance_table(gear, params);
    build_mesh_table_with(gear, params, torque, samples, compliance)
}

/// `build_mesh_table` with a given compliance table (e.g. the refined PEM
/// without coupling, for comparisons).
pub fn build_mesh_table_with(
    gear: &GearPair,
    params: &ModelParameters,
    torque: f64,
    samples: usize,
    compliance: ComplianceTable,
) -> Result<MeshTable, GeometryError> {
    check_table_arguments(samples, torque)?;
    let modifications = ProfileModifications::new(gear, params)?;
    let cycle = MeshCycle {
        gears: gear,
        compliance,
        modifications,
        total_load: gear.normal_load(torque),
    };
    let pb = gear.base_pitch;
    let phases = table_phases(gear, &modifications.relief_starts(gear), samples);
    let mut knots = Vec::with_capacity(phases.len() + MAX_PAIRS);
    for (x, is_jump) in phases {
        if is_jump {
            knots.push((x, cycle.point(x, Side::Left)?));
            knots.push((x, cycle.point(x, Side::Right)?));
        } else if x == pb {
            knots.push((x, cycle.point(x, Side::Left)?));
        } else {
            knots.push((x, cycle.point(x, Side::Right)?));
        }
    }
    MeshTable::new(pb, knots).map_err(|err| GeometryError {
        field: "meshSamples",
        value: samples as f64,
        reason: err.to_string(),
    })
}

/// The knot phases of a mesh table of `gear` (module docs): `samples`
/// uniform intervals over one base pitch, the jumps where pair j leaves at
/// phase (eps - j) p_b (flagged `true`: two knots there) and a knot where a
/// slot passes a relief start (`relief_starts`, positions along the LOA).
fn table_phases(gear: &GearPair, relief_starts: &[f64], samples: usize) -> Vec<(f64, bool)> {
    let pb = gear.base_pitch;
    let tol = PHASE_TOLERANCE * pb;
    let inside = |x: f64| x > tol && x < pb - tol;
    // Jumps: pair j leaves at phase (eps - j) p_b.
    let path = gear.path_length();
    let jumps: Vec<f64> = (1..=MAX_PAIRS)
        .map(|j| path - j as f64 * pb)
        .filter(|&x| inside(x))
        .collect();
    // Kinks: a slot passes a relief start.
    let mut special: Vec<(f64, bool)> = jumps.iter().map(|&x| (x, true)).collect();
    for &s_r in relief_starts {
        for j in 0..MAX_PAIRS {
            let x = s_r - gear.sap - j as f64 * pb;
            if inside(x) && !jumps.iter().any(|&y| (y - x).abs() <= tol) {
                special.push((x, false));
            }
        }
    }
    special.sort_by(|a, b| a.0.total_cmp(&b.0));
    special.dedup_by(|a, b| (a.0 - b.0).abs() <= tol);
    let mut phases: Vec<(f64, bool)> = (0..=samples)
        .map(|i| {
            if i == samples {
                pb
            } else {
                pb * i as f64 / samples as f64
            }
        })
        .filter(|&x| !special.iter().any(|&(y, _)| (y - x).abs() <= tol))
        .map(|x| (x, false))
        .collect();
    phases.extend(special);
    phases.sort_by(|a, b| a.0.total_cmp(&b.0));
    phases
}

/// The load table of the drive flanks of `gear` in the frame of the
/// exchanged pair (`GearPair::swapped`, module `flanks` F2): the table the
/// tooth pass of the gear-driven contact history reads (reverse rotation on
/// the drive flanks, docs/damping.md "Four quadrants"). Its knot at phase
/// x' (slot j at s' = s_A' + x' + j p_b along the exchanged line, s_A' =
/// T1T2 - s_E) holds the configuration of `gear`'s drive flanks at phase
/// x = L - x' (mod p_b, L the path length: the same pairs, positions
/// T1T2 - s'), evaluated from the same load distribution as
/// `build_mesh_table` (the same tooth numbers for the pitch errors), with
/// the left and right limits exchanged (x' grows as x falls) and the radii
/// of curvature exchanged. The knots are those `build_mesh_table` gives the
/// exchanged pair: uniform samples, its jumps (the images of `gear`'s) and
/// its relief starts (the images of `gear`'s). A pair that is its own
/// exchange gets its own load table back (to round-off).
pub fn build_reversed_mesh_table(
    gear: &GearPair,
    params: &ModelParameters,
    torque: f64,
    samples: usize,
) -> Result<MeshTable, GeometryError> {
    check_table_arguments(samples, torque)?;
    let compliance = compliance_table(gear, params);
    build_reversed_mesh_table_with(gear, params, torque, samples, compliance)
}

/// `build_reversed_mesh_table` with a given compliance table (the one the
/// forward tables use: it does not depend on the torque, so a map builds it
/// once for all its torque nodes and both flanks' histories).
pub fn build_reversed_mesh_table_with(
    gear: &GearPair,
    params: &ModelParameters,
    torque: f64,
    samples: usize,
    compliance: ComplianceTable,
) -> Result<MeshTable, GeometryError> {
    check_table_arguments(samples, torque)?;
    let modifications = ProfileModifications::new(gear, params)?;
    let cycle = MeshCycle {
        gears: gear,
        compliance,
        modifications,
        total_load: gear.normal_load(torque),
    };
    let swapped = gear.swapped();
    let t1t2 = gear.line_of_action_length;
    let pb = gear.base_pitch;
    let tol = PHASE_TOLERANCE * pb;
    let path = gear.path_length();
    let starts: Vec<f64> = cycle
        .modifications
        .relief_starts(gear)
        .iter()
        .map(|s| t1t2 - s)
        .collect();
    let flip = |side: Side| match side {
        Side::Left => Side::Right,
        Side::Right => Side::Left,
    };
    // The exchanged knot at (x', side') from gear's cycle at x = L - x'.
    let point = |x_swapped: f64, side: Side| -> Result<MeshPoint, GeometryError> {
        let mut x = (path - x_swapped).rem_euclid(pb);
        // x' -> 0+ (a pair enters the exchanged path) is gear's phase
        // x -> L-: snap the ends by the side the limit is taken from.
        if x <= tol || x >= pb - tol {
            x = if side == Side::Left { 0.0 } else { pb };
        }
        let original = cycle.point(x, flip(side))?;
        let mut out = MeshPoint {
            pairs: Default::default(),
            ..original
        };
        for q in original.pairs.iter().filter(|q| q.in_contact) {
            let s = t1t2 - q.position;
            let j = ((s - swapped.sap - x_swapped) / pb)
                .round()
                .clamp(0.0, (MAX_PAIRS - 1) as f64);
            out.pairs[j as usize] = PairPoint {
                position: s,
                radius1: q.radius2,
                radius2: q.radius1,
                ..*q
            };
        }
        Ok(out)
    };
    let phases = table_phases(&swapped, &starts, samples);
    let mut knots = Vec::with_capacity(phases.len() + MAX_PAIRS);
    for (x, is_jump) in phases {
        if is_jump {
            knots.push((x, point(x, Side::Left)?));
            knots.push((x, point(x, Side::Right)?));
        } else if x == pb {
            knots.push((x, point(x, Side::Left)?));
        } else {
            knots.push((x, point(x, Side::Right)?));
        }
    }
    MeshTable::new(pb, knots).map_err(|err| GeometryError {
        field: "meshSamples",
        value: samples as f64,
        reason: err.to_string(),
    })
}

/// Mean mesh stiffness k_m over one period (L5) \[N/m\].
pub fn mean_mesh_stiffness(table: &MeshTable) -> f64 {
    table.period_mean(|p| p.stiffness)
}

/// Figures of a mesh table (SI).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshSummary {
    /// k_m (L5) \[N/m\].
    pub mean_stiffness: f64,
    pub min_stiffness: f64,
    pub max_stiffness: f64,
    /// Peak-to-peak of the unloaded STE e \[m\].
    pub ste_peak_to_peak: f64,
    /// Peak-to-peak of the loaded STE e_hat \[m\].
    pub loaded_ste_peak_to_peak: f64,
}

/// k_m, k range and STE peak-to-peak values of a table.
pub fn summarize(table: &MeshTable) -> MeshSummary {
    let range = |f: &dyn Fn(&MeshPoint) -> f64| {
        table
            .knots()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (_, p)| {
                (lo.min(f(p)), hi.max(f(p)))
            })
    };
    let (kmin, kmax) = range(&|p| p.stiffness);
    let (emin, emax) = range(&|p| p.ste);
    let (ehmin, ehmax) = range(&|p| p.loaded_ste);
    MeshSummary {
        mean_stiffness: mean_mesh_stiffness(table),
        min_stiffness: kmin,
        max_stiffness: kmax,
        ste_peak_to_peak: emax - emin,
        loaded_ste_peak_to_peak: ehmax - ehmin,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// (L1) two equal pairs, no separation: each takes W/2, e_hat = W/(2k).
    #[test]
    fn equal_pairs_share_equally() {
        let r = share_load(&[2.0e8, 2.0e8], &[0.0, 0.0], 1000.0);
        assert!((r.loads[0] - 500.0).abs() < 1e-9 && (r.loads[1] - 500.0).abs() < 1e-9);
        assert!((r.loaded_ste - 1000.0 / 4.0e8).abs() < 1e-18);
        assert!((r.stiffness - 4.0e8).abs() < 1e-3);
    }

    /// (L1) a pair separated by more than the deflection of the other carries nothing;
    /// a slightly separated one carries k (e_hat - e_n).
    #[test]
    fn separated_pair_takes_load_only_after_contact() {
        let k = [1.0e8, 1.0e8];
        let far = share_load(&k, &[0.0, 20.0e-6], 1000.0); // deflection 10 um < 20 um
        assert_eq!(far.loads[1], 0.0);
        assert!((far.loads[0] - 1000.0).abs() < 1e-9);
        let near = share_load(&k, &[0.0, 4.0e-6], 1000.0);
        // e_hat = (W + k e2) / 2k = (1000 + 400) / 2e8 = 7 um
        assert!((near.loaded_ste - 7.0e-6).abs() < 1e-15);
        assert!((near.loads[1] - 300.0).abs() < 1e-6);
        assert!((near.stiffness - 1000.0 / 7.0e-6).abs() < 1e-3);
    }

    /// (L4) zero load: k = sum over the pairs at the smallest separation.
    #[test]
    fn linear_limit_counts_closest_pairs() {
        let r = share_load(&[1.0e8, 3.0e8, 5.0e8], &[1.0e-6, 1.0e-6, 2.0e-6], 0.0);
        assert_eq!(r.stiffness, 4.0e8);
        assert_eq!(r.loaded_ste, 1.0e-6);
        assert_eq!(r.loads, [0.0; MAX_PAIRS]);
    }
}
