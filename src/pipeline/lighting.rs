//! Per-vertex lighting: the GL 1.x lighting equation as Mesa 22.3 evaluates it. (Being
//! filled in by the lighting work.)

use super::{ClipVertex, ObjVertex};
use crate::state::State;
use crate::state::lighting::MaterialChange;

/// Light `vertices` under `state` (GL_LIGHTING is on), writing `color` and `specular` of
/// `out[i]` for each vertex (front and back; back = front unless two-sided).
pub fn light_vertices(state: &State, vertices: &[ObjVertex], material_changes: &[MaterialChange], out: &mut [ClipVertex]) {
    let _ = (state, material_changes);
    for (vertex, out) in vertices.iter().zip(out.iter_mut()) {
        let color = vertex.color.map(|c| c.clamp(0.0, 1.0));
        out.color = [color, color];
    }
}
