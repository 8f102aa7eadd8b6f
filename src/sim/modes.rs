//! Modes of a linear mechanical system M·ÿ + C·ẏ + K·y = f: the undamped normal modes
//! (K·φ = ω²·M·φ) for shapes and natural frequencies, and the damped eigenvalues of the state
//! matrix for damping ratios and damped frequencies; and the modal analysis of the mechanism at
//! an operating point, with the flap mode picked out.

use nalgebra::{Cholesky, DMatrix, DVector, SymmetricEigen};
use num_complex::Complex64;
use serde::Serialize;

use super::error::SimError;
use super::linearize::LinearModel;
use super::statics::Configuration;
use crate::model::Preset;

/// One mode of vibration.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Mode {
    /// Undamped natural frequency f_n = ω_n/2π, Hz (from the damped eigenvalues: |λ|/2π, or
    /// √(λ1·λ2)/2π for an over-damped pair).
    pub natural_frequency_hz: f64,
    /// Damped frequency Im(λ)/2π, Hz (0 for an over-damped mode).
    pub damped_frequency_hz: f64,
    /// Damping ratio ζ (> 1 for an over-damped mode).
    pub damping_ratio: f64,
    /// Frequency of the undamped normal mode √(φᵀKφ / φᵀMφ)/2π, Hz.
    pub undamped_frequency_hz: f64,
    /// Share of the mode's kinetic energy carried by the flap body (plate, clamp block,
    /// counterweight), 0…1.
    pub flap_participation: f64,
    /// Shape: every planar coordinate (flap angle, then each element's bend), rad, scaled so the
    /// largest component is +1.
    pub shape: Vec<f64>,
    /// True when ζ came from a Rayleigh quotient because the damped eigenvalues could not be
    /// matched to this mode unambiguously.
    pub damping_estimated: bool,
}

/// Undamped normal modes of (M, K), ascending: (ω², M-normalised shape). M must be positive definite.
pub fn normal_modes(m: &DMatrix<f64>, k: &DMatrix<f64>) -> Option<Vec<(f64, DVector<f64>)>> {
    let chol = Cholesky::new(m.clone())?;
    let l = chol.l();
    let l_inv = l.clone().try_inverse()?;
    let a = &l_inv * k * l_inv.transpose();
    let a = 0.5 * (&a + a.transpose());
    let eig = SymmetricEigen::new(a);
    let mut out: Vec<(f64, DVector<f64>)> = (0..m.nrows())
        .map(|i| {
            let v = eig.eigenvectors.column(i).into_owned();
            (eig.eigenvalues[i], l_inv.transpose() * v)
        })
        .collect();
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    Some(out)
}

/// Eigenvalues of the state matrix [[0, I], [−M⁻¹K, −M⁻¹C]] with their displacement
/// eigenvectors (by inverse iteration), 1/s.
pub fn damped_poles(
    m: &DMatrix<f64>,
    c: &DMatrix<f64>,
    k: &DMatrix<f64>,
) -> Option<Vec<(Complex64, DVector<Complex64>)>> {
    let n = m.nrows();
    let m_inv = m.clone().try_inverse()?;
    let mut a = DMatrix::<f64>::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, n + i)] = 1.0;
    }
    let mk = -(&m_inv * k);
    let mc = -(&m_inv * c);
    a.view_mut((n, 0), (n, n)).copy_from(&mk);
    a.view_mut((n, n), (n, n)).copy_from(&mc);
    let eigenvalues = a.complex_eigenvalues();
    let ac = a.map(|v| Complex64::new(v, 0.0));
    let mut out = Vec::with_capacity(2 * n);
    for &lambda in eigenvalues.iter() {
        // Shift slightly off the eigenvalue so the LU stays regular; two solves converge.
        let shift = lambda + Complex64::new(1e-9 * (1.0 + lambda.norm()), 1e-9 * lambda.norm());
        let mut shifted = ac.clone();
        for i in 0..2 * n {
            shifted[(i, i)] -= shift;
        }
        let lu = shifted.lu();
        let mut v = DVector::from_fn(2 * n, |i, _| Complex64::new(1.0 + 0.1 * i as f64, 0.3));
        for _ in 0..3 {
            v = lu.solve(&v)?;
            let norm = v.norm();
            if !(norm.is_finite() && norm > 0.0) {
                return None;
            }
            v /= Complex64::new(norm, 0.0);
        }
        out.push((lambda, v.rows(0, n).into_owned()));
    }
    Some(out)
}

/// M-weighted modal assurance criterion between a real shape and a complex one, 0…1.
fn mac(m: &DMatrix<f64>, phi: &DVector<f64>, v: &DVector<Complex64>) -> f64 {
    let mphi = m * phi;
    let num: Complex64 = mphi.iter().zip(v.iter()).map(|(a, b)| *a * b).sum();
    let vv: f64 = (0..v.len())
        .map(|i| {
            (0..v.len())
                .map(|j| (v[i].conj() * m[(i, j)] * v[j]).re)
                .sum::<f64>()
        })
        .sum();
    let pp = phi.dot(&mphi);
    if vv <= 0.0 || pp <= 0.0 {
        return 0.0;
    }
    num.norm_sqr() / (vv * pp)
}

/// The modes of M·ÿ + C·ẏ + K·y = f, ascending in natural frequency. `flap_share(shape)` gives
/// the share of kinetic energy in the flap for an M-normalised shape; `expand` maps a shape to
/// the coordinates reported.
pub fn modes_of(
    m: &DMatrix<f64>,
    c: &DMatrix<f64>,
    k: &DMatrix<f64>,
    flap_share: impl Fn(&DVector<f64>) -> f64,
    expand: impl Fn(&DVector<f64>) -> Vec<f64>,
) -> Option<Vec<Mode>> {
    let normal = normal_modes(m, k)?;
    let poles = damped_poles(m, c, k)?;
    // Each pole (one of every conjugate pair) to the normal mode its shape resembles most.
    let mut assigned: Vec<Vec<Complex64>> = vec![Vec::new(); normal.len()];
    for (lambda, v) in &poles {
        if lambda.im < 0.0 {
            continue;
        }
        let best = (0..normal.len())
            .max_by(|&a, &b| mac(m, &normal[a].1, v).total_cmp(&mac(m, &normal[b].1, v)))?;
        assigned[best].push(*lambda);
    }
    let modes = normal
        .iter()
        .zip(&assigned)
        .map(|((w2, phi), poles)| {
            let w_undamped = w2.max(0.0).sqrt();
            let pm = phi.dot(&(m * phi));
            let pc = phi.dot(&(c * phi));
            let pk = phi.dot(&(k * phi));
            let rayleigh_zeta = if pk > 0.0 && pm > 0.0 {
                pc / (2.0 * (pk * pm).sqrt())
            } else {
                0.0
            };
            let (wn, zeta, wd, estimated) = match poles.as_slice() {
                [p] if p.im > 0.0 => (p.norm(), -p.re / p.norm(), p.im, false),
                [p, q] if p.im == 0.0 && q.im == 0.0 && p.re * q.re > 0.0 => {
                    let wn = (p.re * q.re).sqrt();
                    (wn, -(p.re + q.re) / (2.0 * wn), 0.0, false)
                }
                _ => {
                    let wd = if rayleigh_zeta < 1.0 {
                        w_undamped * (1.0 - rayleigh_zeta * rayleigh_zeta).sqrt()
                    } else {
                        0.0
                    };
                    (w_undamped, rayleigh_zeta, wd, true)
                }
            };
            let mut shape = expand(phi);
            let largest = shape
                .iter()
                .copied()
                .max_by(|a, b| a.abs().total_cmp(&b.abs()))
                .unwrap_or(1.0);
            if largest != 0.0 {
                shape.iter_mut().for_each(|s| *s /= largest);
            }
            let tau = std::f64::consts::TAU;
            Mode {
                natural_frequency_hz: wn / tau,
                damped_frequency_hz: wd / tau,
                damping_ratio: zeta,
                undamped_frequency_hz: w_undamped / tau,
                flap_participation: flap_share(phi),
                shape,
                damping_estimated: estimated,
            }
        })
        .collect::<Vec<_>>();
    let mut modes = modes;
    modes.sort_by(|a, b| a.natural_frequency_hz.total_cmp(&b.natural_frequency_hz));
    Some(modes)
}

/// Fixed-point iterations of a viscoelastic mode's frequency (converges in 3–5: the branches'
/// stiffening changes slowly with frequency).
const MODE_FREQUENCY_ITERATIONS: usize = 12;

/// The modal analysis of the mechanism at one operating point.
#[derive(Clone, Debug)]
pub struct ModalAnalysis {
    /// The linear model it was computed from.
    pub linear: LinearModel,
    /// All modes, ascending in natural frequency.
    pub modes: Vec<Mode>,
    /// Index of the flap mode (the largest flap participation).
    pub flap_mode_index: usize,
}

impl ModalAnalysis {
    /// Linearises the condensed mechanism of `preset` with `held_voltage_v` held and solves
    /// for its modes.
    pub fn at_voltage(preset: &Preset, held_voltage_v: f64) -> Result<Self, SimError> {
        Self::of(LinearModel::condensed(preset, held_voltage_v)?)
    }

    /// The modes of a linear model. With viscoelastic layers each mode is the one of the
    /// matrices at its own frequency (a fixed point: the branches stiffen and damp a mode by
    /// what they do at the frequency it vibrates at).
    pub fn of(linear: LinearModel) -> Result<Self, SimError> {
        let relaxed = Self::modes_at(&linear, 0.0)?;
        let modes = if linear.is_viscoelastic() {
            (0..relaxed.len())
                .map(|i| {
                    let mut mode = relaxed[i].clone();
                    for _ in 0..MODE_FREQUENCY_ITERATIONS {
                        let omega = std::f64::consts::TAU * mode.natural_frequency_hz;
                        let Some(next) = Self::modes_at(&linear, omega)?.get(i).cloned() else {
                            break;
                        };
                        let change = (next.natural_frequency_hz - mode.natural_frequency_hz).abs();
                        mode = next;
                        if change <= 1e-10 * mode.natural_frequency_hz {
                            break;
                        }
                    }
                    Ok(mode)
                })
                .collect::<Result<Vec<_>, SimError>>()?
        } else {
            relaxed
        };
        let flap_mode_index = (0..modes.len())
            .max_by(|&a, &b| {
                modes[a]
                    .flap_participation
                    .total_cmp(&modes[b].flap_participation)
            })
            .unwrap_or(0);
        Ok(Self {
            linear,
            modes,
            flap_mode_index,
        })
    }

    /// The modes of the linear model's matrices at `omega` rad/s (0: the relaxed ones).
    fn modes_at(linear: &LinearModel, omega: f64) -> Result<Vec<Mode>, SimError> {
        let flap_inertia = linear.flap_inertia_kg_m2;
        let basis = &linear.basis;
        let full_mass = &linear.mass;
        let (damping, stiffness) = linear.reduced_at(omega);
        modes_of(
            &linear.reduced_mass,
            &damping,
            &stiffness,
            |y| {
                let q = basis * y;
                let total = q.dot(&(full_mass * &q));
                if total > 0.0 {
                    flap_inertia * q[0] * q[0] / total
                } else {
                    0.0
                }
            },
            |y| (basis * y).iter().copied().collect(),
        )
        .ok_or_else(|| SimError::Internal("modal eigenproblem failed".into()))
    }

    /// The flap mode.
    pub fn flap_mode(&self) -> &Mode {
        &self.modes[self.flap_mode_index]
    }

    /// The configuration of mode `index` at phase `phase_rad` of its cycle, the largest shape
    /// component swinging ±`amplitude_rad` about the equilibrium (projected onto the closure).
    pub fn animated(&self, index: usize, amplitude_rad: f64, phase_rad: f64) -> Configuration {
        match self.modes.get(index) {
            Some(m) => {
                let s = amplitude_rad * phase_rad.sin();
                let delta: Vec<f64> = m.shape.iter().map(|v| v * s).collect();
                self.linear.displaced(&delta)
            }
            None => self.linear.equilibrium.clone(),
        }
    }

    /// A drawable snapshot of a configuration of this operating point (the held voltage on the
    /// MFCs, the elastic moments of the condensed joints).
    pub fn snapshot(&self, config: &Configuration) -> super::Snapshot {
        let lin = &self.linear;
        let chains = [&lin.layout.frame_chain, &lin.layout.flap_chain];
        let bends = [&config.frame_bends_rad, &config.flap_bends_rad];
        let mut snap = super::Snapshot {
            time_s: 0.0,
            voltage_v: lin.held_voltage_v,
            frequency_hz: 0.0,
            cycle: None,
            flap_angle_rad: config.flap_angle_rad,
            ..Default::default()
        };
        for a in 0..2 {
            let rest = chains[a].rest_bends_rad();
            snap.bends_rad[a] = bends[a].clone();
            for (k, el) in chains[a].elements.iter().enumerate() {
                let dq = bends[a][k] - rest[k];
                let x3 =
                    el.stroke_per_volt_m_per_v * (lin.held_voltage_v + lin.layout.thermal_offset_v);
                let x4 = if el.active {
                    chains[a].mfc_sense() * lin.layer_offset_m * dq
                } else {
                    0.0
                };
                snap.moment_n_m[a].push(0.5 * el.torsion_stiffness_n_m_per_rad * dq);
                snap.extension_m[a].push(x4);
                snap.stroke_m[a].push(if el.active { x3 } else { 0.0 });
                snap.traction_force_n[a].push(el.traction_stiffness_n_per_m * (x4 - x3));
            }
        }
        snap
    }

    /// Static flap angle at the operating point, rad.
    pub fn equilibrium_flap_angle_rad(&self) -> f64 {
        self.linear.equilibrium.flap_angle_rad
    }
}
