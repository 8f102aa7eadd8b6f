//! A train of impulses that shapes a command: u_s(t) = Σ aᵢ·u(t − tᵢ). Input shapers are such
//! trains (`control::shaping` designs them); an excitation carries one and evaluates the sum.

use serde::Serialize;

/// One impulse of a train: its time and its share of the command.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Impulse {
    /// Time after the command's start, s.
    pub time_s: f64,
    /// Amplitude (dimensionless; a shaper's amplitudes sum to 1).
    pub amplitude: f64,
}

/// How one impulse was put onto a time grid: split between the two grid points around it so
/// that its amplitude and its mean time are kept (the first moment: what a shaper's
/// cancellation rests on at frequencies well below the grid's).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct GridSplit {
    /// The impulse as designed (its exact time, s).
    pub impulse: Impulse,
    /// The grid point at or before it, s.
    pub earlier_s: f64,
    /// The share of its amplitude put there (0…1; the rest goes to `earlier_s` + one grid step).
    pub earlier_share: f64,
    /// The next grid point, s.
    pub later_s: f64,
}

/// Impulses sorted by time, coincident ones merged.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ImpulseTrain {
    impulses: Vec<Impulse>,
}

/// Times closer than this are one impulse, s.
const SAME_TIME_S: f64 = 1e-12;

impl ImpulseTrain {
    /// The train of `impulses` (any order), sorted and with coincident impulses merged;
    /// impulses of amplitude 0 are dropped.
    pub fn new(mut impulses: Vec<Impulse>) -> Self {
        impulses.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));
        let mut merged: Vec<Impulse> = Vec::with_capacity(impulses.len());
        for i in impulses {
            match merged.last_mut() {
                Some(last) if (i.time_s - last.time_s).abs() <= SAME_TIME_S => {
                    last.amplitude += i.amplitude;
                }
                _ => merged.push(i),
            }
        }
        merged.retain(|i| i.amplitude != 0.0);
        Self { impulses: merged }
    }

    /// The train of a unit impulse at 0: the command unchanged.
    pub fn identity() -> Self {
        Self::new(vec![Impulse {
            time_s: 0.0,
            amplitude: 1.0,
        }])
    }

    /// The impulses, by time.
    pub fn impulses(&self) -> &[Impulse] {
        &self.impulses
    }

    /// Time of the last impulse, s (the delay the train adds to a command's end).
    pub fn duration_s(&self) -> f64 {
        self.impulses.last().map_or(0.0, |i| i.time_s)
    }

    /// Sum of the amplitudes (1 for a shaper: the command's final value is kept).
    pub fn total(&self) -> f64 {
        self.impulses.iter().map(|i| i.amplitude).sum()
    }

    /// Whether every amplitude is positive (a shaped command then stays between values the
    /// unshaped one takes: a step becomes a staircase).
    pub fn is_positive(&self) -> bool {
        self.impulses.iter().all(|i| i.amplitude > 0.0)
    }

    /// The convolution of two trains (a shaper for two modes is the product of theirs).
    pub fn convolve(&self, other: &ImpulseTrain) -> ImpulseTrain {
        let mut out = Vec::with_capacity(self.impulses.len() * other.impulses.len());
        for a in &self.impulses {
            for b in &other.impulses {
                out.push(Impulse {
                    time_s: a.time_s + b.time_s,
                    amplitude: a.amplitude * b.amplitude,
                });
            }
        }
        ImpulseTrain::new(out)
    }

    /// The train on the grid of `grid_s` (> 0): each impulse split between its two
    /// neighbouring grid points in proportion to its distance from them, with each split.
    pub fn on_grid(&self, grid_s: f64) -> (ImpulseTrain, Vec<GridSplit>) {
        let mut out = Vec::with_capacity(2 * self.impulses.len());
        let mut splits = Vec::with_capacity(self.impulses.len());
        for &i in &self.impulses {
            let position = i.time_s / grid_s;
            // An impulse within a rounding error of a grid point sits on it.
            let nearest = position.round();
            let (k, later_share) = if (position - nearest).abs() < 1e-9 {
                (nearest, 0.0)
            } else {
                (position.floor(), position - position.floor())
            };
            let earlier_s = k * grid_s;
            let later_s = (k + 1.0) * grid_s;
            out.push(Impulse {
                time_s: earlier_s,
                amplitude: i.amplitude * (1.0 - later_share),
            });
            if later_share > 0.0 {
                out.push(Impulse {
                    time_s: later_s,
                    amplitude: i.amplitude * later_share,
                });
            }
            splits.push(GridSplit {
                impulse: i,
                earlier_s,
                earlier_share: 1.0 - later_share,
                later_s,
            });
        }
        (ImpulseTrain::new(out), splits)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn train(pairs: &[(f64, f64)]) -> ImpulseTrain {
        ImpulseTrain::new(
            pairs
                .iter()
                .map(|&(time_s, amplitude)| Impulse { time_s, amplitude })
                .collect(),
        )
    }

    #[test]
    fn the_grid_keeps_each_impulses_amplitude_and_mean_time() {
        let t = train(&[(0.0, 0.25), (0.337, 0.5), (0.674, 0.25)]);
        let (g, splits) = t.on_grid(0.016);
        assert!((g.total() - 1.0).abs() < 1e-15);
        let moment =
            |t: &ImpulseTrain| -> f64 { t.impulses().iter().map(|i| i.amplitude * i.time_s).sum() };
        assert!((moment(&g) - moment(&t)).abs() < 1e-12);
        for i in g.impulses() {
            let k = i.time_s / 0.016;
            assert!((k - k.round()).abs() < 1e-9, "{} off the grid", i.time_s);
        }
        assert_eq!(splits.len(), 3);
        assert_eq!(splits[0].earlier_share, 1.0);
        let s = splits[1];
        assert!((s.earlier_s - 0.336).abs() < 1e-12 && (s.earlier_share - 0.9375).abs() < 1e-9);
    }

    #[test]
    fn convolution_multiplies_amplitudes_and_adds_times() {
        let zv = train(&[(0.0, 0.5), (1.0, 0.5)]);
        let zvd = zv.convolve(&zv);
        let amps: Vec<f64> = zvd.impulses().iter().map(|i| i.amplitude).collect();
        assert_eq!(amps, vec![0.25, 0.5, 0.25]);
        assert_eq!(zvd.duration_s(), 2.0);
        assert!(zvd.is_positive());
    }
}
