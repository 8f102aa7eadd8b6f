//! The FMU's binary finds nothing beside itself but what it carries: RPATH $ORIGIN, as the
//! FMI standard's binaries folder expects.
fn main() {
    println!("cargo:rustc-cdylib-link-arg=-Wl,-rpath,$ORIGIN");
}
