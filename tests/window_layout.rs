//! The whole window rendered headlessly (egui_kittest on Mesa's software Vulkan, the 3D view
//! included) at a projector's size and zoom: nothing the window writes is cut.

use acmlab::app::{GuiOptions, LabApp};
use acmlab::model::Preset;
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};

type Window = Harness<'static, Option<LabApp>>;

/// A window of `px` pixels at `zoom` (an egui point is `zoom` pixels), the 3D view on the
/// harness's own wgpu device.
fn rendered_window(px: (f32, f32), zoom: f32, options: GuiOptions) -> Window {
    let render_state = egui_kittest::wgpu::create_render_state(
        egui_kittest::wgpu::default_wgpu_setup(),
        eframe::egui_wgpu::RendererOptions::PREDICTABLE,
    );
    let for_app = render_state.clone();
    Harness::builder()
        .with_size(egui::vec2(px.0 / zoom, px.1 / zoom))
        .with_pixels_per_point(zoom)
        .renderer(egui_kittest::wgpu::WgpuTestRenderer::from_render_state(
            render_state,
        ))
        .build_ui_state(
            move |ui, app: &mut Option<LabApp>| {
                app.get_or_insert_with(|| {
                    LabApp::with_context(
                        ui.ctx(),
                        Some(&for_app),
                        Preset::demonstrator(),
                        options.clone(),
                    )
                })
                .window_ui(ui, None);
            },
            None,
        )
}

/// Lets the worker simulate and the window lay itself out (it repaints while it simulates).
fn settle(h: &mut Window) {
    for _ in 0..20 {
        std::thread::sleep(std::time::Duration::from_millis(50));
        h.run_steps(1);
    }
}

/// Every text or control reaching past the visible part of its panel (the region the window
/// names, window pixels), and past its bottom too unless the panel scrolls.
fn cut_texts(h: &Window) -> Vec<String> {
    let mut cut = Vec::new();
    for node in h.root().children_recursive() {
        let a = node.accesskit_node();
        if matches!(
            a.role(),
            Role::Pane | Role::Region | Role::GenericContainer | Role::TextRun | Role::ScrollBar
        ) || a.is_hidden()
        {
            continue;
        }
        let Some(b) = a.bounding_box() else { continue };
        let pane = std::iter::successors(a.parent(), |p| p.parent())
            .find(|p| p.role() == Role::Region && p.bounding_box().is_some());
        let Some(pane) = pane else { continue };
        let (Some(p), name) = (pane.bounding_box(), pane.label().unwrap_or_default()) else {
            continue;
        };
        // A column with a scroll bar may reach below what is visible of it: it scrolls.
        let scrolls = pane.children().any(|c| c.role() == Role::ScrollBar);
        let across = b.x0 < p.x0 - 1.0 || b.x1 > p.x1 + 1.0;
        let below = !scrolls && (b.y0 < p.y0 - 1.0 || b.y1 > p.y1 + 1.0);
        if across || below {
            cut.push(format!(
                "{:?} {:?} at x {:.0}..{:.0}, y {:.0}..{:.0} in {name} (x {:.0}..{:.0}, y {:.0}..{:.0})",
                a.role(),
                a.label().or(a.value()).unwrap_or_default(),
                b.x0,
                b.x1,
                b.y0,
                b.y1,
                p.x0,
                p.x1,
                p.y0,
                p.y1
            ));
        }
    }
    cut
}

/// The panel named `name`: its visible rectangle, window pixels.
fn pane(h: &Window, name: &str) -> egui::accesskit::Rect {
    h.root()
        .children_recursive()
        .map(|n| n.accesskit_node())
        .find(|a| a.role() == Role::Region && a.label().as_deref() == Some(name))
        .and_then(|a| a.bounding_box())
        .unwrap_or_else(|| panic!("no panel {name}"))
}

fn at_zoom_1_5_on_1280_by_720(
    look: &str,
    lesson: Option<usize>,
    language: acmlab::i18n::Language,
    picture: &str,
) {
    use acmlab::i18n::tr;
    acmlab::i18n::set_thread_language(Some(language));
    let dir = tempfile::tempdir().expect("temp dir");
    let settings = dir.path().join("window.toml");
    std::fs::write(&settings, format!("look = \"{look}\"\nzoom = 1.0\n")).expect("settings");
    let mut h = rendered_window(
        (1280.0, 720.0),
        1.5,
        GuiOptions {
            settings_file: Some(settings),
            paused: true,
            start_time_s: 5.0,
            lesson,
            predict: lesson.is_some(),
            ..Default::default()
        },
    );
    settle(&mut h);
    let view = pane(&h, &tr("region-main-view"));
    assert!(
        view.x1 - view.x0 >= 0.4 * 1280.0,
        "the 3D view keeps 40 % of the width: {view:?}"
    );
    let cut = cut_texts(&h);
    assert!(cut.is_empty(), "{look}, 3D view: cut {cut:#?}");
    // For a person to look at (the book's figure is made the same way).
    let image = h.render().expect("rendered");
    image
        .save(format!("{}/{picture}", env!("CARGO_TARGET_TMPDIR")))
        .expect("saved");
    for tab in [tr("tab-plots"), tr("tab-frequency-response")] {
        h.get_by_label(&tab).click();
        settle(&mut h);
        let cut = cut_texts(&h);
        assert!(cut.is_empty(), "{look}, {tab}: cut {cut:#?}");
    }
    acmlab::i18n::set_thread_language(None);
}

#[test]
fn at_zoom_1_5_on_1280_by_720_no_text_is_cut() {
    at_zoom_1_5_on_1280_by_720(
        "standard",
        None,
        acmlab::i18n::Language::English,
        "window-zoom-1.5.png",
    );
}

#[test]
fn the_projector_look_at_zoom_1_5_with_a_lesson_asking_cuts_no_text() {
    at_zoom_1_5_on_1280_by_720(
        "projector",
        Some(2),
        acmlab::i18n::Language::English,
        "window-projector-zoom-1.5.png",
    );
}

#[test]
fn lesson_2_in_german_on_a_projector_at_zoom_1_5_cuts_no_text() {
    at_zoom_1_5_on_1280_by_720(
        "projector",
        Some(2),
        acmlab::i18n::Language::German,
        "window-projector-de-zoom-1.5.png",
    );
}

#[test]
fn with_every_text_doubled_nothing_is_cut_at_1280_by_800() {
    acmlab::i18n::set_thread_language(Some(acmlab::i18n::Language::Pseudo));
    let dir = tempfile::tempdir().expect("temp dir");
    let mut h = rendered_window(
        (1280.0, 800.0),
        1.0,
        GuiOptions {
            settings_file: Some(dir.path().join("window.toml")),
            paused: true,
            ..Default::default()
        },
    );
    settle(&mut h);
    let cut = cut_texts(&h);
    let image = h.render().expect("rendered");
    image
        .save(format!("{}/window-pseudo.png", env!("CARGO_TARGET_TMPDIR")))
        .expect("saved");
    assert!(cut.is_empty(), "pseudo-locale: cut {cut:#?}");
    acmlab::i18n::set_thread_language(None);
}
