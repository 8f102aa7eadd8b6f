//! A simulation's copy steps on bit for bit like the original: its rapier sets (bodies, joints
//! and their warm-start impulses, islands) are copied and its pipelines made new, and so are the
//! drive's hysteresis and creep history, the springs' Maxwell branches and the bearing friction.
//! The FMU's in-process state (`fmi2GetFMUstate`) is such a copy.

use acmlab::model::{CellFidelity, Preset};

use acmlab::sim::{SimOptions, Simulation};

/// The flap angle at every step from `sim` to `until_s`, rad.
fn run_to(sim: &mut Simulation, until_s: f64) -> Vec<f64> {
    let mut out = Vec::new();
    while sim.time_s() < until_s - 1e-12 {
        sim.step().expect("a step");
        out.push(sim.flap_angle_rad());
    }
    out
}

fn check(name: &str, preset: &Preset) {
    let options = SimOptions::from_preset(preset);
    let mut original = Simulation::with_options(preset, options).expect("built");
    run_to(&mut original, 1.3);
    let mut copy = original.clone();
    let a = run_to(&mut original, 3.0);
    let b = run_to(&mut copy, 3.0);
    assert!(!a.is_empty());
    assert_eq!(a.len(), b.len(), "{name}");
    for (k, (x, y)) in a.iter().zip(&b).enumerate() {
        assert_eq!(
            x.to_bits(),
            y.to_bits(),
            "{name}: step {k} after the copy: {x} vs {y}"
        );
    }
    // And the copy of a copy, taken later, from the same instant as a fresh run.
    let mut fresh = Simulation::with_options(preset, options).expect("built");
    let f = run_to(&mut fresh, 3.0);
    assert_eq!(
        f.last().map(|v| v.to_bits()),
        a.last().map(|v| v.to_bits()),
        "{name}: unbroken"
    );
}

#[test]
fn a_copy_steps_on_bit_for_bit_condensed_and_full() {
    let mut p = Preset::demonstrator();
    p.excitation.frequency_hz = 2.0;
    check("condensed", &p);
    p.simulation.cells = CellFidelity::Full;
    check("full cells", &p);
}

#[test]
fn a_copy_keeps_the_hysteresis_the_maxwell_branches_and_the_friction() {
    let hysteresis = acmlab::model::load::from_toml_str(
        include_str!("../assets/demonstrator-hysteresis.toml"),
        "assets/demonstrator-hysteresis.toml",
        &[],
    )
    .expect("the hysteresis preset");
    check("hysteresis", &hysteresis);
    let p = acmlab::model::load::from_toml_str(
        acmlab::model::load::DEMONSTRATOR_TOML,
        "demonstrator",
        &[
            "viscoelastic.passive_moduli=[0.3,0.2]".to_string(),
            "viscoelastic.passive_times_s=[0.01,0.1]".to_string(),
            "damping.bearing_friction_n_m=0.002".to_string(),
        ],
    )
    .expect("keys");
    check("Prony series and friction", &p);
}
