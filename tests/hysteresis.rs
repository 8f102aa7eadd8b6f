//! The MFC's hysteresis in the mechanism: `model = "none"` is bit-identical to the paper's
//! model (golden runs recorded before the hysteresis existed), the experiment's remnant
//! opening and smaller forced oscillation, the compensation that brings the mechanical curve
//! back, and the energy balance with a hysteretic stroke.

use std::path::Path;

use acmlab::model::{self, Derived, Preset};
use acmlab::sim::{SimOptions, Simulation};

fn preset(path: Option<&str>, overrides: &[&str]) -> Preset {
    let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let path = path.map(|p| Path::new(env!("CARGO_MANIFEST_DIR")).join(p));
    model::load(path.as_deref(), &overrides).expect("valid preset")
}

fn hysteresis_preset(overrides: &[&str]) -> Preset {
    preset(Some("assets/demonstrator-hysteresis.toml"), overrides)
}

fn run(p: &Preset, duration_s: f64) -> Simulation {
    let mut sim = Simulation::with_options(p, SimOptions::from_preset(p)).expect("builds");
    sim.run_until(duration_s).expect("runs");
    sim
}

fn column(sim: &Simulation, name: &str) -> Vec<f64> {
    sim.recorder().series(name).expect("column")
}

fn rms(a: &[f64], b: &[f64]) -> f64 {
    (a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / a.len() as f64).sqrt()
}

/// Compares a run with a golden CSV (every 40th row of the columns the paper's model had; the
/// condensed one recorded before the hysteresis model existed and re-recorded when its Coriolis
/// forces became explicit — a change of the scheme, 0.027° RMS / 0.054° max at 2 ms, the
/// implicit Coriolis forces' error —, the full-cell one re-recorded when the pre-roll got a
/// rest threshold relative to the flap mode's energy — the flap moved by 4e-6° — and when its
/// dampers stopped being centred and its Coriolis forces became explicit, changes of the
/// scheme, 0.0006° at 4 s): every golden column must match bit for bit.
/// `UPDATE_GOLDEN=1 cargo test --test hysteresis` rewrites them (after a change of the scheme,
/// named in this comment).
fn assert_matches_golden(golden: &str, p: &Preset, duration_s: f64) {
    let sim = run(p, duration_s);
    let table = sim.recorder().table();
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden")
        .join(golden);
    let mut reader = csv::Reader::from_path(&path).expect("golden csv");
    let header: Vec<String> = reader
        .headers()
        .expect("header")
        .iter()
        .map(str::to_string)
        .collect();
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        rewrite_golden(&path, &header, table);
        return;
    }
    let mut compared = 0;
    for (k, record) in reader.records().enumerate() {
        let record = record.expect("row");
        let row = &table.rows[40 * k];
        for (name, text) in header.iter().zip(record.iter()) {
            let i = table
                .column_index(name)
                .unwrap_or_else(|| panic!("column {name} missing"));
            let expected: f64 = text.parse().expect("number");
            assert!(
                row[i].to_bits() == expected.to_bits(),
                "{golden}: row {} column {name}: {} vs golden {expected}",
                40 * k,
                row[i]
            );
            compared += 1;
        }
    }
    assert!(compared > 1000, "only {compared} values compared");
}

/// Writes every 40th row of `table`'s columns named in `header` to `path` (as the CSV writer
/// writes numbers: shortest round-trip decimals, so the comparison stays bit for bit).
fn rewrite_golden(path: &Path, header: &[String], table: &acmlab::io::Table) {
    let mut writer = csv::Writer::from_path(path).expect("writable golden");
    writer.write_record(header).expect("header");
    let columns: Vec<usize> = header
        .iter()
        .map(|n| table.column_index(n).expect("column"))
        .collect();
    for row in table.rows.iter().step_by(40) {
        writer
            .write_record(columns.iter().map(|&i| acmlab::io::format_number(row[i])))
            .expect("row");
    }
    writer.flush().expect("flush");
}

#[test]
fn without_hysteresis_a_condensed_run_is_bit_identical_to_the_paper_model() {
    let p = preset(
        None,
        &[
            "excitation.frequency_hz=1",
            "excitation.cycles=5",
            "hysteresis.model=\"none\"",
            // The step the golden run was recorded at (the shipped default then).
            "simulation.time_step_s=0.002",
        ],
    );
    assert_matches_golden("none_1hz_condensed.csv", &p, 8.0);
}

#[test]
fn without_hysteresis_a_full_cell_run_is_bit_identical_to_the_paper_model() {
    let p = preset(
        None,
        &[
            "excitation.frequency_hz=2",
            "excitation.cycles=3",
            "excitation.voltage_amplitude_v=500",
            "simulation.cells=\"full\"",
            // The step the golden run was recorded at (the shipped default then).
            "simulation.time_step_s=0.001",
        ],
    );
    assert_matches_golden("none_2hz_full.csv", &p, 4.0);
}

#[test]
fn with_hysteresis_the_flap_does_not_regain_the_horizontal() {
    let burst = [
        "excitation.frequency_hz=1",
        "excitation.cycles=5",
        "excitation.voltage_amplitude_v=750",
    ];
    let hyst = run(&hysteresis_preset(&burst), 13.0);
    let mut plain = burst.to_vec();
    plain.push("hysteresis.model=\"none\"");
    // At the hysteretic runs' step (the default caps it at 2 ms with hysteresis, 4 ms without).
    plain.push("simulation.time_step_s=0.002");
    let mech = run(&hysteresis_preset(&plain), 13.0);
    let final_hyst = *column(&hyst, "flap_deg").last().expect("rows");
    let final_mech = *column(&mech, "flap_deg").last().expect("rows");
    assert!(
        final_hyst >= 0.5,
        "remnant {final_hyst}° (expected an opening ≥ 0.5°)"
    );
    assert!(
        final_mech.abs() <= 0.3,
        "mechanical model ends at {final_mech}°"
    );
    // The remnant comes from the MFC's remnant stroke at 0 V, not from the mechanism.
    let x3 = *column(&hyst, "x3_free_m").last().expect("rows");
    assert!(x3 > 0.0, "remnant free stroke {x3} m");
    assert_eq!(*column(&hyst, "voltage_v").last().expect("rows"), 0.0);
}

/// Amplitude of the forced harmonic at `f` over the burst (after the first cycle), least squares.
fn forced_amplitude(sim: &Simulation, f: f64, cycles: f64) -> f64 {
    let t = column(sim, "t_s");
    let y = column(sim, "flap_deg");
    let (mut s, mut c, mut n) = (0.0, 0.0, 0.0);
    let mean: f64 = {
        let sel: Vec<f64> = t
            .iter()
            .zip(&y)
            .filter(|(t, _)| **t > 1.0 / f && **t < cycles / f)
            .map(|(_, y)| *y)
            .collect();
        sel.iter().sum::<f64>() / sel.len() as f64
    };
    for (ti, yi) in t.iter().zip(&y) {
        if *ti > 1.0 / f && *ti < cycles / f {
            let w = std::f64::consts::TAU * f * ti;
            s += (yi - mean) * w.sin();
            c += (yi - mean) * w.cos();
            n += 1.0;
        }
    }
    2.0 * (s * s + c * c).sqrt() / n
}

#[test]
fn with_hysteresis_the_2_hz_forced_oscillation_is_smaller() {
    let burst = [
        "excitation.frequency_hz=2",
        "excitation.cycles=10",
        "excitation.voltage_amplitude_v=750",
    ];
    let hyst = run(&hysteresis_preset(&burst), 5.0);
    let mut plain = burst.to_vec();
    plain.push("hysteresis.model=\"none\"");
    let mech = run(&hysteresis_preset(&plain), 5.0);
    let (a_h, a_m) = (
        forced_amplitude(&hyst, 2.0, 10.0),
        forced_amplitude(&mech, 2.0, 10.0),
    );
    assert!(
        a_h < 0.9 * a_m,
        "±{a_h}° with hysteresis vs ±{a_m}° without"
    );
}

#[test]
fn compensation_brings_the_mechanical_curve_back() {
    let burst = [
        "excitation.frequency_hz=1",
        "excitation.cycles=5",
        "excitation.voltage_amplitude_v=750",
    ];
    let mut with = burst.to_vec();
    with.push("hysteresis.compensate=true");
    let comp = run(&hysteresis_preset(&with), 13.0);
    let hyst = run(&hysteresis_preset(&burst), 13.0);
    let mut plain = burst.to_vec();
    plain.push("hysteresis.model=\"none\"");
    // At the hysteretic runs' step (the default caps it at 2 ms with hysteresis, 4 ms without).
    plain.push("simulation.time_step_s=0.002");
    let mech = run(&hysteresis_preset(&plain), 13.0);
    let (c, h, m) = (
        column(&comp, "flap_deg"),
        column(&hyst, "flap_deg"),
        column(&mech, "flap_deg"),
    );
    let (rms_comp, rms_hyst) = (rms(&c, &m), rms(&h, &m));
    assert!(rms_comp <= 0.3, "compensated RMS {rms_comp}°");
    assert!(
        rms_comp < 0.5 * rms_hyst,
        "compensated {rms_comp}° vs uncompensated {rms_hyst}°"
    );
    // The command differs from the signal (it is pre-shaped), the free stroke follows the signal.
    let (u, cmd) = (
        column(&comp, "voltage_v"),
        column(&comp, "voltage_command_v"),
    );
    assert!(
        u.iter().zip(&cmd).any(|(a, b)| (a - b).abs() > 10.0),
        "command not pre-shaped"
    );
    assert!(cmd.iter().all(|v| (-500.0..=1500.0).contains(v)));
    let per_volt: f64 = Derived::new(&comp.preset().clone())
        .elements
        .iter()
        .map(|e| e.stroke_per_volt_m_per_v)
        .sum();
    let x3 = column(&comp, "x3_free_m");
    let worst = x3
        .iter()
        .zip(&u)
        .map(|(x, u)| (x - per_volt * u).abs())
        .fold(0.0, f64::max);
    assert!(
        worst <= 1e-9 * per_volt * 750.0,
        "free stroke off the signal by {worst} m"
    );
}

#[test]
fn the_energy_balance_holds_with_a_hysteretic_stroke() {
    let p = hysteresis_preset(&["excitation.frequency_hz=1", "excitation.cycles=5"]);
    let sim = run(&p, 10.0);
    let e = sim.energies();
    let residual = e.residual_j(sim.initial_mechanical_energy_j());
    assert!(e.exciter_work_j > 1e-3);
    assert!(
        residual.abs() <= 1e-3 * e.exciter_work_j.abs(),
        "residual {residual} J of {} J",
        e.exciter_work_j
    );
}

#[test]
fn bad_hysteresis_values_name_the_field_and_the_range() {
    for (arg, field) in [
        (
            "hysteresis.loop_width_fraction=0.5",
            "hysteresis.loop_width_fraction",
        ),
        ("hysteresis.operators=0", "hysteresis.operators"),
        (
            "hysteresis.creep_per_decade=-0.1",
            "hysteresis.creep_per_decade",
        ),
        (
            "hysteresis.low_field_gain_ratio=nan",
            "hysteresis.low_field_gain_ratio",
        ),
    ] {
        let err = model::load(None, &[arg.to_string()])
            .expect_err(arg)
            .to_string();
        assert!(
            err.contains(field) && (err.contains("within") || err.contains("finite")),
            "{arg}: {err}"
        );
    }
    let err = model::load(None, &["hysteresis.model=\"bouc-wen\"".to_string()])
        .expect_err("unknown model")
        .to_string();
    assert!(err.contains("hysteresis.model"), "{err}");
}
