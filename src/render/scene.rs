//! A scene to draw: instanced unit meshes with transforms and colours, plus the text lines and
//! colour legend shown beside it. Everything in metres; colours linear RGB.

use glam::Mat4;

use super::mesh::MeshKind;

/// One drawn object.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Instance {
    /// Unit mesh.
    pub mesh: MeshKind,
    /// Mesh → world transform.
    pub model: Mat4,
    /// Linear RGBA.
    pub color: [f32; 4],
}

/// A colour legend to draw beside the scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Legend {
    /// Title with unit.
    pub title: String,
    /// Value at the low end and its colour.
    pub low: (f64, [f32; 4]),
    /// Value at the high end and its colour.
    pub high: (f64, [f32; 4]),
}

/// The scene: instances plus what the HUD shows.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scene {
    /// Objects to draw.
    pub instances: Vec<Instance>,
    /// Text lines of the HUD band.
    pub hud: Vec<String>,
    /// Legend of the layer colouring, if any.
    pub legend: Option<Legend>,
}
