//! Builds the rapier3d world of the mechanism from its planar layout, in a given configuration,
//! dispatching the actuator chains to the condensed or the full-cell builder.
//!
//! Two multibody trees keep the dense mass matrices small (rapier's cost grows with links × DoF²):
//! the bracket → actuator A0A, and the ground → flap (revolute B0) → actuator AB. The four-bar is
//! closed at pin A by an in-plane impulse pin. Every spring-damper is a multibody joint with an
//! implicit spring and joint damping in physical units (rapier's acceleration-based motors
//! would scale k and d by the link mass).

use glam::DVec2;
use rapier3d_f64::prelude::*;

use super::layout::Layout;
use super::mechanism::{Actuator, Link, LinkKind, Mechanism, WorldSettings};
use super::rapier_util::{
    Dof, insert_dynamic, planar_pin, planar_pose, plate_mass_properties, revolute_z,
    set_spring_damper,
};
use super::statics::Configuration;
use crate::model::{CellFidelity, Preset};

fn new_world(layout: &Layout, s: WorldSettings) -> PhysicsWorld {
    let mut w = PhysicsWorld::new();
    w.gravity = Vector::new(0.0, -layout.gravity_m_s2, 0.0);
    w.integration_parameters.dt = s.dt_s;
    w.integration_parameters.num_solver_iterations = 1;
    w.integration_parameters.num_internal_pgs_iterations = s.pgs_iterations;
    w
}

/// Builds the mechanism of `preset` in configuration `config` (which must close at pin A).
pub fn build(
    preset: &Preset,
    layout: &Layout,
    config: &Configuration,
    fidelity: CellFidelity,
    settings: WorldSettings,
) -> Option<Mechanism> {
    let mut world = new_world(layout, settings);
    // The Coriolis forces stay explicit in both cell models: linearised into the acceleration
    // matrix (rapier's default) they kept the runs from converging as the step shrinks. The
    // full cell: a soft, lightly damped cell held open by a 728-V step 0.0029°, 0.0031°,
    // 0.0049° between the runs at 1/2 … 1/16 ms, explicit 0.0024°, 0.0012°, 0.0006°. The
    // condensed cells: a 928-V step on CFC 58 GPa (grade 10 676) was 0.27°, 0.12°, 0.050° off
    // at 1, 1/2, 1/4 ms and its extrapolation stalled at 0.022° (a step-independent error no
    // difference of runs shows); explicit 0.020°, 0.010°, 0.005° and 0.0017°, 0.0004°,
    // 0.0001° (vendor/rapier3d-f64/PATCHES.md).
    world.integration_parameters.implicit_coriolis = false;
    let ground = world.insert_body(RigidBodyBuilder::fixed());
    let bracket = world.insert_body(RigidBodyBuilder::fixed());
    let flap_pose = planar_pose(DVec2::ZERO, config.flap_angle_rad);
    // The condensed model's AB keeps its clamped half element on the flap (the full cell moves it).
    let flap_mass = match fidelity {
        CellFidelity::Condensed => layout.flap_mass.combine(layout.flap_chain.clamped_mass()),
        CellFidelity::Full => layout.flap_mass,
    };
    let flap = insert_dynamic(
        &mut world,
        flap_pose,
        plate_mass_properties(&flap_mass, preset.flap.width_m, preset.flap.thickness_m),
    );
    let flap_joint = world.insert_multibody_joint(
        ground,
        flap,
        revolute_z(DVec2::ZERO, config.flap_angle_rad),
    )?;
    let mut m = Mechanism {
        world: super::mechanism::World(world),
        flap,
        flap_joint,
        flap_angle_at_zero: config.flap_angle_rad,
        bearing_damping: preset.flap.bearing_damping_n_m_s_per_rad,
        springs: Vec::new(),
        free_joints: Vec::new(),
        links: vec![Link {
            body: flap,
            kind: LinkKind::Flap,
            length_m: preset.flap.length_m,
            mass: flap_mass,
        }],
        closures: Vec::new(),
        fidelity,
    };
    let thickness = preset.actuator.passive_thickness_m + preset.actuator.active_thickness_m;
    let width = preset.actuator.passive_width_m;
    let e = 0.5 * thickness;
    let tips = [
        (
            Actuator::A0A,
            &layout.frame_chain,
            bracket,
            0.0,
            &config.frame_bends_rad,
        ),
        (
            Actuator::AB,
            &layout.flap_chain,
            flap,
            config.flap_angle_rad,
            &config.flap_bends_rad,
        ),
    ]
    .map(
        |(actuator, chain, clamp_body, clamp_angle, bends)| match fidelity {
            CellFidelity::Condensed => super::condensed_cell::build_chain(
                &mut m,
                actuator,
                chain,
                clamp_body,
                clamp_angle,
                bends,
                e,
                width,
                thickness,
            ),
            // Built unstressed at φ = 0 (see `full_cell.rs`): no clamp angle or bends needed.
            CellFidelity::Full => {
                super::full_cell::build_chain(&mut m, actuator, chain, clamp_body, e, width, preset)
            }
        },
    );
    let [Some((b1, a1)), Some((b2, a2))] = tips else {
        return None;
    };
    m.world.insert_impulse_joint(b1, b2, planar_pin(a1, a2));
    m.closures.push((b1, a1, b2, a2));
    // Collapse the fixed roots now (rapier does it on the first step and shifts the DoF
    // indices), so damping set below stays where it belongs.
    let roots: Vec<MultibodyJointHandle> = [
        Some(flap_joint),
        m.springs
            .iter()
            .find(|s| s.actuator == Actuator::A0A)
            .map(|s| s.joint),
    ]
    .into_iter()
    .flatten()
    .collect();
    for h in roots {
        let PhysicsWorld {
            multibody_joints,
            bodies,
            ..
        } = &mut m.world.0;
        let (mb, _) = multibody_joints.get_mut(h)?;
        mb.forward_kinematics(bodies, true);
        mb.update_rigid_bodies(bodies, true);
    }
    set_spring_damper(
        &mut m.world,
        flap_joint,
        Dof::Angular,
        0.0,
        0.0,
        m.bearing_damping,
        0.0,
    )?;
    // (rapier's dof_inverse_inertia is not meaningful before the first step: assume M = 0,
    // the conservative bound.)
    for j in m.free_joints.clone() {
        set_spring_damper(&mut m.world, j, Dof::Angular, 0.0, 0.0, 0.0, 0.0)?;
    }
    Some(m)
}
