//! The one switch for every vector path (vertex stage and rasterizer): which instruction sets
//! the host has, and `FIXEDGL_SIMD` limiting them: `0` turns all vector code off, `avx2`
//! keeps the loops off the AVX-512 registers. Every setting gives the scalar code's bits, so
//! the switch only shows that. Detected once per process. Also the lane shuffle the vertex
//! loops share.

use std::sync::OnceLock;

/// `FIXEDGL_SIMD`, read once.
fn setting() -> Option<&'static str> {
    static SETTING: OnceLock<Option<String>> = OnceLock::new();
    SETTING
        .get_or_init(|| std::env::var("FIXEDGL_SIMD").ok())
        .as_deref()
}

/// `FIXEDGL_SIMD` is not `0`.
fn allowed() -> bool {
    setting() != Some("0")
}

/// AVX2 may be used.
pub(crate) fn avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        static AVX2: OnceLock<bool> = OnceLock::new();
        *AVX2.get_or_init(|| allowed() && std::arch::is_x86_feature_detected!("avx2"))
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// AVX2 and FMA may be used.
pub(crate) fn avx2_fma() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        static FMA: OnceLock<bool> = OnceLock::new();
        *FMA.get_or_init(|| avx2() && std::arch::is_x86_feature_detected!("fma"))
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// The AVX2+FMA loops may also use AVX-512VL: the same 256-bit operations, with 32 vector
/// registers instead of 16, so that loops holding many planes or lights keep them in
/// registers (not `FIXEDGL_SIMD=avx2`).
pub(crate) fn avx512() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        static AVX512: OnceLock<bool> = OnceLock::new();
        *AVX512.get_or_init(|| {
            avx2_fma()
                && setting() != Some("avx2")
                && std::arch::is_x86_feature_detected!("avx512f")
                && std::arch::is_x86_feature_detected!("avx512vl")
        })
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// Enabled lights from which a draw's floating-point loops take 512-bit vectors on hosts
/// that lower their clock for such code (measured on an Intel Xeon host, light_eight_mixed
/// with 2, 4, 5, 6 and 8 of its lights: 1.02, 1.06, 1.09, 1.10 and 1.11 of the time with
/// 256-bit vectors only; scenes of one to three lights 0.88-0.98).
pub(crate) const MANY_LIGHTS: usize = 4;

/// A draw with `lights` enabled lights (0 when unlit) runs its floating-point loops (the
/// sixteen-lane lighting, the block loop's steps) in 512-bit vectors: where the host has
/// AVX-512 (not `FIXEDGL_SIMD=avx2`), always on hosts that run 512-bit operations as two
/// 256-bit halves at the full clock (AMD's), and on others only for [`MANY_LIGHTS`] lights
/// or more. Elsewhere 256-bit vectors: on an Intel Xeon host, 512-bit floating-point code
/// slowed everything else in the frame (a few 512-bit block steps in an unlit scene:
/// prim_quads_smooth 1.15; sixteen-lane lighting of one light: light_spot 1.04,
/// extreme_light_distance 1.14). Only a choice of speed: both widths give the same bits.
pub(crate) fn wide_float_vectors(lights: usize) -> bool {
    avx512() && lights > 0 && (full_rate_512() || lights >= MANY_LIGHTS)
}

/// 512-bit operations run as two 256-bit halves without lowering the clock (AMD).
fn full_rate_512() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        static AMD: OnceLock<bool> = OnceLock::new();
        *AMD.get_or_init(|| {
            // The vendor string of CPUID leaf 0 is in EBX, EDX, ECX.
            let leaf = core::arch::x86_64::__cpuid(0);
            let vendor = [leaf.ebx, leaf.edx, leaf.ecx].map(u32::to_le_bytes);
            vendor.as_flattened() == b"AuthenticAMD"
        })
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// Four rows of eight lanes to eight quads and back: row `k` lane `j` moves to quad `j`
/// element `k`, quads `j` and `j + 4` sharing a register (low and high half). The vertex
/// loops turn a chunk of vertices (structures of four floats) into lanes and back with it.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
pub(crate) fn transpose(a: [core::arch::x86_64::__m256; 4]) -> [core::arch::x86_64::__m256; 4] {
    use core::arch::x86_64::*;
    let t0 = _mm256_unpacklo_ps(a[0], a[1]);
    let t1 = _mm256_unpackhi_ps(a[0], a[1]);
    let t2 = _mm256_unpacklo_ps(a[2], a[3]);
    let t3 = _mm256_unpackhi_ps(a[2], a[3]);
    [
        _mm256_shuffle_ps::<0x44>(t0, t2),
        _mm256_shuffle_ps::<0xee>(t0, t2),
        _mm256_shuffle_ps::<0x44>(t1, t3),
        _mm256_shuffle_ps::<0xee>(t1, t3),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Unlit draws never take 512-bit vectors; many lights do wherever the host has
    /// AVX-512; fewer lights only on hosts that run 512-bit operations at the full clock.
    #[test]
    fn wide_vectors_follow_the_lights_and_the_host() {
        assert!(!wide_float_vectors(0));
        assert_eq!(wide_float_vectors(MANY_LIGHTS), avx512());
        assert_eq!(wide_float_vectors(8), avx512());
        assert_eq!(wide_float_vectors(1), avx512() && full_rate_512());
        assert_eq!(
            wide_float_vectors(MANY_LIGHTS - 1),
            avx512() && full_rate_512()
        );
    }
}
