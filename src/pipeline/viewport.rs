//! The viewport transform: clip space to window space (memory orientation, row 0 = top), with
//! the scale and translate Mesa derives from glViewport/glDepthRange and the two ways Mesa
//! evaluates it (fused in the JIT for shaded vertices, plain C for vertices the clipper makes).

use crate::state::Viewport;

/// GL_MAX_VIEWPORT_DIMS in Mesa 22.3; glViewport clamps to it, and so do we, defensively.
pub(crate) const MAX_VIEWPORT_DIMENSION: i32 = 16384;

/// Per-draw viewport constants: window = ndc * scale + translate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ViewportTransform {
    pub scale: [f32; 3],
    pub translate: [f32; 3],
}

/// Window position of one vertex: x, y (memory orientation), z, and 1/w_clip.
pub(crate) type WindowPosition = [f32; 4];

impl ViewportTransform {
    /// The constants for `viewport` (GL window coordinates, y up) on a buffer `fb_height` rows
    /// tall, computed in the precision Mesa uses (viewport.c, then the state tracker's y flip
    /// for a y-down window-system buffer).
    pub(crate) fn new(
        viewport: &Viewport,
        depth_range: [f64; 2],
        fb_height: usize,
    ) -> ViewportTransform {
        let width = viewport.width.clamp(0, MAX_VIEWPORT_DIMENSION) as f32;
        let height = viewport.height.clamp(0, MAX_VIEWPORT_DIMENSION) as f32;
        let half_width = 0.5 * width;
        let half_height = 0.5 * height;
        let x = viewport.x as f32;
        let y = viewport.y as f32;
        let near = depth_range[0].clamp(0.0, 1.0);
        let far = depth_range[1].clamp(0.0, 1.0);
        // Depth constants are formed in double and stored as float, as Mesa does.
        let depth_scale = (0.5 * (far - near)) as f32;
        let depth_translate = (0.5 * (near + far)) as f32;
        ViewportTransform {
            scale: [half_width, -half_height, depth_scale],
            translate: [
                half_width + x,
                fb_height as f32 - (half_height + y),
                depth_translate,
            ],
        }
    }

    /// The draw module's JIT path for vertices straight out of the vertex stage: reciprocal by
    /// IEEE division, a multiply for the divide, then a fused multiply-add (llvm.fmuladd on an
    /// FMA CPU).
    #[inline(always)]
    pub(crate) fn window_fused(&self, clip: [f32; 4]) -> WindowPosition {
        let inv_w = 1.0 / clip[3];
        [
            (clip[0] * inv_w).mul_add(self.scale[0], self.translate[0]),
            (clip[1] * inv_w).mul_add(self.scale[1], self.translate[1]),
            (clip[2] * inv_w).mul_add(self.scale[2], self.translate[2]),
            inv_w,
        ]
    }

    /// The clipper's C path for vertices it creates: the same formula with every operation
    /// rounded separately.
    #[inline]
    pub(crate) fn window_unfused(&self, clip: [f32; 4]) -> WindowPosition {
        let inv_w = 1.0 / clip[3];
        [
            clip[0] * inv_w * self.scale[0] + self.translate[0],
            clip[1] * inv_w * self.scale[1] + self.translate[1],
            clip[2] * inv_w * self.scale[2] + self.translate[2],
            inv_w,
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn viewport(x: i32, y: i32, width: i32, height: i32) -> Viewport {
        Viewport {
            x,
            y,
            width,
            height,
        }
    }

    #[test]
    fn constants_follow_mesa_for_a_full_buffer_viewport() {
        let transform = ViewportTransform::new(&viewport(0, 0, 64, 32), [0.0, 1.0], 32);
        assert_eq!(transform.scale, [32.0, -16.0, 0.5]);
        assert_eq!(transform.translate, [32.0, 16.0, 0.5]);
    }

    #[test]
    fn offset_viewport_is_flipped_into_memory_rows() {
        // GL rows [10, 30) of a 100-row buffer are memory rows [70, 90).
        let transform = ViewportTransform::new(&viewport(5, 10, 40, 20), [0.25, 0.75], 100);
        assert_eq!(transform.scale, [20.0, -10.0, 0.25]);
        assert_eq!(transform.translate, [25.0, 80.0, 0.5]);
        let top_left = transform.window_fused([-1.0, 1.0, -1.0, 1.0]);
        assert_eq!(top_left, [5.0, 70.0, 0.25, 1.0]);
        let bottom_right = transform.window_fused([1.0, -1.0, 1.0, 1.0]);
        assert_eq!(bottom_right, [45.0, 90.0, 0.75, 1.0]);
    }

    #[test]
    fn window_position_divides_by_w() {
        let transform = ViewportTransform::new(&viewport(0, 0, 100, 100), [0.0, 1.0], 100);
        let window = transform.window_fused([1.0, 1.0, 0.0, 2.0]);
        assert_eq!(window, [75.0, 25.0, 0.5, 0.5]);
        assert_eq!(transform.window_unfused([1.0, 1.0, 0.0, 2.0]), window);
    }

    #[test]
    fn fused_and_unfused_differ_only_in_rounding() {
        let transform = ViewportTransform::new(&viewport(0, 0, 333, 77), [0.0, 1.0], 77);
        let clip = [0.123_456_7, -0.765_432_1, 0.3, 1.7];
        let fused = transform.window_fused(clip);
        let unfused = transform.window_unfused(clip);
        for (a, b) in fused.iter().zip(unfused.iter()) {
            assert!((a - b).abs() <= 1e-4, "{fused:?} vs {unfused:?}");
        }
        let ndc_x = clip[0] * (1.0 / clip[3]);
        assert_eq!(fused[0], ndc_x.mul_add(166.5, 166.5));
    }

    #[test]
    fn huge_viewports_are_clamped() {
        let transform = ViewportTransform::new(&viewport(0, 0, i32::MAX, -5), [0.0, 1.0], 10);
        assert_eq!(transform.scale[0], 8192.0);
        assert_eq!(transform.scale[1], -0.0);
    }
}
