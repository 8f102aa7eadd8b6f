//! Signal analysis shared by every model: identification of the free mode (logarithmic
//! decrement, least-squares fit), harmonic fits of bursts, and run summaries.

pub mod compare;
pub mod harmonic;
pub mod identify;
pub mod lsq;
pub mod measured;
pub mod spectrum;
pub mod summary;

pub use harmonic::{HarmonicFit, fit_harmonic};
pub use identify::{FreeDecay, IdentifyError, fit_free_decay, identify_free_decay, log_decrement};
pub use spectrum::dominant_frequency_hz;
pub use summary::{ResponseSummary, summarize};

/// Signals shared by the analysis tests.
#[cfg(test)]
pub(crate) mod testing {
    /// Deterministic pseudo-random noise in [−1, 1].
    pub(crate) fn noise(i: usize) -> f64 {
        let x = (i as u64)
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((x >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
}
