//! Static equilibrium of the condensed mechanism in reduced planar coordinates, by Newton's
//! method on the Lagrangian (potential energy with the loop closure at pin A as a constraint).
//! Gives the initial state of every run (the 0-V equilibrium under gravity) and the static
//! flap angle for a held voltage; independent of rapier, so it also cross-checks the
//! multibody model.

use glam::DVec2;

use super::layout::{Chain, Layout, rotate};
use crate::analysis::lsq::solve_dense;

/// Planar configuration: flap angle and the absolute bend angle of every element joint.
#[derive(Clone, Debug, PartialEq)]
pub struct Configuration {
    /// Flap angle φ (rotation in B0, counter-clockwise = open), rad.
    pub flap_angle_rad: f64,
    /// Bend angles of actuator A0A's element joints, rad.
    pub frame_bends_rad: Vec<f64>,
    /// Bend angles of actuator AB's element joints, rad.
    pub flap_bends_rad: Vec<f64>,
}

/// The statics problem could not be solved.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StaticsError {
    /// Newton's method did not converge (e.g. the actuators cannot reach each other).
    #[error("no static equilibrium found ({0}); the geometry may not close at pin A")]
    NoConvergence(String),
}

/// Condensed-model statics of one layout under a held voltage.
pub struct Statics<'a> {
    layout: &'a Layout,
    /// Joint stiffness K per element (same for both actuators), N·m/rad.
    stiffness: Vec<f64>,
    /// Rest angle per element joint of each chain (free curvature + piezo moment / K), rad.
    frame_rest: Vec<f64>,
    flap_rest: Vec<f64>,
}

/// Rest angles of a chain's condensed joints at held voltage `u`: κ0·L + sense·e·k_l·x3/K.
fn rest_angles(chain: &Chain, layer_offset_m: f64, voltage_v: f64) -> Vec<f64> {
    chain
        .elements
        .iter()
        .zip(chain.rest_bends_rad())
        .map(|(e, r)| {
            let k = e.condensed_stiffness_n_m_per_rad(layer_offset_m);
            let x3 = e.stroke_per_volt_m_per_v * voltage_v;
            r + chain.mfc_sense() * layer_offset_m * e.traction_stiffness_n_per_m * x3 / k
        })
        .collect()
}

fn perp(v: DVec2) -> DVec2 {
    DVec2::new(-v.y, v.x)
}

impl<'a> Statics<'a> {
    /// The statics of `layout` with `voltage_v` held on both MFCs (the layout's thermal
    /// strain added as its stroke-equivalent voltage).
    pub fn new(layout: &'a Layout, layer_offset_m: f64, voltage_v: f64) -> Self {
        let stroke_voltage_v = voltage_v + layout.thermal_offset_v;
        let stiffness = layout
            .frame_chain
            .elements
            .iter()
            .map(|e| e.condensed_stiffness_n_m_per_rad(layer_offset_m))
            .collect();
        Self {
            layout,
            stiffness,
            frame_rest: rest_angles(&layout.frame_chain, layer_offset_m, stroke_voltage_v),
            flap_rest: rest_angles(&layout.flap_chain, layer_offset_m, stroke_voltage_v),
        }
    }

    /// The flap with AB's clamped half element (condensed mass distribution).
    pub(super) fn flap_mass(&self) -> super::layout::PlanarMass {
        self.layout
            .flap_mass
            .combine(self.layout.flap_chain.clamped_mass())
    }

    /// The layout these statics belong to.
    pub(super) fn layout(&self) -> &Layout {
        self.layout
    }

    /// Configuration as the coordinate vector [φ, A0A bends…, AB bends…], rad.
    pub(super) fn pack(c: &Configuration) -> Vec<f64> {
        std::iter::once(c.flap_angle_rad)
            .chain(c.frame_bends_rad.iter().copied())
            .chain(c.flap_bends_rad.iter().copied())
            .collect()
    }

    pub(super) fn n(&self) -> usize {
        self.stiffness.len()
    }

    pub(super) fn unpack(&self, q: &[f64]) -> Configuration {
        let n = self.n();
        Configuration {
            flap_angle_rad: q[0],
            frame_bends_rad: q[1..1 + n].to_vec(),
            flap_bends_rad: q[1 + n..1 + 2 * n].to_vec(),
        }
    }

    /// Potential energy (elastic + gravitational), J.
    pub fn potential_energy(&self, c: &Configuration) -> f64 {
        let l = self.layout;
        let g = l.gravity_m_s2;
        let elastic = |bends: &[f64], rest: &[f64]| -> f64 {
            bends
                .iter()
                .zip(rest)
                .zip(&self.stiffness)
                .map(|((b, r), k)| 0.5 * k * (b - r).powi(2))
                .sum()
        };
        let mut u = elastic(&c.frame_bends_rad, &self.frame_rest)
            + elastic(&c.flap_bends_rad, &self.flap_rest);
        let flap = self.flap_mass();
        u += g * flap.mass_kg * rotate(flap.com_m, c.flap_angle_rad).y;
        for (chain, bends, body_angle) in [
            (&l.frame_chain, &c.frame_bends_rad, 0.0),
            (&l.flap_chain, &c.flap_bends_rad, c.flap_angle_rad),
        ] {
            let (links, _) = chain.pose(bends);
            for (k, (p, a)) in links.iter().enumerate() {
                let m = chain.link_mass(k);
                let com = rotate(*p + rotate(m.com_m, *a), body_angle);
                u += g * m.mass_kg * com.y;
            }
        }
        u
    }

    /// Gap at pin A (tip of A0A minus tip of AB, world), m, and its Jacobian (2 rows).
    pub(super) fn closure(&self, q: &[f64]) -> (DVec2, Vec<DVec2>) {
        let c = self.unpack(q);
        let l = self.layout;
        let n = self.n();
        let (links1, tip1) = l.frame_chain.pose(&c.frame_bends_rad);
        let (links2, tip2_local) = l.flap_chain.pose(&c.flap_bends_rad);
        let tip2 = rotate(tip2_local, c.flap_angle_rad);
        let mut jac = vec![DVec2::ZERO; 1 + 2 * n];
        jac[0] = -perp(tip2);
        for (k, (p, _)) in links1.iter().enumerate() {
            jac[1 + k] = perp(tip1 - *p);
        }
        for (k, (p, _)) in links2.iter().enumerate() {
            jac[1 + n + k] = -perp(tip2 - rotate(*p, c.flap_angle_rad));
        }
        (tip1 - tip2, jac)
    }

    /// Gradient of the potential energy, by rotation of everything downstream of each joint.
    pub(super) fn gradient(&self, q: &[f64]) -> Vec<f64> {
        let c = self.unpack(q);
        let l = self.layout;
        let g = l.gravity_m_s2;
        let n = self.n();
        let mut grad = vec![0.0; 1 + 2 * n];
        let flap = self.flap_mass();
        grad[0] = g * flap.mass_kg * rotate(flap.com_m, c.flap_angle_rad).x;
        for (offset, chain, bends, rest, body_angle) in [
            (1, &l.frame_chain, &c.frame_bends_rad, &self.frame_rest, 0.0),
            (
                1 + n,
                &l.flap_chain,
                &c.flap_bends_rad,
                &self.flap_rest,
                c.flap_angle_rad,
            ),
        ] {
            let (links, _) = chain.pose(bends);
            let coms: Vec<(f64, DVec2)> = links
                .iter()
                .enumerate()
                .map(|(k, (p, a))| {
                    let m = chain.link_mass(k);
                    (m.mass_kg, rotate(*p + rotate(m.com_m, *a), body_angle))
                })
                .collect();
            for j in 0..n {
                let joint = rotate(links[j].0, body_angle);
                let moment: f64 = coms[j..].iter().map(|(m, com)| m * (com.x - joint.x)).sum();
                grad[offset + j] = self.stiffness[j] * (bends[j] - rest[j]) + g * moment;
            }
            if offset > 1 {
                // Rotating the flap turns the whole AB chain about B0.
                grad[0] += g * coms.iter().map(|(m, com)| m * com.x).sum::<f64>();
            }
        }
        grad
    }

    pub(super) fn lagrangian_gradient(&self, q: &[f64], lambda: DVec2) -> Vec<f64> {
        let mut g = self.gradient(q);
        let (_, jac) = self.closure(q);
        for (gi, ji) in g.iter_mut().zip(&jac) {
            *gi += ji.dot(lambda);
        }
        g
    }

    /// Hessian of the Lagrangian U + λ·gap at `q` by central differences (step `h`, rad) of its
    /// analytic gradient, row-major dim × dim.
    pub(super) fn lagrangian_hessian(&self, q: &[f64], lambda: DVec2, h: f64) -> Vec<f64> {
        let dim = q.len();
        let mut hessian = vec![0.0; dim * dim];
        for j in 0..dim {
            let mut qp = q.to_vec();
            let mut qm = q.to_vec();
            qp[j] += h;
            qm[j] -= h;
            let gp = self.lagrangian_gradient(&qp, lambda);
            let gm = self.lagrangian_gradient(&qm, lambda);
            for i in 0..dim {
                hessian[i * dim + j] = (gp[i] - gm[i]) / (2.0 * h);
            }
        }
        hessian
    }

    /// The equilibrium nearest to `start` (Newton on the KKT system; Hessian by central
    /// differences of the analytic gradient).
    pub fn solve(&self, start: &Configuration) -> Result<Configuration, StaticsError> {
        let n = self.n();
        let dim = 1 + 2 * n;
        let mut q = Self::pack(start);
        let mut lambda = DVec2::ZERO;
        let h = 1e-7;
        for _ in 0..60 {
            let grad = self.lagrangian_gradient(&q, lambda);
            let (gap, jac) = self.closure(&q);
            let size = dim + 2;
            let mut a = vec![0.0; size * size];
            let hessian = self.lagrangian_hessian(&q, lambda, h);
            for i in 0..dim {
                a[i * size..i * size + dim].copy_from_slice(&hessian[i * dim..(i + 1) * dim]);
            }
            for i in 0..dim {
                a[i * size + dim] = jac[i].x;
                a[i * size + dim + 1] = jac[i].y;
                a[dim * size + i] = jac[i].x;
                a[(dim + 1) * size + i] = jac[i].y;
            }
            let mut rhs: Vec<f64> = grad.iter().map(|g| -g).chain([-gap.x, -gap.y]).collect();
            if !solve_dense(&mut a, &mut rhs, size) {
                return Err(StaticsError::NoConvergence("singular Newton system".into()));
            }
            // Limit the step so a poor start cannot jump to another branch.
            let largest = rhs[..dim].iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let scale = if largest > 0.05 { 0.05 / largest } else { 1.0 };
            for i in 0..dim {
                q[i] += scale * rhs[i];
            }
            lambda += scale * DVec2::new(rhs[dim], rhs[dim + 1]);
            if !q.iter().all(|v| v.is_finite()) {
                return Err(StaticsError::NoConvergence("non-finite iterate".into()));
            }
            if scale == 1.0 && largest < 1e-13 {
                let (gap, _) = self.closure(&q);
                if gap.length() < 1e-12 {
                    return Ok(self.unpack(&q));
                }
            }
        }
        let (gap, _) = self.closure(&q);
        Err(StaticsError::NoConvergence(format!(
            "after 60 Newton steps the gap at A is {:.3e} m",
            gap.length()
        )))
    }

    /// The unstressed configuration at φ = 0 (where the two chains meet at A by design).
    pub fn rest_configuration(&self) -> Configuration {
        Configuration {
            flap_angle_rad: 0.0,
            frame_bends_rad: self.layout.frame_chain.rest_bends_rad(),
            flap_bends_rad: self.layout.flap_chain.rest_bends_rad(),
        }
    }
}

/// The condensed statics configuration of a validated preset with `voltage_v` held on both
/// MFCs (from the 0-V equilibrium, so the branch is the one every run starts on).
pub fn static_configuration(
    preset: &crate::model::Preset,
    voltage_v: f64,
) -> Result<Configuration, StaticsError> {
    let layout = Layout::new(preset);
    let d = crate::model::Derived::new(preset);
    let zero = Statics::new(&layout, d.layer_offset_m, 0.0);
    let start = zero.solve(&zero.rest_configuration())?;
    Statics::new(&layout, d.layer_offset_m, voltage_v).solve(&start)
}

/// The static flap angle of a validated preset with `voltage_v` held, rad.
pub fn static_flap_angle_rad(
    preset: &crate::model::Preset,
    voltage_v: f64,
) -> Result<f64, StaticsError> {
    Ok(static_configuration(preset, voltage_v)?.flap_angle_rad)
}

/// Solves (J·Jᵀ)·x = b for the two-row closure Jacobian given by its per-coordinate columns
/// `jac` (Cramer's rule); `None` when J·Jᵀ is singular.
pub(super) fn solve_closure_normal(jac: &[DVec2], b: DVec2) -> Option<DVec2> {
    let (mut a00, mut a01, mut a11) = (0.0, 0.0, 0.0);
    for j in jac {
        a00 += j.x * j.x;
        a01 += j.x * j.y;
        a11 += j.y * j.y;
    }
    let det = a00 * a11 - a01 * a01;
    if det.abs() < 1e-30 {
        return None;
    }
    Some(DVec2::new(
        (a11 * b.x - a01 * b.y) / det,
        (-a01 * b.x + a00 * b.y) / det,
    ))
}
