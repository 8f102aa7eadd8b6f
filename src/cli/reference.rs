//! `acmlab man` and `acmlab completions`: the manual pages and the shell completions, generated
//! from the command line's own definition (clap), so that they cannot drift from it.

use std::path::PathBuf;

use anyhow::Context;
use clap::CommandFactory;

#[derive(clap::Args, Debug)]
pub struct ManArgs {
    /// Write acmlab.1 and a page per subcommand (acmlab-simulate.1, …) into DIR; without it,
    /// print acmlab.1 (e.g. `acmlab man | man -l -`).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
}

#[derive(clap::Args, Debug)]
pub struct CompletionsArgs {
    /// The shell: bash, zsh, fish, elvish or powershell (e.g. `acmlab completions bash >
    /// /etc/bash_completion.d/acmlab`).
    #[arg(value_name = "SHELL")]
    shell: clap_complete::Shell,
}

fn render(cmd: &clap::Command) -> anyhow::Result<Vec<u8>> {
    let mut out = Vec::new();
    clap_mangen::Man::new(cmd.clone()).render(&mut out)?;
    Ok(out)
}

pub fn man(args: ManArgs) -> anyhow::Result<()> {
    let mut cmd = super::Cli::command();
    cmd.build();
    let Some(dir) = args.out else {
        use std::io::Write;
        std::io::stdout().write_all(&render(&cmd)?)?;
        return Ok(());
    };
    std::fs::create_dir_all(&dir).map_err(|e| {
        super::InputError(anyhow::anyhow!(
            "--out {}: cannot create ({e})",
            dir.display()
        ))
    })?;
    let mut pages = vec![("acmlab.1".to_string(), render(&cmd)?)];
    for sub in cmd.get_subcommands().filter(|s| s.get_name() != "help") {
        let name = format!("acmlab-{}", sub.get_name());
        let page = sub.clone().name(name.clone());
        pages.push((format!("{name}.1"), render(&page)?));
    }
    for (file, bytes) in &pages {
        let path = dir.join(file);
        acmlab::io::AtomicFile::create(&path)
            .and_then(|f| f.write_all_and_commit(bytes))
            .with_context(|| format!("writing {}", path.display()))?;
    }
    println!("{} manual pages → {}", pages.len(), dir.display());
    Ok(())
}

pub fn completions(args: CompletionsArgs) -> anyhow::Result<()> {
    let mut cmd = super::Cli::command();
    clap_complete::generate(args.shell, &mut cmd, "acmlab", &mut std::io::stdout());
    Ok(())
}
