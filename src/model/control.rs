//! The `[control]` table of a preset: a feedback loop on the flap angle through the same
//! piezo drive — PID with a filtered derivative and anti-windup, velocity (active damping)
//! feedback, feedforward from the static map, and the sensor that closes the loop.

use serde::{Deserialize, Serialize};

crate::named_enum! {
    /// Whether the loop is closed.
    pub enum ControlMode ("control mode") {
        /// Open loop: the `[excitation]` drives the MFCs (the paper's experiment).
        Off = "off",
        /// The controller's output drives the MFCs, tracking the setpoint.
        Feedback = "feedback",
        /// Feedforward alone: the static inverse of the setpoint, no sensor in the loop.
        Feedforward = "feedforward",
    }
}

crate::named_enum! {
    /// The setpoint's shape, about the rest angle the run starts at.
    pub enum SetpointKind ("setpoint") {
        /// A step of `setpoint_swing_deg` at t = 0.
        Step = "step",
        /// The paper's pulsating profile on the angle: swing/2·(1 − cos 2πft), `setpoint_cycles` cycles.
        Pulsating = "pulsating",
        /// A sine of amplitude `setpoint_swing_deg`, `setpoint_cycles` cycles.
        Sine = "sine",
        /// A table `t_s,flap_deg` (absolute angles) from `setpoint_csv`, linear between rows.
        Csv = "csv",
    }
}

/// The `[control]` table (angles in degrees, voltages in V, SI otherwise). Absent or at its
/// defaults it is not written back.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ControlTable {
    /// Off, feedback or feedforward alone.
    pub mode: ControlMode,
    /// The setpoint's shape.
    pub setpoint: SetpointKind,
    /// The commanded swing of the flap from its rest angle, ° (a step's size, the pulsating
    /// profile's peak-to-peak, a sine's amplitude).
    pub setpoint_swing_deg: f64,
    /// The setpoint's frequency (pulsating, sine), Hz.
    pub setpoint_frequency_hz: f64,
    /// The setpoint's cycles (pulsating, sine).
    pub setpoint_cycles: i64,
    /// The setpoint table (`t_s,flap_deg`) for `setpoint = "csv"`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub setpoint_csv: Option<String>,
    /// Proportional gain K_p, V per ° of error.
    pub kp_v_per_deg: f64,
    /// Integral gain K_i, V per ° of error per s.
    pub ki_v_per_deg_s: f64,
    /// Derivative gain K_d (on the error, filtered), V·s/°.
    pub kd_v_s_per_deg: f64,
    /// Corner of the derivative's first-order filter, Hz.
    pub derivative_filter_hz: f64,
    /// Velocity feedback K_v (active damping: −K_v·dφ/dt of the measured angle, filtered as
    /// the derivative), V·s/°.
    pub velocity_gain_v_s_per_deg: f64,
    /// Whether the static inverse of the setpoint is added to the feedback's output.
    pub feedforward: bool,
    /// The sensor's and controller's sample rate, Hz.
    pub sample_rate_hz: f64,
    /// Delay from sampling the angle to applying the voltage, s.
    pub delay_s: f64,
    /// The sensor's quantisation step, ° (0: none).
    pub quantisation_deg: f64,
    /// Standard deviation of the sensor's white noise, ° (0: none).
    pub noise_deg: f64,
    /// Seed of the noise (the same seed gives the same noise in every run).
    pub noise_seed: i64,
}

impl Default for ControlTable {
    /// Open loop. The gains are `acmlab tune --phase-margin 60` for the demonstrator and its
    /// default 10° step (to four digits; crossover 3.0 Hz, gain margin 12), a start when the
    /// loop is switched on; the sensor: 250 Hz, one sample of delay, an encoder of 0.01°, no
    /// noise.
    fn default() -> Self {
        Self {
            mode: ControlMode::Off,
            setpoint: SetpointKind::Step,
            setpoint_swing_deg: 10.0,
            setpoint_frequency_hz: 0.5,
            setpoint_cycles: 5,
            setpoint_csv: None,
            kp_v_per_deg: 505.7,
            ki_v_per_deg_s: 1926.0,
            kd_v_s_per_deg: 27.15,
            derivative_filter_hz: 30.31,
            velocity_gain_v_s_per_deg: 0.0,
            feedforward: true,
            sample_rate_hz: 250.0,
            delay_s: 0.004,
            quantisation_deg: 0.01,
            noise_deg: 0.0,
            noise_seed: 1,
        }
    }
}

impl ControlTable {
    /// Whether the controller drives the MFCs.
    pub fn is_active(&self) -> bool {
        self.mode != ControlMode::Off
    }

    /// True at the defaults: not written into saved presets.
    pub fn is_default(&self) -> bool {
        *self == Self::default()
    }

    /// The sample period, s.
    pub fn sample_period_s(&self) -> f64 {
        1.0 / self.sample_rate_hz
    }

    /// How long the setpoint's profile lasts, s (a step: none; the table's last row for csv,
    /// which the run layer knows).
    pub fn profile_duration_s(&self) -> Option<f64> {
        match self.setpoint {
            SetpointKind::Step | SetpointKind::Csv => None,
            SetpointKind::Pulsating | SetpointKind::Sine => {
                Some(self.setpoint_cycles as f64 / self.setpoint_frequency_hz)
            }
        }
    }
}
