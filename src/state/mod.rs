//! The GL state that commands set and draws read, in safe Rust, with the spec's initial
//! values. Commands live in `impl Context` blocks (see [`crate::context`]); this module holds
//! the data and the derivation of per-draw plans from it.

pub mod arrays;
pub mod attrib_stack;
pub mod commands;
pub mod display_list;
pub mod fragment;
pub mod get;
pub mod lighting;
pub mod matrix;
pub mod readback;
pub mod vertex_attrib;

use crate::enums::*;
use crate::raster::framebuffer::BufferLayout;
use crate::raster::plan::PixelRect;
use crate::raster::{CullMode, DepthFunc, RasterPlan};
use crate::types::GLenum;

pub use lighting::LightingState;
pub use matrix::MatrixState;

/// glViewport: origin and size in GL window coordinates (y up).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Viewport {
    pub x: i32,
    pub y: i32,
    pub width: i32,
    pub height: i32,
}

/// The current vertex attributes (latched by glVertex).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurrentAttribs {
    pub color: [f32; 4],
    pub normal: [f32; 3],
}

/// Enables that are not lighting's (lighting keeps its own in [`LightingState`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Caps {
    pub depth_test: bool,
    pub cull_face: bool,
    pub scissor_test: bool,
    /// Accepted and reported, but llvmpipe never dithers, so neither do we.
    pub dither: bool,
    pub blend: bool,
    pub alpha_test: bool,
    pub stencil_test: bool,
    pub fog: bool,
    pub line_smooth: bool,
    pub point_smooth: bool,
    pub polygon_smooth: bool,
    pub line_stipple: bool,
    pub polygon_stipple: bool,
    pub color_logic_op: bool,
    pub texture_2d: bool,
    pub texture_1d: bool,
    pub color_sum: bool,
    pub polygon_offset_fill: bool,
    pub polygon_offset_line: bool,
    pub polygon_offset_point: bool,
}

impl Default for Caps {
    fn default() -> Caps {
        Caps {
            depth_test: false,
            cull_face: false,
            scissor_test: false,
            dither: true,
            blend: false,
            alpha_test: false,
            stencil_test: false,
            fog: false,
            line_smooth: false,
            point_smooth: false,
            polygon_smooth: false,
            line_stipple: false,
            polygon_stipple: false,
            color_logic_op: false,
            texture_2d: false,
            texture_1d: false,
            color_sum: false,
            polygon_offset_fill: false,
            polygon_offset_line: false,
            polygon_offset_point: false,
        }
    }
}

/// glPixelStore parameters we honour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelStore {
    pub alignment: i32,
    pub row_length: i32,
    pub skip_pixels: i32,
    pub skip_rows: i32,
    pub swap_bytes: bool,
    pub lsb_first: bool,
    pub image_height: i32,
    pub skip_images: i32,
}

impl Default for PixelStore {
    fn default() -> PixelStore {
        PixelStore {
            alignment: 4,
            row_length: 0,
            skip_pixels: 0,
            skip_rows: 0,
            swap_bytes: false,
            lsb_first: false,
            image_height: 0,
            skip_images: 0,
        }
    }
}

/// All GL state of one context.
#[derive(Clone, Debug)]
pub struct State {
    pub matrices: MatrixState,
    pub viewport: Viewport,
    /// glDepthRange, clamped to [0, 1].
    pub depth_range: [f64; 2],
    pub clear_color: [f32; 4],
    pub clear_depth: f64,
    pub clear_stencil: i32,
    pub caps: Caps,
    pub depth_func: DepthFunc,
    pub depth_mask: bool,
    pub color_mask: [bool; 4],
    pub stencil_writemask: u32,
    /// glScissor: x, y (GL window coordinates, y up), width, height.
    pub scissor: [i32; 4],
    /// GL_FRONT, GL_BACK or GL_FRONT_AND_BACK.
    pub cull_face_mode: GLenum,
    /// GL_CCW or GL_CW.
    pub front_face: GLenum,
    /// glPolygonMode per face: `[front, back]`, each GL_POINT, GL_LINE or GL_FILL.
    pub polygon_mode: [GLenum; 2],
    /// GL_SMOOTH, GL_FLAT or GL_PHONG_WIN.
    pub shade_model: GLenum,
    pub line_width: f32,
    pub point_size: f32,
    pub current: CurrentAttribs,
    pub lighting: LightingState,
    /// glHint targets: perspective correction, point, line, polygon smooth, fog.
    pub hints: [GLenum; 6],
    pub pack: PixelStore,
    pub unpack: PixelStore,
    /// Fog, alpha test, blending, stencil, logic op, polygon offset, clip planes, stipple.
    pub fragment: fragment::FragmentState,
    /// glDrawBuffer / glReadBuffer, as given (OSMesa's single-buffered default: GL_FRONT).
    pub draw_buffer: GLenum,
    pub read_buffer: GLenum,
}

impl State {
    /// The initial state of a context whose buffer is `width` x `height`.
    pub fn new(width: i32, height: i32) -> State {
        State {
            matrices: MatrixState::default(),
            viewport: Viewport {
                x: 0,
                y: 0,
                width,
                height,
            },
            depth_range: [0.0, 1.0],
            clear_color: [0.0; 4],
            clear_depth: 1.0,
            clear_stencil: 0,
            caps: Caps::default(),
            depth_func: DepthFunc::Less,
            depth_mask: true,
            color_mask: [true; 4],
            // Mesa's initial value (not all ones): see `StencilState::default`.
            stencil_writemask: 0xff,
            scissor: [0, 0, width, height],
            cull_face_mode: GL_BACK,
            front_face: GL_CCW,
            polygon_mode: [GL_FILL, GL_FILL],
            shade_model: GL_SMOOTH,
            line_width: 1.0,
            point_size: 1.0,
            current: CurrentAttribs {
                color: [1.0; 4],
                normal: [0.0, 0.0, 1.0],
            },
            lighting: LightingState::default(),
            hints: [GL_DONT_CARE; 6],
            pack: PixelStore::default(),
            unpack: PixelStore::default(),
            fragment: fragment::FragmentState::default(),
            draw_buffer: GL_FRONT,
            read_buffer: GL_FRONT,
        }
    }

    /// The writable pixel rectangle in memory orientation: the scissor box (when enabled)
    /// intersected with the buffer.
    pub fn clip_rect(&self, fb: impl Into<BufferLayout>) -> PixelRect {
        let fb: BufferLayout = fb.into();
        let (w, h) = (fb.width as i64, fb.height as i64);
        let (mut x0, mut y0, mut x1, mut y1) = (0i64, 0i64, w, h);
        if self.caps.scissor_test {
            let [sx, sy, sw, sh] = self.scissor.map(i64::from);
            // GL y-up box [sy, sy + sh) becomes memory rows [h - sy - sh, h - sy).
            x0 = x0.max(sx);
            x1 = x1.min(sx + sw);
            y0 = y0.max(h - sy - sh);
            y1 = y1.min(h - sy);
        }
        if x1 < x0 {
            x1 = x0;
        }
        if y1 < y0 {
            y1 = y0;
        }
        PixelRect {
            x0: x0 as i32,
            y0: y0 as i32,
            x1: x1 as i32,
            y1: y1 as i32,
        }
    }

    /// GL_PHONG_WIN with lighting on: triangles are lit per pixel (lines and points, and
    /// everything unlit, are shaded as with GL_SMOOTH).
    pub fn per_pixel_lighting(&self) -> bool {
        self.shade_model == GL_PHONG_WIN && self.lighting.enabled
    }

    /// The raster plan of a draw under the current state.
    pub fn raster_plan(&self, fb: impl Into<BufferLayout>) -> RasterPlan {
        let fb: BufferLayout = fb.into();
        let cull = if !self.caps.cull_face {
            CullMode::None
        } else {
            match self.cull_face_mode {
                GL_FRONT => CullMode::Front,
                GL_BACK => CullMode::Back,
                _ => CullMode::FrontAndBack,
            }
        };
        let has_depth = fb.depth_bits > 0;
        RasterPlan {
            cull,
            front_ccw: self.front_face == GL_CCW,
            two_side: self.lighting.enabled && self.lighting.model.two_side,
            flat: self.shade_model == GL_FLAT,
            color_sum: self.lighting.separate_specular_active()
                || (self.caps.color_sum && !self.lighting.enabled),
            depth_test: self.caps.depth_test && has_depth,
            depth_func: self.depth_func,
            depth_write: self.caps.depth_test && has_depth && self.depth_mask,
            color_mask: self.color_mask,
            clip_rect: self.clip_rect(fb),
            line_width: self.line_width,
            point_size: self.point_size,
            fragment: self
                .fragment
                .plan(&self.caps, fb.stencil_bits, self.stencil_writemask),
            offset: self.offset_plan(fb.depth_bits),
            wide_vectors: crate::simd::wide_float_vectors(if self.lighting.enabled {
                self.lighting.lights.iter().filter(|l| l.enabled).count()
            } else {
                0
            }),
        }
    }

    /// Polygon offset of filled triangles as llvmpipe's setup key holds it: the units are
    /// moved half a step away from zero (so a unorm buffer rounds them as whole steps) and
    /// scaled by the buffer's minimum resolvable difference.
    fn offset_plan(&self, depth_bits: u32) -> crate::raster::plan::OffsetPlan {
        let f = &self.fragment;
        let fill =
            self.caps.polygon_offset_fill && (f.offset_factor != 0.0 || f.offset_units != 0.0);
        let bits = if depth_bits == 16 { 16 } else { 24 };
        let mrd = 1.0 / f64::from((1u32 << bits) - 1);
        let units = if f.offset_units == 0.0 {
            0.0
        } else {
            let adjustment = if f.offset_units > 0.0 { 0.5 } else { -0.5 };
            ((f64::from(f.offset_units) + adjustment) * mrd) as f32
        };
        crate::raster::plan::OffsetPlan {
            fill,
            factor: f.offset_factor,
            units,
        }
    }
}
