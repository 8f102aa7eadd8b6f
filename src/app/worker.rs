//! The simulation worker thread: runs the multibody model (through the run layer) ahead of
//! playback and streams snapshots and plot rows into a shared record; a new preset cancels the
//! run and restarts it at once.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, Sender, channel};
use std::sync::{Arc, Mutex};
use std::time::Instant;

use crate::model::Preset;
use crate::run::{RunError, RunRequest, steps_for};
use crate::sim::{Simulation, Snapshot};

/// Interval between recorded snapshots, s of simulated time.
pub const SNAPSHOT_INTERVAL_S: f64 = 0.01;

/// Plot columns recorded with every snapshot.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PlotRow {
    /// Time, s.
    pub t: f64,
    /// Voltage, V.
    pub voltage_v: f64,
    /// Exciter stroke x3 of the first active cell, µm.
    pub x3_um: f64,
    /// Active-layer extension x4 of the first active cell, µm.
    pub x4_um: f64,
    /// Flap angle, °.
    pub flap_deg: f64,
    /// Kinetic, elastic, gravitational energy; dissipated; exciter work — mJ.
    pub energies_mj: [f64; 5],
    /// Voltage applied to the MFCs (the compensated command, else the signal), V.
    pub command_v: f64,
    /// Free stroke of one MFC (hysteretic when the preset has hysteresis), µm.
    pub x3_free_um: f64,
}

/// What the worker has produced for the current run.
#[derive(Debug, Default)]
pub struct Record {
    /// Incremented on every restart; a reader compares it to notice a new run.
    pub generation: u64,
    /// The preset of this run: a reader draws its snapshots only on this preset's layout.
    pub preset: Option<Box<Preset>>,
    /// Snapshots every [`SNAPSHOT_INTERVAL_S`].
    pub snapshots: Vec<Snapshot>,
    /// Plot rows, one per snapshot.
    pub rows: Vec<PlotRow>,
    /// Simulated time reached, s.
    pub simulated_s: f64,
    /// Length of the run, s.
    pub duration_s: f64,
    /// Real-time factor of the worker so far.
    pub real_time_factor: f64,
    /// Whether the run is complete.
    pub done: bool,
    /// Why the run stopped early.
    pub error: Option<String>,
    /// Initial flap angle, rad.
    pub equilibrium_flap_rad: f64,
    /// Time step, s.
    pub time_step_s: f64,
    /// The full recorder table at the end (for CSV export).
    pub table: Option<crate::io::Table>,
    /// Time from the restart request to the first snapshot, s.
    pub restart_latency_s: f64,
    /// The run's error estimate, once it is complete.
    pub error_estimate: Option<crate::run::ErrorEstimate>,
    /// The error target the step is chosen for, ° (None: the preset fixes the step).
    pub tolerance_deg: Option<f64>,
}

enum Command {
    /// A new run: the preset, its duration, s, and the flag that cancels it.
    Restart(Box<Preset>, f64, Arc<AtomicBool>),
    Stop,
}

/// Handle of the worker thread.
pub struct Worker {
    commands: Sender<Command>,
    /// Raised to stop the current run (each run has its own).
    cancel: Mutex<Arc<AtomicBool>>,
    /// The shared record.
    pub record: Arc<Mutex<Record>>,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl Worker {
    /// Starts the thread (idle until the first [`Worker::restart`]).
    pub fn spawn() -> Self {
        let (tx, rx) = channel();
        let record = Arc::new(Mutex::new(Record::default()));
        let shared = record.clone();
        let thread = std::thread::Builder::new()
            .name("acmlab-sim".into())
            .spawn(move || run(rx, shared))
            .ok();
        Self {
            commands: tx,
            cancel: Mutex::new(Arc::new(AtomicBool::new(false))),
            record,
            thread,
        }
    }

    /// Cancels the current run and starts a new one with a (validated) preset, for
    /// `duration_s` of simulated time.
    pub fn restart(&self, preset: &Preset, duration_s: f64) {
        let flag = Arc::new(AtomicBool::new(false));
        let mut current = self.cancel.lock().unwrap_or_else(|p| p.into_inner());
        current.store(true, Ordering::Relaxed);
        *current = flag.clone();
        drop(current);
        let _ = self
            .commands
            .send(Command::Restart(Box::new(preset.clone()), duration_s, flag));
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        self.cancel
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .store(true, Ordering::Relaxed);
        let _ = self.commands.send(Command::Stop);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

fn lock(record: &Arc<Mutex<Record>>) -> std::sync::MutexGuard<'_, Record> {
    record
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

fn row(sim: &Simulation) -> PlotRow {
    let s = sim.snapshot();
    let first = |v: &[Vec<f64>; 2]| {
        v[0].iter()
            .zip(&sim.derived().elements)
            .find(|(_, e)| e.active)
            .map_or(0.0, |(x, _)| *x)
    };
    let e = sim.energies();
    PlotRow {
        t: s.time_s,
        voltage_v: sim.drive().reference_v(s.time_s),
        command_v: s.voltage_v,
        x3_free_um: sim.free_stroke_m() * 1e6,
        x3_um: first(&s.stroke_m) * 1e6,
        x4_um: first(&s.extension_m) * 1e6,
        flap_deg: s.flap_angle_rad.to_degrees(),
        energies_mj: [
            e.kinetic_j,
            e.elastic_j,
            e.gravitational_j,
            e.dissipated_j,
            e.exciter_work_j,
        ]
        .map(|v| v * 1e3),
    }
}

/// Puts snapshot `i` (and its plot row) into the record, over an earlier attempt's.
fn store(r: &mut Record, i: usize, s: Snapshot, p: PlotRow) {
    if i < r.snapshots.len() {
        r.snapshots[i] = s;
        r.rows[i] = p;
    } else {
        r.snapshots.push(s);
        r.rows.push(p);
    }
}

/// Snapshots published to the record at a time.
const PUBLISH_EVERY: usize = 10;

fn run(commands: Receiver<Command>, record: Arc<Mutex<Record>>) {
    loop {
        // The newest command wins: older restarts were cancelled by it.
        let Ok(mut command) = commands.recv() else {
            return;
        };
        while !matches!(command, Command::Stop)
            && let Ok(newer) = commands.try_recv()
        {
            command = newer;
        }
        match command {
            Command::Stop => return,
            Command::Restart(preset, duration, cancel) => {
                play(&preset, duration, &cancel, &record);
            }
        }
    }
}

/// One run of the window: through the run layer, its snapshots every [`SNAPSHOT_INTERVAL_S`]
/// published as it goes, until it ends, fails or `cancel` is raised.
fn play(preset: &Preset, duration: f64, cancel: &AtomicBool, record: &Arc<Mutex<Record>>) {
    let requested = Instant::now();
    let generation = lock(record).generation + 1;
    let options = crate::sim::SimOptions::from_preset(preset);
    // (index, snapshot, row): a tolerance's later attempt overwrites the earlier one's
    // snapshots in place, so playback never loses what it shows (the two differ by about the
    // error the refinement removes).
    let mut chunk: Vec<(usize, Snapshot, PlotRow)> = Vec::new();
    let mut next = 0usize; // index of the next snapshot
    let mut first_attempt = true;
    let mut started = Instant::now();
    let publish =
        |chunk: &mut Vec<(usize, Snapshot, PlotRow)>, sim: &Simulation, started: Instant| {
            let mut r = lock(record);
            for (i, s, p) in chunk.drain(..) {
                store(&mut r, i, s, p);
            }
            r.simulated_s = r.simulated_s.max(sim.time_s());
            r.real_time_factor = sim.time_s() / started.elapsed().as_secs_f64().max(1e-9);
        };
    let mut observe = |steps: u64, sim: &Simulation| {
        if steps == 0 {
            if first_attempt {
                *lock(record) = Record {
                    generation,
                    preset: Some(Box::new(preset.clone())),
                    duration_s: duration,
                    equilibrium_flap_rad: sim.equilibrium_flap_angle_rad(),
                    time_step_s: sim.time_step_s(),
                    snapshots: vec![sim.snapshot()],
                    rows: vec![row(sim)],
                    restart_latency_s: requested.elapsed().as_secs_f64(),
                    tolerance_deg: preset.simulation.step_tolerance_deg(),
                    ..Record::default()
                };
                first_attempt = false;
            } else {
                lock(record).time_step_s = sim.time_step_s();
            }
            started = Instant::now();
            next = 1;
            return;
        }
        if steps == steps_for(next as f64 * SNAPSHOT_INTERVAL_S, sim.time_step_s()) {
            chunk.push((next, sim.snapshot(), row(sim)));
            next += 1;
            if chunk.len() == PUBLISH_EVERY {
                publish(&mut chunk, sim, started);
            }
        }
    };
    let last = (duration / SNAPSHOT_INTERVAL_S + 1e-9).floor() * SNAPSHOT_INTERVAL_S;
    // The step is chosen for the preset's error target: a changed value re-picks it.
    let result = RunRequest::new(preset, options, last)
        .preset_tolerance()
        .observe(&mut observe)
        .cancel(cancel)
        .run();
    let mut r = lock(record);
    match result {
        Err(RunError::Cancelled { .. }) => {}
        Err(RunError::Start(e)) => {
            *r = Record {
                generation,
                preset: Some(Box::new(preset.clone())),
                error: Some(e.to_string()),
                done: true,
                ..Record::default()
            };
        }
        Err(e) => {
            for (i, s, p) in chunk.drain(..) {
                store(&mut r, i, s, p);
            }
            r.done = true;
            r.error = Some(e.to_string());
        }
        Ok(out) => {
            for (i, s, p) in chunk.drain(..) {
                r.simulated_s = r.simulated_s.max(s.time_s);
                store(&mut r, i, s, p);
            }
            // A finer attempt may end with fewer snapshots than a coarser one took.
            r.snapshots.truncate(next);
            r.rows.truncate(next);
            r.real_time_factor = out.real_time_factor();
            r.error_estimate = out.error_estimate;
            r.done = true;
            r.table = Some(out.table);
        }
    }
}
