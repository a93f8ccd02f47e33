//! Builds `target/fmu/gearpair.fmu` (docs/fmu.md "Identity").
//!
//!     cargo run --release -p packaging                 # build the library, write the FMU
//!     cargo run -p packaging -- model-description      # print modelDescription.xml
//!     cargo run -p packaging -- bless                  # rewrite modelDescription/modelDescription.xml
//!     cargo run -p packaging -- variable-table         # print the variable table of docs/parameters.md
//!
//! The FMU is a zip archive (deflate, forward slashes, no zip64, fixed
//! timestamps, so the same sources give the same bytes) holding
//! `modelDescription.xml`, `binaries/linux64/gearpair.so` (the cdylib
//! `libgearpair.so` built with the shipping profile `fmu` of Cargo.toml
//! (stripped, LTO), renamed after the modelIdentifier)
//! and `documentation/index.html`. The XML is rendered by the same crate
//! version as the library, so the GUIDs agree.

use gearpair::fmi2::variables::{Start, VARIABLES, value_reference};
use gearpair::fmi2::{MODEL_IDENTIFIER, guid::guid, xml::model_description};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("packaging/ lies in the workspace root")
        .to_path_buf()
}

/// The cargo target directory: `CARGO_TARGET_DIR` or `<root>/target`.
fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace_root().join("target"))
}

/// The cargo profile of the shipped library (Cargo.toml `[profile.fmu]`:
/// release plus fat LTO, one codegen unit, no debug info, stripped). Its
/// output directory is target/fmu/, next to the FMU itself.
const SHIP_PROFILE: &str = "fmu";

fn build_library() -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .args([
            "build",
            "--profile",
            SHIP_PROFILE,
            "--lib",
            "-p",
            "gearpair",
        ])
        .current_dir(workspace_root())
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err(format!(
            "cargo build --profile {SHIP_PROFILE} --lib failed: {status}"
        ));
    }
    let lib = target_dir()
        .join(SHIP_PROFILE)
        .join(format!("lib{MODEL_IDENTIFIER}.so"));
    if lib.is_file() {
        Ok(lib)
    } else {
        Err(format!("{} was not built", lib.display()))
    }
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// documentation/index.html: what the FMU is and its variables.
fn documentation() -> String {
    let mut rows = String::new();
    for (i, v) in VARIABLES.iter().enumerate() {
        let start = match v.start() {
            Some(Start::Real(x)) => gearpair::fmi2::xml::format_real(x),
            Some(Start::Integer(n)) => n.to_string(),
            Some(Start::String(t)) => format!("\"{}\"", html_escape(&t)),
            None => String::new(),
        };
        rows.push_str(&format!(
            "<tr><td>{}</td><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            value_reference(i),
            v.name,
            v.var_type().xml_name(),
            v.causality().xml_name(),
            start,
            v.unit.unwrap_or("-"),
            html_escape(v.description)
        ));
    }
    format!(
        r#"<!DOCTYPE html>
<html lang="en">
<head><meta charset="utf-8"><title>gearpair FMU</title>
<style>body{{font-family:sans-serif;max-width:70em;margin:2em auto}}td,th{{border-bottom:1px solid #ccc;padding:2px 6px;text-align:left}}</style>
</head>
<body>
<h1>gearpair {version}</h1>
<p>A spur gear pair as an FMI 2.0 Co-Simulation FMU: two torsional degrees of
freedom with backlash, time-varying mesh stiffness and static transmission
error, and a mesh damping derived from a transient elastohydrodynamic (EHL)
solution of each tooth contact after Li and Kahraman, Int. J. Powertrains 1(1):4-21 (2011).</p>
<p>Inputs are the torques T1 (pinion) and T2 (gear); the start values make a
simulation meaningful on its own (300 N m, 2000 rpm, ATF at 50 degC).
The mesh tables are built at initialization at the value of T1 then.</p>
<p>GUID <code>{guid}</code>.</p>
<h2>Variables</h2>
<table>
<tr><th>vr</th><th>name</th><th>type</th><th>causality</th><th>start</th><th>unit</th><th>description</th></tr>
{rows}</table>
</body>
</html>
"#,
        version = env!("CARGO_PKG_VERSION"),
        guid = guid(),
    )
}

fn write_fmu(library: &Path, out: &Path) -> Result<(), String> {
    let so = std::fs::read(library).map_err(|e| format!("{}: {e}", library.display()))?;
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    let file = std::fs::File::create(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut zip = ZipWriter::new(file);
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .large_file(false)
        .last_modified_time(DateTime::default())
        .unix_permissions(0o644);
    let entries: [(String, Vec<u8>); 3] = [
        (
            "modelDescription.xml".into(),
            model_description().into_bytes(),
        ),
        (format!("binaries/linux64/{MODEL_IDENTIFIER}.so"), so),
        (
            "documentation/index.html".into(),
            documentation().into_bytes(),
        ),
    ];
    for (name, bytes) in entries {
        let opts = if name.ends_with(".so") {
            options.unix_permissions(0o755)
        } else {
            options
        };
        zip.start_file(name.as_str(), opts)
            .map_err(|e| format!("{name}: {e}"))?;
        zip.write_all(&bytes).map_err(|e| format!("{name}: {e}"))?;
    }
    zip.finish()
        .map_err(|e| format!("{}: {e}", out.display()))?;
    Ok(())
}

fn checked_in_xml() -> PathBuf {
    workspace_root()
        .join("modelDescription")
        .join("modelDescription.xml")
}

fn run(args: &[String]) -> Result<(), String> {
    match args.first().map(String::as_str) {
        None | Some("fmu") => {
            let lib = build_library()?;
            let out = target_dir()
                .join("fmu")
                .join(format!("{MODEL_IDENTIFIER}.fmu"));
            write_fmu(&lib, &out)?;
            println!("wrote {}", out.display());
            Ok(())
        }
        Some("model-description") => {
            print!("{}", model_description());
            Ok(())
        }
        Some("bless") => {
            let path = checked_in_xml();
            std::fs::create_dir_all(path.parent().unwrap_or(Path::new(".")))
                .map_err(|e| e.to_string())?;
            std::fs::write(&path, model_description())
                .map_err(|e| format!("{}: {e}", path.display()))?;
            println!("wrote {}", path.display());
            Ok(())
        }
        Some("variable-table") => {
            print!("{}", gearpair::fmi2::variables::markdown_table());
            Ok(())
        }
        Some(other) => Err(format!(
            "unknown command {other:?}; use fmu (default), model-description, bless or variable-table"
        )),
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("packaging: {e}");
            ExitCode::FAILURE
        }
    }
}
