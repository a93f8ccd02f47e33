//! A periodic, piecewise-linear table with a uniform-bucket index: the one
//! look-up behind the mesh-cycle table (`model::mesh_table::MeshTable`) and
//! the dynamics' right-hand-side coefficients.
//!
//! **Knots.** Phases are finite and non-decreasing from exactly 0 to exactly
//! the period; a repeated phase marks a jump (left limit first, at most two
//! knots at one phase). Interpolation is linear between knots and never
//! across a jump: at a jump phase the right limit is taken, so corners are
//! exact whatever the sampling density.
//!
//! **Index.** The period is cut into `BUCKETS_PER_KNOT` x (knot count) equal
//! cells; each holds the last knot at or before the cell start. A look-up
//! starts there and walks at most a few knots (O(1) on average, no
//! allocation). The index is derived data: it is rebuilt, never stored.

use serde::{Deserialize, Serialize};
use std::fmt;

/// Cells of the bucket index per knot (4: a cell is a quarter of the mean
/// knot spacing, so the walk from a cell's start knot is short).
pub const BUCKETS_PER_KNOT: usize = 4;

/// A value that can be tabulated: linear blend and a finiteness check.
pub trait Knot: Clone {
    /// `(1 - f) a + f b`, f in \[0, 1\] (discrete parts may come from `a`,
    /// the left knot of the interval, i.e. the right limit at a jump).
    fn lerp(a: &Self, b: &Self, f: f64) -> Self;
    /// Are all real parts finite?
    fn is_finite(&self) -> bool;
}

impl<const N: usize> Knot for [f64; N] {
    #[inline(always)]
    fn lerp(a: &Self, b: &Self, f: f64) -> Self {
        let mut out = [0.0; N];
        for i in 0..N {
            out[i] = a[i] + f * (b[i] - a[i]);
        }
        out
    }

    fn is_finite(&self) -> bool {
        self.iter().all(|v| v.is_finite())
    }
}

/// Knots that cannot form a table (phases and periods in the table's unit).
#[derive(Clone, Debug, PartialEq)]
pub enum KnotError {
    /// The period is not a positive number.
    Period(f64),
    /// Fewer than two knots.
    TooFewKnots,
    /// The knots do not start at phase 0 and end at the period.
    Ends,
    /// Knot phases decrease (the two phases).
    Decreasing(f64, f64),
    /// Three knots at one phase.
    ThreeKnots(f64),
    /// A non-finite value at a phase.
    NonFinite(f64),
}

impl fmt::Display for KnotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            KnotError::Period(p) => write!(f, "period {p} must be positive"),
            KnotError::TooFewKnots => f.write_str("needs at least two knots"),
            KnotError::Ends => f.write_str("knots must start at phase 0 and end at the period"),
            KnotError::Decreasing(a, b) => {
                write!(f, "knot phases must not decrease ({a} then {b})")
            }
            KnotError::ThreeKnots(s) => write!(f, "three knots at phase {s}"),
            KnotError::NonFinite(s) => write!(f, "non-finite value at phase {s}"),
        }
    }
}

impl std::error::Error for KnotError {}

/// The stored form of a table: period and knots (the index is rebuilt).
#[derive(Serialize, Deserialize)]
#[serde(rename = "PeriodicTable")]
struct StoredTable<T> {
    period: f64,
    phases: Vec<f64>,
    points: Vec<T>,
}

/// A periodic, piecewise-linear table of `T` over one period.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(
    into = "StoredTable<T>",
    try_from = "StoredTable<T>",
    bound(
        serialize = "T: Knot + Serialize",
        deserialize = "T: Knot + Deserialize<'de>"
    )
)]
pub struct PeriodicTable<T: Knot> {
    period: f64,
    /// Knot phases (module docs).
    phases: Vec<f64>,
    points: Vec<T>,
    /// 1/(phase[k+1] - phase[k]), 0 across a jump.
    inverse_widths: Vec<f64>,
    /// For each of `buckets.len()` equal cells of the period: the last knot
    /// index at or before the cell start.
    buckets: Vec<u32>,
    /// buckets.len() / period.
    bucket_density: f64,
}

impl<T: Knot> From<PeriodicTable<T>> for StoredTable<T> {
    fn from(t: PeriodicTable<T>) -> Self {
        StoredTable {
            period: t.period,
            phases: t.phases,
            points: t.points,
        }
    }
}

impl<T: Knot> TryFrom<StoredTable<T>> for PeriodicTable<T> {
    type Error = KnotError;
    fn try_from(s: StoredTable<T>) -> Result<Self, KnotError> {
        if s.phases.len() != s.points.len() {
            return Err(KnotError::TooFewKnots);
        }
        PeriodicTable::new(s.period, s.phases.into_iter().zip(s.points).collect())
    }
}

impl<T: Knot> PeriodicTable<T> {
    /// Builds a table from `(phase, value)` knots, checked as the module
    /// docs require (and every value finite).
    pub fn new(period: f64, knots: Vec<(f64, T)>) -> Result<Self, KnotError> {
        if !(period.is_finite() && period > 0.0) {
            return Err(KnotError::Period(period));
        }
        if knots.len() < 2 {
            return Err(KnotError::TooFewKnots);
        }
        if knots[0].0 != 0.0 || knots[knots.len() - 1].0 != period {
            return Err(KnotError::Ends);
        }
        for w in knots.windows(2) {
            if !(w[1].0 >= w[0].0) {
                return Err(KnotError::Decreasing(w[0].0, w[1].0));
            }
        }
        for w in knots.windows(3) {
            if w[0].0 == w[2].0 {
                return Err(KnotError::ThreeKnots(w[0].0));
            }
        }
        if let Some((s, _)) = knots.iter().find(|(_, p)| !p.is_finite()) {
            return Err(KnotError::NonFinite(*s));
        }
        let (phases, points): (Vec<f64>, Vec<T>) = knots.into_iter().unzip();
        let n_buckets = BUCKETS_PER_KNOT * phases.len();
        let mut buckets = Vec::with_capacity(n_buckets);
        let mut k = 0usize;
        for b in 0..n_buckets {
            let start = period * b as f64 / n_buckets as f64;
            while k + 2 < phases.len() && phases[k + 1] <= start {
                k += 1;
            }
            buckets.push(k as u32);
        }
        let inverse_widths = phases
            .windows(2)
            .map(|w| {
                if w[1] > w[0] {
                    1.0 / (w[1] - w[0])
                } else {
                    0.0
                }
            })
            .collect();
        Ok(PeriodicTable {
            period,
            phases,
            points,
            inverse_widths,
            buckets,
            bucket_density: n_buckets as f64 / period,
        })
    }

    pub fn period(&self) -> f64 {
        self.period
    }

    /// The knot phases.
    pub fn phases(&self) -> &[f64] {
        &self.phases
    }

    /// The knots `(phase, value)` in order.
    pub fn knots(&self) -> impl Iterator<Item = (f64, &T)> {
        self.phases.iter().copied().zip(self.points.iter())
    }

    /// Mutable access to the knot values (the phases stay).
    pub fn points_mut(&mut self) -> &mut [T] {
        &mut self.points
    }

    /// Phase average (1/period) int_0^period f ds of a quantity of the
    /// table: the exact trapezoid rule on each knot interval (jumps have
    /// zero width), so exact for any `f` linear in the table's values.
    pub fn period_mean(&self, f: impl Fn(&T) -> f64) -> f64 {
        let mut sum = 0.0;
        for i in 1..self.phases.len() {
            let ds = self.phases[i] - self.phases[i - 1];
            sum += ds * (f(&self.points[i - 1]) + f(&self.points[i])) / 2.0;
        }
        sum / self.period
    }

    /// Wraps any phase (even negative) into `[0, period)`.
    pub fn wrap(&self, phase: f64) -> f64 {
        let r = phase.rem_euclid(self.period);
        if r >= self.period { 0.0 } else { r }
    }

    /// The value at `phase` (any real; wrapped).
    pub fn eval(&self, phase: f64) -> T {
        let s = self.wrap(phase);
        self.eval_at(self.interval(s), s)
    }

    /// Index k of the knot interval holding `phase` in \[0, period\]: the
    /// last k with phases\[k\] <= phase (the last interval also takes
    /// phase = period; at a jump the right limit's interval).
    #[inline(always)]
    pub fn interval(&self, phase: f64) -> usize {
        let nb = self.buckets.len();
        let b = ((phase * self.bucket_density) as usize).min(nb - 1);
        let mut k = self.buckets[b] as usize;
        // The cell index may round up past `phase` at a cell boundary.
        while k > 0 && self.phases[k] > phase {
            k -= 1;
        }
        let last = self.phases.len() - 2;
        while k < last && self.phases[k + 1] <= phase {
            k += 1;
        }
        k
    }

    /// The value of knot k.
    #[inline(always)]
    pub fn point(&self, k: usize) -> &T {
        &self.points[k]
    }

    /// The weight f of knot k + 1 at `phase` in interval k (the blend
    /// (1 - f) point(k) + f point(k + 1) of `eval_at`; 0 across a jump).
    #[inline(always)]
    pub fn weight(&self, k: usize, phase: f64) -> f64 {
        (phase - self.phases[k]) * self.inverse_widths[k]
    }

    /// Does interval k hold `phase` (inside its half-open range)?
    #[inline(always)]
    pub fn holds(&self, k: usize, phase: f64) -> bool {
        k < self.inverse_widths.len() && self.phases[k] <= phase && phase < self.phases[k + 1]
    }

    /// Linear interpolation in interval k, which must hold `phase` (or be
    /// `interval(phase)`); a zero-width interval gives its left knot.
    #[inline(always)]
    pub fn eval_at(&self, k: usize, phase: f64) -> T {
        let (a, b, f) = self.parts_at(k, phase);
        T::lerp(a, b, f)
    }

    /// The knots of interval k and the blend fraction at `phase` (as
    /// `eval_at` uses them), for a caller that needs only part of a knot:
    /// `T::lerp(a, b, f)` is `eval_at(k, phase)`.
    #[inline(always)]
    pub fn parts_at(&self, k: usize, phase: f64) -> (&T, &T, f64) {
        let f = (phase - self.phases[k]) * self.inverse_widths[k];
        (&self.points[k], &self.points[k + 1], f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table() -> PeriodicTable<[f64; 1]> {
        // Unit period: 1 -> 2 on [0, 0.5], jump to 5, flat to 1.
        PeriodicTable::new(
            1.0,
            vec![(0.0, [1.0]), (0.5, [2.0]), (0.5, [5.0]), (1.0, [5.0])],
        )
        .unwrap()
    }

    /// Linear between knots, the right limit at a jump, periodic wrap
    /// (exact values of the piecewise-linear function; 1e-15 round-off).
    #[test]
    fn interpolates_keeps_jumps_and_wraps() {
        let t = table();
        assert!((t.eval(0.25)[0] - 1.5).abs() < 1e-15);
        assert_eq!(t.eval(0.5)[0], 5.0);
        assert_eq!(t.eval(0.75)[0], 5.0);
        assert!((t.eval(1.25)[0] - 1.5).abs() < 1e-15);
        assert!((t.eval(-0.75)[0] - 1.5).abs() < 1e-15);
    }

    /// `interval` is the last knot at or before the phase for every phase,
    /// including every bucket boundary (where the cell index rounds).
    #[test]
    fn interval_is_the_last_knot_at_or_before_the_phase() {
        let phases: Vec<f64> = (0..=37).map(|i| (i as f64 / 37.0).powi(2) * 0.7).collect();
        let period = 0.7;
        let mut knots: Vec<(f64, [f64; 1])> = phases.iter().map(|&s| (s, [s])).collect();
        knots.last_mut().unwrap().0 = period;
        let t = PeriodicTable::new(period, knots).unwrap();
        let nb = BUCKETS_PER_KNOT * t.phases().len();
        let probes = (0..=nb).flat_map(|b| {
            let s = period * b as f64 / nb as f64;
            [s.next_down(), s, s.next_up()]
        });
        for s in probes.filter(|s| (0.0..=period).contains(s)) {
            let k = t.interval(s);
            let expected = t.phases()[..t.phases().len() - 1]
                .iter()
                .rposition(|&p| p <= s)
                .unwrap();
            assert_eq!(k, expected, "phase {s}");
        }
    }

    /// Serde stores period and knots; the restored table is identical.
    #[test]
    fn serde_round_trip_rebuilds_the_index() {
        let t = table();
        let json = serde_json::to_string(&t).unwrap();
        assert!(!json.contains("buckets"));
        let back: PeriodicTable<[f64; 1]> = serde_json::from_str(&json).unwrap();
        assert_eq!(back, t);
        let bad = json.replace("0.5,0.5", "0.5,0.4");
        assert!(serde_json::from_str::<PeriodicTable<[f64; 1]>>(&bad).is_err());
    }

    #[test]
    fn rejects_bad_knots() {
        let p = |s: f64, v: f64| (s, [v]);
        assert_eq!(
            PeriodicTable::new(1.0, vec![p(0.0, 1.0)]).unwrap_err(),
            KnotError::TooFewKnots
        );
        assert_eq!(
            PeriodicTable::new(1.0, vec![p(0.0, 1.0), p(0.9, 1.0)]).unwrap_err(),
            KnotError::Ends
        );
        assert_eq!(
            PeriodicTable::new(1.0, vec![p(0.0, f64::NAN), p(1.0, 1.0)]).unwrap_err(),
            KnotError::NonFinite(0.0)
        );
        assert_eq!(
            PeriodicTable::new(-1.0, vec![p(0.0, 1.0), p(1.0, 1.0)]).unwrap_err(),
            KnotError::Period(-1.0)
        );
    }
}
