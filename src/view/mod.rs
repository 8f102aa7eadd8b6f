//! The view layer between the simulation and the renderer: turns a simulation state (a
//! [`crate::sim::Snapshot`] on its [`crate::sim::layout::Layout`]) into a drawable
//! [`crate::render::Scene`] with its HUD, renders frames of it offscreen, and draws the sweep
//! chart. `render` below it knows only meshes, instances, cameras and targets.

pub mod decimate;
pub mod frame_sinks;
pub mod frames;
pub mod line_chart;
pub mod mechanism_scene;
pub mod overlays;
pub mod study_chart;
pub mod sweep_chart;

pub use frames::FrameRenderer;
pub use mechanism_scene::{build_scene, ghost};
pub use overlays::{LayerColoring, Overlays};
