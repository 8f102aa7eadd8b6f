//! What a run returns: its recorded series and the analyses that were asked for.

use super::error_estimate::{ErrorEstimate, ToleranceOutcome};
use crate::analysis::ResponseSummary;
use crate::excitation::Excitation;
use crate::io::Table;
use crate::sim::layout::Layout;
use crate::sim::numerical_damping::NumericalDamping;
use crate::sim::{Energies, FlapAnalogue, SimError, SimOptions, Snapshot};

/// One finished run: the recorded series and what its [`super::RunRequest`] asked for.
#[derive(Clone, Debug)]
pub struct RunOutput {
    /// The options it stepped with.
    pub options: SimOptions,
    /// Simulated time asked for, s.
    pub duration_s: f64,
    /// Steps taken.
    pub steps: u64,
    /// The recorded time series (`t_s`, `voltage_v`, `flap_deg`, …; SI units, angles in °).
    pub table: Table,
    /// Snapshots at the asked times, in their order (those past the end are missing).
    pub snapshots: Vec<Snapshot>,
    /// The response summary of the flap angle, °, if asked.
    pub summary: Option<ResponseSummary>,
    /// The flap's 1-DOF analogue, if asked (or needed by the summary).
    pub analogue: Option<FlapAnalogue>,
    /// The numerical-damping meter, if asked (None inside: the full cell's default, not measured).
    pub meter: Option<Result<NumericalDamping, SimError>>,
    /// The flap angle's estimated error, if asked (None if the companion run shares no instant).
    pub error_estimate: Option<ErrorEstimate>,
    /// What a tolerance chose, if one was asked.
    pub tolerance: Option<ToleranceOutcome>,
    /// Energies at the end, J.
    pub energies: Energies,
    /// Mechanical energy at t = 0, J (the balance's reference).
    pub initial_mechanical_j: f64,
    /// Flap angle of the equilibrium the run started from, rad.
    pub equilibrium_flap_rad: f64,
    /// Flap angle reached by the settle phase, rad (None without one).
    pub settled_flap_rad: Option<f64>,
    /// Degrees of freedom of the multibody model.
    pub degrees_of_freedom: usize,
    /// Range (min, max) of the damping compensation β the joints ran with.
    pub beta_per_joint: (f64, f64),
    /// Range (min, max) of the damper centring γ the joints ran with.
    pub gamma_per_joint: (f64, f64),
    /// The excitation the run was driven by (after a settle phase's switch).
    pub excitation: Excitation,
    /// Whether the MFC drive is hysteretic.
    pub hysteretic: bool,
    /// Largest clipping of the command to the MFC's range, V (0: none).
    pub largest_clip_v: f64,
    /// What the input shaper did, if the preset has one.
    pub shaping: Option<super::ShapingReport>,
    /// The closed loop's figures, if the preset closes one.
    pub control: Option<super::closed_loop::ControlReport>,
    /// The mechanism's planar layout (what frames are drawn on).
    pub layout: Layout,
    /// Wall time to build (and settle) the model, s.
    pub build_s: f64,
    /// Wall time of the stepping, s (with a tolerance: of every attempt, less the last build).
    pub wall_s: f64,
}

impl RunOutput {
    /// A recorded column by name (None if there is no such column).
    pub fn series(&self, name: &str) -> Option<Vec<f64>> {
        self.table.column(name)
    }

    /// The time column, s, and the flap angle, °.
    pub fn flap_curve(&self) -> (Vec<f64>, Vec<f64>) {
        (
            self.series("t_s").unwrap_or_default(),
            self.series("flap_deg").unwrap_or_default(),
        )
    }

    /// The energy balance's residual at the end, J (exciter work − stored − dissipated).
    pub fn energy_residual_j(&self) -> f64 {
        self.energies.residual_j(self.initial_mechanical_j)
    }

    /// Simulated seconds per wall second of the stepping.
    pub fn real_time_factor(&self) -> f64 {
        self.duration_s / self.wall_s.max(1e-9)
    }

    /// What `acmlab simulate --json` writes: the summary, the analogue, the numerics, the
    /// energies and the timing (null where the run was not asked for it).
    pub fn simulate_json(&self) -> serde_json::Value {
        let o = &self.options;
        serde_json::json!({
            "summary_deg": self.summary,
            "flap_analogue": self.analogue,
            "cells": o.fidelity.name(),
            "degrees_of_freedom": self.degrees_of_freedom,
            "time_step_s": o.time_step_s,
            "damping_compensation": o.damping_compensation,
            "damping_compensation_per_joint": [self.beta_per_joint.0, self.beta_per_joint.1],
            "damping_centering": o.damping_centering,
            "damping_centering_per_joint": [self.gamma_per_joint.0, self.gamma_per_joint.1],
            "duration_s": self.duration_s,
            "equilibrium_flap_deg": self.equilibrium_flap_rad.to_degrees(),
            "exciter_work_j": self.energies.exciter_work_j,
            "dissipated_j": self.energies.dissipated_j,
            "energy_residual_j": self.energy_residual_j(),
            "wall_time_s": self.wall_s,
            "real_time_factor": self.real_time_factor(),
            "numerical_damping": self.meter.as_ref().and_then(|m| m.as_ref().ok()),
            "error_estimate_rms_deg": self.error_estimate.map(|e| e.rms_deg),
            "error_estimate_max_deg": self.error_estimate.map(|e| e.max_deg),
            "error_estimate_companion_step_s": self.error_estimate.map(|e| e.companion_step_s),
            "error_estimate_rate_per_halving": self.error_estimate.and_then(|e| e.rate_per_halving),
            "extrapolated": self.error_estimate.is_some_and(|e| e.extrapolated),
            "tolerance_deg": self.tolerance.as_ref().map(|t| t.tolerance_deg),
            "tolerance_met": self.tolerance.as_ref().map(|t| t.met),
            "steps_tried_s": self.tolerance.as_ref().map(|t| t.steps_tried_s.clone()),
            "shaping": self.shaping,
            "control": self.control,
        })
    }
}
