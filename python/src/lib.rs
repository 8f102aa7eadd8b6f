//! The Python package's native module `acmlab._acmlab`: conversions between Python and the
//! acmlab library, nothing else — every run goes through the library's run, study, fit,
//! modes and still layers (`tests/architecture.rs` forbids a stepping loop here). The
//! Python side (`python/acmlab/__init__.py`) wraps the results in `Run`, `FitResult`,
//! `Image` and pandas tables.

mod base;
mod detached;
mod engines;
mod errors;
mod fit;
mod fmu;
mod modes;
mod preset;
mod render;
mod shaper;
mod simulate;
mod sobol;
mod study;
mod study_indices;
mod values;

use pyo3::prelude::*;

#[pymodule]
fn _acmlab(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("OUTPUTS", acmlab::study::OUTPUTS.to_vec())?;
    m.add_class::<preset::Preset>()?;
    m.add_function(wrap_pyfunction!(simulate::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(study::study, m)?)?;
    m.add_function(wrap_pyfunction!(study::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(fit::fit, m)?)?;
    m.add_function(wrap_pyfunction!(modes::modes, m)?)?;
    m.add_function(wrap_pyfunction!(render::render, m)?)?;
    m.add_function(wrap_pyfunction!(shaper::shaper, m)?)?;
    m.add_function(wrap_pyfunction!(shaper::residual_vibration_of, m)?)?;
    m.add_function(wrap_pyfunction!(sobol::sobol_indices, m)?)?;
    m.add_function(wrap_pyfunction!(study_indices::study_indices, m)?)?;
    m.add_class::<engines::StudyTask>()?;
    m.add_function(wrap_pyfunction!(engines::study_task, m)?)?;
    m.add_function(wrap_pyfunction!(engines::write_part, m)?)?;
    m.add_function(wrap_pyfunction!(engines::merge_parts, m)?)?;
    m.add_function(wrap_pyfunction!(fmu::export_fmu, m)?)?;
    Ok(())
}
