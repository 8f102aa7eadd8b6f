//! Frames per second of the frame-sequence path (`acmlab render`): 1280×720, MSAA 4, HUD,
//! rendered and read back, then with PNG encoding on two worker threads.

use std::time::Instant;

use super::BenchError;
use crate::model::Preset;
use crate::render::{Camera, CameraPreset};
use crate::run::RunRequest;
use crate::view::{FrameRenderer, Overlays};

/// Frames of the benchmark (4 s at 30 frames/s).
const FRAMES: usize = 120;

/// What the render benchmark measured.
#[derive(Clone, Debug, PartialEq)]
pub struct RenderBench {
    /// The adapter the frames were drawn on.
    pub adapter: String,
    /// MSAA samples used.
    pub sample_count: u32,
    /// Frames/s of rendering with the HUD and reading back.
    pub render_only: f64,
    /// Frames/s with PNG encoding on two worker threads.
    pub with_png: f64,
}

impl RenderBench {
    /// The book's table (book/src/speed.md).
    pub fn markdown(&self) -> String {
        format!(
            "| path | frames/s |\n|---|---|\n| render + HUD + readback | {:.1} |\n| … + PNG encoding on 2 worker threads | {:.1} |",
            self.render_only, self.with_png
        )
    }
}

/// Measures the frame-sequence path on `preset`'s first 4 s; `on_start(adapter, samples)` is
/// called once the renderer is up.
pub fn bench_render(
    preset: &Preset,
    on_start: &mut dyn FnMut(&str, u32),
) -> Result<RenderBench, BenchError> {
    let times: Vec<f64> = (0..FRAMES).map(|i| i as f64 / 30.0).collect();
    let duration = times.last().copied().unwrap_or(0.0);
    let run = RunRequest::new(
        preset,
        crate::sim::SimOptions::from_preset(preset),
        duration,
    )
    .snapshots_at(times)
    .run()?;
    let snaps = &run.snapshots;
    let mut frames = FrameRenderer::new(1280, 720, 4)?;
    let camera = Camera::preset(CameraPreset::Front);
    let overlays = Overlays::default();
    let adapter = frames.gpu.adapter_name().to_string();
    on_start(&adapter, frames.sample_count());
    let Some(first) = snaps.first() else {
        return Err(BenchError::Command("no frame was simulated".into()));
    };
    // Warm-up (pipeline compilation).
    frames.frame(preset, &run.layout, first, &[], &camera, &overlays, true)?;
    let t = Instant::now();
    for s in snaps {
        frames.frame(preset, &run.layout, s, &[], &camera, &overlays, true)?;
    }
    let render_only = snaps.len() as f64 / t.elapsed().as_secs_f64();
    let dir = tempfile::tempdir()?;
    let (tx, rx) = std::sync::mpsc::sync_channel::<(usize, image::RgbaImage)>(4);
    let rx = std::sync::Arc::new(std::sync::Mutex::new(rx));
    let t = Instant::now();
    let workers: Vec<_> = (0..2)
        .map(|_| {
            let rx = rx.clone();
            let dir = dir.path().to_path_buf();
            std::thread::spawn(move || {
                loop {
                    let job = rx
                        .lock()
                        .map_err(|_| ())
                        .and_then(|g| g.recv().map_err(|_| ()));
                    let Ok((i, img)) = job else { return };
                    let _ = img.save(dir.join(format!("f{i}.png")));
                }
            })
        })
        .collect();
    for (i, s) in snaps.iter().enumerate() {
        let img = frames.frame(preset, &run.layout, s, &[], &camera, &overlays, true)?;
        tx.send((i, img))
            .map_err(|_| BenchError::Command("the PNG workers stopped".into()))?;
    }
    drop(tx);
    for w in workers {
        let _ = w.join();
    }
    let with_png = snaps.len() as f64 / t.elapsed().as_secs_f64();
    Ok(RenderBench {
        adapter,
        sample_count: frames.sample_count(),
        render_only,
        with_png,
    })
}
