//! One rendered frame of a run at a simulated time — the run layer's snapshot and the flap's
//! recent path, drawn by the view layer on a headless GPU (Mesa's software rasteriser where
//! there is none): what `acmlab render --still` writes and the Python package's `render()`
//! returns.

use std::sync::atomic::AtomicBool;

use crate::model::Preset;
use crate::render::offscreen::MAX_SIDE;
use crate::render::{Camera, CameraPreset};
use crate::run::{RunError, RunRequest};
use crate::sim::{SimOptions, Simulation};
use crate::view::{FrameRenderer, Overlays};

/// How a still is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StillView {
    /// Width, px (16 … 8192).
    pub width: u32,
    /// Height, px (16 … 8192; width × height at most 4096²).
    pub height: u32,
    /// The camera.
    pub camera: CameraPreset,
    /// Multisampling: 1, 2, 4 or 8 (capped by the adapter).
    pub msaa: u32,
    /// Springs, layer colouring, trace, exaggeration (1 … 1e5).
    pub overlays: Overlays,
    /// The HUD band.
    pub hud: bool,
}

impl Default for StillView {
    fn default() -> Self {
        Self {
            width: 1280,
            height: 720,
            camera: CameraPreset::Front,
            msaa: 4,
            overlays: Overlays::default(),
            hud: true,
        }
    }
}

impl StillView {
    /// Checks the size, sampling and exaggeration; one line naming the setting otherwise
    /// (`names` are the front end's names of width, height, msaa, exaggeration).
    pub fn check(&self, names: [&str; 4]) -> Result<(), String> {
        for (name, v) in [(names[0], self.width), (names[1], self.height)] {
            if !(16..=MAX_SIDE).contains(&v) {
                return Err(format!("{name} = {v}: must be within 16 … {MAX_SIDE} px"));
            }
        }
        if u64::from(self.width) * u64::from(self.height) > 4096 * 4096 {
            return Err(format!(
                "{}×{} px is more than 4096×4096 px",
                self.width, self.height
            ));
        }
        let e = f64::from(self.overlays.exaggeration);
        if !(e.is_finite() && (1.0..=1e5).contains(&e)) {
            return Err(format!("{} = {e}: must be within 1 … 100000", names[3]));
        }
        if !matches!(self.msaa, 1 | 2 | 4 | 8) {
            return Err(format!("{} = {}: allowed 1, 2, 4, 8", names[2], self.msaa));
        }
        Ok(())
    }
}

/// A rendered still.
#[derive(Clone, Debug)]
pub struct Still {
    /// The frame, RGBA.
    pub image: image::RgbaImage,
    /// Flap angle at the still's time, °.
    pub flap_deg: f64,
    /// The adapter that drew it.
    pub adapter: String,
    /// Samples per pixel used.
    pub msaa: u32,
    /// The step the run took (chosen by the preset's tolerance unless it fixes one), s.
    pub time_step_s: f64,
}

/// Why a still could not be made.
#[derive(Debug, thiserror::Error)]
pub enum StillError {
    /// The run failed or was cancelled.
    #[error(transparent)]
    Run(#[from] RunError),
    /// No GPU (not even a software one) or a device error.
    #[error("{0}")]
    Render(String),
}

/// Simulates `preset` with `options` up to `time_s` (the step chosen by the preset's
/// tolerance, as `simulate`) and draws the mechanism there, with the flap's path over the
/// last 2000 steps.
pub fn render_still(
    preset: &Preset,
    options: SimOptions,
    time_s: f64,
    view: &StillView,
    cancel: Option<&AtomicBool>,
) -> Result<Still, StillError> {
    let mut trace = Vec::new();
    let mut observe = |steps: u64, sim: &Simulation| {
        if steps == 0 {
            trace.clear(); // a tolerance's next attempt
        } else {
            trace.push(sim.flap_angle_rad());
        }
    };
    let mut request = RunRequest::new(preset, options, time_s)
        .preset_tolerance()
        .snapshots_at(vec![time_s])
        .observe(&mut observe);
    if let Some(flag) = cancel {
        request = request.cancel(flag);
    }
    let mut run = request.run()?;
    let snap = run
        .snapshots
        .pop()
        .ok_or_else(|| StillError::Render(format!("no snapshot at t = {time_s} s")))?;
    let keep = trace.len().saturating_sub(2000);
    let trace: Vec<f64> = trace[keep..].iter().step_by(20).copied().collect();
    let render = |e: crate::render::gpu::RenderError| StillError::Render(e.to_string());
    let mut frames = FrameRenderer::new(view.width, view.height, view.msaa).map_err(render)?;
    let image = frames
        .frame(
            preset,
            &run.layout,
            &snap,
            &trace,
            &Camera::preset(view.camera),
            &view.overlays,
            view.hud,
        )
        .map_err(render)?;
    Ok(Still {
        image,
        flap_deg: snap.flap_angle_rad.to_degrees(),
        adapter: frames.gpu.adapter_name(),
        msaa: frames.sample_count(),
        time_step_s: run.options.time_step_s,
    })
}
