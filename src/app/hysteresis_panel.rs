//! The "Piezo hysteresis" panel: the MFC's Prandtl–Ishlinskii hysteresis and creep on or off,
//! the inverse compensation, their parameters, and the live loop voltage → free stroke.

use crate::i18n::{num, tr, tr_args};
use egui::{RichText, Ui};
use egui_plot::{Line, PlotPoints, Points};

use super::panels::slider_keys::keyed_slider;
use super::plot_style::lab_plot;
use super::state::LabState;
use super::worker::PlotRow;
use crate::model::HysteresisKind;

fn report(s: &mut LabState, result: Result<(), String>) {
    if let Err(e) = result {
        s.message = Some((e, true));
    }
}

/// Toggles, parameters and the loop plot; `rows` are the run's plot rows, `time_s` the
/// playback time (the point marked on the loop).
pub fn hysteresis_ui(ui: &mut Ui, s: &mut LabState, rows: &[PlotRow], time_s: f64) {
    let h = s.preset.hysteresis.clone();
    let mut on = h.is_active();
    if ui.checkbox(&mut on, tr("hysteresis-on")).changed() {
        let r = s.apply(|p| {
            p.hysteresis.model = if on {
                HysteresisKind::PrandtlIshlinskii
            } else {
                HysteresisKind::None
            }
        });
        report(s, r);
    }
    if !on {
        ui.label(RichText::new(tr("hysteresis-off")).small());
        return;
    }
    let mut comp = h.compensate;
    if ui
        .checkbox(&mut comp, tr("hysteresis-compensate"))
        .changed()
    {
        let r = s.apply(|p| p.hysteresis.compensate = comp);
        report(s, r);
    }
    let mut width = h.loop_width_fraction * 100.0;
    if keyed_slider(
        ui,
        &mut width,
        0.0..=30.0,
        false,
        tr("hysteresis-loop-width"),
        " %",
        |s| s,
    )
    .changed()
    {
        let r = s.apply(|p| p.hysteresis.loop_width_fraction = width / 100.0);
        report(s, r);
    }
    let mut k0 = h.low_field_gain_ratio;
    if keyed_slider(
        ui,
        &mut k0,
        0.55..=1.0,
        false,
        tr("hysteresis-low-field"),
        "",
        |s| s,
    )
    .changed()
    {
        let r = s.apply(|p| p.hysteresis.low_field_gain_ratio = k0);
        report(s, r);
    }
    let mut creep = h.creep_per_decade * 100.0;
    if keyed_slider(
        ui,
        &mut creep,
        0.0..=5.0,
        false,
        tr("hysteresis-creep"),
        " %/decade",
        |s| s,
    )
    .changed()
    {
        let r = s.apply(|p| p.hysteresis.creep_per_decade = creep / 100.0);
        report(s, r);
    }
    let upto = rows.partition_point(|r| r.t <= time_s + 1e-9);
    let shown = &rows[..upto];
    let loop_points: Vec<[f64; 2]> = shown.iter().map(|r| [r.command_v, r.x3_free_um]).collect();
    let now = shown.last().map(|r| [r.command_v, r.x3_free_um]);
    lab_plot("hysteresis-loop", 170.0)
        .x_axis_label(tr("hysteresis-voltage-axis"))
        .y_axis_label(tr("hysteresis-stroke-axis"))
        .show(ui, |p| {
            p.line(Line::new(
                tr("hysteresis-loop"),
                PlotPoints::from(loop_points),
            ));
            if let Some(now) = now {
                p.points(
                    Points::new(tr("hysteresis-point-now"), PlotPoints::from(vec![now]))
                        .radius(5.0),
                );
            }
        });
    if let Some(r) = shown.last() {
        ui.label(tr_args(
            "hysteresis-now",
            &[
                ("voltage", num(r.command_v, 0)),
                (
                    "signal",
                    if h.compensate {
                        tr_args("hysteresis-signal", &[("voltage", num(r.voltage_v, 0))])
                    } else {
                        String::new()
                    },
                ),
                ("stroke", num(r.x3_free_um, 2)),
            ],
        ));
    }
}
