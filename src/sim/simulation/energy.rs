//! The energy ledger as a simulation steps: the exciters' work (over a step, and the jump of a
//! shaped step's stair at its start), the dissipation, the energies stored now, and the scale
//! the divergence check measures against.

use super::Simulation;
use crate::sim::damping::SpringMemory;
use crate::sim::energy::{DofState, Energies};

impl Simulation {
    /// A shaped step's later stairs jump the exciters' strokes at the step's start `t` (on the
    /// grid): the springs' energy jump at the state there is the exciters' work, as at t = 0.
    pub(super) fn account_command_jump(&mut self, t: f64, dt: f64) {
        let e = self.drive.excitation();
        let Some(train) = &e.shaped_by else {
            return;
        };
        if e.waveform != crate::model::Waveform::Step || t <= 0.0 {
            return;
        }
        // Well outside the excitation's guard before a stair, well inside the step.
        let near = 1e-3 * dt;
        if !train.impulses().iter().any(|i| (i.time_s - t).abs() < near) {
            return;
        }
        let before = self.elastic_energy_j(self.drive.effective_v(t - near));
        let after = self.elastic_energy_j(self.drive.effective_v(t));
        self.ledger.exciter_work_j += after - before;
    }

    pub(super) fn account_energy(&mut self, before: &[DofState], t: f64, dt: f64) {
        let tm = t + 0.5 * dt;
        let (u_mid, du_mid) = self.drive.effective_and_rate(tm);
        let mut dissipation = 0.0;
        let mut power = 0.0;
        for ((s, b), a) in self.mech.springs.iter().zip(before).zip(&self.dofs) {
            let rate = (a.q - b.q) / dt;
            dissipation += s.passive_damping * rate * rate;
            if let Some(tr) = s.traction {
                let q_mid = 0.5 * (a.q + b.q);
                let x4 = tr.lever * (q_mid - s.rest);
                let x4_rate = tr.lever * rate;
                let x3 = tr.stroke_per_volt_m_per_v * u_mid;
                let x3_rate = tr.stroke_per_volt_m_per_v * du_mid;
                let slip = x4_rate - x3_rate;
                dissipation += tr.damping_n_s_per_m * slip * slip;
                let force_on_layer =
                    tr.stiffness_n_per_m * (x3 - x4) + tr.damping_n_s_per_m * (x3_rate - x4_rate);
                power += force_on_layer * x3_rate;
            }
        }
        let flap_rate = self.flap_rate_rad_s();
        dissipation += self.mech.bearing_damping * flap_rate * flap_rate;
        self.ledger.dissipated_j += dissipation * dt;
        self.ledger.exciter_work_j += power * dt;
    }

    /// Energy scale of the mechanism, J: every joint spring turned 0.1 rad (an extension 0.1 mm),
    /// plus its weight lifted 0.1 m.
    pub(super) fn energy_scale_j(&self) -> f64 {
        let springs: f64 = self
            .mech
            .springs
            .iter()
            .map(|s| {
                let q = match s.dof {
                    crate::sim::rapier_util::Dof::Angular => 0.1,
                    crate::sim::rapier_util::Dof::Linear => 1e-4,
                };
                s.stiffness() * q * q
            })
            .sum();
        let mass: f64 = self.mech.links.iter().map(|l| l.mass.mass_kg).sum();
        springs + mass * self.layout.gravity_m_s2.abs() * 0.1
    }

    pub(super) fn kinetic_energy_j(&self) -> f64 {
        self.mech
            .links
            .iter()
            .map(|l| self.mech.world.bodies[l.body].kinetic_energy())
            .sum()
    }

    pub(super) fn gravitational_energy_j(&self) -> f64 {
        let g = self.layout.gravity_m_s2;
        self.mech
            .links
            .iter()
            .map(|l| {
                // From the link's own mass model: rapier's world COM is stale before the first step.
                let com = self.world_point(l.body, l.mass.com_m);
                g * l.mass.mass_kg * com.y
            })
            .sum()
    }

    /// Energies of the current state.
    pub fn energies(&self) -> Energies {
        let u = self.drive.effective_v(self.time_s);
        Energies {
            kinetic_j: self.kinetic_energy_j(),
            elastic_j: self.elastic_energy_j(u),
            gravitational_j: self.gravitational_energy_j() - self.initial_gravitational_j,
            dissipated_j: self.ledger.dissipated_j,
            exciter_work_j: self.ledger.exciter_work_j,
        }
    }

    /// Elastic energy of the springs in the current state with the MFCs at `u` V, J.
    pub(super) fn elastic_energy_j(&self, u: f64) -> f64 {
        self.mech
            .springs
            .iter()
            .zip(&self.dofs)
            .map(|(s, d)| {
                let dq = d.q - s.rest;
                let mut e = 0.5 * s.passive_stiffness * dq * dq;
                if let Some(tr) = s.traction {
                    let slip = tr.lever * dq - tr.stroke_per_volt_m_per_v * u;
                    e += 0.5 * tr.stiffness_n_per_m * slip * slip;
                }
                e
            })
            .sum::<f64>()
            + self
                .memory
                .iter()
                .flatten()
                .map(SpringMemory::stored_j)
                .sum::<f64>()
    }

    /// Mechanical energy at t = 0 (kinetic + elastic), J.
    pub fn initial_mechanical_energy_j(&self) -> f64 {
        self.initial_mechanical_j
    }
}
