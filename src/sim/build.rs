//! Builds the rapier3d world of the mechanism from its planar layout, in a given configuration.
//!
//! Two multibody trees keep the dense mass matrices small (rapier's cost grows with links × DoF²):
//! the bracket → actuator A0A, and the ground → flap (revolute B0) → actuator AB. The four-bar is
//! closed at pin A by an in-plane impulse pin. Every spring-damper is a multibody joint with an
//! implicit spring and joint damping in physical units (rapier's acceleration-based motors
//! would scale k and d by the link mass).

use glam::DVec2;
use rapier3d_f64::prelude::*;

use super::layout::{Chain, Layout, PlanarMass, rotate};
use super::rapier_util::{
    Dof, insert_dynamic, planar_pin, planar_pose, plate_mass_properties, revolute_z,
    set_spring_damper,
};
use super::statics::Configuration;
use crate::model::{CellFidelity, Element, Preset};

/// A traction spring-damper (the active layer) acting on a joint coordinate through a lever:
/// its extension is x4 = lever·(q − q_rest) and it is pulled towards the exciter stroke x3.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Traction {
    /// k_l, N/m.
    pub stiffness_n_per_m: f64,
    /// d_l, N·s/m.
    pub damping_n_s_per_m: f64,
    /// x4 per unit of joint coordinate: ±e for a condensed cell (m/rad), 1 for a prismatic joint.
    pub lever: f64,
    /// Exciter stroke per volt of this cell, m/V.
    pub stroke_per_volt_m_per_v: f64,
}

/// One spring-damper on a one-DoF joint, in the joint's absolute coordinate (bend angle, rad,
/// or extension, m). Generalized force:
/// −K_p·(q − r) − C_p·q̇ − lever·[k_l·(x4 − x3) + d_l·(ẋ4 − ẋ3)].
#[derive(Clone, Debug, PartialEq)]
pub struct SpringDof {
    /// The multibody joint.
    pub joint: MultibodyJointHandle,
    /// Angular or linear coordinate.
    pub dof: Dof,
    /// Absolute coordinate at rapier's joint coordinate 0 (the built configuration).
    pub coord_at_zero: f64,
    /// Unstressed value of the coordinate (free curvature share; 0 for an extension).
    pub rest: f64,
    /// Passive stiffness K_p (N·m/rad or N/m).
    pub passive_stiffness: f64,
    /// Passive damping C_p (N·m·s/rad or N·s/m).
    pub passive_damping: f64,
    /// The active layer acting on this coordinate, if any.
    pub traction: Option<Traction>,
    /// Which actuator (0 = A0A, 1 = AB) and element (0-based) it belongs to.
    pub actuator: usize,
    /// Element index within the actuator.
    pub element: usize,
    /// Apparent inertia of the coordinate with all others free (1/diag(M⁻¹)), kg·m² or kg;
    /// limits the damper centring (see `Integrator::centering`). 0 until measured.
    pub effective_inertia: f64,
}

impl SpringDof {
    /// Total stiffness K = K_p + k_l·lever².
    pub fn stiffness(&self) -> f64 {
        self.passive_stiffness
            + self
                .traction
                .map_or(0.0, |t| t.stiffness_n_per_m * t.lever * t.lever)
    }

    /// Total damping C = C_p + d_l·lever².
    pub fn damping(&self) -> f64 {
        self.passive_damping
            + self
                .traction
                .map_or(0.0, |t| t.damping_n_s_per_m * t.lever * t.lever)
    }
}

/// A rigid link as the renderer and the energy bookkeeping need it.
#[derive(Clone, Debug, PartialEq)]
pub struct Link {
    /// The rapier body.
    pub body: RigidBodyHandle,
    /// What it is.
    pub kind: LinkKind,
    /// Length along its local x from its origin, m.
    pub length_m: f64,
    /// Its mass properties in its frame.
    pub mass: PlanarMass,
}

/// Kinds of links (for drawing).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LinkKind {
    /// The flap plate with shaft and counterweight (origin at B0).
    Flap,
    /// A condensed actuator link: passive layer, with an MFC layer over `active` of its length.
    Condensed {
        /// Actuator index (0 = A0A, 1 = AB).
        actuator: usize,
        /// Element index of the joint at its origin.
        element: usize,
    },
    /// Passive rocker of a full cell.
    Rocker {
        /// Actuator index.
        actuator: usize,
        /// Element index.
        element: usize,
    },
    /// Interface link of a full cell.
    Interface {
        /// Actuator index.
        actuator: usize,
        /// Node index (end of element).
        element: usize,
    },
    /// One half of a full cell's MFC layer (the prismatic pair).
    ActiveLayer {
        /// Actuator index.
        actuator: usize,
        /// Element index.
        element: usize,
    },
}

/// The built world and everything needed to drive and read it.
pub struct Mechanism {
    /// The rapier world.
    pub world: PhysicsWorld,
    /// Flap body (origin at B0, x along the flap).
    pub flap: RigidBodyHandle,
    /// Revolute joint B0.
    pub flap_joint: MultibodyJointHandle,
    /// Flap angle at joint coordinate 0, rad.
    pub flap_angle_at_zero: f64,
    /// Bearing damping, N·m·s/rad.
    pub bearing_damping: f64,
    /// All spring-dampers.
    pub springs: Vec<SpringDof>,
    /// Joints with neither spring nor damping (full cell: the active layer's pivots).
    pub free_joints: Vec<MultibodyJointHandle>,
    /// All links, for drawing and energies.
    pub links: Vec<Link>,
    /// Loop closures (pin A, and the full cell's per-cell loops): bodies and local anchors.
    pub closures: Vec<(RigidBodyHandle, DVec2, RigidBodyHandle, DVec2)>,
    /// The fidelity built.
    pub fidelity: CellFidelity,
}

/// Numerical settings of the world.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WorldSettings {
    /// Time step, s.
    pub dt_s: f64,
    /// PGS iterations per step for the loop closures.
    pub pgs_iterations: usize,
}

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
        world,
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
            0,
            &layout.frame_chain,
            bracket,
            0.0,
            &config.frame_bends_rad,
        ),
        (
            1,
            &layout.flap_chain,
            flap,
            config.flap_angle_rad,
            &config.flap_bends_rad,
        ),
    ]
    .map(
        |(actuator, chain, clamp_body, clamp_angle, bends)| match fidelity {
            CellFidelity::Condensed => build_condensed_chain(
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
        m.springs.iter().find(|s| s.actuator == 0).map(|s| s.joint),
    ]
    .into_iter()
    .flatten()
    .collect();
    for h in roots {
        let PhysicsWorld {
            multibody_joints,
            bodies,
            ..
        } = &mut m.world;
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

/// Condensed chain: one revolute joint per element at its centre, the active layer folded into
/// its stiffness K = E_p·I/L + k_l·e², damping C = d_θ/2 + d_l·e² and piezo moment. Returns the
/// tip link and its local tip point.
#[allow(clippy::too_many_arguments)]
fn build_condensed_chain(
    m: &mut Mechanism,
    actuator: usize,
    chain: &Chain,
    clamp_body: RigidBodyHandle,
    clamp_body_angle: f64,
    bends: &[f64],
    e: f64,
    width: f64,
    thickness: f64,
) -> Option<(RigidBodyHandle, DVec2)> {
    let (links, _) = chain.pose(bends);
    let lengths = chain.link_lengths_m();
    let rest = chain.rest_bends_rad();
    let mut parent = clamp_body;
    let mut anchor =
        chain.clamp_m + 0.5 * chain.elements[0].length_m * rotate(DVec2::X, chain.clamp_angle_rad);
    let mut angle_offset = chain.clamp_angle_rad;
    for (k, ((p_local, a_local), len)) in links.iter().zip(&lengths).enumerate() {
        let mass = chain.link_mass(k);
        let pose = planar_pose(
            rotate(*p_local, clamp_body_angle),
            a_local + clamp_body_angle,
        );
        let body = insert_dynamic(
            &mut m.world,
            pose,
            plate_mass_properties(&mass, width, thickness),
        );
        let joint = m.world.insert_multibody_joint(
            parent,
            body,
            revolute_z(anchor, angle_offset + bends[k]),
        )?;
        let el: &Element = &chain.elements[k];
        m.springs.push(SpringDof {
            joint,
            dof: Dof::Angular,
            coord_at_zero: bends[k],
            rest: rest[k],
            passive_stiffness: 0.5 * el.torsion_stiffness_n_m_per_rad,
            passive_damping: 0.5 * el.torsion_damping_n_m_s_per_rad,
            traction: el.active.then_some(Traction {
                stiffness_n_per_m: el.traction_stiffness_n_per_m,
                damping_n_s_per_m: el.traction_damping_n_s_per_m,
                lever: chain.mfc_sense() * e,
                stroke_per_volt_m_per_v: el.stroke_per_volt_m_per_v,
            }),
            actuator,
            element: k,
            effective_inertia: 0.0,
        });
        m.links.push(Link {
            body,
            kind: LinkKind::Condensed {
                actuator,
                element: k,
            },
            length_m: *len,
            mass,
        });
        parent = body;
        anchor = DVec2::new(*len, 0.0);
        angle_offset = 0.0;
    }
    Some((parent, anchor))
}
