//! Unit tests of the rasterizer against the rules measured on OSMesa 22.3 (llvmpipe) in
//! /work/shared/reference/mesa_reference.md §0, §4.3-§4.8 and §8. Examples are written in GL
//! window coordinates (y up) and converted to the buffer's y-down memory orientation.

use std::collections::BTreeSet;

use super::plan::PixelRect;
use super::*;

const W: usize = 8;
const H: usize = 8;

fn full_rect(w: usize, h: usize) -> PixelRect {
    PixelRect {
        x0: 0,
        y0: 0,
        x1: w as i32,
        y1: h as i32,
    }
}

fn plan_for(w: usize, h: usize) -> RasterPlan {
    RasterPlan {
        cull: CullMode::None,
        front_ccw: true,
        two_side: false,
        flat: false,
        color_sum: false,
        depth_test: false,
        depth_func: DepthFunc::Less,
        depth_write: true,
        color_mask: [true; 4],
        clip_rect: full_rect(w, h),
        line_width: 1.0,
        point_size: 1.0,
        fragment: Default::default(),
        offset: Default::default(),
        wide_vectors: false,
    }
}

fn plan() -> RasterPlan {
    plan_for(W, H)
}

/// A white vertex at GL window position (x, y) in a buffer `h` rows high.
fn gl_vertex_h(x: f32, y: f32, h: usize) -> WindowVertex {
    WindowVertex {
        x,
        y: h as f32 - y,
        z: 0.0,
        inv_w: 1.0,
        color: [[1.0; 4], [0.0, 0.0, 1.0, 1.0]],
        specular: [[0.0; 4]; 2],
        fog: 0.0,
        phong: Default::default(),
    }
}

fn gl_vertex(x: f32, y: f32) -> WindowVertex {
    gl_vertex_h(x, y, H)
}

/// Lit pixels as (x, y) in GL window coordinates (row 0 = bottom).
fn lit(fb: &Framebuffer) -> BTreeSet<(i32, i32)> {
    let mut set = BTreeSet::new();
    for row in 0..fb.height {
        for x in 0..fb.width {
            if fb.color[row * fb.width + x] != [0; 4] {
                set.insert((x as i32, row as i32));
            }
        }
    }
    set
}

fn block(
    xs: std::ops::RangeInclusive<i32>,
    ys: std::ops::RangeInclusive<i32>,
) -> BTreeSet<(i32, i32)> {
    xs.flat_map(|x| ys.clone().map(move |y| (x, y))).collect()
}

fn rows_lit(fb: &Framebuffer) -> BTreeSet<i32> {
    lit(fb).into_iter().map(|(_, y)| y).collect()
}

fn cols_lit(fb: &Framebuffer) -> BTreeSet<i32> {
    lit(fb).into_iter().map(|(x, _)| x).collect()
}

fn range_set(r: std::ops::RangeInclusive<i32>) -> BTreeSet<i32> {
    r.collect()
}

fn triangle(fb: &mut Framebuffer, plan: &RasterPlan, a: (f32, f32), b: (f32, f32), c: (f32, f32)) {
    let h = fb.height;
    draw_triangle(
        fb,
        plan,
        &[
            gl_vertex_h(a.0, a.1, h),
            gl_vertex_h(b.0, b.1, h),
            gl_vertex_h(c.0, c.1, h),
        ],
    );
}

fn line_fb(plan: &RasterPlan, a: (f32, f32), b: (f32, f32)) -> Framebuffer {
    let mut fb = Framebuffer::new(W, H, 0, 0);
    draw_line(&mut fb, plan, &[gl_vertex(a.0, a.1), gl_vertex(b.0, b.1)]);
    fb
}

fn point_fb(size: f32, x: f32, y: f32) -> Framebuffer {
    let mut fb = Framebuffer::new(W, H, 0, 0);
    let plan = RasterPlan {
        point_size: size,
        ..plan()
    };
    draw_point(&mut fb, &plan, &gl_vertex(x, y));
    fb
}

/// Pixels covered by one triangle (GL coordinates in, pixels out, rows counted from the top).
fn coverage_of(plan: &RasterPlan, w: usize, h: usize, v: [(f32, f32); 3]) -> Vec<(i32, i32)> {
    let verts = v.map(|(x, y)| gl_vertex_h(x, y, h));
    let mut out = Vec::new();
    if let Some(setup) = setup_triangle(plan, &verts, full_rect(w, h)) {
        for_each_covered(&setup, full_rect(w, h), |x, y| out.push((x, y)));
    }
    out
}

/// A small deterministic generator for the randomised tests.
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
}

// ---------------------------------------------------------------- triangle fill rule

#[test]
fn quad_on_half_pixels_covers_bottom_left_two_by_two() {
    for ccw in [true, false] {
        let mut fb = Framebuffer::new(W, H, 0, 0);
        let (a, b, c, d) = ((0.5, 0.5), (2.5, 0.5), (2.5, 2.5), (0.5, 2.5));
        if ccw {
            triangle(&mut fb, &plan(), a, b, c);
            triangle(&mut fb, &plan(), a, c, d);
        } else {
            triangle(&mut fb, &plan(), a, c, b);
            triangle(&mut fb, &plan(), a, d, c);
        }
        assert_eq!(lit(&fb), block(0..=1, 0..=1), "ccw = {ccw}");
    }
}

#[test]
fn diagonal_shared_edges_give_centres_to_the_triangle_on_the_right() {
    // Edges through pixel centres with slopes +1, -1, +2, -2 (GL coordinates); the square
    // around them is split into the triangle left and right of the edge.
    let (w, h) = (16usize, 16usize);
    for (bottom, top) in [
        ((2.5, 2.5), (10.5, 10.5)),
        ((10.5, 2.5), (2.5, 10.5)),
        ((4.5, 0.5), (8.5, 8.5)),
        ((8.5, 0.5), (4.5, 8.5)),
    ] {
        let left_corner = (0.5 - 8.0, (bottom.1 + top.1) / 2.0);
        let right_corner = (16.0 + 8.0, (bottom.1 + top.1) / 2.0);
        let p = plan_for(w, h);
        let left = coverage_of(&p, w, h, [bottom, top, left_corner]);
        let right = coverage_of(&p, w, h, [bottom, right_corner, top]);
        let left_set: BTreeSet<_> = left.iter().copied().collect();
        let right_set: BTreeSet<_> = right.iter().copied().collect();
        assert!(left_set.is_disjoint(&right_set));
        // Every centre exactly on the edge (strictly between the ends) belongs to the right.
        let (dx, dy) = (top.0 - bottom.0, top.1 - bottom.1);
        let mut on_edge = 0;
        for gy in 0..h as i32 {
            for gx in 0..w as i32 {
                let (cx, cy) = (gx as f32 + 0.5, gy as f32 + 0.5);
                let cross = dx * (cy - bottom.1) - dy * (cx - bottom.0);
                if cross == 0.0 && cy > bottom.1 && cy < top.1 {
                    on_edge += 1;
                    let mem = (gx, h as i32 - 1 - gy);
                    assert!(
                        right_set.contains(&mem),
                        "edge {bottom:?}-{top:?} centre ({gx},{gy})"
                    );
                }
            }
        }
        assert!(on_edge >= 3);
    }
}

#[test]
fn snapping_ties_on_left_and_bottom_edges() {
    // A left edge at 2.5 + 0.5/256 snaps onto the centre of column 2 (half to even); at
    // 2.5 + 0.75/256 it lies right of it.
    for (offset, covers) in [
        (0.5 / 256.0, true),
        (0.75 / 256.0, false),
        (0.25 / 256.0, true),
        (1.5 / 256.0, false),
    ] {
        let mut fb = Framebuffer::new(W, H, 0, 0);
        let x = 2.5 + offset;
        triangle(&mut fb, &plan(), (x, 0.0), (6.0, 0.0), (6.0, 6.0));
        triangle(&mut fb, &plan(), (x, 0.0), (6.0, 6.0), (x, 6.0));
        assert_eq!(
            lit(&fb).contains(&(2, 3)),
            covers,
            "left edge offset {offset}"
        );
    }
    // A bottom edge at 2.5 + 0.5/256 still covers row 2.
    for (offset, covers) in [(0.5 / 256.0, true), (0.75 / 256.0, false)] {
        let mut fb = Framebuffer::new(W, H, 0, 0);
        let y = 2.5 + offset;
        triangle(&mut fb, &plan(), (0.0, y), (6.0, y), (6.0, 7.0));
        triangle(&mut fb, &plan(), (0.0, y), (6.0, 7.0), (0.0, 7.0));
        assert_eq!(
            lit(&fb).contains(&(3, 2)),
            covers,
            "bottom edge offset {offset}"
        );
    }
}

#[test]
fn jittered_mesh_covers_every_pixel_exactly_once() {
    let (w, h) = (64usize, 64usize);
    let mut rng = Lcg(7);
    let n = 9;
    let step = 72.0 / (n - 1) as f32;
    let mut grid = vec![(0.0f32, 0.0f32); n * n];
    for j in 0..n {
        for i in 0..n {
            let jitter = |r: &mut Lcg, k: usize| {
                if k == 0 || k == n - 1 {
                    0.0
                } else {
                    // Whole 1/256 steps, half steps (snapping ties) and arbitrary floats.
                    match r.next() % 3 {
                        0 => (r.next() % 2048) as f32 / 256.0 - 4.0,
                        1 => ((r.next() % 2048) as f32 + 0.5) / 256.0 - 4.0,
                        _ => r.unit() * 8.0 - 4.0,
                    }
                }
            };
            let x = -4.0 + i as f32 * step + jitter(&mut rng, i);
            let y = -4.0 + j as f32 * step + jitter(&mut rng, j);
            grid[j * n + i] = (x, y);
        }
    }
    let mut counts = vec![0u32; w * h];
    let p = plan_for(w, h);
    for j in 0..n - 1 {
        for i in 0..n - 1 {
            let a = grid[j * n + i];
            let b = grid[j * n + i + 1];
            let c = grid[(j + 1) * n + i + 1];
            let d = grid[(j + 1) * n + i];
            let tris = if rng.next().is_multiple_of(2) {
                [[a, b, c], [a, c, d]]
            } else {
                [[a, b, d], [b, c, d]]
            };
            for mut t in tris {
                if rng.next().is_multiple_of(2) {
                    t.swap(1, 2); // either winding
                }
                for (x, y) in coverage_of(&p, w, h, t) {
                    counts[y as usize * w + x as usize] += 1;
                }
            }
        }
    }
    let wrong: Vec<_> = (0..w * h)
        .filter(|&k| counts[k] != 1)
        .map(|k| (k % w, k / w, counts[k]))
        .collect();
    assert!(
        wrong.is_empty(),
        "pixels not covered exactly once: {wrong:?}"
    );
}

#[test]
fn fan_around_a_pixel_centre_covers_it_once() {
    // Many triangles meeting at one pixel centre: exactly one of them owns it.
    let (w, h) = (16usize, 16usize);
    let centre = (8.5f32, 8.5f32);
    let mut count = 0;
    let k = 12;
    for i in 0..k {
        let a0 = i as f32 / k as f32 * std::f32::consts::TAU;
        let a1 = (i + 1) as f32 / k as f32 * std::f32::consts::TAU;
        let p0 = (centre.0 + 6.0 * a0.cos(), centre.1 + 6.0 * a0.sin());
        let p1 = (centre.0 + 6.0 * a1.cos(), centre.1 + 6.0 * a1.sin());
        let cov = coverage_of(&plan_for(w, h), w, h, [centre, p0, p1]);
        count += cov
            .iter()
            .filter(|&&(x, y)| (x, y) == (8, 16 - 1 - 8))
            .count();
    }
    assert_eq!(count, 1);
}

// ---------------------------------------------------------------- facing and culling

#[test]
fn culling_and_two_sided_colour_follow_the_winding() {
    let ccw = [(1.0, 1.0), (6.0, 1.0), (1.0, 6.0)];
    let cw = [(1.0, 1.0), (1.0, 6.0), (6.0, 1.0)];
    for (front_ccw, cull, draws_ccw, draws_cw) in [
        (true, CullMode::Back, true, false),
        (true, CullMode::Front, false, true),
        (false, CullMode::Back, false, true),
        (true, CullMode::FrontAndBack, false, false),
        (true, CullMode::None, true, true),
    ] {
        let p = RasterPlan {
            front_ccw,
            cull,
            ..plan()
        };
        for (tri, expected) in [(ccw, draws_ccw), (cw, draws_cw)] {
            let mut fb = Framebuffer::new(W, H, 0, 0);
            triangle(&mut fb, &p, tri[0], tri[1], tri[2]);
            assert_eq!(
                !lit(&fb).is_empty(),
                expected,
                "front_ccw {front_ccw} cull {cull:?} tri {tri:?}"
            );
        }
    }
    // Two-sided: the back face takes color[1] (blue here).
    let p = RasterPlan {
        two_side: true,
        ..plan()
    };
    let mut fb = Framebuffer::new(W, H, 0, 0);
    triangle(&mut fb, &p, cw[0], cw[1], cw[2]);
    assert_eq!(fb.color[2 * W + 2], [0, 0, 255, 255]);
    let mut fb = Framebuffer::new(W, H, 0, 0);
    triangle(&mut fb, &p, ccw[0], ccw[1], ccw[2]);
    assert_eq!(fb.color[2 * W + 2], [255, 255, 255, 255]);
}

#[test]
fn facing_comes_from_the_snapped_area() {
    // Nearly collinear: in float the triangle is counter-clockwise (GL), but snapping moves
    // the middle vertex across the line through the others. It covers no pixel centre, so
    // it spans more than a span table's 32 columns to be set up at all (small primitives
    // that cover nothing are dropped at setup).
    let a = (1.5f32, 1.5f32);
    let b = (21.5f32, 1.5 - 0.4 / 256.0);
    let c = (41.5f32, 1.5 - 0.6 / 256.0);
    let float_area = (b.0 - a.0) * (c.1 - a.1) - (c.0 - a.0) * (b.1 - a.1);
    assert!(float_area > 0.0, "counter-clockwise in float");
    let verts = [
        gl_vertex_h(a.0, a.1, 16),
        gl_vertex_h(b.0, b.1, 16),
        gl_vertex_h(c.0, c.1, 16),
    ];
    let clip = full_rect(48, 16);
    let back = RasterPlan {
        cull: CullMode::Back,
        clip_rect: clip,
        ..plan()
    };
    assert!(
        setup_triangle(&back, &verts, clip).is_none(),
        "removed by glCullFace(GL_BACK)"
    );
    let front = RasterPlan {
        cull: CullMode::Front,
        clip_rect: clip,
        ..plan()
    };
    assert!(
        setup_triangle(&front, &verts, clip).is_some(),
        "drawn under GL_FRONT"
    );
    let two_side = RasterPlan {
        two_side: true,
        flat: true,
        clip_rect: clip,
        ..plan()
    };
    let setup = setup_triangle(&two_side, &verts, clip).unwrap();
    assert!(!setup.front_facing);
    assert_eq!(setup.shading.rgba, [0, 0, 255, 255], "back colour");
}

#[test]
fn zero_snapped_area_is_culled() {
    let verts = [
        gl_vertex(1.0, 1.0),
        gl_vertex(4.0, 1.0 + 0.1 / 256.0),
        gl_vertex(7.0, 1.0),
    ];
    assert!(setup_triangle(&plan(), &verts, full_rect(W, H)).is_none());
}

// ---------------------------------------------------------------- robustness

#[test]
fn non_finite_and_huge_triangles_are_safe() {
    let (w, h) = (32usize, 32usize);
    let p = plan_for(w, h);
    let cases: [[(f32, f32); 3]; 8] = [
        [(f32::NAN, 0.0), (10.0, 0.0), (0.0, 10.0)],
        [(f32::INFINITY, 0.0), (10.0, 0.0), (0.0, 10.0)],
        [(0.0, f32::NEG_INFINITY), (10.0, 0.0), (0.0, 10.0)],
        [(-1e9, -1e9), (1e9, -1e9), (0.0, 1e9)],
        [(-1e30, -1e30), (1e30, -1e30), (0.0, 1e30)],
        [(-3e11, 5.0), (3e11, 5.5), (0.0, 1e9)],
        [(5.0, 5.0), (1e9, 5.0 + 1e-3), (-1e9, 5.0 - 1e-3)],
        [(f32::MAX, f32::MAX), (-f32::MAX, 0.0), (0.0, -f32::MAX)],
    ];
    for tri in cases {
        for cull in [CullMode::None, CullMode::Back] {
            let mut fb = Framebuffer::new(w, h, 24, 8);
            let p = RasterPlan {
                cull,
                depth_test: true,
                ..p
            };
            triangle(&mut fb, &p, tri[0], tri[1], tri[2]);
            assert_eq!(fb.color.len(), w * h);
            assert_eq!(fb.depth.len(), w * h);
        }
    }
    // A screen-covering triangle with far-away vertices fills the buffer.
    let mut fb = Framebuffer::new(w, h, 0, 0);
    triangle(&mut fb, &p, (-1e9, -1e9), (1e9, -1e9), (0.0, 1e9));
    assert_eq!(lit(&fb).len(), w * h);
    // The scissor limits writes.
    let scissor = PixelRect {
        x0: 3,
        y0: 4,
        x1: 9,
        y1: 7,
    };
    let mut fb = Framebuffer::new(w, h, 0, 0);
    triangle(
        &mut fb,
        &RasterPlan {
            clip_rect: scissor,
            ..p
        },
        (-1e9, -1e9),
        (1e9, -1e9),
        (0.0, 1e9),
    );
    for row in 0..h {
        for x in 0..w {
            let inside = (3..9).contains(&x) && (4..7).contains(&row);
            assert_eq!(fb.color[(h - 1 - row) * w + x] != [0; 4], inside);
        }
    }
    // A clip rectangle reaching past the buffer is cut to it.
    let mut fb = Framebuffer::new(w, h, 0, 0);
    let outside = PixelRect {
        x0: -100,
        y0: -100,
        x1: 1000,
        y1: 1000,
    };
    triangle(
        &mut fb,
        &RasterPlan {
            clip_rect: outside,
            ..p
        },
        (-1e9, -1e9),
        (1e9, -1e9),
        (0.0, 1e9),
    );
    assert_eq!(lit(&fb).len(), w * h);
    // Lines and points with bad input.
    let mut fb = Framebuffer::new(w, h, 16, 0);
    let wide = RasterPlan {
        line_width: 1e30,
        point_size: f32::INFINITY,
        ..p
    };
    for (a, b) in [
        ((f32::NAN, 1.0), (2.0, 2.0)),
        ((-1e9, 3.0), (1e9, 4.0)),
        ((1.0, 1.0), (1.0, 1.0)),
        ((0.0, -1e30), (3.0, 1e30)),
    ] {
        draw_line(
            &mut fb,
            &wide,
            &[gl_vertex_h(a.0, a.1, h), gl_vertex_h(b.0, b.1, h)],
        );
        draw_point(&mut fb, &wide, &gl_vertex_h(a.0, a.1, h));
        draw_point(
            &mut fb,
            &RasterPlan {
                point_size: f32::NAN,
                ..p
            },
            &gl_vertex_h(b.0, b.1, h),
        );
    }
    assert_eq!(fb.color.len(), w * h);
}

#[test]
fn framebuffer_without_depth_ignores_the_depth_test() {
    let mut fb = Framebuffer::new(W, H, 0, 0);
    let p = RasterPlan {
        depth_test: true,
        ..plan()
    };
    triangle(&mut fb, &p, (0.0, 0.0), (8.0, 0.0), (0.0, 8.0));
    assert!(!lit(&fb).is_empty());
}

// ---------------------------------------------------------------- rectangles and tiles

#[test]
fn result_does_not_depend_on_the_rectangle_partition() {
    let (w, h) = (150usize, 97usize);
    let mut rng = Lcg(99);
    let mut whole = Framebuffer::new(w, h, 24, 0);
    let mut tiled = Framebuffer::new(w, h, 24, 0);
    whole.depth.fill(0xff_ffff);
    tiled.depth.fill(0xff_ffff);
    let p = RasterPlan {
        depth_test: true,
        depth_func: DepthFunc::LessEqual,
        ..plan_for(w, h)
    };
    let clip = full_rect(w, h);
    for k in 0..200 {
        let mut v = [WindowVertex::default(); 3];
        for vert in &mut v {
            vert.x = rng.unit() * 180.0 - 15.0;
            vert.y = rng.unit() * 120.0 - 10.0;
            vert.z = rng.unit();
            vert.inv_w = 0.2 + rng.unit();
            vert.color[0] = [rng.unit(), rng.unit(), rng.unit(), rng.unit()];
        }
        let p = RasterPlan {
            flat: k % 5 == 0,
            ..p
        };
        let Some(setup) = setup_triangle(&p, &v, clip) else {
            continue;
        };
        rasterize(&mut whole, &p, &setup, clip);
        for ty in (0..h as i32).step_by(64) {
            for tx in (0..w as i32).step_by(37) {
                let tile = PixelRect {
                    x0: tx,
                    y0: ty,
                    x1: tx + 37,
                    y1: ty + 64,
                };
                rasterize(&mut tiled, &p, &setup, tile);
            }
        }
    }
    assert!(whole.color == tiled.color && whole.depth == tiled.depth);
    assert!(lit(&whole).len() > w * h / 2);
}

// ---------------------------------------------------------------- attributes and fragments

#[test]
fn colours_are_perspective_correct() {
    // A triangle with w = 1, 1, 5: the colour at a pixel follows the perspective formula.
    let (w, h) = (64usize, 64usize);
    let mut v = [
        gl_vertex_h(0.0, 0.0, h),
        gl_vertex_h(64.0, 0.0, h),
        gl_vertex_h(0.0, 64.0, h),
    ];
    let ws = [1.0f32, 1.0, 5.0];
    let reds = [0.0f32, 1.0, 0.0];
    for i in 0..3 {
        v[i].inv_w = 1.0 / ws[i];
        v[i].color[0] = [reds[i], 0.0, 0.0, 1.0];
    }
    let mut fb = Framebuffer::new(w, h, 0, 0);
    draw_triangle(&mut fb, &plan_for(w, h), &v);
    for (px, gy) in [(10usize, 10usize), (30, 20), (5, 40), (20, 20)] {
        let (cx, cy) = (px as f64 + 0.5, gy as f64 + 0.5);
        // Screen-space barycentrics, then the perspective-weighted blend.
        let (b1, b2) = (cx / 64.0, cy / 64.0);
        let b0 = 1.0 - b1 - b2;
        let bs = [b0, b1, b2];
        let num: f64 = (0..3)
            .map(|i| bs[i] * f64::from(reds[i]) / f64::from(ws[i]))
            .sum();
        let den: f64 = (0..3).map(|i| bs[i] / f64::from(ws[i])).sum();
        let expected = (num / den * 255.0).round() as i32;
        let got = i32::from(fb.color[gy * w + px][0]);
        assert!(
            (got - expected).abs() <= 1,
            "pixel ({px},{gy}): {got} vs {expected}"
        );
    }
}

#[test]
fn flat_colour_sum_and_mask() {
    let mut v = [
        gl_vertex(0.0, 0.0),
        gl_vertex(8.0, 0.0),
        gl_vertex(0.0, 8.0),
    ];
    for (i, vert) in v.iter_mut().enumerate() {
        vert.color[0] = [0.5 / 255.0, 2.5 / 255.0, 0.5, i as f32 / 4.0];
        vert.specular[0] = [0.25, 0.0, 0.75, 0.0];
    }
    let p = RasterPlan {
        flat: true,
        ..plan()
    };
    let mut fb = Framebuffer::new(W, H, 0, 0);
    draw_triangle(&mut fb, &p, &v);
    assert_eq!(fb.color[0], [0, 2, 128, 0]);
    let p = RasterPlan {
        flat: true,
        color_sum: true,
        ..plan()
    };
    let mut fb = Framebuffer::new(W, H, 0, 0);
    draw_triangle(&mut fb, &p, &v);
    assert_eq!(fb.color[0], [unorm(0.5 / 255.0 + 0.25), 2, 255, 0]);
    let p = RasterPlan {
        color_mask: [true, false, true, false],
        ..plan()
    };
    let mut fb = Framebuffer::new(W, H, 0, 0);
    fb.color.fill([9, 9, 9, 9]);
    draw_triangle(&mut fb, &RasterPlan { flat: true, ..p }, &v);
    assert_eq!(fb.color[0], [0, 9, 128, 9]);
    // Smooth with colour sum: a constant colour stays constant.
    let mut v2 = v;
    for vert in &mut v2 {
        vert.color[0] = [0.25, 0.5, 0.0, 1.0];
        vert.specular[0] = [0.5, 0.75, 0.0, 0.0];
    }
    let mut fb = Framebuffer::new(W, H, 0, 0);
    draw_triangle(
        &mut fb,
        &RasterPlan {
            color_sum: true,
            ..plan()
        },
        &v2,
    );
    assert_eq!(fb.color[1], [unorm(0.75), 255, 0, 255]);
}

fn unorm(c: f32) -> u8 {
    convert::unorm8(c)
}

#[test]
fn depth_test_and_write() {
    let mut fb = Framebuffer::new(W, H, 24, 0);
    let quad = |fb: &mut Framebuffer, p: &RasterPlan, z: f32, color: [f32; 4]| {
        let mut v = [
            gl_vertex(0.0, 0.0),
            gl_vertex(8.0, 0.0),
            gl_vertex(8.0, 8.0),
            gl_vertex(0.0, 8.0),
        ];
        for vert in &mut v {
            vert.z = z;
            vert.color[0] = color;
        }
        draw_triangle(fb, p, &[v[0], v[1], v[2]]);
        draw_triangle(fb, p, &[v[0], v[2], v[3]]);
    };
    let always = RasterPlan {
        depth_test: true,
        depth_func: DepthFunc::Always,
        ..plan()
    };
    quad(&mut fb, &always, 0.5, [1.0, 0.0, 0.0, 1.0]);
    assert!(fb.depth.iter().all(|&d| d == 8_388_608));
    let less = RasterPlan {
        depth_test: true,
        depth_func: DepthFunc::Less,
        ..plan()
    };
    quad(&mut fb, &less, 0.75, [0.0, 1.0, 0.0, 1.0]);
    assert_eq!(fb.color[0], [255, 0, 0, 255]);
    quad(&mut fb, &less, 0.25, [0.0, 1.0, 0.0, 1.0]);
    assert_eq!(fb.color[0], [0, 255, 0, 255]);
    assert_eq!(fb.depth[0], convert::depth24(0.25));
    // One float ulp apart, the same Z24 value: LESS fails, EQUAL passes.
    let mut fb = Framebuffer::new(W, H, 24, 0);
    quad(&mut fb, &always, 0.099_999_99, [1.0, 0.0, 0.0, 1.0]);
    quad(&mut fb, &less, 0.099_999_96, [0.0, 1.0, 0.0, 1.0]);
    assert_eq!(fb.color[0], [255, 0, 0, 255]);
    let equal = RasterPlan {
        depth_test: true,
        depth_func: DepthFunc::Equal,
        ..plan()
    };
    quad(&mut fb, &equal, 0.099_999_96, [0.0, 1.0, 0.0, 1.0]);
    assert_eq!(fb.color[0], [0, 255, 0, 255]);
    // Depth mask off: test but no write; out-of-range z clamps.
    let no_write = RasterPlan {
        depth_write: false,
        ..always
    };
    quad(&mut fb, &no_write, 0.9, [0.0, 0.0, 1.0, 1.0]);
    assert_eq!(fb.color[0], [0, 0, 255, 255]);
    assert_eq!(fb.depth[0], convert::depth24(0.099_999_99));
    quad(&mut fb, &always, 1.5, [0.0, 0.0, 1.0, 1.0]);
    assert_eq!(fb.depth[0], 0xff_ffff);
    // Z16.
    let mut fb = Framebuffer::new(W, H, 16, 0);
    quad(&mut fb, &always, 0.5, [1.0, 0.0, 0.0, 1.0]);
    assert!(fb.depth.iter().all(|&d| d == 32768));
    // Colour fully masked: depth still written.
    let masked = RasterPlan {
        color_mask: [false; 4],
        ..always
    };
    quad(&mut fb, &masked, 1.0, [0.0, 1.0, 0.0, 1.0]);
    assert!(fb.depth.iter().all(|&d| d == 0xffff));
    assert_eq!(fb.color[0], [255, 0, 0, 255]);
}

// ---------------------------------------------------------------- lines (§4.7)

#[test]
fn line_ends_follow_the_diamond_exit_rule() {
    let p = plan();
    let fb = line_fb(&p, (0.5, 0.5), (5.5, 0.5));
    assert_eq!(lit(&fb), block(0..=4, 0..=0));
    let fb = line_fb(&p, (5.5, 0.5), (0.5, 0.5));
    assert_eq!(lit(&fb), block(1..=5, 0..=0));
    let fb = line_fb(&p, (0.0, 0.9), (5.55, 0.9));
    assert_eq!(cols_lit(&fb), range_set(0..=4));
    let fb = line_fb(&p, (0.0, 0.9), (5.65, 0.9));
    assert_eq!(cols_lit(&fb), range_set(0..=5));
    let fb = line_fb(&p, (0.7, 0.9), (5.65, 0.9));
    assert_eq!(cols_lit(&fb), range_set(1..=5));
}

#[test]
fn lines_on_pixel_borders_and_diagonals() {
    let p = plan();
    assert_eq!(
        rows_lit(&line_fb(&p, (0.0, 1.0), (8.0, 1.0))),
        range_set(0..=0)
    );
    assert!(lit(&line_fb(&p, (0.0, 0.0), (8.0, 0.0))).is_empty());
    assert_eq!(
        cols_lit(&line_fb(&p, (1.0, 0.0), (1.0, 8.0))),
        range_set(0..=0)
    );
    let fb = line_fb(&p, (0.0, 0.0), (4.0, 4.0));
    assert_eq!(
        lit(&fb),
        [(0, 0), (1, 1), (2, 2), (3, 3)].into_iter().collect()
    );
}

#[test]
fn wide_lines_round_half_up_and_extrude_along_the_minor_axis() {
    let rows = |width: f32, y: f32| {
        rows_lit(&line_fb(
            &RasterPlan {
                line_width: width,
                ..plan()
            },
            (0.0, y),
            (8.0, y),
        ))
    };
    let cols = |width: f32, x: f32| {
        cols_lit(&line_fb(
            &RasterPlan {
                line_width: width,
                ..plan()
            },
            (x, 0.0),
            (x, 8.0),
        ))
    };
    assert_eq!(rows(2.0, 2.0), range_set(1..=2));
    assert_eq!(rows(3.0, 2.5), range_set(1..=3));
    assert_eq!(rows(2.0, 2.5), range_set(1..=2));
    assert_eq!(rows(3.0, 3.0), range_set(1..=3));
    assert_eq!(rows(4.0, 2.5), range_set(0..=3));
    assert_eq!(cols(2.0, 2.0), range_set(1..=2));
    assert_eq!(cols(2.0, 3.5), range_set(2..=3));
    assert_eq!(cols(4.0, 3.5), range_set(1..=4));
    // Width rounding: halves go up.
    assert_eq!(rows(1.5, 2.5).len(), 2);
    assert_eq!(rows(2.5, 2.5).len(), 3);
    assert_eq!(rows(3.5, 2.5).len(), 4);
    assert_eq!(rows(0.2, 2.5).len(), 1);
}

#[test]
fn line_end_snapping_rounds_half_up() {
    // A leftward x-major line ending near the centre of column 2 (x = 2.5).
    let p = plan();
    let fb = line_fb(&p, (6.5, 3.5), (2.5 + 0.5 / 256.0, 3.5));
    assert!(!cols_lit(&fb).contains(&2), "ends at c + 0.5/256: skips c");
    let fb = line_fb(&p, (6.5, 3.5), (2.5 + 0.25 / 256.0, 3.5));
    assert!(cols_lit(&fb).contains(&2), "ends at c + 0.25/256: draws c");
}

#[test]
fn lines_are_front_facing_and_interpolate() {
    let mut v = [gl_vertex(0.5, 2.5), gl_vertex(7.5, 2.5)];
    v[0].color[0] = [0.0, 0.0, 0.0, 1.0];
    v[1].color[0] = [1.0, 0.0, 0.0, 1.0];
    let mut fb = Framebuffer::new(W, H, 0, 0);
    draw_line(
        &mut fb,
        &RasterPlan {
            two_side: true,
            front_ccw: false,
            ..plan()
        },
        &v,
    );
    let row = 2;
    let reds: Vec<u8> = (0..7).map(|x| fb.color[row * W + x][0]).collect();
    assert_eq!(reds, [0, 36, 73, 109, 146, 182, 219]);
    // Flat: the provoking (second) vertex's colour.
    let mut fb = Framebuffer::new(W, H, 0, 0);
    let mut flat = v;
    flat[0].color[0] = flat[1].color[0];
    draw_line(
        &mut fb,
        &RasterPlan {
            flat: true,
            ..plan()
        },
        &flat,
    );
    assert_eq!(fb.color[row * W + 3], [255, 0, 0, 255]);
}

// ---------------------------------------------------------------- points (§4.8)

#[test]
fn point_examples() {
    assert_eq!(lit(&point_fb(1.0, 2.0, 2.0)), block(2..=2, 2..=2));
    assert_eq!(lit(&point_fb(2.0, 2.5, 2.5)), block(2..=3, 2..=3));
    assert_eq!(lit(&point_fb(2.0, 2.2, 2.2)), block(1..=2, 1..=2));
    assert_eq!(lit(&point_fb(2.6, 3.5, 3.5)), block(2..=4, 2..=4));
    assert_eq!(lit(&point_fb(3.0, 0.2, 0.2)), block(0..=1, 0..=1));
}

#[test]
fn point_size_rounds_half_down() {
    for (size, width) in [
        (0.3, 1),
        (1.4, 1),
        (1.5, 1),
        (1.51, 2),
        (2.4, 2),
        (2.5, 2),
        (2.5 + 1.0 / 256.0, 3),
        (3.5, 3),
        (4.5, 4),
    ] {
        let fb = point_fb(size, 4.5, 4.5);
        assert_eq!(cols_lit(&fb).len(), width, "size {size}");
        assert_eq!(rows_lit(&fb).len(), width, "size {size}");
    }
}

#[test]
fn point_vertex_snapping() {
    assert_eq!(
        cols_lit(&point_fb(1.0, 2.0 - 1.0 / 512.0, 4.5)),
        range_set(2..=2)
    );
    assert_eq!(
        cols_lit(&point_fb(1.0, 2.0 - 1.0 / 256.0, 4.5)),
        range_set(1..=1)
    );
    assert_eq!(
        rows_lit(&point_fb(1.0, 4.5, 2.0 - 1.0 / 512.0)),
        range_set(1..=1)
    );
    assert_eq!(
        rows_lit(&point_fb(1.0, 4.5, 2.0 - 1.0 / 1024.0)),
        range_set(2..=2)
    );
    assert_eq!(
        cols_lit(&point_fb(2.0, 2.5 - 1.0 / 512.0, 4.5)),
        range_set(2..=3)
    );
    assert_eq!(
        cols_lit(&point_fb(2.0, 2.5 - 1.0 / 256.0, 4.5)),
        range_set(1..=2)
    );
    assert_eq!(
        rows_lit(&point_fb(2.0, 4.5, 2.5 - 1.0 / 512.0)),
        range_set(1..=2)
    );
}

#[test]
fn point_centre_culling_is_left_to_the_pipeline() {
    // OSMesa draws nothing for size 3 at x = -0.2 because the draw module culls the point in
    // clip space; the rasterizer itself only cuts the square at the clip rectangle.
    assert_eq!(cols_lit(&point_fb(3.0, -0.2, 4.5)), range_set(0..=0));
}

#[test]
fn points_are_front_facing_and_flat() {
    let mut v = gl_vertex(3.5, 3.5);
    v.color[0] = [0.2, 0.4, 0.6, 0.8];
    v.inv_w = 0.3;
    let mut fb = Framebuffer::new(W, H, 0, 0);
    draw_point(
        &mut fb,
        &RasterPlan {
            two_side: true,
            front_ccw: false,
            ..plan()
        },
        &v,
    );
    let got = fb.color[3 * W + 3];
    assert_eq!(got, [51, 102, 153, 204]);
}

// ---------------------------------------------------------------- clear

#[test]
fn clear_colour_depth_and_stencil() {
    let mut fb = Framebuffer::new(W, H, 24, 8);
    let mut params = ClearParams {
        color: Some([0.5 / 255.0, 2.5 / 255.0, 0.5, 1.0]),
        depth: Some(0.5),
        stencil: Some((0xA5, 0xFF)),
        color_mask: [true; 4],
        depth_write: true,
        clip_rect: full_rect(W, H),
    };
    clear::clear(&mut fb, &params);
    assert!(fb.color.iter().all(|&c| c == [0, 2, 128, 255]));
    assert!(fb.depth.iter().all(|&d| d == 8_388_608));
    assert!(fb.stencil.iter().all(|&s| s == 0xA5));
    // Mask, scissor, stencil write mask, depth mask.
    params.color = Some([1.0, 1.0, 1.0, 0.0]);
    params.color_mask = [false, true, false, true];
    params.clip_rect = PixelRect {
        x0: 2,
        y0: 3,
        x1: 5,
        y1: 20,
    };
    params.stencil = Some((0x0F, 0x3C));
    params.depth_write = false;
    clear::clear(&mut fb, &params);
    for y in 0..H {
        for x in 0..W {
            let inside = (2..5).contains(&x) && y >= 3;
            let i = (H - 1 - y) * W + x;
            assert_eq!(
                fb.color[i],
                if inside {
                    [0, 255, 128, 0]
                } else {
                    [0, 2, 128, 255]
                }
            );
            assert_eq!(
                fb.stencil[i],
                if inside {
                    (0xA5 & !0x3C) | (0x0F & 0x3C)
                } else {
                    0xA5
                }
            );
            assert_eq!(fb.depth[i], 8_388_608);
        }
    }
    // A depth value whose float and double conversions differ: the full-buffer clear uses the
    // double one, a scissored clear the float quad path.
    let z = 0.1f64;
    let direct = convert::clear_depth_direct(z, 24);
    let quad = convert::clear_depth_quad(z, 24);
    params.depth = Some(z);
    params.depth_write = true;
    params.color = None;
    params.stencil = None;
    clear::clear(&mut fb, &params);
    assert_eq!(fb.depth[(H - 1 - 3) * W + 2], quad);
    params.clip_rect = full_rect(W, H);
    clear::clear(&mut fb, &params);
    assert!(fb.depth.iter().all(|&d| d == direct));
    assert_eq!(direct, (0.1f64 * 16_777_215.0).round() as u32);
}

// ---------------------------------------------------------------- vector span loop

/// The eight-pixel span loop (AVX2) writes exactly the scalar loop's colour and depth bytes,
/// for every depth function, Z16 and Z24, flat and smooth, colour sum, colour masks, depth
/// writes on and off, polygon offset, colours and depths outside [0, 1] and degenerate 1/w.
/// A plan for a `w` x `h` buffer with the span loops' choices taken from `bits`: flat or
/// smooth, colour sum, depth test (every function) and write, colour mask.
fn colour_plan(bits: u32, w: usize, h: usize) -> RasterPlan {
    RasterPlan {
        flat: bits & 7 == 0,
        color_sum: bits & 8 != 0,
        depth_test: bits & 0x30 != 0,
        depth_func: DepthFunc::ALL[(bits >> 6) as usize % 8],
        depth_write: bits & 0x200 != 0,
        color_mask: if bits & 0x400 != 0 {
            [
                bits & 0x800 != 0,
                bits & 0x1000 != 0,
                true,
                bits & 0x2000 != 0,
            ]
        } else {
            [true; 4]
        },
        wide_vectors: bits & 0x4000 != 0,
        ..plan_for(w, h)
    }
}

#[test]
fn vector_span_loop_gives_the_scalar_bytes() {
    let (w, h) = (203usize, 131usize);
    let clip = full_rect(w, h);
    let mut rng = Lcg(4242);
    let mut lit_total = 0;
    for round in 0..48 {
        let depth_bits = if round % 3 == 0 { 16 } else { 24 };
        let mut scalar = Framebuffer::new(w, h, depth_bits, 0);
        let start = (rng.next() & 0xffff) * if depth_bits == 16 { 1 } else { 255 };
        scalar.depth.fill(start);
        let mut vector = scalar.clone();
        for k in 0..60 {
            let mut v = [WindowVertex::default(); 3];
            for vert in &mut v {
                vert.x = rng.unit() * 260.0 - 30.0;
                vert.y = rng.unit() * 170.0 - 20.0;
                vert.z = rng.unit() * 1.6 - 0.3;
                vert.inv_w = if rng.next().is_multiple_of(97) {
                    0.0
                } else {
                    0.05 + rng.unit() * 2.0
                };
                let c = |rng: &mut Lcg| rng.unit() * 1.4 - 0.2;
                vert.color[0] = [c(&mut rng), c(&mut rng), c(&mut rng), c(&mut rng)];
                vert.specular[0] = [c(&mut rng), c(&mut rng), c(&mut rng), c(&mut rng)];
            }
            let bits = rng.next();
            let base = colour_plan(bits, w, h);
            let p = RasterPlan {
                depth_write: base.depth_write || k % 2 == 0,
                offset: plan::OffsetPlan {
                    fill: bits & 0x4000 != 0,
                    factor: 1.5,
                    units: 3.0 / 16_777_215.0,
                },
                ..base
            };
            let Some(setup) = setup_triangle(&p, &v, clip) else {
                continue;
            };
            fragment::rasterize_simd(&mut scalar, &p, &setup, clip, false);
            fragment::rasterize_simd(&mut vector, &p, &setup, clip, true);
        }
        assert!(
            scalar.color == vector.color,
            "colour differs in round {round}"
        );
        assert!(
            scalar.depth == vector.depth,
            "depth differs in round {round}"
        );
        lit_total += scalar.color.iter().filter(|c| **c != [0; 4]).count();
    }
    assert!(lit_total > 48 * 203 * 131 / 2);
}

#[test]
fn block_loop_gives_the_scalar_bytes() {
    let (w, h) = (61usize, 47usize);
    let mut rng = Lcg(977);
    let (mut blocks, mut steps, mut drawn, mut fogged) = (0, 0, 0, 0);
    let mut layouts = [0; 3];
    for round in 0..64 {
        let depth_bits = if round % 3 == 0 { 16 } else { 24 };
        let mut scalar = Framebuffer::new(w, h, depth_bits, 0);
        let start = (rng.next() & 0xffff) * if depth_bits == 16 { 1 } else { 255 };
        scalar.depth.fill(start);
        let mut chosen = scalar.clone();
        // Some rounds draw within a band of rows or a clip rectangle that cuts blocks.
        let rect = match round % 4 {
            0 => PixelRect {
                x0: 0,
                y0: 13,
                x1: w as i32,
                y1: 30,
            },
            1 => PixelRect {
                x0: 5,
                y0: 3,
                x1: 38,
                y1: 41,
            },
            _ => full_rect(w, h),
        };
        let mut v = [WindowVertex::default(); 3];
        for _ in 0..400 {
            // Triangles with sides of up to five pixels (one step of four rows of four), of
            // up to ten and eighteen (rows of eight and sixteen, several steps, and some
            // larger than any block), and narrow ones up to forty high (many steps of four
            // rows), some at the buffer's edges (where the lanes of a block row leave the
            // row); one in four again where the last one was, at its depths (equal depths
            // for the depth functions that take them).
            let again = rng.next().is_multiple_of(4);
            let (sx, sy) = match rng.next() % 5 {
                0 | 1 => (5.0, 5.0),
                2 => (10.0, 10.0),
                3 => (18.0, 16.0),
                _ => (4.5, 40.0),
            };
            let (cx, cy) = (
                rng.unit() * (w as f32 + 6.0) - 3.0,
                rng.unit() * (h as f32 + 6.0) - 3.0,
            );
            for vert in &mut v {
                if !again {
                    vert.x = cx + rng.unit() * sx;
                    vert.y = cy + rng.unit() * sy;
                    vert.z = rng.unit() * 1.6 - 0.3;
                }
                vert.inv_w = if rng.next().is_multiple_of(31) {
                    1.0
                } else {
                    0.05 + rng.unit() * 2.0
                };
                let c = |rng: &mut Lcg| rng.unit() * 1.4 - 0.2;
                vert.color[0] = [c(&mut rng), c(&mut rng), c(&mut rng), c(&mut rng)];
                vert.specular[0] = [c(&mut rng), c(&mut rng), c(&mut rng), c(&mut rng)];
                vert.fog = rng.unit() * 5.0 - 0.5;
            }
            if rng.next().is_multiple_of(5) {
                // w = 1 throughout, where the loops leave out the divide.
                for vert in &mut v {
                    vert.inv_w = 1.0;
                }
            }
            let mut p = colour_plan(rng.next(), w, h);
            // Half the primitives under fog alone, in each mode (the block loop has it).
            let fog_mode = rng.next() % 6;
            p.fragment.fog = (fog_mode < 3).then(|| plan::FogPlan {
                mode: [
                    plan::FogMode::Linear,
                    plan::FogMode::Exp,
                    plan::FogMode::Exp2,
                ][fog_mode as usize],
                params: [
                    -1.0 / (0.5 + rng.unit() * 3.0),
                    rng.unit() * 2.0,
                    rng.unit(),
                    rng.unit(),
                ],
                color: [rng.unit(), rng.unit(), rng.unit()],
            });
            let Some(setup) = setup_triangle(&p, &v, full_rect(w, h)) else {
                continue;
            };
            if let Some(block) = setup.coverage.block_mask() {
                fogged += usize::from(p.fragment.fog.is_some());
                blocks += 1;
                layouts[usize::from(block.row_shift - 2)] += 1;
                steps += usize::from(block.count > 1);
            }
            drawn += 1;
            fragment::rasterize_simd(&mut scalar, &p, &setup, rect, false);
            fragment::rasterize_chosen(&mut chosen, &p, &setup, rect, true);
        }
        assert!(
            scalar.color == chosen.color,
            "colour differs in round {round}"
        );
        assert!(
            scalar.depth == chosen.depth,
            "depth differs in round {round}"
        );
    }
    assert!(drawn > 10_000, "{drawn}");
    // Hosts with AVX-512 set up block primitives (and draw them with the block loop).
    if crate::simd::avx512() {
        assert!(blocks > drawn / 3, "{blocks} of {drawn}");
        assert!(fogged > blocks / 3, "{fogged} of {blocks} under fog");
        assert!(
            layouts.iter().all(|&n| n > blocks / 10) && steps > blocks / 4,
            "{layouts:?}, {steps} of {blocks}"
        );
    }
}
