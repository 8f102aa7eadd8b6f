//! `acmlab.Preset`: a validated preset, its keys read and set like a dict's (each change
//! validated at once), picklable as its TOML text.

use std::sync::RwLock;

use acmlab::model::{self, KeyChange};
use pyo3::exceptions::PyKeyError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple, PyType};

use crate::errors::{Kind, error, model_error};
use crate::values::{from_py, to_py};

/// A parameter set of the mechanism (the default demonstrator unless loaded), validated.
#[pyclass(frozen, module = "acmlab._acmlab")]
pub struct Preset {
    inner: RwLock<model::Preset>,
}

impl Preset {
    /// A Python preset holding `preset`.
    pub fn of(preset: model::Preset) -> Self {
        Self {
            inner: RwLock::new(preset),
        }
    }

    /// A copy of the preset held.
    pub fn get(&self) -> model::Preset {
        match self.inner.read() {
            Ok(p) => p.clone(),
            Err(poisoned) => poisoned.into_inner().clone(),
        }
    }

    fn replace(&self, preset: model::Preset) {
        match self.inner.write() {
            Ok(mut p) => *p = preset,
            Err(poisoned) => *poisoned.into_inner() = preset,
        }
    }

    fn changes(&self, pairs: &[(String, Bound<'_, PyAny>)]) -> PyResult<Vec<KeyChange>> {
        let preset = self.get();
        pairs
            .iter()
            .map(|(key, value)| {
                if value.is_none() {
                    return Ok((key.clone(), None));
                }
                let like = preset.value_of(key).map_err(model_error)?;
                Ok((key.clone(), Some(from_py(value, like.as_ref(), key)?)))
            })
            .collect()
    }
}

/// The preset of an optional Python argument (the default demonstrator for None).
pub fn preset_or_default(preset: Option<&Bound<'_, Preset>>) -> model::Preset {
    preset.map_or_else(model::Preset::demonstrator, |p| p.get().get())
}

#[pymethods]
impl Preset {
    /// The default demonstrator (`assets/demonstrator.toml`).
    #[new]
    fn new() -> Self {
        Self::of(model::Preset::demonstrator())
    }

    /// Loads a preset file (TOML), validated.
    #[staticmethod]
    fn load(path: std::path::PathBuf) -> PyResult<Self> {
        model::load_file(&path, &[])
            .map(Self::of)
            .map_err(|e| match e {
                model::ModelError::Read { .. } => error(Kind::Output, e),
                other => model_error(other),
            })
    }

    /// A preset from TOML text, validated.
    #[staticmethod]
    fn from_toml(text: &str) -> PyResult<Self> {
        model::load::from_toml_str(text, "<TOML text>", &[])
            .map(Self::of)
            .map_err(model_error)
    }

    /// The preset as TOML text (the file schema; SI units, the key suffix names the unit).
    fn to_toml(&self) -> String {
        self.get().to_toml_string()
    }

    /// Writes the preset to a TOML file (atomically).
    fn save(&self, path: std::path::PathBuf) -> PyResult<()> {
        acmlab::io::AtomicFile::create(&path)
            .and_then(|f| f.write_all_and_commit(self.to_toml().as_bytes()))
            .map_err(|e| error(Kind::Output, e))
    }

    /// Every key the preset sets, dotted (`flap.counterweight_mass_kg`).
    fn keys(&self) -> Vec<String> {
        self.get().keys()
    }

    /// The keys and their values.
    fn items<'py>(&self, py: Python<'py>) -> PyResult<Vec<(String, Bound<'py, PyAny>)>> {
        let p = self.get();
        p.keys()
            .into_iter()
            .map(|k| {
                let v = p.value_of(&k).map_err(model_error)?;
                Ok((
                    k,
                    v.map_or_else(|| Ok(py.None().into_bound(py)), |v| to_py(py, &v))?,
                ))
            })
            .collect()
    }

    /// The keys' values as a dict.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (k, v) in self.items(py)? {
            d.set_item(k, v)?;
        }
        Ok(d)
    }

    fn __getitem__<'py>(&self, py: Python<'py>, key: &str) -> PyResult<Bound<'py, PyAny>> {
        match self.get().value_of(key).map_err(model_error)? {
            Some(v) => to_py(py, &v),
            None => Ok(py.None().into_bound(py)),
        }
    }

    /// Sets one key (None removes an optional one); the whole preset is validated at once and
    /// left unchanged on an error.
    fn __setitem__(&self, key: String, value: Bound<'_, PyAny>) -> PyResult<()> {
        let changes = self.changes(&[(key, value)])?;
        let next = self.get().with_keys(&changes).map_err(model_error)?;
        self.replace(next);
        Ok(())
    }

    fn __delitem__(&self, key: String) -> PyResult<()> {
        self.get().value_of(&key).map_err(model_error)?;
        let next = self.get().with_keys(&[(key, None)]).map_err(model_error)?;
        self.replace(next);
        Ok(())
    }

    fn __contains__(&self, key: &str) -> bool {
        self.get().value_of(key).is_ok_and(|v| v.is_some())
    }

    fn __len__(&self) -> usize {
        self.get().keys().len()
    }

    fn __iter__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        pyo3::types::PyList::new(py, self.keys())?
            .into_any()
            .try_iter()
            .map(Bound::into_any)
    }

    /// Sets several keys together (those that must change at once, such as
    /// `actuator.element_lengths_m` and its MFC flags), validated as a whole.
    #[pyo3(signature = (values=None, **more))]
    fn update(
        &self,
        values: Option<Bound<'_, PyDict>>,
        more: Option<Bound<'_, PyDict>>,
    ) -> PyResult<()> {
        let mut pairs = Vec::new();
        for d in [values, more].into_iter().flatten() {
            for (k, v) in d.iter() {
                let key: String = k
                    .extract()
                    .map_err(|_| PyKeyError::new_err("preset keys are text: 'table.key'"))?;
                pairs.push((key, v));
            }
        }
        let changes = self.changes(&pairs)?;
        let next = self.get().with_keys(&changes).map_err(model_error)?;
        self.replace(next);
        Ok(())
    }

    /// An independent copy.
    fn copy(&self) -> Self {
        Self::of(self.get())
    }

    fn __copy__(&self) -> Self {
        self.copy()
    }

    fn __deepcopy__(&self, _memo: Bound<'_, PyAny>) -> Self {
        self.copy()
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<Preset>()
            .is_ok_and(|o| o.get().get() == self.get())
    }

    /// Pickled as its TOML text.
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let class: Bound<'py, PyType> = py.get_type::<Preset>();
        let from_toml = class.getattr("from_toml")?;
        let args = PyTuple::new(py, [slf.get().to_toml()])?;
        Ok((from_toml, args))
    }

    fn __repr__(&self) -> String {
        let p = self.get();
        format!(
            "Preset(counterweight {} g, CFC E = {} GPa, {} V at {} Hz × {} cycles, {} cells)",
            p.flap.counterweight_mass_kg * 1e3,
            p.actuator.passive_youngs_modulus_pa * 1e-9,
            p.excitation.voltage_amplitude_v,
            p.excitation.frequency_hz,
            p.excitation.cycles,
            p.simulation.cells.name(),
        )
    }
}
