//! Per-fragment work for a set-up primitive inside one pixel rectangle: attribute evaluation
//! at pixel centres from absolute coordinates, the depth test, colour conversion and the
//! colour-masked store. The span loop is monomorphised per raster plan so that what the plan
//! turns off costs nothing per pixel; it is chosen once per primitive.

use super::convert::{depth16, depth24, fmuladd, unorm8};
use super::coverage::{Coverage, intersect};
use super::framebuffer::{Framebuffer, FramebufferRows};
use super::ops;
use super::plan::{DepthFunc, FragmentPlan, PixelRect, RasterPlan};
use super::setup::{Plane, SetupTriangle, Shading};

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
    let row = (y - fb.y0) * fb.width;
    let yf = y as f32;
    for x in x0..x1 {
        let index = row + x as usize;
        let xf = x as f32;
        if DEPTH {
            let z = s.z.at::<FUSED>(xf, yf) + s.z_offset;
            let fragment = if Z16 { depth16(z) } else { depth24(z) };
            if !depth_passes(inputs.depth_func, fragment, fb.depth[index]) {
                continue;
            }
            if inputs.depth_write {
                fb.depth[index] = fragment;
            }
        }
        let rgba = if SMOOTH {
            let oow = 1.0 / s.inv_w.at::<FUSED>(xf, yf);
            let mut c = [0.0f32; 4];
            for (ch, plane) in s.color.iter().enumerate() {
                c[ch] = plane.at::<FUSED>(xf, yf) * oow;
            }
            if SPEC {
                for (ch, plane) in s.specular.iter().enumerate() {
                    c[ch] += plane.at::<FUSED>(xf, yf) * oow;
                }
            }
            [unorm8(c[0]), unorm8(c[1]), unorm8(c[2]), unorm8(c[3])]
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

/// The general loop, for any fragment operation beyond depth and colour mask, in Mesa's
/// order: polygon stipple, colour (with fog), alpha test, stencil and depth tests with the
/// stencil updates, then blending or the logic op, and the colour-masked store. `FOG` and
/// the shading are compile-time; the rest is decided per primitive.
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
    let row = (y - fb.y0) * fb.width;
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
            let oow = 1.0 / s.inv_w.at::<FUSED>(xf, yf);
            let mut c = s.flat_color;
            if SMOOTH {
                for (ch, plane) in s.color.iter().enumerate() {
                    c[ch] = plane.at::<FUSED>(xf, yf) * oow;
                }
                if SPEC {
                    for (ch, plane) in s.specular.iter().enumerate() {
                        c[ch] += plane.at::<FUSED>(xf, yf) * oow;
                    }
                }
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

fn span_ops_plain<const SMOOTH: bool, const SPEC: bool, const FOG: bool>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    y: usize,
    x0: i32,
    x1: i32,
) {
    span_ops_body::<SMOOTH, SPEC, FOG, false>(fb, inputs, y, x0, x1);
}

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

fn pick_ops_fused<const SMOOTH: bool, const SPEC: bool, const FOG: bool>(fused: bool) -> SpanFn {
    #[cfg(target_arch = "x86_64")]
    if fused {
        return span_ops_fma::<SMOOTH, SPEC, FOG>;
    }
    let _ = fused;
    span_ops_plain::<SMOOTH, SPEC, FOG>
}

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

/// The fused loop eight pixels at a time ([`super::span_simd`]); the same bytes.
#[cfg(target_arch = "x86_64")]
fn rows_fma_simd<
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
    // SAFETY: only selected after `span_simd::available()` confirmed AVX2 and FMA.
    unsafe {
        super::span_simd::rows_avx2::<DEPTH, Z16, SMOOTH, SPEC, MASKED>(fb, inputs, coverage, area)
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
    simd: bool,
) -> Spans {
    #[cfg(target_arch = "x86_64")]
    if fused {
        if simd {
            return Spans::Rows(rows_fma_simd::<DEPTH, Z16, SMOOTH, SPEC, MASKED>);
        }
        return Spans::Span(span_fma::<DEPTH, Z16, SMOOTH, SPEC, MASKED>);
    }
    let _ = (fused, simd);
    Spans::Span(span_plain::<DEPTH, Z16, SMOOTH, SPEC, MASKED>)
}

/// Whether the vector span loop is available (and not turned off by `FIXEDGL_SIMD=0`).
fn simd_available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        super::span_simd::available()
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

fn pick_masked<const DEPTH: bool, const Z16: bool, const SMOOTH: bool, const SPEC: bool>(
    masked: bool,
    fused: bool,
    simd: bool,
) -> Spans {
    if masked {
        pick_fused::<DEPTH, Z16, SMOOTH, SPEC, true>(fused, simd)
    } else {
        pick_fused::<DEPTH, Z16, SMOOTH, SPEC, false>(fused, simd)
    }
}

fn pick_colour<const DEPTH: bool, const Z16: bool>(
    smooth: bool,
    spec: bool,
    masked: bool,
    fused: bool,
    simd: bool,
) -> Spans {
    match (smooth, spec) {
        (true, true) => pick_masked::<DEPTH, Z16, true, true>(masked, fused, simd),
        (true, false) => pick_masked::<DEPTH, Z16, true, false>(masked, fused, simd),
        _ => pick_masked::<DEPTH, Z16, false, false>(masked, fused, simd),
    }
}

pub(super) fn depth_usable(fb: &FramebufferRows, plan: &RasterPlan) -> bool {
    plan.depth_test && fb.depth_bits > 0 && fb.depth.len() >= fb.pixels()
}

/// The span loop for this plan, buffer and primitive, or `None` when fragments can change
/// nothing (all colour channels masked and no depth write).
fn choose_span(fb: &FramebufferRows, plan: &RasterPlan, shading: &Shading) -> Option<Spans> {
    choose_span_with(fb, plan, shading, simd_available())
}

/// [`choose_span`] with the vector loop allowed or not (the bytes are the same either way).
fn choose_span_with(
    fb: &FramebufferRows,
    plan: &RasterPlan,
    shading: &Shading,
    simd: bool,
) -> Option<Spans> {
    let depth = depth_usable(fb, plan);
    let any_colour = plan.color_mask.iter().any(|&m| m);
    let stencil_writes = plan.fragment.stencil.is_some_and(|s| s.write_mask != 0);
    if !(any_colour || depth && plan.depth_write || stencil_writes) {
        return None;
    }
    let masked = !plan.color_mask.iter().all(|&m| m);
    let smooth = shading.smooth;
    let spec = smooth && plan.color_sum;
    let fused = host_has_fma();
    let fog = plan.fragment.fog.is_some();
    if fog || plan.fragment.any_ops() {
        return Some(Spans::Span(pick_ops(smooth, spec, fog, fused)));
    }
    Some(match (depth, fb.depth_bits == 16) {
        (true, true) => pick_colour::<true, true>(smooth, spec, masked, fused, simd),
        (true, false) => pick_colour::<true, false>(smooth, spec, masked, fused, simd),
        _ => pick_colour::<false, false>(smooth, spec, masked, fused, simd),
    })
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
    let Some(span) = choose_span(fb, plan, &setup.shading) else {
        return;
    };
    rasterize_with(fb, plan, setup, &setup.coverage, rect, span);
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
    if let Some(span) = choose_span_with(fb, plan, &setup.shading, simd) {
        rasterize_with(fb, plan, setup, &setup.coverage, rect, span);
    }
}

fn rasterize_with(
    fb: &mut FramebufferRows,
    plan: &RasterPlan,
    setup: &SetupTriangle,
    coverage: &Coverage,
    rect: PixelRect,
    spans: Spans,
) {
    let Some(area) = writable(fb, rect).and_then(|r| intersect(r, coverage.bounds)) else {
        return;
    };
    // The fragment plan is large (it holds the stipple pattern): copy it only to drop a
    // stencil test the buffer cannot run.
    let without_stencil;
    let fragment = if plan.fragment.stencil.is_some() && fb.stencil.len() < fb.pixels() {
        without_stencil = FragmentPlan {
            stencil: None,
            ..plan.fragment
        };
        &without_stencil
    } else {
        &plan.fragment
    };
    let inputs = SpanInputs {
        shading: &setup.shading,
        depth_func: plan.depth_func,
        depth_write: plan.depth_write,
        color_mask: plan.color_mask,
        fragment,
        depth: depth_usable(fb, plan),
        stipple: setup.is_polygon,
    };
    match spans {
        Spans::Rows(rows) => rows(fb, &inputs, coverage, area),
        Spans::Span(span) => {
            coverage.for_each_span(area, |y, x0, x1| span(fb, &inputs, y as usize, x0, x1));
        }
    }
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
    use crate::raster::plan::CullMode;
    use crate::raster::setup::setup_triangle;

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
        let Spans::Span(span) = pick_colour::<true, false>(true, true, false, fused, false) else {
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
