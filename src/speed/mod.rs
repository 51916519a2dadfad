//! The paper's speed claims as kernels, in f32 and f64: the midpoint vector by an exact
//! reciprocal square root or by the polynomial h, and every pixel of a span by lerp then
//! normalise, by the quadratic evaluated with Horner, or by forward differences. The criterion
//! benches (`benches/paper.rs`) time them; `spanshade paper` runs a short built-in timing.

mod kernels;
mod rsqrt;
mod timing;

pub use kernels::{
    midpoint_poly, midpoint_sqrt, span_fdiff, span_horner, span_nlerp, Real, SpanPair,
};
pub use rsqrt::span_nlerp_rsqrt;
pub use timing::{indicative_ratios, Ratios};
