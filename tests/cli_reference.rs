//! The generated references: `acmlab man` writes a page for the command and each subcommand,
//! with every flag the command line has; `acmlab completions SHELL` gives a script the shell
//! accepts (bash loads it and registers the completion).

use std::process::Command;

mod common;
use common::{acmlab_command as acmlab, succeeded as ok};

#[test]
fn man_writes_a_page_per_subcommand_with_its_flags() {
    let dir = tempfile::tempdir().expect("tmp");
    let out = ok(acmlab()
        .args(["man", "--out"])
        .arg(dir.path())
        .output()
        .expect("man"));
    assert!(out.contains("manual pages"), "{out}");
    for sub in ["simulate", "study", "fmu", "sweep", "fit", "completions"] {
        let page = std::fs::read_to_string(dir.path().join(format!("acmlab-{sub}.1")))
            .unwrap_or_else(|e| panic!("acmlab-{sub}.1: {e}"));
        assert!(page.contains(&format!(".TH acmlab-{sub} 1")), "{sub}");
    }
    let simulate = std::fs::read_to_string(dir.path().join("acmlab-simulate.1")).expect("page");
    for flag in ["tolerance", "shaper", "control", "step\\-from", "csv"] {
        assert!(
            simulate.contains(&format!("\\-\\-{flag}")),
            "--{flag} missing from the page"
        );
    }
    assert!(!dir.path().join("acmlab-help.1").exists());
    let top = ok(acmlab().arg("man").output().expect("man"));
    assert!(top.contains(".TH acmlab 1"));
}

#[test]
fn bash_loads_the_completions_and_an_unknown_shell_is_refused() {
    let script = ok(acmlab()
        .args(["completions", "bash"])
        .output()
        .expect("bash"));
    let dir = tempfile::tempdir().expect("tmp");
    let file = dir.path().join("acmlab.bash");
    std::fs::write(&file, &script).expect("write");
    let registered = Command::new("bash")
        .arg("-c")
        .arg(format!("source {} && complete -p acmlab", file.display()))
        .output()
        .expect("bash");
    let line = String::from_utf8_lossy(&registered.stdout);
    assert!(
        registered.status.success() && line.contains("_acmlab") && line.contains("acmlab"),
        "{line}"
    );
    for (shell, mark) in [("zsh", "#compdef acmlab"), ("fish", "complete -c acmlab")] {
        let s = ok(acmlab()
            .args(["completions", shell])
            .output()
            .expect("shell"));
        assert!(s.contains(mark), "{shell}");
    }
    let o = acmlab()
        .args(["completions", "tcsh"])
        .output()
        .expect("tcsh");
    assert_eq!(o.status.code(), Some(2));
}
