//! `acmlab study …`: one study, or one shard of it, streamed to its table.

use std::path::PathBuf;

use acmlab::study::Shard;
use acmlab::study::session::{StudyError, StudyRun, StudySpec, default_jobs, series_folder};

use super::input;
use super::progress::Progress;
use crate::cli::common::{ExcitationArgs, PresetArgs, check_range};
use crate::cli::simulate::NumericsArgs;

#[derive(clap::Args, Debug)]
pub struct RunArgs {
    /// A varied key: KEY=FROM:TO:N (linear), KEY=FROM:TO:log:N, KEY=FROM:TO (a range to
    /// sample) or KEY=a,b,c; KEY is a preset key as for --set (repeatable).
    #[arg(long, value_name = "KEY=LEVELS")]
    vary: Vec<String>,
    /// A study file: [vary] KEY = "FROM:TO:N" or [a, b, c]; [study] sample, method, seed.
    #[arg(long, value_name = "FILE")]
    spec: Option<PathBuf>,
    /// Sample instead of a full grid: lhs:N (Latin hypercube), sobol:N (quasi-random) or
    /// saltelli:N (for Sobol indices: N a power of two, N·(k + 2) runs over k keys).
    #[arg(long, value_name = "KIND:N")]
    sample: Option<String>,
    /// With saltelli:N: also the rows for the second-order indices (N·(2k + 2) runs).
    #[arg(long)]
    second_order: bool,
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
    /// A chart (PNG): one key — a panel per result; two — a heat map; Morris — μ* vs σ;
    /// Saltelli — the Sobol indices' bars.
    #[arg(long, value_name = "FILE")]
    plot: Option<PathBuf>,
    /// The results the chart shows, comma-separated column names: a heat map or the Morris
    /// chart the first (default mean_opening_deg), one key a panel each (up to six; default
    /// mean_opening_deg, amplitude_deg, flap_mode_operating_hz).
    #[arg(long, value_name = "COLUMNS", default_value = "")]
    chart_output: String,
}

/// Threads for the runs: --jobs, else SLURM_CPUS_PER_TASK, else the CPUs of this process's
/// affinity mask.
fn jobs(asked: Option<usize>) -> anyhow::Result<usize> {
    match asked {
        Some(n) if !(1..=1024).contains(&n) => Err(input(format!("--jobs {n}: allowed 1 … 1024"))),
        Some(n) => Ok(n),
        None => Ok(default_jobs()),
    }
}

pub fn run_study(args: RunArgs) -> anyhow::Result<()> {
    let out = args
        .out
        .clone()
        .ok_or_else(|| input("--out FILE is needed: the results table (CSV)"))?;
    let spec = StudySpec::build(
        &args.vary,
        args.spec.as_deref(),
        args.sample.clone(),
        args.method.clone(),
        args.seed,
    )
    .and_then(|s| s.with_second_order(args.second_order))
    .map_err(study_error)?;
    if let Some(d) = args.duration {
        check_range("--duration", d, 1e-3, 3600.0, "s")?;
    }
    let (mut base, base_preset) =
        args.numerics
            .study_base(&args.preset, &args.excitation, args.duration)?;
    if let Some(dir) = &args.keep_series {
        base.keep_series = Some(series_folder(dir).map_err(study_error)?);
    }
    let shard = match (&args.shard, &args.shard_from_env) {
        (Some(s), _) => Shard::parse(s).map_err(input)?,
        (None, Some(engine)) => {
            Shard::from_env(engine, args.shards, &|k| std::env::var(k).ok()).map_err(input)?
        }
        (None, None) => Shard::default(),
    };
    let jobs = jobs(args.jobs)?;
    let study = StudyRun {
        spec: &spec,
        base: &base,
        base_preset: &base_preset,
        shard,
        jobs,
        out: &out,
        resume: args.resume,
    };
    // Refuse a spec that cannot run before the chart's file is checked.
    study.plan().map_err(study_error)?;
    // The chart is drawn after the last run: find out now that it cannot be written.
    if let Some(p) = args.plot.as_deref().filter(|_| shard.count == 1) {
        acmlab::io::AtomicFile::check_writable(p)?;
    }
    let progress = std::sync::OnceLock::<Progress>::new();
    let result = study
        .run(
            |s| {
                eprintln!(
                    "study: {} points ({}), shard {shard}: {} to run{} on {jobs} threads → {}",
                    s.total_points,
                    spec.design.label(),
                    s.to_run,
                    if s.already_done == 0 {
                        String::new()
                    } else {
                        format!(" ({} already in the partial file)", s.already_done)
                    },
                    out.display()
                );
                let _ = progress.set(Progress::new(s.to_run));
            },
            &|d, t| {
                if let Some(p) = progress.get() {
                    p.set(d, t)
                }
            },
        )
        .map_err(study_error)?;
    if let Some(p) = progress.get() {
        p.finish();
    }
    let (ran, ok, invalid, failed) = result.ran;
    println!(
        "study: {ran} points run in {:.2} s ({:.3} s per point on {jobs} threads): {ok} ok, {invalid} invalid, {failed} failed → {}",
        result.wall_s,
        result.wall_s / ran.max(1) as f64,
        out.display()
    );
    if shard.count == 1 {
        result
            .whole(&study)
            .finish(args.plot.as_deref(), &args.chart_output)
            .map(|f| super::print_finished(&f))
            .map_err(super::whole_error)?;
    } else if args.plot.is_some() {
        eprintln!("note: --plot is drawn for the whole study: give it to `acmlab study merge`");
    }
    if let Some(line) = result.nothing_ok(&out) {
        return Err(anyhow::anyhow!("{line}"));
    }
    Ok(())
}

/// A study's error for the command line: the spec's and the flags' are the user's (exit 2).
fn study_error(e: StudyError) -> anyhow::Error {
    match e {
        StudyError::Input(m) | StudyError::Output(m) => input(m),
        other => anyhow::Error::new(other),
    }
}
