//! A scene as a short text: only what differs from the default demonstrator — preset keys,
//! the open lesson step, the camera — as `key=value` pairs joined by `;`, with the preset's own
//! dotted key names (language-independent) and TOML values:
//!
//! `flap.counterweight_mass_kg=0.056;excitation.frequency_hz=3;lesson=4;camera=perspective`
//!
//! Short enough for a slide or a chat message; the default scene is the empty text. What
//! `gui --scene`, `simulate --scene`, `render --scene` and the window's Copy/Paste scene use.

use super::load::{ModelError, Override};
use super::params::Preset;

/// Keys of a scene that are not preset keys.
const LESSON: &str = "lesson";
/// Lesson steps a scene may open (the lessons' count, kept here: the model layer knows no lessons).
pub const LESSON_STEPS: usize = 6;
const CAMERA: &str = "camera";
/// The cameras a scene may name.
pub const CAMERAS: [&str; 2] = ["front", "perspective"];
/// Longest scene text read, bytes.
pub const MAX_SCENE_BYTES: usize = 16 * 1024;

/// A scene: the preset keys that differ from the default demonstrator, the lesson step and
/// the camera (None: the defaults).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scene {
    /// Preset keys and their values, sorted by key.
    pub keys: Vec<(String, toml::Value)>,
    /// The open lesson step, 1 … 6.
    pub lesson: Option<usize>,
    /// `front` or `perspective`.
    pub camera: Option<String>,
}

/// Why a scene text cannot be read.
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    /// Longer than a scene can be: (bytes given, most allowed).
    #[error("scene: {0} bytes, more than a scene has ({1})")]
    TooLong(usize, usize),
    /// A part that is not `key=value`.
    #[error("scene: '{0}': expected key=value")]
    NotKeyValue(String),
    /// A key given twice.
    #[error("scene: {0} is given twice")]
    Twice(String),
    /// A lesson step outside 1 … 6 (as given).
    #[error("scene: lesson={0}: allowed 1 … 6")]
    Lesson(String),
    /// A camera the scene does not know (as given).
    #[error("scene: camera={0}: allowed {cameras}", cameras = CAMERAS.join(", "))]
    Camera(String),
    /// Its preset keys do not make a valid preset.
    #[error("scene: {0}")]
    Preset(#[from] ModelError),
}

/// A value as the scene text writes it: TOML's own text (numbers in their shortest
/// round-trip form), strings without quotes where they read back as the same string.
fn value_text(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) if parse_value(s) == *v && !s.contains(';') => s.clone(),
        other => other.to_string(),
    }
}

fn parse_value(raw: &str) -> toml::Value {
    format!("v = {raw}")
        .parse::<toml::Table>()
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| toml::Value::String(raw.to_string()))
}

impl Scene {
    /// The scene of `preset` (against the default demonstrator) with a lesson and camera.
    pub fn of(preset: &Preset, lesson: Option<usize>, camera: Option<&str>) -> Self {
        // The window asks every frame: the default's values are read once.
        static DEFAULT: std::sync::OnceLock<std::collections::BTreeMap<String, toml::Value>> =
            std::sync::OnceLock::new();
        let default = DEFAULT.get_or_init(|| Preset::demonstrator().values());
        // Keys the preset sets with another value than the default's (sorted by key); a key
        // only the default sets is an optional one this preset left out.
        let keys = preset
            .values()
            .into_iter()
            .filter(|(k, v)| default.get(k) != Some(v))
            .collect();
        Self {
            keys,
            lesson,
            camera: camera.filter(|c| *c != CAMERAS[0]).map(String::from),
        }
    }

    /// The scene's text (empty for the default scene).
    pub fn to_text(&self) -> String {
        let mut parts: Vec<String> = self
            .keys
            .iter()
            .map(|(k, v)| format!("{k}={}", value_text(v)))
            .collect();
        if let Some(n) = self.lesson {
            parts.push(format!("{LESSON}={n}"));
        }
        if let Some(c) = &self.camera {
            parts.push(format!("{CAMERA}={c}"));
        }
        parts.join(";")
    }

    /// The title line of a spreadsheet CSV of `what` ("run", "frequency response"): acmlab's
    /// version and this scene.
    pub fn title(&self, what: &str) -> String {
        let text = self.to_text();
        format!(
            "acmlab {} {what}; scene: {}",
            env!("CARGO_PKG_VERSION"),
            if text.is_empty() {
                "the default demonstrator"
            } else {
                &text
            }
        )
    }

    /// Reads a scene text; an unknown key, a lesson outside 1 … 6, an unknown camera or values
    /// that do not make a valid preset are refused in one line.
    pub fn parse(text_in: &str) -> Result<Self, SceneError> {
        if text_in.len() > MAX_SCENE_BYTES {
            return Err(SceneError::TooLong(text_in.len(), MAX_SCENE_BYTES));
        }
        let mut scene = Scene::default();
        let mut seen = std::collections::BTreeSet::new();
        for part in text_in.split(';').map(str::trim).filter(|p| !p.is_empty()) {
            let (key, raw) = part
                .split_once('=')
                .ok_or_else(|| SceneError::NotKeyValue(part.to_string()))?;
            let (key, raw) = (key.trim(), raw.trim());
            if !seen.insert(key.to_string()) {
                return Err(SceneError::Twice(key.to_string()));
            }
            match key {
                LESSON => {
                    let n = raw
                        .parse::<usize>()
                        .ok()
                        .filter(|n| (1..=LESSON_STEPS).contains(n))
                        .ok_or_else(|| SceneError::Lesson(raw.to_string()))?;
                    scene.lesson = Some(n);
                }
                CAMERA => {
                    if !CAMERAS.contains(&raw) {
                        return Err(SceneError::Camera(raw.to_string()));
                    }
                    scene.camera = (raw != CAMERAS[0]).then(|| raw.to_string());
                }
                _ => scene.keys.push((key.to_string(), parse_value(raw))),
            }
        }
        scene.keys.sort_by(|a, b| a.0.cmp(&b.0));
        // The keys must make a preset: unknown keys and out-of-range values are refused here.
        scene.preset()?;
        Ok(scene)
    }

    /// The preset keys as typed overrides (to apply after a preset file and `--set`).
    pub fn overrides(&self) -> Vec<Override> {
        self.keys
            .iter()
            .map(|(k, v)| Override {
                key: k.clone(),
                value: v.clone(),
            })
            .collect()
    }

    /// The default demonstrator with the scene's keys, validated.
    pub fn preset(&self) -> Result<Preset, ModelError> {
        let changes: Vec<super::keys::KeyChange> = self
            .keys
            .iter()
            .map(|(k, v)| (k.clone(), Some(v.clone())))
            .collect();
        Preset::demonstrator().with_keys(&changes)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_scene_is_empty_and_a_scene_reads_back() {
        let d = Preset::demonstrator();
        assert_eq!(Scene::of(&d, None, Some("front")).to_text(), "");
        assert_eq!(Scene::parse("").expect("empty"), Scene::default());
        let mut p = d.clone();
        p.flap.counterweight_mass_kg = 0.056;
        p.excitation.frequency_hz = 3.0;
        p.excitation.waveform = crate::model::Waveform::Step;
        let scene = Scene::of(&p, Some(4), Some("perspective"));
        let t = scene.to_text();
        assert_eq!(
            t,
            "excitation.frequency_hz=3.0;excitation.waveform=step;flap.counterweight_mass_kg=0.056;lesson=4;camera=perspective"
        );
        let back = Scene::parse(&t).expect("reads back");
        assert_eq!(back, scene);
        assert_eq!(back.preset().expect("valid"), p);
        for bad in [
            "flap.counterweight_masss_kg=1",
            "lesson=7",
            "camera=top",
            "nonsense",
            "flap.counterweight_mass_kg=-1",
            "lesson=1;lesson=2",
        ] {
            let e = Scene::parse(bad).expect_err(bad).to_string();
            assert!(e.starts_with("scene: ") && !e.contains('\n'), "{bad}: {e}");
        }
    }
}
