//! `examples/study_parallel.sh`, the file users read, run for real with GNU parallel on a small
//! grid: its merged table equals one whole `acmlab study` of the same spec (every column but
//! the wall time). Where `parallel` is not installed the test says so and passes; CI installs it
//! (`.ci/debian-packages-tests`).

use std::path::Path;

mod common;
use common::rows_without_wall_time;

#[test]
fn the_gnu_parallel_example_merges_to_the_whole_study() {
    if std::process::Command::new("parallel")
        .arg("--version")
        .output()
        .map_or(true, |o| !o.status.success())
    {
        eprintln!("skipped: GNU parallel is not installed (apt-get install parallel)");
        return;
    }
    let exe = assert_cmd::cargo::cargo_bin("acmlab");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/study_parallel.sh");
    let dir = tempfile::tempdir().expect("tmp");
    let vary = "excitation.frequency_hz=0.5,1,2 flap.counterweight_mass_kg=0.04,0.048";
    let base = "--voltage 750 --cycles 2 --duration 1.5 --dt 0.004";
    let out = std::process::Command::new("bash")
        .arg(&script)
        .current_dir(dir.path())
        .env("N", "2")
        .env("ACMLAB", &exe)
        .env("VARY", vary)
        .env("BASE", base)
        .output()
        .expect("bash runs");
    assert!(
        out.status.success(),
        "{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    for part in ["part-1.csv", "part-2.csv", "study.csv", "study.png"] {
        assert!(dir.path().join(part).is_file(), "no {part}");
    }
    let whole = dir.path().join("whole.csv");
    let mut args: Vec<String> = vary
        .split(' ')
        .flat_map(|v| ["--vary".to_string(), v.to_string()])
        .collect();
    args.extend(base.split(' ').map(String::from));
    let status = std::process::Command::new(&exe)
        .arg("study")
        .args(&args)
        .arg("--out")
        .arg(&whole)
        .output()
        .expect("study runs");
    assert!(status.status.success(), "{status:?}");
    let (merged, one) = (
        rows_without_wall_time(&dir.path().join("study.csv")),
        rows_without_wall_time(&whole),
    );
    assert_eq!(merged.len(), 7, "header + 6 points");
    assert_eq!(merged, one, "the merged shards are the whole study");
}
