//! Variance-based sensitivity: Sobol indices from Saltelli's sampling scheme — the first-order
//! S1 (Saltelli 2010), the total ST (Jansen 1999) and the second-order S2 (Saltelli 2002) of
//! each input, with bootstrap confidence half-widths, laid out and estimated as SALib's
//! `saltelli.sample` / `sobol.analyze` do, so that a user can check one against the other.

mod indices;
mod sample;

pub use indices::{SobolError, SobolIndices, sobol_indices};
pub use sample::{saltelli_rows, saltelli_sample};
