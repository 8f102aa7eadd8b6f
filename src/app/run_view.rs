//! What the window shows of the worker's current run, read once per frame under its lock.

use super::state::LabState;
use super::worker::PlotRow;
use crate::io::Table;
use crate::sim::Snapshot;

/// The current run as one frame sees it.
#[derive(Default)]
pub struct RunView {
    /// Snapshot at the playback time (`None` while the run for the current preset has not started).
    pub snapshot: Option<Snapshot>,
    /// Plot rows so far.
    pub rows: Vec<PlotRow>,
    /// Simulated time reached, s.
    pub available_s: f64,
    /// Length of the run, s.
    pub duration_s: f64,
    /// Real-time factor of the worker.
    pub real_time_factor: f64,
    /// Whether the run is complete.
    pub done: bool,
    /// Why the run stopped early.
    pub error: Option<String>,
    /// Initial flap angle, °.
    pub equilibrium_deg: f64,
    /// Time step, s.
    pub time_step_s: f64,
    /// Restart latency, s.
    pub latency_s: f64,
    /// The run's error estimate once it is complete.
    pub error_estimate: Option<crate::run::ErrorEstimate>,
    /// The error target the step was chosen for, ° (None: the preset fixes the step).
    pub tolerance_deg: Option<f64>,
    /// The recorded table once the run is complete.
    pub table: Option<Table>,
    /// The preset this run is of (a panel may change the lab's preset later in the frame).
    pub preset: Option<crate::model::Preset>,
}

impl RunView {
    /// Whether this is the complete run of `preset`: false once a panel has changed the
    /// preset after the frame read the run (its rows then belong to the previous one).
    pub fn complete_for(&self, preset: &crate::model::Preset) -> bool {
        self.done && self.preset.as_ref() == Some(preset)
    }
}

impl RunView {
    /// Reads the worker's record. A record of another preset (the worker has not yet picked up
    /// the latest change) is shown as "starting": its snapshots belong to another layout.
    pub fn read(state: &LabState) -> Self {
        let Some(w) = &state.worker else {
            return Self {
                done: true,
                ..Self::default()
            };
        };
        let r = w.record.lock().unwrap_or_else(|p| p.into_inner());
        if r.preset.as_deref() != Some(&state.preset) {
            return Self::default();
        }
        let snapshot = nearest_snapshot(&r.snapshots, state.playback.time_s).cloned();
        Self {
            snapshot,
            rows: r.rows.clone(),
            available_s: r.simulated_s,
            duration_s: r.duration_s,
            real_time_factor: r.real_time_factor,
            done: r.done,
            error: r.error.clone(),
            equilibrium_deg: r.equilibrium_flap_rad.to_degrees(),
            time_step_s: r.time_step_s,
            latency_s: r.restart_latency_s,
            error_estimate: r.error_estimate,
            tolerance_deg: r.tolerance_deg,
            table: r.table.clone(),
            preset: Some(state.preset.clone()),
        }
    }
}

/// The snapshot nearest to `t_s` (s) of `snapshots` (in time order). By time, not by index:
/// with a time step that does not divide the snapshot interval the snapshots are not exactly
/// `SNAPSHOT_INTERVAL_S` apart.
pub fn nearest_snapshot(snapshots: &[Snapshot], t_s: f64) -> Option<&Snapshot> {
    let after = snapshots.partition_point(|s| s.time_s < t_s);
    let i = match (after.checked_sub(1), snapshots.get(after)) {
        (Some(before), Some(next)) if t_s - snapshots[before].time_s < next.time_s - t_s => before,
        (Some(before), None) => before,
        _ => after,
    };
    snapshots.get(i)
}
