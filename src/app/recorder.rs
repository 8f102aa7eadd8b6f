//! Record: the 3D view with its HUD line — or the whole window, panels and plots included —
//! recorded to an MP4 (ffmpeg) or an animated GIF while the run plays, through the same streamed sinks as `acmlab render` (a few frames in flight,
//! so a clip of any length needs the same memory). Frames are taken at fixed steps of playback
//! time — `speed / rate` simulated seconds apart — so the clip plays smoothly at the speed the
//! run was watched, however fast the window itself draws.

use std::path::{Path, PathBuf};

use crate::io::AtomicFile;
use crate::render::{Camera, Gpu, Scene};
use crate::view::FrameRenderer;
use crate::view::frame_sinks::{FrameSinks, which_ffmpeg};

/// Frames per second of a clip.
pub const DEFAULT_RATE_HZ: f64 = 25.0;
/// Widest frame of an MP4 / a GIF, px (a GIF's encoder is slow and its files large).
const MAX_WIDTH_MP4: u32 = 1280;
const MAX_WIDTH_GIF: u32 = 640;

/// The container of a clip, from its file name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ClipFormat {
    /// H.264 in MP4, through ffmpeg.
    Mp4,
    /// Animated GIF.
    Gif,
}

impl ClipFormat {
    /// The format a file name asks for (`.mp4` or `.gif`), or why it cannot be recorded.
    pub fn of(path: &Path) -> Result<Self, String> {
        match path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .as_deref()
        {
            Some("mp4") => {
                if which_ffmpeg().is_none() {
                    return Err(
                        "an MP4 needs ffmpeg (apt-get install ffmpeg); record a .gif instead"
                            .into(),
                    );
                }
                Ok(Self::Mp4)
            }
            Some("gif") => Ok(Self::Gif),
            _ => Err(format!(
                "{}: a clip is recorded as .mp4 or .gif",
                path.display()
            )),
        }
    }

    /// A default clip name in the working folder: MP4 where ffmpeg exists, else GIF.
    pub fn default_path() -> PathBuf {
        let stamp = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_secs());
        let ext = if which_ffmpeg().is_some() {
            "mp4"
        } else {
            "gif"
        };
        PathBuf::from(format!("acmlab-clip-{stamp}.{ext}"))
    }
}

/// The frame size of a clip of a view of `view_px` (w, h) pixels: the view's aspect, at most
/// the format's width, even sides (H.264 wants them).
pub fn clip_size(view_px: (u32, u32), format: ClipFormat) -> (u32, u32) {
    let max_w = match format {
        ClipFormat::Mp4 => MAX_WIDTH_MP4,
        ClipFormat::Gif => MAX_WIDTH_GIF,
    };
    let (w, h) = (view_px.0.max(16) as f64, view_px.1.max(16) as f64);
    let scale = (f64::from(max_w) / w).min(1.0);
    let even = |v: f64| ((v * scale / 2.0).round() as u32 * 2).max(16);
    (even(w), even(h))
}

/// What a clip shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ClipSource {
    /// The 3D view with its HUD line, rendered offscreen for the clip.
    #[default]
    View,
    /// The whole window as drawn (screenshots of each due frame).
    Window,
}

/// Which playback times are due as frames: one every `speed / rate` simulated seconds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameClock {
    /// Frames per second of the clip.
    pub rate_hz: f64,
    /// Playback time of the next frame, s.
    pub next_s: f64,
}

impl FrameClock {
    /// A clock whose first frame is at playback time `t_s`.
    pub fn starting_at(t_s: f64, rate_hz: f64) -> Self {
        Self {
            rate_hz,
            next_s: t_s,
        }
    }

    /// The frames due now that playback has reached `t_s` at `speed` (simulated s per real s).
    /// A jump backwards (reset, scrubbing) restarts the clock there.
    pub fn due(&mut self, t_s: f64, speed: f64) -> Vec<f64> {
        let step = speed.max(1e-6) / self.rate_hz;
        if t_s < self.next_s - 2.0 * step {
            self.next_s = t_s;
        }
        let mut out = Vec::new();
        while self.next_s <= t_s + 1e-9 && out.len() < 1000 {
            out.push(self.next_s);
            self.next_s += step;
        }
        out
    }
}

/// A clip being recorded.
pub struct Recorder {
    path: PathBuf,
    source: ClipSource,
    size: (u32, u32),
    /// The 3D view's offscreen renderer (a clip of the view only).
    frames: Option<FrameRenderer>,
    sinks: FrameSinks,
    clock: FrameClock,
    count: usize,
    /// Playback times of the first and the last frame, s.
    span_s: Option<(f64, f64)>,
}

impl Recorder {
    /// Starts recording to `path` (.mp4 or .gif) frames of the shape of a `view_px` view,
    /// at playback time `t_s`, on `gpu`. Fails at once if the file cannot be written.
    pub fn start(gpu: Gpu, path: &Path, view_px: (u32, u32), t_s: f64) -> Result<Self, String> {
        Self::start_of(ClipSource::View, gpu, path, view_px, t_s)
    }

    /// [`Recorder::start`] of `source`; for the whole window `view_px` is the window's size.
    pub fn start_of(
        source: ClipSource,
        gpu: Gpu,
        path: &Path,
        view_px: (u32, u32),
        t_s: f64,
    ) -> Result<Self, String> {
        let format = ClipFormat::of(path)?;
        let size = clip_size(view_px, format);
        // A software rasteriser records at 2× MSAA: at 4× the window drops to a few frames/s.
        let software = gpu.adapter.get_info().device_type == wgpu::DeviceType::Cpu;
        // A whole-window clip takes the window's own pictures: no offscreen renderer.
        let frames = (source == ClipSource::View)
            .then(|| FrameRenderer::with_gpu(gpu, size.0, size.1, if software { 2 } else { 4 }));
        let sinks = match format {
            ClipFormat::Gif => {
                let file = AtomicFile::create(path).map_err(|e| e.to_string())?;
                FrameSinks::open(None, Some(file), None, size, DEFAULT_RATE_HZ)
            }
            ClipFormat::Mp4 => {
                // Fail now, not after the recording, when the folder is not writable.
                drop(AtomicFile::create(path).map_err(|e| e.to_string())?);
                FrameSinks::open(None, None, Some(path.to_path_buf()), size, DEFAULT_RATE_HZ)
            }
        };
        Ok(Self {
            path: path.to_path_buf(),
            source,
            size,
            frames,
            sinks,
            clock: FrameClock::starting_at(t_s, DEFAULT_RATE_HZ),
            count: 0,
            span_s: None,
        })
    }

    /// The playback times to record now that playback is at `t_s` at `speed`.
    pub fn due(&mut self, t_s: f64, speed: f64) -> Vec<f64> {
        self.clock.due(t_s, speed)
    }

    /// Records one frame of `scene` (the run at playback time `t_s`) seen by `camera`, with
    /// its HUD line.
    pub fn push(&mut self, t_s: f64, scene: &Scene, camera: &Camera) -> Result<(), String> {
        let frames = self
            .frames
            .as_mut()
            .ok_or("a whole-window clip records the window's pictures")?;
        let img = frames
            .scene_frame(scene, camera, true)
            .map_err(|e| e.to_string())?;
        self.append(t_s, img)
    }

    /// Hands the frame of playback time `t_s` to the encoders.
    fn append(&mut self, t_s: f64, img: image::RgbaImage) -> Result<(), String> {
        self.sinks
            .push(self.count, img)
            .map_err(|e| format!("recording {}: {e}", self.path.display()))?;
        self.count += 1;
        self.span_s = Some(self.span_s.map_or((t_s, t_s), |(first, _)| (first, t_s)));
        Ok(())
    }

    /// What the clip shows.
    pub fn source(&self) -> ClipSource {
        self.source
    }

    /// Records one frame that is a picture of the whole window (the run at playback time
    /// `t_s`), scaled to the clip's size if the window has another.
    pub fn push_image(&mut self, t_s: f64, img: image::RgbaImage) -> Result<(), String> {
        let (w, h) = self.size;
        let img = if img.dimensions() == (w, h) {
            img
        } else {
            image::imageops::resize(&img, w, h, image::imageops::FilterType::Triangle)
        };
        self.append(t_s, img)
    }

    /// Frames recorded so far.
    pub fn frame_count(&self) -> usize {
        self.count
    }

    /// The clip's file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Length of the clip so far, s.
    pub fn duration_s(&self) -> f64 {
        self.count as f64 / self.clock.rate_hz
    }

    /// What [`Recorder::finish`] will say it wrote, in the window's language (the line
    /// `finish` returns stays English: scripts read it from standard output).
    pub fn summary_text(&self) -> String {
        use crate::i18n::{num, shortest, tr_args};
        let (first, last) = self.span_s.unwrap_or((0.0, 0.0));
        tr_args(
            "record-done",
            &[
                ("frames", self.count.to_string()),
                ("seconds", num(self.duration_s(), 2)),
                ("rate", shortest(self.clock.rate_hz)),
                ("first", num(first, 3)),
                ("last", num(last, 3)),
                ("path", self.path.display().to_string()),
            ],
        )
    }

    /// Closes the clip: waits for the encoder and moves the file into place. Returns the line
    /// that says what was written.
    pub fn finish(self) -> Result<String, String> {
        let (count, rate, path) = (self.count, self.clock.rate_hz, self.path.clone());
        let (first, last) = self.span_s.unwrap_or((0.0, 0.0));
        self.sinks
            .finish()
            .map_err(|e| format!("recording {}: {e}", path.display()))?;
        Ok(format!(
            "recorded {count} frames ({:.2} s at {rate} frames/s; playback {first:.3} … {last:.3} s) to {}",
            count as f64 / rate,
            path.display()
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_clock_gives_one_frame_per_step_of_playback_time() {
        let mut c = FrameClock::starting_at(1.0, 25.0);
        // At a quarter speed a frame is 0.01 s of playback apart.
        assert_eq!(c.due(1.0, 0.25).len(), 1);
        assert_eq!(c.due(1.095, 0.25).len(), 9);
        assert!(c.due(1.099, 0.25).is_empty());
        // A jump back (reset) starts again there.
        assert_eq!(c.due(0.0, 0.25), vec![0.0]);
    }

    #[test]
    fn clip_sizes_keep_the_aspect_and_are_even() {
        assert_eq!(clip_size((1001, 703), ClipFormat::Mp4), (1002, 704));
        let (w, h) = clip_size((2000, 1000), ClipFormat::Gif);
        assert_eq!((w, h), (640, 320));
    }
}
