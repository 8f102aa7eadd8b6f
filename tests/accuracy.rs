//! Every run states how far off it is and chooses its step for an error target: the estimate
//! against the error measured at a sixteenth of the chosen step, a tighter tolerance, a coarse
//! forced step.

mod common;

use acmlab::bench::family::{Member, measure_over};
use acmlab::model::{self, Override};
use acmlab::sim::{SimOptions, Simulation};

fn member(label: &str, hysteresis: bool, typed: &[Override]) -> Member {
    let text = if hysteresis {
        include_str!("../assets/demonstrator-hysteresis.toml")
    } else {
        model::load::DEMONSTRATOR_TOML
    };
    Member {
        label: label.into(),
        preset: model::load::from_text_with(text, label, &[], typed).expect("valid member"),
    }
}

fn burst(frequency_hz: f64, cycles: i64) -> Vec<Override> {
    vec![
        Override::float("excitation.frequency_hz", frequency_hz),
        Override::integer("excitation.cycles", cycles),
        Override::float("excitation.voltage_amplitude_v", 750.0),
    ]
}

/// The full cell (without hysteresis) under a 750-V burst.
fn full_cell_burst(frequency_hz: f64, cycles: i64) -> Member {
    let mut typed = burst(frequency_hz, cycles);
    typed.push(Override::text("simulation.cells", "full"));
    member(
        &format!("full cell, {frequency_hz} Hz × {cycles}"),
        false,
        &typed,
    )
}

/// The estimate within ×2 of the error measured against dt/16 (an error under 0.001° may be
/// estimated up to 0.002°), and that error within the tolerance.
fn assert_honest_and_within(m: &acmlab::bench::family::MemberError, tolerance: f64) {
    assert!(
        m.estimate_is_honest(),
        "{m:?}: estimate / measured {}",
        m.estimate_ratio()
    );
    assert!(
        m.rms_deg <= tolerance && m.max_deg <= 3.0 * tolerance,
        "{m:?}: measured error beyond {tolerance}°"
    );
}

#[test]
fn a_condensed_run_estimates_its_error_and_meets_its_tolerance() {
    let m = member("condensed, 2 Hz × 2", false, &burst(2.0, 2));
    let e = measure_over(&m, Some(0.01), 2.5).expect("runs");
    assert_honest_and_within(&e, 0.01);
}

#[test]
fn a_full_cell_run_estimates_its_error_and_meets_its_tolerance() {
    let m = full_cell_burst(2.0, 1);
    // The first run at 4 ms is accepted; its companion at 8 ms is first order since the MFC's
    // traction spring keeps its stiffness explicit there (Integrator::compensation): the
    // estimate 0.0149° for a measured 0.0144° (1.03 ×; 2.64 × while that spring's damper was
    // held at zero).
    let e = measure_over(&m, Some(0.05), 0.5).expect("runs");
    assert_honest_and_within(&e, 0.05);
    assert_eq!(e.dt_s, 0.004, "{e:?}: the first run at 4 ms meets 0.05°");
}

/// At 0.01° the full cell is extrapolated at 2 ms — the output interval itself, so its 4-ms
/// companion has every other row and the correction is interpolated between them — within the
/// tolerance and with an honest estimate.
#[test]
fn a_full_cell_run_is_extrapolated_at_the_output_interval() {
    let m = full_cell_burst(2.0, 1);
    let e = measure_over(&m, Some(0.01), 0.3).expect("runs");
    assert_honest_and_within(&e, 0.01);
    assert_eq!(e.dt_s, 0.002, "{e:?}");
    assert!(e.estimate.is_some_and(|x| x.extrapolated), "{e:?}");
}

#[test]
fn a_run_with_hysteresis_estimates_its_error_and_meets_its_tolerance() {
    let m = member("hysteresis, 1 Hz × 2", true, &burst(1.0, 2));
    let e = measure_over(&m, Some(0.02), 2.5).expect("runs");
    assert_honest_and_within(&e, 0.02);
}

#[test]
fn a_tighter_tolerance_gives_a_smaller_error() {
    let m = member("condensed, 1 Hz × 2", false, &burst(1.0, 2));
    let loose = measure_over(&m, Some(0.05), 2.0).expect("runs");
    let tight = measure_over(&m, Some(0.01), 2.0).expect("runs");
    assert!(tight.dt_s < loose.dt_s, "{tight:?} {loose:?}");
    assert!(tight.rms_deg < loose.rms_deg, "{tight:?} {loose:?}");
}

#[test]
fn a_coarse_forced_step_reports_a_larger_estimate() {
    let estimate = |dt: &str| -> f64 {
        let dir = tempfile::tempdir().expect("tmp");
        let json = dir.path().join("s.json");
        let out = assert_cmd::Command::cargo_bin("acmlab")
            .expect("binary")
            .args(["simulate", "--frequency=2", "--cycles=2", "--duration=2.5"])
            .arg(format!("--dt={dt}"))
            .arg("--json")
            .arg(&json)
            .output()
            .expect("runs");
        assert!(out.status.success(), "{out:?}");
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(text.contains("error estimate of the flap angle"), "{text}");
        let doc = common::read_json(&json);
        assert!(doc["tolerance_deg"].is_null(), "--dt fixes the step");
        doc["error_estimate_rms_deg"].as_f64().expect("an estimate")
    };
    let (coarse, fine) = (estimate("0.008"), estimate("0.001"));
    assert!(coarse > 3.0 * fine, "8 ms: {coarse}°, 1 ms: {fine}°");
}

/// Seed 4's member 27: a 928-V step on a soft, lightly damped CFC (58 GPa, grade 10 676,
/// 52.2 g). The flap swings between about 8° and 45°.
fn soft_step() -> Member {
    member(
        "condensed, E 58 GPa, grade 10676, 52.2 g, 928 V step",
        false,
        &[
            Override::float("actuator.passive_youngs_modulus_pa", 57.72e9),
            Override::float("actuator.passive_damping_grade", 10_675.5),
            Override::float("flap.counterweight_mass_kg", 0.052_218),
            Override::float("excitation.voltage_amplitude_v", 927.77),
            Override::text("excitation.waveform", "step"),
        ],
    )
}

/// With the Coriolis forces linearised into rapier's acceleration matrix, the soft step's runs
/// carried an error no difference of runs showed: at 1, 1/2, 1/4 ms its extrapolation stalled
/// at 0.019°, 0.022°, 0.022° over 10 s (against 1/64 ms) while its estimate said 0.0024°;
/// over these 4 s the tolerance loop went to 1/3 ms, 0.0127° off (beyond the tolerance) with
/// an estimate of 0.0025° (0.19 ×). Explicit (`src/sim/build.rs`), it meets 0.01° at 1 ms with
/// an honest estimate.
#[test]
fn a_step_on_a_soft_lightly_damped_cell_meets_its_tolerance_at_the_first_step() {
    let e = measure_over(&soft_step(), Some(0.01), 4.0).expect("runs");
    assert_eq!(e.dt_s, 0.001, "{e:?}");
    assert_honest_and_within(&e, 0.01);
}

#[test]
fn the_extrapolated_result_is_closer_than_the_plain_run_at_its_step() {
    let m = soft_step();
    let extrapolated = measure_over(&m, Some(0.01), 4.0).expect("runs");
    let estimate = extrapolated.estimate.expect("an estimate");
    assert!(estimate.extrapolated, "{extrapolated:?}");
    let mut plain = m.clone();
    plain.preset.simulation.time_step_s = Some(extrapolated.dt_s);
    let plain = measure_over(&plain, None, 4.0).expect("runs");
    assert!(
        !plain.estimate.expect("an estimate").extrapolated,
        "--dt gives the plain run"
    );
    assert!(
        extrapolated.rms_deg < 0.5 * plain.rms_deg,
        "extrapolated {extrapolated:?} against plain {plain:?}"
    );
}

/// The full cell converges as its step shrinks: each halving from 1 ms to 1/8 ms brings the flap
/// angle at least 1.5 × closer to the next run's (1.98 ×, 2.01 × in a release build). With the
/// dampers of its nearly massless links centred the differences grew instead (0.64 ×, 0.55 ×):
/// those links' modes rang at the step rate and the runs converged to no answer.
#[test]
fn the_full_cell_converges_as_the_step_shrinks() {
    let m = full_cell_burst(4.0, 1);
    let flap = |dt: f64| {
        let mut p = m.preset.clone();
        p.simulation.time_step_s = Some(dt);
        let mut sim = Simulation::with_options(&p, SimOptions::from_preset(&p)).expect("builds");
        sim.run_until(0.3).expect("runs");
        sim.recorder().series("flap_deg").expect("flap angle")
    };
    let runs: Vec<Vec<f64>> = [1e-3, 5e-4, 2.5e-4, 1.25e-4]
        .into_iter()
        .map(flap)
        .collect();
    let apart: Vec<f64> = runs
        .windows(2)
        .map(|w| {
            assert_eq!(w[0].len(), w[1].len(), "the runs share the output grid");
            let sq: f64 = w[0].iter().zip(&w[1]).map(|(a, b)| (a - b).powi(2)).sum();
            (sq / w[0].len() as f64).sqrt()
        })
        .collect();
    for pair in apart.windows(2) {
        assert!(
            pair[0] >= 1.5 * pair[1],
            "differences between successive halvings {apart:?}°: not converging"
        );
    }
}

/// The family's member whose plain error falls only 1.5 × from 2 ms to 1 ms (CFC 99 GPa, grade
/// 32 424, 48.4 g, 885 V at 1.08 Hz): R(1 ms, 2 ms) cancels half of it, and the change to the
/// next pair is about the correction. With one divisor of 2.6 for both bounds its estimate was
/// 0.43 × its error; the correction's own divisor (1.8) keeps it honest. (All measured while the
/// condensed cells' Coriolis forces were implicit; explicit, over the family's run it is 0.0007°
/// off at 1 ms and estimated at the 0.001° floor.)
#[test]
fn a_slowly_converging_member_is_not_estimated_below_half_its_error() {
    let m = member(
        "condensed, E 99 GPa, grade 32424, 885 V at 1.08 Hz × 7",
        false,
        &[
            Override::float("actuator.passive_youngs_modulus_pa", 98.54e9),
            Override::float("actuator.passive_damping_grade", 32_424.0),
            Override::float("flap.counterweight_mass_kg", 0.048_415),
            Override::float("excitation.voltage_amplitude_v", 884.63),
            Override::float("excitation.frequency_hz", 1.081_36),
            Override::integer("excitation.cycles", 7),
        ],
    );
    let e = measure_over(&m, Some(0.01), 2.0).expect("runs");
    // The cost model's first attempt (`run::step_choice`): plain at 2 ms, 0.0037° off,
    // estimated 0.0029° (its measured rate 3.74 per halving), accepted at once.
    assert_eq!((e.dt_s, e.attempts), (0.002, 1), "{e:?}");
    assert!(e.estimate.is_some_and(|x| !x.extrapolated), "{e:?}");
    assert_honest_and_within(&e, 0.01);
}

/// With hysteresis the run at half the step is not half as far off: on the family's 380-V sine
/// at 5 Hz the runs at 2 ms and 1 ms lay equally far from the run at 1/8 ms, and the
/// first-order factor 2 put the estimate at 2.5 × the error.
#[test]
fn with_hysteresis_a_finer_companion_is_not_taken_for_half_the_error() {
    let m = member(
        "condensed, hysteresis, E 142 GPa, grade 21828, 380 V sine at 4.98 Hz × 7",
        true,
        &[
            Override::float("actuator.passive_youngs_modulus_pa", 142.25e9),
            Override::float("actuator.passive_damping_grade", 21_828.0),
            Override::float("flap.counterweight_mass_kg", 0.046_146),
            Override::float("excitation.voltage_amplitude_v", 380.18),
            Override::float("excitation.frequency_hz", 4.983_79),
            Override::integer("excitation.cycles", 7),
            Override::text("excitation.waveform", "sine"),
        ],
    );
    let e = measure_over(&m, Some(0.01), 3.0).expect("runs");
    assert_honest_and_within(&e, 0.01);
}

/// Seed 2's member still outside the asymptotic range at 1 ms (CFC 102 GPa, grade 38 626,
/// 46.6 g, 685 V at 0.83 Hz × 3): its plain error falls only 1.2 … 1.5 × per halving there, so
/// R(1 ms, 2 ms) is about as far off as the correction and the change to the next pair says
/// little. Two bounds of fixed divisors put the estimate at 0.37 × its error; the rate R's
/// error falls at, measured at h/2 over the run's start, keeps it honest. (Measured while the
/// Coriolis forces were implicit; explicit, it is 0.0011° off at 1 ms over the family's run,
/// estimated 1.06 ×.)
#[test]
fn a_member_outside_the_asymptotic_range_is_not_estimated_below_half_its_error() {
    let m = member(
        "condensed, E 102 GPa, grade 38626, 685 V at 0.83 Hz × 3",
        false,
        &[
            Override::float("actuator.passive_youngs_modulus_pa", 102.34e9),
            Override::float("actuator.passive_damping_grade", 38_626.0),
            Override::float("flap.counterweight_mass_kg", 0.046_581),
            Override::float("excitation.voltage_amplitude_v", 685.15),
            Override::float("excitation.frequency_hz", 0.832_76),
            Override::integer("excitation.cycles", 3),
        ],
    );
    let e = measure_over(&m, Some(0.01), 4.0).expect("runs");
    // The cost model's first attempt: plain at 2 ms, 0.0041° off, estimated 0.0039°.
    assert_eq!((e.dt_s, e.attempts), (0.002, 1), "{e:?}");
    assert!(e.estimate.is_some_and(|x| !x.extrapolated), "{e:?}");
    assert_honest_and_within(&e, 0.01);
}
