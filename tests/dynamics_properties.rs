//! Properties of the dynamics core: the knot-interval hint is an exact
//! short-cut; the phase wraps at the period without changing the travel;
//! the right-hand side is periodic in the phase and the table segments are
//! the jumps of the table.

#[path = "dynamics_support.rs"]
mod support;

use gearpair::dynamics::{Contact, Dynamics, PHASE};
use gearpair::model::mesh_table::MeshPoint;
use gearpair::model::params::{DampingModel, ModelParameters};
use support::*;

/// A ~400-knot table with jumps at 0.3 p_b and 0.75 p_b.
fn dense() -> Dynamics {
    let base = ModelParameters::default();
    let p = params(
        base.inertias().0,
        base.inertias().1,
        DampingModel::EhlFull,
        0.0,
        base.nominal_speed,
    );
    let point = |s: f64, factor: f64| {
        let u = s / BASE_PITCH;
        let mut pt = MeshPoint {
            stiffness: factor * 3e8 * (1.0 + 0.1 * (7.0 * u).sin()),
            ste: 1e-6 * u * u,
            ..Default::default()
        };
        pt.pairs[0] = pitch_pair(1e4 * (1.0 + u), 10.0 * u, 1.0);
        pt
    };
    let mut knots = Vec::new();
    for (a, b, factor) in [(0.0, 0.3, 1.0), (0.3, 0.75, 1.5), (0.75, 1.0, 1.0)] {
        let n = ((b - a) * 400.0) as usize;
        for i in 0..=n {
            let s = if i == n {
                b * BASE_PITCH
            } else {
                (a + (b - a) * i as f64 / n as f64) * BASE_PITCH
            };
            knots.push((s, point(s, factor)));
        }
    }
    let mesh = mesh_model(&p, 1e-4, 1, |s| point(s, 1.0));
    let table = gearpair::model::mesh_table::MeshTable::new(BASE_PITCH, knots).unwrap();
    Dynamics::new(&p, gearpair::model::mesh_model::MeshModel { table, ..mesh }).unwrap()
}

#[test]
fn segments_are_the_table_jumps() {
    let d = dense();
    let b = d.segment_boundaries();
    assert_eq!(b.len(), 4, "{b:?}");
    assert_eq!((b[0], b[3]), (0.0, BASE_PITCH));
    assert!((b[1] - 0.3 * BASE_PITCH).abs() < 1e-18 && (b[2] - 0.75 * BASE_PITCH).abs() < 1e-18);
    // Each side of a jump gets its own limit: the left limit just below.
    let (lo, _) = d.coefficients(b[1], 0, None);
    let (hi, _) = d.coefficients(b[1], 1, None);
    assert!(
        (hi.stiffness / lo.stiffness - 1.5).abs() < 1e-12,
        "{} {}",
        lo.stiffness,
        hi.stiffness
    );
}

#[test]
fn hinted_lookup_is_bit_identical_to_the_full_lookup() {
    let d = dense();
    let mut x = 0x2545_F491_4F6C_DD1Du64;
    let mut next = || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..200_000 {
        let seg = (next() * 3.0) as usize;
        let (lo, hi) = d.segment_bounds(seg);
        // Phases inside and slightly outside the segment (stage overshoot).
        let phase = lo + (hi - lo) * (1.2 * next() - 0.1);
        let hint = (next() * 420.0) as usize;
        let (a, _) = d.coefficients(phase, seg, Some(hint));
        let (b, _) = d.coefficients(phase, seg, None);
        assert_eq!(
            format!("{a:?}"),
            format!("{b:?}"),
            "phase {phase}, segment {seg}, hint {hint}"
        );
    }
}

#[test]
fn phase_wraps_without_changing_the_travel_and_rhs_is_periodic() {
    let d = dense();
    let mut st = state(&d, 1e-4, 0.0, 200.0);
    st.y[PHASE] = BASE_PITCH * (1.0 - 1e-12);
    st.segment = 2;
    let travel = d.travel(&st);
    d.cross_boundary(&mut st, true);
    assert_eq!((st.segment, st.cycles), (0, 1));
    assert!((d.travel(&st) - travel).abs() < 1e-15);
    // Periodicity: the same phase one period later gives the same derivatives.
    let inputs = gearpair::model::io::Inputs {
        t1: 300.0,
        t2: 300.0,
        ..Default::default()
    };
    let a = d.derivatives(&st.y, Contact::Drive, 0, &inputs, None).dy;
    d.cross_boundary(&mut st, false);
    assert_eq!((st.segment, st.cycles), (2, 0));
    st.y[PHASE] = 0.0;
    let b = d.derivatives(&st.y, Contact::Drive, 0, &inputs, None).dy;
    assert_eq!(a, b);
}

/// A pair at rest at the period boundary: a phase a round-off below 0
/// (1e-20 m, far below the ulp of p_b) wraps into the last segment strictly
/// below p_b, so the next step does not count it as crossed forward again.
/// Before, phase + p_b rounded to exactly p_b and a start from standstill
/// stopped on "more than N contact/mesh events in one step (chattering)";
/// tests/start_up.rs runs that start.
#[test]
fn backward_wrap_within_round_off_stays_inside_the_last_segment() {
    let d = dense();
    let mut st = state(&d, 1e-4, 0.0, 200.0);
    st.y[PHASE] = -1e-20;
    st.segment = 0;
    d.cross_boundary(&mut st, false);
    let last = d.segment_count() - 1;
    assert_eq!((st.segment, st.cycles), (last, -1));
    let (lo, hi) = d.segment_bounds(last);
    assert!(
        st.y[PHASE] < hi && st.y[PHASE] >= lo,
        "phase {} in [{lo}, {hi})",
        st.y[PHASE]
    );
    assert_eq!(st.y[PHASE], BASE_PITCH.next_down());
}
