//! The colour and depth stage of the specialised fragment-op loop ([`super::rows_ops`]) eight
//! fragments at a time with AVX2 and FMA: the IEEE operations of the scalar stage in the same
//! order (fused plane evaluation, the divide by the 1/w plane, unfused colour-sum add, fog
//! blend and products, the clamp and nearest-even conversions), so every lane gives the
//! scalar bits. The exponential fog factors go through the scalar `exp2` per lane.

use std::arch::x86_64::*;

use super::super::ops::{self, CHUNK, FOG_LINEAR};
use super::super::plan::FogPlan;
use super::super::setup::{Plane, Shading};

/// Fragments per vector step; `CHUNK` is a multiple of it.
const LANES: usize = 8;
const _: () = assert!(CHUNK.is_multiple_of(LANES));

/// A plane broadcast to the lanes.
#[derive(Clone, Copy)]
struct VPlane {
    a0: __m256,
    dadx: __m256,
    dady: __m256,
}

impl VPlane {
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    fn new(p: &Plane) -> VPlane {
        VPlane {
            a0: _mm256_set1_ps(p.a0),
            dadx: _mm256_set1_ps(p.dadx),
            dady: _mm256_set1_ps(p.dady),
        }
    }

    /// `fma(dady, y, fma(dadx, x, a0))` per lane, as `Plane::at::<true>`.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    fn at(&self, x: __m256, y: __m256) -> __m256 {
        _mm256_fmadd_ps(self.dady, y, _mm256_fmadd_ps(self.dadx, x, self.a0))
    }
}

/// `c > 0 ? min(c, 1) : 0`: MAXPS returns its second operand when either is NaN or both are
/// zeros, so NaN and -0 become +0 as in the scalar code.
#[target_feature(enable = "avx2,fma")]
#[inline]
fn clamp_unit(c: __m256) -> __m256 {
    _mm256_min_ps(_mm256_max_ps(c, _mm256_setzero_ps()), _mm256_set1_ps(1.0))
}

/// `unorm8` per lane (CVTPS2DQ rounds nearest-even with the default MXCSR, as `rint_i32`).
#[target_feature(enable = "avx2,fma")]
#[inline]
fn unorm8(c: __m256) -> __m256i {
    _mm256_cvtps_epi32(_mm256_mul_ps(clamp_unit(c), _mm256_set1_ps(255.0)))
}

/// The x coordinates of the eight fragments from `x`.
#[target_feature(enable = "avx2,fma")]
#[inline]
fn lanes_x(x: i32) -> __m256 {
    _mm256_cvtepi32_ps(_mm256_add_epi32(
        _mm256_set1_epi32(x),
        _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7),
    ))
}

/// Colours of the `n` fragments from `(x0, y)` into `out` as `colours_body::<SMOOTH, SPEC,
/// FOG, true>` computes them (lanes past `n` up to the next multiple of eight are written
/// too and never read).
#[target_feature(enable = "avx2,fma")]
pub(super) fn colours_avx2<const SMOOTH: bool, const SPEC: bool, const FOG: u8>(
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
        VPlane::new(&s.color[0]),
        VPlane::new(&s.color[1]),
        VPlane::new(&s.color[2]),
        VPlane::new(&s.color[3]),
    ];
    let specular = [
        VPlane::new(&s.specular[0]),
        VPlane::new(&s.specular[1]),
        VPlane::new(&s.specular[2]),
    ];
    let fog_plane = VPlane::new(&s.fog);
    let flat = s.flat_color.map(|v| _mm256_set1_ps(v));
    let fog_color = fog.color.map(|v| _mm256_set1_ps(v));
    let (fog_scale, fog_bias) = (_mm256_set1_ps(fog.params[0]), _mm256_set1_ps(fog.params[1]));
    let one = _mm256_set1_ps(1.0);
    for (step, chunk) in out.chunks_exact_mut(LANES).enumerate() {
        let start = step * LANES;
        if start >= n {
            break;
        }
        let xv = lanes_x(x0 + start as i32);
        let oow = _mm256_div_ps(one, inv_w.at(xv, yv));
        let mut c = flat;
        if SMOOTH {
            for ch in 0..4 {
                c[ch] = _mm256_mul_ps(color[ch].at(xv, yv), oow);
            }
            if SPEC {
                for ch in 0..3 {
                    c[ch] = _mm256_add_ps(c[ch], _mm256_mul_ps(specular[ch].at(xv, yv), oow));
                }
            }
        }
        if FOG != 0 {
            let coord = _mm256_mul_ps(fog_plane.at(xv, yv), oow);
            let f = if FOG == FOG_LINEAR {
                // saturate(c·scale + bias), unfused as in `fog_factor_of`.
                clamp_unit(_mm256_add_ps(_mm256_mul_ps(coord, fog_scale), fog_bias))
            } else {
                let mut lanes = [0.0f32; LANES];
                // SAFETY: `lanes` holds eight floats; the store needs no alignment.
                unsafe { _mm256_storeu_ps(lanes.as_mut_ptr(), coord) };
                let factors = lanes.map(|c| ops::fog_factor_of::<FOG>(fog, c));
                // SAFETY: as above.
                unsafe { _mm256_loadu_ps(factors.as_ptr()) }
            };
            let g = _mm256_sub_ps(one, f);
            for ch in 0..3 {
                c[ch] = _mm256_add_ps(_mm256_mul_ps(fog_color[ch], g), _mm256_mul_ps(c[ch], f));
            }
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
        let zc = clamp_unit(_mm256_add_ps(z_plane.at(xv, yv), z_offset));
        let depth = if Z16 {
            let biased = _mm256_add_ps(
                _mm256_mul_ps(zc, _mm256_set1_ps(65535.0 / 65536.0)),
                _mm256_set1_ps(128.0),
            );
            _mm256_and_si256(_mm256_castps_si256(biased), _mm256_set1_epi32(0xffff))
        } else {
            _mm256_cvtps_epi32(_mm256_mul_ps(zc, _mm256_set1_ps(16_777_215.0)))
        };
        // SAFETY: `chunk` is eight u32, 32 bytes; the store needs no alignment.
        unsafe { _mm256_storeu_si256(chunk.as_mut_ptr().cast::<__m256i>(), depth) };
    }
}
