//! "export CSV": the run written to `acmlab-run.csv`, plain or for an English or German
//! spreadsheet (with the scene's title line), and the style box.

use crate::io::Spreadsheet;
use crate::model::scene::Scene;

use super::run_view::RunView;
use super::state::LabState;

/// The style box and the export button; the outcome goes to the status message.
pub fn csv_ui(
    ui: &mut egui::Ui,
    style: &mut Spreadsheet,
    state: &mut LabState,
    lesson: Option<usize>,
    run: &RunView,
) {
    // A label of its own: it names the box for assistive technology too.
    egui::ComboBox::from_label(crate::i18n::tr("csv-style"))
        .selected_text(match style {
            Spreadsheet::Plain => "plain",
            Spreadsheet::English => "spreadsheet (en)",
            Spreadsheet::German => "Tabelle (de: ; und ,)",
        })
        .show_ui(ui, |ui| {
            ui.selectable_value(style, Spreadsheet::Plain, "plain (programs: , and .)");
            ui.selectable_value(
                style,
                Spreadsheet::English,
                "spreadsheet, English (, and ., scene line)",
            );
            ui.selectable_value(
                style,
                Spreadsheet::German,
                "Tabelle, deutsch (; und Dezimalkomma, Szenenzeile)",
            );
        });
    if ui.button(crate::i18n::tr("button-export-csv")).clicked() {
        let title = Scene::of(&state.preset, lesson, None).title("run");
        state.message = Some(match &run.table {
            Some(t) => {
                let path = std::path::Path::new("acmlab-run.csv");
                match crate::io::AtomicFile::create(path)
                    .and_then(|f| t.save_csv_for(f, *style, &title))
                {
                    Ok(()) => ("run written to acmlab-run.csv".into(), false),
                    Err(e) => (e.to_string(), true),
                }
            }
            None => ("the run is still being simulated".into(), true),
        });
    }
}
