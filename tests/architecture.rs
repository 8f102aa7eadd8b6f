//! The layers of the crate, read from its source: each top-level module imports only from the
//! layers above it (`crate::` and `acmlab::` paths, grouped `use crate::{…}` too), `render`
//! knows no domain types, no module folder holds an import circle, and above `sim` only the
//! run layer builds and steps a simulation (`cli/`, the window and the Python crate call it).
//!
//! `ACMLAB_ARCH_ROOT` points the checks at another checkout (to see them fail on an old tree).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    std::env::var_os("ACMLAB_ARCH_ROOT")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")))
}

fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let mut paths: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    paths.sort();
    for path in paths {
        if path.is_dir() {
            files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The code of a file: each line without its `//` comment.
fn code_lines(text: &str) -> impl Iterator<Item = &str> {
    text.lines().map(|l| l.split("//").next().unwrap_or(""))
}

fn ident(s: &str) -> String {
    s.chars()
        .take_while(|c| c.is_alphanumeric() || *c == '_')
        .collect()
}

/// The names that follow `prefix` in `code`: `prefix::a` gives `a`, `prefix::{a, b::c}` gives
/// `a` and `b`.
fn names_after(code: &str, prefix: &str, out: &mut BTreeSet<String>) {
    let mut from = 0;
    while let Some(i) = code[from..].find(prefix).map(|i| i + from) {
        from = i + prefix.len();
        // `xcrate::`, `my_acmlab::` or the `super::` inside `super::super::` are other paths.
        let before = code[..i].chars().last();
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == ':') {
            continue;
        }
        let rest = &code[from..];
        if let Some(group) = rest.strip_prefix('{') {
            let inner = group.split('}').next().unwrap_or("");
            for part in inner.split(',') {
                let name = ident(part.trim());
                if !name.is_empty() {
                    out.insert(name);
                }
            }
        } else {
            let name = ident(rest);
            if !name.is_empty() {
                out.insert(name);
            }
        }
    }
}

/// Every top-level module a file names through `crate::` or `acmlab::`.
fn crate_refs(text: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for code in code_lines(text) {
        names_after(code, "crate::", &mut out);
        names_after(code, "acmlab::", &mut out);
    }
    out
}

/// The top-level module a source file belongs to (`sim`, `app`, …).
fn layer_of(src: &Path, file: &Path) -> String {
    let rel = file.strip_prefix(src).expect("under src");
    let first = rel.components().next().expect("component");
    first
        .as_os_str()
        .to_string_lossy()
        .trim_end_matches(".rs")
        .to_string()
}

/// The layers every layer from `sim` down may use (`named_enum`: the model's macro for the
/// enums of files and command lines).
const BELOW_SIM: [&str; 9] = [
    "named_enum",
    "model",
    "excitation",
    "control",
    "hysteresis",
    "analytic",
    "analysis",
    "io",
    "i18n",
];

fn with(base: &[&'static str], more: &[&'static str]) -> Vec<&'static str> {
    base.iter().chain(more).copied().collect()
}

fn allowed() -> BTreeMap<&'static str, Vec<&'static str>> {
    let sim = with(&BELOW_SIM, &[]);
    let view = with(&BELOW_SIM, &["sim", "render"]);
    let run = with(&BELOW_SIM, &["sim"]);
    let many = with(&BELOW_SIM, &["sim", "render", "view", "run"]);
    BTreeMap::from([
        ("model", vec!["named_enum"]),
        ("excitation", vec!["model", "named_enum"]),
        ("control", vec!["model", "excitation", "named_enum"]),
        ("hysteresis", vec![]),
        ("io", vec![]),
        ("i18n", vec![]),
        ("analytic", vec!["model", "excitation", "i18n"]),
        ("analysis", vec!["model", "excitation", "analytic", "i18n"]),
        ("sim", sim),
        ("fmu", with(&BELOW_SIM, &["sim", "run"])),
        ("render", vec![]),
        ("view", view),
        ("run", run),
        ("sweep", with(&many, &[])),
        ("study", with(&many, &[])),
        ("fit", with(&many, &["study"])),
        ("bench", with(&many, &["sweep", "study"])),
        ("lessons", with(&many, &[])),
        ("still", with(&many, &[])),
        (
            "app",
            with(&many, &["sweep", "study", "fit", "lessons", "bench"]),
        ),
    ])
}

#[test]
fn every_layer_imports_only_from_the_layers_above_it() {
    let src = root().join("src");
    let allowed = allowed();
    let mut all = Vec::new();
    files(&src, &mut all);
    let mut checked = 0;
    let mut wrong = Vec::new();
    for file in &all {
        let layer = layer_of(&src, file);
        let text = std::fs::read_to_string(file).expect("read");
        let Some(ok) = allowed.get(layer.as_str()) else {
            // lib.rs and main.rs list the modules; cli/ is the binary, above every layer.
            assert!(
                ["lib", "main", "cli"].contains(&layer.as_str()),
                "{} belongs to no layer: add `{layer}` to the architecture test",
                file.display()
            );
            continue;
        };
        for r in crate_refs(&text) {
            if r != layer && !ok.contains(&r.as_str()) && r != "self" {
                wrong.push(format!("{} (layer {layer}) imports {r}", file.display()));
            }
        }
        checked += 1;
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
    assert!(checked > 80, "only {checked} files checked");
}

/// The calls that build or step a simulation.
const STEPPING: [&str; 4] = ["Simulation::", ".step()", "run_until(", "settle_at("];

#[test]
fn above_sim_only_the_run_layer_builds_and_steps_a_simulation() {
    let root = root();
    let mut all = Vec::new();
    files(&root.join("src"), &mut all);
    files(&root.join("python/src"), &mut all);
    files(&root.join("fmu/src"), &mut all);
    files(&root.join("examples"), &mut all);
    let own = [root.join("src/sim"), root.join("src/run")];
    let mut found = Vec::new();
    let mut scanned = 0;
    for file in all.iter().filter(|f| !own.iter().any(|o| f.starts_with(o))) {
        let text = std::fs::read_to_string(file).expect("read");
        for (n, code) in code_lines(&text).enumerate() {
            for call in STEPPING.iter().filter(|c| code.contains(*c)) {
                found.push(format!("{}:{}: {call}", file.display(), n + 1));
            }
        }
        scanned += 1;
    }
    assert!(
        found.is_empty(),
        "outside src/sim and src/run, these build or step a simulation (use acmlab::run::RunRequest or run::stepper):\n{}",
        found.join("\n")
    );
    assert!(scanned > 100, "only {scanned} files scanned");
}

/// The module path of folder `dir` under `src` (`sim::simulation`).
fn module_path(src: &Path, dir: &Path) -> String {
    dir.strip_prefix(src)
        .expect("under src")
        .components()
        .map(|c| c.as_os_str().to_string_lossy().to_string())
        .collect::<Vec<_>>()
        .join("::")
}

/// The import graph among the children of folder `dir` (its files and sub-folders, a
/// sub-folder's files counted as the sub-folder); `mod.rs` is left out (it only declares).
fn folder_graph(src: &Path, dir: &Path) -> BTreeMap<String, BTreeSet<String>> {
    let mut nodes = BTreeSet::new();
    for entry in std::fs::read_dir(dir)
        .expect("folder")
        .filter_map(|e| e.ok())
    {
        let path = entry.path();
        let name = path
            .file_stem()
            .expect("stem")
            .to_string_lossy()
            .to_string();
        if path.is_dir() || (path.extension().is_some_and(|e| e == "rs") && name != "mod") {
            nodes.insert(name);
        }
    }
    let path = module_path(src, dir);
    let mut graph: BTreeMap<String, BTreeSet<String>> =
        nodes.iter().map(|n| (n.clone(), BTreeSet::new())).collect();
    let mut inside = Vec::new();
    files(dir, &mut inside);
    for file in inside {
        let rel = file.strip_prefix(dir).expect("inside");
        let depth = rel.components().count();
        let node = rel
            .components()
            .next()
            .expect("component")
            .as_os_str()
            .to_string_lossy()
            .trim_end_matches(".rs")
            .to_string();
        if node == "mod" {
            continue;
        }
        let text = std::fs::read_to_string(&file).expect("read");
        let mut refs = BTreeSet::new();
        for code in code_lines(&text) {
            names_after(code, &format!("crate::{path}::"), &mut refs);
            // `super::` of a file directly in the folder, `super::super::` one below.
            let up = vec!["super"; depth].join("::") + "::";
            names_after(code, &up, &mut refs);
        }
        for r in refs {
            if r != node && nodes.contains(&r) {
                graph.entry(node.clone()).or_default().insert(r);
            }
        }
    }
    graph
}

/// A circle in `graph`, as its path, if there is one.
fn find_circle(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        n: &str,
        g: &BTreeMap<String, BTreeSet<String>>,
        state: &mut BTreeMap<String, u8>,
        path: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        match state.get(n) {
            Some(2) => return None,
            Some(1) => {
                let from = path.iter().position(|p| p == n).unwrap_or(0);
                let mut circle = path[from..].to_vec();
                circle.push(n.to_string());
                return Some(circle);
            }
            _ => {}
        }
        state.insert(n.to_string(), 1);
        path.push(n.to_string());
        for d in g.get(n).into_iter().flatten() {
            if let Some(c) = visit(d, g, state, path) {
                return Some(c);
            }
        }
        path.pop();
        state.insert(n.to_string(), 2);
        None
    }
    let mut state = BTreeMap::new();
    graph
        .keys()
        .find_map(|n| visit(n, graph, &mut state, &mut Vec::new()))
}

#[test]
fn no_module_folder_holds_an_import_circle() {
    let src = root().join("src");
    let mut dirs = Vec::new();
    fn folders(dir: &Path, out: &mut Vec<PathBuf>) {
        for entry in std::fs::read_dir(dir)
            .expect("folder")
            .filter_map(|e| e.ok())
        {
            if entry.path().is_dir() {
                out.push(entry.path());
                folders(&entry.path(), out);
            }
        }
    }
    folders(&src, &mut dirs);
    dirs.sort();
    let mut circles = Vec::new();
    let mut edges = 0;
    for dir in &dirs {
        let graph = folder_graph(&src, dir);
        edges += graph.values().map(BTreeSet::len).sum::<usize>();
        if let Some(c) = find_circle(&graph) {
            circles.push(format!("{}: {}", dir.display(), c.join(" → ")));
        }
    }
    assert!(
        circles.is_empty(),
        "import circles:\n{}",
        circles.join("\n")
    );
    assert!(
        dirs.len() > 10 && edges > 50,
        "{} folders, {edges} edges",
        dirs.len()
    );
}

#[test]
fn the_circle_finder_finds_a_circle() {
    let g = BTreeMap::from([
        ("a".to_string(), BTreeSet::from(["b".to_string()])),
        ("b".to_string(), BTreeSet::from(["c".to_string()])),
        ("c".to_string(), BTreeSet::from(["a".to_string()])),
    ]);
    assert_eq!(
        find_circle(&g),
        Some(
            vec!["a", "b", "c", "a"]
                .into_iter()
                .map(String::from)
                .collect()
        )
    );
    let mut names = BTreeSet::new();
    names_after("use crate::{model::Preset, sim};", "crate::", &mut names);
    assert_eq!(names, BTreeSet::from(["model".into(), "sim".into()]));
}
