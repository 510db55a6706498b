//! Block primitives (triangles whose bounds are at most 4x4 pixels, [`Coverage::block_mask`])
//! drawn as one step of sixteen lanes with AVX-512: lane `4 * row + column` is the pixel
//! at that offset from the bounds' corner. Each lane runs the operations of the scalar span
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

/// Pixels of a block row.
const SIDE: i32 = 4;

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

/// The four u32 at each of `rows` as the lanes of one vector (row `r` in lanes `4r..4r+4`).
///
/// # Safety
/// Each pointer addresses four readable u32.
#[target_feature(enable = "avx512f")]
#[inline]
unsafe fn load_rows(rows: [*mut u32; 4]) -> __m512i {
    // SAFETY: by the caller's guarantee.
    unsafe {
        let load = |p: *mut u32| _mm_loadu_si128(p.cast::<__m128i>());
        let low = _mm512_castsi128_si512(load(rows[0]));
        let v = _mm512_inserti32x4::<1>(low, load(rows[1]));
        let v = _mm512_inserti32x4::<2>(v, load(rows[2]));
        _mm512_inserti32x4::<3>(v, load(rows[3]))
    }
}

/// Store the lanes of `value` back to `rows`, four u32 each (the inverse of [`load_rows`]).
///
/// # Safety
/// Each pointer addresses four writable u32 no other thread writes meanwhile.
#[target_feature(enable = "avx512f")]
#[inline]
unsafe fn store_rows(rows: [*mut u32; 4], value: __m512i) {
    // SAFETY: by the caller's guarantee.
    unsafe {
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

/// A block primitive within `area` (the writable part of its bounds): one step of sixteen
/// lanes, each [`span_body`] (fused) on its pixel. Rows of the block without a pixel to draw
/// read and write a spare row instead of the buffer (they may lie outside it).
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
    let bounds = coverage.bounds;
    let Some(covered) = coverage.block_mask() else {
        // (Chosen for block coverages only.)
        return spans_one_by_one::<DEPTH, Z16, SMOOTH, SPEC, MASKED>(fb, inputs, coverage, area);
    };
    let (left, top) = (area.x0 - bounds.x0, area.y0 - bounds.y0);
    let inside = block_rect_bits(area.x1 - area.x0, area.y1 - area.y0) << (4 * top + left);
    let mask: __mmask16 = covered & inside;
    if mask == 0 {
        return;
    }
    let x0 = bounds.x0;
    // Each row with pixels to draw: the index of its first lane, when its four pixels lie in
    // the row and in the planes; otherwise (a block at the buffer's right edge) the spans
    // are drawn one by one.
    let x_fits = x0 >= 0 && x0 + SIDE <= fb.width as i32;
    let mut first = [None; 4];
    for (row, index) in first.iter_mut().enumerate() {
        if (mask >> (4 * row)) & 0xf == 0 {
            continue;
        }
        let start = fb.row_start((bounds.y0 + row as i32) as usize) + x0 as usize;
        let fits = x_fits
            && start + SIDE as usize <= fb.color.len()
            && (!DEPTH || start + SIDE as usize <= fb.depth.len());
        if !fits {
            return spans_one_by_one::<DEPTH, Z16, SMOOTH, SPEC, MASKED>(
                fb, inputs, coverage, area,
            );
        }
        *index = Some(start);
    }
    let s = inputs.shading;
    let column = _mm512_setr_ps(
        0.0, 1.0, 2.0, 3.0, 0.0, 1.0, 2.0, 3.0, 0.0, 1.0, 2.0, 3.0, 0.0, 1.0, 2.0, 3.0,
    );
    let row = _mm512_setr_ps(
        0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 2.0, 2.0, 2.0, 2.0, 3.0, 3.0, 3.0, 3.0,
    );
    // Pixel coordinates are small integers: the sums are exact.
    let xv = _mm512_add_ps(_mm512_set1_ps(x0 as f32), column);
    let yv = _mm512_add_ps(_mm512_set1_ps(bounds.y0 as f32), row);
    let mut spare_depth = [0u32; 4];
    let mut spare_color = [0u32; 4];
    let mut pass = mask;
    if DEPTH {
        let z = _mm512_add_ps(Plane16::new(&s.z).at(xv, yv), _mm512_set1_ps(s.z_offset));
        let fragment = depth_value::<Z16>(clamp_unit(z));
        let depth = fb.depth.as_mut_ptr();
        let spare = spare_depth.as_mut_ptr();
        // SAFETY: each index is that of four u32 in `fb.depth` and in their row (checked
        // above), a row of this thread's band; the spare holds four u32; lanes that do not
        // pass are written back as read.
        unsafe {
            let rows = first.map(|index| index.map_or(spare, |i| depth.add(i)));
            let stored = load_rows(rows);
            pass &= depth_mask(inputs.depth_func, fragment, stored);
            if pass == 0 {
                return;
            }
            if inputs.depth_write {
                store_rows(rows, _mm512_mask_blend_epi32(pass, stored, fragment));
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
        let dst = load_rows(rows);
        let written = if MASKED {
            let keep = inputs.color_mask.map(|on| if on { 0 } else { 0xff_u8 });
            let keep = _mm512_set1_epi32(u32::from_le_bytes(keep) as i32);
            _mm512_or_si512(_mm512_andnot_si512(keep, rgba), _mm512_and_si512(keep, dst))
        } else {
            rgba
        };
        store_rows(rows, _mm512_mask_blend_epi32(pass, dst, written));
    }
}
