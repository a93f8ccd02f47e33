//! The operating map at run time (issue 10; `cosim` and `dynamics` module
//! docs, "Operating map"): one co-simulation slave follows the pinion
//! speed, the torque T1 and the oil temperature.
//!
//! - `scenario_follows_the_study`: after a run-up 500 -> 2000 rpm, a torque
//!   step 300 -> 150 N m and an oil-temperature step 50 -> 35 degC, zeta(t)
//!   in drive-side contact equals the direct tooth pass at the new condition
//!   (`gearpair study`'s computation: `pipeline::initialize` and eq. 14 /
//!   the mesh-mode projection) at the same mesh phase. Tolerance (issue 10):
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
/// alone lets the pair rattle near 900-1000 rpm during the run-up, README
/// "Frequency response"), starting at `rpm`.
fn params(rpm: f64) -> ModelParameters {
    ModelParameters {
        damping_model: DampingModel::EhlFull,
        zeta_additional: 0.02,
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
