//! A varied key and its levels, as typed on the command line: `KEY=FROM:TO:N` (linear),
//! `KEY=FROM:TO:log:N` (logarithmic), `KEY=FROM:TO` (a range to sample), `KEY=a,b,c` (a list).

use std::fmt;

/// One value of a varied key: a number, or a text (a waveform, a cell model).
#[derive(Clone, Debug, PartialEq)]
pub enum Level {
    /// A number, in the key's unit (SI, as in the preset file).
    Number(f64),
    /// A text value.
    Text(String),
}

impl fmt::Display for Level {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Number(v) => f.write_str(&crate::io::format_number(*v)),
            Self::Text(t) => f.write_str(t),
        }
    }
}

/// The values a key takes.
#[derive(Clone, Debug, PartialEq)]
pub enum Levels {
    /// From `from` to `to`; `count` evenly spaced values on a grid (None: a range to sample).
    Linear {
        /// First value.
        from: f64,
        /// Last value.
        to: f64,
        /// Grid points.
        count: Option<usize>,
    },
    /// From `from` to `to` (both > 0), evenly spaced in the logarithm.
    Log {
        /// First value.
        from: f64,
        /// Last value.
        to: f64,
        /// Grid points.
        count: Option<usize>,
    },
    /// The listed values.
    List(Vec<Level>),
}

/// A preset key (the same dotted path as `--set`) and its levels.
#[derive(Clone, Debug, PartialEq)]
pub struct Factor {
    /// Dotted preset key, e.g. `flap.counterweight_mass_kg`.
    pub key: String,
    /// Its levels.
    pub levels: Levels,
}

/// Most grid points of one key.
const MAX_COUNT: usize = 100_000;

fn number(key: &str, text: &str) -> Result<f64, String> {
    let v: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("--vary {key}: '{text}' is not a number"))?;
    if !v.is_finite() {
        return Err(format!("--vary {key}: '{text}' is not a finite number"));
    }
    Ok(v)
}

fn count(key: &str, text: &str) -> Result<usize, String> {
    let n: usize = text
        .trim()
        .parse()
        .map_err(|_| format!("--vary {key}: the point count '{text}' is not a whole number"))?;
    if !(1..=MAX_COUNT).contains(&n) {
        return Err(format!(
            "--vary {key}: the point count {n} is outside 1 … {MAX_COUNT}"
        ));
    }
    Ok(n)
}

/// Logarithmic levels from `from` to `to` (both above 0).
fn log_levels(key: &str, from: &str, to: &str, count: Option<usize>) -> Result<Levels, String> {
    let (from, to) = (number(key, from)?, number(key, to)?);
    if from <= 0.0 || to <= 0.0 {
        return Err(format!(
            "--vary {key}: a logarithmic range needs FROM and TO above 0 (got {from} … {to})"
        ));
    }
    Ok(Levels::Log { from, to, count })
}

impl Factor {
    /// Parses `KEY=FROM:TO:N`, `KEY=FROM:TO:log:N`, `KEY=FROM:TO` or `KEY=a,b,c`.
    pub fn parse(arg: &str) -> Result<Self, String> {
        let (key, spec) = arg.split_once('=').ok_or_else(|| {
            format!("--vary {arg}: expected KEY=FROM:TO:N, KEY=FROM:TO:log:N or KEY=a,b,c")
        })?;
        let key = key.trim().to_string();
        if key.is_empty() || !key.contains('.') {
            return Err(format!(
                "--vary {arg}: the key is a dotted preset key such as flap.counterweight_mass_kg"
            ));
        }
        Self::parse_levels(&key, spec.trim())
    }

    /// Parses the levels of `key` from `spec` (the part after `=`).
    pub fn parse_levels(key: &str, spec: &str) -> Result<Self, String> {
        let parts: Vec<&str> = spec.split(':').collect();
        let levels = match parts.as_slice() {
            [from, to] => Levels::Linear {
                from: number(key, from)?,
                to: number(key, to)?,
                count: None,
            },
            [from, to, scale] if scale.trim() == "log" => log_levels(key, from, to, None)?,
            [from, to, n] => Levels::Linear {
                from: number(key, from)?,
                to: number(key, to)?,
                count: Some(count(key, n)?),
            },
            [from, to, scale, n] if scale.trim() == "log" => {
                log_levels(key, from, to, Some(count(key, n)?))?
            }
            [_] => {
                let items: Vec<Level> = spec
                    .split(',')
                    .map(str::trim)
                    .filter(|s| !s.is_empty())
                    .map(|s| match s.parse::<f64>() {
                        Ok(v) if v.is_finite() => Level::Number(v),
                        _ => Level::Text(s.to_string()),
                    })
                    .collect();
                if items.is_empty() {
                    return Err(format!("--vary {key}: no values"));
                }
                Levels::List(items)
            }
            _ => {
                return Err(format!(
                    "--vary {key}={spec}: expected FROM:TO:N, FROM:TO:log:N, FROM:TO or a,b,c"
                ));
            }
        };
        Ok(Self {
            key: key.to_string(),
            levels,
        })
    }

    /// The grid values (for a full grid); an error for a range without a count.
    pub fn grid(&self) -> Result<Vec<Level>, String> {
        match &self.levels {
            Levels::Linear {
                from,
                to,
                count: Some(n),
            } => Ok(spaced(*from, *to, *n, false)),
            Levels::Log {
                from,
                to,
                count: Some(n),
            } => Ok(spaced(*from, *to, *n, true)),
            Levels::List(items) => Ok(items.clone()),
            _ => Err(format!(
                "--vary {}: a full grid needs a point count (FROM:TO:N); a bare range is for --sample",
                self.key
            )),
        }
    }

    /// The value at `u` in 0…1 of the factor's range (a list: the item `u` falls on).
    pub fn at(&self, u: f64) -> Level {
        let u = u.clamp(0.0, 1.0);
        match &self.levels {
            Levels::Linear { from, to, .. } => Level::Number(from + u * (to - from)),
            Levels::Log { from, to, .. } => Level::Number((from.ln() + u * (to / from).ln()).exp()),
            Levels::List(items) => {
                let i = ((u * items.len() as f64) as usize).min(items.len() - 1);
                items[i].clone()
            }
        }
    }

    /// Whether the factor is a list of texts (no numeric effect can be computed).
    pub fn is_numeric(&self) -> bool {
        match &self.levels {
            Levels::List(items) => items.iter().all(|l| matches!(l, Level::Number(_))),
            _ => true,
        }
    }
}

/// `n` values from `from` to `to`, evenly spaced (in the logarithm if `log`); the ends exact.
fn spaced(from: f64, to: f64, n: usize, log: bool) -> Vec<Level> {
    (0..n)
        .map(|i| {
            let u = if n == 1 {
                0.0
            } else {
                i as f64 / (n - 1) as f64
            };
            let v = if i + 1 == n && n > 1 {
                to
            } else if log {
                (from.ln() + u * (to / from).ln()).exp()
            } else {
                from + u * (to - from)
            };
            Level::Number(if i == 0 { from } else { v })
        })
        .collect()
}

impl Levels {
    /// The levels as they would be typed after `KEY=` (numbers in shortest round-trip form).
    pub fn spec_text(&self) -> String {
        let n = crate::io::format_number;
        match self {
            Self::Linear { from, to, count } => match count {
                Some(c) => format!("{}:{}:{c}", n(*from), n(*to)),
                None => format!("{}:{}", n(*from), n(*to)),
            },
            Self::Log { from, to, count } => match count {
                Some(c) => format!("{}:{}:log:{c}", n(*from), n(*to)),
                None => format!("{}:{}:log", n(*from), n(*to)),
            },
            Self::List(items) => items
                .iter()
                .map(ToString::to_string)
                .collect::<Vec<_>>()
                .join(","),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_lists_and_logs_parse_and_space_as_typed() {
        let f = Factor::parse("excitation.frequency_hz=0.1:10:log:3").expect("parses");
        let g = f.grid().expect("a grid");
        assert_eq!(g[0], Level::Number(0.1));
        assert!(matches!(g[1], Level::Number(v) if (v - 1.0).abs() < 1e-12));
        assert_eq!(g[2], Level::Number(10.0));
        let l = Factor::parse("excitation.waveform=pulsating,sine").expect("parses");
        assert_eq!(l.grid().expect("grid").len(), 2);
        assert!(!l.is_numeric());
        assert!(
            Factor::parse("flap.counterweight_mass_kg=0.03:0.06")
                .expect("range")
                .grid()
                .is_err()
        );
        assert!(Factor::parse("x=1:2:3").is_err(), "a key needs its table");
        assert!(Factor::parse("a.b=1:2:0").is_err());
        assert!(Factor::parse("a.b=-1:2:log:3").is_err());
    }
}
