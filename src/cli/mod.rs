//! The command line: one file per subcommand; this file parses, dispatches and maps errors
//! to exit codes (2 = bad input, 1 = a run that failed).

mod analytic;
mod bench;
mod common;
mod compare;
mod damping;
mod docs;
mod fit;
mod fmu;
mod gui;
mod lessons;
mod modes;
mod params;
mod reference;
mod render;
mod shaper;
mod simulate;
mod study;
mod sweep;
mod tune;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// acmlab — a lab for active compliant mechanisms: a carbon-fibre flap driven by two piezo
/// (MFC) bending actuators.
#[derive(Parser, Debug)]
#[command(name = "acmlab", version, about, long_about = None, args_conflicts_with_subcommands = true)]
pub(crate) struct Cli {
    /// Without a subcommand: open the window with these options.
    #[command(flatten)]
    gui: gui::GuiArgs,
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Open the lab window (the default without a subcommand).
    Gui(gui::GuiArgs),
    /// Print the parameters and the derived spring/damper values (the paper's Table 2).
    Params(params::ParamsArgs),
    /// Exact 1-DOF solution (Eq. 13) for a burst: summary and CSV.
    Analytic(analytic::AnalyticArgs),
    /// Simulate the rapier3d multibody model: summary, CSV time series, JSON.
    Simulate(simulate::SimulateArgs),
    /// Render a run to PNG frames (and GIF/MP4), or one still frame.
    Render(render::RenderArgs),
    /// Frequency response: simulate a burst per frequency, fit mean, amplitude, phase; CSV and PNG.
    Sweep(sweep::SweepArgs),
    /// Design studies: vary preset keys (grid, lhs/sobol sampling, Morris screening), on all
    /// cores or in shards across machines; `study merge` joins the shards.
    Study(Box<study::StudyArgs>),
    /// Modal analysis at an operating point: linearised modes, the flap mode, JSON.
    Modes(modes::ModesArgs),
    /// The layers' damping law over frequency: storage modulus and loss factor of each layer,
    /// the flap mode's damping ratio under it; CSV and PNG.
    Damping(damping::DampingArgs),
    /// An input shaper: impulses at exact times, duration, sensitivity curve (CSV, PNG);
    /// `--measure` runs the mechanism shaped and unshaped.
    Shaper(shaper::ShaperCommandArgs),
    /// The six lessons' prediction questions; `--guide FILE.md` writes the teacher's guide.
    Lessons(lessons::LessonsArgs),
    /// Compare a measured flap-angle CSV with the simulation of the same input.
    Compare(compare::CompareArgs),
    /// Calibrate preset keys to a measured flap curve: values, deviations, correlations.
    Fit(Box<fit::FitArgs>),
    /// PID gains for the flap loop for a phase margin, from the linearised mechanism.
    Tune(tune::TuneArgs),
    /// Benchmark: real-time factor and accuracy-vs-time-step table of the multibody model.
    Bench(bench::BenchArgs),
    /// The mechanism of a preset as an FMI 2.0 co-simulation FMU (for Simulink, OpenModelica,
    /// Dymola, FMPy, …).
    Fmu(fmu::FmuArgs),
    /// The manual pages (acmlab.1 and one per subcommand), generated from these flags.
    Man(reference::ManArgs),
    /// Shell completions (bash, zsh, fish, elvish, powershell) on standard output.
    Completions(reference::CompletionsArgs),
    /// The book's generated chapters (the command-line reference, the preset keys), written or
    /// checked.
    Docs(docs::DocsArgs),
}

/// Marks an error as the user's input (exit code 2) rather than a failed run (1).
#[derive(Debug, thiserror::Error)]
#[error(transparent)]
pub struct InputError(#[from] pub anyhow::Error);

pub fn run() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command.unwrap_or(Command::Gui(cli.gui)) {
        Command::Gui(a) => gui::run(a),
        Command::Params(a) => params::run(a),
        Command::Analytic(a) => analytic::run(a),
        Command::Simulate(a) => simulate::run(a),
        Command::Bench(a) => bench::run(a),
        Command::Sweep(a) => sweep::run(a),
        Command::Compare(a) => compare::run(a),
        Command::Fit(a) => fit::run(*a),
        Command::Modes(a) => modes::run(a),
        Command::Damping(a) => damping::run(a),
        Command::Shaper(a) => shaper::run(a),
        Command::Tune(a) => tune::run(a),
        Command::Lessons(a) => lessons::run(a),
        Command::Study(a) => study::run(*a),
        Command::Render(a) => render::run(a),
        Command::Fmu(a) => fmu::run(a),
        Command::Man(a) => reference::man(a),
        Command::Completions(a) => reference::completions(a),
        Command::Docs(a) => docs::run(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            for line in e.to_string().lines() {
                eprintln!("error: {line}");
            }
            let mut source = e.source();
            while let Some(s) = source {
                if !e.to_string().contains(&s.to_string()) {
                    eprintln!("  caused by: {s}");
                }
                source = s.source();
            }
            if common::is_input_error(&e) {
                ExitCode::from(2)
            } else {
                ExitCode::from(1)
            }
        }
    }
}
