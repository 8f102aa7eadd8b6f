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

/// The peer's real-time factor from what it printed: from its wall time (three decimals) rather
/// than its rounded factor, whose rounding alone moved the factor by 3 % at 1/8 ms.
fn peer_real_time_factor(text: &str) -> Option<f64> {
    match number_after(text, " s in ") {
        Some(wall) if wall > 0.0 => Some(PEER_DURATION_S / wall),
        _ => number_after(text, "real-time factor"),
    }
}

/// Simulated time of the peer's runs (the 28-s experiment), s.
const PEER_DURATION_S: f64 = 28.0;

/// Runs the peer once on `csv`; `Err` carries why it could not run (printed, not fatal).
fn run_peer(script: &Path, csv: &Path, dt_s: f64) -> Result<PeerRun, String> {
    run_peer_writing(script, csv, dt_s, None)
}

/// As [`run_peer`], the peer's own curve written to `curve_csv` (`t_s,flap_deg`) if given.
fn run_peer_writing(
    script: &Path,
    csv: &Path,
    dt_s: f64,
    curve_csv: Option<&Path>,
) -> Result<PeerRun, String> {
    let mut command = Command::new("python3");
    command
        .arg(script)
        .arg("--duration")
        .arg(format!("{PEER_DURATION_S}"))
        .arg("--dt")
        .arg(format!("{dt_s}"))
        .arg("--compare")
        .arg(csv);
    if let Some(curve) = curve_csv {
        command.arg("--csv").arg(curve);
    }
    let out = command.output().map_err(|e| format!("python3: {e}"))?;
    if !out.status.success() {
        return Err(String::from_utf8_lossy(&out.stderr)
            .lines()
            .last()
            .unwrap_or("failed")
            .to_string());
    }
    let text = String::from_utf8_lossy(&out.stdout);
    let real_time_factor = peer_real_time_factor(&text)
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
    /// The step acmlab's `simulate` took (chosen for its tolerance), s.
    pub acmlab_step_s: f64,
    /// Best wall time of acmlab's whole `simulate … --csv` process, s.
    pub acmlab_whole_s: f64,
    /// Best real-time factor of acmlab's stepping (as the process reports it).
    pub acmlab_stepping_rtf: f64,
    /// acmlab and the peer at equal accuracy, both against acmlab extrapolated at 1/16 ms
    /// (None if the peer could not run).
    pub equal: Option<EqualAccuracy>,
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
                &format!(
                    "acmlab stepping alone (dt = {} ms, every attempt)",
                    1e3 * self.acmlab_step_s
                ),
                DURATION_S / self.acmlab_stepping_rtf.max(1e-9),
                self.acmlab_stepping_rtf
            ),
        ];
        if let Some(q) = &self.equal {
            let same = &q.same_tolerance;
            let acmlab_rtf = DURATION_S / self.acmlab_whole_s;
            out.push(format!(
                "asked for the same accuracy, {}° RMS, each against its own converged run (acmlab extrapolated at {} ms, the peer at {} ms; the two {:.4}° apart): acmlab's default run {:.4}° at {acmlab_rtf:.1}× (whole process; against the peer's converged run {:.4}°)",
                same.tolerance_deg,
                REFERENCE_STEP_S * 1e3,
                PEER_REFERENCE_STEP_S * 1e3,
                same.references_apart_deg,
                q.acmlab_error_deg,
                same.acmlab_vs_peer_reference_deg
            ));
            for (dt, rtf, e) in &same.peer_own {
                out.push(format!(
                    "  MuJoCo peer, Euler {} ms: {e:.4}° against its own converged run, {rtf:.1}× real time",
                    dt * 1e3
                ));
            }
            out.push(match same.peer_at_tolerance() {
                Some((dt, rtf, e)) => format!(
                    "  the peer's largest step within {}°: {} ms ({e:.4}°, {rtf:.1}×); acmlab's whole process / the peer's stepping: ratio {:.2} (target ≥ 3){}",
                    same.tolerance_deg,
                    dt * 1e3,
                    acmlab_rtf / rtf,
                    if q.acmlab_error_deg <= same.tolerance_deg {
                        ""
                    } else {
                        "; acmlab's error is above the tolerance"
                    }
                ),
                None => format!(
                    "  no step of the peer tried meets {}°: no same-tolerance ratio",
                    same.tolerance_deg
                ),
            });
            out.push(format!(
                "at equal accuracy, both against acmlab extrapolated at {} ms: acmlab's tolerance chose {} ms, error {:.4}° RMS (its estimate {:.4}°)",
                REFERENCE_STEP_S * 1e3,
                q.acmlab_step_s * 1e3,
                q.acmlab_error_deg,
                q.acmlab_estimate_deg
            ));
            for (dt, rtf, e) in &q.peer {
                out.push(format!(
                    "  MuJoCo peer, Euler {} ms: error {e:.4}° RMS at {rtf:.1}× real time",
                    dt * 1e3
                ));
            }
            match q.peer_rtf_at_equal_error {
                Some(r) => out.push(format!(
                    "  the peer at acmlab's error: {r:.1}× real time; acmlab's whole process {:.1}×: ratio {:.2} (target ≥ 2)",
                    DURATION_S / self.acmlab_whole_s,
                    (DURATION_S / self.acmlab_whole_s) / r
                )),
                None => match q.peer.last() {
                    // Finer than the peer's finest step tried: the ratio is at least that step's.
                    Some((dt, rtf, e)) if *e > q.acmlab_error_deg => out.push(format!(
                        "  the peer stays above acmlab's error down to {} ms ({e:.4}° at {rtf:.1}×): ratio ≥ {:.2} (target ≥ 2)",
                        dt * 1e3,
                        (DURATION_S / self.acmlab_whole_s) / rtf
                    )),
                    _ => out.push(
                        "  no two peer steps bracket acmlab's error: no equal-accuracy ratio"
                            .into(),
                    ),
                },
            }
        }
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
    let mut acmlab_step_s = f64::NAN;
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
        if let Some(dt) = number_after(&text, "dt =") {
            acmlab_step_s = dt;
        }
        match (run_peer(script, &csv, 1e-3), &peer) {
            (Ok(new), Ok(old)) if new.real_time_factor <= old.real_time_factor => {}
            (Ok(new), _) => peer = Ok(new),
            (Err(e), Err(_)) => {
                peer = Err(e);
                break;
            }
            (Err(_), Ok(_)) => {}
        }
    }
    let equal = match &peer {
        Ok(_) => Some(equal_accuracy(script, dir.path())?),
        Err(_) => None,
    };
    Ok(PeerBench {
        acmlab_step_s,
        acmlab_whole_s: best_whole,
        acmlab_stepping_rtf: best_stepping,
        equal,
        peer,
    })
}

/// Step of the reference both are measured against, s: acmlab extrapolated from 1/16 and
/// 1/8 ms (a plain 0.25-ms run, the reference of earlier figures, is itself 0.002° off —
/// about the error of acmlab's default run now).
pub const REFERENCE_STEP_S: f64 = 6.25e-5;
/// The peer's steps tried, s.
const PEER_STEPS_S: [f64; 8] = [2e-3, 1e-3, 5e-4, 4e-4, 2.5e-4, 1.25e-4, 6.25e-5, 3.125e-5];
/// Step of the peer's own converged run, s (1/64 ms): each system's error at the same tolerance
/// is taken against its own converged run.
pub const PEER_REFERENCE_STEP_S: f64 = 1.5625e-5;

/// acmlab at its default tolerance and the peer at several steps, each against acmlab
/// extrapolated at [`REFERENCE_STEP_S`]; the peer's speed where its error equals acmlab's
/// (interpolated in log–log between the steps around it: Euler's error and cost both follow a
/// power of dt).
#[derive(Clone, Debug, PartialEq)]
pub struct EqualAccuracy {
    /// The step acmlab's tolerance chose, s.
    pub acmlab_step_s: f64,
    /// acmlab's RMS flap-angle error against the reference, °.
    pub acmlab_error_deg: f64,
    /// acmlab's own estimate of it, °.
    pub acmlab_estimate_deg: f64,
    /// The peer at each step: (dt s, real-time factor, RMS error °).
    pub peer: Vec<(f64, f64, f64)>,
    /// The peer's real-time factor at acmlab's error (None if no two steps bracket it).
    pub peer_rtf_at_equal_error: Option<f64>,
    /// Both asked for the same accuracy, each against its own converged run.
    pub same_tolerance: SameTolerance,
}

/// acmlab's default run and the peer asked for the same error, each measured against its own
/// converged run (acmlab extrapolated at [`REFERENCE_STEP_S`], the peer at
/// [`PEER_REFERENCE_STEP_S`]), and each against the other's (the model form between them).
#[derive(Clone, Debug, PartialEq)]
pub struct SameTolerance {
    /// The tolerance both are asked for (acmlab's default), ° RMS.
    pub tolerance_deg: f64,
    /// The peer at each of its steps against its own converged run: (dt s, real-time factor,
    /// RMS error °).
    pub peer_own: Vec<(f64, f64, f64)>,
    /// acmlab's default run against the peer's converged run, ° RMS.
    pub acmlab_vs_peer_reference_deg: f64,
    /// The two converged runs apart, ° RMS.
    pub references_apart_deg: f64,
}

impl SameTolerance {
    /// The peer's largest step whose error against its own converged run meets the tolerance:
    /// (dt s, real-time factor, error °).
    pub fn peer_at_tolerance(&self) -> Option<(f64, f64, f64)> {
        self.peer_own
            .iter()
            .filter(|(_, _, e)| *e <= self.tolerance_deg)
            .copied()
            .max_by(|a, b| a.0.total_cmp(&b.0))
    }
}

fn experiment() -> crate::model::Preset {
    let mut p = crate::model::Preset::demonstrator();
    p.excitation.frequency_hz = FREQUENCY_HZ;
    p.excitation.cycles = 10;
    p.excitation.voltage_amplitude_v = 750.0;
    p
}

fn equal_accuracy(script: &Path, dir: &Path) -> Result<EqualAccuracy, BenchError> {
    use super::accuracy::{Accuracy, SAMPLE_INTERVAL_S, errors, sampled_run_estimated};
    let preset = experiment();
    let options = crate::sim::SimOptions::from_preset(&preset);
    let tolerance = preset
        .simulation
        .step_tolerance_deg()
        .unwrap_or(crate::model::DEFAULT_TOLERANCE_DEG);
    let run = sampled_run_estimated(
        &preset,
        options,
        DURATION_S,
        SAMPLE_INTERVAL_S,
        Accuracy::Tolerance(tolerance),
    )?;
    // The reference, also as the CSV the peer compares itself with.
    let fine = crate::sim::SimOptions {
        time_step_s: REFERENCE_STEP_S,
        ..options
    };
    let reference = crate::run::RunRequest::new(&preset, fine, DURATION_S)
        .extrapolate()
        .run()?;
    let (t, flap) = reference.flap_curve();
    // Every recorded row (2 ms): the peer interpolates linearly between them, and a coarser
    // grid would put interpolation error into its figure.
    let mut text = String::from("t_s,flap_deg\n");
    for (t, y) in t.iter().zip(&flap) {
        text.push_str(&format!("{t},{y}\n"));
    }
    let reference_csv = dir.join("reference.csv");
    std::fs::write(&reference_csv, text)?;
    let sampled_reference = super::accuracy::sample_curve(&t, &flap, SAMPLE_INTERVAL_S);
    let (_, acmlab_error_deg) = errors(&run.flap_deg, &sampled_reference);
    // The peer's own converged run.
    let peer_reference_csv = dir.join("peer_reference.csv");
    run_peer_writing(
        script,
        &reference_csv,
        PEER_REFERENCE_STEP_S,
        Some(&peer_reference_csv),
    )
    .map_err(BenchError::Command)?;
    let peer_reference = read_sampled_curve(&peer_reference_csv)?;
    let mut peer = Vec::new();
    let mut peer_own = Vec::new();
    let curve_csv = dir.join("peer.csv");
    // Each step's best of [`ROUNDS`] runs: one run's real-time factor moves by ±20 % (the
    // peer prints it from one timing).
    for dt in PEER_STEPS_S {
        let mut best: Option<PeerRun> = None;
        for _ in 0..ROUNDS {
            let p = run_peer_writing(script, &reference_csv, dt, Some(&curve_csv))
                .map_err(BenchError::Command)?;
            if best
                .as_ref()
                .is_none_or(|b| p.real_time_factor > b.real_time_factor)
            {
                best = Some(p);
            }
        }
        let (_, own) = errors(&read_sampled_curve(&curve_csv)?, &peer_reference);
        if let Some(PeerRun {
            real_time_factor,
            rms_deg: Some(e),
        }) = best
        {
            peer.push((dt, real_time_factor, e));
            peer_own.push((dt, real_time_factor, own));
        }
    }
    let (_, acmlab_vs_peer_reference_deg) = errors(&run.flap_deg, &peer_reference);
    let (_, references_apart_deg) = errors(&sampled_reference, &peer_reference);
    Ok(EqualAccuracy {
        acmlab_step_s: run.step_s,
        acmlab_error_deg,
        acmlab_estimate_deg: run.estimate.map_or(f64::NAN, |e| e.rms_deg),
        peer_rtf_at_equal_error: rtf_at_error(&peer, acmlab_error_deg),
        peer,
        same_tolerance: SameTolerance {
            tolerance_deg: tolerance,
            peer_own,
            acmlab_vs_peer_reference_deg,
            references_apart_deg,
        },
    })
}

/// The peer's curve as its `--csv` writes it (`t_s,flap_deg`), sampled as the accuracy
/// benchmark samples acmlab's (every [`super::accuracy::SAMPLE_INTERVAL_S`]).
fn read_sampled_curve(path: &Path) -> Result<Vec<f64>, BenchError> {
    let mut reader = csv::Reader::from_path(path)
        .map_err(|e| BenchError::Command(format!("{}: {e}", path.display())))?;
    let (mut t, mut y) = (Vec::new(), Vec::new());
    for row in reader.deserialize::<(f64, f64)>() {
        let (ti, yi) = row.map_err(|e| BenchError::Command(format!("{}: {e}", path.display())))?;
        t.push(ti);
        y.push(yi);
    }
    Ok(super::accuracy::sample_curve(
        &t,
        &y,
        super::accuracy::SAMPLE_INTERVAL_S,
    ))
}

/// The real-time factor at `error` from (dt, rtf, error) points, interpolated in log–log
/// between the two points whose errors bracket it.
pub fn rtf_at_error(points: &[(f64, f64, f64)], error: f64) -> Option<f64> {
    points.windows(2).find_map(|w| {
        let ((_, r0, e0), (_, r1, e1)) = (w[0], w[1]);
        let (lo, hi) = (e0.min(e1), e0.max(e1));
        if !(lo..=hi).contains(&error) || e0 <= 0.0 || e1 <= 0.0 || e0 == e1 {
            return None;
        }
        let s = (error.ln() - e0.ln()) / (e1.ln() - e0.ln());
        Some((r0.ln() + s * (r1.ln() - r0.ln())).exp())
    })
}

#[cfg(test)]
mod tests {
    use super::{SameTolerance, peer_real_time_factor, rtf_at_error};

    #[test]
    fn the_peer_at_a_tolerance_is_its_largest_step_within_it() {
        // The figures: Euler 1 / 0.5 / 0.4 / 0.25 ms 0.022 / 0.011 / 0.0087 / 0.0053°.
        let same = SameTolerance {
            tolerance_deg: 0.01,
            peer_own: vec![
                (1e-3, 185.0, 0.022),
                (5e-4, 69.0, 0.011),
                (4e-4, 57.0, 0.0087),
                (2.5e-4, 48.0, 0.0053),
            ],
            acmlab_vs_peer_reference_deg: 0.0,
            references_apart_deg: 0.00046,
        };
        assert_eq!(same.peer_at_tolerance(), Some((4e-4, 57.0, 0.0087)));
        let none = SameTolerance {
            tolerance_deg: 0.001,
            ..same
        };
        assert_eq!(none.peer_at_tolerance(), None);
    }

    #[test]
    fn the_peer_speed_is_its_wall_time_not_its_rounded_factor() {
        let text = "MuJoCo 3.3.0, Euler dt 0.125 ms: 28 s in 1.750 s, real-time factor 16";
        assert_eq!(peer_real_time_factor(text), Some(16.0));
        let text = "MuJoCo 3.3.0, Euler dt 0.125 ms: 28 s in 1.700 s, real-time factor 16";
        let rtf = peer_real_time_factor(text).expect("a factor");
        assert!((rtf - 28.0 / 1.7).abs() < 1e-12, "{rtf}");
        assert_eq!(peer_real_time_factor("real-time factor 141"), Some(141.0));
    }

    #[test]
    fn the_peer_speed_at_an_error_is_interpolated_between_the_steps_around_it() {
        // The figures: Euler 1 ms 0.023° at 137×, 0.5 ms 0.012° at 68×.
        let points = [(1e-3, 137.0, 0.023), (5e-4, 68.0, 0.012)];
        let at = |e| rtf_at_error(&points, e).expect("bracketed");
        assert!((at(0.023) - 137.0).abs() < 1e-9);
        assert!((at(0.012) - 68.0).abs() < 1e-9);
        let mid = at(0.017);
        assert!(68.0 < mid && mid < 137.0, "{mid}");
        assert_eq!(rtf_at_error(&points, 0.005), None);
    }
}
