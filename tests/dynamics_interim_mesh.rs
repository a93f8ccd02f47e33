//! The INTERIM `mesh_model::build` (standard involute formulas + ISO 6336-1
//! method B) against VALIDATION.md secs. 1 and 2 for the example pair.

use gearpair::mesh_model::build;
use gearpair::params::ModelParameters;

fn close(name: &str, got: f64, want: f64, rel: f64) {
    assert!(
        ((got - want) / want).abs() <= rel,
        "{name}: got {got}, expected {want} (relative tolerance {rel})"
    );
}

#[test]
fn example_pair_geometry_matches_validation_sec1() {
    let m = build(&ModelParameters::default()).unwrap();
    // VALIDATION.md sec. 1 values are printed to 5 significant digits: 1e-4.
    close("base radius", m.base_radius1, 70.4769e-3, 1e-4);
    close("T1T2", m.line_of_action_length, 51.303e-3, 1e-4);
    close("base pitch", m.base_pitch, 8.8564e-3, 1e-4);
    close("contact ratio", m.contact_ratio, 1.7547, 1e-4);
    close("SAP", m.sap_position, 17.882e-3, 1e-4);
    // "about 136 um" (notes sec. 1: j_n = 0.1360 mm): 0.5 %.
    close("backlash", m.backlash, 136.0e-6, 5e-3);
    // Hertz at the pitch point, 300 N m: 775.1 MPa (printed to 4 digits).
    close(
        "pitch Hertz pressure",
        m.pitch_hertz_pressure,
        775.1e6,
        2e-4,
    );
    // m_e = 0.776 kg (notes sec. 7 / params test), printed to 3 digits.
    close("equivalent mass", m.equivalent_mass, 0.776, 2e-3);
}

#[test]
fn iso_stiffness_matches_validation_sec2() {
    let m = build(&ModelParameters::default()).unwrap();
    let b = 20.0e-3;
    // VALIDATION.md sec. 2: c' = 11.05 N/(mm um) with the 1.667 m dedendum,
    // i.e. k_single = 11.05e9 * b; double-contact zone 2 c' (the interim
    // model); mean = c'(1 + (eps - 1)) exactly for this piecewise-constant k.
    let k_single = 11.05e9 * b;
    let (kmin, kmax) = m
        .table
        .knots()
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), (_, p)| {
            (lo.min(p.stiffness), hi.max(p.stiffness))
        });
    close("single-pair stiffness", kmin, k_single, 1e-3);
    close("double-pair stiffness", kmax, 2.0 * k_single, 1e-3);
    close(
        "mean stiffness",
        m.mean_stiffness,
        k_single * m.contact_ratio,
        1e-3,
    );
    // Two-pair zone width (eps - 1) p_b: the jump sits there.
    let jumps: Vec<f64> = m
        .table
        .knots()
        .collect::<Vec<_>>()
        .windows(2)
        .filter(|w| w[0].0 == w[1].0)
        .map(|w| w[0].0)
        .collect();
    assert_eq!(jumps.len(), 1);
    close(
        "LPSTC phase",
        jumps[0],
        (m.contact_ratio - 1.0) * m.base_pitch,
        1e-12,
    );
}

#[test]
fn rejects_non_meshing_geometry() {
    let mut p = ModelParameters::default();
    p.outside_diameter1 = 150.5e-3; // tip barely above pitch: contact ratio < 1
    let err = build(&p).unwrap_err();
    assert!(err.0.contains("contact ratio"), "{}", err.0);
    let mut p = ModelParameters::default();
    p.center_distance = 0.1;
    assert!(build(&p).unwrap_err().0.contains("centerDistance"));
}
