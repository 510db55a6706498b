//! The OpenGL 1.x lighting equation for one surface point, in f64, with an optional
//! Torrance-Sparrow (Cook-Torrance) specular term in place of Blinn-Phong.
//!
//! # The GL equation (OpenGL 2.1 §2.14.1, equation 2.1; the paper's equations 6 and 7)
//!
//! All vectors are in eye space; the viewer sits at the origin. For a surface point `V` with unit
//! normal `n`, the primary colour is
//!
//! ```text
//! c = e_cm + a_cm·a_cs
//!   + Σ_i att_i · spot_i · [ a_cm·a_cli + max(n·L_i, 0)·d_cm·d_cli + f_i · S_i · s_cm·s_cli ]
//! ```
//!
//! with (products of colours are per channel):
//!
//! - `L_i`, the unit vector from `V` to the light: `normalize(P_i.xyz)` for a directional light
//!   (`P_i.w = 0`), `normalize(P_i.xyz / P_i.w − V)` for a positional one.
//! - `att_i = 1 / (k_c + k_l·d + k_q·d²)` with `d = |P_i.xyz / P_i.w − V|` for positional
//!   lights, 1 for directional ones.
//! - `spot_i = 1` when the cutoff is 180°; otherwise `s = −L_i·ŝ_i` (ŝ the normalized spot
//!   direction) and `spot_i = s^e_i` if `s > cos(cutoff_i)`, else 0. The test is strict and
//!   `cos(cutoff)` is clamped to ≥ 0, as in Mesa (the spec writes ≥; the two differ only on the
//!   cone itself). Spots apply to directional lights too.
//! - `f_i = 1` if `n·L_i > 0`, else 0.
//! - Blinn-Phong: `S_i = max(n·h_i, 0)^s_rm` with the half vector `h_i = normalize(L_i + v)`,
//!   where `v = (0, 0, 1)` for the infinite viewer and `v = normalize(−V)` for the local viewer.
//!   As in Mesa (gallivm's pow), `S_i = 0` whenever `n·h_i ≤ 0`, even for `s_rm = 0`.
//! - Alpha is the diffuse material alpha.
//!
//! With separate specular (GL_SEPARATE_SPECULAR_COLOR), the `f_i·S_i·s_cm·s_cli` terms go to a
//! secondary colour instead; the fragment colour is then `clamp(clamp(primary) + clamp(secondary))`
//! (Mesa clamps both per vertex and sums per fragment), otherwise `clamp(primary)`.
//!
//! Two-sided lighting: on a back face (`LightModel::two_side` and [`Face::Back`]) the normal is
//! negated and the back material is used. Without two-sided lighting back faces are lit as front
//! faces, with the normal as given.
//!
//! # Torrance-Sparrow (the paper's §5.3.1; Cook and Torrance 1982)
//!
//! [`SpecularModel::TorranceSparrow`] replaces `S_i` by the microfacet term, with `v` as above,
//! `h = normalize(L + v)`, and the dot products `nl = n·L`, `nv = n·v`, `nh = n·h`, `vh = v·h`:
//!
//! ```text
//! S = π · D(nh) · G · F(vh) / (4 · nv)                        (nl > 0, nv > 0, else 0)
//! D(nh) = exp(−tan²α / m²) / (π · m² · cos⁴α),  cos α = nh     (Beckmann, roughness m)
//! G = min(1, 2·nh·nv / vh, 2·nh·nl / vh)                       (shadowing and masking)
//! F = F0 + (1 − F0)·(1 − vh)⁵                                  (Schlick), or exactly:
//! F = ½ · ((g − c)/(g + c))² · (1 + ((c(g + c) − 1)/(c(g − c) + 1))²),
//!     c = vh, g = √(η² − 1 + c²), η = (1 + √F0)/(1 − √F0)      (unpolarized, dielectric)
//! ```
//!
//! This is the radiance of the BRDF `D·G·F / (4·nl·nv)` under the light's irradiance
//! `nl · s_cli`, scaled by π for the same reason the GL diffuse term has no 1/π: a white
//! Lambertian material (`d_cm = 1`) facing the light gives exactly `d_cli`. The BRDF's `nl` cancels
//! against the irradiance's, which is why `nl` appears only through `G`. `s_cm` tints the term
//! (white for a purely physical material); `F0` is the reflectance at normal incidence.
//!
//! Numerical limits, all explicit so that no NaN, Inf or negative value can arise:
//! - `m` is clamped to ≥ [`MIN_ROUGHNESS`] (1e-4): at `m → 0` `D` tends to a Dirac delta, which a
//!   point light cannot hit; the clamp keeps the peak `F0 / (4 m²)` finite.
//! - `D = 0` for `nh ≤ 0`, and when `tan²α / m²` exceeds 745 (`exp` underflows there, while
//!   `cos⁴α` could underflow too and give 0/0).
//! - `G / nv` is computed as `min(vh, 2·nh·nv, 2·nh·nl) / nv / vh`: as `nv → 0` the limit is
//!   `2·nh / vh`, finite, and no intermediate overflows. As `nl → 0` the term goes to 0 linearly.
//! - When `L + v` is shorter than [`HALF_VECTOR_EPSILON`] the half vector is undefined (light and
//!   viewer opposite); then `nl > 0` and `nv > 0` can hold only at grazing angles on both sides,
//!   and the term is taken as 0, as for Blinn-Phong.
//! - `F0` is clamped to [0, 1]; `F0 = 0` gives `F = 0` and `F0 = 1` gives `F = 1` exactly (the
//!   exact formula would compute 0/0 and ∞/∞ there).

use glam::DVec3;

/// The smallest Beckmann roughness used; smaller values (and NaN) are raised to it.
pub const MIN_ROUGHNESS: f64 = 1e-4;

/// Below this length of `L + v` the half vector is undefined and the specular term is 0.
pub const HALF_VECTOR_EPSILON: f64 = 1e-9;

/// GL_MAX_LIGHTS.
pub const MAX_LIGHTS: usize = 8;

/// An RGBA colour in f64.
pub type Rgba = [f64; 4];

/// One light source, in eye coordinates (as GL stores it after transforming by the modelview
/// current at the glLight call).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    pub ambient: Rgba,
    pub diffuse: Rgba,
    pub specular: Rgba,
    /// Homogeneous eye position; `w = 0` is a directional light towards `xyz`.
    pub position: [f64; 4],
    /// Eye-space spot direction (need not be unit length).
    pub spot_direction: DVec3,
    pub spot_exponent: f64,
    /// In degrees; 180 disables the cone.
    pub spot_cutoff: f64,
    /// Constant, linear and quadratic attenuation.
    pub attenuation: [f64; 3],
}

impl Default for Light {
    /// GL_LIGHT0's initial state: white, directional along +z, no spot, no attenuation.
    fn default() -> Light {
        Light {
            ambient: [0.0, 0.0, 0.0, 1.0],
            diffuse: [1.0; 4],
            specular: [1.0; 4],
            position: [0.0, 0.0, 1.0, 0.0],
            spot_direction: DVec3::new(0.0, 0.0, -1.0),
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            attenuation: [1.0, 0.0, 0.0],
        }
    }
}

/// One face's material. `roughness` and `fresnel_f0` are used only by
/// [`SpecularModel::TorranceSparrow`], `shininess` only by Blinn-Phong.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    pub ambient: Rgba,
    pub diffuse: Rgba,
    pub specular: Rgba,
    pub emission: Rgba,
    pub shininess: f64,
    /// Beckmann roughness m (the RMS slope of the microfacets).
    pub roughness: f64,
    /// Fresnel reflectance at normal incidence.
    pub fresnel_f0: f64,
}

impl Default for Material {
    /// GL's initial material, with a moderately rough dielectric for Torrance-Sparrow.
    fn default() -> Material {
        Material {
            ambient: [0.2, 0.2, 0.2, 1.0],
            diffuse: [0.8, 0.8, 0.8, 1.0],
            specular: [0.0, 0.0, 0.0, 1.0],
            emission: [0.0, 0.0, 0.0, 1.0],
            shininess: 0.0,
            roughness: 0.3,
            fresnel_f0: 0.04,
        }
    }
}

/// How the Torrance-Sparrow Fresnel factor is computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fresnel {
    /// Schlick's approximation `F0 + (1 − F0)(1 − v·h)⁵`.
    Schlick,
    /// The unpolarized dielectric Fresnel equation, with η derived from F0.
    Exact,
}

/// The specular term of the lighting equation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SpecularModel {
    /// GL 1.x: `max(n·h, 0)^shininess`.
    BlinnPhong,
    /// The microfacet term of the module documentation.
    TorranceSparrow { fresnel: Fresnel },
}

/// glLightModel state, plus the choice of specular model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightModel {
    pub ambient: Rgba,
    pub local_viewer: bool,
    pub two_side: bool,
    pub separate_specular: bool,
    pub specular_model: SpecularModel,
}

impl Default for LightModel {
    fn default() -> LightModel {
        LightModel {
            ambient: [0.2, 0.2, 0.2, 1.0],
            local_viewer: false,
            two_side: false,
            separate_specular: false,
            specular_model: SpecularModel::BlinnPhong,
        }
    }
}

/// Which side of the surface the viewer sees (window-space facing in GL).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Face {
    Front,
    Back,
}

/// The point being lit, in eye coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfacePoint {
    pub position: DVec3,
    /// The front-face normal; used as given (callers normalize it, as GL_NORMALIZE would).
    pub normal: DVec3,
    pub face: Face,
}

/// The result of lighting one point, unclamped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LitColor {
    pub primary: Rgba,
    /// The specular sum with separate specular, zero otherwise (then it is in `primary`).
    pub secondary: [f64; 3],
}

impl LitColor {
    /// The fragment colour GL would write: `clamp(clamp(primary) + clamp(secondary))`, alpha from
    /// the primary colour. NaN channels become 0.
    pub fn fragment(&self) -> Rgba {
        let mut out = [0.0; 4];
        for (i, channel) in out.iter_mut().enumerate().take(3) {
            *channel = clamp_unit(clamp_unit(self.primary[i]) + clamp_unit(self.secondary[i]));
        }
        out[3] = clamp_unit(self.primary[3]);
        out
    }
}

/// Clamp to [0, 1], NaN to 0.
pub fn clamp_unit(c: f64) -> f64 {
    if c > 0.0 { c.min(1.0) } else { 0.0 }
}

/// A colour in [0, 1] (clamped here) to 8 bits: `c · 255` rounded half to even, as Mesa converts
/// (there the product is an f32; here it is exact to f64 precision).
pub fn unorm8(c: f64) -> u8 {
    (clamp_unit(c) * 255.0).round_ties_even() as u8
}

/// [`unorm8`] per channel.
pub fn unorm8x4(c: Rgba) -> [u8; 4] {
    [unorm8(c[0]), unorm8(c[1]), unorm8(c[2]), unorm8(c[3])]
}

/// The lights and the light model: everything but the surface and its material.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Lighting {
    pub model: LightModel,
    /// The enabled lights, at most [`MAX_LIGHTS`].
    pub lights: Vec<Light>,
}

impl Lighting {
    /// Light `point` with `materials` (`[front, back]`).
    pub fn shade(&self, materials: &[Material; 2], point: &SurfacePoint) -> LitColor {
        debug_assert!(self.lights.len() <= MAX_LIGHTS);
        let back = self.model.two_side && point.face == Face::Back;
        let (material, normal) = if back {
            (&materials[1], -point.normal)
        } else {
            (&materials[0], point.normal)
        };
        let viewer = if self.model.local_viewer {
            (-point.position).normalize_or_zero()
        } else {
            DVec3::Z
        };

        let mut color =
            DVec3::from_slice(&material.emission) + mul3(&material.ambient, &self.model.ambient);
        let mut specular_sum = DVec3::ZERO;
        for light in &self.lights {
            let (to_light, attenuation) = direction_and_attenuation(light, point.position);
            let weight = attenuation * spot_factor(light, to_light);
            if weight == 0.0 {
                continue;
            }
            let n_dot_l = normal.dot(to_light);
            let mut term = mul3(&material.ambient, &light.ambient);
            if n_dot_l > 0.0 {
                term += n_dot_l * mul3(&material.diffuse, &light.diffuse);
                let s = specular_coefficient(
                    self.model.specular_model,
                    material,
                    normal,
                    to_light,
                    viewer,
                );
                specular_sum += weight * s * mul3(&material.specular, &light.specular);
            }
            color += weight * term;
        }

        let alpha = material.diffuse[3];
        if self.model.separate_specular {
            LitColor {
                primary: [color.x, color.y, color.z, alpha],
                secondary: specular_sum.to_array(),
            }
        } else {
            let sum = color + specular_sum;
            LitColor {
                primary: [sum.x, sum.y, sum.z, alpha],
                secondary: [0.0; 3],
            }
        }
    }

    /// The lighting of a GL state, widened to f64: the enabled lights and the light model,
    /// including the GL_FIXEDGL_SPECULAR_MODEL and GL_FIXEDGL_FRESNEL_MODEL choices.
    pub fn from_gl_state(state: &crate::state::LightingState) -> Lighting {
        let widen4 = |v: [f32; 4]| v.map(f64::from);
        let lights = state
            .lights
            .iter()
            .filter(|l| l.enabled)
            .map(|l| Light {
                ambient: widen4(l.ambient),
                diffuse: widen4(l.diffuse),
                specular: widen4(l.specular),
                position: widen4(l.position),
                spot_direction: DVec3::from_array(l.spot_direction.map(f64::from)),
                spot_exponent: f64::from(l.spot_exponent),
                spot_cutoff: f64::from(l.spot_cutoff),
                attenuation: l.attenuation.map(f64::from),
            })
            .collect();
        let m = &state.model;
        Lighting {
            model: LightModel {
                ambient: widen4(m.ambient),
                local_viewer: m.local_viewer,
                two_side: m.two_side,
                separate_specular: m.separate_specular,
                specular_model: match m.specular_model {
                    crate::state::lighting::SpecularModel::BlinnPhong => SpecularModel::BlinnPhong,
                    crate::state::lighting::SpecularModel::TorranceSparrow => {
                        SpecularModel::TorranceSparrow {
                            fresnel: match m.fresnel {
                                crate::state::lighting::FresnelModel::Schlick => Fresnel::Schlick,
                                crate::state::lighting::FresnelModel::Exact => Fresnel::Exact,
                            },
                        }
                    }
                },
            },
            lights,
        }
    }
}

impl Material {
    /// A GL material widened to f64, with its GL_FIXEDGL_ROUGHNESS and GL_FIXEDGL_FRESNEL_F0.
    pub fn from_gl(m: &crate::state::lighting::Material) -> Material {
        let widen4 = |v: [f32; 4]| v.map(f64::from);
        Material {
            ambient: widen4(m.ambient),
            diffuse: widen4(m.diffuse),
            specular: widen4(m.specular),
            emission: widen4(m.emission),
            shininess: f64::from(m.shininess),
            roughness: f64::from(m.roughness),
            fresnel_f0: f64::from(m.fresnel_f0),
        }
    }

    /// `[front, back]` of a GL lighting state.
    pub fn pair_from_gl_state(state: &crate::state::LightingState) -> [Material; 2] {
        state.materials.each_ref().map(Material::from_gl)
    }
}

/// Per-channel product of the RGB parts of two colours.
fn mul3(a: &Rgba, b: &Rgba) -> DVec3 {
    DVec3::new(a[0] * b[0], a[1] * b[1], a[2] * b[2])
}

/// The unit vector from `point` to the light, and the distance attenuation.
fn direction_and_attenuation(light: &Light, point: DVec3) -> (DVec3, f64) {
    let [x, y, z, w] = light.position;
    if w == 0.0 {
        return (DVec3::new(x, y, z).normalize_or_zero(), 1.0);
    }
    let offset = DVec3::new(x, y, z) / w - point;
    let distance = offset.length();
    // A light exactly at the point has no direction: n·L = 0 then, so only ambient remains.
    let direction = if distance > 0.0 {
        offset / distance
    } else {
        DVec3::ZERO
    };
    let [kc, kl, kq] = light.attenuation;
    let denominator = kc + kl * distance + kq * distance * distance;
    // GL forbids negative factors; all zero would be 1/0, which we take as no light.
    let attenuation = if denominator > 0.0 {
        1.0 / denominator
    } else {
        0.0
    };
    (direction, attenuation)
}

/// The spot factor for the light direction `to_light`.
fn spot_factor(light: &Light, to_light: DVec3) -> f64 {
    if light.spot_cutoff == 180.0 {
        return 1.0;
    }
    let cos_cutoff = light.spot_cutoff.to_radians().cos().max(0.0);
    let s = -to_light.dot(light.spot_direction.normalize_or_zero());
    if s > cos_cutoff {
        s.powf(light.spot_exponent)
    } else {
        0.0
    }
}

/// `S` of the module documentation (before the `s_cm·s_cli` product), for `n·L > 0`.
fn specular_coefficient(
    model: SpecularModel,
    material: &Material,
    normal: DVec3,
    to_light: DVec3,
    viewer: DVec3,
) -> f64 {
    let sum = to_light + viewer;
    let sum_length = sum.length();
    if sum_length < HALF_VECTOR_EPSILON {
        return 0.0;
    }
    let half = sum / sum_length;
    let n_dot_h = normal.dot(half);
    match model {
        SpecularModel::BlinnPhong => {
            if n_dot_h > 0.0 {
                n_dot_h.powf(material.shininess)
            } else {
                0.0
            }
        }
        SpecularModel::TorranceSparrow { fresnel } => torrance_sparrow(
            n_dot_h,
            normal.dot(viewer),
            normal.dot(to_light),
            viewer.dot(half),
            material.roughness,
            material.fresnel_f0,
            fresnel,
        ),
    }
}

/// `S = π·D·G·F / (4·nv)` from the dot products; see the module documentation for the limits.
pub fn torrance_sparrow(
    n_dot_h: f64,
    n_dot_v: f64,
    n_dot_l: f64,
    v_dot_h: f64,
    roughness: f64,
    f0: f64,
    fresnel: Fresnel,
) -> f64 {
    let inputs = [n_dot_l, n_dot_v, n_dot_h, v_dot_h];
    if inputs.iter().any(|x| x.is_nan() || *x <= 0.0) {
        return 0.0;
    }
    let (n_dot_h, n_dot_v, n_dot_l, v_dot_h) = (
        n_dot_h.min(1.0),
        n_dot_v.min(1.0),
        n_dot_l.min(1.0),
        v_dot_h.min(1.0),
    );
    let d = beckmann(n_dot_h, roughness);
    if d == 0.0 {
        return 0.0;
    }
    let g_over_n_dot_v = (v_dot_h
        .min(2.0 * n_dot_h * n_dot_v)
        .min(2.0 * n_dot_h * n_dot_l)
        / n_dot_v)
        / v_dot_h;
    let f = fresnel_factor(v_dot_h, f0, fresnel);
    std::f64::consts::PI * d * g_over_n_dot_v * f / 4.0
}

/// The Beckmann distribution `exp(−tan²α/m²) / (π m² cos⁴α)` for `cos α = n_dot_h ∈ (0, 1]`.
pub fn beckmann(n_dot_h: f64, roughness: f64) -> f64 {
    if n_dot_h.is_nan() || n_dot_h <= 0.0 {
        return 0.0;
    }
    let n_dot_h = n_dot_h.min(1.0);
    let m2 = roughness.max(MIN_ROUGHNESS).powi(2);
    let c2 = n_dot_h * n_dot_h;
    // sin²α as (1 − c)(1 + c): no cancellation of c² against 1 near c = 1, where a small m
    // magnifies any error in tan²α.
    let sin2 = (1.0 - n_dot_h) * (1.0 + n_dot_h);
    let exponent = sin2 / (c2 * m2);
    // exp(−745) is 0 in f64; stopping here also keeps cos⁴α away from underflow.
    if exponent >= 745.0 {
        return 0.0;
    }
    (-exponent).exp() / (std::f64::consts::PI * m2 * c2 * c2)
}

/// The Fresnel reflectance at `cos θ = v_dot_h ∈ (0, 1]` for normal-incidence reflectance `f0`.
pub fn fresnel_factor(v_dot_h: f64, f0: f64, fresnel: Fresnel) -> f64 {
    let f0 = clamp_unit(f0);
    let c = v_dot_h.clamp(0.0, 1.0);
    match fresnel {
        Fresnel::Schlick => f0 + (1.0 - f0) * (1.0 - c).powi(5),
        Fresnel::Exact => {
            if f0 == 0.0 {
                return 0.0;
            }
            let root = f0.sqrt();
            if root >= 1.0 {
                return 1.0;
            }
            let eta = (1.0 + root) / (1.0 - root);
            let g = (eta * eta - 1.0 + c * c).sqrt();
            let a = (g - c) / (g + c);
            let b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0);
            (0.5 * a * a * (1.0 + b * b)).min(1.0)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const EPS: f64 = 1e-12;

    fn front(position: DVec3, normal: DVec3) -> SurfacePoint {
        SurfacePoint {
            position,
            normal,
            face: Face::Front,
        }
    }

    fn one_light(light: Light) -> Lighting {
        Lighting {
            model: LightModel::default(),
            lights: vec![light],
        }
    }

    fn assert_rgb(c: Rgba, expected: [f64; 3]) {
        for i in 0..3 {
            assert!(
                (c[i] - expected[i]).abs() < EPS,
                "channel {i}: {} != {}",
                c[i],
                expected[i]
            );
        }
    }

    #[test]
    fn directional_light_diffuse_and_ambient() {
        let lighting = one_light(Light::default());
        let materials = [Material::default(); 2];
        // n·l = 1: emission 0 + 0.2·0.2 + 0.8.
        let c = lighting.shade(&materials, &front(DVec3::ZERO, DVec3::Z));
        assert_rgb(c.primary, [0.84; 3]);
        assert_eq!(c.primary[3], 1.0);
        // n·l = cos 60° = 0.5.
        let n = DVec3::new(60f64.to_radians().sin(), 0.0, 60f64.to_radians().cos());
        let c = lighting.shade(&materials, &front(DVec3::ZERO, n));
        assert_rgb(c.primary, [0.04 + 0.4; 3]);
        // Facing away: only the global ambient.
        let c = lighting.shade(&materials, &front(DVec3::ZERO, -DVec3::X));
        assert_rgb(c.primary, [0.04; 3]);
    }

    #[test]
    fn blinn_phong_infinite_and_local_viewer() {
        let lighting = one_light(Light::default());
        let material = Material {
            diffuse: [0.0, 0.0, 0.0, 1.0],
            ambient: [0.0; 4],
            specular: [1.0; 4],
            shininess: 2.0,
            ..Material::default()
        };
        // Light and infinite viewer along +z: h = z, so S = cos²θ for a normal tilted by θ.
        let tilt = 60f64.to_radians();
        let n = DVec3::new(tilt.sin(), 0.0, tilt.cos());
        let c = lighting.shade(&[material; 2], &front(DVec3::new(3.0, 1.0, -5.0), n));
        assert_rgb(c.primary, [0.25; 3]);

        // Local viewer: point at (1, 0, −1), light along +x, normal at 45° in the xz plane.
        let mut lighting = one_light(Light {
            position: [1.0, 0.0, 0.0, 0.0],
            ..Light::default()
        });
        lighting.model.local_viewer = true;
        let material = Material {
            shininess: 1.0,
            ..material
        };
        let n = DVec3::new(1.0, 0.0, 1.0).normalize();
        let c = lighting.shade(&[material; 2], &front(DVec3::new(1.0, 0.0, -1.0), n));
        // L = x, v = (−1, 0, 1)/√2: the half vector bisects 0° and 135° at 67.5° from x, i.e.
        // (cos 67.5°, 0, sin 67.5°); n is at 45°, so n·h = cos 22.5°.
        assert_rgb(c.primary, [22.5f64.to_radians().cos(); 3]);
    }

    #[test]
    fn spot_on_and_off_the_cone() {
        let spot = Light {
            position: [0.0, 0.0, 5.0, 1.0],
            spot_direction: DVec3::new(0.0, 0.0, -2.0),
            spot_cutoff: 30.0,
            spot_exponent: 4.0,
            ..Light::default()
        };
        let lighting = one_light(spot);
        let materials = [Material {
            ambient: [0.0; 4],
            diffuse: [1.0; 4],
            ..Material::default()
        }; 2];
        let lit = |x: f64| {
            let p = DVec3::new(x, 0.0, 0.0);
            lighting.shade(&materials, &front(p, DVec3::Z)).primary[0]
        };
        // On the axis: s = 1, n·L = 1.
        assert!((lit(0.0) - 1.0).abs() < EPS);
        // Inside the cone: s = n·L = cos θ, spot = cos⁴θ.
        let edge = 5.0 * 30f64.to_radians().tan();
        let x = edge * (1.0 - 1e-9);
        let cos = 5.0 / (x * x + 25.0f64).sqrt();
        assert!((lit(x) - cos.powi(5)).abs() < EPS);
        // Just outside: dark.
        assert_eq!(lit(edge * (1.0 + 1e-9)), 0.0);
        // Exactly on the cone: cutoff 0 along the axis gives s = 1 = cos 0, and Mesa's strict
        // test leaves it dark (the spec's ≥ would light it).
        let lighting = one_light(Light {
            spot_cutoff: 0.0,
            ..spot
        });
        let c = lighting.shade(&materials, &front(DVec3::ZERO, DVec3::Z));
        assert_eq!(c.primary[0], 0.0);
        // A spot on a directional light uses the light direction: (0,0,1) against (0,0,-1).
        let lighting = one_light(Light {
            position: [0.0, 0.0, 1.0, 0.0],
            spot_cutoff: 10.0,
            ..spot
        });
        let c = lighting.shade(&materials, &front(DVec3::new(7.0, 7.0, 0.0), DVec3::Z));
        assert!((c.primary[0] - 1.0).abs() < EPS);
    }

    #[test]
    fn attenuation_scales_every_term() {
        let light = Light {
            position: [0.0, 0.0, 2.0, 1.0],
            ambient: [0.5, 0.5, 0.5, 1.0],
            attenuation: [1.0, 0.5, 0.25],
            ..Light::default()
        };
        let lighting = Lighting {
            model: LightModel {
                ambient: [0.0; 4],
                ..LightModel::default()
            },
            lights: vec![light],
        };
        let materials = [Material {
            ambient: [1.0; 4],
            diffuse: [1.0; 4],
            ..Material::default()
        }; 2];
        // d = 2: att = 1 / (1 + 1 + 1); ambient 0.5 and diffuse 1 are both attenuated.
        let c = lighting.shade(&materials, &front(DVec3::ZERO, DVec3::Z));
        assert_rgb(c.primary, [1.5 / 3.0; 3]);
        // A homogeneous position divides by w first: (0, 0, 4, 2) is the same light.
        let lighting = Lighting {
            lights: vec![Light {
                position: [0.0, 0.0, 4.0, 2.0],
                ..light
            }],
            ..lighting
        };
        let c = lighting.shade(&materials, &front(DVec3::ZERO, DVec3::Z));
        assert_rgb(c.primary, [1.5 / 3.0; 3]);
    }

    #[test]
    fn two_sided_uses_back_material_and_negated_normal() {
        let mut lighting = one_light(Light::default());
        let back = Material {
            diffuse: [0.0, 1.0, 0.0, 0.5],
            ambient: [0.0; 4],
            ..Material::default()
        };
        let materials = [Material::default(), back];
        let point = SurfacePoint {
            position: DVec3::ZERO,
            normal: -DVec3::Z,
            face: Face::Back,
        };
        // One-sided: front material, normal as given (facing away): ambient only.
        assert_rgb(lighting.shade(&materials, &point).primary, [0.04; 3]);
        lighting.model.two_side = true;
        let c = lighting.shade(&materials, &point);
        assert_rgb(c.primary, [0.0, 1.0, 0.0]);
        assert_eq!(c.primary[3], 0.5);
    }

    #[test]
    fn separate_specular_is_clamped_separately() {
        let mut lighting = one_light(Light::default());
        let material = Material {
            diffuse: [1.0; 4],
            specular: [1.0; 4],
            ..Material::default()
        };
        let point = front(DVec3::ZERO, DVec3::Z);
        let single = lighting.shade(&[material; 2], &point);
        assert_rgb(single.primary, [0.04 + 1.0 + 1.0; 3]);
        lighting.model.separate_specular = true;
        let separate = lighting.shade(&[material; 2], &point);
        assert_rgb(separate.primary, [1.04; 3]);
        assert_eq!(separate.secondary, [1.0; 3]);
        assert_eq!(separate.fragment(), [1.0; 4]);
        assert_eq!(unorm8x4(separate.fragment()), [255; 4]);
    }

    #[test]
    fn unorm8_rounds_half_to_even() {
        assert_eq!(unorm8(0.5 / 255.0), 0);
        assert_eq!(unorm8(1.5 / 255.0), 2);
        assert_eq!(unorm8(2.5 / 255.0), 2);
        assert_eq!(unorm8(-1.0), 0);
        assert_eq!(unorm8(f64::NAN), 0);
        assert_eq!(unorm8(7.0), 255);
    }

    #[test]
    fn gl_state_conversion_keeps_enabled_lights() {
        let mut state = crate::state::LightingState::default();
        state.lights[3].enabled = true;
        state.lights[3].diffuse = [0.25, 0.5, 0.75, 1.0];
        state.model.two_side = true;
        let lighting = Lighting::from_gl_state(&state);
        assert_eq!(lighting.lights.len(), 1);
        assert_eq!(lighting.lights[0].diffuse, [0.25, 0.5, 0.75, 1.0]);
        assert!(lighting.model.two_side);
        let materials = Material::pair_from_gl_state(&state);
        assert_eq!(
            materials[1].diffuse,
            [f64::from(0.8f32), f64::from(0.8f32), f64::from(0.8f32), 1.0]
        );
    }

    #[test]
    fn torrance_sparrow_mirror_configuration() {
        // n = v = L: h = n, D = 1/(π m²), G = 1, F = F0, so S = F0 / (4 m²).
        for &m in &[1e-4, 0.01, 0.3, 1.0] {
            for &f0 in &[0.0, 0.04, 0.5, 1.0] {
                let s = torrance_sparrow(1.0, 1.0, 1.0, 1.0, m, f0, Fresnel::Schlick);
                let expected = f0 / (4.0 * m * m);
                assert!(
                    (s - expected).abs() <= 1e-12 * expected.max(1.0),
                    "{m} {f0}"
                );
                let s = torrance_sparrow(1.0, 1.0, 1.0, 1.0, m, f0, Fresnel::Exact);
                assert!(
                    (s - expected).abs() <= 1e-12 * expected.max(1.0),
                    "{m} {f0}"
                );
            }
        }
        // Through `Lighting::shade`: light and infinite viewer along +z.
        let lighting = Lighting {
            model: LightModel {
                ambient: [0.0; 4],
                specular_model: SpecularModel::TorranceSparrow {
                    fresnel: Fresnel::Schlick,
                },
                ..LightModel::default()
            },
            lights: vec![Light::default()],
        };
        let material = Material {
            diffuse: [0.0, 0.0, 0.0, 1.0],
            specular: [1.0; 4],
            roughness: 0.5,
            fresnel_f0: 0.25,
            ..Material::default()
        };
        let c = lighting.shade(&[material; 2], &front(DVec3::ZERO, DVec3::Z));
        assert_rgb(c.primary, [0.25; 3]);
    }

    #[test]
    fn exact_fresnel_known_values() {
        // Glass, η = 1.5: F0 = 0.04; at normal incidence F = F0, at grazing F → 1.
        assert!((fresnel_factor(1.0, 0.04, Fresnel::Exact) - 0.04).abs() < 1e-15);
        assert!((fresnel_factor(1e-12, 0.04, Fresnel::Exact) - 1.0).abs() < 1e-10);
        // At 45°, η = 1.5: Rs = 0.0920, Rp = 0.00847, mean 0.05023 (textbook values).
        let f = fresnel_factor(45f64.to_radians().cos(), 0.04, Fresnel::Exact);
        assert!((f - 0.050_23).abs() < 1e-4, "{f}");
        assert_eq!(fresnel_factor(0.3, 1.0, Fresnel::Exact), 1.0);
        assert_eq!(fresnel_factor(0.3, 0.0, Fresnel::Exact), 0.0);
    }

    /// A direction at polar angle `theta` from +z and azimuth `phi`.
    fn direction(theta: f64, phi: f64) -> DVec3 {
        DVec3::new(
            theta.sin() * phi.cos(),
            theta.sin() * phi.sin(),
            theta.cos(),
        )
    }

    /// The term for light `l`, viewer `v` and normal +z, through the vector path.
    fn ts_term(l: DVec3, v: DVec3, m: f64, f0: f64, fresnel: Fresnel) -> f64 {
        let material = Material {
            roughness: m,
            fresnel_f0: f0,
            ..Material::default()
        };
        specular_coefficient(
            SpecularModel::TorranceSparrow { fresnel },
            &material,
            DVec3::Z,
            l,
            v,
        )
    }

    #[test]
    fn torrance_sparrow_stability_sweep() {
        let half_pi = std::f64::consts::FRAC_PI_2;
        let roughnesses: Vec<f64> = (0..=16)
            .map(|i| 10f64.powf(-4.0 + 0.25 * i as f64))
            .collect();
        let mut thetas = vec![0.0, 0.1, 0.5, 1.0, 1.4, 1.5];
        for k in 1..=6 {
            thetas.push(half_pi - 10f64.powi(-k));
        }
        thetas.push(half_pi);
        let phis = [
            0.0,
            1e-6,
            0.5,
            1.5,
            3.0,
            std::f64::consts::PI - 1e-6,
            std::f64::consts::PI,
        ];
        let f0s = [0.0, 1e-6, 0.02, 0.04, 0.5, 0.95, 1.0 - 1e-9, 1.0];
        let mut evaluated = 0;
        for &m in roughnesses.iter().chain(&[0.0, 1e-300, f64::NAN]) {
            for &tl in &thetas {
                for &tv in &thetas {
                    for &phi in &phis {
                        let l = direction(tl, 0.0);
                        let v = direction(tv, phi);
                        for &f0 in &f0s {
                            for fresnel in [Fresnel::Schlick, Fresnel::Exact] {
                                let s = ts_term(l, v, m, f0, fresnel);
                                assert!(
                                    s.is_finite() && s >= 0.0,
                                    "S = {s} at m {m}, θl {tl}, θv {tv}, φ {phi}, F0 {f0}"
                                );
                                evaluated += 1;
                            }
                        }
                    }
                }
            }
        }
        assert!(evaluated > 100_000);
        // Through the whole equation too, with a grazing normal and a local viewer.
        let lighting = Lighting {
            model: LightModel {
                local_viewer: true,
                specular_model: SpecularModel::TorranceSparrow {
                    fresnel: Fresnel::Exact,
                },
                ..LightModel::default()
            },
            lights: vec![Light {
                position: [10.0, 0.0, -1.0, 1.0],
                ..Light::default()
            }],
        };
        for &m in &roughnesses {
            let material = Material {
                specular: [1.0; 4],
                roughness: m,
                fresnel_f0: 0.9,
                ..Material::default()
            };
            for &t in &thetas {
                let n = direction(t, 0.0);
                let c = lighting.shade(&[material; 2], &front(DVec3::new(0.0, 0.0, -1.0), n));
                assert!(
                    c.primary.iter().all(|x| x.is_finite() && *x >= 0.0),
                    "{c:?}"
                );
            }
        }
    }

    /// Directional albedo ∫ S(l, v)/π dω_l of the microfacet term (its fraction of the
    /// incident energy reflected towards all directions, for light from `v`, by reciprocity),
    /// integrated by sampling h from D(h)·(n·h): the estimator is G·F·(v·h) / (nv·nh) per
    /// sample, with l the reflection of v about h (see the module documentation).
    fn albedo(m: f64, theta_v: f64, f0: f64, fresnel: Fresnel) -> f64 {
        let v = direction(theta_v, 0.0);
        let n_samples = 400;
        let mut sum = 0.0;
        for i in 0..n_samples {
            for j in 0..n_samples {
                let u1 = (i as f64 + 0.5) / n_samples as f64;
                let u2 = (j as f64 + 0.5) / n_samples as f64;
                // Beckmann sampling: tan²θ_h = −m² ln u1.
                let tan2 = -m * m * u1.ln();
                let cos_h = 1.0 / (1.0 + tan2).sqrt();
                let h = direction(cos_h.acos(), 2.0 * std::f64::consts::PI * u2);
                let v_dot_h = v.dot(h);
                if v_dot_h <= 0.0 {
                    continue;
                }
                let l = 2.0 * v_dot_h * h - v;
                if l.z <= 0.0 {
                    continue;
                }
                // The BRDF is S / (π·nl), so the integrand f·nl is S / π; divide by the pdf
                // D·nh / (4·vh) of l.
                let s = torrance_sparrow(h.z, v.z, l.z, v_dot_h, m, f0, fresnel);
                let d = beckmann(h.z, m);
                sum += s / std::f64::consts::PI * 4.0 * v_dot_h / (d * h.z);
            }
        }
        sum / (n_samples * n_samples) as f64
    }

    #[test]
    fn torrance_sparrow_energy_is_bounded() {
        for &m in &[1e-4, 1e-2, 0.1, 0.3, 0.6, 1.0] {
            for &theta in &[0.0, 0.5, 1.0, 1.4, 1.55, std::f64::consts::FRAC_PI_2 - 1e-6] {
                for fresnel in [Fresnel::Schlick, Fresnel::Exact] {
                    let a = albedo(m, theta, 1.0, fresnel);
                    assert!(a <= 1.0 + 1e-9, "albedo {a} at m {m}, θ {theta}");
                    assert!(a >= 0.0);
                }
                // With less reflectance there is less energy.
                assert!(
                    albedo(m, theta, 0.04, Fresnel::Exact) <= albedo(m, theta, 1.0, Fresnel::Exact)
                );
            }
        }
        // Smooth and viewed head-on, F0 = 1 reflects essentially everything.
        assert!((albedo(1e-4, 0.0, 1.0, Fresnel::Schlick) - 1.0).abs() < 1e-6);
    }
}
