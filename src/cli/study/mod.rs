//! `acmlab study`: design studies over preset keys (grid, Latin hypercube, Sobol sampling,
//! Morris screening) on all cores, in shards across machines, resumable; `acmlab study merge`
//! joins the shards. The work is in `acmlab::study`; these files read flags and write files:
//! `run` (a study or a shard), `progress`, `merge`, `indices` (Sobol indices of a table).

mod indices;
mod merge;
mod progress;
mod run;

use anyhow::anyhow;

use super::InputError;

#[derive(clap::Args, Debug)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct StudyArgs {
    #[command(subcommand)]
    command: Option<StudyCommand>,
    #[command(flatten)]
    run: run::RunArgs,
}

#[derive(clap::Subcommand, Debug)]
enum StudyCommand {
    /// Join the parts of a sharded study (checks that no point is missing or doubled).
    Merge(merge::MergeArgs),
    /// Sobol indices (S1, ST, S2) of a Saltelli study's table, with bootstrap half-widths.
    Indices(indices::IndicesArgs),
}

pub fn run(args: StudyArgs) -> anyhow::Result<()> {
    match args.command {
        Some(StudyCommand::Merge(m)) => merge::merge(m),
        Some(StudyCommand::Indices(i)) => indices::indices(i),
        None => run::run_study(args.run),
    }
}

/// A message about the user's input (exit code 2).
fn input(e: impl std::fmt::Display) -> anyhow::Error {
    InputError(anyhow!("{e}")).into()
}

/// Prints what finishing a complete study wrote (the Morris ranking, the chart).
fn print_finished(f: &acmlab::study::whole::Finished) {
    if let Some((path, ranking)) = &f.morris {
        println!(
            "Morris screening (μ*: mean |elementary effect| per unit range of the key) → {}",
            path.display()
        );
        for (name, list) in ranking {
            let list: Vec<String> = list.iter().map(|(k, m)| format!("{k} {m:.3}")).collect();
            println!("  {name}: {}", list.join(", "));
        }
    }
    if let Some((path, ranking)) = &f.sobol {
        println!(
            "Sobol indices (S1 first order, ST total; keys by ST, 95 % half-widths in the table) → {}",
            path.display()
        );
        for (name, list) in ranking {
            let list: Vec<String> = list
                .iter()
                .map(|(k, s1, st)| format!("{k} {s1:.3}/{st:.3}"))
                .collect();
            println!("  {name} (S1/ST): {}", list.join(", "));
        }
    }
    if let Some(p) = &f.chart {
        println!("chart → {}", p.display());
    }
    if let Some(note) = &f.note {
        eprintln!("note: {note}");
    }
}

/// A complete study's error for the command line (a bad --chart-output is the user's).
fn whole_error(e: acmlab::study::whole::WholeError) -> anyhow::Error {
    match e {
        acmlab::study::whole::WholeError::Input(m) => input(m),
        other => anyhow::Error::new(other),
    }
}
