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

impl DepthFunc {
    /// Every function, for tests that try each.
    #[cfg(test)]
    pub const ALL: [DepthFunc; 8] = [
        DepthFunc::Never,
        DepthFunc::Less,
        DepthFunc::Equal,
        DepthFunc::LessEqual,
        DepthFunc::Greater,
        DepthFunc::NotEqual,
        DepthFunc::GreaterEqual,
        DepthFunc::Always,
    ];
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
    /// Fog, alpha, stencil, blending, logic op, polygon stipple.
    pub fragment: FragmentPlan,
    /// Polygon offset of filled triangles.
    pub offset: OffsetPlan,
    /// The draw takes 512-bit vectors ([`crate::simd::wide_float_vectors`]: its vertices are
    /// lit sixteen at a time), so block primitives take the 512-bit block loop too; otherwise
    /// the 256-bit one.
    pub wide_vectors: bool,
}

/// Comparison functions of the alpha and stencil tests (the same eight as the depth test).
pub use DepthFunc as CompareFunc;

/// glFogi(GL_FOG_MODE).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FogMode {
    Linear,
    Exp,
    Exp2,
}

/// Fog as the fixed-function fragment shader evaluates it per fragment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FogPlan {
    pub mode: FogMode,
    /// gl_FogParamsOptimizedMESA: -1/(end-start), end/(end-start), density/ln 2,
    /// density/sqrt(ln 2).
    pub params: [f32; 4],
    /// The (clamped) fog colour's rgb.
    pub color: [f32; 3],
}

/// Alpha test in 8 bits (§4.6): the reference already converted to unorm8.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AlphaPlan {
    pub func: CompareFunc,
    pub reference: u8,
}

/// glStencilOp actions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StencilOp {
    Keep,
    Zero,
    Replace,
    Incr,
    Decr,
    Invert,
    IncrWrap,
    DecrWrap,
}

/// The stencil test and its updates on an 8-bit stencil buffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StencilPlan {
    pub func: CompareFunc,
    /// Clamped to [0, 255].
    pub reference: u8,
    pub value_mask: u8,
    pub write_mask: u8,
    pub fail: StencilOp,
    pub zfail: StencilOp,
    pub zpass: StencilOp,
}

impl StencilPlan {
    /// Every fragment passes and nothing is written: what the fragment-op tails read when
    /// the stencil test is off (compiled out).
    pub const KEEP: StencilPlan = StencilPlan {
        func: CompareFunc::Always,
        reference: 0,
        value_mask: 0,
        write_mask: 0,
        fail: StencilOp::Keep,
        zfail: StencilOp::Keep,
        zpass: StencilOp::Keep,
    };
}

/// Blend factors.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BlendFactor {
    Zero,
    One,
    SrcColor,
    OneMinusSrcColor,
    DstColor,
    OneMinusDstColor,
    SrcAlpha,
    OneMinusSrcAlpha,
    DstAlpha,
    OneMinusDstAlpha,
    SrcAlphaSaturate,
    ConstantColor,
    OneMinusConstantColor,
    ConstantAlpha,
    OneMinusConstantAlpha,
}

/// Blending in 8-bit integers (§0 #11).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BlendPlan {
    pub src_rgb: BlendFactor,
    pub dst_rgb: BlendFactor,
    pub src_alpha: BlendFactor,
    pub dst_alpha: BlendFactor,
    /// GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN or GL_MAX.
    pub equation_rgb: u32,
    pub equation_alpha: u32,
    /// glBlendColor as bytes.
    pub color: [u8; 4],
}

impl BlendPlan {
    /// ONE, ZERO with GL_FUNC_ADD: blending that changes nothing.
    pub fn is_replace(&self) -> bool {
        const ADD: u32 = 0x8006;
        self.src_rgb == BlendFactor::One
            && self.src_alpha == BlendFactor::One
            && self.dst_rgb == BlendFactor::Zero
            && self.dst_alpha == BlendFactor::Zero
            && self.equation_rgb == ADD
            && self.equation_alpha == ADD
    }
}

/// glLogicOp (GL_COPY is never planned: it changes nothing).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LogicOp {
    Clear,
    And,
    AndReverse,
    Copy,
    AndInverted,
    Noop,
    Xor,
    Or,
    Nor,
    Equiv,
    Invert,
    OrReverse,
    CopyInverted,
    OrInverted,
    Nand,
    Set,
}

/// The per-fragment operations beyond depth and colour mask; `None` = off. The rasterizer
/// picks a span loop without any of them when all are off.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct FragmentPlan {
    pub fog: Option<FogPlan>,
    pub alpha: Option<AlphaPlan>,
    pub stencil: Option<StencilPlan>,
    pub blend: Option<BlendPlan>,
    pub logic: Option<LogicOp>,
    /// Rows in GL window coordinates (mod 32), bit 31 = column 0; triangles only.
    pub polygon_stipple: Option<[u32; 32]>,
}

impl FragmentPlan {
    /// Anything that needs the general per-fragment path (fog has its own switch).
    pub fn any_ops(&self) -> bool {
        self.alpha.is_some()
            || self.stencil.is_some()
            || self.blend.is_some()
            || self.logic.is_some()
            || self.polygon_stipple.is_some()
    }
}

/// Polygon offset of filled triangles as llvmpipe's setup applies it (the draw module's
/// offset stage handles lines and points of unfilled polygons).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct OffsetPlan {
    /// GL_POLYGON_OFFSET_FILL is on (and factor or units is non-zero).
    pub fill: bool,
    pub factor: f32,
    /// glPolygonOffset's units already scaled to depth: (units ± 0.5) · 1/(2^bits − 1).
    pub units: f32,
}
