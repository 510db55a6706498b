//! Display lists: the [`Command`] every compilable GL call becomes, list compilation
//! (glNewList/glEndList), execution (glCallList/glCallLists) and the list name space.
//!
//! Every compilable entry point builds a `Command` and hands it to [`Context::submit`]: while a
//! list is being compiled it is recorded (and, in GL_COMPILE_AND_EXECUTE, also executed, which
//! Mesa does through its immediate-mode path, so pixels are those of immediate mode); otherwise
//! it runs at once through [`Context::execute`].
//!
//! Mesa replays a list in its own way, which shows in pixels: the vertex calls between two
//! state commands become one "vertex list" node (vbo_save), whose primitives are merged
//! (consecutive mergeable primitives as in immediate mode, then runs of the same mode) and
//! drawn as indexed draws. llvmpipe splits indexed smooth quads along v1–v3 on both of its
//! routes (linear ones along v0–v2 when nothing is clipped), and a merged run picks its route
//! as one draw. [`Context::play_node`] reproduces this.

use std::collections::HashMap;
use std::sync::Arc;

use crate::context::{Context, GlError, GlResult};
use crate::enums::*;
use crate::pipeline::ObjVertex;
use crate::state::lighting::{self, Material, MaterialChange};
use crate::state::vertex_attrib;
use crate::types::{GLbitfield, GLenum};

/// GL_MAX_LIST_NESTING in Mesa.
pub const MAX_LIST_NESTING: u32 = 64;

/// One compilable GL call with its arguments, as recorded in a display list. Pointer
/// arguments are read (arrays dereferenced) before a command is built.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Command {
    Vertex([f32; 4]),
    /// glColor3f/glColor3fv (3 components; see [`Context::color3`]).
    Color3([f32; 3]),
    /// Every other glColor form.
    Color4([f32; 4]),
    Normal([f32; 3]),
    Begin(GLenum),
    End,
    Rect([f32; 4]),
    Enable(GLenum),
    Disable(GLenum),
    Hint(GLenum, GLenum),
    MatrixMode(GLenum),
    LoadIdentity,
    LoadMatrix([f32; 16]),
    MultMatrix([f32; 16]),
    PushMatrix,
    PopMatrix,
    Translate([f32; 3]),
    Rotate([f32; 4]),
    Scale([f32; 3]),
    Frustum([f64; 6]),
    Ortho([f64; 6]),
    Viewport([i32; 4]),
    DepthRange(f64, f64),
    ClearColor([f32; 4]),
    ClearDepth(f64),
    ClearStencil(i32),
    Clear(GLbitfield),
    ColorMask([bool; 4]),
    DepthMask(bool),
    DepthFunc(GLenum),
    StencilMask(u32),
    Scissor([i32; 4]),
    FrontFace(GLenum),
    CullFace(GLenum),
    PolygonMode(GLenum, GLenum),
    ShadeModel(GLenum),
    LineWidth(f32),
    PointSize(f32),
    Light(GLenum, GLenum, [f32; 4]),
    LightInt(GLenum, GLenum, [i32; 4]),
    LightModel(GLenum, [f32; 4]),
    LightModelInt(GLenum, [i32; 4]),
    Material(GLenum, GLenum, [f32; 4]),
    MaterialInt(GLenum, GLenum, [i32; 4]),
    ColorMaterial(GLenum, GLenum),
    CallList(u32),
    /// One name of a glCallLists compiled into a list: the list base is added when it runs.
    CallListOffset(u32),
    ListBase(u32),
    PushAttrib(GLbitfield),
    PopAttrib,
    /// glFog* with the values as floats (1 value, or 4 for GL_FOG_COLOR; the rest 0).
    Fog(GLenum, [f32; 4]),
    AlphaFunc(GLenum, f32),
    /// glBlendFuncSeparate (glBlendFunc repeats its pair): src/dst RGB, src/dst alpha.
    BlendFunc([GLenum; 4]),
    BlendColor([f32; 4]),
    /// glBlendEquationSeparate (glBlendEquation repeats its mode).
    BlendEquation(GLenum, GLenum),
    StencilFunc(GLenum, i32, u32),
    StencilOp([GLenum; 3]),
    LogicOp(GLenum),
    PolygonOffset(f32, f32),
    /// glClipPlane with the object-space equation (taken to eye space when it runs).
    ClipPlane(GLenum, [f64; 4]),
    LineStipple(i32, u16),
    /// glPolygonStipple: the unpacked pattern is index `.0` of the list's pattern table
    /// (kept out of `Command` to keep it small); see [`Context::submit_polygon_stipple`].
    PolygonStipple(u32),
    DrawBuffer(GLenum),
    ReadBuffer(GLenum),
}

impl Command {
    /// Calls Mesa's list compiler stores in vertex-list nodes rather than as state commands.
    fn is_vertex_call(&self) -> bool {
        matches!(
            self,
            Command::Vertex(_)
                | Command::Color3(_)
                | Command::Color4(_)
                | Command::Normal(_)
                | Command::Begin(_)
                | Command::End
                | Command::Rect(_)
        )
    }
}

/// A compiled list: its commands, and how Mesa groups them into vertex nodes.
#[derive(Debug, Default)]
pub struct List {
    commands: Vec<Command>,
    segments: Vec<Segment>,
    /// The patterns of the list's glPolygonStipple commands.
    stipples: Vec<[u32; 32]>,
}

#[derive(Clone, Debug)]
enum Segment {
    Command(usize),
    /// Commands `start..end` form one vertex-list node.
    Node(usize, usize),
}

impl List {
    fn new(commands: Vec<Command>, stipples: Vec<[u32; 32]>) -> List {
        let mut segments = Vec::new();
        let mut inside = false;
        let mut node_start = None;
        for (i, command) in commands.iter().enumerate() {
            // glMaterial between glBegin and glEnd is a vertex attribute; outside it is a
            // state command (which ends the node).
            let vertex_call = command.is_vertex_call()
                || (inside && matches!(command, Command::Material(..) | Command::MaterialInt(..)));
            match command {
                Command::Begin(_) => inside = true,
                Command::End => inside = false,
                _ => {}
            }
            if vertex_call {
                node_start.get_or_insert(i);
            } else {
                if let Some(start) = node_start.take() {
                    segments.push(Segment::Node(start, i));
                }
                segments.push(Segment::Command(i));
            }
        }
        if let Some(start) = node_start {
            segments.push(Segment::Node(start, commands.len()));
        }
        List {
            commands,
            segments,
            stipples,
        }
    }
}

/// The list being compiled.
#[derive(Debug)]
struct Compiling {
    name: u32,
    execute: bool,
    commands: Vec<Command>,
    /// The patterns of its glPolygonStipple commands.
    stipples: Vec<[u32; 32]>,
    /// Between a compiled glBegin and glEnd.
    inside_begin: bool,
}

/// The display-list state of a context.
#[derive(Debug, Default)]
pub struct DisplayLists {
    lists: HashMap<u32, Arc<List>>,
    compiling: Option<Compiling>,
    /// glListBase.
    pub base: u32,
    /// Nesting depth of glCallList being executed.
    depth: u32,
}

impl DisplayLists {
    #[inline]
    pub fn compiling(&self) -> bool {
        self.compiling.is_some()
    }
}

/// A primitive of a vertex node as replayed: its mode (after Mesa's small-primitive
/// conversion), vertices and per-vertex materials.
struct NodePrim {
    mode: GLenum,
    vertices: Vec<ObjVertex>,
    materials: Vec<[Material; 2]>,
}

impl Context {
    /// Record `command` in the list being compiled, or run it.
    #[inline(always)]
    pub fn submit(&mut self, command: Command) -> GlResult {
        if self.lists.compiling() {
            return self.compile(command);
        }
        self.execute(command)
    }

    /// glVertex (every form): [`Context::submit`] with the command built only when it is
    /// recorded, so that the immediate path keeps the values in registers.
    #[inline(always)]
    pub fn submit_vertex(&mut self, xyzw: [f32; 4]) -> GlResult {
        if self.lists.compiling() {
            return self.compile(Command::Vertex(xyzw));
        }
        let [x, y, z, w] = xyzw;
        self.vertex(x, y, z, w);
        Ok(())
    }

    /// glNormal3 (every form), as [`Context::submit_vertex`].
    #[inline(always)]
    pub fn submit_normal(&mut self, xyz: [f32; 3]) -> GlResult {
        if self.lists.compiling() {
            return self.compile(Command::Normal(xyz));
        }
        self.normal(xyz);
        Ok(())
    }

    /// glColor3f/glColor3fv, as [`Context::submit_vertex`].
    #[inline(always)]
    pub fn submit_color3(&mut self, rgb: [f32; 3]) -> GlResult {
        if self.lists.compiling() {
            return self.compile(Command::Color3(rgb));
        }
        self.color3(rgb);
        Ok(())
    }

    /// Every other glColor form, as [`Context::submit_vertex`].
    #[inline(always)]
    pub fn submit_color4(&mut self, rgba: [f32; 4]) -> GlResult {
        if self.lists.compiling() {
            return self.compile(Command::Color4(rgba));
        }
        self.color(rgba);
        Ok(())
    }

    /// glLight (float forms), as [`Context::submit_vertex`]: programs set every light's
    /// parameters each frame, and the general path built the command in memory and went
    /// through the state commands' dispatch.
    #[inline(always)]
    pub fn submit_light(&mut self, light: GLenum, pname: GLenum, values: [f32; 4]) -> GlResult {
        if self.lists.compiling() {
            return self.compile(Command::Light(light, pname, values));
        }
        self.light(light, pname, &values)
    }

    /// glMaterial (float forms), as [`Context::submit_vertex`]: between glBegin and glEnd it
    /// is a per-vertex attribute, called as often as glVertex, and the general path built the
    /// command in memory and went through the state commands' dispatch.
    #[inline(always)]
    pub fn submit_material(&mut self, face: GLenum, pname: GLenum, values: [f32; 4]) -> GlResult {
        if self.lists.compiling() {
            return self.compile(Command::Material(face, pname, values));
        }
        self.material(face, pname, &values)
    }

    /// [`Context::submit_material`] for glMaterialfv, which has decoded `pname` into
    /// `property` to read its values.
    #[inline(always)]
    pub fn submit_material_decoded(
        &mut self,
        face: GLenum,
        pname: GLenum,
        property: crate::state::lighting::MaterialProperty,
        values: [f32; 4],
    ) -> GlResult {
        if self.lists.compiling() {
            return self.compile(Command::Material(face, pname, values));
        }
        let faces = crate::state::lighting::faces_from_gl(face).ok_or(GlError::InvalidEnum)?;
        self.material_decoded(faces, property, values)
    }

    /// While compiling: record `command` without running it (array draws record their
    /// dereferenced vertices, and run as array draws in GL_COMPILE_AND_EXECUTE).
    pub fn record_only(&mut self, command: Command) {
        if let Some(list) = self.lists.compiling.as_mut() {
            match command {
                Command::Begin(_) => list.inside_begin = true,
                Command::End => list.inside_begin = false,
                _ => {}
            }
            list.commands.push(command);
        }
    }

    /// Whether the list being compiled (if any) is GL_COMPILE_AND_EXECUTE; true when none is.
    pub fn executes_commands(&self) -> bool {
        self.lists.compiling.as_ref().is_none_or(|c| c.execute)
    }

    #[inline(never)]
    fn compile(&mut self, command: Command) -> GlResult {
        let Some(list) = self.lists.compiling.as_mut() else {
            return self.execute(command);
        };
        match command {
            Command::Begin(_) => list.inside_begin = true,
            Command::End => list.inside_begin = false,
            _ => {}
        }
        list.commands.push(command);
        if list.execute {
            self.execute(command)
        } else {
            Ok(())
        }
    }

    /// Run one command. Always inlined: the per-vertex commands then never exist as an enum
    /// in memory on the immediate-mode path (storing a vertex's four floats one by one and
    /// loading them back as one vector stalled store forwarding).
    #[inline(always)]
    pub fn execute(&mut self, command: Command) -> GlResult {
        match command {
            Command::Vertex([x, y, z, w]) => {
                self.vertex(x, y, z, w);
                Ok(())
            }
            Command::Color3(rgb) => {
                self.color3(rgb);
                Ok(())
            }
            Command::Color4(rgba) => {
                self.color(rgba);
                Ok(())
            }
            Command::Normal(n) => {
                self.normal(n);
                Ok(())
            }
            _ => self.execute_state(command),
        }
    }

    #[inline(never)]
    fn execute_state(&mut self, command: Command) -> GlResult {
        match command {
            Command::Vertex(_) | Command::Color3(_) | Command::Color4(_) | Command::Normal(_) => {
                self.execute(command)
            }
            Command::Begin(mode) => self.begin(mode),
            Command::End => self.end(),
            Command::Rect([x1, y1, x2, y2]) => self.rect(x1, y1, x2, y2),
            Command::Enable(cap) => self.set_enabled(cap, true),
            Command::Disable(cap) => self.set_enabled(cap, false),
            Command::Hint(target, mode) => self.hint(target, mode),
            Command::MatrixMode(mode) => self.matrix_mode(mode),
            Command::LoadIdentity => self.load_identity(),
            Command::LoadMatrix(m) => self.load_matrix(&m),
            Command::MultMatrix(m) => self.mult_matrix(&m),
            Command::PushMatrix => self.push_matrix(),
            Command::PopMatrix => self.pop_matrix(),
            Command::Translate([x, y, z]) => self.translate(x, y, z),
            Command::Rotate([a, x, y, z]) => self.rotate(a, x, y, z),
            Command::Scale([x, y, z]) => self.scale(x, y, z),
            Command::Frustum([l, r, b, t, n, f]) => self.frustum(l, r, b, t, n, f),
            Command::Ortho([l, r, b, t, n, f]) => self.ortho(l, r, b, t, n, f),
            Command::Viewport([x, y, w, h]) => self.viewport(x, y, w, h),
            Command::DepthRange(n, f) => self.depth_range(n, f),
            Command::ClearColor([r, g, b, a]) => self.clear_color(r, g, b, a),
            Command::ClearDepth(d) => self.clear_depth(d),
            Command::ClearStencil(s) => self.clear_stencil(s),
            Command::Clear(mask) => self.clear(mask),
            Command::ColorMask(mask) => self.color_mask(mask),
            Command::DepthMask(on) => self.depth_mask(on),
            Command::DepthFunc(func) => self.depth_func(func),
            Command::StencilMask(mask) => self.stencil_mask(mask),
            Command::Scissor([x, y, w, h]) => self.scissor(x, y, w, h),
            Command::FrontFace(mode) => self.front_face(mode),
            Command::CullFace(mode) => self.cull_face(mode),
            Command::PolygonMode(face, mode) => self.polygon_mode(face, mode),
            Command::ShadeModel(mode) => self.shade_model(mode),
            Command::LineWidth(w) => self.line_width(w),
            Command::PointSize(s) => self.point_size(s),
            Command::Light(light, pname, p) => self.light(light, pname, &p),
            Command::LightInt(light, pname, p) => self.light_int(light, pname, &p),
            Command::LightModel(pname, p) => self.light_model(pname, &p),
            Command::LightModelInt(pname, p) => self.light_model_int(pname, &p),
            Command::Material(face, pname, p) => self.material(face, pname, &p),
            Command::MaterialInt(face, pname, p) => self.material_int(face, pname, &p),
            Command::ColorMaterial(face, mode) => self.color_material(face, mode),
            Command::CallList(name) => self.call_list(name),
            Command::CallListOffset(offset) => self.call_list(self.lists.base.wrapping_add(offset)),
            Command::ListBase(base) => {
                self.lists.base = base;
                Ok(())
            }
            Command::PushAttrib(mask) => self.push_attrib(mask),
            Command::PopAttrib => self.pop_attrib(),
            Command::Fog(pname, p) => self.fog(pname, &p),
            Command::AlphaFunc(func, reference) => self.alpha_func(func, reference),
            Command::BlendFunc([sr, dr, sa, da]) => self.blend_func(sr, dr, sa, da),
            Command::BlendColor(rgba) => self.blend_color(rgba),
            Command::BlendEquation(rgb, alpha) => self.blend_equation(rgb, alpha),
            Command::StencilFunc(func, reference, mask) => self.stencil_func(func, reference, mask),
            Command::StencilOp([fail, zfail, zpass]) => self.stencil_op(fail, zfail, zpass),
            Command::LogicOp(op) => self.logic_op(op),
            Command::PolygonOffset(factor, units) => self.polygon_offset(factor, units),
            Command::ClipPlane(plane, eq) => self.clip_plane(plane, eq),
            Command::LineStipple(factor, pattern) => self.line_stipple(factor, pattern),
            // Only a list holds the pattern: `call_list` runs this command itself.
            Command::PolygonStipple(_) => Err(GlError::InvalidOperation),
            Command::DrawBuffer(buffer) => self.color_buffer(false, buffer),
            Command::ReadBuffer(buffer) => self.color_buffer(true, buffer),
        }
    }

    /// glPolygonStipple with the pattern unpacked (at call time, with the unpack state of
    /// then, as Mesa compiles it): recorded with its pattern in the list's table while a list
    /// is being compiled (and run too in GL_COMPILE_AND_EXECUTE), run otherwise.
    pub fn submit_polygon_stipple(&mut self, rows: [u32; 32]) -> GlResult {
        let Some(list) = self.lists.compiling.as_mut() else {
            return self.polygon_stipple(rows);
        };
        let index = u32::try_from(list.stipples.len()).map_err(|_| GlError::OutOfMemory)?;
        list.stipples.push(rows);
        list.commands.push(Command::PolygonStipple(index));
        if list.execute {
            self.polygon_stipple(rows)
        } else {
            Ok(())
        }
    }

    // ---- the list name space ------------------------------------------------------------

    /// glGenLists: `range` consecutive unused names, reserved (Mesa makes them empty lists,
    /// so glIsList is true for them); 0 when `range` is 0.
    pub fn gen_lists(&mut self, range: i32) -> GlResult<u32> {
        self.outside_begin_end()?;
        if range < 0 {
            return Err(GlError::InvalidValue);
        }
        if range == 0 {
            return Ok(0);
        }
        let range = range as u32;
        let mut first = 1u32;
        loop {
            let end = first.checked_add(range).ok_or(GlError::OutOfMemory)?;
            match (first..end).find(|n| self.lists.lists.contains_key(n)) {
                Some(used) => first = used + 1,
                None => break,
            }
        }
        for name in first..first + range {
            self.lists.lists.insert(name, Arc::new(List::default()));
        }
        Ok(first)
    }

    /// glDeleteLists.
    pub fn delete_lists(&mut self, list: u32, range: i32) -> GlResult {
        self.outside_begin_end()?;
        if range < 0 {
            return Err(GlError::InvalidValue);
        }
        if range > 0 && self.lists.lists.len() < range as usize {
            let end = list.saturating_add(range as u32);
            self.lists.lists.retain(|&n, _| n < list || n >= end);
        } else {
            for i in 0..range as u32 {
                self.lists.lists.remove(&list.wrapping_add(i));
            }
        }
        Ok(())
    }

    /// glIsList.
    pub fn is_list(&self, list: u32) -> GlResult<bool> {
        self.outside_begin_end()?;
        Ok(list != 0 && self.lists.lists.contains_key(&list))
    }

    /// glNewList.
    pub fn new_list(&mut self, list: u32, mode: GLenum) -> GlResult {
        self.outside_begin_end()?;
        if list == 0 {
            return Err(GlError::InvalidValue);
        }
        if mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE {
            return Err(GlError::InvalidEnum);
        }
        if self.lists.compiling() {
            return Err(GlError::InvalidOperation);
        }
        // Mesa draws what immediate mode buffered and resets its vertex format here (even
        // when only current attributes are pending), so a glColor3f after the list writes
        // alpha 1 (measured on OSMesa; `c_tests/scenes/color_size_quirk.c`).
        self.immediate.flush_current();
        self.flush_vertices();
        self.lists.compiling = Some(Compiling {
            name: list,
            execute: mode == GL_COMPILE_AND_EXECUTE,
            commands: Vec::new(),
            stipples: Vec::new(),
            inside_begin: false,
        });
        Ok(())
    }

    /// glEndList.
    pub fn end_list(&mut self) -> GlResult {
        self.outside_begin_end()?;
        // Mesa accepts a glEndList inside a compiled glBegin (the list replays what it has).
        let Some(compiled) = self.lists.compiling.take() else {
            return Err(GlError::InvalidOperation);
        };
        let list = List::new(compiled.commands, compiled.stipples);
        self.lists.lists.insert(compiled.name, Arc::new(list));
        Ok(())
    }

    /// glGet of the list state: GL_LIST_INDEX, GL_LIST_MODE, GL_LIST_BASE,
    /// GL_MAX_LIST_NESTING; None for other pnames.
    pub fn list_value(&self, pname: GLenum) -> Option<i64> {
        let compiling = self.lists.compiling.as_ref();
        Some(match pname {
            GL_LIST_INDEX => compiling.map_or(0, |c| c.name as i64),
            GL_LIST_MODE => match compiling {
                Some(c) if !c.execute => GL_COMPILE as i64,
                Some(_) => GL_COMPILE_AND_EXECUTE as i64,
                None => 0,
            },
            GL_LIST_BASE => self.lists.base as i64,
            GL_MAX_LIST_NESTING => MAX_LIST_NESTING as i64,
            _ => return None,
        })
    }

    // ---- execution --------------------------------------------------------------------

    /// glCallList: an undefined list does nothing, nor does nesting deeper than
    /// GL_MAX_LIST_NESTING. Errors of the list's commands are recorded as they run.
    pub fn call_list(&mut self, name: u32) -> GlResult {
        if self.lists.depth >= MAX_LIST_NESTING {
            return Ok(());
        }
        let Some(list) = self.lists.lists.get(&name).cloned() else {
            return Ok(());
        };
        self.lists.depth += 1;
        for segment in &list.segments {
            match *segment {
                Segment::Command(i) => {
                    let result = match list.commands[i] {
                        Command::PolygonStipple(k) => {
                            self.polygon_stipple(list.stipples[k as usize])
                        }
                        command => self.execute(command),
                    };
                    self.record(result);
                }
                Segment::Node(start, end) => self.play_node(&list.commands[start..end]),
            }
        }
        self.lists.depth -= 1;
        Ok(())
    }

    /// glCallLists with names already decoded (the list base is added here).
    pub fn call_lists(&mut self, names: &[u32]) -> GlResult {
        if self.lists.compiling() {
            for &name in names {
                self.compile(Command::CallListOffset(name))?;
            }
            return Ok(());
        }
        let base = self.lists.base;
        for &name in names {
            self.call_list(base.wrapping_add(name))?;
        }
        Ok(())
    }

    /// Replay a vertex node as Mesa draws it (see the module comment). Inside an open
    /// glBegin (a list called between glBegin and glEnd) Mesa loops the calls back through
    /// immediate mode, and so do we.
    fn play_node(&mut self, commands: &[Command]) {
        if self.in_begin_end() {
            for &command in commands {
                let result = self.execute(command);
                self.record(result);
            }
            return;
        }
        // Mesa draws what immediate mode has buffered before the node's draws.
        self.flush_vertices();
        let mut prims: Vec<NodePrim> = Vec::new();
        let mut open: Option<NodePrim> = None;
        let mut materials = self.state.lighting.materials;
        let mut any_material = false;
        for &command in commands {
            match command {
                Command::Vertex(position) => {
                    if let Some(prim) = open.as_mut() {
                        prim.vertices.push(ObjVertex {
                            position,
                            color: self.state.current.color,
                            normal: self.state.current.normal,
                        });
                        prim.materials.push(materials);
                    }
                }
                Command::Color3([r, g, b]) => self.state.current.color = [r, g, b, 1.0],
                Command::Color4(rgba) => self.state.current.color = rgba,
                Command::Normal(n) => self.state.current.normal = n,
                Command::Begin(_) | Command::Rect(_) if open.is_some() => {
                    self.record(Err(GlError::InvalidOperation));
                }
                Command::Begin(mode) => {
                    if crate::pipeline::Primitive::from_gl(mode).is_none() {
                        self.record(Err(GlError::InvalidEnum));
                    } else {
                        open = Some(NodePrim {
                            mode,
                            vertices: Vec::new(),
                            materials: Vec::new(),
                        });
                    }
                }
                Command::End => match open.take() {
                    Some(prim) => prims.push(prim),
                    None => self.record(Err(GlError::InvalidOperation)),
                },
                Command::Rect([x1, y1, x2, y2]) => {
                    let corners = [[x1, y1], [x2, y1], [x2, y2], [x1, y2]];
                    let vertices = corners
                        .map(|[x, y]| ObjVertex {
                            position: [x, y, 0.0, 1.0],
                            color: self.state.current.color,
                            normal: self.state.current.normal,
                        })
                        .to_vec();
                    prims.push(NodePrim {
                        mode: GL_QUADS,
                        vertices,
                        materials: vec![materials; 4],
                    });
                }
                Command::Material(..) | Command::MaterialInt(..) => {
                    let (face, pname, p) = match command {
                        Command::MaterialInt(face, pname, p) => {
                            (face, pname, lighting::material_int_values(pname, &p))
                        }
                        Command::Material(face, pname, p) => (face, pname, p),
                        _ => unreachable!(),
                    };
                    match self.material_update(face, pname, &p) {
                        Ok((mask, values)) => {
                            any_material = true;
                            for (f, material) in materials.iter_mut().enumerate() {
                                material.set(mask[f], values);
                            }
                        }
                        Err(e) => self.record(Err(e)),
                    }
                }
                _ => {}
            }
        }
        if let Some(prim) = open {
            // A list ending inside glBegin/glEnd: Mesa draws what it has.
            prims.push(prim);
        }
        self.draw_node_prims(prims, any_material);
        self.state.lighting.materials = materials;
        if self.state.lighting.color_material.enabled {
            self.state
                .lighting
                .track_current_color(self.state.current.color);
        }
    }

    /// Merge a node's primitives into Mesa's draws and draw them as indexed draws.
    fn draw_node_prims(&mut self, prims: Vec<NodePrim>, any_material: bool) {
        let mut draws: Vec<NodePrim> = Vec::new();
        for mut prim in prims {
            let count = prim.vertices.len() as u32;
            if count == 0 {
                continue;
            }
            prim.mode = vertex_attrib::converted_mode(prim.mode, count);
            trim_to_whole(&mut prim);
            if prim.vertices.is_empty() {
                continue;
            }
            if let Some(last) = draws.last_mut()
                && last.mode == prim.mode
                && matches!(
                    prim.mode,
                    GL_POINTS | GL_LINES | GL_TRIANGLES | GL_TRIANGLE_STRIP | GL_QUADS
                )
            {
                if prim.mode == GL_TRIANGLE_STRIP {
                    // Mesa joins strips with degenerate triangles: the same triangles.
                    strip_to_triangles(last);
                    strip_to_triangles(&mut prim);
                    last.mode = GL_TRIANGLES;
                }
                last.vertices.append(&mut prim.vertices);
                last.materials.append(&mut prim.materials);
                continue;
            }
            draws.push(prim);
        }
        let filled = self.state.polygon_mode == [GL_FILL, GL_FILL];
        for mut draw in draws {
            // Indexed smooth quads split along v1–v3 on both routes: as triangles, exact
            // when polygons are filled (otherwise the draw module's route splits them so).
            if draw.mode == GL_QUADS && filled {
                quads_to_triangles(&mut draw);
            }
            let Some(primitive) = crate::pipeline::Primitive::from_gl(draw.mode) else {
                continue;
            };
            let changes = if any_material {
                material_changes(&draw.materials, self.state.lighting.materials)
            } else {
                Vec::new()
            };
            let first = draw.materials.first().copied();
            let saved = self.state.lighting.materials;
            if let Some(first) = first
                && any_material
            {
                self.state.lighting.materials = first;
            }
            crate::pipeline::draw(
                &self.state,
                &mut self.framebuffer,
                primitive,
                &draw.vertices,
                &changes,
            );
            self.state.lighting.materials = saved;
            self.rendered = true;
        }
    }

    /// Draw `vertices` as one array draw (glDrawArrays / glDrawElements): Mesa first draws
    /// what immediate mode buffered, then issues one draw, whose route is its own. `indexed`
    /// draws split smooth quads along v1–v3.
    pub fn draw_array_vertices(&mut self, mode: GLenum, vertices: Vec<ObjVertex>, indexed: bool) {
        self.flush_vertices();
        let materials = self.state.lighting.materials;
        let mut prim = NodePrim {
            mode,
            vertices,
            materials: Vec::new(),
        };
        // Mesa renders count-short primitives as nothing, and does not convert them.
        trim_to_whole(&mut prim);
        if prim.vertices.is_empty() {
            self.array_vertices = prim.vertices;
            return;
        }
        if indexed && mode == GL_QUADS && self.state.polygon_mode == [GL_FILL, GL_FILL] {
            prim.materials = vec![materials; prim.vertices.len()];
            quads_to_triangles(&mut prim);
        }
        if let Some(primitive) = crate::pipeline::Primitive::from_gl(prim.mode) {
            crate::pipeline::draw(
                &self.state,
                &mut self.framebuffer,
                primitive,
                &prim.vertices,
                &[],
            );
        }
        self.array_vertices = prim.vertices;
        self.rendered = true;
    }
}

/// Drop the vertices that do not make a whole primitive of an independent mode.
fn trim_to_whole(prim: &mut NodePrim) {
    let n = prim.vertices.len();
    let keep = match prim.mode {
        GL_LINES => n - n % 2,
        GL_TRIANGLES => n - n % 3,
        GL_QUADS => n - n % 4,
        _ => n,
    };
    prim.vertices.truncate(keep);
    if prim.materials.len() > keep {
        prim.materials.truncate(keep);
    }
}

/// Rebuild `prim` from `order`, indices into its vertices.
fn reorder(prim: &mut NodePrim, order: &[usize]) {
    prim.vertices = order.iter().map(|&i| prim.vertices[i]).collect();
    if !prim.materials.is_empty() {
        prim.materials = order.iter().map(|&i| prim.materials[i]).collect();
    }
}

/// A triangle strip as the independent triangles llvmpipe makes of it (odd ones with their
/// first two vertices swapped), which both routes share.
fn strip_to_triangles(prim: &mut NodePrim) {
    if prim.mode != GL_TRIANGLE_STRIP {
        return;
    }
    let n = prim.vertices.len();
    let mut order = Vec::with_capacity(n.saturating_sub(2) * 3);
    for i in 2..n {
        let odd = i & 1;
        order.extend_from_slice(&[i + odd - 2, i - odd - 1, i]);
    }
    reorder(prim, &order);
    prim.mode = GL_TRIANGLES;
}

/// Quads as the triangles (v0, v1, v3), (v1, v2, v3).
fn quads_to_triangles(prim: &mut NodePrim) {
    let mut order = Vec::with_capacity(prim.vertices.len() / 4 * 6);
    for q in 0..prim.vertices.len() / 4 {
        let v = 4 * q;
        order.extend_from_slice(&[v, v + 1, v + 3, v + 1, v + 2, v + 3]);
    }
    reorder(prim, &order);
    prim.mode = GL_TRIANGLES;
}

/// The material changes that give each vertex its own materials, starting from the first
/// vertex's (only the attributes that differ, so a per-vertex shininess shows only when the
/// list set one).
fn material_changes(per_vertex: &[[Material; 2]], _current: [Material; 2]) -> Vec<MaterialChange> {
    use crate::state::lighting::{
        MATERIAL_AMBIENT, MATERIAL_DIFFUSE, MATERIAL_EMISSION, MATERIAL_FRESNEL_F0,
        MATERIAL_ROUGHNESS, MATERIAL_SHININESS, MATERIAL_SPECULAR,
    };
    let mut changes = Vec::new();
    let Some(mut previous) = per_vertex.first().copied() else {
        return changes;
    };
    for (i, m) in per_vertex.iter().enumerate().skip(1) {
        if *m == previous {
            continue;
        }
        for face in 0..2 {
            let (a, b) = (&previous[face], &m[face]);
            let mut mask = [0u8; 2];
            let mut push = |bits: u8, values: [f32; 4], changes: &mut Vec<MaterialChange>| {
                mask = [0; 2];
                mask[face] = bits;
                changes.push(MaterialChange {
                    vertex: i as u32,
                    mask,
                    values,
                });
            };
            if a.ambient != b.ambient {
                push(MATERIAL_AMBIENT, b.ambient, &mut changes);
            }
            if a.diffuse != b.diffuse {
                push(MATERIAL_DIFFUSE, b.diffuse, &mut changes);
            }
            if a.specular != b.specular {
                push(MATERIAL_SPECULAR, b.specular, &mut changes);
            }
            if a.emission != b.emission {
                push(MATERIAL_EMISSION, b.emission, &mut changes);
            }
            if a.shininess != b.shininess {
                push(
                    MATERIAL_SHININESS,
                    [b.shininess, 0.0, 0.0, 0.0],
                    &mut changes,
                );
            }
            if a.roughness != b.roughness {
                push(
                    MATERIAL_ROUGHNESS,
                    [b.roughness, 0.0, 0.0, 0.0],
                    &mut changes,
                );
            }
            if a.fresnel_f0 != b.fresnel_f0 {
                push(
                    MATERIAL_FRESNEL_F0,
                    [b.fresnel_f0, 0.0, 0.0, 0.0],
                    &mut changes,
                );
            }
        }
        previous = *m;
    }
    changes
}
