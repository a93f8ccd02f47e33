//! `gearpair stiffness`: the tooth compliances along the path of contact and
//! the mesh stiffness at a torque (docs/fmu.md "The stiffness command";
//! docs/stiffness.md for the models).
//!
//! Per unit face width, SI: compliances in m^2/N, stiffnesses in N/m^2.
//! Each position gives both teeth's terms (gear::pem R2-R5 for `pem`,
//! gear::stiffness P2-P6 for `simple`) with the contact term at the line
//! load W / b, W = T1 / r_b1 (the pair carrying the whole load, as the FE
//! reference's pair values); `pair_stiffness` = 1 / (sum of both teeth's
//! terms). ISO 6336 has no per-tooth terms (null), only the pair c'.
//! `mesh` is k(t)'s extremes and mean over a cycle at the torque, from the
//! load distribution of the model (coupled, nonlinear for `pem`).

use super::Report;
use crate::gear::{
    GearPair, GeneratedToothPem, GeometryError, PotentialEnergyModel, build_mesh_table, iso6336,
    summarize,
};
use crate::model::params::{ModelParameters, StiffnessModel};
use serde::Serialize;

/// Points along the path of contact besides the labelled ones.
pub const PATH_SAMPLES: usize = 40;

/// Which model the command reports.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ReportModel {
    /// The refined PEM (the FMU default, stiffnessModel 0).
    Pem,
    /// ISO 6336-1 method B (stiffnessModel 1).
    Iso,
    /// The simple PEM (stiffnessModel 2).
    Simple,
}

impl ReportModel {
    /// The model of a stiffnessModel code.
    pub fn of(model: StiffnessModel) -> Self {
        match model {
            StiffnessModel::PotentialEnergy => Self::Pem,
            StiffnessModel::Iso6336 => Self::Iso,
            StiffnessModel::SimplePotentialEnergy => Self::Simple,
        }
    }
    pub fn parse(text: &str) -> Option<Self> {
        match text {
            "pem" => Some(Self::Pem),
            "iso" => Some(Self::Iso),
            "simple" => Some(Self::Simple),
            _ => None,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Self::Pem => "pem",
            Self::Iso => "iso",
            Self::Simple => "simple",
        }
    }
    fn stiffness_model(self) -> StiffnessModel {
        match self {
            Self::Pem => StiffnessModel::PotentialEnergy,
            Self::Iso => StiffnessModel::Iso6336,
            Self::Simple => StiffnessModel::SimplePotentialEnergy,
        }
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct Conditions {
    pub torque_nm: f64,
    pub model: &'static str,
}

/// One tooth's terms \[m^2/N\]; null where the model has none (ISO).
#[derive(Clone, Copy, Debug, Serialize)]
pub struct ToothReport {
    pub structural: Option<f64>,
    pub body: Option<f64>,
    pub beam: Option<f64>,
    pub contact: Option<f64>,
}

impl ToothReport {
    const NONE: ToothReport = ToothReport {
        structural: None,
        body: None,
        beam: None,
        contact: None,
    };
    fn new(body: f64, beam: f64, contact: f64) -> Self {
        ToothReport {
            structural: Some(body + beam),
            body: Some(body),
            beam: Some(beam),
            contact: Some(contact),
        }
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct PositionReport {
    pub label: &'static str,
    /// Position along the LOA from T1 \[m\].
    pub s: f64,
    /// Contact radius on the pinion and on the gear \[m\].
    pub radius1: f64,
    pub radius2: f64,
    pub tooth1: ToothReport,
    pub tooth2: ToothReport,
    /// \[N/m^2\].
    pub pair_stiffness: f64,
}

#[derive(Clone, Debug, Serialize)]
pub struct MeshReport {
    /// \[N/m^2\].
    pub k_min: f64,
    pub k_mean: f64,
    pub k_max: f64,
    /// Peak-to-peak loaded STE at the torque \[m\].
    pub loaded_ste_peak_to_peak: f64,
}

#[derive(Clone, Debug, Serialize)]
pub struct StiffnessReport {
    pub conditions: Conditions,
    pub positions: Vec<PositionReport>,
    pub mesh: MeshReport,
}

/// The report for the example pair (the default parameters) at pinion
/// torque `torque` \[N m\] with `model`.
pub fn run_stiffness(torque: f64, model: ReportModel) -> Result<StiffnessReport, GeometryError> {
    stiffness_report(&ModelParameters::default(), torque, model)
}

/// The report for the pair of `params` at pinion torque `torque` \[N m\].
pub fn stiffness_report(
    params: &ModelParameters,
    torque: f64,
    model: ReportModel,
) -> Result<StiffnessReport, GeometryError> {
    if !torque.is_finite() {
        return Err(GeometryError {
            field: "T1",
            value: torque,
            reason: "the torque must be finite".into(),
        });
    }
    let g = GearPair::new(params)?;
    let b = g.face_width;
    let line_load = g.normal_load(torque.abs()) / b;
    let labelled = [
        ("SAP", g.sap),
        ("LPSTC", g.lpstc),
        ("pitch", g.pitch_point),
        ("HPSTC", g.hpstc),
        ("tip", g.pinion_tip),
    ];
    let mut points: Vec<(&'static str, f64)> = (0..=PATH_SAMPLES)
        .map(|i| ("", g.sap + g.path_length() * i as f64 / PATH_SAMPLES as f64))
        .filter(|&(_, s)| labelled.iter().all(|&(_, l)| (l - s).abs() > 1e-9))
        .chain(labelled)
        .collect();
    points.sort_by(|a, b| a.1.total_cmp(&b.1));
    let refined = GeneratedToothPem::new(&g, params.bore_condition);
    let simple = PotentialEnergyModel::new(&g);
    let iso_pair = iso6336(&g).single;
    let contact_load = line_load.max(crate::gear::stiffness::MIN_CONTACT_LINE_LOAD);
    let positions = points
        .into_iter()
        .map(|(label, s)| {
            let (tooth1, tooth2, pair) = match model {
                ReportModel::Pem => {
                    let p = refined.pair(&g, s);
                    let [c1, c2] = p.contact(contact_load);
                    (
                        ToothReport::new(p.pinion.body, p.pinion.beam(), c1),
                        ToothReport::new(p.gear.body, p.gear.beam(), c2),
                        1.0 / p.compliance(contact_load),
                    )
                }
                ReportModel::Simple => {
                    // Whole-face compliances [m/N] times b = per unit width.
                    let p = simple.pair(&g, s);
                    let tooth = |t: &crate::gear::ToothCompliance| {
                        ToothReport::new(
                            t.fillet * b,
                            (t.bending + t.shear + t.axial) * b,
                            0.5 * p.hertz * b,
                        )
                    };
                    (tooth(&p.pinion), tooth(&p.gear), 1.0 / (p.total() * b))
                }
                ReportModel::Iso => (ToothReport::NONE, ToothReport::NONE, iso_pair),
            };
            PositionReport {
                label,
                s,
                radius1: g.radius1(s),
                radius2: g.radius2(s),
                tooth1,
                tooth2,
                pair_stiffness: pair,
            }
        })
        .collect();
    let q = ModelParameters {
        stiffness_model: model.stiffness_model(),
        ..params.clone()
    };
    let table = build_mesh_table(&g, &q, torque, params.mesh_samples)?;
    let summary = summarize(&table);
    Ok(StiffnessReport {
        conditions: Conditions {
            torque_nm: torque,
            model: model.name(),
        },
        positions,
        mesh: MeshReport {
            k_min: summary.min_stiffness / b,
            k_mean: summary.mean_stiffness / b,
            k_max: summary.max_stiffness / b,
            loaded_ste_peak_to_peak: summary.loaded_ste_peak_to_peak,
        },
    })
}

impl Report for StiffnessReport {
    /// Per unit face width in um/(N/mm) and N/(mm um), the labelled points.
    fn text(&self) -> String {
        let c = |v: Option<f64>| v.map_or("-".to_string(), |x| format!("{:.4}", x / 1e-9));
        let mut s = format!(
            "torque {} N m, model {}; compliances um/(N/mm), stiffness N/(mm um)\n\
             label  s[mm]   body1  beam1  contact1 body2  beam2  contact2 k_pair\n",
            self.conditions.torque_nm, self.conditions.model
        );
        for p in self.positions.iter().filter(|p| !p.label.is_empty()) {
            s.push_str(&format!(
                "{:6} {:7.3} {} {} {}   {} {} {}   {:.3}\n",
                p.label,
                p.s * 1e3,
                c(p.tooth1.body),
                c(p.tooth1.beam),
                c(p.tooth1.contact),
                c(p.tooth2.body),
                c(p.tooth2.beam),
                c(p.tooth2.contact),
                p.pair_stiffness / 1e9
            ));
        }
        s.push_str(&format!(
            "mesh k_min / k_mean / k_max = {:.3} / {:.3} / {:.3}\n",
            self.mesh.k_min / 1e9,
            self.mesh.k_mean / 1e9,
            self.mesh.k_max / 1e9
        ));
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The report's pitch-point pair equals the model's own pair stiffness,
    /// structural = body + beam, and the mesh mean equals the FMU table's
    /// k_m per width (the same functions, to rounding).
    #[test]
    fn report_is_consistent_with_the_models() {
        let r = run_stiffness(300.0, ReportModel::Pem).unwrap();
        let labels: Vec<_> = r.positions.iter().filter(|p| !p.label.is_empty()).collect();
        assert_eq!(labels.len(), 5);
        let pitch = labels.iter().find(|p| p.label == "pitch").unwrap();
        let t = pitch.tooth1;
        assert!((t.structural.unwrap() - t.body.unwrap() - t.beam.unwrap()).abs() < 1e-20);
        let sum = [pitch.tooth1, pitch.tooth2]
            .iter()
            .map(|t| t.structural.unwrap() + t.contact.unwrap())
            .sum::<f64>();
        assert!((pitch.pair_stiffness * sum - 1.0).abs() < 1e-12);
        let p = ModelParameters::default();
        let m = crate::gear::mesh_model_from_gear(&p).unwrap();
        assert!((r.mesh.k_mean * p.face_width / m.mean_stiffness - 1.0).abs() < 1e-12);
        assert!(r.positions.windows(2).all(|w| w[0].s < w[1].s));
        let iso = run_stiffness(300.0, ReportModel::Iso).unwrap();
        assert!(iso.positions[0].tooth1.body.is_none());
    }
}
