//! Vertices in, clipped window-space primitives out: the modelview/projection transform,
//! per-vertex lighting, primitive assembly for the ten glBegin modes, clipping against the
//! view volume, the viewport transform, and polygon modes. Filled triangles, lines and points
//! are handed to [`crate::raster`].

pub mod lighting;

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

use crate::raster::Framebuffer;
use crate::state::State;
use crate::state::lighting::MaterialChange;

/// Draw one glBegin/glEnd batch (or an equivalent vertex list) under `state`.
pub fn draw(state: &State, fb: &mut Framebuffer, primitive: Primitive, vertices: &[ObjVertex], material_changes: &[MaterialChange]) {
    let _ = (state, fb, primitive, vertices, material_changes);
}
