//! `acmlab bench --study`: the study's speed targets, measured in one run on this machine —
//! the 6 × 3 grid as one `acmlab study` against the obvious way (one `acmlab simulate` per
//! point, two at a time) and against the floor of any study that reproduces `simulate` (the
//! same points' stepping alone on two threads), the parallel efficiency of `--jobs 2` over
//! `--jobs 1` on 60 runs, and the study's per-run overhead over the stepping alone.

use std::process::{Command, Stdio};
use std::time::Instant;

use acmlab::model::{self, Override};
use acmlab::sim::{SimOptions, Simulation};
use anyhow::{Context, anyhow};

fn exe() -> anyhow::Result<std::path::PathBuf> {
    std::env::current_exe().context("cannot find the acmlab executable")
}

/// Runs `acmlab args…` quietly; its wall time, s.
fn timed(args: &[String]) -> anyhow::Result<f64> {
    let t = Instant::now();
    let status = Command::new(exe()?)
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()?;
    if !status.success() {
        return Err(anyhow!("acmlab {} failed ({status})", args.join(" ")));
    }
    Ok(t.elapsed().as_secs_f64())
}

fn frequencies(n: usize) -> Vec<f64> {
    acmlab::sweep::log_frequencies(0.3, 3.0, n)
}

const MASSES_KG: [f64; 3] = [0.04, 0.048, 0.056];
/// Repetitions of each measure (the fastest is kept).
const REPEATS: usize = 3;

/// One `acmlab simulate` per point, `parallel` at a time; wall time, s.
fn obvious_way(points: &[(f64, f64)], parallel: usize) -> anyhow::Result<f64> {
    let t = Instant::now();
    let exe = exe()?;
    let mut running: Vec<std::process::Child> = Vec::new();
    for (f, m) in points {
        if running.len() == parallel {
            let mut first = running.remove(0);
            first.wait()?;
        }
        running.push(
            Command::new(&exe)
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

fn study_args(nf: usize, jobs: usize, out: &std::path::Path) -> Vec<String> {
    vec![
        "study".into(),
        format!("--vary=excitation.frequency_hz=0.3:3:log:{nf}"),
        "--vary=flap.counterweight_mass_kg=0.04,0.048,0.056".into(),
        "--voltage=750".into(),
        "--cycles=5".into(),
        format!("--jobs={jobs}"),
        format!("--out={}", out.display()),
    ]
}

/// Builds and steps one point (no analysis).
fn step_point(f: f64, m: f64) -> anyhow::Result<()> {
    let p = model::load_with(
        None,
        &[],
        &[
            Override::float("excitation.voltage_amplitude_v", 750.0),
            Override::integer("excitation.cycles", 5),
            Override::float("excitation.frequency_hz", f),
            Override::float("flap.counterweight_mass_kg", m),
        ],
    )?;
    let o = SimOptions::from_preset(&p);
    let duration = acmlab::excitation::Excitation::from_params(&p.excitation)
        .end_time_s()
        .unwrap_or(4.0)
        + 6.0;
    let mut sim = Simulation::with_options(&p, o)?;
    for _ in 0..(duration / o.time_step_s).round() as u64 {
        sim.step()?;
    }
    Ok(())
}

/// The stepping alone of every point (each point's preset load, ≈ 0.04 ms, included) on
/// `threads` threads taking the points in order, as the study's pool does: wall time, s.
fn stepping_alone(points: &[(f64, f64)], threads: usize) -> anyhow::Result<f64> {
    let next = std::sync::atomic::AtomicUsize::new(0);
    let t = Instant::now();
    std::thread::scope(|scope| {
        let workers: Vec<_> = (0..threads)
            .map(|_| {
                scope.spawn(|| -> anyhow::Result<()> {
                    while let Some(&(f, m)) =
                        points.get(next.fetch_add(1, std::sync::atomic::Ordering::SeqCst))
                    {
                        step_point(f, m)?;
                    }
                    Ok(())
                })
            })
            .collect();
        workers.into_iter().try_for_each(|w| {
            w.join()
                .map_err(|_| anyhow!("a stepping thread panicked"))?
        })
    })?;
    Ok(t.elapsed().as_secs_f64())
}

pub fn run() -> anyhow::Result<()> {
    let dir = tempfile::tempdir()?;
    let grid: Vec<(f64, f64)> = frequencies(6)
        .into_iter()
        .flat_map(|f| MASSES_KG.map(|m| (f, m)))
        .collect();
    println!(
        "study benchmark: 750 V pulsating, 5 cycles, burst + 6 s per run; {} threads available",
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    let sixty: Vec<(f64, f64)> = frequencies(20)
        .into_iter()
        .flat_map(|f| MASSES_KG.map(|m| (f, m)))
        .collect();
    // Each measure three times, interleaved, the fastest kept: this machine's timings jitter
    // by ±20 % from one run to the next.
    let (mut obvious, mut study, mut sixty_1, mut sixty_2, mut stepping, mut grid_stepping) = (
        f64::INFINITY,
        f64::INFINITY,
        f64::INFINITY,
        f64::INFINITY,
        f64::INFINITY,
        f64::INFINITY,
    );
    for _ in 0..REPEATS {
        obvious = obvious.min(obvious_way(&grid, 2)?);
        study = study.min(timed(&study_args(6, 2, &dir.path().join("g.csv")))?);
        sixty_1 = sixty_1.min(timed(&study_args(20, 1, &dir.path().join("s1.csv")))?);
        sixty_2 = sixty_2.min(timed(&study_args(20, 2, &dir.path().join("s2.csv")))?);
        stepping = stepping.min(stepping_alone(&sixty, 1)?);
        grid_stepping = grid_stepping.min(stepping_alone(&grid, 2)?);
    }
    println!("| measure | value | target |");
    println!("|---|---|---|");
    println!("| 6 × 3 grid: `acmlab study --jobs 2`, whole process | {study:.2} s | |");
    println!(
        "| the same 18 points as one `acmlab simulate` each, two at a time | {obvious:.2} s | |"
    );
    println!(
        "| ratio study / obvious way | {:.2} | ≤ 0.6 |",
        study / obvious
    );
    // A study whose rows are `simulate`'s takes `simulate`'s steps: this is the study with no
    // overhead at all, and its ratio the floor of the one above.
    println!(
        "| the 18 points' stepping alone (build + steps, two threads, no analysis, no output) | {grid_stepping:.2} s | |"
    );
    println!(
        "| its ratio to the obvious way: the floor of any study whose rows are `simulate`'s | {:.2} | |",
        grid_stepping / obvious
    );
    println!("| 60 runs, `--jobs 1` | {sixty_1:.2} s | |");
    println!("| 60 runs, `--jobs 2` | {sixty_2:.2} s | |");
    println!("| parallel speed-up | {:.2}× | ≥ 1.8× |", sixty_1 / sixty_2);
    println!("| the 60 runs' stepping alone (build + steps, one thread) | {stepping:.2} s | |");
    println!(
        "| study overhead over the stepping (`--jobs 1`, whole process) | {:+.1} % | ≤ 10 % |",
        100.0 * (sixty_1 / stepping - 1.0)
    );
    Ok(())
}
