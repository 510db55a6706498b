//! Client vertex arrays (glVertexPointer and friends, glEnable/DisableClientState) and the
//! client attribute stack. Only the description of each array lives here; reading client
//! memory is the C layer's job (`ffi::arrays`), which turns array elements into the same
//! [`Command`](crate::state::display_list::Command)s immediate mode uses, or into one array
//! draw ([`Context::draw_array_vertices`]).

use crate::context::{Context, GlError, GlResult};
use crate::enums::*;
use crate::state::PixelStore;
use crate::types::{GLbitfield, GLenum};

/// GL_MAX_CLIENT_ATTRIB_STACK_DEPTH in Mesa.
pub const MAX_CLIENT_ATTRIB_STACK_DEPTH: usize = 16;

/// One client array: its format and client address (0 = null).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ArrayPointer {
    pub enabled: bool,
    pub size: i32,
    pub type_: GLenum,
    /// As given (0 = tightly packed).
    pub stride: i32,
    pub pointer: usize,
}

impl ArrayPointer {
    const fn new(size: i32, type_: GLenum) -> ArrayPointer {
        ArrayPointer {
            enabled: false,
            size,
            type_,
            stride: 0,
            pointer: 0,
        }
    }

    /// Bytes between consecutive elements.
    pub fn effective_stride(&self) -> usize {
        if self.stride > 0 {
            self.stride as usize
        } else {
            self.size.max(1) as usize * type_size(self.type_)
        }
    }
}

/// Which client array a command names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ArrayKind {
    Vertex,
    Normal,
    Color,
    Index,
    TexCoord,
    EdgeFlag,
}

impl ArrayKind {
    pub fn from_cap(cap: GLenum) -> Option<ArrayKind> {
        Some(match cap {
            GL_VERTEX_ARRAY => ArrayKind::Vertex,
            GL_NORMAL_ARRAY => ArrayKind::Normal,
            GL_COLOR_ARRAY => ArrayKind::Color,
            GL_INDEX_ARRAY => ArrayKind::Index,
            GL_TEXTURE_COORD_ARRAY => ArrayKind::TexCoord,
            GL_EDGE_FLAG_ARRAY => ArrayKind::EdgeFlag,
            _ => return None,
        })
    }
}

/// All client arrays.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ClientArrays {
    pub vertex: ArrayPointer,
    pub normal: ArrayPointer,
    pub color: ArrayPointer,
    pub index: ArrayPointer,
    pub texcoord: ArrayPointer,
    pub edge_flag: ArrayPointer,
}

impl Default for ClientArrays {
    fn default() -> ClientArrays {
        ClientArrays {
            vertex: ArrayPointer::new(4, GL_FLOAT),
            normal: ArrayPointer::new(3, GL_FLOAT),
            color: ArrayPointer::new(4, GL_FLOAT),
            index: ArrayPointer::new(1, GL_FLOAT),
            texcoord: ArrayPointer::new(4, GL_FLOAT),
            edge_flag: ArrayPointer::new(1, GL_UNSIGNED_BYTE),
        }
    }
}

impl ClientArrays {
    pub fn get(&self, kind: ArrayKind) -> &ArrayPointer {
        match kind {
            ArrayKind::Vertex => &self.vertex,
            ArrayKind::Normal => &self.normal,
            ArrayKind::Color => &self.color,
            ArrayKind::Index => &self.index,
            ArrayKind::TexCoord => &self.texcoord,
            ArrayKind::EdgeFlag => &self.edge_flag,
        }
    }

    pub fn get_mut(&mut self, kind: ArrayKind) -> &mut ArrayPointer {
        match kind {
            ArrayKind::Vertex => &mut self.vertex,
            ArrayKind::Normal => &mut self.normal,
            ArrayKind::Color => &mut self.color,
            ArrayKind::Index => &mut self.index,
            ArrayKind::TexCoord => &mut self.texcoord,
            ArrayKind::EdgeFlag => &mut self.edge_flag,
        }
    }
}

/// One glPushClientAttrib entry: everything, restored by the mask's groups.
#[derive(Clone, Copy, Debug)]
pub struct ClientAttribEntry {
    mask: GLbitfield,
    arrays: ClientArrays,
    pack: PixelStore,
    unpack: PixelStore,
}

/// Bytes of one component of `type_` (GL_2/3/4_BYTES count as their size).
pub fn type_size(type_: GLenum) -> usize {
    match type_ {
        GL_BYTE | GL_UNSIGNED_BYTE => 1,
        GL_SHORT | GL_UNSIGNED_SHORT | GL_2_BYTES => 2,
        GL_3_BYTES => 3,
        GL_INT | GL_UNSIGNED_INT | GL_FLOAT | GL_4_BYTES => 4,
        GL_DOUBLE => 8,
        _ => 1,
    }
}

impl Context {
    /// gl{Vertex,Normal,Color,TexCoord,EdgeFlag,Index}Pointer, validated as Mesa does:
    /// stride (GL_INVALID_VALUE), then type (GL_INVALID_ENUM), then size (GL_INVALID_VALUE).
    pub fn array_pointer(
        &mut self,
        kind: ArrayKind,
        size: i32,
        type_: GLenum,
        stride: i32,
        pointer: usize,
    ) -> GlResult {
        self.outside_begin_end()?;
        if stride < 0 {
            return Err(GlError::InvalidValue);
        }
        let (types, sizes): (&[GLenum], &[i32]) = match kind {
            ArrayKind::Vertex => (&[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE], &[2, 3, 4]),
            ArrayKind::Normal => (&[GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE], &[3]),
            ArrayKind::Color => (
                &[
                    GL_BYTE,
                    GL_UNSIGNED_BYTE,
                    GL_SHORT,
                    GL_UNSIGNED_SHORT,
                    GL_INT,
                    GL_UNSIGNED_INT,
                    GL_FLOAT,
                    GL_DOUBLE,
                ],
                &[3, 4],
            ),
            ArrayKind::Index => (
                &[GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE],
                &[1],
            ),
            ArrayKind::TexCoord => (&[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE], &[1, 2, 3, 4]),
            ArrayKind::EdgeFlag => (&[GL_UNSIGNED_BYTE], &[1]),
        };
        if !types.contains(&type_) {
            return Err(GlError::InvalidEnum);
        }
        if !sizes.contains(&size) {
            return Err(GlError::InvalidValue);
        }
        let array = self.arrays.get_mut(kind);
        array.size = size;
        array.type_ = type_;
        array.stride = stride;
        array.pointer = pointer;
        Ok(())
    }

    /// glEnableClientState / glDisableClientState.
    pub fn set_client_state(&mut self, cap: GLenum, on: bool) -> GlResult {
        let kind = ArrayKind::from_cap(cap).ok_or(GlError::InvalidEnum)?;
        self.arrays.get_mut(kind).enabled = on;
        Ok(())
    }

    /// glIsEnabled of a client array; None if `cap` is not one.
    pub fn client_state(&self, cap: GLenum) -> Option<bool> {
        ArrayKind::from_cap(cap).map(|k| self.arrays.get(k).enabled)
    }

    /// glPushClientAttrib.
    pub fn push_client_attrib(&mut self, mask: GLbitfield) -> GlResult {
        if self.client_attrib_stack.len() >= MAX_CLIENT_ATTRIB_STACK_DEPTH {
            return Err(GlError::StackOverflow);
        }
        self.client_attrib_stack.push(ClientAttribEntry {
            mask,
            arrays: self.arrays,
            pack: self.state.pack,
            unpack: self.state.unpack,
        });
        Ok(())
    }

    /// glPopClientAttrib.
    pub fn pop_client_attrib(&mut self) -> GlResult {
        let entry = self
            .client_attrib_stack
            .pop()
            .ok_or(GlError::StackUnderflow)?;
        if entry.mask & GL_CLIENT_PIXEL_STORE_BIT != 0 {
            self.state.pack = entry.pack;
            self.state.unpack = entry.unpack;
        }
        if entry.mask & GL_CLIENT_VERTEX_ARRAY_BIT != 0 {
            self.arrays = entry.arrays;
        }
        Ok(())
    }

    /// glGet of client-array state; None for other pnames.
    pub fn array_value(&self, pname: GLenum) -> Option<Vec<i64>> {
        let a = &self.arrays;
        let one = |v: i64| Some(vec![v]);
        match pname {
            GL_VERTEX_ARRAY_SIZE => one(a.vertex.size as i64),
            GL_VERTEX_ARRAY_TYPE => one(a.vertex.type_ as i64),
            GL_VERTEX_ARRAY_STRIDE => one(a.vertex.stride as i64),
            GL_NORMAL_ARRAY_TYPE => one(a.normal.type_ as i64),
            GL_NORMAL_ARRAY_STRIDE => one(a.normal.stride as i64),
            GL_COLOR_ARRAY_SIZE => one(a.color.size as i64),
            GL_COLOR_ARRAY_TYPE => one(a.color.type_ as i64),
            GL_COLOR_ARRAY_STRIDE => one(a.color.stride as i64),
            GL_INDEX_ARRAY_TYPE => one(a.index.type_ as i64),
            GL_INDEX_ARRAY_STRIDE => one(a.index.stride as i64),
            GL_TEXTURE_COORD_ARRAY_SIZE => one(a.texcoord.size as i64),
            GL_TEXTURE_COORD_ARRAY_TYPE => one(a.texcoord.type_ as i64),
            GL_TEXTURE_COORD_ARRAY_STRIDE => one(a.texcoord.stride as i64),
            GL_EDGE_FLAG_ARRAY_STRIDE => one(a.edge_flag.stride as i64),
            GL_CLIENT_ATTRIB_STACK_DEPTH => one(self.client_attrib_stack.len() as i64),
            GL_MAX_CLIENT_ATTRIB_STACK_DEPTH => one(MAX_CLIENT_ATTRIB_STACK_DEPTH as i64),
            GL_ATTRIB_STACK_DEPTH => one(self.attrib_stack.len() as i64),
            GL_MAX_ATTRIB_STACK_DEPTH => {
                one(crate::state::attrib_stack::MAX_ATTRIB_STACK_DEPTH as i64)
            }
            _ => {
                let on = self.client_state(pname)?;
                one(i64::from(on))
            }
        }
    }

    /// glGetPointerv's address for `pname`.
    pub fn array_pointer_value(&self, pname: GLenum) -> GlResult<usize> {
        let a = &self.arrays;
        Ok(match pname {
            GL_VERTEX_ARRAY_POINTER => a.vertex.pointer,
            GL_NORMAL_ARRAY_POINTER => a.normal.pointer,
            GL_COLOR_ARRAY_POINTER => a.color.pointer,
            GL_INDEX_ARRAY_POINTER => a.index.pointer,
            GL_TEXTURE_COORD_ARRAY_POINTER => a.texcoord.pointer,
            GL_EDGE_FLAG_ARRAY_POINTER => a.edge_flag.pointer,
            _ => return Err(GlError::InvalidEnum),
        })
    }
}
