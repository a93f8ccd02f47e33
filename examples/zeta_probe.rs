//! scratch: zeta statistics of one pass with given nodes / inlet
use gearpair::gear::{self, GearPair};
use gearpair::lubricant::Lubricant;
use gearpair::mesh::damping::{self, ModalData, PassOptions};
use gearpair::model::params::ModelParameters;

fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .map(|x| x.parse().unwrap())
        .collect();
    let (rpm, torque, temp, nodes, inlet) = (a[0], a[1], a[2], a[3] as usize, a[4]);
    let params = ModelParameters {
        nominal_speed: rpm * std::f64::consts::PI / 30.0,
        nominal_torque: torque,
        oil_temperature: temp + 273.15,
        ..Default::default()
    };
    let g = GearPair::new(&params).unwrap();
    let mut model = gear::mesh_model_from_gear(&params).unwrap();
    let lub = Lubricant::from_params(&params).unwrap();
    let mut o = PassOptions::default();
    o.ehl.nodes = nodes;
    o.ehl.inlet = inlet;
    let t = std::time::Instant::now();
    let pass = damping::tooth_pass(
        &g,
        &model.table,
        &lub,
        params.nominal_speed,
        g.normal_load(torque),
        &o,
        &[],
    )
    .unwrap();
    let el = t.elapsed().as_secs_f64();
    damping::fill_table(&mut model.table, &g, &pass);
    let modal = ModalData::from_model(&model, &params);
    let st = damping::cycle_stats(&model.table, |p| modal.zeta(params.damping_model, p));
    let hp = pass.eval(g.pitch_point, damping::Side::Right);
    println!(
        "nodes {} inlet {:.2} splits {} refine {} | {rpm} {torque} {temp} n {nodes} inlet {inlet}: mean {:.5e} max {:.5e} a1 {:.5e} a3 {:.5e} hc_pitch {:.4e} D_pitch {:.4e} steps {} t {:.3}",
        pass.nodes,
        -2.5,
        pass.step_splits,
        pass.refinements,
        st.mean,
        st.max,
        st.harmonics[0],
        st.harmonics[2],
        hp.central_film,
        hp.damping,
        pass.steps,
        el
    );
}
