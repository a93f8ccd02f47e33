//! The damping study (docs/fmu.md "The damping study command") and the contact
//! profiles behind LK2011's contact-point figure, as library functions that
//! take the pair's parameters and the operating point and return
//! serializable reports; `src/bin/gearpair.rs` prints them (JSON or text).

use serde::Serialize;

use super::Report;
use crate::gear::GearPair;
use crate::mesh::damping::{self, DampingError, ModalData, Side, ToothPass};
use crate::mesh::operating_map::{MapOptions, OperatingMap, OperatingPoint};
use crate::mesh::pipeline;
use crate::model::error::ModelError;
use crate::model::mesh_model::MeshModel;
use crate::model::params::{DampingModel, ModelParameters};

/// Samples of the mesh cycle in the report (docs/fmu.md: at least 200).
pub const CYCLE_SAMPLES: usize = 400;

/// Operating point of a study, in the command line's display units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StudyConditions {
    pub speed_rpm: f64,
    pub torque_nm: f64,
    pub oil_temp_c: f64,
    /// `EhlPitch` ("pitch") or `EhlFull` ("full").
    pub model: DampingModel,
}

impl StudyConditions {
    /// The model parameters of this operating point: `base` (the pair, its
    /// lubricant and every other parameter) at the given speed
    /// (nominalSpeed), torque (T1), oil temperature and damping model.
    pub fn apply(&self, base: &ModelParameters) -> ModelParameters {
        ModelParameters {
            nominal_speed: self.speed_rpm * std::f64::consts::PI / 30.0,
            nominal_torque: self.torque_nm,
            oil_temperature: self.oil_temp_c + 273.15,
            damping_model: self.model,
            ..base.clone()
        }
    }

    /// The LK2011 example (`ModelParameters::default`) at this point.
    pub fn parameters(&self) -> ModelParameters {
        self.apply(&ModelParameters::default())
    }
}

pub fn model_name(model: DampingModel) -> &'static str {
    match model {
        DampingModel::ConstantZeta => "constant",
        DampingModel::EhlPitch => "pitch",
        DampingModel::EhlFull => "full",
    }
}

#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct ConditionsJson {
    pub speed_rpm: f64,
    pub torque_nm: f64,
    pub oil_temp_c: f64,
    pub model: &'static str,
}

#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct ZetaJson {
    pub mean: f64,
    pub max: f64,
    pub min: f64,
    pub harmonics: [f64; 3],
}

#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct MeshJson {
    pub contact_ratio: f64,
    pub mean_stiffness: f64,
    pub equivalent_mass: f64,
}

#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct PitchJson {
    pub hertz_pressure: f64,
    pub central_film: f64,
    pub max_effective_viscosity: f64,
}

#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct CycleSampleJson {
    pub roll_angle: f64,
    pub pairs: usize,
    pub stiffness: f64,
    pub ste: f64,
    pub damping: f64,
    pub zeta: f64,
}

/// The JSON object of `gearpair study` (docs/fmu.md), SI units, zeta as a fraction.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct StudyReport {
    pub conditions: ConditionsJson,
    pub zeta: ZetaJson,
    pub mesh: MeshJson,
    pub pitch: PitchJson,
    pub cycle: Vec<CycleSampleJson>,
}

/// The study's error for a damping model without EHL tables.
fn ehl_model_required(model: DampingModel) -> ModelError {
    DampingError::Parameter {
        field: "dampingModel",
        value: model.code() as f64,
        reason: "the study needs an EHL damping model (pitch or full)".into(),
    }
    .into()
}

/// Runs the study of the pair of `base` at `c`: builds the mesh model with
/// the EHL damping at the operating point, then samples zeta (LK2011 eq.
/// 14) over one mesh period. Mean, extremes and harmonics are exact
/// integrals over the piecewise-linear table (`damping::cycle_stats`), not
/// statistics of the samples.
pub fn run_study(base: &ModelParameters, c: &StudyConditions) -> Result<StudyReport, ModelError> {
    if c.model == DampingModel::ConstantZeta {
        return Err(ehl_model_required(c.model));
    }
    let params = c.apply(base);
    let init = pipeline::initialize(&params)?;
    let pass = init
        .pass
        .as_ref()
        .ok_or_else(|| ehl_model_required(c.model))?;
    study_report(c, &params, &init.gears, &init.mesh, pass)
}

/// The study report of an already built mesh model and its tooth pass
/// (`pipeline::initialize` of `c.apply(base)`, possibly with other
/// numerical options): zeta of `c.model` over the cycle of `model.table`,
/// the "pitch" values from the pass at the pitch point (where the pass has
/// a knot: pure rolling, eta* = eta).
pub fn study_report(
    c: &StudyConditions,
    params: &ModelParameters,
    gear: &GearPair,
    model: &MeshModel,
    pass: &ToothPass,
) -> Result<StudyReport, ModelError> {
    if c.model == DampingModel::ConstantZeta {
        return Err(ehl_model_required(c.model));
    }
    let at_pitch = pass.eval(gear.pitch_point, Side::Right);
    report_from_table(
        c,
        params,
        model,
        (at_pitch.central_film, at_pitch.max_effective_viscosity),
    )
}

/// The study through the operating map (`gearpair study --map`): the
/// map range of the conditions (`pipeline::map_range`: derived from the
/// start point unless the parameters set it) is built with the default options, and the report comes
/// from the map's interpolated table at the conditions, with k_m from that
/// table; the "pitch" film and viscosity are the table's at the pitch
/// point. At a map node this equals `run_study` to the table's accuracy
/// (tests/operating_map.rs), elsewhere to the interpolation error
/// (docs/damping.md, "Operating map").
pub fn run_study_map(
    base: &ModelParameters,
    c: &StudyConditions,
) -> Result<StudyReport, ModelError> {
    if c.model == DampingModel::ConstantZeta {
        return Err(ehl_model_required(c.model));
    }
    let params = c.apply(base);
    let range = pipeline::map_range(&params)?;
    let map = OperatingMap::build(&params, &range, &MapOptions::default())?;
    let op = OperatingPoint {
        speed: params.nominal_speed,
        torque: params.nominal_torque,
        oil_temperature: params.oil_temperature,
    };
    let (table, _) = map.table_at(&op);
    let mut model = crate::gear::mesh_model_from_gear(&params)?;
    model.mean_stiffness = table.period_mean(|p| p.stiffness);
    model.table = table;
    let gear = GearPair::new(&params)?;
    let phase = model.table.wrap(gear.pitch_point - gear.sap);
    let p = model.table.eval(phase);
    let at_pitch = p
        .pairs
        .iter()
        .filter(|q| q.in_contact)
        .min_by(|a, b| {
            (a.position - gear.pitch_point)
                .abs()
                .total_cmp(&(b.position - gear.pitch_point).abs())
        })
        .map(|q| (q.central_film, q.max_effective_viscosity))
        .unwrap_or((0.0, 0.0));
    report_from_table(c, &params, &model, at_pitch)
}

/// The report of a mesh model whose table holds the damping, with the
/// pitch-point (central film \[m\], max eta* \[Pa s\]).
fn report_from_table(
    c: &StudyConditions,
    params: &ModelParameters,
    model: &MeshModel,
    (pitch_film, pitch_viscosity): (f64, f64),
) -> Result<StudyReport, ModelError> {
    let modal = ModalData::from_model(model, params);
    let stats = damping::cycle_stats(&model.table, |p| modal.zeta(c.model, p));
    let rb1 = model.base_radius1;
    let pb = model.base_pitch;
    let cycle = (0..CYCLE_SAMPLES)
        .map(|i| {
            let phase = pb * i as f64 / CYCLE_SAMPLES as f64;
            let p = model.table.eval(phase);
            CycleSampleJson {
                roll_angle: (model.sap_position + phase) / rb1,
                pairs: p.pair_count(),
                stiffness: p.stiffness,
                ste: p.ste,
                damping: p.total_damping(),
                zeta: modal.zeta(c.model, &p),
            }
        })
        .collect();
    Ok(StudyReport {
        conditions: ConditionsJson {
            speed_rpm: c.speed_rpm,
            torque_nm: c.torque_nm,
            oil_temp_c: c.oil_temp_c,
            model: model_name(c.model),
        },
        zeta: ZetaJson {
            mean: stats.mean,
            max: stats.max,
            min: stats.min,
            harmonics: stats.harmonics,
        },
        mesh: MeshJson {
            contact_ratio: model.contact_ratio,
            mean_stiffness: model.mean_stiffness,
            equivalent_mass: model.equivalent_mass,
        },
        pitch: PitchJson {
            hertz_pressure: model.pitch_hertz_pressure,
            central_film: pitch_film,
            max_effective_viscosity: pitch_viscosity,
        },
        cycle,
    })
}

/// One point of the path of contact for the contact-point figure.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct PathPointJson {
    /// Contact position s from T1 \[m\] and pinion roll angle s/r_b1 \[rad\].
    pub position: f64,
    pub roll_angle: f64,
    /// Load of the pair \[N\] and its Hertz pressure \[Pa\].
    pub load: f64,
    pub hertz_pressure: f64,
    pub slide_to_roll: f64,
    /// D_n \[N s/m\], central film \[m\], max eta* \[Pa s\] from the tooth pass.
    pub damping: f64,
    pub central_film: f64,
    pub max_effective_viscosity: f64,
    /// F_sn, F_rn \[N\] from the tooth pass (LK2011 eq. 9).
    pub sliding_traction: f64,
    pub rolling_traction: f64,
}

/// Full EHL profiles at one contact position.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct SnapshotJson {
    pub label: &'static str,
    /// At a load jump: "left" (before) or "right" (first step after);
    /// "right" at the SAP (the pair has just entered); else "none".
    pub side: &'static str,
    pub position: f64,
    pub roll_angle: f64,
    pub x: Vec<f64>,
    pub p: Vec<f64>,
    pub h: Vec<f64>,
    pub eta_star: Vec<f64>,
}

/// The JSON object of `gearpair profiles`.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct ProfilesReport {
    pub conditions: ConditionsJson,
    pub path: Vec<PathPointJson>,
    pub snapshots: Vec<SnapshotJson>,
}

/// Offset past a load break, as a fraction of the base pitch, at which a
/// snapshot asks for the break's right limit (far below one pass step).
const SNAPSHOT_OFFSET: f64 = 1.0e-9;

/// Points along the path in the profiles report.
pub const PATH_SAMPLES: usize = 300;

/// The contact-point study: Hertz pressure, |SRR| and the pass results along
/// the path, and p(x), h(x), eta*(x) at the SAP, halfway SAP-LPSTC, LPSTC,
/// the pitch point and HPSTC (LK2011's contact-point figure).
pub fn run_profiles(
    base: &ModelParameters,
    c: &StudyConditions,
) -> Result<ProfilesReport, ModelError> {
    let params = ModelParameters {
        damping_model: DampingModel::EhlPitch,
        ..c.apply(base)
    };
    let gear = GearPair::new(&params)?;
    let model = crate::gear::mesh_model(&gear, &params)?;
    // At LPSTC the snapshot is the right limit (the first transient step
    // after the load rises: the squeeze ripples of docs/model.md sec. 8); asking
    // for it a hair after the break makes the pass take it there. At HPSTC
    // it is the left limit, the single-pair load (about the pitch point's
    // pressure, docs/model.md sec. 8).
    let just_after = SNAPSHOT_OFFSET * gear.base_pitch;
    let labels: [(&'static str, f64, &'static str); 5] = [
        ("SAP", gear.sap, "right"),
        ("SAP-LPSTC", 0.5 * (gear.sap + gear.lpstc), "none"),
        ("LPSTC", gear.lpstc + just_after, "right"),
        ("pitch point", gear.pitch_point, "none"),
        ("HPSTC", gear.hpstc, "left"),
    ];
    let mut labels = labels;
    // The pass returns snapshots in position order (the pitch point may lie
    // outside LPSTC..HPSTC for other gears).
    labels.sort_by(|a, b| a.1.total_cmp(&b.1));
    let wanted: Vec<f64> = labels.iter().map(|l| l.1).collect();
    let pass = pipeline::ehl_pass(&gear, &params, &model.table, &wanted)?;
    let rb1 = gear.pinion.base_radius;
    let path = (0..=PATH_SAMPLES)
        .map(|i| {
            let s = gear.sap + gear.path_length() * i as f64 / PATH_SAMPLES as f64;
            // Right limits, except at the tip where the pair leaves.
            let side = if i == PATH_SAMPLES {
                Side::Left
            } else {
                Side::Right
            };
            let load = damping::pair_load(&gear, &model.table, s, side);
            let v = pass.eval(s, side);
            PathPointJson {
                position: s,
                roll_angle: s / rb1,
                load,
                hertz_pressure: gear.hertz(s, load).max_pressure,
                slide_to_roll: gear.slide_to_roll_ratio(s),
                damping: v.damping,
                central_film: v.central_film,
                max_effective_viscosity: v.max_effective_viscosity,
                sliding_traction: v.sliding_traction,
                rolling_traction: v.rolling_traction,
            }
        })
        .collect();
    // Snapshots come sorted by position, as the labels are.
    let snapshots = labels
        .iter()
        .zip(pass.snapshots.iter())
        .map(|((label, _, side), (s, sol))| SnapshotJson {
            label,
            side,
            position: *s,
            roll_angle: s / rb1,
            x: sol.x.clone(),
            p: sol.p.clone(),
            h: sol.h.clone(),
            eta_star: sol.eta_star.clone(),
        })
        .collect();
    Ok(ProfilesReport {
        conditions: ConditionsJson {
            speed_rpm: c.speed_rpm,
            torque_nm: c.torque_nm,
            oil_temp_c: c.oil_temp_c,
            model: model_name(params.damping_model),
        },
        path,
        snapshots,
    })
}

impl ConditionsJson {
    /// One line: "2000 rpm, 300 N m, 50 degC, model full".
    pub fn text(&self) -> String {
        format!(
            "{} rpm, {} N m, {} degC, model {}",
            self.speed_rpm, self.torque_nm, self.oil_temp_c, self.model
        )
    }
}

impl Report for StudyReport {
    fn text(&self) -> String {
        let z = &self.zeta;
        let m = &self.mesh;
        let p = &self.pitch;
        format!(
            "damping study at {}\n\
             zeta mean / min / max       {:.4e} / {:.4e} / {:.4e}\n\
             zeta harmonics a1 a2 a3     {:.3e} {:.3e} {:.3e}\n\
             contact ratio               {:.4}\n\
             mean mesh stiffness         {:.4} N/um\n\
             equivalent mass             {:.4} kg\n\
             pitch: Hertz pressure       {:.4} GPa\n\
             pitch: central film         {:.4} um\n\
             pitch: max eta*             {:.4e} Pa s\n\
             ({} samples of the mesh cycle with --json)\n",
            self.conditions.text(),
            z.mean,
            z.min,
            z.max,
            z.harmonics[0],
            z.harmonics[1],
            z.harmonics[2],
            m.contact_ratio,
            m.mean_stiffness * 1e-6,
            m.equivalent_mass,
            p.hertz_pressure * 1e-9,
            p.central_film * 1e6,
            p.max_effective_viscosity,
            self.cycle.len()
        )
    }
}

impl Report for ProfilesReport {
    fn text(&self) -> String {
        let mut s = format!(
            "contact profiles at {}\n\
             position   roll angle  p max     h min    eta* max\n\
             [mm]       [deg]       [GPa]     [um]     [Pa s]\n",
            self.conditions.text()
        );
        for snap in &self.snapshots {
            let max = |v: &[f64]| v.iter().copied().fold(f64::NAN, f64::max);
            let min = |v: &[f64]| v.iter().copied().fold(f64::NAN, f64::min);
            s.push_str(&format!(
                "{:<10.4} {:<11.3} {:<9.4} {:<8.4} {:<10.3e} {}\n",
                snap.position * 1e3,
                snap.roll_angle.to_degrees(),
                max(&snap.p) * 1e-9,
                min(&snap.h) * 1e6,
                max(&snap.eta_star),
                snap.label
            ));
        }
        s.push_str(&format!(
            "({} points along the path and the profiles p, h, eta* with --json)\n",
            self.path.len()
        ));
        s
    }
}
