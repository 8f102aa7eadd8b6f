//! acmlab against the MuJoCo peer of the same condensed mechanism, side by
//! side in one run on this machine: acmlab's whole `simulate … --csv` process (what a user waits
//! for), acmlab's stepping alone (as the process reports it), and the peer's stepping (its
//! `run_peer.py`, best of 3), with the RMS flap-angle difference between the two curves.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use super::BenchError;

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
    let mut preset = crate::model::Preset::demonstrator();
    preset.excitation.frequency_hz = FREQUENCY_HZ;
    crate::sim::SimOptions::from_preset(&preset).time_step_s
}

/// Where the peer script is looked for when none is given: `../shared/peers/mujoco/` beside
/// the crate.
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

#[derive(Clone, Debug, PartialEq)]
/// What one run of the peer printed: its real-time factor and the RMS difference to our CSV.
pub struct PeerRun {
    /// The peer's real-time factor (its stepping alone).
    pub real_time_factor: f64,
    /// RMS flap-angle difference to acmlab's curve, ° (if it printed one).
    pub rms_deg: Option<f64>,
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
pub const ROUNDS: usize = 3;

/// What the comparison measured.
#[derive(Clone, Debug, PartialEq)]
pub struct PeerBench {
    /// Best wall time of acmlab's whole `simulate … --csv` process, s.
    pub acmlab_whole_s: f64,
    /// Best real-time factor of acmlab's stepping (as the process reports it).
    pub acmlab_stepping_rtf: f64,
    /// The peer's best run, or why it could not run.
    pub peer: Result<PeerRun, String>,
}

impl PeerBench {
    /// The table as printed (fixed-width lines).
    pub fn report(&self) -> String {
        let mut out = vec![
            format!(
                "experiment: 750 V pulsating, 10 cycles at 0.5 Hz, then decay; {DURATION_S} s simulated; {ROUNDS} rounds, acmlab and the peer alternating, best of each"
            ),
            format!("{:<50} {:>10} {:>16}", "", "wall (s)", "real-time factor"),
            format!(
                "{:<50} {:>10.3} {:>15.1}×",
                "acmlab simulate … --csv, whole process",
                self.acmlab_whole_s,
                DURATION_S / self.acmlab_whole_s
            ),
            format!(
                "{:<50} {:>10.3} {:>15.1}×",
                &format!("acmlab stepping alone (dt = {} ms)", 1e3 * default_dt_s()),
                DURATION_S / self.acmlab_stepping_rtf.max(1e-9),
                self.acmlab_stepping_rtf
            ),
        ];
        match &self.peer {
            Ok(p) => {
                let rtf = p.real_time_factor;
                out.push(format!(
                    "{:<50} {:>10.3} {:>15.1}×",
                    "MuJoCo peer stepping alone (dt = 1 ms)",
                    DURATION_S / rtf,
                    rtf
                ));
                out.push(format!(
                    "ratio acmlab whole process / peer stepping: {:.2}; acmlab stepping / peer stepping: {:.2}",
                    (DURATION_S / self.acmlab_whole_s) / rtf,
                    self.acmlab_stepping_rtf / rtf
                ));
                if let Some(rms) = p.rms_deg {
                    out.push(format!(
                        "RMS flap-angle difference acmlab vs peer: {rms:.4}°"
                    ));
                }
            }
            Err(e) => out.push(format!(
                "MuJoCo peer: not run ({e}); install it with `pip install mujoco numpy`"
            )),
        }
        out.join("\n")
    }
}

/// Runs the comparison: acmlab's executable `exe` against the peer's `script`.
pub fn bench_peer(exe: &Path, script: &Path) -> Result<PeerBench, BenchError> {
    let dir = tempfile::tempdir()?;
    let csv = dir.path().join("acmlab.csv");
    let mut best_whole = f64::INFINITY;
    let mut best_stepping = 0.0f64;
    let mut peer: Result<PeerRun, String> = Err("not run".into());
    for _ in 0..ROUNDS {
        let started = Instant::now();
        let out = Command::new(exe)
            .arg("simulate")
            .args(ARGS)
            .arg("--csv")
            .arg(&csv)
            .output()?;
        let wall = started.elapsed().as_secs_f64();
        if !out.status.success() {
            return Err(BenchError::Command(format!(
                "acmlab simulate failed: {}",
                String::from_utf8_lossy(&out.stderr)
            )));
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
    Ok(PeerBench {
        acmlab_whole_s: best_whole,
        acmlab_stepping_rtf: best_stepping,
        peer,
    })
}
