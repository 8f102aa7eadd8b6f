//! `acmlab study merge`: joins the parts of a sharded study.

use std::path::PathBuf;

use acmlab::study::session::StudyError;
use acmlab::study::task::merge_parts;

use super::input;

#[derive(clap::Args, Debug)]
pub struct MergeArgs {
    /// The parts' tables (each with its .manifest.json beside it).
    #[arg(required = true, value_name = "PARTS")]
    parts: Vec<PathBuf>,
    /// The merged table (CSV, or Parquet if the name ends in .parquet).
    #[arg(long, value_name = "FILE")]
    out: PathBuf,
    /// A chart of the merged study (PNG).
    #[arg(long, value_name = "FILE")]
    plot: Option<PathBuf>,
    /// The results the chart shows, comma-separated column names (as for `acmlab study`).
    #[arg(long, value_name = "COLUMNS", default_value = "")]
    chart_output: String,
}

pub fn merge(args: MergeArgs) -> anyhow::Result<()> {
    let merged = merge_parts(
        &args.parts,
        &args.out,
        args.plot.as_deref(),
        &args.chart_output,
    )
    .map_err(|e| match e {
        StudyError::Input(m) | StudyError::Output(m) => input(m),
        other => anyhow::Error::new(other).context("after the merge"),
    })?;
    println!(
        "merged {} parts: {} points → {}",
        args.parts.len(),
        merged.rows.len(),
        args.out.display()
    );
    super::print_finished(&merged.finished);
    Ok(())
}
