//! The lessons: navigation, and texts that quote the run's own numbers — the same numbers
//! `acmlab simulate` reports for that run — and change when the user changes the run.

use std::time::{Duration, Instant};

use acmlab::app::lessons_panel::LessonsPanel;
use acmlab::app::run_view::RunView;
use acmlab::app::state::LabState;
use acmlab::model::{Preset, Waveform};
use assert_cmd::Command;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

struct Lab {
    lab: LabState,
    lessons: LessonsPanel,
}

#[test]
fn lessons_open_and_next_and_back_walk_the_five_steps() {
    let state = Lab {
        lab: LabState::new(Preset::demonstrator(), false),
        lessons: LessonsPanel::default(),
    };
    let mut h = Harness::builder()
        .with_size(egui::vec2(420.0, 600.0))
        .build_ui_state(
            |ui, s: &mut Lab| s.lessons.ui(ui, &mut s.lab, &[], false),
            state,
        );
    h.run();
    assert_eq!(h.state().lessons.current, None);
    h.get_by_label("1").click();
    h.run();
    assert_eq!(h.state().lessons.current, Some(1));
    assert_eq!(h.state().lab.preset.excitation.waveform, Waveform::Step);
    assert!(h.query_by_label_contains("The flap's own motion").is_some());
    for expected in 2..=5 {
        h.get_by_label("Next").click();
        h.run();
        assert_eq!(h.state().lessons.current, Some(expected));
    }
    assert_eq!(h.state().lab.preset.excitation.frequency_hz, 10.0);
    assert!(!h.state().lab.decompose);
    h.get_by_label("Back").click();
    h.run();
    assert_eq!(h.state().lessons.current, Some(4));
    assert_eq!(h.state().lab.preset.excitation.frequency_hz, 2.0);
    assert!(h.state().lab.decompose, "lesson 4 draws the decomposition");
}

fn wait_text(panel: &mut LessonsPanel, s: &LabState) -> String {
    let deadline = Instant::now() + Duration::from_secs(240);
    loop {
        let run = RunView::read(s);
        if let Some(text) = panel.text(s, &run.rows, run.done) {
            return text.expect("the lesson's run is explained");
        }
        assert!(Instant::now() < deadline, "the lesson's run did not finish");
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// The number right after `marker` in `text`.
fn number_after(text: &str, marker: &str) -> f64 {
    let rest = &text[text
        .find(marker)
        .unwrap_or_else(|| panic!("'{marker}' in: {text}"))
        + marker.len()..];
    let num: String = rest
        .trim_start()
        .chars()
        .take_while(|c| c.is_ascii_digit() || *c == '.' || *c == '-')
        .collect();
    num.parse()
        .unwrap_or_else(|_| panic!("a number after '{marker}' in: {text}"))
}

#[test]
fn the_over_critical_lesson_quotes_simulate_s_numbers_and_follows_a_frequency_change() {
    let mut s = LabState::new(Preset::demonstrator(), true);
    let mut panel = LessonsPanel::default();
    panel.open(4, &mut s);
    let text = wait_text(&mut panel, &s);

    let out = Command::cargo_bin("acmlab")
        .expect("binary")
        .args([
            "simulate",
            "--frequency",
            "2",
            "--cycles",
            "10",
            "--voltage",
            "750",
        ])
        .output()
        .expect("simulate runs");
    assert!(out.status.success());
    let stdout = String::from_utf8_lossy(&out.stdout);
    let mean = number_after(&stdout, "mean opening");
    let amplitude = number_after(&stdout, "oscillation      ±");
    assert!(
        (number_after(&text, "opens to a mean of") - mean).abs() < 0.05,
        "lesson: {text}\nsimulate: mean {mean}"
    );
    assert!(
        (number_after(&text, "oscillates around it ±") - amplitude).abs() < 0.05,
        "lesson: {text}\nsimulate: ±{amplitude}"
    );
    assert!(
        text.contains("r = 3.5"),
        "against the operating-point mode: {text}"
    );

    s.apply(|p| p.excitation.frequency_hz = 3.0).expect("valid");
    let changed = wait_text(&mut panel, &s);
    assert_ne!(changed, text, "the text follows the run");
    assert!(changed.starts_with("At 3.0 Hz"), "{changed}");
}
