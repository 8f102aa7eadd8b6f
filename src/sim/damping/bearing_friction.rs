//! Coulomb friction in the flap bearing B0, regularised: T = −T_f·tanh(φ̇/w). Each step it is
//! the bearing damper T_f·tanh(φ̇/w)/φ̇ at the rate extrapolated to the step's middle (T_f/w
//! at rest), made implicit by rapier like the bearing's own damper: stable however small w is.

/// The bearing's friction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BearingFriction {
    /// T_f, N·m.
    pub torque_n_m: f64,
    /// w, rad/s.
    pub width_rad_s: f64,
    previous_rate: Option<f64>,
}

impl BearingFriction {
    /// T_f in N·m and width w in rad/s; `None` for T_f = 0.
    pub fn new(torque_n_m: f64, width_rad_s: f64) -> Option<Self> {
        (torque_n_m > 0.0).then_some(Self {
            torque_n_m,
            width_rad_s,
            previous_rate: None,
        })
    }

    /// The friction torque at rate `rate` rad/s (resisting), N·m.
    pub fn torque_at(&self, rate: f64) -> f64 {
        -self.torque_n_m * (rate / self.width_rad_s).tanh()
    }

    /// The equivalent damper for the step about to be taken from a flap rate `rate`, N·m·s/rad.
    pub fn damper_for_step(&mut self, rate: f64) -> f64 {
        let middle = self.previous_rate.map_or(rate, |p| 1.5 * rate - 0.5 * p);
        self.previous_rate = Some(rate);
        let x = middle / self.width_rad_s;
        if x.abs() < 1e-6 {
            self.torque_n_m / self.width_rad_s
        } else {
            self.torque_n_m * x.tanh() / middle
        }
    }

    /// Forgets the rate history (a restart from rest).
    pub fn restart(&mut self) {
        self.previous_rate = None;
    }
}
