//! `examples/study_k8s.yaml`, the Kubernetes indexed Job users read, run without a cluster:
//! its container's arguments for every completion index, with `JOB_COMPLETION_INDEX` set and
//! `$(…)` expanded as the kubelet does, the shared volume a temporary folder; the merged parts
//! equal one whole `acmlab study` of the same spec (every column but the wall time).

use std::path::Path;
use std::process::Command;

use serde_yaml_ng::Value;

mod common;
use common::rows_without_wall_time;

fn strings(v: &Value) -> Vec<String> {
    v.as_sequence()
        .expect("a list")
        .iter()
        .map(|s| s.as_str().expect("a string").to_string())
        .collect()
}

#[test]
fn the_indexed_job_manifest_merges_to_the_whole_study() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/study_k8s.yaml");
    let job: Value = serde_yaml_ng::from_str(&std::fs::read_to_string(&path).expect("manifest"))
        .expect("the manifest is YAML");
    assert_eq!(job["kind"].as_str(), Some("Job"));
    let spec = &job["spec"];
    assert_eq!(spec["completionMode"].as_str(), Some("Indexed"));
    let completions = spec["completions"].as_u64().expect("completions") as usize;
    let container = &spec["template"]["spec"]["containers"][0];
    assert_eq!(strings(&container["command"]), ["acmlab"]);
    let args = strings(&container["args"]);
    let shards = args
        .iter()
        .position(|a| a == "--shards")
        .and_then(|i| args.get(i + 1))
        .and_then(|n| n.parse::<usize>().ok());
    assert_eq!(
        shards,
        Some(completions),
        "--shards must equal the Job's completions"
    );
    let mount = container["volumeMounts"][0]["mountPath"]
        .as_str()
        .expect("a volume mount");
    let env_names: Vec<&str> = container["env"]
        .as_sequence()
        .map(|e| e.iter().filter_map(|v| v["name"].as_str()).collect())
        .unwrap_or_default();
    assert!(
        env_names.contains(&"JOB_COMPLETION_INDEX"),
        "$(JOB_COMPLETION_INDEX) expands only for a variable the container defines"
    );

    let exe = assert_cmd::cargo::cargo_bin("acmlab");
    let dir = tempfile::tempdir().expect("tmp");
    let volume = dir.path().to_string_lossy().into_owned();
    // The completions at once, as the Job's parallelism runs them.
    let running: Vec<_> = (0..completions)
        .map(|index| {
            // The kubelet's expansion of $(VAR), and the volume at its mount path.
            let args: Vec<String> = args
                .iter()
                .map(|a| {
                    a.replace("$(JOB_COMPLETION_INDEX)", &index.to_string())
                        .replacen(mount, &volume, 1)
                })
                .collect();
            let child = Command::new(&exe)
                .args(&args)
                .env("JOB_COMPLETION_INDEX", index.to_string())
                .stdout(std::process::Stdio::piped())
                .stderr(std::process::Stdio::piped())
                .spawn()
                .expect("acmlab runs");
            (index, child)
        })
        .collect();
    for (index, child) in running {
        let out = child.wait_with_output().expect("acmlab ends");
        assert!(
            out.status.success(),
            "completion {index}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let parts: Vec<_> = (0..completions)
        .map(|k| dir.path().join(format!("study-part-{k}.csv")))
        .collect();
    let merged = dir.path().join("study.csv");
    let status = Command::new(&exe)
        .args(["study", "merge"])
        .args(&parts)
        .arg("--out")
        .arg(&merged)
        .output()
        .expect("merge runs");
    assert!(status.status.success(), "{status:?}");
    // The whole study: the same arguments without the shard, the resume and the pod's one
    // thread.
    let mut whole_args = Vec::new();
    let mut skip = 0;
    for a in &args {
        if skip > 0 {
            skip -= 1;
            continue;
        }
        match a.as_str() {
            "--shard-from-env" | "--shards" | "--out" | "--jobs" => skip = 1,
            "--resume" => {}
            _ => whole_args.push(a.clone()),
        }
    }
    let whole = dir.path().join("whole.csv");
    let status = Command::new(&exe)
        .args(&whole_args)
        .arg("--out")
        .arg(&whole)
        .output()
        .expect("study runs");
    assert!(status.status.success(), "{status:?}");
    let (merged, one) = (
        rows_without_wall_time(&merged),
        rows_without_wall_time(&whole),
    );
    assert_eq!(merged.len(), 19, "header + 18 points");
    assert_eq!(merged, one, "the merged completions are the whole study");
}
