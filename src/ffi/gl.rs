//! The core GL 1.x entry points: state, matrices, framebuffer operations, glBegin/glEnd,
//! glGet*, glReadPixels. Each is a shim over a `Context` method.
#![allow(non_snake_case)]

use super::{read_params, submit, with_context, with_context_value, write_params};
use crate::context::{Context, GlError, GlResult};
use crate::enums::*;
use crate::state::display_list::Command;
use crate::state::get::GetValue;
use crate::types::*;

fn boolean(b: GLboolean) -> bool {
    b != GL_FALSE
}

/// glEnable.
#[unsafe(no_mangle)]
pub extern "C" fn glEnable(cap: GLenum) {
    submit(Command::Enable(cap))
}

/// glDisable.
#[unsafe(no_mangle)]
pub extern "C" fn glDisable(cap: GLenum) {
    submit(Command::Disable(cap))
}

/// glIsEnabled.
#[unsafe(no_mangle)]
pub extern "C" fn glIsEnabled(cap: GLenum) -> GLboolean {
    with_context_value(GL_FALSE, |ctx| ctx.is_enabled(cap).map(GLboolean::from))
}

/// glGetError: the first error since the last call, then GL_NO_ERROR.
#[unsafe(no_mangle)]
pub extern "C" fn glGetError() -> GLenum {
    with_context_value(GL_NO_ERROR, |ctx| {
        ctx.outside_begin_end()?;
        Ok(ctx.take_error().map_or(GL_NO_ERROR, GlError::code))
    })
}

fn get_into<T: Copy>(
    ctx: &mut Context,
    pname: GLenum,
    params: *mut T,
    convert: fn(&GetValue) -> Vec<T>,
) -> GlResult {
    // Mesa brings its current attributes up to date before reading one (FLUSH_CURRENT).
    if matches!(
        pname,
        GL_CURRENT_COLOR
            | GL_CURRENT_NORMAL
            | GL_CURRENT_INDEX
            | GL_CURRENT_TEXTURE_COORDS
            | GL_CURRENT_SECONDARY_COLOR
            | GL_CURRENT_FOG_COORD
            | GL_EDGE_FLAG
    ) {
        ctx.immediate.flush_current();
    }
    if let Some(value) = ctx.list_value(pname) {
        let value = GetValue::int(value);
        // SAFETY: the caller provides room for the values of `pname`.
        return unsafe { write_params(params, &convert(&value)) };
    }
    if let Some(values) = ctx.array_value(pname) {
        ctx.outside_begin_end()?;
        let value = GetValue::ints(&values);
        // SAFETY: as above.
        return unsafe { write_params(params, &convert(&value)) };
    }
    let value = ctx.get(pname)?;
    // SAFETY: the caller provides room for the values of `pname`.
    unsafe { write_params(params, &convert(&value)) }
}

/// glGetBooleanv.
///
/// # Safety
/// `params` must be null or have room for the values of `pname`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetBooleanv(pname: GLenum, params: *mut GLboolean) {
    with_context(|ctx| get_into(ctx, pname, params, GetValue::to_booleans))
}

/// glGetIntegerv.
///
/// # Safety
/// `params` must be null or have room for the values of `pname`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetIntegerv(pname: GLenum, params: *mut GLint) {
    with_context(|ctx| get_into(ctx, pname, params, GetValue::to_integers))
}

/// glGetFloatv.
///
/// # Safety
/// `params` must be null or have room for the values of `pname`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetFloatv(pname: GLenum, params: *mut GLfloat) {
    with_context(|ctx| get_into(ctx, pname, params, GetValue::to_floats))
}

/// glGetDoublev.
///
/// # Safety
/// `params` must be null or have room for the values of `pname`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetDoublev(pname: GLenum, params: *mut GLdouble) {
    with_context(|ctx| get_into(ctx, pname, params, GetValue::to_doubles))
}

/// The strings glGetString returns (static, NUL-terminated).
fn gl_string(name: GLenum) -> GlResult<&'static [u8]> {
    Ok(match name {
        GL_VENDOR => b"fixedgl\0",
        GL_RENDERER => b"fixedgl (software rasterizer)\0",
        GL_VERSION => concat!("1.5 fixedgl ", env!("CARGO_PKG_VERSION"), "\0").as_bytes(),
        GL_EXTENSIONS => crate::context::EXTENSIONS.as_bytes(),
        _ => return Err(GlError::InvalidEnum),
    })
}

/// glGetString: GL_VENDOR is "fixedgl", GL_RENDERER starts with "fixedgl".
#[unsafe(no_mangle)]
pub extern "C" fn glGetString(name: GLenum) -> *const GLubyte {
    with_context_value(core::ptr::null(), |ctx| {
        ctx.outside_begin_end()?;
        gl_string(name).map(<[u8]>::as_ptr)
    })
}

/// glHint.
#[unsafe(no_mangle)]
pub extern "C" fn glHint(target: GLenum, mode: GLenum) {
    submit(Command::Hint(target, mode))
}

/// glFlush: copies to the OSMesa buffer if anything was rendered since the last copy.
#[unsafe(no_mangle)]
pub extern "C" fn glFlush() {
    glFinish()
}

/// glFinish: copies to the OSMesa buffer if anything was rendered since the last copy.
#[unsafe(no_mangle)]
pub extern "C" fn glFinish() {
    let mut finished = false;
    with_context(|ctx| {
        ctx.finish()?;
        finished = true;
        Ok(())
    });
    if finished {
        super::osmesa::flush_current();
    }
}

/// glPixelStorei.
#[unsafe(no_mangle)]
pub extern "C" fn glPixelStorei(pname: GLenum, param: GLint) {
    with_context(|ctx| ctx.pixel_store(pname, param))
}

/// glPixelStoref: rounded to the nearest integer, as the spec says.
#[unsafe(no_mangle)]
pub extern "C" fn glPixelStoref(pname: GLenum, param: GLfloat) {
    let value = crate::state::get::float_to_int(f64::from(param));
    with_context(|ctx| ctx.pixel_store(pname, value))
}

/// glViewport.
#[unsafe(no_mangle)]
pub extern "C" fn glViewport(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    submit(Command::Viewport([x, y, width, height]))
}

/// glDepthRange.
#[unsafe(no_mangle)]
pub extern "C" fn glDepthRange(near_val: GLclampd, far_val: GLclampd) {
    submit(Command::DepthRange(near_val, far_val))
}

/// glClearColor.
#[unsafe(no_mangle)]
pub extern "C" fn glClearColor(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
    submit(Command::ClearColor([red, green, blue, alpha]))
}

/// glClearDepth.
#[unsafe(no_mangle)]
pub extern "C" fn glClearDepth(depth: GLclampd) {
    submit(Command::ClearDepth(depth))
}

/// glClearStencil.
#[unsafe(no_mangle)]
pub extern "C" fn glClearStencil(s: GLint) {
    submit(Command::ClearStencil(s))
}

/// glClear.
#[unsafe(no_mangle)]
pub extern "C" fn glClear(mask: GLbitfield) {
    submit(Command::Clear(mask))
}

/// glColorMask.
#[unsafe(no_mangle)]
pub extern "C" fn glColorMask(red: GLboolean, green: GLboolean, blue: GLboolean, alpha: GLboolean) {
    submit(Command::ColorMask([red, green, blue, alpha].map(boolean)))
}

/// glDepthMask.
#[unsafe(no_mangle)]
pub extern "C" fn glDepthMask(flag: GLboolean) {
    submit(Command::DepthMask(boolean(flag)))
}

/// glDepthFunc.
#[unsafe(no_mangle)]
pub extern "C" fn glDepthFunc(func: GLenum) {
    submit(Command::DepthFunc(func))
}

/// glStencilMask.
#[unsafe(no_mangle)]
pub extern "C" fn glStencilMask(mask: GLuint) {
    submit(Command::StencilMask(mask))
}

/// glScissor.
#[unsafe(no_mangle)]
pub extern "C" fn glScissor(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    submit(Command::Scissor([x, y, width, height]))
}

/// glReadPixels.
///
/// # Safety
/// `pixels` must be null or have room for the pixels the pack state describes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glReadPixels(
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *mut GLvoid,
) {
    with_context(|ctx| {
        // Mesa flushes before it checks anything.
        ctx.flush_vertices();
        let layout = ctx.read_pixels_layout(width, height, format, type_)?;
        if layout.total == 0 {
            ctx.rendered = true;
            return Ok(());
        }
        if pixels.is_null() {
            return Err(GlError::InvalidValue);
        }
        let region = (x, y, width, height);
        let out_start = pixels.cast::<u8>();
        // The destination may be the colour plane's own memory (an OSMesa buffer drawn in
        // place, read back into itself): then the pixels go through a copy, so that they are
        // read as they were, and no two slices share memory.
        let plane = ctx.framebuffer.color.as_ptr_range();
        let out_range = out_start as usize..out_start as usize + layout.total;
        if out_range.start < plane.end as usize && (plane.start as usize) < out_range.end {
            // (The recorded work first: it writes the plane, and so maybe the bytes copied.)
            ctx.framebuffer.flush();
            let mut copy = vec![0u8; layout.total];
            // SAFETY: the caller provides `layout.total` bytes (GL's contract); `copy` is ours.
            unsafe { core::ptr::copy_nonoverlapping(out_start, copy.as_mut_ptr(), layout.total) };
            let result = ctx.read_pixels(region, format, type_, &layout, &mut copy);
            // SAFETY: as above, writable.
            unsafe { core::ptr::copy_nonoverlapping(copy.as_ptr(), out_start, layout.total) };
            return result;
        }
        // SAFETY: the caller provides `layout.total` writable bytes (GL's contract).
        let out = unsafe { core::slice::from_raw_parts_mut(out_start, layout.total) };
        ctx.read_pixels(region, format, type_, &layout, out)
    })
}

/// glMatrixMode.
#[unsafe(no_mangle)]
pub extern "C" fn glMatrixMode(mode: GLenum) {
    submit(Command::MatrixMode(mode))
}

/// glLoadIdentity.
#[unsafe(no_mangle)]
pub extern "C" fn glLoadIdentity() {
    submit(Command::LoadIdentity)
}

/// Read a 4x4 matrix; `transpose` for the row-major glLoad/MultTransposeMatrix.
///
/// # Safety
/// `m` must be null or point to 16 values.
unsafe fn read_matrix<T: Copy + Default + Into<f64>>(
    m: *const T,
    transpose: bool,
) -> GlResult<[f32; 16]> {
    // SAFETY: the caller passes 16 values.
    let values: [T; 16] = unsafe { read_params(m, 16) }.ok_or(GlError::InvalidValue)?;
    let mut out = [0.0f32; 16];
    for (i, value) in values.iter().enumerate() {
        let index = if transpose { (i % 4) * 4 + i / 4 } else { i };
        out[index] = (*value).into() as f32;
    }
    Ok(out)
}

/// glLoadMatrixf.
///
/// # Safety
/// `m` must be null or point to 16 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadMatrixf(m: *const GLfloat) {
    with_context(|ctx| ctx.submit(Command::LoadMatrix(unsafe { read_matrix(m, false) }?)))
}

/// glLoadMatrixd.
///
/// # Safety
/// `m` must be null or point to 16 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadMatrixd(m: *const GLdouble) {
    with_context(|ctx| ctx.submit(Command::LoadMatrix(unsafe { read_matrix(m, false) }?)))
}

/// glMultMatrixf.
///
/// # Safety
/// `m` must be null or point to 16 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultMatrixf(m: *const GLfloat) {
    with_context(|ctx| ctx.submit(Command::MultMatrix(unsafe { read_matrix(m, false) }?)))
}

/// glMultMatrixd.
///
/// # Safety
/// `m` must be null or point to 16 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultMatrixd(m: *const GLdouble) {
    with_context(|ctx| ctx.submit(Command::MultMatrix(unsafe { read_matrix(m, false) }?)))
}

/// glLoadTransposeMatrixf.
///
/// # Safety
/// `m` must be null or point to 16 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadTransposeMatrixf(m: *const GLfloat) {
    with_context(|ctx| ctx.submit(Command::LoadMatrix(unsafe { read_matrix(m, true) }?)))
}

/// glLoadTransposeMatrixd.
///
/// # Safety
/// `m` must be null or point to 16 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadTransposeMatrixd(m: *const GLdouble) {
    with_context(|ctx| ctx.submit(Command::LoadMatrix(unsafe { read_matrix(m, true) }?)))
}

/// glMultTransposeMatrixf.
///
/// # Safety
/// `m` must be null or point to 16 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultTransposeMatrixf(m: *const GLfloat) {
    with_context(|ctx| ctx.submit(Command::MultMatrix(unsafe { read_matrix(m, true) }?)))
}

/// glMultTransposeMatrixd.
///
/// # Safety
/// `m` must be null or point to 16 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultTransposeMatrixd(m: *const GLdouble) {
    with_context(|ctx| ctx.submit(Command::MultMatrix(unsafe { read_matrix(m, true) }?)))
}

/// glPushMatrix.
#[unsafe(no_mangle)]
pub extern "C" fn glPushMatrix() {
    submit(Command::PushMatrix)
}

/// glPopMatrix.
#[unsafe(no_mangle)]
pub extern "C" fn glPopMatrix() {
    submit(Command::PopMatrix)
}

/// glTranslatef.
#[unsafe(no_mangle)]
pub extern "C" fn glTranslatef(x: GLfloat, y: GLfloat, z: GLfloat) {
    submit(Command::Translate([x, y, z]))
}

/// glTranslated (converted to float, as Mesa does).
#[unsafe(no_mangle)]
pub extern "C" fn glTranslated(x: GLdouble, y: GLdouble, z: GLdouble) {
    submit(Command::Translate([x as f32, y as f32, z as f32]))
}

/// glRotatef.
#[unsafe(no_mangle)]
pub extern "C" fn glRotatef(angle: GLfloat, x: GLfloat, y: GLfloat, z: GLfloat) {
    submit(Command::Rotate([angle, x, y, z]))
}

/// glRotated (converted to float, as Mesa does).
#[unsafe(no_mangle)]
pub extern "C" fn glRotated(angle: GLdouble, x: GLdouble, y: GLdouble, z: GLdouble) {
    submit(Command::Rotate([
        angle as f32,
        x as f32,
        y as f32,
        z as f32,
    ]))
}

/// glScalef.
#[unsafe(no_mangle)]
pub extern "C" fn glScalef(x: GLfloat, y: GLfloat, z: GLfloat) {
    submit(Command::Scale([x, y, z]))
}

/// glScaled (converted to float, as Mesa does).
#[unsafe(no_mangle)]
pub extern "C" fn glScaled(x: GLdouble, y: GLdouble, z: GLdouble) {
    submit(Command::Scale([x as f32, y as f32, z as f32]))
}

/// glFrustum.
#[unsafe(no_mangle)]
pub extern "C" fn glFrustum(
    left: GLdouble,
    right: GLdouble,
    bottom: GLdouble,
    top: GLdouble,
    near_val: GLdouble,
    far_val: GLdouble,
) {
    submit(Command::Frustum([
        left, right, bottom, top, near_val, far_val,
    ]))
}

/// glOrtho.
#[unsafe(no_mangle)]
pub extern "C" fn glOrtho(
    left: GLdouble,
    right: GLdouble,
    bottom: GLdouble,
    top: GLdouble,
    near_val: GLdouble,
    far_val: GLdouble,
) {
    submit(Command::Ortho([
        left, right, bottom, top, near_val, far_val,
    ]))
}

/// glBegin.
#[unsafe(no_mangle)]
pub extern "C" fn glBegin(mode: GLenum) {
    submit(Command::Begin(mode))
}

/// glEnd.
#[unsafe(no_mangle)]
pub extern "C" fn glEnd() {
    submit(Command::End)
}

/// glFrontFace.
#[unsafe(no_mangle)]
pub extern "C" fn glFrontFace(mode: GLenum) {
    submit(Command::FrontFace(mode))
}

/// glCullFace.
#[unsafe(no_mangle)]
pub extern "C" fn glCullFace(mode: GLenum) {
    submit(Command::CullFace(mode))
}

/// glPolygonMode.
#[unsafe(no_mangle)]
pub extern "C" fn glPolygonMode(face: GLenum, mode: GLenum) {
    submit(Command::PolygonMode(face, mode))
}

/// glShadeModel.
#[unsafe(no_mangle)]
pub extern "C" fn glShadeModel(mode: GLenum) {
    submit(Command::ShadeModel(mode))
}

/// glLineWidth.
#[unsafe(no_mangle)]
pub extern "C" fn glLineWidth(width: GLfloat) {
    submit(Command::LineWidth(width))
}

/// glPointSize.
#[unsafe(no_mangle)]
pub extern "C" fn glPointSize(size: GLfloat) {
    submit(Command::PointSize(size))
}
