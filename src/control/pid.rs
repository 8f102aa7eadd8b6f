//! The discrete controller: PID on the error with a filtered derivative, velocity feedback on
//! the measured angle (active damping), a feedforward voltage added, the output clamped to the
//! MFC's range with conditional integration (anti-windup). Evaluated once per sample.

/// The controller's gains (angles in °, voltages in V).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct PidGains {
    /// Proportional gain, V/°.
    pub kp: f64,
    /// Integral gain, V/(°·s).
    pub ki: f64,
    /// Derivative gain on the error, V·s/°.
    pub kd: f64,
    /// Corner of the derivative's first-order filter, Hz.
    pub derivative_filter_hz: f64,
    /// Velocity feedback on the measurement, V·s/°.
    pub velocity_gain: f64,
}

impl PidGains {
    /// The derivative filter's time constant T_f = 1/(2π f_c), s.
    pub fn filter_time_s(&self) -> f64 {
        1.0 / (std::f64::consts::TAU * self.derivative_filter_hz)
    }
}

/// A PID at sample period `ts` with its state.
#[derive(Clone, Debug)]
pub struct Pid {
    gains: PidGains,
    ts: f64,
    limits: (f64, f64),
    integral: f64,
    derivative: f64,
    velocity: f64,
    last: Option<(f64, f64)>,
    saturated: u64,
}

impl Pid {
    /// A controller at rest (no integral, no history) with output limits `limits` V.
    pub fn new(gains: PidGains, sample_period_s: f64, limits: (f64, f64)) -> Self {
        Self {
            gains,
            ts: sample_period_s,
            limits,
            integral: 0.0,
            derivative: 0.0,
            velocity: 0.0,
            last: None,
            saturated: 0,
        }
    }

    /// The voltage for `setpoint` and `measurement` (°) with `feedforward` V added, clamped;
    /// advances the state by one sample. The filtered derivatives are backward Euler
    /// (D_k = (T_f·D_{k−1} + K_d·(e_k − e_{k−1}))/(T_f + T_s)), which stays stable at any T_f.
    pub fn update(&mut self, setpoint: f64, measurement: f64, feedforward: f64) -> f64 {
        let g = self.gains;
        let e = setpoint - measurement;
        let tf = g.filter_time_s();
        if let Some((e_last, y_last)) = self.last {
            self.derivative = (tf * self.derivative + g.kd * (e - e_last)) / (tf + self.ts);
            self.velocity =
                (tf * self.velocity + g.velocity_gain * (measurement - y_last)) / (tf + self.ts);
        }
        self.last = Some((e, measurement));
        let unclamped = feedforward + g.kp * e + self.integral + self.derivative - self.velocity;
        let u = unclamped.clamp(self.limits.0, self.limits.1);
        // Integrate only while that does not drive the output further into a limit.
        let pushing_out =
            (unclamped > self.limits.1 && e > 0.0) || (unclamped < self.limits.0 && e < 0.0);
        if u != unclamped {
            self.saturated += 1;
        }
        if !pushing_out {
            self.integral += g.ki * self.ts * e;
        }
        u
    }

    /// Samples at which the output was at a limit.
    pub fn saturated_samples(&self) -> u64 {
        self.saturated
    }
}
