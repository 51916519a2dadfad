//! spanshade: a fixed-point hardware model of the paper's forward-difference Phong shading.
//!
//! The cycle-level datapath and the fixed-point arithmetic live in the `rtl_model` crate; this
//! crate holds the float references, the workloads, the sweep, the tracer and the CLI.

pub mod area;
pub mod cli;
pub mod commands;
pub mod compare;
pub mod cost;
pub mod design;
pub mod error;
pub mod fit_h;
pub mod given;
pub mod golden;
pub mod mesh;
pub mod metrics;
pub mod optimize;
pub mod output;
pub mod paper;
pub mod progress;
pub mod quantize;
pub mod reference;
pub mod render;
pub mod rtl;
pub mod search_args;
pub mod span_report;
pub mod speed;
pub mod sweep;
pub mod toolchain;
pub mod trace;
pub mod workload;
