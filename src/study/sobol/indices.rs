//! The estimators on outputs in Saltelli's layout, standardised as SALib does (the mean and
//! standard deviation of all outputs), with bootstrap confidence half-widths: Z·s over
//! `num_resamples` resamples of the N base points (drawn with replacement by a seeded ChaCha8),
//! Z the standard normal's quantile at ½ + level/2, s the resamples' standard deviation.

use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};

use super::sample::saltelli_rows;

/// Why no indices could be estimated.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SobolError {
    /// The number of outputs fits neither layout for this many inputs.
    #[error(
        "{len} outputs fit no Saltelli sample of {num_vars} inputs: it needs N·{first} (first and total order) or N·{second} (with second order) rows"
    )]
    Layout {
        /// Outputs given.
        len: usize,
        /// Inputs.
        num_vars: usize,
        /// D + 2.
        first: usize,
        /// 2·D + 2.
        second: usize,
    },
    /// An output is not a finite number.
    #[error("output {index} is {value}: every point of a Saltelli sample is needed")]
    NotFinite {
        /// Its row.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// The confidence level is outside (0, 1) or no inputs were given.
    #[error("{0}")]
    Argument(String),
}

/// The indices of every input, with their half-widths at the level asked.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SobolIndices {
    /// First-order indices S1.
    pub s1: Vec<f64>,
    /// Their half-widths.
    pub s1_conf: Vec<f64>,
    /// Total indices ST.
    pub st: Vec<f64>,
    /// Their half-widths.
    pub st_conf: Vec<f64>,
    /// Second-order indices `S2[j][k]` (j < k; NaN elsewhere), with second order.
    pub s2: Option<Vec<Vec<f64>>>,
    /// Their half-widths.
    pub s2_conf: Option<Vec<Vec<f64>>>,
    /// Base points N.
    pub n: usize,
    /// Bootstrap resamples.
    pub num_resamples: usize,
    /// Confidence level of the half-widths.
    pub conf_level: f64,
}

/// The standard normal quantile at `p` (0 < p < 1): Acklam's rational approximation refined by
/// one Halley step on erfc (full double precision).
pub fn normal_quantile(p: f64) -> f64 {
    const A: [f64; 6] = [
        -3.969683028665376e1,
        2.209460984245205e2,
        -2.759285104469687e2,
        1.38357751867269e2,
        -3.066479806614716e1,
        2.506628277459239,
    ];
    const B: [f64; 5] = [
        -5.447609879822406e1,
        1.615858368580409e2,
        -1.556989798598866e2,
        6.680131188771972e1,
        -1.328068155288572e1,
    ];
    const C: [f64; 6] = [
        -7.784894002430293e-3,
        -3.223964580411365e-1,
        -2.400758277161838,
        -2.549732539343734,
        4.374664141464968,
        2.938163982698783,
    ];
    const D: [f64; 4] = [
        7.784695709041462e-3,
        3.224671290700398e-1,
        2.445134137142996,
        3.754408661907416,
    ];
    let low = 0.02425;
    let x = if p < low {
        let q = (-2.0 * p.ln()).sqrt();
        (((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    } else if p <= 1.0 - low {
        let q = p - 0.5;
        let r = q * q;
        (((((A[0] * r + A[1]) * r + A[2]) * r + A[3]) * r + A[4]) * r + A[5]) * q
            / (((((B[0] * r + B[1]) * r + B[2]) * r + B[3]) * r + B[4]) * r + 1.0)
    } else {
        let q = (-2.0 * (1.0 - p).ln()).sqrt();
        -(((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    };
    let e = 0.5 * libm::erfc(-x / std::f64::consts::SQRT_2) - p;
    let u = e * (2.0 * std::f64::consts::PI).sqrt() * (x * x / 2.0).exp();
    x - u / (1.0 + x * u / 2.0)
}

/// The blocks of one base point's outputs: A, AB_j, BA_j (second order), B.
struct Blocks {
    a: Vec<f64>,
    ab: Vec<Vec<f64>>,
    ba: Vec<Vec<f64>>,
    b: Vec<f64>,
}

fn blocks(y: &[f64], d: usize, second: bool) -> Blocks {
    let rows = saltelli_rows(d, second);
    let n = y.len() / rows;
    let at = |i: usize, k: usize| y[i * rows + k];
    Blocks {
        a: (0..n).map(|i| at(i, 0)).collect(),
        ab: (0..d)
            .map(|j| (0..n).map(|i| at(i, 1 + j)).collect())
            .collect(),
        ba: if second {
            (0..d)
                .map(|j| (0..n).map(|i| at(i, 1 + d + j)).collect())
                .collect()
        } else {
            Vec::new()
        },
        b: (0..n).map(|i| at(i, rows - 1)).collect(),
    }
}

fn mean(v: impl Iterator<Item = f64>) -> f64 {
    let (s, n) = v.fold((0.0, 0usize), |(s, n), x| (s + x, n + 1));
    s / n.max(1) as f64
}

/// Var of A and B together (ddof 0), over the base points `idx`.
fn variance(bl: &Blocks, idx: &[usize]) -> f64 {
    let m = mean(
        idx.iter()
            .map(|&i| bl.a[i])
            .chain(idx.iter().map(|&i| bl.b[i])),
    );
    mean(
        idx.iter()
            .map(|&i| (bl.a[i] - m).powi(2))
            .chain(idx.iter().map(|&i| (bl.b[i] - m).powi(2))),
    )
}

fn first(bl: &Blocks, j: usize, idx: &[usize], var: f64) -> f64 {
    mean(idx.iter().map(|&i| bl.b[i] * (bl.ab[j][i] - bl.a[i]))) / var
}

fn total(bl: &Blocks, j: usize, idx: &[usize], var: f64) -> f64 {
    0.5 * mean(idx.iter().map(|&i| (bl.a[i] - bl.ab[j][i]).powi(2))) / var
}

fn second(bl: &Blocks, j: usize, k: usize, idx: &[usize], var: f64) -> f64 {
    let vjk = mean(
        idx.iter()
            .map(|&i| bl.ba[j][i] * bl.ab[k][i] - bl.a[i] * bl.b[i]),
    ) / var;
    vjk - first(bl, j, idx, var) - first(bl, k, idx, var)
}

fn std_dev(v: &[f64]) -> f64 {
    let m = mean(v.iter().copied());
    let n = v.len();
    (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n.saturating_sub(1)).max(1) as f64).sqrt()
}

/// The Sobol indices of outputs `y` (Saltelli's layout for `num_vars` inputs; second order
/// when asked and the length fits it), with half-widths from `num_resamples` bootstrap
/// resamples at `conf_level`, drawn with `seed`.
pub fn sobol_indices(
    y: &[f64],
    num_vars: usize,
    second_order: bool,
    num_resamples: usize,
    conf_level: f64,
    seed: u64,
) -> Result<SobolIndices, SobolError> {
    if num_vars == 0 {
        return Err(SobolError::Argument("num_vars must be at least 1".into()));
    }
    if !(conf_level > 0.0 && conf_level < 1.0) {
        return Err(SobolError::Argument(format!(
            "conf_level = {conf_level}: must be within 0 … 1 (exclusive)"
        )));
    }
    let d = num_vars;
    let rows = saltelli_rows(d, second_order);
    if y.is_empty() || !y.len().is_multiple_of(rows) {
        return Err(SobolError::Layout {
            len: y.len(),
            num_vars: d,
            first: saltelli_rows(d, false),
            second: saltelli_rows(d, true),
        });
    }
    if let Some((index, &value)) = y.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(SobolError::NotFinite { index, value });
    }
    // Standardised as SALib does (its estimators are not shift-invariant).
    let m = mean(y.iter().copied());
    let sd = mean(y.iter().map(|v| (v - m).powi(2)))
        .sqrt()
        .max(f64::MIN_POSITIVE);
    let z: Vec<f64> = y.iter().map(|v| (v - m) / sd).collect();
    let bl = blocks(&z, d, second_order);
    let n = bl.a.len();
    let all: Vec<usize> = (0..n).collect();
    let var = variance(&bl, &all);
    let s1: Vec<f64> = (0..d).map(|j| first(&bl, j, &all, var)).collect();
    let st: Vec<f64> = (0..d).map(|j| total(&bl, j, &all, var)).collect();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let resamples: Vec<Vec<usize>> = (0..num_resamples.max(2))
        .map(|_| {
            (0..n)
                .map(|_| (rng.next_u64() % n as u64) as usize)
                .collect()
        })
        .collect();
    let quantile = normal_quantile(0.5 + conf_level / 2.0);
    let conf = |f: &dyn Fn(&[usize], f64) -> f64| {
        let values: Vec<f64> = resamples.iter().map(|r| f(r, variance(&bl, r))).collect();
        quantile * std_dev(&values)
    };
    let s1_conf = (0..d).map(|j| conf(&|r, v| first(&bl, j, r, v))).collect();
    let st_conf = (0..d).map(|j| conf(&|r, v| total(&bl, j, r, v))).collect();
    let (s2, s2_conf) = if second_order {
        let mut s2 = vec![vec![f64::NAN; d]; d];
        let mut c2 = vec![vec![f64::NAN; d]; d];
        for j in 0..d {
            for k in j + 1..d {
                s2[j][k] = second(&bl, j, k, &all, var);
                c2[j][k] = conf(&|r, v| second(&bl, j, k, r, v));
            }
        }
        (Some(s2), Some(c2))
    } else {
        (None, None)
    };
    Ok(SobolIndices {
        s1,
        s1_conf,
        st,
        st_conf,
        s2,
        s2_conf,
        n,
        num_resamples: num_resamples.max(2),
        conf_level,
    })
}

#[cfg(test)]
mod tests {
    use super::super::sample::saltelli_sample;
    use super::*;

    fn ishigami(x: &[f64]) -> f64 {
        let pi = std::f64::consts::PI;
        let (a, b) = (7.0, 0.1);
        let v: Vec<f64> = x.iter().map(|u| -pi + 2.0 * pi * u).collect();
        v[0].sin() + a * v[1].sin().powi(2) + b * v[2].powi(4) * v[0].sin()
    }

    #[test]
    fn the_ishigami_indices_are_the_exact_ones_within_three_hundredths() {
        let exact_s1 = [0.3139, 0.4424, 0.0];
        let exact_st = [0.5576, 0.4424, 0.2437];
        for second_order in [false, true] {
            let x = saltelli_sample(1024, 3, second_order, 7);
            let y: Vec<f64> = x.iter().map(|r| ishigami(r)).collect();
            let s = sobol_indices(&y, 3, second_order, 100, 0.95, 1).expect("estimates");
            for j in 0..3 {
                assert!((s.s1[j] - exact_s1[j]).abs() < 0.03, "S1[{j}] {}", s.s1[j]);
                assert!((s.st[j] - exact_st[j]).abs() < 0.03, "ST[{j}] {}", s.st[j]);
                assert!(s.s1_conf[j] > 0.0 && s.s1_conf[j] < 0.2);
            }
            if let Some(s2) = s.s2 {
                // Only x1 and x3 interact: S13 = ST1 − S1 = 0.2437.
                assert!((s2[0][2] - 0.2437).abs() < 0.05, "S13 {}", s2[0][2]);
                assert!(s2[0][1].abs() < 0.05 && s2[1][2].abs() < 0.05);
            }
        }
    }

    #[test]
    fn a_length_that_fits_no_layout_is_refused_not_read_as_another_n() {
        let e = sobol_indices(&[1.0; 1023], 3, false, 10, 0.95, 1).expect_err("refused");
        assert!(matches!(e, SobolError::Layout { len: 1023, .. }), "{e}");
        assert!(sobol_indices(&[1.0, f64::NAN, 1.0, 1.0, 1.0], 3, false, 10, 0.95, 1).is_err());
        assert!(sobol_indices(&[1.0; 10], 3, false, 10, 1.0, 1).is_err());
    }

    #[test]
    fn the_normal_quantile_is_exact() {
        assert!((normal_quantile(0.975) - 1.959963984540054).abs() < 1e-12);
        assert!((normal_quantile(0.5)).abs() < 1e-15);
        assert!((normal_quantile(0.001) + 3.090232306167813).abs() < 1e-10);
    }
}
