//! The FMI cross-check layout of an FMU (modelica/fmi-cross-check): `<Model>.fmu`,
//! `<Model>_in.csv` (the input over time), `<Model>_ref.csv` (acmlab's own run of that input,
//! time first, every output) and `<Model>_ref.opt` (start, stop, step, tolerance), so that any
//! importer can be checked against acmlab.
//!
//! The input is the preset's excitation sampled at each communication point and held over the
//! step, as an importer feeds it; the reference is the stepped run of that very input.

use std::path::Path;

use super::FmuError;
use super::description::MODEL_IDENTIFIER;
use crate::excitation::Excitation;
use crate::model::Preset;
use crate::run::stepper::Stepper;

fn output(e: impl std::fmt::Display) -> FmuError {
    FmuError::Output(e.to_string())
}

/// The reference outputs' names, as in the model description.
pub const REFERENCE_COLUMNS: [&str; 7] = [
    "time",
    "flap_angle",
    "flap_rate",
    "stroke_A",
    "stroke_B",
    "mechanical_energy",
    "error_estimate",
];

/// Writes the cross-check folder `dir` for the FMU of `preset` (its text `preset_toml`) with
/// the binary `library`: `stop_s` simulated at communication steps of `step_s`.
pub fn write_cross_check(
    dir: &Path,
    preset: &Preset,
    preset_toml: &str,
    library: &Path,
    stop_s: f64,
    step_s: f64,
) -> Result<(), FmuError> {
    std::fs::create_dir_all(dir)
        .map_err(|e| output(format!("{}: cannot create ({e})", dir.display())))?;
    let name = |suffix: &str| dir.join(format!("{MODEL_IDENTIFIER}{suffix}"));
    super::write_fmu(&name(".fmu"), preset, preset_toml, library, stop_s, step_s)?;
    let excitation = Excitation::from_params(&preset.excitation);
    let steps = (stop_s / step_s).round() as u64;
    let mut stepper = Stepper::new(preset, false).map_err(output)?;
    let mut input = String::from("\"time\",\"voltage\"\n");
    let header: Vec<String> = REFERENCE_COLUMNS
        .iter()
        .map(|c| format!("\"{c}\""))
        .collect();
    let mut reference = header.join(",") + "\n";
    let n = crate::io::format_number;
    let mut row = |t: f64, s: &Stepper| {
        let o = s.outputs();
        let cells = [
            t,
            o.flap_angle_rad,
            o.flap_rate_rad_s,
            o.stroke_m,
            o.stroke_m,
            o.mechanical_energy_j,
            o.error_estimate_deg.to_radians(),
        ];
        reference.push_str(&cells.iter().map(|v| n(*v)).collect::<Vec<_>>().join(","));
        reference.push('\n');
    };
    row(0.0, &stepper);
    for k in 0..steps {
        let t = k as f64 * step_s;
        let v = excitation.voltage_and_rate(t).0;
        input.push_str(&format!("{},{}\n", n(t), n(v)));
        stepper.set_input_v(v).map_err(output)?;
        stepper.advance(step_s).map_err(output)?;
        row((k + 1) as f64 * step_s, &stepper);
    }
    let last = steps as f64 * step_s;
    input.push_str(&format!(
        "{},{}\n",
        n(last),
        n(excitation.voltage_and_rate(last).0)
    ));
    let write = |suffix: &str, text: &str| {
        crate::io::AtomicFile::create(&name(suffix))
            .and_then(|f| f.write_all_and_commit(text.as_bytes()))
            .map_err(output)
    };
    write("_in.csv", &input)?;
    write("_ref.csv", &reference)?;
    // RelTol is an importer's solver tolerance: a co-simulation FMU steps itself.
    write(
        "_ref.opt",
        &format!(
            "StartTime, 0.0\nStopTime, {}\nStepSize, {}\nRelTol, 0.0001\n",
            n(last),
            n(step_s)
        ),
    )
}
