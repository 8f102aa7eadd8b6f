//! The linear loop: a plant as state space (voltage → flap angle, °/V), the controller's
//! transfer function, the loop's gain and phase margins and bandwidth from its frequency
//! response, the closed loop as state space with its poles and exact (zero-order-hold) step
//! response, python-control's `step_info` figures, and tuning for a phase margin.

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

use super::pid::PidGains;

/// A single-input single-output state-space model ẋ = A·x + B·u, y = C·x + D·u.
#[derive(Clone, Debug, PartialEq)]
pub struct StateSpace {
    /// A, n × n.
    pub a: DMatrix<f64>,
    /// B, n.
    pub b: DVector<f64>,
    /// C, n (a row).
    pub c: DVector<f64>,
    /// D.
    pub d: f64,
}

impl StateSpace {
    /// G(s) = C·(sI − A)⁻¹·B + D at complex `s` (None if sI − A is singular).
    pub fn response(&self, s: Complex64) -> Option<Complex64> {
        let n = self.a.nrows();
        let m = DMatrix::from_fn(n, n, |i, j| {
            let diag = if i == j { s } else { Complex64::new(0.0, 0.0) };
            diag - Complex64::new(self.a[(i, j)], 0.0)
        });
        let b = self.b.map(|v| Complex64::new(v, 0.0));
        let x = m.lu().solve(&b)?;
        Some(
            self.c
                .iter()
                .zip(x.iter())
                .map(|(c, x)| Complex64::new(*c, 0.0) * x)
                .sum::<Complex64>()
                + self.d,
        )
    }

    /// The static gain G(0).
    pub fn dc_gain(&self) -> Option<f64> {
        self.response(Complex64::new(0.0, 0.0)).map(|g| g.re)
    }

    /// Whether every pole has a negative real part.
    pub fn is_stable(&self) -> bool {
        self.a
            .clone()
            .complex_eigenvalues()
            .iter()
            .all(|p| p.re < 0.0)
    }

    /// The largest real part of the poles, 1/s.
    pub fn spectral_abscissa(&self) -> f64 {
        self.a
            .clone()
            .complex_eigenvalues()
            .iter()
            .map(|p| p.re)
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// The response to a unit step at t = 0 from rest, at `points` instants `dt_s` apart (exact
    /// for a step: the zero-order-hold discretisation by one matrix exponential).
    pub fn step_response(&self, dt_s: f64, points: usize) -> (Vec<f64>, Vec<f64>) {
        let n = self.a.nrows();
        let mut aug = DMatrix::zeros(n + 1, n + 1);
        aug.view_mut((0, 0), (n, n)).copy_from(&(&self.a * dt_s));
        aug.view_mut((0, n), (n, 1)).copy_from(&(&self.b * dt_s));
        let e = aug.exp();
        let phi = e.view((0, 0), (n, n)).into_owned();
        let gamma = e.view((0, n), (n, 1)).column(0).into_owned();
        let mut x = DVector::zeros(n);
        let (mut t, mut y) = (Vec::with_capacity(points), Vec::with_capacity(points));
        for k in 0..points {
            t.push(k as f64 * dt_s);
            y.push(self.c.dot(&x) + self.d);
            x = &phi * &x + &gamma;
        }
        (t, y)
    }
}

impl StateSpace {
    /// The plant behind a first-order Padé approximant of a delay `delay_s` s
    /// ((1 − sτ/2)/(1 + sτ/2) at its input); the plant itself for no delay.
    pub fn with_input_delay(&self, delay_s: f64) -> StateSpace {
        if delay_s <= 0.0 {
            return self.clone();
        }
        let n = self.a.nrows();
        let k = 2.0 / delay_s;
        let mut a = DMatrix::zeros(n + 1, n + 1);
        a.view_mut((0, 0), (n, n)).copy_from(&self.a);
        for i in 0..n {
            a[(i, n)] = 2.0 * self.b[i];
        }
        a[(n, n)] = -k;
        let mut b = DVector::zeros(n + 1);
        for i in 0..n {
            b[i] = -self.b[i];
        }
        b[n] = k;
        let mut c = DVector::zeros(n + 1);
        c.rows_mut(0, n).copy_from(&self.c);
        StateSpace { a, b, c, d: self.d }
    }
}

/// The controller's transfer functions (angles in °): on the error
/// C(s) = K_p + K_i/s + K_d·s/(1 + s·T_f), and on the measurement V(s) = K_v·s/(1 + s·T_f).
pub fn controller(g: &PidGains, s: Complex64) -> (Complex64, Complex64) {
    let tf = g.filter_time_s();
    let filtered = s / (1.0 + s * tf);
    (
        g.kp + g.ki / s + g.kd * filtered,
        g.velocity_gain * filtered,
    )
}

/// The loop's return ratio L(jω) = (C + V)·P·e^(−jω·τ) with τ the loop's delay (the sensor's
/// and half a sample for the hold), at `frequency_hz`.
pub fn loop_gain(
    plant: &StateSpace,
    g: &PidGains,
    delay_s: f64,
    frequency_hz: f64,
) -> Option<Complex64> {
    let w = std::f64::consts::TAU * frequency_hz;
    let s = Complex64::new(0.0, w);
    let (c, v) = controller(g, s);
    Some((c + v) * plant.response(s)? * Complex64::from_polar(1.0, -w * delay_s))
}

/// Gain and phase margins (as python-control's `stability_margins`: the gain margin as a ratio
/// at the phase crossover, the phase margin in degrees at the gain crossover) and the
/// closed loop's −3 dB bandwidth.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Margins {
    /// Gain margin 1/|L| where ∠L = −180° (the smallest over every such frequency; infinite
    /// if none).
    pub gain_margin: f64,
    /// Phase margin 180° + ∠L where |L| = 1 (the smallest in magnitude over every such
    /// frequency; None if |L| never crosses 1).
    pub phase_margin_deg: Option<f64>,
    /// Frequency of the gain crossover, Hz.
    pub gain_crossover_hz: Option<f64>,
    /// Frequency of the phase crossover, Hz.
    pub phase_crossover_hz: Option<f64>,
    /// −3 dB bandwidth of the setpoint → angle closed loop, Hz.
    pub bandwidth_hz: Option<f64>,
}

/// Frequencies scanned for crossings, Hz (log-spaced), before each is refined by bisection.
const SCAN: (f64, f64, usize) = (1e-3, 200.0, 800);

fn scan() -> impl Iterator<Item = f64> {
    let (lo, hi, n) = SCAN;
    (0..n).map(move |k| lo * (hi / lo).powf(k as f64 / (n - 1) as f64))
}

fn bisect(mut a: f64, mut b: f64, f: impl Fn(f64) -> f64) -> f64 {
    let fa = f(a);
    for _ in 0..52 {
        let m = (a * b).sqrt();
        if (f(m) > 0.0) == (fa > 0.0) {
            a = m;
        } else {
            b = m;
        }
    }
    (a * b).sqrt()
}

/// The margins of the loop `plant` with `g` and delay `delay_s` (the plant evaluated once per
/// scanned frequency; each crossing refined by bisection).
pub fn margins(plant: &StateSpace, g: &PidGains, delay_s: f64) -> Option<Margins> {
    let mut m = crossings(plant, g, delay_s)?;
    m.bandwidth_hz = bandwidth_hz(plant, g, delay_s);
    Some(m)
}

/// The margins without the bandwidth.
fn crossings(plant: &StateSpace, g: &PidGains, delay_s: f64) -> Option<Margins> {
    let l = |f: f64| loop_gain(plant, g, delay_s, f);
    let freqs: Vec<f64> = scan().collect();
    let values: Vec<Complex64> = freqs.iter().map(|&f| l(f)).collect::<Option<_>>()?;
    // As python-control's `stability_margins`: the smallest margins over every crossing.
    let mut gain_cross: Option<(f64, f64)> = None;
    let mut phase_cross: Option<(f64, f64)> = None;
    for k in 1..freqs.len() {
        let (a, b) = (values[k - 1], values[k]);
        if (a.norm() - 1.0) * (b.norm() - 1.0) <= 0.0 && a.norm() != b.norm() {
            let f = bisect(freqs[k - 1], freqs[k], |f| {
                l(f).map_or(0.0, |v| v.norm() - 1.0)
            });
            if let Some(v) = l(f) {
                let pm = 180.0 + v.arg().to_degrees();
                let pm = if pm > 180.0 { pm - 360.0 } else { pm };
                if gain_cross.is_none_or(|(_, best)| pm.abs() < best.abs()) {
                    gain_cross = Some((f, pm));
                }
            }
        }
        // ∠L through −180°: Im L changes sign with Re L < 0.
        if a.im * b.im <= 0.0 && a.im != b.im && (a.re < 0.0 || b.re < 0.0) {
            let f = bisect(freqs[k - 1], freqs[k], |f| l(f).map_or(0.0, |v| v.im));
            if let Some(v) = l(f).filter(|v| v.re < 0.0) {
                let gm = 1.0 / v.norm();
                if phase_cross.is_none_or(|(_, best)| gm < best) {
                    phase_cross = Some((f, gm));
                }
            }
        }
    }
    let phase_margin_deg = gain_cross.map(|c| c.1);
    let gain_margin = phase_cross.map_or(f64::INFINITY, |c| c.1);
    let (gain_cross, phase_cross) = (gain_cross.map(|c| c.0), phase_cross.map(|c| c.0));
    Some(Margins {
        gain_margin,
        phase_margin_deg,
        gain_crossover_hz: gain_cross,
        phase_crossover_hz: phase_cross,
        bandwidth_hz: None,
    })
}

/// The −3 dB bandwidth of the closed loop setpoint → angle C·P/(1 + (C + V)·P), Hz.
fn bandwidth_hz(plant: &StateSpace, g: &PidGains, delay_s: f64) -> Option<f64> {
    let t = |f: f64| -> Option<f64> {
        let w = std::f64::consts::TAU * f;
        let s = Complex64::new(0.0, w);
        let (c, v) = controller(g, s);
        let p = plant.response(s)? * Complex64::from_polar(1.0, -w * delay_s);
        Some((c * p / (1.0 + (c + v) * p)).norm())
    };
    let level = t(SCAN.0)? / std::f64::consts::SQRT_2;
    let freqs: Vec<f64> = scan().collect();
    let mut before = t(freqs[0])?;
    for k in 1..freqs.len() {
        let now = t(freqs[k])?;
        if before >= level && now < level {
            return Some(bisect(freqs[k - 1], freqs[k], |f| {
                t(f).map_or(0.0, |v| v - level)
            }));
        }
        before = now;
    }
    None
}

/// The closed loop setpoint → angle as state space: the plant and the controller's states —
/// the integrator and the two derivative filters, each only where its gain is not zero (a
/// state without gain would be a pole at 0 or −1/T_f that nothing sees). No delay: the
/// continuous loop python-control builds with `feedback` (delay the plant with
/// [`StateSpace::with_input_delay`] for one).
pub fn closed_loop(plant: &StateSpace, g: &PidGains) -> StateSpace {
    let n = plant.a.nrows();
    let tf = g.filter_time_s();
    // Controller states: z (∫e), w (error filter), v (measurement filter):
    // ż = e, ẇ = (e − w)/T_f, v̇ = (y − v)/T_f;  K_d·s/(1+sT_f)·e = (K_d/T_f)·(e − w).
    // u = K_p e + K_i z + (K_d/T_f)(e − w) − (K_v/T_f)(y − v),  e = r − y, y = C x.
    let kd = g.kd / tf;
    let kv = g.velocity_gain / tf;
    let (with_z, with_w, with_v) = (g.ki != 0.0, g.kd != 0.0, g.velocity_gain != 0.0);
    let z = n;
    let w = z + usize::from(with_z);
    let v = w + usize::from(with_w);
    let m = v + usize::from(with_v);
    let mut a = DMatrix::zeros(m, m);
    let mut b = DVector::zeros(m);
    // u = ku_r·r + ku_x·x + K_i z − (K_d/T_f) w + (K_v/T_f) v
    let ku_r = g.kp + kd;
    let ku_x = -(g.kp + kd + kv) * &plant.c;
    for i in 0..n {
        for j in 0..n {
            a[(i, j)] = plant.a[(i, j)] + plant.b[i] * ku_x[j];
        }
        if with_z {
            a[(i, z)] = plant.b[i] * g.ki;
        }
        if with_w {
            a[(i, w)] = -plant.b[i] * kd;
        }
        if with_v {
            a[(i, v)] = plant.b[i] * kv;
        }
        b[i] = plant.b[i] * ku_r;
    }
    for j in 0..n {
        if with_z {
            a[(z, j)] = -plant.c[j];
        }
        if with_w {
            a[(w, j)] = -plant.c[j] / tf;
        }
        if with_v {
            a[(v, j)] = plant.c[j] / tf;
        }
    }
    if with_z {
        b[z] = 1.0;
    }
    if with_w {
        a[(w, w)] = -1.0 / tf;
        b[w] = 1.0 / tf;
    }
    if with_v {
        a[(v, v)] = -1.0 / tf;
    }
    let mut c = DVector::zeros(m);
    c.rows_mut(0, n).copy_from(&plant.c);
    StateSpace { a, b, c, d: 0.0 }
}

/// The closed loop's poles, 1/s.
pub fn poles(ss: &StateSpace) -> Vec<Complex64> {
    ss.a.clone().complex_eigenvalues().iter().copied().collect()
}

/// Step-response figures as python-control's `step_info` gives them (threshold 2 %).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct StepInfo {
    /// The final value (the closed loop's static gain), °/°.
    pub final_value: f64,
    /// Overshoot over the final value, %.
    pub overshoot_pct: f64,
    /// Time after which the response stays within 2 % of the final value, s.
    pub settling_time_s: f64,
    /// The peak, and when, s.
    pub peak: f64,
    /// Time of the peak, s.
    pub peak_time_s: f64,
}

/// The figures of a response `y` at times `t` with final value `final_value`.
pub fn step_info(t: &[f64], y: &[f64], final_value: f64) -> StepInfo {
    let (peak_i, peak) =
        y.iter()
            .copied()
            .enumerate()
            .fold(
                (0, 0.0),
                |(bi, b): (usize, f64), (i, v)| {
                    if v.abs() > b.abs() { (i, v) } else { (bi, b) }
                },
            );
    let band = 0.02 * final_value.abs();
    let last_out = y.iter().rposition(|v| (v - final_value).abs() >= band);
    let settling_time_s = match last_out {
        Some(i) if i + 1 < t.len() => t[i + 1],
        Some(_) => f64::INFINITY,
        None => t.first().copied().unwrap_or(0.0),
    };
    StepInfo {
        final_value,
        overshoot_pct: (100.0 * (peak / final_value - 1.0)).max(0.0),
        settling_time_s,
        peak,
        peak_time_s: t.get(peak_i).copied().unwrap_or(0.0),
    }
}

/// The shape a tuning gives the PID about its crossover ω_c: the integral corner at ω_c/5 and
/// the derivative's filter at 10·ω_c (capped by the sampling); the derivative's gain is what
/// makes the phase margin exact.
pub const TUNE_SHAPE: (f64, f64) = (0.2, 10.0);

/// PID gains for `plant` that give the loop (with `delay_s`) exactly the phase margin
/// `phase_margin_deg` at the highest crossover frequency where that is possible with a stable
/// closed loop and a gain margin of at least 2 (6 dB); `max_filter_hz` caps the derivative's
/// filter (a fraction of the sample rate). For each candidate crossover f_c the integral
/// corner is f_c/5, the derivative's gain is solved for the phase, K_p for |L(f_c)| = 1.
/// None if no crossover meets all that.
pub fn tune(
    plant: &StateSpace,
    phase_margin_deg: f64,
    delay_s: f64,
    max_filter_hz: f64,
) -> Option<PidGains> {
    let (fi, ff) = TUNE_SHAPE;
    let tau = std::f64::consts::TAU;
    // kd_rel: K_d in units of K_p/ω_c.
    let shape = |fc: f64, kd_rel: f64| PidGains {
        kp: 1.0,
        ki: tau * fc * fi,
        kd: kd_rel / (tau * fc),
        derivative_filter_hz: (fc * ff).min(max_filter_hz),
        velocity_gain: 0.0,
    };
    let target = -180.0 + phase_margin_deg;
    let phase = |fc: f64, kd_rel: f64| {
        loop_gain(plant, &shape(fc, kd_rel), delay_s, fc).map(|l| l.arg().to_degrees())
    };
    // From the highest candidate down: the first that passes is the tuning.
    let top = 0.5 * max_filter_hz;
    let candidates =
        (0..TUNE_CANDIDATES).map(|k| top * (1e-3f64).powf(k as f64 / (TUNE_CANDIDATES - 1) as f64));
    for fc in candidates {
        let (Some(low), Some(high)) = (phase(fc, 0.0), phase(fc, 20.0)) else {
            continue;
        };
        // The derivative only adds lead: the target must lie between none and the most.
        if !(low <= target && target <= high) {
            continue;
        }
        let (mut a, mut b) = (0.0, 20.0);
        for _ in 0..60 {
            let m = 0.5 * (a + b);
            if phase(fc, m).is_some_and(|p| p < target) {
                a = m;
            } else {
                b = m;
            }
        }
        let s = shape(fc, 0.5 * (a + b));
        let Some(l) = loop_gain(plant, &s, delay_s, fc) else {
            continue;
        };
        let kp = 1.0 / l.norm();
        let gains = PidGains {
            kp,
            ki: kp * s.ki,
            kd: kp * s.kd,
            ..s
        };
        let ok = closed_loop(&plant.with_input_delay(delay_s), &gains).is_stable()
            && crossings(plant, &gains, delay_s).is_some_and(|m| {
                m.gain_margin >= 2.0
                    && m.gain_crossover_hz
                        .is_some_and(|f| (f / fc - 1.0).abs() < 1e-3)
            });
        if ok {
            return Some(gains);
        }
    }
    None
}

/// Crossover frequencies a tuning tries, log-spaced over three decades below its top.
const TUNE_CANDIDATES: usize = 240;
