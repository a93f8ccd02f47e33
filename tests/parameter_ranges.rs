//! docs/parameter_ranges.md carries the table of every parameter's declared
//! range, generated from the one parameter specification
//! (`model::param_spec::range_table`), so the page cannot drift from the
//! checks. After a change of a range, regenerate it with
//!     GEARPAIR_BLESS=1 cargo test --test parameter_ranges

use gearpair::model::param_spec::range_table;
use std::path::PathBuf;

const BEGIN: &str =
    "<!-- range-table:begin (generated: GEARPAIR_BLESS=1 cargo test --test parameter_ranges) -->\n";
const END: &str = "<!-- range-table:end -->";

#[test]
fn docs_range_table_matches_the_specification() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("docs/parameter_ranges.md");
    let doc = std::fs::read_to_string(&path).expect("docs/parameter_ranges.md");
    let begin = doc.find(BEGIN).expect("the range-table:begin marker") + BEGIN.len();
    let end = doc.find(END).expect("the range-table:end marker");
    let table = range_table();
    if std::env::var_os("GEARPAIR_BLESS").is_some_and(|v| v == "1") && doc[begin..end] != table {
        std::fs::write(&path, format!("{}{}{}", &doc[..begin], table, &doc[end..])).unwrap();
        return;
    }
    assert!(
        doc[begin..end] == table,
        "docs/parameter_ranges.md's range table is out of date; run GEARPAIR_BLESS=1 cargo test --test parameter_ranges"
    );
}
