//! Dynamics of the multibody model against MODEL.md §3–4 (the behaviour the paper saw), the
//! energy balance, determinism and the agreement of the two cell models.

use acmlab::analysis::spectrum::dominant_frequency_hz;
use acmlab::analysis::{
    ResponseSummary, fit_free_decay, fit_harmonic, identify_free_decay, summarize,
};
use acmlab::model::{CellFidelity, Preset};
use acmlab::sim::FlapAnalogue;
use acmlab::sim::{SimOptions, Simulation};

fn preset(voltage: f64, frequency: f64, cycles: i64) -> Preset {
    let mut p = Preset::demonstrator();
    p.excitation.voltage_amplitude_v = voltage;
    p.excitation.frequency_hz = frequency;
    p.excitation.cycles = cycles;
    p
}

/// Runs `p` for `decay_s` after the burst; returns the simulation.
fn run(p: &Preset, decay_s: f64) -> Simulation {
    let mut sim = Simulation::new(p).expect("builds");
    let end = p.excitation.cycles as f64 / p.excitation.frequency_hz;
    sim.run_until(end + decay_s).expect("runs");
    sim
}

fn series(sim: &Simulation) -> (Vec<f64>, Vec<f64>) {
    let r = sim.recorder();
    (
        r.series("t_s").expect("t"),
        r.series("flap_deg").expect("flap"),
    )
}

fn summary(sim: &Simulation) -> ResponseSummary {
    let (t, y) = series(sim);
    summarize(
        &t,
        &y,
        sim.excitation(),
        &FlapAnalogue::for_excitation(sim.preset(), sim.excitation())
            .expect("flap mode")
            .oscillator(),
    )
}

/// (damped frequency, ζ) of the small-amplitude free decay after a 30 V burst.
fn linear_mode(p: &Preset) -> (f64, f64) {
    let mut q = p.clone();
    q.excitation.voltage_amplitude_v = 30.0;
    q.excitation.frequency_hz = 2.0;
    q.excitation.cycles = 5;
    let sim = Simulation::with_options(&q, SimOptions::from_preset(&q))
        .and_then(|mut s| s.run_until(8.5).map(|_| s))
        .expect("runs");
    let (t, y) = series(&sim);
    let start = t.partition_point(|&x| x <= 2.5);
    let fit = fit_free_decay(&t[start..], &y[start..]).expect("a decay");
    (fit.damped_frequency_hz, fit.damping_ratio)
}

#[test]
fn linearised_flap_mode_is_0_750_hz_with_damping_ratio_0_150() {
    let (f, zeta) = linear_mode(&Preset::demonstrator());
    assert!((f / 0.750 - 1.0).abs() <= 0.03, "f_d = {f} Hz");
    assert!((zeta / 0.150 - 1.0).abs() <= 0.15, "ζ = {zeta}");
}

#[test]
fn free_oscillation_after_a_750_v_burst_is_about_0_75_hz() {
    for frequency in [2.0, 5.0] {
        let sim = run(&preset(750.0, frequency, 10), 6.0);
        let free = summary(&sim).free_oscillation.expect("identified");
        assert!(
            (0.72..=0.79).contains(&free.damped_frequency_hz),
            "{frequency} Hz burst: {free:?}"
        );
        assert!(
            (0.12..=0.18).contains(&free.damping_ratio),
            "{frequency} Hz burst: {free:?}"
        );
    }
}

#[test]
fn over_critical_bursts_open_the_flap_to_about_half_the_stroke() {
    for frequency in [2.0, 5.0, 10.0] {
        let sim = run(&preset(750.0, frequency, 10), 0.5);
        let s = summary(&sim);
        assert!(
            (9.0..=13.5).contains(&s.mean),
            "{frequency} Hz: mean opening {}°",
            s.mean
        );
    }
}

#[test]
fn at_2_hz_the_flap_oscillates_about_one_to_two_degrees_around_the_mean() {
    let sim = run(&preset(750.0, 2.0, 10), 0.5);
    let a = summary(&sim).amplitude.expect("harmonic");
    assert!((0.8..=2.2).contains(&a), "±{a}°");
}

#[test]
fn at_5_and_10_hz_the_forced_oscillation_is_small() {
    for frequency in [5.0, 10.0] {
        let sim = run(&preset(750.0, frequency, 10), 0.5);
        let a = summary(&sim).amplitude.expect("harmonic");
        assert!(a < 0.5, "{frequency} Hz: ±{a}°");
    }
}

#[test]
fn at_2_hz_the_free_oscillation_is_visible_in_the_first_cycles() {
    let sim = run(&preset(750.0, 2.0, 10), 0.0);
    let (t, y) = series(&sim);
    let end = t.partition_point(|&x| x <= 2.5); // the first five cycles
    let (t, y) = (&t[..end], &y[..end]);
    let forced = fit_harmonic(t, y, 2.0, None).expect("fit");
    let w = std::f64::consts::TAU * 2.0;
    let rest: Vec<f64> = t
        .iter()
        .zip(y)
        .map(|(&ti, &yi)| {
            yi - forced.mean - forced.phasor.0 * (w * ti).cos() + forced.phasor.1 * (w * ti).sin()
        })
        .collect();
    let f = dominant_frequency_hz(t, &rest, 0.3, 1.5).expect("a component");
    let rms = (rest.iter().map(|v| v * v).sum::<f64>() / rest.len() as f64).sqrt();
    assert!(
        (0.55..=0.95).contains(&f),
        "what is left beside the 2 Hz harmonic oscillates at {f} Hz"
    );
    assert!(
        rms > forced.amplitude,
        "free part {rms}° RMS vs forced ±{}°",
        forced.amplitude
    );
}

#[test]
fn after_the_last_cycle_the_flap_drops_back_to_horizontal_within_6_s() {
    for frequency in [1.0, 2.0] {
        let sim = run(&preset(750.0, frequency, 5), 6.0);
        let final_deg = sim.flap_angle_rad().to_degrees();
        assert!(final_deg.abs() < 0.5, "{frequency} Hz: {final_deg}°");
    }
}

#[test]
fn under_critical_excitation_follows_the_voltage_in_phase_and_amplified() {
    let sim = run(&preset(750.0, 0.5, 5), 0.0);
    let s = summary(&sim);
    let lag = s.phase_lag_deg.expect("harmonic");
    assert!(lag.abs() < 45.0, "lag {lag}°");
    // The static harmonic would be ±10°: amplified ×1.7–2 at r = 0.67, peaks 30–38°.
    let a = s.amplitude.expect("harmonic");
    assert!((15.0..=24.0).contains(&a), "±{a}°");
    assert!((30.0..=38.0).contains(&s.peak), "peak {}°", s.peak);
}

#[test]
fn exciter_work_balances_energy_change_and_dissipation() {
    let sim = run(&preset(750.0, 2.0, 5), 1.0);
    let e = sim.energies();
    let residual = e.residual_j(sim.initial_mechanical_energy_j());
    assert!(e.exciter_work_j > 0.0);
    // The book (book/src/model.md): 0.005 % of the work.
    assert!(
        residual.abs() <= 1e-4 * e.exciter_work_j,
        "{e:?}, residual {residual} ({:.4} % of the work)",
        100.0 * residual / e.exciter_work_j
    );
}

/// A free decay after a one-cycle burst (it ends at 0 V with zero rate) run at `dt_s`: the
/// mechanical energy lost from 1 s on (from the recorded states) and the dissipation integrated
/// from the recorded bend rates and the element dampers of Eq. 3 and 6, J.
fn free_decay_energies(dt_s: f64) -> (f64, f64) {
    let mut p = preset(750.0, 1.0, 1);
    p.simulation.time_step_s = Some(dt_s);
    p.simulation.output_interval_s = dt_s;
    let sim = run(&p, 5.0);
    let r = sim.recorder();
    let col = |n: &str| r.series(n).expect(n);
    let t = col("t_s");
    let (ke, el, gr) = (col("kinetic_j"), col("elastic_j"), col("gravitational_j"));
    let start = t.partition_point(|&x| x < 1.0 + 1e-9);
    let last = t.len() - 1;
    let d = acmlab::model::Derived::new(&p);
    let mut dissipated = 0.0;
    for name in ["A0A", "AB"] {
        for (j, element) in d.elements.iter().enumerate() {
            let c = element.condensed_damping_n_m_s_per_rad(d.layer_offset_m);
            let bend = col(&format!("bend_{name}_e{}_deg", j + 1));
            for i in start + 1..=last {
                let dt = t[i] - t[i - 1];
                let rate = (bend[i] - bend[i - 1]).to_radians() / dt;
                dissipated += c * rate * rate * dt;
            }
        }
    }
    let lost = (ke[start] + el[start] + gr[start]) - (ke[last] + el[last] + gr[last]);
    (lost, dissipated)
}

#[test]
fn a_free_decay_loses_the_work_its_dampers_dissipate() {
    // Independent of the ledger. The explicit Coriolis forces (`src/sim/build.rs`) do a little
    // work at a coarse step, first order in it: the mismatch falls with the step.
    let mismatch = |dt_s: f64| {
        let (lost, dissipated) = free_decay_energies(dt_s);
        assert!(lost > 1e-3, "lost {lost} J");
        (dissipated / lost - 1.0).abs()
    };
    let (coarse, fine) = (mismatch(4e-3), mismatch(1e-3));
    assert!(coarse <= 0.01, "4 ms: {:.3} % off", 100.0 * coarse);
    assert!(fine <= 0.002, "1 ms: {:.3} % off", 100.0 * fine);
    assert!(fine <= 0.4 * coarse, "1 ms {fine:.2e} vs 4 ms {coarse:.2e}");
}

#[test]
fn two_runs_give_bit_identical_csv() {
    let csv = || {
        let sim = run(&preset(750.0, 2.0, 2), 0.2);
        let mut out = Vec::new();
        sim.recorder().table().write_csv(&mut out).expect("csv");
        out
    };
    assert_eq!(csv(), csv());
}

#[test]
fn full_and_condensed_cells_agree_when_refined() {
    // At the default three active cells the paper's full cell is 4 % softer than the condensed
    // one (its rocker can bend in an S within a cell, which the MFC bar between the nodes does
    // not resist); refined to six cells the two agree (the book, book/src/model.md).
    let mut p = Preset::demonstrator();
    p.simulation.active_cells = Some(6);
    let (f_condensed, _) = linear_mode(&p);
    p.simulation.cells = CellFidelity::Full;
    let (f_full, _) = linear_mode(&p);
    assert!(
        (f_full / f_condensed - 1.0).abs() <= 0.03,
        "full {f_full} Hz vs condensed {f_condensed} Hz"
    );
}

#[test]
fn full_and_condensed_static_angles_agree_within_one_percent_when_refined() {
    let mut p = Preset::demonstrator();
    p.simulation.active_cells = Some(6);
    let mut condensed = Simulation::new(&p).expect("builds");
    let start = condensed.equilibrium_flap_angle_rad();
    let a = condensed.settle_at(375.0).expect("settles") - start;
    p.simulation.cells = CellFidelity::Full;
    let mut full = Simulation::new(&p).expect("builds");
    let start = full.equilibrium_flap_angle_rad();
    let b = full.settle_at(375.0).expect("settles") - start;
    assert!(
        (b / a - 1.0).abs() <= 0.01,
        "full {}° vs condensed {}° (opening from the start)",
        b.to_degrees(),
        a.to_degrees()
    );
}

#[test]
fn identify_free_decay_is_robust_on_the_simulated_decay() {
    let sim = run(&preset(750.0, 2.0, 5), 6.0);
    let (t, y) = series(&sim);
    let start = t.partition_point(|&x| x <= 3.3);
    let f = identify_free_decay(&t[start..], &y[start..]).expect("decay");
    assert!((0.72..=0.79).contains(&f.damped_frequency_hz), "{f:?}");
}
