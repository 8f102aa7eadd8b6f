//! A study as plain data, for engines that run it elsewhere (a dask worker, a spawned process,
//! a Ray actor): the manifest's spec text — the base preset's TOML, the varied keys, the
//! design and seed, the numerics — rebuilt into the study in any process, and its points run
//! there at one thread; chunks come back as the table's rows and are kept as part files in
//! the `--shard` format (a table with its manifest beside), which the existing merge joins and
//! checks for missing and doubled points.

use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use super::design::{Design, Plan};
use super::outcome::StudyBase;
use super::session::{StudyError, StudyRun, StudySpec};
use super::table::{self, Manifest, Rows};
use super::{Factor, Shard, run_points};

fn input(e: impl std::fmt::Display) -> StudyError {
    StudyError::Input(e.to_string())
}

/// The description of a study that travels to its workers.
#[derive(Clone, Debug, PartialEq)]
pub struct TaskText {
    /// The manifest's spec as JSON text: all a worker needs to rebuild the study.
    pub spec: String,
    /// Its hash (the manifest's `spec_hash`).
    pub spec_hash: String,
    /// Points of the whole study.
    pub total_points: usize,
    /// The table's columns.
    pub columns: Vec<String>,
    /// The whole study's manifest (JSON text), the parts' template.
    pub manifest: String,
}

/// Describes the study `run` (its spec checked as [`StudyRun::plan`] checks it).
pub fn describe(run: &StudyRun) -> Result<TaskText, StudyError> {
    let plan = run.plan()?;
    let spec = run.spec_json();
    let manifest = Manifest::new(
        spec.clone(),
        plan.len(),
        Shard::default(),
        &run.spec.factors,
    );
    Ok(TaskText {
        spec: serde_json::to_string(&spec).map_err(input)?,
        spec_hash: manifest.spec_hash.clone(),
        total_points: plan.len(),
        columns: manifest.columns.clone(),
        manifest: serde_json::to_string(&manifest).map_err(input)?,
    })
}

/// A study rebuilt from its spec text, ready to run any of its points.
pub struct StudyTask {
    spec: StudySpec,
    base: StudyBase,
    plan: Plan,
    /// The spec's hash.
    pub spec_hash: String,
}

/// The design of a manifest's spec (its `design` label: `grid`, `sobol:64`, …).
pub fn design_of(spec: &serde_json::Value) -> Result<Design, StudyError> {
    let label = spec["design"].as_str().unwrap_or("grid");
    if label == "grid" {
        return Ok(Design::Grid);
    }
    Design::parse(label.split_whitespace().next().unwrap_or(label)).map_err(input)
}

/// The varied keys of a manifest's spec, with their levels.
pub fn factors_of(spec: &serde_json::Value) -> Result<Vec<Factor>, StudyError> {
    spec["factors"]
        .as_array()
        .ok_or_else(|| input("the spec has no factors"))?
        .iter()
        .map(|f| {
            let key = f["key"]
                .as_str()
                .ok_or_else(|| input("a factor has no key"))?;
            let levels = f["levels"]
                .as_str()
                .ok_or_else(|| input(format!("{key}: no levels")))?;
            Factor::parse_levels(key, levels).map_err(input)
        })
        .collect()
}

impl StudyTask {
    /// Rebuilds the study of `spec` (the JSON text of [`TaskText::spec`]); refused if it does
    /// not rebuild to the same spec (another acmlab version, an edited text).
    pub fn from_spec_text(spec: &str) -> Result<Self, StudyError> {
        let json: serde_json::Value =
            serde_json::from_str(spec).map_err(|e| input(format!("the study's spec: {e}")))?;
        let preset_text = json["base_preset"]
            .as_str()
            .ok_or_else(|| input("the study's spec has no base_preset"))?;
        let number = |k: &str| json[k].as_f64();
        let (base, base_preset) = StudyBase::from_text(
            preset_text,
            "the study's base preset",
            Vec::new(),
            Vec::new(),
            number("beta"),
            number("gamma"),
            number("duration_s"),
        )
        .map_err(input)?;
        let study_spec = StudySpec {
            factors: factors_of(&json)?,
            design: design_of(&json)?,
            seed: json["seed"].as_u64().unwrap_or(1),
        };
        let run = StudyRun {
            spec: &study_spec,
            base: &base,
            base_preset: &base_preset,
            shard: Shard::default(),
            jobs: 1,
            out: Path::new(""),
            resume: false,
        };
        let again = describe(&run)?;
        let hash = format!("{:016x}", table::fnv1a(spec.as_bytes()));
        if again.spec_hash != hash {
            return Err(input(format!(
                "the study's spec does not rebuild here (spec {hash}, rebuilt {}): is this acmlab {} the version that made it?",
                again.spec_hash,
                env!("CARGO_PKG_VERSION")
            )));
        }
        let plan = run.plan()?;
        Ok(Self {
            spec: study_spec,
            base,
            plan,
            spec_hash: hash,
        })
    }

    /// Points of the study.
    pub fn total_points(&self) -> usize {
        self.plan.len()
    }

    /// Runs the points `indices` at one thread and returns their rows (the table's cells),
    /// in the order given; a point that cannot run is a status row. `cancel` stops it (the
    /// points not yet run are then left out).
    pub fn run(
        &self,
        indices: &[usize],
        cancel: Option<Arc<AtomicBool>>,
    ) -> Result<Vec<Vec<String>>, StudyError> {
        if let Some(&bad) = indices.iter().find(|&&i| i >= self.plan.len()) {
            return Err(input(format!(
                "point {bad}: the study has points 0 … {}",
                self.plan.len().saturating_sub(1)
            )));
        }
        let mut sorted = indices.to_vec();
        sorted.sort_unstable();
        sorted.dedup();
        let mut base = self.base.clone();
        base.cancel = cancel;
        let mut rows: Vec<Vec<String>> = Vec::with_capacity(sorted.len());
        run_points(
            &base,
            &self.spec.factors,
            &self.plan,
            &sorted,
            1,
            |i, outcome| {
                rows.push(table::row(i, &self.plan.levels[i], &outcome));
                Ok::<(), StudyError>(())
            },
            &|_, _| {},
        )?;
        Ok(rows)
    }
}

impl StudyTask {
    /// Rows for the points `indices` that an engine could not run (their worker died, the
    /// task raised): the points' levels, no results, and `reason` as the status.
    pub fn failed_rows(&self, indices: &[usize], reason: &str) -> Vec<Vec<String>> {
        let status = format!("failed: {}", reason.replace('\n', " "));
        indices
            .iter()
            .filter(|&&i| i < self.plan.len())
            .map(|&i| {
                table::row(
                    i,
                    &self.plan.levels[i],
                    &super::outcome::PointOutcome::failed(status.clone(), 0.0),
                )
            })
            .collect()
    }
}

/// Writes the rows of one chunk as a part file `path` with its manifest beside (the study's
/// `manifest` text, its shard naming the chunk's points), atomically.
pub fn write_part(manifest: &str, rows: &[Vec<String>], path: &Path) -> Result<(), StudyError> {
    let mut m: Manifest =
        serde_json::from_str(manifest).map_err(|e| input(format!("the manifest: {e}")))?;
    let mut table = Rows::new();
    for r in rows {
        let i: usize = r
            .first()
            .and_then(|c| c.parse().ok())
            .ok_or_else(|| input("a row without its point index"))?;
        if r.len() != m.columns.len() {
            return Err(input(format!(
                "point {i}: {} cells for {} columns",
                r.len(),
                m.columns.len()
            )));
        }
        if table.insert(i, r.clone()).is_some() {
            return Err(input(format!("point {i} twice in one part")));
        }
    }
    let (first, last) = (
        table.keys().next().copied().unwrap_or(0),
        table.keys().next_back().copied().unwrap_or(0),
    );
    m.shard = format!("points {first}…{last} ({} points)", table.len());
    m.outcomes = Some(table::Outcomes::of(&m.columns, &table));
    table::write_table(path, &m.columns, &table).map_err(|e| StudyError::Output(e.to_string()))?;
    m.write_beside(path)
        .map_err(|e| StudyError::Output(e.to_string()))
}

/// A merged study: its table, its manifest, and what finishing it wrote (Morris, Sobol, chart).
pub struct Merged {
    /// The table's columns.
    pub header: Vec<String>,
    /// Its rows by point index.
    pub rows: Rows,
    /// The merged manifest.
    pub manifest: Manifest,
    /// The Morris or Sobol table and the chart.
    pub finished: super::whole::Finished,
}

/// Joins the part files `parts` of one study into `out` (CSV or Parquet) with its manifest —
/// refused if a point is missing or doubled, or a part is of another study — then writes what
/// a complete study writes (the Morris table, a Saltelli study's indices, the chart `plot` of
/// the results `chart_output`).
pub fn merge_parts(
    parts: &[std::path::PathBuf],
    out: &Path,
    plot: Option<&Path>,
    chart_output: &str,
) -> Result<Merged, StudyError> {
    for path in std::iter::once(out).chain(plot) {
        crate::io::AtomicFile::check_writable(path)
            .map_err(|e| StudyError::Output(e.to_string()))?;
    }
    let (header, rows, manifest) = table::merge(parts).map_err(input)?;
    table::write_table(out, &header, &rows).map_err(|e| StudyError::Table(e.to_string()))?;
    manifest
        .write_beside(out)
        .map_err(|e| StudyError::Table(e.to_string()))?;
    let factors = factors_of(&manifest.spec)?;
    let design = design_of(&manifest.spec)?;
    let seed = manifest.spec["seed"].as_u64().unwrap_or(1);
    let plan = super::design::plan(&factors, design, seed).map_err(input)?;
    if plan.len() != manifest.total_points {
        return Err(StudyError::Table(format!(
            "the manifest's study does not rebuild ({} points, {} recorded)",
            plan.len(),
            manifest.total_points
        )));
    }
    let finished = super::whole::WholeStudy {
        out,
        header: &header,
        rows: &rows,
        factors: &factors,
        plan: &plan,
        design,
    }
    .finish(plot, chart_output)
    .map_err(|e| match e {
        super::whole::WholeError::Input(m) => StudyError::Input(m),
        super::whole::WholeError::Output(m) => StudyError::Table(m),
    })?;
    Ok(Merged {
        header,
        rows,
        manifest,
        finished,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_task_rebuilds_from_its_text_and_runs_like_the_study() {
        let spec = StudySpec::build(
            &["flap.counterweight_mass_kg=0.044:0.052".into()],
            None,
            Some("saltelli:2".into()),
            None,
            Some(3),
        )
        .expect("spec");
        let (base, preset) = StudyBase::new(
            None,
            Vec::new(),
            vec![crate::model::Override::float(
                "simulation.time_step_s",
                0.004,
            )],
            None,
            None,
            Some(1.0),
        )
        .expect("base");
        let run = StudyRun {
            spec: &spec,
            base: &base,
            base_preset: &preset,
            shard: Shard::default(),
            jobs: 1,
            out: Path::new(""),
            resume: false,
        };
        let text = describe(&run).expect("describe");
        assert_eq!(text.total_points, 6);
        let task = StudyTask::from_spec_text(&text.spec).expect("rebuilds");
        assert_eq!(task.spec_hash, text.spec_hash);
        let rows = task.run(&[4, 1], None).expect("runs");
        assert_eq!(rows.len(), 2);
        assert_eq!(rows[0][0], "1");
        let plan = run.plan().expect("plan");
        let direct = base.run(4, &spec.factors, &plan.levels[4]);
        let direct_row = table::row(4, &plan.levels[4], &direct);
        let wall = text
            .columns
            .iter()
            .position(|c| c == "wall_time_s")
            .expect("wall");
        for (c, (a, b)) in rows[1].iter().zip(&direct_row).enumerate() {
            if c != wall {
                assert_eq!(a, b, "column {}", text.columns[c]);
            }
        }
        let e = task.run(&[6], None).expect_err("beyond");
        assert!(e.to_string().contains("points 0 … 5"), "{e}");
        let edited = text.spec.replace("\"seed\":3", "\"seed\":4");
        assert!(
            StudyTask::from_spec_text(&edited).is_ok(),
            "an edited seed is a new study"
        );
    }
}
