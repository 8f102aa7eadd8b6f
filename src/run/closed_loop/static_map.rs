//! The static map between the voltage held on both MFCs and the flap's equilibrium angle, by
//! continuation from 0 V up and down across the MFC's range; inverted for the feedforward.

use crate::model::{Derived, Preset};
use crate::sim::layout::Layout;
use crate::sim::statics::Statics;

/// Voltage between the map's points, V.
const MAP_STEP_V: f64 = 20.0;

/// Equilibrium angle over held voltage, ascending in voltage.
#[derive(Clone, Debug, PartialEq)]
pub struct StaticMap {
    /// (voltage V, angle °) pairs.
    points: Vec<(f64, f64)>,
    angle_at_zero_deg: f64,
}

impl StaticMap {
    /// The map of a validated preset over its `[excitation]` voltage range.
    pub fn of(preset: &Preset) -> Result<Self, String> {
        let layout = Layout::new(preset);
        let offset = Derived::new(preset).layer_offset_m;
        let zero = Statics::new(&layout, offset, 0.0);
        let start = zero
            .solve(&zero.rest_configuration())
            .map_err(|e| e.to_string())?;
        let angle_at_zero_deg = start.flap_angle_rad.to_degrees();
        let mut points = vec![(0.0, angle_at_zero_deg)];
        let (lo, hi) = (
            preset.excitation.voltage_min_v,
            preset.excitation.voltage_max_v,
        );
        for (limit, sign) in [(hi, 1.0), (lo, -1.0)] {
            let mut config = start.clone();
            let mut v = 0.0;
            while (v + sign * MAP_STEP_V) * sign <= limit * sign + 1e-9 {
                v += sign * MAP_STEP_V;
                match Statics::new(&layout, offset, v).solve(&config) {
                    Ok(c) => {
                        points.push((v, c.flap_angle_rad.to_degrees()));
                        config = c;
                    }
                    // Past a fold of the statics the map ends there.
                    Err(_) => break,
                }
            }
        }
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
        Ok(Self {
            points,
            angle_at_zero_deg,
        })
    }

    /// The equilibrium angle at 0 V, °.
    pub fn angle_at_zero_deg(&self) -> f64 {
        self.angle_at_zero_deg
    }

    /// The equilibrium angle with `voltage_v` held, ° (linear between points, clamped).
    pub fn angle_at(&self, voltage_v: f64) -> f64 {
        interpolate(self.points.iter().map(|&(v, a)| (v, a)), voltage_v)
    }

    /// The voltage whose equilibrium is `angle_deg`, V (the map inverted where it rises;
    /// clamped to the map's ends).
    pub fn voltage_for(&self, angle_deg: f64) -> f64 {
        let mut by_angle: Vec<(f64, f64)> = self.points.iter().map(|&(v, a)| (a, v)).collect();
        by_angle.sort_by(|a, b| a.0.total_cmp(&b.0));
        interpolate(by_angle.into_iter(), angle_deg)
    }

    /// The static gain dφ/dU at `voltage_v`, °/V (central difference over the map).
    pub fn gain_deg_per_v(&self, voltage_v: f64) -> f64 {
        let h = MAP_STEP_V;
        (self.angle_at(voltage_v + h) - self.angle_at(voltage_v - h)) / (2.0 * h)
    }
}

fn interpolate(points: impl Iterator<Item = (f64, f64)>, x: f64) -> f64 {
    let p: Vec<(f64, f64)> = points.collect();
    let Some(first) = p.first() else {
        return f64::NAN;
    };
    if x <= first.0 {
        return first.1;
    }
    for w in p.windows(2) {
        let ((x0, y0), (x1, y1)) = (w[0], w[1]);
        if x <= x1 {
            return if x1 > x0 {
                y0 + (y1 - y0) * (x - x0) / (x1 - x0)
            } else {
                y1
            };
        }
    }
    p.last().map_or(f64::NAN, |l| l.1)
}
