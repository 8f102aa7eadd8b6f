//! The angle sensor that closes the loop: sampled, delayed, quantised and noisy. The noise is
//! a seeded sequence indexed by sample, so every run with the same seed sees the same noise.

use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};

/// The sensor's imperfections.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct SensorSpec {
    /// Delay from sampling to the controller's output, s.
    pub delay_s: f64,
    /// Quantisation step, ° (0: none).
    pub quantisation_deg: f64,
    /// White noise's standard deviation, ° (0: none).
    pub noise_deg: f64,
    /// Seed of the noise.
    pub seed: u64,
}

/// A sensor with its noise generator.
#[derive(Clone, Debug)]
pub struct Sensor {
    spec: SensorSpec,
    rng: ChaCha8Rng,
}

impl Sensor {
    /// A sensor whose noise starts at the seed's first draw.
    pub fn new(spec: SensorSpec) -> Self {
        Self {
            spec,
            rng: ChaCha8Rng::seed_from_u64(spec.seed),
        }
    }

    /// The reading of a true angle `angle_deg` (taken `delay_s` earlier by the caller).
    pub fn read(&mut self, angle_deg: f64) -> f64 {
        let mut y = angle_deg;
        if self.spec.noise_deg > 0.0 {
            y += self.spec.noise_deg * self.gaussian();
        }
        let q = self.spec.quantisation_deg;
        if q > 0.0 { (y / q).round() * q } else { y }
    }

    /// One standard normal draw (Box–Muller on two uniform draws).
    fn gaussian(&mut self) -> f64 {
        let uniform =
            |r: &mut ChaCha8Rng| ((r.next_u64() >> 11) as f64 + 0.5) / (1u64 << 53) as f64;
        let (a, b) = (uniform(&mut self.rng), uniform(&mut self.rng));
        (-2.0 * a.ln()).sqrt() * (std::f64::consts::TAU * b).cos()
    }

    /// The delay, s.
    pub fn delay_s(&self) -> f64 {
        self.spec.delay_s
    }
}
