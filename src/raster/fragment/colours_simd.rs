//! The specialised fragment-op loop ([`super::rows_ops`]) eight fragments at a time with AVX2
//! and FMA. The colour and depth stage does the IEEE operations of the scalar stage in the
//! same order (fused plane evaluation, the divide by the 1/w plane, unfused colour-sum add,
//! fog blend and products, the clamp and nearest-even conversions), so every lane gives the
//! scalar bits, the exponential fog factors included (`exp2_llvmpipe` per lane). The tail
//! does the 8-bit integer operations of the scalar tail per lane.

use std::arch::x86_64::*;

use super::super::framebuffer::FramebufferRows;

use super::super::lanes::{
    FogLanes, VPlane, clamp_unit, depth_mask, depth_value, load_lanes, store_lanes, unorm8,
};
use super::super::ops::{
    self, CHUNK, COLOUR_ADD, COLOUR_BLEND, COLOUR_DISCARD, COLOUR_LOGIC, COLOUR_OVER, FUNC_ADD,
    FUNC_MAX, FUNC_MIN, FUNC_SUBTRACT, OpsKernel,
};
use super::super::plan::{BlendFactor, BlendPlan, FogPlan, LogicOp, StencilOp, StencilPlan};
use super::super::setup::Shading;

/// Fragments per vector step; `CHUNK` is a multiple of it.
const LANES: usize = 8;
const _: () = assert!(CHUNK.is_multiple_of(LANES));

/// The x coordinates of the eight fragments from `x`.
#[target_feature(enable = "avx2,fma")]
#[inline]
fn lanes_x(x: i32) -> __m256 {
    _mm256_cvtepi32_ps(_mm256_add_epi32(
        _mm256_set1_epi32(x),
        _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7),
    ))
}

/// Defines the colour stage for one set of target features (the same source, so the same
/// operations; with AVX-512VL the compiler has 32 vector registers for them).
macro_rules! colours_variant {
    ($name:ident, $features:literal) => {
        /// Colours of the `n` fragments from `(x0, y)` into `out` as `colours_body::<SMOOTH, SPEC,
        /// FOG, true>` computes them (lanes past `n` up to the next multiple of eight are written
        /// too and never read).
        #[target_feature(enable = $features)]
        pub(super) fn $name<const SMOOTH: bool, const SPEC: bool, const FOG: u8>(
            s: &Shading,
            fog: &FogPlan,
            y: usize,
            x0: i32,
            n: usize,
            out: &mut [[u8; 4]; CHUNK],
        ) {
            let yv = _mm256_set1_ps(y as f32);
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
            let fog_lanes = FogLanes::new(s, fog);
            let flat = s.flat_color.map(|v| _mm256_set1_ps(v));
            let one = _mm256_set1_ps(1.0);
            // 1/w exactly 1 everywhere: the divide gives 1 and each product is its plane, bit for
            // bit, so both are left out.
            let unit_w = s.unit_w();
            for (step, chunk) in out.chunks_exact_mut(LANES).enumerate() {
                let start = step * LANES;
                if start >= n {
                    break;
                }
                let xv = lanes_x(x0 + start as i32);
                let oow = if unit_w {
                    one
                } else {
                    _mm256_div_ps(one, inv_w.at(xv, yv))
                };
                let divided = |v: __m256| if unit_w { v } else { _mm256_mul_ps(v, oow) };
                let mut c = flat;
                if SMOOTH {
                    for ch in 0..4 {
                        c[ch] = divided(color[ch].at(xv, yv));
                    }
                    if SPEC {
                        for ch in 0..3 {
                            c[ch] = _mm256_add_ps(c[ch], divided(specular[ch].at(xv, yv)));
                        }
                    }
                }
                if FOG != 0 {
                    fog_lanes.apply::<FOG>(&mut c, divided(fog_lanes.coordinates(xv, yv)));
                }
                let packed = _mm256_or_si256(
                    _mm256_or_si256(unorm8(c[0]), _mm256_slli_epi32(unorm8(c[1]), 8)),
                    _mm256_or_si256(
                        _mm256_slli_epi32(unorm8(c[2]), 16),
                        _mm256_slli_epi32(unorm8(c[3]), 24),
                    ),
                );
                // SAFETY: `chunk` is eight `[u8; 4]`, 32 bytes; the store needs no alignment.
                unsafe { _mm256_storeu_si256(chunk.as_mut_ptr().cast::<__m256i>(), packed) };
            }
        }
    };
}

colours_variant!(colours_avx2, "avx2,fma");
colours_variant!(colours_avx512, "avx2,fma,avx512f,avx512vl");

/// Converted depths of the `n` fragments from `(x0, y)` as `depths_body::<Z16, true>`.
#[target_feature(enable = "avx2,fma")]
pub(super) fn depths_avx2<const Z16: bool>(
    s: &Shading,
    y: usize,
    x0: i32,
    n: usize,
    out: &mut [u32; CHUNK],
) {
    let yv = _mm256_set1_ps(y as f32);
    let z_plane = VPlane::new(&s.z);
    let z_offset = _mm256_set1_ps(s.z_offset);
    for (step, chunk) in out.chunks_exact_mut(LANES).enumerate() {
        let start = step * LANES;
        if start >= n {
            break;
        }
        let xv = lanes_x(x0 + start as i32);
        let depth = depth_value::<Z16>(clamp_unit(_mm256_add_ps(z_plane.at(xv, yv), z_offset)));
        // SAFETY: `chunk` is eight u32, 32 bytes; the store needs no alignment.
        unsafe { _mm256_storeu_si256(chunk.as_mut_ptr().cast::<__m256i>(), depth) };
    }
}

/// `mul8` on the 16-bit lanes (products of bytes): t = a·b; t += t >> 8; (t + 128) >> 8. No
/// step leaves 16 bits (at most 65025 + 254 + 128).
#[target_feature(enable = "avx2,fma")]
#[inline]
fn mul8_epi16(a: __m256i, b: __m256i) -> __m256i {
    let t = _mm256_mullo_epi16(a, b);
    let t = _mm256_add_epi16(t, _mm256_srli_epi16(t, 8));
    _mm256_srli_epi16(_mm256_add_epi16(t, _mm256_set1_epi16(128)), 8)
}

/// `mul8` of every byte of `a` by the byte of `b` in the same position.
#[target_feature(enable = "avx2,fma")]
#[inline]
fn mul8_bytes(a: __m256i, b: __m256i) -> __m256i {
    let zero = _mm256_setzero_si256();
    let lo = mul8_epi16(_mm256_unpacklo_epi8(a, zero), _mm256_unpacklo_epi8(b, zero));
    let hi = mul8_epi16(_mm256_unpackhi_epi8(a, zero), _mm256_unpackhi_epi8(b, zero));
    _mm256_packus_epi16(lo, hi)
}

/// Defines the tail for one set of target features (as [`colours_variant`]).
macro_rules! tail_variant {
    ($name:ident, $features:literal) => {
        /// The specialised tail ([`ops::OpsKernel::tail`]) eight fragments at a time: stipple, the
        /// alpha range, the stencil test, the depth test and write, the stencil updates, and
        /// the colour operation `COLOUR` (discard, store, SRC_ALPHA over, ONE/ONE add, logic
        /// op, any blend) with the colour mask. Each lane is one pixel and nothing depends on
        /// another, so the bytes are those of the scalar tail.
        #[target_feature(enable = $features)]
        #[allow(clippy::too_many_arguments)]
        pub(super) fn $name<
            const ALPHA: bool,
            const STENCIL: bool,
            const DEPTH: bool,
            const COLOUR: u8,
        >(
            fb: &mut FramebufferRows,
            k: &OpsKernel,
            y: usize,
            x0: i32,
            n: usize,
            rgba: &[[u8; 4]; CHUNK],
            z: &[u32; CHUNK],
        ) {
            let n = n.min(CHUNK);
            let start = fb.index(x0 as usize, y);
            // The pixels from `x0` to the end of the row, up to the last step's eighth lane: a
            // step whose eight lanes lie there reads and writes all eight (the others as they
            // were read), as masked loads and stores are slow on AMD; the row is this thread's
            // (tiles are bands of whole rows). A step running past the row's end is masked.
            let room = (fb.width - x0 as usize)
                .min(n.next_multiple_of(LANES))
                .max(n);
            let colour = &mut fb.color[start..start + room];
            let depth: &mut [u32] = if DEPTH {
                &mut fb.depth[start..start + room]
            } else {
                &mut []
            };
            let lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
            let stipple = k
                .stipple
                .map(|p| _mm256_set1_epi32(p[(fb.height - 1 - y) & 31] as i32));
            let alpha = k.alpha.unwrap_or(ops::AlphaRange::ALL);
            let (alpha_lo, alpha_span) = (
                _mm256_set1_epi32(i32::from(alpha.lo)),
                _mm256_set1_epi32(i32::from(alpha.span)),
            );
            let alpha_invert = _mm256_set1_epi32(if alpha.invert { -1 } else { 0 });
            let mask = _mm256_set1_epi32(k.byte_mask as i32);
            let alpha_bytes = _mm256_setr_epi8(
                3, 3, 3, 3, 7, 7, 7, 7, 11, 11, 11, 11, 15, 15, 15, 15, 3, 3, 3, 3, 7, 7, 7, 7, 11,
                11, 11, 11, 15, 15, 15, 15,
            );
            let ones = _mm256_set1_epi32(-1);
            let stencil: &mut [u8] = if STENCIL {
                &mut fb.stencil[start..start + n]
            } else {
                &mut []
            };
            let st = k.stencil.unwrap_or(StencilPlan::KEEP);
            let stencil_reference = _mm256_set1_epi32(i32::from(st.reference));
            let stencil_value_mask = _mm256_set1_epi32(i32::from(st.value_mask));
            let stencil_write_mask = _mm256_set1_epi32(i32::from(st.write_mask));
            let stencil_fragment = _mm256_set1_epi32(i32::from(st.reference & st.value_mask));
            let mut i = 0;
            while i < n {
                let live = _mm256_cmpgt_epi32(_mm256_set1_epi32((n - i) as i32), lane);
                let whole = i + LANES <= room;
                // SAFETY: `rgba` and `z` hold CHUNK entries and `i + 8 <= CHUNK`.
                let src = unsafe { _mm256_loadu_si256(rgba.as_ptr().add(i).cast::<__m256i>()) };
                let mut pass = live;
                if let Some(bits) = stipple {
                    let column = _mm256_and_si256(
                        _mm256_add_epi32(_mm256_set1_epi32(x0.wrapping_add(i as i32)), lane),
                        _mm256_set1_epi32(31),
                    );
                    let shifted =
                        _mm256_srlv_epi32(bits, _mm256_sub_epi32(_mm256_set1_epi32(31), column));
                    let on = _mm256_and_si256(shifted, _mm256_set1_epi32(1));
                    pass = _mm256_and_si256(pass, _mm256_cmpeq_epi32(on, _mm256_set1_epi32(1)));
                }
                if ALPHA {
                    let a = _mm256_srli_epi32(src, 24);
                    let offset =
                        _mm256_and_si256(_mm256_sub_epi32(a, alpha_lo), _mm256_set1_epi32(0xff));
                    let inside = _mm256_cmpeq_epi32(_mm256_min_epu32(offset, alpha_span), offset);
                    pass = _mm256_and_si256(pass, _mm256_xor_si256(inside, alpha_invert));
                }
                if STENCIL {
                    let count = (n - i).min(LANES);
                    let mut bytes = [0u8; LANES];
                    if count == LANES {
                        bytes.copy_from_slice(&stencil[i..i + LANES]);
                    } else {
                        for (b, v) in bytes.iter_mut().zip(&stencil[i..i + count]) {
                            *b = *v;
                        }
                    }
                    let stored = _mm256_cvtepu8_epi32(_mm_set_epi64x(0, i64::from_le_bytes(bytes)));
                    let stored_masked = _mm256_and_si256(stored, stencil_value_mask);
                    let test = depth_mask(st.func, stencil_fragment, stored_masked);
                    let fail = _mm256_andnot_si256(test, pass);
                    pass = _mm256_and_si256(pass, test);
                    let depth_ok = if DEPTH {
                        // SAFETY: `i + 8 <= CHUNK`; with `whole` the eight lanes are pixels of the
                        // `depth` slice, else the masked load and store touch only the live lanes,
                        // pixels `i..n` of it.
                        unsafe {
                            let fragment = _mm256_loadu_si256(z.as_ptr().add(i).cast::<__m256i>());
                            let ptr = depth.as_mut_ptr().add(i).cast::<i32>();
                            let stored_depth = load_lanes(ptr, !whole, live);
                            let ok = depth_mask(k.depth_func, fragment, stored_depth);
                            if k.depth_write {
                                let written = _mm256_and_si256(pass, ok);
                                store_lanes(ptr, stored_depth, whole, written, fragment);
                            }
                            ok
                        }
                    } else {
                        ones
                    };
                    let zfail = _mm256_andnot_si256(depth_ok, pass);
                    pass = _mm256_and_si256(pass, depth_ok);
                    let update =
                        |op| stencil_update(op, stored, stencil_reference, stencil_write_mask);
                    let mut value = stored;
                    value = _mm256_blendv_epi8(value, update(st.fail), fail);
                    value = _mm256_blendv_epi8(value, update(st.zfail), zfail);
                    value = _mm256_blendv_epi8(value, update(st.zpass), pass);
                    // Lanes hold bytes: pack them (in lane order within each half) to eight bytes.
                    let words = _mm256_packus_epi32(value, value);
                    let packed = _mm256_packus_epi16(words, words);
                    let low = _mm_cvtsi128_si32(_mm256_castsi256_si128(packed)) as u32;
                    let high = _mm_cvtsi128_si32(_mm256_extracti128_si256::<1>(packed)) as u32;
                    let bytes = (u64::from(low) | (u64::from(high) << 32)).to_le_bytes();
                    if count == LANES {
                        stencil[i..i + LANES].copy_from_slice(&bytes);
                    } else {
                        for (dst, v) in stencil[i..i + count].iter_mut().zip(bytes) {
                            *dst = v;
                        }
                    }
                } else if DEPTH {
                    // SAFETY: `i + 8 <= CHUNK`; with `whole` the eight lanes are pixels of the
                    // `depth` slice, else the masked load and store touch only the live lanes,
                    // pixels `i..n`.
                    unsafe {
                        let fragment = _mm256_loadu_si256(z.as_ptr().add(i).cast::<__m256i>());
                        let ptr = depth.as_mut_ptr().add(i).cast::<i32>();
                        let stored = load_lanes(ptr, !whole, live);
                        pass = _mm256_and_si256(pass, depth_mask(k.depth_func, fragment, stored));
                        if k.depth_write {
                            store_lanes(ptr, stored, whole, pass, fragment);
                        }
                    }
                }
                if COLOUR != COLOUR_DISCARD && _mm256_testz_si256(pass, pass) == 0 {
                    // SAFETY: as for the depth, within the `colour` slice.
                    unsafe {
                        let ptr = colour.as_mut_ptr().add(i).cast::<i32>();
                        let dst = load_lanes(ptr, !whole, live);
                        let out = match COLOUR {
                            COLOUR_OVER => {
                                let a = _mm256_shuffle_epi8(src, alpha_bytes);
                                let inv = _mm256_xor_si256(a, ones);
                                _mm256_adds_epu8(mul8_bytes(src, a), mul8_bytes(dst, inv))
                            }
                            COLOUR_ADD => _mm256_adds_epu8(src, dst),
                            COLOUR_LOGIC => logic(k.logic, src, dst),
                            COLOUR_BLEND => blend(&k.blend, src, dst),
                            _ => src,
                        };
                        let merged = _mm256_or_si256(
                            _mm256_and_si256(out, mask),
                            _mm256_andnot_si256(mask, dst),
                        );
                        store_lanes(ptr, dst, whole, pass, merged);
                    }
                }
                i += LANES;
            }
        }
    };
}

tail_variant!(tail_avx2, "avx2,fma");
tail_variant!(tail_avx512, "avx2,fma,avx512f,avx512vl");

/// `ops::stencil_update` on lanes of u32 holding bytes: `op` on `old`, through the write mask.
#[target_feature(enable = "avx2,fma")]
#[inline]
fn stencil_update(op: StencilOp, old: __m256i, reference: __m256i, write_mask: __m256i) -> __m256i {
    let one = _mm256_set1_epi32(1);
    let byte = _mm256_set1_epi32(0xff);
    let new = match op {
        StencilOp::Keep => return old,
        StencilOp::Zero => _mm256_setzero_si256(),
        StencilOp::Replace => reference,
        StencilOp::Incr => _mm256_min_epi32(_mm256_add_epi32(old, one), byte),
        StencilOp::Decr => _mm256_max_epi32(_mm256_sub_epi32(old, one), _mm256_setzero_si256()),
        StencilOp::Invert => _mm256_xor_si256(old, byte),
        StencilOp::IncrWrap => _mm256_and_si256(_mm256_add_epi32(old, one), byte),
        StencilOp::DecrWrap => _mm256_and_si256(_mm256_sub_epi32(old, one), byte),
    };
    _mm256_or_si256(
        _mm256_andnot_si256(write_mask, old),
        _mm256_and_si256(new, write_mask),
    )
}

/// `ops::logic32` on vectors (every op is bitwise).
#[target_feature(enable = "avx2,fma")]
#[inline]
fn logic(op: LogicOp, s: __m256i, d: __m256i) -> __m256i {
    let ones = _mm256_set1_epi32(-1);
    let not = |v| _mm256_xor_si256(v, ones);
    match op {
        LogicOp::Clear => _mm256_setzero_si256(),
        LogicOp::And => _mm256_and_si256(s, d),
        LogicOp::AndReverse => _mm256_andnot_si256(d, s),
        LogicOp::Copy => s,
        LogicOp::AndInverted => _mm256_andnot_si256(s, d),
        LogicOp::Noop => d,
        LogicOp::Xor => _mm256_xor_si256(s, d),
        LogicOp::Or => _mm256_or_si256(s, d),
        LogicOp::Nor => not(_mm256_or_si256(s, d)),
        LogicOp::Equiv => not(_mm256_xor_si256(s, d)),
        LogicOp::Invert => not(d),
        LogicOp::OrReverse => _mm256_or_si256(s, not(d)),
        LogicOp::CopyInverted => not(s),
        LogicOp::OrInverted => _mm256_or_si256(not(s), d),
        LogicOp::Nand => not(_mm256_and_si256(s, d)),
        LogicOp::Set => ones,
    }
}

/// The bytes of blend factor `f` for every channel of eight pixels (`ops::blend`'s factor;
/// `rgb` selects the colour channels' meaning of SRC_ALPHA_SATURATE).
#[target_feature(enable = "avx2,fma")]
#[inline]
fn factor(f: BlendFactor, rgb: bool, src: __m256i, dst: __m256i, constant: __m256i) -> __m256i {
    let alpha_bytes = _mm256_setr_epi8(
        3, 3, 3, 3, 7, 7, 7, 7, 11, 11, 11, 11, 15, 15, 15, 15, 3, 3, 3, 3, 7, 7, 7, 7, 11, 11, 11,
        11, 15, 15, 15, 15,
    );
    let ones = _mm256_set1_epi32(-1);
    let not = |v| _mm256_xor_si256(v, ones);
    let src_alpha = _mm256_shuffle_epi8(src, alpha_bytes);
    let dst_alpha = _mm256_shuffle_epi8(dst, alpha_bytes);
    match f {
        BlendFactor::Zero => _mm256_setzero_si256(),
        BlendFactor::One => ones,
        BlendFactor::SrcColor => src,
        BlendFactor::OneMinusSrcColor => not(src),
        BlendFactor::DstColor => dst,
        BlendFactor::OneMinusDstColor => not(dst),
        BlendFactor::SrcAlpha => src_alpha,
        BlendFactor::OneMinusSrcAlpha => not(src_alpha),
        BlendFactor::DstAlpha => dst_alpha,
        BlendFactor::OneMinusDstAlpha => not(dst_alpha),
        BlendFactor::SrcAlphaSaturate if rgb => _mm256_min_epu8(src_alpha, not(dst_alpha)),
        BlendFactor::SrcAlphaSaturate => ones,
        BlendFactor::ConstantColor => constant,
        BlendFactor::OneMinusConstantColor => not(constant),
        BlendFactor::ConstantAlpha => _mm256_shuffle_epi8(constant, alpha_bytes),
        BlendFactor::OneMinusConstantAlpha => not(_mm256_shuffle_epi8(constant, alpha_bytes)),
    }
}

/// One blend equation on all bytes with the given factors (`scaled` is `mul8` throughout:
/// `mul8(v, 255) == v` and `mul8(v, 0) == 0`).
#[target_feature(enable = "avx2,fma")]
#[inline]
fn equation(eq: u32, src: __m256i, dst: __m256i, sf: __m256i, df: __m256i) -> __m256i {
    match eq {
        FUNC_MIN => _mm256_min_epu8(src, dst),
        FUNC_MAX => _mm256_max_epu8(src, dst),
        _ => {
            let s = mul8_bytes(src, sf);
            let d = mul8_bytes(dst, df);
            match eq {
                FUNC_ADD => _mm256_adds_epu8(s, d),
                FUNC_SUBTRACT => _mm256_subs_epu8(s, d),
                _ => _mm256_subs_epu8(d, s),
            }
        }
    }
}

/// `ops::blend` on eight pixels: the colour channels with the rgb factors and equation, alpha
/// with the alpha ones.
#[target_feature(enable = "avx2,fma")]
#[inline]
fn blend(b: &BlendPlan, src: __m256i, dst: __m256i) -> __m256i {
    let constant = _mm256_set1_epi32(u32::from_le_bytes(b.color) as i32);
    let rgb = equation(
        b.equation_rgb,
        src,
        dst,
        factor(b.src_rgb, true, src, dst, constant),
        factor(b.dst_rgb, true, src, dst, constant),
    );
    let alpha = equation(
        b.equation_alpha,
        src,
        dst,
        factor(b.src_alpha, false, src, dst, constant),
        factor(b.dst_alpha, false, src, dst, constant),
    );
    let alpha_lane = _mm256_set1_epi32(0xff00_0000_u32 as i32);
    _mm256_blendv_epi8(rgb, alpha, alpha_lane)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::lighting::exp2_llvmpipe;
    use crate::pipeline::lighting::simd::exp2;

    #[test]
    fn vector_exp2_is_the_scalar_exp2() {
        if !super::super::simd_available() {
            return;
        }
        let mut inputs = vec![
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            0.0,
            -0.0,
            128.0,
            127.99999,
            -126.99999,
            -127.0,
            -1e30,
            1e30,
            f32::MIN_POSITIVE,
            -f32::MIN_POSITIVE,
        ];
        for k in -130..=130 {
            let v = k as f32;
            inputs.extend([
                v,
                f32::from_bits(v.to_bits() + 1),
                f32::from_bits(v.to_bits().wrapping_sub(1)),
            ]);
        }
        let mut state = 12345u64;
        while inputs.len() < 2_000_000 {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let bits = (state >> 32) as u32;
            // Mostly the fog range (-40..0), also any float.
            let v = if bits.is_multiple_of(4) {
                f32::from_bits(bits)
            } else {
                -((bits >> 8) as f32 / (1u32 << 24) as f32) * 40.0
            };
            inputs.push(v);
        }
        inputs.truncate(inputs.len() / LANES * LANES);
        for chunk in inputs.chunks_exact(LANES) {
            // SAFETY: AVX2 and FMA were confirmed above; the chunk holds eight floats.
            let out = unsafe {
                let mut out = [0.0f32; LANES];
                _mm256_storeu_ps(out.as_mut_ptr(), exp2(_mm256_loadu_ps(chunk.as_ptr())));
                out
            };
            for (&x, &y) in chunk.iter().zip(&out) {
                let expected = exp2_llvmpipe(x);
                assert!(
                    expected.to_bits() == y.to_bits() || expected.is_nan() && y.is_nan(),
                    "exp2({x:e}) = {expected:e}, vector {y:e}"
                );
            }
        }
    }
}
