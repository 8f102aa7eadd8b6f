//! The setpoint a loop tracks: a step, the paper's pulsating profile, a sine, or a table, as
//! a flap angle over time about the rest angle the run starts at.

use crate::model::SetpointKind;

/// A setpoint profile, °.
#[derive(Clone, Debug, PartialEq)]
pub struct Setpoint {
    /// Shape.
    pub kind: SetpointKind,
    /// The rest angle the profile starts from, °.
    pub rest_deg: f64,
    /// Swing, ° (step size; pulsating peak-to-peak; sine amplitude).
    pub swing_deg: f64,
    /// Frequency, Hz.
    pub frequency_hz: f64,
    /// Cycles.
    pub cycles: u32,
    /// Table rows (t s, absolute angle °), ascending in time (csv).
    pub table: Vec<(f64, f64)>,
}

impl Setpoint {
    /// The commanded angle at `t_s`, °.
    pub fn angle_deg(&self, t_s: f64) -> f64 {
        use std::f64::consts::TAU;
        if t_s < 0.0 {
            return self.rest_deg;
        }
        let on = self.end_s().is_none_or(|end| t_s <= end);
        let phase = TAU * self.frequency_hz * t_s;
        match self.kind {
            SetpointKind::Step => self.rest_deg + self.swing_deg,
            SetpointKind::Pulsating if on => {
                self.rest_deg + 0.5 * self.swing_deg * (1.0 - phase.cos())
            }
            SetpointKind::Sine if on => self.rest_deg + self.swing_deg * phase.sin(),
            SetpointKind::Pulsating | SetpointKind::Sine => self.rest_deg,
            SetpointKind::Csv => interpolate(&self.table, t_s).unwrap_or(self.rest_deg),
        }
    }

    /// When the profile ends and holds, s (None for a step).
    pub fn end_s(&self) -> Option<f64> {
        match self.kind {
            SetpointKind::Step => None,
            SetpointKind::Pulsating | SetpointKind::Sine => {
                Some(f64::from(self.cycles) / self.frequency_hz)
            }
            SetpointKind::Csv => self.table.last().map(|r| r.0),
        }
    }

    /// The profile's peak-to-peak swing, ° (the reference for errors in %).
    pub fn commanded_swing_deg(&self) -> f64 {
        match self.kind {
            SetpointKind::Csv => {
                let (lo, hi) = self
                    .table
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), r| {
                        (a.min(r.1), b.max(r.1))
                    });
                (hi - lo).max(0.0)
            }
            SetpointKind::Sine => 2.0 * self.swing_deg.abs(),
            _ => self.swing_deg.abs(),
        }
    }
}

fn interpolate(rows: &[(f64, f64)], t: f64) -> Option<f64> {
    let first = rows.first()?;
    if t <= first.0 {
        return Some(first.1);
    }
    let i = rows.partition_point(|r| r.0 <= t);
    match (rows.get(i - 1), rows.get(i)) {
        (Some(a), Some(b)) if b.0 > a.0 => Some(a.1 + (b.1 - a.1) * (t - a.0) / (b.0 - a.0)),
        (Some(a), _) => Some(a.1),
        _ => None,
    }
}
