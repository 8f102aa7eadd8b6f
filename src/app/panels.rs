//! The control panels: excitation, mechanism (with every parameter under "Advanced"), presets
//! and transport. Each takes the `Ui` and the [`LabState`]; invalid input is refused with its
//! reason beside the field and never reaches the simulation.

use egui::{Color32, RichText, Ui};

use super::state::{LabState, PAPER_FREQUENCIES_HZ};
use crate::model::{Derived, Preset, Waveform};

/// A scalar parameter of the preset, for the "Advanced" table.
struct Param {
    key: &'static str,
    label: &'static str,
    unit: &'static str,
    get: fn(&Preset) -> f64,
    set: fn(&mut Preset, f64),
}

macro_rules! param {
    ($key:literal, $label:literal, $unit:literal, $($path:ident).+) => {
        Param { key: $key, label: $label, unit: $unit, get: |p| p.$($path).+, set: |p, v| p.$($path).+ = v }
    };
}

fn advanced_params() -> Vec<(&'static str, Vec<Param>)> {
    vec![
        (
            "Actuator layers",
            vec![
                param!(
                    "actuator.passive_thickness_m",
                    "CFC thickness H_p",
                    "m",
                    actuator.passive_thickness_m
                ),
                param!(
                    "actuator.active_thickness_m",
                    "MFC thickness H_a",
                    "m",
                    actuator.active_thickness_m
                ),
                param!(
                    "actuator.passive_width_m",
                    "CFC width B_p",
                    "m",
                    actuator.passive_width_m
                ),
                param!(
                    "actuator.active_width_m",
                    "MFC width B_a",
                    "m",
                    actuator.active_width_m
                ),
                param!(
                    "actuator.passive_density_kg_m3",
                    "CFC density ρ_p",
                    "kg/m³",
                    actuator.passive_density_kg_m3
                ),
                param!(
                    "actuator.active_density_kg_m3",
                    "MFC density ρ_a",
                    "kg/m³",
                    actuator.active_density_kg_m3
                ),
                param!(
                    "actuator.passive_youngs_modulus_pa",
                    "CFC modulus E_p",
                    "Pa",
                    actuator.passive_youngs_modulus_pa
                ),
                param!(
                    "actuator.active_youngs_modulus_pa",
                    "MFC modulus E_a",
                    "Pa",
                    actuator.active_youngs_modulus_pa
                ),
                param!(
                    "actuator.passive_damping_grade",
                    "damping grade D_p",
                    "–",
                    actuator.passive_damping_grade
                ),
                param!(
                    "actuator.active_damping_grade",
                    "damping grade D_a",
                    "–",
                    actuator.active_damping_grade
                ),
                param!(
                    "actuator.d33_m_per_v",
                    "piezo constant d33",
                    "m/V",
                    actuator.d33_m_per_v
                ),
                param!(
                    "actuator.electrode_spacing_m",
                    "electrode spacing t_IDE",
                    "m",
                    actuator.electrode_spacing_m
                ),
            ],
        ),
        (
            "Geometry",
            vec![
                param!(
                    "geometry.frame_clamp_angle_deg",
                    "λ12 at A0",
                    "°",
                    geometry.frame_clamp_angle_deg
                ),
                param!(
                    "geometry.frame_actuator_curvature_per_m",
                    "κ0 of A0A",
                    "1/m",
                    geometry.frame_actuator_curvature_per_m
                ),
                param!(
                    "geometry.flap_clamp_angle_deg",
                    "λ34 at B",
                    "°",
                    geometry.flap_clamp_angle_deg
                ),
                param!(
                    "geometry.flap_actuator_curvature_per_m",
                    "κ0 of AB",
                    "1/m",
                    geometry.flap_actuator_curvature_per_m
                ),
            ],
        ),
        (
            "Flap",
            vec![
                param!("flap.length_m", "length", "m", flap.length_m),
                param!("flap.width_m", "width", "m", flap.width_m),
                param!("flap.thickness_m", "thickness", "m", flap.thickness_m),
                param!("flap.mass_kg", "plate mass", "kg", flap.mass_kg),
                param!(
                    "flap.clamp_mass_kg",
                    "clamp block mass",
                    "kg",
                    flap.clamp_mass_kg
                ),
                param!(
                    "flap.bearing_damping_n_m_s_per_rad",
                    "bearing damping",
                    "N·m·s/rad",
                    flap.bearing_damping_n_m_s_per_rad
                ),
                param!(
                    "environment.gravity_m_s2",
                    "gravity",
                    "m/s²",
                    environment.gravity_m_s2
                ),
            ],
        ),
    ]
}

fn fmt(v: f64) -> String {
    if v != 0.0 && (v.abs() < 1e-3 || v.abs() >= 1e6) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// A typed-in number for `key`: applied when Enter is pressed or the field loses focus, if the
/// whole preset stays valid; otherwise the reason is shown beside it.
fn number_field(
    ui: &mut Ui,
    s: &mut LabState,
    key: &str,
    label: &str,
    value: f64,
    set: fn(&mut Preset, f64),
) {
    let label = ui.label(label);
    let entry = s
        .entries
        .entry(key.to_string())
        .or_insert_with(|| (fmt(value), None));
    if entry.1.is_none() && !ui.memory(|m| m.has_focus(ui.scope_id().with(key))) {
        entry.0 = fmt(value);
    }
    let response = ui
        .add(
            egui::TextEdit::singleline(&mut entry.0)
                .id(ui.scope_id().with(key))
                .desired_width(96.0),
        )
        .labelled_by(label.id);
    let commit = response.lost_focus()
        || (response.has_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)));
    if commit {
        let text = entry.0.trim().replace(',', ".");
        let outcome = match text.parse::<f64>() {
            Err(_) => Err(format!("'{}' is not a number", entry.0.trim())),
            Ok(v) => s.apply(|p| set(p, v)),
        };
        let entry = s.entries.entry(key.to_string()).or_default();
        entry.1 = outcome.err();
        if entry.1.is_none() {
            entry.0 = text;
        }
    }
    if let Some((_, Some(err))) = s.entries.get(key) {
        ui.label(
            RichText::new(err)
                .color(Color32::from_rgb(230, 80, 70))
                .small(),
        );
    }
}

fn report(s: &mut LabState, result: Result<(), String>) {
    if let Err(e) = result {
        s.message = Some((e, true));
    }
}

/// Voltage, frequency, cycles and signal shape.
pub fn excitation_ui(ui: &mut Ui, s: &mut LabState) {
    let e = s.preset.excitation.clone();
    let (lo, hi) = match e.waveform {
        Waveform::Sine => (0.0, e.voltage_max_v.min(-e.voltage_min_v)),
        _ => (e.voltage_min_v, e.voltage_max_v),
    };
    let mut u = e.voltage_amplitude_v;
    if ui
        .add(
            egui::Slider::new(&mut u, lo..=hi)
                .suffix(" V")
                .step_by(1.0)
                .text("voltage amplitude"),
        )
        .changed()
    {
        let r = s.apply(|p| p.excitation.voltage_amplitude_v = u);
        report(s, r);
    }
    ui.horizontal(|ui| {
        number_field(
            ui,
            s,
            "excitation.voltage_amplitude_v",
            "voltage, typed (V)",
            u,
            |p, v| p.excitation.voltage_amplitude_v = v,
        );
    });
    ui.label(
        RichText::new(format!(
            "MFC allows {lo} … {hi} V ({})",
            if e.waveform == Waveform::Sine {
                "bipolar sine"
            } else {
                "pulsating 0…U"
            }
        ))
        .small()
        .weak(),
    );
    let mut f = e.frequency_hz;
    if ui
        .add(
            egui::Slider::new(&mut f, 0.05..=50.0)
                .logarithmic(true)
                .suffix(" Hz")
                .text("frequency"),
        )
        .changed()
    {
        let r = s.apply(|p| p.excitation.frequency_hz = f);
        report(s, r);
    }
    ui.horizontal(|ui| {
        number_field(
            ui,
            s,
            "excitation.frequency_hz",
            "frequency, typed (Hz)",
            f,
            |p, v| p.excitation.frequency_hz = v,
        );
    });
    let mut n = e.cycles;
    ui.horizontal(|ui| {
        let l = ui.label("cycles");
        if ui
            .add(egui::DragValue::new(&mut n).range(1..=1000))
            .labelled_by(l.id)
            .changed()
        {
            let r = s.apply(|p| p.excitation.cycles = n);
            report(s, r);
        }
        let mut w = e.waveform;
        egui::ComboBox::from_label("shape")
            .selected_text(w.name())
            .show_ui(ui, |ui| {
                for option in [Waveform::Pulsating, Waveform::Step, Waveform::Sine] {
                    ui.selectable_value(&mut w, option, option.name());
                }
            });
        if w != e.waveform {
            let r = s.apply(|p| {
                p.excitation.waveform = w;
                if w == Waveform::Sine {
                    p.excitation.voltage_amplitude_v = p
                        .excitation
                        .voltage_amplitude_v
                        .min(-p.excitation.voltage_min_v);
                }
            });
            report(s, r);
        }
    });
    match &s.analogue {
        Ok(a) => {
            ui.label(RichText::new(a.regime_sentence(s.preset.excitation.frequency_hz)).italics());
            ui.label(
                RichText::new(format!("the analytic overlay uses the {}", a.source_text())).small(),
            );
        }
        Err(e) => {
            ui.label(RichText::new(format!("no flap mode: {e}")).color(egui::Color32::YELLOW));
        }
    }
}

/// Counterweight and, collapsed, every model parameter with the derived Table 2.
pub fn mechanism_ui(ui: &mut Ui, s: &mut LabState) {
    let mut m_g = s.preset.flap.counterweight_mass_kg * 1e3;
    if ui
        .add(
            egui::Slider::new(&mut m_g, 0.0..=150.0)
                .suffix(" g")
                .text("counterweight"),
        )
        .changed()
    {
        let r = s.apply(|p| p.flap.counterweight_mass_kg = m_g * 1e-3);
        report(s, r);
    }
    let mut x_mm = s.preset.flap.counterweight_position_m * 1e3;
    if ui
        .add(
            egui::Slider::new(&mut x_mm, -300.0..=-20.0)
                .suffix(" mm")
                .text("position on shaft"),
        )
        .changed()
    {
        let r = s.apply(|p| p.flap.counterweight_position_m = x_mm * 1e-3);
        report(s, r);
    }
    egui::CollapsingHeader::new("Advanced: every parameter")
        .default_open(false)
        .show(ui, |ui| {
            for (group, params) in advanced_params() {
                ui.label(RichText::new(group).strong());
                egui::Grid::new(group)
                    .num_columns(2)
                    .striped(true)
                    .show(ui, |ui| {
                        for p in params {
                            let v = (p.get)(&s.preset);
                            ui.horizontal(|ui| number_field(ui, s, p.key, p.label, v, p.set));
                            ui.label(p.unit);
                            ui.end_row();
                        }
                    });
            }
            ui.separator();
            ui.label(RichText::new("Derived, first active cell (the paper's Table 2)").strong());
            let t = Derived::new(&s.preset).table2();
            egui::Grid::new("table2").num_columns(2).show(ui, |ui| {
                for (name, v, unit) in [
                    (
                        "torsion rigidity (each of 2)",
                        t.torsion_rigidity_nmm_per_deg,
                        "N·mm/°",
                    ),
                    (
                        "torsion damping",
                        t.torsion_damping_nmm_per_deg_s,
                        "N·mm/(°/s)",
                    ),
                    (
                        "traction rigidity k_l",
                        t.traction_rigidity_n_per_mm,
                        "N/mm",
                    ),
                    (
                        "traction damping d_l",
                        t.traction_damping_n_per_mm_s,
                        "N/(mm/s)",
                    ),
                    ("stroke A_a", t.stroke_mm, "mm"),
                ] {
                    ui.label(name);
                    ui.label(format!("{v:.5} {unit}"));
                    ui.end_row();
                }
            });
        });
}

/// The paper's five cases, and loading/saving preset files.
pub fn presets_ui(ui: &mut Ui, s: &mut LabState) {
    ui.label("The paper's cases (750 V, 5 cycles):");
    ui.horizontal_wrapped(|ui| {
        for f in PAPER_FREQUENCIES_HZ {
            if ui.button(format!("{f} Hz")).clicked() {
                s.paper_case(f);
            }
        }
    });
    ui.horizontal(|ui| {
        let l = ui.label("file");
        ui.add(egui::TextEdit::singleline(&mut s.preset_path).desired_width(150.0))
            .labelled_by(l.id);
        if ui.button("Load").clicked() {
            let path = std::path::PathBuf::from(s.preset_path.trim());
            s.load_preset(&path);
        }
        if ui.button("Save").clicked() {
            let path = std::path::PathBuf::from(s.preset_path.trim());
            s.save_preset(&path);
        }
    });
    ui.label(
        RichText::new("or drop a .toml preset onto the window")
            .small()
            .weak(),
    );
}

/// Play/pause, step, reset, speed, time slider, loop.
pub fn transport_ui(
    ui: &mut Ui,
    s: &mut LabState,
    available_s: f64,
    duration_s: f64,
    snapshot_dt: f64,
) {
    ui.horizontal(|ui| {
        let label = if s.playback.playing { "pause" } else { "play" };
        if ui.button(label).on_hover_text("Space").clicked() {
            s.playback.playing = !s.playback.playing;
        }
        if ui.button("step").on_hover_text("→ (right arrow)").clicked() {
            s.playback.playing = false;
            s.playback.time_s = (s.playback.time_s + snapshot_dt).min(available_s);
        }
        if ui.button("reset").on_hover_text("Backspace").clicked() {
            s.restart();
        }
        egui::ComboBox::from_label("speed")
            .selected_text(speed_label(s.playback.speed))
            .show_ui(ui, |ui| {
                for sp in [1.0 / 16.0, 1.0 / 8.0, 0.25, 0.5, 1.0, 2.0, 4.0] {
                    ui.selectable_value(&mut s.playback.speed, sp, speed_label(sp));
                }
            });
        ui.checkbox(&mut s.playback.looping, "loop");
        let mut t = s.playback.time_s;
        let max = available_s.max(1e-3);
        if ui
            .add(
                egui::Slider::new(&mut t, 0.0..=max)
                    .suffix(" s")
                    .max_decimals(3)
                    .text("time"),
            )
            .changed()
        {
            s.playback.time_s = t.clamp(0.0, available_s);
        }
        ui.label(format!("of {duration_s:.2} s"));
    });
}

fn speed_label(speed: f64) -> String {
    if speed >= 1.0 {
        format!("{speed}×")
    } else {
        format!("1/{}×", (1.0 / speed).round())
    }
}

/// Keyboard shortcuts of the transport.
pub fn transport_keys(ctx: &egui::Context, s: &mut LabState, available_s: f64, snapshot_dt: f64) {
    if ctx.memory(|m| m.focused().is_some()) {
        return; // typing into a field
    }
    let (space, right, back) = ctx.input(|i| {
        (
            i.key_pressed(egui::Key::Space),
            i.key_pressed(egui::Key::ArrowRight),
            i.key_pressed(egui::Key::Backspace),
        )
    });
    if space {
        s.playback.playing = !s.playback.playing;
    }
    if right {
        s.playback.playing = false;
        s.playback.time_s = (s.playback.time_s + snapshot_dt).min(available_s);
    }
    if back {
        s.restart();
    }
}

/// Excitation, mechanism and presets as collapsible sections (the left panel's content).
pub fn controls_ui(ui: &mut Ui, s: &mut LabState) {
    egui::CollapsingHeader::new("Excitation")
        .default_open(true)
        .show(ui, |ui| excitation_ui(ui, s));
    egui::CollapsingHeader::new("Mechanism")
        .default_open(true)
        .show(ui, |ui| mechanism_ui(ui, s));
    egui::CollapsingHeader::new("Presets")
        .default_open(true)
        .show(ui, |ui| presets_ui(ui, s));
}

/// Import of a measured flap-angle CSV, its time offset and the RMS difference to the run.
pub fn measured_ui(ui: &mut Ui, s: &mut LabState, sim_t: &[f64], sim_deg: &[f64]) {
    ui.horizontal(|ui| {
        let l = ui.label("measured CSV");
        ui.add(egui::TextEdit::singleline(&mut s.measured_path).desired_width(150.0))
            .labelled_by(l.id);
        if ui.button("Import").clicked() {
            let path = std::path::PathBuf::from(s.measured_path.trim());
            s.load_measured(&path);
        }
        if s.measured.is_some() && ui.button("Clear").clicked() {
            s.measured = None;
        }
    });
    if let Some((name, m)) = &s.measured {
        ui.add(
            egui::Slider::new(&mut s.measured_offset_s, -2.0..=2.0)
                .suffix(" s")
                .text("time offset"),
        );
        let rms = crate::analysis::measured::rms_difference(m, s.measured_offset_s, sim_t, sim_deg);
        ui.label(match rms {
            Some(r) => format!("{name}: RMS difference to the simulation {r:.3}°"),
            None => format!("{name}: no overlap with the simulated time"),
        });
    }
}
