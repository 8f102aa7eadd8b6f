//! The patched egui-wgpu under `vendor/` is the one the build uses (vendor/egui-wgpu/PATCHES.md):
//! an egui upgrade must drop or re-apply the patch on purpose, never silently.

use std::path::Path;

fn read(relative: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(relative);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn packages(lock: &toml::Table) -> Vec<&toml::Table> {
    lock["package"]
        .as_array()
        .expect("Cargo.lock has [[package]]")
        .iter()
        .filter_map(|p| p.as_table())
        .collect()
}

fn version_of<'a>(lock: &'a [&toml::Table], name: &str) -> Vec<&'a str> {
    lock.iter()
        .filter(|p| p["name"].as_str() == Some(name))
        .filter_map(|p| p["version"].as_str())
        .collect()
}

#[test]
fn cargo_lock_resolves_egui_wgpu_to_the_vendored_patched_copy() {
    let lock: toml::Table = read("Cargo.lock").parse().expect("Cargo.lock is TOML");
    let lock = packages(&lock);
    let vendored: toml::Table = read("vendor/egui-wgpu/Cargo.toml")
        .parse()
        .expect("vendored Cargo.toml");
    let vendored_version = vendored["package"]["version"].as_str().expect("version");

    let egui_wgpu: Vec<_> = lock
        .iter()
        .filter(|p| p["name"].as_str() == Some("egui-wgpu"))
        .collect();
    assert_eq!(egui_wgpu.len(), 1, "exactly one egui-wgpu in Cargo.lock");
    assert!(
        egui_wgpu[0].get("source").is_none(),
        "egui-wgpu comes from {:?}, not from vendor/egui-wgpu: the [patch.crates-io] entry is \
         missing or no longer matches the version eframe asks for",
        egui_wgpu[0].get("source")
    );
    assert_eq!(
        egui_wgpu[0]["version"].as_str(),
        Some(vendored_version),
        "Cargo.lock's egui-wgpu is not the vendored version"
    );
    // The vendored copy belongs to the egui release in use: same minor version as egui, eframe.
    let minor = |v: &str| v.rsplit_once('.').map(|(m, _)| m.to_string());
    for name in ["egui", "eframe"] {
        let versions = version_of(&lock, name);
        assert_eq!(versions.len(), 1, "one {name} in Cargo.lock");
        assert_eq!(
            minor(versions[0]),
            minor(vendored_version),
            "{name} {} with egui-wgpu {vendored_version}: upgrade or drop the vendored patch",
            versions[0]
        );
    }
}

#[test]
fn the_vendored_shader_carries_the_filtering_branch_as_a_pipeline_constant() {
    let shader = read("vendor/egui-wgpu/src/egui.wgsl");
    assert!(shader.contains("override PREDICTABLE_TEXTURE_FILTERING"));
    assert!(
        !shader.contains("r_locals.predictable_texture_filtering =="),
        "the uniform branch is back (llvmpipe runs both sides for every pixel)"
    );
    let renderer = read("vendor/egui-wgpu/src/renderer.rs");
    assert!(
        renderer.contains("\"PREDICTABLE_TEXTURE_FILTERING\""),
        "the pipeline sets the constant"
    );
    let manifest = read("Cargo.toml");
    assert!(manifest.contains("egui-wgpu = { path = \"vendor/egui-wgpu\" }"));
    assert!(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("vendor/egui-wgpu/PATCHES.md")
            .exists()
    );
    assert!(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("vendor/egui-wgpu/LICENSE-MIT")
            .exists()
    );
}
