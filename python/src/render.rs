//! `render`: one frame of a run at a simulated time, drawn by the library's still renderer;
//! handed over as PNG bytes and as an H×W×4 uint8 array.

use acmlab::render::CameraPreset;
use acmlab::still::{StillError, StillView, render_still};
use acmlab::view::{LayerColoring, Overlays};
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};

use crate::base::Base;
use crate::detached;
use crate::errors::{Kind, error};
use crate::preset::{Preset, preset_or_default};
use crate::simulate::run_error;

/// Renders `preset` (with the shared keyword arguments) at `time` s; returns
/// `{png, rgba, width, height, flap_deg, adapter}`.
#[pyfunction]
#[pyo3(signature = (time, preset=None, base=None, width=1280, height=720, camera="front", msaa=4, springs=false, coloring="material", trace=false, exaggeration=1.0, hud=true))]
#[allow(clippy::too_many_arguments)]
pub fn render<'py>(
    py: Python<'py>,
    time: f64,
    preset: Option<&Bound<'py, Preset>>,
    base: Option<&Bound<'py, PyDict>>,
    width: u32,
    height: u32,
    camera: &str,
    msaa: u32,
    springs: bool,
    coloring: &str,
    trace: bool,
    exaggeration: f32,
    hud: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let bad = |m: String| error(Kind::Preset, m);
    if !(time.is_finite() && (0.0..=3600.0).contains(&time)) {
        return Err(bad(format!("time = {time}: must be within 0 … 3600 s")));
    }
    let camera: CameraPreset = camera
        .parse()
        .map_err(|e: String| bad(format!("camera = {camera:?}: {e}")))?;
    let layer_coloring = match coloring {
        "material" => LayerColoring::Material,
        "voltage" => LayerColoring::Voltage,
        "strain" => LayerColoring::Strain,
        other => {
            return Err(bad(format!(
                "coloring = {other:?}: allowed material, voltage, strain"
            )));
        }
    };
    let view = StillView {
        width,
        height,
        camera,
        msaa,
        overlays: Overlays {
            springs,
            layer_coloring,
            trace,
            exaggeration,
        },
        hud,
    };
    view.check(["width", "height", "msaa", "exaggeration"])
        .map_err(bad)?;
    let start = preset_or_default(preset);
    let kw = Base::extract(base, &start)?;
    let preset = kw.preset(&start)?;
    let options = kw.options(&preset);
    let still = detached::run(py, None, |watch| {
        render_still(&preset, options, time, &view, Some(&watch.cancel))
    })?
    .map_err(|e| match e {
        StillError::Run(e) => run_error(e),
        StillError::Render(m) => error(Kind::Render, m),
    })?;
    let (w, h) = still.image.dimensions();
    let png =
        acmlab::view::frame_sinks::png_bytes(&still.image).map_err(|e| error(Kind::Render, e))?;
    let rgba =
        PyArray1::from_vec(py, still.image.into_raw()).reshape([h as usize, w as usize, 4])?;
    let dict = PyDict::new(py);
    dict.set_item("png", PyBytes::new(py, &png))?;
    dict.set_item("rgba", rgba)?;
    dict.set_item("width", w)?;
    dict.set_item("height", h)?;
    dict.set_item("flap_deg", still.flap_deg)?;
    dict.set_item("adapter", still.adapter)?;
    dict.set_item("time_step_s", still.time_step_s)?;
    Ok(dict)
}
