//! Clipping in clip space against the six view-volume planes, as Mesa's draw module does it:
//! outcodes for trivial accept/reject, Sutherland–Hodgman for triangles (with the edge flags
//! polygon modes need), parametric clipping for lines. New vertices get linearly interpolated
//! clip positions, colours and per-pixel lighting inputs, and window positions from the
//! unfused viewport formula.

use super::viewport::ViewportTransform;
use crate::raster::WindowVertex;
use crate::raster::phong::PhongAttributes;

/// The view-volume planes; user clip planes follow them as planes 6.. (outcode bits 6..).
pub(crate) const VIEW_PLANES: u32 = 6;
/// User clip planes (GL_MAX_CLIP_PLANES).
pub(crate) const MAX_USER_PLANES: usize = 8;
/// Outcode bits, one per plane, in the order the draw module tests and clips them.
pub(crate) const PLANE_COUNT: u32 = VIEW_PLANES + MAX_USER_PLANES as u32;

/// The enabled user clip planes in clip space (unused slots are never tested).
pub(crate) type UserPlanes = [[f32; 4]; MAX_USER_PLANES];

/// No user clip planes.
#[cfg(test)]
pub(crate) const NO_PLANES: UserPlanes = [[0.0; 4]; MAX_USER_PLANES];

/// Which planes `clip` is outside of: bit 0 x > w, 1 x < -w, 2 y > w, 3 y < -w, 4 z < -w,
/// 5 z > w. Comparisons are unordered, so a NaN coordinate is outside every plane.
#[inline]
pub(crate) fn outcode(clip: [f32; 4]) -> u16 {
    let [x, y, z, w] = clip;
    (outside(x, w) as u16)
        | ((outside(0.0, x + w) as u16) << 1)
        | ((outside(y, w) as u16) << 2)
        | ((outside(0.0, y + w) as u16) << 3)
        | ((outside(0.0, z + w) as u16) << 4)
        | ((outside(z, w) as u16) << 5)
}

/// The enabled user clip planes taken from eye to clip space as Mesa's state update does
/// (the eye-space equation times the inverse projection, row vector on the left), with the
/// enabled mask.
pub(crate) fn user_planes(state: &crate::state::State) -> (UserPlanes, u8) {
    let f = &state.fragment;
    let mut planes = [[0.0f32; 4]; MAX_USER_PLANES];
    if f.clip_enabled == 0 {
        return (planes, 0);
    }
    let inv = state.matrices.projection().inverse().to_cols_array_2d();
    for (i, plane) in planes.iter_mut().enumerate() {
        if f.clip_enabled & (1 << i) != 0 {
            let e = f.clip_planes[i];
            *plane = core::array::from_fn(|j| {
                e[0] * inv[j][0] + e[1] * inv[j][1] + e[2] * inv[j][2] + e[3] * inv[j][3]
            });
        }
    }
    (planes, f.clip_enabled)
}

/// The draw module's dot product of a clip position with a plane, left to right.
#[inline]
fn dot4(a: [f32; 4], b: [f32; 4]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
}

/// Outcode bits 6.. for the user planes in `enabled` (bit i = plane i): outside when the
/// distance is below zero (a NaN distance is inside, as the draw module's compare has it).
#[inline]
pub(crate) fn user_outcode(clip: [f32; 4], planes: &UserPlanes, enabled: u8) -> u16 {
    let mut code = 0u16;
    let mut remaining = enabled;
    while remaining != 0 {
        let i = remaining.trailing_zeros() as usize;
        remaining &= remaining - 1;
        if dot4(clip, planes[i]) < 0.0 {
            code |= 1 << (VIEW_PLANES as usize + i);
        }
    }
    code
}

/// `lhs > rhs` as an unordered comparison (true when either is NaN), like the draw module's
/// clip test.
#[inline]
#[allow(clippy::neg_cmp_op_on_partial_ord)]
fn outside(lhs: f32, rhs: f32) -> bool {
    !(lhs <= rhs)
}

/// Signed distance of `clip` to `plane` (inside when >= 0), as the clipper's dot product
/// computes it; any non-finite coordinate makes it NaN (0·inf in the dot product).
#[inline]
fn plane_distance(clip: [f32; 4], plane: u32, user: &UserPlanes) -> f32 {
    let [x, y, z, w] = clip;
    if !(x.is_finite() && y.is_finite() && z.is_finite() && w.is_finite()) {
        return f32::NAN;
    }
    if plane >= VIEW_PLANES {
        return dot4(clip, user[(plane - VIEW_PLANES) as usize]);
    }
    match plane {
        0 => w - x,
        1 => x + w,
        2 => w - y,
        3 => y + w,
        4 => z + w,
        _ => w - z,
    }
}

/// A polygon vertex during clipping: clip position, window vertex (with colours) and the
/// per-vertex edge flag (false for vertices made where an edge leaves the view volume, so the
/// edge along the clip plane is not drawn in line mode).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct PolyVertex {
    pub clip: [f32; 4],
    pub window: WindowVertex,
    pub vertex_edge: bool,
}

#[inline]
fn lerp(t: f32, from: f32, to: f32) -> f32 {
    from + t * (to - from)
}

#[inline]
fn lerp4(t: f32, from: &[f32; 4], to: &[f32; 4]) -> [f32; 4] {
    [
        lerp(t, from[0], to[0]),
        lerp(t, from[1], to[1]),
        lerp(t, from[2], to[2]),
        lerp(t, from[3], to[3]),
    ]
}

/// The vertex at parameter `t` from `from` towards `to` (Mesa interpolates from whichever end
/// is nearer the plane, so `t` stays small).
fn interpolate(
    t: f32,
    from: &PolyVertex,
    to: &PolyVertex,
    viewport: &ViewportTransform,
) -> PolyVertex {
    let t = t.clamp(0.0, 1.0);
    let clip = lerp4(t, &from.clip, &to.clip);
    let [x, y, z, inv_w] = viewport.window_unfused(clip);
    let (a, b) = (&from.window, &to.window);
    PolyVertex {
        clip,
        window: WindowVertex {
            x,
            y,
            z,
            inv_w,
            color: [
                lerp4(t, &a.color[0], &b.color[0]),
                lerp4(t, &a.color[1], &b.color[1]),
            ],
            specular: [
                lerp4(t, &a.specular[0], &b.specular[0]),
                lerp4(t, &a.specular[1], &b.specular[1]),
            ],
            fog: lerp(t, a.fog, b.fog),
            phong: interpolate_phong(t, &a.phong, &b.phong),
        },
        vertex_edge: false,
    }
}

/// GL_PHONG_WIN's per-pixel lighting inputs at `t` from `from` towards `to`: linear in clip
/// space like the colours (so perspective-correct after the divide); the materials are
/// `from`'s.
#[inline]
pub(crate) fn interpolate_phong(
    t: f32,
    from: &PhongAttributes,
    to: &PhongAttributes,
) -> PhongAttributes {
    let lerp3 = |p: [f32; 3], q: [f32; 3]| core::array::from_fn(|i| lerp(t, p[i], q[i]));
    PhongAttributes {
        normal: lerp3(from.normal, to.normal),
        eye: lerp3(from.eye, to.eye),
        color: lerp4(t, &from.color, &to.color),
        material: from.material,
    }
}

/// Mesa's bound on clipped polygon size (2 × (6 + 8 user planes) + 1); larger means numerical
/// trouble and the triangle is dropped, as Mesa does.
const MAX_POLYGON: usize = 29;
const POOL_SIZE: usize = 3 + MAX_POLYGON + 1;

/// A triangle clipped into a convex polygon. `edges[i]` says whether the polygon edge from
/// vertex i to vertex i+1 is an edge of the original primitive. Kept in the per-thread scratch
/// so clipping never allocates or re-initialises it.
#[derive(Clone, Debug)]
pub(crate) struct ClippedPolygon {
    pool: [PolyVertex; POOL_SIZE],
    pool_len: usize,
    lists: [[u8; MAX_POLYGON + 1]; 2],
    edge_lists: [[bool; MAX_POLYGON + 1]; 2],
    current: usize,
    len: usize,
}

impl Default for ClippedPolygon {
    fn default() -> ClippedPolygon {
        ClippedPolygon {
            pool: [PolyVertex::default(); POOL_SIZE],
            pool_len: 0,
            lists: [[0; MAX_POLYGON + 1]; 2],
            edge_lists: [[false; MAX_POLYGON + 1]; 2],
            current: 0,
            len: 0,
        }
    }
}

impl ClippedPolygon {
    pub(crate) fn len(&self) -> usize {
        self.len
    }

    pub(crate) fn vertex(&self, i: usize) -> &PolyVertex {
        &self.pool[self.lists[self.current][i] as usize]
    }

    pub(crate) fn edge(&self, i: usize) -> bool {
        self.edge_lists[self.current][i]
    }

    /// Clip triangle `v` (edge flags `edges[i]` for edge v[i]→v[i+1]) against the planes set
    /// in `clipmask`, lowest bit first. Returns false when nothing (or fewer than 3 vertices)
    /// is left, or a distance is not finite (Mesa discards such primitives).
    pub(crate) fn clip_triangle(
        &mut self,
        v: &[PolyVertex; 3],
        edges: [bool; 3],
        clipmask: u16,
        viewport: &ViewportTransform,
        user: &UserPlanes,
    ) -> bool {
        self.pool[..3].copy_from_slice(v);
        self.pool_len = 3;
        self.current = 0;
        self.len = 3;
        self.lists[0][..3].copy_from_slice(&[0, 1, 2]);
        self.edge_lists[0][..3].copy_from_slice(&edges);

        let mut remaining = clipmask as u32;
        while remaining != 0 && self.len >= 3 {
            let plane = remaining.trailing_zeros();
            remaining &= !(1 << plane);
            if plane >= PLANE_COUNT {
                break;
            }
            if !self.clip_against(plane, viewport, user) {
                return false;
            }
        }
        self.len >= 3
    }

    /// One Sutherland–Hodgman pass from list `current` into the other list.
    fn clip_against(
        &mut self,
        plane: u32,
        viewport: &ViewportTransform,
        user: &UserPlanes,
    ) -> bool {
        let (input, output) = (self.current, 1 - self.current);
        let n = self.len;
        // Close the loop without rotating the vertex order.
        self.lists[input][n] = self.lists[input][0];
        self.edge_lists[input][n] = self.edge_lists[input][0];

        let mut prev = self.lists[input][0] as usize;
        let mut prev_edge = self.edge_lists[input][0];
        let mut prev_distance = plane_distance(self.pool[prev].clip, plane, user);
        if !prev_distance.is_finite() {
            return false;
        }
        let mut out_len = 0usize;
        for i in 1..=n {
            let vert = self.lists[input][i] as usize;
            let edge = self.edge_lists[input][i];
            let distance = plane_distance(self.pool[vert].clip, plane, user);
            if !distance.is_finite() {
                return false;
            }
            let crosses = if prev_distance >= 0.0 {
                if out_len >= MAX_POLYGON {
                    return false;
                }
                self.lists[output][out_len] = prev as u8;
                self.edge_lists[output][out_len] = prev_edge;
                out_len += 1;
                distance < 0.0
            } else {
                // Both distances are finite here, so this is "not below the plane".
                distance >= 0.0
            };
            if crosses {
                if out_len >= MAX_POLYGON || self.pool_len >= POOL_SIZE {
                    return false;
                }
                let denominator = distance - prev_distance;
                let (prev_vertex, vertex) = (&self.pool[prev], &self.pool[vert]);
                let new_vertex = if distance < 0.0 {
                    // Leaving: the new edge runs along the plane and is never drawn.
                    let mut made = if -distance < prev_distance {
                        interpolate(distance / denominator, vertex, prev_vertex, viewport)
                    } else {
                        interpolate(-prev_distance / denominator, prev_vertex, vertex, viewport)
                    };
                    made.vertex_edge = false;
                    made
                } else {
                    // Entering: the rest of the original edge keeps its flags.
                    let mut made = if -prev_distance < distance {
                        interpolate(-prev_distance / denominator, prev_vertex, vertex, viewport)
                    } else {
                        interpolate(distance / denominator, vertex, prev_vertex, viewport)
                    };
                    made.vertex_edge = prev_vertex.vertex_edge;
                    made
                };
                self.pool[self.pool_len] = new_vertex;
                self.lists[output][out_len] = self.pool_len as u8;
                self.edge_lists[output][out_len] = prev_edge;
                self.pool_len += 1;
                out_len += 1;
            }
            prev = vert;
            prev_edge = edge;
            prev_distance = distance;
        }
        self.current = output;
        self.len = out_len;
        true
    }
}

/// Clip segment `a`–`b` against the planes in `clipmask` (the OR of their outcodes); `None`
/// when it is entirely outside or a distance is not finite. Endpoints that were inside keep
/// their window vertex exactly.
pub(crate) fn clip_line(
    a: &PolyVertex,
    b: &PolyVertex,
    outcodes: [u16; 2],
    viewport: &ViewportTransform,
    user: &UserPlanes,
) -> Option<[WindowVertex; 2]> {
    let (mut t0, mut t1) = (0.0f32, 0.0f32);
    let mut remaining = (outcodes[0] | outcodes[1]) as u32;
    while remaining != 0 {
        let plane = remaining.trailing_zeros();
        remaining &= !(1 << plane);
        if plane >= PLANE_COUNT {
            break;
        }
        let d0 = plane_distance(a.clip, plane, user);
        let d1 = plane_distance(b.clip, plane, user);
        if !(d0.is_finite() && d1.is_finite()) {
            return None;
        }
        if d1 < 0.0 {
            let t = d1 / (d1 - d0);
            t1 = if t1 > t { t1 } else { t };
        }
        if d0 < 0.0 {
            let t = d0 / (d0 - d1);
            t0 = if t0 > t { t0 } else { t };
        }
        if t0 + t1 >= 1.0 {
            return None;
        }
    }
    let start = if outcodes[0] != 0 {
        interpolate(t0, a, b, viewport).window
    } else {
        a.window
    };
    let end = if outcodes[1] != 0 {
        interpolate(t1, b, a, viewport).window
    } else {
        b.window
    };
    Some([start, end])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::Viewport;

    fn viewport() -> ViewportTransform {
        ViewportTransform::new(
            &Viewport {
                x: 0,
                y: 0,
                width: 100,
                height: 100,
            },
            [0.0, 1.0],
            100,
        )
    }

    fn vertex(clip: [f32; 4], red: f32) -> PolyVertex {
        let [x, y, z, inv_w] = viewport().window_fused(clip);
        let color = [red, 0.0, 0.0, 1.0];
        PolyVertex {
            clip,
            window: WindowVertex {
                x,
                y,
                z,
                inv_w,
                color: [color, color],
                specular: [[0.0; 4]; 2],
                fog: 0.0,
                phong: Default::default(),
            },
            vertex_edge: true,
        }
    }

    fn code(v: &PolyVertex) -> u16 {
        outcode(v.clip)
    }

    #[test]
    fn outcode_bits_follow_mesa_plane_order() {
        assert_eq!(outcode([0.0, 0.0, 0.0, 1.0]), 0);
        assert_eq!(
            outcode([1.0, 1.0, 1.0, 1.0]),
            0,
            "the planes themselves are inside"
        );
        assert_eq!(outcode([2.0, 0.0, 0.0, 1.0]), 1);
        assert_eq!(outcode([-2.0, 0.0, 0.0, 1.0]), 2);
        assert_eq!(outcode([0.0, 2.0, 0.0, 1.0]), 4);
        assert_eq!(outcode([0.0, -2.0, 0.0, 1.0]), 8);
        assert_eq!(outcode([0.0, 0.0, -2.0, 1.0]), 16);
        assert_eq!(outcode([0.0, 0.0, 2.0, 1.0]), 32);
        assert_eq!(outcode([f32::NAN, 0.0, 0.0, 1.0]), 0b11);
        assert_eq!(outcode([0.0, 0.0, 0.0, f32::NAN]), 0b11_1111);
        // Behind the eye: w < 0 puts the vertex outside opposite planes at once.
        assert_eq!(outcode([0.0, 0.0, 0.0, -1.0]), 0b11_1111);
        assert_eq!(outcode([0.0, 0.0, 0.0, 0.0]), 0);
    }

    #[test]
    fn near_plane_clip_makes_a_quadrilateral_with_interpolated_attributes() {
        // One vertex in front of the near plane (z < -w).
        let v = [
            vertex([-0.5, -0.5, 0.0, 1.0], 0.0),
            vertex([0.5, -0.5, 0.0, 1.0], 0.0),
            vertex([0.0, 0.5, -3.0, 1.0], 1.0),
        ];
        let mask = code(&v[0]) | code(&v[1]) | code(&v[2]);
        assert_eq!(mask, 16);
        let mut polygon = ClippedPolygon::default();
        assert!(polygon.clip_triangle(&v, [true; 3], mask, &viewport(), &NO_PLANES));
        assert_eq!(polygon.len(), 4);
        // Inside vertices come through untouched, in order.
        assert_eq!(*polygon.vertex(0), v[0]);
        assert_eq!(*polygon.vertex(1), v[1]);
        // The new vertices lie on z = -w, a third of the way along the edges to v2.
        for i in 2..4 {
            let p = polygon.vertex(i);
            assert_eq!(p.clip[2], -p.clip[3]);
            assert!((p.window.color[0][0] - 1.0 / 3.0).abs() < 1e-6, "{p:?}");
            assert!((p.clip[1] - (-0.5 + 1.0 / 3.0)).abs() < 1e-6);
            assert!(p.window.z.abs() < 1e-6, "on the near plane z_window = 0");
        }
        // Leaving vertex (index 2) has no vertex edge; the entering one keeps v2's.
        assert!(!polygon.vertex(2).vertex_edge);
        assert!(polygon.vertex(3).vertex_edge);
        assert_eq!(
            (0..4).map(|i| polygon.edge(i)).collect::<Vec<_>>(),
            vec![true; 4]
        );
    }

    #[test]
    fn vertex_behind_the_eye_is_clipped_to_a_finite_polygon() {
        let v = [
            vertex([-0.5, -0.5, 0.5, 1.0], 0.0),
            vertex([0.5, -0.5, 0.5, 1.0], 0.5),
            vertex([0.0, 2.0, 3.0, -1.0], 1.0),
        ];
        let mask = code(&v[0]) | code(&v[1]) | code(&v[2]);
        let mut polygon = ClippedPolygon::default();
        assert!(polygon.clip_triangle(&v, [true; 3], mask, &viewport(), &NO_PLANES));
        assert!(polygon.len() >= 3);
        for i in 0..polygon.len() {
            let p = polygon.vertex(i);
            assert_eq!(outcode(p.clip) & !mask, 0);
            assert!(p.clip[3] > 0.0, "{p:?}");
            let w = &p.window;
            assert!(w.x.is_finite() && w.y.is_finite() && w.z.is_finite() && w.inv_w.is_finite());
            assert!(
                (-1e-3..=100.001).contains(&w.x) && (-1e-3..=100.001).contains(&w.y),
                "{w:?}"
            );
            assert!((-1e-6..=1.000_001).contains(&w.z));
        }
    }

    #[test]
    fn zero_w_vertex_is_clipped_away() {
        let v = [
            vertex([-0.5, -0.5, 0.0, 1.0], 0.0),
            vertex([0.5, -0.5, 0.0, 1.0], 0.0),
            vertex([0.0, 1.0, 0.0, 0.0], 1.0),
        ];
        let mask = code(&v[0]) | code(&v[1]) | code(&v[2]);
        assert_ne!(mask, 0);
        let mut polygon = ClippedPolygon::default();
        assert!(polygon.clip_triangle(&v, [true; 3], mask, &viewport(), &NO_PLANES));
        for i in 0..polygon.len() {
            assert!(polygon.vertex(i).clip[3] > 0.0);
            assert!(polygon.vertex(i).window.y.is_finite());
        }
    }

    #[test]
    fn nan_and_infinity_drop_the_primitive() {
        let v = [
            vertex([f32::NAN, 0.0, 0.0, 1.0], 0.0),
            vertex([0.5, -0.5, 0.0, 1.0], 0.0),
            vertex([0.0, 0.5, 0.0, 1.0], 1.0),
        ];
        let mut polygon = ClippedPolygon::default();
        assert!(!polygon.clip_triangle(&v, [true; 3], code(&v[0]), &viewport(), &NO_PLANES));
        let v = [vertex([f32::INFINITY, 0.0, 0.0, 1.0], 0.0), v[1], v[2]];
        assert!(!polygon.clip_triangle(&v, [true; 3], code(&v[0]), &viewport(), &NO_PLANES));
        assert!(clip_line(&v[0], &v[1], [code(&v[0]), 0], &viewport(), &NO_PLANES).is_none());
    }

    #[test]
    fn enormous_coordinates_stay_finite() {
        let v = [
            vertex([-1e30, -1e30, 0.0, 1.0], 0.0),
            vertex([1e30, -1e30, 0.0, 1.0], 0.5),
            vertex([0.0, 1e30, 0.0, 1.0], 1.0),
        ];
        let mask = code(&v[0]) | code(&v[1]) | code(&v[2]);
        let mut polygon = ClippedPolygon::default();
        assert!(polygon.clip_triangle(&v, [true; 3], mask, &viewport(), &NO_PLANES));
        assert!(polygon.len() >= 3);
        for i in 0..polygon.len() {
            let p = polygon.vertex(i);
            assert!(p.clip.iter().all(|c| c.is_finite()), "{p:?}");
            assert!(p.window.x.is_finite() && p.window.y.is_finite());
            assert!(p.window.color[0].iter().all(|c| (0.0..=1.0).contains(c)));
        }
        let line = clip_line(
            &v[0],
            &v[1],
            [code(&v[0]), code(&v[1])],
            &viewport(),
            &NO_PLANES,
        );
        assert!(line.is_none(), "the bottom edge lies far outside");
        // A segment through the view from 1e30 either way: Mesa's parameters round to
        // t0 + t1 = 1 and it is discarded; whatever comes out must be finite.
        let a = vertex([-1e30, 0.0, 0.0, 1.0], 0.0);
        let b = vertex([1e30, 0.0, 0.0, 1.0], 1.0);
        if let Some([s, e]) = clip_line(&a, &b, [code(&a), code(&b)], &viewport(), &NO_PLANES) {
            assert!(s.x.is_finite() && e.x.is_finite());
        }
        let a = vertex([-1e6, 0.0, 0.0, 1.0], 0.0);
        let b = vertex([1e6, 0.0, 0.0, 1.0], 1.0);
        let [s, e] = clip_line(&a, &b, [code(&a), code(&b)], &viewport(), &NO_PLANES)
            .expect("crosses the view");
        assert!(
            (s.x - 0.0).abs() < 1e-3 && (e.x - 100.0).abs() < 1e-3,
            "{s:?} {e:?}"
        );
    }

    #[test]
    fn fully_outside_on_one_side_is_rejected_by_the_caller_and_yields_nothing_here() {
        let v = [
            vertex([2.0, 0.0, 0.0, 1.0], 0.0),
            vertex([3.0, 0.0, 0.0, 1.0], 0.0),
            vertex([2.5, 0.5, 0.0, 1.0], 0.0),
        ];
        assert_ne!(code(&v[0]) & code(&v[1]) & code(&v[2]), 0);
        let mut polygon = ClippedPolygon::default();
        assert!(!polygon.clip_triangle(&v, [true; 3], 1, &viewport(), &NO_PLANES));
    }

    #[test]
    fn line_clip_interpolates_from_the_outside_end() {
        let a = vertex([-3.0, 0.0, 0.0, 1.0], 0.0);
        let b = vertex([1.0, 0.0, 0.0, 1.0], 1.0);
        let [s, e] = clip_line(&a, &b, [code(&a), code(&b)], &viewport(), &NO_PLANES).unwrap();
        assert_eq!(e, b.window, "the inside end keeps its exact values");
        assert_eq!(s.x, 0.0);
        assert_eq!(s.color[0][0], 0.5);
        // Both ends outside the same plane: nothing left.
        let c = vertex([-2.0, 0.5, 0.0, 1.0], 0.0);
        assert!(clip_line(&a, &c, [code(&a), code(&c)], &viewport(), &NO_PLANES).is_none());
    }
}
