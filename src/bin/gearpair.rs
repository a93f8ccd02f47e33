//! The `gearpair` command line: `gearpair study ...`, `gearpair ehl ...` (FMU.md).
fn main() {
    eprintln!("gearpair: no subcommands yet (study and ehl are being written)");
    std::process::exit(2);
}
