//! Five guided lessons on under- and over-critical excitation: each sets up a run of the
//! current mechanism and explains it in a few sentences that quote that run's own numbers —
//! identified from the recorded flap angle and from the linearised mechanism at the run's
//! operating point, never canned. Pure functions of (preset, run): the window and the command
//! line show them, nothing here draws or prints.

pub mod guide;
pub mod predict;

use crate::analysis::identify::identify_free_decay;
use crate::analysis::{ResponseSummary, summarize};
use crate::excitation::Excitation;
use crate::model::{Preset, Waveform};
use crate::sim::{FlapAnalogue, SimError};

/// Number of lessons.
pub const LESSON_COUNT: usize = 5;

/// The plot a lesson is about (the window highlights it).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Focus {
    /// The flap angle over time.
    FlapAngle,
    /// The flap angle with the analytic step + harmonic + free decomposition.
    Decomposition,
}

/// Lesson `n` (1-based): its title and the plot it is about.
pub fn title(n: usize) -> &'static str {
    match n {
        1 => "1 · The flap's own motion",
        2 => "2 · Slow excitation: the flap follows",
        3 => "3 · Resonance at the operating point",
        4 => "4 · Over-critical: half the stroke, small and lagging",
        _ => "5 · Far above: only the mean remains",
    }
}

/// The plot lesson `n` is about.
pub fn focus(n: usize) -> Focus {
    if n == 4 {
        Focus::Decomposition
    } else {
        Focus::FlapAngle
    }
}

/// Voltage of the lessons' bursts, V (the paper's experiments).
pub const BURST_VOLTAGE_V: f64 = 750.0;
/// Voltage of lesson 1's step, V: small, so the free oscillation is the linear one.
pub const STEP_VOLTAGE_V: f64 = 100.0;

/// `base` with lesson `n`'s excitation (the mechanism kept). Lesson 2 runs at a fifth and
/// lesson 3 at the flap mode of the mechanism at its operating point under the 750 V burst.
pub fn setup(n: usize, base: &Preset) -> Result<Preset, SimError> {
    let mut p = base.clone();
    let e = &mut p.excitation;
    e.chirp_end_frequency_hz = None;
    e.voltage_amplitude_v = BURST_VOLTAGE_V;
    e.waveform = Waveform::Pulsating;
    match n {
        1 => {
            e.waveform = Waveform::Step;
            e.voltage_amplitude_v = STEP_VOLTAGE_V;
            e.cycles = 1;
        }
        2 | 3 => {
            // The operating point depends on the burst's mean voltage only, not on its frequency.
            let f0 = FlapAnalogue::of(&p)?.natural_frequency_hz;
            let e = &mut p.excitation;
            if n == 2 {
                e.frequency_hz = round_to(0.2 * f0, 2);
                e.cycles = 3;
            } else {
                e.frequency_hz = round_to(f0, 3);
                e.cycles = 10;
            }
        }
        4 => {
            e.frequency_hz = 2.0;
            e.cycles = 10;
        }
        _ => {
            e.frequency_hz = 10.0;
            e.cycles = 10;
        }
    }
    Ok(p)
}

/// `v` rounded to `decimals` decimals (dividing, so 0.571 stays 0.571 and not 0.5710000000000001).
fn round_to(v: f64, decimals: i32) -> f64 {
    let scale = 10f64.powi(decimals);
    ((v * scale).round() / scale).max(1.0 / scale)
}

/// What a run of lesson `n` showed: the summary of its flap angle (°) and the analogue of its
/// preset; for a step, the free oscillation identified from the whole record.
#[derive(Clone, Debug)]
pub struct LessonRun {
    /// The summary of the recorded flap angle, °.
    pub summary: ResponseSummary,
    /// The flap mode at the start and at the operating point.
    pub analogue: FlapAnalogue,
}

impl LessonRun {
    /// Analyses a recorded flap angle `flap_deg(t_s)` of a run of `preset`.
    pub fn analyse(preset: &Preset, t_s: &[f64], flap_deg: &[f64]) -> Result<Self, SimError> {
        let analogue = FlapAnalogue::of(preset)?;
        let excitation = Excitation::from_params(&preset.excitation);
        let mut summary = summarize(t_s, flap_deg, &excitation, &analogue.oscillator());
        if preset.excitation.waveform == Waveform::Step && summary.free_oscillation.is_none() {
            summary.free_oscillation = identify_free_decay(t_s, flap_deg).ok();
        }
        Ok(Self { summary, analogue })
    }
}

/// The sentence that says where `frequency_hz` lies against both flap modes, as a student
/// reads it: "now r = 0.60 against the operating-point mode: under-critical".
pub fn ratio_sentence(analogue: &FlapAnalogue, frequency_hz: f64) -> String {
    let r_op = frequency_hz / analogue.natural_frequency_hz;
    let r_start = frequency_hz / analogue.start.natural_frequency_hz;
    let regime = if r_op < 1.0 {
        "under-critical: the flap follows the voltage"
    } else if r_op < std::f64::consts::SQRT_2 {
        "over-critical but below √2: the flap opens to about half the stroke and the harmonic is still amplified"
    } else {
        "over-critical above √2: the flap opens to about half the stroke and the harmonic is attenuated"
    };
    format!(
        "Now {frequency_hz:.3} Hz: r = {r_op:.2} against the operating-point mode ({:.3} Hz) — {regime} (r = {r_start:.2} against the {:.3} Hz mode at the horizontal start).",
        analogue.natural_frequency_hz, analogue.start.natural_frequency_hz
    )
}

/// Lesson `n`'s explanation of `run`, a run of `preset`: 2–4 sentences with the run's numbers.
pub fn explain(n: usize, preset: &Preset, run: &LessonRun) -> String {
    let s = &run.summary;
    let a = &run.analogue;
    let f = preset.excitation.frequency_hz;
    let u = preset.excitation.voltage_amplitude_v;
    let free = s.free_oscillation.as_ref();
    let identified = free.map_or(
        "too little decay in the record to identify it".to_string(),
        |d| {
            format!(
                "{:.3} Hz (damped) with ζ = {:.3}",
                d.damped_frequency_hz, d.damping_ratio
            )
        },
    );
    let harmonic = match (s.amplitude, s.phase_lag_deg) {
        (Some(amp), Some(lag)) => format!("±{amp:.2}° lagging {lag:.0}°"),
        _ => "no harmonic".to_string(),
    };
    let op = &a.operating;
    match n {
        1 => format!(
            "A {u:.0} V step opens the flap to {:.2}° (peak {:.2}°), and it swings freely around that angle. Identified from this run: {identified}. The linearised mechanism at this operating point ({:.0} V held, φ = {:.2}°) has its flap mode at {:.3} Hz (undamped) with ζ = {:.3}; at the horizontal start it is {:.3} Hz.",
            s.mean,
            s.peak,
            op.held_voltage_v,
            op.equilibrium_flap_deg,
            a.natural_frequency_hz,
            a.damping_ratio,
            a.start.natural_frequency_hz
        ),
        2 => {
            let stroke_um = 0.5
                * crate::model::Derived::new(preset)
                    .first_active()
                    .map_or(0.0, |e| e.stroke_per_volt_m_per_v)
                * u
                * 1e6;
            let gain = a.gain_deg_per_m * 1e-6;
            let dynamic = s.amplitude.map_or(String::new(), |amp| {
                format!(
                    " — the run shows ±{amp:.2}°, {:.2} × that: the slow resonance adds a little",
                    amp / (gain * stroke_um).max(1e-12)
                )
            });
            format!(
                "At {f:.2} Hz the excitation is slow: r = {:.2} against the operating-point mode ({:.3} Hz). The flap follows the voltage almost in phase ({harmonic}) around a mean of {:.2}°, reaching {:.2}°. With the static gain there, {gain:.3}° per µm of stroke, the input's harmonic of ±{stroke_um:.2} µm gives ±{:.2}°{dynamic}.",
                f / a.natural_frequency_hz,
                a.natural_frequency_hz,
                s.mean,
                s.peak,
                gain * stroke_um
            )
        }
        3 => format!(
            "At {f:.3} Hz the burst drives the flap at its own mode around the operating point: the largest swing ({harmonic} behind the voltage — a linear 1-DOF oscillator driven at its mode would lag 90°; peak {:.2}°) and long transients. This mode ({:.3} Hz at φ = {:.1}°, {:.0} V held) is lower than at the horizontal start ({:.3} Hz): the flap softens as it opens, so the resonance of the opened flap sits below the 0.75 Hz one measures at rest. After the burst it swings freely at {identified}.",
            s.peak,
            a.natural_frequency_hz,
            op.equilibrium_flap_deg,
            op.held_voltage_v,
            a.start.natural_frequency_hz
        ),
        4 => format!(
            "At {f:.1} Hz (r = {:.2} against the operating-point mode, above √2 = 1.41) the flap cannot follow: it opens to a mean of {:.2}°, about half of its {:.1}° static stroke, and oscillates around it {harmonic} — small and lagging. The free oscillation at the flap's own frequency rides on top in the first cycles (drawn: the analytic step part, forced harmonic and free oscillation). After the last cycle it drops back to {:.2}°.",
            f / a.natural_frequency_hz,
            s.mean,
            2.0 * op.equilibrium_flap_deg,
            s.final_value
        ),
        _ => format!(
            "At {f:.0} Hz (r = {:.1}) only the mean remains: {:.2}° with a harmonic of {harmonic}. When the burst ends the flap drops back and swings freely at {identified}, ending at {:.2}° — back at the horizontal. With the hysteresis preset (assets/demonstrator-hysteresis.toml) it does not return all the way: the MFC keeps part of its stroke, as in the paper's experiment.",
            f / a.natural_frequency_hz,
            s.mean,
            s.final_value
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_setups_give_the_lessons_their_excitations() {
        let base = Preset::demonstrator();
        let one = setup(1, &base).expect("1");
        assert_eq!(one.excitation.waveform, Waveform::Step);
        let f0 = FlapAnalogue::of(&setup(3, &base).expect("3"))
            .expect("analogue")
            .natural_frequency_hz;
        let three = setup(3, &base).expect("3");
        assert!(
            (three.excitation.frequency_hz - f0).abs() < 2e-3,
            "at the mode"
        );
        let two = setup(2, &base).expect("2");
        assert!(
            two.excitation.frequency_hz < 0.3 * f0,
            "well below the mode"
        );
        assert_eq!(setup(4, &base).expect("4").excitation.frequency_hz, 2.0);
        assert_eq!(setup(5, &base).expect("5").excitation.frequency_hz, 10.0);
        for n in 1..=LESSON_COUNT {
            crate::model::validate(&setup(n, &base).expect("setup")).expect("valid");
        }
    }
}
