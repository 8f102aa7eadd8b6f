//! Camera: orbit, pan and zoom about a target, orthographic "front" view (the kinematic
//! scheme of the paper's Fig. 1) or a perspective view (Fig. 6).

use glam::{Mat4, Vec3};

/// Projection of a camera.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Projection {
    /// Parallel projection; `distance_m` sets the visible half-height.
    Orthographic,
    /// Perspective with a 35° vertical field of view.
    Perspective,
}

/// Named camera presets.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum CameraPreset {
    /// Side view along the bearing axis, orthographic.
    #[default]
    Front,
    /// Three-quarter perspective view.
    Perspective,
}

impl std::str::FromStr for CameraPreset {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "front" => Ok(Self::Front),
            "perspective" => Ok(Self::Perspective),
            _ => Err(format!(
                "unknown camera '{s}' (allowed: front, perspective)"
            )),
        }
    }
}

/// An orbit camera in world metres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// Point looked at, m.
    pub target: Vec3,
    /// Rotation about the vertical axis, rad (0 = looking along −z).
    pub yaw_rad: f32,
    /// Elevation, rad.
    pub pitch_rad: f32,
    /// Distance from the target (orthographic: half the visible height), m.
    pub distance_m: f32,
    /// Projection.
    pub projection: Projection,
}

/// Centre of the mechanism for framing, m.
pub const MECHANISM_CENTRE: Vec3 = Vec3::new(0.03, -0.05, 0.0);

impl Camera {
    /// A preset view of the mechanism.
    pub fn preset(p: CameraPreset) -> Self {
        match p {
            CameraPreset::Front => Self {
                target: MECHANISM_CENTRE,
                yaw_rad: 0.0,
                pitch_rad: 0.0,
                distance_m: 0.16,
                projection: Projection::Orthographic,
            },
            CameraPreset::Perspective => Self {
                target: MECHANISM_CENTRE,
                yaw_rad: 35f32.to_radians(),
                pitch_rad: 22f32.to_radians(),
                distance_m: 0.62,
                projection: Projection::Perspective,
            },
        }
    }

    /// Eye position, m.
    pub fn eye(&self) -> Vec3 {
        let d = match self.projection {
            Projection::Orthographic => 1.0,
            Projection::Perspective => self.distance_m,
        };
        let dir = Vec3::new(
            self.pitch_rad.cos() * self.yaw_rad.sin(),
            self.pitch_rad.sin(),
            self.pitch_rad.cos() * self.yaw_rad.cos(),
        );
        self.target + dir * d
    }

    /// World → clip transform for a viewport of `aspect` = width/height (wgpu NDC, z in 0…1).
    pub fn view_proj(&self, aspect: f32) -> Mat4 {
        let view = glam::camera::rh::view::look_at_mat4(self.eye(), self.target, Vec3::Y);
        let proj = match self.projection {
            Projection::Perspective => {
                glam::camera::rh::proj::directx::perspective(35f32.to_radians(), aspect, 0.01, 10.0)
            }
            Projection::Orthographic => {
                // Keep the whole rig (about 0.52 m wide) in a narrow viewport.
                let h = self.distance_m.max(0.27 / aspect.max(1e-3));
                glam::camera::rh::proj::directx::orthographic(
                    -h * aspect,
                    h * aspect,
                    -h,
                    h,
                    0.01,
                    3.0,
                )
            }
        };
        proj * view
    }

    /// Orbits by the given angles, rad.
    pub fn orbit(&mut self, d_yaw: f32, d_pitch: f32) {
        self.yaw_rad += d_yaw;
        self.pitch_rad = (self.pitch_rad + d_pitch).clamp(-1.5, 1.5);
    }

    /// Pans by a fraction of the view height (x right, y up on screen).
    pub fn pan(&mut self, dx: f32, dy: f32) {
        let forward = (self.target - self.eye()).normalize_or_zero();
        let right = forward.cross(Vec3::Y).normalize_or_zero();
        let up = right.cross(forward);
        let scale = match self.projection {
            Projection::Orthographic => 2.0 * self.distance_m,
            Projection::Perspective => self.distance_m * 0.63,
        };
        self.target += (-right * dx + up * dy) * scale;
    }

    /// Zooms by a factor (> 1 moves closer).
    pub fn zoom(&mut self, factor: f32) {
        if factor.is_finite() && factor > 0.0 {
            self.distance_m = (self.distance_m / factor).clamp(0.01, 5.0);
        }
    }
}
