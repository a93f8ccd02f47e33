//! The crate's layers import in one direction (docs/architecture.md):
//!
//! ```text
//! 0 numerics
//! 1 model                      (parameters, inputs/outputs, mesh table, error)
//! 2 gear, lubricant, ehl       (ehl uses lubricant)
//! 3 mesh                       (EHL damping, the initialization pipeline)
//! 4 dynamics                   (equations of motion, integrator)
//! 5 cosim
//! 6 fmi2, commands
//! ```
//!
//! This test reads every `crate::` path in the code (comments skipped) of
//! each top-level module under src/ and fails on an import that goes up or
//! sideways, naming the file and the path. It is a source check, so it keeps
//! the structure as it is rather than testing behaviour.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// Top-level modules by layer (lowest first).
const LAYERS: &[&[&str]] = &[
    &["numerics"],
    &["model"],
    &["gear", "lubricant", "ehl"],
    &["mesh"],
    &["dynamics"],
    &["cosim"],
    &["fmi2", "commands"],
];

/// Imports allowed within one layer (from, to); the graph they form has no cycle.
const SAME_LAYER: &[(&str, &str)] = &[("ehl", "lubricant")];

fn layer_of(module: &str) -> Option<usize> {
    LAYERS.iter().position(|l| l.contains(&module))
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("src/ is readable") {
        let path = entry.expect("directory entry").path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The top-level module names after each `crate::` in `code` (also inside
/// `crate::{a, b::c}` groups).
fn crate_paths(code: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = code;
    while let Some(i) = rest.find("crate::") {
        let before = rest[..i].chars().next_back();
        rest = &rest[i + "crate::".len()..];
        // `gearpair_crate::` or `$crate::` are not this crate's paths.
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == '$') {
            continue;
        }
        let ident = |s: &str| -> String {
            s.trim_start()
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect()
        };
        if let Some(group) = rest.strip_prefix('{') {
            let mut depth = 0usize;
            let mut start = 0usize;
            for (j, c) in group.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => {
                        out.push(ident(&group[start..j]));
                        break;
                    }
                    '}' => depth -= 1,
                    ',' if depth == 0 => {
                        out.push(ident(&group[start..j]));
                        start = j + 1;
                    }
                    _ => {}
                }
            }
        } else {
            out.push(ident(rest));
        }
    }
    out.retain(|m| !m.is_empty());
    out
}

/// The code of a file without `//` comments (line and doc comments).
fn code_without_comments(text: &str) -> String {
    text.lines()
        .map(|line| match line.find("//") {
            // A "//" inside a string literal is rare in this crate's
            // sources; an odd number of quotes before it means one.
            Some(i) if line[..i].matches('"').count() % 2 == 0 => &line[..i],
            _ => line,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn top_level_modules_import_down_the_layers_only() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    files.sort();
    let mut violations = Vec::new();
    let mut edges = BTreeSet::new();
    let mut seen = BTreeSet::new();
    for file in &files {
        let rel = file.strip_prefix(&src).unwrap();
        let first = rel
            .components()
            .next()
            .unwrap()
            .as_os_str()
            .to_string_lossy();
        let module = first.trim_end_matches(".rs").to_string();
        if module == "lib" || module == "bin" {
            continue;
        }
        let own = layer_of(&module)
            .unwrap_or_else(|| panic!("src/{} is in no layer of LAYERS", rel.display()));
        seen.insert(module.clone());
        let text = std::fs::read_to_string(file).unwrap();
        for dep in crate_paths(&code_without_comments(&text)) {
            if dep == module {
                continue;
            }
            let Some(layer) = layer_of(&dep) else {
                violations.push(format!(
                    "src/{}: crate::{dep} is in no layer",
                    rel.display()
                ));
                continue;
            };
            edges.insert((module.clone(), dep.clone()));
            let allowed =
                layer < own || (layer == own && SAME_LAYER.contains(&(module.as_str(), &dep)));
            if !allowed {
                violations.push(format!(
                    "src/{}: {module} (layer {own}) imports crate::{dep} (layer {layer})",
                    rel.display()
                ));
            }
        }
    }
    assert!(
        violations.is_empty(),
        "imports against the layers:\n{}",
        violations.join("\n")
    );
    // Every layer's module exists (a renamed module must update LAYERS).
    for m in LAYERS.iter().flat_map(|l| l.iter()) {
        assert!(
            seen.contains(*m),
            "module {m} of LAYERS not found under src/"
        );
    }
    // The check sees the imports it is meant to see.
    for edge in [("mesh", "ehl"), ("dynamics", "mesh"), ("cosim", "dynamics")] {
        assert!(
            edges.contains(&(edge.0.to_string(), edge.1.to_string())),
            "expected import {} -> {} not found: {edges:?}",
            edge.0,
            edge.1
        );
    }
}

/// The path reader sees grouped imports and skips comments.
#[test]
fn crate_paths_reads_groups_and_skips_comments() {
    let code = code_without_comments(
        "use crate::model::error::ModelError;\n\
         use crate::{gear::GearPair, lubricant::{self, Lubricant}};\n\
         // use crate::fmi2::Instance;\n\
         let x = crate::numerics::quadrature::gauss_legendre(8); // crate::cosim\n",
    );
    assert_eq!(
        crate_paths(&code),
        ["model", "gear", "lubricant", "numerics"]
    );
}

/// The sibling modules `name` refers to in `code` (a file of directory
/// module `parent`): `super::name` at the file's top level and
/// `crate::parent::name` anywhere.
fn sibling_paths(code: &str, parent: &str, siblings: &BTreeSet<String>) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for prefix in ["super::".to_string(), format!("crate::{parent}::")] {
        let mut rest = code;
        while let Some(i) = rest.find(&prefix) {
            let before = rest[..i].chars().next_back();
            rest = &rest[i + prefix.len()..];
            if before.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == ':') {
                continue;
            }
            let name: String = rest
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            if siblings.contains(&name) {
                out.insert(name);
            }
        }
    }
    out
}

/// Inside each directory module the files import each other without a
/// circle (a circle means two files that are one module in truth, or a
/// helper that belongs below both). Unit tests (`#[cfg(test)]` to the end
/// of a file, where `super::` is the file itself) are left out.
#[test]
fn modules_inside_a_directory_import_without_circles() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut circles = Vec::new();
    for entry in std::fs::read_dir(&src).unwrap() {
        let dir = entry.unwrap().path();
        if !dir.is_dir() {
            continue;
        }
        let parent = dir.file_name().unwrap().to_string_lossy().to_string();
        let mut siblings = BTreeSet::new();
        for e in std::fs::read_dir(&dir).unwrap() {
            let p = e.unwrap().path();
            let stem = p.file_stem().unwrap().to_string_lossy().to_string();
            if stem != "mod" && (p.is_dir() || p.extension().is_some_and(|x| x == "rs")) {
                siblings.insert(stem);
            }
        }
        let mut edges: BTreeSet<(String, String)> = BTreeSet::new();
        for name in &siblings {
            let file = dir.join(format!("{name}.rs"));
            let mut files = Vec::new();
            if file.is_file() {
                files.push(file);
            } else {
                rust_files(&dir.join(name), &mut files);
            }
            for f in files {
                let text = std::fs::read_to_string(&f).unwrap();
                let text = &text[..text.find("#[cfg(test)]").unwrap_or(text.len())];
                for dep in sibling_paths(&code_without_comments(text), &parent, &siblings) {
                    if &dep != name {
                        edges.insert((name.clone(), dep));
                    }
                }
            }
        }
        // A circle: a -> ... -> a, found by a depth-first walk from each module.
        for start in &siblings {
            let mut stack = vec![vec![start.clone()]];
            while let Some(path) = stack.pop() {
                let last = path.last().unwrap();
                for (_, next) in edges.iter().filter(|(from, _)| from == last) {
                    if next == start {
                        circles.push(format!("src/{parent}/: {} -> {start}", path.join(" -> ")));
                    } else if !path.contains(next) && next > start {
                        let mut longer = path.clone();
                        longer.push(next.clone());
                        stack.push(longer);
                    }
                }
            }
        }
    }
    assert!(
        circles.is_empty(),
        "import circles:\n{}",
        circles.join("\n")
    );
}
