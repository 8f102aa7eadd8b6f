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
    /// The box a camera frames to show what matters (corners min, max), m; `None`: all instances.
    pub focus: Option<(glam::Vec3, glam::Vec3)>,
}

impl Scene {
    /// The box a camera should frame (min, max corners), m: `focus`, else every instance.
    pub fn framing_box(&self) -> Option<(glam::Vec3, glam::Vec3)> {
        self.focus.or_else(|| bounds(&self.instances))
    }
}

/// The axis-aligned box around `instances` (their unit meshes fit in −½…½), m.
pub fn bounds(instances: &[Instance]) -> Option<(glam::Vec3, glam::Vec3)> {
    let corners = |i: &Instance| {
        let model = i.model;
        (0..8).map(move |k| {
            let c = glam::Vec3::new(
                if k & 1 == 0 { -0.5 } else { 0.5 },
                if k & 2 == 0 { -0.5 } else { 0.5 },
                if k & 4 == 0 { -0.5 } else { 0.5 },
            );
            model.transform_point3(c)
        })
    };
    instances.iter().flat_map(corners).fold(None, |b, p| {
        Some(match b {
            None => (p, p),
            Some((lo, hi)) => (lo.min(p), hi.max(p)),
        })
    })
}
