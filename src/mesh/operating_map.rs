//! The operating map of the EHL damping (docs/damping.md, "Operating map";
//! LK2011 secs. 2.2-2.3, docs/model.md secs. 2, 3, 5, 6).
//!
//! LK2011 conclude that the mesh damping changes with speed, torque and oil
//! temperature. The single-point table of `damping::build_mesh_model` holds
//! one operating point; this map holds the whole mesh-cycle table (k, e,
//! e_hat, pair loads, D_n, F_sn, F_rn, central film, max eta* and the
//! asperity load per pair slot) at every node of a grid in
//!
//! - pinion speed w1, nodes log-spaced (the film grows ~ u^0.7, D ~ u^-0.3
//!   .. u^-1: power laws are smooth in ln w1);
//! - pinion torque abs(T1), nodes log-spaced (the loads scale with T1, the
//!   Hertz width ~ T1^0.5, D in the Eyring regime ~ T1^0.5);
//! - oil temperature, nodes evenly spaced, with a node at every temperature
//!   of the lubricant data (the ATF rows of LK2011 Table 2 at 25, 50 and
//!   75 degC), since the lubricant properties are interpolated piecewise
//!   between those rows and have a kink there.
//!
//! Each node is one transient tooth pass (`damping::tooth_pass`) on the
//! load table of its torque (so k(t), e(t) and the loads follow the torque,
//! including any micro-geometry), all nodes on one common phase grid: the
//! load table's knots (the same for every torque: samples, jumps and relief
//! starts are geometric) plus a graded cluster at the pitch point's phase,
//! where D_n peaks (spacing from the smallest pitch step of the passes,
//! growing by `damping::PITCH_GRADING_RATIO`), plus the start of the back
//! flanks' table (`gear::flanks` F1). Each node also holds the film of the
//! gear-driven contact history (`damping`, "Pass families"; coast and
//! reverse rotation, `MeshModel::reverse_table`): the node's second pass
//! (`damping::reversed_tooth_pass`), or for a pair that is its own exchange
//! its first pass read backwards, with no second pass. The look-up takes
//! the speed's magnitude.
//!
//! **Interpolation.** Tensor product of one-dimensional Lagrange
//! interpolation on the (up to) four nearest nodes of each axis (cubic;
//! quadratic or linear where the axis has fewer nodes on that side), in the
//! variables ln w1, ln abs(T1) and the temperature; a temperature stencil never
//! reaches across a lubricant-data temperature (the kink). A field whose
//! values at a knot have one strict sign at every node is interpolated in
//! ln abs(value) (D_n, films, viscosities, stiffness, loads: smooth power laws,
//! exact for D ~ w1^a T1^b), any other (a traction that vanishes at some
//! node) linearly. The jumps at LPSTC/HPSTC stay exact: every node has both
//! limits at the same phases. Outside the range the nearest edge is used
//! (`Lookup::clamped` says which axis; the caller reports it).
//!
//! **Threads.** The passes are independent; they run on
//! `std::thread::scope` workers that take node indices from a shared
//! counter, and each result is stored at its node's index, so the map is
//! bit-identical for any number of threads (tests/operating_map.rs). The
//! load tables of the torque nodes before them and the filling of each
//! node's table after them run the same way (`parallel_map`).

use crate::gear::GearPair;
use crate::gear::load_distribution;
use crate::lubricant::{ATF_TABLE, Lubricant};
use crate::mesh::damping::{self, DampingError, PassOptions};
use crate::mesh::mixed::AsperityContact;
use crate::model::mesh_table::{MAX_PAIRS, MeshPoint, MeshTable, PairPoint};
use crate::model::params::ModelParameters;
use crate::model::range::number;
use crate::numerics::periodic::Knot;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The declared operating range (SI): pinion speed \[rad/s\], abs(pinion torque)
/// \[N m\], oil temperature \[K\]. Each as (min, max); min == max collapses
/// that axis to one node.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MapRange {
    pub speed: (f64, f64),
    pub torque: (f64, f64),
    pub oil_temperature: (f64, f64),
}

/// rpm -> rad/s.
const RPM: f64 = std::f64::consts::PI / 30.0;

impl Default for MapRange {
    /// The example pair's useful range: 500-4000 rpm, 50-450 N m, 25-75 degC
    /// (the ATF data of LK2011 Table 2).
    fn default() -> Self {
        MapRange {
            speed: (500.0 * RPM, 4000.0 * RPM),
            torque: (50.0, 450.0),
            oil_temperature: (ATF_TABLE[0].temperature, ATF_TABLE[2].temperature),
        }
    }
}

impl MapRange {
    /// A range collapsed to one operating point (the frozen single-point table).
    pub fn point(speed: f64, torque: f64, oil_temperature: f64) -> Self {
        MapRange {
            speed: (speed, speed),
            torque: (torque.abs(), torque.abs()),
            oil_temperature: (oil_temperature, oil_temperature),
        }
    }

    /// This range widened to include (speed, abs(torque), oil temperature).
    pub fn including(&self, speed: f64, torque: f64, oil_temperature: f64) -> Self {
        let w = |(a, b): (f64, f64), x: f64| (a.min(x), b.max(x));
        MapRange {
            speed: w(self.speed, speed),
            torque: w(self.torque, torque.abs()),
            oil_temperature: w(self.oil_temperature, oil_temperature),
        }
    }

    /// This range with every axis narrower than `COLLAPSE_TOLERANCE`
    /// (relative) collapsed to its upper value (one node): a range one
    /// rounding step wide (speedMin = speedMax typed with one digit less
    /// than nominalSpeed) would otherwise give two nodes 1e-16 apart, whose
    /// Lagrange weights are not finite.
    pub fn collapsed(&self) -> Self {
        let c = |(a, b): (f64, f64)| {
            if (b - a).abs() <= COLLAPSE_TOLERANCE * b.abs() {
                (b, b)
            } else {
                (a, b)
            }
        };
        MapRange {
            speed: c(self.speed),
            torque: c(self.torque),
            oil_temperature: c(self.oil_temperature),
        }
    }

    fn check(&self) -> Result<(), DampingError> {
        let bad = |field: &'static str, value: f64, reason: &str| {
            Err(DampingError::Parameter {
                field,
                value,
                reason: reason.into(),
            })
        };
        for (lo, hi, (a, b), what) in [
            ("speedMin", "speedMax", self.speed, "rad/s"),
            ("torqueMin", "torqueMax", self.torque, "N m"),
            (
                "oilTemperatureMin",
                "oilTemperatureMax",
                self.oil_temperature,
                "K",
            ),
        ] {
            if !(a.is_finite() && a > 0.0) {
                return bad(lo, a, &format!("must be a finite number > 0 {what}"));
            }
            if !(b.is_finite() && b >= a) {
                return bad(hi, b, &format!("must be finite and >= {lo} = {a} {what}"));
            }
        }
        Ok(())
    }
}

/// An axis of the range narrower than this, relative to its upper bound,
/// is one node (`MapRange::collapsed`): far above round-off (1e-16) and far
/// below any spacing of operating points that matters (a 1e-9 change of
/// speed, torque or temperature moves no result).
pub const COLLAPSE_TOLERANCE: f64 = 1.0e-9;

/// Node counts and threads of the map.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MapOptions {
    /// Largest ratio of neighbouring speed nodes (log spacing).
    pub speed_ratio: f64,
    /// Largest ratio of neighbouring torque nodes (log spacing).
    pub torque_ratio: f64,
    /// Largest spacing of the temperature nodes \[K\].
    pub temperature_step: f64,
    /// Worker threads (0: `std::thread::available_parallelism`).
    pub threads: usize,
    pub pass: PassOptions,
}

/// Default speed-node ratio: 500-4000 rpm in 4 nodes (500, 1000, 2000,
/// 4000 rpm). The node spacings are the coarsest of those tried that keep
/// the interpolation error within the tolerances everywhere in the
/// range, at the middle of every cell as well as at the 12 points
/// (docs/damping.md, "Operating map": 3 speeds, ratio 2.9, met the 12
/// points but was 4.8% off in zeta max at the cell middle 841 rpm, 60 N m,
/// 68.75 degC; 4 speeds x 4 torques x 3 temperatures was 11% off in
/// zeta's harmonics, mostly from the torque and temperature axes).
pub const DEFAULT_SPEED_RATIO: f64 = 2.0;
/// Default torque-node ratio: 50-450 N m in 7 nodes (a factor 1.44).
pub const DEFAULT_TORQUE_RATIO: f64 = 1.5;
/// Default temperature spacing \[K\]: 25-75 degC in 5 nodes (12.5 K; the ATF
/// rows at 25, 50, 75 degC are nodes).
pub const DEFAULT_TEMPERATURE_STEP: f64 = 12.5;

impl Default for MapOptions {
    fn default() -> Self {
        MapOptions {
            speed_ratio: DEFAULT_SPEED_RATIO,
            torque_ratio: DEFAULT_TORQUE_RATIO,
            temperature_step: DEFAULT_TEMPERATURE_STEP,
            threads: 0,
            pass: PassOptions::default(),
        }
    }
}

/// f(0), .., f(count - 1) on up to `threads` `std::thread::scope` workers
/// that take indices from a shared counter; each result is stored at its
/// index, so the output does not depend on the number of threads. The
/// first error (by index) is returned, and once an index has failed no
/// worker starts a higher one: every lower index has been handed out
/// already (the counter rises), so the first error is the same for any
/// thread count, and a failing map stops within one pass per worker
/// instead of computing every node first.
fn parallel_map<T: Send>(
    count: usize,
    threads: usize,
    f: impl Fn(usize) -> Result<T, DampingError> + Sync,
) -> Result<Vec<T>, DampingError> {
    let next = AtomicUsize::new(0);
    let first_failure = AtomicUsize::new(usize::MAX);
    let mut slots: Vec<Option<Result<T, DampingError>>> = Vec::new();
    slots
        .try_reserve_exact(count)
        .map_err(|_| DampingError::Parameter {
            field: "operating map",
            value: count as f64,
            reason: "not enough memory for the map's node list".into(),
        })?;
    slots.extend((0..count).map(|_| None));
    let results = Mutex::new(slots);
    std::thread::scope(|scope| {
        for _ in 0..threads.clamp(1, count.max(1)) {
            scope.spawn(|| {
                loop {
                    let idx = next.fetch_add(1, Ordering::Relaxed);
                    if idx >= count || idx > first_failure.load(Ordering::Relaxed) {
                        break;
                    }
                    let r = f(idx);
                    if r.is_err() {
                        first_failure.fetch_min(idx, Ordering::Relaxed);
                    }
                    if let Ok(mut v) = results.lock() {
                        v[idx] = Some(r);
                    }
                }
            });
        }
    });
    let results = results.into_inner().map_err(|_| {
        DampingError::Internal("a worker thread of the operating map panicked".into())
    })?;
    let failed = first_failure.into_inner();
    results
        .into_iter()
        .take(failed.saturating_add(1))
        .map(|r| {
            r.unwrap_or_else(|| {
                Err(DampingError::Internal(
                    "a node of the operating map was not computed".into(),
                ))
            })
        })
        .collect()
}

/// Where a node sits in the map: its indices and the node counts of the
/// speed, torque and temperature axes.
#[derive(Clone, Copy)]
struct NodeIndex {
    index: (usize, usize, usize),
    counts: (usize, usize, usize),
}

/// The error of a map node whose tooth pass failed, named by the map
/// parameter the user can change: the bound at whose edge the node sits,
/// the thin-film edges first (speedMin, oilTemperatureMax, torqueMax: the
/// film is thinnest at low speed, hot oil and high load, where the passes
/// of real pairs failed), then the others; `ehlNodes` for a node inside
/// the range (or a one-node map at the start point). The reason names the
/// node's operating point, where along the path the pass failed and what
/// to change.
fn node_failure(
    gear: &GearPair,
    range: &MapRange,
    point: &OperatingPoint,
    at: NodeIndex,
    nodes: usize,
    history: &str,
    error: &DampingError,
) -> DampingError {
    let ((i, j, k), (ni, nj, nk)) = (at.index, at.counts);
    let edges = [
        (
            ni > 1 && i == 0,
            "speedMin",
            range.speed.0,
            "raise speedMin",
        ),
        (
            nk > 1 && k == nk - 1,
            "oilTemperatureMax",
            range.oil_temperature.1,
            "lower oilTemperatureMax",
        ),
        (
            nj > 1 && j == nj - 1,
            "torqueMax",
            range.torque.1,
            "lower torqueMax",
        ),
        (
            ni > 1 && i == ni - 1,
            "speedMax",
            range.speed.1,
            "lower speedMax",
        ),
        (
            nk > 1 && k == 0,
            "oilTemperatureMin",
            range.oil_temperature.0,
            "raise oilTemperatureMin",
        ),
        (
            nj > 1 && j == 0,
            "torqueMin",
            range.torque.0,
            "raise torqueMin",
        ),
    ];
    let at_edges: Vec<&str> = edges.iter().filter(|e| e.0).map(|e| e.1).collect();
    let (field, value, change) = edges
        .iter()
        .find(|e| e.0)
        .map_or(("ehlNodes", nodes as f64, "raise ehlNodes"), |e| {
            (e.1, e.2, e.3)
        });
    let place = match error {
        DampingError::Ehl { position, .. } => {
            format!(" ({})", damping::describe_position(gear, *position))
        }
        DampingError::Parameter { .. }
        | DampingError::Internal(_)
        | DampingError::Budget { .. } => String::new(),
    };
    // The finest grid the pass reached (its a-priori choice and its
    // refinements): raising ehlNodes helps only beyond it.
    let reached = match error {
        DampingError::Ehl { nodes: r, .. } => (*r).max(nodes),
        _ => nodes,
    };
    let grid = if reached > nodes {
        format!(
            "raise ehlNodes above {reached} (now {nodes}; the pass's grid reached {reached} nodes)"
        )
    } else {
        format!("raise ehlNodes (now {nodes})")
    };
    let node = if at_edges.is_empty() {
        "a node inside the map's range".to_string()
    } else {
        format!("the map's node at {}", at_edges.join(", "))
    };
    // At an edge: move that bound, or a finer grid. Inside the range (or a
    // one-node map) the finer grid is the one remedy: name it once.
    let (change, grid) = if at_edges.is_empty() {
        (grid, String::new())
    } else {
        (change.to_string(), format!(", or {grid}"))
    };
    DampingError::Parameter {
        field,
        value,
        reason: format!(
            "the EHL tooth pass{history} of {node} ({:.1} rpm, {:.1} N m, {:.2} degC) failed{place}: {}. \
             The film is thinnest at low speed, hot oil and high torque: {change} \
             (the map's range is {:.1}-{:.1} rpm, {:.1}-{:.1} N m, {:.2}-{:.2} degC){grid}, \
             or use dampingModel 0",
            point.speed / RPM,
            point.torque,
            point.oil_temperature - CELSIUS,
            crate::model::error::report(error),
            range.speed.0 / RPM,
            range.speed.1 / RPM,
            range.torque.0,
            range.torque.1,
            range.oil_temperature.0 - CELSIUS,
            range.oil_temperature.1 - CELSIUS,
        ),
    }
}

/// 0 degC \[K\].
const CELSIUS: f64 = 273.15;

/// One axis of the map: node coordinates in the interpolation variable,
/// the physical values, and the pieces (index ranges) a stencil may not
/// leave.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// Physical node values (rad/s, N m or K), increasing.
    pub nodes: Vec<f64>,
    /// Interpolation coordinate of each node (ln for speed and torque).
    coords: Vec<f64>,
    log: bool,
    /// Piece boundaries as node indices: [0, b1, ..., n-1].
    breaks: Vec<usize>,
}

/// The (up to) four nonzero weights of one axis at one coordinate.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct AxisWeights {
    first: usize,
    count: usize,
    w: [f64; 4],
}

/// Calls `f(node, w)` for every node of the tensor-product stencil `axes`
/// (speed, torque, temperature) with its weight w = w_a w_b w_c, in the
/// order of the nested loops (speed outermost), so sums over it are
/// bit-identical to writing the loops out.
#[inline(always)]
fn for_each_stencil_node(
    axes: &[AxisWeights; 3],
    nj: usize,
    nk: usize,
    mut f: impl FnMut(usize, f64),
) {
    let [a, b, c] = axes;
    for ia in 0..a.count {
        for ib in 0..b.count {
            let wab = a.w[ia] * b.w[ib];
            for ic in 0..c.count {
                f(
                    node_index(a.first + ia, b.first + ib, c.first + ic, nj, nk),
                    wab * c.w[ic],
                );
            }
        }
    }
}

/// Intervals of one axis piece from `a` to `b` > `a` with neighbours at
/// most `spacing` apart (a ratio on a log axis), as a float so that a huge
/// range is counted before anything is allocated (`MapCost`). A piece
/// within `COLLAPSE_TOLERANCE` of a whole number of spacings takes that
/// number: a bound typed or converted with one rounding step more (4000 rpm
/// as 418.8790204786391 rad/s instead of 418.87902047863906, 500-4000 rpm
/// at ratio 2) would otherwise get a whole extra node (5 speeds, 25% more
/// passes) for neighbours 1e-16 closer than the spacing.
fn piece_nodes(a: f64, b: f64, log: bool, spacing: f64) -> f64 {
    let pieces = if log {
        (b / a).ln() / spacing.ln()
    } else {
        (b - a) / spacing
    };
    (pieces * (1.0 - COLLAPSE_TOLERANCE)).ceil().max(1.0)
}

/// Nodes of the axis `Axis::new(lo, hi, log, spacing, kinks)` would build.
fn axis_nodes(lo: f64, hi: f64, log: bool, spacing: f64, kinks: &[f64]) -> f64 {
    let mut stops = vec![lo];
    stops.extend(kinks.iter().copied().filter(|&k| k > lo && k < hi));
    if hi > lo {
        stops.push(hi);
    }
    1.0 + stops
        .windows(2)
        .map(|w| piece_nodes(w[0], w[1], log, spacing))
        .sum::<f64>()
}

impl Axis {
    /// Nodes from `lo` to `hi` with neighbours at most `ratio` apart (log)
    /// or `step` apart (linear), plus the interior `kinks` (linear axes).
    fn new(lo: f64, hi: f64, log: bool, spacing: f64, kinks: &[f64]) -> Axis {
        let mut stops = vec![lo];
        stops.extend(kinks.iter().copied().filter(|&k| k > lo && k < hi));
        if hi > lo {
            stops.push(hi);
        }
        let mut nodes = vec![lo];
        let mut breaks = vec![0];
        for w in stops.windows(2) {
            let (a, b) = (w[0], w[1]);
            let n = piece_nodes(a, b, log, spacing) as usize;
            for k in 1..=n {
                let f = k as f64 / n as f64;
                let x = if k == n {
                    b
                } else if log {
                    a * (b / a).powf(f)
                } else {
                    a + f * (b - a)
                };
                nodes.push(x);
            }
            breaks.push(nodes.len() - 1);
        }
        let coords = nodes
            .iter()
            .map(|&x| if log { x.ln() } else { x })
            .collect();
        Axis {
            nodes,
            coords,
            log,
            breaks,
        }
    }

    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Weights at physical value `x`, clamped into the axis: the Lagrange
    /// weights (up to four nodes), the linear weights of the interval
    /// holding `x` (two nonnegative weights: a positivity-preserving
    /// interpolation), and whether `x` was outside.
    fn weights_both(&self, x: f64) -> (AxisWeights, AxisWeights, bool) {
        let n = self.nodes.len();
        let (lo, hi) = (self.nodes[0], self.nodes[n - 1]);
        let outside = !(x >= lo && x <= hi);
        let mut out = AxisWeights {
            first: 0,
            count: 1,
            w: [1.0, 0.0, 0.0, 0.0],
        };
        if n == 1 {
            return (out, out, outside && x.is_finite() || x.is_nan());
        }
        let xc = if x.is_nan() { lo } else { x.clamp(lo, hi) };
        let t = if self.log { xc.ln() } else { xc };
        // Interval i: coords[i] <= t <= coords[i + 1].
        let i = self.coords[1..n - 1].partition_point(|&c| c <= t);
        // The piece holding interval i.
        let p = self.breaks.partition_point(|&b| b <= i);
        let (p0, p1) = (self.breaks[p - 1], self.breaks[p]);
        let first = i.saturating_sub(1).max(p0);
        let last = (i + 2).min(p1);
        let count = last - first + 1;
        let mut linear = AxisWeights {
            first: i,
            count: 2,
            w: [1.0, 0.0, 0.0, 0.0],
        };
        let span = self.coords[i + 1] - self.coords[i];
        let f = if span > 0.0 {
            ((t - self.coords[i]) / span).clamp(0.0, 1.0)
        } else {
            0.0
        };
        linear.w[0] = 1.0 - f;
        linear.w[1] = f;
        out.first = first;
        out.count = count;
        for a in 0..count {
            let xa = self.coords[first + a];
            let mut w = 1.0;
            for b in 0..count {
                if a != b {
                    let xb = self.coords[first + b];
                    w *= (t - xb) / (xa - xb);
                }
            }
            out.w[a] = w;
        }
        (out, linear, outside)
    }
}

/// Interpolated reals per knot before the pair slots: k, e, e_hat.
const MESH_FIELDS: usize = 3;
/// Interpolated reals per pair slot: load, D_n, F_sn, F_rn, central film,
/// max eta*, asperity load (`PairPoint`; a field added to the table is one
/// more entry here, in `fields_of` and in `set_fields`), with the film of
/// the forward (pinion-driven) contact history.
const SLOT_FIELDS: usize = 7;
/// Interpolated reals per knot: the slots, then per slot the film of the
/// reverse (gear-driven) history (D_n, F_sn, F_rn, central film, max eta*,
/// asperity load; docs/damping.md, "Four quadrants").
const FIELDS: usize = MESH_FIELDS + SLOT_FIELDS * MAX_PAIRS + REVERSE_FIELDS * MAX_PAIRS;

/// Film fields per slot of the reverse contact history (the slot's fields
/// but the load).
const REVERSE_FIELDS: usize = SLOT_FIELDS - 1;

/// Offset of slot j's reverse film in the fields of a knot.
const fn reverse_offset(j: usize) -> usize {
    MESH_FIELDS + SLOT_FIELDS * MAX_PAIRS + REVERSE_FIELDS * j
}

/// The fields of one knot from the forward table's point `p` and the
/// reverse table's point `r` (the same knot, the same quasi-static fields).
fn fields_of(p: &MeshPoint, r: &MeshPoint) -> [f64; FIELDS] {
    let mut f = [0.0; FIELDS];
    f[0] = p.stiffness;
    f[1] = p.ste;
    f[2] = p.loaded_ste;
    for (j, (q, b)) in p.pairs.iter().zip(r.pairs.iter()).enumerate() {
        let o = MESH_FIELDS + SLOT_FIELDS * j;
        f[o] = q.load;
        f[o + 1] = q.damping;
        f[o + 2] = q.sliding_traction;
        f[o + 3] = q.rolling_traction;
        f[o + 4] = q.central_film;
        f[o + 5] = q.max_effective_viscosity;
        f[o + 6] = q.asperity_load;
        let o = reverse_offset(j);
        f[o] = b.damping;
        f[o + 1] = b.sliding_traction;
        f[o + 2] = b.rolling_traction;
        f[o + 3] = b.central_film;
        f[o + 4] = b.max_effective_viscosity;
        f[o + 5] = b.asperity_load;
    }
    f
}

/// The fields of a slot (offsets in its block of `SLOT_FIELDS`) that are
/// one-signed by nature: load, D_n, F_sn (with the sliding sign), central
/// film, max eta*, asperity load (`OperatingMap::multilinear`); F_rn
/// changes sign along the path.
const ONE_SIGNED_FIELDS: [usize; 6] = [0, 1, 2, 4, 5, 6];

/// The fields of a reverse film (offsets in its block of `REVERSE_FIELDS`)
/// that are >= 0 by nature: D_n, central film, max eta*, asperity load.
const REVERSE_ONE_SIGNED_FIELDS: [usize; 4] = [0, 3, 4, 5];

/// sign(x), or 0 where abs(x) <= tolerance.
fn sign_or_zero(x: f64, tolerance: f64) -> f64 {
    if x.abs() <= tolerance {
        0.0
    } else {
        x.signum()
    }
}

/// Writes the interpolated fields into a knot (geometric fields kept; a
/// slot out of contact gets zeros): the film of the reverse contact
/// history if `reverse`, else the forward one.
fn set_fields(point: &mut MeshPoint, acc: &[f64; FIELDS], reverse: bool) {
    point.stiffness = acc[0];
    point.ste = acc[1];
    point.loaded_ste = acc[2];
    for (j, q) in point.pairs.iter_mut().enumerate() {
        let o = MESH_FIELDS + SLOT_FIELDS * j;
        let f = if reverse { reverse_offset(j) } else { o + 1 };
        let inside = q.in_contact;
        let g = |x: f64| if inside { x } else { 0.0 };
        *q = PairPoint {
            load: g(acc[o]),
            damping: g(acc[f]),
            sliding_traction: g(acc[f + 1]),
            rolling_traction: g(acc[f + 2]),
            central_film: g(acc[f + 3]),
            max_effective_viscosity: g(acc[f + 4]),
            asperity_load: g(acc[f + 5]),
            ..*q
        };
    }
}

/// A map operating point (SI): pinion speed \[rad/s\] (the map is looked
/// up at its magnitude; its sign is the direction of rotation the film is
/// for, docs/damping.md "Four quadrants"), pinion torque \[N m\] (its
/// magnitude is used), oil temperature \[K\].
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct OperatingPoint {
    pub speed: f64,
    pub torque: f64,
    pub oil_temperature: f64,
}

/// Which axes a look-up had to clamp to the range (speed, torque, temperature).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Clamped {
    pub speed: bool,
    pub torque: bool,
    pub oil_temperature: bool,
}

impl Clamped {
    pub fn any(&self) -> bool {
        self.speed || self.torque || self.oil_temperature
    }
}

/// Precomputed tensor-product weights of one operating point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lookup {
    axes: [AxisWeights; 3],
    /// The linear weights of each axis (`Axis::weights_both`), for the
    /// fields interpolated positivity-preserving (`OperatingMap::multilinear`).
    linear: [AxisWeights; 3],
    pub clamped: Clamped,
}

/// Work budget of one map \[default-pass equivalents\]: the passes weighted
/// by an upper estimate of the cost of one pass relative to the default
/// grid's, (N/129)^2 ln N / ln 129 for N EHL nodes (a pass takes up to ~N
/// steps of O(N log N) each; measured: the default map with 257 nodes took
/// 3.1 times the 129-node map, the estimate says 4.5; docs/damping.md: a
/// 1025-node pass with uniform steps 4.3 times a 513-node one). 2048 is
/// 14.6 times the default map (140 passes of 129 nodes, 0.8-1.0 s on two
/// idle cores), so an accepted map takes at most about 15 s there: beyond
/// that an initialization would look like a hang to the host.
pub const MAP_WORK_BUDGET: f64 = 2048.0;

/// Memory budget of one map \[bytes\]: 256 MiB, 20 times the default map's
/// 12.8 MB (the node tables, the load tables and their phase grids).
pub const MAP_MEMORY_BUDGET: f64 = 256.0 * 1024.0 * 1024.0;

/// Knots a phase grid gets beyond the mesh samples: the jumps and relief
/// starts of the load table (at most 2 per pair slot and 4 reliefs) plus
/// the graded cluster at the pitch point's phase (in the one pair slot
/// whose pitch point lies inside the period; from 1e-3 of the sample
/// spacing up to it, by `damping::PITCH_GRADING_RATIO`, `OperatingMap::build`).
fn extra_knots() -> f64 {
    let r = damping::PITCH_GRADING_RATIO;
    let per_side = (1.0 / (r - 1.0)).ceil() + (1000.0_f64.ln() / r.ln()).ceil() + 1.0;
    (2 * MAX_PAIRS + 4) as f64 + 1.0 + 2.0 * per_side
}

/// The cost of a map, estimated from its range and options before anything
/// is built (`OperatingMap::build` refuses a map beyond the budgets with a
/// message naming the parameters): nodes per axis, passes, EHL nodes,
/// phase knots, work and memory.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MapCost {
    pub speeds: f64,
    pub torques: f64,
    pub temperatures: f64,
    /// Map nodes (tooth passes of one contact family).
    pub passes: f64,
    /// Contact families (1 for a pair that is its own exchange, whose
    /// gear-driven contact history is the pinion-driven one read backwards;
    /// else 2: the gear-driven passes double the work; docs/damping.md,
    /// "Four quadrants"). An upper estimate from the geometry; `build`
    /// checks again with the count it finds.
    pub families: f64,
    pub ehl_nodes: usize,
    /// Knots of the common phase grid (an upper estimate).
    pub knots: f64,
    /// Work in default-pass equivalents (`MAP_WORK_BUDGET`).
    pub work: f64,
    /// Heap memory of the tables \[bytes\] (`MAP_MEMORY_BUDGET`).
    pub bytes: f64,
}

impl MapCost {
    /// The cost of the map of `params` over `range` with `options` (checks
    /// the range and the node spacings first).
    pub fn estimate(
        params: &ModelParameters,
        range: &MapRange,
        options: &MapOptions,
    ) -> Result<MapCost, DampingError> {
        range.check()?;
        for (field, value, ok) in [
            ("speedRatio", options.speed_ratio, options.speed_ratio > 1.0),
            (
                "torqueRatio",
                options.torque_ratio,
                options.torque_ratio > 1.0,
            ),
            (
                "temperatureStep",
                options.temperature_step,
                options.temperature_step > 0.0,
            ),
        ] {
            if !(ok && value.is_finite()) {
                return Err(DampingError::Parameter {
                    field,
                    value,
                    reason: "map node spacing out of range".into(),
                });
            }
        }
        let kinks = lubricant_kinks(params);
        let speeds = axis_nodes(range.speed.0, range.speed.1, true, options.speed_ratio, &[]);
        let torques = axis_nodes(
            range.torque.0,
            range.torque.1,
            true,
            options.torque_ratio,
            &[],
        );
        let temperatures = if kinks.is_empty() {
            1.0
        } else {
            axis_nodes(
                range.oil_temperature.0,
                range.oil_temperature.1,
                false,
                options.temperature_step,
                &kinks,
            )
        };
        let passes = speeds * torques * temperatures;
        // A pair whose exchange is itself geometrically may need one family;
        // any other (or a geometry `build` will refuse) is counted with two.
        let families = match GearPair::new(params) {
            Ok(gear) if gear.swapped() == gear => 1.0,
            _ => 2.0,
        };
        let n = options.pass.ehl.nodes.max(2) as f64;
        let n0 = crate::model::params::DEFAULT_PASS_NODES as f64;
        let per_pass = (n / n0).powi(2) * n.ln() / n0.ln();
        let knots = params.mesh_samples as f64 + extra_knots();
        let row = std::mem::size_of::<[f64; FIELDS]>() as f64;
        let point = std::mem::size_of::<MeshPoint>() as f64;
        Ok(MapCost {
            speeds,
            torques,
            temperatures,
            passes,
            families,
            ehl_nodes: options.pass.ehl.nodes,
            knots,
            work: passes * families * per_pass,
            // The node tables, and per torque node its load table and its
            // phase grid (`build`).
            bytes: passes * knots * row + 2.0 * torques * knots * point,
        })
    }

    /// Refuses a cost beyond `MAP_WORK_BUDGET` or `MAP_MEMORY_BUDGET`,
    /// naming the parameters that set it and their values.
    pub fn check(&self, params: &ModelParameters, range: &MapRange) -> Result<(), DampingError> {
        let work = self.work > MAP_WORK_BUDGET;
        let memory = self.bytes > MAP_MEMORY_BUDGET;
        if !(work || memory) {
            return Ok(());
        }
        let what = match (work, memory) {
            (true, true) => format!(
                "work {:.3e} default passes (budget {MAP_WORK_BUDGET}) and memory {:.3e} bytes (budget {MAP_MEMORY_BUDGET:.3e})",
                self.work, self.bytes
            ),
            (true, false) => format!(
                "work {:.3e} default passes (budget {MAP_WORK_BUDGET}; the default map needs 140)",
                self.work
            ),
            _ => format!(
                "memory {:.3e} bytes (budget {MAP_MEMORY_BUDGET:.3e}; the default map needs 1.3e7)",
                self.bytes
            ),
        };
        Err(DampingError::Budget {
            message: format!(
                "the EHL operating map is too large: speedMin..speedMax = {}..{} rad/s ({} nodes) x \
                 torqueMin..torqueMax = {}..{} N m ({} nodes) x oilTemperatureMin..oilTemperatureMax = \
                 {}..{} K ({} nodes) = {} map nodes x {} contact families = {} tooth passes of ehlNodes = {} nodes on meshSamples = {} \
                 (about {} phase knots) need {what}; narrow the ranges (the start values nominalSpeed, \
                 T1 and oilTemperature are always included) or lower ehlNodes or meshSamples",
                number(range.speed.0),
                number(range.speed.1),
                self.speeds,
                number(range.torque.0),
                number(range.torque.1),
                self.torques,
                number(range.oil_temperature.0),
                number(range.oil_temperature.1),
                self.temperatures,
                number(self.passes),
                self.families,
                number(self.passes * self.families),
                self.ehl_nodes,
                params.mesh_samples,
                number(self.knots),
            ),
        })
    }
}

/// The operating map: the common phase grid, the geometric fields of every
/// knot, and the interpolated fields (pre-transformed) at every node.
#[derive(Clone, Debug, PartialEq)]
pub struct OperatingMap {
    pub range: MapRange,
    pub speed: Axis,
    pub torque: Axis,
    pub temperature: Axis,
    period: f64,
    /// The knot phases and the geometric part of each knot (contact flags,
    /// positions, radii; the other fields are overwritten by `table_at`).
    template: MeshTable,
    template_points: Vec<MeshPoint>,
    /// Per (knot, field): interpolate ln abs(v) (with this sign) or v.
    log_sign: Vec<[f64; FIELDS]>,
    /// Per knot: the fields of the slots that are one-signed by nature
    /// (load, D_n, central film, max eta*, asperity load >= 0; F_sn with the sign of the
    /// sliding speed u2 - u1 there) but not strictly so at every node (a
    /// pair that relief unloads at low torque): interpolated multilinearly
    /// (nonnegative weights, so never beyond the nodes' values) instead of
    /// by Lagrange, which overshot below zero (D_n -0.94 N s/m, loads
    /// -53 N with 20 um pinion tip relief). `None` for a knot without such
    /// a field.
    multilinear: Vec<Option<[bool; FIELDS]>>,
    /// Per knot and slot: the sign of the sliding speed u2 - u1 at forward
    /// rotation (F_sn = sum dx eta* (u2 - u1)/h has it), 0 at pure rolling.
    sliding_sign: Vec<[f64; MAX_PAIRS]>,
    /// values[node][knot]: the fields, ln abs(v) where `log_sign` != 0.
    values: Vec<Vec<[f64; FIELDS]>>,
    /// Tooth passes run and their wall-clock-independent cost figures.
    pub passes: usize,
    pub steps: usize,
    /// The convergence record of every pass, forward passes in node order,
    /// then the gear-driven ones (`node_point`).
    pub reports: Vec<damping::PassReport>,
}

/// Node index of (speed i, torque j, temperature k).
fn node_index(i: usize, j: usize, k: usize, nj: usize, nk: usize) -> usize {
    (i * nj + j) * nk + k
}

/// Temperatures of the lubricant data where its properties have a kink
/// (none when the four temperature-dependent constants are all overridden).
fn lubricant_kinks(params: &ModelParameters) -> Vec<f64> {
    let o = &params.lubricant_overrides;
    if o.eta0.is_some() && o.rho0.is_some() && o.alpha1.is_some() && o.alpha2.is_some() {
        Vec::new()
    } else {
        ATF_TABLE.iter().map(|r| r.temperature).collect()
    }
}

impl OperatingMap {
    /// Builds the map of `params` (geometry, lubricant, numerics) over
    /// `range` (docs/damping.md, "Operating map"). Errors name the node's
    /// operating point.
    pub fn build(
        params: &ModelParameters,
        range: &MapRange,
        options: &MapOptions,
    ) -> Result<OperatingMap, DampingError> {
        range.check()?;
        let range = &range.collapsed();
        let cost = MapCost::estimate(params, range, options)?;
        cost.check(params, range)?;
        let temperature_independent = lubricant_kinks(params).is_empty();
        let speed = Axis::new(range.speed.0, range.speed.1, true, options.speed_ratio, &[]);
        let torque = Axis::new(
            range.torque.0,
            range.torque.1,
            true,
            options.torque_ratio,
            &[],
        );
        let temperature = if temperature_independent {
            Axis::new(
                range.oil_temperature.0,
                range.oil_temperature.0,
                false,
                1.0,
                &[],
            )
        } else {
            Axis::new(
                range.oil_temperature.0,
                range.oil_temperature.1,
                false,
                options.temperature_step,
                &lubricant_kinks(params),
            )
        };
        let gear_err = |e: crate::gear::GeometryError| DampingError::Parameter {
            field: e.field,
            value: e.value,
            reason: e.reason,
        };
        let gear = GearPair::new(params).map_err(gear_err)?;
        let threads = match options.threads {
            0 => std::thread::available_parallelism().map_or(1, |n| n.get()),
            n => n,
        };
        // Load tables per torque node (k, e, e_hat and loads follow the
        // torque) from one compliance table, which does not depend on it.
        let compliance = load_distribution::compliance_table(&gear, params);
        let load_tables: Vec<MeshTable> = parallel_map(torque.len(), threads, |j| {
            load_distribution::build_mesh_table_with(
                &gear,
                params,
                torque.nodes[j],
                params.mesh_samples,
                compliance.clone(),
            )
            .map_err(gear_err)
        })?;
        let phases0: Vec<f64> = load_tables[0].knots().map(|(x, _)| x).collect();
        for t in &load_tables[1..] {
            let ph: Vec<f64> = t.knots().map(|(x, _)| x).collect();
            if ph != phases0 {
                return Err(DampingError::Parameter {
                    field: "T1",
                    value: range.torque.1,
                    reason: "the load tables of the map torques have different knots".into(),
                });
            }
        }
        let lubricants: Vec<Lubricant> = temperature
            .nodes
            .iter()
            .map(|&th| {
                let p = ModelParameters {
                    oil_temperature: th,
                    ..params.clone()
                };
                Lubricant::from_params(&p).map_err(|e| {
                    let (lo, hi) = range.oil_temperature;
                    let (field, value) = if th <= lo {
                        ("oilTemperatureMin", lo)
                    } else {
                        ("oilTemperatureMax", hi)
                    };
                    DampingError::Parameter {
                        field,
                        value,
                        reason: format!(
                            "the map's oil temperatures {:.2}-{:.2} degC reach beyond the \
                             lubricant data at {:.2} degC ({e}); set oilTemperatureMin and \
                             oilTemperatureMax inside the data (0 = derived within it)",
                            lo - CELSIUS,
                            hi - CELSIUS,
                            th - CELSIUS
                        ),
                    }
                })
            })
            .collect::<Result<_, _>>()?;
        // The asperity contact is the parameters' (`PassOptions::asperity`).
        let pass_options = PassOptions {
            asperity: AsperityContact::from_params(&params.surface),
            ..options.pass
        };
        let (ni, nj, nk) = (speed.len(), torque.len(), temperature.len());
        let count = ni * nj * nk;
        // The drive flanks' loads in the exchanged pair's frame, per torque
        // node: the input of the gear-driven pass (docs/damping.md, "Four
        // quadrants"). A pair that is its own exchange needs no such pass.
        let reversed: Vec<MeshTable> = parallel_map(nj, threads, |j| {
            load_distribution::build_reversed_mesh_table_with(
                &gear,
                params,
                torque.nodes[j],
                params.mesh_samples,
                compliance.clone(),
            )
            .map_err(gear_err)
        })?;
        let own_exchange =
            (0..nj).all(|j| damping::is_own_exchange(&gear, &load_tables[j], &reversed[j]));
        let families = if own_exchange { 1 } else { 2 };
        if families as f64 > cost.families {
            let per_family = cost.work / cost.families;
            MapCost {
                families: families as f64,
                work: per_family * families as f64,
                ..cost
            }
            .check(params, range)?;
        }
        // The passes, in parallel, each stored at its index: the
        // pinion-driven pass of every node, then (unless the pair is its own
        // exchange) the gear-driven one.
        let passes = parallel_map(families * count, threads, |idx| {
            let node = idx % count;
            let (i, rest) = (node / (nj * nk), node % (nj * nk));
            let (j, k) = (rest / nk, rest % nk);
            let load = gear.normal_load(torque.nodes[j]);
            let (pass, history) = if idx < count {
                let pass = damping::tooth_pass(
                    &gear,
                    &load_tables[j],
                    &lubricants[k],
                    speed.nodes[i],
                    load,
                    &pass_options,
                    &[],
                );
                (pass, "")
            } else {
                let pass = damping::reversed_tooth_pass(
                    &gear,
                    &reversed[j],
                    &lubricants[k],
                    speed.nodes[i],
                    load,
                    &pass_options,
                );
                (
                    pass,
                    " of the gear-driven contact (coast, reverse rotation)",
                )
            };
            pass.map_err(|e| {
                let point = OperatingPoint {
                    speed: speed.nodes[i],
                    torque: torque.nodes[j],
                    oil_temperature: temperature.nodes[k],
                };
                let at = NodeIndex {
                    index: (i, j, k),
                    counts: (ni, nj, nk),
                };
                node_failure(
                    &gear,
                    range,
                    &point,
                    at,
                    options.pass.ehl.nodes,
                    history,
                    &e,
                )
            })
        })?;
        // Common phase grid: load-table knots plus the pitch cluster.
        let pb = gear.base_pitch;
        let base_spacing = pb / params.mesh_samples as f64;
        let h_min = passes
            .iter()
            .flat_map(|p| p.knots().windows(2).map(|w| w[1].0 - w[0].0))
            .filter(|&d| d > 0.0)
            .fold(base_spacing, f64::min)
            .max(1e-3 * base_spacing);
        // A knot at c_B, where the back flanks' table starts (`gear::flanks`
        // F1, `dynamics::flanks::Mirror`).
        let mut extra = vec![gear.back_flank_phase()];
        for j in 0..MAX_PAIRS {
            let phi = gear.pitch_point - gear.sap - j as f64 * pb;
            if phi > 0.0 && phi < pb {
                extra.push(phi);
                let mut d = 0.0;
                loop {
                    let h = h_min.max((damping::PITCH_GRADING_RATIO - 1.0) * d);
                    if h >= base_spacing {
                        break;
                    }
                    d += h;
                    extra.push(phi - d);
                    extra.push(phi + d);
                }
            }
        }
        // The common phase grid on each torque node's load table (once per
        // torque; every node of that torque fills a copy).
        let grids: Vec<MeshTable> = parallel_map(nj, threads, |j| {
            damping::insert_knots(&load_tables[j], extra.clone()).map_err(|e| {
                DampingError::Internal(format!("the common phase grid of the map: {e}"))
            })
        })?;
        let template = grids[0].clone();
        let knots = template.knots().count();
        let t1t2 = gear.line_of_action_length;
        let mut raw: Vec<Vec<[f64; FIELDS]>> = parallel_map(count, threads, |idx| {
            let grid = &grids[(idx % (nj * nk)) / nk];
            let mut table = grid.clone();
            damping::fill_from_pass(&mut table, &gear, &passes[idx]);
            // The reverse film: the gear-driven pass on the pair's own line.
            let mut reverse = grid.clone();
            let gear_driven = &passes[if own_exchange { idx } else { count + idx }];
            damping::fill_from_pass(&mut reverse, &gear, &gear_driven.mirrored(t1t2));
            Ok(table
                .knots()
                .zip(reverse.knots())
                .map(|((_, p), (_, r))| fields_of(p, r))
                .collect())
        })?;
        // Log or linear per (knot, field): log if one strict sign at every node.
        let mut log_sign = vec![[0.0; FIELDS]; knots];
        for (kn, ls) in log_sign.iter_mut().enumerate() {
            for (f, l) in ls.iter_mut().enumerate() {
                let pos = raw.iter().all(|v| v[kn][f] > 0.0 && v[kn][f].is_finite());
                let neg = raw.iter().all(|v| v[kn][f] < 0.0 && v[kn][f].is_finite());
                *l = if pos {
                    1.0
                } else if neg {
                    -1.0
                } else {
                    0.0
                };
            }
        }
        // Sliding direction per knot and slot: u2 - u1 = w1 (R2 z1/z2 - R1).
        let ratio = f64::from(params.z1) / f64::from(params.z2);
        let sliding_sign: Vec<[f64; MAX_PAIRS]> = template
            .knots()
            .map(|(_, p)| {
                p.pairs
                    .map(|q| sign_or_zero(q.radius2 * ratio - q.radius1, 1e-9 * q.radius1.abs()))
            })
            .collect();
        let multilinear: Vec<Option<[bool; FIELDS]>> = log_sign
            .iter()
            .map(|ls| {
                let mut m = [false; FIELDS];
                for j in 0..MAX_PAIRS {
                    for f in ONE_SIGNED_FIELDS {
                        let f = MESH_FIELDS + SLOT_FIELDS * j + f;
                        m[f] = ls[f] == 0.0;
                    }
                    for f in REVERSE_ONE_SIGNED_FIELDS {
                        let f = reverse_offset(j) + f;
                        m[f] = ls[f] == 0.0;
                    }
                }
                m.iter().any(|&x| x).then_some(m)
            })
            .collect();
        for v in raw.iter_mut() {
            for (row, ls) in v.iter_mut().zip(&log_sign) {
                for (x, &l) in row.iter_mut().zip(ls) {
                    if l != 0.0 {
                        *x = x.abs().ln();
                    }
                }
            }
        }
        Ok(OperatingMap {
            range: *range,
            steps: passes.iter().map(|p| p.steps).sum(),
            passes: passes.len(),
            reports: passes.iter().map(damping::ToothPass::report).collect(),
            speed,
            torque,
            temperature,
            period: pb,
            template_points: template.knots().map(|(_, p)| *p).collect(),
            template,
            log_sign,
            multilinear,
            sliding_sign,
            values: raw,
        })
    }

    /// Number of map nodes (tooth passes).
    pub fn node_count(&self) -> usize {
        self.values.len()
    }

    /// The operating point of the pass `reports[index]`: the nodes' forward
    /// (pinion-driven) passes, then, unless the pair is its own exchange,
    /// their gear-driven ones in the same order.
    pub fn node_point(&self, index: usize) -> OperatingPoint {
        let (nj, nk) = (self.torque.len(), self.temperature.len());
        let index = index % self.node_count();
        let (i, rest) = (index / (nj * nk), index % (nj * nk));
        OperatingPoint {
            speed: self.speed.nodes[i],
            torque: self.torque.nodes[rest / nk],
            oil_temperature: self.temperature.nodes[rest % nk],
        }
    }

    /// Knots of the common phase grid.
    pub fn knot_count(&self) -> usize {
        self.log_sign.len()
    }

    /// Heap memory of the map's tables \[bytes\] (values, flags, template).
    pub fn memory_bytes(&self) -> usize {
        let row = std::mem::size_of::<[f64; FIELDS]>();
        self.values.len() * self.knot_count() * row
            + self.knot_count() * row
            + self.knot_count() * (std::mem::size_of::<MeshPoint>() + 8)
    }

    /// The interpolation weights at `op` (its speed and torque by
    /// magnitude; clamped to the range).
    pub fn lookup(&self, op: &OperatingPoint) -> Lookup {
        let (ws, ls, cs) = self.speed.weights_both(op.speed.abs());
        let (wt, lt, ct) = self.torque.weights_both(op.torque.abs());
        let (wo, lo, co) = self.temperature.weights_both(op.oil_temperature);
        Lookup {
            axes: [ws, wt, wo],
            linear: [ls, lt, lo],
            clamped: Clamped {
                speed: cs,
                torque: ct,
                oil_temperature: co,
            },
        }
    }

    /// The map's phase grid with the geometric fields (a table of the right
    /// shape for `fill_at`).
    pub fn template(&self) -> &MeshTable {
        &self.template
    }

    /// Writes the interpolated fields at `lookup` into `table` (the forward
    /// film) and `reverse` (the reverse film, if given), which must be
    /// `template()` or tables filled by this method (same knots).
    /// No allocation.
    pub fn fill_at(&self, lookup: &Lookup, table: &mut MeshTable, reverse: Option<&mut MeshTable>) {
        match reverse {
            Some(reverse) => {
                for (kn, (point, back)) in table
                    .points_mut()
                    .iter_mut()
                    .zip(reverse.points_mut().iter_mut())
                    .enumerate()
                {
                    let acc = self.knot_fields(lookup, kn, true);
                    set_fields(point, &acc, false);
                    set_fields(back, &acc, true);
                }
            }
            None => {
                for (kn, point) in table.points_mut().iter_mut().enumerate() {
                    set_fields(point, &self.knot_fields(lookup, kn, false), false);
                }
            }
        }
    }

    /// The interpolated fields of knot `kn` at `lookup` (transformed back).
    /// Only k, e, e_hat and the slots in contact at the knot are computed
    /// (with the reverse film if `with_reverse`): `set_fields` writes zeros
    /// for the others, so skipping them changes no result (each computed
    /// field is the same sum in the same order).
    fn knot_fields(&self, lookup: &Lookup, kn: usize, with_reverse: bool) -> [f64; FIELDS] {
        // The field ranges of the slots in contact (blocks after k, e, e_hat).
        let mut ranges = [(0usize, 0usize); 2 * MAX_PAIRS];
        let mut n = 0;
        for (j, q) in self.template_points[kn].pairs.iter().enumerate() {
            if q.in_contact {
                let o = MESH_FIELDS + SLOT_FIELDS * j;
                ranges[n] = (o, o + SLOT_FIELDS);
                n += 1;
                if with_reverse {
                    ranges[n] = (reverse_offset(j), reverse_offset(j) + REVERSE_FIELDS);
                    n += 1;
                }
            }
        }
        let ranges = &ranges[..n];
        let nj = self.torque.len();
        let nk = self.temperature.len();
        let mut acc = [0.0; FIELDS];
        for_each_stencil_node(&lookup.axes, nj, nk, |node, w| {
            let v = &self.values[node][kn];
            for f in 0..MESH_FIELDS {
                acc[f] += w * v[f];
            }
            for &(lo, hi) in ranges {
                for f in lo..hi {
                    acc[f] += w * v[f];
                }
            }
        });
        if let Some(m) = &self.multilinear[kn] {
            for &(lo, hi) in ranges {
                for f in (lo..hi).filter(|&f| m[f]) {
                    acc[f] = 0.0;
                }
            }
            for_each_stencil_node(&lookup.linear, nj, nk, |node, w| {
                let v = &self.values[node][kn];
                for &(lo, hi) in ranges {
                    for f in (lo..hi).filter(|&f| m[f]) {
                        acc[f] += w * v[f];
                    }
                }
            });
        }
        let ls = &self.log_sign[kn];
        let mut back = |f: usize| {
            if ls[f] != 0.0 {
                acc[f] = ls[f] * acc[f].exp();
            }
        };
        for f in 0..MESH_FIELDS {
            back(f);
        }
        for &(lo, hi) in ranges {
            for f in lo..hi {
                back(f);
            }
        }
        for &(o, _) in ranges.iter().filter(|(lo, _)| *lo < reverse_offset(0)) {
            // A pair without load has no film forces; the one-signed
            // fields keep their sign (the multilinear form already does;
            // this also covers round-off). The reverse film likewise, but
            // for F_sn, whose sign is the reverse history's.
            let j = (o - MESH_FIELDS) / SLOT_FIELDS;
            let sliding = self.sliding_sign[kn][j];
            let loaded = acc[o] > 0.0;
            if with_reverse {
                let r = reverse_offset(j);
                if !loaded {
                    acc[r..r + REVERSE_FIELDS].iter_mut().for_each(|x| *x = 0.0);
                }
                for f in REVERSE_ONE_SIGNED_FIELDS {
                    acc[r + f] = acc[r + f].max(0.0);
                }
            }
            if !loaded {
                acc[o..o + 4].iter_mut().for_each(|x| *x = 0.0);
                acc[o + 6] = 0.0;
            }
            acc[o + 1] = acc[o + 1].max(0.0);
            acc[o + 2] = sliding * (sliding * acc[o + 2]).max(0.0);
            acc[o + 4] = acc[o + 4].max(0.0);
            acc[o + 5] = acc[o + 5].max(0.0);
            acc[o + 6] = acc[o + 6].max(0.0);
        }
        acc
    }

    /// The mesh state at `phase` (wrapped into the period) at `lookup`,
    /// without building a table: the two knots around the phase
    /// interpolated in the operating point, then linearly in phase, the
    /// same arithmetic as `table_at(op).0.eval(phase)` (bit-identical).
    /// No allocation; ~ (stencil nodes) x 2 x 21 multiply-adds.
    pub fn eval_point(&self, lookup: &Lookup, phase: f64) -> MeshPoint {
        let s = self.template.wrap(phase);
        // The table's own interval search and weight (1/width precomputed
        // as in `PeriodicTable`), so the result is `table.eval(phase)`'s.
        let k = self.template.interval(s);
        self.eval_pair(lookup, k, k + 1, self.template.weight(k, s), false)
    }

    /// The blend (1 - f) knot(ka) + f knot(kb) of two of the template's
    /// knots interpolated at `lookup`, with the reverse film if `reverse`
    /// (the dynamics' look-up at the dynamic load, on either flank: the back
    /// flanks' neighbouring knots are drive knots read backwards). No
    /// allocation.
    pub fn eval_pair(
        &self,
        lookup: &Lookup,
        ka: usize,
        kb: usize,
        f: f64,
        reverse: bool,
    ) -> MeshPoint {
        let mut a = self.template_points[ka];
        let mut b = self.template_points[kb];
        set_fields(&mut a, &self.knot_fields(lookup, ka, reverse), reverse);
        set_fields(&mut b, &self.knot_fields(lookup, kb, reverse), reverse);
        MeshPoint::lerp(&a, &b, f)
    }

    /// The interpolated tables at `op` (allocates; for studies and tests):
    /// the forward and the reverse film (`MeshModel::table`,
    /// `MeshModel::reverse_table`), and which axes were clamped.
    pub fn tables_at(&self, op: &OperatingPoint) -> (MeshTable, MeshTable, Clamped) {
        let lookup = self.lookup(op);
        let mut t = self.template.clone();
        let mut r = self.template.clone();
        self.fill_at(&lookup, &mut t, Some(&mut r));
        (t, r, lookup.clamped)
    }

    /// The interpolated mesh-cycle table at `op` (allocates; for studies
    /// and tests) and which axes were clamped.
    pub fn table_at(&self, op: &OperatingPoint) -> (MeshTable, Clamped) {
        let lookup = self.lookup(op);
        let mut t = self.template.clone();
        self.fill_at(&lookup, &mut t, None);
        (t, lookup.clamped)
    }

    /// Base pitch = table period \[m\].
    pub fn period(&self) -> f64 {
        self.period
    }
}

/// Relative change of the pinion speed or torque (in ln) that makes
/// `MapTracker::update` re-interpolate the table. D_n ~ w1^-0.3 .. w1^-1
/// and ~ T1^0.5 (docs/damping.md), so the table lags the exact map by
/// < 0.5% of D_n; a 500 -> 4000 rpm run-up re-interpolates ~420 times.
pub const TRACK_LOG_TOLERANCE: f64 = 5.0e-3;

/// Oil-temperature change \[K\] that makes `MapTracker::update` re-interpolate
/// (D_n changes by ~ -5% per K at the pitch point at 25 degC, less elsewhere).
pub const TRACK_TEMPERATURE_TOLERANCE: f64 = 0.05;

/// What one `MapTracker::update` did.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TrackUpdate {
    /// The clamped point moved by more than the tolerances: the look-up to
    /// re-interpolate the caller's table at (`OperatingMap::fill_at`).
    pub refresh: Option<Lookup>,
    /// The operating point has just left the range on some axis (an
    /// excursion starts): the message names the axis, the value and the
    /// range. `None` while the excursion lasts and inside the range.
    pub excursion: Option<String>,
}

/// The run-time look-up: which operating point the caller's table was
/// last interpolated at, and which axes are outside the range. It holds no
/// table (the caller's table is re-filled in place, `OperatingMap::fill_at`,
/// allocation-free), so it is two points of state, cheap to copy into an
/// FMU state. Outside the range the nearest edge is used; an excursion
/// (any axis leaving the range) is reported once, when it starts. Near
/// standstill (below speedMin, including 0 and negative speeds) the table
/// of speedMin is held: the full-film EHL model of the map does not hold
/// there, and the damping of the slowest mapped film is the stated choice
/// (docs/damping.md; the dynamics scale the tractions down to 0 at
/// standstill, `dynamics` module docs).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MapTracker {
    /// The clamped operating point the table is for.
    at: OperatingPoint,
    /// The axes of an excursion already reported (and not yet ended).
    clamped: Clamped,
}

impl MapTracker {
    /// A tracker for a table interpolated at `op`, and the look-up to fill
    /// that table with. An excursion at `op` itself is reported by the
    /// first `update` (the tracker starts "inside").
    pub fn new(map: &OperatingMap, op: &OperatingPoint) -> (MapTracker, Lookup) {
        let lookup = map.lookup(op);
        let tracker = MapTracker {
            at: map.clamp(op),
            clamped: Clamped::default(),
        };
        (tracker, lookup)
    }

    /// Is the tracked table for reverse rotation (negative speed)?
    pub fn reverse(&self) -> bool {
        self.at.speed < 0.0
    }

    /// The clamped operating point of the current table.
    pub fn operating_point(&self) -> OperatingPoint {
        self.at
    }

    /// Moves to `op`: asks for a re-interpolation when the clamped point
    /// moved by more than `TRACK_LOG_TOLERANCE` (speed, torque) or
    /// `TRACK_TEMPERATURE_TOLERANCE`, and reports the start of an excursion.
    pub fn update(&mut self, map: &OperatingMap, op: &OperatingPoint) -> TrackUpdate {
        let lookup = map.lookup(op);
        let c = lookup.clamped;
        let mut out = TrackUpdate::default();
        // Hysteresis: an excursion starts when an axis is beyond its edge by
        // more than the tracking tolerance, and ends when it is back inside
        // the range, so a point that dithers at an edge is reported once.
        let beyond = map.beyond(op);
        let r = &mut self.clamped;
        // The axes whose excursion starts now (an axis already reported is
        // not named again).
        let started = Clamped {
            speed: beyond.speed && !r.speed,
            torque: beyond.torque && !r.torque,
            oil_temperature: beyond.oil_temperature && !r.oil_temperature,
        };
        if started.any() {
            out.excursion = Some(map.excursion_message(op, &started));
        }
        r.speed = (r.speed || beyond.speed) && c.speed;
        r.torque = (r.torque || beyond.torque) && c.torque;
        r.oil_temperature = (r.oil_temperature || beyond.oil_temperature) && c.oil_temperature;
        let mut to = map.clamp(op);
        // The direction of rotation, with a hysteresis band of the tracking
        // tolerance at the lowest mapped speed: below it (standstill, a
        // speed dithering about zero) the table keeps its direction.
        let band = TRACK_LOG_TOLERANCE * map.speed.nodes[0];
        let reverse = if op.speed < -band {
            true
        } else if op.speed > band {
            false
        } else {
            self.reverse()
        };
        to.speed = if reverse {
            -to.speed.abs()
        } else {
            to.speed.abs()
        };
        let moved = (to.speed / self.at.speed).ln().abs() > TRACK_LOG_TOLERANCE
            || reverse != self.reverse()
            || (to.torque / self.at.torque).ln().abs() > TRACK_LOG_TOLERANCE
            || (to.oil_temperature - self.at.oil_temperature).abs() > TRACK_TEMPERATURE_TOLERANCE;
        if moved {
            self.at = to;
            out.refresh = Some(lookup);
        }
        out
    }
}

impl OperatingMap {
    /// `op` clamped into the range (abs(speed) with the sign of the speed,
    /// abs(torque); NaN to the lower edge).
    pub fn clamp(&self, op: &OperatingPoint) -> OperatingPoint {
        let cl = |x: f64, axis: &Axis| {
            let (lo, hi) = (axis.nodes[0], axis.nodes[axis.len() - 1]);
            if x.is_nan() { lo } else { x.clamp(lo, hi) }
        };
        let speed = cl(op.speed.abs(), &self.speed);
        OperatingPoint {
            speed: if op.speed < 0.0 { -speed } else { speed },
            torque: cl(op.torque.abs(), &self.torque),
            oil_temperature: cl(op.oil_temperature, &self.temperature),
        }
    }

    /// The axes on which `op` is beyond the range by more than the tracking
    /// tolerances (`TRACK_LOG_TOLERANCE` in ln of speed and torque,
    /// `TRACK_TEMPERATURE_TOLERANCE`); NaN counts as beyond.
    pub fn beyond(&self, op: &OperatingPoint) -> Clamped {
        let out_log = |x: f64, (lo, hi): (f64, f64)| {
            !(x >= lo * (-TRACK_LOG_TOLERANCE).exp() && x <= hi * TRACK_LOG_TOLERANCE.exp())
        };
        let (tlo, thi) = self.range.oil_temperature;
        let t = op.oil_temperature;
        Clamped {
            speed: out_log(op.speed.abs(), self.range.speed),
            torque: out_log(op.torque.abs(), self.range.torque),
            oil_temperature: !(t >= tlo - TRACK_TEMPERATURE_TOLERANCE
                && t <= thi + TRACK_TEMPERATURE_TOLERANCE),
        }
    }

    /// The log line of an excursion: which axes are outside, their values
    /// and the ranges, and that the nearest edge is used.
    pub fn excursion_message(&self, op: &OperatingPoint, c: &Clamped) -> String {
        let mut parts = Vec::new();
        let r = &self.range;
        if c.speed {
            parts.push(format!(
                "pinion speed {:.4} rad/s ({:.1} rpm; magnitude) outside speedMin..speedMax = {:.4}..{:.4} rad/s",
                op.speed,
                op.speed / RPM,
                r.speed.0,
                r.speed.1
            ));
        }
        if c.torque {
            parts.push(format!(
                "pinion torque {:.3} N m (magnitude) outside torqueMin..torqueMax = {:.3}..{:.3} N m",
                op.torque.abs(),
                r.torque.0,
                r.torque.1
            ));
        }
        if c.oil_temperature {
            parts.push(format!(
                "oil temperature {:.3} K outside oilTemperatureMin..oilTemperatureMax = {:.3}..{:.3} K",
                op.oil_temperature, r.oil_temperature.0, r.oil_temperature.1
            ));
        }
        format!(
            "operating map: {}; the EHL damping uses the nearest edge of the map (logged once per excursion)",
            parts.join(", ")
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ehl::EhlError;

    /// An axis one rounding step wider than a whole number of spacings has
    /// the nodes of the exact one (500-4000 rpm at ratio 2: 4 speeds, also
    /// with 4000 rpm typed as 418.8790204786391 rad/s); a range clearly
    /// wider gets the extra node. Oracle: the node counts by hand.
    #[test]
    fn an_axis_a_rounding_step_wide_of_its_spacing_keeps_its_nodes() {
        let lo = 500.0 * RPM;
        for hi in [
            4000.0 * RPM,
            418.879_020_478_639_1,
            4000.0 * RPM * (1.0 + 1e-12),
        ] {
            assert!(hi >= 4000.0 * RPM);
            assert_eq!(Axis::new(lo, hi, true, 2.0, &[]).len(), 4, "{hi}");
            assert_eq!(axis_nodes(lo, hi, true, 2.0, &[]), 4.0, "{hi}");
        }
        assert_eq!(Axis::new(lo, 4001.0 * RPM, true, 2.0, &[]).len(), 5);
        assert_eq!(Axis::new(298.15, 348.15 + 1e-13, false, 12.5, &[]).len(), 5);
        assert_eq!(Axis::new(298.15, 348.2, false, 12.5, &[]).len(), 6);
    }

    /// A failed node is named by the map parameter at whose thin-film edge
    /// it sits (speedMin before oilTemperatureMax before torqueMax), with
    /// the node's operating point, the place on the path, the cause and
    /// what to change; a node inside the range names ehlNodes. Oracle: the
    /// rule of `node_failure`.
    #[test]
    fn a_failing_map_starts_no_node_after_its_first_failure() {
        // Every node from index 3 on fails (as the thin-film corner's passes
        // do): each worker runs at most one failing node, since it records
        // its failure before it takes its next index, and no index above a
        // recorded failure is started. Oracle: 3 good nodes + one failing
        // node per worker at most; the first failure (by index) is returned.
        for threads in [1, 2, 4] {
            let calls = AtomicUsize::new(0);
            let r = parallel_map(1000, threads, |idx| {
                calls.fetch_add(1, Ordering::Relaxed);
                if idx >= 3 {
                    Err(DampingError::Internal(format!("node {idx}")))
                } else {
                    Ok(idx)
                }
            });
            assert_eq!(r, Err(DampingError::Internal("node 3".into())));
            let n = calls.into_inner();
            assert!(n <= 3 + threads, "{n} nodes started on {threads} threads");
        }
    }

    #[test]
    fn a_failed_node_names_the_map_parameter_to_change() {
        let params = ModelParameters::default();
        let gear = GearPair::new(&params).unwrap();
        let range = MapRange::default();
        let point = OperatingPoint {
            speed: range.speed.0,
            torque: range.torque.1,
            oil_temperature: range.oil_temperature.1,
        };
        let cause = DampingError::Ehl {
            position: gear.lpstc + 0.4e-3,
            source: Box::new(EhlError::NotConverged {
                iterations: 200,
                residual: 1.5,
                load_error: 1e-6,
            }),
            nodes: 129,
        };
        let corner = NodeIndex {
            index: (0, 6, 4),
            counts: (4, 7, 5),
        };
        let e = node_failure(&gear, &range, &point, corner, 129, "", &cause);
        let DampingError::Parameter {
            field,
            value,
            reason,
        } = &e
        else {
            panic!("{e:?}")
        };
        assert_eq!((*field, *value), ("speedMin", range.speed.0));
        for part in [
            "speedMin, oilTemperatureMax, torqueMax",
            "500.0 rpm, 450.0 N m, 75.00 degC",
            "0.400 mm after the LPSTC",
            "did not converge after 200 iterations",
            "raise speedMin",
            "ehlNodes (now 129)",
        ] {
            assert!(reason.contains(part), "{part:?} missing in: {reason}");
        }
        let inside = NodeIndex {
            index: (1, 3, 2),
            counts: (4, 7, 5),
        };
        let e = node_failure(&gear, &range, &point, inside, 129, "", &cause);
        assert!(
            matches!(
                e,
                DampingError::Parameter {
                    field: "ehlNodes",
                    ..
                }
            ),
            "{e:?}"
        );
        assert!(!e.to_string().contains("operating map ="), "{e}");
        // A pass that refined its grid names the finest grid it reached.
        let refined = DampingError::Ehl {
            position: gear.lpstc + 0.4e-3,
            source: Box::new(EhlError::WorkBudget {
                work: 1000,
                budget: 1000,
            }),
            nodes: 513,
        };
        let e = node_failure(&gear, &range, &point, corner, 129, "", &refined);
        let text = e.to_string();
        for part in [
            "raise ehlNodes above 513 (now 129; the pass's grid reached 513 nodes)",
            "work budget (1000 of 1000 Newton",
            "raise speedMin",
        ] {
            assert!(text.contains(part), "{part:?} missing in: {text}");
        }
    }
}
