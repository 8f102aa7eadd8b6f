//! The exact solution of the 1-DOF active-layer model (Eq. 7–21), in the corrected form of
//! MODEL.md §5. The paper's printed Eq. 11, 17/18, 20 and 21 contain misprints (a sign of the
//! damper term, the response phase, a step "response" that never leaves zero, a harmonic at the
//! wrong frequency); nothing here uses the printed forms.
//!
//! The equation, with x3(t) the exciter stroke and σ the share of the damping in the forcing
//! path (σ = 1 is Eq. 13, where the damper sits between exciter and mass):
//!
//! ẍ4 + 2ζω0·ẋ4 + ω0²·x4 = ω0²·x3 + 2σζω0·ẋ3,   x4(0) = ẋ4(0) = 0.
//!
//! For the pulsating input x3 = A/2·(1 − cos ω_e t) the response is a step part (mean A/2),
//! a steady harmonic −A/2·Re{H e^{iω_e t}} and the transient that satisfies the initial state;
//! after the last cycle the oscillator decays freely from its exact state.

use num_complex::Complex64;

use crate::excitation::Excitation;
use crate::model::Waveform;

/// A damped 1-DOF oscillator driven through its spring (and a share of its damper).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Oscillator {
    /// Undamped natural angular frequency ω0 = √(k/m), rad/s (Eq. 14).
    pub omega0_rad_s: f64,
    /// Damping ratio ζ = d/(2√(k·m)) (Eq. 15).
    pub damping_ratio: f64,
    /// Share σ of the damping acting in the forcing path, 0…1.
    pub forcing_damping_share: f64,
}

/// Which side of the flap mode an excitation lies on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Regime {
    /// r = ω_e/ω0 < 1: the response follows the input, in phase, amplified.
    UnderCritical,
    /// 1 ≤ r < √2: over-critical but the harmonic is still amplified, lagging.
    OverCriticalAmplified,
    /// r ≥ √2: over-critical, harmonic smaller than the input's, lagging by up to 180°.
    OverCriticalAttenuated,
}

impl Regime {
    /// The regime of frequency ratio `r` = ω_e/ω0.
    pub fn of_ratio(r: f64) -> Self {
        if r < 1.0 {
            Self::UnderCritical
        } else if r < std::f64::consts::SQRT_2 {
            Self::OverCriticalAmplified
        } else {
            Self::OverCriticalAttenuated
        }
    }

    /// Its short name in the current language: "under-critical", "over-critical, still
    /// amplified", "over-critical".
    pub fn short_name(self) -> String {
        crate::i18n::tr(match self {
            Self::UnderCritical => "regime-under",
            Self::OverCriticalAmplified => "regime-over-amplified",
            Self::OverCriticalAttenuated => "regime-over",
        })
    }

    /// A sentence a student can read, in the current language.
    pub fn describe(self) -> String {
        crate::i18n::tr(match self {
            Self::UnderCritical => "regime-under-describe",
            Self::OverCriticalAmplified => "regime-over-amplified-describe",
            Self::OverCriticalAttenuated => "regime-over-describe",
        })
    }
}

/// State of the oscillator: displacement (unit of the stroke) and its rate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    /// x4.
    pub x: f64,
    /// ẋ4.
    pub v: f64,
}

/// The exact response to a burst split into the parts of the paper's decomposition (Eq. 16–17).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Decomposition {
    /// Response to the constant part of the input, from rest (the "step part").
    pub step: f64,
    /// Steady forced harmonic at the excitation frequency.
    pub harmonic: f64,
    /// Free oscillation: the transient that makes the sum start from rest, and after the
    /// burst the whole free decay.
    pub free: f64,
}

impl Decomposition {
    /// The total response x4.
    pub fn total(&self) -> f64 {
        self.step + self.harmonic + self.free
    }
}

/// Input x3(t) = c + Re{X·e^{iωt}} for 0 ≤ t ≤ t_end, then 0 (with zero rate at t_end for the
/// shapes that have a closed form).
#[derive(Clone, Copy, Debug)]
struct HarmonicInput {
    constant: f64,
    phasor: Complex64,
    omega: f64,
    end: Option<f64>,
}

impl Oscillator {
    /// An oscillator of natural frequency `natural_frequency_hz` (undamped f0, Hz), damping
    /// ratio ζ and forcing-path damping share σ (0…1).
    pub fn new(natural_frequency_hz: f64, damping_ratio: f64, forcing_damping_share: f64) -> Self {
        Self {
            omega0_rad_s: std::f64::consts::TAU * natural_frequency_hz,
            damping_ratio,
            forcing_damping_share,
        }
    }

    /// Natural frequency f0, Hz.
    pub fn natural_frequency_hz(&self) -> f64 {
        self.omega0_rad_s / std::f64::consts::TAU
    }

    /// Damped natural frequency f_d = f0·√(1 − ζ²), Hz (0 if not under-damped).
    pub fn damped_frequency_hz(&self) -> f64 {
        self.natural_frequency_hz() * (1.0 - self.damping_ratio.powi(2)).max(0.0).sqrt()
    }

    /// Frequency response H(ω) = x4/x3 for a harmonic input at ω, rad/s.
    pub fn frequency_response(&self, omega: f64) -> Complex64 {
        let w0 = self.omega0_rad_s;
        let z = self.damping_ratio;
        let num = Complex64::new(w0 * w0, 2.0 * self.forcing_damping_share * z * w0 * omega);
        let den = Complex64::new(w0 * w0 - omega * omega, 2.0 * z * w0 * omega);
        num / den
    }

    /// Steady amplitude ratio |H| and phase lag (rad, positive = response behind the input)
    /// at excitation frequency `frequency_hz`.
    pub fn transmissibility(&self, frequency_hz: f64) -> (f64, f64) {
        let h = self.frequency_response(std::f64::consts::TAU * frequency_hz);
        (h.norm(), -h.arg())
    }

    /// The regime of an excitation frequency.
    pub fn regime(&self, frequency_hz: f64) -> Regime {
        Regime::of_ratio(std::f64::consts::TAU * frequency_hz / self.omega0_rad_s)
    }

    /// Free response (x3 ≡ 0) after `t` seconds from `start`: exact for under-, critically
    /// and over-damped oscillators, without loss of precision near ζ = 1.
    pub fn free_response(&self, start: State, t: f64) -> State {
        let w0 = self.omega0_rad_s;
        let alpha = self.damping_ratio * w0;
        // λ = ω_d² (negative when over-damped); C' = −λ·S, S' = C.
        let lambda = w0 * w0 - alpha * alpha;
        let (ec, es) = decaying_basis(alpha, lambda, t);
        State {
            x: start.x * ec + (start.v + alpha * start.x) * es,
            v: start.v * ec - (alpha * start.v + w0 * w0 * start.x) * es,
        }
    }

    /// Exact response to `input` scaled by `stroke_per_volt` (x3 = g·u), at time `t` s.
    /// `None` for a chirp, which has no closed form.
    /// A shaped input is the sum of the unshaped one's responses, each delayed by an impulse
    /// and scaled by its amplitude (the oscillator is linear).
    pub fn response(&self, input: &Excitation, stroke_per_volt: f64, t: f64) -> Option<State> {
        if let Some(train) = &input.shaped_by {
            let base = input.clone().shaped(None);
            let mut sum = State { x: 0.0, v: 0.0 };
            for i in train.impulses() {
                let r = self.response(&base, stroke_per_volt, t - i.time_s)?;
                sum.x += i.amplitude * r.x;
                sum.v += i.amplitude * r.v;
            }
            return Some(sum);
        }
        let h = self.harmonic_input(input, stroke_per_volt)?;
        Some(self.harmonic_response(&h, t))
    }

    /// The response split into step part, steady harmonic and free oscillation.
    pub fn decomposition(
        &self,
        input: &Excitation,
        stroke_per_volt: f64,
        t: f64,
    ) -> Option<Decomposition> {
        if let Some(train) = &input.shaped_by {
            let base = input.clone().shaped(None);
            let mut sum = Decomposition {
                step: 0.0,
                harmonic: 0.0,
                free: 0.0,
            };
            for i in train.impulses() {
                let d = self.decomposition(&base, stroke_per_volt, t - i.time_s)?;
                sum.step += i.amplitude * d.step;
                sum.harmonic += i.amplitude * d.harmonic;
                sum.free += i.amplitude * d.free;
            }
            return Some(sum);
        }
        let h = self.harmonic_input(input, stroke_per_volt)?;
        if t < 0.0 {
            return Some(Decomposition {
                step: 0.0,
                harmonic: 0.0,
                free: 0.0,
            });
        }
        if let Some(end) = h.end.filter(|&end| t > end) {
            let at_end = self.harmonic_response(&h, end);
            let free = self.free_response(at_end, t - end).x;
            return Some(Decomposition {
                step: 0.0,
                harmonic: 0.0,
                free,
            });
        }
        let p0 = self.steady(&h, 0.0);
        let step = h.constant
            + self
                .free_response(
                    State {
                        x: -h.constant,
                        v: 0.0,
                    },
                    t,
                )
                .x;
        let harmonic = self.steady(&h, t).x - h.constant;
        let transient = self.free_response(
            State {
                x: h.constant - p0.x,
                v: -p0.v,
            },
            t,
        );
        Some(Decomposition {
            step,
            harmonic,
            free: transient.x,
        })
    }

    fn harmonic_input(&self, input: &Excitation, g: f64) -> Option<HarmonicInput> {
        // Relative to the rest the input starts from (a move's first voltage).
        let a = g * (input.voltage_amplitude_v - input.start_voltage_v());
        let omega = std::f64::consts::TAU * input.frequency_hz;
        let end = input.end_time_s();
        let (constant, phasor) = match input.waveform {
            Waveform::Pulsating => (0.5 * a, Complex64::new(-0.5 * a, 0.0)),
            Waveform::Sine => (0.0, Complex64::new(0.0, -a)),
            Waveform::Step => (a, Complex64::new(0.0, 0.0)),
            Waveform::Chirp => return None,
        };
        Some(HarmonicInput {
            constant,
            phasor,
            omega,
            end,
        })
    }

    /// Steady (particular) solution c + Re{H·X·e^{iωt}} and its rate.
    fn steady(&self, h: &HarmonicInput, t: f64) -> State {
        let y =
            self.frequency_response(h.omega) * h.phasor * Complex64::from_polar(1.0, h.omega * t);
        State {
            x: h.constant + y.re,
            v: (Complex64::new(0.0, h.omega) * y).re,
        }
    }

    fn harmonic_response(&self, h: &HarmonicInput, t: f64) -> State {
        if t <= 0.0 {
            return State { x: 0.0, v: 0.0 };
        }
        let during = |t: f64| {
            let p = self.steady(h, t);
            let p0 = self.steady(h, 0.0);
            let hom = self.free_response(State { x: -p0.x, v: -p0.v }, t);
            State {
                x: p.x + hom.x,
                v: p.v + hom.v,
            }
        };
        match h.end {
            Some(end) if t > end => self.free_response(during(end), t - end),
            _ => during(t),
        }
    }
}

/// (e^{−αt}·C(t), e^{−αt}·S(t)) with C = cos(√λ t), S = sin(√λ t)/√λ for λ > 0, their
/// hyperbolic forms for λ < 0 and the limit C = 1, S = t at λ = 0. Computed without
/// overflow for strongly over-damped oscillators and long times.
fn decaying_basis(alpha: f64, lambda: f64, t: f64) -> (f64, f64) {
    let arg2 = lambda * t * t;
    if arg2.abs() < 1e-6 {
        // Series to O(arg²): relative error < 1e-13.
        let decay = (-alpha * t).exp();
        let c = 1.0 - arg2 / 2.0 + arg2 * arg2 / 24.0;
        let s = t * (1.0 - arg2 / 6.0 + arg2 * arg2 / 120.0);
        return (decay * c, decay * s);
    }
    if lambda > 0.0 {
        let wd = lambda.sqrt();
        let decay = (-alpha * t).exp();
        (decay * (wd * t).cos(), decay * (wd * t).sin() / wd)
    } else {
        let s = (-lambda).sqrt();
        let slow = ((s - alpha) * t).exp();
        let fast = (-(s + alpha) * t).exp();
        (0.5 * (slow + fast), 0.5 * (slow - fast) / s)
    }
}
