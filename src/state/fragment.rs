//! Fragment state of GL 1.x beyond depth and masks: fog, alpha test, blending, stencil,
//! logic op, polygon offset, user clip planes, line and polygon stipple. The data, its
//! commands (validated first, so an error leaves the state unchanged; each flushes Mesa's
//! buffered vertices before a change, as Mesa does), and the per-draw plan the rasterizer
//! reads.

use crate::context::{Context, GlError, GlResult};
use crate::enums::*;
use crate::raster::convert::unorm8;
use crate::raster::plan::{
    AlphaPlan, BlendFactor, BlendPlan, CompareFunc, FogMode, FogPlan, FragmentPlan, LogicOp,
    StencilOp, StencilPlan,
};
use crate::types::GLenum;

/// glBlendEquationSeparate's query names (not in Mesa's gl.h, so not exported).
pub const GL_BLEND_EQUATION_RGB: GLenum = 0x8009;
pub const GL_BLEND_EQUATION_ALPHA: GLenum = 0x883D;

/// GL_MAX_CLIP_PLANES on llvmpipe's compatibility context.
pub const MAX_CLIP_PLANES: usize = 8;
/// The clip planes fixed function exposes (GL_CLIP_PLANE0..5 are in the 1.x headers).
const CLIP_PLANE_LIMIT: u32 = MAX_CLIP_PLANES as u32;

/// glFog state, as Mesa keeps it (the colour clamped, the unclamped copy for queries).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FogState {
    pub mode: GLenum,
    pub density: f32,
    pub start: f32,
    pub end: f32,
    pub index: f32,
    pub color: [f32; 4],
    pub coord_src: GLenum,
}

impl Default for FogState {
    fn default() -> FogState {
        FogState {
            mode: GL_EXP,
            density: 1.0,
            start: 0.0,
            end: 1.0,
            index: 0.0,
            color: [0.0; 4],
            coord_src: GL_FRAGMENT_DEPTH,
        }
    }
}

/// glBlendFuncSeparate / glBlendEquationSeparate / glBlendColor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BlendState {
    pub src_rgb: GLenum,
    pub dst_rgb: GLenum,
    pub src_alpha: GLenum,
    pub dst_alpha: GLenum,
    pub equation_rgb: GLenum,
    pub equation_alpha: GLenum,
    /// Clamped to [0, 1] at set time (GL 1.x semantics, as Mesa's fixed-point buffers see it).
    pub color: [f32; 4],
}

impl Default for BlendState {
    fn default() -> BlendState {
        BlendState {
            src_rgb: GL_ONE,
            dst_rgb: GL_ZERO,
            src_alpha: GL_ONE,
            dst_alpha: GL_ZERO,
            equation_rgb: GL_FUNC_ADD,
            equation_alpha: GL_FUNC_ADD,
            color: [0.0; 4],
        }
    }
}

/// glStencilFunc / glStencilOp (the write mask stays in `State::stencil_writemask`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StencilState {
    pub func: GLenum,
    pub reference: i32,
    pub value_mask: u32,
    pub fail: GLenum,
    pub zfail: GLenum,
    pub zpass: GLenum,
}

impl Default for StencilState {
    fn default() -> StencilState {
        StencilState {
            func: GL_ALWAYS,
            reference: 0,
            // Mesa's initial masks are 0xff (GL says all ones; glGet shows the difference).
            value_mask: 0xff,
            fail: GL_KEEP,
            zfail: GL_KEEP,
            zpass: GL_KEEP,
        }
    }
}

/// All of this module's state, one field of [`crate::state::State`].
#[derive(Clone, Debug, PartialEq)]
pub struct FragmentState {
    pub fog: FogState,
    pub alpha_func: GLenum,
    /// Clamped to [0, 1].
    pub alpha_ref: f32,
    pub blend: BlendState,
    pub stencil: StencilState,
    pub logic_op: GLenum,
    pub offset_factor: f32,
    pub offset_units: f32,
    /// Clip planes in eye coordinates (glClipPlane's equation times the inverse modelview).
    pub clip_planes: [[f32; 4]; MAX_CLIP_PLANES],
    /// Bit i: GL_CLIP_PLANEi enabled.
    pub clip_enabled: u8,
    pub line_stipple_factor: i32,
    pub line_stipple_pattern: u16,
    /// Row y (GL window coordinates, mod 32) of the polygon stipple; bit 31 is column 0.
    pub polygon_stipple: [u32; 32],
}

impl Default for FragmentState {
    fn default() -> FragmentState {
        FragmentState {
            fog: FogState::default(),
            alpha_func: GL_ALWAYS,
            alpha_ref: 0.0,
            blend: BlendState::default(),
            stencil: StencilState::default(),
            logic_op: GL_COPY,
            offset_factor: 0.0,
            offset_units: 0.0,
            clip_planes: [[0.0; 4]; MAX_CLIP_PLANES],
            clip_enabled: 0,
            line_stipple_factor: 1,
            line_stipple_pattern: 0xffff,
            polygon_stipple: [!0; 32],
        }
    }
}

fn clamp01(v: f32) -> f32 {
    if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) }
}

/// A comparison function enum, or GL_INVALID_ENUM.
pub fn compare_func(func: GLenum) -> GlResult<CompareFunc> {
    Ok(match func {
        GL_NEVER => CompareFunc::Never,
        GL_LESS => CompareFunc::Less,
        GL_EQUAL => CompareFunc::Equal,
        GL_LEQUAL => CompareFunc::LessEqual,
        GL_GREATER => CompareFunc::Greater,
        GL_NOTEQUAL => CompareFunc::NotEqual,
        GL_GEQUAL => CompareFunc::GreaterEqual,
        GL_ALWAYS => CompareFunc::Always,
        _ => return Err(GlError::InvalidEnum),
    })
}

fn blend_factor(factor: GLenum) -> Option<BlendFactor> {
    Some(match factor {
        GL_ZERO => BlendFactor::Zero,
        GL_ONE => BlendFactor::One,
        GL_SRC_COLOR => BlendFactor::SrcColor,
        GL_ONE_MINUS_SRC_COLOR => BlendFactor::OneMinusSrcColor,
        GL_DST_COLOR => BlendFactor::DstColor,
        GL_ONE_MINUS_DST_COLOR => BlendFactor::OneMinusDstColor,
        GL_SRC_ALPHA => BlendFactor::SrcAlpha,
        GL_ONE_MINUS_SRC_ALPHA => BlendFactor::OneMinusSrcAlpha,
        GL_DST_ALPHA => BlendFactor::DstAlpha,
        GL_ONE_MINUS_DST_ALPHA => BlendFactor::OneMinusDstAlpha,
        GL_SRC_ALPHA_SATURATE => BlendFactor::SrcAlphaSaturate,
        GL_CONSTANT_COLOR => BlendFactor::ConstantColor,
        GL_ONE_MINUS_CONSTANT_COLOR => BlendFactor::OneMinusConstantColor,
        GL_CONSTANT_ALPHA => BlendFactor::ConstantAlpha,
        GL_ONE_MINUS_CONSTANT_ALPHA => BlendFactor::OneMinusConstantAlpha,
        _ => return None,
    })
}

fn blend_equation_ok(mode: GLenum) -> bool {
    matches!(
        mode,
        GL_FUNC_ADD | GL_FUNC_SUBTRACT | GL_FUNC_REVERSE_SUBTRACT | GL_MIN | GL_MAX
    )
}

fn stencil_op(op: GLenum) -> Option<StencilOp> {
    Some(match op {
        GL_KEEP => StencilOp::Keep,
        GL_ZERO => StencilOp::Zero,
        GL_REPLACE => StencilOp::Replace,
        GL_INCR => StencilOp::Incr,
        GL_DECR => StencilOp::Decr,
        GL_INVERT => StencilOp::Invert,
        GL_INCR_WRAP => StencilOp::IncrWrap,
        GL_DECR_WRAP => StencilOp::DecrWrap,
        _ => return None,
    })
}

fn logic_op(op: GLenum) -> Option<LogicOp> {
    Some(match op {
        GL_CLEAR => LogicOp::Clear,
        GL_AND => LogicOp::And,
        GL_AND_REVERSE => LogicOp::AndReverse,
        GL_COPY => LogicOp::Copy,
        GL_AND_INVERTED => LogicOp::AndInverted,
        GL_NOOP => LogicOp::Noop,
        GL_XOR => LogicOp::Xor,
        GL_OR => LogicOp::Or,
        GL_NOR => LogicOp::Nor,
        GL_EQUIV => LogicOp::Equiv,
        GL_INVERT => LogicOp::Invert,
        GL_OR_REVERSE => LogicOp::OrReverse,
        GL_COPY_INVERTED => LogicOp::CopyInverted,
        GL_OR_INVERTED => LogicOp::OrInverted,
        GL_NAND => LogicOp::Nand,
        GL_SET => LogicOp::Set,
        _ => return None,
    })
}

/// The clip-plane index of `plane` (GL_CLIP_PLANE0 + i), or None.
pub fn clip_plane_index(plane: GLenum) -> Option<usize> {
    plane
        .checked_sub(GL_CLIP_PLANE0)
        .filter(|&i| i < CLIP_PLANE_LIMIT)
        .map(|i| i as usize)
}

impl FragmentState {
    /// glEnable/glDisable of the caps this module owns (clip planes); None for others.
    pub fn cap(&self, cap: GLenum) -> Option<bool> {
        clip_plane_index(cap).map(|i| self.clip_enabled & (1 << i) != 0)
    }

    /// Set a cap of this module; false when `cap` is not one.
    pub fn set_cap(&mut self, cap: GLenum, on: bool) -> bool {
        match clip_plane_index(cap) {
            Some(i) => {
                if on {
                    self.clip_enabled |= 1 << i;
                } else {
                    self.clip_enabled &= !(1 << i);
                }
                true
            }
            None => false,
        }
    }

    /// The fragment part of the raster plan under `caps` on a buffer with `stencil_bits`.
    pub fn plan(
        &self,
        caps: &crate::state::Caps,
        stencil_bits: u32,
        stencil_writemask: u32,
    ) -> FragmentPlan {
        let fog = caps.fog.then(|| {
            let f = &self.fog;
            // gl_FogParamsOptimizedMESA, in the precision Mesa computes it.
            let scale = if f.end == f.start {
                1.0
            } else {
                -1.0f32 / (f.end - f.start)
            };
            FogPlan {
                mode: match f.mode {
                    GL_LINEAR => FogMode::Linear,
                    GL_EXP2 => FogMode::Exp2,
                    _ => FogMode::Exp,
                },
                params: [
                    scale,
                    f.end * -scale,
                    (f64::from(f.density) * core::f64::consts::LOG2_E) as f32,
                    (f64::from(f.density) * (1.0 / core::f64::consts::LN_2.sqrt())) as f32,
                ],
                color: [f.color[0], f.color[1], f.color[2]],
            }
        });
        let alpha = (caps.alpha_test && self.alpha_func != GL_ALWAYS).then(|| AlphaPlan {
            func: compare_func(self.alpha_func).unwrap_or(CompareFunc::Always),
            reference: unorm8(self.alpha_ref),
        });
        let stencil = (caps.stencil_test && stencil_bits > 0).then(|| {
            let s = &self.stencil;
            let op = |o| stencil_op(o).unwrap_or(StencilOp::Keep);
            StencilPlan {
                func: compare_func(s.func).unwrap_or(CompareFunc::Always),
                reference: s.reference.clamp(0, 255) as u8,
                value_mask: s.value_mask as u8,
                write_mask: stencil_writemask as u8,
                fail: op(s.fail),
                zfail: op(s.zfail),
                zpass: op(s.zpass),
            }
        });
        // GL: with the logic op on, blending is off.
        let logic = caps
            .color_logic_op
            .then(|| logic_op(self.logic_op).unwrap_or(LogicOp::Copy))
            .filter(|&op| op != LogicOp::Copy);
        let blend = (caps.blend && !caps.color_logic_op)
            .then(|| {
                let b = &self.blend;
                let factor = |f| blend_factor(f).unwrap_or(BlendFactor::One);
                BlendPlan {
                    src_rgb: factor(b.src_rgb),
                    dst_rgb: factor(b.dst_rgb),
                    src_alpha: factor(b.src_alpha),
                    dst_alpha: factor(b.dst_alpha),
                    equation_rgb: b.equation_rgb,
                    equation_alpha: b.equation_alpha,
                    color: b.color.map(unorm8),
                }
            })
            .filter(|b| !b.is_replace());
        FragmentPlan {
            fog,
            alpha,
            stencil,
            blend,
            logic,
            polygon_stipple: caps.polygon_stipple.then_some(self.polygon_stipple),
        }
    }
}

impl Context {
    fn set_fragment<T: PartialEq>(
        &mut self,
        value: T,
        field: impl Fn(&mut crate::state::State) -> &mut T,
    ) {
        let changed = *field(&mut self.state) != value;
        self.flush_vertices_if(changed);
        *field(&mut self.state) = value;
    }

    /// glFogf / glFogi / glFogfv / glFogiv with the values as floats (colours already
    /// converted for the integer form). `params` holds 1 value, or 4 for GL_FOG_COLOR.
    pub fn fog(&mut self, pname: GLenum, params: &[f32]) -> GlResult {
        self.outside_begin_end()?;
        let v = params.first().copied().unwrap_or(0.0);
        let mut fog = self.state.fragment.fog;
        match pname {
            GL_FOG_MODE => {
                let mode = v as i32 as GLenum;
                if !matches!(mode, GL_LINEAR | GL_EXP | GL_EXP2) {
                    return Err(GlError::InvalidEnum);
                }
                fog.mode = mode;
            }
            GL_FOG_DENSITY => {
                if v < 0.0 {
                    return Err(GlError::InvalidValue);
                }
                fog.density = v;
            }
            GL_FOG_START => fog.start = v,
            GL_FOG_END => fog.end = v,
            GL_FOG_INDEX => fog.index = v,
            GL_FOG_COLOR => {
                if params.len() < 4 {
                    return Err(GlError::InvalidEnum);
                }
                fog.color = [params[0], params[1], params[2], params[3]].map(clamp01);
            }
            GL_FOG_COORD_SRC => {
                let src = v as i32 as GLenum;
                if !matches!(src, GL_FRAGMENT_DEPTH | GL_FOG_COORD) {
                    return Err(GlError::InvalidEnum);
                }
                fog.coord_src = src;
            }
            _ => return Err(GlError::InvalidEnum),
        }
        self.set_fragment(fog, |s| &mut s.fragment.fog);
        Ok(())
    }

    /// glAlphaFunc.
    pub fn alpha_func(&mut self, func: GLenum, reference: f32) -> GlResult {
        self.outside_begin_end()?;
        compare_func(func)?;
        let reference = clamp01(reference);
        self.set_fragment(func, |s| &mut s.fragment.alpha_func);
        self.set_fragment(reference, |s| &mut s.fragment.alpha_ref);
        Ok(())
    }

    /// glBlendFuncSeparate (glBlendFunc sets both pairs). GL_SRC_ALPHA_SATURATE is a valid
    /// destination factor too since GL 1.4 (Mesa accepts it).
    pub fn blend_func(
        &mut self,
        src_rgb: GLenum,
        dst_rgb: GLenum,
        src_alpha: GLenum,
        dst_alpha: GLenum,
    ) -> GlResult {
        self.outside_begin_end()?;
        for f in [src_rgb, dst_rgb, src_alpha, dst_alpha] {
            blend_factor(f).ok_or(GlError::InvalidEnum)?;
        }
        let mut blend = self.state.fragment.blend;
        (blend.src_rgb, blend.dst_rgb) = (src_rgb, dst_rgb);
        (blend.src_alpha, blend.dst_alpha) = (src_alpha, dst_alpha);
        self.set_fragment(blend, |s| &mut s.fragment.blend);
        Ok(())
    }

    /// glBlendEquationSeparate (glBlendEquation sets both).
    pub fn blend_equation(&mut self, rgb: GLenum, alpha: GLenum) -> GlResult {
        self.outside_begin_end()?;
        if !blend_equation_ok(rgb) || !blend_equation_ok(alpha) {
            return Err(GlError::InvalidEnum);
        }
        let mut blend = self.state.fragment.blend;
        (blend.equation_rgb, blend.equation_alpha) = (rgb, alpha);
        self.set_fragment(blend, |s| &mut s.fragment.blend);
        Ok(())
    }

    /// glBlendColor (clamped, as GL 1.x requires).
    pub fn blend_color(&mut self, rgba: [f32; 4]) -> GlResult {
        self.outside_begin_end()?;
        let mut blend = self.state.fragment.blend;
        blend.color = rgba.map(clamp01);
        self.set_fragment(blend, |s| &mut s.fragment.blend);
        Ok(())
    }

    /// glStencilFunc.
    pub fn stencil_func(&mut self, func: GLenum, reference: i32, mask: u32) -> GlResult {
        self.outside_begin_end()?;
        compare_func(func)?;
        let mut stencil = self.state.fragment.stencil;
        (stencil.func, stencil.reference, stencil.value_mask) = (func, reference, mask);
        self.set_fragment(stencil, |s| &mut s.fragment.stencil);
        Ok(())
    }

    /// glStencilOp.
    pub fn stencil_op(&mut self, fail: GLenum, zfail: GLenum, zpass: GLenum) -> GlResult {
        self.outside_begin_end()?;
        for op in [fail, zfail, zpass] {
            stencil_op(op).ok_or(GlError::InvalidEnum)?;
        }
        let mut stencil = self.state.fragment.stencil;
        (stencil.fail, stencil.zfail, stencil.zpass) = (fail, zfail, zpass);
        self.set_fragment(stencil, |s| &mut s.fragment.stencil);
        Ok(())
    }

    /// glLogicOp.
    pub fn logic_op(&mut self, op: GLenum) -> GlResult {
        self.outside_begin_end()?;
        logic_op(op).ok_or(GlError::InvalidEnum)?;
        self.set_fragment(op, |s| &mut s.fragment.logic_op);
        Ok(())
    }

    /// glPolygonOffset.
    pub fn polygon_offset(&mut self, factor: f32, units: f32) -> GlResult {
        self.outside_begin_end()?;
        self.set_fragment(factor, |s| &mut s.fragment.offset_factor);
        self.set_fragment(units, |s| &mut s.fragment.offset_units);
        Ok(())
    }

    /// glClipPlane: the equation is taken to eye space with the inverse of the current
    /// modelview (in float, as Mesa stores it).
    pub fn clip_plane(&mut self, plane: GLenum, equation: [f64; 4]) -> GlResult {
        self.outside_begin_end()?;
        let index = clip_plane_index(plane).ok_or(GlError::InvalidEnum)?;
        let eq = equation.map(|v| v as f32);
        let inv = self.state.matrices.modelview().inverse();
        // Row vector times the inverse: eye[j] = sum_i eq[i] * inv[i][j] (row i, column j).
        let cols = inv.to_cols_array_2d();
        let eye: [f32; 4] = core::array::from_fn(|j| {
            eq[0] * cols[j][0] + eq[1] * cols[j][1] + eq[2] * cols[j][2] + eq[3] * cols[j][3]
        });
        self.set_fragment(eye, |s| &mut s.fragment.clip_planes[index]);
        Ok(())
    }

    /// glGetClipPlane: the eye-space equation.
    pub fn get_clip_plane(&self, plane: GLenum) -> GlResult<[f64; 4]> {
        self.outside_begin_end()?;
        let index = clip_plane_index(plane).ok_or(GlError::InvalidEnum)?;
        Ok(self.state.fragment.clip_planes[index].map(f64::from))
    }

    /// glLineStipple: the factor is clamped to [1, 256].
    pub fn line_stipple(&mut self, factor: i32, pattern: u16) -> GlResult {
        self.outside_begin_end()?;
        self.set_fragment(factor.clamp(1, 256), |s| {
            &mut s.fragment.line_stipple_factor
        });
        self.set_fragment(pattern, |s| &mut s.fragment.line_stipple_pattern);
        Ok(())
    }

    /// glPolygonStipple with the pattern already unpacked: 32 rows of 4 bytes, first byte
    /// leftmost, most significant bit first.
    pub fn polygon_stipple(&mut self, rows: [u32; 32]) -> GlResult {
        self.outside_begin_end()?;
        self.set_fragment(rows, |s| &mut s.fragment.polygon_stipple);
        Ok(())
    }

    /// The values of this module's glGet names, or None when `pname` is not one.
    pub fn get_fragment(&self, pname: GLenum) -> Option<crate::state::get::GetValue> {
        use crate::state::get::GetValue;
        let f = &self.state.fragment;
        let int = |v: i64| Some(GetValue::int(v));
        let float = |v: f32| Some(GetValue::floats(&[f64::from(v)]));
        match pname {
            GL_FOG_MODE => int(f.fog.mode as i64),
            GL_FOG_DENSITY => float(f.fog.density),
            GL_FOG_START => float(f.fog.start),
            GL_FOG_END => float(f.fog.end),
            GL_FOG_INDEX => float(f.fog.index),
            GL_FOG_COLOR => Some(GetValue::normalized(&f.fog.color.map(f64::from))),
            GL_FOG_COORD_SRC => int(f.fog.coord_src as i64),
            GL_ALPHA_TEST_FUNC => int(f.alpha_func as i64),
            GL_ALPHA_TEST_REF => Some(GetValue::normalized(&[f64::from(f.alpha_ref)])),
            GL_BLEND_SRC | GL_BLEND_SRC_RGB => int(f.blend.src_rgb as i64),
            GL_BLEND_DST | GL_BLEND_DST_RGB => int(f.blend.dst_rgb as i64),
            GL_BLEND_SRC_ALPHA => int(f.blend.src_alpha as i64),
            GL_BLEND_DST_ALPHA => int(f.blend.dst_alpha as i64),
            GL_BLEND_EQUATION_RGB => int(f.blend.equation_rgb as i64),
            GL_BLEND_EQUATION_ALPHA => int(f.blend.equation_alpha as i64),
            GL_BLEND_COLOR => Some(GetValue::normalized(&f.blend.color.map(f64::from))),
            GL_STENCIL_FUNC => int(f.stencil.func as i64),
            GL_STENCIL_REF => int(i64::from(f.stencil.reference)),
            // As given (glGetIntegerv saturates values above 2^31 - 1, as Mesa does).
            GL_STENCIL_VALUE_MASK => int(i64::from(f.stencil.value_mask)),
            GL_STENCIL_FAIL => int(f.stencil.fail as i64),
            GL_STENCIL_PASS_DEPTH_FAIL => int(f.stencil.zfail as i64),
            GL_STENCIL_PASS_DEPTH_PASS => int(f.stencil.zpass as i64),
            GL_LOGIC_OP_MODE => int(f.logic_op as i64),
            GL_POLYGON_OFFSET_FACTOR => float(f.offset_factor),
            GL_POLYGON_OFFSET_UNITS => float(f.offset_units),
            GL_MAX_CLIP_PLANES => int(MAX_CLIP_PLANES as i64),
            GL_LINE_STIPPLE_PATTERN => int(i64::from(f.line_stipple_pattern)),
            GL_LINE_STIPPLE_REPEAT => int(i64::from(f.line_stipple_factor)),
            _ => None,
        }
    }
}
