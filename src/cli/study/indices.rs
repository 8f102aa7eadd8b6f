//! `acmlab study indices TABLE`: the Sobol indices of a Saltelli study's outputs.

use std::path::PathBuf;

use acmlab::study::sobol_table::{Bootstrap, study_indices};
use acmlab::study::table::{self, Manifest};
use acmlab::study::task::design_of;
use acmlab::study::{OUTPUTS, whole};

use super::input;
use crate::cli::common::check_range;

#[derive(clap::Args, Debug)]
pub struct IndicesArgs {
    /// The study's table (CSV or Parquet; its .manifest.json beside it names the design).
    #[arg(value_name = "TABLE")]
    table: PathBuf,
    /// The outputs, comma-separated column names (default mean_opening_deg, amplitude_deg,
    /// flap_mode_operating_hz).
    #[arg(long, value_name = "COLUMNS", value_delimiter = ',')]
    output: Vec<String>,
    /// The indices' table: CSV, JSON (.json, SALib's keys) or Parquet (.parquet).
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    /// A bar chart (PNG): S1 and ST per key with their half-widths, a panel per output.
    #[arg(long, value_name = "FILE")]
    plot: Option<PathBuf>,
    /// Bootstrap resamples of the half-widths.
    #[arg(long, value_name = "N", default_value_t = 100)]
    resamples: usize,
    /// Confidence level of the half-widths (0 … 1).
    #[arg(long, value_name = "P", default_value_t = 0.95)]
    conf_level: f64,
    /// Seed of the resampling.
    #[arg(long, value_name = "N", default_value_t = 1)]
    seed: u64,
}

pub fn indices(args: IndicesArgs) -> anyhow::Result<()> {
    if !(2..=100_000).contains(&args.resamples) {
        return Err(input(format!(
            "--resamples {}: allowed 2 … 100000",
            args.resamples
        )));
    }
    check_range("--conf-level", args.conf_level, 1e-6, 1.0 - 1e-6, "")?;
    for path in args.out.iter().chain(&args.plot) {
        acmlab::io::AtomicFile::check_writable(path)?;
    }
    let (header, rows) = table::read_table(&args.table, None).map_err(input)?;
    // The manifest names the keys and the design; a table without one is recognised by its
    // columns (the keys stand between `point` and the results) and its rows' layout.
    let manifest = Manifest::read_beside(&args.table).ok();
    let (keys, design): (Vec<String>, _) = match &manifest {
        Some(m) => {
            let keys = acmlab::study::task::factors_of(&m.spec)
                .map_err(input)?
                .into_iter()
                .map(|f| f.key)
                .collect();
            (keys, Some(design_of(&m.spec).map_err(input)?))
        }
        None => {
            let keys = header
                .iter()
                .skip(1)
                .take_while(|h| !OUTPUTS.contains(&h.as_str()))
                .cloned()
                .collect();
            (keys, None)
        }
    };
    let outputs: Vec<String> = if args.output.is_empty() {
        whole::DEFAULT_PANELS.map(String::from).to_vec()
    } else {
        args.output.iter().map(|o| o.trim().to_string()).collect()
    };
    let bootstrap = Bootstrap {
        num_resamples: args.resamples,
        conf_level: args.conf_level,
        seed: args.seed,
    };
    let indices = study_indices(&header, &rows, &keys, design, &outputs, bootstrap)
        .map_err(|e| input(format!("{}: {e}", args.table.display())))?;
    let first = &indices.outputs[0].1;
    println!(
        "Sobol indices of {} over {} keys: N = {}{}, {:.0} % half-widths from {} bootstrap resamples (seed {})",
        args.table.display(),
        keys.len(),
        first.n,
        if indices.second_order {
            ", with second order"
        } else {
            ""
        },
        first.conf_level * 100.0,
        first.num_resamples,
        indices.seed
    );
    for (name, s) in &indices.outputs {
        println!("{name}:");
        println!("  {:<40} {:>15} {:>15}", "key", "S1", "ST");
        for (j, k) in keys.iter().enumerate() {
            println!(
                "  {k:<40} {:>7.3} ± {:<5.3} {:>7.3} ± {:<5.3}",
                s.s1[j], s.s1_conf[j], s.st[j], s.st_conf[j]
            );
        }
        if let (Some(s2), Some(c2)) = (&s.s2, &s.s2_conf) {
            for j in 0..keys.len() {
                for k in j + 1..keys.len() {
                    println!(
                        "  S2 {} × {}: {:.3} ± {:.3}",
                        keys[j], keys[k], s2[j][k], c2[j][k]
                    );
                }
            }
        }
    }
    if let Some(path) = &args.out {
        indices.write(path)?;
        println!("indices → {}", path.display());
    }
    if let Some(path) = &args.plot {
        acmlab::view::frame_sinks::write_png(path, &whole::sobol_chart(&indices))?;
        println!("chart → {}", path.display());
    }
    Ok(())
}
