//! `acmlab study …`: one study, or one shard of it, streamed to its table.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::time::Instant;

use acmlab::study::design::{Design, plan};
use acmlab::study::table::{self, Manifest, TableWriter};
use acmlab::study::{Factor, Shard, run_points};

use super::input;
use super::progress::Progress;
use super::spec_file::read_spec;
use crate::cli::common::{ExcitationArgs, PresetArgs, check_range};
use crate::cli::simulate::NumericsArgs;
use acmlab::study::whole::WholeStudy;

#[derive(clap::Args, Debug)]
pub struct RunArgs {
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

pub fn run_study(args: RunArgs) -> anyhow::Result<()> {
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
    // A key or table the preset does not have is a typo, and a level of the wrong type for
    // its key cannot run: refuse the study before any run, not as invalid rows. Each
    // factor's every listed level is tried alone on the base.
    for (j, f) in factors.iter().enumerate() {
        let levels = f.grid().unwrap_or_else(|_| vec![plan.levels[0][j].clone()]);
        for level in levels {
            if let Err(e) = base.preset_at(std::slice::from_ref(f), std::slice::from_ref(&level))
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
    let shard = match (&args.shard, &args.shard_from_env) {
        (Some(s), _) => Shard::parse(s).map_err(input)?,
        (None, Some(engine)) => {
            Shard::from_env(engine, args.shards, &|k| std::env::var(k).ok()).map_err(input)?
        }
        (None, None) => Shard::default(),
    };
    let jobs = jobs(args.jobs)?;
    // The chart is drawn after the last run: find out now that it cannot be written.
    if let Some(p) = args.plot.as_deref().filter(|_| shard.count == 1) {
        acmlab::io::AtomicFile::check_writable(p)?;
    }
    let spec = serde_json::json!({
        "base_preset": base_preset.to_toml_string(),
        "factors": factors.iter().map(|f| serde_json::json!({"key": f.key, "levels": f.levels.spec_text()})).collect::<Vec<_>>(),
        "design": design.label(),
        "seed": seed,
        "beta": args.numerics.beta,
        "gamma": args.numerics.gamma,
        "duration_s": args.duration,
        // The error target each point's step is chosen for (null: the base fixes the step).
        "tolerance_deg": base_preset.simulation.step_tolerance_deg(),
    });
    let mut manifest = Manifest::new(spec, plan.len(), shard, &factors);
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
    // Nothing has run yet: a folder that does not exist or cannot be written, or a partial
    // file that does not read back, is the user's input (exit 2), as for every other command.
    let (mut writer, done) = TableWriter::open(&out, &columns, args.resume).map_err(input)?;
    manifest.write_beside(&out).map_err(input)?;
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
    // The whole part's outcomes (resumed points too) go into its manifest.
    let (header, rows) = table::read_table(&out, Some(&columns))?;
    let outcomes = table::Outcomes::of(&header, &rows);
    manifest.outcomes = Some(outcomes);
    manifest.write_beside(&out)?;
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
        WholeStudy {
            out: &out,
            header: &header,
            rows: &rows,
            factors: &factors,
            plan: &plan,
            design,
        }
        .finish(args.plot.as_deref(), &args.chart_output)
        .map(|f| super::print_finished(&f))
        .map_err(super::whole_error)?;
    } else if args.plot.is_some() {
        eprintln!("note: --plot is drawn for the whole study: give it to `acmlab study merge`");
    }
    if outcomes.ok == 0 && !rows.is_empty() {
        return Err(anyhow::anyhow!(
            "none of the {} points has results ({} invalid, {} failed): see the status column of {}",
            rows.len(),
            outcomes.invalid,
            outcomes.failed,
            out.display()
        ));
    }
    Ok(())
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
