//! The steady EHL solver over the Moes plane (docs/ehl_convergence.md): at
//! every (M, L) of a grid, M = 1..1e4 and L = 1..25, one incompressible
//! Barus contact solved twice,
//!
//! - on the default domain and grid (-2.5..1.5 Hertz half-widths, 257
//!   nodes), and
//! - on the domain and grid `ehl::resolution` asks for: the inlet at least
//!   `INLET_FILM_LENGTHS` sqrt(2 R h_c) upstream, the nodes doubled from 257
//!   until the expected film error `film_grid_error` is within
//!   `FILM_ERROR_TARGET` (at most `MAX_NODES`),
//!
//! each against Moes' central film formula (Venner and Lubrecht 2000,
//! `film_formulas::moes_central`). Moes' formula is itself a fit to
//! numerical solutions with a stated accuracy of a few percent, so the
//! ratio measures both: the chart shows where the solver converges and how
//! far it is from the formula.
//!
//! Run: `cargo run --release --example moes_chart > docs/moes_plane.csv`
//! (CSV on stdout, one line per point; the markdown tables of
//! docs/ehl_convergence.md on stderr), then
//! `.venv/bin/python examples/moes_chart.py` draws docs/moes_plane.png.

use gearpair::ehl::film_formulas::moes_central_film;
use gearpair::ehl::resolution::steady_options;
use gearpair::ehl::{ContactConditions, EhlOptions, solve_steady};
use gearpair::lubricant::Lubricant;
use std::time::Instant;

/// Moes load parameters M and material parameters L of the chart.
const M: [f64; 9] = [1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0, 3000.0, 10000.0];
const L: [f64; 6] = [1.0, 2.5, 5.0, 10.0, 15.0, 25.0];

/// Expected relative film error of the resolved grid (`film_grid_error`).
const FILM_ERROR_TARGET: f64 = 0.02;
/// Largest resolved grid.
const MAX_NODES: usize = 4097;

/// A Barus contact at Moes (M, L), as in tests/ehl_steady.rs: U = 1e-11,
/// W = M sqrt(2U), G = L (2U)^(-1/4), R = 20 mm, E' = 226.4 GPa,
/// eta0 = 0.04 Pa s.
fn moes_case(m: f64, l: f64) -> (Lubricant, ContactConditions, f64, f64) {
    let (r, ep, eta0, two_u): (f64, f64, f64, f64) = (0.02, 226.4e9, 0.04, 2.0e-11);
    let u_r = two_u / 2.0 * ep * r / eta0;
    let w = m * two_u.sqrt() * ep * r;
    let alpha = l * two_u.powf(-0.25) / ep;
    let lub = Lubricant::barus(eta0, 850.0, alpha, 5e6).expect("a Barus fluid");
    (
        lub,
        ContactConditions::from_rolling_sliding(w, r, u_r, 0.0, ep),
        eta0,
        alpha,
    )
}

/// The resolved options of `c` (module docs) and the expected film error.
fn resolved(c: &ContactConditions, lub: &Lubricant) -> (EhlOptions, f64) {
    let base = EhlOptions {
        compressible: false,
        ..EhlOptions::default()
    };
    steady_options(c, lub, &base, FILM_ERROR_TARGET, MAX_NODES)
}

/// One solve: (converged, h_c/Moes, residual, load error, iterations, s).
fn run(
    lub: &Lubricant,
    c: &ContactConditions,
    o: &EhlOptions,
    moes: f64,
) -> (bool, f64, f64, f64, usize, f64) {
    let t = Instant::now();
    match solve_steady(lub, c, o) {
        Ok(s) => (
            true,
            s.central_film / moes,
            s.residual,
            s.load_error,
            s.iterations,
            t.elapsed().as_secs_f64(),
        ),
        Err(_) => (
            false,
            f64::NAN,
            f64::NAN,
            f64::NAN,
            0,
            t.elapsed().as_secs_f64(),
        ),
    }
}

fn main() {
    println!(
        "M,L,default_converged,default_ratio,nodes,inlet,expected_error,converged,ratio,residual,load_error,iterations,seconds"
    );
    let mut default_table = Vec::new();
    let mut resolved_table = Vec::new();
    for m in M {
        let mut drow = Vec::new();
        let mut rrow = Vec::new();
        for l in L {
            let (lub, c, eta0, alpha) = moes_case(m, l);
            let moes = moes_central_film(&c, eta0, alpha);
            let default = EhlOptions {
                compressible: false,
                ..EhlOptions::default()
            };
            let d = run(&lub, &c, &default, moes);
            let (o, expected) = resolved(&c, &lub);
            let r = run(&lub, &c, &o, moes);
            println!(
                "{m},{l},{},{:.5},{},{:.3},{:.4},{},{:.5},{:.3e},{:.3e},{},{:.2}",
                d.0, d.1, o.nodes, o.inlet, expected, r.0, r.1, r.2, r.3, r.4, r.5
            );
            let cell = |x: &(bool, f64, f64, f64, usize, f64)| {
                if x.0 {
                    format!("{:.3}", x.1)
                } else {
                    "fails".to_string()
                }
            };
            drow.push(cell(&d));
            rrow.push(format!("{} ({})", cell(&r), o.nodes));
            eprintln!(
                "M {m} L {l}: default {} resolved {} N {} t {:.2}",
                cell(&d),
                cell(&r),
                o.nodes,
                r.5
            );
        }
        default_table.push((m, drow));
        resolved_table.push((m, rrow));
    }
    for (title, table) in [
        (
            "default grid (257 nodes, -2.5..1.5 b): h_c/Moes",
            &default_table,
        ),
        ("resolved grid (nodes): h_c/Moes", &resolved_table),
    ] {
        eprintln!("\n{title}\n");
        let head: Vec<String> = L.iter().map(|l| format!("L = {l}")).collect();
        eprintln!("| M | {} |", head.join(" | "));
        eprintln!("|---:|{}", "---:|".repeat(L.len()));
        for (m, row) in table {
            eprintln!("| {m} | {} |", row.join(" | "));
        }
    }
}
