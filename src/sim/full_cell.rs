//! The paper's two-layer cell (Fig. 4/5), built in the unstressed configuration at φ = 0:
//! per element a passive rocker with a torsion spring-damper k_θ, d_θ (Eq. 2–3) at each end,
//! an interface link at every inner node, and on active elements the MFC layer at offset e on
//! the convex side: a pivoted half-layer, a prismatic joint whose extension x4 is pulled through
//! k_l, d_l (Eq. 5–6) towards the exciter stroke x3(t), and a second half-layer pinned to the
//! next node's interface link (one kinematic loop per active cell). The last rocker ends at pin A.

use glam::DVec2;
use rapier3d_f64::prelude::*;

use super::layout::{Chain, PlanarMass, rotate};
use super::mechanism::{Actuator, Link, LinkKind, Mechanism, SpringDof, Traction};
use super::rapier_util::{
    Dof, insert_dynamic, planar_pin, planar_pose, plate_mass_properties, prismatic_x, revolute_z,
};
use crate::model::Preset;

/// Mass of an interface link, kg: a numerical choice (it only carries the nodes).
pub const INTERFACE_MASS_KG: f64 = 1.0e-5;

/// A body at a node, with the direction of its local x and the node's position in its frame.
#[derive(Clone, Copy)]
struct NodeBody {
    body: RigidBodyHandle,
    /// Node position in the body's local frame.
    node_local: DVec2,
    /// Direction of the body's x axis (world = clamp frame at φ = 0), rad.
    angle: f64,
    /// Body origin in the clamp frame.
    origin: DVec2,
}

impl NodeBody {
    fn to_local(self, p: DVec2) -> DVec2 {
        rotate(p - self.origin, -self.angle)
    }
}

/// Builds one actuator of full cells; returns the tip body and its local pin point. Geometry in
/// the clamping body's frame, which coincides with the world at φ = 0 (the flap is built there).
#[allow(clippy::too_many_arguments)]
pub fn build_chain(
    m: &mut Mechanism,
    actuator: Actuator,
    chain: &Chain,
    clamp_body: RigidBodyHandle,
    e: f64,
    width: f64,
    preset: &Preset,
) -> Option<(RigidBodyHandle, DVec2)> {
    let n = chain.elements.len();
    let k0 = chain.curvature_per_m;
    let side = -chain.mfc_sense(); // the MFC's side along the chain's left normal
    // The densities at the preset's temperature (they keep each element's mass as it stretches).
    let a = &*crate::model::thermal::actuator_at_temperature(preset);
    let thickness_p = a.passive_thickness_m;
    let mut node = chain.clamp_m;
    // The body that holds node j (clamp, then interface links, last the final rocker's end),
    // with the direction of the chain at that node.
    let clamp_holder = NodeBody {
        body: clamp_body,
        node_local: chain.clamp_m,
        angle: 0.0,
        origin: DVec2::ZERO,
    };
    let mut holder_frame = clamp_holder;
    let mut direction = chain.clamp_angle_rad;
    let mut holders: Vec<(NodeBody, f64)> = Vec::with_capacity(n + 1); // (body, node direction)
    holders.push((clamp_holder, chain.clamp_angle_rad));
    let mut last_rocker = None;
    for j in 0..n {
        let el = &chain.elements[j];
        let l = el.length_m;
        let kink = 0.5 * k0 * l;
        // Start spring of element j.
        direction += kink;
        let rocker_mass = PlanarMass::rod(
            a.passive_density_kg_m3 * a.passive_width_m * thickness_p * l,
            DVec2::ZERO,
            DVec2::new(l, 0.0),
        );
        let rocker = insert_dynamic(
            &mut m.world,
            planar_pose(node, direction),
            plate_mass_properties(&rocker_mass, width, thickness_p),
        );
        let rel = direction - holder_frame.angle;
        let joint = m.world.insert_multibody_joint(
            holder_frame.body,
            rocker,
            revolute_z(holder_frame.to_local(node), rel),
        )?;
        m.springs.push(torsion(joint, kink, el, actuator, j));
        m.links.push(Link {
            body: rocker,
            kind: LinkKind::Rocker {
                actuator,
                element: j,
            },
            length_m: l,
            mass: rocker_mass,
        });
        let next = node + l * rotate(DVec2::X, direction);
        let rocker_frame = NodeBody {
            body: rocker,
            node_local: DVec2::new(l, 0.0),
            angle: direction,
            origin: node,
        };
        if j + 1 < n {
            // End spring of element j, onto the interface link at the next node.
            direction += kink;
            let if_mass =
                PlanarMass::rod(INTERFACE_MASS_KG, DVec2::ZERO, DVec2::new(0.0, side * e));
            let interface = insert_dynamic(
                &mut m.world,
                planar_pose(next, direction),
                plate_mass_properties(&if_mass, width, thickness_p),
            );
            let joint = m.world.insert_multibody_joint(
                rocker,
                interface,
                revolute_z(DVec2::new(l, 0.0), kink),
            )?;
            m.springs.push(torsion(joint, kink, el, actuator, j));
            m.links.push(Link {
                body: interface,
                kind: LinkKind::Interface {
                    actuator,
                    element: j,
                },
                length_m: e,
                mass: if_mass,
            });
            holder_frame = NodeBody {
                body: interface,
                node_local: DVec2::ZERO,
                angle: direction,
                origin: next,
            };
            holders.push((holder_frame, direction));
        } else {
            holders.push((rocker_frame, direction));
        }
        node = next;
        last_rocker = Some((rocker, DVec2::new(l, 0.0)));
    }
    // The MFC layers between the tops of consecutive node bodies.
    for j in 0..n {
        let el = &chain.elements[j];
        if !el.active {
            continue;
        }
        let (base, base_dir) = holders[j];
        let (end, end_dir) = holders[j + 1];
        let node_at = |nb: &NodeBody| nb.origin + rotate(nb.node_local, nb.angle);
        let top0 = node_at(&base) + side * e * rotate(DVec2::Y, base_dir);
        let top1 = node_at(&end) + side * e * rotate(DVec2::Y, end_dir);
        let span = top1 - top0;
        let la = span.length();
        let dir = span.y.atan2(span.x);
        let half_mass =
            0.5 * a.active_density_kg_m3 * a.active_width_m * a.active_thickness_m * el.length_m;
        let half = PlanarMass::rod(half_mass, DVec2::ZERO, DVec2::new(0.5 * la, 0.0));
        let pivot = insert_dynamic(
            &mut m.world,
            planar_pose(top0, dir),
            plate_mass_properties(&half, a.active_width_m, a.active_thickness_m),
        );
        let pivot_joint = m.world.insert_multibody_joint(
            base.body,
            pivot,
            revolute_z(base.to_local(top0), dir - base.angle),
        )?;
        m.free_joints.push(pivot_joint);
        let slider = insert_dynamic(
            &mut m.world,
            planar_pose(top0 + 0.5 * span, dir),
            plate_mass_properties(&half, a.active_width_m, a.active_thickness_m),
        );
        let slide = m.world.insert_multibody_joint(
            pivot,
            slider,
            prismatic_x(DVec2::new(0.5 * la, 0.0)),
        )?;
        m.springs.push(SpringDof {
            joint: slide,
            dof: Dof::Linear,
            coord_at_zero: 0.0,
            rest: 0.0,
            passive_stiffness: 0.0,
            passive_damping: 0.0,
            traction: Some(Traction {
                stiffness_n_per_m: el.traction_stiffness_n_per_m,
                damping_n_s_per_m: el.traction_damping_n_s_per_m,
                lever: 1.0,
                stroke_per_volt_m_per_v: el.stroke_per_volt_m_per_v,
            }),
            actuator,
            element: j,
            effective_inertia: 0.0,
            centred: false,
        });
        let end_top_local = end.to_local(top1);
        let slider_end = DVec2::new(0.5 * la, 0.0);
        m.world
            .insert_impulse_joint(slider, end.body, planar_pin(slider_end, end_top_local));
        m.closures
            .push((slider, slider_end, end.body, end_top_local));
        for body in [pivot, slider] {
            m.links.push(Link {
                body,
                kind: LinkKind::ActiveLayer {
                    actuator,
                    element: j,
                },
                length_m: 0.5 * la,
                mass: half,
            });
        }
    }
    last_rocker
}

/// A rocker's torsion spring-damper, its damper not centred (see [`SpringDof::centred`]).
fn torsion(
    joint: MultibodyJointHandle,
    rest: f64,
    el: &crate::model::Element,
    actuator: Actuator,
    element: usize,
) -> SpringDof {
    SpringDof {
        joint,
        dof: Dof::Angular,
        coord_at_zero: rest,
        rest,
        passive_stiffness: el.torsion_stiffness_n_m_per_rad,
        passive_damping: el.torsion_damping_n_m_s_per_rad,
        traction: None,
        actuator,
        element,
        effective_inertia: 0.0,
        centred: false,
    }
}
