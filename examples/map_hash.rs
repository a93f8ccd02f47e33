//! scratch: hash of the example map's interpolated tables (bit-identity check)
use gearpair::mesh::operating_map::OperatingPoint;
use gearpair::mesh::pipeline;
use gearpair::model::params::ModelParameters;
use std::hash::{Hash, Hasher};
fn main() {
    let p = ModelParameters::default();
    let t = std::time::Instant::now();
    let map = pipeline::build_map(&p).unwrap();
    let el = t.elapsed().as_secs_f64();
    let mut h = std::collections::hash_map::DefaultHasher::new();
    for w in [52.36, 100.0, 209.4, 300.0, 418.9] {
        for tq in [50.0, 120.0, 300.0, 450.0] {
            for th in [298.15, 310.0, 323.15, 348.15] {
                let (tb, _) = map.table_at(&OperatingPoint {
                    speed: w,
                    torque: tq,
                    oil_temperature: th,
                });
                format!("{:?}", tb.knots().collect::<Vec<_>>()).hash(&mut h);
            }
        }
    }
    println!(
        "hash {:x} steps {} passes {} {:.2}s",
        h.finish(),
        map.steps,
        map.passes,
        el
    );
}
