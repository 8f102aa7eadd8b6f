//! Benchmarks of the multibody model, measured on this machine in one run: the accuracy of
//! each time step and scheme against a finer run ([`accuracy`]), the frame-sequence path's
//! frames/s ([`render`]), the family of mechanisms each default run is judged on
//! ([`family`]), what the physics beyond the paper costs ([`outlook`]), a study against one `acmlab simulate` per point ([`study`]) and
//! acmlab beside the MuJoCo peer ([`peer`]). `acmlab bench` prints their tables; the numbers
//! are for the book (book/src/speed.md), never for a test.

pub mod accuracy;
pub mod control;
pub mod family;
pub mod outlook;
pub mod peer;
pub mod render;
pub mod study;

use crate::run::RunError;

/// Why a benchmark could not finish.
#[derive(Debug, thiserror::Error)]
pub enum BenchError {
    /// A run failed.
    #[error(transparent)]
    Run(#[from] RunError),
    /// The renderer could not start or draw.
    #[error(transparent)]
    Render(#[from] crate::render::RenderError),
    /// A preset could not be loaded.
    #[error("{0}")]
    Preset(String),
    /// A file or process could not be used.
    #[error(transparent)]
    Io(#[from] std::io::Error),
    /// A command the benchmark runs failed.
    #[error("{0}")]
    Command(String),
}

/// `preset`'s run at its tolerance over its default duration, `repetitions` times (at least
/// once) in this process: the best wall time, s, and the last run.
pub fn best_of(
    preset: &crate::model::Preset,
    repetitions: usize,
) -> Result<(f64, crate::run::RunOutput), BenchError> {
    use crate::run::{RunRequest, default_duration_s};
    let duration = default_duration_s(preset);
    let mut best = f64::INFINITY;
    let mut last = None;
    for _ in 0..repetitions.max(1) {
        let started = std::time::Instant::now();
        let run = RunRequest::new(
            preset,
            crate::sim::SimOptions::from_preset(preset),
            duration,
        )
        .preset_tolerance()
        .run()?;
        best = best.min(started.elapsed().as_secs_f64());
        last = Some(run);
    }
    let run = last.ok_or_else(|| BenchError::Command("no run".into()))?;
    Ok((best, run))
}
