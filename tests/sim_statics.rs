//! Geometry and statics of the multibody model against MODEL.md §3.

use acmlab::model::{CellFidelity, Preset};
use acmlab::sim::{SimOptions, Simulation};
use glam::DVec2;

fn condensed() -> Simulation {
    Simulation::new(&Preset::demonstrator()).expect("builds")
}

#[test]
fn prbm_joints_at_zero_volts_match_model_md_within_0_2_mm() {
    // MODEL.md §3: the element joints at the 0-V equilibrium, mm.
    let expected = [
        [
            (94.13, -98.67),
            (75.92, -87.72),
            (51.99, -71.34),
            (29.06, -53.58),
            (13.05, -39.61),
        ],
        [
            (110.99, -5.63),
            (91.21, -13.38),
            (63.63, -22.36),
            (35.58, -29.71),
            (14.75, -33.88),
        ],
    ];
    let joints = condensed().joint_positions();
    assert_eq!(joints.len(), 2);
    for (chain, want) in joints.iter().zip(expected) {
        assert_eq!(chain.len(), 5);
        for (got, (x, y)) in chain.iter().zip(want) {
            let d = got.distance(DVec2::new(x, y) * 1e-3);
            assert!(
                d <= 0.2e-3,
                "joint at ({x}, {y}) mm is {:.3} mm off: {got:?}",
                d * 1e3
            );
        }
    }
}

#[test]
fn pin_a_closes_at_the_model_md_position() {
    let sim = condensed();
    assert!(
        sim.max_closure_error_m() < 1e-9,
        "{}",
        sim.max_closure_error_m()
    );
    let statics =
        acmlab::sim::statics::static_configuration(&Preset::demonstrator(), 0.0).expect("statics");
    let (_, tip) = sim.layout().frame_chain.pose(&statics.frame_bends_rad);
    assert!(
        tip.distance(DVec2::new(8.09e-3, -35.03e-3)) < 0.2e-3,
        "{tip:?}"
    );
}

#[test]
fn zero_volt_equilibrium_is_horizontal_and_stays_there() {
    let mut sim = condensed();
    assert!(sim.equilibrium_flap_angle_rad().to_degrees().abs() <= 0.05);
    let mut quiet = Preset::demonstrator();
    quiet.excitation.voltage_amplitude_v = 0.0;
    let mut idle = Simulation::new(&quiet).expect("builds");
    idle.run_until(1.0).expect("runs");
    assert!(
        idle.flap_angle_rad().to_degrees().abs() <= 0.05,
        "drifted to {}°",
        idle.flap_angle_rad().to_degrees()
    );
    // The pulsating input starts at 0 V with zero rate: the first 10 ms barely move the flap.
    sim.run_until(0.01).expect("runs");
    let moved = (sim.flap_angle_rad() - sim.equilibrium_flap_angle_rad())
        .to_degrees()
        .abs();
    assert!(moved < 1e-3, "moved {moved}° in the first 10 ms");
    assert!(
        idle.energies().kinetic_j < 1e-12,
        "the idle mechanism moves"
    );
}

#[test]
fn static_angle_is_10_degrees_at_half_and_20_at_full_stroke() {
    let p = Preset::demonstrator();
    for (voltage, expected) in [(375.0, 10.0), (750.0, 20.0)] {
        let phi = acmlab::sim::statics::static_flap_angle_rad(&p, voltage)
            .expect("statics")
            .to_degrees();
        // MODEL.md: 10.0° and 20.0° (this model: 10.000°, 20.012°).
        assert!((phi / expected - 1.0).abs() <= 0.002, "{voltage} V: {phi}°");
    }
}

#[test]
fn static_curve_has_the_nonlinearity_of_model_md() {
    let p = Preset::demonstrator();
    for (share, ratio) in [
        (0.05, 0.905),
        (0.25, 0.954),
        (0.5, 1.0),
        (0.75, 1.017),
        (1.0, 1.001),
    ] {
        let phi = acmlab::sim::statics::static_flap_angle_rad(&p, 750.0 * share)
            .expect("statics")
            .to_degrees();
        let got = phi / (20.0 * share);
        // MODEL.md gives three digits: within 0.3 % (a straight line would miss 0.905 by 10 %).
        assert!(
            (got / ratio - 1.0).abs() <= 0.003,
            "x3/A = {share}: {got} × the straight line, expected {ratio}"
        );
    }
}

#[test]
fn rapier_model_settles_where_the_statics_solver_says() {
    let p = Preset::demonstrator();
    let mut sim = condensed();
    let settled = sim.settle_at(375.0).expect("settles").to_degrees();
    let statics = acmlab::sim::statics::static_flap_angle_rad(&p, 375.0)
        .expect("statics")
        .to_degrees();
    assert!(
        (settled - statics).abs() <= 0.02 * statics,
        "rapier {settled}° vs statics {statics}°"
    );
    assert!((settled / 10.0 - 1.0).abs() <= 0.02, "{settled}°");
}

#[test]
fn full_cell_model_starts_horizontal_within_half_a_degree() {
    let mut p = Preset::demonstrator();
    p.simulation.cells = CellFidelity::Full;
    let sim = Simulation::with_options(&p, SimOptions::from_preset(&p)).expect("builds");
    let phi = sim.equilibrium_flap_angle_rad().to_degrees();
    assert!(phi.abs() <= 0.5, "{phi}°");
    assert!(
        sim.max_closure_error_m() < 1e-7,
        "loops open by {} m",
        sim.max_closure_error_m()
    );
}

#[test]
fn a_heavier_counterweight_lifts_the_flap_at_the_start() {
    let mut p = Preset::demonstrator();
    p.flap.counterweight_mass_kg = 0.07;
    let sim = Simulation::new(&p).expect("builds");
    // More mass behind the bearing turns the flap up (counter-clockwise).
    assert!(
        sim.equilibrium_flap_angle_rad().to_degrees() > 0.5,
        "{}",
        sim.equilibrium_flap_angle_rad().to_degrees()
    );
}
