//! Scratch probe (not committed): pass cost and zeta statistics over map corners.
use gearpair::gear::{self, GearPair};
use gearpair::lubricant::Lubricant;
use gearpair::mesh::damping::{self, ModalData, PassOptions, tooth_pass};
use gearpair::model::params::{DampingModel, ModelParameters};
use std::io::Write;
use std::time::Instant;

fn main() {
    const RPM: f64 = std::f64::consts::PI / 30.0;
    let params = ModelParameters::default();
    let g = GearPair::new(&params).unwrap();
    let envf = |k: &str, d: f64| -> f64 { std::env::var(k).ok().and_then(|v| v.parse().ok()).unwrap_or(d) };
    let out_path = std::env::args().nth(1).unwrap_or("/tmp/lead/probe.txt".into());
    let mut out = std::fs::File::create(&out_path).unwrap();
    let mut opts = PassOptions::default();
    opts.ehl.preconditioner_half_band = envf("BAND", 4.0) as usize;
    opts.ehl.residual_tolerance = envf("RTOL", opts.ehl.residual_tolerance);
    opts.ehl.load_tolerance = envf("LTOL", opts.ehl.load_tolerance);
    opts.ehl.nodes = envf("NODES", opts.ehl.nodes as f64) as usize;
    opts.courant_number = envf("FINE", opts.courant_number);
    opts.coarse_courant_number = envf("COARSE", opts.coarse_courant_number);
    opts.far_courant_number = envf("FARC", opts.far_courant_number);
    let (mut ts, mut tn, mut tk) = (0, 0, 0);
    let mut pass_time = 0.0;
    let only = std::env::var("ONLY").is_ok();
    for rpm in [500.0, 1414.0, 4000.0] {
        for torque in [50.0, 150.0, 450.0] {
            for oil in [25.0, 50.0, 75.0] {
                if only && !(rpm == 500.0 && torque == 50.0 && oil == 25.0) { continue; }
                let p = ModelParameters {
                    nominal_speed: rpm * RPM,
                    nominal_torque: torque,
                    oil_temperature: oil + 273.15,
                    ..ModelParameters::default()
                };
                let mut model = gear::mesh_model_from_gear(&p).unwrap();
                let lub = Lubricant::from_params(&p).unwrap();
                let w0 = Instant::now();
                let pass = tooth_pass(&g, &model.table, &lub, p.nominal_speed, g.normal_load(torque), &opts, &[]).unwrap();
                pass_time += w0.elapsed().as_secs_f64();
                ts += pass.steps;
                tn += pass.newton_iterations;
                tk += pass.krylov_iterations;
                damping::fill_table(&mut model.table, &g, &pass);
                let modal = ModalData::from_model(&model, &p);
                let st = damping::cycle_stats(&model.table, |q| modal.zeta(DampingModel::EhlFull, q));
                writeln!(out, "{rpm} {torque} {oil} {:.10e} {:.10e} {:.10e} {:.10e} {:.10e}", st.mean, st.harmonics[0], st.harmonics[1], st.harmonics[2], st.max).unwrap();
            }
        }
    }
    println!("27 passes: {ts} steps, {tn} Newton, {tk} GMRES, pass time {pass_time:.3} s");
}
