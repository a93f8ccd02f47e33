//! Profile modifications and the EHL damping (docs/damping.md, "Unloaded
//! positions"): a position that relief unloads has zero film forces and
//! needs no pass, and the map's interpolated loads, D_n and F_sn keep
//! their signs at every operating point.

use gearpair::gear::{self, GearPair};
use gearpair::lubricant::Lubricant;
use gearpair::mesh::damping::{self, MIN_LOAD_FRACTION, PassOptions};
use gearpair::mesh::operating_map::{OperatingMap, OperatingPoint};
use gearpair::mesh::pipeline;
use gearpair::model::params::{ModelParameters, Relief, ReliefShape};

/// The example pair with linear tip relief `amount` [m] on the pinion
/// (starting at the HPSTC) or on the gear (starting at the LPSTC): the
/// relief covers the double-contact zone the gear's or pinion's tip meets.
fn relieved(amount: f64, on_gear: bool) -> ModelParameters {
    let p = ModelParameters::default();
    let g = GearPair::new(&p).unwrap();
    let mut out = p.clone();
    if on_gear {
        out.tip_relief2 = Relief {
            amount,
            start_roll_angle: g.gear_roll_angle(g.lpstc),
            shape: ReliefShape::Linear,
        };
    } else {
        out.tip_relief1 = Relief {
            amount,
            start_roll_angle: g.pinion_roll_angle(g.hpstc),
            shape: ReliefShape::Linear,
        };
    }
    out
}

/// 10 um gear tip relief at 50 N m: the gear tip meets the pinion near the
/// SAP, where the relief (10 um > the pair's deflection at this load)
/// unloads the pair. The pass starts where the pair takes up the load
/// floor (after the SAP); a knot of the filled table with a zero load has
/// zero film forces. Oracle: the load table itself (which knots carry
/// nothing).
#[test]
fn an_unloaded_position_has_no_film_forces_and_no_pass() {
    let mut p = relieved(10e-6, true);
    p.nominal_torque = 50.0;
    let g = GearPair::new(&p).unwrap();
    let mut model = gear::mesh_model_from_gear(&p).unwrap();
    let floor = MIN_LOAD_FRACTION * g.normal_load(p.nominal_torque);
    let intervals = damping::loaded_intervals(&g, &model.table, floor);
    assert_eq!(intervals.len(), 1, "{intervals:?}");
    let (s_on, s_off) = intervals[0];
    assert!(
        s_on > g.sap + 1e-6,
        "the pass starts after the SAP: {s_on} vs {}",
        g.sap
    );
    assert!((s_off - g.pinion_tip).abs() < 1e-12, "and runs to the tip");
    let lub = Lubricant::from_params(&p).unwrap();
    let pass = damping::tooth_pass(
        &g,
        &model.table,
        &lub,
        p.nominal_speed,
        g.normal_load(p.nominal_torque),
        &PassOptions::default(),
        &[],
    )
    .expect("the pass converges");
    assert!(
        pass.knots()[0].0 >= s_on,
        "no knot before the loaded interval"
    );
    damping::fill_table(&mut model.table, &g, &pass);
    let mut unloaded = 0;
    for (_, point) in model.table.knots() {
        for pair in point.pairs.iter().filter(|q| q.in_contact) {
            if pair.load == 0.0 {
                unloaded += 1;
                assert_eq!(
                    (pair.damping, pair.sliding_traction, pair.rolling_traction),
                    (0.0, 0.0, 0.0)
                );
            }
        }
    }
    assert!(unloaded > 0, "the relief unloads some knots at 50 N m");
}

/// The map of a relieved pair at off-node operating points (9 speeds x 9
/// torques x 3 temperatures, log and linear over the range): every pair
/// load and D_n >= 0, F_sn has the sign of the sliding speed u2 - u1 (or is
/// 0), an unloaded pair has no film forces. Before the positivity-preserving
/// interpolation 20 um pinion tip relief gave D_n -0.94 N s/m and loads
/// -53 N. Oracle: signs by definition (eqs. 8, 9).
#[test]
fn interpolated_loads_and_film_forces_keep_their_signs() {
    for (amount, on_gear) in [(20e-6, false), (10e-6, true)] {
        let p = relieved(amount, on_gear);
        let map: OperatingMap = pipeline::build_map(&p).expect("the map builds");
        let ratio = f64::from(p.z1) / f64::from(p.z2);
        let r = map.range;
        let mut checked = 0;
        for a in 0..9 {
            for b in 0..9 {
                for c in 0..3 {
                    let f = |x: f64, n: f64| x / n;
                    let op = OperatingPoint {
                        speed: r.speed.0 * (r.speed.1 / r.speed.0).powf(f(a as f64, 8.0)),
                        torque: r.torque.0 * (r.torque.1 / r.torque.0).powf(f(b as f64, 8.0)),
                        oil_temperature: r.oil_temperature.0
                            + (r.oil_temperature.1 - r.oil_temperature.0) * f(c as f64, 2.0),
                    };
                    let (table, _) = map.table_at(&op);
                    for (_, point) in table.knots() {
                        for q in point.pairs.iter().filter(|q| q.in_contact) {
                            checked += 1;
                            assert!(q.load >= 0.0 && q.damping >= 0.0, "{op:?}: {q:?}");
                            let sliding = q.radius2 * ratio - q.radius1;
                            assert!(q.sliding_traction * sliding >= 0.0, "{op:?}: {q:?}");
                            if q.load == 0.0 {
                                assert_eq!(q.damping, 0.0);
                                assert_eq!(q.sliding_traction, 0.0);
                                assert_eq!(q.rolling_traction, 0.0);
                            }
                        }
                    }
                }
            }
        }
        assert!(checked > 50_000, "{checked}");
    }
}
