//! Deferred, tiled rasterization. Draws set their primitives up at once and record them in
//! the bins of the tiles they may touch (with an index into the frame's list of raster
//! plans); clears are recorded in order among them. Everything runs when something needs the
//! pixels ([`RenderTarget::flush`]): each tile replays its primitives and the clears in
//! submission order, so the pixels are those of drawing immediately, and tiles are
//! independent, so they run on several threads with the same bytes: the context's draw thread
//! when there is a few thousand pixels of work ([`FlushHelper`]), and threads spawned for the
//! flush as well when there is much more.
//!
//! A tile is a band of 64 rows across the whole buffer: the span loops work a row at a time,
//! and cutting rows into 64-pixel pieces as well would repeat each row's edge arithmetic in
//! every piece (measured: +18% instructions on fill_heavy_512) for no gain in locality (a
//! 512-pixel band's colour and depth fit in L2). Only when one tile holds much more work than
//! the others does a shared flush cut it into bands of fewer rows.

use std::sync::{Mutex, OnceLock, Weak};
use std::time::{Duration, Instant};

use super::clear::clear_rows;
use super::coverage::intersect;
use super::fragment::PreparedPlan;
use super::framebuffer::{ColorPlane, Framebuffer, FramebufferRows};
use super::plan::{PixelRect, RasterPlan};
use super::setup::{self, SetupTriangle};
use super::{ClearParams, WindowVertex};

/// Rows per tile (llvmpipe's tile height).
pub const TILE_ROWS: usize = 64;

/// Recorded primitives beyond which the queue is run before taking more (bounds memory:
/// a set-up primitive is a few hundred bytes).
const MAX_PRIMITIVES: usize = 4096;
/// Recorded primitives beyond which the queue is run when its work is too little to be
/// worth threads (16 KB of set-up data).
const SMALL_BATCH: usize = 48;
/// Bin entries (primitive x tile) beyond which the queue is run.
const MAX_BIN_ENTRIES: usize = 256 * 1024;
/// Recorded clears beyond which the queue is run.
const MAX_CLEARS: usize = 1024;
/// Estimated pixels of primitive work below which a flush stays on the calling thread (starting
/// workers would cost more than it saves); `FIXEDGL_PARALLEL_MIN_WORK` overrides it (tests set
/// 0 to run every flush on the workers).
const PARALLEL_MIN_WORK: u64 = 1024 * 1024;
/// Estimated pixels of primitive work from which a flush takes a [`FlushHelper`] (already
/// running, so far cheaper to bring in than a spawned thread); `FIXEDGL_HELP_MIN_WORK`
/// overrides it.
const HELP_MIN_WORK: u64 = 16 * 1024;
/// Rows of the pieces a shared flush cuts its heavy tiles into (see [`Queue::band_heights`]).
const SPLIT_ROWS: usize = 16;
/// Estimated cost of one bin entry beyond its pixels (choosing the span loop, clipping).
const ENTRY_COST: u64 = 64;
/// The estimated work of a bin entry covering at most `rect`.
fn entry_work(rect: PixelRect) -> u64 {
    let side = |from: i32, to: i32| u64::try_from(to - from).unwrap_or(0);
    side(rect.x0, rect.x1) * side(rect.y0, rect.y1) + ENTRY_COST
}

/// [`PARALLEL_MIN_WORK`] or its override (read once).
fn parallel_min_work() -> u64 {
    static MIN: OnceLock<usize> = OnceLock::new();
    let default = PARALLEL_MIN_WORK as usize;
    crate::threads::env_usize(&MIN, "FIXEDGL_PARALLEL_MIN_WORK", default) as u64
}

/// [`HELP_MIN_WORK`] or its override (read once).
fn help_min_work() -> u64 {
    static MIN: OnceLock<usize> = OnceLock::new();
    let default = HELP_MIN_WORK as usize;
    crate::threads::env_usize(&MIN, "FIXEDGL_HELP_MIN_WORK", default) as u64
}

/// A thread that takes part of a flush's tiles beside the flushing one: a context's draw
/// thread, running and in cache, where a thread spawned for the flush takes tens of
/// microseconds to start.
pub trait FlushHelper: Send + Sync {
    /// Whether the helper can take work from the calling thread (it is not the helper
    /// itself, and it is in this process).
    fn available(&self) -> bool;
    /// Offer `work` to the helper and run it on the calling thread too; return once the
    /// helper, if it took the offer, has returned from it. (`work` takes tiles until there
    /// are none left, so it does not matter how much of it each side does.)
    fn run_beside(&self, work: &(dyn Fn() + Sync));
}

/// A set-up primitive and the index of its raster plan.
#[derive(Debug, Default)]
struct Binned {
    setup: SetupTriangle,
    plan: u32,
}

/// A glClear, placed among the primitives: it comes after the first `after` of them.
#[derive(Debug)]
struct QueuedClear {
    after: u32,
    params: ClearParams,
}

/// The recorded work of one frame (up to a flush). Buffers keep their capacity across
/// flushes, so steady-state drawing does not allocate.
#[derive(Debug, Default)]
struct Queue {
    plans: Vec<RasterPlan>,
    /// The recorded primitives are the first `recorded`; the slots after them are kept for
    /// the next ones to be set up in place.
    primitives: Vec<Binned>,
    recorded: usize,
    clears: Vec<QueuedClear>,
    /// Per tile (top to bottom), the indices of the primitives that may touch it, ascending.
    bins: Vec<Vec<u32>>,
    /// The buffer's size the bins are laid out for.
    width: usize,
    height: usize,
    entries: usize,
    /// Estimated pixels of primitive work (decides whether to use threads), in all and per
    /// tile.
    work: u64,
    tile_work: Vec<u64>,
    /// The least work a flush of this queue runs on several threads.
    min_parallel_work: u64,
}

impl Queue {
    fn is_empty(&self) -> bool {
        self.recorded == 0 && self.clears.is_empty()
    }

    fn full(&self) -> bool {
        let count = self.recorded;
        if count >= MAX_PRIMITIVES
            || self.entries >= MAX_BIN_ENTRIES
            || self.clears.len() >= MAX_CLEARS
        {
            return true;
        }
        // Work that would run on the calling thread anyway runs in batches small enough for
        // the recorded set-up data to stay in L1.
        count >= SMALL_BATCH
            && (crate::threads::thread_count() == 1
                || self.work * ((MAX_PRIMITIVES / SMALL_BATCH) as u64) < self.min_parallel_work)
    }

    /// Size the bins for a `width` x `height` buffer (only when the queue is empty).
    fn fit(&mut self, width: usize, height: usize) {
        if (width, height) != (self.width, self.height) {
            self.width = width;
            self.height = height;
            self.bins.clear();
            self.bins.resize_with(height.div_ceil(TILE_ROWS), Vec::new);
            self.tile_work = vec![0; self.bins.len()];
        }
    }

    fn reset(&mut self) {
        self.plans.clear();
        self.recorded = 0;
        self.clears.clear();
        for bin in &mut self.bins {
            bin.clear();
        }
        self.entries = 0;
        self.work = 0;
        self.tile_work.fill(0);
    }

    /// The heights of the bands a flush on `threads` threads shares out ([`band_heights`]).
    fn band_heights(&self, threads: usize) -> Vec<usize> {
        band_heights(&self.tile_work, self.height, threads)
    }

    /// The pixels of tile `ty`.
    fn tile(&self, ty: usize) -> PixelRect {
        tile_rect(ty, self.width, self.height)
    }

    /// The slot the next primitive is set up in.
    fn next_slot(&mut self) -> &mut Binned {
        if self.recorded == self.primitives.len() {
            self.primitives.push(Binned::default());
        }
        &mut self.primitives[self.recorded]
    }

    /// Record the primitive set up in the next slot under plan `plan`, in the bins of the
    /// tiles it may cover.
    fn push_slot(&mut self, plan: u32) {
        let index = self.recorded;
        self.primitives[index].plan = plan;
        let coverage = &self.primitives[index].setup.coverage;
        let (width, height) = (self.width, self.height);
        let bounds = coverage.bounds;
        if bounds.y0 < 0 || bounds.x0 >= bounds.x1 || bounds.y0 >= bounds.y1 {
            return;
        }
        let first = bounds.y0 as usize / TILE_ROWS;
        let last = ((bounds.y1 - 1) as usize / TILE_ROWS).min(self.bins.len().saturating_sub(1));
        let mut binned = false;
        #[allow(clippy::range_plus_one)] // (an inclusive range iterates more slowly)
        for ty in first..last + 1 {
            // A primitive in one tile lies in its rows (its bounds are inside the buffer).
            let rect = if first == last {
                bounds
            } else {
                let Some(rect) = intersect(tile_rect(ty, width, height), bounds) else {
                    continue;
                };
                rect
            };
            if first != last && !coverage.may_cover(rect) {
                continue;
            }
            self.bins[ty].push(index as u32);
            self.entries += 1;
            self.work += entry_work(rect);
            self.tile_work[ty] += entry_work(rect);
            binned = true;
        }
        if binned {
            self.recorded += 1;
        }
    }

    /// Replay tile `ty` (within the rows `fb` holds): its primitives and every clear, in
    /// submission order.
    fn run_tile(&self, fb: &mut FramebufferRows, ty: usize) {
        let tile = self.tile(ty);
        let mut clears = self.clears.iter().peekable();
        // The choices of the plan last drawn under, kept while the primitives share it.
        let mut prepared: Option<(u32, PreparedPlan)> = None;
        for &index in &self.bins[ty] {
            while let Some(clear) = clears.next_if(|c| c.after <= index) {
                clear_rows(fb, &clear.params, tile);
            }
            let binned = &self.primitives[index as usize];
            let smooth = binned.setup.shading.smooth;
            let reuse =
                matches!(&prepared, Some((plan, p)) if *plan == binned.plan && p.fits(smooth));
            if !reuse {
                let plan = &self.plans[binned.plan as usize];
                prepared = Some((binned.plan, PreparedPlan::new(fb, plan, smooth, tile)));
            }
            if let Some((_, plan)) = &prepared {
                plan.rasterize(fb, &binned.setup);
            }
        }
        for clear in clears {
            clear_rows(fb, &clear.params, tile);
        }
    }
}

/// The heights of the bands that `threads` threads share out, top first, for work estimated
/// per tile at `tile_work` in a buffer of `height` rows: the tiles, or, when one tile holds
/// more work than a thread's share by a quarter (the threads, taking bands in turn, would
/// wait for the one drawing it), the heavy tiles (over half a share) cut into pieces of
/// [`SPLIT_ROWS`]. Each piece replays its tile's work within its rows: more set-up per
/// primitive, but threads that take pieces in turn end together. frag_stencil, three
/// quarters of its work in one of four tiles, took 0.72-0.87 of its time (fastest of 5-7);
/// cutting every tile cost frag_lit_fog_blend, its work even over two tiles, 1.10.
fn band_heights(tile_work: &[u64], height: usize, threads: usize) -> Vec<usize> {
    let threads = threads.max(1) as u64;
    let total: u64 = tile_work.iter().sum();
    let heaviest = tile_work.iter().copied().max().unwrap_or(0);
    let uneven = heaviest * threads * 4 > total * 5;
    (0..height.div_ceil(TILE_ROWS))
        .flat_map(|ty| {
            let rows = TILE_ROWS.min(height - ty * TILE_ROWS);
            let work = tile_work.get(ty).copied().unwrap_or(0);
            let heavy = uneven && work * threads * 2 > total;
            let piece = if heavy { SPLIT_ROWS } else { TILE_ROWS };
            (0..rows).step_by(piece).map(move |y| piece.min(rows - y))
        })
        .collect()
}

/// The pixels of tile `ty` of a `width` x `height` buffer.
fn tile_rect(ty: usize, width: usize, height: usize) -> PixelRect {
    let to_i32 = |v: usize| i32::try_from(v).unwrap_or(i32::MAX);
    PixelRect {
        x0: 0,
        y0: to_i32(ty * TILE_ROWS),
        x1: to_i32(width),
        y1: to_i32(((ty + 1) * TILE_ROWS).min(height)),
    }
}

/// A context's drawing buffer and the work recorded for it. Reading the buffer's size and
/// formats goes through `Deref`; reading or writing pixels must go through
/// [`RenderTarget::pixels`] / [`RenderTarget::pixels_mut`], which run the recorded work first.
pub struct RenderTarget {
    fb: Framebuffer,
    queue: Queue,
    /// Flushes so far that ran on threads started for them.
    parallel_flushes: u64,
    helper: Option<Weak<dyn FlushHelper>>,
    /// Record as though a helper could take part: set by the helper while it draws, so that
    /// the work waits for a flush the two share.
    defer: bool,
    /// Work flushed or drawn at once since [`RenderTarget::helper_wanted`] last looked.
    flushed_work: u64,
    /// Flushes are timed (into `flush_time`).
    timed: bool,
    /// Time spent in timed flushes so far.
    flush_time: Duration,
    /// The last flush had the helper's help.
    last_flush_helped: bool,
}

impl core::fmt::Debug for RenderTarget {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("RenderTarget")
            .field("fb", &self.fb)
            .field("queue", &self.queue)
            .field("parallel_flushes", &self.parallel_flushes)
            .field("helper", &self.helper.is_some())
            .field("defer", &self.defer)
            .finish()
    }
}

impl core::ops::Deref for RenderTarget {
    type Target = Framebuffer;
    /// The buffer's layout; its pixels may be behind the recorded work.
    fn deref(&self) -> &Framebuffer {
        &self.fb
    }
}

impl Default for RenderTarget {
    fn default() -> RenderTarget {
        RenderTarget::new(Framebuffer::default())
    }
}

impl From<Framebuffer> for RenderTarget {
    fn from(fb: Framebuffer) -> RenderTarget {
        RenderTarget::new(fb)
    }
}

impl RenderTarget {
    pub fn new(fb: Framebuffer) -> RenderTarget {
        let mut queue = Queue {
            min_parallel_work: parallel_min_work(),
            ..Queue::default()
        };
        queue.fit(fb.width, fb.height);
        RenderTarget {
            fb,
            queue,
            parallel_flushes: 0,
            helper: None,
            defer: false,
            flushed_work: 0,
            timed: false,
            flush_time: Duration::ZERO,
            last_flush_helped: false,
        }
    }

    /// Let flushes with at least `HELP_MIN_WORK` of work take `helper` (while it is there).
    pub fn set_helper(&mut self, helper: Weak<dyn FlushHelper>) {
        self.helper = Some(helper);
    }

    /// Size an empty queue for the buffer, and choose the least work it is run on several
    /// threads from: lower when the helper can take part. (The helper itself records with
    /// the higher one, so that the small batches it draws while the caller lights run at once,
    /// while their set-up data is in cache.)
    fn start_queue(&mut self) {
        self.queue.fit(self.fb.width, self.fb.height);
        let helped = self.defer
            || (self.helper.as_ref().and_then(Weak::upgrade)).is_some_and(|h| h.available());
        self.queue.min_parallel_work = if helped {
            parallel_min_work().min(help_min_work())
        } else {
            parallel_min_work()
        };
    }

    /// Time the flushes from now on (or not).
    pub fn set_timed(&mut self, timed: bool) {
        self.timed = timed;
    }

    /// Time spent in timed flushes so far, and whether the last flush had the helper's help.
    pub fn flush_time(&self) -> (Duration, bool) {
        (self.flush_time, self.last_flush_helped)
    }

    /// Record the next draws as though a helper could take part in the flush (see
    /// `start_queue`).
    pub fn set_defer(&mut self, defer: bool) {
        self.defer = defer;
    }

    /// Whether the work recorded since the last call (flushed or waiting) was enough for a
    /// flush to take a helper.
    pub fn helper_wanted(&mut self) -> bool {
        let work = core::mem::take(&mut self.flushed_work) + self.queue.work;
        work >= help_min_work().min(parallel_min_work()) && crate::threads::thread_count() > 1
    }

    /// The pixels, with all recorded work done.
    pub fn pixels(&mut self) -> &Framebuffer {
        self.flush();
        &self.fb
    }

    /// Put `plane` in place of the colour plane and return the old one, recorded work left
    /// waiting (it is plain data and runs on whichever plane is in place at the flush).
    pub fn replace_color(&mut self, plane: ColorPlane) -> ColorPlane {
        core::mem::replace(&mut self.fb.color, plane)
    }

    /// The pixels for direct writing, with all recorded work done.
    pub fn pixels_mut(&mut self) -> &mut Framebuffer {
        self.flush();
        &mut self.fb
    }

    /// Nothing recorded is waiting.
    pub fn is_flushed(&self) -> bool {
        self.queue.is_empty()
    }

    /// How many flushes ran on threads started for them so far.
    pub fn parallel_flushes(&self) -> u64 {
        self.parallel_flushes
    }

    /// Record a glClear.
    pub fn clear(&mut self, params: &ClearParams) {
        if self.queue.full() {
            self.flush();
        }
        if self.queue.is_empty() {
            self.start_queue();
        }
        let after = self.queue.recorded as u32;
        self.queue.clears.push(QueuedClear {
            after,
            params: *params,
        });
    }

    /// Start recording the primitives of one draw under `plan`.
    pub fn draw<'a>(&'a mut self, plan: &'a RasterPlan) -> TargetDraw<'a> {
        if self.queue.is_empty() {
            self.start_queue();
        }
        let clip = setup::clip_rect(plan, self.fb.width, self.fb.height);
        TargetDraw {
            target: self,
            plan,
            plan_index: None,
            clip,
            immediate: None,
        }
    }

    /// Run all recorded work on the pixels, on [`thread_count`] threads when there is enough.
    pub fn flush(&mut self) {
        if self.queue.is_empty() {
            return;
        }
        let start = self.timed.then(Instant::now);
        self.flushed_work = self.flushed_work.saturating_add(self.queue.work);
        self.execute(crate::threads::thread_count(), parallel_min_work());
        self.queue.reset();
        if let Some(start) = start {
            self.flush_time += start.elapsed();
        }
    }

    /// [`RenderTarget::flush`] on `threads` threads however little the work (tests compare
    /// thread counts).
    #[cfg(test)]
    pub(crate) fn flush_with(&mut self, threads: usize) {
        if !self.queue.is_empty() {
            self.execute(threads, 0);
            self.queue.reset();
        }
    }

    fn execute(&mut self, threads: usize, min_work: u64) {
        let queue = &self.queue;
        let tiles = queue.bins.len();
        let workers = threads.min(tiles);
        let helper = match &self.helper {
            Some(helper) if workers > 1 && queue.work >= min_work.min(help_min_work()) => {
                helper.upgrade().filter(|helper| helper.available())
            }
            _ => None,
        };
        // Threads started for this flush, beside the calling one and the helper.
        let spawned = if queue.work >= min_work {
            workers.saturating_sub(1 + usize::from(helper.is_some()))
        } else {
            0
        };
        self.last_flush_helped = helper.is_some();
        if helper.is_none() && spawned == 0 {
            let mut rows = self.fb.all_rows();
            for ty in 0..tiles {
                queue.run_tile(&mut rows, ty);
            }
            return;
        }
        if spawned > 0 {
            self.parallel_flushes += 1;
        }
        let heights = queue.band_heights(1 + usize::from(helper.is_some()) + spawned);
        share_bands(
            &mut self.fb,
            helper.as_deref(),
            spawned,
            &heights,
            &|rows, _| {
                queue.run_tile(rows, rows.y0 / TILE_ROWS);
            },
        );
    }

    /// Run `band_work` once for every band of the pixels (its rows and its rectangle), after
    /// the recorded work: on the calling thread and the helper, when one is available, which
    /// take bands in turn (so `band_work` must give a band the same pixels whoever runs it).
    /// The bands are the tiles, or pieces of them where `tile_work` (the work estimated per
    /// tile) sits in a few (`band_heights`). For work that comes as a whole, not primitive by
    /// primitive: the batches the caller held back from a busy draw thread.
    pub fn run_bands(
        &mut self,
        tile_work: &[u64],
        band_work: &(dyn Fn(&mut FramebufferRows, PixelRect) + Sync),
    ) {
        self.flush();
        let helper = self.helper.as_ref().and_then(Weak::upgrade);
        let helper = helper.filter(|helper| helper.available());
        let heights = band_heights(tile_work, self.fb.height, 1 + usize::from(helper.is_some()));
        share_bands(&mut self.fb, helper.as_deref(), 0, &heights, band_work);
    }
}

/// Run `band_work` once for every band of `fb` (of the given heights, top first: its rows
/// and its rectangle), the bands taken in turn by the calling thread, `helper` if given and
/// `spawned` threads started here.
fn share_bands(
    fb: &mut Framebuffer,
    helper: Option<&dyn FlushHelper>,
    spawned: usize,
    heights: &[usize],
    band_work: &(dyn Fn(&mut FramebufferRows, PixelRect) + Sync),
) {
    let width = fb.width;
    let next = Mutex::new(fb.bands_of(heights).into_iter());
    let take = || match next.lock() {
        Ok(mut bands) => bands.next(),
        Err(_) => None,
    };
    let work = || {
        while let Some(mut rows) = take() {
            let to_i32 = |v: usize| i32::try_from(v).unwrap_or(i32::MAX);
            let rect = PixelRect {
                x0: 0,
                y0: to_i32(rows.y0),
                x1: to_i32(width),
                y1: to_i32(rows.y0 + rows.rows),
            };
            band_work(&mut rows, rect);
        }
    };
    let starter_cpu = crate::threads::current_cpu();
    std::thread::scope(|scope| {
        for _ in 0..spawned {
            scope.spawn(|| {
                // (A draw thread's helpers would inherit its one CPU.)
                if let Some(cpu) = starter_cpu {
                    crate::threads::leave_cpu(cpu);
                }
                work();
            });
        }
        match helper {
            Some(helper) => helper.run_beside(&work),
            None => work(),
        }
    });
}

/// One draw being recorded: set up each primitive under the draw's plan and bin it.
pub struct TargetDraw<'a> {
    target: &'a mut RenderTarget,
    plan: &'a RasterPlan,
    /// The plan's index in the queue, once a primitive needed it.
    plan_index: Option<u32>,
    clip: PixelRect,
    /// The plan's choices over the whole buffer, for small primitives drawn at once.
    immediate: Option<PreparedPlan<'a>>,
}

impl TargetDraw<'_> {
    /// Set a primitive up with `setup` in the queue's next slot and record it.
    #[inline]
    fn record(&mut self, setup: impl FnOnce(&mut SetupTriangle, &RasterPlan, PixelRect) -> bool) {
        let (plan, clip) = (self.plan, self.clip);
        let RenderTarget {
            fb,
            queue,
            flushed_work,
            ..
        } = &mut *self.target;
        if !setup(&mut queue.next_slot().setup, plan, clip) {
            return;
        }
        // A small primitive (a span table, within 16x16 pixels) with nothing recorded before it
        // is drawn at once, as a flush would draw it next, with the same bytes: recording and
        // binning cost more than threads could gain on primitives this small.
        let set_up = &queue.primitives[queue.recorded].setup;
        if queue.is_empty() && set_up.coverage.is_immediate() {
            let mut rows = fb.all_rows();
            let smooth = set_up.shading.smooth;
            // Set-up primitives lie inside the draw's clip rectangle.
            let prepared = match &mut self.immediate {
                Some(prepared) if prepared.fits(smooth) => prepared,
                unprepared => unprepared.insert(PreparedPlan::new(&rows, plan, smooth, clip)),
            };
            prepared.rasterize(&mut rows, set_up);
            // (Counted as a flush would count it: see `helper_wanted`.)
            *flushed_work += entry_work(set_up.coverage.bounds);
            return;
        }
        let queue = &mut self.target.queue;
        let index = match self.plan_index {
            Some(index) => index,
            None => {
                if queue.plans.last() != Some(plan) {
                    queue.plans.push(*plan);
                }
                let index = (queue.plans.len() - 1) as u32;
                self.plan_index = Some(index);
                index
            }
        };
        queue.push_slot(index);
        if queue.full() {
            self.target.flush();
            self.plan_index = None;
        }
    }

    pub fn triangle(&mut self, v: &[WindowVertex; 3]) {
        self.triangle_refs(&v[0], &v[1], &v[2], &v[0]);
    }

    /// A triangle of borrowed vertices `a`, `b`, `c`; a flat one takes its colours from
    /// `provoking`. (Four arguments rather than an array: an array of references arrives in
    /// memory, and copying it with wide loads of the caller's narrow stores waited for them.)
    pub fn triangle_refs(
        &mut self,
        a: &WindowVertex,
        b: &WindowVertex,
        c: &WindowVertex,
        provoking: &WindowVertex,
    ) {
        self.record(move |out, plan, clip| {
            setup::setup_triangle_into(out, plan, [a, b, c], provoking, clip)
        });
    }

    /// [`TargetDraw::triangle_refs`] for vertices already snapped to `snapped` by
    /// [`setup::snap_narrow`] (a batch snapped once, each vertex once), of non-zero area and
    /// a facing the plan does not cull (`ccw`: counter-clockwise in GL window coordinates).
    pub fn snapped_triangle_refs(
        &mut self,
        a: &WindowVertex,
        b: &WindowVertex,
        c: &WindowVertex,
        provoking: &WindowVertex,
        snapped: [[i32; 2]; 3],
        ccw: bool,
    ) {
        let xs = snapped.map(|s| i64::from(s[0]));
        let ys = snapped.map(|s| i64::from(s[1]));
        self.record(move |out, plan, clip| {
            let v = [a, b, c];
            setup::setup_facing_triangle_into(out, plan, v, provoking, clip, xs, ys, true, ccw)
        });
    }

    pub fn line(&mut self, v: &[WindowVertex; 2]) {
        self.record(|out, plan, clip| setup::setup_line_into(out, plan, v, clip));
    }

    pub fn point(&mut self, v: &WindowVertex) {
        self.record(|out, plan, clip| setup::setup_point_into(out, plan, v, clip));
    }

    /// A GL_PHONG_WIN triangle: drawn at once on the pixels after the recorded work (its
    /// per-pixel lighting constants are per batch and not kept in the queue).
    pub fn phong_triangle(
        &mut self,
        lighting: &crate::pipeline::lighting::PixelLighting,
        v: &[WindowVertex; 3],
    ) {
        super::phong::draw_triangle(self.target.pixels_mut(), self.plan, lighting, v);
        self.plan_index = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::clear::clear;
    use crate::raster::plan::{BlendFactor, BlendPlan, CullMode, DepthFunc, FragmentPlan};
    use crate::raster::{draw_line, draw_point, draw_triangle};

    const W: usize = 200;
    const H: usize = 150;

    fn plan(clip: PixelRect, blend: bool, flat: bool) -> RasterPlan {
        RasterPlan {
            cull: CullMode::None,
            front_ccw: true,
            two_side: false,
            flat,
            color_sum: false,
            depth_test: true,
            depth_func: DepthFunc::LessEqual,
            depth_write: true,
            color_mask: [true; 4],
            clip_rect: clip,
            line_width: 3.0,
            point_size: 5.0,
            fragment: FragmentPlan {
                // Blending makes the result depend on the order of overlapping primitives.
                blend: blend.then_some(BlendPlan {
                    src_rgb: BlendFactor::SrcAlpha,
                    dst_rgb: BlendFactor::OneMinusSrcAlpha,
                    src_alpha: BlendFactor::One,
                    dst_alpha: BlendFactor::OneMinusSrcAlpha,
                    equation_rgb: 0x8006,
                    equation_alpha: 0x8006,
                    color: [0; 4],
                }),
                ..FragmentPlan::default()
            },
            offset: Default::default(),
            wide_vectors: false,
        }
    }

    fn full() -> PixelRect {
        PixelRect {
            x0: 0,
            y0: 0,
            x1: W as i32,
            y1: H as i32,
        }
    }

    struct Rng(u64);
    impl Rng {
        fn unit(&mut self) -> f32 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (self.0 >> 40) as f32 / (1u64 << 24) as f32
        }
        /// A right triangle with legs of up to `size` pixels at a random vertex.
        fn small_triangle(&mut self, size: f32) -> [WindowVertex; 3] {
            let a = self.vertex(300.0);
            let (mut b, mut c) = (a, a);
            b.x += size * self.unit();
            c.y += size * self.unit();
            [a, b, c]
        }
        fn vertex(&mut self, spread: f32) -> WindowVertex {
            let c = [
                self.unit(),
                self.unit(),
                self.unit(),
                0.3 + 0.7 * self.unit(),
            ];
            WindowVertex {
                x: (self.unit() - 0.5) * spread + W as f32 / 2.0,
                y: (self.unit() - 0.5) * spread + H as f32 / 2.0,
                z: self.unit(),
                inv_w: 0.5 + self.unit(),
                color: [c, c],
                specular: [[0.0; 4]; 2],
                fog: 0.0,
                phong: Default::default(),
            }
        }
    }

    /// One recorded operation, replayed both immediately and deferred.
    enum Op {
        Triangle(usize, [WindowVertex; 3]),
        Line(usize, [WindowVertex; 2]),
        Point(usize, WindowVertex),
        Clear(ClearParams),
    }

    /// Triangles crossing tile borders (small ones, huge ones far beyond the buffer), lines
    /// and points on and near the tile edges (rows 63/64, 127/128), under a scissor and not,
    /// flat and smooth, blended and not, with clears (full and scissored) in between.
    fn workload(seed: u64, count: usize) -> (Vec<RasterPlan>, Vec<Op>) {
        let scissor = PixelRect {
            x0: 17,
            y0: 40,
            x1: 170,
            y1: 131,
        };
        let plans = vec![
            plan(full(), false, false),
            plan(full(), true, false),
            plan(scissor, true, true),
            plan(scissor, false, false),
        ];
        let mut rng = Rng(seed);
        let mut ops = Vec::new();
        for i in 0..count {
            let p = i % plans.len();
            let op = match i % 11 {
                0 => Op::Triangle(
                    p,
                    [rng.vertex(4000.0), rng.vertex(4000.0), rng.vertex(4000.0)],
                ),
                1..=4 => {
                    let a = rng.vertex(300.0);
                    let mut b = a;
                    b.x += (rng.unit() - 0.5) * 40.0;
                    b.y += (rng.unit() - 0.5) * 40.0;
                    let mut c = a;
                    c.x += (rng.unit() - 0.5) * 40.0;
                    c.y += (rng.unit() - 0.5) * 40.0;
                    Op::Triangle(p, [a, b, c])
                }
                5 | 6 => {
                    let mut a = rng.vertex(260.0);
                    let mut b = rng.vertex(260.0);
                    // Along a tile border row, or crossing it.
                    if i % 2 == 0 {
                        a.y = 64.0 + (rng.unit() - 0.5) * 2.0;
                        b.y = a.y + (rng.unit() - 0.5);
                    }
                    Op::Line(p, [a, b])
                }
                7 | 8 => {
                    let mut a = rng.vertex(220.0);
                    a.y = [63.5, 64.0, 64.5, 127.5, 128.2][i % 5];
                    Op::Point(p, a)
                }
                9 => Op::Triangle(p, [rng.vertex(220.0), rng.vertex(220.0), rng.vertex(220.0)]),
                _ => Op::Clear(ClearParams {
                    color: Some([rng.unit(), rng.unit(), rng.unit(), 1.0]),
                    depth: (i % 3 != 0).then_some(f64::from(rng.unit())),
                    stencil: (i % 4 == 2).then_some(((i % 7) as u8 * 37, 0x5a)),
                    color_mask: [true, i % 4 != 1, true, true],
                    depth_write: true,
                    clip_rect: if i % 2 == 0 { full() } else { scissor },
                }),
            };
            ops.push(op);
        }
        (plans, ops)
    }

    fn immediate(plans: &[RasterPlan], ops: &[Op]) -> Framebuffer {
        let mut fb = Framebuffer::new(W, H, 24, 8);
        for op in ops {
            match op {
                Op::Triangle(p, v) => draw_triangle(&mut fb, &plans[*p], v),
                Op::Line(p, v) => draw_line(&mut fb, &plans[*p], v),
                Op::Point(p, v) => draw_point(&mut fb, &plans[*p], v),
                Op::Clear(params) => clear(&mut fb, params),
            }
        }
        fb
    }

    /// Record `op` (under `plans`) in `target`.
    fn record(target: &mut RenderTarget, plans: &[RasterPlan], op: &Op) {
        match op {
            Op::Triangle(p, v) => target.draw(&plans[*p]).triangle(v),
            Op::Line(p, v) => target.draw(&plans[*p]).line(v),
            Op::Point(p, v) => target.draw(&plans[*p]).point(v),
            Op::Clear(params) => target.clear(params),
        }
    }

    /// Record `ops` (one draw per run of the same plan) and flush on `threads` threads
    /// every `flush_every` operations (and at the end).
    fn deferred(
        plans: &[RasterPlan],
        ops: &[Op],
        threads: usize,
        flush_every: usize,
    ) -> Framebuffer {
        let mut target = RenderTarget::new(Framebuffer::new(W, H, 24, 8));
        for (i, op) in ops.iter().enumerate() {
            record(&mut target, plans, op);
            if (i + 1) % flush_every == 0 {
                target.flush_with(threads);
            }
        }
        target.flush_with(threads);
        assert!(target.is_flushed());
        target.fb
    }

    fn assert_same(a: &Framebuffer, b: &Framebuffer, what: &str) {
        assert!(a.color == b.color, "{what}: colour differs");
        assert!(a.depth == b.depth, "{what}: depth differs");
        assert!(a.stencil == b.stencil, "{what}: stencil differs");
    }

    #[test]
    fn deferred_tiles_give_the_immediate_pixels_on_any_thread_count() {
        for seed in [1, 2, 3] {
            let (plans, ops) = workload(seed, 400);
            let reference = immediate(&plans, &ops);
            let lit = reference.color.iter().filter(|&&c| c != [0; 4]).count();
            assert!(lit > W * H / 2, "the workload draws most of the buffer");
            for threads in [1, 2, 3, 4] {
                for flush_every in [usize::MAX, 37] {
                    let got = deferred(&plans, &ops, threads, flush_every);
                    assert_same(&got, &reference, &format!("seed {seed} threads {threads}"));
                }
            }
        }
    }

    #[test]
    fn a_tile_with_most_of_the_work_is_shared_in_pieces_with_the_same_bytes() {
        // The workload's primitives squeezed into rows 70-120 (the middle tile); clears stay.
        let squeeze =
            |v: &mut WindowVertex| v.y = 70.0 + v.y.clamp(0.0, H as f32) * 50.0 / H as f32;
        for seed in [5, 6] {
            let (plans, mut ops) = workload(seed, 300);
            for op in &mut ops {
                match op {
                    Op::Triangle(_, v) => v.iter_mut().for_each(squeeze),
                    Op::Line(_, v) => v.iter_mut().for_each(squeeze),
                    Op::Point(_, v) => squeeze(v),
                    Op::Clear(_) => {}
                }
            }
            let mut target = RenderTarget::new(Framebuffer::new(W, H, 24, 8));
            for op in &ops {
                record(&mut target, &plans, op);
            }
            assert_eq!(target.queue.band_heights(2), [64, 16, 16, 16, 16, 22]);
            assert_eq!(
                target.queue.band_heights(1),
                [64, 64, 22],
                "one thread: tiles"
            );
            let reference = immediate(&plans, &ops);
            for threads in [2, 3] {
                for flush_every in [usize::MAX, 37] {
                    let got = deferred(&plans, &ops, threads, flush_every);
                    assert_same(&got, &reference, &format!("seed {seed} threads {threads}"));
                }
            }
        }
    }

    /// A helper that runs the offered work on a thread of its own (when `available`).
    struct ScopedHelper {
        available: bool,
        offers: std::sync::atomic::AtomicUsize,
    }

    impl FlushHelper for ScopedHelper {
        fn available(&self) -> bool {
            self.available
        }
        fn run_beside(&self, work: &(dyn Fn() + Sync)) {
            self.offers
                .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            std::thread::scope(|scope| {
                scope.spawn(work);
                work();
            });
        }
    }

    #[test]
    fn a_helper_takes_part_in_flushes_with_the_same_bytes() {
        let (plans, ops) = workload(4, 400);
        let reference = immediate(&plans, &ops);
        for available in [true, false] {
            let helper = std::sync::Arc::new(ScopedHelper {
                available,
                offers: Default::default(),
            });
            let mut target = RenderTarget::new(Framebuffer::new(W, H, 24, 8));
            let weak = std::sync::Arc::downgrade(&helper);
            target.set_helper(weak);
            for (i, op) in ops.iter().enumerate() {
                record(&mut target, &plans, op);
                if i % 50 == 49 {
                    target.flush();
                }
            }
            target.flush();
            assert_same(
                &target.fb,
                &reference,
                &format!("helper available: {available}"),
            );
            let offers = helper.offers.load(std::sync::atomic::Ordering::Relaxed);
            if crate::threads::thread_count() > 1 && available {
                assert!(offers > 0, "the helper was offered work");
            } else {
                assert_eq!(offers, 0, "an unavailable helper is left alone");
            }
        }
    }

    #[test]
    fn one_plan_per_draw_run_and_primitives_only_in_the_tiles_they_touch() {
        let mut target = RenderTarget::new(Framebuffer::new(W, H, 24, 0));
        let p = plan(full(), false, false);
        let mut rng = Rng(9);
        let v = |x: f32, y: f32, rng: &mut Rng| WindowVertex {
            x,
            y,
            ..rng.vertex(1.0)
        };
        {
            let mut draw = target.draw(&p);
            // Inside tile 0, inside tile 1, and across the border between them.
            draw.triangle(&[
                v(10.0, 10.0, &mut rng),
                v(30.0, 10.0, &mut rng),
                v(10.0, 30.0, &mut rng),
            ]);
            draw.triangle(&[
                v(10.0, 70.0, &mut rng),
                v(30.0, 70.0, &mut rng),
                v(10.0, 90.0, &mut rng),
            ]);
            draw.triangle(&[
                v(10.0, 50.0, &mut rng),
                v(30.0, 50.0, &mut rng),
                v(10.0, 80.0, &mut rng),
            ]);
            // A diagonal line through all three tiles.
            draw.line(&[v(0.5, 0.5, &mut rng), v(199.5, 149.5, &mut rng)]);
        }
        // The same plan in a second draw is not stored again.
        target.draw(&p).point(&v(100.0, 140.0, &mut rng));
        let q = &target.queue;
        assert_eq!(q.plans.len(), 1);
        assert_eq!(q.recorded, 5);
        assert_eq!(q.bins.len(), 3);
        assert_eq!(q.bins[0], [0, 2, 3]);
        assert_eq!(q.bins[1], [1, 2, 3]);
        assert_eq!(q.bins[2], [3, 4]);
        // Flushing empties the queue and keeps the bins' storage.
        let capacity = target.queue.primitives.capacity();
        target.flush();
        assert!(target.is_flushed() && target.queue.plans.is_empty());
        assert_eq!(target.queue.primitives.capacity(), capacity);
    }

    #[test]
    fn tiles_outside_an_edge_are_left_out() {
        use crate::raster::convert::SUBPIXEL_ONE;
        use crate::raster::coverage::Coverage;
        let px = |v: i64| v * SUBPIXEL_ONE;
        // The triangle (0,0) (100,0) (0,100), wound as setup winds it.
        let xs = [px(100), px(0), px(0)];
        let ys = [px(0), px(0), px(100)];
        let cov = Coverage::polygon(&xs, &ys, full()).unwrap();
        let rect = |x0, y0, x1, y1| PixelRect { x0, y0, x1, y1 };
        assert!(
            !cov.may_cover(rect(80, 80, 100, 100)),
            "beyond the hypotenuse"
        );
        assert!(cov.may_cover(rect(0, 0, 10, 10)));
        assert!(
            cov.may_cover(rect(40, 40, 60, 60)),
            "the hypotenuse crosses it"
        );
        assert!(!cov.may_cover(rect(150, 0, 160, 10)), "outside the bounds");
        // A triangle reaching into the last tile row only at its right end is binned there.
        let p = plan(full(), false, false);
        let mut rng = Rng(3);
        let mut v = |x: f32, y: f32| WindowVertex {
            x,
            y,
            ..rng.vertex(1.0)
        };
        let mut target = RenderTarget::new(Framebuffer::new(W, H, 24, 0));
        let tri = [v(0.0, 0.0), v(199.0, 0.0), v(199.0, 130.0)];
        target.draw(&p).triangle(&tri);
        let binned: Vec<usize> = target.queue.bins.iter().map(Vec::len).collect();
        assert_eq!(binned, [1, 1, 1]);
    }

    #[test]
    fn reading_mid_frame_sees_everything_recorded_so_far() {
        let (plans, ops) = workload(5, 120);
        let mut target = RenderTarget::new(Framebuffer::new(W, H, 24, 8));
        for (i, op) in ops.iter().enumerate() {
            record(&mut target, &plans, op);
            if i % 29 == 7 {
                let reference = immediate(&plans, &ops[..=i]);
                assert_same(target.pixels(), &reference, &format!("after op {i}"));
                assert!(target.is_flushed());
            }
        }
    }

    #[test]
    fn the_queue_runs_itself_when_it_grows_too_long() {
        let p = plan(full(), true, false);
        let mut target = RenderTarget::new(Framebuffer::new(W, H, 24, 0));
        let mut fb = Framebuffer::new(W, H, 24, 0);
        let mut rng = Rng(11);
        let mut longest = 0;
        for _ in 0..(MAX_PRIMITIVES * 2 + 100) {
            // Bounds of up to 21x21 pixels: more than the 16x16 of primitives drawn at once.
            let v = rng.small_triangle(20.0);
            draw_triangle(&mut fb, &p, &v);
            target.draw(&p).triangle(&v);
            longest = longest.max(target.queue.recorded);
        }
        // Small triangles are too little work for threads: they run in small batches.
        assert!(longest < MAX_PRIMITIVES);
        if parallel_min_work() >= PARALLEL_MIN_WORK {
            assert_eq!(longest, SMALL_BATCH - 1, "run on reaching SMALL_BATCH");
        }
        assert_same(target.pixels(), &fb, "bounded queue");
    }

    #[test]
    fn small_primitives_with_nothing_recorded_are_drawn_at_once() {
        let p = plan(full(), true, false);
        let mut target = RenderTarget::new(Framebuffer::new(W, H, 24, 0));
        let mut fb = Framebuffer::new(W, H, 24, 0);
        let mut rng = Rng(12);
        let (mut immediate, mut recorded) = (0, 0);
        for k in 0..3000 {
            // Mostly tiny triangles (drawn at once while the queue is empty), every fiftieth
            // a larger one (recorded: the tiny ones after it are recorded behind it).
            let v = rng.small_triangle(if k % 50 == 0 { 20.0 } else { 3.0 });
            draw_triangle(&mut fb, &p, &v);
            let before = target.queue.recorded;
            target.draw(&p).triangle(&v);
            match target.queue.recorded {
                0 => immediate += 1,
                n if n > before => recorded += 1,
                _ => {}
            }
        }
        // Both paths ran, many times.
        assert!(immediate > 1000 && recorded > 100, "{immediate} {recorded}");
        assert_same(target.pixels(), &fb, "small primitives drawn at once");
    }
}
