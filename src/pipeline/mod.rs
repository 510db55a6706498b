//! Vertices in, clipped window-space primitives out: the modelview/projection transform,
//! per-vertex lighting, primitive assembly for the ten glBegin modes, clipping against the
//! view volume, the viewport transform, and polygon modes. Filled triangles, lines and points
//! are handed to [`crate::raster`].

mod assemble;
mod clip;
pub mod lighting;
mod stage;
mod transform;
mod viewport;
mod worker;

use std::cell::RefCell;

use crate::raster::fragment::PreparedPlan;
use crate::raster::framebuffer::{KnownContents, PlanesWritten, TrackedTarget};
use crate::raster::plan::PixelRect;
use crate::raster::{FramebufferRows, RasterPlan, SetupTriangle, WindowVertex, setup};
use crate::state::State;
use crate::state::lighting::MaterialChange;
use clip::ClippedPolygon;
use stage::{PrimitiveStage, RasterSink, StageConfig, TargetSink};
use viewport::ViewportTransform;

pub use transform::{Scratch, StageOptions, vertex_stage};
pub use worker::DrawTarget;

/// A vertex as the application specified it between glBegin and glEnd: object-space position
/// and the current attributes latched at the glVertex call.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObjVertex {
    pub position: [f32; 4],
    pub color: [f32; 4],
    pub normal: [f32; 3],
}

/// The ten glBegin modes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Primitive {
    Points,
    Lines,
    LineLoop,
    LineStrip,
    Triangles,
    TriangleStrip,
    TriangleFan,
    Quads,
    QuadStrip,
    Polygon,
}

impl Primitive {
    /// The mode for a GLenum, or None for an invalid mode.
    pub fn from_gl(mode: u32) -> Option<Primitive> {
        Some(match mode {
            0x0000 => Primitive::Points,
            0x0001 => Primitive::Lines,
            0x0002 => Primitive::LineLoop,
            0x0003 => Primitive::LineStrip,
            0x0004 => Primitive::Triangles,
            0x0005 => Primitive::TriangleStrip,
            0x0006 => Primitive::TriangleFan,
            0x0007 => Primitive::Quads,
            0x0008 => Primitive::QuadStrip,
            0x0009 => Primitive::Polygon,
            _ => return None,
        })
    }

    /// Triangles, quads or polygons (filled when the polygon mode is GL_FILL), not points or
    /// lines.
    pub fn is_polygonal(self) -> bool {
        !matches!(
            self,
            Primitive::Points | Primitive::Lines | Primitive::LineStrip | Primitive::LineLoop
        )
    }
}

/// A vertex after per-vertex processing, in clip space, with its (clamped) colours.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ClipVertex {
    pub clip: [f32; 4],
    /// Primary colour `[front, back]`, clamped to [0, 1].
    pub color: [[f32; 4]; 2],
    /// Secondary colour `[front, back]`, clamped to [0, 1]; zero unless used.
    pub specular: [[f32; 4]; 2],
}

thread_local! {
    /// Per-thread vertex-stage buffers for [`draw`], so steady-state drawing never allocates.
    static SCRATCH: RefCell<Scratch> = RefCell::new(Scratch::default());
}

/// Draw one glBegin/glEnd batch (or an equivalent vertex list) under `state`: its primitives
/// are set up and recorded in `fb`, which rasterizes them when flushed.
pub fn draw(
    state: &State,
    fb: &mut DrawTarget,
    primitive: Primitive,
    vertices: &[ObjVertex],
    material_changes: &[MaterialChange],
) {
    SCRATCH.with(|scratch| match scratch.try_borrow_mut() {
        Ok(mut scratch) => draw_with_scratch(
            &mut scratch,
            state,
            fb,
            primitive,
            vertices,
            material_changes,
        ),
        // Only reachable if a draw re-entered itself; use a private buffer rather than panic.
        Err(_) => draw_with_scratch(
            &mut Scratch::default(),
            state,
            fb,
            primitive,
            vertices,
            material_changes,
        ),
    });
}

/// [`draw`] with caller-owned buffers (for a context that keeps its own [`Scratch`]).
pub fn draw_with_scratch(
    scratch: &mut Scratch,
    state: &State,
    fb: &mut DrawTarget,
    primitive: Primitive,
    vertices: &[ObjVertex],
    material_changes: &[MaterialChange],
) {
    if vertices.is_empty() {
        return;
    }
    let layout = fb.layout();
    let plan = state.raster_plan(layout);
    crate::trace::draw_plan(state, &plan, material_changes);
    let height = layout.height;
    let phong = state
        .per_pixel_lighting()
        .then(|| lighting::PixelLighting::new(state, material_changes));
    let work = transform::vertex_work(state, vertices.len());
    let compact = worker::CompactVertex::suits(&plan);
    if phong.is_none() && primitive.is_polygonal() && fb.can_hand_over(work) {
        // The vertex stage here; the triangles of the direct route set up and rasterized on
        // the draw thread, the others here after its batches.
        let changes = material_changes;
        let config = transform_part(
            scratch, state, &plan, height, primitive, vertices, 0, changes,
        );
        if config.draw_pipeline {
            if config.unfilled {
                let mut sink = target_sink(fb.target_mut(), &plan, None);
                let buffers = StageBuffers::of(scratch);
                stage_part(buffers, &config, primitive, vertices.len(), &mut sink);
                return;
            }
            // Clipped (or through the draw module's stages) here, the filled triangles that
            // come out set up and rasterized on the thread.
            fb.hand_over(|batch| {
                batch.compact.clear();
                batch.window.clear();
                batch.clipped.clear();
                let mut sink = worker::TriangleCollector {
                    compact: compact.then_some(&mut batch.compact),
                    window: &mut batch.window,
                    triangles: &mut batch.clipped,
                };
                let buffers = StageBuffers::of(scratch);
                stage_part(buffers, &config, primitive, vertices.len(), &mut sink);
                batch.work = worker::Work::Collected { plan, compact };
            });
            return;
        }
        // While the thread is behind, compact batches that snap are assembled and culled
        // here too (fastest of 9: light_attenuation 0.96, light_emission 0.92,
        // light_rescale_normal 0.94 of their time; doing so always cost light_eight_mixed,
        // whose eight lights keep this side the busier, 1.13 against 1.03 now); then they can
        // also be held back from the thread ([`DrawTarget::hand_over`]).
        // A large draw of separate triangles or quads crosses in parts, in order, so that the
        // ring fills and the caller takes its share (assembling and holding the later parts)
        // instead of waiting for the thread to draw all of it.
        let part = match primitive {
            Primitive::Triangles if compact => PART_PRIMITIVES * 3,
            Primitive::Quads if compact => PART_PRIMITIVES * 4,
            _ => vertices.len(),
        };
        for start in (0..vertices.len()).step_by(part) {
            let end = (start + part).min(vertices.len());
            let assemble_here = compact && fb.caller_assembles(BACKLOG_TO_ASSEMBLE);
            fb.hand_over(|batch| {
                let window = if compact {
                    let window = &scratch.window[start..end];
                    batch.compact.clear();
                    batch
                        .compact
                        .extend(window.iter().map(worker::CompactVertex::of));
                    window
                } else {
                    core::mem::swap(&mut batch.window, &mut scratch.window);
                    &batch.window[..]
                };
                batch.work = if assemble_here && stage::snap_batch(window, &mut batch.snapped) {
                    batch.triangles.clear();
                    let mut list = stage::TriangleList {
                        config: &config,
                        snapped: &batch.snapped,
                        triangles: &mut batch.triangles,
                    };
                    assemble::assemble_direct(primitive, window.len(), config.flat, &mut list);
                    worker::Work::Triangles {
                        flat: config.flat,
                        plan,
                    }
                } else {
                    worker::Work::Draw {
                        config,
                        plan,
                        primitive,
                        compact,
                    }
                };
            });
        }
        return;
    }
    let mut sink = target_sink(fb.target_mut(), &plan, phong.as_ref());
    run(
        scratch,
        state,
        &plan,
        height,
        primitive,
        vertices,
        material_changes,
        &mut sink,
    );
}

/// Batches waiting for the draw thread from which the caller assembles and culls the next
/// one itself.
const BACKLOG_TO_ASSEMBLE: usize = 2;
/// Triangles or quads a part of a large draw hands over (see [`draw_with_scratch`]).
const PART_PRIMITIVES: usize = 128;

/// The draw thread's part of a batch [`draw_with_scratch`] handed over: what [`stage_part`]
/// would have done on the calling thread, into the same target. `unpacked` holds the vertices
/// of compact batches.
fn draw_batch(
    batch: &mut worker::Batch,
    fb: &mut TrackedTarget,
    polygon: &mut ClippedPolygon,
    unpacked: &mut Vec<WindowVertex>,
) {
    match &batch.work {
        worker::Work::Nothing => {}
        worker::Work::Draw {
            config,
            plan,
            primitive,
            compact,
        } => {
            let window = batch_vertices(*compact, &batch.compact, &batch.window, unpacked);
            let mut sink = target_sink(fb, plan, None);
            let buffers = StageBuffers {
                // (The direct route reads neither clip-space vertices nor outcodes.)
                vertices: &[],
                window,
                outcodes: &[],
                polygon,
                snapped: &mut batch.snapped,
            };
            stage_part(buffers, config, *primitive, window.len(), &mut sink);
        }
        worker::Work::Triangles { flat, plan } => {
            let window = unpack(&batch.compact, unpacked);
            let mut sink = target_sink(fb, plan, None);
            for &(v, ccw) in &batch.triangles {
                let w = v.map(|i| &window[i as usize]);
                let s = v.map(|i| batch.snapped[i as usize]);
                sink.snapped_triangle(w, flat.then_some(w[2]), s, ccw);
            }
        }
        worker::Work::Collected { plan, compact } => {
            let window = batch_vertices(*compact, &batch.compact, &batch.window, unpacked);
            let mut sink = target_sink(fb, plan, None);
            for &[a, b, c, provoking] in &batch.clipped {
                let v = [a, b, c].map(|i| &window[i as usize]);
                // (The provoking vertex is the first unless the stage named another: what
                // the target's sink takes for none.)
                sink.triangle(v, Some(&window[provoking as usize]));
            }
        }
        worker::Work::Clear(params) => fb.clear(params),
    }
}

/// Batches the caller held back from a busy draw thread (triangle lists it assembled or
/// clipped, [`worker::Work::Triangles`] and [`worker::Work::Collected`]), drawn into `fb` in
/// bands of rows, on the caller and the thread together: each band takes every batch's
/// triangles that reach it, sets them up as the thread would and rasterizes their pixels in
/// the band, in submission order, so the pixels are the thread's. Marked in the known contents
/// first, as the thread's sink would mark them.
pub(crate) fn draw_held(held: &[worker::Batch], fb: &mut TrackedTarget) {
    let mark = |known: &mut KnownContents| {
        let mut unpacked = Vec::new();
        for batch in held {
            let Some((plan, compact)) = held_plan(batch) else {
                continue;
            };
            let planes = known.tracked(PlanesWritten::of(plan));
            if !planes.any() {
                continue;
            }
            let window = batch_vertices(compact, &batch.compact, &batch.window, &mut unpacked);
            let mut mark = |v: [u32; 3]| {
                known.mark_around(v.map(|i| &window[i as usize]), TRIANGLE_MARGIN, planes);
            };
            // (Only the list of the batch's kind: a batch's other lists keep what an earlier
            // use of its buffers left there.)
            match &batch.work {
                worker::Work::Triangles { .. } => {
                    batch.triangles.iter().for_each(|&(v, _)| mark(v))
                }
                _ => batch
                    .clipped
                    .iter()
                    .for_each(|&[a, b, c, _]| mark([a, b, c])),
            }
        }
    };
    let tile_work = held_tile_work(held, fb.width, fb.height);
    fb.draw_in_bands(mark, &tile_work, &|rows, band| {
        let mut unpacked = Vec::new();
        let mut set_up = SetupTriangle::default();
        for batch in held {
            let mut band = BandDraw {
                rows: &mut *rows,
                band,
                set_up: &mut set_up,
                prepared: None,
            };
            match &batch.work {
                worker::Work::Triangles { .. } => band.triangles(batch, &mut unpacked),
                worker::Work::Collected { .. } => band.collected(batch, &mut unpacked),
                _ => debug_assert!(false, "a held batch that is not a triangle list"),
            }
        }
    });
}

/// A held batch's raster plan and whether its vertices are compact.
fn held_plan(batch: &worker::Batch) -> Option<(&RasterPlan, bool)> {
    match &batch.work {
        worker::Work::Triangles { plan, .. } => Some((plan, true)),
        worker::Work::Collected { plan, compact } => Some((plan, *compact)),
        _ => None,
    }
}

/// The held batches' work estimated per tile of rows (the bins' tiles): each batch's
/// triangles spread over the tiles its rows reach (its snapped rows, or its clip rectangle's),
/// so that the bands are cut where the work is.
fn held_tile_work(held: &[worker::Batch], width: usize, height: usize) -> Vec<u64> {
    use crate::raster::deferred::TILE_ROWS;
    let tiles = height.div_ceil(TILE_ROWS);
    let mut work = vec![0u64; tiles];
    let subpixel_bits = crate::raster::convert::SUBPIXEL_BITS;
    for batch in held {
        let Some((plan, _)) = held_plan(batch) else {
            continue;
        };
        let clip = setup::clip_rect(plan, width, height);
        let (mut y0, mut y1) = (clip.y0, clip.y1);
        let count = match &batch.work {
            worker::Work::Triangles { .. } => {
                let rows = batch.snapped.iter().map(|p| p[1] >> subpixel_bits);
                if let (Some(low), Some(high)) = (rows.clone().min(), rows.max()) {
                    // (A row of slack each side, as the bands take them.)
                    y0 = y0.max(low.saturating_sub(1));
                    y1 = y1.min(high.saturating_add(2));
                }
                batch.triangles.len()
            }
            _ => batch.clipped.len(),
        };
        if count == 0 || y0 >= y1 || tiles == 0 {
            continue;
        }
        let tile = |y: i32| (usize::try_from(y).unwrap_or(0) / TILE_ROWS).min(tiles - 1);
        let (first, last) = (tile(y0), tile(y1 - 1));
        let share = count as u64 / (last - first + 1) as u64 + 1;
        for tile_work in &mut work[first..=last] {
            *tile_work += share;
        }
    }
    work
}

/// One held batch drawn into one band of rows (see [`draw_held`]).
struct BandDraw<'a, 'r> {
    rows: &'a mut FramebufferRows<'r>,
    band: PixelRect,
    set_up: &'a mut SetupTriangle,
    /// The batch's plan's choices in this band, once a triangle reached it.
    prepared: Option<PreparedPlan<'a>>,
}

impl<'a> BandDraw<'a, '_> {
    /// The plan's clip rectangle in the buffer, when it meets the band.
    fn clip(&self, plan: &RasterPlan) -> Option<PixelRect> {
        let clip = setup::clip_rect(plan, self.rows.width, self.rows.height);
        crate::raster::coverage::intersect(clip, self.band).map(|_| clip)
    }

    /// Rasterize the primitive set up in `set_up` under `plan` where it reaches the band.
    fn rasterize(&mut self, plan: &'a RasterPlan) {
        let bounds = self.set_up.coverage.bounds;
        if bounds.y1 <= self.band.y0 || bounds.y0 >= self.band.y1 {
            return;
        }
        let smooth = self.set_up.shading.smooth;
        let prepared = match &mut self.prepared {
            Some(prepared) if prepared.fits(smooth) => prepared,
            unprepared => unprepared.insert(PreparedPlan::new(self.rows, plan, smooth, self.band)),
        };
        prepared.rasterize(self.rows, self.set_up);
    }

    /// The triangles of a [`worker::Work::Triangles`] batch that reach the band.
    fn triangles(&mut self, batch: &'a worker::Batch, unpacked: &mut Vec<WindowVertex>) {
        let worker::Work::Triangles { flat, plan } = &batch.work else {
            return;
        };
        let Some(clip) = self.clip(plan) else {
            return;
        };
        // Rows a triangle can cover, from its snapped positions (pixel centres at whole
        // multiples of one pixel's subpixels), with a row of slack on each side.
        let (first_row, end_row) = (i64::from(self.band.y0) - 1, i64::from(self.band.y1) + 1);
        let subpixel_bits = crate::raster::convert::SUBPIXEL_BITS;
        let outside = |low: i64, high: i64| {
            (high >> subpixel_bits) < first_row || (low >> subpixel_bits) >= end_row
        };
        let (low, high) = batch
            .snapped
            .iter()
            .fold((i64::MAX, i64::MIN), |(low, high), p| {
                (low.min(i64::from(p[1])), high.max(i64::from(p[1])))
            });
        if batch.snapped.is_empty() || outside(low, high) {
            return;
        }
        let window = unpack(&batch.compact, unpacked);
        for &(v, ccw) in &batch.triangles {
            let s = v.map(|i| batch.snapped[i as usize]);
            let ys = s.map(|p| i64::from(p[1]));
            if outside(ys[0].min(ys[1]).min(ys[2]), ys[0].max(ys[1]).max(ys[2])) {
                continue;
            }
            let w = v.map(|i| &window[i as usize]);
            let provoking = if *flat { w[2] } else { w[0] };
            let xs = s.map(|p| i64::from(p[0]));
            let set_up = &mut *self.set_up;
            if setup::setup_facing_triangle_into(
                set_up, plan, w, provoking, clip, xs, ys, true, ccw,
            ) {
                self.rasterize(plan);
            }
        }
    }

    /// The triangles of a [`worker::Work::Collected`] batch that reach the band.
    fn collected(&mut self, batch: &'a worker::Batch, unpacked: &mut Vec<WindowVertex>) {
        let worker::Work::Collected { plan, compact } = &batch.work else {
            return;
        };
        let Some(clip) = self.clip(plan) else {
            return;
        };
        // Rows a triangle can cover, from its window positions, with two rows of slack (NaN
        // fails the tests, and setup refuses it).
        let (first_row, end_row) = (self.band.y0 as f32 - 2.0, self.band.y1 as f32 + 2.0);
        let window = batch_vertices(*compact, &batch.compact, &batch.window, unpacked);
        for &[a, b, c, provoking] in &batch.clipped {
            let v = [a, b, c].map(|i| &window[i as usize]);
            let (low, high) = (
                v[0].y.min(v[1].y).min(v[2].y),
                v[0].y.max(v[1].y).max(v[2].y),
            );
            if high < first_row || low > end_row {
                continue;
            }
            let provoking = &window[provoking as usize];
            if setup::setup_triangle_into(self.set_up, plan, v, provoking, clip) {
                self.rasterize(plan);
            }
        }
    }
}

/// A batch's window vertices: `compact` unpacked into `unpacked` when the batch crossed in
/// compact form (`is_compact`), else `window`.
fn batch_vertices<'a>(
    is_compact: bool,
    compact: &[worker::CompactVertex],
    window: &'a [WindowVertex],
    unpacked: &'a mut Vec<WindowVertex>,
) -> &'a [WindowVertex] {
    if is_compact {
        unpack(compact, unpacked)
    } else {
        window
    }
}

/// `compact` unpacked into the start of `unpacked` (grown as needed; the fields compact
/// vertices do not hold stay at their defaults, as nothing else is written there).
fn unpack<'a>(
    compact: &[worker::CompactVertex],
    unpacked: &'a mut Vec<WindowVertex>,
) -> &'a [WindowVertex] {
    if unpacked.len() < compact.len() {
        unpacked.resize(compact.len(), WindowVertex::default());
    }
    let unpacked = &mut unpacked[..compact.len()];
    for (v, c) in unpacked.iter_mut().zip(compact) {
        c.unpack_into(v);
    }
    unpacked
}

/// The sink of a draw into `fb` under `plan`: its primitives set up and recorded (or drawn),
/// each marked in the target's known contents first.
fn target_sink<'a>(
    fb: &'a mut TrackedTarget,
    plan: &'a RasterPlan,
    phong: Option<&'a lighting::PixelLighting>,
) -> MarkingSink<'a, TargetSink<'a>> {
    let (draw, known) = fb.draw(plan);
    MarkingSink::new(TargetSink { draw, phong }, known, plan)
}

/// A raster sink that marks the pixels each primitive may write in the target's
/// [`KnownContents`] before passing it on (what lets a repeated clear skip the rest).
struct MarkingSink<'a, S> {
    inner: S,
    known: &'a mut KnownContents,
    /// The planes the draw may write that have a known value (none: nothing to mark).
    planes: PlanesWritten,
    /// Pixels beyond its endpoints' bounding box a line may reach.
    line_margin: f32,
    /// Pixels beyond its centre a point may reach.
    point_margin: f32,
}

/// Pixels beyond its vertices' bounding box a filled triangle may reach: it covers the pixels
/// whose centres lie inside it after its vertices snap to 1/256 pixel (together with the one
/// pixel of slack `mark_around` adds on each side, a whole pixel more than that can reach).
const TRIANGLE_MARGIN: f32 = 1.0;
/// Beyond half its width (rounded to whole pixels) or half its size (rounded up), what a
/// line's half-pixel end extension and the rounding can add, with slack.
const WIDE_SLACK: f32 = 1.5;

impl<'a, S: RasterSink> MarkingSink<'a, S> {
    fn new(inner: S, known: &'a mut KnownContents, plan: &RasterPlan) -> MarkingSink<'a, S> {
        // A NaN size gives a NaN margin, which marks the whole buffer.
        let half = |size: f32| size.max(1.0) * 0.5 + WIDE_SLACK;
        let half = |size: f32| if size.is_nan() { f32::NAN } else { half(size) };
        MarkingSink {
            inner,
            planes: known.tracked(PlanesWritten::of(plan)),
            known,
            line_margin: half(plan.line_width),
            point_margin: half(plan.point_size),
        }
    }
}

impl<S> MarkingSink<'_, S> {
    #[inline]
    fn mark_triangle(&mut self, v: [&WindowVertex; 3]) {
        if self.planes.any() {
            self.known.mark_around(v, TRIANGLE_MARGIN, self.planes);
        }
    }
}

impl<S: RasterSink> RasterSink for MarkingSink<'_, S> {
    #[inline]
    fn triangle(&mut self, v: [&WindowVertex; 3], flat_from: Option<&WindowVertex>) {
        self.mark_triangle(v);
        self.inner.triangle(v, flat_from);
    }
    #[inline]
    fn snapped_triangle(
        &mut self,
        v: [&WindowVertex; 3],
        flat_from: Option<&WindowVertex>,
        snapped: [[i32; 2]; 3],
        ccw: bool,
    ) {
        self.mark_triangle(v);
        self.inner.snapped_triangle(v, flat_from, snapped, ccw);
    }
    #[inline]
    fn line(&mut self, v: &[WindowVertex; 2]) {
        if self.planes.any() {
            self.known.mark_around(v, self.line_margin, self.planes);
        }
        self.inner.line(v);
    }
    #[inline]
    fn point(&mut self, v: &WindowVertex) {
        if self.planes.any() {
            self.known.mark_around([v], self.point_margin, self.planes);
        }
        self.inner.point(v);
    }
    fn per_pixel_lighting(&self) -> Option<&lighting::PixelLighting> {
        self.inner.per_pixel_lighting()
    }
}

/// Vertices per part of a large GL_POINTS batch: each part is transformed and drawn before
/// the next, so its clip-space and window vertices (about 200 bytes each) are still in L2 when
/// the points are set up, instead of a whole batch of them written out to memory and read
/// back. Points are independent primitives drawn in order and their route does not depend on
/// the batch, so the parts give the whole batch's pixels.
const POINT_PART: usize = 2048;

/// The whole pipeline for one batch into any raster sink.
#[allow(clippy::too_many_arguments)]
fn run<R: RasterSink>(
    scratch: &mut Scratch,
    state: &State,
    plan: &crate::raster::RasterPlan,
    fb_height: usize,
    primitive: Primitive,
    vertices: &[ObjVertex],
    material_changes: &[MaterialChange],
    sink: &mut R,
) {
    // (Per-pixel lighting takes its inputs for the whole batch.)
    let in_parts = primitive == Primitive::Points && sink.per_pixel_lighting().is_none();
    let n = vertices.len();
    let part = if in_parts { POINT_PART } else { n.max(1) };
    // (An empty batch still runs once, as a part of no vertices.)
    for first in (0..n.max(1)).step_by(part) {
        let vertices = &vertices[first..(first + part).min(n)];
        let changes = material_changes;
        run_part(
            scratch, state, plan, fb_height, primitive, vertices, first, changes, sink,
        );
    }
}

/// [`run`] for `vertices`, which start at index `first` of their batch (`material_changes`
/// are the batch's).
#[allow(clippy::too_many_arguments)]
fn run_part<R: RasterSink>(
    scratch: &mut Scratch,
    state: &State,
    plan: &crate::raster::RasterPlan,
    fb_height: usize,
    primitive: Primitive,
    vertices: &[ObjVertex],
    first: usize,
    material_changes: &[MaterialChange],
    sink: &mut R,
) {
    let changes = material_changes;
    let config = transform_part(
        scratch, state, plan, fb_height, primitive, vertices, first, changes,
    );
    if let Some(lighting) = sink.per_pixel_lighting() {
        transform::per_pixel_inputs(lighting, vertices, material_changes, &mut scratch.window);
    }
    stage_part(
        StageBuffers::of(scratch),
        &config,
        primitive,
        vertices.len(),
        sink,
    );
}

/// The vertex stage of [`run_part`]: `vertices` transformed, lit and in window space in
/// `scratch`, and the primitive stage's plan for them.
#[allow(clippy::too_many_arguments)]
fn transform_part(
    scratch: &mut Scratch,
    state: &State,
    plan: &crate::raster::RasterPlan,
    fb_height: usize,
    primitive: Primitive,
    vertices: &[ObjVertex],
    first: usize,
    material_changes: &[MaterialChange],
) -> StageConfig {
    let viewport = ViewportTransform::new(&state.viewport, state.depth_range, fb_height);
    let user_planes = clip::user_planes(state);
    let any_clipped = transform::run(
        state,
        vertices,
        first,
        material_changes,
        &viewport,
        &user_planes,
        scratch,
    ) != 0;
    let mut config = StageConfig::new(state, plan, primitive, viewport, any_clipped);
    config.user_planes = user_planes.0;
    config
}

/// The buffers the primitive stage reads (a [`Scratch`]'s, or a batch's on the draw thread).
struct StageBuffers<'a> {
    vertices: &'a [ClipVertex],
    window: &'a [WindowVertex],
    outcodes: &'a [u16],
    polygon: &'a mut ClippedPolygon,
    snapped: &'a mut Vec<[i32; 2]>,
}

impl<'a> StageBuffers<'a> {
    fn of(scratch: &'a mut Scratch) -> StageBuffers<'a> {
        StageBuffers {
            vertices: &scratch.vertices,
            window: &scratch.window,
            outcodes: &scratch.outcodes,
            polygon: &mut scratch.polygon,
            snapped: &mut scratch.snapped,
        }
    }
}

/// The primitive stage of [`run_part`]: the `count` vertices in `buffers` assembled into
/// primitives, clipped and handed to `sink`.
fn stage_part<R: RasterSink>(
    buffers: StageBuffers<'_>,
    config: &StageConfig,
    primitive: Primitive,
    count: usize,
    sink: &mut R,
) {
    let StageBuffers {
        vertices: clip_vertices,
        window,
        outcodes,
        polygon,
        snapped,
    } = buffers;
    // (Only the direct route's triangles take snapped vertices.)
    let direct_triangles = primitive.is_polygonal() && !config.draw_pipeline;
    let snapped = (direct_triangles && stage::snap_batch(window, snapped)).then_some(&snapped[..]);
    let mut stage = PrimitiveStage::new(
        config,
        clip_vertices,
        window,
        outcodes,
        polygon,
        sink,
        snapped,
    );
    if config.draw_pipeline {
        assemble::assemble_pipeline(primitive, count, &mut stage);
    } else {
        assemble::assemble_direct(primitive, count, config.flat, &mut stage);
    }
}

#[cfg(test)]
mod tests {
    use super::stage::tests::RasterRecorder;
    use super::*;
    use crate::enums::*;
    use crate::raster::WindowVertex;
    use crate::state::matrix;

    const SIZE: usize = 100;

    /// Vertex `i` at NDC (x, y) with red = i / 16, so colours name vertices.
    fn vertex(x: f32, y: f32, i: usize) -> ObjVertex {
        ObjVertex {
            position: [x, y, 0.0, 1.0],
            color: [i as f32 / 16.0, 0.0, 0.0, 1.0],
            normal: [0.0, 0.0, 1.0],
        }
    }

    fn render(state: &State, primitive: Primitive, vertices: &[ObjVertex]) -> RasterRecorder {
        let plan = state.raster_plan(&crate::raster::Framebuffer::new(SIZE, SIZE, 0, 0));
        let mut recorder = RasterRecorder::default();
        run(
            &mut Scratch::default(),
            state,
            &plan,
            SIZE,
            primitive,
            vertices,
            &[],
            &mut recorder,
        );
        recorder
    }

    fn vertex_index(v: &WindowVertex) -> usize {
        (v.color[0][0] * 16.0).round() as usize
    }

    /// A ring of `n` vertices inside the view, counter-clockwise.
    fn ring(n: usize) -> Vec<ObjVertex> {
        (0..n)
            .map(|i| {
                let angle = i as f32 * core::f32::consts::TAU / n as f32;
                vertex(0.8 * angle.cos(), 0.8 * angle.sin(), i)
            })
            .collect()
    }

    /// A quad strip's vertex order: pairs across a band.
    fn band(n: usize) -> Vec<ObjVertex> {
        (0..n)
            .map(|i| {
                vertex(
                    -0.9 + 0.3 * (i / 2) as f32,
                    if i % 2 == 0 { -0.5 } else { 0.5 },
                    i,
                )
            })
            .collect()
    }

    #[test]
    fn flat_shading_takes_the_provoking_vertex_of_each_mode() {
        let mut state = State::new(SIZE as i32, SIZE as i32);
        state.shade_model = GL_FLAT;
        let cases: [(Primitive, Vec<ObjVertex>, Vec<usize>); 6] = [
            (Primitive::Triangles, ring(6), vec![2, 5]),
            (Primitive::TriangleStrip, band(5), vec![2, 3, 4]),
            (Primitive::TriangleFan, ring(5), vec![2, 3, 4]),
            (Primitive::Quads, ring(8), vec![3, 3, 7, 7]),
            (Primitive::QuadStrip, band(6), vec![3, 3, 5, 5]),
            (Primitive::Polygon, ring(5), vec![0, 0, 0]),
        ];
        for (primitive, vertices, provoking) in cases {
            let recorder = render(&state, primitive, &vertices);
            let got: Vec<usize> = recorder
                .triangles
                .iter()
                .map(|t| vertex_index(&t[0]))
                .collect();
            assert_eq!(got, provoking, "{primitive:?}");
            for t in &recorder.triangles {
                assert!(
                    t.iter()
                        .all(|v| v.color == t[0].color && v.specular == t[0].specular)
                );
            }
        }
        let lines = render(&state, Primitive::LineLoop, &ring(3));
        let got: Vec<[usize; 2]> = lines
            .lines
            .iter()
            .map(|l| l.map(|v| vertex_index(&v)))
            .collect();
        assert_eq!(got, vec![[1, 1], [2, 2], [0, 0]]);
        let points = render(&state, Primitive::Points, &ring(3));
        assert_eq!(
            points.points.iter().map(vertex_index).collect::<Vec<_>>(),
            vec![0, 1, 2]
        );
    }

    #[test]
    fn smooth_colours_stay_per_vertex() {
        let state = State::new(SIZE as i32, SIZE as i32);
        let recorder = render(&state, Primitive::Triangles, &ring(3));
        assert_eq!(recorder.triangles.len(), 1);
        assert_eq!(recorder.triangles[0].map(|v| vertex_index(&v)), [0, 1, 2]);
    }

    #[test]
    fn unclipped_vertices_get_the_fused_viewport_transform_exactly() {
        let state = State::new(SIZE as i32, SIZE as i32);
        let vertices = [
            vertex(-0.5, -0.5, 0),
            vertex(0.5, -0.5, 1),
            vertex(0.0, 0.5, 2),
        ];
        let recorder = render(&state, Primitive::Triangles, &vertices);
        let t = recorder.triangles[0];
        assert_eq!([t[0].x, t[0].y, t[0].z, t[0].inv_w], [25.0, 75.0, 0.5, 1.0]);
        assert_eq!([t[1].x, t[1].y], [75.0, 75.0]);
        assert_eq!([t[2].x, t[2].y], [50.0, 25.0]);
    }

    #[test]
    fn quads_switch_diagonal_when_the_batch_needs_clipping() {
        let state = State::new(SIZE as i32, SIZE as i32);
        let quad = [
            vertex(-0.5, -0.5, 0),
            vertex(0.5, -0.5, 1),
            vertex(0.5, 0.5, 2),
            vertex(-0.5, 0.5, 3),
        ];
        let direct = render(&state, Primitive::Quads, &quad);
        let order: Vec<[usize; 3]> = direct
            .triangles
            .iter()
            .map(|t| t.map(|v| vertex_index(&v)))
            .collect();
        assert_eq!(order, vec![[0, 1, 2], [0, 2, 3]]);
        // A second quad entirely outside sends the batch down the draw module's pipeline.
        let mut batch = quad.to_vec();
        batch.extend((0..4).map(|i| vertex(3.0 + i as f32, 3.0, 8 + i)));
        let piped = render(&state, Primitive::Quads, &batch);
        let order: Vec<[usize; 3]> = piped
            .triangles
            .iter()
            .map(|t| t.map(|v| vertex_index(&v)))
            .collect();
        assert_eq!(order, vec![[0, 1, 3], [1, 2, 3]]);
    }

    #[test]
    fn polygon_line_mode_draws_the_outline_only() {
        let mut state = State::new(SIZE as i32, SIZE as i32);
        state.polygon_mode = [GL_LINE, GL_LINE];
        let quad = [
            vertex(-0.5, -0.5, 0),
            vertex(0.5, -0.5, 1),
            vertex(0.5, 0.5, 2),
            vertex(-0.5, 0.5, 3),
        ];
        let recorder = render(&state, Primitive::Quads, &quad);
        let lines: Vec<[usize; 2]> = recorder
            .lines
            .iter()
            .map(|l| l.map(|v| vertex_index(&v)))
            .collect();
        assert_eq!(lines, vec![[3, 0], [0, 1], [1, 2], [2, 3]]);
        let recorder = render(&state, Primitive::Polygon, &ring(5));
        let lines: Vec<[usize; 2]> = recorder
            .lines
            .iter()
            .map(|l| l.map(|v| vertex_index(&v)))
            .collect();
        assert_eq!(lines, vec![[0, 1], [1, 2], [2, 3], [3, 4], [4, 0]]);
        state.polygon_mode = [GL_POINT, GL_POINT];
        let recorder = render(&state, Primitive::Quads, &quad);
        assert_eq!(
            recorder.points.iter().map(vertex_index).collect::<Vec<_>>(),
            vec![0, 3, 1, 2]
        );
    }

    #[test]
    fn line_mode_does_not_outline_the_clip_boundary() {
        let mut state = State::new(SIZE as i32, SIZE as i32);
        state.polygon_mode = [GL_LINE, GL_LINE];
        // The right half of the quad is outside x = w.
        let quad = [
            vertex(-0.5, -0.5, 0),
            vertex(1.5, -0.5, 1),
            vertex(1.5, 0.5, 2),
            vertex(-0.5, 0.5, 3),
        ];
        let recorder = render(&state, Primitive::Quads, &quad);
        let ends: Vec<[(f32, f32); 2]> = recorder
            .lines
            .iter()
            .map(|l| l.map(|v| (v.x, v.y)))
            .collect();
        // Bottom edge cut at x = 100, the left edge, and the top edge from its cut point.
        assert_eq!(
            ends,
            vec![
                [(25.0, 75.0), (100.0, 75.0)],
                [(25.0, 25.0), (25.0, 75.0)],
                [(100.0, 25.0), (25.0, 25.0)]
            ]
        );
    }

    #[test]
    fn clipped_triangle_fans_out_keeping_winding_and_inside_vertices() {
        let state = State::new(SIZE as i32, SIZE as i32);
        // v2 sticks out to the right: the polygon has 4 vertices, two triangles.
        let vertices = [
            vertex(-0.5, -0.5, 0),
            vertex(0.5, -0.5, 1),
            vertex(1.5, 0.5, 2),
        ];
        let recorder = render(&state, Primitive::Triangles, &vertices);
        assert_eq!(recorder.triangles.len(), 2);
        let unclipped = render(
            &state,
            Primitive::Triangles,
            &[vertices[0], vertices[1], vertex(0.5, 0.5, 2)],
        );
        let sign = stage::float_det(&unclipped.triangles[0]).signum();
        for t in &recorder.triangles {
            assert_eq!(stage::float_det(t).signum(), sign);
            assert!(t.iter().all(|v| v.x <= 100.0 + 1e-4));
            // Fan from the first polygon vertex, which comes last in each triangle.
            assert_eq!((t[2].x, t[2].y), (25.0, 75.0));
        }
        // The first triangle is (v1, new vertex, v0); inside vertices keep their exact values.
        assert_eq!(recorder.triangles[0][2], unclipped.triangles[0][0]);
        assert_eq!(recorder.triangles[0][0], unclipped.triangles[0][1]);
    }

    #[test]
    fn perspective_triangle_with_a_vertex_behind_the_eye() {
        let mut state = State::new(SIZE as i32, SIZE as i32);
        state.matrices.projection.matrices[0] = matrix::frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
        let at = |x: f32, y: f32, z: f32, i: usize| ObjVertex {
            position: [x, y, z, 1.0],
            ..vertex(0.0, 0.0, i)
        };
        // Two vertices in front of the eye, one behind it (w_clip = -z < 0).
        let vertices = [
            at(-1.0, -1.0, -3.0, 0),
            at(1.0, -1.0, -3.0, 1),
            at(0.0, 1.0, 2.0, 2),
        ];
        let recorder = render(&state, Primitive::Triangles, &vertices);
        assert!(!recorder.triangles.is_empty());
        for t in &recorder.triangles {
            for v in t {
                assert!(v.x.is_finite() && v.y.is_finite() && v.inv_w > 0.0, "{v:?}");
                assert!((-1e-3..=100.001).contains(&v.x) && (-1e-3..=100.001).contains(&v.y));
                assert!((-1e-6..=1.000_001).contains(&v.z));
                assert!((0.0..=2.0 / 16.0 + 1e-6).contains(&v.color[0][0]));
            }
        }
    }

    #[test]
    fn outside_nan_and_zero_w_primitives_are_dropped() {
        let state = State::new(SIZE as i32, SIZE as i32);
        let outside = [
            vertex(2.0, 0.0, 0),
            vertex(3.0, 0.0, 1),
            vertex(2.5, 1.0, 2),
        ];
        assert!(
            render(&state, Primitive::Triangles, &outside)
                .triangles
                .is_empty()
        );
        let nan = [
            vertex(f32::NAN, 0.0, 0),
            vertex(0.5, -0.5, 1),
            vertex(0.0, 0.5, 2),
        ];
        assert!(
            render(&state, Primitive::Triangles, &nan)
                .triangles
                .is_empty()
        );
        let zero_w = ObjVertex {
            position: [0.0, 0.0, 0.0, 0.0],
            ..vertex(0.0, 0.0, 0)
        };
        let with_zero_w = [zero_w, vertex(0.5, -0.5, 1), vertex(0.0, 0.5, 2)];
        assert!(
            render(&state, Primitive::Triangles, &with_zero_w)
                .triangles
                .is_empty()
        );
        assert!(
            render(&state, Primitive::Points, &[zero_w])
                .points
                .is_empty()
        );
        let huge = [
            vertex(-1e30, -1e30, 0),
            vertex(1e30, -1e30, 1),
            vertex(0.0, 1e30, 2),
        ];
        let recorder = render(&state, Primitive::Triangles, &huge);
        assert!(!recorder.triangles.is_empty());
        assert!(
            recorder
                .triangles
                .iter()
                .flatten()
                .all(|v| v.x.is_finite() && v.y.is_finite())
        );
    }

    #[test]
    fn points_outside_are_culled_and_lines_clipped() {
        let state = State::new(SIZE as i32, SIZE as i32);
        let points = render(
            &state,
            Primitive::Points,
            &[vertex(0.0, 0.0, 0), vertex(1.01, 0.0, 1)],
        );
        assert_eq!(points.points.len(), 1);
        let lines = render(
            &state,
            Primitive::Lines,
            &[vertex(-3.0, 0.0, 0), vertex(1.0, 0.0, 1)],
        );
        assert_eq!(lines.lines.len(), 1);
        let [start, end] = lines.lines[0];
        assert_eq!((start.x, end.x), (0.0, 100.0));
        assert_eq!(
            start.color[0][0],
            0.5 / 16.0,
            "x = -1 is halfway from -3 to 1"
        );
    }

    /// A GL_POINTS batch longer than a part, lit, with glMaterial calls between its vertices
    /// (some just before and after part boundaries) and points outside the view: drawn part by
    /// part it gives the points of the whole batch run at once, in the same order.
    #[test]
    fn point_batches_drawn_in_parts_give_the_whole_batch() {
        use crate::state::lighting::{MATERIAL_DIFFUSE, MATERIAL_EMISSION, MaterialChange};
        let mut state = State::new(SIZE as i32, SIZE as i32);
        state.lighting.enabled = true;
        state.lighting.lights[0].enabled = true;
        let n = 2 * POINT_PART + 777;
        let vertices: Vec<ObjVertex> = (0..n)
            .map(|i| {
                let t = i as f32 * 0.618;
                let mut v = vertex(1.2 * (t * 1.3).sin(), 1.2 * (t * 0.7).cos(), i % 16);
                v.normal = [t.cos(), t.sin(), 0.6 + 0.4 * (t * 0.37).sin()];
                v
            })
            .collect();
        let at = [
            0,
            5,
            POINT_PART - 1,
            POINT_PART,
            POINT_PART + 1,
            2 * POINT_PART + 3,
        ];
        let changes: Vec<MaterialChange> = at
            .iter()
            .enumerate()
            .map(|(k, &vertex)| MaterialChange {
                vertex: vertex as u32,
                mask: if k % 2 == 0 {
                    [MATERIAL_DIFFUSE; 2]
                } else {
                    [MATERIAL_EMISSION; 2]
                },
                values: [0.15 * k as f32, 1.0 - 0.1 * k as f32, 0.3, 1.0],
            })
            .collect();
        let plan = state.raster_plan(&crate::raster::Framebuffer::new(SIZE, SIZE, 0, 0));
        let draw = |whole: bool| {
            let mut recorder = RasterRecorder::default();
            let scratch = &mut Scratch::default();
            let (points, changes) = (&vertices[..], &changes[..]);
            let primitive = Primitive::Points;
            if whole {
                let sink = &mut recorder;
                run_part(
                    scratch, &state, &plan, SIZE, primitive, points, 0, changes, sink,
                );
            } else {
                run(
                    scratch,
                    &state,
                    &plan,
                    SIZE,
                    primitive,
                    points,
                    changes,
                    &mut recorder,
                );
            }
            recorder.points
        };
        let (parts, whole) = (draw(false), draw(true));
        let bits = |points: &[WindowVertex]| -> Vec<u32> {
            let fields = |v: &WindowVertex| {
                let mut f = vec![v.x, v.y, v.z, v.inv_w, v.fog];
                f.extend(v.color.iter().chain(&v.specular).flatten());
                f
            };
            points.iter().flat_map(fields).map(f32::to_bits).collect()
        };
        assert!(
            whole.len() > n / 4 && whole.len() < n,
            "{} of {n} inside",
            whole.len()
        );
        assert_eq!(bits(&parts), bits(&whole));
        let distinct =
            |p: &[WindowVertex]| p.windows(2).filter(|w| w[0].color != w[1].color).count();
        let varied = distinct(&whole);
        assert!(
            varied > whole.len() / 2,
            "the material changes and normals vary the colours: {varied}"
        );
    }

    #[test]
    fn scratch_is_reused_without_growing() {
        let state = State::new(SIZE as i32, SIZE as i32);
        let plan = state.raster_plan(&crate::raster::Framebuffer::new(SIZE, SIZE, 0, 0));
        let mut scratch = Scratch::default();
        let vertices = ring(64);
        let mut recorder = RasterRecorder::default();
        run(
            &mut scratch,
            &state,
            &plan,
            SIZE,
            Primitive::Polygon,
            &vertices,
            &[],
            &mut recorder,
        );
        let capacity = scratch.vertices.capacity();
        run(
            &mut scratch,
            &state,
            &plan,
            SIZE,
            Primitive::Polygon,
            &vertices,
            &[],
            &mut recorder,
        );
        assert_eq!(scratch.vertices.capacity(), capacity);
        assert_eq!(recorder.triangles.len(), 2 * 62);
    }

    #[test]
    fn draw_runs_on_a_framebuffer() {
        let state = State::new(8, 8);
        let mut fb = DrawTarget::new(crate::raster::Framebuffer::new(8, 8, 0, 0));
        draw(&state, &mut fb, Primitive::Triangles, &ring(3), &[]);
        draw(&state, &mut fb, Primitive::Quads, &[], &[]);
    }

    #[test]
    fn the_draw_thread_gives_the_calling_threads_pixels() {
        use crate::raster::plan::PixelRect;
        use crate::raster::{ClearParams, Framebuffer};
        const W: usize = 96;
        let mut state = State::new(W as i32, W as i32);
        state.lighting.enabled = true;
        state.lighting.lights[0].enabled = true;
        state.caps.depth_test = true;
        let frame = |fb: &mut DrawTarget, state: &mut State, seed: usize| {
            let mut images = Vec::new();
            for k in 0..40 {
                let i = seed + k;
                if k % 13 == 0 {
                    fb.clear(&ClearParams {
                        color: Some([0.1 * (k % 7) as f32, 0.2, 0.3, 1.0]),
                        depth: Some(1.0),
                        stencil: None,
                        color_mask: [true; 4],
                        depth_write: true,
                        clip_rect: PixelRect {
                            x0: 0,
                            y0: 0,
                            x1: W as i32,
                            y1: W as i32,
                        },
                    });
                }
                // Flat and smooth, fog (full-size vertices) and not, some batches reaching
                // outside the view volume (clipped on the calling thread), lines (the calling
                // thread), and reads in between.
                state.shade_model = if i.is_multiple_of(3) {
                    GL_FLAT
                } else {
                    GL_SMOOTH
                };
                state.caps.fog = i % 4 == 1;
                let scale = if i.is_multiple_of(5) {
                    1.3
                } else {
                    0.2 + 0.02 * (i % 30) as f32
                };
                let pairs = 8 + i % 20;
                let strip: Vec<ObjVertex> = band(2 * pairs)
                    .into_iter()
                    .enumerate()
                    .map(|(j, mut v)| {
                        // Across [-0.9, 0.9] (scaled), with a little jitter.
                        let across = (j / 2) as f32 / (pairs - 1) as f32;
                        let jitter = 0.01 * ((i * 7 + j * 3) % 5) as f32;
                        v.position[0] = (-0.9 + 1.8 * across + jitter) * scale;
                        v.position[1] = v.position[1] * scale + 0.03 * (i % 11) as f32;
                        v.position[2] = 0.1 * ((i + j) % 9) as f32 - 0.4;
                        v.normal = [0.3 * (j % 3) as f32, 0.2, 0.5 + 0.1 * (j % 4) as f32];
                        v
                    })
                    .collect();
                let primitive = [Primitive::QuadStrip, Primitive::TriangleStrip][i % 2];
                draw(state, fb, primitive, &strip, &[]);
                if i.is_multiple_of(7) {
                    draw(state, fb, Primitive::LineLoop, &ring(9), &[]);
                }
                if k % 17 == 16 {
                    images.push(fb.pixels().color.to_vec());
                }
            }
            images.push(fb.pixels().color.to_vec());
            images
        };
        let new = || Framebuffer::new(W, W, 24, 0);
        // Every batch handed over; assembled by the caller; primitives left to the flush;
        // batches held back and drawn in bands by the caller and the thread.
        for mode in [2, 3, 4, 5] {
            let mut here = DrawTarget::with_mode(new(), 0);
            let mut there = DrawTarget::with_mode(new(), mode);
            for seed in [0, 40, 80] {
                let (mut a, mut b) = (state.clone(), state.clone());
                assert_eq!(
                    frame(&mut here, &mut a, seed),
                    frame(&mut there, &mut b, seed),
                    "mode {mode}"
                );
            }
            assert!(there.has_thread(), "the batches went to the draw thread");
            assert!(!here.has_thread());
            if mode == 5 {
                // Every strip but the fogged ones (full-size vertices), clipped or not.
                let held = (0..120).filter(|i| i % 4 != 1).count();
                assert_eq!(there.batches_held(), held);
            }
        }
    }

    #[test]
    fn held_batches_drawn_in_bands_give_the_calling_threads_pixels() {
        // Three bands of 64 rows; small thin triangles whose rows reach just across the bands'
        // edges by fractions of a pixel (and near the buffer's), flat and smooth, both
        // facings, culled and not, and some large ones across all the bands.
        held_batches_in_bands_give_the_calling_threads_pixels(&[1.5, 64.0, 128.0, 148.5], true, 1);
        // All of them in the middle tile, which the bands then cut into pieces of 16 rows:
        // across the pieces' edges.
        held_batches_in_bands_give_the_calling_threads_pixels(&[64.0, 80.0, 96.0, 112.0], false, 1);
        // Forty batches in each draw: a draw of more than PART_PRIMITIVES triangles crosses
        // (and is held) in parts.
        held_batches_in_bands_give_the_calling_threads_pixels(&[1.5, 64.0, 128.0, 148.5], true, 40);
    }

    /// Held batches of triangles reaching across rows `edges` (and some large ones when
    /// `large`) drawn in bands give the pixels of drawing them on the calling thread. Each
    /// triangle has a colour of its own, so that a pixel a band left out shows.
    fn held_batches_in_bands_give_the_calling_threads_pixels(
        edges: &[f32; 4],
        large: bool,
        per_draw: usize,
    ) {
        use crate::raster::Framebuffer;
        const W: usize = 80;
        const H: usize = 150;
        let state = State::new(W as i32, H as i32);
        let mut seed = 0x2545_f491_u32;
        let mut unit = move || {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            seed as f32 / u32::MAX as f32
        };
        let ndc = |x: f32, row: f32| (2.0 * x / W as f32 - 1.0, 1.0 - 2.0 * row / H as f32);
        let mut batches = Vec::new();
        for k in 0..80 {
            // (Within the buffer: a vertex outside the view volume would be clipped here.)
            let edge = edges[k % 4];
            let large = large && k % 7 == 6;
            let mut triangles = Vec::new();
            for t in 0..8 {
                let (cx, height) = (4.0 + unit() * (W as f32 - 8.0), 0.6 + unit() * 2.4);
                let color = (k * 8 + t) as f32;
                for _ in 0..3 {
                    let (x, row) = if large {
                        (unit() * W as f32, unit() * H as f32)
                    } else {
                        (cx + (unit() - 0.5) * 8.0, edge + (unit() - 0.5) * height)
                    };
                    let (x, y) = ndc(x, row);
                    triangles.push(ObjVertex {
                        position: [x, y, 0.0, 1.0],
                        color: [
                            (color % 256.0) / 255.0,
                            (color / 256.0).floor() / 255.0,
                            0.5,
                            1.0,
                        ],
                        normal: [0.0, 0.0, 1.0],
                    });
                }
            }
            batches.push(triangles);
        }
        // (Each draw of `per_draw` batches' triangles.)
        let draws: Vec<Vec<ObjVertex>> = batches.chunks(per_draw).map(|c| c.concat()).collect();
        let frame = |fb: &mut DrawTarget, state: &mut State| {
            for (k, triangles) in draws.iter().enumerate() {
                state.shade_model = if k % 3 == 0 { GL_FLAT } else { GL_SMOOTH };
                state.caps.cull_face = k % 5 == 1;
                draw(state, fb, Primitive::Triangles, triangles, &[]);
            }
            fb.pixels().color.to_vec()
        };
        let mut here = DrawTarget::with_mode(Framebuffer::new(W, H, 0, 0), 0);
        let mut there = DrawTarget::with_mode(Framebuffer::new(W, H, 0, 0), 5);
        let (mut a, mut b) = (state.clone(), state.clone());
        let (expected, got) = (frame(&mut here, &mut a), frame(&mut there, &mut b));
        let differing = expected.iter().zip(&got).filter(|(a, b)| a != b).count();
        assert_eq!(differing, 0);
        let parts = |triangles: &Vec<ObjVertex>| (triangles.len() / 3).div_ceil(PART_PRIMITIVES);
        assert_eq!(there.batches_held(), draws.iter().map(parts).sum::<usize>());
    }

    #[test]
    fn the_draw_thread_helps_flushes_with_the_calling_threads_pixels() {
        use crate::raster::Framebuffer;
        const W: usize = 160;
        let mut state = State::new(W as i32, W as i32);
        state.caps.depth_test = true;
        // Unlit (never handed over): large overlapping quads at several depths, some
        // blended, and small ones (drawn at once when nothing is recorded).
        let quad = |k: usize, size: f32| -> Vec<ObjVertex> {
            let (x, y) = (0.37 * (k % 5) as f32 - 0.8, 0.29 * (k % 7) as f32 - 0.9);
            let z = 0.13 * (k % 9) as f32 - 0.5;
            [(0.0, 0.0), (size, 0.05), (size, size), (0.03, size)]
                .iter()
                .enumerate()
                .map(|(j, (dx, dy))| {
                    let mut v = vertex(x + dx, y + dy, j + k);
                    v.position[2] = z + 0.1 * j as f32;
                    v.color = [0.1 * (k % 10) as f32, 0.3, 0.07 * (j + k % 5) as f32, 0.6];
                    v
                })
                .collect()
        };
        let frame = |fb: &mut DrawTarget, state: &mut State, frame: usize| {
            fb.clear(&crate::raster::ClearParams {
                color: Some([0.2, 0.1 * (frame % 3) as f32, 0.3, 1.0]),
                depth: Some(1.0),
                stencil: None,
                color_mask: [true; 4],
                depth_write: true,
                clip_rect: crate::raster::plan::PixelRect {
                    x0: 0,
                    y0: 0,
                    x1: W as i32,
                    y1: W as i32,
                },
            });
            for k in 0..30 {
                state.caps.blend = k % 4 == 3;
                let size = if k % 3 == 0 { 0.05 } else { 1.1 };
                draw(state, fb, Primitive::Quads, &quad(frame + k, size), &[]);
            }
            fb.pixels().color.to_vec()
        };
        const FRAMES: usize = 12;
        let mut fb = DrawTarget::with_mode(Framebuffer::new(W, W, 24, 0), 0);
        let mut alone = state.clone();
        let reference: Vec<_> = (0..FRAMES).map(|k| frame(&mut fb, &mut alone, k)).collect();
        // The thread takes an offer only if it comes in time (on a busy machine it may not for
        // a while): draw until it has taken some, each frame compared.
        let mut fb = DrawTarget::with_mode(Framebuffer::new(W, W, 24, 0), 1);
        fb.never_rest();
        let mut helped = state.clone();
        let mut frames = 0;
        while frames < FRAMES || (fb.flushes_helped() < 3 && frames < 5000) {
            let image = frame(&mut fb, &mut helped, frames % FRAMES);
            assert!(
                image == reference[frames % FRAMES],
                "frame {frames} differs"
            );
            frames += 1;
        }
        assert!(
            fb.flushes_helped() >= 3,
            "the draw thread took part in flushes"
        );
        // Under the caller's rounding (set after the thread started, and no batch handed over
        // since to carry it): round towards zero, flush denormals.
        #[cfg(target_arch = "x86_64")]
        {
            let saved = crate::threads::float_settings();
            crate::threads::set_float_settings(0x6000 | 0x8040);
            let mut alone_fb = DrawTarget::with_mode(Framebuffer::new(W, W, 24, 0), 0);
            let toward_zero = frame(&mut alone_fb, &mut alone, 0);
            let before = fb.flushes_helped();
            let mut frames = 0;
            while fb.flushes_helped() < before + 3 && frames < 5000 {
                let image = frame(&mut fb, &mut helped, 0);
                frames += 1;
                if image != toward_zero {
                    crate::threads::set_float_settings(saved);
                    panic!("a helped flush does not round as its caller (frame {frames})");
                }
            }
            crate::threads::set_float_settings(saved);
            assert!(
                toward_zero != reference[0],
                "the rounding mode shows in the pixels"
            );
            assert!(fb.flushes_helped() >= before + 3);
        }
    }

    #[test]
    #[cfg(target_arch = "x86_64")]
    fn the_draw_thread_rounds_as_its_caller() {
        use crate::raster::Framebuffer;
        let mut state = State::new(64, 64);
        state.lighting.enabled = true;
        state.lighting.lights[0].enabled = true;
        let strips: Vec<Vec<ObjVertex>> = (0..12)
            .map(|k| {
                (0..40)
                    .map(|j| {
                        let x = -0.93 + 0.0471 * (j / 2) as f32 + 0.0013 * k as f32;
                        let y = if j % 2 == 0 { -0.61 } else { 0.57 } + 0.0917 * k as f32;
                        let mut v = vertex(x, y * 0.7, j);
                        v.normal = [0.11 * (j % 5) as f32, 0.37, 0.5 + 0.07 * (k % 3) as f32];
                        v
                    })
                    .collect()
            })
            .collect();
        let target = |mode: usize| {
            let mut fb = DrawTarget::with_mode(Framebuffer::new(64, 64, 24, 0), mode);
            // (The draw thread starts now, under this thread's settings of now.)
            draw(&state, &mut fb, Primitive::TriangleStrip, &strips[0], &[]);
            let _ = fb.pixels();
            fb
        };
        let render = |fb: &mut DrawTarget| {
            for strip in &strips {
                draw(&state, fb, Primitive::TriangleStrip, strip, &[]);
            }
            fb.pixels().color.to_vec()
        };
        let (mut fb_here, mut fb_there) = (target(0), target(2));
        let nearest = render(&mut target(0));
        let saved = crate::threads::float_settings();
        // Round towards zero, flush denormals: after the draw thread started.
        crate::threads::set_float_settings(0x6000 | 0x8040);
        let (here, there) = (render(&mut fb_here), render(&mut fb_there));
        crate::threads::set_float_settings(saved);
        assert!(here != nearest, "the rounding mode shows in the pixels");
        assert!(here == there, "the draw thread rounds as its caller");
        // Held back under round-towards-zero and drawn (on both threads) once the caller has
        // gone back to round-to-nearest: drawn as they were held.
        let mut fb_held = target(5);
        crate::threads::set_float_settings(0x6000 | 0x8040);
        for strip in &strips {
            draw(&state, &mut fb_held, Primitive::TriangleStrip, strip, &[]);
        }
        crate::threads::set_float_settings(saved);
        let held = fb_held.pixels().color.to_vec();
        assert_eq!(
            crate::threads::float_settings(),
            saved,
            "the caller's own settings are back"
        );
        assert!(held == here, "held batches round as they were held");
    }

    #[test]
    fn a_starved_draw_thread_is_left_alone_for_longer_and_longer() {
        use crate::raster::Framebuffer;
        let mut fb = DrawTarget::with_mode(Framebuffer::new(64, 64, 24, 0), 1);
        // Waiting half as long as working, or little: fine.
        fb.end_timed_frame(1000, 500);
        fb.end_timed_frame(50, 150);
        assert_eq!(fb.resting_frames(), 0);
        // Over twice as long (and over 200 us), twice in a row: sixteen frames without the
        // thread.
        fb.end_timed_frame(400, 900);
        assert_eq!(fb.resting_frames(), 0);
        fb.end_timed_frame(400, 900);
        assert_eq!(fb.resting_frames(), 16);
        assert!(!fb.is_pipelining());
        for _ in 0..16 {
            fb.end_timed_frame(1000, 0);
        }
        assert_eq!(fb.resting_frames(), 0);
        // Starved again at once: thirty-two; a good frame after the rest halves the next one.
        fb.end_timed_frame(400, 900);
        fb.end_timed_frame(400, 900);
        assert_eq!(fb.resting_frames(), 32);
        for _ in 0..33 {
            fb.end_timed_frame(1000, 0);
        }
        fb.end_timed_frame(400, 900);
        fb.end_timed_frame(400, 900);
        assert_eq!(fb.resting_frames(), 32);
    }

    #[test]
    fn only_frames_with_enough_vertex_work_go_to_the_draw_thread() {
        use crate::raster::Framebuffer;
        let mut state = State::new(64, 64);
        let mut fb = DrawTarget::with_mode(Framebuffer::new(64, 64, 24, 0), 1);
        fb.never_rest();
        let strip = band(64);
        // Unlit: 64 a batch; thirty batches a frame (1920) stay here.
        for _ in 0..3 {
            for _ in 0..30 {
                draw(&state, &mut fb, Primitive::QuadStrip, &strip, &[]);
            }
            let _ = fb.pixels();
        }
        assert!(!fb.is_pipelining());
        assert!(fb.has_thread(), "the thread starts to help the flushes");
        // Lit with one light: 64 x 3 = 192 a batch; ten batches a frame (1920) stay here.
        state.lighting.enabled = true;
        state.lighting.lights[0].enabled = true;
        for _ in 0..3 {
            for _ in 0..10 {
                draw(&state, &mut fb, Primitive::QuadStrip, &strip, &[]);
            }
            let _ = fb.pixels();
        }
        assert!(!fb.is_pipelining());
        // Twenty a frame (3840) reach the threshold mid-frame; the next frame is pipelined
        // from its start, even after a flush and a read with nothing drawn between.
        for _ in 0..20 {
            draw(&state, &mut fb, Primitive::QuadStrip, &strip, &[]);
        }
        assert!(fb.is_pipelining());
        fb.flush();
        let _ = fb.pixels();
        assert!(fb.is_pipelining());
        // A frame with little work again ends the pipelining.
        draw(&state, &mut fb, Primitive::QuadStrip, &strip, &[]);
        fb.flush();
        assert!(!fb.is_pipelining());
    }
}
