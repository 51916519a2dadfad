//! Pictures: shading the datapath's normals and slerp's, the error heatmap, the montage.
//!
//! [`frame::render_frame`] does the work for one design point; [`heatmap`] and [`montage`]
//! lay out pictures on a [`canvas::Canvas`], which encodes PNG. Writing files is the caller's
//! (the command hands the bytes to the one file writer).

pub mod canvas;
pub mod frame;
pub mod heatmap;
pub mod montage;
pub mod shade;

pub use frame::{render_frame, Frame, FrameStats};
pub use shade::{Light, Shader};
