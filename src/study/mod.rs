//! Design studies: many runs of the mechanism across varied preset keys — a full grid, a
//! seeded Latin hypercube or Sobol sample, or Morris trajectories for screening — each reduced
//! to one row of named results; run on every core, sharded deterministically across machines,
//! resumed after a pre-emption, merged, and screened for sensitivity (Morris μ*, σ).
//!
//! Above `sim` (it builds and steps simulations) and below `cli`, which only parses flags and
//! writes files.

pub mod design;
pub mod factor;
pub mod morris;
pub mod outcome;
pub mod parquet_table;
pub mod rows;
pub mod runner;
pub mod session;
pub mod shard;
pub mod sobol;
pub mod sobol_table;
pub mod table;
pub mod task;
pub mod whole;

pub use design::{Design, DesignError};
pub use factor::{Factor, Level, Levels};
pub use outcome::{OUTPUTS, PointOutcome, StudyBase};
pub use runner::run_points;
pub use shard::Shard;
