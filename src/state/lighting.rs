//! Lighting state: lights, materials, the light model, colour material and the lighting
//! enables, with the spec's defaults. (Being filled in by the lighting work.)

/// glLightModel state.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct LightModel {
    pub two_side: bool,
}

/// All lighting state of a context.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct LightingState {
    /// GL_LIGHTING.
    pub enabled: bool,
    pub model: LightModel,
}

/// A glMaterial call made between glBegin and glEnd, applied from vertex `vertex` on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaterialChange {
    pub vertex: u32,
}

impl LightingState {
    /// Whether the secondary colour carries the specular term (SEPARATE_SPECULAR_COLOR with
    /// lighting on).
    pub fn separate_specular_active(&self) -> bool {
        false
    }
}

impl LightingState {
    /// Make glMaterial calls recorded inside glBegin/glEnd the current material.
    pub fn apply_material_changes(&mut self, changes: &[MaterialChange]) {
        let _ = changes;
    }
}
