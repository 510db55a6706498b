//! GL_PHONG_WIN (per-pixel lighting) and the GL_FIXEDGL_torrance_sparrow specular model:
//! unlit Phong is GL_SMOOTH byte for byte, Phong of constant lighting is Gouraud within one
//! step, per-pixel lighting equals the f64 reference evaluated at each pixel's interpolated
//! inputs, Torrance-Sparrow per vertex equals the f64 reference, the microfacet term is
//! stable, and the new enums validate, query, push/pop and compile into display lists.

use fixedgl::Context;
use fixedgl::context::GlError;
use fixedgl::enums::*;
use fixedgl::pipeline::lighting::{
    beckmann_f32, fresnel_factor_f32, light_vertices, torrance_sparrow_f32,
};
use fixedgl::pipeline::{ClipVertex, ObjVertex};
use fixedgl::raster::convert::unorm8;
use fixedgl::reference::lighting::{
    Face, Fresnel, Lighting, Material, SpecularModel, SurfacePoint, unorm8x4,
};
use fixedgl::state::display_list::Command;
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
    ctx.framebuffer.color.to_vec()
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
    let mut rng = Rng(3);
    let (mut differing, mut total) = (0usize, 0usize);
    for _ in 0..24 {
        let light = hemisphere(&mut rng, 0.2);
        let colors: Vec<[f32; 4]> = (0..3)
            .map(|_| [rng.unit(), rng.unit(), rng.unit(), rng.unit()])
            .collect();
        let shininess = rng.range(0.0, 128.0);
        let separate = rng.unit() < 0.5;
        let draw = |mode: GLenum| {
            let mut ctx = context();
            ctx.set_enabled(GL_LIGHTING, true).unwrap();
            ctx.set_enabled(GL_LIGHT0, true).unwrap();
            ctx.light(GL_LIGHT0, GL_POSITION, &[light[0], light[1], light[2], 0.0])
                .unwrap();
            ctx.light(GL_LIGHT0, GL_DIFFUSE, &colors[0]).unwrap();
            ctx.material(GL_FRONT_AND_BACK, GL_DIFFUSE, &colors[1])
                .unwrap();
            ctx.material(GL_FRONT_AND_BACK, GL_SPECULAR, &colors[2])
                .unwrap();
            ctx.material(GL_FRONT_AND_BACK, GL_SHININESS, &[shininess])
                .unwrap();
            if separate {
                ctx.light_model_int(
                    GL_LIGHT_MODEL_COLOR_CONTROL,
                    &[GL_SEPARATE_SPECULAR_COLOR as i32],
                )
                .unwrap();
            }
            ctx.shade_model(mode).unwrap();
            ctx.matrix_mode(GL_PROJECTION).unwrap();
            ctx.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
            ctx.matrix_mode(GL_MODELVIEW).unwrap();
            ctx.translate(0.0, 0.0, -2.0).unwrap();
            ctx.begin(GL_QUADS).unwrap();
            // Tilted, so 1/w varies over the quad; the normal is the plane's.
            let normal = DVec3::new(-0.4, 0.2, 1.0).normalize().as_vec3().to_array();
            for p in [[-1.5, -1.0], [1.0, -1.5], [1.5, 1.0], [-1.0, 1.5]] {
                let z = 0.4 * p[0] - 0.2 * p[1];
                vertex(&mut ctx, [p[0], p[1], z], normal, [1.0; 4]);
            }
            ctx.end().unwrap();
            pixels(&mut ctx)
        };
        let (gouraud, phong) = (draw(GL_SMOOTH), draw(GL_PHONG_WIN));
        for (g, p) in gouraud.iter().zip(&phong) {
            for ch in 0..4 {
                assert!(g[ch].abs_diff(p[ch]) <= 1, "{g:?} vs {p:?}");
            }
            differing += usize::from(g != p);
        }
        total += gouraud.len();
        let background = pixels(&mut context())[0];
        let lit = phong[SIZE * SIZE / 2 + SIZE / 2];
        assert_ne!(lit, background);
        assert!(phong.iter().filter(|p| **p == lit).count() > SIZE * SIZE / 3);
    }
    println!("{differing} of {total} pixels differ by one");
    // Nearly all pixels are identical.
    assert!(differing * 100 <= total, "{differing} of {total}");
}

/// One vertex of a [`Scene`], in eye space.
#[derive(Clone, Copy)]
struct SceneVertex {
    position: DVec3,
    normal: DVec3,
    color: [f64; 4],
}

/// Eye-space triangles drawn with the identity modelview, under an orthographic projection
/// (clip w = 1) or a perspective one; either way the exact inputs at each pixel centre are
/// known in f64: the point of the triangle the pixel's ray hits, with its barycentric normal
/// and colour (what perspective-correct interpolation approximates).
struct Scene {
    triangles: Vec<[SceneVertex; 3]>,
    perspective: bool,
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

fn draw_scene(ctx: &mut Context, scene: &Scene) {
    ctx.matrix_mode(GL_PROJECTION).unwrap();
    if scene.perspective {
        ctx.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
    } else {
        *ctx.state.matrices.projection.top_mut() = ortho_projection();
    }
    ctx.matrix_mode(GL_MODELVIEW).unwrap();
    ctx.begin(GL_TRIANGLES).unwrap();
    for t in &scene.triangles {
        for v in t {
            let n = v.normal.as_vec3().to_array();
            let c = v.color.map(|c| c as f32);
            vertex(ctx, v.position.as_vec3().to_array(), n, c);
        }
    }
    ctx.end().unwrap();
}

/// What the reference needs at one pixel.
struct PixelInputs {
    position: DVec3,
    normal: DVec3,
    color: [f64; 4],
    /// Counter-clockwise in the window.
    ccw: bool,
}

/// The inputs at the centre of pixel (x, row), row counted from the top, from `scene`'s last
/// triangle covering it (clear of its edges, where coverage decides which triangle owns it).
fn inputs_at(scene: &Scene, x: usize, row: usize) -> Option<PixelInputs> {
    let ndc_x = (x as f64 + 0.5) / SIZE as f64 * 2.0 - 1.0;
    let ndc_y = 1.0 - (row as f64 + 0.5) / SIZE as f64 * 2.0;
    let project = |p: DVec3| {
        if scene.perspective {
            DVec3::new(p.x / -p.z, p.y / -p.z, 0.0)
        } else {
            DVec3::new(p.x, p.y, 0.0)
        }
    };
    let mut found = None;
    for t in &scene.triangles {
        let [a, b, c] = [t[0].position, t[1].position, t[2].position];
        let [pa, pb, pc] = [project(a), project(b), project(c)];
        let det = (pb.x - pa.x) * (pc.y - pa.y) - (pc.x - pa.x) * (pb.y - pa.y);
        // The point hit: on the ray through the pixel (perspective) or above it (ortho).
        let plane = (b - a).cross(c - a);
        let hit = if scene.perspective {
            let d = DVec3::new(ndc_x, ndc_y, -1.0);
            d * (plane.dot(a) / plane.dot(d))
        } else {
            let z = a.z - (plane.x * (ndc_x - a.x) + plane.y * (ndc_y - a.y)) / plane.z;
            DVec3::new(ndc_x, ndc_y, z)
        };
        // Barycentric coordinates of the hit point in the triangle's plane.
        let (e0, e1, e2) = (b - a, c - a, hit - a);
        let (d00, d01, d11) = (e0.dot(e0), e0.dot(e1), e1.dot(e1));
        let (d20, d21) = (e2.dot(e0), e2.dot(e1));
        let denominator = d00 * d11 - d01 * d01;
        let l1 = (d11 * d20 - d01 * d21) / denominator;
        let l2 = (d00 * d21 - d01 * d20) / denominator;
        let l0 = 1.0 - l1 - l2;
        if l0 > 2e-3 && l1 > 2e-3 && l2 > 2e-3 {
            let mix =
                |f: &dyn Fn(&SceneVertex) -> f64| f(&t[0]) * l0 + f(&t[1]) * l1 + f(&t[2]) * l2;
            let normal = t[0].normal * l0 + t[1].normal * l1 + t[2].normal * l2;
            found = Some(PixelInputs {
                position: hit,
                normal: normal.normalize(),
                color: core::array::from_fn(|i| mix(&|v| v.color[i])),
                ccw: det > 0.0,
            });
        }
    }
    found
}

/// The largest per-channel difference between the pixels and the reference at each pixel,
/// how many pixels were compared and how many differ at all. With `color_material`, the interpolated colour is the
/// ambient and diffuse material of both faces.
fn compare_with_reference(
    ctx: &mut Context,
    scene: &Scene,
    lighting: &Lighting,
    materials: &[Material; 2],
    color_material: bool,
) -> (u8, usize, usize) {
    let image = pixels(ctx);
    let mut distinct = image.clone();
    distinct.sort();
    distinct.dedup();
    // A real gradient with a highlight, not a flat or saturated image.
    assert!(distinct.len() > 200, "{} colours", distinct.len());
    let (mut worst, mut compared, mut differing) = (0u8, 0usize, 0usize);
    for row in 0..SIZE {
        for x in 0..SIZE {
            let Some(inputs) = inputs_at(scene, x, row) else {
                continue;
            };
            let face = if inputs.ccw { Face::Front } else { Face::Back };
            let point = SurfacePoint {
                position: inputs.position,
                normal: inputs.normal,
                face,
            };
            let mut materials = *materials;
            if color_material {
                for m in &mut materials {
                    m.ambient = inputs.color;
                    m.diffuse = inputs.color;
                }
            }
            let expected = unorm8x4(lighting.shade(&materials, &point).fragment());
            // (`row` counts from the top; the framebuffer stores rows bottom first.)
            let got = image[(SIZE - 1 - row) * SIZE + x];
            for ch in 0..4 {
                worst = worst.max(expected[ch].abs_diff(got[ch]));
            }
            compared += 1;
            differing += usize::from(expected != got);
        }
    }
    (worst, compared, differing)
}

/// A bent sheet: a fan of triangles around a centre whose normals tilt outwards, at varying
/// depth, both windings, with random vertex colours.
fn bent_sheet(rng: &mut Rng, perspective: bool) -> Scene {
    let scale = if perspective { 2.5 } else { 1.0 };
    let color = |rng: &mut Rng| {
        [
            rng.range(0.2, 1.0) as f64,
            rng.range(0.2, 1.0) as f64,
            rng.range(0.2, 1.0) as f64,
            rng.unit() as f64,
        ]
    };
    let centre = SceneVertex {
        position: DVec3::new(0.05, -0.05, -2.5),
        normal: DVec3::Z,
        color: color(rng),
    };
    let n = 7;
    let ring: Vec<SceneVertex> = (0..n)
        .map(|i| {
            let a = i as f64 / n as f64 * std::f64::consts::TAU;
            let (x, y) = (0.95 * a.cos(), 0.95 * a.sin());
            SceneVertex {
                position: DVec3::new(x * scale, y * scale, -2.5 + rng.range(-0.6, 0.6) as f64),
                normal: DVec3::new(x * 0.9, y * 0.9, 1.0).normalize(),
                color: color(rng),
            }
        })
        .collect();
    let mut triangles = Vec::new();
    for i in 0..n {
        let tri = [centre, ring[i], ring[(i + 1) % n]];
        // Every other triangle wound clockwise: a back face for two-sided lighting.
        triangles.push(if i % 2 == 0 {
            tri
        } else {
            [tri[0], tri[2], tri[1]]
        });
    }
    Scene {
        triangles,
        perspective,
    }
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

/// Acceptance 2 of issue #8: per-pixel Phong of scenes whose inputs are exact at every pixel
/// equals the lighting equation evaluated there in f64, for 8 lights' worth of terms (close
/// attenuated light, spot, directional), local viewer, two-sided, separate specular, colour
/// material, both specular models, orthographic and perspective projections.
#[test]
fn per_pixel_lighting_equals_the_reference_at_each_pixel() {
    let mut rng = Rng(7);
    let (mut total, mut worst_all, mut off_by_one) = (0usize, 0u8, 0usize);
    for variant in 0..128 {
        if variant & 8 == 0 && variant & 16 != 0 {
            continue;
        }
        let color_material = variant & 32 != 0;
        let scene = bent_sheet(&mut rng, variant & 64 != 0);
        let mut ctx = context();
        light_scene(&mut ctx, &mut rng, variant);
        if color_material {
            ctx.color_material(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE)
                .unwrap();
            ctx.set_enabled(GL_COLOR_MATERIAL, true).unwrap();
        }
        let (lighting, materials) = reference_of(&ctx);
        draw_scene(&mut ctx, &scene);
        let (worst, compared, differing) =
            compare_with_reference(&mut ctx, &scene, &lighting, &materials, color_material);
        assert!(compared > SIZE * SIZE / 3, "variant {variant}: {compared}");
        assert!(worst <= 1, "variant {variant}: off by {worst}");
        total += compared;
        worst_all = worst_all.max(worst);
        off_by_one += differing;
    }
    println!("{total} pixels in 96 variants, max difference {worst_all}, {off_by_one} pixels off");
}

/// Random unit vector with z > `min_z`.
fn hemisphere(rng: &mut Rng, min_z: f32) -> [f32; 3] {
    loop {
        let d = rng.direction();
        if d[2] > min_z {
            return d;
        }
    }
}

#[test]
fn torrance_sparrow_per_vertex_equals_the_reference() {
    let mut rng = Rng(2024);
    let (mut worst, mut compared, mut highlights) = (0u8, 0usize, 0usize);
    for scene in 0..300 {
        let mut ctx = Context::new(4, 4, 24, 8);
        ctx.set_enabled(GL_LIGHTING, true).unwrap();
        ctx.light_model_int(
            GL_FIXEDGL_SPECULAR_MODEL,
            &[GL_FIXEDGL_TORRANCE_SPARROW as i32],
        )
        .unwrap();
        let fresnel = if scene % 2 == 0 {
            GL_FIXEDGL_FRESNEL_SCHLICK
        } else {
            GL_FIXEDGL_FRESNEL_EXACT
        };
        ctx.light_model_int(GL_FIXEDGL_FRESNEL_MODEL, &[fresnel as i32])
            .unwrap();
        let flag = |b: bool| if b { 1 } else { 0 };
        let two_side = scene % 3 == 0;
        ctx.light_model_int(GL_LIGHT_MODEL_LOCAL_VIEWER, &[flag(scene % 5 < 2)])
            .unwrap();
        ctx.light_model_int(GL_LIGHT_MODEL_TWO_SIDE, &[flag(two_side)])
            .unwrap();
        let control = if scene % 4 == 1 {
            GL_SEPARATE_SPECULAR_COLOR
        } else {
            GL_SINGLE_COLOR
        };
        ctx.light_model_int(GL_LIGHT_MODEL_COLOR_CONTROL, &[control as i32])
            .unwrap();
        for i in 0..1 + scene % 3 {
            let light = GL_LIGHT0 + i as u32;
            ctx.set_enabled(light, true).unwrap();
            let d = hemisphere(&mut rng, 0.0);
            let w = if rng.unit() < 0.5 { 0.0 } else { 1.0 };
            let r = if w == 0.0 { 1.0 } else { rng.range(1.0, 4.0) };
            ctx.light(
                light,
                GL_POSITION,
                &[d[0] * r, d[1] * r, d[2] * r - 2.5 * w, w],
            )
            .unwrap();
            let c = [
                rng.range(0.2, 1.0),
                rng.range(0.2, 1.0),
                rng.range(0.2, 1.0),
                1.0,
            ];
            ctx.light(light, GL_DIFFUSE, &c).unwrap();
            ctx.light(light, GL_SPECULAR, &c).unwrap();
            if w == 1.0 && rng.unit() < 0.5 {
                ctx.light(light, GL_QUADRATIC_ATTENUATION, &[rng.range(0.0, 0.3)])
                    .unwrap();
            }
        }
        for face in [GL_FRONT, GL_BACK] {
            let d = rng.range(0.0, 0.6);
            ctx.material(face, GL_DIFFUSE, &[d, d * 0.8, d * 0.6, 1.0])
                .unwrap();
            ctx.material(face, GL_SPECULAR, &[1.0, rng.range(0.5, 1.0), 0.9, 1.0])
                .unwrap();
            ctx.material(face, GL_FIXEDGL_ROUGHNESS, &[rng.range(0.05, 1.0)])
                .unwrap();
            ctx.material(face, GL_FIXEDGL_FRESNEL_F0, &[rng.range(0.0, 1.0)])
                .unwrap();
        }
        let (lighting, materials) = reference_of(&ctx);
        let vertices: Vec<ObjVertex> = (0..32)
            .map(|_| ObjVertex {
                position: [
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                    rng.range(-4.0, -1.5),
                    1.0,
                ],
                color: [1.0; 4],
                normal: rng.direction(),
            })
            .collect();
        let mut out = vec![ClipVertex::default(); vertices.len()];
        light_vertices(&ctx.state, &vertices, &[], &mut out);
        for (v, o) in vertices.iter().zip(&out) {
            let faces: &[(usize, Face)] = if two_side {
                &[(0, Face::Front), (1, Face::Back)]
            } else {
                &[(0, Face::Front)]
            };
            for &(side, face) in faces {
                let point = SurfacePoint {
                    position: glam::DVec4::from_array(v.position.map(f64::from)).truncate(),
                    normal: DVec3::from_array(v.normal.map(f64::from)),
                    face,
                };
                let lit = lighting.shade(&materials, &point);
                let expected = unorm8x4(lit.fragment());
                let (c, s) = (o.color[side], o.specular[side]);
                let got = [
                    unorm8(c[0] + s[0]),
                    unorm8(c[1] + s[1]),
                    unorm8(c[2] + s[2]),
                    unorm8(c[3]),
                ];
                for ch in 0..4 {
                    worst = worst.max(expected[ch].abs_diff(got[ch]));
                }
                // The specular part: the same point with a black specular material.
                let mut matte = materials;
                matte[side].specular = [0.0, 0.0, 0.0, 1.0];
                let without = lighting.shade(&matte, &point);
                let specular = lit.primary[0] + lit.secondary[0] - without.primary[0];
                highlights += usize::from(specular > 0.05);
                compared += 1;
            }
        }
    }
    println!("{compared} vertex colours, {highlights} with specular, max difference {worst}");
    assert!(worst <= 1, "off by {worst}");
    assert!(highlights > compared / 20, "{highlights} of {compared}");
}

/// Values at and beyond every limit the microfacet term guards.
const AWKWARD: [f32; 16] = [
    f32::NAN,
    f32::NEG_INFINITY,
    -1.0,
    -1e-30,
    -0.0,
    0.0,
    1e-38,
    1e-30,
    1e-10,
    1e-7,
    1e-3,
    0.5,
    0.9999999,
    1.0,
    1.0000001,
    f32::INFINITY,
];

#[test]
fn torrance_sparrow_is_finite_and_non_negative_everywhere() {
    let roughness: Vec<f32> = (0..=16)
        .map(|i| 10f32.powf(-4.0 + i as f32 / 4.0))
        .chain([0.0, -1.0, f32::NAN, f32::INFINITY])
        .collect();
    let f0s = [
        f32::NAN,
        -1.0,
        0.0,
        1e-6,
        0.04,
        0.5,
        0.999_999,
        1.0,
        2.0,
        f32::INFINITY,
    ];
    let mut evaluated = 0usize;
    let check = |s: f32, what: &dyn Fn() -> String| {
        assert!(s.is_finite() && s >= 0.0, "{s} at {}", what());
    };
    for &m in &roughness {
        for &f0 in &f0s {
            for fresnel in [FresnelModel::Schlick, FresnelModel::Exact] {
                for &c in &AWKWARD {
                    let f = fresnel_factor_f32(c, f0, fresnel);
                    assert!((0.0..=1.0).contains(&f), "F({c}, {f0}) = {f}");
                }
                // Arbitrary (even inconsistent) dot products.
                for &nh in &AWKWARD {
                    check(beckmann_f32(nh, m), &|| format!("D({nh}, {m})"));
                    for &nv in &AWKWARD {
                        for &nl in &AWKWARD {
                            for &vh in &AWKWARD[..14] {
                                let s = torrance_sparrow_f32(nh, nv, nl, vh, m, f0, fresnel);
                                check(s, &|| format!("{nh} {nv} {nl} {vh} m {m} f0 {f0}"));
                                evaluated += 1;
                            }
                        }
                    }
                }
            }
        }
    }
    // Geometrically consistent configurations down to grazing light and view.
    let mut rng = Rng(5);
    for _ in 0..200_000 {
        let grazing = |rng: &mut Rng| {
            let z = 10f32.powf(rng.range(-9.0, 0.0));
            let a = rng.range(0.0, std::f32::consts::TAU);
            let r = (1.0 - z * z).max(0.0).sqrt();
            DVec3::new((r * a.cos()) as f64, (r * a.sin()) as f64, z as f64).as_vec3()
        };
        let (l, v) = (grazing(&mut rng), grazing(&mut rng));
        let h = (l + v).normalize_or_zero();
        let m = 10f32.powf(rng.range(-4.0, 0.0));
        let f0 = rng.unit();
        for fresnel in [FresnelModel::Schlick, FresnelModel::Exact] {
            let s = torrance_sparrow_f32(h.z, v.z, l.z, v.dot(h), m, f0, fresnel);
            check(s, &|| format!("l {l} v {v} m {m}"));
        }
        evaluated += 2;
    }
    assert!(evaluated > 1_000_000);
}

#[test]
fn torrance_sparrow_lighting_never_gives_nan_or_negative_colours() {
    let mut rng = Rng(11);
    let mut ctx = Context::new(4, 4, 24, 8);
    ctx.set_enabled(GL_LIGHTING, true).unwrap();
    ctx.set_enabled(GL_LIGHT0, true).unwrap();
    ctx.set_enabled(GL_LIGHT1, true).unwrap();
    ctx.light(GL_LIGHT1, GL_POSITION, &[0.0, 0.0, 0.0, 1.0])
        .unwrap();
    ctx.light(GL_LIGHT1, GL_SPECULAR, &[1.0; 4]).unwrap();
    ctx.light_model_int(
        GL_FIXEDGL_SPECULAR_MODEL,
        &[GL_FIXEDGL_TORRANCE_SPARROW as i32],
    )
    .unwrap();
    ctx.light_model_int(GL_LIGHT_MODEL_LOCAL_VIEWER, &[1])
        .unwrap();
    ctx.light_model_int(GL_LIGHT_MODEL_TWO_SIDE, &[1]).unwrap();
    ctx.material(GL_FRONT_AND_BACK, GL_SPECULAR, &[1.0; 4])
        .unwrap();
    for &m in &[1e-4, 1e-3, 0.01, 0.1, 1.0] {
        for &f0 in &[0.0, 0.04, 1.0] {
            ctx.material(GL_FRONT_AND_BACK, GL_FIXEDGL_ROUGHNESS, &[m])
                .unwrap();
            ctx.material(GL_FRONT_AND_BACK, GL_FIXEDGL_FRESNEL_F0, &[f0])
                .unwrap();
            let vertices: Vec<ObjVertex> = (0..4096)
                .map(|i| {
                    let mut normal = rng.direction();
                    // Grazing normals, zero, NaN and vertices at the light.
                    match i % 8 {
                        0 => normal[2] = 1e-7,
                        1 => normal = [0.0; 3],
                        2 => normal[0] = f32::NAN,
                        _ => {}
                    }
                    let position = if i % 8 == 3 {
                        [0.0, 0.0, 0.0, 1.0]
                    } else {
                        [
                            rng.range(-1.0, 1.0),
                            rng.range(-1.0, 1.0),
                            rng.range(-2.0, 0.0),
                            1.0,
                        ]
                    };
                    ObjVertex {
                        position,
                        color: [1.0; 4],
                        normal,
                    }
                })
                .collect();
            let mut out = vec![ClipVertex::default(); vertices.len()];
            light_vertices(&ctx.state, &vertices, &[], &mut out);
            for o in &out {
                for c in o.color.iter().chain(&o.specular).flatten() {
                    assert!((0.0..=1.0).contains(c), "{c} at m {m}, f0 {f0}");
                }
            }
        }
    }
}

#[test]
fn the_new_state_validates_queries_and_pushes() {
    let mut ctx = Context::new(4, 4, 24, 8);
    let int = |ctx: &Context, pname: GLenum| ctx.get(pname).unwrap().as_slice()[0] as u32;
    // glShadeModel.
    assert_eq!(ctx.shade_model(0x1234), Err(GlError::InvalidEnum));
    ctx.shade_model(GL_PHONG_WIN).unwrap();
    assert_eq!(int(&ctx, GL_SHADE_MODEL), GL_PHONG_WIN);
    // glHint.
    assert_eq!(int(&ctx, GL_PHONG_HINT_WIN), GL_DONT_CARE);
    ctx.hint(GL_PHONG_HINT_WIN, GL_NICEST).unwrap();
    assert_eq!(int(&ctx, GL_PHONG_HINT_WIN), GL_NICEST);
    assert_eq!(
        ctx.hint(GL_PHONG_HINT_WIN, GL_PHONG_WIN),
        Err(GlError::InvalidEnum)
    );
    // The light model.
    assert_eq!(int(&ctx, GL_FIXEDGL_SPECULAR_MODEL), GL_FIXEDGL_BLINN_PHONG);
    assert_eq!(
        int(&ctx, GL_FIXEDGL_FRESNEL_MODEL),
        GL_FIXEDGL_FRESNEL_SCHLICK
    );
    for bad in [0, GL_FIXEDGL_FRESNEL_EXACT, GL_FIXEDGL_ROUGHNESS] {
        assert_eq!(
            ctx.light_model_int(GL_FIXEDGL_SPECULAR_MODEL, &[bad as i32]),
            Err(GlError::InvalidEnum)
        );
    }
    assert_eq!(
        ctx.light_model_int(
            GL_FIXEDGL_FRESNEL_MODEL,
            &[GL_FIXEDGL_TORRANCE_SPARROW as i32]
        ),
        Err(GlError::InvalidEnum)
    );
    ctx.light_model(
        GL_FIXEDGL_SPECULAR_MODEL,
        &[GL_FIXEDGL_TORRANCE_SPARROW as f32],
    )
    .unwrap();
    ctx.light_model_int(GL_FIXEDGL_FRESNEL_MODEL, &[GL_FIXEDGL_FRESNEL_EXACT as i32])
        .unwrap();
    assert_eq!(
        int(&ctx, GL_FIXEDGL_SPECULAR_MODEL),
        GL_FIXEDGL_TORRANCE_SPARROW
    );
    assert_eq!(
        int(&ctx, GL_FIXEDGL_FRESNEL_MODEL),
        GL_FIXEDGL_FRESNEL_EXACT
    );
    // Materials: defaults, clamping, per face, queries.
    let material = |ctx: &Context, face: GLenum, pname: GLenum| {
        ctx.get_material(face, pname).unwrap().as_slice()[0]
    };
    assert_eq!(material(&ctx, GL_FRONT, GL_FIXEDGL_ROUGHNESS), 0.3);
    assert_eq!(material(&ctx, GL_BACK, GL_FIXEDGL_FRESNEL_F0), 0.04);
    for (value, roughness) in [
        (5.0, 1.0),
        (0.0, 1e-4),
        (-2.0, 1e-4),
        (f32::NAN, 1e-4),
        (0.5, 0.5),
    ] {
        ctx.material(GL_FRONT, GL_FIXEDGL_ROUGHNESS, &[value])
            .unwrap();
        assert_eq!(material(&ctx, GL_FRONT, GL_FIXEDGL_ROUGHNESS), roughness);
    }
    assert_eq!(material(&ctx, GL_BACK, GL_FIXEDGL_ROUGHNESS), 0.3);
    for (value, f0) in [(2.0, 1.0), (-1.0, 0.0), (f32::NAN, 0.0), (0.25, 0.25)] {
        ctx.material(GL_BACK, GL_FIXEDGL_FRESNEL_F0, &[value])
            .unwrap();
        assert_eq!(material(&ctx, GL_BACK, GL_FIXEDGL_FRESNEL_F0), f0);
    }
    ctx.material_int(GL_FRONT_AND_BACK, GL_FIXEDGL_ROUGHNESS, &[1])
        .unwrap();
    assert_eq!(
        ctx.get_material_int(GL_BACK, GL_FIXEDGL_ROUGHNESS)
            .unwrap()
            .as_slice(),
        &[1]
    );
    // glColorMaterial does not track them.
    assert_eq!(
        ctx.color_material(GL_FRONT, GL_FIXEDGL_ROUGHNESS),
        Err(GlError::InvalidEnum)
    );
    // GL_LIGHTING_BIT saves and restores all of it, with the shade model.
    ctx.push_attrib(GL_LIGHTING_BIT).unwrap();
    ctx.shade_model(GL_FLAT).unwrap();
    ctx.light_model_int(GL_FIXEDGL_SPECULAR_MODEL, &[GL_FIXEDGL_BLINN_PHONG as i32])
        .unwrap();
    ctx.material(GL_FRONT, GL_FIXEDGL_ROUGHNESS, &[0.7])
        .unwrap();
    ctx.pop_attrib().unwrap();
    assert_eq!(int(&ctx, GL_SHADE_MODEL), GL_PHONG_WIN);
    assert_eq!(
        int(&ctx, GL_FIXEDGL_SPECULAR_MODEL),
        GL_FIXEDGL_TORRANCE_SPARROW
    );
    assert_eq!(material(&ctx, GL_FRONT, GL_FIXEDGL_ROUGHNESS), 1.0);
    // GL_HINT_BIT.
    ctx.push_attrib(GL_HINT_BIT).unwrap();
    ctx.hint(GL_PHONG_HINT_WIN, GL_FASTEST).unwrap();
    ctx.pop_attrib().unwrap();
    assert_eq!(int(&ctx, GL_PHONG_HINT_WIN), GL_NICEST);
}

#[test]
fn display_lists_compile_the_new_state() {
    let mut ctx = Context::new(4, 4, 24, 8);
    ctx.new_list(1, GL_COMPILE).unwrap();
    for command in [
        Command::ShadeModel(GL_PHONG_WIN),
        Command::Hint(GL_PHONG_HINT_WIN, GL_FASTEST),
        Command::LightModelInt(
            GL_FIXEDGL_SPECULAR_MODEL,
            [GL_FIXEDGL_TORRANCE_SPARROW as i32, 0, 0, 0],
        ),
        Command::LightModel(
            GL_FIXEDGL_FRESNEL_MODEL,
            [GL_FIXEDGL_FRESNEL_EXACT as f32, 0.0, 0.0, 0.0],
        ),
        Command::Material(GL_BACK, GL_FIXEDGL_ROUGHNESS, [0.125, 0.0, 0.0, 0.0]),
        Command::Material(GL_FRONT, GL_FIXEDGL_FRESNEL_F0, [3.0, 0.0, 0.0, 0.0]),
    ] {
        ctx.submit(command).unwrap();
    }
    ctx.end_list().unwrap();
    // Compiling changed nothing.
    assert_eq!(ctx.state.shade_model, GL_SMOOTH);
    assert_eq!(ctx.state.lighting.materials[1].roughness, 0.3);
    ctx.submit(Command::CallList(1)).unwrap();
    let l = &ctx.state.lighting;
    assert_eq!(ctx.state.shade_model, GL_PHONG_WIN);
    assert_eq!(
        l.model.specular_model,
        fixedgl::state::lighting::SpecularModel::TorranceSparrow
    );
    assert_eq!(l.model.fresnel, FresnelModel::Exact);
    assert_eq!(l.materials[1].roughness, 0.125);
    assert_eq!(l.materials[0].fresnel_f0, 1.0);
    assert_eq!(
        ctx.get(GL_PHONG_HINT_WIN).unwrap().as_slice()[0] as u32,
        GL_FASTEST
    );
}

/// glMaterial between glBegin and glEnd: each triangle is lit with the materials of its
/// provoking (last) vertex, as if it had been drawn alone with them.
#[test]
fn in_batch_material_changes_apply_per_triangle() {
    let setup = |ctx: &mut Context| {
        ctx.set_enabled(GL_LIGHTING, true).unwrap();
        ctx.set_enabled(GL_LIGHT0, true).unwrap();
        ctx.light(GL_LIGHT0, GL_POSITION, &[0.0, 0.0, 1.0, 1.0])
            .unwrap();
        ctx.material(GL_FRONT, GL_SPECULAR, &[1.0; 4]).unwrap();
        ctx.material(GL_FRONT, GL_SHININESS, &[30.0]).unwrap();
        ctx.shade_model(GL_PHONG_WIN).unwrap();
    };
    let left = [[-0.9, -0.9, -0.5], [-0.1, -0.9, -0.5], [-0.5, 0.9, -0.5]];
    let right = [[0.1, -0.9, -0.5], [0.9, -0.9, -0.5], [0.5, 0.9, -0.5]];
    let red = [0.8, 0.1, 0.1, 1.0];
    let blue = [0.1, 0.1, 0.8, 1.0];
    let triangle = |ctx: &mut Context, t: &[[f32; 3]; 3]| {
        for p in t {
            ctx.normal([p[0] * 0.5, p[1] * 0.5, 1.0]);
            ctx.vertex(p[0], p[1], p[2], 1.0);
        }
    };
    let mut batched = context();
    setup(&mut batched);
    batched.begin(GL_TRIANGLES).unwrap();
    batched.material(GL_FRONT, GL_DIFFUSE, &red).unwrap();
    triangle(&mut batched, &left);
    batched.material(GL_FRONT, GL_DIFFUSE, &blue).unwrap();
    batched
        .material(GL_FRONT, GL_FIXEDGL_ROUGHNESS, &[0.2])
        .unwrap();
    triangle(&mut batched, &right);
    batched.end().unwrap();

    let mut separate = context();
    setup(&mut separate);
    separate.material(GL_FRONT, GL_DIFFUSE, &red).unwrap();
    separate.begin(GL_TRIANGLES).unwrap();
    triangle(&mut separate, &left);
    separate.end().unwrap();
    separate.material(GL_FRONT, GL_DIFFUSE, &blue).unwrap();
    separate
        .material(GL_FRONT, GL_FIXEDGL_ROUGHNESS, &[0.2])
        .unwrap();
    separate.begin(GL_TRIANGLES).unwrap();
    triangle(&mut separate, &right);
    separate.end().unwrap();

    let (a, b) = (pixels(&mut batched), pixels(&mut separate));
    let reddish = a.iter().filter(|p| p[0] > 2 * p[2]).count();
    let bluish = a.iter().filter(|p| p[2] > 2 * p[0] && p[2] > 120).count();
    assert!(reddish > 200 && bluish > 200, "{reddish} {bluish}");
    assert!(a == b);
}
