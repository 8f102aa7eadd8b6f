//! The input shaper of a run: the preset's `[shaper]` table resolved against the mechanism —
//! the flap mode at the operating point where no mode is given, the band of flap-mode
//! frequencies the command passes through for `si` — designed once at exact times, then put
//! on each run's grid of four steps (the grid of the run, of its companions at 2·h and 4·h and
//! of its window at h/2, so that the estimate's extrapolation keeps its order).

use serde::Serialize;

use crate::control::shaping::{ModeSpec, ShaperError, ShaperKind, design_for_modes};
use crate::excitation::{Excitation, GridSplit, ImpulseTrain};
use crate::model::{Preset, Waveform};
use crate::sim::SimError;
use crate::sim::modes::ModalAnalysis;

/// Steps per grid interval of a shaped command's impulses.
pub const GRID_STEPS: f64 = 4.0;
/// Voltages the flap mode is sampled at across a command, for `si`'s band.
const BAND_SAMPLES: usize = 7;
/// Smallest relative half-width of `si`'s band: a command whose flap mode hardly moves gets
/// ±5 % about it (modelling error of a mode, not a band to hold).
pub const MIN_BAND_HALF_WIDTH: f64 = 0.05;

/// Where the shaped modes came from.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub enum ModeSource {
    /// `shaper.mode_hz` (and `shaper.zeta`, or the flap mode's ζ) of the preset.
    Preset,
    /// The flap mode linearised with the operating voltage held, V.
    OperatingPoint {
        /// The voltage held, V.
        voltage_v: f64,
    },
}

/// A run's shaper, designed at exact times.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ShapedCommand {
    /// The shaper's kind.
    pub kind: ShaperKind,
    /// The modes it is designed for.
    pub modes: Vec<ModeSpec>,
    /// Where the modes came from.
    pub mode_source: ModeSource,
    /// The band `si` holds, Hz (None for the other kinds).
    pub band_hz: Option<(f64, f64)>,
    /// The residual tolerance of the insensitive kinds.
    pub vibration_tolerance: f64,
    /// The impulses at their exact times.
    pub train: ImpulseTrain,
}

/// What shaping did in one run: the shaper, its impulses on the run's grid with each split,
/// and how often the command was clipped to the MFC's range.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ShapingReport {
    /// The shaper as designed.
    pub command: ShapedCommand,
    /// The grid the impulses were put on, s (four of the run's steps).
    pub grid_s: f64,
    /// How each impulse was split onto the grid.
    pub splits: Vec<GridSplit>,
    /// The impulses the run applied.
    pub applied: ImpulseTrain,
    /// Steps at which the command was clipped to the MFC's range (a clipped command no longer
    /// cancels what it was shaped to cancel).
    pub clipped_steps: u64,
}

impl ShapedCommand {
    /// The impulses on the grid of a run at step `time_step_s`, with each split.
    pub fn on_grid(&self, time_step_s: f64) -> (ImpulseTrain, Vec<GridSplit>) {
        self.train.on_grid(GRID_STEPS * time_step_s)
    }
}

/// Why a run's shaper could not be made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ShapingError {
    /// The flap mode at the operating point could not be found.
    #[error("the flap mode for the shaper: {0}")]
    Modes(SimError),
    /// The design failed.
    #[error(transparent)]
    Design(#[from] ShaperError),
}

/// The voltage the flap vibrates about once the command is over or while it runs: a step's
/// target, a burst's mean.
pub fn operating_voltage_v(e: &Excitation) -> f64 {
    match e.waveform {
        Waveform::Step => e.voltage_amplitude_v,
        _ => e.mean_voltage_v(),
    }
}

/// The voltages a command passes through, V (low, high).
fn command_range_v(e: &Excitation) -> (f64, f64) {
    let u = e.voltage_amplitude_v;
    let (a, b) = match e.waveform {
        Waveform::Step => (e.step_from_v, u),
        Waveform::Sine => (-u, u),
        Waveform::Pulsating | Waveform::Chirp => (0.0, u),
    };
    (a.min(b), a.max(b))
}

fn flap_mode(preset: &Preset, voltage_v: f64) -> Result<ModeSpec, ShapingError> {
    let modal = ModalAnalysis::at_voltage(preset, voltage_v).map_err(ShapingError::Modes)?;
    let m = modal.flap_mode();
    Ok(ModeSpec {
        natural_frequency_hz: m.natural_frequency_hz,
        damping_ratio: m.damping_ratio,
    })
}

/// The band of flap-mode frequencies over the voltages `e` passes through, Hz, at least ±5 %
/// about its middle.
pub fn flap_mode_band_hz(preset: &Preset, e: &Excitation) -> Result<(f64, f64), ShapingError> {
    let (lo_v, hi_v) = command_range_v(e);
    let mut low = f64::INFINITY;
    let mut high: f64 = 0.0;
    for k in 0..BAND_SAMPLES {
        let v = lo_v + (hi_v - lo_v) * k as f64 / (BAND_SAMPLES - 1) as f64;
        let f = flap_mode(preset, v)?.natural_frequency_hz;
        low = low.min(f);
        high = high.max(f);
    }
    let middle = 0.5 * (low + high);
    Ok((
        low.min(middle * (1.0 - MIN_BAND_HALF_WIDTH)),
        high.max(middle * (1.0 + MIN_BAND_HALF_WIDTH)),
    ))
}

/// The shaper of `preset` for its excitation (None without one).
pub fn shaped_command(preset: &Preset) -> Result<Option<ShapedCommand>, ShapingError> {
    let table = &preset.shaper;
    if !table.is_active() {
        return Ok(None);
    }
    let excitation = Excitation::from_params(&preset.excitation);
    let operating_v = operating_voltage_v(&excitation);
    // The flap mode only where the table leaves something to it.
    let operating = if table.mode_hz.is_empty() || table.zeta.is_empty() {
        Some(flap_mode(preset, operating_v)?)
    } else {
        None
    };
    let (frequencies, mode_source) = match &operating {
        Some(m) if table.mode_hz.is_empty() => (
            vec![m.natural_frequency_hz],
            ModeSource::OperatingPoint {
                voltage_v: operating_v,
            },
        ),
        _ => (table.mode_hz.clone(), ModeSource::Preset),
    };
    let modes: Vec<ModeSpec> = frequencies
        .iter()
        .enumerate()
        .map(|(i, &f)| ModeSpec {
            natural_frequency_hz: f,
            damping_ratio: match table.zeta.len() {
                0 => operating.map_or(0.0, |m| m.damping_ratio),
                1 => table.zeta[0],
                _ => table.zeta.get(i).copied().unwrap_or(table.zeta[0]),
            },
        })
        .collect();
    let band_hz = match (table.kind, table.band_low_hz, table.band_high_hz) {
        (ShaperKind::Si, Some(lo), Some(hi)) => Some((lo, hi)),
        (ShaperKind::Si, _, _) if mode_source == ModeSource::Preset => None,
        (ShaperKind::Si, _, _) => Some(flap_mode_band_hz(preset, &excitation)?),
        _ => None,
    };
    let train = design_for_modes(table.kind, &modes, table.vibration_tolerance, band_hz)?;
    Ok(Some(ShapedCommand {
        kind: table.kind,
        modes,
        mode_source,
        band_hz,
        vibration_tolerance: table.vibration_tolerance,
        train,
    }))
}

mod measure;

pub use measure::{ResidualMeasurement, RunResidual, measure_residual, residual_after};
