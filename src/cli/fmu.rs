//! `acmlab fmu`: the mechanism of a preset as an FMI 2.0 co-simulation FMU.

use std::path::PathBuf;

use acmlab::fmu::package::default_library;
use anyhow::anyhow;

use super::InputError;
use super::common::{PresetArgs, check_range, load_preset};

#[derive(clap::Args, Debug)]
pub struct FmuArgs {
    #[command(flatten)]
    preset: PresetArgs,
    /// The FMU to write (a ZIP: modelDescription.xml, binaries/linux64, resources/preset.toml).
    #[arg(long, value_name = "FILE.fmu", required_unless_present = "cross_check")]
    out: Option<PathBuf>,
    /// Write the FMI cross-check layout into DIR instead: acmlab_flap.fmu, acmlab_flap_in.csv
    /// (the preset's excitation at each communication point), acmlab_flap_ref.csv (acmlab's
    /// own run of that input, every output), acmlab_flap_ref.opt.
    #[arg(long, value_name = "DIR", conflicts_with = "out")]
    cross_check: Option<PathBuf>,
    /// The FMU's binary, the acmlab-fmu crate's cdylib (default: ACMLAB_FMU_LIBRARY, else
    /// libacmlab_fmu.so beside this executable; `cargo build --release -p acmlab-fmu`).
    #[arg(long, value_name = "FILE.so")]
    library: Option<PathBuf>,
    /// The default experiment's stop time, s (default: the burst plus 6 s, as simulate).
    #[arg(long, value_name = "S")]
    stop: Option<f64>,
    /// The default experiment's communication step, s.
    #[arg(long, value_name = "S", default_value_t = 0.01)]
    step: f64,
}

pub fn run(args: FmuArgs) -> anyhow::Result<()> {
    check_range("--step", args.step, 1e-5, 10.0, "s")?;
    if let Some(s) = args.stop {
        check_range("--stop", s, 1e-3, 86_400.0, "s")?;
    }
    let preset = load_preset(&args.preset, &[])?;
    let library = args.library.clone().or_else(default_library).ok_or_else(|| {
        InputError(anyhow!(
            "--library: no FMU binary found (libacmlab_fmu.so beside acmlab, or ACMLAB_FMU_LIBRARY); build it with `cargo build --release -p acmlab-fmu`"
        ))
    })?;
    let text = preset.to_toml_string();
    let stop = args
        .stop
        .unwrap_or_else(|| acmlab::run::default_duration_s(&preset));
    let refused = |e: acmlab::fmu::FmuError| -> anyhow::Error {
        match e {
            acmlab::fmu::FmuError::Library(m) => InputError(anyhow!("{m}")).into(),
            other => anyhow::Error::new(other),
        }
    };
    if let Some(dir) = &args.cross_check {
        acmlab::fmu::write_cross_check(dir, &preset, &text, &library, stop, args.step)
            .map_err(refused)?;
        println!(
            "FMI cross-check ({stop} s at {} s steps) → {}/acmlab_flap{{.fmu,_in.csv,_ref.csv,_ref.opt}}",
            args.step,
            dir.display()
        );
        return Ok(());
    }
    let Some(out) = &args.out else {
        return Err(InputError(anyhow!("--out FILE.fmu or --cross-check DIR is needed")).into());
    };
    acmlab::io::AtomicFile::check_writable(out)?;
    acmlab::fmu::write_fmu(out, &preset, &text, &library, stop, args.step).map_err(refused)?;
    println!(
        "FMU (FMI 2.0 co-simulation, {} variables, GUID {}) → {}",
        acmlab::fmu::variables(&preset).len(),
        acmlab::fmu::guid_of(&text),
        out.display()
    );
    Ok(())
}
