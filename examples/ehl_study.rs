//! scratch: grid and inlet studies of the steady solver on the Moes plane
use gearpair::ehl::film_formulas::*;
use gearpair::ehl::*;
use gearpair::lubricant::Lubricant;

fn moes_case(m: f64, l: f64) -> (Lubricant, ContactConditions, f64, f64) {
    let (r, ep, eta0, two_u): (f64, f64, f64, f64) = (0.02, 226.4e9, 0.04, 2.0e-11);
    let u_r = two_u / 2.0 * ep * r / eta0;
    let w = m * two_u.sqrt() * ep * r;
    let alpha = l * two_u.powf(-0.25) / ep;
    let lub = Lubricant::barus(eta0, 850.0, alpha, 5e6).unwrap();
    (
        lub,
        ContactConditions::from_rolling_sliding(w, r, u_r, 0.0, ep),
        eta0,
        alpha,
    )
}

fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().unwrap())
        .collect();
    let (m, l) = (args[0], args[1]);
    let inlets: Vec<f64> = if args.len() > 2 {
        vec![args[2]]
    } else {
        vec![-2.5]
    };
    let (lub, c, eta0, alpha) = moes_case(m, l);
    let moes = moes_central_film(&c, eta0, alpha);
    let b = c.hertz_half_width();
    let r = c.reduced_radius;
    println!(
        "M {m} L {l} moes hc {:.4e} b {:.3e} sqrt(2Rh)/b {:.3} alpha*ph {:.1}",
        moes,
        b,
        (2.0 * r * moes).sqrt() / b,
        alpha * c.hertz_pressure()
    );
    for inlet in inlets {
        for n in [65usize, 97, 129, 193, 257, 385, 513, 769, 1025, 2049, 4097] {
            if std::env::var("MAXN").map_or(false, |v| n > v.parse::<usize>().unwrap()) {
                continue;
            }
            let o = EhlOptions {
                nodes: n,
                inlet,
                compressible: false,
                ..Default::default()
            };
            let dx = (o.outlet - inlet) * b / (n - 1) as f64;
            let t = std::time::Instant::now();
            match solve_steady(&lub, &c, &o) {
                Ok(s) => println!(
                    "inlet {inlet} n {n:5} dx/b {:.4} hc/moes {:.4} hmin/hc {:.3} it {} t {:.3}s  C_est(dx^2/(R h)) {:.3e}",
                    dx / b,
                    s.central_film / moes,
                    s.min_film / s.central_film,
                    s.iterations,
                    t.elapsed().as_secs_f64(),
                    dx * dx / (r * moes)
                ),
                Err(e) => println!(
                    "inlet {inlet} n {n:5} dx/b {:.4} FAIL {e:?} t {:.3}s  dx^2/(R h) {:.3e}",
                    dx / b,
                    t.elapsed().as_secs_f64(),
                    dx * dx / (r * moes)
                ),
            }
        }
    }
}
