//! Input signals: the voltage u(t) applied to the MFCs and its rate. The exciter stroke of a
//! cell follows it linearly, x3(t) = (d33·L0/t_IDE)·u(t) (Eq. 4, 12), so a signal is
//! described in volts and each cell scales it by its own stroke per volt. A signal may be
//! shaped by a train of impulses (an input shaper, [`ImpulseTrain`]): u_s(t) = Σ aᵢ·u(t − tᵢ).

use std::f64::consts::TAU;

use crate::model::{ExcitationParams, Waveform};

mod impulses;

/// How early a delayed impulse of a shaper takes effect, s: far below any time step (≥ 10 µs),
/// far above the rounding of a run's accumulated time (≈ 1e-13 s after 10⁵ steps).
pub const GRID_TIME_GUARD_S: f64 = 1e-9;

pub use impulses::{GridSplit, Impulse, ImpulseTrain};

/// A voltage signal of one of the [`Waveform`] shapes, ready to evaluate.
#[derive(Clone, Debug, PartialEq)]
pub struct Excitation {
    /// Signal shape.
    pub waveform: Waveform,
    /// Amplitude U, V (pulsating: 0…U; sine: −U…U; step: U).
    pub voltage_amplitude_v: f64,
    /// Excitation frequency (chirp: start frequency), Hz.
    pub frequency_hz: f64,
    /// Number of cycles N of the burst (ignored by the step).
    pub cycles: u32,
    /// End frequency of a chirp, Hz.
    pub chirp_end_frequency_hz: f64,
    /// Voltage before t = 0, V: where a step starts (a move between two voltages); 0 for the
    /// other shapes.
    pub step_from_v: f64,
    /// The impulses the signal is shaped by (None: unshaped).
    pub shaped_by: Option<ImpulseTrain>,
}

impl Excitation {
    /// The signal a (validated) preset's `[excitation]` table describes.
    pub fn from_params(p: &ExcitationParams) -> Self {
        Self {
            waveform: p.waveform,
            voltage_amplitude_v: p.voltage_amplitude_v,
            frequency_hz: p.frequency_hz,
            cycles: p.cycles.clamp(0, i64::from(u32::MAX)) as u32,
            chirp_end_frequency_hz: p.chirp_end_frequency_hz.unwrap_or(p.frequency_hz),
            step_from_v: match p.waveform {
                Waveform::Step => p.step_from_v.unwrap_or(0.0),
                _ => 0.0,
            },
            shaped_by: None,
        }
    }

    /// The paper's pulsating input 0…U for `cycles` cycles at `frequency_hz`.
    pub fn pulsating(voltage_amplitude_v: f64, frequency_hz: f64, cycles: u32) -> Self {
        Self {
            waveform: Waveform::Pulsating,
            voltage_amplitude_v,
            frequency_hz,
            cycles,
            chirp_end_frequency_hz: frequency_hz,
            step_from_v: 0.0,
            shaped_by: None,
        }
    }

    /// A step from `from_v` to `to_v` at t = 0, unshaped, V.
    pub fn step(from_v: f64, to_v: f64) -> Self {
        Self {
            waveform: Waveform::Step,
            voltage_amplitude_v: to_v,
            frequency_hz: 1.0,
            cycles: 0,
            chirp_end_frequency_hz: 1.0,
            step_from_v: from_v,
            shaped_by: None,
        }
    }

    /// The same signal shaped by `train` (None: unshaped).
    pub fn shaped(self, train: Option<ImpulseTrain>) -> Self {
        Self {
            shaped_by: train,
            ..self
        }
    }

    /// The voltage held before the signal starts, V (the state at t = 0 rests there).
    pub fn start_voltage_v(&self) -> f64 {
        self.step_from_v
    }

    /// The voltage the signal ends at and holds, V (a step's target; 0 after a burst).
    pub fn final_voltage_v(&self) -> f64 {
        match self.waveform {
            Waveform::Step => self.voltage_amplitude_v,
            _ => 0.0,
        }
    }

    /// Time at which the command has come to its final value and stays there, s: the end of
    /// the burst, or of a step's shaped staircase (0 for an unshaped step).
    pub fn command_end_s(&self) -> f64 {
        let delay = self
            .shaped_by
            .as_ref()
            .map_or(0.0, ImpulseTrain::duration_s);
        self.unshaped_end_s().unwrap_or(0.0) + delay
    }

    /// Time at which the input ends and stays zero, s (`None` for a held step).
    pub fn end_time_s(&self) -> Option<f64> {
        let delay = self
            .shaped_by
            .as_ref()
            .map_or(0.0, ImpulseTrain::duration_s);
        self.unshaped_end_s().map(|end| end + delay)
    }

    fn unshaped_end_s(&self) -> Option<f64> {
        match self.waveform {
            Waveform::Step => None,
            Waveform::Pulsating | Waveform::Sine => {
                Some(f64::from(self.cycles) / self.frequency_hz)
            }
            Waveform::Chirp => Some(self.chirp_duration_s()),
        }
    }

    /// Duration of a chirp whose phase completes exactly N cycles, s (so it ends at zero volts).
    fn chirp_duration_s(&self) -> f64 {
        let ratio = self.chirp_end_frequency_hz / self.frequency_hz;
        f64::from(self.cycles) * log_ratio_factor(ratio) / self.frequency_hz
    }

    /// The highest frequency the signal has, Hz: its frequency, a chirp's larger end, 0 for
    /// the step.
    pub fn highest_frequency_hz(&self) -> f64 {
        match self.waveform {
            Waveform::Step => 0.0,
            Waveform::Pulsating | Waveform::Sine => self.frequency_hz,
            Waveform::Chirp => self.frequency_hz.max(self.chirp_end_frequency_hz),
        }
    }

    /// Instantaneous frequency at `t_s`, Hz (0 outside the burst; the step has none).
    pub fn frequency_at_hz(&self, t_s: f64) -> f64 {
        if !self.is_on(t_s) {
            return 0.0;
        }
        match self.waveform {
            Waveform::Step => 0.0,
            Waveform::Pulsating | Waveform::Sine => self.frequency_hz,
            Waveform::Chirp => {
                let ratio = self.chirp_end_frequency_hz / self.frequency_hz;
                self.frequency_hz * ratio.powf(t_s / self.chirp_duration_s())
            }
        }
    }

    fn is_on(&self, t_s: f64) -> bool {
        t_s >= 0.0 && self.unshaped_end_s().is_none_or(|end| t_s <= end)
    }

    /// Phase θ(t) of the periodic part, rad, and its rate dθ/dt, rad/s.
    fn phase(&self, t_s: f64) -> (f64, f64) {
        let w0 = TAU * self.frequency_hz;
        match self.waveform {
            Waveform::Chirp => {
                let ratio = self.chirp_end_frequency_hz / self.frequency_hz;
                let ln_k = ratio.ln();
                let duration = self.chirp_duration_s();
                if ln_k.abs() < 1e-12 {
                    return (w0 * t_s, w0);
                }
                let grow = ratio.powf(t_s / duration);
                (w0 * duration / ln_k * (grow - 1.0), w0 * grow)
            }
            _ => (w0 * t_s, w0),
        }
    }

    /// Voltage u(t), V.
    pub fn voltage_v(&self, t_s: f64) -> f64 {
        self.voltage_and_rate(t_s).0
    }

    /// Voltage u(t), V, and its rate du/dt, V/s. The step's jump has no rate (its Dirac
    /// impulse through the dampers is left out, as in the step part of Eq. 16). A shaped
    /// signal is the sum of the unshaped one delayed by each impulse, times its amplitude.
    pub fn voltage_and_rate(&self, t_s: f64) -> (f64, f64) {
        match &self.shaped_by {
            None => self.unshaped_voltage_and_rate(t_s),
            Some(train) => train.impulses().iter().fold((0.0, 0.0), |(u, du), i| {
                // An impulse on a run's grid is seen from its grid point on, whatever the
                // rounding of the run's accumulated time (companions accumulate differently).
                let guard = if i.time_s > 0.0 {
                    GRID_TIME_GUARD_S
                } else {
                    0.0
                };
                let (ui, dui) = self.unshaped_voltage_and_rate(t_s - i.time_s + guard);
                (u + i.amplitude * ui, du + i.amplitude * dui)
            }),
        }
    }

    /// The signal without its shaper, V and V/s (the start voltage before t = 0).
    pub fn unshaped_voltage_and_rate(&self, t_s: f64) -> (f64, f64) {
        if t_s < 0.0 {
            return (self.step_from_v, 0.0);
        }
        if !self.is_on(t_s) {
            return (0.0, 0.0);
        }
        let u = self.voltage_amplitude_v;
        let (theta, theta_rate) = self.phase(t_s);
        match self.waveform {
            Waveform::Step => (u, 0.0),
            Waveform::Pulsating | Waveform::Chirp => (
                0.5 * u * (1.0 - theta.cos()),
                0.5 * u * theta_rate * theta.sin(),
            ),
            Waveform::Sine => (u * theta.sin(), u * theta_rate * theta.cos()),
        }
    }

    /// Current cycle (1-based) and the number of cycles, while the burst runs.
    pub fn cycle_of(&self, t_s: f64) -> Option<(u32, u32)> {
        if self.waveform == Waveform::Step || !self.is_on(t_s) {
            return None;
        }
        let k = (self.phase(t_s).0 / TAU).floor() as u32 + 1;
        Some((k.min(self.cycles), self.cycles))
    }

    /// Mean voltage over the burst (the step part of the decomposition, Eq. 16), V.
    pub fn mean_voltage_v(&self) -> f64 {
        match self.waveform {
            Waveform::Pulsating | Waveform::Chirp => 0.5 * self.voltage_amplitude_v,
            Waveform::Step => self.voltage_amplitude_v,
            Waveform::Sine => 0.0,
        }
    }
}

/// ln(k)/(k − 1), continuous at k = 1.
fn log_ratio_factor(k: f64) -> f64 {
    let ln_k = k.ln();
    if (k - 1.0).abs() < 1e-9 {
        1.0
    } else {
        ln_k / (k - 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pulsating_burst_ends_at_zero_with_zero_rate() {
        let e = Excitation::pulsating(750.0, 2.0, 5);
        assert_eq!(e.end_time_s(), Some(2.5));
        let (u, du) = e.voltage_and_rate(2.5);
        assert!(u.abs() < 1e-9 && du.abs() < 1e-6, "u={u} du={du}");
        assert!((e.voltage_v(0.25) - 750.0).abs() < 1e-9);
        assert_eq!(e.voltage_v(3.0), 0.0);
        assert_eq!(e.cycle_of(0.6), Some((2, 5)));
    }

    #[test]
    fn rate_is_the_derivative_of_the_voltage() {
        for waveform in [Waveform::Pulsating, Waveform::Sine, Waveform::Chirp] {
            let e = Excitation {
                waveform,
                voltage_amplitude_v: 400.0,
                frequency_hz: 1.0,
                cycles: 4,
                chirp_end_frequency_hz: 5.0,
                step_from_v: 0.0,
                shaped_by: None,
            };
            let h = 1e-6;
            for t in [0.1, 0.37, 1.2, 1.9] {
                let numeric = (e.voltage_v(t + h) - e.voltage_v(t - h)) / (2.0 * h);
                let (_, rate) = e.voltage_and_rate(t);
                assert!(
                    (numeric - rate).abs() < 1e-3 * rate.abs().max(1.0),
                    "{waveform} t={t}"
                );
            }
        }
    }

    #[test]
    fn chirp_sweeps_from_start_to_end_frequency_and_ends_at_zero() {
        let e = Excitation {
            waveform: Waveform::Chirp,
            voltage_amplitude_v: 750.0,
            frequency_hz: 0.5,
            cycles: 20,
            chirp_end_frequency_hz: 8.0,
            step_from_v: 0.0,
            shaped_by: None,
        };
        let end = e.end_time_s().unwrap_or(f64::NAN);
        assert!((e.frequency_at_hz(0.0) - 0.5).abs() < 1e-12);
        assert!((e.frequency_at_hz(end) - 8.0).abs() < 1e-9);
        assert!(e.voltage_v(end).abs() < 1e-6);
    }
}
