//! GL_PHONG_WIN in the rasterizer: a lit triangle's eye-space normal, eye position and vertex
//! colour become planes premultiplied by 1/w (perspective-correct, like the colours of smooth
//! shading), and a span loop evaluates the lighting equation at every covered pixel with
//! [`PixelLighting::shade_pixel`]. The loop is monomorphised over the batch's [`PixelKey`].
//!
//! Coverage, depth, facing and every fragment operation are those of the other triangles
//! (the setup is [`setup_triangle`]'s); only where the colour comes from differs. The
//! interpolated normal is renormalised per pixel. A triangle uses the materials in effect at
//! its provoking (last) vertex: glMaterial inside glBegin/glEnd changes them between
//! triangles, not across one.

use super::WindowVertex;
use super::convert::{depth16, depth24, unorm8};
use super::coverage::intersect;
use super::fragment::{
    SpanInputs, depth_passes, depth_usable, fragment_tail, host_has_fma, writable,
};
use super::framebuffer::{Framebuffer, FramebufferRows};
use super::ops;
use super::plan::{FragmentPlan, PixelRect, RasterPlan};
use super::setup::{Plane, SetupTriangle, TrianglePlanes, clip_rect, setup_triangle};
use crate::pipeline::lighting::{PixelKey, PixelLighting};

/// A vertex's per-pixel lighting inputs (zero unless the batch is lit with GL_PHONG_WIN).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PhongAttributes {
    /// Lighting normal in eye space.
    pub normal: [f32; 3],
    /// Eye-space position.
    pub eye: [f32; 3],
    /// The vertex colour as given (for colour material), unclamped.
    pub color: [f32; 4],
    /// The vertex's materials in the batch's [`PixelLighting`].
    pub material: u32,
}

/// The attribute planes of one triangle, premultiplied by 1/w.
#[derive(Clone, Copy, Debug)]
struct PhongPlanes {
    normal: [Plane; 3],
    eye: [Plane; 3],
    color: [Plane; 4],
    material: u32,
    /// The back material and negated normal apply (two-sided lighting, back-facing).
    back: bool,
}

type PhongSpanFn =
    fn(&mut FramebufferRows, &SpanInputs, &PhongPlanes, &PixelLighting, usize, i32, i32);

/// Rasterize a lit GL_PHONG_WIN triangle with the batch's specialised loop.
pub fn draw_triangle(
    fb: &mut Framebuffer,
    plan: &RasterPlan,
    lighting: &PixelLighting,
    v: &[WindowVertex; 3],
) {
    draw_triangle_with(fb, plan, lighting, lighting.key(), v);
}

/// [`draw_triangle`] with an explicit loop key (tests compare the specialised loops with the
/// general one, `specialised: false` and `directional_infinite: false`).
pub fn draw_triangle_with(
    fb: &mut Framebuffer,
    plan: &RasterPlan,
    lighting: &PixelLighting,
    key: PixelKey,
    v: &[WindowVertex; 3],
) {
    let clip = clip_rect(plan, fb.width, fb.height);
    let Some(setup) = setup_triangle(plan, v, clip) else {
        return;
    };
    // The vertex order setup used (v0 and v1 exchanged for the clockwise winding).
    let ccw = setup.front_facing == plan.front_ccw;
    let order = if ccw { [0, 1, 2] } else { [1, 0, 2] };
    let ordered = order.map(|i| &v[i]);
    let planes = TrianglePlanes::new(ordered);
    let plane =
        |f: &dyn Fn(&PhongAttributes) -> f32| planes.plane(ordered.map(|p| f(&p.phong) * p.inv_w));
    let phong = PhongPlanes {
        normal: core::array::from_fn(|i| plane(&|a| a.normal[i])),
        eye: if key.directional_infinite {
            [Plane::default(); 3]
        } else {
            core::array::from_fn(|i| plane(&|a| a.eye[i]))
        },
        color: if key.color_material {
            core::array::from_fn(|i| plane(&|a| a.color[i]))
        } else {
            [Plane::default(); 4]
        },
        material: v[2].phong.material,
        back: !setup.front_facing && lighting.two_side(),
    };
    rasterize(
        &mut fb.all_rows(),
        plan,
        &setup,
        &phong,
        lighting,
        key,
        clip,
    );
}

fn rasterize(
    fb: &mut FramebufferRows,
    plan: &RasterPlan,
    setup: &SetupTriangle,
    phong: &PhongPlanes,
    lighting: &PixelLighting,
    key: PixelKey,
    rect: PixelRect,
) {
    let depth = depth_usable(fb, plan);
    let any_colour = plan.color_mask.iter().any(|&m| m);
    let stencil_writes = plan.fragment.stencil.is_some_and(|s| s.write_mask != 0);
    if !(any_colour || depth && plan.depth_write || stencil_writes) {
        return;
    }
    let Some(area) = writable(fb, rect).and_then(|r| intersect(r, setup.coverage.bounds)) else {
        return;
    };
    let without_stencil;
    let fragment = if plan.fragment.stencil.is_some() && fb.stencil.len() < fb.pixels() {
        without_stencil = FragmentPlan {
            stencil: None,
            ..plan.fragment
        };
        &without_stencil
    } else {
        &plan.fragment
    };
    let inputs = SpanInputs {
        shading: &setup.shading,
        depth_func: plan.depth_func,
        depth_write: plan.depth_write,
        color_mask: plan.color_mask,
        fragment,
        depth,
        stipple: true,
    };
    let span = pick(key, host_has_fma());
    for y in area.y0..area.y1 {
        let (x0, x1) = setup.coverage.row_span(y, area.x0, area.x1);
        if x0 < x1 {
            span(fb, &inputs, phong, lighting, y as usize, x0, x1);
        }
    }
}

/// Pixels `x0..x1` of row `y`. Without alpha or stencil tests the depth test runs first, so
/// hidden pixels are not lit; otherwise the fragment goes through the general tail in Mesa's
/// order.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn span_body<
    const DIRECTIONAL_INFINITE: bool,
    const SPECIALISED: bool,
    const MICROFACET: bool,
    const COLOR_MATERIAL: bool,
    const FUSED: bool,
>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    phong: &PhongPlanes,
    lighting: &PixelLighting,
    y: usize,
    x0: i32,
    x1: i32,
) {
    let s = inputs.shading;
    let ops = inputs.fragment;
    let row = fb.row_start(y);
    let yf = y as f32;
    let gl_row = fb.height - 1 - y;
    let z16 = fb.depth_bits == 16;
    let early_depth = ops.alpha.is_none() && ops.stencil.is_none();
    // The tail after an early depth test must not test again.
    let tail_inputs = SpanInputs {
        depth: inputs.depth && !early_depth,
        ..*inputs
    };
    for x in x0..x1 {
        let index = row + x as usize;
        let xf = x as f32;
        if inputs.stipple
            && let Some(pattern) = &ops.polygon_stipple
            && !ops::stipple_passes(pattern, x, gl_row)
        {
            continue;
        }
        if early_depth && inputs.depth {
            let z = s.z.at::<FUSED>(xf, yf) + s.z_offset;
            let fragment = if z16 { depth16(z) } else { depth24(z) };
            if !depth_passes(inputs.depth_func, fragment, fb.depth[index]) {
                continue;
            }
            if inputs.depth_write {
                fb.depth[index] = fragment;
            }
        }
        let oow = 1.0 / s.inv_w.at::<FUSED>(xf, yf);
        let at = |p: &Plane| p.at::<FUSED>(xf, yf) * oow;
        let normal = [
            at(&phong.normal[0]),
            at(&phong.normal[1]),
            at(&phong.normal[2]),
        ];
        let eye = if DIRECTIONAL_INFINITE {
            [0.0; 3]
        } else {
            [at(&phong.eye[0]), at(&phong.eye[1]), at(&phong.eye[2])]
        };
        let color = if COLOR_MATERIAL {
            phong.color.each_ref().map(at)
        } else {
            [0.0; 4]
        };
        let mut c = lighting
            .shade_pixel::<DIRECTIONAL_INFINITE, SPECIALISED, MICROFACET, COLOR_MATERIAL>(
                phong.material,
                normal,
                eye,
                color,
                phong.back,
            );
        if let Some(fog) = &ops.fog {
            let f = ops::fog_factor(fog, s.fog.at::<FUSED>(xf, yf) * oow);
            ops::apply_fog(fog, &mut c, f);
        }
        let rgba = [unorm8(c[0]), unorm8(c[1]), unorm8(c[2]), unorm8(c[3])];
        fragment_tail::<FUSED>(fb, &tail_inputs, index, xf, yf, z16, rgba);
    }
}

fn span_plain<const DI: bool, const SPECIALISED: bool, const MF: bool, const CM: bool>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    phong: &PhongPlanes,
    lighting: &PixelLighting,
    y: usize,
    x0: i32,
    x1: i32,
) {
    span_body::<DI, SPECIALISED, MF, CM, false>(fb, inputs, phong, lighting, y, x0, x1);
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "fma")]
fn span_fma_inner<const DI: bool, const SPECIALISED: bool, const MF: bool, const CM: bool>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    phong: &PhongPlanes,
    lighting: &PixelLighting,
    y: usize,
    x0: i32,
    x1: i32,
) {
    span_body::<DI, SPECIALISED, MF, CM, true>(fb, inputs, phong, lighting, y, x0, x1);
}

/// The loop with fused plane evaluation, as the other span loops use on an FMA host (so depth
/// and 1/w are the same values as theirs).
#[cfg(target_arch = "x86_64")]
fn span_fma<const DI: bool, const SPECIALISED: bool, const MF: bool, const CM: bool>(
    fb: &mut FramebufferRows,
    inputs: &SpanInputs,
    phong: &PhongPlanes,
    lighting: &PixelLighting,
    y: usize,
    x0: i32,
    x1: i32,
) {
    // SAFETY: only selected after `host_has_fma()` confirmed the CPU supports FMA.
    unsafe { span_fma_inner::<DI, SPECIALISED, MF, CM>(fb, inputs, phong, lighting, y, x0, x1) }
}

fn pick_fused<const DI: bool, const SPECIALISED: bool, const MF: bool, const CM: bool>(
    fused: bool,
) -> PhongSpanFn {
    #[cfg(target_arch = "x86_64")]
    if fused {
        return span_fma::<DI, SPECIALISED, MF, CM>;
    }
    let _ = fused;
    span_plain::<DI, SPECIALISED, MF, CM>
}

fn pick_terms<const DI: bool, const SPECIALISED: bool>(key: PixelKey, fused: bool) -> PhongSpanFn {
    match (key.microfacet, key.color_material) {
        (false, false) => pick_fused::<DI, SPECIALISED, false, false>(fused),
        (false, true) => pick_fused::<DI, SPECIALISED, false, true>(fused),
        (true, false) => pick_fused::<DI, SPECIALISED, true, false>(fused),
        (true, true) => pick_fused::<DI, SPECIALISED, true, true>(fused),
    }
}

/// The loop for `key`. The general loop (not specialised) never assumes directional lights.
fn pick(key: PixelKey, fused: bool) -> PhongSpanFn {
    match (key.specialised, key.directional_infinite) {
        (true, true) => pick_terms::<true, true>(key, fused),
        (true, false) => pick_terms::<false, true>(key, fused),
        (false, _) => pick_terms::<false, false>(key, fused),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::ObjVertex;
    use crate::state::State;
    use crate::state::lighting::{MaterialChange, SpecularModel};

    const SIZE: usize = 48;

    /// xorshift64*.
    struct Rng(u64);

    impl Rng {
        fn unit(&mut self) -> f32 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 40) as f32 / (1u64 << 24) as f32
        }
        fn range(&mut self, lo: f32, hi: f32) -> f32 {
            lo + (hi - lo) * self.unit()
        }
        fn color(&mut self) -> [f32; 4] {
            [self.unit(), self.unit(), self.unit(), self.unit()]
        }
    }

    /// A lit state exercising the terms the key can leave out: which lights, black lights,
    /// zero specular, positional lights, local viewer, two-sided, colour material, the
    /// specular model.
    fn random_state(rng: &mut Rng, variant: u32) -> State {
        let mut state = State::new(SIZE as i32, SIZE as i32);
        let lighting = &mut state.lighting;
        lighting.enabled = true;
        lighting.normalize = variant & 1 != 0;
        let directional = variant & 2 != 0;
        lighting.model.local_viewer = !directional && variant & 4 != 0;
        lighting.model.two_side = variant & 8 != 0;
        lighting.model.separate_specular = variant & 16 != 0;
        if variant & 32 != 0 {
            lighting.color_material.enabled = true;
        }
        if variant & 64 != 0 {
            lighting.model.specular_model = SpecularModel::TorranceSparrow;
        }
        for (i, light) in lighting.lights.iter_mut().enumerate() {
            light.enabled = rng.unit() < 0.5 || i == 0;
            light.ambient = rng.color();
            light.diffuse = if rng.unit() < 0.2 {
                [0.0; 4]
            } else {
                rng.color()
            };
            light.specular = if rng.unit() < 0.3 {
                [0.0; 4]
            } else {
                rng.color()
            };
            let w = if directional || rng.unit() < 0.5 {
                0.0
            } else {
                1.0
            };
            light.position = [rng.range(-2.0, 2.0), rng.range(-2.0, 2.0), 1.0, w];
            if w == 1.0 && rng.unit() < 0.5 {
                light.attenuation = [1.0, rng.unit(), rng.unit()];
            }
        }
        for m in &mut lighting.materials {
            m.diffuse = rng.color();
            m.specular = if rng.unit() < 0.2 {
                [0.0; 4]
            } else {
                rng.color()
            };
            m.shininess = rng.range(0.0, 60.0);
            m.roughness = rng.range(0.05, 0.6);
        }
        state
    }

    /// Window vertices of random lit triangles (identity matrices: NDC is eye space).
    fn triangles(
        rng: &mut Rng,
        lighting: &PixelLighting,
        changes: &[MaterialChange],
    ) -> Vec<WindowVertex> {
        let objects: Vec<ObjVertex> = (0..18)
            .map(|_| ObjVertex {
                position: [
                    rng.range(-1.2, 1.2),
                    rng.range(-1.2, 1.2),
                    rng.range(-0.5, 0.5),
                    1.0,
                ],
                color: rng.color(),
                normal: [
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                    rng.range(0.2, 1.0),
                ],
            })
            .collect();
        let mut window: Vec<WindowVertex> = objects
            .iter()
            .map(|o| WindowVertex {
                x: (o.position[0] + 1.0) * SIZE as f32 / 2.0,
                y: (1.0 - o.position[1]) * SIZE as f32 / 2.0,
                z: (o.position[2] + 1.0) / 2.0,
                inv_w: 1.0,
                ..WindowVertex::default()
            })
            .collect();
        lighting.vertex_inputs(&objects, changes, |i, inputs| {
            window[i].phong = PhongAttributes {
                normal: inputs.normal,
                eye: inputs.eye,
                color: objects[i].color,
                material: inputs.material,
            };
        });
        window
    }

    #[test]
    fn specialised_loops_give_the_general_loops_bytes() {
        let mut rng = Rng(99);
        let mut lit_pixels = 0;
        for variant in 0..128u32 {
            let state = random_state(&mut rng, variant);
            // A glMaterial call inside the batch, from vertex 9 on.
            let changes = [MaterialChange {
                vertex: 9,
                mask: [crate::state::lighting::MATERIAL_DIFFUSE, 0],
                values: rng.color(),
            }];
            let lighting = PixelLighting::new(&state, &changes);
            let key = lighting.key();
            let general = PixelKey {
                directional_infinite: false,
                specialised: false,
                ..key
            };
            let mut fb = Framebuffer::new(SIZE, SIZE, 24, 0);
            let plan = state.raster_plan(&fb);
            let vertices = triangles(&mut rng, &lighting, &changes);
            let mut images = Vec::new();
            for k in [key, general] {
                fb.color.fill([0; 4]);
                fb.depth.fill(u32::MAX);
                for t in vertices.chunks_exact(3) {
                    draw_triangle_with(&mut fb, &plan, &lighting, k, &[t[0], t[1], t[2]]);
                }
                images.push(fb.color.clone());
            }
            assert!(images[0] == images[1], "variant {variant}: {key:?}");
            lit_pixels += images[0].iter().filter(|p| **p != [0; 4]).count();
        }
        assert!(lit_pixels > 128 * SIZE * SIZE / 4, "{lit_pixels}");
    }
}
