//! Predict, observe, explain: each lesson step asks what the flap will do before its run plays;
//! which choice was right is decided from the run itself (its phase lag, its amplitude against
//! the static response of the linearised mechanism, its free oscillation) — computed, never
//! stored — and the explanation says why, with the run's numbers.

use super::LessonRun;
use crate::i18n::{num, shortest, tr, tr_args};
use crate::model::{Derived, Preset, Waveform};

/// A lesson step's question and its choices (the current language).
#[derive(Clone, Debug, PartialEq)]
pub struct Question {
    /// The question, with the step's excitation.
    pub text: String,
    /// Three or four answers a student picks from.
    pub choices: Vec<String>,
}

/// The burst lessons' four answers, from slow to far above the mode (message IDs).
const BURST_CHOICES: [&str; 4] = [
    "choice-burst-1",
    "choice-burst-2",
    "choice-burst-3",
    "choice-burst-4",
];

/// Lesson 1's three answers to a voltage step (message IDs).
const STEP_CHOICES: [&str; 3] = ["choice-step-1", "choice-step-2", "choice-step-3"];

/// Lesson 6's three answers to a step sent as two half-steps (message IDs): rings as much,
/// about half as much, hardly at all.
const SHAPED_CHOICES: [&str; 3] = ["choice-shaped-1", "choice-shaped-2", "choice-shaped-3"];

/// What a shaped step leaves, as a share of the rise, below which it "hardly rings" …
pub const HARDLY_RINGS: f64 = 0.25;
/// … and below which it rings "about half as much" (above: as much as one step).
pub const RINGS_LESS: f64 = 0.75;

/// Lesson `n`'s question for its set-up `preset` (what [`super::setup`] made).
pub fn question(n: usize, preset: &Preset) -> Question {
    let e = &preset.excitation;
    if n == 6 {
        return Question {
            text: tr_args(
                "question-shaped",
                &[("voltage", num(e.voltage_amplitude_v, 0))],
            ),
            choices: SHAPED_CHOICES.iter().map(|c| tr(c)).collect(),
        };
    }
    if n == 1 || e.waveform == Waveform::Step {
        return Question {
            text: tr_args(
                "question-step",
                &[("voltage", num(e.voltage_amplitude_v, 0))],
            ),
            choices: STEP_CHOICES.iter().map(|c| tr(c)).collect(),
        };
    }
    Question {
        text: tr_args(
            "question-burst",
            &[
                ("voltage", num(e.voltage_amplitude_v, 0)),
                ("cycles", e.cycles.to_string()),
                ("frequency", shortest(e.frequency_hz)),
            ],
        ),
        choices: BURST_CHOICES.iter().map(|c| tr(c)).collect(),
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
    if n == 6 {
        // What is left after the last half-step against what one step leaves (its rise).
        let ratio = run.shaped.map_or(1.0, |r| r.ratio);
        return if ratio < HARDLY_RINGS {
            2
        } else if ratio < RINGS_LESS {
            1
        } else {
            0
        };
    }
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
    let why = if n == 6 {
        let r = run.shaped;
        tr_args(
            "why-shaped",
            &[
                ("swing", num(r.map_or(0.0, |r| r.swing_after_deg), 3)),
                ("rise", num(r.map_or(0.0, |r| r.rise_deg.abs()), 2)),
                ("percent", num(100.0 * r.map_or(1.0, |r| r.ratio), 1)),
            ],
        )
    } else if n == 1 || preset.excitation.waveform == Waveform::Step {
        match &s.free_oscillation {
            Some(f) => tr_args(
                "why-step-swings",
                &[
                    ("frequency", num(f.damped_frequency_hz, 3)),
                    ("zeta", num(f.damping_ratio, 3)),
                    ("mean", num(s.mean, 2)),
                ],
            ),
            None => tr_args("why-step-settles", &[("mean", num(s.mean, 2))]),
        }
    } else {
        let stat = static_amplitude_deg(preset, run);
        let amplitude = s.amplitude.unwrap_or(0.0);
        tr_args(
            "why-burst",
            &[
                ("amplitude", num(amplitude, 2)),
                ("factor", num(amplitude / stat.max(1e-12), 2)),
                ("static", num(stat, 2)),
                ("lag", num(s.phase_lag_deg.unwrap_or(0.0), 0)),
                (
                    "ratio",
                    num(
                        preset.excitation.frequency_hz / run.analogue.natural_frequency_hz,
                        2,
                    ),
                ),
            ],
        )
    };
    let head = match picked {
        Some(p) if p == right => tr_args(
            "verdict-right",
            &[("choice", q.choices[right].clone()), ("why", why)],
        ),
        Some(p) => tr_args(
            "verdict-wrong",
            &[
                (
                    "chosen",
                    q.choices.get(p).cloned().unwrap_or_else(|| "?".into()),
                ),
                ("right", q.choices[right].clone()),
                ("why", why),
            ],
        ),
        None => tr_args(
            "verdict-skipped",
            &[("right", q.choices[right].clone()), ("why", why)],
        ),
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
            shaped: None,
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

    /// Each boundary of the burst lessons' classification, with a run on either side.
    #[test]
    fn the_burst_boundaries_are_where_the_lessons_say() {
        let p = super::super::setup(4, &Preset::demonstrator()).expect("setup");
        let stat = static_amplitude_deg(&p, &run_with(&p, 1.0, 0.0));
        let answer = |ratio: f64, lag: f64| right_answer(4, &p, &run_with(&p, ratio * stat, lag));
        // The lag boundary at 45° (following in phase against lagging).
        assert_eq!(answer(1.0, 44.0), 0);
        assert_eq!(answer(1.0, 46.0), 2);
        // All but gone below 5 % of the static response.
        assert_eq!(answer(0.049, 170.0), 3);
        assert_eq!(answer(0.051, 170.0), 2);
        // Amplified above 1.5 times it.
        assert_eq!(answer(1.49, 30.0), 0);
        assert_eq!(answer(1.51, 30.0), 1);
    }

    /// Lesson 1's step: back at the horizontal below a fifth of the mean; else swinging or not.
    #[test]
    fn the_step_boundaries_are_where_the_lessons_say() {
        let p = super::super::setup(1, &Preset::demonstrator()).expect("setup");
        let with = |final_value: f64, zeta: Option<f64>| {
            let mut r = run_with(&p, 0.0, 0.0);
            r.summary.final_value = final_value;
            r.summary.free_oscillation = zeta.map(|z| crate::analysis::identify::FreeDecay {
                damped_frequency_hz: 0.7,
                damping_ratio: z,
                equilibrium: 10.0,
                initial_amplitude: 1.0,
                rms_residual: 0.0,
            });
            right_answer(1, &p, &r)
        };
        assert_eq!(with(1.99, Some(0.1)), 2);
        assert_eq!(with(2.01, Some(0.1)), 1);
        assert_eq!(with(10.0, Some(0.99)), 1);
        assert_eq!(with(10.0, Some(1.01)), 0);
        assert_eq!(with(10.0, None), 0);
    }

    /// Lesson 6: hardly rings below a quarter of the rise, about half below three quarters.
    #[test]
    fn the_shaped_step_boundaries_are_where_the_lesson_says() {
        let p = super::super::setup(6, &Preset::demonstrator()).expect("setup");
        let with = |ratio: f64| {
            let mut r = run_with(&p, 0.0, 0.0);
            r.shaped = Some(crate::lessons::ShapedResidual {
                swing_after_deg: ratio * 2.0,
                rise_deg: 2.0,
                ratio,
                impulses: [(0.5, 0.0), (0.5, 0.9)],
                mode: (0.7, 0.1),
            });
            right_answer(6, &p, &r)
        };
        // The lesson's words: a quarter and three quarters of the rise.
        assert_eq!(with(0.24), 2);
        assert_eq!(with(0.26), 1);
        assert_eq!(with(0.74), 1);
        assert_eq!(with(0.76), 0);
        assert_eq!(question(6, &p).choices.len(), 3);
    }
}
