use gearpair::gear::{self, GearPair};
use gearpair::lubricant::Lubricant;
use gearpair::mesh::damping::{self, PassOptions};
use gearpair::mesh::pipeline;
use gearpair::model::params::ModelParameters;
use std::sync::Mutex;

fn rpm(x: f64) -> f64 {
    x * std::f64::consts::PI / 30.0
}

fn lin(lo: f64, hi: f64, n: usize, log: bool) -> Vec<f64> {
    (0..n)
        .map(|k| {
            let f = k as f64 / (n - 1) as f64;
            if log {
                lo * (hi / lo).powf(f)
            } else {
                lo + f * (hi - lo)
            }
        })
        .collect()
}

fn main() {
    let which: Vec<String> = std::env::args().skip(1).collect();
    let base = ModelParameters::default();
    let stage1 = ModelParameters {
        z1: 25,
        z2: 50,
        module: 3e-3,
        center_distance: 0.1125,
        outside_diameter1: 0.081,
        outside_diameter2: 0.156,
        root_diameter1: 0.0675,
        root_diameter2: 0.1425,
        nominal_speed: rpm(2000.0),
        nominal_torque: 300.0,
        ..base.clone()
    };
    let stage2 = ModelParameters {
        z1: 30,
        z2: 60,
        module: 3e-3,
        center_distance: 0.135,
        outside_diameter1: 0.096,
        outside_diameter2: 0.186,
        root_diameter1: 0.0825,
        root_diameter2: 0.1725,
        nominal_speed: rpm(1000.0),
        nominal_torque: 600.0,
        ..base.clone()
    };
    let pairs = [
        ("example", base.clone()),
        ("stage1", stage1),
        ("stage2", stage2),
    ];
    for (name, p) in pairs.iter() {
        if !which.is_empty() && !which.iter().any(|w| w == name) {
            continue;
        }
        if let Ok(node) = std::env::var("NODE") {
            let v: Vec<f64> = node.split(',').map(|x| x.parse().unwrap()).collect();
            let g = GearPair::new(p).unwrap();
            let table =
                gear::load_distribution::build_mesh_table(&g, p, v[1], p.mesh_samples).unwrap();
            let lub = Lubricant::from_params(&ModelParameters {
                oil_temperature: v[2] + 273.15,
                ..p.clone()
            })
            .unwrap();
            for s in [g.sap, g.lpstc, g.pitch_point, g.hpstc, g.pinion_tip] {
                for side in [damping::Side::Left, damping::Side::Right] {
                    let w = damping::pair_load(&g, &table, s, side);
                    let (u1, u2) = g.surface_speeds(s, rpm(v[0]));
                    let c = gearpair::ehl::ContactConditions {
                        load_per_length: w.max(1.0) / g.face_width,
                        reduced_radius: g.reduced_radius(s),
                        surface_speed1: u1,
                        surface_speed2: u2,
                        e_prime: g.contact_modulus(),
                    };
                    let d = gearpair::ehl::film_formulas::DimensionlessGroups::new(
                        &c,
                        lub.eta0,
                        lub.film_pressure_viscosity(),
                    );
                    println!(
                        "s {:.3} {:?} W {:.0} M {:.2} L {:.2} b {:.1} um srr {:.2}",
                        s * 1e3,
                        side,
                        w,
                        d.moes_m,
                        d.moes_l,
                        c.hertz_half_width() * 1e6,
                        (u1 - u2) / c.rolling_speed()
                    );
                }
            }
            if std::env::var("STEADY").is_ok() {
                let s = g.sap;
                let w = damping::pair_load(&g, &table, s, damping::Side::Right);
                let (u1, u2) = g.surface_speeds(s, rpm(v[0]));
                let c = gearpair::ehl::ContactConditions {
                    load_per_length: w / g.face_width,
                    reduced_radius: g.reduced_radius(s),
                    surface_speed1: u1,
                    surface_speed2: u2,
                    e_prime: g.contact_modulus(),
                };
                for n in [33usize, 49, 57, 65, 97, 129, 257, 513] {
                    let o = gearpair::ehl::EhlOptions {
                        nodes: n,
                        residual_tolerance: 1e-4,
                        load_tolerance: 1e-6,
                        ..Default::default()
                    };
                    match gearpair::ehl::solve_steady(&lub, &c, &o) {
                        Ok(sol) => println!(
                            "steady n {n}: hc {:.4e} hmin {:.4e} it {}",
                            sol.central_film, sol.min_film, sol.iterations
                        ),
                        Err(e) => println!("steady n {n}: {e:?}"),
                    }
                }
            }
            let nodes: usize = std::env::var("NODES")
                .map(|v| v.parse().unwrap())
                .unwrap_or(129);
            let po = PassOptions {
                ehl: PassOptions::ehl_options(nodes),
                ..PassOptions::default()
            };
            let r = damping::tooth_pass(&g, &table, &lub, rpm(v[0]), g.normal_load(v[1]), &po, &[]);
            match r {
                Ok(tp) => println!(
                    "ok steps {} newton {} maxit {}",
                    tp.steps, tp.newton_iterations, tp.max_iterations
                ),
                Err(e) => println!("FAIL {e} {:?}", std::error::Error::source(&e)),
            }
            continue;
        }
        let r = pipeline::map_range(p).unwrap();
        if std::env::var("GRIDS").is_ok() {
            let g = GearPair::new(p).unwrap();
            for &w in &lin(r.speed.0, r.speed.1, 4, true) {
                for &t in &lin(r.torque.0, r.torque.1, 7, true) {
                    for &th in &lin(r.oil_temperature.0, r.oil_temperature.1, 5, false) {
                        let table =
                            gear::load_distribution::build_mesh_table(&g, p, t, p.mesh_samples)
                                .unwrap();
                        let lub = Lubricant::from_params(&ModelParameters {
                            oil_temperature: th,
                            ..p.clone()
                        })
                        .unwrap();
                        let floor = 0.01 * g.normal_load(t);
                        let iv = damping::loaded_intervals(&g, &table, floor);
                        let n = damping::pass_nodes(
                            &g,
                            &table,
                            &lub,
                            w,
                            floor,
                            iv[0],
                            &PassOptions::default(),
                        );
                        let inlet = -2.5;
                        println!(
                            "grid {:6.0} rpm {:7.1} Nm {:5.1} C nodes {n} inlet {inlet:.2}",
                            w / rpm(1.0),
                            t,
                            th - 273.15
                        );
                    }
                }
            }
            continue;
        }
        let speeds = lin(r.speed.0, r.speed.1, 4, true);
        let torques = lin(r.torque.0, r.torque.1, 7, true);
        let temps = lin(r.oil_temperature.0, r.oil_temperature.1, 5, false);
        let g = GearPair::new(p).unwrap();
        let mut nodes: Vec<(f64, f64, f64)> = Vec::new();
        for &w in &speeds {
            for &t in &torques {
                for &th in &temps {
                    nodes.push((w, t, th));
                }
            }
        }
        let next = std::sync::atomic::AtomicUsize::new(0);
        let out = Mutex::new(Vec::new());
        std::thread::scope(|sc| {
            for _ in 0..2 {
                sc.spawn(|| loop {
            let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            if i >= nodes.len() { break; }
            let (w, t, th) = nodes[i];
            let table = gear::load_distribution::build_mesh_table(&g, p, t, p.mesh_samples).unwrap();
            let lub = Lubricant::from_params(&ModelParameters { oil_temperature: th, ..p.clone() }).unwrap();
            let r = damping::tooth_pass(&g, &table, &lub, w, g.normal_load(t), &PassOptions::default(), &[]);
            let line = match r {
                Ok(tp) => format!("ok   {:6.0} rpm {:7.1} Nm {:5.1} C steps {} newton {} maxit {} nodes {} splits {} lifts {} euler {} refine {} res {:.1e} lerr {:.1e}", w/rpm(1.0), t, th-273.15, tp.steps, tp.newton_iterations, tp.max_iterations, tp.nodes, tp.step_splits, tp.feasibility_lifts, tp.euler_fallbacks, tp.refinements, tp.max_residual, tp.max_load_error),
                Err(e) => format!("FAIL {:6.0} rpm {:7.1} Nm {:5.1} C {e} {:?}", w/rpm(1.0), t, th-273.15, std::error::Error::source(&e)),
            };
            out.lock().unwrap().push((i, line));
        });
            }
        });
        let mut v = out.into_inner().unwrap();
        v.sort();
        let fails = v.iter().filter(|(_, l)| l.starts_with("FAIL")).count();
        println!(
            "== {name}: {} nodes, {} fail; sap {:.3} lpstc {:.3} pitch {:.3} hpstc {:.3} tip {:.3}",
            v.len(),
            fails,
            g.sap * 1e3,
            g.lpstc * 1e3,
            g.pitch_point * 1e3,
            g.hpstc * 1e3,
            g.pinion_tip * 1e3
        );
        for (_, l) in &v {
            if l.starts_with("FAIL")
                || std::env::var("ALL").is_ok()
                || (l.contains("splits") && !l.contains("splits 0 lifts 0 euler 0 refine 0"))
                || (l.contains("nodes") && !l.contains("nodes 129"))
            {
                println!("{l}");
            }
        }
    }
}
