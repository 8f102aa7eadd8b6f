//! Input shapers: trains of positive impulses whose convolution with a command leaves a mode
//! of given frequency and damping (nearly) still after the command ends. The closed-form
//! shapers ([`closed_form`]), the extra-insensitive ones solved from their constraints
//! ([`hump`]), the specified-insensitivity shaper over a band ([`band`]), and the residual
//! vibration they are all judged by ([`residual`]).

pub mod band;
pub mod closed_form;
pub mod hump;
pub mod residual;

use crate::excitation::{Impulse, ImpulseTrain};
pub use crate::model::ShaperKind;
pub use residual::{SensitivityPoint, insensitivity_width, residual_vibration, sensitivity_curve};

/// A mode to shape for: its undamped natural frequency and damping ratio.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct ModeSpec {
    /// Undamped natural frequency f_n, Hz.
    pub natural_frequency_hz: f64,
    /// Damping ratio ζ (0 ≤ ζ < 1).
    pub damping_ratio: f64,
}

/// Relative half-width of the band `si` holds when none is given: ±10 % about the mode.
pub const DEFAULT_BAND_HALF_WIDTH: f64 = 0.10;

/// Why a shaper could not be designed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ShaperError {
    /// The mode's frequency is not a positive finite number.
    #[error("f_hz = {0}: the mode's frequency must be a finite number > 0 Hz")]
    Frequency(f64),
    /// ζ outside 0 … 1 (a mode with ζ ≥ 1 does not vibrate).
    #[error(
        "zeta = {0}: the mode's damping ratio must be within 0 … 1 (exclusive; ζ ≥ 1 does not vibrate)"
    )]
    Damping(f64),
    /// The tolerance of an insensitive shaper is outside its range.
    #[error("tolerance = {0}: the residual vibration allowed must be within 0.005 … 0.25")]
    Tolerance(f64),
    /// No modes were given.
    #[error("a shaper needs at least one mode")]
    NoModes,
    /// A hump shaper's constraints could not be met.
    #[error(transparent)]
    Hump(#[from] hump::HumpError),
    /// No SI shaper for the band.
    #[error(transparent)]
    Band(#[from] band::BandError),
}

fn check(mode: &ModeSpec, tolerance: f64) -> Result<(), ShaperError> {
    let f = mode.natural_frequency_hz;
    if !(f.is_finite() && f > 0.0) {
        return Err(ShaperError::Frequency(f));
    }
    let z = mode.damping_ratio;
    if !(z.is_finite() && (0.0..1.0).contains(&z)) {
        return Err(ShaperError::Damping(z));
    }
    let (lo, hi) = crate::model::SHAPER_TOLERANCE_RANGE;
    if !(tolerance.is_finite() && (lo..=hi).contains(&tolerance)) {
        return Err(ShaperError::Tolerance(tolerance));
    }
    Ok(())
}

/// The impulses of a `kind` shaper for one mode, at exact (continuous) times in s. `tolerance`
/// is the insensitive shapers' V_tol; `band_hz` the band of `si` (None: ±10 % about the
/// mode). `ShaperKind::None` gives the unit impulse.
pub fn design(
    kind: ShaperKind,
    mode: ModeSpec,
    tolerance: f64,
    band_hz: Option<(f64, f64)>,
) -> Result<Vec<Impulse>, ShaperError> {
    check(&mode, tolerance)?;
    let (f, z) = (mode.natural_frequency_hz, mode.damping_ratio);
    Ok(match kind {
        ShaperKind::None => ImpulseTrain::identity().impulses().to_vec(),
        ShaperKind::Zv => closed_form::zv_family(f, z, 1),
        ShaperKind::Zvd => closed_form::zv_family(f, z, 2),
        ShaperKind::Zvdd => closed_form::zv_family(f, z, 3),
        ShaperKind::Mzv => closed_form::mzv(f, z),
        ShaperKind::Ei => hump::extra_insensitive(f, z, tolerance, 1)?.impulses,
        ShaperKind::Ei2 => hump::extra_insensitive(f, z, tolerance, 2)?.impulses,
        ShaperKind::Ei3 => hump::extra_insensitive(f, z, tolerance, 3)?.impulses,
        ShaperKind::Si => {
            let band = band_hz.unwrap_or((
                f * (1.0 - DEFAULT_BAND_HALF_WIDTH),
                f * (1.0 + DEFAULT_BAND_HALF_WIDTH),
            ));
            band::specified_insensitivity(band, z, tolerance)?
        }
    })
}

/// A `kind` shaper for several modes: one per mode, convolved. `si` holds `band_hz` for the
/// first mode and the same relative band about each further one.
pub fn design_for_modes(
    kind: ShaperKind,
    modes: &[ModeSpec],
    tolerance: f64,
    band_hz: Option<(f64, f64)>,
) -> Result<ImpulseTrain, ShaperError> {
    let first = modes.first().ok_or(ShaperError::NoModes)?;
    let mut train = ImpulseTrain::identity();
    for mode in modes {
        let band = band_hz.map(|(lo, hi)| {
            let scale = mode.natural_frequency_hz / first.natural_frequency_hz;
            (lo * scale, hi * scale)
        });
        let one = ImpulseTrain::new(design(kind, *mode, tolerance, band)?);
        train = train.convolve(&one);
    }
    Ok(train)
}

#[cfg(test)]
mod tests;
