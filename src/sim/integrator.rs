//! How rapier's implicit joint springs are used as a second-order scheme: damping
//! compensation (explicit stiffness) and damper centring, and the exciter's timing in a step.

use rapier3d_f64::prelude::*;

use super::damping::SpringLoad;
use super::error::SimError;
use super::mechanism::SpringDof;
use super::piezo_drive::PiezoDrive;
use super::rapier_util::set_spring_damper;

/// Margin of the explicit stiffness' stability bound in [`Integrator::compensation`]: the
/// bound for an inertia-free DoF divided by this (every real inertia adds to it). At 1.5 the
/// full cell's MFC traction spring (K·dt/C = 1.34 at 8 ms) keeps 99.75 % of its stiffness
/// explicit in the 8-ms companion of a 4-ms run, which made that companion first order (its
/// error 1.97 × the 4-ms run's; 3.6 × while the damper was held at zero, β_j = 0.75).
pub const STIFFNESS_STABILITY_MARGIN: f64 = 1.5;

/// How rapier's multibody integrator is used for the spring-dampers (all in one step of dt).
///
/// rapier integrates a joint spring K and damper d implicitly: M·Δv/dt = f − K·(q + dt·v⁺ − r) − d·v⁺,
/// then q⁺ = q + dt·v⁺. Setting the damper to d = C − β·K·dt removes β of the spring's implicit
/// velocity term (its numerical damping, ≈ ω·dt/2 per mode); β = 1 leaves the stiffness explicit
/// and the damping implicit, a symplectic-Euler (leapfrog) scheme for the elastic forces.
/// Its remaining first-order error is the damper acting on v⁺ (half a step late): an armature
/// of −γ·C·dt/2 turns that into the trapezoidal −C·(v + v⁺)/2 for γ = 1 (second order).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Integrator {
    /// Time step, s.
    pub dt_s: f64,
    /// Share β of the spring's implicit velocity term removed.
    pub beta: f64,
    /// Share γ of the damper centred by the armature correction.
    pub gamma: f64,
}

impl Integrator {
    /// Centring γ_j actually used on a spring-damper: the global γ, limited so that explicit
    /// stiffness stays stable (per DoF: dt²·K < 2·M + (1 − γ)·C·dt, with a safety factor 2);
    /// 0 on a spring that is not [`SpringDof::centred`].
    pub fn centering(&self, s: &SpringDof) -> f64 {
        if !s.centred {
            return 0.0;
        }
        self.centering_of(s.stiffness(), s.damping(), s.effective_inertia)
    }

    /// [`Integrator::centering`] of a spring-damper with stiffness `k`, damping `c` and
    /// apparent inertia `effective_inertia` (SI units of the coordinate).
    pub fn centering_of(&self, k: f64, c: f64, effective_inertia: f64) -> f64 {
        let h = self.dt_s;
        if c <= 0.0 {
            return 0.0;
        }
        let limit = 1.0 - 2.0 * (h * h * k - 2.0 * effective_inertia) / (c * h);
        self.gamma * limit.clamp(0.0, 1.0)
    }

    /// Compensation β_j actually used on a spring-damper: the global β, limited so that the
    /// explicit share of the stiffness stays stable with a margin. On a DoF of inertia M with
    /// the damper uncentred (γ_j = 0) the step is stable while (2β_j − 1)·dt²·K < 4·M + 2·C·dt;
    /// with M = 0 (the bound that holds for every inertia) and the margin
    /// [`STIFFNESS_STABILITY_MARGIN`]: β_j ≤ ½ + C/(margin·K·dt). The damper rapier then
    /// integrates, C − β_j·K·dt, may be negative: what it adds to the mass matrix,
    /// dt·C + (1 − β_j)·dt²·K, is not. A joint without damping (an undamped CFC,
    /// `passive_damping_grade = 0`) keeps rapier's implicit spring: stable, with some
    /// numerical damping.
    pub fn compensation(&self, s: &SpringDof) -> f64 {
        self.compensation_of(s.stiffness(), s.damping())
    }

    /// [`Integrator::compensation`] of a spring-damper with stiffness `k` and damping `c`.
    pub fn compensation_of(&self, k: f64, c: f64) -> f64 {
        if k <= 0.0 {
            return self.beta;
        }
        if c <= 0.0 {
            return 0.0;
        }
        // C/(K·dt) itself (the damper at zero) is below the stability bound wherever that
        // bound is below 1; the larger of the two keeps the choice monotone in the damping.
        let ratio = c / (k * self.dt_s);
        let bound = ratio.max(0.5 + ratio / STIFFNESS_STABILITY_MARGIN);
        self.beta.min(bound).max(0.0)
    }

    /// When in the step [t, t+dt] to evaluate the exciter for the spring and for the damper term
    /// of a spring-damper with compensation `beta` and centring `gamma`.
    pub fn drive_times(&self, t: f64, beta: f64, gamma: f64) -> (f64, f64) {
        let dt = self.dt_s;
        (
            t + (1.0 - beta) * dt,
            t + (1.0 - 0.5 * beta - 0.5 * gamma).max(0.0) * dt,
        )
    }

    /// Sets a spring-damper for the step starting at `t`: stiffness K, the rest shifted by the
    /// exciter's pull (K·r' = K·r + lever·(k_l·x3 + d_l·ẋ3)), the compensated damping and the
    /// centring armature.
    pub fn drive(
        &self,
        world: &mut PhysicsWorld,
        s: &SpringDof,
        input: &PiezoDrive,
        t: f64,
    ) -> Result<(), SimError> {
        self.drive_loaded(world, s, input, t, SpringLoad::default())
    }

    /// [`Integrator::drive`] with the Maxwell branches' `load` on the joint over the step.
    pub fn drive_loaded(
        &self,
        world: &mut PhysicsWorld,
        s: &SpringDof,
        input: &PiezoDrive,
        t: f64,
        load: SpringLoad,
    ) -> Result<(), SimError> {
        let gamma = self.centering(s);
        let (t_spring, t_damper) = self.drive_times(t, self.compensation(s), gamma);
        let (x3, x3_rate) = s.traction.map_or((0.0, 0.0), |tr| {
            let g = tr.stroke_per_volt_m_per_v;
            (
                g * input.effective_v(t_spring),
                g * input.effective_and_rate(t_damper).1,
            )
        });
        self.set_loaded(world, s, x3, x3_rate, gamma, load)
    }

    /// Sets a spring-damper with the exciter at (x3, ẋ3).
    pub fn set(
        &self,
        world: &mut PhysicsWorld,
        s: &SpringDof,
        x3: f64,
        x3_rate: f64,
        gamma: f64,
    ) -> Result<(), SimError> {
        self.set_loaded(world, s, x3, x3_rate, gamma, SpringLoad::default())
    }

    /// [`Integrator::set`] with the Maxwell branches' `load`: its constant force moves the
    /// spring's rest, its damper (already at the step's middle) adds to rapier's uncentred.
    /// It does not count towards the damping that keeps the explicit stiffness stable: a
    /// long branch's damper is the implicit half of a spring whose other half is explicit
    /// (counted, it made a loss-factor run without grade dampers diverge); left out, the
    /// branch drops out of the inertia-free stability bound for any relaxation time.
    pub fn set_loaded(
        &self,
        world: &mut PhysicsWorld,
        s: &SpringDof,
        x3: f64,
        x3_rate: f64,
        gamma: f64,
        load: SpringLoad,
    ) -> Result<(), SimError> {
        let k = s.stiffness();
        let c = s.damping();
        let (drive_k, drive_d) = s.traction.map_or((0.0, 0.0), |t| {
            (t.lever * t.stiffness_n_per_m, t.lever * t.damping_n_s_per_m)
        });
        let rest = if k > 0.0 {
            s.rest + (drive_k * x3 + drive_d * x3_rate - load.force) / k
        } else {
            s.rest
        };
        let damping = c + load.damping - self.compensation_of(k, c) * k * self.dt_s;
        let armature = -0.5 * gamma * c * self.dt_s;
        set_spring_damper(
            world,
            s.joint,
            s.dof,
            k,
            rest - s.coord_at_zero,
            damping,
            armature,
        )
        .ok_or_else(|| SimError::Internal("stale joint handle".into()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The factor by which one step of an inertia-free spring-damper (γ_j = 0) multiplies its
    /// deflection: rapier's C − β·K·dt on v⁺, its K·dt² on the mass-matrix diagonal.
    fn inertia_free_factor(k: f64, c: f64, dt: f64, beta: f64) -> f64 {
        1.0 - dt * k / (c + (1.0 - beta) * k * dt)
    }

    #[test]
    fn the_explicit_share_keeps_an_inertia_free_joint_stable_with_its_margin() {
        let i = Integrator {
            dt_s: 4e-3,
            beta: 1.0,
            gamma: 1.0,
        };
        for ratio in [0.01, 0.3, 0.7, 1.0, 1.2, 1.3, 1.34, 2.0, 5.0, 40.0] {
            // K·dt/C = ratio.
            let c = 0.1;
            let k = ratio * c / i.dt_s;
            let beta = i.compensation_of(k, c);
            assert!((0.0..=1.0).contains(&beta), "{ratio}: β_j = {beta}");
            let factor = inertia_free_factor(k, c, i.dt_s, beta);
            // Stable with the margin: (2β − 1)·K·dt ≤ 2·C / margin.
            assert!(
                (2.0 * beta - 1.0) * k * i.dt_s <= 2.0 * c / STIFFNESS_STABILITY_MARGIN + 1e-12,
                "{ratio}: β_j = {beta}, factor {factor}"
            );
            assert!(factor.abs() < 1.0, "{ratio}: β_j = {beta}, factor {factor}");
            // The whole stiffness explicit wherever the margin allows it (the damper rapier
            // integrates is then negative, what it adds to the mass matrix is not); the MFC
            // traction spring at 8 ms, K·dt/C = 1.34, keeps β_j = 0.9975.
            if ratio <= 2.0 / STIFFNESS_STABILITY_MARGIN {
                assert_eq!(beta, 1.0, "{ratio}");
            }
        }
        // Beyond the bound the explicit stiffness is unstable: the limit is needed.
        let (c, ratio) = (0.1, 5.0);
        let k = ratio * c / i.dt_s;
        assert!(inertia_free_factor(k, c, i.dt_s, 1.0).abs() > 1.0);
        // No damping: rapier's implicit spring, as before.
        assert_eq!(i.compensation_of(1.0, 0.0), 0.0);
    }
}
