//! Maxwell branches on one spring-damper: each a spring kᵢ in series with a damper of
//! relaxation time τᵢ, its force Fᵢ an internal variable. Over an interval h in which the
//! strain changes linearly by Δs the update Fᵢ⁺ = aᵢ·Fᵢ + kᵢ·τᵢ·(1 − aᵢ)·Δs/h, aᵢ = e^(−h/τᵢ), is
//! exact.
//!
//! The scheme is a leapfrog: a step's forces act at its start tₙ, and rapier's new velocity
//! v⁺ is the rate over [tₙ, tₙ₊₁], a half-step velocity. So the branches live on the half-step
//! grid: Fᵢ at tₙ₊½ from Fᵢ at tₙ₋½ over the strain's change between the two half steps,
//! h·(v⁻ + v⁺)/2, and the step applies their mean (Fᵢ(tₙ₋½) + Fᵢ(tₙ₊½))/2, the force at tₙ:
//! a constant part and a damper gainᵢ/4 on v⁺, implicit like the springs. Applying the
//! branch force over [tₙ, tₙ₊₁] instead (its mean over the step) is half a step late and
//! made the viscoelastic runs first order (2.1–2.3 × per halving of the step against 3.7).

use crate::model::MaxwellBranch;

use super::super::mechanism::SpringDof;

/// One branch in the simulation's units (N·m/rad or N/m, s), with its force.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Term {
    /// Branch stiffness kᵢ.
    stiffness: f64,
    /// aᵢ = e^(−h/τᵢ).
    decay: f64,
    /// kᵢ·τᵢ·(1 − aᵢ): a strain rate r between two half steps adds gain·r to the force.
    gain: f64,
    /// Fᵢ at the half step before the step being taken (N·m or N).
    force: f64,
    /// The strain's rate over the last step taken, Δs/h.
    last_rate: f64,
}

impl Term {
    fn new(stiffness: f64, branch: &MaxwellBranch, dt: f64) -> Self {
        let decay = (-dt / branch.time_s).exp();
        Self {
            stiffness,
            decay,
            gain: stiffness * branch.time_s * (1.0 - decay),
            force: 0.0,
            last_rate: 0.0,
        }
    }

    /// The force at the step's start without the part proportional to the new velocity, for a
    /// strain that changes by `imposed` over the step besides the joint's own motion.
    fn constant_force(&self, imposed: f64, dt: f64) -> f64 {
        0.5 * (1.0 + self.decay) * self.force + 0.25 * self.gain * (self.last_rate + imposed / dt)
    }

    /// The damper on the joint's strain rate over the step (per unit of strain rate).
    fn damper(&self) -> f64 {
        0.25 * self.gain
    }

    /// Advances over a step that changed the strain by `ds`; returns the force applied over it
    /// (at its start) and the new half-step force.
    fn advance(&mut self, ds: f64, dt: f64) -> (f64, f64) {
        let before = self.force;
        let rate = ds / dt;
        self.force = self.decay * before + self.gain * 0.5 * (self.last_rate + rate);
        self.last_rate = rate;
        (0.5 * (before + self.force), self.force)
    }

    fn stored_j(&self) -> f64 {
        if self.stiffness > 0.0 {
            0.5 * self.force * self.force / self.stiffness
        } else {
            0.0
        }
    }
}

/// What the branches of one spring add to its joint over the next step: a generalized force
/// (resisting positive motion) and a damper on the new velocity.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SpringLoad {
    /// Constant generalized force over the step, N·m or N.
    pub force: f64,
    /// Damper on the new velocity, N·m·s/rad or N·s/m.
    pub damping: f64,
}

/// The energy the branches of one spring exchanged over a step, J.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BranchStep {
    /// Dissipated in the branches' dampers.
    pub dissipated_j: f64,
    /// Work of the exciter on the traction branches.
    pub exciter_work_j: f64,
}

/// The Maxwell branches of one spring-damper: on its passive stiffness (strain q − rest) and on
/// its traction spring (strain lever·(q − rest) − x3).
#[derive(Clone, Debug, PartialEq)]
pub struct SpringMemory {
    passive: Vec<Term>,
    traction: Vec<Term>,
    lever: f64,
    dt: f64,
}

impl SpringMemory {
    /// The branches of `spring` at step `dt_s`: the passive layer's on its passive stiffness,
    /// the active layer's on its traction spring; `None` with no branch on either.
    pub fn new(
        spring: &SpringDof,
        passive: &[MaxwellBranch],
        active: &[MaxwellBranch],
        dt_s: f64,
    ) -> Option<Self> {
        let passive: Vec<Term> = if spring.passive_stiffness > 0.0 {
            passive
                .iter()
                .map(|b| Term::new(spring.passive_stiffness * b.relative_modulus, b, dt_s))
                .collect()
        } else {
            Vec::new()
        };
        let (traction, lever) = spring.traction.map_or((Vec::new(), 0.0), |t| {
            (
                active
                    .iter()
                    .map(|b| Term::new(t.stiffness_n_per_m * b.relative_modulus, b, dt_s))
                    .collect(),
                t.lever,
            )
        });
        (!passive.is_empty() || !traction.is_empty()).then_some(Self {
            passive,
            traction,
            lever,
            dt: dt_s,
        })
    }

    /// The load over the next step when the exciter's stroke changes by `dx3` m over it.
    pub fn load(&self, dx3: f64) -> SpringLoad {
        let dt = self.dt;
        let passive_force: f64 = self.passive.iter().map(|t| t.constant_force(0.0, dt)).sum();
        let traction_force: f64 = self
            .traction
            .iter()
            .map(|t| t.constant_force(-dx3, dt))
            .sum();
        let passive_damping: f64 = self.passive.iter().map(Term::damper).sum();
        let traction_damping: f64 = self.traction.iter().map(Term::damper).sum();
        SpringLoad {
            force: passive_force + self.lever * traction_force,
            damping: passive_damping + self.lever * self.lever * traction_damping,
        }
    }

    /// Advances the branches over a step in which the joint coordinate moved by `dq` and the
    /// exciter's stroke by `dx3`.
    pub fn advance(&mut self, dq: f64, dx3: f64) -> BranchStep {
        let dt = self.dt;
        let stored_before = self.stored_j();
        let mut work = 0.0;
        let mut exciter = 0.0;
        for t in &mut self.passive {
            work += t.advance(dq, dt).0 * dq;
        }
        let ds = self.lever * dq - dx3;
        for t in &mut self.traction {
            let (mean, _) = t.advance(ds, dt);
            // The mechanism strains the branch by lever·dq, the exciter by −dx3.
            work += mean * self.lever * dq;
            exciter -= mean * dx3;
        }
        BranchStep {
            dissipated_j: work + exciter - (self.stored_j() - stored_before),
            exciter_work_j: exciter,
        }
    }

    /// Energy held in the branches' springs, J.
    pub fn stored_j(&self) -> f64 {
        self.passive
            .iter()
            .chain(&self.traction)
            .map(Term::stored_j)
            .sum()
    }

    /// The branches' forces back to zero (a relaxed state at rest).
    pub fn relax(&mut self) {
        for t in self.passive.iter_mut().chain(&mut self.traction) {
            t.force = 0.0;
            t.last_rate = 0.0;
        }
    }

    /// The force of one spring with these branches (relative to `stiffness`) over the strain
    /// history `strain` sampled every `dt`, as the simulation integrates it: the rig of the
    /// storage- and loss-modulus check. Returns, for each sample k ≥ 1, the total force at
    /// the middle of the interval before it, t = (k − ½)·dt (the half-step grid the branches
    /// live on), the relaxed spring at the interval's mean strain; 0 for sample 0.
    pub fn force_history(
        branches: &[MaxwellBranch],
        stiffness: f64,
        strain: &[f64],
        dt: f64,
    ) -> Vec<f64> {
        let mut terms: Vec<Term> = branches
            .iter()
            .map(|b| Term::new(stiffness * b.relative_modulus, b, dt))
            .collect();
        let mut out = Vec::with_capacity(strain.len());
        let mut last = strain.first().copied().unwrap_or(0.0);
        out.push(0.0);
        for &s in strain.iter().skip(1) {
            let ds = s - last;
            let f: f64 = terms.iter_mut().map(|t| t.advance(ds, dt).1).sum();
            out.push(stiffness * 0.5 * (s + last) + f);
            last = s;
        }
        out
    }
}
