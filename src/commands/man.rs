//! `spanshade man [COMMAND]`: a roff man page, generated from the clap definition.

#[derive(clap::Args, Debug)]
pub struct ManArgs {
    /// The subcommand whose page to print (e.g. `sweep`); without it, the page of `spanshade`
    /// itself. Read one with `spanshade man sweep | man -l -`.
    pub command: Option<String>,
}

/// `cli` is the program's whole command definition, handed down by the dispatcher.
pub fn run(a: ManArgs, cli: clap::Command) -> anyhow::Result<()> {
    let page = match &a.command {
        None => cli,
        Some(name) => {
            let names: Vec<String> = cli
                .get_subcommands()
                .map(|c| c.get_name().to_string())
                .collect();
            let Some(sub) = cli.find_subcommand(name) else {
                anyhow::bail!(
                    "man: no command `{name}`; the commands are {}",
                    names.join(", ")
                );
            };
            // The page of `spanshade sweep` is named `spanshade-sweep`, as man pages of
            // subcommands are.
            sub.clone().name(format!("spanshade-{name}"))
        }
    };
    let mut out = Vec::new();
    clap_mangen::Man::new(page).render(&mut out)?;
    super::print_bytes(&out)
}
