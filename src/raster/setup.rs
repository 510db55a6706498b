//! Primitive setup: turns a triangle, line or point in window space into a [`SetupTriangle`]
//! (its [`Coverage`] plus the attribute planes the fragments need), reproducing llvmpipe's
//! snapping, facing and culling, line diamond-exit ends, point squares, and its float plane
//! arithmetic. Setup is independent of the pixel rectangle later rasterized.

use super::WindowVertex;
use super::convert::{
    SUBPIXEL_ONE, round_half_away, snap_half_away, snap_triangle, unorm8, unorm8x4,
};
use super::coverage::{Coverage, NARROW_COORD_LIMIT};
use super::plan::{CullMode, PixelRect, RasterPlan};

/// Window coordinates beyond this many pixels are rejected: Mesa itself cannot represent them
/// (its snapped positions are 32-bit), and rejecting keeps all integer setup exact in i128.
const MAX_WINDOW_COORD: f32 = (1u64 << 40) as f32;

/// glPointSize's upper limit on llvmpipe.
const MAX_POINT_SIZE: f32 = 255.0;

/// An attribute as a plane over pixel coordinates: the value at pixel `(x, y)` (its centre,
/// because the planes are set up relative to `v0 - 0.5`) is `a0 + dadx * x + dady * y`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Plane {
    pub a0: f32,
    pub dadx: f32,
    pub dady: f32,
}

/// Four attributes' planes with each coefficient's four values side by side (the colour
/// channels): setup computes them in the lanes of one vector and the span loops read them
/// back that way.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Planes4 {
    pub a0: [f32; 4],
    pub dadx: [f32; 4],
    pub dady: [f32; 4],
}

impl Planes4 {
    /// Attribute `i`'s plane.
    #[inline(always)]
    pub fn channel(&self, i: usize) -> Plane {
        Plane {
            a0: self.a0[i],
            dadx: self.dadx[i],
            dady: self.dady[i],
        }
    }

    /// Set attribute `i`'s plane.
    #[inline(always)]
    pub fn set_channel(&mut self, i: usize, plane: Plane) {
        (self.a0[i], self.dadx[i], self.dady[i]) = (plane.a0, plane.dadx, plane.dady);
    }

    /// The same planes with attribute 3 zero (a colour sum adds to red, green and blue only).
    #[inline(always)]
    pub fn rgb(self) -> Planes4 {
        let cut = |v: [f32; 4]| [v[0], v[1], v[2], 0.0];
        Planes4 {
            a0: cut(self.a0),
            dadx: cut(self.dadx),
            dady: cut(self.dady),
        }
    }
}

impl Plane {
    /// A plane with the same value everywhere.
    pub fn constant(a: f32) -> Plane {
        Plane {
            a0: a,
            dadx: 0.0,
            dady: 0.0,
        }
    }
}

/// What the fragments of one primitive need besides coverage.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Shading {
    /// Window z (linear in window space).
    pub z: Plane,
    /// 1/w, for the perspective divide of the colours.
    pub inv_w: Plane,
    /// Primary colour premultiplied by 1/w; used when `smooth`.
    pub color: Planes4,
    /// Secondary colour (rgb; the fourth plane is zero) premultiplied by 1/w; used when
    /// `smooth` and colour sum is on.
    pub specular: Planes4,
    /// Colours vary over the primitive; otherwise `rgba` is the final colour of every fragment.
    pub smooth: bool,
    pub rgba: [u8; 4],
    /// The constant colour before conversion (primary plus secondary), for fog on flat
    /// primitives.
    pub flat_color: [f32; 4],
    /// Fog coordinate premultiplied by 1/w (perspective-correct); used when fog is on.
    pub fog: Plane,
    /// Polygon offset added to every fragment's z (llvmpipe adds it after the plane).
    pub z_offset: f32,
}

impl Shading {
    /// 1/w is exactly 1 everywhere (orthographic drawing with w = 1): dividing by it gives
    /// the value itself, so the span loops leave the divide out.
    #[inline(always)]
    pub fn unit_w(&self) -> bool {
        self.inv_w.a0 == 1.0 && self.inv_w.dadx == 0.0 && self.inv_w.dady == 0.0
    }
}

/// A primitive ready to rasterize in any pixel rectangle: coverage and attribute planes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SetupTriangle {
    pub coverage: Coverage,
    pub shading: Shading,
    /// Facing as decided from the snapped area (lines and points are front-facing).
    pub front_facing: bool,
    /// A filled triangle (polygon stipple applies), not a line or point.
    pub is_polygon: bool,
}

/// The plan's clip rectangle intersected with the buffer.
pub fn clip_rect(plan: &RasterPlan, width: usize, height: usize) -> PixelRect {
    let w = i32::try_from(width).unwrap_or(i32::MAX);
    let h = i32::try_from(height).unwrap_or(i32::MAX);
    PixelRect {
        x0: plan.clip_rect.x0.max(0),
        y0: plan.clip_rect.y0.max(0),
        x1: plan.clip_rect.x1.min(w),
        y1: plan.clip_rect.y1.min(h),
    }
}

/// A position setup can take: finite and not enormous (NaN fails the comparisons).
#[inline]
pub fn position_ok(v: &WindowVertex) -> bool {
    v.x.abs() <= MAX_WINDOW_COORD && v.y.abs() <= MAX_WINDOW_COORD
}

/// The constant colour of a flat primitive before conversion (the sum is not clamped: fog
/// may still mix it).
fn constant_color(plan: &RasterPlan, color: [f32; 4], specular: [f32; 4]) -> [f32; 4] {
    if plan.color_sum {
        [
            color[0] + specular[0],
            color[1] + specular[1],
            color[2] + specular[2],
            color[3],
        ]
    } else {
        color
    }
}

/// The constant colour of a flat primitive: primary (plus secondary when summed), converted.
fn constant_rgba(plan: &RasterPlan, color: [f32; 4], specular: [f32; 4]) -> [u8; 4] {
    if plan.color_sum {
        [
            unorm8(color[0] + specular[0]),
            unorm8(color[1] + specular[1]),
            unorm8(color[2] + specular[2]),
            unorm8(color[3]),
        ]
    } else {
        unorm8x4(color)
    }
}

/// Triangle setup. `None` when the triangle is degenerate, culled, non-finite or outside
/// `clip`. A flat triangle takes its colours from `v[0]` (the primitive stage has given every
/// vertex the provoking vertex's colours).
pub fn setup_triangle(
    plan: &RasterPlan,
    v: &[WindowVertex; 3],
    clip: PixelRect,
) -> Option<SetupTriangle> {
    let mut setup = SetupTriangle::default();
    setup_triangle_into(&mut setup, plan, [&v[0], &v[1], &v[2]], &v[0], clip).then_some(setup)
}

/// [`setup_triangle`] on borrowed vertices, the colours of a flat triangle taken from
/// `provoking`, written into `out` (a slot of the tile queue, so that the few hundred bytes
/// of a set-up primitive are not copied); false, with `out` unspecified, when there is
/// nothing to draw.
#[inline]
pub fn setup_triangle_into(
    out: &mut SetupTriangle,
    plan: &RasterPlan,
    v: [&WindowVertex; 3],
    provoking: &WindowVertex,
    clip: PixelRect,
) -> bool {
    if !(position_ok(v[0]) && position_ok(v[1]) && position_ok(v[2])) {
        return false;
    }
    let xs = [
        snap_triangle(v[0].x),
        snap_triangle(v[1].x),
        snap_triangle(v[2].x),
    ];
    let ys = [
        snap_triangle(v[0].y),
        snap_triangle(v[1].y),
        snap_triangle(v[2].y),
    ];
    // |snapped| <= 2^48, so the differences fit in i64 and the products in i128; below 2^28
    // the products fit in i64 (the common case, without 128-bit multiplies) and the coverage
    // takes its narrow triangle path. (An OR of magnitudes is below a power of two exactly
    // when each one is.)
    let magnitudes = xs[0].unsigned_abs()
        | xs[1].unsigned_abs()
        | xs[2].unsigned_abs()
        | ys[0].unsigned_abs()
        | ys[1].unsigned_abs()
        | ys[2].unsigned_abs();
    let small = magnitudes < NARROW_COORD_LIMIT as u64;
    setup_snapped_triangle_into(out, plan, v, provoking, clip, xs, ys, small)
}

/// A vertex's snapped position when setup can take it and it is below the narrow limit in
/// both coordinates (then it fits in i32); `None` otherwise (NaN fails the comparisons).
#[inline]
pub fn snap_narrow(v: &WindowVertex) -> Option<[i32; 2]> {
    if !position_ok(v) {
        return None;
    }
    let (x, y) = (snap_triangle(v.x), snap_triangle(v.y));
    let narrow = (x.unsigned_abs() | y.unsigned_abs()) < NARROW_COORD_LIMIT as u64;
    narrow.then_some([x as i32, y as i32])
}

/// x, y, z and 1/w are all finite: the coordinates the rasterizer can use (a w = 0 vertex
/// at the origin passes the outcode test but divides to NaN).
#[inline]
pub fn position_finite(v: &WindowVertex) -> bool {
    v.x.is_finite() && v.y.is_finite() && v.z.is_finite() && v.inv_w.is_finite()
}

/// [`snap_narrow`] of every vertex of `window` into the equally long `out`, when every one
/// has it and [`position_finite`]; false (and `out` unspecified) otherwise.
pub fn snap_narrow_batch(window: &[WindowVertex], out: &mut [[i32; 2]]) -> bool {
    #[cfg(target_arch = "x86_64")]
    if crate::simd::avx2_fma() {
        // SAFETY: AVX2 and FMA are present (checked just above).
        return unsafe { snap_narrow_avx2(window, out) };
    }
    snap_narrow_scalar(window, out)
}

fn snap_narrow_scalar(window: &[WindowVertex], out: &mut [[i32; 2]]) -> bool {
    for (v, out) in window.iter().zip(out) {
        match snap_narrow(v) {
            Some(snapped) if position_finite(v) => *out = snapped,
            _ => return false,
        }
    }
    true
}

/// [`snap_narrow_batch`] eight vertices at a time: the same float subtract, multiply and
/// nearest-even conversion per lane (to i32: a value past i32 converts to i32::MIN, which
/// the narrow limit rejects as the scalar code rejects it), the same comparisons.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn snap_narrow_avx2(window: &[WindowVertex], out: &mut [[i32; 2]]) -> bool {
    use core::arch::x86_64::*;
    let out = &mut out[..window.len()];
    let mut chunks = window.chunks_exact(8);
    let mut outs = out.chunks_exact_mut(8);
    let sign = _mm256_set1_ps(-0.0);
    let (max, infinity) = (
        _mm256_set1_ps(MAX_WINDOW_COORD),
        _mm256_set1_ps(f32::INFINITY),
    );
    let (half, one) = (_mm256_set1_ps(0.5), _mm256_set1_ps(SUBPIXEL_ONE as f32));
    let limit = _mm256_set1_epi32(NARROW_COORD_LIMIT as i32);
    let mut ok = _mm256_set1_epi32(-1);
    for (chunk, outs) in (&mut chunks).zip(&mut outs) {
        let lanes = |f: fn(&WindowVertex) -> f32| {
            _mm256_setr_ps(
                f(&chunk[0]),
                f(&chunk[1]),
                f(&chunk[2]),
                f(&chunk[3]),
                f(&chunk[4]),
                f(&chunk[5]),
                f(&chunk[6]),
                f(&chunk[7]),
            )
        };
        let (x, y) = (lanes(|v| v.x), lanes(|v| v.y));
        let (z, w) = (lanes(|v| v.z), lanes(|v| v.inv_w));
        let abs = |v: __m256| _mm256_andnot_ps(sign, v);
        // Ordered compares: NaN fails both, as in `position_ok` and `position_finite`.
        let within = |v: __m256, bound: __m256| _mm256_cmp_ps::<_CMP_LE_OQ>(abs(v), bound);
        let finite = |v: __m256| _mm256_cmp_ps::<_CMP_LT_OQ>(abs(v), infinity);
        let valid = _mm256_and_ps(
            _mm256_and_ps(within(x, max), within(y, max)),
            _mm256_and_ps(finite(z), finite(w)),
        );
        let snap = |v: __m256| _mm256_cvtps_epi32(_mm256_mul_ps(_mm256_sub_ps(v, half), one));
        let (sx, sy) = (snap(x), snap(y));
        // 0 <= |s| < limit: i32::MIN (out of range) fails, its absolute value staying negative.
        let narrow = |s: __m256i| {
            let magnitude = _mm256_abs_epi32(s);
            _mm256_and_si256(
                _mm256_cmpgt_epi32(limit, magnitude),
                _mm256_cmpgt_epi32(magnitude, _mm256_set1_epi32(-1)),
            )
        };
        ok = _mm256_and_si256(
            ok,
            _mm256_and_si256(
                _mm256_castps_si256(valid),
                _mm256_and_si256(narrow(sx), narrow(sy)),
            ),
        );
        // Interleave to (x, y) pairs: lanes 0-1 and 4-5, then 2-3 and 6-7.
        let low = _mm256_unpacklo_epi32(sx, sy);
        let high = _mm256_unpackhi_epi32(sx, sy);
        let first = _mm256_permute2x128_si256::<0x20>(low, high);
        let second = _mm256_permute2x128_si256::<0x31>(low, high);
        let pairs = outs.as_flattened_mut();
        // SAFETY: `pairs` holds sixteen i32 (eight pairs); the stores need no alignment.
        unsafe {
            _mm256_storeu_si256(pairs.as_mut_ptr().cast::<__m256i>(), first);
            _mm256_storeu_si256(pairs.as_mut_ptr().add(8).cast::<__m256i>(), second);
        }
    }
    _mm256_movemask_epi8(ok) == -1 && snap_narrow_scalar(chunks.remainder(), outs.into_remainder())
}

/// The sign of twice the signed area of a triangle snapped to `xs` / `ys`, all below the
/// narrow limit (so the products fit in i64): positive is counter-clockwise in GL window
/// coordinates (y up), zero is a triangle setup drops.
#[inline(always)]
pub fn narrow_area_sign(xs: [i64; 3], ys: [i64; 3]) -> i64 {
    ((xs[0] - xs[1]) * (ys[2] - ys[0]) - (xs[2] - xs[0]) * (ys[0] - ys[1])).signum()
}

/// Whether `cull` drops a triangle that is front-facing (`front`) or not.
#[inline(always)]
pub fn culls(cull: CullMode, front: bool) -> bool {
    match cull {
        CullMode::None => false,
        CullMode::Back => !front,
        CullMode::Front => front,
        CullMode::FrontAndBack => true,
    }
}

/// [`setup_triangle_into`] for vertices already snapped to `xs` / `ys` (`small`: all
/// of them below the narrow limit), as [`snap_narrow`] gives them.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub fn setup_snapped_triangle_into(
    out: &mut SetupTriangle,
    plan: &RasterPlan,
    v: [&WindowVertex; 3],
    provoking: &WindowVertex,
    clip: PixelRect,
    xs: [i64; 3],
    ys: [i64; 3],
    small: bool,
) -> bool {
    let area_sign = if small {
        narrow_area_sign(xs, ys)
    } else {
        let wide = |a: i64| i128::from(a);
        let area = (wide(xs[0]) - wide(xs[1])) * (wide(ys[2]) - wide(ys[0]))
            - (wide(xs[2]) - wide(xs[0])) * (wide(ys[0]) - wide(ys[1]));
        area.signum() as i64
    };
    if area_sign == 0 {
        return false;
    }
    // A positive snapped area is counter-clockwise in GL window coordinates (y up).
    let ccw = area_sign > 0;
    if culls(plan.cull, ccw == plan.front_ccw) {
        return false;
    }
    setup_facing_triangle_into(out, plan, v, provoking, clip, xs, ys, small, ccw)
}

/// The rest of [`setup_snapped_triangle_into`] for a triangle of non-zero area, counter-clockwise
/// in GL window coordinates when `ccw`, that `plan` does not cull (the direct route's
/// primitive stage decides both with [`narrow_area_sign`] and [`culls`] before it calls this).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub fn setup_facing_triangle_into(
    out: &mut SetupTriangle,
    plan: &RasterPlan,
    v: [&WindowVertex; 3],
    provoking: &WindowVertex,
    clip: PixelRect,
    xs: [i64; 3],
    ys: [i64; 3],
    small: bool,
    ccw: bool,
) -> bool {
    let front = ccw == plan.front_ccw;
    // The clockwise winding is set up with v0 and v1 exchanged, as llvmpipe does under the
    // last-vertex convention, so that the edge and plane arithmetic always sees a positive area.
    let (ordered, xs, ys) = if ccw {
        (v, xs, ys)
    } else {
        (
            [v[1], v[0], v[2]],
            [xs[1], xs[0], xs[2]],
            [ys[1], ys[0], ys[2]],
        )
    };
    // The attribute planes' divide by the area comes first, so that its latency passes
    // while the coverage is worked out (the planes wait for it).
    let planes = TrianglePlanes::new(ordered);
    let covered = if small {
        out.coverage.set_narrow_triangle(xs, ys, clip)
    } else {
        out.coverage.set_convex(xs, ys, clip)
    };
    if !covered {
        return false;
    }
    let side = usize::from(plan.two_side && !front);
    set_triangle_shading(&mut out.shading, plan, &planes, ordered, provoking, side);
    out.front_facing = front;
    out.is_polygon = true;
    true
}

/// The float plane arithmetic of llvmpipe's triangle setup, from the unsnapped positions.
pub(super) struct TrianglePlanes {
    x0_center: f32,
    y0_center: f32,
    dx01_ooa: f32,
    dy01_ooa: f32,
    dx20_ooa: f32,
    dy20_ooa: f32,
}

impl TrianglePlanes {
    pub(super) fn new(v: [&WindowVertex; 3]) -> TrianglePlanes {
        let dx01 = v[0].x - v[1].x;
        let dy01 = v[0].y - v[1].y;
        let dx20 = v[2].x - v[0].x;
        let dy20 = v[2].y - v[0].y;
        let ooa = 1.0 / (dx01 * dy20 - dy01 * dx20);
        TrianglePlanes {
            x0_center: v[0].x - 0.5,
            y0_center: v[0].y - 0.5,
            dx01_ooa: dx01 * ooa,
            dy01_ooa: dy01 * ooa,
            dx20_ooa: dx20 * ooa,
            dy20_ooa: dy20 * ooa,
        }
    }

    /// [`TrianglePlanes::plane`] for four attributes at once (`a[vertex][attribute]`), each
    /// premultiplied by its vertex's `w[vertex]` first: the same operations lane by lane.
    #[inline(always)]
    pub(super) fn planes4(&self, a: [[f32; 4]; 3], w: [f32; 3]) -> Planes4 {
        #[cfg(target_arch = "x86_64")]
        {
            // SAFETY: SSE2 is part of the x86_64 baseline every build targets.
            unsafe { self.planes4_sse2(a, w) }
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            let mut planes = Planes4::default();
            for i in 0..4 {
                planes.set_channel(
                    i,
                    self.plane([a[0][i] * w[0], a[1][i] * w[1], a[2][i] * w[2]]),
                );
            }
            planes
        }
    }

    /// [`TrianglePlanes::planes4`] with one SSE lane per attribute (separate multiplies and
    /// adds, in [`TrianglePlanes::plane`]'s order: the scalar bits).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "sse2")]
    #[inline]
    fn planes4_sse2(&self, a: [[f32; 4]; 3], w: [f32; 3]) -> Planes4 {
        use core::arch::x86_64::*;
        let vector =
            |v: [f32; 4], w: f32| _mm_mul_ps(_mm_setr_ps(v[0], v[1], v[2], v[3]), _mm_set1_ps(w));
        let (a0, a1, a2) = (vector(a[0], w[0]), vector(a[1], w[1]), vector(a[2], w[2]));
        let da01 = _mm_sub_ps(a0, a1);
        let da20 = _mm_sub_ps(a2, a0);
        let dadx = _mm_sub_ps(
            _mm_mul_ps(da01, _mm_set1_ps(self.dy20_ooa)),
            _mm_mul_ps(da20, _mm_set1_ps(self.dy01_ooa)),
        );
        let dady = _mm_sub_ps(
            _mm_mul_ps(da20, _mm_set1_ps(self.dx01_ooa)),
            _mm_mul_ps(da01, _mm_set1_ps(self.dx20_ooa)),
        );
        let base = _mm_sub_ps(
            a0,
            _mm_add_ps(
                _mm_mul_ps(dadx, _mm_set1_ps(self.x0_center)),
                _mm_mul_ps(dady, _mm_set1_ps(self.y0_center)),
            ),
        );
        // SAFETY: __m128 and [f32; 4] have the same size, and every bit pattern is a valid
        // value of both.
        let lanes = |v: __m128| unsafe { core::mem::transmute::<__m128, [f32; 4]>(v) };
        Planes4 {
            a0: lanes(base),
            dadx: lanes(dadx),
            dady: lanes(dady),
        }
    }

    pub(super) fn plane(&self, a: [f32; 3]) -> Plane {
        let da01 = a[0] - a[1];
        let da20 = a[2] - a[0];
        let dadx = da01 * self.dy20_ooa - da20 * self.dy01_ooa;
        let dady = da20 * self.dx01_ooa - da01 * self.dx20_ooa;
        let a0 = a[0] - (dadx * self.x0_center + dady * self.y0_center);
        Plane { a0, dadx, dady }
    }
}

/// The attribute planes of a triangle (of vertices `v`, whose `planes` these are), written
/// field by field into `shading`.
#[inline]
fn set_triangle_shading(
    shading: &mut Shading,
    plan: &RasterPlan,
    planes: &TrianglePlanes,
    v: [&WindowVertex; 3],
    provoking: &WindowVertex,
    side: usize,
) {
    // Only the depth test reads z (polygon offset and fog have their own terms).
    shading.z = if plan.depth_test {
        planes.plane([v[0].z, v[1].z, v[2].z])
    } else {
        Plane::default()
    };
    shading.inv_w = planes.plane([v[0].inv_w, v[1].inv_w, v[2].inv_w]);
    shading.smooth = !plan.flat;
    shading.z_offset = if plan.offset.fill {
        polygon_offset(plan, v)
    } else {
        0.0
    };
    shading.fog = if plan.fragment.fog.is_some() {
        planes.plane(v.map(|p| p.fog * p.inv_w))
    } else {
        Plane::default()
    };
    if plan.flat {
        let (color, specular) = (provoking.color[side], provoking.specular[side]);
        shading.rgba = constant_rgba(plan, color, specular);
        shading.flat_color = constant_color(plan, color, specular);
        shading.color = Planes4::default();
        shading.specular = Planes4::default();
    } else {
        shading.rgba = [0; 4];
        shading.flat_color = [0.0; 4];
        let inv_w = v.map(|p| p.inv_w);
        shading.color = planes.planes4(v.map(|p| p.color[side]), inv_w);
        shading.specular = if plan.color_sum {
            planes.planes4(v.map(|p| p.specular[side]), inv_w).rgb()
        } else {
            Planes4::default()
        };
    }
}

/// llvmpipe's polygon offset of a filled triangle (its setup code): the depth slopes from
/// the float window positions in the order setup uses, the larger one times the factor,
/// plus the pre-scaled units.
fn polygon_offset(plan: &RasterPlan, v: [&WindowVertex; 3]) -> f32 {
    let (dx01, dy01, dz01) = (v[0].x - v[1].x, v[0].y - v[1].y, v[0].z - v[1].z);
    let (dx20, dy20, dz20) = (v[2].x - v[0].x, v[2].y - v[0].y, v[2].z - v[0].z);
    let ooa = 1.0 / (dx01 * dy20 - dy01 * dx20);
    let res1 = dz20 * dy01 - dy20 * dz01;
    let res2 = dx20 * dz01 - dz20 * dx01;
    let dzdx = (res1 * ooa).abs();
    let dzdy = (res2 * ooa).abs();
    // An unordered greater-than: a NaN slope is taken.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    let max = if !(dzdx <= dzdy) { dzdx } else { dzdy };
    plan.offset.units + max * plan.offset.factor
}

/// `x - floor(x) - 0.5`: where a coordinate sits relative to its pixel's centre.
fn centre_offset(x: f32) -> f32 {
    x - x.floor() - 0.5
}

fn fract(x: f32) -> f32 {
    x - x.floor()
}

/// The sign test of llvmpipe's line code: true for +0.0 and -0.0 alike.
fn non_negative(x: f32) -> bool {
    x >= 0.0
}

/// Line setup (§4.7): diamond-exit decisions for the two ends in float, then a parallelogram
/// extruded along the minor axis with ends moved to pixel borders where needed, snapped with
/// round-half-away and handed to the polygon coverage.
pub fn setup_line(
    plan: &RasterPlan,
    v: &[WindowVertex; 2],
    clip: PixelRect,
) -> Option<SetupTriangle> {
    let mut out = SetupTriangle::default();
    setup_line_into(&mut out, plan, v, clip).then_some(out)
}

/// [`setup_line`] written into `out` (the tile queue's slot); false, with `out` unspecified,
/// when the line covers nothing.
pub fn setup_line_into(
    out: &mut SetupTriangle,
    plan: &RasterPlan,
    v: &[WindowVertex; 2],
    clip: PixelRect,
) -> bool {
    if !v.iter().all(position_ok) {
        return false;
    }
    let (p1, p2) = (&v[0], &v[1]);
    let dx = p1.x - p2.x;
    let dy = p1.y - p2.y;
    let length2 = dx * dx + dy * dy;
    if length2 == 0.0 {
        return false;
    }
    let width = round_half_away(plan.line_width.max(1.0)).clamp(1, 1 << 16);
    let half_width = width * SUBPIXEL_ONE / 2;
    let x1diff = centre_offset(p1.x);
    let y1diff = centre_offset(p1.y);
    let mut x2diff = centre_offset(p2.x);
    let mut y2diff = centre_offset(p2.y);

    // Offsets added to each end before snapping, and the interpolation direction.
    let (mut off1, mut off2) = ((0.0f32, 0.0f32), (0.0f32, 0.0f32));
    let (xs, ys, interp_dx, interp_dy);
    if dx.abs() >= dy.abs() {
        let dydx = dy / dx;
        if y2diff == -0.5 && dy < 0.0 {
            y2diff = 0.5;
        }
        let draw_start = if x1diff.abs() + y1diff.abs() < 0.5 {
            true
        } else if non_negative(x1diff) == non_negative(-dx) {
            false
        } else if non_negative(-y1diff) != non_negative(dy) {
            true
        } else {
            let y_at = fract(p1.y) + x1diff * dydx;
            y_at < 1.0 && y_at > 0.0
        };
        // An end inside its diamond, or leaving it backwards, is not drawn.
        let draw_end =
            if x2diff.abs() + y2diff.abs() < 0.5 || non_negative(x2diff) != non_negative(-dx) {
                false
            } else if non_negative(-y2diff) == non_negative(dy) {
                true
            } else {
                let y_at = fract(p2.y) + x2diff * dydx;
                y_at < 1.0 && y_at > 0.0
            };
        // Without offsets the parallelogram's ends pass through the vertices; move an end to
        // the pixel border where that would not give the diamond-exit answer.
        let (start_sign, end_sign) = if dx < 0.0 { (-0.5, -0.5) } else { (0.5, 0.5) };
        let will_draw_start = if dx < 0.0 {
            x1diff <= 0.0
        } else {
            x1diff > 0.0
        };
        let will_draw_end = if dx < 0.0 {
            x2diff > 0.0
        } else {
            x2diff <= 0.0
        };
        if will_draw_start != draw_start {
            let ox = -x1diff + start_sign;
            off1 = (ox, ox * dydx);
        }
        if will_draw_end != draw_end {
            let ox = -x2diff + end_sign;
            off2 = (ox, ox * dydx);
        }
        // The right end first, so the parallelogram winds with positive area.
        let ((ra, ra_off), (la, la_off)) = if dx < 0.0 {
            ((p2, off2), (p1, off1))
        } else {
            ((p1, off1), (p2, off2))
        };
        let rx = snap_half_away(ra.x + ra_off.0 - 0.5);
        let ry = snap_half_away(ra.y + ra_off.1 - 0.5);
        let lx = snap_half_away(la.x + la_off.0 - 0.5);
        let ly = snap_half_away(la.y + la_off.1 - 0.5);
        xs = [rx, lx, lx, rx];
        ys = [
            ry - half_width,
            ly - half_width,
            ly + half_width,
            ry + half_width,
        ];
        interp_dx = dx * (1.0 + dydx * dydx);
        interp_dy = 0.0;
    } else {
        let dxdy = dx / dy;
        if x2diff == -0.5 && dx < 0.0 {
            x2diff = 0.5;
        }
        let draw_start = if x1diff.abs() + y1diff.abs() < 0.5 {
            true
        } else if non_negative(-y1diff) == non_negative(dy) {
            false
        } else if non_negative(x1diff) != non_negative(-dx) {
            true
        } else {
            let x_at = fract(p1.x) + y1diff * dxdy;
            x_at < 1.0 && x_at > 0.0
        };
        let draw_end =
            if x2diff.abs() + y2diff.abs() < 0.5 || non_negative(-y2diff) != non_negative(dy) {
                false
            } else if non_negative(x2diff) == non_negative(-dx) {
                true
            } else {
                let x_at = fract(p2.x) + y2diff * dxdy;
                // This one test is half-open at 0 in llvmpipe.
                (0.0..1.0).contains(&x_at)
            };
        // OSMesa's bottom_edge_rule decides which centre offsets the bare parallelogram
        // already includes.
        let going_up = dy > 0.0; // v1 below v2 in the y-down buffer
        let will_draw_start = if going_up {
            y1diff >= 0.0
        } else {
            y1diff < 0.0
        };
        let will_draw_end = if going_up {
            y2diff < 0.0
        } else {
            y2diff >= 0.0
        };
        let sign = if going_up { 0.5 } else { -0.5 };
        if will_draw_start != draw_start {
            let oy = -y1diff + sign;
            off1 = (oy * dxdy, oy);
        }
        if will_draw_end != draw_end {
            let oy = -y2diff + sign;
            off2 = (oy * dxdy, oy);
        }
        // The top end first, so the parallelogram winds with positive area.
        let ((ta, ta_off), (ba, ba_off)) = if going_up {
            ((p2, off2), (p1, off1))
        } else {
            ((p1, off1), (p2, off2))
        };
        let tx = snap_half_away(ta.x + ta_off.0 - 0.5);
        let ty = snap_half_away(ta.y + ta_off.1 - 0.5);
        let bx = snap_half_away(ba.x + ba_off.0 - 0.5);
        let by = snap_half_away(ba.y + ba_off.1 - 0.5);
        xs = [
            tx - half_width,
            bx - half_width,
            bx + half_width,
            tx + half_width,
        ];
        ys = [ty, by, by, ty];
        interp_dx = 0.0;
        interp_dy = dy * (1.0 + dxdy * dxdy);
    }
    if !out.coverage.set_convex(xs, ys, clip) {
        return false;
    }

    // Attributes vary along the major axis only ("wide line" interpolation), from v1.
    let ooa = 1.0 / length2;
    let line_plane = |a1: f32, a2: f32| {
        let da21 = a1 - a2;
        let dadx = da21 * interp_dx * ooa;
        let dady = da21 * interp_dy * ooa;
        let a0 = a1 - (dadx * (p1.x - 0.5) + dady * (p1.y - 0.5));
        Plane { a0, dadx, dady }
    };
    let mut shading = Shading {
        z: line_plane(p1.z, p2.z),
        inv_w: line_plane(p1.inv_w, p2.inv_w),
        color: Planes4::default(),
        specular: Planes4::default(),
        smooth: !plan.flat,
        rgba: [0; 4],
        flat_color: [0.0; 4],
        fog: Plane::default(),
        z_offset: 0.0,
    };
    if plan.fragment.fog.is_some() {
        shading.fog = line_plane(p1.fog * p1.inv_w, p2.fog * p2.inv_w);
    }
    if plan.flat {
        // Both vertices carry the provoking colour.
        shading.rgba = constant_rgba(plan, p2.color[0], p2.specular[0]);
        shading.flat_color = constant_color(plan, p2.color[0], p2.specular[0]);
    } else {
        for ch in 0..4 {
            let plane = line_plane(p1.color[0][ch] * p1.inv_w, p2.color[0][ch] * p2.inv_w);
            shading.color.set_channel(ch, plane);
        }
        if plan.color_sum {
            for ch in 0..3 {
                let plane =
                    line_plane(p1.specular[0][ch] * p1.inv_w, p2.specular[0][ch] * p2.inv_w);
                shading.specular.set_channel(ch, plane);
            }
        }
    }
    out.shading = shading;
    out.front_facing = true;
    out.is_polygon = false;
    true
}

/// The legacy square of a point (§4.8) as a pixel rectangle, before clipping: the size rounds
/// with halves down, odd sizes centre on the pixel holding the snapped vertex, even sizes on
/// the nearest pixel corner. The vertex snaps with round-half-away and no -0.5 shift; in y the
/// bottom-edge rule moves it down by one unit first.
pub fn point_rect(x: f32, y: f32, size: f32) -> PixelRect {
    let size = if size.is_nan() {
        1.0
    } else {
        size.min(MAX_POINT_SIZE)
    };
    let width = ((snap_half_away(size) + SUBPIXEL_ONE / 2 - 1) & !(SUBPIXEL_ONE - 1))
        .max(SUBPIXEL_ONE)
        >> 8;
    let x0 = snap_half_away(x);
    let y0 = snap_half_away(y) - 1;
    let (px, py) = if width & 1 == 1 {
        ((x0 >> 8) - (width - 1) / 2, (y0 >> 8) - (width - 1) / 2)
    } else {
        (
            ((x0 + SUBPIXEL_ONE / 2) >> 8) - width / 2,
            ((y0 + SUBPIXEL_ONE / 2) >> 8) - width / 2,
        )
    };
    let clamp = |v: i64| v.clamp(i64::from(i32::MIN), i64::from(i32::MAX)) as i32;
    PixelRect {
        x0: clamp(px),
        y0: clamp(py),
        x1: clamp(px + width),
        y1: clamp(py + width),
    }
}

/// Point setup: the square cut to `clip`, with constant attributes. Smooth colours are still
/// premultiplied by 1/w and divided again per fragment, as llvmpipe does, which can move them
/// by an ulp.
pub fn setup_point(plan: &RasterPlan, v: &WindowVertex, clip: PixelRect) -> Option<SetupTriangle> {
    let mut out = SetupTriangle::default();
    setup_point_into(&mut out, plan, v, clip).then_some(out)
}

/// [`setup_point`] written into `out` (the tile queue's slot); false, with `out` unspecified,
/// when the point covers nothing.
pub fn setup_point_into(
    out: &mut SetupTriangle,
    plan: &RasterPlan,
    v: &WindowVertex,
    clip: PixelRect,
) -> bool {
    if !position_ok(v) {
        return false;
    }
    if !out
        .coverage
        .set_rect(point_rect(v.x, v.y, plan.point_size), clip)
    {
        return false;
    }
    let (color, specular) = if plan.flat {
        (v.color[0], v.specular[0])
    } else {
        let oow = 1.0 / v.inv_w;
        let redo = |c: [f32; 4]| c.map(|a| (a * v.inv_w) * oow);
        (redo(v.color[0]), redo(v.specular[0]))
    };
    let shading = Shading {
        z: Plane::constant(v.z),
        inv_w: Plane::constant(v.inv_w),
        color: Planes4::default(),
        specular: Planes4::default(),
        smooth: false,
        rgba: constant_rgba(plan, color, specular),
        flat_color: constant_color(plan, color, specular),
        fog: Plane::constant(v.fog * v.inv_w),
        z_offset: 0.0,
    };
    out.shading = shading;
    out.front_facing = true;
    out.is_polygon = false;
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The vector snapping gives the scalar code's positions and verdict on every batch:
    /// random positions at every scale, with NaN, infinities, huge values, the narrow and
    /// i32 limits and rounding ties mixed in (each batch long enough for vector chunks and a
    /// scalar tail).
    #[test]
    fn vector_snapping_gives_the_scalar_positions() {
        let limit = (NARROW_COORD_LIMIT / SUBPIXEL_ONE) as f32;
        let special = [
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            MAX_WINDOW_COORD,
            -MAX_WINDOW_COORD,
            2.0 * MAX_WINDOW_COORD,
            limit,
            -limit,
            limit + 0.5,
            -limit + 0.5,
            limit - 1.0,
            (1u64 << 23) as f32,
            -((1u64 << 23) as f32),
            0.5 + 0.5 / 256.0,
            0.5 + 1.5 / 256.0,
            -0.0,
        ];
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        };
        let (mut accepted, mut rejected) = (0, 0);
        for batch in 0..4000 {
            let len = 1 + (next() % 40) as usize;
            let window: Vec<WindowVertex> = (0..len)
                .map(|_| {
                    let mut coordinate = || {
                        let r = next();
                        // Mostly ordinary positions, so that whole batches pass.
                        if batch % 3 != 0 || r % 29 != 0 {
                            let scale = [1.0, 300.0, 5000.0, 1e6][(r >> 8) as usize % 4];
                            ((r >> 16) as f32 / (1u64 << 48) as f32 - 0.5) * scale
                        } else {
                            special[(r >> 8) as usize % special.len()]
                        }
                    };
                    WindowVertex {
                        x: coordinate(),
                        y: coordinate(),
                        z: coordinate(),
                        inv_w: coordinate(),
                        ..WindowVertex::default()
                    }
                })
                .collect();
            let mut scalar = vec![[0; 2]; len];
            let mut vector = vec![[0; 2]; len];
            let want = snap_narrow_scalar(&window, &mut scalar);
            let got = snap_narrow_batch(&window, &mut vector);
            assert_eq!(got, want, "batch {batch}: {window:?}");
            if want {
                assert_eq!(vector, scalar, "batch {batch}");
                accepted += 1;
            } else {
                rejected += 1;
            }
        }
        assert!(accepted > 500 && rejected > 500, "{accepted} / {rejected}");
    }
}
