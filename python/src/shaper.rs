//! `shaper`: an input shaper's impulses for given modes, and the residual vibration of any
//! impulse train — the library's `control::shaping`, converted.

use acmlab::control::shaping::{ModeSpec, ShaperKind, design_for_modes, residual_vibration};
use acmlab::excitation::Impulse;
use pyo3::prelude::*;

use crate::errors::{Kind, error};

/// One number or a sequence of them, as a list.
fn numbers(name: &str, v: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    if let Ok(x) = v.extract::<f64>() {
        return Ok(vec![x]);
    }
    v.extract::<Vec<f64>>().map_err(|_| {
        error(
            Kind::Preset,
            format!("{name}: a number or a sequence of numbers"),
        )
    })
}

/// The impulses of a `kind` shaper for modes of undamped natural frequency `f_hz` (Hz; one or a
/// list: the shapers convolved) and damping `zeta` (one, or one per mode), `tolerance` the
/// insensitive shapers' V_tol, `band` (low, high) Hz the band of `si`: (times s, amplitudes).
#[pyfunction]
#[pyo3(signature = (kind, f_hz, zeta, tolerance=0.05, band=None))]
pub fn shaper(
    kind: &str,
    f_hz: &Bound<'_, PyAny>,
    zeta: &Bound<'_, PyAny>,
    tolerance: f64,
    band: Option<(f64, f64)>,
) -> PyResult<(Vec<f64>, Vec<f64>)> {
    let kind: ShaperKind = kind
        .parse()
        .map_err(|e: String| error(Kind::Preset, format!("kind = {kind:?}: {e}")))?;
    let frequencies = numbers("f_hz", f_hz)?;
    let zetas = numbers("zeta", zeta)?;
    if zetas.len() != 1 && zetas.len() != frequencies.len() {
        return Err(error(
            Kind::Preset,
            format!(
                "zeta: {} values for {} modes (one for all, or one per mode)",
                zetas.len(),
                frequencies.len()
            ),
        ));
    }
    let modes: Vec<ModeSpec> = frequencies
        .iter()
        .enumerate()
        .map(|(i, &f)| ModeSpec {
            natural_frequency_hz: f,
            damping_ratio: zetas[if zetas.len() == 1 { 0 } else { i }],
        })
        .collect();
    let train =
        design_for_modes(kind, &modes, tolerance, band).map_err(|e| error(Kind::Preset, e))?;
    Ok(train
        .impulses()
        .iter()
        .map(|i| (i.time_s, i.amplitude))
        .unzip())
}

/// The residual vibration V (share of the unshaped) that impulses at `times` (s) with
/// `amplitudes` leave on a mode of undamped natural frequency `f_hz` and damping `zeta`.
#[pyfunction]
pub fn residual_vibration_of(
    times: Vec<f64>,
    amplitudes: Vec<f64>,
    f_hz: f64,
    zeta: f64,
) -> PyResult<f64> {
    if times.len() != amplitudes.len() {
        return Err(error(
            Kind::Preset,
            format!(
                "times and amplitudes differ in length ({} and {})",
                times.len(),
                amplitudes.len()
            ),
        ));
    }
    if !(f_hz.is_finite() && f_hz > 0.0 && zeta.is_finite() && zeta >= 0.0) {
        return Err(error(
            Kind::Preset,
            format!("f_hz = {f_hz}, zeta = {zeta}: need f_hz > 0 Hz and zeta ≥ 0"),
        ));
    }
    let mut impulses: Vec<Impulse> = times
        .into_iter()
        .zip(amplitudes)
        .map(|(time_s, amplitude)| Impulse { time_s, amplitude })
        .collect();
    impulses.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));
    Ok(residual_vibration(&impulses, f_hz, zeta))
}
