//! Shared helpers of the dynamics tests (included with `#[path]`): hand-built
//! mesh models and a driver that runs the safe core directly.
#![allow(
    dead_code,
    reason = "a support module included by several test crates; each uses only part of it"
)]

use gearpair::dynamics::integrator::{Settings, Statistics, advance};
use gearpair::dynamics::{Contact, DTE, DynState, Dynamics, OMEGA1, STATE_LEN};
use gearpair::model::io::Inputs;
use gearpair::model::mesh_model::MeshModel;
use gearpair::model::mesh_table::{MeshPoint, MeshTable, PairPoint};
use gearpair::model::params::{DampingModel, ModelParameters};

/// Base radius of both disks of the test models \[m\] (the example pair's, docs/validation.md sec. 1).
pub const BASE_RADIUS: f64 = 70.4769e-3;
/// Base pitch of the test models \[m\] (docs/validation.md sec. 1).
pub const BASE_PITCH: f64 = 8.8564e-3;
/// Operating pressure angle of the test models \[rad\] (20 deg, the example pair).
pub const PRESSURE_ANGLE_DEG: f64 = 20.0;

/// One pair in contact at the pitch point with the given film damping and tractions.
pub fn pitch_pair(damping: f64, sliding: f64, rolling: f64) -> PairPoint {
    let r = BASE_RADIUS * PRESSURE_ANGLE_DEG.to_radians().tan();
    PairPoint {
        in_contact: true,
        position: r,
        load: 0.0,
        radius1: r,
        radius2: r,
        damping,
        sliding_traction: sliding,
        rolling_traction: rolling,
        central_film: 0.0,
        max_effective_viscosity: 0.0,
        asperity_load: 0.0,
    }
}

/// A mesh model whose table is given by `points(phase)` at `n` + 1 uniform
/// knots over one base pitch; scalars consistent with the inertias in use
/// (`ModelParameters::inertias`, as `Dynamics::new` takes them).
pub fn mesh_model(
    params: &ModelParameters,
    backlash: f64,
    n: usize,
    points: impl Fn(f64) -> MeshPoint,
) -> MeshModel {
    let knots: Vec<(f64, MeshPoint)> = (0..=n)
        .map(|i| {
            let s = if i == n {
                BASE_PITCH
            } else {
                BASE_PITCH * i as f64 / n as f64
            };
            (s, points(s))
        })
        .collect();
    let table = MeshTable::new(BASE_PITCH, knots).unwrap();
    let r = BASE_RADIUS;
    let phi = PRESSURE_ANGLE_DEG.to_radians();
    MeshModel {
        mean_stiffness: table.period_mean(|p| p.stiffness),
        table,
        // A table by hand: the classical one-table backlash model.
        reverse_table: None,
        back_flank_phase: None,
        base_radius1: r,
        base_radius2: r,
        operating_pressure_angle: phi,
        base_pitch: BASE_PITCH,
        contact_ratio: 1.0,
        backlash,
        line_of_action_length: 2.0 * r * phi.tan(),
        sap_position: r * phi.tan(),
        pitch_hertz_pressure: 0.0,
        equivalent_mass: {
            // The inertias in use (J = 0 means "from the geometry").
            let (j1, j2) = params.inertias();
            j1 * j2 / (j1 * r * r + j2 * r * r)
        },
    }
}

/// A constant mesh: stiffness k, ste 0, one pair with D, F_s, F_r.
pub fn constant_mesh(
    params: &ModelParameters,
    k: f64,
    backlash: f64,
    pair: PairPoint,
) -> MeshModel {
    mesh_model(params, backlash, 1, |_| {
        let mut p = MeshPoint {
            stiffness: k,
            ..Default::default()
        };
        p.pairs[0] = pair;
        p
    })
}

/// Parameters for hand-built models: given inertias, damping model and zeta.
pub fn params(
    j1: f64,
    j2: f64,
    model: DampingModel,
    zeta: f64,
    nominal_speed: f64,
) -> ModelParameters {
    ModelParameters {
        j1,
        j2,
        damping_model: model,
        zeta_constant: zeta,
        nominal_speed,
        ..ModelParameters::default()
    }
}

/// A state with given DTE q, its rate v and pinion speed, phase 0.
pub fn state(dynamics: &Dynamics, q: f64, v: f64, omega1: f64) -> DynState {
    let mut y = [0.0; STATE_LEN];
    y[DTE] = q;
    y[gearpair::dynamics::DTE_RATE] = v;
    y[OMEGA1] = omega1;
    let segment = dynamics.segment_of(0.0, omega1 >= 0.0);
    let x = dynamics.relative_displacement(&y, segment);
    DynState {
        y,
        cycles: 0,
        contact: Contact::classify(x, dynamics.half_backlash()),
        segment,
        origin_time: 0.0,
        origin_dte: q,
        shaft_origin_twist: 0.0,
    }
}

/// Runs `n` communication steps of `h`, calling `each(step, state)` after each.
pub fn run(
    dynamics: &Dynamics,
    st: &mut DynState,
    inputs: &Inputs,
    settings: &Settings,
    h: f64,
    n: usize,
    mut each: impl FnMut(usize, &DynState),
) -> Statistics {
    let mut stats = Statistics::default();
    for i in 0..n {
        advance(dynamics, st, inputs, h, settings, &mut stats).unwrap();
        each(i, st);
    }
    stats
}
