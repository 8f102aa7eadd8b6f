//! `acmlab lessons`: the six lesson steps with their prediction questions, and `--guide`:
//! the teacher's guide for the preset's mechanism (Markdown, every number from its own runs).

use std::path::PathBuf;

use acmlab::i18n::{tr, tr_args};
use acmlab::io::AtomicFile;
use acmlab::lessons::{LESSON_COUNT, guide::guide_markdown, predict::question, setup, title};

use super::common::{PresetArgs, load_preset};
use super::simulate::LateProgress;

#[derive(clap::Args, Debug)]
pub struct LessonsArgs {
    #[command(flatten)]
    preset: PresetArgs,
    /// Write the teacher's guide for this mechanism (Markdown): each step's set-up, goal,
    /// prediction question with this mechanism's answer, expected numbers and discussion.
    #[arg(long, value_name = "FILE.md")]
    guide: Option<PathBuf>,
    /// The language of the steps and the guide: en or de (German terms, decimal commas);
    /// default English.
    #[arg(long, value_name = "LANG", default_value = "en")]
    lang: String,
}

pub fn run(args: LessonsArgs) -> anyhow::Result<()> {
    let language =
        acmlab::i18n::Language::parse(&args.lang).map_err(|e| super::InputError(e.into()))?;
    acmlab::i18n::set_process_language(language);
    let preset = load_preset(&args.preset, &[])?;
    let Some(path) = args.guide else {
        for n in 1..=LESSON_COUNT {
            let p = setup(n, &preset)?;
            let q = question(n, &p);
            println!("{}\n  {}", title(n), q.text);
            for (i, c) in q.choices.iter().enumerate() {
                println!("    {}. {c}", char::from(b'A' + i as u8));
            }
        }
        println!("{}", tr("lessons-cli-footer"));
        return Ok(());
    };
    let file = AtomicFile::create(&path)?;
    let mut bar = LateProgress::new(LESSON_COUNT as u64, &tr("lessons-cli-progress"));
    let text = guide_markdown(&preset, &mut |done, _| bar.set(done as u64))?;
    bar.finish();
    file.write_all_and_commit(text.as_bytes())?;
    println!(
        "{}",
        tr_args(
            "lessons-cli-wrote",
            &[
                ("steps", LESSON_COUNT.to_string()),
                ("path", path.display().to_string()),
            ],
        )
    );
    Ok(())
}
