//! "Design study": open a study's table (CSV or Parquet, its manifest beside it), see how its
//! points ended and — for a Saltelli study — the Sobol indices of a chosen result, S1 and ST
//! per key as bars with their bootstrap half-widths and as a table.

use crate::i18n::{tr, tr_args};
use std::path::{Path, PathBuf};

use egui::{RichText, Ui};
use egui_plot::{Bar, BarChart, Legend};

use super::plot_style::lab_plot;
use crate::study::design::Design;
use crate::study::sobol_table::{Bootstrap, StudyIndices, study_indices};
use crate::study::table::{self, Manifest, Outcomes, Rows};
use crate::study::task::{design_of, factors_of};
use crate::study::{OUTPUTS, whole};

/// A study table read from disk.
pub struct LoadedStudy {
    /// Its file.
    pub path: PathBuf,
    /// Its columns.
    pub header: Vec<String>,
    /// Its rows by point.
    pub rows: Rows,
    /// The varied keys.
    pub keys: Vec<String>,
    /// The design (from the manifest; None without one).
    pub design: Option<Design>,
    /// How its points ended.
    pub outcomes: Outcomes,
}

/// The section's state.
pub struct StudyPanel {
    /// The path typed or dropped.
    pub path_text: String,
    /// The loaded study, or why it could not be read.
    pub loaded: Option<Result<LoadedStudy, String>>,
    /// The result whose indices are shown.
    pub output: String,
    /// The indices of `output` (or why there are none), computed when it changes.
    pub indices: Option<Result<StudyIndices, String>>,
}

impl Default for StudyPanel {
    fn default() -> Self {
        Self {
            path_text: String::new(),
            loaded: None,
            output: whole::DEFAULT_PANELS[1].to_string(),
            indices: None,
        }
    }
}

/// Reads a study's table and its manifest (keys and design), or says why it cannot.
pub fn load_study(path: &Path) -> Result<LoadedStudy, String> {
    let (header, rows) = table::read_table(path, None).map_err(|e| e.to_string())?;
    let (keys, design) = match Manifest::read_beside(path) {
        Ok(m) => (
            factors_of(&m.spec)
                .map_err(|e| e.to_string())?
                .into_iter()
                .map(|f| f.key)
                .collect(),
            Some(design_of(&m.spec).map_err(|e| e.to_string())?),
        ),
        // Without a manifest the keys stand between `point` and the results.
        Err(_) => (
            header
                .iter()
                .skip(1)
                .take_while(|h| !OUTPUTS.contains(&h.as_str()))
                .cloned()
                .collect(),
            None,
        ),
    };
    let outcomes = Outcomes::of(&header, &rows);
    Ok(LoadedStudy {
        path: path.to_path_buf(),
        header,
        rows,
        keys,
        design,
        outcomes,
    })
}

impl StudyPanel {
    /// Loads the study at `path` and computes the indices of the chosen result.
    pub fn open(&mut self, path: &Path) {
        self.path_text = path.display().to_string();
        self.loaded = Some(load_study(path));
        self.compute();
    }

    fn compute(&mut self) {
        self.indices = match &self.loaded {
            Some(Ok(s)) => Some(
                study_indices(
                    &s.header,
                    &s.rows,
                    &s.keys,
                    s.design,
                    std::slice::from_ref(&self.output),
                    Bootstrap::default(),
                )
                .map_err(|e| e.to_string()),
            ),
            _ => None,
        };
    }

    /// The section.
    pub fn ui(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            let label = ui.label(tr("study-table"));
            let field = ui
                .add(
                    egui::TextEdit::singleline(&mut self.path_text)
                        .hint_text("study.csv")
                        .desired_width(180.0),
                )
                .labelled_by(label.id);
            let enter = field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
            if (ui.button(tr("study-open")).clicked() || enter) && !self.path_text.is_empty() {
                let p = PathBuf::from(self.path_text.trim());
                self.open(&p);
            }
        });
        let Some(loaded) = &self.loaded else {
            ui.label(RichText::new(tr("study-hint")).weak());
            return;
        };
        let s = match loaded {
            Ok(s) => s,
            Err(e) => {
                ui.colored_label(ui.visuals().error_fg_color, e);
                return;
            }
        };
        let design = s
            .design
            .map_or_else(|| tr("study-no-manifest"), |d| d.label());
        ui.label(tr_args(
            "study-summary",
            &[
                ("points", s.rows.len().to_string()),
                ("design", design),
                ("keys", s.keys.len().to_string()),
                ("ok", s.outcomes.ok.to_string()),
                ("invalid", s.outcomes.invalid.to_string()),
                ("failed", s.outcomes.failed.to_string()),
            ],
        ));
        let before = self.output.clone();
        egui::ComboBox::from_label(tr("study-output"))
            .selected_text(&self.output)
            .show_ui(ui, |ui| {
                for o in OUTPUTS {
                    ui.selectable_value(&mut self.output, o.to_string(), o);
                }
            });
        if self.output != before {
            self.compute();
        }
        match &self.indices {
            Some(Ok(i)) => indices_ui(ui, i),
            Some(Err(e)) => {
                ui.label(RichText::new(tr_args("study-no-indices", &[("why", e.clone())])).weak());
            }
            None => {}
        }
    }
}

/// S1 and ST per key: bars with their half-widths, and the numbers.
fn indices_ui(ui: &mut Ui, indices: &StudyIndices) {
    let Some((name, s)) = indices.outputs.first() else {
        return;
    };
    ui.label(tr_args(
        "study-indices-of",
        &[
            ("output", name.clone()),
            ("n", s.n.to_string()),
            ("level", format!("{:.0}", s.conf_level * 100.0)),
            ("resamples", s.num_resamples.to_string()),
        ],
    ));
    let bars = |values: &[f64], halves: &[f64], offset: f64, label: &str| {
        BarChart::new(
            label.to_string(),
            values
                .iter()
                .zip(halves)
                .enumerate()
                .map(|(j, (v, c))| {
                    Bar::new(j as f64 + offset, *v)
                        .width(0.36)
                        .name(format!("{} ± {c:.3}", indices.keys[j]))
                })
                .collect(),
        )
    };
    let s1 = bars(&s.s1, &s.s1_conf, -0.19, "S1");
    let st = bars(&s.st, &s.st_conf, 0.19, "ST");
    let count = indices.keys.len();
    let whisker = ui.visuals().text_color();
    lab_plot("study-indices", 180.0)
        .legend(Legend::default())
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .x_grid_spacer(move |_| {
            (0..count)
                .map(|j| egui_plot::GridMark {
                    value: j as f64,
                    step_size: 1.0,
                })
                .collect()
        })
        .x_axis_formatter(move |mark, _| {
            let j = mark.value.round();
            // The keys by number: their names are in the table below (too long for the axis).
            if (mark.value - j).abs() < 1e-6 && j >= 0.0 && (j as usize) < count {
                format!("{}", j as usize + 1)
            } else {
                String::new()
            }
        })
        .show(ui, |p| {
            p.bar_chart(s1);
            p.bar_chart(st);
            for (j, (v, c)) in s.st.iter().zip(&s.st_conf).enumerate() {
                let x = j as f64 + 0.19;
                p.line(egui_plot::Line::new("", vec![[x, v - c], [x, v + c]]).color(whisker));
            }
            for (j, (v, c)) in s.s1.iter().zip(&s.s1_conf).enumerate() {
                let x = j as f64 - 0.19;
                p.line(egui_plot::Line::new("", vec![[x, v - c], [x, v + c]]).color(whisker));
            }
        });
    egui::Grid::new("study-indices-table")
        .striped(true)
        .show(ui, |ui| {
            ui.strong("#");
            ui.strong(tr("study-key"));
            ui.strong("S1");
            ui.strong("ST");
            ui.end_row();
            for (j, key) in indices.keys.iter().enumerate() {
                ui.label(format!("{}", j + 1));
                ui.label(key);
                ui.label(format!("{:.3} ± {:.3}", s.s1[j], s.s1_conf[j]));
                ui.label(format!("{:.3} ± {:.3}", s.st[j], s.st_conf[j]));
                ui.end_row();
            }
        });
}
