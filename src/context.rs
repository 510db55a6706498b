//! A GL context in safe Rust: the state, the drawing buffer, the error flag and the
//! glBegin/glEnd batch. GL commands are methods returning [`GlResult`]; the C layer records
//! the error. Commands are grouped by topic in `impl Context` blocks across `state/` and here.

use crate::pipeline::{self, ObjVertex, Primitive};
use crate::raster::Framebuffer;
use crate::state::State;
use crate::state::lighting::MaterialChange;
use crate::state::vertex_attrib::ImmediateFormat;
use crate::types::GLenum;

/// What glGetString(GL_EXTENSIONS) lists: only what really works.
pub const EXTENSIONS: &str = "\0";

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
    pub framebuffer: Framebuffer,
    /// The first error since the last glGetError (GL_NO_ERROR = none).
    error: Option<GlError>,
    /// The mode of the open glBegin, if any.
    begin: Option<Primitive>,
    /// Vertices since glBegin; reused across draws so the per-vertex path never allocates
    /// in steady state.
    pub batch: Vec<ObjVertex>,
    /// glMaterial calls made inside the open glBegin.
    pub material_changes: Vec<MaterialChange>,
    /// Something was drawn, cleared or read since the last copy to the user's buffer
    /// (OSMesa copies only then).
    pub rendered: bool,
    /// Mesa's immediate-mode vertex format, which decides what glColor3f does to alpha.
    pub immediate: ImmediateFormat,
}

impl Context {
    /// A context with a `width` x `height` buffer of the given depth and stencil bits.
    pub fn new(width: usize, height: usize, depth_bits: u32, stencil_bits: u32) -> Context {
        Context {
            state: State::new(width as i32, height as i32),
            framebuffer: Framebuffer::new(width, height, depth_bits, stencil_bits),
            error: None,
            begin: None,
            batch: Vec::with_capacity(1024),
            material_changes: Vec::new(),
            rendered: false,
            immediate: ImmediateFormat::default(),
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

    /// Mesa's FLUSH_VERTICES, which state changes run (most only when the value changes):
    /// it only matters to what a later glColor3f does to alpha.
    #[inline]
    pub fn flush_vertices(&mut self) {
        self.immediate.flush_vertices();
    }

    /// [`Context::flush_vertices`] when `changed`.
    #[inline]
    pub fn flush_vertices_if(&mut self, changed: bool) {
        if changed {
            self.immediate.flush_vertices();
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
        let primitive = Primitive::from_gl(mode).ok_or(GlError::InvalidEnum)?;
        self.immediate.begin(recorded);
        self.begin = Some(primitive);
        self.batch.clear();
        self.material_changes.clear();
        Ok(())
    }

    /// glEnd: draw the batch.
    pub fn end(&mut self) -> GlResult {
        let primitive = self.begin.take().ok_or(GlError::InvalidOperation)?;
        self.immediate.end();
        if !self.batch.is_empty() {
            pipeline::draw(
                &self.state,
                &mut self.framebuffer,
                primitive,
                &self.batch,
                &self.material_changes,
            );
            self.rendered = true;
        }
        self.finish_batch();
        // Colours set inside the batch reach the tracked material too (Mesa copies the last
        // one when it flushes, before anything can observe the material).
        if self.state.lighting.color_material.enabled {
            self.state
                .lighting
                .track_current_color(self.state.current.color);
        }
        Ok(())
    }

    /// After a batch: glMaterial calls made inside it become the current material.
    fn finish_batch(&mut self) {
        let changes = core::mem::take(&mut self.material_changes);
        self.state.lighting.apply_material_changes(&changes);
        self.material_changes = changes;
        self.material_changes.clear();
        self.batch.clear();
    }

    /// glVertex4f (all glVertex forms end here): latch the current attributes (the colour as
    /// Mesa's vertex format leaves it, see [`ImmediateFormat::color`]).
    #[inline]
    pub fn vertex(&mut self, x: f32, y: f32, z: f32, w: f32) {
        if self.begin.is_some() {
            self.immediate.vertex();
            self.batch.push(ObjVertex {
                position: [x, y, z, w],
                color: self.state.current.color,
                normal: self.state.current.normal,
            });
        }
    }
}
