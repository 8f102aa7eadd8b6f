//! A study's table on disk: one CSV row per point (the point index, the varied keys' values,
//! the results with their units, the regime, the wall time and a status), streamed to
//! `OUT.partial` as the points finish — in point order, flushed row by row, so a killed or
//! pre-empted run leaves a complete prefix that `--resume` continues — and renamed to `OUT`
//! when every point is in. Beside it, `OUT.manifest.json`: the study's spec and its hash,
//! the seed and generator, the acmlab version, the shard; parts are merged only when their
//! hashes agree, keyed on the point index.

use std::collections::BTreeMap;
use std::io::{Seek, Write};
use std::path::{Path, PathBuf};

use super::factor::Factor;
use super::outcome::{OUTPUTS, PointOutcome};
use super::shard::Shard;

pub use super::rows::{Rows, TableError};

fn err(path: &Path, e: impl std::fmt::Display) -> TableError {
    TableError(format!("{}: {e}", path.display()))
}

/// The columns of a study's table.
pub fn columns(factors: &[Factor]) -> Vec<String> {
    let mut c = vec!["point".to_string()];
    c.extend(factors.iter().map(|f| f.key.clone()));
    c.extend(OUTPUTS.iter().map(|s| s.to_string()));
    c.extend(["regime", "wall_time_s", "status"].map(String::from));
    c
}

/// The cells of point `index`'s row.
pub fn row(index: usize, levels: &[super::Level], o: &PointOutcome) -> Vec<String> {
    let n = crate::io::format_number;
    let mut r = vec![index.to_string()];
    r.extend(levels.iter().map(ToString::to_string));
    r.extend(o.values.iter().map(|v| n(*v)));
    r.push(o.regime.clone());
    // Shortest digits of the value rounded to 0.1 ms (as a typed Parquet column reads back).
    r.push(n((o.wall_time_s * 1e4).round() / 1e4));
    r.push(o.status.clone());
    r
}

/// What a study's outputs record about it.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Manifest {
    /// acmlab's version.
    pub acmlab_version: String,
    /// Cargo features acmlab was built with that change results.
    pub features: Vec<String>,
    /// Hash of `spec` (FNV-1a, 64 bit, hex): parts merge only when theirs agree.
    pub spec_hash: String,
    /// The study: base preset, varied keys, design, seed, numerics.
    pub spec: serde_json::Value,
    /// Generators of the sampled designs.
    pub rng: String,
    /// Points of the whole study.
    pub total_points: usize,
    /// This part: "K/N".
    pub shard: String,
    /// The table's columns.
    pub columns: Vec<String>,
    /// How this part's points ended, once it is complete (None while it runs).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outcomes: Option<Outcomes>,
}

/// How many points of a table ran, were invalid or failed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Outcomes {
    /// Points with results.
    pub ok: usize,
    /// Points whose preset was invalid (the row says why).
    pub invalid: usize,
    /// Points whose run failed (the row says why).
    pub failed: usize,
}

impl Outcomes {
    /// The outcomes of the rows of a table with `header`, from its status column.
    pub fn of(header: &[String], rows: &Rows) -> Self {
        let column = header.iter().position(|h| h == "status");
        let mut o = Self::default();
        for row in rows.values() {
            match column.and_then(|c| row.get(c)).map(String::as_str) {
                Some("ok") => o.ok += 1,
                Some(s) if s.starts_with("invalid") => o.invalid += 1,
                _ => o.failed += 1,
            }
        }
        o
    }
}

/// FNV-1a over `bytes`, 64 bit.
pub fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

impl Manifest {
    /// The manifest of shard `shard` of the study `spec` of `total_points` points.
    pub fn new(
        spec: serde_json::Value,
        total_points: usize,
        shard: Shard,
        factors: &[Factor],
    ) -> Self {
        let text = serde_json::to_string(&spec).unwrap_or_default();
        Self {
            acmlab_version: env!("CARGO_PKG_VERSION").to_string(),
            features: Vec::new(),
            spec_hash: format!("{:016x}", fnv1a(text.as_bytes())),
            spec,
            rng: "ChaCha8 (rand_chacha 0.9) for lhs and morris; Owen-scrambled Sobol (sobol_burley 0.5)".into(),
            total_points,
            shard: shard.to_string(),
            columns: columns(factors),
            outcomes: None,
        }
    }

    /// Where the manifest of the table `out` lives.
    pub fn path_for(out: &Path) -> PathBuf {
        let mut p = out.as_os_str().to_owned();
        p.push(".manifest.json");
        PathBuf::from(p)
    }

    /// Writes it beside `out`, atomically.
    pub fn write_beside(&self, out: &Path) -> Result<(), TableError> {
        let path = Self::path_for(out);
        let text = serde_json::to_string_pretty(self).map_err(|e| err(&path, e))?;
        crate::io::AtomicFile::create(&path)
            .and_then(|f| f.write_all_and_commit(text.as_bytes()))
            .map_err(|e| TableError(e.to_string()))
    }

    /// Reads the manifest beside `out`.
    pub fn read_beside(out: &Path) -> Result<Self, TableError> {
        let path = Self::path_for(out);
        let text = std::fs::read_to_string(&path)
            .map_err(|e| err(&path, format!("cannot read the manifest ({e})")))?;
        serde_json::from_str(&text).map_err(|e| err(&path, e))
    }
}

/// The partial file a table grows in until it is complete.
pub fn partial_path(out: &Path) -> PathBuf {
    let mut p = out.as_os_str().to_owned();
    p.push(".partial");
    PathBuf::from(p)
}

/// Rows of a table file by point index, with its header; checks the header is `expected`.
pub fn read_rows(
    path: &Path,
    expected: Option<&[String]>,
) -> Result<(Vec<String>, Rows), TableError> {
    let mut reader = csv::ReaderBuilder::new()
        .flexible(false)
        .from_path(path)
        .map_err(|e| err(path, e))?;
    let header: Vec<String> = reader
        .headers()
        .map_err(|e| err(path, e))?
        .iter()
        .map(String::from)
        .collect();
    if let Some(cols) = expected
        && header != cols
    {
        return Err(err(path, "its columns are not this study's"));
    }
    let mut rows = BTreeMap::new();
    for (line, record) in reader.records().enumerate() {
        let record = record.map_err(|e| err(path, e))?;
        let cells: Vec<String> = record.iter().map(String::from).collect();
        let index: usize = cells
            .first()
            .and_then(|c| c.parse().ok())
            .ok_or_else(|| err(path, format!("row {}: no point index", line + 2)))?;
        if rows.insert(index, cells).is_some() {
            return Err(err(path, format!("point {index} appears twice")));
        }
    }
    Ok((header, rows))
}

/// A table being written row by row into its partial file.
pub struct TableWriter {
    out: PathBuf,
    partial: PathBuf,
    writer: csv::Writer<std::fs::File>,
}

impl TableWriter {
    /// Opens `OUT.partial` for `columns`. With `resume` an existing partial file is continued
    /// (a cut-off last line dropped) and its point indices returned; else it is started anew.
    pub fn open(out: &Path, columns: &[String], resume: bool) -> Result<(Self, Rows), TableError> {
        let partial = partial_path(out);
        // Fails now, before any run, if the folder is not writable.
        drop(crate::io::AtomicFile::create(out).map_err(|e| TableError(e.to_string()))?);
        let mut done = BTreeMap::new();
        let existing = resume && partial.is_file();
        if existing {
            let bytes = std::fs::read(&partial).map_err(|e| err(&partial, e))?;
            let keep = bytes.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
            if keep < bytes.len() {
                let f = std::fs::OpenOptions::new()
                    .write(true)
                    .open(&partial)
                    .map_err(|e| err(&partial, e))?;
                f.set_len(keep as u64).map_err(|e| err(&partial, e))?;
            }
            if keep > 0 {
                done = read_rows(&partial, Some(columns))?.1;
            }
        }
        let mut file = std::fs::OpenOptions::new()
            .create(true)
            .append(existing)
            .write(true)
            .truncate(!existing)
            .open(&partial)
            .map_err(|e| err(&partial, e))?;
        let empty = file
            .seek(std::io::SeekFrom::End(0))
            .map_err(|e| err(&partial, e))?
            == 0;
        let mut writer = csv::WriterBuilder::new()
            .has_headers(false)
            .from_writer(file);
        if empty {
            writer.write_record(columns).map_err(|e| err(&partial, e))?;
            writer.flush().map_err(|e| err(&partial, e))?;
        }
        Ok((
            Self {
                out: out.to_path_buf(),
                partial,
                writer,
            },
            done,
        ))
    }

    /// Appends one row and flushes it to the file.
    pub fn push(&mut self, cells: &[String]) -> Result<(), TableError> {
        self.writer
            .write_record(cells)
            .and_then(|()| self.writer.flush().map_err(csv::Error::from))
            .map_err(|e| err(&self.partial, e))
    }

    /// Every point is in: the partial file becomes `OUT` (a `.parquet` OUT is written from
    /// it, typed, and the partial file removed).
    pub fn complete(mut self) -> Result<(), TableError> {
        self.writer.flush().map_err(|e| err(&self.partial, e))?;
        let file = self
            .writer
            .into_inner()
            .map_err(|e| err(&self.partial, e.error()))?;
        file.sync_all().map_err(|e| err(&self.partial, e))?;
        if super::parquet_table::is_parquet(&self.out) {
            let (header, rows) = read_rows(&self.partial, None)?;
            super::parquet_table::write(&self.out, &header, &rows)?;
            std::fs::remove_file(&self.partial).map_err(|e| err(&self.partial, e))?;
            return Ok(());
        }
        std::fs::rename(&self.partial, &self.out).map_err(|e| err(&self.out, e))?;
        crate::io::make_readable(&self.out);
        Ok(())
    }
}

/// Reads a complete table, CSV or Parquet by its name; checks the header is `expected`.
pub fn read_table(
    path: &Path,
    expected: Option<&[String]>,
) -> Result<(Vec<String>, Rows), TableError> {
    if !super::parquet_table::is_parquet(path) {
        return read_rows(path, expected);
    }
    let (header, rows) = super::parquet_table::read(path)?;
    if let Some(cols) = expected
        && header != cols
    {
        return Err(err(path, "its columns are not this study's"));
    }
    Ok((header, rows))
}

/// Writes a complete table, CSV or Parquet by its name, atomically.
pub fn write_table(out: &Path, header: &[String], rows: &Rows) -> Result<(), TableError> {
    if super::parquet_table::is_parquet(out) {
        super::parquet_table::write(out, header, rows)
    } else {
        write_rows(out, header, rows)
    }
}

/// Writes `rows` (by point index) under `header` to `out` as CSV, atomically.
pub fn write_rows(out: &Path, header: &[String], rows: &Rows) -> Result<(), TableError> {
    let file = crate::io::AtomicFile::create(out).map_err(|e| TableError(e.to_string()))?;
    let mut w = csv::Writer::from_writer(file);
    w.write_record(header).map_err(|e| err(out, e))?;
    for r in rows.values() {
        w.write_record(r).map_err(|e| err(out, e))?;
    }
    let mut file = w.into_inner().map_err(|e| err(out, e.error()))?;
    file.flush().map_err(|e| err(out, e))?;
    file.commit().map_err(|e| TableError(e.to_string()))
}

/// Joins the tables `parts` of one study: their manifests must share the spec hash; every
/// point must be in exactly one part. Returns the header, the rows and the manifest.
pub fn merge(parts: &[PathBuf]) -> Result<(Vec<String>, Rows, Manifest), TableError> {
    let mut merged: BTreeMap<usize, (Vec<String>, usize)> = BTreeMap::new();
    let mut first: Option<(Manifest, Vec<String>)> = None;
    for (p, path) in parts.iter().enumerate() {
        let manifest = Manifest::read_beside(path)?;
        if let Some((m, _)) = &first
            && m.spec_hash != manifest.spec_hash
        {
            return Err(TableError(format!(
                "{} belongs to another study (spec {} ≠ {} of {})",
                path.display(),
                manifest.spec_hash,
                m.spec_hash,
                parts[0].display()
            )));
        }
        let (header, rows) = read_table(path, Some(&manifest.columns))?;
        for (i, r) in rows {
            if let Some((_, other)) = merged.get(&i) {
                return Err(TableError(format!(
                    "point {i} is in both {} and {}",
                    parts[*other].display(),
                    path.display()
                )));
            }
            merged.insert(i, (r, p));
        }
        if first.is_none() {
            first = Some((manifest, header));
        }
    }
    let (manifest, header) = first.ok_or_else(|| TableError("no parts to merge".into()))?;
    if manifest.total_points > super::design::MAX_POINTS {
        return Err(TableError(format!(
            "{}: the manifest's total_points {} is more than a study has (at most {})",
            parts[0].display(),
            manifest.total_points,
            super::design::MAX_POINTS
        )));
    }
    if let Some(extra) = merged.keys().find(|&&i| i >= manifest.total_points) {
        return Err(TableError(format!(
            "point {extra} is beyond the study's {} points",
            manifest.total_points
        )));
    }
    // Every merged point is below the total: the missing ones are counted, the first ten named.
    let missing = manifest.total_points - merged.len();
    if missing > 0 {
        let shown: Vec<String> = (0..manifest.total_points)
            .filter(|i| !merged.contains_key(i))
            .take(10)
            .map(|i| i.to_string())
            .collect();
        return Err(TableError(format!(
            "{missing} of {} points are missing (points {}{})",
            manifest.total_points,
            shown.join(", "),
            if missing > 10 { ", …" } else { "" }
        )));
    }
    let rows: Rows = merged.into_iter().map(|(i, (r, _))| (i, r)).collect();
    let outcomes = Some(Outcomes::of(&header, &rows));
    Ok((
        header,
        rows,
        Manifest {
            shard: "1/1".into(),
            outcomes,
            ..manifest
        },
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resume_drops_a_cut_off_last_line_and_keeps_the_complete_rows() {
        let dir = tempfile::tempdir().expect("tmp");
        let out = dir.path().join("s.csv");
        let factors = vec![Factor::parse("flap.width_m=0.05,0.1,0.15").expect("factor")];
        let cols = columns(&factors);
        let row = |i: usize| -> String {
            let mut cells = vec![i.to_string(), "0.05".to_string()];
            cells.resize(cols.len(), "1".to_string());
            cells.join(",")
        };
        // A killed run: two complete rows and the third cut off mid-line.
        let complete = format!("{}\n{}\n{}\n", cols.join(","), row(0), row(1));
        let cut = &row(2)[..row(2).len() / 2];
        std::fs::write(partial_path(&out), format!("{complete}{cut}")).expect("partial");
        let (writer, done) = TableWriter::open(&out, &cols, true).expect("resumes");
        drop(writer);
        assert_eq!(done.keys().copied().collect::<Vec<_>>(), vec![0, 1]);
        let left = std::fs::read_to_string(partial_path(&out)).expect("partial");
        assert_eq!(
            left, complete,
            "the cut-off line is gone, the rest untouched"
        );
    }
}
