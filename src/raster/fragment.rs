//! Per-fragment work for a set-up primitive inside one pixel rectangle: attribute evaluation
//! at pixel centres from absolute coordinates, the depth test, colour conversion and the
//! colour-masked store. The span loop is monomorphised per raster plan so that what the plan
//! turns off costs nothing per pixel; it is chosen once per primitive.

use super::convert::{depth16, depth24, fmuladd, unorm8, unorm8x4};
use super::coverage::{Coverage, intersect};
use super::framebuffer::{Framebuffer, FramebufferRows};
use super::ops;
use super::plan::{DepthFunc, FogMode, FogPlan, FragmentPlan, PixelRect, RasterPlan};
use super::setup::{Plane, Planes4, SetupTriangle, Shading};

/// The per-primitive constants the span loop reads.
pub(super) struct SpanInputs<'a> {
    pub(super) shading: &'a Shading,
    pub(super) depth_func: DepthFunc,
    pub(super) depth_write: bool,
    pub(super) color_mask: [bool; 4],
    /// Fog, alpha, stencil, blend, logic op, stipple (read by the general loop only).
    pub(super) fragment: &'a FragmentPlan,
    /// The depth test runs (the general loop decides it at run time).
    pub(super) depth: bool,
    /// Polygon stipple applies (filled triangles only).
    pub(super) stipple: bool,
}

#[cfg(target_arch = "x86_64")]
mod colours_simd;

type SpanFn = fn(&mut FramebufferRows, &SpanInputs, usize, i32, i32);

/// A loop over all covered rows of a rectangle (the vector loop sets up once per primitive).
type RowsFn = fn(&mut FramebufferRows, &SpanInputs, &Coverage, PixelRect);

/// The loop chosen for a primitive: per span, or over all its rows.
#[derive(Clone, Copy)]
enum Spans {
    Span(SpanFn),
    Rows(RowsFn),
}

impl Plane {
    /// The value at pixel `(x, y)` as llvmpipe evaluates it: `a0 + dadx*x`, then `+ dady*y`.
    #[inline(always)]
    pub(super) fn at<const FUSED: bool>(&self, x: f32, y: f32) -> f32 {
        fmuladd::<FUSED>(self.dady, y, fmuladd::<FUSED>(self.dadx, x, self.a0))
    }
}

impl Shading {
    /// The perspective divisor at pixel `(x, y)`: 1 / the 1/w plane (exactly 1 without the
    /// divide when 1/w is 1 everywhere).
    #[inline(always)]
    fn one_over_w<const FUSED: bool>(&self, x: f32, y: f32) -> f32 {
        if self.unit_w() {
            1.0
        } else {
            1.0 / self.inv_w.at::<FUSED>(x, y)
        }
    }

    /// The smooth colour at pixel `(x, y)`: each channel's plane times `oow`, the secondary
    /// colour added when `SPEC`.
    #[inline(always)]
    fn smooth_color<const SPEC: bool, const FUSED: bool>(
        &self,
        x: f32,
        y: f32,
        oow: f32,
    ) -> [f32; 4] {
        let mut c = [0.0f32; 4];
        for (ch, value) in c.iter_mut().enumerate() {
            *value = self.color.channel(ch).at::<FUSED>(x, y) * oow;
        }
        if SPEC {
            for (ch, value) in c.iter_mut().take(3).enumerate() {
                *value += self.specular.channel(ch).at::<FUSED>(x, y) * oow;
            }
        }
        c
    }
}

#[inline(always)]
pub(super) fn depth_passes(func: DepthFunc, fragment: u32, stored: u32) -> bool {
    match func {
        DepthFunc::Never => false,
        DepthFunc::Less => fragment < stored,
        DepthFunc::Equal => fragment == stored,
        DepthFunc::LessEqual => fragment <= stored,
        DepthFunc::Greater => fragment > stored,
        DepthFunc::NotEqual => fragment != stored,
        DepthFunc::GreaterEqual => fragment >= stored,
        DepthFunc::Always => true,
    }
}

/// Shade pixels `x0..x1` of row `y` (all covered). The const parameters select the work:
/// depth test (and Z16 vs Z24), smooth colour, colour sum, colour mask, fused multiply-add.
#[inline(always)]
pub(super) fn span_body<
    const DEPTH: bool,
    const Z16: bool,
    const SMOOTH: bool,
    const SPEC: bool,
    const MASKED: bool,
    const FUSED: bool,
>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    y: usize,
    x0: i32,
    x1: i32,
) {
    let s = inputs.shading;
    let row = fb.row_start(y);
    let yf = y as f32;
    // The primitive's constants in locals: the stores to the buffer below might otherwise
    // alias them, and each pixel would load them again.
    let (z_plane, z_offset, inv_w, unit_w) = (s.z, s.z_offset, s.inv_w, s.unit_w());
    let (depth_func, depth_write) = (inputs.depth_func, inputs.depth_write);
    #[cfg(target_arch = "x86_64")]
    // SAFETY: fused loops are chosen only where the host has FMA (host_has_fma).
    let lanes = (FUSED && SMOOTH).then(|| unsafe { ColourLanes::new::<SPEC>(s) });
    for x in x0..x1 {
        let index = row + x as usize;
        let xf = x as f32;
        if DEPTH {
            let z = z_plane.at::<FUSED>(xf, yf) + z_offset;
            let fragment = if Z16 { depth16(z) } else { depth24(z) };
            if !depth_passes(depth_func, fragment, fb.depth[index]) {
                continue;
            }
            if depth_write {
                fb.depth[index] = fragment;
            }
        }
        let rgba = if SMOOTH {
            let oow = if unit_w {
                1.0
            } else {
                1.0 / inv_w.at::<FUSED>(xf, yf)
            };
            #[cfg(target_arch = "x86_64")]
            if let Some(lanes) = &lanes {
                // SAFETY: as for `lanes`.
                unsafe { lanes.rgba::<SPEC>(xf, yf, oow) }
            } else {
                unorm8x4(s.smooth_color::<SPEC, FUSED>(xf, yf, oow))
            }
            #[cfg(not(target_arch = "x86_64"))]
            unorm8x4(s.smooth_color::<SPEC, FUSED>(xf, yf, oow))
        } else {
            s.rgba
        };
        let dst = &mut fb.color[index];
        if MASKED {
            for ch in 0..4 {
                if inputs.color_mask[ch] {
                    dst[ch] = rgba[ch];
                }
            }
        } else {
            *dst = rgba;
        }
    }
}

/// A primitive's colour planes with the four channels in the lanes of one vector (and the
/// secondary colour's three), gathered once per span.
#[cfg(target_arch = "x86_64")]
struct ColourLanes {
    color: [core::arch::x86_64::__m128; 3],
    specular: [core::arch::x86_64::__m128; 3],
}

#[cfg(target_arch = "x86_64")]
impl ColourLanes {
    #[target_feature(enable = "fma")]
    #[inline]
    fn new<const SPEC: bool>(s: &Shading) -> ColourLanes {
        use core::arch::x86_64::*;
        let load = |p: &Planes4| {
            // SAFETY: each coefficient is four f32, 16 bytes; the loads need no alignment.
            unsafe {
                [
                    _mm_loadu_ps(p.a0.as_ptr()),
                    _mm_loadu_ps(p.dadx.as_ptr()),
                    _mm_loadu_ps(p.dady.as_ptr()),
                ]
            }
        };
        let color = load(&s.color);
        // Alpha's lane of the secondary colour is a zero plane: see `rgba`.
        let specular = if SPEC {
            load(&s.specular)
        } else {
            [_mm_setzero_ps(); 3]
        };
        ColourLanes { color, specular }
    }

    /// [`Shading::smooth_color`] (fused) converted with [`unorm8`], each lane running the
    /// scalar operations (two fused multiply-adds, the product by `oow`, the secondary colour's
    /// unfused add on red, green and blue, the clamp, the float product by 255 and the
    /// nearest-even conversion), so the bytes are the scalar ones. The per-span loop of small
    /// primitives spent most of its time on the scalar channels.
    #[target_feature(enable = "fma")]
    #[inline]
    fn rgba<const SPEC: bool>(&self, x: f32, y: f32, oow: f32) -> [u8; 4] {
        use core::arch::x86_64::*;
        let (xv, yv, ov) = (_mm_set1_ps(x), _mm_set1_ps(y), _mm_set1_ps(oow));
        let at = |[a0, dadx, dady]: [__m128; 3]| {
            _mm_mul_ps(_mm_fmadd_ps(dady, yv, _mm_fmadd_ps(dadx, xv, a0)), ov)
        };
        let mut c = at(self.color);
        if SPEC {
            // Alpha takes nothing (its lane's term is zeroed: 0 * oow may be NaN); adding +0
            // leaves every value but -0, whose clamp is 0 either way.
            let rgb = _mm_castsi128_ps(_mm_setr_epi32(-1, -1, -1, 0));
            c = _mm_add_ps(c, _mm_and_ps(at(self.specular), rgb));
        }
        // if c > 0 { min(c, 1) } else { 0 }: NaN fails the compare.
        let positive = _mm_cmpgt_ps(c, _mm_setzero_ps());
        let clamped = _mm_and_ps(positive, _mm_min_ps(c, _mm_set1_ps(1.0)));
        let scaled = _mm_cvtps_epi32(_mm_mul_ps(clamped, _mm_set1_ps(255.0)));
        let words = _mm_packs_epi32(scaled, scaled);
        (_mm_cvtsi128_si32(_mm_packus_epi16(words, words)) as u32).to_le_bytes()
    }
}

/// The general loop, for any fragment operation beyond depth and colour mask, in Mesa's
/// order: polygon stipple, colour (with fog), alpha test, stencil and depth tests with the
/// stencil updates, then blending or the logic op, and the colour-masked store. `FOG` and
/// the shading are compile-time; the rest is decided per pixel. It is the reference the
/// specialised loop ([`rows_ops`]) is tested against.
#[cfg(test)]
#[inline(always)]
fn span_ops_body<const SMOOTH: bool, const SPEC: bool, const FOG: bool, const FUSED: bool>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    y: usize,
    x0: i32,
    x1: i32,
) {
    let s = inputs.shading;
    let ops = inputs.fragment;
    let row = fb.row_start(y);
    let yf = y as f32;
    let gl_row = fb.height - 1 - y;
    let z16 = fb.depth_bits == 16;
    for x in x0..x1 {
        let index = row + x as usize;
        let xf = x as f32;
        if inputs.stipple
            && let Some(pattern) = &ops.polygon_stipple
            && !ops::stipple_passes(pattern, x, gl_row)
        {
            continue;
        }
        let rgba = if SMOOTH || FOG {
            let oow = s.one_over_w::<FUSED>(xf, yf);
            let mut c = s.flat_color;
            if SMOOTH {
                c = s.smooth_color::<SPEC, FUSED>(xf, yf, oow);
            }
            if FOG && let Some(fog) = &ops.fog {
                let f = ops::fog_factor(fog, s.fog.at::<FUSED>(xf, yf) * oow);
                ops::apply_fog(fog, &mut c, f);
            }
            [unorm8(c[0]), unorm8(c[1]), unorm8(c[2]), unorm8(c[3])]
        } else {
            s.rgba
        };
        fragment_tail::<FUSED>(fb, inputs, index, xf, yf, z16, rgba);
    }
}

/// The general loop's work after the colour, for the fragment at `index` (pixel `(xf, yf)`):
/// alpha test, stencil and depth tests with the stencil updates, blending or the logic op,
/// and the colour-masked store.
#[inline(always)]
pub(super) fn fragment_tail<const FUSED: bool>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    index: usize,
    xf: f32,
    yf: f32,
    z16: bool,
    rgba: [u8; 4],
) {
    let s = inputs.shading;
    let ops = inputs.fragment;
    if let Some(alpha) = &ops.alpha
        && !ops::compare(alpha.func, u32::from(rgba[3]), u32::from(alpha.reference))
    {
        return;
    }
    if let Some(stencil) = &ops.stencil {
        let stored = fb.stencil[index];
        if !ops::stencil_passes(stencil, stored) {
            fb.stencil[index] = ops::stencil_update(stencil, stencil.fail, stored);
            return;
        }
        let mut depth_ok = true;
        if inputs.depth {
            let z = s.z.at::<FUSED>(xf, yf) + s.z_offset;
            let fragment = if z16 { depth16(z) } else { depth24(z) };
            depth_ok = depth_passes(inputs.depth_func, fragment, fb.depth[index]);
            if depth_ok && inputs.depth_write {
                fb.depth[index] = fragment;
            }
        }
        let op = if depth_ok {
            stencil.zpass
        } else {
            stencil.zfail
        };
        fb.stencil[index] = ops::stencil_update(stencil, op, stored);
        if !depth_ok {
            return;
        }
    } else if inputs.depth {
        let z = s.z.at::<FUSED>(xf, yf) + s.z_offset;
        let fragment = if z16 { depth16(z) } else { depth24(z) };
        if !depth_passes(inputs.depth_func, fragment, fb.depth[index]) {
            return;
        }
        if inputs.depth_write {
            fb.depth[index] = fragment;
        }
    }
    let dst = &mut fb.color[index];
    let out = if let Some(op) = ops.logic {
        core::array::from_fn(|ch| ops::logic(op, rgba[ch], dst[ch]))
    } else if let Some(blend) = &ops.blend {
        ops::blend(blend, rgba, *dst)
    } else {
        rgba
    };
    for ch in 0..4 {
        if inputs.color_mask[ch] {
            dst[ch] = out[ch];
        }
    }
}

/// Colours of the `n` fragments from pixel `(x0, y)`, as the general loop computes them.
type ColoursFn = fn(&Shading, &FogPlan, usize, i32, usize, &mut [[u8; 4]; ops::CHUNK]);

/// Converted window depths of the `n` fragments from pixel `(x0, y)`.
type DepthsFn = fn(&Shading, usize, i32, usize, &mut [u32; ops::CHUNK]);

/// The fog plan read when fog is off (never used for arithmetic then).
pub(super) const NO_FOG: FogPlan = FogPlan {
    mode: FogMode::Linear,
    params: [0.0; 4],
    color: [0.0; 3],
};

/// The colour part of [`span_ops_body`] for fog mode number `FOG` (0 = off).
#[inline(always)]
fn colours_body<const SMOOTH: bool, const SPEC: bool, const FOG: u8, const FUSED: bool>(
    s: &Shading,
    fog: &FogPlan,
    y: usize,
    x0: i32,
    n: usize,
    out: &mut [[u8; 4]; ops::CHUNK],
) {
    let yf = y as f32;
    for (i, rgba) in out.iter_mut().enumerate().take(n) {
        let xf = (x0 + i as i32) as f32;
        *rgba = if SMOOTH || FOG != 0 {
            let oow = s.one_over_w::<FUSED>(xf, yf);
            let mut c = s.flat_color;
            if SMOOTH {
                c = s.smooth_color::<SPEC, FUSED>(xf, yf, oow);
            }
            if FOG != 0 {
                let f = ops::fog_factor_of::<FOG>(fog, s.fog.at::<FUSED>(xf, yf) * oow);
                ops::apply_fog(fog, &mut c, f);
            }
            [unorm8(c[0]), unorm8(c[1]), unorm8(c[2]), unorm8(c[3])]
        } else {
            s.rgba
        };
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "fma")]
fn colours_fma<const SMOOTH: bool, const SPEC: bool, const FOG: u8>(
    s: &Shading,
    fog: &FogPlan,
    y: usize,
    x0: i32,
    n: usize,
    out: &mut [[u8; 4]; ops::CHUNK],
) {
    colours_body::<SMOOTH, SPEC, FOG, true>(s, fog, y, x0, n, out);
}

fn colours<const SMOOTH: bool, const SPEC: bool, const FOG: u8, const FUSED: bool>(
    s: &Shading,
    fog: &FogPlan,
    y: usize,
    x0: i32,
    n: usize,
    out: &mut [[u8; 4]; ops::CHUNK],
) {
    #[cfg(target_arch = "x86_64")]
    if FUSED {
        // SAFETY: fused loops are only chosen after `host_has_fma()` confirmed FMA.
        unsafe { colours_fma::<SMOOTH, SPEC, FOG>(s, fog, y, x0, n, out) };
        return;
    }
    colours_body::<SMOOTH, SPEC, FOG, FUSED>(s, fog, y, x0, n, out);
}

/// The depth part of [`fragment_tail`]: the plane, the polygon offset and the conversion.
#[inline(always)]
fn depths_body<const Z16: bool, const FUSED: bool>(
    s: &Shading,
    y: usize,
    x0: i32,
    n: usize,
    out: &mut [u32; ops::CHUNK],
) {
    let yf = y as f32;
    for (i, depth) in out.iter_mut().enumerate().take(n) {
        let xf = (x0 + i as i32) as f32;
        let z = s.z.at::<FUSED>(xf, yf) + s.z_offset;
        *depth = if Z16 { depth16(z) } else { depth24(z) };
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "fma")]
fn depths_fma<const Z16: bool>(
    s: &Shading,
    y: usize,
    x0: i32,
    n: usize,
    out: &mut [u32; ops::CHUNK],
) {
    depths_body::<Z16, true>(s, y, x0, n, out);
}

fn depths<const Z16: bool, const FUSED: bool>(
    s: &Shading,
    y: usize,
    x0: i32,
    n: usize,
    out: &mut [u32; ops::CHUNK],
) {
    #[cfg(target_arch = "x86_64")]
    if FUSED {
        // SAFETY: fused loops are only chosen after `host_has_fma()` confirmed FMA.
        unsafe { depths_fma::<Z16>(s, y, x0, n, out) };
        return;
    }
    depths_body::<Z16, FUSED>(s, y, x0, n, out);
}

/// The colour stage eight fragments at a time ([`colours_simd`]); the same bytes.
#[cfg(target_arch = "x86_64")]
fn colours_vector<const SMOOTH: bool, const SPEC: bool, const FOG: u8, const AVX512: bool>(
    s: &Shading,
    fog: &FogPlan,
    y: usize,
    x0: i32,
    n: usize,
    out: &mut [[u8; 4]; ops::CHUNK],
) {
    if AVX512 {
        // SAFETY: only selected after `crate::simd::avx512()` confirmed AVX2, FMA, AVX-512F
        // and AVX-512VL.
        unsafe { colours_simd::colours_avx512::<SMOOTH, SPEC, FOG>(s, fog, y, x0, n, out) }
    } else {
        // SAFETY: only selected after `simd_available()` confirmed AVX2 and FMA.
        unsafe { colours_simd::colours_avx2::<SMOOTH, SPEC, FOG>(s, fog, y, x0, n, out) }
    }
}

/// The depth stage eight fragments at a time ([`colours_simd`]); the same bytes.
#[cfg(target_arch = "x86_64")]
fn depths_vector<const Z16: bool>(
    s: &Shading,
    y: usize,
    x0: i32,
    n: usize,
    out: &mut [u32; ops::CHUNK],
) {
    // SAFETY: only selected after `simd_available()` confirmed AVX2 and FMA.
    unsafe { colours_simd::depths_avx2::<Z16>(s, y, x0, n, out) }
}

fn pick_colours<const SMOOTH: bool, const SPEC: bool, const FUSED: bool>(
    fog: u8,
    simd: bool,
) -> ColoursFn {
    // Flat without fog copies the primitive's bytes: nothing to vectorise.
    #[cfg(target_arch = "x86_64")]
    if FUSED && simd && (SMOOTH || fog != 0) {
        return if crate::simd::avx512() {
            pick_colours_vector::<SMOOTH, SPEC, true>(fog)
        } else {
            pick_colours_vector::<SMOOTH, SPEC, false>(fog)
        };
    }
    let _ = simd;
    match fog {
        0 => colours::<SMOOTH, SPEC, 0, FUSED>,
        ops::FOG_LINEAR => colours::<SMOOTH, SPEC, { ops::FOG_LINEAR }, FUSED>,
        ops::FOG_EXP => colours::<SMOOTH, SPEC, { ops::FOG_EXP }, FUSED>,
        _ => colours::<SMOOTH, SPEC, { ops::FOG_EXP2 }, FUSED>,
    }
}

#[cfg(target_arch = "x86_64")]
fn pick_colours_vector<const SMOOTH: bool, const SPEC: bool, const AVX512: bool>(
    fog: u8,
) -> ColoursFn {
    match fog {
        0 => colours_vector::<SMOOTH, SPEC, 0, AVX512>,
        ops::FOG_LINEAR => colours_vector::<SMOOTH, SPEC, { ops::FOG_LINEAR }, AVX512>,
        ops::FOG_EXP => colours_vector::<SMOOTH, SPEC, { ops::FOG_EXP }, AVX512>,
        _ => colours_vector::<SMOOTH, SPEC, { ops::FOG_EXP2 }, AVX512>,
    }
}

/// The tail eight fragments at a time ([`colours_simd`]); the same bytes.
#[cfg(target_arch = "x86_64")]
#[allow(clippy::too_many_arguments)]
fn tail_vector<
    const ALPHA: bool,
    const STENCIL: bool,
    const DEPTH: bool,
    const COLOUR: u8,
    const AVX512: bool,
>(
    fb: &mut FramebufferRows,
    kernel: &ops::OpsKernel,
    y: usize,
    x0: i32,
    n: usize,
    rgba: &[[u8; 4]; ops::CHUNK],
    z: &[u32; ops::CHUNK],
) {
    if AVX512 {
        // SAFETY: only selected after `crate::simd::avx512()` confirmed AVX2, FMA, AVX-512F
        // and AVX-512VL.
        unsafe {
            colours_simd::tail_avx512::<ALPHA, STENCIL, DEPTH, COLOUR>(
                fb, kernel, y, x0, n, rgba, z,
            )
        }
    } else {
        // SAFETY: only selected after `simd_available()` confirmed AVX2 and FMA.
        unsafe {
            colours_simd::tail_avx2::<ALPHA, STENCIL, DEPTH, COLOUR>(fb, kernel, y, x0, n, rgba, z)
        }
    }
}

#[cfg(target_arch = "x86_64")]
fn pick_tail_vector<const ALPHA: bool, const STENCIL: bool, const DEPTH: bool>(
    colour: u8,
) -> ops::TailFn {
    if crate::simd::avx512() {
        pick_tail_vector_with::<ALPHA, STENCIL, DEPTH, true>(colour)
    } else {
        pick_tail_vector_with::<ALPHA, STENCIL, DEPTH, false>(colour)
    }
}

#[cfg(target_arch = "x86_64")]
fn pick_tail_vector_with<
    const ALPHA: bool,
    const STENCIL: bool,
    const DEPTH: bool,
    const AVX512: bool,
>(
    colour: u8,
) -> ops::TailFn {
    match colour {
        ops::COLOUR_DISCARD => {
            tail_vector::<ALPHA, STENCIL, DEPTH, { ops::COLOUR_DISCARD }, AVX512>
        }
        ops::COLOUR_OVER => tail_vector::<ALPHA, STENCIL, DEPTH, { ops::COLOUR_OVER }, AVX512>,
        ops::COLOUR_ADD => tail_vector::<ALPHA, STENCIL, DEPTH, { ops::COLOUR_ADD }, AVX512>,
        ops::COLOUR_LOGIC => tail_vector::<ALPHA, STENCIL, DEPTH, { ops::COLOUR_LOGIC }, AVX512>,
        ops::COLOUR_BLEND => tail_vector::<ALPHA, STENCIL, DEPTH, { ops::COLOUR_BLEND }, AVX512>,
        _ => tail_vector::<ALPHA, STENCIL, DEPTH, { ops::COLOUR_STORE }, AVX512>,
    }
}

/// The kernel's tail, in vector form when allowed.
fn pick_tail(kernel: &ops::OpsKernel, simd: bool) -> ops::TailFn {
    #[cfg(target_arch = "x86_64")]
    if simd {
        let c = kernel.colour;
        return match (
            kernel.alpha.is_some(),
            kernel.stencil.is_some(),
            kernel.depth,
        ) {
            (false, false, false) => pick_tail_vector::<false, false, false>(c),
            (false, false, true) => pick_tail_vector::<false, false, true>(c),
            (false, true, false) => pick_tail_vector::<false, true, false>(c),
            (false, true, true) => pick_tail_vector::<false, true, true>(c),
            (true, false, false) => pick_tail_vector::<true, false, false>(c),
            (true, false, true) => pick_tail_vector::<true, false, true>(c),
            (true, true, false) => pick_tail_vector::<true, true, false>(c),
            (true, true, true) => pick_tail_vector::<true, true, true>(c),
        };
    }
    let _ = simd;
    kernel.tail()
}

fn pick_depths<const FUSED: bool>(z16: bool, simd: bool) -> DepthsFn {
    #[cfg(target_arch = "x86_64")]
    if FUSED && simd {
        return if z16 {
            depths_vector::<true>
        } else {
            depths_vector::<false>
        };
    }
    let _ = simd;
    if z16 {
        depths::<true, FUSED>
    } else {
        depths::<false, FUSED>
    }
}

/// The specialised loop for primitives with fragment operations: per chunk of a span, the
/// colours (with fog) and depths, then the tail monomorphised over the operations that are
/// on ([`ops::OpsKernel`]). The same arithmetic in the same order as [`span_ops_body`].
pub(super) fn rows_ops<
    const SMOOTH: bool,
    const SPEC: bool,
    const FUSED: bool,
    const SIMD: bool,
>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    coverage: &Coverage,
    area: PixelRect,
) {
    let Some(kernel) = ops::OpsKernel::new(
        inputs.fragment,
        inputs.depth,
        inputs.depth_func,
        inputs.depth_write,
        inputs.color_mask,
        inputs.stipple,
    ) else {
        return;
    };
    let simd = SIMD;
    let colours = pick_colours::<SMOOTH, SPEC, FUSED>(ops::fog_mode_key(kernel.fog.as_ref()), simd);
    let depths = pick_depths::<FUSED>(fb.depth_bits == 16, simd);
    let tail = pick_tail(&kernel, simd);
    let fog = kernel.fog.unwrap_or(NO_FOG);
    let mut rgba = [[0u8; 4]; ops::CHUNK];
    let mut z = [0u32; ops::CHUNK];
    // Without a stencil test a fragment failing the depth test changes nothing, so a chunk
    // whose every fragment fails is left before its colours (fog included) are worked out,
    // as the plain loops skip failing lanes.
    let early_depth = kernel.depth && kernel.stencil.is_none();
    for y in area.y0..area.y1 {
        let (x0, x1) = coverage.row_span(y, area.x0, area.x1);
        let mut x = x0;
        while x < x1 {
            let n = ((x1 - x) as usize).min(ops::CHUNK);
            if kernel.depth {
                depths(inputs.shading, y as usize, x, n, &mut z);
                if early_depth {
                    let start = fb.index(x as usize, y as usize);
                    let stored = &fb.depth[start..start + n];
                    // (The first fragment is tested alone first: when it passes, as it
                    // mostly does, the chunk goes on at the cost of one comparison.)
                    let func = kernel.depth_func;
                    let passes = |(&f, &d): (&u32, &u32)| depth_passes(func, f, d);
                    if !depth_passes(func, z[0], stored[0])
                        && !z[1..n].iter().zip(&stored[1..]).any(passes)
                    {
                        x += n as i32;
                        continue;
                    }
                }
            }
            colours(inputs.shading, &fog, y as usize, x, n, &mut rgba);
            tail(fb, &kernel, y as usize, x, n, &rgba, &z);
            x += n as i32;
        }
    }
}

fn pick_rows_ops(smooth: bool, spec: bool, fused: bool, simd: bool) -> RowsFn {
    match (smooth, spec, fused, simd) {
        (true, true, true, true) => rows_ops::<true, true, true, true>,
        (true, true, true, false) => rows_ops::<true, true, true, false>,
        (true, true, false, _) => rows_ops::<true, true, false, false>,
        (true, false, true, true) => rows_ops::<true, false, true, true>,
        (true, false, true, false) => rows_ops::<true, false, true, false>,
        (true, false, false, _) => rows_ops::<true, false, false, false>,
        (false, _, true, true) => rows_ops::<false, false, true, true>,
        (false, _, true, false) => rows_ops::<false, false, true, false>,
        (false, _, false, _) => rows_ops::<false, false, false, false>,
    }
}

#[cfg(test)]
fn span_ops_plain<const SMOOTH: bool, const SPEC: bool, const FOG: bool>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    y: usize,
    x0: i32,
    x1: i32,
) {
    span_ops_body::<SMOOTH, SPEC, FOG, false>(fb, inputs, y, x0, x1);
}

#[cfg(test)]
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "fma")]
fn span_ops_fma_inner<const SMOOTH: bool, const SPEC: bool, const FOG: bool>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    y: usize,
    x0: i32,
    x1: i32,
) {
    span_ops_body::<SMOOTH, SPEC, FOG, true>(fb, inputs, y, x0, x1);
}

#[cfg(test)]
#[cfg(target_arch = "x86_64")]
fn span_ops_fma<const SMOOTH: bool, const SPEC: bool, const FOG: bool>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    y: usize,
    x0: i32,
    x1: i32,
) {
    // SAFETY: only selected after `host_has_fma()` confirmed the CPU supports FMA.
    unsafe { span_ops_fma_inner::<SMOOTH, SPEC, FOG>(fb, inputs, y, x0, x1) }
}

#[cfg(test)]
fn pick_ops_fused<const SMOOTH: bool, const SPEC: bool, const FOG: bool>(fused: bool) -> SpanFn {
    #[cfg(target_arch = "x86_64")]
    if fused {
        return span_ops_fma::<SMOOTH, SPEC, FOG>;
    }
    let _ = fused;
    span_ops_plain::<SMOOTH, SPEC, FOG>
}

#[cfg(test)]
fn pick_ops(smooth: bool, spec: bool, fog: bool, fused: bool) -> SpanFn {
    match (smooth, spec, fog) {
        (true, true, true) => pick_ops_fused::<true, true, true>(fused),
        (true, true, false) => pick_ops_fused::<true, true, false>(fused),
        (true, false, true) => pick_ops_fused::<true, false, true>(fused),
        (true, false, false) => pick_ops_fused::<true, false, false>(fused),
        (false, _, true) => pick_ops_fused::<false, false, true>(fused),
        (false, _, false) => pick_ops_fused::<false, false, false>(fused),
    }
}

fn span_plain<
    const DEPTH: bool,
    const Z16: bool,
    const SMOOTH: bool,
    const SPEC: bool,
    const MASKED: bool,
>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    y: usize,
    x0: i32,
    x1: i32,
) {
    span_body::<DEPTH, Z16, SMOOTH, SPEC, MASKED, false>(fb, inputs, y, x0, x1);
}

/// The same loop compiled for FMA, so that `fmuladd` is one fused instruction as in
/// llvmpipe's JIT code on an FMA host.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "fma")]
fn span_fma_inner<
    const DEPTH: bool,
    const Z16: bool,
    const SMOOTH: bool,
    const SPEC: bool,
    const MASKED: bool,
>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    y: usize,
    x0: i32,
    x1: i32,
) {
    span_body::<DEPTH, Z16, SMOOTH, SPEC, MASKED, true>(fb, inputs, y, x0, x1);
}

#[cfg(target_arch = "x86_64")]
fn span_fma<
    const DEPTH: bool,
    const Z16: bool,
    const SMOOTH: bool,
    const SPEC: bool,
    const MASKED: bool,
>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    y: usize,
    x0: i32,
    x1: i32,
) {
    // SAFETY: only selected after `host_has_fma()` confirmed the CPU supports FMA.
    unsafe { span_fma_inner::<DEPTH, Z16, SMOOTH, SPEC, MASKED>(fb, inputs, y, x0, x1) }
}

/// The fused loop for block primitives, sixteen pixels a step ([`super::block_simd`]), in
/// 512-bit vectors when `WIDE`; the same bytes.
#[cfg(target_arch = "x86_64")]
fn block_fma_simd<
    const DEPTH: bool,
    const Z16: bool,
    const SMOOTH: bool,
    const SPEC: bool,
    const MASKED: bool,
    const WIDE: bool,
>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    coverage: &Coverage,
    area: PixelRect,
) {
    // SAFETY: only selected after `crate::simd::avx512()` confirmed AVX2, FMA, AVX-512F and
    // AVX-512VL.
    unsafe {
        super::block_simd::block_avx512::<DEPTH, Z16, SMOOTH, SPEC, MASKED, WIDE, 0>(
            fb, inputs, coverage, area,
        )
    }
}

/// [`block_fma_simd`] under fog mode `FOG` (256-bit steps): for plans whose only fragment
/// operation is fog; the bytes of the fragment-op loop.
#[cfg(target_arch = "x86_64")]
fn block_fog_simd<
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
    // SAFETY: only selected after `crate::simd::avx512()` confirmed AVX2, FMA, AVX-512F and
    // AVX-512VL.
    unsafe {
        super::block_simd::block_avx512::<DEPTH, Z16, SMOOTH, SPEC, MASKED, false, FOG>(
            fb, inputs, coverage, area,
        )
    }
}

/// The block loop under fog for a fog-only plan ([`block_fog_simd`]).
#[cfg(target_arch = "x86_64")]
fn pick_block_fog(
    depth: bool,
    z16: bool,
    smooth: bool,
    spec: bool,
    masked: bool,
    fog: u8,
) -> Spans {
    match (depth, z16) {
        (true, true) => pick_block_fog_shading::<true, true>(smooth, spec, masked, fog),
        (true, false) => pick_block_fog_shading::<true, false>(smooth, spec, masked, fog),
        _ => pick_block_fog_shading::<false, false>(smooth, spec, masked, fog),
    }
}

#[cfg(target_arch = "x86_64")]
fn pick_block_fog_shading<const DEPTH: bool, const Z16: bool>(
    smooth: bool,
    spec: bool,
    masked: bool,
    fog: u8,
) -> Spans {
    match (smooth, spec) {
        (true, true) => pick_block_fog_mode::<DEPTH, Z16, true, true>(masked, fog),
        (true, false) => pick_block_fog_mode::<DEPTH, Z16, true, false>(masked, fog),
        _ => pick_block_fog_mode::<DEPTH, Z16, false, false>(masked, fog),
    }
}

#[cfg(target_arch = "x86_64")]
fn pick_block_fog_mode<const DEPTH: bool, const Z16: bool, const SMOOTH: bool, const SPEC: bool>(
    masked: bool,
    fog: u8,
) -> Spans {
    use ops::{FOG_EXP, FOG_EXP2, FOG_LINEAR};
    Spans::Rows(match (masked, fog) {
        (false, FOG_LINEAR) => block_fog_simd::<DEPTH, Z16, SMOOTH, SPEC, false, FOG_LINEAR>,
        (false, FOG_EXP) => block_fog_simd::<DEPTH, Z16, SMOOTH, SPEC, false, FOG_EXP>,
        (false, _) => block_fog_simd::<DEPTH, Z16, SMOOTH, SPEC, false, FOG_EXP2>,
        (true, FOG_LINEAR) => block_fog_simd::<DEPTH, Z16, SMOOTH, SPEC, true, FOG_LINEAR>,
        (true, FOG_EXP) => block_fog_simd::<DEPTH, Z16, SMOOTH, SPEC, true, FOG_EXP>,
        (true, _) => block_fog_simd::<DEPTH, Z16, SMOOTH, SPEC, true, FOG_EXP2>,
    })
}

/// The fused loop eight pixels at a time ([`super::span_simd`]), with the AVX-512 registers
/// when `AVX512`; the same bytes.
#[cfg(target_arch = "x86_64")]
fn rows_fma_simd<
    const DEPTH: bool,
    const Z16: bool,
    const SMOOTH: bool,
    const SPEC: bool,
    const MASKED: bool,
    const AVX512: bool,
>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    coverage: &Coverage,
    area: PixelRect,
) {
    use super::span_simd::{rows_avx2, rows_avx512};
    if AVX512 {
        // SAFETY: only selected after `crate::simd::avx512()` confirmed AVX2, FMA, AVX-512F
        // and AVX-512VL.
        unsafe { rows_avx512::<DEPTH, Z16, SMOOTH, SPEC, MASKED>(fb, inputs, coverage, area) }
    } else {
        // SAFETY: only selected after `simd_available()` confirmed AVX2 and FMA.
        unsafe { rows_avx2::<DEPTH, Z16, SMOOTH, SPEC, MASKED>(fb, inputs, coverage, area) }
    }
}

/// Whether plane evaluation should fuse multiply-adds: llvmpipe does exactly when the host
/// has FMA (§0 #13), so the answer follows the host.
pub(super) fn host_has_fma() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        cfg!(target_feature = "fma")
    }
}

fn pick_fused<
    const DEPTH: bool,
    const Z16: bool,
    const SMOOTH: bool,
    const SPEC: bool,
    const MASKED: bool,
>(
    fused: bool,
    width: LoopWidth,
) -> Spans {
    #[cfg(target_arch = "x86_64")]
    if fused {
        let avx512 = crate::simd::avx512();
        return match width {
            LoopWidth::Vector if avx512 => {
                Spans::Rows(rows_fma_simd::<DEPTH, Z16, SMOOTH, SPEC, MASKED, true>)
            }
            LoopWidth::Vector => {
                Spans::Rows(rows_fma_simd::<DEPTH, Z16, SMOOTH, SPEC, MASKED, false>)
            }
            LoopWidth::Block if avx512 => {
                Spans::Rows(block_fma_simd::<DEPTH, Z16, SMOOTH, SPEC, MASKED, false>)
            }
            LoopWidth::WideBlock if avx512 => {
                Spans::Rows(block_fma_simd::<DEPTH, Z16, SMOOTH, SPEC, MASKED, true>)
            }
            _ => Spans::Span(span_fma::<DEPTH, Z16, SMOOTH, SPEC, MASKED>),
        };
    }
    let _ = (fused, width);
    Spans::Span(span_plain::<DEPTH, Z16, SMOOTH, SPEC, MASKED>)
}

/// Which loop a choice is for: per span (small primitives, or no vector loops), the vector
/// loop over whole rows, or the one for block primitives (vector loops only where
/// [`simd_available`]; the block loop only with AVX-512, else per span).
#[derive(Clone, Copy, PartialEq, Eq)]
enum LoopWidth {
    Span,
    Vector,
    Block,
    /// The block loop in 512-bit vectors ([`RasterPlan::wide_vectors`]).
    WideBlock,
}

/// Whether the vector loops may run (AVX2 and FMA host, not `FIXEDGL_SIMD=0`).
fn simd_available() -> bool {
    crate::simd::avx2_fma()
}

fn pick_masked<const DEPTH: bool, const Z16: bool, const SMOOTH: bool, const SPEC: bool>(
    masked: bool,
    fused: bool,
    width: LoopWidth,
) -> Spans {
    if masked {
        pick_fused::<DEPTH, Z16, SMOOTH, SPEC, true>(fused, width)
    } else {
        pick_fused::<DEPTH, Z16, SMOOTH, SPEC, false>(fused, width)
    }
}

fn pick_colour<const DEPTH: bool, const Z16: bool>(
    smooth: bool,
    spec: bool,
    masked: bool,
    fused: bool,
    width: LoopWidth,
) -> Spans {
    match (smooth, spec) {
        (true, true) => pick_masked::<DEPTH, Z16, true, true>(masked, fused, width),
        (true, false) => pick_masked::<DEPTH, Z16, true, false>(masked, fused, width),
        _ => pick_masked::<DEPTH, Z16, false, false>(masked, fused, width),
    }
}

/// The buffer has the depth plane the depth test needs.
fn depth_present(fb: &FramebufferRows, plan: &RasterPlan) -> bool {
    plan.depth_test && fb.depth_bits > 0 && fb.depth.len() >= fb.pixels()
}

/// Whether the depth test runs. GL_ALWAYS without depth writes changes nothing and, as
/// GL runs the stencil zpass update when the depth test is off, neither the stencil
/// outcome: it counts as off.
pub(super) fn depth_usable(fb: &FramebufferRows, plan: &RasterPlan) -> bool {
    depth_present(fb, plan) && (plan.depth_write || plan.depth_func != DepthFunc::Always)
}

/// The span loop for this plan and buffer, vector or not (the bytes are the same either way),
/// and whether it is the loop of the fragment operations (which has no block width); `None`
/// when fragments can change nothing (all colour channels masked and no depth write).
fn choose_span_with(
    fb: &FramebufferRows,
    plan: &RasterPlan,
    smooth: bool,
    width: LoopWidth,
) -> Option<(Spans, bool)> {
    let depth = depth_usable(fb, plan);
    let any_colour = plan.color_mask.iter().any(|&m| m);
    let stencil_writes = plan.fragment.stencil.is_some_and(|s| s.write_mask != 0);
    if !(any_colour || depth && plan.depth_write || stencil_writes) {
        return None;
    }
    let masked = !plan.color_mask.iter().all(|&m| m);
    let spec = smooth && plan.color_sum;
    let fused = host_has_fma();
    if plan.fragment.fog.is_some() || plan.fragment.any_ops() {
        let kernel = ops::OpsKernel::new(
            &plan.fragment,
            depth,
            plan.depth_func,
            plan.depth_write,
            plan.color_mask,
            true,
        )?;
        if !kernel.is_plain() {
            // Block primitives under fog alone take the block loop with fog (on AVX-512
            // hosts, as the block loop); others take the per-span loop of the fragment
            // operations.
            #[cfg(target_arch = "x86_64")]
            if matches!(width, LoopWidth::Block | LoopWidth::WideBlock)
                && kernel.is_fog_only()
                && fused
                && crate::simd::avx512()
            {
                let fog = ops::fog_mode_key(kernel.fog.as_ref());
                let z16 = fb.depth_bits == 16;
                return Some((pick_block_fog(depth, z16, smooth, spec, masked, fog), false));
            }
            let simd = width == LoopWidth::Vector;
            return Some((Spans::Rows(pick_rows_ops(smooth, spec, fused, simd)), true));
        }
    }
    let colour = match (depth, fb.depth_bits == 16) {
        (true, true) => pick_colour::<true, true>(smooth, spec, masked, fused, width),
        (true, false) => pick_colour::<true, false>(smooth, spec, masked, fused, width),
        _ => pick_colour::<false, false>(smooth, spec, masked, fused, width),
    };
    Some((colour, false))
}

/// What rasterizing under one plan into one rectangle of a buffer needs besides the
/// primitive: the loops chosen, the writable part of the rectangle, the fragment plan as the
/// buffer can run it. Made once for a run of primitives under the same plan (a tile replays
/// hundreds of small primitives per plan).
pub struct PreparedPlan<'p> {
    plan: &'p RasterPlan,
    /// The fragment plan without its stencil test, when the buffer has no stencil plane.
    without_stencil: Option<FragmentPlan>,
    depth: bool,
    smooth: bool,
    /// The loop for primitives of any size, the per-span one for those of a few pixels
    /// (which the vector loop's set-up would cost more than it saves), and the one for block
    /// primitives; `None` when fragments can change nothing.
    loops: Option<(Spans, Spans, Spans)>,
    /// The block loop draws block primitives in steps of sixteen lanes. Plans with fragment
    /// operations have no such loop: their block primitives take the small or the general
    /// loop as any other primitive of their size.
    whole_blocks: bool,
    area: Option<PixelRect>,
}

impl<'p> PreparedPlan<'p> {
    /// The choices for primitives under `plan` with colours smooth or not, drawn within `rect`.
    pub fn new(
        fb: &FramebufferRows,
        plan: &'p RasterPlan,
        smooth: bool,
        rect: PixelRect,
    ) -> PreparedPlan<'p> {
        Self::with_simd(fb, plan, smooth, rect, simd_available())
    }

    fn with_simd(
        fb: &FramebufferRows,
        plan: &'p RasterPlan,
        smooth: bool,
        rect: PixelRect,
        simd: bool,
    ) -> PreparedPlan<'p> {
        // The fragment plan is large (it holds the stipple pattern): copy it only to drop a
        // stencil test the buffer cannot run.
        let without_stencil = if plan.fragment.stencil.is_some() && fb.stencil.len() < fb.pixels() {
            Some(FragmentPlan {
                stencil: None,
                ..plan.fragment
            })
        } else {
            None
        };
        let width = if simd {
            LoopWidth::Vector
        } else {
            LoopWidth::Span
        };
        let chosen = choose_span_with(fb, plan, smooth, width);
        // (Whether block primitives take the block loop: not under fragment operations, but
        // under fog alone when the block loop has it.)
        let mut block_ops = chosen.is_some_and(|(_, ops)| ops);
        let loops = chosen.and_then(|(general, _)| {
            if !simd {
                return Some((general, general, general));
            }
            let (small, _) = choose_span_with(fb, plan, smooth, LoopWidth::Span)?;
            let block_width = if plan.wide_vectors {
                LoopWidth::WideBlock
            } else {
                LoopWidth::Block
            };
            let (block, ops) = choose_span_with(fb, plan, smooth, block_width)?;
            block_ops = ops;
            Some((general, small, block))
        });
        PreparedPlan {
            plan,
            without_stencil,
            depth: depth_usable(fb, plan),
            smooth,
            loops,
            whole_blocks: !block_ops,
            area: writable(fb, rect),
        }
    }

    /// Whether primitives with colours smooth or not can use these choices.
    pub fn fits(&self, smooth: bool) -> bool {
        self.smooth == smooth
    }

    /// Rasterize `setup` (drawn under this plan, with these colours) in the rectangle.
    #[inline]
    pub fn rasterize(&self, fb: &mut FramebufferRows, setup: &SetupTriangle) {
        let Some((general, small, block)) = self.loops else {
            return;
        };
        let spans = if self.whole_blocks && setup.coverage.block_mask().is_some() {
            block
        } else if setup.coverage.is_small() {
            small
        } else {
            general
        };
        self.rasterize_with(fb, setup, spans);
    }

    fn rasterize_with(&self, fb: &mut FramebufferRows, setup: &SetupTriangle, spans: Spans) {
        let coverage = &setup.coverage;
        let Some(area) = self.area.and_then(|r| intersect(r, coverage.bounds)) else {
            return;
        };
        let plan = self.plan;
        let inputs = SpanInputs {
            shading: &setup.shading,
            depth_func: plan.depth_func,
            depth_write: plan.depth_write,
            color_mask: plan.color_mask,
            fragment: self.without_stencil.as_ref().unwrap_or(&plan.fragment),
            depth: self.depth,
            stipple: setup.is_polygon,
        };
        match spans {
            Spans::Rows(rows) => rows(fb, &inputs, coverage, area),
            Spans::Span(span) => {
                coverage.for_each_span(area, |y, x0, x1| span(fb, &inputs, y as usize, x0, x1));
            }
        }
    }
}

/// The part of `rect` that is safe to write in `fb` (inside the rows held and their planes).
pub(super) fn writable(fb: &FramebufferRows, rect: PixelRect) -> Option<PixelRect> {
    let rows = fb
        .color
        .len()
        .checked_div(fb.width)
        .map_or(0, |rows| rows.min(fb.rows));
    let to_i32 = |v: usize| i32::try_from(v).unwrap_or(i32::MAX);
    let buffer = PixelRect {
        x0: 0,
        y0: to_i32(fb.y0),
        x1: to_i32(fb.width),
        y1: to_i32(fb.y0 + rows),
    };
    intersect(rect, buffer)
}

/// Rasterize `setup` within `rect` (for example one tile). The pixels produced do not depend
/// on how the buffer is partitioned into rectangles.
pub fn rasterize(fb: &mut Framebuffer, plan: &RasterPlan, setup: &SetupTriangle, rect: PixelRect) {
    rasterize_rows(&mut fb.all_rows(), plan, setup, rect);
}

/// [`rasterize`] into some rows of a buffer (a band of tiles); pixels outside them are
/// left alone.
pub fn rasterize_rows(
    fb: &mut FramebufferRows,
    plan: &RasterPlan,
    setup: &SetupTriangle,
    rect: PixelRect,
) {
    PreparedPlan::new(fb, plan, setup.shading.smooth, rect).rasterize(fb, setup);
}

/// [`rasterize`] with the vector span loop allowed or not, for tests that compare the two.
#[cfg(test)]
pub(super) fn rasterize_simd(
    fb: &mut Framebuffer,
    plan: &RasterPlan,
    setup: &SetupTriangle,
    rect: PixelRect,
    simd: bool,
) {
    let fb = &mut fb.all_rows();
    let prepared = PreparedPlan::with_simd(fb, plan, setup.shading.smooth, rect, simd);
    if let Some((general, _, _)) = prepared.loops {
        prepared.rasterize_with(fb, setup, general);
    }
}

/// [`rasterize_rows`] within `rect` with the vector loops allowed or not, each primitive
/// taking the loop the plan chooses for it (general, small or block), for tests.
#[cfg(test)]
pub(super) fn rasterize_chosen(
    fb: &mut Framebuffer,
    plan: &RasterPlan,
    setup: &SetupTriangle,
    rect: PixelRect,
    simd: bool,
) {
    let fb = &mut fb.all_rows();
    PreparedPlan::with_simd(fb, plan, setup.shading.smooth, rect, simd).rasterize(fb, setup);
}

/// [`rasterize`] with the given loop, for tests.
#[cfg(test)]
fn rasterize_with(
    fb: &mut FramebufferRows,
    plan: &RasterPlan,
    setup: &SetupTriangle,
    rect: PixelRect,
    spans: Spans,
) {
    PreparedPlan::with_simd(fb, plan, setup.shading.smooth, rect, false)
        .rasterize_with(fb, setup, spans);
}

/// Call `visit(x, y)` for every pixel of `rect` that `setup` covers, in row order; for tests
/// and tools that need coverage without shading.
pub fn for_each_covered(setup: &SetupTriangle, rect: PixelRect, mut visit: impl FnMut(i32, i32)) {
    setup.coverage.for_each_span(rect, |y, x0, x1| {
        for x in x0..x1 {
            visit(x, y);
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::WindowVertex;
    use crate::raster::ops::OpsKernel;
    use crate::raster::plan::CullMode;
    use crate::raster::setup::{Plane, setup_triangle};

    /// Rasterize with the plain or the fused loop explicitly.
    fn render(fused: bool) -> Framebuffer {
        let (w, h) = (48usize, 40usize);
        let clip = PixelRect {
            x0: 0,
            y0: 0,
            x1: w as i32,
            y1: h as i32,
        };
        let plan = RasterPlan {
            cull: CullMode::None,
            front_ccw: true,
            two_side: false,
            flat: false,
            color_sum: true,
            depth_test: true,
            depth_func: DepthFunc::Always,
            depth_write: true,
            color_mask: [true; 4],
            clip_rect: clip,
            line_width: 1.0,
            point_size: 1.0,
            fragment: FragmentPlan::default(),
            offset: Default::default(),
            wide_vectors: false,
        };
        let vertex = |x: f32, y: f32, z: f32, inv_w: f32, c: f32| WindowVertex {
            x,
            y,
            z,
            inv_w,
            color: [[c, 1.0 - c, 0.3, 0.9]; 2],
            specular: [[0.1, c * 0.5, 0.2, 0.0]; 2],
            fog: 0.0,
            phong: Default::default(),
        };
        let v = [
            vertex(1.3, 2.7, 0.1, 1.0, 0.0),
            vertex(45.1, 5.2, 0.9, 0.25, 1.0),
            vertex(20.6, 38.9, 0.4, 0.6, 0.5),
        ];
        let mut fb = Framebuffer::new(w, h, 24, 0);
        let setup = setup_triangle(&plan, &v, clip).unwrap();
        let Spans::Span(span) =
            pick_colour::<true, false>(true, true, false, fused, LoopWidth::Span)
        else {
            unreachable!("the scalar loops work per span");
        };
        let inputs = SpanInputs {
            shading: &setup.shading,
            depth_func: plan.depth_func,
            depth_write: true,
            color_mask: plan.color_mask,
            fragment: &plan.fragment,
            depth: true,
            stipple: false,
        };
        for y in 0..h as i32 {
            let (x0, x1) = setup.coverage.row_span(y, 0, w as i32);
            if x0 < x1 {
                span(&mut fb.all_rows(), &inputs, y as usize, x0, x1);
            }
        }
        fb
    }

    /// A small deterministic generator.
    struct Lcg(u64);

    impl Lcg {
        fn next(&mut self) -> u32 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (self.0 >> 33) as u32
        }
        fn unit(&mut self) -> f32 {
            self.next() as f32 / (1u64 << 31) as f32
        }
        fn pick<T: Copy>(&mut self, items: &[T]) -> T {
            items[self.next() as usize % items.len()]
        }
        fn chance(&mut self, one_in: u32) -> bool {
            self.next().is_multiple_of(one_in)
        }
    }

    /// The loops before specialisation: the general loop for every primitive, with the depth
    /// test run whenever it is on (GL_ALWAYS without writes included).
    fn rasterize_reference(
        fb: &mut Framebuffer,
        plan: &RasterPlan,
        setup: &SetupTriangle,
        rect: PixelRect,
        fused: bool,
    ) {
        let fb = &mut fb.all_rows();
        let Some(area) = writable(fb, rect).and_then(|r| intersect(r, setup.coverage.bounds))
        else {
            return;
        };
        let fragment = FragmentPlan {
            stencil: plan
                .fragment
                .stencil
                .filter(|_| fb.stencil.len() >= fb.pixels()),
            ..plan.fragment
        };
        let inputs = SpanInputs {
            shading: &setup.shading,
            depth_func: plan.depth_func,
            depth_write: plan.depth_write,
            color_mask: plan.color_mask,
            fragment: &fragment,
            depth: depth_present(fb, plan),
            stipple: setup.is_polygon,
        };
        let smooth = setup.shading.smooth;
        let span = pick_ops(
            smooth,
            smooth && plan.color_sum,
            fragment.fog.is_some(),
            fused,
        );
        for y in area.y0..area.y1 {
            let (x0, x1) = setup.coverage.row_span(y, area.x0, area.x1);
            if x0 < x1 {
                span(fb, &inputs, y as usize, x0, x1);
            }
        }
    }

    fn random_fragment_plan(rng: &mut Lcg) -> FragmentPlan {
        use crate::raster::plan::{
            AlphaPlan, BlendFactor as F, BlendPlan, CompareFunc as C, FogMode, LogicOp as L,
            StencilOp as S, StencilPlan,
        };
        let funcs = [
            C::Never,
            C::Less,
            C::Equal,
            C::LessEqual,
            C::Greater,
            C::NotEqual,
            C::GreaterEqual,
            C::Always,
        ];
        let factors = [
            F::Zero,
            F::One,
            F::SrcColor,
            F::OneMinusSrcColor,
            F::DstColor,
            F::OneMinusDstColor,
            F::SrcAlpha,
            F::OneMinusSrcAlpha,
            F::DstAlpha,
            F::OneMinusDstAlpha,
            F::SrcAlphaSaturate,
            F::ConstantColor,
            F::OneMinusConstantColor,
            F::ConstantAlpha,
            F::OneMinusConstantAlpha,
        ];
        let equations = [0x8006, 0x8007, 0x8008, 0x800A, 0x800B];
        let stencil_ops = [
            S::Keep,
            S::Zero,
            S::Replace,
            S::Incr,
            S::Decr,
            S::Invert,
            S::IncrWrap,
            S::DecrWrap,
        ];
        let logic_ops = [
            L::Clear,
            L::And,
            L::AndReverse,
            L::AndInverted,
            L::Noop,
            L::Xor,
            L::Or,
            L::Nor,
            L::Equiv,
            L::Invert,
            L::OrReverse,
            L::CopyInverted,
            L::OrInverted,
            L::Nand,
            L::Set,
        ];
        let byte = |rng: &mut Lcg| {
            if rng.chance(4) {
                rng.pick(&[0u8, 255])
            } else {
                rng.next() as u8
            }
        };
        let fog = rng.chance(2).then(|| FogPlan {
            mode: rng.pick(&[FogMode::Linear, FogMode::Exp, FogMode::Exp2]),
            params: [
                -1.0 / (0.5 + rng.unit() * 3.0),
                rng.unit() * 2.0,
                rng.unit() * 3.0,
                rng.unit() * 2.0,
            ],
            color: [rng.unit(), rng.unit(), rng.unit()],
        });
        let alpha = rng.chance(2).then(|| AlphaPlan {
            func: rng.pick(&funcs),
            reference: byte(rng),
        });
        let stencil = rng.chance(2).then(|| StencilPlan {
            func: rng.pick(&funcs),
            reference: byte(rng) & 7,
            value_mask: byte(rng),
            write_mask: byte(rng),
            fail: rng.pick(&stencil_ops),
            zfail: rng.pick(&stencil_ops),
            zpass: rng.pick(&stencil_ops),
        });
        let logic = rng.chance(4).then(|| rng.pick(&logic_ops));
        let blend = (logic.is_none() && rng.chance(2)).then(|| match rng.next() % 4 {
            0 => BlendPlan {
                src_rgb: F::SrcAlpha,
                dst_rgb: F::OneMinusSrcAlpha,
                src_alpha: F::SrcAlpha,
                dst_alpha: F::OneMinusSrcAlpha,
                equation_rgb: 0x8006,
                equation_alpha: 0x8006,
                color: [0; 4],
            },
            1 => BlendPlan {
                src_rgb: F::One,
                dst_rgb: F::One,
                src_alpha: F::One,
                dst_alpha: F::One,
                equation_rgb: 0x8006,
                equation_alpha: 0x8006,
                color: [0; 4],
            },
            _ => BlendPlan {
                src_rgb: rng.pick(&factors),
                dst_rgb: rng.pick(&factors),
                src_alpha: rng.pick(&factors),
                dst_alpha: rng.pick(&factors),
                equation_rgb: rng.pick(&equations),
                equation_alpha: rng.pick(&equations),
                color: [byte(rng), byte(rng), byte(rng), byte(rng)],
            },
        });
        let polygon_stipple = rng.chance(4).then(|| core::array::from_fn(|_| rng.next()));
        FragmentPlan {
            fog,
            alpha,
            stencil,
            blend,
            logic,
            polygon_stipple,
        }
    }

    #[test]
    fn specialised_fragment_loops_give_the_general_bytes() {
        let funcs = DepthFunc::ALL;
        let (w, h) = (97usize, 71usize);
        let clip = PixelRect {
            x0: 0,
            y0: 0,
            x1: w as i32,
            y1: h as i32,
        };
        let mut rng = Lcg(2026);
        let (mut changed_colour, mut changed_stencil) = (0usize, 0usize);
        let (mut rounds_plain, mut rounds_specialised) = (0usize, 0usize);
        for round in 0..400 {
            let depth_bits = [16, 24, 0][round % 3];
            let stencil_bits = if round % 5 == 4 { 0 } else { 8 };
            let mut reference = Framebuffer::new(w, h, depth_bits, stencil_bits);
            for c in &mut reference.color {
                *c = rng.next().to_le_bytes();
            }
            let depth_max = if depth_bits == 16 { 0xffff } else { 0xff_ffff };
            for d in &mut reference.depth {
                *d = rng.next() & depth_max;
            }
            for s in &mut reference.stencil {
                let low = rng.next() as u8 & 7;
                *s = rng.pick(&[low, low, 255, 254]);
            }
            let before = reference.clone();
            let mut specialised = reference.clone();
            let mut vector = reference.clone();
            let (mut reference_unfused, mut unfused) = (reference.clone(), reference.clone());
            let bits = rng.next();
            let plan = RasterPlan {
                cull: CullMode::None,
                front_ccw: true,
                two_side: false,
                flat: bits & 3 == 0,
                color_sum: bits & 4 != 0,
                depth_test: bits & 0x18 != 0,
                depth_func: if bits & 0x20 != 0 {
                    DepthFunc::Always
                } else {
                    funcs[(bits >> 6) as usize % 8]
                },
                depth_write: bits & 0x200 != 0,
                color_mask: match (bits >> 10) % 4 {
                    0 => [false; 4],
                    1 => [
                        bits & 0x1000 != 0,
                        bits & 0x2000 != 0,
                        true,
                        bits & 0x4000 != 0,
                    ],
                    _ => [true; 4],
                },
                clip_rect: clip,
                line_width: 1.0 + (bits >> 15 & 3) as f32,
                point_size: 1.0 + (bits >> 17 & 7) as f32,
                fragment: random_fragment_plan(&mut rng),
                offset: Default::default(),
                wide_vectors: false,
            };
            let depth = depth_usable(&specialised.all_rows(), &plan);
            if OpsKernel::new(
                &plan.fragment,
                depth,
                plan.depth_func,
                plan.depth_write,
                plan.color_mask,
                true,
            )
            .is_none_or(|k| k.is_plain())
            {
                rounds_plain += 1;
            } else {
                rounds_specialised += 1;
            }
            for k in 0..6 {
                let mut v = [WindowVertex::default(); 3];
                for vert in &mut v {
                    vert.x = rng.unit() * 130.0 - 15.0;
                    vert.y = rng.unit() * 95.0 - 12.0;
                    vert.z = rng.unit() * 1.2 - 0.1;
                    // k == 1: w = 1 throughout (orthographic), where the loops leave out
                    // the divide.
                    vert.inv_w = if k == 1 {
                        1.0
                    } else if rng.chance(97) {
                        0.0
                    } else {
                        0.1 + rng.unit() * 2.0
                    };
                    let c = |rng: &mut Lcg| rng.unit() * 1.2 - 0.1;
                    vert.color[0] = [c(&mut rng), c(&mut rng), c(&mut rng), c(&mut rng)];
                    vert.specular[0] = [c(&mut rng), c(&mut rng), c(&mut rng), 0.0];
                    vert.fog = rng.unit() * 4.0;
                }
                let setup = match k {
                    0..4 => setup_triangle(&plan, &v, clip),
                    4 => crate::raster::setup_line(&plan, &[v[0], v[1]], clip),
                    _ => crate::raster::setup_point(&plan, &v[2], clip),
                };
                let Some(setup) = setup else {
                    continue;
                };
                rasterize_reference(&mut reference, &plan, &setup, clip, host_has_fma());
                rasterize_simd(&mut specialised, &plan, &setup, clip, false);
                rasterize_simd(&mut vector, &plan, &setup, clip, simd_available());
                // The unfused loops (hosts without FMA): the specialised one for every state.
                rasterize_reference(&mut reference_unfused, &plan, &setup, clip, false);
                let smooth = setup.shading.smooth;
                let rows = pick_rows_ops(smooth, smooth && plan.color_sum, false, false);
                rasterize_with(
                    &mut unfused.all_rows(),
                    &plan,
                    &setup,
                    clip,
                    Spans::Rows(rows),
                );
            }
            assert!(
                reference_unfused.color == unfused.color
                    && reference_unfused.depth == unfused.depth
                    && reference_unfused.stencil == unfused.stencil,
                "unfused loops differ in round {round}: {plan:?}"
            );
            for (name, fb) in [("scalar", &specialised), ("vector", &vector)] {
                assert!(
                    reference.color == fb.color,
                    "{name} colour differs in round {round}: {plan:?}"
                );
                assert!(
                    reference.depth == fb.depth,
                    "{name} depth differs in round {round}: {plan:?}"
                );
                assert!(
                    reference.stencil == fb.stencil,
                    "{name} stencil differs in round {round}: {plan:?}"
                );
            }
            changed_colour += usize::from(reference.color != before.color);
            changed_stencil += usize::from(reference.stencil != before.stencil);
        }
        // The states draw something most of the time, and both kinds of loop are covered.
        assert!(changed_colour > 150, "{changed_colour}");
        assert!(changed_stencil > 80, "{changed_stencil}");
        assert!(
            rounds_plain > 50 && rounds_specialised > 150,
            "{rounds_plain} {rounds_specialised}"
        );
    }

    /// The per-span loop's colour with the channels in vector lanes against the scalar
    /// channels (fused), with and without the secondary colour, over random planes and
    /// perspective divisors that include 0, negative, huge, infinite and NaN ones (colours far
    /// outside [0, 1], -0 and NaN on the way).
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn channel_lane_colour_gives_the_scalar_bytes() {
        if !host_has_fma() {
            return;
        }
        let mut rng = Lcg(91);
        let specials = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            1e30,
            -1e30,
            f32::INFINITY,
            f32::NAN,
            1e-39,
        ];
        let value = |rng: &mut Lcg| {
            if rng.chance(9) {
                rng.pick(&specials)
            } else {
                (rng.unit() * 3.0 - 1.0) * rng.pick(&[1.0, 0.01, 300.0])
            }
        };
        let mut differing = 0;
        for _ in 0..200_000 {
            let mut s = Shading::default();
            // Four primary planes and three secondary ones (the fourth stays zero, as setup
            // leaves it).
            for ch in 0..7 {
                let plane = Plane {
                    a0: value(&mut rng),
                    dadx: value(&mut rng) * 0.01,
                    dady: value(&mut rng) * 0.01,
                };
                if ch < 4 {
                    s.color.set_channel(ch, plane);
                } else {
                    s.specular.set_channel(ch - 4, plane);
                }
            }
            let (x, y) = ((rng.next() % 2048) as f32, (rng.next() % 2048) as f32);
            let oow = if rng.chance(3) { 1.0 } else { value(&mut rng) };
            // SAFETY: the host has FMA (checked above).
            let (lanes, lanes_spec) = unsafe {
                (
                    ColourLanes::new::<false>(&s).rgba::<false>(x, y, oow),
                    ColourLanes::new::<true>(&s).rgba::<true>(x, y, oow),
                )
            };
            let scalar = unorm8x4(s.smooth_color::<false, true>(x, y, oow));
            let scalar_spec = unorm8x4(s.smooth_color::<true, true>(x, y, oow));
            differing += usize::from(lanes != scalar) + usize::from(lanes_spec != scalar_spec);
        }
        assert_eq!(differing, 0);
    }

    /// The vector colour and depth stages against the scalar ones over many random planes and
    /// fog plans (every shading and fog mode, Z16 and Z24), fragment by fragment.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn vector_colour_and_depth_stages_give_the_scalar_bytes() {
        use crate::raster::plan::FogMode;
        if !(simd_available() && host_has_fma()) {
            return;
        }
        let mut rng = Lcg(77);
        let plane = |rng: &mut Lcg, scale: f32| Plane {
            a0: (rng.unit() * 2.0 - 0.5) * scale,
            dadx: (rng.unit() - 0.5) * scale * 0.03,
            dady: (rng.unit() - 0.5) * scale * 0.03,
        };
        let mut compared = 0usize;
        for round in 0..3000 {
            let mut s = Shading {
                z: plane(&mut rng, 1.0),
                // Every fifth round 1/w is exactly 1 (the loops leave out the divide).
                inv_w: if round % 5 == 0 {
                    Plane::constant(1.0)
                } else {
                    plane(&mut rng, 1.0)
                },
                color: Planes4::default(),
                specular: Planes4::default(),
                smooth: round % 3 != 0,
                rgba: [0; 4],
                flat_color: [rng.unit(), rng.unit(), rng.unit(), rng.unit()],
                fog: plane(&mut rng, 3.0),
                z_offset: if rng.chance(2) {
                    0.0
                } else {
                    rng.unit() * 1e-3
                },
            };
            for ch in 0..4 {
                s.color.set_channel(ch, plane(&mut rng, 1.0));
            }
            for ch in 0..3 {
                s.specular.set_channel(ch, plane(&mut rng, 0.5));
            }
            let fog = FogPlan {
                mode: FogMode::Linear,
                params: [
                    -1.0 / (0.3 + rng.unit() * 4.0),
                    rng.unit() * 2.0,
                    rng.unit() * 3.0,
                    rng.unit() * 2.0,
                ],
                color: [rng.unit(), rng.unit(), rng.unit()],
            };
            let y = (rng.next() % 300) as usize;
            let x0 = (rng.next() % 300) as i32;
            let n = 1 + rng.next() as usize % ops::CHUNK;
            for fog_mode in [0, ops::FOG_LINEAR, ops::FOG_EXP, ops::FOG_EXP2] {
                let pick = |smooth, spec| match (smooth, spec) {
                    (true, true) => (
                        pick_colours::<true, true, true>(fog_mode, false),
                        pick_colours::<true, true, true>(fog_mode, true),
                    ),
                    (true, false) => (
                        pick_colours::<true, false, true>(fog_mode, false),
                        pick_colours::<true, false, true>(fog_mode, true),
                    ),
                    _ => (
                        pick_colours::<false, false, true>(fog_mode, false),
                        pick_colours::<false, false, true>(fog_mode, true),
                    ),
                };
                let (scalar, vector) = pick(s.smooth, round % 2 == 0);
                let (mut a, mut b) = ([[1u8; 4]; ops::CHUNK], [[2u8; 4]; ops::CHUNK]);
                scalar(&s, &fog, y, x0, n, &mut a);
                vector(&s, &fog, y, x0, n, &mut b);
                assert_eq!(a[..n], b[..n], "colours, round {round}, fog {fog_mode}");
                compared += n;
            }
            for z16 in [false, true] {
                let (mut a, mut b) = ([1u32; ops::CHUNK], [2u32; ops::CHUNK]);
                pick_depths::<true>(z16, false)(&s, y, x0, n, &mut a);
                pick_depths::<true>(z16, true)(&s, y, x0, n, &mut b);
                assert_eq!(a[..n], b[..n], "depths, round {round}, z16 {z16}");
            }
        }
        assert!(compared > 300_000);
    }

    #[test]
    fn plain_and_fused_loops_agree_to_one_step() {
        let fused = render(host_has_fma());
        let plain = render(false);
        let mut lit = 0;
        for (a, b) in fused.color.iter().zip(&plain.color) {
            lit += usize::from(*a != [0; 4]);
            for ch in 0..4 {
                assert!(a[ch].abs_diff(b[ch]) <= 1);
            }
        }
        // Z24 keeps 24 bits of a float plane, so one rounding more or less can move it by a
        // few steps.
        for (a, b) in fused.depth.iter().zip(&plain.depth) {
            assert!(a.abs_diff(*b) <= 4);
        }
        assert!(lit > 500);
    }
}
