//! The current context as each thread sees it, through the process-wide copy that the first
//! thread to make a context current reads instead of its thread-local (`ffi::fast_current`):
//! a thread with no current context sees none, even one that reuses the thread pointer of an
//! owner that exited with its context still current; once two threads have contexts current,
//! each sees its own. One test in its own process: the copy is claimed once per process.

use fixedgl::enums::*;
use fixedgl::ffi::gl;
use fixedgl::ffi::osmesa::{
    OSMESA_RGBA, OSMesaContext, OSMesaCreateContextExt, OSMesaGetCurrentContext, OSMesaMakeCurrent,
};

/// A context made current on this thread with a `size` x `size` buffer (leaked: the buffer
/// must outlive the context, which may stay current on a thread that exits).
fn make_current(size: i32) -> OSMesaContext {
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, core::ptr::null_mut());
    assert!(!ctx.is_null());
    let buffer = vec![0u8; (size * size * 4) as usize].leak();
    // SAFETY: a live context and a buffer of size x size RGBA pixels that is never freed.
    let made = unsafe {
        OSMesaMakeCurrent(
            ctx,
            buffer.as_mut_ptr().cast(),
            GL_UNSIGNED_BYTE,
            size,
            size,
        )
    };
    assert_eq!(made, GL_TRUE);
    ctx
}

/// GL_VIEWPORT as this thread's GL calls see it; `None` when the call did nothing (no
/// current context).
fn viewport() -> Option<[i32; 4]> {
    let mut values = [-7; 4];
    // SAFETY: four GLints.
    unsafe { gl::glGetIntegerv(GL_VIEWPORT, values.as_mut_ptr()) };
    (values != [-7; 4]).then_some(values)
}

/// The thread's pthread_t, which glibc makes the thread pointer the copy's owner is known by.
fn thread_id() -> usize {
    // SAFETY: no preconditions.
    unsafe { libc::pthread_self() as usize }
}

#[test]
fn every_thread_sees_its_own_current_context() {
    // An owner that exits with its context current (thread A), then threads spawned after it,
    // the first of which glibc gives A's cached stack and so A's thread pointer.
    let (ctx_a, owner_id) = std::thread::spawn(|| {
        let ctx = make_current(24);
        assert_eq!(viewport(), Some([0, 0, 24, 24]));
        (ctx as usize, thread_id())
    })
    .join()
    .unwrap();
    let mut reused = 0;
    for _ in 0..20 {
        let (seen, current, id) =
            std::thread::spawn(|| (viewport(), OSMesaGetCurrentContext() as usize, thread_id()))
                .join()
                .unwrap();
        assert_eq!(seen, None, "a thread without a context saw one");
        assert_eq!(current, 0);
        reused += usize::from(id == owner_id);
    }
    assert!(
        reused > 0,
        "no later thread reused the exited owner's thread pointer: the case is not exercised"
    );
    assert_ne!(ctx_a, 0);

    // This thread claims the copy, then a second thread makes its own context current.
    assert_eq!(viewport(), None);
    let ctx_main = make_current(40);
    assert_eq!(viewport(), Some([0, 0, 40, 40]));
    let (first, other) = std::thread::spawn(|| {
        let before = viewport();
        let ctx = make_current(56);
        (
            before,
            (viewport(), OSMesaGetCurrentContext() as usize, ctx as usize),
        )
    })
    .join()
    .unwrap();
    assert_eq!(first, None, "the second thread saw the first one's context");
    assert_eq!(other.0, Some([0, 0, 56, 56]));
    assert_eq!(other.1, other.2);
    assert_eq!(viewport(), Some([0, 0, 40, 40]));
    assert_eq!(OSMesaGetCurrentContext(), ctx_main);

    // Unbinding and binding again on this thread after the copy was given up.
    // SAFETY: null context and buffer unbind.
    let unbound =
        unsafe { OSMesaMakeCurrent(core::ptr::null_mut(), core::ptr::null_mut(), 0, 0, 0) };
    assert_eq!(unbound, GL_TRUE);
    assert_eq!(viewport(), None);
    let again = make_current(32);
    assert_eq!(viewport(), Some([0, 0, 32, 32]));
    assert_eq!(OSMesaGetCurrentContext(), again);
}
