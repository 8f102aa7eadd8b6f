//! Morris screening: the elementary effects of each factor on each output along the design's
//! trajectories (one step moves one factor by Δ of its unit range), summarised as μ* (the mean
//! absolute effect: does the factor matter?), μ and σ (does it act nonlinearly or through
//! others?). Effects are per unit range of the factor, in the output's unit.

use super::design::Plan;

/// The screening of one factor on one output.
#[derive(Clone, Debug, PartialEq)]
pub struct MorrisEffect {
    /// Factor index (in the study's order).
    pub factor: usize,
    /// Output index (in [`super::OUTPUTS`] order).
    pub output: usize,
    /// Mean absolute elementary effect, output unit per unit range.
    pub mu_star: f64,
    /// Mean elementary effect.
    pub mu: f64,
    /// Standard deviation of the elementary effects (n − 1).
    pub sigma: f64,
    /// Effects that could be computed (both ends of the step finite).
    pub effects: usize,
}

/// The effects of `k` factors on every output from the trajectories of `plan` (k + 1 points
/// each) and the outputs `y[i][o]` of its points.
pub fn screen(plan: &Plan, k: usize, y: &[Vec<f64>]) -> Vec<MorrisEffect> {
    let Some(unit) = &plan.unit else {
        return Vec::new();
    };
    let outputs = y.first().map_or(0, Vec::len);
    let mut effects: Vec<Vec<Vec<f64>>> = vec![vec![Vec::new(); outputs]; k];
    for t in 0..unit.len() / (k + 1) {
        for s in 1..=k {
            let (a, b) = (t * (k + 1) + s - 1, t * (k + 1) + s);
            let Some(j) = (0..k).find(|&j| unit[a][j] != unit[b][j]) else {
                continue;
            };
            let du = unit[b][j] - unit[a][j];
            for o in 0..outputs {
                let e = (y[b][o] - y[a][o]) / du;
                if e.is_finite() {
                    effects[j][o].push(e);
                }
            }
        }
    }
    let mut out = Vec::new();
    for (j, per_output) in effects.iter().enumerate() {
        for (o, e) in per_output.iter().enumerate() {
            let n = e.len() as f64;
            let mu = e.iter().sum::<f64>() / n;
            let mu_star = e.iter().map(|v| v.abs()).sum::<f64>() / n;
            let sigma = if e.len() > 1 {
                (e.iter().map(|v| (v - mu).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
            } else {
                f64::NAN
            };
            out.push(MorrisEffect {
                factor: j,
                output: o,
                mu_star,
                mu,
                sigma,
                effects: e.len(),
            });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::design::{Design, plan};
    use crate::study::factor::{Factor, Level};

    #[test]
    fn a_factor_without_effect_has_mu_star_zero_and_a_linear_one_its_slope() {
        let f = vec![
            Factor::parse("a.x=0:1").expect("f"),
            Factor::parse("a.y=0:1").expect("f"),
        ];
        let p = plan(&f, Design::Morris { r: 6, levels: 4 }, 11).expect("plan");
        // y = 3 x (y has no effect), in the unit range.
        let y: Vec<Vec<f64>> = p
            .levels
            .iter()
            .map(|l| match l[0] {
                Level::Number(x) => vec![3.0 * x],
                _ => vec![f64::NAN],
            })
            .collect();
        let e = screen(&p, 2, &y);
        assert!((e[0].mu_star - 3.0).abs() < 1e-9 && e[0].sigma.abs() < 1e-9);
        assert_eq!(e[1].mu_star, 0.0);
        assert_eq!(e[0].effects, 6);
    }

    #[test]
    fn mu_star_is_the_mean_of_the_absolute_effects_not_of_the_signed_ones() {
        // y = (x − ½)²·4: the elementary effects of x are negative below ½ and positive above,
        // so their signed mean μ nearly cancels while μ* (mean |EE|) does not.
        let f = vec![
            Factor::parse("a.x=0:1").expect("f"),
            Factor::parse("a.y=0:1").expect("f"),
        ];
        let p = plan(&f, Design::Morris { r: 20, levels: 4 }, 3).expect("plan");
        let y: Vec<Vec<f64>> = p
            .levels
            .iter()
            .map(|l| match l[0] {
                Level::Number(x) => vec![4.0 * (x - 0.5).powi(2)],
                _ => vec![f64::NAN],
            })
            .collect();
        let e = screen(&p, 2, &y);
        let unit = p.unit.as_ref().expect("unit points");
        // The same statistic computed here by hand from the trajectories.
        let mut effects = Vec::new();
        for t in 0..unit.len() / 3 {
            for s in 1..=2 {
                let (a, b) = (t * 3 + s - 1, t * 3 + s);
                if unit[a][0] != unit[b][0] {
                    effects.push((y[b][0] - y[a][0]) / (unit[b][0] - unit[a][0]));
                }
            }
        }
        let mean_abs = effects.iter().map(|v: &f64| v.abs()).sum::<f64>() / effects.len() as f64;
        let mean = effects.iter().sum::<f64>() / effects.len() as f64;
        assert!(effects.iter().any(|v| *v < 0.0) && effects.iter().any(|v| *v > 0.0));
        assert!((e[0].mu_star - mean_abs).abs() < 1e-12, "{:?}", e[0]);
        assert!((e[0].mu - mean).abs() < 1e-12);
        assert!(e[0].mu_star > e[0].mu.abs() + 0.1, "{:?}", e[0]);
    }
}
