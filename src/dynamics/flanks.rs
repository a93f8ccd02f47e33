//! The drive and back flanks' tables of the dynamics (docs/damping.md,
//! "Four quadrants"; `gear::flanks` F1).
//!
//! The drive flanks' table (`MeshModel::table`, or `reverse_table` in
//! reverse rotation) is indexed by the mesh phase x of the state. The back
//! flanks at phase x are in the drive flanks' configuration at c_B - x
//! (F1): their table is the drive flanks' table read backwards from c_B,
//! a permutation of its knots (`Mirror`), with the film of the other
//! contact history (the contact on the back flanks runs the other way
//! along the path). Both flanks' right-hand-side coefficients live in one
//! table on the union of both knot sets (`Merge`), so that one look-up
//! serves either flank and every jump of either table is a segment bound.
//!
//! Without c_B (a table built by hand) the back flanks take the drive
//! flanks' table at the same phase with e negated: the classical one-table
//! backlash model of eq. (2), delta = x + b with x = q - e (Kahraman and
//! Singh, J. Sound Vib. 142(1), 1990).

pub use crate::gear::flanks::mirror_phase;
use crate::model::mesh_table::{MeshPoint, MeshTable};
use crate::numerics::periodic::KnotError;

/// The back flanks' table as a permutation of the drive flanks' knots.
#[derive(Clone, Debug, PartialEq)]
pub struct Mirror {
    /// Knot phases of the back table.
    phases: Vec<f64>,
    /// Back knot i is the drive knot `source[i]`.
    source: Vec<usize>,
    /// No c_B: the same phases, e negated (module docs).
    classical: bool,
}

/// The back flank's point from the drive flank's point `p` of the other
/// contact history: the same pairs, loads, radii and film, the sliding
/// traction F_sn = D_n (U2 - U1) of the opposite rotation (negated). In the
/// classical model e is negated as well (the dead zone moves with e).
fn back_point(p: &MeshPoint, classical: bool) -> MeshPoint {
    let mut out = *p;
    for q in out.pairs.iter_mut() {
        q.sliding_traction = -q.sliding_traction;
    }
    if classical {
        out.ste = -p.ste;
        out.loaded_ste = -p.loaded_ste;
    }
    out
}

impl Mirror {
    /// The mirror of a drive table with these knot `phases` (period p_b =
    /// the last phase) about `c` = c_B (F1), or the classical identity for
    /// `None`. The drive table must have a knot at c (a knot, or both
    /// limits of a jump).
    pub fn new(phases: &[f64], c: Option<f64>) -> Result<Mirror, KnotError> {
        let n = phases.len();
        let period = phases[n - 1];
        let Some(c) = c else {
            return Ok(Mirror {
                phases: phases.to_vec(),
                source: (0..n).collect(),
                classical: true,
            });
        };
        let left = phases.partition_point(|&x| x < c);
        let right = phases.partition_point(|&x| x <= c);
        if !(c >= 0.0 && c < period) || right == left {
            return Err(KnotError::Ends);
        }
        // s = c - x for x from c down to 0 (the left limit at c first), then
        // s = c + (p_b - x) for x from p_b down to c (its right limit last).
        let mut source: Vec<usize> = if c > 0.0 {
            (0..left + 1).rev().collect()
        } else {
            Vec::new()
        };
        source.extend((right - 1..n).rev());
        let mut out: Vec<f64> = source
            .iter()
            .map(|&k| mirror_phase(c, phases[k], period))
            .collect();
        let m = out.len();
        out[m - 1] = period;
        // At x = c itself: the first knot has s = 0 exactly (c - c); with c
        // = 0 the second part starts there (c + (p_b - p_b)).
        out[0] = 0.0;
        Ok(Mirror {
            phases: out,
            source,
            classical: false,
        })
    }

    /// The back flanks' table from the drive-flank table `source` (the
    /// knots this mirror was built on; allocates).
    pub fn table(&self, source: &MeshTable) -> Result<MeshTable, KnotError> {
        let points: Vec<&MeshPoint> = source.knots().map(|(_, p)| p).collect();
        MeshTable::new(
            source.period(),
            self.phases
                .iter()
                .zip(&self.source)
                .map(|(&s, &k)| (s, back_point(points[k], self.classical)))
                .collect(),
        )
    }

    /// Writes the back flanks' points from `source` into `back` (a table of
    /// `table`; no allocation).
    pub fn fill(&self, source: &MeshTable, back: &mut MeshTable) {
        for (b, &k) in back.points_mut().iter_mut().zip(&self.source) {
            *b = back_point(source.point(k), self.classical);
        }
    }

    /// The drive knot of back knot i.
    pub fn source(&self, i: usize) -> usize {
        self.source[i]
    }
}

/// Where a knot of the union grid takes each flank's value: knot `.0` of
/// that flank's table blended with the next by `.1` (0: the knot itself).
pub type KnotPlan = (usize, f64);

/// The union of the drive and back tables' knots (module docs): at a phase
/// where either table jumps, two knots (left and right limit of each; a
/// table without a jump there gives its one value to both).
#[derive(Clone, Debug, PartialEq)]
pub struct Merge {
    pub phases: Vec<f64>,
    pub drive: Vec<KnotPlan>,
    pub back: Vec<KnotPlan>,
}

/// The plan of the `r`-th of `m` union knots at phase `p` in a table with
/// knot `phases` (`p` inside [0, period]).
fn plan(phases: &[f64], p: f64, r: usize) -> KnotPlan {
    let lo = phases.partition_point(|&x| x < p);
    let hi = phases.partition_point(|&x| x <= p);
    match hi - lo {
        0 => {
            let k = lo - 1;
            (k, (p - phases[k]) / (phases[k + 1] - phases[k]))
        }
        1 => (lo, 0.0),
        _ => (lo + r.min(1), 0.0),
    }
}

impl Merge {
    pub fn new(drive: &[f64], back: &[f64]) -> Merge {
        let mut unique: Vec<f64> = drive.iter().chain(back).copied().collect();
        unique.sort_by(f64::total_cmp);
        unique.dedup();
        let count = |phases: &[f64], p: f64| {
            phases.partition_point(|&x| x <= p) - phases.partition_point(|&x| x < p)
        };
        let mut out = Merge {
            phases: Vec::new(),
            drive: Vec::new(),
            back: Vec::new(),
        };
        for p in unique {
            let m = count(drive, p).max(count(back, p)).max(1);
            for r in 0..m {
                out.phases.push(p);
                out.drive.push(plan(drive, p, r));
                out.back.push(plan(back, p, r));
            }
        }
        out
    }

    /// Phases where either table jumps, inside (0, p_b).
    pub fn jumps(&self) -> Vec<f64> {
        let n = self.phases.len();
        self.phases
            .windows(2)
            .filter(|w| w[0] == w[1] && w[0] > 0.0 && w[0] < self.phases[n - 1])
            .map(|w| w[0])
            .collect()
    }
}

/// A table's point at a union knot's plan.
pub fn planned_point(table: &MeshTable, (k, f): KnotPlan) -> MeshPoint {
    if f == 0.0 {
        *table.point(k)
    } else {
        <MeshPoint as crate::numerics::periodic::Knot>::lerp(table.point(k), table.point(k + 1), f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(phases: &[f64]) -> MeshTable {
        MeshTable::new(
            phases[phases.len() - 1],
            phases
                .iter()
                .enumerate()
                .map(|(i, &s)| {
                    (
                        s,
                        MeshPoint {
                            stiffness: i as f64,
                            ste: s,
                            ..Default::default()
                        },
                    )
                })
                .collect(),
        )
        .unwrap()
    }

    /// The back table is the drive table read backwards from c: B(s) =
    /// A(c - s) for every s (both sides of every jump), checked at the
    /// knots and between them; a jump of A at x becomes one of B at c - x
    /// with the limits exchanged, A's wrap at 0 a jump of B at c.
    #[test]
    fn mirror_reads_the_drive_table_backwards() {
        // Period 1, jump at 0.6, knot at c = 0.25.
        let phases = [0.0, 0.1, 0.25, 0.4, 0.6, 0.6, 0.8, 1.0];
        let a = table(&phases);
        let m = Mirror::new(&phases, Some(0.25)).unwrap();
        let b = m.table(&a).unwrap();
        let eval_a = |x: f64| a.eval(x).stiffness;
        for i in 1..200 {
            let s = i as f64 / 200.0;
            let x = (0.25 - s).rem_euclid(1.0);
            // Away from the jumps (B at 0.25 and 0.65) the values agree.
            if (s - 0.25).abs() > 1e-9 && (s - 0.65).abs() > 1e-9 {
                assert!((b.eval(s).stiffness - eval_a(x)).abs() < 1e-12, "s = {s}");
            }
        }
        let jumps: Vec<f64> = b
            .knots()
            .collect::<Vec<_>>()
            .windows(2)
            .filter(|w| w[0].0 == w[1].0)
            .map(|w| w[0].0)
            .collect();
        assert_eq!(jumps.len(), 2);
        assert!((jumps[0] - 0.25).abs() < 1e-15 && (jumps[1] - 0.65).abs() < 1e-12);
        // The right limit of B at 0.65 is A's left limit at 0.6 (knot 4).
        assert_eq!(b.eval(0.65).stiffness, 4.0);
        assert_eq!(
            b.eval(0.25).stiffness,
            7.0,
            "B's right limit at c is A at p_b"
        );
        // Classical: the same phases, e negated.
        let c = Mirror::new(&phases, None).unwrap().table(&a).unwrap();
        assert_eq!(c.eval(0.3).ste, -a.eval(0.3).ste);
    }

    /// The union grid takes each table's own value at its knots and its
    /// interpolation elsewhere; both limits where either table jumps.
    #[test]
    fn merge_keeps_both_tables_exactly() {
        let pa = [0.0, 0.3, 0.5, 0.5, 1.0];
        let pb = [0.0, 0.2, 0.7, 0.7, 1.0];
        let (a, b) = (table(&pa), table(&pb));
        let m = Merge::new(&pa, &pb);
        assert_eq!(m.jumps(), vec![0.5, 0.7]);
        for (i, &s) in m.phases.iter().enumerate() {
            let va = planned_point(&a, m.drive[i]).ste;
            let vb = planned_point(&b, m.back[i]).ste;
            assert!((va - s).abs() < 1e-15 && (vb - s).abs() < 1e-15);
        }
        // At 0.5: A's two limits (knots 2 and 3), B's interpolation twice.
        let at: Vec<usize> = (0..m.phases.len())
            .filter(|&i| m.phases[i] == 0.5)
            .collect();
        assert_eq!(at.len(), 2);
        assert_eq!((m.drive[at[0]], m.drive[at[1]]), ((2, 0.0), (3, 0.0)));
        assert_eq!(m.back[at[0]], m.back[at[1]]);
    }
}
