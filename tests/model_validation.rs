//! The preset schema, overrides, derived Table-2 values and one test per validation rule.

use acmlab::model::{self, Derived, ModelError, Preset};

fn load_with(overrides: &[&str]) -> Result<Preset, ModelError> {
    let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    model::load(None, &o)
}

/// The problems reported for these overrides, as lines.
fn problems(overrides: &[&str]) -> Vec<String> {
    match load_with(overrides) {
        Ok(_) => panic!("{overrides:?} should be rejected"),
        Err(e) => e.lines(),
    }
}

fn assert_rejected(overrides: &[&str], field: &str, needle: &str) {
    let lines = problems(overrides);
    assert!(
        lines
            .iter()
            .any(|l| l.contains(field) && l.contains(needle)),
        "{overrides:?}: expected a line naming {field} with '{needle}', got {lines:#?}"
    );
}

#[test]
fn table2_traction_rigidity_is_16700_n_per_mm_within_half_a_percent() {
    let t = Derived::new(&Preset::demonstrator()).table2();
    assert!(
        (t.traction_rigidity_n_per_mm / 16_700.0 - 1.0).abs() < 0.005,
        "{}",
        t.traction_rigidity_n_per_mm
    );
}

#[test]
fn table2_stroke_is_0_02_mm_at_750_v_within_one_percent() {
    let t = Derived::new(&Preset::demonstrator()).table2();
    assert!((t.stroke_mm / 0.02 - 1.0).abs() < 0.01, "{}", t.stroke_mm);
}

#[test]
fn table2_traction_damping_is_100_n_per_mm_s_from_the_default_damping_grade() {
    let t = Derived::new(&Preset::demonstrator()).table2();
    assert!(
        (t.traction_damping_n_per_mm_s / 100.0 - 1.0).abs() < 0.001,
        "{}",
        t.traction_damping_n_per_mm_s
    );
}

#[test]
fn torsion_springs_follow_eq2_and_two_in_series_give_the_bending_stiffness() {
    let p = Preset::demonstrator();
    let d = Derived::new(&p);
    let a = &p.actuator;
    let e = &d.elements[1];
    let ei = a.passive_youngs_modulus_pa * a.passive_width_m * a.passive_thickness_m.powi(3) / 12.0;
    assert!((e.torsion_stiffness_n_m_per_rad - 2.0 * ei / e.length_m).abs() < 1e-12);
    let k = e.condensed_stiffness_n_m_per_rad(d.layer_offset_m);
    let expected = ei / e.length_m + e.traction_stiffness_n_per_m * 0.265e-3f64.powi(2);
    assert!((k / expected - 1.0).abs() < 1e-12);
}

#[test]
fn demonstrator_asset_holds_the_calibrated_values() {
    // The shipped asset against the design's own file (shared/design/demonstrator.toml): every
    // table and key the same value, except the [analytic] f0/ζ the design stored and acmlab
    // now derives from the flap mode.
    let design_path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/design/demonstrator.toml");
    let design: toml::Table = std::fs::read_to_string(&design_path)
        .expect("shared/design/demonstrator.toml")
        .parse()
        .expect("design TOML");
    let asset: toml::Table = model::load::DEMONSTRATOR_TOML.parse().expect("asset TOML");
    let mut compared = 0;
    for (table, values) in &design {
        if table == "analytic" {
            assert!(
                asset.get("analytic").is_none(),
                "the asset must not store [analytic] f0/ζ"
            );
            continue;
        }
        let (Some(toml::Value::Table(want)), Some(toml::Value::Table(got))) =
            (Some(values), asset.get(table))
        else {
            panic!("[{table}] missing from the asset");
        };
        for (key, value) in want {
            assert_eq!(got.get(key), Some(value), "[{table}] {key}");
            compared += 1;
        }
        assert_eq!(got.len(), want.len(), "[{table}] has extra keys");
    }
    assert!(compared >= 34, "only {compared} keys compared");
}

#[test]
fn toml_round_trip_preserves_every_value() {
    let mut p = Preset::demonstrator();
    p.simulation.time_step_s = Some(5e-4);
    p.simulation.active_cells = Some(6);
    let text = p.to_toml_string();
    let back = model::load::from_toml_str(&text, "round-trip", &[]).expect("reloads");
    assert_eq!(p, back);
}

#[test]
fn set_overrides_any_key() {
    let p = load_with(&[
        "flap.counterweight_mass_kg=0.07",
        "excitation.cycles=10",
        "simulation.cells=full",
    ])
    .expect("valid");
    assert_eq!(p.flap.counterweight_mass_kg, 0.07);
    assert_eq!(p.excitation.cycles, 10);
    assert_eq!(p.simulation.cells, model::CellFidelity::Full);
}

#[test]
fn set_with_unknown_table_or_without_equals_sign_is_rejected() {
    assert!(matches!(
        load_with(&["flip.mass_kg=1"]),
        Err(ModelError::Override { .. })
    ));
    assert!(matches!(
        load_with(&["flap.mass_kg"]),
        Err(ModelError::Override { .. })
    ));
}

#[test]
fn unknown_keys_are_all_reported_with_their_path() {
    let lines = problems(&[
        "flap.counterwieght_mass_kg=0.1",
        "actuator.d31_m_per_v=1e-10",
    ]);
    assert!(
        lines
            .iter()
            .any(|l| l.contains("flap.counterwieght_mass_kg") && l.contains("unknown key")),
        "{lines:?}"
    );
    assert!(
        lines
            .iter()
            .any(|l| l.contains("actuator.d31_m_per_v") && l.contains("unknown key")),
        "{lines:?}"
    );
}

#[test]
fn a_value_of_the_wrong_type_names_its_key() {
    assert_rejected(&["flap.mass_kg=\"heavy\""], "flap.mass_kg", "invalid type");
}

#[test]
fn missing_file_is_a_read_error_naming_the_path() {
    let e = model::load_file(std::path::Path::new("/nonexistent/preset.toml"), &[])
        .expect_err("missing");
    assert!(matches!(e, ModelError::Read { .. }));
    assert!(e.to_string().contains("/nonexistent/preset.toml"));
}

#[test]
fn invalid_toml_syntax_is_reported_on_one_line() {
    let e = model::load::from_toml_str("[flap\nmass_kg = ", "bad.toml", &[]).expect_err("syntax");
    assert!(matches!(e, ModelError::Syntax { .. }));
    assert_eq!(e.lines().len(), 1, "{e}");
}

#[test]
fn rule_non_finite_numbers_are_rejected() {
    assert_rejected(
        &["actuator.passive_youngs_modulus_pa=nan"],
        "actuator.passive_youngs_modulus_pa",
        "finite",
    );
    assert_rejected(&["flap.mass_kg=inf"], "flap.mass_kg", "finite");
}

#[test]
fn rule_lengths_widths_and_thicknesses_must_be_positive() {
    assert_rejected(
        &["actuator.element_lengths_m=[0.0135, 0.029, -0.029, 0.029, 0.0135]"],
        "actuator.element_lengths_m[2]",
        "> 0 m",
    );
    assert_rejected(
        &["actuator.passive_width_m=0"],
        "actuator.passive_width_m",
        "> 0 m",
    );
    assert_rejected(
        &["actuator.active_thickness_m=-1e-4"],
        "actuator.active_thickness_m",
        "> 0 m",
    );
    assert_rejected(&["flap.length_m=0"], "flap.length_m", "> 0 m");
}

#[test]
fn rule_densities_and_moduli_must_be_positive() {
    assert_rejected(
        &["actuator.passive_density_kg_m3=0"],
        "actuator.passive_density_kg_m3",
        "> 0 kg/m³",
    );
    assert_rejected(
        &["actuator.active_youngs_modulus_pa=-3e10"],
        "actuator.active_youngs_modulus_pa",
        "> 0 Pa",
    );
}

#[test]
fn rule_masses_must_be_positive_and_the_counterweight_not_negative() {
    assert_rejected(&["flap.mass_kg=-0.058"], "flap.mass_kg", "> 0 kg");
    assert_rejected(
        &["flap.counterweight_mass_kg=-0.01"],
        "flap.counterweight_mass_kg",
        "≥ 0 kg",
    );
    assert!(
        load_with(&["flap.counterweight_mass_kg=0"]).is_ok(),
        "no counterweight is allowed"
    );
}

#[test]
fn rule_damping_grades_must_not_be_negative() {
    assert_rejected(
        &["actuator.passive_damping_grade=-1"],
        "actuator.passive_damping_grade",
        "≥ 0",
    );
    assert_rejected(
        &["actuator.active_damping_grade=-1"],
        "actuator.active_damping_grade",
        "≥ 0",
    );
}

#[test]
fn rule_voltage_must_stay_within_the_mfc_range() {
    assert_rejected(
        &["excitation.voltage_amplitude_v=1600"],
        "excitation.voltage_amplitude_v",
        "-500 … 1500 V",
    );
    assert_rejected(
        &["excitation.voltage_amplitude_v=-600"],
        "excitation.voltage_amplitude_v",
        "-500 … 1500 V",
    );
    assert_rejected(
        &["excitation.voltage_max_v=2000"],
        "excitation.voltage_max_v",
        "MFC",
    );
    // A bipolar sine of 750 V would reach −750 V.
    assert_rejected(
        &["excitation.waveform=\"sine\""],
        "excitation.voltage_amplitude_v",
        "spans",
    );
    assert!(load_with(&["excitation.voltage_amplitude_v=1500"]).is_ok());
}

#[test]
fn rule_frequency_must_be_positive_and_at_most_200_hz() {
    assert_rejected(
        &["excitation.frequency_hz=0"],
        "excitation.frequency_hz",
        "> 0 and ≤ 200 Hz",
    );
    assert_rejected(
        &["excitation.frequency_hz=-1"],
        "excitation.frequency_hz",
        "> 0 and ≤ 200 Hz",
    );
    assert_rejected(
        &["excitation.frequency_hz=250"],
        "excitation.frequency_hz",
        "> 0 and ≤ 200 Hz",
    );
}

#[test]
fn rule_cycles_must_be_within_1_and_10000() {
    assert_rejected(&["excitation.cycles=0"], "excitation.cycles", "1 … 10000");
    assert_rejected(
        &["excitation.cycles=10001"],
        "excitation.cycles",
        "1 … 10000",
    );
}

#[test]
fn rule_time_step_must_be_positive_and_give_20_steps_per_period() {
    assert_rejected(
        &["simulation.time_step_s=0"],
        "simulation.time_step_s",
        "> 0 s",
    );
    assert_rejected(
        &["simulation.time_step_s=-1e-4"],
        "simulation.time_step_s",
        "> 0 s",
    );
    assert_rejected(
        &["excitation.frequency_hz=100", "simulation.time_step_s=1e-3"],
        "simulation.time_step_s",
        "20 steps per period",
    );
    assert!(load_with(&["excitation.frequency_hz=10", "simulation.time_step_s=1e-3"]).is_ok());
}

#[test]
fn rule_element_flags_must_match_the_element_lengths() {
    assert_rejected(
        &["actuator.element_active=[false, true, true]"],
        "actuator.element_active",
        "one entry per element",
    );
}

#[test]
fn rule_at_least_one_element_carries_an_mfc() {
    let n = acmlab::model::Preset::demonstrator()
        .actuator
        .element_active
        .len();
    let none = format!("actuator.element_active=[{}]", vec!["false"; n].join(", "));
    assert_rejected(
        &[none.as_str()],
        "actuator.element_active",
        "at least one element",
    );
}

#[test]
fn rule_counterweight_position_stays_on_the_shaft() {
    assert_rejected(
        &["flap.counterweight_position_m=0.1"],
        "flap.counterweight_position_m",
        "-0.5 … 0 m",
    );
}

#[test]
fn rule_active_cell_refinement_is_bounded() {
    assert_rejected(
        &["simulation.active_cells=0"],
        "simulation.active_cells",
        "1 … 24",
    );
    let p = load_with(&["simulation.active_cells=6"]).expect("valid");
    let d = Derived::new(&p);
    assert_eq!(d.elements.iter().filter(|e| e.active).count(), 6);
    let total: f64 = d.elements.iter().map(|e| e.length_m).sum();
    assert!((total - 0.114).abs() < 1e-12);
}

#[test]
fn all_problems_are_reported_at_once() {
    let lines = problems(&[
        "flap.mass_kg=-1",
        "excitation.frequency_hz=0",
        "excitation.cycles=0",
        "actuator.passive_damping_grade=nan",
    ]);
    assert_eq!(lines.len(), 4, "{lines:#?}");
    for field in [
        "flap.mass_kg",
        "excitation.frequency_hz",
        "excitation.cycles",
        "actuator.passive_damping_grade",
    ] {
        assert!(
            lines.iter().any(|l| l.starts_with(field)),
            "{field} missing in {lines:#?}"
        );
    }
}

#[test]
fn every_enum_name_is_the_same_in_files_on_the_command_line_and_in_errors() {
    use acmlab::model::{CellFidelity, HysteresisKind, Waveform};
    fn check<T>(all: &[T], what: &str)
    where
        T: Copy
            + std::fmt::Display
            + std::str::FromStr<Err = String>
            + serde::Serialize
            + PartialEq
            + std::fmt::Debug,
    {
        for &v in all {
            let serde_name = serde_json::to_string(&v).expect("serialises");
            assert_eq!(serde_name, format!("\"{v}\""), "{what}");
            assert_eq!(v.to_string().parse::<T>().expect("parses"), v);
        }
        let err = "nonsense".parse::<T>().expect_err("refused");
        assert!(err.contains(what), "{err}");
        for v in all {
            assert!(err.contains(&v.to_string()), "{err} lacks {v}");
        }
    }
    check(Waveform::ALL, "waveform");
    check(CellFidelity::ALL, "cell model");
    check(HysteresisKind::ALL, "hysteresis model");
}

#[test]
fn every_number_of_the_schema_is_validated_under_its_own_key() {
    // The validator spells field names itself; this ties each of them to the schema: every
    // float key of the preset, set to NaN, is reported under exactly that key.
    let schema = toml::Table::try_from(Preset::demonstrator()).expect("serialises");
    let mut checked = 0;
    for (table, values) in &schema {
        let toml::Value::Table(values) = values else {
            continue;
        };
        for (key, value) in values {
            if !value.is_float() {
                continue;
            }
            let name = format!("{table}.{key}");
            match model::load(None, &[format!("{name}=nan")]) {
                Err(ModelError::Invalid(problems)) => assert!(
                    problems.iter().any(|p| p.field == name),
                    "{name}=nan reported as {problems:?}"
                ),
                other => panic!("{name}=nan was not refused: {other:?}"),
            }
            checked += 1;
        }
    }
    assert!(checked >= 30, "only {checked} keys checked");
}
