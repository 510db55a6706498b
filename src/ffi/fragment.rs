//! The fragment-state entry points: fog, alpha test, blending, stencil, logic op, polygon
//! offset, user clip planes, line and polygon stipple. The setters are compiled into display
//! lists: each builds a [`Command`] and submits it (glPolygonStipple through
//! `Context::submit_polygon_stipple`, which keeps its pattern in the list); the queries
//! (glGetClipPlane, glGetPolygonStipple) run at once.
#![allow(non_snake_case)]

use super::convert::int_to_float;
use super::{read_params, submit, with_context, write_params};
use crate::context::{GlError, GlResult};
use crate::enums::*;
use crate::state::PixelStore;
use crate::state::display_list::Command;
use crate::types::*;

/// How many values glFog*v reads for `pname`.
fn fog_count(pname: GLenum) -> usize {
    if pname == GL_FOG_COLOR { 4 } else { 1 }
}

/// glFogf: Mesa passes `[param, 0, 0, 0]` on to glFogfv.
#[unsafe(no_mangle)]
pub extern "C" fn glFogf(pname: GLenum, param: GLfloat) {
    submit(Command::Fog(pname, [param, 0.0, 0.0, 0.0]))
}

/// glFogi.
#[unsafe(no_mangle)]
pub extern "C" fn glFogi(pname: GLenum, param: GLint) {
    submit(Command::Fog(pname, [param as f32, 0.0, 0.0, 0.0]))
}

/// glFogfv.
///
/// # Safety
/// `params` must be null or point to 4 values for GL_FOG_COLOR, 1 otherwise.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glFogfv(pname: GLenum, params: *const GLfloat) {
    with_context(|ctx| {
        // SAFETY: the caller provides the values of `pname`.
        let values: [f32; 4] =
            unsafe { read_params(params, fog_count(pname)) }.ok_or(GlError::InvalidValue)?;
        ctx.submit(Command::Fog(pname, values))
    })
}

/// glFogiv: the colour maps integers onto [-1, 1] as Mesa does; other values convert.
///
/// # Safety
/// `params` must be null or point to 4 values for GL_FOG_COLOR, 1 otherwise.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glFogiv(pname: GLenum, params: *const GLint) {
    with_context(|ctx| {
        // SAFETY: the caller provides the values of `pname`.
        let values: [i32; 4] =
            unsafe { read_params(params, fog_count(pname)) }.ok_or(GlError::InvalidValue)?;
        let floats = if pname == GL_FOG_COLOR {
            values.map(int_to_float)
        } else {
            values.map(|v| v as f32)
        };
        ctx.submit(Command::Fog(pname, floats))
    })
}

/// glAlphaFunc.
#[unsafe(no_mangle)]
pub extern "C" fn glAlphaFunc(func: GLenum, ref_: GLclampf) {
    submit(Command::AlphaFunc(func, ref_))
}

/// glBlendFunc.
#[unsafe(no_mangle)]
pub extern "C" fn glBlendFunc(sfactor: GLenum, dfactor: GLenum) {
    submit(Command::BlendFunc([sfactor, dfactor, sfactor, dfactor]))
}

/// glBlendFuncSeparate.
#[unsafe(no_mangle)]
pub extern "C" fn glBlendFuncSeparate(
    sfactorRGB: GLenum,
    dfactorRGB: GLenum,
    sfactorAlpha: GLenum,
    dfactorAlpha: GLenum,
) {
    submit(Command::BlendFunc([
        sfactorRGB,
        dfactorRGB,
        sfactorAlpha,
        dfactorAlpha,
    ]))
}

/// glBlendColor.
#[unsafe(no_mangle)]
pub extern "C" fn glBlendColor(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
    submit(Command::BlendColor([red, green, blue, alpha]))
}

/// glBlendEquation.
#[unsafe(no_mangle)]
pub extern "C" fn glBlendEquation(mode: GLenum) {
    submit(Command::BlendEquation(mode, mode))
}

/// glBlendEquationSeparate.
#[unsafe(no_mangle)]
pub extern "C" fn glBlendEquationSeparate(modeRGB: GLenum, modeAlpha: GLenum) {
    submit(Command::BlendEquation(modeRGB, modeAlpha))
}

/// glStencilFunc.
#[unsafe(no_mangle)]
pub extern "C" fn glStencilFunc(func: GLenum, ref_: GLint, mask: GLuint) {
    submit(Command::StencilFunc(func, ref_, mask))
}

/// glStencilOp.
#[unsafe(no_mangle)]
pub extern "C" fn glStencilOp(fail: GLenum, zfail: GLenum, zpass: GLenum) {
    submit(Command::StencilOp([fail, zfail, zpass]))
}

/// glLogicOp.
#[unsafe(no_mangle)]
pub extern "C" fn glLogicOp(opcode: GLenum) {
    submit(Command::LogicOp(opcode))
}

/// glPolygonOffset.
#[unsafe(no_mangle)]
pub extern "C" fn glPolygonOffset(factor: GLfloat, units: GLfloat) {
    submit(Command::PolygonOffset(factor, units))
}

/// glClipPlane.
///
/// # Safety
/// `equation` must be null or point to 4 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glClipPlane(plane: GLenum, equation: *const GLdouble) {
    with_context(|ctx| {
        // SAFETY: the caller provides 4 values.
        let eq: [f64; 4] = unsafe { read_params(equation, 4) }.ok_or(GlError::InvalidValue)?;
        ctx.submit(Command::ClipPlane(plane, eq))
    })
}

/// glGetClipPlane.
///
/// # Safety
/// `equation` must be null or have room for 4 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetClipPlane(plane: GLenum, equation: *mut GLdouble) {
    with_context(|ctx| {
        let eq = ctx.get_clip_plane(plane)?;
        // SAFETY: the caller provides room for 4 values.
        unsafe { write_params(equation, &eq) }
    })
}

/// glLineStipple.
#[unsafe(no_mangle)]
pub extern "C" fn glLineStipple(factor: GLint, pattern: GLushort) {
    submit(Command::LineStipple(factor, pattern))
}

/// Where row `row` of a 32x32 bitmap starts and at which bit offset, under `store`.
fn bitmap_row(store: &PixelStore, row: usize) -> (usize, usize) {
    let width = if store.row_length > 0 {
        store.row_length as usize
    } else {
        32
    };
    let alignment = store.alignment.max(1) as usize;
    let stride = width.div_ceil(8).div_ceil(alignment) * alignment;
    let bit = store.skip_pixels as usize;
    ((store.skip_rows as usize + row) * stride + bit / 8, bit % 8)
}

/// The bytes a 32x32 bitmap spans under `store`.
fn bitmap_size(store: &PixelStore) -> usize {
    let (start, bit) = bitmap_row(store, 31);
    start + (bit + 32).div_ceil(8)
}

/// glPolygonStipple: the 32x32 bitmap unpacked with the unpack pixel store.
///
/// # Safety
/// `mask` must be null or point to the bitmap the unpack state describes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPolygonStipple(mask: *const GLubyte) {
    with_context(|ctx| {
        ctx.outside_begin_end()?;
        if mask.is_null() {
            return Err(GlError::InvalidValue);
        }
        let store = ctx.state.unpack;
        // SAFETY: the caller provides the bitmap (GL's contract).
        let bytes = unsafe { core::slice::from_raw_parts(mask, bitmap_size(&store)) };
        let mut rows = [0u32; 32];
        for (r, row) in rows.iter_mut().enumerate() {
            let (start, bit) = bitmap_row(&store, r);
            for x in 0..32 {
                let b = bit + x;
                let byte = bytes[start + b / 8];
                let shift = if store.lsb_first { b % 8 } else { 7 - b % 8 };
                *row |= u32::from((byte >> shift) & 1) << (31 - x);
            }
        }
        ctx.submit_polygon_stipple(rows)
    })
}

/// glGetPolygonStipple: the bitmap packed with the pack pixel store.
///
/// # Safety
/// `mask` must be null or have room for the bitmap the pack state describes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetPolygonStipple(mask: *mut GLubyte) {
    with_context(|ctx| -> GlResult {
        ctx.outside_begin_end()?;
        if mask.is_null() {
            return Err(GlError::InvalidValue);
        }
        let store = ctx.state.pack;
        let rows = ctx.state.fragment.polygon_stipple;
        // SAFETY: the caller provides room for the bitmap (GL's contract).
        let bytes = unsafe { core::slice::from_raw_parts_mut(mask, bitmap_size(&store)) };
        for (r, row) in rows.iter().enumerate() {
            let (start, bit) = bitmap_row(&store, r);
            for x in 0..32 {
                let b = bit + x;
                let shift = if store.lsb_first { b % 8 } else { 7 - b % 8 };
                let byte = &mut bytes[start + b / 8];
                let on = (row >> (31 - x)) & 1 != 0;
                if on {
                    *byte |= 1 << shift;
                } else {
                    *byte &= !(1 << shift);
                }
            }
        }
        Ok(())
    })
}
