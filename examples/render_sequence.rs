//! Simulates the paper's 2 Hz case and writes every tenth video frame as a PNG into
//! `target/render_sequence/`: `cargo run --release --example render_sequence`.

use acmlab::model::Preset;
use acmlab::render::{Camera, CameraPreset};
use acmlab::sim::Simulation;
use acmlab::view::{FrameRenderer, Overlays};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let preset = Preset::demonstrator(); // 750 V, 2 Hz, 5 cycles
    let mut sim = Simulation::new(&preset)?;
    let mut frames = FrameRenderer::new(640, 360, 4)?;
    let camera = Camera::preset(CameraPreset::Perspective);
    let dir = std::path::Path::new("target/render_sequence");
    std::fs::create_dir_all(dir)?;
    for i in 0..30 {
        sim.run_until(i as f64 / 3.0)?; // a frame every third of a second
        let img = frames.frame(
            &preset,
            sim.layout(),
            &sim.snapshot(),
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
