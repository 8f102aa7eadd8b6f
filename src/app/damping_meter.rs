//! The numerical-damping meter of the status bar: how much of the flap mode's damping is
//! numerical at the run's time step, measured on a background thread once per preset and step.

use std::sync::{Arc, Mutex};

use crate::model::Preset;
use crate::sim::SimOptions;
use crate::sim::numerical_damping::{NumericalDamping, measure};

type Shared = Arc<Mutex<Option<Result<NumericalDamping, String>>>>;

/// The meter: its key (preset and options) and the latest measurement.
#[derive(Default)]
pub struct DampingMeter {
    key: Option<(Preset, SimOptions)>,
    result: Shared,
}

impl DampingMeter {
    /// The measurement for `preset` (started on a thread when the preset or step changed;
    /// `None` while it runs).
    pub fn reading(
        &mut self,
        preset: &Preset,
        ctx: &egui::Context,
    ) -> Option<Result<NumericalDamping, String>> {
        let options = SimOptions::from_preset(preset);
        let key = (preset.clone(), options);
        if self.key.as_ref() != Some(&key) {
            self.key = Some(key);
            let result: Shared = Arc::default();
            self.result = result.clone();
            let preset = preset.clone();
            let ctx = ctx.clone();
            std::thread::spawn(move || {
                let r = measure(&preset, options).map_err(|e| e.to_string());
                if let Ok(mut slot) = result.lock() {
                    *slot = Some(r);
                }
                ctx.request_repaint();
            });
        }
        self.result.lock().ok().and_then(|r| r.clone())
    }
}
