//! AVX2 lane helpers shared by the vector span loop (`span_simd`), the block loop
//! (`block_simd`) and the vector fragment-op loop (`fragment::colours_simd`): broadcast
//! planes, fog, the unorm8 conversion and the depth comparison, each giving the scalar code's
//! bits per lane, and the loads and stores of eight pixels that keep clear of masked stores
//! where they can.

use std::arch::x86_64::*;

use super::ops::FOG_LINEAR;
use super::plan::{DepthFunc, FogPlan};
use super::setup::{Plane, Shading};
use crate::pipeline::lighting::simd::exp2;

/// A plane broadcast to the lanes.
#[derive(Clone, Copy)]
pub(super) struct VPlane {
    a0: __m256,
    dadx: __m256,
    dady: __m256,
}

impl VPlane {
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) fn new(p: &Plane) -> VPlane {
        VPlane {
            a0: _mm256_set1_ps(p.a0),
            dadx: _mm256_set1_ps(p.dadx),
            dady: _mm256_set1_ps(p.dady),
        }
    }

    /// `fma(dady, y, fma(dadx, x, a0))` per lane, as `Plane::at::<true>`.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) fn at(&self, x: __m256, y: __m256) -> __m256 {
        _mm256_fmadd_ps(self.dady, y, _mm256_fmadd_ps(self.dadx, x, self.a0))
    }
}

/// A primitive's fog broadcast to the lanes: its fog-coordinate plane (divided by 1/w like
/// the colours) and the fog plan's constants.
#[derive(Clone, Copy)]
pub(super) struct FogLanes {
    plane: VPlane,
    color: [__m256; 3],
    /// The fog plan's parameters (`FogPlan::params`).
    params: [__m256; 4],
}

impl FogLanes {
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) fn new(s: &Shading, fog: &FogPlan) -> FogLanes {
        FogLanes {
            plane: VPlane::new(&s.fog),
            color: fog.color.map(|v| _mm256_set1_ps(v)),
            params: fog.params.map(|v| _mm256_set1_ps(v)),
        }
    }

    /// The plane's fog coordinates before the divide by 1/w.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) fn coordinates(&self, x: __m256, y: __m256) -> __m256 {
        self.plane.at(x, y)
    }

    /// Blend the rgb of the colours `c` toward the fog colour by the fog factors of the
    /// (divided) fog coordinates `coord`, in mode `FOG` (not 0), as `ops::fog_factor_of` and
    /// `ops::apply_fog` do: the linear factor `saturate(c·scale + bias)` unfused, the
    /// exponential ones `saturate(exp2(-(c·d)))` and `saturate(exp2(-(c·d)²))`, then
    /// `fog·(1 - f) + c·f` unfused per channel.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) fn apply<const FOG: u8>(&self, c: &mut [__m256; 4], coord: __m256) {
        let f = if FOG == FOG_LINEAR {
            clamp_unit(_mm256_add_ps(
                _mm256_mul_ps(coord, self.params[0]),
                self.params[1],
            ))
        } else {
            let arg = if FOG == super::ops::FOG_EXP {
                _mm256_mul_ps(coord, self.params[2])
            } else {
                let t = _mm256_mul_ps(coord, self.params[3]);
                _mm256_mul_ps(t, t)
            };
            clamp_unit(exp2(_mm256_xor_ps(arg, _mm256_set1_ps(-0.0))))
        };
        let g = _mm256_sub_ps(_mm256_set1_ps(1.0), f);
        for (c, fog) in c.iter_mut().zip(&self.color) {
            *c = _mm256_add_ps(_mm256_mul_ps(*fog, g), _mm256_mul_ps(*c, f));
        }
    }
}

/// `unorm8`'s clamp: `c > 0 ? min(c, 1) : 0`. MAXPS returns its second operand when either is
/// NaN or both are zeros, so NaN and -0 become +0 as in the scalar code.
#[target_feature(enable = "avx2,fma")]
#[inline]
pub(super) fn clamp_unit(c: __m256) -> __m256 {
    _mm256_min_ps(_mm256_max_ps(c, _mm256_setzero_ps()), _mm256_set1_ps(1.0))
}

/// Unsigned `a > b` on lanes of u32.
#[target_feature(enable = "avx2,fma")]
#[inline]
fn gt_u32(a: __m256i, b: __m256i) -> __m256i {
    let bias = _mm256_set1_epi32(i32::MIN);
    _mm256_cmpgt_epi32(_mm256_xor_si256(a, bias), _mm256_xor_si256(b, bias))
}

/// The lanes where the depth test passes (all ones) for `fragment` against `stored`.
#[target_feature(enable = "avx2,fma")]
#[inline]
pub(super) fn depth_mask(func: DepthFunc, fragment: __m256i, stored: __m256i) -> __m256i {
    let ones = _mm256_set1_epi32(-1);
    match func {
        DepthFunc::Never => _mm256_setzero_si256(),
        DepthFunc::Less => gt_u32(stored, fragment),
        DepthFunc::Equal => _mm256_cmpeq_epi32(fragment, stored),
        DepthFunc::LessEqual => _mm256_xor_si256(gt_u32(fragment, stored), ones),
        DepthFunc::Greater => gt_u32(fragment, stored),
        DepthFunc::NotEqual => _mm256_xor_si256(_mm256_cmpeq_epi32(fragment, stored), ones),
        DepthFunc::GreaterEqual => _mm256_xor_si256(gt_u32(stored, fragment), ones),
        DepthFunc::Always => ones,
    }
}

/// Clamped depth lanes (`z` in [0, 1]) as the buffer stores them: `depth16` or `depth24`
/// per lane.
#[target_feature(enable = "avx2,fma")]
#[inline]
pub(super) fn depth_value<const Z16: bool>(zc: __m256) -> __m256i {
    if Z16 {
        let biased = _mm256_add_ps(
            _mm256_mul_ps(zc, _mm256_set1_ps(65535.0 / 65536.0)),
            _mm256_set1_ps(128.0),
        );
        _mm256_and_si256(_mm256_castps_si256(biased), _mm256_set1_epi32(0xffff))
    } else {
        _mm256_cvtps_epi32(_mm256_mul_ps(zc, _mm256_set1_ps(16_777_215.0)))
    }
}

/// Float colour lanes to unorm8 lanes (0..=255 in each u32), as `unorm8`.
/// CVTPS2DQ rounds with MXCSR, nearest-even, as `rint_i32`.
#[target_feature(enable = "avx2,fma")]
#[inline]
pub(super) fn unorm8(c: __m256) -> __m256i {
    _mm256_cvtps_epi32(_mm256_mul_ps(clamp_unit(c), _mm256_set1_ps(255.0)))
}

/// Eight u32 at `ptr`, or (when `masked`) only the lanes of `live`, the others zero.
///
/// # Safety
/// The eight u32 at `ptr` (when `masked`, those of the live lanes) are readable.
#[target_feature(enable = "avx2,fma")]
#[inline]
pub(super) unsafe fn load_lanes<T>(ptr: *const T, masked: bool, live: __m256i) -> __m256i {
    // SAFETY: by the caller's guarantee.
    unsafe {
        if masked {
            _mm256_maskload_epi32(ptr.cast::<i32>(), live)
        } else {
            _mm256_loadu_si256(ptr.cast::<__m256i>())
        }
    }
}

/// Store the lanes of `value` that `written` selects at `ptr`: when `whole`, all eight, the
/// others from `old` (what was read there), else by a masked store. Masked stores are slow
/// on AMD (time samples: three fifths of a span loop's time after one), so a caller whose
/// eight pixels lie in a row it alone writes (tiles are bands of whole rows) passes `whole`.
///
/// # Safety
/// The eight u32 at `ptr` (unless `whole`, those `written` selects) are writable, and when
/// `whole` no other thread writes them meanwhile.
#[target_feature(enable = "avx2,fma")]
#[inline]
pub(super) unsafe fn store_lanes<T>(
    ptr: *mut T,
    old: __m256i,
    whole: bool,
    written: __m256i,
    value: __m256i,
) {
    // SAFETY: by the caller's guarantee.
    unsafe {
        if whole {
            let merged = _mm256_blendv_epi8(old, value, written);
            _mm256_storeu_si256(ptr.cast::<__m256i>(), merged)
        } else {
            _mm256_maskstore_epi32(ptr.cast::<i32>(), written, value)
        }
    }
}
