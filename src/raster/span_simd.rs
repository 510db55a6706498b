//! The span loop of [`super::fragment`] for eight pixels at a time with AVX2 and FMA: the same
//! IEEE operations in the same order as the scalar loop (plane `fma(dady, y, fma(dadx, x, a0))`,
//! the divide by the 1/w plane, the unfused colour-sum add, clamp, the float product and the
//! nearest-even conversion), so every lane gives the scalar loop's bits. Only the fused
//! (FMA host) variant exists. The last chunk of a span, when short, is read whole and written
//! back blended if its eight pixels lie in the span's row (the row is this thread's: tiles
//! are bands of whole rows); only a chunk running past the row's end uses masked loads and
//! stores, which are slow on AMD (measured: three fifths of this loop's time went to the
//! instruction after the masked store, on a scene of many short spans).

use std::arch::x86_64::*;

use super::coverage::Coverage;
use super::coverage::{SPAN_BATCH, SpanBatch};
use super::fragment::{SpanInputs, span_body};
use super::framebuffer::FramebufferRows;
use super::lanes::{VPlane, clamp_unit, depth_mask, load_lanes, store_lanes, unorm8};
use super::plan::PixelRect;

/// Pixels per vector step.
const LANES: i32 = 8;

/// Defines the span loop for one set of target features (the same source, so the same
/// operations: with AVX-512VL the compiler has 32 vector registers for the 256-bit
/// operations, and the planes stay in registers instead of on the stack).
macro_rules! rows_variant {
    ($name:ident, $features:literal) => {
        /// The rows of `area` that `coverage` covers, each span as [`span_body`] (fused) eight pixels
        /// at a time; the plane constants are broadcast once per primitive.
        #[target_feature(enable = $features)]
        pub(super) fn $name<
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
            let s = inputs.shading;
            let lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
            let z_plane = VPlane::new(&s.z);
            let z_offset = _mm256_set1_ps(s.z_offset);
            let inv_w = VPlane::new(&s.inv_w);
            let color = [
                VPlane::new(&s.color.channel(0)),
                VPlane::new(&s.color.channel(1)),
                VPlane::new(&s.color.channel(2)),
                VPlane::new(&s.color.channel(3)),
            ];
            let specular = [
                VPlane::new(&s.specular.channel(0)),
                VPlane::new(&s.specular.channel(1)),
                VPlane::new(&s.specular.channel(2)),
            ];
            // 1/w is exactly 1 everywhere (orthographic drawing with w = 1): the divide gives 1 and
            // the products are the colour planes themselves, bit for bit, so both are left out.
            let unit_w = s.unit_w();
            let ones = _mm256_set1_epi32(-1);
            let flat = _mm256_set1_epi32(u32::from_le_bytes(s.rgba) as i32);
            let keep_mask = {
                let m = inputs.color_mask.map(|on| if on { 0 } else { 0xff_u8 });
                _mm256_set1_epi32(u32::from_le_bytes(m) as i32)
            };
            let mut batch = SpanBatch::default();
            let mut chunk = area;
            while chunk.y0 < area.y1 {
                chunk.y1 = (chunk.y0 + SPAN_BATCH as i32).min(area.y1);
                coverage.collect_spans(chunk, &mut batch);
                chunk.y0 = chunk.y1;
                for &(y, x0, x1) in batch.spans() {
                    let y = y as usize;
                    let row = (y - fb.y0) * fb.width;
                    let in_bounds = x0 >= 0
                        && row + x1 as usize <= fb.color.len()
                        && (!DEPTH || row + x1 as usize <= fb.depth.len());
                    if !in_bounds {
                        span_body::<DEPTH, Z16, SMOOTH, SPEC, MASKED, true>(fb, inputs, y, x0, x1);
                        continue;
                    }
                    let yv = _mm256_set1_ps(y as f32);
                    let color_ptr = fb.color.as_mut_ptr().cast::<u32>();
                    let depth_ptr = fb.depth.as_mut_ptr();
                    let mut x = x0;
                    while x < x1 {
                        let index = row + x as usize;
                        // The last chunk of a span may be short: its lanes past `x1` are computed but
                        // not stored (read and written back unchanged when inside the row, else
                        // neither loaded from nor stored to the buffer).
                        let tail = x1 - x < LANES;
                        let in_row = x + LANES <= fb.width as i32;
                        let live = if tail {
                            _mm256_cmpgt_epi32(_mm256_set1_epi32(x1 - x), lane)
                        } else {
                            ones
                        };
                        let xv = _mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_set1_epi32(x), lane));
                        let mut pass = live;
                        if DEPTH {
                            let z = _mm256_add_ps(z_plane.at(xv, yv), z_offset);
                            let zc = clamp_unit(z);
                            let fragment = if Z16 {
                                let biased = _mm256_add_ps(
                                    _mm256_mul_ps(zc, _mm256_set1_ps(65535.0 / 65536.0)),
                                    _mm256_set1_ps(128.0),
                                );
                                _mm256_and_si256(
                                    _mm256_castps_si256(biased),
                                    _mm256_set1_epi32(0xffff),
                                )
                            } else {
                                _mm256_cvtps_epi32(_mm256_mul_ps(zc, _mm256_set1_ps(16_777_215.0)))
                            };
                            // SAFETY: the live lanes are pixels `index..row + x1`, inside `fb.depth`
                            // (checked above), and with `in_row` all eight are pixels of row `y`;
                            // otherwise the masked load touches only the live ones.
                            let stored_ptr = unsafe { depth_ptr.add(index) };
                            // SAFETY: as above.
                            let stored = unsafe { load_lanes(stored_ptr, tail && !in_row, live) };
                            pass = _mm256_and_si256(
                                depth_mask(inputs.depth_func, fragment, stored),
                                live,
                            );
                            if _mm256_testz_si256(pass, pass) != 0 {
                                x += LANES;
                                continue;
                            }
                            if inputs.depth_write {
                                let merged = _mm256_blendv_epi8(stored, fragment, pass);
                                // SAFETY: as above.
                                unsafe { store(stored_ptr, tail, in_row, live, merged) };
                            }
                        }
                        let rgba = if SMOOTH {
                            let oow = if unit_w {
                                _mm256_set1_ps(1.0)
                            } else {
                                _mm256_div_ps(_mm256_set1_ps(1.0), inv_w.at(xv, yv))
                            };
                            let divided =
                                |v: __m256| if unit_w { v } else { _mm256_mul_ps(v, oow) };
                            let mut c = [_mm256_setzero_ps(); 4];
                            for ch in 0..4 {
                                c[ch] = divided(color[ch].at(xv, yv));
                            }
                            if SPEC {
                                for ch in 0..3 {
                                    c[ch] = _mm256_add_ps(c[ch], divided(specular[ch].at(xv, yv)));
                                }
                            }
                            let [r, g, b, a] =
                                [unorm8(c[0]), unorm8(c[1]), unorm8(c[2]), unorm8(c[3])];
                            _mm256_or_si256(
                                _mm256_or_si256(r, _mm256_slli_epi32::<8>(g)),
                                _mm256_or_si256(
                                    _mm256_slli_epi32::<16>(b),
                                    _mm256_slli_epi32::<24>(a),
                                ),
                            )
                        } else {
                            flat
                        };
                        // SAFETY: the live lanes are pixels `index..row + x1`, inside `fb.color` (checked
                        // above), and with `in_row` all eight are pixels of row `y`; each pixel is four
                        // bytes.
                        let dst_ptr = unsafe { color_ptr.add(index) };
                        let out = if MASKED || DEPTH {
                            // SAFETY: as above.
                            let dst = unsafe { load_lanes(dst_ptr, tail && !in_row, live) };
                            let written = if MASKED {
                                _mm256_or_si256(
                                    _mm256_andnot_si256(keep_mask, rgba),
                                    _mm256_and_si256(keep_mask, dst),
                                )
                            } else {
                                rgba
                            };
                            if DEPTH {
                                _mm256_blendv_epi8(dst, written, pass)
                            } else {
                                written
                            }
                        } else {
                            rgba
                        };
                        // SAFETY: as above.
                        unsafe { store(dst_ptr, tail, in_row, live, out) };
                        x += LANES;
                    }
                }
            }
        }
    };
}

rows_variant!(rows_avx2, "avx2,fma");
rows_variant!(rows_avx512, "avx2,fma,avx512f,avx512vl");

/// Store eight u32 at `ptr`, or (when `tail`) only the lanes of `live`: when `in_row` too,
/// by writing all eight, the others as they are ([`store_lanes`]).
///
/// # Safety
/// The eight u32 at `ptr` (when `tail` and not `in_row`, those of the live lanes) are
/// readable and writable, and no other thread writes them meanwhile.
#[target_feature(enable = "avx2,fma")]
#[inline]
unsafe fn store<T>(ptr: *mut T, tail: bool, in_row: bool, live: __m256i, value: __m256i) {
    // SAFETY: by the caller's guarantee.
    unsafe {
        if !tail {
            _mm256_storeu_si256(ptr.cast::<__m256i>(), value)
        } else {
            // (A masked store reads nothing.)
            let old = if in_row {
                _mm256_loadu_si256(ptr.cast::<__m256i>())
            } else {
                _mm256_setzero_si256()
            };
            store_lanes(ptr, old, in_row, live, value)
        }
    }
}
