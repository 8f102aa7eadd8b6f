//! Simulates the paper's 2 Hz case and writes every tenth video frame as a PNG into
//! `target/render_sequence/`: `cargo run --release --example render_sequence`.

use acmlab::model::Preset;
use acmlab::render::{Camera, CameraPreset};
use acmlab::run::RunRequest;
use acmlab::sim::SimOptions;
use acmlab::view::{FrameRenderer, Overlays};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let preset = Preset::demonstrator(); // 750 V, 2 Hz, 5 cycles
    // A frame every third of a second.
    let times: Vec<f64> = (0..30).map(|i| i as f64 / 3.0).collect();
    let run = RunRequest::new(&preset, SimOptions::from_preset(&preset), 29.0 / 3.0)
        .snapshots_at(times)
        .run()?;
    let mut frames = FrameRenderer::new(640, 360, 4)?;
    let camera = Camera::preset(CameraPreset::Perspective);
    let dir = std::path::Path::new("target/render_sequence");
    std::fs::create_dir_all(dir)?;
    for (i, snapshot) in run.snapshots.iter().enumerate() {
        let img = frames.frame(
            &preset,
            &run.layout,
            snapshot,
            &[],
            &camera,
            &Overlays::default(),
            true,
        )?;
        img.save(dir.join(format!("frame_{i:03}.png")))?;
    }
    println!(
        "wrote 30 frames to {} on {}",
        dir.display(),
        frames.gpu.adapter_name()
    );
    Ok(())
}
