//! Where rendered frames go, streamed with bounded memory: numbered PNGs (encoded on two worker
//! threads), an animated GIF (encoded frame by frame on its own thread) and an MP4 (raw frames
//! piped into ffmpeg's stdin). Each queue holds at most a few frames, so a run of any length
//! needs the same memory.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::mpsc::{self, Receiver, SyncSender};
use std::thread::JoinHandle;

use acmlab::io::AtomicFile;
use anyhow::{Context, anyhow};

/// Frames waiting in each queue at most.
const QUEUE: usize = 3;

type Worker = JoinHandle<anyhow::Result<()>>;
/// The PNG queue and its encoder threads.
type PngSink = (SyncSender<(usize, image::RgbaImage)>, Vec<Worker>);

/// The open sinks of one frame sequence.
pub struct FrameSinks {
    png: Option<PngSink>,
    gif: Option<(
        SyncSender<image::RgbaImage>,
        JoinHandle<anyhow::Result<AtomicFile>>,
    )>,
    mp4: Option<(SyncSender<image::RgbaImage>, Worker)>,
}

/// Writes `img` as a PNG atomically.
pub fn write_png(path: &Path, img: &image::RgbaImage) -> anyhow::Result<()> {
    let mut file = AtomicFile::create(path)?;
    let encoder = image::codecs::png::PngEncoder::new_with_quality(
        &mut file,
        image::codecs::png::CompressionType::Fast,
        image::codecs::png::FilterType::Adaptive,
    );
    image::ImageEncoder::write_image(
        encoder,
        img.as_raw(),
        img.width(),
        img.height(),
        image::ExtendedColorType::Rgba8,
    )
    .with_context(|| format!("cannot encode {}", path.display()))?;
    file.commit()?;
    Ok(())
}

/// Whether ffmpeg is on PATH.
pub fn which_ffmpeg() -> Option<PathBuf> {
    std::env::var_os("PATH").and_then(|paths| {
        std::env::split_paths(&paths)
            .map(|p| p.join("ffmpeg"))
            .find(|p| p.is_file())
    })
}

fn png_workers(dir: PathBuf) -> PngSink {
    let (tx, rx) = mpsc::sync_channel::<(usize, image::RgbaImage)>(QUEUE);
    let rx = std::sync::Arc::new(std::sync::Mutex::new(rx));
    let workers = (0..2)
        .map(|_| {
            let rx = rx.clone();
            let dir = dir.clone();
            std::thread::spawn(move || -> anyhow::Result<()> {
                loop {
                    let job = match rx.lock() {
                        Ok(guard) => guard.recv(),
                        Err(_) => return Err(anyhow!("encoder queue poisoned")),
                    };
                    let Ok((index, image)) = job else {
                        return Ok(());
                    };
                    write_png(&dir.join(format!("frame_{index:05}.png")), &image)?;
                }
            })
        })
        .collect();
    (tx, workers)
}

fn gif_writer(
    mut file: AtomicFile,
    rx: Receiver<image::RgbaImage>,
    fps: f64,
) -> anyhow::Result<AtomicFile> {
    let delay = (100.0 / fps).round().max(1.0) as u16;
    let Ok(first) = rx.recv() else {
        return Ok(file);
    };
    let (w, h) = (first.width() as u16, first.height() as u16);
    {
        let mut encoder = gif::Encoder::new(&mut file, w, h, &[]).context("gif")?;
        encoder.set_repeat(gif::Repeat::Infinite).context("gif")?;
        for img in std::iter::once(first).chain(rx) {
            let mut rgba = img.into_raw();
            let mut frame = gif::Frame::from_rgba_speed(w, h, &mut rgba, 20);
            frame.delay = delay;
            encoder.write_frame(&frame).context("gif frame")?;
        }
    }
    Ok(file)
}

fn mp4_writer(
    mp4: PathBuf,
    rx: Receiver<image::RgbaImage>,
    (width, height): (u32, u32),
    fps: f64,
) -> anyhow::Result<()> {
    let parent = mp4
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."))
        .to_path_buf();
    let temp = tempfile::Builder::new()
        .prefix(".acmlab-")
        .suffix(".mp4")
        .tempfile_in(&parent)?;
    let mut child = std::process::Command::new("ffmpeg")
        .args([
            "-loglevel",
            "error",
            "-y",
            "-f",
            "rawvideo",
            "-pix_fmt",
            "rgba",
        ])
        .args([
            "-s",
            &format!("{width}x{height}"),
            "-framerate",
            &fps.to_string(),
        ])
        .args([
            "-i",
            "-",
            "-pix_fmt",
            "yuv420p",
            "-vf",
            "pad=ceil(iw/2)*2:ceil(ih/2)*2",
        ])
        .args(["-f", "mp4"])
        .arg(temp.path())
        .stdin(std::process::Stdio::piped())
        .spawn()
        .context("cannot run ffmpeg")?;
    let mut stdin = child
        .stdin
        .take()
        .ok_or_else(|| anyhow!("no stdin for ffmpeg"))?;
    for img in rx {
        stdin
            .write_all(img.as_raw())
            .context("ffmpeg stopped reading frames")?;
    }
    drop(stdin);
    let status = child.wait().context("ffmpeg")?;
    if !status.success() {
        return Err(anyhow!("ffmpeg failed ({status})"));
    }
    temp.persist(&mp4)
        .map_err(|e| anyhow!("cannot write {}: {}", mp4.display(), e.error))?;
    acmlab::io::make_readable(&mp4);
    Ok(())
}

impl FrameSinks {
    /// Opens the sinks: PNG frames into `dir`, a GIF into `gif`, an MP4 at `mp4`
    /// (frames of `size` px at `fps`).
    pub fn open(
        dir: Option<PathBuf>,
        gif: Option<AtomicFile>,
        mp4: Option<PathBuf>,
        size: (u32, u32),
        fps: f64,
    ) -> Self {
        let png = dir.map(png_workers);
        let gif = gif.map(|file| {
            let (tx, rx) = mpsc::sync_channel(QUEUE);
            (tx, std::thread::spawn(move || gif_writer(file, rx, fps)))
        });
        let mp4 = mp4.map(|path| {
            let (tx, rx) = mpsc::sync_channel(QUEUE);
            (
                tx,
                std::thread::spawn(move || mp4_writer(path, rx, size, fps)),
            )
        });
        Self { png, gif, mp4 }
    }

    /// Hands frame `index` to every sink (blocks while their queues are full).
    pub fn push(&mut self, index: usize, img: image::RgbaImage) -> anyhow::Result<()> {
        let closed = || anyhow!("an encoder stopped early");
        if let Some((tx, _)) = &self.gif {
            tx.send(img.clone()).map_err(|_| closed())?;
        }
        if let Some((tx, _)) = &self.mp4 {
            tx.send(img.clone()).map_err(|_| closed())?;
        }
        if let Some((tx, _)) = &self.png {
            tx.send((index, img)).map_err(|_| closed())?;
        }
        Ok(())
    }

    /// Closes the queues, waits for the encoders, commits the GIF; the first error wins.
    pub fn finish(self) -> anyhow::Result<()> {
        let joined = |h: Worker| {
            h.join()
                .map_err(|_| anyhow!("an encoder thread panicked"))?
        };
        if let Some((tx, workers)) = self.png {
            drop(tx);
            for w in workers {
                joined(w)?;
            }
        }
        if let Some((tx, h)) = self.gif {
            drop(tx);
            let file = h
                .join()
                .map_err(|_| anyhow!("the GIF encoder panicked"))??;
            file.commit()?;
        }
        if let Some((tx, h)) = self.mp4 {
            drop(tx);
            joined(h)?;
        }
        Ok(())
    }
}
