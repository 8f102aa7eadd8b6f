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
    /// Checks that `path` can be written, as [`AtomicFile::create`] does, leaving nothing
    /// behind: for an output a command writes only at its end (a chart after a study).
    pub fn check_writable(path: &Path) -> Result<(), OutputError> {
        Self::create(path).map(drop)
    }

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
    ///
    /// No fsync before the rename: it protects only against a power loss, and cost more than
    /// half the run's own time for a 28-s CSV on ext4 (0.15 s of 0.39 s); the rename alone
    /// keeps a failed or killed run from leaving a half-written file, and ext4 (`auto_da_alloc`)
    /// and most file systems flush a file replaced by rename before the rename lands.
    pub fn commit(self) -> Result<(), OutputError> {
        let target = self.target;
        let temp = self
            .writer
            .into_inner()
            .map_err(|e| OutputError::new(&target, e.error()))?;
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

    /// Writes the table as CSV (shortest round-trip number format, see [`format_number`]):
    /// the header through the csv writer (quoting), the rows formatted with `ryu` straight
    /// into the output (numbers never need quoting).
    pub fn write_csv(&self, out: impl Write) -> Result<(), csv::Error> {
        self.write_delimited(out, b',', false)
    }

    /// Writes the table for a spreadsheet: a first line `# title` (what the run was: its
    /// scene), then the header and the rows with the style's field separator and decimal mark
    /// (`;` and `,` for German spreadsheets). [`Spreadsheet::Plain`] is [`Table::write_csv`].
    pub fn write_csv_for(
        &self,
        out: impl Write,
        style: Spreadsheet,
        title: &str,
    ) -> Result<(), csv::Error> {
        if style == Spreadsheet::Plain {
            return self.write_csv(out);
        }
        let mut out = out;
        let title: String = title.chars().filter(|c| *c != '\n' && *c != '\r').collect();
        writeln!(out, "# {title}")?;
        self.write_delimited(out, style.delimiter(), style.decimal_comma())
    }

    /// The header through the csv writer (quoting), the rows formatted with `ryu` straight
    /// into the output (numbers never need quoting), fields separated by `delimiter`.
    fn write_delimited(
        &self,
        out: impl Write,
        delimiter: u8,
        decimal_comma: bool,
    ) -> Result<(), csv::Error> {
        let mut w = csv::WriterBuilder::new()
            .delimiter(delimiter)
            .from_writer(out);
        w.write_record(&self.columns)?;
        w.flush()?;
        let mut out = w
            .into_inner()
            .map_err(|e| csv::Error::from(e.into_error()))?;
        // A long table's second half is formatted on another thread meanwhile (the numbers are
        // most of the time a default run's CSV takes); the bytes are the same.
        let rows = &self.rows[..];
        if rows.len() >= PARALLEL_ROWS {
            let (first, second) = rows.split_at(rows.len() / 2);
            let second_text = std::thread::scope(|scope| {
                let later = scope.spawn(|| format_rows(second, delimiter, decimal_comma));
                let first_text = format_rows(first, delimiter, decimal_comma);
                out.write_all(&first_text)?;
                Ok::<_, std::io::Error>(
                    later
                        .join()
                        .unwrap_or_else(|_| format_rows(second, delimiter, decimal_comma)),
                )
            })?;
            out.write_all(&second_text)?;
        } else {
            out.write_all(&format_rows(rows, delimiter, decimal_comma))?;
        }
        out.flush()?;
        Ok(())
    }

    /// Writes the table for a spreadsheet to `file` atomically (see [`Table::write_csv_for`]).
    pub fn save_csv_for(
        &self,
        file: AtomicFile,
        style: Spreadsheet,
        title: &str,
    ) -> Result<(), OutputError> {
        let path = file.path().to_path_buf();
        let mut file = file;
        self.write_csv_for(&mut file, style, title)
            .map_err(|e| OutputError::new(&path, e))?;
        file.commit()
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

/// How a table's CSV is written: plain (a program's: `,` and `.`, no title line), or for a
/// spreadsheet in English (`,` and `.`) or German (`;` and a decimal comma), each with a title
/// line saying what the run was.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Spreadsheet {
    /// As programs read it (the default).
    #[default]
    Plain,
    /// `,` between fields, `.` as the decimal mark, a `# title` line.
    English,
    /// `;` between fields, `,` as the decimal mark, a `# title` line.
    German,
}

impl Spreadsheet {
    /// `plain`, `en` or `de`.
    pub fn parse(text: &str) -> Result<Self, String> {
        match text {
            "plain" => Ok(Self::Plain),
            "en" => Ok(Self::English),
            "de" => Ok(Self::German),
            other => Err(format!("'{other}': allowed plain, en, de")),
        }
    }

    /// The field separator.
    pub fn delimiter(self) -> u8 {
        match self {
            Self::German => b';',
            _ => b',',
        }
    }

    /// Whether numbers are written with a decimal comma.
    pub fn decimal_comma(self) -> bool {
        self == Self::German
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

/// Rows from which [`Table::write_delimited`] formats the table's halves on two threads.
const PARALLEL_ROWS: usize = 4096;

/// The text of `rows`, each number [`push_number`]'s (a decimal comma if asked), fields
/// separated by `delimiter`, each row ended by a newline.
fn format_rows(rows: &[Vec<f64>], delimiter: u8, decimal_comma: bool) -> Vec<u8> {
    let width = rows.first().map_or(0, Vec::len);
    let mut text = Vec::with_capacity(rows.len() * (16 * width + 1));
    let mut ryu = ryu::Buffer::new();
    for row in rows {
        for (i, &v) in row.iter().enumerate() {
            if i > 0 {
                text.push(delimiter);
            }
            let start = text.len();
            push_number(&mut text, &mut ryu, v);
            if decimal_comma {
                for c in &mut text[start..] {
                    if *c == b'.' {
                        *c = b',';
                    }
                }
            }
        }
        text.push(b'\n');
    }
    text
}

/// Appends [`format_number`]'s text of `v` to `out`, from `ryu`'s shortest digits (the same
/// digits as Rust's own shortest formatting, about three times faster).
pub fn push_number(out: &mut Vec<u8>, ryu: &mut ryu::Buffer, v: f64) {
    if !v.is_finite() || v == 0.0 {
        out.extend_from_slice(v.to_string().as_bytes());
        return;
    }
    if v < 0.0 {
        out.push(b'-');
    }
    let text = ryu.format_finite(v.abs()).as_bytes();
    // ryu gives "123.45", "0.00012" or "1.2345e-7": split into digits D and exponent E with
    // |v| = 0.D × 10^E.
    let (mantissa, exp) = match text.iter().position(|&c| c == b'e') {
        Some(i) => (&text[..i], parse_exponent(&text[i + 1..])),
        None => (text, 0),
    };
    let mut digits = [0u8; 40];
    let mut len = 0;
    let mut point = None;
    for &c in mantissa {
        if c == b'.' {
            point = Some(len);
        } else if len < digits.len() {
            digits[len] = c;
            len += 1;
        }
    }
    let mut e = exp + point.unwrap_or(len) as i32;
    // Strip leading zeros (shifting the exponent) and trailing zeros.
    let mut start = 0;
    while start + 1 < len && digits[start] == b'0' {
        start += 1;
        e -= 1;
    }
    while len > start + 1 && digits[len - 1] == b'0' {
        len -= 1;
    }
    let d = &digits[start..len];
    let a = v.abs();
    if (1e-3..1e7).contains(&a) {
        // Rust's Display: plain decimal, no exponent.
        if e <= 0 {
            out.extend_from_slice(b"0.");
            out.extend(std::iter::repeat_n(b'0', (-e) as usize));
            out.extend_from_slice(d);
        } else if e as usize >= d.len() {
            out.extend_from_slice(d);
            out.extend(std::iter::repeat_n(b'0', e as usize - d.len()));
        } else {
            out.extend_from_slice(&d[..e as usize]);
            out.push(b'.');
            out.extend_from_slice(&d[e as usize..]);
        }
    } else {
        // Rust's LowerExp: d.ddde±x.
        out.push(d[0]);
        if d.len() > 1 {
            out.push(b'.');
            out.extend_from_slice(&d[1..]);
        }
        out.push(b'e');
        out.extend_from_slice((e - 1).to_string().as_bytes());
    }
}

fn parse_exponent(s: &[u8]) -> i32 {
    let (neg, digits) = match s.first() {
        Some(b'-') => (true, &s[1..]),
        Some(b'+') => (false, &s[1..]),
        _ => (false, s),
    };
    let n = digits
        .iter()
        .fold(0i32, |acc, &c| acc * 10 + i32::from(c.wrapping_sub(b'0')));
    if neg { -n } else { n }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ryu_numbers_are_written_as_format_number_writes_them() {
        let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut buf = ryu::Buffer::new();
        let mut specials = vec![
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.5,
            1e-3,
            9.999e-4,
            1e7,
            9_999_999.5,
            1e-7,
            1.5e-5,
            2e7,
            123.456,
            1e300,
            5e-324,
            0.1,
            100.0,
            1e6,
            f64::NAN,
            f64::INFINITY,
            -f64::INFINITY,
        ];
        for _ in 0..200_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            // Mostly plausible magnitudes, some random bit patterns.
            let v = if x.is_multiple_of(4) {
                f64::from_bits(x)
            } else {
                let m = (x >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
                m * 10f64.powi((x % 40) as i32 - 20)
            };
            specials.push(v);
        }
        let mut differ = 0;
        let total = specials.len();
        for v in specials {
            let mut out = Vec::new();
            push_number(&mut out, &mut buf, v);
            let (got, want) = (String::from_utf8_lossy(&out).to_string(), format_number(v));
            if got != want {
                // Only a tie between two shortest 17-digit texts may be broken differently:
                // the same length and notation, and the same number read back.
                differ += 1;
                assert_eq!(got.len(), want.len(), "{got} vs {want}");
                assert_eq!(got.contains('e'), want.contains('e'), "{got} vs {want}");
                assert_eq!(got.parse::<f64>().ok(), Some(v), "{got} vs {want}");
            }
        }
        assert!(differ * 100 < total, "{differ} of {total} differ");
    }
}
