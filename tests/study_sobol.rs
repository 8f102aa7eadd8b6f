//! Sobol indices of a study as a user asks for them: `--sample saltelli:N` refuses an N that
//! is not a power of two (naming the nearest), a complete Saltelli study writes its indices
//! and bars, `study indices` reads them back from the table (CSV, JSON, Parquet), sharded
//! parts merged give the same indices, and a table that is not a whole Saltelli sample — a
//! point missing, another design — is refused by name.

use std::path::Path;

mod common;
use common::{acmlab_command as acmlab, succeeded as ok};

/// Two keys, N = 8: 8·(2 + 2) = 32 short runs.
const STUDY: [&str; 12] = [
    "study",
    "--vary",
    "flap.counterweight_mass_kg=0.044:0.052",
    "--vary",
    "excitation.voltage_amplitude_v=500:900",
    "--sample",
    "saltelli:8",
    "--cycles",
    "2",
    "--duration=3",
    "--dt",
    "0.004",
];

fn long_table(path: &Path) -> Vec<(String, String, String, f64, f64)> {
    let mut r = csv::Reader::from_path(path).expect("indices csv");
    let header: Vec<String> = r
        .headers()
        .expect("header")
        .iter()
        .map(String::from)
        .collect();
    assert_eq!(
        header,
        [
            "output",
            "index",
            "key",
            "with",
            "value",
            "half_width",
            "conf_level",
            "resamples",
            "n"
        ]
    );
    r.records()
        .map(|rec| {
            let rec = rec.expect("row");
            (
                rec[0].to_string(),
                rec[1].to_string(),
                rec[2].to_string(),
                rec[4].parse().expect("value"),
                rec[5].parse().expect("half width"),
            )
        })
        .collect()
}

#[test]
fn saltelli_n_must_be_a_power_of_two_and_second_order_belongs_to_it() {
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("s.csv");
    let o = acmlab()
        .args([
            "study",
            "--vary",
            "flap.counterweight_mass_kg=0.044:0.052",
            "--sample",
        ])
        .arg("saltelli:1000")
        .arg("--out")
        .arg(&out)
        .output()
        .expect("run");
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("512 or 1024") && err.lines().count() == 1,
        "{err}"
    );
    let o = acmlab()
        .args(["study", "--vary", "flap.counterweight_mass_kg=0.044:0.052"])
        .args(["--sample", "lhs:8", "--second-order", "--out"])
        .arg(&out)
        .output()
        .expect("run");
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("Saltelli"));
    assert!(!out.exists(), "nothing written for a refused spec");
}

#[test]
fn a_saltelli_study_has_its_indices_and_the_merged_shards_the_same() {
    let dir = tempfile::tempdir().expect("tmp");
    let whole = dir.path().join("whole.csv");
    let chart = dir.path().join("bars.png");
    let o = acmlab()
        .args(STUDY)
        .arg("--out")
        .arg(&whole)
        .arg("--plot")
        .arg(&chart)
        .output()
        .expect("study");
    let stdout = ok(o);
    assert!(stdout.contains("Sobol indices"), "{stdout}");
    let rows = csv::Reader::from_path(&whole)
        .expect("table")
        .records()
        .count();
    assert_eq!(rows, 8 * 4, "N·(D + 2) runs");
    let written = long_table(&dir.path().join("whole.sobol.csv"));
    // Three outputs × (S1 + ST) × 2 keys.
    assert_eq!(written.len(), 12);
    // The flap mode hangs on the counterweight, hardly on the voltage.
    let st = |key: &str| {
        written
            .iter()
            .find(|r| r.0 == "flap_mode_operating_hz" && r.1 == "ST" && r.2 == key)
            .map(|r| r.3)
            .expect("ST")
    };
    assert!(
        st("flap.counterweight_mass_kg") > 0.5
            && st("flap.counterweight_mass_kg") > 3.0 * st("excitation.voltage_amplitude_v"),
        "{written:?}"
    );
    let img = image::open(&chart).expect("bars").to_rgba8();
    assert!(img.width() >= 900 && img.height() >= 3 * 300);

    // `study indices` on the table: the same numbers, as JSON and as Parquet too.
    let json = dir.path().join("i.json");
    let o = acmlab()
        .args(["study", "indices"])
        .arg(&whole)
        .args(["--output", "flap_mode_operating_hz,amplitude_deg", "--out"])
        .arg(&json)
        .output()
        .expect("indices");
    let stdout = ok(o);
    assert!(
        stdout.contains("95 % half-widths from 100 bootstrap resamples"),
        "{stdout}"
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).expect("json")).expect("parses");
    let from_json = v["outputs"]["flap_mode_operating_hz"]["ST"][0]
        .as_f64()
        .expect("ST");
    assert!((from_json - st("flap.counterweight_mass_kg")).abs() < 1e-12);
    let parquet = dir.path().join("i.parquet");
    ok(acmlab()
        .args(["study", "indices"])
        .arg(&whole)
        .arg("--out")
        .arg(&parquet)
        .output()
        .expect("parquet"));
    assert_eq!(&std::fs::read(&parquet).expect("parquet")[..4], b"PAR1");

    // Three shards merged: the same indices.
    let mut parts = Vec::new();
    for k in 1..=3 {
        let part = dir.path().join(format!("part{k}.csv"));
        ok(acmlab()
            .args(STUDY)
            .args(["--shard", &format!("{k}/3"), "--out"])
            .arg(&part)
            .output()
            .expect("shard"));
        parts.push(part);
    }
    let merged = dir.path().join("merged.csv");
    let o = acmlab()
        .args(["study", "merge"])
        .args(&parts)
        .arg("--out")
        .arg(&merged)
        .output()
        .expect("merge");
    assert!(ok(o).contains("Sobol indices"));
    let again = long_table(&dir.path().join("merged.sobol.csv"));
    assert_eq!(
        again, written,
        "merged shards give the whole study's indices"
    );

    // Not a whole Saltelli sample: refused, naming what is wrong.
    let text = std::fs::read_to_string(&whole).expect("table");
    let cut: Vec<&str> = text
        .lines()
        .enumerate()
        .filter(|(i, _)| *i != 6)
        .map(|(_, l)| l)
        .collect();
    let holed = dir.path().join("holed.csv");
    std::fs::write(&holed, cut.join("\n") + "\n").expect("write");
    let o = acmlab()
        .args(["study", "indices"])
        .arg(&holed)
        .output()
        .expect("indices");
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("point 5 is missing"), "{err}");
}

#[test]
fn indices_of_a_table_sampled_otherwise_are_refused() {
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("sobol.csv");
    ok(acmlab()
        .args(["study", "--vary", "flap.counterweight_mass_kg=0.044:0.052"])
        .args([
            "--sample",
            "sobol:6",
            "--cycles",
            "1",
            "--duration=1",
            "--dt",
            "0.004",
            "--out",
        ])
        .arg(&out)
        .output()
        .expect("study"));
    let o = acmlab()
        .args(["study", "indices"])
        .arg(&out)
        .output()
        .expect("indices");
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("sampled by sobol:6") && err.contains("saltelli:N"),
        "{err}"
    );
    // Without its manifest the rows' layout is what tells.
    std::fs::remove_file(dir.path().join("sobol.csv.manifest.json")).expect("rm");
    let o = acmlab()
        .args(["study", "indices"])
        .arg(&out)
        .output()
        .expect("indices");
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("not a Saltelli sample"));
}
