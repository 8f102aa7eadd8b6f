//! Quantities derived from a preset: the spring-damper values of Eq. 2–3 and 5–6, the
//! exciter stroke of Eq. 12 and the element sequence of one actuator. Computed, never stored.

use super::damping::{self, DampingModel, MaxwellBranch};
use super::params::{ActuatorParams, Preset, Waveform};
use super::thermal;

/// Converts N·m/rad to the paper's N·mm/° (Table 2).
pub const NM_PER_RAD_TO_NMM_PER_DEG: f64 = 1000.0 * std::f64::consts::PI / 180.0;

/// One pseudo-rigid-body element of an actuator with its spring-dampers (SI).
#[derive(Clone, Debug, PartialEq)]
pub struct Element {
    /// Element length L_j, m.
    pub length_m: f64,
    /// Whether it carries an MFC layer.
    pub active: bool,
    /// Rigidity of *each* of the two torsion springs of the passive layer (Eq. 2), N·m/rad.
    pub torsion_stiffness_n_m_per_rad: f64,
    /// Damping of each torsion spring-damper (Eq. 3), N·m·s/rad.
    pub torsion_damping_n_m_s_per_rad: f64,
    /// Traction rigidity k_l of the active layer (Eq. 5), N/m; 0 for a passive element.
    pub traction_stiffness_n_per_m: f64,
    /// Traction damping d_l of the active layer (Eq. 6), N·s/m; 0 for a passive element.
    pub traction_damping_n_s_per_m: f64,
    /// Exciter stroke per volt A_a/U (Eq. 12), m/V; 0 for a passive element.
    pub stroke_per_volt_m_per_v: f64,
    /// Mass per length of the element (passive + active layer), kg/m.
    pub mass_per_length_kg_per_m: f64,
}

impl Element {
    /// Element mass, kg.
    pub fn mass_kg(&self) -> f64 {
        self.mass_per_length_kg_per_m * self.length_m
    }

    /// Bending stiffness of the element as one joint with the active layer condensed in:
    /// K = E_p·I/L + k_l·e² (the two torsion springs in series, plus the traction spring at offset e), N·m/rad.
    pub fn condensed_stiffness_n_m_per_rad(&self, layer_offset_m: f64) -> f64 {
        0.5 * self.torsion_stiffness_n_m_per_rad
            + self.traction_stiffness_n_per_m * layer_offset_m * layer_offset_m
    }

    /// Damping of the condensed joint: C = d_θ/2 + d_l·e², N·m·s/rad.
    pub fn condensed_damping_n_m_s_per_rad(&self, layer_offset_m: f64) -> f64 {
        0.5 * self.torsion_damping_n_m_s_per_rad
            + self.traction_damping_n_s_per_m * layer_offset_m * layer_offset_m
    }
}

/// The paper's Table 2 for the first active cell, in the paper's units.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Table2 {
    /// Torsion spring rigidity in the passive layer, N·mm/°.
    pub torsion_rigidity_nmm_per_deg: f64,
    /// Torsion damping coefficient, N·mm/(°/s).
    pub torsion_damping_nmm_per_deg_s: f64,
    /// Traction spring rigidity in the active layer, N/mm.
    pub traction_rigidity_n_per_mm: f64,
    /// Traction damping coefficient, N/(mm/s).
    pub traction_damping_n_per_mm_s: f64,
    /// Linear motor stroke at the preset's voltage amplitude, mm.
    pub stroke_mm: f64,
}

/// Everything the models derive from a preset.
#[derive(Clone, Debug, PartialEq)]
pub struct Derived {
    /// The elements of one actuator, clamp to pin (after any active-cell refinement).
    pub elements: Vec<Element>,
    /// Offset e = (H_p + H_a)/2 of the MFC layer's mid-plane from the passive layer's, m.
    pub layer_offset_m: f64,
    /// Exciter stroke A_a of the first active cell at the preset's voltage amplitude (Eq. 12), m.
    pub stroke_m: f64,
    /// The MFC's thermal strain relative to the CFC as a stroke-equivalent voltage, V: added to
    /// every voltage the MFCs see (0 at the reference temperature; [`thermal::thermal_offset_v`]).
    pub thermal_offset_v: f64,
    /// Maxwell branches of each element's passive springs, relative to their relaxed
    /// stiffness (empty: elastic; [`damping::layer_springs`]).
    pub passive_branches: Vec<MaxwellBranch>,
    /// Maxwell branches of each active element's traction spring, relative to k_l.
    pub active_branches: Vec<MaxwellBranch>,
    /// Rayleigh's mass-proportional coefficient α on every link, 1/s (0 but under Rayleigh).
    pub mass_damping_per_s: f64,
}

impl Derived {
    /// Derives the element sequence and spring-dampers from the materials at the preset's
    /// temperature. The preset should be validated first (non-finite or non-positive inputs
    /// give non-finite outputs, never a panic).
    pub fn new(preset: &Preset) -> Self {
        let warm = thermal::actuator_at_temperature(preset);
        let a: &ActuatorParams = &warm;
        let layer_offset_m = 0.5 * (a.passive_thickness_m + a.active_thickness_m);
        let section = |b: f64, h: f64| b * h * h * h / 6.0;
        let passive_section = section(a.passive_width_m, a.passive_thickness_m);
        let active_area = a.active_width_m * a.active_thickness_m;
        let model = preset.damping.model;
        // The grades' dampers are the paper's law; the other models replace them.
        let (torsion_damping, traction_damping) = if model == DampingModel::Viscous {
            (
                a.passive_damping_grade
                    * passive_section
                    * (a.passive_youngs_modulus_pa * a.passive_density_kg_m3).sqrt(),
                2.0 * a.active_damping_grade
                    * active_area
                    * (a.active_youngs_modulus_pa * a.active_density_kg_m3).sqrt(),
            )
        } else {
            (0.0, 0.0)
        };
        let beta = if model == DampingModel::Rayleigh {
            preset.damping.rayleigh_stiffness_s
        } else {
            0.0
        };
        let passive_mu = a.passive_density_kg_m3 * a.passive_width_m * a.passive_thickness_m;
        let active_mu = a.active_density_kg_m3 * active_area;
        let make_element =
            |length_m: f64,
             active: bool,
             (torsion_stiffness, torsion_damping): (f64, f64),
             (traction_stiffness, traction_damping): (f64, f64)| Element {
                length_m,
                active,
                torsion_stiffness_n_m_per_rad: torsion_stiffness,
                torsion_damping_n_m_s_per_rad: torsion_damping,
                traction_stiffness_n_per_m: traction_stiffness,
                traction_damping_n_s_per_m: traction_damping,
                stroke_per_volt_m_per_v: if active {
                    a.d33_m_per_v * length_m / a.electrode_spacing_m
                } else {
                    0.0
                },
                mass_per_length_kg_per_m: passive_mu + if active { active_mu } else { 0.0 },
            };
        let springs = damping::layer_springs(preset);
        let relaxed = springs.relaxed_ratio;
        let make = |length_m: f64, active: bool| {
            let torsion_stiffness =
                relaxed * a.passive_youngs_modulus_pa * passive_section / length_m;
            let traction_stiffness = if active {
                relaxed * a.active_youngs_modulus_pa * active_area / length_m
            } else {
                0.0
            };
            make_element(
                length_m,
                active,
                (
                    torsion_stiffness,
                    torsion_damping + beta * torsion_stiffness,
                ),
                (
                    traction_stiffness,
                    if active {
                        traction_damping + beta * traction_stiffness
                    } else {
                        0.0
                    },
                ),
            )
        };
        let lengths = sequence_of(a, preset.simulation.active_cells);
        let elements: Vec<Element> = lengths.iter().map(|&(l, act)| make(l, act)).collect();
        let stroke_m = elements.iter().find(|e| e.active).map_or(0.0, |e| {
            e.stroke_per_volt_m_per_v * preset.excitation.voltage_amplitude_v
        });
        Self {
            elements,
            layer_offset_m,
            stroke_m,
            thermal_offset_v: thermal::thermal_offset_v(preset),
            passive_branches: springs.passive,
            active_branches: springs.active,
            mass_damping_per_s: if model == DampingModel::Rayleigh {
                preset.damping.rayleigh_mass_per_s
            } else {
                0.0
            },
        }
    }

    /// The first active cell (`None` if the actuator has none).
    pub fn first_active(&self) -> Option<&Element> {
        self.elements.iter().find(|e| e.active)
    }

    /// Table 2 of the paper for the first active cell (zeros if there is none).
    pub fn table2(&self) -> Table2 {
        let Some(e) = self.first_active() else {
            return Table2 {
                torsion_rigidity_nmm_per_deg: 0.0,
                torsion_damping_nmm_per_deg_s: 0.0,
                traction_rigidity_n_per_mm: 0.0,
                traction_damping_n_per_mm_s: 0.0,
                stroke_mm: 0.0,
            };
        };
        Table2 {
            torsion_rigidity_nmm_per_deg: e.torsion_stiffness_n_m_per_rad
                * NM_PER_RAD_TO_NMM_PER_DEG,
            torsion_damping_nmm_per_deg_s: e.torsion_damping_n_m_s_per_rad
                * NM_PER_RAD_TO_NMM_PER_DEG,
            traction_rigidity_n_per_mm: e.traction_stiffness_n_per_m / 1000.0,
            traction_damping_n_per_mm_s: e.traction_damping_n_s_per_m / 1000.0,
            stroke_mm: self.stroke_m * 1000.0,
        }
    }
}

/// The element lengths and activity of one actuator, with the MFC region re-divided into
/// `simulation.active_cells` equal cells when that is set (refinement studies). Validation
/// guarantees the active elements are contiguous when a refinement is asked for. Lengths at the
/// preset's temperature.
pub fn element_sequence(preset: &Preset) -> Vec<(f64, bool)> {
    sequence_of(
        &thermal::actuator_at_temperature(preset),
        preset.simulation.active_cells,
    )
}

fn sequence_of(a: &ActuatorParams, active_cells: Option<i64>) -> Vec<(f64, bool)> {
    let given: Vec<(f64, bool)> = a
        .element_lengths_m
        .iter()
        .zip(a.element_active.iter())
        .map(|(&l, &act)| (l, act))
        .collect();
    let Some(n) = active_cells else {
        return given;
    };
    let n_given = given.iter().filter(|e| e.1).count() as i64;
    if n == n_given || n < 1 {
        return given;
    }
    let active_len: f64 = given.iter().filter(|e| e.1).map(|e| e.0).sum();
    let mut out = Vec::new();
    let mut inserted = false;
    for &(l, act) in &given {
        if !act {
            out.push((l, act));
        } else if !inserted {
            out.extend(std::iter::repeat_n(
                (active_len / n as f64, true),
                n as usize,
            ));
            inserted = true;
        }
    }
    out
}

/// Highest and lowest voltage a signal of this shape reaches with amplitude `u`, V.
pub fn voltage_extremes(waveform: Waveform, u: f64) -> (f64, f64) {
    match waveform {
        Waveform::Pulsating | Waveform::Step | Waveform::Chirp => (u.min(0.0), u.max(0.0)),
        Waveform::Sine => (-u.abs(), u.abs()),
    }
}
