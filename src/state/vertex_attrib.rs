//! Mesa's immediate-mode vertex format, modelled only as far as it decides what a glColor
//! call leaves in the current colour.
//!
//! Mesa (vbo "exec") gives each attribute a `size` in the vertex format and an `active_size`
//! (the component count of the last call). A glColorN call with N != active_size grows the
//! format when N > size, or resets components N..size to (0, 0, 0, 1) when N < active_size;
//! when active_size < N <= size it does nothing, so active_size stays small and a later
//! glColor3f keeps the old alpha (the GL spec says alpha becomes 1). The format is reset
//! (sizes 0) when the buffered vertices are flushed, which Mesa does only on some calls; see
//! `## Mesa quirks we reproduce` in README.md. Only glColor3f/glColor3fv are 3-component:
//! Mesa's other glColor3* forms write 4 components with alpha 1.
//!
//! The same bookkeeping decides when Mesa merges a glBegin/glEnd primitive into the previous
//! one and when it draws its buffer, which [`crate::context::Context`] follows to draw.

use crate::enums::*;
use crate::types::GLenum;

/// The defaults of the components a colour write does not give.
const DEFAULT_COLOR: [f32; 4] = [0.0, 0.0, 0.0, 1.0];

/// Mesa draws its buffer once it holds this many unmerged primitives (VBO_MAX_PRIM).
const MAX_PRIMS: u8 = 64;

/// Adding an attribute outside glBegin/glEnd resets the format first when more than this
/// many vertices are buffered (Mesa's heuristic to keep such attributes out of the vertices).
const ISOLATE_AFTER: u32 = 8;

/// The attributes we accept and ignore (their values never reach a pixel here) that still
/// join Mesa's vertex format, and so flush and reset it as glColor and glNormal do.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Attribute {
    /// Texture coordinates of unit `.0` (glTexCoord: 0; glMultiTexCoord: its target; Mesa
    /// takes the unit as `target & 7`, with no error).
    TexCoord(u32),
    SecondaryColor,
    FogCoord,
    EdgeFlag,
    Index,
}

impl Attribute {
    /// glMultiTexCoord's attribute for `target`, as Mesa picks it.
    pub fn multi_tex_coord(target: GLenum) -> Attribute {
        Attribute::TexCoord(target & 7)
    }

    fn slot(self) -> usize {
        match self {
            Attribute::TexCoord(unit) => (unit & 7) as usize,
            Attribute::SecondaryColor => 8,
            Attribute::FogCoord => 9,
            Attribute::EdgeFlag => 10,
            Attribute::Index => 11,
        }
    }
}

/// Slots of [`Attribute`]: 8 texture units, secondary colour, fog coordinate, edge flag, index.
const OTHER_SLOTS: usize = 12;

/// Mesa's glBegin/glEnd vertex-format and buffer bookkeeping, per context.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ImmediateFormat {
    /// Colour components in the vertex format (0 = not in it, 3 or 4).
    color_size: u8,
    /// Components of the last colour call; below `color_size` after a 4-then-3 sequence.
    color_active: u8,
    normal: bool,
    /// Material attributes in the format, as glMaterial masks (front, back).
    materials: [u8; 2],
    /// Sizes in the format and of the last call of each [`Attribute`] (0 = not in it).
    other_size: [u8; OTHER_SLOTS],
    other_active: [u8; OTHER_SLOTS],
    position: bool,
    /// Between glBegin and glEnd.
    inside: bool,
    /// Vertices buffered since Mesa last drew its buffer (saturating).
    stored: u32,
    /// Primitives in the buffer, the open one included.
    prims: u8,
    /// The last closed primitive (mode after Mesa's small-primitive conversion, count), for
    /// Mesa's merging of consecutive primitives.
    last_mode: GLenum,
    last_count: u32,
    open_mode: GLenum,
    /// Vertices of the open primitive since it was (re)started in the buffer.
    open_count: u32,
    /// Mesa's FLUSH_STORED_VERTICES and FLUSH_UPDATE_CURRENT bits of NeedFlush.
    need_flush: bool,
    need_current: bool,
}

impl Default for ImmediateFormat {
    fn default() -> ImmediateFormat {
        ImmediateFormat {
            color_size: 0,
            color_active: 0,
            normal: false,
            materials: [0; 2],
            other_size: [0; OTHER_SLOTS],
            other_active: [0; OTHER_SLOTS],
            position: false,
            inside: false,
            stored: 0,
            prims: 0,
            last_mode: GL_POINTS,
            last_count: 0,
            open_mode: GL_POINTS,
            open_count: 0,
            need_flush: false,
            need_current: false,
        }
    }
}

impl ImmediateFormat {
    /// A glColor call with `n` (3 or 4) components: updates `current`, the colour the next
    /// vertex latches and glGet(GL_CURRENT_COLOR) returns.
    #[inline]
    pub fn color(&mut self, current: &mut [f32; 4], n: u8, rgba: [f32; 4]) {
        let n_usize = usize::from(n);
        if self.color_active != n {
            if n > self.color_size {
                self.add_attribute(self.color_size == 0);
                self.color_size = n;
                self.color_active = n;
                current[n_usize..].copy_from_slice(&DEFAULT_COLOR[n_usize..]);
            } else if n < self.color_active {
                current[n_usize..].copy_from_slice(&DEFAULT_COLOR[n_usize..]);
                self.color_active = n;
            }
        }
        current[..n_usize].copy_from_slice(&rgba[..n_usize]);
        self.need_current = true;
    }

    /// A glNormal call (always 3 components: only its first use since a reset matters).
    #[inline]
    pub fn normal(&mut self) {
        if !self.normal {
            self.add_attribute(true);
            self.normal = true;
        }
        self.need_current = true;
    }

    /// A glMaterial call writing the attributes of `mask` (per face, the untracked ones only:
    /// Mesa skips those glColorMaterial tracks).
    #[inline]
    pub fn material(&mut self, mask: [u8; 2]) {
        if mask == [0; 2] {
            return;
        }
        if mask[0] & !self.materials[0] != 0 || mask[1] & !self.materials[1] != 0 {
            self.add_attribute(true);
            self.materials = [self.materials[0] | mask[0], self.materials[1] | mask[1]];
        }
        self.need_current = true;
    }

    /// A call of an [`Attribute`] with `n` components (1 to 4): Mesa sizes it in the format as
    /// it sizes a colour (a larger size draws the buffer and, when it was absent, outside
    /// glBegin/glEnd with more than 8 vertices buffered, resets the whole format, colour
    /// included, so a later glColor3f writes alpha 1); its value does not matter.
    #[inline]
    pub fn attribute(&mut self, attribute: Attribute, n: u8) {
        let i = attribute.slot();
        if self.other_active[i] != n {
            if n > self.other_size[i] {
                self.add_attribute(self.other_size[i] == 0);
                self.other_size[i] = n;
                self.other_active[i] = n;
            } else if n < self.other_active[i] {
                self.other_active[i] = n;
            }
        }
        self.need_current = true;
    }

    /// Whether the format already has its position (a glVertex adds no attribute).
    #[inline]
    pub fn has_position(&self) -> bool {
        self.position
    }

    /// A glVertex inside glBegin/glEnd.
    #[inline]
    pub fn vertex(&mut self) {
        if !self.position {
            self.add_attribute(true);
            self.position = true;
        }
        self.stored = self.stored.saturating_add(1);
        self.open_count += 1;
    }

    /// glBegin (after its checks). Attributes set since the last reset with no vertex yet make
    /// Mesa flush first, so they do not bloat the vertices.
    pub fn begin(&mut self, mode: GLenum) {
        if self.in_format() && !self.position {
            self.flush();
        }
        self.inside = true;
        self.open_mode = mode;
        self.open_count = 0;
        self.prims = self.prims.saturating_add(1);
    }

    /// glEnd (after its checks): true when Mesa appended the primitive to the previous one,
    /// which is still in its buffer (so both are drawn as one).
    pub fn end(&mut self) -> bool {
        self.inside = false;
        if self.open_count > 0 {
            self.need_flush = true;
        }
        let mode = converted_mode(self.open_mode, self.open_count);
        let merged = self.prims >= 2 && mergeable(self.last_mode, mode, self.last_count);
        if merged {
            self.prims -= 1;
            self.last_count += self.open_count;
        } else {
            self.last_mode = mode;
            self.last_count = self.open_count;
        }
        if self.prims >= MAX_PRIMS {
            self.draw_buffer();
        }
        merged
    }

    /// Whether Mesa's buffer still holds a closed primitive (the last one of which is the
    /// context's pending batch); false once Mesa has drawn it.
    #[inline]
    pub fn holds_closed_primitive(&self) -> bool {
        self.prims > u8::from(self.inside)
    }

    /// Mesa's FLUSH_VERTICES: resets the format if vertices were buffered since the last
    /// flush (or a FLUSH_CURRENT asked for it).
    #[inline]
    pub fn flush_vertices(&mut self) {
        if self.need_flush && !self.inside {
            self.flush();
        }
    }

    /// Mesa's FLUSH_CURRENT (queries of current attributes and a few commands): no reset, but
    /// it leaves the next FLUSH_VERTICES armed.
    #[inline]
    pub fn flush_current(&mut self) {
        if self.need_current && !self.inside {
            self.need_current = false;
            self.need_flush = true;
        }
    }

    /// Components of the colour in the vertex format and of the last colour call (for tests).
    pub fn color_sizes(&self) -> (u8, u8) {
        (self.color_size, self.color_active)
    }

    fn in_format(&self) -> bool {
        self.color_size != 0
            || self.normal
            || self.position
            || self.materials != [0; 2]
            || self.other_size != [0; OTHER_SLOTS]
    }

    /// Draw the buffer, then reset the format.
    fn flush(&mut self) {
        if self.stored > 0 {
            self.draw_buffer();
        }
        self.reset_format();
        self.need_flush = false;
        self.need_current = false;
    }

    /// Mesa draws what it has buffered; inside glBegin/glEnd it carries over the vertices the
    /// open primitive still needs.
    fn draw_buffer(&mut self) {
        if self.inside {
            self.open_count = carried_vertices(self.open_mode, self.open_count);
            self.stored = self.open_count;
            self.prims = 1;
        } else {
            self.stored = 0;
            self.prims = 0;
        }
    }

    /// A new attribute (or a larger colour) changes the vertex layout: Mesa draws the buffer,
    /// and outside glBegin/glEnd may reset the whole format first.
    fn add_attribute(&mut self, absent: bool) {
        let buffered = self.stored;
        self.draw_buffer();
        if !self.inside && absent && buffered > ISOLATE_AFTER && self.in_format() {
            self.reset_format();
        }
    }

    fn reset_format(&mut self) {
        self.color_size = 0;
        self.color_active = 0;
        self.normal = false;
        self.materials = [0; 2];
        self.other_size = [0; OTHER_SLOTS];
        self.other_active = [0; OTHER_SLOTS];
        self.position = false;
    }
}

/// The mode Mesa records a primitive of `count` vertices as (vbo_try_prim_conversion): small
/// strips and fans become independent primitives, so they can merge.
pub fn converted_mode(mode: GLenum, count: u32) -> GLenum {
    match (mode, count) {
        (GL_LINE_STRIP, 2) => GL_LINES,
        (GL_TRIANGLE_STRIP | GL_TRIANGLE_FAN, 3) => GL_TRIANGLES,
        (mode, _) => mode,
    }
}

/// Whether Mesa appends a primitive to the previous one instead of recording a new one.
pub fn mergeable(last_mode: GLenum, mode: GLenum, last_count: u32) -> bool {
    last_mode == mode
        && match mode {
            GL_POINTS => true,
            GL_LINES => last_count.is_multiple_of(2),
            GL_TRIANGLES => last_count.is_multiple_of(3),
            GL_QUADS => last_count.is_multiple_of(4),
            _ => false,
        }
}

/// Vertices of an open primitive of `count` vertices that Mesa keeps when it draws mid-way.
fn carried_vertices(mode: GLenum, count: u32) -> u32 {
    match mode {
        GL_LINES => count % 2,
        GL_TRIANGLES => count % 3,
        GL_QUADS => count % 4,
        GL_LINE_STRIP => count.min(1),
        GL_LINE_LOOP | GL_TRIANGLE_FAN | GL_POLYGON => count.min(2),
        GL_TRIANGLE_STRIP | GL_QUAD_STRIP if count > 1 => 2 + count % 2,
        GL_TRIANGLE_STRIP | GL_QUAD_STRIP => count,
        _ => 0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const C4: [f32; 4] = [1.0, 1.0, 1.0, 0.2];
    const C3: [f32; 4] = [0.3, 0.6, 0.9, 1.0];

    fn quad(f: &mut ImmediateFormat) {
        f.begin(GL_QUADS);
        for _ in 0..4 {
            f.vertex();
        }
        f.end();
    }

    /// The sequence of the brief: 3, 4, 3, 4 components with quads in between, no flush.
    fn quirk_state() -> (ImmediateFormat, [f32; 4]) {
        let mut f = ImmediateFormat::default();
        let mut c = [1.0; 4];
        f.color(&mut c, 3, C3);
        quad(&mut f);
        f.color(&mut c, 4, C4);
        quad(&mut f);
        f.color(&mut c, 3, C3);
        assert_eq!(c[3], 1.0, "4 then 3 resets alpha");
        quad(&mut f);
        f.color(&mut c, 4, C4);
        quad(&mut f);
        assert_eq!(f.color_sizes(), (4, 3));
        (f, c)
    }

    #[test]
    fn color3_after_4_3_4_keeps_alpha() {
        let (mut f, mut c) = quirk_state();
        f.color(&mut c, 3, C3);
        assert_eq!(c, [0.3, 0.6, 0.9, 0.2]);
    }

    #[test]
    fn a_new_ignored_attribute_resets_the_format_after_8_vertices() {
        // quirk_state buffers 12 vertices after the colour grew to 4.
        let (mut f, mut c) = quirk_state();
        f.attribute(Attribute::TexCoord(0), 2);
        assert_eq!(f.color_sizes(), (0, 0));
        f.color(&mut c, 3, C3);
        assert_eq!(c, C3);
        // Once in the format (here from inside glBegin/glEnd), a later call resets nothing.
        let mut f = ImmediateFormat::default();
        f.begin(GL_QUADS);
        f.attribute(Attribute::FogCoord, 1);
        for _ in 0..4 {
            f.vertex();
        }
        f.end();
        f.color(&mut c, 4, C4);
        f.color(&mut c, 3, C3);
        f.color(&mut c, 4, C4);
        for _ in 0..3 {
            quad(&mut f);
        }
        f.attribute(Attribute::FogCoord, 1);
        assert_eq!(f.color_sizes(), (4, 3));
        // glMultiTexCoord's unit is its target & 7, as in Mesa.
        assert_eq!(
            Attribute::multi_tex_coord(GL_TEXTURE0 + 9),
            Attribute::TexCoord(1)
        );
    }

    #[test]
    fn flush_with_stored_vertices_restores_spec_behaviour() {
        let (mut f, mut c) = quirk_state();
        f.flush_vertices();
        assert_eq!(f.color_sizes(), (0, 0));
        f.color(&mut c, 3, C3);
        assert_eq!(c, C3);
    }

    #[test]
    fn flush_without_stored_vertices_is_a_no_op_until_flush_current() {
        let (mut f, mut c) = quirk_state();
        f.flush_vertices();
        f.color(&mut c, 4, C4);
        f.color(&mut c, 3, C3);
        f.color(&mut c, 4, [1.0, 1.0, 1.0, 0.5]);
        f.flush_vertices();
        assert_eq!(f.color_sizes(), (4, 3), "nothing buffered: no reset");
        f.flush_current();
        f.flush_vertices();
        assert_eq!(f.color_sizes(), (0, 0));
    }

    #[test]
    fn begin_without_vertex_resets_the_format() {
        let mut f = ImmediateFormat::default();
        let mut c = [1.0; 4];
        f.color(&mut c, 4, C4);
        f.begin(GL_QUADS);
        assert_eq!(f.color_sizes(), (0, 0));
    }

    #[test]
    fn new_normal_after_many_vertices_resets_the_format() {
        let (mut f, mut c) = quirk_state();
        // 12 vertices since the colour was added.
        f.normal();
        f.color(&mut c, 3, C3);
        assert_eq!(c, C3);
        let (mut f, mut c) = quirk_state();
        f.normal();
        quad(&mut f);
        f.normal();
        f.color(&mut c, 3, C3);
        assert_eq!(
            c[3], 1.0,
            "glBegin reset the format again: the colour is new"
        );
    }

    #[test]
    fn new_normal_after_eight_vertices_keeps_the_format() {
        let mut f = ImmediateFormat::default();
        let mut c = [1.0; 4];
        f.color(&mut c, 3, C3);
        quad(&mut f);
        f.color(&mut c, 4, C4);
        quad(&mut f);
        f.color(&mut c, 3, C3);
        f.color(&mut c, 4, C4);
        quad(&mut f);
        f.normal();
        f.color(&mut c, 3, C3);
        assert_eq!(c[3], 0.2);
    }

    #[test]
    fn inside_begin_end_follows_the_same_rule() {
        let mut f = ImmediateFormat::default();
        let mut c = [1.0; 4];
        f.begin(GL_QUADS);
        f.color(&mut c, 4, C4);
        f.vertex();
        f.color(&mut c, 3, C3);
        f.vertex();
        f.color(&mut c, 4, [1.0, 1.0, 1.0, 0.5]);
        f.color(&mut c, 3, C3);
        assert_eq!(c[3], 0.5);
        assert_eq!(carried_vertices(GL_TRIANGLE_STRIP, 5), 3);
    }

    fn prim(f: &mut ImmediateFormat, mode: GLenum, count: u32) -> bool {
        f.begin(mode);
        for _ in 0..count {
            f.vertex();
        }
        f.end()
    }

    #[test]
    fn independent_primitives_merge_when_whole() {
        let mut f = ImmediateFormat::default();
        assert!(!prim(&mut f, GL_QUADS, 4), "nothing to merge with");
        assert!(prim(&mut f, GL_QUADS, 8));
        assert!(
            prim(&mut f, GL_QUADS, 5),
            "the previous count is what must be whole"
        );
        assert!(!prim(&mut f, GL_QUADS, 4), "12 + 5 is not whole quads");
        assert!(!prim(&mut f, GL_TRIANGLES, 3), "another mode");
        assert!(
            prim(&mut f, GL_TRIANGLE_STRIP, 3),
            "a 3-vertex strip is a triangle"
        );
        assert!(prim(&mut f, GL_TRIANGLE_FAN, 3));
        assert!(!prim(&mut f, GL_TRIANGLE_FAN, 4));
        assert!(!prim(&mut f, GL_LINES, 2));
        assert!(
            prim(&mut f, GL_LINE_STRIP, 2),
            "a 2-vertex line strip is a line"
        );
        assert!(!prim(&mut f, GL_LINE_STRIP, 3));
        assert!(!prim(&mut f, GL_LINE_STRIP, 3), "strips never merge");
        assert!(
            !prim(&mut f, GL_QUAD_STRIP, 4),
            "4-vertex quad strips are not converted"
        );
        assert!(!prim(&mut f, GL_QUADS, 4));
        assert!(!prim(&mut f, GL_POLYGON, 4));
        assert!(!prim(&mut f, GL_POLYGON, 4), "polygons never merge");
        assert!(!prim(&mut f, GL_POINTS, 1));
        assert!(prim(&mut f, GL_POINTS, 0), "even empty ones");
        assert!(prim(&mut f, GL_POINTS, 3));
    }

    #[test]
    fn a_flush_or_the_primitive_limit_ends_a_merge() {
        let mut f = ImmediateFormat::default();
        prim(&mut f, GL_QUADS, 4);
        assert!(f.holds_closed_primitive());
        f.flush_vertices();
        assert!(!f.holds_closed_primitive());
        assert!(!prim(&mut f, GL_QUADS, 4));
        // 63 unmerged primitives fit; the 64th makes Mesa draw its buffer.
        for i in 1..63 {
            prim(&mut f, if i % 2 == 1 { GL_LINES } else { GL_QUADS }, 0);
        }
        assert!(f.holds_closed_primitive());
        prim(&mut f, GL_LINES, 0);
        assert!(!f.holds_closed_primitive());
        assert!(!prim(&mut f, GL_LINES, 2));
    }

    #[test]
    fn a_new_attribute_draws_the_buffer() {
        let mut f = ImmediateFormat::default();
        let mut c = [1.0; 4];
        f.begin(GL_QUADS);
        f.color(&mut c, 3, C3);
        for _ in 0..4 {
            f.vertex();
        }
        f.end();
        f.color(&mut c, 3, C3);
        assert!(f.holds_closed_primitive(), "same size: nothing changes");
        f.color(&mut c, 4, C4);
        assert!(!f.holds_closed_primitive());
        assert!(!prim(&mut f, GL_QUADS, 4));
    }
}
