//! A scene as text: a scene → text → scene round trip for generated scenes (property test),
//! the default scene is the empty text, unknown keys are refused in one line, and
//! `simulate --scene` runs the same preset as the equivalent `--set` flags.

use acmlab::model::Preset;
use acmlab::model::scene::Scene;
use assert_cmd::Command;
use proptest::prelude::*;

/// Changes a user makes, each valid on the default demonstrator.
fn change() -> impl Strategy<Value = (String, toml::Value)> {
    prop_oneof![
        (0.02..0.09f64).prop_map(|v| (
            "flap.counterweight_mass_kg".to_string(),
            toml::Value::Float(v)
        )),
        (0.05..20.0f64)
            .prop_map(|v| ("excitation.frequency_hz".to_string(), toml::Value::Float(v))),
        (1..50i64).prop_map(|v| ("excitation.cycles".to_string(), toml::Value::Integer(v))),
        (-400.0..1400.0f64).prop_map(|v| (
            "excitation.voltage_amplitude_v".to_string(),
            toml::Value::Float(v)
        )),
        prop_oneof![Just("step"), Just("sine"), Just("pulsating")].prop_map(|w| (
            "excitation.waveform".to_string(),
            toml::Value::String(w.into())
        )),
        (2e10..9e10f64).prop_map(|v| (
            "actuator.passive_youngs_modulus_pa".to_string(),
            toml::Value::Float(v)
        )),
        (0.0005..0.004f64)
            .prop_map(|v| ("simulation.time_step_s".to_string(), toml::Value::Float(v))),
        Just((
            "simulation.cells".to_string(),
            toml::Value::String("full".into())
        )),
        (0.001..0.1f64).prop_map(|v| (
            "simulation.tolerance_deg".to_string(),
            toml::Value::Float(v)
        )),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn a_scene_reads_back_from_its_text(
        changes in proptest::collection::vec(change(), 0..6),
        lesson in proptest::option::of(1..=5usize),
        perspective in any::<bool>(),
    ) {
        let base = Preset::demonstrator();
        let changes: Vec<_> = changes.into_iter().map(|(k, v)| (k, Some(v))).collect();
        // A combination the preset refuses (a step too coarse for the frequency) is no scene.
        let Ok(preset) = base.with_keys(&changes) else { return Ok(()) };
        let camera = if perspective { "perspective" } else { "front" };
        let scene = Scene::of(&preset, lesson, Some(camera));
        let text = scene.to_text();
        prop_assert!(!text.contains('\n'));
        let back = Scene::parse(&text).map_err(|e| TestCaseError::fail(format!("{text}: {e}")))?;
        prop_assert_eq!(&back, &scene, "{}", text);
        prop_assert_eq!(back.preset().expect("valid"), preset);
        prop_assert_eq!(back.to_text(), text);
    }
}

#[test]
fn the_default_scene_is_empty_and_a_typo_is_refused_in_one_line() {
    assert_eq!(Scene::of(&Preset::demonstrator(), None, None).to_text(), "");
    let e = Scene::parse("flap.counterweight_masss_kg=0.05;lesson=2")
        .expect_err("a typo")
        .to_string();
    assert!(
        e.starts_with("scene: ") && e.contains("flap.counterweight_masss_kg") && !e.contains('\n'),
        "{e}"
    );
}

#[test]
fn simulate_with_a_scene_is_simulate_with_its_keys() {
    let run = |args: &[&str]| {
        let out = Command::cargo_bin("acmlab")
            .expect("binary")
            .args([
                "simulate",
                "--duration",
                "2",
                "--dt",
                "0.004",
                "--cycles",
                "2",
            ])
            .args(args)
            .output()
            .expect("runs");
        assert!(out.status.success(), "{out:?}");
        let text = String::from_utf8_lossy(&out.stdout).into_owned();
        text.lines()
            .filter(|l| l.starts_with("mean opening") || l.starts_with("peak"))
            .collect::<Vec<_>>()
            .join("\n")
    };
    let scene = run(&[
        "--scene",
        "flap.counterweight_mass_kg=0.056;excitation.frequency_hz=3;lesson=4;camera=perspective",
    ]);
    let set = run(&[
        "--set",
        "flap.counterweight_mass_kg=0.056",
        "--set",
        "excitation.frequency_hz=3",
    ]);
    assert!(!scene.is_empty());
    assert_eq!(scene, set);
    let bad = Command::cargo_bin("acmlab")
        .expect("binary")
        .args(["simulate", "--scene", "lesson=9"])
        .output()
        .expect("runs");
    assert_eq!(bad.status.code(), Some(2));
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(
        err.contains("--scene: scene: lesson=9: allowed 1 … 6"),
        "{err}"
    );
}

#[test]
fn a_german_spreadsheet_csv_has_the_scene_semicolons_and_decimal_commas() {
    let dir = tempfile::tempdir().expect("tmp");
    let csv = |style: &str, name: &str| {
        let path = dir.path().join(name);
        let out = Command::cargo_bin("acmlab")
            .expect("binary")
            .args(["simulate", "--duration", "1", "--dt", "0.004"])
            .args([
                "--set",
                "flap.counterweight_mass_kg=0.05",
                "--spreadsheet",
                style,
                "--csv",
            ])
            .arg(&path)
            .output()
            .expect("runs");
        assert!(out.status.success(), "{out:?}");
        std::fs::read_to_string(&path).expect("csv")
    };
    let plain = csv("plain", "plain.csv");
    let de = csv("de", "de.csv");
    let en = csv("en", "en.csv");
    let mut de_lines = de.lines();
    assert_eq!(
        de_lines.next(),
        Some(
            "# acmlab 0.1.0 run; scene: flap.counterweight_mass_kg=0.05;simulation.time_step_s=0.004"
        )
    );
    let header = de_lines.next().expect("header");
    assert!(header.starts_with("t_s;voltage_v;"), "{header}");
    // The same numbers: a German row is the plain row with ; and decimal commas.
    let plain_row = plain.lines().nth(50).expect("a row");
    let de_row = de.lines().nth(51).expect("a row");
    assert_eq!(de_row, plain_row.replace(',', ";").replace('.', ","));
    assert!(de_row.contains(','), "decimal commas: {de_row}");
    assert_eq!(en.lines().nth(51), Some(plain_row));
    assert!(en.starts_with("# acmlab 0.1.0 run; scene: "));
    assert!(
        !plain.starts_with('#'),
        "plain CSV stays as programs read it"
    );
    // acmlab's own measurement reader takes the German file (the title line is a comment).
    let m = acmlab::analysis::measured::load_measured(&dir.path().join("de.csv")).expect("reads");
    assert!(m.t_s.len() > 100);
}
