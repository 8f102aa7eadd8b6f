//! A study file: `[vary] KEY = "FROM:TO:N"` or `[a, b, c]`, `[study] sample, method, seed`.

use std::path::Path;

use acmlab::study::Factor;

use super::input;

/// What a study file holds: the varied keys, `sample`, `method` and `seed` of its [study].
pub type StudyFile = (Vec<Factor>, Option<String>, Option<String>, Option<u64>);

/// The [vary] and [study] tables of a study file.
pub fn read_spec(path: &Path) -> anyhow::Result<StudyFile> {
    let text = acmlab::model::load::read_text_file(path, acmlab::model::load::MAX_PRESET_BYTES)
        .map_err(|e| input(format!("{}: cannot read ({e})", path.display())))?;
    let doc: toml::Table = text
        .parse()
        .map_err(|e: toml::de::Error| input(format!("{}: {}", path.display(), e.message())))?;
    let mut factors = Vec::new();
    if let Some(toml::Value::Table(vary)) = doc.get("vary") {
        for (key, v) in vary {
            let spec = match v {
                toml::Value::String(s) => s.clone(),
                toml::Value::Array(items) => items
                    .iter()
                    .map(|i| match i {
                        toml::Value::String(s) => s.clone(),
                        other => other.to_string(),
                    })
                    .collect::<Vec<_>>()
                    .join(","),
                other => other.to_string(),
            };
            factors.push(
                Factor::parse_levels(key, &spec)
                    .map_err(|e| input(format!("{}: {e}", path.display())))?,
            );
        }
    }
    let study = doc.get("study").and_then(|s| s.as_table());
    let text_of = |k: &str| {
        study
            .and_then(|s| s.get(k))
            .and_then(|v| v.as_str())
            .map(String::from)
    };
    let seed = study
        .and_then(|s| s.get("seed"))
        .and_then(|v| v.as_integer())
        .map(|s| s as u64);
    Ok((factors, text_of("sample"), text_of("method"), seed))
}
