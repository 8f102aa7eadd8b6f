//! The damping beyond the paper's viscous grade, as a simulation steps it: the Maxwell
//! branches' load on each spring, Rayleigh's mass-proportional forces and the bearing's
//! friction set before each step, and what they dissipated booked after it.

use super::Simulation;
use crate::sim::damping::{
    BearingFriction, FrictionStep, MassProportional, SpringLoad, SpringMemory,
};
use crate::sim::energy::DofState;
use crate::sim::error::SimError;
use crate::sim::integrator::Integrator;

impl Simulation {
    /// Creates the branches, the mass-proportional forces and the friction the preset asks for.
    pub(super) fn attach_extra_damping(&mut self) {
        self.mass_damping = MassProportional::new(self.derived.mass_damping_per_s);
        self.friction = BearingFriction::new(
            self.preset.damping.bearing_friction_n_m,
            self.preset.damping.friction_width_rad_s,
            flap_inertia(&self.mech),
        )
        .map(|f| (f, FrictionStep::default()));
        let memory: Vec<Option<SpringMemory>> = self
            .mech
            .springs
            .iter()
            .map(|s| {
                SpringMemory::new(
                    s,
                    &self.derived.passive_branches,
                    &self.derived.active_branches,
                    self.options.time_step_s,
                )
            })
            .collect();
        if memory.iter().any(Option::is_some) {
            self.stroke_changes = vec![0.0; memory.len()];
            self.memory = memory;
        }
    }

    /// Back to a relaxed state at rest (the start of a run): no branch force, no history, and
    /// the branches at the rest's voltage, so that a signal that starts elsewhere strains them.
    pub(super) fn restart_extra_damping(&mut self) {
        for m in self.memory.iter_mut().flatten() {
            m.relax();
        }
        if let Some(m) = &mut self.mass_damping {
            m.restart();
        }
        if let Some((f, _)) = &mut self.friction {
            f.restart();
        }
        self.branch_voltage_v = self.rest_effective_v;
    }

    /// Drives every spring for the step from `t` with its Maxwell branches' load.
    pub(super) fn drive_with_memory(
        &mut self,
        integrator: &Integrator,
        t: f64,
    ) -> Result<(), SimError> {
        let dt = self.options.time_step_s;
        let next = self.drive.effective_v(t + dt);
        let du = next - self.branch_voltage_v;
        self.branch_voltage_v = next;
        for (i, s) in self.mech.springs.iter().enumerate() {
            let dx3 = s.traction.map_or(0.0, |tr| tr.stroke_per_volt_m_per_v * du);
            self.stroke_changes[i] = dx3;
            let load = self.memory[i]
                .as_ref()
                .map_or(SpringLoad::default(), |m| m.load(dx3));
            if s.traction.is_some() || self.memory[i].is_some() {
                integrator.drive_loaded(&mut self.mech.world, s, &self.drive, t, load)?;
            }
        }
        Ok(())
    }

    /// Sets the mass-proportional forces and the bearing friction's damper for the next step.
    pub(super) fn apply_extra_damping(&mut self) -> Result<(), SimError> {
        if let Some(m) = &mut self.mass_damping {
            m.apply(&mut self.mech.world, &self.mech.links);
        }
        if self.friction.is_some() {
            let rate = self.flap_rate_rad_s();
            let dt = self.options.time_step_s;
            if let Some((f, step)) = &mut self.friction {
                *step = f.for_step(rate, dt);
                crate::sim::rapier_util::set_spring_damper(
                    &mut self.mech.world,
                    self.mech.flap_joint,
                    crate::sim::rapier_util::Dof::Angular,
                    0.0,
                    0.0,
                    self.mech.bearing_damping + step.damper,
                    step.armature(dt),
                )
                .ok_or_else(|| SimError::Internal("stale flap joint".into()))?;
            }
        }
        Ok(())
    }

    /// Advances the Maxwell branches over the step just taken and books what the extra
    /// damping took out (and what the exciters did on the branches).
    pub(super) fn account_extra_damping(&mut self, before: &[DofState], dt: f64) {
        for (i, m) in self.memory.iter_mut().enumerate() {
            if let Some(m) = m {
                let dq = self.dofs[i].q - before[i].q;
                let e = m.advance(dq, self.stroke_changes[i]);
                self.ledger.dissipated_j += e.dissipated_j;
                self.ledger.exciter_work_j += e.exciter_work_j;
            }
        }
        if let Some(m) = &self.mass_damping {
            self.ledger.dissipated_j += m.dissipated_j(&self.mech.world, &self.mech.links, dt);
        }
        if let Some((_, step)) = self.friction {
            self.ledger.dissipated_j += step.dissipated_j(self.flap_rate_rad_s(), dt);
        }
    }
}

/// The flap body's inertia about B0, kg·m² (a lower bound of the flap joint's): the first link.
fn flap_inertia(mech: &crate::sim::mechanism::Mechanism) -> f64 {
    mech.links
        .first()
        .map_or(1e-6, |l| l.mass.inertia_about(glam::DVec2::ZERO).max(1e-9))
}
