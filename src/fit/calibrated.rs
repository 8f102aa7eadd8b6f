//! The calibrated preset a fit writes (`acmlab fit --out-preset`).

use std::path::PathBuf;

use super::{FitError, FitReport};
use crate::model::Preset;

/// The calibrated preset's TOML text: `preset` with the fitted values of `r` in place
/// (validated), headed by where they come from (each recording's file with its FNV-1a hash,
/// span, time shift and angle offset, and the RMS), each fitted key tagged with its ±1σ.
pub fn calibrated_preset(
    preset: &Preset,
    r: &FitReport,
    measured: &[PathBuf],
) -> Result<String, FitError> {
    let sources: Vec<String> = measured
        .iter()
        .zip(&r.recordings)
        .map(|(path, rec)| {
            let bytes = std::fs::read(path).unwrap_or_default();
            let hash = crate::study::table::fnv1a(&bytes);
            let (t0, t1) = (
                rec.curves.first().map_or(0.0, |c| c.0),
                rec.curves.last().map_or(0.0, |c| c.0),
            );
            format!(
                "{} (FNV-1a {hash:016x}, samples at {t0} … {t1} s, time shift {:.4} s, angle offset {:.4}°)",
                path.display(),
                rec.time_shift_s.value,
                rec.angle_offset_deg.value
            )
        })
        .collect();
    let names: Vec<String> = measured.iter().map(|p| p.display().to_string()).collect();
    calibrated_preset_from(preset, r, &sources, &names)
}

/// As [`calibrated_preset`] for recordings that are not files (a notebook's arrays): each
/// recording's `sources` line for the heading and its short `names` for the tags.
pub fn calibrated_preset_from(
    preset: &Preset,
    r: &FitReport,
    sources: &[String],
    names: &[String],
) -> Result<String, FitError> {
    let mut p = preset.clone();
    let mut table: toml::Table = p
        .to_toml_string()
        .parse()
        .map_err(|e| FitError::Failed(format!("the preset does not serialise: {e}")))?;
    for f in &r.parameters {
        let mut parts: Vec<&str> = f.key.split('.').collect();
        let leaf = parts.pop().unwrap_or_default();
        let mut t = &mut table;
        for part in parts {
            t = t
                .get_mut(part)
                .and_then(|v| v.as_table_mut())
                .ok_or_else(|| FitError::Failed(format!("{}: no such table", f.key)))?;
        }
        t.insert(leaf.to_string(), toml::Value::Float(f.value));
    }
    let text = toml::to_string(&table)
        .map_err(|e| FitError::Failed(format!("the calibrated preset does not serialise: {e}")))?;
    p = crate::model::load::from_toml_str(&text, "<calibrated>", &[]).map_err(|e| {
        FitError::Failed(format!(
            "the calibrated preset is invalid: {}",
            e.lines().join("; ")
        ))
    })?;
    let mut text = format!(
        "# Calibrated by acmlab fit from {}: RMS {:.4}°.\n",
        sources.join("; "),
        r.rms_deg,
    );
    let body = p.to_toml_string();
    let mut section = String::new();
    for line in body.lines() {
        let trimmed = line.trim();
        if trimmed.starts_with('[') {
            section = trimmed.trim_matches(|c| c == '[' || c == ']').to_string();
        }
        let tag = r.parameters.iter().find(|f| {
            let key = format!(
                "{section}.{}",
                trimmed.split('=').next().unwrap_or("").trim()
            );
            f.key == key && trimmed.contains('=')
        });
        text.push_str(line);
        if let Some(f) = tag {
            text.push_str(&format!(
                "  # [fitted: {}, ±{}]",
                names.join(" + "),
                if f.std.is_finite() {
                    format!("{:.3e}", f.std)
                } else {
                    "∞".into()
                }
            ));
        }
        text.push('\n');
    }
    Ok(text)
}
