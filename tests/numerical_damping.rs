//! The discrete-map damping meter (eigenvalues of the scheme's one-step map on the linearised
//! mechanism) against the free-decay meter (identified free decays of the rapier model at dt
//! and dt/4), with the shipped scheme and with rapier's plain backward Euler (β = γ = 0).

use acmlab::model;
use acmlab::sim::numerical_damping::{discrete_map, measure_free_decay};
use acmlab::sim::{ModalAnalysis, SimOptions};

/// ζ(dt) − ζ(dt/4) of the discrete map, the quantity the free-decay meter measures.
fn discrete_difference(preset: &model::Preset, o: SimOptions) -> f64 {
    let coarse = discrete_map(preset, o).expect("meter");
    let fine = discrete_map(
        preset,
        SimOptions {
            time_step_s: o.time_step_s / 4.0,
            ..o
        },
    )
    .expect("meter");
    coarse.zeta_at_step - fine.zeta_at_step
}

#[test]
fn the_discrete_map_meter_agrees_with_the_free_decays() {
    let preset = model::Preset::demonstrator();
    for (beta, gamma, dt) in [(1.0, 1.0, 2e-3), (1.0, 1.0, 4e-3), (0.0, 0.0, 2e-3)] {
        let o = SimOptions {
            time_step_s: dt,
            damping_compensation: beta,
            damping_centering: gamma,
            ..SimOptions::from_preset(&preset)
        };
        let decay = measure_free_decay(&preset, o).expect("free decays");
        let map = discrete_difference(&preset, o);
        let fast = discrete_map(&preset, o).expect("meter");
        eprintln!(
            "β {beta} γ {gamma} dt {dt}: free decays {:+.3e}, discrete map {map:+.3e} (vs continuous {:+.3e}), ζ {:.5} vs {:.5}",
            decay.numerical(),
            fast.numerical(),
            decay.zeta_reference,
            fast.zeta_reference
        );
        // The free decays carry a floor of ≈ 1.2e-4 that does not scale with dt (measured: the
        // same +1.2e-4 at 2 and 4 ms with the shipped scheme, where the map gives −7e-6 and
        // −3e-5): identification of a nonlinear, pin-closed model over three periods. Backward
        // Euler's +3.8e-3 must be reproduced to that floor.
        assert!(
            (decay.numerical() - map).abs() < 2e-4 + 0.05 * map.abs(),
            "β {beta} γ {gamma} dt {dt}: free decays {:+.3e}, discrete map {map:+.3e}",
            decay.numerical()
        );
        assert!((decay.zeta_reference - fast.zeta_reference).abs() < 2e-3);
    }
}

#[test]
fn the_discrete_map_meter_sees_backward_eulers_damping_grow_with_dt() {
    let preset = model::Preset::demonstrator();
    let modal = ModalAnalysis::at_voltage(&preset, 0.0).expect("modes");
    let zeta = modal.flap_mode().damping_ratio;
    let at = |dt: f64| {
        let o = SimOptions {
            time_step_s: dt,
            damping_compensation: 0.0,
            damping_centering: 0.0,
            ..SimOptions::from_preset(&preset)
        };
        discrete_map(&preset, o).expect("meter").numerical()
    };
    // Backward Euler adds ≈ ω·dt/2 of ζ: positive, first order in dt.
    let (a, b) = (at(1e-3), at(2e-3));
    let w = std::f64::consts::TAU * modal.flap_mode().natural_frequency_hz;
    assert!(a > 0.0 && b > 0.0, "{a} {b}");
    assert!((b / a - 2.0).abs() < 0.1, "{a} {b}");
    assert!(
        (b / (0.5 * w * 2e-3) - 1.0).abs() < 0.3,
        "{b} vs ω·dt/2 (ζ {zeta})"
    );
}
