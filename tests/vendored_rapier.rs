//! The patched rapier3d-f64 under `vendor/` is the one the build uses
//! (vendor/rapier3d-f64/PATCHES.md): a rapier upgrade must drop or re-apply the patch on purpose,
//! never silently.

use std::path::Path;

fn read(relative: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(relative);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn cargo_lock_resolves_rapier_to_the_vendored_patched_copy() {
    let lock: toml::Table = read("Cargo.lock").parse().expect("Cargo.lock is TOML");
    let vendored: toml::Table = read("vendor/rapier3d-f64/Cargo.toml")
        .parse()
        .expect("vendored Cargo.toml");
    let vendored_version = vendored["package"]["version"].as_str().expect("version");
    let rapier: Vec<&toml::Table> = lock["package"]
        .as_array()
        .expect("Cargo.lock has [[package]]")
        .iter()
        .filter_map(|p| p.as_table())
        .filter(|p| p["name"].as_str() == Some("rapier3d-f64"))
        .collect();
    assert_eq!(rapier.len(), 1, "exactly one rapier3d-f64 in Cargo.lock");
    assert!(
        rapier[0].get("source").is_none(),
        "rapier3d-f64 comes from {:?}, not from vendor/rapier3d-f64: the [patch.crates-io] \
         entry is missing or no longer matches the version the project asks for",
        rapier[0].get("source")
    );
    assert_eq!(rapier[0]["version"].as_str(), Some(vendored_version));
    let manifest = read("Cargo.toml");
    assert!(manifest.contains("rapier3d-f64 = { path = \"vendor/rapier3d-f64\" }"));
}

#[test]
fn the_vendored_mass_matrix_skips_the_zero_jacobian_columns() {
    let source = read("vendor/rapier3d-f64/src/dynamics/joint/multibody_joint/multibody.rs");
    assert!(
        source.contains("fn nonzero_column_range"),
        "the helper is gone"
    );
    assert_eq!(
        source.matches("nonzero_column_range(").count(),
        3,
        "its three calls: the Jacobian's block, the Coriolis term's rows and columns"
    );
    assert!(
        !source.contains(".quadform(1.0, &rb_mass_matrix_wo_gyro, body_jacobian, 1.0)"),
        "the whole-matrix quadform is back"
    );
    for file in ["PATCHES.md", "LICENSE-APACHE"] {
        assert!(
            Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("vendor/rapier3d-f64")
                .join(file)
                .exists(),
            "{file}"
        );
    }
}
