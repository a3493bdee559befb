//! `cargo xtask regen-fixtures` rebuilds every generated file under `fixtures/`;
//! `cargo xtask verify-fixtures` checks that the committed files match what the code makes;
//! `cargo xtask test` runs the Rust tests and the Python package's suite (the README's test
//! command).
#![allow(clippy::print_stdout, clippy::print_stderr)]

mod python_suite;
mod rail_sections;
mod sweep_reference;
mod wheel_fixture;

fn main() -> anyhow::Result<()> {
    let task = std::env::args().nth(1).unwrap_or_default();
    match task.as_str() {
        // Sections and the wheel first: the sweeps use them.
        "regen-fixtures" => {
            rail_sections::regen(&root())?;
            wheel_fixture::regen(&root())?;
            sweep_reference::regen(&root())
        }
        "verify-fixtures" => {
            rail_sections::verify(&root())?;
            wheel_fixture::verify(&root())?;
            sweep_reference::verify(&root())
        }
        "test" => python_suite::run(&root()),
        _ => anyhow::bail!("usage: cargo xtask <test|regen-fixtures|verify-fixtures>"),
    }
}

/// The workspace root (the parent of `xtask/`).
fn root() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(|p| p.to_path_buf())
        .unwrap_or_default()
}
