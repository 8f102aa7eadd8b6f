//! `acmlab bench --peer`: acmlab against the MuJoCo peer of the same condensed mechanism, side by
//! side in one run on this machine: acmlab's whole `simulate … --csv` process (what a user waits
//! for), acmlab's stepping alone (as the process reports it), and the peer's stepping (its
//! `run_peer.py`, best of 3), with the RMS flap-angle difference between the two curves.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use anyhow::{Context, anyhow};

/// The experiment: 750 V pulsating, 10 cycles at 0.5 Hz, then decay, 28 s.
const ARGS: [&str; 8] = [
    "--frequency",
    "0.5",
    "--cycles",
    "10",
    "--voltage",
    "750",
    "--duration",
    "28",
];
const DURATION_S: f64 = 28.0;
/// Excitation frequency of the experiment, Hz (in `ARGS`).
const FREQUENCY_HZ: f64 = 0.5;

/// The condensed model's default step for the experiment, s (what `simulate` steps with).
fn default_dt_s() -> f64 {
    let mut preset = acmlab::model::Preset::demonstrator();
    preset.excitation.frequency_hz = FREQUENCY_HZ;
    acmlab::sim::SimOptions::from_preset(&preset).time_step_s
}

/// Where the peer script is looked for when `--peer-script` is not given.
pub fn default_peer_script() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/peers/mujoco/run_peer.py")
}

fn number_after(text: &str, marker: &str) -> Option<f64> {
    let rest = &text[text.find(marker)? + marker.len()..];
    let num: String = rest
        .trim_start()
        .chars()
        .take_while(|c| c.is_ascii_digit() || *c == '.' || *c == 'e' || *c == '-')
        .collect();
    num.parse().ok()
}

/// What one run of the peer printed: its real-time factor and the RMS difference to our CSV.
struct PeerRun {
    real_time_factor: f64,
    rms_deg: Option<f64>,
}

/// Runs the peer once on `csv`; `Err` carries why it could not run (printed, not fatal).
fn run_peer(script: &Path, csv: &Path) -> Result<PeerRun, String> {
    let out = Command::new("python3")
        .arg(script)
        .args(["--duration", "28", "--compare"])
        .arg(csv)
        .output()
        .map_err(|e| format!("python3: {e}"))?;
    if !out.status.success() {
        return Err(String::from_utf8_lossy(&out.stderr)
            .lines()
            .last()
            .unwrap_or("failed")
            .to_string());
    }
    let text = String::from_utf8_lossy(&out.stdout);
    let real_time_factor = number_after(&text, "real-time factor")
        .ok_or_else(|| format!("the peer printed no real-time factor: {text}"))?;
    let rms_deg = text
        .split("RMS flap-angle difference")
        .nth(1)
        .and_then(|r| r.split(':').nth(1))
        .and_then(|v| v.split_whitespace().next())
        .and_then(|v| v.parse().ok());
    Ok(PeerRun {
        real_time_factor,
        rms_deg,
    })
}

/// Rounds of the comparison; acmlab and the peer alternate, so that a machine that slows down
/// or speeds up in between affects both (the best of each is kept).
const ROUNDS: usize = 3;

/// Runs the comparison and prints the table.
pub fn run(script: &Path) -> anyhow::Result<()> {
    let exe = std::env::current_exe().context("cannot find the acmlab executable")?;
    let dir = tempfile::tempdir()?;
    let csv = dir.path().join("acmlab.csv");
    let mut best_whole = f64::INFINITY;
    let mut best_stepping = 0.0f64;
    let mut peer: Result<PeerRun, String> = Err("not run".into());
    for _ in 0..ROUNDS {
        let started = Instant::now();
        let out = Command::new(&exe)
            .arg("simulate")
            .args(ARGS)
            .arg("--csv")
            .arg(&csv)
            .output()
            .context("cannot run acmlab simulate")?;
        let wall = started.elapsed().as_secs_f64();
        if !out.status.success() {
            return Err(anyhow!(
                "acmlab simulate failed: {}",
                String::from_utf8_lossy(&out.stderr)
            ));
        }
        best_whole = best_whole.min(wall);
        let text = String::from_utf8_lossy(&out.stdout);
        if let Some(rtf) = number_after(&text, "real-time factor") {
            best_stepping = best_stepping.max(rtf);
        }
        match (run_peer(script, &csv), &peer) {
            (Ok(new), Ok(old)) if new.real_time_factor <= old.real_time_factor => {}
            (Ok(new), _) => peer = Ok(new),
            (Err(e), Err(_)) => {
                peer = Err(e);
                break;
            }
            (Err(_), Ok(_)) => {}
        }
    }
    println!(
        "experiment: 750 V pulsating, 10 cycles at 0.5 Hz, then decay; {DURATION_S} s simulated; {ROUNDS} rounds, acmlab and the peer alternating, best of each"
    );
    println!("{:<50} {:>10} {:>16}", "", "wall (s)", "real-time factor");
    println!(
        "{:<50} {:>10.3} {:>15.1}×",
        "acmlab simulate … --csv, whole process",
        best_whole,
        DURATION_S / best_whole
    );
    println!(
        "{:<50} {:>10.3} {:>15.1}×",
        &format!("acmlab stepping alone (dt = {} ms)", 1e3 * default_dt_s()),
        DURATION_S / best_stepping.max(1e-9),
        best_stepping
    );
    match peer {
        Ok(p) => {
            let rtf = p.real_time_factor;
            println!(
                "{:<50} {:>10.3} {:>15.1}×",
                "MuJoCo peer stepping alone (dt = 1 ms)",
                DURATION_S / rtf,
                rtf
            );
            println!(
                "ratio acmlab whole process / peer stepping: {:.2}; acmlab stepping / peer stepping: {:.2}",
                (DURATION_S / best_whole) / rtf,
                best_stepping / rtf
            );
            if let Some(rms) = p.rms_deg {
                println!("RMS flap-angle difference acmlab vs peer: {rms:.4}°");
            }
        }
        Err(e) => {
            println!("MuJoCo peer: not run ({e}); install it with `pip install mujoco numpy`")
        }
    }
    Ok(())
}
