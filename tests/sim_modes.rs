//! Modal analysis: the eigen-solver on a 2-DOF system with known eigenvalues, symmetric
//! matrices of the linearised mechanism, the flap mode against free decays of the rapier model
//! (at the start, at a held voltage, with a heavier counterweight), and the derived 1-DOF
//! analogue against the value the old presets stored.

use acmlab::analysis::identify_free_decay;
use acmlab::excitation::Excitation;
use acmlab::model::{self, Preset, Waveform};
use acmlab::sim::modes::modes_of;
use acmlab::sim::{FlapAnalogue, LinearModel, ModalAnalysis, SimOptions, Simulation};
use nalgebra::{DMatrix, DVector};

#[test]
fn a_two_dof_chain_has_its_textbook_eigenvalues() {
    // m1 = 2, m2 = 1, k1 = 300, k2 = 100; proportional damping C = α·K gives ζ_i = α·ω_i/2.
    let (m1, m2, k1, k2, alpha): (f64, f64, f64, f64, f64) = (2.0, 1.0, 300.0, 100.0, 0.004);
    let m = DMatrix::from_row_slice(2, 2, &[m1, 0.0, 0.0, m2]);
    let k = DMatrix::from_row_slice(2, 2, &[k1 + k2, -k2, -k2, k2]);
    let c = &k * alpha;
    // det(K − ω²M) = 0: m1·m2·ω⁴ − (m1·k2 + m2·(k1 + k2))·ω² + k1·k2 = 0.
    let b = m1 * k2 + m2 * (k1 + k2);
    let disc = (b * b - 4.0 * m1 * m2 * k1 * k2).sqrt();
    let w2 = [(b - disc) / (2.0 * m1 * m2), (b + disc) / (2.0 * m1 * m2)];
    let modes = modes_of(
        &m,
        &c,
        &k,
        |v: &DVector<f64>| v[0] * v[0],
        |v| v.iter().copied().collect(),
    )
    .expect("solves");
    assert_eq!(modes.len(), 2);
    for (mode, w2) in modes.iter().zip(w2) {
        let w = w2.sqrt();
        let f = w / std::f64::consts::TAU;
        let zeta = alpha * w / 2.0;
        assert!(
            (mode.natural_frequency_hz / f - 1.0).abs() < 1e-9,
            "{mode:?} vs {f}"
        );
        assert!((mode.undamped_frequency_hz / f - 1.0).abs() < 1e-9);
        assert!(
            (mode.damping_ratio / zeta - 1.0).abs() < 1e-9,
            "{mode:?} vs ζ {zeta}"
        );
        let fd = f * (1.0 - zeta * zeta).sqrt();
        assert!((mode.damped_frequency_hz / fd - 1.0).abs() < 1e-9);
        assert!(!mode.damping_estimated);
    }
    // Shapes: the lower mode moves both masses the same way, the upper one against each other.
    assert!(modes[0].shape[0] * modes[0].shape[1] > 0.0);
    assert!(modes[1].shape[0] * modes[1].shape[1] < 0.0);
}

#[test]
fn an_over_damped_mode_is_reported_with_its_pair_of_real_poles() {
    let m = DMatrix::from_row_slice(1, 1, &[1.0]);
    let k = DMatrix::from_row_slice(1, 1, &[100.0]);
    let c = DMatrix::from_row_slice(1, 1, &[60.0]); // ζ = 3
    let modes = modes_of(&m, &c, &k, |_| 1.0, |v| v.iter().copied().collect()).expect("solves");
    assert!(
        (modes[0].damping_ratio - 3.0).abs() < 1e-9,
        "{:?}",
        modes[0]
    );
    assert!((modes[0].natural_frequency_hz - 10.0 / std::f64::consts::TAU).abs() < 1e-9);
    assert_eq!(modes[0].damped_frequency_hz, 0.0);
}

#[test]
fn the_linearised_mechanism_has_symmetric_positive_mass_and_stiffness() {
    for v in [0.0, 375.0, 750.0] {
        let lin = LinearModel::condensed(&Preset::demonstrator(), v).expect("linearises");
        let m = &lin.mass;
        let asym = (m - m.transpose()).amax() / m.amax();
        assert!(asym < 1e-14, "mass asymmetry {asym}");
        assert!(
            lin.stiffness_asymmetry < 1e-5,
            "Hessian asymmetry {}",
            lin.stiffness_asymmetry
        );
        assert_eq!(lin.degrees_of_freedom(), lin.coordinate_names.len() - 2);
        assert!(
            lin.reduced_mass.clone().cholesky().is_some(),
            "M_r positive definite"
        );
        // Every coordinate of the basis satisfies the closure: J·N = 0 is checked through the
        // static gain, which must equal the secant slope of the nonlinear statics.
        let dv = 1.0;
        let phi = |u: f64| {
            acmlab::sim::statics::static_flap_angle_rad(&Preset::demonstrator(), u)
                .expect("statics")
        };
        let secant = (phi(v + dv) - phi(v - dv)) / (2.0 * dv);
        let tangent = lin.static_gain_rad_per_v();
        assert!(
            (tangent / secant - 1.0).abs() < 1e-4,
            "{v} V: tangent {tangent} vs statics {secant}"
        );
    }
}

/// (damped frequency Hz, ζ) of the rapier model's free decay after a small step about a held voltage.
fn identified_mode(p: &Preset, held_v: f64, periods_s: f64) -> (f64, f64, f64) {
    let mut sim = Simulation::with_options(p, SimOptions::from_preset(p)).expect("builds");
    let phi0 = sim.settle_at(held_v).expect("settles");
    sim.set_excitation(Excitation {
        waveform: Waveform::Step,
        voltage_amplitude_v: held_v + 2.0,
        ..sim.excitation().clone()
    });
    // Five periods: long enough to identify, short enough that the decay is not all noise.
    sim.run_until(5.0 * periods_s).expect("runs");
    let r = sim.recorder();
    let (t, y) = (
        r.series("t_s").expect("t"),
        r.series("flap_deg").expect("flap"),
    );
    let fit = identify_free_decay(&t, &y).expect("a free decay");
    (fit.damped_frequency_hz, fit.damping_ratio, phi0)
}

fn assert_matches(p: &Preset, held_v: f64) {
    let modal = ModalAnalysis::at_voltage(p, held_v).expect("modes");
    let m = modal.flap_mode();
    let (fd, zeta, phi0) = identified_mode(p, held_v, 1.0 / m.damped_frequency_hz);
    assert!(
        (fd / m.damped_frequency_hz - 1.0).abs() <= 0.005,
        "{held_v} V: simulated f_d {fd} Hz vs linearised {} Hz",
        m.damped_frequency_hz
    );
    assert!(
        (zeta / m.damping_ratio - 1.0).abs() <= 0.05,
        "{held_v} V: simulated ζ {zeta} vs linearised {}",
        m.damping_ratio
    );
    let eq = modal.equilibrium_flap_angle_rad();
    assert!(
        (phi0 - eq).abs() < 1e-3_f64.to_radians(),
        "equilibrium {phi0} vs {eq} rad"
    );
}

#[test]
fn the_flap_mode_matches_the_free_decay_of_the_rapier_model_at_the_start() {
    assert_matches(&Preset::demonstrator(), 0.0);
}

#[test]
fn the_flap_mode_matches_the_free_decay_at_a_held_voltage() {
    let p = Preset::demonstrator();
    assert_matches(&p, 375.0);
    // ... and it has softened: the operating point's mode is well below the start's.
    let start = ModalAnalysis::at_voltage(&p, 0.0).expect("modes");
    let held = ModalAnalysis::at_voltage(&p, 375.0).expect("modes");
    assert!(
        held.flap_mode().natural_frequency_hz < 0.9 * start.flap_mode().natural_frequency_hz,
        "no softening: {} vs {} Hz",
        held.flap_mode().natural_frequency_hz,
        start.flap_mode().natural_frequency_hz
    );
}

#[test]
fn a_heavier_counterweight_moves_equilibrium_and_flap_mode_as_the_simulation_does() {
    let mut p = Preset::demonstrator();
    p.flap.counterweight_mass_kg *= 1.15;
    let p = p.validated().expect("valid");
    assert_matches(&p, 0.0);
    let start = ModalAnalysis::at_voltage(&p, 0.0).expect("modes");
    let default = ModalAnalysis::at_voltage(&Preset::demonstrator(), 0.0).expect("modes");
    assert!(start.equilibrium_flap_angle_rad().abs() > 1.0_f64.to_radians());
    assert!(
        (start.flap_mode().natural_frequency_hz / default.flap_mode().natural_frequency_hz - 1.0)
            .abs()
            > 0.05,
        "the flap mode did not move"
    );
}

#[test]
fn the_derived_analogue_equals_what_the_old_presets_stored() {
    // The old preset (shared/design) stored [analytic] f0 and ζ; it still loads, they are ignored.
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/design/demonstrator.toml");
    let old = model::load_file(&path, &[]).expect("an old preset loads");
    let stored_f0 = old.analytic.natural_frequency_hz.expect("stored f0");
    let stored_zeta = old.analytic.damping_ratio.expect("stored ζ");
    assert!(old.analytic.notice().is_some_and(|n| n.contains("ignored")));
    let a = FlapAnalogue::of(&old).expect("analogue");
    assert!(
        (a.start.natural_frequency_hz / stored_f0 - 1.0).abs() <= 0.002,
        "derived f0 {} vs stored {stored_f0}",
        a.start.natural_frequency_hz
    );
    assert!(
        (a.start.damping_ratio / stored_zeta - 1.0).abs() <= 0.002,
        "derived ζ {} vs stored {stored_zeta}",
        a.start.damping_ratio
    );
    // With the override the stored values are used, and said so.
    let forced =
        model::load_file(&path, &["analytic.override_flap_mode=true".into()]).expect("loads");
    let f = FlapAnalogue::of(&forced).expect("analogue");
    assert_eq!(f.natural_frequency_hz, stored_f0);
    assert!(f.source_text().contains("override"));
}

#[test]
fn the_overlay_follows_the_counterweight() {
    let mut p = Preset::demonstrator();
    let before = FlapAnalogue::of(&p).expect("analogue").natural_frequency_hz;
    p.flap.counterweight_mass_kg *= 1.15;
    let after = FlapAnalogue::of(&p).expect("analogue").natural_frequency_hz;
    assert!((after / before - 1.0).abs() > 0.05, "{before} → {after} Hz");
}
