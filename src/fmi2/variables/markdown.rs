//! The variable table of docs/parameters.md, rendered from the variable table.

use super::{Start, VARIABLES, format_real, value_reference};

/// The variable table of docs/parameters.md (markdown), rendered from [`VARIABLES`].
pub fn markdown_table() -> String {
    let mut s = String::from(
        "| vr | name | type | causality | variability | start | unit (display) | description |\n|---|---|---|---|---|---|---|---|\n",
    );
    for (i, v) in VARIABLES.iter().enumerate() {
        let start = match v.start() {
            Some(Start::Real(x)) => format_real(x),
            Some(Start::Integer(n)) => n.to_string(),
            Some(Start::String(t)) => format!("\"{t}\""),
            None => String::new(),
        };
        let unit = match (v.unit, v.display_unit) {
            (Some(u), Some(d)) => format!("{u} ({d})"),
            (Some(u), None) => u.to_string(),
            _ => "-".to_string(),
        };
        s.push_str(&format!(
            "| {} | `{}` | {} | {} | {} | {} | {} | {} |\n",
            value_reference(i),
            v.name,
            v.var_type().xml_name(),
            v.causality().xml_name(),
            v.variability().xml_name(),
            start,
            unit,
            v.description
        ));
    }
    s
}
