//! `acmlab fit --damping-model auto` (issue 41): held-out recordings made by acmlab with one
//! damping law and 0.15° of noise are ranked with that law first by BIC, its parameters
//! recovered within two reported standard deviations; bad input is one line and exit 2.

use std::path::{Path, PathBuf};

mod common;
use common::{acmlab_command as acmlab, gaussians, succeeded as ok};

const NOISE_DEG: f64 = 0.15;
const EXCITATION: [&str; 3] = ["--frequency=0.5", "--cycles=2", "--voltage=750"];

/// A recording of the default demonstrator with `sets` (its damping law), 7 s at 50 Hz with
/// noise, as a tracker gives it.
fn record(dir: &Path, name: &str, sets: &[&str], seed: u64) -> PathBuf {
    let truth = dir.join(format!("truth-{name}.csv"));
    let mut cmd = acmlab();
    cmd.arg("simulate")
        .args(EXCITATION)
        .args(["--duration=7", "--output-interval=0.02", "--csv"])
        .arg(&truth);
    for s in sets {
        cmd.arg("--set").arg(s);
    }
    ok(cmd.output().expect("simulate"));
    let mut r = csv::Reader::from_path(&truth).expect("truth");
    let h = r.headers().expect("header").clone();
    let (it, iy) = (
        h.iter().position(|c| c == "t_s").expect("t"),
        h.iter().position(|c| c == "flap_deg").expect("flap"),
    );
    let rows: Vec<(f64, f64)> = r
        .records()
        .map(|rec| {
            let rec = rec.expect("row");
            (rec[it].parse().expect("t"), rec[iy].parse().expect("y"))
        })
        .collect();
    let noise = gaussians(rows.len(), seed);
    let mut text = String::from("time_s,angle_deg\n");
    for ((t, y), e) in rows.iter().zip(noise) {
        text.push_str(&format!("{t:.3},{:.5}\n", y + NOISE_DEG * e));
    }
    let path = dir.join(format!("{name}.csv"));
    std::fs::write(&path, text).expect("recording");
    path
}

/// A fitted key: (key, value, standard deviation).
type Fitted = (String, f64, f64);

/// The ranking `fit --damping-model auto` writes into its JSON, best first: (model, its keys).
fn ranking(dir: &Path, recording: &Path) -> Vec<(String, Vec<Fitted>)> {
    let json = dir.join(format!(
        "{}.json",
        recording.file_stem().expect("stem").to_string_lossy()
    ));
    let out = acmlab()
        .arg("fit")
        .arg("--measured")
        .arg(recording)
        .args(EXCITATION)
        .args(["--damping-model", "auto", "--json"])
        .arg(&json)
        .output()
        .expect("fit");
    eprintln!("{}", ok(out));
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).expect("json")).expect("parses");
    doc["damping_models"]["ranking"]
        .as_array()
        .expect("ranking")
        .iter()
        .map(|f| {
            let params = f["report"]["parameters"]
                .as_object()
                .expect("parameters")
                .iter()
                .map(|(k, p)| {
                    (
                        k.clone(),
                        p["value"].as_f64().expect("value"),
                        p["std"].as_f64().unwrap_or(f64::INFINITY),
                    )
                })
                .collect();
            (f["model"].as_str().expect("model").to_string(), params)
        })
        .collect()
}

fn within_two_deviations(params: &[Fitted], key: &str, truth: f64) {
    let (_, v, s) = params
        .iter()
        .find(|(k, _, _)| k == key)
        .unwrap_or_else(|| panic!("{key} fitted"));
    assert!(
        (v - truth).abs() <= 2.0 * s && s.is_finite(),
        "{key}: {v} ± {s}, truth {truth}"
    );
}

#[test]
fn each_law_s_own_recording_ranks_it_first_with_its_parameters_recovered() {
    let dir = tempfile::tempdir().expect("temp dir");
    let rayleigh = record(
        dir.path(),
        "rayleigh",
        &[
            "damping.model=rayleigh",
            "damping.rayleigh_mass_per_s=2",
            "damping.rayleigh_stiffness_s=0.03",
        ],
        1,
    );
    let r = ranking(dir.path(), &rayleigh);
    assert_eq!(r[0].0, "rayleigh", "{r:?}");
    within_two_deviations(&r[0].1, "damping.rayleigh_mass_per_s", 2.0);
    within_two_deviations(&r[0].1, "damping.rayleigh_stiffness_s", 0.03);

    let loss = record(
        dir.path(),
        "loss",
        &["damping.model=loss-factor", "damping.loss_factor=0.08"],
        2,
    );
    let r = ranking(dir.path(), &loss);
    assert_eq!(r[0].0, "loss-factor", "{r:?}");
    within_two_deviations(&r[0].1, "damping.loss_factor", 0.08);

    let viscous = record(dir.path(), "viscous", &[], 3);
    let r = ranking(dir.path(), &viscous);
    assert_eq!(r[0].0, "viscous", "{r:?}");
    within_two_deviations(&r[0].1, "actuator.passive_damping_grade", 26804.5);
}

#[test]
fn an_unknown_damping_model_is_one_line_and_exit_2() {
    let dir = tempfile::tempdir().expect("temp dir");
    let rec = dir.path().join("r.csv");
    let rows: String = (0..20)
        .map(|i| format!("{},{}\n", 0.1 * i as f64, 0.01 * i as f64))
        .collect();
    std::fs::write(&rec, format!("time_s,angle_deg\n{rows}")).expect("write");
    let out = acmlab()
        .arg("fit")
        .arg("--measured")
        .arg(&rec)
        .args(["--damping-model", "hysteretic"])
        .output()
        .expect("fit");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(stderr.contains("--damping-model hysteretic") && stderr.contains("loss-factor"));
}
