//! The vertex stage, run once per batch over all vertices: object position to clip space with
//! the premultiplied projection × modelview, colours lit or clamped, then each vertex's
//! outcode and window position. Plain loops over flat arrays; on an AVX2+FMA host the position,
//! outcode and window loops run eight vertices at a time (`simd`, the same bits).

use glam::Mat4;

#[cfg(target_arch = "x86_64")]
mod simd;

use super::clip::{ClippedPolygon, UserPlanes, outcode, user_outcode};
use super::viewport::ViewportTransform;
use super::{ClipVertex, ObjVertex, lighting};
use crate::raster::WindowVertex;
use crate::state::State;
use crate::state::lighting::MaterialChange;

/// Per-vertex results of one batch, reused across draws so the steady state never allocates.
#[derive(Clone, Debug, Default)]
pub struct Scratch {
    pub(crate) vertices: Vec<ClipVertex>,
    pub(crate) window: Vec<WindowVertex>,
    pub(crate) outcodes: Vec<u16>,
    pub(crate) polygon: ClippedPolygon,
    /// The window vertices' snapped positions (see `stage::snap_batch`).
    pub(crate) snapped: Vec<[i32; 2]>,
}

/// The position transform of the fixed-function vertex program: clip = x·C0 + y·C1 + z·C2 +
/// w·C3 with C the columns of P·MV, accumulated left to right with separate multiplies and
/// adds (llvmpipe lowers ffma, so nothing is fused).
#[inline(always)]
pub(crate) fn clip_position(columns: &[[f32; 4]; 4], position: [f32; 4]) -> [f32; 4] {
    let [x, y, z, w] = position;
    let mut clip = [0.0f32; 4];
    for (row, out) in clip.iter_mut().enumerate() {
        let mut sum = x * columns[0][row];
        sum += y * columns[1][row];
        sum += z * columns[2][row];
        sum += w * columns[3][row];
        *out = sum;
    }
    clip
}

/// The matrix Mesa premultiplies on the CPU for the position transform (P · MV, in f32).
pub(crate) fn model_view_projection(state: &State) -> Mat4 {
    *state.matrices.projection() * *state.matrices.modelview()
}

/// Clamp a colour to [0, 1] per component; NaN becomes 0 rather than travelling on.
#[inline]
fn clamp_color(color: [f32; 4]) -> [f32; 4] {
    color.map(|c| if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) })
}

/// Estimated work (in unlit vertices) below which a batch stays on the calling thread:
/// starting a worker costs about as much as transforming a few thousand vertices.
/// `FIXEDGL_VERTEX_MIN_WORK` overrides it (tests set 0 to split every batch).
const PARALLEL_MIN_WORK: usize = 16 * 1024;

/// How the vertex stage may run: threads to split a batch over, the work from which it splits,
/// and whether the vector loops may be used (they give the same bits).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StageOptions {
    pub threads: usize,
    pub min_work: usize,
    pub simd: bool,
}

impl StageOptions {
    /// `FIXEDGL_THREADS`, `FIXEDGL_VERTEX_MIN_WORK` and `FIXEDGL_SIMD` (each read once).
    pub fn from_env() -> StageOptions {
        static MIN_WORK: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
        StageOptions {
            threads: crate::threads::thread_count(),
            min_work: crate::threads::env_usize(
                &MIN_WORK,
                "FIXEDGL_VERTEX_MIN_WORK",
                PARALLEL_MIN_WORK,
            ),
            simd: crate::simd::avx2(),
        }
    }
}

/// Per-batch constants of the vertex stage, shared read-only by the threads running parts.
struct BatchConstants<'a> {
    columns: [[f32; 4]; 4],
    /// AVX2 + FMA loops for positions, outcodes and window positions.
    vector: bool,
    lighting: Option<lighting::BatchLighting>,
    changes: &'a [MaterialChange],
    viewport: &'a ViewportTransform,
    user_planes: &'a (UserPlanes, u8),
    /// The modelview's third row for the fog coordinate, when fog needs it.
    fog_row: Option<[f32; 4]>,
}

/// The vertex stage's work for `n` vertices under `state`: n x (1 + 2 x enabled lights).
pub(crate) fn vertex_work(state: &State, n: usize) -> usize {
    let lights = if state.lighting.enabled {
        state.lighting.lights.iter().filter(|l| l.enabled).count()
    } else {
        0
    };
    n.saturating_mul(1 + 2 * lights)
}

/// Run the vertex stage over `vertices` into `scratch`; returns the OR of all outcodes
/// (non-zero when some vertex lies outside the view volume, which sends the whole batch through
/// the draw module's pipeline in Mesa).
///
/// `first` is the index in its batch of `vertices[0]` (a part of a batch run on its own:
/// `material_changes` are the whole batch's, indexed in it).
pub(crate) fn run(
    state: &State,
    vertices: &[ObjVertex],
    first: usize,
    material_changes: &[MaterialChange],
    viewport: &ViewportTransform,
    user_planes: &(UserPlanes, u8),
    scratch: &mut Scratch,
) -> u16 {
    run_with(
        state,
        vertices,
        first,
        material_changes,
        viewport,
        user_planes,
        scratch,
        StageOptions::from_env(),
    )
}

/// [`run`] under explicit options. Every vertex's results depend on that vertex (and the
/// glMaterial calls before it) only, so a batch split into contiguous parts on several threads
/// gives the bytes of one thread.
#[allow(clippy::too_many_arguments)]
pub(crate) fn run_with(
    state: &State,
    vertices: &[ObjVertex],
    first: usize,
    material_changes: &[MaterialChange],
    viewport: &ViewportTransform,
    user_planes: &(UserPlanes, u8),
    scratch: &mut Scratch,
    options: StageOptions,
) -> u16 {
    let n = vertices.len();
    fit(&mut scratch.vertices, n);
    fit(&mut scratch.outcodes, n);
    fit(&mut scratch.window, n);
    let fog = state.caps.fog && state.fragment.fog.coord_src == crate::enums::GL_FRAGMENT_DEPTH;
    let batch = BatchConstants {
        columns: model_view_projection(state).to_cols_array_2d(),
        vector: options.simd && crate::simd::avx2_fma(),
        lighting: state
            .lighting
            .enabled
            .then(|| lighting::BatchLighting::new(state, material_changes, options.simd)),
        changes: material_changes,
        viewport,
        user_planes,
        fog_row: fog.then(|| {
            let m = state.matrices.modelview().to_cols_array();
            [m[2], m[6], m[10], m[14]]
        }),
    };
    let work = vertex_work(state, n);
    // Each part gets at least half the threshold's work, so that many cores do not turn a
    // batch into parts too small to pay for their threads.
    let threads = if work >= options.min_work {
        let parts = work / (options.min_work / 2).max(1);
        options.threads.min(parts).clamp(1, n.max(1))
    } else {
        1
    };
    let Scratch {
        vertices: clip,
        window,
        outcodes,
        ..
    } = scratch;
    if threads <= 1 {
        return batch.part(vertices, first, clip, outcodes, window);
    }
    // Parts of whole eight-vertex chunks keep the vector loops' partial chunk at the batch's
    // end (each lane computes its own vertex, so the bits do not depend on where parts start).
    let part = n.div_ceil(threads).next_multiple_of(8);
    let mut any = 0u16;
    let mut unstarted = Vec::new();
    std::thread::scope(|scope| {
        let mut workers = Vec::with_capacity(threads);
        let (mut clip, mut outcodes, mut window) =
            (&mut clip[..], &mut outcodes[..], &mut window[..]);
        let mut start = 0;
        while n - start > part {
            let (c, c_rest) = clip.split_at_mut(part);
            let (o, o_rest) = outcodes.split_at_mut(part);
            let (w, w_rest) = window.split_at_mut(part);
            (clip, outcodes, window) = (c_rest, o_rest, w_rest);
            let batch = &batch;
            let part_vertices = &vertices[start..start + part];
            let spawned = std::thread::Builder::new().spawn_scoped(scope, move || {
                batch.part(part_vertices, first + start, c, o, w)
            });
            match spawned {
                Ok(worker) => workers.push(worker),
                // No thread to be had: this part runs on the calling thread after the others.
                Err(_) => unstarted.push(start),
            }
            start += part;
        }
        any |= batch.part(&vertices[start..], first + start, clip, outcodes, window);
        for worker in workers {
            any |= worker
                .join()
                .unwrap_or_else(|panic| std::panic::resume_unwind(panic));
        }
    });
    for start in unstarted {
        let end = start + part;
        any |= batch.part(
            &vertices[start..end],
            first + start,
            &mut clip[start..end],
            &mut outcodes[start..end],
            &mut window[start..end],
        );
    }
    any
}

/// The vertex stage alone for a buffer `fb_height` rows tall, under explicit options (for
/// tests and measurements); returns the OR of the outcodes. Results are in `scratch`.
#[doc(hidden)]
pub fn vertex_stage(
    state: &State,
    vertices: &[ObjVertex],
    material_changes: &[MaterialChange],
    fb_height: usize,
    options: StageOptions,
    scratch: &mut Scratch,
) -> u16 {
    let viewport = ViewportTransform::new(&state.viewport, state.depth_range, fb_height);
    let user_planes = super::clip::user_planes(state);
    run_with(
        state,
        vertices,
        0,
        material_changes,
        &viewport,
        &user_planes,
        scratch,
        options,
    )
}

impl Scratch {
    /// The last batch's clip-space vertices and colours.
    pub fn clip_vertices(&self) -> &[ClipVertex] {
        &self.vertices
    }

    /// The last batch's window positions, colours and fog coordinates.
    pub fn window_vertices(&self) -> &[WindowVertex] {
        &self.window
    }

    /// The last batch's outcodes.
    pub fn outcodes(&self) -> &[u16] {
        &self.outcodes
    }
}

/// `v` with exactly `n` elements, growing only when it must (every element is then written).
fn fit<T: Copy + Default>(v: &mut Vec<T>, n: usize) {
    if v.len() < n {
        v.resize(n, T::default());
    } else {
        v.truncate(n);
    }
}

impl BatchConstants<'_> {
    /// The vertex stage of the batch's vertices `start..start + vertices.len()` into the
    /// equally long output slices; returns the OR of their outcodes.
    fn part(
        &self,
        vertices: &[ObjVertex],
        start: usize,
        clip: &mut [ClipVertex],
        outcodes: &mut [u16],
        window: &mut [WindowVertex],
    ) -> u16 {
        let unlit = self.lighting.is_none();
        if self.vector {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: the host has AVX2 and FMA.
            unsafe {
                if unlit {
                    simd::clip_positions::<true>(&self.columns, vertices, clip)
                } else {
                    simd::clip_positions::<false>(&self.columns, vertices, clip)
                }
            };
        } else {
            for (out, vertex) in clip.iter_mut().zip(vertices) {
                *out = ClipVertex {
                    clip: clip_position(&self.columns, vertex.position),
                    color: [[0.0; 4]; 2],
                    specular: [[0.0; 4]; 2],
                };
            }
        }

        if let Some(lighting) = &self.lighting {
            lighting.light_part(vertices, self.changes, start, clip);
        } else if !self.vector {
            // (The vector loop above has stored the clamped colours.)
            for (out, vertex) in clip.iter_mut().zip(vertices) {
                let color = clamp_color(vertex.color);
                out.color = [color, color];
            }
        }

        let (viewport, user_planes) = (self.viewport, self.user_planes);
        #[cfg(target_arch = "x86_64")]
        let any = if self.vector && user_planes.1 == 0 {
            // SAFETY: the host has AVX2 and FMA.
            unsafe { simd::window(clip, viewport, outcodes, window) }
        } else if self.vector {
            // SAFETY: the host has AVX2 and FMA.
            unsafe { window_fma(clip, viewport, user_planes, outcodes, window) }
        } else {
            window_body(clip, viewport, user_planes, outcodes, window)
        };
        #[cfg(not(target_arch = "x86_64"))]
        let any = window_body(clip, viewport, user_planes, outcodes, window);

        if let Some(row) = self.fog_row {
            fog_coordinates(row, vertices, window);
        }
        any
    }
}

/// [`window_body`] compiled for an FMA host: the viewport's fused multiply-add becomes one
/// instruction instead of a libm `fmaf` call (both round once: the same bits). Nothing else
/// fuses, as Rust never contracts a separate multiply and add.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn window_fma(
    clip: &[ClipVertex],
    viewport: &ViewportTransform,
    user_planes: &(UserPlanes, u8),
    outcodes: &mut [u16],
    window: &mut [WindowVertex],
) -> u16 {
    window_body(clip, viewport, user_planes, outcodes, window)
}

/// Outcodes and window positions of clip vertices; returns the OR of the outcodes.
/// Plain loops (no closures) so that all of it is compiled with the caller's features.
#[inline(always)]
fn window_body(
    clip: &[ClipVertex],
    viewport: &ViewportTransform,
    user_planes: &(UserPlanes, u8),
    outcodes: &mut [u16],
    window: &mut [WindowVertex],
) -> u16 {
    let (planes, enabled) = user_planes;
    let mut any = 0u16;
    for ((vertex, code_out), out) in clip.iter().zip(outcodes.iter_mut()).zip(window.iter_mut()) {
        let mut code = outcode(vertex.clip);
        if *enabled != 0 {
            code |= user_outcode(vertex.clip, planes, *enabled);
        }
        any |= code;
        *code_out = code;
        let [x, y, z, inv_w] = viewport.window_fused(vertex.clip);
        *out = WindowVertex {
            x,
            y,
            z,
            inv_w,
            color: vertex.color,
            specular: vertex.specular,
            fog: 0.0,
            phong: Default::default(),
        };
    }
    any
}

/// GL_PHONG_WIN's per-pixel lighting inputs of each vertex (lighting normal, eye position,
/// materials) and its colour as given, for colour material.
pub(crate) fn per_pixel_inputs(
    lighting: &lighting::PixelLighting,
    vertices: &[ObjVertex],
    material_changes: &[MaterialChange],
    window: &mut [WindowVertex],
) {
    lighting.vertex_inputs(vertices, material_changes, |i, inputs| {
        window[i].phong = crate::raster::phong::PhongAttributes {
            normal: inputs.normal,
            eye: inputs.eye,
            color: vertices[i].color,
            material: inputs.material,
        };
    });
}

/// The fixed-function vertex program's fog coordinate: |z_eye|, z_eye being the dot product
/// of the position with the modelview's third row `row`, left to right (GL_FRAGMENT_DEPTH; a
/// glFogCoord source is 0, the current fog coordinate we do not track).
fn fog_coordinates(row: [f32; 4], vertices: &[ObjVertex], window: &mut [WindowVertex]) {
    for (out, vertex) in window.iter_mut().zip(vertices) {
        let [x, y, z, w] = vertex.position;
        let eye_z = x * row[0] + y * row[1] + z * row[2] + w * row[3];
        out.fog = eye_z.abs();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::matrix;

    const NONE: (UserPlanes, u8) = (super::super::clip::NO_PLANES, 0);

    #[test]
    fn position_transform_is_column_accumulation() {
        let m = matrix::translation(1.0, 2.0, 3.0) * matrix::scaling(2.0, 3.0, 4.0);
        let clip = clip_position(&m.to_cols_array_2d(), [1.0, 1.0, 1.0, 1.0]);
        assert_eq!(clip, [3.0, 5.0, 7.0, 1.0]);
    }

    #[test]
    fn position_transform_does_not_fuse() {
        // x*c0 rounds before the add: 1+2^-12 squared is not representable.
        let e = 1.0 + f32::EPSILON * 2048.0;
        let columns = [
            [e, 0.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0, 0.0],
            [0.0; 4],
            [0.0; 4],
        ];
        let clip = clip_position(&columns, [e, 1.0 + 2.0 * f32::EPSILON * 2048.0, 0.0, 0.0]);
        let separate = (e * e) - (1.0 + 2.0 * f32::EPSILON * 2048.0);
        assert_eq!(clip[0], separate);
    }

    #[test]
    #[cfg(target_arch = "x86_64")]
    fn fma_window_loop_gives_the_plain_loop_bits() {
        if !(std::arch::is_x86_feature_detected!("fma")
            && std::arch::is_x86_feature_detected!("avx2"))
        {
            return;
        }
        let special = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            1e-40,
            1e30,
            f32::INFINITY,
            f32::NAN,
            -3.5,
        ];
        let mut x = 0x9e37_79b9u32;
        let mut next = move || {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            x
        };
        let mut scratch = Scratch::default();
        for i in 0..4000 {
            let v = next();
            let c = if v % 8 == 0 {
                special[(v >> 8) as usize % special.len()]
            } else {
                (v >> 8) as f32 / (1u32 << 24) as f32 * 6.0 - 3.0
            };
            let mut clip = [c; 4];
            for value in &mut clip {
                if next() % 5 != 0 {
                    *value = (next() >> 8) as f32 / (1u32 << 24) as f32 * 4.0 - 2.0;
                }
            }
            if i % 3 == 0 {
                clip[3] = clip[3].abs() + 0.1;
            }
            scratch.vertices.push(ClipVertex {
                clip,
                ..ClipVertex::default()
            });
        }
        let state = State::new(333, 77);
        let viewport = ViewportTransform::new(&state.viewport, [0.0, 1.0], 77);
        let planes = (super::super::clip::NO_PLANES, 0);
        let n = scratch.vertices.len();
        fit(&mut scratch.outcodes, n);
        fit(&mut scratch.window, n);
        let Scratch {
            vertices: clip,
            window,
            outcodes,
            ..
        } = &mut scratch;
        let any_plain = window_body(clip, &viewport, &planes, outcodes, window);
        let plain = (outcodes.clone(), window.clone());
        // SAFETY: AVX2 and FMA checked above.
        let any_fused = unsafe { window_fma(clip, &viewport, &planes, outcodes, window) };
        assert_eq!(any_plain, any_fused);
        assert_eq!(plain.0, scratch.outcodes);
        for (a, b) in plain.1.iter().zip(&scratch.window) {
            let bits = |w: &WindowVertex| [w.x, w.y, w.z, w.inv_w].map(f32::to_bits);
            assert_eq!(bits(a), bits(b));
        }
    }

    /// The bits of `x`, every NaN as the same quiet NaN.
    fn nan_as_one(x: f32) -> u32 {
        if x.is_nan() { 0x7fc0_0000 } else { x.to_bits() }
    }

    #[test]
    #[cfg(target_arch = "x86_64")]
    fn vector_positions_outcodes_and_window_give_the_scalar_bits() {
        if !(std::arch::is_x86_feature_detected!("fma")
            && std::arch::is_x86_feature_detected!("avx2"))
        {
            return;
        }
        let special = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            1e-40,
            -1e-40,
            1e30,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
            -3.5,
        ];
        let mut x = 0x1357_9bdfu32;
        let mut next = move || {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            x
        };
        let value = |next: &mut dyn FnMut() -> u32| {
            let v = next();
            if v.is_multiple_of(9) {
                special[(v >> 8) as usize % special.len()]
            } else {
                (v >> 8) as f32 / (1u32 << 24) as f32 * 6.0 - 3.0
            }
        };
        let state = State::new(333, 77);
        let viewport = ViewportTransform::new(&state.viewport, [0.0, 1.0], 77);
        let planes = (super::super::clip::NO_PLANES, 0);
        for round in 0..200 {
            let columns: [[f32; 4]; 4] =
                core::array::from_fn(|_| core::array::from_fn(|_| value(&mut next)));
            let n = 1 + round % 41;
            let vertices: Vec<ObjVertex> = (0..n)
                .map(|_| ObjVertex {
                    position: core::array::from_fn(|_| value(&mut next)),
                    color: core::array::from_fn(|_| value(&mut next)),
                    normal: [0.0; 3],
                })
                .collect();
            let mut scalar = Scratch::default();
            for v in &vertices {
                scalar.vertices.push(ClipVertex {
                    clip: clip_position(&columns, v.position),
                    color: [[0.5; 4]; 2],
                    specular: [[0.25; 4]; 2],
                });
            }
            let mut vector = Scratch::default();
            fit(&mut vector.vertices, n);
            // SAFETY: AVX2 and FMA checked above.
            unsafe { simd::clip_positions::<false>(&columns, &vertices, &mut vector.vertices) };
            // NaNs as NaN, as below.
            let clip_bits = |s: &Scratch| -> Vec<[u32; 4]> {
                s.vertices.iter().map(|v| v.clip.map(nan_as_one)).collect()
            };
            assert_eq!(clip_bits(&scalar), clip_bits(&vector), "round {round}");
            let mut unlit = Scratch::default();
            fit(&mut unlit.vertices, n);
            // SAFETY: AVX2 and FMA checked above.
            unsafe { simd::clip_positions::<true>(&columns, &vertices, &mut unlit.vertices) };
            assert_eq!(clip_bits(&scalar), clip_bits(&unlit), "round {round}");
            for (v, out) in vertices.iter().zip(&unlit.vertices) {
                let c = clamp_color(v.color).map(f32::to_bits);
                assert_eq!(out.color.map(|f| f.map(f32::to_bits)), [c, c], "{v:?}");
                assert_eq!(out.specular, [[0.0; 4]; 2]);
            }

            vector.vertices = scalar.vertices.clone();
            for s in [&mut scalar, &mut vector] {
                fit(&mut s.outcodes, n);
                fit(&mut s.window, n);
            }
            let any_scalar = {
                let Scratch {
                    vertices: clip,
                    window,
                    outcodes,
                    ..
                } = &mut scalar;
                window_body(clip, &viewport, &planes, outcodes, window)
            };
            let Scratch {
                vertices: clip,
                window,
                outcodes,
                ..
            } = &mut vector;
            // SAFETY: AVX2 and FMA checked above.
            let any_vector = unsafe { simd::window(clip, &viewport, outcodes, window) };
            assert_eq!(any_scalar, any_vector, "round {round}");
            assert_eq!(scalar.outcodes, vector.outcodes, "round {round}");
            // NaNs compare as NaN: which operand's sign a NaN product keeps depends on the
            // operand order LLVM picks for the scalar multiply (such vertices are clipped away).
            let bits = |w: &WindowVertex| {
                (
                    [w.x, w.y, w.z, w.inv_w, w.fog].map(nan_as_one),
                    w.color,
                    w.specular,
                )
            };
            for (a, b) in scalar.window.iter().zip(&vector.window) {
                assert_eq!(bits(a), bits(b), "round {round}");
            }
            assert_eq!(scalar.window.len(), vector.window.len());
        }
    }

    #[test]
    #[cfg(target_arch = "x86_64")]
    fn vector_colour_clamp_gives_the_scalar_bits() {
        if !(std::arch::is_x86_feature_detected!("fma")
            && std::arch::is_x86_feature_detected!("avx2"))
        {
            return;
        }
        let values = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.5,
            1.0 + f32::EPSILON,
            1e-40,
            -1e-40,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
            -f32::NAN,
            f32::from_bits(0x7f80_0001),
            f32::from_bits(0xffff_ffff),
        ];
        for &a in &values {
            for &b in &values {
                let color = [a, b, -a, 1.0 - b];
                let vertex = ObjVertex {
                    position: [0.0, 0.0, 0.0, 1.0],
                    color,
                    normal: [0.0; 3],
                };
                let mut out = [ClipVertex::default()];
                // SAFETY: AVX2 and FMA checked above.
                unsafe { simd::clip_positions::<true>(&[[0.0; 4]; 4], &[vertex], &mut out) };
                let expected = clamp_color(color).map(f32::to_bits);
                assert_eq!(out[0].color[0].map(f32::to_bits), expected, "{color:?}");
                // The eight-vertex loop, not only the tail.
                let mut outs = [ClipVertex::default(); 8];
                // SAFETY: as above.
                unsafe { simd::clip_positions::<true>(&[[0.0; 4]; 4], &[vertex; 8], &mut outs) };
                for out in outs {
                    assert_eq!(out.color.map(|c| c.map(f32::to_bits)), [expected; 2]);
                }
            }
        }
    }

    #[test]
    fn unlit_colours_are_clamped_into_both_faces() {
        let state = State::new(8, 8);
        let viewport = ViewportTransform::new(&state.viewport, state.depth_range, 8);
        let mut scratch = Scratch::default();
        let vertex = ObjVertex {
            position: [0.0, 0.0, 0.0, 1.0],
            color: [2.0, -1.0, 0.5, f32::NAN],
            normal: [0.0; 3],
        };
        let any = run(&state, &[vertex], 0, &[], &viewport, &NONE, &mut scratch);
        assert_eq!(any, 0);
        let expected = [1.0, 0.0, 0.5, 0.0];
        assert_eq!(scratch.vertices[0].color, [expected, expected]);
        assert_eq!(scratch.window[0].color, [expected, expected]);
        assert_eq!(scratch.window[0].specular, [[0.0; 4]; 2]);
        assert_eq!(
            (
                scratch.window[0].x,
                scratch.window[0].y,
                scratch.window[0].z
            ),
            (4.0, 4.0, 0.5)
        );
    }

    #[test]
    fn outcodes_are_ored_over_the_batch() {
        let state = State::new(8, 8);
        let viewport = ViewportTransform::new(&state.viewport, state.depth_range, 8);
        let mut scratch = Scratch::default();
        let inside = ObjVertex {
            position: [0.5, 0.5, 0.0, 1.0],
            color: [1.0; 4],
            normal: [0.0; 3],
        };
        let right = ObjVertex {
            position: [2.0, 0.0, 0.0, 1.0],
            ..inside
        };
        assert_eq!(
            run(
                &state,
                &[inside, inside],
                0,
                &[],
                &viewport,
                &NONE,
                &mut scratch
            ),
            0
        );
        assert_ne!(
            run(
                &state,
                &[inside, right],
                0,
                &[],
                &viewport,
                &NONE,
                &mut scratch
            ),
            0
        );
        assert_eq!(scratch.outcodes, vec![0, 1]);
    }
}
