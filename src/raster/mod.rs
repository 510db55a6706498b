//! Primitives in, pixels out: triangle, line and point setup with llvmpipe's fixed-point
//! snapping and fill rule, attribute interpolation, and the per-fragment operations (scissor,
//! depth, colour mask) that write the [`Framebuffer`].
//!
//! Coordinates here are in the framebuffer's memory orientation, as llvmpipe rasterizes them:
//! row 0 is the TOP row, y grows downwards. The pipeline's viewport transform already produces
//! `y` in that orientation (`y_mem = H - y_gl`, computed in float the way Mesa does).

#[cfg(target_arch = "x86_64")]
mod block_simd;
pub mod clear;
pub mod convert;
pub mod coverage;
pub mod deferred;
pub mod fragment;
pub mod framebuffer;
#[cfg(target_arch = "x86_64")]
mod lanes;
pub mod ops;
pub mod phong;
pub mod plan;
pub mod setup;
#[cfg(target_arch = "x86_64")]
mod span_simd;
#[cfg(test)]
mod tests;

pub use deferred::{RenderTarget, TargetDraw};
pub use fragment::{for_each_covered, rasterize};
pub use framebuffer::{Framebuffer, FramebufferRows};
pub use plan::{CullMode, DepthFunc, RasterPlan};
pub use setup::{SetupTriangle, setup_line, setup_point, setup_triangle};

/// One vertex of a primitive after clipping and the viewport transform.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WindowVertex {
    /// Window x in pixels (unsnapped float).
    pub x: f32,
    /// Window y in pixels, memory orientation (0 = top edge of the buffer).
    pub y: f32,
    /// Window z in [0, 1] (after glDepthRange).
    pub z: f32,
    /// 1/w_clip, for perspective-correct interpolation.
    pub inv_w: f32,
    /// Primary colour, `[front, back]`, each clamped to [0, 1] per vertex.
    pub color: [[f32; 4]; 2],
    /// Secondary (separate specular) colour, `[front, back]`; only read when
    /// `RasterPlan::color_sum` is set.
    pub specular: [[f32; 4]; 2],
    /// Fog coordinate (|z_eye| by default); only read when fog is on.
    pub fog: f32,
    /// Per-pixel lighting inputs; only read for lit GL_PHONG_WIN triangles.
    pub phong: phong::PhongAttributes,
}

/// What glClear writes, already resolved from the GL state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClearParams {
    pub color: Option<[f32; 4]>,
    /// Clear depth in [0, 1] (glClearDepth, clamped).
    pub depth: Option<f64>,
    /// Clear stencil value and glStencilMask write mask.
    pub stencil: Option<(u8, u8)>,
    pub color_mask: [bool; 4],
    /// Depth writes are masked by glDepthMask.
    pub depth_write: bool,
    /// Scissor box intersected with the buffer (or the whole buffer).
    pub clip_rect: plan::PixelRect,
}

/// Rasterize one filled triangle (window space, memory orientation). Facing and culling are
/// decided here from the snapped integer area, as llvmpipe does.
pub fn draw_triangle(fb: &mut Framebuffer, plan: &RasterPlan, v: &[WindowVertex; 3]) {
    let clip = setup::clip_rect(plan, fb.width, fb.height);
    if let Some(setup) = setup_triangle(plan, v, clip) {
        rasterize(fb, plan, &setup, clip);
    }
}

/// Rasterize one line segment; lines are front-facing. In flat mode `v[1]` carries the
/// provoking colour in both vertices.
pub fn draw_line(fb: &mut Framebuffer, plan: &RasterPlan, v: &[WindowVertex; 2]) {
    let clip = setup::clip_rect(plan, fb.width, fb.height);
    if let Some(setup) = setup_line(plan, v, clip) {
        rasterize(fb, plan, &setup, clip);
    }
}

/// Rasterize one point; points are front-facing. The square is cut at the clip rectangle;
/// culling points whose centre lies outside the view volume is the pipeline's job (Mesa's
/// draw module does it in clip space), so a point centred just outside a viewport that is
/// larger than the buffer still draws its part inside, as in llvmpipe.
pub fn draw_point(fb: &mut Framebuffer, plan: &RasterPlan, v: &WindowVertex) {
    let clip = setup::clip_rect(plan, fb.width, fb.height);
    if let Some(setup) = setup_point(plan, v, clip) {
        rasterize(fb, plan, &setup, clip);
    }
}

/// glClear: colour, depth (if depth writes are on) and stencil (through its write mask) within
/// `clip_rect`, converted as Mesa does on its full-buffer and scissored clear paths; recorded
/// in order with the draws and done when the target is flushed.
pub fn clear(target: &mut RenderTarget, params: &ClearParams) {
    target.clear(params);
}
