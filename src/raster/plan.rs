//! The raster plan: a small `Copy` key of exactly the state that decides how a primitive
//! becomes pixels. It is derived from the GL state once per draw and selects the code path.

/// Which faces glCullFace removes, when GL_CULL_FACE is enabled.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum CullMode {
    #[default]
    None,
    Front,
    Back,
    FrontAndBack,
}

/// glDepthFunc, compared on the integer depth values.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum DepthFunc {
    Never,
    #[default]
    Less,
    Equal,
    LessEqual,
    Greater,
    NotEqual,
    GreaterEqual,
    Always,
}

/// Scissor (already intersected with the buffer) in memory orientation: pixels with
/// `x0 <= x < x1` and `y0 <= y < y1` (row 0 = top).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct PixelRect {
    pub x0: i32,
    pub y0: i32,
    pub x1: i32,
    pub y1: i32,
}

/// Everything the rasterizer needs to know about the GL state for one draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RasterPlan {
    /// Culling of filled triangles, decided on the snapped integer area.
    pub cull: CullMode,
    /// True when counter-clockwise in GL window coordinates (y up) is front (glFrontFace CCW).
    pub front_ccw: bool,
    /// Two-sided lighting: back-facing triangles take `color[1]` / `specular[1]`.
    pub two_side: bool,
    /// Flat shading: the three vertices carry the provoking vertex's colours; use `v[0]`'s.
    pub flat: bool,
    /// Add `specular` to `color` per fragment (separate specular colour / GL_COLOR_SUM).
    pub color_sum: bool,
    /// Depth test enabled (and the buffer has depth).
    pub depth_test: bool,
    pub depth_func: DepthFunc,
    /// glDepthMask (only meaningful with the depth test on, as in GL).
    pub depth_write: bool,
    /// glColorMask as a per-byte mask over R, G, B, A.
    pub color_mask: [bool; 4],
    /// Pixels that may be written: the scissor box intersected with the buffer, or the whole
    /// buffer when scissoring is off.
    pub clip_rect: PixelRect,
    /// glLineWidth as given (the rasterizer rounds it as llvmpipe does).
    pub line_width: f32,
    /// glPointSize as given (the rasterizer rounds it as llvmpipe does).
    pub point_size: f32,
}
