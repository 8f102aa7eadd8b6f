//! One condensed active element — the joint the mechanism is made of, set and driven by the
//! same integrator with the same centring limit — carrying a rotor tuned to the flap mode
//! (0.75 Hz), against the exact 1-DOF solution (Eq. 13 with the element's K, C, k_l, d_l).
//! The book (book/src/model.md) states the error at the shipped time step and second-order convergence.

use acmlab::excitation::Excitation;
use acmlab::model::{Derived, Preset};
use acmlab::sim::cell_rig::CellRig;
use acmlab::sim::integrator::Integrator;
use acmlab::sim::options::{
    DEFAULT_DAMPING_CENTERING, DEFAULT_DAMPING_COMPENSATION, DEFAULT_DT_CONDENSED_S,
};

/// Largest |θ − exact| over a 5-cycle 750 V burst at 2 Hz and 3 s of decay, as a share of the
/// static angle of the full stroke.
fn max_error(dt: f64, beta: f64, gamma: f64) -> f64 {
    let p = Preset::demonstrator();
    let d = Derived::new(&p);
    let el = d.first_active().expect("an active cell").clone();
    let k = el.condensed_stiffness_n_m_per_rad(d.layer_offset_m);
    let inertia = k / (std::f64::consts::TAU * 0.75).powi(2);
    let integrator = Integrator {
        dt_s: dt,
        beta,
        gamma,
    };
    let mut rig = CellRig::new(&el, d.layer_offset_m, inertia, integrator).expect("rig builds");
    let osc = rig.exact_oscillator();
    let scale = rig.angle_per_stroke_rad_per_m();
    let g = el.stroke_per_volt_m_per_v;
    let input = Excitation::pulsating(750.0, 2.0, 5);
    let mut worst: f64 = 0.0;
    while rig.time_s() < 5.5 {
        rig.step(&input).expect("steps");
        let exact = scale
            * osc
                .response(&input, g, rig.time_s())
                .expect("closed form")
                .x;
        worst = worst.max((rig.angle_rad() - exact).abs());
    }
    worst / (scale * g * 750.0)
}

#[test]
fn the_rig_is_the_mechanisms_joint() {
    let p = Preset::demonstrator();
    let d = Derived::new(&p);
    let el = d.first_active().expect("active").clone();
    let k = el.condensed_stiffness_n_m_per_rad(d.layer_offset_m);
    let inertia = k / (std::f64::consts::TAU * 0.75).powi(2);
    let rig = CellRig::new(
        &el,
        d.layer_offset_m,
        inertia,
        Integrator {
            dt_s: DEFAULT_DT_CONDENSED_S,
            beta: 1.0,
            gamma: 1.0,
        },
    )
    .expect("rig");
    let osc = rig.exact_oscillator();
    assert!((osc.natural_frequency_hz() - 0.75).abs() < 1e-12);
    assert!(
        (0.0..=1.0).contains(&osc.forcing_damping_share),
        "σ = {}",
        osc.forcing_damping_share
    );
    // The shipped dt limits the centring below 1 (explicit stiffness must stay stable).
    let gamma = rig.effective_centering();
    assert!(gamma > 0.5 && gamma < 1.0, "γ_eff = {gamma}");
}

#[test]
fn at_the_shipped_time_step_the_joint_matches_the_exact_solution() {
    let err = max_error(
        DEFAULT_DT_CONDENSED_S,
        DEFAULT_DAMPING_COMPENSATION,
        DEFAULT_DAMPING_CENTERING,
    );
    eprintln!(
        "max error at the shipped dt: {:.4} % of the stroke's angle",
        100.0 * err
    );
    // The book (book/src/model.md): 0.015 % at 2 ms (the shipped step until issue 19), 0.061 % at the shipped 4 ms:
    // the 2 ms bound, scaled as the second-order scheme's error (dt²) to the shipped step.
    let scale = (DEFAULT_DT_CONDENSED_S / 2e-3).powi(2).max(1.0);
    assert!(
        err <= 2e-4 * scale,
        "error {:.4} % of the stroke's angle at {DEFAULT_DT_CONDENSED_S} s",
        100.0 * err
    );
    let at_2ms = max_error(
        2e-3,
        DEFAULT_DAMPING_COMPENSATION,
        DEFAULT_DAMPING_CENTERING,
    );
    assert!(
        at_2ms <= 2e-4,
        "error {:.4} % of the stroke's angle at 2 ms",
        100.0 * at_2ms
    );
}

#[test]
fn the_shipped_scheme_converges_at_second_order() {
    let errors: Vec<f64> = [4e-3, 2e-3, 1e-3, 5e-4]
        .iter()
        .map(|&dt| max_error(dt, DEFAULT_DAMPING_COMPENSATION, DEFAULT_DAMPING_CENTERING))
        .collect();
    eprintln!("errors at dt = 4, 2, 1, 0.5 ms: {errors:?}");
    for w in errors.windows(2) {
        assert!(
            w[0] / w[1] >= 3.4,
            "halving dt must quarter the error: {errors:?}"
        );
    }
}

#[test]
fn rapiers_backward_euler_springs_are_only_first_order() {
    let errors: Vec<f64> = [2e-3, 1e-3, 5e-4]
        .iter()
        .map(|&dt| max_error(dt, 0.0, 0.0))
        .collect();
    eprintln!("β = γ = 0 errors: {errors:?}");
    for w in errors.windows(2) {
        let ratio = w[0] / w[1];
        assert!(
            (1.6..=2.5).contains(&ratio),
            "first order expected: {errors:?}"
        );
    }
    let shipped = max_error(
        2e-3,
        DEFAULT_DAMPING_COMPENSATION,
        DEFAULT_DAMPING_CENTERING,
    );
    assert!(
        shipped < 0.2 * errors[0],
        "the shipped scheme must beat backward Euler: {shipped} vs {}",
        errors[0]
    );
}
