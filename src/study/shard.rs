//! Which part of a study one process runs: shard K of N (1-based, as job arrays count) takes
//! the points whose index i has i mod N = K − 1 — interleaved, so every shard gets a like mix
//! of cheap and dear points — or K and N from a cluster's environment.

/// Shard K of N.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// This shard, 1 … `count`.
    pub index: usize,
    /// Number of shards.
    pub count: usize,
}

impl Default for Shard {
    fn default() -> Self {
        Self { index: 1, count: 1 }
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

fn env_number(vars: &dyn Fn(&str) -> Option<String>, name: &str) -> Result<Option<i64>, String> {
    match vars(name) {
        None => Ok(None),
        Some(v) => v
            .trim()
            .parse::<i64>()
            .map(Some)
            .map_err(|_| format!("{name}={v} is not a whole number")),
    }
}

impl Shard {
    /// Parses `K/N` with 1 ≤ K ≤ N.
    pub fn parse(text: &str) -> Result<Self, String> {
        let bad = || format!("--shard {text}: expected K/N with 1 ≤ K ≤ N (shards count from 1)");
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let (k, n): (usize, usize) = (
            k.trim().parse().map_err(|_| bad())?,
            n.trim().parse().map_err(|_| bad())?,
        );
        if n == 0 || k == 0 || k > n {
            return Err(if k == 0 {
                format!(
                    "--shard {text}: shards count from 1 (for a 0-based index use --shard-from-env k8s)"
                )
            } else {
                bad()
            });
        }
        Ok(Self { index: k, count: n })
    }

    /// K and N from a cluster's environment (`vars` reads a variable): `slurm` — the array
    /// task's position from SLURM_ARRAY_TASK_ID, _MIN and _STEP (an array may start at 0 or
    /// step), N from SLURM_ARRAY_TASK_COUNT unless `count` is given; `k8s` — an indexed Job's
    /// 0-based JOB_COMPLETION_INDEX, N from `count` (the Job's completions).
    pub fn from_env(
        engine: &str,
        count: Option<usize>,
        vars: &dyn Fn(&str) -> Option<String>,
    ) -> Result<Self, String> {
        let (position, n) = match engine {
            "slurm" => {
                let id = env_number(vars, "SLURM_ARRAY_TASK_ID")?
                    .ok_or("--shard-from-env slurm: SLURM_ARRAY_TASK_ID is not set (not a job array task?)")?;
                let min = env_number(vars, "SLURM_ARRAY_TASK_MIN")?.unwrap_or(0);
                let step = env_number(vars, "SLURM_ARRAY_TASK_STEP")?
                    .unwrap_or(1)
                    .max(1);
                let n = match count {
                    Some(n) => n as i64,
                    None => env_number(vars, "SLURM_ARRAY_TASK_COUNT")?.ok_or(
                        "--shard-from-env slurm: SLURM_ARRAY_TASK_COUNT is not set; give --shards N",
                    )?,
                };
                if (id - min) % step != 0 {
                    return Err(format!(
                        "SLURM_ARRAY_TASK_ID={id} is not on the array's grid (min {min}, step {step})"
                    ));
                }
                ((id - min) / step, n)
            }
            "k8s" => {
                let i = env_number(vars, "JOB_COMPLETION_INDEX")?.ok_or(
                    "--shard-from-env k8s: JOB_COMPLETION_INDEX is not set (not an indexed Job?)",
                )?;
                let n =
                    count.ok_or("--shard-from-env k8s: give --shards N (the Job's completions)")?;
                (i, n as i64)
            }
            other => return Err(format!("--shard-from-env {other}: allowed slurm, k8s")),
        };
        if n < 1 || position < 0 || position >= n {
            return Err(format!(
                "--shard-from-env {engine}: task {position} (0-based) is outside 0 … {} of {n} shards",
                n - 1
            ));
        }
        Ok(Self {
            index: position as usize + 1,
            count: n as usize,
        })
    }

    /// Whether point `i` (0-based) belongs to this shard.
    pub fn contains(&self, i: usize) -> bool {
        i % self.count == self.index - 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_count_from_one_and_the_environment_is_read_as_clusters_set_it() {
        assert_eq!(Shard::parse("2/3"), Ok(Shard { index: 2, count: 3 }));
        assert!(Shard::parse("0/3").is_err());
        assert!(Shard::parse("4/3").is_err());
        let slurm = |name: &str| match name {
            "SLURM_ARRAY_TASK_ID" => Some("4".to_string()),
            "SLURM_ARRAY_TASK_MIN" => Some("0".to_string()),
            "SLURM_ARRAY_TASK_STEP" => Some("2".to_string()),
            "SLURM_ARRAY_TASK_COUNT" => Some("3".to_string()),
            _ => None,
        };
        assert_eq!(
            Shard::from_env("slurm", None, &slurm),
            Ok(Shard { index: 3, count: 3 }),
            "--array=0-4:2 has tasks 0, 2, 4"
        );
        let k8s = |name: &str| (name == "JOB_COMPLETION_INDEX").then(|| "0".to_string());
        assert_eq!(
            Shard::from_env("k8s", Some(4), &k8s),
            Ok(Shard { index: 1, count: 4 })
        );
        assert!(Shard::from_env("k8s", None, &k8s).is_err());
        let all: Vec<usize> = (0..9)
            .filter(|&i| Shard { index: 2, count: 3 }.contains(i))
            .collect();
        assert_eq!(all, vec![1, 4, 7]);
    }
}
