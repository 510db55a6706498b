//! The C ABI: every `extern "C"` function of the library, and nearly all of its `unsafe`.
//!
//! Each entry point is a thin shim: read the raw arguments, find the current context, call
//! safe Rust, record the GL error. No panic crosses the boundary ([`with_context`] catches
//! it and records GL_OUT_OF_MEMORY-like failure as GL_INVALID_OPERATION); without a current
//! context every call is a no-op; a null pointer where GL needs one is GL_INVALID_VALUE.
//!
//! **Display lists.** A command that GL compiles into display lists (GL 1.5 §5.4: all but
//! queries, client state, glReadPixels, glPixelStore, glFlush/glFinish, glGen/Delete/IsList,
//! glNewList/glEndList, glFeedbackBuffer/glSelectBuffer/glRenderMode) must not call its
//! `Context` method directly: read its pointer arguments first, build a
//! [`Command`](crate::state::display_list::Command) (add a variant and its arm in
//! `Context::execute_state` for a new command) and pass it to [`submit`] (or
//! `ctx.submit(command)` inside [`with_context`]), which records it while a list is being
//! compiled and runs it otherwise. Commands that execute immediately keep calling `Context`
//! methods. Vertex array draws are dereferenced into commands (`arrays.rs`).

pub mod arrays;
pub mod convert;
pub mod fragment;
pub mod gl;
pub mod lighting;
pub mod lists;
pub mod osmesa;
pub mod stubs;
pub mod vertex;

use crate::context::{Context, GlError, GlResult};
use core::cell::Cell;
use std::panic::{AssertUnwindSafe, catch_unwind};

thread_local! {
    /// The context current on this thread (owned by its OSMesa handle), or null.
    static CURRENT: Cell<*mut osmesa::OsMesaContext> = const { Cell::new(core::ptr::null_mut()) };
}

fn current_ptr() -> *mut osmesa::OsMesaContext {
    fast_current::get().unwrap_or_else(|| CURRENT.with(|c| c.get()))
}

/// A token unique to each live thread (the address of its CURRENT slot), cheaper than
/// `std::thread::current()` and allocation-free.
fn thread_token() -> usize {
    CURRENT.with(|c| c as *const Cell<*mut osmesa::OsMesaContext> as usize)
}

fn set_current_ptr(ctx: *mut osmesa::OsMesaContext) {
    CURRENT.with(|c| c.set(ctx));
    fast_current::set(ctx);
}

/// A copy of one thread's current context outside thread-local storage, for the per-vertex
/// calls. A `thread_local!` in a shared library is reached through __tls_get_addr (the
/// general-dynamic model): a call on every GL command, around which the caller spills its
/// float arguments. The initial-exec model Mesa uses would need all of the library's
/// thread-locals in the static TLS block, which a program that dlopens us late (PyOpenGL)
/// may not have room for. So the first thread to make a context current owns this slot,
/// identified by its thread pointer (one fs-relative load); it alone writes the slot, so the
/// slot always equals its CURRENT. Once another thread makes a context current the slot is
/// given up for good (every thread then reads CURRENT), and the owner gives it up when it
/// exits (a later thread may reuse its thread pointer).
#[cfg(all(target_arch = "x86_64", target_os = "linux"))]
mod fast_current {
    use super::osmesa::OsMesaContext;
    use core::sync::atomic::{AtomicPtr, AtomicUsize, Ordering::Relaxed};

    /// No thread owns the slot yet (no thread pointer is 0).
    const UNCLAIMED: usize = 0;
    /// Contexts have been current on two threads: the slot is not used again (nor is a
    /// thread pointer ever 1: they are aligned).
    const GIVEN_UP: usize = 1;

    /// The owner's thread pointer, [`UNCLAIMED`] or [`GIVEN_UP`].
    static OWNER: AtomicUsize = AtomicUsize::new(UNCLAIMED);
    /// The owner's current context (written by the owner only).
    static CONTEXT: AtomicPtr<OsMesaContext> = AtomicPtr::new(core::ptr::null_mut());

    /// This thread's thread pointer: fs:0 holds the thread control block's own address on
    /// x86_64 Linux (glibc and musl), unique to each live thread.
    #[inline(always)]
    fn thread_pointer() -> usize {
        let pointer: usize;
        // SAFETY: reads the first word of this thread's control block, which the C library
        // keeps pointing at itself for the thread's whole life.
        unsafe {
            core::arch::asm!(
                "mov {p}, qword ptr fs:[0]",
                p = out(reg) pointer,
                options(nostack, preserves_flags, readonly, pure),
            );
        }
        pointer
    }

    /// The current context when this thread owns the slot.
    #[inline(always)]
    pub fn get() -> Option<*mut OsMesaContext> {
        (OWNER.load(Relaxed) == thread_pointer()).then(|| CONTEXT.load(Relaxed))
    }

    /// This thread's CURRENT was just set to `ctx`.
    pub fn set(ctx: *mut OsMesaContext) {
        let me = thread_pointer();
        let owner = OWNER.load(Relaxed);
        if owner == me {
            CONTEXT.store(ctx, Relaxed);
        } else if owner == UNCLAIMED && !ctx.is_null() && OwnerExit::arm() {
            // Claimed first: only the owner reads CONTEXT, and not before this returns.
            if OWNER
                .compare_exchange(UNCLAIMED, me, Relaxed, Relaxed)
                .is_ok()
            {
                CONTEXT.store(ctx, Relaxed);
            } else {
                OWNER.store(GIVEN_UP, Relaxed);
            }
        } else if owner != GIVEN_UP && !ctx.is_null() {
            OWNER.store(GIVEN_UP, Relaxed);
        }
    }

    /// Gives the slot back when the thread that armed it exits.
    struct OwnerExit;

    impl OwnerExit {
        /// Arm this thread's exit hook; false when its thread-locals are already gone.
        fn arm() -> bool {
            thread_local! {
                static HOOK: OwnerExit = const { OwnerExit };
            }
            HOOK.try_with(|_| ()).is_ok()
        }
    }

    impl Drop for OwnerExit {
        fn drop(&mut self) {
            let _ = OWNER.compare_exchange(thread_pointer(), UNCLAIMED, Relaxed, Relaxed);
        }
    }
}

/// Elsewhere every thread reads CURRENT.
#[cfg(not(all(target_arch = "x86_64", target_os = "linux")))]
mod fast_current {
    use super::osmesa::OsMesaContext;

    #[inline(always)]
    pub fn get() -> Option<*mut OsMesaContext> {
        None
    }

    pub fn set(_ctx: *mut OsMesaContext) {}
}

/// Run a GL command on the current context and record its error. Without a current context
/// this does nothing; a panic is caught and recorded as GL_INVALID_OPERATION.
#[inline]
pub fn with_context<F: FnOnce(&mut Context) -> GlResult>(f: F) {
    with_context_value((), f)
}

/// Run or record (while a display list is being compiled) a compilable command.
#[inline]
pub fn submit(command: crate::state::display_list::Command) {
    with_context(|ctx| ctx.submit(command))
}

/// Like [`with_context`] for commands that return a value: `default` without a context, on
/// an error or on a panic.
#[inline]
pub fn with_context_value<T, F: FnOnce(&mut Context) -> GlResult<T>>(default: T, f: F) -> T {
    let ptr = current_ptr();
    if ptr.is_null() {
        return default;
    }
    // SAFETY: CURRENT only ever holds a live context made current on this thread; a context
    // is unbound from its thread before it is destroyed, and is current on one thread only.
    let osmesa = unsafe { &mut *ptr };
    let ctx = &mut osmesa.gl;
    let result =
        catch_unwind(AssertUnwindSafe(|| f(&mut *ctx))).unwrap_or(Err(GlError::InvalidOperation));
    result.unwrap_or_else(|error| {
        ctx.record(Err(error));
        default
    })
}

/// Read `count` (at most `N`) values from a C array; the rest of the result is the default.
/// None when `ptr` is null and `count > 0`.
///
/// # Safety
/// `ptr` must be null or point to at least `count` readable values of `T`.
#[inline]
pub unsafe fn read_params<T: Copy + Default, const N: usize>(
    ptr: *const T,
    count: usize,
) -> Option<[T; N]> {
    if count == 0 {
        return Some([T::default(); N]);
    }
    if ptr.is_null() {
        return None;
    }
    // Element by element into a fixed array (not a copy of `count` values, which becomes a
    // memcpy whose narrow stores the caller's wide loads of the array then wait for: measured
    // on glMaterialfv inside glBegin/glEnd). The reads are volatile where the array is
    // aligned, as C arrays of these types are: the compiler would merge plain ones into one
    // wide load, which waits for the program's narrow stores of the values it has just
    // computed (time samples: half of glMaterialfv's on light_material_in_begin_end).
    let aligned = ptr.is_aligned();
    Some(core::array::from_fn(|i| {
        if i < count {
            // SAFETY: the caller guarantees `count` readable values; the volatile read only
            // where `ptr`, and so every element, is aligned.
            unsafe {
                if aligned {
                    ptr.add(i).read_volatile()
                } else {
                    ptr.add(i).read_unaligned()
                }
            }
        } else {
            T::default()
        }
    }))
}

/// Write `values` to a C array; GL_INVALID_VALUE when `ptr` is null.
///
/// # Safety
/// `ptr` must be null or point to room for `values.len()` values of `T`.
#[inline]
pub unsafe fn write_params<T: Copy>(ptr: *mut T, values: &[T]) -> GlResult {
    if values.is_empty() {
        return Ok(());
    }
    if ptr.is_null() {
        return Err(GlError::InvalidValue);
    }
    for (i, value) in values.iter().enumerate() {
        // SAFETY: the caller guarantees room for `values.len()` values.
        unsafe { ptr.add(i).write_unaligned(*value) };
    }
    Ok(())
}

/// Forks that made this process a child, counted from the first call (a `pthread_atfork`
/// child handler registered then): a thread started before the count last changed does
/// not exist in this process. A load, where `getpid` per batch cost 72 ns.
pub(crate) fn forks() -> u32 {
    use std::sync::Once;
    use std::sync::atomic::{AtomicU32, Ordering};
    static FORKS: AtomicU32 = AtomicU32::new(0);
    static HANDLER: Once = Once::new();
    extern "C" fn count_fork() {
        FORKS.fetch_add(1, Ordering::Relaxed);
    }
    // SAFETY: the handler only adds to an atomic, which is async-signal-safe, as a child
    // handler must be.
    HANDLER.call_once(|| unsafe {
        libc::pthread_atfork(None, None, Some(count_fork));
    });
    FORKS.load(Ordering::Relaxed)
}
