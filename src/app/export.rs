//! "export CSV": the run written to `acmlab-run.csv`, plain or for an English or German
//! spreadsheet (with the scene's title line), and the style box.

use crate::i18n::tr;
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
    egui::ComboBox::from_label(tr("csv-style"))
        .selected_text(match style {
            Spreadsheet::Plain => tr("csv-plain"),
            Spreadsheet::English => tr("csv-english"),
            Spreadsheet::German => "Tabelle (de: ; und ,)".to_string(),
        })
        .show_ui(ui, |ui| {
            ui.selectable_value(style, Spreadsheet::Plain, tr("csv-plain-long"));
            ui.selectable_value(style, Spreadsheet::English, tr("csv-english-long"));
            ui.selectable_value(
                style,
                Spreadsheet::German,
                "Tabelle, deutsch (; und Dezimalkomma, Szenenzeile)",
            );
        });
    if ui.button(tr("button-export-csv")).clicked() {
        let title = Scene::of(&state.preset, lesson, None).title("run");
        state.message = Some(match &run.table {
            Some(t) => {
                let path = std::path::Path::new("acmlab-run.csv");
                match crate::io::AtomicFile::create(path)
                    .and_then(|f| t.save_csv_for(f, *style, &title))
                {
                    Ok(()) => (tr("csv-written"), false),
                    Err(e) => (e.to_string(), true),
                }
            }
            None => (tr("csv-still-simulating"), true),
        });
    }
}
