//! A free straight active cell at the preset's temperature with no voltage and no gravity:
//! the chain passive | active | passive clamped at one end, built by the mechanism's own cell
//! builders (condensed or full), let settle under its own damping; the curvature of the active
//! cell is read from the rotation of the unloaded tip.

use glam::DVec2;
use rapier3d_f64::prelude::*;

use crate::model::{CellFidelity, Derived, Preset};
use crate::sim::error::SimError;
use crate::sim::integrator::Integrator;
use crate::sim::layout::Chain;
use crate::sim::mechanism::{Actuator, Mechanism};
use crate::sim::options::{DEFAULT_DAMPING_CENTERING, DEFAULT_DAMPING_COMPENSATION, SimOptions};
use crate::sim::rapier_util::{Dof, set_spring_damper};

/// Longest settling time, s of simulated time.
const MAX_SETTLE_S: f64 = 60.0;
/// The tip counts as settled when 0.1 s more moves it by less than this share of its angle.
const SETTLED_SHARE: f64 = 1e-7;

/// Curvature of a free straight active cell of `preset` at its temperature, 1/m (positive with
/// the MFC on the convex side), as the built `fidelity` cells settle to it. The preset's first
/// active element is the cell; its first passive element (or the same without the MFC) the
/// neighbours that carry no load.
pub fn free_cell_curvature_per_m(preset: &Preset, fidelity: CellFidelity) -> Result<f64, SimError> {
    let derived = Derived::new(preset);
    let active = derived
        .first_active()
        .cloned()
        .ok_or_else(|| SimError::Internal("the actuator has no active cell".into()))?;
    let passive = derived
        .elements
        .iter()
        .find(|e| !e.active)
        .cloned()
        .unwrap_or_else(|| crate::model::Element {
            active: false,
            traction_stiffness_n_per_m: 0.0,
            traction_damping_n_s_per_m: 0.0,
            stroke_per_volt_m_per_v: 0.0,
            ..active.clone()
        });
    let chain = Chain {
        name: "cell",
        clamp_m: DVec2::ZERO,
        clamp_angle_rad: 0.0,
        curvature_per_m: 0.0,
        elements: vec![passive.clone(), active.clone(), passive],
    };
    let options = SimOptions::from_preset(preset);
    let dt = options.time_step_s.min(1e-3);
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    world.integration_parameters.dt = dt;
    world.integration_parameters.num_solver_iterations = 1;
    world.integration_parameters.num_internal_pgs_iterations = options.pgs_iterations;
    world.integration_parameters.implicit_coriolis = false;
    let ground = world.insert_body(RigidBodyBuilder::fixed());
    let mut m = Mechanism {
        world: crate::sim::mechanism::World(world),
        flap: ground,
        flap_joint: MultibodyJointHandle::invalid(),
        flap_angle_at_zero: 0.0,
        bearing_damping: 0.0,
        springs: Vec::new(),
        free_joints: Vec::new(),
        links: Vec::new(),
        closures: Vec::new(),
        fidelity,
    };
    let a = &preset.actuator;
    let thickness = a.passive_thickness_m + a.active_thickness_m;
    let e = 0.5 * thickness;
    let width = a.passive_width_m;
    let built = match fidelity {
        CellFidelity::Condensed => crate::sim::condensed_cell::build_chain(
            &mut m,
            Actuator::A0A,
            &chain,
            ground,
            0.0,
            &chain.rest_bends_rad(),
            e,
            width,
            thickness,
        ),
        CellFidelity::Full => crate::sim::full_cell::build_chain(
            &mut m,
            Actuator::A0A,
            &chain,
            ground,
            e,
            width,
            preset,
        ),
    };
    let internal = || SimError::Internal("invalid free-cell topology".into());
    let (tip, _) = built.ok_or_else(internal)?;
    if let Some(root) = m.springs.first().map(|s| s.joint) {
        let PhysicsWorld {
            multibody_joints,
            bodies,
            ..
        } = &mut m.world.0;
        let (mb, _) = multibody_joints.get_mut(root).ok_or_else(internal)?;
        mb.forward_kinematics(bodies, true);
        mb.update_rigid_bodies(bodies, true);
    }
    for j in m.free_joints.clone() {
        set_spring_damper(&mut m.world, j, Dof::Angular, 0.0, 0.0, 0.0, 0.0)
            .ok_or_else(internal)?;
    }
    let integrator = Integrator {
        dt_s: dt,
        beta: DEFAULT_DAMPING_COMPENSATION,
        gamma: DEFAULT_DAMPING_CENTERING,
    };
    for s in m.springs.clone() {
        let x3 = s.traction.map_or(0.0, |t| {
            t.stroke_per_volt_m_per_v * derived.thermal_offset_v
        });
        integrator.set(&mut m.world, &s, x3, 0.0, integrator.centering(&s))?;
    }
    let tip_angle = |w: &PhysicsWorld| w.bodies[tip].position().rotation.to_scaled_axis().z;
    let check_every = ((0.1 / dt).round() as usize).max(1);
    let mut last = tip_angle(&m.world);
    let mut settled = false;
    for i in 1..=(MAX_SETTLE_S / dt).ceil() as usize {
        m.world.step();
        if i % check_every == 0 {
            let now = tip_angle(&m.world);
            if !now.is_finite() {
                return Err(SimError::Diverged {
                    time_s: i as f64 * dt,
                    reason: "non-finite free cell".into(),
                    suggested_dt_s: 0.25 * dt,
                });
            }
            if (now - last).abs() <= SETTLED_SHARE * now.abs().max(1e-12) {
                last = now;
                settled = true;
                break;
            }
            last = now;
        }
    }
    if !settled {
        return Err(SimError::Internal(format!(
            "the free cell did not settle within {MAX_SETTLE_S} s"
        )));
    }
    Ok(chain.mfc_sense() * last / active.length_m)
}
