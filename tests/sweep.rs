//! The frequency sweep: in the linear regime the forced amplitude peaks near the flap mode and
//! follows the analytic 1-DOF transmissibility away from resonance.

use acmlab::model::Preset;
use acmlab::sweep::sweep;
use assert_cmd::Command;

#[test]
fn a_small_signal_sweep_peaks_near_f0_and_agrees_with_the_analytic_amplitude() {
    let mut p = Preset::demonstrator();
    p.excitation.voltage_amplitude_v = 50.0;
    p.excitation.cycles = 8;
    // The flap is nearly spring-forced: ≈2 % of its modal damping sits in the forcing path.
    p.analytic.forcing_damping_share = 0.02;
    let frequencies = [0.3, 0.5, 0.7, 0.78, 0.9, 1.3, 2.0];
    let points = sweep(&p, &frequencies, 0.0, 2, &|_| {}).expect("sweeps");
    let peak = points
        .iter()
        .max_by(|a, b| a.amplitude_deg.total_cmp(&b.amplitude_deg))
        .expect("points");
    assert!(
        (0.65..=0.85).contains(&peak.frequency_hz),
        "peak at {} Hz",
        peak.frequency_hz
    );
    for q in points
        .iter()
        .filter(|q| q.frequency_hz <= 0.5 || q.frequency_hz >= 1.3)
    {
        // The linear model of the mechanism (Bode, at the operating point) within 5 %.
        let linear = q.amplitude_deg / q.linear_amplitude_deg;
        assert!(
            (linear - 1.0).abs() <= 0.05,
            "{} Hz: simulated ±{}° vs linear model ±{}°",
            q.frequency_hz,
            q.amplitude_deg,
            q.linear_amplitude_deg
        );
        let ratio = q.amplitude_deg / q.analytic_amplitude_deg;
        assert!(
            (ratio - 1.0).abs() <= 0.3,
            "{} Hz: simulated ±{}° vs analytic ±{}°",
            q.frequency_hz,
            q.amplitude_deg,
            q.analytic_amplitude_deg
        );
    }
    for q in &points {
        assert!(
            (q.mean_deg - points[0].mean_deg).abs() < 0.15,
            "the mean opening stays half the stroke: {q:?}"
        );
    }
}

#[test]
fn sweep_cli_writes_the_documented_csv_and_a_png() {
    let dir = tempfile::tempdir().expect("tmp");
    let (csv, png) = (dir.path().join("s.csv"), dir.path().join("s.png"));
    Command::cargo_bin("acmlab")
        .expect("binary")
        .args([
            "sweep",
            "--from",
            "1",
            "--to",
            "4",
            "--points",
            "3",
            "--voltage",
            "750",
            "--cycles",
            "4",
            "--decay",
            "0",
            "--csv",
        ])
        .arg(&csv)
        .arg("--plot")
        .arg(&png)
        .assert()
        .success();
    let text = std::fs::read_to_string(&csv).expect("csv");
    assert!(
        text.starts_with(
            "frequency_hz,mean_deg,amplitude_deg,phase_lag_deg,analytic_amplitude_deg"
        ),
        "{text}"
    );
    assert_eq!(text.lines().count(), 4);
    let img = image::open(&png).expect("png decodes");
    assert_eq!((img.width(), img.height()), (1000, 960));
}

#[test]
fn compare_reads_a_measurement_and_reports_the_rms_error() {
    let dir = tempfile::tempdir().expect("tmp");
    let measured = dir.path().join("m.csv");
    // A "measurement": the simulated response itself, written with semicolons and decimal commas.
    let out = Command::cargo_bin("acmlab")
        .expect("binary")
        .args([
            "simulate",
            "--frequency",
            "2",
            "--cycles",
            "3",
            "--duration",
            "3",
            "--csv",
        ])
        .arg(dir.path().join("sim.csv"))
        .output()
        .expect("runs");
    assert!(out.status.success());
    let mut reader = csv::Reader::from_path(dir.path().join("sim.csv")).expect("csv");
    // A "measurement": the simulated response shifted 0.1 s earlier in time, offset by +0.5°
    // and with ±0.2° alternating noise, written with semicolons and decimal commas. With
    // --offset 0.1 the reported RMS must be √(0.5² + 0.2²) = 0.539°.
    let mut text = String::from("Zeit [s];Winkel [°]\n");
    for (k, rec) in reader.records().step_by(5).enumerate() {
        let rec = rec.expect("row");
        let t: f64 = rec[0].parse().expect("t");
        if t < 0.1 {
            continue;
        }
        let phi: f64 = rec[4].parse().expect("phi");
        let noise = if k % 2 == 0 { 0.2 } else { -0.2 };
        text.push_str(&format!("{};{}\n", t - 0.1, phi + 0.5 + noise).replace('.', ","));
    }
    std::fs::write(&measured, text).expect("write");
    let out = Command::cargo_bin("acmlab")
        .expect("binary")
        .args([
            "compare",
            "--frequency",
            "2",
            "--cycles",
            "3",
            "--offset",
            "0.1",
            "--measured",
        ])
        .arg(&measured)
        .output()
        .expect("runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{stdout}");
    let rms: f64 = stdout
        .split("RMS difference to the simulation ")
        .nth(1)
        .and_then(|r| r.split('°').next())
        .and_then(|v| v.trim().parse().ok())
        .unwrap_or_else(|| panic!("no RMS in {stdout}"));
    assert!((rms - 0.5385).abs() < 0.003, "RMS {rms}° (expected 0.539°)");
    // Without the offset the curves are 0.1 s apart: a clearly larger difference.
    let out = Command::cargo_bin("acmlab")
        .expect("binary")
        .args(["compare", "--frequency", "2", "--cycles", "3", "--measured"])
        .arg(&measured)
        .output()
        .expect("runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let unshifted: f64 = stdout
        .split("RMS difference to the simulation ")
        .nth(1)
        .and_then(|r| r.split('°').next())
        .and_then(|v| v.trim().parse().ok())
        .unwrap_or_else(|| panic!("no RMS in {stdout}"));
    assert!(unshifted > rms + 0.2, "{unshifted}° vs {rms}°");
    std::fs::write(&measured, "t,a\n0,0\n0.1,zz\n").expect("write");
    Command::cargo_bin("acmlab")
        .expect("binary")
        .args(["compare", "--measured"])
        .arg(&measured)
        .assert()
        .code(2)
        .stderr(predicates::str::contains("line 3"));
}
