//! The teacher's guide, generated for the current mechanism: for each lesson step its set-up,
//! learning goal, the prediction question with the answer this mechanism gives, the numbers
//! to expect (the flap mode at the start and at the operating point, the static gain, the
//! run's mean opening, amplitude and lag) and questions for the discussion — from the same
//! code as the lessons and their runs, so a changed counterweight gives a guide with its own
//! numbers. `acmlab lessons --guide FILE.md` and the window's "Guide…" write it.

use std::fmt::Write as _;

use super::predict::{question, right_answer, static_amplitude_deg, verdict};
use super::{LESSON_COUNT, LessonRun, setup, title};
use crate::i18n::{num, shortest, tr, tr_args};
use crate::model::{Preset, Waveform};
use crate::run::{RunError, RunRequest};

/// Why a guide could not be made.
#[derive(Debug, thiserror::Error)]
pub enum GuideError {
    /// A lesson's set-up or analysis failed.
    #[error("lesson {0}: {1}")]
    Lesson(usize, String),
    /// A lesson's run failed.
    #[error("lesson {0}: {1}")]
    Run(usize, RunError),
}

/// What each step is for (the current language).
fn goal(n: usize) -> String {
    tr(&format!("guide-goal-{}", n.clamp(1, LESSON_COUNT)))
}

/// Questions for the class after the run.
fn discussion(n: usize) -> [String; 2] {
    let n = n.clamp(1, LESSON_COUNT);
    [
        tr(&format!("guide-discuss-{n}-1")),
        tr(&format!("guide-discuss-{n}-2")),
    ]
}

fn setup_table(out: &mut String, p: &Preset) {
    let e = &p.excitation;
    let signal = match e.waveform {
        Waveform::Step => tr_args(
            "guide-signal-step",
            &[("voltage", num(e.voltage_amplitude_v, 0))],
        ),
        w => tr_args(
            "guide-signal-burst",
            &[
                ("waveform", tr(&format!("waveform-{}", w.name()))),
                ("voltage", num(e.voltage_amplitude_v, 0)),
                ("cycles", e.cycles.to_string()),
                ("frequency", shortest(e.frequency_hz)),
            ],
        ),
    };
    let _ = writeln!(out, "| {} | |\n|---|---|", tr("guide-setup"));
    let _ = writeln!(out, "| {} | {signal} |", tr("guide-signal"));
    let _ = writeln!(
        out,
        "| {} | {} |",
        tr("guide-counterweight"),
        tr_args(
            "guide-counterweight-value",
            &[
                ("mass", num(p.flap.counterweight_mass_kg * 1e3, 1)),
                ("position", num(-p.flap.counterweight_position_m * 1e3, 0)),
            ],
        )
    );
    let _ = writeln!(
        out,
        "| {} | {} |",
        tr("guide-cell-model"),
        p.simulation.cells.name()
    );
}

/// "frequency Hz, ζ = zeta" of a mode.
fn mode_value(frequency_hz: f64, zeta: f64) -> String {
    tr_args(
        "guide-mode-value",
        &[("frequency", num(frequency_hz, 3)), ("zeta", num(zeta, 3))],
    )
}

fn numbers_table(out: &mut String, p: &Preset, run: &LessonRun) {
    let a = &run.analogue;
    let s = &run.summary;
    let mut row = |name: String, value: String| {
        let _ = writeln!(out, "| {name} | {value} |");
    };
    row(tr("guide-expected"), tr("guide-this-mechanism"));
    let _ = writeln!(out, "|---|---|");
    let mut row = |name: String, value: String| {
        let _ = writeln!(out, "| {name} | {value} |");
    };
    row(
        tr_args(
            "guide-mode-start",
            &[("angle", num(a.start.equilibrium_flap_deg, 1))],
        ),
        mode_value(a.start.natural_frequency_hz, a.start.damping_ratio),
    );
    row(
        tr_args(
            "guide-mode-operating",
            &[
                ("voltage", num(a.operating.held_voltage_v, 0)),
                ("angle", num(a.operating.equilibrium_flap_deg, 1)),
            ],
        ),
        mode_value(a.natural_frequency_hz, a.damping_ratio),
    );
    row(
        tr("guide-static-gain"),
        tr_args(
            "guide-static-gain-value",
            &[("gain", num(a.gain_deg_per_m * 1e-6, 3))],
        ),
    );
    row(tr("guide-mean"), format!("{}°", num(s.mean, 2)));
    // A step has no frequency and no harmonic; a shaped one has its residual instead.
    if let Some(r) = &run.shaped {
        row(
            tr("guide-shaped-residual"),
            tr_args(
                "guide-shaped-residual-value",
                &[
                    ("swing", num(r.swing_after_deg, 3)),
                    ("percent", num(100.0 * r.ratio, 1)),
                ],
            ),
        );
    }
    if p.excitation.waveform != crate::model::Waveform::Step {
        row(
            tr("guide-ratio"),
            num(p.excitation.frequency_hz / a.natural_frequency_hz, 2),
        );
        row(
            tr("guide-oscillation"),
            tr_args(
                "guide-oscillation-value",
                &[
                    ("amplitude", num(s.amplitude.unwrap_or(f64::NAN), 2)),
                    ("lag", num(s.phase_lag_deg.unwrap_or(f64::NAN), 0)),
                    ("static", num(static_amplitude_deg(p, run), 2)),
                ],
            ),
        );
    }
    row(
        tr("guide-peak-final"),
        format!("{}°, {}°", num(s.peak, 2), num(s.final_value, 2)),
    );
    if let Some(f) = &s.free_oscillation {
        row(
            tr("guide-free"),
            tr_args(
                "guide-free-value",
                &[
                    ("frequency", num(f.damped_frequency_hz, 3)),
                    ("zeta", num(f.damping_ratio, 3)),
                ],
            ),
        );
    }
}

/// The guide (Markdown, in the current language) for `base`'s mechanism: each lesson's run
/// simulated (the step chosen by the preset's tolerance) and analysed; `progress(done, 5)`
/// after each.
pub fn guide_markdown(
    base: &Preset,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<String, GuideError> {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{}\n\n{}\n",
        tr("guide-title"),
        tr_args(
            "guide-intro",
            &[
                ("version", env!("CARGO_PKG_VERSION").to_string()),
                ("mass", num(base.flap.counterweight_mass_kg * 1e3, 1)),
                (
                    "modulus",
                    num(base.actuator.passive_youngs_modulus_pa * 1e-9, 0)
                ),
            ],
        )
    );
    for n in 1..=LESSON_COUNT {
        let p = setup(n, base).map_err(|e| GuideError::Lesson(n, e.to_string()))?;
        let run = RunRequest::of_preset(&p)
            .preset_tolerance()
            .run()
            .map_err(|e| GuideError::Run(n, e))?;
        let (t, y) = run.flap_curve();
        let lesson =
            LessonRun::analyse(&p, &t, &y).map_err(|e| GuideError::Lesson(n, e.to_string()))?;
        let q = question(n, &p);
        let right = right_answer(n, &p, &lesson);
        let _ = writeln!(out, "## {} {}\n", tr("guide-step"), title(n));
        setup_table(&mut out, &p);
        let _ = writeln!(out, "\n**{}** {}\n", tr("guide-goal"), goal(n));
        let _ = writeln!(out, "**{}** {}\n", tr("guide-ask"), q.text);
        let mark = format!(" {}", tr("guide-this-mechanism-mark"));
        for (i, c) in q.choices.iter().enumerate() {
            let letter = char::from(b'A' + i as u8);
            let mark = if i == right { mark.as_str() } else { "" };
            let _ = writeln!(out, "- {letter}. {c}{mark}");
        }
        let _ = writeln!(
            out,
            "\n**{}** {}\n",
            tr("guide-shows"),
            verdict(n, &p, &lesson, None)
        );
        numbers_table(&mut out, &p, &lesson);
        let [d1, d2] = discussion(n);
        let _ = writeln!(out, "\n**{}**\n\n1. {d1}\n2. {d2}\n", tr("guide-discuss"));
        progress(n, LESSON_COUNT);
    }
    Ok(out)
}
