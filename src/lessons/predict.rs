//! Predict, observe, explain: each lesson step asks what the flap will do before its run plays;
//! which choice was right is decided from the run itself (its phase lag, its amplitude against
//! the static response of the linearised mechanism, its free oscillation) — computed, never
//! stored — and the explanation says why, with the run's numbers.

use super::LessonRun;
use crate::model::{Derived, Preset, Waveform};

/// A lesson step's question and its choices.
#[derive(Clone, Debug, PartialEq)]
pub struct Question {
    /// The question, with the step's excitation.
    pub text: String,
    /// Three or four answers a student picks from.
    pub choices: Vec<&'static str>,
}

/// The burst lessons' four answers, from slow to far above the mode.
const BURST_CHOICES: [&str; 4] = [
    "It follows the voltage, nearly in phase",
    "It swings widest, lagging about a quarter period",
    "It opens to about half the stroke and oscillates small, lagging",
    "Only the mean opening remains; the oscillation all but vanishes",
];

/// Lesson 1's three answers to a voltage step.
const STEP_CHOICES: [&str; 3] = [
    "It moves to a new angle and stays there, without swinging",
    "It overshoots and swings around a new angle, dying away",
    "It jumps up and falls straight back to horizontal",
];

/// Lesson `n`'s question for its set-up `preset` (what [`super::setup`] made).
pub fn question(n: usize, preset: &Preset) -> Question {
    let e = &preset.excitation;
    if n == 1 || e.waveform == Waveform::Step {
        return Question {
            text: format!(
                "A {:.0} V step is applied to both MFCs and then held. What does the flap do?",
                e.voltage_amplitude_v
            ),
            choices: STEP_CHOICES.to_vec(),
        };
    }
    Question {
        text: format!(
            "A pulsating 0 … {:.0} V burst of {} cycles drives the flap at {} Hz. How does the flap respond while it lasts?",
            e.voltage_amplitude_v, e.cycles, e.frequency_hz
        ),
        choices: BURST_CHOICES.to_vec(),
    }
}

/// The static response of the flap to the burst's harmonic, ± degrees: the linearised
/// mechanism's gain at the operating point times the harmonic's half stroke.
pub fn static_amplitude_deg(preset: &Preset, run: &LessonRun) -> f64 {
    let stroke_m = 0.5
        * Derived::new(preset)
            .first_active()
            .map_or(0.0, |e| e.stroke_per_volt_m_per_v)
        * preset.excitation.voltage_amplitude_v;
    run.analogue.gain_deg_per_m * stroke_m
}

/// The index of the right answer to lesson `n`'s question, from `run` (a run of `preset`).
pub fn right_answer(n: usize, preset: &Preset, run: &LessonRun) -> usize {
    let s = &run.summary;
    if n == 1 || preset.excitation.waveform == Waveform::Step {
        let swings = s
            .free_oscillation
            .as_ref()
            .is_some_and(|f| f.damping_ratio < 1.0 && f.damped_frequency_hz > 0.0);
        let back = s.final_value.abs() < 0.2 * s.mean.abs().max(1e-9);
        return if back {
            2
        } else if swings {
            1
        } else {
            0
        };
    }
    // The run's harmonic against the static response: all but gone, amplified well beyond
    // it (the mode: a burst at resonance is still building up, its fitted lag under 90°),
    // following in phase, or attenuated and lagging (over-critical).
    let lag = s.phase_lag_deg.unwrap_or(0.0).rem_euclid(360.0);
    let ratio = s.amplitude.unwrap_or(0.0) / static_amplitude_deg(preset, run).max(1e-12);
    if ratio < 0.05 {
        3
    } else if ratio > 1.5 {
        1
    } else if lag < 45.0 {
        0
    } else {
        2
    }
}

/// The verdict on `picked` (None: the prediction was skipped) and why, with the run's numbers,
/// followed by the lesson's explanation.
pub fn verdict(n: usize, preset: &Preset, run: &LessonRun, picked: Option<usize>) -> String {
    let q = question(n, preset);
    let right = right_answer(n, preset, run);
    let s = &run.summary;
    let why = if n == 1 || preset.excitation.waveform == Waveform::Step {
        match &s.free_oscillation {
            Some(f) => format!(
                "the run swings at {:.3} Hz with ζ = {:.3} (under 1: it overshoots) around {:.2}°",
                f.damped_frequency_hz, f.damping_ratio, s.mean
            ),
            None => format!(
                "the run settles at {:.2}° without a free oscillation",
                s.mean
            ),
        }
    } else {
        let stat = static_amplitude_deg(preset, run);
        format!(
            "the run oscillates ±{:.2}° ({:.2} × the static ±{stat:.2}° of the linearised mechanism) lagging {:.0}°, at r = {:.2} against the operating-point mode",
            s.amplitude.unwrap_or(0.0),
            s.amplitude.unwrap_or(0.0) / stat.max(1e-12),
            s.phase_lag_deg.unwrap_or(0.0),
            preset.excitation.frequency_hz / run.analogue.natural_frequency_hz
        )
    };
    let head = match picked {
        Some(p) if p == right => format!("Right: \"{}\" — {why}.", q.choices[right]),
        Some(p) => format!(
            "Not quite: you chose \"{}\", the run shows \"{}\" — {why}.",
            q.choices.get(p).copied().unwrap_or("?"),
            q.choices[right]
        ),
        None => format!("The answer: \"{}\" — {why}.", q.choices[right]),
    };
    format!("{head} {}", super::explain(n, preset, run))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::ResponseSummary;
    use crate::sim::FlapAnalogue;

    fn run_with(preset: &Preset, amplitude: f64, lag: f64) -> LessonRun {
        LessonRun {
            summary: ResponseSummary {
                excitation_frequency_hz: Some(preset.excitation.frequency_hz),
                frequency_ratio: None,
                regime: None,
                excitation_frequency_range_hz: None,
                frequency_ratio_range: None,
                mean: 10.0,
                amplitude: Some(amplitude),
                phase_lag_deg: Some(lag),
                peak: 12.0,
                final_value: 0.1,
                free_oscillation: None,
            },
            analogue: FlapAnalogue::of(preset).expect("analogue"),
        }
    }

    #[test]
    fn the_right_answer_follows_the_run_not_the_lesson() {
        let p = super::super::setup(4, &Preset::demonstrator()).expect("setup");
        let stat = static_amplitude_deg(&p, &run_with(&p, 1.0, 0.0));
        assert!(stat > 1.0, "{stat}");
        assert_eq!(right_answer(4, &p, &run_with(&p, stat, 10.0)), 0);
        assert_eq!(right_answer(4, &p, &run_with(&p, 2.0 * stat, 95.0)), 1);
        assert_eq!(right_answer(4, &p, &run_with(&p, 0.2 * stat, 170.0)), 2);
        assert_eq!(right_answer(4, &p, &run_with(&p, 0.01 * stat, 178.0)), 3);
        let text = verdict(4, &p, &run_with(&p, 0.2 * stat, 170.0), Some(0));
        assert!(text.starts_with("Not quite"), "{text}");
        assert!(verdict(4, &p, &run_with(&p, 0.2 * stat, 170.0), Some(2)).starts_with("Right"));
        assert_eq!(question(4, &p).choices.len(), 4);
        assert_eq!(question(1, &Preset::demonstrator()).choices.len(), 3);
    }
}
