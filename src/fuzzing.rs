//! The fuzz decoder, shared by the cargo-fuzz target (`fuzz/fuzz_targets/gl_calls.rs`) and
//! the corpus replay test (`tests/fuzz_corpus.rs`), so both run exactly the same calls.
//!
//! [`run`] turns arbitrary bytes into a stream of GL calls with arbitrary arguments through
//! the C ABI (as a C program would make them) against a small context whose buffer is
//! fenced by guard bytes, and panics if a guard byte changed. Not a public API.

use crate::enums::*;
use crate::ffi::{gl, lighting, osmesa, vertex};
use crate::types::{GLenum, GLfloat, GLint};
use osmesa::OSMESA_RGBA;

const WIDTH: usize = 16;
const HEIGHT: usize = 12;
const GUARD: usize = 64;
const CANARY: u8 = 0xA5;
/// Calls decoded from one input, at most (keeps every input's run time bounded).
const MAX_CALLS: usize = 4096;

const FLOATS: [f32; 20] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    2.0,
    f32::NAN,
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::MAX,
    f32::MIN,
    f32::MIN_POSITIVE,
    1e-45,
    -1e-40,
    1e30,
    -1e7,
    1e7,
    90.0,
    180.0,
    128.0,
];

const INTS: [i32; 10] = [0, 1, -1, 2, 4, 8, 16, i32::MAX, i32::MIN, 100_000];

const ENUMS: [GLenum; 55] = [
    GL_POINTS,
    GL_LINES,
    GL_LINE_LOOP,
    GL_LINE_STRIP,
    GL_TRIANGLES,
    GL_TRIANGLE_STRIP,
    GL_TRIANGLE_FAN,
    GL_QUADS,
    GL_QUAD_STRIP,
    GL_POLYGON,
    GL_LIGHTING,
    GL_LIGHT0,
    GL_LIGHT7,
    GL_NORMALIZE,
    GL_RESCALE_NORMAL,
    GL_COLOR_MATERIAL,
    GL_DEPTH_TEST,
    GL_CULL_FACE,
    GL_SCISSOR_TEST,
    GL_FRONT,
    GL_BACK,
    GL_FRONT_AND_BACK,
    GL_AMBIENT,
    GL_DIFFUSE,
    GL_SPECULAR,
    GL_POSITION,
    GL_SPOT_DIRECTION,
    GL_SPOT_EXPONENT,
    GL_SPOT_CUTOFF,
    GL_CONSTANT_ATTENUATION,
    GL_LINEAR_ATTENUATION,
    GL_QUADRATIC_ATTENUATION,
    GL_EMISSION,
    GL_SHININESS,
    GL_AMBIENT_AND_DIFFUSE,
    GL_LIGHT_MODEL_AMBIENT,
    GL_LIGHT_MODEL_LOCAL_VIEWER,
    GL_LIGHT_MODEL_TWO_SIDE,
    GL_LIGHT_MODEL_COLOR_CONTROL,
    GL_SEPARATE_SPECULAR_COLOR,
    GL_MODELVIEW,
    GL_PROJECTION,
    GL_FLAT,
    GL_SMOOTH,
    GL_LINE,
    GL_FILL,
    GL_LEQUAL,
    GL_ALWAYS,
    GL_PHONG_WIN,
    GL_FIXEDGL_SPECULAR_MODEL,
    GL_FIXEDGL_TORRANCE_SPARROW,
    GL_FIXEDGL_FRESNEL_MODEL,
    GL_FIXEDGL_FRESNEL_EXACT,
    GL_FIXEDGL_ROUGHNESS,
    GL_FIXEDGL_FRESNEL_F0,
];

/// Reads arguments from the input; past its end every read gives zeros.
struct Bytes<'a> {
    data: &'a [u8],
    at: usize,
}

impl Bytes<'_> {
    fn done(&self) -> bool {
        self.at >= self.data.len()
    }

    fn u8(&mut self) -> u8 {
        let b = self.data.get(self.at).copied().unwrap_or(0);
        self.at += 1;
        b
    }

    fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
    }

    /// A table value for tags below 0xE0 (so short inputs reach the interesting values),
    /// otherwise four raw bytes.
    fn f32(&mut self) -> f32 {
        let tag = self.u8();
        if tag < 0xE0 {
            if tag < 0x80 {
                FLOATS[tag as usize % FLOATS.len()]
            } else {
                (tag as f32 - 176.0) / 32.0
            }
        } else {
            f32::from_bits(self.u32())
        }
    }

    fn i32(&mut self) -> i32 {
        let tag = self.u8();
        if tag < 0xE0 {
            if tag < 0x80 {
                INTS[tag as usize % INTS.len()]
            } else {
                tag as i32 - 176
            }
        } else {
            self.u32() as i32
        }
    }

    fn enum_(&mut self) -> GLenum {
        let tag = self.u8();
        if tag < 0xF0 {
            ENUMS[tag as usize % ENUMS.len()]
        } else {
            self.u32()
        }
    }

    fn f4(&mut self) -> [GLfloat; 4] {
        [self.f32(), self.f32(), self.f32(), self.f32()]
    }
}

/// Decode `data` into GL calls on a fresh context and run them. Panics if anything was
/// written outside the colour buffer or the read-back buffer.
pub fn run(data: &[u8]) {
    let mut storage = vec![CANARY; GUARD + WIDTH * HEIGHT * 4 + GUARD];
    let mut readback = [CANARY; 256];
    let ctx = osmesa::OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, core::ptr::null_mut());
    assert!(!ctx.is_null());
    // SAFETY: the buffer holds WIDTH x HEIGHT RGBA pixels and outlives the context's use.
    let ok = unsafe {
        osmesa::OSMesaMakeCurrent(
            ctx,
            storage[GUARD..].as_mut_ptr().cast(),
            GL_UNSIGNED_BYTE,
            WIDTH as GLint,
            HEIGHT as GLint,
        )
    };
    assert_eq!(ok, GL_TRUE);
    let mut b = Bytes { data, at: 0 };
    let mut calls = 0;
    while !b.done() && calls < MAX_CALLS {
        calls += 1;
        call(&mut b, &mut readback);
    }
    gl::glFinish();
    // SAFETY: ctx is live and current on this thread; destroying it unbinds it.
    unsafe { osmesa::OSMesaDestroyContext(ctx) };
    let fenced = |s: &[u8]| s.iter().all(|&x| x == CANARY);
    assert!(fenced(&storage[..GUARD]), "write before the colour buffer");
    assert!(
        fenced(&storage[GUARD + WIDTH * HEIGHT * 4..]),
        "write after the colour buffer"
    );
    assert!(
        fenced(&readback[64..]),
        "glReadPixels wrote past 4x4 pixels"
    );
}

fn call(b: &mut Bytes, readback: &mut [u8; 256]) {
    match b.u8() % 41 {
        0 => gl::glBegin(b.enum_()),
        1 => gl::glEnd(),
        2 => vertex::glVertex4f(b.f32(), b.f32(), b.f32(), b.f32()),
        3 => vertex::glVertex4f(b.f32(), b.f32(), b.f32(), 1.0),
        4 => vertex::glColor4f(b.f32(), b.f32(), b.f32(), b.f32()),
        5 => vertex::glNormal3f(b.f32(), b.f32(), b.f32()),
        6 => gl::glEnable(b.enum_()),
        7 => gl::glDisable(b.enum_()),
        8 => lighting::glLightf(GL_LIGHT0 + (b.u8() as u32 % 9), b.enum_(), b.f32()),
        9 => {
            let (light, pname, v) = (GL_LIGHT0 + (b.u8() as u32 % 9), b.enum_(), b.f4());
            // SAFETY: v holds four floats, the most any light parameter reads.
            unsafe { lighting::glLightfv(light, pname, v.as_ptr()) }
        }
        10 => lighting::glMaterialf(b.enum_(), b.enum_(), b.f32()),
        11 => {
            let (face, pname, v) = (b.enum_(), b.enum_(), b.f4());
            // SAFETY: as above.
            unsafe { lighting::glMaterialfv(face, pname, v.as_ptr()) }
        }
        12 => {
            let (pname, v) = (b.enum_(), b.f4());
            // SAFETY: as above.
            unsafe { lighting::glLightModelfv(pname, v.as_ptr()) }
        }
        13 => lighting::glLightModelf(b.enum_(), b.f32()),
        14 => lighting::glColorMaterial(b.enum_(), b.enum_()),
        15 => gl::glMatrixMode(b.enum_()),
        16 => gl::glLoadIdentity(),
        17 => gl::glRotatef(b.f32(), b.f32(), b.f32(), b.f32()),
        18 => gl::glScalef(b.f32(), b.f32(), b.f32()),
        19 => gl::glTranslatef(b.f32(), b.f32(), b.f32()),
        20 => {
            let m: [f32; 16] = core::array::from_fn(|_| b.f32());
            // SAFETY: m holds 16 floats.
            unsafe { gl::glLoadMatrixf(m.as_ptr()) }
        }
        21 => gl::glFrustum(
            b.f32() as f64,
            b.f32() as f64,
            b.f32() as f64,
            b.f32() as f64,
            b.f32() as f64,
            b.f32() as f64,
        ),
        22 => gl::glOrtho(
            b.f32() as f64,
            b.f32() as f64,
            b.f32() as f64,
            b.f32() as f64,
            b.f32() as f64,
            b.f32() as f64,
        ),
        23 => gl::glPushMatrix(),
        24 => gl::glPopMatrix(),
        25 => gl::glViewport(b.i32(), b.i32(), b.i32(), b.i32()),
        26 => gl::glScissor(b.i32(), b.i32(), b.i32(), b.i32()),
        27 => gl::glDepthRange(b.f32() as f64, b.f32() as f64),
        28 => gl::glClearColor(b.f32(), b.f32(), b.f32(), b.f32()),
        29 => gl::glClearDepth(b.f32() as f64),
        30 => gl::glClear(b.u32() & 0x4700),
        31 => gl::glPointSize(b.f32()),
        32 => gl::glLineWidth(b.f32()),
        33 => gl::glShadeModel(b.enum_()),
        34 => gl::glPolygonMode(b.enum_(), b.enum_()),
        35 => gl::glCullFace(b.enum_()),
        36 => gl::glDepthFunc(b.enum_()),
        37 => vertex::glRectf(b.f32(), b.f32(), b.f32(), b.f32()),
        38 => {
            let (x, y) = (b.i32(), b.i32());
            let (w, h) = (b.u8() as GLint % 5, b.u8() as GLint % 5);
            // SAFETY: at most 4x4 RGBA pixels (64 bytes) are read into a 256-byte buffer;
            // rows are tightly packed at the default pack alignment of 4.
            unsafe {
                gl::glReadPixels(
                    x,
                    y,
                    w,
                    h,
                    GL_RGBA,
                    GL_UNSIGNED_BYTE,
                    readback.as_mut_ptr().cast(),
                )
            }
        }
        // Integer light-model values: the specular and Fresnel model choices.
        39 => lighting::glLightModeli(b.enum_(), b.enum_() as GLint),
        _ => {
            gl::glFinish();
            let _ = gl::glGetError();
        }
    }
}
