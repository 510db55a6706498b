//! A GL context in safe Rust: the state, the drawing buffer, the error flag and the
//! glBegin/glEnd batch. GL commands are methods returning [`GlResult`]; the C layer records
//! the error. Commands are grouped by topic in `impl Context` blocks across `state/` and here.

use crate::pipeline::{self, DrawTarget, ObjVertex, Primitive};
use crate::raster::Framebuffer;
use crate::state::State;
use crate::state::arrays::{ClientArrays, ClientAttribEntry};
use crate::state::attrib_stack::AttribEntry;
use crate::state::display_list::DisplayLists;
use crate::state::lighting::{Material, MaterialChange};
use crate::state::vertex_attrib::{self, ImmediateFormat};
use crate::types::GLenum;

/// What glGetString(GL_EXTENSIONS) lists: only what really works.
pub const EXTENSIONS: &str = "GL_WIN_phong_shading GL_FIXEDGL_torrance_sparrow\0";

/// A GL error, as glGetError reports it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GlError {
    InvalidEnum,
    InvalidValue,
    InvalidOperation,
    StackOverflow,
    StackUnderflow,
    OutOfMemory,
}

impl GlError {
    pub fn code(self) -> GLenum {
        use crate::enums::*;
        match self {
            GlError::InvalidEnum => GL_INVALID_ENUM,
            GlError::InvalidValue => GL_INVALID_VALUE,
            GlError::InvalidOperation => GL_INVALID_OPERATION,
            GlError::StackOverflow => GL_STACK_OVERFLOW,
            GlError::StackUnderflow => GL_STACK_UNDERFLOW,
            GlError::OutOfMemory => GL_OUT_OF_MEMORY,
        }
    }
}

/// The result of a GL command: an error leaves the state unchanged.
pub type GlResult<T = ()> = Result<T, GlError>;

/// One GL context.
#[derive(Debug)]
pub struct Context {
    pub state: State,
    /// The drawing buffer, the rasterization recorded for it or handed to its draw thread, and
    /// what is known of its contents: read its pixels through [`DrawTarget::pixels`], which
    /// runs what is recorded first.
    pub framebuffer: DrawTarget,
    /// The first error since the last glGetError (GL_NO_ERROR = none).
    error: Option<GlError>,
    /// The mode of the open glBegin as Mesa records it, if any.
    begin: Option<GLenum>,
    /// Vertices since glBegin; reused across draws so the per-vertex path never allocates
    /// in steady state.
    pub batch: Vec<ObjVertex>,
    /// The vertices of the last array draw, kept (with their capacity) so that array draws
    /// do not allocate, and touch fresh pages, every time.
    pub array_vertices: Vec<ObjVertex>,
    /// glMaterial calls made inside the open glBegin.
    pub material_changes: Vec<MaterialChange>,
    /// The materials at the open glBegin, for when its batch starts a new pending one.
    begin_materials: [Material; 2],
    /// Closed batches Mesa still buffers, merged into one draw (see [`Context::end`]); drawn
    /// when Mesa draws its buffer. Mesa draws its earlier, unmerged primitives with the
    /// same state, so those are drawn at once.
    pending: PendingBatch,
    /// Something was drawn, cleared or read since the last copy to the user's buffer
    /// (OSMesa copies only then).
    pub rendered: bool,
    /// Mesa's immediate-mode vertex format, which decides what glColor3f does to alpha.
    pub immediate: ImmediateFormat,
    /// Display lists and the list being compiled.
    pub lists: DisplayLists,
    /// Client vertex arrays.
    pub arrays: ClientArrays,
    pub client_attrib_stack: Vec<ClientAttribEntry>,
    pub attrib_stack: Vec<AttribEntry>,
}

impl Context {
    /// A context with a `width` x `height` buffer of the given depth and stencil bits.
    pub fn new(width: usize, height: usize, depth_bits: u32, stencil_bits: u32) -> Context {
        Context {
            state: State::new(width as i32, height as i32),
            framebuffer: DrawTarget::new(Framebuffer::new(width, height, depth_bits, stencil_bits)),
            error: None,
            begin: None,
            batch: Vec::with_capacity(1024),
            array_vertices: Vec::new(),
            material_changes: Vec::new(),
            begin_materials: [Material::default(); 2],
            pending: PendingBatch {
                primitive: None,
                vertices: Vec::with_capacity(1024),
                material_changes: Vec::new(),
                materials: [Material::default(); 2],
            },
            rendered: false,
            immediate: ImmediateFormat::default(),
            lists: DisplayLists::default(),
            arrays: ClientArrays::default(),
            client_attrib_stack: Vec::new(),
            attrib_stack: Vec::new(),
        }
    }

    /// Keep the first error until glGetError reads it.
    pub fn record(&mut self, result: GlResult) {
        if let Err(error) = result
            && self.error.is_none()
        {
            self.error = Some(error);
        }
    }

    /// glGetError.
    pub fn take_error(&mut self) -> Option<GlError> {
        self.error.take()
    }

    pub fn in_begin_end(&self) -> bool {
        self.begin.is_some()
    }

    /// Most commands are not allowed between glBegin and glEnd.
    pub fn outside_begin_end(&self) -> GlResult {
        if self.begin.is_some() {
            Err(GlError::InvalidOperation)
        } else {
            Ok(())
        }
    }

    /// Mesa's FLUSH_VERTICES, which state changes run (most only when the value changes)
    /// before they change anything: it draws the pending batch and resets the vertex format
    /// (which decides what a later glColor3f does to alpha).
    #[inline]
    pub fn flush_vertices(&mut self) {
        self.immediate.flush_vertices();
        self.sync_pending();
    }

    /// [`Context::flush_vertices`] when `changed`.
    #[inline]
    pub fn flush_vertices_if(&mut self, changed: bool) {
        if changed {
            self.flush_vertices();
        }
    }

    /// Draw the pending batch if Mesa no longer buffers it (its vertex bookkeeping drew it).
    #[inline]
    pub(crate) fn sync_pending(&mut self) {
        if self.pending.primitive.is_some() && !self.immediate.holds_closed_primitive() {
            self.draw_pending();
        }
    }

    /// Draw the pending batch now (with the materials it started with; the glMaterial calls
    /// since are in its changes).
    fn draw_pending(&mut self) {
        let Some(primitive) = self.pending.primitive.take() else {
            return;
        };
        if !self.pending.vertices.is_empty() {
            let lighting = &mut self.state.lighting;
            core::mem::swap(&mut lighting.materials, &mut self.pending.materials);
            pipeline::draw(
                &self.state,
                &mut self.framebuffer,
                primitive,
                &self.pending.vertices,
                &self.pending.material_changes,
            );
            let lighting = &mut self.state.lighting;
            core::mem::swap(&mut lighting.materials, &mut self.pending.materials);
        }
        self.pending.vertices.clear();
        self.pending.material_changes.clear();
    }

    /// A glMaterial call outside glBegin/glEnd: vertices of a later batch merged into the
    /// pending one take it, the pending ones do not (Mesa keeps materials per vertex).
    pub(crate) fn record_pending_material(&mut self, change: MaterialChange) {
        if self.pending.primitive.is_some() {
            self.pending.material_changes.push(MaterialChange {
                vertex: self.pending.vertices.len() as u32,
                ..change
            });
        }
    }

    /// glBegin.
    pub fn begin(&mut self, mode: GLenum) -> GlResult {
        self.begin_recorded_as(mode, mode)
    }

    /// glBegin of `mode`, which Mesa's vertex buffer records as `recorded` (glRect draws a
    /// polygon here and GL_QUADS in Mesa).
    pub(crate) fn begin_recorded_as(&mut self, mode: GLenum, recorded: GLenum) -> GlResult {
        self.outside_begin_end()?;
        Primitive::from_gl(mode).ok_or(GlError::InvalidEnum)?;
        self.immediate.begin(recorded);
        self.sync_pending();
        self.begin = Some(recorded);
        self.begin_materials = self.state.lighting.materials;
        self.batch.clear();
        self.material_changes.clear();
        Ok(())
    }

    /// glEnd: like Mesa, buffer the batch, merged into the pending one when Mesa merges the
    /// primitives (same independent-primitive mode, whole primitives before): the draw
    /// module picks the clipping route per draw, so merged batches share it.
    pub fn end(&mut self) -> GlResult {
        let mode = self.begin.take().ok_or(GlError::InvalidOperation)?;
        let count = self.batch.len() as u32;
        let primitive = Primitive::from_gl(vertex_attrib::converted_mode(mode, count))
            .ok_or(GlError::InvalidOperation)?;
        // glMaterial calls inside the batch become the current material (the pending draw
        // starts from its own copy).
        self.state
            .lighting
            .apply_material_changes(&self.material_changes);
        let merged = self.immediate.end();
        if merged && self.pending.primitive == Some(primitive) {
            let offset = self.pending.vertices.len() as u32;
            self.pending.vertices.extend_from_slice(&self.batch);
            let changes = self.material_changes.iter();
            self.pending
                .material_changes
                .extend(changes.map(|c| MaterialChange {
                    vertex: c.vertex + offset,
                    ..*c
                }));
        } else {
            self.draw_pending();
            let pending = &mut self.pending;
            core::mem::swap(&mut pending.vertices, &mut self.batch);
            core::mem::swap(&mut pending.material_changes, &mut self.material_changes);
            pending.materials = self.begin_materials;
            pending.primitive = Some(primitive);
        }
        if count > 0 {
            self.rendered = true;
        }
        self.material_changes.clear();
        self.batch.clear();
        // The 64-primitive limit may have drawn Mesa's buffer.
        self.sync_pending();
        // Colours set inside the batch reach the tracked material too (Mesa copies the last
        // one when it flushes, before anything can observe the material).
        if self.state.lighting.color_material.enabled {
            self.state
                .lighting
                .track_current_color(self.state.current.color);
        }
        Ok(())
    }

    /// glVertex4f (all glVertex forms end here): latch the current attributes (the colour as
    /// Mesa's vertex format leaves it, see [`ImmediateFormat::color`]).
    #[inline]
    pub fn vertex(&mut self, x: f32, y: f32, z: f32, w: f32) {
        // The usual case inline, the rest (the first vertex of a format, a full batch) out of
        // line: no call on this path, so the arguments need not be saved around one.
        if self.begin.is_some()
            && self.immediate.has_position()
            && self.batch.len() < self.batch.capacity()
        {
            self.latch_vertex(x, y, z, w);
        } else {
            self.vertex_slow(x, y, z, w);
        }
    }

    #[cold]
    #[inline(never)]
    fn vertex_slow(&mut self, x: f32, y: f32, z: f32, w: f32) {
        if self.begin.is_some() {
            self.batch.reserve(1);
            self.latch_vertex(x, y, z, w);
        }
    }

    #[inline(always)]
    fn latch_vertex(&mut self, x: f32, y: f32, z: f32, w: f32) {
        self.immediate.vertex();
        self.batch.push(ObjVertex {
            position: [x, y, z, w],
            color: self.state.current.color,
            normal: self.state.current.normal,
        });
    }
}

/// Batches Mesa has merged and not drawn yet.
#[derive(Debug)]
struct PendingBatch {
    /// The mode to draw them with; None when nothing is pending.
    primitive: Option<Primitive>,
    vertices: Vec<ObjVertex>,
    /// glMaterial calls, by index into `vertices`.
    material_changes: Vec<MaterialChange>,
    /// The materials before the first batch.
    materials: [Material; 2],
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::enums::*;

    fn quad(ctx: &mut Context, x: f32) {
        ctx.begin(GL_QUADS).unwrap();
        for (dx, y) in [(0.0, -1.0), (1.0, -1.0), (1.0, 1.0), (0.0, 1.0)] {
            ctx.vertex(x + dx, y, 0.0, 1.0);
        }
        ctx.end().unwrap();
    }

    fn lit_pixels(ctx: &mut Context) -> usize {
        let fb = ctx.framebuffer.pixels();
        fb.color.iter().filter(|p| p[0] != 0).count()
    }

    #[test]
    fn merged_batches_are_drawn_at_the_flush() {
        let mut ctx = Context::new(8, 8, 0, 0);
        // A material inside the first batch puts it in Mesa's vertex format, so the call
        // outside does not draw the buffer.
        ctx.begin(GL_QUADS).unwrap();
        ctx.material(GL_FRONT, GL_EMISSION, &[0.2, 0.0, 0.0, 1.0])
            .unwrap();
        for (x, y) in [(-1.0, -1.0), (0.0, -1.0), (0.0, 1.0), (-1.0, 1.0)] {
            ctx.vertex(x, y, 0.0, 1.0);
        }
        ctx.end().unwrap();
        ctx.material(GL_FRONT, GL_EMISSION, &[0.5, 0.0, 0.0, 1.0])
            .unwrap();
        ctx.begin(GL_QUADS).unwrap();
        ctx.vertex(0.0, -1.0, 0.0, 1.0);
        ctx.material(GL_FRONT, GL_EMISSION, &[1.0, 0.0, 0.0, 1.0])
            .unwrap();
        for (x, y) in [(1.0, -1.0), (1.0, 1.0), (0.0, 1.0)] {
            ctx.vertex(x, y, 0.0, 1.0);
        }
        ctx.end().unwrap();
        assert_eq!(ctx.pending.primitive, Some(Primitive::Quads));
        assert_eq!(ctx.pending.vertices.len(), 8);
        let at: Vec<u32> = ctx
            .pending
            .material_changes
            .iter()
            .map(|c| c.vertex)
            .collect();
        assert_eq!(
            at,
            [0, 4, 5],
            "the first batch's, the outside one, the second's"
        );
        assert_eq!(ctx.pending.materials, [Material::default(); 2]);
        assert!(ctx.rendered);
        assert_eq!(lit_pixels(&mut ctx), 0, "nothing drawn yet");
        // A redundant state call does not flush; a real one draws first.
        ctx.shade_model(GL_SMOOTH).unwrap();
        assert_eq!(ctx.pending.vertices.len(), 8);
        ctx.shade_model(GL_FLAT).unwrap();
        assert_eq!(ctx.pending.primitive, None);
        assert_eq!(lit_pixels(&mut ctx), 64);
    }

    #[test]
    fn unmerged_batches_draw_the_pending_one() {
        let mut ctx = Context::new(8, 8, 0, 0);
        quad(&mut ctx, -1.0);
        ctx.begin(GL_TRIANGLE_STRIP).unwrap();
        for (x, y) in [(0.0, -1.0), (1.0, -1.0), (0.0, 1.0)] {
            ctx.vertex(x, y, 0.0, 1.0);
        }
        ctx.end().unwrap();
        assert_eq!(lit_pixels(&mut ctx), 32, "the quad");
        assert_eq!(ctx.pending.primitive, Some(Primitive::Triangles));
        ctx.finish().unwrap();
        assert!(lit_pixels(&mut ctx) > 32);
        assert_eq!(ctx.pending.primitive, None);
    }

    #[test]
    fn reading_pixels_mid_frame_runs_the_recorded_rasterization() {
        // 32x32 pixels: triangles too large to be drawn at once as small primitives.
        let mut ctx = Context::new(32, 32, 16, 8);
        quad(&mut ctx, -1.0);
        ctx.flush_vertices();
        assert!(!ctx.framebuffer.is_flushed(), "drawn into the tile queue");
        let layout = ctx
            .read_pixels_layout(32, 32, GL_RGBA, GL_UNSIGNED_BYTE)
            .unwrap();
        let mut out = vec![0u8; layout.total];
        ctx.read_pixels((0, 0, 32, 32), GL_RGBA, GL_UNSIGNED_BYTE, &layout, &mut out)
            .unwrap();
        assert!(ctx.framebuffer.is_flushed());
        let lit = out.chunks(4).filter(|p| p[0] != 0).count();
        assert_eq!(lit, 16 * 32, "the left half");
        // A clear after it is recorded too, and done before the next read.
        ctx.clear(GL_COLOR_BUFFER_BIT).unwrap();
        assert!(!ctx.framebuffer.is_flushed());
        assert_eq!(lit_pixels(&mut ctx), 0);
    }

    /// glLight draws the buffered batch first only when the one parameter it sets changes,
    /// whatever the light's other parameters hold (a NaN in one of them included).
    #[test]
    fn gllight_flushes_only_when_its_parameter_changes() {
        let mut ctx = Context::new(8, 8, 0, 0);
        ctx.light(GL_LIGHT1, GL_SPOT_DIRECTION, &[f32::NAN, 0.0, -1.0])
            .unwrap();
        quad(&mut ctx, -1.0);
        assert_eq!(ctx.pending.vertices.len(), 4);
        let unchanged: [(GLenum, &[f32]); 6] = [
            (GL_DIFFUSE, &[0.0, 0.0, 0.0, 1.0]),
            (GL_POSITION, &[0.0, 0.0, 1.0, 0.0]),
            (GL_SPOT_EXPONENT, &[0.0]),
            (GL_SPOT_CUTOFF, &[180.0]),
            (GL_LINEAR_ATTENUATION, &[0.0]),
            (GL_CONSTANT_ATTENUATION, &[1.0]),
        ];
        for (pname, values) in unchanged {
            ctx.light(GL_LIGHT1, pname, values).unwrap();
            assert_eq!(ctx.pending.vertices.len(), 4, "{pname:#x} unchanged");
        }
        // An invalid value is an error and leaves the batch alone.
        assert!(ctx.light(GL_LIGHT1, GL_SPOT_CUTOFF, &[95.0]).is_err());
        assert_eq!(ctx.pending.vertices.len(), 4);
        ctx.light(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, &[0.5])
            .unwrap();
        assert_eq!(
            ctx.pending.primitive, None,
            "a changed attenuation draws first"
        );
        assert_eq!(ctx.state.lighting.lights[1].attenuation, [1.0, 0.0, 0.5]);
        quad(&mut ctx, -1.0);
        ctx.light(GL_LIGHT1, GL_SPOT_CUTOFF, &[45.0]).unwrap();
        assert_eq!(ctx.pending.primitive, None, "a changed cutoff draws first");
        let light = &ctx.state.lighting.lights[1];
        assert_eq!(
            (light.spot_cutoff, light.cos_cutoff),
            (45.0, 45.0f32.to_radians().cos())
        );
    }

    #[test]
    fn glrect_merges_as_a_quad() {
        let mut ctx = Context::new(8, 8, 0, 0);
        quad(&mut ctx, -1.0);
        ctx.rect(0.0, -1.0, 1.0, 1.0).unwrap();
        assert_eq!(ctx.pending.vertices.len(), 8);
        assert_eq!(lit_pixels(&mut ctx), 0);
    }

    /// Every pixel outside the marked chunks of a plane with a known value holds it.
    fn assert_known_contents_hold(ctx: &mut Context, what: &str) {
        let (fb, known) = ctx.framebuffer.pixels_and_known();
        let width = fb.width;
        for y in 0..fb.height {
            let marks = [
                known.color.dirty().row(y),
                known.depth.dirty().row(y),
                known.stencil.dirty().row(y),
            ];
            for x in 0..width {
                let bit = 1u64 << (x / known.color.dirty().chunk);
                // (The marks count rows from the top; the planes store them bottom first.)
                let i = (fb.height - 1 - y) * width + x;
                if let Some(v) = known.color.value
                    && marks[0] & bit == 0
                {
                    assert_eq!(fb.color[i], v, "{what}: colour at ({x}, {y})");
                }
                if let Some(v) = known.depth.value
                    && marks[1] & bit == 0
                {
                    assert_eq!(fb.depth[i], v, "{what}: depth at ({x}, {y})");
                }
                if let Some(v) = known.stencil.value
                    && marks[2] & bit == 0
                {
                    assert_eq!(fb.stencil[i], v, "{what}: stencil at ({x}, {y})");
                }
            }
        }
    }

    #[test]
    fn what_is_known_of_the_planes_holds_after_draws_and_clears() {
        // 150 columns: chunks of 3, the last one cut short.
        let (w, h) = (150, 97);
        let mut ctx = Context::new(w, h, 24, 8);
        ctx.set_enabled(GL_DEPTH_TEST, true).unwrap();
        ctx.depth_func(GL_ALWAYS).unwrap();
        ctx.set_enabled(GL_STENCIL_TEST, true).unwrap();
        ctx.stencil_func(GL_ALWAYS, 0x35, 0xff).unwrap();
        ctx.stencil_op(GL_KEEP, GL_KEEP, GL_REPLACE).unwrap();
        let mut seed = 7u32;
        let mut unit = move || {
            seed = seed.wrapping_mul(1664525).wrapping_add(1013904223);
            (seed >> 8) as f32 / 16777216.0
        };
        for round in 0..40 {
            ctx.clear_color(0.25, 0.5, 0.75, 1.0).unwrap();
            ctx.clear_depth(if round % 7 == 3 { 0.5 } else { 1.0 })
                .unwrap();
            ctx.clear_stencil(round % 2).unwrap();
            // Now and then a scissored clear or one through a colour mask.
            let scissored = round % 5 == 4;
            ctx.set_enabled(GL_SCISSOR_TEST, scissored).unwrap();
            ctx.scissor(10, 20, 60, 30).unwrap();
            ctx.color_mask([true, round % 9 != 8, true, true]).unwrap();
            ctx.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
                .unwrap();
            ctx.set_enabled(GL_SCISSOR_TEST, false).unwrap();
            ctx.color_mask([true; 4]).unwrap();
            assert_known_contents_hold(&mut ctx, &format!("round {round} cleared"));
            // Points and lines of several sizes, small and huge triangles, some reaching
            // outside the buffer.
            // Draws without depth or stencil writes leave those planes as known.
            ctx.set_enabled(GL_DEPTH_TEST, round % 4 != 1).unwrap();
            ctx.set_enabled(GL_STENCIL_TEST, round % 4 != 2).unwrap();
            let size = [1.0, 2.5, 7.0, 13.0][round as usize % 4];
            ctx.point_size(size).unwrap();
            ctx.line_width(size).unwrap();
            for mode in [GL_POINTS, GL_LINES, GL_TRIANGLES] {
                ctx.begin(mode).unwrap();
                // Enough primitives now and then to overflow the pending rectangles.
                for _ in 0..(if round % 2 == 0 { 40 } else { 6 }) {
                    let spread = if round % 3 == 0 { 2.6 } else { 1.2 };
                    ctx.color([unit(), unit(), unit(), 1.0]);
                    ctx.vertex(
                        (unit() - 0.5) * spread * 2.0,
                        (unit() - 0.5) * spread * 2.0,
                        unit() - 0.5,
                        1.0,
                    );
                }
                ctx.end().unwrap();
            }
            ctx.finish().unwrap();
            assert_known_contents_hold(&mut ctx, &format!("round {round} drawn"));
        }
        let known = ctx.framebuffer.pixels_and_known().1;
        assert!(known.color.value.is_some() && known.depth.value.is_some());
    }
}
