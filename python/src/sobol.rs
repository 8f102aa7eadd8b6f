//! `sobol_indices`: Sobol indices of outputs in SALib's Saltelli layout — the library's
//! `study::sobol`, converted.

use acmlab::study::sobol::sobol_indices as estimate;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::{Kind, error};

/// S1, ST (and S2) with their half-widths, keyed as SALib's `sobol.analyze` keys them.
#[pyfunction]
#[pyo3(signature = (y, num_vars, second_order=false, num_resamples=100, conf_level=0.95, seed=1))]
pub fn sobol_indices<'py>(
    py: Python<'py>,
    y: Vec<f64>,
    num_vars: usize,
    second_order: bool,
    num_resamples: usize,
    conf_level: f64,
    seed: u64,
) -> PyResult<Bound<'py, PyDict>> {
    let s = py
        .detach(|| estimate(&y, num_vars, second_order, num_resamples, conf_level, seed))
        .map_err(|e| error(Kind::Spec, e))?;
    let out = PyDict::new(py);
    out.set_item("S1", s.s1)?;
    out.set_item("S1_conf", s.s1_conf)?;
    out.set_item("ST", s.st)?;
    out.set_item("ST_conf", s.st_conf)?;
    if let (Some(s2), Some(c2)) = (s.s2, s.s2_conf) {
        out.set_item("S2", s2)?;
        out.set_item("S2_conf", c2)?;
    }
    out.set_item("N", s.n)?;
    Ok(out)
}
