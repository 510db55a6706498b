//! glPushAttrib / glPopAttrib. A push saves a clone of the whole [`State`] with the mask; a
//! pop copies back the fields of each group in the mask. Whole sub-structs are copied where
//! a group owns one (lighting, hints, ...), so fields added to them later are covered; when
//! you add state to [`State`], add it to its group in [`restore_group`] (GL 1.5 table 6.x
//! names the group of every value).

use crate::context::{Context, GlError, GlResult};
use crate::enums::*;
use crate::state::State;
use crate::types::GLbitfield;

/// GL_MAX_ATTRIB_STACK_DEPTH in Mesa.
pub const MAX_ATTRIB_STACK_DEPTH: usize = 16;

/// One glPushAttrib entry.
#[derive(Clone, Debug)]
pub struct AttribEntry {
    mask: GLbitfield,
    state: Box<State>,
    list_base: u32,
}

/// Copy the values of attribute group `bit` from `saved` into `state`.
fn restore_group(bit: GLbitfield, state: &mut State, saved: &State) {
    let (caps, old) = (&mut state.caps, &saved.caps);
    match bit {
        GL_CURRENT_BIT => state.current = saved.current,
        GL_POINT_BIT => {
            state.point_size = saved.point_size;
            caps.point_smooth = old.point_smooth;
            state.hints[1] = saved.hints[1];
        }
        GL_LINE_BIT => {
            state.line_width = saved.line_width;
            caps.line_smooth = old.line_smooth;
            caps.line_stipple = old.line_stipple;
            state.fragment.line_stipple_factor = saved.fragment.line_stipple_factor;
            state.fragment.line_stipple_pattern = saved.fragment.line_stipple_pattern;
        }
        GL_POLYGON_BIT => {
            state.cull_face_mode = saved.cull_face_mode;
            state.front_face = saved.front_face;
            state.polygon_mode = saved.polygon_mode;
            caps.cull_face = old.cull_face;
            caps.polygon_smooth = old.polygon_smooth;
            caps.polygon_stipple = old.polygon_stipple;
            caps.polygon_offset_fill = old.polygon_offset_fill;
            caps.polygon_offset_line = old.polygon_offset_line;
            caps.polygon_offset_point = old.polygon_offset_point;
            state.fragment.offset_factor = saved.fragment.offset_factor;
            state.fragment.offset_units = saved.fragment.offset_units;
        }
        GL_POLYGON_STIPPLE_BIT => {
            state.fragment.polygon_stipple = saved.fragment.polygon_stipple;
        }
        GL_LIGHTING_BIT => {
            // GL_NORMALIZE and GL_RESCALE_NORMAL belong to the transform group.
            let (normalize, rescale) = (state.lighting.normalize, state.lighting.rescale_normal);
            state.lighting = saved.lighting.clone();
            state.lighting.normalize = normalize;
            state.lighting.rescale_normal = rescale;
            state.shade_model = saved.shade_model;
        }
        GL_FOG_BIT => {
            caps.fog = old.fog;
            state.fragment.fog = saved.fragment.fog;
        }
        GL_DEPTH_BUFFER_BIT => {
            caps.depth_test = old.depth_test;
            state.depth_func = saved.depth_func;
            state.depth_mask = saved.depth_mask;
            state.clear_depth = saved.clear_depth;
        }
        GL_STENCIL_BUFFER_BIT => {
            caps.stencil_test = old.stencil_test;
            state.clear_stencil = saved.clear_stencil;
            state.stencil_writemask = saved.stencil_writemask;
            state.fragment.stencil = saved.fragment.stencil;
        }
        GL_VIEWPORT_BIT => {
            state.viewport = saved.viewport;
            state.depth_range = saved.depth_range;
        }
        GL_TRANSFORM_BIT => {
            state.matrices.mode = saved.matrices.mode;
            state.lighting.normalize = saved.lighting.normalize;
            state.lighting.rescale_normal = saved.lighting.rescale_normal;
            // The eye-space planes as saved (not transformed again), and their enables.
            state.fragment.clip_planes = saved.fragment.clip_planes;
            state.fragment.clip_enabled = saved.fragment.clip_enabled;
        }
        GL_ENABLE_BIT => {
            // Every enable: the caps and lighting's.
            state.caps = saved.caps;
            let (l, s) = (&mut state.lighting, &saved.lighting);
            l.enabled = s.enabled;
            l.normalize = s.normalize;
            l.rescale_normal = s.rescale_normal;
            l.color_material.enabled = s.color_material.enabled;
            for (light, old) in l.lights.iter_mut().zip(&s.lights) {
                light.enabled = old.enabled;
            }
            state.fragment.clip_enabled = saved.fragment.clip_enabled;
        }
        GL_COLOR_BUFFER_BIT => {
            caps.alpha_test = old.alpha_test;
            caps.blend = old.blend;
            caps.dither = old.dither;
            caps.color_logic_op = old.color_logic_op;
            state.color_mask = saved.color_mask;
            state.clear_color = saved.clear_color;
            let (f, old) = (&mut state.fragment, &saved.fragment);
            f.alpha_func = old.alpha_func;
            f.alpha_ref = old.alpha_ref;
            f.blend = old.blend;
            f.logic_op = old.logic_op;
            state.draw_buffer = saved.draw_buffer;
        }
        GL_PIXEL_MODE_BIT => state.read_buffer = saved.read_buffer,
        GL_HINT_BIT => state.hints = saved.hints,
        GL_SCISSOR_BIT => {
            caps.scissor_test = old.scissor_test;
            state.scissor = saved.scissor;
        }
        GL_TEXTURE_BIT => {
            caps.texture_1d = old.texture_1d;
            caps.texture_2d = old.texture_2d;
        }
        _ => {}
    }
}

/// The groups in the order Mesa restores them (later ones win where groups overlap, as the
/// enable bits do).
const GROUPS: [GLbitfield; 20] = [
    GL_ACCUM_BUFFER_BIT,
    GL_COLOR_BUFFER_BIT,
    GL_CURRENT_BIT,
    GL_DEPTH_BUFFER_BIT,
    GL_ENABLE_BIT,
    GL_EVAL_BIT,
    GL_FOG_BIT,
    GL_HINT_BIT,
    GL_LIGHTING_BIT,
    GL_LINE_BIT,
    GL_LIST_BIT,
    GL_PIXEL_MODE_BIT,
    GL_POINT_BIT,
    GL_POLYGON_BIT,
    GL_POLYGON_STIPPLE_BIT,
    GL_SCISSOR_BIT,
    GL_STENCIL_BUFFER_BIT,
    GL_TEXTURE_BIT,
    GL_TRANSFORM_BIT,
    GL_VIEWPORT_BIT,
];

impl Context {
    /// glPushAttrib.
    pub fn push_attrib(&mut self, mask: GLbitfield) -> GlResult {
        self.outside_begin_end()?;
        if self.attrib_stack.len() >= MAX_ATTRIB_STACK_DEPTH {
            return Err(GlError::StackOverflow);
        }
        if mask & GL_CURRENT_BIT != 0 {
            // Mesa brings the current attributes up to date before saving them.
            self.immediate.flush_current();
        }
        self.attrib_stack.push(AttribEntry {
            mask,
            state: Box::new(self.state.clone()),
            list_base: self.lists.base,
        });
        Ok(())
    }

    /// glPopAttrib.
    pub fn pop_attrib(&mut self) -> GlResult {
        self.outside_begin_end()?;
        let entry = self.attrib_stack.pop().ok_or(GlError::StackUnderflow)?;
        // Mesa draws buffered vertices before restoring anything.
        self.flush_vertices();
        for bit in GROUPS {
            if entry.mask & bit != 0 {
                restore_group(bit, &mut self.state, &entry.state);
            }
        }
        if entry.mask & GL_LIST_BIT != 0 {
            self.lists.base = entry.list_base;
        }
        Ok(())
    }
}
