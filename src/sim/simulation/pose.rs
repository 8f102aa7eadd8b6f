//! Where a simulation's bodies are: the flap's angle and rate, each link's pose, the joints'
//! positions and the pin's closure error, in the planar frame.

use glam::DVec2;
use rapier3d_f64::prelude::*;

use super::Simulation;
use crate::model::CellFidelity;
use crate::sim::mechanism::{Actuator, Link};
use crate::sim::rapier_util::joint_state;

impl Simulation {
    /// Every link with its current planar pose (origin, angle).
    pub fn link_poses(&self) -> Vec<(&Link, DVec2, f64)> {
        self.mech
            .links
            .iter()
            .map(|l| {
                let p = self.mech.world.bodies[l.body].position();
                let angle = p.rotation.to_scaled_axis().z;
                (l, DVec2::new(p.translation.x, p.translation.y), angle)
            })
            .collect()
    }

    /// World position of a body-local point.
    pub(super) fn world_point(&self, body: RigidBodyHandle, local: DVec2) -> DVec2 {
        let p = self.mech.world.bodies[body]
            .position()
            .transform_point(Vector::new(local.x, local.y, 0.0));
        DVec2::new(p.x, p.y)
    }

    /// Largest gap in any loop closure (pin A, full-cell loops), m.
    pub fn max_closure_error_m(&self) -> f64 {
        self.mech
            .closures
            .iter()
            .map(|(b1, a1, b2, a2)| {
                self.world_point(*b1, *a1)
                    .distance(self.world_point(*b2, *a2))
            })
            .fold(0.0, f64::max)
    }

    /// World positions of the element joints of the condensed model (A0A, then AB), m; empty
    /// for the full-cell model.
    pub fn joint_positions(&self) -> Vec<Vec<DVec2>> {
        if self.options.fidelity != CellFidelity::Condensed {
            return Vec::new();
        }
        Actuator::BOTH
            .iter()
            .map(|&a| self.link_poses().iter().filter(|(l, _, _)| matches!(l.kind, crate::sim::mechanism::LinkKind::Condensed { actuator, .. } if actuator == a)).map(|(_, p, _)| *p).collect())
            .collect()
    }

    /// Flap angle φ (relative rotation in B0, counter-clockwise = open), rad.
    pub fn flap_angle_rad(&self) -> f64 {
        joint_state(
            &self.mech.world,
            self.mech.flap_joint,
            crate::sim::rapier_util::Dof::Angular,
        )
        .map_or(f64::NAN, |(q, _)| q + self.mech.flap_angle_at_zero)
    }

    /// Flap angular rate, rad/s.
    pub fn flap_rate_rad_s(&self) -> f64 {
        joint_state(
            &self.mech.world,
            self.mech.flap_joint,
            crate::sim::rapier_util::Dof::Angular,
        )
        .map_or(f64::NAN, |(_, v)| v)
    }
}
