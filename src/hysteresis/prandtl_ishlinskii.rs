//! The classical Prandtl–Ishlinskii (PI) operator built from play (backlash) operators, its
//! closed-form inverse (Kuhnen 2003; Krejčí & Kuhnen 2001), the calibration of its weights to a
//! prescribed major-loop width, and the static asymmetric gain `g` (low- vs high-field d33).
//!
//! Units: inputs, outputs, play states and thresholds are volts (V); weights are dimensionless;
//! rates are V/s. Every operator here is exact on inputs that are monotone between samples.

use super::{
    FIELD_FRACTION, FIELD_GAIN_RATIO, FIELD_OPERATORS, FIELD_REFERENCE, HysteresisError,
    check_count, check_range,
};

/// Samples per monotone branch used when tracing the major loop during calibration.
pub const CALIBRATION_SAMPLES_PER_BRANCH: usize = 2000;

/// Relative tolerance (of the voltages involved) for "this play is in contact and slides".
const CONTACT_TOLERANCE: f64 = 1e-12;

/// One update of the play (backlash) operator F_r: the new state (V) `max(u − r, min(u + r,
/// z_old))` for input `u` (V), previous state `z_old` (V) and threshold `r` (V).
#[inline]
pub fn play(z_old: f64, u: f64, r: f64) -> f64 {
    (u - r).max((u + r).min(z_old))
}

/// Whether a play with updated state `z` (V) slides with the input `u` (V) moving at `u_rate`
/// (V/s): on the upper edge `z = u − r` while rising, or the lower edge `z = u + r` while falling.
#[inline]
fn slides(z: f64, u: f64, r: f64, u_rate: f64) -> bool {
    let tol = CONTACT_TOLERANCE * (u.abs() + r.abs() + 1.0);
    (u_rate > 0.0 && (z - (u - r)).abs() <= tol) || (u_rate < 0.0 && (z - (u + r)).abs() <= tol)
}

/// A PI operator `y = w0·u + Σ_i w_i·F_{r_i}[u]` (u, y in V; thresholds r_i in V, ascending;
/// weights dimensionless). Its state is one play state (V) per threshold, virgin = all 0.
#[derive(Clone, Debug, PartialEq)]
pub struct PiOperator {
    w0: f64,
    thresholds_v: Vec<f64>,
    weights: Vec<f64>,
}

impl PiOperator {
    /// The weight w0 of the linear (threshold-0) part, dimensionless.
    pub fn linear_weight(&self) -> f64 {
        self.w0
    }

    /// The play thresholds r_i, V, ascending.
    pub fn thresholds_v(&self) -> &[f64] {
        &self.thresholds_v
    }

    /// The play weights w_i, dimensionless (negative for an inverse operator).
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// The virgin play states (all 0 V), matching the input u = 0 V.
    pub fn virgin_state(&self) -> Vec<f64> {
        vec![0.0; self.thresholds_v.len()]
    }

    /// Commits input `u` (V): updates the play states `z` (V) in place, returns the output (V).
    pub fn step(&self, z: &mut [f64], u: f64) -> f64 {
        let mut acc = 0.0;
        for ((z, &r), &w) in z.iter_mut().zip(&self.thresholds_v).zip(&self.weights) {
            *z = play(*z, u, r);
            acc += w * *z;
        }
        self.w0 * u + acc
    }

    /// Output (V) and its rate (V/s) for input `u` (V) moving at `u_rate` (V/s), from the play
    /// states `z` without changing them; the output is bit-identical to [`PiOperator::step`].
    /// Rate: `(w0 + Σ_{sliding} w_i)·u_rate`.
    pub fn peek(&self, z: &[f64], u: f64, u_rate: f64) -> (f64, f64) {
        let mut acc = 0.0;
        let mut slope = self.w0;
        for ((&z, &r), &w) in z.iter().zip(&self.thresholds_v).zip(&self.weights) {
            let zn = play(z, u, r);
            acc += w * zn;
            if slides(zn, u, r, u_rate) {
                slope += w;
            }
        }
        (self.w0 * u + acc, slope * u_rate)
    }

    /// The exact inverse PI operator (Kuhnen's closed form), again a PI operator on the output
    /// (V): `w0' = 1/w0`, `r'_i = w0·r_i + Σ_{j≤i} w_j (r_i − r_j)`,
    /// `w'_i = −w_i / ((w0 + Σ_{j≤i} w_j)(w0 + Σ_{j<i} w_j))`; virgin states map to virgin states.
    pub fn inverse(&self) -> PiOperator {
        let mut thresholds_v = Vec::with_capacity(self.thresholds_v.len());
        let mut weights = Vec::with_capacity(self.weights.len());
        let mut before = self.w0;
        for (i, (&ri, &wi)) in self.thresholds_v.iter().zip(&self.weights).enumerate() {
            let spread: f64 = self.thresholds_v[..i]
                .iter()
                .zip(&self.weights[..i])
                .map(|(&rj, &wj)| wj * (ri - rj))
                .sum();
            let after = before + wi;
            thresholds_v.push(self.w0 * ri + spread);
            weights.push(-wi / (after * before));
            before = after;
        }
        PiOperator {
            w0: 1.0 / self.w0,
            thresholds_v,
            weights,
        }
    }
}

/// The static asymmetric gain `g(v) = v·(k0 + (1 − k0)·|v|/U_ref)` (v, g in V): slope k0 at 0 V
/// (low-field d33), `g(±U_ref) = ±U_ref` (high-field d33 at the reference voltage). Because |v|
/// enters, the −500 V end of the MFC range stays near the low-field slope while +1500 V (for
/// U_ref = 750 V) is amplified beyond the reference: the response is asymmetric in voltage.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StaticGain {
    k0: f64,
    one_minus_k0: f64,
    reference_voltage_v: f64,
}

impl StaticGain {
    /// The gain for `low_field_gain_ratio` k0 in (0.5, 1] and `reference_voltage_v` U_ref in
    /// (0, 1500] V; k0 = 1 is the exact identity.
    pub fn new(
        low_field_gain_ratio: f64,
        reference_voltage_v: f64,
    ) -> Result<Self, HysteresisError> {
        check_range(
            FIELD_GAIN_RATIO,
            low_field_gain_ratio,
            0.5,
            true,
            1.0,
            "0.5 < k0 ≤ 1 (dimensionless)",
        )?;
        check_range(
            FIELD_REFERENCE,
            reference_voltage_v,
            0.0,
            true,
            1500.0,
            "0 < U_ref ≤ 1500 V",
        )?;
        // Exact (Sterbenz) because k0 ∈ (0.5, 1], so k0 + (1 − k0) == 1 and g(U_ref) == U_ref.
        let one_minus_k0 = 1.0 - low_field_gain_ratio;
        Ok(Self {
            k0: low_field_gain_ratio,
            one_minus_k0,
            reference_voltage_v,
        })
    }

    /// Whether this gain is the exact identity (k0 = 1).
    pub fn is_identity(&self) -> bool {
        self.one_minus_k0 == 0.0
    }

    /// `g(v)`, V, for `v` in V.
    pub fn apply(&self, v: f64) -> f64 {
        if self.is_identity() {
            return v;
        }
        v * (self.k0 + self.one_minus_k0 * (v.abs() / self.reference_voltage_v))
    }

    /// The slope `g'(v) = k0 + 2(1 − k0)|v|/U_ref` (dimensionless) at `v` (V); always ≥ k0 > 0.
    pub fn derivative(&self, v: f64) -> f64 {
        if self.is_identity() {
            return 1.0;
        }
        self.k0 + 2.0 * self.one_minus_k0 * (v.abs() / self.reference_voltage_v)
    }

    /// The inverse `g⁻¹(y)`, V, for `y` in V, by the cancellation-free root
    /// `v = 2y / (k0 + sqrt(k0² + 4(1 − k0)|y|/U_ref))`.
    pub fn inverse(&self, y: f64) -> f64 {
        if self.is_identity() {
            return y;
        }
        let disc =
            self.k0 * self.k0 + 4.0 * self.one_minus_k0 * (y.abs() / self.reference_voltage_v);
        2.0 * y / (self.k0 + disc.sqrt())
    }
}

/// The thresholds r_i = (i − 0.5)/n · U_ref/2, V, i = 1..n.
fn thresholds(operators: usize, reference_voltage_v: f64) -> Vec<f64> {
    let n = operators as f64;
    (1..=operators)
        .map(|i| (i as f64 - 0.5) / n * reference_voltage_v / 2.0)
        .collect()
}

/// The operator with equal weights c/n and `w0 = 1 − Σ w_i (U − r_i)/U` (top of the loop = U).
fn shaped(thresholds_v: &[f64], c: f64, u_ref: f64) -> PiOperator {
    let w = c / thresholds_v.len() as f64;
    let top: f64 = thresholds_v.iter().map(|r| w * (u_ref - r)).sum();
    let weights = vec![w; thresholds_v.len()];
    PiOperator {
        w0: (u_ref - top) / u_ref,
        thresholds_v: thresholds_v.to_vec(),
        weights,
    }
}

/// One traced periodic loop: width / output at U, and the top value of P alone (both V-free).
struct LoopTrace {
    fraction: f64,
    top_p_v: f64,
}

/// Traces `g(P[u])` for 0 → U → 0 twice (`samples` points per branch) and measures the second
/// cycle: the largest descending-minus-ascending width over u ∈ [0, U], divided by the output at U.
fn trace_loop(op: &PiOperator, gain: &StaticGain, u_ref: f64, samples: usize) -> LoopTrace {
    let mut z = op.virgin_state();
    let at = |k: usize| u_ref * k as f64 / samples as f64;
    for k in (1..=samples).chain((0..samples).rev()) {
        op.step(&mut z, at(k));
    }
    let mut ascending = Vec::with_capacity(samples + 1);
    let mut top_p_v = 0.0;
    for k in 0..=samples {
        top_p_v = op.step(&mut z, at(k));
        ascending.push(gain.apply(top_p_v));
    }
    let top_y = gain.apply(top_p_v);
    let mut width = 0.0_f64;
    for (k, &up) in ascending.iter().enumerate().rev() {
        width = width.max(gain.apply(op.step(&mut z, at(k))) - up);
    }
    LoopTrace {
        fraction: width / top_y,
        top_p_v,
    }
}

/// The calibrated PI operator of `operators` plays (1..=64) whose periodic loop 0 → U_ref → 0 of
/// `g(P[u])` has width/output(U_ref) = `loop_width_fraction` (0 ≤ f ≤ 0.4) and output U_ref at
/// U_ref (V). Errors if the fraction needs w0 ≤ 0 for this operator count.
pub fn calibrate(
    operators: usize,
    loop_width_fraction: f64,
    reference_voltage_v: f64,
    gain: &StaticGain,
) -> Result<PiOperator, HysteresisError> {
    check_count(FIELD_OPERATORS, operators, 1, 64)?;
    check_range(
        FIELD_FRACTION,
        loop_width_fraction,
        0.0,
        false,
        0.4,
        "0 ≤ f ≤ 0.4 (of the output at U_ref)",
    )?;
    check_range(
        FIELD_REFERENCE,
        reference_voltage_v,
        0.0,
        true,
        1500.0,
        "0 < U_ref ≤ 1500 V",
    )?;
    let u_ref = reference_voltage_v;
    let r = thresholds(operators, u_ref);
    if loop_width_fraction == 0.0 {
        let weights = vec![0.0; operators];
        return Ok(PiOperator {
            w0: 1.0,
            thresholds_v: r,
            weights,
        });
    }
    let samples = CALIBRATION_SAMPLES_PER_BRANCH;
    let mean_arm: f64 = r.iter().map(|ri| (u_ref - ri) / u_ref).sum::<f64>() / operators as f64;
    let c_max = 1.0 / mean_arm;
    let mut limit = shaped(&r, c_max, u_ref);
    limit.w0 = 0.0;
    let max_fraction = trace_loop(&limit, gain, u_ref, samples).fraction;
    let unreachable = HysteresisError::LoopWidthUnreachable {
        value: loop_width_fraction,
        operators,
        max_fraction,
    };
    if loop_width_fraction >= max_fraction || max_fraction.is_nan() {
        return Err(unreachable);
    }
    // Illinois (modified regula falsi) on h(c) = fraction(c) − f over the bracket [0, c_max].
    let h = |c: f64| {
        trace_loop(&shaped(&r, c, u_ref), gain, u_ref, samples).fraction - loop_width_fraction
    };
    let (mut lo, mut h_lo, mut hi, mut h_hi) = (
        0.0,
        -loop_width_fraction,
        c_max,
        max_fraction - loop_width_fraction,
    );
    let mut c = 0.5 * c_max;
    let mut side = 0_i8;
    for _ in 0..200 {
        c = (lo * h_hi - hi * h_lo) / (h_hi - h_lo);
        if !(c > lo && c < hi) {
            c = 0.5 * (lo + hi);
        }
        let hc = h(c);
        if hc.abs() <= 1e-14 || hi - lo <= 1e-15 * c_max {
            break;
        }
        if hc > 0.0 {
            (hi, h_hi) = (c, hc);
            if side == 1 {
                h_lo *= 0.5;
            }
            side = 1;
        } else {
            (lo, h_lo) = (c, hc);
            if side == -1 {
                h_hi *= 0.5;
            }
            side = -1;
        }
    }
    let mut op = shaped(&r, c, u_ref);
    let scale = u_ref / trace_loop(&op, gain, u_ref, samples).top_p_v;
    op.w0 *= scale;
    op.weights.iter_mut().for_each(|w| *w *= scale);
    if op.w0 > 0.0 && op.w0.is_finite() && scale.is_finite() {
        Ok(op)
    } else {
        Err(unreachable)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gain() -> StaticGain {
        StaticGain::new(0.87, 750.0).expect("valid gain")
    }

    /// Drives the operator along a fine ramp from `from` to `to` (V); returns the last output.
    fn ramp(op: &PiOperator, z: &mut [f64], from: f64, to: f64) -> f64 {
        let mut y = op.step(z, from);
        for k in 1..=200 {
            y = op.step(z, from + (to - from) * k as f64 / 200.0);
        }
        y
    }

    #[test]
    fn return_point_memory_and_wiping_out() {
        let op = calibrate(16, 0.2, 750.0, &gain()).expect("calibrates");
        let mut z = op.virgin_state();
        ramp(&op, &mut z, 0.0, 600.0);
        let first_200 = ramp(&op, &mut z, 600.0, 200.0);
        let up_500 = ramp(&op, &mut z, 200.0, 500.0);
        let again_200 = ramp(&op, &mut z, 500.0, 200.0);
        assert!(
            (again_200 - first_200).abs() <= 1e-12 * first_200.abs(),
            "{again_200} vs {first_200}"
        );
        let down_500 = ramp(&op, &mut z, 200.0, 500.0);
        assert!(
            (up_500 - down_500).abs() < 1e-12 * up_500.abs(),
            "minor loop repeats"
        );
        ramp(&op, &mut z, 500.0, 700.0);
        let mut fresh = op.virgin_state();
        let direct_700 = ramp(&op, &mut fresh, 0.0, 700.0);
        let wiped_700 = op.step(&mut z, 700.0);
        assert!(
            (wiped_700 - direct_700).abs() <= 1e-12 * direct_700,
            "{wiped_700} vs {direct_700}"
        );
        // There is hysteresis at all: descending at 200 V lies above the virgin curve at 200 V.
        let mut virgin = op.virgin_state();
        assert!(first_200 - ramp(&op, &mut virgin, 0.0, 200.0) > 10.0);
    }

    #[test]
    fn gain_reference_slope_and_inverse() {
        let g = gain();
        assert_eq!(g.apply(750.0), 750.0);
        assert_eq!(g.apply(-750.0), -750.0);
        assert_eq!(g.derivative(0.0), 0.87);
        assert!(
            (g.apply(1500.0) - 1500.0 * 1.13).abs() < 1e-9,
            "asymmetric above U_ref"
        );
        for k in 0..=2000 {
            let v = -500.0 + k as f64;
            let back = g.inverse(g.apply(v));
            assert!(
                (back - v).abs() <= 1e-12 * v.abs().max(1.0),
                "{v} -> {back}"
            );
            assert!(g.derivative(v) > 0.0);
        }
        let id = StaticGain::new(1.0, 750.0).expect("valid");
        assert!(id.is_identity());
        assert_eq!(id.apply(-123.456), -123.456);
        assert_eq!(id.inverse(987.5), 987.5);
    }

    #[test]
    fn inverse_slopes_are_reciprocal_and_zero_width_is_identity() {
        let op = calibrate(8, 0.1, 750.0, &gain()).expect("calibrates");
        let inv = op.inverse();
        assert!((inv.linear_weight() * op.linear_weight() - 1.0).abs() < 1e-15);
        let (mut z, mut zi) = (op.virgin_state(), inv.virgin_state());
        for &(u, rate) in &[(300.0, 1.0), (100.0, -1.0), (650.0, 1.0), (-200.0, -1.0)] {
            let y = op.step(&mut z, u);
            let back = inv.step(&mut zi, y);
            assert!((back - u).abs() < 1e-12 * 750.0, "{back} vs {u}");
            let (_, dy) = op.peek(&z, u + 1e-3 * rate, rate);
            let (_, du) = inv.peek(&zi, y + 1e-3 * dy, dy);
            assert!((du - rate).abs() < 1e-12, "slopes reciprocal: {du}");
        }
        let zero = calibrate(8, 0.0, 750.0, &gain()).expect("calibrates");
        assert_eq!(zero.linear_weight(), 1.0);
        assert!(zero.weights().iter().all(|&w| w == 0.0));
        assert_eq!(zero.thresholds_v().len(), 8);
        assert!((zero.thresholds_v()[0] - 0.5 / 8.0 * 375.0).abs() < 1e-12);
    }

    #[test]
    fn too_wide_loop_is_an_error_naming_the_field() {
        let err = calibrate(16, 0.4, 750.0, &gain()).expect_err("w0 would be negative");
        let msg = err.to_string();
        assert!(
            msg.contains("hysteresis.loop_width_fraction") && msg.contains("0.4"),
            "{msg}"
        );
        assert!(calibrate(0, 0.1, 750.0, &gain()).is_err());
        assert!(calibrate(65, 0.1, 750.0, &gain()).is_err());
        // A single play (r = U/4) can reach 0.4.
        assert!(calibrate(1, 0.4, 750.0, &gain()).is_ok());
    }
}
