//! Rayleigh's mass-proportional damping α·M: a force −α·m·v on every link's centre of mass and
//! a torque −α·I·ω about it — in the joint coordinates exactly α·M(q)·q̇. Explicit, at the
//! step's middle by Adams–Bashforth (1.5·vₙ − 0.5·vₙ₋₁): second order, stable for α·dt < 1.

use rapier3d_f64::prelude::*;

use super::super::mechanism::Link;

/// The mass-proportional damping of a mechanism's links.
#[derive(Clone, Debug, PartialEq)]
pub struct MassProportional {
    alpha_per_s: f64,
    /// Each link's (v, ω_z) at the last step's start.
    previous: Vec<(Vector, f64)>,
    /// Each link's (v, ω_z) extrapolated to the middle of the step being taken.
    middle: Vec<(Vector, f64)>,
}

fn velocities(world: &PhysicsWorld, links: &[Link]) -> Vec<(Vector, f64)> {
    links
        .iter()
        .map(|l| {
            let b = &world.bodies[l.body];
            (b.linvel(), b.angvel().z)
        })
        .collect()
}

impl MassProportional {
    /// α in 1/s; `None` for α = 0.
    pub fn new(alpha_per_s: f64) -> Option<Self> {
        (alpha_per_s > 0.0).then_some(Self {
            alpha_per_s,
            previous: Vec::new(),
            middle: Vec::new(),
        })
    }

    /// Sets every link's damping force for the step about to be taken.
    pub fn apply(&mut self, world: &mut PhysicsWorld, links: &[Link]) {
        let now = velocities(world, links);
        self.middle = if self.previous.len() == now.len() {
            now.iter()
                .zip(&self.previous)
                .map(|(n, p)| (1.5 * n.0 - 0.5 * p.0, 1.5 * n.1 - 0.5 * p.1))
                .collect()
        } else {
            now.clone()
        };
        for (l, (v, w)) in links.iter().zip(&self.middle) {
            let b = &mut world.bodies[l.body];
            b.reset_forces(false);
            b.reset_torques(false);
            b.add_force(-self.alpha_per_s * l.mass.mass_kg * *v, false);
            b.add_torque(
                Vector::new(0.0, 0.0, -self.alpha_per_s * l.mass.inertia_kg_m2 * w),
                false,
            );
        }
        self.previous = now;
    }

    /// Energy the forces took out over the step just taken, J (force at the middle times the
    /// displacement, from the mean of the velocities before and after).
    pub fn dissipated_j(&self, world: &PhysicsWorld, links: &[Link], dt: f64) -> f64 {
        let after = velocities(world, links);
        links
            .iter()
            .zip(&self.middle)
            .zip(self.previous.iter().zip(&after))
            .map(|((l, (vm, wm)), ((v0, w0), (v1, w1)))| {
                let v = 0.5 * (*v0 + *v1);
                let w = 0.5 * (w0 + w1);
                self.alpha_per_s * (l.mass.mass_kg * vm.dot(v) + l.mass.inertia_kg_m2 * wm * w) * dt
            })
            .sum()
    }

    /// Forgets the velocity history (a restart from rest).
    pub fn restart(&mut self) {
        self.previous.clear();
        self.middle.clear();
    }
}
