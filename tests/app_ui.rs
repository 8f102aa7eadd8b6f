//! The panels driven headlessly (egui_kittest): what the user does reaches the parameters the
//! simulation receives, and invalid input is refused with its reason.

mod common;
use acmlab::app::panels::controls_ui;
use acmlab::app::state::LabState;
use acmlab::model::{Preset, Waveform};
use common::type_into;
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

fn harness(state: LabState) -> Harness<'static, LabState> {
    Harness::builder()
        .with_size(egui::vec2(420.0, 900.0))
        .build_ui_state(|ui, s: &mut LabState| controls_ui(ui, s), state)
}

fn lab() -> LabState {
    LabState::new(Preset::demonstrator(), false)
}

#[test]
fn a_paper_case_button_sets_voltage_frequency_cycles_shape_and_counterweight() {
    let mut s = lab();
    s.apply(|p| {
        p.excitation.voltage_amplitude_v = 400.0;
        p.excitation.frequency_hz = 3.0;
        p.excitation.cycles = 9;
        p.excitation.waveform = Waveform::Step;
        p.flap.counterweight_mass_kg = 0.06;
    })
    .expect("valid");
    let mut h = harness(s);
    h.run();
    let restarts = h.state().restarts;
    h.get_by_label("10 Hz").click();
    h.run();
    let e = &h.state().preset.excitation;
    assert_eq!(
        (e.voltage_amplitude_v, e.frequency_hz, e.cycles, e.waveform),
        (750.0, 10.0, 5, Waveform::Pulsating)
    );
    assert_eq!(
        h.state().preset.flap.counterweight_mass_kg,
        Preset::demonstrator().flap.counterweight_mass_kg
    );
    assert!(h.state().restarts > restarts, "the run restarts");
}

#[test]
fn moving_the_voltage_slider_changes_the_parameter_the_simulation_receives() {
    let mut h = harness(lab());
    h.run();
    h.get_by_role_and_label(Role::Slider, "voltage amplitude")
        .set_value_accesskit(500.0);
    h.run();
    assert_eq!(h.state().preset.excitation.voltage_amplitude_v, 500.0);
}

#[test]
fn typing_a_frequency_changes_the_parameter_the_simulation_receives() {
    let mut h = harness(lab());
    h.run();
    type_into(&mut h, "frequency, typed (Hz)", "0.5");
    assert_eq!(h.state().preset.excitation.frequency_hz, 0.5);
}

#[test]
fn an_invalid_entry_shows_its_reason_and_leaves_the_run_untouched() {
    let mut h = harness(lab());
    h.run();
    let restarts = h.state().restarts;
    type_into(&mut h, "voltage, typed (V)", "2000");
    assert_eq!(
        h.state().preset.excitation.voltage_amplitude_v,
        750.0,
        "refused"
    );
    assert_eq!(h.state().restarts, restarts, "no restart");
    assert!(
        h.query_by_label_contains("voltage_amplitude_v = 2000: the MFC allows -500 … 1500 V")
            .is_some(),
        "the reason is shown beside the field"
    );
    type_into(&mut h, "frequency, typed (Hz)", "abc");
    assert!(h.query_by_label_contains("'abc' is not a number").is_some());
    assert_eq!(h.state().preset.excitation.frequency_hz, 2.0);
}

/// The slider's value and rail as AccessKit reports them.
fn slider(h: &Harness<'static, LabState>, label: &str) -> (f64, f64, f64) {
    use egui_kittest::kittest::NodeT;
    let node = h.get_by_role_and_label(Role::Slider, label);
    let a = node.accesskit_node();
    (
        a.numeric_value().expect("a value"),
        a.min_numeric_value().expect("a lower end"),
        a.max_numeric_value().expect("an upper end"),
    )
}

#[test]
fn arrow_keys_move_a_slider_a_fiftieth_of_its_rail_and_a_five_hundredth_with_shift() {
    use acmlab::app::panels::slider_keys::{ARROW_STEP, FINE_ARROW_STEP};
    let mut h = harness(lab());
    h.run();
    let (u0, lo, hi) = slider(&h, "voltage amplitude");
    h.get_by_role_and_label(Role::Slider, "voltage amplitude")
        .focus();
    h.run();
    h.key_press(egui::Key::ArrowRight);
    h.run();
    let u1 = h.state().preset.excitation.voltage_amplitude_v;
    assert!(
        (u1 - (u0 + ARROW_STEP * (hi - lo))).abs() < 1e-9,
        "{u0} V → {u1} V on a rail {lo}…{hi} V"
    );
    h.key_press_modifiers(egui::Modifiers::SHIFT, egui::Key::ArrowRight);
    h.run();
    let u2 = h.state().preset.excitation.voltage_amplitude_v;
    assert!(
        (u2 - (u1 + FINE_ARROW_STEP * (hi - lo))).abs() < 1e-9,
        "Shift: {u1} V → {u2} V"
    );
    h.key_press(egui::Key::ArrowLeft);
    h.run();
    let u3 = h.state().preset.excitation.voltage_amplitude_v;
    assert!(
        (u3 - (u2 - ARROW_STEP * (hi - lo))).abs() < 1e-9,
        "{u2} V → {u3} V"
    );
    assert_eq!(
        slider(&h, "voltage amplitude").0,
        u3,
        "AccessKit reads the value"
    );

    // A logarithmic rail: a share of the logarithm's range.
    let (f0, flo, fhi) = slider(&h, "frequency");
    h.get_by_role_and_label(Role::Slider, "frequency").focus();
    h.run();
    h.key_press_modifiers(egui::Modifiers::SHIFT, egui::Key::ArrowRight);
    h.run();
    let f1 = h.state().preset.excitation.frequency_hz;
    let expected = f0 * (fhi / flo).powf(FINE_ARROW_STEP);
    assert!(
        (f1 / expected - 1.0).abs() < 1e-9,
        "{f0} Hz → {f1} Hz, not {expected}"
    );
}
