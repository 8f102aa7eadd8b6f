//! A constant loss factor η (frequency-independent structural damping) in the time domain: a
//! Prony series with a flat relaxation spectrum, three branches per decade over the band
//! widened by two decades each side, its height set so that the realised loss factor E''/E' is η
//! on average (in logarithm) over the band. A causal material cannot hold E''/E' constant with
//! E' constant (Kramers–Kronig): the storage modulus rises across the band by about
//! (2η/π)·ln(f_high/f_low), and the loss factor ripples; both are reported. The preset's
//! moduli are taken as the storage moduli at the band's geometric middle (E(1 + iη) there, as
//! an engineer quotes a loss factor), so the relaxed (static) springs are softer by
//! [`ConstantLoss::relaxed_ratio`].

use super::prony::{MaxwellBranch, complex_modulus_ratio};
use super::table::DampingTable;

/// Branches per decade of relaxation time.
const BRANCHES_PER_DECADE: f64 = 3.0;
/// Decades the spectrum reaches beyond the band on each side.
const WIDENING_DECADES: f64 = 2.0;
/// Refits of the spectrum's shape to the storage modulus it makes.
const SHAPE_ITERATIONS: usize = 6;
/// Frequencies sampled over the band for the fit and its error.
const SAMPLES: usize = 121;

/// The series realising a loss factor, with how well it does over its band.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ConstantLoss {
    /// The branches, relative to the relaxed stiffness.
    pub branches: Vec<MaxwellBranch>,
    /// The band, Hz.
    pub band_hz: (f64, f64),
    /// Largest |η(f)/η − 1| over the band (the band error).
    pub loss_error: f64,
    /// The relaxed (static) modulus E∞ relative to the preset's modulus, which is the storage
    /// modulus at the band's geometric middle √(f_low·f_high).
    pub relaxed_ratio: f64,
    /// The storage modulus E'(f) relative to the preset's at the band's low and high end.
    pub storage_ratio: (f64, f64),
}

fn band_frequencies(low: f64, high: f64) -> impl Iterator<Item = f64> {
    let (a, b) = (low.ln(), high.ln());
    (0..SAMPLES).map(move |k| (a + (b - a) * k as f64 / (SAMPLES - 1) as f64).exp())
}

fn branches_of(times: &[f64], shape: &[f64], height: f64) -> Vec<MaxwellBranch> {
    times
        .iter()
        .zip(shape)
        .map(|(&time_s, &s)| MaxwellBranch {
            relative_modulus: height * s,
            time_s,
        })
        .collect()
}

/// Mean of ln(η(f)/η) over the band: increasing with the spectrum's height.
fn mean_log_error(branches: &[MaxwellBranch], eta: f64, low: f64, high: f64) -> f64 {
    band_frequencies(low, high)
        .map(|f| {
            let e = complex_modulus_ratio(branches, std::f64::consts::TAU * f);
            (e.im / e.re / eta).ln()
        })
        .sum::<f64>()
        / SAMPLES as f64
}

/// The height that makes the mean log error zero for a spectrum of `shape`.
fn height_for(times: &[f64], shape: &[f64], guess: f64, eta: f64, low: f64, high: f64) -> f64 {
    let (mut lo, mut hi) = (0.25 * guess, 4.0 * guess);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if mean_log_error(&branches_of(times, shape, mid), eta, low, high) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The series of the `[damping]` table's loss factor over its band (a validated table: η > 0,
/// 0 < low < high); no branches for η = 0. Remembered per thread for the last few tables
/// (a fit takes about a million complex evaluations, and every `Derived` of the preset asks).
pub fn constant_loss_series(table: &DampingTable) -> ConstantLoss {
    type Key = (u64, u64, u64);
    thread_local! {
        static FITTED: std::cell::RefCell<Vec<(Key, ConstantLoss)>> =
            const { std::cell::RefCell::new(Vec::new()) };
    }
    let key = (
        table.loss_factor.to_bits(),
        table.loss_band_low_hz.to_bits(),
        table.loss_band_high_hz.to_bits(),
    );
    if let Some(hit) = FITTED.with(|f| {
        f.borrow()
            .iter()
            .find(|(k, _)| *k == key)
            .map(|(_, c)| c.clone())
    }) {
        return hit;
    }
    let fitted = fit_series(table);
    FITTED.with(|f| {
        let mut f = f.borrow_mut();
        if f.len() >= 8 {
            f.remove(0);
        }
        f.push((key, fitted.clone()));
    });
    fitted
}

/// [`constant_loss_series`] computed.
fn fit_series(table: &DampingTable) -> ConstantLoss {
    let (low, high, eta) = (
        table.loss_band_low_hz,
        table.loss_band_high_hz,
        table.loss_factor,
    );
    if eta <= 0.0 || !(low > 0.0 && high > low) {
        return ConstantLoss {
            branches: Vec::new(),
            band_hz: (low, high),
            loss_error: 0.0,
            relaxed_ratio: 1.0,
            storage_ratio: (1.0, 1.0),
        };
    }
    let tau_short = 1.0 / (std::f64::consts::TAU * high) / 10f64.powf(WIDENING_DECADES);
    let tau_long = 1.0 / (std::f64::consts::TAU * low) * 10f64.powf(WIDENING_DECADES);
    let decades = (tau_long / tau_short).log10();
    let n = (decades * BRANCHES_PER_DECADE).round() as usize + 1;
    let times: Vec<f64> = (0..n)
        .map(|k| tau_short * 10f64.powf(decades * k as f64 / (n - 1) as f64))
        .collect();
    // A flat spectrum of height H per ln τ gives E'' ≈ H·π/2: start there, then bisect. E'
    // rises across the band while E'' stays flat, so the loss factor E''/E' would fall by as
    // much: the spectrum is shaped by E' at each branch's own frequency 1/τ (held at the
    // band's ends beyond it) and refitted, until the shape settles.
    let step = (tau_long / tau_short).ln() / (n - 1) as f64;
    let guess = 2.0 * eta / std::f64::consts::PI * step;
    let mut shape = vec![1.0; n];
    let mut height = height_for(&times, &shape, guess, eta, low, high);
    for _ in 0..SHAPE_ITERATIONS {
        let current = branches_of(&times, &shape, height);
        shape = times
            .iter()
            .map(|&tau| {
                let f = (1.0 / (std::f64::consts::TAU * tau)).clamp(low, high);
                complex_modulus_ratio(&current, std::f64::consts::TAU * f).re
            })
            .collect();
        height = height_for(&times, &shape, guess, eta, low, high);
    }
    let branches = branches_of(&times, &shape, height);
    let ratio = |f: f64| complex_modulus_ratio(&branches, std::f64::consts::TAU * f);
    let loss_error = band_frequencies(low, high)
        .map(|f| {
            let e = ratio(f);
            (e.im / e.re / eta - 1.0).abs()
        })
        .fold(0.0, f64::max);
    let middle = ratio((low * high).sqrt()).re;
    ConstantLoss {
        relaxed_ratio: 1.0 / middle,
        storage_ratio: (ratio(low).re / middle, ratio(high).re / middle),
        branches,
        band_hz: (low, high),
        loss_error,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_loss_factor_holds_over_its_band_within_the_stated_error() {
        let table = DampingTable {
            loss_factor: 0.05,
            loss_band_low_hz: 0.1,
            loss_band_high_hz: 10.0,
            ..DampingTable::default()
        };
        let fit = constant_loss_series(&table);
        assert!(fit.loss_error < 0.1, "{fit:?}");
        for f in [0.1, 0.3, 1.0, 3.0, 10.0] {
            let e = complex_modulus_ratio(&fit.branches, std::f64::consts::TAU * f);
            let eta = e.im / e.re;
            assert!(
                (eta / 0.05 - 1.0).abs() <= fit.loss_error + 1e-12,
                "{f}: {eta}"
            );
        }
        // Kramers–Kronig: the storage rises across the band by about (2η/π)·ln(100), and the
        // preset's modulus is the storage in the band's middle.
        let rise = fit.storage_ratio.1 - fit.storage_ratio.0;
        assert!(
            fit.storage_ratio.0 < 1.0 && fit.storage_ratio.1 > 1.0,
            "{fit:?}"
        );
        let middle = complex_modulus_ratio(&fit.branches, std::f64::consts::TAU * 1.0).re;
        assert!((middle * fit.relaxed_ratio - 1.0).abs() < 1e-12);
        let expected = 2.0 * 0.05 / std::f64::consts::PI * 100f64.ln();
        assert!((rise / expected - 1.0).abs() < 0.2, "{rise} vs {expected}");
    }
}
