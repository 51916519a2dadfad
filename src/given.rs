//! Which flags the user gave (not defaulted), for the rules clap's own `conflicts_with` cannot
//! say: a flag that does not apply to the chosen *value* of another (`--seed` with
//! `--workload mesh:...`) or to a mode (`golden --check` reads everything from the set). Such a
//! flag is refused by name, never silently ignored.

use crate::workload::WorkloadKind;
use anyhow::bail;
use clap::parser::ValueSource;
use clap::{ArgMatches, Command};

/// One (sub)command's parsed flags and their definitions.
pub struct Given<'a> {
    cmd: &'a Command,
    m: &'a ArgMatches,
}

impl<'a> Given<'a> {
    pub fn new(cmd: &'a Command, m: &'a ArgMatches) -> Self {
        Given { cmd, m }
    }

    /// Whether this command has the flag `id` (clap panics when asked about an id it lacks).
    fn has(&self, id: &str) -> bool {
        self.cmd.get_arguments().any(|a| a.get_id() == id)
    }

    /// Whether `id` was given on the command line (or by the environment), not defaulted.
    pub fn given(&self, id: &str) -> bool {
        self.has(id)
            && matches!(
                self.m.value_source(id),
                Some(ValueSource::CommandLine | ValueSource::EnvVariable)
            )
    }

    /// The ids of every flag given, in definition order.
    pub fn all_given(&self) -> Vec<&'a str> {
        self.cmd
            .get_arguments()
            .map(|a| a.get_id().as_str())
            .filter(|id| self.given(id))
            .collect()
    }

    /// `--long` of `id` (the id itself if it has no long name).
    pub fn flag(&self, id: &str) -> String {
        self.cmd
            .get_arguments()
            .find(|a| a.get_id() == id)
            .and_then(|a| a.get_long())
            .map_or_else(|| id.to_string(), |l| format!("--{l}"))
    }

    /// `--long VALUE` as given (the first value, for a repeated flag), for error messages.
    pub fn flag_value(&self, id: &str) -> String {
        let raw = self
            .m
            .get_raw(id)
            .and_then(|mut v| v.next())
            .map(|v| v.to_string_lossy().into_owned());
        match raw {
            Some(v) => format!("{} {v}", self.flag(id)),
            None => self.flag(id),
        }
    }

    /// The workload chosen, if this command has `--workload`.
    pub fn workload(&self) -> Option<&'a WorkloadKind> {
        if self.has("workload") {
            self.m.get_one::<WorkloadKind>("workload")
        } else {
            None
        }
    }
}

/// Flags that only shape some workloads: (id, the workloads it shapes).
const WORKLOAD_ONLY: &[(&str, &str)] = &[
    ("seed", "random and grid workloads"),
    ("spans", "random and grid workloads"),
    ("max_angle", "random and grid workloads"),
    (
        "width",
        "mesh workloads (the image the mesh is rasterized into)",
    ),
    (
        "height",
        "mesh workloads (the image the mesh is rasterized into)",
    ),
    (
        "view",
        "mesh workloads (the camera the mesh is rasterized from)",
    ),
];

/// Flags given that the chosen workload ignores: a mesh runs every visible span of the mesh
/// (no seed, no count, its own angles); random and grid spans are not rasterized (no image, no
/// camera).
pub fn check_workload_flags(g: &Given<'_>) -> anyhow::Result<()> {
    let Some(kind) = g.workload() else {
        return Ok(());
    };
    let mesh = matches!(kind, WorkloadKind::Mesh(_));
    for &(id, shapes) in WORKLOAD_ONLY {
        let for_mesh = matches!(id, "width" | "height" | "view");
        if for_mesh != mesh && g.given(id) {
            let chosen = match kind {
                WorkloadKind::Mesh(spec) => {
                    format!("mesh:{spec}, which runs every visible span of the mesh")
                }
                WorkloadKind::Random => "random, whose spans are not rasterized".to_string(),
                WorkloadKind::Grid => "grid, whose spans are not rasterized".to_string(),
            };
            bail!(
                "{}: does not apply to --workload {chosen}; {} shapes {shapes} only",
                g.flag_value(id),
                g.flag(id)
            );
        }
    }
    Ok(())
}

/// Modes that take their inputs from elsewhere: with `mode` given, the flags `refused` (every
/// other flag: `None`) are refused; `why` says where the inputs come from.
struct Mode {
    cmd: &'static str,
    mode: &'static str,
    refused: Option<&'static [&'static str]>,
    why: &'static str,
}

/// The shared workload flags ([`crate::workload::args::WorkloadArgs`]).
const WORKLOAD_FLAGS: &[&str] = &[
    "workload",
    "seed",
    "spans",
    "max_angle",
    "max_len",
    "width",
    "height",
    "view",
];

const MODES: &[Mode] = &[
    Mode {
        cmd: "golden",
        mode: "check",
        refused: None,
        why: "the design point and the spans come from the set's own manifest",
    },
    Mode {
        cmd: "golden",
        mode: "update",
        refused: None,
        why: "the design point and the spans come from the set's own manifest",
    },
    Mode {
        cmd: "trace",
        mode: "nl",
        refused: Some(WORKLOAD_FLAGS),
        why: "the one span is --nl, --np and --len (the workload flags shape a workload of many)",
    },
];

pub fn check_modes(name: &str, g: &Given<'_>) -> anyhow::Result<()> {
    for m in MODES {
        if m.cmd != name || !g.given(m.mode) {
            continue;
        }
        let refused = |id: &&str| *id != m.mode && m.refused.is_none_or(|r| r.contains(id));
        if let Some(other) = g.all_given().into_iter().find(refused) {
            bail!(
                "{}: does not apply to {}: {}",
                g.flag_value(other),
                g.flag(m.mode),
                m.why
            );
        }
    }
    Ok(())
}

/// Every rule, for the subcommand the user ran (`root` is the whole CLI).
pub fn check(root: &Command, m: &ArgMatches) -> anyhow::Result<()> {
    let Some((name, sub_m)) = m.subcommand() else {
        return Ok(());
    };
    let Some(sub) = root.find_subcommand(name) else {
        return Ok(());
    };
    let g = Given::new(sub, sub_m);
    check_modes(name, &g)?;
    check_workload_flags(&g)?;
    Ok(())
}
