//! Measured flap angles (e.g. exported from an optical system such as GOM PONTOS): a CSV of
//! time and angle, with or without a header, comma or semicolon separated, decimal commas
//! tolerated. Bad lines are reported with their number.

use std::path::Path;

/// A measured series.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Measured {
    /// Times, s (increasing).
    pub t_s: Vec<f64>,
    /// Flap angles, °.
    pub angle_deg: Vec<f64>,
}

/// Why a measurement file could not be read.
#[derive(Debug, thiserror::Error)]
pub enum MeasuredError {
    /// The file could not be read.
    #[error("cannot read {path}: {message}")]
    Read {
        /// File.
        path: String,
        /// OS message.
        message: String,
    },
    /// A line is malformed.
    #[error("{path}, line {line}: {message}")]
    Line {
        /// File.
        path: String,
        /// 1-based line number.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// Too little data.
    #[error("{path}: {message}")]
    Data {
        /// File.
        path: String,
        /// What is wrong.
        message: String,
    },
}

/// A field as a message shows it: on one line (a quoted field may hold line breaks), at most
/// 60 characters.
fn shown(field: &str) -> String {
    let one: String = field.escape_debug().collect();
    match one.char_indices().nth(60) {
        Some((i, _)) => format!("{}…", &one[..i]),
        None => one,
    }
}

fn parse_number(field: &str, decimal_comma: bool) -> Option<f64> {
    let f = field.trim().trim_matches('"');
    let f = if decimal_comma {
        f.replace(',', ".")
    } else {
        f.to_string()
    };
    f.parse::<f64>().ok().filter(|v| v.is_finite())
}

/// The field separator of a file: `;` or tab when the first data line has one (then commas
/// are decimal commas), else `,`; `text` is the file's start up to its first data line.
fn sniff_delimiter(text: &str) -> (u8, bool) {
    let first = text
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with('#'))
        .unwrap_or("");
    if first.contains(';') {
        (b';', true)
    } else if first.contains('\t') {
        (b'\t', true)
    } else {
        (b',', false)
    }
}

/// Most data rows a measurement may have (about 5.5 h at 100 Hz, 33 min at 1 kHz).
pub const MAX_MEASURED_ROWS: usize = 2_000_000;

/// Parses measurement text (read with the `csv` crate): time in the first column, the angle in
/// the second, or in the column a header names `flap_deg` (acmlab's own CSV) or `angle_deg`;
/// `origin` names it in messages.
pub fn parse_measured(text: &str, origin: &str) -> Result<Measured, MeasuredError> {
    parse_measured_from(text.as_bytes(), origin)
}

/// The lines of `reader` up to and with its first data line (not empty, not a `#` comment),
/// read to choose the delimiter; the rest is left in `reader`.
fn read_to_first_data_line(reader: &mut impl std::io::BufRead) -> std::io::Result<Vec<u8>> {
    let mut prefix = Vec::new();
    loop {
        let start = prefix.len();
        if reader.read_until(b'\n', &mut prefix)? == 0 {
            return Ok(prefix);
        }
        let line = String::from_utf8_lossy(&prefix[start..]);
        let line = line.trim();
        if !line.is_empty() && !line.starts_with('#') {
            return Ok(prefix);
        }
    }
}

/// Parses a measurement streamed from `reader`, at most [`MAX_MEASURED_ROWS`] rows; `origin`
/// names it in messages.
pub fn parse_measured_from(
    reader: impl std::io::BufRead,
    origin: &str,
) -> Result<Measured, MeasuredError> {
    parse_rows(reader, origin, MAX_MEASURED_ROWS)
}

fn parse_rows(
    mut reader: impl std::io::BufRead,
    origin: &str,
    max_rows: usize,
) -> Result<Measured, MeasuredError> {
    let mut out = Measured::default();
    let line_err = |line: usize, message: String| MeasuredError::Line {
        path: origin.to_string(),
        line,
        message,
    };
    let prefix = read_to_first_data_line(&mut reader).map_err(|e| MeasuredError::Read {
        path: origin.to_string(),
        message: e.to_string(),
    })?;
    let (delimiter, decimal_comma) = sniff_delimiter(&String::from_utf8_lossy(&prefix));
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .delimiter(delimiter)
        .comment(Some(b'#'))
        .flexible(true)
        .trim(csv::Trim::All)
        .from_reader(std::io::Read::chain(prefix.as_slice(), reader));
    let mut header_seen = false;
    // The angle's column: the second, unless the header names one (acmlab's own CSV has
    // `flap_deg` after the voltage and strokes, a tracker's may have `angle_deg` anywhere).
    let mut angle_column = 1;
    for record in reader.records() {
        let record = record.map_err(|e| {
            let line = e.position().map_or(0, |p| p.line() as usize);
            line_err(line, e.to_string())
        })?;
        let line = record.position().map_or(0, |p| p.line() as usize);
        if record.iter().all(str::is_empty) {
            continue;
        }
        if !header_seen
            && out.t_s.is_empty()
            && parse_number(&record[0], decimal_comma).is_none()
            && let Some(i) = record
                .iter()
                .position(|c| matches!(c.trim_matches('"'), "flap_deg" | "angle_deg"))
            && i > 0
        {
            angle_column = i;
        }
        if record.len() <= angle_column {
            return Err(line_err(
                line,
                format!(
                    "expected {} columns (time s first, the angle ° in column {}), found '{}'",
                    angle_column + 1,
                    angle_column + 1,
                    shown(&record.iter().collect::<Vec<_>>().join(" "))
                ),
            ));
        }
        // A tracker that lost the marker writes NaN or nothing: kept as a masked sample.
        let lost = |f: &str| {
            let f = f.trim().trim_matches('"');
            f.is_empty() || f.eq_ignore_ascii_case("nan")
        };
        let angle = match parse_number(&record[angle_column], decimal_comma) {
            Some(a) => Some(a),
            None if lost(&record[angle_column]) && (header_seen || !out.t_s.is_empty()) => {
                Some(f64::NAN)
            }
            None => None,
        };
        match (parse_number(&record[0], decimal_comma), angle) {
            (Some(_), Some(_)) if out.t_s.len() >= max_rows => {
                return Err(MeasuredError::Data {
                    path: origin.to_string(),
                    message: format!(
                        "more than {max_rows} data rows, the limit of a measurement: resample it or cut it to the burst"
                    ),
                });
            }
            (Some(t), Some(a)) => {
                if let Some(&last) = out.t_s.last()
                    && t <= last
                {
                    return Err(line_err(
                        line,
                        format!("time {t} s does not increase (previous {last} s)"),
                    ));
                }
                out.t_s.push(t);
                out.angle_deg.push(a);
            }
            _ if !header_seen && out.t_s.is_empty() => header_seen = true,
            _ => {
                return Err(line_err(
                    line,
                    format!(
                        "'{}' and '{}' are not both numbers",
                        shown(&record[0]),
                        shown(&record[angle_column])
                    ),
                ));
            }
        }
    }
    if out.angle_deg.iter().filter(|a| a.is_finite()).count() < 4 {
        return Err(MeasuredError::Data {
            path: origin.to_string(),
            message: format!(
                "only {} data rows with an angle; need at least 4",
                out.angle_deg.iter().filter(|a| a.is_finite()).count()
            ),
        });
    }
    Ok(out)
}

impl Measured {
    /// A measurement from arrays of times (s) and angles (°) as a notebook holds them, by the
    /// rules of a file: equal lengths, finite increasing times, angles finite or NaN (a lost
    /// marker, masked), at least 4 angles and at most [`MAX_MEASURED_ROWS`] rows; `origin`
    /// names it in messages and sample `i` is reported as row `i`.
    pub fn from_arrays(
        t_s: &[f64],
        angle_deg: &[f64],
        origin: &str,
    ) -> Result<Self, MeasuredError> {
        let data = |message: String| MeasuredError::Data {
            path: origin.to_string(),
            message,
        };
        if t_s.len() != angle_deg.len() {
            return Err(data(format!(
                "{} times but {} angles: the two arrays must be equally long",
                t_s.len(),
                angle_deg.len()
            )));
        }
        if t_s.len() > MAX_MEASURED_ROWS {
            return Err(data(format!(
                "more than {MAX_MEASURED_ROWS} data rows, the limit of a measurement: resample it or cut it to the burst"
            )));
        }
        for (i, (&t, &a)) in t_s.iter().zip(angle_deg).enumerate() {
            let row = |message: String| MeasuredError::Line {
                path: origin.to_string(),
                line: i,
                message,
            };
            if !t.is_finite() {
                return Err(row(format!("time {t} s is not a finite number")));
            }
            if a.is_infinite() {
                return Err(row(format!(
                    "angle {a}° is not finite (NaN marks a lost sample)"
                )));
            }
            if i > 0 && t <= t_s[i - 1] {
                return Err(row(format!(
                    "time {t} s does not increase (previous {} s)",
                    t_s[i - 1]
                )));
            }
        }
        let n = angle_deg.iter().filter(|a| a.is_finite()).count();
        if n < 4 {
            return Err(data(format!(
                "only {n} data rows with an angle; need at least 4"
            )));
        }
        Ok(Self {
            t_s: t_s.to_vec(),
            angle_deg: angle_deg.to_vec(),
        })
    }
}

/// Reads a measurement file.
pub fn load_measured(path: &Path) -> Result<Measured, MeasuredError> {
    let origin = path.display().to_string();
    let read_err = |e: std::io::Error| MeasuredError::Read {
        path: origin.clone(),
        message: e.to_string(),
    };
    let file = crate::model::load::open_regular_file(path, MAX_MEASURED_BYTES).map_err(read_err)?;
    // Streamed: a file that grows while it is read stops at the limit (one byte past it is
    // an error, not a silently cut measurement).
    let limited = std::io::Read::take(file, MAX_MEASURED_BYTES + 1);
    let mut counted = CountingReader {
        inner: std::io::BufReader::new(limited),
        bytes: 0,
    };
    let measured = parse_measured_from(&mut counted, &origin)?;
    if counted.bytes > MAX_MEASURED_BYTES {
        return Err(read_err(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            format!("grew over the limit of {MAX_MEASURED_BYTES} bytes while read"),
        )));
    }
    Ok(measured)
}

/// A buffered reader that counts the bytes handed out.
struct CountingReader<R> {
    inner: R,
    bytes: u64,
}

impl<R: std::io::BufRead> std::io::Read for CountingReader<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.bytes += n as u64;
        Ok(n)
    }
}

impl<R: std::io::BufRead> std::io::BufRead for CountingReader<R> {
    fn fill_buf(&mut self) -> std::io::Result<&[u8]> {
        self.inner.fill_buf()
    }
    fn consume(&mut self, amount: usize) {
        self.bytes += amount as u64;
        self.inner.consume(amount);
    }
}

/// Largest measurement file read, bytes (the rows are limited too, [`MAX_MEASURED_ROWS`]).
pub const MAX_MEASURED_BYTES: u64 = 64 << 20;

/// Linear interpolation of (t, y) at `at` (clamped to the ends).
pub fn interpolate(t: &[f64], y: &[f64], at: f64) -> f64 {
    if t.is_empty() {
        return f64::NAN;
    }
    let i = t.partition_point(|&x| x < at);
    if i == 0 {
        return y[0];
    }
    if i >= t.len() {
        return y[t.len() - 1];
    }
    let (t0, t1) = (t[i - 1], t[i]);
    let w = if t1 > t0 { (at - t0) / (t1 - t0) } else { 0.0 };
    y[i - 1] + w * (y[i] - y[i - 1])
}

/// RMS difference between a measured series (shifted by `offset_s`) and a simulated one at
/// the measured times that fall inside the simulated span, °.
pub fn rms_difference(
    measured: &Measured,
    offset_s: f64,
    sim_t: &[f64],
    sim_y: &[f64],
) -> Option<f64> {
    let (lo, hi) = (*sim_t.first()?, *sim_t.last()?);
    let mut sum = 0.0;
    let mut n = 0usize;
    for (&t, &a) in measured.t_s.iter().zip(&measured.angle_deg) {
        let ts = t + offset_s;
        if (lo..=hi).contains(&ts) && a.is_finite() {
            let d = a - interpolate(sim_t, sim_y, ts);
            sum += d * d;
            n += 1;
        }
    }
    (n > 0).then(|| (sum / n as f64).sqrt())
}

/// The time shift within `range_s` (measured t + offset = simulated t) that makes the RMS
/// difference smallest, with that RMS, s and °: a scan in 10 ms steps, then a golden-section
/// search between the neighbours of the best step. Shifts that leave fewer than half of the
/// measured samples inside the simulated span are not considered. None without overlap.
pub fn best_offset(
    measured: &Measured,
    sim_t: &[f64],
    sim_y: &[f64],
    range_s: (f64, f64),
) -> Option<(f64, f64)> {
    let (lo, hi) = (*sim_t.first()?, *sim_t.last()?);
    let enough = measured.t_s.len().div_ceil(2);
    let cost = |offset: f64| -> f64 {
        let inside = measured
            .t_s
            .iter()
            .filter(|&&t| (lo..=hi).contains(&(t + offset)))
            .count();
        if inside < enough {
            return f64::INFINITY;
        }
        rms_difference(measured, offset, sim_t, sim_y).unwrap_or(f64::INFINITY)
    };
    const STEP_S: f64 = 0.01;
    let steps = ((range_s.1 - range_s.0) / STEP_S).ceil().max(0.0) as usize;
    let (mut best, mut best_cost) = (range_s.0, f64::INFINITY);
    for i in 0..=steps {
        let offset = (range_s.0 + i as f64 * STEP_S).min(range_s.1);
        let c = cost(offset);
        if c < best_cost {
            (best, best_cost) = (offset, c);
        }
    }
    if !best_cost.is_finite() {
        return None;
    }
    let (mut a, mut b) = (
        (best - STEP_S).max(range_s.0),
        (best + STEP_S).min(range_s.1),
    );
    let golden = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..40 {
        let (c, d) = (b - golden * (b - a), a + golden * (b - a));
        if cost(c) < cost(d) {
            b = d;
        } else {
            a = c;
        }
    }
    let refined = 0.5 * (a + b);
    let refined_cost = cost(refined);
    Some(if refined_cost <= best_cost {
        (refined, refined_cost)
    } else {
        (best, best_cost)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_header_naming_the_angle_picks_its_column() {
        let rows = |f: &dyn Fn(usize) -> String| (0..5).map(f).collect::<String>();
        let own = format!(
            "t_s,voltage_v,x3_m,flap_deg\n{}",
            rows(&|i| format!("{i},{},0,{}\n", 10 * i, 0.5 * i as f64))
        );
        let m = parse_measured(&own, "own").expect("acmlab's CSV");
        assert_eq!(m.angle_deg, vec![0.0, 0.5, 1.0, 1.5, 2.0]);
        let tracker = format!(
            "time;frame;angle_deg\n{}",
            rows(&|i| format!("{i};{};{:.2}\n", i + 1, 0.25 * i as f64).replace('.', ","))
        );
        let m = parse_measured(&tracker, "tracker").expect("a tracker's CSV");
        assert_eq!(m.angle_deg, vec![0.0, 0.25, 0.5, 0.75, 1.0]);
        let plain = format!("time,angle\n{}", rows(&|i| format!("{i},{}\n", i + 3)));
        let m = parse_measured(&plain, "plain").expect("two columns");
        assert_eq!(m.angle_deg, vec![3.0, 4.0, 5.0, 6.0, 7.0]);
    }

    #[test]
    fn a_measurement_over_64_mib_is_refused_before_it_is_read() {
        // The book's bound (book/src/calibration.md), as a number here: a sparse file one byte over 64 MiB.
        let dir = tempfile::tempdir().expect("tmp");
        let path = dir.path().join("huge.csv");
        std::fs::File::create(&path)
            .and_then(|f| f.set_len(64 * 1024 * 1024 + 1))
            .expect("sparse file");
        let e = load_measured(&path).expect_err("refused").to_string();
        assert!(e.contains("over the limit"), "{e}");
        // And one byte under it is read (and refused for what it holds, not its size).
        std::fs::File::create(&path)
            .and_then(|f| f.set_len(1024))
            .expect("small file");
        let e = load_measured(&path)
            .map(|_| ())
            .expect_err("no rows")
            .to_string();
        assert!(!e.contains("over the limit"), "{e}");
    }

    /// An endless stream of rows `i·0.01,1`, made as it is read (nothing is held in memory).
    struct EndlessRows {
        next: u64,
        line: Vec<u8>,
        at: usize,
    }

    impl std::io::Read for EndlessRows {
        fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
            if self.at == self.line.len() {
                self.line = format!("{},1\n", self.next as f64 * 0.01).into_bytes();
                self.next += 1;
                self.at = 0;
            }
            let n = buf.len().min(self.line.len() - self.at);
            buf[..n].copy_from_slice(&self.line[self.at..self.at + n]);
            self.at += n;
            Ok(n)
        }
    }

    #[test]
    fn a_stream_longer_than_the_row_limit_stops_there_with_the_limit_named() {
        let rows = EndlessRows {
            next: 0,
            line: b"time_s,angle_deg\n".to_vec(),
            at: 0,
        };
        let e = parse_rows(std::io::BufReader::new(rows), "tracker", 1000)
            .expect_err("an endless stream is refused");
        assert!(e.to_string().contains("more than 1000 data rows"), "{e}");
        let ok = parse_rows(
            "time_s,angle_deg\n0,1\n0.01,2\n0.02,3\n0.03,4\n".as_bytes(),
            "tracker",
            4,
        )
        .expect("four rows are within a limit of four");
        assert_eq!(ok.t_s.len(), 4);
    }

    #[test]
    fn reads_comma_files_with_a_header() {
        let m = parse_measured(
            "t_s,angle_deg\n0,0\n0.01,0.5\n0.02,1.0\n0.03,1.5\n",
            "a.csv",
        )
        .expect("parses");
        assert_eq!(m.t_s.len(), 4);
        assert_eq!(m.angle_deg[3], 1.5);
    }

    #[test]
    fn reads_semicolons_with_decimal_commas_and_no_header() {
        let m = parse_measured("0;0\n0,01;0,5\n0,02;1,25\n0,03;1,5\n", "b.csv").expect("parses");
        assert_eq!(m.t_s[1], 0.01);
        assert_eq!(m.angle_deg[2], 1.25);
    }

    #[test]
    fn a_bad_line_is_reported_with_its_number() {
        let e = parse_measured("t,a\n0,0\n0.01,x\n", "c.csv").expect_err("bad");
        assert!(e.to_string().contains("c.csv, line 3"), "{e}");
        let e =
            parse_measured("0,0\n0.02,1\n0.01,2\n0.03,3\n", "d.csv").expect_err("not increasing");
        assert!(
            e.to_string().contains("line 3") && e.to_string().contains("does not increase"),
            "{e}"
        );
        let e = parse_measured("0,0\n", "e.csv").expect_err("short");
        assert!(e.to_string().contains("need at least 4"), "{e}");
    }

    #[test]
    fn rms_difference_is_zero_for_the_same_signal_and_sees_an_offset() {
        let t: Vec<f64> = (0..200).map(|i| i as f64 * 0.01).collect();
        let y: Vec<f64> = t.iter().map(|t| (6.0 * t).sin()).collect();
        let m = Measured {
            t_s: t.clone(),
            angle_deg: y.clone(),
        };
        assert!(rms_difference(&m, 0.0, &t, &y).expect("overlap") < 1e-12);
        assert!(rms_difference(&m, 0.05, &t, &y).expect("overlap") > 0.1);
    }

    #[test]
    fn the_best_offset_recovers_a_known_time_shift() {
        let t: Vec<f64> = (0..400).map(|i| i as f64 * 0.01).collect();
        let y: Vec<f64> = t
            .iter()
            .map(|t| (3.0 * t).sin() * (-0.3 * t).exp())
            .collect();
        // The "measurement" was recorded 0.237 s late: measured t = simulated t + 0.237.
        let m = Measured {
            t_s: t.iter().map(|t| t + 0.237).collect(),
            angle_deg: y.clone(),
        };
        let (offset, rms) = best_offset(&m, &t, &y, (-1.0, 1.0)).expect("overlap");
        assert!((offset + 0.237).abs() < 1e-3, "offset {offset}");
        assert!(rms < 1e-3, "rms {rms}");
    }
}
