//! Small dense linear least squares (nalgebra's SVD, robust to near-collinear columns) and a
//! Nelder–Mead minimiser: enough for fits with a handful of unknowns.

use nalgebra::{DMatrix, DVector};

/// Collects rows of an over-determined system A·p ≈ b and solves it in the least-squares sense.
#[derive(Clone, Debug)]
pub struct LeastSquares {
    n: usize,
    a: Vec<f64>,
    b: Vec<f64>,
}

impl LeastSquares {
    /// A system with `n` unknowns.
    pub fn new(n: usize) -> Self {
        Self {
            n,
            a: Vec::new(),
            b: Vec::new(),
        }
    }

    /// Adds one row `a·p ≈ b` (`a.len()` must equal the number of unknowns).
    pub fn add_row(&mut self, a: &[f64], b: f64) {
        debug_assert_eq!(a.len(), self.n);
        self.a.extend_from_slice(a);
        self.b.push(b);
    }

    /// The solution and the residual sum of squares; `None` if rank-deficient or under-determined.
    pub fn solve(&self) -> Option<(Vec<f64>, f64)> {
        let (rows, n) = (self.b.len(), self.n);
        if rows < n || n == 0 {
            return None;
        }
        let a = DMatrix::from_row_slice(rows, n, &self.a);
        let b = DVector::from_column_slice(&self.b);
        let svd = a.clone().svd(true, true);
        let largest = svd.singular_values.max();
        if !(largest.is_finite() && largest > 0.0) || svd.singular_values.min() <= 1e-12 * largest {
            return None;
        }
        let x = svd.solve(&b, 0.0).ok()?;
        let rss = (a * &x - b).norm_squared();
        Some((x.iter().copied().collect(), rss))
    }
}

/// Solves the dense n×n system `a·x = b` in place (row-major `a`, solution left in `b`) by
/// Gaussian elimination with partial pivoting; `false` if the matrix is singular. Kept by hand
/// (not nalgebra's LU) because the statics' equilibrium, and so every run's initial state, is
/// recorded bit for bit in the golden runs.
pub fn solve_dense(a: &mut [f64], b: &mut [f64], n: usize) -> bool {
    let scale = a.iter().fold(0.0f64, |s, v| s.max(v.abs()));
    for col in 0..n {
        let Some(piv) =
            (col..n).max_by(|&p, &q| a[p * n + col].abs().total_cmp(&a[q * n + col].abs()))
        else {
            return false;
        };
        if a[piv * n + col].abs() <= 1e-14 * scale || !a[piv * n + col].is_finite() {
            return false;
        }
        if piv != col {
            for k in 0..n {
                a.swap(col * n + k, piv * n + k);
            }
            b.swap(col, piv);
        }
        for r in col + 1..n {
            let f = a[r * n + col] / a[col * n + col];
            for k in col..n {
                a[r * n + k] -= f * a[col * n + k];
            }
            b[r] -= f * b[col];
        }
    }
    for col in (0..n).rev() {
        let mut s = b[col];
        for k in col + 1..n {
            s -= a[col * n + k] * b[k];
        }
        b[col] = s / a[col * n + col];
    }
    true
}

/// Minimises `f` over R^n from `start` with initial steps `step` (Nelder–Mead), for at most
/// `iterations`, or until the simplex's values agree to `relative_spread` of the best.
pub fn nelder_mead(
    f: impl Fn(&[f64]) -> f64,
    start: &[f64],
    step: &[f64],
    iterations: usize,
    relative_spread: f64,
) -> Vec<f64> {
    let n = start.len();
    let mut simplex: Vec<Vec<f64>> = vec![start.to_vec()];
    for i in 0..n {
        let mut p = start.to_vec();
        p[i] += step[i];
        simplex.push(p);
    }
    let eval = |p: &[f64]| {
        let v = f(p);
        if v.is_finite() { v } else { f64::INFINITY }
    };
    let mut values: Vec<f64> = simplex.iter().map(|p| eval(p)).collect();
    for _ in 0..iterations {
        let mut order: Vec<usize> = (0..=n).collect();
        order.sort_by(|&a, &b| values[a].total_cmp(&values[b]));
        simplex = order.iter().map(|&i| simplex[i].clone()).collect();
        values = order.iter().map(|&i| values[i]).collect();
        if (values[n] - values[0]).abs() <= relative_spread * values[0].abs().max(1e-300) {
            break;
        }
        let centroid: Vec<f64> = (0..n)
            .map(|k| simplex[..n].iter().map(|p| p[k]).sum::<f64>() / n as f64)
            .collect();
        let along = |t: f64| -> Vec<f64> {
            (0..n)
                .map(|k| centroid[k] + t * (simplex[n][k] - centroid[k]))
                .collect()
        };
        let reflected = along(-1.0);
        let fr = eval(&reflected);
        if fr < values[0] {
            let expanded = along(-2.0);
            let fe = eval(&expanded);
            if fe < fr {
                simplex[n] = expanded;
                values[n] = fe;
            } else {
                simplex[n] = reflected;
                values[n] = fr;
            }
        } else if fr < values[n - 1] {
            simplex[n] = reflected;
            values[n] = fr;
        } else {
            let contracted = if fr < values[n] {
                along(-0.5)
            } else {
                along(0.5)
            };
            let fc = eval(&contracted);
            if fc < values[n].min(fr) {
                simplex[n] = contracted;
                values[n] = fc;
            } else {
                for i in 1..=n {
                    let best = simplex[0].clone();
                    for k in 0..n {
                        simplex[i][k] = best[k] + 0.5 * (simplex[i][k] - best[k]);
                    }
                    values[i] = eval(&simplex[i]);
                }
            }
        }
    }
    let best = (0..=n)
        .min_by(|&a, &b| values[a].total_cmp(&values[b]))
        .unwrap_or(0);
    simplex[best].clone()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn least_squares_recovers_a_line_and_reports_its_residual() {
        let mut ls = LeastSquares::new(2);
        for i in 0..10 {
            let x = i as f64;
            ls.add_row(
                &[1.0, x],
                3.0 + 2.0 * x + if i % 2 == 0 { 0.1 } else { -0.1 },
            );
        }
        let (p, rss) = ls.solve().expect("solvable");
        assert!(
            (p[0] - 3.0).abs() < 0.05 && (p[1] - 2.0).abs() < 0.01,
            "{p:?}"
        );
        assert!((rss - 0.1).abs() < 0.02, "{rss}");
    }

    #[test]
    fn nelder_mead_finds_the_rosenbrock_minimum() {
        let f = |p: &[f64]| (1.0 - p[0]).powi(2) + 100.0 * (p[1] - p[0] * p[0]).powi(2);
        let p = nelder_mead(f, &[-1.2, 1.0], &[0.5, 0.5], 2000, 1e-15);
        assert!(
            (p[0] - 1.0).abs() < 1e-4 && (p[1] - 1.0).abs() < 1e-4,
            "{p:?}"
        );
    }
}
