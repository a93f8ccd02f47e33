//! `gearpair sensitivity` (docs/fmu.md, "The sensitivity command"): how the
//! EHL damping ratio zeta (LK2011 eq. 14) of the example pair moves with the
//! inputs that nobody publishes for it, or that carry measurement
//! uncertainty, at one operating point.
//!
//! For each input x the command reports the logarithmic sensitivities
//!
//! ```text
//! S = d ln(zeta_stat) / d ln(x)
//!   ~ [ln zeta_stat(x e^h) - ln zeta_stat(x e^-h)] / (2 h),    h = SENSITIVITY_STEP
//! ```
//!
//! for zeta_stat = the cycle mean and the cycle maximum (`damping::cycle_stats`
//! over the mesh table), a central difference in ln(x), and the same with
//! h/2 (the step-halving check: the two differ by the truncation error
//! S''' h^2/8 plus the pass's discretisation noise over 2h). Each value of
//! zeta is one full initialization: load table, transient tooth pass at
//! the perturbed inputs, EHL fill (the pipeline of the FMU).
//!
//! The inputs and what "moving" them means:
//! - `tau0`: the Eyring stress; `eta0`, `alpha1`, `alpha2`, `pt`: the
//!   two-slope constants of eq. (5) at the oil temperature (an override of
//!   the ATF row; pa and pb stay, so `pt` moves the high-pressure line);
//! - `J`: J1 and J2 together (zeta ~ 1/sqrt(m_e), m_e ~ J: S = -1/2 for
//!   both damping models, since the pass does not depend on J);
//! - `meanMeshStiffness`: a scale factor on k(t) of the load table (the
//!   loaded STE follows, k = T1/(r1 (e_hat - e))); the pair loads and so
//!   D_n do not change, hence S = -1/2 (zeta ~ 1/sqrt(k_m), eq. 14);
//! - `faceWidth` (J held: the inertias are parameters of their own),
//!   `youngsModulus` (stiffness and the contact modulus E').
//!
//! Evaluations run on threads across inputs; each is deterministic and
//! independent, so the results do not depend on the thread count.

use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use serde::Serialize;

use super::Report;
use super::study::{ConditionsJson, StudyConditions, model_name};
use crate::gear::{self, GearPair};
use crate::lubricant::Lubricant;
use crate::mesh::damping::{self, ModalData};
use crate::mesh::pipeline;
use crate::model::error::{DampingError, ModelError};
use crate::model::mesh_model::MeshModel;
use crate::model::params::{DampingModel, ModelParameters};

/// Why the sensitivity analysis gave no answer: the default point fails
/// (the model's own error), or one perturbed point does (which one, and why).
#[derive(Clone, Debug, PartialEq)]
pub enum SensitivityError {
    Model(ModelError),
    /// The initialization at `point` (e.g. "alpha1 x 1.1") failed.
    Point {
        point: String,
        source: ModelError,
    },
}

impl std::fmt::Display for SensitivityError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SensitivityError::Model(e) => e.fmt(f),
            SensitivityError::Point { point, .. } => {
                write!(f, "the initialization with {point} failed")
            }
        }
    }
}

impl std::error::Error for SensitivityError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            SensitivityError::Model(e) => e.source(),
            SensitivityError::Point { source, .. } => Some(source),
        }
    }
}

impl From<ModelError> for SensitivityError {
    fn from(e: ModelError) -> Self {
        SensitivityError::Model(e)
    }
}

/// Central-difference step h in ln(x) (5%): large against the pass's
/// discretisation noise in ln zeta, small for the truncation error
/// S''' h^2/6 of the near-power-law dependences. The pass's error itself is
/// larger (zeta's mean moves by 0.26% at 2000 rpm, 50 degC when both of its
/// Courant numbers are halved, `tests/damping_convergence.rs`), but a
/// difference sees only the part that does not vary smoothly with the
/// inputs: at most ~2e-4 in ln zeta, by the step halving of the means at
/// 500 and 2000 rpm (docs/sensitivity.md), i.e. ~4e-3 in S.
pub const SENSITIVITY_STEP: f64 = 0.05;

/// One input of the sensitivity analysis (names as docs/fmu.md).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    Tau0,
    Eta0,
    Alpha1,
    Alpha2,
    Pt,
    /// J1 and J2 together.
    J,
    /// A scale factor on the stiffness table.
    MeanMeshStiffness,
    FaceWidth,
    YoungsModulus,
}

impl Input {
    /// Every input, in the order of the report.
    pub const ALL: [Input; 9] = [
        Input::Tau0,
        Input::Eta0,
        Input::Alpha1,
        Input::Alpha2,
        Input::Pt,
        Input::J,
        Input::MeanMeshStiffness,
        Input::FaceWidth,
        Input::YoungsModulus,
    ];

    /// The name in the report (docs/fmu.md).
    pub fn name(self) -> &'static str {
        match self {
            Input::Tau0 => "tau0",
            Input::Eta0 => "eta0",
            Input::Alpha1 => "alpha1",
            Input::Alpha2 => "alpha2",
            Input::Pt => "pt",
            Input::J => "J",
            Input::MeanMeshStiffness => "meanMeshStiffness",
            Input::FaceWidth => "faceWidth",
            Input::YoungsModulus => "youngsModulus",
        }
    }

    pub fn from_name(name: &str) -> Option<Input> {
        Input::ALL.into_iter().find(|i| i.name() == name)
    }

    /// A physically plausible range of the input, as factors (low, high) on
    /// the default, and its basis (docs/sensitivity.md).
    pub fn plausible_range(self) -> (f64, f64, &'static str) {
        match self {
            Input::Tau0 => (
                0.4,
                4.0,
                "2-20 MPa: a few MPa is typical of mineral oils and ATFs; Eyring stresses fitted to \
                 traction data rise with pressure towards 10-20 MPa at GPa pressures (Evans and \
                 Johnson 1986); our HPSTC/pitch eta* ratio (0.020 at 5 MPa) would be LK2011's 0.1 \
                 at about 24 MPa, above the range (0.083 at 20 MPa; docs/damping.md)",
            ),
            Input::Eta0 => (
                0.9,
                1.1,
                "+-3 K of contact-inlet temperature about the oil temperature: d ln(eta0)/dT = \
                 -0.04/K between the ATF's 25 and 50 degC rows (LK2011 Table 2)",
            ),
            Input::Alpha1 => (
                0.9,
                1.1,
                "+-10%: the spread of a pressure-viscosity coefficient between measurements and \
                 definitions of alpha (assumption)",
            ),
            Input::Alpha2 => (0.9, 1.1, "+-10%, as alpha1 (assumption)"),
            Input::Pt => (0.9, 1.1, "+-10%, as alpha1 (assumption)"),
            Input::J => (
                0.6,
                1.5,
                "0.6: a web-and-rim gear body instead of a solid disk; 1.5: hub and shaft \
                 inertia added (LK2011 give no inertias; assumption)",
            ),
            Input::MeanMeshStiffness => (
                0.8,
                1.1,
                "0.8: kept from the simple-PEM analysis, where it was the plane-strain \
                 finite-element mean stiffness with the teeth interacting (13.62 N/(mm um)) \
                 against independent pairs (FE 16.45, simple PEM 15.23); the default refined \
                 PEM couples the teeth (12.68 N/(mm um) at the FE's load, 7% below it), so the FE \
                 supports x1.07 and the 0.8 end has no basis now (its zeta is an upper bound); \
                 1.1: above the FE's x1.07 (docs/stiffness.md)",
            ),
            Input::FaceWidth => (
                0.9,
                1.0,
                "an effective (loaded) width down to 90% of the 20 mm of LK2011 Table 1 \
                 (edge relief, misalignment); never wider",
            ),
            Input::YoungsModulus => (
                200.0 / 207.0,
                210.0 / 207.0,
                "200-210 GPa: carbon and case-hardening steels",
            ),
        }
    }
}

/// The inputs of one initialization: the parameters and the stiffness scale.
#[derive(Clone, Debug)]
struct Point {
    params: ModelParameters,
    stiffness_scale: f64,
}

/// The value of a two-slope constant in use: the override, else the ATF row
/// at the oil temperature.
fn lubricant_value(
    params: &ModelParameters,
    pick: impl Fn(&crate::lubricant::AtfRow) -> f64,
    given: Option<f64>,
) -> Result<f64, ModelError> {
    match given {
        Some(v) => Ok(v),
        None => Lubricant::atf_row(params.oil_temperature)
            .map(|row| pick(&row))
            .map_err(ModelError::from),
    }
}

/// `point` with `input` multiplied by `factor`.
fn perturbed(point: &Point, input: Input, factor: f64) -> Result<Point, ModelError> {
    let mut q = point.clone();
    let p = &mut q.params;
    // The inertias in use are pinned (J1 = J2 = 0 means "from the
    // geometry", which would make J's row 0 * factor and let faceWidth move
    // the inertias too): each input moves alone.
    (p.j1, p.j2) = p.inertias();
    let o = p.lubricant_overrides;
    match input {
        Input::Tau0 => p.tau0 *= factor,
        Input::Eta0 => {
            p.lubricant_overrides.eta0 = Some(factor * lubricant_value(p, |r| r.eta0, o.eta0)?)
        }
        Input::Alpha1 => {
            p.lubricant_overrides.alpha1 =
                Some(factor * lubricant_value(p, |r| r.alpha1, o.alpha1)?)
        }
        Input::Alpha2 => {
            p.lubricant_overrides.alpha2 =
                Some(factor * lubricant_value(p, |r| r.alpha2, o.alpha2)?)
        }
        Input::Pt => p.lubricant_overrides.pt = Some(factor * lubricant_value(p, |r| r.pt, o.pt)?),
        Input::J => {
            p.j1 *= factor;
            p.j2 *= factor;
        }
        Input::MeanMeshStiffness => q.stiffness_scale *= factor,
        Input::FaceWidth => p.face_width *= factor,
        Input::YoungsModulus => p.youngs_modulus *= factor,
    }
    Ok(q)
}

/// Multiplies k(t) of the load table by `scale`, keeping
/// k = T1/(r1 (e_hat - e)) (the loaded STE follows), and k_m with it.
fn scale_stiffness(model: &mut MeshModel, scale: f64) {
    for point in model.table.points_mut() {
        point.stiffness *= scale;
        point.loaded_ste = point.ste + (point.loaded_ste - point.ste) / scale;
    }
    model.mean_stiffness *= scale;
}

/// zeta's cycle mean and maximum of one initialization.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ZetaPair {
    pub mean: f64,
    pub max: f64,
}

/// zeta (eq. 14, `ModalData::zeta` of `model`) over the mesh cycle of the
/// mesh model of `point`: the stages of `pipeline::initialize` (geometry,
/// load table, EHL pass, fill) with the stiffness scale after the load table.
fn zeta_of(point: &Point, model: DampingModel) -> Result<ZetaPair, ModelError> {
    let params = &point.params;
    let gears = GearPair::new(params)?;
    let mut mesh = gear::mesh_model(&gears, params)?;
    if point.stiffness_scale != 1.0 {
        scale_stiffness(&mut mesh, point.stiffness_scale);
    }
    let pass = pipeline::ehl_pass(&gears, params, &mesh.table, &[])?;
    damping::fill_table(&mut mesh.table, &gears, &pass);
    let modal = ModalData::from_model(&mesh, params);
    let stats = damping::cycle_stats(&mesh.table, |p| modal.zeta(model, p));
    Ok(ZetaPair {
        mean: stats.mean,
        max: stats.max,
    })
}

/// Evaluates every point, on up to `threads` threads (0: the machine's
/// parallelism); results in the order of `points`, whatever the count.
/// `progress(done, total)` after each point (from the worker threads).
fn evaluate_all(
    points: &[Point],
    model: DampingModel,
    threads: usize,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Vec<Result<ZetaPair, ModelError>> {
    let threads = if threads == 0 {
        std::thread::available_parallelism().map_or(1, |n| n.get())
    } else {
        threads
    }
    .clamp(1, points.len().max(1));
    let results: Mutex<Vec<Option<Result<ZetaPair, ModelError>>>> =
        Mutex::new(vec![None; points.len()]);
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    std::thread::scope(|scope| {
        for _ in 0..threads {
            scope.spawn(|| {
                loop {
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    if k >= points.len() {
                        break;
                    }
                    let r = zeta_of(&points[k], model);
                    results.lock().unwrap_or_else(|e| e.into_inner())[k] = Some(r);
                    progress(done.fetch_add(1, Ordering::Relaxed) + 1, points.len());
                }
            });
        }
    });
    results
        .into_inner()
        .unwrap_or_else(|e| e.into_inner())
        .into_iter()
        .map(|r| r.expect("every index below points.len() is taken by a worker"))
        .collect()
}

/// One row of the report (docs/fmu.md), plus the step-halving check.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SensitivityJson {
    pub input: &'static str,
    /// d ln(zeta mean)/d ln(input) and d ln(zeta max)/d ln(input), step h.
    pub d_ln_mean: f64,
    pub d_ln_max: f64,
    /// The step h in ln(input).
    pub step: f64,
    /// The same with h/2.
    pub d_ln_mean_half_step: f64,
    pub d_ln_max_half_step: f64,
}

/// zeta at the ends of an input's plausible range.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RangeJson {
    pub input: &'static str,
    /// Factors on the default.
    pub low: f64,
    pub high: f64,
    pub zeta_low: ZetaPair,
    pub zeta_high: ZetaPair,
    pub basis: &'static str,
}

/// Every input at the end of its range that raises zeta's mean, together.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CombinedJson {
    /// (input, factor) pairs applied together.
    pub factors: Vec<(&'static str, f64)>,
    pub zeta: ZetaPair,
}

/// The JSON object of `gearpair sensitivity`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SensitivityReport {
    pub conditions: ConditionsJson,
    pub zeta: ZetaPair,
    pub sensitivities: Vec<SensitivityJson>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ranges: Option<Vec<RangeJson>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub combined: Option<CombinedJson>,
}

/// What to compute.
#[derive(Clone, Debug, PartialEq)]
pub struct SensitivityOptions {
    pub inputs: Vec<Input>,
    /// Threads across evaluations (0: the machine's parallelism).
    pub threads: usize,
    /// Also zeta at each input's plausible range ends, and all together.
    pub ranges: bool,
}

impl Default for SensitivityOptions {
    fn default() -> Self {
        SensitivityOptions {
            inputs: Input::ALL.to_vec(),
            threads: 0,
            ranges: false,
        }
    }
}

/// Runs the sensitivity analysis of the pair of `base` at `c` (module
/// header); `progress(done, total)` after each initialization.
pub fn run_sensitivity(
    base: &ModelParameters,
    c: &StudyConditions,
    options: &SensitivityOptions,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<SensitivityReport, SensitivityError> {
    if c.model == DampingModel::ConstantZeta {
        return Err(ModelError::from(DampingError::Parameter {
            field: "dampingModel",
            value: f64::from(c.model.code()),
            reason: "the sensitivity needs an EHL damping model (pitch or full)".into(),
        })
        .into());
    }
    let base = Point {
        params: c.apply(base),
        stiffness_scale: 1.0,
    };
    let h = SENSITIVITY_STEP;
    // Points: base, then per input x e^{-h}, x e^{h}, x e^{-h/2}, x e^{h/2},
    // then the range ends, then the combined point.
    let mut points = vec![base.clone()];
    let mut labels: Vec<String> = vec!["the default inputs".into()];
    for &input in &options.inputs {
        for step in [-h, h, -h / 2.0, h / 2.0] {
            points.push(perturbed(&base, input, step.exp())?);
            labels.push(format!("{} x {}", input.name(), step.exp()));
        }
    }
    if options.ranges {
        for &input in &options.inputs {
            let (lo, hi, _) = input.plausible_range();
            for f in [lo, hi] {
                points.push(perturbed(&base, input, f)?);
                labels.push(format!("{} x {f}", input.name()));
            }
        }
    }
    // The combined point of the ranges is one more initialization.
    let total = points.len() + usize::from(options.ranges);
    let results = evaluate_all(&points, c.model, options.threads, &|done, _| {
        progress(done, total)
    });
    let mut values = Vec::with_capacity(results.len());
    for (r, label) in results.into_iter().zip(&labels) {
        values.push(r.map_err(|source| SensitivityError::Point {
            point: label.clone(),
            source,
        })?);
    }
    let z0 = values[0];
    let slope = |minus: ZetaPair, plus: ZetaPair, step: f64| {
        (
            (plus.mean.ln() - minus.mean.ln()) / (2.0 * step),
            (plus.max.ln() - minus.max.ln()) / (2.0 * step),
        )
    };
    let mut sensitivities = Vec::new();
    for (k, &input) in options.inputs.iter().enumerate() {
        let v = &values[1 + 4 * k..5 + 4 * k];
        let (m, x) = slope(v[0], v[1], h);
        let (m2, x2) = slope(v[2], v[3], h / 2.0);
        sensitivities.push(SensitivityJson {
            input: input.name(),
            d_ln_mean: m,
            d_ln_max: x,
            step: h,
            d_ln_mean_half_step: m2,
            d_ln_max_half_step: x2,
        });
    }
    let (mut ranges, mut combined) = (None, None);
    if options.ranges {
        let first = 1 + 4 * options.inputs.len();
        let mut rows = Vec::new();
        let mut all = base.clone();
        let mut factors = Vec::new();
        for (k, &input) in options.inputs.iter().enumerate() {
            let (lo, hi, basis) = input.plausible_range();
            let (zl, zh) = (values[first + 2 * k], values[first + 2 * k + 1]);
            let raise = if zh.mean >= zl.mean { hi } else { lo };
            all = perturbed(&all, input, raise)?;
            factors.push((input.name(), raise));
            rows.push(RangeJson {
                input: input.name(),
                low: lo,
                high: hi,
                zeta_low: zl,
                zeta_high: zh,
                basis,
            });
        }
        let zeta = zeta_of(&all, c.model).map_err(|source| SensitivityError::Point {
            point: "every input at its zeta-raising end".into(),
            source,
        })?;
        progress(total, total);
        ranges = Some(rows);
        combined = Some(CombinedJson { factors, zeta });
    }
    Ok(SensitivityReport {
        conditions: ConditionsJson {
            speed_rpm: c.speed_rpm,
            torque_nm: c.torque_nm,
            oil_temp_c: c.oil_temp_c,
            model: model_name(c.model),
        },
        zeta: z0,
        sensitivities,
        ranges,
        combined,
    })
}

impl Report for SensitivityReport {
    fn text(&self) -> String {
        let mut s = format!(
            "sensitivity of zeta at {}\n\
             zeta mean {:.4e}, max {:.4e}\n\
             input               d ln(mean)/d ln(x)  d ln(max)/d ln(x)  (step h, h/2)\n",
            self.conditions.text(),
            self.zeta.mean,
            self.zeta.max
        );
        for r in &self.sensitivities {
            s.push_str(&format!(
                "{:<19} {:>8.4} ({:>7.4})  {:>8.4} ({:>7.4})\n",
                r.input, r.d_ln_mean, r.d_ln_mean_half_step, r.d_ln_max, r.d_ln_max_half_step
            ));
        }
        if let Some(ranges) = &self.ranges {
            s.push_str("input               range (x default)   zeta mean at low / high\n");
            for r in ranges {
                s.push_str(&format!(
                    "{:<19} {:.3} .. {:<10.3} {:.4e} / {:.4e}\n",
                    r.input, r.low, r.high, r.zeta_low.mean, r.zeta_high.mean
                ));
            }
        }
        if let Some(c) = &self.combined {
            s.push_str(&format!(
                "every input at its zeta-raising end: zeta mean {:.4e}, max {:.4e}\n",
                c.zeta.mean, c.zeta.max
            ));
        }
        s
    }
}
