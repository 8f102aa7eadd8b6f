//! `acmlab` / `acmlab gui`: the lab window.

use acmlab::app::{self, GuiOptions};
use anyhow::anyhow;

use super::InputError;
use super::common::{PresetArgs, load_preset};

#[derive(clap::Args, Debug, Default)]
pub struct GuiArgs {
    #[command(flatten)]
    preset: PresetArgs,
    /// Close the window after this many seconds (scripted checks).
    #[arg(long, value_name = "S")]
    quit_after: Option<f64>,
}

pub fn run(args: GuiArgs) -> anyhow::Result<()> {
    let preset = load_preset(&args.preset, &[])?;
    if !app::display_available() {
        return Err(InputError(anyhow!(
            "no display (DISPLAY is not set): the window needs X11; run headless with `acmlab simulate`, `acmlab render`, `acmlab analytic` or `acmlab sweep` (see acmlab --help)"
        ))
        .into());
    }
    app::run(
        preset,
        GuiOptions {
            quit_after_s: args.quit_after,
        },
    )
    .map_err(|e| anyhow!("the window failed: {e}"))
}
