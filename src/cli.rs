//! The command line: one `clap` parser, one dispatch, one `Error: ...` line on failure.

use crate::commands;
use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};
use std::process::ExitCode;

#[derive(Parser, Debug)]
#[command(
    name = "spanshade",
    version,
    about = "Fixed-point hardware model of forward-difference Phong span shading"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Quantize decimal values into a fixed-point format ("what is 0.7071 in s16f14?").
    Quantize(commands::quantize::QuantizeArgs),
    /// Reproduce the paper's accuracy claims side by side, computed.
    Paper(commands::paper::PaperArgs),
    /// Design h's polynomial: float minimax (Remez), then the best coef words under the datapath's rounding.
    FitH(commands::fit_h::FitHArgs),
    /// Run one span through the datapath and print every pixel beside slerp.
    Span(commands::span::SpanArgs),
    /// Word-width exploration: sweep register formats against slerp (no flags: the embedded default).
    Sweep(Box<commands::sweep::SweepArgs>),
    /// Combine the outputs of `sweep --shard K/N` into the one-machine output.
    Merge(commands::merge::MergeArgs),
    /// The cheapest per-register word widths that meet an error target (greedy, validated).
    Optimize(commands::optimize::OptimizeArgs),
    /// Which method (quadratic, nlerp, recurrence) is cheapest at given 8-bit levels, and by how much.
    Compare(commands::compare::CompareArgs),
    /// Write a VCD trace of the cycle driver (and a GTKWave savefile beside it).
    Trace(commands::trace::TraceArgs),
    /// Golden vectors for RTL testbenches and bit-accuracy regression: write, --check, --update.
    Golden(commands::golden::GoldenArgs),
    /// Render a mesh from the datapath's normals and from slerp's: PNGs, error heatmap, montage.
    Render(commands::render::RenderArgs),
    /// The spans a mesh gives the unit: count, length and angle histograms.
    Spans(commands::spans::SpansArgs),
    /// Print a design point (the default, or the one the flags describe) as TOML.
    Config(commands::config::ConfigArgs),
    /// Print a shell completion script (bash, zsh, fish, elvish, powershell).
    Completions(commands::completions::CompletionsArgs),
    /// Print a man page (roff), of spanshade or of one command.
    Man(commands::man::ManArgs),
    /// Synthesizable Verilog-2001 of a design point and its self-checking testbench.
    Rtl(commands::rtl::RtlArgs),
}

/// Parse the arguments, refuse the flags that do not apply ([`crate::given`]), run the
/// command, report an error on one line.
pub fn main() -> ExitCode {
    let matches = Cli::command().get_matches();
    let cli = Cli::from_arg_matches(&matches).unwrap_or_else(|e| e.exit());
    match crate::given::check(&Cli::command(), &matches).and_then(|()| run(cli)) {
        Ok(()) => ExitCode::SUCCESS,
        // A reader that went away (`| head`) ends the program quietly, as SIGPIPE would.
        Err(e) if crate::output::stdout::is_closed_pipe(&e) => ExitCode::SUCCESS,
        Err(e) => {
            crate::output::stdout::note(&format!("Error: {e:#}"));
            ExitCode::from(crate::error::exit_code(&e))
        }
    }
}

pub fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Quantize(a) => commands::quantize::run(a),
        Command::Paper(a) => commands::paper::run(a),
        Command::FitH(a) => commands::fit_h::run(a),
        Command::Span(a) => commands::span::run(a),
        Command::Config(a) => commands::config::run(a),
        Command::Sweep(a) => commands::sweep::run(*a),
        Command::Merge(a) => commands::merge::run(a),
        Command::Optimize(a) => commands::optimize::run(a),
        Command::Compare(a) => commands::compare::run(a),
        Command::Trace(a) => commands::trace::run(a),
        Command::Golden(a) => commands::golden::run(a),
        Command::Completions(a) => commands::completions::run(a, Cli::command()),
        Command::Man(a) => commands::man::run(a, Cli::command()),
        Command::Rtl(a) => commands::rtl::run(a),
        Command::Render(a) => commands::render::run(a),
        Command::Spans(a) => commands::spans::run(a),
    }
}
