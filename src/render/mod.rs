//! wgpu rendering of a simulation state: a 3D scene of the mechanism drawn into any target —
//! an offscreen texture read back to PNG, or the texture the window shows. Knows nothing of
//! egui or winit.

pub mod camera;
pub mod chart;
pub mod frames;
pub mod gpu;
pub mod hud;
pub mod mesh;
pub mod offscreen;
pub mod renderer;
pub mod scene;

pub use camera::{Camera, CameraPreset};
pub use frames::FrameRenderer;
pub use gpu::{Gpu, RenderError};
pub use offscreen::OffscreenTarget;
pub use renderer::Renderer;
pub use scene::{LayerColoring, Overlays, Scene};
