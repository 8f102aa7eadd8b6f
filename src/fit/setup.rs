//! A fit's parts from what a user names: the free keys with their start values and bounds,
//! and each recording with its nuisances held or estimated — shared by `acmlab fit` and the
//! Python package, which differ only in how the names arrive.

use super::spec::{FitError, FreeKey, Nuisance, Recording, initial_time_shift, numeric_value};
use crate::analysis::measured::Measured;
use crate::model::Preset;
use crate::study::StudyBase;

/// The free keys `keys` of `preset`, each from its value within a factor 3 either side unless
/// `bounds` (key, lower, upper) say otherwise; a key that is not numeric, or bounds of a key
/// that is not free or that do not hold the start, are the user's input.
pub fn free_keys(
    preset: &Preset,
    keys: &[String],
    bounds: &[(String, f64, f64)],
) -> Result<Vec<FreeKey>, FitError> {
    let input = FitError::Input;
    // The optional tables at their defaults too: a key of theirs is a preset key.
    let table = preset.full_table();
    let mut free = Vec::new();
    for key in keys {
        let start = numeric_value(&table, key).ok_or_else(|| {
            input(format!(
                "--free {key}: not a numeric preset key (see acmlab params)"
            ))
        })?;
        free.push(FreeKey::around(key, start));
    }
    for (key, lo, hi) in bounds {
        let k = free
            .iter_mut()
            .find(|k| &k.key == key)
            .ok_or_else(|| input(format!("--bounds {key}: not one of the --free keys")))?;
        if lo.partial_cmp(hi) != Some(std::cmp::Ordering::Less) || !(*lo..=*hi).contains(&k.start) {
            return Err(input(format!(
                "--bounds {key}={lo}:{hi}: LO < HI must hold the start value {}",
                k.start
            )));
        }
        (k.lower, k.upper) = (*lo, *hi);
    }
    Ok(free)
}

/// A recording `label` of `measured` on `base`: its time shift (the recording time at which
/// the burst starts, s) and angle offset (measured − model, °) held where given, else
/// estimated — the shift from the best overlay of the start model. The base's preset must
/// be valid (its one-line reason otherwise).
pub fn recording(
    label: &str,
    base: StudyBase,
    measured: Measured,
    time_shift_s: Option<f64>,
    angle_offset_deg: Option<f64>,
) -> Result<Recording, String> {
    let preset = base.preset_at(&[], &[])?;
    let time_shift_s = match time_shift_s {
        Some(s) => Nuisance::Fixed(s),
        None => Nuisance::Free(initial_time_shift(&preset, &base, &measured)),
    };
    Ok(Recording {
        label: label.to_string(),
        base,
        measured,
        time_shift_s,
        angle_offset_deg: angle_offset_deg.map_or(Nuisance::Free(0.0), Nuisance::Fixed),
    })
}
