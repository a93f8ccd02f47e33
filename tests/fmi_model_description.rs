//! The checked-in interface files agree with the variable table (the one
//! source of truth for the interface, docs/fmu.md "Identity"):
//! - modelDescription/modelDescription.xml equals the rendering;
//! - the variable table of docs/parameters.md equals `markdown_table()`.
//!
//! After a deliberate interface change, regenerate both with
//!     GEARPAIR_BLESS=1 cargo test --test fmi_model_description
//! (or `cargo run -p packaging -- bless` for the XML alone).

use gearpair::fmi2::variables::{Causality, VARIABLES, markdown_table};
use gearpair::fmi2::xml::model_description;
use std::path::PathBuf;

const TABLE_BEGIN: &str = "<!-- variable-table:begin (generated: GEARPAIR_BLESS=1 cargo test --test fmi_model_description) -->\n";
const TABLE_END: &str = "<!-- variable-table:end -->";

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn bless() -> bool {
    std::env::var_os("GEARPAIR_BLESS").is_some_and(|v| v == "1")
}

#[test]
fn checked_in_model_description_matches_the_table() {
    let path = root().join("modelDescription/modelDescription.xml");
    let rendered = model_description();
    if bless() {
        std::fs::write(&path, &rendered).unwrap();
    }
    let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        on_disk == rendered,
        "{} differs from the variable table's rendering; if the interface change is intended, run\n  GEARPAIR_BLESS=1 cargo test --test fmi_model_description",
        path.display()
    );
}

#[test]
fn docs_variable_table_matches_the_table() {
    let path = root().join("docs/parameters.md");
    let doc = std::fs::read_to_string(&path).expect("docs/parameters.md");
    let begin = doc
        .find(TABLE_BEGIN)
        .expect("docs/parameters.md has the variable-table:begin marker")
        + TABLE_BEGIN.len();
    let end = doc
        .find(TABLE_END)
        .expect("docs/parameters.md has the variable-table:end marker");
    let table = markdown_table();
    if bless() && doc[begin..end] != table {
        let updated = format!("{}{}{}", &doc[..begin], table, &doc[end..]);
        std::fs::write(&path, updated).unwrap();
        return;
    }
    assert!(
        doc[begin..end] == table,
        "docs/parameters.md's variable table is out of date; run GEARPAIR_BLESS=1 cargo test --test fmi_model_description"
    );
}

/// FMI 2.0.4 sec. 2.2.8: <Outputs> lists exactly the outputs, by 1-based
/// index; <InitialUnknowns> the calculated outputs and calculated parameters.
#[test]
fn model_structure_indices_are_the_outputs() {
    let xml = model_description();
    let section = |tag: &str| {
        let a = xml.find(&format!("<{tag}>")).unwrap();
        let b = xml.find(&format!("</{tag}>")).unwrap();
        xml[a..b]
            .split("index=\"")
            .skip(1)
            .map(|s| s[..s.find('"').unwrap()].parse::<usize>().unwrap())
            .collect::<Vec<_>>()
    };
    let outputs: Vec<usize> = VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality() == Causality::Output)
        .map(|(i, _)| i + 1)
        .collect();
    assert_eq!(section("Outputs"), outputs);
    let mut unknowns: Vec<usize> = VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            matches!(
                v.causality(),
                Causality::Output | Causality::CalculatedParameter
            )
        })
        .map(|(i, _)| i + 1)
        .collect();
    unknowns.sort();
    assert_eq!(section("InitialUnknowns"), unknowns);
    assert_eq!(xml.matches("<ScalarVariable ").count(), VARIABLES.len());
}
