//! Six guided lessons: five on under- and over-critical excitation, a sixth on stopping the
//! wobble with a shaped command. Each sets up a run of the current mechanism and explains it in a few sentences that quote that run's own numbers —
//! identified from the recorded flap angle and from the linearised mechanism at the run's
//! operating point, never canned. Pure functions of (preset, run): the window and the command
//! line show them, nothing here draws or prints.

pub mod guide;
pub mod predict;

use crate::analysis::identify::identify_free_decay;
use crate::analysis::{ResponseSummary, summarize};
use crate::excitation::Excitation;
use crate::i18n::{num, tr, tr_args};
use crate::model::{Preset, Waveform};
use crate::sim::{FlapAnalogue, SimError};

/// Number of lessons.
pub const LESSON_COUNT: usize = crate::model::scene::LESSON_STEPS;

/// The plot a lesson is about (the window highlights it).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Focus {
    /// The flap angle over time.
    FlapAngle,
    /// The flap angle with the analytic step + harmonic + free decomposition.
    Decomposition,
}

/// Lesson `n`'s title (1-based), in the current language.
pub fn title(n: usize) -> String {
    tr(&format!("lesson-title-{}", n.clamp(1, LESSON_COUNT)))
}

/// The plot lesson `n` is about.
pub fn focus(n: usize) -> Focus {
    if n == 4 {
        Focus::Decomposition
    } else {
        Focus::FlapAngle
    }
}

/// Voltage of the lessons' bursts, V (the paper's experiments).
pub const BURST_VOLTAGE_V: f64 = 750.0;
/// Voltage of lesson 1's step, V: small, so the free oscillation is the linear one.
pub const STEP_VOLTAGE_V: f64 = 100.0;

/// `base` with lesson `n`'s excitation (the mechanism kept). Lesson 2 runs at a fifth and
/// lesson 3 at the flap mode of the mechanism at its operating point under the 750 V burst.
pub fn setup(n: usize, base: &Preset) -> Result<Preset, SimError> {
    let mut p = base.clone();
    let e = &mut p.excitation;
    e.chirp_end_frequency_hz = None;
    e.voltage_amplitude_v = BURST_VOLTAGE_V;
    e.waveform = Waveform::Pulsating;
    match n {
        1 => {
            e.waveform = Waveform::Step;
            e.voltage_amplitude_v = STEP_VOLTAGE_V;
            e.cycles = 1;
        }
        2 | 3 => {
            // The operating point depends on the burst's mean voltage only, not on its frequency.
            let f0 = FlapAnalogue::of(&p)?.natural_frequency_hz;
            let e = &mut p.excitation;
            if n == 2 {
                e.frequency_hz = round_to(0.2 * f0, 2);
                e.cycles = 3;
            } else {
                e.frequency_hz = round_to(f0, 3);
                e.cycles = 10;
            }
        }
        4 => {
            e.frequency_hz = 2.0;
            e.cycles = 10;
        }
        6 => {
            // Lesson 1's step, sent as two half-steps half a swing apart (ZV for the flap
            // mode at the step's end).
            e.waveform = Waveform::Step;
            e.voltage_amplitude_v = STEP_VOLTAGE_V;
            e.cycles = 1;
            p.shaper.kind = crate::model::ShaperKind::Zv;
            p.shaper.mode_hz.clear();
            p.shaper.zeta.clear();
        }
        _ => {
            e.frequency_hz = 10.0;
            e.cycles = 10;
        }
    }
    Ok(p)
}

/// `v` rounded to `decimals` decimals (dividing, so 0.571 stays 0.571 and not 0.5710000000000001).
fn round_to(v: f64, decimals: i32) -> f64 {
    let scale = 10f64.powi(decimals);
    ((v * scale).round() / scale).max(1.0 / scale)
}

/// What a shaped step left: the flap's largest distance from where it ends, after the last
/// impulse, against the whole rise (what a single step leaves right after it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShapedResidual {
    /// Largest |φ − φ_end| after the shaped command ends, °.
    pub swing_after_deg: f64,
    /// The rise from the start to the end, °.
    pub rise_deg: f64,
    /// `swing_after_deg / |rise_deg|`: 1 for an unshaped step.
    pub ratio: f64,
    /// The impulses' amplitudes and times, s.
    pub impulses: [(f64, f64); 2],
    /// The mode the shaper was designed for: f_n Hz, ζ.
    pub mode: (f64, f64),
}

/// What a run of lesson `n` showed: the summary of its flap angle (°) and the analogue of its
/// preset; for a step, the free oscillation identified from the whole record; for a shaped
/// step, what the shaper left.
#[derive(Clone, Debug)]
pub struct LessonRun {
    /// The summary of the recorded flap angle, °.
    pub summary: ResponseSummary,
    /// The flap mode at the start and at the operating point.
    pub analogue: FlapAnalogue,
    /// A shaped step's residual (None for the others).
    pub shaped: Option<ShapedResidual>,
}

/// The residual of a shaped step `flap_deg(t_s)` of `preset` (None without a shaper).
fn shaped_residual(preset: &Preset, t_s: &[f64], flap_deg: &[f64]) -> Option<ShapedResidual> {
    if preset.excitation.waveform != Waveform::Step {
        return None;
    }
    let command = crate::run::shaping::shaped_command(preset).ok()??;
    let imp = command.train.impulses();
    let end_s = command.train.duration_s();
    let (first, last) = (*flap_deg.first()?, *flap_deg.last()?);
    let swing = t_s
        .iter()
        .zip(flap_deg)
        .filter(|(t, _)| **t >= end_s)
        .map(|(_, y)| (y - last).abs())
        .fold(0.0, f64::max);
    let rise = last - first;
    let pair = |i: usize| imp.get(i).map_or((0.0, 0.0), |x| (x.amplitude, x.time_s));
    Some(ShapedResidual {
        swing_after_deg: swing,
        rise_deg: rise,
        ratio: swing / rise.abs().max(1e-12),
        impulses: [pair(0), pair(1)],
        mode: (
            command.modes[0].natural_frequency_hz,
            command.modes[0].damping_ratio,
        ),
    })
}

impl LessonRun {
    /// Analyses a recorded flap angle `flap_deg(t_s)` of a run of `preset`.
    pub fn analyse(preset: &Preset, t_s: &[f64], flap_deg: &[f64]) -> Result<Self, SimError> {
        let analogue = FlapAnalogue::of(preset)?;
        let excitation = Excitation::from_params(&preset.excitation);
        let mut summary = summarize(t_s, flap_deg, &excitation, &analogue.oscillator());
        if preset.excitation.waveform == Waveform::Step && summary.free_oscillation.is_none() {
            summary.free_oscillation = identify_free_decay(t_s, flap_deg).ok();
        }
        let shaped = shaped_residual(preset, t_s, flap_deg);
        Ok(Self {
            summary,
            analogue,
            shaped,
        })
    }
}

/// The sentence that says where `frequency_hz` lies against both flap modes, as a student
/// reads it: "now r = 0.60 against the operating-point mode: under-critical".
pub fn ratio_sentence(analogue: &FlapAnalogue, frequency_hz: f64) -> String {
    let r_op = frequency_hz / analogue.natural_frequency_hz;
    let r_start = frequency_hz / analogue.start.natural_frequency_hz;
    let regime = tr(if r_op < 1.0 {
        "ratio-regime-under"
    } else if r_op < std::f64::consts::SQRT_2 {
        "ratio-regime-over-amplified"
    } else {
        "ratio-regime-over"
    });
    tr_args(
        "ratio-sentence",
        &[
            ("frequency", num(frequency_hz, 3)),
            ("ratio", num(r_op, 2)),
            ("mode", num(analogue.natural_frequency_hz, 3)),
            ("regime", regime),
            ("ratio-start", num(r_start, 2)),
            ("start", num(analogue.start.natural_frequency_hz, 3)),
        ],
    )
}

/// Lesson `n`'s explanation of `run`, a run of `preset`: 2–4 sentences with the run's numbers
/// (the current language).
pub fn explain(n: usize, preset: &Preset, run: &LessonRun) -> String {
    let s = &run.summary;
    let a = &run.analogue;
    let f = preset.excitation.frequency_hz;
    let u = preset.excitation.voltage_amplitude_v;
    let free = s.free_oscillation.as_ref();
    let identified = free.map_or(tr("explain-free-none"), |d| {
        tr_args(
            "explain-free",
            &[
                ("frequency", num(d.damped_frequency_hz, 3)),
                ("zeta", num(d.damping_ratio, 3)),
            ],
        )
    });
    let harmonic = match (s.amplitude, s.phase_lag_deg) {
        (Some(amp), Some(lag)) => tr_args(
            "explain-harmonic",
            &[("amplitude", num(amp, 2)), ("lag", num(lag, 0))],
        ),
        _ => tr("explain-no-harmonic"),
    };
    let op = &a.operating;
    let ratio = f / a.natural_frequency_hz;
    match n {
        1 => tr_args(
            "explain-1",
            &[
                ("voltage", num(u, 0)),
                ("mean", num(s.mean, 2)),
                ("peak", num(s.peak, 2)),
                ("identified", identified),
                ("held", num(op.held_voltage_v, 0)),
                ("angle", num(op.equilibrium_flap_deg, 2)),
                ("frequency", num(a.natural_frequency_hz, 3)),
                ("zeta", num(a.damping_ratio, 3)),
                ("start", num(a.start.natural_frequency_hz, 3)),
            ],
        ),
        2 => {
            let stroke_um = 0.5
                * crate::model::Derived::new(preset)
                    .first_active()
                    .map_or(0.0, |e| e.stroke_per_volt_m_per_v)
                * u
                * 1e6;
            let gain = a.gain_deg_per_m * 1e-6;
            let dynamic = s.amplitude.map_or(String::new(), |amp| {
                tr_args(
                    "explain-2-dynamic",
                    &[
                        ("amplitude", num(amp, 2)),
                        ("factor", num(amp / (gain * stroke_um).max(1e-12), 2)),
                    ],
                )
            });
            tr_args(
                "explain-2",
                &[
                    ("frequency", num(f, 2)),
                    ("ratio", num(ratio, 2)),
                    ("mode", num(a.natural_frequency_hz, 3)),
                    ("harmonic", harmonic),
                    ("mean", num(s.mean, 2)),
                    ("peak", num(s.peak, 2)),
                    ("gain", num(gain, 3)),
                    ("stroke", num(stroke_um, 2)),
                    ("static", num(gain * stroke_um, 2)),
                    ("dynamic", dynamic),
                ],
            )
        }
        3 => tr_args(
            "explain-3",
            &[
                ("frequency", num(f, 3)),
                ("harmonic", harmonic),
                ("peak", num(s.peak, 2)),
                ("mode", num(a.natural_frequency_hz, 3)),
                ("angle", num(op.equilibrium_flap_deg, 1)),
                ("held", num(op.held_voltage_v, 0)),
                ("start", num(a.start.natural_frequency_hz, 3)),
                ("identified", identified),
            ],
        ),
        4 => tr_args(
            "explain-4",
            &[
                ("frequency", num(f, 1)),
                ("ratio", num(ratio, 2)),
                ("mean", num(s.mean, 2)),
                ("stroke", num(2.0 * op.equilibrium_flap_deg, 1)),
                ("harmonic", harmonic),
                ("final", num(s.final_value, 2)),
            ],
        ),
        6 => match &run.shaped {
            Some(r) => tr_args(
                "explain-6",
                &[
                    ("first", num(r.impulses[0].0, 2)),
                    ("second", num(r.impulses[1].0, 2)),
                    ("delay", num(r.impulses[1].1, 3)),
                    ("frequency", num(r.mode.0, 3)),
                    ("zeta", num(r.mode.1, 3)),
                ],
            ),
            None => tr("explain-6-unshaped"),
        },
        _ => tr_args(
            "explain-5",
            &[
                ("frequency", num(f, 0)),
                ("ratio", num(ratio, 1)),
                ("mean", num(s.mean, 2)),
                ("harmonic", harmonic),
                ("identified", identified),
                ("final", num(s.final_value, 2)),
            ],
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_setups_give_the_lessons_their_excitations() {
        let base = Preset::demonstrator();
        let one = setup(1, &base).expect("1");
        assert_eq!(one.excitation.waveform, Waveform::Step);
        let f0 = FlapAnalogue::of(&setup(3, &base).expect("3"))
            .expect("analogue")
            .natural_frequency_hz;
        let three = setup(3, &base).expect("3");
        assert!(
            (three.excitation.frequency_hz - f0).abs() < 2e-3,
            "at the mode"
        );
        let two = setup(2, &base).expect("2");
        assert!(
            two.excitation.frequency_hz < 0.3 * f0,
            "well below the mode"
        );
        assert_eq!(setup(4, &base).expect("4").excitation.frequency_hz, 2.0);
        assert_eq!(setup(5, &base).expect("5").excitation.frequency_hz, 10.0);
        let six = setup(6, &base).expect("6");
        assert_eq!(six.shaper.kind, crate::model::ShaperKind::Zv);
        assert_eq!(six.excitation.waveform, Waveform::Step);
        for n in 1..=LESSON_COUNT {
            crate::model::validate(&setup(n, &base).expect("setup")).expect("valid");
        }
    }
}
