//! The modes of the mechanism at an operating point, as `acmlab modes` reports them: the
//! condensed model linearised exactly, the full cell's flap mode identified from the free
//! decay after a small voltage step about the held voltage (a settled run).

use super::RunError;
use super::request::{RunRequest, Settle};
use crate::analysis::{FreeDecay, identify_free_decay};
use crate::excitation::Excitation;
use crate::model::{CellFidelity, Preset, Waveform};
use crate::sim::{ModalAnalysis, Mode, SimError, SimOptions};

/// Voltage step of the full cell's identification, V (less where the MFC's maximum is nearer).
pub const IDENTIFICATION_STEP_V: f64 = 20.0;
/// Simulated time after the identification step, s.
pub const IDENTIFICATION_RUN_S: f64 = 8.0;

/// Why the modes could not be found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModesError {
    /// The held voltage is at the MFC's maximum: no room for the step (a user's input).
    #[error(
        "--held-voltage {held_voltage_v} V leaves no room for the identification step below the MFC's maximum"
    )]
    NoRoomForStep {
        /// The held voltage, V.
        held_voltage_v: f64,
    },
    /// The linearisation or the settled run failed.
    #[error(transparent)]
    Sim(#[from] SimError),
    /// The settled run failed.
    #[error(transparent)]
    Run(#[from] RunError),
    /// The step's response held no free oscillation to identify.
    #[error("no free oscillation identified after the step: {0}")]
    NoFreeDecay(String),
}

/// The modes at one operating point.
#[derive(Clone, Debug)]
pub enum ModesReport {
    /// The condensed model, linearised about its static equilibrium.
    Condensed {
        /// Voltage held, V.
        held_voltage_v: f64,
        /// Its modal analysis.
        modal: Box<ModalAnalysis>,
    },
    /// The full cell: the flap mode only, identified from a step's free decay.
    Full {
        /// Voltage held, V.
        held_voltage_v: f64,
        /// Flap angle of the settled equilibrium, °.
        equilibrium_flap_deg: f64,
        /// The identification step, V.
        step_v: f64,
        /// The identified free oscillation.
        fit: FreeDecay,
    },
}

/// The modes of `preset`'s cell model with `held_voltage_v` held on both MFCs.
pub fn modes_report(preset: &Preset, held_voltage_v: f64) -> Result<ModesReport, ModesError> {
    match preset.simulation.cells {
        CellFidelity::Condensed => Ok(ModesReport::Condensed {
            held_voltage_v,
            modal: Box::new(ModalAnalysis::at_voltage(preset, held_voltage_v)?),
        }),
        CellFidelity::Full => full_cell(preset, held_voltage_v),
    }
}

fn full_cell(preset: &Preset, held_voltage_v: f64) -> Result<ModesReport, ModesError> {
    let step_v = IDENTIFICATION_STEP_V.min(preset.excitation.voltage_max_v - held_voltage_v);
    if step_v <= 0.0 {
        return Err(ModesError::NoRoomForStep { held_voltage_v });
    }
    let step = Excitation {
        waveform: Waveform::Step,
        voltage_amplitude_v: held_voltage_v + step_v,
        ..Excitation::from_params(&preset.excitation)
    };
    let run = RunRequest::new(
        preset,
        SimOptions::from_preset(preset),
        IDENTIFICATION_RUN_S,
    )
    .settle(Settle {
        held_voltage_v,
        then: Some(step),
    })
    .run()?;
    let (t, y) = run.flap_curve();
    let fit = identify_free_decay(&t, &y).map_err(|e| ModesError::NoFreeDecay(e.to_string()))?;
    Ok(ModesReport::Full {
        held_voltage_v,
        equilibrium_flap_deg: run.settled_flap_rad.unwrap_or(f64::NAN).to_degrees(),
        step_v,
        fit,
    })
}

fn mode_json(m: &Mode) -> serde_json::Value {
    serde_json::json!({
        "natural_frequency_hz": m.natural_frequency_hz,
        "damped_frequency_hz": m.damped_frequency_hz,
        "damping_ratio": m.damping_ratio,
        "undamped_frequency_hz": m.undamped_frequency_hz,
        "flap_participation": m.flap_participation,
        "damping_estimated": m.damping_estimated,
        "shape_rad": m.shape,
    })
}

impl ModesReport {
    /// The static tangent gain of the flap, °/V (condensed model only).
    pub fn static_gain_deg_per_v(&self) -> Option<f64> {
        match self {
            Self::Condensed { modal, .. } => {
                Some(modal.linear.static_gain_rad_per_v().to_degrees())
            }
            Self::Full { .. } => None,
        }
    }

    /// What `acmlab modes --json` writes.
    pub fn to_json(&self) -> serde_json::Value {
        match self {
            Self::Condensed {
                held_voltage_v,
                modal,
            } => {
                let lin = &modal.linear;
                serde_json::json!({
                    "cells": "condensed",
                    "held_voltage_v": held_voltage_v,
                    "equilibrium_flap_deg": modal.equilibrium_flap_angle_rad().to_degrees(),
                    "degrees_of_freedom": lin.degrees_of_freedom(),
                    "coordinates": lin.coordinate_names,
                    "static_gain_deg_per_v": lin.static_gain_rad_per_v().to_degrees(),
                    "flap_mode_index": modal.flap_mode_index,
                    "flap_mode": mode_json(modal.flap_mode()),
                    "modes": modal.modes.iter().map(mode_json).collect::<Vec<_>>(),
                })
            }
            Self::Full {
                held_voltage_v,
                equilibrium_flap_deg,
                fit,
                ..
            } => serde_json::json!({
                "cells": "full",
                "held_voltage_v": held_voltage_v,
                "equilibrium_flap_deg": equilibrium_flap_deg,
                "identified_from": "free decay after a step",
                "flap_mode": {
                    "natural_frequency_hz": fit.natural_frequency_hz(),
                    "damped_frequency_hz": fit.damped_frequency_hz,
                    "damping_ratio": fit.damping_ratio,
                },
                "modes": [{
                    "natural_frequency_hz": fit.natural_frequency_hz(),
                    "damped_frequency_hz": fit.damped_frequency_hz,
                    "damping_ratio": fit.damping_ratio,
                    "flap_participation": 1.0,
                }],
            }),
        }
    }
}
