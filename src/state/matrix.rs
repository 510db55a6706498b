//! The matrix stacks (modelview, projection, texture, colour) and the matrix arithmetic of
//! glLoad/Mult/Translate/Rotate/Scale/Frustum/Ortho, in f32 as Mesa does it.

use glam::{Mat4, Vec3};

/// Stack depths as Mesa 22.3 reports them (GL_MAX_*_STACK_DEPTH).
pub const MAX_MODELVIEW_STACK_DEPTH: usize = 32;
pub const MAX_PROJECTION_STACK_DEPTH: usize = 32;
pub const MAX_TEXTURE_STACK_DEPTH: usize = 10;
pub const MAX_COLOR_STACK_DEPTH: usize = 4;

/// Which stack glMatrixMode selects.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum MatrixMode {
    #[default]
    Modelview,
    Projection,
    Texture,
    Color,
}

/// One matrix stack; the last element is the current (top) matrix, never empty.
#[derive(Clone, Debug, PartialEq)]
pub struct MatrixStack {
    pub matrices: Vec<Mat4>,
    pub max_depth: usize,
}

impl MatrixStack {
    fn new(max_depth: usize) -> MatrixStack {
        let mut matrices = Vec::with_capacity(max_depth);
        matrices.push(Mat4::IDENTITY);
        MatrixStack {
            matrices,
            max_depth,
        }
    }

    pub fn top(&self) -> &Mat4 {
        self.matrices.last().expect("matrix stack is never empty")
    }

    pub fn top_mut(&mut self) -> &mut Mat4 {
        self.matrices
            .last_mut()
            .expect("matrix stack is never empty")
    }

    pub fn depth(&self) -> usize {
        self.matrices.len()
    }

    /// glPushMatrix; false on overflow (GL_STACK_OVERFLOW, nothing changes).
    pub fn push(&mut self) -> bool {
        if self.matrices.len() >= self.max_depth {
            return false;
        }
        let top = *self.top();
        self.matrices.push(top);
        true
    }

    /// glPopMatrix; false on underflow (GL_STACK_UNDERFLOW, nothing changes).
    pub fn pop(&mut self) -> bool {
        if self.matrices.len() <= 1 {
            return false;
        }
        self.matrices.pop();
        true
    }
}

/// All four stacks and the glMatrixMode selection.
#[derive(Clone, Debug, PartialEq)]
pub struct MatrixState {
    pub mode: MatrixMode,
    pub modelview: MatrixStack,
    pub projection: MatrixStack,
    pub texture: MatrixStack,
    pub color: MatrixStack,
}

impl Default for MatrixState {
    fn default() -> MatrixState {
        MatrixState {
            mode: MatrixMode::Modelview,
            modelview: MatrixStack::new(MAX_MODELVIEW_STACK_DEPTH),
            projection: MatrixStack::new(MAX_PROJECTION_STACK_DEPTH),
            texture: MatrixStack::new(MAX_TEXTURE_STACK_DEPTH),
            color: MatrixStack::new(MAX_COLOR_STACK_DEPTH),
        }
    }
}

impl MatrixState {
    /// The stack glMatrixMode selects.
    pub fn current_stack(&mut self) -> &mut MatrixStack {
        match self.mode {
            MatrixMode::Modelview => &mut self.modelview,
            MatrixMode::Projection => &mut self.projection,
            MatrixMode::Texture => &mut self.texture,
            MatrixMode::Color => &mut self.color,
        }
    }

    pub fn modelview(&self) -> &Mat4 {
        self.modelview.top()
    }

    pub fn projection(&self) -> &Mat4 {
        self.projection.top()
    }

    /// Multiply the current matrix on the right: M = M * m (glMultMatrix and friends).
    pub fn multiply(&mut self, m: &Mat4) {
        *self.current_stack().top_mut() *= *m;
    }

    pub fn load(&mut self, m: &Mat4) {
        *self.current_stack().top_mut() = *m;
    }
}

/// glTranslate's matrix.
pub fn translation(x: f32, y: f32, z: f32) -> Mat4 {
    Mat4::from_translation(Vec3::new(x, y, z))
}

/// glScale's matrix.
pub fn scaling(x: f32, y: f32, z: f32) -> Mat4 {
    Mat4::from_scale(Vec3::new(x, y, z))
}

/// glRotate's matrix: `angle_degrees` about (x, y, z), normalised first. A zero axis gives
/// the identity, as in Mesa.
pub fn rotation(angle_degrees: f32, x: f32, y: f32, z: f32) -> Mat4 {
    let radians = angle_degrees * (core::f32::consts::PI / 180.0);
    let (s, c) = (radians.sin(), radians.cos());
    let magnitude = (x * x + y * y + z * z).sqrt();
    if !magnitude.is_finite() || magnitude <= 1.0e-4 {
        return Mat4::IDENTITY;
    }
    let (x, y, z) = (x / magnitude, y / magnitude, z / magnitude);
    let one_c = 1.0 - c;
    let (xx, yy, zz) = (x * x, y * y, z * z);
    let (xy, yz, zx) = (x * y, y * z, z * x);
    let (xs, ys, zs) = (x * s, y * s, z * s);
    // Column-major: column j holds the image of basis vector j.
    Mat4::from_cols_array(&[
        one_c * xx + c,
        one_c * xy + zs,
        one_c * zx - ys,
        0.0,
        one_c * xy - zs,
        one_c * yy + c,
        one_c * yz + xs,
        0.0,
        one_c * zx + ys,
        one_c * yz - xs,
        one_c * zz + c,
        0.0,
        0.0,
        0.0,
        0.0,
        1.0,
    ])
}

/// glFrustum's matrix, computed in f32 from f32 arguments as Mesa does.
pub fn frustum(left: f32, right: f32, bottom: f32, top: f32, near: f32, far: f32) -> Mat4 {
    let x = (2.0 * near) / (right - left);
    let y = (2.0 * near) / (top - bottom);
    let a = (right + left) / (right - left);
    let b = (top + bottom) / (top - bottom);
    let c = -(far + near) / (far - near);
    let d = -(2.0 * far * near) / (far - near);
    Mat4::from_cols_array(&[
        x, 0.0, 0.0, 0.0, 0.0, y, 0.0, 0.0, a, b, c, -1.0, 0.0, 0.0, d, 0.0,
    ])
}

/// glOrtho's matrix, computed in f32 from f32 arguments as Mesa does.
pub fn ortho(left: f32, right: f32, bottom: f32, top: f32, near: f32, far: f32) -> Mat4 {
    let sx = 2.0 / (right - left);
    let sy = 2.0 / (top - bottom);
    let sz = -2.0 / (far - near);
    let tx = -(right + left) / (right - left);
    let ty = -(top + bottom) / (top - bottom);
    let tz = -(far + near) / (far - near);
    Mat4::from_cols_array(&[
        sx, 0.0, 0.0, 0.0, 0.0, sy, 0.0, 0.0, 0.0, 0.0, sz, 0.0, tx, ty, tz, 1.0,
    ])
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec4;

    fn close(a: &Mat4, b: &Mat4) -> bool {
        a.to_cols_array()
            .iter()
            .zip(b.to_cols_array().iter())
            .all(|(x, y)| (x - y).abs() < 1e-6)
    }

    #[test]
    fn stacks_start_with_identity_and_mesas_depths() {
        let m = MatrixState::default();
        assert_eq!(*m.modelview(), Mat4::IDENTITY);
        assert_eq!(m.modelview.max_depth, 32);
        assert_eq!(m.projection.max_depth, 32);
        assert_eq!(m.texture.max_depth, 10);
        assert_eq!(m.modelview.depth(), 1);
    }

    #[test]
    fn push_pop_overflow_and_underflow_leave_the_stack_unchanged() {
        let mut stack = MatrixStack::new(3);
        assert!(!stack.pop(), "popping the last matrix underflows");
        assert_eq!(stack.depth(), 1);
        *stack.top_mut() = translation(1.0, 2.0, 3.0);
        assert!(stack.push());
        assert!(stack.push());
        assert!(!stack.push(), "a fourth matrix overflows a depth-3 stack");
        assert_eq!(stack.depth(), 3);
        *stack.top_mut() = Mat4::IDENTITY;
        assert!(stack.pop());
        assert_eq!(
            *stack.top(),
            translation(1.0, 2.0, 3.0),
            "push copies the top"
        );
    }

    #[test]
    fn multiply_is_on_the_right() {
        let mut m = MatrixState::default();
        m.multiply(&translation(1.0, 0.0, 0.0));
        m.multiply(&scaling(2.0, 2.0, 2.0));
        // Scale first, then translate: (1,0,0) -> (2,0,0) -> (3,0,0).
        let p = *m.modelview() * Vec4::new(1.0, 0.0, 0.0, 1.0);
        assert_eq!(p, Vec4::new(3.0, 0.0, 0.0, 1.0));
    }

    #[test]
    fn rotation_follows_the_right_hand_rule() {
        let r = rotation(90.0, 0.0, 0.0, 1.0);
        let p = r * Vec4::new(1.0, 0.0, 0.0, 1.0);
        assert!((p - Vec4::new(0.0, 1.0, 0.0, 1.0)).abs().max_element() < 1e-6);
        // The axis is normalised first.
        assert!(close(
            &rotation(30.0, 0.0, 0.0, 5.0),
            &rotation(30.0, 0.0, 0.0, 1.0)
        ));
        // A zero, tiny or NaN axis gives the identity.
        assert_eq!(rotation(45.0, 0.0, 0.0, 0.0), Mat4::IDENTITY);
        assert_eq!(rotation(45.0, 1e-6, 0.0, 0.0), Mat4::IDENTITY);
        assert_eq!(rotation(45.0, f32::NAN, 0.0, 1.0), Mat4::IDENTITY);
    }

    #[test]
    fn frustum_and_ortho_match_the_spec_formulas() {
        let f = frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
        // The near plane maps to z = -1, the far plane to z = +1 after the divide.
        let near = f * Vec4::new(0.0, 0.0, -1.0, 1.0);
        let far = f * Vec4::new(0.0, 0.0, -10.0, 1.0);
        assert!((near.z / near.w + 1.0).abs() < 1e-6);
        assert!((far.z / far.w - 1.0).abs() < 1e-5);
        assert_eq!(near.w, 1.0);
        let o = ortho(0.0, 4.0, 0.0, 2.0, -1.0, 1.0);
        let corner = o * Vec4::new(4.0, 2.0, -1.0, 1.0);
        assert_eq!(corner, Vec4::new(1.0, 1.0, 1.0, 1.0));
    }
}
