//! The operating map at run time (`cosim` and `dynamics` module
//! docs, "Operating map"): one co-simulation slave follows the pinion
//! speed, the torque T1 and the oil temperature.
//!
//! - `scenario_follows_the_study`: after a run-up 500 -> 2000 rpm, a torque
//!   step 300 -> 150 N m and an oil-temperature step 50 -> 35 degC, zeta(t)
//!   in drive-side contact equals the direct tooth pass at the new condition
//!   (`gearpair study`'s computation: `pipeline::initialize` and eq. 14 /
//!   the mesh-mode projection) at the same mesh phase. Tolerance:
//!   5% median of the relative error, 15% at its 10th and 90th percentiles.
//! - `excursions_are_logged_once_and_the_run_continues`;
//! - `run_from_standstill_does_not_fail`;
//! - `dynamic_load_equals_quasi_static_in_a_stiff_heavily_damped_run`,
//!   `dynamic_load_gives_no_film_damping_while_the_teeth_are_apart`;
//! - `state_round_trip_continues_bit_identically`.

use gearpair::cosim::Slave;
use gearpair::dynamics::PHASE;
use gearpair::mesh::damping::ModalData;
use gearpair::mesh::pipeline;
use gearpair::model::io::{Inputs, Outputs};
use gearpair::model::params::{
    DampingLoad, DampingModel, DriveMode, DriveParameters, MapParameters, ModelParameters,
};

const RPM: f64 = std::f64::consts::PI / 30.0;
const CELSIUS: f64 = 273.15;

/// The example pair with the full EHL model, the speed-held drive and
/// zetaAdditional = 0.02 (bearings and structure: without it the film
/// alone lets the pair rattle near 900-1000 rpm during the run-up,
/// docs/frequency_response.md), starting at `rpm`. The map range is set
/// explicitly to 500-4000 rpm, 50-450 N m, 25-75 degC (set values win over
/// the range derived from the start point, `pipeline::map_range`): the
/// run-up from 500 rpm leaves the derived 125-1000 rpm, and the standstill
/// start has no start speed to derive a range from.
fn params(rpm: f64) -> ModelParameters {
    ModelParameters {
        damping_model: DampingModel::EhlFull,
        zeta_additional: 0.02,
        map: MapParameters {
            speed_min: 500.0 * RPM,
            speed_max: 4000.0 * RPM,
            torque_min: 50.0,
            torque_max: 450.0,
            oil_temperature_min: 298.15,
            oil_temperature_max: 348.15,
        },
        nominal_speed: rpm * RPM,
        drive: DriveParameters {
            mode: DriveMode::SpeedHeld,
            ..DriveParameters::default()
        },
        ..ModelParameters::default()
    }
}

fn inputs(p: &ModelParameters, t1: f64, reference_rpm: f64, oil_c: f64) -> Inputs {
    Inputs {
        t1,
        t2: t1 * f64::from(p.z2) / f64::from(p.z1),
        reference_speed: reference_rpm * RPM,
        flange_angle: 0.0,
        flange_speed: 0.0,
        oil_temperature: oil_c + CELSIUS,
    }
}

/// Steps `slave` for `duration` with step `h`, the inputs given by `f(t)`
/// at each step's start; returns the excursion messages.
fn run(
    slave: &mut Slave,
    duration: f64,
    h: f64,
    mut f: impl FnMut(f64) -> Inputs,
    mut sample: impl FnMut(&Slave, &Outputs),
) -> Vec<String> {
    let n = (duration / h).round() as usize;
    let mut messages = Vec::new();
    for _ in 0..n {
        let t = slave.time();
        slave.set_inputs(f(t)).expect("finite inputs");
        let report = slave.do_step(t, h).expect("the step completes");
        messages.extend(report.map_excursion);
        sample(slave, &slave.outputs());
    }
    messages
}

/// Relative errors of the slave's film zeta against the direct pass at
/// (rpm, torque, oil) over `duration`, in drive-side contact.
fn compare_with_study(
    slave: &mut Slave,
    p: &ModelParameters,
    rpm: f64,
    torque: f64,
    oil_c: f64,
    duration: f64,
) -> Vec<f64> {
    let direct = ModelParameters {
        nominal_speed: rpm * RPM,
        nominal_torque: torque,
        oil_temperature: oil_c + CELSIUS,
        ..p.clone()
    };
    let mesh = pipeline::initialize(&direct).expect("direct pass").mesh;
    let modal = ModalData::from_model(&mesh, &direct);
    let za = p.zeta_additional;
    let mut errors = Vec::new();
    run(
        slave,
        duration,
        2.0e-5,
        |_| inputs(p, torque, rpm, oil_c),
        |s, o| {
            if o.contact_state == 1 {
                let phase = s.state().y[PHASE];
                let reference = modal.zeta(DampingModel::EhlFull, &mesh.table.eval(phase));
                errors.push((o.zeta - za - reference) / reference);
            }
        },
    );
    errors
}

fn percentile(sorted: &[f64], q: f64) -> f64 {
    sorted[((sorted.len() - 1) as f64 * q).round() as usize]
}

/// Asserts the bound on the relative errors (module docs).
fn assert_within_bounds(what: &str, mut e: Vec<f64>) {
    assert!(e.len() > 100, "{what}: {} samples in contact", e.len());
    e.sort_by(f64::total_cmp);
    let mut abs: Vec<f64> = e.iter().map(|x| x.abs()).collect();
    abs.sort_by(f64::total_cmp);
    let (median, p10, p90) = (
        percentile(&abs, 0.5),
        percentile(&e, 0.1),
        percentile(&e, 0.9),
    );
    println!(
        "{what}: {} samples, median |error| {:.2}%, p10 {:+.2}%, p90 {:+.2}%",
        e.len(),
        100.0 * median,
        100.0 * p10,
        100.0 * p90
    );
    assert!(median <= 0.05, "{what}: median |error| {median}");
    assert!(
        p10.abs() <= 0.15 && p90.abs() <= 0.15,
        "{what}: p10 {p10}, p90 {p90}"
    );
}

#[test]
fn scenario_follows_the_study() {
    let p = params(500.0);
    let mut slave = Slave::new(p.clone(), inputs(&p, 300.0, 500.0, 50.0), 0.0).expect("slave");
    // Run-up: the reference ramps 500 -> 2000 rpm in 0.4 s, then holds.
    let ramp = |t: f64| 500.0 + 1500.0 * (t / 0.4).min(1.0);
    let h = 1.0e-4;
    let msgs = run(
        &mut slave,
        0.5,
        h,
        |t| inputs(&p, 300.0, ramp(t), 50.0),
        |_, _| {},
    );
    assert!(msgs.is_empty(), "inside the map: {msgs:?}");
    // The drive holds the rigid-body speed W (`drive`, D3) within the
    // tracker's tolerance (0.5%, `TRACK_LOG_TOLERANCE`) 0.1 s after the ramp
    // (20 Hz drive: the ramp lag decays as exp(-0.707 x 2 pi 20 x 0.1 s) = 1e-4).
    let w = slave.dynamics().rigid_body_speed(&slave.state().y) / RPM;
    assert!((w / 2000.0 - 1.0).abs() < 5e-3, "held at {w} rpm");
    let e = compare_with_study(&mut slave, &p, 2000.0, 300.0, 50.0, 0.02);
    assert_within_bounds("2000 rpm, 300 N m, 50 degC", e);
    // Torque step 300 -> 150 N m (T1 and T2), settle 50 ms.
    run(
        &mut slave,
        0.05,
        h,
        |_| inputs(&p, 150.0, 2000.0, 50.0),
        |_, _| {},
    );
    let e = compare_with_study(&mut slave, &p, 2000.0, 150.0, 50.0, 0.02);
    assert_within_bounds("2000 rpm, 150 N m, 50 degC", e);
    // Oil-temperature step 50 -> 35 degC, settle 50 ms.
    run(
        &mut slave,
        0.05,
        h,
        |_| inputs(&p, 150.0, 2000.0, 35.0),
        |_, _| {},
    );
    let e = compare_with_study(&mut slave, &p, 2000.0, 150.0, 35.0, 0.02);
    assert_within_bounds("2000 rpm, 150 N m, 35 degC", e);
    // The start values keep their meaning: zetaMean of the 500 rpm table.
    let start = pipeline::initialize(&p).expect("start pass").mesh;
    let modal = ModalData::from_model(&start, &p);
    let st = gearpair::mesh::damping::cycle_stats(&start.table, |q| {
        modal.zeta(DampingModel::EhlFull, q)
    });
    let zm = slave.calculated().zeta_mean - p.zeta_additional;
    println!(
        "zetaMean {zm:.4e} vs the direct pass at 500 rpm {:.4e}",
        st.mean
    );
    // The map's interpolation error at an off-node point: 3% (tests/operating_map.rs).
    assert!(
        (zm / st.mean - 1.0).abs() < 0.03,
        "zetaMean {zm} vs {}",
        st.mean
    );
}

/// Beyond speedMax, back inside, beyond again: two messages, each naming
/// the value and the range; the run never stops (every step is Ok).
#[test]
fn excursions_are_logged_once_and_the_run_continues() {
    let p = ModelParameters {
        map: MapParameters {
            speed_min: 1500.0 * RPM,
            speed_max: 2200.0 * RPM,
            // Wide enough for the mesh torque of the speed steps (the drive
            // torque swings over 128-472 N m here, the mesh carries part of
            // the swing).
            torque_min: 100.0,
            torque_max: 500.0,
            oil_temperature_min: 323.15,
            oil_temperature_max: 323.15,
        },
        ..params(2000.0)
    };
    let mut slave = Slave::new(p.clone(), inputs(&p, 300.0, 2000.0, 50.0), 0.0).expect("slave");
    // 2000 -> 2600 rpm (beyond 2200) and back to 2000, twice, 0.15 s each.
    let profile = |t: f64| {
        let phase = (t / 0.15).floor() as i64 % 2;
        if phase == 0 { 2000.0 } else { 2600.0 }
    };
    let msgs = run(
        &mut slave,
        0.6,
        1.0e-4,
        |t| inputs(&p, 300.0, profile(t), 50.0),
        |_, o| {
            assert!(o.zeta.is_finite() && o.mesh_force.is_finite());
        },
    );
    println!("{msgs:#?}");
    assert_eq!(msgs.len(), 2, "one message per excursion: {msgs:?}");
    for m in &msgs {
        assert!(
            m.contains("speedMax") && m.contains("rpm") && m.contains("nearest edge"),
            "{m}"
        );
    }
    // Beyond the range the table is the edge's (clamped): speedMax.
    slave.set_inputs(inputs(&p, 300.0, 2600.0, 50.0)).unwrap();
    run(
        &mut slave,
        0.15,
        1.0e-4,
        |_| inputs(&p, 300.0, 2600.0, 50.0),
        |_, _| {},
    );
    let at = slave.table_point().expect("a map");
    assert_eq!(at.speed, 2200.0 * RPM);
    // The oil temperature (collapsed axis) and the torque: excursions too.
    let msgs = run(
        &mut slave,
        0.01,
        1.0e-4,
        |_| inputs(&p, 600.0, 2600.0, 60.0),
        |_, _| {},
    );
    assert_eq!(msgs.len(), 1, "{msgs:?}");
    assert!(
        msgs[0].contains("torqueMax") && msgs[0].contains("oilTemperatureMax"),
        "{}",
        msgs[0]
    );
}

/// A start from standstill (nominalSpeed = 0, the speed-held drive ramping
/// the reference 0 -> 800 rpm in 0.3 s): every step completes, the outputs
/// stay finite, the excursion below speedMin is reported once, the
/// tractions vanish at standstill (`dynamics` module docs, "Near
/// standstill": scaled by w1/speedMin), and above speedMin the table follows
/// the speed.
#[test]
fn run_from_standstill_does_not_fail() {
    let p = params(0.0);
    let mut slave = Slave::new(p.clone(), inputs(&p, 300.0, 0.0, 50.0), 0.0).expect("slave");
    let o = slave.outputs();
    assert_eq!(o.friction_force, 0.0, "no traction at standstill");
    assert!(
        o.zeta.is_finite() && o.zeta > p.zeta_additional,
        "the speedMin film: {}",
        o.zeta
    );
    let ramp = |t: f64| 800.0 * (t / 0.3).min(1.0);
    let msgs = run(
        &mut slave,
        0.4,
        1.0e-4,
        |t| inputs(&p, 300.0, ramp(t), 50.0),
        |_, o| {
            assert!(o.zeta.is_finite() && o.mesh_force.is_finite() && o.omega1.is_finite());
        },
    );
    assert_eq!(msgs.len(), 1, "one excursion below speedMin: {msgs:?}");
    assert!(msgs[0].contains("speedMin"), "{}", msgs[0]);
    let at = slave.table_point().expect("a map");
    assert!(
        (at.speed / (800.0 * RPM) - 1.0).abs() < 1e-2,
        "table at {} rpm",
        at.speed / RPM
    );
}

/// Film zeta of a step's outputs (zetaAdditional removed).
fn film_zeta(o: &Outputs, p: &ModelParameters) -> f64 {
    o.zeta - p.zeta_additional
}

/// dampingLoad 1 equals 0 when the dynamic mesh force equals the static
/// one. At 500 rpm (mesh frequency 417 Hz, 0.14 of f_n = 2.9 kHz) with
/// zetaAdditional = 0.5 (heavily damped) the spring force k delta follows
/// T1/r1 except for short transients after the stiffness jumps. Oracles:
/// - where the spring force is within 1e-3 of the static one the two modes
///   evaluate the same map at nearly the same torque (`eval_point` is the
///   table's arithmetic, tests/operating_map.rs): |dz| <= 5e-3, i.e. a load
///   elasticity d ln zeta / d ln F below 5 (measured here: at most 2.3);
/// - everywhere, the film damping grows with the load (docs/damping.md,
///   the map's error table: zeta mean 0.005, 0.020, 0.042 % at 87, 187,
///   361 N m and 2000 rpm), so dz has the sign of dF.
#[test]
fn dynamic_load_equals_quasi_static_in_a_stiff_heavily_damped_run() {
    let base = ModelParameters {
        zeta_additional: 0.5,
        ..params(500.0)
    };
    let dynamic = ModelParameters {
        damping_load: DampingLoad::Dynamic,
        ..base.clone()
    };
    let mut a = Slave::new(base.clone(), inputs(&base, 300.0, 500.0, 50.0), 0.0).expect("slave");
    let mut b = Slave::new(dynamic.clone(), inputs(&base, 300.0, 500.0, 50.0), 0.0).expect("slave");
    let (r1, _) = a.dynamics().base_radii();
    let static_force = 300.0 / r1;
    let (mut near_static, mut total) = (0, 0);
    let (mut max_dz_near, mut max_df) = (0.0_f64, 0.0_f64);
    let (mut wrong_sign, mut max_elasticity) = (0, 0.0_f64);
    let h = 2.0e-5;
    for _ in 0..2500 {
        for s in [&mut a, &mut b] {
            let t = s.time();
            s.do_step(t, h).expect("step");
        }
        let (oa, ob) = (a.outputs(), b.outputs());
        if a.time() < 0.01 {
            continue; // the start transient
        }
        assert_eq!(ob.contact_state, 1, "stays in contact");
        let df = ob.mesh_stiffness * ob.mesh_deflection / static_force - 1.0;
        let dz = film_zeta(&ob, &dynamic) / film_zeta(&oa, &base) - 1.0;
        total += 1;
        max_df = max_df.max(df.abs());
        if df.abs() > 1e-3 {
            if dz * df <= 0.0 {
                wrong_sign += 1;
            }
            max_elasticity = max_elasticity.max(dz.abs() / df.abs());
        } else {
            near_static += 1;
            max_dz_near = max_dz_near.max(dz.abs());
        }
    }
    println!(
        "{near_static} of {total} samples within 1e-3 of the static force, max |dz| there {max_dz_near:.2e}; max |dF| {max_df:.3}; elasticity max {max_elasticity:.3}, {wrong_sign} of opposite sign"
    );
    assert!(
        near_static * 4 > total,
        "mostly quasi-static: {near_static} of {total}"
    );
    assert!(
        max_dz_near <= 5e-3,
        "near the static force zeta differs by {max_dz_near}"
    );
    assert_eq!(
        wrong_sign, 0,
        "zeta moves against the load in {wrong_sign} samples"
    );
}

/// dampingLoad 1 with the teeth separating (a torque reversal 50 -> -50 N m
/// under the speed-held drive: the mesh force passes zero, the teeth cross
/// the backlash to the back flanks): while apart (contactState 0) the film
/// gives no damping, no traction and no film (meshDamping, zeta,
/// frictionForce, centralFilm all 0), and the run completes.
#[test]
fn dynamic_load_gives_no_film_damping_while_the_teeth_are_apart() {
    let p = ModelParameters {
        zeta_additional: 0.0,
        damping_load: DampingLoad::Dynamic,
        ..params(2000.0)
    };
    let mut slave = Slave::new(p.clone(), inputs(&p, 50.0, 2000.0, 50.0), 0.0).expect("slave");
    let (mut apart, mut drive, mut back) = (0, 0, 0);
    let torque = |t: f64| if t < 0.02 { 50.0 } else { -50.0 };
    run(
        &mut slave,
        0.05,
        1.0e-6,
        |t| inputs(&p, torque(t), 2000.0, 50.0),
        |_, o| {
            assert!(o.zeta.is_finite() && o.mesh_force.is_finite());
            match o.contact_state {
                0 => {
                    apart += 1;
                    assert_eq!(o.mesh_damping, 0.0);
                    assert_eq!(o.zeta, 0.0);
                    assert_eq!(o.friction_force, 0.0);
                    assert_eq!(o.central_film, 0.0);
                }
                1 => {
                    drive += 1;
                    assert!(o.mesh_damping > 0.0 && o.zeta > 0.0);
                }
                _ => back += 1,
            }
        },
    );
    println!("{apart} samples apart, {drive} drive side, {back} back side");
    assert!(
        apart > 0 && drive > 0 && back > 0,
        "apart {apart}, drive {drive}, back {back}"
    );
}

/// A state serialized in the middle of a run-up (after re-interpolations)
/// restores in a fresh slave (the map rebuilt from the parameters) and in
/// one that shares the map of a live slave with the same parameters, and
/// both continue bit-identically with the original.
#[test]
fn state_round_trip_continues_bit_identically() {
    let p = params(500.0);
    let mut slave = Slave::new(p.clone(), inputs(&p, 300.0, 500.0, 50.0), 0.0).expect("slave");
    let ramp = |t: f64| 500.0 + 1000.0 * (t / 0.2).min(1.0);
    run(
        &mut slave,
        0.1,
        1.0e-4,
        |t| inputs(&p, 300.0, ramp(t), 50.0),
        |_, _| {},
    );
    let moved = slave.table_point().expect("a map");
    assert!(
        moved.speed > 600.0 * RPM,
        "the table moved: {} rpm",
        moved.speed / RPM
    );
    let bytes = slave.to_bytes();
    let mut fresh = Slave::from_bytes(&bytes).expect("restore, map rebuilt");
    let mut shared = Slave::restore(p.clone(), slave.inputs(), slave.record(), Some(&slave))
        .expect("restore, map shared");
    assert!(std::sync::Arc::ptr_eq(
        shared.dynamics().map().unwrap(),
        slave.dynamics().map().unwrap()
    ));
    assert_eq!(fresh.calculated(), slave.calculated());
    for _ in 0..1000 {
        let t = slave.time();
        let u = inputs(&p, 300.0, ramp(t), 50.0);
        for s in [&mut slave, &mut fresh, &mut shared] {
            s.set_inputs(u).unwrap();
            s.do_step(t, 1.0e-4).expect("step");
        }
        let o = slave.outputs();
        assert_eq!(fresh.outputs(), o, "fresh restore at t = {t}");
        assert_eq!(shared.outputs(), o, "shared restore at t = {t}");
    }
    assert_eq!(fresh.table_point(), slave.table_point());
}
