//! glGet*: every value of the state we hold, typed so that glGetBooleanv, glGetIntegerv,
//! glGetFloatv and glGetDoublev convert it as the spec says (§6.1.2).

use crate::context::{Context, GlError, GlResult};
use crate::enums::*;
use crate::raster::DepthFunc;
use crate::state::commands::{MAX_VIEWPORT_DIMS, hint_slot};
use crate::state::lighting::ValueKind;
use crate::state::matrix::{self, MatrixMode};
use crate::types::GLenum;

/// How a state value converts between the four glGet types.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GetKind {
    /// Booleans: 0 or 1.
    Bool,
    /// Integers and enums: converted to float exactly.
    Int,
    /// Plain floats: glGetIntegerv rounds to nearest.
    Float,
    /// Colours and normals: glGetIntegerv maps [-1, 1] linearly onto the integer range.
    Normalized,
}

/// A state value of up to 16 components.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GetValue {
    pub kind: GetKind,
    pub values: [f64; 16],
    pub count: usize,
}

impl GetValue {
    pub fn new(kind: GetKind, values: &[f64]) -> GetValue {
        let mut all = [0.0; 16];
        all[..values.len()].copy_from_slice(values);
        GetValue {
            kind,
            values: all,
            count: values.len(),
        }
    }

    pub fn ints(values: &[i64]) -> GetValue {
        let converted: Vec<f64> = values.iter().map(|&v| v as f64).collect();
        GetValue::new(GetKind::Int, &converted)
    }

    pub fn int(value: i64) -> GetValue {
        GetValue::ints(&[value])
    }

    pub fn bools(values: &[bool]) -> GetValue {
        let converted: Vec<f64> = values.iter().map(|&v| if v { 1.0 } else { 0.0 }).collect();
        GetValue::new(GetKind::Bool, &converted)
    }

    pub fn floats(values: &[f64]) -> GetValue {
        GetValue::new(GetKind::Float, values)
    }

    pub fn normalized(values: &[f64]) -> GetValue {
        GetValue::new(GetKind::Normalized, values)
    }

    pub fn as_slice(&self) -> &[f64] {
        &self.values[..self.count]
    }

    pub fn to_booleans(&self) -> Vec<u8> {
        self.as_slice()
            .iter()
            .map(|&v| u8::from(v != 0.0))
            .collect()
    }

    pub fn to_integers(&self) -> Vec<i32> {
        self.as_slice()
            .iter()
            .map(|&v| match self.kind {
                GetKind::Normalized => normalized_to_int(v),
                _ => float_to_int(v),
            })
            .collect()
    }

    pub fn to_floats(&self) -> Vec<f32> {
        self.as_slice().iter().map(|&v| v as f32).collect()
    }

    pub fn to_doubles(&self) -> Vec<f64> {
        self.as_slice().to_vec()
    }
}

/// Round to the nearest integer, saturating (NaN gives 0).
pub fn float_to_int(v: f64) -> i32 {
    if v.is_nan() {
        0
    } else {
        v.round().clamp(i32::MIN as f64, i32::MAX as f64) as i32
    }
}

/// A colour or normal component mapped onto the integer range, as Mesa's FLOAT_TO_INT
/// does it (truncating 2147483647·v; saturating, NaN gives 0).
pub fn normalized_to_int(v: f64) -> i32 {
    (2147483647.0 * v) as i32
}

fn matrix_values(m: &glam::Mat4, transpose: bool) -> GetValue {
    let m = if transpose { m.transpose() } else { *m };
    let values: Vec<f64> = m.to_cols_array().iter().map(|&v| f64::from(v)).collect();
    GetValue::floats(&values)
}

fn depth_func_enum(func: DepthFunc) -> GLenum {
    match func {
        DepthFunc::Never => GL_NEVER,
        DepthFunc::Less => GL_LESS,
        DepthFunc::Equal => GL_EQUAL,
        DepthFunc::LessEqual => GL_LEQUAL,
        DepthFunc::Greater => GL_GREATER,
        DepthFunc::NotEqual => GL_NOTEQUAL,
        DepthFunc::GreaterEqual => GL_GEQUAL,
        DepthFunc::Always => GL_ALWAYS,
    }
}

impl Context {
    /// The value of `pname` for glGet*, or GL_INVALID_ENUM.
    pub fn get(&self, pname: GLenum) -> GlResult<GetValue> {
        self.outside_begin_end()?;
        if let Some(value) = self.state.lighting.get_lighting_value(pname) {
            let kind = match value.kind {
                ValueKind::Color => GetKind::Normalized,
                ValueKind::Boolean => GetKind::Bool,
                ValueKind::Enum | ValueKind::Integer => GetKind::Int,
            };
            return Ok(GetValue::new(kind, &value.values[..value.len]));
        }
        if let Some(value) = self.get_fragment(pname) {
            return Ok(value);
        }
        let s = &self.state;
        // (The layout, not the pixels: a query does not wait for the draw thread.)
        let fb = self.framebuffer.layout();
        let m = &s.matrices;
        let int = |v: i64| Ok(GetValue::int(v));
        match pname {
            GL_CURRENT_COLOR => Ok(GetValue::normalized(&s.current.color.map(f64::from))),
            GL_CURRENT_NORMAL => Ok(GetValue::normalized(&s.current.normal.map(f64::from))),
            GL_MODELVIEW_MATRIX => Ok(matrix_values(m.modelview.top(), false)),
            GL_PROJECTION_MATRIX => Ok(matrix_values(m.projection.top(), false)),
            GL_TEXTURE_MATRIX => Ok(matrix_values(m.texture.top(), false)),
            GL_COLOR_MATRIX => Ok(matrix_values(m.color.top(), false)),
            GL_TRANSPOSE_MODELVIEW_MATRIX => Ok(matrix_values(m.modelview.top(), true)),
            GL_TRANSPOSE_PROJECTION_MATRIX => Ok(matrix_values(m.projection.top(), true)),
            GL_TRANSPOSE_TEXTURE_MATRIX => Ok(matrix_values(m.texture.top(), true)),
            GL_TRANSPOSE_COLOR_MATRIX => Ok(matrix_values(m.color.top(), true)),
            GL_MATRIX_MODE => int(match m.mode {
                MatrixMode::Modelview => GL_MODELVIEW,
                MatrixMode::Projection => GL_PROJECTION,
                MatrixMode::Texture => GL_TEXTURE,
                MatrixMode::Color => GL_COLOR,
            } as i64),
            GL_MODELVIEW_STACK_DEPTH => int(m.modelview.depth() as i64),
            GL_PROJECTION_STACK_DEPTH => int(m.projection.depth() as i64),
            GL_TEXTURE_STACK_DEPTH => int(m.texture.depth() as i64),
            GL_COLOR_MATRIX_STACK_DEPTH => int(m.color.depth() as i64),
            GL_MAX_MODELVIEW_STACK_DEPTH => int(matrix::MAX_MODELVIEW_STACK_DEPTH as i64),
            GL_MAX_PROJECTION_STACK_DEPTH => int(matrix::MAX_PROJECTION_STACK_DEPTH as i64),
            GL_MAX_TEXTURE_STACK_DEPTH => int(matrix::MAX_TEXTURE_STACK_DEPTH as i64),
            GL_MAX_COLOR_MATRIX_STACK_DEPTH => int(matrix::MAX_COLOR_STACK_DEPTH as i64),
            GL_VIEWPORT => {
                let v = s.viewport;
                Ok(GetValue::ints(&[
                    v.x as i64,
                    v.y as i64,
                    v.width as i64,
                    v.height as i64,
                ]))
            }
            GL_MAX_VIEWPORT_DIMS => Ok(GetValue::ints(&[MAX_VIEWPORT_DIMS as i64; 2])),
            GL_DEPTH_RANGE => Ok(GetValue::normalized(&s.depth_range)),
            GL_COLOR_CLEAR_VALUE => Ok(GetValue::normalized(&s.clear_color.map(f64::from))),
            GL_DEPTH_CLEAR_VALUE => Ok(GetValue::normalized(&[s.clear_depth])),
            GL_STENCIL_CLEAR_VALUE => int(s.clear_stencil as i64),
            GL_DEPTH_FUNC => int(depth_func_enum(s.depth_func) as i64),
            GL_DEPTH_WRITEMASK => Ok(GetValue::bools(&[s.depth_mask])),
            GL_COLOR_WRITEMASK => Ok(GetValue::bools(&s.color_mask)),
            GL_STENCIL_WRITEMASK => int(s.stencil_writemask as i64),
            GL_SCISSOR_BOX => Ok(GetValue::ints(&s.scissor.map(i64::from))),
            GL_CULL_FACE_MODE => int(s.cull_face_mode as i64),
            GL_FRONT_FACE => int(s.front_face as i64),
            GL_POLYGON_MODE => Ok(GetValue::ints(&s.polygon_mode.map(i64::from))),
            GL_SHADE_MODEL => int(s.shade_model as i64),
            GL_DRAW_BUFFER => int(s.draw_buffer as i64),
            GL_READ_BUFFER => int(s.read_buffer as i64),
            GL_LINE_WIDTH => Ok(GetValue::floats(&[f64::from(s.line_width)])),
            GL_POINT_SIZE => Ok(GetValue::floats(&[f64::from(s.point_size)])),
            // llvmpipe's limits (255 for both; granularity 0.1 for smooth lines and points).
            GL_LINE_WIDTH_RANGE | GL_POINT_SIZE_RANGE => Ok(GetValue::floats(&[1.0, 255.0])),
            GL_ALIASED_LINE_WIDTH_RANGE | GL_ALIASED_POINT_SIZE_RANGE => {
                Ok(GetValue::floats(&[1.0, 255.0]))
            }
            GL_LINE_WIDTH_GRANULARITY | GL_POINT_SIZE_GRANULARITY => Ok(GetValue::floats(&[0.1])),
            GL_SUBPIXEL_BITS => int(8),
            GL_RED_BITS | GL_GREEN_BITS | GL_BLUE_BITS | GL_ALPHA_BITS => int(8),
            GL_DEPTH_BITS => int(fb.depth_bits as i64),
            GL_STENCIL_BITS => int(fb.stencil_bits as i64),
            GL_ACCUM_RED_BITS | GL_ACCUM_GREEN_BITS | GL_ACCUM_BLUE_BITS | GL_ACCUM_ALPHA_BITS => {
                int(0)
            }
            GL_INDEX_BITS | GL_AUX_BUFFERS => int(0),
            GL_RGBA_MODE => Ok(GetValue::bools(&[true])),
            GL_INDEX_MODE | GL_DOUBLEBUFFER | GL_STEREO => Ok(GetValue::bools(&[false])),
            GL_PACK_ALIGNMENT => int(s.pack.alignment as i64),
            GL_PACK_ROW_LENGTH => int(s.pack.row_length as i64),
            GL_PACK_SKIP_PIXELS => int(s.pack.skip_pixels as i64),
            GL_PACK_SKIP_ROWS => int(s.pack.skip_rows as i64),
            GL_PACK_SWAP_BYTES => Ok(GetValue::bools(&[s.pack.swap_bytes])),
            GL_PACK_LSB_FIRST => Ok(GetValue::bools(&[s.pack.lsb_first])),
            GL_UNPACK_ALIGNMENT => int(s.unpack.alignment as i64),
            GL_UNPACK_ROW_LENGTH => int(s.unpack.row_length as i64),
            GL_UNPACK_SKIP_PIXELS => int(s.unpack.skip_pixels as i64),
            GL_UNPACK_SKIP_ROWS => int(s.unpack.skip_rows as i64),
            GL_UNPACK_SWAP_BYTES => Ok(GetValue::bools(&[s.unpack.swap_bytes])),
            GL_UNPACK_LSB_FIRST => Ok(GetValue::bools(&[s.unpack.lsb_first])),
            _ => {
                if let Some(slot) = hint_slot(pname) {
                    return int(s.hints[slot] as i64);
                }
                // Every enable is also a boolean state value.
                match self.is_enabled(pname) {
                    Ok(on) => Ok(GetValue::bools(&[on])),
                    Err(_) => Err(GlError::InvalidEnum),
                }
            }
        }
    }
}
