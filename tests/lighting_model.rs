//! The lighting model checked three ways: a double-precision model of the GL equation plus
//! Mesa 22.3's rules (written from the reference, §2-§3, not from our f32 code) compared with
//! `light_vertices` over many random scenes; the specialised path compared bit for bit with
//! the general one; and unit tests of defaults, range checks, integer conversions and quirks.

// The model is written index-wise, like the equations it transcribes.
#![allow(clippy::needless_range_loop)]

use fixedgl::Context;
use fixedgl::context::GlError;
use fixedgl::enums::*;
use fixedgl::pipeline::lighting::{
    light_vertices, light_vertices_general, lighting_plan, pow_llvmpipe,
};
use fixedgl::pipeline::{ClipVertex, ObjVertex};
use fixedgl::state::lighting::{float_to_int_color, int_to_float_color};
use glam::{DMat3, DMat4, DVec3, DVec4, Mat4, Vec3};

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
    fn chance(&mut self, p: f32) -> bool {
        self.unit() < p
    }
    fn color(&mut self, hi: f32) -> [f32; 4] {
        [
            self.range(0.0, hi),
            self.range(0.0, hi),
            self.range(0.0, hi),
            self.range(0.0, 1.0),
        ]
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

/// Round-half-even of c*255 (in the precision given), after clamping.
fn to_u8_f32(c: f32) -> u8 {
    (c.clamp(0.0, 1.0) * 255.0).round_ties_even() as u8
}
fn to_u8_f64(c: f64) -> u8 {
    (c.clamp(0.0, 1.0) * 255.0).round_ties_even() as u8
}

#[derive(Clone, Copy)]
struct ModelLight {
    ambient: [f64; 4],
    diffuse: [f64; 4],
    specular: [f64; 4],
    position: DVec4,
    spot_direction: DVec3,
    exponent: f64,
    cutoff: f64,
    attenuation: [f64; 3],
}

#[derive(Clone, Copy)]
struct ModelMaterial {
    ambient: [f64; 4],
    diffuse: [f64; 4],
    specular: [f64; 4],
    emission: [f64; 4],
    shininess: f64,
}

struct Scene {
    lights: Vec<ModelLight>,
    materials: [ModelMaterial; 2],
    global_ambient: [f64; 4],
    local_viewer: bool,
    two_side: bool,
    separate: bool,
    /// (face mask [front, back], ambient, diffuse, specular, emission) fed by the colour.
    color_material: Option<([bool; 2], [bool; 4])>,
    normalize: bool,
    rescale: bool,
    modelview: DMat4,
}

fn d4(c: [f32; 4]) -> [f64; 4] {
    c.map(f64::from)
}

/// The model: returns (front, back, front specular, back specular) per vertex.
fn model_vertex(
    scene: &Scene,
    position: [f32; 4],
    normal: [f32; 3],
    color: [f32; 4],
) -> [[f64; 4]; 4] {
    let m = scene.modelview;
    let eye4 = m * DVec4::new(
        position[0] as f64,
        position[1] as f64,
        position[2] as f64,
        position[3] as f64,
    );
    let eye = eye4.truncate();
    let inv3 = DMat3::from_mat4(m).inverse();
    let mut n = inv3.transpose() * DVec3::new(normal[0] as f64, normal[1] as f64, normal[2] as f64);
    if scene.normalize {
        n = n.normalize();
    } else if scene.rescale {
        let row = inv3.row(2);
        n *= 1.0 / row.length();
    }
    let shininess_zero = scene.materials[0].shininess == 0.0
        && (!scene.two_side || scene.materials[1].shininess == 0.0);
    let mut outputs = [[0.0; 4]; 4];
    let faces = if scene.two_side { 2 } else { 1 };
    for face in 0..faces {
        let mut mat = scene.materials[face];
        if let Some((mask, which)) = scene.color_material
            && mask[face]
        {
            let c = d4(color);
            if which[0] {
                mat.ambient = c;
            }
            if which[1] {
                mat.diffuse = c;
            }
            if which[2] {
                mat.specular = c;
            }
            if which[3] {
                mat.emission = c;
            }
        }
        let nf = if face == 0 { n } else { -n };
        let mut c = [0.0f64; 3];
        let mut s = [0.0f64; 3];
        for k in 0..3 {
            c[k] = mat.emission[k] + scene.global_ambient[k] * mat.ambient[k];
        }
        for light in &scene.lights {
            let p = light.position;
            let (vp, mut att, positional) = if p.w == 0.0 {
                (p.truncate().normalize(), 1.0, false)
            } else {
                let v = p.truncate() / p.w - eye;
                let d = v.length();
                let [kc, kl, kq] = light.attenuation;
                (v / d, 1.0 / (kc + kl * d + kq * d * d), true)
            };
            let attenuated = positional && light.attenuation != [1.0, 0.0, 0.0];
            let spot = light.cutoff != 180.0;
            if spot {
                let sd = -vp.dot(light.spot_direction.normalize());
                let cos = (light.cutoff.to_radians()).cos().max(0.0);
                att *= if sd > cos {
                    sd.abs().powf(light.exponent)
                } else {
                    0.0
                };
            }
            let d = nf.dot(vp);
            let diffuse = d.max(0.0);
            let specular = if shininess_zero {
                if attenuated || spot {
                    // Mesa's replicated dots: the exponent is n·VP itself.
                    if d > 0.0 { d.powf(d.min(128.0)) } else { 0.0 }
                } else if d > 0.0 {
                    1.0
                } else {
                    0.0
                }
            } else {
                let h = if scene.local_viewer {
                    (vp - eye.normalize()).normalize()
                } else {
                    (vp + DVec3::Z).normalize()
                };
                let nh = nf.dot(h);
                // Powers beyond f32 range are infinite in the vertex program (0 × inf = NaN,
                // which the clamp turns into 0).
                let f32_range = |x: f64| {
                    if x > f32::MAX as f64 {
                        f64::INFINITY
                    } else {
                        x
                    }
                };
                if d > 0.0 && nh > 0.0 {
                    f32_range(nh.powf(mat.shininess))
                } else {
                    0.0
                }
            };
            for k in 0..3 {
                c[k] += att
                    * (light.ambient[k] * mat.ambient[k]
                        + diffuse * light.diffuse[k] * mat.diffuse[k]);
                s[k] += att * specular * light.specular[k] * mat.specular[k];
            }
        }
        let alpha = mat.diffuse[3];
        let clamp = |x: f64| if x.is_nan() { 0.0 } else { x.clamp(0.0, 1.0) };
        if scene.separate {
            outputs[face] = [clamp(c[0]), clamp(c[1]), clamp(c[2]), clamp(alpha)];
            outputs[face + 2] = [clamp(s[0]), clamp(s[1]), clamp(s[2]), 1.0];
        } else {
            outputs[face] = [
                clamp(c[0] + s[0]),
                clamp(c[1] + s[1]),
                clamp(c[2] + s[2]),
                clamp(alpha),
            ];
        }
    }
    if !scene.two_side {
        outputs[1] = outputs[0];
        outputs[3] = outputs[2];
    }
    outputs
}

/// A random scene, set up in both a Context and the model.
fn random_scene(rng: &mut Rng) -> (Context, Scene) {
    let mut ctx = Context::new(16, 16, 24, 8);
    ctx.state.lighting.set_cap(GL_LIGHTING, true);
    // Modelview: rotation + translation, sometimes a uniform or non-uniform scale.
    let axis = Vec3::from(rng.direction());
    let mut mv = Mat4::from_translation(Vec3::new(
        rng.range(-1.0, 1.0),
        rng.range(-1.0, 1.0),
        rng.range(-6.0, -3.0),
    )) * Mat4::from_axis_angle(axis, rng.range(0.0, core::f32::consts::TAU));
    let scaled = rng.chance(0.25);
    if scaled {
        let s = rng.range(0.5, 2.0);
        mv *= if rng.chance(0.5) {
            Mat4::from_scale(Vec3::splat(s))
        } else {
            Mat4::from_scale(Vec3::new(s, 1.0, 1.3))
        };
    }
    if rng.chance(0.2) {
        mv = Mat4::IDENTITY;
    }
    // Lights are specified under a different (random rotation) modelview.
    let light_mv = Mat4::from_axis_angle(
        Vec3::from(rng.direction()),
        rng.range(0.0, core::f32::consts::TAU),
    );
    *ctx.state.matrices.modelview.top_mut() = light_mv;
    let light_mv_d = light_mv.as_dmat4();

    let count = 1 + (rng.next() % 8) as usize;
    let mut lights = Vec::new();
    for i in 0..count {
        let id = GL_LIGHT0 + i as u32;
        ctx.state.lighting.set_cap(id, true);
        let ambient = rng.color(0.3);
        let diffuse = rng.color(0.8);
        let specular = rng.color(1.0);
        let kind = rng.next() % 5;
        let position = if kind == 0 || kind == 4 && rng.chance(0.5) {
            let d = rng.direction();
            [d[0], d[1], d[2], 0.0]
        } else {
            let w = if rng.chance(0.2) {
                rng.range(0.5, 2.0)
            } else {
                1.0
            };
            [
                rng.range(-4.0, 4.0) * w,
                rng.range(-4.0, 4.0) * w,
                rng.range(-4.0, 4.0) * w,
                w,
            ]
        };
        let attenuation = if kind == 2 || kind == 3 {
            [
                rng.range(0.2, 1.5),
                rng.range(0.0, 0.5),
                rng.range(0.0, 0.2),
            ]
        } else {
            [1.0, 0.0, 0.0]
        };
        let (cutoff, exponent, spot_dir) = if kind >= 3 {
            let cutoff = if rng.chance(0.1) {
                90.0
            } else {
                rng.range(10.0, 89.0)
            };
            let exponent = if rng.chance(0.2) {
                0.0
            } else {
                rng.range(0.0, 128.0)
            };
            (cutoff, exponent, rng.direction())
        } else {
            (180.0, 0.0, [0.0, 0.0, -1.0])
        };
        ctx.light(id, GL_AMBIENT, &ambient).unwrap();
        ctx.light(id, GL_DIFFUSE, &diffuse).unwrap();
        ctx.light(id, GL_SPECULAR, &specular).unwrap();
        ctx.light(id, GL_POSITION, &position).unwrap();
        ctx.light(id, GL_SPOT_DIRECTION, &spot_dir).unwrap();
        ctx.light(id, GL_SPOT_CUTOFF, &[cutoff]).unwrap();
        ctx.light(id, GL_SPOT_EXPONENT, &[exponent]).unwrap();
        ctx.light(id, GL_CONSTANT_ATTENUATION, &[attenuation[0]])
            .unwrap();
        ctx.light(id, GL_LINEAR_ATTENUATION, &[attenuation[1]])
            .unwrap();
        ctx.light(id, GL_QUADRATIC_ATTENUATION, &[attenuation[2]])
            .unwrap();
        lights.push(ModelLight {
            ambient: d4(ambient),
            diffuse: d4(diffuse),
            specular: d4(specular),
            position: light_mv_d * DVec4::from(position.map(f64::from)),
            spot_direction: DMat3::from_mat4(light_mv_d) * DVec3::from(spot_dir.map(f64::from)),
            exponent: exponent as f64,
            cutoff: cutoff as f64,
            attenuation: attenuation.map(f64::from),
        });
    }
    *ctx.state.matrices.modelview.top_mut() = mv;

    let mut materials = [ModelMaterial {
        ambient: [0.0; 4],
        diffuse: [0.0; 4],
        specular: [0.0; 4],
        emission: [0.0; 4],
        shininess: 0.0,
    }; 2];
    for (face, gl_face) in [GL_FRONT, GL_BACK].into_iter().enumerate() {
        let ambient = rng.color(0.5);
        let diffuse = rng.color(0.7);
        let specular = if rng.chance(0.15) {
            [0.0, 0.0, 0.0, 1.0]
        } else {
            rng.color(0.6)
        };
        let emission = rng.color(0.2);
        let shininess = if rng.chance(0.25) {
            0.0
        } else {
            rng.range(0.0, 128.0)
        };
        ctx.material(gl_face, GL_AMBIENT, &ambient).unwrap();
        ctx.material(gl_face, GL_DIFFUSE, &diffuse).unwrap();
        ctx.material(gl_face, GL_SPECULAR, &specular).unwrap();
        ctx.material(gl_face, GL_EMISSION, &emission).unwrap();
        ctx.material(gl_face, GL_SHININESS, &[shininess]).unwrap();
        materials[face] = ModelMaterial {
            ambient: d4(ambient),
            diffuse: d4(diffuse),
            specular: d4(specular),
            emission: d4(emission),
            shininess: shininess as f64,
        };
    }
    let global_ambient = rng.color(0.3);
    ctx.light_model(GL_LIGHT_MODEL_AMBIENT, &global_ambient)
        .unwrap();
    let local_viewer = rng.chance(0.4);
    let two_side = rng.chance(0.4);
    let separate = rng.chance(0.4);
    ctx.light_model(GL_LIGHT_MODEL_LOCAL_VIEWER, &[local_viewer as i32 as f32])
        .unwrap();
    ctx.light_model(GL_LIGHT_MODEL_TWO_SIDE, &[two_side as i32 as f32])
        .unwrap();
    let control = if separate {
        GL_SEPARATE_SPECULAR_COLOR
    } else {
        GL_SINGLE_COLOR
    };
    ctx.light_model(GL_LIGHT_MODEL_COLOR_CONTROL, &[control as f32])
        .unwrap();
    let color_material = if rng.chance(0.3) {
        let faces = [GL_FRONT, GL_BACK, GL_FRONT_AND_BACK][(rng.next() % 3) as usize];
        let modes = [
            GL_AMBIENT,
            GL_DIFFUSE,
            GL_SPECULAR,
            GL_EMISSION,
            GL_AMBIENT_AND_DIFFUSE,
        ];
        let mode = modes[(rng.next() % 5) as usize];
        ctx.color_material(faces, mode).unwrap();
        ctx.state.lighting.set_cap(GL_COLOR_MATERIAL, true);
        let mask = [faces != GL_BACK, faces != GL_FRONT];
        let which = [
            mode == GL_AMBIENT || mode == GL_AMBIENT_AND_DIFFUSE,
            mode == GL_DIFFUSE || mode == GL_AMBIENT_AND_DIFFUSE,
            mode == GL_SPECULAR,
            mode == GL_EMISSION,
        ];
        Some((mask, which))
    } else {
        None
    };
    let normalize = rng.chance(0.5);
    let rescale = !normalize && scaled && rng.chance(0.7);
    ctx.state.lighting.set_cap(GL_NORMALIZE, normalize);
    ctx.state.lighting.set_cap(GL_RESCALE_NORMAL, rescale);
    let scene = Scene {
        lights,
        materials,
        global_ambient: d4(global_ambient),
        local_viewer,
        two_side,
        separate,
        color_material,
        normalize,
        rescale,
        modelview: mv.as_dmat4(),
    };
    (ctx, scene)
}

fn random_vertices(rng: &mut Rng, n: usize, unit_normals: bool) -> Vec<ObjVertex> {
    (0..n)
        .map(|_| {
            let d = rng.direction();
            let len = if unit_normals {
                1.0
            } else {
                rng.range(0.3, 2.0)
            };
            ObjVertex {
                position: [
                    rng.range(-1.5, 1.5),
                    rng.range(-1.5, 1.5),
                    rng.range(-1.5, 1.5),
                    1.0,
                ],
                color: rng.color(1.0),
                normal: [d[0] * len, d[1] * len, d[2] * len],
            }
        })
        .collect()
}

#[test]
fn random_scenes_match_the_double_model() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let (mut vertices_total, mut identical, mut max_diff) = (0usize, 0usize, 0i32);
    let mut worst = String::new();
    for scene_index in 0..2000 {
        let (ctx, scene) = random_scene(&mut rng);
        let vertices = random_vertices(&mut rng, 200, !scene.normalize);
        let mut out = vec![ClipVertex::default(); vertices.len()];
        light_vertices(&ctx.state, &vertices, &[], &mut out);
        for (v, o) in vertices.iter().zip(&out) {
            let expect = model_vertex(&scene, v.position, v.normal, v.color);
            let got = [o.color[0], o.color[1], o.specular[0], o.specular[1]];
            let used = [
                true,
                scene.two_side,
                scene.separate,
                scene.separate && scene.two_side,
            ];
            let mut diff = 0;
            for k in 0..4 {
                if !used[k] {
                    continue;
                }
                for ch in 0..4 {
                    let d = (to_u8_f32(got[k][ch]) as i32 - to_u8_f64(expect[k][ch]) as i32).abs();
                    if d > diff {
                        diff = d;
                    }
                }
            }
            vertices_total += 1;
            if diff == 0 {
                identical += 1;
            }
            if diff > max_diff {
                max_diff = diff;
                worst = format!("scene {scene_index}: got {got:?} expected {expect:?}");
            }
        }
    }
    let percent = 100.0 * identical as f64 / vertices_total as f64;
    println!(
        "lighting model: {vertices_total} vertices, {percent:.4}% identical, max diff {max_diff}"
    );
    if max_diff > 0 {
        println!("worst: {worst}");
    }
    assert!(percent >= 99.99, "only {percent}% identical");
    assert!(max_diff <= 1, "max diff {max_diff}: {worst}");
}

fn bits(out: &[ClipVertex]) -> Vec<u32> {
    out.iter()
        .flat_map(|o| {
            o.color
                .iter()
                .chain(o.specular.iter())
                .flatten()
                .map(|c| c.to_bits())
        })
        .collect()
}

fn check_paths_agree(ctx: &Context, vertices: &[ObjVertex], what: &str) {
    let mut fast = vec![ClipVertex::default(); vertices.len()];
    let mut general = vec![ClipVertex::default(); vertices.len()];
    light_vertices(&ctx.state, vertices, &[], &mut fast);
    light_vertices_general(&ctx.state, vertices, &[], &mut general);
    assert_eq!(bits(&fast), bits(&general), "{what}");
}

#[test]
fn specialised_paths_equal_the_general_path() {
    let mut rng = Rng(12345);
    // Random scenes of every kind.
    for _ in 0..200 {
        let (ctx, scene) = random_scene(&mut rng);
        let vertices = random_vertices(&mut rng, 50, !scene.normalize);
        check_paths_agree(&ctx, &vertices, "random scene");
    }
    // Named cases.
    let vertices = random_vertices(&mut rng, 100, true);
    let base = || {
        let mut ctx = Context::new(4, 4, 24, 8);
        ctx.state.lighting.set_cap(GL_LIGHTING, true);
        ctx
    };
    // Disabled lights between enabled ones; directional without attenuation; infinite viewer
    // with the per-light constant half vector.
    let mut ctx = base();
    for i in [0, 3, 6] {
        ctx.state.lighting.set_cap(GL_LIGHT0 + i, true);
        ctx.light(GL_LIGHT0 + i, GL_DIFFUSE, &[0.5, 0.6, 0.7, 1.0])
            .unwrap();
        ctx.light(GL_LIGHT0 + i, GL_SPECULAR, &[0.5, 0.6, 0.7, 1.0])
            .unwrap();
        ctx.light(GL_LIGHT0 + i, GL_POSITION, &[i as f32 - 3.0, 1.0, 2.0, 0.0])
            .unwrap();
    }
    ctx.material(GL_FRONT, GL_SPECULAR, &[0.8, 0.8, 0.8, 1.0])
        .unwrap();
    ctx.material(GL_FRONT, GL_SHININESS, &[30.0]).unwrap();
    assert!(lighting_plan(&ctx.state, &[]).directional_infinite);
    check_paths_agree(
        &ctx,
        &vertices,
        "disabled lights, directional, infinite viewer",
    );
    // Black lights (skipped entirely) next to a lit one.
    ctx.light(GL_LIGHT3, GL_DIFFUSE, &[0.0, 0.0, 0.0, 1.0])
        .unwrap();
    ctx.light(GL_LIGHT3, GL_SPECULAR, &[0.0, 0.0, 0.0, 1.0])
        .unwrap();
    assert_eq!(lighting_plan(&ctx.state, &[]).active_count, 2);
    check_paths_agree(&ctx, &vertices, "black light");
    // Zero specular material: the half vector and pow are skipped.
    ctx.material(GL_FRONT, GL_SPECULAR, &[0.0, 0.0, 0.0, 1.0])
        .unwrap();
    check_paths_agree(&ctx, &vertices, "zero specular");
    // Two-sided, local viewer, positional.
    ctx.light_model(GL_LIGHT_MODEL_TWO_SIDE, &[1.0]).unwrap();
    ctx.light_model(GL_LIGHT_MODEL_LOCAL_VIEWER, &[1.0])
        .unwrap();
    ctx.light(GL_LIGHT0, GL_POSITION, &[1.0, 2.0, 3.0, 1.0])
        .unwrap();
    check_paths_agree(&ctx, &vertices, "two-sided local viewer positional");
}

#[test]
fn material_changes_inside_begin_end_apply_per_vertex() {
    let mut ctx = Context::new(4, 4, 24, 8);
    ctx.state.lighting.set_cap(GL_LIGHTING, true);
    ctx.state.lighting.set_cap(GL_LIGHT0, true);
    ctx.begin(GL_POINTS).unwrap();
    ctx.vertex(0.0, 0.0, 0.0, 1.0);
    ctx.material(GL_FRONT, GL_EMISSION, &[1.0, 0.0, 0.0, 1.0])
        .unwrap();
    ctx.material(GL_FRONT, GL_DIFFUSE, &[0.0, 0.0, 0.0, 0.5])
        .unwrap();
    ctx.vertex(0.0, 0.0, 0.0, 1.0);
    let changes = ctx.material_changes.clone();
    let batch = ctx.batch.clone();
    assert_eq!(changes.len(), 2);
    assert_eq!(changes[0].vertex, 1);
    let mut out = vec![ClipVertex::default(); 2];
    light_vertices(&ctx.state, &batch, &changes, &mut out);
    // Vertex 0: default material, n·L = 1: 0.2*0.2 + 0.8 = 0.84.
    assert!((out[0].color[0][0] - 0.84).abs() < 1e-6);
    // Vertex 1: emission red + ambient 0.04, no diffuse, alpha from diffuse.
    assert!((out[1].color[0][0] - 1.0).abs() < 1e-6);
    assert!((out[1].color[0][1] - 0.04).abs() < 1e-6);
    assert_eq!(out[1].color[0][3], 0.5);
    let mut general = vec![ClipVertex::default(); 2];
    light_vertices_general(&ctx.state, &batch, &changes, &mut general);
    assert_eq!(bits(&out), bits(&general));
    ctx.end().unwrap();
    // After the batch the material is the last one set.
    assert_eq!(
        ctx.get_material(GL_FRONT, GL_EMISSION).unwrap().as_slice(),
        &[1.0, 0.0, 0.0, 1.0]
    );
}

#[test]
fn defaults_follow_the_spec() {
    let ctx = Context::new(4, 4, 24, 8);
    let l = &ctx.state.lighting;
    assert!(!l.enabled && !l.normalize && !l.rescale_normal && !l.color_material.enabled);
    for i in 0..8u32 {
        let id = GL_LIGHT0 + i;
        assert_eq!(l.cap(id), Some(false));
        let on = if i == 0 {
            [1.0; 4]
        } else {
            [0.0, 0.0, 0.0, 1.0]
        };
        assert_eq!(
            ctx.get_light(id, GL_AMBIENT).unwrap().as_slice(),
            &[0.0, 0.0, 0.0, 1.0]
        );
        assert_eq!(ctx.get_light(id, GL_DIFFUSE).unwrap().as_slice(), &on);
        assert_eq!(ctx.get_light(id, GL_SPECULAR).unwrap().as_slice(), &on);
        assert_eq!(
            ctx.get_light(id, GL_POSITION).unwrap().as_slice(),
            &[0.0, 0.0, 1.0, 0.0]
        );
        assert_eq!(
            ctx.get_light(id, GL_SPOT_DIRECTION).unwrap().as_slice(),
            &[0.0, 0.0, -1.0]
        );
        assert_eq!(
            ctx.get_light(id, GL_SPOT_EXPONENT).unwrap().as_slice(),
            &[0.0]
        );
        assert_eq!(
            ctx.get_light(id, GL_SPOT_CUTOFF).unwrap().as_slice(),
            &[180.0]
        );
        assert_eq!(
            ctx.get_light(id, GL_CONSTANT_ATTENUATION)
                .unwrap()
                .as_slice(),
            &[1.0]
        );
        assert_eq!(
            ctx.get_light(id, GL_LINEAR_ATTENUATION).unwrap().as_slice(),
            &[0.0]
        );
        assert_eq!(
            ctx.get_light(id, GL_QUADRATIC_ATTENUATION)
                .unwrap()
                .as_slice(),
            &[0.0]
        );
    }
    for face in [GL_FRONT, GL_BACK] {
        assert_eq!(
            ctx.get_material(face, GL_AMBIENT).unwrap().as_slice(),
            &[0.2, 0.2, 0.2, 1.0]
        );
        assert_eq!(
            ctx.get_material(face, GL_DIFFUSE).unwrap().as_slice(),
            &[0.8, 0.8, 0.8, 1.0]
        );
        assert_eq!(
            ctx.get_material(face, GL_SPECULAR).unwrap().as_slice(),
            &[0.0, 0.0, 0.0, 1.0]
        );
        assert_eq!(
            ctx.get_material(face, GL_EMISSION).unwrap().as_slice(),
            &[0.0, 0.0, 0.0, 1.0]
        );
        assert_eq!(
            ctx.get_material(face, GL_SHININESS).unwrap().as_slice(),
            &[0.0]
        );
        assert_eq!(
            ctx.get_material(face, GL_COLOR_INDEXES).unwrap().as_slice(),
            &[0.0, 1.0, 1.0]
        );
    }
    let get = |p| l.get_lighting_value(p).unwrap().as_slice().to_vec();
    assert_eq!(
        get(GL_LIGHT_MODEL_AMBIENT),
        vec![0.2f32 as f64, 0.2f32 as f64, 0.2f32 as f64, 1.0]
    );
    assert_eq!(get(GL_LIGHT_MODEL_LOCAL_VIEWER), vec![0.0]);
    assert_eq!(get(GL_LIGHT_MODEL_TWO_SIDE), vec![0.0]);
    assert_eq!(
        get(GL_LIGHT_MODEL_COLOR_CONTROL),
        vec![GL_SINGLE_COLOR as f64]
    );
    assert_eq!(get(GL_COLOR_MATERIAL_FACE), vec![GL_FRONT_AND_BACK as f64]);
    assert_eq!(
        get(GL_COLOR_MATERIAL_PARAMETER),
        vec![GL_AMBIENT_AND_DIFFUSE as f64]
    );
    assert_eq!(get(GL_MAX_LIGHTS), vec![8.0]);
    assert_eq!(l.get_lighting_value(GL_SHADE_MODEL), None);
    assert_eq!(l.cap(GL_DEPTH_TEST), None);
}

#[test]
fn range_and_enum_checks() {
    let mut ctx = Context::new(4, 4, 24, 8);
    let before = ctx.state.lighting.clone();
    assert_eq!(
        ctx.light(GL_LIGHT0, GL_SPOT_EXPONENT, &[128.5]),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        ctx.light(GL_LIGHT0, GL_SPOT_EXPONENT, &[-1.0]),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        ctx.light(GL_LIGHT0, GL_SPOT_CUTOFF, &[90.5]),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        ctx.light(GL_LIGHT0, GL_SPOT_CUTOFF, &[179.0]),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        ctx.light(GL_LIGHT0, GL_SPOT_CUTOFF, &[-0.5]),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        ctx.light(GL_LIGHT0, GL_LINEAR_ATTENUATION, &[-0.1]),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        ctx.light(GL_LIGHT0 + 8, GL_AMBIENT, &[0.0; 4]),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        ctx.light(GL_LIGHT0, GL_SHININESS, &[0.0; 4]),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        ctx.material(GL_FRONT, GL_SHININESS, &[129.0]),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        ctx.material(GL_FRONT, GL_SHININESS, &[-1.0]),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        ctx.material(GL_LEFT_FACE_FOR_TEST, GL_AMBIENT, &[0.0; 4]),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        ctx.material(GL_FRONT, GL_POSITION, &[0.0; 4]),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        ctx.light_model(GL_LIGHT_MODEL_COLOR_CONTROL, &[1.0]),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        ctx.light_model(GL_AMBIENT, &[0.0; 4]),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        ctx.color_material(GL_FRONT, GL_SHININESS),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        ctx.color_material(GL_FRONT_AND_BACK + 1, GL_AMBIENT),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        ctx.get_material(GL_FRONT_AND_BACK, GL_AMBIENT),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(ctx.state.lighting, before);
    // Accepted edges.
    ctx.light(GL_LIGHT0, GL_SPOT_EXPONENT, &[128.0]).unwrap();
    ctx.light(GL_LIGHT0, GL_SPOT_CUTOFF, &[90.0]).unwrap();
    ctx.light(GL_LIGHT0, GL_SPOT_CUTOFF, &[0.0]).unwrap();
    ctx.light(GL_LIGHT0, GL_SPOT_CUTOFF, &[180.0]).unwrap();
    ctx.material(GL_FRONT_AND_BACK, GL_SHININESS, &[128.0])
        .unwrap();
    ctx.material(GL_FRONT_AND_BACK, GL_COLOR_INDEXES, &[1.0, 2.0, 3.0])
        .unwrap();
    assert_eq!(
        ctx.get_material(GL_BACK, GL_COLOR_INDEXES)
            .unwrap()
            .as_slice(),
        &[1.0, 2.0, 3.0]
    );
    // Inside glBegin/glEnd only glMaterial is allowed.
    ctx.begin(GL_TRIANGLES).unwrap();
    assert_eq!(
        ctx.light(GL_LIGHT0, GL_AMBIENT, &[0.0; 4]),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        ctx.light_model(GL_LIGHT_MODEL_TWO_SIDE, &[1.0]),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        ctx.color_material(GL_FRONT, GL_AMBIENT),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        ctx.get_light(GL_LIGHT0, GL_AMBIENT),
        Err(GlError::InvalidOperation)
    );
    assert!(ctx.material(GL_FRONT, GL_AMBIENT, &[0.0; 4]).is_ok());
    ctx.end().unwrap();
}

/// Not a face enum (GL_LEFT), to test INVALID_ENUM.
const GL_LEFT_FACE_FOR_TEST: u32 = 0x0406;

#[test]
fn positions_and_directions_use_the_modelview_at_the_call() {
    let mut ctx = Context::new(4, 4, 24, 8);
    *ctx.state.matrices.modelview.top_mut() =
        Mat4::from_axis_angle(Vec3::X, core::f32::consts::FRAC_PI_2);
    ctx.light(GL_LIGHT0, GL_POSITION, &[0.0, 1.0, 0.0, 0.0])
        .unwrap();
    let p = ctx.get_light(GL_LIGHT0, GL_POSITION).unwrap();
    assert!(
        p.values[0].abs() < 1e-6 && p.values[1].abs() < 1e-6 && (p.values[2] - 1.0).abs() < 1e-6
    );
    *ctx.state.matrices.modelview.top_mut() =
        Mat4::from_scale(Vec3::new(2.0, 3.0, 4.0)) * Mat4::from_translation(Vec3::ONE);
    ctx.light(GL_LIGHT1, GL_SPOT_DIRECTION, &[1.0, 1.0, 1.0])
        .unwrap();
    // The upper 3x3 of M itself (no translation, no inverse).
    assert_eq!(
        ctx.get_light(GL_LIGHT1, GL_SPOT_DIRECTION)
            .unwrap()
            .as_slice(),
        &[2.0, 3.0, 4.0]
    );
    ctx.light(GL_LIGHT1, GL_POSITION, &[0.0, 0.0, 0.0, 1.0])
        .unwrap();
    assert_eq!(
        ctx.get_light(GL_LIGHT1, GL_POSITION).unwrap().as_slice(),
        &[2.0, 3.0, 4.0, 1.0]
    );
}

#[test]
fn integer_conversions() {
    assert_eq!(int_to_float_color(i32::MAX), 1.0);
    assert_eq!(int_to_float_color(i32::MIN), -1.0);
    assert!(int_to_float_color(0).abs() < 1e-9);
    assert_eq!(float_to_int_color(1.0), i32::MAX);
    assert_eq!(float_to_int_color(0.5), 1_073_741_823);
    assert_eq!(float_to_int_color(-1.0), -i32::MAX);
    let mut ctx = Context::new(4, 4, 24, 8);
    ctx.light_int(GL_LIGHT2, GL_DIFFUSE, &[i32::MAX, 0, i32::MIN, i32::MAX])
        .unwrap();
    let d = ctx.get_light(GL_LIGHT2, GL_DIFFUSE).unwrap();
    assert_eq!(d.values[0], 1.0);
    assert_eq!(d.values[2], -1.0);
    assert_eq!(
        ctx.get_light_int(GL_LIGHT2, GL_DIFFUSE).unwrap().values[0],
        i32::MAX
    );
    ctx.light_int(GL_LIGHT2, GL_POSITION, &[1, 2, 3, 1])
        .unwrap();
    assert_eq!(
        ctx.get_light(GL_LIGHT2, GL_POSITION).unwrap().as_slice(),
        &[1.0, 2.0, 3.0, 1.0]
    );
    ctx.light_int(GL_LIGHT2, GL_SPOT_CUTOFF, &[45, 0, 0, 0])
        .unwrap();
    ctx.light(GL_LIGHT2, GL_SPOT_EXPONENT, &[2.75]).unwrap();
    assert_eq!(
        ctx.get_light_int(GL_LIGHT2, GL_SPOT_CUTOFF)
            .unwrap()
            .as_slice(),
        &[45]
    );
    assert_eq!(
        ctx.get_light_int(GL_LIGHT2, GL_SPOT_EXPONENT)
            .unwrap()
            .as_slice(),
        &[2]
    );
    ctx.material(GL_FRONT, GL_SHININESS, &[2.5]).unwrap();
    assert_eq!(
        ctx.get_material_int(GL_FRONT, GL_SHININESS)
            .unwrap()
            .as_slice(),
        &[3]
    );
    ctx.material_int(GL_BACK, GL_SHININESS, &[7, 0, 0, 0])
        .unwrap();
    assert_eq!(
        ctx.get_material(GL_BACK, GL_SHININESS).unwrap().as_slice(),
        &[7.0]
    );
    ctx.material_int(GL_BACK, GL_AMBIENT, &[i32::MAX; 4])
        .unwrap();
    assert_eq!(
        ctx.get_material(GL_BACK, GL_AMBIENT).unwrap().as_slice(),
        &[1.0; 4]
    );
    ctx.light_model_int(
        GL_LIGHT_MODEL_COLOR_CONTROL,
        &[GL_SEPARATE_SPECULAR_COLOR as i32],
    )
    .unwrap();
    assert!(ctx.state.lighting.separate_specular_active() == ctx.state.lighting.enabled);
    ctx.light_model_int(GL_LIGHT_MODEL_AMBIENT, &[0, 0, 0, i32::MAX])
        .unwrap();
    assert_eq!(ctx.state.lighting.model.ambient[3], 1.0);
}

/// One lit vertex at the origin with normal (0,0,1) under the current state.
fn light_one(ctx: &Context, normal: [f32; 3]) -> ClipVertex {
    let v = [ObjVertex {
        position: [0.0, 0.0, 0.0, 1.0],
        color: [1.0; 4],
        normal,
    }];
    let mut out = [ClipVertex::default()];
    light_vertices(&ctx.state, &v, &[], &mut out);
    out[0]
}

#[test]
fn quirk_strict_spot_cutoff() {
    let mut ctx = Context::new(4, 4, 24, 8);
    ctx.state.lighting.set_cap(GL_LIGHTING, true);
    ctx.state.lighting.set_cap(GL_LIGHT0, true);
    ctx.light_model(GL_LIGHT_MODEL_AMBIENT, &[0.0, 0.0, 0.0, 1.0])
        .unwrap();
    // Light on the +z axis shining down -z: the vertex is exactly on the axis (dot = 1).
    ctx.light(GL_LIGHT0, GL_POSITION, &[0.0, 0.0, 2.0, 1.0])
        .unwrap();
    ctx.light(GL_LIGHT0, GL_SPOT_DIRECTION, &[0.0, 0.0, -1.0])
        .unwrap();
    ctx.light(GL_LIGHT0, GL_SPOT_CUTOFF, &[0.0]).unwrap();
    // cos(0) = 1 = dot: not strictly greater, so no light.
    assert_eq!(light_one(&ctx, [0.0, 0.0, 1.0]).color[0][0], 0.0);
    ctx.light(GL_LIGHT0, GL_SPOT_CUTOFF, &[1.0]).unwrap();
    assert!(light_one(&ctx, [0.0, 0.0, 1.0]).color[0][0] > 0.7);
}

#[test]
fn quirk_pow_zero_zero_on_the_general_path() {
    assert_eq!(pow_llvmpipe(0.0, 0.0), 0.0);
    assert_eq!(pow_llvmpipe(0.5, 0.0), 1.0);
    assert!((pow_llvmpipe(0.5, 2.0) - 0.25).abs() < 1e-6);
    let mut ctx = Context::new(4, 4, 24, 8);
    ctx.state.lighting.set_cap(GL_LIGHTING, true);
    ctx.state.lighting.set_cap(GL_LIGHT0, true);
    ctx.light_model(GL_LIGHT_MODEL_AMBIENT, &[0.0, 0.0, 0.0, 1.0])
        .unwrap();
    ctx.material(GL_FRONT_AND_BACK, GL_AMBIENT, &[0.0, 0.0, 0.0, 1.0])
        .unwrap();
    ctx.material(GL_FRONT_AND_BACK, GL_DIFFUSE, &[0.0, 0.0, 0.0, 1.0])
        .unwrap();
    ctx.material(GL_FRONT_AND_BACK, GL_SPECULAR, &[1.0, 1.0, 1.0, 1.0])
        .unwrap();
    // Light along +x, normal halfway between: n·L > 0 but n·h = 0 exactly is hard to hit; use
    // a normal perpendicular to h = normalize((1,0,0) + (0,0,1)) with n·L > 0.
    ctx.light(GL_LIGHT0, GL_POSITION, &[1.0, 0.0, 0.0, 0.0])
        .unwrap();
    let n = [0.6, 0.0, -0.6];
    // Shininess 0 everywhere: degenerate LIT, full specular because n·L > 0.
    assert_eq!(light_one(&ctx, n).color[0][0], 1.0);
    // Front 0, back 10, two-sided: the general path's pow(0, 0) = 0 removes it.
    ctx.light_model(GL_LIGHT_MODEL_TWO_SIDE, &[1.0]).unwrap();
    ctx.material(GL_BACK, GL_SHININESS, &[10.0]).unwrap();
    assert!(!lighting_plan(&ctx.state, &[]).shininess_zero);
    assert_eq!(light_one(&ctx, n).color[0][0], 0.0);
}

#[test]
fn quirk_full_specular_for_shininess_zero() {
    let mut ctx = Context::new(4, 4, 24, 8);
    ctx.state.lighting.set_cap(GL_LIGHTING, true);
    ctx.state.lighting.set_cap(GL_LIGHT0, true);
    ctx.light_model(GL_LIGHT_MODEL_AMBIENT, &[0.0, 0.0, 0.0, 1.0])
        .unwrap();
    ctx.material(GL_FRONT, GL_AMBIENT, &[0.0, 0.0, 0.0, 1.0])
        .unwrap();
    ctx.material(GL_FRONT, GL_DIFFUSE, &[0.0, 0.0, 0.0, 1.0])
        .unwrap();
    ctx.material(GL_FRONT, GL_SPECULAR, &[0.5, 0.5, 0.5, 1.0])
        .unwrap();
    // Light grazing from +x: n·L small but > 0, n·h ≤ 0 would still give full specular.
    ctx.light(GL_LIGHT0, GL_POSITION, &[1.0, 0.0, -0.05, 0.0])
        .unwrap();
    assert_eq!(light_one(&ctx, [0.0, 0.0, -1.0]).color[0][0], 0.5);
    // n·L < 0: none.
    assert_eq!(light_one(&ctx, [0.0, 0.0, 1.0]).color[0][0], 0.0);
}

#[test]
fn color_material_tracks_and_keeps_the_colour() {
    let mut ctx = Context::new(4, 4, 24, 8);
    ctx.state.current.color = [0.5, 0.25, 1.0, 0.6];
    ctx.state.lighting.set_cap(GL_COLOR_MATERIAL, true);
    ctx.state
        .lighting
        .track_current_color(ctx.state.current.color);
    assert_eq!(
        ctx.get_material(GL_BACK, GL_DIFFUSE).unwrap().as_slice(),
        &[0.5, 0.25, 1.0, 0.6]
    );
    assert_eq!(
        ctx.get_material(GL_FRONT, GL_AMBIENT).unwrap().as_slice(),
        &[0.5, 0.25, 1.0, 0.6]
    );
    // glMaterial on a tracked attribute is ignored while tracking.
    ctx.material(GL_FRONT, GL_DIFFUSE, &[0.0; 4]).unwrap();
    assert_eq!(
        ctx.get_material(GL_FRONT, GL_DIFFUSE).unwrap().as_slice(),
        &[0.5, 0.25, 1.0, 0.6]
    );
    ctx.state.lighting.set_cap(GL_COLOR_MATERIAL, false);
    ctx.state.lighting.track_current_color([0.0; 4]);
    assert_eq!(
        ctx.get_material(GL_FRONT, GL_DIFFUSE).unwrap().as_slice(),
        &[0.5, 0.25, 1.0, 0.6]
    );
    // Reference experiment: colour (.5,.25,1,.6), n·L = 1 → (153, 76, 255, 153).
    let mut ctx = Context::new(4, 4, 24, 8);
    ctx.state.lighting.set_cap(GL_LIGHTING, true);
    ctx.state.lighting.set_cap(GL_LIGHT0, true);
    ctx.state.lighting.set_cap(GL_COLOR_MATERIAL, true);
    let v = [ObjVertex {
        position: [0.0, 0.0, 0.0, 1.0],
        color: [0.5, 0.25, 1.0, 0.6],
        normal: [0.0, 0.0, 1.0],
    }];
    let mut out = [ClipVertex::default()];
    light_vertices(&ctx.state, &v, &[], &mut out);
    assert_eq!(out[0].color[0].map(to_u8_f32), [153, 76, 255, 153]);
}

#[test]
fn reference_experiments() {
    // Unit normal (0,0,0.5) without NORMALIZE: diffuse 0.5*0.8 + 0.04.
    let mut ctx = Context::new(4, 4, 24, 8);
    ctx.state.lighting.set_cap(GL_LIGHTING, true);
    ctx.state.lighting.set_cap(GL_LIGHT0, true);
    let c = light_one(&ctx, [0.0, 0.0, 0.5]).color[0][0];
    assert!((c - 0.44).abs() < 1e-6);
    // Diffuse alpha 0.37 gives 94.
    ctx.material(GL_FRONT, GL_DIFFUSE, &[0.8, 0.8, 0.8, 0.37])
        .unwrap();
    assert_eq!(to_u8_f32(light_one(&ctx, [0.0, 0.0, 1.0]).color[0][3]), 94);
    // Separate specular: secondary alpha 1.
    ctx.light_model(
        GL_LIGHT_MODEL_COLOR_CONTROL,
        &[GL_SEPARATE_SPECULAR_COLOR as f32],
    )
    .unwrap();
    assert_eq!(light_one(&ctx, [0.0, 0.0, 1.0]).specular[0][3], 1.0);
}

#[test]
fn set_cap_and_cap_cover_the_lighting_caps() {
    let mut ctx = Context::new(4, 4, 24, 8);
    for cap in [
        GL_LIGHTING,
        GL_LIGHT0,
        GL_LIGHT7,
        GL_NORMALIZE,
        GL_RESCALE_NORMAL,
        GL_COLOR_MATERIAL,
    ] {
        assert!(ctx.state.lighting.set_cap(cap, true));
        assert_eq!(ctx.state.lighting.cap(cap), Some(true));
        assert_eq!(
            ctx.state
                .lighting
                .get_lighting_value(cap)
                .unwrap()
                .as_slice(),
            &[1.0]
        );
    }
    assert!(!ctx.state.lighting.set_cap(GL_DEPTH_TEST, true));
    assert!(!ctx.state.lighting.set_cap(GL_LIGHT0 + 8, true));
}
