//! `acmlab study` as a user runs it: shards merged equal the whole study bit for bit, merge
//! refuses a missing or doubled point, `--resume` completes a killed run without repeats, a
//! grid point is exactly `simulate`'s run, Morris screening finds the keys that matter and
//! the one that cannot, an invalid point is a row with its reason.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

mod common;
use common::{acmlab_command as acmlab, succeeded as ok};

/// A short study: 3 frequencies × 2 counterweights, 2 cycles, 4 s each.
const GRID: [&str; 10] = [
    "study",
    "--vary",
    "excitation.frequency_hz=0.5:2:log:3",
    "--vary",
    "flap.counterweight_mass_kg=0.045,0.05",
    "--voltage",
    "750",
    "--cycles",
    "2",
    "--duration=4",
];

/// Rows by point index, each without its wall-time column (the one that differs run to run).
fn rows(path: &Path) -> (Vec<String>, BTreeMap<usize, Vec<String>>) {
    let mut r = csv::Reader::from_path(path).expect("csv");
    let header: Vec<String> = r
        .headers()
        .expect("header")
        .iter()
        .map(String::from)
        .collect();
    let wall = header
        .iter()
        .position(|h| h == "wall_time_s")
        .expect("wall_time_s column");
    let mut out = BTreeMap::new();
    for rec in r.records() {
        let mut cells: Vec<String> = rec.expect("row").iter().map(String::from).collect();
        cells.remove(wall);
        let i: usize = cells[0].parse().expect("point index");
        assert!(
            out.insert(i, cells).is_none(),
            "point {i} twice in {}",
            path.display()
        );
    }
    (header, out)
}

fn column(header: &[String], row: &[String], name: &str) -> f64 {
    // `row` lacks the wall-time column, which comes after every numeric one.
    let i = header.iter().position(|h| h == name).expect(name);
    row[i].parse().expect("number")
}

#[test]
fn three_shards_merged_are_the_whole_study_bit_for_bit_and_merge_refuses_gaps_and_doubles() {
    let dir = tempfile::tempdir().expect("tmp");
    let whole = dir.path().join("whole.csv");
    ok(acmlab()
        .args(GRID)
        .arg("--out")
        .arg(&whole)
        .arg("--jobs=2")
        .output()
        .expect("runs"));
    let parts: Vec<PathBuf> = (1..=3)
        .map(|k| dir.path().join(format!("part{k}.csv")))
        .collect();
    for (k, part) in parts.iter().enumerate() {
        ok(acmlab()
            .args(GRID)
            .arg(format!("--shard={}/3", k + 1))
            .arg("--jobs=1")
            .arg("--out")
            .arg(part)
            .output()
            .expect("runs"));
    }
    let merged = dir.path().join("merged.csv");
    ok(acmlab()
        .args(["study", "merge"])
        .args(&parts)
        .arg("--out")
        .arg(&merged)
        .output()
        .expect("merge"));
    // The same merge as Parquet reads back with the same values, typed.
    let parquet = dir.path().join("merged.parquet");
    ok(acmlab()
        .args(["study", "merge"])
        .args(&parts)
        .arg("--out")
        .arg(&parquet)
        .output()
        .expect("merge"));
    let (ph, prows) = acmlab::study::parquet_table::read(&parquet).expect("parquet reads");
    let mut csv_reader = csv::Reader::from_path(&merged).expect("csv");
    let csv_header: Vec<String> = csv_reader
        .headers()
        .expect("h")
        .iter()
        .map(String::from)
        .collect();
    assert_eq!(ph, csv_header);
    for (rec, (i, prow)) in csv_reader.records().zip(&prows) {
        let cells: Vec<String> = rec.expect("row").iter().map(String::from).collect();
        assert_eq!(
            &cells, prow,
            "point {i} differs between the CSV and the Parquet file"
        );
    }
    assert_eq!(prows.len(), 6);
    let (h, a) = rows(&whole);
    let (_, b) = rows(&merged);
    assert_eq!(a.len(), 6);
    assert_eq!(a, b, "merged shards differ from the whole study");
    assert!(
        a.values()
            .all(|r| r.last().map(String::as_str) == Some("ok"))
    );
    // Different frequencies and counterweights give different rows.
    assert_ne!(
        column(&h, &a[&0], "mean_opening_deg"),
        column(&h, &a[&5], "mean_opening_deg")
    );

    let gap = acmlab()
        .args(["study", "merge"])
        .args([&parts[0], &parts[2]])
        .arg("--out")
        .arg(dir.path().join("gap.csv"))
        .output()
        .expect("merge");
    assert_eq!(gap.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&gap.stderr).contains("2 of 6 points are missing"));
    let double = acmlab()
        .args(["study", "merge"])
        .args([&parts[0], &parts[1], &parts[1], &parts[2]])
        .arg("--out")
        .arg(dir.path().join("double.csv"))
        .output()
        .expect("merge");
    assert_eq!(double.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&double.stderr).contains("is in both"));
    assert!(!dir.path().join("gap.csv").exists() && !dir.path().join("double.csv").exists());
    // A part of another study does not mix in.
    let other = dir.path().join("other.csv");
    ok(acmlab()
        .args(GRID)
        .arg("--dt=0.002")
        .arg("--shard=2/3")
        .arg("--out")
        .arg(&other)
        .output()
        .expect("runs"));
    let mixed = acmlab()
        .args(["study", "merge"])
        .args([&parts[0], &other, &parts[2]])
        .arg("--out")
        .arg(dir.path().join("mixed.csv"))
        .output()
        .expect("merge");
    assert_eq!(mixed.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&mixed.stderr).contains("another study"));
}

#[test]
fn a_killed_study_resumes_where_it_stopped_without_repeats() {
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("r.csv");
    let partial = dir.path().join("r.csv.partial");
    let mut child = acmlab()
        .args(GRID)
        .arg("--jobs=1")
        .arg("--out")
        .arg(&out)
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("starts");
    // Kill it once two points are in the partial file.
    let deadline = Instant::now() + Duration::from_secs(120);
    loop {
        let lines = std::fs::read_to_string(&partial).map_or(0, |t| t.lines().count());
        if lines >= 3 {
            break;
        }
        assert!(Instant::now() < deadline, "no rows appeared");
        assert!(
            child.try_wait().expect("status").is_none(),
            "finished before it was killed"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().expect("kill");
    let _ = child.wait();
    assert!(!out.exists(), "an unfinished study has no table yet");
    let before = rows(&partial).1.len();
    assert!((2..6).contains(&before), "{before} rows before the resume");
    let text = ok(acmlab()
        .args(GRID)
        .arg("--resume")
        .arg("--out")
        .arg(&out)
        .output()
        .expect("resumes"));
    assert!(
        text.contains(&format!("{} points run", 6 - before)),
        "{text}"
    );
    let whole = dir.path().join("whole.csv");
    ok(acmlab()
        .args(GRID)
        .arg("--out")
        .arg(&whole)
        .output()
        .expect("runs"));
    assert_eq!(
        rows(&out).1,
        rows(&whole).1,
        "the resumed study differs from a whole run"
    );
    // A different study does not resume another's partial file.
    std::fs::write(&partial, "point\n").expect("write");
    let wrong = acmlab()
        .args(GRID)
        .arg("--dt=0.002")
        .arg("--resume")
        .arg("--out")
        .arg(&out)
        .output()
        .expect("runs");
    assert_eq!(wrong.status.code(), Some(2));
}

#[test]
fn a_grid_point_is_exactly_simulates_run_and_an_invalid_point_is_a_row_with_its_reason() {
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("g.csv");
    ok(acmlab()
        .args([
            "study",
            "--vary",
            "excitation.frequency_hz=0.7,2",
            "--vary",
            "flap.counterweight_mass_kg=-0.01,0.05",
            "--voltage=750",
            "--cycles=2",
            "--duration=4",
            "--out",
        ])
        .arg(&out)
        .output()
        .expect("runs"));
    let (h, r) = rows(&out);
    let status = |i: usize| r[&i].last().cloned().unwrap_or_default();
    assert!(
        status(0).starts_with("invalid:") && status(0).contains("counterweight_mass_kg"),
        "{}",
        status(0)
    );
    for (i, f) in [(1, "0.7"), (3, "2")] {
        assert_eq!(status(i), "ok");
        let json = dir.path().join(format!("s{i}.json"));
        ok(acmlab()
            .args([
                "simulate",
                "--frequency",
                f,
                "--set",
                "flap.counterweight_mass_kg=0.05",
            ])
            .args(["--voltage=750", "--cycles=2", "--duration=4", "--json"])
            .arg(&json)
            .output()
            .expect("simulate"));
        let v = common::read_json(&json);
        let s = &v["summary_deg"];
        for (col, want) in [
            ("mean_opening_deg", s["mean"].as_f64()),
            ("amplitude_deg", s["amplitude"].as_f64()),
            ("peak_deg", s["peak"].as_f64()),
            ("final_deg", s["final_value"].as_f64()),
            (
                "flap_mode_operating_hz",
                v["flap_analogue"]["natural_frequency_hz"].as_f64(),
            ),
        ] {
            let want = want.unwrap_or(f64::NAN);
            let got = column(&h, &r[&i], col);
            assert_eq!(
                got.to_bits(),
                want.to_bits(),
                "point {i} {col}: {got} ≠ simulate's {want}"
            );
        }
    }
}

#[test]
fn morris_screening_finds_the_counterweight_and_not_the_out_of_plane_width() {
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("m.csv");
    let text = ok(acmlab()
        .args([
            "study",
            "--method=morris:3",
            "--vary=flap.counterweight_mass_kg=0.044:0.054",
            "--vary=flap.width_m=0.05:0.1",
            "--vary=excitation.voltage_amplitude_v=500:1000",
            "--vary=actuator.passive_damping_grade=20000:35000",
            "--cycles=2",
            "--duration=4",
            "--plot",
        ])
        .arg(dir.path().join("m.png"))
        .arg("--out")
        .arg(&out)
        .output()
        .expect("runs"));
    assert!(text.contains("Morris screening"), "{text}");
    let mut r = csv::Reader::from_path(dir.path().join("m.morris.csv")).expect("morris table");
    let mut mu_star = BTreeMap::new();
    for rec in r.records() {
        let rec = rec.expect("row");
        if &rec[1] == "mean_opening_deg" {
            mu_star.insert(rec[0].to_string(), rec[2].parse::<f64>().expect("μ*"));
        }
    }
    let cw = mu_star["flap.counterweight_mass_kg"];
    assert!(mu_star["flap.width_m"].abs() < 1e-9 * cw, "{mu_star:?}");
    assert!(
        mu_star.values().all(|&m| m <= cw),
        "the counterweight matters most to the mean opening: {mu_star:?}"
    );
    assert!(
        image::open(dir.path().join("m.png")).is_ok(),
        "the μ*–σ chart decodes"
    );
}

#[test]
fn bad_study_input_is_one_line_and_exit_2() {
    for (args, says) in [
        (vec!["--vary", "flap.no_such_key=1:2:3"], "unknown key"),
        (
            vec!["--vary", "flap.counterweight_mass_kg=1:2:0"],
            "point count",
        ),
        (vec!["--vary", "excitation.cycles=1.5,2"], "whole number"),
        (
            vec!["--vary", "no.such_key=1,2"],
            "--vary no.such_key: unknown table 'no'",
        ),
        (
            vec!["--vary", "flap.counterweight_masss_kg=0.04,0.05"],
            "--vary flap.counterweight_masss_kg: unknown key",
        ),
        (
            vec!["--vary", "flap.counterweight_mass_kg=0.04,heavy"],
            "invalid type",
        ),
        (
            vec!["--vary", "flap.width_m=0.05:0.1:2", "--shard", "0/3"],
            "count from 1",
        ),
        (
            vec!["--vary", "flap.width_m=0.05:0.1:2", "--sample", "lhs:0"],
            "outside",
        ),
    ] {
        let dir = tempfile::tempdir().expect("tmp");
        let out = acmlab()
            .arg("study")
            .args(&args)
            .arg("--out")
            .arg(dir.path().join("x.csv"))
            .output()
            .expect("runs");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(!dir.path().join("x.csv").exists(), "{args:?} left a file");
    }
}

#[test]
fn a_study_of_only_invalid_points_writes_its_rows_and_exits_1_naming_the_vary_flag() {
    let dir = tempfile::tempdir().expect("tmp");
    let csv = dir.path().join("bad.csv");
    let out = acmlab()
        .args([
            "study",
            "--vary",
            "flap.counterweight_mass_kg=-1,-2",
            "--duration=0.1",
        ])
        .arg("--out")
        .arg(&csv)
        .output()
        .expect("runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("none of the 2 points has results (2 invalid, 0 failed)"),
        "{err}"
    );
    let text = std::fs::read_to_string(&csv).expect("the rows are written");
    assert_eq!(text.lines().count(), 3, "{text}");
    assert!(
        text.contains("invalid: flap.counterweight_mass_kg (--vary) = -1: must be ≥ 0 kg"),
        "{text}"
    );
    let manifest: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("bad.csv.manifest.json")).expect("manifest"),
    )
    .expect("json");
    assert_eq!(manifest["outcomes"]["invalid"], 2, "{manifest}");
    assert_eq!(manifest["outcomes"]["ok"], 0, "{manifest}");
    // One valid point among them: exit 0, the count in the manifest and the last line.
    let mixed = dir.path().join("mixed.csv");
    let out = ok(acmlab()
        .args([
            "study",
            "--vary",
            "flap.counterweight_mass_kg=0.048,-2",
            "--duration=0.1",
        ])
        .arg("--out")
        .arg(&mixed)
        .output()
        .expect("runs"));
    assert!(out.contains("1 ok, 1 invalid, 0 failed"), "{out}");
}
