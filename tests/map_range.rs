//! The range of the EHL operating map (`pipeline::map_range`, docs/fmu.md
//! "Operating map"): derived from the start point unless the user sets a
//! bound, clipped to the lubricant data, one node for a range narrower
//! than a rounding step; errors that name the parameter the user set.

use gearpair::mesh::operating_map::{MapOptions, OperatingMap};
use gearpair::mesh::pipeline::{
    self, DERIVED_SPEED_FACTORS, DERIVED_TEMPERATURE_SPAN, DERIVED_TORQUE_FACTORS,
};
use gearpair::model::params::{MapParameters, ModelParameters};

const RPM: f64 = std::f64::consts::PI / 30.0;

/// Relative round-off of the derivation (products of two doubles).
const ROUND_OFF: f64 = 1e-12;

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= ROUND_OFF * b.abs().max(1.0)
}

/// The example (2000 rpm, 300 N m, 50 degC) with every bound left at 0:
/// 0.25-2 x 2000 rpm = 500-4000 rpm, 0.15-1.5 x 300 N m = 45-450 N m,
/// 50 -/+ 25 degC = 25-75 degC (the ATF data, so no clipping). Oracle: the
/// rule of docs/fmu.md with the start values.
#[test]
fn the_example_derives_nearly_the_former_fixed_range() {
    let p = ModelParameters::default();
    assert_eq!(
        p.map,
        MapParameters::default(),
        "start values: all 0 = derived"
    );
    let r = pipeline::map_range(&p).unwrap();
    let w = p.nominal_speed;
    assert!(close(r.speed.0, DERIVED_SPEED_FACTORS.0 * w) && close(r.speed.0, 500.0 * RPM));
    assert!(close(r.speed.1, DERIVED_SPEED_FACTORS.1 * w) && close(r.speed.1, 4000.0 * RPM));
    assert!(close(r.torque.0, DERIVED_TORQUE_FACTORS.0 * 300.0) && close(r.torque.0, 45.0));
    assert!(close(r.torque.1, DERIVED_TORQUE_FACTORS.1 * 300.0) && close(r.torque.1, 450.0));
    assert!(close(
        r.oil_temperature.0,
        323.15 - DERIVED_TEMPERATURE_SPAN
    ));
    assert!(close(
        r.oil_temperature.1,
        323.15 + DERIVED_TEMPERATURE_SPAN
    ));
}

/// A bound the user sets wins; the other one is still derived; a derived
/// bound that would cross a set one takes its value; the range always
/// holds the start values.
#[test]
fn set_bounds_win_over_the_derived_ones() {
    let p = ModelParameters {
        map: MapParameters {
            speed_max: 3000.0 * RPM,
            torque_min: 100.0,
            ..MapParameters::default()
        },
        ..ModelParameters::default()
    };
    let r = pipeline::map_range(&p).unwrap();
    assert!(close(r.speed.0, 500.0 * RPM) && close(r.speed.1, 3000.0 * RPM));
    assert!(close(r.torque.0, 100.0) && close(r.torque.1, 450.0));
    // speedMax below the derived speedMin (0.25 x 2000 rpm): speedMin takes
    // speedMax's value, then the range is widened to hold nominalSpeed.
    let low = ModelParameters {
        map: MapParameters {
            speed_max: 100.0 * RPM,
            ..MapParameters::default()
        },
        ..ModelParameters::default()
    };
    let r = pipeline::map_range(&low).unwrap();
    assert!(close(r.speed.0, 100.0 * RPM) && close(r.speed.1, 2000.0 * RPM));
}

/// A module-1 pair at 10 N m and 3000 rpm gets its own range (the former
/// fixed 50-450 N m was 5-45 times its torque).
#[test]
fn the_range_follows_another_pair() {
    let p = ModelParameters {
        nominal_speed: 3000.0 * RPM,
        nominal_torque: 10.0,
        oil_temperature: 333.15,
        ..ModelParameters::default()
    };
    let r = pipeline::map_range(&p).unwrap();
    assert!(close(r.speed.0, 750.0 * RPM) && close(r.speed.1, 6000.0 * RPM));
    assert!(close(r.torque.0, 1.5) && close(r.torque.1, 15.0));
    // 60 -/+ 25 degC clipped to the ATF data's 75 degC.
    assert!(close(r.oil_temperature.0, 308.15) && close(r.oil_temperature.1, 348.15));
}

/// oilTemperature outside the lubricant data: the error names
/// oilTemperature (what the user set), its value and the data's range, and
/// not a map node ("oilTemperatureMin = 360.65" before).
#[test]
fn an_oil_temperature_outside_the_data_names_oil_temperature() {
    let p = ModelParameters {
        oil_temperature: 673.15,
        ..ModelParameters::default()
    };
    let e = pipeline::build_map(&p).unwrap_err();
    assert_eq!(e.field(), Some("oilTemperature"), "{e}");
    let text = e.to_string();
    assert!(
        text.contains("673.15") && text.contains("400.00 degC"),
        "{text}"
    );
    assert!(text.contains("25.00 .. 75.00 degC"), "{text}");
    assert!(!text.contains("oilTemperatureMin"), "{text}");
}

/// speedMin = speedMax = 209.4395102393195 rad/s (2000 rpm typed with one
/// digit less than nominalSpeed = 209.43951023931956): one speed node, a
/// finite table at the start point (it failed with "stiffness NaN at phase
/// 0" when the two nodes 1e-16 apart were interpolated).
#[test]
fn a_range_one_rounding_step_wide_is_one_node() {
    let p = ModelParameters {
        map: MapParameters {
            speed_min: 209.4395102393195,
            speed_max: 209.4395102393195,
            torque_min: 300.0,
            torque_max: 300.0,
            oil_temperature_min: 323.15,
            oil_temperature_max: 323.15,
        },
        ..ModelParameters::default()
    };
    assert_ne!(
        p.nominal_speed, p.map.speed_min,
        "the case needs two values"
    );
    let (model, map) = pipeline::initialize_mapped(&p).unwrap();
    let map = map.unwrap();
    assert_eq!(map.speed.len(), 1);
    assert_eq!(map.node_count(), 1);
    for (_, point) in model.table.knots() {
        assert!(point.stiffness.is_finite() && point.stiffness > 0.0);
        for pair in point.pairs.iter().filter(|q| q.in_contact) {
            assert!(pair.damping.is_finite() && pair.damping >= 0.0);
        }
    }
}

/// A map built over a range the lubricant data do not cover (a direct
/// `OperatingMap::build`; `map_range` clips its own): the error names the
/// range bound and says what to set.
#[test]
fn a_map_range_beyond_the_lubricant_data_names_the_bound() {
    let p = ModelParameters::default();
    let mut range = pipeline::map_range(&p).unwrap();
    range.oil_temperature.1 = 373.15;
    let e = OperatingMap::build(&p, &range, &MapOptions::default()).unwrap_err();
    let text = e.to_string();
    assert!(text.contains("oilTemperatureMax = 373.15"), "{text}");
    assert!(
        text.contains("set oilTemperatureMin and oilTemperatureMax"),
        "{text}"
    );
}
