//! Where rendered frames go, streamed with bounded memory: numbered PNGs (encoded on two worker
//! threads), an animated GIF (encoded frame by frame on its own thread) and an MP4 (raw frames
//! piped into ffmpeg's stdin). Each queue holds at most a few frames, so a run of any length
//! needs the same memory.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::mpsc::{self, Receiver, SyncSender};
use std::thread::JoinHandle;

use crate::io::{AtomicFile, OutputError};

/// A frame sink failed: an encoder, ffmpeg, or the file it writes. One line, for the user.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct SinkError(pub String);

impl From<OutputError> for SinkError {
    fn from(e: OutputError) -> Self {
        Self(e.to_string())
    }
}

/// `what` failed because of `e`.
fn failed(what: &str, e: impl std::fmt::Display) -> SinkError {
    SinkError(format!("{what}: {e}"))
}

/// Frames waiting in each queue at most.
const QUEUE: usize = 3;

type Worker = JoinHandle<Result<(), SinkError>>;
/// The PNG queue and its encoder threads.
type PngSink = (SyncSender<(usize, image::RgbaImage)>, Vec<Worker>);

/// The GIF queue and its encoder thread, which hands back the file to commit.
type GifSink = (
    SyncSender<image::RgbaImage>,
    JoinHandle<Result<AtomicFile, SinkError>>,
);

/// The open sinks of one frame sequence.
pub struct FrameSinks {
    png: Option<PngSink>,
    gif: Option<GifSink>,
    mp4: Option<(SyncSender<image::RgbaImage>, Worker)>,
}

/// `img` encoded as a PNG (fast compression, adaptive filters): the bytes [`write_png`] writes.
pub fn png_bytes(img: &image::RgbaImage) -> Result<Vec<u8>, SinkError> {
    let mut out = Vec::new();
    let encoder = image::codecs::png::PngEncoder::new_with_quality(
        &mut out,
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
    .map_err(|e| failed("cannot encode a PNG", e))?;
    Ok(out)
}

/// Writes `img` as a PNG atomically.
pub fn write_png(path: &Path, img: &image::RgbaImage) -> Result<(), SinkError> {
    let bytes = png_bytes(img)?;
    AtomicFile::create(path)?.write_all_and_commit(&bytes)?;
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
            std::thread::spawn(move || -> Result<(), SinkError> {
                loop {
                    let job = match rx.lock() {
                        Ok(guard) => guard.recv(),
                        Err(_) => return Err(SinkError("encoder queue poisoned".into())),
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
) -> Result<AtomicFile, SinkError> {
    let delay = (100.0 / fps).round().max(1.0) as u16;
    let Ok(first) = rx.recv() else {
        return Ok(file);
    };
    let (w, h) = (first.width() as u16, first.height() as u16);
    {
        let mut encoder = gif::Encoder::new(&mut file, w, h, &[]).map_err(|e| failed("gif", e))?;
        encoder
            .set_repeat(gif::Repeat::Infinite)
            .map_err(|e| failed("gif", e))?;
        for img in std::iter::once(first).chain(rx) {
            let mut rgba = img.into_raw();
            let mut frame = gif::Frame::from_rgba_speed(w, h, &mut rgba, 20);
            frame.delay = delay;
            encoder
                .write_frame(&frame)
                .map_err(|e| failed("gif frame", e))?;
        }
    }
    Ok(file)
}

fn mp4_writer(
    mp4: PathBuf,
    rx: Receiver<image::RgbaImage>,
    (width, height): (u32, u32),
    fps: f64,
) -> Result<(), SinkError> {
    let parent = mp4
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."))
        .to_path_buf();
    let temp = tempfile::Builder::new()
        .prefix(".acmlab-")
        .suffix(".mp4")
        .tempfile_in(&parent)
        .map_err(|e| failed(&format!("cannot write in {}", parent.display()), e))?;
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
        .map_err(|e| failed("cannot run ffmpeg", e))?;
    let mut stdin = child
        .stdin
        .take()
        .ok_or_else(|| SinkError("no stdin for ffmpeg".into()))?;
    for img in rx {
        stdin
            .write_all(img.as_raw())
            .map_err(|e| failed("ffmpeg stopped reading frames", e))?;
    }
    drop(stdin);
    let status = child.wait().map_err(|e| failed("ffmpeg", e))?;
    if !status.success() {
        return Err(SinkError(format!("ffmpeg failed ({status})")));
    }
    temp.persist(&mp4)
        .map_err(|e| SinkError(format!("cannot write {}: {}", mp4.display(), e.error)))?;
    crate::io::make_readable(&mp4);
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
    pub fn push(&mut self, index: usize, img: image::RgbaImage) -> Result<(), SinkError> {
        let closed = || SinkError("an encoder stopped early".into());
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
    pub fn finish(self) -> Result<(), SinkError> {
        let joined = |h: Worker| {
            h.join()
                .map_err(|_| SinkError("an encoder thread panicked".into()))?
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
                .map_err(|_| SinkError("the GIF encoder panicked".into()))??;
            file.commit()?;
        }
        if let Some((tx, h)) = self.mp4 {
            drop(tx);
            joined(h)?;
        }
        Ok(())
    }
}
