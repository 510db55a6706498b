//! Vertex-array entry points: the gl*Pointer calls, glEnable/DisableClientState,
//! glArrayElement, glDrawArrays, glDrawElements, glDrawRangeElements, glMultiDraw*,
//! glInterleavedArrays, glGetPointerv, glPush/PopClientAttrib. Client memory is read here:
//! a pointer's extent cannot be checked (GL's contract), but a null array with elements to
//! read is GL_INVALID_OPERATION and never dereferenced.
#![allow(non_snake_case)]

use super::{convert, with_context, write_params};
use crate::context::{Context, GlError, GlResult};
use crate::enums::*;
use crate::pipeline::{ObjVertex, Primitive};
use crate::state::arrays::{ArrayKind, ArrayPointer};
use crate::state::display_list::Command;
use crate::types::*;

/// Component `c` of element `i` of `array`, converted to float (`normalized`: the unsigned
/// and signed normalisations of colours and normals).
///
/// # Safety
/// The array's pointer must be non-null and address element `i` (GL's contract).
unsafe fn component(array: &ArrayPointer, i: usize, c: usize, normalized: bool) -> f32 {
    let size = crate::state::arrays::type_size(array.type_);
    let at = (array.pointer as *const u8).wrapping_add(i * array.effective_stride() + c * size);
    // SAFETY: the caller guarantees the element is readable.
    unsafe {
        match array.type_ {
            GL_BYTE => {
                let v = at.cast::<i8>().read();
                if normalized {
                    convert::byte_to_float(v)
                } else {
                    v as f32
                }
            }
            GL_UNSIGNED_BYTE => {
                let v = at.read();
                if normalized {
                    convert::ubyte_to_float(v)
                } else {
                    v as f32
                }
            }
            GL_SHORT => {
                let v = at.cast::<i16>().read_unaligned();
                if normalized {
                    convert::short_to_float(v)
                } else {
                    v as f32
                }
            }
            GL_UNSIGNED_SHORT => {
                let v = at.cast::<u16>().read_unaligned();
                if normalized {
                    convert::ushort_to_float(v)
                } else {
                    v as f32
                }
            }
            GL_INT => {
                let v = at.cast::<i32>().read_unaligned();
                if normalized {
                    convert::int_to_float(v)
                } else {
                    v as f32
                }
            }
            GL_UNSIGNED_INT => {
                let v = at.cast::<u32>().read_unaligned();
                if normalized {
                    convert::uint_to_float(v)
                } else {
                    v as f32
                }
            }
            GL_DOUBLE => at.cast::<f64>().read_unaligned() as f32,
            _ => at.cast::<f32>().read_unaligned(),
        }
    }
}

/// Up to four components of element `i`, the rest from `default`.
///
/// # Safety
/// As [`component`].
unsafe fn element(array: &ArrayPointer, i: usize, normalized: bool, default: [f32; 4]) -> [f32; 4] {
    let mut out = default;
    for (c, value) in out
        .iter_mut()
        .enumerate()
        .take(array.size.clamp(1, 4) as usize)
    {
        // SAFETY: as the caller guarantees.
        *value = unsafe { component(array, i, c, normalized) };
    }
    out
}

/// The enabled arrays a draw reads must not be null.
fn check_arrays(ctx: &Context) -> GlResult {
    let a = &ctx.arrays;
    for array in [&a.vertex, &a.normal, &a.color] {
        if array.enabled && array.pointer == 0 {
            return Err(GlError::InvalidOperation);
        }
    }
    Ok(())
}

/// The commands of glArrayElement(i): normal, colour, then the vertex (which latches them).
///
/// # Safety
/// The enabled arrays must be non-null and address element `i`.
unsafe fn element_commands(ctx: &Context, i: usize, out: &mut Vec<Command>) {
    let a = &ctx.arrays;
    // SAFETY (all three): the caller guarantees the elements are readable.
    if a.normal.enabled {
        let n = unsafe { element(&a.normal, i, true, [0.0; 4]) };
        out.push(Command::Normal([n[0], n[1], n[2]]));
    }
    if a.color.enabled {
        let c = unsafe { element(&a.color, i, true, [0.0, 0.0, 0.0, 1.0]) };
        // Mesa's array element calls glColor3fv for 3 floats (its only 3-component form).
        out.push(if a.color.size == 3 && a.color.type_ == GL_FLOAT {
            Command::Color3([c[0], c[1], c[2]])
        } else {
            Command::Color4(c)
        });
    }
    if a.vertex.enabled {
        out.push(Command::Vertex(unsafe {
            element(&a.vertex, i, false, [0.0, 0.0, 0.0, 1.0])
        }));
    }
}

/// One array prepared for reading many elements: [`element`]'s reads with the stride and the
/// float case resolved once per draw.
struct ArrayReader {
    array: ArrayPointer,
    stride: usize,
    size: usize,
    normalized: bool,
    default: [f32; 4],
}

impl ArrayReader {
    fn new(array: &ArrayPointer, normalized: bool, default: [f32; 4]) -> ArrayReader {
        ArrayReader {
            array: *array,
            stride: array.effective_stride(),
            size: array.size.clamp(1, 4) as usize,
            normalized,
            default,
        }
    }

    /// Element `i`, the components the array lacks from the default.
    ///
    /// # Safety
    /// As [`element`].
    #[inline(always)]
    unsafe fn read(&self, i: usize) -> [f32; 4] {
        if self.array.type_ != GL_FLOAT {
            // SAFETY: as the caller guarantees.
            return unsafe { element(&self.array, i, self.normalized, self.default) };
        }
        let at = (self.array.pointer as *const u8)
            .wrapping_add(i * self.stride)
            .cast::<f32>();
        let mut out = self.default;
        // Four fixed steps rather than a loop of `size`: unrolled, one predictable branch each.
        for (c, value) in out.iter_mut().enumerate() {
            if c < self.size {
                // SAFETY: as the caller guarantees.
                *value = unsafe { at.wrapping_add(c).read_unaligned() };
            }
        }
        out
    }

    /// Element `i` of a GL_FLOAT array of `N` components, the rest from the default.
    ///
    /// # Safety
    /// As [`element`]; the array holds floats of size `N`.
    #[inline(always)]
    unsafe fn read_floats<const N: usize>(&self, i: usize) -> [f32; 4] {
        let at = (self.array.pointer as *const u8).wrapping_add(i * self.stride);
        // SAFETY: as the caller guarantees.
        let read = unsafe { at.cast::<[f32; N]>().read_unaligned() };
        let mut out = self.default;
        out[..N].copy_from_slice(&read);
        out
    }

    /// Element `i` of every index of `indices` into `set`, with the array's type and size
    /// decided once for the whole run rather than per element.
    ///
    /// # Safety
    /// As [`element`], for every index.
    unsafe fn read_all<I: Iterator<Item = usize>>(
        &self,
        indices: I,
        mut set: impl FnMut(usize, [f32; 4]),
    ) {
        // SAFETY (all arms): as the caller guarantees.
        let size = if self.array.type_ == GL_FLOAT {
            self.size
        } else {
            0
        };
        match size {
            2 => indices
                .enumerate()
                .for_each(|(k, i)| set(k, unsafe { self.read_floats::<2>(i) })),
            3 => indices
                .enumerate()
                .for_each(|(k, i)| set(k, unsafe { self.read_floats::<3>(i) })),
            4 => indices
                .enumerate()
                .for_each(|(k, i)| set(k, unsafe { self.read_floats::<4>(i) })),
            _ => indices
                .enumerate()
                .for_each(|(k, i)| set(k, unsafe { self.read(i) })),
        }
    }
}

/// The vertices of an array draw: the enabled arrays' elements, the current values for the
/// disabled ones.
struct VertexReader {
    position: ArrayReader,
    color: Option<ArrayReader>,
    normal: Option<ArrayReader>,
    current_color: [f32; 4],
    current_normal: [f32; 3],
}

impl VertexReader {
    fn new(ctx: &Context) -> VertexReader {
        let a = &ctx.arrays;
        VertexReader {
            position: ArrayReader::new(&a.vertex, false, [0.0, 0.0, 0.0, 1.0]),
            color: a
                .color
                .enabled
                .then(|| ArrayReader::new(&a.color, true, [0.0, 0.0, 0.0, 1.0])),
            normal: a
                .normal
                .enabled
                .then(|| ArrayReader::new(&a.normal, true, [0.0; 4])),
            current_color: ctx.state.current.color,
            current_normal: ctx.state.current.normal,
        }
    }

    /// The vertices of `indices` into `out` (emptied first): one pass per enabled array
    /// (measured: a third of the instructions of reading each vertex whole, for 200 000
    /// points of one glDrawArrays).
    ///
    /// # Safety
    /// As [`element_commands`], for every index.
    unsafe fn fill(&self, indices: impl Iterator<Item = usize> + Clone, out: &mut Vec<ObjVertex>) {
        let unset = ObjVertex {
            position: self.position.default,
            color: self.current_color,
            normal: self.current_normal,
        };
        out.clear();
        out.resize(indices.clone().count(), unset);
        // SAFETY (all three): the caller guarantees the elements are readable.
        unsafe {
            self.position
                .read_all(indices.clone(), |k, position| out[k].position = position);
            if let Some(color) = &self.color {
                color.read_all(indices.clone(), |k, color| out[k].color = color);
            }
            if let Some(normal) = &self.normal {
                normal.read_all(indices, |k, n| out[k].normal = [n[0], n[1], n[2]]);
            }
        }
    }
}

/// One array draw of the elements `indices` yields. In a display list the elements are
/// dereferenced into glBegin/glArrayElement/glEnd, as Mesa compiles them; in
/// GL_COMPILE_AND_EXECUTE they also run as an array draw.
///
/// # Safety
/// The enabled arrays must address every element `indices` yields.
unsafe fn draw(
    ctx: &mut Context,
    mode: GLenum,
    indices: impl Iterator<Item = usize> + Clone,
    indexed: bool,
) -> GlResult {
    ctx.outside_begin_end()?;
    Primitive::from_gl(mode).ok_or(GlError::InvalidEnum)?;
    if indices.clone().next().is_none() {
        return Ok(());
    }
    check_arrays(ctx)?;
    if ctx.lists.compiling() {
        let mut commands = vec![Command::Begin(mode)];
        for i in indices.clone() {
            // SAFETY: the caller guarantees the elements are readable.
            unsafe { element_commands(ctx, i, &mut commands) };
        }
        commands.push(Command::End);
        for command in commands {
            ctx.record_only(command);
        }
        if !ctx.executes_commands() {
            return Ok(());
        }
    }
    // Without a vertex array there are no vertices to draw.
    if !ctx.arrays.vertex.enabled {
        return Ok(());
    }
    let reader = VertexReader::new(ctx);
    let mut vertices = std::mem::take(&mut ctx.array_vertices);
    // SAFETY: as above.
    unsafe { reader.fill(indices, &mut vertices) };
    ctx.draw_array_vertices(mode, vertices, indexed);
    Ok(())
}

/// Element indices of glDrawElements.
///
/// # Safety
/// `indices` must point to `count` indices of `type_`.
unsafe fn read_indices(count: usize, type_: GLenum, indices: *const GLvoid) -> Vec<usize> {
    (0..count)
        .map(|i| {
            // SAFETY: the caller passes `count` indices.
            unsafe {
                match type_ {
                    GL_UNSIGNED_BYTE => usize::from(indices.cast::<u8>().add(i).read()),
                    GL_UNSIGNED_SHORT => usize::from(indices.cast::<u16>().add(i).read_unaligned()),
                    _ => indices.cast::<u32>().add(i).read_unaligned() as usize,
                }
            }
        })
        .collect()
}

/// glDrawElements' checks: mode, count, type, then a null index array.
fn check_elements(mode: GLenum, count: GLsizei, type_: GLenum, indices: *const GLvoid) -> GlResult {
    Primitive::from_gl(mode).ok_or(GlError::InvalidEnum)?;
    if count < 0 {
        return Err(GlError::InvalidValue);
    }
    if !matches!(
        type_,
        GL_UNSIGNED_BYTE | GL_UNSIGNED_SHORT | GL_UNSIGNED_INT
    ) {
        return Err(GlError::InvalidEnum);
    }
    if count > 0 && indices.is_null() {
        return Err(GlError::InvalidOperation);
    }
    Ok(())
}

/// # Safety
/// `indices` must point to `count` indices of `type_`, and the arrays address them.
unsafe fn draw_elements(
    ctx: &mut Context,
    mode: GLenum,
    count: GLsizei,
    type_: GLenum,
    indices: *const GLvoid,
) -> GlResult {
    ctx.outside_begin_end()?;
    check_elements(mode, count, type_, indices)?;
    // SAFETY: the caller passes `count` indices.
    let list = unsafe { read_indices(count as usize, type_, indices) };
    // SAFETY: the caller guarantees the arrays address every index.
    unsafe { draw(ctx, mode, list.into_iter(), true) }
}

fn pointer(kind: ArrayKind, size: GLint, type_: GLenum, stride: GLsizei, pointer: *const GLvoid) {
    with_context(|ctx| ctx.array_pointer(kind, size, type_, stride, pointer as usize))
}

/// glVertexPointer.
#[unsafe(no_mangle)]
pub extern "C" fn glVertexPointer(size: GLint, type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    pointer(ArrayKind::Vertex, size, type_, stride, ptr)
}

/// glNormalPointer.
#[unsafe(no_mangle)]
pub extern "C" fn glNormalPointer(type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    pointer(ArrayKind::Normal, 3, type_, stride, ptr)
}

/// glColorPointer.
#[unsafe(no_mangle)]
pub extern "C" fn glColorPointer(size: GLint, type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    pointer(ArrayKind::Color, size, type_, stride, ptr)
}

/// glTexCoordPointer (stored; texturing is not implemented).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoordPointer(
    size: GLint,
    type_: GLenum,
    stride: GLsizei,
    ptr: *const GLvoid,
) {
    pointer(ArrayKind::TexCoord, size, type_, stride, ptr)
}

/// glEdgeFlagPointer (stored).
#[unsafe(no_mangle)]
pub extern "C" fn glEdgeFlagPointer(stride: GLsizei, ptr: *const GLvoid) {
    pointer(ArrayKind::EdgeFlag, 1, GL_UNSIGNED_BYTE, stride, ptr)
}

/// glIndexPointer (stored; colour-index mode does not exist here).
#[unsafe(no_mangle)]
pub extern "C" fn glIndexPointer(type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    pointer(ArrayKind::Index, 1, type_, stride, ptr)
}

/// glEnableClientState.
#[unsafe(no_mangle)]
pub extern "C" fn glEnableClientState(cap: GLenum) {
    with_context(|ctx| ctx.set_client_state(cap, true))
}

/// glDisableClientState.
#[unsafe(no_mangle)]
pub extern "C" fn glDisableClientState(cap: GLenum) {
    with_context(|ctx| ctx.set_client_state(cap, false))
}

/// glArrayElement: the enabled arrays' values of element `i` as glNormal/glColor/glVertex
/// calls (compiled as such into a list).
///
/// # Safety
/// The enabled arrays must address element `i`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glArrayElement(i: GLint) {
    with_context(|ctx| {
        if i < 0 {
            return Err(GlError::InvalidValue);
        }
        check_arrays(ctx)?;
        let mut commands = Vec::with_capacity(3);
        // SAFETY: the caller guarantees element `i` is readable.
        unsafe { element_commands(ctx, i as usize, &mut commands) };
        for command in commands {
            ctx.submit(command)?;
        }
        Ok(())
    })
}

/// glDrawArrays.
///
/// # Safety
/// The enabled arrays must address elements `first..first + count`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDrawArrays(mode: GLenum, first: GLint, count: GLsizei) {
    with_context(|ctx| {
        ctx.outside_begin_end()?;
        Primitive::from_gl(mode).ok_or(GlError::InvalidEnum)?;
        if first < 0 || count < 0 {
            return Err(GlError::InvalidValue);
        }
        let range = first as usize..first as usize + count as usize;
        // SAFETY: the caller guarantees the elements are readable.
        unsafe { draw(ctx, mode, range, false) }
    })
}

/// glDrawElements.
///
/// # Safety
/// `indices` must point to `count` indices of `type_`, which the arrays address.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDrawElements(
    mode: GLenum,
    count: GLsizei,
    type_: GLenum,
    indices: *const GLvoid,
) {
    // SAFETY: GL's contract, passed on.
    with_context(|ctx| unsafe { draw_elements(ctx, mode, count, type_, indices) })
}

/// glDrawRangeElements: GL_INVALID_VALUE when `end < start`; the range is only a hint.
///
/// # Safety
/// As glDrawElements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDrawRangeElements(
    mode: GLenum,
    start: GLuint,
    end: GLuint,
    count: GLsizei,
    type_: GLenum,
    indices: *const GLvoid,
) {
    with_context(|ctx| {
        if end < start {
            ctx.outside_begin_end()?;
            return Err(GlError::InvalidValue);
        }
        // SAFETY: GL's contract, passed on.
        unsafe { draw_elements(ctx, mode, count, type_, indices) }
    })
}

/// glMultiDrawArrays: one draw per entry.
///
/// # Safety
/// `first` and `count` must point to `primcount` values, and the arrays address them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiDrawArrays(
    mode: GLenum,
    first: *const GLint,
    count: *const GLsizei,
    primcount: GLsizei,
) {
    with_context(|ctx| {
        ctx.outside_begin_end()?;
        Primitive::from_gl(mode).ok_or(GlError::InvalidEnum)?;
        if primcount < 0 {
            return Err(GlError::InvalidValue);
        }
        if primcount > 0 && (first.is_null() || count.is_null()) {
            return Err(GlError::InvalidValue);
        }
        for p in 0..primcount as usize {
            // SAFETY: the caller passes `primcount` values in each array.
            let (f, c) = unsafe { (first.add(p).read_unaligned(), count.add(p).read_unaligned()) };
            if f < 0 || c < 0 {
                return Err(GlError::InvalidValue);
            }
            // SAFETY: the caller guarantees the elements are readable.
            unsafe { draw(ctx, mode, f as usize..f as usize + c as usize, false) }?;
        }
        Ok(())
    })
}

/// glMultiDrawElements: one draw per entry.
///
/// # Safety
/// `count` and `indices` must point to `primcount` entries, each index array to its count.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiDrawElements(
    mode: GLenum,
    count: *const GLsizei,
    type_: GLenum,
    indices: *const *const GLvoid,
    primcount: GLsizei,
) {
    with_context(|ctx| {
        ctx.outside_begin_end()?;
        if primcount < 0 {
            return Err(GlError::InvalidValue);
        }
        if primcount > 0 && (count.is_null() || indices.is_null()) {
            return Err(GlError::InvalidValue);
        }
        for p in 0..primcount as usize {
            // SAFETY: the caller passes `primcount` entries.
            let (c, list) = unsafe {
                (
                    count.add(p).read_unaligned(),
                    indices.add(p).read_unaligned(),
                )
            };
            // SAFETY: GL's contract, passed on.
            unsafe { draw_elements(ctx, mode, c, type_, list) }?;
        }
        Ok(())
    })
}

/// glInterleavedArrays: the layout of each format (offsets of texture coordinates, colour,
/// normal and vertex; 0 = absent is told by the sizes) as the spec's table 2.5 gives it.
#[unsafe(no_mangle)]
pub extern "C" fn glInterleavedArrays(format: GLenum, stride: GLsizei, pointer: *const GLvoid) {
    // (texcoord size, colour size and type, normal?, vertex size, offsets c, n, v, total).
    struct Layout {
        t: i32,
        c: i32,
        ctype: GLenum,
        n: bool,
        v: i32,
        pc: usize,
        pn: usize,
        pv: usize,
        size: i32,
    }
    const F: usize = 4;
    let l = |t, c, ctype, n, v, pc, pn, pv, size| Layout {
        t,
        c,
        ctype,
        n,
        v,
        pc,
        pn,
        pv,
        size,
    };
    with_context(|ctx| {
        ctx.outside_begin_end()?;
        if stride < 0 {
            return Err(GlError::InvalidValue);
        }
        let layout = match format {
            GL_V2F => l(0, 0, GL_FLOAT, false, 2, 0, 0, 0, 2 * F as i32),
            GL_V3F => l(0, 0, GL_FLOAT, false, 3, 0, 0, 0, 12),
            GL_C4UB_V2F => l(0, 4, GL_UNSIGNED_BYTE, false, 2, 0, 0, 4, 12),
            GL_C4UB_V3F => l(0, 4, GL_UNSIGNED_BYTE, false, 3, 0, 0, 4, 16),
            GL_C3F_V3F => l(0, 3, GL_FLOAT, false, 3, 0, 0, 12, 24),
            GL_N3F_V3F => l(0, 0, GL_FLOAT, true, 3, 0, 0, 12, 24),
            GL_C4F_N3F_V3F => l(0, 4, GL_FLOAT, true, 3, 0, 16, 28, 40),
            GL_T2F_V3F => l(2, 0, GL_FLOAT, false, 3, 0, 0, 8, 20),
            GL_T4F_V4F => l(4, 0, GL_FLOAT, false, 4, 0, 0, 16, 32),
            GL_T2F_C4UB_V3F => l(2, 4, GL_UNSIGNED_BYTE, false, 3, 8, 0, 12, 24),
            GL_T2F_C3F_V3F => l(2, 3, GL_FLOAT, false, 3, 8, 0, 20, 32),
            GL_T2F_N3F_V3F => l(2, 0, GL_FLOAT, true, 3, 0, 8, 20, 32),
            GL_T2F_C4F_N3F_V3F => l(2, 4, GL_FLOAT, true, 3, 8, 24, 36, 48),
            GL_T4F_C4F_N3F_V4F => l(4, 4, GL_FLOAT, true, 4, 16, 32, 44, 60),
            _ => return Err(GlError::InvalidEnum),
        };
        let stride = if stride == 0 { layout.size } else { stride };
        let base = pointer as usize;
        let a = &mut ctx.arrays;
        a.edge_flag.enabled = false;
        a.index.enabled = false;
        let set = |array: &mut ArrayPointer, on: bool, size: i32, type_: GLenum, offset: usize| {
            array.enabled = on;
            if on {
                array.size = size;
                array.type_ = type_;
                array.stride = stride;
                array.pointer = base.wrapping_add(offset);
            }
        };
        set(&mut a.texcoord, layout.t > 0, layout.t, GL_FLOAT, 0);
        set(
            &mut a.color,
            layout.c > 0,
            layout.c,
            layout.ctype,
            layout.pc,
        );
        set(&mut a.normal, layout.n, 3, GL_FLOAT, layout.pn);
        set(&mut a.vertex, true, layout.v, GL_FLOAT, layout.pv);
        Ok(())
    })
}

/// glGetPointerv.
///
/// # Safety
/// `params` must be null or have room for one pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetPointerv(pname: GLenum, params: *mut *mut GLvoid) {
    with_context(|ctx| {
        let address = ctx.array_pointer_value(pname)?;
        // SAFETY: the caller provides room for one pointer.
        unsafe { write_params(params, &[address as *mut GLvoid]) }
    })
}

/// glPushClientAttrib.
#[unsafe(no_mangle)]
pub extern "C" fn glPushClientAttrib(mask: GLbitfield) {
    with_context(|ctx| ctx.push_client_attrib(mask))
}

/// glPopClientAttrib.
#[unsafe(no_mangle)]
pub extern "C" fn glPopClientAttrib() {
    with_context(|ctx| ctx.pop_client_attrib())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The per-draw reader's float paths (one element, and a whole run of elements in an
    /// arbitrary order) give the bits of the per-component reads, for every size and for
    /// packed and padded strides; other types go through `element` itself.
    #[test]
    fn array_reader_reads_what_element_reads() {
        let mut x = 0x2545_f491u32;
        let data: Vec<f32> = (0..4096)
            .map(|i| {
                x ^= x << 13;
                x ^= x >> 17;
                x ^= x << 5;
                match i % 29 {
                    0 => f32::NAN,
                    1 => -0.0,
                    2 => f32::INFINITY,
                    3 => 1e-40,
                    _ => f32::from_bits(x) % 1e6,
                }
            })
            .collect();
        // Odd offsets too: client arrays need not be aligned.
        let bytes: Vec<u8> = data.iter().flat_map(|v| v.to_ne_bytes()).collect();
        for (type_, normalized) in [(GL_FLOAT, false), (GL_FLOAT, true), (GL_SHORT, true)] {
            for size in 1..=4 {
                for stride in [0, 16, 20, 44] {
                    for offset in [0usize, 1, 3] {
                        let array = ArrayPointer {
                            enabled: true,
                            size,
                            type_,
                            stride,
                            pointer: bytes[offset..].as_ptr() as usize,
                        };
                        let default = [0.5, 0.25, 0.125, 1.0];
                        let reader = ArrayReader::new(&array, normalized, default);
                        let count = (bytes.len() - offset - 64) / array.effective_stride();
                        for i in 0..count {
                            // SAFETY: element `i` lies inside `bytes`.
                            let (fast, general) = unsafe {
                                (reader.read(i), element(&array, i, normalized, default))
                            };
                            assert_eq!(
                                fast.map(f32::to_bits),
                                general.map(f32::to_bits),
                                "size {size} stride {stride} offset {offset} element {i}"
                            );
                        }
                        // Backwards and repeating, as glDrawElements' indices may run.
                        let indices: Vec<usize> =
                            (0..count).rev().chain((0..count).step_by(7)).collect();
                        let mut run = vec![[0u32; 4]; indices.len()];
                        // SAFETY: every index lies inside `bytes`.
                        unsafe {
                            reader.read_all(indices.iter().copied(), |k, v| {
                                run[k] = v.map(f32::to_bits);
                            });
                        }
                        for (k, &i) in indices.iter().enumerate() {
                            // SAFETY: as above.
                            let general = unsafe { element(&array, i, normalized, default) };
                            assert_eq!(run[k], general.map(f32::to_bits), "size {size} run {k}");
                        }
                    }
                }
            }
        }
    }
}
