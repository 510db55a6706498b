//! Lighting state: the eight lights, the front and back materials, the light model, colour
//! material and the lighting enables, with the spec's defaults; and the lighting GL commands
//! (glLight*, glLightModel*, glMaterial*, glColorMaterial and their queries) as `Context`
//! methods. Validation and conversions follow Mesa 22.3 (`main/light.c`, `vbo` glMaterial).

use crate::context::{Context, GlError, GlResult};
use crate::enums::*;
use crate::types::GLenum;

/// GL_MAX_LIGHTS.
pub const MAX_LIGHTS: usize = 8;
/// Mesa's GL_MAX_SHININESS_NV / MaxShininess: the largest accepted GL_SHININESS.
pub const MAX_SHININESS: f32 = 128.0;
/// Mesa's MaxSpotExponent: the largest accepted GL_SPOT_EXPONENT.
pub const MAX_SPOT_EXPONENT: f32 = 128.0;
/// GL_FIXEDGL_ROUGHNESS: the initial value and the range values are clamped to (smaller
/// roughness makes the Beckmann peak too sharp for f32; see `reference::lighting`).
pub const DEFAULT_ROUGHNESS: f32 = 0.3;
pub const MIN_ROUGHNESS: f32 = 1e-4;
pub const MAX_ROUGHNESS: f32 = 1.0;
/// GL_FIXEDGL_FRESNEL_F0: the initial value (a common dielectric); values clamp to [0, 1].
pub const DEFAULT_FRESNEL_F0: f32 = 0.04;

/// One light source. Position and spot direction are in eye coordinates, transformed by the
/// modelview that was current at the glLight call.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    pub enabled: bool,
    pub ambient: [f32; 4],
    pub diffuse: [f32; 4],
    pub specular: [f32; 4],
    pub position: [f32; 4],
    pub spot_direction: [f32; 3],
    pub spot_exponent: f32,
    pub spot_cutoff: f32,
    /// cosf(cutoff) clamped to >= 0, as Mesa derives it at glLight time.
    pub cos_cutoff: f32,
    /// Constant, linear and quadratic attenuation.
    pub attenuation: [f32; 3],
}

/// One glLight parameter, validated (positions and directions in eye space).
#[derive(Clone, Copy, Debug)]
enum LightParam {
    Ambient([f32; 4]),
    Diffuse([f32; 4]),
    Specular([f32; 4]),
    Position([f32; 4]),
    SpotDirection([f32; 3]),
    SpotExponent(f32),
    SpotCutoff(f32),
    /// Constant (0), linear (1) or quadratic (2).
    Attenuation(usize, f32),
}

impl LightParam {
    /// Whether setting it changes `light`.
    fn changes(self, light: &Light) -> bool {
        match self {
            LightParam::Ambient(c) => c != light.ambient,
            LightParam::Diffuse(c) => c != light.diffuse,
            LightParam::Specular(c) => c != light.specular,
            LightParam::Position(p) => p != light.position,
            LightParam::SpotDirection(d) => d != light.spot_direction,
            LightParam::SpotExponent(e) => e != light.spot_exponent,
            LightParam::SpotCutoff(c) => c != light.spot_cutoff,
            LightParam::Attenuation(k, a) => a != light.attenuation[k],
        }
    }

    fn apply(self, light: &mut Light) {
        match self {
            LightParam::Ambient(c) => light.ambient = c,
            LightParam::Diffuse(c) => light.diffuse = c,
            LightParam::Specular(c) => light.specular = c,
            LightParam::Position(p) => light.position = p,
            LightParam::SpotDirection(d) => light.spot_direction = d,
            LightParam::SpotExponent(e) => light.spot_exponent = e,
            LightParam::SpotCutoff(c) => {
                light.spot_cutoff = c;
                light.cos_cutoff = cos_cutoff(c);
            }
            LightParam::Attenuation(k, a) => light.attenuation[k] = a,
        }
    }
}

impl Light {
    /// The initial state of light `index` (GL_LIGHT0 is white, the others black).
    pub fn new(index: usize) -> Light {
        let on = if index == 0 {
            [1.0; 4]
        } else {
            [0.0, 0.0, 0.0, 1.0]
        };
        Light {
            enabled: false,
            ambient: [0.0, 0.0, 0.0, 1.0],
            diffuse: on,
            specular: on,
            position: [0.0, 0.0, 1.0, 0.0],
            spot_direction: [0.0, 0.0, -1.0],
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            cos_cutoff: 0.0,
            attenuation: [1.0, 0.0, 0.0],
        }
    }

    /// Eye w == 0.
    pub fn is_directional(&self) -> bool {
        self.position[3] == 0.0
    }

    /// Cutoff != 180 (the cone test and spot exponent apply).
    pub fn is_spot(&self) -> bool {
        self.spot_cutoff != 180.0
    }

    /// Attenuation differs from (1, 0, 0); only positional lights use it.
    pub fn is_attenuated(&self) -> bool {
        self.attenuation != [1.0, 0.0, 0.0]
    }
}

/// One face's material.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    pub ambient: [f32; 4],
    pub diffuse: [f32; 4],
    pub specular: [f32; 4],
    pub emission: [f32; 4],
    pub shininess: f32,
    /// GL_COLOR_INDEXES: accepted and reported, unused in RGBA mode.
    pub color_indexes: [f32; 3],
    /// GL_FIXEDGL_ROUGHNESS: Beckmann roughness m of the Torrance-Sparrow term, in [1e-4, 1].
    pub roughness: f32,
    /// GL_FIXEDGL_FRESNEL_F0: reflectance at normal incidence, in [0, 1].
    pub fresnel_f0: f32,
}

impl Default for Material {
    fn default() -> Material {
        Material {
            ambient: [0.2, 0.2, 0.2, 1.0],
            diffuse: [0.8, 0.8, 0.8, 1.0],
            specular: [0.0, 0.0, 0.0, 1.0],
            emission: [0.0, 0.0, 0.0, 1.0],
            shininess: 0.0,
            color_indexes: [0.0, 1.0, 1.0],
            roughness: DEFAULT_ROUGHNESS,
            fresnel_f0: DEFAULT_FRESNEL_F0,
        }
    }
}

/// A material property glMaterial or glColorMaterial can name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MaterialProperty {
    Ambient,
    Diffuse,
    Specular,
    Emission,
    Shininess,
    AmbientAndDiffuse,
    ColorIndexes,
    /// GL_FIXEDGL_ROUGHNESS.
    Roughness,
    /// GL_FIXEDGL_FRESNEL_F0.
    FresnelF0,
}

impl MaterialProperty {
    pub fn from_gl(pname: GLenum) -> Option<MaterialProperty> {
        Some(match pname {
            GL_AMBIENT => MaterialProperty::Ambient,
            GL_DIFFUSE => MaterialProperty::Diffuse,
            GL_SPECULAR => MaterialProperty::Specular,
            GL_EMISSION => MaterialProperty::Emission,
            GL_SHININESS => MaterialProperty::Shininess,
            GL_AMBIENT_AND_DIFFUSE => MaterialProperty::AmbientAndDiffuse,
            GL_COLOR_INDEXES => MaterialProperty::ColorIndexes,
            GL_FIXEDGL_ROUGHNESS => MaterialProperty::Roughness,
            GL_FIXEDGL_FRESNEL_F0 => MaterialProperty::FresnelF0,
            _ => return None,
        })
    }

    pub fn to_gl(self) -> GLenum {
        match self {
            MaterialProperty::Ambient => GL_AMBIENT,
            MaterialProperty::Diffuse => GL_DIFFUSE,
            MaterialProperty::Specular => GL_SPECULAR,
            MaterialProperty::Emission => GL_EMISSION,
            MaterialProperty::Shininess => GL_SHININESS,
            MaterialProperty::AmbientAndDiffuse => GL_AMBIENT_AND_DIFFUSE,
            MaterialProperty::ColorIndexes => GL_COLOR_INDEXES,
            MaterialProperty::Roughness => GL_FIXEDGL_ROUGHNESS,
            MaterialProperty::FresnelF0 => GL_FIXEDGL_FRESNEL_F0,
        }
    }

    /// How many values glMaterialfv reads for it.
    pub fn count(self) -> usize {
        match self {
            MaterialProperty::Shininess
            | MaterialProperty::Roughness
            | MaterialProperty::FresnelF0 => 1,
            MaterialProperty::ColorIndexes => 3,
            _ => 4,
        }
    }

    /// Bits of [`MaterialMask`] per face: ambient 1, diffuse 2, specular 4, emission 8,
    /// shininess 16, indexes 32, roughness 64, Fresnel F0 128.
    pub fn bits(self) -> u8 {
        match self {
            MaterialProperty::Ambient => 1,
            MaterialProperty::Diffuse => 2,
            MaterialProperty::Specular => 4,
            MaterialProperty::Emission => 8,
            MaterialProperty::Shininess => 16,
            MaterialProperty::AmbientAndDiffuse => 3,
            MaterialProperty::ColorIndexes => 32,
            MaterialProperty::Roughness => 64,
            MaterialProperty::FresnelF0 => 128,
        }
    }
}

/// Which material attributes of which face: `[front, back]`, each a set of
/// [`MaterialProperty::bits`].
pub type MaterialMask = [u8; 2];

pub const MATERIAL_AMBIENT: u8 = 1;
pub const MATERIAL_DIFFUSE: u8 = 2;
pub const MATERIAL_SPECULAR: u8 = 4;
pub const MATERIAL_EMISSION: u8 = 8;
pub const MATERIAL_SHININESS: u8 = 16;
pub const MATERIAL_INDEXES: u8 = 32;
pub const MATERIAL_ROUGHNESS: u8 = 64;
pub const MATERIAL_FRESNEL_F0: u8 = 128;

/// GL_FIXEDGL_ROUGHNESS as stored: clamped to [1e-4, 1], NaN to the smallest.
pub fn clamp_roughness(m: f32) -> f32 {
    if m >= MIN_ROUGHNESS {
        m.min(MAX_ROUGHNESS)
    } else {
        MIN_ROUGHNESS
    }
}

/// GL_FIXEDGL_FRESNEL_F0 as stored: clamped to [0, 1], NaN to 0.
pub fn clamp_fresnel_f0(f0: f32) -> f32 {
    if f0 > 0.0 { f0.min(1.0) } else { 0.0 }
}

impl Material {
    /// Set the attributes in `bits` from `values` (shininess and indexes read the first one
    /// or three values).
    pub fn set(&mut self, bits: u8, values: [f32; 4]) {
        if bits & MATERIAL_AMBIENT != 0 {
            self.ambient = values;
        }
        if bits & MATERIAL_DIFFUSE != 0 {
            self.diffuse = values;
        }
        if bits & MATERIAL_SPECULAR != 0 {
            self.specular = values;
        }
        if bits & MATERIAL_EMISSION != 0 {
            self.emission = values;
        }
        if bits & MATERIAL_SHININESS != 0 {
            self.shininess = values[0];
        }
        if bits & MATERIAL_INDEXES != 0 {
            self.color_indexes = [values[0], values[1], values[2]];
        }
        if bits & MATERIAL_ROUGHNESS != 0 {
            self.roughness = clamp_roughness(values[0]);
        }
        if bits & MATERIAL_FRESNEL_F0 != 0 {
            self.fresnel_f0 = clamp_fresnel_f0(values[0]);
        }
    }
}

/// The faces a GLenum face names, `[front, back]`, or None for an invalid face.
pub fn faces_from_gl(face: GLenum) -> Option<[bool; 2]> {
    match face {
        GL_FRONT => Some([true, false]),
        GL_BACK => Some([false, true]),
        GL_FRONT_AND_BACK => Some([true, true]),
        _ => None,
    }
}

/// glLightModel state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightModel {
    pub ambient: [f32; 4],
    pub local_viewer: bool,
    pub two_side: bool,
    /// GL_LIGHT_MODEL_COLOR_CONTROL == GL_SEPARATE_SPECULAR_COLOR.
    pub separate_specular: bool,
    /// GL_FIXEDGL_SPECULAR_MODEL.
    pub specular_model: SpecularModel,
    /// GL_FIXEDGL_FRESNEL_MODEL (used by Torrance-Sparrow only).
    pub fresnel: FresnelModel,
}

/// The specular term of the lighting equation (GL_FIXEDGL_SPECULAR_MODEL).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum SpecularModel {
    /// GL_FIXEDGL_BLINN_PHONG: GL 1.x's `max(n·h, 0)^shininess`.
    #[default]
    BlinnPhong,
    /// GL_FIXEDGL_TORRANCE_SPARROW: the microfacet term of `reference::lighting`.
    TorranceSparrow,
}

/// The Fresnel factor of Torrance-Sparrow (GL_FIXEDGL_FRESNEL_MODEL).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum FresnelModel {
    /// GL_FIXEDGL_FRESNEL_SCHLICK.
    #[default]
    Schlick,
    /// GL_FIXEDGL_FRESNEL_EXACT: the unpolarized dielectric equation.
    Exact,
}

impl Default for LightModel {
    fn default() -> LightModel {
        LightModel {
            ambient: [0.2, 0.2, 0.2, 1.0],
            local_viewer: false,
            two_side: false,
            separate_specular: false,
            specular_model: SpecularModel::BlinnPhong,
            fresnel: FresnelModel::Schlick,
        }
    }
}

/// glColorMaterial state and the GL_COLOR_MATERIAL enable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ColorMaterial {
    pub enabled: bool,
    /// GL_FRONT, GL_BACK or GL_FRONT_AND_BACK.
    pub face: GLenum,
    /// GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION or GL_AMBIENT_AND_DIFFUSE.
    pub mode: GLenum,
}

impl ColorMaterial {
    /// The material attributes the current colour feeds (whether or not enabled).
    pub fn mask(&self) -> MaterialMask {
        let bits = MaterialProperty::from_gl(self.mode).map_or(0, MaterialProperty::bits);
        let faces = faces_from_gl(self.face).unwrap_or([false; 2]);
        [
            if faces[0] { bits } else { 0 },
            if faces[1] { bits } else { 0 },
        ]
    }

    /// The attributes tracking the colour right now (none when disabled).
    pub fn active_mask(&self) -> MaterialMask {
        if self.enabled { self.mask() } else { [0, 0] }
    }
}

/// All lighting state of a context.
#[derive(Clone, Debug, PartialEq)]
pub struct LightingState {
    /// GL_LIGHTING.
    pub enabled: bool,
    pub lights: [Light; MAX_LIGHTS],
    pub model: LightModel,
    /// `[front, back]`.
    pub materials: [Material; 2],
    pub color_material: ColorMaterial,
    /// GL_NORMALIZE.
    pub normalize: bool,
    /// GL_RESCALE_NORMAL.
    pub rescale_normal: bool,
}

impl Default for LightingState {
    fn default() -> LightingState {
        LightingState {
            enabled: false,
            lights: core::array::from_fn(Light::new),
            model: LightModel::default(),
            materials: [Material::default(); 2],
            color_material: ColorMaterial {
                enabled: false,
                face: GL_FRONT_AND_BACK,
                mode: GL_AMBIENT_AND_DIFFUSE,
            },
            normalize: false,
            rescale_normal: false,
        }
    }
}

/// A glMaterial call made between glBegin and glEnd, applied from vertex `vertex` on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaterialChange {
    pub vertex: u32,
    /// The attributes it sets, `[front, back]` (already without colour-material-tracked ones).
    pub mask: MaterialMask,
    pub values: [f32; 4],
}

impl MaterialChange {
    /// Set what the call sets in the `[front, back]` materials.
    #[inline]
    pub fn apply(&self, materials: &mut [Material; 2]) {
        for (face, material) in materials.iter_mut().enumerate() {
            material.set(self.mask[face], self.values);
        }
    }

    /// Apply `changes[*next..]` made at or before vertex `through` (the list is in vertex
    /// order), moving `next` past them; whether any was.
    #[inline]
    pub fn apply_through(
        changes: &[MaterialChange],
        next: &mut usize,
        through: usize,
        materials: &mut [Material; 2],
    ) -> bool {
        let start = *next;
        while let Some(change) = changes.get(*next).filter(|c| c.vertex as usize <= through) {
            change.apply(materials);
            *next += 1;
        }
        *next != start
    }
}

/// How a value from [`LightingState::get_lighting_value`] converts for glGetIntegerv /
/// glGetBooleanv.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ValueKind {
    /// A colour: integers use Mesa's FLOAT_TO_INT ([`float_to_int_color`]).
    Color,
    /// 0 or 1.
    Boolean,
    /// A GLenum, exact as integer.
    Enum,
    /// An integer constant.
    Integer,
}

/// Up to four values of a query, with how they convert.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightingValue {
    pub values: [f64; 4],
    pub len: usize,
    pub kind: ValueKind,
}

impl LightingValue {
    fn one(value: f64, kind: ValueKind) -> LightingValue {
        LightingValue {
            values: [value, 0.0, 0.0, 0.0],
            len: 1,
            kind,
        }
    }

    pub fn as_slice(&self) -> &[f64] {
        &self.values[..self.len]
    }
}

/// Up to four values of a glGetLight/glGetMaterial query.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params<T> {
    pub values: [T; 4],
    pub len: usize,
}

impl<T: Copy + Default> Params<T> {
    fn new(values: &[T]) -> Params<T> {
        let mut out = [T::default(); 4];
        out[..values.len()].copy_from_slice(values);
        Params {
            values: out,
            len: values.len(),
        }
    }

    pub fn as_slice(&self) -> &[T] {
        &self.values[..self.len]
    }
}

/// Mesa's INT_TO_FLOAT for glLightiv/glMaterialiv/glLightModeliv colours: (2c + 1) /
/// (2^32 - 2), the sum in float and the scale in double. (The spec divides by 2^32 - 1; the
/// results differ by at most an ulp.)
pub fn int_to_float_color(c: i32) -> f32 {
    let sum = 2.0f32 * c as f32 + 1.0f32;
    (sum as f64 * (1.0f32 as f64 / 4294967294.0)) as f32
}

/// Mesa's FLOAT_TO_INT for glGetLightiv/glGetMaterialiv colours: trunc(x * (2^31 - 1)) in
/// double (the conversion saturates out of range).
pub fn float_to_int_color(x: f32) -> i32 {
    (2147483647.0 * x as f64) as i32
}

/// lroundf (round half away from zero), used by glGetMaterialiv for shininess and indexes.
fn lround(x: f32) -> i32 {
    x.round() as i32
}

/// How many values glLight*v reads for `pname`, or None if it is not a glLight pname.
pub fn light_param_count(pname: GLenum) -> Option<usize> {
    Some(match pname {
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_POSITION => 4,
        GL_SPOT_DIRECTION => 3,
        GL_SPOT_EXPONENT
        | GL_SPOT_CUTOFF
        | GL_CONSTANT_ATTENUATION
        | GL_LINEAR_ATTENUATION
        | GL_QUADRATIC_ATTENUATION => 1,
        _ => return None,
    })
}

/// How many values glLightModel*v reads for `pname`, or None if it is not a light model pname.
pub fn light_model_param_count(pname: GLenum) -> Option<usize> {
    Some(match pname {
        GL_LIGHT_MODEL_AMBIENT => 4,
        GL_LIGHT_MODEL_LOCAL_VIEWER
        | GL_LIGHT_MODEL_TWO_SIDE
        | GL_LIGHT_MODEL_COLOR_CONTROL
        | GL_FIXEDGL_SPECULAR_MODEL
        | GL_FIXEDGL_FRESNEL_MODEL => 1,
        _ => return None,
    })
}

/// How many values glMaterial*v reads for `pname`, or None if it is not a material pname.
pub fn material_param_count(pname: GLenum) -> Option<usize> {
    MaterialProperty::from_gl(pname).map(MaterialProperty::count)
}

/// The index of GL_LIGHTi, or GL_INVALID_ENUM.
pub fn light_index(light: GLenum) -> GlResult<usize> {
    let index = light.wrapping_sub(GL_LIGHT0) as usize;
    if index < MAX_LIGHTS {
        Ok(index)
    } else {
        Err(GlError::InvalidEnum)
    }
}

/// The first `n` (at most four) of `params`, the rest zero; GL_INVALID_VALUE when fewer are
/// given. Element by element: a copy of variable length calls memcpy, whose stores the
/// caller's loads of the array then wait for (measured on glMaterial inside glBegin/glEnd).
#[inline(always)]
fn need(params: &[f32], n: usize) -> GlResult<[f32; 4]> {
    if params.len() < n {
        return Err(GlError::InvalidValue);
    }
    Ok(core::array::from_fn(|i| {
        if i < n {
            params.get(i).copied().unwrap_or(0.0)
        } else {
            0.0
        }
    }))
}

/// Mesa's TRANSFORM_POINT: `m * p` with column-major `m`, summed left to right in float.
fn transform_point(m: &[f32; 16], p: [f32; 4]) -> [f32; 4] {
    core::array::from_fn(|i| m[i] * p[0] + m[4 + i] * p[1] + m[8 + i] * p[2] + m[12 + i] * p[3])
}

/// Mesa's TRANSFORM_DIRECTION: the upper 3x3 of `m` (not its inverse) times `d`.
fn transform_direction(m: &[f32; 16], d: [f32; 3]) -> [f32; 3] {
    core::array::from_fn(|i| d[0] * m[i] + d[1] * m[4 + i] + d[2] * m[8 + i])
}

/// The spot cone's cosine as Mesa stores it: cosf of the angle (converted in double), >= 0.
pub fn cos_cutoff(cutoff: f32) -> f32 {
    let radians = (cutoff as f64 * core::f64::consts::PI / 180.0) as f32;
    let c = radians.cos();
    if c < 0.0 { 0.0 } else { c }
}

/// glMaterialiv's values as glMaterialfv's: colours map the integer range to [-1, 1],
/// shininess and indexes convert as plain integers.
pub fn material_int_values(pname: GLenum, params: &[i32]) -> [f32; 4] {
    let mut out = [0.0; 4];
    for (o, &c) in out.iter_mut().zip(params) {
        *o = match pname {
            GL_SHININESS | GL_COLOR_INDEXES | GL_FIXEDGL_ROUGHNESS | GL_FIXEDGL_FRESNEL_F0 => {
                c as f32
            }
            _ => int_to_float_color(c),
        };
    }
    out
}

impl LightingState {
    /// Whether the secondary colour carries the specular term (SEPARATE_SPECULAR_COLOR with
    /// lighting on).
    pub fn separate_specular_active(&self) -> bool {
        self.enabled && self.model.separate_specular
    }

    /// Make glMaterial calls recorded inside glBegin/glEnd the current material. Only the last
    /// call that sets an attribute of a face decides it, so the calls are taken from the last
    /// one back until every attribute they set is decided (a batch with glMaterial at every
    /// vertex applied each call in turn before).
    pub fn apply_material_changes(&mut self, changes: &[MaterialChange]) {
        let mut pending = changes
            .iter()
            .fold([0u8; 2], |acc, c| [acc[0] | c.mask[0], acc[1] | c.mask[1]]);
        for change in changes.iter().rev() {
            if pending == [0, 0] {
                break;
            }
            for (face, material) in self.materials.iter_mut().enumerate() {
                let bits = change.mask[face] & pending[face];
                if bits != 0 {
                    material.set(bits, change.values);
                    pending[face] &= !bits;
                }
            }
        }
    }

    /// The current colour changed (outside glBegin/glEnd, at glEnd with the last colour, or
    /// after glEnable(GL_COLOR_MATERIAL)/glColorMaterial): copy it into the tracked material
    /// attributes. A no-op when colour material is off; the material keeps the colour after.
    pub fn track_current_color(&mut self, color: [f32; 4]) {
        let mask = self.color_material.active_mask();
        for (face, material) in self.materials.iter_mut().enumerate() {
            material.set(mask[face], color);
        }
    }

    /// glEnable/glDisable of a lighting cap; false if `cap` is not one (nothing changes).
    pub fn set_cap(&mut self, cap: u32, on: bool) -> bool {
        match cap {
            GL_LIGHTING => self.enabled = on,
            GL_NORMALIZE => self.normalize = on,
            GL_RESCALE_NORMAL => self.rescale_normal = on,
            GL_COLOR_MATERIAL => self.color_material.enabled = on,
            _ => match light_index(cap) {
                Ok(i) => self.lights[i].enabled = on,
                Err(_) => return false,
            },
        }
        true
    }

    /// glIsEnabled of a lighting cap; None if `cap` is not one.
    pub fn cap(&self, cap: u32) -> Option<bool> {
        Some(match cap {
            GL_LIGHTING => self.enabled,
            GL_NORMALIZE => self.normalize,
            GL_RESCALE_NORMAL => self.rescale_normal,
            GL_COLOR_MATERIAL => self.color_material.enabled,
            _ => self.lights[light_index(cap).ok()?].enabled,
        })
    }

    /// glGet* of lighting state (caps included); None if `pname` is not lighting's.
    pub fn get_lighting_value(&self, pname: GLenum) -> Option<LightingValue> {
        let b = |v: bool| LightingValue::one(if v { 1.0 } else { 0.0 }, ValueKind::Boolean);
        Some(match pname {
            GL_LIGHT_MODEL_AMBIENT => LightingValue {
                values: self.model.ambient.map(f64::from),
                len: 4,
                kind: ValueKind::Color,
            },
            GL_LIGHT_MODEL_LOCAL_VIEWER => b(self.model.local_viewer),
            GL_LIGHT_MODEL_TWO_SIDE => b(self.model.two_side),
            GL_LIGHT_MODEL_COLOR_CONTROL => {
                let mode = if self.model.separate_specular {
                    GL_SEPARATE_SPECULAR_COLOR
                } else {
                    GL_SINGLE_COLOR
                };
                LightingValue::one(mode as f64, ValueKind::Enum)
            }
            GL_FIXEDGL_SPECULAR_MODEL => {
                let model = match self.model.specular_model {
                    SpecularModel::BlinnPhong => GL_FIXEDGL_BLINN_PHONG,
                    SpecularModel::TorranceSparrow => GL_FIXEDGL_TORRANCE_SPARROW,
                };
                LightingValue::one(model as f64, ValueKind::Enum)
            }
            GL_FIXEDGL_FRESNEL_MODEL => {
                let fresnel = match self.model.fresnel {
                    FresnelModel::Schlick => GL_FIXEDGL_FRESNEL_SCHLICK,
                    FresnelModel::Exact => GL_FIXEDGL_FRESNEL_EXACT,
                };
                LightingValue::one(fresnel as f64, ValueKind::Enum)
            }
            GL_COLOR_MATERIAL_FACE => {
                LightingValue::one(self.color_material.face as f64, ValueKind::Enum)
            }
            GL_COLOR_MATERIAL_PARAMETER => {
                LightingValue::one(self.color_material.mode as f64, ValueKind::Enum)
            }
            GL_MAX_LIGHTS => LightingValue::one(MAX_LIGHTS as f64, ValueKind::Integer),
            _ => b(self.cap(pname)?),
        })
    }
}

impl Context {
    /// glLightfv (glLightf passes `[param, 0, 0, 0]`, as Mesa does, so a vector pname through
    /// glLightf is accepted). Position and spot direction are taken into eye space with the
    /// current modelview.
    pub fn light(&mut self, light: GLenum, pname: GLenum, params: &[f32]) -> GlResult {
        self.outside_begin_end()?;
        let index = light_index(light)?;
        let count = light_param_count(pname).ok_or(GlError::InvalidEnum)?;
        let p = need(params, count)?;
        let param = match pname {
            GL_AMBIENT => LightParam::Ambient(p),
            GL_DIFFUSE => LightParam::Diffuse(p),
            GL_SPECULAR => LightParam::Specular(p),
            GL_POSITION => {
                let modelview = self.state.matrices.modelview().to_cols_array();
                LightParam::Position(transform_point(&modelview, p))
            }
            GL_SPOT_DIRECTION => {
                let modelview = self.state.matrices.modelview().to_cols_array();
                LightParam::SpotDirection(transform_direction(&modelview, [p[0], p[1], p[2]]))
            }
            GL_SPOT_EXPONENT => {
                if !(p[0] >= 0.0 && p[0] <= MAX_SPOT_EXPONENT) {
                    return Err(GlError::InvalidValue);
                }
                LightParam::SpotExponent(p[0])
            }
            GL_SPOT_CUTOFF => {
                if (p[0] < 0.0 || p[0] > 90.0) && p[0] != 180.0 {
                    return Err(GlError::InvalidValue);
                }
                LightParam::SpotCutoff(p[0])
            }
            _ => {
                if p[0] < 0.0 {
                    return Err(GlError::InvalidValue);
                }
                let k = match pname {
                    GL_CONSTANT_ATTENUATION => 0,
                    GL_LINEAR_ATTENUATION => 1,
                    _ => 2,
                };
                LightParam::Attenuation(k, p[0])
            }
        };
        // Mesa flushes its buffered vertices only when the parameter changes (it compares
        // just that one), and before it does.
        self.flush_vertices_if(param.changes(&self.state.lighting.lights[index]));
        param.apply(&mut self.state.lighting.lights[index]);
        Ok(())
    }

    /// glLightiv (glLighti passes `[param, 0, 0, 0]`): colours map the integer range to
    /// [-1, 1], everything else converts as plain integers.
    pub fn light_int(&mut self, light: GLenum, pname: GLenum, params: &[i32]) -> GlResult {
        let converted: Vec<f32> = match pname {
            GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR => {
                params.iter().map(|&c| int_to_float_color(c)).collect()
            }
            _ => params.iter().map(|&c| c as f32).collect(),
        };
        self.light(light, pname, &converted)
    }

    /// glGetLightfv.
    pub fn get_light(&self, light: GLenum, pname: GLenum) -> GlResult<Params<f32>> {
        self.outside_begin_end()?;
        let l = &self.state.lighting.lights[light_index(light)?];
        Ok(match pname {
            GL_AMBIENT => Params::new(&l.ambient),
            GL_DIFFUSE => Params::new(&l.diffuse),
            GL_SPECULAR => Params::new(&l.specular),
            GL_POSITION => Params::new(&l.position),
            GL_SPOT_DIRECTION => Params::new(&l.spot_direction),
            GL_SPOT_EXPONENT => Params::new(&[l.spot_exponent]),
            GL_SPOT_CUTOFF => Params::new(&[l.spot_cutoff]),
            GL_CONSTANT_ATTENUATION => Params::new(&[l.attenuation[0]]),
            GL_LINEAR_ATTENUATION => Params::new(&[l.attenuation[1]]),
            GL_QUADRATIC_ATTENUATION => Params::new(&[l.attenuation[2]]),
            _ => return Err(GlError::InvalidEnum),
        })
    }

    /// glGetLightiv: colours map back with FLOAT_TO_INT, the rest truncate.
    pub fn get_light_int(&self, light: GLenum, pname: GLenum) -> GlResult<Params<i32>> {
        let f = self.get_light(light, pname)?;
        let color = matches!(pname, GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR);
        let mut out = Params {
            values: [0; 4],
            len: f.len,
        };
        for (o, &v) in out.values.iter_mut().zip(f.as_slice()) {
            *o = if color {
                float_to_int_color(v)
            } else {
                v as i32
            };
        }
        Ok(out)
    }

    /// glLightModelfv (glLightModelf passes `[param, 0, 0, 0]`).
    pub fn light_model(&mut self, pname: GLenum, params: &[f32]) -> GlResult {
        self.outside_begin_end()?;
        let count = light_model_param_count(pname).ok_or(GlError::InvalidEnum)?;
        let p = need(params, count)?;
        let mut model = self.state.lighting.model;
        match pname {
            GL_LIGHT_MODEL_AMBIENT => model.ambient = p,
            GL_LIGHT_MODEL_LOCAL_VIEWER => model.local_viewer = p[0] != 0.0,
            GL_LIGHT_MODEL_TWO_SIDE => model.two_side = p[0] != 0.0,
            GL_FIXEDGL_SPECULAR_MODEL => {
                model.specular_model = if p[0] == GL_FIXEDGL_BLINN_PHONG as f32 {
                    SpecularModel::BlinnPhong
                } else if p[0] == GL_FIXEDGL_TORRANCE_SPARROW as f32 {
                    SpecularModel::TorranceSparrow
                } else {
                    return Err(GlError::InvalidEnum);
                };
            }
            GL_FIXEDGL_FRESNEL_MODEL => {
                model.fresnel = if p[0] == GL_FIXEDGL_FRESNEL_SCHLICK as f32 {
                    FresnelModel::Schlick
                } else if p[0] == GL_FIXEDGL_FRESNEL_EXACT as f32 {
                    FresnelModel::Exact
                } else {
                    return Err(GlError::InvalidEnum);
                };
            }
            _ => {
                model.separate_specular = if p[0] == GL_SINGLE_COLOR as f32 {
                    false
                } else if p[0] == GL_SEPARATE_SPECULAR_COLOR as f32 {
                    true
                } else {
                    return Err(GlError::InvalidEnum);
                };
            }
        }
        self.flush_vertices_if(self.state.lighting.model != model);
        self.state.lighting.model = model;
        Ok(())
    }

    /// glLightModeliv (glLightModeli passes `[param, 0, 0, 0]`).
    pub fn light_model_int(&mut self, pname: GLenum, params: &[i32]) -> GlResult {
        let converted: Vec<f32> = match pname {
            GL_LIGHT_MODEL_AMBIENT => params.iter().map(|&c| int_to_float_color(c)).collect(),
            _ => params.iter().map(|&c| c as f32).collect(),
        };
        self.light_model(pname, &converted)
    }

    /// glMaterialfv (glMaterialf passes `[param, 0, 0, 0]`). Allowed inside glBegin/glEnd,
    /// where it takes effect from the next vertex on. Attributes that colour material is
    /// tracking are left alone, as in Mesa.
    pub fn material(&mut self, face: GLenum, pname: GLenum, params: &[f32]) -> GlResult {
        // (The decoding of `material_update`, repeated: going through it and a shared store
        // measured 1 % more instructions on light_material_in_begin_end.)
        let faces = faces_from_gl(face).ok_or(GlError::InvalidEnum)?;
        let property = MaterialProperty::from_gl(pname).ok_or(GlError::InvalidEnum)?;
        let values = need(params, property.count())?;
        self.material_decoded(faces, property, values)
    }

    /// [`Context::material`] with the face and property decoded and the property's values
    /// read (the rest zero): glMaterialfv decodes its pname once, to know how many values to
    /// read, and passes it on. Always inlined: called with the values in memory, which
    /// glMaterialfv had just stored a float or two at a time, the 16-byte load of them waited
    /// for those stores (time samples: a third of this function's on light_material_in_begin_end).
    #[inline(always)]
    pub fn material_decoded(
        &mut self,
        faces: [bool; 2],
        property: MaterialProperty,
        values: [f32; 4],
    ) -> GlResult {
        let (mask, p) = self.material_mask(faces, property, values)?;
        // Mesa stores materials like vertex attributes, in its vertex format.
        self.immediate.material(mask);
        if self.in_begin_end() {
            self.material_changes.push(MaterialChange {
                vertex: self.batch.len() as u32,
                mask,
                values: p,
            });
        } else {
            let change = MaterialChange {
                vertex: 0,
                mask,
                values: p,
            };
            self.sync_pending();
            self.record_pending_material(change);
            self.state.lighting.apply_material_changes(&[change]);
        }
        Ok(())
    }

    /// What a glMaterial call sets, validated: the attributes per face (without those colour
    /// material tracks, which Mesa leaves alone) and the values.
    #[inline(always)]
    pub fn material_update(
        &self,
        face: GLenum,
        pname: GLenum,
        params: &[f32],
    ) -> GlResult<(MaterialMask, [f32; 4])> {
        let faces = faces_from_gl(face).ok_or(GlError::InvalidEnum)?;
        let property = MaterialProperty::from_gl(pname).ok_or(GlError::InvalidEnum)?;
        let values = need(params, property.count())?;
        self.material_mask(faces, property, values)
    }

    /// [`Context::material_update`] of decoded arguments. Always inlined: returned through
    /// memory, the small fields written one by one and read back as a vector stalled store
    /// forwarding on every glMaterial inside glBegin/glEnd.
    #[inline(always)]
    fn material_mask(
        &self,
        faces: [bool; 2],
        property: MaterialProperty,
        p: [f32; 4],
    ) -> GlResult<(MaterialMask, [f32; 4])> {
        if property == MaterialProperty::Shininess && !(p[0] >= 0.0 && p[0] <= MAX_SHININESS) {
            return Err(GlError::InvalidValue);
        }
        // Our extension's parameters clamp rather than fail (any value is meaningful).
        let mut p = p;
        match property {
            MaterialProperty::Roughness => p[0] = clamp_roughness(p[0]),
            MaterialProperty::FresnelF0 => p[0] = clamp_fresnel_f0(p[0]),
            _ => {}
        }
        let tracked = self.state.lighting.color_material.active_mask();
        let bits = property.bits();
        let mask = [0, 1].map(|f| if faces[f] { bits & !tracked[f] } else { 0 });
        Ok((mask, p))
    }

    /// glMaterialiv: colours map the integer range to [-1, 1]; shininess and indexes convert
    /// as plain integers.
    pub fn material_int(&mut self, face: GLenum, pname: GLenum, params: &[i32]) -> GlResult {
        self.material(face, pname, &material_int_values(pname, params))
    }

    /// glGetMaterialfv: GL_FRONT or GL_BACK only.
    pub fn get_material(&self, face: GLenum, pname: GLenum) -> GlResult<Params<f32>> {
        self.outside_begin_end()?;
        let m = match face {
            GL_FRONT => &self.state.lighting.materials[0],
            GL_BACK => &self.state.lighting.materials[1],
            _ => return Err(GlError::InvalidEnum),
        };
        Ok(match pname {
            GL_AMBIENT => Params::new(&m.ambient),
            GL_DIFFUSE => Params::new(&m.diffuse),
            GL_SPECULAR => Params::new(&m.specular),
            GL_EMISSION => Params::new(&m.emission),
            GL_SHININESS => Params::new(&[m.shininess]),
            GL_COLOR_INDEXES => Params::new(&m.color_indexes),
            GL_FIXEDGL_ROUGHNESS => Params::new(&[m.roughness]),
            GL_FIXEDGL_FRESNEL_F0 => Params::new(&[m.fresnel_f0]),
            _ => return Err(GlError::InvalidEnum),
        })
    }

    /// glGetMaterialiv: colours map back with FLOAT_TO_INT, shininess and indexes round.
    pub fn get_material_int(&self, face: GLenum, pname: GLenum) -> GlResult<Params<i32>> {
        let f = self.get_material(face, pname)?;
        let color = !matches!(
            pname,
            GL_SHININESS | GL_COLOR_INDEXES | GL_FIXEDGL_ROUGHNESS | GL_FIXEDGL_FRESNEL_F0
        );
        let mut out = Params {
            values: [0; 4],
            len: f.len,
        };
        for (o, &v) in out.values.iter_mut().zip(f.as_slice()) {
            *o = if color {
                float_to_int_color(v)
            } else {
                lround(v)
            };
        }
        Ok(out)
    }

    /// glColorMaterial. Shininess and indexes are not colour-material modes.
    pub fn color_material(&mut self, face: GLenum, mode: GLenum) -> GlResult {
        self.outside_begin_end()?;
        faces_from_gl(face).ok_or(GlError::InvalidEnum)?;
        match mode {
            GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_AMBIENT_AND_DIFFUSE => {}
            _ => return Err(GlError::InvalidEnum),
        }
        let old = self.state.lighting.color_material;
        if (old.face, old.mode) != (face, mode) {
            self.flush_vertices();
            if old.enabled {
                self.immediate.flush_current();
            }
        }
        let lighting = &mut self.state.lighting;
        lighting.color_material.face = face;
        lighting.color_material.mode = mode;
        // Mesa copies the current colour into the newly tracked attributes right away.
        lighting.track_current_color(self.state.current.color);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Taking the calls from the last one back gives the materials of applying every call in
    /// turn, for random lists of calls (any faces, any attributes, repeats).
    #[test]
    fn material_changes_applied_from_the_last_give_the_materials_of_applying_all() {
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 33) as u32
        };
        for _ in 0..2000 {
            let count = next() % 12;
            let changes: Vec<MaterialChange> = (0..count)
                .map(|i| MaterialChange {
                    vertex: i,
                    mask: [next() as u8 & next() as u8, next() as u8 & next() as u8],
                    values: [0; 4].map(|_| (next() % 1000) as f32 / 999.0),
                })
                .collect();
            let mut every = LightingState::default();
            for change in &changes {
                change.apply(&mut every.materials);
            }
            let mut last = LightingState::default();
            last.apply_material_changes(&changes);
            assert_eq!(last.materials, every.materials, "{changes:?}");
        }
    }
}
