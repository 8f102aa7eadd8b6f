//! The pre-roll: lets a built mechanism settle into its own static equilibrium (the full cell is
//! built unstressed; a held voltage moves any model) with extra bearing damping, then restores
//! the bearing and starts from rest. A mechanism that does not settle is an error.

use rapier3d_f64::prelude::*;

use super::error::SimError;
use super::mechanism::Mechanism;
use super::rapier_util::{Dof, set_spring_damper};

/// Longest pre-roll, s of simulated time.
pub const MAX_RELAX_S: f64 = 20.0;

/// Kinetic energy below which the mechanism counts as at rest, relative to the energy scale
/// `relax_damping²/inertia` of the flap mode (≈ I·ω0²).
const REST_FRACTION: f64 = 1e-15;

/// Sets the viscous damping of the bearing B0, N·m·s/rad.
pub fn set_bearing_damping(mech: &mut Mechanism, c: f64) -> Result<(), SimError> {
    set_spring_damper(
        &mut mech.world,
        mech.flap_joint,
        Dof::Angular,
        0.0,
        0.0,
        c,
        0.0,
    )
    .ok_or_else(|| SimError::Internal("stale flap joint".into()))
}

fn kinetic_energy_j(mech: &Mechanism) -> f64 {
    mech.links
        .iter()
        .map(|l| mech.world.bodies[l.body].kinetic_energy())
        .sum()
}

/// Steps `mech` at `dt_s` with the bearing damped by `relax_damping` (N·m·s/rad, critical for
/// the flap mode) until its kinetic energy falls below the rest threshold; then the bearing's own
/// damping is restored and every velocity zeroed (what is left is below the threshold).
pub fn relax_to_equilibrium(
    mech: &mut Mechanism,
    dt_s: f64,
    relax_damping: f64,
) -> Result<(), SimError> {
    let flap_inertia = mech
        .links
        .first()
        .map_or(1e-3, |l| l.mass.inertia_about(glam::DVec2::ZERO).max(1e-9));
    // I·ω² with ω = c/(2I): the flap mode's energy scale for a 1 rad swing.
    let energy_scale = relax_damping * relax_damping / (4.0 * flap_inertia);
    let threshold = REST_FRACTION * energy_scale.max(1e-12);
    let bearing = mech.bearing_damping;
    set_bearing_damping(mech, relax_damping)?;
    let max_steps = (MAX_RELAX_S / dt_s).ceil() as usize;
    let mut settled = false;
    let mut last_ke = f64::NAN;
    for i in 0..max_steps {
        mech.world.step();
        if i % 100 == 99 {
            last_ke = kinetic_energy_j(mech);
            if !last_ke.is_finite() {
                return Err(SimError::Diverged {
                    time_s: i as f64 * dt_s,
                    reason: "non-finite state while finding the equilibrium".into(),
                    suggested_dt_s: 0.25 * dt_s,
                });
            }
            if i as f64 * dt_s > 1.0 && last_ke < threshold {
                settled = true;
                break;
            }
        }
    }
    if !settled {
        return Err(SimError::NotSettled {
            after_s: MAX_RELAX_S,
            kinetic_energy_j: last_ke,
            threshold_j: threshold,
        });
    }
    set_bearing_damping(mech, bearing)?;
    let PhysicsWorld {
        multibody_joints, ..
    } = &mut mech.world.0;
    let handles: Vec<MultibodyJointHandle> = std::iter::once(mech.flap_joint)
        .chain(mech.springs.iter().map(|s| s.joint))
        .collect();
    for h in handles {
        if let Some((mb, _)) = multibody_joints.get_mut(h) {
            mb.generalized_velocity_mut().fill(0.0);
        }
    }
    Ok(())
}
