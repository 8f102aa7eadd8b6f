//! Native file dialogs (rfd's xdg-desktop-portal backend, zenity as its fallback) on a
//! thread of their own, so the window keeps drawing while one is open. Where neither exists
//! (no desktop session, as under Xvfb) the buttons say so, and the path field and
//! drag-and-drop remain the way in.

use crate::i18n::tr;
use std::path::PathBuf;
use std::sync::mpsc::{Receiver, TryRecvError, channel};

/// What a dialog was opened for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DialogPurpose {
    /// Pick a preset TOML to load.
    LoadPreset,
    /// Choose where to save the preset.
    SavePreset,
    /// Pick a measured flap-angle CSV.
    ImportMeasured,
}

/// A dialog that is open, and its answer once the user has chosen.
#[derive(Debug, Default)]
pub struct FileDialogs {
    pending: Option<(DialogPurpose, Receiver<Option<PathBuf>>)>,
}

/// Whether a native dialog can appear: a D-Bus session (for the desktop portal) or zenity.
pub fn native_dialog_available() -> bool {
    let session_bus = std::env::var_os("DBUS_SESSION_BUS_ADDRESS").is_some_and(|v| !v.is_empty());
    let zenity = std::env::var_os("PATH")
        .is_some_and(|paths| std::env::split_paths(&paths).any(|dir| dir.join("zenity").is_file()));
    session_bus || zenity
}

/// Why the dialog buttons are disabled, for their hover text (the current language).
pub fn unavailable() -> String {
    tr("dialog-unavailable")
}

impl FileDialogs {
    /// Whether a dialog is open.
    pub fn is_open(&self) -> bool {
        self.pending.is_some()
    }

    /// Opens a dialog for `purpose` starting at `start` (its folder and file name); the answer
    /// arrives through [`Self::poll`]. `repaint` wakes the window when the user has chosen.
    pub fn open(
        &mut self,
        purpose: DialogPurpose,
        start: &std::path::Path,
        repaint: egui::Context,
    ) {
        if self.pending.is_some() {
            return;
        }
        let (tx, rx) = channel();
        let folder = start
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .map_or_else(
                || std::env::current_dir().unwrap_or_default(),
                PathBuf::from,
            );
        let name = start
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        std::thread::spawn(move || {
            let dialog = rfd::FileDialog::new().set_directory(&folder);
            let chosen = match purpose {
                DialogPurpose::LoadPreset => dialog
                    .set_title(tr("dialog-load-preset"))
                    .add_filter("acmlab preset", &["toml"])
                    .pick_file(),
                DialogPurpose::SavePreset => dialog
                    .set_title(tr("dialog-save-preset"))
                    .add_filter("acmlab preset", &["toml"])
                    .set_file_name(name)
                    .save_file(),
                DialogPurpose::ImportMeasured => dialog
                    .set_title(tr("dialog-import"))
                    .add_filter("CSV", &["csv", "txt"])
                    .pick_file(),
            };
            let _ = tx.send(chosen);
            repaint.request_repaint();
        });
        self.pending = Some((purpose, rx));
    }

    /// The answer of the open dialog, once there is one: its purpose and the path (None:
    /// cancelled, or no dialog could be shown).
    pub fn poll(&mut self) -> Option<(DialogPurpose, Option<PathBuf>)> {
        let (purpose, rx) = self.pending.as_ref()?;
        let purpose = *purpose;
        match rx.try_recv() {
            Ok(path) => {
                self.pending = None;
                Some((purpose, path))
            }
            Err(TryRecvError::Empty) => None,
            Err(TryRecvError::Disconnected) => {
                self.pending = None;
                Some((purpose, None))
            }
        }
    }
}
