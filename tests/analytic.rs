//! The exact 1-DOF solution (Eq. 13, corrected) against an independent RK4 integration.

use std::f64::consts::TAU;

use acmlab::analytic::{Oscillator, Regime};
use acmlab::excitation::Excitation;
use acmlab::model::Waveform;

mod common;
use common::rk4;

fn max_error_over_stroke(osc: &Oscillator, exc: &Excitation, t_end: f64) -> f64 {
    let gain = 2.668e-8; // stroke per volt of a 29 mm cell, m/V
    let stroke = gain * exc.voltage_amplitude_v;
    let mut worst: f64 = 0.0;
    let fastest = osc.omega0_rad_s * (osc.damping_ratio + (osc.damping_ratio.powi(2) + 1.0).sqrt())
        + TAU * exc.frequency_hz;
    let h = (0.01 / fastest).min(1e-3);
    rk4(osc, exc, gain, t_end, h, |t, s| {
        let exact = osc.response(exc, gain, t).expect("closed form");
        assert!(
            exact.x.is_finite() && exact.v.is_finite(),
            "non-finite at t={t}"
        );
        worst = worst.max((exact.x - s.x).abs());
    });
    worst / stroke
}

fn oscillator(f0: f64, zeta: f64, share: f64) -> Oscillator {
    Oscillator {
        omega0_rad_s: TAU * f0,
        damping_ratio: zeta,
        forcing_damping_share: share,
    }
}

#[test]
fn exact_burst_response_matches_rk4_to_1e6_of_the_stroke_for_all_damping_regimes() {
    let mut largest: f64 = 0.0;
    for zeta in [0.014, 0.15, 0.5, 1.0, 2.0] {
        for fe in [0.5, 1.0, 2.0, 5.0, 10.0] {
            for cycles in [5, 10] {
                let osc = oscillator(0.75, zeta, 1.0);
                let exc = Excitation::pulsating(750.0, fe, cycles);
                let t_end = f64::from(cycles) / fe + 4.0;
                let err = max_error_over_stroke(&osc, &exc, t_end);
                assert!(
                    err <= 1e-6,
                    "ζ={zeta} f={fe} N={cycles}: error {err:e} of the stroke"
                );
                largest = largest.max(err);
            }
        }
    }
    eprintln!("largest difference to RK4 over the 50 cases: {largest:.2e} of the stroke");
}

#[test]
fn exact_response_without_damper_forcing_matches_rk4() {
    for zeta in [0.15, 1.0, 2.0] {
        let osc = oscillator(0.75, zeta, 0.0);
        let exc = Excitation::pulsating(750.0, 2.0, 5);
        let err = max_error_over_stroke(&osc, &exc, 6.0);
        assert!(err <= 1e-6, "ζ={zeta}: {err:e}");
    }
}

#[test]
fn sine_and_step_inputs_match_rk4() {
    let osc = oscillator(0.75, 0.15, 1.0);
    for waveform in [Waveform::Sine, Waveform::Step] {
        let exc = Excitation {
            waveform,
            ..Excitation::pulsating(400.0, 1.3, 4)
        };
        let err = max_error_over_stroke(&osc, &exc, 7.0);
        assert!(err <= 1e-6, "{waveform}: {err:e}");
    }
}

#[test]
fn critical_damping_is_finite_and_continuous_with_its_neighbours() {
    let exc = Excitation::pulsating(750.0, 2.0, 5);
    let g = 2.668e-8;
    for t in [0.0, 0.1, 1.0, 2.5, 2.6, 5.0, 20.0] {
        let at = |z: f64| {
            oscillator(0.75, z, 1.0)
                .response(&exc, g, t)
                .expect("closed form")
                .x
        };
        let (lo, c, hi) = (at(1.0 - 1e-7), at(1.0), at(1.0 + 1e-7));
        assert!(c.is_finite(), "NaN at ζ=1, t={t}");
        // A change of 1e-7 in ζ moves x by far less than 1e-6 of the stroke; a broken
        // limit at ζ = 1 would jump or return NaN.
        assert!(
            (lo - c).abs() < 1e-6 * g * 750.0 && (hi - c).abs() < 1e-6 * g * 750.0,
            "t={t}: {lo} {c} {hi}"
        );
        assert!(
            (lo + hi - 2.0 * c).abs() < 1e-9 * g * 750.0,
            "t={t}: kink at ζ = 1"
        );
    }
}

#[test]
fn decomposition_parts_sum_to_the_response_and_the_step_part_settles_at_half_the_stroke() {
    let osc = oscillator(0.75, 0.15, 1.0);
    let exc = Excitation::pulsating(750.0, 2.0, 20);
    let g = 2.668e-8;
    let stroke = g * 750.0;
    for t in [0.05, 0.7, 2.0, 9.9, 10.1, 14.0] {
        let d = osc.decomposition(&exc, g, t).expect("closed form");
        let x = osc.response(&exc, g, t).expect("closed form").x;
        assert!((d.total() - x).abs() < 1e-12 * stroke, "t={t}");
    }
    let late = osc.decomposition(&exc, g, 9.9).expect("closed form");
    assert!(
        (late.step / (0.5 * stroke) - 1.0).abs() < 0.01,
        "step part {}",
        late.step / stroke
    );
}

#[test]
fn step_part_rises_from_rest_to_half_the_stroke_unlike_the_printed_eq20() {
    // Eq. 20 as printed oscillates about zero; the correct step response has x(0)=0, x(∞)=A/2.
    let osc = oscillator(0.75, 0.15, 1.0);
    let exc = Excitation::pulsating(750.0, 2.0, 1000);
    let d0 = osc.decomposition(&exc, 1.0, 0.0).expect("closed form");
    assert!(d0.step.abs() < 1e-12);
    let d = osc.decomposition(&exc, 1.0, 100.0).expect("closed form");
    assert!((d.step - 375.0).abs() < 1e-6, "{}", d.step);
}

#[test]
fn transmissibility_is_one_at_zero_and_unity_gain_crossover_is_at_sqrt2_without_damper_forcing() {
    let osc = oscillator(0.75, 0.15, 0.0);
    let (h0, lag0) = osc.transmissibility(1e-6);
    assert!((h0 - 1.0).abs() < 1e-9 && lag0.abs() < 1e-6);
    let (h, _) = osc.transmissibility(0.75 * std::f64::consts::SQRT_2);
    // |H(√2)| = 1/√(1 + 8ζ²) for σ = 0; with σ = 1 it is exactly 1.
    assert!(
        (h - 1.0 / (1.0f64 + 8.0 * 0.0225).sqrt()).abs() < 1e-9,
        "{h}"
    );
    let (h1, _) = oscillator(0.75, 0.15, 1.0).transmissibility(0.75 * std::f64::consts::SQRT_2);
    assert!((h1 - 1.0).abs() < 1e-9, "{h1}");
    let (_, lag_res) = osc.transmissibility(0.75);
    assert!((lag_res.to_degrees() - 90.0).abs() < 1e-9);
}

#[test]
fn regimes_split_at_one_and_sqrt2() {
    let osc = oscillator(0.75, 0.15, 1.0);
    assert_eq!(osc.regime(0.5), Regime::UnderCritical);
    assert_eq!(osc.regime(1.0), Regime::OverCriticalAmplified);
    assert_eq!(osc.regime(2.0), Regime::OverCriticalAttenuated);
}

#[test]
fn after_the_burst_the_oscillator_decays_freely_to_zero() {
    let osc = oscillator(0.75, 0.15, 1.0);
    let exc = Excitation::pulsating(750.0, 5.0, 5);
    let x = osc.response(&exc, 1.0, 40.0).expect("closed form").x;
    assert!(x.abs() < 1e-6 * 750.0, "{x}");
}
