//! The window's two looks — the engineer's light theme and a high-contrast projector theme
//! with larger type and thicker lines — and the zoom (Ctrl +/−/0), both kept across restarts
//! in a small settings file. Every text colour of both looks reads at a WCAG contrast ratio of
//! at least 4.5 against every background it is drawn on ([`text_pairs`]).

use std::path::{Path, PathBuf};

use egui::{Color32, FontId, Stroke, TextStyle, Visuals};

/// The window's look.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Look {
    /// The light theme at normal size.
    #[default]
    Standard,
    /// High contrast, type 1.3 × larger, lines twice as thick: for a projector in a lit room.
    Projector,
}

/// Type size of the projector look against the standard one.
pub const PROJECTOR_TEXT_SCALE: f32 = 1.3;
/// Line width of the projector look against the standard one.
pub const PROJECTOR_STROKE_SCALE: f32 = 2.0;
/// The least WCAG contrast ratio of a text against its background (AA for normal text).
pub const MIN_CONTRAST: f32 = 4.5;

/// The visuals of a look: egui's light theme with its weak and disabled texts darkened to
/// AA contrast; the projector's with black text, white panels and strong strokes.
pub fn visuals(look: Look) -> Visuals {
    let mut v = Visuals::light();
    // egui's light theme draws links at 2.8 : 1 on the panels, warnings at 2.8 and errors at
    // 3.8; texts a little darker besides.
    v.weak_text_color = Some(Color32::from_gray(85));
    v.widgets.noninteractive.fg_stroke.color = Color32::from_gray(40);
    v.widgets.inactive.fg_stroke.color = Color32::from_gray(30);
    v.hyperlink_color = Color32::from_rgb(0, 80, 180);
    v.warn_fg_color = Color32::from_rgb(150, 70, 0);
    v.error_fg_color = Color32::from_rgb(180, 0, 0);
    if look == Look::Projector {
        v.panel_fill = Color32::WHITE;
        v.window_fill = Color32::WHITE;
        v.faint_bg_color = Color32::from_gray(238);
        v.extreme_bg_color = Color32::WHITE;
        v.weak_text_color = Some(Color32::from_gray(60));
        v.override_text_color = Some(Color32::BLACK);
        v.hyperlink_color = Color32::from_rgb(0, 50, 150);
        v.warn_fg_color = Color32::from_rgb(120, 50, 0);
        v.error_fg_color = Color32::from_rgb(160, 0, 0);
        v.selection.bg_fill = Color32::from_rgb(0, 70, 170);
        v.selection.stroke = Stroke::new(2.0, Color32::WHITE);
        for w in [
            &mut v.widgets.noninteractive,
            &mut v.widgets.inactive,
            &mut v.widgets.hovered,
            &mut v.widgets.active,
            &mut v.widgets.open,
        ] {
            w.fg_stroke = Stroke::new(w.fg_stroke.width * PROJECTOR_STROKE_SCALE, Color32::BLACK);
            w.bg_stroke = Stroke::new(
                (w.bg_stroke.width * PROJECTOR_STROKE_SCALE).max(1.0),
                Color32::from_gray(40),
            );
        }
        v.widgets.inactive.weak_bg_fill = Color32::from_gray(225);
        v.widgets.inactive.bg_fill = Color32::from_gray(225);
        v.widgets.hovered.weak_bg_fill = Color32::from_gray(205);
        v.widgets.hovered.bg_fill = Color32::from_gray(205);
        v.widgets.active.weak_bg_fill = Color32::from_gray(185);
        v.widgets.active.bg_fill = Color32::from_gray(185);
    }
    v
}

/// Applies `look` to the whole window: its visuals and, for the projector, larger type.
pub fn apply(ctx: &egui::Context, look: Look) {
    let base = egui::Style::default();
    ctx.all_styles_mut(|style| {
        style.visuals = visuals(look);
        style.text_styles = text_styles(&base, look);
    });
}

/// The text styles of `look`: the default sizes, × [`PROJECTOR_TEXT_SCALE`] for the projector.
pub fn text_styles(
    base: &egui::Style,
    look: Look,
) -> std::collections::BTreeMap<TextStyle, FontId> {
    let scale = match look {
        Look::Standard => 1.0,
        Look::Projector => PROJECTOR_TEXT_SCALE,
    };
    base.text_styles
        .iter()
        .map(|(style, font)| {
            (
                style.clone(),
                FontId::new(font.size * scale, font.family.clone()),
            )
        })
        .collect()
}

/// `top` (premultiplied, as egui keeps colours) drawn over the opaque `under`.
pub fn over(top: Color32, under: Color32) -> Color32 {
    let keep = 1.0 - f32::from(top.a()) / 255.0;
    let mix = |t: u8, u: u8| {
        (f32::from(t) + keep * f32::from(u))
            .round()
            .clamp(0.0, 255.0) as u8
    };
    Color32::from_rgb(
        mix(top.r(), under.r()),
        mix(top.g(), under.g()),
        mix(top.b(), under.b()),
    )
}

/// Every (what, text colour, background) pair of a look's visuals that the window draws,
/// each background as it shows over the panels (egui's striped-row colour is a translucent
/// overlay).
pub fn text_pairs(v: &Visuals) -> Vec<(&'static str, Color32, Color32)> {
    let mut pairs = raw_text_pairs(v);
    for (_, _, bg) in &mut pairs {
        *bg = over(*bg, v.panel_fill);
    }
    pairs
}

fn raw_text_pairs(v: &Visuals) -> Vec<(&'static str, Color32, Color32)> {
    let text = v.text_color();
    let weak = v.weak_text_color();
    let mut pairs = vec![
        ("text on the panels", text, v.panel_fill),
        ("text on a window", text, v.window_fill),
        ("text in a text field", text, v.extreme_bg_color),
        ("text on a striped row", text, v.faint_bg_color),
        ("weak text on the panels", weak, v.panel_fill),
        ("weak text on a striped row", weak, v.faint_bg_color),
        ("a link on the panels", v.hyperlink_color, v.panel_fill),
        ("a warning on the panels", v.warn_fg_color, v.panel_fill),
        ("an error on the panels", v.error_fg_color, v.panel_fill),
        (
            "selected text",
            v.selection.stroke.color,
            v.selection.bg_fill,
        ),
    ];
    for (what, w) in [
        ("a button's label", &v.widgets.inactive),
        ("a hovered button's label", &v.widgets.hovered),
        ("a pressed button's label", &v.widgets.active),
    ] {
        let label = v.override_text_color.unwrap_or(w.fg_stroke.color);
        pairs.push((what, label, w.weak_bg_fill));
        pairs.push((what, label, w.bg_fill));
    }
    pairs
}

/// The WCAG 2 contrast ratio of two colours (1 … 21).
pub fn contrast_ratio(a: Color32, b: Color32) -> f32 {
    let (la, lb) = (relative_luminance(a), relative_luminance(b));
    (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
}

/// The WCAG 2 relative luminance of an sRGB colour (alpha ignored).
pub fn relative_luminance(c: Color32) -> f32 {
    let lin = |u: u8| {
        let s = f32::from(u) / 255.0;
        if s <= 0.040_45 {
            s / 12.92
        } else {
            ((s + 0.055) / 1.055).powf(2.4)
        }
    };
    0.2126 * lin(c.r()) + 0.7152 * lin(c.g()) + 0.0722 * lin(c.b())
}

/// The window's settings kept across restarts.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct WindowSettings {
    /// The look.
    pub look: Look,
    /// The zoom factor (Ctrl +/−/0), 0.5 … 3.
    pub zoom: f32,
}

impl Default for WindowSettings {
    fn default() -> Self {
        Self {
            look: Look::Standard,
            zoom: 1.0,
        }
    }
}

/// Allowed zoom factors.
pub const ZOOM_RANGE: std::ops::RangeInclusive<f32> = 0.5..=3.0;

impl WindowSettings {
    /// Where the settings live: `$ACMLAB_CONFIG_DIR`, else `$XDG_CONFIG_HOME/acmlab`, else
    /// `~/.config/acmlab`; `window.toml` there (None without a home).
    pub fn default_path() -> Option<PathBuf> {
        let dir = std::env::var_os("ACMLAB_CONFIG_DIR")
            .map(PathBuf::from)
            .or_else(|| {
                std::env::var_os("XDG_CONFIG_HOME").map(|d| PathBuf::from(d).join("acmlab"))
            })
            .or_else(|| {
                std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".config/acmlab"))
            })?;
        Some(dir.join("window.toml"))
    }

    /// The settings in `path`; the defaults if there is none or it cannot be read (a broken
    /// file must not keep the window from opening), a zoom outside [`ZOOM_RANGE`] clamped.
    pub fn load(path: &Path) -> Self {
        let s: Self = std::fs::read_to_string(path)
            .ok()
            .and_then(|t| toml::from_str(&t).ok())
            .unwrap_or_default();
        Self {
            zoom: if s.zoom.is_finite() {
                s.zoom.clamp(*ZOOM_RANGE.start(), *ZOOM_RANGE.end())
            } else {
                1.0
            },
            ..s
        }
    }

    /// Writes the settings to `path` atomically, creating its folder.
    pub fn save(&self, path: &Path) -> Result<(), String> {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        let text = toml::to_string(self).map_err(|e| e.to_string())?;
        crate::io::AtomicFile::create(path)
            .and_then(|f| f.write_all_and_commit(text.as_bytes()))
            .map_err(|e| e.to_string())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_text_of_both_looks_reads_at_a_contrast_of_at_least_4_5() {
        for look in [Look::Standard, Look::Projector] {
            for (what, fg, bg) in text_pairs(&visuals(look)) {
                let r = contrast_ratio(fg, bg);
                assert!(
                    r >= MIN_CONTRAST,
                    "{look:?}: {what}: {fg:?} on {bg:?} is {r:.2} : 1"
                );
            }
        }
    }

    #[test]
    fn eguis_own_light_theme_does_not_pass_which_is_why_it_is_darkened() {
        let (what, fg, bg) = text_pairs(&Visuals::light())
            .into_iter()
            .min_by(|a, b| contrast_ratio(a.1, a.2).total_cmp(&contrast_ratio(b.1, b.2)))
            .expect("pairs");
        let r = contrast_ratio(fg, bg);
        // Its links (2.77 : 1), warnings (2.79) and errors (3.76) on the panels.
        assert!(r < MIN_CONTRAST, "{what}: {r:.2}");
    }

    #[test]
    fn the_contrast_ratio_is_wcags() {
        assert!((contrast_ratio(Color32::BLACK, Color32::WHITE) - 21.0).abs() < 1e-3);
        assert!((contrast_ratio(Color32::WHITE, Color32::WHITE) - 1.0).abs() < 1e-6);
        // WCAG's own example: #777 on white is 4.48 : 1, just below AA.
        let r = contrast_ratio(Color32::from_gray(0x77), Color32::WHITE);
        assert!((r - 4.48).abs() < 0.01, "{r}");
    }

    #[test]
    fn the_projector_has_larger_type_and_thicker_lines() {
        let base = egui::Style::default();
        let (s, p) = (
            text_styles(&base, Look::Standard),
            text_styles(&base, Look::Projector),
        );
        let body = |m: &std::collections::BTreeMap<TextStyle, FontId>| m[&TextStyle::Body].size;
        assert!((body(&p) / body(&s) - PROJECTOR_TEXT_SCALE).abs() < 1e-6);
        let (vs, vp) = (visuals(Look::Standard), visuals(Look::Projector));
        assert!(vp.widgets.inactive.fg_stroke.width >= 2.0 * vs.widgets.inactive.fg_stroke.width);
        assert!(contrast_ratio(vp.text_color(), vp.panel_fill) > 15.0);
    }

    #[test]
    fn settings_round_trip_and_a_broken_file_gives_the_defaults() {
        let dir = tempfile::tempdir().expect("tmp");
        let path = dir.path().join("sub/window.toml");
        let s = WindowSettings {
            look: Look::Projector,
            zoom: 1.5,
        };
        s.save(&path).expect("saved");
        assert_eq!(WindowSettings::load(&path), s);
        std::fs::write(&path, "zoom = 40.0\n").expect("write");
        assert_eq!(WindowSettings::load(&path).zoom, 3.0);
        std::fs::write(&path, "look = [broken").expect("write");
        assert_eq!(WindowSettings::load(&path), WindowSettings::default());
        assert_eq!(
            WindowSettings::load(&dir.path().join("none.toml")),
            WindowSettings::default()
        );
    }
}
