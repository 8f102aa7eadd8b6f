//! Coulomb friction in the flap bearing B0, regularised: T = −T_f·tanh(φ̇/w). Each step it is
//! the bearing damper d = T_f·tanh(φ̇/w)/φ̇ at the rate extrapolated to the step's start (T_f/w
//! at rest), made implicit by rapier like the bearing's own damper, and centred like the
//! joints' dampers: an armature −γ·d·dt/2 turns rapier's −d·φ̇⁺ into −d·(φ̇ + φ̇⁺)/2 (second
//! order; on φ̇⁺ alone the friction came half a step late, 2.0 × per halving of the step). Where
//! the damper is stiff (sticking, d·dt above the flap's inertia) γ shrinks so that the
//! armature takes at most half the inertia: stable however small w is.

/// The bearing's friction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BearingFriction {
    /// T_f, N·m.
    pub torque_n_m: f64,
    /// w, rad/s.
    pub width_rad_s: f64,
    /// A lower bound of the flap joint's inertia (the flap body about B0), kg·m².
    inertia_kg_m2: f64,
    previous_rate: Option<f64>,
}

/// What the friction sets on the bearing for one step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrictionStep {
    /// The damper d, N·m·s/rad.
    pub damper: f64,
    /// The share γ of it centred.
    pub centring: f64,
    /// The flap rate over the last step taken (the half-step rate φ̇ the centred damper
    /// averages with φ̇⁺), rad/s.
    pub rate_before: f64,
}

impl FrictionStep {
    /// The armature that centres the damper at step `dt_s`, kg·m².
    pub fn armature(&self, dt_s: f64) -> f64 {
        -0.5 * self.centring * self.damper * dt_s
    }

    /// Energy it took out over a step of `dt_s` that ended at rate `rate_after`, J: the torque
    /// d·((1 − γ/2)·φ̇⁺ + γ/2·φ̇) times the displacement dt·φ̇⁺.
    pub fn dissipated_j(&self, rate_after: f64, dt_s: f64) -> f64 {
        let g = self.centring;
        self.damper
            * ((1.0 - 0.5 * g) * rate_after + 0.5 * g * self.rate_before)
            * rate_after
            * dt_s
    }
}

impl BearingFriction {
    /// T_f in N·m, width w in rad/s, a lower bound of the flap's inertia about B0 in kg·m²;
    /// `None` for T_f = 0.
    pub fn new(torque_n_m: f64, width_rad_s: f64, inertia_kg_m2: f64) -> Option<Self> {
        (torque_n_m > 0.0).then_some(Self {
            torque_n_m,
            width_rad_s,
            inertia_kg_m2,
            previous_rate: None,
        })
    }

    /// The friction torque at rate `rate` rad/s (resisting), N·m.
    pub fn torque_at(&self, rate: f64) -> f64 {
        -self.torque_n_m * (rate / self.width_rad_s).tanh()
    }

    /// The damper and its centring for the step of `dt_s` about to be taken from a flap rate
    /// `rate` (the rate over the last step, at its middle).
    pub fn for_step(&mut self, rate: f64, dt_s: f64) -> FrictionStep {
        // The rates are half-step values: extrapolated by half a step to the step's start.
        let start = self.previous_rate.map_or(rate, |p| 1.5 * rate - 0.5 * p);
        self.previous_rate = Some(rate);
        let x = start / self.width_rad_s;
        let damper = if x.abs() < 1e-6 {
            self.torque_n_m / self.width_rad_s
        } else {
            self.torque_n_m * x.tanh() / start
        };
        let centring = (self.inertia_kg_m2 / (damper * dt_s).max(1e-300)).min(1.0);
        FrictionStep {
            damper,
            centring,
            rate_before: rate,
        }
    }

    /// Forgets the rate history (a restart from rest).
    pub fn restart(&mut self) {
        self.previous_rate = None;
    }
}
