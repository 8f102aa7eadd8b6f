//! What the MFCs are driven with: the intended voltage signal, the command actually applied
//! (pre-shaped by the inverse hysteresis model when compensating, clipped to the MFC's range)
//! and the stroke-equivalent voltage Y that sets the free stroke x3 = stroke_per_volt · Y.
//!
//! Without hysteresis Y is the voltage itself, bit for bit, so every result of the paper's
//! model is unchanged. With it, Y follows the Prandtl–Ishlinskii operator (and creep) over the
//! voltage history; the simulator evaluates Y tentatively inside a step and commits it at the
//! step's end.

use crate::excitation::Excitation;
use crate::hysteresis::{
    Compensator, CompensatorState, HysteresisError, HysteresisModel, HysteresisParams,
    HysteresisState,
};
use crate::model::{HysteresisTable, Preset};

/// The hysteresis parameters of a preset's `[hysteresis]` table (`None` for `model = "none"`).
pub fn hysteresis_params(t: &HysteresisTable) -> Option<HysteresisParams> {
    t.is_active().then(|| HysteresisParams {
        operators: t.operators.clamp(1, 64) as usize,
        loop_width_fraction: t.loop_width_fraction,
        reference_voltage_v: t.reference_voltage_v,
        low_field_gain_ratio: t.low_field_gain_ratio,
        creep_per_decade: t.creep_per_decade,
        creep_reference_time_s: t.creep_reference_time_s,
        creep_decades: t.creep_decades.clamp(1, 8) as usize,
    })
}

/// The hysteretic part of a drive: the forward model with its state and, when compensating,
/// the inverse with its own.
#[derive(Clone, Debug)]
struct Hysteretic {
    model: HysteresisModel,
    state: HysteresisState,
    compensation: Option<(Compensator, CompensatorState)>,
}

/// The drive of both MFCs (they get the same voltage).
#[derive(Clone, Debug)]
pub struct PiezoDrive {
    excitation: Excitation,
    /// The MFCs' thermal strain as a stroke-equivalent voltage, V (0 at the reference).
    thermal_offset_v: f64,
    hysteretic: Option<Hysteretic>,
    voltage_range_v: (f64, f64),
    largest_clip_v: f64,
    clipped_steps: u64,
    /// A controller's output held until its next sample, V (None: the excitation drives).
    held_command_v: Option<f64>,
    /// An outside input added to the reference, V (a co-simulation's input on top of the
    /// preset's own excitation; 0: none).
    input_offset_v: f64,
}

impl PiezoDrive {
    /// The drive of a validated preset with `excitation`.
    pub fn new(preset: &Preset, excitation: Excitation) -> Result<Self, HysteresisError> {
        let hysteretic = match hysteresis_params(&preset.hysteresis) {
            Some(p) => {
                let model = HysteresisModel::new(&p)?;
                let compensation = preset.hysteresis.compensate.then(|| {
                    let c = Compensator::new(&model);
                    let s = c.initial_state();
                    (c, s)
                });
                Some(Hysteretic {
                    state: model.initial_state(),
                    model,
                    compensation,
                })
            }
            None => None,
        };
        Ok(Self {
            excitation,
            thermal_offset_v: crate::model::thermal::thermal_offset_v(preset),
            hysteretic,
            voltage_range_v: (
                preset.excitation.voltage_min_v,
                preset.excitation.voltage_max_v,
            ),
            largest_clip_v: 0.0,
            clipped_steps: 0,
            held_command_v: None,
            input_offset_v: 0.0,
        })
    }

    /// A drive without hysteresis: the free stroke follows `excitation` (Eq. 12).
    pub fn linear(excitation: Excitation) -> Self {
        Self {
            excitation,
            thermal_offset_v: 0.0,
            hysteretic: None,
            voltage_range_v: crate::model::MFC_VOLTAGE_RANGE_V,
            largest_clip_v: 0.0,
            clipped_steps: 0,
            held_command_v: None,
            input_offset_v: 0.0,
        }
    }

    /// The intended signal.
    pub fn excitation(&self) -> &Excitation {
        &self.excitation
    }

    /// Replaces the intended signal; the hysteresis keeps its memory.
    pub fn set_excitation(&mut self, excitation: Excitation) {
        self.excitation = excitation;
    }

    /// Whether the stroke is hysteretic.
    pub fn is_hysteretic(&self) -> bool {
        self.hysteretic.is_some()
    }

    /// Whether the command is pre-shaped by the inverse model.
    pub fn is_compensated(&self) -> bool {
        self.hysteretic
            .as_ref()
            .is_some_and(|h| h.compensation.is_some())
    }

    /// The intended voltage at `t_s`, V: a controller's held output, else the excitation's.
    pub fn reference_v(&self, t_s: f64) -> f64 {
        self.reference_and_rate(t_s).0
    }

    /// The intended voltage and its rate at `t_s`, V and V/s (a held output has no rate).
    fn reference_and_rate(&self, t_s: f64) -> (f64, f64) {
        let (u, rate) = match self.held_command_v {
            Some(u) => (u, 0.0),
            None => self.excitation.voltage_and_rate(t_s),
        };
        // Skipped at 0 so that a run without an outside input is the excitation's bit for bit.
        if self.input_offset_v == 0.0 {
            (u, rate)
        } else {
            (u + self.input_offset_v, rate)
        }
    }

    /// Adds an outside input of `v` V to the reference from now on (0: none).
    pub fn set_input_offset(&mut self, v: f64) {
        self.input_offset_v = v;
    }

    /// The outside input added to the reference, V.
    pub fn input_offset_v(&self) -> f64 {
        self.input_offset_v
    }

    /// Holds a controller's output `u` V from now on (None: back to the excitation).
    pub fn hold_command(&mut self, u: Option<f64>) {
        self.held_command_v = u;
    }

    /// The controller's held output, V (None: the excitation drives).
    pub fn held_command_v(&self) -> Option<f64> {
        self.held_command_v
    }

    fn clip(&self, u: f64) -> f64 {
        u.clamp(self.voltage_range_v.0, self.voltage_range_v.1)
    }

    /// The voltage applied to the MFCs at `t_s` and its rate, V and V/s (tentative inside a step).
    pub fn command(&self, t_s: f64) -> (f64, f64) {
        match self
            .hysteretic
            .as_ref()
            .and_then(|h| h.compensation.as_ref())
        {
            Some((c, s)) => {
                let (u, rate) = self.reference_and_rate(t_s);
                let (cmd, cmd_rate) = c.evaluate(s, t_s, u, rate);
                let clipped = self.clip(cmd);
                (clipped, if clipped == cmd { cmd_rate } else { 0.0 })
            }
            None => self.reference_and_rate(t_s),
        }
    }

    /// Stroke-equivalent voltage Y at `t_s` (V; the free stroke is stroke_per_volt · Y),
    /// the thermal strain included.
    pub fn effective_v(&self, t_s: f64) -> f64 {
        self.effective_and_rate(t_s).0
    }

    /// Stroke-equivalent voltage Y and its rate at `t_s`, V and V/s, the thermal strain
    /// included (a constant: it has no rate).
    pub fn effective_and_rate(&self, t_s: f64) -> (f64, f64) {
        let (y, rate) = match &self.hysteretic {
            None => self.reference_and_rate(t_s),
            Some(h) => {
                let (u, rate) = self.command(t_s);
                h.model.evaluate(&h.state, t_s, u, rate)
            }
        };
        (self.with_thermal(y), rate)
    }

    /// The stroke-equivalent voltage of a voltage `u` held on a drive without memory, V: `u`
    /// plus the thermal strain's equivalent.
    pub fn held_equivalent_v(&self, u: f64) -> f64 {
        self.with_thermal(u)
    }

    fn with_thermal(&self, y: f64) -> f64 {
        // Skipped at the reference so every run there is the paper's model bit for bit.
        if self.thermal_offset_v == 0.0 {
            y
        } else {
            y + self.thermal_offset_v
        }
    }

    /// Commits the drive at `t_s` (the end of a step): the hysteresis remembers the voltage.
    pub fn commit(&mut self, t_s: f64) {
        let u_ref = self.reference_v(t_s);
        let range = self.voltage_range_v;
        let Some(h) = &mut self.hysteretic else {
            // A command outside the range (a shaper with negative impulses could make one).
            if !(range.0..=range.1).contains(&u_ref) {
                self.clipped_steps += 1;
                self.largest_clip_v = self
                    .largest_clip_v
                    .max((u_ref - u_ref.clamp(range.0, range.1)).abs());
            }
            return;
        };
        let u = match &mut h.compensation {
            Some((c, s)) => {
                let cmd = c.advance(s, t_s, u_ref);
                let clipped = cmd.clamp(range.0, range.1);
                self.largest_clip_v = self.largest_clip_v.max((cmd - clipped).abs());
                if clipped != cmd {
                    self.clipped_steps += 1;
                }
                clipped
            }
            None => u_ref,
        };
        h.model.advance(&mut h.state, t_s, u);
    }

    /// Forgets the history: the virgin state at t = 0 (then commit a held voltage to start there).
    pub fn reset(&mut self) {
        if let Some(h) = &mut self.hysteretic {
            h.state = h.model.initial_state();
            if let Some((c, s)) = &mut h.compensation {
                *s = c.initial_state();
            }
        }
        self.largest_clip_v = 0.0;
        self.clipped_steps = 0;
    }

    /// Largest amount by which the command was clipped to (or, without hysteresis, left)
    /// the MFC's range so far, V.
    pub fn largest_clip_v(&self) -> f64 {
        self.largest_clip_v
    }

    /// Steps at whose end the command was clipped to (or left) the MFC's range so far.
    pub fn clipped_steps(&self) -> u64 {
        self.clipped_steps
    }
}
