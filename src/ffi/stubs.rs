//! Every GL 1.0-1.5 entry point that fixedgl does not implement elsewhere, so that no call
//! falls through to another library under LD_PRELOAD and every legacy program links.
//!
//! Three kinds, each listed in README.md (`## Entry points that are stubs`, checked by
//! `tests/programs.rs`):
//! - **Stubs** record GL_INVALID_OPERATION and print one line to stderr naming themselves,
//!   the first time the process calls them.
//! - **Implemented** ones are exact for our context (one colour buffer, no texture, buffer or
//!   query object can exist, never in selection or feedback mode); their unsupported values
//!   behave as stubs.
//! - **Attribute calls** (legal between glBegin and glEnd) never record an error: Mesa gives
//!   none, and a legacy program that passes a texture coordinate with texturing off must
//!   draw as it does on Mesa. Texture coordinates and colour indices are ignored (no texture
//!   can be complete, and an RGBA context never uses an index); a secondary colour, fog
//!   coordinate or edge flag other than the initial one (which we keep) is ignored too, with
//!   one line to stderr.
//!
//! Generated once from Mesa's `GL/gl.h` and `GL/glext.h` prototypes, then maintained by hand.
#![allow(non_snake_case, unused_variables, clippy::too_many_arguments)]

use super::{convert, read_params, submit, with_context, with_context_value};
use crate::context::GlError;
use crate::enums::*;
use crate::state::display_list::Command;
use crate::state::vertex_attrib::Attribute;
use crate::types::*;
use core::ffi::c_long;
use core::sync::atomic::{AtomicBool, Ordering};
use std::io::Write;

/// GL 1.5's buffer offset and size types (`khronos_intptr_t` / `khronos_ssize_t`: `long`).
pub type GLintptr = c_long;
pub type GLsizeiptr = c_long;

/// Mesa's llvmpipe has 192 combined texture image units and 8 texture coordinate sets.
const MAX_TEXTURE_UNITS: GLenum = 192;
const MAX_TEXTURE_COORDS: GLenum = 8;

/// Print `fixedgl: NAME WHAT` to stderr the first time this process gets here for `warned`.
fn warn_once(name: &str, warned: &AtomicBool, what: &str) {
    if !warned.swap(true, Ordering::Relaxed) {
        // A closed stderr must not make a GL call fail or panic across the C boundary.
        let _ = writeln!(std::io::stderr(), "fixedgl: {name} {what}");
    }
}

/// What a stub does: record GL_INVALID_OPERATION on the current context (if any) and, the
/// first time this process calls `name`, print one line to stderr naming it.
fn stub(name: &str, warned: &AtomicBool) {
    warn_once(name, warned, STUB_MESSAGE);
    with_context(|_| Err(GlError::InvalidOperation));
}

/// The rest of a stub's line (README.md quotes it, tests/programs.rs checks it).
const STUB_MESSAGE: &str = "is not implemented (GL_INVALID_OPERATION)";
/// The rest of the line of an attribute call given a value we do not keep.
const IGNORED_MESSAGE: &str = "is not implemented for this value (ignored, no error)";

/// A stub with its own once-per-process flag.
macro_rules! stub {
    ($name:literal) => {{
        static WARNED: AtomicBool = AtomicBool::new(false);
        stub($name, &WARNED)
    }};
}

/// Tell Mesa's vertex-format model about an attribute call (see
/// [`Attribute`]): it can draw buffered vertices and reset the glColor3f alpha quirk.
fn attribute(attribute: Attribute, components: u8) {
    with_context(|ctx| {
        ctx.attribute_call(attribute, components);
        Ok(())
    })
}

/// An attribute call: nothing to do when it sets the initial value (which we keep); any
/// other value is ignored with a line on stderr, and no error (Mesa records none, and a
/// program checking glGetError must go on as it does on Mesa).
fn initial_or_ignored(name: &str, warned: &AtomicBool, initial: bool) {
    if !initial {
        warn_once(name, warned, IGNORED_MESSAGE);
    }
}

fn to_f32(value: f64) -> f32 {
    value as f32
}

/// Outside glBegin/glEnd, a command Mesa makes flush its buffered vertices; `result` after.
fn flushing_command(result: Result<(), GlError>) {
    with_context(|ctx| {
        ctx.outside_begin_end()?;
        ctx.flush_vertices();
        result
    })
}

/// glDrawBuffer and glReadBuffer, compiled into display lists (see
/// `Context::color_buffer`); GL_NONE is not implemented.
fn color_buffer(name: &str, warned: &AtomicBool, buffer: GLenum, command: fn(GLenum) -> Command) {
    match buffer {
        GL_NONE => stub(name, warned),
        _ => submit(command(buffer)),
    }
}

/// glActiveTexture and glClientActiveTexture: unit 0 is the one we have; the others of
/// Mesa's `units` are stubs; anything else is GL_INVALID_ENUM, as in Mesa.
fn texture_unit(name: &str, warned: &AtomicBool, texture: GLenum, units: GLenum) {
    match texture.wrapping_sub(GL_TEXTURE0) {
        0 => with_context(|ctx| ctx.outside_begin_end()),
        unit if unit < units => stub(name, warned),
        _ => with_context(|ctx| {
            ctx.outside_begin_end()?;
            Err(GlError::InvalidEnum)
        }),
    }
}

// ---- Implemented: exact for our context (their unsupported values are stubs).

/// glDrawBuffer: see [`color_buffer`].
#[unsafe(no_mangle)]
pub extern "C" fn glDrawBuffer(mode: GLenum) {
    static WARNED: AtomicBool = AtomicBool::new(false);
    color_buffer("glDrawBuffer", &WARNED, mode, Command::DrawBuffer)
}

/// glReadBuffer: see [`color_buffer`].
#[unsafe(no_mangle)]
pub extern "C" fn glReadBuffer(mode: GLenum) {
    static WARNED: AtomicBool = AtomicBool::new(false);
    color_buffer("glReadBuffer", &WARNED, mode, Command::ReadBuffer)
}

/// glRenderMode: GL_RENDER, the mode we are always in, returns 0; GL_SELECT and
/// GL_FEEDBACK are stubs.
#[unsafe(no_mangle)]
pub extern "C" fn glRenderMode(mode: GLenum) -> GLint {
    static WARNED: AtomicBool = AtomicBool::new(false);
    match mode {
        GL_RENDER => flushing_command(Ok(())),
        GL_SELECT | GL_FEEDBACK => stub("glRenderMode", &WARNED),
        _ => flushing_command(Err(GlError::InvalidEnum)),
    }
    0
}

/// glIsTexture: GL_FALSE for every name, as no texture (glBindTexture is a stub) can exist.
#[unsafe(no_mangle)]
pub extern "C" fn glIsTexture(texture: GLuint) -> GLboolean {
    with_context_value(GL_FALSE, |ctx| {
        ctx.outside_begin_end()?;
        Ok(GL_FALSE)
    })
}

/// glPassThrough: ignored outside feedback mode, which glRenderMode never enters.
#[unsafe(no_mangle)]
pub extern "C" fn glPassThrough(token: GLfloat) {
    with_context(|ctx| ctx.outside_begin_end())
}

/// glInitNames: ignored outside selection mode, which glRenderMode never enters.
#[unsafe(no_mangle)]
pub extern "C" fn glInitNames() {
    with_context(|ctx| ctx.outside_begin_end())
}

/// glLoadName: ignored outside selection mode, which glRenderMode never enters.
#[unsafe(no_mangle)]
pub extern "C" fn glLoadName(name: GLuint) {
    with_context(|ctx| ctx.outside_begin_end())
}

/// glPushName: ignored outside selection mode, which glRenderMode never enters.
#[unsafe(no_mangle)]
pub extern "C" fn glPushName(name: GLuint) {
    with_context(|ctx| ctx.outside_begin_end())
}

/// glPopName: ignored outside selection mode, which glRenderMode never enters.
#[unsafe(no_mangle)]
pub extern "C" fn glPopName() {
    with_context(|ctx| ctx.outside_begin_end())
}

/// glActiveTexture: see [`texture_unit`].
#[unsafe(no_mangle)]
pub extern "C" fn glActiveTexture(texture: GLenum) {
    static WARNED: AtomicBool = AtomicBool::new(false);
    texture_unit("glActiveTexture", &WARNED, texture, MAX_TEXTURE_UNITS)
}

/// glClientActiveTexture: see [`texture_unit`].
#[unsafe(no_mangle)]
pub extern "C" fn glClientActiveTexture(texture: GLenum) {
    static WARNED: AtomicBool = AtomicBool::new(false);
    texture_unit(
        "glClientActiveTexture",
        &WARNED,
        texture,
        MAX_TEXTURE_COORDS,
    )
}

/// glIsQuery: GL_FALSE for every name, as no query object (glBeginQuery is a stub) can exist.
#[unsafe(no_mangle)]
pub extern "C" fn glIsQuery(id: GLuint) -> GLboolean {
    with_context_value(GL_FALSE, |ctx| {
        ctx.outside_begin_end()?;
        Ok(GL_FALSE)
    })
}

/// glIsBuffer: GL_FALSE for every name, as no buffer object (glBindBuffer is a stub) can exist.
#[unsafe(no_mangle)]
pub extern "C" fn glIsBuffer(buffer: GLuint) -> GLboolean {
    with_context_value(GL_FALSE, |ctx| {
        ctx.outside_begin_end()?;
        Ok(GL_FALSE)
    })
}

// ---- Attribute calls: accepted between glBegin and glEnd, never an error (see the module doc).

/// glEdgeFlag: GL_TRUE (the initial flag, which we keep) is accepted; GL_FALSE is ignored with a warning.
#[unsafe(no_mangle)]
pub extern "C" fn glEdgeFlag(flag: GLboolean) {
    attribute(Attribute::EdgeFlag, 1);
    static WARNED: AtomicBool = AtomicBool::new(false);
    initial_or_ignored("glEdgeFlag", &WARNED, flag != GL_FALSE);
}

/// glEdgeFlagv: GL_TRUE (the initial flag, which we keep) is accepted; GL_FALSE is ignored with a warning.
///
/// # Safety
/// `flag` must be null or point to a value.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glEdgeFlagv(flag: *const GLboolean) {
    attribute(Attribute::EdgeFlag, 1);
    static WARNED: AtomicBool = AtomicBool::new(false);
    // SAFETY: the caller passes one value.
    let value = unsafe { read_params::<GLboolean, 1>(flag, 1) };
    initial_or_ignored(
        "glEdgeFlagv",
        &WARNED,
        value.is_some_and(|[f]| f != GL_FALSE),
    );
}

/// glIndexd: accepted and ignored (colour indices never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glIndexd(c: GLdouble) {
    attribute(Attribute::Index, 1);
}

/// glIndexf: accepted and ignored (colour indices never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glIndexf(c: GLfloat) {
    attribute(Attribute::Index, 1);
}

/// glIndexi: accepted and ignored (colour indices never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glIndexi(c: GLint) {
    attribute(Attribute::Index, 1);
}

/// glIndexs: accepted and ignored (colour indices never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glIndexs(c: GLshort) {
    attribute(Attribute::Index, 1);
}

/// glIndexub: accepted and ignored (colour indices never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glIndexub(c: GLubyte) {
    attribute(Attribute::Index, 1);
}

/// glIndexdv: accepted and ignored (colour indices never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glIndexdv(c: *const GLdouble) {
    attribute(Attribute::Index, 1);
}

/// glIndexfv: accepted and ignored (colour indices never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glIndexfv(c: *const GLfloat) {
    attribute(Attribute::Index, 1);
}

/// glIndexiv: accepted and ignored (colour indices never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glIndexiv(c: *const GLint) {
    attribute(Attribute::Index, 1);
}

/// glIndexsv: accepted and ignored (colour indices never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glIndexsv(c: *const GLshort) {
    attribute(Attribute::Index, 1);
}

/// glIndexubv: accepted and ignored (colour indices never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glIndexubv(c: *const GLubyte) {
    attribute(Attribute::Index, 1);
}

/// glTexCoord1d: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord1d(s: GLdouble) {
    attribute(Attribute::TexCoord(0), 1);
}

/// glTexCoord1f: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord1f(s: GLfloat) {
    attribute(Attribute::TexCoord(0), 1);
}

/// glTexCoord1i: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord1i(s: GLint) {
    attribute(Attribute::TexCoord(0), 1);
}

/// glTexCoord1s: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord1s(s: GLshort) {
    attribute(Attribute::TexCoord(0), 1);
}

/// glTexCoord2d: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord2d(s: GLdouble, t: GLdouble) {
    attribute(Attribute::TexCoord(0), 2);
}

/// glTexCoord2f: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord2f(s: GLfloat, t: GLfloat) {
    attribute(Attribute::TexCoord(0), 2);
}

/// glTexCoord2i: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord2i(s: GLint, t: GLint) {
    attribute(Attribute::TexCoord(0), 2);
}

/// glTexCoord2s: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord2s(s: GLshort, t: GLshort) {
    attribute(Attribute::TexCoord(0), 2);
}

/// glTexCoord3d: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord3d(s: GLdouble, t: GLdouble, r: GLdouble) {
    attribute(Attribute::TexCoord(0), 3);
}

/// glTexCoord3f: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord3f(s: GLfloat, t: GLfloat, r: GLfloat) {
    attribute(Attribute::TexCoord(0), 3);
}

/// glTexCoord3i: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord3i(s: GLint, t: GLint, r: GLint) {
    attribute(Attribute::TexCoord(0), 3);
}

/// glTexCoord3s: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord3s(s: GLshort, t: GLshort, r: GLshort) {
    attribute(Attribute::TexCoord(0), 3);
}

/// glTexCoord4d: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord4d(s: GLdouble, t: GLdouble, r: GLdouble, q: GLdouble) {
    attribute(Attribute::TexCoord(0), 4);
}

/// glTexCoord4f: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord4f(s: GLfloat, t: GLfloat, r: GLfloat, q: GLfloat) {
    attribute(Attribute::TexCoord(0), 4);
}

/// glTexCoord4i: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord4i(s: GLint, t: GLint, r: GLint, q: GLint) {
    attribute(Attribute::TexCoord(0), 4);
}

/// glTexCoord4s: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord4s(s: GLshort, t: GLshort, r: GLshort, q: GLshort) {
    attribute(Attribute::TexCoord(0), 4);
}

/// glTexCoord1dv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord1dv(v: *const GLdouble) {
    attribute(Attribute::TexCoord(0), 1);
}

/// glTexCoord1fv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord1fv(v: *const GLfloat) {
    attribute(Attribute::TexCoord(0), 1);
}

/// glTexCoord1iv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord1iv(v: *const GLint) {
    attribute(Attribute::TexCoord(0), 1);
}

/// glTexCoord1sv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord1sv(v: *const GLshort) {
    attribute(Attribute::TexCoord(0), 1);
}

/// glTexCoord2dv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord2dv(v: *const GLdouble) {
    attribute(Attribute::TexCoord(0), 2);
}

/// glTexCoord2fv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord2fv(v: *const GLfloat) {
    attribute(Attribute::TexCoord(0), 2);
}

/// glTexCoord2iv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord2iv(v: *const GLint) {
    attribute(Attribute::TexCoord(0), 2);
}

/// glTexCoord2sv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord2sv(v: *const GLshort) {
    attribute(Attribute::TexCoord(0), 2);
}

/// glTexCoord3dv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord3dv(v: *const GLdouble) {
    attribute(Attribute::TexCoord(0), 3);
}

/// glTexCoord3fv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord3fv(v: *const GLfloat) {
    attribute(Attribute::TexCoord(0), 3);
}

/// glTexCoord3iv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord3iv(v: *const GLint) {
    attribute(Attribute::TexCoord(0), 3);
}

/// glTexCoord3sv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord3sv(v: *const GLshort) {
    attribute(Attribute::TexCoord(0), 3);
}

/// glTexCoord4dv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord4dv(v: *const GLdouble) {
    attribute(Attribute::TexCoord(0), 4);
}

/// glTexCoord4fv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord4fv(v: *const GLfloat) {
    attribute(Attribute::TexCoord(0), 4);
}

/// glTexCoord4iv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord4iv(v: *const GLint) {
    attribute(Attribute::TexCoord(0), 4);
}

/// glTexCoord4sv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord4sv(v: *const GLshort) {
    attribute(Attribute::TexCoord(0), 4);
}

/// glMultiTexCoord1d: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1d(target: GLenum, s: GLdouble) {
    attribute(Attribute::multi_tex_coord(target), 1);
}

/// glMultiTexCoord1dv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1dv(target: GLenum, v: *const GLdouble) {
    attribute(Attribute::multi_tex_coord(target), 1);
}

/// glMultiTexCoord1f: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1f(target: GLenum, s: GLfloat) {
    attribute(Attribute::multi_tex_coord(target), 1);
}

/// glMultiTexCoord1fv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1fv(target: GLenum, v: *const GLfloat) {
    attribute(Attribute::multi_tex_coord(target), 1);
}

/// glMultiTexCoord1i: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1i(target: GLenum, s: GLint) {
    attribute(Attribute::multi_tex_coord(target), 1);
}

/// glMultiTexCoord1iv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1iv(target: GLenum, v: *const GLint) {
    attribute(Attribute::multi_tex_coord(target), 1);
}

/// glMultiTexCoord1s: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1s(target: GLenum, s: GLshort) {
    attribute(Attribute::multi_tex_coord(target), 1);
}

/// glMultiTexCoord1sv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1sv(target: GLenum, v: *const GLshort) {
    attribute(Attribute::multi_tex_coord(target), 1);
}

/// glMultiTexCoord2d: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2d(target: GLenum, s: GLdouble, t: GLdouble) {
    attribute(Attribute::multi_tex_coord(target), 2);
}

/// glMultiTexCoord2dv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2dv(target: GLenum, v: *const GLdouble) {
    attribute(Attribute::multi_tex_coord(target), 2);
}

/// glMultiTexCoord2f: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2f(target: GLenum, s: GLfloat, t: GLfloat) {
    attribute(Attribute::multi_tex_coord(target), 2);
}

/// glMultiTexCoord2fv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2fv(target: GLenum, v: *const GLfloat) {
    attribute(Attribute::multi_tex_coord(target), 2);
}

/// glMultiTexCoord2i: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2i(target: GLenum, s: GLint, t: GLint) {
    attribute(Attribute::multi_tex_coord(target), 2);
}

/// glMultiTexCoord2iv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2iv(target: GLenum, v: *const GLint) {
    attribute(Attribute::multi_tex_coord(target), 2);
}

/// glMultiTexCoord2s: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2s(target: GLenum, s: GLshort, t: GLshort) {
    attribute(Attribute::multi_tex_coord(target), 2);
}

/// glMultiTexCoord2sv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2sv(target: GLenum, v: *const GLshort) {
    attribute(Attribute::multi_tex_coord(target), 2);
}

/// glMultiTexCoord3d: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3d(target: GLenum, s: GLdouble, t: GLdouble, r: GLdouble) {
    attribute(Attribute::multi_tex_coord(target), 3);
}

/// glMultiTexCoord3dv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3dv(target: GLenum, v: *const GLdouble) {
    attribute(Attribute::multi_tex_coord(target), 3);
}

/// glMultiTexCoord3f: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3f(target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat) {
    attribute(Attribute::multi_tex_coord(target), 3);
}

/// glMultiTexCoord3fv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3fv(target: GLenum, v: *const GLfloat) {
    attribute(Attribute::multi_tex_coord(target), 3);
}

/// glMultiTexCoord3i: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3i(target: GLenum, s: GLint, t: GLint, r: GLint) {
    attribute(Attribute::multi_tex_coord(target), 3);
}

/// glMultiTexCoord3iv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3iv(target: GLenum, v: *const GLint) {
    attribute(Attribute::multi_tex_coord(target), 3);
}

/// glMultiTexCoord3s: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3s(target: GLenum, s: GLshort, t: GLshort, r: GLshort) {
    attribute(Attribute::multi_tex_coord(target), 3);
}

/// glMultiTexCoord3sv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3sv(target: GLenum, v: *const GLshort) {
    attribute(Attribute::multi_tex_coord(target), 3);
}

/// glMultiTexCoord4d: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4d(
    target: GLenum,
    s: GLdouble,
    t: GLdouble,
    r: GLdouble,
    q: GLdouble,
) {
    attribute(Attribute::multi_tex_coord(target), 4);
}

/// glMultiTexCoord4dv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4dv(target: GLenum, v: *const GLdouble) {
    attribute(Attribute::multi_tex_coord(target), 4);
}

/// glMultiTexCoord4f: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4f(
    target: GLenum,
    s: GLfloat,
    t: GLfloat,
    r: GLfloat,
    q: GLfloat,
) {
    attribute(Attribute::multi_tex_coord(target), 4);
}

/// glMultiTexCoord4fv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4fv(target: GLenum, v: *const GLfloat) {
    attribute(Attribute::multi_tex_coord(target), 4);
}

/// glMultiTexCoord4i: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4i(target: GLenum, s: GLint, t: GLint, r: GLint, q: GLint) {
    attribute(Attribute::multi_tex_coord(target), 4);
}

/// glMultiTexCoord4iv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4iv(target: GLenum, v: *const GLint) {
    attribute(Attribute::multi_tex_coord(target), 4);
}

/// glMultiTexCoord4s: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4s(
    target: GLenum,
    s: GLshort,
    t: GLshort,
    r: GLshort,
    q: GLshort,
) {
    attribute(Attribute::multi_tex_coord(target), 4);
}

/// glMultiTexCoord4sv: accepted and ignored (texture coordinates never reach a pixel here).
#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4sv(target: GLenum, v: *const GLshort) {
    attribute(Attribute::multi_tex_coord(target), 4);
}

/// glFogCoordf: 0 (the initial fog coordinate, which we keep) is accepted; any other value is ignored with a warning.
#[unsafe(no_mangle)]
pub extern "C" fn glFogCoordf(coord: GLfloat) {
    attribute(Attribute::FogCoord, 1);
    static WARNED: AtomicBool = AtomicBool::new(false);
    initial_or_ignored("glFogCoordf", &WARNED, coord == 0.0);
}

/// glFogCoordfv: 0 (the initial fog coordinate, which we keep) is accepted; any other value is ignored with a warning.
///
/// # Safety
/// `coord` must be null or point to a value.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glFogCoordfv(coord: *const GLfloat) {
    attribute(Attribute::FogCoord, 1);
    static WARNED: AtomicBool = AtomicBool::new(false);
    // SAFETY: the caller passes one value.
    let value = unsafe { read_params::<GLfloat, 1>(coord, 1) };
    initial_or_ignored("glFogCoordfv", &WARNED, value == Some([0.0]));
}

/// glFogCoordd: 0 (the initial fog coordinate, which we keep) is accepted; any other value is ignored with a warning.
#[unsafe(no_mangle)]
pub extern "C" fn glFogCoordd(coord: GLdouble) {
    attribute(Attribute::FogCoord, 1);
    static WARNED: AtomicBool = AtomicBool::new(false);
    initial_or_ignored("glFogCoordd", &WARNED, coord == 0.0);
}

/// glFogCoorddv: 0 (the initial fog coordinate, which we keep) is accepted; any other value is ignored with a warning.
///
/// # Safety
/// `coord` must be null or point to a value.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glFogCoorddv(coord: *const GLdouble) {
    attribute(Attribute::FogCoord, 1);
    static WARNED: AtomicBool = AtomicBool::new(false);
    // SAFETY: the caller passes one value.
    let value = unsafe { read_params::<GLdouble, 1>(coord, 1) };
    initial_or_ignored("glFogCoorddv", &WARNED, value == Some([0.0]));
}

/// glSecondaryColor3b: black (the initial value, which we keep) is accepted; any other colour is ignored with a warning.
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3b(red: GLbyte, green: GLbyte, blue: GLbyte) {
    attribute(Attribute::SecondaryColor, 3);
    static WARNED: AtomicBool = AtomicBool::new(false);
    initial_or_ignored(
        "glSecondaryColor3b",
        &WARNED,
        [red, green, blue].map(convert::byte_to_float) == [0.0; 3],
    );
}

/// glSecondaryColor3bv: black (the initial value, which we keep) is accepted; any other colour is ignored with a warning.
///
/// # Safety
/// `v` must be null or point to 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3bv(v: *const GLbyte) {
    attribute(Attribute::SecondaryColor, 3);
    static WARNED: AtomicBool = AtomicBool::new(false);
    // SAFETY: the caller passes 3 values.
    let rgb = unsafe { read_params::<GLbyte, 3>(v, 3) };
    initial_or_ignored(
        "glSecondaryColor3bv",
        &WARNED,
        rgb.map(|c| c.map(convert::byte_to_float)) == Some([0.0; 3]),
    );
}

/// glSecondaryColor3d: black (the initial value, which we keep) is accepted; any other colour is ignored with a warning.
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3d(red: GLdouble, green: GLdouble, blue: GLdouble) {
    attribute(Attribute::SecondaryColor, 3);
    static WARNED: AtomicBool = AtomicBool::new(false);
    initial_or_ignored(
        "glSecondaryColor3d",
        &WARNED,
        [red, green, blue].map(to_f32) == [0.0; 3],
    );
}

/// glSecondaryColor3dv: black (the initial value, which we keep) is accepted; any other colour is ignored with a warning.
///
/// # Safety
/// `v` must be null or point to 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3dv(v: *const GLdouble) {
    attribute(Attribute::SecondaryColor, 3);
    static WARNED: AtomicBool = AtomicBool::new(false);
    // SAFETY: the caller passes 3 values.
    let rgb = unsafe { read_params::<GLdouble, 3>(v, 3) };
    initial_or_ignored(
        "glSecondaryColor3dv",
        &WARNED,
        rgb.map(|c| c.map(to_f32)) == Some([0.0; 3]),
    );
}

/// glSecondaryColor3f: black (the initial value, which we keep) is accepted; any other colour is ignored with a warning.
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3f(red: GLfloat, green: GLfloat, blue: GLfloat) {
    attribute(Attribute::SecondaryColor, 3);
    static WARNED: AtomicBool = AtomicBool::new(false);
    initial_or_ignored(
        "glSecondaryColor3f",
        &WARNED,
        [red, green, blue].map(f32::from) == [0.0; 3],
    );
}

/// glSecondaryColor3fv: black (the initial value, which we keep) is accepted; any other colour is ignored with a warning.
///
/// # Safety
/// `v` must be null or point to 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3fv(v: *const GLfloat) {
    attribute(Attribute::SecondaryColor, 3);
    static WARNED: AtomicBool = AtomicBool::new(false);
    // SAFETY: the caller passes 3 values.
    let rgb = unsafe { read_params::<GLfloat, 3>(v, 3) };
    initial_or_ignored(
        "glSecondaryColor3fv",
        &WARNED,
        rgb.map(|c| c.map(f32::from)) == Some([0.0; 3]),
    );
}

/// glSecondaryColor3i: black (the initial value, which we keep) is accepted; any other colour is ignored with a warning.
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3i(red: GLint, green: GLint, blue: GLint) {
    attribute(Attribute::SecondaryColor, 3);
    static WARNED: AtomicBool = AtomicBool::new(false);
    initial_or_ignored(
        "glSecondaryColor3i",
        &WARNED,
        [red, green, blue].map(convert::int_to_float) == [0.0; 3],
    );
}

/// glSecondaryColor3iv: black (the initial value, which we keep) is accepted; any other colour is ignored with a warning.
///
/// # Safety
/// `v` must be null or point to 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3iv(v: *const GLint) {
    attribute(Attribute::SecondaryColor, 3);
    static WARNED: AtomicBool = AtomicBool::new(false);
    // SAFETY: the caller passes 3 values.
    let rgb = unsafe { read_params::<GLint, 3>(v, 3) };
    initial_or_ignored(
        "glSecondaryColor3iv",
        &WARNED,
        rgb.map(|c| c.map(convert::int_to_float)) == Some([0.0; 3]),
    );
}

/// glSecondaryColor3s: black (the initial value, which we keep) is accepted; any other colour is ignored with a warning.
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3s(red: GLshort, green: GLshort, blue: GLshort) {
    attribute(Attribute::SecondaryColor, 3);
    static WARNED: AtomicBool = AtomicBool::new(false);
    initial_or_ignored(
        "glSecondaryColor3s",
        &WARNED,
        [red, green, blue].map(convert::short_to_float) == [0.0; 3],
    );
}

/// glSecondaryColor3sv: black (the initial value, which we keep) is accepted; any other colour is ignored with a warning.
///
/// # Safety
/// `v` must be null or point to 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3sv(v: *const GLshort) {
    attribute(Attribute::SecondaryColor, 3);
    static WARNED: AtomicBool = AtomicBool::new(false);
    // SAFETY: the caller passes 3 values.
    let rgb = unsafe { read_params::<GLshort, 3>(v, 3) };
    initial_or_ignored(
        "glSecondaryColor3sv",
        &WARNED,
        rgb.map(|c| c.map(convert::short_to_float)) == Some([0.0; 3]),
    );
}

/// glSecondaryColor3ub: black (the initial value, which we keep) is accepted; any other colour is ignored with a warning.
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3ub(red: GLubyte, green: GLubyte, blue: GLubyte) {
    attribute(Attribute::SecondaryColor, 3);
    static WARNED: AtomicBool = AtomicBool::new(false);
    initial_or_ignored(
        "glSecondaryColor3ub",
        &WARNED,
        [red, green, blue].map(convert::ubyte_to_float) == [0.0; 3],
    );
}

/// glSecondaryColor3ubv: black (the initial value, which we keep) is accepted; any other colour is ignored with a warning.
///
/// # Safety
/// `v` must be null or point to 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3ubv(v: *const GLubyte) {
    attribute(Attribute::SecondaryColor, 3);
    static WARNED: AtomicBool = AtomicBool::new(false);
    // SAFETY: the caller passes 3 values.
    let rgb = unsafe { read_params::<GLubyte, 3>(v, 3) };
    initial_or_ignored(
        "glSecondaryColor3ubv",
        &WARNED,
        rgb.map(|c| c.map(convert::ubyte_to_float)) == Some([0.0; 3]),
    );
}

/// glSecondaryColor3ui: black (the initial value, which we keep) is accepted; any other colour is ignored with a warning.
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3ui(red: GLuint, green: GLuint, blue: GLuint) {
    attribute(Attribute::SecondaryColor, 3);
    static WARNED: AtomicBool = AtomicBool::new(false);
    initial_or_ignored(
        "glSecondaryColor3ui",
        &WARNED,
        [red, green, blue].map(convert::uint_to_float) == [0.0; 3],
    );
}

/// glSecondaryColor3uiv: black (the initial value, which we keep) is accepted; any other colour is ignored with a warning.
///
/// # Safety
/// `v` must be null or point to 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3uiv(v: *const GLuint) {
    attribute(Attribute::SecondaryColor, 3);
    static WARNED: AtomicBool = AtomicBool::new(false);
    // SAFETY: the caller passes 3 values.
    let rgb = unsafe { read_params::<GLuint, 3>(v, 3) };
    initial_or_ignored(
        "glSecondaryColor3uiv",
        &WARNED,
        rgb.map(|c| c.map(convert::uint_to_float)) == Some([0.0; 3]),
    );
}

/// glSecondaryColor3us: black (the initial value, which we keep) is accepted; any other colour is ignored with a warning.
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3us(red: GLushort, green: GLushort, blue: GLushort) {
    attribute(Attribute::SecondaryColor, 3);
    static WARNED: AtomicBool = AtomicBool::new(false);
    initial_or_ignored(
        "glSecondaryColor3us",
        &WARNED,
        [red, green, blue].map(convert::ushort_to_float) == [0.0; 3],
    );
}

/// glSecondaryColor3usv: black (the initial value, which we keep) is accepted; any other colour is ignored with a warning.
///
/// # Safety
/// `v` must be null or point to 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3usv(v: *const GLushort) {
    attribute(Attribute::SecondaryColor, 3);
    static WARNED: AtomicBool = AtomicBool::new(false);
    // SAFETY: the caller passes 3 values.
    let rgb = unsafe { read_params::<GLushort, 3>(v, 3) };
    initial_or_ignored(
        "glSecondaryColor3usv",
        &WARNED,
        rgb.map(|c| c.map(convert::ushort_to_float)) == Some([0.0; 3]),
    );
}

// ---- Stubs: GL_INVALID_OPERATION and one line to stderr, once per process per function.

#[unsafe(no_mangle)]
pub extern "C" fn glClearIndex(c: GLfloat) {
    stub!("glClearIndex");
}

#[unsafe(no_mangle)]
pub extern "C" fn glIndexMask(mask: GLuint) {
    stub!("glIndexMask");
}

#[unsafe(no_mangle)]
pub extern "C" fn glClearAccum(red: GLfloat, green: GLfloat, blue: GLfloat, alpha: GLfloat) {
    stub!("glClearAccum");
}

#[unsafe(no_mangle)]
pub extern "C" fn glFogCoordPointer(type_: GLenum, stride: GLsizei, pointer: *const GLvoid) {
    stub!("glFogCoordPointer");
}

#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColorPointer(
    size: GLint,
    type_: GLenum,
    stride: GLsizei,
    pointer: *const GLvoid,
) {
    stub!("glSecondaryColorPointer");
}

#[unsafe(no_mangle)]
pub extern "C" fn glAccum(op: GLenum, value: GLfloat) {
    stub!("glAccum");
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos2d(x: GLdouble, y: GLdouble) {
    stub!("glRasterPos2d");
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos2f(x: GLfloat, y: GLfloat) {
    stub!("glRasterPos2f");
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos2i(x: GLint, y: GLint) {
    stub!("glRasterPos2i");
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos2s(x: GLshort, y: GLshort) {
    stub!("glRasterPos2s");
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    stub!("glRasterPos3d");
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    stub!("glRasterPos3f");
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos3i(x: GLint, y: GLint, z: GLint) {
    stub!("glRasterPos3i");
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos3s(x: GLshort, y: GLshort, z: GLshort) {
    stub!("glRasterPos3s");
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) {
    stub!("glRasterPos4d");
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
    stub!("glRasterPos4f");
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos4i(x: GLint, y: GLint, z: GLint, w: GLint) {
    stub!("glRasterPos4i");
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) {
    stub!("glRasterPos4s");
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos2dv(v: *const GLdouble) {
    stub!("glRasterPos2dv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos2fv(v: *const GLfloat) {
    stub!("glRasterPos2fv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos2iv(v: *const GLint) {
    stub!("glRasterPos2iv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos2sv(v: *const GLshort) {
    stub!("glRasterPos2sv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos3dv(v: *const GLdouble) {
    stub!("glRasterPos3dv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos3fv(v: *const GLfloat) {
    stub!("glRasterPos3fv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos3iv(v: *const GLint) {
    stub!("glRasterPos3iv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos3sv(v: *const GLshort) {
    stub!("glRasterPos3sv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos4dv(v: *const GLdouble) {
    stub!("glRasterPos4dv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos4fv(v: *const GLfloat) {
    stub!("glRasterPos4fv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos4iv(v: *const GLint) {
    stub!("glRasterPos4iv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos4sv(v: *const GLshort) {
    stub!("glRasterPos4sv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glPixelZoom(xfactor: GLfloat, yfactor: GLfloat) {
    stub!("glPixelZoom");
}

#[unsafe(no_mangle)]
pub extern "C" fn glPixelTransferf(pname: GLenum, param: GLfloat) {
    stub!("glPixelTransferf");
}

#[unsafe(no_mangle)]
pub extern "C" fn glPixelTransferi(pname: GLenum, param: GLint) {
    stub!("glPixelTransferi");
}

#[unsafe(no_mangle)]
pub extern "C" fn glPixelMapfv(map: GLenum, mapsize: GLsizei, values: *const GLfloat) {
    stub!("glPixelMapfv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glPixelMapuiv(map: GLenum, mapsize: GLsizei, values: *const GLuint) {
    stub!("glPixelMapuiv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glPixelMapusv(map: GLenum, mapsize: GLsizei, values: *const GLushort) {
    stub!("glPixelMapusv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetPixelMapfv(map: GLenum, values: *mut GLfloat) {
    stub!("glGetPixelMapfv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetPixelMapuiv(map: GLenum, values: *mut GLuint) {
    stub!("glGetPixelMapuiv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetPixelMapusv(map: GLenum, values: *mut GLushort) {
    stub!("glGetPixelMapusv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glBitmap(
    width: GLsizei,
    height: GLsizei,
    xorig: GLfloat,
    yorig: GLfloat,
    xmove: GLfloat,
    ymove: GLfloat,
    bitmap: *const GLubyte,
) {
    stub!("glBitmap");
}

#[unsafe(no_mangle)]
pub extern "C" fn glDrawPixels(
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    stub!("glDrawPixels");
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyPixels(x: GLint, y: GLint, width: GLsizei, height: GLsizei, type_: GLenum) {
    stub!("glCopyPixels");
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexGend(coord: GLenum, pname: GLenum, param: GLdouble) {
    stub!("glTexGend");
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexGenf(coord: GLenum, pname: GLenum, param: GLfloat) {
    stub!("glTexGenf");
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexGeni(coord: GLenum, pname: GLenum, param: GLint) {
    stub!("glTexGeni");
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexGendv(coord: GLenum, pname: GLenum, params: *const GLdouble) {
    stub!("glTexGendv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexGenfv(coord: GLenum, pname: GLenum, params: *const GLfloat) {
    stub!("glTexGenfv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexGeniv(coord: GLenum, pname: GLenum, params: *const GLint) {
    stub!("glTexGeniv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetTexGendv(coord: GLenum, pname: GLenum, params: *mut GLdouble) {
    stub!("glGetTexGendv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetTexGenfv(coord: GLenum, pname: GLenum, params: *mut GLfloat) {
    stub!("glGetTexGenfv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetTexGeniv(coord: GLenum, pname: GLenum, params: *mut GLint) {
    stub!("glGetTexGeniv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexEnvf(target: GLenum, pname: GLenum, param: GLfloat) {
    stub!("glTexEnvf");
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexEnvi(target: GLenum, pname: GLenum, param: GLint) {
    stub!("glTexEnvi");
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexEnvfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    stub!("glTexEnvfv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexEnviv(target: GLenum, pname: GLenum, params: *const GLint) {
    stub!("glTexEnviv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetTexEnvfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    stub!("glGetTexEnvfv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetTexEnviv(target: GLenum, pname: GLenum, params: *mut GLint) {
    stub!("glGetTexEnviv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexParameterf(target: GLenum, pname: GLenum, param: GLfloat) {
    stub!("glTexParameterf");
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexParameteri(target: GLenum, pname: GLenum, param: GLint) {
    stub!("glTexParameteri");
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexParameterfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    stub!("glTexParameterfv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexParameteriv(target: GLenum, pname: GLenum, params: *const GLint) {
    stub!("glTexParameteriv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetTexParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    stub!("glGetTexParameterfv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetTexParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    stub!("glGetTexParameteriv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetTexLevelParameterfv(
    target: GLenum,
    level: GLint,
    pname: GLenum,
    params: *mut GLfloat,
) {
    stub!("glGetTexLevelParameterfv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetTexLevelParameteriv(
    target: GLenum,
    level: GLint,
    pname: GLenum,
    params: *mut GLint,
) {
    stub!("glGetTexLevelParameteriv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexImage1D(
    target: GLenum,
    level: GLint,
    internalFormat: GLint,
    width: GLsizei,
    border: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    stub!("glTexImage1D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexImage2D(
    target: GLenum,
    level: GLint,
    internalFormat: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    stub!("glTexImage2D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetTexImage(
    target: GLenum,
    level: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *mut GLvoid,
) {
    stub!("glGetTexImage");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGenTextures(n: GLsizei, textures: *mut GLuint) {
    stub!("glGenTextures");
}

#[unsafe(no_mangle)]
pub extern "C" fn glDeleteTextures(n: GLsizei, textures: *const GLuint) {
    stub!("glDeleteTextures");
}

#[unsafe(no_mangle)]
pub extern "C" fn glBindTexture(target: GLenum, texture: GLuint) {
    stub!("glBindTexture");
}

#[unsafe(no_mangle)]
pub extern "C" fn glPrioritizeTextures(
    n: GLsizei,
    textures: *const GLuint,
    priorities: *const GLclampf,
) {
    stub!("glPrioritizeTextures");
}

#[unsafe(no_mangle)]
pub extern "C" fn glAreTexturesResident(
    n: GLsizei,
    textures: *const GLuint,
    residences: *mut GLboolean,
) -> GLboolean {
    stub!("glAreTexturesResident");
    GL_FALSE
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    width: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    stub!("glTexSubImage1D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    stub!("glTexSubImage2D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyTexImage1D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    border: GLint,
) {
    stub!("glCopyTexImage1D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyTexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
) {
    stub!("glCopyTexImage2D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
) {
    stub!("glCopyTexSubImage1D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    stub!("glCopyTexSubImage2D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glMap1d(
    target: GLenum,
    u1: GLdouble,
    u2: GLdouble,
    stride: GLint,
    order: GLint,
    points: *const GLdouble,
) {
    stub!("glMap1d");
}

#[unsafe(no_mangle)]
pub extern "C" fn glMap1f(
    target: GLenum,
    u1: GLfloat,
    u2: GLfloat,
    stride: GLint,
    order: GLint,
    points: *const GLfloat,
) {
    stub!("glMap1f");
}

#[unsafe(no_mangle)]
pub extern "C" fn glMap2d(
    target: GLenum,
    u1: GLdouble,
    u2: GLdouble,
    ustride: GLint,
    uorder: GLint,
    v1: GLdouble,
    v2: GLdouble,
    vstride: GLint,
    vorder: GLint,
    points: *const GLdouble,
) {
    stub!("glMap2d");
}

#[unsafe(no_mangle)]
pub extern "C" fn glMap2f(
    target: GLenum,
    u1: GLfloat,
    u2: GLfloat,
    ustride: GLint,
    uorder: GLint,
    v1: GLfloat,
    v2: GLfloat,
    vstride: GLint,
    vorder: GLint,
    points: *const GLfloat,
) {
    stub!("glMap2f");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetMapdv(target: GLenum, query: GLenum, v: *mut GLdouble) {
    stub!("glGetMapdv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetMapfv(target: GLenum, query: GLenum, v: *mut GLfloat) {
    stub!("glGetMapfv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetMapiv(target: GLenum, query: GLenum, v: *mut GLint) {
    stub!("glGetMapiv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord1d(u: GLdouble) {
    stub!("glEvalCoord1d");
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord1f(u: GLfloat) {
    stub!("glEvalCoord1f");
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord1dv(u: *const GLdouble) {
    stub!("glEvalCoord1dv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord1fv(u: *const GLfloat) {
    stub!("glEvalCoord1fv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord2d(u: GLdouble, v: GLdouble) {
    stub!("glEvalCoord2d");
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord2f(u: GLfloat, v: GLfloat) {
    stub!("glEvalCoord2f");
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord2dv(u: *const GLdouble) {
    stub!("glEvalCoord2dv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord2fv(u: *const GLfloat) {
    stub!("glEvalCoord2fv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glMapGrid1d(un: GLint, u1: GLdouble, u2: GLdouble) {
    stub!("glMapGrid1d");
}

#[unsafe(no_mangle)]
pub extern "C" fn glMapGrid1f(un: GLint, u1: GLfloat, u2: GLfloat) {
    stub!("glMapGrid1f");
}

#[unsafe(no_mangle)]
pub extern "C" fn glMapGrid2d(
    un: GLint,
    u1: GLdouble,
    u2: GLdouble,
    vn: GLint,
    v1: GLdouble,
    v2: GLdouble,
) {
    stub!("glMapGrid2d");
}

#[unsafe(no_mangle)]
pub extern "C" fn glMapGrid2f(
    un: GLint,
    u1: GLfloat,
    u2: GLfloat,
    vn: GLint,
    v1: GLfloat,
    v2: GLfloat,
) {
    stub!("glMapGrid2f");
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalPoint1(i: GLint) {
    stub!("glEvalPoint1");
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalPoint2(i: GLint, j: GLint) {
    stub!("glEvalPoint2");
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalMesh1(mode: GLenum, i1: GLint, i2: GLint) {
    stub!("glEvalMesh1");
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalMesh2(mode: GLenum, i1: GLint, i2: GLint, j1: GLint, j2: GLint) {
    stub!("glEvalMesh2");
}

#[unsafe(no_mangle)]
pub extern "C" fn glFeedbackBuffer(size: GLsizei, type_: GLenum, buffer: *mut GLfloat) {
    stub!("glFeedbackBuffer");
}

#[unsafe(no_mangle)]
pub extern "C" fn glSelectBuffer(size: GLsizei, buffer: *mut GLuint) {
    stub!("glSelectBuffer");
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexImage3D(
    target: GLenum,
    level: GLint,
    internalFormat: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    border: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    stub!("glTexImage3D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    stub!("glTexSubImage3D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyTexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    stub!("glCopyTexSubImage3D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorTable(
    target: GLenum,
    internalformat: GLenum,
    width: GLsizei,
    format: GLenum,
    type_: GLenum,
    table: *const GLvoid,
) {
    stub!("glColorTable");
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorSubTable(
    target: GLenum,
    start: GLsizei,
    count: GLsizei,
    format: GLenum,
    type_: GLenum,
    data: *const GLvoid,
) {
    stub!("glColorSubTable");
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorTableParameteriv(target: GLenum, pname: GLenum, params: *const GLint) {
    stub!("glColorTableParameteriv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorTableParameterfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    stub!("glColorTableParameterfv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyColorSubTable(
    target: GLenum,
    start: GLsizei,
    x: GLint,
    y: GLint,
    width: GLsizei,
) {
    stub!("glCopyColorSubTable");
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyColorTable(
    target: GLenum,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
) {
    stub!("glCopyColorTable");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetColorTable(
    target: GLenum,
    format: GLenum,
    type_: GLenum,
    table: *mut GLvoid,
) {
    stub!("glGetColorTable");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetColorTableParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    stub!("glGetColorTableParameterfv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetColorTableParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    stub!("glGetColorTableParameteriv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glHistogram(
    target: GLenum,
    width: GLsizei,
    internalformat: GLenum,
    sink: GLboolean,
) {
    stub!("glHistogram");
}

#[unsafe(no_mangle)]
pub extern "C" fn glResetHistogram(target: GLenum) {
    stub!("glResetHistogram");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetHistogram(
    target: GLenum,
    reset: GLboolean,
    format: GLenum,
    type_: GLenum,
    values: *mut GLvoid,
) {
    stub!("glGetHistogram");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetHistogramParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    stub!("glGetHistogramParameterfv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetHistogramParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    stub!("glGetHistogramParameteriv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glMinmax(target: GLenum, internalformat: GLenum, sink: GLboolean) {
    stub!("glMinmax");
}

#[unsafe(no_mangle)]
pub extern "C" fn glResetMinmax(target: GLenum) {
    stub!("glResetMinmax");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetMinmax(
    target: GLenum,
    reset: GLboolean,
    format: GLenum,
    types: GLenum,
    values: *mut GLvoid,
) {
    stub!("glGetMinmax");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetMinmaxParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    stub!("glGetMinmaxParameterfv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetMinmaxParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    stub!("glGetMinmaxParameteriv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glConvolutionFilter1D(
    target: GLenum,
    internalformat: GLenum,
    width: GLsizei,
    format: GLenum,
    type_: GLenum,
    image: *const GLvoid,
) {
    stub!("glConvolutionFilter1D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glConvolutionFilter2D(
    target: GLenum,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    image: *const GLvoid,
) {
    stub!("glConvolutionFilter2D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glConvolutionParameterf(target: GLenum, pname: GLenum, params: GLfloat) {
    stub!("glConvolutionParameterf");
}

#[unsafe(no_mangle)]
pub extern "C" fn glConvolutionParameterfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    stub!("glConvolutionParameterfv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glConvolutionParameteri(target: GLenum, pname: GLenum, params: GLint) {
    stub!("glConvolutionParameteri");
}

#[unsafe(no_mangle)]
pub extern "C" fn glConvolutionParameteriv(target: GLenum, pname: GLenum, params: *const GLint) {
    stub!("glConvolutionParameteriv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyConvolutionFilter1D(
    target: GLenum,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
) {
    stub!("glCopyConvolutionFilter1D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyConvolutionFilter2D(
    target: GLenum,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    stub!("glCopyConvolutionFilter2D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetConvolutionFilter(
    target: GLenum,
    format: GLenum,
    type_: GLenum,
    image: *mut GLvoid,
) {
    stub!("glGetConvolutionFilter");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetConvolutionParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    stub!("glGetConvolutionParameterfv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetConvolutionParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    stub!("glGetConvolutionParameteriv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glSeparableFilter2D(
    target: GLenum,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    row: *const GLvoid,
    column: *const GLvoid,
) {
    stub!("glSeparableFilter2D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetSeparableFilter(
    target: GLenum,
    format: GLenum,
    type_: GLenum,
    row: *mut GLvoid,
    column: *mut GLvoid,
    span: *mut GLvoid,
) {
    stub!("glGetSeparableFilter");
}

#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexImage1D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    width: GLsizei,
    border: GLint,
    imageSize: GLsizei,
    data: *const GLvoid,
) {
    stub!("glCompressedTexImage1D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    imageSize: GLsizei,
    data: *const GLvoid,
) {
    stub!("glCompressedTexImage2D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexImage3D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    border: GLint,
    imageSize: GLsizei,
    data: *const GLvoid,
) {
    stub!("glCompressedTexImage3D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    width: GLsizei,
    format: GLenum,
    imageSize: GLsizei,
    data: *const GLvoid,
) {
    stub!("glCompressedTexSubImage1D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    imageSize: GLsizei,
    data: *const GLvoid,
) {
    stub!("glCompressedTexSubImage2D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    imageSize: GLsizei,
    data: *const GLvoid,
) {
    stub!("glCompressedTexSubImage3D");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetCompressedTexImage(target: GLenum, lod: GLint, img: *mut GLvoid) {
    stub!("glGetCompressedTexImage");
}

#[unsafe(no_mangle)]
pub extern "C" fn glSampleCoverage(value: GLclampf, invert: GLboolean) {
    stub!("glSampleCoverage");
}

#[unsafe(no_mangle)]
pub extern "C" fn glPointParameterf(pname: GLenum, param: GLfloat) {
    stub!("glPointParameterf");
}

#[unsafe(no_mangle)]
pub extern "C" fn glPointParameterfv(pname: GLenum, params: *const GLfloat) {
    stub!("glPointParameterfv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glPointParameteri(pname: GLenum, param: GLint) {
    stub!("glPointParameteri");
}

#[unsafe(no_mangle)]
pub extern "C" fn glPointParameteriv(pname: GLenum, params: *const GLint) {
    stub!("glPointParameteriv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2d(x: GLdouble, y: GLdouble) {
    stub!("glWindowPos2d");
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2dv(v: *const GLdouble) {
    stub!("glWindowPos2dv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2f(x: GLfloat, y: GLfloat) {
    stub!("glWindowPos2f");
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2fv(v: *const GLfloat) {
    stub!("glWindowPos2fv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2i(x: GLint, y: GLint) {
    stub!("glWindowPos2i");
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2iv(v: *const GLint) {
    stub!("glWindowPos2iv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2s(x: GLshort, y: GLshort) {
    stub!("glWindowPos2s");
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2sv(v: *const GLshort) {
    stub!("glWindowPos2sv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    stub!("glWindowPos3d");
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3dv(v: *const GLdouble) {
    stub!("glWindowPos3dv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    stub!("glWindowPos3f");
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3fv(v: *const GLfloat) {
    stub!("glWindowPos3fv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3i(x: GLint, y: GLint, z: GLint) {
    stub!("glWindowPos3i");
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3iv(v: *const GLint) {
    stub!("glWindowPos3iv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3s(x: GLshort, y: GLshort, z: GLshort) {
    stub!("glWindowPos3s");
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3sv(v: *const GLshort) {
    stub!("glWindowPos3sv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGenQueries(n: GLsizei, ids: *mut GLuint) {
    stub!("glGenQueries");
}

#[unsafe(no_mangle)]
pub extern "C" fn glDeleteQueries(n: GLsizei, ids: *const GLuint) {
    stub!("glDeleteQueries");
}

#[unsafe(no_mangle)]
pub extern "C" fn glBeginQuery(target: GLenum, id: GLuint) {
    stub!("glBeginQuery");
}

#[unsafe(no_mangle)]
pub extern "C" fn glEndQuery(target: GLenum) {
    stub!("glEndQuery");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetQueryiv(target: GLenum, pname: GLenum, params: *mut GLint) {
    stub!("glGetQueryiv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetQueryObjectiv(id: GLuint, pname: GLenum, params: *mut GLint) {
    stub!("glGetQueryObjectiv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetQueryObjectuiv(id: GLuint, pname: GLenum, params: *mut GLuint) {
    stub!("glGetQueryObjectuiv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glBindBuffer(target: GLenum, buffer: GLuint) {
    stub!("glBindBuffer");
}

#[unsafe(no_mangle)]
pub extern "C" fn glDeleteBuffers(n: GLsizei, buffers: *const GLuint) {
    stub!("glDeleteBuffers");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGenBuffers(n: GLsizei, buffers: *mut GLuint) {
    stub!("glGenBuffers");
}

#[unsafe(no_mangle)]
pub extern "C" fn glBufferData(
    target: GLenum,
    size: GLsizeiptr,
    data: *const GLvoid,
    usage: GLenum,
) {
    stub!("glBufferData");
}

#[unsafe(no_mangle)]
pub extern "C" fn glBufferSubData(
    target: GLenum,
    offset: GLintptr,
    size: GLsizeiptr,
    data: *const GLvoid,
) {
    stub!("glBufferSubData");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetBufferSubData(
    target: GLenum,
    offset: GLintptr,
    size: GLsizeiptr,
    data: *mut GLvoid,
) {
    stub!("glGetBufferSubData");
}

#[unsafe(no_mangle)]
pub extern "C" fn glMapBuffer(target: GLenum, access: GLenum) -> *mut GLvoid {
    stub!("glMapBuffer");
    core::ptr::null_mut()
}

#[unsafe(no_mangle)]
pub extern "C" fn glUnmapBuffer(target: GLenum) -> GLboolean {
    stub!("glUnmapBuffer");
    GL_FALSE
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetBufferParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    stub!("glGetBufferParameteriv");
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetBufferPointerv(target: GLenum, pname: GLenum, params: *mut *mut GLvoid) {
    stub!("glGetBufferPointerv");
}
