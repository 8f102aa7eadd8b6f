//! What a complete study writes after its runs (whole, or merged from shards): the Morris
//! screening table, a Saltelli study's Sobol indices, and the chart.

use std::path::{Path, PathBuf};

use super::design::{Design, Plan};
use super::morris::{MorrisEffect, screen};
use super::sobol_table::{Bootstrap, SobolRanking, StudyIndices, study_indices};
use super::table;
use super::{Factor, Level, OUTPUTS};

/// Why a complete study's Morris table or chart could not be made.
#[derive(Debug, thiserror::Error)]
pub enum WholeError {
    /// The user asked for something that does not exist (a chart of an unknown output).
    #[error("{0}")]
    Input(String),
    /// A file could not be written.
    #[error("{0}")]
    Output(String),
}

fn input(e: impl std::fmt::Display) -> WholeError {
    WholeError::Input(e.to_string())
}

fn output(e: impl std::fmt::Display) -> WholeError {
    WholeError::Output(e.to_string())
}

/// The ranking by μ* of one output: (output, [(key, μ*)] from the most influential down).
pub type Ranking = (String, Vec<(String, f64)>);

/// What [`WholeStudy::finish`] wrote.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Finished {
    /// The Morris table's file, with the ranking by μ* of the headline outputs.
    pub morris: Option<(PathBuf, Vec<Ranking>)>,
    /// The Sobol indices' table (a Saltelli study), with each output's keys ranked by ST:
    /// (output, [(key, S1, ST)]).
    pub sobol: Option<(PathBuf, Vec<SobolRanking>)>,
    /// The chart's file.
    pub chart: Option<PathBuf>,
    /// Why no chart was drawn although one was asked for.
    pub note: Option<String>,
}

fn column_values(header: &[String], rows: &table::Rows, column: &str) -> Option<Vec<f64>> {
    let c = header.iter().position(|h| h == column)?;
    Some(
        rows.values()
            .map(|r| r.get(c).and_then(|v| v.parse().ok()).unwrap_or(f64::NAN))
            .collect(),
    )
}

/// A study with every point in: its table, factors, plan and design.
pub struct WholeStudy<'a> {
    /// The table's file (the Morris table goes beside it).
    pub out: &'a Path,
    /// The table's columns.
    pub header: &'a [String],
    /// Its rows by point index.
    pub rows: &'a table::Rows,
    /// The varied keys.
    pub factors: &'a [Factor],
    /// The design's points.
    pub plan: &'a Plan,
    /// The design.
    pub design: Design,
}

/// What a heat map or the Morris chart shows when no result is named.
pub const DEFAULT_CHART_OUTPUT: &str = "mean_opening_deg";
/// The panels of a one-key study's chart when no result is named.
pub const DEFAULT_PANELS: [&str; 3] = [
    "mean_opening_deg",
    "amplitude_deg",
    "flap_mode_operating_hz",
];

impl WholeStudy<'_> {
    /// Writes the Morris table (for a Morris design) and the chart (`plot`): of the first result
    /// in the comma list `chart_output` for a heat map or the Morris chart, a panel per listed
    /// result (up to six) for one key; an empty list takes the defaults.
    pub fn finish(&self, plot: Option<&Path>, chart_output: &str) -> Result<Finished, WholeError> {
        let Self {
            out,
            header,
            rows,
            factors,
            plan,
            design,
        } = *self;
        let mut finished = Finished::default();
        let is_morris = matches!(design, Design::Morris { .. });
        let chosen: Vec<&str> = chart_output
            .split(',')
            .map(str::trim)
            .filter(|c| !c.is_empty())
            .collect();
        if plot.is_some()
            && let Some(bad) = chosen.iter().find(|c| !header.iter().any(|h| h == *c))
        {
            return Err(input(format!(
                "--chart-output {bad}: allowed {}",
                OUTPUTS.join(", ")
            )));
        }
        // A heat map and the Morris chart show one result, a one-key study's panels up to six.
        let chart_output = chosen.first().copied().unwrap_or(DEFAULT_CHART_OUTPUT);
        let panel_outputs: Vec<&str> = if chosen.is_empty() {
            DEFAULT_PANELS.to_vec()
        } else {
            chosen.iter().take(6).copied().collect()
        };
        let outputs: Vec<Vec<f64>> = OUTPUTS
            .iter()
            .map(|o| column_values(header, rows, o).unwrap_or_default())
            .collect();
        let y: Vec<Vec<f64>> = (0..rows.len())
            .map(|i| {
                outputs
                    .iter()
                    .map(|c| c.get(i).copied().unwrap_or(f64::NAN))
                    .collect()
            })
            .collect();
        if matches!(design, Design::Saltelli { .. }) {
            return self.finish_saltelli(plot, &panel_outputs, finished);
        }
        if is_morris {
            let effects = screen(plan, factors.len(), &y);
            let path = with_suffix(out, ".morris.csv");
            write_morris(&path, factors, &effects)?;
            let mut ranking = Vec::new();
            for (o, name) in OUTPUTS.iter().enumerate().filter(|(_, n)| {
                [
                    "mean_opening_deg",
                    "amplitude_deg",
                    "flap_mode_operating_hz",
                ]
                .contains(n)
            }) {
                let mut ranked: Vec<&MorrisEffect> =
                    effects.iter().filter(|e| e.output == o).collect();
                ranked.sort_by(|a, b| b.mu_star.total_cmp(&a.mu_star));
                let list: Vec<(String, f64)> = ranked
                    .iter()
                    .map(|e| (factors[e.factor].key.clone(), e.mu_star))
                    .collect();
                ranking.push((name.to_string(), list));
            }
            finished.morris = Some((path, ranking));
            if let Some(p) = plot {
                let o = OUTPUTS.iter().position(|n| *n == chart_output).unwrap_or(0);
                let points: Vec<(String, f64, f64)> = effects
                    .iter()
                    .filter(|e| e.output == o)
                    .map(|e| (factors[e.factor].key.clone(), e.mu_star, e.sigma))
                    .collect();
                let img = crate::view::study_chart::mu_sigma(
                    &format!("Morris screening of {chart_output}"),
                    &points,
                    900,
                    600,
                );
                save_png(p, &img)?;
                finished.chart = Some(p.to_path_buf());
            }
            return Ok(finished);
        }
        let Some(p) = plot else {
            return Ok(finished);
        };
        let key_values = |j: usize| -> Vec<f64> {
            plan.levels
                .iter()
                .map(|l| match &l[j] {
                    Level::Number(v) => *v,
                    Level::Text(_) => f64::NAN,
                })
                .collect()
        };
        let img = match factors.len() {
            1 => {
                let x = key_values(0);
                let log = matches!(factors[0].levels, super::Levels::Log { .. });
                let panels: Vec<crate::view::study_chart::Panel> = panel_outputs
                    .iter()
                    .map(|name| {
                        let o = OUTPUTS.iter().position(|n| n == name).unwrap_or(0);
                        crate::view::study_chart::Panel {
                            y_label: name.to_string(),
                            points: x.iter().zip(&outputs[o]).map(|(a, b)| (*a, *b)).collect(),
                        }
                    })
                    .collect();
                crate::view::study_chart::panels(
                    &format!("study over {}", factors[0].key),
                    &factors[0].key,
                    log,
                    &panels,
                    900,
                    900,
                )
            }
            2 if plan.unit.is_none() => {
                let grid_x: Vec<f64> = factors[0]
                    .grid()
                    .map_err(input)?
                    .iter()
                    .map(level_number)
                    .collect();
                let grid_y: Vec<f64> = factors[1]
                    .grid()
                    .map_err(input)?
                    .iter()
                    .map(level_number)
                    .collect();
                let o = OUTPUTS.iter().position(|n| *n == chart_output).unwrap_or(0);
                // Grid order: the first key slowest, so point i is (x = i / ny, y = i mod ny).
                let ny = grid_y.len();
                let mut z = vec![vec![f64::NAN; grid_x.len()]; ny];
                for (i, v) in outputs[o].iter().enumerate() {
                    z[i % ny][i / ny] = *v;
                }
                crate::view::study_chart::HeatMap {
                    title: &format!(
                        "{chart_output} over {} × {}",
                        factors[0].key, factors[1].key
                    ),
                    x_label: &factors[0].key,
                    xs: &grid_x,
                    y_label: &factors[1].key,
                    ys: &grid_y,
                    z: &z,
                    z_label: chart_output,
                }
                .draw(1000, 700)
            }
            _ => {
                finished.note = Some("--plot draws one key (panels), a two-key grid (heat map) or a Morris study; this study is none of them".into());
                return Ok(finished);
            }
        };
        save_png(p, &img)?;
        finished.chart = Some(p.to_path_buf());
        Ok(finished)
    }
}

impl WholeStudy<'_> {
    /// A Saltelli study's end: the Sobol indices of `outputs` to `OUT.sobol.csv` and, with
    /// `plot`, their bars; a sample with points that did not run has no indices (a note).
    fn finish_saltelli(
        &self,
        plot: Option<&Path>,
        outputs: &[&str],
        mut finished: Finished,
    ) -> Result<Finished, WholeError> {
        let keys: Vec<String> = self.factors.iter().map(|f| f.key.clone()).collect();
        let outputs: Vec<String> = outputs.iter().map(|o| o.to_string()).collect();
        let indices = match study_indices(
            self.header,
            self.rows,
            &keys,
            Some(self.design),
            &outputs,
            Bootstrap::default(),
        ) {
            Ok(i) => i,
            Err(e) => {
                finished.note = Some(format!("no Sobol indices: {e}"));
                return Ok(finished);
            }
        };
        let path = with_suffix(self.out, ".sobol.csv");
        indices.write(&path).map_err(output)?;
        finished.sobol = Some((path, indices.ranking()));
        if let Some(p) = plot {
            save_png(p, &sobol_chart(&indices))?;
            finished.chart = Some(p.to_path_buf());
        }
        Ok(finished)
    }
}

/// The Sobol indices' bars, a panel per output.
pub fn sobol_chart(indices: &StudyIndices) -> image::RgbaImage {
    let panels: Vec<image::RgbaImage> = indices
        .outputs
        .iter()
        .map(|(name, s)| {
            crate::view::study_chart::SobolBars {
                title: &format!(
                    "Sobol indices of {name} (N = {}, {:.0} % half-widths from {} resamples)",
                    s.n,
                    s.conf_level * 100.0,
                    s.num_resamples
                ),
                keys: &indices.keys,
                s1: (&s.s1, &s.s1_conf),
                st: (&s.st, &s.st_conf),
            }
            .draw(1000, 380)
        })
        .collect();
    crate::view::study_chart::stack_vertically(&panels)
}

fn level_number(l: &Level) -> f64 {
    match l {
        Level::Number(v) => *v,
        Level::Text(_) => f64::NAN,
    }
}

fn with_suffix(path: &Path, suffix: &str) -> PathBuf {
    let stem = path.with_extension("");
    let mut p = stem.into_os_string();
    p.push(suffix);
    PathBuf::from(p)
}

fn save_png(path: &Path, img: &image::RgbaImage) -> Result<(), WholeError> {
    crate::view::frame_sinks::write_png(path, img).map_err(output)
}

fn write_morris(
    path: &Path,
    factors: &[Factor],
    effects: &[MorrisEffect],
) -> Result<(), WholeError> {
    let file = crate::io::AtomicFile::create(path).map_err(output)?;
    let mut w = csv::Writer::from_writer(file);
    w.write_record(["key", "output", "mu_star", "mu", "sigma", "effects"])
        .map_err(output)?;
    let n = crate::io::format_number;
    for e in effects {
        w.write_record([
            factors[e.factor].key.clone(),
            OUTPUTS[e.output].to_string(),
            n(e.mu_star),
            n(e.mu),
            n(e.sigma),
            e.effects.to_string(),
        ])
        .map_err(output)?;
    }
    let file = w
        .into_inner()
        .map_err(|e| output(format!("{}: {}", path.display(), e.error())))?;
    file.commit().map_err(output)?;
    Ok(())
}
