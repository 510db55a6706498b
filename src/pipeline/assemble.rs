//! Primitive assembly: the ten glBegin modes split into points, lines and triangles, in the
//! vertex order Mesa 22.3 hands them to llvmpipe. There are two orders, because Mesa has two
//! routes: llvmpipe's own setup splits batches the draw module passes straight through
//! (nothing clipped, polygons filled), and the draw module's pipeline decomposes the rest with
//! edge flags for polygon modes. In both, a triangle's provoking vertex is its last one and a
//! line's is its second, so flat shading needs no separate index.

use super::Primitive;

/// Edge flag bits of an assembled triangle [v0, v1, v2]: which edges belong to the original
/// primitive (interior diagonals of quads and polygons do not).
pub(crate) const EDGE_01: u8 = 1;
pub(crate) const EDGE_12: u8 = 2;
pub(crate) const EDGE_20: u8 = 4;
pub(crate) const EDGE_ALL: u8 = EDGE_01 | EDGE_12 | EDGE_20;

/// Receives assembled primitives as indices into the batch. Implemented by the primitive stage
/// (and by test recorders); generic, so the hot path has no dynamic dispatch.
pub(crate) trait AssemblySink {
    fn point(&mut self, v: u32);
    fn line(&mut self, v: [u32; 2]);
    fn triangle(&mut self, v: [u32; 3], edges: u8);
}

/// Points and lines come out the same way on both routes.
fn assemble_points_and_lines<S: AssemblySink>(primitive: Primitive, count: u32, sink: &mut S) {
    match primitive {
        Primitive::Points => (0..count).for_each(|i| sink.point(i)),
        Primitive::Lines => (0..count / 2).for_each(|i| sink.line([2 * i, 2 * i + 1])),
        Primitive::LineStrip | Primitive::LineLoop => {
            if count < 2 {
                return;
            }
            (1..count).for_each(|i| sink.line([i - 1, i]));
            if primitive == Primitive::LineLoop {
                // The closing segment's provoking vertex is v0, its second vertex.
                sink.line([count - 1, 0]);
            }
        }
        _ => {}
    }
}

/// llvmpipe's setup order for a batch the draw module passes through (`lp_setup_vbuf.c`
/// draw_arrays, last-vertex convention). Smooth quads split along v0–v2; flat ones as
/// (v0,v1,v3),(v1,v2,v3) so v3 provokes both halves.
pub(crate) fn assemble_direct<S: AssemblySink>(
    primitive: Primitive,
    count: usize,
    flat: bool,
    sink: &mut S,
) {
    let n = count as u32;
    match primitive {
        Primitive::Points | Primitive::Lines | Primitive::LineStrip | Primitive::LineLoop => {
            assemble_points_and_lines(primitive, n, sink)
        }
        Primitive::Triangles => {
            (0..n / 3).for_each(|i| sink.triangle([3 * i, 3 * i + 1, 3 * i + 2], EDGE_ALL))
        }
        Primitive::TriangleStrip => {
            for i in 2..n {
                // Odd triangles swap their first two vertices to keep the winding.
                let odd = i & 1;
                sink.triangle([i + odd - 2, i - odd - 1, i], EDGE_ALL);
            }
        }
        Primitive::TriangleFan => (2..n).for_each(|i| sink.triangle([0, i - 1, i], EDGE_ALL)),
        Primitive::Quads => {
            for q in 0..n / 4 {
                let v = 4 * q;
                if flat {
                    sink.triangle([v, v + 1, v + 3], EDGE_ALL);
                    sink.triangle([v + 1, v + 2, v + 3], EDGE_ALL);
                } else {
                    sink.triangle([v, v + 1, v + 2], EDGE_ALL);
                    sink.triangle([v, v + 2, v + 3], EDGE_ALL);
                }
            }
        }
        Primitive::QuadStrip => {
            // Quad k = (2k, 2k+1, 2k+3, 2k+2), split along v(2k)–v(2k+3).
            for i in (3..n).step_by(2) {
                sink.triangle([i - 3, i - 2, i], EDGE_ALL);
                sink.triangle([i - 1, i - 3, i], EDGE_ALL);
            }
        }
        Primitive::Polygon => (2..n).for_each(|i| sink.triangle([i - 1, i, 0], EDGE_ALL)),
    }
}

/// The draw module's decomposition (`draw_decompose_tmp.h`, last-vertex convention) used when
/// the batch runs through its pipeline: quads split along v1–v3, interior edges unflagged.
pub(crate) fn assemble_pipeline<S: AssemblySink>(primitive: Primitive, count: usize, sink: &mut S) {
    let n = count as u32;
    match primitive {
        Primitive::Points | Primitive::Lines | Primitive::LineStrip | Primitive::LineLoop => {
            assemble_points_and_lines(primitive, n, sink)
        }
        Primitive::Triangles => {
            (0..n / 3).for_each(|i| sink.triangle([3 * i, 3 * i + 1, 3 * i + 2], EDGE_ALL))
        }
        Primitive::TriangleStrip => {
            for i in 0..n.saturating_sub(2) {
                if i & 1 == 1 {
                    sink.triangle([i + 1, i, i + 2], EDGE_ALL);
                } else {
                    sink.triangle([i, i + 1, i + 2], EDGE_ALL);
                }
            }
        }
        Primitive::TriangleFan => (2..n).for_each(|i| sink.triangle([0, i - 1, i], EDGE_ALL)),
        Primitive::Quads => {
            for q in 0..n / 4 {
                let v = 4 * q;
                sink.triangle([v, v + 1, v + 3], EDGE_01 | EDGE_20);
                sink.triangle([v + 1, v + 2, v + 3], EDGE_01 | EDGE_12);
            }
        }
        Primitive::QuadStrip => {
            for k in 0..n.saturating_sub(2) / 2 {
                let v = 2 * k;
                sink.triangle([v + 2, v, v + 3], EDGE_01 | EDGE_20);
                sink.triangle([v, v + 1, v + 3], EDGE_01 | EDGE_12);
            }
        }
        Primitive::Polygon => {
            // Triangle (v[i-1], v[i], v0): its first edge is a polygon edge; v0–v1 belongs to
            // the first triangle and v(n-1)–v0 to the last.
            for i in 2..n {
                let mut edges = EDGE_01;
                if i == 2 {
                    edges |= EDGE_20;
                }
                if i == n - 1 {
                    edges |= EDGE_12;
                }
                sink.triangle([i - 1, i, 0], edges);
            }
        }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// What assembly produced, in order.
    #[derive(Clone, Debug, Default, PartialEq, Eq)]
    pub(crate) struct Recorder {
        pub points: Vec<u32>,
        pub lines: Vec<[u32; 2]>,
        pub triangles: Vec<([u32; 3], u8)>,
    }

    impl AssemblySink for Recorder {
        fn point(&mut self, v: u32) {
            self.points.push(v);
        }
        fn line(&mut self, v: [u32; 2]) {
            self.lines.push(v);
        }
        fn triangle(&mut self, v: [u32; 3], edges: u8) {
            self.triangles.push((v, edges));
        }
    }

    const ALL_MODES: [Primitive; 10] = [
        Primitive::Points,
        Primitive::Lines,
        Primitive::LineLoop,
        Primitive::LineStrip,
        Primitive::Triangles,
        Primitive::TriangleStrip,
        Primitive::TriangleFan,
        Primitive::Quads,
        Primitive::QuadStrip,
        Primitive::Polygon,
    ];

    fn direct(primitive: Primitive, count: usize, flat: bool) -> Recorder {
        let mut recorder = Recorder::default();
        assemble_direct(primitive, count, flat, &mut recorder);
        recorder
    }

    fn pipeline(primitive: Primitive, count: usize) -> Recorder {
        let mut recorder = Recorder::default();
        assemble_pipeline(primitive, count, &mut recorder);
        recorder
    }

    fn triangle_list(recorder: &Recorder) -> Vec<[u32; 3]> {
        recorder.triangles.iter().map(|t| t.0).collect()
    }

    /// Expected (points, lines, triangles) for `count` vertices.
    fn expected_counts(primitive: Primitive, count: usize) -> (usize, usize, usize) {
        let n = count;
        match primitive {
            Primitive::Points => (n, 0, 0),
            Primitive::Lines => (0, n / 2, 0),
            Primitive::LineStrip => (0, n.saturating_sub(1), 0),
            Primitive::LineLoop => (0, if n >= 2 { n } else { 0 }, 0),
            Primitive::Triangles => (0, 0, n / 3),
            Primitive::TriangleStrip | Primitive::TriangleFan | Primitive::Polygon => {
                (0, 0, n.saturating_sub(2))
            }
            Primitive::Quads => (0, 0, 2 * (n / 4)),
            Primitive::QuadStrip => (0, 0, 2 * (n.saturating_sub(2) / 2)),
        }
    }

    #[test]
    fn counts_of_all_ten_modes_including_incomplete_primitives() {
        for primitive in ALL_MODES {
            for count in 0..=11 {
                let want = expected_counts(primitive, count);
                for recorder in [
                    direct(primitive, count, false),
                    direct(primitive, count, true),
                    pipeline(primitive, count),
                ] {
                    let got = (
                        recorder.points.len(),
                        recorder.lines.len(),
                        recorder.triangles.len(),
                    );
                    assert_eq!(got, want, "{primitive:?} with {count} vertices");
                    let max = recorder
                        .triangles
                        .iter()
                        .flat_map(|t| t.0)
                        .chain(recorder.lines.iter().flatten().copied());
                    assert!(
                        max.chain(recorder.points.iter().copied())
                            .all(|i| (i as usize) < count)
                    );
                }
            }
        }
    }

    #[test]
    fn incomplete_tails_are_dropped() {
        assert_eq!(
            triangle_list(&direct(Primitive::Triangles, 5, false)),
            vec![[0, 1, 2]]
        );
        assert!(direct(Primitive::Quads, 3, false).triangles.is_empty());
        assert_eq!(direct(Primitive::Quads, 7, false).triangles.len(), 2);
        assert!(direct(Primitive::Polygon, 2, false).triangles.is_empty());
        assert!(pipeline(Primitive::TriangleStrip, 2).triangles.is_empty());
        assert!(direct(Primitive::QuadStrip, 3, false).triangles.is_empty());
        assert_eq!(direct(Primitive::QuadStrip, 5, false).triangles.len(), 2);
        assert_eq!(direct(Primitive::Lines, 3, false).lines, vec![[0, 1]]);
        assert!(direct(Primitive::LineStrip, 1, false).lines.is_empty());
        assert!(direct(Primitive::LineLoop, 1, false).lines.is_empty());
    }

    /// Twice the signed area of triangle `t` with vertex i at `positions[i]` (y up).
    fn winding(t: [u32; 3], positions: &[[f32; 2]]) -> f32 {
        let [a, b, c] = t.map(|i| positions[i as usize]);
        (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])
    }

    #[test]
    fn strips_keep_the_winding_of_the_first_triangle() {
        // A zig-zag strip, counter-clockwise.
        let positions: Vec<[f32; 2]> = (0..8)
            .map(|i| [(i / 2) as f32, 1.0 - (i % 2) as f32])
            .collect();
        for recorder in [
            direct(Primitive::TriangleStrip, 8, false),
            pipeline(Primitive::TriangleStrip, 8),
        ] {
            let windings: Vec<f32> = recorder
                .triangles
                .iter()
                .map(|t| winding(t.0, &positions))
                .collect();
            assert!(
                windings.iter().all(|w| w.signum() == windings[0].signum()),
                "{windings:?}"
            );
            // The provoking vertex (last) of triangle i is vertex i + 2.
            for (i, t) in recorder.triangles.iter().enumerate() {
                assert_eq!(t.0[2], i as u32 + 2);
            }
        }
        assert_eq!(
            triangle_list(&direct(Primitive::TriangleStrip, 5, false)),
            vec![[0, 1, 2], [2, 1, 3], [2, 3, 4]]
        );
        assert_eq!(
            triangle_list(&pipeline(Primitive::TriangleStrip, 5)),
            vec![[0, 1, 2], [2, 1, 3], [2, 3, 4]]
        );
    }

    #[test]
    fn fans_polygons_and_triangles_in_order() {
        assert_eq!(
            triangle_list(&direct(Primitive::TriangleFan, 5, false)),
            vec![[0, 1, 2], [0, 2, 3], [0, 3, 4]]
        );
        assert_eq!(
            triangle_list(&pipeline(Primitive::TriangleFan, 5)),
            vec![[0, 1, 2], [0, 2, 3], [0, 3, 4]]
        );
        // The polygon fans from v0 with v0 last, so v0 provokes every triangle.
        let polygon = [[1, 2, 0], [2, 3, 0], [3, 4, 0]];
        assert_eq!(
            triangle_list(&direct(Primitive::Polygon, 5, false)),
            polygon
        );
        assert_eq!(triangle_list(&direct(Primitive::Polygon, 5, true)), polygon);
        assert_eq!(triangle_list(&pipeline(Primitive::Polygon, 5)), polygon);
        assert_eq!(
            triangle_list(&direct(Primitive::Triangles, 6, false)),
            vec![[0, 1, 2], [3, 4, 5]]
        );
    }

    #[test]
    fn quads_use_llvmpipe_diagonals() {
        // Smooth, passed through: fan from v0 (diagonal v0–v2); v3 still last in the second half.
        assert_eq!(
            triangle_list(&direct(Primitive::Quads, 8, false)),
            vec![[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]]
        );
        // Flat: v3 provokes both halves.
        assert_eq!(
            triangle_list(&direct(Primitive::Quads, 4, true)),
            vec![[0, 1, 3], [1, 2, 3]]
        );
        // Draw pipeline: v1–v3 with v3 last, outer edges flagged.
        assert_eq!(
            pipeline(Primitive::Quads, 4).triangles,
            vec![
                ([0, 1, 3], EDGE_01 | EDGE_20),
                ([1, 2, 3], EDGE_01 | EDGE_12)
            ]
        );
    }

    #[test]
    fn quad_strips_split_along_v2k_v2k3_with_the_last_vertex_provoking() {
        let expected = vec![[0, 1, 3], [2, 0, 3], [2, 3, 5], [4, 2, 5]];
        assert_eq!(
            triangle_list(&direct(Primitive::QuadStrip, 6, false)),
            expected
        );
        assert_eq!(
            triangle_list(&direct(Primitive::QuadStrip, 6, true)),
            expected
        );
        assert_eq!(
            pipeline(Primitive::QuadStrip, 6).triangles,
            vec![
                ([2, 0, 3], EDGE_01 | EDGE_20),
                ([0, 1, 3], EDGE_01 | EDGE_12),
                ([4, 2, 5], EDGE_01 | EDGE_20),
                ([2, 3, 5], EDGE_01 | EDGE_12),
            ]
        );
        // Quad k = (v2k, v2k+1, v2k+3, v2k+2): both halves wind the same way.
        let positions: Vec<[f32; 2]> = (0..6).map(|i| [(i / 2) as f32, (i % 2) as f32]).collect();
        let windings: Vec<f32> = expected.iter().map(|&t| winding(t, &positions)).collect();
        assert!(
            windings.iter().all(|w| w.signum() == windings[0].signum()),
            "{windings:?}"
        );
    }

    #[test]
    fn polygon_edge_flags_mark_only_the_outline() {
        let recorder = pipeline(Primitive::Polygon, 5);
        assert_eq!(
            recorder.triangles,
            vec![
                ([1, 2, 0], EDGE_01 | EDGE_20),
                ([2, 3, 0], EDGE_01),
                ([3, 4, 0], EDGE_01 | EDGE_12)
            ]
        );
        assert_eq!(
            pipeline(Primitive::Polygon, 3).triangles,
            vec![([1, 2, 0], EDGE_ALL)]
        );
    }

    #[test]
    fn lines_provoke_with_their_second_vertex_and_loops_close_on_v0() {
        assert_eq!(
            direct(Primitive::Lines, 4, false).lines,
            vec![[0, 1], [2, 3]]
        );
        assert_eq!(
            direct(Primitive::LineStrip, 3, false).lines,
            vec![[0, 1], [1, 2]]
        );
        assert_eq!(
            pipeline(Primitive::LineLoop, 3).lines,
            vec![[0, 1], [1, 2], [2, 0]]
        );
        assert_eq!(direct(Primitive::Points, 3, false).points, vec![0, 1, 2]);
    }
}
