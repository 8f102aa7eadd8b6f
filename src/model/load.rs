//! Reading presets from TOML, applying `--set key=value` overrides, and writing them back.

use std::path::{Path, PathBuf};

use super::params::Preset;
use super::validate::{Problem, validate};

/// The default demonstrator preset, as shipped in `assets/demonstrator.toml`.
pub const DEMONSTRATOR_TOML: &str = include_str!("../../assets/demonstrator.toml");

/// Why a preset could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum ModelError {
    /// The file could not be read.
    #[error("cannot read preset {}: {source}", path.display())]
    Read {
        /// The file asked for.
        path: PathBuf,
        /// What the OS said.
        source: std::io::Error,
    },
    /// The text is not TOML.
    #[error("{origin}: not valid TOML: {message}")]
    Syntax {
        /// File name or `<built-in>`.
        origin: String,
        /// The parser's message, on one line.
        message: String,
    },
    /// A `--set` argument is malformed or names no parameter.
    #[error("--set {arg}: {message}")]
    Override {
        /// The argument as given.
        arg: String,
        /// What is wrong with it.
        message: String,
    },
    /// Keys of the wrong type, missing keys or unknown keys.
    #[error("{}", join_lines(.0))]
    Schema(Vec<String>),
    /// Values outside their allowed ranges.
    #[error("{}", join_lines(.0))]
    Invalid(Vec<Problem>),
    /// A dotted key (`table.key`) the schema does not have.
    #[error("{0}: unknown key (a typo? see assets/demonstrator.toml for the schema)")]
    UnknownKey(String),
}

fn join_lines<T: std::fmt::Display>(items: &[T]) -> String {
    items
        .iter()
        .map(|i| i.to_string())
        .collect::<Vec<_>>()
        .join("\n")
}

impl ModelError {
    /// One line per problem, for printing.
    pub fn lines(&self) -> Vec<String> {
        self.to_string().lines().map(str::to_string).collect()
    }

    /// Whether the error is only about keys or tables the schema does not have (a typo).
    pub fn is_unknown_key(&self) -> bool {
        match self {
            ModelError::UnknownKey(_) => true,
            ModelError::Override { message, .. } => message.starts_with("unknown table"),
            ModelError::Schema(lines) => lines.iter().all(|l| l.contains("unknown key")),
            _ => false,
        }
    }

    /// The error with each field that one of `names` lists (key, what the user typed for it)
    /// followed by that name in brackets: `excitation.frequency_hz (--frequency) = 0: …`.
    pub fn naming(self, names: &[(&str, &str)]) -> ModelError {
        match self {
            ModelError::Invalid(problems) => ModelError::Invalid(
                problems
                    .into_iter()
                    .map(|mut p| {
                        if let Some((_, name)) = names.iter().find(|(k, _)| *k == p.field) {
                            p.field = format!("{} ({name})", p.field);
                        }
                        p
                    })
                    .collect(),
            ),
            other => other,
        }
    }
}

impl Preset {
    /// The built-in default demonstrator.
    pub fn demonstrator() -> Self {
        match from_toml_str(DEMONSTRATOR_TOML, "<built-in demonstrator>", &[]) {
            Ok(p) => p,
            // The asset is checked by the test suite; reaching this is a build defect.
            Err(e) => panic!("built-in demonstrator preset is invalid: {e}"),
        }
    }

    /// The preset as TOML text in the file schema.
    pub fn to_toml_string(&self) -> String {
        toml::to_string_pretty(self).unwrap_or_else(|e| format!("# cannot serialise preset: {e}\n"))
    }

    /// Re-checks every rule (after changing fields in code, e.g. from the UI).
    pub fn validated(self) -> Result<Self, ModelError> {
        validate(&self).map_err(ModelError::Invalid)?;
        Ok(self)
    }
}

/// A typed override of one preset key (what a command-line flag sets): the dotted key and
/// its TOML value, applied without formatting and re-parsing.
#[derive(Clone, Debug, PartialEq)]
pub struct Override {
    /// `table.key`, e.g. `excitation.frequency_hz`.
    pub key: String,
    /// The value.
    pub value: toml::Value,
}

impl Override {
    /// A float value.
    pub fn float(key: &str, v: f64) -> Self {
        Self {
            key: key.to_string(),
            value: toml::Value::Float(v),
        }
    }

    /// An integer value.
    pub fn integer(key: &str, v: i64) -> Self {
        Self {
            key: key.to_string(),
            value: toml::Value::Integer(v),
        }
    }

    /// A string value (an enum's name).
    pub fn text(key: &str, v: &str) -> Self {
        Self {
            key: key.to_string(),
            value: toml::Value::String(v.to_string()),
        }
    }

    /// A list of floats (a Prony series' moduli or times).
    pub fn floats(key: &str, v: &[f64]) -> Self {
        Self {
            key: key.to_string(),
            value: toml::Value::Array(v.iter().map(|&x| toml::Value::Float(x)).collect()),
        }
    }

    /// A boolean value.
    pub fn boolean(key: &str, v: bool) -> Self {
        Self {
            key: key.to_string(),
            value: toml::Value::Boolean(v),
        }
    }
}

/// Loads `path` (else the built-in demonstrator), applies the `--set` texts, then the typed
/// overrides, and validates.
pub fn load_with(
    path: Option<&Path>,
    set: &[String],
    typed: &[Override],
) -> Result<Preset, ModelError> {
    let (text, origin) = match path {
        Some(p) => (
            read_text_file(p, MAX_PRESET_BYTES).map_err(|source| ModelError::Read {
                path: p.to_path_buf(),
                source,
            })?,
            p.display().to_string(),
        ),
        None => (
            DEMONSTRATOR_TOML.to_string(),
            "<built-in demonstrator>".to_string(),
        ),
    };
    from_text_with(&text, &origin, set, typed)
}

/// Parses preset text (`origin` names it in messages), applies the `--set` texts, then the
/// typed overrides, and validates.
pub fn from_text_with(
    text: &str,
    origin: &str,
    set: &[String],
    typed: &[Override],
) -> Result<Preset, ModelError> {
    let mut table = parse_table(text, origin)?;
    for arg in set {
        apply_override(&mut table, arg)?;
    }
    for o in typed {
        insert_value(&mut table, &o.key, o.value.clone(), &o.key)?;
    }
    from_table(table)?.validated()
}

fn parse_table(text: &str, origin: &str) -> Result<toml::Table, ModelError> {
    text.parse()
        .map_err(|e: toml::de::Error| ModelError::Syntax {
            origin: origin.to_string(),
            message: one_line(&e.to_string()),
        })
}

/// Largest preset file read, bytes (the demonstrator is about 5 kB).
pub const MAX_PRESET_BYTES: u64 = 1 << 20;

/// Reads the text of `path` if it is a regular file of at most `limit` bytes: a folder, a
/// device (`/dev/zero`), a FIFO or a file over the limit is refused at once, before reading.
pub fn read_text_file(path: &Path, limit: u64) -> std::io::Result<String> {
    use std::io::{Error, ErrorKind, Read};
    let file = open_regular_file(path, limit)?;
    // The file may grow while it is read: read at most one byte past the limit.
    let mut text = String::new();
    file.take(limit + 1).read_to_string(&mut text)?;
    if text.len() as u64 > limit {
        return Err(Error::new(
            ErrorKind::InvalidInput,
            format!("grew over the limit of {limit} bytes while read"),
        ));
    }
    Ok(text)
}

/// Opens `path` for reading if it is a regular file of at most `limit` bytes: a folder, a
/// device, a FIFO or a socket (which could be read forever) is refused at once.
pub fn open_regular_file(path: &Path, limit: u64) -> std::io::Result<std::fs::File> {
    use std::io::{Error, ErrorKind};
    let meta = std::fs::metadata(path)?;
    if meta.is_dir() {
        return Err(Error::new(
            ErrorKind::InvalidInput,
            "is a folder, not a file",
        ));
    }
    if !meta.is_file() {
        return Err(Error::new(
            ErrorKind::InvalidInput,
            "is not a regular file (a device, FIFO or socket)",
        ));
    }
    if meta.len() > limit {
        return Err(Error::new(
            ErrorKind::InvalidInput,
            format!("is {} bytes, over the limit of {limit}", meta.len()),
        ));
    }
    std::fs::File::open(path)
}

/// Loads a preset file, applies `overrides` (`table.key=value`) and validates it.
pub fn load_file(path: &Path, overrides: &[String]) -> Result<Preset, ModelError> {
    let text = read_text_file(path, MAX_PRESET_BYTES).map_err(|source| ModelError::Read {
        path: path.to_path_buf(),
        source,
    })?;
    from_toml_str(&text, &path.display().to_string(), overrides)
}

/// Loads `path` if given, else the built-in demonstrator; then overrides and validation.
pub fn load(path: Option<&Path>, overrides: &[String]) -> Result<Preset, ModelError> {
    match path {
        Some(p) => load_file(p, overrides),
        None => from_toml_str(DEMONSTRATOR_TOML, "<built-in demonstrator>", overrides),
    }
}

/// Parses preset text (`origin` names it in messages), applies overrides, validates.
pub fn from_toml_str(text: &str, origin: &str, overrides: &[String]) -> Result<Preset, ModelError> {
    let mut table = parse_table(text, origin)?;
    for arg in overrides {
        apply_override(&mut table, arg)?;
    }
    let preset = from_table(table)?;
    preset.validated()
}

fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Deserialises a table, reporting every unknown key and the first type or missing-key error.
fn from_table(table: toml::Table) -> Result<Preset, ModelError> {
    let mut unknown = Vec::new();
    let mut record = |path: serde_ignored::Path<'_>| unknown.push(path.to_string());
    let de = serde_ignored::Deserializer::new(toml::Value::Table(table), &mut record);
    let result: Result<Preset, _> = serde_path_to_error::deserialize(de);
    let mut lines: Vec<String> = unknown
        .iter()
        .map(|k| format!("{k}: unknown key (a typo? see assets/demonstrator.toml for the schema)"))
        .collect();
    match result {
        Ok(p) if lines.is_empty() => Ok(p),
        Ok(_) => Err(ModelError::Schema(lines)),
        Err(e) => {
            let path = e.path().to_string();
            lines.push(format!("{path}: {}", one_line(&e.into_inner().to_string())));
            Err(ModelError::Schema(lines))
        }
    }
}

/// Sets `table.key = value` in the document. The value is read as a TOML value
/// (`0.07`, `5`, `true`, `[0.1, -0.1]`), or as a string if it is not one (`full`).
pub fn apply_override(doc: &mut toml::Table, arg: &str) -> Result<(), ModelError> {
    let (key, raw) = arg.split_once('=').ok_or_else(|| ModelError::Override {
        arg: arg.to_string(),
        message: "expected table.key=value".into(),
    })?;
    insert_value(doc, key.trim(), parse_value(raw.trim()), arg)
}

/// The tables of the schema itself (the default preset serialised once), plus the optional ones.
pub(super) fn known_tables() -> &'static [String] {
    static TABLES: std::sync::OnceLock<Vec<String>> = std::sync::OnceLock::new();
    TABLES.get_or_init(|| {
        let schema = toml::Table::try_from(Preset::demonstrator()).unwrap_or_default();
        let mut tables: Vec<String> = schema.keys().cloned().collect();
        for optional in [
            "analytic",
            "simulation",
            "hysteresis",
            "thermal",
            "damping",
            "viscoelastic",
            "shaper",
            "control",
        ] {
            if !tables.iter().any(|t| t == optional) {
                tables.push(optional.to_string());
            }
        }
        tables
    })
}

/// Sets `table.field = value` in the document; `arg` names the request in messages.
fn insert_value(
    doc: &mut toml::Table,
    key: &str,
    value: toml::Value,
    arg: &str,
) -> Result<(), ModelError> {
    let err = |message: String| ModelError::Override {
        arg: arg.to_string(),
        message,
    };
    let (table_name, field) = key
        .split_once('.')
        .ok_or_else(|| err(format!("'{key}' needs a table, e.g. flap.{key}")))?;
    let known_tables = known_tables();
    if !known_tables.iter().any(|t| t == table_name) {
        return Err(err(format!(
            "unknown table '{table_name}' (tables: {})",
            known_tables.join(", ")
        )));
    }
    let entry = doc
        .entry(table_name.to_string())
        .or_insert_with(|| toml::Value::Table(toml::Table::new()));
    let toml::Value::Table(t) = entry else {
        return Err(err(format!("'{table_name}' is not a table in the preset")));
    };
    t.insert(field.to_string(), value);
    Ok(())
}

fn parse_value(raw: &str) -> toml::Value {
    format!("v = {raw}")
        .parse::<toml::Table>()
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| toml::Value::String(raw.to_string()))
}
