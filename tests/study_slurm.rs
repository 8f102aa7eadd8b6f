//! `examples/study_slurm.sbatch`, the file users read, submitted to a real one-node Slurm that
//! this test configures and starts itself (munged, slurmctld, slurmd from Debian's packages,
//! `.ci/debian-packages-tests`): a small grid as a 3-task array, one task requeued once its partial
//! file holds a row, the parts merged — the merged rows equal one whole `acmlab study` of the
//! same spec (every column but the wall time), the requeued task's log says it resumed and
//! every log is clean. The daemons it started are stopped by pid, also when the test fails.
//! Where Slurm cannot start (not root, no packages) the test says so in one line and passes.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

mod common;
use common::rows_without_wall_time;

fn found(program: &str) -> bool {
    Command::new("sh")
        .args(["-c", &format!("command -v {program}")])
        .output()
        .is_ok_and(|o| o.status.success())
}

fn text(cmd: &mut Command) -> String {
    let out = cmd.output().expect("command runs");
    String::from_utf8_lossy(&out.stdout).trim().to_string()
}

/// The daemons this test started and its job; the job cancelled and the daemons stopped (by
/// pid) when dropped.
struct Daemons {
    pid_files: Vec<PathBuf>,
    job: Option<(String, PathBuf)>,
}

impl Drop for Daemons {
    fn drop(&mut self) {
        if let Some((job, conf)) = &self.job {
            let _ = Command::new("scancel")
                .arg(job)
                .env("SLURM_CONF", conf)
                .status();
        }
        for file in self.pid_files.iter().rev() {
            let Some(pid) = std::fs::read_to_string(file)
                .ok()
                .and_then(|t| t.trim().parse::<i32>().ok())
            else {
                continue;
            };
            // SAFETY: kill(2) with a pid read from the daemon's own pid file.
            unsafe {
                libc::kill(pid, libc::SIGTERM);
            }
            let deadline = Instant::now() + Duration::from_secs(10);
            // SAFETY: signal 0 only asks whether the process is still there.
            while unsafe { libc::kill(pid, 0) } == 0 && Instant::now() < deadline {
                std::thread::sleep(Duration::from_millis(50));
            }
        }
    }
}

fn wait_for(what: &str, limit_s: u64, mut done: impl FnMut() -> bool) {
    let deadline = Instant::now() + Duration::from_secs(limit_s);
    while !done() {
        assert!(
            Instant::now() < deadline,
            "timed out after {limit_s} s: {what}"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn slurm_conf(dir: &Path, host: &str, cpus: usize) -> String {
    let d = dir.display();
    format!(
        "ClusterName=acmtest\nSlurmctldHost={host}\nSlurmUser=root\nSlurmdUser=root\n\
         AuthType=auth/munge\nStateSaveLocation={d}/state\nSlurmdSpoolDir={d}/spool\n\
         SlurmctldPidFile={d}/slurmctld.pid\nSlurmdPidFile={d}/slurmd.pid\n\
         SlurmctldLogFile={d}/slurmctld.log\nSlurmdLogFile={d}/slurmd.log\n\
         ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\nReturnToService=2\n\
         SchedulerType=sched/backfill\nSelectType=select/cons_tres\nSelectTypeParameters=CR_CPU\n\
         JobCompType=jobcomp/none\nAccountingStorageType=accounting_storage/none\n\
         MpiDefault=none\nSchedulerParameters=sched_interval=1\n\
         NodeName={host} CPUs={cpus} RealMemory=1000 State=UNKNOWN\n\
         PartitionName=debug Nodes={host} Default=YES MaxTime=INFINITE State=UP\n"
    )
}

#[test]
fn the_slurm_example_runs_requeues_and_merges() {
    // SAFETY: geteuid has no preconditions.
    let root = unsafe { libc::geteuid() } == 0;
    let missing: Vec<&str> = ["slurmctld", "slurmd", "sbatch", "munged", "mungekey"]
        .into_iter()
        .filter(|p| !found(p))
        .collect();
    if !root || !missing.is_empty() {
        eprintln!(
            "skipped: a one-node Slurm needs root and {} (apt-get install slurmctld slurmd slurm-client munge)",
            if missing.is_empty() {
                "nothing else".to_string()
            } else {
                missing.join(", ")
            }
        );
        return;
    }
    let dir = tempfile::tempdir().expect("tmp");
    let d = dir.path();
    for sub in ["state", "spool", "work"] {
        std::fs::create_dir_all(d.join(sub)).expect("folder");
    }
    let host = text(Command::new("hostname").arg("-s"));
    let cpus = std::thread::available_parallelism().map_or(1, |n| n.get());
    let conf = d.join("slurm.conf");
    std::fs::write(&conf, slurm_conf(d, &host, cpus)).expect("slurm.conf");
    let mut daemons = Daemons {
        pid_files: Vec::new(),
        job: None,
    };

    // munge: the key, the socket's folder, the daemon (unless one answers already).
    if Command::new("munge")
        .arg("-n")
        .output()
        .map_or(true, |o| !o.status.success())
    {
        if !Path::new("/etc/munge/munge.key").exists() {
            let s = Command::new("mungekey").arg("--create").status();
            assert!(s.is_ok_and(|s| s.success()), "mungekey --create");
        }
        std::fs::create_dir_all("/run/munge").expect("/run/munge");
        let _ = Command::new("chown")
            .args(["munge:munge", "/run/munge", "/etc/munge/munge.key"])
            .status();
        let pid = d.join("munged.pid");
        let s = Command::new("munged")
            .arg("--force")
            .arg(format!("--pid-file={}", pid.display()))
            .status();
        assert!(s.is_ok_and(|s| s.success()), "munged starts");
        daemons.pid_files.push(pid);
    }
    for daemon in ["slurmctld", "slurmd"] {
        let s = Command::new(daemon).arg("-f").arg(&conf).status();
        assert!(s.is_ok_and(|s| s.success()), "{daemon} starts");
        daemons.pid_files.push(d.join(format!("{daemon}.pid")));
    }
    let slurm = |program: &str| {
        let mut c = Command::new(program);
        c.env("SLURM_CONF", &conf);
        c
    };
    wait_for("sinfo shows the node idle", 60, || {
        text(slurm("sinfo").args(["-h", "-o", "%T"])) == "idle"
    });

    let started = Instant::now();
    let exe = assert_cmd::cargo::cargo_bin("acmlab");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/study_slurm.sbatch");
    let work = d.join("work");
    let vary = "excitation.frequency_hz=0.5,0.7,1,1.4,2,2.8 flap.counterweight_mass_kg=0.04,0.048";
    let base = "--voltage 750 --cycles 2 --duration 4 --dt 0.002";
    let out = slurm("sbatch")
        .args(["--parsable", "--array=1-3", "--cpus-per-task=1", "--chdir"])
        .arg(&work)
        .arg(&script)
        .env("ACMLAB", &exe)
        .env("VARY", vary)
        .env("BASE", base)
        .output()
        .expect("sbatch runs");
    assert!(
        out.status.success(),
        "sbatch: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let job = String::from_utf8_lossy(&out.stdout)
        .trim()
        .split(';')
        .next()
        .unwrap_or_default()
        .to_string();
    assert!(!job.is_empty(), "sbatch printed no job id");
    daemons.job = Some((job.clone(), conf.clone()));

    // Requeue the first task that has written a row and is still running.
    let mut requeued = None;
    wait_for("a task with a partial row to requeue", 240, || {
        for k in 1..=3 {
            let partial = work.join(format!("study-part-{k}.csv.partial"));
            let rows = std::fs::read_to_string(&partial).map_or(0, |t| t.lines().count());
            if rows >= 2 {
                let task = format!("{job}_{k}");
                let ok = slurm("scontrol")
                    .args(["requeue", &task])
                    .status()
                    .is_ok_and(|s| s.success());
                if ok {
                    requeued = Some(k);
                    return true;
                }
            }
        }
        false
    });
    let requeued = requeued.expect("a task was requeued");
    eprintln!(
        "requeued task {requeued} at {:.1} s",
        started.elapsed().as_secs_f64()
    );
    // A requeued job waits out a begin-time delay (about two minutes) before it may start
    // again: let it go sooner, as an operator would. Not at once: slurmd refuses a launch whose
    // credential is no newer (in whole seconds) than the revocation of the killed run, and Slurm
    // then holds the task ("launch failed requeued held") — hence the pause, and the release
    // below should a launch fail anyway.
    let task = format!("{job}_{requeued}");
    wait_for("the requeued task to be pending", 60, || {
        text(slurm("squeue").args(["-h", "-j", &task, "-o", "%T"])) == "PENDING"
    });
    std::thread::sleep(Duration::from_secs(3));
    let _ = slurm("scontrol")
        .args(["update", &format!("JobId={task}"), "StartTime=now"])
        .status();
    // Finished: every task's table renamed from its partial file (a requeued task shows in
    // no queue for a moment between its cancellation and its pending state again).
    let deadline = Instant::now() + Duration::from_secs(600);
    let mut last_look = Instant::now();
    loop {
        let finished = (1..=3).all(|k| work.join(format!("study-part-{k}.csv")).is_file())
            && text(slurm("squeue").args(["-h", "-j", &job])).is_empty();
        if finished {
            break;
        }
        if last_look.elapsed() > Duration::from_secs(3) {
            last_look = Instant::now();
            let state = text(slurm("squeue").args(["-h", "-j", &task, "-o", "%T %r"]));
            if state.starts_with("PENDING") && state.to_lowercase().contains("held") {
                eprintln!("the requeued task is held ({state}): released");
                let _ = slurm("scontrol").args(["release", &task]).status();
            }
            let node = text(slurm("sinfo").args(["-h", "-o", "%T"]));
            if node.contains("drain") || node.contains("down") {
                eprintln!("the node is {node}: resumed");
                let _ = slurm("scontrol")
                    .args(["update", &format!("NodeName={host}"), "State=RESUME"])
                    .status();
            }
        }
        if Instant::now() > deadline {
            let show = |args: &[&str]| text(slurm(args[0]).args(&args[1..]));
            let tail = |name: &str| {
                let t = std::fs::read_to_string(d.join(name)).unwrap_or_default();
                let lines: Vec<&str> = t.lines().collect();
                lines[lines.len().saturating_sub(40)..].join("\n")
            };
            panic!(
                "timed out after 600 s: every task of the array has finished\n\
                 squeue:\n{}\nsinfo -R:\n{}\nscontrol show job:\n{}\n\
                 slurmctld.log:\n{}\nslurmd.log:\n{}\nthe requeued task's log:\n{}",
                show(&["squeue", "-a", "-o", "%i %T %r"]),
                show(&["sinfo", "-R"]),
                show(&["scontrol", "show", "job", &job]),
                tail("slurmctld.log"),
                tail("slurmd.log"),
                std::fs::read_to_string(work.join(format!("study-{task}.log"))).unwrap_or_default(),
            );
        }
        std::thread::sleep(Duration::from_millis(20));
    }

    eprintln!("all tasks done at {:.1} s", started.elapsed().as_secs_f64());
    for k in 1..=3 {
        let log = std::fs::read_to_string(work.join(format!("study-{job}_{k}.log")))
            .unwrap_or_else(|e| panic!("task {k}'s log: {e}"));
        assert!(
            !log.to_lowercase().contains("error") && !log.contains("panicked"),
            "task {k}'s log is not clean:\n{log}"
        );
        assert!(
            work.join(format!("study-part-{k}.csv")).is_file(),
            "task {k} wrote no table:\n{log}"
        );
        if k == requeued {
            assert!(
                log.contains("already in the partial file"),
                "the requeued task {k} did not resume:\n{log}"
            );
        }
    }
    let merged = work.join("study.csv");
    let parts: Vec<PathBuf> = (1..=3)
        .map(|k| work.join(format!("study-part-{k}.csv")))
        .collect();
    let status = Command::new(&exe)
        .args(["study", "merge"])
        .args(&parts)
        .arg("--out")
        .arg(&merged)
        .output()
        .expect("merge runs");
    assert!(status.status.success(), "{status:?}");
    let whole = work.join("whole.csv");
    let mut args: Vec<String> = vary
        .split(' ')
        .flat_map(|v| ["--vary".to_string(), v.to_string()])
        .collect();
    args.extend(base.split(' ').map(String::from));
    let status = Command::new(&exe)
        .arg("study")
        .args(&args)
        .arg("--out")
        .arg(&whole)
        .output()
        .expect("study runs");
    assert!(status.status.success(), "{status:?}");
    let (merged, one) = (
        rows_without_wall_time(&merged),
        rows_without_wall_time(&whole),
    );
    assert_eq!(merged.len(), 13, "header + 12 points");
    assert_eq!(merged, one, "the merged shards are the whole study");
    drop(daemons);
}
