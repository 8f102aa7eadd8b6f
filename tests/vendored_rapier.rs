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
fn the_vendored_multibody_works_on_the_structurally_non_zero_columns_only() {
    let source = read("vendor/rapier3d-f64/src/dynamics/joint/multibody_joint/multibody.rs");
    assert!(
        source.contains("fn structural_column_end"),
        "the helper is gone"
    );
    // The definition and its four calls: a link's and its parent's end in the Jacobians, and
    // in the mass matrix (its block and the Coriolis workspaces share one).
    assert_eq!(
        source.matches("structural_column_end(").count(),
        5,
        "its calls: the Jacobians, the mass matrix's block, the Coriolis workspaces"
    );
    assert!(
        !source.contains(".quadform(1.0, &rb_mass_matrix_wo_gyro, body_jacobian, 1.0)"),
        "the whole-matrix quadform is back"
    );
    assert!(
        !source.contains("link_j.copy_from(parent_j);"),
        "the whole-Jacobian copy is back"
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

/// A swinging chain of four links with springs, dampers and a branch, stepped `n` times; the
/// links' poses after each step.
fn chain_poses(n: usize, unchanged_kinematics: bool, implicit_coriolis: bool) -> Vec<[f64; 7]> {
    use rapier3d_f64::prelude::*;
    let mut world = PhysicsWorld::new();
    world.integration_parameters.dt = 1e-3;
    world.integration_parameters.implicit_coriolis = implicit_coriolis;
    let ground = world.insert_body(RigidBodyBuilder::fixed());
    let mut parent = ground;
    let mut links = Vec::new();
    let mut joints = Vec::new();
    for i in 0..5 {
        let body = world.insert_body(
            RigidBodyBuilder::dynamic()
                .translation(Vector::new(0.1 * (i as f64 + 1.0), 0.0, 0.0))
                .additional_mass_properties(MassProperties::new(
                    Vector::ZERO,
                    0.01,
                    Vector::new(1e-5, 1e-5, 1e-5),
                )),
        );
        let joint = RevoluteJointBuilder::new(Vector::Z)
            .local_anchor1(Vector::new(if i == 0 { 0.0 } else { 0.1 }, 0.0, 0.0))
            .local_anchor2(Vector::ZERO);
        // The fifth link branches off the second.
        let from = if i == 4 { links[1] } else { parent };
        let handle = world
            .insert_multibody_joint(from, body, joint)
            .expect("a tree");
        joints.push(handle);
        links.push(body);
        parent = body;
    }
    let mut poses = Vec::new();
    for step in 0..n {
        // What acmlab's drive does between steps: springs and dampers change, no coordinate.
        for (i, &h) in joints.iter().enumerate() {
            if let Some((mb, link_id)) = world.multibody_joints.get_mut(h) {
                let rest = 0.2 * ((step as f64) * 0.01 + i as f64).sin();
                if let Some(link) = mb.link_mut(link_id) {
                    link.joint.set_spring(5, 0.05, rest);
                }
            }
        }
        if unchanged_kinematics && step > 0 {
            world.step_with_unchanged_kinematics();
        } else {
            world.step();
        }
        for &b in &links {
            let p = world.bodies[b].position();
            let (t, r) = (p.translation, p.rotation);
            poses.push([t.x, t.y, t.z, r.x, r.y, r.z, r.w]);
        }
    }
    poses
}

#[test]
fn stepping_with_unchanged_kinematics_is_bit_identical_to_a_plain_step() {
    let plain = chain_poses(400, false, true);
    let skipped = chain_poses(400, true, true);
    assert!(plain.iter().flatten().all(|x| x.is_finite()));
    assert!(
        plain.first() != plain.last(),
        "the chain must move for the test to mean anything"
    );
    let first_difference = plain
        .iter()
        .zip(&skipped)
        .position(|(a, b)| a.iter().zip(b).any(|(x, y)| x.to_bits() != y.to_bits()));
    assert_eq!(first_difference, None, "poses differ from this row on");
}

/// Change 3: the Coriolis forces' linearisation in a multibody's acceleration matrix is an
/// option, on by default (rapier's behaviour), and turning it off changes a swinging chain's
/// motion only slightly (the same dynamics, integrated differently).
#[test]
fn the_coriolis_linearisation_is_optional_and_on_by_default() {
    assert!(
        rapier3d_f64::prelude::IntegrationParameters::default().implicit_coriolis,
        "rapier's behaviour by default"
    );
    let helpers = read("vendor/rapier3d-f64/src/dynamics/solver/staged_island_solver/helpers.rs");
    assert_eq!(
        helpers
            .matches("update_mass_matrix_with(params.dt, params.implicit_coriolis, bodies)")
            .count(),
        2,
        "both mass-matrix updates of a step follow the option"
    );
    let multibody = read("vendor/rapier3d-f64/src/dynamics/joint/multibody_joint/multibody.rs");
    assert!(
        multibody.contains("if !implicit_coriolis {\n                continue;\n            }"),
        "change 4: the Coriolis workspaces are skipped without their linearisation"
    );
    let with = chain_poses(400, false, true);
    let without = chain_poses(400, false, false);
    let apart = with
        .iter()
        .zip(&without)
        .flat_map(|(a, b)| a.iter().zip(b).map(|(x, y)| (x - y).abs()))
        .fold(0.0, f64::max);
    assert!(apart > 0.0, "the option is wired to the step");
    assert!(apart < 1e-3, "poses {apart} apart");
}
