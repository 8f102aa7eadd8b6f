//! The closed loop on the rapier model: the linearised plant as state space equals the
//! frequency response; feedforward plus feedback tracks the paper's pulsating profile within
//! 3 % RMS of its swing, feedforward alone is at least three times worse; velocity feedback
//! damps the flap mode as the linearised loop predicts; the default gains are the tuning's;
//! an unstable loop runs and says so; bad input is refused.

use assert_cmd::Command;

use acmlab::analysis::identify::identify_free_decay;
use acmlab::control::linear::{closed_loop, poles};
use acmlab::model::Preset;
use acmlab::run::RunRequest;
use acmlab::sim::{LinearModel, SimOptions};

fn preset(overrides: &[&str]) -> Preset {
    let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    acmlab::model::load(None, &o).expect("valid preset")
}

fn run(p: &Preset, duration_s: f64) -> acmlab::run::RunOutput {
    RunRequest::new(p, SimOptions::from_preset(p), duration_s)
        .preset_tolerance()
        .run()
        .expect("runs")
}

#[test]
fn the_state_space_plant_equals_the_frequency_response() {
    let lm = LinearModel::condensed(&Preset::demonstrator(), 300.0).expect("linearises");
    let ss = lm.state_space_deg().expect("state space");
    for f in [0.0, 0.1, 0.57, 0.8, 3.0, 40.0] {
        let s = num_complex::Complex64::new(0.0, std::f64::consts::TAU * f);
        let a = ss.response(s).expect("regular");
        let b = lm.frequency_response(f).expect("regular") * 180.0 / std::f64::consts::PI;
        // M⁻¹ of the stiff condensed chain (modes up to ~460 kHz) costs a few 1e-7.
        assert!((a - b).norm() <= 1e-6 * b.norm(), "{f} Hz: {a} vs {b}");
    }
}

#[test]
fn feedback_tracks_the_pulsating_profile_and_feedforward_alone_does_not() {
    let tracking = |mode: &str| {
        let p = preset(&[
            &format!("control.mode=\"{mode}\""),
            "control.setpoint=\"pulsating\"",
        ]);
        let out = run(&p, 16.0);
        out.control.expect("a loop report").tracking
    };
    let closed = tracking("feedback");
    let open = tracking("feedforward");
    println!(
        "RMS error: feedback {:.3} %, feedforward alone {:.3} %",
        closed.rms_error_pct, open.rms_error_pct
    );
    assert!(closed.rms_error_pct <= 3.0, "{closed:?}");
    assert!(
        open.rms_error_pct >= 3.0 * closed.rms_error_pct,
        "{open:?} vs {closed:?}"
    );
}

#[test]
fn velocity_feedback_damps_the_flap_mode_as_the_linear_loop_predicts() {
    // Feedforward steps the flap 10° up; K_v alone damps the swing about the new angle.
    let p = preset(&[
        "control.mode=\"feedback\"",
        "control.kp_v_per_deg=0",
        "control.ki_v_per_deg_s=0",
        "control.kd_v_s_per_deg=0",
        "control.velocity_gain_v_s_per_deg=4",
        "control.quantisation_deg=0",
    ]);
    let out = run(&p, 10.0);
    let (t, y) = out.flap_curve();
    let measured = identify_free_decay(&t, &y).expect("a decay").damping_ratio;
    let report = out.control.expect("report");
    let linear = report.linear.expect("linearised");
    let plan = acmlab::run::closed_loop::loop_plan(&p)
        .expect("plan")
        .expect("a loop");
    let plant = LinearModel::condensed(&p, linear.operating_voltage_v)
        .expect("linearises")
        .state_space_deg()
        .expect("state space")
        .with_input_delay(linear.loop_delay_s);
    // The flap's pair: the slowest oscillating poles.
    let pair = poles(&closed_loop(&plant, &plan.gains))
        .into_iter()
        .filter(|p| p.im > 1e-6)
        .min_by(|a, b| a.norm().total_cmp(&b.norm()))
        .expect("an oscillating pair");
    let predicted = -pair.re / pair.norm();
    let open_loop = acmlab::sim::ModalAnalysis::at_voltage(&p, linear.operating_voltage_v)
        .expect("modes")
        .flap_mode()
        .damping_ratio;
    println!("ζ: open loop {open_loop:.4}, predicted {predicted:.4}, measured {measured:.4}");
    assert!(
        predicted > 2.0 * open_loop,
        "ζ {predicted} vs open loop {open_loop}"
    );
    assert!(
        (measured / predicted - 1.0).abs() <= 0.05,
        "measured ζ {measured} vs predicted {predicted}"
    );
}

#[test]
fn the_default_gains_are_the_tunings_for_sixty_degrees() {
    let p = preset(&[]);
    let (g, l) = acmlab::run::closed_loop::report::tune(&p, 60.0)
        .expect("tunes")
        .expect("a tuning");
    let c = &p.control;
    for (tuned, default) in [
        (g.kp, c.kp_v_per_deg),
        (g.ki, c.ki_v_per_deg_s),
        (g.kd, c.kd_v_s_per_deg),
        (g.derivative_filter_hz, c.derivative_filter_hz),
    ] {
        assert!((tuned / default - 1.0).abs() < 1e-3, "{tuned} vs {default}");
    }
    let pm = l.margins.phase_margin_deg.expect("a crossover");
    assert!((pm - 60.0).abs() < 0.05, "{pm}");
    assert!(l.margins.gain_margin >= 2.0 && l.stable);
}

#[test]
fn an_unstable_loop_runs_and_says_so() {
    let p = preset(&[
        "control.mode=\"feedback\"",
        "control.kp_v_per_deg=20000",
        "control.ki_v_per_deg_s=0",
        "control.kd_v_s_per_deg=0",
    ]);
    let out = RunRequest::new(&p, SimOptions::from_preset(&p), 2.0)
        .run()
        .expect("an unstable loop is a result, not an error");
    let linear = out.control.expect("report").linear.expect("linearised");
    assert!(!linear.stable && linear.spectral_abscissa_per_s > 0.0);
    let stable = preset(&["control.mode=\"feedback\""]);
    let out = RunRequest::new(&stable, SimOptions::from_preset(&stable), 2.0)
        .run()
        .expect("runs");
    assert!(
        out.control
            .expect("report")
            .linear
            .expect("linearised")
            .stable
    );
}

#[test]
fn the_loops_samples_sit_on_every_companions_grid() {
    let p = preset(&["control.mode=\"feedback\""]);
    let plan = acmlab::run::closed_loop::loop_plan(&p)
        .expect("plan")
        .expect("a loop");
    for h in [0.004, 0.0013, 0.001, 0.0007] {
        let fitted = acmlab::run::closed_loop::fit_step(&plan, h);
        assert!(fitted <= h);
        let per_sample = plan.sample_period_s / (4.0 * fitted);
        assert!(
            (per_sample - per_sample.round()).abs() < 1e-9,
            "{h}: {fitted}"
        );
    }
}

#[test]
fn bad_control_input_is_refused_in_one_line() {
    for (args, name) in [
        (
            vec!["simulate", "--control", "feedback", "--kp", "nan"],
            "control.kp_v_per_deg",
        ),
        (
            vec![
                "simulate",
                "--control",
                "feedback",
                "--set",
                "control.delay_s=2",
            ],
            "control.delay_s",
        ),
        (vec!["simulate", "--control", "fedback"], "fedback"),
        (
            vec![
                "simulate",
                "--control",
                "feedback",
                "--set",
                "control.sample_rate_hz=0",
            ],
            "control.sample_rate_hz",
        ),
        (
            vec!["simulate", "--control", "feedback", "--setpoint", "csv"],
            "control.setpoint_csv",
        ),
        (
            vec![
                "simulate",
                "--control",
                "feedback",
                "--set",
                "control.delay_s=0.5",
                "--duration",
                "0.4",
            ],
            "control.delay_s",
        ),
        (vec!["tune", "--phase-margin", "95"], "--phase-margin"),
    ] {
        let out = Command::cargo_bin("acmlab")
            .expect("binary")
            .args(&args)
            .output()
            .expect("runs");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(name), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}
