//! The draw thread. A batch whose triangles go straight to setup (no vertex outside, polygon
//! fill, no per-pixel lighting) is handed over, once its vertices are lit and in window space,
//! to a second thread that assembles, sets up and rasterizes it while the calling thread
//! lights the next batch. The thread takes the batches one at a time in submission order,
//! through the code the calling thread would have run, into the same target, so the pixels
//! are the same; anything else that touches the target first waits until the thread has
//! finished every batch it was given.
//!
//! glClear goes to the thread too, in order, so the pixels stay in its core's cache; a flush
//! runs the recorded work on the caller (with helpers when there is much of it), after the
//! thread's batches. A context hands batches over only in frames with enough lit vertex work
//! ([`FRAME_WORK`]): below that, the hand-over and the pixels moving between caches cost more
//! than the overlap gains.
//!
//! The hand-over is a ring of [`SLOTS`] batches between two counters. Only the caller writes
//! `submitted`; only the thread writes `done`. Slot `i % SLOTS` belongs to the thread while
//! `done <= i < submitted`, else to the caller, and the target belongs to the thread while
//! `done < submitted`, else to the caller. Vertices cross in the compact form the plan needs
//! ([`CompactVertex`]) or, when the plan needs more, in a buffer swapped with the caller's.
//! Both sides spin (yielding now and then) for up to a millisecond before they park: a batch
//! is a few microseconds of work, and waking a parked thread took tens of microseconds here.
//! The thread keeps off the caller's CPU (see [`crate::threads::CpuSet::keep_to_one_but`]).

use std::cell::UnsafeCell;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, OnceLock};
use std::thread::{JoinHandle, Thread};
use std::time::{Duration, Instant};

use super::Primitive;
use super::clip::ClippedPolygon;
use super::stage::StageConfig;
use crate::raster::framebuffer::{BufferLayout, ColorPlane, KnownContents, TrackedTarget};
use crate::raster::{ClearParams, Framebuffer, RasterPlan, WindowVertex};

/// Batches that may wait for the thread.
const SLOTS: usize = 8;
/// The lit vertex work of a frame (vertices x (1 + 2 x enabled lights) of its lit batches,
/// half of it for plans whose vertices cannot cross in [`CompactVertex`] form) from which its
/// batches go to the draw thread. Below it the overlap does not pay for the hand-over and for
/// the pixels moving between the cores' caches. On two threads, every batch handed over:
/// light_fig6_flat (1260) took 1.23 of its time, light_two_sided (1878, two-sided) 1.04,
/// frag_lit_fog_blend (3678, fog) 1.03; dlist_gears (3672) 0.88, light_fig3_ambient_one_light
/// (4920) 0.86, light_fig5_high_shininess (7056) 0.83. Unlit vertices cost the caller too
/// little to count (mesh_jitter_flat: 1.19, prim_quads_smooth 1.2).
const FRAME_WORK: usize = 3072;
/// How long a waiting caller spins before it parks: much longer than a batch takes, since
/// waking a parked thread took tens of microseconds here (parking after 50 us cost
/// light_attenuation 1.5 of its time).
const CALLER_SPIN: Duration = Duration::from_millis(1);
/// How long the idle thread looks for the next batch before it parks.
const IDLE_SPIN: Duration = Duration::from_millis(1);

/// What a slot asks of the thread. (A slot holds one, so the variants' sizes do not matter.)
#[derive(Default)]
#[allow(clippy::large_enum_variant)]
pub(crate) enum Work {
    #[default]
    Nothing,
    /// The primitive stage and rasterization of a batch's vertices, which take the direct
    /// route to setup, under the stage's and the rasterizer's plans: in `compact` when the
    /// plan reads only what it holds, else in `window`.
    Draw {
        config: StageConfig,
        plan: RasterPlan,
        primitive: Primitive,
        compact: bool,
    },
    /// The listed triangles (assembled, snapped and culled by the caller) of a batch whose
    /// vertices are in `compact`, under the rasterizer's plan.
    Triangles {
        flat: bool,
        plan: RasterPlan,
    },
    Clear(ClearParams),
}

/// One slot of the ring: the work and the window vertices of a batch. `window` is swapped
/// with the caller's, so it keeps its capacity; `compact` is written by the caller.
#[derive(Default)]
pub(crate) struct Batch {
    pub work: Work,
    pub compact: Vec<CompactVertex>,
    pub window: Vec<WindowVertex>,
    /// The snapped positions of the batch's vertices (the thread's, or the caller's for
    /// [`Work::Triangles`]).
    pub snapped: Vec<[i32; 2]>,
    /// For [`Work::Triangles`]: vertex indices and facing.
    pub triangles: Vec<([u32; 3], bool)>,
    /// The caller's floating-point result settings ([`crate::threads::float_settings`]), so
    /// that the batch is drawn as on the caller.
    pub float_settings: u32,
}

/// What a plan without two-sided lighting, colour sum or fog reads of a window vertex: its
/// position, 1/w and front colour, a quarter of a [`WindowVertex`]. Batches cross to the
/// other core's cache in this form: at full size, the misses on the vertices cost the thread
/// more than drawing them.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct CompactVertex {
    position: [f32; 4],
    color: [f32; 4],
}

impl CompactVertex {
    /// Whether batches under `plan` can cross in compact form.
    pub fn suits(plan: &RasterPlan) -> bool {
        !plan.two_side && !plan.color_sum && plan.fragment.fog.is_none()
    }

    pub fn of(v: &WindowVertex) -> CompactVertex {
        CompactVertex {
            position: [v.x, v.y, v.z, v.inv_w],
            color: v.color[0],
        }
    }

    /// Write the fields `self` holds into `v` (the others stay as they are: unread).
    pub fn unpack_into(&self, v: &mut WindowVertex) {
        [v.x, v.y, v.z, v.inv_w] = self.position;
        v.color[0] = self.color;
    }
}

/// A value alone in its cache lines (two, for the adjacent-line prefetcher): the counters
/// are read in a spin loop by one thread while the other writes what sits beside them.
#[derive(Default)]
#[repr(align(128))]
struct Alone<T>(T);

impl<T> core::ops::Deref for Alone<T> {
    type Target = T;
    fn deref(&self) -> &T {
        &self.0
    }
}

struct Shared {
    target: Alone<UnsafeCell<TrackedTarget>>,
    slots: [Alone<UnsafeCell<Batch>>; SLOTS],
    /// Batches handed over so far.
    submitted: Alone<AtomicUsize>,
    /// Batches the thread has finished.
    done: Alone<AtomicUsize>,
    /// The thread is parked or about to park (the caller must unpark it).
    sleeping: Alone<AtomicBool>,
    /// The caller is parked or about to park until `done` moves (the thread must unpark
    /// `caller`).
    caller_waiting: Alone<AtomicBool>,
    caller: Mutex<Option<Thread>>,
    /// The CPU the caller last handed over from (`usize::MAX`: unknown).
    caller_cpu: Alone<AtomicUsize>,
    /// The thread flushed recorded work on several threads (the queue was full of big
    /// primitives) since the caller last looked.
    raster_bound: AtomicBool,
    stop: AtomicBool,
}

// SAFETY: the target and each slot are reached by one thread at a time, as the module comment
// sets out: the thread only within `done..submitted`, read with acquire ordering after the
// caller's release of `submitted`, and the caller only outside it, after the thread's release
// of `done`. Both are `Send`.
unsafe impl Sync for Shared {}

/// `FIXEDGL_DRAW_THREAD`: 1 (the default when `FIXEDGL_THREADS` allows more than one thread)
/// hands batches to a draw thread as [`DrawTarget::can_hand_over`] says; 0 draws on the
/// calling thread only; 2 hands every batch over, 3 too with the caller assembling every
/// compact one (tests).
fn draw_thread_mode() -> usize {
    static MODE: OnceLock<usize> = OnceLock::new();
    if crate::threads::thread_count() > 1 {
        crate::threads::env_usize(&MODE, "FIXEDGL_DRAW_THREAD", 1)
    } else {
        0
    }
}

/// A context's drawing buffer ([`TrackedTarget`]) and the thread that may draw into it. The
/// methods are the target's, each after waiting for the thread; [`DrawTarget::layout`] does not
/// wait.
pub struct DrawTarget {
    shared: Arc<Shared>,
    thread: Option<JoinHandle<()>>,
    /// [`crate::ffi::forks`] when the thread started (a child of `fork` has no such thread).
    thread_forks: u32,
    /// [`draw_thread_mode`], for this target.
    mode: usize,
    /// Lit vertex work since the last flush.
    frame_work: usize,
    /// The frame before the last flush had [`FRAME_WORK`].
    pipelined: bool,
    /// The target's count of flushes on several threads at the end of the last frame.
    parallel_flushes: u64,
    /// The thread could not be started: draw on the calling thread.
    no_thread: bool,
    layout: BufferLayout,
}

impl core::fmt::Debug for DrawTarget {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("DrawTarget")
            .field("layout", &self.layout)
            .field("thread", &self.thread.is_some())
            .finish()
    }
}

impl Default for DrawTarget {
    fn default() -> DrawTarget {
        DrawTarget::new(Framebuffer::default())
    }
}

impl From<Framebuffer> for DrawTarget {
    fn from(fb: Framebuffer) -> DrawTarget {
        DrawTarget::new(fb)
    }
}

impl core::ops::Deref for DrawTarget {
    type Target = Framebuffer;
    /// The buffer, after the thread's batches; its pixels may be behind the recorded work.
    fn deref(&self) -> &Framebuffer {
        self.target()
    }
}

impl DrawTarget {
    /// `fb`, whose contents are taken as unknown; the thread starts with the first batch.
    pub fn new(fb: Framebuffer) -> DrawTarget {
        let layout = BufferLayout::from(&fb);
        DrawTarget {
            shared: Arc::new(Shared {
                target: Alone(UnsafeCell::new(TrackedTarget::new(fb))),
                slots: Default::default(),
                submitted: Alone::default(),
                done: Alone::default(),
                sleeping: Alone::default(),
                caller_waiting: Alone::default(),
                caller: Mutex::new(None),
                caller_cpu: Alone(AtomicUsize::new(usize::MAX)),
                raster_bound: AtomicBool::new(false),
                stop: AtomicBool::new(false),
            }),
            thread: None,
            thread_forks: 0,
            mode: draw_thread_mode(),
            frame_work: 0,
            pipelined: false,
            parallel_flushes: 0,
            no_thread: false,
            layout,
        }
    }

    /// `fb` under draw-thread mode `mode` ([`draw_thread_mode`]), whatever the environment
    /// says.
    #[cfg(test)]
    pub(crate) fn with_mode(fb: Framebuffer, mode: usize) -> DrawTarget {
        let mut target = DrawTarget::new(fb);
        target.mode = mode;
        target
    }

    /// Whether this frame's batches go to the thread.
    #[cfg(test)]
    pub(crate) fn is_pipelining(&mut self) -> bool {
        self.pipelining()
    }

    #[cfg(test)]
    pub(crate) fn has_thread(&self) -> bool {
        self.thread.is_some()
    }

    /// The buffer's size and formats (they never change: a new size is a new target).
    #[inline]
    pub fn layout(&self) -> BufferLayout {
        self.layout
    }

    /// Wait until the thread has finished every batch handed to it.
    fn wait(&self) {
        let submitted = self.shared.submitted.load(Ordering::Relaxed);
        self.wait_for_done(submitted);
    }

    /// Wait until the thread has finished `count` batches: spin (yielding now and then) for
    /// up to [`CALLER_SPIN`], then park.
    fn wait_for_done(&self, count: usize) {
        let shared = &*self.shared;
        let finished = |order| shared.done.load(order) >= count;
        // (Yielding, in case the thread shares this core: parking instead moved the caller
        // onto the thread's CPU on waking, over and over.)
        if spin_until(CALLER_SPIN, || finished(Ordering::Acquire)) {
            return;
        }
        if let Ok(mut caller) = shared.caller.lock() {
            *caller = Some(std::thread::current());
        }
        // (Sequentially consistent with the thread's `done` store and `caller_waiting` load,
        // as for `sleeping`.)
        while !finished(Ordering::SeqCst) {
            shared.caller_waiting.store(true, Ordering::SeqCst);
            if !finished(Ordering::SeqCst) {
                std::thread::park();
            }
            shared.caller_waiting.store(false, Ordering::SeqCst);
        }
    }

    /// The target, once the thread is idle.
    pub fn target(&self) -> &TrackedTarget {
        self.wait();
        // SAFETY: nothing is handed over (`done == submitted`, acquired), and handing over
        // needs `&mut self`, so the thread does not touch the target while this borrow lives.
        unsafe { &*self.shared.target.get() }
    }

    /// The target for changes, once the thread is idle.
    pub fn target_mut(&mut self) -> &mut TrackedTarget {
        self.wait();
        // SAFETY: as in `target`, and `&mut self` makes this the only borrow on this side.
        unsafe { &mut *self.shared.target.get() }
    }

    /// Whether a batch of vertex work `work` (vertices x (1 + 2 x lights), `lit` or not, under
    /// a plan whose vertices are `compact` or not) goes to the thread: in a frame (the draws
    /// between two flushes or reads) after one with at least [`FRAME_WORK`] of lit work, or
    /// once this frame's reaches it. The thread starts then.
    pub(crate) fn can_hand_over(&mut self, lit: bool, compact: bool, work: usize) -> bool {
        if lit {
            let counted = if compact { work } else { work / 2 };
            self.frame_work = self.frame_work.saturating_add(counted);
        }
        if !self.pipelining() || self.no_thread {
            return false;
        }
        if self.live_thread() {
            return true;
        }
        if self.no_thread {
            return false;
        }
        let shared = Arc::clone(&self.shared);
        let forks = crate::ffi::forks();
        match std::thread::Builder::new()
            .name("fixedgl-draw".into())
            .spawn(move || run_thread(&shared))
        {
            Ok(handle) => {
                self.thread = Some(handle);
                self.thread_forks = forks;
            }
            Err(_) => self.no_thread = true,
        }
        self.thread.is_some()
    }

    /// Whether the thread is there (started, and in this process). A child of `fork` taken
    /// while the thread was idle has no thread to hand over to, nor to join: it draws here
    /// from then on.
    fn live_thread(&mut self) -> bool {
        if self.thread.is_some() && self.thread_forks != crate::ffi::forks() {
            core::mem::forget(self.thread.take());
            self.no_thread = true;
        }
        self.thread.is_some()
    }

    /// Whether the caller assembles and culls the next compact batch itself: while at
    /// least `backlog` batches wait for the thread (or always, in mode 3).
    pub(crate) fn caller_assembles(&self, backlog: usize) -> bool {
        let submitted = self.shared.submitted.load(Ordering::Relaxed);
        self.mode == 3 || submitted - self.shared.done.load(Ordering::Acquire) >= backlog
    }

    /// Hand a batch to the thread: `fill` writes it into a free slot (swapping its buffers
    /// with the caller's). Only after [`DrawTarget::can_hand_over`] said yes.
    pub(crate) fn hand_over(&mut self, fill: impl FnOnce(&mut Batch)) {
        let Some(thread) = &self.thread else {
            debug_assert!(false, "a batch handed over without a thread");
            return;
        };
        let submitted = self.shared.submitted.load(Ordering::Relaxed);
        if submitted >= SLOTS {
            self.wait_for_done(submitted - SLOTS + 1);
        }
        // SAFETY: the thread has finished slot `submitted - SLOTS` (`done` acquired above) and
        // takes no slot at or beyond `submitted` until it is released below.
        let batch = unsafe { &mut *self.shared.slots[submitted % SLOTS].get() };
        fill(batch);
        batch.float_settings = crate::threads::float_settings();
        let cpu = crate::threads::current_cpu().unwrap_or(usize::MAX);
        self.shared.caller_cpu.store(cpu, Ordering::Relaxed);
        // (Sequentially consistent with the thread's `sleeping` store and `submitted` load: one
        // of the two sees the other, so a parking thread is never left asleep with work.)
        self.shared.submitted.store(submitted + 1, Ordering::SeqCst);
        if self.shared.sleeping.load(Ordering::SeqCst) {
            thread.thread().unpark();
        }
    }

    /// Whether this frame's batches go to the thread.
    fn pipelining(&mut self) -> bool {
        match self.mode {
            0 => false,
            1 => {
                if self.shared.raster_bound.load(Ordering::Relaxed) {
                    // (For the rest of the frame, and the next: see `end_frame`.)
                    self.pipelined = false;
                    return false;
                }
                self.pipelined || self.frame_work >= FRAME_WORK
            }
            _ => true,
        }
    }

    /// A flush or a read of the pixels ends a frame (a flush followed by reads, with nothing
    /// drawn between, ends one): the next one goes to the thread if this one had
    /// [`FRAME_WORK`], unless its recorded work was large enough for a flush on several
    /// threads. Then its rasterization, not its vertices, is the most of it, and the flush's
    /// threads draw it sooner than the draw thread (light_sphere_64x32_512: 1.3 of its time
    /// pipelined).
    ///
    /// The same holds within a frame (or for a program that never flushes): once the thread
    /// has flushed recorded work on several threads, the frame's remaining batches stay on the
    /// caller (the mesh of `bench.c` at 2048x2048, which flushes once for all its frames: 12.6
    /// ms a frame pipelined throughout, 7.7 without the thread).
    fn end_frame(&mut self) {
        if self.frame_work > 0 {
            let target = self.target_mut();
            target.flush();
            let parallel_flushes = target.parallel_flushes();
            let raster_bound = parallel_flushes != self.parallel_flushes
                || self.shared.raster_bound.swap(false, Ordering::Relaxed);
            self.parallel_flushes = parallel_flushes;
            self.pipelined = self.frame_work >= FRAME_WORK && !raster_bound;
            self.frame_work = 0;
        }
    }

    /// [`TrackedTarget::pixels`].
    pub fn pixels(&mut self) -> &Framebuffer {
        self.end_frame();
        self.target_mut().pixels()
    }

    /// [`TrackedTarget::pixels_and_known`].
    pub fn pixels_and_known(&mut self) -> (&Framebuffer, &KnownContents) {
        self.end_frame();
        self.target_mut().pixels_and_known()
    }

    /// Nothing recorded or handed over is waiting.
    pub fn is_flushed(&self) -> bool {
        self.target().is_flushed()
    }

    /// [`TrackedTarget::replace_color`].
    pub fn replace_color(&mut self, plane: ColorPlane, carry: bool) -> ColorPlane {
        self.target_mut().replace_color(plane, carry)
    }

    /// [`TrackedTarget::forget_color`].
    pub fn forget_color(&mut self) {
        self.target_mut().forget_color();
    }

    /// Run everything handed over and recorded: the recorded work on the calling thread
    /// (with helpers when there is much of it), after the draw thread's batches.
    pub fn flush(&mut self) {
        self.end_frame();
        self.target_mut().flush();
    }

    /// [`TrackedTarget::clear`], after the batches handed over (on their thread, while this
    /// frame's batches go there).
    pub fn clear(&mut self, params: &ClearParams) {
        if self.live_thread() && self.pipelining() {
            self.hand_over(|batch| batch.work = Work::Clear(*params));
        } else {
            self.target_mut().clear(params);
        }
    }
}

impl Drop for DrawTarget {
    fn drop(&mut self) {
        let Some(thread) = self.thread.take() else {
            return;
        };
        if self.thread_forks != crate::ffi::forks() {
            // (See `can_hand_over`: the thread is not in this process.)
            core::mem::forget(thread);
            return;
        }
        self.wait();
        self.shared.stop.store(true, Ordering::SeqCst);
        thread.thread().unpark();
        let _ = thread.join();
    }
}

/// The thread: take batches in order until told to stop.
fn run_thread(shared: &Shared) {
    let mut polygon = ClippedPolygon::default();
    // Compact batches unpacked (fields they do not hold stay at their defaults).
    let mut window = Vec::new();
    let mut next = 0usize;
    // The CPUs this thread may use, and the one it is kept to (`usize::MAX`: none yet).
    let allowed = crate::threads::CpuSet::of_this_thread();
    let mut own_cpu = usize::MAX;
    // The floating-point result settings this thread runs under (inherited from its starter).
    let mut float_settings = crate::threads::float_settings();
    while wait_for_batch(shared, next) {
        // Stay off the caller's CPU: left to itself, Linux often put the two on one CPU for
        // many frames (light_rescale_normal: 0.48 to 0.92 ms a frame over ten runs, against
        // 0.47 to 0.49 kept apart). Moving is a system call, and rare.
        let caller_cpu = shared.caller_cpu.load(Ordering::Relaxed);
        if let Some(allowed) = &allowed
            && caller_cpu != usize::MAX
            && (own_cpu == usize::MAX || own_cpu == caller_cpu)
        {
            allowed.keep_to_one_but(caller_cpu);
            own_cpu = crate::threads::current_cpu().unwrap_or(usize::MAX);
        }
        // SAFETY: `next < submitted` (acquired): slot `next` and the target are this thread's
        // until `done` passes `next`.
        let (batch, target) = unsafe {
            (
                &mut *shared.slots[next % SLOTS].get(),
                &mut *shared.target.get(),
            )
        };
        // A panic (a bug) loses the batch's pixels, not the caller, who would wait forever.
        if batch.float_settings != float_settings {
            float_settings = batch.float_settings;
            crate::threads::set_float_settings(float_settings);
        }
        let parallel_flushes = target.parallel_flushes();
        let _ = catch_unwind(AssertUnwindSafe(|| {
            super::draw_batch(batch, target, &mut polygon, &mut window);
        }));
        if target.parallel_flushes() != parallel_flushes {
            shared.raster_bound.store(true, Ordering::Relaxed);
        }
        next += 1;
        shared.done.store(next, Ordering::SeqCst);
        if shared.caller_waiting.load(Ordering::SeqCst)
            && let Ok(caller) = shared.caller.lock()
            && let Some(caller) = &*caller
        {
            caller.unpark();
        }
    }
}

/// Spin until `done()` (true) or for `limit` (false), yielding the core every 64 spins (to
/// the other side, should it share this core).
fn spin_until(limit: Duration, mut done: impl FnMut() -> bool) -> bool {
    let start = Instant::now();
    let mut spins = 0u32;
    while !done() {
        spins += 1;
        if !spins.is_multiple_of(64) {
            std::hint::spin_loop();
            continue;
        }
        if start.elapsed() > limit {
            return false;
        }
        std::thread::yield_now();
    }
    true
}

/// Wait until batch `next` is handed over (true) or the thread is told to stop (false).
fn wait_for_batch(shared: &Shared, next: usize) -> bool {
    let ready = |order| shared.submitted.load(order) > next;
    spin_until(IDLE_SPIN, || {
        ready(Ordering::Acquire) || shared.stop.load(Ordering::Relaxed)
    });
    loop {
        if ready(Ordering::Acquire) {
            return true;
        }
        if shared.stop.load(Ordering::SeqCst) {
            return false;
        }
        shared.sleeping.store(true, Ordering::SeqCst);
        if !ready(Ordering::SeqCst) && !shared.stop.load(Ordering::SeqCst) {
            std::thread::park();
        }
        shared.sleeping.store(false, Ordering::SeqCst);
    }
}
