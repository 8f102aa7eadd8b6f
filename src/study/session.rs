//! One study from its spec to its table, as `acmlab study` and the Python package run it: the
//! varied keys and the design, refused up front when they cannot run (an unknown key, a level
//! of the wrong type), the manifest and `--resume`, the points on a pool streamed to
//! `OUT.partial`, and the part's outcomes counted into its manifest. What a front end adds is
//! only how it reports progress and prints.

use std::path::{Path, PathBuf};
use std::time::Instant;

use super::design::{Design, Plan, plan};
use super::outcome::StudyBase;
use super::table::{self, Manifest, Outcomes, Rows, TableWriter};
use super::{Factor, Shard, run_points};
use crate::model::Preset;

/// Why a study could not run (or stopped).
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// The spec or a flag is wrong (the user's input: exit 2).
    #[error("{0}")]
    Input(String),
    /// The table's folder or file cannot be written, or a partial file does not read back
    /// (before any run: the user's input).
    #[error("{0}")]
    Output(String),
    /// A table or manifest could not be written or read after the runs started.
    #[error("{0}")]
    Table(String),
    /// The cancel flag was raised; the partial file holds the points finished before.
    #[error("the study was cancelled; {0} holds the points finished so far (resume to continue)")]
    Cancelled(String),
}

fn input(e: impl std::fmt::Display) -> StudyError {
    StudyError::Input(e.to_string())
}

fn output(e: impl std::fmt::Display) -> StudyError {
    StudyError::Output(e.to_string())
}

/// What varies and how: the factors, the design and its seed.
#[derive(Clone, Debug)]
pub struct StudySpec {
    /// The varied keys with their levels.
    pub factors: Vec<Factor>,
    /// Grid, sample or Morris screening.
    pub design: Design,
    /// Seed of the sampled designs.
    pub seed: u64,
}

impl StudySpec {
    /// A spec from `--vary` texts (`KEY=FROM:TO:N`, …) after those of a study file, with its
    /// `--sample` (`lhs:N`, `sobol:N`) or `--method` (`morris:R`) and seed (default 1); a study
    /// file's own sample, method and seed yield to the ones given here.
    pub fn build(
        vary: &[String],
        file: Option<&Path>,
        sample: Option<String>,
        method: Option<String>,
        seed: Option<u64>,
    ) -> Result<Self, StudyError> {
        let mut factors = Vec::new();
        let (mut sample, mut method, mut seed) = (sample, method, seed);
        let mut second_order = false;
        if let Some(path) = file {
            let f = read_spec_file(path)?;
            factors.extend(f.factors);
            sample = sample.or(f.sample);
            method = method.or(f.method);
            seed = seed.or(f.seed);
            second_order = f.second_order;
        }
        for v in vary {
            factors.push(Factor::parse(v).map_err(input)?);
        }
        Self::of_factors(factors, sample.as_deref(), method.as_deref(), seed)?
            .with_second_order(second_order)
    }

    /// The spec with the second-order rows of Saltelli's sample (N·(2k + 2) runs instead of
    /// N·(k + 2)) when `on`; refused for any other design.
    pub fn with_second_order(mut self, on: bool) -> Result<Self, StudyError> {
        match (&mut self.design, on) {
            (_, false) => Ok(self),
            (Design::Saltelli { second_order, .. }, true) => {
                *second_order = true;
                Ok(self)
            }
            (other, true) => Err(input(format!(
                "--second-order is a part of Saltelli's sample (--sample saltelli:N), not of {}",
                other.label()
            ))),
        }
    }

    /// A spec of parsed factors with a sample or method text and a seed (default 1).
    pub fn of_factors(
        factors: Vec<Factor>,
        sample: Option<&str>,
        method: Option<&str>,
        seed: Option<u64>,
    ) -> Result<Self, StudyError> {
        if factors.is_empty() {
            return Err(input(
                "nothing varies: give --vary KEY=FROM:TO:N (or KEY=a,b,c), or --spec FILE",
            ));
        }
        let mut keys = std::collections::BTreeSet::new();
        if let Some(f) = factors.iter().find(|f| !keys.insert(f.key.clone())) {
            return Err(input(format!("--vary {}: the key is varied twice", f.key)));
        }
        let design = match (sample, method) {
            (Some(_), Some(_)) => {
                return Err(input(
                    "--sample and --method morris:R are two designs: choose one",
                ));
            }
            (Some(s), None) => {
                let d = Design::parse(s).map_err(input)?;
                if matches!(d, Design::Morris { .. }) {
                    return Err(input("morris:R is a --method, not a --sample"));
                }
                d
            }
            (None, Some(m)) => {
                let d = Design::parse(m).map_err(input)?;
                if !matches!(d, Design::Morris { .. }) {
                    return Err(input(format!("--method {m}: allowed morris:R")));
                }
                d
            }
            (None, None) => Design::Grid,
        };
        Ok(Self {
            factors,
            design,
            seed: seed.unwrap_or(1),
        })
    }
}

/// What a study file holds: the varied keys of its `[vary]`, and `sample`, `method` and
/// `seed` of its `[study]`.
#[derive(Clone, Debug, Default)]
pub struct StudyFile {
    /// The varied keys.
    pub factors: Vec<Factor>,
    /// `lhs:N` or `sobol:N`.
    pub sample: Option<String>,
    /// `morris:R`.
    pub method: Option<String>,
    /// The seed.
    pub seed: Option<u64>,
    /// `second_order = true`: Saltelli's sample with the second-order rows.
    pub second_order: bool,
}

/// Reads a study file: `[vary] KEY = "FROM:TO:N"` or `[a, b, c]`; `[study] sample, method,
/// seed, second_order`.
pub fn read_spec_file(path: &Path) -> Result<StudyFile, StudyError> {
    let text = crate::model::load::read_text_file(path, crate::model::load::MAX_PRESET_BYTES)
        .map_err(|e| input(format!("{}: cannot read ({e})", path.display())))?;
    parse_spec_text(&text, &path.display().to_string())
}

/// Parses a study file's text (`origin` names it in messages), as [`read_spec_file`].
pub fn parse_spec_text(text: &str, origin: &str) -> Result<StudyFile, StudyError> {
    let doc: toml::Table = text.parse().map_err(|e: toml::de::Error| {
        input(format!(
            "{origin}: {}",
            e.message().split_whitespace().collect::<Vec<_>>().join(" ")
        ))
    })?;
    let mut factors = Vec::new();
    if let Some(toml::Value::Table(vary)) = doc.get("vary") {
        for (key, v) in vary {
            let spec = match v {
                toml::Value::String(s) => s.clone(),
                toml::Value::Array(items) => items
                    .iter()
                    .map(|i| match i {
                        toml::Value::String(s) => s.clone(),
                        other => other.to_string(),
                    })
                    .collect::<Vec<_>>()
                    .join(","),
                other => other.to_string(),
            };
            factors.push(
                Factor::parse_levels(key, &spec).map_err(|e| input(format!("{origin}: {e}")))?,
            );
        }
    }
    let study = doc.get("study").and_then(|s| s.as_table());
    let text_of = |k: &str| {
        study
            .and_then(|s| s.get(k))
            .and_then(|v| v.as_str())
            .map(String::from)
    };
    let seed = study
        .and_then(|s| s.get("seed"))
        .and_then(|v| v.as_integer())
        .map(|s| s as u64);
    let second_order = match study.and_then(|s| s.get("second_order")) {
        None => false,
        Some(toml::Value::Boolean(b)) => *b,
        Some(other) => {
            return Err(input(format!(
                "{origin}: [study] second_order = {other}: allowed true or false"
            )));
        }
    };
    Ok(StudyFile {
        factors,
        sample: text_of("sample"),
        method: text_of("method"),
        seed,
        second_order,
    })
}

/// Threads for a study's runs when none are asked for: `SLURM_CPUS_PER_TASK`, else the CPUs
/// of this process's affinity mask.
pub fn default_jobs() -> usize {
    std::env::var("SLURM_CPUS_PER_TASK")
        .ok()
        .and_then(|v| v.trim().parse::<usize>().ok())
        .filter(|&n| n > 0)
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
}

/// One study (or one shard of it) to run into the table `out`.
pub struct StudyRun<'a> {
    /// What varies.
    pub spec: &'a StudySpec,
    /// What every point shares (its `cancel` flag stops the study).
    pub base: &'a StudyBase,
    /// The base preset (its text goes into the manifest's spec).
    pub base_preset: &'a Preset,
    /// This part of the study.
    pub shard: Shard,
    /// Runs in parallel.
    pub jobs: usize,
    /// The results table: CSV, or Parquet if its name ends in `.parquet`.
    pub out: &'a Path,
    /// Continue `OUT.partial` of an interrupted run of the same study.
    pub resume: bool,
}

/// What a study is about to do (for its first line).
#[derive(Clone, Debug)]
pub struct Starting {
    /// Points of the whole study.
    pub total_points: usize,
    /// Points this run will compute.
    pub to_run: usize,
    /// Points already in the partial file.
    pub already_done: usize,
}

/// A finished study part: its table read back and what happened.
#[derive(Clone, Debug)]
pub struct StudyResult {
    /// The table's columns.
    pub header: Vec<String>,
    /// Its rows by point index (the cells as written).
    pub rows: Rows,
    /// The whole part's outcomes (resumed points too).
    pub outcomes: Outcomes,
    /// Points computed by this run, and of them: ok, invalid, failed.
    pub ran: (usize, usize, usize, usize),
    /// Wall time of the runs, s.
    pub wall_s: f64,
    /// The design's points.
    pub plan: Plan,
}

impl StudyRun<'_> {
    /// The manifest's description of the study: base preset, varied keys, design, seed,
    /// numerics and the error target (its hash tells parts of one study apart from others).
    pub fn spec_json(&self) -> serde_json::Value {
        let s = self.spec;
        serde_json::json!({
            "base_preset": self.base_preset.to_toml_string(),
            "factors": s.factors.iter().map(|f| serde_json::json!({"key": f.key, "levels": f.levels.spec_text()})).collect::<Vec<_>>(),
            "design": s.design.label(),
            "seed": s.seed,
            "beta": self.base.beta,
            "gamma": self.base.gamma,
            "duration_s": self.base.duration_s,
            // The error target each point's step is chosen for (null: the base fixes the step).
            "tolerance_deg": self.base_preset.simulation.step_tolerance_deg(),
        })
    }

    /// The design's points, after refusing what cannot run: a key or table the preset does
    /// not have is a typo, and a level of the wrong type for its key cannot run — each
    /// factor's every listed level is tried alone on the base, before any run.
    pub fn plan(&self) -> Result<Plan, StudyError> {
        let s = self.spec;
        let plan = plan(&s.factors, s.design, s.seed).map_err(input)?;
        for (j, f) in s.factors.iter().enumerate() {
            let levels = f.grid().unwrap_or_else(|_| vec![plan.levels[0][j].clone()]);
            for level in levels {
                if let Err(e) = self
                    .base
                    .preset_at(std::slice::from_ref(f), std::slice::from_ref(&level))
                    && is_spec_error(&e)
                {
                    return Err(input(if e.starts_with("--vary") {
                        e
                    } else {
                        format!("--vary {e}")
                    }));
                }
            }
        }
        Ok(plan)
    }

    /// Runs the part: checks, writes the manifest, streams the points (in index order) to
    /// `OUT.partial`, renames it to `OUT` and records the outcomes in the manifest.
    /// `starting` is told what will run before the first point; `progress(done, total)` after
    /// each. A raised cancel flag stops it with [`StudyError::Cancelled`], the partial file
    /// a complete prefix that `resume` continues.
    pub fn run(
        &self,
        starting: impl FnOnce(&Starting),
        progress: &(dyn Fn(usize, usize) + Sync),
    ) -> Result<StudyResult, StudyError> {
        let plan = self.plan()?;
        let out = self.out;
        let mut manifest =
            Manifest::new(self.spec_json(), plan.len(), self.shard, &self.spec.factors);
        let columns = table::columns(&self.spec.factors);
        if self.resume && table::partial_path(out).is_file() {
            let old = Manifest::read_beside(out).map_err(output)?;
            if old.spec_hash != manifest.spec_hash || old.shard != manifest.shard {
                return Err(input(format!(
                    "--resume: {} is of another study or shard (spec {} shard {}, this one {} shard {})",
                    table::partial_path(out).display(),
                    old.spec_hash,
                    old.shard,
                    manifest.spec_hash,
                    manifest.shard
                )));
            }
        }
        // Nothing has run yet: a folder that does not exist or cannot be written, or a partial
        // file that does not read back, is the user's input.
        let (mut writer, done) = TableWriter::open(out, &columns, self.resume).map_err(output)?;
        manifest.write_beside(out).map_err(output)?;
        let indices: Vec<usize> = (0..plan.len())
            .filter(|&i| self.shard.contains(i) && !done.contains_key(&i))
            .collect();
        starting(&Starting {
            total_points: plan.len(),
            to_run: indices.len(),
            already_done: done.len(),
        });
        let started = Instant::now();
        let mut counts = (0, 0, 0);
        run_points(
            self.base,
            &self.spec.factors,
            &plan,
            &indices,
            self.jobs,
            |i, outcome| {
                if outcome.status == "ok" {
                    counts.0 += 1;
                } else if outcome.status.starts_with("invalid") {
                    counts.1 += 1;
                } else {
                    counts.2 += 1;
                }
                writer.push(&table::row(i, &plan.levels[i], &outcome))
            },
            progress,
        )
        .map_err(|e| StudyError::Table(e.to_string()))?;
        let cancelled = self
            .base
            .cancel
            .as_ref()
            .is_some_and(|c| c.load(std::sync::atomic::Ordering::Relaxed));
        if cancelled {
            drop(writer);
            return Err(StudyError::Cancelled(
                table::partial_path(out).display().to_string(),
            ));
        }
        writer
            .complete()
            .map_err(|e| StudyError::Table(e.to_string()))?;
        // The whole part's outcomes (resumed points too) go into its manifest.
        let (header, rows) =
            table::read_table(out, Some(&columns)).map_err(|e| StudyError::Table(e.to_string()))?;
        let outcomes = Outcomes::of(&header, &rows);
        manifest.outcomes = Some(outcomes);
        manifest
            .write_beside(out)
            .map_err(|e| StudyError::Table(e.to_string()))?;
        Ok(StudyResult {
            header,
            rows,
            outcomes,
            ran: (indices.len(), counts.0, counts.1, counts.2),
            wall_s: started.elapsed().as_secs_f64(),
            plan,
        })
    }
}

impl StudyResult {
    /// The complete study of this result (for a whole study, not a shard), to write its
    /// Morris table and chart.
    pub fn whole<'a>(&'a self, run: &'a StudyRun<'a>) -> super::whole::WholeStudy<'a> {
        super::whole::WholeStudy {
            out: run.out,
            header: &self.header,
            rows: &self.rows,
            factors: &run.spec.factors,
            plan: &self.plan,
            design: run.spec.design,
        }
    }

    /// The results of a study whose every point is invalid or failed, as one line (None if
    /// any point has results, or there are none).
    pub fn nothing_ok(&self, out: &Path) -> Option<String> {
        (self.outcomes.ok == 0 && !self.rows.is_empty()).then(|| {
            format!(
                "none of the {} points has results ({} invalid, {} failed): see the status column of {}",
                self.rows.len(),
                self.outcomes.invalid,
                self.outcomes.failed,
                out.display()
            )
        })
    }
}

/// Whether a point's preset error is the spec's (a typo or a value of the wrong type for the
/// key), not the point's (a combination out of range).
fn is_spec_error(e: &str) -> bool {
    [
        "unknown key",
        "unknown table",
        "expects a name",
        "not a whole number",
        "not true or false",
        "invalid type",
    ]
    .iter()
    .any(|n| e.contains(n))
}

/// The folder of a table's `keep_series` CSVs, created if missing (the user's input if it
/// cannot be).
pub fn series_folder(dir: &Path) -> Result<PathBuf, StudyError> {
    std::fs::create_dir_all(dir).map_err(|e| {
        input(format!(
            "--keep-series {}: cannot create ({e})",
            dir.display()
        ))
    })?;
    Ok(dir.to_path_buf())
}
