//! Several contexts rendering different scenes on several threads at once must give exactly
//! the images each gives alone (contexts share no mutable state; the current context and
//! the vertex-stage scratch are per thread).

use fixedgl::enums::*;
use fixedgl::ffi::osmesa::{
    OSMESA_RGBA, OSMesaCreateContextExt, OSMesaDestroyContext, OSMesaMakeCurrent,
};
use fixedgl::ffi::{gl, lighting, vertex};

const W: usize = 96;
const H: usize = 80;

fn lit_sphere() {
    gl::glEnable(GL_LIGHTING);
    gl::glEnable(GL_LIGHT0);
    gl::glEnable(GL_DEPTH_TEST);
    let position = [0.4f32, 0.6, 1.0, 0.0];
    let specular = [1.0f32, 0.9, 0.8, 1.0];
    // SAFETY: four floats each.
    unsafe {
        lighting::glLightfv(GL_LIGHT0, GL_POSITION, position.as_ptr());
        lighting::glMaterialfv(GL_FRONT, GL_SPECULAR, specular.as_ptr());
    }
    lighting::glMaterialf(GL_FRONT, GL_SHININESS, 40.0);
    let (rings, slices) = (24, 32);
    for i in 0..rings {
        gl::glBegin(GL_QUAD_STRIP);
        for j in 0..=slices {
            for k in [i + 1, i] {
                let t = core::f32::consts::PI * k as f32 / rings as f32;
                let p = 2.0 * core::f32::consts::PI * j as f32 / slices as f32;
                let n = [t.sin() * p.cos(), t.cos(), t.sin() * p.sin()];
                vertex::glNormal3f(n[0], n[1], n[2]);
                vertex::glVertex3f(0.8 * n[0], 0.8 * n[1], 0.8 * n[2]);
            }
        }
        gl::glEnd();
    }
}

fn smooth_fan() {
    gl::glShadeModel(GL_SMOOTH);
    gl::glBegin(GL_TRIANGLE_FAN);
    vertex::glColor3f(1.0, 1.0, 1.0);
    vertex::glVertex2f(0.0, 0.0);
    for i in 0..=40 {
        let a = i as f32 * core::f32::consts::TAU / 40.0;
        vertex::glColor3f(a.sin().abs(), a.cos().abs(), 0.5);
        vertex::glVertex2f(0.95 * a.cos(), 0.9 * a.sin());
    }
    gl::glEnd();
}

fn perspective_quads() {
    gl::glMatrixMode(GL_PROJECTION);
    gl::glFrustum(-0.2, 0.2, -0.2, 0.2, 0.3, 20.0);
    gl::glMatrixMode(GL_MODELVIEW);
    gl::glEnable(GL_DEPTH_TEST);
    for q in 0..12 {
        let z = -1.0 - q as f32 * 0.7;
        vertex::glColor3f(q as f32 / 12.0, 0.3, 1.0 - q as f32 / 12.0);
        gl::glBegin(GL_QUADS);
        vertex::glVertex3f(-1.0 + 0.1 * q as f32, -1.0, z);
        vertex::glVertex3f(1.0, -0.8, z - 0.5);
        vertex::glVertex3f(0.9, 1.0, z);
        vertex::glVertex3f(-1.0, 0.7 + 0.02 * q as f32, z + 0.4);
        gl::glEnd();
    }
}

fn lines_and_points() {
    gl::glLineWidth(2.0);
    gl::glBegin(GL_LINES);
    for i in 0..30 {
        let f = i as f32 / 30.0;
        vertex::glColor3f(f, 1.0 - f, 0.5);
        vertex::glVertex2f(-1.0 + 2.0 * f, -1.0);
        vertex::glVertex2f(1.0 - 2.0 * f, 1.0);
    }
    gl::glEnd();
    gl::glPointSize(3.0);
    gl::glBegin(GL_POINTS);
    for i in 0..50 {
        let f = i as f32 / 50.0;
        vertex::glColor3f(1.0, f, 0.0);
        vertex::glVertex2f(-0.9 + 1.8 * f, (f * 17.0).sin() * 0.8);
    }
    gl::glEnd();
}

const SCENES: [fn(); 4] = [lit_sphere, smooth_fan, perspective_quads, lines_and_points];

/// Render scene `index` on a fresh context current on this thread, `frames` times.
fn render(index: usize, frames: usize) -> Vec<u8> {
    let mut buffer = vec![0u8; W * H * 4];
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, core::ptr::null_mut());
    assert!(!ctx.is_null());
    // SAFETY: the buffer holds W x H RGBA pixels and outlives the context's use of it.
    let ok = unsafe {
        OSMesaMakeCurrent(
            ctx,
            buffer.as_mut_ptr().cast(),
            GL_UNSIGNED_BYTE,
            W as i32,
            H as i32,
        )
    };
    assert_eq!(ok, GL_TRUE);
    for _ in 0..frames {
        gl::glMatrixMode(GL_PROJECTION);
        gl::glLoadIdentity();
        gl::glMatrixMode(GL_MODELVIEW);
        gl::glLoadIdentity();
        gl::glDisable(GL_LIGHTING);
        gl::glDisable(GL_DEPTH_TEST);
        gl::glClearColor(0.1, 0.1, 0.2, 1.0);
        gl::glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        SCENES[index]();
        gl::glFinish();
    }
    assert_eq!(gl::glGetError(), GL_NO_ERROR);
    // SAFETY: ctx is live and current here; destroying it unbinds it.
    unsafe { OSMesaDestroyContext(ctx) };
    buffer
}

#[test]
fn concurrent_contexts_render_what_they_render_alone() {
    let alone: Vec<Vec<u8>> = (0..SCENES.len()).map(|i| render(i, 1)).collect();
    for (i, image) in alone.iter().enumerate() {
        assert!(
            image.chunks(4).any(|p| p != &image[..4]),
            "scene {i} drew nothing"
        );
    }
    // Two threads per scene, each drawing its scene several times, all at once.
    let handles: Vec<_> = (0..SCENES.len() * 2)
        .map(|t| std::thread::spawn(move || (t % SCENES.len(), render(t % SCENES.len(), 6))))
        .collect();
    for handle in handles {
        let (scene, image) = handle.join().expect("render thread panicked");
        assert!(
            image == alone[scene],
            "scene {scene} differs when rendered concurrently"
        );
    }
}
