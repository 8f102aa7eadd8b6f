//! The stepping loop of every run.

use std::sync::atomic::Ordering;
use std::time::Instant;

use super::error_estimate::{
    ErrorEstimate, ToleranceOutcome, companion_options, companion_ratio, error_factor, estimate,
    factor_at_rate,
};
use super::extrapolate;
use super::halving_rate::{order_run, plain_rate};
use super::request::{AnalogueSource, Meter, RunRequest, steps_for};
use super::step_choice;
use super::{RunError, RunOutput};
use crate::analysis::summarize;
use crate::model::CellFidelity;
use crate::sim::numerical_damping::{NumericalDamping, discrete_map, measure_free_decay};
use crate::sim::{FlapAnalogue, SimError, SimOptions, Simulation};

/// Progress callbacks per run.
const PROGRESS_UPDATES: u64 = 200;

impl RunRequest<'_> {
    /// Carries the run out: builds the model (and settles it), steps it, and computes what was
    /// asked.
    pub fn run(self) -> Result<RunOutput, RunError> {
        execute(self)
    }
}

fn execute(req: RunRequest<'_>) -> Result<RunOutput, RunError> {
    let RunRequest {
        preset,
        options,
        duration_s,
        settle,
        summary,
        analogue,
        meter,
        error_estimate,
        extrapolate: extrapolate_asked,
        tolerance_deg,
        snapshot_times_s,
        mut observer,
        mut progress,
        cancel,
    } = req;
    // The run's own thread counts in the budget it runs under.
    let (cores, _running) = super::cores::for_run();
    // Designed once at exact times; each attempt puts it on its own grid.
    let shaper = super::shaping::shaped_command(preset)?;
    // The loop, resolved once; its sample instants on every attempt's grid.
    let control = super::closed_loop::loop_plan(preset)?;
    if let Some(c) = &control
        && c.sensor.delay_s >= duration_s
    {
        return Err(super::closed_loop::ClosedLoopError::DelayBeyondRun {
            delay_s: c.sensor.delay_s,
            duration_s,
        }
        .into());
    }
    let fit_step = |h: f64| {
        control
            .as_ref()
            .map_or(h, |c| super::closed_loop::fit_step(c, h))
    };
    let plan = |options: SimOptions| StepPlan {
        preset,
        options,
        duration_s,
        settle: &settle,
        snapshot_times_s: snapshot_times_s.clone(),
        cancel,
        companion: false,
        cores: &cores,
        shaper: shaper.as_ref(),
        command_step_s: options.time_step_s,
        control: control.as_ref(),
    };
    let asked = Analyses {
        summary,
        analogue,
        meter,
    };
    let Some(tolerance) = tolerance_deg else {
        // The free-decay meter runs on the other core while the run steps, if one is free
        // (else after the run, in `analyse`).
        let free_decay = (meter == Meter::FreeDecay)
            .then(|| cores.try_extra())
            .flatten()
            .map(|claim| {
                let p = preset.clone();
                std::thread::spawn(move || {
                    let _claim = claim;
                    measure_free_decay(&p, options)
                })
            });
        // A fixed step is the plain scheme at that step (with its own estimate if asked),
        // unless the caller asks for the extrapolation.
        let estimate = match (error_estimate, extrapolate_asked) {
            (false, _) => None,
            (true, false) => Some(Estimate::Plain),
            (true, true) => Some(Estimate::ExtrapolatedWhereSound),
        };
        let mut out = estimated_run(plan(options), estimate, &mut observer, &mut progress)?;
        analyse(preset, &mut out, &asked, free_decay)?;
        add_linear_loop(preset, control.as_ref(), &mut out);
        return Ok(out);
    };
    // Each attempt is a whole run with its estimate; the next step follows from the estimate
    // with the scheme's effective order, on the output grid. The analyses asked for are made
    // once, of the last attempt.
    let mut tried = Vec::new();
    let mut attempt = step_choice::Attempt {
        step_s: fit_step(step_choice::first_step(preset, &options, tolerance)),
        extrapolated: true,
    };
    let mut wall_s = 0.0;
    loop {
        let step = attempt.step_s;
        let mut out = estimated_run(
            plan(SimOptions {
                time_step_s: step,
                ..options
            }),
            Some(if attempt.extrapolated {
                Estimate::ExtrapolatedWhereSound
            } else {
                Estimate::Plain
            }),
            &mut observer,
            &mut progress,
        )?;
        tried.push(step);
        wall_s += out.wall_s + out.build_s;
        let next = out
            .error_estimate
            .and_then(|e| step_choice::next_attempt(preset, &options, step, &e, tolerance))
            .map(|a| step_choice::Attempt {
                step_s: fit_step(a.step_s),
                ..a
            });
        match next {
            Some(a) if tried.len() < step_choice::MAX_ATTEMPTS && a != attempt => attempt = a,
            _ => {
                let met = out
                    .error_estimate
                    .is_some_and(|e| step_choice::meets(&e, tolerance));
                // What the choice cost counts in the run's wall time.
                out.wall_s = wall_s - out.build_s;
                out.tolerance = Some(ToleranceOutcome {
                    tolerance_deg: tolerance,
                    met,
                    steps_tried_s: tried,
                });
                analyse(preset, &mut out, &asked, None)?;
                add_linear_loop(preset, control.as_ref(), &mut out);
                return Ok(out);
            }
        }
    }
}

/// Which error estimate a run gets.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Estimate {
    /// The plain run's, from a companion at another step.
    Plain,
    /// The run extrapolated with its companions where [`extrapolate::applies`], else plain.
    ExtrapolatedWhereSound,
}

/// The run, with its error estimate's companion on another thread while it steps if the run's
/// core budget has one free, else after it on this thread (`None`: no estimate).
fn estimated_run(
    plan: StepPlan<'_>,
    estimate_kind: Option<Estimate>,
    observer: &mut Option<super::request::Observer<'_>>,
    progress: &mut Option<super::request::Progress<'_>>,
) -> Result<RunOutput, RunError> {
    let options = plan.options;
    if estimate_kind == Some(Estimate::ExtrapolatedWhereSound)
        && extrapolate::applies(plan.preset, &options)
    {
        return extrapolated_run(plan, observer, progress);
    }
    let error_estimate = estimate_kind.is_some();
    let preset = plan.preset;
    let ratio = companion_ratio(preset, &options);
    let companion_plan = plan.at(companion_options(&options, ratio));
    let half_plan = plan.at(companion_options(&options, 1));
    let (window_step_s, window_s) = order_run(options.time_step_s, plan.duration_s);
    let window_plan = StepPlan {
        duration_s: window_s,
        ..plan.at(SimOptions {
            time_step_s: window_step_s,
            ..options
        })
    };
    let cores = plan.cores;
    let companions = error_estimate.then_some(move || {
        let (companion, ratio) = companion_run(companion_plan, half_plan, ratio)?;
        // The order from a run at h/2 over the start, where the companion is at 2·h.
        let window = if ratio == 2 {
            flap_run(window_plan).ok().map(|(flap, _)| flap)
        } else {
            None
        };
        Ok::<_, RunError>((companion, ratio, window))
    });
    std::thread::scope(|scope| {
        let companions = companions.map(|work| beside_or_after(scope, cores, work));
        let mut flap_deg = Vec::new();
        let mut out = step_through(
            plan,
            &mut |n, sim| {
                if error_estimate {
                    flap_deg.push(sim.flap_angle_rad().to_degrees());
                }
                if let Some(f) = observer.as_mut() {
                    f(n, sim);
                }
            },
            progress,
        )?;
        if let Some(companions) = companions {
            let (companion_deg, ratio, window_deg) = companions.finish()?;
            let rate = window_deg.and_then(|w| plain_rate(&flap_deg, &companion_deg, &w));
            out.error_estimate = estimate(
                &flap_deg,
                &companion_deg,
                ratio,
                companion_options(&options, ratio).time_step_s,
                rate.map_or(error_factor(preset, ratio), factor_at_rate),
            )
            .map(|e| ErrorEstimate {
                rate_per_halving: rate,
                ..e
            });
        }
        Ok(out)
    })
}

/// An estimate's companion runs: on a thread of their own while the run steps if the budget
/// has a core for it, else on the run's thread after it.
enum Companions<'scope, T> {
    Beside(std::thread::ScopedJoinHandle<'scope, Result<T, RunError>>),
    After(Box<dyn FnOnce() -> Result<T, RunError> + Send + 'scope>),
}

impl<T> Companions<'_, T> {
    /// Their result (stepping them now if they were left for after the run).
    fn finish(self) -> Result<T, RunError> {
        match self {
            Companions::Beside(handle) => handle.join().unwrap_or_else(|_| {
                Err(RunError::Sim(crate::sim::SimError::Internal(
                    "the companion run panicked".into(),
                )))
            }),
            Companions::After(work) => work(),
        }
    }
}

/// Starts `work` on a thread of `scope` if `cores` grants one, else keeps it for after the run.
fn beside_or_after<'scope, T: Send + 'scope>(
    scope: &'scope std::thread::Scope<'scope, '_>,
    cores: &std::sync::Arc<super::cores::CoreBudget>,
    work: impl FnOnce() -> Result<T, RunError> + Send + 'scope,
) -> Companions<'scope, T> {
    match cores.try_extra() {
        Some(claim) => Companions::Beside(scope.spawn(move || {
            let _claim = claim;
            work()
        })),
        None => Companions::After(Box::new(work)),
    }
}

/// The run at h extrapolated with its companion at 2·h (its whole table), the third run at
/// 4·h and the fourth at h/2 over the run's first [`super::halving_rate::ORDER_WINDOW_SHARE`] (the
/// flap angle only), stepped one after the other on another thread while the run steps (after
/// it on this thread where the core budget has none free); the
/// table the extrapolation, the estimate that of [`extrapolate::estimate`].
fn extrapolated_run(
    plan: StepPlan<'_>,
    observer: &mut Option<super::request::Observer<'_>>,
    progress: &mut Option<super::request::Progress<'_>>,
) -> Result<RunOutput, RunError> {
    let h = plan.options.time_step_s;
    let coarser = |factor: f64| {
        plan.at(SimOptions {
            time_step_s: factor * h,
            ..plan.options
        })
    };
    let (twice_plan, four_plan) = (coarser(2.0), coarser(4.0));
    let (half_step_s, half_duration_s) = order_run(h, plan.duration_s);
    let half_plan = StepPlan {
        duration_s: half_duration_s,
        ..coarser(half_step_s / h)
    };
    let cores = plan.cores;
    let companions = move || {
        let (twice, table) = flap_run(twice_plan)?;
        let (four, _) = flap_run(four_plan)?;
        let (half, _) = flap_run(half_plan)?;
        Ok::<_, RunError>((table, twice, four, half))
    };
    std::thread::scope(|scope| {
        let companions = beside_or_after(scope, cores, companions);
        let mut flap_deg = Vec::new();
        let mut out = step_through(
            plan,
            &mut |n, sim| {
                flap_deg.push(sim.flap_angle_rad().to_degrees());
                if let Some(f) = observer.as_mut() {
                    f(n, sim);
                }
            },
            progress,
        )?;
        let (table, twice, four, half) = companions.finish()?;
        if let Some(extrapolated) = extrapolate::extrapolate_table(&out.table, &table) {
            out.table = extrapolated;
            out.error_estimate = extrapolate::estimate(&flap_deg, &twice, &four, &half, h);
        }
        Ok(out)
    })
}

/// What [`step_through`] runs: the request without its callbacks and analyses.
struct StepPlan<'a> {
    preset: &'a crate::model::Preset,
    options: crate::sim::SimOptions,
    duration_s: f64,
    settle: &'a Option<super::Settle>,
    snapshot_times_s: Vec<f64>,
    cancel: Option<&'a std::sync::atomic::AtomicBool>,
    /// An estimate's companion, whose step may reach
    /// [`crate::sim::options::MAX_COMPANION_STEP_S`].
    companion: bool,
    /// The budget the run's companions ask for a thread of their own.
    cores: &'a std::sync::Arc<super::cores::CoreBudget>,
    /// The command's shaper, at exact times (None: unshaped).
    shaper: Option<&'a super::ShapedCommand>,
    /// The step of the run whose grid the shaper's impulses go on, s (the run's own; its
    /// companions keep it).
    command_step_s: f64,
    /// The loop closed around the run (None: open loop).
    control: Option<&'a super::closed_loop::LoopPlan>,
}

impl<'a> StepPlan<'a> {
    /// The same run (settle phase, duration, cancel flag) at `options`, without snapshots: a
    /// companion of an error estimate.
    fn at(&self, options: SimOptions) -> StepPlan<'a> {
        StepPlan {
            preset: self.preset,
            options,
            duration_s: self.duration_s,
            settle: self.settle,
            snapshot_times_s: Vec::new(),
            cancel: self.cancel,
            companion: true,
            cores: self.cores,
            shaper: self.shaper,
            command_step_s: self.command_step_s,
            control: self.control,
        }
    }
}

/// Steps `plan`, recording its flap angle at every step, °; with the recorded table.
fn flap_run(plan: StepPlan<'_>) -> Result<(Vec<f64>, crate::io::Table), RunError> {
    let mut flap = Vec::new();
    let out = step_through(
        plan,
        &mut |_, sim| flap.push(sim.flap_angle_rad().to_degrees()),
        &mut None,
    )?;
    Ok((flap, out.table))
}

/// The analyses a request asks of its (last) run.
struct Analyses<'a> {
    summary: bool,
    analogue: AnalogueSource<'a>,
    meter: Meter,
}

/// Makes the analyses `asked` of the finished run `out` of `preset`: the meter (joining the
/// free-decay meter's thread if one was started, else measuring at the run's step), the flap
/// analogue and the response summary.
fn analyse(
    preset: &crate::model::Preset,
    out: &mut RunOutput,
    asked: &Analyses<'_>,
    free_decay: Option<std::thread::JoinHandle<Result<NumericalDamping, SimError>>>,
) -> Result<(), RunError> {
    let options = out.options;
    out.meter = match (asked.meter, free_decay) {
        (_, Some(thread)) => Some(thread.join().unwrap_or_else(|_| {
            Err(SimError::Internal(
                "the damping meter thread panicked".into(),
            ))
        })),
        (Meter::FreeDecay, None) => Some(measure_free_decay(preset, options)),
        (Meter::Default, None) => match options.fidelity {
            CellFidelity::Condensed => Some(discrete_map(preset, options)),
            CellFidelity::Full => None,
        },
        (Meter::None, None) => None,
    };
    out.analogue = match (asked.analogue, asked.summary) {
        (AnalogueSource::None, false) => None,
        (AnalogueSource::Cached(cache), _) => Some(cache.get(preset, &out.excitation)?),
        (AnalogueSource::Compute | AnalogueSource::None, _) => {
            Some(FlapAnalogue::for_excitation(preset, &out.excitation)?)
        }
    };
    out.summary = match (&out.analogue, asked.summary) {
        (Some(a), true) => {
            let (t, flap) = out.flap_curve();
            Some(summarize(&t, &flap, &out.excitation, &a.oscillator()))
        }
        _ => None,
    };
    Ok(())
}

fn step_through(
    plan: StepPlan<'_>,
    observe: &mut dyn FnMut(u64, &Simulation),
    progress: &mut Option<super::request::Progress<'_>>,
) -> Result<RunOutput, RunError> {
    let StepPlan {
        preset,
        options,
        duration_s,
        settle,
        snapshot_times_s,
        cancel,
        companion,
        cores: _,
        shaper,
        command_step_s,
        control,
    } = plan;
    let built = Instant::now();
    let mut sim = if companion {
        Simulation::companion_with_options(preset, options)
    } else {
        Simulation::with_options(preset, options)
    }
    .map_err(RunError::Start)?;
    let settled_flap_rad = match settle {
        Some(s) => {
            let phi = sim.settle_at(s.held_voltage_v).map_err(RunError::Start)?;
            if let Some(e) = &s.then {
                sim.set_excitation(e.clone());
            }
            Some(phi)
        }
        None => None,
    };
    let shaped = shaper.map(|command| {
        let (applied, splits) = command.on_grid(command_step_s);
        sim.set_command_shaper(Some(applied.clone()));
        (command, applied, splits)
    });
    let mut control_loop = control.map(|c| super::closed_loop::LoopState::start(c, &mut sim));
    let build_s = built.elapsed().as_secs_f64();

    let wall = Instant::now();
    let dt = options.time_step_s;
    let total = steps_for(duration_s, dt);
    let snapshot_steps: Vec<u64> = snapshot_times_s.iter().map(|&t| steps_for(t, dt)).collect();
    let mut snapshots = Vec::with_capacity(snapshot_steps.len());
    let mut next_snapshot = 0;
    let chunk = (total / PROGRESS_UPDATES).max(1);
    let mut done = 0u64;
    loop {
        while snapshot_steps
            .get(next_snapshot)
            .is_some_and(|&at| at <= done)
        {
            snapshots.push(sim.snapshot());
            next_snapshot += 1;
        }
        observe(done, &sim);
        if done == total {
            break;
        }
        if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
            return Err(RunError::Cancelled { at_s: sim.time_s() });
        }
        if let Some(c) = control_loop.as_mut() {
            c.before_step(&mut sim);
        }
        sim.step()?;
        done += 1;
        if let Some(p) = progress.as_mut()
            && (done.is_multiple_of(chunk) || done == total)
        {
            p(done, total);
        }
    }
    let wall_s = wall.elapsed().as_secs_f64();

    let (beta_per_joint, gamma_per_joint) = sim.effective_scheme();
    let energies = sim.energies();
    Ok(RunOutput {
        error_estimate: None,
        tolerance: None,
        options,
        duration_s,
        steps: done,
        snapshots,
        summary: None,
        analogue: None,
        meter: None,
        energies,
        initial_mechanical_j: sim.initial_mechanical_energy_j(),
        equilibrium_flap_rad: sim.equilibrium_flap_angle_rad(),
        settled_flap_rad,
        degrees_of_freedom: sim.degrees_of_freedom(),
        beta_per_joint,
        gamma_per_joint,
        excitation: sim.excitation().clone(),
        hysteretic: sim.drive().is_hysteretic(),
        largest_clip_v: sim.drive().largest_clip_v(),
        shaping: shaped.map(|(command, applied, splits)| super::ShapingReport {
            command: command.clone(),
            grid_s: super::shaping::GRID_STEPS * command_step_s,
            splits,
            applied,
            clipped_steps: sim.drive().clipped_steps(),
        }),
        layout: sim.layout().clone(),
        build_s,
        wall_s,
        control: None,
        table: sim.into_recorder().into_table(),
    })
    .map(|mut out| {
        if let (Some(plan), Some(l)) = (control, control_loop) {
            let (t, flap) = out.flap_curve();
            out.control = Some(super::closed_loop::control_report(
                preset,
                plan,
                l.setpoint(),
                (&t, &flap),
                l.saturated_samples(),
            ));
        }
        out
    })
}

/// The linearised loop of a closed-loop run's report (once per run, not per companion).
fn add_linear_loop(
    preset: &crate::model::Preset,
    plan: Option<&super::closed_loop::LoopPlan>,
    out: &mut RunOutput,
) {
    if let (Some(plan), Some(report)) = (plan, out.control.as_mut())
        && report.mode == crate::model::ControlMode::Feedback
    {
        let setpoint = crate::control::setpoint::Setpoint {
            rest_deg: report.rest_deg,
            ..plan.setpoint.clone()
        };
        report.linear = super::closed_loop::report::linear_loop(preset, plan, &setpoint);
    }
}

/// The companion of an error estimate: `plan` (the run at the step of `ratio`), its flap
/// angle at every step, °; if twice the step diverges, `finer` (half the step) instead, with its
/// ratio.
fn companion_run(
    plan: StepPlan<'_>,
    finer: StepPlan<'_>,
    ratio: u32,
) -> Result<(Vec<f64>, u32), RunError> {
    match flap_run(plan) {
        Ok((flap, _)) => Ok((flap, ratio)),
        Err(RunError::Sim(_)) if ratio == 2 => flap_run(finer).map(|(f, _)| (f, 1)),
        Err(e) => Err(e),
    }
}
