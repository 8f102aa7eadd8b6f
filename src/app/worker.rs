//! The simulation worker thread: runs the multibody model ahead of playback and streams
//! snapshots and plot rows into a shared record; a new preset restarts it at once.

use std::sync::mpsc::{Receiver, Sender, TryRecvError, channel};
use std::sync::{Arc, Mutex};
use std::time::Instant;

use crate::model::Preset;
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
}

enum Command {
    Restart(Box<Preset>, f64),
    Stop,
}

/// Handle of the worker thread.
pub struct Worker {
    commands: Sender<Command>,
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
            record,
            thread,
        }
    }

    /// Restarts the run with a (validated) preset, for `duration_s` of simulated time.
    pub fn restart(&self, preset: &Preset, duration_s: f64) {
        let _ = self
            .commands
            .send(Command::Restart(Box::new(preset.clone()), duration_s));
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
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

fn run(commands: Receiver<Command>, record: Arc<Mutex<Record>>) {
    let mut current: Option<(Simulation, f64, Instant, Instant)> = None;
    loop {
        let command = if current.is_some() {
            match commands.try_recv() {
                Ok(c) => Some(c),
                Err(TryRecvError::Empty) => None,
                Err(TryRecvError::Disconnected) => return,
            }
        } else {
            match commands.recv() {
                Ok(c) => Some(c),
                Err(_) => return,
            }
        };
        match command {
            Some(Command::Stop) => return,
            Some(Command::Restart(preset, duration)) => {
                let requested = Instant::now();
                let generation = lock(&record).generation + 1;
                match Simulation::new(&preset) {
                    Ok(sim) => {
                        let mut r = lock(&record);
                        *r = Record {
                            generation,
                            preset: Some(preset.clone()),
                            duration_s: duration,
                            equilibrium_flap_rad: sim.equilibrium_flap_angle_rad(),
                            time_step_s: sim.time_step_s(),
                            ..Record::default()
                        };
                        r.snapshots.push(sim.snapshot());
                        r.rows.push(row(&sim));
                        r.restart_latency_s = requested.elapsed().as_secs_f64();
                        drop(r);
                        current = Some((sim, duration, Instant::now(), requested));
                    }
                    Err(e) => {
                        *lock(&record) = Record {
                            generation,
                            preset: Some(preset.clone()),
                            error: Some(e.to_string()),
                            done: true,
                            ..Record::default()
                        };
                        current = None;
                    }
                }
            }
            None => {}
        }
        let Some((sim, duration, started, _)) = current.as_mut() else {
            continue;
        };
        // Simulate a chunk of snapshots, then publish them.
        let mut chunk = Vec::new();
        let mut failure = None;
        for _ in 0..10 {
            let next = sim.time_s() + SNAPSHOT_INTERVAL_S;
            if next > *duration + 1e-9 {
                break;
            }
            if let Err(e) = sim.run_until(next) {
                failure = Some(e.to_string());
                break;
            }
            chunk.push((sim.snapshot(), row(sim)));
        }
        let finished = failure.is_some() || sim.time_s() + SNAPSHOT_INTERVAL_S > *duration + 1e-9;
        let mut r = lock(&record);
        for (s, p) in chunk {
            r.snapshots.push(s);
            r.rows.push(p);
        }
        r.simulated_s = sim.time_s();
        r.real_time_factor = sim.time_s() / started.elapsed().as_secs_f64().max(1e-9);
        if finished {
            r.done = true;
            r.error = failure;
            r.table = Some(sim.recorder().table().clone());
        }
        drop(r);
        if finished {
            current = None;
        }
    }
}
