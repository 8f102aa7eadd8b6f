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
    /// Orthographic: the least half-width shown however narrow the view, m (0: none).
    pub min_half_width_m: f32,
}

/// Half the width of the whole rig (the ground plate), m: a preset's front view keeps it in.
const RIG_HALF_WIDTH_M: f32 = 0.27;
/// Vertical field of view of the perspective projection, rad.
const FOV_Y_RAD: f32 = 35.0 * std::f32::consts::PI / 180.0;
/// Room left around a framed box, as a share of its size.
const FRAMING_MARGIN: f32 = 0.06;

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
                min_half_width_m: RIG_HALF_WIDTH_M,
            },
            CameraPreset::Perspective => Self {
                target: MECHANISM_CENTRE,
                yaw_rad: 35f32.to_radians(),
                pitch_rad: 22f32.to_radians(),
                distance_m: 0.62,
                projection: Projection::Perspective,
                min_half_width_m: 0.0,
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
                glam::camera::rh::proj::directx::perspective(FOV_Y_RAD, aspect, 0.01, 10.0)
            }
            Projection::Orthographic => {
                let h = self
                    .distance_m
                    .max(self.min_half_width_m / aspect.max(1e-3));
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

    /// This camera's view direction and projection, moved and zoomed so that the box
    /// `min`…`max` (m) fills a view of `aspect` = width/height, with a small margin.
    pub fn framing(&self, min: Vec3, max: Vec3, aspect: f32) -> Self {
        let aspect = aspect.max(1e-3);
        let centre = 0.5 * (min + max);
        let mut framed = Self {
            target: centre,
            min_half_width_m: 0.0,
            ..*self
        };
        let forward = (framed.target - framed.eye()).normalize_or_zero();
        let right = forward.cross(Vec3::Y).normalize_or(Vec3::X);
        let up = right.cross(forward);
        // Half-extents of the box's projection on the screen's axes and along the view.
        let (mut half_x, mut half_y, mut half_z) = (0.0f32, 0.0f32, 0.0f32);
        for k in 0..8 {
            let corner = Vec3::new(
                if k & 1 == 0 { min.x } else { max.x },
                if k & 2 == 0 { min.y } else { max.y },
                if k & 4 == 0 { min.z } else { max.z },
            ) - centre;
            half_x = half_x.max(corner.dot(right).abs());
            half_y = half_y.max(corner.dot(up).abs());
            half_z = half_z.max(corner.dot(forward).abs());
        }
        let half_height = (half_y.max(half_x / aspect) * (1.0 + FRAMING_MARGIN)).max(1e-3);
        framed.distance_m = match self.projection {
            Projection::Orthographic => half_height,
            Projection::Perspective => half_height / (0.5 * FOV_Y_RAD).tan() + half_z,
        };
        framed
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
