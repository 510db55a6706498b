//! GL_PHONG_WIN (per-pixel lighting) and the GL_FIXEDGL_torrance_sparrow specular model:
//! unlit Phong is GL_SMOOTH byte for byte, Phong of constant lighting is Gouraud within one
//! step, per-pixel lighting equals the f64 reference evaluated at each pixel's interpolated
//! inputs, Torrance-Sparrow per vertex equals the f64 reference, the microfacet term is
//! stable, and the new enums validate, query, push/pop and compile into display lists.

use fixedgl::Context;
use fixedgl::enums::*;
use fixedgl::reference::lighting::{
    Face, Fresnel, Lighting, Material, SpecularModel, SurfacePoint, unorm8x4,
};
use fixedgl::state::lighting::FresnelModel;
use fixedgl::types::GLenum;
use glam::{DVec3, Mat4};

/// xorshift64*: small, deterministic.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn unit(&mut self) -> f32 {
        (self.next() >> 40) as f32 / (1u64 << 24) as f32
    }
    fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.unit()
    }
    fn direction(&mut self) -> [f32; 3] {
        loop {
            let v = [
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
            ];
            let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            if l > 0.1 && l <= 1.0 {
                return [v[0] / l, v[1] / l, v[2] / l];
            }
        }
    }
}

const SIZE: usize = 64;

fn context() -> Context {
    let mut ctx = Context::new(SIZE, SIZE, 24, 8);
    ctx.clear_color(0.1, 0.2, 0.3, 1.0).unwrap();
    ctx.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        .unwrap();
    ctx
}

/// A vertex with colour and normal, in immediate mode.
fn vertex(ctx: &mut Context, p: [f32; 3], normal: [f32; 3], color: [f32; 4]) {
    ctx.color(color);
    ctx.normal(normal);
    ctx.vertex(p[0], p[1], p[2], 1.0);
}

fn pixels(ctx: &mut Context) -> Vec<[u8; 4]> {
    ctx.finish().unwrap();
    ctx.framebuffer.color.clone()
}

/// Random triangles (some partly outside the view volume, so they are clipped) under a
/// perspective projection with the depth test on.
fn random_triangles(ctx: &mut Context, rng: &mut Rng, count: usize) {
    ctx.matrix_mode(GL_PROJECTION).unwrap();
    ctx.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
    ctx.matrix_mode(GL_MODELVIEW).unwrap();
    ctx.translate(0.0, 0.0, -3.0).unwrap();
    ctx.set_enabled(GL_DEPTH_TEST, true).unwrap();
    ctx.begin(GL_TRIANGLES).unwrap();
    for _ in 0..count * 3 {
        let p = [
            rng.range(-3.5, 3.5),
            rng.range(-3.5, 3.5),
            rng.range(-1.5, 1.5),
        ];
        let c = [rng.unit(), rng.unit(), rng.unit(), rng.unit()];
        vertex(ctx, p, rng.direction(), c);
    }
    ctx.end().unwrap();
}

#[test]
fn unlit_phong_is_smooth_byte_for_byte() {
    for seed in 1..6u64 {
        let mut smooth = context();
        random_triangles(&mut smooth, &mut Rng(seed), 40);
        let mut phong = context();
        phong.shade_model(GL_PHONG_WIN).unwrap();
        random_triangles(&mut phong, &mut Rng(seed), 40);
        let (a, b) = (pixels(&mut smooth), pixels(&mut phong));
        assert!(a.iter().filter(|p| **p != a[0]).count() > 500);
        assert!(
            a == b,
            "seed {seed}: unlit GL_PHONG_WIN differs from GL_SMOOTH"
        );
    }
}

/// A flat quad facing the viewer lit by a directional light with the infinite viewer: the
/// lighting is the same at every point, so Phong and Gouraud agree. Gouraud interpolates the
/// clamped vertex colour c as the plane of c/w times w, which can move c by an ulp and so the
/// byte by one where c·255 is within an ulp of a half; Phong converts c itself.
#[test]
fn phong_of_constant_lighting_is_gouraud_within_one_step() {
    let draw = |mode: GLenum| {
        let mut ctx = context();
        ctx.set_enabled(GL_LIGHTING, true).unwrap();
        ctx.set_enabled(GL_LIGHT0, true).unwrap();
        ctx.light(GL_LIGHT0, GL_POSITION, &[0.3, 0.4, 1.0, 0.0])
            .unwrap();
        ctx.light(GL_LIGHT0, GL_DIFFUSE, &[0.6, 0.5, 0.4, 1.0])
            .unwrap();
        ctx.material(GL_FRONT_AND_BACK, GL_DIFFUSE, &[0.5, 0.6, 0.3, 1.0])
            .unwrap();
        ctx.material(GL_FRONT_AND_BACK, GL_SPECULAR, &[0.3, 0.2, 0.4, 1.0])
            .unwrap();
        ctx.material(GL_FRONT_AND_BACK, GL_SHININESS, &[5.0])
            .unwrap();
        ctx.shade_model(mode).unwrap();
        ctx.matrix_mode(GL_PROJECTION).unwrap();
        ctx.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
        ctx.matrix_mode(GL_MODELVIEW).unwrap();
        ctx.translate(0.0, 0.0, -2.0).unwrap();
        ctx.begin(GL_QUADS).unwrap();
        for p in [[-1.5, -1.0], [1.0, -1.5], [1.5, 1.0], [-1.0, 1.5]] {
            vertex(&mut ctx, [p[0], p[1], 0.0], [0.0, 0.0, 1.0], [1.0; 4]);
        }
        ctx.end().unwrap();
        pixels(&mut ctx)
    };
    let (gouraud, phong) = (draw(GL_SMOOTH), draw(GL_PHONG_WIN));
    let mut equal = 0;
    for (g, p) in gouraud.iter().zip(&phong) {
        for ch in 0..4 {
            assert!(g[ch].abs_diff(p[ch]) <= 1, "{g:?} vs {p:?}");
        }
        equal += usize::from(g == p);
    }
    // Nearly all pixels are identical; the quad covers most of the buffer.
    assert!(
        equal * 100 >= gouraud.len() * 99,
        "{equal} of {}",
        gouraud.len()
    );
    let background = pixels(&mut context())[0];
    let distinct = |img: &[[u8; 4]]| {
        let mut v: Vec<[u8; 4]> = img.to_vec();
        v.sort();
        v.dedup();
        v
    };
    println!(
        "Gouraud {:?}\nPhong {:?}",
        distinct(&gouraud),
        distinct(&phong)
    );
    let lit = phong[SIZE * SIZE / 2 + SIZE / 2];
    assert_ne!(lit, background);
    assert!(phong.iter().filter(|p| **p == lit).count() > SIZE * SIZE / 3);
}

/// Eye-space triangles drawn under an orthographic projection (clip w = 1, so the
/// interpolation is affine in the window and exact inputs per pixel are known in f64).
struct OrthoScene {
    /// `[position, normal]` per vertex, in eye space.
    triangles: Vec<[[DVec3; 2]; 3]>,
}

/// A projection taking eye z in [-5, -1] to clip [-1, 1] and x, y unchanged.
fn ortho_projection() -> Mat4 {
    Mat4::from_cols_array(&[
        1.0, 0.0, 0.0, 0.0, //
        0.0, 1.0, 0.0, 0.0, //
        0.0, 0.0, -0.5, 0.0, //
        0.0, 0.0, -1.5, 1.0,
    ])
}

fn draw_ortho(ctx: &mut Context, scene: &OrthoScene) {
    *ctx.state.matrices.projection.top_mut() = ortho_projection();
    ctx.begin(GL_TRIANGLES).unwrap();
    for t in &scene.triangles {
        for [p, n] in t {
            let n = n.as_vec3().to_array();
            vertex(ctx, p.as_vec3().to_array(), n, [1.0; 4]);
        }
    }
    ctx.end().unwrap();
}

/// The inputs at the centre of memory pixel (x, row) of `scene`'s first triangle covering it:
/// eye position and normalised normal by barycentric interpolation in f64, and the facing.
fn inputs_at(scene: &OrthoScene, x: usize, row: usize) -> Option<(DVec3, DVec3, bool)> {
    let ndc_x = (x as f64 + 0.5) / SIZE as f64 * 2.0 - 1.0;
    let ndc_y = 1.0 - (row as f64 + 0.5) / SIZE as f64 * 2.0;
    let mut found = None;
    for t in &scene.triangles {
        let [a, b, c] = [t[0][0], t[1][0], t[2][0]];
        let det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
        let l1 = ((ndc_x - a.x) * (c.y - a.y) - (c.x - a.x) * (ndc_y - a.y)) / det;
        let l2 = ((b.x - a.x) * (ndc_y - a.y) - (ndc_x - a.x) * (b.y - a.y)) / det;
        let l0 = 1.0 - l1 - l2;
        // Stay clear of edges, where coverage decides which triangle owns the pixel.
        if l0 > 1e-3 && l1 > 1e-3 && l2 > 1e-3 {
            let position = a * l0 + b * l1 + c * l2;
            let normal = (t[0][1] * l0 + t[1][1] * l1 + t[2][1] * l2).normalize();
            found = Some((position, normal, det > 0.0));
        }
    }
    found
}

/// The largest per-channel difference between the pixels and the reference at each pixel,
/// and how many pixels were compared.
fn compare_with_reference(
    ctx: &mut Context,
    scene: &OrthoScene,
    lighting: &Lighting,
    materials: &[Material; 2],
) -> (u8, usize) {
    let image = pixels(ctx);
    let mut distinct = image.clone();
    distinct.sort();
    distinct.dedup();
    // A real gradient with a highlight, not a flat or saturated image.
    assert!(distinct.len() > 200, "{} colours", distinct.len());
    let (mut worst, mut compared) = (0u8, 0usize);
    for row in 0..SIZE {
        for x in 0..SIZE {
            let Some((position, normal, ccw)) = inputs_at(scene, x, row) else {
                continue;
            };
            let face = if ccw { Face::Front } else { Face::Back };
            let point = SurfacePoint {
                position,
                normal,
                face,
            };
            let expected = unorm8x4(lighting.shade(materials, &point).fragment());
            let got = image[row * SIZE + x];
            for ch in 0..4 {
                worst = worst.max(expected[ch].abs_diff(got[ch]));
            }
            compared += 1;
        }
    }
    (worst, compared)
}

/// A bent sheet: a fan of triangles around a centre whose normals tilt outwards, at varying
/// depth, both windings.
fn bent_sheet(rng: &mut Rng) -> OrthoScene {
    let mut triangles = Vec::new();
    let centre = DVec3::new(0.05, -0.05, -2.5);
    let n = 7;
    let ring: Vec<DVec3> = (0..n)
        .map(|i| {
            let a = i as f64 / n as f64 * std::f64::consts::TAU;
            DVec3::new(
                0.95 * a.cos(),
                0.95 * a.sin(),
                -2.5 + rng.range(-0.6, 0.6) as f64,
            )
        })
        .collect();
    let normal_of = |p: DVec3| DVec3::new(p.x * 0.9, p.y * 0.9, 1.0).normalize();
    for i in 0..n {
        let (a, b) = (ring[i], ring[(i + 1) % n]);
        let tri = [[centre, DVec3::Z], [a, normal_of(a)], [b, normal_of(b)]];
        // Every other triangle wound clockwise: a back face for two-sided lighting.
        triangles.push(if i % 2 == 0 {
            tri
        } else {
            [tri[0], tri[2], tri[1]]
        });
    }
    OrthoScene { triangles }
}

/// Lights and materials of one reference comparison, set through the GL commands.
fn light_scene(ctx: &mut Context, rng: &mut Rng, variant: usize) {
    ctx.set_enabled(GL_LIGHTING, true).unwrap();
    ctx.set_enabled(GL_NORMALIZE, true).unwrap();
    ctx.shade_model(GL_PHONG_WIN).unwrap();
    // Light 0: positional and close, with attenuation; light 2: a spot; light 5: directional.
    ctx.set_enabled(GL_LIGHT0, true).unwrap();
    ctx.light(GL_LIGHT0, GL_POSITION, &[0.2, 0.3, -1.2, 1.0])
        .unwrap();
    ctx.light(GL_LIGHT0, GL_DIFFUSE, &[0.7, 0.6, 0.5, 1.0])
        .unwrap();
    ctx.light(GL_LIGHT0, GL_LINEAR_ATTENUATION, &[0.3]).unwrap();
    ctx.light(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, &[0.2])
        .unwrap();
    ctx.set_enabled(GL_LIGHT2, true).unwrap();
    ctx.light(GL_LIGHT2, GL_POSITION, &[-0.5, 0.5, 0.5, 1.0])
        .unwrap();
    ctx.light(GL_LIGHT2, GL_DIFFUSE, &[0.3, 0.3, 0.6, 1.0])
        .unwrap();
    ctx.light(GL_LIGHT2, GL_SPECULAR, &[0.5, 0.5, 0.5, 1.0])
        .unwrap();
    ctx.light(GL_LIGHT2, GL_SPOT_DIRECTION, &[0.3, -0.3, -1.0])
        .unwrap();
    ctx.light(GL_LIGHT2, GL_SPOT_CUTOFF, &[30.0]).unwrap();
    ctx.light(GL_LIGHT2, GL_SPOT_EXPONENT, &[2.0]).unwrap();
    ctx.set_enabled(GL_LIGHT5, true).unwrap();
    let d = rng.direction();
    ctx.light(GL_LIGHT5, GL_POSITION, &[d[0], d[1], d[2].abs(), 0.0])
        .unwrap();
    ctx.light(GL_LIGHT5, GL_DIFFUSE, &[0.2, 0.4, 0.2, 1.0])
        .unwrap();
    ctx.light(GL_LIGHT5, GL_SPECULAR, &[0.4, 0.4, 0.4, 1.0])
        .unwrap();
    ctx.material(GL_FRONT, GL_SPECULAR, &[0.8, 0.8, 0.7, 1.0])
        .unwrap();
    ctx.material(GL_FRONT, GL_SHININESS, &[40.0]).unwrap();
    ctx.material(GL_BACK, GL_DIFFUSE, &[0.2, 0.8, 0.3, 0.5])
        .unwrap();
    ctx.material(GL_BACK, GL_SPECULAR, &[0.3, 0.3, 0.9, 1.0])
        .unwrap();
    ctx.material(GL_BACK, GL_SHININESS, &[10.0]).unwrap();
    ctx.material(GL_FRONT_AND_BACK, GL_FIXEDGL_ROUGHNESS, &[0.25])
        .unwrap();
    ctx.material(GL_FRONT_AND_BACK, GL_FIXEDGL_FRESNEL_F0, &[0.3])
        .unwrap();
    let on = |k: usize| (variant >> k) & 1 == 1;
    let flag = |b: bool| if b { 1 } else { 0 };
    ctx.light_model_int(GL_LIGHT_MODEL_LOCAL_VIEWER, &[flag(on(0))])
        .unwrap();
    ctx.light_model_int(GL_LIGHT_MODEL_TWO_SIDE, &[flag(on(1))])
        .unwrap();
    let control = if on(2) {
        GL_SEPARATE_SPECULAR_COLOR
    } else {
        GL_SINGLE_COLOR
    };
    ctx.light_model_int(GL_LIGHT_MODEL_COLOR_CONTROL, &[control as i32])
        .unwrap();
    if on(3) {
        ctx.light_model_int(
            GL_FIXEDGL_SPECULAR_MODEL,
            &[GL_FIXEDGL_TORRANCE_SPARROW as i32],
        )
        .unwrap();
        if on(4) {
            ctx.light_model_int(GL_FIXEDGL_FRESNEL_MODEL, &[GL_FIXEDGL_FRESNEL_EXACT as i32])
                .unwrap();
        }
    }
}

/// The reference's view of the context's lighting (with the specular model and the
/// Torrance-Sparrow material parameters, which `from_gl_state` leaves at defaults).
fn reference_of(ctx: &Context) -> (Lighting, [Material; 2]) {
    let state = &ctx.state.lighting;
    let mut lighting = Lighting::from_gl_state(state);
    lighting.model.specular_model = match state.model.specular_model {
        fixedgl::state::lighting::SpecularModel::BlinnPhong => SpecularModel::BlinnPhong,
        fixedgl::state::lighting::SpecularModel::TorranceSparrow => {
            SpecularModel::TorranceSparrow {
                fresnel: match state.model.fresnel {
                    FresnelModel::Schlick => Fresnel::Schlick,
                    FresnelModel::Exact => Fresnel::Exact,
                },
            }
        }
    };
    let mut materials = Material::pair_from_gl_state(state);
    for (m, gl) in materials.iter_mut().zip(&state.materials) {
        m.roughness = f64::from(gl.roughness);
        m.fresnel_f0 = f64::from(gl.fresnel_f0);
    }
    (lighting, materials)
}

#[test]
fn per_pixel_lighting_equals_the_reference_at_each_pixel() {
    let mut rng = Rng(7);
    for variant in 0..32 {
        if variant & 8 == 0 && variant & 16 != 0 {
            continue;
        }
        let scene = bent_sheet(&mut rng);
        let mut ctx = context();
        light_scene(&mut ctx, &mut rng, variant);
        let (lighting, materials) = reference_of(&ctx);
        draw_ortho(&mut ctx, &scene);
        let (worst, compared) = compare_with_reference(&mut ctx, &scene, &lighting, &materials);
        println!("variant {variant}: {compared} pixels, max difference {worst}");
        assert!(compared > SIZE * SIZE / 2, "variant {variant}: {compared}");
        assert!(worst <= 1, "variant {variant}: off by {worst}");
    }
}
