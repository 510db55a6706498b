//! Random lighting states, vertices and glMaterial lists for the tests that compare two ways
//! of lighting a batch bit for bit.
#![allow(dead_code)] // each test crate uses a different subset

use fixedgl::enums::*;
use fixedgl::pipeline::ObjVertex;
use fixedgl::state::State;
use fixedgl::state::lighting::{
    MATERIAL_AMBIENT, MATERIAL_DIFFUSE, MATERIAL_EMISSION, MATERIAL_SHININESS, MATERIAL_SPECULAR,
    MaterialChange,
};
use glam::{Mat4, Vec3};

/// xorshift64*: small, deterministic.
pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    pub fn unit(&mut self) -> f32 {
        (self.next() >> 40) as f32 / (1u64 << 24) as f32
    }
    pub fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.unit()
    }
    pub fn chance(&mut self, p: f32) -> bool {
        self.unit() < p
    }
    pub fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[(self.next() % items.len() as u64) as usize]
    }
    /// Mostly ordinary values in `lo..hi`, sometimes an extreme one.
    pub fn value(&mut self, lo: f32, hi: f32, extreme: f32) -> f32 {
        if self.chance(extreme) {
            self.pick(&[
                0.0,
                -0.0,
                1.0,
                -1.0,
                1e-40,
                -1e-40,
                1e-20,
                1e20,
                -1e30,
                f32::MAX,
                f32::MIN_POSITIVE,
                f32::INFINITY,
                f32::NEG_INFINITY,
                f32::NAN,
            ])
        } else {
            self.range(lo, hi)
        }
    }
    pub fn color(&mut self, hi: f32, extreme: f32) -> [f32; 4] {
        [
            self.value(0.0, hi, extreme),
            self.value(0.0, hi, extreme),
            self.value(0.0, hi, extreme),
            self.value(0.0, 1.0, extreme),
        ]
    }
    pub fn direction(&mut self) -> [f32; 3] {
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

pub fn shininess(rng: &mut Rng) -> f32 {
    match rng.next() % 8 {
        0 => 0.0,
        1 => 128.0,
        2 => rng.pick(&[1e-40, 0.5, 1.0, 200.0, -5.0, f32::INFINITY, f32::NAN, 1e30]),
        _ => rng.range(0.0, 128.0),
    }
}

/// A random lighting state written straight into the state (eye-space light parameters), so
/// values the GL entry points would reject are covered too.
pub fn random_state(rng: &mut Rng, extreme: f32) -> State {
    let mut state = State::new(16, 16);
    let l = &mut state.lighting;
    l.enabled = true;
    let count = 1 + (rng.next() % 8) as usize;
    // Which slots: usually the first `count`, sometimes scattered.
    let scattered = rng.chance(0.3);
    for n in 0..count {
        let i = if scattered {
            (rng.next() % 8) as usize
        } else {
            n
        };
        let light = &mut l.lights[i];
        light.enabled = true;
        light.ambient = if rng.chance(0.2) {
            [0.0, 0.0, 0.0, 1.0]
        } else {
            rng.color(0.3, extreme)
        };
        light.diffuse = if rng.chance(0.1) {
            [0.0, 0.0, 0.0, 1.0]
        } else {
            rng.color(1.0, extreme)
        };
        light.specular = if rng.chance(0.2) {
            [0.0, 0.0, 0.0, 1.0]
        } else {
            rng.color(1.0, extreme)
        };
        let kind = rng.next() % 6;
        light.position = if kind == 0 || kind == 5 {
            let d = rng.direction();
            [d[0], d[1], d[2], 0.0]
        } else {
            [
                rng.value(-4.0, 4.0, extreme),
                rng.value(-4.0, 4.0, extreme),
                rng.value(-4.0, 4.0, extreme),
                if rng.chance(0.2) {
                    rng.range(0.5, 2.0)
                } else {
                    1.0
                },
            ]
        };
        light.attenuation = if kind == 2 || kind == 3 {
            [
                rng.value(0.0, 1.5, extreme),
                rng.value(0.0, 0.5, extreme),
                rng.value(0.0, 0.3, extreme),
            ]
        } else {
            [1.0, 0.0, 0.0]
        };
        if kind >= 3 {
            light.spot_cutoff = rng.pick(&[10.0, 30.0, 45.0, 89.0, 90.0]);
            light.cos_cutoff = light.spot_cutoff.to_radians().cos().max(0.0);
            light.spot_exponent = match rng.next() % 5 {
                0 => 0.0,
                1 => 128.0,
                2 => rng.pick(&[1e-40, 0.5, 300.0, f32::NAN, f32::INFINITY]),
                _ => rng.range(0.0, 128.0),
            };
            let d = rng.direction();
            light.spot_direction = if rng.chance(extreme) {
                [0.0, 0.0, 0.0]
            } else {
                d
            };
        } else {
            light.spot_cutoff = 180.0;
            light.cos_cutoff = -1.0;
        }
    }
    for face in 0..2 {
        let m = &mut l.materials[face];
        m.ambient = rng.color(0.5, extreme);
        m.diffuse = rng.color(0.8, extreme);
        m.specular = if rng.chance(0.2) {
            [0.0, 0.0, 0.0, 1.0]
        } else {
            rng.color(0.7, extreme)
        };
        m.emission = if rng.chance(0.5) {
            [0.0, 0.0, 0.0, 1.0]
        } else {
            rng.color(0.3, extreme)
        };
        m.shininess = shininess(rng);
    }
    l.model.ambient = rng.color(0.3, extreme);
    l.model.local_viewer = rng.chance(0.4);
    l.model.two_side = rng.chance(0.4);
    l.model.separate_specular = rng.chance(0.4);
    if rng.chance(0.35) {
        l.color_material.enabled = true;
        l.color_material.face = rng.pick(&[GL_FRONT, GL_BACK, GL_FRONT_AND_BACK]);
        l.color_material.mode = rng.pick(&[
            GL_AMBIENT,
            GL_DIFFUSE,
            GL_SPECULAR,
            GL_EMISSION,
            GL_AMBIENT_AND_DIFFUSE,
        ]);
    }
    l.normalize = rng.chance(0.5);
    l.rescale_normal = rng.chance(0.3);

    let axis = Vec3::from(rng.direction());
    let mut mv = Mat4::from_translation(Vec3::new(
        rng.range(-1.0, 1.0),
        rng.range(-1.0, 1.0),
        rng.range(-6.0, -3.0),
    )) * Mat4::from_axis_angle(axis, rng.range(0.0, core::f32::consts::TAU));
    match rng.next() % 6 {
        0 => mv = Mat4::IDENTITY,
        1 => mv *= Mat4::from_scale(Vec3::splat(rng.range(0.5, 2.0))),
        2 => mv *= Mat4::from_scale(Vec3::new(rng.range(0.5, 2.0), 1.0, 1.3)),
        3 if rng.chance(extreme * 4.0) => mv *= Mat4::from_scale(Vec3::new(0.0, 1.0, 1.0)),
        _ => {}
    }
    *state.matrices.modelview.top_mut() = mv;
    state
}

pub fn random_vertices(rng: &mut Rng, n: usize, extreme: f32) -> Vec<ObjVertex> {
    (0..n)
        .map(|_| {
            let d = rng.direction();
            let len = if rng.chance(0.5) {
                1.0
            } else {
                rng.range(0.3, 2.0)
            };
            let mut normal = [d[0] * len, d[1] * len, d[2] * len];
            if rng.chance(extreme) {
                normal = rng.pick(&[
                    [0.0, 0.0, 0.0],
                    [1e-20, 0.0, 1e-20],
                    [1e-40, -1e-40, 0.0],
                    [f32::NAN, 0.0, 1.0],
                    [f32::INFINITY, 0.0, 0.0],
                    [1e30, 1e30, -1e30],
                    [-0.0, -0.0, -1.0],
                ]);
            }
            ObjVertex {
                position: [
                    rng.value(-1.5, 1.5, extreme),
                    rng.value(-1.5, 1.5, extreme),
                    rng.value(-1.5, 1.5, extreme),
                    if rng.chance(extreme) { 0.0 } else { 1.0 },
                ],
                color: [
                    rng.value(-0.2, 1.2, extreme),
                    rng.value(0.0, 1.0, extreme),
                    rng.value(0.0, 1.0, extreme),
                    rng.value(0.0, 1.0, extreme),
                ],
                normal,
            }
        })
        .collect()
}

pub fn random_changes(rng: &mut Rng, n: usize, extreme: f32) -> Vec<MaterialChange> {
    let mut changes = Vec::new();
    if !rng.chance(0.25) {
        return changes;
    }
    let mut vertex = 0u32;
    loop {
        vertex += (rng.next() % 12) as u32;
        if vertex as usize >= n {
            break;
        }
        let bit = rng.pick(&[
            MATERIAL_AMBIENT,
            MATERIAL_DIFFUSE,
            MATERIAL_SPECULAR,
            MATERIAL_EMISSION,
            MATERIAL_SHININESS,
            MATERIAL_AMBIENT | MATERIAL_DIFFUSE,
        ]);
        let faces = rng.pick(&[[bit, 0], [0, bit], [bit, bit]]);
        let values = if bit == MATERIAL_SHININESS {
            [shininess(rng), 0.0, 0.0, 0.0]
        } else {
            rng.color(1.0, extreme)
        };
        changes.push(MaterialChange {
            vertex,
            mask: faces,
            values,
        });
    }
    changes
}
