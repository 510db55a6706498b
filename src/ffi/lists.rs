//! Display-list entry points: glNewList, glEndList, glCallList, glCallLists, glGenLists,
//! glDeleteLists, glIsList, glListBase, and glPushAttrib/glPopAttrib (compiled into lists).
#![allow(non_snake_case)]

use super::{submit, with_context, with_context_value};
use crate::context::GlError;
use crate::enums::*;
use crate::state::display_list::Command;
use crate::types::*;

/// glNewList.
#[unsafe(no_mangle)]
pub extern "C" fn glNewList(list: GLuint, mode: GLenum) {
    with_context(|ctx| ctx.new_list(list, mode))
}

/// glEndList.
#[unsafe(no_mangle)]
pub extern "C" fn glEndList() {
    with_context(|ctx| ctx.end_list())
}

/// glCallList: an undefined list does nothing; list 0 is GL_INVALID_VALUE when the call
/// runs (not when it is only compiled, nor when a list runs it: Mesa checks at the entry).
#[unsafe(no_mangle)]
pub extern "C" fn glCallList(list: GLuint) {
    with_context(|ctx| {
        ctx.submit(Command::CallList(list))?;
        if list == 0 && ctx.executes_commands() {
            return Err(GlError::InvalidValue);
        }
        Ok(())
    })
}

/// Read name `i` of a glCallLists array of `type_`, as Mesa converts it.
///
/// # Safety
/// `lists` must point to at least `i + 1` names of `type_`.
unsafe fn list_name(lists: *const u8, type_: GLenum, i: usize) -> u32 {
    // SAFETY: the caller guarantees the names are readable.
    unsafe {
        match type_ {
            GL_BYTE => lists.cast::<i8>().add(i).read() as i32 as u32,
            GL_UNSIGNED_BYTE => u32::from(lists.add(i).read()),
            GL_SHORT => lists.cast::<i16>().add(i).read_unaligned() as i32 as u32,
            GL_UNSIGNED_SHORT => u32::from(lists.cast::<u16>().add(i).read_unaligned()),
            GL_INT => lists.cast::<i32>().add(i).read_unaligned() as u32,
            GL_UNSIGNED_INT => lists.cast::<u32>().add(i).read_unaligned(),
            GL_FLOAT => lists.cast::<f32>().add(i).read_unaligned() as i32 as u32,
            GL_2_BYTES => {
                let p = lists.add(2 * i);
                u32::from(p.read()) * 256 + u32::from(p.add(1).read())
            }
            GL_3_BYTES => {
                let p = lists.add(3 * i);
                (u32::from(p.read()) * 256 + u32::from(p.add(1).read())) * 256
                    + u32::from(p.add(2).read())
            }
            _ => {
                let p = lists.add(4 * i);
                ((u32::from(p.read()) * 256 + u32::from(p.add(1).read())) * 256
                    + u32::from(p.add(2).read()))
                    * 256
                    + u32::from(p.add(3).read())
            }
        }
    }
}

/// glCallLists: GL_INVALID_ENUM for a bad type, GL_INVALID_VALUE for a negative count; a
/// null array does nothing (as in Mesa).
///
/// # Safety
/// `lists` must be null or point to `n` names of `type_`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glCallLists(n: GLsizei, type_: GLenum, lists: *const GLvoid) {
    with_context(|ctx| {
        if !(GL_BYTE..=GL_4_BYTES).contains(&type_) {
            return Err(GlError::InvalidEnum);
        }
        if n < 0 {
            return Err(GlError::InvalidValue);
        }
        if n == 0 || lists.is_null() {
            return Ok(());
        }
        let names: Vec<u32> = (0..n as usize)
            // SAFETY: the caller passes `n` names.
            .map(|i| unsafe { list_name(lists.cast::<u8>(), type_, i) })
            .collect();
        ctx.call_lists(&names)
    })
}

/// glGenLists.
#[unsafe(no_mangle)]
pub extern "C" fn glGenLists(range: GLsizei) -> GLuint {
    with_context_value(0, |ctx| ctx.gen_lists(range))
}

/// glDeleteLists.
#[unsafe(no_mangle)]
pub extern "C" fn glDeleteLists(list: GLuint, range: GLsizei) {
    with_context(|ctx| ctx.delete_lists(list, range))
}

/// glIsList.
#[unsafe(no_mangle)]
pub extern "C" fn glIsList(list: GLuint) -> GLboolean {
    with_context_value(GL_FALSE, |ctx| ctx.is_list(list).map(GLboolean::from))
}

/// glListBase.
#[unsafe(no_mangle)]
pub extern "C" fn glListBase(base: GLuint) {
    submit(Command::ListBase(base))
}

/// glPushAttrib.
#[unsafe(no_mangle)]
pub extern "C" fn glPushAttrib(mask: GLbitfield) {
    submit(Command::PushAttrib(mask))
}

/// glPopAttrib.
#[unsafe(no_mangle)]
pub extern "C" fn glPopAttrib() {
    submit(Command::PopAttrib)
}
