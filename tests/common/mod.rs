//! Helpers shared by the integration tests: an independent RK4 integration of the 1-DOF model.

#![allow(dead_code)]

use acmlab::analytic::{Oscillator, State};
use acmlab::excitation::Excitation;

/// Classic RK4 on ẍ + 2ζω0ẋ + ω0²x = ω0²x3 + 2σζω0ẋ3, with a step landing on the burst's end.
pub fn rk4(
    osc: &Oscillator,
    exc: &Excitation,
    gain: f64,
    t_end: f64,
    h: f64,
    mut probe: impl FnMut(f64, State),
) {
    let w0 = osc.omega0_rad_s;
    let z = osc.damping_ratio;
    let s = osc.forcing_damping_share;
    let acc = |t: f64, x: f64, v: f64| {
        let (u, du) = exc.voltage_and_rate(t);
        w0 * w0 * (gain * u - x) + 2.0 * z * w0 * (s * gain * du - v)
    };
    let burst_end = exc.end_time_s().unwrap_or(f64::INFINITY);
    let (mut t, mut x, mut v) = (0.0, 0.0, 0.0);
    while t < t_end - 1e-12 {
        // Never step across the burst's end, where the forcing has a kink.
        let step = if t < burst_end && t + h > burst_end - 1e-12 {
            burst_end - t
        } else {
            h
        };
        let step = step.min(t_end - t);
        // Evaluate the forcing just inside the current interval at its ends (one-sided at the kink).
        let eps = 1e-12;
        let k1x = v;
        let k1v = acc(t + eps, x, v);
        let k2x = v + 0.5 * step * k1v;
        let k2v = acc(t + 0.5 * step, x + 0.5 * step * k1x, v + 0.5 * step * k1v);
        let k3x = v + 0.5 * step * k2v;
        let k3v = acc(t + 0.5 * step, x + 0.5 * step * k2x, v + 0.5 * step * k2v);
        let k4x = v + step * k3v;
        let k4v = acc(t + step - eps, x + step * k3x, v + step * k3v);
        x += step / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        v += step / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        t += step;
        probe(t, State { x, v });
    }
}

/// Angle of the principal axis of a cloud of points (x right, y up), °: the direction of a line
/// of pixels, e.g. the flap plate in a picture.
pub fn principal_axis_angle_deg(pts: &[(f64, f64)]) -> f64 {
    let n = pts.len() as f64;
    let (mx, my) = (
        pts.iter().map(|p| p.0).sum::<f64>() / n,
        pts.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let (mut sxx, mut syy, mut sxy) = (0.0, 0.0, 0.0);
    for (x, y) in pts {
        sxx += (x - mx) * (x - mx);
        syy += (y - my) * (y - my);
        sxy += (x - mx) * (y - my);
    }
    (0.5 * (2.0 * sxy).atan2(sxx - syy)).to_degrees()
}

/// Types `text` into the field labelled `field` of a kittest harness, replacing what it held,
/// and presses Enter.
pub fn type_into<S>(h: &mut egui_kittest::Harness<'_, S>, field: &str, text: &str) {
    use egui_kittest::kittest::Queryable;
    h.get_by_label(field).focus();
    h.run();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.get_by_label(field).type_text(text);
    h.run();
    h.key_press(egui::Key::Enter);
    h.run();
}

/// A real click at `pos`: the pointer moves there, presses and releases, `steps` frames after
/// each (a window that keeps repainting is stepped, not run until it settles).
pub fn click_at<S>(h: &mut egui_kittest::Harness<'_, S>, pos: egui::Pos2, steps: usize) {
    h.hover_at(pos);
    h.run_steps(steps);
    for pressed in [true, false] {
        h.event(egui::Event::PointerButton {
            pos,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        });
        h.run_steps(steps);
    }
}

/// The acmlab binary of this build, as a command.
pub fn acmlab_command() -> std::process::Command {
    std::process::Command::new(env!("CARGO_BIN_EXE_acmlab"))
}

/// The standard output of a run that must succeed (else its exit status and standard error).
pub fn succeeded(out: std::process::Output) -> String {
    assert!(
        out.status.success(),
        "exit {:?}: {}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).to_string()
}

/// The JSON document a command wrote to `path`.
pub fn read_json(path: &std::path::Path) -> serde_json::Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// A study table's rows (header first) with the `wall_time_s` column left out: what two runs
/// of one study share bit for bit.
pub fn rows_without_wall_time(path: &std::path::Path) -> Vec<Vec<String>> {
    let mut r = csv::ReaderBuilder::new()
        .has_headers(false)
        .from_path(path)
        .expect("table");
    let rows: Vec<Vec<String>> = r
        .records()
        .map(|rec| rec.expect("row").iter().map(String::from).collect())
        .collect();
    let wall = rows
        .first()
        .and_then(|h| h.iter().position(|c| c == "wall_time_s"))
        .expect("wall_time_s");
    rows.into_iter()
        .map(|mut row| {
            row.remove(wall);
            row
        })
        .collect()
}

/// Gaussian numbers from a fixed seed (Box–Muller on a 64-bit LCG); `seed` 0 is the
/// sequence `tests/fit.rs` was written with.
pub fn gaussians(n: usize, seed: u64) -> Vec<f64> {
    let mut s: u64 = 0x2545_f491_4f6c_dd1d ^ seed;
    let mut uniform = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    };
    (0..n)
        .map(|_| (-2.0 * uniform().ln()).sqrt() * (std::f64::consts::TAU * uniform()).cos())
        .collect()
}
