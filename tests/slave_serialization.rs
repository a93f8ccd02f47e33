//! FMU-state serialization with the EHL tables ("a versioned byte
//! layout that a different instance, in another process, restores to
//! continue bit-identically"). dampingModel 2 (the default) carries per-pair
//! D_n and tractions in the mesh table; the restored slave must carry the
//! same table (not a rebuilt or zeroed one) and continue bit-identically.
//! The cross-process half of the check is tests/python/test_fmpy_host.py.

use gearpair::cosim::Slave;
use gearpair::model::io::Inputs;
use gearpair::model::params::{DampingModel, ModelParameters};

fn balanced(p: &ModelParameters, t1: f64) -> Inputs {
    // T2 = T1 z2/z1: rigid-body balance (docs/model.md sec. 7 baseline).
    Inputs {
        t1,
        t2: t1 * p.z2 as f64 / p.z1 as f64,
        ..Default::default()
    }
}

/// Round trip of a slave with `model` after 37 steps, then 100 steps of a
/// step size that is not a divisor of the first: every output bit-identical.
fn round_trip_continues_bit_identically(model: DampingModel) {
    let p = ModelParameters {
        damping_model: model,
        ..Default::default()
    };
    let mut a = Slave::new(p.clone(), balanced(&p, 300.0), 0.0).unwrap();
    let h1 = 1.0e-4; // the DefaultExperiment stepSize
    for _ in 0..37 {
        let t = a.time();
        a.do_step(t, h1).unwrap();
    }
    let bytes = a.to_bytes();
    let mut b = Slave::from_bytes(&bytes).unwrap();
    assert_eq!(b.to_bytes(), bytes, "re-serialization must be identical");

    // The restored table is the original one, damping fields included
    // (bit-identical, and nonzero for the EHL models: a zeroed or
    // dampingModel-0 table would give D_n = 0).
    let (ma, mb) = (a.dynamics().mesh(), b.dynamics().mesh());
    assert_eq!(ma.table.period().to_bits(), mb.table.period().to_bits());
    let (ka, kb): (Vec<_>, Vec<_>) = (ma.table.knots().collect(), mb.table.knots().collect());
    assert_eq!(ka.len(), kb.len());
    let mut loaded_pairs = 0;
    for ((pa, qa), (pb, qb)) in ka.iter().zip(kb.iter()) {
        assert_eq!(pa.to_bits(), pb.to_bits());
        assert_eq!(qa, qb, "knot at phase {pa}");
        for (x, y) in qa.pairs.iter().zip(qb.pairs.iter()) {
            assert_eq!(x.damping.to_bits(), y.damping.to_bits());
            assert_eq!(x.sliding_traction.to_bits(), y.sliding_traction.to_bits());
            assert_eq!(x.rolling_traction.to_bits(), y.rolling_traction.to_bits());
            if x.in_contact && x.load > 0.0 {
                loaded_pairs += 1;
                // A loaded pair of an EHL table has a film with D_n > 0
                // (LK2011 eq. 8: D_n = integral of the film's squeeze
                // resistance, positive for any finite film).
                assert!(y.damping > 0.0, "D_n = {} at phase {pa}", y.damping);
            }
        }
    }
    assert!(loaded_pairs > 0, "no loaded pair in the table");
    assert!(mb.table.knots().any(|(_, q)| q.total_damping() > 0.0));

    let h2 = 7.3e-5;
    for n in 0..100 {
        let (ta, tb) = (a.time(), b.time());
        assert_eq!(ta.to_bits(), tb.to_bits());
        a.do_step(ta, h2).unwrap();
        b.do_step(tb, h2).unwrap();
        // Bit-identical: the Debug form prints every f64 exactly
        // (shortest round-trip representation).
        let (oa, ob) = (a.outputs(), b.outputs());
        assert_eq!(format!("{oa:?}"), format!("{ob:?}"), "step {n}");
        assert_eq!(oa.dte.to_bits(), ob.dte.to_bits());
        assert_eq!(oa.zeta.to_bits(), ob.zeta.to_bits());
        assert_eq!(oa.mesh_force.to_bits(), ob.mesh_force.to_bits());
    }
    assert_eq!(a.to_bytes(), b.to_bytes());
}

#[test]
fn ehl_full_tables_round_trip_and_continue_bit_identically() {
    round_trip_continues_bit_identically(DampingModel::EhlFull);
}

#[test]
fn ehl_pitch_tables_round_trip_and_continue_bit_identically() {
    round_trip_continues_bit_identically(DampingModel::EhlPitch);
}
