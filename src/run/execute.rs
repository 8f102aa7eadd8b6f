//! The stepping loop of every run.

use std::sync::atomic::Ordering;
use std::time::Instant;

use super::request::{AnalogueSource, Meter, RunRequest, steps_for};
use super::{RunError, RunOutput};
use crate::analysis::summarize;
use crate::model::CellFidelity;
use crate::sim::numerical_damping::{discrete_map, measure_free_decay};
use crate::sim::{FlapAnalogue, Simulation};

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
        snapshot_times_s,
        mut observer,
        mut progress,
        cancel,
    } = req;
    // The free-decay meter runs on the other core while the run steps.
    let free_decay = (meter == Meter::FreeDecay).then(|| {
        let p = preset.clone();
        std::thread::spawn(move || measure_free_decay(&p, options))
    });
    let built = Instant::now();
    let mut sim = Simulation::with_options(preset, options).map_err(RunError::Start)?;
    let settled_flap_rad = match &settle {
        Some(s) => {
            let phi = sim.settle_at(s.held_voltage_v).map_err(RunError::Start)?;
            if let Some(e) = &s.then {
                sim.set_excitation(e.clone());
            }
            Some(phi)
        }
        None => None,
    };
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
        if let Some(f) = observer.as_mut() {
            f(done, &sim);
        }
        if done == total {
            break;
        }
        if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
            return Err(RunError::Cancelled { at_s: sim.time_s() });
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

    let meter = match (meter, free_decay) {
        (_, Some(thread)) => Some(thread.join().unwrap_or_else(|_| {
            Err(crate::sim::SimError::Internal(
                "the damping meter thread panicked".into(),
            ))
        })),
        (Meter::Default, None) => match options.fidelity {
            CellFidelity::Condensed => Some(discrete_map(preset, options)),
            CellFidelity::Full => None,
        },
        _ => None,
    };
    let analogue = match (analogue, summary) {
        (AnalogueSource::None, false) => None,
        (AnalogueSource::Cached(cache), _) => Some(cache.get(preset, sim.excitation())?),
        (AnalogueSource::Compute | AnalogueSource::None, _) => {
            Some(FlapAnalogue::for_excitation(preset, sim.excitation())?)
        }
    };
    let (beta_per_joint, gamma_per_joint) = sim.effective_scheme();
    let energies = sim.energies();
    let summary = match (&analogue, summary) {
        (Some(a), true) => {
            let rec = sim.recorder();
            let t = rec.series("t_s").unwrap_or_default();
            let flap = rec.series("flap_deg").unwrap_or_default();
            Some(summarize(&t, &flap, sim.excitation(), &a.oscillator()))
        }
        _ => None,
    };
    Ok(RunOutput {
        options,
        duration_s,
        steps: done,
        snapshots,
        summary,
        analogue,
        meter,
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
        layout: sim.layout().clone(),
        build_s,
        wall_s,
        table: sim.into_recorder().into_table(),
    })
}
