//! Per-vertex lighting: the GL 1.x lighting equation evaluated with the operations, operand
//! order and approximations of Mesa 22.3's fixed-function vertex program on llvmpipe
//! (`ffvertex_prog.c` → NIR → gallivm), so that the f32 results match bit for bit where we
//! can (the arithmetic is listed in the Mesa reference notes, §2.3).
//!
//! Per batch, `prepare` resolves the state into a [`LightingPlan`] plus per-light constants
//! (light × material products, normalised directions, half vectors, cone cosines), the way
//! Mesa precomputes its state parameters on the CPU. The per-vertex loop is monomorphised for
//! the common "directional lights, infinite viewer" case and runs only over the lights that
//! can contribute; [`light_vertices_general`] evaluates everything and serves as the check.
//! On an AVX2 host `light_vertices` runs that specialised loop eight vertices at a time
//! (`simd`, the same operations per lane); the scalar `shade` stays the reference for it.

#[cfg(target_arch = "x86_64")]
pub(crate) mod simd;

use super::{ClipVertex, ObjVertex};
use crate::state::State;
use crate::state::lighting::{
    FresnelModel, Light, MATERIAL_AMBIENT, MATERIAL_DIFFUSE, MATERIAL_SHININESS, MATERIAL_SPECULAR,
    MAX_LIGHTS, MIN_ROUGHNESS, Material, MaterialChange, MaterialMask, SpecularModel,
};

/// What a batch's lighting needs, resolved once per batch.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LightingPlan {
    /// Enabled lights, in index order.
    pub enabled: [u8; MAX_LIGHTS],
    pub enabled_count: u8,
    /// The enabled lights that can change the colour (black directional lights dropped).
    pub active: [u8; MAX_LIGHTS],
    pub active_count: u8,
    pub local_viewer: bool,
    pub two_side: bool,
    pub separate_specular: bool,
    /// Mesa's "shininess is zero" key: no half vector, the degenerate LIT.
    pub shininess_zero: bool,
    /// Material attributes that vary per vertex (colour material or glMaterial in the batch).
    pub varying: MaterialMask,
    /// Lighting runs in object space (Mesa's `!_NeedEyeCoords`): normals untransformed,
    /// light directions taken into object space.
    pub object_space: bool,
    pub normalize: bool,
    /// GL_RESCALE_NORMAL in effect (eye space, not overridden by GL_NORMALIZE).
    pub rescale: bool,
    /// A positional light or the local viewer needs the eye-space vertex position.
    pub needs_eye_position: bool,
    /// Every enabled light is directional and the viewer is infinite.
    pub directional_infinite: bool,
    /// GL_FIXEDGL_SPECULAR_MODEL is GL_FIXEDGL_TORRANCE_SPARROW.
    pub microfacet: bool,
}

/// One enabled light's per-batch constants.
#[derive(Clone, Copy, Debug, Default)]
struct PreparedLight {
    directional: bool,
    spot: bool,
    /// Positional and attenuated: the distance term applies.
    distance_attenuation: bool,
    /// Positional: position divided by w. Directional: normalised direction.
    vp_or_position: [f32; 3],
    /// Infinite viewer and directional: the constant half vector.
    half: [f32; 3],
    spot_direction: [f32; 3],
    cos_cutoff: f32,
    spot_exponent: f32,
    attenuation: [f32; 3],
    /// Light colours, for products recomputed per vertex.
    colors: [[f32; 3]; 3],
    /// Specular products are zero on every face that matters: skip half vector and pow.
    skip_specular: bool,
}

/// Light × material products `[face][ambient, diffuse, specular]` and the scene colour
/// (rgb + alpha = diffuse alpha) per face.
#[derive(Clone, Copy, Debug, Default)]
struct FaceTerms {
    products: [[[f32; 3]; 3]; MAX_LIGHTS],
    scene: [f32; 4],
    shininess: f32,
    /// Torrance-Sparrow's roughness and F0 (already clamped by glMaterial).
    roughness: f32,
    fresnel_f0: f32,
}

/// The modelview's inverse upper 3x3 (column-major) and whether Mesa deems it length
/// preserving (rotation/translation only).
#[derive(Clone, Copy, Debug)]
struct NormalMatrix {
    inverse: [f32; 9],
    length_preserving: bool,
}

#[derive(Clone)]
struct Prepared {
    plan: LightingPlan,
    lights: [PreparedLight; MAX_LIGHTS],
    faces: [FaceTerms; 2],
    materials: [Material; 2],
    model_ambient: [f32; 3],
    modelview: [f32; 16],
    normal_matrix: [f32; 9],
    normal_scale: f32,
    /// Attributes fed by the vertex colour (colour material).
    color_mask: MaterialMask,
    /// The infinite viewer's direction (+z) in the space the lighting runs in.
    viewer: [f32; 3],
    fresnel: FresnelModel,
}

#[inline(always)]
fn dot3(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[inline(always)]
fn scale3(v: [f32; 3], s: f32) -> [f32; 3] {
    [v[0] * s, v[1] * s, v[2] * s]
}

#[inline(always)]
fn mul3(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [a[0] * b[0], a[1] * b[1], a[2] * b[2]]
}

/// `a * s + acc`, a separate multiply and add (llvmpipe lowers ffma).
#[inline(always)]
fn mad3(a: [f32; 3], s: f32, acc: [f32; 3]) -> [f32; 3] {
    [a[0] * s + acc[0], a[1] * s + acc[1], a[2] * s + acc[2]]
}

#[inline(always)]
fn add3(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

#[inline(always)]
fn sub3(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

#[inline(always)]
fn rgb(c: [f32; 4]) -> [f32; 3] {
    [c[0], c[1], c[2]]
}

/// The vertex program's RSQ: IEEE 1/sqrt (llvmpipe disables the rsqrtps estimate).
#[inline(always)]
fn rsq(x: f32) -> f32 {
    1.0 / x.abs().sqrt()
}

/// Flush a denormal to a zero of the same sign: llvmpipe runs its vertex code with the
/// x86 flush-to-zero and denormals-are-zero modes on, which decides whether a tiny vector
/// normalises (length 1e-20: n·n = 1e-40 is denormal, so 0, and rsq gives inf).
#[inline(always)]
fn ftz(x: f32) -> f32 {
    if x.abs() < f32::MIN_POSITIVE {
        f32::from_bits(x.to_bits() & 0x8000_0000)
    } else {
        x
    }
}

/// v·v with flush-to-zero on the inputs, each square and each partial sum.
#[inline(always)]
fn dot_self_ftz(v: [f32; 3]) -> f32 {
    let [x, y, z] = [ftz(v[0]), ftz(v[1]), ftz(v[2])];
    ftz(ftz(ftz(x * x) + ftz(y * y)) + ftz(z * z))
}

/// The vertex program's normalisation: v * rsq(v·v), no zero check, denormals flushed.
#[inline(always)]
fn normalize_gpu(v: [f32; 3]) -> [f32; 3] {
    let v = [ftz(v[0]), ftz(v[1]), ftz(v[2])];
    scale3(v, rsq(dot_self_ftz(v)))
}

/// Mesa's CPU NORMALIZE_3FV: unchanged when the length is zero.
fn normalize_cpu(v: [f32; 3]) -> [f32; 3] {
    let len = dot3(v, v);
    if len != 0.0 {
        scale3(v, 1.0 / len.sqrt())
    } else {
        v
    }
}

/// Output clamp to [0, 1]; -0 becomes +0 so equal colours have equal bits. NaN becomes 1:
/// llvmpipe's lit colours saturate NaN to 1 (measured on OSMesa: a NaN emission or a NaN
/// attenuation gives 255 in every channel concerned, alpha included), while unlit colours
/// take NaN to 0.
#[inline(always)]
fn clamp01(c: f32) -> f32 {
    if c > 0.0 {
        if c < 1.0 { c } else { 1.0 }
    } else if c.is_nan() {
        1.0
    } else {
        0.0
    }
}

// llvmpipe's transcendental approximations (gallivm lp_bld_arit.c, Mesa 22.3): coefficients
// of the degree-5 minimax 2^x on [0, 1) with the constant forced to 1, and of the degree-4
// log2 kernel in y = (m-1)/(m+1), both rounded to f32 as gallivm's constants are.
// The digits as gallivm lists them; they round to f32 like its constants do.
#[allow(clippy::excessive_precision)]
const EXP2_COEFFS_F64: [f64; 6] = [
    1.0,
    0.693153073200168932794,
    0.240153617044375388211,
    0.0558263180532956664775,
    0.00898934009049466391101,
    0.00187757667519147912699,
];
#[allow(clippy::excessive_precision)]
const LOG2_COEFFS_F64: [f64; 5] = [
    2.88539009343309178325,
    0.961791550404184197881,
    0.577440339438736392009,
    0.403343858251329912514,
    0.406718052498846252698,
];
const EXP2_COEFFS: [f32; 6] = to_f32(EXP2_COEFFS_F64);
const LOG2_COEFFS: [f32; 5] = to_f32(LOG2_COEFFS_F64);

const fn to_f32<const N: usize>(c: [f64; N]) -> [f32; N] {
    let mut out = [0.0f32; N];
    let mut i = 0;
    while i < N {
        out[i] = c[i] as f32;
        i += 1;
    }
    out
}

/// gallivm's polynomial evaluation: even and odd coefficients in two Horner chains in x².
#[inline(always)]
fn polynomial(x: f32, coeffs: &[f32]) -> f32 {
    let x2 = x * x;
    let (mut even, mut odd): (Option<f32>, Option<f32>) = (None, None);
    for i in (0..coeffs.len()).rev() {
        let slot = if i % 2 == 0 { &mut even } else { &mut odd };
        *slot = Some(match *slot {
            Some(acc) => coeffs[i] + x2 * acc,
            None => coeffs[i],
        });
    }
    match (odd, even) {
        (Some(o), Some(e)) => o * x + e,
        (None, Some(e)) => e,
        _ => 0.0,
    }
}

/// `x.floor()` for |x| < 2^31 without the libm call the x86_64 baseline (no SSE4.1) makes:
/// truncate, step down for negative fractions, and keep the sign of x (floor(-0) = -0).
#[inline(always)]
fn floor_small(x: f32) -> f32 {
    let t = x as i32 as f32;
    let f = if t > x { t - 1.0 } else { t };
    f32::from_bits(f.to_bits() | (x.to_bits() & 0x8000_0000))
}

/// llvmpipe's exp2: clamp to [-126.99999, 128], 2^floor via the exponent bits, times the
/// polynomial of the fraction.
pub fn exp2_llvmpipe(x: f32) -> f32 {
    if x.is_nan() {
        return x;
    }
    let x = x.clamp(-126.99999, 128.0);
    let ipart = floor_small(x);
    let fpart = x - ipart;
    let scale = f32::from_bits(((ipart as i32 + 127) as u32) << 23);
    scale * polynomial(fpart, &EXP2_COEFFS)
}

/// llvmpipe's log2 (the "safe" variant): exponent + y·P(y²) with the mantissa m in [1, 2).
pub fn log2_llvmpipe(x: f32) -> f32 {
    if x.is_nan() || x < 0.0 {
        return f32::NAN;
    }
    if x == f32::INFINITY {
        return x;
    }
    if !x.is_normal() {
        return f32::NEG_INFINITY;
    }
    let bits = x.to_bits();
    let exponent = ((bits & 0x7f80_0000) >> 23) as i32 - 127;
    let mantissa = f32::from_bits((bits & 0x007f_ffff) | 0x3f80_0000);
    let y = (mantissa - 1.0) / (mantissa + 1.0);
    let z = y * y;
    y * polynomial(z, &LOG2_COEFFS) + exponent as f32
}

/// llvmpipe's pow: exp2(log2(x) · y), and exactly 0 when x == 0 (even for y == 0).
pub fn pow_llvmpipe(x: f32, y: f32) -> f32 {
    if x == 0.0 {
        return 0.0;
    }
    exp2_llvmpipe(log2_llvmpipe(x) * y)
}

/// The LIT instruction: (diffuse, specular) coefficients for dots (x = n·VP, y = n·h,
/// w = shininess).
#[inline(always)]
fn lit(x: f32, y: f32, w: f32) -> (f32, f32) {
    let diffuse = if x > 0.0 { x } else { 0.0 };
    let specular = if 0.0 >= x {
        0.0
    } else {
        let base = if y > 0.0 { y } else { 0.0 };
        pow_llvmpipe(base, w.clamp(-128.0, 128.0))
    };
    (diffuse, specular)
}

/// Mesa's matrix inverse for the normal transform, chosen by matrix type as Mesa's
/// `m_matrix.c` does (the type is classified numerically here, with Mesa's 1e-6 tolerances).
fn normal_matrix(m: &[f32; 16]) -> NormalMatrix {
    let at = |r: usize, c: usize| m[c * 4 + r];
    let mut inverse = [0.0f32; 9];
    let affine = m[3] == 0.0 && m[7] == 0.0 && m[11] == 0.0 && m[15] == 1.0;
    let off_diagonal_zero = at(0, 1) == 0.0
        && at(0, 2) == 0.0
        && at(1, 0) == 0.0
        && at(1, 2) == 0.0
        && at(2, 0) == 0.0
        && at(2, 1) == 0.0;
    let sq = |x: f32| x * x;
    let tol = sq(1e-6);
    if affine && off_diagonal_zero {
        // Identity, translation or axis scale: the reciprocal diagonal. A zero on the
        // diagonal makes Mesa's inversion fail, and a failed inversion leaves the identity.
        if at(0, 0) == 0.0 || at(1, 1) == 0.0 || at(2, 2) == 0.0 {
            return NormalMatrix {
                inverse: identity3(),
                length_preserving: false,
            };
        }
        for i in 0..3 {
            let d = at(i, i);
            inverse[i * 3 + i] = if d == 1.0 { 1.0 } else { 1.0 / d };
        }
        let length_preserving = at(0, 0) == 1.0 && at(1, 1) == 1.0 && at(2, 2) == 1.0;
        return NormalMatrix {
            inverse,
            length_preserving,
        };
    }
    if affine {
        let col = |c: usize| [at(0, c), at(1, c), at(2, c)];
        let (c0, c1, c2) = (col(0), col(1), col(2));
        let (n0, n1, n2) = (dot3(c0, c0), dot3(c1, c1), dot3(c2, c2));
        let orthogonal = sq(dot3(c0, c1)) < tol * n0 * n1
            && sq(dot3(c0, c2)) < tol * n0 * n2
            && sq(dot3(c1, c2)) < tol * n1 * n2;
        let unit = sq(n0 - 1.0) <= tol && sq(n1 - 1.0) <= tol && sq(n2 - 1.0) <= tol;
        let uniform = sq(n0 - n1) < tol * n0 * n0 && sq(n0 - n2) < tol * n0 * n0;
        if orthogonal && unit {
            // Rotation: the inverse is the transpose.
            for r in 0..3 {
                for c in 0..3 {
                    inverse[c * 3 + r] = at(c, r);
                }
            }
            return NormalMatrix {
                inverse,
                length_preserving: true,
            };
        }
        if orthogonal && uniform && n0 != 0.0 {
            // Rotation and uniform scale: transpose scaled by 1 / |row 0|².
            let s = 1.0 / (at(0, 0) * at(0, 0) + at(0, 1) * at(0, 1) + at(0, 2) * at(0, 2));
            for r in 0..3 {
                for c in 0..3 {
                    inverse[c * 3 + r] = s * at(c, r);
                }
            }
            return NormalMatrix {
                inverse,
                length_preserving: false,
            };
        }
        // General 3D: cofactors over a determinant summed as positive and negative parts.
        let terms = [
            at(0, 0) * at(1, 1) * at(2, 2),
            at(1, 0) * at(2, 1) * at(0, 2),
            at(2, 0) * at(0, 1) * at(1, 2),
            -at(2, 0) * at(1, 1) * at(0, 2),
            -at(1, 0) * at(0, 1) * at(2, 2),
            -at(0, 0) * at(2, 1) * at(1, 2),
        ];
        let (mut pos, mut neg) = (0.0f32, 0.0f32);
        for t in terms {
            if t >= 0.0 {
                pos += t;
            } else {
                neg += t;
            }
        }
        let det = pos + neg;
        if det.abs() < 1e-25 {
            return NormalMatrix {
                inverse: identity3(),
                length_preserving: false,
            };
        }
        let d = 1.0 / det;
        let mut set = |r: usize, c: usize, v: f32| inverse[c * 3 + r] = v;
        set(0, 0, (at(1, 1) * at(2, 2) - at(2, 1) * at(1, 2)) * d);
        set(0, 1, -(at(0, 1) * at(2, 2) - at(2, 1) * at(0, 2)) * d);
        set(0, 2, (at(0, 1) * at(1, 2) - at(1, 1) * at(0, 2)) * d);
        set(1, 0, -(at(1, 0) * at(2, 2) - at(2, 0) * at(1, 2)) * d);
        set(1, 1, (at(0, 0) * at(2, 2) - at(2, 0) * at(0, 2)) * d);
        set(1, 2, -(at(0, 0) * at(1, 2) - at(1, 0) * at(0, 2)) * d);
        set(2, 0, (at(1, 0) * at(2, 1) - at(2, 0) * at(1, 1)) * d);
        set(2, 1, -(at(0, 0) * at(2, 1) - at(2, 0) * at(0, 1)) * d);
        set(2, 2, (at(0, 0) * at(1, 1) - at(1, 0) * at(0, 1)) * d);
        return NormalMatrix {
            inverse,
            length_preserving: false,
        };
    }
    // Projective modelview (rare): a plain f32 4x4 inverse. Mesa uses Gaussian elimination
    // here, so the last bits may differ.
    let mat = glam::Mat4::from_cols_array(m);
    let inv = mat.inverse().to_cols_array();
    // A singular (or non-finite) matrix: Mesa's inversion fails and leaves the identity.
    if mat.determinant() == 0.0 || !inv.iter().all(|x| x.is_finite()) {
        return NormalMatrix {
            inverse: identity3(),
            length_preserving: false,
        };
    }
    for c in 0..3 {
        for r in 0..3 {
            inverse[c * 3 + r] = inv[c * 4 + r];
        }
    }
    NormalMatrix {
        inverse,
        length_preserving: false,
    }
}

fn identity3() -> [f32; 9] {
    [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
}

/// Material attributes changed by the batch's glMaterial calls.
fn changed_mask(changes: &[MaterialChange]) -> MaterialMask {
    changes
        .iter()
        .fold([0, 0], |acc, c| [acc[0] | c.mask[0], acc[1] | c.mask[1]])
}

/// Scene colour and light products of one face.
fn face_terms(
    material: &Material,
    model_ambient: [f32; 3],
    lights: &[PreparedLight; MAX_LIGHTS],
    enabled: &[u8],
) -> FaceTerms {
    let mut terms = FaceTerms {
        scene: {
            let s = add3(
                mul3(model_ambient, rgb(material.ambient)),
                rgb(material.emission),
            );
            [s[0], s[1], s[2], material.diffuse[3]]
        },
        shininess: material.shininess,
        roughness: material.roughness,
        fresnel_f0: material.fresnel_f0,
        ..FaceTerms::default()
    };
    let parts = [
        rgb(material.ambient),
        rgb(material.diffuse),
        rgb(material.specular),
    ];
    for &i in enabled {
        let light = &lights[i as usize];
        for (k, part) in parts.iter().enumerate() {
            terms.products[i as usize][k] = mul3(light.colors[k], *part);
        }
    }
    terms
}

fn prepare(state: &State, changes: &[MaterialChange]) -> Prepared {
    prepare_in(state, changes, true)
}

/// [`prepare`], optionally forbidding Mesa's object-space lighting (the per-pixel path
/// interpolates eye-space normals).
fn prepare_in(state: &State, changes: &[MaterialChange], allow_object_space: bool) -> Prepared {
    let lighting = &state.lighting;
    let modelview = state.matrices.modelview().to_cols_array();
    let nm = normal_matrix(&modelview);
    let two_side = lighting.model.two_side;
    let local_viewer = lighting.model.local_viewer;
    let separate_specular = lighting.model.separate_specular;

    let mut enabled = [0u8; MAX_LIGHTS];
    let mut enabled_count = 0usize;
    for (i, light) in lighting.lights.iter().enumerate() {
        if light.enabled {
            enabled[enabled_count] = i as u8;
            enabled_count += 1;
        }
    }
    let enabled_lights = &enabled[..enabled_count];
    let list = || enabled_lights.iter().map(|&i| &lighting.lights[i as usize]);
    let all_directional = list().all(Light::is_directional);
    let any_spot = list().any(Light::is_spot);
    // Mesa's _NeedEyeCoords (texgen and point attenuation aside, which do not exist yet).
    let object_space = allow_object_space
        && all_directional
        && !any_spot
        && !local_viewer
        && !separate_specular
        && nm.length_preserving;
    let microfacet = lighting.model.specular_model == SpecularModel::TorranceSparrow;

    let mut varying = changed_mask(changes);
    let color_mask = lighting.color_material.active_mask();
    varying = [varying[0] | color_mask[0], varying[1] | color_mask[1]];

    let front = &lighting.materials[0];
    let back = &lighting.materials[1];
    let shininess_active =
        |face: usize, m: &Material| m.shininess != 0.0 || varying[face] & MATERIAL_SHININESS != 0;
    // Torrance-Sparrow always needs the half vector.
    let shininess_zero =
        !(microfacet || shininess_active(0, front) || (two_side && shininess_active(1, back)));

    // _EyeZDir: (0, 0, 1) in eye space, the modelview's third row in object space.
    let eye_z = if object_space {
        let m = &modelview;
        [
            0.0 * m[0] + 0.0 * m[1] + 1.0 * m[2],
            0.0 * m[4] + 0.0 * m[5] + 1.0 * m[6],
            0.0 * m[8] + 0.0 * m[9] + 1.0 * m[10],
        ]
    } else {
        [0.0, 0.0, 1.0]
    };
    // Full inverse for taking eye positions into object space (rotation/translation only).
    let inverse4 = if object_space {
        let inv = nm.inverse;
        let t = [modelview[12], modelview[13], modelview[14]];
        let mut out = [0.0f32; 16];
        for c in 0..3 {
            for r in 0..3 {
                out[c * 4 + r] = inv[c * 3 + r];
            }
        }
        for r in 0..3 {
            out[12 + r] = -(t[0] * out[r] + t[1] * out[4 + r] + t[2] * out[8 + r]);
        }
        out[15] = 1.0;
        Some(out)
    } else {
        None
    };

    let mut lights = [PreparedLight::default(); MAX_LIGHTS];
    for &i in enabled_lights {
        let l = &lighting.lights[i as usize];
        let mut position = l.position;
        if let Some(inv) = inverse4 {
            position = core::array::from_fn(|r| {
                inv[r] * position[0]
                    + inv[4 + r] * position[1]
                    + inv[8 + r] * position[2]
                    + inv[12 + r] * position[3]
            });
        }
        let directional = l.is_directional();
        let xyz = [position[0], position[1], position[2]];
        let (vp_or_position, half) = if directional {
            let vp = normalize_cpu(xyz);
            (vp, normalize_cpu(add3(vp, eye_z)))
        } else {
            let w_inv = 1.0 / position[3];
            (scale3(xyz, w_inv), [0.0; 3])
        };
        let spot_direction = normalize_cpu(normalize_cpu(l.spot_direction));
        lights[i as usize] = PreparedLight {
            directional,
            spot: l.is_spot(),
            distance_attenuation: !directional && l.is_attenuated(),
            vp_or_position,
            half,
            spot_direction,
            cos_cutoff: l.cos_cutoff,
            spot_exponent: l.spot_exponent,
            attenuation: l.attenuation,
            colors: [rgb(l.ambient), rgb(l.diffuse), rgb(l.specular)],
            skip_specular: false,
        };
    }

    let materials = lighting.materials;
    let model_ambient = rgb(lighting.model.ambient);
    let faces = [
        face_terms(&materials[0], model_ambient, &lights, enabled_lights),
        face_terms(&materials[1], model_ambient, &lights, enabled_lights),
    ];

    // Which lights can be skipped, or lose their specular term, without changing a bit.
    let sides = if two_side { 2 } else { 1 };
    let mut active = [0u8; MAX_LIGHTS];
    let mut active_count = 0usize;
    for &i in enabled_lights {
        let light = &mut lights[i as usize];
        let zero = |k: usize| {
            light.colors[k] == [0.0; 3]
                || (0..sides).all(|f| {
                    let bit = [MATERIAL_AMBIENT, MATERIAL_DIFFUSE, MATERIAL_SPECULAR][k];
                    varying[f] & bit == 0 && faces[f].products[i as usize][k] == [0.0; 3]
                })
        };
        let (ambient_zero, diffuse_zero, specular_zero) = (zero(0), zero(1), zero(2));
        light.skip_specular = specular_zero;
        // A black directional light adds only zeros (its coefficients are finite).
        if !(light.directional && ambient_zero && diffuse_zero && specular_zero) {
            active[active_count] = i;
            active_count += 1;
        }
    }

    let normalize = lighting.normalize;
    let rescale = !normalize && lighting.rescale_normal && !object_space;
    let normal_scale = if nm.length_preserving {
        1.0
    } else {
        let inv = &nm.inverse;
        // Third row of the inverse: elements (2,0), (2,1), (2,2).
        let mut f = inv[2] * inv[2] + inv[5] * inv[5] + inv[8] * inv[8];
        if f < 1e-12 {
            f = 1.0;
        }
        1.0 / f.sqrt()
    };

    let plan = LightingPlan {
        enabled,
        enabled_count: enabled_count as u8,
        active,
        active_count: active_count as u8,
        local_viewer,
        two_side,
        separate_specular,
        shininess_zero,
        varying,
        object_space,
        normalize,
        rescale,
        needs_eye_position: local_viewer || !all_directional,
        directional_infinite: all_directional && !local_viewer,
        microfacet,
    };
    Prepared {
        plan,
        lights,
        faces,
        materials,
        model_ambient,
        modelview,
        normal_matrix: nm.inverse,
        normal_scale,
        color_mask,
        viewer: eye_z,
        fresnel: lighting.model.fresnel,
    }
}

/// The per-batch plan of `state` (for inspection and tests).
pub fn lighting_plan(state: &State, material_changes: &[MaterialChange]) -> LightingPlan {
    prepare(state, material_changes).plan
}

/// Light `vertices` under `state` (GL_LIGHTING is on), writing `color` and `specular` of
/// `out[i]` for each vertex (front and back; back = front unless two-sided). glMaterial calls
/// recorded inside the batch apply from their vertex on.
pub fn light_vertices(
    state: &State,
    vertices: &[ObjVertex],
    material_changes: &[MaterialChange],
    out: &mut [ClipVertex],
) {
    light_vertices_with(state, vertices, material_changes, out, simd_available());
}

/// Whether [`light_vertices`] uses the vector loop (AVX2 host, not `FIXEDGL_SIMD=0`).
pub fn simd_available() -> bool {
    crate::simd::avx2()
}

/// [`light_vertices`] with the vector loop allowed or not (the bits are the same either way;
/// `simd` is ignored when the host cannot run it). For tests and measurements.
#[doc(hidden)]
pub fn light_vertices_with(
    state: &State,
    vertices: &[ObjVertex],
    material_changes: &[MaterialChange],
    out: &mut [ClipVertex],
    simd: bool,
) {
    light_prepared(
        &prepare(state, material_changes),
        vertices,
        material_changes,
        out,
        simd,
    );
}

/// [`light_vertices`] through the vector loop at a given width (`sixteen`: the AVX-512 one,
/// where the host has it, for any batch length; else the AVX2 one), for tests that compare
/// both widths with the scalar loop. Without AVX2 it is the scalar loop.
#[doc(hidden)]
pub fn light_vertices_lanes(
    state: &State,
    vertices: &[ObjVertex],
    material_changes: &[MaterialChange],
    out: &mut [ClipVertex],
    sixteen: bool,
) {
    let p = prepare(state, material_changes);
    #[cfg(target_arch = "x86_64")]
    if !p.plan.microfacet && crate::simd::avx2() {
        // SAFETY: `crate::simd::avx2` checked AVX2.
        unsafe { simd::light_lanes(&p, vertices, material_changes, out, sixteen) };
        return;
    }
    let _ = sixteen;
    light_prepared(&p, vertices, material_changes, out, false);
}

/// A batch's lighting constants, prepared once and shared by the threads that light
/// contiguous parts of the batch.
pub(crate) struct BatchLighting {
    prepared: Prepared,
    simd: bool,
}

impl BatchLighting {
    /// The constants of the batch (`changes` are all of its glMaterial calls); `simd` as in
    /// [`light_vertices_with`].
    pub(crate) fn new(state: &State, changes: &[MaterialChange], simd: bool) -> BatchLighting {
        BatchLighting {
            prepared: prepare(state, changes),
            simd,
        }
    }

    /// Light the batch's vertices `start..start + vertices.len()` (`vertices` is that part,
    /// `changes` the whole batch's list) with the bits [`light_vertices`] gives them: the part
    /// starts from the materials the calls before `start` left, and sees the later calls at
    /// their indices within the part.
    pub(crate) fn light_part(
        &self,
        vertices: &[ObjVertex],
        changes: &[MaterialChange],
        start: usize,
        out: &mut [ClipVertex],
    ) {
        if start == 0 || changes.is_empty() {
            light_prepared(&self.prepared, vertices, changes, out, self.simd);
            return;
        }
        // The list is in vertex order (calls are recorded as the batch is specified).
        let before = changes.partition_point(|c| (c.vertex as usize) < start);
        let mut p = self.prepared.clone();
        for change in &changes[..before] {
            change.apply(&mut p.materials);
        }
        let later: Vec<MaterialChange> = changes[before..]
            .iter()
            .map(|c| MaterialChange {
                vertex: c.vertex - start as u32,
                ..*c
            })
            .collect();
        light_prepared(&p, vertices, &later, out, self.simd);
    }
}

/// [`light_vertices_with`] on prepared constants.
fn light_prepared(
    p: &Prepared,
    vertices: &[ObjVertex],
    material_changes: &[MaterialChange],
    out: &mut [ClipVertex],
    simd: bool,
) {
    #[cfg(target_arch = "x86_64")]
    if simd && !p.plan.microfacet && crate::simd::avx2() {
        // SAFETY: `crate::simd::avx2` checked AVX2. The vector loop has the Blinn-Phong term only;
        // Torrance-Sparrow batches take the scalar loop.
        unsafe { simd::light(p, vertices, material_changes, out) };
        return;
    }
    let _ = simd;
    let c = material_changes;
    match (
        p.plan.directional_infinite,
        p.plan.two_side,
        p.plan.microfacet,
    ) {
        (true, false, false) => shade::<true, false, true, false>(p, vertices, c, out),
        (true, true, false) => shade::<true, true, true, false>(p, vertices, c, out),
        (false, false, false) => shade::<false, false, true, false>(p, vertices, c, out),
        (false, true, false) => shade::<false, true, true, false>(p, vertices, c, out),
        (true, false, true) => shade::<true, false, true, true>(p, vertices, c, out),
        (true, true, true) => shade::<true, true, true, true>(p, vertices, c, out),
        (false, false, true) => shade::<false, false, true, true>(p, vertices, c, out),
        (false, true, true) => shade::<false, true, true, true>(p, vertices, c, out),
    }
}

/// The same result as [`light_vertices`] without any specialisation: every light slot is
/// visited, no term is skipped. For tests.
#[doc(hidden)]
pub fn light_vertices_general(
    state: &State,
    vertices: &[ObjVertex],
    material_changes: &[MaterialChange],
    out: &mut [ClipVertex],
) {
    let p = prepare(state, material_changes);
    let c = material_changes;
    match (p.plan.two_side, p.plan.microfacet) {
        (true, false) => shade::<false, true, false, false>(&p, vertices, c, out),
        (false, false) => shade::<false, false, false, false>(&p, vertices, c, out),
        (true, true) => shade::<false, true, false, true>(&p, vertices, c, out),
        (false, true) => shade::<false, false, false, true>(&p, vertices, c, out),
    }
}

/// Per-vertex evaluation. `DIRECTIONAL_INFINITE`: every light is directional and the viewer
/// infinite (no eye position, constant VP and half vectors). `TWO_SIDE`: compute back colours.
/// `SPECIALISED`: use the plan's active list and skip flags; false visits all eight slots.
/// `MICROFACET`: the Torrance-Sparrow specular term instead of Blinn-Phong.
fn shade<
    const DIRECTIONAL_INFINITE: bool,
    const TWO_SIDE: bool,
    const SPECIALISED: bool,
    const MICROFACET: bool,
>(
    p: &Prepared,
    vertices: &[ObjVertex],
    changes: &[MaterialChange],
    out: &mut [ClipVertex],
) {
    let plan = &p.plan;
    let varying = plan.varying[0] != 0 || (TWO_SIDE && plan.varying[1] != 0);
    let color_mask = p.color_mask;
    let mut materials = p.materials;
    let mut faces = p.faces;
    let mut next_change = 0usize;
    let m = &p.modelview;
    let inv = &p.normal_matrix;
    let slots: &[u8] = if SPECIALISED {
        &plan.active[..plan.active_count as usize]
    } else {
        &ALL_SLOTS
    };
    let sides = if TWO_SIDE { 0..2 } else { 0..1 };

    for (index, (vertex, out)) in vertices.iter().zip(out.iter_mut()).enumerate() {
        if varying {
            MaterialChange::apply_through(changes, &mut next_change, index, &mut materials);
            for (f, material) in materials.iter_mut().enumerate() {
                material.set(color_mask[f], vertex.color);
            }
            let enabled = &plan.enabled[..plan.enabled_count as usize];
            faces[0] = face_terms(&materials[0], p.model_ambient, &p.lights, enabled);
            if TWO_SIDE {
                faces[1] = face_terms(&materials[1], p.model_ambient, &p.lights, enabled);
            }
        }

        let normal = transform_normal(p, inv, vertex.normal);

        // Eye position: x*M0 + y*M1 + z*M2 + w*M3, left to right.
        let needs_eye = !DIRECTIONAL_INFINITE && (plan.needs_eye_position || !SPECIALISED);
        let (eye, eye_hat) = if needs_eye {
            let eye = eye_position(m, vertex.position);
            (
                eye,
                if plan.local_viewer {
                    normalize_gpu(eye)
                } else {
                    [0.0; 3]
                },
            )
        } else {
            ([0.0; 3], [0.0; 3])
        };

        let (color, specular) = light_point::<DIRECTIONAL_INFINITE, SPECIALISED, MICROFACET>(
            p,
            &faces,
            slots,
            normal,
            eye,
            eye_hat,
            sides.clone(),
        );

        let finish =
            |c: [f32; 3], alpha: f32| [clamp01(c[0]), clamp01(c[1]), clamp01(c[2]), clamp01(alpha)];
        let front = finish(color[0], faces[0].scene[3]);
        let front_specular = if plan.separate_specular {
            finish(specular[0], 1.0)
        } else {
            [0.0; 4]
        };
        if TWO_SIDE {
            out.color = [front, finish(color[1], faces[1].scene[3])];
            let back_specular = if plan.separate_specular {
                finish(specular[1], 1.0)
            } else {
                [0.0; 4]
            };
            out.specular = [front_specular, back_specular];
        } else {
            out.color = [front, front];
            out.specular = [front_specular, front_specular];
        }
    }
}

/// The normal as the lighting uses it: through the normal matrix in eye space (untouched in
/// object space), then GL_NORMALIZE or GL_RESCALE_NORMAL.
#[inline(always)]
fn transform_normal(p: &Prepared, inv: &[f32; 9], n_in: [f32; 3]) -> [f32; 3] {
    let plan = &p.plan;
    let mut normal = if plan.object_space {
        n_in
    } else {
        [
            n_in[0] * inv[0] + n_in[1] * inv[1] + n_in[2] * inv[2],
            n_in[0] * inv[3] + n_in[1] * inv[4] + n_in[2] * inv[5],
            n_in[0] * inv[6] + n_in[1] * inv[7] + n_in[2] * inv[8],
        ]
    };
    if plan.normalize {
        normal = normalize_gpu(normal);
    } else if plan.rescale {
        normal = scale3(normal, p.normal_scale);
    }
    normal
}

/// The eye-space position: x*M0 + y*M1 + z*M2 + w*M3, left to right.
#[inline(always)]
fn eye_position(m: &[f32; 16], position: [f32; 4]) -> [f32; 3] {
    let [x, y, z, w] = position;
    core::array::from_fn(|r| x * m[r] + y * m[4 + r] + z * m[8 + r] + w * m[12 + r])
}

/// The lighting sums of one surface point before the output clamp: primary and separate
/// specular rgb, `[front, back]`, for the faces in `sides` (the others stay at the scene
/// colour and zero). `normal` is the lighting normal, `eye` the eye position (unused when
/// `DIRECTIONAL_INFINITE`), `eye_hat` its normalisation (local viewer only). Shared by the
/// per-vertex loop and the per-pixel GL_PHONG_WIN loop ([`PixelLighting`]).
#[inline(always)]
fn light_point<
    const DIRECTIONAL_INFINITE: bool,
    const SPECIALISED: bool,
    const MICROFACET: bool,
>(
    p: &Prepared,
    faces: &[FaceTerms; 2],
    slots: &[u8],
    normal: [f32; 3],
    eye: [f32; 3],
    eye_hat: [f32; 3],
    sides: core::ops::Range<usize>,
) -> ([[f32; 3]; 2], [[f32; 3]; 2]) {
    let plan = &p.plan;
    let front_shininess = faces[0].shininess;
    let back_shininess = faces[1].shininess;
    let mut color = [rgb(faces[0].scene), rgb(faces[1].scene)];
    let mut specular = [[0.0f32; 3]; 2];
    // Torrance-Sparrow's view vector: -eye_hat for the local viewer, else +z (in the space
    // the lighting runs in).
    let viewer = if plan.local_viewer {
        [-eye_hat[0], -eye_hat[1], -eye_hat[2]]
    } else {
        p.viewer
    };
    let n_dot_v = if MICROFACET {
        dot3(normal, viewer)
    } else {
        0.0
    };

    for &slot in slots {
        let i = slot as usize;
        if !SPECIALISED && !plan.enabled[..plan.enabled_count as usize].contains(&slot) {
            continue;
        }
        let light = &p.lights[i];
        let directional = DIRECTIONAL_INFINITE || light.directional;

        // Light vector, distance attenuation.
        let mut att: Option<f32> = None;
        let vp = if directional {
            light.vp_or_position
        } else {
            let v = sub3(light.vp_or_position, eye);
            let v = [ftz(v[0]), ftz(v[1]), ftz(v[2])];
            let r = rsq(dot_self_ftz(v));
            if light.distance_attenuation {
                let d = 1.0 / r;
                // Mesa builds (r·(1/r), d, d²) for the dot with (kc, kl, kq).
                let k = light.attenuation;
                let sum = k[0] * (r * d) + k[1] * d + k[2] * (d * d);
                att = Some(1.0 / sum);
            }
            scale3(v, r)
        };
        if light.spot {
            let s = dot3([-vp[0], -vp[1], -vp[2]], light.spot_direction);
            // A select, not 0 × pow: llvmpipe's compiled SLT·POW leaves 0 outside the
            // cone even when the dot is NaN (a light exactly on the vertex).
            let spot = if light.cos_cutoff < s {
                pow_llvmpipe(s.abs(), light.spot_exponent)
            } else {
                0.0
            };
            att = Some(match att {
                Some(distance) => distance * spot,
                None => spot,
            });
        }

        let n_dot_vp = dot3(normal, vp);
        let specular_needed = !(SPECIALISED && light.skip_specular);
        let mut v_dot_h = 0.0f32;
        let n_dot_h = if plan.shininess_zero || !specular_needed {
            0.0
        } else {
            let h = if plan.local_viewer {
                normalize_gpu(sub3(vp, eye_hat))
            } else if directional {
                light.half
            } else {
                normalize_gpu([vp[0] + 0.0, vp[1] + 0.0, vp[2] + 1.0])
            };
            if MICROFACET {
                v_dot_h = dot3(viewer, h);
            }
            dot3(normal, h)
        };

        for side in sides.clone() {
            let (x, y, w) = if side == 0 {
                if plan.shininess_zero {
                    (n_dot_vp, n_dot_vp, n_dot_vp)
                } else {
                    (n_dot_vp, n_dot_h, front_shininess)
                }
            } else if plan.shininess_zero {
                (-n_dot_vp, -n_dot_vp, -n_dot_vp)
            } else {
                (-n_dot_vp, -n_dot_h, back_shininess)
            };
            let products = &faces[side].products[i];
            let (mut diffuse_coef, mut specular_coef);
            if MICROFACET {
                // The back face sees the negated normal: every dot with n changes sign.
                let sign = if side == 0 { 1.0 } else { -1.0 };
                diffuse_coef = lit_diffuse(x);
                specular_coef = if specular_needed && 0.0 < x {
                    torrance_sparrow_f32(
                        y,
                        sign * n_dot_v,
                        x,
                        v_dot_h,
                        faces[side].roughness,
                        faces[side].fresnel_f0,
                        p.fresnel,
                    )
                } else {
                    0.0
                };
                match att {
                    Some(a) => {
                        diffuse_coef *= a;
                        specular_coef *= a;
                        color[side] = mad3(products[0], a, color[side]);
                    }
                    None => color[side] = add3(products[0], color[side]),
                }
            } else {
                match att {
                    Some(a) => {
                        // Full LIT scaled by att, ambient included (dots replicated when the
                        // shininess key is zero, so the exponent is n·VP there).
                        (diffuse_coef, specular_coef) = if specular_needed {
                            lit(x, y, w)
                        } else {
                            (lit_diffuse(x), 0.0)
                        };
                        diffuse_coef *= a;
                        specular_coef *= a;
                        color[side] = mad3(products[0], a, color[side]);
                    }
                    None => {
                        if plan.shininess_zero {
                            diffuse_coef = if x > 0.0 { x } else { 0.0 };
                            specular_coef = if 0.0 < x { 1.0 } else { 0.0 };
                        } else if specular_needed {
                            (diffuse_coef, specular_coef) = lit(x, y, w);
                        } else {
                            (diffuse_coef, specular_coef) = (lit_diffuse(x), 0.0);
                        }
                        color[side] = add3(products[0], color[side]);
                    }
                }
            }
            color[side] = mad3(products[1], diffuse_coef, color[side]);
            if specular_needed {
                if plan.separate_specular {
                    specular[side] = mad3(products[2], specular_coef, specular[side]);
                } else {
                    color[side] = mad3(products[2], specular_coef, color[side]);
                }
            }
        }
    }
    (color, specular)
}

const ALL_SLOTS: [u8; MAX_LIGHTS] = [0, 1, 2, 3, 4, 5, 6, 7];

#[inline(always)]
fn lit_diffuse(x: f32) -> f32 {
    if x > 0.0 { x } else { 0.0 }
}

/// Below this `v·h` (half the length of `L + v`) the half vector is undefined (light and
/// viewer opposite) and the Torrance-Sparrow term is 0. f32's counterpart of the reference's
/// `HALF_VECTOR_EPSILON`; it also bounds `G / (n·v)` by `2 / 5e-7`.
const MICROFACET_MIN_V_DOT_H: f32 = 5e-7;

/// Largest exponent `tan²α / m²` for which `exp(−x)` is a normal f32 (past it the Beckmann
/// term is taken as 0, which also keeps `cos⁴α` from underflowing).
const BECKMANN_MAX_EXPONENT: f32 = 87.0;

/// The Torrance-Sparrow specular coefficient `π·D·G·F / (4·n·v)` in f32, the formulas of
/// `reference::lighting::torrance_sparrow` (see there and the README). Every limit is guarded
/// explicitly: NaN or non-positive dots give 0, the dots are clamped to 1, `m` to [1e-4, ∞),
/// `v·h` below [`MICROFACET_MIN_V_DOT_H`] gives 0, so the result is finite and ≥ 0 (at most
/// about 1e14, at m = 1e-4 on a grazing view).
pub fn torrance_sparrow_f32(
    n_dot_h: f32,
    n_dot_v: f32,
    n_dot_l: f32,
    v_dot_h: f32,
    roughness: f32,
    f0: f32,
    fresnel: FresnelModel,
) -> f32 {
    // `!(x > 0)` is also true for NaN.
    if !(n_dot_l > 0.0 && n_dot_v > 0.0 && n_dot_h > 0.0 && v_dot_h >= MICROFACET_MIN_V_DOT_H) {
        return 0.0;
    }
    let (n_dot_h, n_dot_v, n_dot_l, v_dot_h) = (
        n_dot_h.min(1.0),
        n_dot_v.min(1.0),
        n_dot_l.min(1.0),
        v_dot_h.min(1.0),
    );
    let d = beckmann_f32(n_dot_h, roughness);
    if d == 0.0 {
        return 0.0;
    }
    let g_over_n_dot_v = (v_dot_h
        .min(2.0 * n_dot_h * n_dot_v)
        .min(2.0 * n_dot_h * n_dot_l)
        / n_dot_v)
        / v_dot_h;
    let f = fresnel_factor_f32(v_dot_h, f0, fresnel);
    core::f32::consts::PI * d * g_over_n_dot_v * f / 4.0
}

/// The Beckmann distribution `exp(−tan²α/m²) / (π m² cos⁴α)`, `cos α = n_dot_h ∈ (0, 1]`.
pub fn beckmann_f32(n_dot_h: f32, roughness: f32) -> f32 {
    if n_dot_h.is_nan() || n_dot_h <= 0.0 {
        return 0.0;
    }
    let n_dot_h = n_dot_h.min(1.0);
    // NaN roughness takes the smallest too (`max` returns the non-NaN operand).
    let m = roughness.max(MIN_ROUGHNESS);
    let m2 = m * m;
    let c2 = n_dot_h * n_dot_h;
    // sin²α as (1 − c)(1 + c): no cancellation near c = 1, where a small m magnifies errors.
    let sin2 = (1.0 - n_dot_h) * (1.0 + n_dot_h);
    let exponent = sin2 / (c2 * m2);
    if exponent.is_nan() || exponent >= BECKMANN_MAX_EXPONENT {
        return 0.0;
    }
    (-exponent).exp() / (core::f32::consts::PI * m2 * c2 * c2)
}

/// The Fresnel reflectance at `cos θ = v_dot_h` for normal-incidence reflectance `f0`
/// (Schlick's approximation or the unpolarized dielectric equation with η from F0).
pub fn fresnel_factor_f32(v_dot_h: f32, f0: f32, fresnel: FresnelModel) -> f32 {
    let f0 = if f0 > 0.0 { f0.min(1.0) } else { 0.0 };
    let c = if v_dot_h > 0.0 { v_dot_h.min(1.0) } else { 0.0 };
    match fresnel {
        FresnelModel::Schlick => {
            let k = 1.0 - c;
            let k2 = k * k;
            f0 + (1.0 - f0) * (k2 * k2 * k)
        }
        FresnelModel::Exact => {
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

/// What a GL_PHONG_WIN batch's per-pixel loop depends on, chosen once per batch: the loop is
/// monomorphised over it so that a scene pays per pixel only for the terms its state needs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PixelKey {
    /// Directional lights and an infinite viewer: no eye position per pixel.
    pub directional_infinite: bool,
    /// Visit only the lights that can contribute and skip zero specular terms (false: every
    /// slot and term, the check for the specialised loops).
    pub specialised: bool,
    /// Torrance-Sparrow specular.
    pub microfacet: bool,
    /// Colour material: the interpolated colour feeds material attributes per pixel.
    pub color_material: bool,
}

/// One batch's lighting evaluated per pixel (GL_PHONG_WIN): the per-batch constants of
/// [`prepare`] in eye space and the materials in effect from each in-batch glMaterial call on.
/// The lighting equation is [`light_point`], the one the per-vertex loop runs.
pub struct PixelLighting {
    p: Prepared,
    /// Entry k: the materials and face terms after the batch's first k material changes.
    epochs: Vec<([Material; 2], [FaceTerms; 2])>,
}

/// The per-pixel lighting inputs of one vertex.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PixelInputs {
    /// Lighting normal in eye space (after the normal matrix, GL_NORMALIZE / RESCALE_NORMAL).
    pub normal: [f32; 3],
    /// Eye-space position.
    pub eye: [f32; 3],
    /// Index of the vertex's materials in [`PixelLighting`] (glMaterial inside glBegin/glEnd).
    pub material: u32,
}

impl PixelLighting {
    /// The lighting of a batch under `state` (GL_LIGHTING on), always in eye space.
    pub fn new(state: &State, material_changes: &[MaterialChange]) -> PixelLighting {
        let p = prepare_in(state, material_changes, false);
        let enabled = p.plan.enabled;
        let enabled = &enabled[..p.plan.enabled_count as usize];
        let mut epochs = Vec::with_capacity(material_changes.len() + 1);
        let mut materials = p.materials;
        epochs.push((materials, p.faces));
        for change in material_changes {
            change.apply(&mut materials);
            let faces = materials.map(|m| face_terms(&m, p.model_ambient, &p.lights, enabled));
            epochs.push((materials, faces));
        }
        PixelLighting { p, epochs }
    }

    /// The specialised key of this batch.
    pub fn key(&self) -> PixelKey {
        let plan = &self.p.plan;
        PixelKey {
            directional_infinite: plan.directional_infinite,
            specialised: true,
            microfacet: plan.microfacet,
            color_material: self.p.color_mask != [0, 0],
        }
    }

    /// Two-sided lighting: back faces take the back material and the negated normal.
    pub fn two_side(&self) -> bool {
        self.p.plan.two_side
    }

    /// The per-pixel inputs of each vertex, into `out` (same length as `vertices`).
    pub fn vertex_inputs(
        &self,
        vertices: &[ObjVertex],
        material_changes: &[MaterialChange],
        mut out: impl FnMut(usize, PixelInputs),
    ) {
        let mut epoch = 0usize;
        for (index, vertex) in vertices.iter().enumerate() {
            while epoch < material_changes.len() && material_changes[epoch].vertex as usize <= index
            {
                epoch += 1;
            }
            out(
                index,
                PixelInputs {
                    normal: transform_normal(&self.p, &self.p.normal_matrix, vertex.normal),
                    eye: eye_position(&self.p.modelview, vertex.position),
                    material: epoch as u32,
                },
            );
        }
    }

    /// The lit colour of one pixel: primary plus separate specular, each clamped to [0, 1]
    /// as the per-vertex outputs are (so the sum converts like a Gouraud fragment's), alpha
    /// the clamped diffuse alpha. `normal` is the interpolated normal, renormalised here;
    /// `color` the interpolated vertex colour (read with colour material only); `back`
    /// selects the back material and negated normal when lighting is two-sided.
    #[inline(always)]
    pub fn shade_pixel<
        const DIRECTIONAL_INFINITE: bool,
        const SPECIALISED: bool,
        const MICROFACET: bool,
        const COLOR_MATERIAL: bool,
    >(
        &self,
        material: u32,
        normal: [f32; 3],
        eye: [f32; 3],
        color: [f32; 4],
        back: bool,
    ) -> [f32; 4] {
        let p = &self.p;
        let plan = &p.plan;
        let side = usize::from(back && plan.two_side);
        let epoch = &self.epochs[(material as usize).min(self.epochs.len() - 1)];
        let tracked;
        let faces = if COLOR_MATERIAL {
            let mut m = epoch.0[side];
            m.set(p.color_mask[side], color);
            let enabled = &plan.enabled[..plan.enabled_count as usize];
            let mut faces = epoch.1;
            faces[side] = face_terms(&m, p.model_ambient, &p.lights, enabled);
            tracked = faces;
            &tracked
        } else {
            &epoch.1
        };
        let slots: &[u8] = if SPECIALISED {
            &plan.active[..plan.active_count as usize]
        } else {
            &ALL_SLOTS
        };
        let normal = normalize_gpu(normal);
        let eye_hat = if !DIRECTIONAL_INFINITE && plan.local_viewer {
            normalize_gpu(eye)
        } else {
            [0.0; 3]
        };
        let (c, s) = light_point::<DIRECTIONAL_INFINITE, SPECIALISED, MICROFACET>(
            p,
            faces,
            slots,
            normal,
            eye,
            eye_hat,
            side..side + 1,
        );
        let (c, s) = (c[side], s[side]);
        let alpha = clamp01(faces[side].scene[3]);
        if plan.separate_specular {
            [
                clamp01(c[0]) + clamp01(s[0]),
                clamp01(c[1]) + clamp01(s[1]),
                clamp01(c[2]) + clamp01(s[2]),
                alpha,
            ]
        } else {
            [clamp01(c[0]), clamp01(c[1]), clamp01(c[2]), alpha]
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floor_small_is_floor() {
        let mut values = vec![
            0.0f32,
            -0.0,
            0.5,
            -0.5,
            1.0,
            -1.0,
            -126.99999,
            -127.0,
            128.0,
            1e-40,
            -1e-40,
            8388607.5,
            -8388607.5,
            8388608.0,
            -8388609.0,
            2.1e9,
            -2.1e9,
            0.99999994,
            -0.99999994,
        ];
        let mut x = 0x2545_f491u32;
        for _ in 0..100_000 {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            values.push((x as f32 / u32::MAX as f32) * 600.0 - 300.0);
            let v = f32::from_bits(x);
            if v.abs() < 2.0e9 {
                values.push(v);
            }
        }
        for v in values {
            assert_eq!(
                floor_small(v).to_bits(),
                v.floor().to_bits(),
                "floor({v:e})"
            );
        }
    }
}
