//! C entry points of the lighting commands: glLight*, glGetLight*, glLightModel*,
//! glMaterial*, glGetMaterial* and glColorMaterial. Each reads as many values as its pname
//! needs (an unknown pname is GL_INVALID_ENUM before the pointer is touched) and calls the
//! safe `Context` method; scalar forms pass `[param, 0, 0, 0]` as Mesa does.

use crate::context::GlError;
use crate::ffi::{read_params, submit, with_context, write_params};
use crate::state::display_list::Command;
use crate::state::lighting::{
    MaterialProperty, light_index, light_model_param_count, light_param_count, material_param_count,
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
        let property = MaterialProperty::from_gl(pname).ok_or(GlError::InvalidEnum)?;
        // SAFETY: GL requires `params` to hold the pname's values.
        let values = unsafe { read_params::<GLfloat, 4>(params, property.count()) }
            .ok_or(GlError::InvalidValue)?;
        ctx.submit_material_decoded(face, pname, property, values)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::enums::*;
    use crate::ffi::gl::{glBegin, glEnd, glGetError};
    use crate::ffi::lists::{glCallList, glEndList, glNewList};
    use crate::ffi::osmesa::{
        OSMESA_RGBA, OSMesaCreateContextExt, OSMesaDestroyContext, OSMesaMakeCurrent,
    };
    use crate::ffi::vertex::glVertex3f;

    fn front(pname: GLenum) -> [f32; 4] {
        let mut got = [-1.0f32; 4];
        // SAFETY: four floats, at least as many as any pname writes.
        unsafe { glGetMaterialfv(GL_FRONT, pname, got.as_mut_ptr()) };
        got
    }

    /// glMaterialfv decodes its pname once (to know how many values to read) and passes the
    /// property on: its errors, their order and its effects outside and inside glBegin/glEnd
    /// and in a display list are those of the general path.
    #[test]
    fn glmaterialfv_errors_and_effects() {
        let mut buffer = vec![0u8; 8 * 8 * 4];
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, core::ptr::null_mut());
        // SAFETY: a live context and an 8x8 RGBA buffer.
        let bound =
            unsafe { OSMesaMakeCurrent(ctx, buffer.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 8, 8) };
        assert_eq!(bound, GL_TRUE);
        let diffuse = [0.25f32, 0.5, 0.75, 1.0];
        let call = |face: GLenum, pname: GLenum, params: *const f32| {
            // SAFETY: null or four floats.
            unsafe { glMaterialfv(face, pname, params) };
            glGetError()
        };
        assert_eq!(call(GL_FRONT, GL_LIGHT0, diffuse.as_ptr()), GL_INVALID_ENUM);
        assert_eq!(
            call(GL_LIGHT0, GL_DIFFUSE, diffuse.as_ptr()),
            GL_INVALID_ENUM
        );
        // The values are read before the face is checked, as before.
        assert_eq!(
            call(GL_LIGHT0, GL_DIFFUSE, core::ptr::null()),
            GL_INVALID_VALUE
        );
        assert_eq!(
            call(GL_FRONT, GL_SHININESS, [200.0f32].as_ptr()),
            GL_INVALID_VALUE
        );
        assert_eq!(
            front(GL_DIFFUSE),
            [0.8, 0.8, 0.8, 1.0],
            "errors change nothing"
        );
        assert_eq!(call(GL_FRONT, GL_DIFFUSE, diffuse.as_ptr()), GL_NO_ERROR);
        assert_eq!(front(GL_DIFFUSE), diffuse);
        assert_eq!(
            call(GL_FRONT, GL_SHININESS, [42.0f32].as_ptr()),
            GL_NO_ERROR
        );
        assert_eq!(front(GL_SHININESS)[0], 42.0);
        // Inside glBegin/glEnd: current after glEnd.
        let specular = [0.1f32, 0.2, 0.3, 0.4];
        glBegin(GL_TRIANGLES);
        glVertex3f(0.0, 0.0, 0.0);
        // SAFETY: four floats.
        unsafe { glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular.as_ptr()) };
        glVertex3f(1.0, 0.0, 0.0);
        glVertex3f(0.0, 1.0, 0.0);
        glEnd();
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert_eq!(front(GL_SPECULAR), specular);
        // Compiled into a list: nothing changes until the list is called.
        let emission = [0.5f32, 0.0, 0.25, 1.0];
        glNewList(1, GL_COMPILE);
        // SAFETY: four floats.
        unsafe { glMaterialfv(GL_FRONT, GL_EMISSION, emission.as_ptr()) };
        glEndList();
        assert_eq!(front(GL_EMISSION), [0.0, 0.0, 0.0, 1.0]);
        glCallList(1);
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert_eq!(front(GL_EMISSION), emission);
        // SAFETY: null context and buffer unbind; then the context is destroyed once.
        unsafe {
            OSMesaMakeCurrent(core::ptr::null_mut(), core::ptr::null_mut(), 0, 0, 0);
            OSMesaDestroyContext(ctx);
        }
    }
}
