//! The teacher's guide, generated for the current mechanism: for each lesson step its set-up,
//! learning goal, the prediction question with the answer this mechanism gives, the numbers
//! to expect (the flap mode at the start and at the operating point, the static gain, the
//! run's mean opening, amplitude and lag) and questions for the discussion — from the same
//! code as the lessons and their runs, so a changed counterweight gives a guide with its own
//! numbers. `acmlab lessons --guide FILE.md` and the window's "Guide…" write it.

use std::fmt::Write as _;

use super::predict::{question, right_answer, static_amplitude_deg, verdict};
use super::{LESSON_COUNT, LessonRun, setup, title};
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

/// What each step is for.
fn goal(n: usize) -> &'static str {
    match n {
        1 => {
            "The flap is an oscillator of its own: after a step it swings at its natural frequency and the swing dies away with its damping. Everything later is measured against this mode."
        }
        2 => {
            "Excited well below its mode, the flap follows the voltage: its angle is the static response of the mechanism, amplified a little, nearly in phase."
        }
        3 => {
            "At its mode the flap swings widest and lags about a quarter period. The mode that counts is the one at the operating point: the opened flap is softer than at rest."
        }
        4 => {
            "Above √2 times the mode the flap cannot follow: it opens to about half the stroke and oscillates small and lagging, with its free oscillation on top at first; after the burst it drops back."
        }
        _ => {
            "Far above the mode only the mean opening remains: the oscillation all but vanishes, the mechanism filters the excitation."
        }
    }
}

/// Questions for the class after the run.
fn discussion(n: usize) -> [&'static str; 2] {
    match n {
        1 => [
            "How would a heavier counterweight change the frequency of the swing? Try it.",
            "Why does the swing die away, and where does its energy go?",
        ],
        2 => [
            "Why does the flap lag the voltage hardly at all here?",
            "What limits how far the flap opens at this slow excitation?",
        ],
        3 => [
            "Why is the resonance lower than the mode measured at rest?",
            "What would happen to the swing with less damping in the CFC layer?",
        ],
        4 => [
            "Why is the mean opening about half of the static stroke?",
            "Where does the free oscillation at the start come from, and why does it fade?",
        ],
        _ => [
            "Why does the oscillation shrink as the frequency rises, while the mean stays?",
            "What does the mechanism do to the excitation, seen as a filter?",
        ],
    }
}

fn setup_table(out: &mut String, p: &Preset) {
    let e = &p.excitation;
    let signal = match e.waveform {
        Waveform::Step => format!("step to {:.0} V, held", e.voltage_amplitude_v),
        w => format!(
            "{w} 0 … {:.0} V, {} cycles at {} Hz",
            e.voltage_amplitude_v, e.cycles, e.frequency_hz
        ),
    };
    let _ = writeln!(out, "| set-up | |\n|---|---|");
    let _ = writeln!(out, "| signal | {signal} |");
    let _ = writeln!(
        out,
        "| counterweight | {:.1} g at {:.0} mm behind the bearing |",
        p.flap.counterweight_mass_kg * 1e3,
        -p.flap.counterweight_position_m * 1e3
    );
    let _ = writeln!(out, "| cell model | {} |", p.simulation.cells.name());
}

fn numbers_table(out: &mut String, n: usize, p: &Preset, run: &LessonRun) {
    let a = &run.analogue;
    let s = &run.summary;
    let _ = writeln!(out, "| expected | this mechanism |\n|---|---|");
    let _ = writeln!(
        out,
        "| flap mode at the start (0 V, φ = {:.1}°) | {:.3} Hz, ζ = {:.3} |",
        a.start.equilibrium_flap_deg, a.start.natural_frequency_hz, a.start.damping_ratio
    );
    let _ = writeln!(
        out,
        "| flap mode at the operating point ({:.0} V held, φ = {:.1}°) | {:.3} Hz, ζ = {:.3} |",
        a.operating.held_voltage_v,
        a.operating.equilibrium_flap_deg,
        a.natural_frequency_hz,
        a.damping_ratio
    );
    let _ = writeln!(
        out,
        "| static gain at the operating point | {:.3} ° per µm of stroke |",
        a.gain_deg_per_m * 1e-6
    );
    let _ = writeln!(out, "| mean opening | {:.2}° |", s.mean);
    if n != 1 {
        let _ = writeln!(
            out,
            "| frequency ratio r (operating point) | {:.2} |",
            p.excitation.frequency_hz / a.natural_frequency_hz
        );
        let _ = writeln!(
            out,
            "| oscillation, lag | ±{:.2}°, {:.0}° (static ±{:.2}°) |",
            s.amplitude.unwrap_or(f64::NAN),
            s.phase_lag_deg.unwrap_or(f64::NAN),
            static_amplitude_deg(p, run)
        );
    }
    let _ = writeln!(
        out,
        "| peak, final | {:.2}°, {:.2}° |",
        s.peak, s.final_value
    );
    if let Some(f) = &s.free_oscillation {
        let _ = writeln!(
            out,
            "| free oscillation (identified) | {:.3} Hz damped, ζ = {:.3} |",
            f.damped_frequency_hz, f.damping_ratio
        );
    }
}

/// The guide (Markdown) for `base`'s mechanism: each lesson's run simulated (the step chosen
/// by the preset's tolerance) and analysed; `progress(done, 5)` after each.
pub fn guide_markdown(
    base: &Preset,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<String, GuideError> {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "# Teacher's guide: under- and over-critical excitation of the compliant flap\n\n\
         Generated by acmlab {} for this mechanism (counterweight {:.1} g, CFC E = {:.0} GPa); \
         every number below comes from its own simulated runs and linearised modes. Open the \
         window's *Lessons* to run each step; students predict before the run plays.\n",
        env!("CARGO_PKG_VERSION"),
        base.flap.counterweight_mass_kg * 1e3,
        base.actuator.passive_youngs_modulus_pa * 1e-9,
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
        let _ = writeln!(out, "## Step {}\n", title(n));
        setup_table(&mut out, &p);
        let _ = writeln!(out, "\n**Learning goal.** {}\n", goal(n));
        let _ = writeln!(out, "**Ask first.** {}\n", q.text);
        for (i, c) in q.choices.iter().enumerate() {
            let letter = char::from(b'A' + i as u8);
            let mark = if i == right {
                " ← this mechanism"
            } else {
                ""
            };
            let _ = writeln!(out, "- {letter}. {c}{mark}");
        }
        let _ = writeln!(
            out,
            "\n**What the run shows.** {}\n",
            verdict(n, &p, &lesson, None)
        );
        numbers_table(&mut out, n, &p, &lesson);
        let [d1, d2] = discussion(n);
        let _ = writeln!(out, "\n**Discuss.**\n\n1. {d1}\n2. {d2}\n");
        progress(n, LESSON_COUNT);
    }
    Ok(out)
}
