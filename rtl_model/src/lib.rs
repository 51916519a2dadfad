//! `rtl_model`: a cycle-level, bit-accurate model of the span-shading datapath, built on
//! run-time fixed-point formats ([`fixed_point`]).

pub mod config;
pub mod datapath;
pub mod fixed_point;

pub use config::DatapathConfig;
pub use datapath::Datapath;
