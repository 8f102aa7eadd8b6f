//! Frame sequences as media: the MP4 (streamed into ffmpeg) and the GIF (streamed into its
//! encoder) hold exactly the frames of the sequence; `render --mode` writes a mode's animation.

use std::process::Command;

fn acmlab() -> Command {
    Command::new(env!("CARGO_BIN_EXE_acmlab"))
}

#[test]
fn an_mp4_and_a_gif_hold_every_frame() {
    let dir = tempfile::tempdir().expect("tmp");
    let (mp4, gif) = (dir.path().join("a.mp4"), dir.path().join("a.gif"));
    let status = acmlab()
        .args([
            "render",
            "--duration",
            "1",
            "--fps",
            "12",
            "--width",
            "160",
            "--height",
            "120",
        ])
        .arg("--out")
        .arg(dir.path().join("frames"))
        .arg("--mp4")
        .arg(&mp4)
        .arg("--gif")
        .arg(&gif)
        .env("XDG_RUNTIME_DIR", dir.path())
        .status()
        .expect("runs");
    assert!(status.success());
    let probe = Command::new("ffprobe")
        .args(["-v", "error", "-count_frames", "-select_streams", "v:0"])
        .args([
            "-show_entries",
            "stream=nb_read_frames,width,height",
            "-of",
            "csv=p=0",
        ])
        .arg(&mp4)
        .output()
        .expect("ffprobe (apt-get install ffmpeg)");
    let text = String::from_utf8_lossy(&probe.stdout).trim().to_string();
    assert_eq!(text, "160,120,12", "ffprobe: {text}");
    let file = std::fs::File::open(&gif).expect("gif");
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::Indexed);
    let mut decoder = options.read_info(file).expect("gif decodes");
    let mut frames = 0;
    while decoder.read_next_frame().expect("frame").is_some() {
        frames += 1;
    }
    assert_eq!(frames, 12);
    let pngs = std::fs::read_dir(dir.path().join("frames"))
        .expect("dir")
        .count();
    assert_eq!(pngs, 12);
}

#[test]
fn a_mode_animation_is_rendered_headlessly() {
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("mode");
    let output = acmlab()
        .args([
            "render",
            "--mode",
            "1",
            "--fps",
            "5",
            "--mode-period",
            "1",
            "--width",
            "160",
            "--height",
            "120",
        ])
        .arg("--out")
        .arg(&out)
        .env("XDG_RUNTIME_DIR", dir.path())
        .output()
        .expect("runs");
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(stdout.contains("frames of mode 1 (0.75"), "{stdout}");
    assert_eq!(std::fs::read_dir(&out).expect("dir").count(), 10);
    // The frames differ: the mode moves.
    let a = image::open(out.join("frame_00000.png"))
        .expect("png")
        .to_rgba8();
    let b = image::open(out.join("frame_00001.png"))
        .expect("png")
        .to_rgba8();
    assert_ne!(a.as_raw(), b.as_raw());
    let bad = acmlab()
        .args(["render", "--mode", "99", "--out"])
        .arg(dir.path().join("x"))
        .output()
        .expect("runs");
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--mode = 99: must be within 1 … 9"));
}
