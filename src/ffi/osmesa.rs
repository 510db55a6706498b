//! The 13 functions of Mesa 22.3's `GL/osmesa.h`, with the same signatures and semantics:
//! contexts drawing into a caller's buffer: in it directly when it is RGBA with rows bottom first
//! (OSMesa's default), else copied there at glFinish/glFlush.

#![allow(non_snake_case)]

use super::{current_ptr, set_current_ptr, thread_token};
use crate::context::Context;
use crate::enums::*;
use crate::raster::framebuffer::{ColorPlane, ExternalPixels};
use crate::types::{GLboolean, GLenum, GLint, GLsizei};
use core::ffi::{c_char, c_int, c_uint, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

pub const OSMESA_COLOR_INDEX: GLenum = 0x1900;
pub const OSMESA_RGBA: GLenum = 0x1908;
pub const OSMESA_BGRA: GLenum = 0x1;
pub const OSMESA_ARGB: GLenum = 0x2;
pub const OSMESA_RGB: GLenum = 0x1907;
pub const OSMESA_BGR: GLenum = 0x4;
pub const OSMESA_RGB_565: GLenum = 0x5;
pub const OSMESA_ROW_LENGTH: GLint = 0x10;
pub const OSMESA_Y_UP: GLint = 0x11;
pub const OSMESA_WIDTH: GLint = 0x20;
pub const OSMESA_HEIGHT: GLint = 0x21;
pub const OSMESA_FORMAT: GLint = 0x22;
pub const OSMESA_TYPE: GLint = 0x23;
pub const OSMESA_MAX_WIDTH: GLint = 0x24;
pub const OSMESA_MAX_HEIGHT: GLint = 0x25;
pub const OSMESA_DEPTH_BITS: c_int = 0x30;
pub const OSMESA_STENCIL_BITS: c_int = 0x31;
pub const OSMESA_ACCUM_BITS: c_int = 0x32;
pub const OSMESA_PROFILE: c_int = 0x33;
pub const OSMESA_CORE_PROFILE: c_int = 0x34;
pub const OSMESA_COMPAT_PROFILE: c_int = 0x35;
pub const OSMESA_CONTEXT_MAJOR_VERSION: c_int = 0x36;
pub const OSMESA_CONTEXT_MINOR_VERSION: c_int = 0x37;
pub const OSMESA_MAJOR_VERSION: c_int = 11;
pub const OSMESA_MINOR_VERSION: c_int = 2;
pub const OSMESA_PATCH_VERSION: c_int = 0;

/// Largest buffer OSMesa accepts (it reports its maximum texture size).
pub const MAX_BUFFER_SIZE: GLsizei = 16384;

/// An OSMesa context: the GL context plus what OSMesa knows of the caller's buffer.
/// C sees it only as the opaque `struct osmesa_context`.
pub struct OsMesaContext {
    pub gl: Context,
    format: GLenum,
    depth_bits: u32,
    stencil_bits: u32,
    buffer: *mut u8,
    width: GLsizei,
    height: GLsizei,
    row_length: GLint,
    y_up: bool,
    ever_current: bool,
    /// The thread this context is current on (a context is current on one thread at most).
    current_on: Option<usize>,
    /// OSMesaGetDepthBuffer's private copy, refreshed at each glFinish once asked for.
    depth_copy: Option<Vec<u8>>,
}

/// C's `void (*)(void)`, what OSMesaGetProcAddress returns.
pub type OSMESAproc = Option<unsafe extern "C" fn()>;

/// The C handle of a context.
pub type OSMesaContext = *mut OsMesaContext;

fn guard<T>(default: T, f: impl FnOnce() -> T) -> T {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(default)
}

/// The depth and stencil sizes Mesa's OSMesa picks for a request (any stencil forces Z24S8).
fn chosen_bits(depth: GLint, stencil: GLint) -> (u32, u32) {
    let stencil_bits = if stencil > 0 { 8 } else { 0 };
    let depth_bits = match depth {
        d if d <= 0 => 0,
        _ if stencil > 0 => 24,
        d if d >= 24 => 24,
        _ => 16,
    };
    (depth_bits, stencil_bits)
}

fn create(format: GLenum, depth: GLint, stencil: GLint) -> OSMesaContext {
    if !matches!(
        format,
        OSMESA_RGBA | OSMESA_BGRA | OSMESA_ARGB | OSMESA_RGB | OSMESA_RGB_565
    ) {
        return core::ptr::null_mut();
    }
    let (depth_bits, stencil_bits) = chosen_bits(depth, stencil);
    let context = OsMesaContext {
        gl: Context::new(0, 0, depth_bits, stencil_bits),
        format,
        depth_bits,
        stencil_bits,
        buffer: core::ptr::null_mut(),
        width: 0,
        height: 0,
        row_length: 0,
        y_up: true,
        ever_current: false,
        current_on: None,
        depth_copy: None,
    };
    Box::into_raw(Box::new(context))
}

/// OSMesaCreateContext: `OSMesaCreateContextExt(format, 24, 8, 0, sharelist)`.
#[unsafe(no_mangle)]
pub extern "C" fn OSMesaCreateContext(format: GLenum, sharelist: OSMesaContext) -> OSMesaContext {
    OSMesaCreateContextExt(format, 24, 8, 0, sharelist)
}

/// OSMesaCreateContextExt. Display-list sharing is not supported: `sharelist` is ignored.
#[unsafe(no_mangle)]
pub extern "C" fn OSMesaCreateContextExt(
    format: GLenum,
    depthBits: GLint,
    stencilBits: GLint,
    accumBits: GLint,
    sharelist: OSMesaContext,
) -> OSMesaContext {
    let _ = (accumBits, sharelist);
    guard(core::ptr::null_mut(), || {
        create(format, depthBits, stencilBits)
    })
}

/// OSMesaCreateContextAttribs: a zero-terminated list of (attribute, value) pairs. Defaults
/// are format RGBA, no depth, stencil or accumulation; a core profile or a version above
/// 1.5 cannot be had and gives NULL.
///
/// # Safety
/// `attribList` must be null or a zero-terminated list of pairs.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaCreateContextAttribs(
    attribList: *const c_int,
    sharelist: OSMesaContext,
) -> OSMesaContext {
    let _ = sharelist;
    guard(core::ptr::null_mut(), || {
        let (mut format, mut depth, mut stencil) = (OSMESA_RGBA, 0, 0);
        let (mut major, mut minor) = (1, 0);
        if !attribList.is_null() {
            let mut i = 0;
            loop {
                // SAFETY: the list is zero-terminated and made of pairs.
                let attribute = unsafe { *attribList.add(i) };
                if attribute == 0 {
                    break;
                }
                // SAFETY: as above.
                let value = unsafe { *attribList.add(i + 1) };
                match attribute {
                    0x22 => format = value as GLenum,
                    OSMESA_DEPTH_BITS => depth = value,
                    OSMESA_STENCIL_BITS => stencil = value,
                    OSMESA_ACCUM_BITS => {}
                    OSMESA_PROFILE => {
                        if value != OSMESA_COMPAT_PROFILE {
                            return core::ptr::null_mut();
                        }
                    }
                    OSMESA_CONTEXT_MAJOR_VERSION => major = value,
                    OSMESA_CONTEXT_MINOR_VERSION => minor = value,
                    _ => return core::ptr::null_mut(),
                }
                i += 2;
            }
        }
        if major > 1 || (major == 1 && minor > 5) {
            return core::ptr::null_mut();
        }
        create(format, depth, stencil)
    })
}

/// OSMesaDestroyContext. A context current on this thread is unbound first.
///
/// # Safety
/// `ctx` must be null or a context from OSMesaCreateContext* not yet destroyed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaDestroyContext(ctx: OSMesaContext) {
    if ctx.is_null() {
        return;
    }
    guard((), || {
        if current_ptr() == ctx {
            set_current_ptr(core::ptr::null_mut());
        }
        // SAFETY: `ctx` came from Box::into_raw in `create` and is destroyed once.
        let context = unsafe { &*ctx };
        if context.current_on.is_some_and(|t| t != thread_token()) {
            // Still current on another thread: destroying it there would leave that thread
            // with a dangling context, so it is left alive (a leak, never a crash).
            return;
        }
        // SAFETY: as above.
        drop(unsafe { Box::from_raw(ctx) });
    })
}

/// OSMesaMakeCurrent: bind `ctx` to this thread, drawing into `buffer` (`width` x `height`
/// pixels of the context's format, GL_UNSIGNED_BYTE). NULL context and buffer unbind.
///
/// # Safety
/// `ctx` must be null or a live context; `buffer` must be null or hold `width` x `height`
/// pixels (rows of `OSMESA_ROW_LENGTH` pixels when set) of the context's format, and stay
/// valid while the context draws into it.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaMakeCurrent(
    ctx: OSMesaContext,
    buffer: *mut c_void,
    type_: GLenum,
    width: GLsizei,
    height: GLsizei,
) -> GLboolean {
    guard(GL_FALSE, || {
        if ctx.is_null() && buffer.is_null() {
            release_current();
            return GL_TRUE;
        }
        if ctx.is_null() || buffer.is_null() || type_ != GL_UNSIGNED_BYTE {
            return GL_FALSE;
        }
        if width < 1 || height < 1 || width > MAX_BUFFER_SIZE || height > MAX_BUFFER_SIZE {
            return GL_FALSE;
        }
        // SAFETY: the caller passes a live context.
        let context = unsafe { &mut *ctx };
        let this_thread = thread_token();
        if context.current_on.is_some_and(|t| t != this_thread) {
            return GL_FALSE;
        }
        if context.format == OSMESA_RGB_565 {
            return GL_FALSE;
        }
        if current_ptr() != ctx {
            release_current();
        }
        let in_place = context.gl.framebuffer.color.is_external();
        if context.width != width || context.height != height {
            // What was drawn for the old buffer is done first, as if drawn immediately (not
            // when that is the old buffer itself, which may be gone by now).
            if !in_place {
                context.gl.framebuffer.flush();
            }
            context.gl.framebuffer = crate::raster::Framebuffer::new(
                width as usize,
                height as usize,
                context.depth_bits,
                context.stencil_bits,
            )
            .into();
        } else if in_place && context.buffer != buffer.cast() {
            // The old buffer may be gone, so its pixels cannot come along: the new buffer's
            // stand (classic OSMesa's behaviour; Mesa 22.3 keeps the old pixels).
            // SAFETY: the caller's contract above; the buffer is RGBA in rows of `width` as
            // the old one was (same format, size and pixel-store state).
            let plane = unsafe { external_plane(buffer.cast(), width, height) };
            context.gl.framebuffer.replace_color(plane, false);
        }
        context.buffer = buffer.cast();
        context.width = width;
        context.height = height;
        if !context.ever_current {
            context.ever_current = true;
            context.gl.state.viewport = crate::state::Viewport {
                x: 0,
                y: 0,
                width,
                height,
            };
            context.gl.state.scissor = [0, 0, width, height];
        }
        context.current_on = Some(this_thread);
        set_current_ptr(ctx);
        GL_TRUE
    })
}

fn release_current() {
    let previous = current_ptr();
    if !previous.is_null() {
        // SAFETY: CURRENT holds a live context.
        let context = unsafe { &mut *previous };
        // Its recorded rasterization is done while its buffer is still bound (unless it
        // draws in the buffer itself: that may be gone before it is bound again, so the
        // work waits for the next flush).
        if !context.gl.framebuffer.color.is_external() {
            context.gl.framebuffer.flush();
        }
        context.current_on = None;
    }
    set_current_ptr(core::ptr::null_mut());
}

/// OSMesaGetCurrentContext.
#[unsafe(no_mangle)]
pub extern "C" fn OSMesaGetCurrentContext() -> OSMesaContext {
    current_ptr()
}

/// OSMesaPixelStore: OSMESA_ROW_LENGTH (pixels, >= 0) and OSMESA_Y_UP on the current context.
#[unsafe(no_mangle)]
pub extern "C" fn OSMesaPixelStore(pname: GLint, value: GLint) {
    let ctx = current_ptr();
    if ctx.is_null() {
        return;
    }
    // SAFETY: CURRENT holds a live context.
    let context = unsafe { &mut *ctx };
    match pname {
        OSMESA_ROW_LENGTH if value >= 0 => context.row_length = value,
        OSMESA_Y_UP => context.y_up = value != 0,
        _ => return context.gl.record(Err(crate::context::GlError::InvalidEnum)),
    }
    if !draws_in_place(context) && context.gl.framebuffer.color.is_external() {
        // Into the framebuffer's own memory, with the pixels (the buffer is bound, so it can
        // be read; its new layout is used from the next copy on).
        let pixels = context.width as usize * context.height as usize;
        let plane = ColorPlane::Owned(vec![[0; 4]; pixels]);
        context.gl.framebuffer.replace_color(plane, true);
    }
}

/// Whether the context's colour plane can be the user's buffer itself: RGBA bytes in rows of
/// the buffer's width, bottom first (OSMESA_Y_UP), the framebuffer's own layout. It then
/// needs no copy at glFinish.
fn draws_in_place(context: &OsMesaContext) -> bool {
    context.format == OSMESA_RGBA
        && (context.row_length == 0 || context.row_length == context.width)
        && context.y_up
        && !context.buffer.is_null()
}

/// The colour plane in the user's `buffer` of `width` x `height` RGBA pixels.
///
/// # Safety
/// `buffer` must be non-null and hold `width` x `height` RGBA pixels in rows of `width`,
/// valid while the context draws into it (MakeCurrent's contract). fixedgl touches them only
/// inside GL calls, when the caller does not.
unsafe fn external_plane(buffer: *mut u8, width: GLsizei, height: GLsizei) -> ColorPlane {
    let pixels = width as usize * height as usize;
    // SAFETY: the function's contract.
    ColorPlane::External(unsafe { ExternalPixels::new(buffer, pixels) })
}

/// OSMesaGetIntegerv.
///
/// # Safety
/// `value` must be null or point to a writable GLint.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaGetIntegerv(pname: GLint, value: *mut GLint) {
    if value.is_null() {
        return;
    }
    let result = match pname {
        OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT => Some(MAX_BUFFER_SIZE),
        _ => {
            let ctx = current_ptr();
            if ctx.is_null() {
                None
            } else {
                // SAFETY: CURRENT holds a live context.
                let context = unsafe { &*ctx };
                match pname {
                    OSMESA_WIDTH => Some(context.width),
                    OSMESA_HEIGHT => Some(context.height),
                    OSMESA_FORMAT => Some(context.format as GLint),
                    OSMESA_TYPE => Some(GL_UNSIGNED_BYTE as GLint),
                    OSMESA_ROW_LENGTH => Some(context.row_length),
                    OSMESA_Y_UP => Some(GLint::from(context.y_up)),
                    _ => None,
                }
            }
        }
    };
    if let Some(v) = result {
        // SAFETY: checked non-null; the caller provides a writable GLint.
        unsafe { value.write_unaligned(v) };
    }
}

/// OSMesaGetDepthBuffer: a private copy of the depth buffer, rows bottom to top, 2 bytes a
/// value for Z16 and 4 (Z in the low 24 bits) otherwise. GL_FALSE without a depth buffer.
///
/// # Safety
/// The out pointers must be null or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaGetDepthBuffer(
    c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    bytesPerValue: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    guard(GL_FALSE, || {
        if c.is_null() {
            return GL_FALSE;
        }
        // SAFETY: the caller passes a live context.
        let context = unsafe { &mut *c };
        let bytes_per_value = if context.depth_bits == 16 { 2 } else { 4 };
        let (w, h, pointer) = if context.depth_bits == 0 || context.width == 0 {
            (0, 0, core::ptr::null_mut())
        } else {
            let copy = context.depth_copy.insert(Vec::new());
            fill_depth_copy(&mut context.gl, copy);
            (
                context.width,
                context.height,
                copy.as_mut_ptr().cast::<c_void>(),
            )
        };
        // SAFETY: each out pointer is checked for null; the caller makes them writable.
        unsafe {
            if !width.is_null() {
                *width = w;
            }
            if !height.is_null() {
                *height = h;
            }
            if !bytesPerValue.is_null() {
                *bytesPerValue = if pointer.is_null() {
                    0
                } else {
                    bytes_per_value
                };
            }
            if !buffer.is_null() {
                *buffer = pointer;
            }
        }
        if pointer.is_null() { GL_FALSE } else { GL_TRUE }
    })
}

fn fill_depth_copy(gl: &mut Context, copy: &mut Vec<u8>) {
    let fb = gl.framebuffer.pixels();
    copy.clear();
    for row in 0..fb.height {
        for &value in &fb.depth[row * fb.width..(row + 1) * fb.width] {
            if fb.depth_bits == 16 {
                copy.extend_from_slice(&(value as u16).to_ne_bytes());
            } else {
                copy.extend_from_slice(&value.to_ne_bytes());
            }
        }
    }
}

/// OSMesaGetColorBuffer: the caller's buffer as bound by OSMesaMakeCurrent.
///
/// # Safety
/// The out pointers must be null or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaGetColorBuffer(
    c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    format: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    if c.is_null() {
        return GL_FALSE;
    }
    // SAFETY: the caller passes a live context.
    let context = unsafe { &*c };
    let bound = !context.buffer.is_null();
    // SAFETY: each out pointer is checked for null; the caller makes them writable.
    unsafe {
        if !width.is_null() {
            *width = context.width;
        }
        if !height.is_null() {
            *height = context.height;
        }
        if !format.is_null() {
            *format = context.format as GLint;
        }
        if !buffer.is_null() {
            *buffer = context.buffer.cast();
        }
    }
    if bound { GL_TRUE } else { GL_FALSE }
}

/// OSMesaGetProcAddress: the address of one of this library's `gl*` or `OSMesa*` entry
/// points by name, NULL for anything else.
///
/// # Safety
/// `funcName` must be null or a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaGetProcAddress(funcName: *const c_char) -> OSMESAproc {
    if funcName.is_null() {
        return None;
    }
    // SAFETY: the caller passes a NUL-terminated string.
    let name = unsafe { core::ffi::CStr::from_ptr(funcName) };
    let bytes = name.to_bytes();
    if !(bytes.starts_with(b"gl") || bytes.starts_with(b"OSMesa")) {
        return None;
    }
    own_symbol(name)
}

/// Look a symbol up in the object that contains this library's code, and accept it only if
/// it is defined there (not in a library it depends on).
fn own_symbol(name: &core::ffi::CStr) -> OSMESAproc {
    // SAFETY: dladdr/dlopen/dlsym are called with valid pointers and NUL-terminated strings;
    // `info` is only read after dladdr succeeds.
    unsafe {
        let mut own: libc::Dl_info = core::mem::zeroed();
        if libc::dladdr(OSMesaGetProcAddress as *const c_void, &mut own) == 0 {
            return None;
        }
        let handle = libc::dlopen(own.dli_fname, libc::RTLD_LAZY | libc::RTLD_NOLOAD);
        if handle.is_null() {
            return None;
        }
        let address = libc::dlsym(handle, name.as_ptr());
        libc::dlclose(handle);
        if address.is_null() {
            return None;
        }
        let mut found: libc::Dl_info = core::mem::zeroed();
        if libc::dladdr(address, &mut found) == 0 || found.dli_fbase != own.dli_fbase {
            return None;
        }
        Some(core::mem::transmute::<*mut c_void, unsafe extern "C" fn()>(
            address,
        ))
    }
}

/// OSMesaColorClamp: fragment colour clamping makes no difference for 8-bit buffers.
#[unsafe(no_mangle)]
pub extern "C" fn OSMesaColorClamp(enable: GLboolean) {
    let _ = enable;
}

/// OSMesaPostprocess: Mesa's post-processing filters are not provided; accepted and ignored.
///
/// # Safety
/// Nothing is dereferenced.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaPostprocess(
    osmesa: OSMesaContext,
    filter: *const c_char,
    enable_value: c_uint,
) {
    let _ = (osmesa, filter, enable_value);
}

/// Run the recorded work and, if anything was rendered since the last time, bring the user's
/// buffer up to date: copy the framebuffer there, unless its colour plane is that buffer
/// (glFinish and glFlush call this).
pub fn flush_current() {
    let ctx = current_ptr();
    if ctx.is_null() {
        return;
    }
    // SAFETY: CURRENT holds a live context.
    let context = unsafe { &mut *ctx };
    if context.gl.in_begin_end() {
        return;
    }
    context.gl.framebuffer.flush();
    if !context.gl.rendered || context.buffer.is_null() {
        return;
    }
    context.gl.rendered = false;
    if context.gl.framebuffer.color.is_external() {
        // The pixels are in the user's buffer already. The user may change them before the
        // next frame, so what the framebuffer knew of them no longer holds.
        context.gl.framebuffer.forget_color();
    } else {
        copy_to_user(context);
        if draws_in_place(context) {
            // The buffer now holds every pixel (written in the layout the pixel store gives
            // at this point, which MakeCurrent could not know yet): from here on the plane is
            // the buffer.
            // SAFETY: `draws_in_place`: the bound buffer, RGBA in rows of `width`.
            let plane = unsafe { external_plane(context.buffer, context.width, context.height) };
            context.gl.framebuffer.replace_color(plane, false);
        }
    }
    if let Some(copy) = context.depth_copy.as_mut() {
        fill_depth_copy(&mut context.gl, copy);
    }
}

/// The user's pixel of framebuffer pixel `rgba` in `format`, as 4 bytes (RGB uses the
/// first 3).
fn user_pixel(format: GLenum, [r, g, b, a]: [u8; 4]) -> [u8; 4] {
    match format {
        OSMESA_BGRA => [b, g, r, a],
        OSMESA_ARGB => [a, r, g, b],
        _ => [r, g, b, a],
    }
}

/// `dest.fill(value)`, with 32-byte stores where AVX2 is there: the baseline build stores 16
/// bytes at a time, and fills of whole planes or rows are bound by the store rate. Used for
/// the user's buffer here and for glClear (src/raster/clear.rs; this crate keeps `unsafe`,
/// which calling an AVX2 function needs, under src/ffi).
pub(crate) fn fill<T: Copy>(dest: &mut [T], value: T) {
    #[cfg(target_arch = "x86_64")]
    if crate::simd::avx2() {
        // SAFETY: AVX2 is present (checked just above).
        unsafe { fill_avx2(dest, value) };
        return;
    }
    dest.fill(value);
}

/// [`fill`] compiled for AVX2.
///
/// # Safety
/// The CPU must support AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn fill_avx2<T: Copy>(dest: &mut [T], value: T) {
    dest.fill(value);
}

fn copy_to_user(context: &mut OsMesaContext) {
    let (fb, known) = context.gl.framebuffer.pixels_and_known();
    let (width, height) = (fb.width, fb.height);
    let pixel_bytes = if context.format == OSMESA_RGB { 3 } else { 4 };
    let row_pixels = if context.row_length > 0 {
        context.row_length as usize
    } else {
        width
    };
    let stride = row_pixels * pixel_bytes;
    // Rows no draw has marked since the last clear hold the clear colour: they are filled
    // with it rather than copied (a store stream instead of a load and a store).
    let uniform = known
        .color
        .value
        .map(|rgba| user_pixel(context.format, rgba));
    // The framebuffer's rows are bottom first, as the user's with OSMESA_Y_UP.
    for mem_row in 0..height {
        let user_row = if context.y_up {
            mem_row
        } else {
            height - 1 - mem_row
        };
        // SAFETY: MakeCurrent's contract: the buffer holds `height` rows of `stride` bytes.
        let dest_row = unsafe { context.buffer.add(user_row * stride) };
        if let Some(pixel) = uniform
            && known.color.dirty().row(height - 1 - mem_row) == 0
        {
            if pixel_bytes == 4 {
                // SAFETY: as above; [u8; 4] has alignment 1, so any address is aligned.
                let dest =
                    unsafe { core::slice::from_raw_parts_mut(dest_row.cast::<[u8; 4]>(), width) };
                fill(dest, pixel);
            } else {
                // SAFETY: as above.
                let dest = unsafe { core::slice::from_raw_parts_mut(dest_row, width * 3) };
                for d in dest.chunks_exact_mut(3) {
                    d.copy_from_slice(&pixel[..3]);
                }
            }
            continue;
        }
        let source = &fb.color[mem_row * width..(mem_row + 1) * width];
        // SAFETY: as above.
        let dest = unsafe { core::slice::from_raw_parts_mut(dest_row, width * pixel_bytes) };
        match context.format {
            OSMESA_RGBA => dest.copy_from_slice(source.as_flattened()),
            OSMESA_RGB => {
                for (d, &[r, g, b, _]) in dest.chunks_exact_mut(3).zip(source) {
                    d.copy_from_slice(&[r, g, b]);
                }
            }
            format => {
                for (d, &rgba) in dest.chunks_exact_mut(4).zip(source) {
                    d.copy_from_slice(&user_pixel(format, rgba));
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ffi::gl::{glClear, glClearColor, glFinish};
    use crate::ffi::vertex::glVertex2f;

    /// The user's buffer after a frame with a clear (filled rows) and one point (copied rows),
    /// for every format, both row orders and a padded row length: each pixel is the
    /// framebuffer's in the format's byte order, and the padding is left alone.
    #[test]
    fn the_copy_to_the_user_buffer_fills_and_copies_every_format() {
        let (w, h) = (10usize, 24usize);
        for format in [OSMESA_RGBA, OSMESA_BGRA, OSMESA_ARGB, OSMESA_RGB] {
            for y_up in [true, false] {
                for row_length in [0, 13] {
                    let bytes = if format == OSMESA_RGB { 3 } else { 4 };
                    let stride = if row_length > 0 { row_length } else { w } * bytes;
                    let mut buffer = vec![0xa5u8; stride * h];
                    let ctx = OSMesaCreateContextExt(format, 16, 0, 0, core::ptr::null_mut());
                    bind(ctx, &mut buffer, (w, h));
                    OSMesaPixelStore(OSMESA_ROW_LENGTH, row_length as GLint);
                    OSMesaPixelStore(OSMESA_Y_UP, GLint::from(y_up));
                    // Twice: the second clear repeats the known colour.
                    for _ in 0..2 {
                        glClearColor(0.2, 0.4, 0.6, 0.8);
                        glClear(GL_COLOR_BUFFER_BIT);
                        crate::ffi::gl::glBegin(GL_POINTS);
                        crate::ffi::vertex::glColor3f(1.0, 0.5, 0.0);
                        glVertex2f(0.1, 0.1);
                        crate::ffi::gl::glEnd();
                        glFinish();
                    }
                    // SAFETY: `ctx` is live and current on this thread.
                    let context = unsafe { &mut *ctx };
                    let (fb, known) = context.gl.framebuffer.pixels_and_known();
                    let lit = fb.color.iter().filter(|&&p| p != fb.color[0]).count();
                    assert!(lit > 0, "the point is drawn");
                    let in_place = format == OSMESA_RGBA && y_up && row_length == 0;
                    assert_eq!(fb.color.is_external(), in_place);
                    if in_place {
                        // The plane is the buffer, and what it held is forgotten at glFinish.
                        assert_eq!(fb.color.as_ptr().cast::<u8>(), buffer.as_ptr());
                        assert_eq!(known.color.value, None);
                    } else {
                        let marked = (0..h).filter(|&y| known.color.dirty().row(y) != 0).count();
                        assert!(marked > 0 && marked < h, "rows both filled and copied");
                    }
                    for mem_row in 0..h {
                        let user_row = if y_up { mem_row } else { h - 1 - mem_row };
                        let row = &buffer[user_row * stride..(user_row + 1) * stride];
                        for x in 0..w {
                            let [r, g, b, a] = fb.color[mem_row * w + x];
                            let want: &[u8] = match format {
                                OSMESA_RGBA => &[r, g, b, a],
                                OSMESA_BGRA => &[b, g, r, a],
                                OSMESA_ARGB => &[a, r, g, b],
                                _ => &[r, g, b],
                            };
                            let got = &row[x * bytes..(x + 1) * bytes];
                            assert_eq!(got, want, "format {format} y_up {y_up} ({x}, {mem_row})");
                        }
                        assert!(row[w * bytes..].iter().all(|&b| b == 0xa5), "padding");
                    }
                    unbind_and_destroy(ctx);
                }
            }
        }
    }

    const W: usize = 64;
    const H: usize = 48;

    /// `ctx` current on `buffer`, `w` x `h` pixels of its format (in rows of the row length
    /// the test sets, which `buffer` is long enough for).
    fn bind(ctx: OSMesaContext, buffer: &mut [u8], (w, h): (usize, usize)) {
        // SAFETY: a live context and a buffer of `w` x `h` pixels, alive while bound (each
        // test unbinds before dropping it).
        let bound = unsafe {
            OSMesaMakeCurrent(
                ctx,
                buffer.as_mut_ptr().cast(),
                GL_UNSIGNED_BYTE,
                w as GLsizei,
                h as GLsizei,
            )
        };
        assert_eq!(bound, GL_TRUE);
    }

    /// An RGBA context current on `buffer` (W x H pixels).
    fn bind_rgba(ctx: OSMesaContext, buffer: &mut [u8]) {
        assert_eq!(buffer.len(), W * H * 4);
        bind(ctx, buffer, (W, H));
    }

    fn unbind_and_destroy(ctx: OSMesaContext) {
        // SAFETY: unbinding, then destroying a context made by the test.
        unsafe {
            OSMesaMakeCurrent(
                core::ptr::null_mut(),
                core::ptr::null_mut(),
                GL_UNSIGNED_BYTE,
                0,
                0,
            );
            OSMesaDestroyContext(ctx);
        }
    }

    /// A point of colour `rgb` at the window pixel (x, y) (y from the bottom).
    fn point(rgb: [f32; 3], x: usize, y: usize) {
        crate::ffi::gl::glBegin(GL_POINTS);
        crate::ffi::vertex::glColor3f(rgb[0], rgb[1], rgb[2]);
        let ndc = |v: usize, n: usize| (2.0 * v as f32 + 1.0) / n as f32 - 1.0;
        glVertex2f(ndc(x, W), ndc(y, H));
        crate::ffi::gl::glEnd();
    }

    fn pixel(buffer: &[u8], x: usize, y: usize) -> [u8; 4] {
        let i = (y * W + x) * 4;
        buffer[i..i + 4].try_into().unwrap()
    }

    /// A frame: a grey clear and a red point at (2, 1), then glFinish.
    fn frame() {
        glClearColor(0.5, 0.5, 0.5, 1.0);
        glClear(GL_COLOR_BUFFER_BIT);
        point([1.0, 0.0, 0.0], 2, 1);
        glFinish();
    }

    /// What the user writes into an in-place buffer between frames is gone after the next
    /// frame's clear, as with a copy at glFinish (the clear does not count on the pixels it
    /// stored the frame before).
    #[test]
    fn an_in_place_clear_overwrites_what_the_user_wrote() {
        let mut buffer = vec![0u8; W * H * 4];
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, core::ptr::null_mut());
        bind_rgba(ctx, &mut buffer);
        // (The first glFinish copies; the plane is the buffer from then on.)
        frame();
        frame();
        let first = buffer.clone();
        assert_eq!(pixel(&first, 2, 1), [255, 0, 0, 255]);
        assert_eq!(pixel(&first, 5, 4), [128, 128, 128, 255]);
        buffer.fill(0x11);
        frame();
        assert_eq!(buffer, first);
        unbind_and_destroy(ctx);
    }

    /// A new buffer starts black (llvmpipe's fresh render target), whatever it held, and the
    /// row order can change while it is bound: the pixels come along either way.
    #[test]
    fn in_place_pixels_start_black_and_survive_a_change_of_row_order() {
        let mut buffer = vec![0xa5u8; W * H * 4];
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, core::ptr::null_mut());
        bind_rgba(ctx, &mut buffer);
        point([0.0, 1.0, 0.0], 1, 0);
        glFinish();
        assert_eq!(pixel(&buffer, 1, 0), [0, 255, 0, 255]);
        assert!(
            (0..W * H)
                .filter(|&i| i != 1)
                .all(|i| pixel(&buffer, i % W, i / W) == [0; 4])
        );
        // Rows top first: the plane moves into the framebuffer's memory with its pixels.
        OSMesaPixelStore(OSMESA_Y_UP, 0);
        point([0.0, 0.0, 1.0], 3, 2);
        glFinish();
        assert_eq!(pixel(&buffer, 1, H - 1), [0, 255, 0, 255]);
        assert_eq!(pixel(&buffer, 3, H - 1 - 2), [0, 0, 255, 255]);
        // And back into the buffer, bottom first again.
        OSMesaPixelStore(OSMESA_Y_UP, 1);
        point([1.0, 1.0, 0.0], 4, 4);
        glFinish();
        assert_eq!(pixel(&buffer, 1, 0), [0, 255, 0, 255]);
        assert_eq!(pixel(&buffer, 3, 2), [0, 0, 255, 255]);
        assert_eq!(pixel(&buffer, 4, 4), [255, 255, 0, 255]);
        unbind_and_destroy(ctx);
    }

    /// glReadPixels into the buffer that is the colour plane reads the pixels as they were
    /// before it wrote any: here rows 0..H-1 into rows 1..H of the buffer, which read in
    /// place would copy row 0 upwards.
    #[test]
    fn reading_an_in_place_buffer_into_itself_reads_the_pixels_as_they_were() {
        let mut buffer = vec![0u8; W * H * 4];
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, core::ptr::null_mut());
        bind_rgba(ctx, &mut buffer);
        frame();
        frame();
        let image = buffer.clone();
        let row = W * 4;
        // SAFETY: from the second row on, the buffer holds the (H - 1) rows read.
        unsafe {
            crate::ffi::gl::glReadPixels(
                0,
                0,
                W as GLsizei,
                (H - 1) as GLsizei,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                buffer.as_mut_ptr().add(row).cast(),
            );
        }
        assert_eq!(crate::ffi::gl::glGetError(), GL_NO_ERROR);
        assert_eq!(buffer[..row], image[..row]);
        assert_eq!(buffer[row..], image[..(H - 1) * row]);
        assert_eq!(pixel(&buffer, 2, 2), [255, 0, 0, 255]);
        unbind_and_destroy(ctx);
    }

    /// Binding another buffer of the same size leaves the old one alone (it may be freed by
    /// then): work drawn but not yet finished goes to the new buffer at its glFinish.
    #[test]
    fn rebinding_an_in_place_context_leaves_the_old_buffer_alone() {
        let mut old = vec![0u8; W * H * 4];
        let mut new = vec![0x33u8; W * H * 4];
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, core::ptr::null_mut());
        bind_rgba(ctx, &mut old);
        frame();
        // Drawn for the old buffer, not finished.
        glClearColor(0.0, 0.0, 1.0, 1.0);
        glClear(GL_COLOR_BUFFER_BIT);
        point([0.0, 1.0, 0.0], 0, 0);
        let kept = old.clone();
        bind_rgba(ctx, &mut new);
        old.fill(0x77);
        glFinish();
        assert!(old.iter().all(|&b| b == 0x77), "the old buffer was touched");
        assert_eq!(pixel(&new, 0, 0), [0, 255, 0, 255]);
        assert_eq!(pixel(&new, 5, 5), [0, 0, 255, 255]);
        assert_eq!(pixel(&kept, 2, 1), [255, 0, 0, 255]);
        unbind_and_destroy(ctx);
    }
}
