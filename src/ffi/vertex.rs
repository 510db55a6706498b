//! Immediate-mode attribute entry points: glVertex, glColor, glNormal and glRect in every
//! form GL 1.5 lists. Integer forms convert as the spec (and Mesa) do: plain values for
//! positions, the signed/unsigned normalisation of table 2.9 for colours and normals.
#![allow(non_snake_case)]

use super::{read_params, with_context};
use crate::context::GlError;
use crate::ffi::convert;
use crate::state::display_list::Command;
use crate::types::*;

/// glVertex2s.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex2s(x: GLshort, y: GLshort) {
    with_context(|ctx| ctx.submit_vertex([x as f32, y as f32, 0.0, 1.0]))
}

/// glVertex2sv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex2sv(v: *const GLshort) {
    with_context(|ctx| {
        // SAFETY: the caller passes 2 values.
        let v: [GLshort; 4] = unsafe { read_params(v, 2) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_vertex([v[0] as f32, v[1] as f32, 0.0, 1.0])
    })
}

/// glVertex2i.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex2i(x: GLint, y: GLint) {
    with_context(|ctx| ctx.submit_vertex([x as f32, y as f32, 0.0, 1.0]))
}

/// glVertex2iv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex2iv(v: *const GLint) {
    with_context(|ctx| {
        // SAFETY: the caller passes 2 values.
        let v: [GLint; 4] = unsafe { read_params(v, 2) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_vertex([v[0] as f32, v[1] as f32, 0.0, 1.0])
    })
}

/// glVertex2f.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex2f(x: GLfloat, y: GLfloat) {
    with_context(|ctx| ctx.submit_vertex([x, y, 0.0, 1.0]))
}

/// glVertex2fv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex2fv(v: *const GLfloat) {
    with_context(|ctx| {
        // SAFETY: the caller passes 2 values.
        let v: [GLfloat; 4] = unsafe { read_params(v, 2) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_vertex([v[0], v[1], 0.0, 1.0])
    })
}

/// glVertex2d.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex2d(x: GLdouble, y: GLdouble) {
    with_context(|ctx| ctx.submit_vertex([x as f32, y as f32, 0.0, 1.0]))
}

/// glVertex2dv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex2dv(v: *const GLdouble) {
    with_context(|ctx| {
        // SAFETY: the caller passes 2 values.
        let v: [GLdouble; 4] = unsafe { read_params(v, 2) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_vertex([v[0] as f32, v[1] as f32, 0.0, 1.0])
    })
}

/// glVertex3s.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex3s(x: GLshort, y: GLshort, z: GLshort) {
    with_context(|ctx| ctx.submit_vertex([x as f32, y as f32, z as f32, 1.0]))
}

/// glVertex3sv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex3sv(v: *const GLshort) {
    with_context(|ctx| {
        // SAFETY: the caller passes 3 values.
        let v: [GLshort; 4] = unsafe { read_params(v, 3) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_vertex([v[0] as f32, v[1] as f32, v[2] as f32, 1.0])
    })
}

/// glVertex3i.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex3i(x: GLint, y: GLint, z: GLint) {
    with_context(|ctx| ctx.submit_vertex([x as f32, y as f32, z as f32, 1.0]))
}

/// glVertex3iv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex3iv(v: *const GLint) {
    with_context(|ctx| {
        // SAFETY: the caller passes 3 values.
        let v: [GLint; 4] = unsafe { read_params(v, 3) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_vertex([v[0] as f32, v[1] as f32, v[2] as f32, 1.0])
    })
}

/// glVertex3f.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    with_context(|ctx| ctx.submit_vertex([x, y, z, 1.0]))
}

/// glVertex3fv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex3fv(v: *const GLfloat) {
    with_context(|ctx| {
        // SAFETY: the caller passes 3 values.
        let v: [GLfloat; 4] = unsafe { read_params(v, 3) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_vertex([v[0], v[1], v[2], 1.0])
    })
}

/// glVertex3d.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    with_context(|ctx| ctx.submit_vertex([x as f32, y as f32, z as f32, 1.0]))
}

/// glVertex3dv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex3dv(v: *const GLdouble) {
    with_context(|ctx| {
        // SAFETY: the caller passes 3 values.
        let v: [GLdouble; 4] = unsafe { read_params(v, 3) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_vertex([v[0] as f32, v[1] as f32, v[2] as f32, 1.0])
    })
}

/// glVertex4s.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) {
    with_context(|ctx| ctx.submit_vertex([x as f32, y as f32, z as f32, w as f32]))
}

/// glVertex4sv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex4sv(v: *const GLshort) {
    with_context(|ctx| {
        // SAFETY: the caller passes 4 values.
        let v: [GLshort; 4] = unsafe { read_params(v, 4) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_vertex([v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32])
    })
}

/// glVertex4i.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex4i(x: GLint, y: GLint, z: GLint, w: GLint) {
    with_context(|ctx| ctx.submit_vertex([x as f32, y as f32, z as f32, w as f32]))
}

/// glVertex4iv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex4iv(v: *const GLint) {
    with_context(|ctx| {
        // SAFETY: the caller passes 4 values.
        let v: [GLint; 4] = unsafe { read_params(v, 4) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_vertex([v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32])
    })
}

/// glVertex4f.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
    with_context(|ctx| ctx.submit_vertex([x, y, z, w]))
}

/// glVertex4fv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex4fv(v: *const GLfloat) {
    with_context(|ctx| {
        // SAFETY: the caller passes 4 values.
        let v: [GLfloat; 4] = unsafe { read_params(v, 4) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_vertex([v[0], v[1], v[2], v[3]])
    })
}

/// glVertex4d.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) {
    with_context(|ctx| ctx.submit_vertex([x as f32, y as f32, z as f32, w as f32]))
}

/// glVertex4dv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex4dv(v: *const GLdouble) {
    with_context(|ctx| {
        // SAFETY: the caller passes 4 values.
        let v: [GLdouble; 4] = unsafe { read_params(v, 4) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_vertex([v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32])
    })
}

/// glColor3b.
#[unsafe(no_mangle)]
pub extern "C" fn glColor3b(red: GLbyte, green: GLbyte, blue: GLbyte) {
    with_context(|ctx| {
        ctx.submit_color4([
            convert::byte_to_float(red),
            convert::byte_to_float(green),
            convert::byte_to_float(blue),
            1.0,
        ])
    })
}

/// glColor3bv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3bv(v: *const GLbyte) {
    with_context(|ctx| {
        // SAFETY: the caller passes 3 values.
        let v: [GLbyte; 4] = unsafe { read_params(v, 3) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_color4([
            convert::byte_to_float(v[0]),
            convert::byte_to_float(v[1]),
            convert::byte_to_float(v[2]),
            1.0,
        ])
    })
}

/// glColor3s.
#[unsafe(no_mangle)]
pub extern "C" fn glColor3s(red: GLshort, green: GLshort, blue: GLshort) {
    with_context(|ctx| {
        ctx.submit_color4([
            convert::short_to_float(red),
            convert::short_to_float(green),
            convert::short_to_float(blue),
            1.0,
        ])
    })
}

/// glColor3sv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3sv(v: *const GLshort) {
    with_context(|ctx| {
        // SAFETY: the caller passes 3 values.
        let v: [GLshort; 4] = unsafe { read_params(v, 3) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_color4([
            convert::short_to_float(v[0]),
            convert::short_to_float(v[1]),
            convert::short_to_float(v[2]),
            1.0,
        ])
    })
}

/// glColor3i.
#[unsafe(no_mangle)]
pub extern "C" fn glColor3i(red: GLint, green: GLint, blue: GLint) {
    with_context(|ctx| {
        ctx.submit_color4([
            convert::int_to_float(red),
            convert::int_to_float(green),
            convert::int_to_float(blue),
            1.0,
        ])
    })
}

/// glColor3iv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3iv(v: *const GLint) {
    with_context(|ctx| {
        // SAFETY: the caller passes 3 values.
        let v: [GLint; 4] = unsafe { read_params(v, 3) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_color4([
            convert::int_to_float(v[0]),
            convert::int_to_float(v[1]),
            convert::int_to_float(v[2]),
            1.0,
        ])
    })
}

/// glColor3f.
#[unsafe(no_mangle)]
pub extern "C" fn glColor3f(red: GLfloat, green: GLfloat, blue: GLfloat) {
    with_context(|ctx| ctx.submit_color3([red, green, blue]))
}

/// glColor3fv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3fv(v: *const GLfloat) {
    with_context(|ctx| {
        // SAFETY: the caller passes 3 values.
        let v: [GLfloat; 4] = unsafe { read_params(v, 3) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_color3([v[0], v[1], v[2]])
    })
}

/// glColor3d.
#[unsafe(no_mangle)]
pub extern "C" fn glColor3d(red: GLdouble, green: GLdouble, blue: GLdouble) {
    with_context(|ctx| ctx.submit_color4([red as f32, green as f32, blue as f32, 1.0]))
}

/// glColor3dv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3dv(v: *const GLdouble) {
    with_context(|ctx| {
        // SAFETY: the caller passes 3 values.
        let v: [GLdouble; 4] = unsafe { read_params(v, 3) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_color4([v[0] as f32, v[1] as f32, v[2] as f32, 1.0])
    })
}

/// glColor3ub.
#[unsafe(no_mangle)]
pub extern "C" fn glColor3ub(red: GLubyte, green: GLubyte, blue: GLubyte) {
    with_context(|ctx| {
        ctx.submit_color4([
            convert::ubyte_to_float(red),
            convert::ubyte_to_float(green),
            convert::ubyte_to_float(blue),
            1.0,
        ])
    })
}

/// glColor3ubv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3ubv(v: *const GLubyte) {
    with_context(|ctx| {
        // SAFETY: the caller passes 3 values.
        let v: [GLubyte; 4] = unsafe { read_params(v, 3) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_color4([
            convert::ubyte_to_float(v[0]),
            convert::ubyte_to_float(v[1]),
            convert::ubyte_to_float(v[2]),
            1.0,
        ])
    })
}

/// glColor3us.
#[unsafe(no_mangle)]
pub extern "C" fn glColor3us(red: GLushort, green: GLushort, blue: GLushort) {
    with_context(|ctx| {
        ctx.submit_color4([
            convert::ushort_to_float(red),
            convert::ushort_to_float(green),
            convert::ushort_to_float(blue),
            1.0,
        ])
    })
}

/// glColor3usv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3usv(v: *const GLushort) {
    with_context(|ctx| {
        // SAFETY: the caller passes 3 values.
        let v: [GLushort; 4] = unsafe { read_params(v, 3) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_color4([
            convert::ushort_to_float(v[0]),
            convert::ushort_to_float(v[1]),
            convert::ushort_to_float(v[2]),
            1.0,
        ])
    })
}

/// glColor3ui.
#[unsafe(no_mangle)]
pub extern "C" fn glColor3ui(red: GLuint, green: GLuint, blue: GLuint) {
    with_context(|ctx| {
        ctx.submit_color4([
            convert::uint_to_float(red),
            convert::uint_to_float(green),
            convert::uint_to_float(blue),
            1.0,
        ])
    })
}

/// glColor3uiv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3uiv(v: *const GLuint) {
    with_context(|ctx| {
        // SAFETY: the caller passes 3 values.
        let v: [GLuint; 4] = unsafe { read_params(v, 3) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_color4([
            convert::uint_to_float(v[0]),
            convert::uint_to_float(v[1]),
            convert::uint_to_float(v[2]),
            1.0,
        ])
    })
}

/// glColor4b.
#[unsafe(no_mangle)]
pub extern "C" fn glColor4b(red: GLbyte, green: GLbyte, blue: GLbyte, alpha: GLbyte) {
    with_context(|ctx| {
        ctx.submit_color4([
            convert::byte_to_float(red),
            convert::byte_to_float(green),
            convert::byte_to_float(blue),
            convert::byte_to_float(alpha),
        ])
    })
}

/// glColor4bv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4bv(v: *const GLbyte) {
    with_context(|ctx| {
        // SAFETY: the caller passes 4 values.
        let v: [GLbyte; 4] = unsafe { read_params(v, 4) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_color4([
            convert::byte_to_float(v[0]),
            convert::byte_to_float(v[1]),
            convert::byte_to_float(v[2]),
            convert::byte_to_float(v[3]),
        ])
    })
}

/// glColor4s.
#[unsafe(no_mangle)]
pub extern "C" fn glColor4s(red: GLshort, green: GLshort, blue: GLshort, alpha: GLshort) {
    with_context(|ctx| {
        ctx.submit_color4([
            convert::short_to_float(red),
            convert::short_to_float(green),
            convert::short_to_float(blue),
            convert::short_to_float(alpha),
        ])
    })
}

/// glColor4sv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4sv(v: *const GLshort) {
    with_context(|ctx| {
        // SAFETY: the caller passes 4 values.
        let v: [GLshort; 4] = unsafe { read_params(v, 4) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_color4([
            convert::short_to_float(v[0]),
            convert::short_to_float(v[1]),
            convert::short_to_float(v[2]),
            convert::short_to_float(v[3]),
        ])
    })
}

/// glColor4i.
#[unsafe(no_mangle)]
pub extern "C" fn glColor4i(red: GLint, green: GLint, blue: GLint, alpha: GLint) {
    with_context(|ctx| {
        ctx.submit_color4([
            convert::int_to_float(red),
            convert::int_to_float(green),
            convert::int_to_float(blue),
            convert::int_to_float(alpha),
        ])
    })
}

/// glColor4iv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4iv(v: *const GLint) {
    with_context(|ctx| {
        // SAFETY: the caller passes 4 values.
        let v: [GLint; 4] = unsafe { read_params(v, 4) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_color4([
            convert::int_to_float(v[0]),
            convert::int_to_float(v[1]),
            convert::int_to_float(v[2]),
            convert::int_to_float(v[3]),
        ])
    })
}

/// glColor4f.
#[unsafe(no_mangle)]
pub extern "C" fn glColor4f(red: GLfloat, green: GLfloat, blue: GLfloat, alpha: GLfloat) {
    with_context(|ctx| ctx.submit_color4([red, green, blue, alpha]))
}

/// glColor4fv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4fv(v: *const GLfloat) {
    with_context(|ctx| {
        // SAFETY: the caller passes 4 values.
        let v: [GLfloat; 4] = unsafe { read_params(v, 4) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_color4([v[0], v[1], v[2], v[3]])
    })
}

/// glColor4d.
#[unsafe(no_mangle)]
pub extern "C" fn glColor4d(red: GLdouble, green: GLdouble, blue: GLdouble, alpha: GLdouble) {
    with_context(|ctx| ctx.submit_color4([red as f32, green as f32, blue as f32, alpha as f32]))
}

/// glColor4dv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4dv(v: *const GLdouble) {
    with_context(|ctx| {
        // SAFETY: the caller passes 4 values.
        let v: [GLdouble; 4] = unsafe { read_params(v, 4) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_color4([v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32])
    })
}

/// glColor4ub.
#[unsafe(no_mangle)]
pub extern "C" fn glColor4ub(red: GLubyte, green: GLubyte, blue: GLubyte, alpha: GLubyte) {
    with_context(|ctx| {
        ctx.submit_color4([
            convert::ubyte_to_float(red),
            convert::ubyte_to_float(green),
            convert::ubyte_to_float(blue),
            convert::ubyte_to_float(alpha),
        ])
    })
}

/// glColor4ubv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4ubv(v: *const GLubyte) {
    with_context(|ctx| {
        // SAFETY: the caller passes 4 values.
        let v: [GLubyte; 4] = unsafe { read_params(v, 4) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_color4([
            convert::ubyte_to_float(v[0]),
            convert::ubyte_to_float(v[1]),
            convert::ubyte_to_float(v[2]),
            convert::ubyte_to_float(v[3]),
        ])
    })
}

/// glColor4us.
#[unsafe(no_mangle)]
pub extern "C" fn glColor4us(red: GLushort, green: GLushort, blue: GLushort, alpha: GLushort) {
    with_context(|ctx| {
        ctx.submit_color4([
            convert::ushort_to_float(red),
            convert::ushort_to_float(green),
            convert::ushort_to_float(blue),
            convert::ushort_to_float(alpha),
        ])
    })
}

/// glColor4usv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4usv(v: *const GLushort) {
    with_context(|ctx| {
        // SAFETY: the caller passes 4 values.
        let v: [GLushort; 4] = unsafe { read_params(v, 4) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_color4([
            convert::ushort_to_float(v[0]),
            convert::ushort_to_float(v[1]),
            convert::ushort_to_float(v[2]),
            convert::ushort_to_float(v[3]),
        ])
    })
}

/// glColor4ui.
#[unsafe(no_mangle)]
pub extern "C" fn glColor4ui(red: GLuint, green: GLuint, blue: GLuint, alpha: GLuint) {
    with_context(|ctx| {
        ctx.submit_color4([
            convert::uint_to_float(red),
            convert::uint_to_float(green),
            convert::uint_to_float(blue),
            convert::uint_to_float(alpha),
        ])
    })
}

/// glColor4uiv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4uiv(v: *const GLuint) {
    with_context(|ctx| {
        // SAFETY: the caller passes 4 values.
        let v: [GLuint; 4] = unsafe { read_params(v, 4) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_color4([
            convert::uint_to_float(v[0]),
            convert::uint_to_float(v[1]),
            convert::uint_to_float(v[2]),
            convert::uint_to_float(v[3]),
        ])
    })
}

/// glNormal3b.
#[unsafe(no_mangle)]
pub extern "C" fn glNormal3b(nx: GLbyte, ny: GLbyte, nz: GLbyte) {
    with_context(|ctx| {
        ctx.submit_normal([
            convert::byte_to_float(nx),
            convert::byte_to_float(ny),
            convert::byte_to_float(nz),
        ])
    })
}

/// glNormal3bv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3bv(v: *const GLbyte) {
    with_context(|ctx| {
        // SAFETY: the caller passes 3 values.
        let v: [GLbyte; 4] = unsafe { read_params(v, 3) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_normal([
            convert::byte_to_float(v[0]),
            convert::byte_to_float(v[1]),
            convert::byte_to_float(v[2]),
        ])
    })
}

/// glNormal3s.
#[unsafe(no_mangle)]
pub extern "C" fn glNormal3s(nx: GLshort, ny: GLshort, nz: GLshort) {
    with_context(|ctx| {
        ctx.submit_normal([
            convert::short_to_float(nx),
            convert::short_to_float(ny),
            convert::short_to_float(nz),
        ])
    })
}

/// glNormal3sv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3sv(v: *const GLshort) {
    with_context(|ctx| {
        // SAFETY: the caller passes 3 values.
        let v: [GLshort; 4] = unsafe { read_params(v, 3) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_normal([
            convert::short_to_float(v[0]),
            convert::short_to_float(v[1]),
            convert::short_to_float(v[2]),
        ])
    })
}

/// glNormal3i.
#[unsafe(no_mangle)]
pub extern "C" fn glNormal3i(nx: GLint, ny: GLint, nz: GLint) {
    with_context(|ctx| {
        ctx.submit_normal([
            convert::int_to_float(nx),
            convert::int_to_float(ny),
            convert::int_to_float(nz),
        ])
    })
}

/// glNormal3iv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3iv(v: *const GLint) {
    with_context(|ctx| {
        // SAFETY: the caller passes 3 values.
        let v: [GLint; 4] = unsafe { read_params(v, 3) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_normal([
            convert::int_to_float(v[0]),
            convert::int_to_float(v[1]),
            convert::int_to_float(v[2]),
        ])
    })
}

/// glNormal3f.
#[unsafe(no_mangle)]
pub extern "C" fn glNormal3f(nx: GLfloat, ny: GLfloat, nz: GLfloat) {
    with_context(|ctx| ctx.submit_normal([nx, ny, nz]))
}

/// glNormal3fv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3fv(v: *const GLfloat) {
    with_context(|ctx| {
        // SAFETY: the caller passes 3 values.
        let v: [GLfloat; 4] = unsafe { read_params(v, 3) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_normal([v[0], v[1], v[2]])
    })
}

/// glNormal3d.
#[unsafe(no_mangle)]
pub extern "C" fn glNormal3d(nx: GLdouble, ny: GLdouble, nz: GLdouble) {
    with_context(|ctx| ctx.submit_normal([nx as f32, ny as f32, nz as f32]))
}

/// glNormal3dv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3dv(v: *const GLdouble) {
    with_context(|ctx| {
        // SAFETY: the caller passes 3 values.
        let v: [GLdouble; 4] = unsafe { read_params(v, 3) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_normal([v[0] as f32, v[1] as f32, v[2] as f32])
    })
}

/// glRects.
#[unsafe(no_mangle)]
pub extern "C" fn glRects(x1: GLshort, y1: GLshort, x2: GLshort, y2: GLshort) {
    with_context(|ctx| ctx.submit(Command::Rect([x1 as f32, y1 as f32, x2 as f32, y2 as f32])))
}

/// glRectsv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRectsv(v1: *const GLshort, v2: *const GLshort) {
    with_context(|ctx| {
        // SAFETY: the caller passes two corners of 2 values each.
        let v1: [GLshort; 2] = unsafe { read_params(v1, 2) }.ok_or(GlError::InvalidValue)?;
        // SAFETY: as above.
        let v2: [GLshort; 2] = unsafe { read_params(v2, 2) }.ok_or(GlError::InvalidValue)?;
        ctx.submit(Command::Rect([
            v1[0] as f32,
            v1[1] as f32,
            v2[0] as f32,
            v2[1] as f32,
        ]))
    })
}

/// glRecti.
#[unsafe(no_mangle)]
pub extern "C" fn glRecti(x1: GLint, y1: GLint, x2: GLint, y2: GLint) {
    with_context(|ctx| ctx.submit(Command::Rect([x1 as f32, y1 as f32, x2 as f32, y2 as f32])))
}

/// glRectiv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRectiv(v1: *const GLint, v2: *const GLint) {
    with_context(|ctx| {
        // SAFETY: the caller passes two corners of 2 values each.
        let v1: [GLint; 2] = unsafe { read_params(v1, 2) }.ok_or(GlError::InvalidValue)?;
        // SAFETY: as above.
        let v2: [GLint; 2] = unsafe { read_params(v2, 2) }.ok_or(GlError::InvalidValue)?;
        ctx.submit(Command::Rect([
            v1[0] as f32,
            v1[1] as f32,
            v2[0] as f32,
            v2[1] as f32,
        ]))
    })
}

/// glRectf.
#[unsafe(no_mangle)]
pub extern "C" fn glRectf(x1: GLfloat, y1: GLfloat, x2: GLfloat, y2: GLfloat) {
    with_context(|ctx| ctx.submit(Command::Rect([x1, y1, x2, y2])))
}

/// glRectfv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRectfv(v1: *const GLfloat, v2: *const GLfloat) {
    with_context(|ctx| {
        // SAFETY: the caller passes two corners of 2 values each.
        let v1: [GLfloat; 2] = unsafe { read_params(v1, 2) }.ok_or(GlError::InvalidValue)?;
        // SAFETY: as above.
        let v2: [GLfloat; 2] = unsafe { read_params(v2, 2) }.ok_or(GlError::InvalidValue)?;
        ctx.submit(Command::Rect([v1[0], v1[1], v2[0], v2[1]]))
    })
}

/// glRectd.
#[unsafe(no_mangle)]
pub extern "C" fn glRectd(x1: GLdouble, y1: GLdouble, x2: GLdouble, y2: GLdouble) {
    with_context(|ctx| ctx.submit(Command::Rect([x1 as f32, y1 as f32, x2 as f32, y2 as f32])))
}

/// glRectdv.
///
/// # Safety
/// The pointer must be null or point to the values the GL spec says.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRectdv(v1: *const GLdouble, v2: *const GLdouble) {
    with_context(|ctx| {
        // SAFETY: the caller passes two corners of 2 values each.
        let v1: [GLdouble; 2] = unsafe { read_params(v1, 2) }.ok_or(GlError::InvalidValue)?;
        // SAFETY: as above.
        let v2: [GLdouble; 2] = unsafe { read_params(v2, 2) }.ok_or(GlError::InvalidValue)?;
        ctx.submit(Command::Rect([
            v1[0] as f32,
            v1[1] as f32,
            v2[0] as f32,
            v2[1] as f32,
        ]))
    })
}
