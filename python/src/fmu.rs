//! `export_fmu`: the FMU of a preset — the library's `fmu::write_fmu`, converted.

use std::path::PathBuf;

use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::base::Base;
use crate::errors::{Kind, error};
use crate::preset::{Preset, preset_or_default};

/// Writes the FMU of `preset` (with the shared keyword arguments, `set=` among them) to `path`
/// with the binary `library` (default: `ACMLAB_FMU_LIBRARY`); returns its GUID.
#[pyfunction]
#[pyo3(signature = (path, preset=None, base=None, library=None, stop=None, step=0.01))]
pub fn export_fmu<'py>(
    py: Python<'py>,
    path: PathBuf,
    preset: Option<&Bound<'py, Preset>>,
    base: Option<&Bound<'py, PyDict>>,
    library: Option<PathBuf>,
    stop: Option<f64>,
    step: f64,
) -> PyResult<String> {
    let start = preset_or_default(preset);
    let kw = Base::extract(base, &start)?;
    let preset = kw.preset(&start)?;
    if !(step.is_finite() && (1e-5..=10.0).contains(&step)) {
        return Err(error(
            Kind::Spec,
            format!("step = {step}: must be within 1e-5 … 10 s"),
        ));
    }
    if let Some(s) = stop
        && !(s.is_finite() && (1e-3..=86_400.0).contains(&s))
    {
        return Err(error(
            Kind::Spec,
            format!("stop = {s}: must be within 0.001 … 86400 s"),
        ));
    }
    let library = library
        .or_else(acmlab::fmu::package::default_library)
        .ok_or_else(|| {
            error(
                Kind::Output,
                "library: the FMU's binary was not found: pass library= (the acmlab-fmu crate's libacmlab_fmu.so, `cargo build --release -p acmlab-fmu`) or set ACMLAB_FMU_LIBRARY",
            )
        })?;
    let text = preset.to_toml_string();
    let stop = stop.unwrap_or_else(|| acmlab::run::default_duration_s(&preset));
    py.detach(|| acmlab::fmu::write_fmu(&path, &preset, &text, &library, stop, step))
        .map_err(|e| error(Kind::Output, e))?;
    Ok(acmlab::fmu::guid_of(&text))
}
