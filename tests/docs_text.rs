//! What a user reads names no issue of the project's tracker and no
//! history ("issue 10", "the git history"): README.md, docs/*.md and the
//! code's comments under src/. External bug references keep their
//! owner/repo#N form (docs/fmu.md: "PyFMI#232"). A source check.

use std::path::{Path, PathBuf};

fn files(dir: &Path, ext: &str, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let p = entry.unwrap().path();
        if p.is_dir() {
            files(&p, ext, out);
        } else if p.extension().is_some_and(|e| e == ext) {
            out.push(p);
        }
    }
}

/// "issue 12", "issues 6 and 14", "issue-5", "Issue 10" (case-insensitive),
/// and "git history".
fn offences(text: &str) -> Vec<String> {
    let lower = text.to_lowercase();
    let mut out = Vec::new();
    for (n, line) in lower.lines().enumerate() {
        let bytes = line.as_bytes();
        let mut from = 0;
        while let Some(i) = line[from..].find("issue") {
            let at = from + i;
            let mut j = at + "issue".len();
            if bytes.get(j) == Some(&b's') {
                j += 1;
            }
            if matches!(bytes.get(j), Some(b' ' | b'-'))
                && bytes.get(j + 1).is_some_and(|c| c.is_ascii_digit())
            {
                out.push(format!("line {}: {}", n + 1, line.trim()));
            }
            from = at + 1;
        }
        if line.contains("git history") {
            out.push(format!("line {}: {}", n + 1, line.trim()));
        }
    }
    out
}

#[test]
fn readme_docs_and_code_comments_name_no_issue_numbers() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut paths = vec![root.join("README.md")];
    files(&root.join("docs"), "md", &mut paths);
    files(&root.join("src"), "rs", &mut paths);
    let mut found = Vec::new();
    for p in &paths {
        let text = std::fs::read_to_string(p).unwrap();
        for o in offences(&text) {
            found.push(format!("{}: {o}", p.strip_prefix(root).unwrap().display()));
        }
    }
    assert!(
        found.is_empty(),
        "issue numbers or history references:\n{}",
        found.join("\n")
    );
}

#[test]
fn the_check_sees_what_it_is_meant_to_see() {
    assert_eq!(
        offences("as issue 10 asked\nIssues 6 and 14\nissue-5 criterion").len(),
        3
    );
    assert!(offences("an issue of the film; PyFMI#232; the issue's 2%").is_empty());
    assert_eq!(offences("in the git history of this file").len(), 1);
}
