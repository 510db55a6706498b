//! The GL state machine through the safe Rust API (no C layer): defaults, errors that leave
//! the state unchanged, the first-error rule, begin/end rules, and a draw reaching the
//! framebuffer.

use fixedgl::Context;
use fixedgl::context::GlError;
use fixedgl::enums::*;

fn context() -> Context {
    Context::new(16, 16, 24, 8)
}

fn get(ctx: &Context, pname: u32) -> Vec<f64> {
    ctx.get(pname).expect("valid pname").to_doubles()
}

#[test]
fn defaults_are_the_specs() {
    let ctx = context();
    assert_eq!(get(&ctx, GL_VIEWPORT), [0.0, 0.0, 16.0, 16.0]);
    assert_eq!(get(&ctx, GL_DEPTH_RANGE), [0.0, 1.0]);
    assert_eq!(get(&ctx, GL_DEPTH_FUNC), [GL_LESS as f64]);
    assert_eq!(get(&ctx, GL_CURRENT_COLOR), [1.0; 4]);
    assert_eq!(get(&ctx, GL_CURRENT_NORMAL), [0.0, 0.0, 1.0]);
    assert_eq!(get(&ctx, GL_SHADE_MODEL), [GL_SMOOTH as f64]);
    assert_eq!(get(&ctx, GL_FRONT_FACE), [GL_CCW as f64]);
    assert_eq!(get(&ctx, GL_CULL_FACE_MODE), [GL_BACK as f64]);
    assert_eq!(get(&ctx, GL_POLYGON_MODE), [GL_FILL as f64, GL_FILL as f64]);
    assert_eq!(get(&ctx, GL_SUBPIXEL_BITS), [8.0]);
    assert_eq!(get(&ctx, GL_DEPTH_BITS), [24.0]);
    assert_eq!(get(&ctx, GL_STENCIL_BITS), [8.0]);
    assert_eq!(get(&ctx, GL_MAX_MODELVIEW_STACK_DEPTH), [32.0]);
    assert_eq!(get(&ctx, GL_MAX_LIGHTS), [8.0]);
    assert!(
        ctx.is_enabled(GL_DITHER).unwrap(),
        "GL_DITHER starts enabled"
    );
    for cap in [
        GL_DEPTH_TEST,
        GL_CULL_FACE,
        GL_LIGHTING,
        GL_SCISSOR_TEST,
        GL_BLEND,
        GL_NORMALIZE,
    ] {
        assert!(!ctx.is_enabled(cap).unwrap(), "0x{cap:04X} starts disabled");
    }
}

#[test]
fn errors_leave_the_state_unchanged_and_the_first_one_is_kept() {
    let mut ctx = context();
    let r = ctx.depth_func(0x1234);
    assert_eq!(r, Err(GlError::InvalidEnum));
    ctx.record(r);
    let r = ctx.line_width(-1.0);
    assert_eq!(r, Err(GlError::InvalidValue));
    ctx.record(r);
    assert_eq!(get(&ctx, GL_DEPTH_FUNC), [GL_LESS as f64]);
    assert_eq!(get(&ctx, GL_LINE_WIDTH), [1.0]);
    assert_eq!(
        ctx.take_error(),
        Some(GlError::InvalidEnum),
        "the first error is kept"
    );
    assert_eq!(ctx.take_error(), None, "reading it clears it");
    assert_eq!(ctx.pop_matrix(), Err(GlError::StackUnderflow));
    assert_eq!(ctx.viewport(0, 0, -1, 1), Err(GlError::InvalidValue));
    assert_eq!(get(&ctx, GL_VIEWPORT), [0.0, 0.0, 16.0, 16.0]);
    // Huge viewports are clamped to GL_MAX_VIEWPORT_DIMS.
    ctx.viewport(0, 0, 1 << 30, 1 << 30).unwrap();
    assert_eq!(get(&ctx, GL_VIEWPORT), [0.0, 0.0, 16384.0, 16384.0]);
}

#[test]
fn only_attribute_calls_are_allowed_inside_begin_end() {
    let mut ctx = context();
    ctx.begin(GL_TRIANGLES).unwrap();
    assert_eq!(
        ctx.set_enabled(GL_DEPTH_TEST, true),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        ctx.matrix_mode(GL_PROJECTION),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(ctx.begin(GL_POINTS), Err(GlError::InvalidOperation));
    assert_eq!(
        ctx.get(GL_VIEWPORT).map(|_| ()),
        Err(GlError::InvalidOperation)
    );
    ctx.color([0.5, 0.25, 0.0, 1.0]);
    ctx.vertex(0.0, 0.0, 0.0, 1.0);
    ctx.end().unwrap();
    assert_eq!(
        ctx.end(),
        Err(GlError::InvalidOperation),
        "glEnd without glBegin"
    );
    assert!(!ctx.is_enabled(GL_DEPTH_TEST).unwrap());
    assert_eq!(get(&ctx, GL_MATRIX_MODE), [GL_MODELVIEW as f64]);
    assert_eq!(get(&ctx, GL_CURRENT_COLOR), [0.5, 0.25, 0.0, 1.0]);
}

#[test]
fn a_drawn_triangle_reaches_the_framebuffer_with_the_rounding_rule() {
    let mut ctx = context();
    ctx.clear_color(0.5 / 255.0, 2.5 / 255.0, 1.0, 0.0).unwrap();
    ctx.clear(GL_COLOR_BUFFER_BIT).unwrap();
    // Round half to even of the float product: 0.5 -> 0, 2.5 -> 2.
    assert_eq!(ctx.framebuffer.pixels().color[0], [0, 2, 255, 0]);
    ctx.begin(GL_TRIANGLES).unwrap();
    ctx.color([1.0, 0.0, 0.0, 1.0]);
    ctx.vertex(-1.0, -1.0, 0.0, 1.0);
    ctx.vertex(3.0, -1.0, 0.0, 1.0);
    ctx.vertex(-1.0, 3.0, 0.0, 1.0);
    ctx.end().unwrap();
    ctx.finish().unwrap();
    ctx.flush_vertices();
    assert!(
        ctx.framebuffer
            .pixels()
            .color
            .iter()
            .all(|&p| p == [255, 0, 0, 255]),
        "the triangle covers the buffer"
    );
}
