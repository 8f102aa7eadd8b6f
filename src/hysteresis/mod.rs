//! Rate-independent hysteresis and creep of the MFC free stroke, and their exact inverse.
//!
//! The free stroke is `x3 = stroke_per_volt · Y`, where the stroke-equivalent voltage Y (V) is the
//! output of the operator `H = C ∘ g ∘ P` applied to the drive-voltage history u(t) (V); without
//! hysteresis Y = u exactly.
//!
//! - [`PiOperator`] P: classical Prandtl–Ishlinskii operator `w0·u + Σ w_i F_{r_i}[u]` of play
//!   operators, thresholds `r_i = (i − ½)/n · U_ref/2`, equal weights, calibrated so that the
//!   periodic loop 0 → U_ref → 0 of `g(P[u])` has the prescribed width fraction and output U_ref
//!   at U_ref. Its inverse is Kuhnen's closed form (Kuhnen 2003, "Modeling, identification and
//!   compensation of complex hysteretic nonlinearities: a modified Prandtl-Ishlinskii approach";
//!   Krejčí & Kuhnen 2001, "Inverse control of systems with hysteresis and creep").
//! - [`StaticGain`] g: `v·(k0 + (1 − k0)|v|/U_ref)`, the low-field (≈400 pm/V) vs high-field
//!   (≈460 pm/V) d33 of the Smart Material MFC datasheet (k0 ≈ 0.87); it acts on |v|, so the
//!   −500 V end and the +1500 V end of the operating range respond asymmetrically. The datasheet's
//!   ≈20 % free-strain hysteresis at high field (P1 mode) suggests a loop width fraction ≈ 0.2.
//! - [`CreepLaw`] C: lag bank for `ΔL(t) = ΔL(0.1 s)·[1 + γ·lg(t/0.1 s)]` (PI piezo tutorial).
//!
//! [`Compensator`] applies `P⁻¹ ∘ g⁻¹ ∘ C⁻¹` (the inverse multiplicative structure of
//! Rakotondrabe 2011): for a desired Y_d (V) it gives the command u_c (V) with `H[u_c] = Y_d`.
//! All times are s, voltages V, rates V/s. Rates are analytic slopes (they only feed a damper).

pub mod creep;
pub mod prandtl_ishlinskii;

pub use creep::CreepLaw;
pub use prandtl_ishlinskii::{PiOperator, StaticGain, calibrate, play};

const FIELD_OPERATORS: &str = "hysteresis.operators";
const FIELD_FRACTION: &str = "hysteresis.loop_width_fraction";
const FIELD_REFERENCE: &str = "hysteresis.reference_voltage_v";
const FIELD_GAIN_RATIO: &str = "hysteresis.low_field_gain_ratio";
const FIELD_CREEP: &str = "hysteresis.creep_per_decade";
const FIELD_CREEP_TIME: &str = "hysteresis.creep_reference_time_s";
const FIELD_CREEP_DECADES: &str = "hysteresis.creep_decades";

/// The parameters of the hysteresis/creep model of one MFC.
#[derive(Clone, Debug, PartialEq)]
pub struct HysteresisParams {
    /// Number n of play operators, 1..=64.
    pub operators: usize,
    /// Major-loop width / output at U_ref on the loop 0 → U_ref → 0, 0 ≤ f ≤ 0.4 (0 = none).
    pub loop_width_fraction: f64,
    /// Reference voltage U_ref, V, in (0, 1500]: the loop's top, where Y = U_ref.
    pub reference_voltage_v: f64,
    /// Low-field / high-field gain ratio k0 = g'(0), in (0.5, 1] (1 = linear).
    pub low_field_gain_ratio: f64,
    /// Creep γ, fraction of the stroke per decade of time, 0…0.05 (0 = off).
    pub creep_per_decade: f64,
    /// Creep reference time t_ref, s, in (0, 10]: the stroke at t_ref after a step is nominal.
    pub creep_reference_time_s: f64,
    /// Decades K of time covered by the creep lags, 1..=8.
    pub creep_decades: usize,
}

impl Default for HysteresisParams {
    /// MFC-typical values: 16 plays, 20 % loop at 750 V, k0 = 400/460 ≈ 0.87, creep off
    /// (t_ref = 0.1 s, 5 decades when switched on).
    fn default() -> Self {
        Self {
            operators: 16,
            loop_width_fraction: 0.2,
            reference_voltage_v: 750.0,
            low_field_gain_ratio: 0.87,
            creep_per_decade: 0.0,
            creep_reference_time_s: 0.1,
            creep_decades: 5,
        }
    }
}

impl HysteresisParams {
    /// Parameters of the exact identity Y = u (no loop, linear gain, no creep).
    pub fn off() -> Self {
        Self {
            loop_width_fraction: 0.0,
            low_field_gain_ratio: 1.0,
            ..Self::default()
        }
    }
}

/// Why a hysteresis model could not be built; each message is one line naming the field.
#[derive(Clone, Debug, PartialEq)]
pub enum HysteresisError {
    /// A floating-point parameter is NaN or infinite.
    NotFinite {
        /// Dotted parameter key.
        field: &'static str,
        /// The value given.
        value: f64,
    },
    /// A floating-point parameter lies outside its range.
    OutOfRange {
        /// Dotted parameter key.
        field: &'static str,
        /// The value given.
        value: f64,
        /// The allowed range, with its unit.
        allowed: &'static str,
    },
    /// A count lies outside its range.
    CountOutOfRange {
        /// Dotted parameter key.
        field: &'static str,
        /// The value given.
        value: usize,
        /// Smallest allowed value.
        min: usize,
        /// Largest allowed value.
        max: usize,
    },
    /// The loop width needs w0 ≤ 0 with this many operators.
    LoopWidthUnreachable {
        /// The loop width fraction asked for.
        value: f64,
        /// The operator count n.
        operators: usize,
        /// The fraction reached as w0 → 0 (exclusive upper limit).
        max_fraction: f64,
    },
}

impl std::fmt::Display for HysteresisError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NotFinite { field, value } => {
                write!(f, "{field} = {value}: must be a finite number")
            }
            Self::OutOfRange {
                field,
                value,
                allowed,
            } => write!(f, "{field} = {value}: allowed {allowed}"),
            Self::CountOutOfRange {
                field,
                value,
                min,
                max,
            } => {
                write!(f, "{field} = {value}: allowed {min} … {max}")
            }
            Self::LoopWidthUnreachable {
                value,
                operators,
                max_fraction,
            } => write!(
                f,
                "{FIELD_FRACTION} = {value}: loop width too large for {FIELD_OPERATORS} = {operators} \
                 (w0 would be ≤ 0); allowed 0 ≤ f < {max_fraction:.4}"
            ),
        }
    }
}

impl std::error::Error for HysteresisError {}

/// Finite and within `lo`(exclusive if `lo_open`) … `hi` (inclusive).
fn check_range(
    field: &'static str,
    value: f64,
    lo: f64,
    lo_open: bool,
    hi: f64,
    allowed: &'static str,
) -> Result<(), HysteresisError> {
    if !value.is_finite() {
        return Err(HysteresisError::NotFinite { field, value });
    }
    let above = if lo_open { value > lo } else { value >= lo };
    if above && value <= hi {
        Ok(())
    } else {
        Err(HysteresisError::OutOfRange {
            field,
            value,
            allowed,
        })
    }
}

/// Within `min` ..= `max`.
fn check_count(
    field: &'static str,
    value: usize,
    min: usize,
    max: usize,
) -> Result<(), HysteresisError> {
    if (min..=max).contains(&value) {
        Ok(())
    } else {
        Err(HysteresisError::CountOutOfRange {
            field,
            value,
            min,
            max,
        })
    }
}

/// The time step (s) from the committed time to `t_s`; 0 if `t_s` is not later (or NaN).
fn interval(from_s: f64, to_s: f64) -> f64 {
    let dt = to_s - from_s;
    if dt > 0.0 { dt } else { 0.0 }
}

/// The forward model H = C ∘ g ∘ P: drive voltage u (V) → stroke-equivalent voltage Y (V).
#[derive(Clone, Debug)]
pub struct HysteresisModel {
    params: HysteresisParams,
    pi: PiOperator,
    gain: StaticGain,
    creep: CreepLaw,
}

/// The committed state of a [`HysteresisModel`]: play states (V), creep lag states (V), the time
/// of the last commit (s) and the output Y then (V).
#[derive(Clone, Debug, PartialEq)]
pub struct HysteresisState {
    plays: Vec<f64>,
    lags: Vec<f64>,
    time_s: f64,
    output_v: f64,
}

impl HysteresisState {
    /// Time of the last commit, s.
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// Output Y at the last commit, V.
    pub fn output_v(&self) -> f64 {
        self.output_v
    }
}

impl HysteresisModel {
    /// Validates the parameters and calibrates P (width measured on `g(P[u])`), g and C.
    pub fn new(p: &HysteresisParams) -> Result<Self, HysteresisError> {
        let gain = StaticGain::new(p.low_field_gain_ratio, p.reference_voltage_v)?;
        let creep = CreepLaw::new(
            p.creep_per_decade,
            p.creep_reference_time_s,
            p.creep_decades,
        )?;
        let pi = calibrate(
            p.operators,
            p.loop_width_fraction,
            p.reference_voltage_v,
            &gain,
        )?;
        Ok(Self {
            params: p.clone(),
            pi,
            gain,
            creep,
        })
    }

    /// The virgin state: t = 0 s, u = 0 V, all plays and lags at 0 V.
    pub fn initial_state(&self) -> HysteresisState {
        HysteresisState {
            plays: self.pi.virgin_state(),
            lags: self.creep.virgin_state(),
            time_s: 0.0,
            output_v: 0.0,
        }
    }

    /// Y (V) and dY/dt (V/s) at time `t_s` (s, ≥ the state's time) for input `u_v` (V) moving at
    /// `u_rate_v_s` (V/s), from the committed state, without changing it; Y equals what
    /// [`HysteresisModel::advance`] would return at the same (t, u).
    pub fn evaluate(&self, s: &HysteresisState, t_s: f64, u_v: f64, u_rate_v_s: f64) -> (f64, f64) {
        let (p, p_rate) = self.pi.peek(&s.plays, u_v, u_rate_v_s);
        let (y, y_rate) = (self.gain.apply(p), self.gain.derivative(p) * p_rate);
        self.creep.peek(&s.lags, interval(s.time_s, t_s), y, y_rate)
    }

    /// Commits input `u_v` (V) at time `t_s` (s): advances plays and lags, returns Y (V). A time
    /// not after the state's time is treated as a zero-length step (the time is kept).
    pub fn advance(&self, s: &mut HysteresisState, t_s: f64, u_v: f64) -> f64 {
        let y = self.gain.apply(self.pi.step(&mut s.plays, u_v));
        let x = self.creep.step(&mut s.lags, interval(s.time_s, t_s), y);
        if t_s > s.time_s {
            s.time_s = t_s;
        }
        s.output_v = x;
        x
    }

    /// `(w0, [(r_i in V, w_i)])`: the linear weight and the play thresholds and weights of P.
    pub fn operator_table(&self) -> (f64, Vec<(f64, f64)>) {
        let table = self
            .pi
            .thresholds_v()
            .iter()
            .copied()
            .zip(self.pi.weights().iter().copied())
            .collect();
        (self.pi.linear_weight(), table)
    }

    /// The parameters the model was built from.
    pub fn params(&self) -> &HysteresisParams {
        &self.params
    }

    /// Whether the model is the exact identity Y = u, dY/dt = du/dt (no loop, k0 = 1, no creep).
    pub fn is_identity(&self) -> bool {
        self.pi.weights().iter().all(|&w| w == 0.0)
            && self.gain.is_identity()
            && self.creep.is_off()
    }
}

/// The inverse of a [`HysteresisModel`]: desired Y_d (V) → voltage command u_c (V) with
/// `H[u_c] = Y_d`.
#[derive(Clone, Debug)]
pub struct Compensator {
    inverse: PiOperator,
    gain: StaticGain,
    creep: CreepLaw,
}

/// The committed state of a [`Compensator`]: play states of P⁻¹ (V), the forward model's creep
/// lag states (V), the time of the last commit (s) and the command then (V).
#[derive(Clone, Debug, PartialEq)]
pub struct CompensatorState {
    plays: Vec<f64>,
    lags: Vec<f64>,
    time_s: f64,
    command_v: f64,
}

impl CompensatorState {
    /// Time of the last commit, s.
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// Command u_c at the last commit, V.
    pub fn command_v(&self) -> f64 {
        self.command_v
    }
}

impl Compensator {
    /// The compensator of `model`: P⁻¹ in Kuhnen's closed form, g⁻¹ and the per-interval C⁻¹.
    pub fn new(model: &HysteresisModel) -> Self {
        Self {
            inverse: model.pi.inverse(),
            gain: model.gain,
            creep: model.creep.clone(),
        }
    }

    /// The virgin state: t = 0 s, Y_d = u_c = 0 V.
    pub fn initial_state(&self) -> CompensatorState {
        CompensatorState {
            plays: self.inverse.virgin_state(),
            lags: self.creep.virgin_state(),
            time_s: 0.0,
            command_v: 0.0,
        }
    }

    /// Command u_c (V) and its rate (V/s) for the desired `desired_v` (V) moving at
    /// `desired_rate_v_s` (V/s) at time `t_s` (s), without changing the state. The rate uses the
    /// analytic inverse slopes: C⁻¹, then `/g'(v)`, then `(w0' + Σ_{sliding} w'_i)`.
    pub fn evaluate(
        &self,
        s: &CompensatorState,
        t_s: f64,
        desired_v: f64,
        desired_rate_v_s: f64,
    ) -> (f64, f64) {
        let dt = interval(s.time_s, t_s);
        let (y, y_rate) = self
            .creep
            .peek_inverse(&s.lags, dt, desired_v, desired_rate_v_s);
        let v = self.gain.inverse(y);
        self.inverse
            .peek(&s.plays, v, y_rate / self.gain.derivative(v))
    }

    /// Commits the desired `desired_v` (V) at time `t_s` (s); returns the command u_c (V).
    pub fn advance(&self, s: &mut CompensatorState, t_s: f64, desired_v: f64) -> f64 {
        let y = self
            .creep
            .step_inverse(&mut s.lags, interval(s.time_s, t_s), desired_v);
        let u = self.inverse.step(&mut s.plays, self.gain.inverse(y));
        if t_s > s.time_s {
            s.time_s = t_s;
        }
        s.command_v = u;
        u
    }

    /// `(w0', [(r'_i in V, w'_i)])` of the inverse operator P⁻¹.
    pub fn operator_table(&self) -> (f64, Vec<(f64, f64)>) {
        let inv = &self.inverse;
        (
            inv.linear_weight(),
            inv.thresholds_v()
                .iter()
                .copied()
                .zip(inv.weights().iter().copied())
                .collect(),
        )
    }
}

#[cfg(test)]
mod tests;
