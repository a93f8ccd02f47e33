//! The qualitative behaviour of LK2011's damping study (docs/model.md sec. 8),
//! each as a test on the output of `gearpair study` / `gearpair profiles`
//! (`study::run_study`, `study::run_profiles`) at the baseline operating
//! point 2000 rpm, 300 N m, 50 degC and a few variations (docs/model.md sec. 7).
//!
//! Expensive inputs (one transient tooth pass each, ~1 s) are computed once
//! per test binary (`OnceLock`).

use std::sync::OnceLock;

use gearpair::commands::study::{self, ProfilesReport, StudyConditions, StudyReport};
use gearpair::gear::GearPair;
use gearpair::lubricant::Lubricant;
use gearpair::mesh::damping::{Side, ToothPass};
use gearpair::mesh::pipeline;
use gearpair::model::mesh_model::MeshModel;
use gearpair::model::params::{DampingModel, ModelParameters};

fn conditions(speed_rpm: f64, torque_nm: f64, oil_temp_c: f64) -> StudyConditions {
    StudyConditions {
        speed_rpm,
        torque_nm,
        oil_temp_c,
        model: DampingModel::EhlPitch,
    }
}

const BASELINE: (f64, f64, f64) = (2000.0, 300.0, 50.0);

fn baseline_conditions() -> StudyConditions {
    conditions(BASELINE.0, BASELINE.1, BASELINE.2)
}

/// The baseline mesh model and its tooth pass (what `gearpair study` uses).
fn baseline_model() -> &'static (ModelParameters, MeshModel, ToothPass) {
    static CELL: OnceLock<(ModelParameters, MeshModel, ToothPass)> = OnceLock::new();
    CELL.get_or_init(|| {
        let params = baseline_conditions().parameters();
        let init = pipeline::initialize(&params).expect("baseline model");
        (params, init.mesh, init.pass.expect("EHL pass"))
    })
}

fn baseline_study() -> &'static StudyReport {
    static CELL: OnceLock<StudyReport> = OnceLock::new();
    CELL.get_or_init(|| {
        let (params, model, pass) = baseline_model();
        study::study_report(&baseline_conditions(), params, &gear(), model, pass).expect("study")
    })
}

fn baseline_profiles() -> &'static ProfilesReport {
    static CELL: OnceLock<ProfilesReport> = OnceLock::new();
    CELL.get_or_init(|| {
        study::run_profiles(&ModelParameters::default(), &baseline_conditions()).expect("profiles")
    })
}

fn gear() -> GearPair {
    GearPair::new(&ModelParameters::default()).expect("example gear")
}

/// docs/model.md sec. 8: "highest at the pitch point ... much lower in the
/// double-contact zones".
/// - The largest sampled zeta of the study's cycle lies within one sample
///   spacing of the pitch point's roll angle s_P / r_b1 (docs/model.md sec. 4).
/// - The reported max (exact over the table) is at least every sample.
/// - "Much lower": the largest zeta in the double-contact zone (pairs = 2)
///   is below a quarter of the peak. The quarter is our reading of "much";
///   the measured ratio is printed (about 0.03 at the baseline).
#[test]
fn zeta_peaks_at_the_pitch_point_and_is_much_lower_in_double_contact() {
    let r = baseline_study();
    let g = gear();
    let pitch_roll = g.pitch_point / g.pinion.base_radius;
    let spacing = g.base_pitch / g.pinion.base_radius / r.cycle.len() as f64;
    let peak = r
        .cycle
        .iter()
        .max_by(|a, b| a.zeta.total_cmp(&b.zeta))
        .unwrap();
    assert!(
        (peak.roll_angle - pitch_roll).abs() <= spacing,
        "peak at roll {} rad, pitch point at {} rad",
        peak.roll_angle,
        pitch_roll
    );
    assert_eq!(peak.pairs, 1, "the pitch point is in the single-pair zone");
    for c in &r.cycle {
        assert!(c.zeta <= r.zeta.max * (1.0 + 1e-12));
        assert!(c.zeta >= r.zeta.min * (1.0 - 1e-12));
    }
    let double_max = r
        .cycle
        .iter()
        .filter(|c| c.pairs == 2)
        .map(|c| c.zeta)
        .fold(0.0, f64::max);
    let ratio = double_max / r.zeta.max;
    println!(
        "zeta max {:.4e} at the pitch point; double-contact max {:.4e} ({:.3} of the peak)",
        r.zeta.max, double_max, ratio
    );
    assert!(ratio < 0.25, "double-contact / peak = {ratio}");
}

/// docs/model.md sec. 8: discontinuities at LPSTC and HPSTC where the load per
/// pair jumps. Checked on the pass of one pair (D_n both limits at each
/// break) and on the FMU's table (two knots at each jump phase).
/// - Direction: the pair's load rises at LPSTC and falls at HPSTC (load
///   table); in the Eyring regime D_n ~ 2 a L tau0/|u1 - u2|
///   (docs/model.md sec. 2) with the Hertz half-width
///   a ~ sqrt(W), so D_n must rise at LPSTC and fall at HPSTC.
/// - A jump, not a steep slope: |D(s_b+) - D(s_b-)| exceeds 10 times the
///   change over the pass step just before the break (the smooth variation
///   of D over one step is < 1% here; the jumps are ~25%).
#[test]
fn damping_jumps_at_lpstc_and_hpstc() {
    let (_, model, pass) = baseline_model();
    let g = gear();
    for (name, s_b, rises) in [("LPSTC", g.lpstc, true), ("HPSTC", g.hpstc, false)] {
        let left = pass.eval(s_b, Side::Left);
        let right = pass.eval(s_b, Side::Right);
        let k = pass.knots();
        let i = k
            .iter()
            .position(|(s, _)| *s == s_b)
            .expect("a knot at the break");
        let before = k[i - 1].1;
        let slope_change = (left.damping - before.damping).abs();
        let jump = right.damping - left.damping;
        println!(
            "{name}: load {:.0} -> {:.0} N, D_n {:.2} -> {:.2} N s/m ({:+.1}%), \
             change over the previous step {:.3}",
            left.load,
            right.load,
            left.damping,
            right.damping,
            100.0 * jump / left.damping,
            slope_change
        );
        assert_eq!(right.load > left.load, rises, "{name}: load jump direction");
        assert_eq!(jump > 0.0, rises, "{name}: D_n jump direction");
        assert!(jump.abs() > 10.0 * slope_change, "{name}: not a jump");
    }
    // The FMU's table: sum D_n differs between the two knots at each jump
    // phase; the period boundary (HPSTC for slot 0) is the pair of knots at
    // phases p_b (left) and 0 (right).
    let knots: Vec<_> = model.table.knots().collect();
    let mut jumps = 0;
    for w in knots.windows(2) {
        if w[0].0 == w[1].0 {
            let (a, b) = (w[0].1.total_damping(), w[1].1.total_damping());
            assert!(
                (b - a).abs() > 0.05 * a,
                "table jump at {}: {a} -> {b}",
                w[0].0
            );
            jumps += 1;
        }
    }
    assert_eq!(
        jumps, 1,
        "one interior jump phase (LPSTC / tip) for 1 < eps < 2"
    );
    let first = knots[0].1.total_damping();
    let last = knots[knots.len() - 1].1.total_damping();
    assert!(
        (first - last).abs() > 0.05 * last,
        "HPSTC / SAP: {last} -> {first}"
    );
}

/// docs/model.md sec. 8: "eta* = eta there" (pure rolling at the pitch point,
/// u1 = u2, so the Eyring factor 1/sqrt(1 + X^2) is 1 for either form).
/// Oracle: `Lubricant::viscosity` (eq. 5) at the snapshot's pressures and at
/// the pass's peak pressure at the pitch point. Tolerance 1e-9 relative: the
/// sliding speed at s_P is zero to round-off (|u1 - u2| ~ 1e-15 m/s gives
/// X ~ 1e-13).
#[test]
fn effective_viscosity_equals_viscosity_at_the_pitch_point() {
    let prof = baseline_profiles();
    let params = baseline_conditions().parameters();
    let lub = Lubricant::from_params(&params).unwrap();
    let snap = prof
        .snapshots
        .iter()
        .find(|s| s.label == "pitch point")
        .expect("pitch snapshot");
    let g = gear();
    assert!(
        (snap.position - g.pitch_point).abs() < 1e-12,
        "snapshot at s_P"
    );
    for (p, e) in snap.p.iter().zip(&snap.eta_star) {
        let eta = lub.viscosity(*p);
        assert!(
            (e - eta).abs() <= 1e-9 * eta,
            "p = {p}: eta* {e} vs eta {eta}"
        );
    }
    let (_, _, pass) = baseline_model();
    let at = pass.eval(g.pitch_point, Side::Right);
    let eta = lub.viscosity(at.max_pressure);
    println!(
        "pitch point: p_max {:.4} GPa, eta(p_max) {:.2} Pa s, max eta* {:.2} Pa s",
        at.max_pressure / 1e9,
        eta,
        at.max_effective_viscosity
    );
    assert!((at.max_effective_viscosity - eta).abs() <= 1e-9 * eta);
    let report = baseline_study();
    assert_eq!(
        report.pitch.max_effective_viscosity,
        at.max_effective_viscosity
    );
}

/// docs/model.md sec. 8: "HPSTC has about the pitch point's pressure but about
/// 10% of its effective viscosity, because of sliding".
/// - Pressure: the HPSTC snapshot (left limit, single pair) has a peak
///   pressure within 10% of the pitch point's (the Hertz pressure differs
///   by the radius of curvature only: sqrt(R_P/R_D) = 0.98 here, K5).
/// - Viscosity: the fraction is printed; asserted "small" (< 0.25). With the
///   Eyring stress tau0 = 5 MPa (params::DEFAULT_EYRING_STRESS, a documented
///   choice; LK2011 gives no value) it is about 0.025, not 0.1: in the
///   Eyring limit eta* -> tau0 h / |u1 - u2| (docs/model.md
///   sec. 2), proportional to tau0. That limit is checked at the contact
///   centre, tolerance 2% (X >> 1 there, the limit is reached to
///   1/sqrt(1 + 1/X^2) ~ 1 - 1e-3; h(0) by linear interpolation of the grid).
#[test]
fn hpstc_effective_viscosity_is_a_small_fraction_of_the_pitch_points() {
    let prof = baseline_profiles();
    let get = |label: &str| prof.snapshots.iter().find(|s| s.label == label).unwrap();
    let (pitch, hpstc) = (get("pitch point"), get("HPSTC"));
    let max = |v: &[f64]| v.iter().copied().fold(0.0, f64::max);
    let p_ratio = max(&hpstc.p) / max(&pitch.p);
    let eta_ratio = max(&hpstc.eta_star) / max(&pitch.eta_star);
    let lpstc = get("LPSTC");
    println!(
        "max eta*: pitch {:.2} Pa s, HPSTC {:.3} Pa s ({:.4} of pitch), LPSTC+ {:.3} Pa s; \
         p_max HPSTC / pitch = {:.3}",
        max(&pitch.eta_star),
        max(&hpstc.eta_star),
        eta_ratio,
        max(&lpstc.eta_star),
        p_ratio
    );
    assert!((p_ratio - 1.0).abs() < 0.1, "pressure ratio {p_ratio}");
    assert!(eta_ratio < 0.25, "eta* ratio {eta_ratio}");
    // Eyring limit at the centre x = 0.
    let g = gear();
    let omega1 = baseline_conditions().parameters().nominal_speed;
    let du = g.sliding_speed(g.hpstc, omega1).abs();
    let i0 = hpstc
        .x
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
        .unwrap()
        .0;
    let tau0 = gearpair::model::params::DEFAULT_EYRING_STRESS;
    let limit = tau0 * hpstc.h[i0] / du;
    let rel = (hpstc.eta_star[i0] - limit).abs() / limit;
    assert!(
        rel < 0.02,
        "eta*(0) {} vs tau0 h/|du| {limit}",
        hpstc.eta_star[i0]
    );
}

fn mean_zeta(speed_rpm: f64, torque_nm: f64, oil_temp_c: f64) -> (f64, f64) {
    let r = study::run_study(
        &ModelParameters::default(),
        &conditions(speed_rpm, torque_nm, oil_temp_c),
    )
    .expect("study");
    (r.zeta.mean, r.zeta.max)
}

/// docs/model.md sec. 8: damping falls as speed rises and as the oil temperature
/// rises, and rises with torque. Checked on the mean and the peak (pitch
/// point) zeta of the study, one variable at a time from the baseline
/// (docs/model.md sec. 7 ranges: 500..2000 rpm, 25..75 degC, 100..300 N m).
/// Strict monotonicity is the assertion (qualitative behaviour; no
/// published values to compare with). Values are printed.
#[test]
fn damping_trends_with_speed_temperature_and_torque() {
    let base = {
        let r = baseline_study();
        (r.zeta.mean, r.zeta.max)
    };
    let (bs, bt, bo) = BASELINE;
    let slow = mean_zeta(500.0, bt, bo);
    let cold = mean_zeta(bs, bt, 25.0);
    let hot = mean_zeta(bs, bt, 75.0);
    let light = mean_zeta(bs, 100.0, bo);
    println!("(mean, max) zeta: baseline {base:?}");
    println!("  500 rpm {slow:?}; 25 degC {cold:?}; 75 degC {hot:?}; 100 N m {light:?}");
    // speed: 500 rpm > 2000 rpm
    assert!(slow.0 > base.0 && slow.1 > base.1, "speed trend");
    // temperature: 25 > 50 > 75 degC
    assert!(
        cold.0 > base.0 && base.0 > hot.0,
        "temperature trend (mean)"
    );
    assert!(cold.1 > base.1 && base.1 > hot.1, "temperature trend (max)");
    // torque: 300 N m > 100 N m
    assert!(base.0 > light.0 && base.1 > light.1, "torque trend");
}

/// docs/fmu.md "The damping study command": the JSON object has exactly the
/// fields of the contract, `cycle` has at least 200 evenly spaced samples
/// over one base pitch, and the "pitch" block is the pass at s_P.
#[test]
fn study_json_has_the_contract_fields() {
    let r = baseline_study();
    let v = serde_json::to_value(r).unwrap();
    let keys = |o: &serde_json::Value| -> Vec<String> {
        let mut k: Vec<String> = o.as_object().unwrap().keys().cloned().collect();
        k.sort();
        k
    };
    assert_eq!(keys(&v), ["conditions", "cycle", "mesh", "pitch", "zeta"]);
    assert_eq!(
        keys(&v["conditions"]),
        ["model", "oil_temp_c", "speed_rpm", "torque_nm"]
    );
    assert_eq!(keys(&v["zeta"]), ["harmonics", "max", "mean", "min"]);
    assert_eq!(v["zeta"]["harmonics"].as_array().unwrap().len(), 3);
    assert_eq!(
        keys(&v["mesh"]),
        ["contact_ratio", "equivalent_mass", "mean_stiffness"]
    );
    assert_eq!(
        keys(&v["pitch"]),
        ["central_film", "hertz_pressure", "max_effective_viscosity"]
    );
    assert_eq!(
        keys(&v["cycle"][0]),
        ["damping", "pairs", "roll_angle", "ste", "stiffness", "zeta"]
    );
    assert_eq!(v["conditions"]["model"], "pitch");
    assert!(r.cycle.len() >= 200);
    let g = gear();
    let d_roll = g.base_pitch / g.pinion.base_radius / r.cycle.len() as f64;
    for w in r.cycle.windows(2) {
        // even spacing to round-off
        assert!(((w[1].roll_angle - w[0].roll_angle) - d_roll).abs() < 1e-12);
    }
    let (_, _, pass) = baseline_model();
    let at = pass.eval(g.pitch_point, Side::Right);
    assert_eq!(r.pitch.central_film, at.central_film);
    // LK2011 sec. 3: 0.8 GPa at 300 N m (docs/model.md sec. 7); K5 gives 0.775.
    assert!((r.pitch.hertz_pressure / 0.8e9 - 1.0).abs() < 0.05);
}

/// Sign conventions of eqs. (4), (7), (9): F_sn = sum A eta* (U2 - U1)/h
/// is D_n (U2 - U1) exactly (U2 - U1 does not depend on x; tolerance 1e-9
/// relative, round-off of the sums; the speeds at the position where each
/// knot was computed), positive before the pitch point (the
/// gear flank is faster there, u2 > u1, so the film drags the pinion flank
/// forward: F1n > 0 accelerates the pinion in eq. 1a) and negative after it.
#[test]
fn sliding_traction_is_damping_times_sliding_velocity() {
    let (params, _, pass) = baseline_model();
    let g = gear();
    let k = pass.knots();
    for (i, (s, v)) in k.iter().enumerate() {
        // The right limit at a break holds the first step after it
        // (`damping::tooth_pass`): its speeds are those one knot later.
        let at = if i > 0 && k[i - 1].0 == *s {
            k[i + 1].0
        } else {
            *s
        };
        let (u1, u2) = g.surface_speeds(at, params.nominal_speed);
        let expect = v.damping * (u2 - u1);
        assert!(
            (v.sliding_traction - expect).abs() <= 1e-9 * v.sliding_traction.abs().max(1e-6),
            "s = {s}: F_s {} vs D (U2 - U1) {expect}",
            v.sliding_traction
        );
        if *s < g.pitch_point - 1e-9 {
            assert!(v.sliding_traction > 0.0, "s = {s}");
        } else if *s > g.pitch_point + 1e-9 {
            assert!(v.sliding_traction < 0.0, "s = {s}");
        }
    }
}
