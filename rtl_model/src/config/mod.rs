//! The design point: a format per register, the modes, the h and iteration methods.

mod h_method;

pub use h_method::{HMethod, HMethodError, CHEB2, CHEB3};
