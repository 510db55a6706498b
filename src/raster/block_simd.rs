//! Block primitives (small triangles, [`Coverage::block_mask`]) drawn in steps of sixteen
//! lanes with AVX-512: four rows of four pixels or two rows of eight, lane `N * row +
//! column` the pixel at that offset from the step's first row. Each lane runs the operations of the scalar span
//! loop (plane `fma(dady, y, fma(dadx, x, a0))`, the divide by the 1/w plane, the unfused
//! colour-sum add, clamp, the float product and the nearest-even conversion), so the bytes
//! are the scalar loop's. The per-span loop spent a call, the span table and its start-up
//! on each of a small triangle's three or four rows.

use std::arch::x86_64::*;

use super::coverage::{Coverage, block_rect_bits};
use super::fragment::{SpanInputs, span_body};
use super::framebuffer::FramebufferRows;
use super::plan::{DepthFunc, PixelRect};
use super::setup::Plane;

/// A plane broadcast to the sixteen lanes.
#[derive(Clone, Copy)]
struct Plane16 {
    a0: __m512,
    dadx: __m512,
    dady: __m512,
}

impl Plane16 {
    #[target_feature(enable = "avx512f")]
    #[inline]
    fn new(p: &Plane) -> Plane16 {
        Plane16 {
            a0: _mm512_set1_ps(p.a0),
            dadx: _mm512_set1_ps(p.dadx),
            dady: _mm512_set1_ps(p.dady),
        }
    }

    /// `fma(dady, y, fma(dadx, x, a0))` per lane, as `Plane::at::<true>`.
    #[target_feature(enable = "avx512f")]
    #[inline]
    fn at(&self, x: __m512, y: __m512) -> __m512 {
        _mm512_fmadd_ps(self.dady, y, _mm512_fmadd_ps(self.dadx, x, self.a0))
    }
}

/// `unorm8`'s clamp: `c > 0 ? min(c, 1) : 0`. MAXPS returns its second operand when either is
/// NaN or both are zeros, so NaN and -0 become +0 as in the scalar code.
#[target_feature(enable = "avx512f")]
#[inline]
fn clamp_unit(c: __m512) -> __m512 {
    _mm512_min_ps(_mm512_max_ps(c, _mm512_setzero_ps()), _mm512_set1_ps(1.0))
}

/// Float colour lanes to unorm8 lanes (0..=255 in each u32), as `unorm8`: CVTPS2DQ rounds
/// with MXCSR, nearest-even, as `rint_i32`.
#[target_feature(enable = "avx512f")]
#[inline]
fn unorm8(c: __m512) -> __m512i {
    _mm512_cvtps_epi32(_mm512_mul_ps(clamp_unit(c), _mm512_set1_ps(255.0)))
}

/// Clamped depth lanes as the buffer stores them: `depth16` or `depth24` per lane.
#[target_feature(enable = "avx512f")]
#[inline]
fn depth_value<const Z16: bool>(zc: __m512) -> __m512i {
    if Z16 {
        let biased = _mm512_add_ps(
            _mm512_mul_ps(zc, _mm512_set1_ps(65535.0 / 65536.0)),
            _mm512_set1_ps(128.0),
        );
        _mm512_and_si512(_mm512_castps_si512(biased), _mm512_set1_epi32(0xffff))
    } else {
        _mm512_cvtps_epi32(_mm512_mul_ps(zc, _mm512_set1_ps(16_777_215.0)))
    }
}

/// The lanes where the depth test passes for `fragment` against `stored` (unsigned).
#[target_feature(enable = "avx512f")]
#[inline]
fn depth_mask(func: DepthFunc, fragment: __m512i, stored: __m512i) -> __mmask16 {
    match func {
        DepthFunc::Never => 0,
        DepthFunc::Less => _mm512_cmplt_epu32_mask(fragment, stored),
        DepthFunc::Equal => _mm512_cmpeq_epi32_mask(fragment, stored),
        DepthFunc::LessEqual => _mm512_cmple_epu32_mask(fragment, stored),
        DepthFunc::Greater => _mm512_cmpgt_epu32_mask(fragment, stored),
        DepthFunc::NotEqual => _mm512_cmpneq_epi32_mask(fragment, stored),
        DepthFunc::GreaterEqual => _mm512_cmpge_epu32_mask(fragment, stored),
        DepthFunc::Always => 0xffff,
    }
}

/// The `16 / N` runs of `N` u32 at `rows` as the lanes of one vector (run `r` in lanes
/// `N * r..N * (r + 1)`; `N` is 4 or 8).
///
/// # Safety
/// Each of the first `16 / N` pointers addresses `N` readable u32.
#[target_feature(enable = "avx512f")]
#[inline]
unsafe fn load_rows<const N: usize>(rows: [*mut u32; 4]) -> __m512i {
    // SAFETY: by the caller's guarantee.
    unsafe {
        if N == 8 {
            let load = |p: *mut u32| _mm256_loadu_si256(p.cast::<__m256i>());
            return _mm512_inserti64x4::<1>(_mm512_castsi256_si512(load(rows[0])), load(rows[1]));
        }
        let load = |p: *mut u32| _mm_loadu_si128(p.cast::<__m128i>());
        let low = _mm512_castsi128_si512(load(rows[0]));
        let v = _mm512_inserti32x4::<1>(low, load(rows[1]));
        let v = _mm512_inserti32x4::<2>(v, load(rows[2]));
        _mm512_inserti32x4::<3>(v, load(rows[3]))
    }
}

/// Store the lanes of `value` back to `rows` (the inverse of [`load_rows`]).
///
/// # Safety
/// Each of the first `16 / N` pointers addresses `N` writable u32 no other thread writes
/// meanwhile.
#[target_feature(enable = "avx512f")]
#[inline]
unsafe fn store_rows<const N: usize>(rows: [*mut u32; 4], value: __m512i) {
    // SAFETY: by the caller's guarantee.
    unsafe {
        if N == 8 {
            let store = |p: *mut u32, v: __m256i| _mm256_storeu_si256(p.cast::<__m256i>(), v);
            store(rows[0], _mm512_castsi512_si256(value));
            store(rows[1], _mm512_extracti64x4_epi64::<1>(value));
            return;
        }
        let store = |p: *mut u32, v: __m128i| _mm_storeu_si128(p.cast::<__m128i>(), v);
        store(rows[0], _mm512_castsi512_si128(value));
        store(rows[1], _mm512_extracti32x4_epi32::<1>(value));
        store(rows[2], _mm512_extracti32x4_epi32::<2>(value));
        store(rows[3], _mm512_extracti32x4_epi32::<3>(value));
    }
}

/// The spans of `coverage` within `area` one by one (blocks the sixteen lanes cannot take).
#[target_feature(enable = "avx2,fma")]
#[cold]
#[inline(never)]
fn spans_one_by_one<
    const DEPTH: bool,
    const Z16: bool,
    const SMOOTH: bool,
    const SPEC: bool,
    const MASKED: bool,
>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    coverage: &Coverage,
    area: PixelRect,
) {
    coverage.for_each_span(area, |y, x0, x1| {
        span_body::<DEPTH, Z16, SMOOTH, SPEC, MASKED, true>(fb, inputs, y as usize, x0, x1)
    });
}

/// A block primitive within `area` (the writable part of its bounds), sixteen lanes a step:
/// four rows of four pixels or two of eight, as its mask has them.
///
/// # Safety
/// The CPU must support AVX2, FMA, AVX-512F and AVX-512VL.
#[target_feature(enable = "avx2,fma,avx512f,avx512vl")]
pub(super) unsafe fn block_avx512<
    const DEPTH: bool,
    const Z16: bool,
    const SMOOTH: bool,
    const SPEC: bool,
    const MASKED: bool,
>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    coverage: &Coverage,
    area: PixelRect,
) {
    match coverage.block_mask() {
        Some((mask, 8)) => {
            block_steps::<DEPTH, Z16, SMOOTH, SPEC, MASKED, 8>(fb, inputs, coverage, mask, area)
        }
        Some((mask, _)) => {
            block_steps::<DEPTH, Z16, SMOOTH, SPEC, MASKED, 4>(fb, inputs, coverage, mask, area)
        }
        // (Chosen for block coverages only.)
        None => spans_one_by_one::<DEPTH, Z16, SMOOTH, SPEC, MASKED>(fb, inputs, coverage, area),
    }
}

/// [`block_avx512`] for a mask of rows of `N` pixels: each step of sixteen lanes with pixels
/// to draw is one [`block_step`]. The usual block, one step of four rows, takes a path of
/// its own (the loop's set-up cost a twentieth of a scene of such triangles).
#[target_feature(enable = "avx2,fma,avx512f,avx512vl")]
#[inline]
fn block_steps<
    const DEPTH: bool,
    const Z16: bool,
    const SMOOTH: bool,
    const SPEC: bool,
    const MASKED: bool,
    const N: usize,
>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    coverage: &Coverage,
    covered: u64,
    area: PixelRect,
) {
    let side = N as i32;
    let bounds = coverage.bounds;
    let (left, top) = (area.x0 - bounds.x0, area.y0 - bounds.y0);
    let inside = block_rect_bits(area.x1 - area.x0, area.y1 - area.y0, side) << (side * top + left);
    let mask = covered & inside;
    if mask == 0 {
        return;
    }
    let x0 = bounds.x0;
    let x_fits = x0 >= 0 && x0 + side <= fb.width as i32;
    // The index of the first pixel of row `row` of the block, when its `N` pixels lie in the
    // row and in the planes; otherwise (a block at the buffer's right edge) the spans are
    // drawn one by one.
    let row_index = |fb: &FramebufferRows, row: u32| {
        let start = fb.row_start((bounds.y0 + row as i32) as usize) + x0 as usize;
        let fits = x_fits && start + N <= fb.color.len() && (!DEPTH || start + N <= fb.depth.len());
        fits.then_some(start)
    };
    let step_rows = 16 / N;
    if N == 4 && mask >> 16 == 0 {
        let mut first = [None; 4];
        for (row, index) in first.iter_mut().enumerate() {
            if (mask >> (4 * row)) & 0xf == 0 {
                continue;
            }
            let Some(start) = row_index(fb, row as u32) else {
                return spans_one_by_one::<DEPTH, Z16, SMOOTH, SPEC, MASKED>(
                    fb, inputs, coverage, area,
                );
            };
            *index = Some(start);
        }
        // SAFETY: the indices are checked above; the features are this function's.
        return unsafe {
            block_step::<DEPTH, Z16, SMOOTH, SPEC, MASKED, N>(
                fb,
                inputs,
                x0,
                bounds.y0,
                mask as u16,
                first,
            )
        };
    }
    // The first and last rows with pixels fit, and so does every row between (rows are
    // evenly spaced in the planes).
    let (first_row, last_row) = (
        mask.trailing_zeros() / N as u32,
        (63 - mask.leading_zeros()) / N as u32,
    );
    if row_index(fb, first_row).is_none() || row_index(fb, last_row).is_none() {
        return spans_one_by_one::<DEPTH, Z16, SMOOTH, SPEC, MASKED>(fb, inputs, coverage, area);
    }
    for step in 0..4 {
        let pass = (mask >> (16 * step)) as __mmask16;
        if pass == 0 {
            continue;
        }
        let mut first = [None; 4];
        for (row, index) in first.iter_mut().enumerate().take(step_rows) {
            if (pass >> (N * row)) & ((1 << N) - 1) != 0 {
                *index = row_index(fb, (step * step_rows + row) as u32);
                debug_assert!(index.is_some());
            }
        }
        let y0 = bounds.y0 + (step * step_rows) as i32;
        // SAFETY: the indices are checked above; the features are this function's.
        unsafe {
            block_step::<DEPTH, Z16, SMOOTH, SPEC, MASKED, N>(fb, inputs, x0, y0, pass, first)
        };
    }
}

/// One step of sixteen lanes from pixel `(x0, y0)`: lane `N * row + column` is the pixel at
/// that offset, drawn when its bit of `pass` is set, as [`span_body`] (fused) would. Rows
/// without a pixel to draw (`first[row]` is `None`) read and write a spare row instead of
/// the buffer.
///
/// # Safety
/// The CPU must support AVX2, FMA, AVX-512F and AVX-512VL. Each `first[row]` that is `Some`
/// is the index of `N` pixels of one row in `fb.color` (and, with `DEPTH`, in `fb.depth`),
/// in this thread's band; rows with bits in `pass` have one.
#[target_feature(enable = "avx2,fma,avx512f,avx512vl")]
#[inline]
unsafe fn block_step<
    const DEPTH: bool,
    const Z16: bool,
    const SMOOTH: bool,
    const SPEC: bool,
    const MASKED: bool,
    const N: usize,
>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    x0: i32,
    y0: i32,
    mut pass: __mmask16,
    first: [Option<usize>; 4],
) {
    let s = inputs.shading;
    let (column, row) = if N == 8 {
        (
            _mm512_setr_ps(
                0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0,
            ),
            _mm512_setr_ps(
                0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0,
            ),
        )
    } else {
        (
            _mm512_setr_ps(
                0.0, 1.0, 2.0, 3.0, 0.0, 1.0, 2.0, 3.0, 0.0, 1.0, 2.0, 3.0, 0.0, 1.0, 2.0, 3.0,
            ),
            _mm512_setr_ps(
                0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 2.0, 2.0, 2.0, 2.0, 3.0, 3.0, 3.0, 3.0,
            ),
        )
    };
    // Pixel coordinates are small integers: the sums are exact.
    let xv = _mm512_add_ps(_mm512_set1_ps(x0 as f32), column);
    let yv = _mm512_add_ps(_mm512_set1_ps(y0 as f32), row);
    let mut spare_depth = [0u32; 8];
    let mut spare_color = [0u32; 8];
    if DEPTH {
        let z = _mm512_add_ps(Plane16::new(&s.z).at(xv, yv), _mm512_set1_ps(s.z_offset));
        let fragment = depth_value::<Z16>(clamp_unit(z));
        let depth = fb.depth.as_mut_ptr();
        let spare = spare_depth.as_mut_ptr();
        // SAFETY: each index is that of `N` u32 in `fb.depth` and in their row (the caller's
        // guarantee); the spare holds eight u32; lanes that do not pass are written back as
        // read.
        unsafe {
            let rows = first.map(|index| index.map_or(spare, |i| depth.add(i)));
            let stored = load_rows::<N>(rows);
            pass &= depth_mask(inputs.depth_func, fragment, stored);
            if pass == 0 {
                return;
            }
            if inputs.depth_write {
                store_rows::<N>(rows, _mm512_mask_blend_epi32(pass, stored, fragment));
            }
        }
    }
    let rgba = if SMOOTH {
        let unit_w = s.unit_w();
        let oow = if unit_w {
            _mm512_set1_ps(1.0)
        } else {
            _mm512_div_ps(_mm512_set1_ps(1.0), Plane16::new(&s.inv_w).at(xv, yv))
        };
        let divided = |v: __m512| if unit_w { v } else { _mm512_mul_ps(v, oow) };
        let channel = |ch: usize| {
            let c = divided(Plane16::new(&s.color.channel(ch)).at(xv, yv));
            if SPEC && ch < 3 {
                _mm512_add_ps(c, divided(Plane16::new(&s.specular.channel(ch)).at(xv, yv)))
            } else {
                c
            }
        };
        let [r, g, b, a] = [
            unorm8(channel(0)),
            unorm8(channel(1)),
            unorm8(channel(2)),
            unorm8(channel(3)),
        ];
        _mm512_or_si512(
            _mm512_or_si512(r, _mm512_slli_epi32::<8>(g)),
            _mm512_or_si512(_mm512_slli_epi32::<16>(b), _mm512_slli_epi32::<24>(a)),
        )
    } else {
        _mm512_set1_epi32(u32::from_le_bytes(s.rgba) as i32)
    };
    let color = fb.color.as_mut_ptr().cast::<u32>();
    let spare = spare_color.as_mut_ptr();
    // SAFETY: as for the depth above, in `fb.color` (four bytes a pixel).
    unsafe {
        let rows = first.map(|index| index.map_or(spare, |i| color.add(i)));
        let dst = load_rows::<N>(rows);
        let written = if MASKED {
            let keep = inputs.color_mask.map(|on| if on { 0 } else { 0xff_u8 });
            let keep = _mm512_set1_epi32(u32::from_le_bytes(keep) as i32);
            _mm512_or_si512(_mm512_andnot_si512(keep, rgba), _mm512_and_si512(keep, dst))
        } else {
            rgba
        };
        store_rows::<N>(rows, _mm512_mask_blend_epi32(pass, dst, written));
    }
}
