//! Flap analogues shared by the runs of one study or fit.

use std::collections::BTreeMap;

use crate::excitation::Excitation;
use crate::model::Preset;
use crate::sim::{FlapAnalogue, SimError};

/// Most mechanisms an [`AnalogueCache`] remembers (a few kB each); beyond, it computes.
const MAX_CACHED_ANALOGUES: usize = 1024;

/// The flap analogues (statics and the modal analyses at the start and at the operating point)
/// of the mechanisms a study has met, keyed by the preset without its excitation's frequency,
/// cycles and chirp end, and by the mean voltage: points that differ only in those — a
/// frequency axis — share one instead of each computing it (≈ 1 ms of a ≈ 30 ms run). Neither
/// the statics nor the linearisation reads those keys, so a shared analogue is the one the
/// point would have computed, bit for bit.
#[derive(Clone, Debug, Default)]
pub struct AnalogueCache(std::sync::Arc<std::sync::Mutex<BTreeMap<String, FlapAnalogue>>>);

impl AnalogueCache {
    /// The analogue of `preset` under `excitation`, computed once per mechanism.
    pub fn get(&self, preset: &Preset, excitation: &Excitation) -> Result<FlapAnalogue, SimError> {
        let mut mechanism = preset.clone();
        mechanism.excitation.frequency_hz = 1.0;
        mechanism.excitation.cycles = 1;
        mechanism.excitation.chirp_end_frequency_hz = None;
        let key = format!(
            "{}\nmean voltage bits {:x}",
            mechanism.to_toml_string(),
            excitation.mean_voltage_v().to_bits()
        );
        if let Some(a) = self.0.lock().ok().and_then(|m| m.get(&key).copied()) {
            return Ok(a);
        }
        let analogue = FlapAnalogue::for_excitation(preset, excitation)?;
        if let Ok(mut m) = self.0.lock()
            && m.len() < MAX_CACHED_ANALOGUES
        {
            m.insert(key, analogue);
        }
        Ok(analogue)
    }

    /// Mechanisms remembered so far.
    pub fn len(&self) -> usize {
        self.0.lock().map_or(0, |m| m.len())
    }

    /// Whether none is remembered yet.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

#[cfg(test)]
mod tests {
    use super::AnalogueCache;
    use crate::excitation::Excitation;
    use crate::model::Preset;
    use crate::sim::FlapAnalogue;

    #[test]
    fn points_that_differ_in_frequency_share_the_analogue_they_would_have_computed() {
        let cache = AnalogueCache::default();
        let mut p = Preset::demonstrator();
        for (f, cycles) in [(0.5, 10), (2.0, 3)] {
            p.excitation.frequency_hz = f;
            p.excitation.cycles = cycles;
            let e = Excitation::from_params(&p.excitation);
            let shared = cache.get(&p, &e).expect("analogue");
            assert_eq!(
                shared,
                FlapAnalogue::for_excitation(&p, &e).expect("analogue")
            );
        }
        assert_eq!(cache.len(), 1, "one mechanism");
        // Another counterweight or voltage is another mechanism or operating point.
        p.flap.counterweight_mass_kg *= 1.1;
        let e = Excitation::from_params(&p.excitation);
        let other = cache.get(&p, &e).expect("analogue");
        assert_eq!(
            other,
            FlapAnalogue::for_excitation(&p, &e).expect("analogue")
        );
        p.excitation.voltage_amplitude_v = 500.0;
        let e = Excitation::from_params(&p.excitation);
        cache.get(&p, &e).expect("analogue");
        assert_eq!(cache.len(), 3);
    }
}
