//! The thermal bimorph in the multibody model: rigs that check what a temperature does to the
//! built cells against the closed forms of [`crate::model::thermal`].

pub mod free_cell;

pub use free_cell::free_cell_curvature_per_m;
