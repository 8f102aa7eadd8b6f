//! Input shaping on the rapier model: a small move shaped by ZVD leaves almost nothing of the
//! unshaped residual (also with the mode 10 % off, where ZV fails), ends at the held-voltage
//! equilibrium, keeps the estimate's order on the run's grid; a large move through the
//! softening flap mode; the hysteresis preset with and without the inverse; bad input refused.

use assert_cmd::Command;
use predicates::prelude::*;

use acmlab::model::{Preset, ShaperKind};
use acmlab::run::RunRequest;
use acmlab::run::shaping::{measure_residual, shaped_command};
use acmlab::sim::{ModalAnalysis, SimOptions};

fn preset(overrides: &[String]) -> Preset {
    acmlab::model::load(None, overrides).expect("valid preset")
}

fn small_move(kind: &str, extra: &[String]) -> Preset {
    let mut o: Vec<String> = [
        "excitation.waveform=\"step\"",
        "excitation.step_from_v=350",
        "excitation.voltage_amplitude_v=400",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    o.push(format!("shaper.kind=\"{kind}\""));
    o.extend_from_slice(extra);
    preset(&o)
}

fn flap_mode_at_400(p: &Preset) -> (f64, f64) {
    let m = ModalAnalysis::at_voltage(p, 400.0).expect("modes");
    let f = m.flap_mode();
    (f.natural_frequency_hz, f.damping_ratio)
}

#[test]
fn zvd_leaves_under_five_percent_of_a_small_moves_residual_and_ends_at_the_equilibrium() {
    let p = small_move("zvd", &[]);
    let (m, _, _) = measure_residual(&p, None).expect("runs");
    assert!(m.unshaped.peak_to_peak_deg > 1.0, "{m:?}");
    assert!(m.ratio <= 0.05, "ZVD left {:.2} %", 100.0 * m.ratio);
    let equilibrium = ModalAnalysis::at_voltage(&p, 400.0)
        .expect("modes")
        .equilibrium_flap_angle_rad()
        .to_degrees();
    assert!(
        (m.shaped.final_deg - equilibrium).abs() <= 0.02,
        "final {} vs {equilibrium}",
        m.shaped.final_deg
    );
}

/// The counterweight that puts the flap mode at 400 V at `target_hz`, by bisection in
/// [lo, hi] (the mode falls as the counterweight grows there).
fn counterweight_for(target_hz: f64, mut lo: f64, mut hi: f64) -> f64 {
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        let p = preset(&[format!("flap.counterweight_mass_kg={mid}")]);
        if flap_mode_at_400(&p).0 > target_hz {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

#[test]
fn zvd_holds_with_the_mode_ten_percent_off_where_zv_fails() {
    let (f0, zeta) = flap_mode_at_400(&Preset::demonstrator());
    let design = [
        format!("shaper.mode_hz=[{f0}]"),
        format!("shaper.zeta=[{zeta}]"),
    ];
    let base = Preset::demonstrator().flap.counterweight_mass_kg;
    for (ratio, lo, hi) in [(0.9, base, 0.05), (1.1, 0.04, base)] {
        let m = counterweight_for(ratio * f0, lo, hi);
        let mut extra = design.to_vec();
        extra.push(format!("flap.counterweight_mass_kg={m}"));
        let detuned = flap_mode_at_400(&small_move("none", &extra[2..])).0;
        assert!((detuned / f0 - ratio).abs() < 1e-3, "{detuned} vs {f0}");
        let zvd = measure_residual(&small_move("zvd", &extra), None)
            .expect("runs")
            .0;
        let zv = measure_residual(&small_move("zv", &extra), None)
            .expect("runs")
            .0;
        println!(
            "mode ×{ratio} (counterweight {m:.6} kg): ZVD {:.2} %, ZV {:.2} %",
            100.0 * zvd.ratio,
            100.0 * zv.ratio
        );
        assert!(
            zvd.ratio <= 0.05,
            "mode ×{ratio}: ZVD left {:.2} %",
            100.0 * zvd.ratio
        );
        // ZV has no robustness: a tenth off leaves several times ZVD's residual.
        assert!(
            zv.ratio > 0.08 && zv.ratio > 3.0 * zvd.ratio,
            "mode ×{ratio}: ZV {:.2} %, ZVD {:.2} %",
            100.0 * zv.ratio,
            100.0 * zvd.ratio
        );
    }
}

#[test]
fn a_shaped_steps_impulses_sit_on_the_runs_grid_and_keep_the_estimates_order() {
    let p = small_move("zvd", &[]);
    let run = RunRequest::new(&p, SimOptions::from_preset(&p), 12.0)
        .preset_tolerance()
        .run()
        .expect("runs");
    let report = run.shaping.as_ref().expect("shaped");
    let h = run.options.time_step_s;
    assert!((report.grid_s - 4.0 * h).abs() < 1e-15);
    for i in report.applied.impulses() {
        let k = i.time_s / report.grid_s;
        assert!((k - k.round()).abs() < 1e-9, "{} s off the grid", i.time_s);
    }
    assert!((report.applied.total() - 1.0).abs() < 1e-12);
    assert_eq!(report.clipped_steps, 0);
    // Off the grid the companions would see each stair a step apart: first order.
    let e = run.error_estimate.expect("estimate");
    let rate = e.rate_per_halving.expect("rate measured");
    assert!(rate > 3.0, "error falls only {rate} × per halving");
}

#[test]
fn the_best_shaper_of_a_large_move_leaves_under_ten_percent() {
    let mut best = (f64::INFINITY, String::new());
    let mut table = Vec::new();
    for kind in ["zv", "zvd", "zvdd", "ei", "ei2", "si"] {
        let p = preset(&[
            "excitation.waveform=\"step\"".into(),
            "excitation.voltage_amplitude_v=750".into(),
            format!("shaper.kind=\"{kind}\""),
        ]);
        let (m, _, unshaped) = measure_residual(&p, None).expect("runs");
        // The unshaped move overshoots to about 39°.
        let peak = unshaped
            .flap_curve()
            .1
            .iter()
            .copied()
            .fold(f64::MIN, f64::max);
        assert!((35.0..43.0).contains(&peak), "unshaped peak {peak}");
        table.push(format!("{kind} {:.2} %", 100.0 * m.ratio));
        if m.ratio < best.0 {
            best = (m.ratio, kind.to_string());
        }
    }
    println!("0 → 750 V: {}", table.join(", "));
    assert!(best.0 <= 0.10, "best {} : {}", best.1, table.join(", "));
}

#[test]
fn with_hysteresis_the_inverse_keeps_shaping_working_and_without_it_shaping_is_worse() {
    let large = |file: Option<&str>, compensate: &str| {
        let mut o = vec![
            "excitation.waveform=\"step\"".to_string(),
            "excitation.voltage_amplitude_v=750".to_string(),
            "shaper.kind=\"zvd\"".to_string(),
        ];
        if file.is_some() {
            o.push(format!("hysteresis.compensate={compensate}"));
        }
        let p = acmlab::model::load(file.map(std::path::Path::new), &o).expect("preset");
        measure_residual(&p, None).expect("runs").0.ratio
    };
    let file = Some(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/demonstrator-hysteresis.toml"
    ));
    let plain = large(None, "");
    let inverse = large(file, "true");
    let without = large(file, "false");
    println!(
        "ZVD 0 → 750 V: no hysteresis {plain:.4}, hysteresis with the inverse {inverse:.4}, without {without:.4}"
    );
    assert!(inverse <= 1.5 * plain, "{inverse} vs {plain}");
    assert!(without > inverse, "{without} vs {inverse}");
}

#[test]
fn a_shaper_resolved_from_the_preset_uses_the_flap_mode_at_the_moves_end() {
    let p = small_move("zv", &[]);
    let c = shaped_command(&p).expect("designs").expect("a shaper");
    let (f, z) = flap_mode_at_400(&p);
    assert_eq!(c.kind, ShaperKind::Zv);
    assert!((c.modes[0].natural_frequency_hz - f).abs() < 1e-12);
    assert!((c.modes[0].damping_ratio - z).abs() < 1e-12);
    // Half a damped period later, the second impulse.
    let td = 1.0 / (f * (1.0 - z * z).sqrt());
    assert!((c.train.duration_s() - 0.5 * td).abs() < 1e-12);
}

fn acmlab() -> Command {
    Command::cargo_bin("acmlab").expect("binary built")
}

#[test]
fn the_shaper_command_prints_exact_times_and_writes_its_curve() {
    let dir = tempfile::tempdir().expect("dir");
    let csv = dir.path().join("zvd.csv");
    let png = dir.path().join("zvd.png");
    acmlab()
        .args([
            "shaper",
            "zvd",
            "--shaper-mode-hz",
            "0.65",
            "--shaper-zeta",
            "0.05",
        ])
        .arg("--csv")
        .arg(&csv)
        .arg("--plot")
        .arg(&png)
        .assert()
        .success()
        .stdout(predicate::str::contains("0.770194114"))
        .stdout(predicate::str::contains("1.540388229"));
    let text = std::fs::read_to_string(&csv).expect("csv");
    assert!(
        text.starts_with("frequency_ratio,residual,residual_half_zeta,residual_one_and_half_zeta")
    );
    assert_eq!(text.lines().count(), 402);
    assert!(image::open(&png).expect("png").width() > 100);
}

#[test]
fn bad_shaper_input_is_refused_in_one_line() {
    for (args, names) in [
        (
            vec!["simulate", "--shaper", "zvd", "--shaper-zeta", "1.2"],
            "shaper.zeta",
        ),
        (
            vec!["simulate", "--shaper", "zvd", "--shaper-mode-hz", "nan"],
            "shaper.mode_hz",
        ),
        (
            vec!["simulate", "--shaper", "zvd", "--shaper-mode-hz", "0"],
            "shaper.mode_hz",
        ),
        (vec!["simulate", "--shaper", "zx"], "zx"),
        (
            vec!["simulate", "--step-from", "100"],
            "excitation.step_from_v",
        ),
        (
            vec!["simulate", "--waveform", "step", "--step-from", "2000"],
            "excitation.step_from_v",
        ),
        (
            vec!["simulate", "--shaper", "zvd", "--shaper-zeta", "0.1,0.2"],
            "shaper.zeta",
        ),
        (
            vec!["simulate", "--shaper", "zv", "--shaper-band", "0.5,0.7"],
            "shaper.band_low_hz",
        ),
        (
            vec![
                "shaper",
                "si",
                "--shaper-band",
                "0.8,0.5",
                "--shaper-mode-hz",
                "0.6",
            ],
            "shaper.band_high_hz",
        ),
        (vec!["shaper", "none"], "KIND"),
    ] {
        let out = acmlab().args(&args).output().expect("runs");
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(names), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}

/// Lesson 6's answer from real runs on either side of each boundary: the ZV step designed for
/// the flap mode hardly rings, one designed for a mode far off rings about half as much, the
/// unshaped step as much.
#[test]
fn lesson_six_classifies_real_runs_on_either_side_of_its_boundaries() {
    use acmlab::lessons::{LessonRun, predict::right_answer, setup};
    let base = Preset::demonstrator();
    let lesson = setup(6, &base).expect("setup");
    let answer = |p: &Preset| {
        let out = RunRequest::new(p, SimOptions::from_preset(p), 8.0)
            .preset_tolerance()
            .run()
            .expect("runs");
        let (t, y) = out.flap_curve();
        let run = LessonRun::analyse(p, &t, &y).expect("analyses");
        (
            right_answer(6, p, &run),
            run.shaped.map_or(1.0, |r| r.ratio),
        )
    };
    let (f, z) = {
        let c = shaped_command(&lesson).expect("designs").expect("zv");
        (c.modes[0].natural_frequency_hz, c.modes[0].damping_ratio)
    };
    let at = |ratio: f64| {
        let mut p = lesson.clone();
        p.shaper.mode_hz = vec![ratio * f];
        p.shaper.zeta = vec![z];
        p
    };
    let mut none = lesson.clone();
    none.shaper.kind = ShaperKind::None;
    let cases = [(lesson.clone(), 2), (at(0.6), 1), (at(1.5), 1), (none, 0)];
    for (p, expected) in cases {
        let (got, ratio) = answer(&p);
        println!(
            "lesson 6, mode ×{:?}: residual {ratio:.3} → answer {got}",
            p.shaper.mode_hz
        );
        assert_eq!(got, expected, "residual ratio {ratio}");
    }
}
