//! The mechanism panel: counterweight and, collapsed, every parameter with the derived Table 2.
use egui::{RichText, Ui};

use super::super::state::LabState;
use super::params_table::{advanced_params, group_label, param_label};
use super::slider_keys::keyed_slider;
use super::vector_params::vector_params_ui;
use super::widgets::{number_field, report};
use crate::i18n::tr;
use crate::model::{DampingModel, Derived};

/// The temperature slider's rail, °C: a cold hangar to a hot day in the sun.
pub const TEMPERATURE_RAIL_C: std::ops::RangeInclusive<f64> = -40.0..=100.0;

/// The damping law's name as the window shows it.
fn damping_label(m: DampingModel) -> String {
    tr(match m {
        DampingModel::Viscous => "damping-viscous",
        DampingModel::Rayleigh => "damping-rayleigh",
        DampingModel::LossFactor => "damping-loss-factor",
    })
}

/// The damping law (the paper's viscous grade, Rayleigh, a loss factor) with its coefficients,
/// and the bearing's Coulomb friction: each change re-runs as the sliders above do.
fn damping_ui(ui: &mut Ui, s: &mut LabState) {
    let d = s.preset.damping.clone();
    let mut model = d.model;
    egui::ComboBox::from_label(tr("damping-law"))
        .selected_text(damping_label(model))
        .show_ui(ui, |ui| {
            for option in DampingModel::ALL {
                ui.selectable_value(&mut model, *option, damping_label(*option));
            }
        })
        .response
        .on_hover_text(tr("damping-law-hover"));
    if model != d.model {
        let r = s.apply(|p| {
            p.damping.model = model;
            // A law switched on with nothing in it would be undamped: start where the
            // paper's grade damps the flap mode about as much.
            if model == DampingModel::Rayleigh
                && p.damping.rayleigh_mass_per_s == 0.0
                && p.damping.rayleigh_stiffness_s == 0.0
            {
                p.damping.rayleigh_mass_per_s = 0.7;
                p.damping.rayleigh_stiffness_s = 0.03;
            }
            if model == DampingModel::LossFactor && p.damping.loss_factor == 0.0 {
                p.damping.loss_factor = 0.1;
            }
        });
        report(s, r);
    }
    let limits = (
        crate::model::validate::MAX_RAYLEIGH_MASS_PER_S,
        crate::model::validate::MAX_LOSS_FACTOR,
    );
    match model {
        DampingModel::Viscous => {}
        DampingModel::Rayleigh => {
            let mut alpha = d.rayleigh_mass_per_s;
            if keyed_slider(
                ui,
                &mut alpha,
                0.0..=limits.0,
                false,
                tr("rayleigh-alpha"),
                " 1/s",
                |s| s,
            )
            .changed()
            {
                let r = s.apply(|p| p.damping.rayleigh_mass_per_s = alpha);
                report(s, r);
            }
            let mut beta = d.rayleigh_stiffness_s;
            if keyed_slider(
                ui,
                &mut beta,
                0.0..=0.3,
                false,
                tr("rayleigh-beta"),
                " s",
                |s| s,
            )
            .changed()
            {
                let r = s.apply(|p| p.damping.rayleigh_stiffness_s = beta);
                report(s, r);
            }
        }
        DampingModel::LossFactor => {
            let mut eta = d.loss_factor;
            if keyed_slider(
                ui,
                &mut eta,
                crate::model::validate::MIN_LOSS_FACTOR..=limits.1,
                false,
                tr("loss-factor"),
                "",
                |s| s,
            )
            .changed()
            {
                let r = s.apply(|p| p.damping.loss_factor = eta);
                report(s, r);
            }
        }
    }
    let mut friction_mn_m = d.bearing_friction_n_m * 1e3;
    if keyed_slider(
        ui,
        &mut friction_mn_m,
        0.0..=10.0,
        false,
        tr("bearing-friction"),
        " mN·m",
        |s| s,
    )
    .on_hover_text(tr("bearing-friction-hover"))
    .changed()
    {
        let r = s.apply(|p| p.damping.bearing_friction_n_m = friction_mn_m * 1e-3);
        report(s, r);
    }
}

/// Counterweight, temperature and, collapsed, every model parameter with the derived Table 2.
pub fn mechanism_ui(ui: &mut Ui, s: &mut LabState) {
    let mut m_g = s.preset.flap.counterweight_mass_kg * 1e3;
    if keyed_slider(
        ui,
        &mut m_g,
        0.0..=150.0,
        false,
        tr("counterweight"),
        " g",
        |s| s,
    )
    .changed()
    {
        let r = s.apply(|p| p.flap.counterweight_mass_kg = m_g * 1e-3);
        report(s, r);
    }
    let mut x_mm = s.preset.flap.counterweight_position_m * 1e3;
    if keyed_slider(
        ui,
        &mut x_mm,
        -300.0..=-20.0,
        false,
        tr("position-on-shaft"),
        " mm",
        |s| s,
    )
    .changed()
    {
        let r = s.apply(|p| p.flap.counterweight_position_m = x_mm * 1e-3);
        report(s, r);
    }
    let mut temperature_c = s.preset.thermal.temperature_c;
    if keyed_slider(
        ui,
        &mut temperature_c,
        TEMPERATURE_RAIL_C,
        false,
        tr("temperature"),
        " °C",
        |s| s.step_by(1.0),
    )
    .on_hover_text(tr("temperature-hover"))
    .changed()
    {
        let r = s.apply(|p| p.thermal.temperature_c = temperature_c);
        report(s, r);
    }
    damping_ui(ui, s);
    egui::CollapsingHeader::new(tr("advanced"))
        .default_open(s.advanced_open)
        .show(ui, |ui| {
            for (group, params) in advanced_params() {
                ui.label(RichText::new(group_label(group)).strong());
                egui::Grid::new(group)
                    .num_columns(2)
                    .striped(true)
                    .show(ui, |ui| {
                        for p in params {
                            let v = (p.get)(&s.preset);
                            let label = param_label(&p);
                            ui.horizontal(|ui| number_field(ui, s, p.key, &label, v, p.set));
                            ui.label(p.unit);
                            ui.end_row();
                        }
                    });
            }
            ui.separator();
            vector_params_ui(ui, s);
            ui.separator();
            ui.label(RichText::new(tr("table2-title")).strong());
            let t = Derived::new(&s.preset).table2();
            egui::Grid::new("table2").num_columns(2).show(ui, |ui| {
                for (name, v, unit) in [
                    (
                        "table2-torsion-rigidity",
                        t.torsion_rigidity_nmm_per_deg,
                        "N·mm/°",
                    ),
                    (
                        "table2-torsion-damping",
                        t.torsion_damping_nmm_per_deg_s,
                        "N·mm/(°/s)",
                    ),
                    (
                        "table2-traction-rigidity",
                        t.traction_rigidity_n_per_mm,
                        "N/mm",
                    ),
                    (
                        "table2-traction-damping",
                        t.traction_damping_n_per_mm_s,
                        "N/(mm/s)",
                    ),
                    ("table2-stroke", t.stroke_mm, "mm"),
                ] {
                    ui.label(tr(name));
                    ui.label(format!("{v:.5} {unit}"));
                    ui.end_row();
                }
            });
        });
}
