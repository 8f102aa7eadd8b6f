//! Linearisation of the condensed mechanism about its static equilibrium under gravity with a
//! voltage held on both MFCs: mass, damping and stiffness matrices, first in the planar
//! coordinates of [`super::statics`] (flap angle and every element's bend angle) and then in
//! independent coordinates, the pin-A closure eliminated through the null space of its Jacobian.
//!
//! The stiffness is the Hessian of the Lagrangian U + λ·gap at the equilibrium, so it holds the
//! geometric stiffness of gravity and of the pre-stressed chain (the closure force λ) at that
//! configuration, not only the joint springs. Everything comes from the same parameters, the
//! same layout and the same mass distribution as the rapier model.

use glam::DVec2;
use nalgebra::{DMatrix, DVector, SymmetricEigen};
use num_complex::Complex64;

use super::error::SimError;
use super::layout::{Chain, rotate};
use super::statics;
use super::statics::{Configuration, Statics, StaticsError};
use crate::model::damping::complex_modulus_ratio;
use crate::model::{Derived, MaxwellBranch, Preset};

/// The linear model of the condensed mechanism at one operating point. SI: angles in rad,
/// inertias in kg·m², damping in N·m·s/rad, stiffness in N·m/rad, inputs per volt.
#[derive(Clone, Debug)]
pub struct LinearModel {
    /// Voltage held on both MFCs at the operating point, V.
    pub held_voltage_v: f64,
    /// The static equilibrium linearised about.
    pub equilibrium: Configuration,
    /// Names of the planar coordinates: `flap`, `A0A e1` … `AB e5`.
    pub coordinate_names: Vec<String>,
    /// Mass matrix in the planar coordinates (symmetric, positive definite).
    pub mass: DMatrix<f64>,
    /// Damping matrix in the planar coordinates (the condensed joint dampers, the bearing).
    pub damping: DMatrix<f64>,
    /// Stiffness matrix in the planar coordinates: Hessian of U + λ·gap (symmetrised).
    pub stiffness: DMatrix<f64>,
    /// Largest asymmetry |H − Hᵀ| of the finite-difference Hessian relative to its largest entry.
    pub stiffness_asymmetry: f64,
    /// Generalized force per volt through the traction springs (k_l path), N·m/V.
    pub input_stiffness: DVector<f64>,
    /// Generalized force per volt/s through the traction dampers (d_l path), N·m·s/V.
    pub input_damping: DVector<f64>,
    /// Orthonormal basis N of the closure Jacobian's null space: planar q = N·y.
    pub basis: DMatrix<f64>,
    /// Nᵀ·M·N.
    pub reduced_mass: DMatrix<f64>,
    /// Nᵀ·C·N.
    pub reduced_damping: DMatrix<f64>,
    /// Nᵀ·K·N.
    pub reduced_stiffness: DMatrix<f64>,
    /// Exciter stroke per volt of the active cells, m/V (for gains per mm of stroke).
    pub stroke_per_volt_m_per_v: f64,
    /// Inertia of the flap body alone (plate, clamp block, counterweight, AB's clamped half
    /// element) about B0, kg·m².
    pub flap_inertia_kg_m2: f64,
    /// The planar layout linearised (for posing displaced configurations).
    pub layout: super::layout::Layout,
    /// Offset e of the MFC layer from the passive layer, m.
    pub layer_offset_m: f64,
    /// The layers' Maxwell branches on each planar coordinate that has any: (coordinate,
    /// relaxed passive stiffness ½k_θ, relaxed traction stiffness k_l·e²), N·m/rad.
    pub branch_springs: Vec<(usize, f64, f64)>,
    /// The passive layer's branches (relative to its relaxed stiffness).
    pub passive_branches: Vec<MaxwellBranch>,
    /// The active layer's branches (relative to k_l).
    pub active_branches: Vec<MaxwellBranch>,
}

fn perp(v: DVec2) -> DVec2 {
    DVec2::new(-v.y, v.x)
}

/// Adds one rigid link's kinetic energy to `mass`: ½·m·|ċ|² + ½·I·ȧ², with ċ = Σ jc_j·q̇_j and
/// ȧ = Σ ja_j·q̇_j.
fn add_link(mass: &mut DMatrix<f64>, m: f64, inertia: f64, jc: &[(usize, DVec2)], ja: &[usize]) {
    for &(i, ci) in jc {
        for &(j, cj) in jc {
            mass[(i, j)] += m * ci.dot(cj);
        }
    }
    for &i in ja {
        for &j in ja {
            mass[(i, j)] += inertia;
        }
    }
}

impl LinearModel {
    /// Linearises the condensed mechanism of a validated preset about its static equilibrium
    /// with `held_voltage_v` on both MFCs.
    pub fn condensed(preset: &Preset, held_voltage_v: f64) -> Result<Self, SimError> {
        let equilibrium = statics::static_configuration(preset, held_voltage_v)?;
        let derived = Derived::new(preset);
        let layout = super::layout::Layout::new(preset);
        let statics = Statics::new(&layout, derived.layer_offset_m, held_voltage_v);
        let n = statics.n();
        let dim = 1 + 2 * n;
        let q0 = Statics::pack(&equilibrium);

        // Closure multiplier from the equilibrium: ∇U + Jᵀλ = 0 (least squares).
        let grad = statics.gradient(&q0);
        let (_, jac) = statics.closure(&q0);
        let jg = jac
            .iter()
            .zip(&grad)
            .fold(DVec2::ZERO, |acc, (j, g)| acc + *j * *g);
        let lambda = -statics::solve_closure_normal(&jac, jg)
            .ok_or_else(|| StaticsError::NoConvergence("closure Jacobian is singular".into()))?;

        // Stiffness: Hessian of the Lagrangian by central differences of its analytic gradient.
        let stiffness =
            DMatrix::from_row_slice(dim, dim, &statics.lagrangian_hessian(&q0, lambda, 1e-6));
        let largest = stiffness.amax().max(1e-300);
        let stiffness_asymmetry = (&stiffness - stiffness.transpose()).amax() / largest;
        let stiffness = 0.5 * (&stiffness + stiffness.transpose());

        let mass = mass_matrix(&statics, &equilibrium, dim);

        let e = derived.layer_offset_m;
        // Rayleigh's α·M: the mass-proportional forces on every link are α·M·q̇ exactly.
        let mut damping = derived.mass_damping_per_s * &mass;
        damping[(0, 0)] += preset.flap.bearing_damping_n_m_s_per_rad;
        let mut branch_springs = Vec::new();
        let mut input_stiffness = DVector::zeros(dim);
        let mut input_damping = DVector::zeros(dim);
        for (offset, chain) in [(1, &layout.frame_chain), (1 + n, &layout.flap_chain)] {
            for (j, el) in chain.elements.iter().enumerate() {
                damping[(offset + j, offset + j)] += el.condensed_damping_n_m_s_per_rad(e);
                let traction = el.traction_stiffness_n_per_m * e * e;
                let passive = 0.5 * el.torsion_stiffness_n_m_per_rad;
                let has_passive = !derived.passive_branches.is_empty();
                let has_active = el.active && !derived.active_branches.is_empty();
                if has_passive || has_active {
                    branch_springs.push((
                        offset + j,
                        if has_passive { passive } else { 0.0 },
                        if has_active { traction } else { 0.0 },
                    ));
                }
                let lever = chain.mfc_sense() * e * el.stroke_per_volt_m_per_v;
                input_stiffness[offset + j] = lever * el.traction_stiffness_n_per_m;
                input_damping[offset + j] = lever * el.traction_damping_n_s_per_m;
            }
        }

        let basis = null_space(&jac, dim);
        let bt = basis.transpose();
        let reduced_mass = &bt * &mass * &basis;
        let reduced_damping = &bt * &damping * &basis;
        let reduced_stiffness = &bt * &stiffness * &basis;
        let names = std::iter::once("flap".to_string())
            .chain(
                [&layout.frame_chain, &layout.flap_chain]
                    .iter()
                    .flat_map(|c| (1..=n).map(move |k| format!("{} e{k}", c.name))),
            )
            .collect();
        Ok(Self {
            held_voltage_v,
            equilibrium,
            coordinate_names: names,
            mass,
            damping,
            stiffness,
            stiffness_asymmetry,
            input_stiffness,
            input_damping,
            basis,
            reduced_mass,
            reduced_damping,
            reduced_stiffness,
            stroke_per_volt_m_per_v: derived
                .first_active()
                .map_or(0.0, |el| el.stroke_per_volt_m_per_v),
            flap_inertia_kg_m2: statics.flap_mass().inertia_about(DVec2::ZERO),
            layout: layout.clone(),
            layer_offset_m: derived.layer_offset_m,
            branch_springs,
            passive_branches: derived.passive_branches,
            active_branches: derived.active_branches,
        })
    }

    /// True when the layers have Maxwell branches: stiffness and damping depend on frequency.
    pub fn is_viscoelastic(&self) -> bool {
        !self.branch_springs.is_empty()
    }

    /// Damping and stiffness in the independent coordinates for motion at `omega` rad/s: the
    /// relaxed matrices plus each branch's storage (ΔK′) and loss (K″/ω) on its coordinate.
    /// Without branches, or at ω = 0, the relaxed (static) matrices.
    pub fn reduced_at(&self, omega: f64) -> (DMatrix<f64>, DMatrix<f64>) {
        if !self.is_viscoelastic() || omega <= 0.0 {
            return (self.reduced_damping.clone(), self.reduced_stiffness.clone());
        }
        let dim = self.mass.nrows();
        let mut damping = DMatrix::zeros(dim, dim);
        let mut stiffness = DMatrix::zeros(dim, dim);
        let rp = complex_modulus_ratio(&self.passive_branches, omega) - 1.0;
        let ra = complex_modulus_ratio(&self.active_branches, omega) - 1.0;
        for &(i, passive, traction) in &self.branch_springs {
            let extra = passive * rp + traction * ra;
            stiffness[(i, i)] = extra.re;
            damping[(i, i)] = extra.im / omega;
        }
        let bt = self.basis.transpose();
        (
            &self.reduced_damping + &bt * damping * &self.basis,
            &self.reduced_stiffness + &bt * stiffness * &self.basis,
        )
    }

    /// Number of independent coordinates (degrees of freedom).
    pub fn degrees_of_freedom(&self) -> usize {
        self.basis.ncols()
    }

    /// Voltage → flap angle as state space, °/V: x = (y, ẏ − M⁻¹·f_d·u) in the reduced
    /// coordinates y, so that the damping path's u̇ leaves no derivative of the input (the
    /// plant keeps the zero it puts in): ẋ = [[0, I], [−M⁻¹K, −M⁻¹C]]·x + [M⁻¹f_d;
    /// M⁻¹(f_k − C·M⁻¹f_d)]·u. The layers' Maxwell branches are left out (their relaxed
    /// springs stay): for elastic layers, the paper's, it equals [`LinearModel::frequency_response`].
    pub fn state_space_deg(&self) -> Option<crate::control::linear::StateSpace> {
        let m = self.degrees_of_freedom();
        let bt = self.basis.transpose();
        let fk = &bt * &self.input_stiffness;
        let fd = &bt * &self.input_damping;
        let inv = self.reduced_mass.clone().try_inverse()?;
        let mk = -(&inv * &self.reduced_stiffness);
        let mc = -(&inv * &self.reduced_damping);
        let b_top = &inv * &fd;
        let b_bottom = &inv * (&fk - &self.reduced_damping * &b_top);
        let mut a = DMatrix::zeros(2 * m, 2 * m);
        let mut b = nalgebra::DVector::zeros(2 * m);
        for i in 0..m {
            a[(i, m + i)] = 1.0;
            for j in 0..m {
                a[(m + i, j)] = mk[(i, j)];
                a[(m + i, m + j)] = mc[(i, j)];
            }
            b[i] = b_top[i];
            b[m + i] = b_bottom[i];
        }
        let mut c = nalgebra::DVector::zeros(2 * m);
        for k in 0..m {
            c[k] = self.basis[(0, k)].to_degrees();
        }
        Some(crate::control::linear::StateSpace { a, b, c, d: 0.0 })
    }

    /// Voltage → flap angle at `frequency_hz`, rad/V (complex: magnitude and phase); 0 Hz is
    /// the static tangent gain.
    pub fn frequency_response(&self, frequency_hz: f64) -> Option<Complex64> {
        let w = std::f64::consts::TAU * frequency_hz;
        let m = self.degrees_of_freedom();
        let bt = self.basis.transpose();
        let fk = &bt * &self.input_stiffness;
        let fd = &bt * &self.input_damping;
        let (damping, stiffness) = self.reduced_at(w);
        let a = DMatrix::from_fn(m, m, |i, j| {
            Complex64::new(
                stiffness[(i, j)] - w * w * self.reduced_mass[(i, j)],
                w * damping[(i, j)],
            )
        });
        // The exciter strains the MFC's branches as it does its relaxed spring.
        let through_spring = complex_modulus_ratio(&self.active_branches, w);
        let b = DVector::from_fn(m, |i, _| {
            fk[i] * through_spring + Complex64::new(0.0, w * fd[i])
        });
        let y = a.lu().solve(&b)?;
        Some(
            (0..m)
                .map(|k| Complex64::new(self.basis[(0, k)], 0.0) * y[k])
                .sum(),
        )
    }

    /// The equilibrium displaced by `delta` (planar coordinates, rad), moved back onto the
    /// pin-A closure by Gauss–Newton steps along the closure Jacobian (a linear mode shape only
    /// closes to first order; large display amplitudes would open a gap at A).
    pub fn displaced(&self, delta: &[f64]) -> Configuration {
        let statics = Statics::new(&self.layout, self.layer_offset_m, self.held_voltage_v);
        let mut q = Statics::pack(&self.equilibrium);
        for (qi, d) in q.iter_mut().zip(delta) {
            *qi += d;
        }
        for _ in 0..4 {
            let (gap, jac) = statics.closure(&q);
            if gap.length() < 1e-12 {
                break;
            }
            // Minimum-norm correction: Δq = −Jᵀ (J Jᵀ)⁻¹ gap.
            let Some(mu) = statics::solve_closure_normal(&jac, gap) else {
                break;
            };
            for (qi, j) in q.iter_mut().zip(&jac) {
                *qi -= j.dot(mu);
            }
        }
        statics.unpack(&q)
    }

    /// Static tangent gain dφ/dU at the operating point, rad/V.
    pub fn static_gain_rad_per_v(&self) -> f64 {
        self.frequency_response(0.0).map_or(0.0, |g| g.re)
    }
}

/// Mass matrix of the condensed model at configuration `c`: the flap body (with AB's clamped
/// half element) about B0 and every moving link of both chains (mass, centre and in-plane inertia
/// as in [`Chain::link_mass`]), from the Jacobians of their centres and angles.
fn mass_matrix(statics: &Statics, c: &Configuration, dim: usize) -> DMatrix<f64> {
    let layout = statics.layout();
    let n = statics.n();
    let mut mass = DMatrix::zeros(dim, dim);
    mass[(0, 0)] += statics.flap_mass().inertia_about(DVec2::ZERO);
    let chains: [(&Chain, &Vec<f64>, usize, Option<f64>); 2] = [
        (&layout.frame_chain, &c.frame_bends_rad, 1, None),
        (
            &layout.flap_chain,
            &c.flap_bends_rad,
            1 + n,
            Some(c.flap_angle_rad),
        ),
    ];
    for (chain, bends, offset, body_angle) in chains {
        let phi = body_angle.unwrap_or(0.0);
        let (links, _) = chain.pose(bends);
        let joints: Vec<DVec2> = links.iter().map(|(p, _)| rotate(*p, phi)).collect();
        for (k, (p, a)) in links.iter().enumerate() {
            let lm = chain.link_mass(k);
            let com = rotate(*p + rotate(lm.com_m, *a), phi);
            let mut jc: Vec<(usize, DVec2)> = (0..=k)
                .map(|j| (offset + j, perp(com - joints[j])))
                .collect();
            let mut ja: Vec<usize> = (0..=k).map(|j| offset + j).collect();
            if body_angle.is_some() {
                jc.push((0, perp(com)));
                ja.push(0);
            }
            add_link(&mut mass, lm.mass_kg, lm.inertia_kg_m2, &jc, &ja);
        }
    }
    mass
}

/// Orthonormal basis of the null space of the 2 × dim closure Jacobian (its rows given as the
/// per-coordinate columns `jac`).
fn null_space(jac: &[DVec2], dim: usize) -> DMatrix<f64> {
    let j = DMatrix::from_fn(2, dim, |r, c| if r == 0 { jac[c].x } else { jac[c].y });
    let jtj = j.transpose() * &j;
    let eig = SymmetricEigen::new(jtj);
    let largest = eig.eigenvalues.amax().max(1e-300);
    let mut order: Vec<usize> = (0..dim).collect();
    order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
    let keep: Vec<usize> = order
        .into_iter()
        .filter(|&i| eig.eigenvalues[i] < 1e-10 * largest)
        .collect();
    let mut basis = DMatrix::zeros(dim, keep.len());
    for (col, &i) in keep.iter().enumerate() {
        basis.set_column(col, &eig.eigenvectors.column(i));
    }
    basis
}
