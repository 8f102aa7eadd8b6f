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
