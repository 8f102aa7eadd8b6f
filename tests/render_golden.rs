//! The renderer on the software rasteriser: golden images with an explicit tolerance, the flap
//! angle measured back from the picture, and the frame sequence of `acmlab render`.
//! `UPDATE_GOLDEN=1 cargo test --test render_golden` rewrites the references.

mod common;
use std::path::{Path, PathBuf};

use acmlab::model::Preset;
use acmlab::render::{Camera, CameraPreset};
use acmlab::sim::{Simulation, Snapshot};
use acmlab::view::{FrameRenderer, LayerColoring, Overlays};
use assert_cmd::Command;

const W: u32 = 320;
const H: u32 = 240;

fn out_dir() -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("golden-out");
    std::fs::create_dir_all(&d).expect("output folder");
    d
}

/// Compares with tests/golden/NAME.png: mean difference ≤ 0.5/255 and 99.5th percentile ≤ 2/255
/// per channel. On failure writes NAME.actual.png and NAME.diff.png to the test output folder.
fn assert_golden(name: &str, img: &image::RgbaImage) {
    let golden = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden")
        .join(format!("{name}.png"));
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        img.save(&golden).expect("write golden");
        return;
    }
    let expected = image::open(&golden)
        .unwrap_or_else(|e| panic!("{}: {e} (run with UPDATE_GOLDEN=1)", golden.display()))
        .to_rgba8();
    assert_eq!(expected.dimensions(), img.dimensions(), "{name}: size");
    let mut diffs: Vec<u8> = Vec::with_capacity(img.as_raw().len());
    let mut diff_img = image::RgbaImage::new(W, H);
    for (i, (a, b)) in img.as_raw().iter().zip(expected.as_raw()).enumerate() {
        let d = a.abs_diff(*b);
        diffs.push(d);
        if i % 4 != 3 {
            let px = (i / 4) as u32;
            let p = diff_img.get_pixel_mut(px % W, px / W);
            p[i % 4] = d.saturating_mul(16);
            p[3] = 255;
        }
    }
    let mean = diffs.iter().map(|&d| f64::from(d)).sum::<f64>() / diffs.len() as f64;
    diffs.sort_unstable();
    let p995 = diffs[(diffs.len() as f64 * 0.995) as usize];
    if mean > 0.5 || p995 > 2 {
        let dir = out_dir();
        img.save(dir.join(format!("{name}.actual.png")))
            .expect("write actual");
        diff_img
            .save(dir.join(format!("{name}.diff.png")))
            .expect("write diff");
        panic!(
            "{name}: mean difference {mean:.3}/255, 99.5th percentile {p995}/255; see {}",
            dir.display()
        );
    }
}

fn frames() -> FrameRenderer {
    FrameRenderer::new(W, H, 4).expect("a graphics adapter (lavapipe on CI)")
}

#[test]
fn golden_front_view_at_the_0_v_equilibrium() {
    let p = Preset::demonstrator();
    let sim = Simulation::new(&p).expect("builds");
    let img = frames()
        .frame(
            &p,
            sim.layout(),
            &sim.snapshot(),
            &[],
            &Camera::preset(CameraPreset::Front),
            &Overlays::default(),
            true,
        )
        .expect("renders");
    assert_golden("front_equilibrium", &img);
}

#[test]
fn golden_perspective_view_at_750_v_held_with_overlays() {
    let p = Preset::demonstrator();
    let mut sim = Simulation::new(&p).expect("builds");
    sim.settle_at(750.0).expect("settles");
    let overlays = Overlays {
        springs: true,
        layer_coloring: LayerColoring::Strain,
        trace: false,
        exaggeration: 1.0,
    };
    let img = frames()
        .frame(
            &p,
            sim.layout(),
            &sim.snapshot(),
            &[],
            &Camera::preset(CameraPreset::Perspective),
            &overlays,
            false,
        )
        .expect("renders");
    assert_golden("perspective_750v", &img);
}

/// Angle of the flap plate in a front render: principal axis of the dark pixels right of the clamp.
fn measured_flap_angle_deg(img: &image::RgbaImage, camera: &Camera) -> f64 {
    // World x = 0.14 m on screen (orthographic): beyond it only the flap plate is dark.
    let aspect = img.width() as f64 / img.height() as f64;
    let half_w = f64::from(camera.distance_m) * aspect;
    let x_px = |x: f64| {
        (x - f64::from(camera.target.x)) / half_w * 0.5 * img.width() as f64
            + 0.5 * img.width() as f64
    };
    let from = x_px(0.14) as u32;
    let to = x_px(0.24) as u32;
    let mut pts = Vec::new();
    for y in 0..img.height() {
        for x in from..to.min(img.width()) {
            let p = img.get_pixel(x, y);
            if u32::from(p[0]) + u32::from(p[1]) + u32::from(p[2]) < 250 {
                pts.push((f64::from(x), -f64::from(y)));
            }
        }
    }
    assert!(pts.len() > 50, "flap not found ({} pixels)", pts.len());
    common::principal_axis_angle_deg(&pts)
}

#[test]
fn the_picture_shows_the_flap_at_its_angle_within_one_degree() {
    let p = Preset::demonstrator();
    let sim = Simulation::new(&p).expect("builds");
    let camera = Camera::preset(CameraPreset::Front);
    let mut renderer = FrameRenderer::new(640, 360, 4).expect("adapter");
    for angle in [0.0f64, 15.0] {
        let snap = Snapshot {
            flap_angle_rad: angle.to_radians(),
            ..sim.snapshot()
        };
        let img = renderer
            .frame(
                &p,
                sim.layout(),
                &snap,
                &[],
                &camera,
                &Overlays::default(),
                false,
            )
            .expect("renders");
        let got = measured_flap_angle_deg(&img, &camera);
        eprintln!("flap drawn at {got:.3}° for {angle}°");
        assert!(
            (got - angle).abs() <= 1.0,
            "flap drawn at {got}°, expected {angle}°"
        );
    }
}

#[test]
fn render_writes_duration_times_fps_numbered_frames_that_decode() {
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("frames");
    Command::cargo_bin("acmlab")
        .expect("binary")
        .args([
            "render",
            "--frequency",
            "2",
            "--cycles",
            "1",
            "--voltage",
            "750",
            "--duration",
            "1",
            "--fps",
            "10",
            "--width",
            "160",
            "--height",
            "120",
            "--out",
        ])
        .arg(&out)
        .assert()
        .success();
    let mut names: Vec<String> = std::fs::read_dir(&out)
        .expect("dir")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    let expected: Vec<String> = (0..10).map(|i| format!("frame_{i:05}.png")).collect();
    assert_eq!(names, expected);
    for n in &names {
        let img = image::open(out.join(n)).expect("decodes");
        assert_eq!((img.width(), img.height()), (160, 120));
    }
}

#[test]
fn render_refuses_absurd_requests_before_starting() {
    for (args, needle) in [
        (vec!["--fps", "0"], "--fps = 0"),
        (
            vec!["--width", "20000", "--height", "20000"],
            "--width = 20000",
        ),
        (
            vec!["--out", "/nonexistent-parent/frames"],
            "cannot create the folder",
        ),
    ] {
        let mut cmd = Command::cargo_bin("acmlab").expect("binary");
        cmd.arg("render");
        if !args.contains(&"--out") {
            cmd.args(["--out", "/tmp/acmlab-never-written"]);
        }
        let out = cmd.args(&args).output().expect("runs");
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(
            String::from_utf8_lossy(&out.stderr).contains(needle),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    assert!(!Path::new("/tmp/acmlab-never-written").exists());
}

#[test]
fn a_ghost_is_drawn_translucent_over_the_run_and_casts_no_opaque_pixels() {
    let p = Preset::demonstrator();
    let sim = Simulation::new(&p).expect("builds");
    let mut held = Simulation::new(&p).expect("builds");
    held.settle_at(750.0).expect("settles");
    let camera = Camera::preset(CameraPreset::Front);
    let a = acmlab::view::build_scene(&p, sim.layout(), &sim.snapshot(), &[], &Overlays::default());
    let b = acmlab::view::build_scene(
        &p,
        held.layout(),
        &held.snapshot(),
        &[],
        &Overlays::default(),
    );
    let ghost = acmlab::view::ghost(b.clone());
    assert_eq!(ghost.len(), b.instances.len());
    assert!(
        ghost.iter().all(|i| i.color[3] < 1.0),
        "a ghost is translucent"
    );
    let mut with_ghost = a.clone();
    with_ghost.instances.extend(ghost.iter().copied());
    let mut opaque_ghost = a.clone();
    opaque_ghost
        .instances
        .extend(ghost.iter().map(|i| acmlab::render::Instance {
            color: [i.color[0], i.color[1], i.color[2], 1.0],
            ..*i
        }));
    let mut r = frames();
    let plain = r.scene_frame(&a, &camera, false).expect("renders");
    let both = r.scene_frame(&with_ghost, &camera, false).expect("renders");
    let opaque_b = r
        .scene_frame(&opaque_ghost, &camera, false)
        .expect("renders");
    // Where the ghost shows (the flap held open at 750 V), the picture is neither the run
    // alone nor the ghost drawn opaque: it is seen, and seen through.
    let (mut changed, mut between) = (0usize, 0usize);
    for ((p0, p1), pb) in plain.pixels().zip(both.pixels()).zip(opaque_b.pixels()) {
        let d = |x: &image::Rgba<u8>, y: &image::Rgba<u8>| {
            (0..3)
                .map(|i| (i32::from(x[i]) - i32::from(y[i])).abs())
                .sum::<i32>()
        };
        if d(p0, p1) > 24 {
            changed += 1;
            if d(p1, pb) > 24 {
                between += 1;
            }
        }
    }
    assert!(
        changed > 200,
        "the ghost is not visible ({changed} pixels changed)"
    );
    assert!(
        // (Thin parts' edge pixels are mostly background either way.)
        between * 2 > changed,
        "the ghost is drawn opaque ({between} of {changed} changed pixels differ from B opaque)"
    );
}

#[test]
fn framing_fits_the_mechanism_to_a_wide_and_a_narrow_view() {
    let p = Preset::demonstrator();
    let sim = Simulation::new(&p).expect("builds");
    let scene =
        acmlab::view::build_scene(&p, sim.layout(), &sim.snapshot(), &[], &Overlays::default());
    let (lo, hi) = scene.framing_box().expect("a box to frame");
    for aspect in [2.0f32, 0.7] {
        let camera = Camera::preset(CameraPreset::Front).framing(lo, hi, aspect);
        let m = camera.view_proj(aspect);
        let (a, b) = (m.project_point3(lo), m.project_point3(hi));
        // In clip space the view spans −1…1: the box fills one direction to within the margin
        // and stays inside in the other.
        let (wx, wy) = ((b.x - a.x).abs() / 2.0, (b.y - a.y).abs() / 2.0);
        assert!(
            wx <= 1.0 && wy <= 1.0,
            "aspect {aspect}: box {wx} × {wy} of the view"
        );
        assert!(
            wx.max(wy) > 0.9,
            "aspect {aspect}: the box fills only {wx} × {wy}"
        );
    }
}
