//! `acmlab bench`: the flags of the benchmarks in [`acmlab::bench`] and their printed tables —
//! by default the 30 s experiment's accuracy table (10 cycles at 0.5 Hz, then decay) for both
//! cell models, the book's (book/src/speed.md).

use acmlab::bench::accuracy::{TABLE_HEADER, accuracy_table};
use acmlab::model::Override;
use anyhow::Context;

use super::common::{PresetArgs, check_range, load_preset};

#[derive(clap::Args, Debug)]
pub struct BenchArgs {
    #[command(flatten)]
    preset: PresetArgs,
    /// Simulated time of the experiment, s.
    #[arg(long, value_name = "S", default_value_t = 30.0)]
    duration: f64,
    /// Skip the full-cell model (its dt/10 reference takes about a minute).
    #[arg(long)]
    condensed_only: bool,
    /// Instead: frames per second of the frame-sequence path (1280×720, MSAA 4, HUD).
    #[arg(long)]
    render: bool,
    /// Instead: the batch targets (study vs one simulate per point, --jobs 2 vs 1 and the default, overhead; a 40-point sweep; the full cell at its tolerance).
    #[arg(long)]
    study: bool,
    /// Instead: the family of mechanisms (the paper's five cases, --members seeded random ones
    /// and the outlook's: temperature, …), each default run against its run at a sixteenth of
    /// the step.
    #[arg(long)]
    accuracy: bool,
    /// Random members of the --accuracy family.
    #[arg(long, value_name = "N", default_value_t = 30)]
    members: usize,
    /// Seed of the --accuracy family.
    #[arg(long, value_name = "S", default_value_t = 1)]
    seed: u64,
    /// With --accuracy: each member's step chosen for this RMS error, ° (default: the member's
    /// own tolerance, 0.01°, as a default `simulate` chooses it).
    #[arg(long, value_name = "DEG")]
    tolerance: Option<f64>,
    /// With --accuracy: each member as a plain run at its default step (4–7 ms condensed, 4 ms
    /// full cell, 2 ms with hysteresis), with its estimate, instead of a tolerance's step.
    #[arg(long, conflicts_with = "tolerance")]
    default_step: bool,
    /// With --accuracy: only member K of the table (1 … 5 + --members + the outlook's), with the scene that
    /// reproduces it in `simulate --scene`.
    #[arg(long, value_name = "K")]
    member: Option<usize>,
    /// Instead: what the physics beyond the paper costs — the default experiment at the
    /// default tolerance with a 3-term Prony series on both layers, 60 °C, Rayleigh, a loss
    /// factor and bearing friction, each as a ratio to the paper's viscous grade (best of 5).
    #[arg(long)]
    outlook: bool,
    /// What closing the loop costs: feedback and feedforward alone tracking the pulsating
    /// profile, and the open-loop experiment, at the default tolerance.
    #[arg(long)]
    control: bool,
    /// Instead: acmlab's whole process and stepping against the MuJoCo peer, side by side.
    #[arg(long)]
    peer: bool,
    /// The peer's run_peer.py (default: ../shared/peers/mujoco/run_peer.py beside the crate).
    #[arg(long, value_name = "FILE")]
    peer_script: Option<std::path::PathBuf>,
    /// Time steps to test, s.
    #[arg(long, value_name = "S,...", value_delimiter = ',', default_values_t = [4e-3, 2e-3, 1e-3, 5e-4])]
    dts: Vec<f64>,
}

pub fn run(args: BenchArgs) -> anyhow::Result<()> {
    check_range("--duration", args.duration, 0.1, 3600.0, "s")?;
    for &dt in &args.dts {
        check_range("--dts", dt, 1e-5, 1e-2, "s")?;
    }
    let exe = || std::env::current_exe().context("cannot find the acmlab executable");
    if args.accuracy {
        if args.members > 1000 {
            return Err(super::InputError(anyhow::anyhow!(
                "--members {}: allowed 0 … 1000",
                args.members
            ))
            .into());
        }
        if let Some(t) = args.tolerance {
            check_range("--tolerance", t, 1e-4, 1.0, "°")?;
        }
        let accuracy = if args.default_step {
            FamilyAccuracy::DefaultStep
        } else {
            FamilyAccuracy::Tolerance(args.tolerance)
        };
        return bench_family(args.members, args.seed, accuracy, args.member);
    }
    if args.control {
        println!(
            "setpoint: the 0.5-Hz pulsating profile of 10°, 5 cycles, then 6 s; sensor 250 Hz; each at the default tolerance, best of 5 in this process"
        );
        println!("{}", acmlab::bench::control::CONTROL_HEADER);
        acmlab::bench::control::bench_control(5, &mut |row| println!("{}", row.markdown()))?;
        return Ok(());
    }
    if args.outlook {
        println!(
            "experiment: 750 V pulsating, 10 cycles at 0.5 Hz, then 6 s of decay; each at the default tolerance, best of 5 in this process"
        );
        println!("{}", acmlab::bench::outlook::OUTLOOK_HEADER);
        acmlab::bench::outlook::bench_outlook(5, &mut |row| println!("{}", row.markdown()))?;
        return Ok(());
    }
    if args.peer {
        let script = args
            .peer_script
            .clone()
            .unwrap_or_else(acmlab::bench::peer::default_peer_script);
        println!(
            "{}",
            acmlab::bench::peer::bench_peer(&exe()?, &script)?.report()
        );
        return Ok(());
    }
    if args.study {
        let b = acmlab::bench::study::bench_study(&exe()?)?;
        println!("{}\n{}", b.heading(), b.markdown());
        return Ok(());
    }
    if args.render {
        let preset = load_preset(&args.preset, &[])?;
        let mut started = |adapter: &str, samples: u32| {
            println!("frame-sequence path, 1280×720, {samples}× MSAA, HUD, on {adapter}")
        };
        let b = acmlab::bench::render::bench_render(&preset, &mut started)?;
        println!("{}", b.markdown());
        return Ok(());
    }
    let overrides = [
        Override::float("excitation.frequency_hz", 0.5),
        Override::integer("excitation.cycles", 10),
        Override::float("excitation.voltage_amplitude_v", 750.0),
    ];
    let preset = load_preset(&args.preset, &overrides)?;
    println!(
        "experiment: 750 V pulsating, 10 cycles at 0.5 Hz, then decay; {} s simulated",
        args.duration
    );
    println!(
        "error = flap angle against the same scheme at dt/10, sampled every {} s\n",
        acmlab::bench::accuracy::SAMPLE_INTERVAL_S
    );
    println!("{TABLE_HEADER}");
    accuracy_table(
        &preset,
        args.duration,
        &args.dts,
        args.condensed_only,
        &mut |row| println!("{}", row.markdown()),
    )?;
    Ok(())
}

/// How `bench --accuracy` runs each member.
#[derive(Clone, Copy, Debug)]
enum FamilyAccuracy {
    /// The step chosen for this tolerance, ° (None: the member's own, as `simulate` does).
    Tolerance(Option<f64>),
    /// A plain run at the member's default step, with its estimate.
    DefaultStep,
}

fn bench_family(
    members: usize,
    seed: u64,
    accuracy: FamilyAccuracy,
    only: Option<usize>,
) -> anyhow::Result<()> {
    use acmlab::bench::family::{TABLE_HEADER, family, measure};
    let family = family(members, seed)?;
    if let Some(k) = only
        && !(1..=family.len()).contains(&k)
    {
        return Err(super::InputError(anyhow::anyhow!(
            "--member {k}: allowed 1 … {} (the paper's five cases, --members {members} and {} outlook members)",
            family.len(),
            acmlab::bench::family::outlook_members()
        ))
        .into());
    }
    println!(
        "family: the paper's five cases, {members} members drawn with seed {seed} and {} outlook members; each run ({}) against its run at dt/16, flap angle sampled every 10 ms",
        acmlab::bench::family::outlook_members(),
        match accuracy {
            FamilyAccuracy::DefaultStep => "default step, plain".to_string(),
            FamilyAccuracy::Tolerance(Some(t)) => format!("--tolerance {t}°"),
            FamilyAccuracy::Tolerance(None) => "its own tolerance".to_string(),
        }
    );
    println!("{TABLE_HEADER}");
    let mut worst: Option<acmlab::bench::family::MemberError> = None;
    let (mut within, mut honest) = (0, 0);
    let mut off = Vec::new();
    for (i, member) in family.iter().enumerate() {
        if only.is_some_and(|k| k != i + 1) {
            continue;
        }
        let tolerance = match accuracy {
            FamilyAccuracy::DefaultStep => None,
            FamilyAccuracy::Tolerance(t) => {
                t.or_else(|| member.preset.simulation.step_tolerance_deg())
            }
        };
        match measure(member, tolerance) {
            Ok(m) => {
                println!("{}", m.markdown(i + 1));
                within += usize::from(m.within_target());
                honest += usize::from(m.estimate_is_honest());
                if !m.estimate_is_honest() || !m.within_target() || only.is_some() {
                    off.push(i);
                }
                if worst.as_ref().is_none_or(|w| m.rms_deg > w.rms_deg) {
                    worst = Some(m);
                }
            }
            Err(e) => println!(
                "| {} | {} | — | failed: {e} | | | | | | no |",
                i + 1,
                member.label
            ),
        }
    }
    let measured = if only.is_some() { 1 } else { family.len() };
    println!(
        "within 0.01° RMS and 0.03° max: {within} of {measured}; estimate within ×2 of the measured error: {honest} of {measured}"
    );
    for i in off {
        println!(
            "member {}: acmlab simulate --scene '{}'",
            i + 1,
            acmlab::model::scene::Scene::of(&family[i].preset, None, None).to_text()
        );
    }
    if let Some(w) = worst {
        println!(
            "worst: {} at {:.3} ms, {:.4}° RMS, {:.4}° max",
            w.label,
            w.dt_s * 1e3,
            w.rms_deg,
            w.max_deg
        );
    }
    Ok(())
}
