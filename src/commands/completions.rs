//! `spanshade completions SHELL`: a shell completion script, generated from the clap definition
//! (so it never lags a flag).

use clap_complete::Shell;

#[derive(clap::Args, Debug)]
pub struct CompletionsArgs {
    /// The shell to complete for. Install, e.g. for bash:
    /// `spanshade completions bash > ~/.local/share/bash-completion/completions/spanshade`.
    #[arg(value_enum)]
    pub shell: Shell,
}

/// `cli` is the program's whole command definition, handed down by the dispatcher.
pub fn run(a: CompletionsArgs, mut cli: clap::Command) -> anyhow::Result<()> {
    let mut out = Vec::new();
    clap_complete::generate(a.shell, &mut cli, "spanshade", &mut out);
    super::print_bytes(&out)
}
