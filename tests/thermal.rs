//! Temperature (issue 41, the paper's outlook): the thermal bimorph against its closed form,
//! the reference temperature leaving the model as it was, and a warm run starting at rest.

use acmlab::model::thermal::bimorph_curvature;
use acmlab::model::{CellFidelity, Preset};
use acmlab::sim::thermal::free_cell_curvature_per_m;
use acmlab::sim::{ModalAnalysis, Simulation};

fn at(dt_k: f64) -> Preset {
    let mut p = Preset::demonstrator();
    p.thermal.temperature_c = p.thermal.reference_temperature_c + dt_k;
    p
}

#[test]
fn a_free_active_cell_bends_as_the_two_spring_closed_form_says_condensed_and_full() {
    for fidelity in [CellFidelity::Condensed, CellFidelity::Full] {
        for dt_k in [-40.0, 25.0, 60.0] {
            let p = at(dt_k);
            let closed = bimorph_curvature(&p);
            let built = free_cell_curvature_per_m(&p, fidelity).expect("settles");
            let off = built / closed.model_per_m - 1.0;
            assert!(
                off.abs() < 0.005,
                "{fidelity:?} at ΔT {dt_k} K: κ {built:.6e} 1/m, closed form {:.6e} ({:+.3} %)",
                closed.model_per_m,
                100.0 * off
            );
            // Timoshenko's strip bends the layers too: the model-form gap is stated, not hidden.
            let gap = closed.model_form_gap();
            assert!((0.05..0.4).contains(&gap.abs()), "gap {gap}");
        }
        // Equal expansion bends nothing.
        let mut p = at(60.0);
        p.thermal.active_expansion_per_k = p.thermal.passive_expansion_per_k;
        let k = free_cell_curvature_per_m(&p, fidelity).expect("settles");
        assert!(k.abs() < 1e-9, "{fidelity:?}: κ {k:e} with equal expansion");
    }
}

#[test]
fn the_reference_temperature_is_the_paper_model_bit_for_bit() {
    let plain = Preset::demonstrator();
    // The table written out at its reference, with other coefficients: still the reference.
    let mut written = plain.clone();
    written.thermal.passive_modulus_per_k = -0.004;
    written.thermal.active_expansion_per_k = 9e-6;
    let run = |p: &Preset| {
        let mut sim = Simulation::new(p).expect("builds");
        sim.run_until(0.6).expect("runs");
        sim.recorder().table().clone()
    };
    assert_eq!(run(&plain), run(&written));
    // And a shifted reference with the experiment at it changes nothing either.
    let mut shifted = plain.clone();
    shifted.thermal.reference_temperature_c = 40.0;
    shifted.thermal.temperature_c = 40.0;
    assert_eq!(run(&plain), run(&shifted));
}

#[test]
fn a_warm_mechanism_starts_at_its_own_rest_and_the_mode_moves() {
    for fidelity in [CellFidelity::Condensed, CellFidelity::Full] {
        let mut p = at(50.0);
        p.simulation.cells = fidelity;
        p.excitation.voltage_amplitude_v = 0.0;
        let mut sim = Simulation::new(&p).expect("builds");
        let start = sim.flap_angle_rad();
        sim.run_until(1.0).expect("runs");
        let drift = (sim.flap_angle_rad() - start).to_degrees();
        assert!(
            drift.abs() < 2e-3,
            "{fidelity:?}: the flap drifts {drift:.2e}° from its warm rest"
        );
        // The rest moved: the MFC expands more than the CFC and opens the flap.
        let cold = Simulation::new(&Preset {
            simulation: p.simulation.clone(),
            ..Preset::demonstrator()
        })
        .expect("builds")
        .flap_angle_rad();
        assert!(
            (start - cold).to_degrees() > 1.0,
            "{fidelity:?}: warm {:.3}°, reference {:.3}°",
            start.to_degrees(),
            cold.to_degrees()
        );
    }
    let f = |dt_k: f64| {
        ModalAnalysis::at_voltage(&at(dt_k), 0.0)
            .expect("modes")
            .flap_mode()
            .natural_frequency_hz
    };
    assert!(f(50.0) < f(0.0) && f(0.0) < f(-40.0));
}

#[test]
fn a_temperature_below_absolute_zero_is_refused_naming_the_key() {
    let e = Preset::demonstrator()
        .with_keys(&[(
            "thermal.temperature_c".into(),
            Some(toml::Value::Float(-300.0)),
        )])
        .expect_err("below absolute zero");
    let text = e.to_string();
    assert!(
        text.contains("thermal.temperature_c = -300") && text.contains("absolute zero"),
        "{text}"
    );
    let e = Preset::demonstrator()
        .with_keys(&[
            (
                "thermal.active_modulus_per_k".into(),
                Some(toml::Value::Float(-0.04)),
            ),
            (
                "thermal.temperature_c".into(),
                Some(toml::Value::Float(60.0)),
            ),
        ])
        .expect_err("E_a would turn negative");
    assert!(
        e.to_string().contains("thermal.active_modulus_per_k"),
        "{e}"
    );
}

#[test]
fn the_shipped_thermal_table_is_the_source_tagged_one_and_is_not_written_back() {
    // The asset's [thermal] (with its source tags) is the code's default, so the demonstrator
    // serialises without it: every saved preset and JSON output as before the table existed.
    let asset: toml::Table = acmlab::model::load::DEMONSTRATOR_TOML
        .parse()
        .expect("asset TOML");
    let table: acmlab::model::ThermalTable = asset
        .get("thermal")
        .cloned()
        .expect("[thermal] in the asset")
        .try_into()
        .expect("a thermal table");
    assert_eq!(table, acmlab::model::ThermalTable::default());
    let p = Preset::demonstrator();
    assert!(!p.to_toml_string().contains("[thermal]"));
    assert!(p.keys().iter().any(|k| k == "thermal.temperature_c"));
    let warm = p
        .with_keys(&[(
            "thermal.temperature_c".into(),
            Some(toml::Value::Float(60.0)),
        )])
        .expect("a warm day");
    assert!(warm.to_toml_string().contains("temperature_c = 60"));
}
