// acmlab needs no build step. This script exists for its build-dependency: syn with the
// features the Python package's macros (pyo3) switch on, so that the proc macros every crate
// here uses (serde_derive, clap_derive, bytemuck_derive) are built once for `cargo build`,
// `cargo test` and `pip install ./python` in the shared target folder, not twice with the
// whole tree behind them (Cargo.toml's feature pins say the same for the other crates).
fn main() {
    println!("cargo::rerun-if-changed=build.rs");
}
