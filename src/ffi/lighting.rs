//! C entry points of the lighting commands: glLight*, glGetLight*, glLightModel*,
//! glMaterial*, glGetMaterial* and glColorMaterial. Each reads as many values as its pname
//! needs (an unknown pname is GL_INVALID_ENUM before the pointer is touched) and calls the
//! safe `Context` method; scalar forms pass `[param, 0, 0, 0]` as Mesa does.

use crate::context::GlError;
use crate::ffi::{read_params, submit, with_context, write_params};
use crate::state::display_list::Command;
use crate::state::lighting::{
    light_index, light_model_param_count, light_param_count, material_param_count,
};
use crate::types::{GLenum, GLfloat, GLint};

#[unsafe(no_mangle)]
pub extern "C" fn glLightf(light: GLenum, pname: GLenum, param: GLfloat) {
    with_context(|ctx| ctx.submit_light(light, pname, [param, 0.0, 0.0, 0.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glLighti(light: GLenum, pname: GLenum, param: GLint) {
    submit(Command::LightInt(light, pname, [param, 0, 0, 0]));
}

/// # Safety
/// `params` must be null or point to the values of `pname`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightfv(light: GLenum, pname: GLenum, params: *const GLfloat) {
    with_context(|ctx| {
        ctx.outside_begin_end()?;
        light_index(light)?;
        let count = light_param_count(pname).ok_or(GlError::InvalidEnum)?;
        // SAFETY: GL requires `params` to hold the pname's values.
        let values =
            unsafe { read_params::<GLfloat, 4>(params, count) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_light(light, pname, values)
    });
}

/// # Safety
/// `params` must be null or point to the values of `pname`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightiv(light: GLenum, pname: GLenum, params: *const GLint) {
    with_context(|ctx| {
        ctx.outside_begin_end()?;
        light_index(light)?;
        let count = light_param_count(pname).ok_or(GlError::InvalidEnum)?;
        // SAFETY: as in glLightfv.
        let values =
            unsafe { read_params::<GLint, 4>(params, count) }.ok_or(GlError::InvalidValue)?;
        ctx.submit(Command::LightInt(light, pname, values))
    });
}

/// # Safety
/// `params` must be null or have room for the values of `pname`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetLightfv(light: GLenum, pname: GLenum, params: *mut GLfloat) {
    with_context(|ctx| {
        let values = ctx.get_light(light, pname)?;
        // SAFETY: GL requires room for the pname's values.
        unsafe { write_params(params, values.as_slice()) }
    });
}

/// # Safety
/// `params` must be null or have room for the values of `pname`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetLightiv(light: GLenum, pname: GLenum, params: *mut GLint) {
    with_context(|ctx| {
        let values = ctx.get_light_int(light, pname)?;
        // SAFETY: as in glGetLightfv.
        unsafe { write_params(params, values.as_slice()) }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glLightModelf(pname: GLenum, param: GLfloat) {
    submit(Command::LightModel(pname, [param, 0.0, 0.0, 0.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glLightModeli(pname: GLenum, param: GLint) {
    submit(Command::LightModelInt(pname, [param, 0, 0, 0]));
}

/// # Safety
/// `params` must be null or point to the values of `pname`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightModelfv(pname: GLenum, params: *const GLfloat) {
    with_context(|ctx| {
        ctx.outside_begin_end()?;
        let count = light_model_param_count(pname).ok_or(GlError::InvalidEnum)?;
        // SAFETY: GL requires `params` to hold the pname's values.
        let values =
            unsafe { read_params::<GLfloat, 4>(params, count) }.ok_or(GlError::InvalidValue)?;
        ctx.submit(Command::LightModel(pname, values))
    });
}

/// # Safety
/// `params` must be null or point to the values of `pname`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightModeliv(pname: GLenum, params: *const GLint) {
    with_context(|ctx| {
        ctx.outside_begin_end()?;
        let count = light_model_param_count(pname).ok_or(GlError::InvalidEnum)?;
        // SAFETY: as in glLightModelfv.
        let values =
            unsafe { read_params::<GLint, 4>(params, count) }.ok_or(GlError::InvalidValue)?;
        ctx.submit(Command::LightModelInt(pname, values))
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glMaterialf(face: GLenum, pname: GLenum, param: GLfloat) {
    with_context(|ctx| ctx.submit_material(face, pname, [param, 0.0, 0.0, 0.0]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glMateriali(face: GLenum, pname: GLenum, param: GLint) {
    submit(Command::MaterialInt(face, pname, [param, 0, 0, 0]));
}

/// # Safety
/// `params` must be null or point to the values of `pname`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMaterialfv(face: GLenum, pname: GLenum, params: *const GLfloat) {
    with_context(|ctx| {
        let count = material_param_count(pname).ok_or(GlError::InvalidEnum)?;
        // SAFETY: GL requires `params` to hold the pname's values.
        let values =
            unsafe { read_params::<GLfloat, 4>(params, count) }.ok_or(GlError::InvalidValue)?;
        ctx.submit_material(face, pname, values)
    });
}

/// # Safety
/// `params` must be null or point to the values of `pname`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMaterialiv(face: GLenum, pname: GLenum, params: *const GLint) {
    with_context(|ctx| {
        let count = material_param_count(pname).ok_or(GlError::InvalidEnum)?;
        // SAFETY: as in glMaterialfv.
        let values =
            unsafe { read_params::<GLint, 4>(params, count) }.ok_or(GlError::InvalidValue)?;
        ctx.submit(Command::MaterialInt(face, pname, values))
    });
}

/// # Safety
/// `params` must be null or have room for the values of `pname`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMaterialfv(face: GLenum, pname: GLenum, params: *mut GLfloat) {
    with_context(|ctx| {
        // Mesa brings the material up to date first (FLUSH_VERTICES, then FLUSH_CURRENT).
        ctx.flush_vertices();
        ctx.immediate.flush_current();
        let values = ctx.get_material(face, pname)?;
        // SAFETY: GL requires room for the pname's values.
        unsafe { write_params(params, values.as_slice()) }
    });
}

/// # Safety
/// `params` must be null or have room for the values of `pname`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMaterialiv(face: GLenum, pname: GLenum, params: *mut GLint) {
    with_context(|ctx| {
        // Mesa brings the material up to date first (FLUSH_VERTICES, then FLUSH_CURRENT).
        ctx.flush_vertices();
        ctx.immediate.flush_current();
        let values = ctx.get_material_int(face, pname)?;
        // SAFETY: as in glGetMaterialfv.
        unsafe { write_params(params, values.as_slice()) }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorMaterial(face: GLenum, mode: GLenum) {
    submit(Command::ColorMaterial(face, mode));
}
