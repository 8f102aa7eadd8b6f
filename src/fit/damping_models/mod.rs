//! The comparison the paper's outlook asks for (Sec. 8): which damping law explains a
//! recording. Each candidate — the paper's viscous grade, Rayleigh (α·M + β·K), a constant loss
//! factor η, the viscous grade with Coulomb friction in the bearing — is fitted to the same
//! recordings with its own damping keys freed (on top of any keys the user frees), and the
//! fits are ranked by an information criterion: n·ln(RSS/n) + 2k (AIC) and + k·ln n (BIC), k
//! the parameters estimated (the nuisances included), RSS the sum of squared residuals, °².

mod candidates;
mod ranking;

pub use candidates::{Candidate, candidate_keys};
pub use ranking::{CandidateFit, Ranking, compare, ranking_json};
