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

/// `points` simplified (Ramer–Douglas–Peucker) so that no dropped point lies farther than
/// `tolerance` from the polyline that is kept, distances measured after scaling x and y by
/// `scale` (pixels per unit, so `tolerance` is in pixels). The first and last points stay.
/// A line with a non-finite coordinate comes back unchanged.
pub fn simplify(points: &[[f64; 2]], scale: [f64; 2], tolerance: f64) -> Vec<[f64; 2]> {
    let finite = points.iter().all(|p| p[0].is_finite() && p[1].is_finite());
    if points.len() < 3 || !finite || !(scale[0].is_finite() && scale[1].is_finite()) {
        return points.to_vec();
    }
    let screen: Vec<[f64; 2]> = points
        .iter()
        .map(|p| [p[0] * scale[0], p[1] * scale[1]])
        .collect();
    let mut keep = vec![false; points.len()];
    keep[0] = true;
    keep[points.len() - 1] = true;
    let mut stack = vec![(0, points.len() - 1)];
    let tol2 = tolerance * tolerance;
    while let Some((a, b)) = stack.pop() {
        if b <= a + 1 {
            continue;
        }
        let (pa, pb) = (screen[a], screen[b]);
        let d = [pb[0] - pa[0], pb[1] - pa[1]];
        let len2 = d[0] * d[0] + d[1] * d[1];
        let (mut worst, mut worst_d2) = (a, -1.0);
        for (i, q) in screen.iter().enumerate().take(b).skip(a + 1) {
            let v = [q[0] - pa[0], q[1] - pa[1]];
            let d2 = if len2 > 0.0 {
                let cross = v[0] * d[1] - v[1] * d[0];
                cross * cross / len2
            } else {
                v[0] * v[0] + v[1] * v[1]
            };
            if d2 > worst_d2 {
                (worst, worst_d2) = (i, d2);
            }
        }
        if worst_d2 > tol2 {
            keep[worst] = true;
            stack.push((a, worst));
            stack.push((worst, b));
        }
    }
    points
        .iter()
        .zip(keep)
        .filter_map(|(p, k)| k.then_some(*p))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_straight_line_keeps_only_its_ends_and_a_corner_survives() {
        let line: Vec<[f64; 2]> = (0..100).map(|i| [i as f64, 2.0 * i as f64]).collect();
        assert_eq!(
            simplify(&line, [1.0, 1.0], 0.5),
            vec![[0.0, 0.0], [99.0, 198.0]]
        );
        let mut corner: Vec<[f64; 2]> = (0..50).map(|i| [i as f64, 0.0]).collect();
        corner.extend((0..50).map(|i| [50.0 + i as f64, i as f64]));
        let kept = simplify(&corner, [1.0, 1.0], 0.5);
        assert!(kept.len() <= 4, "{kept:?}");
        assert!(
            kept.iter()
                .any(|p| (p[0] - 49.0).abs() <= 1.0 && p[1] <= 1.0)
        );
    }

    #[test]
    fn no_dropped_point_is_farther_than_the_tolerance_in_pixels() {
        let p: Vec<[f64; 2]> = (0..2000)
            .map(|i| {
                let t = i as f64 * 0.005;
                [
                    t,
                    (t * 2.0 * std::f64::consts::PI * 2.0).sin() * 20.0 * (-0.2 * t).exp(),
                ]
            })
            .collect();
        // 10 s over 400 px, 50 degrees over 200 px.
        let scale = [40.0, 4.0];
        let kept = simplify(&p, scale, 0.5);
        assert!(kept.len() < p.len() / 3, "{} of {}", kept.len(), p.len());
        for q in &p {
            // Distance in pixels from q to the kept segment around it.
            let i = kept
                .partition_point(|k| k[0] < q[0])
                .clamp(1, kept.len() - 1);
            let (a, b) = (kept[i - 1], kept[i]);
            let (ax, ay, bx, by) = (
                a[0] * scale[0],
                a[1] * scale[1],
                b[0] * scale[0],
                b[1] * scale[1],
            );
            let (qx, qy) = (q[0] * scale[0], q[1] * scale[1]);
            let (dx, dy) = (bx - ax, by - ay);
            let cross = (qx - ax) * dy - (qy - ay) * dx;
            let d = cross.abs() / (dx * dx + dy * dy).sqrt();
            assert!(d <= 0.5 + 1e-9, "{d} px at t = {}", q[0]);
        }
    }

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
