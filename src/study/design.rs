//! Which points a study runs: the full grid of its factors' levels, a seeded Latin hypercube,
//! a seeded (Owen-scrambled) Sobol sequence — quasi-random sampling, not Sobol indices — or
//! Morris trajectories for elementary-effects screening. Every design is a pure function of the
//! factors and the seed, so every machine and every shard sees the same points.

use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};

use super::factor::{Factor, Level};

/// How the points are chosen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Design {
    /// Every combination of the factors' grid values (the first key varies slowest).
    Grid,
    /// A Latin hypercube of `n` points.
    Lhs {
        /// Points.
        n: usize,
    },
    /// The first `n` points of a scrambled Sobol sequence.
    Sobol {
        /// Points.
        n: usize,
    },
    /// Saltelli's sample for Sobol indices: `n` base points (a power of two), each expanded to
    /// k + 2 rows (2·k + 2 with second order) in SALib's row order.
    Saltelli {
        /// Base points N.
        n: usize,
        /// Whether the rows for the second-order indices are in.
        second_order: bool,
    },
    /// Morris screening: `r` trajectories of k + 1 points on a `levels`-level grid.
    Morris {
        /// Trajectories.
        r: usize,
        /// Grid levels per factor (even; 4 is usual).
        levels: usize,
    },
}

/// A design cannot be made from the factors given.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct DesignError(pub String);

/// Most points of one study.
pub const MAX_POINTS: usize = 10_000_000;

/// Most points of a Sobol sample (the sequence's length).
pub const SOBOL_MAX_POINTS: usize = 1 << 16;

impl Design {
    /// Parses `--sample lhs:N` / `sobol:N` / `saltelli:N` (`saltelli:N:second-order`, as the
    /// manifest records it) or `--method morris:R`.
    pub fn parse(text: &str) -> Result<Self, DesignError> {
        let bad = || {
            DesignError(format!(
                "'{text}': expected lhs:N, sobol:N or saltelli:N (--sample), morris:R (--method)"
            ))
        };
        let (name, n) = text.split_once(':').ok_or_else(bad)?;
        let (n, second_order) = match n.split_once(':') {
            Some((n, "second-order")) if name.trim() == "saltelli" => (n, true),
            Some(_) => return Err(bad()),
            None => (n, false),
        };
        let n: usize = n.trim().parse().map_err(|_| bad())?;
        if !(1..=MAX_POINTS).contains(&n) {
            return Err(DesignError(format!(
                "'{text}': N is outside 1 … {MAX_POINTS}"
            )));
        }
        match name.trim() {
            "lhs" => Ok(Self::Lhs { n }),
            // The Owen-scrambled Sobol sequence of sobol_burley has 2^16 points.
            "sobol" if n > SOBOL_MAX_POINTS => Err(DesignError(format!(
                "'{text}': Sobol sampling takes at most {SOBOL_MAX_POINTS} points (lhs:N takes more)"
            ))),
            "sobol" => Ok(Self::Sobol { n }),
            "saltelli" => {
                saltelli_base_points(n).map_err(|m| DesignError(format!("'{text}': {m}")))?;
                Ok(Self::Saltelli { n, second_order })
            }
            "morris" => Ok(Self::Morris { r: n, levels: 4 }),
            _ => Err(bad()),
        }
    }

    /// A short name with its size, as the manifest records it: "grid", "lhs:20", …
    pub fn label(&self) -> String {
        match self {
            Self::Grid => "grid".into(),
            Self::Lhs { n } => format!("lhs:{n}"),
            Self::Sobol { n } => format!("sobol:{n}"),
            Self::Saltelli {
                n,
                second_order: false,
            } => format!("saltelli:{n}"),
            Self::Saltelli {
                n,
                second_order: true,
            } => format!("saltelli:{n}:second-order"),
            Self::Morris { r, levels } => format!("morris:{r} ({levels} levels)"),
        }
    }
}

/// Checks Saltelli's N: a power of two (the Sobol sequence's balance) within the sequence's
/// 2^16 points; the refusal names the nearest powers of two.
pub fn saltelli_base_points(n: usize) -> Result<usize, String> {
    if n > SOBOL_MAX_POINTS {
        return Err(format!(
            "N = {n}: Saltelli's sample takes at most N = {SOBOL_MAX_POINTS} (2^16) base points"
        ));
    }
    if n < 2 || !n.is_power_of_two() {
        let above = n.max(2).next_power_of_two();
        let below = above / 2;
        let nearest = if n < 2 || below < 2 {
            "2".to_string()
        } else {
            format!("{below} or {above}")
        };
        return Err(format!(
            "N = {n} is not a power of two (the Sobol sequence balances only there): the nearest are {nearest}"
        ));
    }
    Ok(n)
}

/// The points of a design: the level of every factor at every point, and for sampled designs
/// the unit coordinates they came from (Morris needs them for its effects).
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    /// `levels[i][j]`: factor j at point i.
    pub levels: Vec<Vec<Level>>,
    /// `unit[i][j]` in 0…1, for the sampled designs.
    pub unit: Option<Vec<Vec<f64>>>,
}

impl Plan {
    /// Number of points.
    pub fn len(&self) -> usize {
        self.levels.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.levels.is_empty()
    }
}

/// A uniform number in [0, 1) from `rng` (53 random bits).
fn uniform(rng: &mut ChaCha8Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64
}

/// A uniform index below `n`.
fn index_below(rng: &mut ChaCha8Rng, n: usize) -> usize {
    ((uniform(rng) * n as f64) as usize).min(n.saturating_sub(1))
}

/// The points of `design` over `factors`, seeded with `seed`.
pub fn plan(factors: &[Factor], design: Design, seed: u64) -> Result<Plan, DesignError> {
    if factors.is_empty() {
        return Err(DesignError(
            "nothing varies: give at least one --vary KEY=…".into(),
        ));
    }
    let k = factors.len();
    // Refused before any point is made: a Morris design has r·(k + 1) points.
    if let Design::Morris { r, .. } = design
        && r.saturating_mul(k + 1) > MAX_POINTS
    {
        return Err(DesignError(format!(
            "morris:{r} with {k} keys is {} points: at most {MAX_POINTS}",
            r.saturating_mul(k + 1)
        )));
    }
    if let Design::Sobol { n } = design
        && n > SOBOL_MAX_POINTS
    {
        return Err(DesignError(format!(
            "sobol:{n}: Sobol sampling takes at most {SOBOL_MAX_POINTS} points"
        )));
    }
    if let Design::Saltelli { n, second_order } = design {
        if 2 * k > 256 {
            return Err(DesignError(
                "Saltelli's sample takes at most 128 keys (2·k Sobol dimensions of 256)".into(),
            ));
        }
        let rows = super::sobol::saltelli_rows(k, second_order);
        if n.saturating_mul(rows) > MAX_POINTS {
            return Err(DesignError(format!(
                "saltelli:{n} with {k} keys is {} points: at most {MAX_POINTS}",
                n.saturating_mul(rows)
            )));
        }
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let unit: Vec<Vec<f64>> = match design {
        Design::Grid => return grid(factors),
        Design::Lhs { n } => {
            let mut columns: Vec<Vec<f64>> = Vec::with_capacity(k);
            for _ in 0..k {
                let mut strata: Vec<usize> = (0..n).collect();
                for i in (1..n).rev() {
                    strata.swap(i, index_below(&mut rng, i + 1));
                }
                columns.push(
                    strata
                        .iter()
                        .map(|&s| (s as f64 + uniform(&mut rng)) / n as f64)
                        .collect(),
                );
            }
            (0..n)
                .map(|i| columns.iter().map(|c| c[i]).collect())
                .collect()
        }
        Design::Sobol { n } => {
            if k > 256 {
                return Err(DesignError("Sobol sampling takes at most 256 keys".into()));
            }
            let scramble = (seed ^ (seed >> 32)) as u32;
            (0..n)
                .map(|i| {
                    (0..k)
                        .map(|d| f64::from(sobol_burley::sample(i as u32, d as u32, scramble)))
                        .collect()
                })
                .collect()
        }
        Design::Saltelli { n, second_order } => {
            super::sobol::saltelli_sample(n, k, second_order, (seed ^ (seed >> 32)) as u32)
        }
        Design::Morris { r, levels } => morris_trajectories(k, r, levels, &mut rng),
    };
    if unit.len() > MAX_POINTS {
        return Err(DesignError(format!(
            "{} points: at most {MAX_POINTS}",
            unit.len()
        )));
    }
    let levels = unit
        .iter()
        .map(|u| factors.iter().zip(u).map(|(f, &x)| f.at(x)).collect())
        .collect();
    Ok(Plan {
        levels,
        unit: Some(unit),
    })
}

fn grid(factors: &[Factor]) -> Result<Plan, DesignError> {
    let values: Vec<Vec<Level>> = factors
        .iter()
        .map(|f| f.grid().map_err(DesignError))
        .collect::<Result<_, _>>()?;
    let total = values
        .iter()
        .try_fold(1usize, |n, v| n.checked_mul(v.len()))
        .filter(|&n| n <= MAX_POINTS)
        .ok_or_else(|| DesignError(format!("the grid has more than {MAX_POINTS} points")))?;
    let mut levels = Vec::with_capacity(total);
    for mut i in 0..total {
        let mut point = vec![Level::Number(0.0); values.len()];
        for (j, v) in values.iter().enumerate().rev() {
            point[j] = v[i % v.len()].clone();
            i /= v.len();
        }
        levels.push(point);
    }
    Ok(Plan { levels, unit: None })
}

/// Morris (1991) trajectories: from a random start on the `p`-level grid each of the k steps
/// moves one factor (in random order) by Δ = p / (2 (p − 1)), up or down as the grid allows.
fn morris_trajectories(k: usize, r: usize, p: usize, rng: &mut ChaCha8Rng) -> Vec<Vec<f64>> {
    let p = p.max(2);
    let delta_steps = p / 2; // Δ in grid steps: p / (2 (p − 1)) of the unit range
    let step = 1.0 / (p - 1) as f64;
    let mut out = Vec::with_capacity(r * (k + 1));
    for _ in 0..r {
        let mut x: Vec<usize> = (0..k).map(|_| index_below(rng, p)).collect();
        let mut order: Vec<usize> = (0..k).collect();
        for i in (1..k).rev() {
            order.swap(i, index_below(rng, i + 1));
        }
        out.push(x.iter().map(|&g| g as f64 * step).collect());
        for &j in &order {
            let up = x[j] + delta_steps < p;
            let down = x[j] >= delta_steps;
            let go_up = match (up, down) {
                (true, true) => rng.next_u32() & 1 == 0,
                (u, _) => u,
            };
            if go_up {
                x[j] += delta_steps;
            } else {
                x[j] -= delta_steps;
            }
            out.push(x.iter().map(|&g| g as f64 * step).collect());
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn factors() -> Vec<Factor> {
        vec![
            Factor::parse("a.x=0:1:3").expect("f"),
            Factor::parse("a.y=10,20").expect("f"),
        ]
    }

    #[test]
    fn a_grid_has_every_combination_with_the_first_key_slowest() {
        let p = plan(&factors(), Design::Grid, 1).expect("plan");
        assert_eq!(p.len(), 6);
        assert_eq!(p.levels[1], vec![Level::Number(0.0), Level::Number(20.0)]);
        assert_eq!(p.levels[2][0], Level::Number(0.5));
    }

    #[test]
    fn a_latin_hypercube_puts_one_point_in_each_stratum_and_repeats_with_its_seed() {
        let f = vec![
            Factor::parse("a.x=0:1").expect("f"),
            Factor::parse("a.y=0:1").expect("f"),
        ];
        let p = plan(&f, Design::Lhs { n: 8 }, 7).expect("plan");
        let unit = p.unit.clone().expect("unit");
        for j in 0..2 {
            let mut strata: Vec<usize> = unit.iter().map(|u| (u[j] * 8.0) as usize).collect();
            strata.sort_unstable();
            assert_eq!(strata, (0..8).collect::<Vec<_>>());
        }
        assert_eq!(plan(&f, Design::Lhs { n: 8 }, 7).expect("again"), p);
        assert_ne!(plan(&f, Design::Lhs { n: 8 }, 8).expect("other seed"), p);
    }

    #[test]
    fn saltelli_takes_powers_of_two_and_names_the_nearest_otherwise() {
        assert_eq!(
            Design::parse("saltelli:1024").expect("parse"),
            Design::Saltelli {
                n: 1024,
                second_order: false
            }
        );
        let e = Design::parse("saltelli:1000")
            .expect_err("1000")
            .to_string();
        assert!(e.contains("512 or 1024"), "{e}");
        let d = Design::parse("saltelli:8:second-order").expect("second order");
        assert_eq!(Design::parse(&d.label()).expect("label parses"), d);
        let f = factors();
        let p = plan(&f, d, 3).expect("plan");
        assert_eq!(p.len(), 8 * 6);
        // A point's block: A, A with column j from B, B with column j from A, B.
        let u = p.unit.expect("unit");
        assert_eq!(u[1][1], u[0][1]);
        assert_eq!(u[1][0], u[5][0]);
        assert_eq!(u[3][0], u[0][0]);
        assert_eq!(u[3][1], u[5][1]);
    }

    #[test]
    fn morris_steps_move_one_factor_by_delta() {
        let f = vec![
            Factor::parse("a.x=0:1").expect("f"),
            Factor::parse("a.y=0:1").expect("f"),
            Factor::parse("a.z=0:1").expect("f"),
        ];
        let p = plan(&f, Design::Morris { r: 5, levels: 4 }, 3).expect("plan");
        let unit = p.unit.expect("unit");
        assert_eq!(unit.len(), 5 * 4);
        for t in 0..5 {
            let mut moved = Vec::new();
            for s in 1..4 {
                let (a, b) = (&unit[t * 4 + s - 1], &unit[t * 4 + s]);
                let changed: Vec<usize> = (0..3).filter(|&j| a[j] != b[j]).collect();
                assert_eq!(changed.len(), 1);
                assert!(((a[changed[0]] - b[changed[0]]).abs() - 2.0 / 3.0).abs() < 1e-12);
                moved.push(changed[0]);
            }
            moved.sort_unstable();
            assert_eq!(
                moved,
                vec![0, 1, 2],
                "each factor moves once per trajectory"
            );
        }
    }
}
