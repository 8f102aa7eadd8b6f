//! Unit meshes: a cube (−½…½), a cylinder along z (radius ½, length 1) and a sphere (radius ½).

use bytemuck::{Pod, Zeroable};
use glam::Vec3;

/// A vertex: position and normal in the mesh frame.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct Vertex {
    /// Position.
    pub pos: [f32; 3],
    /// Outward normal.
    pub normal: [f32; 3],
}

/// Which unit mesh an instance uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum MeshKind {
    /// Unit cube.
    Cube,
    /// Cylinder along z.
    Cylinder,
    /// Sphere.
    Sphere,
}

impl MeshKind {
    /// All meshes, in buffer order.
    pub const ALL: [MeshKind; 3] = [MeshKind::Cube, MeshKind::Cylinder, MeshKind::Sphere];
}

/// Vertices and indices of a mesh.
pub struct MeshData {
    /// Vertices.
    pub vertices: Vec<Vertex>,
    /// Triangle list indices.
    pub indices: Vec<u32>,
}

/// The unit cube.
pub fn cube() -> MeshData {
    let faces: [([f32; 3], [f32; 3], [f32; 3]); 6] = [
        ([1., 0., 0.], [0., 1., 0.], [0., 0., 1.]),
        ([-1., 0., 0.], [0., 0., 1.], [0., 1., 0.]),
        ([0., 1., 0.], [0., 0., 1.], [1., 0., 0.]),
        ([0., -1., 0.], [1., 0., 0.], [0., 0., 1.]),
        ([0., 0., 1.], [1., 0., 0.], [0., 1., 0.]),
        ([0., 0., -1.], [0., 1., 0.], [1., 0., 0.]),
    ];
    let mut vertices = Vec::new();
    let mut indices = Vec::new();
    for (n, u, w) in faces {
        let (n3, u3, w3) = (Vec3::from(n), Vec3::from(u), Vec3::from(w));
        let base = vertices.len() as u32;
        for (su, sw) in [(-1., -1.), (1., -1.), (1., 1.), (-1., 1.)] {
            let p = (n3 + u3 * su + w3 * sw) * 0.5;
            vertices.push(Vertex {
                pos: p.into(),
                normal: n,
            });
        }
        indices.extend_from_slice(&[base, base + 1, base + 2, base, base + 2, base + 3]);
    }
    MeshData { vertices, indices }
}

/// A cylinder along z with `segments` facets.
pub fn cylinder(segments: u32) -> MeshData {
    let mut vertices = Vec::new();
    let mut indices = Vec::new();
    for i in 0..=segments {
        let a = i as f32 / segments as f32 * std::f32::consts::TAU;
        let (x, y) = (0.5 * a.cos(), 0.5 * a.sin());
        vertices.push(Vertex {
            pos: [x, y, -0.5],
            normal: [a.cos(), a.sin(), 0.0],
        });
        vertices.push(Vertex {
            pos: [x, y, 0.5],
            normal: [a.cos(), a.sin(), 0.0],
        });
    }
    for i in 0..segments {
        let b = 2 * i;
        indices.extend_from_slice(&[b, b + 2, b + 1, b + 1, b + 2, b + 3]);
    }
    for (z, nz) in [(-0.5f32, -1.0f32), (0.5, 1.0)] {
        let centre = vertices.len() as u32;
        vertices.push(Vertex {
            pos: [0.0, 0.0, z],
            normal: [0.0, 0.0, nz],
        });
        for i in 0..=segments {
            let a = i as f32 / segments as f32 * std::f32::consts::TAU;
            vertices.push(Vertex {
                pos: [0.5 * a.cos(), 0.5 * a.sin(), z],
                normal: [0.0, 0.0, nz],
            });
        }
        for i in 0..segments {
            let (p, q) = (centre + 1 + i, centre + 2 + i);
            if nz > 0.0 {
                indices.extend_from_slice(&[centre, p, q]);
            } else {
                indices.extend_from_slice(&[centre, q, p]);
            }
        }
    }
    MeshData { vertices, indices }
}

/// A UV sphere.
pub fn sphere(rings: u32, segments: u32) -> MeshData {
    let mut vertices = Vec::new();
    let mut indices = Vec::new();
    for r in 0..=rings {
        let theta = r as f32 / rings as f32 * std::f32::consts::PI;
        for s in 0..=segments {
            let phi = s as f32 / segments as f32 * std::f32::consts::TAU;
            let n = Vec3::new(
                theta.sin() * phi.cos(),
                theta.cos(),
                theta.sin() * phi.sin(),
            );
            vertices.push(Vertex {
                pos: (n * 0.5).into(),
                normal: n.into(),
            });
        }
    }
    let w = segments + 1;
    for r in 0..rings {
        for s in 0..segments {
            let a = r * w + s;
            indices.extend_from_slice(&[a, a + 1, a + w, a + 1, a + w + 1, a + w]);
        }
    }
    MeshData { vertices, indices }
}
