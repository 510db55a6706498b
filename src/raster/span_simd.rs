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
use super::lanes::{
    FogLanes, VPlane, clamp_unit, depth_mask, depth_value, load_lanes, store_lanes, unorm8,
};
use super::plan::PixelRect;

/// Pixels per vector step.
const LANES: i32 = 8;

/// Spans at most this wide are paired: two of them (consecutive rows) share one vector step,
/// four lanes each (thin triangles' spans are mostly one to four pixels: measured, nine in
/// ten on light_normalize).
const HALF: i32 = 4;

/// A primitive's planes broadcast to the lanes, and what a step of eight fragments computes
/// from them (the lanes' positions are the step's, any mix of rows).
pub(super) struct ChunkPlanes {
    z: VPlane,
    z_offset: __m256,
    inv_w: VPlane,
    color: [VPlane; 4],
    specular: [VPlane; 3],
    /// 1/w is exactly 1 everywhere (orthographic drawing with w = 1): the divide gives 1 and
    /// the products are the colour planes themselves, bit for bit, so both are left out.
    unit_w: bool,
    flat: __m256i,
    /// The bytes the colour mask keeps from the buffer.
    keep_mask: __m256i,
}

impl ChunkPlanes {
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) fn new(inputs: &SpanInputs) -> ChunkPlanes {
        let s = inputs.shading;
        let m = inputs.color_mask.map(|on| if on { 0 } else { 0xff_u8 });
        ChunkPlanes {
            z: VPlane::new(&s.z),
            z_offset: _mm256_set1_ps(s.z_offset),
            inv_w: VPlane::new(&s.inv_w),
            color: core::array::from_fn(|ch| VPlane::new(&s.color.channel(ch))),
            specular: core::array::from_fn(|ch| VPlane::new(&s.specular.channel(ch))),
            unit_w: s.unit_w(),
            flat: _mm256_set1_epi32(u32::from_le_bytes(s.rgba) as i32),
            keep_mask: _mm256_set1_epi32(u32::from_le_bytes(m) as i32),
        }
    }

    /// The fragments' depth values, as the buffer stores them.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) fn depth<const Z16: bool>(&self, xv: __m256, yv: __m256) -> __m256i {
        depth_value::<Z16>(clamp_unit(_mm256_add_ps(self.z.at(xv, yv), self.z_offset)))
    }

    /// 1 over the 1/w plane per lane, or `None` where 1/w is exactly 1 (`unit_w`).
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    fn oow(&self, xv: __m256, yv: __m256) -> Option<__m256> {
        (!self.unit_w).then(|| _mm256_div_ps(_mm256_set1_ps(1.0), self.inv_w.at(xv, yv)))
    }

    /// The smooth colours (with the colour sum when `SPEC`), divided by 1/w.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    fn smooth_colours<const SPEC: bool>(
        &self,
        oow: Option<__m256>,
        xv: __m256,
        yv: __m256,
    ) -> [__m256; 4] {
        let mut c: [__m256; 4] = core::array::from_fn(|ch| divided(self.color[ch].at(xv, yv), oow));
        if SPEC {
            for (c, specular) in c.iter_mut().zip(&self.specular) {
                *c = _mm256_add_ps(*c, divided(specular.at(xv, yv), oow));
            }
        }
        c
    }

    /// The fragments' colours, packed RGBA.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) fn rgba<const SMOOTH: bool, const SPEC: bool>(
        &self,
        xv: __m256,
        yv: __m256,
    ) -> __m256i {
        if !SMOOTH {
            return self.flat;
        }
        pack(self.smooth_colours::<SPEC>(self.oow(xv, yv), xv, yv))
    }

    /// The fragments' colours under fog mode `FOG` (not 0), packed RGBA, as the fragment-op
    /// loop's colour stage gives them: the colours (or the flat colour `flat`) and the fog
    /// coordinates divided by 1/w, then blended toward the fog colour.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) fn rgba_fogged<const SMOOTH: bool, const SPEC: bool, const FOG: u8>(
        &self,
        fog: &FogLanes,
        flat: &[__m256; 4],
        xv: __m256,
        yv: __m256,
    ) -> __m256i {
        let oow = self.oow(xv, yv);
        let mut c = if SMOOTH {
            self.smooth_colours::<SPEC>(oow, xv, yv)
        } else {
            *flat
        };
        fog.apply::<FOG>(&mut c, divided(fog.coordinates(xv, yv), oow));
        pack(c)
    }

    /// What a fragment that passes writes over the buffer's `dst` under the colour mask.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) fn masked(&self, rgba: __m256i, dst: __m256i) -> __m256i {
        _mm256_or_si256(
            _mm256_andnot_si256(self.keep_mask, rgba),
            _mm256_and_si256(self.keep_mask, dst),
        )
    }
}

/// `v` divided by 1/w: times `oow`, or `v` itself where 1/w is exactly 1.
#[target_feature(enable = "avx2,fma")]
#[inline]
fn divided(v: __m256, oow: Option<__m256>) -> __m256 {
    match oow {
        Some(oow) => _mm256_mul_ps(v, oow),
        None => v,
    }
}

/// Colour lanes as unorm8 bytes, packed RGBA.
#[target_feature(enable = "avx2,fma")]
#[inline]
fn pack(c: [__m256; 4]) -> __m256i {
    let [r, g, b, a] = c.map(|c| unorm8(c));
    _mm256_or_si256(
        _mm256_or_si256(r, _mm256_slli_epi32::<8>(g)),
        _mm256_or_si256(_mm256_slli_epi32::<16>(b), _mm256_slli_epi32::<24>(a)),
    )
}

/// Defines the span loop for one set of target features (the same source, so the same
/// operations: with AVX-512VL the compiler has 32 vector registers for the 256-bit
/// operations, and the planes stay in registers instead of on the stack).
macro_rules! rows_variant {
    ($name:ident, $features:literal) => {
        /// The rows of `area` that `coverage` covers, each span as [`span_body`] (fused)
        /// eight pixels at a time, or two short spans of consecutive rows four pixels each;
        /// the plane constants are broadcast once per primitive.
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
            let planes = ChunkPlanes::new(inputs);
            let lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
            let half_lane = _mm256_setr_epi32(0, 1, 2, 3, 0, 1, 2, 3);
            let ones = _mm256_set1_epi32(-1);
            let mut batch = SpanBatch::default();
            let mut chunk = area;
            while chunk.y0 < area.y1 {
                chunk.y1 = (chunk.y0 + SPAN_BATCH as i32).min(area.y1);
                coverage.collect_spans(chunk, &mut batch);
                chunk.y0 = chunk.y1;
                let spans = batch.spans();
                let mut next = 0;
                while next < spans.len() {
                    let (y, x0, x1) = spans[next];
                    next += 1;
                    let y = y as usize;
                    let row = fb.row_start(y);
                    // Four pixels from x0 lie in the row and in the buffer.
                    let half_fits = |row: usize, x0: i32| {
                        x0 >= 0
                            && x0 + HALF <= fb.width as i32
                            && row + (x0 + HALF) as usize <= fb.color.len()
                            && (!DEPTH || row + (x0 + HALF) as usize <= fb.depth.len())
                    };
                    // (Two spans of one row could overlap, and the second store would undo the
                    // first: convex coverages give one span per row, and one compare makes
                    // sure.)
                    if x1 - x0 <= HALF
                        && let Some(&(y_b, x0_b, x1_b)) = spans.get(next)
                        && x1_b - x0_b <= HALF
                        && y_b as usize != y
                    {
                        let row_b = fb.row_start(y_b as usize);
                        if half_fits(row, x0) && half_fits(row_b, x0_b) {
                            next += 1;
                            let starts = _mm256_setr_epi32(x0, x0, x0, x0, x0_b, x0_b, x0_b, x0_b);
                            let (a, b) = (x1 - x0, x1_b - x0_b);
                            let widths = _mm256_setr_epi32(a, a, a, a, b, b, b, b);
                            let live = _mm256_cmpgt_epi32(widths, half_lane);
                            let xv = _mm256_cvtepi32_ps(_mm256_add_epi32(starts, half_lane));
                            let (ya, yb) = (y as f32, y_b as f32);
                            let yv = _mm256_setr_ps(ya, ya, ya, ya, yb, yb, yb, yb);
                            let index_a = row + x0 as usize;
                            let index_b = row_b + x0_b as usize;
                            let mut pass = live;
                            if DEPTH {
                                let fragment = planes.depth::<Z16>(xv, yv);
                                let depth_ptr = fb.depth.as_mut_ptr();
                                // SAFETY: four u32 from each index lie in `fb.depth` and in
                                // their row (`half_fits`), rows of this thread's band; the
                                // lanes not live are written back as read.
                                unsafe {
                                    let (a, b) = (depth_ptr.add(index_a), depth_ptr.add(index_b));
                                    let stored = _mm256_loadu2_m128i(
                                        b.cast::<__m128i>(),
                                        a.cast::<__m128i>(),
                                    );
                                    pass = _mm256_and_si256(
                                        depth_mask(inputs.depth_func, fragment, stored),
                                        live,
                                    );
                                    if _mm256_testz_si256(pass, pass) != 0 {
                                        continue;
                                    }
                                    if inputs.depth_write {
                                        let merged = _mm256_blendv_epi8(stored, fragment, pass);
                                        _mm256_storeu2_m128i(
                                            b.cast::<__m128i>(),
                                            a.cast::<__m128i>(),
                                            merged,
                                        );
                                    }
                                }
                            }
                            let rgba = planes.rgba::<SMOOTH, SPEC>(xv, yv);
                            let color_ptr = fb.color.as_mut_ptr().cast::<u32>();
                            // SAFETY: as for the depth above, in `fb.color`.
                            unsafe {
                                let (a, b) = (color_ptr.add(index_a), color_ptr.add(index_b));
                                let dst =
                                    _mm256_loadu2_m128i(b.cast::<__m128i>(), a.cast::<__m128i>());
                                let written = if MASKED {
                                    planes.masked(rgba, dst)
                                } else {
                                    rgba
                                };
                                let out = _mm256_blendv_epi8(dst, written, pass);
                                _mm256_storeu2_m128i(b.cast::<__m128i>(), a.cast::<__m128i>(), out);
                            }
                            continue;
                        }
                    }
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
                        // The last chunk of a span may be short: its lanes past `x1` are
                        // computed but not stored (read and written back unchanged when inside
                        // the row, else neither loaded from nor stored to the buffer).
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
                            let fragment = planes.depth::<Z16>(xv, yv);
                            // SAFETY: the live lanes are pixels `index..row + x1`, inside
                            // `fb.depth` (checked above), and with `in_row` all eight are
                            // pixels of row `y`; otherwise the masked load touches only the
                            // live ones.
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
                        let rgba = planes.rgba::<SMOOTH, SPEC>(xv, yv);
                        // SAFETY: the live lanes are pixels `index..row + x1`, inside
                        // `fb.color` (checked above), and with `in_row` all eight are pixels of
                        // row `y`; each pixel is four bytes.
                        let dst_ptr = unsafe { color_ptr.add(index) };
                        let out = if MASKED || DEPTH {
                            // SAFETY: as above.
                            let dst = unsafe { load_lanes(dst_ptr, tail && !in_row, live) };
                            let written = if MASKED {
                                planes.masked(rgba, dst)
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
