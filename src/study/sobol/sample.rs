//! Saltelli's sample of the unit cube: N base points of two independent matrices A and B
//! (dimensions 0…D−1 and D…2D−1 of an Owen-scrambled Sobol sequence), each expanded in
//! SALib's row order — A, the D matrices A with column j from B, with second order the D
//! matrices B with column j from A, then B.

/// Rows per base point: D + 2, or 2·D + 2 with second order.
pub fn saltelli_rows(num_vars: usize, second_order: bool) -> usize {
    if second_order {
        2 * num_vars + 2
    } else {
        num_vars + 2
    }
}

/// The sample, N·rows × D values in [0, 1), row by row, with scramble `seed`.
pub fn saltelli_sample(n: usize, num_vars: usize, second_order: bool, seed: u32) -> Vec<Vec<f64>> {
    let d = num_vars;
    let mut out = Vec::with_capacity(n * saltelli_rows(d, second_order));
    for i in 0..n {
        let point = |dim: usize| f64::from(sobol_burley::sample(i as u32, dim as u32, seed));
        let a: Vec<f64> = (0..d).map(point).collect();
        let b: Vec<f64> = (d..2 * d).map(point).collect();
        out.push(a.clone());
        for j in 0..d {
            let mut ab = a.clone();
            ab[j] = b[j];
            out.push(ab);
        }
        if second_order {
            for j in 0..d {
                let mut ba = b.clone();
                ba[j] = a[j];
                out.push(ba);
            }
        }
        out.push(b);
    }
    out
}
