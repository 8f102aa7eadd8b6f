//! Small helpers around rapier3d-f64: planar poses, plate bodies, joint access.

use glam::DVec2;
use rapier3d_f64::prelude::*;

use super::layout::PlanarMass;

/// A 3D vector in the side-view plane (z = 0).
pub fn v3(p: DVec2) -> Vector {
    Vector::new(p.x, p.y, 0.0)
}

/// World pose of a body at planar position `p`, rotated by `angle` about z.
pub fn planar_pose(p: DVec2, angle: f64) -> Pose {
    Pose::from_parts(v3(p), Rotation::from_rotation_z(angle))
}

/// Rapier mass properties of a thin plate link: in-plane inertia from `m`, thickness along the
/// link's y and width along z (the out-of-plane inertias only keep the 3D solver well posed).
pub fn plate_mass_properties(m: &PlanarMass, width_m: f64, thickness_m: f64) -> MassProperties {
    let mass = m.mass_kg.max(1e-12);
    let izz = m.inertia_kg_m2.max(mass * thickness_m * thickness_m / 12.0);
    let ixx = mass * (width_m * width_m + thickness_m * thickness_m) / 12.0;
    let iyy = izz + mass * width_m * width_m / 12.0;
    MassProperties::new(v3(m.com_m), mass, Vector::new(ixx, iyy, izz))
}

/// Inserts a dynamic, never-sleeping body.
pub fn insert_dynamic(
    world: &mut PhysicsWorld,
    pose: Pose,
    mprops: MassProperties,
) -> RigidBodyHandle {
    world.insert_body(
        RigidBodyBuilder::dynamic()
            .pose(pose)
            .can_sleep(false)
            .additional_mass_properties(mprops),
    )
}

/// A revolute joint about z between `parent` (frame at `anchor` rotated by `angle`) and the
/// child's origin: its coordinate is the child's rotation relative to that frame.
pub fn revolute_z(anchor_in_parent: DVec2, angle: f64) -> GenericJoint {
    let mut j = RevoluteJointBuilder::new(Vector::Z)
        .local_anchor1(v3(anchor_in_parent))
        .local_anchor2(Vector::ZERO)
        .build();
    j.data.local_frame1.rotation = Rotation::from_rotation_z(angle) * j.data.local_frame1.rotation;
    j.data
}

/// A prismatic joint along the parent's local x at `anchor`, its coordinate the child's offset.
pub fn prismatic_x(anchor_in_parent: DVec2) -> GenericJoint {
    PrismaticJointBuilder::new(Vector::X)
        .local_anchor1(v3(anchor_in_parent))
        .local_anchor2(Vector::ZERO)
        .build()
        .data
}

/// An in-plane pin (x and y locked) between two points: closes a kinematic loop.
pub fn planar_pin(anchor1: DVec2, anchor2: DVec2) -> GenericJoint {
    GenericJointBuilder::new(JointAxesMask::LIN_X | JointAxesMask::LIN_Y)
        .local_anchor1(v3(anchor1))
        .local_anchor2(v3(anchor2))
        .build()
}

/// Which generalized coordinate of a one-DoF joint.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dof {
    /// Rotation about the joint axis (revolute).
    Angular,
    /// Translation along the joint axis (prismatic).
    Linear,
}

impl Dof {
    /// Index in rapier's 6-DoF spatial layout.
    pub fn spatial_axis(self) -> usize {
        match self {
            Dof::Linear => 0,
            Dof::Angular => 3,
        }
    }
}

/// Coordinate and rate of a one-DoF multibody joint.
pub fn joint_state(world: &PhysicsWorld, h: MultibodyJointHandle, dof: Dof) -> Option<(f64, f64)> {
    let (mb, link_id) = world.multibody_joints.get(h)?;
    let link = mb.link(link_id)?;
    let q = link.joint().coords()[dof.spatial_axis()];
    let v = mb.joint_velocity(link).get(0).copied()?;
    Some((q, v))
}

/// Sets the implicit spring (stiffness, rest in joint coordinates), the joint damping and the
/// armature of a one-DoF multibody joint. `None` if the handle is stale (a builder defect).
pub fn set_spring_damper(
    world: &mut PhysicsWorld,
    h: MultibodyJointHandle,
    dof: Dof,
    stiffness: f64,
    rest: f64,
    damping: f64,
    armature: f64,
) -> Option<()> {
    let (mb, link_id) = world.multibody_joints.get_mut(h)?;
    let assembly = mb.link(link_id)?.assembly_id();
    mb.link_mut(link_id)?
        .joint
        .set_spring(dof.spatial_axis(), stiffness, rest);
    *mb.damping_mut().get_mut(assembly)? = damping;
    *mb.armature_mut().get_mut(assembly)? = armature;
    Some(())
}
