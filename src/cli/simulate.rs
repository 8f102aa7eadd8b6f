//! `acmlab simulate`: the rapier3d multibody model for a burst; summary, CSV and JSON.

use std::path::PathBuf;
use std::time::Instant;

use acmlab::analysis::summarize;
use acmlab::model::Override;

use acmlab::io::AtomicFile;
use acmlab::model::{CellFidelity, Preset};
use acmlab::sim::numerical_damping::MeterMethod;
use acmlab::sim::{FlapAnalogue, SimOptions, Simulation};
use anyhow::Context;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use super::common::{ExcitationArgs, PresetArgs, check_range, load_preset, print_summary};

#[derive(clap::Args, Debug)]
pub struct SimulateArgs {
    #[command(flatten)]
    excitation: ExcitationArgs,
    #[command(flatten)]
    preset: PresetArgs,
    #[command(flatten)]
    numerics: NumericsArgs,
    /// Simulated time, s (default: the burst plus 6 s of free decay).
    #[arg(long, value_name = "S")]
    duration: Option<f64>,
    /// Write the time series (t_s,voltage_v,x3_m,x4_m,flap_deg, then per-cell, bends, energies).
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Write the summary and run information as JSON.
    #[arg(long, value_name = "FILE")]
    json: Option<PathBuf>,
    /// Measure the numerical damping from two free decays of the rapier model (dt and a finer
    /// step) instead of the scheme's one-step map; the only meter of the full cell. Costs about
    /// 0.7 × the 28 s run's steps (condensed) or about the run's own time (full cell), on the other core.
    #[arg(long)]
    free_decay_meter: bool,
}

/// Numerical settings shared by the simulating subcommands.
#[derive(clap::Args, Debug, Clone, Default)]
pub struct NumericsArgs {
    /// Cell model: condensed (fast) or full (the paper's two-layer cell).
    #[arg(long, value_name = "MODEL")]
    pub cells: Option<CellFidelity>,
    /// Time step, s (default condensed: 4 ms from 1 Hz up, coarser below, to 7 ms at 0.57 Hz and
    /// less; 2 ms with hysteresis or the full cell; at least 20 steps per excitation period).
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub dt: Option<f64>,
    /// Active cells per actuator (refinement of the MFC region; default 3).
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub active_cells: Option<i64>,
    /// Interval between recorded rows, s.
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub output_interval: Option<f64>,
    /// Damping compensation β: dampers set to C − β·K·dt (1 = explicit stiffness, 0 = backward Euler).
    #[arg(long, value_name = "BETA", allow_negative_numbers = true)]
    pub beta: Option<f64>,
    /// Damper centring γ: armature −γ·C·dt/2 (1 = trapezoidal damping, second order; 0 = implicit).
    #[arg(long, value_name = "GAMMA", allow_negative_numbers = true)]
    pub gamma: Option<f64>,
}

impl NumericsArgs {
    /// The flags as typed overrides.
    pub fn overrides(&self) -> Vec<Override> {
        let mut out = Vec::new();
        if let Some(c) = self.cells {
            out.push(Override::text("simulation.cells", c.name()));
        }
        if let Some(dt) = self.dt {
            out.push(Override::float("simulation.time_step_s", dt));
        }
        if let Some(n) = self.active_cells {
            out.push(Override::integer("simulation.active_cells", n));
        }
        if let Some(s) = self.output_interval {
            out.push(Override::float("simulation.output_interval_s", s));
        }
        out
    }

    /// Loads the preset with the excitation and numerics flags applied, and its options.
    pub fn load(
        &self,
        preset: &PresetArgs,
        excitation: &ExcitationArgs,
    ) -> anyhow::Result<(Preset, SimOptions)> {
        let mut overrides = excitation.overrides();
        overrides.extend(self.overrides());
        let preset = load_preset(preset, &overrides)?;
        let options = self.options(&preset)?;
        Ok((preset, options))
    }

    /// Options for the preset, with β applied.
    /// The base of many runs (a study's points, a fit's evaluations): the preset flags, the
    /// excitation flags and these numerics, with β and γ range-checked.
    pub fn study_base(
        &self,
        preset: &PresetArgs,
        excitation: &ExcitationArgs,
        duration_s: Option<f64>,
    ) -> anyhow::Result<(acmlab::study::StudyBase, Preset)> {
        if let Some(b) = self.beta {
            check_range("--beta", b, 0.0, 1.0, "")?;
        }
        if let Some(g) = self.gamma {
            check_range("--gamma", g, 0.0, 1.0, "")?;
        }
        let mut typed = excitation.overrides();
        typed.extend(self.overrides());
        acmlab::study::StudyBase::new(
            preset.preset.clone(),
            preset.set.clone(),
            typed,
            self.beta,
            self.gamma,
            duration_s,
        )
        .map_err(|e| super::InputError(anyhow::anyhow!("{}", e.lines().join("; "))).into())
    }

    pub fn options(&self, preset: &Preset) -> anyhow::Result<SimOptions> {
        let mut o = SimOptions::from_preset(preset);
        if let Some(b) = self.beta {
            check_range("--beta", b, 0.0, 1.0, "")?;
            o.damping_compensation = b;
        }
        if let Some(g) = self.gamma {
            check_range("--gamma", g, 0.0, 1.0, "")?;
            o.damping_centering = g;
        }
        Ok(o)
    }
}

/// A progress bar on stderr that shows itself only once a run has taken a second.
pub struct LateProgress {
    bar: ProgressBar,
    started: Instant,
    shown: bool,
}

impl LateProgress {
    /// A bar for `total` units of work labelled `what`.
    pub fn new(total: u64, what: &str) -> Self {
        let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::hidden());
        if let Ok(style) = ProgressStyle::with_template("{msg} [{bar:40}] {percent:>3}% eta {eta}")
        {
            bar.set_style(style.progress_chars("=> "));
        }
        bar.set_message(what.to_string());
        Self {
            bar,
            started: Instant::now(),
            shown: false,
        }
    }

    /// Sets the position; the bar appears after one second of wall time.
    pub fn set(&mut self, position: u64) {
        if !self.shown && self.started.elapsed().as_secs_f64() > 1.0 {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
            self.shown = true;
        }
        self.bar.set_position(position);
    }

    /// Removes the bar.
    pub fn finish(self) {
        self.bar.finish_and_clear();
    }
}

pub fn run(args: SimulateArgs) -> anyhow::Result<()> {
    let (preset, options) = args.numerics.load(&args.preset, &args.excitation)?;
    let excitation = acmlab::excitation::Excitation::from_params(&preset.excitation);
    let duration = args
        .duration
        .unwrap_or(excitation.end_time_s().unwrap_or(4.0) + 6.0);
    check_range("--duration", duration, 1e-3, 3600.0, "s")?;
    let csv_file = args.csv.as_deref().map(AtomicFile::create).transpose()?;
    let json_file = args.json.as_deref().map(AtomicFile::create).transpose()?;

    // The free-decay meter (asked for) runs on the other core while the run steps; the
    // condensed model's default meter is the scheme's one-step map (microseconds).
    let meter = args.free_decay_meter.then(|| {
        let (p, o) = (preset.clone(), options);
        std::thread::spawn(move || acmlab::sim::numerical_damping::measure_free_decay(&p, o))
    });
    let built = Instant::now();
    let mut sim =
        Simulation::with_options(&preset, options).context("cannot start the simulation")?;
    let build_s = built.elapsed().as_secs_f64();
    let wall = Instant::now();
    let steps = (duration / options.time_step_s).round() as u64;
    let mut progress = LateProgress::new(steps, "simulating");
    let chunk = (steps / 200).max(1);
    let mut done = 0;
    while done < steps {
        let n = chunk.min(steps - done);
        for _ in 0..n {
            sim.step()?;
        }
        done += n;
        progress.set(done);
    }
    progress.finish();
    let wall_s = wall.elapsed().as_secs_f64();
    let rtf = duration / wall_s.max(1e-9);

    let rec = sim.recorder();
    let t = rec.series("t_s").unwrap_or_default();
    let flap = rec.series("flap_deg").unwrap_or_default();
    let analogue = FlapAnalogue::for_excitation(&preset, sim.excitation())?;
    let (beta_range, gamma_range) = sim.effective_scheme();
    let range = |(lo, hi): (f64, f64)| {
        if (hi - lo).abs() < 5e-4 {
            format!("{lo:.3}")
        } else {
            format!("{lo:.3} … {hi:.3}")
        }
    };
    let summary = summarize(&t, &flap, sim.excitation(), &analogue.oscillator());
    let energies = sim.energies();
    let residual = energies.residual_j(sim.initial_mechanical_energy_j());
    println!(
        "rapier3d multibody, {} cells ({} DoF), dt = {} s, β = {} (per joint {}), γ = {} (per joint {}, limited for stability)",
        options.fidelity,
        sim.degrees_of_freedom(),
        options.time_step_s,
        options.damping_compensation,
        range(beta_range),
        options.damping_centering,
        range(gamma_range),
    );
    println!(
        "input: {} {} V at {} Hz, {} cycles; {duration} s simulated; start (0-V equilibrium) φ = {:.3}°",
        excitation.waveform,
        excitation.voltage_amplitude_v,
        excitation.frequency_hz,
        excitation.cycles,
        sim.equilibrium_flap_angle_rad().to_degrees()
    );
    println!(
        "flap mode: {:.4} Hz, ζ = {:.4} at the start (0 V, φ = {:.2}°); {:.4} Hz, ζ = {:.4} at the operating point ({:.0} V held, φ = {:.2}°)",
        analogue.start.natural_frequency_hz,
        analogue.start.damping_ratio,
        analogue.start.equilibrium_flap_deg,
        analogue.operating.natural_frequency_hz,
        analogue.operating.damping_ratio,
        analogue.operating.held_voltage_v,
        analogue.operating.equilibrium_flap_deg,
    );
    println!(
        "regime: {}",
        analogue.regime_sentence(excitation.frequency_hz)
    );
    if sim.drive().is_hysteretic() {
        let h = &preset.hysteresis;
        println!(
            "MFC hysteresis: {} (loop width {:.0} % of the stroke at {} V, low-field gain ×{}, creep {} per decade){}",
            h.model.name(),
            100.0 * h.loop_width_fraction,
            h.reference_voltage_v,
            h.low_field_gain_ratio,
            h.creep_per_decade,
            if h.compensate {
                "; command pre-shaped by the inverse model"
            } else {
                ""
            }
        );
    }
    let clip = sim.drive().largest_clip_v();
    if clip > 0.0 {
        eprintln!(
            "warning: the compensated command left the MFC's range {} … {} V and was clipped by up to {clip:.1} V",
            preset.excitation.voltage_min_v, preset.excitation.voltage_max_v
        );
    }
    print_summary(&summary, "°", 1.0, None);
    println!(
        "energy: exciter work {:.4e} J, dissipated {:.4e} J, balance residual {:.2e} J ({:.3} % of the work)",
        energies.exciter_work_j,
        energies.dissipated_j,
        residual,
        100.0 * residual / energies.exciter_work_j.abs().max(1e-30)
    );
    let meter = match meter {
        Some(thread) => Some(
            thread
                .join()
                .map_err(|_| anyhow::anyhow!("the damping meter thread panicked"))?,
        ),
        None => match options.fidelity {
            CellFidelity::Condensed => Some(acmlab::sim::numerical_damping::discrete_map(
                &preset, options,
            )),
            CellFidelity::Full => None,
        },
    };
    match &meter {
        Some(Ok(m)) => println!(
            "numerical damping of the flap mode: ζ(dt = {} s) − ζ({}) = {:+.2e} ({:+.2} % of ζ = {:.4}){}",
            m.time_step_s,
            match m.method {
                MeterMethod::DiscreteMap =>
                    "continuous, from the scheme's one-step map".to_string(),
                MeterMethod::FreeDecay => format!("dt = {} s, free decays", m.reference_step_s),
            },
            m.numerical(),
            100.0 * m.share(),
            m.zeta_reference,
            if m.share().abs() > 0.1 {
                "  WARNING: more than 10 % of ζ is numerical"
            } else {
                ""
            }
        ),
        Some(Err(e)) => println!("numerical damping of the flap mode: not measured ({e})"),
        None => println!(
            "numerical damping of the flap mode: not measured for the full cell (--free-decay-meter: two free decays, about as long as the run, on the other core)"
        ),
    }
    println!("wall time {wall_s:.3} s (+ {build_s:.3} s to build), real-time factor {rtf:.1}×");

    if let Some(file) = csv_file {
        let path = file.path().display().to_string();
        rec.table().save_csv(file)?;
        println!("wrote {} rows to {path}", rec.len());
    }
    if let Some(file) = json_file {
        let path = file.path().display().to_string();
        let doc = serde_json::json!({
            "summary_deg": summary,
            "flap_analogue": analogue,
            "cells": options.fidelity.name(),
            "degrees_of_freedom": sim.degrees_of_freedom(),
            "time_step_s": options.time_step_s,
            "damping_compensation": options.damping_compensation,
            "damping_compensation_per_joint": [beta_range.0, beta_range.1],
            "damping_centering": options.damping_centering,
            "damping_centering_per_joint": [gamma_range.0, gamma_range.1],
            "duration_s": duration,
            "equilibrium_flap_deg": sim.equilibrium_flap_angle_rad().to_degrees(),
            "exciter_work_j": energies.exciter_work_j,
            "dissipated_j": energies.dissipated_j,
            "energy_residual_j": residual,
            "wall_time_s": wall_s,
            "real_time_factor": rtf,
            "numerical_damping": meter.as_ref().and_then(|m| m.as_ref().ok()),
        });
        file.write_all_and_commit(serde_json::to_string_pretty(&doc)?.as_bytes())?;
        println!("wrote {path}");
    }
    Ok(())
}
