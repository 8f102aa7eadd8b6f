//! `acmlab study`: design studies over preset keys (grid, Latin hypercube, Sobol sampling,
//! Morris screening) on all cores, in shards across machines, resumable; `acmlab study merge`
//! joins the shards. The work is in `acmlab::study`; these files read flags and write files:
//! `run` (a study or a shard), `spec_file` (a study TOML), `progress`, `whole` (what a
//! complete study writes: the Morris table and the chart), `merge`.

mod merge;
mod progress;
mod run;
mod spec_file;
mod whole;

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
}

pub fn run(args: StudyArgs) -> anyhow::Result<()> {
    match args.command {
        Some(StudyCommand::Merge(m)) => merge::merge(m),
        None => run::run_study(args.run),
    }
}

/// A message about the user's input (exit code 2).
fn input(e: impl std::fmt::Display) -> anyhow::Error {
    InputError(anyhow!("{e}")).into()
}
