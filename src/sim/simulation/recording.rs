//! What a simulation records and shows: the named columns of its time series, one row per
//! sample, and the snapshot the renderer draws.

use super::Simulation;
use crate::sim::mechanism::Actuator;
use crate::sim::piezo_drive::PiezoDrive;
use crate::sim::rapier_util::Dof;
use crate::sim::snapshot::Snapshot;

impl Simulation {
    pub(super) fn column_names(&self) -> Vec<String> {
        let mut c: Vec<String> = [
            "t_s",
            "voltage_v",
            "x3_m",
            "x4_m",
            "flap_deg",
            "flap_rate_deg_s",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        for s in self.mech.springs.iter().filter(|s| s.traction.is_some()) {
            let a = s.actuator.name();
            c.push(format!("x3_{a}_e{}_m", s.element + 1));
            c.push(format!("x4_{a}_e{}_m", s.element + 1));
        }
        for a in Actuator::BOTH {
            for j in 0..self.derived.elements.len() {
                c.push(format!("bend_{}_e{}_deg", a.name(), j + 1));
            }
        }
        for e in [
            "kinetic_j",
            "elastic_j",
            "gravitational_j",
            "dissipated_j",
            "exciter_work_j",
            "energy_residual_j",
            "voltage_command_v",
            "x3_free_m",
        ] {
            c.push(e.to_string());
        }
        c
    }

    /// Extension x4 of each active layer (the traction spring's end), m, with its exciter x3.
    pub(super) fn active_layers(&self) -> Vec<(f64, f64)> {
        let u = self.drive.effective_v(self.time_s);
        self.mech
            .springs
            .iter()
            .zip(&self.dofs)
            .filter_map(|(s, d)| {
                s.traction
                    .map(|tr| (tr.stroke_per_volt_m_per_v * u, tr.lever * (d.q - s.rest)))
            })
            .collect()
    }

    /// Bend of each element (deformation from the unstressed shape), rad: `[actuator][element]`.
    pub fn element_bends_rad(&self) -> Vec<Vec<f64>> {
        let n = self.derived.elements.len();
        let mut out = vec![vec![0.0; n]; 2];
        for (s, d) in self.mech.springs.iter().zip(&self.dofs) {
            if s.dof == Dof::Angular {
                out[s.actuator.index()][s.element] += d.q - s.rest;
            }
        }
        out
    }

    pub(super) fn sample_row(&self) -> Vec<f64> {
        let layers = self.active_layers();
        let (x3, x4) = layers.first().copied().unwrap_or((0.0, 0.0));
        let mut row = Vec::with_capacity(self.recorder.columns().len());
        row.extend([
            self.time_s,
            self.drive.reference_v(self.time_s),
            x3,
            x4,
            self.flap_angle_rad().to_degrees(),
            self.flap_rate_rad_s().to_degrees(),
        ]);
        for (x3, x4) in &layers {
            row.push(*x3);
            row.push(*x4);
        }
        for bends in self.element_bends_rad() {
            row.extend(bends.iter().map(|b| b.to_degrees()));
        }
        let e = self.energies();
        row.extend([
            e.kinetic_j,
            e.elastic_j,
            e.gravitational_j,
            e.dissipated_j,
            e.exciter_work_j,
            e.residual_j(self.initial_mechanical_j),
            self.drive.command(self.time_s).0,
            self.free_stroke_m(),
        ]);
        row
    }

    /// Free stroke of one MFC (all its active cells together) at the current time, m: the
    /// hysteretic stroke when the preset has hysteresis, else d33·U·L/t_IDE.
    pub fn free_stroke_m(&self) -> f64 {
        let per_volt: f64 = self
            .derived
            .elements
            .iter()
            .map(|e| e.stroke_per_volt_m_per_v)
            .sum();
        per_volt * self.drive.effective_v(self.time_s)
    }

    /// The voltage applied to the MFCs now, V (the compensated command, or the signal itself).
    pub fn command_voltage_v(&self) -> f64 {
        self.drive.command(self.time_s).0
    }

    /// The MFC drive (signal, hysteresis, compensation).
    pub fn drive(&self) -> &PiezoDrive {
        &self.drive
    }

    /// The current state for drawing.
    pub fn snapshot(&self) -> Snapshot {
        let n = self.derived.elements.len();
        let u = self.drive.effective_v(self.time_s);
        let mut snap = Snapshot {
            time_s: self.time_s,
            voltage_v: self.drive.command(self.time_s).0,
            frequency_hz: self.drive.excitation().frequency_at_hz(self.time_s),
            cycle: self.drive.excitation().cycle_of(self.time_s),
            flap_angle_rad: self.flap_angle_rad(),
            bends_rad: [
                self.layout.frame_chain.rest_bends_rad(),
                self.layout.flap_chain.rest_bends_rad(),
            ],
            extension_m: [vec![0.0; n], vec![0.0; n]],
            stroke_m: [vec![0.0; n], vec![0.0; n]],
            moment_n_m: [vec![0.0; n], vec![0.0; n]],
            traction_force_n: [vec![0.0; n], vec![0.0; n]],
        };
        for (s, d) in self.mech.springs.iter().zip(&self.dofs) {
            let (a, e) = (s.actuator.index(), s.element.min(n.saturating_sub(1)));
            let dq = d.q - s.rest;
            if s.dof == Dof::Angular {
                snap.bends_rad[a][e] += dq;
                snap.moment_n_m[a][e] = s.passive_stiffness * dq;
            }
            if let Some(tr) = s.traction {
                let x3 = tr.stroke_per_volt_m_per_v * u;
                let x4 = tr.lever * dq;
                snap.extension_m[a][e] = x4;
                snap.stroke_m[a][e] = x3;
                snap.traction_force_n[a][e] = tr.stiffness_n_per_m * (x4 - x3);
            }
        }
        snap
    }
}
