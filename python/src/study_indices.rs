//! `study_indices`: the Sobol indices of a study's table (a pandas DataFrame handed over as
//! its header and cells) — the library's `study::sobol::study_indices`, converted.

use acmlab::study::sobol_table::{Bootstrap, INDEX_COLUMNS, study_indices as estimate};
use acmlab::study::table::Rows;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::{Kind, error};

/// The indices of `outputs` over `keys` from the table `header` / `rows` (each row's cells as
/// text, the point index first); `design` the study's design label if known. Returns
/// `{header, columns}` of the long table `acmlab study indices --out` writes.
#[pyfunction]
#[pyo3(signature = (header, rows, keys, outputs, design=None, num_resamples=100, conf_level=0.95, seed=1))]
#[allow(clippy::too_many_arguments)]
pub fn study_indices<'py>(
    py: Python<'py>,
    header: Vec<String>,
    rows: Vec<Vec<String>>,
    keys: Vec<String>,
    outputs: Vec<String>,
    design: Option<String>,
    num_resamples: usize,
    conf_level: f64,
    seed: u64,
) -> PyResult<Bound<'py, PyDict>> {
    let point = header.iter().position(|h| h == "point").ok_or_else(|| {
        error(
            Kind::Spec,
            "the table has no point column (a study's table has)",
        )
    })?;
    let mut table = Rows::new();
    for r in rows {
        let cell = r.get(point).cloned().unwrap_or_default();
        let i: usize = cell
            .trim()
            .parse::<f64>()
            .ok()
            .filter(|v| *v >= 0.0 && v.fract() == 0.0)
            .map(|v| v as usize)
            .ok_or_else(|| error(Kind::Spec, format!("point = {cell}: not a point index")))?;
        if table.insert(i, r).is_some() {
            return Err(error(
                Kind::Spec,
                format!("point {i} is in the table twice"),
            ));
        }
    }
    let design = design
        .map(|d| acmlab::study::Design::parse(&d))
        .transpose()
        .map_err(|e| error(Kind::Spec, e))?;
    if !(2..=100_000).contains(&num_resamples) {
        return Err(error(
            Kind::Spec,
            format!("num_resamples = {num_resamples}: allowed 2 … 100000"),
        ));
    }
    let bootstrap = Bootstrap {
        num_resamples,
        conf_level,
        seed,
    };
    let s = py
        .detach(|| estimate(&header, &table, &keys, design, &outputs, bootstrap))
        .map_err(|e| error(Kind::Spec, e))?;
    let long = s.long_rows();
    let out_header: Vec<String> = INDEX_COLUMNS.iter().map(|c| c.to_string()).collect();
    let dict = PyDict::new(py);
    dict.set_item("header", out_header.clone())?;
    dict.set_item("columns", crate::study::columns(py, &out_header, &long)?)?;
    dict.set_item("second_order", s.second_order)?;
    Ok(dict)
}
