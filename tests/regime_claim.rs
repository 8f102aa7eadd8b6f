//! The claim the lessons rest on (MODEL.md §4): at 750 V a 1 Hz burst lies between 1 and √2
//! against the flap mode at the horizontal start (r ≈ 1.32) but above √2 against the mode at
//! the operating point (r ≈ 1.75), and it is the operating point's that decides the regime.
//! Checked where a user reads it: `simulate`'s regime line and the window's.

mod common;

use acmlab::app::panels::controls_ui;
use acmlab::app::state::LabState;
use acmlab::model::Preset;
use assert_cmd::Command;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};

/// The two ratios in a regime sentence: (× the start mode, × the operating-point mode).
fn ratios(sentence: &str) -> (f64, f64) {
    let numbers: Vec<f64> = sentence
        .split(" × ")
        .filter_map(|part| part.rsplit(' ').next()?.parse().ok())
        .collect();
    assert_eq!(numbers.len(), 2, "two ratios in: {sentence}");
    (numbers[0], numbers[1])
}

fn assert_judged_at_the_operating_point(sentence: &str) {
    let (r_start, r_op) = ratios(sentence);
    assert!(
        (r_start - 1.32).abs() < 0.02,
        "start ratio {r_start}: {sentence}"
    );
    assert!(
        (r_op - 1.75).abs() < 0.03,
        "operating-point ratio {r_op}: {sentence}"
    );
    assert!(r_op > std::f64::consts::SQRT_2 && r_start < std::f64::consts::SQRT_2);
    assert!(
        sentence.contains("the operating-point mode")
            && sentence.contains("over-critical (r ≥ √2)"),
        "judged against the operating point: {sentence}"
    );
}

#[test]
fn simulate_judges_1_hz_at_750_v_against_the_operating_point_mode() {
    let out = Command::cargo_bin("acmlab")
        .expect("binary")
        .args([
            "simulate",
            "--frequency",
            "1",
            "--cycles",
            "5",
            "--voltage",
            "750",
            "--duration",
            "1",
        ])
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    let line = stdout
        .lines()
        .find(|l| l.starts_with("regime: "))
        .unwrap_or_else(|| panic!("no regime line in:\n{stdout}"));
    assert_judged_at_the_operating_point(line);
}

#[test]
fn the_window_s_regime_line_judges_1_hz_at_750_v_against_the_operating_point_mode() {
    let mut s = LabState::new(Preset::demonstrator(), false);
    s.apply(|p| {
        p.excitation.frequency_hz = 1.0;
        p.excitation.voltage_amplitude_v = 750.0;
    })
    .expect("valid");
    let mut h = Harness::builder()
        .with_size(egui::vec2(420.0, 900.0))
        .build_ui_state(|ui, s: &mut LabState| controls_ui(ui, s), s);
    h.run();
    let node = h
        .query_by_label_contains("× the operating-point mode")
        .expect("the regime line is shown");
    let n = node.accesskit_node();
    let text = [n.label(), n.value()]
        .into_iter()
        .flatten()
        .find(|t| t.contains("× the operating-point mode"))
        .unwrap_or_default();
    assert_judged_at_the_operating_point(&text);
}

/// A study table's text and a lookup of its first row's cell by column name.
fn first_row(csv: &std::path::Path) -> (String, impl Fn(&str) -> String) {
    let table = std::fs::read_to_string(csv).expect("csv");
    let mut lines = table.lines();
    let header: Vec<String> = lines
        .next()
        .expect("header")
        .split(',')
        .map(String::from)
        .collect();
    let row: Vec<String> = lines
        .next()
        .expect("row")
        .split(',')
        .map(String::from)
        .collect();
    let cell = move |name: &str| -> String {
        let i = header.iter().position(|h| h == name).expect(name);
        row[i].clone()
    };
    (table, cell)
}

#[test]
fn a_step_gets_no_frequency_ratio_but_its_static_gain_and_free_oscillation() {
    let dir = tempfile::tempdir().expect("tmp");
    let json = dir.path().join("step.json");
    let out = Command::cargo_bin("acmlab")
        .expect("binary")
        .args([
            "simulate",
            "--waveform",
            "step",
            "--voltage",
            "100",
            "--duration",
            "5",
            "--dt",
            "0.004",
        ])
        .arg("--json")
        .arg(&json)
        .output()
        .expect("runs");
    assert!(out.status.success(), "{out:?}");
    let text = String::from_utf8_lossy(&out.stdout);
    let regime = text
        .lines()
        .find(|l| l.starts_with("regime:"))
        .unwrap_or_else(|| panic!("no regime line in\n{text}"));
    assert!(
        regime.contains("100 V step has no excitation frequency")
            && regime.contains("static gain")
            && regime.contains("operating-point mode")
            && !regime.contains("Hz is"),
        "{regime}"
    );
    // The step's work is its jump (the layers pulled at once, the springs loaded): counted,
    // and the balance's residual stays a small share of what went through the ledger.
    let energy = text
        .lines()
        .find(|l| l.starts_with("energy:"))
        .unwrap_or_else(|| panic!("no energy line in\n{text}"));
    let doc = common::read_json(&json);
    let work = doc["exciter_work_j"].as_f64().expect("exciter_work_j");
    let dissipated = doc["dissipated_j"].as_f64().expect("dissipated_j");
    let residual = doc["energy_residual_j"]
        .as_f64()
        .expect("energy_residual_j");
    assert!(work > 1e-5, "the step's work is counted: {energy}");
    assert!(residual.abs() < 0.3 * work.max(dissipated), "{energy}");
    assert!(energy.contains(" % of the "), "{energy}");
    // The JSON says the same: no ratio, no regime of a frequency.
    let s = &doc["summary_deg"];
    assert!(
        s["frequency_ratio"].is_null()
            && s["regime"].is_null()
            && s["excitation_frequency_hz"].is_null(),
        "{s}"
    );
    // And a study's row: "step_response", no ratios.
    let csv = dir.path().join("step.csv");
    let out = Command::cargo_bin("acmlab")
        .expect("binary")
        .args([
            "study",
            "--vary",
            "excitation.voltage_amplitude_v=100",
            "--waveform",
            "step",
        ])
        .args(["--duration", "2", "--dt", "0.004", "--out"])
        .arg(&csv)
        .output()
        .expect("runs");
    assert!(out.status.success(), "{out:?}");
    let (table, cell) = first_row(&csv);
    assert_eq!(cell("regime"), "step_response", "{table}");
    assert_eq!(cell("r_operating"), "NaN", "{table}");
}

#[test]
fn a_chirp_gets_its_range_of_ratios_and_no_single_frequency_fit() {
    let dir = tempfile::tempdir().expect("tmp");
    let json = dir.path().join("chirp.json");
    let sweep = [
        "--waveform",
        "chirp",
        "--frequency",
        "0.3",
        "--chirp-to",
        "3",
    ];
    let out = Command::cargo_bin("acmlab")
        .expect("binary")
        .arg("simulate")
        .args(sweep)
        .args([
            "--cycles",
            "4",
            "--duration",
            "8",
            "--dt",
            "0.004",
            "--json",
        ])
        .arg(&json)
        .output()
        .expect("runs");
    assert!(out.status.success(), "{out:?}");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("the chirp sweeps r = "), "{text}");
    assert!(
        !text.contains("phase lag"),
        "no harmonic at one frequency:\n{text}"
    );
    let doc = common::read_json(&json);
    let s = &doc["summary_deg"];
    assert_eq!(
        s["excitation_frequency_range_hz"],
        serde_json::json!([0.3, 3.0])
    );
    let r = s["frequency_ratio_range"]
        .as_array()
        .expect("a ratio range")
        .iter()
        .filter_map(serde_json::Value::as_f64)
        .collect::<Vec<_>>();
    assert!(r.len() == 2 && r[0] < 1.0 && r[1] > 2.0_f64.sqrt(), "{s}");
    assert!((r[1] / r[0] - 10.0).abs() < 1e-9, "{s}");
    assert!(
        s["frequency_ratio"].is_null() && s["regime"].is_null() && s["amplitude"].is_null(),
        "{s}"
    );
    // And a study's row: "chirp_sweep", no ratio of one frequency.
    let csv = dir.path().join("chirp.csv");
    let out = Command::cargo_bin("acmlab")
        .expect("binary")
        .args(["study", "--vary", "excitation.voltage_amplitude_v=500"])
        .args(sweep)
        .args(["--cycles", "2", "--duration", "4", "--dt", "0.004", "--out"])
        .arg(&csv)
        .output()
        .expect("runs");
    assert!(out.status.success(), "{out:?}");
    let (table, cell) = first_row(&csv);
    assert_eq!(cell("regime"), "chirp_sweep", "{table}");
    assert_eq!(cell("r_operating"), "NaN", "{table}");
    assert_eq!(cell("amplitude_deg"), "NaN", "{table}");
}
