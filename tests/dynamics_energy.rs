//! Energy balance of the two-DOF model with backlash, damping and friction:
//!   W_in = Delta(J1 w1^2/2 + J2 w2^2/2) + Delta(k delta^2/2) + W_loss,
//! W_in = int (T1 w1 - T2 w2) dt, W_loss = int P_loss dt (the mesh power
//! loss of `dynamics`), both integrated with the state. Oracle: the
//! work-energy theorem for eqs. (10a,b) with constant k and e (no parametric
//! work). Tolerance stated at the assertion.

#[path = "dynamics_support.rs"]
mod support;

use gearpair::dynamics::integrator::Settings;
use gearpair::dynamics::{Dynamics, WORK_IN, WORK_LOSS};
use gearpair::model::io::Inputs;
use gearpair::model::mesh_table::PairPoint;
use gearpair::model::params::{DampingModel, ModelParameters};
use support::*;

fn balance(
    model: DampingModel,
    pair: PairPoint,
    t1: f64,
    t2_fraction: f64,
    zeta_additional: f64,
) -> (f64, f64, u64, [u64; 3]) {
    let base = ModelParameters::default();
    let p = ModelParameters {
        zeta_additional,
        ..params(
            base.inertias().0,
            base.inertias().1,
            model,
            0.05,
            base.nominal_speed,
        )
    };
    // k near k_m, the example pair's backlash 2b = 136 um (docs/validation.md secs. 1, 4).
    let mesh = constant_mesh(&p, 4.0e8, 136.0e-6, pair);
    let dynamics = Dynamics::new(&p, mesh).unwrap();
    // Start inside the backlash, at rest relative to the nominal rotation:
    // the first impact, rattle and then drive-side contact follow.
    let mut st = state(&dynamics, 0.0, 0.0, p.nominal_speed);
    let inputs = Inputs {
        t1,
        t2: t2_fraction * t1,
        ..Default::default()
    };
    // 1/200 of the mesh period: the balance checks the loss terms'
    // bookkeeping, so the RK4 error must stay below the bound (the default
    // substep rule, 8.4 us here, leaves a residual of up to 1.1e-6 of
    // W_loss: the RK4 global error at that step).
    let settings = Settings::new(1.0 / 200.0);
    let (ke0, v0) = (dynamics.kinetic_energy(&st), dynamics.strain_energy(&st));
    let mut regimes = [0u64; 3];
    let stats = run(
        &dynamics,
        &mut st,
        &inputs,
        &settings,
        1.0e-4,
        200,
        |_, s| {
            regimes[(1 - s.contact.code()) as usize] += 1;
        },
    );
    let (ke1, v1) = (dynamics.kinetic_energy(&st), dynamics.strain_energy(&st));
    let residual = st.y[WORK_IN] - (ke1 - ke0) - (v1 - v0) - st.y[WORK_LOSS];
    (residual, st.y[WORK_LOSS], stats.events, regimes)
}

#[test]
fn energy_balance_closes() {
    let cases = [
        (
            "constant zeta, accelerating",
            DampingModel::ConstantZeta,
            PairPoint::default(),
            300.0,
            0.5,
            0.0,
        ),
        (
            "constant zeta, reverse torque (back side)",
            DampingModel::ConstantZeta,
            PairPoint::default(),
            -300.0,
            1.0,
            0.0,
        ),
        (
            "EHL full, D = 2e4 N s/m, F_s = 40 N, F_r = 4 N, balanced",
            DampingModel::EhlFull,
            pitch_pair(2.0e4, 40.0, 4.0),
            300.0,
            1.0,
            0.0,
        ),
        (
            "EHL pitch, D = 2e4 N s/m, F_s = -40 N, F_r = 4 N, braking",
            DampingModel::EhlPitch,
            pitch_pair(2.0e4, -40.0, 4.0),
            300.0,
            1.5,
            0.0,
        ),
        (
            "EHL full with zetaAdditional = 0.03, balanced",
            DampingModel::EhlFull,
            pitch_pair(2.0e4, 40.0, 4.0),
            300.0,
            1.0,
            0.03,
        ),
        (
            "EHL pitch with zetaAdditional = 0.02, reverse torque (back side)",
            DampingModel::EhlPitch,
            pitch_pair(2.0e4, -40.0, 4.0),
            -300.0,
            1.0,
            0.02,
        ),
    ];
    for (name, model, pair, t1, t2, za) in cases {
        let (residual, loss, events, regimes) = balance(model, pair, t1, t2, za);
        println!(
            "{name}: W_loss = {loss:.6e} J, residual = {residual:.3e} J ({:.2e} of W_loss), \
             {events} events, comm points drive/separated/back = {regimes:?}",
            residual / loss
        );
        // The balance terms are integrated by the same RK4 steps as the
        // state, so the residual is of the order of the RK4 global error
        // (~1e-5 relative, dynamics_linear) times the vibration energy; the
        // rigid-body kinetic energy (~1e3 J) adds round-off ~1e-13 J. We
        // assert 1e-6 of the dissipated energy (~1e-2 J).
        assert!(loss > 0.0, "{name}: dissipation must be positive");
        assert!(
            residual.abs() < 1e-6 * loss,
            "{name}: residual {residual:e} J vs W_loss {loss:e} J"
        );
        assert!(events > 0, "{name}: the run must see contact events");
        let loaded = if t1 > 0.0 { regimes[0] } else { regimes[2] };
        assert!(loaded > 0, "{name}: the run must reach the loaded flank");
    }
}
