//! `acmlab simulate`: the rapier3d multibody model for a burst; summary, CSV and JSON.

use std::path::PathBuf;
use std::time::Instant;

use acmlab::model::Override;

use acmlab::io::AtomicFile;
use acmlab::model::{CellFidelity, Preset};
use acmlab::run::{Meter, RunRequest, default_duration_s, steps_for};
use acmlab::sim::SimOptions;
use acmlab::sim::numerical_damping::MeterMethod;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use super::common::{
    ExcitationArgs, PresetArgs, check_range, load_preset, print_summary, step_text,
};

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
    /// Write --csv for a spreadsheet: `de` (`;` and decimal commas) or `en` (`,` and points),
    /// with a first line naming the run's scene; `plain` (the default) as programs read it.
    #[arg(long, value_name = "STYLE", default_value = "plain", value_parser = acmlab::io::Spreadsheet::parse)]
    spreadsheet: acmlab::io::Spreadsheet,
    /// Measure the numerical damping from two free decays of the rapier model (dt and a finer
    /// step) instead of the scheme's one-step map; the only meter of the full cell. Costs about
    /// 0.7 × the 28 s run's steps (condensed) or about the run's own time (full cell), on the other core.
    #[arg(long)]
    free_decay_meter: bool,
    /// Plot the flap angle over time (PNG); with a closed loop, its setpoint too.
    #[arg(long, value_name = "FILE")]
    plot: Option<PathBuf>,
    /// Leave out the error estimate and the tolerance (the default step, as before 0.2; no
    /// companion run).
    #[arg(long)]
    no_estimate: bool,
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
    /// The step is chosen for this RMS error of the flap angle, ° (default 0.01; the largest
    /// error then stays under 3 ×): a first run at the step expected to meet it at the least
    /// cost (on the 0.5-Hz experiment 0.03 → 7 ms, 0.01 → 4 ms, 0.003 → 2 ms), finer ones until
    /// its error estimate meets it. `--dt` fixes the step instead.
    #[arg(
        long,
        value_name = "DEG",
        conflicts_with = "dt",
        allow_negative_numbers = true
    )]
    pub tolerance: Option<f64>,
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
        if let Some(t) = self.tolerance {
            out.push(Override::float("simulation.tolerance_deg", t));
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

    /// Sets the total (a tolerance's later attempts are longer).
    pub fn set_length(&mut self, total: u64) {
        self.bar.set_length(total);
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
    let duration = args.duration.unwrap_or_else(|| default_duration_s(&preset));
    check_range("--duration", duration, 1e-3, 3600.0, "s")?;
    let csv_file = args.csv.as_deref().map(AtomicFile::create).transpose()?;
    let json_file = args.json.as_deref().map(AtomicFile::create).transpose()?;
    if let Some(p) = &args.plot {
        AtomicFile::check_writable(p)?;
    }

    let mut bar = LateProgress::new(steps_for(duration, options.time_step_s), "simulating");
    let mut progress = |done: u64, total: u64| {
        bar.set_length(total);
        bar.set(done)
    };
    let mut request = RunRequest::simulate(&preset, options, duration, !args.no_estimate);
    if args.free_decay_meter {
        request = request.meter(Meter::FreeDecay);
    }
    let run = request
        .progress(&mut progress)
        .run()
        .map_err(super::common::run_error)?;
    bar.finish();
    let summary = run
        .summary
        .as_ref()
        .ok_or_else(|| anyhow::anyhow!("the run has no summary"))?;
    let analogue = run
        .analogue
        .ok_or_else(|| anyhow::anyhow!("the run has no flap analogue"))?;
    let range = |(lo, hi): (f64, f64)| {
        if (hi - lo).abs() < 5e-4 {
            format!("{lo:.3}")
        } else {
            format!("{lo:.3} … {hi:.3}")
        }
    };
    let options = run.options;
    let energies = run.energies;
    let residual = run.energy_residual_j();
    // What the run's joints took, not what its cell model is expected to take.
    let centring = if options.damping_centering == 0.0 {
        "none asked".to_string()
    } else if run.gamma_per_joint.1 == 0.0 {
        "0 on every joint: its dampers are not centred".to_string()
    } else {
        format!(
            "per joint {}, limited for stability",
            range(run.gamma_per_joint)
        )
    };
    println!(
        "rapier3d multibody, {} cells ({} DoF), dt = {} s, β = {} (per joint {}), γ = {} ({centring})",
        options.fidelity,
        run.degrees_of_freedom,
        step_text(options.time_step_s),
        options.damping_compensation,
        range(run.beta_per_joint),
        options.damping_centering,
    );
    if preset.control.is_active() {
        println!(
            "input: the controller's output (sampled at {} Hz) drives the MFCs; {duration} s simulated; start φ = {:.3}°",
            preset.control.sample_rate_hz,
            run.equilibrium_flap_rad.to_degrees()
        );
    } else if excitation.waveform == acmlab::model::Waveform::Step {
        println!(
            "input: step {} → {} V at t = 0; {duration} s simulated; start ({}-V equilibrium) φ = {:.3}°",
            excitation.step_from_v,
            excitation.voltage_amplitude_v,
            excitation.step_from_v,
            run.equilibrium_flap_rad.to_degrees()
        );
    } else {
        println!(
            "input: {} {} V at {} Hz, {} cycles; {duration} s simulated; start (0-V equilibrium) φ = {:.3}°",
            excitation.waveform,
            excitation.voltage_amplitude_v,
            excitation.frequency_hz,
            excitation.cycles,
            run.equilibrium_flap_rad.to_degrees()
        );
    }
    if let Some(report) = &run.shaping {
        for line in super::common::shaping_lines(report) {
            println!("{line}");
        }
    }
    if let Some(report) = &run.control {
        for line in super::common::control_lines(report) {
            println!("{line}");
        }
    }
    if let Some(line) = super::common::damping_text(&preset) {
        println!("{line}");
    }
    println!(
        "flap mode: {:.4} Hz, ζ = {:.4} at the start ({:.0} V, φ = {:.2}°); {:.4} Hz, ζ = {:.4} at the operating point ({:.0} V held, φ = {:.2}°)",
        analogue.start.natural_frequency_hz,
        analogue.start.damping_ratio,
        analogue.start.held_voltage_v,
        analogue.start.equilibrium_flap_deg,
        analogue.operating.natural_frequency_hz,
        analogue.operating.damping_ratio,
        analogue.operating.held_voltage_v,
        analogue.operating.equilibrium_flap_deg,
    );
    match &run.control {
        Some(c) => println!(
            "regime: closed loop ({}), {}",
            c.mode,
            match &c.linear {
                Some(l) if l.stable => "stable as linearised at the operating point".to_string(),
                Some(l) => format!(
                    "UNSTABLE as linearised at the operating point (a pole at Re = +{:.3} 1/s)",
                    l.spectral_abscissa_per_s
                ),
                None => "no sensor in the loop".to_string(),
            }
        ),
        None => println!("regime: {}", analogue.input_sentence(&excitation)),
    }
    if run.hysteretic {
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
    let clip = run.largest_clip_v;
    if clip > 0.0 && run.hysteretic {
        eprintln!(
            "warning: the compensated command left the MFC's range {} … {} V and was clipped by up to {clip:.1} V",
            preset.excitation.voltage_min_v, preset.excitation.voltage_max_v
        );
    }
    print_summary(summary, "°", 1.0, None);
    // A ratio to a work of zero (a held step does no work after its first instant) says
    // nothing: the residual is then given against the energy dissipated.
    let reference = energies
        .exciter_work_j
        .abs()
        .max(energies.dissipated_j.abs());
    println!(
        "energy: exciter work {:.4e} J, dissipated {:.4e} J, balance residual {:.2e} J ({})",
        energies.exciter_work_j,
        energies.dissipated_j,
        residual,
        if reference > 1e-12 {
            format!(
                "{:.3} % of the {}",
                100.0 * residual / reference,
                if energies.exciter_work_j.abs() >= energies.dissipated_j.abs() {
                    "work"
                } else {
                    "energy dissipated"
                }
            )
        } else {
            "no work done, nothing dissipated".to_string()
        }
    );
    match &run.meter {
        Some(Ok(m)) => println!(
            "numerical damping of the flap mode: ζ(dt = {} s) − ζ({}) = {:+.2e} ({:+.2} % of ζ = {:.4}){}",
            step_text(m.time_step_s),
            match m.method {
                MeterMethod::DiscreteMap =>
                    "continuous, from the scheme's one-step map".to_string(),
                MeterMethod::FreeDecay =>
                    format!("dt = {} s, free decays", step_text(m.reference_step_s)),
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
    if let Some(t) = &run.tolerance {
        let tried: Vec<String> = t.steps_tried_s.iter().map(|&s| step_text(s)).collect();
        println!(
            "step chosen for {}° RMS: {} s ({}; runs at {} s)",
            t.tolerance_deg,
            step_text(options.time_step_s),
            if t.met {
                "met"
            } else {
                "NOT met within four runs"
            },
            tried.join(", ")
        );
    }
    match &run.error_estimate {
        Some(e) if e.extrapolated => println!(
            "error estimate of the flap angle: {:.4}° RMS, {:.4}° max (the result extrapolated with companion runs at dt = {} s and {} s; {})",
            e.rms_deg,
            e.max_deg,
            step_text(e.companion_step_s),
            step_text(2.0 * e.companion_step_s),
            match e.rate_per_halving {
                Some(rate) => rate_text(rate, options.time_step_s, run.duration_s),
                None => format!(
                    "the run too short to measure how fast its error falls: taken for {} × per halving of the step",
                    acmlab::run::halving_rate::LEAST_RATE
                ),
            }
        ),
        Some(e) => println!(
            "error estimate of the flap angle: {:.4}° RMS, {:.4}° max (against a companion run at dt = {} s{})",
            e.rms_deg,
            e.max_deg,
            step_text(e.companion_step_s),
            match e.rate_per_halving {
                Some(rate) => format!("; {}", rate_text(rate, options.time_step_s, run.duration_s)),
                None => String::new(),
            }
        ),
        None if args.no_estimate => {}
        None => println!("error estimate of the flap angle: none (the run is too short)"),
    }
    println!(
        "wall time {:.3} s (+ {:.3} s to build), real-time factor {:.1}×",
        run.wall_s,
        run.build_s,
        run.real_time_factor()
    );

    if let Some(file) = csv_file {
        let path = file.path().display().to_string();
        let title = super::common::scene_title(&preset, "run");
        run.table.save_csv_for(file, args.spreadsheet, &title)?;
        println!("wrote {} rows to {path}", run.table.rows.len());
    }
    if let Some(p) = &args.plot {
        acmlab::view::frame_sinks::write_png(p, &flap_chart(&preset, &run).draw(900, 520))?;
        println!("plot → {}", p.display());
    }
    if let Some(file) = json_file {
        let path = file.path().display().to_string();
        let doc = run.simulate_json();
        file.write_all_and_commit(serde_json::to_string_pretty(&doc)?.as_bytes())?;
        println!("wrote {path}");
    }
    Ok(())
}

/// "its error taken to fall 2.73 × per halving of the step, measured at dt = 0.0005 s over the
/// first 1.062 s": the rate an estimate measured at h/2 over the run's start (a run at
/// `step_s` over `duration_s`).
fn rate_text(rate: f64, step_s: f64, duration_s: f64) -> String {
    let (half_step_s, span_s) = acmlab::run::halving_rate::order_run(step_s, duration_s);
    format!(
        "its error taken to fall {rate:.2} × per halving of the step, measured at dt = {} s over the first {span_s:.3} s",
        step_text(half_step_s)
    )
}

/// The flap angle over time; with a closed loop its setpoint (about the run's rest angle).
fn flap_chart<'a>(
    preset: &Preset,
    run: &acmlab::run::RunOutput,
) -> acmlab::view::line_chart::LineChart<'a> {
    use acmlab::view::line_chart::LineChart;
    use acmlab::view::sweep_chart::Series;
    let (t, flap) = run.flap_curve();
    let mut series = vec![Series {
        name: "flap angle",
        points: t.iter().copied().zip(flap.iter().copied()).collect(),
        color: [31, 119, 180],
        markers: false,
    }];
    let mut title = format!("flap angle, {} s simulated", run.duration_s);
    if let (Some(report), Ok(Some(plan))) =
        (&run.control, acmlab::run::closed_loop::loop_plan(preset))
    {
        let setpoint = acmlab::control::setpoint::Setpoint {
            rest_deg: report.rest_deg,
            ..plan.setpoint
        };
        series.push(Series {
            name: "setpoint",
            points: t.iter().map(|&t| (t, setpoint.angle_deg(t))).collect(),
            color: [200, 80, 60],
            markers: false,
        });
        let who = match report.mode {
            acmlab::model::ControlMode::Feedforward => "feedforward alone",
            _ => "feedback (with feedforward)",
        };
        title = format!(
            "{who} tracking a {} setpoint: {:.2} % RMS error of the swing",
            report.setpoint, report.tracking.rms_error_pct
        );
    }
    let (lo, hi) = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
            (a.min(y), b.max(y))
        });
    let pad = 0.08 * (hi - lo).max(0.1);
    LineChart {
        title,
        x_label: "time, s".into(),
        y_label: "flap angle, °".into(),
        series,
        x_range: (0.0, run.duration_s),
        y_range: (lo - pad, hi + 2.0 * pad),
        horizontal: Vec::new(),
        vertical: Vec::new(),
    }
}
