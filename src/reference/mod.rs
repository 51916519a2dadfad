//! Float (f64) references: slerp, nlerp, the paper's quadratic, the float algorithm of each
//! method ([`FloatMethod`]), and the float algorithm's own
//! error against slerp (the floor under every fixed-point design).

pub mod errors;
pub mod float_method;
pub mod quadratic;
pub mod slerp;
pub mod vec3;

pub use float_method::FloatMethod;
pub use quadratic::Coefficients;
pub use slerp::{nlerp, slerp};
pub use vec3::V3;
