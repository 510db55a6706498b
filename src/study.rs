//! The shading study of issue #8: a scene described once, drawn both by the exact reference
//! (ray-cast in f64 by [`crate::reference`]) and by fixedgl from a tessellation of the same
//! surface, and the error between the two images.
//!
//! The tessellations put every vertex on the true surface (computed in f64, rounded once to
//! f32 as glVertex3d does) with its exact unit normal, so what differs from the reference is only
//! what the shading model approximates: the lighting sampled once per polygon (flat), at the
//! vertices and interpolated (Gouraud), or evaluated per pixel on interpolated normals and
//! positions (Phong), plus the chords of a curved surface.
//!
//! fixedgl is driven through the safe [`Context`] API: the C entry points are thin shims that
//! submit exactly these [`Command`]s to the current context, and going through them would need
//! `unsafe` (the OSMesa buffer pointer) outside `src/ffi/`.
//!
//! Images here are rows bottom-first, like the reference and OSMesa's buffers.

use std::time::Instant;

use glam::{DMat4, DVec3};

use crate::Context;
use crate::context::GlError;
use crate::enums::*;
use crate::reference::lighting::{
    Fresnel, Lighting, Material, Rgba, SpecularModel, SurfacePoint, clamp_unit, unorm8x4,
};
use crate::reference::raycast::{Camera, Caster, Object, Scene, Shape};
use crate::state::display_list::Command;
use crate::types::GLenum;

/// The three shading models of the paper's section 6.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shading {
    Flat,
    Gouraud,
    Phong,
}

impl Shading {
    pub const ALL: [Shading; 3] = [Shading::Flat, Shading::Gouraud, Shading::Phong];

    /// The glShadeModel mode.
    pub fn gl_mode(self) -> GLenum {
        match self {
            Shading::Flat => GL_FLAT,
            Shading::Gouraud => GL_SMOOTH,
            Shading::Phong => GL_PHONG_WIN,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Shading::Flat => "flat",
            Shading::Gouraud => "Gouraud",
            Shading::Phong => "Phong",
        }
    }
}

/// A surface in object coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Surface {
    /// Centred at the origin; tessellated with its poles on ±y.
    Sphere { radius: f64 },
    /// The rectangle |x| ≤ half_width, |y| ≤ half_height in z = 0, normal +z.
    Plane { half_width: f64, half_height: f64 },
    /// Around the z axis, centred at the origin.
    Torus { major: f64, minor: f64 },
}

/// One vertex of a tessellation, in object coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshVertex {
    pub position: DVec3,
    /// The exact unit normal of the surface there.
    pub normal: DVec3,
}

/// A tessellation as GL_QUAD_STRIPs.
#[derive(Clone, Debug, PartialEq)]
pub struct Mesh {
    pub strips: Vec<Vec<MeshVertex>>,
}

impl Mesh {
    pub fn vertex_count(&self) -> usize {
        self.strips.iter().map(Vec::len).sum()
    }
}

impl Surface {
    /// The reference shape.
    pub fn shape(&self) -> Shape {
        match *self {
            Surface::Sphere { radius } => Shape::Sphere {
                center: DVec3::ZERO,
                radius,
            },
            Surface::Plane {
                half_width,
                half_height,
            } => Shape::Rectangle {
                center: DVec3::ZERO,
                half_u: DVec3::new(half_width, 0.0, 0.0),
                half_v: DVec3::new(0.0, half_height, 0.0),
            },
            Surface::Torus { major, minor } => Shape::Torus {
                major_radius: major,
                minor_radius: minor,
            },
        }
    }

    /// `segments` around the sphere's equator (and half as many from pole to pole), squares of
    /// a `segments` × `segments` grid on the plane, `segments` around the torus's axis (and half
    /// as many around its tube). Every vertex lies on the surface with its exact normal.
    pub fn tessellate(&self, segments: usize) -> Mesh {
        let segments = segments.max(2);
        let tau = std::f64::consts::TAU;
        let mut strips = Vec::new();
        match *self {
            Surface::Sphere { radius } => {
                let stacks = (segments / 2).max(2);
                let point = |stack: usize, slice: usize| {
                    let theta = std::f64::consts::PI * stack as f64 / stacks as f64;
                    let phi = tau * (slice % segments) as f64 / segments as f64;
                    let n = DVec3::new(
                        theta.sin() * phi.sin(),
                        theta.cos(),
                        theta.sin() * phi.cos(),
                    );
                    MeshVertex {
                        position: radius * n,
                        normal: n,
                    }
                };
                for stack in 0..stacks {
                    let strip = (0..=segments)
                        .flat_map(|slice| [point(stack, slice), point(stack + 1, slice)])
                        .collect();
                    strips.push(strip);
                }
            }
            Surface::Plane {
                half_width,
                half_height,
            } => {
                let point = |i: usize, j: usize| MeshVertex {
                    position: DVec3::new(
                        half_width * (2.0 * i as f64 / segments as f64 - 1.0),
                        half_height * (2.0 * j as f64 / segments as f64 - 1.0),
                        0.0,
                    ),
                    normal: DVec3::Z,
                };
                for j in 0..segments {
                    let strip = (0..=segments)
                        .flat_map(|i| [point(i, j + 1), point(i, j)])
                        .collect();
                    strips.push(strip);
                }
            }
            Surface::Torus { major, minor } => {
                let around_tube = (segments / 2).max(3);
                let point = |ring: usize, k: usize| {
                    let phi = tau * (ring % segments) as f64 / segments as f64;
                    let theta = tau * (k % around_tube) as f64 / around_tube as f64;
                    let radial = DVec3::new(phi.cos(), phi.sin(), 0.0);
                    let n = theta.cos() * radial + DVec3::new(0.0, 0.0, theta.sin());
                    MeshVertex {
                        position: major * radial + minor * n,
                        normal: n,
                    }
                };
                for ring in 0..segments {
                    let strip = (0..=around_tube)
                        .flat_map(|k| [point(ring, k), point(ring + 1, k)])
                        .collect();
                    strips.push(strip);
                }
            }
        }
        Mesh { strips }
    }
}

/// A study scene: one surface, its placement, the camera, the lights and the material.
#[derive(Clone, Debug, PartialEq)]
pub struct StudyScene {
    pub name: String,
    pub surface: Surface,
    /// Object to eye coordinates (affine).
    pub modelview: DMat4,
    pub projection: DMat4,
    pub width: usize,
    pub height: usize,
    /// Lights in eye coordinates, the light model and the specular model.
    pub lighting: Lighting,
    /// Front and back material.
    pub material: Material,
    /// Clear colour; its alpha should differ from the material's diffuse alpha so that
    /// coverage can be read back from the image.
    pub background: Rgba,
}

/// The exact image of a scene, and the specular part of each pixel.
#[derive(Clone, Debug, PartialEq)]
pub struct ReferenceImage {
    pub width: usize,
    pub height: usize,
    /// RGBA8, rows bottom-first.
    pub pixels: Vec<[u8; 4]>,
    pub coverage: Vec<bool>,
    /// The largest channel of the clamped specular contribution (0 on the background).
    pub specular: Vec<f64>,
}

/// Where the reference's specular contribution exceeds this, a pixel is in the highlight.
pub const HIGHLIGHT_LEVEL: f64 = 0.1;

impl StudyScene {
    /// The scene as the ray caster sees it.
    pub fn reference_scene(&self) -> Scene {
        Scene {
            camera: Camera::full_viewport(self.projection, self.width, self.height),
            objects: vec![Object {
                shape: self.surface.shape(),
                modelview: self.modelview,
                materials: [self.material; 2],
            }],
            lighting: self.lighting.clone(),
            background: self.background,
        }
    }

    /// Ray-cast the exact image.
    pub fn reference(&self) -> ReferenceImage {
        let scene = self.reference_scene();
        let caster = Caster::new(&scene);
        let mut separate = self.lighting.clone();
        separate.model.separate_specular = true;
        let background = unorm8x4(self.background.map(clamp_unit));
        let n = self.width * self.height;
        let mut image = ReferenceImage {
            width: self.width,
            height: self.height,
            pixels: Vec::with_capacity(n),
            coverage: Vec::with_capacity(n),
            specular: Vec::with_capacity(n),
        };
        for j in 0..self.height {
            for i in 0..self.width {
                match caster.cast(i as f64 + 0.5, j as f64 + 0.5) {
                    Some(hit) => {
                        image.pixels.push(unorm8x4(caster.shade(&hit)));
                        image.coverage.push(true);
                        let point = SurfacePoint {
                            position: hit.eye_position,
                            normal: hit.eye_normal,
                            face: hit.face,
                        };
                        let lit = separate.shade(&[self.material; 2], &point);
                        let s = lit.secondary.map(clamp_unit);
                        image.specular.push(s[0].max(s[1]).max(s[2]));
                    }
                    None => {
                        image.pixels.push(background);
                        image.coverage.push(false);
                        image.specular.push(0.0);
                    }
                }
            }
        }
        image
    }

    /// A context with this scene's state (everything but the shade model) set up.
    pub fn context(&self) -> Context {
        let mut gl = Gl {
            ctx: Context::new(self.width, self.height, 24, 8),
        };
        let f32x4 = |v: [f64; 4]| v.map(|x| x as f32);
        gl.call(Command::Viewport([
            0,
            0,
            self.width as i32,
            self.height as i32,
        ]));
        gl.call(Command::MatrixMode(GL_PROJECTION));
        gl.call(Command::LoadMatrix(matrix_f32(&self.projection)));
        gl.call(Command::MatrixMode(GL_MODELVIEW));
        gl.call(Command::LoadIdentity);
        gl.call(Command::Disable(GL_DITHER));
        gl.call(Command::Enable(GL_DEPTH_TEST));
        gl.call(Command::Enable(GL_LIGHTING));
        gl.call(Command::Enable(GL_NORMALIZE));
        gl.call(Command::ClearColor(f32x4(self.background)));
        let model = &self.lighting.model;
        gl.call(Command::LightModel(
            GL_LIGHT_MODEL_AMBIENT,
            f32x4(model.ambient),
        ));
        let flag = |b: bool| [i32::from(b), 0, 0, 0];
        gl.call(Command::LightModelInt(
            GL_LIGHT_MODEL_LOCAL_VIEWER,
            flag(model.local_viewer),
        ));
        gl.call(Command::LightModelInt(
            GL_LIGHT_MODEL_TWO_SIDE,
            flag(model.two_side),
        ));
        let control = if model.separate_specular {
            GL_SEPARATE_SPECULAR_COLOR
        } else {
            GL_SINGLE_COLOR
        };
        gl.call(Command::LightModelInt(
            GL_LIGHT_MODEL_COLOR_CONTROL,
            [control as i32, 0, 0, 0],
        ));
        if let SpecularModel::TorranceSparrow { fresnel } = model.specular_model {
            let fresnel = match fresnel {
                Fresnel::Schlick => GL_FIXEDGL_FRESNEL_SCHLICK,
                Fresnel::Exact => GL_FIXEDGL_FRESNEL_EXACT,
            };
            gl.call(Command::LightModelInt(
                GL_FIXEDGL_SPECULAR_MODEL,
                [GL_FIXEDGL_TORRANCE_SPARROW as i32, 0, 0, 0],
            ));
            gl.call(Command::LightModelInt(
                GL_FIXEDGL_FRESNEL_MODEL,
                [fresnel as i32, 0, 0, 0],
            ));
        }
        for (index, light) in self.lighting.lights.iter().enumerate() {
            let id = GL_LIGHT0 + index as GLenum;
            gl.call(Command::Enable(id));
            gl.call(Command::Light(id, GL_AMBIENT, f32x4(light.ambient)));
            gl.call(Command::Light(id, GL_DIFFUSE, f32x4(light.diffuse)));
            gl.call(Command::Light(id, GL_SPECULAR, f32x4(light.specular)));
            // The modelview is the identity here, so positions stay in eye coordinates.
            gl.call(Command::Light(id, GL_POSITION, f32x4(light.position)));
            let d = light.spot_direction.as_vec3();
            gl.call(Command::Light(id, GL_SPOT_DIRECTION, [d.x, d.y, d.z, 0.0]));
            let scalar = |x: f64| [x as f32, 0.0, 0.0, 0.0];
            gl.call(Command::Light(
                id,
                GL_SPOT_EXPONENT,
                scalar(light.spot_exponent),
            ));
            gl.call(Command::Light(
                id,
                GL_SPOT_CUTOFF,
                scalar(light.spot_cutoff),
            ));
            let [kc, kl, kq] = light.attenuation;
            gl.call(Command::Light(id, GL_CONSTANT_ATTENUATION, scalar(kc)));
            gl.call(Command::Light(id, GL_LINEAR_ATTENUATION, scalar(kl)));
            gl.call(Command::Light(id, GL_QUADRATIC_ATTENUATION, scalar(kq)));
        }
        let m = &self.material;
        let face = GL_FRONT_AND_BACK;
        gl.call(Command::Material(face, GL_AMBIENT, f32x4(m.ambient)));
        gl.call(Command::Material(face, GL_DIFFUSE, f32x4(m.diffuse)));
        gl.call(Command::Material(face, GL_SPECULAR, f32x4(m.specular)));
        gl.call(Command::Material(face, GL_EMISSION, f32x4(m.emission)));
        let scalar = |x: f64| [x as f32, 0.0, 0.0, 0.0];
        gl.call(Command::Material(face, GL_SHININESS, scalar(m.shininess)));
        if matches!(model.specular_model, SpecularModel::TorranceSparrow { .. }) {
            gl.call(Command::Material(
                face,
                GL_FIXEDGL_ROUGHNESS,
                scalar(m.roughness),
            ));
            gl.call(Command::Material(
                face,
                GL_FIXEDGL_FRESNEL_F0,
                scalar(m.fresnel_f0),
            ));
        }
        gl.ctx
    }

    /// Draw `mesh` with `shading` `frames` times on a fresh context (the first frame warms up
    /// and is not timed when there are several).
    pub fn render(&self, mesh: &Mesh, shading: Shading, frames: usize) -> Rendered {
        let mut gl = Gl {
            ctx: self.context(),
        };
        let modelview = matrix_f32(&self.modelview);
        let strips: Vec<Vec<([f32; 3], [f32; 3])>> = mesh
            .strips
            .iter()
            .map(|s| {
                s.iter()
                    .map(|v| {
                        (
                            v.position.as_vec3().to_array(),
                            v.normal.as_vec3().to_array(),
                        )
                    })
                    .collect()
            })
            .collect();
        let frames = frames.max(1);
        let mut times = Vec::with_capacity(frames);
        for _ in 0..frames {
            let start = Instant::now();
            gl.call(Command::ShadeModel(shading.gl_mode()));
            gl.call(Command::Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT));
            gl.call(Command::LoadMatrix(modelview));
            for strip in &strips {
                gl.call(Command::Begin(GL_QUAD_STRIP));
                for &(p, n) in strip {
                    gl.call(Command::Normal(n));
                    gl.call(Command::Vertex([p[0], p[1], p[2], 1.0]));
                }
                gl.call(Command::End);
            }
            let r = gl.ctx.finish();
            gl.ctx.record(r);
            times.push(start.elapsed().as_secs_f64() * 1e3);
        }
        if times.len() > 1 {
            times.remove(0);
        }
        times.sort_by(f64::total_cmp);
        let fb = &gl.ctx.framebuffer;
        // The framebuffer's rows are bottom first, as the reference's.
        let pixels = fb.color[..fb.width * fb.height].to_vec();
        Rendered {
            width: fb.width,
            height: fb.height,
            pixels,
            ms_per_frame: times[0],
            ms_median: times[times.len() / 2],
            error: gl.ctx.take_error(),
        }
    }
}

/// A column-major f64 matrix as GL's f32 one.
fn matrix_f32(m: &DMat4) -> [f32; 16] {
    m.to_cols_array().map(|x| x as f32)
}

/// A context and the glGetError rule (the first error is kept).
struct Gl {
    ctx: Context,
}

impl Gl {
    fn call(&mut self, command: Command) {
        let r = self.ctx.submit(command);
        self.ctx.record(r);
    }
}

/// An image drawn by fixedgl.
#[derive(Clone, Debug, PartialEq)]
pub struct Rendered {
    pub width: usize,
    pub height: usize,
    /// RGBA8, rows bottom-first.
    pub pixels: Vec<[u8; 4]>,
    /// The fastest timed frame (clear, draw, finish), in milliseconds: on a shared machine the
    /// least disturbed measurement of a deterministic workload.
    pub ms_per_frame: f64,
    /// The median timed frame, in milliseconds.
    pub ms_median: f64,
    /// The first GL error the drawing raised.
    pub error: Option<GlError>,
}

/// The error of an image against the reference, in 8-bit steps (LSB) of the largest RGB
/// channel difference of a pixel.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Errors {
    /// Pixels both images cover (the shading error is measured there).
    pub covered: usize,
    /// Pixels only one of them covers (the silhouette of the tessellation against the true one).
    pub coverage_mismatch: usize,
    pub mean: f64,
    pub max: u8,
    /// Of the covered pixels, the fraction more than 1 LSB off.
    pub off_by_more_than_1: f64,
    /// Covered pixels where the reference's specular contribution exceeds [`HIGHLIGHT_LEVEL`].
    pub highlight_pixels: usize,
    pub highlight_mean: f64,
    pub highlight_max: u8,
}

/// The largest RGB difference of two pixels.
pub fn pixel_error(a: [u8; 4], b: [u8; 4]) -> u8 {
    (0..3).map(|c| a[c].abs_diff(b[c])).max().unwrap_or(0)
}

/// Compare `rendered` with `reference`; a rendered pixel is covered when its alpha differs from
/// the background's.
pub fn compare(reference: &ReferenceImage, rendered: &Rendered, background_alpha: u8) -> Errors {
    assert_eq!(
        (reference.width, reference.height),
        (rendered.width, rendered.height)
    );
    let mut e = Errors::default();
    let (mut sum, mut highlight_sum, mut off) = (0u64, 0u64, 0usize);
    for (k, (&r, &t)) in reference.pixels.iter().zip(&rendered.pixels).enumerate() {
        let drawn = t[3] != background_alpha;
        if drawn != reference.coverage[k] {
            e.coverage_mismatch += 1;
            continue;
        }
        if !drawn {
            continue;
        }
        let d = pixel_error(r, t);
        e.covered += 1;
        sum += u64::from(d);
        e.max = e.max.max(d);
        off += usize::from(d > 1);
        if reference.specular[k] > HIGHLIGHT_LEVEL {
            e.highlight_pixels += 1;
            highlight_sum += u64::from(d);
            e.highlight_max = e.highlight_max.max(d);
        }
    }
    if e.covered > 0 {
        e.mean = sum as f64 / e.covered as f64;
        e.off_by_more_than_1 = off as f64 / e.covered as f64;
    }
    if e.highlight_pixels > 0 {
        e.highlight_mean = highlight_sum as f64 / e.highlight_pixels as f64;
    }
    e
}

/// The segment counts of the study.
pub const SEGMENTS: [usize; 6] = [8, 16, 32, 64, 128, 256];

/// The specular models of the study: GL's Blinn-Phong and Torrance-Sparrow (Schlick's Fresnel).
pub const SPECULAR_MODELS: [SpecularModel; 2] = [
    SpecularModel::BlinnPhong,
    SpecularModel::TorranceSparrow {
        fresnel: Fresnel::Schlick,
    },
];

/// A short name of a specular model.
pub fn specular_name(model: SpecularModel) -> &'static str {
    match model {
        SpecularModel::BlinnPhong => "Blinn-Phong",
        SpecularModel::TorranceSparrow { .. } => "Torrance-Sparrow",
    }
}

/// The paper's scenes (section 6, figures 4 to 11) at `size` × `size` pixels: a lit sphere, a
/// plane under a close light and a torus, each under perspective with a positional light, with
/// the specular term of `model` (shininess for Blinn-Phong; roughness and F0 for
/// Torrance-Sparrow, chosen so that the peak of the two highlights is comparable).
pub fn paper_scenes(size: usize, model: SpecularModel) -> Vec<StudyScene> {
    use crate::reference::lighting::{Light, LightModel};
    use crate::reference::raycast::perspective;
    let lighting = |lights: Vec<Light>| Lighting {
        model: LightModel {
            specular_model: model,
            ..LightModel::default()
        },
        lights,
    };
    let point_light = |p: DVec3| Light {
        position: [p.x, p.y, p.z, 1.0],
        ..Light::default()
    };
    let material = |diffuse: [f64; 3], shininess: f64| Material {
        ambient: [diffuse[0], diffuse[1], diffuse[2], 1.0],
        diffuse: [diffuse[0], diffuse[1], diffuse[2], 1.0],
        specular: [1.0, 1.0, 1.0, 1.0],
        emission: [0.0, 0.0, 0.0, 1.0],
        shininess,
        roughness: 0.25,
        fresnel_f0: 0.25,
    };
    let projection = perspective(30.0, 1.0, 1.0, 20.0);
    let background = [0.0, 0.0, 0.0, 0.0];
    let tag = match model {
        SpecularModel::BlinnPhong => "bp",
        SpecularModel::TorranceSparrow { .. } => "ts",
    };
    let plane_modelview =
        DMat4::from_translation(DVec3::new(0.0, -0.3, -5.0)) * DMat4::from_rotation_x(-1.1);
    vec![
        StudyScene {
            name: format!("sphere_{tag}"),
            surface: Surface::Sphere { radius: 1.0 },
            modelview: DMat4::from_translation(DVec3::new(0.0, 0.0, -5.0))
                * DMat4::from_rotation_x(0.35)
                * DMat4::from_rotation_y(0.2),
            projection,
            width: size,
            height: size,
            lighting: lighting(vec![point_light(DVec3::new(3.0, 3.0, 0.0))]),
            material: material([0.7, 0.12, 0.1], 60.0),
            background,
        },
        StudyScene {
            name: format!("plane_{tag}"),
            surface: Surface::Plane {
                half_width: 1.6,
                half_height: 1.6,
            },
            modelview: plane_modelview,
            projection,
            width: size,
            height: size,
            // Close above the plane, off centre: a sharp highlight inside the polygons.
            lighting: lighting(vec![point_light(
                plane_modelview.transform_point3(DVec3::new(0.25, 0.1, 0.5)),
            )]),
            material: material([0.15, 0.35, 0.7], 80.0),
            background,
        },
        StudyScene {
            name: format!("torus_{tag}"),
            surface: Surface::Torus {
                major: 1.0,
                minor: 0.4,
            },
            modelview: DMat4::from_translation(DVec3::new(0.0, 0.0, -5.5))
                * DMat4::from_rotation_x(-0.9)
                * DMat4::from_rotation_z(0.3),
            projection,
            width: size,
            height: size,
            lighting: lighting(vec![point_light(DVec3::new(-2.0, 3.0, 1.0))]),
            material: material([0.8, 0.6, 0.15], 40.0),
            background,
        },
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tessellations_lie_on_the_surface_with_unit_normals() {
        let surfaces = [
            Surface::Sphere { radius: 1.5 },
            Surface::Plane {
                half_width: 2.0,
                half_height: 1.0,
            },
            Surface::Torus {
                major: 1.0,
                minor: 0.3,
            },
        ];
        for surface in surfaces {
            for segments in [8, 33] {
                let mesh = surface.tessellate(segments);
                assert!(mesh.vertex_count() > 0);
                for v in mesh.strips.iter().flatten() {
                    assert!((v.normal.length() - 1.0).abs() < 1e-12);
                    let off = match surface {
                        Surface::Sphere { radius } => v.position.length() - radius,
                        Surface::Plane { .. } => v.position.z,
                        Surface::Torus { major, minor } => {
                            let rho = v.position.x.hypot(v.position.y);
                            // The normal points from the tube's centre circle to the vertex.
                            let centre = DVec3::new(v.position.x, v.position.y, 0.0) * major / rho;
                            assert!((v.position - centre - minor * v.normal).length() < 1e-12);
                            (rho - major).hypot(v.position.z) - minor
                        }
                    };
                    assert!(off.abs() < 1e-12, "{surface:?}: {off}");
                }
            }
        }
    }
}
