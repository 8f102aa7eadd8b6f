//! The book (`book/`, mdBook) and the README: every internal link and anchor resolves, every
//! chapter is in the summary, the generated chapters are up to date, and every shell example
//! marked runnable (a fence ```` ```sh,runs ````) runs against the built binary in a
//! temporary folder (`bash -eu`: a failing command fails it; a pipe into `head` may close early) — with its output, where a ```` ```text,output ```` block follows it,
//! matched to the digits shown. `book/src/writing-the-book.md` says how to write them.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::process::Command;

use pulldown_cmark::{CodeBlockKind, Event, Parser, Tag, TagEnd};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Every Markdown file of the book's source, and the README.
fn documents() -> Vec<PathBuf> {
    let mut out = vec![root().join("README.md")];
    let mut stack = vec![root().join("book/src")];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).expect("book/src") {
            let path = entry.expect("an entry").path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "md") {
                out.push(path);
            }
        }
    }
    out.sort();
    out
}

/// mdBook's id of a heading: lower case, letters, digits, `_` and `-` kept, spaces as `-`.
fn heading_id(text: &str) -> String {
    text.trim()
        .chars()
        .filter_map(|c| {
            if c.is_alphanumeric() || c == '_' || c == '-' {
                Some(c.to_lowercase().collect::<String>())
            } else if c.is_whitespace() {
                Some("-".to_string())
            } else {
                None
            }
        })
        .collect()
}

/// What one document holds: its headings' ids, its links (destination, line) and its code
/// blocks (info string, text, line).
#[derive(Default)]
struct Parsed {
    ids: BTreeSet<String>,
    links: Vec<(String, usize)>,
    blocks: Vec<(String, String, usize)>,
}

fn parse(path: &Path) -> Parsed {
    let text = std::fs::read_to_string(path).expect("a document");
    let line_of = |offset: usize| text[..offset].matches('\n').count() + 1;
    let mut parsed = Parsed::default();
    let mut counts: BTreeMap<String, usize> = BTreeMap::new();
    let mut heading: Option<String> = None;
    let mut block: Option<(String, String, usize)> = None;
    for (event, range) in Parser::new(&text).into_offset_iter() {
        match event {
            Event::Start(Tag::Heading { .. }) => heading = Some(String::new()),
            Event::End(TagEnd::Heading(_)) => {
                let id = heading_id(&heading.take().unwrap_or_default());
                let n = counts.entry(id.clone()).or_insert(0);
                parsed.ids.insert(if *n == 0 {
                    id.clone()
                } else {
                    format!("{id}-{n}")
                });
                *n += 1;
            }
            Event::Start(Tag::Link { dest_url, .. } | Tag::Image { dest_url, .. }) => {
                parsed
                    .links
                    .push((dest_url.to_string(), line_of(range.start)));
            }
            Event::Start(Tag::CodeBlock(CodeBlockKind::Fenced(info))) => {
                block = Some((info.to_string(), String::new(), line_of(range.start)));
            }
            Event::End(TagEnd::CodeBlock) => parsed.blocks.extend(block.take()),
            Event::Text(t) | Event::Code(t) => {
                if let Some(h) = heading.as_mut() {
                    h.push_str(&t);
                }
                if let Some((_, body, _)) = block.as_mut() {
                    body.push_str(&t);
                }
            }
            _ => {}
        }
    }
    parsed
}

#[test]
fn every_internal_link_and_anchor_resolves() {
    let docs = documents();
    let parsed: BTreeMap<PathBuf, Parsed> = docs.iter().map(|d| (d.clone(), parse(d))).collect();
    let mut broken = Vec::new();
    for (doc, p) in &parsed {
        for (dest, line) in &p.links {
            if dest.contains("://") || dest.starts_with("mailto:") {
                continue; // offline: only what the repository holds
            }
            let (file, anchor) = dest.split_once('#').unwrap_or((dest, ""));
            let target = if file.is_empty() {
                doc.clone()
            } else {
                doc.parent().expect("a folder").join(file)
            };
            let shown = format!(
                "{}:{line}: {dest}",
                doc.strip_prefix(root()).unwrap_or(doc).display()
            );
            if !target.exists() {
                broken.push(format!("{shown} (no such file)"));
                continue;
            }
            if anchor.is_empty() {
                continue;
            }
            let canonical = target.canonicalize().expect("a path");
            let ids = parsed
                .iter()
                .find(|(d, _)| d.canonicalize().ok().as_ref() == Some(&canonical))
                .map(|(_, p)| &p.ids);
            if !ids.is_some_and(|ids| ids.contains(anchor)) {
                broken.push(format!("{shown} (no heading with that anchor)"));
            }
        }
    }
    assert!(broken.is_empty(), "broken links:\n{}", broken.join("\n"));
}

#[test]
fn every_chapter_is_in_the_summary_and_every_entry_exists() {
    let src = root().join("book/src");
    let summary = parse(&src.join("SUMMARY.md"));
    let listed: BTreeSet<PathBuf> = summary.links.iter().map(|(d, _)| src.join(d)).collect();
    for entry in &listed {
        assert!(
            entry.exists(),
            "SUMMARY.md lists {} which does not exist",
            entry.display()
        );
    }
    for doc in documents().into_iter().filter(|d| d.starts_with(&src)) {
        if doc.ends_with("SUMMARY.md") {
            continue;
        }
        assert!(
            listed.contains(&doc),
            "{} is not in SUMMARY.md",
            doc.display()
        );
    }
}

#[test]
fn the_generated_chapters_are_up_to_date() {
    let out = Command::new(env!("CARGO_BIN_EXE_acmlab"))
        .args(["docs", "--check", "--out"])
        .arg(root().join("book/src/reference"))
        .output()
        .expect("acmlab docs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// The runnable examples of every document: (document, line, script, expected output).
fn runnable() -> Vec<(PathBuf, usize, String, Option<String>)> {
    let mut out = Vec::new();
    for doc in documents() {
        let blocks = parse(&doc).blocks;
        for (k, (info, body, line)) in blocks.iter().enumerate() {
            let attrs: Vec<&str> = info.split([',', ' ']).collect();
            if attrs.first() == Some(&"sh") && attrs.contains(&"runs") {
                let expected = blocks
                    .get(k + 1)
                    .filter(|(i, _, _)| i.split([',', ' ']).any(|a| a == "output"))
                    .map(|(_, b, _)| b.clone());
                out.push((doc.clone(), *line, body.clone(), expected));
            }
        }
    }
    out
}

/// A line split into its numbers and the text between them.
fn tokens(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut current = String::new();
    let mut in_number = false;
    for c in line.chars() {
        let numeric = c.is_ascii_digit() || (in_number && c == '.');
        if numeric != in_number && !current.is_empty() {
            out.push(std::mem::take(&mut current));
        }
        in_number = numeric;
        current.push(c);
    }
    if !current.is_empty() {
        out.push(current);
    }
    out.into_iter()
        .map(|t| t.split_whitespace().collect::<Vec<_>>().join(" "))
        .filter(|t| !t.is_empty())
        .collect()
}

/// Whether an output line matches a shown one: the same text, each number equal to the digits
/// shown (the actual one rounded to as many decimals); a shown line ending in `…` matches any
/// line that begins so.
fn line_matches(shown: &str, actual: &str) -> bool {
    let (prefix, shown) = match shown.trim_end().strip_suffix('…') {
        Some(s) => (true, s),
        None => (false, shown),
    };
    let (a, b) = (tokens(shown), tokens(actual));
    let same = |k: usize, s: &String, t: &String| match (s.parse::<f64>(), t.parse::<f64>()) {
        (Ok(x), Ok(y)) if s.starts_with(|c: char| c.is_ascii_digit()) => {
            let decimals = s.split_once('.').map_or(0, |(_, d)| d.len()) as i32;
            let scale = 10f64.powi(decimals);
            ((y * scale).round() - (x * scale).round()).abs() < 0.5
        }
        _ if prefix && k + 1 == a.len() => t.starts_with(s.as_str()),
        _ => s == t,
    };
    (if prefix {
        a.len() <= b.len()
    } else {
        a.len() == b.len()
    }) && a
        .iter()
        .zip(&b)
        .enumerate()
        .all(|(k, (s, t))| same(k, s, t))
}

/// Whether every shown line appears in the output in order (a shown `…` line skips any).
fn output_matches(shown: &str, actual: &str) -> Result<(), String> {
    let mut lines = actual.lines();
    for want in shown
        .lines()
        .filter(|l| !l.trim().is_empty() && l.trim() != "…")
    {
        if !lines.any(|got| line_matches(want, got)) {
            return Err(format!("no line matching {want:?}"));
        }
    }
    Ok(())
}

#[test]
fn output_is_matched_to_the_digits_shown() {
    assert!(line_matches(
        "mean 12.7°, amplitude 0.99°",
        "mean 12.71°, amplitude 0.9912°"
    ));
    assert!(!line_matches("mean 12.7°", "mean 12.9°"));
    assert!(!line_matches("mean 12.7°", "median 12.7°"));
    assert!(output_matches("a 1.0\n…\nc 3", "a 1.04\nb 2\nc 3.2").is_ok());
    assert!(output_matches("c 3\na 1", "a 1\nc 3").is_err());
    assert!(line_matches(
        "study: 6 points run in …",
        "study: 6 points run in 0.68 s"
    ));
    assert!(!line_matches(
        "study: 7 points run in …",
        "study: 6 points run in 0.68 s"
    ));
}

#[test]
fn every_runnable_shell_example_runs() {
    let examples = runnable();
    assert!(
        examples.len() >= 8,
        "only {} runnable examples",
        examples.len()
    );
    let bin = PathBuf::from(env!("CARGO_BIN_EXE_acmlab"));
    let path = format!(
        "{}:{}",
        bin.parent().expect("the binary's folder").display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let mut failed = Vec::new();
    for (doc, line, script, expected) in examples {
        let dir = tempfile::tempdir().expect("a temporary folder");
        let out = Command::new("bash")
            .args(["-eu", "-c", &script])
            .current_dir(dir.path())
            .env("PATH", &path)
            .env("ACMLAB_REPO", root())
            .output()
            .expect("bash");
        let stdout = String::from_utf8_lossy(&out.stdout);
        let place = format!(
            "{}:{line}",
            doc.strip_prefix(root()).unwrap_or(&doc).display()
        );
        if !out.status.success() {
            failed.push(format!(
                "{place}: exit {:?}\n{script}\n{}",
                out.status.code(),
                String::from_utf8_lossy(&out.stderr)
            ));
        } else if let Some(shown) = expected
            && let Err(e) = output_matches(&shown, &stdout)
        {
            failed.push(format!("{place}: {e}\n--- output:\n{stdout}"));
        }
    }
    assert!(failed.is_empty(), "{}", failed.join("\n\n"));
}
