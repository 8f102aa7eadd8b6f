//! The window's words in two languages: the English and German Fluent resources carry the same
//! messages with the same arguments, every message the code asks for exists, and the window
//! speaks German with decimal commas when told to.

mod common;
use std::collections::{BTreeMap, BTreeSet};

use acmlab::app::panels::controls_ui;
use acmlab::app::state::LabState;
use acmlab::i18n::{ENGLISH_FTL, GERMAN_FTL, Language, set_thread_language};
use acmlab::model::Preset;
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use fluent_syntax::ast;

/// Each message's ID and the names of the variables (`$name`) its value uses.
fn messages(ftl: &str) -> BTreeMap<String, BTreeSet<String>> {
    let resource = fluent_syntax::parser::parse(ftl).unwrap_or_else(|(_, errors)| {
        panic!("the resource does not parse: {errors:?}");
    });
    fn variables(pattern: &ast::Pattern<&str>, out: &mut BTreeSet<String>) {
        for element in &pattern.elements {
            if let ast::PatternElement::Placeable { expression } = element {
                expression_variables(expression, out);
            }
        }
    }
    fn expression_variables(e: &ast::Expression<&str>, out: &mut BTreeSet<String>) {
        match e {
            ast::Expression::Inline(i) => inline_variables(i, out),
            ast::Expression::Select { selector, variants } => {
                inline_variables(selector, out);
                for v in variants {
                    variables(&v.value, out);
                }
            }
        }
    }
    fn inline_variables(i: &ast::InlineExpression<&str>, out: &mut BTreeSet<String>) {
        match i {
            ast::InlineExpression::VariableReference { id } => {
                out.insert(id.name.to_string());
            }
            ast::InlineExpression::Placeable { expression } => {
                expression_variables(expression, out)
            }
            _ => {}
        }
    }
    let mut out = BTreeMap::new();
    for entry in resource.body {
        if let ast::Entry::Message(m) = entry {
            let mut vars = BTreeSet::new();
            if let Some(p) = &m.value {
                variables(p, &mut vars);
            }
            assert!(
                out.insert(m.id.name.to_string(), vars).is_none(),
                "message {} twice",
                m.id.name
            );
        }
    }
    out
}

#[test]
fn english_and_german_have_the_same_messages_with_the_same_arguments() {
    let en = messages(ENGLISH_FTL);
    let de = messages(GERMAN_FTL);
    assert!(en.len() > 100, "only {} English messages", en.len());
    let only_en: Vec<_> = en.keys().filter(|k| !de.contains_key(*k)).collect();
    let only_de: Vec<_> = de.keys().filter(|k| !en.contains_key(*k)).collect();
    assert!(
        only_en.is_empty() && only_de.is_empty(),
        "only English: {only_en:?}; only German: {only_de:?}"
    );
    let differ: Vec<_> = en
        .iter()
        .filter(|(k, v)| de.get(*k) != Some(v))
        .map(|(k, v)| format!("{k}: en {v:?}, de {:?}", de[k]))
        .collect();
    assert!(differ.is_empty(), "arguments differ: {differ:#?}");
}

/// The message IDs the code asks for: the literal first argument of every `tr(` and
/// `tr_args(` call in `src/`, and the signal shapes' `waveform-…`.
fn ids_in_code() -> BTreeSet<String> {
    fn walk(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
        for e in std::fs::read_dir(dir).expect("src") {
            let p = e.expect("entry").path();
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p);
            }
        }
    }
    let mut files = Vec::new();
    walk(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        &mut files,
    );
    let mut ids = BTreeSet::new();
    for f in files {
        let text = std::fs::read_to_string(&f).expect("read");
        // A literal ID: the call's first string.
        for call in ["tr(\"", "tr_args(\""] {
            for (i, _) in text.match_indices(call) {
                // Not the end of another name (`instr("…")`).
                let before = text[..i].chars().next_back().unwrap_or(' ');
                if before.is_alphanumeric() || before == '_' {
                    continue;
                }
                let tail = &text[i + call.len()..];
                if let Some(end) = tail.find('"') {
                    ids.insert(tail[..end].to_string());
                }
            }
        }
        // An ID chosen by `if` or `match`: every kebab-case string up to the call's end.
        for call in ["tr(if", "tr(match"] {
            for (i, _) in text.match_indices(call) {
                let tail = &text[i..];
                let end = tail.find("})").unwrap_or(tail.len());
                for lit in tail[..end].split('"').skip(1).step_by(2) {
                    if lit.contains('-')
                        && lit
                            .chars()
                            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-')
                    {
                        ids.insert(lit.to_string());
                    }
                }
            }
        }
    }
    for w in ["pulsating", "step", "sine", "chirp"] {
        ids.insert(format!("waveform-{w}"));
    }
    ids
}

#[test]
fn every_message_the_code_asks_for_exists() {
    let en = messages(ENGLISH_FTL);
    let ids = ids_in_code();
    assert!(ids.len() > 80, "only {} IDs found in the code", ids.len());
    let missing: Vec<_> = ids.iter().filter(|id| !en.contains_key(*id)).collect();
    assert!(
        missing.is_empty(),
        "asked for but not in en.ftl: {missing:?}"
    );
}

fn controls(language: Language) -> Harness<'static, LabState> {
    set_thread_language(Some(language));
    Harness::builder()
        .with_size(egui::vec2(420.0, 900.0))
        .build_ui_state(
            |ui, s: &mut LabState| controls_ui(ui, s),
            LabState::new(Preset::demonstrator(), false),
        )
}

#[test]
fn in_german_the_controls_have_german_labels_and_decimal_commas() {
    let mut h = controls(Language::German);
    h.run();
    h.get_by_role_and_label(Role::Slider, "Spannungsamplitude");
    h.get_by_role_and_label(Role::Slider, "Gegengewicht");
    h.get_by_label("Erregung");
    let sentence = h
        .root()
        .children_recursive()
        .filter_map(|n| n.accesskit_node().value())
        .find(|v| v.starts_with("2,000 Hz sind"))
        .expect("the regime sentence in German");
    assert!(
        sentence.contains("2,65 × die Eigenfrequenz im Start") && sentence.contains("überkritisch"),
        "{sentence}"
    );
    common::type_into(&mut h, "Erregerfrequenz, getippt (Hz)", "0,5");
    assert_eq!(
        h.state().preset.excitation.frequency_hz,
        0.5,
        "typed with a decimal comma"
    );
    set_thread_language(None);
}

#[test]
fn in_english_the_same_controls_keep_their_english_labels() {
    let mut h = controls(Language::English);
    h.run();
    h.get_by_role_and_label(Role::Slider, "voltage amplitude");
    assert!(h.query_by_label("Spannungsamplitude").is_none());
    set_thread_language(None);
}

#[test]
fn every_parameter_of_advanced_has_its_label_in_both_languages() {
    use acmlab::app::panels::params_table::{advanced_params, group_label, param_label};
    for (language, check) in [(Language::English, true), (Language::German, false)] {
        set_thread_language(Some(language));
        for (group, params) in advanced_params() {
            let g = group_label(group);
            assert!(
                !g.starts_with("param-group-"),
                "{language:?}: no name for {group}"
            );
            for p in params {
                let label = param_label(&p);
                assert!(
                    !label.starts_with("param-"),
                    "{language:?}: no label for {}",
                    p.key
                );
                if check {
                    assert_eq!(label, p.label, "the English label of {}", p.key);
                } else {
                    assert_ne!(label, p.label, "{} has no German label", p.key);
                }
            }
        }
    }
    set_thread_language(None);
}

#[test]
fn a_refused_value_is_explained_in_the_window_s_language() {
    for (language, field, expected) in [
        (
            Language::German,
            "CFK-Dicke H_p",
            "actuator.passive_thickness_m = -1: muss > 0 m sein",
        ),
        (
            Language::English,
            "CFC thickness H_p",
            "actuator.passive_thickness_m = -1: must be > 0 m",
        ),
    ] {
        set_thread_language(Some(language));
        let mut state = LabState::new(Preset::demonstrator(), false);
        state.advanced_open = true;
        let mut h = Harness::builder()
            .with_size(egui::vec2(520.0, 2400.0))
            .build_ui_state(|ui, s: &mut LabState| controls_ui(ui, s), state);
        h.run();
        common::type_into(&mut h, field, "-1");
        let shown = values_with(&h, "passive_thickness_m");
        assert!(
            shown.iter().any(|v| v == expected),
            "{language:?}: {shown:?}"
        );
    }
    set_thread_language(None);
}

#[test]
fn a_refused_frequency_and_voltage_are_explained_in_german() {
    set_thread_language(Some(Language::German));
    let mut h = controls(Language::German);
    h.run();
    common::type_into(&mut h, "Erregerfrequenz, getippt (Hz)", "0");
    common::type_into(&mut h, "Spannung, getippt (V)", "2000");
    let shown = values_with(&h, "excitation.");
    for expected in [
        "excitation.frequency_hz = 0: muss > 0 und ≤ 200 Hz sein",
        "excitation.voltage_amplitude_v = 2000: der MFC erlaubt -500 … 1500 V",
    ] {
        assert!(shown.iter().any(|v| v == expected), "{expected}: {shown:?}");
    }
    set_thread_language(None);
}

/// Every text the harness shows that contains `part`.
fn values_with(h: &Harness<'static, LabState>, part: &str) -> Vec<String> {
    h.root()
        .children_recursive()
        .filter_map(|n| n.accesskit_node().value())
        .filter(|v| v.contains(part))
        .collect()
}

/// Broken presets that between them break every structural rule.
fn structurally_broken_presets() -> Vec<Preset> {
    let base = Preset::demonstrator();
    let mut out = Vec::new();
    let mut p = base.clone();
    p.actuator.element_lengths_m.clear();
    p.actuator.element_active.clear();
    out.push(p);
    let mut p = base.clone();
    p.actuator.element_active.push(true);
    out.push(p);
    let mut p = base.clone();
    p.actuator
        .element_active
        .iter_mut()
        .for_each(|a| *a = false);
    out.push(p);
    let mut p = base.clone();
    p.analytic.override_flap_mode = true;
    p.analytic.natural_frequency_hz = None;
    out.push(p);
    let mut p = base.clone();
    p.excitation.waveform = acmlab::model::Waveform::Chirp;
    p.excitation.chirp_end_frequency_hz = None;
    out.push(p);
    for dt in [-1e-3, 0.02, 0.009] {
        let mut p = base.clone();
        p.excitation.frequency_hz = if dt == 0.009 { 10.0 } else { 1.0 };
        p.simulation.time_step_s = Some(dt);
        out.push(p);
    }
    let mut p = base.clone();
    p.simulation.active_cells = Some(99);
    out.push(p);
    let mut p = base.clone();
    p.hysteresis.operators = 0;
    p.hysteresis.creep_decades = 9;
    out.push(p);
    let mut p = base;
    p.actuator.element_active = vec![true; p.actuator.element_lengths_m.len()];
    if let Some(first) = p.actuator.element_active.get_mut(1) {
        *first = false;
    }
    p.simulation.active_cells = Some(3);
    out.push(p);
    out
}

#[test]
fn every_structural_rule_is_worded_in_german_and_in_english_as_the_command_line_says_it() {
    use acmlab::app::state::problem_text;
    let mut rules = BTreeSet::new();
    for preset in structurally_broken_presets() {
        let problems = acmlab::model::validate(&preset).expect_err("a broken preset");
        for problem in problems {
            rules.insert(
                format!("{:?}", problem.rule)
                    .split('(')
                    .next()
                    .map(str::to_string),
            );
            set_thread_language(Some(Language::English));
            let english = problem_text(&problem);
            set_thread_language(Some(Language::German));
            let german = problem_text(&problem);
            set_thread_language(None);
            assert_ne!(english, german, "{problem} is not translated");
            if !matches!(problem.rule, acmlab::model::Rule::TooCoarse(..)) {
                let allowed = english.split_once(": ").map(|(_, a)| a);
                assert_eq!(allowed, Some(problem.allowed.as_str()), "{german}");
            }
            for english_word in [" must ", " needs ", " entries", "missing", "no active"] {
                assert!(!german.contains(english_word), "{german}");
            }
        }
    }
    for rule in [
        "NoElements",
        "OnePerElement",
        "NoActiveElement",
        "FlapModeIncomplete",
        "ChirpEndMissing",
        "TooCoarse",
        "AtMost",
        "CountWithin",
        "CellsWithin",
        "ActiveRunNotContiguous",
    ] {
        assert!(
            rules.contains(&Some(rule.to_string())),
            "{rule} not broken: {rules:?}"
        );
    }
}

#[test]
fn a_refused_scene_is_explained_in_german_and_in_english_as_the_command_line_says_it() {
    use acmlab::app::scene_panel::scene_error_text;
    use acmlab::model::scene::Scene;
    let long = "x".repeat(acmlab::model::scene::MAX_SCENE_BYTES + 1);
    for text in [
        long.as_str(),
        "lesson",
        "lesson=2;lesson=3",
        "lesson=9",
        "camera=top",
        "flap.counterweight_mass_kg=-1",
    ] {
        let error = Scene::parse(text).expect_err(text);
        set_thread_language(Some(Language::English));
        let english = scene_error_text(&error);
        set_thread_language(Some(Language::German));
        let german = scene_error_text(&error);
        set_thread_language(None);
        assert_eq!(english, error.to_string(), "{text}");
        assert_ne!(english, german, "{text}");
        for english_word in ["expected", "given twice", "allowed", "must", "more than"] {
            assert!(!german.contains(english_word), "{german}");
        }
    }
}

/// Every character of every message's text (English and German) is in the window's fonts:
/// egui draws a missing one as a box (the hysteresis panel's "→" once showed as one).
#[test]
fn every_character_of_every_message_has_a_glyph_in_the_window_s_fonts() {
    let ctx = egui::Context::default();
    ctx.run_pass(egui::RawInput::default(), |_| {})
        .textures_delta
        .clear();
    let font = egui::FontId::proportional(14.0);
    let mut missing = Vec::new();
    for (language, ftl) in [("en", ENGLISH_FTL), ("de", GERMAN_FTL)] {
        let resource = fluent_syntax::parser::parse(ftl).unwrap_or_else(|(_, e)| panic!("{e:?}"));
        for entry in resource.body {
            let ast::Entry::Message(m) = entry else {
                continue;
            };
            // Written into the teacher's Markdown guide, not drawn by egui.
            if m.id.name == "guide-this-mechanism-mark" {
                continue;
            }
            let Some(value) = m.value else { continue };
            for element in &value.elements {
                if let ast::PatternElement::TextElement { value } = element {
                    for c in value.chars().filter(|c| !c.is_whitespace()) {
                        if !ctx.fonts_mut(|f| f.has_glyph(&font, c)) {
                            missing.push(format!(
                                "{language} {}: {c:?} (U+{:04X})",
                                m.id.name, c as u32
                            ));
                        }
                    }
                }
            }
        }
    }
    // And the window's own literals (units, symbols) in src/app.
    let mut stack = vec![std::path::PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/src/app"
    ))];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).expect("src/app") {
            let path = entry.expect("an entry").path();
            if path.is_dir() {
                stack.push(path);
                continue;
            }
            let text = std::fs::read_to_string(&path).expect("a source file");
            for (n, line) in text.lines().enumerate() {
                if line.trim_start().starts_with("//") {
                    continue;
                }
                for literal in line.split('"').skip(1).step_by(2) {
                    for c in literal.chars().filter(|c| !c.is_ascii()) {
                        if !ctx.fonts_mut(|f| f.has_glyph(&font, c)) {
                            missing.push(format!(
                                "{}:{}: {c:?} (U+{:04X})",
                                path.display(),
                                n + 1,
                                c as u32
                            ));
                        }
                    }
                }
            }
        }
    }
    assert!(missing.is_empty(), "no glyph for:\n{}", missing.join("\n"));
}
