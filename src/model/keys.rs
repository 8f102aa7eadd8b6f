//! Single preset keys by their dotted name (`flap.counterweight_mass_kg`): listed, read, and
//! changed with the whole preset validated again — what a notebook's `preset[key]` does.

use super::load::{ModelError, from_text_with, known_tables};
use super::params::{DampingTable, HysteresisTable, Preset, ThermalTable, ViscoelasticTable};

/// Where changed presets say they come from in messages.
const ORIGIN: &str = "<preset>";

/// One change of a key: a new value, or `None` to remove an optional key (back to its default).
pub type KeyChange = (String, Option<toml::Value>);

impl Preset {
    /// The preset as a TOML table in the file schema, with the optional `[hysteresis]`,
    /// `[thermal]`, `[damping]`, `[viscoelastic]` and `[shaper]` tables filled in with their defaults when
    /// the preset leaves them out.
    pub fn full_table(&self) -> toml::Table {
        let mut table: toml::Table = self.to_toml_string().parse().unwrap_or_default();
        if !table.contains_key("hysteresis")
            && let Ok(h) = toml::Table::try_from(HysteresisTable::default())
        {
            table.insert("hysteresis".into(), toml::Value::Table(h));
        }
        if !table.contains_key("thermal")
            && let Ok(t) = toml::Table::try_from(ThermalTable::default())
        {
            table.insert("thermal".into(), toml::Value::Table(t));
        }
        if !table.contains_key("damping")
            && let Ok(t) = toml::Table::try_from(DampingTable::default())
        {
            table.insert("damping".into(), toml::Value::Table(t));
        }
        if !table.contains_key("viscoelastic")
            && let Ok(t) = toml::Table::try_from(ViscoelasticTable::default())
        {
            table.insert("viscoelastic".into(), toml::Value::Table(t));
        }
        if !table.contains_key("shaper")
            && let Ok(t) = toml::Table::try_from(super::shaper::ShaperTable::default())
        {
            table.insert("shaper".into(), toml::Value::Table(t));
        }
        if !table.contains_key("control")
            && let Ok(t) = toml::Table::try_from(super::control::ControlTable::default())
        {
            table.insert("control".into(), toml::Value::Table(t));
        }
        table
    }

    /// Every key the preset sets, dotted (`table.key`), sorted by table and key; optional keys
    /// that are unset (`simulation.time_step_s`, `excitation.chirp_end_frequency_hz`, …) are
    /// left out until set.
    pub fn keys(&self) -> Vec<String> {
        self.values().into_keys().collect()
    }

    /// Every key the preset sets with its value, by dotted key (one serialisation for all).
    pub fn values(&self) -> std::collections::BTreeMap<String, toml::Value> {
        let mut out = std::collections::BTreeMap::new();
        for (table, value) in self.full_table() {
            if let toml::Value::Table(t) = value {
                out.extend(t.into_iter().map(|(k, v)| (format!("{table}.{k}"), v)));
            }
        }
        out
    }

    /// The value of one key in the file's units (`None`: an optional key that is unset); an
    /// unknown table or key is [`ModelError::UnknownKey`].
    pub fn value_of(&self, key: &str) -> Result<Option<toml::Value>, ModelError> {
        let unknown = || ModelError::UnknownKey(key.to_string());
        let (table, field) = key.split_once('.').ok_or_else(unknown)?;
        let found = self
            .full_table()
            .get(table)
            .and_then(|t| t.as_table())
            .and_then(|t| t.get(field))
            .cloned();
        match found {
            Some(v) => Ok(Some(v)),
            None if self.is_schema_key(key) => Ok(None),
            None => Err(unknown()),
        }
    }

    /// Whether the schema has `key` (set here or not): setting it to some value is refused
    /// for anything but its type or range.
    fn is_schema_key(&self, key: &str) -> bool {
        let probe = [(key.to_string(), Some(toml::Value::Float(0.0)))];
        !matches!(self.with_keys(&probe), Err(e) if e.is_unknown_key())
    }

    /// This preset with `changes` applied together (keys that must change at once, such as
    /// the element lengths and their MFC flags), validated as a whole; every problem named.
    pub fn with_keys(&self, changes: &[KeyChange]) -> Result<Preset, ModelError> {
        let mut table: toml::Table = self.to_toml_string().parse().unwrap_or_default();
        for (key, value) in changes {
            let (name, field) = key
                .split_once('.')
                .filter(|(name, _)| known_tables().iter().any(|t| t == name))
                .ok_or_else(|| ModelError::UnknownKey(key.clone()))?;
            match value {
                Some(v) => {
                    let t = table
                        .entry(name.to_string())
                        .or_insert_with(|| toml::Value::Table(toml::Table::new()));
                    match t {
                        toml::Value::Table(t) => {
                            t.insert(field.to_string(), v.clone());
                        }
                        _ => return Err(ModelError::UnknownKey(key.clone())),
                    }
                }
                None => {
                    if let Some(toml::Value::Table(t)) = table.get_mut(name) {
                        t.remove(field);
                    }
                }
            }
        }
        from_text_with(
            &toml::to_string(&table).unwrap_or_default(),
            ORIGIN,
            &[],
            &[],
        )
        .map_err(|e| match e {
            ModelError::Schema(lines) if lines.iter().all(|l| l.contains("unknown key")) => {
                ModelError::UnknownKey(
                    lines
                        .first()
                        .and_then(|l| l.split(':').next())
                        .unwrap_or_default()
                        .to_string(),
                )
            }
            other => other,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_read_and_change_with_validation() {
        let p = Preset::demonstrator();
        assert!(p.keys().iter().any(|k| k == "flap.counterweight_mass_kg"));
        assert!(p.keys().iter().any(|k| k == "hysteresis.model"));
        assert_eq!(
            p.value_of("flap.counterweight_mass_kg").ok().flatten(),
            Some(toml::Value::Float(p.flap.counterweight_mass_kg))
        );
        assert_eq!(p.value_of("simulation.time_step_s").ok(), Some(None));
        assert!(matches!(
            p.value_of("flap.counterweight_masss_kg"),
            Err(ModelError::UnknownKey(k)) if k == "flap.counterweight_masss_kg"
        ));
        assert!(matches!(
            p.value_of("nosuch.key"),
            Err(ModelError::UnknownKey(_))
        ));
        let changed = p
            .with_keys(&[(
                "flap.counterweight_mass_kg".into(),
                Some(toml::Value::Float(0.05)),
            )])
            .expect("a valid mass");
        assert_eq!(changed.flap.counterweight_mass_kg, 0.05);
        let e = p
            .with_keys(&[(
                "flap.counterweight_mass_kg".into(),
                Some(toml::Value::Float(-1.0)),
            )])
            .expect_err("a negative mass");
        assert!(
            e.to_string().contains("flap.counterweight_mass_kg = -1"),
            "{e}"
        );
        assert!(
            p.with_keys(&[(
                "flap.counterweight_masss_kg".into(),
                Some(toml::Value::Float(1.0))
            )])
            .is_err_and(|e| e.is_unknown_key())
        );
        let fixed = p
            .with_keys(&[(
                "simulation.time_step_s".into(),
                Some(toml::Value::Float(0.002)),
            )])
            .expect("a step");
        let back = fixed
            .with_keys(&[("simulation.time_step_s".into(), None)])
            .expect("removed");
        assert_eq!(back, p);
    }
}
