//! dampingModel 1 (pitch radii, LK2011 eq. 11c) against dampingModel 2 (the
//! actual radii R1n = s, R2n = T1T2 - s, eq. 10c), on the tables that
//! `pipeline::initialize` fills from the transient tooth pass, and the
//! exactness of those tables against the pass itself.
//!
//! Why they differ (src/mesh/damping.rs module doc): the relative (mesh) mode
//! th1 = Theta m_e r1/J1, th2 = -Theta m_e r2/J2 sees the damper
//! c_eq = sum D_n g_n^2, g_n = m_e (R1n r1/J1 + R2n r2/J2), while eq. (11c)
//! gives tan^2(phi) sum D_n. For a unity-ratio pair g_n = T1T2/(2 r_b) =
//! tan(phi) at every s, so the mesh-mode damping is the same; the matrices
//! still differ, by (R1n/(r1 tan phi))^2 in C11 etc., which is damping of
//! the rigid-body (sliding) mode: phi_rigid = (1/r1, 1/r2) gives
//! sum D_n (R1n/r1 - R2n/r2)^2 with eq. (10c) and 0 with eq. (11c).

use std::sync::OnceLock;

use gearpair::commands::study::{self, StudyConditions};
use gearpair::dynamics::Dynamics;
use gearpair::gear::GearPair;
use gearpair::mesh::damping::{self, ModalData, Side, ToothPass};
use gearpair::mesh::pipeline;
use gearpair::model::mesh_model::MeshModel;
use gearpair::model::params::{DampingModel, ModelParameters, steel_disk_inertia};

/// The LK2011 example at the baseline, dampingModel 2.
fn unity() -> &'static (ModelParameters, MeshModel, ToothPass) {
    static CELL: OnceLock<(ModelParameters, MeshModel, ToothPass)> = OnceLock::new();
    CELL.get_or_init(|| build(ModelParameters::default()))
}

/// A 30/60 pair of the same module and face width: standard proportions
/// (addendum 1 m, dedendum 1.25 m, docs/model.md sec. 7 style), the example's
/// tooth thickness 4.64 mm (backlash allowance), centre distance
/// m (z1 + z2)/2 = 135 mm; steel-disk inertias (params::steel_disk_inertia)
/// with bores of 30 and 50 mm.
fn ratio_two_params() -> ModelParameters {
    let m = 3.0e-3;
    let (z1, z2) = (30, 60);
    let d1 = m * z1 as f64;
    let d2 = m * z2 as f64;
    let base = ModelParameters::default();
    let (bore1, bore2) = (0.030, 0.050);
    ModelParameters {
        z1,
        z2,
        center_distance: 0.5 * (d1 + d2),
        outside_diameter1: d1 + 2.0 * m,
        outside_diameter2: d2 + 2.0 * m,
        root_diameter1: d1 - 2.5 * m,
        root_diameter2: d2 - 2.5 * m,
        bore_diameter1: bore1,
        bore_diameter2: bore2,
        j1: steel_disk_inertia(d1, bore1, base.face_width),
        j2: steel_disk_inertia(d2, bore2, base.face_width),
        ..base
    }
}

fn ratio_two() -> &'static (ModelParameters, MeshModel, ToothPass) {
    static CELL: OnceLock<(ModelParameters, MeshModel, ToothPass)> = OnceLock::new();
    CELL.get_or_init(|| build(ratio_two_params()))
}

fn build(params: ModelParameters) -> (ModelParameters, MeshModel, ToothPass) {
    let params = ModelParameters {
        damping_model: DampingModel::EhlFull,
        ..params
    };
    let init = pipeline::initialize(&params).expect("mesh model");
    (params, init.mesh, init.pass.expect("pass"))
}

/// Dissipation phi^T C phi of eq. (10c) as assembled by the dynamics
/// (`Coefficients::c_mesh` of `Dynamics::coefficients`) for the velocity shape phi.
fn dissipation(c: &gearpair::dynamics::Coefficients, phi: (f64, f64)) -> f64 {
    let phi = nalgebra::Vector2::new(phi.0, phi.1);
    phi.dot(&(c.c_mesh() * phi))
}

/// The knots of the table with the dynamics segment each belongs to (the
/// second of two knots at a jump belongs to the next segment).
fn knots_with_segments(dynamics: &Dynamics, model: &MeshModel) -> Vec<(f64, usize)> {
    let phases: Vec<f64> = model.table.knots().map(|(s, _)| s).collect();
    (0..phases.len())
        .map(|i| {
            let last_of_pair = i + 1 < phases.len() && phases[i + 1] == phases[i];
            let forward = !(last_of_pair || i + 1 == phases.len());
            (phases[i], dynamics.segment_of(phases[i], forward))
        })
        .collect()
}

/// Unity ratio (docs/model.md sec. 7 example):
/// - mesh-mode damping of eq. (10c) (dynamics' C) = tan^2(phi) sum D_n of
///   eq. (11c) at every knot, tolerance 1e-12 relative (identity
///   R1n + R2n = T1T2 = 2 r_b tan(phi), module doc);
/// - `gearpair study --model full` and `--model pitch` give the same zeta
///   statistics (1e-12);
/// - C11 of eq. (10c) / C11 of eq. (11c) = sum D_n (R1n/(r1 tan phi))^2 /
///   sum D_n: 1 at the pitch point (1e-12), and within the geometric bounds
///   (s_A/s_P)^2 .. (s_E/s_P)^2 of a single pair (K1) elsewhere. The range
///   and the D-weighted cycle mean are printed, with the rigid-mode damping
///   that only eq. (10c) has.
#[test]
fn unity_ratio_models_share_the_mesh_mode_and_differ_in_the_matrix() {
    let (params, model, pass) = unity();
    let dynamics = Dynamics::new(params, model.clone()).unwrap();
    let g = GearPair::new(params).unwrap();
    let modal = ModalData::from_model(model, params);
    let (r1, r2) = (model.base_radius1, model.base_radius2);
    let (j1, j2) = params.inertias();
    let me = modal.equivalent_mass();
    let mesh_mode = (me * r1 / j1, -me * r2 / j2);
    let rigid = (1.0 / r1, 1.0 / r2);
    let tan = model.operating_pressure_angle.tan();
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let (mut c11_full, mut c11_pitch, mut rigid_sum, mut n) = (0.0, 0.0, 0.0, 0.0);
    for (phase, seg) in knots_with_segments(&dynamics, model) {
        let (c, _) = dynamics.coefficients(phase, seg, None);
        if c.damping_sum() == 0.0 {
            continue;
        }
        let mode = dissipation(&c, mesh_mode);
        assert!(
            (mode - c.pitch_damping).abs() <= 1e-12 * c.pitch_damping,
            "phase {phase}: mesh-mode {mode} vs tan^2 sum D {}",
            c.pitch_damping
        );
        let ratio = c.c11() / (c.pitch_damping * r1 * r1);
        lo = lo.min(ratio);
        hi = hi.max(ratio);
        c11_full += c.c11();
        c11_pitch += c.pitch_damping * r1 * r1;
        rigid_sum += dissipation(&c, rigid);
        n += 1.0;
    }
    let s_p = g.pitch_point;
    let (bound_lo, bound_hi) = ((g.sap / s_p).powi(2), (g.pinion_tip / s_p).powi(2));
    println!(
        "C11(10c)/C11(11c) along the cycle: {lo:.3} .. {hi:.3} (bounds of one pair over the whole \
         path {bound_lo:.3} .. {bound_hi:.3}); knot-mean ratio {:.3}; mean rigid-mode damping (10c) {:.3e} N m s \
         (11c: 0)",
        c11_full / c11_pitch,
        rigid_sum / n
    );
    assert!(lo >= bound_lo * (1.0 - 1e-12) && hi <= bound_hi * (1.0 + 1e-12));
    // Single-pair knots: C11(10c)/C11(11c) = (R1/(r1 tan phi))^2 exactly
    // (1e-12), R1 = s the knot's contact position (K1); the knot nearest the
    // pitch point has the ratio nearest 1.
    let mut nearest = (f64::INFINITY, 0.0);
    for ((phase, seg), (_, point)) in knots_with_segments(&dynamics, model)
        .into_iter()
        .zip(model.table.knots())
    {
        if point.pair_count() != 1 {
            continue;
        }
        let (c, _) = dynamics.coefficients(phase, seg, None);
        let s = point.pairs[0].position;
        let expect = (s / (r1 * tan)).powi(2);
        let ratio = c.c11() / (c.pitch_damping * r1 * r1);
        assert!(
            (ratio - expect).abs() <= 1e-12 * expect,
            "s = {s}: {ratio} vs {expect}"
        );
        let expect22 = ((g.line_of_action_length - s) / (r2 * tan)).powi(2);
        let ratio22 = c.c22() / (c.pitch_damping * r2 * r2);
        assert!((ratio22 - expect22).abs() <= 1e-12 * expect22);
        if (s - s_p).abs() < nearest.0 {
            nearest = ((s - s_p).abs(), ratio);
        }
    }
    println!(
        "knot nearest the pitch point ({:.1} um away): C11 ratio {:.6}",
        nearest.0 * 1e6,
        nearest.1
    );
    // The study command's zeta for both models.
    let cond = |m| StudyConditions {
        speed_rpm: 2000.0,
        torque_nm: 300.0,
        oil_temp_c: 50.0,
        model: m,
    };
    let full = study::study_report(&cond(DampingModel::EhlFull), params, &g, model, pass).unwrap();
    let pitch =
        study::study_report(&cond(DampingModel::EhlPitch), params, &g, model, pass).unwrap();
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(b.abs());
    assert!(close(full.zeta.mean, pitch.zeta.mean));
    assert!(close(full.zeta.max, pitch.zeta.max));
    for k in 0..3 {
        assert!(close(full.zeta.harmonics[k], pitch.zeta.harmonics[k]));
    }
}

/// A 30/60 pair: the equivalent dampings differ by the radius ratio.
/// zeta_full / zeta_pitch at a knot = sum D_n g_n^2 / (tan^2(phi) sum D_n)
/// with g_n = m_e (R1n r1/J1 + R2n r2/J2) (module doc (*)); computed two
/// ways that share no code: `ModalData::zeta` (damping module) and the
/// mesh-mode dissipation of the dynamics' eq. (10c) matrix. Tolerance 1e-9
/// relative (round-off of the tabulated products). At the pitch point (single
/// pair, R_k = r_k tan(phi)) the ratio is 1 (1e-9). The ratio's range and
/// the two mean zetas are printed.
#[test]
fn two_to_one_pair_dampings_differ_by_the_radius_ratio() {
    let (params, model, _pass) = ratio_two();
    let g = GearPair::new(params).unwrap();
    let dynamics = Dynamics::new(params, model.clone()).unwrap();
    let modal = ModalData::from_model(model, params);
    let me = modal.equivalent_mass();
    let (r1, r2) = (model.base_radius1, model.base_radius2);
    let (j1, j2) = params.inertias();
    let mesh_mode = (me * r1 / j1, -me * r2 / j2);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for ((phase, seg), (_, point)) in knots_with_segments(&dynamics, model)
        .into_iter()
        .zip(model.table.knots())
    {
        let zp = modal.zeta(DampingModel::EhlPitch, point);
        if zp == 0.0 {
            continue;
        }
        let zf = modal.zeta(DampingModel::EhlFull, point);
        let (c, _) = dynamics.coefficients(phase, seg, None);
        let from_dynamics = dissipation(&c, mesh_mode) / c.pitch_damping;
        assert!(
            (zf / zp - from_dynamics).abs() <= 1e-9 * from_dynamics,
            "phase {phase}: {} vs {from_dynamics}",
            zf / zp
        );
        lo = lo.min(zf / zp);
        hi = hi.max(zf / zp);
    }
    let pitch_phase = (g.pitch_point - g.sap).rem_euclid(g.base_pitch);
    let at_pitch = model.table.eval(pitch_phase);
    assert_eq!(at_pitch.pair_count(), 1, "pitch point in single contact");
    let ratio_pitch = modal.zeta(DampingModel::EhlFull, &at_pitch)
        / modal.zeta(DampingModel::EhlPitch, &at_pitch);
    assert!((ratio_pitch - 1.0).abs() < 1e-9, "{ratio_pitch}");
    let stats = |m| damping::cycle_stats(&model.table, |p| modal.zeta(m, p));
    let (full, pitch) = (stats(DampingModel::EhlFull), stats(DampingModel::EhlPitch));
    println!(
        "30/60 pair (eps {:.3}): zeta_full/zeta_pitch along the cycle {lo:.3} .. {hi:.3}; \
         mean zeta full {:.4e}, pitch {:.4e} (ratio {:.4}); max {:.4e} vs {:.4e}",
        g.contact_ratio,
        full.mean,
        pitch.mean,
        full.mean / pitch.mean,
        full.max,
        pitch.max
    );
    // Away from the pitch point the radius ratio shows: by at least 5% at
    // the path ends (|g/tan(phi) - 1| ~ 0.2 at the SAP and the tip here).
    assert!(hi - lo > 0.05, "range {lo} .. {hi}");
}

/// The filled table against the pass it was filled from: zeta's mean and
/// first three harmonic amplitudes of `cycle_stats` on the table equal the
/// exact path integrals of the pass,
///   mean = K / p_b int_{s_A}^{s_E} D(s) ds,
///   c_k  = 2 K / p_b | int D(s) exp(-i 2 pi k (s - s_A)/p_b) ds |,
/// K = tan^2(phi)/(2 sqrt(k_m m_e)) (eq. 14; each s of the path is one pair
/// slot at one phase, so the slot sum over a period is the path integral).
/// D is piecewise linear between the pass knots, so the integrals are exact
/// closed forms of a linear function times exp. Tolerance
/// `damping::TABLE_REFINE_TOLERANCE` = 1e-3 relative: `fill_table` inserts
/// the pass's knots wherever the table's chord misses the pass by more than
/// that (locally, relative to D), so the table integrals cannot miss by more
/// (measured: < 1e-4, printed). A wrong slot or side in `fill_table` (a
/// whole pair's D misplaced) would exceed it by orders of magnitude.
#[test]
fn table_statistics_match_the_exact_pass_integrals() {
    let (params, model, pass) = unity();
    let g = GearPair::new(params).unwrap();
    let modal = ModalData::from_model(model, params);
    let tan = model.operating_pressure_angle.tan();
    let k_scale = tan * tan / modal.critical_damping();
    let pb = g.base_pitch;
    let knots = pass.knots();
    let mut mean = 0.0;
    let mut c = [(0.0f64, 0.0f64); 3];
    for w in knots.windows(2) {
        let ((s0, a), (s1, b)) = ((w[0].0, w[0].1.damping), (w[1].0, w[1].1.damping));
        let len = s1 - s0;
        if len <= 0.0 {
            continue;
        }
        mean += 0.5 * (a + b) * len;
        for (k, ck) in c.iter_mut().enumerate() {
            // int_{s0}^{s1} (a + (b - a) t/len) exp(-i w (s - s_A)) ds, t = s - s0:
            // closed form with w = 2 pi (k+1)/p_b.
            let om = 2.0 * std::f64::consts::PI * (k + 1) as f64 / pb;
            let e = |s: f64| {
                let x = -om * (s - g.sap);
                (x.cos(), x.sin())
            };
            let (e0, e1) = (e(s0), e(s1));
            // int f e^{-i om u} = [f e/(-i om)] - (f'/(-i om)) int e
            //                   = i/om [f e] + f'/om^2 [e]   (over s0..s1)
            let slope = (b - a) / len;
            let re = -(b * e1.1 - a * e0.1) / om + slope * (e1.0 - e0.0) / (om * om);
            let im = (b * e1.0 - a * e0.0) / om + slope * (e1.1 - e0.1) / (om * om);
            ck.0 += re;
            ck.1 += im;
        }
    }
    let exact_mean = k_scale * mean / pb;
    let exact_h: Vec<f64> = c
        .iter()
        .map(|(re, im)| 2.0 * k_scale * (re * re + im * im).sqrt() / pb)
        .collect();
    let st = damping::cycle_stats(&model.table, |p| modal.zeta(DampingModel::EhlPitch, p));
    println!(
        "table ({} knots): mean {:.6e} h {:?}\nexact: mean {:.6e} h {:?}",
        model.table.knots().count(),
        st.mean,
        st.harmonics,
        exact_mean,
        exact_h
    );
    let tol = damping::TABLE_REFINE_TOLERANCE;
    assert!((st.mean - exact_mean).abs() < tol * exact_mean);
    for (k, (h, exact)) in st.harmonics.iter().zip(&exact_h).enumerate() {
        assert!((h - exact).abs() < tol * exact, "harmonic {}", k + 1);
    }
    // The table's peak is the pass's (a knot at the pitch point).
    let pass_peak = knots.iter().map(|(_, v)| v.damping).fold(0.0, f64::max);
    assert!((st.max - k_scale * pass_peak).abs() <= 1e-12 * st.max);
    // Both limits at the jump phases come from the pass (fill_table).
    let phase_lpstc = g.lpstc - g.sap;
    let knots: Vec<_> = model.table.knots().collect();
    let i = knots
        .iter()
        .position(|(s, _)| (s - phase_lpstc).abs() < 1e-12 * pb)
        .expect("jump knot at the LPSTC phase");
    assert_eq!(knots[i].0, knots[i + 1].0);
    assert_eq!(
        knots[i].1.pairs[0].damping,
        pass.eval(g.lpstc, Side::Left).damping
    );
    assert_eq!(
        knots[i + 1].1.pairs[0].damping,
        pass.eval(g.lpstc, Side::Right).damping
    );
    assert_eq!(
        knots[i].1.pairs[1].damping,
        pass.eval(g.pinion_tip, Side::Left).damping
    );
}

/// Load floor (`damping::MIN_LOAD_FRACTION`, a documented choice): with tip
/// relief (30 um from a roll angle of 0.42 rad on both gears, more than the
/// ~13 um mesh deflection at 300 N m, docs/model.md sec. 5) pairs near the tips
/// carry no load. Such a pair gets D_n = F_sn = F_rn = 0 in the table (exact),
/// and a pair below the floor at most load/floor of the floor film's values.
#[test]
fn unloaded_pairs_carry_no_film_forces() {
    use gearpair::model::params::{Relief, ReliefShape};
    let relief = Relief {
        amount: 30.0e-6,
        start_roll_angle: 0.42,
        shape: ReliefShape::Linear,
    };
    let params = ModelParameters {
        tip_relief1: relief,
        tip_relief2: relief,
        damping_model: DampingModel::EhlPitch,
        ..ModelParameters::default()
    };
    let init = pipeline::initialize(&params).expect("model with relief");
    let (model, pass) = (init.mesh, init.pass.unwrap());
    let floor = pass.load_floor;
    let (mut unloaded, mut below) = (0, 0);
    for (_, p) in model.table.knots() {
        for q in p.pairs.iter().filter(|q| q.in_contact) {
            if q.load == 0.0 {
                unloaded += 1;
                assert_eq!(q.damping, 0.0);
                assert_eq!(q.sliding_traction, 0.0);
                assert_eq!(q.rolling_traction, 0.0);
            } else if q.load < floor {
                below += 1;
                let v = pass.eval(q.position, Side::Right);
                assert!(q.damping <= (q.load / floor) * v.damping * (1.0 + 1e-9));
            }
        }
    }
    println!("knots with an unloaded pair in contact: {unloaded}; below the floor: {below}");
    assert!(
        unloaded > 0,
        "the relief must unload some pair for this test"
    );
}
