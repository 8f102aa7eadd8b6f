//! The preset schema: every parameter of the demonstrator, as it is written in
//! `assets/*.toml`. SI units; each key's suffix names its unit (angles in the file
//! are degrees and say so; use the `*_rad` accessors inside the model).
//! Load presets through [`crate::model::load()`], which reports unknown keys (typos) as errors.

use serde::{Deserialize, Serialize};

pub use super::damping::{DampingTable, ViscoelasticTable};
pub use super::thermal::ThermalTable;

/// A complete parameter set of the mechanism: one preset file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Preset {
    /// Both bending actuators (A0A and AB): layers, materials, piezo constants.
    pub actuator: ActuatorParams,
    /// The input voltage signal.
    pub excitation: ExcitationParams,
    /// Side-view layout of clamps and free curvatures.
    pub geometry: GeometryParams,
    /// The flap plate, clamp block and counterweight.
    pub flap: FlapParams,
    /// Gravity.
    pub environment: EnvironmentParams,
    /// Options of the 1-DOF analogue of the flap mode (optional in a file).
    #[serde(default)]
    pub analytic: AnalyticParams,
    /// Numerical settings of the multibody simulation (optional in a file).
    #[serde(default)]
    pub simulation: SimulationParams,
    /// The MFC's hysteresis and creep, and their compensation (optional; default none).
    #[serde(default, skip_serializing_if = "HysteresisTable::is_none_default")]
    pub hysteresis: HysteresisTable,
    /// The temperature and the layers' thermal coefficients (optional; default: the reference).
    #[serde(default, skip_serializing_if = "ThermalTable::is_default")]
    pub thermal: ThermalTable,
    /// The layers' damping law and the bearing's friction (optional; default: the paper's).
    #[serde(default, skip_serializing_if = "DampingTable::is_default")]
    pub damping: DampingTable,
    /// A Prony series per layer (optional; default: elastic layers).
    #[serde(default, skip_serializing_if = "ViscoelasticTable::is_default")]
    pub viscoelastic: ViscoelasticTable,
    /// An input shaper on the command (optional; default: none).
    #[serde(
        default,
        skip_serializing_if = "super::shaper::ShaperTable::is_default"
    )]
    pub shaper: super::shaper::ShaperTable,
    /// A feedback loop on the flap angle (optional; default: open loop).
    #[serde(
        default,
        skip_serializing_if = "super::control::ControlTable::is_default"
    )]
    pub control: super::control::ControlTable,
}

crate::named_enum! {
    /// Which hysteresis model shapes the MFC's free stroke.
    pub enum HysteresisKind ("hysteresis model") {
        /// The free stroke is proportional to the voltage (Eq. 12): the paper's simulation.
        None = "none",
        /// Asymmetric Prandtl–Ishlinskii operator (play operators, a static field-dependent gain)
        /// with optional logarithmic creep.
        PrandtlIshlinskii = "prandtl-ishlinskii",
    }
}

/// The `[hysteresis]` table: the MFC's free stroke x3 as a hysteretic function of the voltage
/// history (SI; fractions dimensionless).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct HysteresisTable {
    /// The model.
    pub model: HysteresisKind,
    /// Pre-shape the voltage command by the inverse model so the stroke follows the intended
    /// signal.
    pub compensate: bool,
    /// Number of play operators, 1…64.
    pub operators: i64,
    /// Width of the major loop 0 → U_ref → 0 as a fraction of the stroke at U_ref, 0…0.3.
    pub loop_width_fraction: f64,
    /// Voltage of the major loop's top, where the stroke is the nominal d33·U·L/t, V.
    pub reference_voltage_v: f64,
    /// Low-field / high-field d33 ratio (gain grows with the field), 0.5…1.
    pub low_field_gain_ratio: f64,
    /// Creep γ per decade of time after a step, 0…0.05 (0 = no creep).
    pub creep_per_decade: f64,
    /// Reference time of the creep law (the stroke there is nominal), s.
    pub creep_reference_time_s: f64,
    /// Decades of time the creep law covers, 1…8.
    pub creep_decades: i64,
}

impl Default for HysteresisTable {
    fn default() -> Self {
        Self {
            model: HysteresisKind::None,
            compensate: false,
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

impl HysteresisTable {
    /// True for the default table (no hysteresis): not written into saved presets.
    pub fn is_none_default(&self) -> bool {
        *self == Self::default()
    }

    /// True when the stroke is hysteretic.
    pub fn is_active(&self) -> bool {
        self.model != HysteresisKind::None
    }
}

/// Layers and materials of one bending actuator (both actuators are identical).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ActuatorParams {
    /// Element lengths L_j along the actuator, clamp to pin, m (Table 1).
    pub element_lengths_m: Vec<f64>,
    /// Whether element j carries an MFC layer (an active cell).
    pub element_active: Vec<bool>,
    /// CFC passive layer thickness H_p, m.
    pub passive_thickness_m: f64,
    /// MFC active layer thickness H_a, m.
    pub active_thickness_m: f64,
    /// Passive layer width B_p, m.
    pub passive_width_m: f64,
    /// Active layer width B_a, m.
    pub active_width_m: f64,
    /// Passive layer density ρ_p, kg/m³.
    pub passive_density_kg_m3: f64,
    /// Active layer density ρ_a, kg/m³.
    pub active_density_kg_m3: f64,
    /// Passive layer Young's modulus E_p, Pa.
    pub passive_youngs_modulus_pa: f64,
    /// Damping grade D_p of Eq. 3 (dimensionless).
    pub passive_damping_grade: f64,
    /// Active layer Young's modulus E_a, Pa.
    pub active_youngs_modulus_pa: f64,
    /// Damping grade D_a of Eq. 6 (dimensionless).
    pub active_damping_grade: f64,
    /// Piezoelectric constant d33, m/V.
    pub d33_m_per_v: f64,
    /// Interdigitated electrode spacing t_IDE, m.
    pub electrode_spacing_m: f64,
}

crate::named_enum! {
    /// Shape of the input voltage.
    pub enum Waveform ("waveform") {
        /// The paper's pulsating input 0…U: u = U/2·(1 − cos ωt) for N cycles, then 0 (Eq. 4).
        Pulsating = "pulsating",
        /// U switched on at t = 0 and held.
        Step = "step",
        /// Bipolar u = U·sin ωt for N cycles, then 0.
        Sine = "sine",
        /// Pulsating input whose frequency sweeps logarithmically from `frequency_hz`
        /// to `chirp_end_frequency_hz` over N cycles of the start frequency's duration.
        Chirp = "chirp",
    }
}

/// The input voltage signal.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExcitationParams {
    /// Voltage amplitude U_amp, V (the pulsating input runs 0…U_amp).
    pub voltage_amplitude_v: f64,
    /// Excitation frequency f_e, Hz.
    pub frequency_hz: f64,
    /// Number of cycles N of the burst.
    pub cycles: i64,
    /// Lowest voltage the MFC tolerates, V.
    pub voltage_min_v: f64,
    /// Highest voltage the MFC tolerates, V.
    pub voltage_max_v: f64,
    /// Signal shape (optional in a file; default: pulsating).
    #[serde(default)]
    pub waveform: Waveform,
    /// End frequency of a chirp, Hz (only used by `waveform = "chirp"`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub chirp_end_frequency_hz: Option<f64>,
    /// Voltage a step starts from, V (only used by `waveform = "step"`; unset: 0 V). The run
    /// starts at rest with it held: a move from this voltage to the amplitude.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step_from_v: Option<f64>,
}

/// Side-view layout, origin at the flap bearing B0, x along the horizontal flap, y up.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GeometryParams {
    /// Frame clamp A0 of actuator A0A, m.
    pub frame_clamp_m: [f64; 2],
    /// λ12: absolute tangent angle of A0A at A0, degrees from +x, counter-clockwise.
    pub frame_clamp_angle_deg: f64,
    /// Free curvature κ0 of A0A, 1/m, counter-clockwise positive along A0 → A.
    pub frame_actuator_curvature_per_m: f64,
    /// Flap clamp B of actuator AB, in the flap's frame, m.
    pub flap_clamp_m: [f64; 2],
    /// λ34: tangent angle of AB at B relative to the flap axis, degrees.
    pub flap_clamp_angle_deg: f64,
    /// Free curvature κ0 of AB, 1/m, signed along B → A.
    pub flap_actuator_curvature_per_m: f64,
}

/// The flap B0B with its clamp block and counterweight.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FlapParams {
    /// Plate length from B0 along +x, m.
    pub length_m: f64,
    /// Plate width (along the bearing axis), m.
    pub width_m: f64,
    /// Plate thickness, m.
    pub thickness_m: f64,
    /// Plate mass, kg.
    pub mass_kg: f64,
    /// Point mass of the clamp block at B, kg.
    pub clamp_mass_kg: f64,
    /// Counterweight point mass on the shaft, kg.
    pub counterweight_mass_kg: f64,
    /// Counterweight position along the shaft (flap frame x; < 0 behind B0), m.
    pub counterweight_position_m: f64,
    /// Viscous damping of the bearing B0, N·m·s/rad.
    pub bearing_damping_n_m_s_per_rad: f64,
}

/// Environment of the experiment.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EnvironmentParams {
    /// Gravitational acceleration (acting along −y), m/s².
    pub gravity_m_s2: f64,
}

/// Options of the 1-DOF analogue of the flap mode (Eq. 13–15). Its f0 and ζ are derived from
/// the mechanism's flap mode (modal analysis at the operating point), never stored; this table
/// is optional and only holds the forcing-path damping share and an explicit, labelled override.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AnalyticParams {
    /// Share of the damping that acts in the forcing path, 0…1 (1 = Eq. 13).
    #[serde(default = "default_forcing_damping_share")]
    pub forcing_damping_share: f64,
    /// Use `natural_frequency_hz` and `damping_ratio` below instead of the flap mode
    /// (an explicit override, labelled as such wherever the analogue is shown).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub override_flap_mode: bool,
    /// Override of the undamped natural frequency f0, Hz (only with `override_flap_mode`;
    /// presets written before the modal analysis carry a stored value here, which is ignored).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub natural_frequency_hz: Option<f64>,
    /// Override of the damping ratio ζ (only with `override_flap_mode`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping_ratio: Option<f64>,
}

impl Default for AnalyticParams {
    fn default() -> Self {
        Self {
            forcing_damping_share: default_forcing_damping_share(),
            override_flap_mode: false,
            natural_frequency_hz: None,
            damping_ratio: None,
        }
    }
}

impl AnalyticParams {
    /// The explicit override (f0 Hz, ζ), when the preset asks for one.
    pub fn explicit_override(&self) -> Option<(f64, f64)> {
        match (
            self.override_flap_mode,
            self.natural_frequency_hz,
            self.damping_ratio,
        ) {
            (true, Some(f), Some(z)) => Some((f, z)),
            _ => None,
        }
    }

    /// A one-line note when the table holds stored values that are not used (old presets).
    pub fn notice(&self) -> Option<String> {
        if self.override_flap_mode
            || (self.natural_frequency_hz.is_none() && self.damping_ratio.is_none())
        {
            return None;
        }
        Some(format!(
            "note: [analytic] natural_frequency_hz/damping_ratio ({}) are ignored: f0 and ζ now come from the flap mode at the operating point (set analytic.override_flap_mode = true to force them)",
            [
                self.natural_frequency_hz.map(|f| format!("{f} Hz")),
                self.damping_ratio.map(|z| format!("ζ {z}")),
            ]
            .into_iter()
            .flatten()
            .collect::<Vec<_>>()
            .join(", ")
        ))
    }
}

fn default_forcing_damping_share() -> f64 {
    1.0
}

crate::named_enum! {
    /// Which cell model the multibody simulation builds.
    pub enum CellFidelity ("cell model") {
        /// One revolute joint per element, the active layer statically condensed into it.
        Condensed = "condensed",
        /// The paper's two-layer cell: rocker, interface links, prismatic active layer.
        Full = "full",
    }
}

/// Numerical settings of the multibody simulation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SimulationParams {
    /// Integration time step, s (`None`: the shipped default of the chosen fidelity).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub time_step_s: Option<f64>,
    /// Cell model.
    pub cells: CellFidelity,
    /// Number of equal active cells the MFC region of each actuator is divided into
    /// (`None`: the elements of `[actuator]` as they are).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub active_cells: Option<i64>,
    /// Interval between recorded output rows, s.
    pub output_interval_s: f64,
    /// RMS error of the flap angle the step is chosen for, ° (`None`: the shipped
    /// [`DEFAULT_TOLERANCE_DEG`]); ignored when `time_step_s` fixes the step.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tolerance_deg: Option<f64>,
}

/// The shipped error target of a run whose step is not fixed: 0.01° RMS of the flap angle.
pub const DEFAULT_TOLERANCE_DEG: f64 = 0.01;

impl SimulationParams {
    /// The error target the step is chosen for, °, or None when the preset fixes the step.
    pub fn step_tolerance_deg(&self) -> Option<f64> {
        match self.time_step_s {
            Some(_) => None,
            None => Some(self.tolerance_deg.unwrap_or(DEFAULT_TOLERANCE_DEG)),
        }
    }
}

impl Default for SimulationParams {
    fn default() -> Self {
        Self {
            time_step_s: None,
            cells: CellFidelity::Condensed,
            active_cells: None,
            output_interval_s: 0.002,
            tolerance_deg: None,
        }
    }
}

impl GeometryParams {
    /// λ12 in radians.
    pub fn frame_clamp_angle_rad(&self) -> f64 {
        self.frame_clamp_angle_deg.to_radians()
    }
    /// λ34 in radians.
    pub fn flap_clamp_angle_rad(&self) -> f64 {
        self.flap_clamp_angle_deg.to_radians()
    }
}

impl ActuatorParams {
    /// Total actuator length, m.
    pub fn length_m(&self) -> f64 {
        self.element_lengths_m.iter().sum()
    }
}
