//! Start-up from standstill and running through zero speed with the EHL
//! damping (docs/damping.md, "Four quadrants", "Near standstill"): the
//! 23/47 pair of tests/pairs.rs (module 4) with dampingModel 2 and
//! nominalSpeed = 0, which used to stop 1.1 ms into the run on "more than
//! 208 contact/mesh events in one step (chattering)": at rest at the period
//! boundary, a phase a round-off below 0 wrapped to exactly p_b and back
//! at every substep (tests/dynamics_properties.rs has the unit test).
//!
//! Below speedMin the film is the one of speedMin, held; its Couette shear
//! acts on the actual sliding speeds and the rolling traction scales with
//! the entrainment speed, so the friction force is bounded by
//! abs(W) sum_n max D_n max abs(R1n - R2n r1/r2) (frictionForce is eq. (9)
//! at the rigid-body speed W: sum_n D_n (R2n r1/r2 - R1n) W) and vanishes
//! with W, and the power is >= 0 (tests/dissipation.rs checks the power on
//! every branch). Asserted at every sample of both runs, with the other
//! outputs finite and meshLossEnergy non-decreasing.

#[path = "pairs.rs"]
mod pairs;

use gearpair::cosim::Slave;
use gearpair::model::io::Inputs;
use gearpair::model::mesh_table::MeshTable;
use gearpair::model::params::{
    DampingModel, DriveMode, DriveParameters, MapParameters, ModelParameters,
};

const RPM: f64 = std::f64::consts::PI / 30.0;

/// The 23/47 pair, full EHL damping, from standstill, on a map of the
/// default speeds (500-4000 rpm), 50-200 N m (T1 = 150 N m) and the oil at
/// 50 degC (one temperature node: the test is about speed).
fn params(drive: DriveMode) -> ModelParameters {
    ModelParameters {
        damping_model: DampingModel::EhlFull,
        nominal_speed: 0.0,
        nominal_torque: 150.0,
        drive: DriveParameters {
            mode: drive,
            ..DriveParameters::default()
        },
        ..pairs::pair_23_47(MapParameters {
            torque_min: 50.0,
            torque_max: 200.0,
            oil_temperature_min: 323.15,
            oil_temperature_max: 323.15,
            ..MapParameters::default()
        })
    }
}

/// T1, the gear torque T1 z2/z1 times `unbalance` and the reference speed.
fn inputs_with(p: &ModelParameters, rpm: f64, unbalance: f64) -> Inputs {
    Inputs {
        t1: p.nominal_torque,
        t2: unbalance * p.nominal_torque * f64::from(p.z2) / f64::from(p.z1),
        reference_speed: rpm * RPM,
        ..Inputs::default()
    }
}

fn inputs(p: &ModelParameters, rpm: f64) -> Inputs {
    inputs_with(p, rpm, 1.0)
}

/// sum over the slots of max_knots D_n x max_knots abs(R1n - R2n r1/r2) of
/// `table` \[N s\]: abs(frictionForce) <= abs(W) times this.
fn friction_slope(table: &MeshTable, ratio: f64) -> f64 {
    (0..gearpair::model::mesh_table::MAX_PAIRS)
        .map(|j| {
            let (mut d, mut r) = (0.0f64, 0.0f64);
            for (_, p) in table.knots() {
                let q = &p.pairs[j];
                if q.in_contact {
                    d = d.max(q.damping);
                    r = r.max((q.radius1 - q.radius2 * ratio).abs());
                }
            }
            d * r
        })
        .sum()
}

/// Steps `slave` with `rpm(t)` as the reference speed (and the gear torque
/// T1 z2/z1 times `unbalance`) and checks every
/// sample (module docs); returns (samples, the largest |frictionForce|,
/// samples below speedMin, samples not on the drive side).
fn run(
    slave: &mut Slave,
    p: &ModelParameters,
    steps: usize,
    h: f64,
    rpm: impl Fn(f64) -> f64,
    unbalance: f64,
) -> (usize, f64, usize, usize) {
    let speed_min = slave.dynamics().map().expect("a map").range.speed.0;
    let (r1, r2) = slave.dynamics().base_radii();
    let mut last = slave.outputs().mesh_loss_energy;
    let (mut worst, mut below, mut off_drive) = (0.0f64, 0, 0);
    for _ in 0..steps {
        let t = slave.time();
        slave
            .set_inputs(inputs_with(p, rpm(t), unbalance))
            .expect("inputs");
        slave
            .do_step(t, h)
            .unwrap_or_else(|e| panic!("t = {t}: {}", e.message));
        let o = slave.outputs();
        let d = slave.dynamics();
        let w = d.rigid_body_speed(&slave.state().y);
        let table = if o.contact_state < 0 {
            d.back_table()
        } else {
            d.drive_table()
        };
        let bound = w.abs() * friction_slope(table, r1 / r2) * (1.0 + 1e-9);
        assert!(
            o.friction_force.abs() <= bound,
            "t = {t}: frictionForce {} beyond {bound} at W = {w}",
            o.friction_force
        );
        assert!(
            o.mesh_power_loss >= 0.0 && o.mesh_loss_energy >= last,
            "t = {t}"
        );
        assert!(
            [o.zeta, o.mesh_force, o.omega1, o.dte, o.central_film]
                .iter()
                .all(|v| v.is_finite()),
            "t = {t}"
        );
        last = o.mesh_loss_energy;
        worst = worst.max(o.friction_force.abs());
        below += usize::from(w.abs() < speed_min);
        off_drive += usize::from(o.contact_state != 1);
    }
    (steps, worst, below, off_drive)
}

/// The case: torque-driven, T2 = T1 z2/z1, at rest for 0.2 s, and
/// the same with the gear torque 0.1% above it, so that the pair creeps
/// from rest into reverse rotation (through zero speed, below speedMin all
/// along). The teeth stay on the drive side (a static deflection of ~10 um
/// against the vibration of the pair at rest).
#[test]
fn standstill_under_load_runs_and_stays_in_contact() {
    for unbalance in [1.0, 1.001] {
        let p = params(DriveMode::Torque);
        let mut slave = Slave::new(p.clone(), inputs_with(&p, 0.0, unbalance), 0.0).expect("slave");
        let (n, worst, below, off_drive) = run(&mut slave, &p, 2000, 1.0e-4, |_| 0.0, unbalance);
        let o = slave.outputs();
        println!(
            "standstill, T2 x {unbalance}: {n} steps, {below} below speedMin, largest \
             |frictionForce| {worst:.3e} N, {off_drive} samples off the drive side; end speed \
             {:.3e} rad/s, DTE rate {:.3e} m/s, reverse film {}",
            o.omega1,
            slave.state().y[gearpair::dynamics::DTE_RATE],
            slave.dynamics().reverse()
        );
        assert_eq!(below, n);
        assert_eq!(off_drive, 0);
        if unbalance > 1.0 {
            assert!(
                o.omega1 < 0.0 && slave.dynamics().reverse(),
                "creeps into reverse"
            );
        }
    }
}

/// The speed-held drive ramps the reference from 0 to +800 rpm in 0.15 s,
/// then through zero to -800 rpm in 0.3 s and holds it 0.05 s: every step
/// completes, the friction stays within its bound through zero, and the
/// tables end on the reverse rotation's film at -800 rpm.
#[test]
fn ramp_through_zero_speed_runs() {
    let p = params(DriveMode::SpeedHeld);
    let mut slave = Slave::new(p.clone(), inputs(&p, 0.0), 0.0).expect("slave");
    let reference = |t: f64| {
        if t < 0.15 {
            800.0 * t / 0.15
        } else {
            800.0 - 1600.0 * ((t - 0.15) / 0.3).min(1.0)
        }
    };
    let (n, worst, below, _) = run(&mut slave, &p, 5000, 1.0e-4, reference, 1.0);
    let at = slave.table_point().expect("a map");
    println!(
        "ramp: {n} steps, {below} below speedMin, largest |frictionForce| {worst:.3e} N; \
         the table at {:.1} rpm",
        at.speed / RPM
    );
    assert!(below > 100);
    assert!(slave.dynamics().reverse());
    assert!(
        (at.speed / (-800.0 * RPM) - 1.0).abs() < 1e-2,
        "{}",
        at.speed / RPM
    );
}
