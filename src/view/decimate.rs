//! Thinning a plotted line to what a screen can show: a min/max pair per pixel column, so peaks
//! survive (a plain every-n-th sample aliases them away) and a line costs at most two vertices
//! per column, whatever the length of the record.

/// `points` (x ascending) thinned to at most two points per column of `columns` equal columns
/// over their x range: in each column the minimum and the maximum, in the order they occur.
/// Lines shorter than `2 · columns` come back unchanged. Non-finite y values stay (a gap).
pub fn min_max_per_column(points: &[[f64; 2]], columns: usize) -> Vec<[f64; 2]> {
    let columns = columns.max(1);
    if points.len() <= 2 * columns {
        return points.to_vec();
    }
    let (x0, x1) = (points[0][0], points[points.len() - 1][0]);
    let width = x1 - x0;
    if width.is_nan() || width <= 0.0 {
        return points.to_vec();
    }
    let column_of = |x: f64| (((x - x0) / width * columns as f64) as usize).min(columns - 1);
    let mut out = Vec::with_capacity(2 * columns + 2);
    let mut start = 0;
    while start < points.len() {
        let c = column_of(points[start][0]);
        let mut end = start;
        let (mut lo, mut hi) = (start, start);
        while end < points.len() && column_of(points[end][0]) == c {
            if points[end][1] < points[lo][1] {
                lo = end;
            }
            if points[end][1] > points[hi][1] {
                hi = end;
            }
            end += 1;
        }
        let (first, second) = if lo <= hi { (lo, hi) } else { (hi, lo) };
        out.push(points[first]);
        if second != first {
            out.push(points[second]);
        }
        start = end;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_short_line_is_kept_as_it_is() {
        let p: Vec<[f64; 2]> = (0..10).map(|i| [i as f64, (i * i) as f64]).collect();
        assert_eq!(min_max_per_column(&p, 100), p);
    }

    #[test]
    fn a_long_line_keeps_every_column_s_extremes_within_two_points_per_column() {
        // 100 000 samples of a fast oscillation under a slow one: every-n-th thinning would
        // lose the envelope; min/max keeps it exactly.
        let p: Vec<[f64; 2]> = (0..100_000)
            .map(|i| {
                let t = i as f64 * 1e-4;
                [t, (t * 0.5).sin() + 0.1 * (t * 2000.0).sin()]
            })
            .collect();
        let thin = min_max_per_column(&p, 400);
        assert!(thin.len() <= 800, "{} points", thin.len());
        let max = |v: &[[f64; 2]]| v.iter().map(|q| q[1]).fold(f64::MIN, f64::max);
        let min = |v: &[[f64; 2]]| v.iter().map(|q| q[1]).fold(f64::MAX, f64::min);
        assert_eq!(max(&thin), max(&p));
        assert_eq!(min(&thin), min(&p));
        assert!(
            thin.windows(2).all(|w| w[0][0] <= w[1][0]),
            "x stays ordered"
        );
    }
}
