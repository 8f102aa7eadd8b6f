//! wgpu rendering: instanced meshes with lights and shadows drawn into any target — an offscreen
//! texture read back to PNG, or the texture the window shows — and the HUD band. Knows no
//! domain types (the view layer turns a simulation state into a scene), nor egui or winit.

pub mod camera;
pub mod gpu;
pub mod hud;
pub mod mesh;
pub mod offscreen;
pub mod renderer;
pub mod scene;

pub use camera::{Camera, CameraPreset};
pub use gpu::{Gpu, RenderError};
pub use offscreen::OffscreenTarget;
pub use renderer::Renderer;
pub use scene::{Instance, Legend, Scene};
