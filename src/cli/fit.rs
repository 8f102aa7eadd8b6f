//! `acmlab fit`: calibrates preset keys to a measured flap curve (Levenberg–Marquardt with the
//! recording's time shift and zero error as nuisances); table, JSON, calibrated preset, plot.

use std::path::PathBuf;

use acmlab::analysis::measured::load_measured;
use acmlab::fit::damping_models::{Candidate, Ranking, compare, ranking_json};
use acmlab::fit::{FitReport, FitSpec, FittedValue, Loss, fit};
use anyhow::anyhow;

use super::InputError;
use super::common::{ExcitationArgs, PresetArgs, check_range};
use super::simulate::NumericsArgs;

#[derive(clap::Args, Debug)]
pub struct FitArgs {
    /// The measured flap angle: CSV of time (s) and angle (°), as `compare` reads it; NaN or
    /// empty angles (the tracker lost the marker) are left out. Repeat it to fit several
    /// recordings jointly (the keys shared, each recording with its own time shift and angle
    /// offset); one taken with another excitation than the flags' says so after an @:
    /// `run2.csv@frequency=2,cycles=5,voltage=600` (also `waveform=sine`, `shift=S` and
    /// `offset=DEG` to hold its nuisances).
    #[arg(long, value_name = "FILE[@K=V,…]", required = true)]
    measured: Vec<String>,
    /// A recording held out of the fit (same form as --measured): predicted with the start
    /// and with the fitted keys, only its own time shift and angle offset estimated.
    #[arg(long, value_name = "FILE[@K=V,…]")]
    validate: Vec<String>,
    /// The preset keys to fit, e.g. actuator.passive_damping_grade,actuator.d33_m_per_v
    /// (with --damping-model: fitted beside each model's own damping keys).
    #[arg(
        long,
        value_name = "KEY,…",
        value_delimiter = ',',
        required_unless_present = "damping_model"
    )]
    free: Vec<String>,
    /// Fit a damping law with its own keys freed: viscous (the CFC grade), rayleigh (α, β),
    /// loss-factor (η), friction (the grade and the bearing's Coulomb torque); `auto` fits
    /// every one to the same recordings and ranks them by BIC (AIC beside it).
    #[arg(long, value_name = "MODEL|auto")]
    damping_model: Option<String>,
    /// Bounds of a free key (default: a factor of 3 either side of its start).
    #[arg(long, value_name = "KEY=LO:HI")]
    bounds: Vec<String>,
    /// Hold the recording time at which the burst starts, s (default: estimated).
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    time_shift: Option<f64>,
    /// Hold the tracker's zero error (measured − model), ° (default: estimated).
    #[arg(long, value_name = "DEG", allow_negative_numbers = true)]
    angle_offset: Option<f64>,
    /// Solver starts: the start values, then seeded Latin-hypercube points inside the bounds.
    #[arg(long, value_name = "N", default_value_t = 1)]
    starts: usize,
    /// Seed of the extra starts.
    #[arg(long, value_name = "N", default_value_t = 1)]
    seed: u64,
    /// Relative finite-difference step of the Jacobian (in the keys' unbounded space).
    #[arg(long, value_name = "H", default_value_t = acmlab::fit::FD_STEP)]
    fd_step: f64,
    /// The solver's budget per start: at most N × (estimated parameters + 1) evaluations of
    /// the residuals; a fit that runs out of it is reported as not converged (a warning).
    #[arg(long, value_name = "N", default_value_t = acmlab::fit::PATIENCE)]
    patience: usize,
    /// Huber loss with this threshold, ° (outliers count linearly beyond it).
    #[arg(long, value_name = "DEG")]
    huber: Option<f64>,
    #[command(flatten)]
    excitation: ExcitationArgs,
    #[command(flatten)]
    preset: PresetArgs,
    #[command(flatten)]
    numerics: NumericsArgs,
    /// Runs of a Jacobian in parallel (default: the CPUs this process may use).
    #[arg(long, value_name = "N")]
    jobs: Option<usize>,
    /// Write the report as JSON.
    #[arg(long, value_name = "FILE")]
    json: Option<PathBuf>,
    /// Write the calibrated preset (the fitted keys tagged with their deviation and the data).
    #[arg(long, value_name = "FILE")]
    out_preset: Option<PathBuf>,
    /// Plot measured, start and fitted curves and the residuals (PNG).
    #[arg(long, value_name = "FILE")]
    plot: Option<PathBuf>,
}

fn input(e: impl std::fmt::Display) -> anyhow::Error {
    InputError(anyhow!("{e}")).into()
}

/// A fit's error for the command line: its input's are the user's (exit 2).
fn fit_error(e: acmlab::fit::FitError) -> anyhow::Error {
    match e {
        acmlab::fit::FitError::Input(m) => input(m),
        acmlab::fit::FitError::Failed(m) => anyhow!("{m}"),
    }
}

/// A `--measured` or `--validate` argument: the file and its `K=V` pairs.
fn split_recording_arg(text: &str) -> (PathBuf, Vec<(String, String)>) {
    // A file whose own name has an @ is taken whole.
    if std::path::Path::new(text).exists() {
        return (PathBuf::from(text), Vec::new());
    }
    match text.rsplit_once('@') {
        Some((file, pairs)) => (
            PathBuf::from(file),
            pairs
                .split(',')
                .filter(|p| !p.trim().is_empty())
                .map(|p| match p.split_once('=') {
                    Some((k, v)) => (k.trim().to_string(), v.trim().to_string()),
                    None => (p.trim().to_string(), String::new()),
                })
                .collect(),
        ),
        None => (PathBuf::from(text), Vec::new()),
    }
}

/// The recording of a `--measured`/`--validate` argument `text`, on `base` with its own
/// excitation pairs; its nuisances held where its pairs or `held` (the global --time-shift,
/// --angle-offset) say, else estimated (the time shift from the best overlay of the start
/// model).
fn recording(
    flag: &str,
    text: &str,
    base: &acmlab::study::StudyBase,
    held: (Option<f64>, Option<f64>),
) -> anyhow::Result<(acmlab::fit::Recording, PathBuf)> {
    use acmlab::model::Override;
    let (path, pairs) = split_recording_arg(text);
    let measured = load_measured(&path).map_err(input)?;
    let mut base = base.clone();
    let (mut shift, mut offset) = held;
    for (k, v) in &pairs {
        let number = || {
            v.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| input(format!("{flag} {text}: {k}={v} is not a number")))
        };
        match k.as_str() {
            "frequency" => base
                .typed
                .push(Override::float("excitation.frequency_hz", number()?)),
            "voltage" => base
                .typed
                .push(Override::float("excitation.voltage_amplitude_v", number()?)),
            "cycles" => {
                let n = v.parse::<i64>().map_err(|_| {
                    input(format!("{flag} {text}: cycles={v} is not a whole number"))
                })?;
                base.typed.push(Override::integer("excitation.cycles", n));
            }
            "waveform" => base.typed.push(Override::text("excitation.waveform", v)),
            "shift" => shift = Some(number()?),
            "offset" => offset = Some(number()?),
            _ => {
                return Err(input(format!(
                    "{flag} {text}: unknown {k:?}; allowed after @: frequency, voltage, cycles, waveform, shift, offset"
                )));
            }
        }
    }
    let label = path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    );
    let recording = acmlab::fit::setup::recording(&label, base, measured, shift, offset)
        .map_err(|e| input(format!("{flag} {text}: {e}")))?;
    Ok((recording, path))
}

pub fn run(args: FitArgs) -> anyhow::Result<()> {
    let json = args
        .json
        .as_deref()
        .map(acmlab::io::AtomicFile::create)
        .transpose()?;
    let out_preset = args
        .out_preset
        .as_deref()
        .map(acmlab::io::AtomicFile::create)
        .transpose()?;
    if let Some(p) = &args.plot {
        acmlab::io::AtomicFile::check_writable(p)?;
    }
    if !(1..=1000).contains(&args.starts) {
        return Err(input(format!("--starts {}: allowed 1 … 1000", args.starts)));
    }
    check_range("--fd-step", args.fd_step, 1e-8, 0.1, "")?;
    if !(1..=10_000).contains(&args.patience) {
        return Err(input(format!(
            "--patience {}: allowed 1 … 10000",
            args.patience
        )));
    }
    if let Some(k) = args.huber {
        check_range("--huber", k, 1e-6, 90.0, "°")?;
    }
    let candidates = args
        .damping_model
        .as_deref()
        .map(damping_candidates)
        .transpose()?;
    if candidates.is_some() && !args.validate.is_empty() {
        return Err(input(
            "--validate with --damping-model: rank the laws first, then validate the best one with --free its keys and --set damping.model=…",
        ));
    }
    let (base, preset) = args
        .numerics
        .study_base(&args.preset, &args.excitation, None)?;
    let mut bounds = Vec::new();
    for b in &args.bounds {
        let (key, range) = b
            .split_once('=')
            .ok_or_else(|| input(format!("--bounds {b}: expected KEY=LO:HI")))?;
        let (lo, hi) = range
            .split_once(':')
            .and_then(|(l, h)| Some((l.trim().parse::<f64>().ok()?, h.trim().parse::<f64>().ok()?)))
            .ok_or_else(|| input(format!("--bounds {b}: expected KEY=LO:HI with numbers")))?;
        bounds.push((key.to_string(), lo, hi));
    }
    let keys = acmlab::fit::setup::free_keys(&preset, &args.free, &bounds).map_err(fit_error)?;
    let held = (args.time_shift, args.angle_offset);
    let mut recordings = Vec::new();
    let mut paths = Vec::new();
    for text in &args.measured {
        let (r, p) = recording("--measured", text, &base, held)?;
        recordings.push(r);
        paths.push(p);
    }
    let mut holdouts = Vec::new();
    for text in &args.validate {
        holdouts.push(recording("--validate", text, &base, held)?);
    }
    let jobs = args
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
        .clamp(1, 256);
    let runs = std::sync::Arc::new(std::sync::atomic::AtomicUsize::new(0));
    let spec = FitSpec {
        recordings,
        keys,
        loss: args.huber.map_or(Loss::Squares, Loss::Huber),
        jobs,
        cancel: None,
        progress: Some(runs.clone()),
        starts: args.starts,
        seed: args.seed,
        fd_step: args.fd_step,
        patience: args.patience,
        extrapolate: false,
    };
    eprintln!(
        "fitting {} to {} …",
        if candidates.is_some() {
            "each damping model".to_string()
        } else {
            spec.keys
                .iter()
                .map(|k| k.key.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        },
        spec.recordings
            .iter()
            .map(|r| format!("{} ({} samples)", r.label, r.measured.t_s.len()))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let mut ranking_doc: Option<serde_json::Value> = None;
    let (report, preset) = match &candidates {
        None => (
            with_progress(&runs, || fit(&spec)).map_err(fit_error)?,
            preset,
        ),
        Some(candidates) => {
            let (ranking, failed) = with_progress(&runs, || {
                compare(&spec, &preset, candidates, &mut |c, keys| {
                    eprintln!(
                        "damping model {c}: fitting {}",
                        keys.iter()
                            .map(|k| k.key.as_str())
                            .collect::<Vec<_>>()
                            .join(", ")
                    );
                })
            })
            .map_err(fit_error)?;
            for f in &ranking.fits {
                println!("## damping model {}", f.candidate);
                print_report(&f.report);
            }
            print_ranking(&ranking, &failed);
            let (best, with_model) = ranking.best_preset(&preset).map_err(fit_error)?;
            ranking_doc = Some(ranking_json(&ranking, &failed));
            (best.report.clone(), with_model)
        }
    };
    if args.damping_model.is_none() {
        print_report(&report);
    }
    let mut validations = Vec::new();
    for (holdout, _) in &holdouts {
        let v = acmlab::fit::validate(&spec, &report, holdout).map_err(|e| match e {
            acmlab::fit::FitError::Input(m) => input(m),
            acmlab::fit::FitError::Failed(m) => anyhow!("validation on {}: {m}", holdout.label),
        })?;
        println!(
            "held out {}: RMS {:.4}° with the fitted keys (start keys {:.4}°), max {:.4}°, n = {}; its time shift {:.4} s, angle offset {:.4}°",
            v.label,
            v.rms_deg,
            v.start_rms_deg,
            v.max_abs_deg,
            v.n,
            v.time_shift_s,
            v.angle_offset_deg
        );
        if v.rms_deg >= v.start_rms_deg {
            eprintln!(
                "warning: the fitted keys predict {} no better than the start (RMS {:.4}° against {:.4}°): the fit may not carry over to that excitation",
                v.label, v.rms_deg, v.start_rms_deg
            );
        }
        validations.push(v);
    }
    if let Some(file) = json {
        let mut doc = acmlab::fit::report::report_json(&report, &validations);
        if let (Some(ranking), Some(map)) = (ranking_doc, doc.as_object_mut()) {
            map.insert("damping_models".into(), ranking);
        }
        file.write_all_and_commit(serde_json::to_string_pretty(&doc)?.as_bytes())?;
    }
    if let Some(file) = out_preset {
        file.write_all_and_commit(
            acmlab::fit::calibrated_preset(&preset, &report, &paths)?.as_bytes(),
        )?;
        println!(
            "calibrated preset → {}",
            args.out_preset
                .as_ref()
                .map_or(String::new(), |p| p.display().to_string())
        );
    }
    if let Some(p) = &args.plot {
        use acmlab::view::study_chart::{fit_chart_titled, stack_vertically};
        let several = report.recordings.len() + validations.len() > 1;
        let height = if several { 600 } else { 800 };
        let mut panels: Vec<_> = report
            .recordings
            .iter()
            .map(|r| {
                let title = if several {
                    format!(
                        "{}: measured, start and fitted (RMS {:.3}°)",
                        r.label, r.rms_deg
                    )
                } else {
                    "measured, start and fitted flap angle".to_string()
                };
                fit_chart_titled(&r.curves, &title, 1000, height)
            })
            .collect();
        panels.extend(validations.iter().map(|v| {
            fit_chart_titled(
                &v.curves,
                &format!(
                    "{} (held out): predicted with the fitted keys (RMS {:.3}°)",
                    v.label, v.rms_deg
                ),
                1000,
                height,
            )
        }));
        let img = stack_vertically(&panels);
        acmlab::view::frame_sinks::write_png(p, &img)?;
        println!("plot → {}", p.display());
    }
    Ok(())
}

/// Runs `work` with a line on stderr that counts the model runs (shown once it has taken a
/// second, removed at the end).
fn with_progress<T>(runs: &std::sync::atomic::AtomicUsize, work: impl FnOnce() -> T) -> T {
    use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
    use std::sync::atomic::{AtomicBool, Ordering};
    let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::hidden());
    if let Ok(style) = ProgressStyle::with_template("fitting {spinner} {pos} model runs, {elapsed}")
    {
        bar.set_style(style);
    }
    let done = AtomicBool::new(false);
    let started = std::time::Instant::now();
    std::thread::scope(|s| {
        s.spawn(|| {
            let mut shown = false;
            while !done.load(Ordering::Relaxed) {
                if !shown && started.elapsed().as_secs_f64() > 1.0 {
                    bar.set_draw_target(ProgressDrawTarget::stderr());
                    shown = true;
                }
                bar.set_position(runs.load(Ordering::Relaxed) as u64);
                std::thread::sleep(std::time::Duration::from_millis(100));
            }
            bar.finish_and_clear();
        });
        let out = work();
        done.store(true, Ordering::Relaxed);
        out
    })
}

/// The candidates `--damping-model NAME` asks for: one law, or every one for `auto`.
fn damping_candidates(name: &str) -> anyhow::Result<Vec<Candidate>> {
    Candidate::named(name).map_err(|e| input(format!("--damping-model {e}")))
}

/// The ranking table: each law's damping keys ± their deviations, RMS, k, AIC and BIC with
/// their differences to the best, then the verdict.
fn print_ranking(r: &Ranking, failed: &[(Candidate, String)]) {
    println!(
        "| rank | damping model | damping parameters (± std) | RMS ° | k | AIC | ΔAIC | BIC | ΔBIC |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for (i, f) in r.fits.iter().enumerate() {
        let params = f
            .report
            .parameters
            .iter()
            .map(|p| format!("{} = {:.4e} ± {:.2e}", p.key, p.value, p.std))
            .collect::<Vec<_>>()
            .join(", ");
        println!(
            "| {} | {} | {params} | {:.4} | {} | {:.1} | {:.1} | {:.1} | {:.1} |",
            i + 1,
            f.candidate,
            f.report.rms_deg,
            f.k,
            f.aic,
            r.delta_aic(f),
            f.bic,
            r.delta_bic(f)
        );
    }
    for (c, m) in failed {
        println!("| – | {c} | not fitted: {m} | | | | | | |");
    }
    if let (Some(best), Some(next)) = (r.fits.first(), r.fits.get(1)) {
        let gap = r.delta_bic(next);
        let strength = if gap > 10.0 {
            "very strong"
        } else if gap > 6.0 {
            "strong"
        } else if gap > 2.0 {
            "positive"
        } else {
            "not worth more than a bare mention"
        };
        println!(
            "best by BIC: {} (ΔBIC {gap:.1} to {}: {strength} evidence, Kass & Raftery's scale); n = {} samples",
            best.candidate, next.candidate, best.n
        );
    } else if let Some(best) = r.fits.first() {
        println!("fitted: {} (n = {} samples)", best.candidate, best.n);
    }
}

fn print_report(r: &FitReport) {
    println!("| parameter | start | fitted | std |");
    println!("|---|---|---|---|");
    let several = r.recordings.len() > 1;
    let nuisances: Vec<FittedValue> = r
        .recordings
        .iter()
        .flat_map(|rec| {
            [&rec.time_shift_s, &rec.angle_offset_deg].map(|v| FittedValue {
                key: if several {
                    format!("{} [{}]", v.key, rec.label)
                } else {
                    v.key.clone()
                },
                ..v.clone()
            })
        })
        .collect();
    for p in r.parameters.iter().chain(&nuisances) {
        let std = if !p.free {
            "held".to_string()
        } else if p.std.is_finite() {
            format!("{:.4e}", p.std)
        } else {
            "∞ (not identifiable)".to_string()
        };
        println!("| {} | {:.6e} | {:.6e} | {std} |", p.key, p.start, p.value);
    }
    println!(
        "RMS {:.4}° (start {:.4}°), max {:.4}°; n = {}, p = {}, condition {:.3e}, residual lag-1 autocorrelation {:.2}; {} model runs in {:.2} s; {}",
        r.rms_deg,
        r.start_rms_deg,
        r.max_abs_deg,
        r.n,
        r.p,
        r.condition_number,
        r.residual_autocorrelation,
        r.runs,
        r.wall_time_s,
        r.termination
    );
    if several {
        for rec in &r.recordings {
            println!(
                "  {}: RMS {:.4}° (start {:.4}°), max {:.4}°, n = {}",
                rec.label, rec.rms_deg, rec.start_rms_deg, rec.max_abs_deg, rec.n
            );
        }
    }
    if r.estimated.len() > 1 {
        println!("correlation ({}):", r.estimated.join(", "));
        for row in &r.correlation {
            println!(
                "  {}",
                row.iter()
                    .map(|c| format!("{c:+.3}"))
                    .collect::<Vec<_>>()
                    .join(" ")
            );
        }
    }
    for w in &r.warnings {
        eprintln!("warning: {w}");
    }
}
