//! The accuracy benchmark's family (`acmlab bench --accuracy`): the mechanisms and inputs a
//! designer would try next to the default demonstrator — seeded random members across CFC
//! modulus 50–150 GPa, passive damping grade 10000–40000, counterweight 40–56 g, 200–1000 V,
//! 0.2–10 Hz, 1–10 cycles, pulsating, sine and step, condensed and full cells, with and without
//! the hysteresis preset — plus the paper's five cases, and after them the outlook's members
//! (the physics beyond the paper: temperature, …); each run at its default step against the
//! same model at a sixteenth of that step.

use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};

use super::BenchError;
use super::accuracy::{Accuracy, SAMPLE_INTERVAL_S, errors, sampled_run_estimated};
use crate::model::{self, Override, Preset};
use crate::run::{RunError, default_duration_s};
use crate::sim::SimOptions;

/// The hysteresis preset, as shipped in `assets/demonstrator-hysteresis.toml`.
const HYSTERESIS_TOML: &str = include_str!("../../assets/demonstrator-hysteresis.toml");

/// The reference's step as a fraction of the run's.
pub const REFERENCE_REFINEMENT: f64 = 16.0;
/// The error target every default run should meet: RMS, °.
pub const TARGET_RMS_DEG: f64 = 0.01;
/// The error target every default run should meet: largest difference, °.
pub const TARGET_MAX_DEG: f64 = 0.03;

/// One member of the family: a valid preset and what it varies, in a line.
#[derive(Clone, Debug)]
pub struct Member {
    /// What the member is (its varied values, at the edges' units).
    pub label: String,
    /// The preset it runs.
    pub preset: Preset,
}

fn uniform(rng: &mut ChaCha8Rng, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * ((rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
}

fn load(hysteresis: bool, typed: &[Override]) -> Result<Preset, BenchError> {
    let (text, origin) = if hysteresis {
        (HYSTERESIS_TOML, "<demonstrator-hysteresis>")
    } else {
        (model::load::DEMONSTRATOR_TOML, "<demonstrator>")
    };
    model::load::from_text_with(text, origin, &[], typed)
        .map_err(|e| BenchError::Preset(e.lines().join("; ")))
}

/// The outlook's members: the physics the paper left out, each at an experiment that shows it
/// (label, overrides). Appended after the random members, so that a member's index stays.
fn outlook() -> Vec<(&'static str, Vec<Override>)> {
    let paper = |f: f64| {
        vec![
            Override::float("excitation.frequency_hz", f),
            Override::float("excitation.voltage_amplitude_v", 750.0),
        ]
    };
    let with = |mut o: Vec<Override>, more: Vec<Override>| {
        o.extend(more);
        o
    };
    vec![
        (
            "outlook: −20 °C, 750 V pulsating, 0.5 Hz",
            with(
                paper(0.5),
                vec![Override::float("thermal.temperature_c", -20.0)],
            ),
        ),
        (
            "outlook: 80 °C, 750 V pulsating, 2 Hz",
            with(
                paper(2.0),
                vec![Override::float("thermal.temperature_c", 80.0)],
            ),
        ),
        (
            "outlook: 60 °C, full cells, 750 V pulsating, 1 Hz",
            with(
                paper(1.0),
                vec![
                    Override::float("thermal.temperature_c", 60.0),
                    Override::text("simulation.cells", "full"),
                ],
            ),
        ),
        (
            "outlook: viscoelastic layers (3-term Prony on both), 750 V pulsating, 0.5 Hz",
            with(paper(0.5), prony_both()),
        ),
        (
            "outlook: viscoelastic layers, full cells, 750 V pulsating, 2 Hz",
            with(
                paper(2.0),
                with(
                    prony_both(),
                    vec![Override::text("simulation.cells", "full")],
                ),
            ),
        ),
        (
            "outlook: Rayleigh α = 1 1/s, β = 0.05 s, 750 V pulsating, 1 Hz",
            with(
                paper(1.0),
                vec![
                    Override::text("damping.model", "rayleigh"),
                    Override::float("damping.rayleigh_mass_per_s", 1.0),
                    Override::float("damping.rayleigh_stiffness_s", 0.05),
                ],
            ),
        ),
        (
            "outlook: loss factor η = 0.08 over 0.1–20 Hz, 750 V pulsating, 0.5 Hz",
            with(
                paper(0.5),
                vec![
                    Override::text("damping.model", "loss-factor"),
                    Override::float("damping.loss_factor", 0.08),
                ],
            ),
        ),
        (
            "outlook: bearing friction 0.002 N·m on the paper's damping, 750 V pulsating, 2 Hz",
            with(
                paper(2.0),
                vec![Override::float("damping.bearing_friction_n_m", 0.002)],
            ),
        ),
    ]
}

/// A 3-term Prony series on both layers (the speed benchmark's): 30 %, 20 % and 10 % of the
/// relaxed modulus relaxing in 10 ms, 0.1 s and 1 s.
pub fn prony_both() -> Vec<Override> {
    let (moduli, times) = ([0.3, 0.2, 0.1], [0.01, 0.1, 1.0]);
    vec![
        Override::floats("viscoelastic.passive_moduli", &moduli),
        Override::floats("viscoelastic.passive_times_s", &times),
        Override::floats("viscoelastic.active_moduli", &moduli),
        Override::floats("viscoelastic.active_times_s", &times),
    ]
}

/// How many outlook members follow the random ones.
pub fn outlook_members() -> usize {
    outlook().len()
}

/// The paper's five cases (750 V pulsating, 0.5, 1, 2, 5 and 10 Hz, the demonstrator's cycles),
/// `random` seeded members (the same for the same seed on every machine), then the outlook's
/// members ([`outlook_members`]).
pub fn family(random: usize, seed: u64) -> Result<Vec<Member>, BenchError> {
    let mut out = Vec::new();
    for f in [0.5, 1.0, 2.0, 5.0, 10.0] {
        let preset = load(
            false,
            &[
                Override::float("excitation.frequency_hz", f),
                Override::float("excitation.voltage_amplitude_v", 750.0),
            ],
        )?;
        out.push(Member {
            label: format!("paper: 750 V pulsating, {f} Hz"),
            preset,
        });
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    while out.len() < 5 + random {
        let modulus = uniform(&mut rng, 50e9, 150e9);
        let grade = uniform(&mut rng, 10_000.0, 40_000.0);
        let mass = uniform(&mut rng, 0.040, 0.056);
        let voltage = uniform(&mut rng, 200.0, 1000.0);
        let frequency = (uniform(&mut rng, 0.2f64.ln(), 10f64.ln())).exp();
        let cycles = 1 + (rng.next_u64() % 10) as i64;
        let waveform = ["pulsating", "sine", "step"][(rng.next_u64() % 3) as usize];
        let full = rng.next_u64() % 5 == 0;
        let hysteresis = rng.next_u64() % 5 == 0;
        let typed = [
            Override::float("actuator.passive_youngs_modulus_pa", modulus),
            Override::float("actuator.passive_damping_grade", grade),
            Override::float("flap.counterweight_mass_kg", mass),
            Override::float("excitation.voltage_amplitude_v", voltage),
            Override::float("excitation.frequency_hz", frequency),
            Override::integer("excitation.cycles", cycles),
            Override::text("excitation.waveform", waveform),
            Override::text("simulation.cells", if full { "full" } else { "condensed" }),
        ];
        // A draw the preset refuses (none is expected within these ranges) is drawn again.
        let Ok(preset) = load(hysteresis, &typed) else {
            continue;
        };
        let excitation = if waveform == "step" {
            format!("{voltage:.0} V step")
        } else {
            format!("{voltage:.0} V {waveform}, {frequency:.2} Hz × {cycles}")
        };
        out.push(Member {
            label: format!(
                "{} cells{}, E {:.0} GPa, grade {grade:.0}, {:.1} g, {excitation}",
                if full { "full" } else { "condensed" },
                if hysteresis { ", hysteresis" } else { "" },
                modulus / 1e9,
                mass * 1e3
            ),
            preset,
        });
    }
    for (label, typed) in outlook() {
        out.push(Member {
            label: label.to_string(),
            preset: load(false, &typed)?,
        });
    }
    Ok(out)
}

/// How far a member's default run lies from its run at a sixteenth of the step.
#[derive(Clone, Debug, PartialEq)]
pub struct MemberError {
    /// The member's label.
    pub label: String,
    /// The step of the measured run, s.
    pub dt_s: f64,
    /// Runs it took (a tolerance's attempts, 1 without).
    pub attempts: usize,
    /// Simulated time, s (the burst plus 6 s).
    pub duration_s: f64,
    /// RMS flap-angle difference to the reference, °.
    pub rms_deg: f64,
    /// Largest flap-angle difference, °.
    pub max_deg: f64,
    /// Wall time of the default run's stepping (with its estimate's companion beside it), s.
    pub wall_s: f64,
    /// The run's own estimate of its error.
    pub estimate: Option<crate::run::ErrorEstimate>,
}

impl MemberError {
    /// Estimated over measured RMS error (NaN without an estimate); an error under 0.001°
    /// estimated anywhere up to 0.002° counts as 1.
    pub fn estimate_ratio(&self) -> f64 {
        let Some(e) = self.estimate else {
            return f64::NAN;
        };
        if self.rms_deg < 1e-3 && e.rms_deg <= 2e-3 {
            return 1.0;
        }
        e.rms_deg / self.rms_deg
    }

    /// Whether the estimate lies within a factor 2 of the measured error.
    pub fn estimate_is_honest(&self) -> bool {
        let r = self.estimate_ratio();
        (0.5..=2.0).contains(&r)
    }

    /// Whether the run meets the targets (0.01° RMS, 0.03° max).
    pub fn within_target(&self) -> bool {
        self.rms_deg <= TARGET_RMS_DEG && self.max_deg <= TARGET_MAX_DEG
    }

    /// The row of [`TABLE_HEADER`].
    pub fn markdown(&self, index: usize) -> String {
        let (est_rms, est_max) = self
            .estimate
            .map_or((f64::NAN, f64::NAN), |e| (e.rms_deg, e.max_deg));
        let rate = self
            .estimate
            .and_then(|e| e.rate_per_halving)
            .map_or("—".to_string(), |r| format!("{r:.2}"));
        format!(
            "| {index} | {} | {:.3} ({}) | {est_rms:.4} | {est_max:.4} | {rate} | {:.4} | {:.4} | {:.2} | {:.3} | {} |",
            self.label,
            self.dt_s * 1e3,
            self.attempts,
            self.rms_deg,
            self.max_deg,
            self.estimate_ratio(),
            self.wall_s,
            if self.within_target() { "yes" } else { "no" }
        )
    }
}

/// The family table's header lines (the rate per halving: what an extrapolated run's estimate
/// took R's error to fall at, [`crate::run::extrapolate::estimate`], or a plain run's its own,
/// [`crate::run::halving_rate::plain_rate`]; "—" where it was not measured: a companion at
/// half the step, as with hysteresis).
pub const TABLE_HEADER: &str = "| # | member | step (ms) (runs) | estimate RMS (°) | estimate max (°) | rate per halving | RMS vs dt/16 (°) | max vs dt/16 (°) | estimate / measured | wall (s) | within 0.01° / 0.03° |\n|---|---|---|---|---|---|---|---|---|---|---|";

/// Measures one member: its run (at the default step with its estimate, or at the step a
/// `tolerance` chooses) against the same model at a sixteenth of that step, sampled every 10 ms.
pub fn measure(member: &Member, tolerance_deg: Option<f64>) -> Result<MemberError, RunError> {
    measure_over(member, tolerance_deg, default_duration_s(&member.preset))
}

/// [`measure`] over `duration` s of simulated time.
pub fn measure_over(
    member: &Member,
    tolerance_deg: Option<f64>,
    duration: f64,
) -> Result<MemberError, RunError> {
    let options = SimOptions::from_preset(&member.preset);
    let accuracy = tolerance_deg.map_or(Accuracy::Estimated, Accuracy::Tolerance);
    let run = sampled_run_estimated(
        &member.preset,
        options,
        duration,
        SAMPLE_INTERVAL_S,
        accuracy,
    )?;
    let fine = SimOptions {
        time_step_s: run.step_s / REFERENCE_REFINEMENT,
        ..options
    };
    // An extrapolated run is measured against the extrapolated run at h/16: a plain one there
    // was itself about as far off (0.0005° on the default experiment, against 0.0022° at 1 ms,
    // while the condensed cells' Coriolis forces were implicit).
    let reference_accuracy = if run.estimate.is_some_and(|e| e.extrapolated) {
        Accuracy::Extrapolated
    } else {
        Accuracy::Plain
    };
    let reference = sampled_run_estimated(
        &member.preset,
        fine,
        duration,
        SAMPLE_INTERVAL_S,
        reference_accuracy,
    )?;
    let (max_deg, rms_deg) = errors(&run.flap_deg, &reference.flap_deg);
    Ok(MemberError {
        label: member.label.clone(),
        dt_s: run.step_s,
        attempts: run.steps_tried_s.len(),
        duration_s: duration,
        rms_deg,
        max_deg,
        wall_s: run.wall_s,
        estimate: run.estimate,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_row_shows_the_rate_an_extrapolated_estimate_took() {
        let estimate = |rate: Option<f64>| crate::run::ErrorEstimate {
            rms_deg: 0.002,
            max_deg: 0.006,
            companion_step_s: 0.002,
            extrapolated: rate.is_some(),
            rate_per_halving: rate,
        };
        let mut m = MemberError {
            label: "m".into(),
            dt_s: 0.001,
            attempts: 1,
            duration_s: 1.0,
            rms_deg: 0.002,
            max_deg: 0.006,
            wall_s: 0.1,
            estimate: Some(estimate(Some(2.734))),
        };
        let cells = |row: String| {
            row.split('|')
                .map(|c| c.trim().to_string())
                .collect::<Vec<_>>()
        };
        let header = cells(TABLE_HEADER.lines().next().expect("header").to_string());
        let column = header
            .iter()
            .position(|c| c == "rate per halving")
            .expect("column");
        assert_eq!(cells(m.markdown(1))[column], "2.73");
        m.estimate = Some(estimate(None));
        assert_eq!(cells(m.markdown(1))[column], "—");
        assert_eq!(cells(m.markdown(1)).len(), header.len());
    }

    #[test]
    fn the_family_is_the_same_for_a_seed_and_spans_its_ranges() {
        let a = family(40, 7).expect("family");
        let b = family(40, 7).expect("family");
        assert_eq!(a.len(), 45 + outlook_members());
        let labels = |f: &[Member]| f.iter().map(|m| m.label.clone()).collect::<Vec<_>>();
        assert_eq!(labels(&a), labels(&b));
        assert_ne!(labels(&a), labels(&family(40, 8).expect("family")));
        let p: Vec<&Preset> = a[5..45].iter().map(|m| &m.preset).collect();
        let any = |f: &dyn Fn(&Preset) -> bool| p.iter().any(|p| f(p));
        assert!(any(
            &|p| p.simulation.cells == crate::model::CellFidelity::Full
        ));
        assert!(any(&|p| p.hysteresis.is_active()));
        assert!(any(
            &|p| p.excitation.waveform == crate::model::Waveform::Step
        ));
        assert!(any(
            &|p| p.excitation.waveform == crate::model::Waveform::Sine
        ));
        for p in &p {
            let e = p.actuator.passive_youngs_modulus_pa;
            assert!((50e9..=150e9).contains(&e), "{e}");
            let f = p.excitation.frequency_hz;
            assert!((0.2..=10.0).contains(&f), "{f}");
            assert!((1..=10).contains(&p.excitation.cycles));
        }
        let outlook = &a[45..];
        assert!(outlook.iter().any(|m| !m.preset.thermal.is_default()));
    }

    #[test]
    fn a_coarse_member_is_measured_against_its_refinement() {
        // The paper's 2-Hz case cut to one cycle at a forced 8 ms: measurably off its 0.5-ms
        // reference, and the measure says so.
        let mut member = family(0, 1).expect("family").remove(2);
        member.preset.excitation.cycles = 1;
        member.preset.simulation.time_step_s = Some(8e-3);
        let m = measure(&member, None).expect("measure");
        assert_eq!(m.dt_s, 8e-3);
        assert!(m.rms_deg > 1e-3 && m.max_deg >= m.rms_deg, "{m:?}");
        assert!(!m.markdown(1).is_empty());
    }
}
