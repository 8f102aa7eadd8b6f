//! Signal analysis shared by every model: identification of the free mode (logarithmic
//! decrement, least-squares fit), harmonic fits of bursts, and run summaries.

pub mod identify;
pub mod lsq;
pub mod measured;
pub mod summary;

pub use identify::{
    FreeDecay, HarmonicFit, IdentifyError, fit_free_decay, fit_harmonic, identify_free_decay,
    log_decrement,
};
pub use summary::{ResponseSummary, summarize};
