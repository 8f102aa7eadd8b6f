//! A run stepped from outside (`run::stepper`, what an FMU's DoStep drives): with the preset's
//! own excitation and no input it is the plain run at the same step bit for bit; a constant
//! input held from t = 0 is the CLI's voltage step within twice both runs' error estimates; a
//! communication step off the run's grid and an input outside the MFC's range are refused.

use acmlab::model::{Override, Preset, Waveform};
use acmlab::run::RunRequest;
use acmlab::run::stepper::Stepper;
use acmlab::sim::SimOptions;

fn demonstrator_at(dt: f64) -> (Preset, SimOptions) {
    let preset = Preset::demonstrator();
    let options = SimOptions {
        time_step_s: dt,
        ..SimOptions::from_preset(&preset)
    };
    (preset, options)
}

#[test]
fn with_its_own_excitation_and_no_input_it_is_the_plain_run_bit_for_bit() {
    let (preset, options) = demonstrator_at(0.002);
    let plain = RunRequest::new(&preset, options, 3.0)
        .run()
        .expect("plain run");
    let (t, flap) = plain.flap_curve();
    let mut stepper = Stepper::with_options(&preset, options, true).expect("stepper");
    // 10-ms communication steps: every fifth recorded sample (2-ms output interval).
    let every = (0.01 / preset.simulation.output_interval_s).round() as usize;
    for k in 1..=300 {
        stepper.advance(0.01).expect("step");
        let out = stepper.outputs();
        let i = k * every;
        assert!(
            (t[i] - out.time_s).abs() < 1e-9,
            "t {} vs {}",
            t[i],
            out.time_s
        );
        assert_eq!(
            out.flap_angle_rad.to_degrees(),
            flap[i],
            "at t = {}",
            out.time_s
        );
    }
    assert!(stepper.outputs().error_estimate_rms_deg > 0.0);
}

#[test]
fn a_constant_input_from_the_start_is_the_clis_voltage_step_within_the_estimates() {
    let step = acmlab::model::load::load_with(
        None,
        &[],
        &[
            Override::text("excitation.waveform", "step"),
            Override::float("excitation.voltage_amplitude_v", 750.0),
        ],
    )
    .expect("step preset");
    assert_eq!(step.excitation.waveform, Waveform::Step);
    let options = SimOptions {
        time_step_s: 0.002,
        ..SimOptions::from_preset(&step)
    };
    let cli = RunRequest::new(&step, options, 5.0)
        .estimate_error()
        .run()
        .expect("CLI step");
    let (t, flap) = cli.flap_curve();
    let cli_estimate = cli.error_estimate.expect("estimate").max_deg;
    let (preset, options) = demonstrator_at(0.002);
    let mut stepper = Stepper::with_options(&preset, options, false).expect("stepper");
    stepper.set_input_v(750.0).expect("750 V");
    let every = (0.01 / preset.simulation.output_interval_s).round() as usize;
    let mut worst: f64 = 0.0;
    let mut worst_estimate: f64 = 0.0;
    for k in 1..=500 {
        stepper.advance(0.01).expect("step");
        let out = stepper.outputs();
        assert!((t[k * every] - out.time_s).abs() < 1e-9);
        worst = worst.max((out.flap_angle_rad.to_degrees() - flap[k * every]).abs());
        worst_estimate = worst_estimate.max(out.error_estimate_deg);
    }
    assert!(
        worst <= 2.0 * (cli_estimate + worst_estimate),
        "{worst}° apart, estimates {cli_estimate}° and {worst_estimate}°"
    );
    // The flap has opened: the input drives it.
    assert!(stepper.outputs().flap_angle_rad.to_degrees() > 5.0);
}

#[test]
fn an_off_grid_step_and_an_input_out_of_range_are_refused_by_name() {
    let (preset, options) = demonstrator_at(0.002);
    let mut stepper = Stepper::with_options(&preset, options, false).expect("stepper");
    let e = stepper.advance(0.003).expect_err("off the grid");
    assert!(e.to_string().contains("whole number"), "{e}");
    assert!(stepper.advance(-0.01).is_err());
    assert!(stepper.advance(f64::NAN).is_err());
    for bad in [f64::NAN, 1e6, -600.0] {
        let e = stepper.set_input_v(bad).expect_err("refused");
        assert!(e.contains("voltage") && e.contains("-500 … 1500 V"), "{e}");
    }
    assert_eq!(stepper.input_v(), 0.0, "a refused input leaves the old one");
    // The tolerance's cost model picks the step when none is fixed.
    let chosen = Stepper::new(&Preset::demonstrator(), true).expect("stepper");
    assert!(chosen.time_step_s() > 0.0 && chosen.time_step_s() <= 0.007);
}
