use super::closed_form::{damped_period_s, half_period_decay};
use super::*;

const F: f64 = 0.65;

fn assert_rel(a: f64, b: f64, tol: f64, what: &str) {
    assert!(
        (a - b).abs() <= tol * b.abs().max(1e-300),
        "{what}: {a} vs {b}"
    );
}

#[test]
fn zv_zvd_zvdd_equal_their_closed_forms() {
    for zeta in [0.0, 0.02, 0.05, 0.2] {
        let k = half_period_decay(zeta);
        let td = 1.0 / (F * (1.0 - zeta * zeta).sqrt());
        let cases: [(ShaperKind, Vec<f64>); 3] = [
            (ShaperKind::Zv, vec![1.0, k]),
            (ShaperKind::Zvd, vec![1.0, 2.0 * k, k * k]),
            (ShaperKind::Zvdd, vec![1.0, 3.0 * k, 3.0 * k * k, k * k * k]),
        ];
        for (kind, raw) in cases {
            let n = raw.len() as i32 - 1;
            let s = design(kind, mode(zeta), 0.05, None).expect("designs");
            assert_eq!(s.len(), raw.len(), "{kind}");
            for (i, (imp, r)) in s.iter().zip(&raw).enumerate() {
                assert_rel(imp.amplitude, r / (1.0 + k).powi(n), 1e-12, "amplitude");
                if i > 0 {
                    assert_rel(imp.time_s, i as f64 * td / 2.0, 1e-12, "time");
                }
            }
            assert!(residual_vibration(&s, F, zeta) < 1e-12, "{kind} ζ={zeta}");
        }
    }
}

fn mode(zeta: f64) -> ModeSpec {
    ModeSpec {
        natural_frequency_hz: F,
        damping_ratio: zeta,
    }
}

#[test]
fn mzv_cancels_the_mode_within_three_quarters_of_a_period() {
    for zeta in [0.0, 0.05, 0.3] {
        let s = design(ShaperKind::Mzv, mode(zeta), 0.05, None).expect("designs");
        assert!(residual_vibration(&s, F, zeta) < 1e-12);
        assert_rel(
            s[2].time_s,
            0.75 * damped_period_s(F, zeta),
            1e-12,
            "length",
        );
        assert_rel(s.iter().map(|i| i.amplitude).sum(), 1.0, 1e-14, "sum");
    }
}

/// d(V²)/dω at ratio r, by the analytic derivative.
fn slope(s: &[Impulse], r: f64, zeta: f64) -> f64 {
    let (c, dc) = residual::residual_and_derivative(s, std::f64::consts::TAU * F * r, zeta);
    2.0 * (c.conj() * dc).re
}

#[test]
fn hump_shapers_meet_their_defining_constraints() {
    for humps in 1..=3 {
        for zeta in [0.0, 0.03, 0.1] {
            let v_tol = 0.05;
            let s = hump::extra_insensitive(F, zeta, v_tol, humps).expect("solves");
            assert_eq!(s.impulses.len(), humps + 2);
            assert_eq!(s.hump_ratios.len(), humps);
            let sum: f64 = s.impulses.iter().map(|i| i.amplitude).sum();
            assert!((sum - 1.0).abs() < 1e-12);
            for &r in &s.hump_ratios {
                let v = residual_vibration(&s.impulses, r * F, zeta);
                assert!(
                    (v - v_tol).abs() < 1e-9,
                    "{humps} humps ζ={zeta}: V={v} at {r}"
                );
                // A stationary point that is a maximum.
                assert!(slope(&s.impulses, r, zeta).abs() < 1e-9);
                for d in [-0.01, 0.01] {
                    assert!(residual_vibration(&s.impulses, (r + d) * F, zeta) < v_tol);
                }
            }
            for &r in &s.zero_ratios {
                let v = residual_vibration(&s.impulses, r * F, zeta);
                assert!(v < 1e-9, "{humps} humps ζ={zeta}: V={v} at zero {r}");
            }
            // Even hump counts put a zero at the design frequency, odd ones a hump.
            let at_design = residual_vibration(&s.impulses, F, zeta);
            let expected = if humps % 2 == 0 { 0.0 } else { v_tol };
            assert!((at_design - expected).abs() < 1e-9, "{humps}: {at_design}");
        }
    }
}

#[test]
fn undamped_hump_shapers_equal_singhoses_closed_forms() {
    let v: f64 = 0.05;
    let ei = hump::extra_insensitive(F, 0.0, v, 1).expect("ei");
    let want = [(1.0 + v) / 4.0, (1.0 - v) / 2.0, (1.0 + v) / 4.0];
    for (i, w) in ei.impulses.iter().zip(want) {
        assert_rel(i.amplitude, w, 1e-9, "EI");
    }
    let x = (v * v * ((1.0 - v * v).sqrt() + 1.0)).cbrt();
    let a1 = (3.0 * x * x + 2.0 * x + 3.0 * v * v) / (16.0 * x);
    let ei2 = hump::extra_insensitive(F, 0.0, v, 2).expect("ei2");
    for (i, w) in ei2.impulses.iter().zip([a1, 0.5 - a1, 0.5 - a1, a1]) {
        assert_rel(i.amplitude, w, 1e-9, "EI2");
    }
    let b1 = (1.0 + 3.0 * v + 2.0 * (2.0 * v * (v + 1.0)).sqrt()) / 16.0;
    let b2 = (1.0 - v) / 4.0;
    let ei3 = hump::extra_insensitive(F, 0.0, v, 3).expect("ei3");
    for (i, w) in ei3
        .impulses
        .iter()
        .zip([b1, b2, 1.0 - 2.0 * (b1 + b2), b2, b1])
    {
        assert_rel(i.amplitude, w, 1e-9, "EI3");
    }
    for (k, i) in ei3.impulses.iter().enumerate() {
        assert_rel(i.time_s + 1.0, 1.0 + k as f64 * 0.5 / F, 1e-9, "EI3 time");
    }
}

#[test]
fn insensitivity_widths_at_five_percent_are_the_literatures() {
    // The literature's values (Singhose) and the exact ones of the defining constraints: the
    // ZVD and two-hump EI values printed in tables are rounded up a little.
    let cases = [
        (ShaperKind::Zv, 0.0637, 0.063689),
        (ShaperKind::Zvd, 0.288, 0.287133),
        (ShaperKind::Ei, 0.3992, 0.399451),
        (ShaperKind::Ei2, 0.7262, 0.724544),
    ];
    for (kind, literature, exact) in cases {
        let s = design(kind, mode(0.0), 0.05, None).expect("designs");
        let w = insensitivity_width(&s, F, 0.0, 0.05);
        assert!((w - exact).abs() < 2e-5, "{kind}: {w} vs {exact}");
        assert!(
            (w - literature).abs() < 0.002,
            "{kind}: {w} vs {literature}"
        );
    }
}

/// The vibration envelope of x'' + 2ζωx' + ω²x = ω²·u(t) after a unit step shaped by
/// `impulses`, at the last impulse, over the unshaped step's envelope at its start: RK4 over
/// each stretch between impulses.
fn time_domain_residual(impulses: &[Impulse], f_hz: f64, zeta: f64) -> f64 {
    let w = std::f64::consts::TAU * f_hz;
    let rhs = |x: f64, v: f64, u: f64| (v, w * w * (u - x) - 2.0 * zeta * w * v);
    let (mut x, mut v, mut u) = (0.0, 0.0, 0.0);
    let mut t = 0.0;
    for i in impulses {
        let n = 4000;
        let h = (i.time_s - t) / n as f64;
        for _ in 0..n {
            let k1 = rhs(x, v, u);
            let k2 = rhs(x + 0.5 * h * k1.0, v + 0.5 * h * k1.1, u);
            let k3 = rhs(x + 0.5 * h * k2.0, v + 0.5 * h * k2.1, u);
            let k4 = rhs(x + h * k3.0, v + h * k3.1, u);
            x += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
            v += h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        }
        t = i.time_s;
        u += i.amplitude;
    }
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let e = x - u;
    let q = (v + zeta * w * e) / wd;
    (e * e + q * q).sqrt() * (1.0 - zeta * zeta).sqrt()
}

#[test]
fn the_residual_function_equals_a_time_domain_simulation() {
    let zeta = 0.05;
    for kind in [
        ShaperKind::Zv,
        ShaperKind::Zvd,
        ShaperKind::Ei,
        ShaperKind::Ei2,
    ] {
        let s = design(kind, mode(zeta), 0.05, None).expect("designs");
        for r in [0.7, 0.9, 1.0, 1.1, 1.35] {
            let formula = residual_vibration(&s, r * F, zeta);
            let simulated = time_domain_residual(&s, r * F, zeta);
            assert!(
                (formula - simulated).abs() < 1e-3,
                "{kind} r={r}: {formula} vs {simulated}"
            );
        }
    }
    // The unshaped step: the same measure gives 1 at the start.
    let one = [Impulse {
        time_s: 0.0,
        amplitude: 1.0,
    }];
    assert!((time_domain_residual(&one, F, zeta) - 1.0).abs() < 1e-9);
}

#[test]
fn si_holds_the_tolerance_over_its_band_and_is_shorter_than_a_hump_shaper_that_does() {
    let zeta = 0.04;
    let band = (0.53, 0.78);
    let s = design(ShaperKind::Si, mode(zeta), 0.05, Some(band)).expect("designs");
    assert!(s.iter().all(|i| i.amplitude > 0.0));
    assert!((s.iter().map(|i| i.amplitude).sum::<f64>() - 1.0).abs() < 1e-12);
    let worst = band::largest_residual(&s, band, zeta, 2001);
    assert!(worst <= 0.0501, "worst {worst}");
    // Three humps at the band's middle hold it too, but last two damped periods.
    let mid = ModeSpec {
        natural_frequency_hz: 0.5 * (band.0 + band.1),
        damping_ratio: zeta,
    };
    let ei3 = design(ShaperKind::Ei3, mid, 0.05, None).expect("ei3");
    let duration = |s: &[Impulse]| s.last().map_or(0.0, |i| i.time_s);
    assert!(
        duration(&s) < duration(&ei3),
        "{} vs {}",
        duration(&s),
        duration(&ei3)
    );
}

#[test]
fn a_mode_that_does_not_vibrate_is_refused() {
    for (f, z) in [
        (0.65, 1.0),
        (0.65, 1.5),
        (0.65, f64::NAN),
        (0.0, 0.05),
        (-1.0, 0.05),
    ] {
        let m = ModeSpec {
            natural_frequency_hz: f,
            damping_ratio: z,
        };
        assert!(design(ShaperKind::Zvd, m, 0.05, None).is_err(), "{f} {z}");
    }
}

#[test]
fn two_modes_are_shaped_by_the_convolution_of_their_shapers() {
    let modes = [
        mode(0.05),
        ModeSpec {
            natural_frequency_hz: 3.1,
            damping_ratio: 0.02,
        },
    ];
    let t = design_for_modes(ShaperKind::Zvd, &modes, 0.05, None).expect("designs");
    assert_eq!(t.impulses().len(), 9);
    for m in modes {
        assert!(residual_vibration(t.impulses(), m.natural_frequency_hz, m.damping_ratio) < 1e-12);
    }
}
