//! The GL commands of the core state (everything but lighting): enables, matrices,
//! viewport, depth, masks, culling, polygon modes, current attributes, glClear.
//! Each validates its arguments first, so an error leaves the state unchanged.

use crate::context::{Context, GlError, GlResult};
use crate::enums::*;
use crate::raster::{ClearParams, DepthFunc};
use crate::state::matrix::{self, MatrixMode};
use crate::types::{GLbitfield, GLenum};
use glam::Mat4;

/// GL_MAX_VIEWPORT_DIMS, as Mesa reports it.
pub const MAX_VIEWPORT_DIMS: i32 = 16384;

/// GL_COLOR_ATTACHMENT0..15: valid names that a window-system framebuffer does not have.
const COLOR_ATTACHMENTS: core::ops::RangeInclusive<GLenum> = 0x8CE0..=0x8CEF;

impl Context {
    /// glDrawBuffer (`read` false) and glReadBuffer (`read` true). OSMesa's front and back
    /// buffers are one buffer (drawing to GL_BACK shows in the front), so every name of it
    /// is ours and only selects what glGet reports (Mesa keeps the name as given); the right
    /// and aux buffers and colour attachments do not exist (GL_INVALID_OPERATION). Mesa
    /// draws buffered vertices first, even on an error. GL_NONE is a stub in the C API.
    pub fn color_buffer(&mut self, read: bool, buffer: GLenum) -> GlResult {
        self.outside_begin_end()?;
        self.flush_vertices();
        match buffer {
            GL_FRONT | GL_BACK | GL_LEFT | GL_FRONT_AND_BACK | GL_FRONT_LEFT | GL_BACK_LEFT => {
                if read {
                    self.state.read_buffer = buffer;
                } else {
                    self.state.draw_buffer = buffer;
                }
                Ok(())
            }
            GL_NONE | GL_FRONT_RIGHT | GL_BACK_RIGHT | GL_RIGHT | GL_AUX0..=GL_AUX3 => {
                Err(GlError::InvalidOperation)
            }
            b if COLOR_ATTACHMENTS.contains(&b) => Err(GlError::InvalidOperation),
            _ => Err(GlError::InvalidEnum),
        }
    }

    /// glEnable / glDisable.
    pub fn set_enabled(&mut self, cap: GLenum, on: bool) -> GlResult {
        // Mesa's compatibility profile takes the client arrays here too.
        if self.client_state(cap).is_some() {
            return self.set_client_state(cap, on);
        }
        let was = self.is_enabled(cap)?;
        self.flush_vertices_if(was != on);
        if cap == GL_COLOR_MATERIAL && was != on {
            self.immediate.flush_current();
        }
        if self.state.lighting.set_cap(cap, on) {
            if cap == GL_COLOR_MATERIAL && on {
                self.state
                    .lighting
                    .track_current_color(self.state.current.color);
            }
            return Ok(());
        }
        if self.state.fragment.set_cap(cap, on) {
            return Ok(());
        }
        let caps = &mut self.state.caps;
        let flag = match cap {
            GL_DEPTH_TEST => &mut caps.depth_test,
            GL_CULL_FACE => &mut caps.cull_face,
            GL_SCISSOR_TEST => &mut caps.scissor_test,
            GL_DITHER => &mut caps.dither,
            GL_BLEND => &mut caps.blend,
            GL_ALPHA_TEST => &mut caps.alpha_test,
            GL_STENCIL_TEST => &mut caps.stencil_test,
            GL_FOG => &mut caps.fog,
            GL_LINE_SMOOTH => &mut caps.line_smooth,
            GL_POINT_SMOOTH => &mut caps.point_smooth,
            GL_POLYGON_SMOOTH => &mut caps.polygon_smooth,
            GL_LINE_STIPPLE => &mut caps.line_stipple,
            GL_POLYGON_STIPPLE => &mut caps.polygon_stipple,
            GL_COLOR_LOGIC_OP => &mut caps.color_logic_op,
            GL_TEXTURE_1D => &mut caps.texture_1d,
            GL_TEXTURE_2D => &mut caps.texture_2d,
            GL_POLYGON_OFFSET_FILL => &mut caps.polygon_offset_fill,
            GL_POLYGON_OFFSET_LINE => &mut caps.polygon_offset_line,
            GL_POLYGON_OFFSET_POINT => &mut caps.polygon_offset_point,
            GL_COLOR_SUM => &mut caps.color_sum,
            _ => return Err(GlError::InvalidEnum),
        };
        *flag = on;
        Ok(())
    }

    /// glIsEnabled.
    pub fn is_enabled(&self, cap: GLenum) -> GlResult<bool> {
        self.outside_begin_end()?;
        if let Some(on) = self.client_state(cap) {
            return Ok(on);
        }
        if let Some(on) = self.state.lighting.cap(cap) {
            return Ok(on);
        }
        if let Some(on) = self.state.fragment.cap(cap) {
            return Ok(on);
        }
        let caps = &self.state.caps;
        Ok(match cap {
            GL_DEPTH_TEST => caps.depth_test,
            GL_CULL_FACE => caps.cull_face,
            GL_SCISSOR_TEST => caps.scissor_test,
            GL_DITHER => caps.dither,
            GL_BLEND => caps.blend,
            GL_ALPHA_TEST => caps.alpha_test,
            GL_STENCIL_TEST => caps.stencil_test,
            GL_FOG => caps.fog,
            GL_LINE_SMOOTH => caps.line_smooth,
            GL_POINT_SMOOTH => caps.point_smooth,
            GL_POLYGON_SMOOTH => caps.polygon_smooth,
            GL_LINE_STIPPLE => caps.line_stipple,
            GL_POLYGON_STIPPLE => caps.polygon_stipple,
            GL_COLOR_LOGIC_OP => caps.color_logic_op,
            GL_TEXTURE_1D => caps.texture_1d,
            GL_TEXTURE_2D => caps.texture_2d,
            GL_POLYGON_OFFSET_FILL => caps.polygon_offset_fill,
            GL_POLYGON_OFFSET_LINE => caps.polygon_offset_line,
            GL_POLYGON_OFFSET_POINT => caps.polygon_offset_point,
            GL_COLOR_SUM => caps.color_sum,
            _ => return Err(GlError::InvalidEnum),
        })
    }

    // ---- matrices -------------------------------------------------------------------

    /// glMatrixMode.
    pub fn matrix_mode(&mut self, mode: GLenum) -> GlResult {
        self.outside_begin_end()?;
        self.state.matrices.mode = match mode {
            GL_MODELVIEW => MatrixMode::Modelview,
            GL_PROJECTION => MatrixMode::Projection,
            GL_TEXTURE => MatrixMode::Texture,
            GL_COLOR => MatrixMode::Color,
            _ => return Err(GlError::InvalidEnum),
        };
        Ok(())
    }

    /// glPushMatrix.
    pub fn push_matrix(&mut self) -> GlResult {
        self.outside_begin_end()?;
        if self.state.matrices.current_stack().push() {
            Ok(())
        } else {
            Err(GlError::StackOverflow)
        }
    }

    /// glPopMatrix.
    pub fn pop_matrix(&mut self) -> GlResult {
        self.outside_begin_end()?;
        let stack = self.state.matrices.current_stack();
        if stack.depth() <= 1 {
            return Err(GlError::StackUnderflow);
        }
        // Flush before the pop: the pending batch was specified under the old matrix.
        let changed = stack.matrices[stack.depth() - 2] != *stack.top();
        self.flush_vertices_if(changed);
        self.state.matrices.current_stack().pop();
        Ok(())
    }

    /// glLoadIdentity.
    pub fn load_identity(&mut self) -> GlResult {
        self.outside_begin_end()?;
        self.flush_vertices();
        self.state.matrices.load(&Mat4::IDENTITY);
        Ok(())
    }

    /// glLoadMatrix (column-major, as GL stores it).
    pub fn load_matrix(&mut self, m: &[f32; 16]) -> GlResult {
        self.outside_begin_end()?;
        let m = Mat4::from_cols_array(m);
        let changed = *self.state.matrices.current_stack().top() != m;
        self.flush_vertices_if(changed);
        self.state.matrices.load(&m);
        Ok(())
    }

    /// glMultMatrix (column-major).
    pub fn mult_matrix(&mut self, m: &[f32; 16]) -> GlResult {
        self.outside_begin_end()?;
        let m = Mat4::from_cols_array(m);
        // Mesa skips an identity product entirely.
        self.flush_vertices_if(m != Mat4::IDENTITY);
        self.state.matrices.multiply(&m);
        Ok(())
    }

    /// glTranslate.
    pub fn translate(&mut self, x: f32, y: f32, z: f32) -> GlResult {
        self.outside_begin_end()?;
        self.flush_vertices();
        self.state.matrices.multiply(&matrix::translation(x, y, z));
        Ok(())
    }

    /// glScale.
    pub fn scale(&mut self, x: f32, y: f32, z: f32) -> GlResult {
        self.outside_begin_end()?;
        self.flush_vertices();
        self.state.matrices.multiply(&matrix::scaling(x, y, z));
        Ok(())
    }

    /// glRotate.
    pub fn rotate(&mut self, angle: f32, x: f32, y: f32, z: f32) -> GlResult {
        self.outside_begin_end()?;
        self.flush_vertices();
        self.state
            .matrices
            .multiply(&matrix::rotation(angle, x, y, z));
        Ok(())
    }

    /// glFrustum: GL_INVALID_VALUE when near or far is not positive, or a pair is equal.
    pub fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult {
        self.outside_begin_end()?;
        if n <= 0.0 || f <= 0.0 || l == r || b == t || n == f {
            return Err(GlError::InvalidValue);
        }
        let m = matrix::frustum(l as f32, r as f32, b as f32, t as f32, n as f32, f as f32);
        self.flush_vertices();
        self.state.matrices.multiply(&m);
        Ok(())
    }

    /// glOrtho: GL_INVALID_VALUE when a pair is equal.
    pub fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult {
        self.outside_begin_end()?;
        if l == r || b == t || n == f {
            return Err(GlError::InvalidValue);
        }
        let m = matrix::ortho(l as f32, r as f32, b as f32, t as f32, n as f32, f as f32);
        self.flush_vertices();
        self.state.matrices.multiply(&m);
        Ok(())
    }

    // ---- framebuffer state ------------------------------------------------------------

    /// glViewport: negative sizes are GL_INVALID_VALUE; sizes clamp to GL_MAX_VIEWPORT_DIMS.
    pub fn viewport(&mut self, x: i32, y: i32, width: i32, height: i32) -> GlResult {
        self.outside_begin_end()?;
        if width < 0 || height < 0 {
            return Err(GlError::InvalidValue);
        }
        // Mesa also bounds the origin (GL_VIEWPORT_BOUNDS_RANGE: twice the maximum size).
        let viewport = crate::state::Viewport {
            x: x.clamp(-2 * MAX_VIEWPORT_DIMS, 2 * MAX_VIEWPORT_DIMS - 1),
            y: y.clamp(-2 * MAX_VIEWPORT_DIMS, 2 * MAX_VIEWPORT_DIMS - 1),
            width: width.min(MAX_VIEWPORT_DIMS),
            height: height.min(MAX_VIEWPORT_DIMS),
        };
        self.flush_vertices_if(self.state.viewport != viewport);
        self.state.viewport = viewport;
        Ok(())
    }

    /// glDepthRange, clamped to [0, 1].
    pub fn depth_range(&mut self, near: f64, far: f64) -> GlResult {
        self.outside_begin_end()?;
        let range = [clamp01_f64(near), clamp01_f64(far)];
        self.flush_vertices_if(self.state.depth_range != range);
        self.state.depth_range = range;
        Ok(())
    }

    /// glClearColor (not clamped at set time: GL 3.0 semantics, the clear clamps).
    pub fn clear_color(&mut self, r: f32, g: f32, b: f32, a: f32) -> GlResult {
        self.outside_begin_end()?;
        self.state.clear_color = [r, g, b, a];
        Ok(())
    }

    /// glClearDepth, clamped to [0, 1].
    pub fn clear_depth(&mut self, depth: f64) -> GlResult {
        self.outside_begin_end()?;
        self.state.clear_depth = clamp01_f64(depth);
        Ok(())
    }

    /// glClearStencil.
    pub fn clear_stencil(&mut self, s: i32) -> GlResult {
        self.outside_begin_end()?;
        self.state.clear_stencil = s;
        Ok(())
    }

    /// glDepthFunc.
    pub fn depth_func(&mut self, func: GLenum) -> GlResult {
        self.outside_begin_end()?;
        let func = match func {
            GL_NEVER => DepthFunc::Never,
            GL_LESS => DepthFunc::Less,
            GL_EQUAL => DepthFunc::Equal,
            GL_LEQUAL => DepthFunc::LessEqual,
            GL_GREATER => DepthFunc::Greater,
            GL_NOTEQUAL => DepthFunc::NotEqual,
            GL_GEQUAL => DepthFunc::GreaterEqual,
            GL_ALWAYS => DepthFunc::Always,
            _ => return Err(GlError::InvalidEnum),
        };
        self.flush_vertices_if(self.state.depth_func != func);
        self.state.depth_func = func;
        Ok(())
    }

    /// glDepthMask.
    pub fn depth_mask(&mut self, on: bool) -> GlResult {
        self.outside_begin_end()?;
        self.flush_vertices_if(self.state.depth_mask != on);
        self.state.depth_mask = on;
        Ok(())
    }

    /// glColorMask.
    pub fn color_mask(&mut self, mask: [bool; 4]) -> GlResult {
        self.outside_begin_end()?;
        self.flush_vertices_if(self.state.color_mask != mask);
        self.state.color_mask = mask;
        Ok(())
    }

    /// glStencilMask.
    pub fn stencil_mask(&mut self, mask: u32) -> GlResult {
        self.outside_begin_end()?;
        self.flush_vertices_if(self.state.stencil_writemask != mask);
        self.state.stencil_writemask = mask;
        Ok(())
    }

    /// glScissor.
    pub fn scissor(&mut self, x: i32, y: i32, width: i32, height: i32) -> GlResult {
        self.outside_begin_end()?;
        if width < 0 || height < 0 {
            return Err(GlError::InvalidValue);
        }
        self.flush_vertices_if(self.state.scissor != [x, y, width, height]);
        self.state.scissor = [x, y, width, height];
        Ok(())
    }

    /// glCullFace.
    pub fn cull_face(&mut self, mode: GLenum) -> GlResult {
        self.outside_begin_end()?;
        if !matches!(mode, GL_FRONT | GL_BACK | GL_FRONT_AND_BACK) {
            return Err(GlError::InvalidEnum);
        }
        self.flush_vertices_if(self.state.cull_face_mode != mode);
        self.state.cull_face_mode = mode;
        Ok(())
    }

    /// glFrontFace.
    pub fn front_face(&mut self, mode: GLenum) -> GlResult {
        self.outside_begin_end()?;
        if !matches!(mode, GL_CW | GL_CCW) {
            return Err(GlError::InvalidEnum);
        }
        self.flush_vertices_if(self.state.front_face != mode);
        self.state.front_face = mode;
        Ok(())
    }

    /// glPolygonMode.
    pub fn polygon_mode(&mut self, face: GLenum, mode: GLenum) -> GlResult {
        self.outside_begin_end()?;
        if !matches!(mode, GL_POINT | GL_LINE | GL_FILL) {
            return Err(GlError::InvalidEnum);
        }
        let [mut front, mut back] = self.state.polygon_mode;
        match face {
            GL_FRONT => front = mode,
            GL_BACK => back = mode,
            GL_FRONT_AND_BACK => [front, back] = [mode, mode],
            _ => return Err(GlError::InvalidEnum),
        }
        self.flush_vertices_if(self.state.polygon_mode != [front, back]);
        self.state.polygon_mode = [front, back];
        Ok(())
    }

    /// glShadeModel: GL_FLAT, GL_SMOOTH or GL_PHONG_WIN (per-pixel lighting).
    pub fn shade_model(&mut self, mode: GLenum) -> GlResult {
        self.outside_begin_end()?;
        if !matches!(mode, GL_FLAT | GL_SMOOTH | GL_PHONG_WIN) {
            return Err(GlError::InvalidEnum);
        }
        self.flush_vertices_if(self.state.shade_model != mode);
        self.state.shade_model = mode;
        Ok(())
    }

    /// glLineWidth: GL_INVALID_VALUE unless positive.
    pub fn line_width(&mut self, width: f32) -> GlResult {
        self.outside_begin_end()?;
        if width.is_nan() || width <= 0.0 {
            return Err(GlError::InvalidValue);
        }
        self.flush_vertices_if(self.state.line_width != width);
        self.state.line_width = width;
        Ok(())
    }

    /// glPointSize: GL_INVALID_VALUE unless positive.
    pub fn point_size(&mut self, size: f32) -> GlResult {
        self.outside_begin_end()?;
        if size.is_nan() || size <= 0.0 {
            return Err(GlError::InvalidValue);
        }
        self.flush_vertices_if(self.state.point_size != size);
        self.state.point_size = size;
        Ok(())
    }

    /// glHint.
    pub fn hint(&mut self, target: GLenum, mode: GLenum) -> GlResult {
        self.outside_begin_end()?;
        if !matches!(mode, GL_FASTEST | GL_NICEST | GL_DONT_CARE) {
            return Err(GlError::InvalidEnum);
        }
        let slot = hint_slot(target).ok_or(GlError::InvalidEnum)?;
        self.flush_vertices_if(self.state.hints[slot] != mode);
        self.state.hints[slot] = mode;
        Ok(())
    }

    /// glPixelStorei / glPixelStoref.
    pub fn pixel_store(&mut self, pname: GLenum, value: i32) -> GlResult {
        self.outside_begin_end()?;
        let (store, field) = match pname {
            GL_PACK_SWAP_BYTES | GL_PACK_LSB_FIRST | GL_PACK_ROW_LENGTH | GL_PACK_SKIP_PIXELS
            | GL_PACK_SKIP_ROWS | GL_PACK_ALIGNMENT => (&mut self.state.pack, pname),
            GL_UNPACK_SWAP_BYTES
            | GL_UNPACK_LSB_FIRST
            | GL_UNPACK_ROW_LENGTH
            | GL_UNPACK_SKIP_PIXELS
            | GL_UNPACK_SKIP_ROWS
            | GL_UNPACK_ALIGNMENT => (&mut self.state.unpack, pname),
            _ => return Err(GlError::InvalidEnum),
        };
        match field {
            GL_PACK_ALIGNMENT | GL_UNPACK_ALIGNMENT => {
                if !matches!(value, 1 | 2 | 4 | 8) {
                    return Err(GlError::InvalidValue);
                }
                store.alignment = value;
            }
            GL_PACK_SWAP_BYTES | GL_UNPACK_SWAP_BYTES => store.swap_bytes = value != 0,
            GL_PACK_LSB_FIRST | GL_UNPACK_LSB_FIRST => store.lsb_first = value != 0,
            _ => {
                if value < 0 {
                    return Err(GlError::InvalidValue);
                }
                match field {
                    GL_PACK_ROW_LENGTH | GL_UNPACK_ROW_LENGTH => store.row_length = value,
                    GL_PACK_SKIP_PIXELS | GL_UNPACK_SKIP_PIXELS => store.skip_pixels = value,
                    _ => store.skip_rows = value,
                }
            }
        }
        Ok(())
    }

    // ---- current attributes -----------------------------------------------------------

    /// glColor4 and every glColor3 form but glColor3f/glColor3fv: Mesa writes 4 components,
    /// alpha 1 for the 3-component integer and double forms.
    #[inline]
    pub fn color(&mut self, rgba: [f32; 4]) {
        self.store_color(4, rgba);
    }

    /// glColor3f / glColor3fv: 3 components, so alpha follows Mesa's vertex format (it may keep
    /// an earlier glColor4's alpha; see [`crate::state::vertex_attrib`]).
    #[inline]
    pub fn color3(&mut self, rgb: [f32; 3]) {
        self.store_color(3, [rgb[0], rgb[1], rgb[2], 1.0]);
    }

    #[inline]
    fn store_color(&mut self, components: u8, rgba: [f32; 4]) {
        self.immediate
            .color(&mut self.state.current.color, components, rgba);
        if !self.in_begin_end() {
            self.state
                .lighting
                .track_current_color(self.state.current.color);
        }
    }

    /// An attribute call whose value we ignore (texture coordinates, secondary colour, fog
    /// coordinate, edge flag, colour index) with `n` components: only Mesa's vertex format
    /// sees it. A list being compiled with GL_COMPILE records nothing (the value would not
    /// reach a pixel) and leaves immediate mode alone.
    #[inline]
    pub fn attribute_call(&mut self, attribute: crate::state::vertex_attrib::Attribute, n: u8) {
        if self.executes_commands() {
            self.immediate.attribute(attribute, n);
        }
    }

    /// glNormal (all forms).
    #[inline]
    pub fn normal(&mut self, xyz: [f32; 3]) {
        self.immediate.normal();
        self.state.current.normal = xyz;
    }

    /// glRect: a GL_POLYGON of the four corners (the spec's definition).
    pub fn rect(&mut self, x1: f32, y1: f32, x2: f32, y2: f32) -> GlResult {
        self.outside_begin_end()?;
        self.begin_recorded_as(GL_POLYGON, GL_QUADS)?;
        self.vertex(x1, y1, 0.0, 1.0);
        self.vertex(x2, y1, 0.0, 1.0);
        self.vertex(x2, y2, 0.0, 1.0);
        self.vertex(x1, y2, 0.0, 1.0);
        self.end()
    }

    // ---- buffers --------------------------------------------------------------------

    /// glClear.
    pub fn clear(&mut self, mask: GLbitfield) -> GlResult {
        self.outside_begin_end()?;
        self.flush_vertices();
        let known =
            GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
        if mask & !known != 0 {
            return Err(GlError::InvalidValue);
        }
        let fb = self.framebuffer.layout();
        let params = ClearParams {
            color: (mask & GL_COLOR_BUFFER_BIT != 0).then_some(self.state.clear_color),
            depth: (mask & GL_DEPTH_BUFFER_BIT != 0 && fb.depth_bits > 0)
                .then_some(self.state.clear_depth),
            stencil: (mask & GL_STENCIL_BUFFER_BIT != 0 && fb.stencil_bits > 0).then_some((
                self.state.clear_stencil as u8,
                self.state.stencil_writemask as u8,
            )),
            color_mask: self.state.color_mask,
            depth_write: self.state.depth_mask,
            clip_rect: self.state.clip_rect(fb),
        };
        self.framebuffer.clear(&params);
        self.rendered = true;
        Ok(())
    }

    /// glFlush / glFinish: draw what is buffered and run the recorded rasterization; the
    /// OSMesa layer copies to the user's buffer.
    pub fn finish(&mut self) -> GlResult {
        self.outside_begin_end()?;
        self.flush_vertices();
        self.framebuffer.flush();
        Ok(())
    }
}

/// The slot of a glHint target in `State::hints`.
pub fn hint_slot(target: GLenum) -> Option<usize> {
    Some(match target {
        GL_PERSPECTIVE_CORRECTION_HINT => 0,
        GL_POINT_SMOOTH_HINT => 1,
        GL_LINE_SMOOTH_HINT => 2,
        GL_POLYGON_SMOOTH_HINT => 3,
        GL_FOG_HINT => 4,
        GL_PHONG_HINT_WIN => 5,
        _ => return None,
    })
}

fn clamp01_f64(v: f64) -> f64 {
    if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) }
}
