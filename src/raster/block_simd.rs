//! Block primitives (small triangles, [`Coverage::block_mask`]) drawn in steps of sixteen
//! pixels with AVX-512: four rows of four pixels, two rows of eight or one of sixteen, lane
//! `N * row + column` the pixel at that offset from the step's first row, as one 512-bit
//! vector or two 256-bit halves ([`super::plan::RasterPlan::wide_vectors`]). Each lane runs
//! the operations of the scalar span loop (plane `fma(dady, y, fma(dadx, x, a0))`, the divide
//! by the 1/w plane, the unfused colour-sum add, clamp, the float product and the
//! nearest-even conversion), so the bytes are the scalar loop's. Under fog alone (a plan's
//! only fragment operation) each lane also runs the fragment-op loop's fog
//! ([`super::lanes::FogLanes`]), in 256-bit halves, so the bytes are that loop's. The
//! per-span loops spent a call, a row of the span table and its start-up on each of a small
//! triangle's rows.

use std::arch::x86_64::*;

use super::coverage::{BlockMask, Coverage, block_columns};
use super::fragment::{NO_FOG, SpanInputs, rows_ops, span_body};
use super::framebuffer::FramebufferRows;
use super::lanes::FogLanes;
use super::plan::{DepthFunc, PixelRect};
use super::setup::Plane;
use super::span_simd::ChunkPlanes;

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
/// `N * r..N * (r + 1)`; `N` is 4, 8 or 16).
///
/// # Safety
/// Each of the first `16 / N` pointers addresses `N` readable u32.
#[target_feature(enable = "avx512f")]
#[inline]
unsafe fn load_rows<const N: usize>(rows: [*mut u32; 4]) -> __m512i {
    // SAFETY: by the caller's guarantee.
    unsafe {
        if N == 16 {
            return _mm512_loadu_si512(rows[0].cast::<__m512i>());
        }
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
        if N == 16 {
            return _mm512_storeu_si512(rows[0].cast::<__m512i>(), value);
        }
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

/// Pixels of a half step: one eight-lane vector.
const HALF: usize = 8;

/// The `HALF` pixels of half `half` of a step with rows of `N` pixels at `rows`: two runs of
/// four (rows `2 * half` and `2 * half + 1`), one row of eight, or the eight from `8 * half`
/// of a row of sixteen.
///
/// # Safety
/// The pointers of the half's rows address `N` readable u32.
#[target_feature(enable = "avx2,fma")]
#[inline]
unsafe fn load_half<const N: usize>(rows: [*mut u32; 4], half: usize) -> __m256i {
    // SAFETY: by the caller's guarantee.
    unsafe {
        match N {
            4 => _mm256_loadu2_m128i(
                rows[2 * half + 1].cast::<__m128i>(),
                rows[2 * half].cast::<__m128i>(),
            ),
            8 => _mm256_loadu_si256(rows[half].cast::<__m256i>()),
            _ => _mm256_loadu_si256(rows[0].add(HALF * half).cast::<__m256i>()),
        }
    }
}

/// Store `value` back where [`load_half`] read it.
///
/// # Safety
/// The pointers of the half's rows address `N` writable u32 no other thread writes meanwhile.
#[target_feature(enable = "avx2,fma")]
#[inline]
unsafe fn store_half<const N: usize>(rows: [*mut u32; 4], half: usize, value: __m256i) {
    // SAFETY: by the caller's guarantee.
    unsafe {
        match N {
            4 => _mm256_storeu2_m128i(
                rows[2 * half + 1].cast::<__m128i>(),
                rows[2 * half].cast::<__m128i>(),
                value,
            ),
            8 => _mm256_storeu_si256(rows[half].cast::<__m256i>(), value),
            _ => _mm256_storeu_si256(rows[0].add(HALF * half).cast::<__m256i>(), value),
        }
    }
}

/// The spans of `coverage` within `area` one by one (blocks the sixteen lanes cannot take);
/// under fog, by the fragment-op loop.
#[target_feature(enable = "avx2,fma")]
#[cold]
#[inline(never)]
fn spans_one_by_one<
    const DEPTH: bool,
    const Z16: bool,
    const SMOOTH: bool,
    const SPEC: bool,
    const MASKED: bool,
    const FOG: u8,
>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    coverage: &Coverage,
    area: PixelRect,
) {
    if FOG != 0 {
        // (The scalar fused loop of the fragment operations.)
        return rows_ops::<SMOOTH, SPEC, true, false>(fb, inputs, coverage, area);
    }
    coverage.for_each_span(area, |y, x0, x1| {
        span_body::<DEPTH, Z16, SMOOTH, SPEC, MASKED, true>(fb, inputs, y as usize, x0, x1)
    });
}

/// A block primitive within `area` (the writable part of its bounds), sixteen lanes a step:
/// four rows of four pixels, two of eight or one of sixteen, as its mask has them; under fog
/// mode `FOG` (0: none; fog takes the 256-bit steps).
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
    const WIDE: bool,
    const FOG: u8,
>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    coverage: &Coverage,
    area: PixelRect,
) {
    match coverage.block_mask() {
        Some(block) if block.row_shift == 2 => {
            block_steps::<DEPTH, Z16, SMOOTH, SPEC, MASKED, 4, WIDE, FOG>(
                fb, inputs, coverage, block, area,
            )
        }
        Some(block) if block.row_shift == 3 => {
            block_steps::<DEPTH, Z16, SMOOTH, SPEC, MASKED, 8, WIDE, FOG>(
                fb, inputs, coverage, block, area,
            )
        }
        Some(block) => block_steps::<DEPTH, Z16, SMOOTH, SPEC, MASKED, 16, WIDE, FOG>(
            fb, inputs, coverage, block, area,
        ),
        // (Chosen for block coverages only.)
        None => {
            spans_one_by_one::<DEPTH, Z16, SMOOTH, SPEC, MASKED, FOG>(fb, inputs, coverage, area)
        }
    }
}

/// [`block_avx512`] for a mask of rows of `N` pixels: each step of sixteen lanes with pixels
/// to draw is one [`block_step`]. The usual block, one step of four rows of four, takes a path
/// of its own (the loop's set-up cost a twentieth of a scene of such triangles).
#[target_feature(enable = "avx2,fma,avx512f,avx512vl")]
#[inline]
fn block_steps<
    const DEPTH: bool,
    const Z16: bool,
    const SMOOTH: bool,
    const SPEC: bool,
    const MASKED: bool,
    const N: usize,
    const WIDE: bool,
    const FOG: u8,
>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    coverage: &Coverage,
    block: &BlockMask,
    area: PixelRect,
) {
    let side = N as i32;
    let step_rows = 16 / N;
    let bounds = coverage.bounds;
    // The bits of step `step` inside `area`: all of them unless a band of rows or the clip
    // rectangle cuts the bounds.
    let cut = area != bounds;
    let area_columns =
        block_columns(area.x1 - area.x0, u32::from(block.row_shift)) << (area.x0 - bounds.x0);
    let inside = |step: usize| {
        if !cut {
            return u16::MAX;
        }
        let first = (step * step_rows) as i32;
        let rows = |y: i32| (y - bounds.y0 - first).clamp(0, step_rows as i32) * side;
        let (low, high) = (rows(area.y0), rows(area.y1));
        ((1u32 << high) - (1u32 << low)) as u16 & area_columns
    };
    // The index of the first of the `N` pixels from `x` of row `row` of the block, when they
    // lie in the planes.
    let row_index = |fb: &FramebufferRows, x: i32, row: usize| {
        let start = fb.row_start((bounds.y0 + row as i32) as usize) + x as usize;
        let fits = x >= 0
            && x + side <= fb.width as i32
            && start + N <= fb.color.len()
            && (!DEPTH || start + N <= fb.depth.len());
        fits.then_some(start)
    };
    if N == 4 && block.count == 1 {
        let pass = block.steps[0] & inside(0);
        if pass == 0 {
            return;
        }
        let mut first = [None; 4];
        for (row, index) in first.iter_mut().enumerate() {
            if (pass >> (4 * row)) & 0xf == 0 {
                continue;
            }
            // (A block at the buffer's right edge: its spans one by one.)
            let Some(start) = row_index(fb, bounds.x0, row) else {
                return spans_one_by_one::<DEPTH, Z16, SMOOTH, SPEC, MASKED, FOG>(
                    fb, inputs, coverage, area,
                );
            };
            *index = Some(start);
        }
        // SAFETY: the indices are checked above; the features are this function's.
        return unsafe {
            block_step::<DEPTH, Z16, SMOOTH, SPEC, MASKED, N, WIDE, FOG>(
                fb,
                inputs,
                (bounds.x0, bounds.y0),
                pass,
                first,
            )
        };
    }
    // Rows of `N` pixels from the bounds' corner may leave the buffer on the right: they are
    // drawn from `x` (the lanes move right by `shift` pixels within each row of a step,
    // where the bounds leave room).
    let width = fb.width as i32;
    let x = bounds.x0.min(width - side);
    if x < 0 {
        return spans_one_by_one::<DEPTH, Z16, SMOOTH, SPEC, MASKED, FOG>(
            fb, inputs, coverage, area,
        );
    }
    let shift = bounds.x0 - x;
    let row_mask = ((1u32 << N) - 1) as u16;
    for step in 0..usize::from(block.count) {
        let pass = block.steps[step % block.steps.len()] & inside(step);
        if pass == 0 {
            continue;
        }
        let pass = pass << shift;
        let mut first = [None; 4];
        for (row, index) in first.iter_mut().enumerate().take(step_rows) {
            if (pass >> (N * row)) & row_mask != 0 {
                // (Always there: `x` leaves room for the row, and the row is in `area`.)
                *index = row_index(fb, x, step * step_rows + row);
                debug_assert!(index.is_some());
            }
        }
        let y0 = bounds.y0 + (step * step_rows) as i32;
        // SAFETY: the indices are checked above; the features are this function's.
        unsafe {
            block_step::<DEPTH, Z16, SMOOTH, SPEC, MASKED, N, WIDE, FOG>(
                fb,
                inputs,
                (x, y0),
                pass,
                first,
            )
        };
    }
}

/// One step of sixteen pixels from pixel `(x0, y0)`: [`step_512`] when `WIDE`, else
/// [`step_256`] (the same bytes).
///
/// # Safety
/// As for [`step_512`].
#[target_feature(enable = "avx2,fma,avx512f,avx512vl")]
#[inline]
unsafe fn block_step<
    const DEPTH: bool,
    const Z16: bool,
    const SMOOTH: bool,
    const SPEC: bool,
    const MASKED: bool,
    const N: usize,
    const WIDE: bool,
    const FOG: u8,
>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    corner: (i32, i32),
    pass: u16,
    first: [Option<usize>; 4],
) {
    // SAFETY: the caller's guarantee.
    unsafe {
        if WIDE && FOG == 0 {
            step_512::<DEPTH, Z16, SMOOTH, SPEC, MASKED, N>(fb, inputs, corner, pass, first)
        } else {
            step_256::<DEPTH, Z16, SMOOTH, SPEC, MASKED, N, FOG>(fb, inputs, corner, pass, first)
        }
    }
}

/// One step of sixteen pixels from pixel `(x0, y0)` as one 512-bit vector: lane `N * row +
/// column` is the pixel at that offset, drawn when its bit of `pass` is set, as
/// [`span_body`] (fused) would. Rows without a pixel to draw (`first[row]` is `None`) read
/// and write a spare row instead of the buffer.
///
/// # Safety
/// The CPU must support AVX2, FMA, AVX-512F and AVX-512VL. Each `first[row]` that is `Some`
/// is the index of `N` pixels of one row in `fb.color` (and, with `DEPTH`, in `fb.depth`),
/// in this thread's band; rows with bits in `pass` have one.
#[target_feature(enable = "avx2,fma,avx512f,avx512vl")]
#[inline]
unsafe fn step_512<
    const DEPTH: bool,
    const Z16: bool,
    const SMOOTH: bool,
    const SPEC: bool,
    const MASKED: bool,
    const N: usize,
>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    (x0, y0): (i32, i32),
    mut pass: __mmask16,
    first: [Option<usize>; 4],
) {
    let s = inputs.shading;
    let (column, row) = if N == 16 {
        (
            _mm512_setr_ps(
                0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0,
                15.0,
            ),
            _mm512_setzero_ps(),
        )
    } else if N == 8 {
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
    let mut spare_depth = [0u32; 16];
    let mut spare_color = [0u32; 16];
    if DEPTH {
        let z = _mm512_add_ps(Plane16::new(&s.z).at(xv, yv), _mm512_set1_ps(s.z_offset));
        let fragment = depth_value::<Z16>(clamp_unit(z));
        let depth = fb.depth.as_mut_ptr();
        let spare = spare_depth.as_mut_ptr();
        // SAFETY: each index is that of `N` u32 in `fb.depth` and in their row (the caller's
        // guarantee); the spare holds sixteen u32; lanes that do not pass are written back as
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

/// One step of sixteen pixels from pixel `(x0, y0)`, as two eight-lane halves (256-bit
/// vectors: on hosts that split 512-bit operations the cost is the same, and on the others
/// code that uses 512-bit vectors now and then slowed the whole frame down): bit `N * row +
/// column` of `pass` is the pixel at that offset, drawn as [`span_body`] (fused) would. Rows
/// without a pixel to draw (`first[row]` is `None`) read and write a spare row instead of
/// the buffer.
///
/// # Safety
/// The CPU must support AVX2, FMA, AVX-512F and AVX-512VL. Each `first[row]` that is `Some`
/// is the index of `N` pixels of one row in `fb.color` (and, with `DEPTH`, in `fb.depth`),
/// in this thread's band; rows with bits in `pass` have one.
#[target_feature(enable = "avx2,fma,avx512f,avx512vl")]
#[inline]
unsafe fn step_256<
    const DEPTH: bool,
    const Z16: bool,
    const SMOOTH: bool,
    const SPEC: bool,
    const MASKED: bool,
    const N: usize,
    const FOG: u8,
>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    (x0, y0): (i32, i32),
    pass: u16,
    first: [Option<usize>; 4],
) {
    // (Inlined into the loop over steps, the broadcasts are made once.)
    let planes = ChunkPlanes::new(inputs);
    // (Fog is chosen only with a fog plan.)
    let fog = (FOG != 0).then(|| {
        let fog = FogLanes::new(inputs.shading, &inputs.fragment.fog.unwrap_or(NO_FOG));
        (fog, inputs.shading.flat_color.map(|v| _mm256_set1_ps(v)))
    });
    // The pixel offsets of the lanes of each half (small integers: the sums are exact).
    let (columns, rows) = match N {
        4 => (
            [_mm256_setr_ps(0.0, 1.0, 2.0, 3.0, 0.0, 1.0, 2.0, 3.0); 2],
            [
                _mm256_setr_ps(0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0),
                _mm256_setr_ps(2.0, 2.0, 2.0, 2.0, 3.0, 3.0, 3.0, 3.0),
            ],
        ),
        8 => (
            [_mm256_setr_ps(0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0); 2],
            [_mm256_setzero_ps(), _mm256_set1_ps(1.0)],
        ),
        _ => (
            [
                _mm256_setr_ps(0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0),
                _mm256_setr_ps(8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0),
            ],
            [_mm256_setzero_ps(); 2],
        ),
    };
    let (x0, y0) = (_mm256_set1_ps(x0 as f32), _mm256_set1_ps(y0 as f32));
    let mut spare_depth = [0u32; 16];
    let mut spare_color = [0u32; 16];
    let depth_rows = {
        let (depth, spare) = (fb.depth.as_mut_ptr(), spare_depth.as_mut_ptr());
        if DEPTH {
            // SAFETY: the indices are in `fb.depth` (the caller's guarantee).
            first.map(|index| index.map_or(spare, |i| unsafe { depth.add(i) }))
        } else {
            [spare; 4]
        }
    };
    let color_rows = {
        let (color, spare) = (
            fb.color.as_mut_ptr().cast::<u32>(),
            spare_color.as_mut_ptr(),
        );
        // SAFETY: the indices are in `fb.color` (the caller's guarantee).
        first.map(|index| index.map_or(spare, |i| unsafe { color.add(i) }))
    };
    for half in 0..2 {
        let mut live = (pass >> (HALF * half)) as __mmask8;
        if live == 0 {
            continue;
        }
        let xv = _mm256_add_ps(x0, columns[half]);
        let yv = _mm256_add_ps(y0, rows[half]);
        // SAFETY: the half's rows are `N` u32 of `fb.depth` and `fb.color` or the spares
        // (sixteen u32), rows of this thread's band; lanes that do not pass are written
        // back as read.
        unsafe {
            if DEPTH {
                let fragment = planes.depth::<Z16>(xv, yv);
                let stored = load_half::<N>(depth_rows, half);
                live &= depth_mask8(inputs.depth_func, fragment, stored);
                if live == 0 {
                    continue;
                }
                if inputs.depth_write {
                    let merged = _mm256_mask_blend_epi32(live, stored, fragment);
                    store_half::<N>(depth_rows, half, merged);
                }
            }
            let rgba = match &fog {
                Some((fog, flat)) => planes.rgba_fogged::<SMOOTH, SPEC, FOG>(fog, flat, xv, yv),
                None => planes.rgba::<SMOOTH, SPEC>(xv, yv),
            };
            let dst = load_half::<N>(color_rows, half);
            let written = if MASKED {
                planes.masked(rgba, dst)
            } else {
                rgba
            };
            store_half::<N>(
                color_rows,
                half,
                _mm256_mask_blend_epi32(live, dst, written),
            );
        }
    }
}

/// The lanes where the depth test passes for `fragment` against `stored` (unsigned), as a
/// mask.
#[target_feature(enable = "avx2,avx512f,avx512vl")]
#[inline]
fn depth_mask8(func: DepthFunc, fragment: __m256i, stored: __m256i) -> __mmask8 {
    match func {
        DepthFunc::Never => 0,
        DepthFunc::Less => _mm256_cmplt_epu32_mask(fragment, stored),
        DepthFunc::Equal => _mm256_cmpeq_epi32_mask(fragment, stored),
        DepthFunc::LessEqual => _mm256_cmple_epu32_mask(fragment, stored),
        DepthFunc::Greater => _mm256_cmpgt_epu32_mask(fragment, stored),
        DepthFunc::NotEqual => _mm256_cmpneq_epi32_mask(fragment, stored),
        DepthFunc::GreaterEqual => _mm256_cmpge_epu32_mask(fragment, stored),
        DepthFunc::Always => 0xff,
    }
}
