//! `acmlab fit` as a user runs it: a measurement made by acmlab itself with two keys changed,
//! resampled at 100 Hz with noise, a zero error, a recording that starts early and samples
//! where the tracker lost the marker, is fitted back; two keys the data cannot tell apart are
//! reported as such; bad input is one line and exit 2, with no output files.

use std::path::Path;

mod common;
use common::{acmlab_command as acmlab, gaussians, succeeded as ok};

const TRUE_DAMPING: f64 = 26804.5 * 1.3;
const TRUE_D33: f64 = 4.6e-10 * 0.9;
const SHIFT_S: f64 = 0.8;
const OFFSET_DEG: f64 = 0.5;
const NOISE_DEG: f64 = 0.1;

/// A recording as a tracker gives it: the true run (`excitation` flags) resampled at 100 Hz
/// over `seconds`, started `shift` s before the burst, with a zero error `offset` and noise
/// (`seed` picks it); samples 300–302 and 700 lost.
struct Take<'a> {
    name: &'a str,
    excitation: [&'a str; 3],
    seconds: f64,
    shift: f64,
    offset: f64,
    seed: usize,
}

fn record(dir: &Path, take: &Take<'_>) -> std::path::PathBuf {
    let truth = dir.join(format!("truth-{}", take.name));
    ok(acmlab()
        .arg("simulate")
        .args(take.excitation)
        .arg(format!("--duration={}", take.seconds - take.shift + 0.1))
        .args(["--output-interval=0.01"])
        .arg(format!(
            "--set=actuator.passive_damping_grade={TRUE_DAMPING}"
        ))
        .arg(format!("--set=actuator.d33_m_per_v={TRUE_D33}"))
        .arg("--csv")
        .arg(&truth)
        .output()
        .expect("simulate"));
    let mut r = csv::Reader::from_path(&truth).expect("truth");
    let h = r.headers().expect("h").clone();
    let (it, iy) = (
        h.iter().position(|c| c == "t_s").expect("t"),
        h.iter().position(|c| c == "flap_deg").expect("flap"),
    );
    let (mut t, mut y) = (Vec::new(), Vec::new());
    for rec in r.records() {
        let rec = rec.expect("row");
        t.push(rec[it].parse::<f64>().expect("t"));
        y.push(rec[iy].parse::<f64>().expect("y"));
    }
    let n = (take.seconds * 100.0).round() as usize;
    let noise = gaussians(n + take.seed, 0);
    let mut text = String::from("time_s,angle_deg\n");
    for (i, e) in noise[take.seed..].iter().enumerate() {
        let tr = i as f64 * 0.01;
        if [300, 301, 302, 700].contains(&i) {
            text.push_str(&format!("{tr:.2},NaN\n"));
            continue;
        }
        let v = acmlab::analysis::measured::interpolate(&t, &y, (tr - take.shift).max(0.0));
        text.push_str(&format!("{tr:.2},{:.5}\n", v + take.offset + NOISE_DEG * e));
    }
    let path = dir.join(take.name);
    std::fs::write(&path, text).expect("write");
    path
}

/// The measurement: the true run at 1 Hz resampled at 100 Hz over 13 s of recording.
fn make_measurement(dir: &Path) -> std::path::PathBuf {
    record(
        dir,
        &Take {
            name: "measured.csv",
            excitation: ["--frequency=1", "--cycles=5", "--voltage=750"],
            seconds: 13.0,
            shift: SHIFT_S,
            offset: OFFSET_DEG,
            seed: 0,
        },
    )
}

/// `acmlab fit --measured FILE` at the excitation `make_measurement` recorded (1 Hz, 5 cycles,
/// 750 V).
fn fit_of(measured: &Path) -> std::process::Command {
    let mut c = acmlab();
    c.args(["fit", "--measured"]).arg(measured).args([
        "--frequency=1",
        "--cycles=5",
        "--voltage=750",
    ]);
    c
}

#[test]
fn a_noisy_early_started_measurement_gives_back_its_parameters_and_nuisances() {
    let dir = tempfile::tempdir().expect("tmp");
    let measured = make_measurement(dir.path());
    let json = dir.path().join("fit.json");
    let preset = dir.path().join("calibrated.toml");
    let plot = dir.path().join("fit.png");
    let out = ok(fit_of(&measured)
        .args([
            "--free",
            "actuator.passive_damping_grade,actuator.d33_m_per_v",
        ])
        .arg("--json")
        .arg(&json)
        .arg("--out-preset")
        .arg(&preset)
        .arg("--plot")
        .arg(&plot)
        .output()
        .expect("fit"));
    let v = common::read_json(&json);
    for (key, truth) in [
        ("actuator.passive_damping_grade", TRUE_DAMPING),
        ("actuator.d33_m_per_v", TRUE_D33),
    ] {
        let p = &v["parameters"][key];
        let (value, std) = (
            p["value"].as_f64().expect("value"),
            p["std"].as_f64().expect("std"),
        );
        assert!(
            (value - truth).abs() < 4.0 * std && (value / truth - 1.0).abs() < 0.02,
            "{key}: fitted {value} ± {std}, true {truth}\n{out}"
        );
    }
    let shift = v["time_shift_s"].as_f64().expect("shift");
    let offset = v["angle_offset_deg"].as_f64().expect("offset");
    assert!(
        (shift - SHIFT_S).abs() < 0.01,
        "time shift {shift} s, true {SHIFT_S}"
    );
    assert!(
        (offset - OFFSET_DEG).abs() < 0.1 * NOISE_DEG,
        "offset {offset}°, true {OFFSET_DEG}"
    );
    let rms = v["rms_deg"].as_f64().expect("rms");
    assert!(
        (rms / NOISE_DEG - 1.0).abs() < 0.1,
        "RMS {rms}° against noise {NOISE_DEG}°"
    );
    assert_eq!(
        v["n"].as_u64(),
        Some(1296),
        "the four NaN samples are masked"
    );
    assert!(
        v["warnings"].as_array().is_some_and(|w| w.is_empty()),
        "{}",
        v["warnings"]
    );
    // The calibrated preset loads and carries its tags.
    let text = std::fs::read_to_string(&preset).expect("preset");
    assert!(text.contains("[fitted: "), "{text}");
    ok(acmlab()
        .args(["params", "--preset"])
        .arg(&preset)
        .output()
        .expect("params"));
    assert!(image::open(&plot).is_ok(), "the plot decodes");
}

#[test]
fn two_keys_the_data_cannot_tell_apart_are_reported_not_silently_fitted() {
    let dir = tempfile::tempdir().expect("tmp");
    let measured = make_measurement(dir.path());
    let json = dir.path().join("fit.json");
    let out = fit_of(&measured)
        .arg("--time-shift=0.8")
        .arg(format!(
            "--set=actuator.passive_damping_grade={TRUE_DAMPING}"
        ))
        // The stroke depends only on d33 / electrode spacing (Eq. 12).
        .args([
            "--free",
            "actuator.d33_m_per_v,actuator.electrode_spacing_m",
        ])
        .arg("--json")
        .arg(&json)
        .output()
        .expect("fit");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("not separately identifiable"), "{err}");
    let v = common::read_json(&json);
    let rho = v["correlation"][0][1].as_f64().expect("ρ");
    assert!(rho > 0.95, "ρ(d33, spacing) = {rho}");
}

#[test]
fn bad_fit_input_is_one_line_exit_2_and_no_files() {
    let dir = tempfile::tempdir().expect("tmp");
    let few = dir.path().join("few.csv");
    std::fs::write(&few, "t,a\n0,0\n0.1,0.1\n0.2,0.2\n0.3,0.1\n0.4,0\n").expect("write");
    let good = dir.path().join("good.csv");
    let rows: String = (0..200)
        .map(|i| format!("{},{}\n", i as f64 * 0.05, 0.0))
        .collect();
    std::fs::write(&good, format!("t,a\n{rows}")).expect("write");
    let json = dir.path().join("out.json");
    for (measured, extra, says) in [
        (&few, vec!["--free=actuator.d33_m_per_v"], "usable samples"),
        (
            &good,
            vec!["--free=excitation.waveform"],
            "not a numeric preset key",
        ),
        (
            &good,
            vec!["--free=actuator.no_such"],
            "not a numeric preset key",
        ),
        (
            &good,
            vec![
                "--free=actuator.d33_m_per_v",
                "--bounds=actuator.d33_m_per_v=1e-9:2e-9",
            ],
            "must hold the start",
        ),
        (
            &good,
            vec!["--free=actuator.d33_m_per_v", "--huber=0"],
            "--huber",
        ),
    ] {
        let out = acmlab()
            .args(["fit", "--measured"])
            .arg(measured)
            .args(&extra)
            .arg("--json")
            .arg(&json)
            .output()
            .expect("runs");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{extra:?}: {err}");
        assert!(err.contains(says), "{extra:?}: {err}");
        assert!(!json.exists(), "{extra:?} left {}", json.display());
    }
}

#[test]
fn a_fit_that_runs_out_of_its_budget_says_it_did_not_converge() {
    let dir = tempfile::tempdir().expect("tmp");
    let measured = make_measurement(dir.path());
    let json = dir.path().join("f.json");
    let out = fit_of(&measured)
        .args(["--free", "actuator.passive_damping_grade", "--patience=1"])
        .arg("--json")
        .arg(&json)
        .output()
        .expect("fit");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(
        err.lines()
            .any(|l| l.starts_with("warning: the solver did not converge")),
        "{err}"
    );
    let doc = common::read_json(&json);
    assert_eq!(doc["converged"], serde_json::Value::Bool(false), "{doc}");
    let out = acmlab()
        .args(["fit", "--measured"])
        .arg(&measured)
        .args(["--free", "actuator.passive_damping_grade", "--patience=0"])
        .output()
        .expect("fit");
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--patience 0: allowed 1"));
}

#[test]
fn the_fit_does_not_depend_on_its_step_and_multistart_finds_the_same_optimum() {
    let dir = tempfile::tempdir().expect("tmp");
    let measured = make_measurement(dir.path());
    let run = |extra: &[&str]| -> serde_json::Value {
        let json = dir.path().join("f.json");
        ok(fit_of(&measured)
            .args([
                "--free",
                "actuator.passive_damping_grade,actuator.d33_m_per_v",
            ])
            .args(extra)
            .arg("--json")
            .arg(&json)
            .output()
            .expect("fit"));
        common::read_json(&json)
    };
    let a = run(&["--fd-step=1e-3"]);
    let b = run(&["--fd-step=1e-2", "--starts=3"]);
    assert_eq!(b["starts"].as_u64(), Some(3));
    for key in ["actuator.passive_damping_grade", "actuator.d33_m_per_v"] {
        let (va, vb) = (
            a["parameters"][key]["value"].as_f64().expect("a"),
            b["parameters"][key]["value"].as_f64().expect("b"),
        );
        let std = a["parameters"][key]["std"].as_f64().expect("std");
        assert!(
            (va - vb).abs() < 0.5 * std,
            "{key}: {va} with a step of 1e-3, {vb} with 1e-2 and three starts (std {std})"
        );
    }
}

#[test]
fn two_recordings_fitted_jointly_give_back_the_keys_each_its_nuisances_and_a_held_out_one_is_predicted()
 {
    let dir = tempfile::tempdir().expect("tmp");
    let first = make_measurement(dir.path());
    let second = record(
        dir.path(),
        &Take {
            name: "second.csv",
            excitation: ["--frequency=2", "--cycles=5", "--voltage=600"],
            seconds: 9.0,
            shift: 0.3,
            offset: -0.4,
            seed: 1500,
        },
    );
    let held_out = record(
        dir.path(),
        &Take {
            name: "held-out.csv",
            excitation: ["--frequency=0.5", "--cycles=3", "--voltage=750"],
            seconds: 11.0,
            shift: 0.5,
            offset: 0.2,
            seed: 3000,
        },
    );
    let json = dir.path().join("fit.json");
    let plot = dir.path().join("fit.png");
    let out = ok(acmlab()
        .args(["fit", "--measured"])
        .arg(&first)
        .arg("--measured")
        .arg(format!(
            "{}@frequency=2,cycles=5,voltage=600",
            second.display()
        ))
        .arg("--validate")
        .arg(format!("{}@frequency=0.5,cycles=3", held_out.display()))
        .args(["--frequency=1", "--cycles=5", "--voltage=750"])
        .args([
            "--free",
            "actuator.passive_damping_grade,actuator.d33_m_per_v",
        ])
        .arg("--json")
        .arg(&json)
        .arg("--plot")
        .arg(&plot)
        .output()
        .expect("fit"));
    let v = common::read_json(&json);
    for (key, truth) in [
        ("actuator.passive_damping_grade", TRUE_DAMPING),
        ("actuator.d33_m_per_v", TRUE_D33),
    ] {
        let value = v["parameters"][key]["value"].as_f64().expect("value");
        assert!(
            (value / truth - 1.0).abs() < 0.01,
            "{key}: fitted {value}, true {truth}\n{out}"
        );
    }
    let recordings = v["recordings"].as_array().expect("recordings");
    assert_eq!(recordings.len(), 2, "{out}");
    for (r, (shift, offset)) in recordings.iter().zip([(SHIFT_S, OFFSET_DEG), (0.3, -0.4)]) {
        let (s, o) = (
            r["time_shift_s"].as_f64().expect("shift"),
            r["angle_offset_deg"].as_f64().expect("offset"),
        );
        assert!(
            (s - shift).abs() < 0.01 && (o - offset).abs() < 0.03,
            "{}: shift {s} (true {shift}), offset {o} (true {offset})",
            r["label"]
        );
        let rms = r["rms_deg"].as_f64().expect("rms");
        assert!(
            (rms / NOISE_DEG - 1.0).abs() < 0.15,
            "{}: RMS {rms}",
            r["label"]
        );
    }
    assert_eq!(
        v["n"].as_u64(),
        Some(1296 + 896),
        "both recordings' samples"
    );
    let val = &v["validation"][0];
    let (rms, start) = (
        val["rms_deg"].as_f64().expect("rms"),
        val["start_rms_deg"].as_f64().expect("start"),
    );
    assert!(
        (rms / NOISE_DEG - 1.0).abs() < 0.15 && start > 3.0 * rms,
        "held out: RMS {rms}° with the fitted keys, {start}° with the start keys\n{out}"
    );
    assert!(
        (val["time_shift_s"].as_f64().expect("shift") - 0.5).abs() < 0.01,
        "{val}"
    );
    assert!(out.contains("held out held-out.csv"), "{out}");
    let img = image::open(&plot).expect("the plot decodes");
    assert_eq!(
        img.height(),
        3 * 600,
        "one panel per recording and per held-out one"
    );
}
