//! Tooth-pair stiffness, load distribution and the mesh table of the
//! example pair: docs/validation.md sec. 2, docs/model.md
//! sec. 5, and the properties of a load distribution (docs/load_distribution.md).
//!
//! Tests whose oracle is the simple PEM (independent pairs, linear Hertz:
//! the notes' numbers, exact linearity in torque, closed forms of L1) run
//! on `StiffnessModel::SimplePotentialEnergy` (`setup_simple`); the
//! refined PEM, the FMU default, is checked against the FE reference in
//! tests/gear_stiffness_fe.rs. Structural properties run on both.

use gearpair::gear::{
    ComplianceTable, GearPair, PlaneState, PotentialEnergyModel, build_mesh_table, iso6336,
    mean_mesh_stiffness, mesh_model_from_gear, share_load_table, summarize,
};
use gearpair::model::mesh_table::MeshTable;
use gearpair::model::params::{ModelParameters, Relief, ReliefShape, StiffnessModel};

const MM: f64 = 1.0e-3;
const UM: f64 = 1.0e-6;
/// 1 N/(mm um) = 1e9 N/m per m of face width.
const N_PER_MM_UM: f64 = 1.0e9;
/// Samples of the default table (params.mesh_samples).
const SAMPLES: usize = 400;

fn setup() -> (ModelParameters, GearPair) {
    let p = ModelParameters::default();
    let g = GearPair::new(&p).unwrap();
    (p, g)
}

/// The simple PEM variant (radial flank, Yang-Sun Hertz, no coupling).
fn setup_simple() -> (ModelParameters, GearPair) {
    let (p, g) = setup();
    (
        ModelParameters {
            stiffness_model: StiffnessModel::SimplePotentialEnergy,
            ..p
        },
        g,
    )
}

/// Stiffness per face width in N/(mm um).
fn per_width(g: &GearPair, k: f64) -> f64 {
    k / g.face_width / N_PER_MM_UM
}

/// 10 um linear tip relief on both gears starting at the HPSTC (pinion) /
/// LPSTC (gear) roll angle, i.e. covering exactly the double-contact zones.
fn tip_relieved(
    p: &ModelParameters,
    g: &GearPair,
    amount: f64,
    shape: ReliefShape,
) -> ModelParameters {
    ModelParameters {
        tip_relief1: Relief {
            amount,
            start_roll_angle: g.pinion_roll_angle(g.hpstc),
            shape,
        },
        tip_relief2: Relief {
            amount,
            start_roll_angle: g.gear_roll_angle(g.lpstc),
            shape,
        },
        ..p.clone()
    }
}

/// ISO 6336-1 method B numbers of docs/validation.md sec. 2 (computed
/// independently, 2 decimals): c'_th = 18.02; with this gear's 5 mm
/// (1.667 m) dedendum C_B = 0.767, c' = 11.05, c_gamma_alpha = 17.31; with
/// the basic-rack 1.25 m dedendum (d_f = 142.5 mm) C_B = 0.975, c' = 14.05,
/// c_gamma_alpha = 22.01 N/(mm um). Tolerance 0.01 (the rounding).
#[test]
fn iso6336_method_b_matches_notes() {
    let (p, g) = setup();
    let iso = iso6336(&g);
    let close = |v: f64, e: f64| {
        assert!(
            (v / N_PER_MM_UM - e).abs() <= 0.01,
            "{} vs {e}",
            v / N_PER_MM_UM
        )
    };
    close(iso.theoretical_single, 18.02);
    assert!(
        (iso.basic_rack_factor - 0.767).abs() <= 0.001,
        "C_B = {}",
        iso.basic_rack_factor
    );
    close(iso.single, 11.05);
    close(iso.mesh, 17.31);
    let std_rack = GearPair::new(&ModelParameters {
        root_diameter1: 142.5 * MM,
        root_diameter2: 142.5 * MM,
        ..p
    })
    .unwrap();
    let iso = iso6336(&std_rack);
    assert!((iso.basic_rack_factor - 0.975).abs() <= 0.001);
    close(iso.single, 14.05);
    close(iso.mesh, 22.01);
}

/// The PEM implementation against the "simple PEM" of docs/validation.md sec. 2 (radial
/// flank, theta_f = theta_b, plane stress, Sainsot, Yang-Sun Hertz,
/// computed independently): pair maximum 9.01 N/(mm um) with a 50 mm
/// bore, 8.29 / 9.79 with a 40 / 70 mm bore. Same formulas, so the
/// tolerance 0.3 % only covers that table's 3-digit rounding.
#[test]
fn plane_stress_pem_matches_notes() {
    let (p, _) = setup();
    for (bore, expected) in [(50.0, 9.01), (40.0, 8.29), (70.0, 9.79)] {
        let g = GearPair::new(&ModelParameters {
            bore_diameter1: bore * MM,
            bore_diameter2: bore * MM,
            ..p.clone()
        })
        .unwrap();
        let pem = PotentialEnergyModel::with_plane_state(&g, PlaneState::Stress);
        let max = (0..=200)
            .map(|i| g.sap + g.path_length() * i as f64 / 200.0)
            .map(|s| 1.0 / pem.pair(&g, s).total())
            .fold(0.0, f64::max);
        let k = per_width(&g, max);
        assert!(
            (k / expected - 1.0).abs() <= 3e-3,
            "bore {bore}: {k} vs {expected}"
        );
    }
}

/// Yang-Sun Hertz stiffness k_h = pi E L / (4 (1 - nu^2)) = 3.57e9 N/m
/// (docs/validation.md sec. 2, 3 digits), and the compliance split there (PEM:
/// fillet ~60 %, shear ~20 %, bending 10-20 %, Hertz ~5 %; stated as
/// approximate, so checked as bands of +-10 points / 4-6 % for Hertz).
#[test]
fn compliance_split_matches_notes() {
    let (_, g) = setup();
    let pem = PotentialEnergyModel::new(&g);
    let c = pem.pair(&g, g.pitch_point);
    assert!(
        (1.0 / c.hertz / 3.57e9 - 1.0).abs() < 2e-3,
        "k_h = {}",
        1.0 / c.hertz
    );
    let t = c.total();
    let fillet = (c.pinion.fillet + c.gear.fillet) / t;
    let shear = (c.pinion.shear + c.gear.shear) / t;
    let bending = (c.pinion.bending + c.gear.bending) / t;
    assert!((0.5..=0.7).contains(&fillet), "fillet {fillet}");
    assert!((0.1..=0.3).contains(&shear), "shear {shear}");
    assert!((0.05..=0.25).contains(&bending), "bending {bending}");
    assert!(
        (0.04..=0.06).contains(&(c.hertz / t)),
        "Hertz {}",
        c.hertz / t
    );
}

/// Mean mesh stiffness inside the docs/validation.md sec. 2 band for PEM
/// variants, 13-20 N/(mm um). Our PEM (radial root flank, plane strain,
/// 50 mm bore) gives about 15.2, 12 % below ISO's c_gamma_alpha = 17.3:
/// the radial flank below the base circle is the thinnest root of the
/// variants in docs/validation.md sec. 2 (the rack-fillet variant of ROSS gives 18.5 with this root), and
/// ISO's c' is an empirical fit for gears with a standard 1.25 m dedendum
/// corrected by C_B, not a computation of this tooth shape. Both are inside
/// the +-25 % spread of stiffness models (docs/validation.md sec. 2).
#[test]
fn mean_mesh_stiffness_in_validation_band() {
    let (p, g) = setup_simple();
    let t = build_mesh_table(&g, &p, p.nominal_torque, SAMPLES).unwrap();
    let km = per_width(&g, mean_mesh_stiffness(&t));
    assert!((13.0..=20.0).contains(&km), "k_m = {km} N/(mm um)");
    let iso = per_width(&g, iso6336(&g).mesh * g.face_width);
    assert!((km / iso - 1.0).abs() < 0.25, "PEM {km} vs ISO {iso}");
}

/// k_max / k_min near 1.8 for unmodified teeth (docs/validation.md sec. 2; the
/// PEM variants there): checked within 5 %.
#[test]
fn stiffness_ratio_near_1_8() {
    let (p, g) = setup_simple();
    let s = summarize(&build_mesh_table(&g, &p, p.nominal_torque, SAMPLES).unwrap());
    let ratio = s.max_stiffness / s.min_stiffness;
    assert!((ratio / 1.8 - 1.0).abs() < 0.05, "k_max/k_min = {ratio}");
}

fn check_sum(t: &MeshTable, w: f64) {
    for (x, m) in t.knots() {
        let sum: f64 = m.pairs.iter().map(|q| q.load).sum();
        assert!(
            (sum / w - 1.0).abs() < 1e-12,
            "phase {x}: sum {sum} vs W {w}"
        );
        assert!(m.pairs.iter().all(|q| q.load >= 0.0));
        assert!(m.pairs.iter().all(|q| q.in_contact || q.load == 0.0));
    }
}

/// sum_n W_n = W = T1 / r_b1 at every knot (L1), with and without relief
/// and pitch error (exact up to rounding: 1e-12).
#[test]
fn load_shares_sum_to_total_load() {
    let (p, g) = setup();
    let w = g.normal_load(p.nominal_torque);
    check_sum(
        &build_mesh_table(&g, &p, p.nominal_torque, SAMPLES).unwrap(),
        w,
    );
    let relieved = tip_relieved(&p, &g, 10.0 * UM, ReliefShape::Parabolic);
    check_sum(
        &build_mesh_table(&g, &relieved, p.nominal_torque, SAMPLES).unwrap(),
        w,
    );
    let pitch = ModelParameters {
        pitch_error1: 5.0 * UM,
        pitch_error2: -3.0 * UM,
        ..relieved
    };
    check_sum(
        &build_mesh_table(&g, &pitch, p.nominal_torque, SAMPLES).unwrap(),
        w,
    );
}

/// Profile slope error (M5) on the pinion, f_H = 10 um (+ = more material
/// at the tip). Oracle: the definition, with the pinion roll angle
/// theta_1 = s / r_b1 linear in s, so the pair separation is
/// e_n = -f_H (s_n - s_mid) / (s_E - s_A), s_mid = (s_A + s_E)/2, and
/// e = min_n e_n (L2). In the single-pair zone (phase/p_b in (eps - 1, 1))
/// the only pair is slot 0 at s = s_A + phase: e follows that linear ramp,
/// and the pair carries W alone, so k = k_pair(s) equals the error-free
/// table's k there. Tolerances: 1e-18 m on e (rounding of 10 um times
/// ~1e-16); 1e-12 relative on k (same stiffness, rounding only).
#[test]
fn profile_slope_error_ramps_the_ste_linearly() {
    let (p, g) = setup();
    let f = 10.0 * UM;
    let q = ModelParameters {
        profile_slope_error1: f,
        ..p.clone()
    };
    let t = build_mesh_table(&g, &q, q.nominal_torque, SAMPLES).unwrap();
    let plain = build_mesh_table(&g, &p, p.nominal_torque, SAMPLES).unwrap();
    let s_mid = 0.5 * (g.sap + g.pinion_tip);
    let ramp = |s: f64| -f * (s - s_mid) / (g.pinion_tip - g.sap);
    let pb = g.base_pitch;
    let mut single = 0;
    for (x, m) in t.knots() {
        let e_min = m
            .pairs
            .iter()
            .filter(|n| n.in_contact)
            .map(|n| ramp(n.position))
            .fold(f64::INFINITY, f64::min);
        assert!(
            (m.ste - e_min).abs() < 1e-18,
            "phase {x}: e {} vs {e_min}",
            m.ste
        );
        let u = x / pb;
        if u > g.contact_ratio - 1.0 + 1e-6 && u < 1.0 - 1e-6 {
            single += 1;
            assert_eq!(m.pair_count(), 1, "phase {x}");
            let expected = ramp(g.sap + x);
            assert!(
                (m.ste - expected).abs() < 1e-18,
                "phase {x}: e {} vs ramp {expected}",
                m.ste
            );
            let k0 = plain.eval(x).stiffness;
            assert!((m.stiffness / k0 - 1.0).abs() < 1e-12, "phase {x}");
        }
    }
    assert!(single > 10, "{single} knots in the single-pair zone");
    // The ramp spans f_H over the path: +f/2 at the SAP, -f/2 at the tip.
    assert!((ramp(g.sap) - 0.5 * f).abs() < 1e-18);
    // Loads sum to W and k > 0 with slope errors on both gears (L1, L3).
    let both = ModelParameters {
        profile_slope_error1: f,
        profile_slope_error2: -0.4 * f,
        ..p.clone()
    };
    let t2 = build_mesh_table(&g, &both, p.nominal_torque, SAMPLES).unwrap();
    check_sum(&t2, g.normal_load(p.nominal_torque));
    check_sum(&t, g.normal_load(p.nominal_torque));
    assert!(
        t2.knots()
            .all(|(_, m)| m.stiffness > 0.0 && m.stiffness.is_finite())
    );
    assert_ne!(t2, plain);
}

/// Periodicity with p_b: the table, evaluated at its knots over two mesh
/// cycles (phase x and x + p_b), equals an independent evaluation that
/// places the teeth physically (every pair at s = s_A + x - i p_b inside
/// [s_A, s_E], for any integer i) and solves (L1) directly. At the knots
/// the table holds exact values, so they agree to rounding (1e-9
/// relative); the jump knots and the wrap, where only one-sided limits
/// exist, are skipped.
#[test]
fn stiffness_is_periodic_with_base_pitch() {
    for (p, g) in [setup(), setup_simple()] {
        let t = build_mesh_table(&g, &p, p.nominal_torque, SAMPLES).unwrap();
        let c = ComplianceTable::new(&g, p.stiffness_model);
        let w = g.normal_load(p.nominal_torque);
        let knots: Vec<f64> = t.knots().map(|(x, _)| x).collect();
        for cycle in 0..2 {
            for &x0 in &knots {
                if x0 <= 0.0 || x0 >= g.base_pitch || knots.iter().filter(|&&y| y == x0).count() > 1
                {
                    continue; // skip the jump knots and the wrap, where one-sided limits differ
                }
                let x = x0 + cycle as f64 * g.base_pitch;
                let (s, slots): (Vec<f64>, Vec<usize>) = (-3i32..=3)
                    .map(|i| (g.sap + x - i as f64 * g.base_pitch, (i + 3) as usize))
                    .filter(|&(s, _)| s >= g.sap && s <= g.pinion_tip)
                    .unzip();
                let direct = share_load_table(&c, &s, &slots, &vec![0.0; s.len()], w).sharing;
                let table = t.eval(x);
                assert!(
                    (table.stiffness / direct.stiffness - 1.0).abs() < 1e-9,
                    "{:?} phase {x}: table {} vs direct {}",
                    p.stiffness_model,
                    table.stiffness,
                    direct.stiffness
                );
            }
        }
    }
}

/// Unmodified teeth: exactly one pair, carrying all of W, for contact
/// positions strictly between LPSTC and HPSTC (phases ((eps-1) p_b, p_b)),
/// two pairs sharing it elsewhere; the jump at (eps - 1) p_b is two knots.
#[test]
fn single_pair_zone_carries_everything() {
    let (p, g) = setup();
    let t = build_mesh_table(&g, &p, p.nominal_torque, SAMPLES).unwrap();
    let w = g.normal_load(p.nominal_torque);
    let jump = (g.contact_ratio - 1.0) * g.base_pitch;
    let at_jump = t.knots().filter(|(x, _)| (x - jump).abs() < 1e-15).count();
    assert_eq!(at_jump, 2, "the LPSTC/HPSTC jump must be a duplicate knot");
    let mut singles = 0;
    for (x, m) in t.knots() {
        if x > jump && x < g.base_pitch {
            singles += 1;
            assert_eq!(m.pair_count(), 1, "phase {x}");
            let s = m.pairs[0].position;
            assert!(s > g.lpstc && s < g.hpstc, "single pair at {s}");
            assert!((m.pairs[0].load / w - 1.0).abs() < 1e-12);
        } else if x < jump {
            assert_eq!(m.pair_count(), 2, "phase {x}");
            assert!(m.pairs[0].load > 0.0 && m.pairs[1].load > 0.0);
            assert!(m.pairs[0].load < w && m.pairs[1].load < w);
        }
    }
    // The single zone is (2 - eps) p_b = 2.173 mm wide (docs/validation.md sec. 1): the
    // share of knots in it matches the share of the cycle (uniform grid).
    let expected = (2.0 - g.contact_ratio) * SAMPLES as f64;
    assert!(
        (singles as f64 - expected).abs() <= 2.0,
        "{singles} vs {expected}"
    );
    // And the load-per-pair jump at the corner: left limit shares, right limit carries all.
    let corner: Vec<_> = t
        .knots()
        .filter(|(x, _)| (x - jump).abs() < 1e-15)
        .collect();
    assert_eq!(corner[0].1.pair_count(), 2);
    assert_eq!(corner[1].1.pair_count(), 1);
    assert!((corner[1].1.pairs[0].load - w).abs() < 1e-9 * w);
    assert!(corner[0].1.pairs[0].load < 0.8 * w);
}

/// Unmodified teeth: e = 0 and e_hat proportional to T1 (exactly, because
/// the pair compliance including the Yang-Sun Hertz term is load
/// independent; LK2011 / docs/validation.md sec. 2 expect "about linearly").
/// Peak-to-peak loaded STE at 300 N m is a few um (docs/validation.md sec. 2):
/// checked in 2-15 um (ROSS's stiffer root gives 8.3 um; ours,
/// 15 % softer, about 10 um).
#[test]
fn loaded_ste_is_linear_in_torque() {
    let (p, g) = setup_simple();
    let s100 = summarize(&build_mesh_table(&g, &p, 100.0, SAMPLES).unwrap());
    let s200 = summarize(&build_mesh_table(&g, &p, 200.0, SAMPLES).unwrap());
    let s300 = summarize(&build_mesh_table(&g, &p, 300.0, SAMPLES).unwrap());
    assert_eq!(s100.ste_peak_to_peak, 0.0);
    assert!((s200.loaded_ste_peak_to_peak / s100.loaded_ste_peak_to_peak - 2.0).abs() < 1e-9);
    assert!((s300.loaded_ste_peak_to_peak / s100.loaded_ste_peak_to_peak - 3.0).abs() < 1e-9);
    assert!((s300.mean_stiffness / s100.mean_stiffness - 1.0).abs() < 1e-9);
    let pp = s300.loaded_ste_peak_to_peak / UM;
    assert!((2.0..=15.0).contains(&pp), "STE p-p {pp} um");
}

/// Tip relief (10 um linear, over the double zones): the entering pair at
/// s_A and the leaving pair at s_E carry less than without relief; the
/// unloaded STE e(t) = min of two opposite linear ramps peaks at C/2 = 5 um
/// mid double zone (analytic, M1/M4); and at 300 N m, where the relief is
/// about half the single-pair deflection, the loaded STE fluctuation falls
/// (the purpose of tip relief) while e_hat - e in the single zone is unchanged.
#[test]
fn tip_relief_unloads_path_ends_and_smooths_ste() {
    let (p, g) = setup_simple();
    let torque = p.nominal_torque;
    let plain = build_mesh_table(&g, &p, torque, SAMPLES).unwrap();
    let relieved_params = tip_relieved(&p, &g, 10.0 * UM, ReliefShape::Linear);
    let relieved = build_mesh_table(&g, &relieved_params, torque, SAMPLES).unwrap();
    let jump = (g.contact_ratio - 1.0) * g.base_pitch;
    // Entering pair (slot 0 at s_A, phase 0).
    let (a0, b0) = (plain.eval(0.0), relieved.eval(0.0));
    assert!(
        b0.pairs[0].load < a0.pairs[0].load,
        "{} vs {}",
        b0.pairs[0].load,
        a0.pairs[0].load
    );
    // Leaving pair (slot 1 at s_E, left limit of the jump).
    let left = |t: &MeshTable| {
        t.knots()
            .find(|(x, _)| (x - jump).abs() < 1e-15)
            .unwrap()
            .1
            .pairs[1]
            .load
    };
    assert!(left(&relieved) < left(&plain));
    // Closed form of (L1) for two pairs at that instant: the leaving pair at
    // s_E (separation C = 10 um) and the other at s_B (separation 0):
    // e_hat = (W + k_E C) / (k_E + k_B), W_E = k_E (e_hat - C). The relief is
    // smaller than the single-pair deflection (~22 um at 300 N m), so the
    // load still drops at s_E, by W_E instead of W/2-ish (1e-9 relative).
    let w = g.normal_load(torque);
    let c = ComplianceTable::new(&g, StiffnessModel::SimplePotentialEnergy);
    let (k_e, k_b) = (c.stiffness(g.pinion_tip), c.stiffness(g.lpstc));
    let e_hat = (w + k_e * 10.0 * UM) / (k_e + k_b);
    let w_e = k_e * (e_hat - 10.0 * UM);
    assert!(
        (left(&relieved) / w_e - 1.0).abs() < 1e-9,
        "{} vs {w_e}",
        left(&relieved)
    );
    // e(t) peak = C/2.
    let s_plain = summarize(&plain);
    let s_rel = summarize(&relieved);
    assert!(
        (s_rel.ste_peak_to_peak - 5.0 * UM).abs() < 0.05 * UM,
        "e p-p {}",
        s_rel.ste_peak_to_peak
    );
    assert!(s_rel.loaded_ste_peak_to_peak < s_plain.loaded_ste_peak_to_peak);
    // Single-pair zone: same pair, same load -> same deflection.
    let x = 0.5 * (jump + g.base_pitch);
    let (a, b) = (plain.eval(x), relieved.eval(x));
    assert!(((b.loaded_ste - b.ste) / (a.loaded_ste - a.ste) - 1.0).abs() < 1e-9);
}

/// (L4) T1 = 0: k stays finite and equals the small-torque limit (here
/// 1e-6 N m, where only the pairs at the smallest separation are loaded)
/// for the simple PEM. The refined PEM has no such limit (Weber's term is
/// singular at zero load): its zero-torque table uses the contact at
/// `LINEAR_LIMIT_LINE_LOAD` and must equal the table of the pair stiffness
/// k = sum of C^-1 there; checked finite, positive, load-free and identical
/// for negative torque.
#[test]
fn zero_torque_uses_linear_limit() {
    let (p, g) = setup_simple();
    let relieved = tip_relieved(&p, &g, 10.0 * UM, ReliefShape::Linear);
    for params in [&p, &relieved] {
        let zero = build_mesh_table(&g, params, 0.0, SAMPLES).unwrap();
        let tiny = build_mesh_table(&g, params, 1.0e-6, SAMPLES).unwrap();
        for ((x, a), (_, b)) in zero.knots().zip(tiny.knots()) {
            assert!(a.stiffness.is_finite() && a.stiffness > 0.0);
            assert!(a.pairs.iter().all(|q| q.load == 0.0));
            assert_eq!(a.loaded_ste, a.ste);
            assert!(
                (a.stiffness / b.stiffness - 1.0).abs() < 1e-6,
                "phase {x}: {} vs {}",
                a.stiffness,
                b.stiffness
            );
        }
    }
    // Negative torque is treated as zero load on the drive flank, same k.
    let neg = build_mesh_table(&g, &p, -50.0, SAMPLES).unwrap();
    let zero = build_mesh_table(&g, &p, 0.0, SAMPLES).unwrap();
    assert_eq!(neg, zero);
    let (p, g) = setup();
    let zero = build_mesh_table(&g, &p, 0.0, SAMPLES).unwrap();
    let c = ComplianceTable::new(&g, p.stiffness_model);
    for (x, a) in zero.knots() {
        assert!(a.stiffness.is_finite() && a.stiffness > 0.0, "phase {x}");
        assert!(a.pairs.iter().all(|q| q.load == 0.0));
        if a.pair_count() == 1 {
            let q = a.pairs.iter().find(|q| q.in_contact).unwrap();
            assert!((a.stiffness * c.compliance(q.position) - 1.0).abs() < 1e-12);
        }
    }
    assert_eq!(build_mesh_table(&g, &p, -50.0, SAMPLES).unwrap(), zero);
}

/// StiffnessModel::Iso6336: constant pair stiffness c' b, so k = c' b in
/// the single zone and 2 c' b in the double zone; the mean is eps c' b
/// (the ISO mesh value c_gamma_alpha = c'(0.75 eps + 0.25) is lower because
/// it accounts for the softer tip and root contacts, which a constant pair
/// stiffness cannot).
#[test]
fn iso_option_gives_constant_pair_stiffness() {
    let (p, g) = setup();
    let q = ModelParameters {
        stiffness_model: StiffnessModel::Iso6336,
        ..p
    };
    let t = build_mesh_table(&g, &q, q.nominal_torque, SAMPLES).unwrap();
    let c = iso6336(&g).single * g.face_width;
    let s = summarize(&t);
    assert!((s.min_stiffness / c - 1.0).abs() < 1e-12);
    assert!((s.max_stiffness / (2.0 * c) - 1.0).abs() < 1e-12);
    assert!((s.mean_stiffness / (g.contact_ratio * c) - 1.0).abs() < 1e-9);
}

/// Pitch error (M3): the table cycle has pinion and gear tooth -j in slot j,
/// so at phase 0 the separations are eps_1(0) + eps_2(0) = 0 (slot 0) and
/// f1 sin(-2 pi/z1) + f2 sin(-2 pi/z2) (slot 1); e is their minimum.
#[test]
fn pitch_error_separates_pairs() {
    let (p, g) = setup();
    let (f1, f2) = (5.0 * UM, 2.0 * UM);
    let q = ModelParameters {
        pitch_error1: f1,
        pitch_error2: f2,
        ..p
    };
    let t = build_mesh_table(&g, &q, q.nominal_torque, SAMPLES).unwrap();
    let two_pi = 2.0 * std::f64::consts::PI;
    let slot1 = f1 * (-two_pi / 50.0).sin() + f2 * (-two_pi / 50.0).sin();
    let m = t.eval(0.0);
    assert!(
        (m.ste - slot1.min(0.0)).abs() < 1e-15,
        "e = {} vs {}",
        m.ste,
        slot1
    );
    // The leading pair (slot 1, ahead by |slot1|) carries more than half.
    assert!(m.pairs[1].load > m.pairs[0].load);
}

/// The table resolves the corners whatever the sampling: k_m from 64
/// samples is within 0.1 % of k_m from 400 (piecewise linear between
/// smooth knots plus exact jumps; the 0.1 % is far above the observed
/// difference, which docs/load_distribution.md shows).
#[test]
fn mean_stiffness_insensitive_to_sampling() {
    let (p, g) = setup();
    let coarse = mean_mesh_stiffness(&build_mesh_table(&g, &p, 300.0, 64).unwrap());
    let fine = mean_mesh_stiffness(&build_mesh_table(&g, &p, 300.0, SAMPLES).unwrap());
    assert!((coarse / fine - 1.0).abs() < 1e-3, "{coarse} vs {fine}");
}

/// mesh_model_from_gear: m_e = 0.776 kg (docs/validation.md sec. 4, 50 mm bore, 0.5 %),
/// pitch Hertz 775.1 MPa at 300 N m (docs/validation.md sec. 1, 1 %), k_m as
/// the table's, the scalar geometry as GearPair's, damping fields zero.
#[test]
fn mesh_model_is_complete() {
    let (p, g) = setup();
    let m = mesh_model_from_gear(&p).unwrap();
    assert!(
        (m.equivalent_mass / 0.776 - 1.0).abs() < 5e-3,
        "m_e = {}",
        m.equivalent_mass
    );
    assert!((m.pitch_hertz_pressure / 775.1e6 - 1.0).abs() < 0.01);
    assert_eq!(m.mean_stiffness, mean_mesh_stiffness(&m.table));
    assert_eq!(m.base_pitch, g.base_pitch);
    assert_eq!(m.table.period(), g.base_pitch);
    assert_eq!(m.contact_ratio, g.contact_ratio);
    assert_eq!(m.backlash, g.backlash);
    assert_eq!(m.sap_position, g.sap);
    assert_eq!(m.line_of_action_length, g.line_of_action_length);
    for (_, k) in m.table.knots() {
        assert!(
            k.pairs
                .iter()
                .all(|q| q.damping == 0.0 && q.sliding_traction == 0.0)
        );
        for q in k.pairs.iter().filter(|q| q.in_contact) {
            assert!((q.radius1 + q.radius2 - g.line_of_action_length).abs() < 1e-15);
            assert_eq!(q.radius1, q.position);
        }
    }
    // Natural frequency near 3.5-3.8 kHz for k_m ~ 4e8 (docs/validation.md
    // sec. 4); the refined PEM with coupled teeth gives k_m ~ 2.5e8 and
    // ~2.9 kHz (tests/slave_api.rs checks it against the FE reference).
}

/// Standard full-depth pair of z1, z2 teeth (ISO 53 proportions: addendum
/// 1 m, dedendum 1.25 m, zero backlash allowance reduced by 0.05 m on each
/// thickness so the mesh has backlash), module 3 mm.
fn standard_pair(z1: i32, z2: i32, alpha_deg: f64) -> ModelParameters {
    let m = 3.0 * MM;
    let thickness = std::f64::consts::PI * m / 2.0 - 0.05 * m;
    let d = |z: i32| z as f64 * m;
    ModelParameters {
        z1,
        z2,
        pressure_angle: alpha_deg.to_radians(),
        center_distance: 0.5 * (d(z1) + d(z2)),
        outside_diameter1: d(z1) + 2.0 * m,
        outside_diameter2: d(z2) + 2.0 * m,
        root_diameter1: d(z1) - 2.5 * m,
        root_diameter2: d(z2) - 2.5 * m,
        tooth_thickness1: thickness,
        tooth_thickness2: thickness,
        bore_diameter1: 0.4 * d(z1),
        bore_diameter2: 0.4 * d(z2),
        ..Default::default()
    }
}

/// Sweep over standard pairs (z1 = 18..60, ratios 1..4, 20 and 25 deg):
/// every pair builds, the contact ratio obeys (G5) computed here
/// independently from the textbook formula
/// eps = [sqrt(ra1^2 - rb1^2) + sqrt(ra2^2 - rb2^2) - a sin(alpha)] / (pi m cos(alpha)),
/// the loads sum to W at every knot, k > 0 (both PEMs), and ISO 6336 c' b
/// agrees with the simple PEM single-pair mesh stiffness k_min within the +-25 % spread the
/// spread of stiffness models (docs/validation.md sec. 2). The ratio is
/// printed (0.97-1.16 over this sweep: ISO is stiffer for large gears).
#[test]
fn sweep_of_standard_pairs_is_consistent() {
    for alpha in [20.0, 25.0] {
        for z1 in [18, 25, 40, 60] {
            for ratio in [1, 2, 4] {
                let z2 = z1 * ratio;
                let p = standard_pair(z1, z2, alpha);
                let g =
                    GearPair::new(&p).unwrap_or_else(|e| panic!("z {z1}/{z2} {alpha} deg: {e}"));
                let m = p.module;
                let (ra1, ra2) = (p.outside_diameter1 / 2.0, p.outside_diameter2 / 2.0);
                let (rb1, rb2) = (g.pinion.base_radius, g.gear.base_radius);
                let a = alpha.to_radians();
                let eps = ((ra1 * ra1 - rb1 * rb1).sqrt() + (ra2 * ra2 - rb2 * rb2).sqrt()
                    - p.center_distance * a.sin())
                    / (std::f64::consts::PI * m * a.cos());
                assert!((g.contact_ratio / eps - 1.0).abs() < 1e-12);
                let refined = build_mesh_table(&g, &p, p.nominal_torque, 64).unwrap();
                check_sum(&refined, g.normal_load(p.nominal_torque));
                assert!(refined.knots().all(|(_, k)| k.stiffness > 0.0));
                let simple = ModelParameters {
                    stiffness_model: StiffnessModel::SimplePotentialEnergy,
                    ..p.clone()
                };
                let t = build_mesh_table(&g, &simple, p.nominal_torque, 64).unwrap();
                check_sum(&t, g.normal_load(p.nominal_torque));
                assert!(t.knots().all(|(_, k)| k.stiffness > 0.0));
                let iso = iso6336(&g).single;
                let s = summarize(&t);
                eprintln!(
                    "  refined PEM (coupled) k_min / simple PEM k_min = {:.3}",
                    summarize(&refined).min_stiffness / s.min_stiffness
                );
                eprintln!(
                    "{alpha} deg z {z1}/{z2}: eps {:.3}, ISO c' b / PEM k_min = {:.3}",
                    g.contact_ratio,
                    iso * g.face_width / s.min_stiffness
                );
                assert!(
                    (0.75..=1.25).contains(&(iso * g.face_width / s.min_stiffness)),
                    "z {z1}/{z2}: ISO c' b {} vs PEM k_min {}",
                    iso * g.face_width,
                    s.min_stiffness
                );
            }
        }
    }
}

/// A high contact ratio pair (eps > 2: 100/100 teeth, 14.5 deg, long
/// 1.25 m addendum) uses three slots; loads still sum to W and up to three
/// pairs share it.
#[test]
fn contact_ratio_above_two_uses_three_slots() {
    let m = 3.0 * MM;
    let d = 100.0 * m;
    let p = ModelParameters {
        z1: 100,
        z2: 100,
        pressure_angle: 14.5f64.to_radians(),
        center_distance: d,
        outside_diameter1: d + 2.5 * m,
        outside_diameter2: d + 2.5 * m,
        root_diameter1: d - 3.0 * m,
        root_diameter2: d - 3.0 * m,
        tooth_thickness1: std::f64::consts::PI * m / 2.0 - 0.05 * m,
        tooth_thickness2: std::f64::consts::PI * m / 2.0 - 0.05 * m,
        ..Default::default()
    };
    let g = GearPair::new(&p).unwrap();
    assert!(g.contact_ratio > 2.0, "eps = {}", g.contact_ratio);
    let t = build_mesh_table(&g, &p, 300.0, 100).unwrap();
    check_sum(&t, g.normal_load(300.0));
    assert_eq!(t.eval(0.0).pair_count(), 3);
    let counts: Vec<usize> = t.knots().map(|(_, k)| k.pair_count()).collect();
    assert!(counts.contains(&2) && counts.contains(&3));
}
