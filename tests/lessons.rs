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
    panel.ask = false;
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

#[test]
fn a_step_asks_first_plays_after_the_choice_and_says_which_was_right() {
    let state = Lab {
        lab: LabState::new(Preset::demonstrator(), true),
        lessons: LessonsPanel::default(),
    };
    let mut h = Harness::builder()
        .with_size(egui::vec2(420.0, 700.0))
        .build_ui_state(
            |ui, s: &mut Lab| s.lessons.ui(ui, &mut s.lab, &[], false),
            state,
        );
    h.run();
    h.get_by_label("4").click();
    h.run();
    assert!(h.query_by_label_contains("Predict first:").is_some());
    assert!(
        !h.state().lab.playback.playing,
        "the run waits for the prediction"
    );
    h.get_by_label_contains("C. It opens to about half").click();
    h.run();
    assert!(h.state().lab.playback.playing, "the choice plays the run");
    assert_eq!(h.state().lessons.picked, Some(Some(2)));
    let text = {
        let s = h.state_mut();
        wait_text(&mut s.lessons, &s.lab)
    };
    assert!(
        text.starts_with("Right: \"It opens to about half the stroke"),
        "{text}"
    );
    assert!(text.contains("lagging"), "{text}");
    // A wrong choice on the next step is told so, with the run's answer.
    h.get_by_label("Next").click();
    h.run();
    h.get_by_label_contains("A. It follows the voltage").click();
    h.run();
    let text = {
        let s = h.state_mut();
        wait_text(&mut s.lessons, &s.lab)
    };
    assert!(
        text.starts_with("Not quite: you chose \"It follows"),
        "{text}"
    );
    assert!(text.contains("Only the mean opening remains"), "{text}");
}

#[test]
fn the_teachers_guide_gives_this_mechanism_s_answers_and_numbers() {
    let dir = tempfile::tempdir().expect("tmp");
    let path = dir.path().join("guide.md");
    let out = Command::cargo_bin("acmlab")
        .expect("binary")
        .args(["lessons", "--guide"])
        .arg(&path)
        .output()
        .expect("lessons runs");
    assert!(out.status.success(), "{out:?}");
    let guide = std::fs::read_to_string(&path).expect("guide");
    let marked: Vec<&str> = guide
        .lines()
        .filter(|l| l.ends_with("← this mechanism"))
        .map(|l| &l[2..3])
        .collect();
    // The paper's behaviour: swings after a step, follows slowly, resonates at the mode,
    // half the stroke above √2, only the mean far above; then a shaped step hardly rings.
    assert_eq!(marked, ["B", "A", "B", "C", "D", "C"], "{guide}");
    for n in 1..=6 {
        assert!(guide.contains(&format!("## Step {n} ·")), "step {n}");
    }
    assert!(
        guide.contains("| flap mode at the operating point (375 V held"),
        "{guide}"
    );
    assert!(guide.matches("**Discuss.**").count() == 6);
    // Another counterweight: the guide's own numbers.
    let mut heavy = Preset::demonstrator();
    heavy.flap.counterweight_mass_kg = 0.056;
    let other = acmlab::lessons::guide::guide_markdown(&heavy, &mut |_, _| {}).expect("guide");
    let mode = |g: &str| {
        g.lines()
            .find(|l| l.starts_with("| flap mode at the start"))
            .map(String::from)
            .expect("the start mode's row")
    };
    assert_ne!(
        mode(&guide),
        mode(&other),
        "the heavier counterweight's mode"
    );
    assert!(other.contains("counterweight 56.0 g"), "{other}");
}
