//! The checks of what shapes the command: a move's start voltage and the `[shaper]` table.

use super::super::params::{Preset, Waveform};
use super::super::shaper::ShaperKind;
use super::{Checker, MAX_FREQUENCY_HZ, Rule};

/// Smallest and largest residual-vibration tolerance of the insensitive shapers (below 0.5 %
/// the hump shapers' humps merge into ZVD's; above 25 % they cancel too little to be worth it).
pub const SHAPER_TOLERANCE_RANGE: (f64, f64) = (0.005, 0.25);
/// Most modes one shaper is convolved over.
pub const MAX_SHAPED_MODES: usize = 4;

pub(super) fn check_step_start(p: &Preset, c: &mut Checker) {
    let e = &p.excitation;
    let Some(v0) = e.step_from_v else {
        return;
    };
    if e.waveform != Waveform::Step {
        c.push_rule(
            "excitation.step_from_v",
            v0,
            format!(
                "applies to waveform = \"step\" only (this preset's is \"{}\")",
                e.waveform
            ),
            Rule::StepOnly,
        );
        return;
    }
    let lo = e.voltage_min_v.max(super::MFC_VOLTAGE_RANGE_V.0);
    let hi = e.voltage_max_v.min(super::MFC_VOLTAGE_RANGE_V.1);
    if c.finite("excitation.step_from_v", v0, "V") && !(lo..=hi).contains(&v0) {
        c.push_rule(
            "excitation.step_from_v",
            v0,
            format!("the MFC allows {lo} … {hi} V"),
            Rule::MfcVoltage(lo, hi, None),
        );
    }
}

pub(super) fn check_shaper(p: &Preset, c: &mut Checker) {
    let s = &p.shaper;
    if s.mode_hz.len() > MAX_SHAPED_MODES {
        c.push_rule(
            "shaper.mode_hz",
            s.mode_hz.len(),
            format!("at most {MAX_SHAPED_MODES} modes"),
            Rule::CountWithin(0, MAX_SHAPED_MODES as i64),
        );
    }
    for &f in &s.mode_hz {
        if c.finite("shaper.mode_hz", f, "Hz") && (f <= 0.0 || f > MAX_FREQUENCY_HZ) {
            c.push_rule(
                "shaper.mode_hz",
                f,
                format!("must be > 0 and ≤ {MAX_FREQUENCY_HZ} Hz"),
                Rule::PositiveAtMost(MAX_FREQUENCY_HZ, "Hz".into()),
            );
        }
    }
    for &z in &s.zeta {
        // ζ ≥ 1 is no vibration: nothing to cancel, and the damped period is gone.
        if c.finite("shaper.zeta", z, "(dimensionless)") && !(0.0..1.0).contains(&z) {
            c.push_rule(
                "shaper.zeta",
                z,
                "must be within 0 … 1 (exclusive; ζ ≥ 1 does not vibrate)",
                Rule::Within(0.0, 1.0, String::new()),
            );
        }
    }
    let modes = s.mode_hz.len().max(1);
    if s.zeta.len() > 1 && s.zeta.len() != modes {
        c.push_rule(
            "shaper.zeta",
            format!("{} values", s.zeta.len()),
            format!("needs one value for all modes or one per mode ({modes})"),
            Rule::OnePerMode(s.zeta.len(), modes),
        );
    }
    let (lo, hi) = SHAPER_TOLERANCE_RANGE;
    c.within(
        "shaper.vibration_tolerance",
        s.vibration_tolerance,
        lo,
        hi,
        "(share of the unshaped)",
    );
    match (s.band_low_hz, s.band_high_hz) {
        (None, None) => {}
        (Some(l), Some(h)) => {
            for (field, v) in [("shaper.band_low_hz", l), ("shaper.band_high_hz", h)] {
                if c.finite(field, v, "Hz") && (v <= 0.0 || v > MAX_FREQUENCY_HZ) {
                    c.push_rule(
                        field,
                        v,
                        format!("must be > 0 and ≤ {MAX_FREQUENCY_HZ} Hz"),
                        Rule::PositiveAtMost(MAX_FREQUENCY_HZ, "Hz".into()),
                    );
                }
            }
            if l.is_finite() && h.is_finite() && l > 0.0 && h <= l {
                c.push_rule(
                    "shaper.band_high_hz",
                    h,
                    format!("must be above shaper.band_low_hz = {l} Hz"),
                    Rule::Within(l, MAX_FREQUENCY_HZ, "Hz".into()),
                );
            }
            if s.kind != ShaperKind::Si && s.kind != ShaperKind::None {
                c.push_rule(
                    "shaper.band_low_hz",
                    l,
                    format!(
                        "a band applies to kind = \"si\" only (this is \"{}\")",
                        s.kind
                    ),
                    Rule::BandForSiOnly,
                );
            }
        }
        (l, h) => {
            let (field, v) = match l {
                Some(l) => ("shaper.band_low_hz", l),
                None => ("shaper.band_high_hz", h.unwrap_or(f64::NAN)),
            };
            c.push_rule(
                field,
                v,
                "needs both shaper.band_low_hz and shaper.band_high_hz",
                Rule::BandIncomplete,
            );
        }
    }
}

/// Highest controller sample rate, Hz (the step must be a quarter of its period or less).
pub const MAX_SAMPLE_RATE_HZ: f64 = 10_000.0;
/// Largest gain magnitudes: beyond them one degree of error asks more than the MFC's range.
const MAX_GAIN: f64 = 1e5;

pub(super) fn check_control(p: &Preset, c: &mut Checker) {
    use super::super::control::SetpointKind;
    let t = &p.control;
    c.within(
        "control.setpoint_swing_deg",
        t.setpoint_swing_deg,
        -90.0,
        90.0,
        "°",
    );
    if c.finite(
        "control.setpoint_frequency_hz",
        t.setpoint_frequency_hz,
        "Hz",
    ) && (t.setpoint_frequency_hz <= 0.0 || t.setpoint_frequency_hz > MAX_FREQUENCY_HZ)
    {
        c.push_rule(
            "control.setpoint_frequency_hz",
            t.setpoint_frequency_hz,
            format!("must be > 0 and ≤ {MAX_FREQUENCY_HZ} Hz"),
            Rule::PositiveAtMost(MAX_FREQUENCY_HZ, "Hz".into()),
        );
    }
    if !(1..=super::MAX_CYCLES).contains(&t.setpoint_cycles) {
        c.push_rule(
            "control.setpoint_cycles",
            t.setpoint_cycles,
            format!("must be within 1 … {} cycles", super::MAX_CYCLES),
            Rule::Cycles(super::MAX_CYCLES),
        );
    }
    if t.setpoint == SetpointKind::Csv && t.setpoint_csv.is_none() {
        c.push_rule(
            "control.setpoint_csv",
            "(missing)",
            "setpoint = \"csv\" needs a file of t_s,flap_deg rows",
            Rule::SetpointFileMissing,
        );
    }
    for (field, v) in [
        ("control.kp_v_per_deg", t.kp_v_per_deg),
        ("control.ki_v_per_deg_s", t.ki_v_per_deg_s),
        ("control.kd_v_s_per_deg", t.kd_v_s_per_deg),
        (
            "control.velocity_gain_v_s_per_deg",
            t.velocity_gain_v_s_per_deg,
        ),
    ] {
        c.within(
            field,
            v,
            -MAX_GAIN,
            MAX_GAIN,
            "(V per °, per ° s, or V·s per °)",
        );
    }
    if c.finite("control.sample_rate_hz", t.sample_rate_hz, "Hz")
        && (t.sample_rate_hz <= 0.0 || t.sample_rate_hz > MAX_SAMPLE_RATE_HZ)
    {
        c.push_rule(
            "control.sample_rate_hz",
            t.sample_rate_hz,
            format!("must be > 0 and ≤ {MAX_SAMPLE_RATE_HZ} Hz"),
            Rule::PositiveAtMost(MAX_SAMPLE_RATE_HZ, "Hz".into()),
        );
    }
    // The derivative's filter must sit below the sampling's Nyquist frequency.
    let nyquist = 0.5 * t.sample_rate_hz;
    if t.sample_rate_hz.is_finite()
        && t.sample_rate_hz > 0.0
        && c.finite("control.derivative_filter_hz", t.derivative_filter_hz, "Hz")
        && (t.derivative_filter_hz <= 0.0 || t.derivative_filter_hz > nyquist)
    {
        c.push_rule(
            "control.derivative_filter_hz",
            t.derivative_filter_hz,
            format!("must be > 0 and ≤ {nyquist} Hz (half the sample rate)"),
            Rule::PositiveAtMost(nyquist, "Hz".into()),
        );
    }
    c.within("control.delay_s", t.delay_s, 0.0, 1.0, "s");
    c.within(
        "control.quantisation_deg",
        t.quantisation_deg,
        0.0,
        1.0,
        "°",
    );
    c.within("control.noise_deg", t.noise_deg, 0.0, 1.0, "°");
}
