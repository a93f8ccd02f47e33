//! The four quadrants of speed and torque (docs/damping.md, "Four
//! quadrants"): forward drive (+w, +T), forward coast (+w, -T), reverse
//! drive (-w, -T) and reverse coast (-w, +T), each a slave with the full EHL
//! damping (dampingModel 2) and the speed-held drive at its quadrant.
//!
//! - `symmetric_example_is_the_same_in_all_four_quadrants`: the example
//!   pair (equal gears, unmodified teeth) is its own mirror image in every
//!   quadrant, so the cycle-mean zeta and the mean mesh power loss agree
//!   with forward drive within the 3%; its map runs one pass family
//!   (140 passes: the pair is its own exchange).
//! - `non_unity_ratio_runs_all_four_quadrants`: a 23/47 pair, which needs
//!   the gear-driven passes of its own; forward and reverse drive (the
//!   pinion-driven contact history on either flank) agree, so do forward and
//!   reverse coast (the gear-driven one), the loaded flank is the one the
//!   torque sign says, and the mean loss equals the sliding and rolling
//!   loss of the loaded flank's table at the rigid-body speeds.

#[path = "pairs.rs"]
mod pairs;

use gearpair::cosim::Slave;
use gearpair::mesh::damping::cycle_stats;
use gearpair::model::io::Inputs;
use gearpair::model::params::{
    DampingModel, DriveMode, DriveParameters, MapParameters, ModelParameters,
};

const RPM: f64 = std::f64::consts::PI / 30.0;

/// The quadrants: (pinion speed [rpm] sign, torque sign).
const QUADRANTS: [(f64, f64, &str); 4] = [
    (1.0, 1.0, "forward drive"),
    (1.0, -1.0, "forward coast"),
    (-1.0, -1.0, "reverse drive"),
    (-1.0, 1.0, "reverse coast"),
];

/// What one quadrant's run measured.
struct Quadrant {
    name: &'static str,
    /// zetaMean: the cycle mean of the loaded flank's table at the start
    /// point (exact integral over the table).
    zeta_table: f64,
    /// Time mean of the output zeta over the sampled interval.
    zeta_run: f64,
    /// Mean mesh power loss, (meshLossEnergy change) / time \[W\].
    loss: f64,
    /// Cycle mean of the table's rigid-body friction power, sum_n F_sn
    /// (U2 - U1) + F_rn (U1 + U2) at the start speeds \[W\].
    loss_table: f64,
    /// contactState of every sample (all equal, or 0 if they differed).
    contact: i32,
    passes: usize,
}

fn run(base: &ModelParameters, rpm: f64, torque: f64, name: &'static str) -> Quadrant {
    let p = ModelParameters {
        damping_model: DampingModel::EhlFull,
        nominal_speed: rpm * RPM,
        nominal_torque: torque,
        drive: DriveParameters {
            mode: DriveMode::SpeedHeld,
            ..DriveParameters::default()
        },
        ..base.clone()
    };
    let inputs = Inputs {
        t1: torque,
        t2: torque * f64::from(p.z2) / f64::from(p.z1),
        reference_speed: rpm * RPM,
        ..Inputs::default()
    };
    let mut slave = Slave::new(p.clone(), inputs, 0.0).expect("slave");
    let passes = slave.dynamics().map().map_or(0, |m| m.passes);
    // Settle 20 ms, then sample 20 ms at 501 ns (the pitch-point peak of
    // zeta is ~50 um of the 8.9 mm base pitch): mesh period / step =
    // 1197.605, so the samples fall on phases spread evenly over the cycle
    // instead of on the same 1200 every cycle (the slave counts time in
    // 1 ns ticks: a step of 6e-4/1200.618 s would round to 500 ns, 1200
    // samples per period exactly).
    for _ in 0..1000 {
        let t = slave.time();
        slave.do_step(t, 2.0e-5).expect("step");
    }
    let (e0, t0) = (slave.outputs().mesh_loss_energy, slave.time());
    let (mut zeta, mut n, mut contact) = (0.0, 0usize, None);
    let mut last = e0;
    let h = 501.0e-9;
    for _ in 0..40_000 {
        let t = slave.time();
        slave.do_step(t, h).expect("step");
        let o = slave.outputs();
        assert!(o.mesh_loss_energy >= last, "{name}: meshLossEnergy fell");
        last = o.mesh_loss_energy;
        zeta += o.zeta;
        n += 1;
        contact = match contact {
            None => Some(o.contact_state),
            Some(c) if c == o.contact_state => Some(c),
            Some(_) => Some(0),
        };
    }
    let loss = (slave.outputs().mesh_loss_energy - e0) / (slave.time() - t0);
    // The loaded flank's table and the rigid-body speeds of the start point.
    let d = slave.dynamics();
    let table = if torque < 0.0 {
        d.back_table()
    } else {
        d.drive_table()
    };
    let (r1, r2) = d.base_radii();
    let w1 = rpm * RPM;
    let w2 = w1 * r1 / r2;
    let loss_table = cycle_stats(table, |pt| {
        pt.pairs
            .iter()
            .filter(|q| q.in_contact)
            .map(|q| {
                let (u1, u2) = (q.radius1 * w1, q.radius2 * w2);
                q.damping.max(0.0) * (u2 - u1).powi(2)
                    + q.rolling_traction.max(0.0) * (u1 + u2).abs()
            })
            .sum()
    })
    .mean;
    Quadrant {
        name,
        zeta_table: slave.calculated().zeta_mean,
        zeta_run: zeta / n as f64,
        loss,
        loss_table,
        contact: contact.unwrap_or(0),
        passes,
    }
}

fn print(q: &Quadrant, reference: &Quadrant) {
    println!(
        "{:>14}: zetaMean {:.5e} (x{:.4}), run mean zeta {:.5e} (x{:.4}), loss {:.3} W (x{:.4}), \
         table loss {:.3} W, contactState {}, {} passes",
        q.name,
        q.zeta_table,
        q.zeta_table / reference.zeta_table,
        q.zeta_run,
        q.zeta_run / reference.zeta_run,
        q.loss,
        q.loss / reference.loss,
        q.loss_table,
        q.contact,
        q.passes
    );
}

fn relative(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

/// The example at +-2000 rpm x +-300 N m on the default map (500-4000 rpm,
/// 50-450 N m, 25-75 degC). Bounds: 3% (the issue's) on zetaMean, on the
/// run's mean zeta (40000 samples at 501 ns, spread over the phase) and on
/// the mean loss; the run's time mean differs from the table's phase mean
/// by about 1% (measured: the pinion's speed swings by +-0.7% within a mesh
/// cycle near this resonance, and with the film's zeta ~4e-4 the start
/// transient has not died out after 20 ms), by flank; the
/// loaded flank is the drive side for T1 > 0, the back side for T1 < 0;
/// the map runs 140 passes in every quadrant (4 x 7 x 5 nodes, one family).
#[test]
fn symmetric_example_is_the_same_in_all_four_quadrants() {
    let base = ModelParameters::default();
    let q: Vec<Quadrant> = QUADRANTS
        .iter()
        .map(|&(w, t, name)| run(&base, 2000.0 * w, 300.0 * t, name))
        .collect();
    for x in &q {
        print(x, &q[0]);
    }
    for (x, &(_, t, _)) in q.iter().zip(QUADRANTS.iter()) {
        assert_eq!(x.contact, if t > 0.0 { 1 } else { -1 }, "{}", x.name);
        assert_eq!(x.passes, 140, "{}: one pass family", x.name);
        assert!(
            relative(x.zeta_table, q[0].zeta_table) < 0.03,
            "{}: zetaMean",
            x.name
        );
        assert!(
            relative(x.zeta_run, q[0].zeta_run) < 0.03,
            "{}: run zeta",
            x.name
        );
        assert!(relative(x.loss, q[0].loss) < 0.03, "{}: loss", x.name);
    }
}

/// The 23/47 pair of module 4 of tests/pairs.rs at +-2000 rpm x +-150 N m, each quadrant on a map collapsed to its start
/// point (one node; two passes, the pair is not its own exchange).
/// Asserted:
/// - the loaded flank follows the torque sign (drive side for T1 > 0);
/// - reverse drive equals forward drive and reverse coast equals forward
///   coast (the same contact history on the other flank, symmetric teeth):
///   zetaMean within 0.5% (the same film read on a mirrored table) and the
///   mean loss within 3%;
/// - the mean loss equals the cycle mean of the loaded flank's table's
///   sliding and rolling loss at the start speeds within 3% (the
///   vibration adds little; the coast flank's own radii and film);
/// - meshLossEnergy never falls (every sample).
#[test]
fn non_unity_ratio_runs_all_four_quadrants() {
    let point = |rpm: f64, torque: f64| MapParameters {
        speed_min: rpm.abs() * RPM,
        speed_max: rpm.abs() * RPM,
        torque_min: torque.abs(),
        torque_max: torque.abs(),
        oil_temperature_min: 323.15,
        oil_temperature_max: 323.15,
    };
    let base = |rpm: f64, torque: f64| pairs::pair_23_47(point(rpm, torque));
    let q: Vec<Quadrant> = QUADRANTS
        .iter()
        .map(|&(w, t, name)| {
            let (rpm, torque) = (2000.0 * w, 150.0 * t);
            run(&base(rpm, torque), rpm, torque, name)
        })
        .collect();
    for x in &q {
        print(x, &q[0]);
    }
    for (x, &(_, t, _)) in q.iter().zip(QUADRANTS.iter()) {
        assert_eq!(x.contact, if t > 0.0 { 1 } else { -1 }, "{}", x.name);
        assert_eq!(x.passes, 2, "{}: both pass families", x.name);
        assert!(x.loss > 0.0, "{}", x.name);
        assert!(
            relative(x.loss, x.loss_table) < 0.03,
            "{}: loss {} vs the table's {}",
            x.name,
            x.loss,
            x.loss_table
        );
    }
    for (a, b) in [(0, 2), (1, 3)] {
        assert!(
            relative(q[b].zeta_table, q[a].zeta_table) < 5e-3,
            "{} vs {}: zetaMean",
            q[b].name,
            q[a].name
        );
        assert!(
            relative(q[b].loss, q[a].loss) < 0.03,
            "{} vs {}: loss",
            q[b].name,
            q[a].name
        );
    }
    println!(
        "gear-driven vs pinion-driven: zetaMean x{:.4}, loss x{:.4}",
        q[1].zeta_table / q[0].zeta_table,
        q[1].loss / q[0].loss
    );
}
