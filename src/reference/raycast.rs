//! An analytic renderer in f64: one ray per pixel centre against the true surfaces of spheres,
//! rectangles and tori, lit exactly with [`Lighting::shade`].
//!
//! # Camera
//!
//! The camera is GL's: a projection matrix (glFrustum, glOrtho or gluPerspective; see
//! [`frustum`], [`ortho`], [`perspective`]) and a viewport. For the pixel centre
//! `(i + 0.5, j + 0.5)` (row `j = 0` at the bottom, as OSMesa stores rows) the normalized device
//! coordinates are `x = 2(i + 0.5 − vx)/vw − 1`, `y = 2(j + 0.5 − vy)/vh − 1`; unprojecting
//! `(x, y, −1)` and `(x, y, 1)` with the inverse projection gives the eye-space points on the near
//! and far planes. Casting along that segment, and nowhere else, gives GL's near and far clipping
//! for both perspective and orthographic projections, and the first hit along it is the one a
//! GL_LESS depth test keeps.
//!
//! # Objects
//!
//! Each [`Object`] has its own modelview (object to eye, affine). The segment is mapped into object
//! space with the inverse modelview, which preserves its parameter, so hits from different objects
//! compare directly. Hit normals go back to eye space through the inverse transpose and are then
//! normalized (the reference lights with exact unit normals, as GL_NORMALIZE would).
//!
//! The facing used for two-sided lighting is the sign of `n·d` for the eye-space ray direction
//! `d`: the window-space winding an infinitesimal triangle of the surface would have.
//!
//! # Torus
//!
//! The torus `(√(x² + y²) − R)² + z² = r²` (axis z, `0 < r < R`) is intersected by clipping the
//! segment to the bounding sphere of radius `R + r`, writing the quartic in the distance `σ` from
//! the entry point (well scaled: every coefficient is of the size of the torus), isolating its real
//! roots between the roots of its derivatives (recursively, so that each interval is monotone and
//! holds at most one root, with no step size to miss a pair of close roots), bisecting the first
//! bracketed root to full precision and polishing it with Newton steps on the exact signed
//! distance to the torus.

use glam::{DMat3, DMat4, DVec3, DVec4};

use super::lighting::{Face, Lighting, Material, Rgba, SurfacePoint, unorm8x4};

/// A surface in its object coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    Sphere {
        center: DVec3,
        radius: f64,
    },
    /// The parallelogram `center + a·half_u + b·half_v`, |a|, |b| ≤ 1 (a rectangle when the two
    /// are perpendicular). Its front normal is `half_u × half_v`.
    Rectangle {
        center: DVec3,
        half_u: DVec3,
        half_v: DVec3,
    },
    /// Centred at the origin around the z axis; `0 < minor_radius < major_radius`.
    Torus {
        major_radius: f64,
        minor_radius: f64,
    },
}

/// A shape placed in the scene with its modelview and materials.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Object {
    pub shape: Shape,
    /// Object to eye coordinates; must be affine (last row 0, 0, 0, 1) and invertible.
    pub modelview: DMat4,
    /// `[front, back]`.
    pub materials: [Material; 2],
}

/// The projection and viewport, and the size of the image.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    pub projection: DMat4,
    /// x, y, width, height in pixels, as glViewport.
    pub viewport: [f64; 4],
    pub width: usize,
    pub height: usize,
}

impl Camera {
    /// A camera whose viewport is the whole `width` × `height` image.
    pub fn full_viewport(projection: DMat4, width: usize, height: usize) -> Camera {
        Camera {
            projection,
            viewport: [0.0, 0.0, width as f64, height as f64],
            width,
            height,
        }
    }
}

/// Everything [`render`] draws.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    pub camera: Camera,
    pub objects: Vec<Object>,
    pub lighting: Lighting,
    /// The colour of pixels no surface covers (the glClearColor).
    pub background: Rgba,
}

/// The first surface a pixel's ray meets.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// Index into [`Scene::objects`].
    pub object: usize,
    /// Parameter along the near-to-far segment: 0 on the near plane, 1 on the far plane.
    pub t: f64,
    pub object_position: DVec3,
    pub eye_position: DVec3,
    /// Unit front-face normal in eye space.
    pub eye_normal: DVec3,
    pub face: Face,
}

/// A rendered image, rows bottom to top.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    pub width: usize,
    pub height: usize,
    /// RGBA8, `[j * width + i]` for column i and row j (row 0 at the bottom).
    pub pixels: Vec<[u8; 4]>,
    /// Whether a surface covers the pixel centre.
    pub coverage: Vec<bool>,
    /// The clamped colours before 8-bit conversion, if asked for (to measure errors below 1 LSB).
    pub colors: Option<Vec<Rgba>>,
}

/// The glFrustum matrix.
pub fn frustum(left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) -> DMat4 {
    DMat4::from_cols(
        DVec4::new(2.0 * near / (right - left), 0.0, 0.0, 0.0),
        DVec4::new(0.0, 2.0 * near / (top - bottom), 0.0, 0.0),
        DVec4::new(
            (right + left) / (right - left),
            (top + bottom) / (top - bottom),
            -(far + near) / (far - near),
            -1.0,
        ),
        DVec4::new(0.0, 0.0, -2.0 * far * near / (far - near), 0.0),
    )
}

/// The glOrtho matrix.
pub fn ortho(left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) -> DMat4 {
    DMat4::from_cols(
        DVec4::new(2.0 / (right - left), 0.0, 0.0, 0.0),
        DVec4::new(0.0, 2.0 / (top - bottom), 0.0, 0.0),
        DVec4::new(0.0, 0.0, -2.0 / (far - near), 0.0),
        DVec4::new(
            -(right + left) / (right - left),
            -(top + bottom) / (top - bottom),
            -(far + near) / (far - near),
            1.0,
        ),
    )
}

/// The gluPerspective matrix (`fovy` in degrees).
pub fn perspective(fovy: f64, aspect: f64, near: f64, far: f64) -> DMat4 {
    let top = near * (fovy.to_radians() / 2.0).tan();
    frustum(-top * aspect, top * aspect, -top, top, near, far)
}

/// An object with the matrices its hits need, computed once per render.
struct PreparedObject<'a> {
    object: &'a Object,
    eye_to_object: DMat4,
    normal_matrix: DMat3,
}

/// The scene ready for casting: inverse matrices computed once.
pub struct Caster<'a> {
    scene: &'a Scene,
    clip_to_eye: DMat4,
    objects: Vec<PreparedObject<'a>>,
}

impl<'a> Caster<'a> {
    pub fn new(scene: &'a Scene) -> Caster<'a> {
        let objects = scene
            .objects
            .iter()
            .map(|object| {
                let eye_to_object = object.modelview.inverse();
                PreparedObject {
                    object,
                    eye_to_object,
                    normal_matrix: DMat3::from_mat4(eye_to_object).transpose(),
                }
            })
            .collect();
        Caster {
            scene,
            clip_to_eye: scene.camera.projection.inverse(),
            objects,
        }
    }

    /// The eye-space near and far points under window position (`x`, `y`), or None outside
    /// the viewport.
    pub fn eye_segment(&self, x: f64, y: f64) -> Option<(DVec3, DVec3)> {
        let [vx, vy, vw, vh] = self.scene.camera.viewport;
        if !(x >= vx && x < vx + vw && y >= vy && y < vy + vh) {
            return None;
        }
        let ndc_x = 2.0 * (x - vx) / vw - 1.0;
        let ndc_y = 2.0 * (y - vy) / vh - 1.0;
        let unproject = |z: f64| {
            let p = self.clip_to_eye * DVec4::new(ndc_x, ndc_y, z, 1.0);
            p.truncate() / p.w
        };
        Some((unproject(-1.0), unproject(1.0)))
    }

    /// The first hit under window position (`x`, `y`).
    pub fn cast(&self, x: f64, y: f64) -> Option<Hit> {
        let (near, far) = self.eye_segment(x, y)?;
        let mut best: Option<(usize, f64, DVec3, DVec3)> = None;
        for (index, prepared) in self.objects.iter().enumerate() {
            let a = prepared.eye_to_object.transform_point3(near);
            let b = prepared.eye_to_object.transform_point3(far);
            let limit = best.map_or(1.0, |(_, t, _, _)| t);
            if let Some((t, p, n)) = intersect(&prepared.object.shape, a, b - a, limit) {
                best = Some((index, t, p, n));
            }
        }
        let (index, t, object_position, object_normal) = best?;
        let prepared = &self.objects[index];
        let eye_position = prepared.object.modelview.transform_point3(object_position);
        let eye_normal = (prepared.normal_matrix * object_normal).normalize();
        let face = if eye_normal.dot(far - near) < 0.0 {
            Face::Front
        } else {
            Face::Back
        };
        Some(Hit {
            object: index,
            t,
            object_position,
            eye_position,
            eye_normal,
            face,
        })
    }

    /// The lit, clamped colour of a hit.
    pub fn shade(&self, hit: &Hit) -> Rgba {
        let point = SurfacePoint {
            position: hit.eye_position,
            normal: hit.eye_normal,
            face: hit.face,
        };
        self.scene
            .lighting
            .shade(&self.objects[hit.object].object.materials, &point)
            .fragment()
    }
}

/// Ray-cast every pixel centre of the scene's camera.
pub fn render(scene: &Scene, keep_colors: bool) -> Image {
    let caster = Caster::new(scene);
    let Camera { width, height, .. } = scene.camera;
    let background = scene.background.map(super::lighting::clamp_unit);
    let mut pixels = Vec::with_capacity(width * height);
    let mut coverage = Vec::with_capacity(width * height);
    let mut colors = Vec::with_capacity(if keep_colors { width * height } else { 0 });
    for j in 0..height {
        for i in 0..width {
            let hit = caster.cast(i as f64 + 0.5, j as f64 + 0.5);
            let color = hit.map_or(background, |hit| caster.shade(&hit));
            pixels.push(unorm8x4(color));
            coverage.push(hit.is_some());
            if keep_colors {
                colors.push(color);
            }
        }
    }
    Image {
        width,
        height,
        pixels,
        coverage,
        colors: keep_colors.then_some(colors),
    }
}

/// The first intersection of `origin + t·direction`, `t ∈ [0, limit)`, with `shape`: its `t`, the
/// point and the (unnormalized) front normal, in object coordinates.
pub fn intersect(
    shape: &Shape,
    origin: DVec3,
    direction: DVec3,
    limit: f64,
) -> Option<(f64, DVec3, DVec3)> {
    let t = match *shape {
        Shape::Sphere { center, radius } => intersect_sphere(origin - center, direction, radius)?,
        Shape::Rectangle {
            center,
            half_u,
            half_v,
        } => intersect_rectangle(origin - center, direction, half_u, half_v)?,
        Shape::Torus {
            major_radius,
            minor_radius,
        } => intersect_torus(origin, direction, major_radius, minor_radius)?,
    };
    if t.is_nan() || t >= limit {
        return None;
    }
    let point = origin + t * direction;
    let normal = match *shape {
        Shape::Sphere { center, .. } => point - center,
        Shape::Rectangle { half_u, half_v, .. } => half_u.cross(half_v),
        Shape::Torus { major_radius, .. } => torus_normal(point, major_radius),
    };
    Some((t, point, normal))
}

/// The smallest root `t ≥ 0` of `|o + t·d| = r`, `o` relative to the centre.
fn intersect_sphere(o: DVec3, d: DVec3, radius: f64) -> Option<f64> {
    let a = d.length_squared();
    let b = o.dot(d);
    // The discriminant b² − a(|o|² − r²) cancels badly when the ray passes far from the centre;
    // a·(r² − |o − (b/a)d|²), with the closest point of the line computed first, does not.
    let closest = o - (b / a) * d;
    let discriminant = a * (radius * radius - closest.length_squared());
    if discriminant < 0.0 {
        return None;
    }
    let c = o.length_squared() - radius * radius;
    // The root with no cancellation first, the other from the product of the roots (c/a).
    let q = -b - b.signum() * discriminant.sqrt();
    let (mut t0, mut t1) = (q / a, c / q);
    if q == 0.0 {
        // b = 0 and discriminant = 0: tangent at t = 0.
        (t0, t1) = (0.0, 0.0);
    }
    if t0 > t1 {
        std::mem::swap(&mut t0, &mut t1);
    }
    if t0 >= 0.0 {
        Some(t0)
    } else if t1 >= 0.0 {
        Some(t1)
    } else {
        None
    }
}

/// The `t ≥ 0` where `o + t·d` (relative to the centre) meets the parallelogram.
fn intersect_rectangle(o: DVec3, d: DVec3, half_u: DVec3, half_v: DVec3) -> Option<f64> {
    let normal = half_u.cross(half_v);
    let denominator = d.dot(normal);
    if denominator == 0.0 {
        return None;
    }
    let t = -o.dot(normal) / denominator;
    if t.is_nan() || t < 0.0 {
        return None;
    }
    let w = o + t * d;
    // Coordinates in the (possibly skew) basis: solve the 2×2 Gram system.
    let (uu, uv, vv) = (
        half_u.length_squared(),
        half_u.dot(half_v),
        half_v.length_squared(),
    );
    let (wu, wv) = (w.dot(half_u), w.dot(half_v));
    let det = uu * vv - uv * uv;
    let a = (wu * vv - wv * uv) / det;
    let b = (wv * uu - wu * uv) / det;
    (a.abs() <= 1.0 && b.abs() <= 1.0).then_some(t)
}

/// The signed distance from `p` to the torus surface (negative inside the tube).
pub fn torus_signed_distance(p: DVec3, major_radius: f64, minor_radius: f64) -> f64 {
    let rho = p.x.hypot(p.y);
    (rho - major_radius).hypot(p.z) - minor_radius
}

/// The outward normal at `p`: from the nearest point of the tube's centre circle to `p`.
fn torus_normal(p: DVec3, major_radius: f64) -> DVec3 {
    let rho = p.x.hypot(p.y);
    // ρ ≥ R − r > 0 on a ring torus, so the division is safe.
    let scale = 1.0 - major_radius / rho;
    DVec3::new(p.x * scale, p.y * scale, p.z)
}

/// The smallest `t ≥ 0` where `o + t·d` meets the torus; see the module documentation.
fn intersect_torus(o: DVec3, d: DVec3, major: f64, minor: f64) -> Option<f64> {
    debug_assert!(0.0 < minor && minor < major);
    let length = d.length();
    if length == 0.0 {
        return None;
    }
    let dir = d / length;
    // Clip the ray (in distance s along `dir`) to the bounding sphere, enlarged a little: the
    // sphere touches the torus along its outer equator, and a root exactly on the boundary must
    // not be lost to rounding at the end of the interval.
    let bound = (major + minor) * (1.0 + 1e-6);
    let s_enter_exit = {
        let b = o.dot(dir);
        let closest = o - b * dir;
        let discriminant = bound * bound - closest.length_squared();
        if discriminant < 0.0 {
            return None;
        }
        let half_chord = discriminant.sqrt();
        (-b - half_chord, -b + half_chord)
    };
    let s_start = s_enter_exit.0.max(0.0);
    let s_end = s_enter_exit.1;
    if s_end < s_start {
        return None;
    }
    let entry = o + s_start * dir;

    // f(σ) = (|p|² + R² − r²)² − 4R²(x² + y²) for p = entry + σ·dir, expanded with
    // |p|² = σ² + 2bσ + |entry|² (dir is unit) and x² + y² = exσ² + 2fxσ + gx.
    let b = entry.dot(dir);
    let k = entry.length_squared() + major * major - minor * minor;
    let four_r2 = 4.0 * major * major;
    let ex = dir.x * dir.x + dir.y * dir.y;
    let fx = entry.x * dir.x + entry.y * dir.y;
    let gx = entry.x * entry.x + entry.y * entry.y;
    let coefficients = [
        k * k - four_r2 * gx,
        4.0 * b * k - 2.0 * four_r2 * fx,
        4.0 * b * b + 2.0 * k - four_r2 * ex,
        4.0 * b,
        1.0,
    ];
    let span = s_end - s_start;
    let (lo, hi) = first_root_bracket(&coefficients, 0.0, span)?;
    let sigma = polish_torus_root(entry, dir, major, minor, lo, hi);
    Some((s_start + sigma) / length)
}

/// Newton steps on the signed distance along the ray, kept inside the bracket [lo, hi] found by
/// bisection of the polynomial (the polynomial's rounding limits the bracket; the distance is
/// evaluated without cancellation).
fn polish_torus_root(entry: DVec3, dir: DVec3, major: f64, minor: f64, lo: f64, hi: f64) -> f64 {
    let mut sigma = 0.5 * (lo + hi);
    for _ in 0..4 {
        let p = entry + sigma * dir;
        let distance = torus_signed_distance(p, major, minor);
        if distance == 0.0 {
            break;
        }
        let gradient = torus_normal(p, major).normalize_or_zero();
        let slope = gradient.dot(dir);
        if slope == 0.0 {
            break;
        }
        let next = sigma - distance / slope;
        // Accept only steps that stay in the bracket and improve the distance.
        let p_next = entry + next * dir;
        if !(next >= lo && next <= hi)
            || torus_signed_distance(p_next, major, minor).abs() >= distance.abs()
        {
            break;
        }
        sigma = next;
    }
    sigma
}

/// Horner evaluation of `Σ c[i]·x^i`.
fn evaluate(coefficients: &[f64], x: f64) -> f64 {
    coefficients.iter().rev().fold(0.0, |acc, &c| acc * x + c)
}

/// The derivative's coefficients.
fn derivative(coefficients: &[f64]) -> Vec<f64> {
    coefficients
        .iter()
        .enumerate()
        .skip(1)
        .map(|(i, &c)| c * i as f64)
        .collect()
}

/// All real roots of the polynomial in `[lo, hi]`, ascending, each as a tight bracket
/// `(a, b)`: the critical points (roots of the derivative, found the same way) split the
/// interval into monotone pieces, each holding at most one root.
fn root_brackets(coefficients: &[f64], lo: f64, hi: f64) -> Vec<(f64, f64)> {
    let degree = coefficients.len().saturating_sub(1);
    if degree == 0 {
        return Vec::new();
    }
    let mut knots = vec![lo];
    if degree > 1 {
        knots.extend(
            root_brackets(&derivative(coefficients), lo, hi)
                .into_iter()
                .map(|(a, b)| 0.5 * (a + b)),
        );
    }
    knots.push(hi);
    let mut roots: Vec<(f64, f64)> = Vec::new();
    for pair in knots.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let (fa, fb) = (evaluate(coefficients, a), evaluate(coefficients, b));
        if fa == 0.0 {
            if roots.last().is_none_or(|&(_, last)| last < a) {
                roots.push((a, a));
            }
        } else if fb == 0.0 {
            roots.push((b, b));
        } else if (fa < 0.0) != (fb < 0.0) {
            roots.push(bisect(coefficients, a, b, fa));
        }
    }
    roots
}

/// Bisect a sign change of the polynomial on [a, b] (`fa` its value at a) to adjacent floats.
fn bisect(coefficients: &[f64], mut a: f64, mut b: f64, fa: f64) -> (f64, f64) {
    let negative_at_a = fa < 0.0;
    for _ in 0..200 {
        let mid = 0.5 * (a + b);
        if mid <= a || mid >= b {
            break;
        }
        let f = evaluate(coefficients, mid);
        if f == 0.0 {
            return (mid, mid);
        }
        if (f < 0.0) == negative_at_a {
            a = mid;
        } else {
            b = mid;
        }
    }
    (a, b)
}

/// The bracket of the smallest real root in [lo, hi].
fn first_root_bracket(coefficients: &[f64], lo: f64, hi: f64) -> Option<(f64, f64)> {
    root_brackets(coefficients, lo, hi).into_iter().next()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::lighting::{Light, LightModel};

    fn white_material() -> [Material; 2] {
        [Material {
            ambient: [0.0; 4],
            diffuse: [1.0; 4],
            ..Material::default()
        }; 2]
    }

    fn scene_with(object: Object, projection: DMat4, size: usize) -> Scene {
        Scene {
            camera: Camera::full_viewport(projection, size, size),
            objects: vec![object],
            lighting: Lighting {
                model: LightModel {
                    ambient: [0.0; 4],
                    ..LightModel::default()
                },
                lights: vec![Light::default()],
            },
            background: [0.0, 0.0, 0.0, 1.0],
        }
    }

    /// Window position of pixel (i, j)'s centre mapped to [-1, 1]² for a full viewport.
    fn ndc(i: usize, j: usize, size: usize) -> (f64, f64) {
        (
            2.0 * (i as f64 + 0.5) / size as f64 - 1.0,
            2.0 * (j as f64 + 0.5) / size as f64 - 1.0,
        )
    }

    #[test]
    fn orthographic_sphere_silhouette_and_normals() {
        let size = 64;
        let radius = 0.7;
        let sphere = Object {
            shape: Shape::Sphere {
                center: DVec3::ZERO,
                radius,
            },
            modelview: DMat4::from_translation(DVec3::new(0.0, 0.0, -5.0)),
            materials: white_material(),
        };
        let scene = scene_with(sphere, ortho(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0), size);
        let image = render(&scene, true);
        let caster = Caster::new(&scene);
        let colors = image.colors.as_ref().unwrap();
        for j in 0..size {
            for i in 0..size {
                let (x, y) = ndc(i, j, size);
                let inside = x * x + y * y < radius * radius;
                assert_eq!(image.coverage[j * size + i], inside, "pixel {i} {j}");
                if !inside {
                    assert_eq!(image.pixels[j * size + i], [0, 0, 0, 255]);
                    continue;
                }
                let hit = caster.cast(i as f64 + 0.5, j as f64 + 0.5).unwrap();
                let z = (radius * radius - x * x - y * y).sqrt();
                let expected = DVec3::new(x, y, z) / radius;
                assert!((hit.eye_normal - expected).length() < 1e-12);
                assert!((hit.eye_position - DVec3::new(x, y, z - 5.0)).length() < 1e-12);
                assert_eq!(hit.face, Face::Front);
                // Light along +z, white diffuse: the colour is n.z.
                assert!((colors[j * size + i][0] - expected.z).abs() < 1e-12);
                // Row 0 is at the bottom: the lower half of the image has y < 0.
                assert_eq!(hit.eye_position.y < 0.0, j < size / 2);
            }
        }
    }

    #[test]
    fn perspective_sphere_silhouette() {
        let size = 80;
        let (radius, distance) = (1.0, 4.0);
        let sphere = Object {
            shape: Shape::Sphere {
                center: DVec3::new(0.0, 0.0, -distance),
                radius,
            },
            modelview: DMat4::IDENTITY,
            materials: white_material(),
        };
        let scene = scene_with(sphere, perspective(40.0, 1.0, 0.5, 20.0), size);
        let image = render(&scene, false);
        let caster = Caster::new(&scene);
        let half_angle = (radius / distance).asin();
        let mut covered = 0;
        for j in 0..size {
            for i in 0..size {
                let (near, far) = caster.eye_segment(i as f64 + 0.5, j as f64 + 0.5).unwrap();
                let ray = (far - near).normalize();
                let angle = ray.dot(-DVec3::Z).acos();
                if (angle - half_angle).abs() < 1e-9 {
                    continue;
                }
                let inside = angle < half_angle;
                assert_eq!(image.coverage[j * size + i], inside, "pixel {i} {j}");
                covered += usize::from(inside);
                if let Some(hit) = caster.cast(i as f64 + 0.5, j as f64 + 0.5) {
                    let offset = hit.eye_position - DVec3::new(0.0, 0.0, -distance);
                    assert!((offset.length() - radius).abs() < 1e-12);
                    assert!((hit.eye_normal - offset / radius).length() < 1e-12);
                    // The visible side faces the eye.
                    assert!(hit.eye_normal.dot(-hit.eye_position) > 0.0);
                }
            }
        }
        assert!(covered > 100);
    }

    #[test]
    fn near_plane_cuts_into_the_sphere_and_shows_the_back_face() {
        // The eye sits inside the sphere: every ray hits the far side from within.
        let sphere = Object {
            shape: Shape::Sphere {
                center: DVec3::new(0.0, 0.0, -1.0),
                radius: 3.0,
            },
            modelview: DMat4::IDENTITY,
            materials: white_material(),
        };
        let scene = scene_with(sphere, perspective(60.0, 1.0, 0.5, 20.0), 4);
        let hit = Caster::new(&scene).cast(2.0, 2.0).unwrap();
        assert_eq!(hit.face, Face::Back);
        assert!((hit.eye_position.z + 4.0).abs() < 1e-12);
    }

    #[test]
    fn rectangle_bounds_and_scaled_modelview() {
        // A 2×1 rectangle in z = 0, scaled by 2 in x by the modelview: x ∈ [-2, 2] on screen.
        let rectangle = Object {
            shape: Shape::Rectangle {
                center: DVec3::ZERO,
                half_u: DVec3::new(1.0, 0.0, 0.0),
                half_v: DVec3::new(0.0, 0.5, 0.0),
            },
            modelview: DMat4::from_translation(DVec3::new(0.0, 0.0, -3.0))
                * DMat4::from_scale(DVec3::new(2.0, 1.0, 1.0)),
            materials: white_material(),
        };
        let scene = scene_with(rectangle, ortho(-4.0, 4.0, -4.0, 4.0, 1.0, 10.0), 16);
        let image = render(&scene, false);
        for j in 0..16 {
            for i in 0..16 {
                let (x, y) = ndc(i, j, 16);
                let inside = (x * 4.0).abs() <= 2.0 && (y * 4.0).abs() <= 0.5;
                assert_eq!(image.coverage[j * 16 + i], inside, "pixel {i} {j}");
                if inside {
                    // Normal +z, light +z, white: full diffuse.
                    assert_eq!(image.pixels[j * 16 + i], [255, 255, 255, 255]);
                }
            }
        }
    }

    /// The smallest t in [0, 1] where the signed distance changes sign, by dense marching and
    /// bisection: slow, independent of the quartic.
    fn march_torus(o: DVec3, d: DVec3, major: f64, minor: f64) -> Option<f64> {
        let steps = 20_000;
        let f = |t: f64| torus_signed_distance(o + t * d, major, minor);
        let mut previous = f(0.0);
        for k in 1..=steps {
            let t = k as f64 / steps as f64;
            let value = f(t);
            if (value < 0.0) != (previous < 0.0) {
                let (mut a, mut b) = ((k - 1) as f64 / steps as f64, t);
                for _ in 0..100 {
                    let mid = 0.5 * (a + b);
                    if (f(mid) < 0.0) == (previous < 0.0) {
                        a = mid;
                    } else {
                        b = mid;
                    }
                }
                return Some(0.5 * (a + b));
            }
            previous = value;
        }
        None
    }

    #[test]
    fn torus_hits_lie_on_the_torus_and_are_the_first() {
        let (major, minor) = (1.0, 0.35);
        let mut hits = 0;
        let mut misses = 0;
        // A fan of rays from several origins, including some starting inside the tube and
        // some through the hole.
        let origins = [
            DVec3::new(0.0, 0.0, 5.0),
            DVec3::new(3.0, -2.0, 1.0),
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(-4.0, 0.3, 0.1),
        ];
        for &origin in &origins {
            for a in 0..40 {
                for b in 0..40 {
                    let target = DVec3::new(
                        -1.6 + 3.2 * a as f64 / 39.0,
                        -1.6 + 3.2 * b as f64 / 39.0,
                        0.2 * (a as f64 - b as f64) / 39.0,
                    );
                    let d = (target - origin) * 2.0;
                    let found = intersect(
                        &Shape::Torus {
                            major_radius: major,
                            minor_radius: minor,
                        },
                        origin,
                        d,
                        1.0,
                    );
                    let marched = march_torus(origin, d, major, minor);
                    match (found, marched) {
                        (Some((t, p, n)), Some(t_march)) => {
                            assert!(
                                torus_signed_distance(p, major, minor).abs() < 1e-9,
                                "hit off the torus"
                            );
                            let quartic = {
                                let s = p.length_squared() + major * major - minor * minor;
                                s * s - 4.0 * major * major * (p.x * p.x + p.y * p.y)
                            };
                            assert!(quartic.abs() < 1e-9, "implicit {quartic}");
                            assert!((t - t_march).abs() < 1e-7, "{t} vs {t_march}");
                            // The normal is perpendicular to the surface: unit length r.
                            assert!((n.length() - minor).abs() < 1e-9);
                            hits += 1;
                        }
                        (None, None) => misses += 1,
                        (found, marched) => {
                            // Only grazing rays may disagree (the march steps over a tangent).
                            let t = found.map(|f| f.0).or(marched).unwrap();
                            let p = origin + t * d;
                            let n = torus_normal(p, major).normalize();
                            assert!(
                                n.dot(d.normalize()).abs() < 1e-3,
                                "{origin} {target}: {found:?} vs {marched:?}"
                            );
                        }
                    }
                }
            }
        }
        assert!(hits > 1000 && misses > 100, "{hits} hits, {misses} misses");
    }

    #[test]
    fn torus_axis_ray_goes_through_the_hole() {
        let torus = Shape::Torus {
            major_radius: 1.0,
            minor_radius: 0.25,
        };
        assert!(
            intersect(
                &torus,
                DVec3::new(0.0, 0.0, 5.0),
                DVec3::new(0.0, 0.0, -10.0),
                1.0
            )
            .is_none()
        );
        // Along the x axis from outside: hits the outer equator at x = 1.25.
        let (t, p, _) = intersect(
            &torus,
            DVec3::new(5.0, 0.0, 0.0),
            DVec3::new(-10.0, 0.0, 0.0),
            1.0,
        )
        .unwrap();
        assert!((p.x - 1.25).abs() < 1e-14 && (t - 0.375).abs() < 1e-15);
        // From the centre outwards: the inner equator at x = 0.75.
        let (_, p, n) = intersect(&torus, DVec3::ZERO, DVec3::new(10.0, 0.0, 0.0), 1.0).unwrap();
        assert!((p.x - 0.75).abs() < 1e-14);
        assert!(n.x < 0.0);
        // A grazing ray tangent to the top of the tube, just above it: miss; just below: hit.
        let above = DVec3::new(-5.0, 1.0, 0.25 + 1e-9);
        assert!(intersect(&torus, above, DVec3::new(10.0, 0.0, 0.0), 1.0).is_none());
        let below = DVec3::new(-5.0, 1.0, 0.25 - 1e-6);
        let (_, p, _) = intersect(&torus, below, DVec3::new(10.0, 0.0, 0.0), 1.0).unwrap();
        assert!(torus_signed_distance(p, 1.0, 0.25).abs() < 1e-12);
    }

    #[test]
    fn rendered_torus_pixels_lie_on_the_torus() {
        let torus = Object {
            shape: Shape::Torus {
                major_radius: 1.0,
                minor_radius: 0.4,
            },
            modelview: DMat4::from_translation(DVec3::new(0.0, 0.0, -5.0))
                * DMat4::from_rotation_x(1.0)
                * DMat4::from_rotation_z(0.3),
            materials: white_material(),
        };
        let scene = scene_with(torus, perspective(45.0, 1.0, 1.0, 20.0), 48);
        let caster = Caster::new(&scene);
        let image = render(&scene, true);
        let mut covered = 0;
        for j in 0..48 {
            for i in 0..48 {
                if let Some(hit) = caster.cast(i as f64 + 0.5, j as f64 + 0.5) {
                    covered += 1;
                    assert!(torus_signed_distance(hit.object_position, 1.0, 0.4).abs() < 1e-9);
                    assert_eq!(hit.face, Face::Front);
                    let c = image.colors.as_ref().unwrap()[j * 48 + i];
                    assert!(c.iter().all(|x| (0.0..=1.0).contains(x)));
                }
            }
        }
        assert!(covered > 200);
        // The hole shows the background at the centre pixel (the torus is tilted by 1 rad, so
        // the hole is still open along the view axis).
        assert!(!image.coverage[24 * 48 + 24]);
    }

    #[test]
    fn quartic_root_isolation_finds_close_roots() {
        // (x − 0.3)(x − 0.3 − 1e-7)(x − 2)(x + 1): two roots 1e-7 apart.
        let roots = [0.3, 0.3 + 1e-7, 2.0, -1.0];
        let mut c = vec![1.0];
        for r in roots {
            // Multiply by (x − r).
            let mut next = vec![0.0; c.len() + 1];
            for (i, &ci) in c.iter().enumerate() {
                next[i + 1] += ci;
                next[i] -= r * ci;
            }
            c = next;
        }
        let found = root_brackets(&c, 0.0, 3.0);
        assert_eq!(found.len(), 3, "{found:?}");
        // A near-double root is ill-conditioned: f' ≈ 1e-7 there, so rounding of f (1e-16)
        // moves it by about 1e-9. Torus roots are polished on the exact distance afterwards.
        assert!((found[0].0 - 0.3).abs() < 2e-9);
        assert!((found[1].0 - 0.3 - 1e-7).abs() < 2e-9);
        assert!((found[2].0 - 2.0).abs() < 1e-12);
    }
}
