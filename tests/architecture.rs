//! The layers of the crate, read from its `use` lines: each top-level module imports only from
//! the layers above it, `render` knows no domain types, and the files of `sim` form no circle.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("src") {
        let path = entry.expect("entry").path();
        if path.is_dir() {
            files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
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

/// Every `crate::NAME` referenced in the text (code, not comments).
fn crate_refs(text: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for line in text.lines() {
        let code = line.split("//").next().unwrap_or("");
        let mut rest = code;
        while let Some(i) = rest.find("crate::") {
            let name: String = rest[i + 7..]
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            out.insert(name);
            rest = &rest[i + 7..];
        }
    }
    out
}

#[test]
fn every_layer_imports_only_from_the_layers_above_it() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let allowed: BTreeMap<&str, &[&str]> = BTreeMap::from([
        ("model", &["named_enum"][..]),
        ("excitation", &["model", "named_enum"][..]),
        ("hysteresis", &[][..]),
        ("io", &[][..]),
        ("analytic", &["model", "excitation"][..]),
        ("analysis", &["model", "excitation", "analytic"][..]),
        (
            "sim",
            &[
                "model",
                "excitation",
                "hysteresis",
                "analytic",
                "analysis",
                "io",
            ][..],
        ),
        (
            "sweep",
            &["model", "excitation", "analytic", "analysis", "io", "sim"][..],
        ),
        (
            "study",
            &["model", "excitation", "analytic", "analysis", "io", "sim"][..],
        ),
        (
            "fit",
            &[
                "model",
                "excitation",
                "analytic",
                "analysis",
                "io",
                "sim",
                "study",
            ][..],
        ),
        (
            "lessons",
            &["model", "excitation", "analytic", "analysis", "sim"][..],
        ),
        ("render", &[][..]),
        ("view", &["model", "excitation", "sim", "render", "io"][..]),
        (
            "app",
            &[
                "model",
                "excitation",
                "hysteresis",
                "analytic",
                "analysis",
                "io",
                "sim",
                "sweep",
                "study",
                "fit",
                "lessons",
                "render",
                "view",
            ][..],
        ),
    ]);
    let mut all = Vec::new();
    files(&src, &mut all);
    let mut checked = 0;
    for file in all {
        let layer = layer_of(&src, &file);
        let Some(ok) = allowed.get(layer.as_str()) else {
            continue; // lib.rs, main.rs, cli/
        };
        let text = std::fs::read_to_string(&file).expect("read");
        for r in crate_refs(&text) {
            assert!(
                r == layer || ok.contains(&r.as_str()),
                "{} (layer {layer}) imports crate::{r}",
                file.display()
            );
        }
        checked += 1;
    }
    assert!(checked > 60, "only {checked} files checked");
}

#[test]
fn the_files_of_sim_form_no_import_circle() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/sim");
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for entry in std::fs::read_dir(&dir).expect("sim") {
        let path = entry.expect("entry").path();
        if path.extension().is_none_or(|e| e != "rs") || path.ends_with("mod.rs") {
            continue;
        }
        let name = path
            .file_stem()
            .expect("stem")
            .to_string_lossy()
            .to_string();
        let text = std::fs::read_to_string(&path).expect("read");
        let mut deps = BTreeSet::new();
        for line in text.lines() {
            let code = line.split("//").next().unwrap_or("");
            for prefix in ["super::", "crate::sim::"] {
                let mut rest = code;
                while let Some(i) = rest.find(prefix) {
                    let dep: String = rest[i + prefix.len()..]
                        .chars()
                        .take_while(|c| c.is_alphanumeric() || *c == '_')
                        .collect();
                    if dep != name && dir.join(format!("{dep}.rs")).exists() {
                        deps.insert(dep);
                    }
                    rest = &rest[i + prefix.len()..];
                }
            }
        }
        graph.insert(name, deps);
    }
    assert!(graph.len() > 15);
    // Depth-first search for a back edge.
    fn visit(
        n: &str,
        g: &BTreeMap<String, BTreeSet<String>>,
        state: &mut BTreeMap<String, u8>,
        path: &mut Vec<String>,
    ) {
        match state.get(n) {
            Some(2) => return,
            Some(1) => panic!("import circle: {} → {n}", path.join(" → ")),
            _ => {}
        }
        state.insert(n.to_string(), 1);
        path.push(n.to_string());
        for d in g.get(n).into_iter().flatten() {
            visit(d, g, state, path);
        }
        path.pop();
        state.insert(n.to_string(), 2);
    }
    let mut state = BTreeMap::new();
    for n in graph.keys() {
        visit(n, &graph, &mut state, &mut Vec::new());
    }
}
