//! The operating map through the C ABI (docs/fmu.md "Operating
//! map"): the input oilTemperature moves the EHL table during a run, an
//! excursion outside the declared range is one logOperatingMap line with
//! status fmi2OK (never an error), and a serialized state restores into the
//! instance (sharing its map) and continues bit-identically.

#[path = "fmi_common/mod.rs"]
mod fmi_common;

use fmi_common::*;

const RPM: f64 = std::f64::consts::PI / 30.0;
/// 1e-5 s: 60 samples per mesh period at 2000 rpm (a coarser step samples
/// the same few phases of every cycle).
const H: f64 = 1.0e-5;

/// An EHL instance whose map spans only the oil temperature (40-60 degC,
/// nodes 40, 50, 60: three tooth passes) at 2000 rpm and 300 N m.
/// With loggingOn: the excursion lines are information, sent only when the
/// host turns logging on (FMI 2.0.4 sec. 2.1.5).
fn instance<'a>(api: &'a Api, name: &str) -> Instance<'a> {
    let i = Instance::logging(api, name);
    assert_eq!(i.set_integer("dampingModel", 2), OK);
    for (n, x) in [
        ("speedMin", 2000.0 * RPM),
        ("speedMax", 2000.0 * RPM),
        ("torqueMin", 300.0),
        ("torqueMax", 300.0),
        ("oilTemperatureMin", 313.15),
        ("oilTemperatureMax", 333.15),
        ("zetaAdditional", 0.02),
    ] {
        assert_eq!(i.set_real(n, x), OK, "{n}: {}", i.env.last());
    }
    i
}

fn map_lines(i: &Instance) -> Vec<LogLine> {
    i.env
        .messages()
        .into_iter()
        .filter(|l| l.category == "logOperatingMap")
        .collect()
}

/// Steps `n` steps from `t`, every status fmi2OK; returns the end time and
/// the mean of the central film over the last 600 steps (10 mesh cycles;
/// the film is smooth along the cycle, where zeta's narrow peak at the
/// pitch point makes a sampled mean depend on the sampling phase).
fn steps(i: &Instance, mut t: f64, n: usize) -> (f64, f64) {
    let mut zs = Vec::new();
    for _ in 0..n {
        assert_eq!(i.step(t, H), OK, "{}", i.env.last());
        t += H;
        zs.push(i.real("centralFilm"));
    }
    let tail = &zs[zs.len().saturating_sub(600)..];
    (t, tail.iter().sum::<f64>() / tail.len() as f64)
}

#[test]
fn oil_temperature_input_moves_the_table_and_excursions_are_information() {
    let api = Api::load();
    let i = instance(&api, "map-oil");
    i.init(None);
    let (t, z50) = steps(&i, 0.0, 2000);
    // A cooler oil is more viscous: a thicker film. eta0 at 40 degC is 1.49x
    // that at 50 degC (the ATF rows of docs/model.md sec. 7, ln eta0 linear
    // in T: 0.0479 (0.0178/0.0479)^0.6 = 0.0264 Pa s vs 0.0178 Pa s), and the
    // central film grows as (eta0 u)^0.67 (Hamrock & Dowson 1977): 1.49^0.67
    // = 1.31. Asserted: at least 10% thicker.
    assert_eq!(i.set_real("oilTemperature", 313.15), OK, "{}", i.env.last());
    let (t, z40) = steps(&i, t, 2000);
    println!("film {z50:e} at 50 degC, {z40:e} at 40 degC");
    assert!(z40 > 1.1 * z50, "film at 40 degC {z40} vs 50 degC {z50}");
    assert!(map_lines(&i).is_empty(), "{:?}", map_lines(&i));
    // 80 degC is beyond oilTemperatureMax: one line, status fmi2OK, the run
    // goes on at the edge (60 degC).
    assert_eq!(i.set_real("oilTemperature", 353.15), OK);
    let (t, z80) = steps(&i, t, 3000);
    let lines = map_lines(&i);
    assert_eq!(lines.len(), 1, "{lines:?}");
    assert_eq!(lines[0].status, OK);
    assert!(
        lines[0].message.contains("353.150 K") && lines[0].message.contains("oilTemperatureMax"),
        "{}",
        lines[0].message
    );
    assert_eq!(i.set_real("oilTemperature", 333.15), OK);
    let (t, z60) = steps(&i, t, 3000);
    println!("film {z80:e} at 80 degC (edge), {z60:e} at 60 degC");
    assert!(
        (z80 / z60 - 1.0).abs() < 1e-3,
        "the edge is held: {z80} vs {z60}"
    );
    assert_eq!(map_lines(&i).len(), 1, "back inside: no line");
    // A second excursion, below: a second line.
    assert_eq!(i.set_real("oilTemperature", 293.15), OK);
    steps(&i, t, 10);
    assert_eq!(map_lines(&i).len(), 2);
    // A non-positive temperature is an error of the call; nothing changes.
    assert_eq!(i.set_real("oilTemperature", 0.0), ERROR);
    assert_eq!(i.real("oilTemperature"), 293.15);
}

#[test]
fn serialized_state_restores_into_the_instance_and_continues_bit_identically() {
    let api = Api::load();
    let i = instance(&api, "map-state");
    i.init(None);
    let (t, _) = steps(&i, 0.0, 1000);
    assert_eq!(i.set_real("oilTemperature", 318.15), OK);
    let (t, _) = steps(&i, t, 1000);
    let saved = i.get_state();
    let bytes = i.serialize(saved).expect("serialize");
    let names = real_outputs();
    let mut t_a = t;
    let mut a = Vec::new();
    for _ in 0..200 {
        assert_eq!(i.step(t_a, H), OK);
        t_a += H;
        a.push(i.get_real(&names).unwrap());
    }
    let restored = i.deserialize(&bytes).expect("deserialize");
    assert_eq!(i.set_state(restored), OK, "{}", i.env.last());
    let mut t_b = t;
    for (k, row) in a.iter().enumerate() {
        assert_eq!(i.step(t_b, H), OK);
        t_b += H;
        let b = i.get_real(&names).unwrap();
        for (n, (x, y)) in names.iter().zip(row.iter().zip(&b)) {
            assert_eq!(x.to_bits(), y.to_bits(), "{n} at step {k}");
        }
    }
}
