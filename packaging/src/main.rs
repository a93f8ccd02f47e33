//! Builds target/fmu/gearpair.fmu (being written, issue 2).
fn main() {
    eprintln!("packaging: not written yet");
    std::process::exit(2);
}
