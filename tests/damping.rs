//! Damping beyond the paper's viscous grade and viscoelastic layers (issue 41, the paper's
//! outlook), each checked against a closed form: the Prony formula for a single spring under
//! a steady sine and after a step; the damping ratio of the flap mode from simulated free
//! decays at three counterweights against Rayleigh's α/(2ω) + βω/2 and the loss factor's η/2
//! (each weighted by the layers' share of the mode's stiffness); Coulomb friction's linear
//! envelope of 4·T_f/k per cycle.

use acmlab::analysis::identify_free_decay;
use acmlab::model::damping::{complex_modulus_ratio, constant_loss_series};
use acmlab::model::{DampingModel, MaxwellBranch, Preset, Waveform};
use acmlab::sim::damping::SpringMemory;
use acmlab::sim::linearize::LinearModel;
use acmlab::sim::{ModalAnalysis, SimOptions, Simulation};
use nalgebra::{DMatrix, DVector};
use std::f64::consts::TAU;

fn three_terms() -> Vec<MaxwellBranch> {
    MaxwellBranch::series(&[0.3, 0.2, 0.1], &[0.005, 0.05, 0.5])
}

/// In-phase and quadrature parts of `y` against sin(ωt) over whole periods: y ≈ a·sin + b·cos.
fn fourier(t: &[f64], y: &[f64], omega: f64) -> (f64, f64) {
    let (mut a, mut b) = (0.0, 0.0);
    for (&ti, &yi) in t.iter().zip(y) {
        a += yi * (omega * ti).sin();
        b += yi * (omega * ti).cos();
    }
    let n = t.len() as f64;
    (2.0 * a / n, 2.0 * b / n)
}

#[test]
fn a_viscoelastic_spring_under_a_steady_sine_has_the_prony_storage_and_loss() {
    let branches = three_terms();
    let stiffness = 2.0;
    for f in [0.5, 5.0, 50.0] {
        let omega = TAU * f;
        let per_period = 2000;
        let dt = 1.0 / (f * per_period as f64);
        // Long enough for the slowest branch to forget the start, then four periods measured.
        let settle = ((10.0 * 0.5 * f).ceil() as usize).max(4);
        let total = (settle + 4) * per_period;
        let t: Vec<f64> = (0..=total).map(|k| k as f64 * dt).collect();
        let strain: Vec<f64> = t.iter().map(|&ti| 1e-3 * (omega * ti).sin()).collect();
        let force = SpringMemory::force_history(&branches, stiffness, &strain, dt);
        let from = settle * per_period + 1;
        // The rig's forces are at the middle of each sample interval.
        let middle: Vec<f64> = t.iter().map(|&ti| ti - 0.5 * dt).collect();
        let (a, b) = fourier(&middle[from..], &force[from..], omega);
        let expected = stiffness * complex_modulus_ratio(&branches, omega);
        let (storage, loss) = (a / 1e-3, b / 1e-3);
        eprintln!(
            "{f} Hz: storage {storage:.5} (Prony {:.5}), loss {loss:.5} (Prony {:.5})",
            expected.re, expected.im
        );
        assert!((storage / expected.re - 1.0).abs() < 0.01, "{f} Hz storage");
        assert!((loss / expected.im - 1.0).abs() < 0.01, "{f} Hz loss");
    }
}

#[test]
fn after_a_strain_step_the_force_relaxes_with_the_series_own_times() {
    let branches = three_terms();
    let dt = 1e-6;
    // A step over one sample, then held for 1.5 s.
    let samples = (1.5 / dt) as usize;
    let strain: Vec<f64> = (0..samples)
        .map(|k| if k == 0 { 0.0 } else { 1.0 })
        .collect();
    let force = SpringMemory::force_history(&branches, 1.0, &strain, dt);
    for t in [0.001, 0.005, 0.02, 0.05, 0.2, 0.5, 1.0] {
        let k = (t / dt).round() as usize;
        // Sample k's force is at (k − ½)·dt; the step ended at dt.
        let time = (k as f64 - 1.5) * dt;
        let relaxation: f64 = 1.0
            + branches
                .iter()
                .map(|b| b.relative_modulus * (-time / b.time_s).exp())
                .sum::<f64>();
        assert!(
            (force[k] / relaxation - 1.0).abs() < 1e-3,
            "t {t} s: force {} vs E(t) {relaxation}",
            force[k]
        );
    }
}

/// The planar diagonal of the layers' relaxed condensed springs (½k_θ + k_l·e² per element).
fn layer_stiffness(linear: &LinearModel) -> DMatrix<f64> {
    let dim = linear.mass.nrows();
    let mut k = DMatrix::zeros(dim, dim);
    let mut i = 1;
    for chain in [&linear.layout.frame_chain, &linear.layout.flap_chain] {
        for el in &chain.elements {
            k[(i, i)] = el.condensed_stiffness_n_m_per_rad(linear.layer_offset_m);
            i += 1;
        }
    }
    k
}

/// The flap mode's planar shape, natural ω (rad/s), modal mass per flap angle² and the layers'
/// share of its stiffness at frequency ω (storage of the branches included).
struct FlapMode {
    omega: f64,
    modal_mass: f64,
    layer_share: f64,
}

fn flap_mode(preset: &Preset) -> FlapMode {
    flap_mode_at(preset, 0.0)
}

fn flap_mode_at(preset: &Preset, held_v: f64) -> FlapMode {
    let modal = ModalAnalysis::at_voltage(preset, held_v).expect("modes");
    let mode = modal.flap_mode();
    let linear = &modal.linear;
    let shape = DVector::from_vec(mode.shape.clone());
    let shape = &shape / shape[0];
    let omega = TAU * mode.undamped_frequency_hz.max(mode.natural_frequency_hz);
    let kl = layer_stiffness(linear);
    let layers = shape.dot(&(&kl * &shape));
    let (_, reduced) = linear.reduced_at(omega);
    // Total storage stiffness of the shape: relaxed Hessian plus the branches' storage.
    let y = linear.basis.transpose() * &shape;
    let total = y.dot(&(&reduced * &y));
    let storage = {
        let rp = complex_modulus_ratio(&linear.passive_branches, omega).re;
        let ra = complex_modulus_ratio(&linear.active_branches, omega).re;
        linear
            .branch_springs
            .iter()
            .map(|&(i, p, a)| (p * rp + a * ra) * shape[i] * shape[i])
            .sum::<f64>()
    };
    let layer_storage = if linear.branch_springs.is_empty() {
        layers
    } else {
        storage
    };
    FlapMode {
        omega,
        modal_mass: shape.dot(&(&linear.mass * &shape)),
        layer_share: layer_storage / total,
    }
}

/// ζ and f_n identified from the free decay after a small voltage step at `dt`.
fn free_decay(preset: &Preset, dt: f64, step_v: f64) -> (f64, f64) {
    let mut p = preset.clone();
    p.excitation.waveform = Waveform::Step;
    p.excitation.voltage_amplitude_v = step_v;
    p.simulation.output_interval_s = 2e-3;
    let options = SimOptions {
        time_step_s: dt,
        ..SimOptions::from_preset(&p)
    };
    let mut sim = Simulation::with_options(&p, options).expect("builds");
    sim.run_until(5.0).expect("runs");
    let r = sim.recorder();
    let (t, y) = (
        r.series("t_s").expect("t"),
        r.series("flap_deg").expect("flap"),
    );
    let fit = identify_free_decay(&t, &y).expect("a free decay");
    (fit.damping_ratio, fit.natural_frequency_hz())
}

fn with_counterweight(mut p: Preset, kg: f64) -> Preset {
    p.flap.counterweight_mass_kg = kg;
    p
}

const COUNTERWEIGHTS_KG: [f64; 3] = [0.040, 0.04831662, 0.056];

#[test]
fn rayleigh_damping_of_the_flap_mode_is_alpha_over_two_omega_plus_beta_omega_over_two() {
    let (alpha, beta) = (0.6, 0.02);
    let mut frequencies = Vec::new();
    for kg in COUNTERWEIGHTS_KG {
        let mut p = with_counterweight(Preset::demonstrator(), kg);
        p.damping.model = DampingModel::Rayleigh;
        p.damping.rayleigh_mass_per_s = alpha;
        p.damping.rayleigh_stiffness_s = beta;
        let mode = flap_mode(&p);
        let theory = alpha / (2.0 * mode.omega) + beta * mode.omega / 2.0 * mode.layer_share;
        let (zeta, f) = free_decay(&p, 1e-3, 20.0);
        eprintln!(
            "counterweight {kg} kg: f_n {f:.4} Hz (mode {:.4}), ζ {zeta:.5}, theory {theory:.5} (layers' share {:.3})",
            mode.omega / TAU,
            mode.layer_share
        );
        assert!(
            (zeta / theory - 1.0).abs() < 0.03,
            "{kg} kg: ζ {zeta} vs {theory}"
        );
        frequencies.push(f);
    }
    assert!(
        frequencies[0] / frequencies[2] - 1.0 > 0.05,
        "the counterweights move the mode: {frequencies:?}"
    );
}

#[test]
fn a_constant_loss_factor_damps_the_flap_mode_by_half_of_it_within_the_band_error() {
    let eta = 0.06;
    for kg in COUNTERWEIGHTS_KG {
        let mut p = with_counterweight(Preset::demonstrator(), kg);
        p.damping.model = DampingModel::LossFactor;
        p.damping.loss_factor = eta;
        let band_error = constant_loss_series(&p.damping).loss_error;
        let mode = flap_mode(&p);
        let theory = eta / 2.0 * mode.layer_share;
        let (zeta, f) = free_decay(&p, 2.5e-4, 20.0);
        eprintln!(
            "counterweight {kg} kg: f_n {f:.4} Hz (mode {:.4}), ζ {zeta:.5}, η/2 × share {theory:.5} (share {:.3}, band error {:.3})",
            mode.omega / TAU,
            mode.layer_share,
            band_error
        );
        // The band error, the scheme's implicit springs (ζ_num ≈ ω·dt/2 ≈ 6e-4) and the
        // identification.
        assert!(
            (zeta / theory - 1.0).abs() < band_error + 0.03,
            "{kg} kg: ζ {zeta} vs {theory}"
        );
    }
}

#[test]
fn the_viscoelastic_flap_mode_vibrates_at_the_frequency_of_its_modal_fixed_point() {
    let mut p = Preset::demonstrator();
    // Relaxation times well below the period or far above the 5-s window (the step strains every branch, and a slow one creeps): a branch relaxing
    // within it (τ ≈ 1 s) adds a creep that a damped sine with a constant centre cannot fit.
    p.viscoelastic.passive_moduli = vec![0.3, 0.2, 0.1];
    p.viscoelastic.passive_times_s = vec![0.01, 0.1, 1000.0];
    p.viscoelastic.active_moduli = vec![0.3, 0.2, 0.1];
    p.viscoelastic.active_times_s = vec![0.01, 0.1, 1000.0];
    let plain = Preset::demonstrator();
    let elastic = ModalAnalysis::at_voltage(&plain, 0.0).expect("modes");
    let modal = ModalAnalysis::at_voltage(&p, 0.0).expect("modes");
    let (e, v) = (elastic.flap_mode(), modal.flap_mode());
    let (zeta_e, f_e) = free_decay(&plain, 1e-3, 20.0);
    let (zeta, f) = free_decay(&p, 1e-3, 20.0);
    eprintln!(
        "elastic mode {:.4} Hz ζ {:.4}, decay {f_e:.4} Hz ζ {zeta_e:.4}; viscoelastic mode {:.4} Hz ζ {:.4}, decay {f:.4} Hz ζ {zeta:.4}",
        e.natural_frequency_hz, e.damping_ratio, v.natural_frequency_hz, v.damping_ratio
    );
    assert!(
        v.natural_frequency_hz > 1.05 * e.natural_frequency_hz,
        "it stiffens"
    );
    // Against the elastic model's own decay: the identification's common bias (the 20-V
    // step's amplitude, −1.7 % on the elastic model) drops out.
    let stiffening = (f / f_e) / (v.natural_frequency_hz / e.natural_frequency_hz);
    assert!(
        (stiffening - 1.0).abs() < 0.01,
        "frequency ratio off by {stiffening}"
    );
    // ζ to 6 %: the modes take the branches at the real frequency ω_n, not at the complex pole
    // (off by about ζ·ω·(dK/dω)/K), and the step also excites the branches' own relaxation
    // poles, which a damped sine does not model (measured +5.2 %; 2.6 % while the step did not
    // strain the MFC's branches at t = 0, a bug).
    let damping = (zeta / zeta_e) / (v.damping_ratio / e.damping_ratio);
    assert!(
        (damping - 1.0).abs() < 0.06,
        "damping ratio off by {damping}"
    );
    // The frequency response sees the stiffening: the static gain is the relaxed one, and at
    // a small voltage (linear) the rapier model's forced amplitude and lag follow it below, at
    // and above the flap mode (measured: 0.3 % and 1°), the exciter straining the MFC's
    // branches as it does its spring.
    let (se, sv) = (
        elastic.linear.static_gain_rad_per_v(),
        modal.linear.static_gain_rad_per_v(),
    );
    assert!((sv / se - 1.0).abs() < 1e-9);
    let mut small = p.clone();
    small.excitation.voltage_amplitude_v = 20.0;
    let points =
        acmlab::sweep::sweep(&small, &[0.3, 0.766, 1.957, 5.0], 4.0, 2, &|_| {}).expect("sweeps");
    for pt in &points {
        eprintln!(
            "{:.3} Hz: amplitude {:.5}° (linear {:.5}°), lag {:.1}° (linear {:.1}°)",
            pt.frequency_hz,
            pt.amplitude_deg,
            pt.linear_amplitude_deg,
            pt.phase_lag_deg,
            pt.linear_phase_lag_deg
        );
        assert!(
            (pt.amplitude_deg / pt.linear_amplitude_deg - 1.0).abs() < 0.01,
            "{} Hz amplitude",
            pt.frequency_hz
        );
        assert!(
            (pt.phase_lag_deg - pt.linear_phase_lag_deg).abs() < 2.0,
            "{} Hz lag",
            pt.frequency_hz
        );
    }
}

#[test]
fn coulomb_friction_alone_loses_four_friction_torques_over_k_per_cycle() {
    let mut p = Preset::demonstrator();
    p.actuator.passive_damping_grade = 0.0;
    p.actuator.active_damping_grade = 0.0;
    p.flap.bearing_damping_n_m_s_per_rad = 0.0;
    // A small swing (a 20-V step: 0…0.95°) about the operating point the 1-DOF analogue is
    // taken at: the flap mode softens as it opens (k is 16 % lower at 2.4° than at 0°), which
    // a large swing would average in. The friction's width w is well below the swing's peak
    // rate (≈ 0.04 rad/s), so that it acts as Coulomb's, not as a damper.
    let step_v = 20.0;
    let mode = flap_mode_at(&p, 0.5 * step_v);
    let k = mode.omega * mode.omega * mode.modal_mass;
    let loss = 0.05f64.to_radians();
    p.damping.bearing_friction_n_m = loss * k / 4.0;
    p.damping.friction_width_rad_s = 1e-4;
    p.excitation.waveform = Waveform::Step;
    p.excitation.voltage_amplitude_v = step_v;
    p.simulation.output_interval_s = 1e-3;
    let options = SimOptions {
        time_step_s: 1e-4,
        ..SimOptions::from_preset(&p)
    };
    let maxima = |p: &Preset| {
        let mut sim = Simulation::with_options(p, options).expect("builds");
        sim.run_until(6.0 * TAU / mode.omega).expect("runs");
        let y = sim.recorder().series("flap_deg").expect("flap");
        // The swing's maxima (not the ripples of the step's first milliseconds).
        (1..y.len() - 1)
            .filter(|&i| y[i] > 0.5 && y[i] > y[i - 1] && y[i] >= y[i + 1])
            .map(|i| y[i])
            .collect::<Vec<f64>>()
    };
    let drops = |m: &[f64]| m.windows(2).map(|w| w[0] - w[1]).collect::<Vec<f64>>();
    let with = drops(&maxima(&p));
    // The scheme's own loss per cycle (implicit springs with every damper at zero), measured
    // without the friction and taken off.
    let mut frictionless = p.clone();
    frictionless.damping.bearing_friction_n_m = 0.0;
    let scheme = drops(&maxima(&frictionless));
    eprintln!(
        "k {k:.4e} N·m/rad, T_f {:.3e} N·m: drops per cycle {with:?}, without friction {scheme:?} (4T_f/k = {:.4}°)",
        p.damping.bearing_friction_n_m,
        loss.to_degrees()
    );
    assert!(with.len() >= 4 && scheme.len() >= 4, "{with:?} {scheme:?}");
    for (d, s) in with.iter().zip(&scheme).take(4) {
        let friction = d - s;
        assert!(
            (friction / loss.to_degrees() - 1.0).abs() < 0.05,
            "friction's drop {friction}° vs 4T_f/k = {}°",
            loss.to_degrees()
        );
    }
    // Linear, not exponential: the drops stay within 3 % of each other.
    let (first, last) = (with[0], with[with.len() - 1]);
    assert!((first / last - 1.0).abs() < 0.03, "{with:?}");
}

#[test]
fn each_damping_model_books_its_dissipation_and_absent_tables_change_nothing() {
    let run = |p: &Preset| {
        let mut sim = Simulation::new(p).expect("builds");
        sim.run_until(3.0).expect("runs");
        let residual = sim.energies().residual_j(sim.initial_mechanical_energy_j());
        (sim.recorder().table().clone(), sim.energies(), residual)
    };
    let plain = Preset::demonstrator();
    let mut written = plain.clone();
    written.damping.rayleigh_mass_per_s = 3.0; // ignored under the viscous model
    written.damping.loss_factor = 0.1;
    assert_eq!(run(&plain).0, run(&written).0);

    let mut rayleigh = plain.clone();
    rayleigh.damping.model = DampingModel::Rayleigh;
    rayleigh.damping.rayleigh_mass_per_s = 1.0;
    rayleigh.damping.rayleigh_stiffness_s = 0.1;
    let mut prony = plain.clone();
    prony.viscoelastic.passive_moduli = vec![0.2, 0.1];
    prony.viscoelastic.passive_times_s = vec![0.02, 0.5];
    prony.viscoelastic.active_moduli = vec![0.2];
    prony.viscoelastic.active_times_s = vec![0.05];
    let mut friction = plain.clone();
    friction.damping.bearing_friction_n_m = 0.002;
    for (name, p) in [
        ("rayleigh", rayleigh),
        ("prony", prony),
        ("friction", friction),
    ] {
        let (_, e, residual) = run(&p);
        eprintln!("{name}: {e:?}, residual {residual:e} J");
        assert!(
            residual.abs() < 2e-3 * e.exciter_work_j.abs(),
            "{name}: residual {residual:e} J of {e:?}"
        );
    }
}

#[test]
fn bad_damping_input_is_one_line_naming_the_key_exit_2_and_nothing_written() {
    let dir = std::env::temp_dir().join(format!("acmlab-damping-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let csv = dir.join("out.csv");
    for (sets, key) in [
        (
            vec!["damping.model=loss-factor", "damping.loss_factor=1"],
            "damping.loss_factor",
        ),
        (vec!["damping.loss_factor=-0.1"], "damping.loss_factor"),
        (
            vec!["damping.model=rayleigh", "damping.rayleigh_mass_per_s=80"],
            "damping.rayleigh_mass_per_s",
        ),
        (
            vec!["damping.rayleigh_stiffness_s=nan"],
            "damping.rayleigh_stiffness_s",
        ),
        (
            vec![
                "damping.loss_band_low_hz=10",
                "damping.loss_band_high_hz=12",
            ],
            "damping.loss_band_high_hz",
        ),
        (vec!["damping.model=coulomb"], "damping.model"),
        (vec!["damping.model=loss-factor"], "damping.loss_factor"),
        (
            vec!["damping.model=rayleigh"],
            "damping.rayleigh_stiffness_s",
        ),
        (
            vec!["damping.bearing_friction_n_m=-1"],
            "damping.bearing_friction_n_m",
        ),
        (
            vec![
                "viscoelastic.passive_moduli=[0.2]",
                "viscoelastic.passive_times_s=[0]",
            ],
            "viscoelastic.passive_times_s[0]",
        ),
        (
            vec![
                "viscoelastic.active_moduli=[0.2,0.1]",
                "viscoelastic.active_times_s=[0.1]",
            ],
            "viscoelastic.active_times_s",
        ),
    ] {
        let mut cmd = std::process::Command::new(env!("CARGO_BIN_EXE_acmlab"));
        cmd.arg("simulate").arg("--csv").arg(&csv);
        for s in &sets {
            cmd.arg("--set").arg(s);
        }
        let out = cmd.output().expect("runs");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{sets:?}: {stderr}");
        let lines: Vec<&str> = stderr.lines().filter(|l| !l.trim().is_empty()).collect();
        assert_eq!(lines.len(), 1, "{sets:?}: {stderr}");
        assert!(lines[0].contains(key), "{sets:?}: {stderr}");
        assert!(!csv.exists(), "{sets:?}: a file was written");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
