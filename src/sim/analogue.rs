//! The 1-DOF analogue of the flap (f0, ζ and static gain of Eq. 13–15) derived from the
//! mechanism's flap mode — at the start (0 V, the horizontal flap of the default) and at the
//! operating point of a run (the mean voltage of its excitation held) — never stored.
//!
//! The flap mode softens as the flap opens, so a regime statement must say which mode it is
//! measured against. The analytic overlay uses the operating point: during a burst the flap
//! oscillates around the opening that the mean voltage holds, and the stiffness it feels there
//! is the linearisation about that opening.

use serde::Serialize;

use super::error::SimError;
use super::modes::ModalAnalysis;
use super::statics;
use crate::analytic::{Oscillator, Regime};
use crate::excitation::Excitation;
use crate::i18n::{num, signed_num, tr, tr_args};
use crate::model::{Derived, Preset};

/// The flap mode at one operating point.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct OperatingPoint {
    /// Voltage held on both MFCs, V.
    pub held_voltage_v: f64,
    /// Static flap angle there, °.
    pub equilibrium_flap_deg: f64,
    /// Undamped natural frequency of the flap mode, Hz.
    pub natural_frequency_hz: f64,
    /// Damped frequency of the flap mode, Hz.
    pub damped_frequency_hz: f64,
    /// Damping ratio of the flap mode.
    pub damping_ratio: f64,
    /// Tangent gain dφ/dU of the linear model there, °/V.
    pub tangent_gain_deg_per_v: f64,
}

impl OperatingPoint {
    /// The flap mode of `preset` with `held_voltage_v` held (condensed linearisation).
    pub fn at(preset: &Preset, held_voltage_v: f64) -> Result<Self, SimError> {
        let modal = ModalAnalysis::at_voltage(preset, held_voltage_v)?;
        let m = modal.flap_mode();
        Ok(Self {
            held_voltage_v,
            equilibrium_flap_deg: modal.equilibrium_flap_angle_rad().to_degrees(),
            natural_frequency_hz: m.natural_frequency_hz,
            damped_frequency_hz: m.damped_frequency_hz,
            damping_ratio: m.damping_ratio,
            tangent_gain_deg_per_v: modal.linear.static_gain_rad_per_v().to_degrees(),
        })
    }
}

/// Which f0/ζ the overlay uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum AnalogueSource {
    /// The flap mode at the run's operating point (the default).
    OperatingPoint,
    /// The preset's explicit `[analytic]` override.
    PresetOverride,
}

/// The flap's 1-DOF analogue for one preset and its excitation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct FlapAnalogue {
    /// The flap mode at the start (0 V held; a move's first voltage).
    pub start: OperatingPoint,
    /// The flap mode at the run's operating point (the excitation's mean voltage held).
    pub operating: OperatingPoint,
    /// Static gain from the start to the operating point, ° per m of exciter stroke x3
    /// (the secant, so the overlay's mean opening is the static one).
    pub gain_deg_per_m: f64,
    /// Where the overlay's f0 and ζ come from.
    pub source: AnalogueSource,
    /// The overlay's undamped f0, Hz.
    pub natural_frequency_hz: f64,
    /// The overlay's ζ.
    pub damping_ratio: f64,
    /// Share of the damping in the forcing path (`[analytic] forcing_damping_share`).
    pub forcing_damping_share: f64,
}

impl FlapAnalogue {
    /// The analogue of a validated preset and its `[excitation]`.
    pub fn of(preset: &Preset) -> Result<Self, SimError> {
        let excitation = Excitation::from_params(&preset.excitation);
        Self::for_excitation(preset, &excitation)
    }

    /// The analogue of `preset` driven by `excitation`.
    pub fn for_excitation(preset: &Preset, excitation: &Excitation) -> Result<Self, SimError> {
        // A move starts at rest at its first voltage; everything else at 0 V.
        let start_v = excitation.start_voltage_v();
        let start = OperatingPoint::at(preset, start_v)?;
        let mean_v = excitation.mean_voltage_v();
        let operating = if (mean_v - start_v).abs() < 1e-9 {
            start
        } else {
            OperatingPoint::at(preset, mean_v)?
        };
        let g = Derived::new(preset)
            .first_active()
            .map_or(0.0, |e| e.stroke_per_volt_m_per_v);
        let gain_deg_per_m = if (mean_v - start_v).abs() > 1e-9 && g > 0.0 {
            (operating.equilibrium_flap_deg - start.equilibrium_flap_deg) / (g * (mean_v - start_v))
        } else if g > 0.0 {
            start.tangent_gain_deg_per_v / g
        } else {
            0.0
        };
        let (source, f0, zeta) = match preset.analytic.explicit_override() {
            Some((f, z)) => (AnalogueSource::PresetOverride, f, z),
            None => (
                AnalogueSource::OperatingPoint,
                operating.natural_frequency_hz,
                operating.damping_ratio,
            ),
        };
        Ok(Self {
            start,
            operating,
            gain_deg_per_m,
            source,
            natural_frequency_hz: f0,
            damping_ratio: zeta,
            forcing_damping_share: preset.analytic.forcing_damping_share,
        })
    }

    /// The oscillator the analytic overlay, decomposition and sweep curve use.
    pub fn oscillator(&self) -> Oscillator {
        Oscillator::new(
            self.natural_frequency_hz,
            self.damping_ratio,
            self.forcing_damping_share,
        )
    }

    /// The oscillator of the start (0 V) flap mode.
    pub fn start_oscillator(&self) -> Oscillator {
        Oscillator::new(
            self.start.natural_frequency_hz,
            self.start.damping_ratio,
            self.forcing_damping_share,
        )
    }

    /// The regime of `frequency_hz` against the mode the overlay uses.
    pub fn regime(&self, frequency_hz: f64) -> Regime {
        Regime::of_ratio(frequency_hz / self.natural_frequency_hz)
    }

    /// Where the overlay's f0 comes from, in words (the current language).
    pub fn source_text(&self) -> String {
        match self.source {
            AnalogueSource::OperatingPoint => tr_args(
                "source-operating",
                &[
                    ("voltage", num(self.operating.held_voltage_v, 0)),
                    ("angle", num(self.operating.equilibrium_flap_deg, 1)),
                ],
            ),
            AnalogueSource::PresetOverride => tr("source-preset"),
        }
    }

    /// What applies to `excitation`, as a sentence: the regime of its frequency
    /// ([`FlapAnalogue::regime_sentence`]); for a step, which has no frequency, the static
    /// gain and the free oscillation at the operating point; for a chirp, the range of
    /// frequency ratios it sweeps.
    pub fn input_sentence(&self, excitation: &Excitation) -> String {
        use crate::model::Waveform;
        match excitation.waveform {
            Waveform::Step => {
                let v = excitation.voltage_amplitude_v;
                let v0 = excitation.start_voltage_v();
                let rise = self.operating.equilibrium_flap_deg - self.start.equilibrium_flap_deg;
                let gain = if (v - v0).abs() > 0.0 {
                    rise / (v - v0)
                } else {
                    f64::NAN
                };
                tr_args(
                    if v0 == 0.0 {
                        "input-step"
                    } else {
                        "input-move"
                    },
                    &[
                        ("from", format!("{v0}")),
                        ("voltage", format!("{v}")),
                        ("rise", signed_num(rise, 2)),
                        ("angle", num(self.operating.equilibrium_flap_deg, 2)),
                        ("gain", num(gain, 5)),
                        ("frequency", num(self.operating.natural_frequency_hz, 3)),
                        ("zeta", num(self.operating.damping_ratio, 3)),
                    ],
                )
            }
            Waveform::Chirp => {
                let (f0, f1) = (excitation.frequency_hz, excitation.chirp_end_frequency_hz);
                tr_args(
                    "input-chirp",
                    &[
                        ("from", num(f0, 3)),
                        ("to", num(f1, 3)),
                        ("ratio-from", num(f0 / self.natural_frequency_hz, 2)),
                        ("ratio-to", num(f1 / self.natural_frequency_hz, 2)),
                        ("frequency", num(self.natural_frequency_hz, 3)),
                        ("first", self.regime(f0).describe()),
                        ("last", self.regime(f1).describe()),
                    ],
                )
            }
            _ => self.regime_sentence(excitation.frequency_hz),
        }
    }

    /// One short line of what drives the flap, for a live context line, e.g. "driven at 3.51 ×
    /// the flap mode at the operating point (0.571 Hz): over-critical"; for a step its static
    /// rise and free oscillation, for a chirp its range of ratios (the current language).
    pub fn context_line(&self, excitation: &Excitation) -> String {
        use crate::model::Waveform;
        let f0 = self.natural_frequency_hz;
        let mode = match self.source {
            AnalogueSource::OperatingPoint => {
                tr_args("context-mode-operating", &[("frequency", num(f0, 3))])
            }
            AnalogueSource::PresetOverride => {
                tr_args("context-mode-preset", &[("frequency", num(f0, 3))])
            }
        };
        match excitation.waveform {
            Waveform::Step => tr_args(
                if excitation.start_voltage_v() == 0.0 {
                    "context-step"
                } else {
                    "context-move"
                },
                &[
                    ("from", format!("{}", excitation.start_voltage_v())),
                    ("voltage", format!("{}", excitation.voltage_amplitude_v)),
                    ("angle", num(self.operating.equilibrium_flap_deg, 2)),
                    ("frequency", num(self.operating.natural_frequency_hz, 3)),
                ],
            ),
            Waveform::Chirp => {
                let (a, b) = (excitation.frequency_hz, excitation.chirp_end_frequency_hz);
                tr_args(
                    "context-chirp",
                    &[
                        ("from", num(a / f0, 2)),
                        ("to", num(b / f0, 2)),
                        ("mode", mode),
                        ("first", self.regime(a).short_name()),
                        ("last", self.regime(b).short_name()),
                    ],
                )
            }
            _ => {
                let f = excitation.frequency_hz;
                tr_args(
                    "context-driven",
                    &[
                        ("ratio", num(f / f0, 2)),
                        ("mode", mode),
                        ("regime", self.regime(f).short_name()),
                    ],
                )
            }
        }
    }

    /// The regime as a sentence naming both modes, e.g. for `frequency_hz` = 1:
    /// "1.00 Hz is 1.32 × the start mode (0.759 Hz at 0.0°) and 1.61 × the operating-point mode
    /// (0.620 Hz at 10.0°, 375 V held): over-critical …" (the current language).
    pub fn regime_sentence(&self, frequency_hz: f64) -> String {
        let r_start = frequency_hz / self.start.natural_frequency_hz;
        let r_op = frequency_hz / self.natural_frequency_hz;
        let against = match self.source {
            AnalogueSource::OperatingPoint => tr_args(
                "regime-against-operating",
                &[
                    ("frequency", num(self.natural_frequency_hz, 3)),
                    ("angle", num(self.operating.equilibrium_flap_deg, 1)),
                    ("voltage", num(self.operating.held_voltage_v, 0)),
                ],
            ),
            AnalogueSource::PresetOverride => tr_args(
                "regime-against-preset",
                &[("frequency", num(self.natural_frequency_hz, 3))],
            ),
        };
        tr_args(
            "regime-sentence",
            &[
                ("frequency", num(frequency_hz, 3)),
                ("ratio-start", num(r_start, 2)),
                ("start", num(self.start.natural_frequency_hz, 3)),
                ("start-angle", num(self.start.equilibrium_flap_deg, 1)),
                ("ratio", num(r_op, 2)),
                ("against", against),
                ("regime", Regime::of_ratio(r_op).describe()),
            ],
        )
    }
}

/// The static flap angle of `preset` at a held voltage, ° (condensed statics).
pub fn static_flap_deg(preset: &Preset, voltage_v: f64) -> Result<f64, SimError> {
    Ok(statics::static_flap_angle_rad(preset, voltage_v)?.to_degrees())
}
