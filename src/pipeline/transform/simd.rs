//! The vertex stage's position work for eight vertices at a time with AVX2 and FMA: the clip
//! position (separate multiplies and adds, accumulated left to right as `clip_position`), the
//! view-volume outcode (unordered compares, as `outcode`) and the viewport's fused transform
//! (IEEE division, then one FMA per coordinate, as `window_fused`), so every lane gives the
//! scalar loop's bits. The last partial chunk runs the scalar code.

use std::arch::x86_64::*;

use super::super::clip::outcode;
use super::super::viewport::ViewportTransform;
use super::{ClipVertex, ObjVertex, WindowVertex, clip_position};
use crate::simd::transpose;

const LANES: usize = 8;

type V = __m256;

/// Quad `lane` (0..8) of transposed rows.
#[target_feature(enable = "avx2,fma")]
#[inline]
fn quad(rows: &[V; 4], lane: usize) -> [f32; 4] {
    let v = rows[lane % 4];
    let q = if lane < 4 {
        _mm256_castps256_ps128(v)
    } else {
        _mm256_extractf128_ps::<1>(v)
    };
    let mut out = [0.0f32; 4];
    // SAFETY: `out` holds four floats.
    unsafe { _mm_storeu_ps(out.as_mut_ptr(), q) };
    out
}

/// Eight quads (`get(j)` reads quad `j`) as four rows of eight lanes.
#[target_feature(enable = "avx2,fma")]
#[inline]
fn rows(get: impl Fn(usize) -> [f32; 4]) -> [V; 4] {
    // SAFETY: each quad is four floats.
    let load = |j: usize| unsafe { _mm_loadu_ps(get(j).as_ptr()) };
    transpose(core::array::from_fn(|j| {
        _mm256_set_m128(load(j + 4), load(j))
    }))
}

/// `clamp_color`: NaN to +0, below 0 to 0, above 1 to 1, everything else (-0 included)
/// unchanged; `max(0, c)` and `min(1, c)` return `c` when it is NaN or equal to the bound.
#[target_feature(enable = "avx2,fma")]
#[inline]
fn clamp_color(color: [f32; 4]) -> [f32; 4] {
    // SAFETY: `color` holds four floats.
    let c = unsafe { _mm_loadu_ps(color.as_ptr()) };
    let clamped = _mm_min_ps(_mm_set1_ps(1.0), _mm_max_ps(_mm_setzero_ps(), c));
    let result = _mm_andnot_ps(_mm_cmpunord_ps(c, c), clamped);
    let mut out = [0.0f32; 4];
    // SAFETY: `out` holds four floats.
    unsafe { _mm_storeu_ps(out.as_mut_ptr(), result) };
    out
}

/// `clip_position` of every vertex into the equally long `out`; colours zero, or with
/// `UNLIT` the vertex colour clamped into both faces (the unlit stage's colours).
#[target_feature(enable = "avx2,fma")]
pub(super) fn clip_positions<const UNLIT: bool>(
    columns: &[[f32; 4]; 4],
    vertices: &[ObjVertex],
    out: &mut [ClipVertex],
) {
    let color = |vertex: &ObjVertex| {
        if UNLIT {
            let c = clamp_color(vertex.color);
            [c, c]
        } else {
            [[0.0; 4]; 2]
        }
    };
    let out = &mut out[..vertices.len()];
    let mut chunks = vertices.chunks_exact(LANES);
    let mut outs = out.chunks_exact_mut(LANES);
    for (chunk, outs) in (&mut chunks).zip(&mut outs) {
        let [x, y, z, w] = rows(|j| chunk[j].position);
        let row = |r: usize| {
            let mut sum = _mm256_mul_ps(x, _mm256_set1_ps(columns[0][r]));
            sum = _mm256_add_ps(sum, _mm256_mul_ps(y, _mm256_set1_ps(columns[1][r])));
            sum = _mm256_add_ps(sum, _mm256_mul_ps(z, _mm256_set1_ps(columns[2][r])));
            _mm256_add_ps(sum, _mm256_mul_ps(w, _mm256_set1_ps(columns[3][r])))
        };
        let clip = transpose([row(0), row(1), row(2), row(3)]);
        for (lane, (out, vertex)) in outs.iter_mut().zip(chunk).enumerate() {
            *out = ClipVertex {
                clip: quad(&clip, lane),
                color: color(vertex),
                specular: [[0.0; 4]; 2],
            };
        }
    }
    for (vertex, out) in chunks.remainder().iter().zip(outs.into_remainder()) {
        *out = ClipVertex {
            clip: clip_position(columns, vertex.position),
            color: color(vertex),
            specular: [[0.0; 4]; 2],
        };
    }
}

/// `!(lhs <= rhs)`: true when either is NaN.
#[target_feature(enable = "avx2,fma")]
#[inline]
fn outside(lhs: V, rhs: V, bit: i32) -> __m256i {
    let m = _mm256_castps_si256(_mm256_cmp_ps::<_CMP_NLE_UQ>(lhs, rhs));
    _mm256_and_si256(m, _mm256_set1_epi32(bit))
}

/// Outcodes (view volume only: no user planes) and window positions of `vertices` into the
/// equally long `outcodes` and `window`; returns the OR of the outcodes.
#[target_feature(enable = "avx2,fma")]
pub(super) fn window(
    vertices: &[ClipVertex],
    viewport: &ViewportTransform,
    outcodes: &mut [u16],
    window: &mut [WindowVertex],
) -> u16 {
    let n = vertices.len();
    let (outcodes, window) = (&mut outcodes[..n], &mut window[..n]);
    let zero = _mm256_setzero_ps();
    let one = _mm256_set1_ps(1.0);
    let mut any = _mm256_setzero_si256();
    let mut chunks = vertices.chunks_exact(LANES);
    let mut code_chunks = outcodes.chunks_exact_mut(LANES);
    let mut window_chunks = window.chunks_exact_mut(LANES);
    for ((chunk, code_out), window_out) in
        (&mut chunks).zip(&mut code_chunks).zip(&mut window_chunks)
    {
        let [x, y, z, w] = rows(|j| chunk[j].clip);
        let code = _mm256_or_si256(
            _mm256_or_si256(
                _mm256_or_si256(outside(x, w, 1), outside(zero, _mm256_add_ps(x, w), 2)),
                _mm256_or_si256(outside(y, w, 4), outside(zero, _mm256_add_ps(y, w), 8)),
            ),
            _mm256_or_si256(outside(zero, _mm256_add_ps(z, w), 16), outside(z, w, 32)),
        );
        any = _mm256_or_si256(any, code);
        let mut codes = [0i32; LANES];
        // SAFETY: `codes` holds eight i32.
        unsafe { _mm256_storeu_si256(codes.as_mut_ptr() as *mut __m256i, code) };
        for (out, &c) in code_out.iter_mut().zip(&codes) {
            *out = c as u16;
        }

        let inv_w = _mm256_div_ps(one, w);
        let coordinate = |c: V, k: usize| {
            _mm256_fmadd_ps(
                _mm256_mul_ps(c, inv_w),
                _mm256_set1_ps(viewport.scale[k]),
                _mm256_set1_ps(viewport.translate[k]),
            )
        };
        let positions = transpose([coordinate(x, 0), coordinate(y, 1), coordinate(z, 2), inv_w]);
        for (lane, (vertex, out)) in chunk.iter().zip(window_out.iter_mut()).enumerate() {
            let [x, y, z, inv_w] = quad(&positions, lane);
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
    }
    let mut codes = [0i32; LANES];
    // SAFETY: `codes` holds eight i32.
    unsafe { _mm256_storeu_si256(codes.as_mut_ptr() as *mut __m256i, any) };
    let mut any = codes.iter().fold(0u16, |a, &c| a | c as u16);
    let tail = chunks
        .remainder()
        .iter()
        .zip(code_chunks.into_remainder())
        .zip(window_chunks.into_remainder());
    for ((vertex, code_out), out) in tail {
        let code = outcode(vertex.clip);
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
