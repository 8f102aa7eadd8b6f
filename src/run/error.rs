//! Why a run produced no output.

use crate::sim::SimError;

/// Why a run produced no output.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RunError {
    /// The simulation could not be built or settled.
    #[error(transparent)]
    Start(SimError),
    /// The simulation could not be continued (it diverged).
    #[error(transparent)]
    Sim(#[from] SimError),
    /// The shaper of the command could not be made.
    #[error("cannot shape the command: {0}")]
    Shaping(#[from] super::shaping::ShapingError),
    /// The loop could not be closed.
    #[error("cannot close the loop: {0}")]
    Control(#[from] super::closed_loop::ClosedLoopError),
    /// The caller's cancel flag was raised; the run stopped after `at_s` simulated seconds.
    #[error("cancelled at t = {at_s:.3} s")]
    Cancelled {
        /// Simulated time reached, s.
        at_s: f64,
    },
}

impl RunError {
    /// The simulation's error; a cancellation becomes [`SimError::Internal`] (for callers that
    /// raise no cancel flag, where it cannot happen).
    pub fn into_sim(self) -> SimError {
        match self {
            Self::Start(e) | Self::Sim(e) => e,
            other => SimError::Internal(other.to_string()),
        }
    }
}
