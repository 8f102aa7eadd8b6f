//! One active cell with a known tip mass in rapier against the exact 1-DOF solution (Eq. 13).

use acmlab::analytic::Oscillator;
use acmlab::excitation::Excitation;
use acmlab::model::{Derived, Preset};
use acmlab::sim::cell_rig::CellRig;
use acmlab::sim::simulation::{
    DEFAULT_DAMPING_CENTERING, DEFAULT_DAMPING_COMPENSATION, DEFAULT_DT_CONDENSED_S, Integrator,
};

/// Tip mass giving the cell a 6.5 Hz mode (ζ ≈ 0.12 with the paper's d_l).
const TIP_MASS_KG: f64 = 1.0e4;

/// Largest |x4 − exact| over a 5-cycle 750 V burst at 5 Hz and 1 s of decay, as a share of the stroke.
fn max_error_over_stroke(dt: f64, beta: f64, gamma: f64) -> f64 {
    let p = Preset::demonstrator();
    let cell = Derived::new(&p)
        .first_active()
        .expect("an active cell")
        .clone();
    let (k, d, g) = (
        cell.traction_stiffness_n_per_m,
        cell.traction_damping_n_s_per_m,
        cell.stroke_per_volt_m_per_v,
    );
    let osc = Oscillator {
        omega0_rad_s: (k / TIP_MASS_KG).sqrt(),
        damping_ratio: d / (2.0 * (k * TIP_MASS_KG).sqrt()),
        forcing_damping_share: 1.0,
    };
    let input = Excitation::pulsating(750.0, 5.0, 5);
    let mut rig = CellRig::new(
        k,
        d,
        g,
        TIP_MASS_KG,
        Integrator {
            dt_s: dt,
            beta,
            gamma,
        },
    )
    .expect("rig builds");
    let mut worst: f64 = 0.0;
    while rig.time_s() < 2.0 {
        rig.step(&input).expect("steps");
        let exact = osc
            .response(&input, g, rig.time_s())
            .expect("closed form")
            .x;
        worst = worst.max((rig.extension_m() - exact).abs());
    }
    worst / (g * 750.0)
}

#[test]
fn single_active_cell_matches_the_exact_solution_within_half_a_percent_of_the_stroke() {
    let err = max_error_over_stroke(
        DEFAULT_DT_CONDENSED_S,
        DEFAULT_DAMPING_COMPENSATION,
        DEFAULT_DAMPING_CENTERING,
    );
    eprintln!(
        "max error at the shipped dt: {:.4} % of the stroke",
        100.0 * err
    );
    assert!(err <= 0.005, "error {:.3} % of the stroke", 100.0 * err);
}

#[test]
fn single_cell_error_decays_at_least_first_order_with_the_time_step() {
    let errors: Vec<f64> = [2e-3, 1e-3, 5e-4]
        .iter()
        .map(|&dt| {
            max_error_over_stroke(dt, DEFAULT_DAMPING_COMPENSATION, DEFAULT_DAMPING_CENTERING)
        })
        .collect();
    eprintln!("errors at dt = 2, 1, 0.5 ms: {errors:?}");
    for w in errors.windows(2) {
        assert!(
            w[0] / w[1] >= 1.8,
            "halving dt must at least about halve the error: {errors:?}"
        );
    }
}

#[test]
fn backward_euler_springs_also_converge() {
    let errors: Vec<f64> = [1e-3, 5e-4, 2.5e-4]
        .iter()
        .map(|&dt| max_error_over_stroke(dt, 0.0, 0.0))
        .collect();
    eprintln!("β = 0 errors: {errors:?}");
    assert!(errors[2] < errors[0] / 3.0, "{errors:?}");
}
