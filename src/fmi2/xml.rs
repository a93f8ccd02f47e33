//! Renders modelDescription.xml from the variable table with quick-xml.
//!
//! Element order as `fmi2ModelDescription.xsd` requires: CoSimulation,
//! UnitDefinitions, LogCategories, DefaultExperiment, ModelVariables,
//! ModelStructure. The legal (causality, variability, initial)
//! combinations come from `Variable`; ModelStructure lists exactly the
//! outputs in `Outputs`, and in `InitialUnknowns` the outputs with
//! initial="calculated" plus the calculated parameters (FMI 2.0.4 sec.
//! 2.2.8), by 1-based ScalarVariable index.

use super::MODEL_IDENTIFIER;
use super::guid::guid;
use super::logger::CATEGORIES;
pub use super::variables::format_real;
use super::variables::{
    Causality, Initial, Start, UNITS, VARIABLES, VarType, Variable, value_reference,
};
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, Event};
use std::io;

/// Fixed generation date (xs:dateTime) so the rendering is reproducible and
/// the checked-in file can be compared byte for byte.
pub const GENERATION_DATE_AND_TIME: &str = "2026-12-12T00:00:00Z";

/// DefaultExperiment: 0.015 s is 25 mesh periods at the baseline 2000 rpm
/// with 50 teeth (mesh period 60/(2000 x 50) = 6e-4 s); 1.5e-5 s is 1/40
/// of the mesh period, so the outputs resolve the mesh cycle. 1000 steps:
/// fmpy doubles a DefaultExperiment step until stopTime/stepSize <= 1000.
pub const DEFAULT_STOP_TIME: f64 = 0.015;
pub const DEFAULT_STEP_SIZE: f64 = 1.5e-5;

/// 1-based ScalarVariable index of every variable matching `pred`.
fn indices(pred: impl Fn(&Variable) -> bool) -> Vec<usize> {
    VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| pred(v))
        .map(|(i, _)| i + 1)
        .collect()
}

fn index_of(name: &str) -> usize {
    VARIABLES
        .iter()
        .position(|v| v.name == name)
        .map_or(0, |i| i + 1)
}

fn join(ix: &[usize]) -> String {
    ix.iter()
        .map(usize::to_string)
        .collect::<Vec<_>>()
        .join(" ")
}

/// The complete modelDescription.xml.
pub fn model_description() -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    render(&mut w).expect("writing XML into a Vec cannot fail");
    let mut s = String::from_utf8(w.into_inner()).expect("the XML is UTF-8");
    s.push('\n');
    s
}

fn render(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let guid = guid();
    let tool = format!(
        "gearpair {} (Rust, src/fmi2/xml.rs)",
        env!("CARGO_PKG_VERSION")
    );
    w.create_element("fmiModelDescription")
        .with_attribute(("fmiVersion", "2.0"))
        .with_attribute(("modelName", MODEL_IDENTIFIER))
        .with_attribute(("guid", guid.as_str()))
        .with_attribute((
            "description",
            "Spur gear pair, two torsional degrees of freedom, with mesh damping from a transient EHL solution of each tooth contact (Li and Kahraman 2011)",
        ))
        .with_attribute(("version", env!("CARGO_PKG_VERSION")))
        .with_attribute(("generationTool", tool.as_str()))
        .with_attribute(("generationDateAndTime", GENERATION_DATE_AND_TIME))
        .with_attribute(("variableNamingConvention", "flat"))
        .with_attribute(("numberOfEventIndicators", "0"))
        .write_inner_content(|w| {
            w.create_element("CoSimulation")
                .with_attribute(("modelIdentifier", MODEL_IDENTIFIER))
                .with_attribute(("needsExecutionTool", "false"))
                .with_attribute(("canHandleVariableCommunicationStepSize", "true"))
                .with_attribute(("canInterpolateInputs", "true"))
                .with_attribute(("maxOutputDerivativeOrder", "0"))
                .with_attribute(("canRunAsynchronuously", "false"))
                .with_attribute(("canBeInstantiatedOnlyOncePerProcess", "false"))
                .with_attribute(("canNotUseMemoryManagementFunctions", "true"))
                .with_attribute(("canGetAndSetFMUstate", "true"))
                .with_attribute(("canSerializeFMUstate", "true"))
                .with_attribute(("providesDirectionalDerivative", "false"))
                .write_empty()?;
            render_units(w)?;
            w.create_element("LogCategories").write_inner_content(|w| {
                for (name, description) in CATEGORIES {
                    w.create_element("Category")
                        .with_attribute(("name", name))
                        .with_attribute(("description", description))
                        .write_empty()?;
                }
                Ok(())
            })?;
            let stop = format_real(DEFAULT_STOP_TIME);
            let step = format_real(DEFAULT_STEP_SIZE);
            w.create_element("DefaultExperiment")
                .with_attribute(("startTime", "0.0"))
                .with_attribute(("stopTime", stop.as_str()))
                .with_attribute(("stepSize", step.as_str()))
                .write_empty()?;
            w.create_element("ModelVariables").write_inner_content(|w| {
                for (i, v) in VARIABLES.iter().enumerate() {
                    render_variable(w, i, v)?;
                }
                Ok(())
            })?;
            render_structure(w)
        })?;
    Ok(())
}

fn render_units(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    w.create_element("UnitDefinitions")
        .write_inner_content(|w| {
            for u in UNITS {
                w.create_element("Unit")
                    .with_attribute(("name", u.name))
                    .write_inner_content(|w| {
                        let exps: Vec<(&str, String)> = u
                            .base
                            .iter()
                            .filter(|(_, e)| *e != 0)
                            .map(|(b, e)| (*b, e.to_string()))
                            .collect();
                        w.create_element("BaseUnit")
                            .with_attributes(exps.iter().map(|(b, e)| (*b, e.as_str())))
                            .write_empty()?;
                        for (name, factor, offset) in u.display {
                            let f = format_real(*factor);
                            let o = format_real(*offset);
                            let mut e = w
                                .create_element("DisplayUnit")
                                .with_attribute(("name", *name))
                                .with_attribute(("factor", f.as_str()));
                            if *offset != 0.0 {
                                e = e.with_attribute(("offset", o.as_str()));
                            }
                            e.write_empty()?;
                        }
                        Ok(())
                    })?;
            }
            Ok(())
        })?;
    Ok(())
}

fn render_variable(w: &mut Writer<Vec<u8>>, index: usize, v: &Variable) -> io::Result<()> {
    let vr = value_reference(index).to_string();
    let mut e = w
        .create_element("ScalarVariable")
        .with_attribute(("name", v.name))
        .with_attribute(("valueReference", vr.as_str()))
        .with_attribute(("description", v.description))
        .with_attribute(("causality", v.causality().xml_name()))
        .with_attribute(("variability", v.variability().xml_name()));
    if let Some(initial) = v.initial() {
        e = e.with_attribute(("initial", initial.xml_name()));
    }
    e.write_inner_content(|w| {
        let mut t = w.create_element(v.var_type().xml_name());
        let start = v.start().map(|s| match s {
            Start::Real(x) => format_real(x),
            Start::Integer(n) => n.to_string(),
            Start::String(t) => t,
        });
        let number = |x: f64| match v.var_type() {
            VarType::Integer => format!("{}", x as i64),
            _ => format_real(x),
        };
        let (min, max) = v.xml_bounds();
        let (min, max) = (min.map(number), max.map(number));
        if let Some(u) = v.unit {
            t = t.with_attribute(("unit", u));
        }
        if let Some(d) = v.display_unit {
            t = t.with_attribute(("displayUnit", d));
        }
        if let Some(m) = &min {
            t = t.with_attribute(("min", m.as_str()));
        }
        if let Some(m) = &max {
            t = t.with_attribute(("max", m.as_str()));
        }
        if let Some(s) = &start {
            t = t.with_attribute(("start", s.as_str()));
        }
        t.write_empty()?;
        Ok(())
    })?;
    Ok(())
}

fn render_structure(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    let outputs = indices(|v| v.causality() == Causality::Output);
    let initial_unknowns = indices(|v| {
        v.causality() == Causality::CalculatedParameter
            || (v.causality() == Causality::Output && v.initial() == Some(Initial::Calculated))
    });
    // Outputs have no direct feedthrough: after a step they are functions of
    // the state only (the torques act through the inertias), so their
    // dependency list is empty. At initialization every initial unknown
    // depends on T1, whose value there is the nominal torque of the tables;
    // the outputs also on T2 (the initial state).
    let t1 = index_of("T1");
    let t2 = index_of("T2");
    w.create_element("ModelStructure")
        .write_inner_content(|w| {
            w.create_element("Outputs").write_inner_content(|w| {
                for i in &outputs {
                    let index = i.to_string();
                    w.create_element("Unknown")
                        .with_attribute(("index", index.as_str()))
                        .with_attribute(("dependencies", ""))
                        .write_empty()?;
                }
                Ok(())
            })?;
            w.create_element("InitialUnknowns")
                .write_inner_content(|w| {
                    for i in &initial_unknowns {
                        let index = i.to_string();
                        let is_output = VARIABLES[i - 1].causality() == Causality::Output;
                        let deps = if is_output {
                            join(&[t1, t2])
                        } else {
                            join(&[t1])
                        };
                        let kinds = if is_output {
                            "dependent dependent"
                        } else {
                            "dependent"
                        };
                        w.create_element("Unknown")
                            .with_attribute(("index", index.as_str()))
                            .with_attribute(("dependencies", deps.as_str()))
                            .with_attribute(("dependenciesKind", kinds))
                            .write_empty()?;
                    }
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reals_round_trip() {
        for x in [
            0.0,
            1.0,
            300.0,
            0.0178,
            15.6e-9,
            207.0e9,
            -273.15,
            209.43951023931956,
        ] {
            let s = format_real(x);
            assert_eq!(s.parse::<f64>().unwrap(), x, "{s}");
        }
        assert_eq!(format_real(300.0), "300.0");
        assert_eq!(format_real(1.56e-8), "1.56e-8");
    }

    #[test]
    fn rendering_has_the_contract_attributes() {
        let xml = model_description();
        for needle in [
            "fmiVersion=\"2.0\"",
            "modelIdentifier=\"gearpair\"",
            "canHandleVariableCommunicationStepSize=\"true\"",
            "canGetAndSetFMUstate=\"true\"",
            "canSerializeFMUstate=\"true\"",
            "canNotUseMemoryManagementFunctions=\"true\"",
            "<Category name=\"logStatusError\"",
            "<DisplayUnit name=\"rpm\"",
        ] {
            assert!(xml.contains(needle), "{needle}");
        }
    }
}
