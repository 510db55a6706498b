//! The one switch for every vector path (vertex stage and rasterizer): which instruction sets
//! the host has, and `FIXEDGL_SIMD=0` turning all vector code off (it gives the scalar code's
//! bits, so the switch only shows that). Detected once per process.

use std::sync::OnceLock;

/// `FIXEDGL_SIMD` is not `0`.
fn allowed() -> bool {
    static ALLOWED: OnceLock<bool> = OnceLock::new();
    *ALLOWED.get_or_init(|| std::env::var_os("FIXEDGL_SIMD").is_none_or(|v| v != "0"))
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
