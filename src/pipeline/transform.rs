//! The vertex stage, run once per batch over all vertices: object position to clip space with
//! the premultiplied projection × modelview, colours lit or clamped, then each vertex's
//! outcode and window position. Plain loops over flat arrays so they can be vectorised later.

use glam::Mat4;

use super::clip::{ClippedPolygon, UserPlanes, outcode, user_outcode};
use super::viewport::ViewportTransform;
use super::{ClipVertex, ObjVertex, lighting};
use crate::raster::WindowVertex;
use crate::state::State;
use crate::state::lighting::MaterialChange;

/// Per-vertex results of one batch, reused across draws so the steady state never allocates.
#[derive(Clone, Debug, Default)]
pub struct Scratch {
    pub(crate) vertices: Vec<ClipVertex>,
    pub(crate) window: Vec<WindowVertex>,
    pub(crate) outcodes: Vec<u16>,
    pub(crate) polygon: ClippedPolygon,
}

/// The position transform of the fixed-function vertex program: clip = x·C0 + y·C1 + z·C2 +
/// w·C3 with C the columns of P·MV, accumulated left to right with separate multiplies and
/// adds (llvmpipe lowers ffma, so nothing is fused).
#[inline]
pub(crate) fn clip_position(columns: &[[f32; 4]; 4], position: [f32; 4]) -> [f32; 4] {
    let [x, y, z, w] = position;
    let mut clip = [0.0f32; 4];
    for (row, out) in clip.iter_mut().enumerate() {
        let mut sum = x * columns[0][row];
        sum += y * columns[1][row];
        sum += z * columns[2][row];
        sum += w * columns[3][row];
        *out = sum;
    }
    clip
}

/// The matrix Mesa premultiplies on the CPU for the position transform (P · MV, in f32).
pub(crate) fn model_view_projection(state: &State) -> Mat4 {
    *state.matrices.projection() * *state.matrices.modelview()
}

/// Clamp a colour to [0, 1] per component; NaN becomes 0 rather than travelling on.
#[inline]
fn clamp_color(color: [f32; 4]) -> [f32; 4] {
    color.map(|c| if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) })
}

/// Run the vertex stage over `vertices` into `scratch`; returns the OR of all outcodes
/// (non-zero when some vertex lies outside the view volume, which sends the whole batch through
/// the draw module's pipeline in Mesa).
pub(crate) fn run(
    state: &State,
    vertices: &[ObjVertex],
    material_changes: &[MaterialChange],
    viewport: &ViewportTransform,
    user_planes: &(UserPlanes, u8),
    scratch: &mut Scratch,
) -> u16 {
    let columns = model_view_projection(state).to_cols_array_2d();

    scratch.vertices.clear();
    scratch
        .vertices
        .extend(vertices.iter().map(|vertex| ClipVertex {
            clip: clip_position(&columns, vertex.position),
            color: [[0.0; 4]; 2],
            specular: [[0.0; 4]; 2],
        }));

    if state.lighting.enabled {
        lighting::light_vertices(state, vertices, material_changes, &mut scratch.vertices);
    } else {
        for (out, vertex) in scratch.vertices.iter_mut().zip(vertices) {
            let color = clamp_color(vertex.color);
            out.color = [color, color];
        }
    }

    scratch.outcodes.clear();
    let (planes, enabled) = user_planes;
    if *enabled == 0 {
        scratch
            .outcodes
            .extend(scratch.vertices.iter().map(|vertex| outcode(vertex.clip)));
    } else {
        scratch.outcodes.extend(
            scratch
                .vertices
                .iter()
                .map(|vertex| outcode(vertex.clip) | user_outcode(vertex.clip, planes, *enabled)),
        );
    }

    scratch.window.clear();
    scratch.window.extend(scratch.vertices.iter().map(|vertex| {
        let [x, y, z, inv_w] = viewport.window_fused(vertex.clip);
        WindowVertex {
            x,
            y,
            z,
            inv_w,
            color: vertex.color,
            specular: vertex.specular,
            fog: 0.0,
            phong: Default::default(),
        }
    }));
    if state.caps.fog {
        fog_coordinates(state, vertices, &mut scratch.window);
    }

    scratch.outcodes.iter().fold(0, |any, &code| any | code)
}

/// GL_PHONG_WIN's per-pixel lighting inputs of each vertex (lighting normal, eye position,
/// materials) and its colour as given, for colour material.
pub(crate) fn per_pixel_inputs(
    lighting: &lighting::PixelLighting,
    vertices: &[ObjVertex],
    material_changes: &[MaterialChange],
    window: &mut [WindowVertex],
) {
    lighting.vertex_inputs(vertices, material_changes, |i, inputs| {
        window[i].phong = crate::raster::phong::PhongAttributes {
            normal: inputs.normal,
            eye: inputs.eye,
            color: vertices[i].color,
            material: inputs.material,
        };
    });
}

/// The fixed-function vertex program's fog coordinate: |z_eye|, z_eye being the dot product
/// of the position with the modelview's third row, left to right (GL_FRAGMENT_DEPTH; a
/// glFogCoord source is 0, the current fog coordinate we do not track).
fn fog_coordinates(state: &State, vertices: &[ObjVertex], window: &mut [WindowVertex]) {
    if state.fragment.fog.coord_src != crate::enums::GL_FRAGMENT_DEPTH {
        return;
    }
    let m = state.matrices.modelview().to_cols_array();
    for (out, vertex) in window.iter_mut().zip(vertices) {
        let [x, y, z, w] = vertex.position;
        let eye_z = x * m[2] + y * m[6] + z * m[10] + w * m[14];
        out.fog = eye_z.abs();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::matrix;

    const NONE: (UserPlanes, u8) = (super::super::clip::NO_PLANES, 0);

    #[test]
    fn position_transform_is_column_accumulation() {
        let m = matrix::translation(1.0, 2.0, 3.0) * matrix::scaling(2.0, 3.0, 4.0);
        let clip = clip_position(&m.to_cols_array_2d(), [1.0, 1.0, 1.0, 1.0]);
        assert_eq!(clip, [3.0, 5.0, 7.0, 1.0]);
    }

    #[test]
    fn position_transform_does_not_fuse() {
        // x*c0 rounds before the add: 1+2^-12 squared is not representable.
        let e = 1.0 + f32::EPSILON * 2048.0;
        let columns = [
            [e, 0.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0, 0.0],
            [0.0; 4],
            [0.0; 4],
        ];
        let clip = clip_position(&columns, [e, 1.0 + 2.0 * f32::EPSILON * 2048.0, 0.0, 0.0]);
        let separate = (e * e) - (1.0 + 2.0 * f32::EPSILON * 2048.0);
        assert_eq!(clip[0], separate);
    }

    #[test]
    fn unlit_colours_are_clamped_into_both_faces() {
        let state = State::new(8, 8);
        let viewport = ViewportTransform::new(&state.viewport, state.depth_range, 8);
        let mut scratch = Scratch::default();
        let vertex = ObjVertex {
            position: [0.0, 0.0, 0.0, 1.0],
            color: [2.0, -1.0, 0.5, f32::NAN],
            normal: [0.0; 3],
        };
        let any = run(&state, &[vertex], &[], &viewport, &NONE, &mut scratch);
        assert_eq!(any, 0);
        let expected = [1.0, 0.0, 0.5, 0.0];
        assert_eq!(scratch.vertices[0].color, [expected, expected]);
        assert_eq!(scratch.window[0].color, [expected, expected]);
        assert_eq!(scratch.window[0].specular, [[0.0; 4]; 2]);
        assert_eq!(
            (
                scratch.window[0].x,
                scratch.window[0].y,
                scratch.window[0].z
            ),
            (4.0, 4.0, 0.5)
        );
    }

    #[test]
    fn outcodes_are_ored_over_the_batch() {
        let state = State::new(8, 8);
        let viewport = ViewportTransform::new(&state.viewport, state.depth_range, 8);
        let mut scratch = Scratch::default();
        let inside = ObjVertex {
            position: [0.5, 0.5, 0.0, 1.0],
            color: [1.0; 4],
            normal: [0.0; 3],
        };
        let right = ObjVertex {
            position: [2.0, 0.0, 0.0, 1.0],
            ..inside
        };
        assert_eq!(
            run(
                &state,
                &[inside, inside],
                &[],
                &viewport,
                &NONE,
                &mut scratch
            ),
            0
        );
        assert_ne!(
            run(
                &state,
                &[inside, right],
                &[],
                &viewport,
                &NONE,
                &mut scratch
            ),
            0
        );
        assert_eq!(scratch.outcodes, vec![0, 1]);
    }
}
