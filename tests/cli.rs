//! The command line as a user meets it: good runs, and bad input that must give exit code 2,
//! a message naming the field, and no output file.

use assert_cmd::Command;
use predicates::prelude::*;

use acmlab::excitation::Excitation;
use acmlab::model::{Derived, Preset};

mod common;

fn acmlab() -> Command {
    Command::cargo_bin("acmlab").expect("binary built")
}

#[test]
fn params_prints_the_table2_values() {
    // Expected values from the paper's equations with the preset's numbers, not from the output:
    // Eq. 5 k_l = E_a·B_a·H_a/L0, Eq. 6 d_l = 2·D_a·B_a·H_a·√(E_a·ρ_a), Eq. 12 A_a = d33·U·L0/t_IDE.
    let p = Preset::demonstrator();
    let a = &p.actuator;
    let l0 = a.element_lengths_m[1];
    let k_l_n_per_mm =
        a.active_youngs_modulus_pa * a.active_width_m * a.active_thickness_m / l0 / 1e3;
    let d_l_n_per_mm_s = 2.0
        * a.active_damping_grade
        * a.active_width_m
        * a.active_thickness_m
        * (a.active_youngs_modulus_pa * a.active_density_kg_m3).sqrt()
        / 1e3;
    let stroke_mm =
        a.d33_m_per_v * p.excitation.voltage_amplitude_v * l0 / a.electrode_spacing_m * 1e3;
    assert!(
        (k_l_n_per_mm / 16_700.0 - 1.0).abs() < 0.001,
        "Table 2: 16,700 N/mm"
    );
    acmlab()
        .arg("params")
        .assert()
        .success()
        .stdout(predicate::str::contains(format!("{k_l_n_per_mm:.5}")))
        .stdout(predicate::str::contains(format!("{d_l_n_per_mm_s:.5}")))
        .stdout(predicate::str::contains(format!("{stroke_mm:.5}")));
}

#[test]
fn params_json_is_machine_readable() {
    let out = acmlab()
        .args(["params", "--format", "json"])
        .output()
        .expect("runs");
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("json");
    let k = v["derived"]["table2"]["traction_rigidity_n_per_mm"]
        .as_f64()
        .expect("number");
    assert!((k - 16_695.26).abs() < 0.1, "{k}");
    assert_eq!(
        v["preset"]["flap"]["counterweight_mass_kg"].as_f64(),
        Some(0.04831662)
    );
}

#[test]
fn params_with_set_and_preset_file() {
    let dir = tempfile::tempdir().expect("tmp");
    let path = dir.path().join("p.toml");
    std::fs::write(&path, Preset::demonstrator().to_toml_string()).expect("write");
    acmlab()
        .args(["params", "--preset"])
        .arg(&path)
        .args(["--set", "flap.counterweight_mass_kg=0.07"])
        .assert()
        .success()
        .stdout(predicate::str::contains("counterweight_mass_kg = 0.07"));
}

#[test]
fn analytic_csv_matches_the_exact_solution_and_the_summary_is_over_critical() {
    let dir = tempfile::tempdir().expect("tmp");
    let csv = dir.path().join("a.csv");
    acmlab()
        .args([
            "analytic",
            "--frequency",
            "2",
            "--cycles",
            "5",
            "--voltage",
            "750",
            "--csv",
        ])
        .arg(&csv)
        .assert()
        .success()
        .stdout(predicate::str::contains("over-critical"))
        .stdout(predicate::str::contains("mean opening"));
    let mut reader = csv::Reader::from_path(&csv).expect("csv");
    let header: Vec<String> = reader
        .headers()
        .expect("header")
        .iter()
        .map(str::to_string)
        .collect();
    assert_eq!(&header[..4], ["t_s", "voltage_v", "x3_m", "x4_m"]);
    let p = Preset::demonstrator();
    let gain = Derived::new(&p)
        .first_active()
        .expect("active cell")
        .stroke_per_volt_m_per_v;
    let exc = Excitation::pulsating(750.0, 2.0, 5);
    // The CLI's f0 and ζ: the flap mode at the operating point (375 V held).
    let osc = acmlab::sim::FlapAnalogue::for_excitation(&p, &exc)
        .expect("flap mode")
        .oscillator();
    // Reference: an independent RK4 integration at 0.1 ms, sampled at the CSV's times.
    let mut reference = Vec::new();
    common::rk4(&osc, &exc, gain, 8.0, 1e-4, |t, st| {
        reference.push((t, st.x))
    });
    let mut rows = 0;
    let mut compared = 0;
    for rec in reader.records() {
        let rec = rec.expect("row");
        let t: f64 = rec[0].parse().expect("t");
        let x4: f64 = rec[3].parse().expect("x4");
        let k = reference.partition_point(|(tr, _)| *tr < t - 1e-9);
        if let Some((tr, xr)) = reference.get(k)
            && (tr - t).abs() < 1e-9
        {
            assert!(
                (x4 - xr).abs() <= 1e-6 * gain * 750.0,
                "t={t}: {x4} vs RK4 {xr}"
            );
            compared += 1;
        }
        assert!((rec[1].parse::<f64>().expect("u") - exc.voltage_v(t)).abs() < 1e-9);
        rows += 1;
    }
    assert_eq!(rows, 4251, "8.5 s at 2 ms");
    assert!(compared > 3900, "only {compared} rows compared with RK4");
}

#[test]
fn bad_frequency_exits_2_names_the_field_and_writes_nothing() {
    let dir = tempfile::tempdir().expect("tmp");
    let csv = dir.path().join("a.csv");
    acmlab()
        .args([
            "analytic",
            "--frequency",
            "0",
            "--cycles",
            "5",
            "--voltage",
            "750",
            "--csv",
        ])
        .arg(&csv)
        .assert()
        .code(2)
        .stderr(predicate::str::contains(
            "excitation.frequency_hz (--frequency) = 0",
        ))
        .stderr(predicate::str::contains("Hz"));
    assert!(!csv.exists());
    assert_eq!(
        std::fs::read_dir(dir.path()).expect("dir").count(),
        0,
        "no temp files left"
    );
}

#[test]
fn voltage_outside_the_mfc_range_exits_2() {
    acmlab()
        .args(["analytic", "--voltage", "2000"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains(
            "excitation.voltage_amplitude_v (--voltage) = 2000",
        ))
        .stderr(predicate::str::contains("-500 … 1500 V"));
}

#[test]
fn several_bad_inputs_get_one_line_each() {
    let out = acmlab()
        .args([
            "analytic",
            "--frequency",
            "nan",
            "--cycles",
            "0",
            "--set",
            "flap.mass_kg=-1",
        ])
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        err.lines().filter(|l| l.starts_with("error: ")).count(),
        3,
        "{err}"
    );
}

#[test]
fn negative_stiffness_in_a_preset_file_exits_2() {
    let dir = tempfile::tempdir().expect("tmp");
    let path = dir.path().join("bad.toml");
    let text = Preset::demonstrator().to_toml_string().replace(
        "passive_youngs_modulus_pa = 50000000000.0",
        "passive_youngs_modulus_pa = -5e10",
    );
    assert!(text.contains("-5e10"), "replacement applied");
    std::fs::write(&path, text).expect("write");
    acmlab()
        .args(["params", "--preset"])
        .arg(&path)
        .assert()
        .code(2)
        .stderr(predicate::str::contains(
            "actuator.passive_youngs_modulus_pa = -50000000000: must be > 0 Pa",
        ));
}

#[test]
fn missing_preset_file_exits_2() {
    acmlab()
        .args(["params", "--preset", "/nonexistent/x.toml"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains(
            "cannot read preset /nonexistent/x.toml",
        ));
}

#[test]
fn unwritable_output_folder_exits_2_before_running() {
    for args in [
        vec!["analytic", "--csv", "/nonexistent-dir/out.csv"],
        vec![
            "simulate",
            "--duration=1",
            "--csv",
            "/nonexistent-dir/out.csv",
        ],
        vec![
            "sweep",
            "--from=1",
            "--to=2",
            "--points=2",
            "--csv",
            "/nonexistent-dir/out.csv",
        ],
        vec![
            "study",
            "--vary=excitation.frequency_hz=1,2",
            "--duration=1",
            "--out",
            "/nonexistent-dir/out.csv",
        ],
        vec![
            "study",
            "merge",
            "part-1.csv",
            "part-2.csv",
            "--out",
            "/nonexistent-dir/out.csv",
        ],
    ] {
        acmlab()
            .args(&args)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(
                "cannot write /nonexistent-dir/out.csv",
            ));
    }
}

#[test]
fn typo_in_a_set_key_exits_2() {
    acmlab()
        .args(["params", "--set", "flap.counterwieght_mass_kg=0.1"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains(
            "flap.counterwieght_mass_kg: unknown key",
        ));
}

#[test]
fn simulate_writes_the_over_critical_run_with_the_documented_header() {
    let dir = tempfile::tempdir().expect("tmp");
    let csv = dir.path().join("s.csv");
    let json = dir.path().join("s.json");
    acmlab()
        .args([
            "simulate",
            "--frequency",
            "2",
            "--cycles",
            "5",
            "--voltage",
            "750",
            "--duration",
            "4",
            "--csv",
        ])
        .arg(&csv)
        .arg("--json")
        .arg(&json)
        .assert()
        .success()
        .stdout(predicate::str::contains("over-critical"))
        .stdout(predicate::str::contains("real-time factor"));
    let text = std::fs::read_to_string(&csv).expect("csv");
    assert!(
        text.starts_with("t_s,voltage_v,x3_m,x4_m,flap_deg,"),
        "{}",
        &text[..80]
    );
    // The step is chosen for the 0.01° tolerance on the output grid (2 ms): one row per 2 ms
    // over 4 s, each at a whole number of intervals whatever step was chosen.
    assert_eq!(
        text.lines().count(),
        1 + 2001,
        "header + one row per 2 ms over 4 s"
    );
    for (k, line) in text.lines().skip(1).enumerate().step_by(97) {
        let t: f64 = line
            .split(',')
            .next()
            .and_then(|c| c.parse().ok())
            .expect("t");
        assert!((t - 0.002 * k as f64).abs() < 1e-9, "row {k} at t = {t}");
    }
    let doc = common::read_json(&json);
    let mean = doc["summary_deg"]["mean"].as_f64().expect("mean");
    assert!((9.0..=14.0).contains(&mean), "{mean}");
}

#[test]
fn simulate_rejects_bad_input_with_exit_2_and_no_file() {
    let dir = tempfile::tempdir().expect("tmp");
    let csv = dir.path().join("s.csv");
    for (args, needle) in [
        (
            vec!["--tolerance", "5"],
            "simulation.tolerance_deg (--tolerance) = 5: must be within 0.0001 … 1 °",
        ),
        (
            vec!["--frequency", "nan"],
            "excitation.frequency_hz (--frequency) = NaN",
        ),
        (
            vec!["--frequency", "0"],
            "excitation.frequency_hz (--frequency) = 0",
        ),
        (
            vec!["--set", "flap.counterweight_mass_kg=-0.05"],
            "flap.counterweight_mass_kg = -0.05",
        ),
        (
            vec!["--frequency", "50", "--dt", "0.005"],
            "simulation.time_step_s (--dt) = 0.005: too coarse",
        ),
        (vec!["--cells", "exact"], "unknown cell model"),
    ] {
        acmlab()
            .arg("simulate")
            .args(&args)
            .arg("--csv")
            .arg(&csv)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(needle));
        assert!(!csv.exists(), "{args:?} wrote a file");
    }
}

#[test]
fn devices_folders_fifos_and_huge_files_are_refused_at_once_not_read() {
    let dir = tempfile::tempdir().expect("tmp");
    let fifo = dir.path().join("fifo.toml");
    assert!(
        std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .expect("mkfifo")
            .success()
    );
    let huge = dir.path().join("huge.toml");
    std::fs::File::create(&huge)
        .and_then(|f| f.set_len(acmlab::model::load::MAX_PRESET_BYTES + 1))
        .expect("sparse file");
    let folder = dir.path().display().to_string();
    for (args, says) in [
        (
            vec!["simulate", "--preset", "/dev/zero"],
            "not a regular file",
        ),
        (
            vec!["simulate", "--preset", fifo.to_str().expect("utf-8")],
            "not a regular file",
        ),
        (vec!["simulate", "--preset", &folder], "is a folder"),
        (
            vec!["params", "--preset", huge.to_str().expect("utf-8")],
            "over the limit",
        ),
        (
            vec!["compare", "--measured", "/dev/zero", "--frequency", "1"],
            "not a regular file",
        ),
    ] {
        acmlab()
            .args(&args)
            .timeout(std::time::Duration::from_secs(20))
            .assert()
            .code(2)
            .stderr(predicate::str::contains(says));
    }
}

#[test]
fn a_study_whose_chart_cannot_be_written_stops_before_its_first_run() {
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("s.csv");
    acmlab()
        .args([
            "study",
            "--vary=excitation.frequency_hz=1,2",
            "--duration=1",
        ])
        .arg("--out")
        .arg(&out)
        .args(["--plot", "/nonexistent-dir/p.png"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains(
            "cannot write /nonexistent-dir/p.png",
        ));
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .expect("dir")
        .filter_map(|e| e.ok().map(|e| e.file_name()))
        .collect();
    assert!(left.is_empty(), "left {left:?}");
}

#[test]
fn bench_compares_a_step_that_does_not_divide_its_sample_interval_at_the_same_instants() {
    // 7 ms against the 10-ms samples: taking the first step after each sample time reported
    // 0.14° RMS of mere timing on these 3 s; interpolated at the sample times it is 0.027°.
    let out = acmlab()
        .args(["bench", "--condensed-only", "--duration=3", "--dts=0.007"])
        .output()
        .expect("bench runs");
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    let row = text
        .lines()
        .find(|l| l.starts_with("| condensed | 7 | (1, 1)"))
        .unwrap_or_else(|| panic!("no 7-ms (1, 1) row in\n{text}"));
    let rms: f64 = row
        .trim_end_matches('|')
        .rsplit('|')
        .next()
        .and_then(|c| c.trim().parse().ok())
        .unwrap_or_else(|| panic!("no RMS in {row}"));
    assert!(rms < 0.05, "{row}");
}

/// The scheme line says what the run's joints took: the full cell's dampers are not centred,
/// the condensed cells' centring is limited per joint, and `--gamma 0` asks for none.
#[test]
fn simulate_says_how_far_each_run_centred_its_dampers() {
    let line = |args: &[&str]| -> String {
        let mut all = vec!["--duration=0.1", "--no-estimate"];
        all.extend_from_slice(args);
        simulate_line(&all, "rapier3d multibody")
    };
    assert!(
        line(&["--cells=full"]).contains("0 on every joint: its dampers are not centred"),
        "{}",
        line(&["--cells=full"])
    );
    let condensed = line(&[]);
    assert!(condensed.contains("limited for stability"), "{condensed}");
    assert!(line(&["--gamma=0"]).contains("γ = 0 (none asked)"));
}

#[test]
fn simulate_says_how_fast_its_error_was_taken_to_fall_or_that_the_run_was_too_short() {
    // 0.002° on the 2-Hz default: the cost model's first step is 1 ms, extrapolated.
    let line = |duration: &str| {
        simulate_line(
            &["--duration", duration, "--tolerance", "0.002"],
            "error estimate of the flap angle",
        )
    };
    let measured = line("0.5");
    assert!(
        measured.contains(
            "× per halving of the step, measured at dt = 0.0005 s over the first 0.062 s"
        ),
        "{measured}"
    );
    let short = line("0.004");
    assert!(
        short.contains("too short to measure how fast its error falls: taken for 2 ×"),
        "{short}"
    );
}

#[test]
fn a_plain_run_says_how_fast_its_own_error_was_taken_to_fall_and_a_half_step_companion_does_not() {
    let line = |dt: &str| {
        simulate_line(
            &["--duration", "2", "--dt", dt],
            "error estimate of the flap angle",
        )
    };
    let doubled = line("0.004");
    assert!(
        doubled.contains("(against a companion run at dt = 0.008 s; its error taken to fall ")
            && doubled.contains(
                "× per halving of the step, measured at dt = 0.002 s over the first 0.250 s)"
            ),
        "{doubled}"
    );
    // At 7 ms the companion is at 14 ms, the largest a companion takes.
    let coarsest = line("0.007");
    assert!(
        coarsest.contains("(against a companion run at dt = 0.014 s; its error taken to fall ")
            && coarsest.contains("measured at dt = 0.0035 s over the first 0.250 s)"),
        "{coarsest}"
    );
    // With hysteresis the companion is at half the step: no rate measured.
    let halved = simulate_line(
        &[
            "--duration",
            "2",
            "--dt",
            "0.002",
            "--preset",
            "assets/demonstrator-hysteresis.toml",
        ],
        "error estimate of the flap angle",
    );
    assert!(
        halved.ends_with("(against a companion run at dt = 0.001 s)"),
        "{halved}"
    );
}

/// The line of `acmlab simulate ARGS`'s output that starts with `prefix` (the run must succeed).
fn simulate_line(args: &[&str], prefix: &str) -> String {
    let out = acmlab().arg("simulate").args(args).output().expect("runs");
    assert!(out.status.success(), "{out:?}");
    let text = String::from_utf8_lossy(&out.stdout).to_string();
    text.lines()
        .find(|l| l.starts_with(prefix))
        .unwrap_or_else(|| panic!("no line starting with {prefix:?} in {text}"))
        .to_string()
}

#[test]
fn bench_accuracy_runs_one_member_at_its_own_tolerance_and_names_its_step_in_milliseconds() {
    // The paper's 10-Hz case: plain at 2 ms, the cost model's first step (driven far over its
    // mode the flap moves no faster than at 1 Hz), as a default simulate runs it.
    let out = acmlab()
        .args(["bench", "--accuracy", "--member", "5"])
        .output()
        .expect("runs");
    assert!(out.status.success(), "{out:?}");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("each run (its own tolerance)"), "{text}");
    assert!(
        text.contains("| 5 | paper: 750 V pulsating, 10 Hz | 2.000 (1) |"),
        "{text}"
    );
    assert!(
        text.contains("within 0.01° RMS and 0.03° max: 1 of 1"),
        "{text}"
    );
    let worst = text
        .lines()
        .find(|l| l.starts_with("worst: "))
        .unwrap_or_else(|| panic!("no worst line in {text}"));
    assert!(
        worst.starts_with("worst: paper: 750 V pulsating, 10 Hz at 2.000 ms, "),
        "{worst}"
    );
}

#[test]
fn bench_accuracy_takes_a_tolerance_or_the_default_step_not_both() {
    let out = acmlab()
        .args([
            "bench",
            "--accuracy",
            "--default-step",
            "--tolerance",
            "0.01",
        ])
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2), "{out:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--default-step") && err.contains("--tolerance"),
        "{err}"
    );
}

#[test]
fn the_window_refuses_a_measured_file_it_cannot_read_before_opening() {
    // Checked before the display is looked for: the same one line with or without a display.
    let dir = tempfile::tempdir().expect("tmp");
    let bad = dir.path().join("m.csv");
    std::fs::write(&bad, "t_s,angle_deg\n0,abc\n").expect("written");
    for path in [dir.path().join("missing.csv"), bad] {
        let out = acmlab()
            .args(["gui", "--measured"])
            .arg(&path)
            .env_remove("DISPLAY")
            .env_remove("WAYLAND_DISPLAY")
            .output()
            .expect("runs");
        assert_eq!(out.status.code(), Some(2), "{out:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.starts_with("error: --measured: "), "{err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    }
}
