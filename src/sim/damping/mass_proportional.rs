//! Rayleigh's mass-proportional damping α·M: a force −α·m·v on every link's centre of mass and
//! a torque −α·I·ω about it — in the joint coordinates exactly α·M(q)·q̇. Explicit, at the
//! step's start tₙ (where the leapfrog evaluates its forces), extrapolated linearly from the
//! links' velocities: second order.
//!
//! rapier writes a multibody link's rigid-body velocity from the joint velocities at the start
//! of its velocity solve and not after the last substep, so between steps a link body holds
//! the velocity of the step *before* the last one: v(tₙ₋₃⁄₂) before step n. Extrapolated by
//! half a step from there (as if it were v(tₙ₋½)) the force came one step late and the scheme
//! was first order (2.0 × per halving of the step with α = 1 1/s); from tₙ₋₃⁄₂ and tₙ₋₅⁄₂ to tₙ,
//! 2.5·v₁ − 1.5·v₂, it is second order and stable while α·dt < 0.45.

use rapier3d_f64::prelude::*;

use super::super::mechanism::Link;

/// The mass-proportional damping of a mechanism's links.
#[derive(Clone, Debug, PartialEq)]
pub struct MassProportional {
    alpha_per_s: f64,
    /// Each link's (v, ω_z) as read before the last step (the velocity at tₙ₋₃⁄₂).
    previous: Vec<(Vector, f64)>,
    /// Each link's (v, ω_z) at the start of the step being taken, extrapolated.
    applied: Vec<(Vector, f64)>,
    /// What was applied over the step before it (booked once its velocity is readable).
    applied_before: Vec<(Vector, f64)>,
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
            applied: Vec::new(),
            applied_before: Vec::new(),
        })
    }

    /// Sets every link's damping force for the step about to be taken.
    pub fn apply(&mut self, world: &mut PhysicsWorld, links: &[Link]) {
        let now = velocities(world, links);
        let extrapolated = if self.previous.len() == now.len() {
            now.iter()
                .zip(&self.previous)
                .map(|(n, p)| (2.5 * n.0 - 1.5 * p.0, 2.5 * n.1 - 1.5 * p.1))
                .collect()
        } else {
            now.clone()
        };
        self.applied_before = std::mem::replace(&mut self.applied, extrapolated);
        for (l, (v, w)) in links.iter().zip(&self.applied) {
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

    /// Energy the forces took out over the step before the one just taken, J: its force times
    /// its displacement, dt times the velocity the bodies hold after this step (that step's).
    /// Booked one step late, since only then can its velocity be read.
    pub fn dissipated_j(&self, world: &PhysicsWorld, links: &[Link], dt: f64) -> f64 {
        let moved = velocities(world, links);
        links
            .iter()
            .zip(&self.applied_before)
            .zip(&moved)
            .map(|((l, (vf, wf)), (v, w))| {
                self.alpha_per_s
                    * (l.mass.mass_kg * vf.dot(*v) + l.mass.inertia_kg_m2 * wf * w)
                    * dt
            })
            .sum()
    }

    /// Forgets the velocity history (a restart from rest).
    pub fn restart(&mut self) {
        self.previous.clear();
        self.applied.clear();
        self.applied_before.clear();
    }
}
