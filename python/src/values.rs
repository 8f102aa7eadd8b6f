//! Preset values between TOML and Python: numbers, text, booleans and lists.

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};

/// A TOML value as the Python object a user expects (a table becomes a dict).
pub fn to_py<'py>(py: Python<'py>, v: &toml::Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        toml::Value::String(s) => PyString::new(py, s).into_any(),
        toml::Value::Integer(i) => i.into_pyobject(py)?.into_any(),
        toml::Value::Float(f) => PyFloat::new(py, *f).into_any(),
        toml::Value::Boolean(b) => PyBool::new(py, *b).to_owned().into_any(),
        toml::Value::Datetime(d) => PyString::new(py, &d.to_string()).into_any(),
        toml::Value::Array(items) => {
            let items = items
                .iter()
                .map(|i| to_py(py, i))
                .collect::<PyResult<Vec<_>>>()?;
            PyList::new(py, items)?.into_any()
        }
        toml::Value::Table(t) => {
            let d = PyDict::new(py);
            for (k, v) in t {
                d.set_item(k, to_py(py, v)?)?;
            }
            d.into_any()
        }
    })
}

/// A Python value as the TOML value for key `name`; `like` (the key's current value) makes an
/// integral float an integer where the schema has one (`cycles=5.0`) and an int a float where
/// it has a float (`counterweight_mass_kg = 1`). numpy scalars and arrays count as numbers
/// and lists.
pub fn from_py(
    obj: &Bound<'_, PyAny>,
    like: Option<&toml::Value>,
    name: &str,
) -> PyResult<toml::Value> {
    let wants_integer = matches!(like, Some(toml::Value::Integer(_)));
    if obj.is_instance_of::<PyBool>() || is_numpy_bool(obj) {
        return Ok(toml::Value::Boolean(obj.is_truthy()?));
    }
    if obj.is_instance_of::<PyString>() {
        return Ok(toml::Value::String(obj.extract::<String>()?));
    }
    if obj.is_instance_of::<PyFloat>() {
        let v: f64 = obj.extract()?;
        return Ok(number(v, wants_integer));
    }
    if (obj.is_instance_of::<PyInt>() || obj.hasattr("__index__")?)
        && let Ok(i) = obj.extract::<i64>()
    {
        return Ok(match like {
            Some(toml::Value::Float(_)) => toml::Value::Float(i as f64),
            _ => toml::Value::Integer(i),
        });
    }
    if let Ok(v) = obj.extract::<f64>()
        && !obj.hasattr("__len__")?
    {
        return Ok(number(v, wants_integer));
    }
    if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() || obj.hasattr("tolist")? {
        let items: Vec<Bound<'_, PyAny>> = if obj.hasattr("tolist")? {
            obj.call_method0("tolist")?.extract()?
        } else {
            obj.extract()?
        };
        let first = match like {
            Some(toml::Value::Array(a)) => a.first(),
            _ => None,
        };
        return Ok(toml::Value::Array(
            items
                .iter()
                .map(|i| from_py(i, first, name))
                .collect::<PyResult<_>>()?,
        ));
    }
    Err(PyTypeError::new_err(format!(
        "{name}: a {} is not a preset value (a number, text, true/false or a list of them)",
        obj.get_type().name()?
    )))
}

fn number(v: f64, wants_integer: bool) -> toml::Value {
    if wants_integer && v.is_finite() && v.fract() == 0.0 && v.abs() < 9.0e15 {
        toml::Value::Integer(v as i64)
    } else {
        toml::Value::Float(v)
    }
}

fn is_numpy_bool(obj: &Bound<'_, PyAny>) -> bool {
    obj.get_type()
        .name()
        .is_ok_and(|n| n == "bool" || n == "bool_")
}
