//! The window's panels driven headlessly as a user drives them (egui_kittest): the transport,
//! the frequency response (run a sweep, click a point), measured data (import, estimate the
//! offset), a preset's save → load round trip, a preset with another cell count loaded while
//! the run plays, and the vector parameters of "Advanced".

mod common;
use common::type_into;
use std::time::{Duration, Instant};

use acmlab::app::compare::AbCompare;
use acmlab::app::panels::{measured_ui, mechanism_ui, presets_ui, transport_keys, transport_ui};
use acmlab::app::run_view::RunView;
use acmlab::app::state::LabState;
use acmlab::app::sweep_panel::SweepPanel;
use acmlab::model::Preset;
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

fn lab() -> LabState {
    LabState::new(Preset::demonstrator(), false)
}

const AVAILABLE_S: f64 = 5.0;
const DURATION_S: f64 = 10.0;
const STEP_S: f64 = 0.01;

fn transport_harness(state: LabState) -> Harness<'static, LabState> {
    Harness::builder()
        .with_size(egui::vec2(900.0, 320.0))
        .build_ui_state(
            |ui, s: &mut LabState| {
                transport_keys(ui.ctx(), s, AVAILABLE_S, STEP_S);
                transport_ui(ui, s, AVAILABLE_S, DURATION_S, STEP_S);
            },
            state,
        )
}

#[test]
fn the_transport_keys_and_buttons_play_step_reset_change_speed_scrub_and_loop() {
    let mut h = transport_harness(lab());
    h.run();
    assert!(h.state().playback.playing, "a new lab plays");
    h.key_press(egui::Key::Space);
    h.run();
    assert!(!h.state().playback.playing, "Space pauses");
    h.key_press(egui::Key::Space);
    h.run();
    assert!(h.state().playback.playing, "Space plays again");

    h.state_mut().playback.time_s = 1.0;
    h.key_press(egui::Key::ArrowRight);
    h.run();
    assert!(!h.state().playback.playing, "→ pauses");
    assert!(
        (h.state().playback.time_s - 1.01).abs() < 1e-9,
        "→ steps one snapshot"
    );

    let restarts = h.state().restarts;
    h.key_press(egui::Key::Backspace);
    h.run();
    assert_eq!(h.state().restarts, restarts + 1, "Backspace restarts");
    assert_eq!(h.state().playback.time_s, 0.0);

    h.get_by_label("play").click();
    h.run();
    assert!(h.state().playback.playing, "the play button");
    h.get_by_label("step").click();
    h.run();
    assert!(!h.state().playback.playing && (h.state().playback.time_s - 0.01).abs() < 1e-9);

    h.get_by_role_and_label(Role::Slider, "time")
        .set_value_accesskit(3.5);
    h.run();
    assert!((h.state().playback.time_s - 3.5).abs() < 1e-9, "scrubbing");
    h.get_by_role_and_label(Role::Slider, "time")
        .set_value_accesskit(9.0);
    h.run();
    assert!(
        h.state().playback.time_s <= AVAILABLE_S,
        "no scrubbing past what is simulated"
    );

    h.get_by_label("loop").click();
    h.run();
    assert!(h.state().playback.looping);
    let s = h.state_mut();
    s.playback.playing = true;
    s.playback.time_s = DURATION_S - 1e-3;
    s.advance(1.0, DURATION_S, DURATION_S);
    assert_eq!(s.playback.time_s, 0.0, "looping starts again at the end");

    h.get_by_label("speed").click();
    h.run();
    h.run();
    h.get_by_label("2×").click();
    h.run();
    h.run();
    assert_eq!(h.state().playback.speed, 2.0, "speed from the combo box");
}

struct ResponseLab {
    lab: LabState,
    sweep: SweepPanel,
}

#[test]
fn a_sweep_fills_the_frequency_response_and_clicking_a_point_runs_that_frequency() {
    let mut sweep = SweepPanel::default();
    sweep.set_range(0.5, 3.0, 2);
    let state = ResponseLab { lab: lab(), sweep };
    let mut h = Harness::builder()
        .with_size(egui::vec2(420.0, 420.0))
        .build_ui_state(
            |ui, s: &mut ResponseLab| {
                let f0 = s
                    .lab
                    .analogue
                    .as_ref()
                    .map_or(f64::NAN, |a| a.natural_frequency_hz);
                let current = s.lab.preset.excitation.frequency_hz;
                if let Some(f) = s.sweep.ui(ui, &s.lab.preset, f0, current, 150.0) {
                    s.lab
                        .apply(|p| p.excitation.frequency_hz = f)
                        .expect("a swept frequency is valid");
                }
            },
            state,
        );
    h.run();
    assert!(h.state().sweep.drawn_points().is_empty());
    h.get_by_label("Run sweep").click();
    h.run();
    let deadline = Instant::now() + Duration::from_secs(300);
    while h.state().sweep.is_running() || h.state().sweep.results().len() < 2 {
        assert!(Instant::now() < deadline, "the sweep did not finish");
        std::thread::sleep(Duration::from_millis(100));
        h.run();
    }
    h.run();
    let results = h.state().sweep.results();
    assert_eq!(results.len(), 2, "both frequencies simulated");
    assert!(
        results.iter().all(|p| p.amplitude_deg > 0.0),
        "the curve has amplitudes"
    );
    let drawn = h.state().sweep.drawn_points().to_vec();
    assert_eq!(drawn.len(), 2, "both points drawn");
    let (pos, f) = drawn[1];
    assert_ne!(h.state().lab.preset.excitation.frequency_hz, f);
    let restarts = h.state().lab.restarts;
    common::click_at(&mut h, pos, 1);
    assert_eq!(
        h.state().lab.preset.excitation.frequency_hz,
        f,
        "clicking the point runs its frequency"
    );
    assert!(h.state().lab.restarts > restarts, "the run restarts");
}

/// The "simulated" flap angle the measured-data test compares with, °.
fn simulated_curve() -> (Vec<f64>, Vec<f64>) {
    let t: Vec<f64> = (0..=1000).map(|i| i as f64 * 0.01).collect();
    let y = t
        .iter()
        .map(|t| 10.0 * (1.0 - (-0.7 * t).exp() * (4.7 * t).cos()))
        .collect();
    (t, y)
}

struct MeasuredLab {
    lab: LabState,
    t: Vec<f64>,
    y: Vec<f64>,
}

#[test]
fn an_imported_measurement_with_a_known_delay_shows_that_offset_and_a_zero_rms() {
    let (t, y) = simulated_curve();
    // The tracker started 0.42 s before the simulation's t = 0 and adds a header line.
    let dir = tempfile::tempdir().expect("tmp");
    let path = dir.path().join("pontos.csv");
    let mut text = String::from("time_s;flap_deg\n");
    for (ti, yi) in t.iter().zip(&y).filter(|(ti, _)| **ti <= 8.0) {
        text.push_str(&format!("{};{}\n", ti + 0.42, yi).replace('.', ","));
    }
    std::fs::write(&path, text).expect("write");
    let state = MeasuredLab { lab: lab(), t, y };
    let mut h = Harness::builder()
        .with_size(egui::vec2(420.0, 300.0))
        .build_ui_state(
            |ui, s: &mut MeasuredLab| measured_ui(ui, &mut s.lab, &s.t, &s.y),
            state,
        );
    h.run();
    type_into(&mut h, "measured CSV", &path.display().to_string());
    h.get_by_label("Import").click();
    h.run();
    assert!(
        h.state().lab.measured.is_some(),
        "{:?}",
        h.state().lab.message
    );
    h.get_by_label("estimate offset").click();
    h.run();
    h.run();
    assert!(
        (h.state().lab.measured_offset_s + 0.42).abs() < 2e-3,
        "offset {}",
        h.state().lab.measured_offset_s
    );
    assert!(h.query_by_label_contains("offset -0.420 s").is_some());
    assert!(
        h.query_by_label_contains("RMS difference to the simulation 0.00")
            .is_some(),
        "the RMS at the estimated offset is the known zero"
    );
}

#[test]
fn a_saved_preset_loads_back_with_its_values() {
    let dir = tempfile::tempdir().expect("tmp");
    let path = dir.path().join("heavier.toml");
    let mut s = lab();
    s.apply(|p| {
        p.flap.counterweight_mass_kg = 0.0555;
        p.excitation.frequency_hz = 1.25;
    })
    .expect("valid");
    let saved = s.preset.clone();
    let mut h = Harness::builder()
        .with_size(egui::vec2(420.0, 200.0))
        .build_ui_state(|ui, s: &mut LabState| presets_ui(ui, s), s);
    h.run();
    type_into(&mut h, "file", &path.display().to_string());
    h.get_by_label("Save").click();
    h.run();
    assert!(path.exists(), "{:?}", h.state().message);
    h.state_mut()
        .apply(|p| *p = Preset::demonstrator())
        .expect("valid");
    assert_ne!(h.state().preset, saved);
    h.get_by_label("Load").click();
    h.run();
    assert_eq!(h.state().preset, saved, "{:?}", h.state().message);
    assert!(
        h.state()
            .message
            .as_ref()
            .is_some_and(|(m, err)| !err && m.starts_with("loaded"))
    );
}

/// Waits until the worker runs the lab's current preset and has simulated `at_least_s`.
fn wait_for_run(s: &LabState, at_least_s: f64) -> RunView {
    let deadline = Instant::now() + Duration::from_secs(120);
    loop {
        let run = RunView::read(s);
        if let Some(e) = &run.error {
            panic!("the run failed: {e}");
        }
        if run.snapshot.is_some() && (run.available_s >= at_least_s || run.done) {
            return run;
        }
        assert!(Instant::now() < deadline, "no run of the current preset");
        std::thread::sleep(Duration::from_millis(20));
    }
}

#[test]
fn a_preset_with_another_active_cell_count_loaded_while_playing_runs_on_its_own_layout() {
    let mut s = LabState::new(Preset::demonstrator(), true);
    let first = wait_for_run(&s, 0.2);
    let cells_before = first.snapshot.as_ref().expect("snapshot").bends_rad[0].len();
    let mut refined = Preset::demonstrator();
    refined.simulation.active_cells = Some(4);
    acmlab::model::validate(&refined).expect("4 active cells are valid");
    let dir = tempfile::tempdir().expect("tmp");
    let path = dir.path().join("refined.toml");
    std::fs::write(&path, refined.to_toml_string()).expect("write");
    s.playback.playing = true;
    s.playback.time_s = 0.1;
    s.load_preset(&path);
    assert_eq!(s.preset, refined, "{:?}", s.message);
    // Right after the load the old record must not be shown on the new layout.
    let just_after = RunView::read(&s);
    if let Some(snap) = &just_after.snapshot {
        assert_eq!(snap.bends_rad[0].len(), refined_elements(&refined));
    }
    let run = wait_for_run(&s, 0.2);
    let cells_after = run.snapshot.as_ref().expect("snapshot").bends_rad[0].len();
    assert_eq!(cells_after, refined_elements(&refined));
    assert_ne!(cells_after, cells_before, "the layout changed");
    // The view builds its scene for the new layout without complaint.
    let layout = acmlab::sim::layout::Layout::new(&s.preset);
    let scene = acmlab::view::build_scene(
        &s.preset,
        &layout,
        run.snapshot.as_ref().expect("snapshot"),
        &[],
        &s.overlays,
    );
    assert!(!scene.instances.is_empty());
}

fn refined_elements(p: &Preset) -> usize {
    acmlab::sim::layout::Layout::new(p)
        .frame_chain
        .elements
        .len()
}

fn advanced_harness(state: LabState) -> Harness<'static, LabState> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(520.0, 2400.0))
        .build_ui_state(|ui, s: &mut LabState| mechanism_ui(ui, s), state);
    h.run();
    h.get_by_label("Advanced: every parameter").click();
    h.run();
    h
}

#[test]
fn the_vector_parameters_are_edited_in_advanced_and_validated_like_the_scalars() {
    let mut h = advanced_harness(lab());
    let before = h.state().preset.actuator.element_lengths_m.clone();
    let mut lengths: Vec<String> = before.iter().map(|l| format!("{}", l * 1e3)).collect();
    lengths[0] = "15".into();
    type_into(&mut h, "lengths L_j (mm)", &lengths.join(", "));
    let after = &h.state().preset.actuator.element_lengths_m;
    assert!((after[0] - 0.015).abs() < 1e-12, "{after:?}");
    assert_eq!(after.len(), before.len());

    let restarts = h.state().restarts;
    lengths[1] = "-3".into();
    type_into(&mut h, "lengths L_j (mm)", &lengths.join(", "));
    assert!(
        (h.state().preset.actuator.element_lengths_m[1] - before[1]).abs() < 1e-12,
        "a negative length is refused"
    );
    assert_eq!(h.state().restarts, restarts, "no restart");
    assert!(
        h.query_by_label_contains("actuator.element_lengths_m[1]")
            .is_some(),
        "the reason names the element"
    );

    // The clamp positions, typed in mm.
    let y0 = h.state().preset.geometry.frame_clamp_m[1];
    type_into(&mut h, "A0 y (mm)", &format!("{}", y0 * 1e3 - 0.5));
    assert!((h.state().preset.geometry.frame_clamp_m[1] - (y0 - 0.5e-3)).abs() < 1e-12);

    // Switching every MFC off is refused with the validator's reason.
    let active: Vec<usize> = h
        .state()
        .preset
        .actuator
        .element_active
        .iter()
        .enumerate()
        .filter_map(|(j, a)| a.then_some(j))
        .collect();
    for j in &active {
        h.get_by_role_and_label(Role::CheckBox, &format!("{}", j + 1))
            .click();
        h.run();
    }
    let still_active = h
        .state()
        .preset
        .actuator
        .element_active
        .iter()
        .filter(|a| **a)
        .count();
    assert!(still_active >= 1, "the last MFC cannot be switched off");
    assert!(
        h.state()
            .entries
            .get("actuator.element_active")
            .is_some_and(|(_, e)| e.is_some()),
        "the reason is shown"
    );
}

/// Waits, running the harness, until the lab's current preset has its complete run.
fn wait_until_complete<T>(h: &mut Harness<'_, T>, lab: impl Fn(&T) -> &LabState) -> RunView {
    let deadline = Instant::now() + Duration::from_secs(120);
    loop {
        h.run();
        let run = RunView::read(lab(h.state()));
        if let Some(e) = &run.error {
            panic!("the run failed: {e}");
        }
        if run.complete_for(&lab(h.state()).preset) {
            return run;
        }
        assert!(Instant::now() < deadline, "the run did not complete");
        std::thread::sleep(Duration::from_millis(20));
    }
}

#[test]
fn a_run_pinned_as_b_is_summarised_beside_the_next_one_until_cleared() {
    // The paper's case buttons come before the comparison in the same frame, as in the window:
    // a click there must not let A be summarised from the previous run's rows.
    let mut h = Harness::builder()
        .with_size(egui::vec2(520.0, 700.0))
        .build_ui_state(
            |ui, (s, ab): &mut (LabState, AbCompare)| {
                let run = RunView::read(s);
                presets_ui(ui, s);
                let done = run.complete_for(&s.preset);
                ab.ui(ui, s, &run.rows, done);
            },
            (
                LabState::new(Preset::demonstrator(), true),
                AbCompare::default(),
            ),
        );
    wait_until_complete(&mut h, |t| &t.0);
    h.run();
    h.get_by_label("Pin as B").click();
    h.run();
    let b_frequency = h
        .state()
        .1
        .pinned
        .as_ref()
        .map(|b| b.preset.excitation.frequency_hz);
    assert_eq!(b_frequency, Some(2.0), "the default run (2 Hz) is B");

    h.get_by_label("0.5 Hz").click();
    let a_run = wait_until_complete(&mut h, |t| &t.0);
    h.run();
    assert!(
        h.query_by_label_contains("B (ghost, dashed): 750 V pulsating 2.000 Hz")
            .is_some(),
        "B is named"
    );
    let (lab, ab) = h.state_mut();
    let lines = ab
        .summary_lines(&lab.preset, &a_run.rows, true)
        .expect("A and B are summarised");
    let t: Vec<f64> = a_run.rows.iter().map(|r| r.t).collect();
    let y: Vec<f64> = a_run.rows.iter().map(|r| r.flap_deg).collect();
    let a = acmlab::lessons::LessonRun::analyse(&lab.preset, &t, &y).expect("A analyses");
    let b = ab
        .pinned
        .as_ref()
        .and_then(|b| b.analysis.as_ref().ok())
        .expect("B analysed");
    let peak = lines.iter().find(|l| l.0 == "peak").expect("a peak line");
    assert_eq!(
        peak.1,
        format!("{:.2}°", a.summary.peak),
        "A's peak is this run's"
    );
    assert_eq!(
        peak.2,
        format!("{:.2}°", b.summary.peak),
        "B's peak is the pinned run's"
    );
    let mean = lines
        .iter()
        .find(|l| l.0 == "mean opening")
        .expect("a mean line");
    assert_eq!(mean.1, format!("{:.2}°", a.summary.mean));
    assert_ne!(mean.1, mean.2, "0.5 Hz and 2 Hz open the flap differently");
    assert!(
        (a.summary.peak - b.summary.peak).abs() > 0.5,
        "the two runs have the same peak: A is not the new run"
    );

    h.get_by_label("clear B").click();
    h.run();
    assert!(h.state().1.pinned.is_none(), "clear B drops it");
}

#[test]
fn fit_in_the_measured_data_section_finds_a_changed_d33_and_apply_puts_it_in_the_preset() {
    use acmlab::app::fit_panel::FitPanel;
    let mut preset = Preset::demonstrator();
    preset.excitation.frequency_hz = 1.0;
    preset.excitation.cycles = 3;
    let mut truth = preset.clone();
    truth.actuator.d33_m_per_v *= 0.9;
    let mut sim = acmlab::sim::Simulation::new(&truth).expect("builds");
    sim.run_until(7.0).expect("runs");
    let rec = sim.recorder();
    let (t, y) = (
        rec.series("t_s").expect("t"),
        rec.series("flap_deg").expect("φ"),
    );
    let dir = tempfile::tempdir().expect("tmp");
    let path = dir.path().join("m.csv");
    let mut text = String::from("t_s,angle_deg\n");
    // The recording starts 0.8 s before the burst: from a shift of 0 the solver lands in a
    // wrong minimum (the window did, before it estimated the start shift like the CLI).
    for i in 0..700 {
        let ti = i as f64 * 0.01;
        let v = acmlab::analysis::measured::interpolate(&t, &y, (ti - 0.8).max(0.0));
        text.push_str(&format!("{ti},{v}\n"));
    }
    std::fs::write(&path, text).expect("write");
    let mut lab = LabState::new(preset, false);
    lab.load_measured(&path);
    assert!(lab.measured.is_some());
    let mut h = Harness::builder()
        .with_size(egui::vec2(600.0, 500.0))
        .build_ui_state(
            |ui, (s, f): &mut (LabState, FitPanel)| f.ui(ui, s),
            (lab, FitPanel::default()),
        );
    h.run();
    h.get_by_label("MFC d33").click();
    h.run();
    h.get_by_label("Fit").click();
    h.step();
    h.step();
    assert!(h.state().1.is_running(), "the fit runs in the background");
    let deadline = Instant::now() + Duration::from_secs(300);
    while h.state().1.result.is_none() {
        assert!(Instant::now() < deadline, "the fit did not finish");
        std::thread::sleep(Duration::from_millis(50));
        h.step();
    }
    h.run();
    let fitted = match &h.state().1.result {
        Some(Ok(r)) => r.parameters[0].value,
        Some(Err(e)) => panic!("no fit: {e}"),
        None => unreachable!(),
    };
    let want = 4.6e-10 * 0.9;
    assert!(
        (fitted / want - 1.0).abs() < 0.01,
        "d33 fitted {fitted}, true {want}"
    );
    h.get_by_label("Apply").click();
    h.run();
    let applied = h.state().0.preset.actuator.d33_m_per_v;
    assert_eq!(
        applied, fitted,
        "Apply puts the fitted value into the preset"
    );
}

/// The whole window (every panel, the worker, the tab row) on a harness, without eframe or a
/// GPU: built on the harness's own context at the first frame. It repaints while its worker
/// simulates, so it is stepped (`run_steps`), never run until it settles. Look and zoom are kept in a
/// file of the test's own.
fn window_harness(
    preset: Preset,
    settings: &std::path::Path,
) -> Harness<'static, Option<acmlab::app::LabApp>> {
    window_harness_with(
        preset,
        acmlab::app::GuiOptions {
            settings_file: Some(settings.to_path_buf()),
            predict: false,
            paused: true,
            ..Default::default()
        },
    )
}

fn window_harness_with(
    preset: Preset,
    options: acmlab::app::GuiOptions,
) -> Harness<'static, Option<acmlab::app::LabApp>> {
    Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .build_ui_state(
            move |ui, app: &mut Option<acmlab::app::LabApp>| {
                app.get_or_insert_with(|| {
                    acmlab::app::LabApp::with_context(
                        ui.ctx(),
                        None,
                        preset.clone(),
                        options.clone(),
                    )
                })
                .window_ui(ui, None);
            },
            None,
        )
}

fn window<'a>(h: &'a Harness<'_, Option<acmlab::app::LabApp>>) -> &'a acmlab::app::LabApp {
    h.state().as_ref().expect("built at the first frame")
}

#[test]
fn in_the_whole_window_the_response_tab_runs_a_sweep_and_a_click_on_a_point_runs_it() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut h = window_harness(Preset::demonstrator(), &dir.path().join("window.toml"));
    h.run_steps(2);
    assert!(window(&h).response_points().is_empty());
    h.get_by_label("Frequency response").click();
    h.run_steps(2);
    h.get_by_label("points").set_value_accesskit(2.0);
    h.get_by_label("from Hz").set_value_accesskit(0.5);
    h.get_by_label("to Hz").set_value_accesskit(3.0);
    h.run_steps(2);
    h.get_by_label("Run sweep").click();
    h.run_steps(2);
    let deadline = Instant::now() + Duration::from_secs(300);
    // The sweep ends a moment after its last point arrives; only then its progress row goes
    // and the plot moves: the point's position is read once the window has drawn that.
    while window(&h).response_points().len() < 2 || window(&h).sweep_running() {
        assert!(Instant::now() < deadline, "the sweep did not finish");
        std::thread::sleep(Duration::from_millis(100));
        h.run_steps(2);
    }
    h.run_steps(2);
    let (pos, f) = window(&h).response_points()[1];
    assert!(
        (f - 3.0).abs() < 1e-9,
        "the sweep's last point is 3 Hz: {f}"
    );
    let before = window(&h).state().preset.excitation.frequency_hz;
    assert_ne!(before, f);
    let restarts = window(&h).state().restarts;
    common::click_at(&mut h, pos, 2);
    let state = window(&h).state();
    assert_eq!(
        state.preset.excitation.frequency_hz, f,
        "clicking the point in the window runs its frequency"
    );
    assert!(state.restarts > restarts, "the window's run restarts");
}

#[test]
fn every_control_of_the_whole_window_has_an_accessible_name() {
    let dir = tempfile::tempdir().expect("temp dir");
    let sections = [
        "modes",
        "hysteresis",
        "measured",
        "view",
        "advanced",
        "performance",
    ];
    let mut h = window_harness_with(
        Preset::demonstrator(),
        acmlab::app::GuiOptions {
            settings_file: Some(dir.path().join("window.toml")),
            paused: true,
            open_panels: sections.iter().map(|s| s.to_string()).collect(),
            lesson: Some(2),
            predict: true,
            ..Default::default()
        },
    );
    h.run_steps(3);
    let unnamed = h.unnamed_widgets();
    assert!(unnamed.is_empty(), "3D view tab: {unnamed:#?}");
    let valueless = controls_without_value(&h);
    assert!(valueless.is_empty(), "3D view tab: {valueless:#?}");
    h.get_by_label("Frequency response").click();
    h.run_steps(3);
    let unnamed = h.unnamed_widgets();
    assert!(unnamed.is_empty(), "response tab: {unnamed:#?}");
    let valueless = controls_without_value(&h);
    assert!(valueless.is_empty(), "response tab: {valueless:#?}");
}

/// Sliders and number fields without a numeric value, boxes and text fields without a text
/// value, check boxes without a state: what a screen reader could name but not read.
fn controls_without_value(h: &Harness<'_, Option<acmlab::app::LabApp>>) -> Vec<String> {
    use egui_kittest::kittest::NodeT;
    h.root()
        .children_recursive()
        .map(|n| n.accesskit_node())
        .filter(|a| !a.is_hidden())
        .filter(|a| match a.role() {
            Role::Slider | Role::SpinButton => a.numeric_value().is_none(),
            Role::ComboBox | Role::TextInput => a.value().is_none(),
            Role::CheckBox => a.toggled().is_none(),
            _ => false,
        })
        .map(|a| format!("{:?} {:?}", a.role(), a.label()))
        .collect()
}

#[test]
fn a_live_context_line_says_what_drives_the_flap_and_follows_the_frequency() {
    use egui_kittest::kittest::NodeT;
    let dir = tempfile::tempdir().expect("temp dir");
    let mut h = window_harness(Preset::demonstrator(), &dir.path().join("window.toml"));
    h.run_steps(3);
    let live = |h: &Harness<'_, Option<acmlab::app::LabApp>>| -> Vec<String> {
        h.root()
            .children_recursive()
            .map(|n| n.accesskit_node())
            .filter(|a| a.role() == Role::Label && a.live() == egui::accesskit::Live::Polite)
            .filter_map(|a| a.value())
            .collect()
    };
    let lines = live(&h);
    assert_eq!(lines.len(), 1, "one live line: {lines:?}");
    assert!(
        lines[0].starts_with("driven at 3.51 × the flap mode at the operating point")
            && lines[0].ends_with(": over-critical"),
        "2 Hz on the demonstrator: {}",
        lines[0]
    );
    h.get_by_role_and_label(Role::Slider, "frequency")
        .set_value_accesskit(0.2);
    h.run_steps(3);
    let lines = live(&h);
    assert!(
        lines[0].starts_with("driven at 0.35 × ") && lines[0].ends_with(": under-critical"),
        "0.2 Hz: {}",
        lines[0]
    );
}

/// A Saltelli study's table on disk whose amplitude is the first key's value alone (so its S1
/// and ST are 1 and the second key's 0), with its manifest.
fn saltelli_table(dir: &std::path::Path) -> std::path::PathBuf {
    use acmlab::study::design::{Design, plan};
    use acmlab::study::table::{Manifest, Rows, columns, row, write_table};
    use acmlab::study::{Factor, Level, OUTPUTS, PointOutcome, Shard};
    let factors = vec![
        Factor::parse("flap.counterweight_mass_kg=0.044:0.052").expect("factor"),
        Factor::parse("excitation.voltage_amplitude_v=500:900").expect("factor"),
    ];
    let design = Design::Saltelli {
        n: 64,
        second_order: false,
    };
    let p = plan(&factors, design, 1).expect("plan");
    let amplitude = OUTPUTS
        .iter()
        .position(|o| *o == "amplitude_deg")
        .expect("amplitude");
    let mut rows = Rows::new();
    for (i, levels) in p.levels.iter().enumerate() {
        let Level::Number(mass) = levels[0] else {
            panic!("a number")
        };
        let mut values = [1.0; OUTPUTS.len()];
        values[amplitude] = mass * 1000.0;
        let o = PointOutcome {
            values,
            regime: "under-critical".into(),
            status: "ok".into(),
            wall_time_s: 0.1,
        };
        rows.insert(i, row(i, levels, &o));
    }
    let out = dir.join("saltelli.csv");
    write_table(&out, &columns(&factors), &rows).expect("table");
    let spec = serde_json::json!({
        "base_preset": "",
        "factors": factors.iter().map(|f| serde_json::json!({"key": f.key, "levels": f.levels.spec_text()})).collect::<Vec<_>>(),
        "design": design.label(),
        "seed": 1,
    });
    Manifest::new(spec, p.len(), Shard::default(), &factors)
        .write_beside(&out)
        .expect("manifest");
    out
}

#[test]
fn the_study_view_opens_a_saltelli_table_and_shows_its_indices() {
    use acmlab::app::study_panel::StudyPanel;
    let dir = tempfile::tempdir().expect("tmp");
    let path = saltelli_table(dir.path());
    let mut h = Harness::builder()
        .with_size(egui::vec2(520.0, 600.0))
        .build_ui_state(|ui, p: &mut StudyPanel| p.ui(ui), StudyPanel::default());
    h.run();
    type_into(&mut h, "Table", &path.display().to_string());
    h.get_by_label("Open").click();
    h.run();
    let indices = match &h.state().indices {
        Some(Ok(i)) => i.clone(),
        other => panic!("no indices: {:?}", other.as_ref().map(|r| r.as_ref().err())),
    };
    let s = &indices.outputs[0].1;
    assert_eq!(indices.outputs[0].0, "amplitude_deg");
    assert!(
        (s.s1[0] - 1.0).abs() < 0.05 && (s.st[0] - 1.0).abs() < 0.05,
        "{s:?}"
    );
    assert!(s.s1[1].abs() < 0.05 && s.st[1].abs() < 0.05, "{s:?}");
    // The summary and the table are on screen.
    h.get_by_label_contains("256 points (saltelli:64), 2 keys: 256 ok");
    h.get_by_label_contains("flap.counterweight_mass_kg");
    h.get_by_label_contains("Sobol indices of amplitude_deg (N = 64");
    // A table that is not a Saltelli sample says why there are no indices.
    std::fs::remove_file(path.with_extension("csv.manifest.json")).ok();
    let text = std::fs::read_to_string(&path).expect("table");
    let lines: Vec<&str> = text.lines().take(20).collect();
    std::fs::write(&path, lines.join("\n") + "\n").expect("cut");
    h.state_mut().open(&path);
    h.run();
    h.get_by_label_contains("No Sobol indices");
}
