//! Sobol indices of a study's table: its rows checked to be a whole Saltelli sample — every
//! point 0…N·rows − 1 present, each block in SALib's row order (the A and B rows and the
//! rows that swap one key between them), every point with results — then the indices of each
//! named output, and the result as one long table (CSV or Parquet) or JSON.

use std::path::Path;

use super::sobol::{SobolIndices, saltelli_rows, sobol_indices};
use crate::study::design::Design;
use crate::study::table::{self, Rows};

/// Indices could not be computed from the table, or not written.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct IndicesError(pub String);

fn refuse(m: impl std::fmt::Display) -> IndicesError {
    IndicesError(m.to_string())
}

/// How the half-widths are estimated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bootstrap {
    /// Resamples of the N base points.
    pub num_resamples: usize,
    /// Confidence level of the half-widths, within (0, 1).
    pub conf_level: f64,
    /// Seed of the resampling.
    pub seed: u64,
}

impl Default for Bootstrap {
    fn default() -> Self {
        Self {
            num_resamples: 100,
            conf_level: 0.95,
            seed: 1,
        }
    }
}

/// One output's keys ranked by their total index: (output, [(key, S1, ST)]).
pub type SobolRanking = (String, Vec<(String, f64, f64)>);

/// The indices of a study's outputs over its varied keys.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct StudyIndices {
    /// The varied keys, in the study's order.
    pub keys: Vec<String>,
    /// Each output's name and indices.
    pub outputs: Vec<(String, SobolIndices)>,
    /// Whether the sample has the second-order rows.
    pub second_order: bool,
    /// The bootstrap's seed.
    pub seed: u64,
}

/// Whether the cells of `rows` (in point order; one column per key) are blocks of Saltelli's
/// sample with `second_order`: A first, B last, and between them A with key j from B (and
/// with second order B with key j from A).
fn is_saltelli_layout(levels: &[&[String]], d: usize, second_order: bool) -> bool {
    let per = saltelli_rows(d, second_order);
    if levels.is_empty() || !levels.len().is_multiple_of(per) {
        return false;
    }
    levels.chunks(per).all(|block| {
        let (a, b) = (block[0], block[per - 1]);
        let swapped = |row: &[String], from: &[String], to: &[String], j: usize| {
            (0..d).all(|c| {
                row[c]
                    == if c == j {
                        to[c].clone()
                    } else {
                        from[c].clone()
                    }
            })
        };
        (0..d).all(|j| swapped(block[1 + j], a, b, j))
            && (!second_order || (0..d).all(|j| swapped(block[1 + d + j], b, a, j)))
    })
}

/// The Sobol indices of `outputs` (column names) from a study's table (`header`, `rows`)
/// over the varied `keys`. `design` is the manifest's, when there is one: a table sampled by
/// another scheme is refused; without one the layout is recognised from the rows.
pub fn study_indices(
    header: &[String],
    rows: &Rows,
    keys: &[String],
    design: Option<Design>,
    outputs: &[String],
    bootstrap: Bootstrap,
) -> Result<StudyIndices, IndicesError> {
    let column = |name: &str| header.iter().position(|h| h == name);
    if keys.is_empty() {
        return Err(refuse("the table has no varied keys"));
    }
    let key_columns: Vec<usize> = keys
        .iter()
        .map(|k| column(k).ok_or_else(|| refuse(format!("the table has no column {k}"))))
        .collect::<Result<_, _>>()?;
    if outputs.is_empty() {
        return Err(refuse("name at least one output column"));
    }
    let numeric: Vec<&str> = crate::study::OUTPUTS.to_vec();
    let output_columns: Vec<usize> = outputs
        .iter()
        .map(|o| {
            column(o)
                .filter(|_| !keys.contains(o) && numeric.contains(&o.as_str()))
                .ok_or_else(|| refuse(format!("output {o}: allowed {}", numeric.join(", "))))
        })
        .collect::<Result<_, _>>()?;
    if let Some(d) = design
        && !matches!(d, Design::Saltelli { .. })
    {
        return Err(refuse(format!(
            "the table was sampled by {}, not by Saltelli's scheme: Sobol indices need a study run with --sample saltelli:N",
            d.label()
        )));
    }
    // Every point of the sample, in order: a missing row breaks the estimator.
    if let Some(gap) = rows.keys().enumerate().find(|(i, p)| i != *p) {
        return Err(refuse(format!(
            "point {} is missing from the table: Sobol indices need every point of Saltelli's sample (merge every shard, or resume the study)",
            gap.0
        )));
    }
    let d = keys.len();
    let cells: Vec<Vec<String>> = rows
        .values()
        .map(|r| {
            key_columns
                .iter()
                .map(|&c| r.get(c).cloned().unwrap_or_default())
                .collect()
        })
        .collect();
    let levels: Vec<&[String]> = cells.iter().map(Vec::as_slice).collect();
    let second_order = match design {
        Some(Design::Saltelli { n, second_order }) => {
            let expected = n * saltelli_rows(d, second_order);
            if rows.len() != expected {
                return Err(refuse(format!(
                    "the table has {} points; saltelli:{n} over {d} keys has {expected}",
                    rows.len()
                )));
            }
            if !is_saltelli_layout(&levels, d, second_order) {
                return Err(refuse(
                    "the table's rows are not in Saltelli's order (A, A with one key from B, …, B)",
                ));
            }
            second_order
        }
        _ if is_saltelli_layout(&levels, d, false) => false,
        _ if is_saltelli_layout(&levels, d, true) => true,
        _ => {
            return Err(refuse(format!(
                "the table ({} points over {d} keys) is not a Saltelli sample: run the study with --sample saltelli:N",
                rows.len()
            )));
        }
    };
    if let Some((p, row)) = rows
        .iter()
        .find(|(_, r)| column("status").and_then(|c| r.get(c)).map(String::as_str) != Some("ok"))
    {
        let status = column("status")
            .and_then(|c| row.get(c))
            .map_or("no status", String::as_str);
        return Err(refuse(format!(
            "point {p} has no results ({status}): Sobol indices need every point of Saltelli's sample — narrow the varied ranges so that every point runs"
        )));
    }
    let mut out = Vec::with_capacity(outputs.len());
    for (name, &c) in outputs.iter().zip(&output_columns) {
        let y: Vec<f64> = rows
            .values()
            .map(|r| r.get(c).and_then(|v| v.parse().ok()).unwrap_or(f64::NAN))
            .collect();
        if let Some((i, v)) = y.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(refuse(format!(
                "point {i} has {name} = {v}: Sobol indices need it at every point (a step has no amplitude_deg, for instance)"
            )));
        }
        let s = sobol_indices(
            &y,
            d,
            second_order,
            bootstrap.num_resamples,
            bootstrap.conf_level,
            bootstrap.seed,
        )
        .map_err(|e| refuse(format!("{name}: {e}")))?;
        out.push((name.clone(), s));
    }
    Ok(StudyIndices {
        keys: keys.to_vec(),
        outputs: out,
        second_order,
        seed: bootstrap.seed,
    })
}

/// The long table's columns.
pub const INDEX_COLUMNS: [&str; 9] = [
    "output",
    "index",
    "key",
    "with",
    "value",
    "half_width",
    "conf_level",
    "resamples",
    "n",
];

impl StudyIndices {
    /// One row per output and index (S1, ST, and S2 per pair of keys, `with` the pair's
    /// second key), each stating its confidence level, resamples and N.
    pub fn long_rows(&self) -> Rows {
        let n = crate::io::format_number;
        let mut rows = Rows::new();
        for (name, s) in &self.outputs {
            let mut push = |index: &str, key: &str, with: &str, v: f64, c: f64| {
                rows.insert(
                    rows.len(),
                    vec![
                        name.clone(),
                        index.to_string(),
                        key.to_string(),
                        with.to_string(),
                        n(v),
                        n(c),
                        n(s.conf_level),
                        s.num_resamples.to_string(),
                        s.n.to_string(),
                    ],
                );
            };
            for (j, key) in self.keys.iter().enumerate() {
                push("S1", key, "", s.s1[j], s.s1_conf[j]);
            }
            for (j, key) in self.keys.iter().enumerate() {
                push("ST", key, "", s.st[j], s.st_conf[j]);
            }
            if let (Some(s2), Some(c2)) = (&s.s2, &s.s2_conf) {
                for j in 0..self.keys.len() {
                    for k in j + 1..self.keys.len() {
                        push("S2", &self.keys[j], &self.keys[k], s2[j][k], c2[j][k]);
                    }
                }
            }
        }
        rows
    }

    /// The indices as JSON: the keys, and per output SALib's keys (S1, S1_conf, ST, ST_conf,
    /// S2, S2_conf; NaN as null) with N, resamples and level.
    pub fn to_json(&self) -> serde_json::Value {
        let finite = |v: &[f64]| -> Vec<Option<f64>> {
            v.iter().map(|x| x.is_finite().then_some(*x)).collect()
        };
        let outputs: serde_json::Map<String, serde_json::Value> = self
            .outputs
            .iter()
            .map(|(name, s)| {
                let mut o = serde_json::json!({
                    "S1": finite(&s.s1), "S1_conf": finite(&s.s1_conf),
                    "ST": finite(&s.st), "ST_conf": finite(&s.st_conf),
                    "N": s.n, "num_resamples": s.num_resamples, "conf_level": s.conf_level,
                });
                if let (Some(s2), Some(c2)) = (&s.s2, &s.s2_conf) {
                    o["S2"] = s2.iter().map(|r| finite(r)).collect::<Vec<_>>().into();
                    o["S2_conf"] = c2.iter().map(|r| finite(r)).collect::<Vec<_>>().into();
                }
                (name.clone(), o)
            })
            .collect();
        serde_json::json!({
            "keys": self.keys,
            "second_order": self.second_order,
            "seed": self.seed,
            "outputs": outputs,
        })
    }

    /// Writes the indices to `path`: JSON for `.json`, Parquet for `.parquet`, else CSV
    /// (the long table), atomically.
    pub fn write(&self, path: &Path) -> Result<(), IndicesError> {
        let is_json = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("json"));
        if is_json {
            let text = serde_json::to_string_pretty(&self.to_json()).map_err(refuse)?;
            crate::io::AtomicFile::create(path)
                .and_then(|f| f.write_all_and_commit(text.as_bytes()))
                .map_err(refuse)
        } else {
            let header: Vec<String> = INDEX_COLUMNS.iter().map(|c| c.to_string()).collect();
            table::write_table(path, &header, &self.long_rows()).map_err(refuse)
        }
    }

    /// Each output's keys ranked by ST, most influential first: (output, [(key, S1, ST)]).
    pub fn ranking(&self) -> Vec<SobolRanking> {
        self.outputs
            .iter()
            .map(|(name, s)| {
                let mut list: Vec<(String, f64, f64)> = self
                    .keys
                    .iter()
                    .enumerate()
                    .map(|(j, k)| (k.clone(), s.s1[j], s.st[j]))
                    .collect();
                list.sort_by(|a, b| b.2.total_cmp(&a.2));
                (name.clone(), list)
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::Factor;
    use crate::study::design::plan;

    /// A table of Ishigami's function over a Saltelli plan of three keys.
    fn ishigami_table(n: usize, second_order: bool) -> (Vec<String>, Rows, Vec<String>) {
        let keys: Vec<String> = ["a.x1", "a.x2", "a.x3"].map(String::from).to_vec();
        let factors: Vec<Factor> = keys
            .iter()
            .map(|k| {
                Factor::parse(&format!("{k}=-3.141592653589793:3.141592653589793")).expect("f")
            })
            .collect();
        let p = plan(&factors, Design::Saltelli { n, second_order }, 5).expect("plan");
        let header: Vec<String> = ["point", "a.x1", "a.x2", "a.x3", "amplitude_deg", "status"]
            .map(String::from)
            .to_vec();
        let mut rows = Rows::new();
        for (i, l) in p.levels.iter().enumerate() {
            let x: Vec<f64> = l
                .iter()
                .map(|v| v.to_string().parse().expect("number"))
                .collect();
            let y = x[0].sin() + 7.0 * x[1].sin().powi(2) + 0.1 * x[2].powi(4) * x[0].sin();
            let mut r = vec![i.to_string()];
            r.extend(l.iter().map(ToString::to_string));
            r.push(y.to_string());
            r.push("ok".into());
            rows.insert(i, r);
        }
        (header, rows, keys)
    }

    #[test]
    fn ishigami_from_a_table_is_near_its_exact_indices() {
        let (h, rows, keys) = ishigami_table(1024, false);
        let s = study_indices(
            &h,
            &rows,
            &keys,
            None,
            &["amplitude_deg".into()],
            Bootstrap::default(),
        )
        .expect("indices");
        let i = &s.outputs[0].1;
        for (got, exact) in i.s1.iter().zip([0.3139, 0.4424, 0.0]) {
            assert!((got - exact).abs() < 0.03, "S1 {got} vs {exact}");
        }
        for (got, exact) in i.st.iter().zip([0.5576, 0.4424, 0.2437]) {
            assert!((got - exact).abs() < 0.03, "ST {got} vs {exact}");
        }
        assert!(!s.second_order);
        assert_eq!(s.long_rows().len(), 6);
    }

    #[test]
    fn the_second_order_layout_is_recognised_and_gives_pairs() {
        let (h, rows, keys) = ishigami_table(256, true);
        let s = study_indices(
            &h,
            &rows,
            &keys,
            None,
            &["amplitude_deg".into()],
            Bootstrap::default(),
        )
        .expect("indices");
        assert!(s.second_order);
        assert_eq!(s.long_rows().len(), 3 + 3 + 3);
        // x1 and x3 interact (0.1·x3⁴·sin x1): S2[0][2] ≈ 0.2437.
        let s2 = s.outputs[0].1.s2.as_ref().expect("s2");
        assert!((s2[0][2] - 0.2437).abs() < 0.1, "S2 13 = {}", s2[0][2]);
    }

    #[test]
    fn a_missing_point_an_invalid_point_and_another_design_are_refused_by_name() {
        let (h, mut rows, keys) = ishigami_table(8, false);
        let out = ["amplitude_deg".to_string()];
        let b = Bootstrap::default();
        let sobol = Design::Sobol { n: 40 };
        let e = study_indices(&h, &rows, &keys, Some(sobol), &out, b).expect_err("design");
        assert!(e.to_string().contains("sobol:40"), "{e}");
        let mut broken = rows.clone();
        broken.get_mut(&7).expect("row")[5] = "invalid: flap.counterweight_mass_kg".into();
        let e = study_indices(&h, &broken, &keys, None, &out, b).expect_err("invalid");
        assert!(
            e.to_string()
                .starts_with("point 7 has no results (invalid: flap"),
            "{e}"
        );
        rows.remove(&11);
        let e = study_indices(&h, &rows, &keys, None, &out, b).expect_err("missing");
        assert!(e.to_string().starts_with("point 11 is missing"), "{e}");
        let e = study_indices(&h, &rows, &keys, None, &["status".into()], b).expect_err("col");
        assert!(e.to_string().contains("allowed mean_opening_deg"), "{e}");
    }

    #[test]
    fn rows_out_of_saltelli_order_are_not_read_as_a_sample() {
        let (h, rows, keys) = ishigami_table(8, false);
        // Swap two blocks' A rows: the layout no longer holds.
        let mut shuffled = rows.clone();
        let a0 = rows[&0].clone();
        let a1 = rows[&5].clone();
        shuffled.insert(0, a1);
        shuffled.insert(5, a0);
        let e = study_indices(
            &h,
            &shuffled,
            &keys,
            None,
            &["amplitude_deg".into()],
            Bootstrap::default(),
        )
        .expect_err("layout");
        assert!(e.to_string().contains("not a Saltelli sample"), "{e}");
    }
}
