//! The "Scene (share as text)" section: the current scene as a short text (only what differs
//! from the default demonstrator, [`crate::model::scene`]), Copy to the clipboard, and Paste to
//! apply a scene typed or pasted into the field.

use crate::i18n::{tr, tr_args};
use crate::model::ModelError;
use crate::model::scene::{Scene, SceneError};
use crate::render::{Camera, CameraPreset};

use super::lessons_panel::LessonsPanel;
use super::state::{LabState, problem_text};

/// The scene text typed or pasted, and why the last one could not be applied.
#[derive(Default)]
pub struct ScenePanel {
    text: String,
    error: Option<String>,
}

impl ScenePanel {
    /// The scene as text: what differs from the default demonstrator (preset keys, the open
    /// lesson step, the camera); Copy puts it on the clipboard, Paste applies the field's text.
    pub fn ui(&mut self, ui: &mut egui::Ui, state: &mut LabState, lessons: &mut LessonsPanel) {
        let camera = match state.camera.projection {
            crate::render::camera::Projection::Perspective => "perspective",
            crate::render::camera::Projection::Orthographic => "front",
        };
        let current = Scene::of(&state.preset, lessons.current, Some(camera)).to_text();
        ui.horizontal(|ui| {
            if ui
                .button(tr("scene-copy"))
                .on_hover_text(tr("scene-copy-hover"))
                .clicked()
            {
                ui.ctx().copy_text(current.clone());
                self.text = current.clone();
            }
            if ui
                .button(tr("scene-paste"))
                .on_hover_text(tr("scene-paste-hover"))
                .clicked()
            {
                match Scene::parse(&self.text)
                    .map_err(|e| scene_error_text(&e))
                    .and_then(|scene| {
                        let preset = scene
                            .preset()
                            .map_err(|e| scene_error_text(&SceneError::Preset(e)))?;
                        state.apply(|p| *p = preset)?;
                        match scene.lesson {
                            Some(n) => lessons.show(n, state),
                            None => lessons.current = None,
                        }
                        let preset_camera = if scene.camera.as_deref() == Some("perspective") {
                            CameraPreset::Perspective
                        } else {
                            CameraPreset::Front
                        };
                        state.camera = Camera::preset(preset_camera);
                        state.framing.request();
                        Ok(())
                    }) {
                    Ok(()) => self.error = None,
                    Err(e) => self.error = Some(e),
                }
            }
        });
        let field = ui.add(
            egui::TextEdit::singleline(&mut self.text)
                .hint_text(tr("scene-hint"))
                .desired_width(f32::INFINITY),
        );
        field.on_hover_text(tr_args(
            "scene-example-hover",
            &[(
                "example",
                "flap.counterweight_mass_kg=0.056;excitation.frequency_hz=3;lesson=4".into(),
            )],
        ));
        ui.label(
            egui::RichText::new(if current.is_empty() {
                tr("scene-default")
            } else {
                tr_args("scene-now", &[("scene", current.clone())])
            })
            .small()
            .weak(),
        );
        if let Some(e) = &self.error {
            ui.label(
                egui::RichText::new(e)
                    .small()
                    .color(egui::Color32::from_rgb(230, 80, 70)),
            );
        }
    }
}

/// Why a pasted scene was refused, in the window's language (a TOML reader's or schema's
/// message keeps its English wording).
pub fn scene_error_text(e: &SceneError) -> String {
    let one = |id: &str, what: &str| tr_args(id, &[("what", what.to_string())]);
    match e {
        SceneError::TooLong(given, most) => tr_args(
            "scene-error-too-long",
            &[("bytes", given.to_string()), ("most", most.to_string())],
        ),
        SceneError::NotKeyValue(part) => one("scene-error-not-key-value", part),
        SceneError::Twice(key) => one("scene-error-twice", key),
        SceneError::Lesson(raw) => one("scene-error-lesson", raw),
        SceneError::Camera(raw) => tr_args(
            "scene-error-camera",
            &[
                ("what", raw.clone()),
                ("allowed", crate::model::scene::CAMERAS.join(", ")),
            ],
        ),
        SceneError::Preset(ModelError::Invalid(problems)) => {
            let texts: Vec<String> = problems.iter().map(problem_text).collect();
            format!("{}: {}", tr("scene-error-prefix"), texts.join("; "))
        }
        SceneError::Preset(other) => format!("{}: {other}", tr("scene-error-prefix")),
    }
}
