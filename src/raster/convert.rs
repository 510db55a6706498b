//! The number conversions llvmpipe applies between float attributes and stored bits: colour
//! to unorm8, window z to Z16/Z24 (fragment and clear paths), the two roundings used to snap
//! positions to 1/256 pixel, and the multiply-add used for plane evaluation.

/// Subpixel bits of snapped positions (`GL_SUBPIXEL_BITS`).
pub const SUBPIXEL_BITS: u32 = 8;
/// One pixel in snapped units.
pub const SUBPIXEL_ONE: i64 = 1 << SUBPIXEL_BITS;

/// Round a float in the i32 range to the nearest integer, ties to even: the SSE conversion
/// llvmpipe's code uses, one instruction (no saturation checks; callers clamp first).
#[inline(always)]
fn rint_i32(x: f32) -> i32 {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::{_mm_cvtss_si32, _mm_set_ss};
        // SAFETY: SSE is part of the x86-64 baseline. The default MXCSR rounding (which Rust
        // never changes) is nearest-even.
        unsafe { _mm_cvtss_si32(_mm_set_ss(x)) }
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        x.round_ties_even() as i32
    }
}

/// Float colour to unorm8: clamp to [0, 1] (NaN gives 0), then the float product `c * 255`
/// rounded half to even (§0 #1: the product is rounded to float before the tie is broken).
#[inline]
pub fn unorm8(c: f32) -> u8 {
    let c = if c > 0.0 { c.min(1.0) } else { 0.0 };
    rint_i32(c * 255.0) as u8
}

/// RGBA floats to bytes with [`unorm8`].
#[inline]
pub fn unorm8x4(c: [f32; 4]) -> [u8; 4] {
    [unorm8(c[0]), unorm8(c[1]), unorm8(c[2]), unorm8(c[3])]
}

/// Clamp a window z to [0, 1]; NaN becomes 0 so that conversions never see it.
#[inline]
fn clamp_unit(z: f32) -> f32 {
    if z > 0.0 { z.min(1.0) } else { 0.0 }
}

/// Fragment z to Z24 (§4.5): rint of the float product `z * 16777215`.
#[inline]
pub fn depth24(z: f32) -> u32 {
    rint_i32(clamp_unit(z) * 16_777_215.0) as u32
}

/// Fragment z to Z16 (§4.5): `z * (65535/65536) + 128` in float puts the rounded 16-bit value
/// in the low mantissa bits (the exponent is fixed at 2^7 for any z in [0, 1]).
#[inline]
pub fn depth16(z: f32) -> u32 {
    (clamp_unit(z) * (65535.0 / 65536.0) + 128.0).to_bits() & 0xffff
}

/// Fragment z to a buffer of `depth_bits` (16 or 24).
#[inline]
pub fn fragment_depth(z: f32, depth_bits: u32) -> u32 {
    if depth_bits == 16 {
        depth16(z)
    } else {
        depth24(z)
    }
}

/// The largest value a depth buffer of `depth_bits` holds.
#[inline]
pub fn depth_max(depth_bits: u32) -> u32 {
    if depth_bits == 16 { 0xffff } else { 0xff_ffff }
}

/// glClear of the whole buffer: the state tracker hands the double clear depth to the
/// driver, which packs it with `lrint(z * (2^n - 1))` in double precision.
pub fn clear_depth_direct(z: f64, depth_bits: u32) -> u32 {
    let max = depth_max(depth_bits);
    if z.is_nan() || z <= 0.0 {
        0
    } else if z >= 1.0 {
        max
    } else {
        (z * f64::from(max)).round_ties_even() as u32
    }
}

/// glClear limited by the scissor: Mesa draws a quad at NDC z = float(2z - 1), which the
/// viewport maps back with scale and offset 0.5, and the fragment conversion stores it.
/// (Measured against OSMesa: 4000/4000 values for Z16 and Z24.)
pub fn clear_depth_quad(z: f64, depth_bits: u32) -> u32 {
    let ndc = (z * 2.0 - 1.0) as f32;
    // ndc * 0.5 is exact, so fused or not the sum is rounded once.
    fragment_depth(ndc * 0.5 + 0.5, depth_bits)
}

/// Triangle vertex snapping: `(v - 0.5) * 256` in float, rounded half to even (the SSE
/// conversion llvmpipe uses). Callers have rejected non-finite and enormous coordinates.
#[inline]
pub fn snap_triangle(v: f32) -> i64 {
    let scaled = (v - 0.5) * SUBPIXEL_ONE as f32;
    #[cfg(target_arch = "x86_64")]
    {
        // The conversion itself (cvtss2si, rounding to nearest even as llvmpipe's does),
        // instead of a libm call: exact for |scaled| < 2^63, which callers guarantee.
        use core::arch::x86_64::{_mm_cvtss_si64, _mm_set_ss};
        // SAFETY: SSE is part of the x86-64 baseline.
        unsafe { _mm_cvtss_si64(_mm_set_ss(scaled)) }
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        scaled.round_ties_even() as i64
    }
}

/// llvmpipe's scalar rounding (`util_iround` on x86-64): add or subtract 0.5 in float, then
/// truncate, so halves go away from zero. Lines and points snap with this.
#[inline]
pub fn round_half_away(f: f32) -> i64 {
    if f >= 0.0 {
        (f + 0.5) as i64
    } else {
        (f - 0.5) as i64
    }
}

/// Line and point snapping: `round_half_away(256 * v)`.
#[inline]
pub fn snap_half_away(v: f32) -> i64 {
    round_half_away(SUBPIXEL_ONE as f32 * v)
}

/// `a * b + c`, fused when `FUSED` (llvmpipe's `fmuladd` on an FMA host), else two roundings.
#[inline(always)]
pub fn fmuladd<const FUSED: bool>(a: f32, b: f32, c: f32) -> f32 {
    if FUSED { a.mul_add(b, c) } else { a * b + c }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unorm8_ties_go_to_even() {
        assert_eq!(unorm8(0.5 / 255.0), 0);
        assert_eq!(unorm8(2.5 / 255.0), 2);
        assert_eq!(unorm8(1.5 / 255.0), 2);
        assert_eq!(unorm8(0.5), 128);
        assert_eq!(unorm8(0.0), 0);
        assert_eq!(unorm8(1.0), 255);
        assert_eq!(unorm8(-3.0), 0);
        assert_eq!(unorm8(7.0), 255);
        assert_eq!(unorm8(f32::NAN), 0);
        assert_eq!(unorm8(f32::INFINITY), 255);
    }

    #[test]
    fn unorm8_differs_from_floor_rule_only_at_float_ties() {
        // Every float whose product c*255 is exactly k + 0.5 with k even rounds down.
        let mut differing = 0;
        for k in 0..255u32 {
            let c = (k as f32 + 0.5) / 255.0;
            for c in [
                f32::from_bits(c.to_bits() - 1),
                c,
                f32::from_bits(c.to_bits() + 1),
            ] {
                // Half-up rounding of the same float product.
                let floor_rule = (f64::from(c * 255.0) + 0.5).floor() as u8;
                if unorm8(c) != floor_rule {
                    differing += 1;
                    assert_eq!(c * 255.0, k as f32 + 0.5);
                    assert_eq!(k % 2, 0);
                }
            }
        }
        assert!(differing > 0);
    }

    #[test]
    fn depth_conversion_examples() {
        assert_eq!(depth24(0.0), 0);
        assert_eq!(depth24(1.0), 0xff_ffff);
        assert_eq!(depth24(0.5), 8_388_608); // 8388607.5 rounds to even
        assert_eq!(depth24(-1.0), 0);
        assert_eq!(depth24(2.0), 0xff_ffff);
        assert_eq!(depth24(f32::NAN), 0);
        assert_eq!(depth16(0.0), 0);
        assert_eq!(depth16(1.0), 0xffff);
        assert_eq!(depth16(0.5), 32768); // 32767.5 rounds to even
        assert_eq!(depth16(1.0 / 65535.0), 1);
        // Two floats one ulp apart that land on the same Z24 value (§4.5).
        assert_eq!(depth24(0.099_999_99), depth24(0.099_999_96));
        // Double rounding: the float product decides, not the exact one.
        let z = 0.3_f32;
        assert_eq!(depth24(z), (z * 16_777_215.0).round_ties_even() as u32);
    }

    #[test]
    fn clear_depth_paths() {
        assert_eq!(clear_depth_direct(0.5, 24), 8_388_608);
        assert_eq!(clear_depth_direct(1.0, 24), 0xff_ffff);
        assert_eq!(clear_depth_direct(1.0, 16), 0xffff);
        assert_eq!(clear_depth_direct(0.0, 16), 0);
        assert_eq!(clear_depth_direct(0.25, 16), 16384); // 16383.75
        assert_eq!(clear_depth_quad(1.0, 24), 0xff_ffff);
        assert_eq!(clear_depth_quad(0.0, 16), 0);
    }

    #[test]
    fn snapping_roundings() {
        // Triangles: half to even after the -0.5 shift.
        assert_eq!(snap_triangle(2.5 + 0.5 / 256.0), 512);
        assert_eq!(snap_triangle(2.5 + 1.5 / 256.0), 514);
        assert_eq!(snap_triangle(2.5 + 0.75 / 256.0), 513);
        for k in 1022..=1026i64 {
            let v = 0.5 + (k as f32 + 0.5) / 256.0;
            let even = if k % 2 == 0 { k } else { k + 1 };
            assert_eq!(snap_triangle(v), even, "k = {k}");
        }
        // Lines and points: halves away from zero.
        assert_eq!(snap_half_away(0.5 / 256.0), 1);
        assert_eq!(snap_half_away(1.5 / 256.0), 2);
        assert_eq!(snap_half_away(-0.5 / 256.0), -1);
        assert_eq!(snap_half_away(0.25 / 256.0), 0);
        assert_eq!(round_half_away(1.5), 2);
        assert_eq!(round_half_away(2.5), 3);
    }
}
