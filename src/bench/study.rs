//! The study's speed targets (`acmlab bench --study`), measured in one run on this machine —
//! the 6 × 3 grid as one `acmlab study` against the obvious way (one `acmlab simulate` per
//! point, two at a time) and against the floor of any study that reproduces `simulate` (the
//! same points' stepping alone on two threads), the parallel efficiency of `--jobs 2` over
//! `--jobs 1` on 60 runs (and the default `--jobs` against the better of the two), the study's
//! per-run overhead over the stepping alone, and the two other batch targets of the speed work:
//! a 40-point `acmlab sweep` and the full cell on the 30-s experiment, each at its tolerance.

use std::process::{Command, Stdio};
use std::time::Instant;

use std::path::Path;

use super::BenchError;
use crate::model::{self, Override};
use crate::run::{RunRequest, default_duration_s};
use crate::sim::SimOptions;

/// Runs `exe args…` quietly; its wall time, s.
fn timed(exe: &Path, args: &[String]) -> Result<f64, BenchError> {
    let t = Instant::now();
    let status = Command::new(exe)
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()?;
    if !status.success() {
        return Err(BenchError::Command(format!(
            "acmlab {} failed ({status})",
            args.join(" ")
        )));
    }
    Ok(t.elapsed().as_secs_f64())
}

fn frequencies(n: usize) -> Vec<f64> {
    crate::sweep::log_frequencies(0.3, 3.0, n)
}

const MASSES_KG: [f64; 3] = [0.04, 0.048, 0.056];
/// Repetitions of each measure (the fastest is kept).
const REPEATS: usize = 3;

/// One `acmlab simulate` per point, `parallel` at a time; wall time, s.
fn obvious_way(exe: &Path, points: &[(f64, f64)], parallel: usize) -> Result<f64, BenchError> {
    let t = Instant::now();
    let mut running: Vec<std::process::Child> = Vec::new();
    for (f, m) in points {
        if running.len() == parallel {
            let mut first = running.remove(0);
            first.wait()?;
        }
        running.push(
            Command::new(exe)
                .args(["simulate", "--voltage", "750", "--cycles", "5"])
                .arg(format!("--frequency={f}"))
                .arg(format!("--set=flap.counterweight_mass_kg={m}"))
                .stdout(Stdio::null())
                .stderr(Stdio::null())
                .spawn()?,
        );
    }
    for mut c in running {
        c.wait()?;
    }
    Ok(t.elapsed().as_secs_f64())
}

/// `acmlab study` of `nf` frequencies × three counterweights with `--jobs jobs` (0: the default).
fn study_args(nf: usize, jobs: usize, out: &std::path::Path) -> Vec<String> {
    let mut args: Vec<String> = vec![
        "study".into(),
        format!("--vary=excitation.frequency_hz=0.3:3:log:{nf}"),
        "--vary=flap.counterweight_mass_kg=0.04,0.048,0.056".into(),
        "--voltage=750".into(),
        "--cycles=5".into(),
    ];
    if jobs > 0 {
        args.push(format!("--jobs={jobs}"));
    }
    args.push(format!("--out={}", out.display()));
    args
}

/// `acmlab sweep` at its defaults (40 points, 0.1–20 Hz, 10 cycles + 4 s each, every point at
/// its tolerance with its estimate in the table).
fn sweep_args(out: &std::path::Path) -> Vec<String> {
    vec!["sweep".into(), format!("--csv={}", out.display())]
}

/// Simulated time of the full-cell measure, s: the 30-s experiment (0.5 Hz × 10, 750 V).
const FULL_CELL_DURATION_S: f64 = 30.0;

/// `acmlab simulate --cells full` on the 30-s experiment, at its tolerance.
fn full_cell_args() -> Vec<String> {
    [
        "simulate",
        "--cells=full",
        "--frequency=0.5",
        "--cycles=10",
        "--voltage=750",
        "--duration=30",
    ]
    .map(String::from)
    .to_vec()
}

/// Builds and steps one point as a study's point is stepped — the step chosen for the
/// preset's tolerance, with its error estimate's companion — but with no analysis or output.
fn step_point(f: f64, m: f64) -> Result<(), BenchError> {
    let p = model::load_with(
        None,
        &[],
        &[
            Override::float("excitation.voltage_amplitude_v", 750.0),
            Override::integer("excitation.cycles", 5),
            Override::float("excitation.frequency_hz", f),
            Override::float("flap.counterweight_mass_kg", m),
        ],
    )
    .map_err(|e| BenchError::Preset(e.lines().join("; ")))?;
    RunRequest::new(&p, SimOptions::from_preset(&p), default_duration_s(&p))
        .preset_tolerance()
        .run()?;
    Ok(())
}

/// The stepping alone of every point (each point's preset load, ≈ 0.04 ms, included) on
/// `threads` threads taking the points in order, as the study's pool does: wall time, s.
fn stepping_alone(points: &[(f64, f64)], threads: usize) -> Result<f64, BenchError> {
    let next = std::sync::atomic::AtomicUsize::new(0);
    let t = Instant::now();
    let budget = crate::run::cores::CoreBudget::new(threads);
    std::thread::scope(|scope| {
        let workers: Vec<_> = (0..threads)
            .map(|_| {
                scope.spawn(|| -> Result<(), BenchError> {
                    crate::run::cores::within(&budget, || {
                        while let Some(&(f, m)) =
                            points.get(next.fetch_add(1, std::sync::atomic::Ordering::SeqCst))
                        {
                            step_point(f, m)?;
                        }
                        Ok(())
                    })
                })
            })
            .collect();
        workers.into_iter().try_for_each(|w| {
            w.join()
                .map_err(|_| BenchError::Command("a stepping thread panicked".into()))?
        })
    })?;
    Ok(t.elapsed().as_secs_f64())
}

/// What the study benchmark measured, s (the fastest of `REPEATS` of each).
#[derive(Clone, Debug, PartialEq)]
pub struct StudyBench {
    /// Threads available.
    pub threads: usize,
    /// The 6 × 3 grid as one `acmlab study --jobs 2`, whole process.
    pub study_s: f64,
    /// The same 18 points as one `acmlab simulate` each, two at a time.
    pub obvious_s: f64,
    /// The 18 points' stepping alone on two threads.
    pub grid_stepping_s: f64,
    /// 60 runs as a study with `--jobs 1`.
    pub sixty_jobs1_s: f64,
    /// 60 runs with `--jobs 2`.
    pub sixty_jobs2_s: f64,
    /// The 60 runs' stepping alone on one thread.
    pub sixty_stepping_s: f64,
    /// 60 runs with the default `--jobs`.
    pub sixty_default_jobs_s: f64,
    /// A default 40-point `acmlab sweep`, whole process.
    pub sweep_s: f64,
    /// The full cell on the 30-s experiment at its tolerance, whole process.
    pub full_cell_s: f64,
}

impl StudyBench {
    /// The line that says what was run.
    pub fn heading(&self) -> String {
        format!(
            "study benchmark: 750 V pulsating, 5 cycles, burst + 6 s per run; {} threads available",
            self.threads
        )
    }

    /// The book's table (book/src/speed.md).
    pub fn markdown(&self) -> String {
        let Self {
            study_s,
            obvious_s,
            grid_stepping_s,
            sixty_jobs1_s,
            sixty_jobs2_s,
            sixty_stepping_s,
            sixty_default_jobs_s,
            sweep_s,
            full_cell_s,
            ..
        } = self;
        [
            "| measure | value | target |".to_string(),
            "|---|---|---|".to_string(),
            format!("| 6 × 3 grid: `acmlab study --jobs 2`, whole process | {study_s:.2} s | |"),
            format!(
                "| the same 18 points as one `acmlab simulate` each, two at a time | {obvious_s:.2} s | |"
            ),
            format!("| ratio study / obvious way | {:.2} | |", study_s / obvious_s),
            // A study whose rows are `simulate`'s takes `simulate`'s steps: this is the study
            // with no overhead at all, and its ratio the floor of the one above.
            format!(
                "| the 18 points' stepping alone (build + steps, two threads, no analysis, no output) | {grid_stepping_s:.2} s | |"
            ),
            format!(
                "| its ratio to the obvious way: the floor of any study whose rows are `simulate`'s | {:.2} | |",
                grid_stepping_s / obvious_s
            ),
            format!("| 60 runs, `--jobs 1` | {sixty_jobs1_s:.2} s | |"),
            format!("| 60 runs, `--jobs 2` | {sixty_jobs2_s:.2} s | |"),
            format!(
                "| parallel speed-up | {:.2}× | ≥ 1.6× |",
                sixty_jobs1_s / sixty_jobs2_s
            ),
            format!(
                "| 60 runs, the default `--jobs` ({} threads) | {sixty_default_jobs_s:.2} s: {:.2} × the better of the two | ≤ 1 (noise: ±10 %) |",
                self.threads,
                sixty_default_jobs_s / sixty_jobs1_s.min(*sixty_jobs2_s)
            ),
            format!(
                "| the 60 runs' stepping alone (build + steps, one thread) | {sixty_stepping_s:.2} s | |"
            ),
            format!(
                "| study overhead over the stepping (`--jobs 1`, whole process) | {:+.1} % | ≤ 10 % |",
                100.0 * (sixty_jobs1_s / sixty_stepping_s - 1.0)
            ),
            format!(
                "| `acmlab sweep` (40 points 0.1–20 Hz, each at its tolerance with its estimate), whole process | {sweep_s:.2} s | ≤ 2 s |"
            ),
            format!(
                "| the full cell, 30-s experiment at its tolerance, whole process | {full_cell_s:.2} s, {:.1}× real time | ≥ 20× |",
                FULL_CELL_DURATION_S / full_cell_s
            ),
        ]
        .join("\n")
    }
}

/// Runs the study benchmark with the acmlab executable `exe` (its `study` and `simulate`).
pub fn bench_study(exe: &Path) -> Result<StudyBench, BenchError> {
    let dir = tempfile::tempdir()?;
    let grid: Vec<(f64, f64)> = frequencies(6)
        .into_iter()
        .flat_map(|f| MASSES_KG.map(|m| (f, m)))
        .collect();
    let sixty: Vec<(f64, f64)> = frequencies(20)
        .into_iter()
        .flat_map(|f| MASSES_KG.map(|m| (f, m)))
        .collect();
    // Each measure three times, interleaved, the fastest kept: this machine's timings jitter
    // by ±20 % from one run to the next.
    let mut b = StudyBench {
        threads: std::thread::available_parallelism().map_or(1, |n| n.get()),
        study_s: f64::INFINITY,
        obvious_s: f64::INFINITY,
        grid_stepping_s: f64::INFINITY,
        sixty_jobs1_s: f64::INFINITY,
        sixty_jobs2_s: f64::INFINITY,
        sixty_stepping_s: f64::INFINITY,
        sixty_default_jobs_s: f64::INFINITY,
        sweep_s: f64::INFINITY,
        full_cell_s: f64::INFINITY,
    };
    for _ in 0..REPEATS {
        b.obvious_s = b.obvious_s.min(obvious_way(exe, &grid, 2)?);
        b.study_s = b
            .study_s
            .min(timed(exe, &study_args(6, 2, &dir.path().join("g.csv")))?);
        b.sixty_jobs1_s = b
            .sixty_jobs1_s
            .min(timed(exe, &study_args(20, 1, &dir.path().join("s1.csv")))?);
        b.sixty_jobs2_s = b
            .sixty_jobs2_s
            .min(timed(exe, &study_args(20, 2, &dir.path().join("s2.csv")))?);
        b.sixty_default_jobs_s = b
            .sixty_default_jobs_s
            .min(timed(exe, &study_args(20, 0, &dir.path().join("s0.csv")))?);
        b.sixty_stepping_s = b.sixty_stepping_s.min(stepping_alone(&sixty, 1)?);
        b.sweep_s = b
            .sweep_s
            .min(timed(exe, &sweep_args(&dir.path().join("sweep.csv")))?);
        b.full_cell_s = b.full_cell_s.min(timed(exe, &full_cell_args())?);
        b.grid_stepping_s = b.grid_stepping_s.min(stepping_alone(&grid, 2)?);
    }
    Ok(b)
}
