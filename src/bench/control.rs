//! What closing the loop costs (`acmlab bench --control`): the paper's 0.5-Hz pulsating profile
//! as a setpoint of 10°, tracked by the feedback loop, by feedforward alone (the open-loop run
//! of the same command), and the paper's open-loop experiment driven by the excitation at the
//! same mean opening (400 V) — each at the default tolerance, its best wall time of a few
//! repetitions in this process, with the loop's analysis (linearisation, margins) inside.

use super::BenchError;
use crate::model::{self, Override};

/// One run's cost.
#[derive(Clone, Debug, PartialEq)]
pub struct ControlCost {
    /// What it runs.
    pub label: String,
    /// The step the tolerance chose, s.
    pub step_s: f64,
    /// Its error estimate, ° RMS.
    pub estimate_rms_deg: f64,
    /// Its tracking error, % of the swing (open loop: none).
    pub tracking_pct: Option<f64>,
    /// Best wall time, s.
    pub wall_s: f64,
    /// `wall_s` over feedforward alone's.
    pub ratio: f64,
}

impl ControlCost {
    /// The table's row (Markdown).
    pub fn markdown(&self) -> String {
        format!(
            "| {} | {} ms | {:.4} | {} | {:.3} | {:.2} |",
            self.label,
            self.step_s * 1e3,
            self.estimate_rms_deg,
            self.tracking_pct
                .map_or("–".into(), |p| format!("{p:.2} %")),
            self.wall_s,
            self.ratio
        )
    }
}

/// The table's header (Markdown).
pub const CONTROL_HEADER: &str = "| run | step chosen for 0.01° | estimate ° RMS | tracking RMS | best wall s | × feedforward |\n|---|---|---|---|---|---|";

fn cases() -> Vec<(&'static str, Vec<Override>)> {
    let loop_keys = |mode: &str| {
        vec![
            Override::text("control.mode", mode),
            Override::text("control.setpoint", "pulsating"),
        ]
    };
    vec![
        (
            "feedforward alone (the reference)",
            loop_keys("feedforward"),
        ),
        ("feedback with feedforward", loop_keys("feedback")),
        (
            "open loop: the excitation, 400 V pulsating",
            vec![
                Override::float("excitation.frequency_hz", 0.5),
                Override::integer("excitation.cycles", 5),
                Override::float("excitation.voltage_amplitude_v", 400.0),
            ],
        ),
    ]
}

/// Runs every case `repetitions` times (at least 1), reporting each as it finishes.
pub fn bench_control(
    repetitions: usize,
    report: &mut dyn FnMut(&ControlCost),
) -> Result<Vec<ControlCost>, BenchError> {
    let mut out: Vec<ControlCost> = Vec::new();
    for (label, typed) in cases() {
        let preset = model::load::from_text_with(
            model::load::DEMONSTRATOR_TOML,
            "<demonstrator>",
            &[],
            &typed,
        )
        .map_err(|e| BenchError::Preset(e.lines().join("; ")))?;
        let (best, run) = super::best_of(&preset, repetitions)?;
        let reference = out.first().map_or(best, |r| r.wall_s);
        let cost = ControlCost {
            label: label.to_string(),
            step_s: run.options.time_step_s,
            estimate_rms_deg: run.error_estimate.map_or(f64::NAN, |e| e.rms_deg),
            tracking_pct: run.control.as_ref().map(|c| c.tracking.rms_error_pct),
            wall_s: best,
            ratio: best / reference,
        };
        report(&cost);
        out.push(cost);
    }
    Ok(out)
}
