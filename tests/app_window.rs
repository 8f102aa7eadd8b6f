//! The real window under Xvfb: it starts, keeps running, shows something, and quits cleanly.
//! Needs Xvfb and ImageMagick (`.ci/run` installs them). The screenshot is kept in
//! target/ci-window-screenshot.png.

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

struct KillOnDrop(std::process::Child);

impl Drop for KillOnDrop {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

#[test]
fn the_window_runs_under_xvfb_shows_the_lab_and_quits_cleanly() {
    let display = format!(":{}", 90 + std::process::id() % 100);
    let socket = format!("/tmp/.X11-unix/X{}", &display[1..]);
    let xvfb = Command::new("Xvfb")
        .args([
            display.as_str(),
            "-screen",
            "0",
            "1280x800x24",
            "-nolisten",
            "tcp",
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("Xvfb (apt-get install xvfb)");
    let _xvfb = KillOnDrop(xvfb);
    let started = Instant::now();
    while !std::path::Path::new(&socket).exists() {
        assert!(
            started.elapsed() < Duration::from_secs(10),
            "Xvfb did not start"
        );
        std::thread::sleep(Duration::from_millis(100));
    }
    let runtime = tempfile::tempdir().expect("tmp");
    let mut app = Command::new(env!("CARGO_BIN_EXE_acmlab"))
        .args(["--quit-after", "16"])
        .env("DISPLAY", &display)
        .env("XDG_RUNTIME_DIR", runtime.path())
        .env_remove("WAYLAND_DISPLAY")
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("acmlab starts");
    std::thread::sleep(Duration::from_secs(9));
    assert!(
        app.try_wait().expect("status").is_none(),
        "the window closed early"
    );
    let shot =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/ci-window-screenshot.png");
    let status = Command::new("import")
        .args(["-display", display.as_str(), "-window", "root"])
        .arg(&shot)
        .status()
        .expect("ImageMagick import");
    assert!(status.success(), "screenshot failed");
    let img = image::open(&shot).expect("screenshot decodes").to_rgb8();
    let mut colours = std::collections::HashSet::new();
    let mut dark_panel = 0usize;
    for p in img.pixels() {
        colours.insert(p.0);
        if p.0.iter().all(|&c| c < 60) {
            dark_panel += 1;
        }
    }
    assert!(
        colours.len() > 200,
        "the screen looks blank ({} colours)",
        colours.len()
    );
    assert!(dark_panel > 10_000, "the dark egui panels are missing");
    let deadline = Instant::now() + Duration::from_secs(40);
    let exit = loop {
        if let Some(s) = app.try_wait().expect("status") {
            break s;
        }
        assert!(Instant::now() < deadline, "the window did not quit");
        std::thread::sleep(Duration::from_millis(200));
    };
    let mut err = String::new();
    if let Some(mut e) = app.stderr.take() {
        use std::io::Read;
        let _ = e.read_to_string(&mut err);
    }
    assert!(exit.success(), "exit {exit:?}: {err}");
}
