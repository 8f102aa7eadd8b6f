//! The FMU file: a ZIP of `modelDescription.xml`, the binary as
//! `binaries/linux64/acmlab_flap.so` and the preset as `resources/preset.toml`, written
//! atomically.

use std::io::Write;
use std::path::{Path, PathBuf};

use super::description::{MODEL_IDENTIFIER, model_description};
use crate::model::Preset;

/// The FMU could not be written.
#[derive(Debug, thiserror::Error)]
pub enum FmuError {
    /// The FMU's binary (the `fmu/` crate's `cdylib`) was not found or not read.
    #[error("{0}")]
    Library(String),
    /// The file could not be written.
    #[error("{0}")]
    Output(String),
}

/// Where the FMU's binary is looked for when none is named: `ACMLAB_FMU_LIBRARY`, else
/// `libacmlab_fmu.so` beside the running executable (cargo builds both into one folder).
pub fn default_library() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("ACMLAB_FMU_LIBRARY") {
        return Some(PathBuf::from(p));
    }
    let exe = std::env::current_exe().ok()?;
    let beside = exe.parent()?.join("libacmlab_fmu.so");
    beside.is_file().then_some(beside)
}

/// Writes the FMU of `preset` (its text `preset_toml`) with the binary `library` to `out`.
pub fn write_fmu(
    out: &Path,
    preset: &Preset,
    preset_toml: &str,
    library: &Path,
    stop_s: f64,
    step_s: f64,
) -> Result<(), FmuError> {
    let binary = std::fs::read(library).map_err(|e| {
        FmuError::Library(format!(
            "the FMU's binary {}: cannot read ({e}); build it with `cargo build --release -p acmlab-fmu`, or name it with --library",
            library.display()
        ))
    })?;
    let file = crate::io::AtomicFile::create(out).map_err(|e| FmuError::Output(e.to_string()))?;
    // Built in memory (the binary is a few MB), then written and renamed at once.
    let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let description = model_description(preset, preset_toml, stop_s, step_s);
    let binary_name = format!("binaries/linux64/{MODEL_IDENTIFIER}.so");
    let entries: [(&str, &[u8]); 3] = [
        ("modelDescription.xml", description.as_bytes()),
        (&binary_name, &binary),
        ("resources/preset.toml", preset_toml.as_bytes()),
    ];
    // The binary is stored, not deflated: importers (FMPy on every call) unpack the FMU before
    // loading it, and inflating 7 MB costs more than reading them.
    let stored = options.compression_method(zip::CompressionMethod::Stored);
    for (name, bytes) in entries {
        let err = |e: &dyn std::fmt::Display| FmuError::Output(format!("{}: {e}", out.display()));
        let how = if name.starts_with("binaries/") {
            stored
        } else {
            options
        };
        zip.start_file(name, how).map_err(|e| err(&e))?;
        zip.write_all(bytes).map_err(|e| err(&e))?;
    }
    let bytes = zip
        .finish()
        .map_err(|e| FmuError::Output(format!("{}: {e}", out.display())))?
        .into_inner();
    file.write_all_and_commit(&bytes)
        .map_err(|e| FmuError::Output(e.to_string()))
}
