//! What the physics beyond the paper costs (`acmlab bench --outlook`): the default experiment
//! (750 V pulsating, 10 cycles at 0.5 Hz, then 6 s of decay) at the default tolerance with the
//! paper's viscous grade, then with each outlook option on top — a 3-term Prony series on both
//! layers, 60 °C, Rayleigh, a loss factor, bearing friction — each its best wall time of a few
//! repetitions in this process, as a ratio to the viscous run's.

use super::BenchError;
use super::family::prony_both;
use crate::model::{self, Override, Preset};

/// One option's run at the tolerance.
#[derive(Clone, Debug, PartialEq)]
pub struct OutlookCost {
    /// What it runs.
    pub label: String,
    /// The step the tolerance chose, s.
    pub step_s: f64,
    /// Whether the result is extrapolated.
    pub extrapolated: bool,
    /// Its error estimate, ° RMS.
    pub estimate_rms_deg: f64,
    /// Best wall time of the repetitions, s.
    pub wall_s: f64,
    /// `wall_s` over the viscous run's.
    pub ratio: f64,
}

impl OutlookCost {
    /// The table's row (Markdown).
    pub fn markdown(&self) -> String {
        format!(
            "| {} | {} ms{} | {:.4} | {:.3} | {:.2} |",
            self.label,
            self.step_s * 1e3,
            if self.extrapolated {
                ", extrapolated"
            } else {
                ""
            },
            self.estimate_rms_deg,
            self.wall_s,
            self.ratio
        )
    }
}

/// The table's header (Markdown).
pub const OUTLOOK_HEADER: &str = "| physics | step chosen for 0.01° | estimate ° RMS | best wall s | × viscous |\n|---|---|---|---|---|";

/// The options measured (label, overrides on the default experiment).
fn options() -> Vec<(&'static str, Vec<Override>)> {
    vec![
        ("the paper's viscous grade (reference)", vec![]),
        ("3-term Prony series on both layers", prony_both()),
        (
            "60 °C",
            vec![Override::float("thermal.temperature_c", 60.0)],
        ),
        (
            "Rayleigh α = 1 1/s, β = 0.05 s",
            vec![
                Override::text("damping.model", "rayleigh"),
                Override::float("damping.rayleigh_mass_per_s", 1.0),
                Override::float("damping.rayleigh_stiffness_s", 0.05),
            ],
        ),
        (
            "loss factor η = 0.08 over 0.1–20 Hz",
            vec![
                Override::text("damping.model", "loss-factor"),
                Override::float("damping.loss_factor", 0.08),
            ],
        ),
        (
            "bearing friction 0.002 N·m",
            vec![Override::float("damping.bearing_friction_n_m", 0.002)],
        ),
    ]
}

fn preset_with(more: &[Override]) -> Result<Preset, BenchError> {
    let mut typed = vec![
        Override::float("excitation.frequency_hz", 0.5),
        Override::integer("excitation.cycles", 10),
        Override::float("excitation.voltage_amplitude_v", 750.0),
    ];
    typed.extend_from_slice(more);
    model::load::from_text_with(
        model::load::DEMONSTRATOR_TOML,
        "<demonstrator>",
        &[],
        &typed,
    )
    .map_err(|e| BenchError::Preset(e.lines().join("; ")))
}

/// Runs every option `repetitions` times (at least 1) and reports each as it finishes.
pub fn bench_outlook(
    repetitions: usize,
    report: &mut dyn FnMut(&OutlookCost),
) -> Result<Vec<OutlookCost>, BenchError> {
    let mut out: Vec<OutlookCost> = Vec::new();
    for (label, overrides) in options() {
        let preset = preset_with(&overrides)?;
        let (best, run) = super::best_of(&preset, repetitions)?;
        let estimate = run.error_estimate;
        let reference = out.first().map_or(best, |r| r.wall_s);
        let cost = OutlookCost {
            label: label.to_string(),
            step_s: run.options.time_step_s,
            extrapolated: estimate.is_some_and(|e| e.extrapolated),
            estimate_rms_deg: estimate.map_or(f64::NAN, |e| e.rms_deg),
            wall_s: best,
            ratio: best / reference,
        };
        report(&cost);
        out.push(cost);
    }
    Ok(out)
}
