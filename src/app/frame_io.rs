//! What arrives from outside the frame: dropped files, file dialogs, screenshots and their
//! shortcut; and the scripted exit of `--exit-after` (with its screenshot and report).

use super::screenshot::save_screenshot;
use super::{ExitScreenshot, LabApp};
use crate::i18n::tr_args;

impl LabApp {
    /// Files dropped onto the window, the answer of a file dialog, finished screenshots, Ctrl+P.
    pub(super) fn handle_input(&mut self, ctx: &egui::Context) {
        // Files dropped onto the window, screenshots, shortcuts.
        let (dropped, ctrl_p, ctrl_r) = ctx.input(|i| {
            (
                i.raw
                    .dropped_files
                    .iter()
                    .map(|f| f.path().to_path_buf())
                    .collect::<Vec<_>>(),
                i.modifiers.command && i.key_pressed(egui::Key::P),
                i.modifiers.command && i.key_pressed(egui::Key::R),
            )
        });
        if ctrl_r {
            self.toggle_recording();
        }
        let screenshots: Vec<std::sync::Arc<egui::ColorImage>> =
            self.screenshots.1.try_iter().collect();
        for path in dropped {
            // A CSV is a measurement to overlay; anything else is read as a preset.
            let is_csv = path
                .extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("csv") || e.eq_ignore_ascii_case("txt"));
            if is_csv {
                self.state.load_measured(&path);
            } else {
                self.state.load_preset(&path);
            }
        }
        self.state.poll_dialogs();
        for shot in screenshots {
            if self.exit_screenshot == ExitScreenshot::Requested
                && let Some(path) = self.options.screenshot.clone()
            {
                if let Err(e) = save_screenshot(&shot, Some(&path)) {
                    eprintln!("error: screenshot {}: {e}", path.display());
                }
                self.exit_screenshot = ExitScreenshot::Saved;
                continue;
            }
            self.state.message = Some(match save_screenshot(&shot, None) {
                Ok(name) => (
                    tr_args("screenshot-saved", &[("path", name.to_string())]),
                    false,
                ),
                Err(e) => (
                    tr_args("screenshot-failed", &[("reason", e.to_string())]),
                    true,
                ),
            });
        }
        if ctrl_p {
            self.request_screenshot(ctx);
        }
    }

    /// With `--exit-after`: once the time is up, takes the screenshot (if asked), prints the
    /// frame rates and budget (if asked) and closes the window.
    pub(super) fn exit_when_due(&mut self, ctx: &egui::Context) {
        let Some(limit) = self.options.quit_after_s else {
            return;
        };
        let elapsed = self.started.elapsed().as_secs_f64();
        if elapsed <= limit {
            // A paused window stays idle until then (a repaint every frame kept a core busy).
            ctx.request_repaint_after(std::time::Duration::from_secs_f64(limit - elapsed + 1e-3));
            return;
        }
        // The exit screenshot and the close take a few more frames.
        ctx.request_repaint();
        if self.options.screenshot.is_some() && self.exit_screenshot == ExitScreenshot::NotYet {
            self.exit_screenshot = ExitScreenshot::Requested;
            self.request_screenshot(ctx);
        } else if self.options.screenshot.is_none()
            || self.exit_screenshot == ExitScreenshot::Saved
            || self.started.elapsed().as_secs_f64() > limit + 5.0
        {
            if !self.closing {
                self.closing = true;
                self.report_recording();
                if self.options.report_fps {
                    for line in self.frame_rate.report() {
                        println!("{line}");
                    }
                    println!("budget: {}", self.budget.line());
                }
            }
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        }
    }
}

impl LabApp {
    /// Closes the clip being recorded, if any, and prints what was written (or why not).
    pub(super) fn report_recording(&mut self) {
        match self.finish_recording() {
            Some(Ok(line)) => println!("{line}"),
            Some(Err(e)) => eprintln!("error: {e}"),
            None => {}
        }
    }
}
