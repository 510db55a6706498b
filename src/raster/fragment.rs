//! Per-fragment work for a set-up primitive inside one pixel rectangle: attribute evaluation
//! at pixel centres from absolute coordinates, the depth test, colour conversion and the
//! colour-masked store. The span loop is monomorphised per raster plan so that what the plan
//! turns off costs nothing per pixel; it is chosen once per primitive.

use super::convert::{depth16, depth24, fmuladd, unorm8};
use super::coverage::intersect;
use super::framebuffer::Framebuffer;
use super::plan::{DepthFunc, PixelRect, RasterPlan};
use super::setup::{Plane, SetupTriangle, Shading};

/// The per-primitive constants the span loop reads.
struct SpanInputs<'a> {
    shading: &'a Shading,
    depth_func: DepthFunc,
    depth_write: bool,
    color_mask: [bool; 4],
}

type SpanFn = fn(&mut Framebuffer, &SpanInputs, usize, i32, i32);

impl Plane {
    /// The value at pixel `(x, y)` as llvmpipe evaluates it: `a0 + dadx*x`, then `+ dady*y`.
    #[inline(always)]
    fn at<const FUSED: bool>(&self, x: f32, y: f32) -> f32 {
        fmuladd::<FUSED>(self.dady, y, fmuladd::<FUSED>(self.dadx, x, self.a0))
    }
}

#[inline(always)]
fn depth_passes(func: DepthFunc, fragment: u32, stored: u32) -> bool {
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
fn span_body<
    const DEPTH: bool,
    const Z16: bool,
    const SMOOTH: bool,
    const SPEC: bool,
    const MASKED: bool,
    const FUSED: bool,
>(
    fb: &mut Framebuffer,
    inputs: &SpanInputs,
    y: usize,
    x0: i32,
    x1: i32,
) {
    let s = inputs.shading;
    let row = y * fb.width;
    let yf = y as f32;
    for x in x0..x1 {
        let index = row + x as usize;
        let xf = x as f32;
        if DEPTH {
            let z = s.z.at::<FUSED>(xf, yf);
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

fn span_plain<
    const DEPTH: bool,
    const Z16: bool,
    const SMOOTH: bool,
    const SPEC: bool,
    const MASKED: bool,
>(
    fb: &mut Framebuffer,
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
    fb: &mut Framebuffer,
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
    fb: &mut Framebuffer,
    inputs: &SpanInputs,
    y: usize,
    x0: i32,
    x1: i32,
) {
    // SAFETY: only selected after `host_has_fma()` confirmed the CPU supports FMA.
    unsafe { span_fma_inner::<DEPTH, Z16, SMOOTH, SPEC, MASKED>(fb, inputs, y, x0, x1) }
}

/// Whether plane evaluation should fuse multiply-adds: llvmpipe does exactly when the host
/// has FMA (§0 #13), so the answer follows the host.
fn host_has_fma() -> bool {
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
) -> SpanFn {
    #[cfg(target_arch = "x86_64")]
    if fused {
        return span_fma::<DEPTH, Z16, SMOOTH, SPEC, MASKED>;
    }
    let _ = fused;
    span_plain::<DEPTH, Z16, SMOOTH, SPEC, MASKED>
}

fn pick_masked<const DEPTH: bool, const Z16: bool, const SMOOTH: bool, const SPEC: bool>(
    masked: bool,
    fused: bool,
) -> SpanFn {
    if masked {
        pick_fused::<DEPTH, Z16, SMOOTH, SPEC, true>(fused)
    } else {
        pick_fused::<DEPTH, Z16, SMOOTH, SPEC, false>(fused)
    }
}

fn pick_colour<const DEPTH: bool, const Z16: bool>(
    smooth: bool,
    spec: bool,
    masked: bool,
    fused: bool,
) -> SpanFn {
    match (smooth, spec) {
        (true, true) => pick_masked::<DEPTH, Z16, true, true>(masked, fused),
        (true, false) => pick_masked::<DEPTH, Z16, true, false>(masked, fused),
        _ => pick_masked::<DEPTH, Z16, false, false>(masked, fused),
    }
}

/// The span loop for this plan, buffer and primitive, or `None` when fragments can change
/// nothing (all colour channels masked and no depth write).
fn choose_span(fb: &Framebuffer, plan: &RasterPlan, shading: &Shading) -> Option<SpanFn> {
    let pixels = fb.width * fb.height;
    let depth = plan.depth_test && fb.depth_bits > 0 && fb.depth.len() >= pixels;
    let any_colour = plan.color_mask.iter().any(|&m| m);
    if !(any_colour || depth && plan.depth_write) {
        return None;
    }
    let masked = !plan.color_mask.iter().all(|&m| m);
    let smooth = shading.smooth;
    let spec = smooth && plan.color_sum;
    let fused = host_has_fma();
    Some(match (depth, fb.depth_bits == 16) {
        (true, true) => pick_colour::<true, true>(smooth, spec, masked, fused),
        (true, false) => pick_colour::<true, false>(smooth, spec, masked, fused),
        _ => pick_colour::<false, false>(smooth, spec, masked, fused),
    })
}

/// The part of `rect` that is safe to write in `fb` (inside the buffer and its planes).
fn writable(fb: &Framebuffer, rect: PixelRect) -> Option<PixelRect> {
    let rows = fb
        .color
        .len()
        .checked_div(fb.width)
        .map_or(0, |rows| rows.min(fb.height));
    let buffer = PixelRect {
        x0: 0,
        y0: 0,
        x1: i32::try_from(fb.width).unwrap_or(i32::MAX),
        y1: i32::try_from(rows).unwrap_or(i32::MAX),
    };
    intersect(rect, buffer)
}

/// Rasterize `setup` within `rect` (for example one tile). The pixels produced do not depend
/// on how the buffer is partitioned into rectangles.
pub fn rasterize(fb: &mut Framebuffer, plan: &RasterPlan, setup: &SetupTriangle, rect: PixelRect) {
    let Some(span) = choose_span(fb, plan, &setup.shading) else {
        return;
    };
    let Some(area) = writable(fb, rect).and_then(|r| intersect(r, setup.coverage.bounds)) else {
        return;
    };
    let inputs = SpanInputs {
        shading: &setup.shading,
        depth_func: plan.depth_func,
        depth_write: plan.depth_write,
        color_mask: plan.color_mask,
    };
    for y in area.y0..area.y1 {
        let (x0, x1) = setup.coverage.row_span(y, area.x0, area.x1);
        if x0 < x1 {
            span(fb, &inputs, y as usize, x0, x1);
        }
    }
}

/// Call `visit(x, y)` for every pixel of `rect` that `setup` covers, in row order; for tests
/// and tools that need coverage without shading.
pub fn for_each_covered(setup: &SetupTriangle, rect: PixelRect, mut visit: impl FnMut(i32, i32)) {
    let Some(area) = intersect(rect, setup.coverage.bounds) else {
        return;
    };
    for y in area.y0..area.y1 {
        let (x0, x1) = setup.coverage.row_span(y, area.x0, area.x1);
        for x in x0..x1 {
            visit(x, y);
        }
    }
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
        };
        let vertex = |x: f32, y: f32, z: f32, inv_w: f32, c: f32| WindowVertex {
            x,
            y,
            z,
            inv_w,
            color: [[c, 1.0 - c, 0.3, 0.9]; 2],
            specular: [[0.1, c * 0.5, 0.2, 0.0]; 2],
        };
        let v = [
            vertex(1.3, 2.7, 0.1, 1.0, 0.0),
            vertex(45.1, 5.2, 0.9, 0.25, 1.0),
            vertex(20.6, 38.9, 0.4, 0.6, 0.5),
        ];
        let mut fb = Framebuffer::new(w, h, 24, 0);
        let setup = setup_triangle(&plan, &v, clip).unwrap();
        let span = pick_colour::<true, false>(true, true, false, fused);
        let inputs = SpanInputs {
            shading: &setup.shading,
            depth_func: plan.depth_func,
            depth_write: true,
            color_mask: plan.color_mask,
        };
        for y in 0..h as i32 {
            let (x0, x1) = setup.coverage.row_span(y, 0, w as i32);
            if x0 < x1 {
                span(&mut fb, &inputs, y as usize, x0, x1);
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
