//! The book's chapter of preset keys, generated from the key table (every key a preset may set,
//! with its default) and the shipped presets' comments (what a key is, and its source tag:
//! `[paper]`, `[datasheet]`, `[assumed]`, `[calibrated]`), read with a comment-preserving TOML
//! reader so that the chapter cannot drift from the files.

use std::collections::BTreeMap;
use std::fmt::Write;

use super::load::DEMONSTRATOR_TOML;
use super::params::Preset;

/// The demonstrator with the MFC's hysteresis and creep, whose comments describe the
/// `[hysteresis]` keys.
const HYSTERESIS_TOML: &str = include_str!("../../assets/demonstrator-hysteresis.toml");

/// `params.rs`, which declares most of the tables (embedded once).
const PARAMS_RS: &str = include_str!("params.rs");
/// `damping/table.rs`, which declares `[damping]` and `[viscoelastic]` (embedded once).
const DAMPING_TABLE_RS: &str = include_str!("damping/table.rs");

/// Each preset table's struct: its name and the source that declares it, whose fields' doc
/// comments describe the keys the shipped presets do not comment.
const TABLE_SOURCES: &[(&str, &str, &str)] = &[
    ("actuator", "ActuatorParams", PARAMS_RS),
    ("excitation", "ExcitationParams", PARAMS_RS),
    ("geometry", "GeometryParams", PARAMS_RS),
    ("flap", "FlapParams", PARAMS_RS),
    ("environment", "EnvironmentParams", PARAMS_RS),
    ("analytic", "AnalyticParams", PARAMS_RS),
    ("simulation", "SimulationParams", PARAMS_RS),
    ("hysteresis", "HysteresisTable", PARAMS_RS),
    ("thermal", "ThermalTable", include_str!("thermal/table.rs")),
    ("damping", "DampingTable", DAMPING_TABLE_RS),
    ("viscoelastic", "ViscoelasticTable", DAMPING_TABLE_RS),
    ("control", "ControlTable", include_str!("control.rs")),
    ("shaper", "ShaperTable", include_str!("shaper.rs")),
];

/// The doc comments of the fields of `pub struct {name}` in `source`, by field name, in one
/// line each (intra-doc links as their plain text).
fn field_docs(source: &str, name: &str) -> BTreeMap<String, String> {
    let mut out = BTreeMap::new();
    let Some(start) = source.find(&format!("pub struct {name} {{")) else {
        return out;
    };
    let mut doc: Vec<&str> = Vec::new();
    for line in source[start..].lines().skip(1) {
        let t = line.trim();
        if t == "}" {
            break;
        }
        if let Some(d) = t.strip_prefix("///") {
            doc.push(d.trim());
        } else if let Some(field) = t.strip_prefix("pub ").and_then(|f| f.split_once(':')) {
            let text = doc.join(" ").replace("[`", "`").replace("`]", "`");
            out.insert(field.0.trim().to_string(), text);
            doc.clear();
        } else if !t.starts_with("#[") {
            doc.clear();
        }
    }
    out
}

/// One key's row: its default (TOML), its unit (from the key's suffix) and its comment.
#[derive(Clone, Debug, PartialEq)]
pub struct KeyRow {
    /// The dotted key, `table.key`.
    pub key: String,
    /// The default demonstrator's value, as TOML.
    pub default: String,
    /// The unit its name's suffix gives (`_m` → m), or empty.
    pub unit: &'static str,
    /// What a shipped preset's comment says of it (with its source tag), else the doc comment of
    /// its field tagged `[acmlab's default]`, or empty.
    pub comment: String,
}

/// The unit a key's suffix names (SI inside; the names carry it): the longest suffix that
/// matches, so that `_v_per_deg` is V/° and not °.
pub fn unit_of(key: &str) -> &'static str {
    const SUFFIXES: &[(&str, &str)] = &[
        ("_n_m_s_per_rad", "N·m·s/rad"),
        ("_v_s_per_deg", "V·s/°"),
        ("_v_per_deg_s", "V/(°·s)"),
        ("_v_per_deg", "V/°"),
        ("_kg_m3", "kg/m³"),
        ("_n_per_m", "N/m"),
        ("_m_per_v", "m/V"),
        ("_m_s2", "m/s²"),
        ("_rad_s", "rad/s"),
        ("_per_m", "1/m"),
        ("_per_k", "1/K"),
        ("_per_s", "1/s"),
        ("_n_m", "N·m"),
        ("_pa", "Pa"),
        ("_hz", "Hz"),
        ("_deg", "°"),
        ("_kg", "kg"),
        ("_mm", "mm"),
        ("_m", "m"),
        ("_v", "V"),
        ("_s", "s"),
        ("_k", "K"),
        ("_c", "°C"),
        ("_n", "N"),
        ("_j", "J"),
    ];
    SUFFIXES
        .iter()
        .filter(|(suffix, _)| key.ends_with(suffix))
        .max_by_key(|(suffix, _)| suffix.len())
        .map_or("", |(_, unit)| unit)
}

/// The comments of a preset file by dotted key: the text after `#` on the key's line.
fn comments_of(text: &str) -> BTreeMap<String, String> {
    let mut out = BTreeMap::new();
    let Ok(doc) = text.parse::<toml_edit::DocumentMut>() else {
        return out;
    };
    for (table_name, item) in doc.iter() {
        let Some(table) = item.as_table() else {
            continue;
        };
        for (key, value) in table.iter() {
            let comment = value
                .as_value()
                .and_then(|v| v.decor().suffix())
                .and_then(|s| s.as_str())
                .map(|s| s.trim().trim_start_matches('#').trim().to_string())
                .unwrap_or_default();
            if !comment.is_empty() {
                out.insert(format!("{table_name}.{key}"), comment);
            }
        }
    }
    out
}

/// Every key of the default demonstrator's full table (optional tables with their defaults),
/// sorted by table and key, with the shipped presets' comments.
pub fn key_rows() -> Vec<KeyRow> {
    let mut comments = comments_of(HYSTERESIS_TOML);
    comments.extend(comments_of(DEMONSTRATOR_TOML));
    let docs: BTreeMap<String, String> = TABLE_SOURCES
        .iter()
        .flat_map(|(table, name, source)| {
            field_docs(source, name)
                .into_iter()
                .map(move |(k, v)| (format!("{table}.{k}"), v))
        })
        .collect();
    let table = Preset::demonstrator().full_table();
    let mut rows = Vec::new();
    for (name, item) in &table {
        let Some(keys) = item.as_table() else {
            continue;
        };
        for (key, value) in keys {
            let dotted = format!("{name}.{key}");
            let comment = comments.get(&dotted).cloned().or_else(|| {
                docs.get(&dotted)
                    .filter(|d| !d.is_empty())
                    .map(|d| format!("{d} [acmlab's default]"))
            });
            rows.push(KeyRow {
                unit: unit_of(key),
                comment: comment.unwrap_or_default(),
                default: value.to_string(),
                key: dotted,
            });
        }
    }
    rows
}

/// The chapter, as Markdown: a table per preset table.
pub fn markdown() -> String {
    let mut out = String::from(
        "# Preset keys\n\n\
         <!-- Generated by `acmlab docs --out book/src/reference` from the key table and the \
         shipped presets' comments; do not edit. -->\n\n\
         Every key a preset (`--preset FILE`, `--set TABLE.KEY=VALUE`, Python's `preset[...]`) \
         may set, with the default demonstrator's value. SI units inside; a key's suffix names \
         its unit. The source tags say where a value comes from: `[paper]` (Table 1/2 or the \
         text), `[datasheet]` (MFC M-8557-P1), `[assumed]`, `[calibrated]`; `[acmlab's \
         default]` marks the keys beyond the paper (the optional tables: hysteresis, \
         temperature, damping laws, control, shaping), described by their fields' doc \
         comments.\n",
    );
    let mut current = String::new();
    for row in key_rows() {
        let (table, key) = row.key.split_once('.').unwrap_or(("", &row.key));
        if table != current {
            current = table.to_string();
            let _ = write!(
                out,
                "\n## `[{table}]`\n\n| key | default | unit | what, and its source |\n|---|---|---|---|\n"
            );
        }
        let cell = |s: &str| s.replace('|', "\\|");
        let _ = writeln!(
            out,
            "| `{key}` | `{}` | {} | {} |",
            cell(&row.default),
            row.unit,
            cell(&row.comment)
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_key_has_a_row_and_the_demonstrators_comments_their_tags() {
        let rows = key_rows();
        let keys: Vec<&str> = rows.iter().map(|r| r.key.as_str()).collect();
        for key in Preset::demonstrator().keys() {
            assert!(keys.contains(&key.as_str()), "{key} missing");
        }
        let row = |k: &str| rows.iter().find(|r| r.key == k).expect(k);
        let e = row("actuator.passive_youngs_modulus_pa");
        assert_eq!(e.unit, "Pa");
        assert!(e.comment.contains("[assumed]"), "{e:?}");
        assert_eq!(row("excitation.frequency_hz").unit, "Hz");
        for (key, unit) in [
            ("control.kp_v_per_deg", "V/°"),
            ("control.ki_v_per_deg_s", "V/(°·s)"),
            ("damping.bearing_friction_n_m", "N·m"),
            ("damping.friction_width_rad_s", "rad/s"),
            ("damping.rayleigh_mass_per_s", "1/s"),
            ("flap.bearing_damping_n_m_s_per_rad", "N·m·s/rad"),
            ("thermal.temperature_c", "°C"),
        ] {
            assert_eq!(row(key).unit, unit, "{key}");
        }
        assert!(markdown().contains("| `voltage_amplitude_v` | `750.0` | V | [paper, Sec. 6] |"));
        let undescribed: Vec<&str> = rows
            .iter()
            .filter(|r| r.comment.is_empty())
            .map(|r| r.key.as_str())
            .collect();
        assert!(
            undescribed.is_empty(),
            "keys without a description: {undescribed:?}"
        );
        assert!(
            row("control.kp_v_per_deg")
                .comment
                .starts_with("Proportional gain K_p")
        );
    }
}
