//! What the renderer needs of one instant of a run.

/// What the renderer needs of one instant: the flap angle and every element's bend and layer
/// state (both actuators, clamp to pin), in SI units.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Snapshot {
    /// Simulated time, s.
    pub time_s: f64,
    /// Input voltage, V.
    pub voltage_v: f64,
    /// Instantaneous excitation frequency, Hz (0 when off).
    pub frequency_hz: f64,
    /// Current cycle and number of cycles, while the burst runs.
    pub cycle: Option<(u32, u32)>,
    /// Flap angle φ, rad.
    pub flap_angle_rad: f64,
    /// Absolute bend angle of each element (free curvature + deformation), rad: `[actuator][element]`.
    pub bends_rad: [Vec<f64>; 2],
    /// Active-layer extension x4 per element (0 for passive ones), m.
    pub extension_m: [Vec<f64>; 2],
    /// Exciter stroke x3 per element, m.
    pub stroke_m: [Vec<f64>; 2],
    /// Elastic moment of each element's passive layer, N·m.
    pub moment_n_m: [Vec<f64>; 2],
    /// Traction spring force per element k_l·(x4 − x3), N (0 for passive ones).
    pub traction_force_n: [Vec<f64>; 2],
}
