//! The condensed cell: one revolute joint per element at its centre, the active layer statically
//! condensed into the joint (MODEL.md §2).

use glam::DVec2;
use rapier3d_f64::prelude::*;

use super::layout::{Chain, rotate};
use super::mechanism::{Actuator, Link, LinkKind, Mechanism, SpringDof, Traction};
use super::rapier_util::{Dof, insert_dynamic, planar_pose, plate_mass_properties, revolute_z};
use crate::model::Element;

/// Condensed chain: one revolute joint per element at its centre, the active layer folded into
/// its stiffness K = E_p·I/L + k_l·e², damping C = d_θ/2 + d_l·e² and piezo moment. Returns the
/// tip link and its local tip point.
#[allow(clippy::too_many_arguments)]
pub fn build_chain(
    m: &mut Mechanism,
    actuator: Actuator,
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
            centred: true,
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
