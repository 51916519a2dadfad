//! Golden vectors: the files an RTL testbench reads to check a hardware implementation against
//! the model, and the bit-accuracy regression of the model itself.
//!
//! A set is a folder: `manifest.toml` (the design point, the workload parameters, the counts, a
//! SHA-256 per file) and one hex file per signal, one word per line at a fixed number of hex
//! digits (the two's-complement pattern at the register's width), readable by `$readmemh`.
//! Only raw integers go in: no floats, which differ between platforms.

mod check;
mod files;
mod rom;
mod spans;
mod timing;
mod write;

pub use check::{check, read_manifest, CheckReport, Mismatch};
pub use files::{signals, FileEntry, Manifest, Signal};
pub use rom::Rom;
pub use spans::golden_spans;
pub use timing::{design_sha256, flag_word, run_timing, Timing, TIMING_FILES};
pub use write::{write_set, write_set_as, GoldenParams};
