//! Output files written atomically: the data goes to a temporary file beside the target and is
//! renamed into place only when complete, so a failed run never leaves a half-written file.

use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// An output file could not be created or written.
#[derive(Debug, thiserror::Error)]
#[error("cannot write {}: {message}", path.display())]
pub struct OutputError {
    /// The file asked for.
    pub path: PathBuf,
    /// What went wrong.
    pub message: String,
}

impl OutputError {
    fn new(path: &Path, e: impl std::fmt::Display) -> Self {
        Self {
            path: path.to_path_buf(),
            message: e.to_string(),
        }
    }
}

/// A file being written; invisible under its name until [`AtomicFile::commit`].
pub struct AtomicFile {
    target: PathBuf,
    writer: BufWriter<tempfile::NamedTempFile>,
}

impl AtomicFile {
    /// Opens a temporary file in the target's folder. Fails at once (before any long
    /// computation) if the folder does not exist or is not writable, or the target is a folder.
    pub fn create(path: &Path) -> Result<Self, OutputError> {
        if path.is_dir() {
            return Err(OutputError::new(path, "is a folder, expected a file name"));
        }
        let dir = match path.parent() {
            Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
            _ => PathBuf::from("."),
        };
        if !dir.is_dir() {
            return Err(OutputError::new(
                path,
                format!("folder {} does not exist", dir.display()),
            ));
        }
        let temp = tempfile::Builder::new()
            .prefix(".acmlab-")
            .suffix(".part")
            .tempfile_in(&dir)
            .map_err(|e| OutputError::new(path, e))?;
        Ok(Self {
            target: path.to_path_buf(),
            writer: BufWriter::new(temp),
        })
    }

    /// The target path.
    pub fn path(&self) -> &Path {
        &self.target
    }

    /// Flushes and renames the file into place.
    pub fn commit(self) -> Result<(), OutputError> {
        let target = self.target;
        let temp = self
            .writer
            .into_inner()
            .map_err(|e| OutputError::new(&target, e.error()))?;
        temp.as_file()
            .sync_all()
            .map_err(|e| OutputError::new(&target, e))?;
        temp.persist(&target)
            .map_err(|e| OutputError::new(&target, e.error))?;
        make_readable(&target);
        Ok(())
    }

    /// Writes `bytes` and commits in one go.
    pub fn write_all_and_commit(mut self, bytes: &[u8]) -> Result<(), OutputError> {
        let target = self.target.clone();
        self.write_all(bytes)
            .map_err(|e| OutputError::new(&target, e))?;
        self.commit()
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.writer.write(buf)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        self.writer.flush()
    }
}

/// Named columns of numbers: time series and sweep results, written as CSV.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Table {
    /// Column names (with unit suffixes, e.g. `t_s`).
    pub columns: Vec<String>,
    /// Rows, each as long as `columns`.
    pub rows: Vec<Vec<f64>>,
}

impl Table {
    /// An empty table with these columns.
    pub fn new<S: Into<String>>(columns: impl IntoIterator<Item = S>) -> Self {
        Self {
            columns: columns.into_iter().map(Into::into).collect(),
            rows: Vec::new(),
        }
    }

    /// Index of a column by name.
    pub fn column_index(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c == name)
    }

    /// A column's values by name.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.column_index(name)?;
        Some(self.rows.iter().map(|r| r[i]).collect())
    }

    /// Writes the table as CSV (shortest round-trip number format).
    pub fn write_csv(&self, out: impl Write) -> Result<(), csv::Error> {
        let mut w = csv::Writer::from_writer(out);
        w.write_record(&self.columns)?;
        let mut buf = Vec::with_capacity(self.columns.len());
        for row in &self.rows {
            buf.clear();
            buf.extend(row.iter().map(|&v| format_number(v)));
            w.write_record(&buf)?;
        }
        w.flush()?;
        Ok(())
    }

    /// Writes the table to `path` atomically.
    pub fn save_csv(&self, file: AtomicFile) -> Result<(), OutputError> {
        let path = file.path().to_path_buf();
        let mut file = file;
        self.write_csv(&mut file)
            .map_err(|e| OutputError::new(&path, e))?;
        file.commit()
    }
}

/// Shortest round-trip text of a number; scientific notation for very small or large magnitudes.
pub fn format_number(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 || (1e-3..1e7).contains(&a) || !v.is_finite() {
        v.to_string()
    } else {
        format!("{v:e}")
    }
}

/// Gives a finished output file the usual rw-r--r-- (temporary files are created private).
pub fn make_readable(path: &Path) {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let _ = std::fs::set_permissions(path, std::fs::Permissions::from_mode(0o644));
    }
    #[cfg(not(unix))]
    let _ = path;
}
