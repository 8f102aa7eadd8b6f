//! `acmlab study`: design studies over preset keys (grid, Latin hypercube, Sobol sampling,
//! Morris screening) on all cores, in shards across machines, resumable; `acmlab study merge`
//! joins the shards. The work is in `acmlab::study`; this file reads flags and writes files.

use std::collections::BTreeMap;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::Instant;

use acmlab::study::design::{Design, Plan, plan};
use acmlab::study::morris::{MorrisEffect, screen};
use acmlab::study::table::{self, Manifest, TableWriter};
use acmlab::study::{Factor, Level, OUTPUTS, Shard, run_points};
use anyhow::{Context, anyhow};
use indicatif::{ProgressBar, ProgressStyle};

use super::InputError;
use super::common::{ExcitationArgs, PresetArgs, check_range};
use super::simulate::NumericsArgs;

#[derive(clap::Args, Debug)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct StudyArgs {
    #[command(subcommand)]
    command: Option<StudyCommand>,
    #[command(flatten)]
    run: RunArgs,
}

#[derive(clap::Subcommand, Debug)]
enum StudyCommand {
    /// Join the parts of a sharded study (checks that no point is missing or doubled).
    Merge(MergeArgs),
}

#[derive(clap::Args, Debug)]
struct MergeArgs {
    /// The parts' tables (each with its .manifest.json beside it).
    #[arg(required = true, value_name = "PARTS")]
    parts: Vec<PathBuf>,
    /// The merged table (CSV, or Parquet if the name ends in .parquet).
    #[arg(long, value_name = "FILE")]
    out: PathBuf,
    /// A chart of the merged study (PNG).
    #[arg(long, value_name = "FILE")]
    plot: Option<PathBuf>,
    /// The result the chart shows (a column name).
    #[arg(long, value_name = "COLUMN", default_value = "mean_opening_deg")]
    chart_output: String,
}

#[derive(clap::Args, Debug)]
struct RunArgs {
    /// A varied key: KEY=FROM:TO:N (linear), KEY=FROM:TO:log:N, KEY=FROM:TO (a range to
    /// sample) or KEY=a,b,c; KEY is a preset key as for --set (repeatable).
    #[arg(long, value_name = "KEY=LEVELS")]
    vary: Vec<String>,
    /// A study file: [vary] KEY = "FROM:TO:N" or [a, b, c]; [study] sample, method, seed.
    #[arg(long, value_name = "FILE")]
    spec: Option<PathBuf>,
    /// Sample instead of a full grid: lhs:N (Latin hypercube) or sobol:N (quasi-random).
    #[arg(long, value_name = "KIND:N")]
    sample: Option<String>,
    /// Sensitivity screening: morris:R (R trajectories of k + 1 runs each).
    #[arg(long, value_name = "morris:R")]
    method: Option<String>,
    /// Seed of the sampled designs.
    #[arg(long, value_name = "N")]
    seed: Option<u64>,
    #[command(flatten)]
    excitation: ExcitationArgs,
    #[command(flatten)]
    preset: PresetArgs,
    #[command(flatten)]
    numerics: NumericsArgs,
    /// Simulated time of each run, s (default: the burst plus 6 s, as simulate).
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    duration: Option<f64>,
    /// The results table, one row per point: CSV, or Parquet if the name ends in .parquet.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    /// Runs in parallel (default: SLURM_CPUS_PER_TASK, else the CPUs this process may use).
    #[arg(long, value_name = "N")]
    jobs: Option<usize>,
    /// Run only shard K of N (1-based): the points i with i mod N = K − 1.
    #[arg(long, value_name = "K/N")]
    shard: Option<String>,
    /// Take the shard from the cluster: slurm (job array) or k8s (indexed Job).
    #[arg(long, value_name = "ENGINE", conflicts_with = "shard")]
    shard_from_env: Option<String>,
    /// Number of shards, for --shard-from-env k8s (or a Slurm array without a task count).
    #[arg(long, value_name = "N")]
    shards: Option<usize>,
    /// Continue OUT.partial of an interrupted run of the same study, skipping its points.
    #[arg(long)]
    resume: bool,
    /// Also write each run's time series to DIR/point_NNNNNN.csv.
    #[arg(long, value_name = "DIR")]
    keep_series: Option<PathBuf>,
    /// A chart (PNG): one key — a panel per result; two — a heat map; Morris — μ* vs σ.
    #[arg(long, value_name = "FILE")]
    plot: Option<PathBuf>,
    /// The result a heat map or the Morris chart shows (a column name).
    #[arg(long, value_name = "COLUMN", default_value = "mean_opening_deg")]
    chart_output: String,
}

pub fn run(args: StudyArgs) -> anyhow::Result<()> {
    match args.command {
        Some(StudyCommand::Merge(m)) => merge(m),
        None => run_study(args.run),
    }
}

fn input(e: impl std::fmt::Display) -> anyhow::Error {
    InputError(anyhow!("{e}")).into()
}

/// What a study file holds: the varied keys, `sample`, `method` and `seed` of its [study].
type StudyFile = (Vec<Factor>, Option<String>, Option<String>, Option<u64>);

/// The [vary] and [study] tables of a study file.
fn read_spec(path: &Path) -> anyhow::Result<StudyFile> {
    let text = acmlab::model::load::read_text_file(path, acmlab::model::load::MAX_PRESET_BYTES)
        .map_err(|e| input(format!("{}: cannot read ({e})", path.display())))?;
    let doc: toml::Table = text
        .parse()
        .map_err(|e: toml::de::Error| input(format!("{}: {}", path.display(), e.message())))?;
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
                Factor::parse_levels(key, &spec)
                    .map_err(|e| input(format!("{}: {e}", path.display())))?,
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
    Ok((factors, text_of("sample"), text_of("method"), seed))
}

/// Threads for the runs: --jobs, else SLURM_CPUS_PER_TASK, else the CPUs of this process's
/// affinity mask.
fn jobs(asked: Option<usize>) -> anyhow::Result<usize> {
    if let Some(n) = asked {
        if !(1..=1024).contains(&n) {
            return Err(input(format!("--jobs {n}: allowed 1 … 1024")));
        }
        return Ok(n);
    }
    if let Some(n) = std::env::var("SLURM_CPUS_PER_TASK")
        .ok()
        .and_then(|v| v.trim().parse::<usize>().ok())
        .filter(|&n| n > 0)
    {
        return Ok(n);
    }
    Ok(std::thread::available_parallelism().map_or(1, |n| n.get()))
}

/// Progress: a bar with its ETA on a terminal, else a plain line every 10 % (cluster logs).
struct Progress {
    bar: Option<ProgressBar>,
    started: Instant,
    last_tenth: std::sync::atomic::AtomicUsize,
}

impl Progress {
    fn new(total: usize) -> Self {
        let bar = std::io::stderr().is_terminal().then(|| {
            let bar = ProgressBar::new(total as u64);
            if let Ok(style) = ProgressStyle::with_template(
                "study [{bar:40}] {pos}/{len} points, {elapsed} elapsed, eta {eta}",
            ) {
                bar.set_style(style.progress_chars("=> "));
            }
            bar
        });
        Self {
            bar,
            started: Instant::now(),
            last_tenth: 0.into(),
        }
    }

    fn set(&self, done: usize, total: usize) {
        if let Some(bar) = &self.bar {
            bar.set_position(done as u64);
            return;
        }
        let tenth = done * 10 / total.max(1);
        if tenth
            > self
                .last_tenth
                .swap(tenth, std::sync::atomic::Ordering::Relaxed)
        {
            let elapsed = self.started.elapsed().as_secs_f64();
            let eta = elapsed * (total - done) as f64 / done.max(1) as f64;
            eprintln!(
                "study: {done}/{total} points ({}%), {elapsed:.1} s elapsed, eta {eta:.0} s",
                done * 100 / total.max(1)
            );
        }
    }

    fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

fn run_study(args: RunArgs) -> anyhow::Result<()> {
    let out = args
        .out
        .clone()
        .ok_or_else(|| input("--out FILE is needed: the results table (CSV)"))?;
    let mut factors = Vec::new();
    let (mut sample, mut method, mut seed) = (args.sample.clone(), args.method.clone(), args.seed);
    if let Some(path) = &args.spec {
        let (f, s, m, sd) = read_spec(path)?;
        factors.extend(f);
        sample = sample.or(s);
        method = method.or(m);
        seed = seed.or(sd);
    }
    for v in &args.vary {
        factors.push(Factor::parse(v).map_err(input)?);
    }
    if factors.is_empty() {
        return Err(input(
            "nothing varies: give --vary KEY=FROM:TO:N (or KEY=a,b,c), or --spec FILE",
        ));
    }
    let mut keys = std::collections::BTreeSet::new();
    if let Some(f) = factors.iter().find(|f| !keys.insert(f.key.clone())) {
        return Err(input(format!("--vary {}: the key is varied twice", f.key)));
    }
    let design = match (&sample, &method) {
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
    let seed = seed.unwrap_or(1);
    if let Some(d) = args.duration {
        check_range("--duration", d, 1e-3, 3600.0, "s")?;
    }
    let (base, base_preset) =
        args.numerics
            .study_base(&args.preset, &args.excitation, args.duration)?;
    let mut base = base;
    if let Some(dir) = &args.keep_series {
        std::fs::create_dir_all(dir).map_err(|e| {
            input(format!(
                "--keep-series {}: cannot create ({e})",
                dir.display()
            ))
        })?;
        base.keep_series = Some(dir.clone());
    }
    let plan = plan(&factors, design, seed).map_err(input)?;
    // A key the preset does not have is a typo, not an invalid point: refuse the study.
    if let Err(e) = base.preset_at(&factors, &plan.levels[0])
        && (e.contains("unknown key")
            || e.contains("expects a name")
            || e.contains("not a whole number"))
    {
        return Err(input(format!("--vary: {e}")));
    }
    let shard = match (&args.shard, &args.shard_from_env) {
        (Some(s), _) => Shard::parse(s).map_err(input)?,
        (None, Some(engine)) => {
            Shard::from_env(engine, args.shards, &|k| std::env::var(k).ok()).map_err(input)?
        }
        (None, None) => Shard::default(),
    };
    let jobs = jobs(args.jobs)?;
    let spec = serde_json::json!({
        "base_preset": base_preset.to_toml_string(),
        "factors": factors.iter().map(|f| serde_json::json!({"key": f.key, "levels": f.levels.spec_text()})).collect::<Vec<_>>(),
        "design": design.label(),
        "seed": seed,
        "beta": args.numerics.beta,
        "gamma": args.numerics.gamma,
        "duration_s": args.duration,
    });
    let manifest = Manifest::new(spec, plan.len(), shard, &factors);
    let columns = table::columns(&factors);
    if args.resume && table::partial_path(&out).is_file() {
        let old = Manifest::read_beside(&out)?;
        if old.spec_hash != manifest.spec_hash || old.shard != manifest.shard {
            return Err(input(format!(
                "--resume: {} is of another study or shard (spec {} shard {}, this one {} shard {})",
                table::partial_path(&out).display(),
                old.spec_hash,
                old.shard,
                manifest.spec_hash,
                manifest.shard
            )));
        }
    }
    let (mut writer, done) = TableWriter::open(&out, &columns, args.resume)?;
    manifest.write_beside(&out)?;
    let indices: Vec<usize> = (0..plan.len())
        .filter(|&i| shard.contains(i) && !done.contains_key(&i))
        .collect();
    eprintln!(
        "study: {} points ({}), shard {shard}: {} to run{} on {jobs} threads → {}",
        plan.len(),
        design.label(),
        indices.len(),
        if done.is_empty() {
            String::new()
        } else {
            format!(" ({} already in the partial file)", done.len())
        },
        out.display()
    );
    let started = Instant::now();
    let progress = Progress::new(indices.len());
    let mut counts = BTreeMap::<&'static str, usize>::new();
    run_points(
        &base,
        &factors,
        &plan,
        &indices,
        jobs,
        |i, outcome| {
            let kind = if outcome.status == "ok" {
                "ok"
            } else if outcome.status.starts_with("invalid") {
                "invalid"
            } else {
                "failed"
            };
            *counts.entry(kind).or_default() += 1;
            writer.push(&table::row(i, &plan.levels[i], &outcome))
        },
        &|d, t| progress.set(d, t),
    )?;
    progress.finish();
    writer.complete()?;
    let wall = started.elapsed().as_secs_f64();
    println!(
        "study: {} points run in {wall:.2} s ({:.3} s per point on {jobs} threads): {} ok, {} invalid, {} failed → {}",
        indices.len(),
        wall / indices.len().max(1) as f64,
        counts.get("ok").unwrap_or(&0),
        counts.get("invalid").unwrap_or(&0),
        counts.get("failed").unwrap_or(&0),
        out.display()
    );
    if shard.count == 1 {
        let (header, rows) = table::read_table(&out, Some(&columns))?;
        finish_whole(
            &out,
            &header,
            &rows,
            &factors,
            &plan,
            matches!(design, Design::Morris { .. }),
            args.plot.as_deref(),
            &args.chart_output,
        )?;
    } else if args.plot.is_some() {
        eprintln!("note: --plot is drawn for the whole study: give it to `acmlab study merge`");
    }
    Ok(())
}

/// The numeric value of `column` in each row.
fn column_values(
    header: &[String],
    rows: &BTreeMap<usize, Vec<String>>,
    column: &str,
) -> Option<Vec<f64>> {
    let c = header.iter().position(|h| h == column)?;
    Some(
        rows.values()
            .map(|r| r.get(c).and_then(|v| v.parse().ok()).unwrap_or(f64::NAN))
            .collect(),
    )
}

/// With every point in: the Morris table and the chart.
#[allow(clippy::too_many_arguments)]
fn finish_whole(
    out: &Path,
    header: &[String],
    rows: &table::Rows,
    factors: &[Factor],
    plan: &Plan,
    is_morris: bool,
    plot: Option<&Path>,
    chart_output: &str,
) -> anyhow::Result<()> {
    if plot.is_some() && !header.iter().any(|h| h == chart_output) {
        return Err(input(format!(
            "--chart-output {chart_output}: allowed {}",
            OUTPUTS.join(", ")
        )));
    }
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
    if is_morris {
        let effects = screen(plan, factors.len(), &y);
        let path = with_suffix(out, ".morris.csv");
        write_morris(&path, factors, &effects)?;
        println!(
            "Morris screening (μ*: mean |elementary effect| per unit range of the key) → {}",
            path.display()
        );
        for (o, name) in OUTPUTS.iter().enumerate().filter(|(_, n)| {
            [
                "mean_opening_deg",
                "amplitude_deg",
                "flap_mode_operating_hz",
            ]
            .contains(n)
        }) {
            let mut ranked: Vec<&MorrisEffect> = effects.iter().filter(|e| e.output == o).collect();
            ranked.sort_by(|a, b| b.mu_star.total_cmp(&a.mu_star));
            let list: Vec<String> = ranked
                .iter()
                .map(|e| format!("{} {:.3}", factors[e.factor].key, e.mu_star))
                .collect();
            println!("  {name}: {}", list.join(", "));
        }
        if let Some(p) = plot {
            let o = OUTPUTS.iter().position(|n| *n == chart_output).unwrap_or(0);
            let points: Vec<(String, f64, f64)> = effects
                .iter()
                .filter(|e| e.output == o)
                .map(|e| (factors[e.factor].key.clone(), e.mu_star, e.sigma))
                .collect();
            let img = acmlab::view::study_chart::mu_sigma(
                &format!("Morris screening of {chart_output}"),
                &points,
                900,
                600,
            );
            save_png(p, &img)?;
        }
        return Ok(());
    }
    let Some(p) = plot else { return Ok(()) };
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
            let log = matches!(factors[0].levels, acmlab::study::Levels::Log { .. });
            let panels: Vec<acmlab::view::study_chart::Panel> = [
                "mean_opening_deg",
                "amplitude_deg",
                "flap_mode_operating_hz",
            ]
            .iter()
            .map(|name| {
                let o = OUTPUTS.iter().position(|n| n == name).unwrap_or(0);
                acmlab::view::study_chart::Panel {
                    y_label: name.to_string(),
                    points: x.iter().zip(&outputs[o]).map(|(a, b)| (*a, *b)).collect(),
                }
            })
            .collect();
            acmlab::view::study_chart::panels(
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
            acmlab::view::study_chart::HeatMap {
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
            eprintln!(
                "note: --plot draws one key (panels), a two-key grid (heat map) or a Morris study; this study is none of them"
            );
            return Ok(());
        }
    };
    save_png(p, &img)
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

fn save_png(path: &Path, img: &image::RgbaImage) -> anyhow::Result<()> {
    acmlab::view::frame_sinks::write_png(path, img)?;
    println!("chart → {}", path.display());
    Ok(())
}

fn write_morris(path: &Path, factors: &[Factor], effects: &[MorrisEffect]) -> anyhow::Result<()> {
    let file = acmlab::io::AtomicFile::create(path)?;
    let mut w = csv::Writer::from_writer(file);
    w.write_record(["key", "output", "mu_star", "mu", "sigma", "effects"])?;
    let n = acmlab::io::format_number;
    for e in effects {
        w.write_record([
            factors[e.factor].key.clone(),
            OUTPUTS[e.output].to_string(),
            n(e.mu_star),
            n(e.mu),
            n(e.sigma),
            e.effects.to_string(),
        ])?;
    }
    let file = w
        .into_inner()
        .map_err(|e| anyhow!("{}: {}", path.display(), e.error()))?;
    file.commit()?;
    Ok(())
}

fn merge(args: MergeArgs) -> anyhow::Result<()> {
    let (header, rows, manifest) = table::merge(&args.parts).map_err(input)?;
    table::write_table(&args.out, &header, &rows)?;
    manifest.write_beside(&args.out)?;
    println!(
        "merged {} parts: {} points → {}",
        args.parts.len(),
        rows.len(),
        args.out.display()
    );
    // The design again from the manifest's spec, for Morris and the chart.
    let spec = &manifest.spec;
    let factors: Vec<Factor> = spec["factors"]
        .as_array()
        .map(|fs| {
            fs.iter()
                .filter_map(|f| {
                    Factor::parse_levels(f["key"].as_str()?, f["levels"].as_str()?).ok()
                })
                .collect()
        })
        .unwrap_or_default();
    let label = spec["design"].as_str().unwrap_or("grid");
    let design = if label == "grid" {
        Design::Grid
    } else {
        Design::parse(label.split_whitespace().next().unwrap_or(label)).map_err(input)?
    };
    let seed = spec["seed"].as_u64().unwrap_or(1);
    let plan = plan(&factors, design, seed).map_err(input)?;
    if plan.len() != manifest.total_points {
        return Err(anyhow!(
            "the manifest's study does not rebuild ({} points, {} recorded)",
            plan.len(),
            manifest.total_points
        ));
    }
    finish_whole(
        &args.out,
        &header,
        &rows,
        &factors,
        &plan,
        matches!(design, Design::Morris { .. }),
        args.plot.as_deref(),
        &args.chart_output,
    )
    .context("after the merge")
}
