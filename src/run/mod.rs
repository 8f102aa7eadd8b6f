//! One run of the multibody model and the analyses asked of it — the only place above
//! [`crate::sim`] that builds and steps a [`crate::sim::Simulation`].
//!
//! A [`RunRequest`] names the preset, the numerical options and the simulated time, and what
//! the caller wants: the recorded series (always), snapshots at given instants (frames), a
//! per-step observer (bench sampling, the window's playback), a settle phase at a held voltage
//! with an excitation switch (the full cell's modes), the response summary, the flap analogue
//! (optionally from a shared [`AnalogueCache`]) and the numerical-damping meter, with a
//! progress callback and a cancel flag. [`RunRequest::run`] returns one [`RunOutput`] holding
//! what was asked; nothing else is computed. Every front end — `simulate`, `compare`, `render`,
//! `modes`, sweeps, studies, fits, benchmarks, the window and the Python package — steps
//! through here, so one rule fixes the number of steps: [`steps_for`].

pub mod analogue_cache;
pub mod closed_loop;
pub mod cores;
pub mod error;
pub mod error_estimate;
mod execute;
pub mod extrapolate;
pub mod halving_rate;
pub mod modes;
pub mod output;
pub mod request;
pub mod shaping;
pub mod step_choice;
pub mod stepper;

pub use analogue_cache::AnalogueCache;
pub use error::RunError;
pub use error_estimate::ErrorEstimate;
pub use modes::{ModesReport, modes_report};
pub use output::RunOutput;
pub use request::{AnalogueSource, Meter, RunRequest, Settle, default_duration_s, steps_for};
pub use shaping::{ShapedCommand, ShapingReport};
