//! The extra-insensitive shapers (Singhose, Seering & Singer): EI with one hump, and the two-
//! and three-hump EI. Each is defined by its constraints on the residual V(ω) (normalised to
//! the design frequency ω = 1): the amplitudes sum to 1; V = V_tol with dV/dω = 0 at each hump;
//! V = 0 at each zero. One hump: the hump at the design frequency, a zero either side. Two
//! humps: a zero at the design frequency, a hump either side, a zero beyond each. Three humps:
//! one at the design frequency, one either side, zeros between and beyond. Undamped they have
//! closed forms (used as the start); damped, Newton's method solves the constraints, carried
//! from ζ = 0 to the mode's ζ in small steps.

use nalgebra::{DMatrix, DVector};

use super::residual::residual_and_derivative;
use crate::excitation::Impulse;

/// Why a hump shaper could not be found.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum HumpError {
    /// Newton's method did not meet the constraints.
    #[error(
        "no {humps}-hump extra-insensitive shaper found for ζ = {zeta} and V_tol = {tolerance} (the constraints have no solution near the undamped one; try a smaller ζ or zvd)"
    )]
    NoSolution {
        /// Number of humps.
        humps: usize,
        /// Damping ratio.
        zeta: f64,
        /// Vibration tolerance.
        tolerance: f64,
    },
}

/// What a hump shaper's constraints hold: which features sit at the design frequency, how
/// many free humps and zeros there are.
#[derive(Clone, Copy, Debug)]
struct Shape {
    impulses: usize,
    hump_at_design: bool,
    zero_at_design: bool,
    free_humps: usize,
    free_zeros: usize,
}

impl Shape {
    fn of(humps: usize) -> Self {
        match humps {
            1 => Self {
                impulses: 3,
                hump_at_design: true,
                zero_at_design: false,
                free_humps: 0,
                free_zeros: 2,
            },
            2 => Self {
                impulses: 4,
                hump_at_design: false,
                zero_at_design: true,
                free_humps: 2,
                free_zeros: 2,
            },
            _ => Self {
                impulses: 5,
                hump_at_design: true,
                zero_at_design: false,
                free_humps: 2,
                free_zeros: 4,
            },
        }
    }

    fn unknowns(&self) -> usize {
        2 * self.impulses - 1 + self.free_humps + self.free_zeros
    }
}

/// The solved shaper with the frequencies (over the design frequency) of its humps and zeros.
#[derive(Clone, Debug, PartialEq)]
pub struct HumpShaper {
    /// The impulses, times in s.
    pub impulses: Vec<Impulse>,
    /// Frequency ratios of the humps (V = V_tol, a local maximum), ascending.
    pub hump_ratios: Vec<f64>,
    /// Frequency ratios of the zeros (V = 0), ascending.
    pub zero_ratios: Vec<f64>,
}

fn impulses_of(x: &[f64], shape: &Shape) -> Vec<Impulse> {
    let n = shape.impulses;
    (0..n)
        .map(|i| Impulse {
            amplitude: x[i],
            time_s: if i == 0 { 0.0 } else { x[n + i - 1] },
        })
        .collect()
}

/// The constraints' residuals at unknowns `x` (amplitudes, times 2…N, free humps, free zeros).
fn constraints(x: &[f64], shape: &Shape, zeta: f64, tolerance: f64) -> Vec<f64> {
    let imp = impulses_of(x, shape);
    let mut out = Vec::with_capacity(shape.unknowns());
    out.push(imp.iter().map(|i| i.amplitude).sum::<f64>() - 1.0);
    let hump = |w: f64, out: &mut Vec<f64>| {
        let (c, dc) = residual_and_derivative(&imp, w, zeta);
        out.push(c.norm_sqr() - tolerance * tolerance);
        out.push((c.conj() * dc).re);
    };
    let zero = |w: f64, out: &mut Vec<f64>| {
        let (c, _) = residual_and_derivative(&imp, w, zeta);
        out.push(c.re);
        out.push(c.im);
    };
    if shape.hump_at_design {
        hump(1.0, &mut out);
    }
    if shape.zero_at_design {
        zero(1.0, &mut out);
    }
    let base = 2 * shape.impulses - 1;
    for k in 0..shape.free_humps {
        hump(x[base + k], &mut out);
    }
    for k in 0..shape.free_zeros {
        zero(x[base + shape.free_humps + k], &mut out);
    }
    out
}

/// The undamped closed forms at ω = 1 (half period π), with their humps and zeros.
fn undamped_start(humps: usize, v: f64) -> Vec<f64> {
    use std::f64::consts::PI;
    let times = |n: usize| (1..n).map(|i| i as f64 * PI).collect::<Vec<_>>();
    match humps {
        1 => {
            let a = [(1.0 + v) / 4.0, (1.0 - v) / 2.0, (1.0 + v) / 4.0];
            let theta = (-(1.0 - v) / (1.0 + v)).acos();
            let mut x = a.to_vec();
            x.extend(times(3));
            x.extend([theta / PI, (2.0 * PI - theta) / PI]);
            x
        }
        2 => {
            let xx = (v * v * ((1.0 - v * v).sqrt() + 1.0)).cbrt();
            let a1 = (3.0 * xx * xx + 2.0 * xx + 3.0 * v * v) / (16.0 * xx);
            let a2 = 0.5 - a1;
            // V = |2c(4a₁c² − 3a₁ + a₂)| with c = cos(ωπ/2): zeros and humps in closed form.
            let ratio = |c: f64| 2.0 * c.acos() / PI;
            let cz = ((3.0 * a1 - a2) / (4.0 * a1)).sqrt();
            let ch = ((3.0 * a1 - a2) / (12.0 * a1)).sqrt();
            let mut x = vec![a1, a2, a2, a1];
            x.extend(times(4));
            x.extend([ratio(ch), ratio(-ch), ratio(cz), ratio(-cz)]);
            x
        }
        _ => {
            let a1 = (1.0 + 3.0 * v + 2.0 * (2.0 * v * (v + 1.0)).sqrt()) / 16.0;
            let a2 = (1.0 - v) / 4.0;
            let a3 = 1.0 - 2.0 * (a1 + a2);
            // V = |4a₁c² + 2a₂c + a₃ − 2a₁| with c = cos(ωπ).
            let c_hump = -a2 / (4.0 * a1);
            let disc = (4.0 * a2 * a2 - 16.0 * a1 * (a3 - 2.0 * a1)).sqrt();
            let c1 = (-2.0 * a2 - disc) / (8.0 * a1);
            let c2 = (-2.0 * a2 + disc) / (8.0 * a1);
            let lower = |c: f64| c.acos() / PI;
            let upper = |c: f64| 2.0 - c.acos() / PI;
            let mut x = vec![a1, a2, a3, a2, a1];
            x.extend(times(5));
            x.extend([lower(c_hump), upper(c_hump)]);
            let mut zeros = [lower(c1), lower(c2), upper(c1), upper(c2)];
            zeros.sort_by(f64::total_cmp);
            x.extend(zeros);
            x
        }
    }
}

/// Newton's method on the constraints from `x` (a finite-difference Jacobian; steps halved
/// until the residual falls). Returns the solution when the residual is below 1e-13.
fn newton(mut x: Vec<f64>, shape: &Shape, zeta: f64, tolerance: f64) -> Option<Vec<f64>> {
    let norm = |f: &[f64]| f.iter().map(|v| v * v).sum::<f64>().sqrt();
    let mut f = constraints(&x, shape, zeta, tolerance);
    for _ in 0..60 {
        if norm(&f) < 1e-14 {
            return Some(x);
        }
        let n = x.len();
        let mut jac = DMatrix::zeros(n, n);
        for j in 0..n {
            let h = 1e-7 * x[j].abs().max(1.0);
            let mut plus = x.clone();
            plus[j] += h;
            let mut minus = x.clone();
            minus[j] -= h;
            let fp = constraints(&plus, shape, zeta, tolerance);
            let fm = constraints(&minus, shape, zeta, tolerance);
            for i in 0..n {
                jac[(i, j)] = (fp[i] - fm[i]) / (2.0 * h);
            }
        }
        let rhs = DVector::from_iterator(n, f.iter().map(|v| -v));
        let dx = jac.lu().solve(&rhs)?;
        let mut scale = 1.0;
        loop {
            let trial: Vec<f64> = x
                .iter()
                .zip(dx.iter())
                .map(|(a, d)| a + scale * d)
                .collect();
            let ft = constraints(&trial, shape, zeta, tolerance);
            if norm(&ft) < norm(&f) || scale < 1e-4 {
                x = trial;
                f = ft;
                break;
            }
            scale *= 0.5;
        }
    }
    (norm(&f) < 1e-12).then_some(x)
}

/// The `humps`-hump EI shaper (1, 2 or 3) for a mode of undamped natural frequency `f_hz`,
/// damping `zeta` (0 ≤ ζ < 1) and residual tolerance `tolerance` (e.g. 0.05).
pub fn extra_insensitive(
    f_hz: f64,
    zeta: f64,
    tolerance: f64,
    humps: usize,
) -> Result<HumpShaper, HumpError> {
    let humps = humps.clamp(1, 3);
    let shape = Shape::of(humps);
    let fail = HumpError::NoSolution {
        humps,
        zeta,
        tolerance,
    };
    let mut x = undamped_start(humps, tolerance);
    // Continuation in ζ: each solve starts from the last one.
    let steps = (zeta / 0.02).ceil().max(1.0) as usize;
    for k in 1..=steps {
        let z = zeta * k as f64 / steps as f64;
        x = newton(x, &shape, z, tolerance).ok_or_else(|| fail.clone())?;
    }
    let mut impulses = impulses_of(&x, &shape);
    // A valid shaper: positive amplitudes at increasing times.
    let ordered = impulses.windows(2).all(|w| w[1].time_s > w[0].time_s);
    if !ordered || impulses.iter().any(|i| i.amplitude <= 0.0) {
        return Err(fail);
    }
    let omega = std::f64::consts::TAU * f_hz;
    for i in &mut impulses {
        i.time_s /= omega;
    }
    let base = 2 * shape.impulses - 1;
    let mut hump_ratios: Vec<f64> = x[base..base + shape.free_humps].to_vec();
    let mut zero_ratios: Vec<f64> = x[base + shape.free_humps..].to_vec();
    if shape.hump_at_design {
        hump_ratios.push(1.0);
    }
    if shape.zero_at_design {
        zero_ratios.push(1.0);
    }
    hump_ratios.sort_by(f64::total_cmp);
    zero_ratios.sort_by(f64::total_cmp);
    Ok(HumpShaper {
        impulses,
        hump_ratios,
        zero_ratios,
    })
}
