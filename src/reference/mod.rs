//! Float (f64) references: slerp, nlerp, and the paper's quadratic.

pub mod quadratic;
pub mod slerp;
pub mod vec3;

pub use quadratic::Coefficients;
pub use slerp::{nlerp, slerp};
pub use vec3::V3;
