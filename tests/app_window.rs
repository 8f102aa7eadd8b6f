//! The real window under Xvfb: it starts, keeps running, shows something, and quits cleanly.
//! Needs Xvfb and ImageMagick (`.ci/run` installs them). The screenshot is kept in
//! target/ci-window-screenshot.png.

mod common;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

struct KillOnDrop(std::process::Child);

impl Drop for KillOnDrop {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// Starts Xvfb on a free display; returns it (killed on drop) and the display's name.
fn start_xvfb() -> (KillOnDrop, String) {
    // Xvfb picks a free display itself and reports it (-displayfd): no clash with another
    // server or a stale socket of an earlier one.
    let mut xvfb = Command::new("Xvfb")
        .args([
            "-displayfd",
            "1",
            "-screen",
            "0",
            "1280x800x24",
            "-nolisten",
            "tcp",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("Xvfb (apt-get install xvfb)");
    let mut number = String::new();
    {
        use std::io::BufRead;
        let out = xvfb.stdout.take().expect("Xvfb stdout");
        std::io::BufReader::new(out)
            .read_line(&mut number)
            .expect("Xvfb reports its display");
    }
    let display = format!(":{}", number.trim());
    assert!(display.len() > 1, "Xvfb did not start");
    (KillOnDrop(xvfb), display)
}

#[test]
fn the_window_runs_under_xvfb_shows_the_lab_and_quits_cleanly() {
    let (_xvfb, display) = start_xvfb();
    let runtime = tempfile::tempdir().expect("tmp");
    let mut app = Command::new(env!("CARGO_BIN_EXE_acmlab"))
        .args([
            "gui",
            "--set",
            "excitation.waveform=\"step\"",
            "--paused",
            "--time",
            "6",
        ])
        .args(["--exit-after", "16", "--report-fps"])
        .env("DISPLAY", &display)
        .env("XDG_RUNTIME_DIR", runtime.path())
        .env("ACMLAB_CONFIG_DIR", runtime.path())
        .env_remove("WAYLAND_DISPLAY")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("acmlab starts");
    std::thread::sleep(Duration::from_secs(9));
    if let Some(status) = app.try_wait().expect("status") {
        let mut err = String::new();
        if let Some(mut e) = app.stderr.take() {
            use std::io::Read;
            let _ = e.read_to_string(&mut err);
        }
        panic!("the window closed early ({status}): {err}");
    }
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
    let mut light_panel = 0usize;
    for p in img.pixels() {
        colours.insert(p.0);
        if p.0.iter().all(|&c| c > 235) {
            light_panel += 1;
        }
    }
    assert!(
        colours.len() > 200,
        "the screen looks blank ({} colours)",
        colours.len()
    );
    assert!(light_panel > 10_000, "the light egui panels are missing");
    // The 3D view shows the mechanism at the paused time: the flap's angle measured from the
    // picture against the simulation's at t = 6 s (a 750 V step, the flap near 20°).
    let measured = flap_angle_in_window(&img);
    let simulated = simulated_flap_deg_at(6.0, runtime.path());
    assert!(
        (measured - simulated).abs() <= 1.0,
        "3D view shows the flap at {measured:.2}°, the simulation has {simulated:.2}°"
    );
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
    let mut out = String::new();
    if let Some(mut o) = app.stdout.take() {
        use std::io::Read;
        let _ = o.read_to_string(&mut out);
    }
    assert!(out.contains("frames/s: "), "no --report-fps line: {out}");
}

/// Runs the window under a fresh Xvfb for `exit_after` s with `args` and the clip `clip`;
/// the numbers of its "recorded N frames (D s at R frames/s; playback T0 … T1 s) to FILE"
/// line and the line.
fn record_clip(args: &[&str], clip: &std::path::Path, exit_after: &str) -> (Vec<f64>, String) {
    let (_xvfb, display) = start_xvfb();
    let runtime = tempfile::tempdir().expect("tmp");
    let out = Command::new(env!("CARGO_BIN_EXE_acmlab"))
        .args(["gui", "--exit-after", exit_after])
        .args(args)
        .arg("--record")
        .arg(clip)
        .env("DISPLAY", &display)
        .env("XDG_RUNTIME_DIR", runtime.path())
        .env("ACMLAB_CONFIG_DIR", runtime.path())
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .expect("acmlab starts");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "exit {:?}: {}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    let line = stdout
        .lines()
        .find(|l| l.starts_with("recorded "))
        .unwrap_or_else(|| panic!("no 'recorded' line: {stdout}"))
        .to_string();
    let numbers = line
        .split(|c: char| !(c.is_ascii_digit() || c == '.'))
        .filter_map(|w| w.trim_matches('.').parse().ok())
        .collect();
    (numbers, line)
}

/// The video stream's `entries` (ffprobe's names, comma-separated) of `clip`, in ffprobe's
/// order (width and height before the frame count), frames counted by decoding.
fn probe_stream(clip: &std::path::Path, entries: &str) -> Vec<f64> {
    let probe = Command::new("ffprobe")
        .args(["-v", "error", "-count_frames", "-select_streams", "v:0"])
        .arg("-show_entries")
        .arg(format!("stream={entries}"))
        .args(["-of", "csv=p=0"])
        .arg(clip)
        .output()
        .expect("ffprobe (apt-get install ffmpeg)");
    String::from_utf8_lossy(&probe.stdout)
        .trim()
        .split(',')
        .map(|v| v.parse().expect("ffprobe prints numbers"))
        .collect()
}

#[test]
fn record_writes_a_clip_with_one_frame_per_step_of_playback_time() {
    let dir = tempfile::tempdir().expect("tmp");
    let clip = dir.path().join("clip.mp4");
    let (numbers, line) = record_clip(&[], &clip, "6");
    let (frames, rate, t0, t1) = (numbers[0], numbers[2], numbers[3], numbers[4]);
    assert_eq!(rate, 25.0, "{line}");
    assert!(frames >= 25.0, "under a second recorded: {line}");
    // At the default speed of 1/4, one frame every 0.25 / 25 = 0.01 s of playback.
    let expected = ((t1 - t0) / 0.01).round() + 1.0;
    assert!(
        (frames - expected).abs() <= 1.0,
        "{frames} frames for {t0} … {t1} s of playback: {line}"
    );
    let counted = probe_stream(&clip, "nb_read_frames");
    assert_eq!(
        counted,
        vec![frames],
        "the clip holds another number of frames"
    );
    let duration = Command::new("ffprobe")
        .args([
            "-v",
            "error",
            "-show_entries",
            "format=duration",
            "-of",
            "csv=p=0",
        ])
        .arg(&clip)
        .output()
        .expect("ffprobe");
    let seconds: f64 = String::from_utf8_lossy(&duration.stdout)
        .trim()
        .parse()
        .expect("a duration");
    assert!(
        (seconds * 25.0 - frames).abs() <= 1.0,
        "{seconds} s × 25 frames/s ≠ {frames} frames"
    );
}

/// φ(t) of the same run from `acmlab simulate`, °.
fn simulated_flap_deg_at(t: f64, runtime: &std::path::Path) -> f64 {
    let csv = runtime.join("run.csv");
    let status = Command::new(env!("CARGO_BIN_EXE_acmlab"))
        .args([
            "simulate",
            "--set",
            "excitation.waveform=\"step\"",
            "--duration",
            &t.to_string(),
            "--csv",
        ])
        .arg(&csv)
        .stdout(Stdio::null())
        .status()
        .expect("simulate");
    assert!(status.success());
    let mut reader = csv::Reader::from_path(&csv).expect("csv");
    let last = reader.records().last().expect("rows").expect("row");
    last[4].parse().expect("flap_deg")
}

/// The flap's angle in the window's 3D view, °: the view is the largest region of its light
/// background; the flap plate is the dark line at the right end of the dark (CFC) pixels there,
/// beyond the actuators' clamp; a least-squares line through it.
fn flap_angle_in_window(img: &image::RgbImage) -> f64 {
    let light = |p: &image::Rgb<u8>| p.0.iter().all(|&c| c > 120) && p.0[2] > p.0[0];
    let (w, h) = img.dimensions();
    // Columns and rows mostly of the view's background.
    let cols: Vec<u32> = (0..w)
        .filter(|&x| (0..h).filter(|&y| light(img.get_pixel(x, y))).count() > (h / 2) as usize)
        .collect();
    assert!(
        cols.len() > 100,
        "no 3D view found ({} columns)",
        cols.len()
    );
    let (x0, x1) = (cols[0], cols[cols.len() - 1]);
    let rows: Vec<u32> = (0..h)
        .filter(|&y| {
            (x0..x1).filter(|&x| light(img.get_pixel(x, y))).count() > ((x1 - x0) / 2) as usize
        })
        .collect();
    let (y0, y1) = (rows[0], rows[rows.len() - 1]);
    // Leave out the HUD line at the top of the view.
    let y0 = y0 + (y1 - y0) / 8;
    let dark: Vec<(f64, f64)> = (y0..y1)
        .flat_map(|y| (x0..x1).map(move |x| (x, y)))
        .filter(|&(x, y)| {
            img.get_pixel(x, y)
                .0
                .iter()
                .map(|&c| u32::from(c))
                .sum::<u32>()
                < 250
        })
        .map(|(x, y)| (f64::from(x), -f64::from(y)))
        .collect();
    assert!(
        dark.len() > 50,
        "the 3D view is blank ({} dark pixels)",
        dark.len()
    );
    let xmin = dark.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
    let xmax = dark.iter().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max);
    let pts: Vec<(f64, f64)> = dark
        .into_iter()
        .filter(|p| p.0 > xmax - 0.35 * (xmax - xmin))
        .collect();
    assert!(pts.len() > 20, "flap not found ({} pixels)", pts.len());
    common::principal_axis_angle_deg(&pts)
}

#[test]
fn record_window_writes_the_whole_window_with_one_frame_per_step_of_playback_time() {
    let dir = tempfile::tempdir().expect("tmp");
    let clip = dir.path().join("window.mp4");
    let (numbers, line) = record_clip(&["--record-window"], &clip, "5");
    let (frames, t0, t1) = (numbers[0], numbers[3], numbers[4]);
    assert!(frames >= 10.0, "too few frames: {line}");
    // However slowly the window draws while it is read back, the clip keeps playback time:
    // one frame every 0.25 / 25 = 0.01 s of playback.
    let expected = ((t1 - t0) / 0.01).round() + 1.0;
    assert!(
        (frames - expected).abs() <= 1.0,
        "{frames} frames for {t0} … {t1} s of playback: {line}"
    );
    let fields = probe_stream(&clip, "nb_read_frames,width,height");
    assert_eq!(
        fields,
        vec![1280.0, 800.0, frames],
        "the clip is the whole 1280 × 800 window with every frame"
    );
}

#[test]
fn the_projector_look_and_a_kept_zoom_open_the_window_as_left() {
    let (_xvfb, display) = start_xvfb();
    let runtime = tempfile::tempdir().expect("tmp");
    let settings = runtime.path().join("window.toml");
    std::fs::write(&settings, "zoom = 1.5\n").expect("settings");
    let shot = runtime.path().join("projector.png");
    let out = Command::new(env!("CARGO_BIN_EXE_acmlab"))
        .args([
            "gui",
            "--projector",
            "--paused",
            "--exit-after",
            "4",
            "--screenshot",
        ])
        .arg(&shot)
        .env("DISPLAY", &display)
        .env("XDG_RUNTIME_DIR", runtime.path())
        .env("ACMLAB_CONFIG_DIR", runtime.path())
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .expect("acmlab starts");
    assert!(
        out.status.success(),
        "exit {:?}: {}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    // The projector's panels are white (the standard look's are grey 248): the most common
    // colour of the window.
    let img = image::open(&shot).expect("screenshot").to_rgba8();
    let mut counts = std::collections::HashMap::new();
    for p in img.pixels() {
        *counts.entry(p.0).or_insert(0usize) += 1;
    }
    let (most, _) = counts.iter().max_by_key(|(_, n)| **n).expect("pixels");
    assert_eq!(*most, [255, 255, 255, 255], "the projector's white panels");
    // The zoom the window started with is kept, not overwritten by its first frame.
    let kept = std::fs::read_to_string(&settings).expect("settings");
    assert!(kept.contains("zoom = 1.5"), "{kept}");
}

/// A process group killed as a whole on drop (a bus launcher starts its own daemons).
struct KillGroupOnDrop(std::process::Child);

impl Drop for KillGroupOnDrop {
    fn drop(&mut self) {
        let _ = Command::new("kill")
            .args(["-TERM", "--", &format!("-{}", self.0.id())])
            .status();
        let _ = self.0.wait();
    }
}

/// What the AT-SPI registry shows of the application `acmlab`: one line per accessible,
/// "role 'name' value=…" indented by depth (Debian's python3-pyatspi, as Orca reads it).
const ATSPI_DUMP: &str = r#"
import pyatspi
def walk(node, depth, out):
    if depth > 30: return
    try:
        role, name = node.getRoleName(), node.name
    except Exception:
        return
    try:
        value = " value=%s" % node.queryValue().currentValue
    except Exception:
        value = ""
    out.append("%s%s %r%s" % ("  " * depth, role, name, value))
    for i in range(node.childCount):
        walk(node.getChildAtIndex(i), depth + 1, out)
desktop = pyatspi.Registry.getDesktop(0)
out = []
for i in range(desktop.childCount):
    app = desktop.getChildAtIndex(i)
    if app is not None and app.name == "acmlab":
        walk(app, 0, out)
print("\n".join(out))
"#;

#[test]
fn a_screen_reader_finds_the_controls_with_their_names_and_values_through_at_spi() {
    use std::os::unix::process::CommandExt;
    let launcher = std::path::Path::new("/usr/libexec/at-spi-bus-launcher");
    let has_pyatspi = Command::new("/usr/bin/python3")
        .args(["-c", "import pyatspi"])
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if !launcher.exists() || !has_pyatspi {
        eprintln!(
            "skipped: no AT-SPI here (apt-get install at-spi2-core python3-pyatspi dbus-daemon dbus-bin; .ci/run does)"
        );
        return;
    }
    let (_xvfb, display) = start_xvfb();
    let runtime = tempfile::tempdir().expect("tmp");
    // A session bus of the test's own, and the accessibility bus on it.
    let mut bus = Command::new("dbus-daemon")
        .args(["--session", "--nofork", "--print-address=1"])
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .process_group(0)
        .spawn()
        .expect("dbus-daemon");
    let mut address = String::new();
    {
        use std::io::BufRead;
        let out = bus.stdout.take().expect("dbus-daemon stdout");
        std::io::BufReader::new(out)
            .read_line(&mut address)
            .expect("dbus-daemon reports its address");
    }
    let _bus = KillGroupOnDrop(bus);
    let address = address.trim().to_string();
    let _a11y = KillGroupOnDrop(
        Command::new(launcher)
            .arg("--launch-immediately")
            .env("DBUS_SESSION_BUS_ADDRESS", &address)
            .env("DISPLAY", &display)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .process_group(0)
            .spawn()
            .expect("at-spi-bus-launcher"),
    );
    std::thread::sleep(Duration::from_secs(2));
    // What a screen reader does when it starts: it tells the session that assistive technology
    // is on (the launcher starts with it off, and an application that finds it off does not
    // publish its tree).
    let enabled = Command::new("dbus-send")
        .args([
            "--session",
            "--print-reply",
            "--dest=org.a11y.Bus",
            "/org/a11y/bus",
            "org.freedesktop.DBus.Properties.Set",
            "string:org.a11y.Status",
            "string:IsEnabled",
            "variant:boolean:true",
        ])
        .env("DBUS_SESSION_BUS_ADDRESS", &address)
        .output()
        .expect("dbus-send (apt-get install dbus-bin)");
    assert!(enabled.status.success(), "{enabled:?}");
    let _app = KillOnDrop(
        Command::new(env!("CARGO_BIN_EXE_acmlab"))
            .args(["gui", "--paused", "--exit-after", "90"])
            .env("DISPLAY", &display)
            .env("DBUS_SESSION_BUS_ADDRESS", &address)
            .env("XDG_RUNTIME_DIR", runtime.path())
            .env("ACMLAB_CONFIG_DIR", runtime.path())
            .env_remove("WAYLAND_DISPLAY")
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("acmlab starts"),
    );
    let deadline = Instant::now() + Duration::from_secs(75);
    let tree = loop {
        std::thread::sleep(Duration::from_secs(3));
        let out = Command::new("/usr/bin/python3")
            .args(["-c", ATSPI_DUMP])
            .env("DBUS_SESSION_BUS_ADDRESS", &address)
            .env("DISPLAY", &display)
            .output()
            .expect("python3 runs");
        let tree = String::from_utf8_lossy(&out.stdout).to_string();
        if tree.contains("driven at") || Instant::now() > deadline {
            break tree;
        }
    };
    for expected in [
        "landmark 'controls'",
        "landmark 'transport'",
        "push button 'play'",
        "slider 'voltage amplitude' value=750.0",
        "slider 'frequency' value=2.0",
        "label 'driven at 3.51 × the flap mode at the operating point (0.571 Hz): over-critical'",
    ] {
        assert!(
            tree.contains(expected),
            "the AT-SPI tree lacks {expected:?}:\n{tree}"
        );
    }
}
