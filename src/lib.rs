//! fixedgl: OpenGL 1.x's fixed-function pipeline and the OSMesa offscreen API, in Rust, with a
//! software rasterizer that reproduces the pixels of Mesa 22.3's OSMesa (llvmpipe).
//!
//! Layers, from the C boundary inwards:
//! - [`ffi`]: the only `extern "C"` code; thin shims that find the current [`Context`], call
//!   safe Rust and record GL errors.
//! - [`context`] and [`state`]: the GL state machine in safe Rust, usable from Rust tests.
//! - [`pipeline`]: vertices in, clipped window-space primitives out.
//! - [`raster`]: primitives in, pixels out.

pub mod context;
pub mod enums;
pub mod ffi;
#[doc(hidden)]
pub mod fuzzing;
pub mod pipeline;
pub mod raster;
pub mod reference;
pub(crate) mod simd;
pub mod state;
pub mod study;
pub mod threads;
pub mod trace;
pub mod types;

pub use context::Context;
