//! `acmlab study merge`: joins the parts of a sharded study.

use std::path::PathBuf;

use acmlab::study::Factor;
use acmlab::study::design::{Design, plan};
use acmlab::study::table;
use anyhow::{Context, anyhow};

use super::input;
use acmlab::study::whole::WholeStudy;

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
    // The outputs' folders first, before reading every part.
    for path in std::iter::once(&args.out).chain(&args.plot) {
        acmlab::io::AtomicFile::check_writable(path)?;
    }
    let (header, rows, manifest) = table::merge(&args.parts).map_err(input)?;
    table::write_table(&args.out, &header, &rows)?;
    manifest.write_beside(&args.out)?;
    println!(
        "merged {} parts: {} points → {}",
        args.parts.len(),
        rows.len(),
        args.out.display()
    );
    // The design again from the manifest's spec, for Morris and the chart.
    let spec = &manifest.spec;
    let factors: Vec<Factor> = spec["factors"]
        .as_array()
        .map(|fs| {
            fs.iter()
                .filter_map(|f| {
                    Factor::parse_levels(f["key"].as_str()?, f["levels"].as_str()?).ok()
                })
                .collect()
        })
        .unwrap_or_default();
    let label = spec["design"].as_str().unwrap_or("grid");
    let design = if label == "grid" {
        Design::Grid
    } else {
        Design::parse(label.split_whitespace().next().unwrap_or(label)).map_err(input)?
    };
    let seed = spec["seed"].as_u64().unwrap_or(1);
    let plan = plan(&factors, design, seed).map_err(input)?;
    if plan.len() != manifest.total_points {
        return Err(anyhow!(
            "the manifest's study does not rebuild ({} points, {} recorded)",
            plan.len(),
            manifest.total_points
        ));
    }
    WholeStudy {
        out: &args.out,
        header: &header,
        rows: &rows,
        factors: &factors,
        plan: &plan,
        design,
    }
    .finish(args.plot.as_deref(), &args.chart_output)
    .map(|f| super::print_finished(&f))
    .map_err(super::whole_error)
    .context("after the merge")
}
