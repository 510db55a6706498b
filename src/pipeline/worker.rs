//! The draw thread. A batch of filled polygons without per-pixel lighting is handed over,
//! once its vertices are lit and in window space, to a second thread that assembles, sets up
//! and rasterizes it while the calling thread lights the next batch; a batch that needs
//! clipping is clipped first, on the caller, and its triangles handed over
//! ([`TriangleCollector`]). The thread takes the batches one at a time in submission order,
//! through the code the calling thread would have run, into the same target, so the pixels
//! are the same; anything else that touches the target (lines, points, unfilled polygons,
//! reads) first waits until the thread has finished every batch it was given.
//!
//! glClear goes to the thread too, in order, so the pixels stay in its core's cache; a flush
//! runs the recorded work on the caller after the thread's batches. A context hands batches
//! over only in frames with enough vertex work ([`FRAME_WORK`]): below that, the hand-over
//! and the pixels moving between caches cost more than the overlap gains. A thread starved of
//! CPU time (another busy process on its CPU) is left alone for a while
//! ([`DrawTarget::rest_if_starved`]).
//!
//! The idle thread is also the caller's flush helper ([`FlushHelper`]): a flush offers it its
//! tiles, and the two take them in turn until none is left (the tiles are independent, so the
//! bytes do not depend on who drew which). Unlike a thread spawned per flush, it is already
//! running, so flushes of a few thousand pixels of work gain from it. Within a pipelined
//! frame, the thread draws each batch's small primitives as they come, or, when the last
//! timed frame says it is sooner ([`DrawTarget::choose_deferral`]), leaves them all to the
//! frame's flush, which the two share.
//!
//! When the thread is the slower side (its ring full), the caller holds its assembled (or
//! clipped) compact batches back instead of waiting, feeding them to the ring as it frees
//! up; whatever is still held when the target is needed is drawn by the two threads
//! together, in bands of rows ([`super::draw_held`]), where each band sets up the batches'
//! triangles that reach it.
//!
//! The hand-over is a ring of [`SLOTS`] batches between two counters. Only the caller writes
//! `submitted`; only the thread writes `done`. Slot `i % SLOTS` belongs to the thread while
//! `done <= i < submitted`, else to the caller, and the target belongs to the thread while
//! `done < submitted`, else to the caller. Vertices cross in the compact form the plan needs
//! ([`CompactVertex`]) or, when the plan needs more, in a buffer swapped with the caller's.
//! Both sides spin (yielding now and then) for up to a millisecond before they park: a batch
//! is a few microseconds of work, and waking a parked thread took tens of microseconds here.
//! The thread keeps off the caller's CPU (see [`crate::threads::CpuSet::keep_to_one_but`]).

use std::cell::{Cell, UnsafeCell};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::atomic::{AtomicBool, AtomicU32, AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, OnceLock, Weak};
use std::thread::{JoinHandle, Thread};
use std::time::{Duration, Instant};

use super::Primitive;
use super::clip::ClippedPolygon;
use super::stage::StageConfig;
use crate::raster::deferred::FlushHelper;
use crate::raster::framebuffer::{BufferLayout, ColorPlane, KnownContents, TrackedTarget};
use crate::raster::{ClearParams, Framebuffer, RasterPlan, WindowVertex};

/// Batches that may wait for the thread.
const SLOTS: usize = 8;
/// Batches the caller may hold back while the ring is full ([`DrawTarget::hand_over`]) before
/// it draws them (a few hundred kilobytes of vertices and triangle lists).
const MAX_HELD: usize = 256;
/// Batches the ring is kept at while batches are held: enough that the thread does not run
/// dry between two hand-overs, few enough that drawing the held ones waits little for it.
const RING_WHILE_HOLDING: usize = 3;
/// The vertex work of a frame (vertices x (1 + 2 x enabled lights) of its polygon batches)
/// from which its batches go to the draw thread. Below it the overlap does not pay for the
/// hand-over and for the pixels moving between the cores' caches. On two threads, every batch
/// handed over (before the thread helped flushes): light_fig6_flat (1260) took 1.23 of its
/// time, light_two_sided (1878) 1.04; dlist_gears (3672) 0.88, light_fig3_ambient_one_light
/// (4920) 0.86, light_fig5_high_shininess (7056) 0.83. Unlit batches and plans whose vertices
/// cannot cross in [`CompactVertex`] form had counted nothing and half; since the thread helps
/// the frame's flush, counting them in full gave frag_lit_fog_blend (fog) 0.86 of its time,
/// mesh_jitter_smooth_512 and mesh_jitter_flat (unlit) 0.81 and 0.83, color_size_quirk 1.05;
/// and 2048 instead of 3072 gave light_separate_specular 0.85, prog_robot_arm 1.03 (fastest
/// of 9).
const FRAME_WORK: usize = 2048;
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
    /// The filled triangles a batch's primitive stage gave (after clipping), kept by a
    /// [`TriangleCollector`] in `compact` (when the plan reads only what it holds) or
    /// `window`, and listed in `clipped`.
    Collected {
        plan: RasterPlan,
        compact: bool,
    },
    Clear(ClearParams),
}

/// A raster sink that keeps the filled triangles of a batch for the thread: their vertices
/// (three a triangle, and its provoking vertex when named), in compact form when given
/// `compact`, and their indices. Only for filled polygons: the stage gives it no lines or
/// points.
pub(crate) struct TriangleCollector<'a> {
    pub compact: Option<&'a mut Vec<CompactVertex>>,
    pub window: &'a mut Vec<WindowVertex>,
    pub triangles: &'a mut Vec<[u32; 4]>,
}

impl TriangleCollector<'_> {
    /// Keep `v`, returning its index.
    fn keep(&mut self, v: &WindowVertex) -> u32 {
        match &mut self.compact {
            Some(compact) => {
                compact.push(CompactVertex::of(v));
                (compact.len() - 1) as u32
            }
            None => {
                self.window.push(*v);
                (self.window.len() - 1) as u32
            }
        }
    }
}

impl super::stage::RasterSink for TriangleCollector<'_> {
    fn triangle(&mut self, v: [&WindowVertex; 3], flat_from: Option<&WindowVertex>) {
        let [a, b, c] = v.map(|v| self.keep(v));
        let provoking = flat_from.map_or(a, |v| self.keep(v));
        self.triangles.push([a, b, c, provoking]);
    }
    fn line(&mut self, _: &[WindowVertex; 2]) {
        debug_assert!(false, "a filled batch gave a line");
    }
    fn point(&mut self, _: &WindowVertex) {
        debug_assert!(false, "a filled batch gave a point");
    }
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
    /// For [`Work::Collected`]: the indices of each triangle's vertices and provoking vertex.
    pub clipped: Vec<[u32; 4]>,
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

/// How much longer rasterization takes in a flush at the frame's end, per thread, than
/// as the primitives come (their set-up data has left the cache).
const DEFERRED_COST: f64 = 1.25;
/// One frame in this many is timed for [`DrawTarget::choose_deferral`] (taking the time
/// around every batch cost 3-5% of the time of scenes of many small batches).
const TIMED_EVERY: u64 = 8;
/// A caller that waited at least this many times as long as it worked in a frame, and at
/// least [`STARVED_MIN_WAIT`], while the thread ran less than [`THREAD_SHARE`] of the frame,
/// found the thread starved (a thread that has its CPU runs or spins throughout a pipelined
/// frame; mesh_jitter_smooth_512, whose thread has most of the work, has the caller wait 2.6
/// times as long as it works).
const STARVED_RATIO: u32 = 1;
const THREAD_SHARE: f64 = 0.7;
const STARVED_MIN_WAIT: Duration = Duration::from_micros(200);
/// Consecutive frames that must find the thread starved for a rest (one may be a page-fault
/// storm or a burst of work elsewhere).
const STARVED_FRAMES: u32 = 2;
/// A flush that waited this long for the thread's last tile found it starved.
const STALLED_TILE: Duration = Duration::from_millis(1);
/// Frames of the first rest of a starved thread, and of the longest.
const FIRST_REST: u32 = 16;
const LONGEST_REST: u32 = 1024;
/// How much sooner the other way must look to switch to it (the times are noisy).
const SWITCH_GAIN: f64 = 1.1;

/// No flush is offering tiles to the thread.
const HELP_NONE: u32 = 0;
/// A flush offers tiles: the thread may take the offer (compare-exchange to [`HELP_TAKEN`]),
/// or the flush withdraw it (back to [`HELP_NONE`]), whichever comes first.
const HELP_OFFERED: u32 = 1;
/// The thread took the offer and runs the flush's work.
const HELP_TAKEN: u32 = 2;
/// The thread has returned from the flush's work.
const HELP_FINISHED: u32 = 3;

/// A flush's work lent to the thread: valid while the offer stands or is taken, until the
/// thread reports [`HELP_FINISHED`] (the flush waits for that before it returns).
struct HelpJob {
    work: *const (dyn Fn() + Sync + 'static),
    float_settings: u32,
}

// SAFETY: `work` is `Sync`, and the protocol above keeps it alive while the thread uses it.
unsafe impl Send for HelpJob {}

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
    /// The thread leaves the small primitives of this frame's batches to the frame's flush,
    /// which the caller shares (see [`DrawTarget::choose_deferral`]).
    defer: AtomicBool,
    /// The thread times its batches (one frame in [`TIMED_EVERY`]).
    timing: AtomicBool,
    /// Nanoseconds the thread spent on timed batches since the caller last looked, and within
    /// them on flushes.
    thread_busy: AtomicU64,
    thread_raster: AtomicU64,
    /// The thread flushed recorded work on spawned threads (the queue was full of big
    /// primitives) since the caller last looked.
    raster_bound: AtomicBool,
    stop: AtomicBool,
    /// A flush's offer of tiles to the thread: [`HELP_NONE`] and so on.
    help_state: Alone<AtomicU32>,
    /// The offered work: written by the flush while the state is [`HELP_NONE`], read by the
    /// thread once it has taken the offer.
    help_job: UnsafeCell<Option<HelpJob>>,
    /// The thread, and [`crate::ffi::forks`] when it started.
    thread: OnceLock<(Thread, u32)>,
    /// Offers the thread took.
    helped: AtomicUsize,
    /// The thread is left alone for now (see [`DrawTarget::rest_if_starved`]).
    resting: AtomicBool,
    /// A flush waited [`STALLED_TILE`] or more for the thread's last tile.
    helper_stalled: AtomicBool,
}

// SAFETY: the target and each slot are reached by one thread at a time, as the module comment
// sets out: the thread only within `done..submitted`, read with acquire ordering after the
// caller's release of `submitted`, and the caller only outside it, after the thread's release
// of `done`. Both are `Send`. `help_job` is written by the flush only while no offer stands
// (`help_state` is `HELP_NONE`) and read by the thread only after taking one, and the flush
// withdraws its offer or waits for `HELP_FINISHED` before it writes again.
unsafe impl Sync for Shared {}

impl FlushHelper for Shared {
    fn available(&self) -> bool {
        self.thread.get().is_some_and(|(thread, forks)| {
            *forks == crate::ffi::forks()
                && thread.id() != std::thread::current().id()
                && !self.stop.load(Ordering::Relaxed)
                && !self.resting.load(Ordering::Relaxed)
        })
    }

    fn run_beside(&self, work: &(dyn Fn() + Sync)) {
        let Some((thread, _)) = self.thread.get() else {
            work();
            return;
        };
        // (The lifetime is erased: the thread uses `work` only until it reports
        // `HELP_FINISHED`, and this function does not return before that or before the offer
        // is withdrawn untaken.)
        let work: *const (dyn Fn() + Sync + '_) = work;
        // SAFETY: the two pointer types differ only in the lifetime bound.
        let work: *const (dyn Fn() + Sync + 'static) = unsafe { core::mem::transmute(work) };
        // SAFETY: no offer stands (the state is `HELP_NONE`: every offer ends in it), so the
        // thread does not read the job.
        unsafe {
            *self.help_job.get() = Some(HelpJob {
                work,
                float_settings: crate::threads::float_settings(),
            });
        }
        let cpu = crate::threads::current_cpu().unwrap_or(usize::MAX);
        self.caller_cpu.store(cpu, Ordering::Relaxed);
        // (Sequentially consistent with the thread's `sleeping` store and `help_state` load,
        // as for `submitted`.)
        self.help_state.store(HELP_OFFERED, Ordering::SeqCst);
        if self.sleeping.load(Ordering::SeqCst) {
            thread.unpark();
        }
        // SAFETY: as above; the flush runs its work here too. (A panic in it, a bug, must not
        // leave this frame while the thread may still be using what the work borrows.)
        let outcome = catch_unwind(AssertUnwindSafe(|| unsafe { (*work)() }));
        let withdrawn = self.help_state.compare_exchange(
            HELP_OFFERED,
            HELP_NONE,
            Ordering::AcqRel,
            Ordering::Acquire,
        );
        if withdrawn.is_err() {
            // Taken: the thread is finishing its last tile.
            let finished = || self.help_state.load(Ordering::Acquire) == HELP_FINISHED;
            let start = Instant::now();
            while !spin_until(CALLER_SPIN, finished) {}
            if start.elapsed() >= STALLED_TILE {
                self.helper_stalled.store(true, Ordering::Relaxed);
            }
            self.help_state.store(HELP_NONE, Ordering::Relaxed);
        }
        if let Err(panic) = outcome {
            std::panic::resume_unwind(panic);
        }
    }
}

/// `FIXEDGL_DRAW_THREAD`: 1 (the default when `FIXEDGL_THREADS` allows more than one thread)
/// hands batches to a draw thread as [`DrawTarget::can_hand_over`] says; 0 draws on the
/// calling thread only; 2 hands every batch over, 3 too with the caller assembling every
/// compact one, 4 as 2 with the thread leaving every small primitive to the frame's flush,
/// 5 as 3 with every batch that can be held back from the thread held (tests).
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
    /// [`draw_thread_mode`], for this target.
    mode: usize,
    /// Vertex work since the last flush.
    frame_work: usize,
    /// The frame before the last flush had [`FRAME_WORK`].
    pipelined: bool,
    /// The target's count of flushes on several threads at the end of the last frame.
    parallel_flushes: u64,
    /// The thread could not be started: draw on the calling thread.
    no_thread: bool,
    /// When this frame's first batch was handed over.
    frame_start: Option<Instant>,
    /// Time the caller waited for the thread in this frame.
    caller_wait: Cell<Duration>,
    /// Frames left in which the thread, found starved of CPU time, is left alone, and how
    /// many the next such rest lasts.
    rest_frames: u32,
    rest_length: u32,
    /// Starved threads get rests (tests of other rules turn this off: on a loaded machine any
    /// frame may look starved).
    may_rest: bool,
    /// Consecutive frames that found the thread starved.
    starved_frames: u32,
    /// The thread started in this frame (its start-up is not starvation).
    started_now: bool,
    /// The thread's CPU-time clock, and its reading when this frame's first batch was handed
    /// over.
    thread_clock: Option<crate::threads::CpuClock>,
    frame_thread_cpu: Option<Duration>,
    /// This frame's batches leave their small primitives to the frame's flush.
    deferring: bool,
    /// Frames ended so far.
    frames: u64,
    /// Batches held back from the thread while its ring was full, in order after the ring's,
    /// and spare batches (their buffers keep their capacity).
    held: std::collections::VecDeque<Batch>,
    spare: Vec<Batch>,
    /// Batches drawn in bands so far (tests).
    #[cfg(test)]
    held_drawn: usize,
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
        let shared = Arc::new_cyclic(|shared: &Weak<Shared>| {
            let mut target = TrackedTarget::new(fb);
            let helper: Weak<dyn FlushHelper> = shared.clone();
            target.set_helper(helper);
            Shared {
                target: Alone(UnsafeCell::new(target)),
                slots: Default::default(),
                submitted: Alone::default(),
                done: Alone::default(),
                sleeping: Alone::default(),
                caller_waiting: Alone::default(),
                caller: Mutex::new(None),
                caller_cpu: Alone(AtomicUsize::new(usize::MAX)),
                defer: AtomicBool::new(false),
                timing: AtomicBool::new(true),
                thread_busy: AtomicU64::new(0),
                thread_raster: AtomicU64::new(0),
                raster_bound: AtomicBool::new(false),
                stop: AtomicBool::new(false),
                help_state: Alone::default(),
                help_job: UnsafeCell::new(None),
                thread: OnceLock::new(),
                helped: AtomicUsize::new(0),
                resting: AtomicBool::new(false),
                helper_stalled: AtomicBool::new(false),
            }
        });
        let mode = draw_thread_mode();
        shared.defer.store(mode == 4, Ordering::Relaxed);
        DrawTarget {
            shared,
            thread: None,
            mode,
            frame_work: 0,
            pipelined: false,
            parallel_flushes: 0,
            no_thread: false,
            frame_start: None,
            caller_wait: Cell::new(Duration::ZERO),
            rest_frames: 0,
            rest_length: FIRST_REST,
            may_rest: true,
            starved_frames: 0,
            started_now: false,
            thread_clock: None,
            frame_thread_cpu: None,
            deferring: mode == 4,
            frames: 0,
            held: std::collections::VecDeque::new(),
            spare: Vec::new(),
            #[cfg(test)]
            held_drawn: 0,
            layout,
        }
    }

    /// `fb` under draw-thread mode `mode` ([`draw_thread_mode`]), whatever the environment
    /// says.
    #[cfg(test)]
    pub(crate) fn with_mode(fb: Framebuffer, mode: usize) -> DrawTarget {
        let mut target = DrawTarget::new(fb);
        target.mode = mode;
        target.deferring = mode == 4;
        target.shared.defer.store(mode == 4, Ordering::Relaxed);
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

    /// Never rest the thread ([`DrawTarget::rest_if_starved`]).
    #[cfg(test)]
    pub(crate) fn never_rest(&mut self) {
        self.may_rest = false;
    }

    /// [`DrawTarget::rest_if_starved`] for a frame in which the caller worked `caller` and
    /// waited `waited` microseconds, and the thread was short of CPU time.
    #[cfg(test)]
    pub(crate) fn end_timed_frame(&mut self, caller: u64, waited: u64) {
        let us = Duration::from_micros;
        self.rest_if_starved(us(caller), us(waited), true, false);
    }

    /// Frames the thread is left alone for now.
    #[cfg(test)]
    pub(crate) fn resting_frames(&self) -> u32 {
        self.rest_frames
    }

    /// How many batches were held back and drawn in bands.
    #[cfg(test)]
    pub(crate) fn batches_held(&self) -> usize {
        self.held_drawn
    }

    /// How many flushes the thread helped.
    #[cfg(test)]
    pub(crate) fn flushes_helped(&self) -> usize {
        self.shared.helped.load(Ordering::Relaxed)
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
        if finished(Ordering::Acquire) {
            return;
        }
        let start = Instant::now();
        self.wait_until_done(count);
        self.caller_wait
            .set(self.caller_wait.get() + start.elapsed());
    }

    /// [`DrawTarget::wait_for_done`] without the accounting.
    fn wait_until_done(&self, count: usize) {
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

    /// The target for changes, once the thread is idle and the batches held back are drawn.
    pub fn target_mut(&mut self) -> &mut TrackedTarget {
        self.draw_held();
        self.wait();
        // SAFETY: as in `target`, and `&mut self` makes this the only borrow on this side.
        unsafe { &mut *self.shared.target.get() }
    }

    /// Whether a batch of vertex work `work` (vertices x (1 + 2 x lights)) goes to the thread:
    /// in a frame (the draws between two flushes or reads) after one with at least
    /// [`FRAME_WORK`], or once this frame's reaches it. The thread starts then.
    pub(crate) fn can_hand_over(&mut self, work: usize) -> bool {
        self.frame_work = self.frame_work.saturating_add(work);
        self.pipelining() && (self.live_thread() || self.start_thread())
    }

    /// Start the thread (when there is none and none could not be started): true if it runs.
    fn start_thread(&mut self) -> bool {
        if self.no_thread || self.mode == 0 {
            return false;
        }
        let shared = Arc::clone(&self.shared);
        let forks = crate::ffi::forks();
        match std::thread::Builder::new()
            .name("fixedgl-draw".into())
            .spawn(move || run_thread(&shared))
        {
            Ok(handle) => {
                // (A target starts one thread: a child of fork never starts another.)
                let _ = self.shared.thread.set((handle.thread().clone(), forks));
                self.thread_clock = crate::threads::CpuClock::of(&handle);
                self.thread = Some(handle);
                self.started_now = true;
            }
            Err(_) => self.no_thread = true,
        }
        self.thread.is_some()
    }

    /// Before a flush: start the thread to help flushes, if the work recorded since the
    /// last look wanted a helper.
    fn ready_helper(&mut self) {
        if !self.live_thread() && self.target_mut().helper_wanted() {
            self.start_thread();
        }
    }

    /// Whether the thread is there (started, and in this process). A child of `fork` taken
    /// while the thread was idle has no thread to hand over to, nor to join: it draws here
    /// from then on.
    fn live_thread(&mut self) -> bool {
        if self.thread.is_some() && !self.thread_in_this_process() {
            core::mem::forget(self.thread.take());
            self.no_thread = true;
        }
        self.thread.is_some()
    }

    /// The thread was started in this process, not before the last `fork`
    /// ([`crate::ffi::forks`] is what it was then).
    fn thread_in_this_process(&self) -> bool {
        let forks = crate::ffi::forks();
        self.shared
            .thread
            .get()
            .is_some_and(|&(_, then)| then == forks)
    }

    /// Whether the caller assembles and culls the next compact batch itself: while at
    /// least `backlog` batches wait for the thread or batches are held (or always, in modes
    /// 3 and 5).
    pub(crate) fn caller_assembles(&self, backlog: usize) -> bool {
        self.mode == 3 || self.mode == 5 || !self.held.is_empty() || self.in_ring() >= backlog
    }

    /// Hand a batch to the thread: `fill` writes it into a free slot (swapping its buffers
    /// with the caller's). Only after [`DrawTarget::can_hand_over`] said yes.
    ///
    /// While the ring is full (the thread is the slower side), a batch of triangles the caller
    /// assembled or clipped, in compact form, is held back instead of waited for, and later
    /// ones after it; they go to the ring as it frees up, in order. What is still held when
    /// the target is needed (at the end of the frame, say) is drawn by the caller and the
    /// thread together, in bands of rows ([`super::draw_held`]): so the caller works instead
    /// of waiting, and the frame takes about the two sides' mean time rather than the
    /// thread's.
    pub(crate) fn hand_over(&mut self, fill: impl FnOnce(&mut Batch)) {
        if self.thread.is_none() {
            debug_assert!(false, "a batch handed over without a thread");
            return;
        }
        if self.frame_start.is_none() {
            self.frame_start = Some(Instant::now());
            self.frame_thread_cpu = self.thread_clock.and_then(|clock| clock.now());
        }
        self.submit_held();
        let float_settings = crate::threads::float_settings();
        let may_hold = self.mode == 5 || self.ring_full();
        if self.held.is_empty() && !may_hold {
            let batch = self.free_slot();
            fill(batch);
            batch.float_settings = float_settings;
            self.publish();
            return;
        }
        let mut batch = self.spare.pop().unwrap_or_default();
        fill(&mut batch);
        batch.float_settings = float_settings;
        let same_settings = self
            .held
            .front()
            .is_none_or(|first| first.float_settings == float_settings);
        // (Only batches in compact form: held at full size, the bands' reads of their
        // vertices cost more than they gained, frag_lit_fog_blend 1.14 of its time.)
        let compact = matches!(
            batch.work,
            Work::Triangles { .. } | Work::Collected { compact: true, .. }
        );
        if compact && same_settings && self.held.len() < MAX_HELD {
            self.held.push_back(batch);
            return;
        }
        // Not a batch the bands take (or too many held): what is held first.
        self.draw_held();
        core::mem::swap(self.free_slot(), &mut batch);
        self.publish();
        self.spare.push(batch);
    }

    /// Whether every slot of the ring holds a batch the thread has not finished.
    fn ring_full(&self) -> bool {
        self.in_ring() >= SLOTS
    }

    /// Batches handed to the thread it has not finished.
    fn in_ring(&self) -> usize {
        let submitted = self.shared.submitted.load(Ordering::Relaxed);
        submitted - self.shared.done.load(Ordering::Acquire)
    }

    /// The next slot, once the thread has finished the batch it held before.
    fn free_slot(&mut self) -> &mut Batch {
        let submitted = self.shared.submitted.load(Ordering::Relaxed);
        if submitted >= SLOTS {
            self.wait_for_done(submitted - SLOTS + 1);
        }
        // SAFETY: the thread has finished slot `submitted - SLOTS` (`done` acquired above) and
        // takes no slot at or beyond `submitted` until `publish` releases it.
        unsafe { &mut *self.shared.slots[submitted % SLOTS].get() }
    }

    /// Give the thread the batch written into the next slot.
    fn publish(&mut self) {
        let Some(thread) = &self.thread else {
            return;
        };
        let submitted = self.shared.submitted.load(Ordering::Relaxed);
        let cpu = crate::threads::current_cpu().unwrap_or(usize::MAX);
        self.shared.caller_cpu.store(cpu, Ordering::Relaxed);
        // (Sequentially consistent with the thread's `sleeping` store and `submitted` load: one
        // of the two sees the other, so a parking thread is never left asleep with work.)
        self.shared.submitted.store(submitted + 1, Ordering::SeqCst);
        if self.shared.sleeping.load(Ordering::SeqCst) {
            thread.thread().unpark();
        }
    }

    /// Move held batches into the ring while it has fewer than [`RING_WHILE_HOLDING`] (not in
    /// mode 5, which holds them to the end).
    fn submit_held(&mut self) {
        if self.mode == 5 {
            return;
        }
        while !self.held.is_empty() && self.in_ring() < RING_WHILE_HOLDING {
            let Some(mut batch) = self.held.pop_front() else {
                break;
            };
            core::mem::swap(self.free_slot(), &mut batch);
            self.publish();
            self.spare.push(batch);
        }
    }

    /// Draw the held batches, after the thread's, on this thread and the thread together.
    fn draw_held(&mut self) {
        if self.held.is_empty() {
            return;
        }
        self.wait();
        // (Taken out first: a panic, a bug, loses their pixels, not the next draw's order.)
        let mut held = core::mem::take(&mut self.held);
        let batches = held.make_contiguous();
        // Drawn under the settings they were held under, should the caller have changed its
        // own since (and its own back afterwards, on a panic too).
        struct Restore(u32);
        impl Drop for Restore {
            fn drop(&mut self) {
                crate::threads::set_float_settings(self.0);
            }
        }
        let own = crate::threads::float_settings();
        let _restore = (batches[0].float_settings != own).then(|| {
            crate::threads::set_float_settings(batches[0].float_settings);
            Restore(own)
        });
        // SAFETY: the thread has finished every batch handed to it (`wait`), and it takes no
        // batch until `publish`, which needs `&mut self`.
        let target = unsafe { &mut *self.shared.target.get() };
        super::draw_held(batches, target);
        #[cfg(test)]
        {
            self.held_drawn += batches.len();
        }
        self.spare.extend(held.drain(..));
        self.held = held;
    }

    /// Whether this frame's batches go to the thread.
    fn pipelining(&mut self) -> bool {
        match self.mode {
            0 => false,
            1 => {
                if self.rest_frames > 0 {
                    return false;
                }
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
    /// [`FRAME_WORK`], unless a flush needed threads spawned for it (more work than the
    /// draw thread as a helper is brought in for: big primitives). Then its rasterization, not
    /// its vertices, is the most of it, and spawned threads beside the caller draw it sooner
    /// than the draw thread alone (before the thread helped flushes, light_sphere_64x32_512
    /// took 1.3 of its time pipelined).
    ///
    /// The same holds within a frame (or for a program that never flushes): once the thread
    /// has flushed recorded work on spawned threads, the frame's remaining batches stay on the
    /// caller (the mesh of `bench.c` at 2048x2048, which flushes once for all its frames: 12.6
    /// ms a frame pipelined throughout, 7.7 without the thread).
    fn end_frame(&mut self) {
        self.draw_held();
        self.ready_helper();
        if self.frame_work > 0 {
            self.wait();
            let frame_end = Instant::now();
            let timed = self.frames.is_multiple_of(TIMED_EVERY);
            let target = self.target_mut();
            target.set_timed(timed);
            let (flushed_before, _) = target.flush_time();
            target.flush();
            let (flushed_after, helped) = target.flush_time();
            target.set_timed(false);
            let caller_wait = self.caller_wait.take();
            let stalled = self.shared.helper_stalled.swap(false, Ordering::Relaxed);
            if let Some(start) = self.frame_start.take() {
                let span = frame_end.saturating_duration_since(start);
                let caller = span.saturating_sub(caller_wait);
                // The thread's CPU time over the frame (it works or spins throughout).
                let ran = self.frame_thread_cpu.take().and_then(|before| {
                    let now = self.thread_clock?.now()?;
                    Some(now.saturating_sub(before))
                });
                let short_of_cpu = ran.is_some_and(|ran| ran < span.mul_f64(THREAD_SHARE));
                self.rest_if_starved(caller, caller_wait, short_of_cpu, stalled);
                if timed {
                    self.choose_deferral(caller, flushed_after - flushed_before, helped);
                }
            } else {
                self.rest_if_starved(Duration::MAX, Duration::ZERO, false, stalled);
            }
            self.frames += 1;
            let timing = self.frames.is_multiple_of(TIMED_EVERY);
            self.shared.timing.store(timing, Ordering::Relaxed);
            let target = self.target_mut();
            let parallel_flushes = target.parallel_flushes();
            let raster_bound = parallel_flushes != self.parallel_flushes
                || self.shared.raster_bound.swap(false, Ordering::Relaxed);
            self.parallel_flushes = parallel_flushes;
            self.pipelined = self.frame_work >= FRAME_WORK && !raster_bound;
            self.frame_work = 0;
        }
    }

    /// Leave the thread alone for a while (no batches, no flushes to help) when it was starved
    /// of CPU time: another busy process on its CPU, say, where it gets time slices of
    /// milliseconds and the caller waits through them. Either the caller waited longer than
    /// it worked in the frame (`waited` against `caller`) while the thread ran for less than
    /// [`THREAD_SHARE`] of it (`short_of_cpu`, from its CPU-time clock), or a flush waited
    /// long for the thread's last tile (`stalled`). With a busy loop on the thread's CPU,
    /// light_attenuation took 4.1 ms a frame pipelined against 1.6 on the caller alone,
    /// frag_lit_fog_blend 5.5 against 0.35. It takes [`STARVED_FRAMES`] such frames in a row,
    /// not counting the one in which the thread started. The rests double while the thread
    /// stays starved (from [`FIRST_REST`] frames up to [`LONGEST_REST`]) and shrink back after
    /// frames that went well.
    fn rest_if_starved(
        &mut self,
        caller: Duration,
        waited: Duration,
        short_of_cpu: bool,
        stalled: bool,
    ) {
        if self.rest_frames > 0 {
            self.rest_frames -= 1;
            if self.rest_frames == 0 {
                self.shared.resting.store(false, Ordering::Relaxed);
            }
            return;
        }
        let starved = self.may_rest
            && !core::mem::take(&mut self.started_now)
            && (stalled
                || (short_of_cpu
                    && waited > STARVED_MIN_WAIT
                    && waited > caller.saturating_mul(STARVED_RATIO)));
        self.starved_frames = if starved { self.starved_frames + 1 } else { 0 };
        if self.starved_frames >= STARVED_FRAMES {
            self.starved_frames = 0;
            self.rest_frames = self.rest_length;
            self.rest_length = (self.rest_length * 2).min(LONGEST_REST);
            self.shared.resting.store(true, Ordering::Relaxed);
            self.pipelined = false;
        } else if !starved {
            self.rest_length = (self.rest_length / 2).max(FIRST_REST);
        }
    }

    /// Whether the next pipelined frame's small primitives wait for the frame's flush, which
    /// the caller and the thread share, or are drawn by the thread as they come, while the
    /// caller lights the next batches: the one the last frame's times say is sooner. With the
    /// caller's busy time `caller`, the thread's on set-up and on rasterization, and the
    /// frame's flush's `flush` (`helped` by the thread):
    /// drawn as they come, a frame takes the longer of the caller's time and the thread's;
    /// waiting, the longer of the caller's and the set-up, then half the rasterization, by
    /// [`DEFERRED_COST`] slower (its primitives' data is no longer in cache).
    fn choose_deferral(&mut self, caller: Duration, flush: Duration, helped: bool) {
        let thread_busy = self.shared.thread_busy.swap(0, Ordering::Relaxed) as f64;
        let thread_raster = self.shared.thread_raster.swap(0, Ordering::Relaxed) as f64;
        let caller = caller.as_nanos() as f64;
        let flush = flush.as_nanos() as f64;
        let set_up = (thread_busy - thread_raster).max(0.0);
        let raster = thread_raster
            + if helped {
                flush * 2.0 / DEFERRED_COST
            } else {
                flush
            };
        let as_they_come = caller.max(set_up + raster);
        let waiting = caller.max(set_up) + raster * DEFERRED_COST / 2.0;
        self.deferring = if self.mode == 4 {
            true
        } else if self.deferring {
            as_they_come * SWITCH_GAIN >= waiting
        } else {
            waiting * SWITCH_GAIN < as_they_come
        };
        self.shared.defer.store(self.deferring, Ordering::Relaxed);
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

    /// Nothing recorded, handed over or held is waiting.
    pub fn is_flushed(&self) -> bool {
        self.held.is_empty() && self.target().is_flushed()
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
        // (Batches still held are dropped with the pixels they would have drawn, as recorded
        // work is.)
        let Some(thread) = self.thread.take() else {
            return;
        };
        if !self.thread_in_this_process() {
            // (See `live_thread`.)
            core::mem::forget(thread);
            return;
        }
        self.wait();
        self.shared.stop.store(true, Ordering::SeqCst);
        thread.thread().unpark();
        let _ = thread.join();
    }
}

/// The thread: take batches in order, and flushes' offers of tiles, until told to stop.
fn run_thread(shared: &Shared) {
    let mut polygon = ClippedPolygon::default();
    // Compact batches unpacked (fields they do not hold stay at their defaults).
    let mut window = Vec::new();
    let mut next = 0usize;
    let mut placement = Placement {
        allowed: crate::threads::CpuSet::of_this_thread(),
        own_cpu: usize::MAX,
    };
    // The floating-point result settings this thread runs under (inherited from its starter).
    let mut float_settings = crate::threads::float_settings();
    let mut take_settings = |settings: u32| {
        if settings != float_settings {
            float_settings = settings;
            crate::threads::set_float_settings(settings);
        }
    };
    loop {
        match wait_for_work(shared, next) {
            Next::Stop => return,
            Next::Help => {
                let taken = shared.help_state.compare_exchange(
                    HELP_OFFERED,
                    HELP_TAKEN,
                    Ordering::Acquire,
                    Ordering::Relaxed,
                );
                if taken.is_err() {
                    // (Withdrawn: the flush ran out of tiles first.)
                    continue;
                }
                shared.helped.fetch_add(1, Ordering::Relaxed);
                placement.keep_apart(shared.caller_cpu.load(Ordering::Relaxed));
                // SAFETY: the offer is taken (acquired after the flush wrote the job), so the
                // job stays as it is, and its work alive, until `HELP_FINISHED` below.
                if let Some(job) = unsafe { &*shared.help_job.get() } {
                    take_settings(job.float_settings);
                    // SAFETY: as above. A panic (a bug) loses the tiles this side took.
                    let _ = catch_unwind(AssertUnwindSafe(|| unsafe { (*job.work)() }));
                }
                shared.help_state.store(HELP_FINISHED, Ordering::Release);
            }
            Next::Batch => {
                placement.keep_apart(shared.caller_cpu.load(Ordering::Relaxed));
                // SAFETY: `next < submitted` (acquired): slot `next` and the target are this
                // thread's until `done` passes `next`.
                let (batch, target) = unsafe {
                    (
                        &mut *shared.slots[next % SLOTS].get(),
                        &mut *shared.target.get(),
                    )
                };
                take_settings(batch.float_settings);
                let parallel_flushes = target.parallel_flushes();
                let timing = shared.timing.load(Ordering::Relaxed);
                let start = timing.then(Instant::now);
                let (flushed_before, _) = target.flush_time();
                target.set_timed(timing);
                target.set_defer(shared.defer.load(Ordering::Relaxed));
                // A panic (a bug) loses the batch's pixels, not the caller, who would wait
                // forever.
                let _ = catch_unwind(AssertUnwindSafe(|| {
                    super::draw_batch(batch, target, &mut polygon, &mut window);
                }));
                target.set_defer(false);
                target.set_timed(false);
                if let Some(start) = start {
                    let (flushed_after, _) = target.flush_time();
                    let nanos = |time: Duration| u64::try_from(time.as_nanos()).unwrap_or(u64::MAX);
                    let raster = nanos(flushed_after - flushed_before);
                    shared.thread_raster.fetch_add(raster, Ordering::Relaxed);
                    shared
                        .thread_busy
                        .fetch_add(nanos(start.elapsed()), Ordering::Relaxed);
                }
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
    }
}

/// The CPUs the thread may use, and the one it is kept to (`usize::MAX`: none yet).
struct Placement {
    allowed: Option<crate::threads::CpuSet>,
    own_cpu: usize,
}

impl Placement {
    /// Stay off the caller's CPU (`caller_cpu`): left to itself, Linux often put the two on
    /// one CPU for many frames (light_rescale_normal: 0.48 to 0.92 ms a frame over ten runs,
    /// against 0.47 to 0.49 kept apart). Moving is a system call, and rare.
    fn keep_apart(&mut self, caller_cpu: usize) {
        if let Some(allowed) = &self.allowed
            && caller_cpu != usize::MAX
            && (self.own_cpu == usize::MAX || self.own_cpu == caller_cpu)
        {
            allowed.keep_to_one_but(caller_cpu);
            self.own_cpu = crate::threads::current_cpu().unwrap_or(usize::MAX);
        }
    }
}

/// What the thread waits for.
enum Next {
    /// Batch `next` is handed over.
    Batch,
    /// A flush offers tiles.
    Help,
    /// The thread is told to stop.
    Stop,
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

/// Wait until batch `next` is handed over, a flush offers tiles or the thread is told to stop.
fn wait_for_work(shared: &Shared, next: usize) -> Next {
    let ready = |order| {
        if shared.submitted.load(order) > next {
            Some(Next::Batch)
        } else if shared.help_state.load(order) == HELP_OFFERED {
            Some(Next::Help)
        } else if shared.stop.load(order) {
            Some(Next::Stop)
        } else {
            None
        }
    };
    let mut found = None;
    spin_until(IDLE_SPIN, || {
        found = ready(Ordering::Acquire);
        found.is_some()
    });
    loop {
        if let Some(next) = found.take().or_else(|| ready(Ordering::SeqCst)) {
            return next;
        }
        shared.sleeping.store(true, Ordering::SeqCst);
        if ready(Ordering::SeqCst).is_none() {
            std::thread::park();
        }
        shared.sleeping.store(false, Ordering::SeqCst);
    }
}
