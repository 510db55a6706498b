//! The render target: colour (RGBA8), depth (Z16 or Z24 stored in u32) and stencil (S8),
//! rows stored bottom first (memory row = GL window y), the order of an OSMesa user's buffer
//! with OSMESA_Y_UP (its default), so that the colour can live in that buffer. The raster
//! works in rows counted from the top (row y is memory row height - 1 - y). Also what is known of the planes' contents without
//! reading them ([`KnownContents`], kept by [`TrackedTarget`]): after a clear a plane holds
//! one value except where draws may have written since, so the next clear to that value only
//! rewrites those parts, and the copy to the user's buffer fills the untouched rows.

use super::clear;
use super::deferred::{RenderTarget, TargetDraw};
use super::plan::{PixelRect, RasterPlan};
use super::{ClearParams, WindowVertex};

/// The colour plane's memory: the buffer's own, or a caller's buffer it draws into directly
/// (an OSMesa user's RGBA buffer, which then needs no copy at glFinish).
pub enum ColorPlane {
    Owned(Vec<[u8; 4]>),
    External(ExternalPixels),
}

/// Pixels in memory the buffer does not own, held as exclusively as a `&mut` slice.
pub struct ExternalPixels {
    start: core::ptr::NonNull<[u8; 4]>,
    len: usize,
}

// SAFETY: the pixels are held as a `&mut [[u8; 4]]` would be (see `new`), and such a slice
// may be sent to another thread: the draw thread writes them while the caller waits.
unsafe impl Send for ExternalPixels {}

impl ExternalPixels {
    /// The `len` pixels from `start`.
    ///
    /// # Safety
    /// `start` must be non-null and point to `len` pixels (4 bytes each, any alignment) that
    /// stay valid, and are neither read nor written other than through the returned value,
    /// until it is dropped.
    pub unsafe fn new(start: *mut u8, len: usize) -> ExternalPixels {
        ExternalPixels {
            start: core::ptr::NonNull::new(start.cast()).expect("a non-null buffer"),
            len,
        }
    }
}

impl core::ops::Deref for ColorPlane {
    type Target = [[u8; 4]];
    #[inline(always)]
    fn deref(&self) -> &[[u8; 4]] {
        match self {
            ColorPlane::Owned(pixels) => pixels,
            // SAFETY: `ExternalPixels::new`'s contract ([u8; 4] has alignment 1).
            ColorPlane::External(pixels) => unsafe {
                core::slice::from_raw_parts(pixels.start.as_ptr(), pixels.len)
            },
        }
    }
}

impl core::ops::DerefMut for ColorPlane {
    #[inline(always)]
    fn deref_mut(&mut self) -> &mut [[u8; 4]] {
        match self {
            ColorPlane::Owned(pixels) => pixels,
            // SAFETY: as for `deref`; `&mut self` makes the borrow exclusive.
            ColorPlane::External(pixels) => unsafe {
                core::slice::from_raw_parts_mut(pixels.start.as_ptr(), pixels.len)
            },
        }
    }
}

impl Default for ColorPlane {
    fn default() -> ColorPlane {
        ColorPlane::Owned(Vec::new())
    }
}

/// A copy is the buffer's own (two planes must not share a caller's memory).
impl Clone for ColorPlane {
    fn clone(&self) -> ColorPlane {
        ColorPlane::Owned(self.to_vec())
    }
}

impl core::fmt::Debug for ColorPlane {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let kind = match self {
            ColorPlane::Owned(_) => "owned",
            ColorPlane::External(_) => "external",
        };
        write!(f, "ColorPlane({kind}, {} pixels)", self.len())
    }
}

impl PartialEq for ColorPlane {
    fn eq(&self, other: &ColorPlane) -> bool {
        **self == **other
    }
}

impl<'a> IntoIterator for &'a ColorPlane {
    type Item = &'a [u8; 4];
    type IntoIter = core::slice::Iter<'a, [u8; 4]>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

impl<'a> IntoIterator for &'a mut ColorPlane {
    type Item = &'a mut [u8; 4];
    type IntoIter = core::slice::IterMut<'a, [u8; 4]>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter_mut()
    }
}

impl ColorPlane {
    /// The plane lives in a caller's buffer.
    pub fn is_external(&self) -> bool {
        matches!(self, ColorPlane::External(_))
    }
}

/// Colour, depth and stencil planes of one context's drawing buffer.
#[derive(Clone, Debug, Default)]
pub struct Framebuffer {
    pub width: usize,
    pub height: usize,
    /// RGBA8 bytes per pixel, row 0 = bottom.
    pub color: ColorPlane,
    /// Depth values in the low `depth_bits` bits; empty when `depth_bits == 0`.
    pub depth: Vec<u32>,
    /// 0, 16 or 24.
    pub depth_bits: u32,
    /// Stencil values; empty when `stencil_bits == 0`.
    pub stencil: Vec<u8>,
    /// 0 or 8.
    pub stencil_bits: u32,
}

impl Framebuffer {
    /// A buffer of the given size, colour all zero (as llvmpipe's fresh render target), depth
    /// and stencil zero.
    pub fn new(width: usize, height: usize, depth_bits: u32, stencil_bits: u32) -> Framebuffer {
        let pixels = width * height;
        Framebuffer {
            width,
            height,
            color: ColorPlane::Owned(vec![[0; 4]; pixels]),
            depth: if depth_bits > 0 {
                vec![0; pixels]
            } else {
                Vec::new()
            },
            depth_bits,
            stencil: if stencil_bits > 0 {
                vec![0; pixels]
            } else {
                Vec::new()
            },
            stencil_bits,
        }
    }
}

/// A buffer's size and formats: what a draw's plan depends on, readable while its pixels
/// are being drawn on another thread.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BufferLayout {
    pub width: usize,
    pub height: usize,
    pub depth_bits: u32,
    pub stencil_bits: u32,
}

impl From<&Framebuffer> for BufferLayout {
    fn from(fb: &Framebuffer) -> BufferLayout {
        BufferLayout {
            width: fb.width,
            height: fb.height,
            depth_bits: fb.depth_bits,
            stencil_bits: fb.stencil_bits,
        }
    }
}

/// Rows `y0..y0 + rows` (counted from the top) of a [`Framebuffer`], borrowed mutably: what
/// the span loops write. Coordinates stay absolute (row `y` of the buffer is row
/// `y0 + rows - 1 - y` of the planes, which hold the rows bottom first), so a horizontal band
/// of tiles can be rasterized on its own thread with the same arithmetic.
#[derive(Debug)]
pub struct FramebufferRows<'a> {
    /// Width and height of the whole buffer.
    pub width: usize,
    pub height: usize,
    /// The first row held.
    pub y0: usize,
    /// The number of rows held.
    pub rows: usize,
    /// The planes of the rows held (a plane the buffer lacks is empty).
    pub color: &'a mut [[u8; 4]],
    pub depth: &'a mut [u32],
    pub depth_bits: u32,
    pub stencil: &'a mut [u8],
    pub stencil_bits: u32,
}

impl FramebufferRows<'_> {
    /// The index of pixel `(x, y)` in the planes (`y` absolute, inside the rows held).
    #[inline(always)]
    pub fn index(&self, x: usize, y: usize) -> usize {
        self.row_start(y) + x
    }

    /// The index of the first pixel of row `y` in the planes (`y` absolute, inside the rows
    /// held).
    #[inline(always)]
    pub fn row_start(&self, y: usize) -> usize {
        (self.y0 + self.rows - 1 - y) * self.width
    }

    /// The pixels held (the length every complete plane has).
    #[inline]
    pub fn pixels(&self) -> usize {
        self.width * self.rows
    }
}

impl Framebuffer {
    /// All rows.
    #[inline]
    pub fn all_rows(&mut self) -> FramebufferRows<'_> {
        // (Small primitives drawn at once take the rows each time: a whole buffer is known
        // without the integer divide.)
        let rows = if self.width > 0 && self.color.len() >= self.width * self.height {
            self.height
        } else {
            self.color.len().checked_div(self.width).unwrap_or(0)
        };
        let rows = rows.min(self.height);
        // A short plane holds the bottom rows.
        FramebufferRows {
            width: self.width,
            height: self.height,
            y0: self.height - rows,
            rows,
            color: &mut self.color,
            depth: &mut self.depth,
            depth_bits: self.depth_bits,
            stencil: &mut self.stencil,
            stencil_bits: self.stencil_bits,
        }
    }

    /// The buffer cut into bands of `band_rows` rows (the last may be shorter), top first
    /// (the planes' last rows first).
    pub fn bands(&mut self, band_rows: usize) -> Vec<FramebufferRows<'_>> {
        let band_rows = band_rows.max(1);
        let heights: Vec<usize> = (0..self.height)
            .step_by(band_rows)
            .map(|y0| band_rows.min(self.height - y0))
            .collect();
        self.bands_of(&heights)
    }

    /// The buffer cut into bands of the given heights, top first (the planes' last rows
    /// first); rows past the heights' sum are left out.
    pub fn bands_of(&mut self, heights: &[usize]) -> Vec<FramebufferRows<'_>> {
        let (width, height) = (self.width, self.height);
        let pixels = width * height;
        let mut out = Vec::with_capacity(heights.len());
        // The planes hold the rows bottom first: each band is cut off the end of what is
        // left. A plane shorter than the buffer (absent) gives every band an empty slice.
        fn whole<T>(plane: &mut [T], pixels: usize) -> &mut [T] {
            if plane.len() < pixels {
                &mut []
            } else {
                &mut plane[..pixels]
            }
        }
        fn cut<'a, T>(rest: &mut &'a mut [T], len: usize) -> &'a mut [T] {
            let taken = core::mem::take(rest);
            if taken.len() < len {
                *rest = &mut [];
                return &mut [];
            }
            let (left, band) = taken.split_at_mut(taken.len() - len);
            *rest = left;
            band
        }
        let (mut color, mut depth, mut stencil) = (
            whole(&mut self.color, pixels),
            whole(&mut self.depth, pixels),
            whole(&mut self.stencil, pixels),
        );
        let mut y0 = 0;
        for &rows in heights {
            let rows = rows.min(height - y0);
            let len = width * rows;
            out.push(FramebufferRows {
                width,
                height,
                y0,
                rows,
                color: cut(&mut color, len),
                depth: cut(&mut depth, len),
                depth_bits: self.depth_bits,
                stencil: cut(&mut stencil, len),
                stencil_bits: self.stencil_bits,
            });
            y0 += rows;
        }
        out
    }
}

/// Columns are tracked in this many chunks per row (one bit each of a u64).
const CHUNKS_PER_ROW: usize = 64;
/// Rows are tracked in bands of this many: marking a primitive costs a word per band it
/// spans, and fills and copies work on whole rows anyway.
const BAND_ROWS: usize = 4;

/// Per band of [`BAND_ROWS`] rows of a buffer, one bit per chunk of `chunk` columns: the
/// parts of a plane that may differ from its known value.
#[derive(Clone, Debug, Default)]
pub struct DirtyChunks {
    /// Columns per chunk (the last chunk of a row may be cut short by the width).
    pub chunk: usize,
    width: usize,
    height: usize,
    /// Per band, top first.
    bits: Vec<u64>,
    /// Every marked band lies in `first..end` (empty when nothing is marked).
    first: usize,
    end: usize,
    /// Every chunk counts as marked, whatever `bits` holds (marking everything without a
    /// pass over the rows).
    all: bool,
}

impl DirtyChunks {
    fn new(width: usize, height: usize) -> DirtyChunks {
        DirtyChunks {
            chunk: width.div_ceil(CHUNKS_PER_ROW).max(1),
            width,
            height,
            bits: vec![0; height.div_ceil(BAND_ROWS)],
            first: height.div_ceil(BAND_ROWS),
            end: 0,
            all: false,
        }
    }

    /// Nothing is marked.
    pub fn is_empty(&self) -> bool {
        !self.all && self.first >= self.end
    }

    /// The marks of row `y` (bit `i`: columns `i * chunk..(i + 1) * chunk`).
    #[inline]
    pub fn row(&self, y: usize) -> u64 {
        if y >= self.height {
            return 0;
        }
        match self.bits.get(y / BAND_ROWS) {
            Some(_) if self.all && self.width > 0 => chunk_bits(0, (self.width - 1) / self.chunk),
            Some(&bits) => bits,
            None => 0,
        }
    }

    /// The rows that may hold marks.
    pub fn marked_rows(&self) -> core::ops::Range<usize> {
        if self.all {
            return 0..self.height;
        }
        let end = (self.end * BAND_ROWS).min(self.height);
        (self.first * BAND_ROWS).min(end)..end
    }

    /// Mark every chunk.
    fn mark_all(&mut self) {
        self.all = true;
    }

    /// The columns from the first marked chunk of row `y` to the end of its last one; None
    /// when the row has no marks.
    #[inline]
    pub fn row_extent(&self, y: usize) -> Option<(usize, usize)> {
        let bits = self.row(y);
        if bits == 0 {
            return None;
        }
        let first = bits.trailing_zeros() as usize;
        let last = 63 - bits.leading_zeros() as usize;
        let x0 = (first * self.chunk).min(self.width);
        let x1 = ((last + 1) * self.chunk).min(self.width);
        Some((x0, x1))
    }

    /// The pixels [`super::clear::fill_dirty`] rewrites: those of the row extents.
    pub fn extent_pixels(&self) -> usize {
        if self.all {
            return self.width * self.height;
        }
        // A band at a time: its rows share their marks.
        let band = |b: usize| {
            let y = b * BAND_ROWS;
            let rows = BAND_ROWS.min(self.height - y);
            self.row_extent(y).map_or(0, |(x0, x1)| (x1 - x0) * rows)
        };
        (self.first..self.end.max(self.first)).map(band).sum()
    }

    /// Mark the chunks `rect` (inside the buffer, not empty) reaches into.
    fn mark(&mut self, rect: PixelRect) {
        if self.all {
            return;
        }
        let (b0, b1) = (
            rect.y0 as usize / BAND_ROWS,
            (rect.y1 as usize - 1) / BAND_ROWS + 1,
        );
        let bits = chunk_bits(
            rect.x0 as usize / self.chunk,
            (rect.x1 as usize - 1) / self.chunk,
        );
        for band in &mut self.bits[b0..b1] {
            *band |= bits;
        }
        self.first = self.first.min(b0);
        self.end = self.end.max(b1);
    }

    fn reset(&mut self) {
        if self.first < self.end {
            self.bits[self.first..self.end].fill(0);
        }
        self.first = self.bits.len();
        self.end = 0;
        self.all = false;
    }
}

/// Bits `first..=last` of a u64.
fn chunk_bits(first: usize, last: usize) -> u64 {
    let ones = u64::MAX >> (63 - (last - first));
    ones << first
}

/// Marked rectangles kept as they come before they are folded into the chunk marks (once,
/// when a clear or the copy to the user's buffer needs them); beyond this many the whole
/// plane counts as marked and further primitives are not looked at, so a draw of thousands
/// of triangles costs a flag test each (it leaves too little unchanged to be worth more).
const PENDING_RECTS: usize = 64;

/// What one plane holds: `value` everywhere outside the marked parts, or nothing known
/// (`None`). The marks are the chunk marks plus the pending rectangles.
#[derive(Clone, Debug, Default)]
pub struct KnownPlane<T> {
    pub value: Option<T>,
    dirty: DirtyChunks,
    /// Bounds `[x0, y0, x1, y1]` in window pixels, not yet folded into `dirty`.
    pending: Vec<[f32; 4]>,
    /// More than [`PENDING_RECTS`] came: the whole plane is marked.
    everywhere: bool,
}

impl<T: Copy + PartialEq> KnownPlane<T> {
    fn new(width: usize, height: usize) -> KnownPlane<T> {
        KnownPlane {
            value: None,
            dirty: DirtyChunks::new(width, height),
            pending: Vec::with_capacity(PENDING_RECTS),
            everywhere: false,
        }
    }

    /// Marking this plane can still keep some of it known.
    #[inline]
    fn marking(&self) -> bool {
        self.value.is_some() && !self.everywhere
    }

    /// Mark the pixels inside `bounds` (`[x0, y0, x1, y1]`, window pixels, not NaN).
    #[inline]
    fn mark(&mut self, bounds: [f32; 4]) {
        if !self.marking() {
            return;
        }
        if self.pending.len() < PENDING_RECTS {
            self.pending.push(bounds);
        } else {
            self.everywhere = true;
            self.pending.clear();
        }
    }

    /// Mark the chunks of `rect` (pixels).
    fn mark_rect(&mut self, rect: PixelRect) {
        let to_f32 = |v: i32| v as f32;
        self.mark([
            to_f32(rect.x0),
            to_f32(rect.y0),
            to_f32(rect.x1),
            to_f32(rect.y1),
        ]);
    }

    /// Fold the pending rectangles into the chunk marks.
    fn settle(&mut self) {
        let (w, h) = (self.dirty.width as i64, self.dirty.height as i64);
        if self.everywhere {
            self.everywhere = false;
            self.pending.clear();
            self.dirty.mark_all();
            return;
        }
        // Rectangles adding up to more than the plane mark it whole: one pass over the rows
        // instead of one per rectangle, for a plane that will be rewritten whole anyway.
        if self.pending_area() > w * h {
            self.dirty.mark_all();
        } else {
            for &bounds in &self.pending {
                if let Some(rect) = self.pixels_of(bounds) {
                    self.dirty.mark(rect);
                }
            }
        }
        self.pending.clear();
    }

    /// The pixels of pending `bounds` in the buffer, with the slack of a pixel on each side;
    /// None when none. `as i64` truncates towards zero and saturates: one pixel more on
    /// each side than floor and ceil, and huge (or infinite) bounds clamp to the buffer.
    fn pixels_of(&self, [x0, y0, x1, y1]: [f32; 4]) -> Option<PixelRect> {
        let (w, h) = (self.dirty.width as i64, self.dirty.height as i64);
        let x0 = (x0 as i64).saturating_sub(1).clamp(0, w);
        let y0 = (y0 as i64).saturating_sub(1).clamp(0, h);
        let x1 = (x1 as i64).saturating_add(2).clamp(0, w);
        let y1 = (y1 as i64).saturating_add(2).clamp(0, h);
        (x0 < x1 && y0 < y1).then_some(PixelRect {
            x0: x0 as i32,
            y0: y0 as i32,
            x1: x1 as i32,
            y1: y1 as i32,
        })
    }

    /// The pixels of the pending rectangles, overlaps counted again.
    fn pending_area(&self) -> i64 {
        let area = |r: PixelRect| i64::from(r.x1 - r.x0) * i64::from(r.y1 - r.y0);
        let rects = self.pending.iter().filter_map(|&b| self.pixels_of(b));
        rects.map(area).sum()
    }

    /// The marks, once settled ([`TrackedTarget::pixels_and_known`] settles them).
    pub fn dirty(&self) -> &DirtyChunks {
        debug_assert!(
            self.pending.is_empty(),
            "marks read before they were settled"
        );
        &self.dirty
    }

    fn reset(&mut self) {
        self.pending.clear();
        self.everywhere = false;
        self.dirty.reset();
    }

    /// A clear stored `value` in `rect`, through all channels (`full_mask`) or not; it
    /// covers the whole buffer when `whole`.
    fn cleared(&mut self, value: T, rect: PixelRect, whole: bool, full_mask: bool) {
        if whole && full_mask {
            self.value = Some(value);
            self.reset();
        } else if !(full_mask && self.value == Some(value)) {
            self.mark_rect(rect);
        }
    }

    /// A clear to `value` of the whole buffer through all channels has only the dirty parts
    /// left to do, and those are at most half the plane (more, and the clear is cheaper
    /// done whole in the recorded work, tile by tile before the tile's primitives).
    fn repeats(&mut self, value: T, whole: bool, full_mask: bool) -> bool {
        if !(whole && full_mask && self.value == Some(value)) {
            return false;
        }
        let plane = self.dirty.width * self.dirty.height;
        // Before settling (which costs a pass over each rectangle's rows), the cheap tests.
        if self.everywhere || 2 * self.pending_area() > plane as i64 {
            return false;
        }
        self.settle();
        2 * self.dirty.extent_pixels() <= plane
    }
}

/// What is known of the colour, depth and stencil planes of a buffer.
#[derive(Clone, Debug, Default)]
pub struct KnownContents {
    pub color: KnownPlane<[u8; 4]>,
    pub depth: KnownPlane<u32>,
    pub stencil: KnownPlane<u8>,
}

impl KnownContents {
    /// Nothing known of a `width` x `height` buffer.
    pub fn unknown(width: usize, height: usize) -> KnownContents {
        KnownContents {
            color: KnownPlane::new(width, height),
            depth: KnownPlane::new(width, height),
            stencil: KnownPlane::new(width, height),
        }
    }

    /// The planes of `written` that have a known value and are not yet marked everywhere:
    /// what a draw writing those must mark.
    pub fn tracked(&self, written: PlanesWritten) -> PlanesWritten {
        PlanesWritten {
            color: written.color && self.color.marking(),
            depth: written.depth && self.depth.marking(),
            stencil: written.stencil && self.stencil.marking(),
        }
    }

    /// A primitive with these window vertices is about to be drawn into `planes`: mark every
    /// pixel it may write, the vertices' bounding box grown by `margin` pixels. Non-finite
    /// positions mark the whole buffer.
    #[inline]
    pub fn mark_around<'v>(
        &mut self,
        vertices: impl IntoIterator<Item = &'v WindowVertex>,
        margin: f32,
        planes: PlanesWritten,
    ) {
        let planes = self.tracked(planes);
        if !planes.any() {
            return;
        }
        let (mut x0, mut y0) = (f32::INFINITY, f32::INFINITY);
        let (mut x1, mut y1) = (f32::NEG_INFINITY, f32::NEG_INFINITY);
        let mut finite = !margin.is_nan();
        // Plain comparisons (not f32::min, which handles NaN): NaN fails `finite` anyway.
        for v in vertices {
            finite &= v.x.is_finite() && v.y.is_finite();
            x0 = if v.x < x0 { v.x } else { x0 };
            y0 = if v.y < y0 { v.y } else { y0 };
            x1 = if v.x > x1 { v.x } else { x1 };
            y1 = if v.y > y1 { v.y } else { y1 };
        }
        let bounds = if finite {
            [x0 - margin, y0 - margin, x1 + margin, y1 + margin]
        } else {
            [
                f32::NEG_INFINITY,
                f32::NEG_INFINITY,
                f32::INFINITY,
                f32::INFINITY,
            ]
        };
        if planes.color {
            self.color.mark(bounds);
        }
        if planes.depth {
            self.depth.mark(bounds);
        }
        if planes.stencil {
            self.stencil.mark(bounds);
        }
    }
}

/// The planes a draw may write.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PlanesWritten {
    pub color: bool,
    pub depth: bool,
    pub stencil: bool,
}

impl PlanesWritten {
    /// Those of a draw under `plan`: depth only with depth writes on (the plan has them off
    /// without the depth test), stencil only with the stencil test.
    pub fn of(plan: &RasterPlan) -> PlanesWritten {
        PlanesWritten {
            color: true,
            depth: plan.depth_write,
            stencil: plan.fragment.stencil.is_some(),
        }
    }

    pub fn any(self) -> bool {
        self.color || self.depth || self.stencil
    }
}

/// A context's drawing buffer: the [`RenderTarget`] and what is known of its contents. Pixels
/// change only through [`TrackedTarget::clear`] and [`TrackedTarget::draw`], which keep the
/// knowledge true.
#[derive(Debug, Default)]
pub struct TrackedTarget {
    target: RenderTarget,
    known: KnownContents,
}

impl core::ops::Deref for TrackedTarget {
    type Target = Framebuffer;
    /// The buffer's layout; its pixels may be behind the recorded work.
    fn deref(&self) -> &Framebuffer {
        &self.target
    }
}

impl From<Framebuffer> for TrackedTarget {
    fn from(fb: Framebuffer) -> TrackedTarget {
        TrackedTarget::new(fb)
    }
}

impl TrackedTarget {
    /// `fb`, whose contents are taken as unknown.
    pub fn new(fb: Framebuffer) -> TrackedTarget {
        let known = KnownContents::unknown(fb.width, fb.height);
        TrackedTarget {
            target: RenderTarget::new(fb),
            known,
        }
    }

    /// The pixels, with all recorded work done.
    pub fn pixels(&mut self) -> &Framebuffer {
        self.target.pixels()
    }

    /// The pixels with all recorded work done, and what is known of them (marks settled).
    pub fn pixels_and_known(&mut self) -> (&Framebuffer, &KnownContents) {
        self.known.color.settle();
        self.known.depth.settle();
        self.known.stencil.settle();
        (self.target.pixels(), &self.known)
    }

    /// Nothing recorded is waiting.
    pub fn is_flushed(&self) -> bool {
        self.target.is_flushed()
    }

    /// How many flushes ran on threads started for them so far.
    pub fn parallel_flushes(&self) -> u64 {
        self.target.parallel_flushes()
    }

    /// [`RenderTarget::set_helper`].
    pub fn set_helper(&mut self, helper: std::sync::Weak<dyn super::deferred::FlushHelper>) {
        self.target.set_helper(helper);
    }

    /// [`RenderTarget::set_defer`].
    pub fn set_defer(&mut self, defer: bool) {
        self.target.set_defer(defer);
    }

    /// [`RenderTarget::set_timed`].
    pub fn set_timed(&mut self, timed: bool) {
        self.target.set_timed(timed);
    }

    /// [`RenderTarget::flush_time`].
    pub fn flush_time(&self) -> (std::time::Duration, bool) {
        self.target.flush_time()
    }

    /// [`RenderTarget::helper_wanted`].
    pub fn helper_wanted(&mut self) -> bool {
        self.target.helper_wanted()
    }

    /// Put `plane` in place of the colour plane, recorded work left waiting; the old plane's
    /// pixels are copied into it when `carry` (same length), else its contents are taken as
    /// unknown. Returns the old plane.
    pub fn replace_color(&mut self, mut plane: ColorPlane, carry: bool) -> ColorPlane {
        if carry {
            plane.copy_from_slice(&self.target.color);
        } else {
            self.forget_color();
        }
        self.target.replace_color(plane)
    }

    /// Take the colour plane's contents as unknown (its memory may have been written by
    /// someone else).
    pub fn forget_color(&mut self) {
        self.known.color = KnownPlane::new(self.target.width, self.target.height);
    }

    /// Run all recorded work on the pixels.
    pub fn flush(&mut self) {
        self.target.flush();
    }

    /// Mark with `mark`, then run `band_work` on every band of the pixels after the recorded
    /// work, the bands cut for the work estimated per tile ([`RenderTarget::run_bands`]).
    pub fn draw_in_bands(
        &mut self,
        mark: impl FnOnce(&mut KnownContents),
        tile_work: &[u64],
        band_work: &(dyn Fn(&mut FramebufferRows, PixelRect) + Sync),
    ) {
        mark(&mut self.known);
        self.target.run_bands(tile_work, band_work);
    }

    /// Start recording the primitives of one draw under `plan`; each must be marked in the
    /// returned contents (with [`KnownContents::mark_around`]) as it is recorded.
    pub fn draw<'a>(&'a mut self, plan: &'a RasterPlan) -> (TargetDraw<'a>, &'a mut KnownContents) {
        (self.target.draw(plan), &mut self.known)
    }

    /// glClear. A plane cleared to the value it is known to hold (the usual clear at the
    /// start of a frame) is only rewritten where draws may have changed it, at once when no
    /// recorded work is waiting; the rest is recorded among the draws as before.
    pub fn clear(&mut self, params: &ClearParams) {
        let (width, height) = (self.target.width, self.target.height);
        let Some((rect, whole)) = clear::clear_rect(params, width, height) else {
            return;
        };
        let flushed = self.target.is_flushed();
        let known = &mut self.known;
        let mut recorded = *params;
        let mut fill_color = None;
        let mut fill_depth = None;
        let mut fill_stencil = None;
        if let Some((rgba, mask)) = clear::color_value(params) {
            let full_mask = mask == [true; 4];
            if flushed && known.color.repeats(rgba, whole, full_mask) {
                recorded.color = None;
                fill_color = Some(rgba);
            } else {
                known.color.cleared(rgba, rect, whole, full_mask);
            }
        }
        if let Some(value) = clear::depth_value(params, self.target.depth_bits, whole) {
            if flushed && known.depth.repeats(value, whole, true) {
                recorded.depth = None;
                fill_depth = Some(value);
            } else {
                known.depth.cleared(value, rect, whole, true);
            }
        }
        if let Some((value, write_mask)) = clear::stencil_value(params, self.target.stencil_bits) {
            let full_mask = write_mask == u8::MAX;
            if flushed && known.stencil.repeats(value, whole, full_mask) {
                recorded.stencil = None;
                fill_stencil = Some(value);
            } else {
                known.stencil.cleared(value, rect, whole, full_mask);
            }
        }
        if fill_color.is_some() || fill_depth.is_some() || fill_stencil.is_some() {
            // Nothing is recorded, so this runs no work: the fills come in order.
            let fb = self.target.pixels_mut();
            if let Some(rgba) = fill_color {
                known.color.settle();
                clear::fill_dirty(&mut fb.color, (width, height), known.color.dirty(), rgba);
                known.color.reset();
            }
            if let Some(value) = fill_depth {
                known.depth.settle();
                clear::fill_dirty(&mut fb.depth, (width, height), known.depth.dirty(), value);
                known.depth.reset();
            }
            if let Some(value) = fill_stencil {
                known.stencil.settle();
                clear::fill_dirty(
                    &mut fb.stencil,
                    (width, height),
                    known.stencil.dirty(),
                    value,
                );
                known.stencil.reset();
            }
        }
        let depth_bits = self.target.depth_bits;
        let stencil_bits = self.target.stencil_bits;
        if clear::color_value(&recorded).is_some()
            || clear::depth_value(&recorded, depth_bits, whole).is_some()
            || clear::stencil_value(&recorded, stencil_bits).is_some()
        {
            self.target.clear(&recorded);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vertex(x: f32, y: f32) -> WindowVertex {
        WindowVertex {
            x,
            y,
            ..WindowVertex::default()
        }
    }

    fn known_all(width: usize, height: usize) -> KnownContents {
        let mut known = KnownContents::unknown(width, height);
        known.color.value = Some([1, 2, 3, 4]);
        known.depth.value = Some(7);
        known
    }

    const COLOUR_AND_DEPTH: PlanesWritten = PlanesWritten {
        color: true,
        depth: true,
        stencil: false,
    };

    #[test]
    fn a_primitive_marks_its_bounds_with_slack_and_nothing_far_away() {
        // 640 columns: chunks of 10.
        let mut known = known_all(640, 100);
        known.mark_around(&[vertex(100.0, 50.0)], 2.0, COLOUR_AND_DEPTH);
        known.color.settle();
        let dirty = known.color.dirty();
        assert_eq!(dirty.chunk, 10);
        // 100 - 2 - 1 = 97 .. 100 + 2 + 2 = 104 (exclusive): chunks 9 and 10.
        assert_eq!(dirty.row_extent(50), Some((90, 110)));
        // Rows 47..54, in bands of 4: 44..56.
        assert_eq!(dirty.marked_rows(), 44..56);
        assert_eq!(dirty.row(43), 0);
        assert_eq!(dirty.row(56), 0);
        assert_eq!(dirty.extent_pixels(), 20 * 12);
        assert!(
            known.stencil.dirty().is_empty(),
            "stencil is neither known nor written"
        );
    }

    #[test]
    fn non_finite_positions_or_margins_mark_the_whole_plane() {
        for (v, margin) in [
            (vertex(f32::NAN, 3.0), 1.0),
            (vertex(3.0, f32::INFINITY), 1.0),
            (vertex(3.0, 3.0), f32::NAN),
            // Huge but finite: the bounds clamp to the buffer.
            (vertex(-1.0e30, -1.0e30), 2.0e30),
        ] {
            let mut known = known_all(50, 40);
            known.mark_around(&[v, vertex(10.0, 10.0)], margin, COLOUR_AND_DEPTH);
            known.depth.settle();
            let dirty = known.depth.dirty();
            assert_eq!(dirty.marked_rows(), 0..40, "{v:?} {margin}");
            assert!((0..40).all(|y| dirty.row_extent(y) == Some((0, 50))));
        }
    }

    #[test]
    fn many_primitives_mark_the_whole_plane() {
        let mut known = known_all(64, 64);
        for i in 0..=PENDING_RECTS {
            known.mark_around(&[vertex(1.0, i as f32 * 0.1)], 1.0, COLOUR_AND_DEPTH);
        }
        assert!(
            known.color.everywhere && known.tracked(COLOUR_AND_DEPTH) == PlanesWritten::default()
        );
        known.color.settle();
        assert_eq!(known.color.dirty().extent_pixels(), 64 * 64);
    }
}
