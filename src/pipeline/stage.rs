//! The primitive stage between assembly and the rasterizer: flat-shading colour copy, trivial
//! accept/reject by outcodes, clipping, and for batches on Mesa's draw-pipeline route the
//! float-area cull, two-sided colour selection and polygon modes (fill, line, point) of the
//! draw module's cull/twoside/unfilled stages.

use super::assemble::{AssemblySink, EDGE_01, EDGE_12, EDGE_20};
use super::clip::{ClippedPolygon, MAX_USER_PLANES, PolyVertex, UserPlanes, clip_line};
use super::lighting::PixelLighting;
use super::viewport::ViewportTransform;
use super::{ClipVertex, Primitive};
use crate::enums::*;
use crate::raster::setup::{self, position_finite};
use crate::raster::{CullMode, RasterPlan, TargetDraw, WindowVertex};
use crate::state::State;
use crate::types::GLenum;

/// Where finished primitives go: the rasterizer, or a recorder in tests.
pub(crate) trait RasterSink {
    /// A filled triangle. `flat_from`: a flat triangle whose colours are still to be taken
    /// from this vertex (otherwise the vertices carry the colours to draw).
    fn triangle(&mut self, v: [&WindowVertex; 3], flat_from: Option<&WindowVertex>);
    /// [`RasterSink::triangle`] for finite vertices that setup can take, already snapped
    /// ([`crate::raster::setup::snap_narrow`]), of non-zero snapped area and a facing the
    /// plan does not cull (`ccw`: counter-clockwise in GL window coordinates).
    #[inline]
    fn snapped_triangle(
        &mut self,
        v: [&WindowVertex; 3],
        flat_from: Option<&WindowVertex>,
        snapped: [[i32; 2]; 3],
        ccw: bool,
    ) {
        let _ = (snapped, ccw);
        self.triangle(v, flat_from);
    }
    fn line(&mut self, v: &[WindowVertex; 2]);
    fn point(&mut self, v: &WindowVertex);
    /// The batch's per-pixel lighting when its triangles are lit with GL_PHONG_WIN.
    fn per_pixel_lighting(&self) -> Option<&PixelLighting> {
        None
    }
}

/// The real sink: set-up primitives recorded into a render target's tile bins. GL_PHONG_WIN
/// triangles are lit per pixel and drawn at once, after the recorded work (so in order).
pub(crate) struct TargetSink<'a> {
    pub draw: TargetDraw<'a>,
    /// GL_PHONG_WIN with lighting: triangles are lit per pixel with this.
    pub phong: Option<&'a PixelLighting>,
}

impl RasterSink for TargetSink<'_> {
    #[inline]
    fn triangle(&mut self, v: [&WindowVertex; 3], flat_from: Option<&WindowVertex>) {
        match self.phong {
            // (Per-pixel lighting is never flat.)
            Some(lighting) => self.draw.phong_triangle(lighting, &[*v[0], *v[1], *v[2]]),
            None => self
                .draw
                .triangle_refs(v[0], v[1], v[2], flat_from.unwrap_or(v[0])),
        }
    }
    #[inline]
    fn snapped_triangle(
        &mut self,
        v: [&WindowVertex; 3],
        flat_from: Option<&WindowVertex>,
        snapped: [[i32; 2]; 3],
        ccw: bool,
    ) {
        if self.phong.is_some() {
            return self.triangle(v, flat_from);
        }
        let provoking = flat_from.unwrap_or(v[0]);
        self.draw
            .snapped_triangle_refs(v[0], v[1], v[2], provoking, snapped, ccw);
    }
    #[inline]
    fn line(&mut self, v: &[WindowVertex; 2]) {
        self.draw.line(v);
    }
    #[inline]
    fn point(&mut self, v: &WindowVertex) {
        self.draw.point(v);
    }
    fn per_pixel_lighting(&self) -> Option<&PixelLighting> {
        self.phong
    }
}

/// glPolygonMode for one winding.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum PolygonMode {
    Fill,
    Line,
    Point,
}

impl PolygonMode {
    fn from_gl(mode: GLenum) -> PolygonMode {
        match mode {
            GL_LINE => PolygonMode::Line,
            GL_POINT => PolygonMode::Point,
            _ => PolygonMode::Fill,
        }
    }
}

/// Per-draw decisions of the primitive stage, derived once from the state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct StageConfig {
    pub viewport: ViewportTransform,
    /// GL_FLAT: copy the provoking vertex's colours into the whole primitive.
    pub flat: bool,
    /// Triangles take the draw module's pipeline route (decomposition with edge flags,
    /// clipping, float-area stages) instead of going straight to llvmpipe's setup.
    pub draw_pipeline: bool,
    /// The draw module's cull stage runs: facing from the float window area, zero area dropped.
    pub float_cull: bool,
    pub cull: CullMode,
    pub front_ccw: bool,
    /// Any polygon mode other than fill (so facing picks the mode).
    pub unfilled: bool,
    /// Polygon mode of counter-clockwise (GL, y up) and clockwise triangles.
    pub mode_ccw: PolygonMode,
    pub mode_cw: PolygonMode,
    /// The draw module, not the rasterizer, picks the back colours by the float area.
    pub float_two_side: bool,
    /// Enabled user clip planes in clip space (set by the caller; outcodes say which apply).
    pub user_planes: UserPlanes,
    /// GL_LINE_STIPPLE: the draw module's stipple stage cuts lines into their "on" runs
    /// (pattern, repeat factor).
    pub line_stipple: Option<(u16, u32)>,
    /// Every line restarts the stipple pattern (GL_LINES; strips and loops restart once).
    pub stipple_reset_per_line: bool,
}

impl StageConfig {
    /// Mirror of how llvmpipe splits rasterizer state between itself and the draw module
    /// (`lp_state_rasterizer.c`, `draw_pipe_validate.c`): with unfilled polygons, smooth or
    /// stippled primitives the draw module also takes two-sided lighting and polygon offset,
    /// and then triangles always run its pipeline. Otherwise only a clipped vertex does.
    pub(crate) fn new(
        state: &State,
        plan: &RasterPlan,
        primitive: Primitive,
        viewport: ViewportTransform,
        any_clipped: bool,
    ) -> StageConfig {
        let front = PolygonMode::from_gl(state.polygon_mode[0]);
        let back = PolygonMode::from_gl(state.polygon_mode[1]);
        let unfilled = front != PolygonMode::Fill || back != PolygonMode::Fill;
        let caps = &state.caps;
        let draw_takes_more = unfilled
            || caps.point_smooth
            || caps.line_smooth
            || caps.line_stipple
            || caps.polygon_stipple;
        let offset =
            caps.polygon_offset_fill || caps.polygon_offset_line || caps.polygon_offset_point;
        let float_two_side = draw_takes_more && plan.two_side;
        let need_det = unfilled || float_two_side || (draw_takes_more && offset);
        let draw_pipeline = primitive.is_polygonal() && (need_det || any_clipped);
        let (mode_ccw, mode_cw) = if plan.front_ccw {
            (front, back)
        } else {
            (back, front)
        };
        StageConfig {
            viewport,
            flat: plan.flat,
            draw_pipeline,
            float_cull: draw_pipeline && (need_det || plan.cull != CullMode::None),
            cull: plan.cull,
            front_ccw: plan.front_ccw,
            unfilled,
            mode_ccw,
            mode_cw,
            float_two_side,
            user_planes: [[0.0; 4]; MAX_USER_PLANES],
            line_stipple: caps.line_stipple.then(|| {
                let f = &state.fragment;
                (f.line_stipple_pattern, f.line_stipple_factor.max(1) as u32)
            }),
            stipple_reset_per_line: primitive == Primitive::Lines,
        }
    }
}

/// The snapped positions of a batch's window vertices into `out` (one per vertex), when all
/// of them are finite and setup takes them on its narrow path; false (and `out` unspecified)
/// otherwise.
pub(crate) fn snap_batch(window: &[WindowVertex], out: &mut Vec<[i32; 2]>) -> bool {
    out.clear();
    out.resize(window.len(), [0; 2]);
    crate::raster::setup::snap_narrow_batch(window, out)
}

/// Setup's first test of a direct-route triangle of snapped vertices `s`: its facing
/// (counter-clockwise in GL window coordinates), or None when its area is zero or the plan
/// culls that facing (about half of a closed mesh's triangles).
#[inline]
pub(crate) fn kept_facing(config: &StageConfig, s: [[i32; 2]; 3]) -> Option<bool> {
    let (xs, ys) = (s.map(|p| i64::from(p[0])), s.map(|p| i64::from(p[1])));
    let sign = setup::narrow_area_sign(xs, ys);
    let ccw = sign > 0;
    (sign != 0 && !setup::culls(config.cull, ccw == config.front_ccw)).then_some(ccw)
}

/// The triangles of a direct-route batch whose vertices all snapped, assembled and
/// culled as [`PrimitiveStage`] does it, listed for the draw thread: the vertices in the
/// order assembled (the last is the provoking one) and the facing.
pub(crate) struct TriangleList<'a> {
    pub config: &'a StageConfig,
    pub snapped: &'a [[i32; 2]],
    pub triangles: &'a mut Vec<([u32; 3], bool)>,
}

impl AssemblySink for TriangleList<'_> {
    fn point(&mut self, _: u32) {}
    fn line(&mut self, _: [u32; 2]) {}
    #[inline]
    fn triangle(&mut self, v: [u32; 3], _: u8) {
        let s = v.map(|i| self.snapped[i as usize]);
        if let Some(ccw) = kept_facing(self.config, s) {
            self.triangles.push((v, ccw));
        }
    }
}

/// Give `v` the colours of `provoking` (flat shading, both faces, primary and secondary).
#[inline]
fn take_colors(v: &mut WindowVertex, provoking: &WindowVertex) {
    v.color = provoking.color;
    v.specular = provoking.specular;
}

/// Twice the signed window area as the draw module's cull stage computes it: e = v0 − v2,
/// f = v1 − v2, det = e.x·f.y − e.y·f.x. In memory orientation (y down) negative means
/// counter-clockwise in GL window coordinates.
#[inline]
pub(crate) fn float_det(v: &[WindowVertex; 3]) -> f32 {
    let ex = v[0].x - v[2].x;
    let ey = v[0].y - v[2].y;
    let fx = v[1].x - v[2].x;
    let fy = v[1].y - v[2].y;
    ex * fy - ey * fx
}

/// The stipple stage's interpolation: every attribute linearly in window space.
fn screen_interp(t: f32, a: &WindowVertex, b: &WindowVertex) -> WindowVertex {
    let lerp = |p: f32, q: f32| p + t * (q - p);
    let lerp4 = |p: [f32; 4], q: [f32; 4]| core::array::from_fn(|i| lerp(p[i], q[i]));
    WindowVertex {
        x: lerp(a.x, b.x),
        y: lerp(a.y, b.y),
        z: lerp(a.z, b.z),
        inv_w: lerp(a.inv_w, b.inv_w),
        color: [lerp4(a.color[0], b.color[0]), lerp4(a.color[1], b.color[1])],
        specular: [
            lerp4(a.specular[0], b.specular[0]),
            lerp4(a.specular[1], b.specular[1]),
        ],
        fog: lerp(a.fog, b.fog),
        phong: super::clip::interpolate_phong(t, &a.phong, &b.phong),
    }
}

/// Runs assembled primitives of one batch through clipping and the polygon stages into `R`.
pub(crate) struct PrimitiveStage<'a, R: RasterSink> {
    config: &'a StageConfig,
    vertices: &'a [ClipVertex],
    window: &'a [WindowVertex],
    outcodes: &'a [u16],
    raster: &'a mut R,
    polygon: &'a mut ClippedPolygon,
    /// The stipple stage's counter (whole pixels along the major axis since the last reset).
    stipple_counter: u32,
    /// For the direct path, when every window vertex is finite and setup can take it: their
    /// snapped positions (worked out once per vertex, instead of per triangle for each of
    /// its vertices).
    snapped: Option<&'a [[i32; 2]]>,
}

impl<'a, R: RasterSink> PrimitiveStage<'a, R> {
    pub(crate) fn new(
        config: &'a StageConfig,
        vertices: &'a [ClipVertex],
        window: &'a [WindowVertex],
        outcodes: &'a [u16],
        polygon: &'a mut ClippedPolygon,
        raster: &'a mut R,
        snapped: Option<&'a [[i32; 2]]>,
    ) -> Self {
        PrimitiveStage {
            config,
            vertices,
            window,
            outcodes,
            raster,
            polygon,
            stipple_counter: 0,
            snapped: snapped.filter(|s| !config.draw_pipeline && s.len() == window.len()),
        }
    }

    /// A line to the rasterizer, through the stipple stage when line stipple is on: the
    /// line is walked one pixel of its major axis at a time, and each run of "on" pattern
    /// bits becomes a sub-line with attributes interpolated linearly in window space.
    fn emit_line(&mut self, v: &[WindowVertex; 2], reset: bool) {
        let Some((pattern, factor)) = self.config.line_stipple else {
            self.raster.line(v);
            return;
        };
        if reset {
            self.stipple_counter = 0;
        }
        let dx = (v[0].x - v[1].x).abs();
        let dy = (v[0].y - v[1].y).abs();
        let length = dx.max(dy);
        // The pattern advances by whole pixels: the length rounded up (0 when not finite).
        let steps = if length.is_finite() {
            length.ceil() as u32
        } else {
            0
        };
        let counter = self.stipple_counter;
        let bit = |i: u32| pattern & (1 << ((counter.wrapping_add(i) / factor) & 0xf)) != 0;
        let mut start = 0.0f32;
        let mut on = false;
        for i in 0..steps {
            let result = bit(i);
            if result != on {
                if on {
                    if start != i as f32 {
                        self.emit_segment(v, start / length, i as f32 / length);
                    }
                } else {
                    start = i as f32;
                }
                on = result;
            }
        }
        if on && start < length {
            self.emit_segment(v, start / length, 1.0);
        }
        self.stipple_counter = self.stipple_counter.wrapping_add(steps);
    }

    fn emit_segment(&mut self, v: &[WindowVertex; 2], t0: f32, t1: f32) {
        let mut segment = *v;
        if t0 > 0.0 {
            segment[0] = screen_interp(t0, &v[0], &v[1]);
        }
        if t1 < 1.0 {
            segment[1] = screen_interp(t1, &v[0], &v[1]);
        }
        self.raster.line(&segment);
    }

    fn poly_vertex(&self, index: u32, window: WindowVertex) -> PolyVertex {
        PolyVertex {
            clip: self.vertices[index as usize].clip,
            window,
            vertex_edge: true,
        }
    }

    /// A triangle after clipping, on the draw-pipeline route: the cull, twoside and unfilled
    /// stages. `edges` are the primitive's edge flags, `vertex_edges` the per-vertex ones.
    fn finish_triangle(&mut self, mut v: [WindowVertex; 3], edges: u8, vertex_edges: [bool; 3]) {
        if !v.iter().all(position_finite) {
            return;
        }
        let config = self.config;
        let mut mode = PolygonMode::Fill;
        if config.float_cull {
            let det = float_det(&v);
            if det == 0.0 {
                return;
            }
            let ccw = det < 0.0;
            let front = ccw == config.front_ccw;
            let culled = match config.cull {
                CullMode::None => false,
                CullMode::Front => front,
                CullMode::Back => !front,
                CullMode::FrontAndBack => true,
            };
            if culled {
                return;
            }
            if config.unfilled {
                // The unfilled stage's own test: det >= 0 is clockwise.
                mode = if det >= 0.0 {
                    config.mode_cw
                } else {
                    config.mode_ccw
                };
            }
            if config.float_two_side {
                // The twoside stage puts the visible face's colours in the front slot; both
                // slots get them so the rasterizer's own facing decision cannot differ.
                let face = usize::from(!front);
                for vertex in &mut v {
                    let (color, specular) = (vertex.color[face], vertex.specular[face]);
                    vertex.color = [color, color];
                    vertex.specular = [specular, specular];
                }
            }
        }
        match mode {
            PolygonMode::Fill => {
                self.stipple_counter = 0;
                self.raster.triangle([&v[0], &v[1], &v[2]], None)
            }
            PolygonMode::Line => {
                // The unfilled stage's edge order: v2→v0, v0→v1, v1→v2.
                if edges & EDGE_20 != 0 && vertex_edges[2] {
                    self.emit_line(&[v[2], v[0]], false);
                }
                if edges & EDGE_01 != 0 && vertex_edges[0] {
                    self.emit_line(&[v[0], v[1]], false);
                }
                if edges & EDGE_12 != 0 && vertex_edges[1] {
                    self.emit_line(&[v[1], v[2]], false);
                }
            }
            PolygonMode::Point => {
                // A vertex is drawn when the edge starting there is drawn.
                for (i, flag) in [EDGE_01, EDGE_12, EDGE_20].into_iter().enumerate() {
                    if edges & flag != 0 && vertex_edges[i] {
                        self.raster.point(&v[i]);
                    }
                }
            }
        }
    }

    /// Clip triangle `v` and emit the polygon as a fan from its first vertex, each triangle
    /// ordered (p[i-1], p[i], p[0]) so p[0] is last (provoking), with edge flags as the
    /// clipper's emit_poly sets them.
    fn clip_and_finish(&mut self, v: [u32; 3], w: [WindowVertex; 3], edges: u8, clipmask: u16) {
        let poly = [
            self.poly_vertex(v[0], w[0]),
            self.poly_vertex(v[1], w[1]),
            self.poly_vertex(v[2], w[2]),
        ];
        let edge_in = [
            edges & EDGE_01 != 0,
            edges & EDGE_12 != 0,
            edges & EDGE_20 != 0,
        ];
        if !self.polygon.clip_triangle(
            &poly,
            edge_in,
            clipmask,
            &self.config.viewport,
            &self.config.user_planes,
        ) {
            return;
        }
        let n = self.polygon.len();
        for i in 2..n {
            let polygon = &*self.polygon;
            let mut flags = EDGE_01;
            if i == 2 && polygon.edge(0) {
                flags |= EDGE_20;
            }
            if !polygon.edge(i - 1) {
                flags &= !EDGE_01;
            }
            if i == n - 1 && polygon.edge(i) {
                flags |= EDGE_12;
            }
            let (a, b, c) = (polygon.vertex(i - 1), polygon.vertex(i), polygon.vertex(0));
            let triangle = [a.window, b.window, c.window];
            let vertex_edges = [a.vertex_edge, b.vertex_edge, c.vertex_edge];
            self.finish_triangle(triangle, flags, vertex_edges);
        }
    }
}

impl<R: RasterSink> AssemblySink for PrimitiveStage<'_, R> {
    #[inline]
    fn point(&mut self, v: u32) {
        // Points are culled, never clipped, when their centre is outside the view volume.
        if self.outcodes[v as usize] != 0 {
            return;
        }
        let vertex = &self.window[v as usize];
        if position_finite(vertex) {
            self.raster.point(vertex);
        }
    }

    #[inline]
    fn line(&mut self, v: [u32; 2]) {
        let mut w = [self.window[v[0] as usize], self.window[v[1] as usize]];
        if self.config.flat {
            let provoking = w[1];
            take_colors(&mut w[0], &provoking);
        }
        let codes = [self.outcodes[v[0] as usize], self.outcodes[v[1] as usize]];
        let reset = self.config.stipple_reset_per_line;
        if codes[0] | codes[1] == 0 {
            if w.iter().all(position_finite) {
                self.emit_line(&w, reset);
            }
            return;
        }
        if codes[0] & codes[1] != 0 {
            return;
        }
        let (a, b) = (self.poly_vertex(v[0], w[0]), self.poly_vertex(v[1], w[1]));
        if let Some(clipped) = clip_line(
            &a,
            &b,
            codes,
            &self.config.viewport,
            &self.config.user_planes,
        ) && clipped.iter().all(position_finite)
        {
            self.emit_line(&clipped, reset);
        }
    }

    #[inline]
    fn triangle(&mut self, v: [u32; 3], edges: u8) {
        if !self.config.draw_pipeline {
            // Straight to llvmpipe's setup: no vertex of the batch is outside. The vertices
            // are borrowed, not copied; a flat triangle's colours come from the provoking
            // (last) vertex.
            let w = [
                &self.window[v[0] as usize],
                &self.window[v[1] as usize],
                &self.window[v[2] as usize],
            ];
            let flat_from = self.config.flat.then_some(w[2]);
            if let Some(snapped) = self.snapped {
                let s = [
                    snapped[v[0] as usize],
                    snapped[v[1] as usize],
                    snapped[v[2] as usize],
                ];
                // Setup's first test, done here once: triangles of zero area or a culled
                // facing (about half of a closed mesh's) go no further, and setup takes the
                // facing of the others.
                let Some(ccw) = kept_facing(self.config, s) else {
                    return;
                };
                self.raster.snapped_triangle(w, flat_from, s, ccw);
            } else if w.into_iter().all(position_finite) {
                self.raster.triangle(w, flat_from);
            }
            return;
        }
        let mut w = [
            self.window[v[0] as usize],
            self.window[v[1] as usize],
            self.window[v[2] as usize],
        ];
        if self.config.flat {
            let provoking = w[2];
            take_colors(&mut w[0], &provoking);
            take_colors(&mut w[1], &provoking);
        }
        let codes = [
            self.outcodes[v[0] as usize],
            self.outcodes[v[1] as usize],
            self.outcodes[v[2] as usize],
        ];
        let any = codes[0] | codes[1] | codes[2];
        if any == 0 {
            self.finish_triangle(w, edges, [true; 3]);
        } else if codes[0] & codes[1] & codes[2] == 0 {
            self.clip_and_finish(v, w, edges, any);
        }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// Records what would have been rasterized.
    #[derive(Clone, Debug, Default)]
    pub(crate) struct RasterRecorder {
        pub triangles: Vec<[WindowVertex; 3]>,
        pub lines: Vec<[WindowVertex; 2]>,
        pub points: Vec<WindowVertex>,
    }

    impl RasterSink for RasterRecorder {
        fn triangle(&mut self, v: [&WindowVertex; 3], flat_from: Option<&WindowVertex>) {
            // As drawn: a flat triangle with the provoking vertex's colours throughout.
            let mut t = [*v[0], *v[1], *v[2]];
            if let Some(provoking) = flat_from {
                for vertex in &mut t {
                    take_colors(vertex, provoking);
                }
            }
            self.triangles.push(t);
        }
        fn line(&mut self, v: &[WindowVertex; 2]) {
            self.lines.push(*v);
        }
        fn point(&mut self, v: &WindowVertex) {
            self.points.push(*v);
        }
    }

    fn window_vertex(x: f32, y: f32, front: f32, back: f32) -> WindowVertex {
        WindowVertex {
            x,
            y,
            z: 0.5,
            inv_w: 1.0,
            color: [[front, 0.0, 0.0, 1.0], [back, 0.0, 0.0, 1.0]],
            specular: [[0.0; 4]; 2],
            fog: 0.0,
            phong: Default::default(),
        }
    }

    fn config(state: &State, primitive: Primitive) -> StageConfig {
        let fb = crate::raster::Framebuffer::new(100, 100, 0, 0);
        let plan = state.raster_plan(&fb);
        let viewport = ViewportTransform::new(&state.viewport, state.depth_range, 100);
        StageConfig::new(state, &plan, primitive, viewport, false)
    }

    /// Run one already-transformed triangle through `finish_triangle`.
    fn finish(config: &StageConfig, v: [WindowVertex; 3], edges: u8) -> RasterRecorder {
        let mut recorder = RasterRecorder::default();
        let mut polygon = ClippedPolygon::default();
        let mut stage =
            PrimitiveStage::new(config, &[], &[], &[], &mut polygon, &mut recorder, None);
        stage.finish_triangle(v, edges, [true; 3]);
        recorder
    }

    // Counter-clockwise in GL (y up) is clockwise in memory rows (y down): det < 0.
    fn ccw_triangle(front: f32, back: f32) -> [WindowVertex; 3] {
        [
            window_vertex(10.0, 90.0, front, back),
            window_vertex(90.0, 90.0, front, back),
            window_vertex(50.0, 10.0, front, back),
        ]
    }

    #[test]
    fn float_det_is_negative_for_gl_counter_clockwise() {
        assert!(float_det(&ccw_triangle(0.0, 0.0)) < 0.0);
        let [a, b, c] = ccw_triangle(0.0, 0.0);
        assert!(float_det(&[b, a, c]) > 0.0);
    }

    /// On the direct route, a snapped triangle reaches the rasterizer exactly when setup
    /// would keep it (culling off and every cull mode, both front faces, both windings and
    /// zero area).
    #[test]
    fn direct_triangles_reach_the_rasterizer_when_setup_keeps_them() {
        let [a, b, c] = ccw_triangle(1.0, 0.0);
        let cases = [[a, b, c], [b, a, c], [a, b, a]];
        for (cull_face, mode) in [(false, GL_BACK), (true, GL_BACK), (true, GL_FRONT)]
            .into_iter()
            .chain([(true, GL_FRONT_AND_BACK)])
        {
            for front_face in [GL_CCW, GL_CW] {
                let mut state = State::new(100, 100);
                state.caps.cull_face = cull_face;
                state.cull_face_mode = mode;
                state.front_face = front_face;
                let config = config(&state, Primitive::Triangles);
                let fb = crate::raster::Framebuffer::new(100, 100, 0, 0);
                let plan = state.raster_plan(&fb);
                for v in cases {
                    let mut snapped = Vec::new();
                    assert!(snap_batch(&v, &mut snapped));
                    let (outcodes, mut polygon) = ([0u16; 3], ClippedPolygon::default());
                    let mut recorder = RasterRecorder::default();
                    let mut stage = PrimitiveStage::new(
                        &config,
                        &[],
                        &v,
                        &outcodes,
                        &mut polygon,
                        &mut recorder,
                        Some(&snapped),
                    );
                    stage.triangle([0, 1, 2], EDGE_01 | EDGE_12 | EDGE_20);
                    let xs = [0, 1, 2].map(|i| i64::from(snapped[i][0]));
                    let ys = [0, 1, 2].map(|i| i64::from(snapped[i][1]));
                    let mut out = crate::raster::SetupTriangle::default();
                    let kept = setup::setup_snapped_triangle_into(
                        &mut out,
                        &plan,
                        [&v[0], &v[1], &v[2]],
                        &v[2],
                        setup::clip_rect(&plan, 100, 100),
                        xs,
                        ys,
                        true,
                    );
                    let what = format!("cull {cull_face} {mode:#x} front {front_face:#x}");
                    assert_eq!(recorder.triangles.len(), usize::from(kept), "{what}");
                }
            }
        }
    }

    #[test]
    fn fill_mode_needs_no_pipeline_unless_clipped() {
        let state = State::new(100, 100);
        let config = config(&state, Primitive::Triangles);
        assert!(!config.draw_pipeline && !config.float_cull && !config.unfilled);
        let fb = crate::raster::Framebuffer::new(100, 100, 0, 0);
        let plan = state.raster_plan(&fb);
        let clipped = StageConfig::new(&state, &plan, Primitive::Quads, config.viewport, true);
        assert!(clipped.draw_pipeline && !clipped.float_cull);
        let lines = StageConfig::new(&state, &plan, Primitive::Lines, config.viewport, true);
        assert!(!lines.draw_pipeline);
    }

    #[test]
    fn line_mode_draws_flagged_edges_in_unfilled_order() {
        let mut state = State::new(100, 100);
        state.polygon_mode = [GL_LINE, GL_LINE];
        let config = config(&state, Primitive::Triangles);
        assert!(config.draw_pipeline && config.float_cull && config.unfilled);
        let v = ccw_triangle(1.0, 0.0);
        let recorder = finish(&config, v, EDGE_01 | EDGE_12 | EDGE_20);
        let ends: Vec<[(f32, f32); 2]> = recorder
            .lines
            .iter()
            .map(|l| l.map(|p| (p.x, p.y)))
            .collect();
        let xy = v.map(|p| (p.x, p.y));
        assert_eq!(ends, vec![[xy[2], xy[0]], [xy[0], xy[1]], [xy[1], xy[2]]]);
        assert!(recorder.triangles.is_empty());
        // Unflagged (interior) edges are skipped.
        let recorder = finish(&config, v, EDGE_01 | EDGE_20);
        assert_eq!(recorder.lines.len(), 2);
    }

    #[test]
    fn point_mode_draws_vertices_that_start_a_flagged_edge() {
        let mut state = State::new(100, 100);
        state.polygon_mode = [GL_POINT, GL_POINT];
        let config = config(&state, Primitive::Quads);
        let v = ccw_triangle(1.0, 0.0);
        let recorder = finish(&config, v, EDGE_01 | EDGE_20);
        let xs: Vec<f32> = recorder.points.iter().map(|p| p.x).collect();
        assert_eq!(xs, vec![v[0].x, v[2].x]);
    }

    #[test]
    fn facing_picks_the_polygon_mode_and_float_culling_applies() {
        let mut state = State::new(100, 100);
        state.polygon_mode = [GL_FILL, GL_LINE];
        let front = ccw_triangle(1.0, 0.0);
        let [a, b, c] = front;
        let back = [b, a, c];
        let config_ccw = config(&state, Primitive::Triangles);
        assert_eq!(
            finish(&config_ccw, front, EDGE_01 | EDGE_12 | EDGE_20)
                .triangles
                .len(),
            1
        );
        assert_eq!(
            finish(&config_ccw, back, EDGE_01 | EDGE_12 | EDGE_20)
                .lines
                .len(),
            3
        );
        // glFrontFace(GL_CW) swaps which winding is front.
        state.front_face = GL_CW;
        let config_cw = config(&state, Primitive::Triangles);
        assert_eq!(
            finish(&config_cw, front, EDGE_01 | EDGE_12 | EDGE_20)
                .lines
                .len(),
            3
        );
        assert_eq!(
            finish(&config_cw, back, EDGE_01 | EDGE_12 | EDGE_20)
                .triangles
                .len(),
            1
        );
        // Culling back faces in float removes the line-mode back face.
        state.front_face = GL_CCW;
        state.caps.cull_face = true;
        state.cull_face_mode = GL_BACK;
        let culling = config(&state, Primitive::Triangles);
        let recorder = finish(&culling, back, EDGE_01 | EDGE_12 | EDGE_20);
        assert!(recorder.lines.is_empty() && recorder.triangles.is_empty());
        assert_eq!(
            finish(&culling, front, EDGE_01 | EDGE_12 | EDGE_20)
                .triangles
                .len(),
            1
        );
        // Zero area is dropped by the draw module's cull stage.
        let degenerate = [a, a, c];
        assert!(
            finish(&culling, degenerate, EDGE_01 | EDGE_12 | EDGE_20)
                .triangles
                .is_empty()
        );
    }

    #[test]
    fn two_sided_unfilled_primitives_show_the_colour_of_their_face() {
        let mut state = State::new(100, 100);
        state.polygon_mode = [GL_LINE, GL_LINE];
        state.lighting.enabled = true;
        state.lighting.model.two_side = true;
        let config = config(&state, Primitive::Triangles);
        assert!(config.float_two_side);
        let front = ccw_triangle(0.25, 0.75);
        let [a, b, c] = front;
        let recorder = finish(&config, [b, a, c], EDGE_01 | EDGE_12 | EDGE_20);
        assert_eq!(recorder.lines.len(), 3);
        for line in &recorder.lines {
            for v in line {
                assert_eq!(v.color[0][0], 0.75, "back colour in the front slot");
                assert_eq!(v.color[1][0], 0.75);
            }
        }
        let recorder = finish(&config, front, EDGE_01 | EDGE_12 | EDGE_20);
        assert!(
            recorder
                .lines
                .iter()
                .flatten()
                .all(|v| v.color[0][0] == 0.25 && v.color[1][0] == 0.25)
        );
        // Without unfilled polygons the rasterizer does the selection itself.
        state.polygon_mode = [GL_FILL, GL_FILL];
        let filled = self::config(&state, Primitive::Triangles);
        assert!(!filled.float_two_side && !filled.draw_pipeline);
    }
}
