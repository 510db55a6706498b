//! The specialised per-vertex lighting loop of `shade` ([`crate::pipeline::lighting`]) for
//! many vertices at a time: eight with AVX2 (`lanes8`) and sixteen with AVX-512 (`lanes16`),
//! the vertices of a batch in structure-of-arrays form, every lane going through the scalar
//! code's IEEE operations in the same order (separate multiplies and adds, never fused; IEEE
//! division and square root; the same flushes of denormals, polynomial steps, selects and
//! clamps), so every lane gives the scalar loop's bits. Material changes inside the batch give
//! the lanes of a chunk their own vertex's terms; colour material feeds per-lane light products.
//!
//! Both widths are one source (`lighting_loops!`) over a few primitives each defines. Sixteen
//! lanes are not more arithmetic per cycle than eight on a host that splits 512-bit operations
//! in two, but a light's long chain of dependent steps (square roots, divisions, the pow's
//! polynomials) then covers twice the vertices: the eight-lane loop waits on those chains.

use std::arch::x86_64::*;

use super::{EXP2_COEFFS, FaceTerms, LOG2_COEFFS, Prepared, PreparedLight, face_terms, rgb};
use crate::pipeline::{ClipVertex, ObjVertex};
use crate::simd::transpose;
use crate::state::lighting::{
    MATERIAL_AMBIENT, MATERIAL_DIFFUSE, MATERIAL_EMISSION, MATERIAL_SPECULAR, MAX_LIGHTS,
    MaterialChange,
};

pub(crate) use lanes8::exp2;

/// Light `vertices` as `shade::<DIRECTIONAL_INFINITE, TWO_SIDE, true>` does: sixteen lanes a
/// step where the batch fills more than eight and the draw takes 512-bit vectors
/// ([`crate::simd::wide_float_vectors`]), else eight.
///
/// # Safety
/// The host must have AVX2 ([`super::simd_available`]).
pub(super) unsafe fn light(
    p: &Prepared,
    vertices: &[ObjVertex],
    changes: &[MaterialChange],
    out: &mut [ClipVertex],
) {
    let sixteen = vertices.len() > lanes8::LANES
        && crate::simd::wide_float_vectors(usize::from(p.plan.enabled_count));
    // SAFETY: the caller checked AVX2 (`light_lanes` checks AVX-512).
    unsafe { light_lanes(p, vertices, changes, out, sixteen) }
}

/// [`light`] with the lane count chosen: sixteen when `sixteen` and the host can (tests run
/// both widths on every batch length).
///
/// # Safety
/// As for [`light`].
pub(super) unsafe fn light_lanes(
    p: &Prepared,
    vertices: &[ObjVertex],
    changes: &[MaterialChange],
    out: &mut [ClipVertex],
    sixteen: bool,
) {
    if sixteen && crate::simd::avx512() {
        // A last chunk of at most eight vertices takes the eight-lane loop, half the work of
        // a sixteen-lane step. Each vertex's colours depend only on its own inputs and the
        // prepared constants, so the parts give the whole batch's bits; with glMaterial
        // calls inside the batch the materials carry from part to part, so such batches stay
        // whole.
        let n = vertices.len().min(out.len());
        let tail = n % lanes16::LANES;
        let split = if changes.is_empty() && tail > 0 && tail <= lanes8::LANES {
            n - tail
        } else {
            n
        };
        let (head_in, tail_in) = vertices[..n].split_at(split);
        let (head_out, tail_out) = out[..n].split_at_mut(split);
        // SAFETY: `crate::simd::avx512()` confirmed AVX2, AVX-512F and AVX-512VL.
        unsafe { lanes16::light(p, head_in, changes, head_out) };
        if !tail_in.is_empty() {
            // SAFETY: AVX2, as above.
            unsafe { lanes8::light(p, tail_in, changes, tail_out) };
        }
    } else {
        // SAFETY: the caller checked AVX2.
        unsafe { lanes8::light(p, vertices, changes, out) }
    }
}

/// The lighting loop and its helpers over the lane width's primitives (`V`, `M`, `LANES`,
/// the arithmetic, comparisons, selects, `load` and `store` of the enclosing module),
/// compiled for `$features`.
macro_rules! lighting_loops {
    ($features:literal, $detect:expr) => {
        type V3 = [V; 3];

        #[target_feature(enable = $features)]
        #[inline]
        fn splat3(v: [f32; 3]) -> V3 {
            [splat(v[0]), splat(v[1]), splat(v[2])]
        }

        /// `f32::clamp(x, lo, hi)`: MAXPS/MINPS return their second operand when either is NaN, so
        /// a NaN `x` passes through as in the scalar clamp.
        #[target_feature(enable = $features)]
        #[inline]
        fn clamp(x: V, lo: f32, hi: f32) -> V {
            min(splat(hi), max(splat(lo), x))
        }

        /// `ftz` of a square (never negative, as (-0)² = +0): a denormal becomes +0.
        #[target_feature(enable = $features)]
        #[inline]
        fn ftz_square(x: V) -> V {
            zero_where(lt(x, splat(f32::MIN_POSITIVE)), x)
        }

        #[target_feature(enable = $features)]
        #[inline]
        fn dot3(a: V3, b: V3) -> V {
            add(add(mul(a[0], b[0]), mul(a[1], b[1])), mul(a[2], b[2]))
        }

        #[target_feature(enable = $features)]
        #[inline]
        fn scale3(v: V3, s: V) -> V3 {
            [mul(v[0], s), mul(v[1], s), mul(v[2], s)]
        }

        #[target_feature(enable = $features)]
        #[inline]
        fn sub3(a: V3, b: V3) -> V3 {
            [sub(a[0], b[0]), sub(a[1], b[1]), sub(a[2], b[2])]
        }

        /// `a * s + acc`, unfused.
        #[target_feature(enable = $features)]
        #[inline]
        fn mad3(a: &V3, s: V, acc: V3) -> V3 {
            [
                add(mul(a[0], s), acc[0]),
                add(mul(a[1], s), acc[1]),
                add(mul(a[2], s), acc[2]),
            ]
        }

        #[target_feature(enable = $features)]
        #[inline]
        fn add3(a: &V3, b: V3) -> V3 {
            [add(a[0], b[0]), add(a[1], b[1]), add(a[2], b[2])]
        }

        /// The scalar `rsq`: IEEE 1/sqrt(|x|).
        #[target_feature(enable = $features)]
        #[inline]
        fn rsq(x: V) -> V {
            div(splat(1.0), sqrt(abs(x)))
        }

        #[target_feature(enable = $features)]
        #[inline]
        fn ftz3(v: V3) -> V3 {
            [ftz(v[0]), ftz(v[1]), ftz(v[2])]
        }

        /// The scalar `dot_self_ftz` of an already flushed `v`. Flushing `v` again changes nothing,
        /// and the flushes of the partial sums are left out: a sum of two flushed squares is zero,
        /// at least `MIN_POSITIVE`, inf or NaN, never denormal.
        #[target_feature(enable = $features)]
        #[inline]
        fn dot_self_flushed(v: V3) -> V {
            let [x, y, z] = v;
            add(
                add(ftz_square(mul(x, x)), ftz_square(mul(y, y))),
                ftz_square(mul(z, z)),
            )
        }

        #[target_feature(enable = $features)]
        #[inline]
        fn normalize_gpu(v: V3) -> V3 {
            let v = ftz3(v);
            scale3(v, rsq(dot_self_flushed(v)))
        }

        /// The scalar `polynomial`: even and odd coefficients in two Horner chains in x².
        #[target_feature(enable = $features)]
        #[inline]
        fn polynomial<const N: usize>(x: V, coeffs: &[f32; N]) -> V {
            let x2 = mul(x, x);
            let (mut even, mut odd): (Option<V>, Option<V>) = (None, None);
            for i in (0..N).rev() {
                let slot = if i % 2 == 0 { &mut even } else { &mut odd };
                *slot = Some(match *slot {
                    Some(acc) => add(splat(coeffs[i]), mul(x2, acc)),
                    None => splat(coeffs[i]),
                });
            }
            match (odd, even) {
                (Some(o), Some(e)) => add(mul(o, x), e),
                (None, Some(e)) => e,
                _ => zero(),
            }
        }

        /// [`crate::pipeline::lighting`]'s `exp2_llvmpipe` per lane.
        #[target_feature(enable = $features)]
        #[inline]
        pub(crate) fn exp2(x: V) -> V {
            let c = clamp(x, -126.99999, 128.0);
            let ipart = floor(c);
            let fpart = sub(c, ipart);
            let r = mul(power_of_two(ipart), polynomial(fpart, &EXP2_COEFFS));
            select(is_nan(x), x, r)
        }

        /// [`crate::pipeline::lighting`]'s `log2_llvmpipe` per lane.
        #[target_feature(enable = $features)]
        #[inline]
        pub(super) fn log2(x: V) -> V {
            let (mantissa, exponent, no_exponent) = mantissa_exponent(x);
            let one = splat(1.0);
            let y = div(sub(mantissa, one), add(mantissa, one));
            let z = mul(y, y);
            let mut r = add(mul(y, polynomial(z, &LOG2_COEFFS)), exponent);
            // Zero and denormal inputs (exponent field 0), then +inf, then NaN and negatives.
            r = select(no_exponent, splat(f32::NEG_INFINITY), r);
            r = select(eq(x, splat(f32::INFINITY)), splat(f32::INFINITY), r);
            select(either(is_nan(x), lt(x, zero())), splat(f32::NAN), r)
        }

        /// [`crate::pipeline::lighting`]'s `pow_llvmpipe` per lane.
        #[target_feature(enable = $features)]
        #[inline]
        pub(super) fn pow(x: V, y: V) -> V {
            let r = exp2(mul(log2(x), y));
            zero_where(eq(x, zero()), r)
        }

        /// The scalar `lit`.
        #[target_feature(enable = $features)]
        #[inline]
        fn lit(x: V, y: V, w: V) -> (V, V) {
            let diffuse = lit_diffuse(x);
            let dark = ge(zero(), x);
            // All lanes facing away: every specular coefficient is the select's +0, skip the pow.
            if all_lanes(dark) {
                return (diffuse, zero());
            }
            let base = and_mask(gt(y, zero()), y);
            let specular = pow(base, clamp(w, -128.0, 128.0));
            (diffuse, zero_where(dark, specular))
        }

        #[target_feature(enable = $features)]
        #[inline]
        fn lit_diffuse(x: V) -> V {
            and_mask(gt(x, zero()), x)
        }

        /// The scalar `clamp01`: [0, 1], -0 to +0, NaN to 1.
        #[target_feature(enable = $features)]
        #[inline]
        fn clamp01(c: V) -> V {
            let one = splat(1.0);
            let r = min(max(c, zero()), one);
            select(is_nan(c), one, r)
        }

        /// One face's products and scene colour broadcast (or per lane under colour material).
        #[derive(Clone, Copy)]
        struct LaneFace {
            /// `[slot][ambient, diffuse, specular]`, filled for the active lights.
            products: [[V3; 3]; MAX_LIGHTS],
            scene: [V; 4],
            shininess: V,
        }

        impl LaneFace {
            /// `terms` broadcast (every slot, so nothing needs clearing first).
            #[target_feature(enable = $features)]
            #[inline]
            fn new(terms: &FaceTerms) -> LaneFace {
                LaneFace {
                    products: core::array::from_fn(|i| {
                        core::array::from_fn(|k| splat3(terms.products[i][k]))
                    }),
                    scene: core::array::from_fn(|c| splat(terms.scene[c])),
                    shininess: splat(terms.shininess),
                }
            }

            /// Broadcast `terms` in place (the active lights' products only).
            #[target_feature(enable = $features)]
            #[inline]
            fn set(&mut self, terms: &FaceTerms, active: &[u8]) {
                for &i in active {
                    let i = i as usize;
                    for (lanes, product) in self.products[i].iter_mut().zip(&terms.products[i]) {
                        *lanes = splat3(*product);
                    }
                }
                for (lanes, &c) in self.scene.iter_mut().zip(&terms.scene) {
                    *lanes = splat(c);
                }
                self.shininess = splat(terms.shininess);
            }
        }

        /// One face's terms lane by lane, for a chunk whose vertices have different materials
        /// (glMaterial between its vertices): each lane holds the scalar terms of its vertex's
        /// material, so each lane computes what a run of that one vertex would.
        #[derive(Clone, Copy)]
        struct FaceLanes {
            products: [[[[f32; LANES]; 3]; 3]; MAX_LIGHTS],
            scene: [[f32; LANES]; 4],
            shininess: [f32; LANES],
            /// The material's ambient and emission (what colour material leaves untracked).
            ambient: [[f32; LANES]; 3],
            emission: [[f32; LANES]; 3],
        }

        impl FaceLanes {
            const ZERO: FaceLanes = FaceLanes {
                products: [[[[0.0; LANES]; 3]; 3]; MAX_LIGHTS],
                scene: [[0.0; LANES]; 4],
                shininess: [0.0; LANES],
                ambient: [[0.0; LANES]; 3],
                emission: [[0.0; LANES]; 3],
            };

            /// Lane `lane` from `terms` of `material` (the active lights' products only).
            #[inline]
            fn set_lane(
                &mut self,
                lane: usize,
                terms: &FaceTerms,
                material: &crate::state::lighting::Material,
                active: &[u8],
            ) {
                for &i in active {
                    let i = i as usize;
                    for (lanes, product) in self.products[i].iter_mut().zip(&terms.products[i]) {
                        for (channel, &value) in lanes.iter_mut().zip(product) {
                            channel[lane] = value;
                        }
                    }
                }
                for c in 0..4 {
                    self.scene[c][lane] = terms.scene[c];
                }
                self.shininess[lane] = terms.shininess;
                let (ambient, emission) = (rgb(material.ambient), rgb(material.emission));
                for c in 0..3 {
                    self.ambient[c][lane] = ambient[c];
                    self.emission[c][lane] = emission[c];
                }
            }
        }

        #[target_feature(enable = $features)]
        #[inline]
        fn lanes_of3(values: &[[f32; LANES]; 3]) -> V3 {
            [
                lanes_of(&values[0]),
                lanes_of(&values[1]),
                lanes_of(&values[2]),
            ]
        }

        impl LaneFace {
            /// The terms of `lanes` (the active lights' products only).
            #[target_feature(enable = $features)]
            #[inline]
            fn set_lanes(&mut self, lanes: &FaceLanes, active: &[u8]) {
                for &i in active {
                    let i = i as usize;
                    for (k, product) in self.products[i].iter_mut().enumerate() {
                        *product = lanes_of3(&lanes.products[i][k]);
                    }
                }
                for (c, scene) in self.scene.iter_mut().enumerate() {
                    *scene = lanes_of(&lanes.scene[c]);
                }
                self.shininess = lanes_of(&lanes.shininess);
            }
        }

        /// One chunk's inputs in structure-of-arrays form.
        pub(super) struct Lanes {
            pub(super) position: [V; 4],
            pub(super) normal: V3,
            pub(super) color: [V; 4],
        }

        /// Up to `LANES` vertices gathered lane by lane (missing lanes are zero and their
        /// results dropped): a batch's last, partial chunk.
        #[target_feature(enable = $features)]
        #[inline]
        fn gather(vertices: &[ObjVertex]) -> Lanes {
            let mut soa = [[0.0f32; LANES]; 11];
            for (lane, v) in vertices.iter().enumerate() {
                for k in 0..4 {
                    soa[k][lane] = v.position[k];
                    soa[4 + k][lane] = v.color[k];
                }
                for k in 0..3 {
                    soa[8 + k][lane] = v.normal[k];
                }
            }
            let at = |k: usize| lanes_of(&soa[k]);
            Lanes {
                position: [at(0), at(1), at(2), at(3)],
                color: [at(4), at(5), at(6), at(7)],
                normal: [at(8), at(9), at(10)],
            }
        }

        /// Light `vertices` as `shade::<DIRECTIONAL_INFINITE, TWO_SIDE, true>` does.
        ///
        /// # Safety
        /// The host must have the features this module is compiled for.
        pub(super) unsafe fn light(
            p: &Prepared,
            vertices: &[ObjVertex],
            changes: &[MaterialChange],
            out: &mut [ClipVertex],
        ) {
            // SAFETY: the caller checked the features.
            unsafe {
                match (p.plan.directional_infinite, p.plan.two_side) {
                    (true, false) => run::<true, false>(p, vertices, changes, out),
                    (true, true) => run::<true, true>(p, vertices, changes, out),
                    (false, false) => run::<false, false>(p, vertices, changes, out),
                    (false, true) => run::<false, true>(p, vertices, changes, out),
                }
            }
        }

        #[target_feature(enable = $features)]
        fn run<const DIRECTIONAL_INFINITE: bool, const TWO_SIDE: bool>(
            p: &Prepared,
            vertices: &[ObjVertex],
            changes: &[MaterialChange],
            out: &mut [ClipVertex],
        ) {
            let plan = &p.plan;
            let n = vertices.len().min(out.len());
            let varying = plan.varying[0] != 0 || (TWO_SIDE && plan.varying[1] != 0);
            let active = &plan.active[..plan.active_count as usize];
            let enabled = &plan.enabled[..plan.enabled_count as usize];
            let color_mask = [
                if varying { p.color_mask[0] } else { 0 },
                if varying && TWO_SIDE {
                    p.color_mask[1]
                } else {
                    0
                },
            ];
            let needs_eye = !DIRECTIONAL_INFINITE && plan.needs_eye_position;
            let any_color = color_mask != [0, 0];
            let mut materials = p.materials;
            let sides = if TWO_SIDE { 2 } else { 1 };
            let mut faces = [LaneFace::new(&p.faces[0]), LaneFace::new(&p.faces[1])];
            // Per-lane terms, for chunks with a material change between their vertices (set up at
            // the first such chunk: most batches have none).
            let mut staged: Option<[FaceLanes; 2]> = None;
            let mut next_change = 0usize;
            // The faces hold other terms than `materials`' broadcast (at the start, after a change or
            // a per-lane chunk).
            let mut stale = true;
            let mut chunk = 0usize;
            while chunk < n {
                let count = (n - chunk).min(LANES);
                let mut per_lane = false;
                if varying {
                    stale |= MaterialChange::apply_through(
                        changes,
                        &mut next_change,
                        chunk,
                        &mut materials,
                    );
                    per_lane = next_change < changes.len()
                        && (changes[next_change].vertex as usize) < chunk + count;
                    if per_lane {
                        // Each lane takes the material its vertex is specified with: the changes up
                        // to and including its index.
                        let staged = staged.get_or_insert([FaceLanes::ZERO; 2]);
                        for lane in 0..count {
                            MaterialChange::apply_through(
                                changes,
                                &mut next_change,
                                chunk + lane,
                                &mut materials,
                            );
                            for f in 0..sides {
                                let terms =
                                    face_terms(&materials[f], p.model_ambient, &p.lights, enabled);
                                staged[f].set_lane(lane, &terms, &materials[f], active);
                            }
                        }
                        for f in 0..sides {
                            faces[f].set_lanes(&staged[f], active);
                        }
                        stale = true;
                    } else if stale {
                        for (face, material) in faces.iter_mut().zip(&materials).take(sides) {
                            face.set(
                                &face_terms(material, p.model_ambient, &p.lights, enabled),
                                active,
                            );
                        }
                        stale = false;
                    }
                }
                let lanes = load(&vertices[chunk..chunk + count], needs_eye, any_color);
                for f in 0..2 {
                    if color_mask[f] != 0 {
                        let untracked = staged.as_ref().filter(|_| per_lane).map(|s| &s[f]);
                        color_material(
                            p,
                            &materials[f],
                            untracked,
                            color_mask[f],
                            &lanes,
                            &mut faces[f],
                        );
                    }
                }
                let result = shade_lanes::<DIRECTIONAL_INFINITE, TWO_SIDE>(p, &faces, &lanes);
                store(
                    &result,
                    TWO_SIDE,
                    plan.separate_specular,
                    &mut out[chunk..chunk + count],
                );
                chunk += count;
            }
        }

        /// The colour-material attributes of one face taken from the lanes' colours, as
        /// `face_terms` computes them from a material whose tracked attributes are the colour.
        #[target_feature(enable = $features)]
        #[inline]
        fn color_material(
            p: &Prepared,
            material: &crate::state::lighting::Material,
            per_lane: Option<&FaceLanes>,
            mask: u8,
            lanes: &Lanes,
            face: &mut LaneFace,
        ) {
            let color = [lanes.color[0], lanes.color[1], lanes.color[2]];
            let plan = &p.plan;
            for &i in &plan.active[..plan.active_count as usize] {
                let light: &PreparedLight = &p.lights[i as usize];
                for (k, bit) in [MATERIAL_AMBIENT, MATERIAL_DIFFUSE, MATERIAL_SPECULAR]
                    .into_iter()
                    .enumerate()
                {
                    if mask & bit != 0 {
                        let c = light.colors[k];
                        face.products[i as usize][k] = [
                            mul(splat(c[0]), color[0]),
                            mul(splat(c[1]), color[1]),
                            mul(splat(c[2]), color[2]),
                        ];
                    }
                }
            }
            if mask & (MATERIAL_AMBIENT | MATERIAL_EMISSION) != 0 {
                // The untracked one is the material's, lane by lane in a per-lane chunk.
                let ambient = if mask & MATERIAL_AMBIENT != 0 {
                    color
                } else if let Some(staged) = per_lane {
                    lanes_of3(&staged.ambient)
                } else {
                    splat3(rgb(material.ambient))
                };
                let emission = if mask & MATERIAL_EMISSION != 0 {
                    color
                } else if let Some(staged) = per_lane {
                    lanes_of3(&staged.emission)
                } else {
                    splat3(rgb(material.emission))
                };
                let model = splat3(p.model_ambient);
                for c in 0..3 {
                    face.scene[c] = add(mul(model[c], ambient[c]), emission[c]);
                }
            }
            if mask & MATERIAL_DIFFUSE != 0 {
                face.scene[3] = lanes.color[3];
            }
        }

        /// Per-lane results: `[front, back]` colour and specular, rgba.
        pub(super) struct Shaded {
            pub(super) color: [[V; 4]; 2],
            pub(super) specular: [[V; 4]; 2],
        }

        #[target_feature(enable = $features)]
        #[inline]
        fn shade_lanes<const DIRECTIONAL_INFINITE: bool, const TWO_SIDE: bool>(
            p: &Prepared,
            faces: &[LaneFace; 2],
            lanes: &Lanes,
        ) -> Shaded {
            let plan = &p.plan;
            let inv = &p.normal_matrix;
            let m = &p.modelview;
            let one = splat(1.0);

            let n_in = lanes.normal;
            let mut normal = if plan.object_space {
                n_in
            } else {
                let row = |a: usize| {
                    add(
                        add(mul(n_in[0], splat(inv[a])), mul(n_in[1], splat(inv[a + 1]))),
                        mul(n_in[2], splat(inv[a + 2])),
                    )
                };
                [row(0), row(3), row(6)]
            };
            if plan.normalize {
                normal = normalize_gpu(normal);
            } else if plan.rescale {
                normal = scale3(normal, splat(p.normal_scale));
            }

            let needs_eye = !DIRECTIONAL_INFINITE && plan.needs_eye_position;
            let (eye, eye_hat) = if needs_eye {
                let [x, y, z, w] = lanes.position;
                let row = |r: usize| {
                    add(
                        add(
                            add(mul(x, splat(m[r])), mul(y, splat(m[4 + r]))),
                            mul(z, splat(m[8 + r])),
                        ),
                        mul(w, splat(m[12 + r])),
                    )
                };
                let eye = [row(0), row(1), row(2)];
                (
                    eye,
                    if plan.local_viewer {
                        normalize_gpu(eye)
                    } else {
                        [zero(); 3]
                    },
                )
            } else {
                ([zero(); 3], [zero(); 3])
            };

            let sides = if TWO_SIDE { 2 } else { 1 };
            let mut color = [
                [faces[0].scene[0], faces[0].scene[1], faces[0].scene[2]],
                [faces[1].scene[0], faces[1].scene[1], faces[1].scene[2]],
            ];
            let mut specular = [[zero(); 3]; 2];

            for &slot in &plan.active[..plan.active_count as usize] {
                let i = slot as usize;
                let light = &p.lights[i];
                let directional = DIRECTIONAL_INFINITE || light.directional;

                let mut att: Option<V> = None;
                let vp = if directional {
                    splat3(light.vp_or_position)
                } else {
                    let v = ftz3(sub3(splat3(light.vp_or_position), eye));
                    let r = rsq(dot_self_flushed(v));
                    if light.distance_attenuation {
                        let d = div(one, r);
                        let k = light.attenuation;
                        let sum = add(
                            add(mul(splat(k[0]), mul(r, d)), mul(splat(k[1]), d)),
                            mul(splat(k[2]), mul(d, d)),
                        );
                        att = Some(div(one, sum));
                    }
                    scale3(v, r)
                };
                if light.spot {
                    let s = dot3(
                        [neg(vp[0]), neg(vp[1]), neg(vp[2])],
                        splat3(light.spot_direction),
                    );
                    let inside = lt(splat(light.cos_cutoff), s);
                    // All lanes outside the cone: the select gives +0 everywhere, skip the pow.
                    let spot = if no_lanes(inside) {
                        zero()
                    } else {
                        and_mask(inside, pow(abs(s), splat(light.spot_exponent)))
                    };
                    att = Some(match att {
                        Some(distance) => mul(distance, spot),
                        None => spot,
                    });
                }

                let n_dot_vp = dot3(normal, vp);
                let specular_needed = !light.skip_specular;
                let n_dot_h = if plan.shininess_zero || !specular_needed {
                    zero()
                } else {
                    let h = if plan.local_viewer {
                        normalize_gpu(sub3(vp, eye_hat))
                    } else if directional {
                        splat3(light.half)
                    } else {
                        normalize_gpu([add(vp[0], zero()), add(vp[1], zero()), add(vp[2], one)])
                    };
                    dot3(normal, h)
                };

                for side in 0..sides {
                    let (x, y, w) = if side == 0 {
                        if plan.shininess_zero {
                            (n_dot_vp, n_dot_vp, n_dot_vp)
                        } else {
                            (n_dot_vp, n_dot_h, faces[0].shininess)
                        }
                    } else if plan.shininess_zero {
                        let m = neg(n_dot_vp);
                        (m, m, m)
                    } else {
                        (neg(n_dot_vp), neg(n_dot_h), faces[1].shininess)
                    };
                    let products = &faces[side].products[i];
                    let (mut diffuse_coef, mut specular_coef);
                    match att {
                        Some(a) => {
                            (diffuse_coef, specular_coef) = if specular_needed {
                                lit(x, y, w)
                            } else {
                                (lit_diffuse(x), zero())
                            };
                            diffuse_coef = mul(diffuse_coef, a);
                            specular_coef = mul(specular_coef, a);
                            color[side] = mad3(&products[0], a, color[side]);
                        }
                        None => {
                            if plan.shininess_zero {
                                diffuse_coef = lit_diffuse(x);
                                specular_coef = and_mask(lt(zero(), x), one);
                            } else if specular_needed {
                                (diffuse_coef, specular_coef) = lit(x, y, w);
                            } else {
                                (diffuse_coef, specular_coef) = (lit_diffuse(x), zero());
                            }
                            color[side] = add3(&products[0], color[side]);
                        }
                    }
                    color[side] = mad3(&products[1], diffuse_coef, color[side]);
                    if specular_needed {
                        if plan.separate_specular {
                            specular[side] = mad3(&products[2], specular_coef, specular[side]);
                        } else {
                            color[side] = mad3(&products[2], specular_coef, color[side]);
                        }
                    }
                }
            }

            let finish =
                |c: V3, alpha: V| [clamp01(c[0]), clamp01(c[1]), clamp01(c[2]), clamp01(alpha)];
            let front = finish(color[0], faces[0].scene[3]);
            let back = if TWO_SIDE {
                finish(color[1], faces[1].scene[3])
            } else {
                front
            };
            let (front_specular, back_specular) = if plan.separate_specular {
                let f = finish(specular[0], one);
                (
                    f,
                    if TWO_SIDE {
                        finish(specular[1], one)
                    } else {
                        f
                    },
                )
            } else {
                ([zero(); 4], [zero(); 4])
            };
            Shaded {
                color: [front, back],
                specular: [front_specular, back_specular],
            }
        }

        #[cfg(test)]
        mod tests {
            use super::*;

            /// Inputs: random bit patterns (every class: NaN, inf, denormal, negative) plus the
            /// values around the clamps and zero.
            fn inputs() -> Vec<f32> {
                let mut x = 0x1234_5678_9abc_def0u64;
                let mut values: Vec<f32> = (0..40_000)
                    .map(|i| {
                        x ^= x << 13;
                        x ^= x >> 7;
                        x ^= x << 17;
                        let bits = (x >> 32) as u32;
                        // Half of them in the range the lighting code sees.
                        if i % 2 == 0 {
                            f32::from_bits(bits)
                        } else {
                            (bits as f32 / u32::MAX as f32) * 300.0 - 150.0
                        }
                    })
                    .collect();
                values.extend([
                    0.0,
                    -0.0,
                    1.0,
                    -126.99999,
                    -127.0,
                    -127.5,
                    128.0,
                    128.5,
                    f32::MIN_POSITIVE,
                    1e-40,
                    -1e-40,
                    f32::INFINITY,
                    f32::NEG_INFINITY,
                    f32::NAN,
                    f32::MAX,
                ]);
                values
            }

            fn same(a: f32, b: f32) -> bool {
                a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
            }

            fn lanes(f: impl Fn(V, V) -> V, xs: &[f32], ys: &[f32]) -> Vec<f32> {
                let mut out = Vec::new();
                for (x, y) in xs.chunks(LANES).zip(ys.chunks(LANES)) {
                    let (mut a, mut b) = ([0.0f32; LANES], [0.0f32; LANES]);
                    a[..x.len()].copy_from_slice(x);
                    b[..y.len()].copy_from_slice(y);
                    let mut r = [0.0f32; LANES];
                    // SAFETY: only called when the host has the features; arrays are LANES long.
                    unsafe {
                        let v = f(lanes_of(&a), lanes_of(&b));
                        store_row(v, &mut r);
                    }
                    out.extend_from_slice(&r[..x.len()]);
                }
                out
            }

            #[test]
            fn transcendentals_match_the_scalar_ones() {
                if !$detect {
                    return;
                }
                let xs = inputs();
                let mut ys = xs.clone();
                ys.rotate_left(7);
                // SAFETY (all three): the features were checked above.
                let e = lanes(|x, _| unsafe { exp2(x) }, &xs, &ys);
                let l = lanes(|x, _| unsafe { log2(x) }, &xs, &ys);
                let p = lanes(|x, y| unsafe { pow(x, y) }, &xs, &ys);
                for (i, (&x, &y)) in xs.iter().zip(&ys).enumerate() {
                    let want = super::super::super::exp2_llvmpipe(x);
                    assert!(
                        same(e[i], want),
                        "exp2({x:e}) = {:e}, scalar {want:e}",
                        e[i]
                    );
                    let want = super::super::super::log2_llvmpipe(x);
                    assert!(
                        same(l[i], want),
                        "log2({x:e}) = {:e}, scalar {want:e}",
                        l[i]
                    );
                    let want = super::super::super::pow_llvmpipe(x, y);
                    assert!(
                        same(p[i], want),
                        "pow({x:e}, {y:e}) = {:e}, scalar {want:e}",
                        p[i]
                    );
                }
            }
        }
    };
}

/// Eight lanes: AVX2.
mod lanes8 {
    use super::*;

    /// Vertices per vector step.
    pub(super) const LANES: usize = 8;

    pub(super) type V = __m256;
    /// A lane mask: all ones or all zeros per lane.
    type M = __m256;

    #[target_feature(enable = "avx2")]
    #[inline]
    fn splat(x: f32) -> V {
        _mm256_set1_ps(x)
    }

    #[target_feature(enable = "avx2")]
    #[inline]
    fn zero() -> V {
        _mm256_setzero_ps()
    }

    #[target_feature(enable = "avx2")]
    #[inline]
    fn add(a: V, b: V) -> V {
        _mm256_add_ps(a, b)
    }

    #[target_feature(enable = "avx2")]
    #[inline]
    fn sub(a: V, b: V) -> V {
        _mm256_sub_ps(a, b)
    }

    #[target_feature(enable = "avx2")]
    #[inline]
    fn mul(a: V, b: V) -> V {
        _mm256_mul_ps(a, b)
    }

    #[target_feature(enable = "avx2")]
    #[inline]
    fn div(a: V, b: V) -> V {
        _mm256_div_ps(a, b)
    }

    #[target_feature(enable = "avx2")]
    #[inline]
    fn sqrt(a: V) -> V {
        _mm256_sqrt_ps(a)
    }

    /// MINPS: the second operand when either is NaN.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn min(a: V, b: V) -> V {
        _mm256_min_ps(a, b)
    }

    /// MAXPS: the second operand when either is NaN.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn max(a: V, b: V) -> V {
        _mm256_max_ps(a, b)
    }

    /// `mask ? a : b` per lane.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn select(mask: M, a: V, b: V) -> V {
        _mm256_blendv_ps(b, a, mask)
    }

    /// `mask ? a : +0` per lane.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn and_mask(mask: M, a: V) -> V {
        _mm256_and_ps(mask, a)
    }

    /// `mask ? +0 : a` per lane.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn zero_where(mask: M, a: V) -> V {
        _mm256_andnot_ps(mask, a)
    }

    #[target_feature(enable = "avx2")]
    #[inline]
    fn either(a: M, b: M) -> M {
        _mm256_or_ps(a, b)
    }

    #[target_feature(enable = "avx2")]
    #[inline]
    fn all_lanes(mask: M) -> bool {
        _mm256_movemask_ps(mask) == 0xff
    }

    #[target_feature(enable = "avx2")]
    #[inline]
    fn no_lanes(mask: M) -> bool {
        _mm256_movemask_ps(mask) == 0
    }

    #[target_feature(enable = "avx2")]
    #[inline]
    fn neg(a: V) -> V {
        _mm256_xor_ps(a, splat(-0.0))
    }

    #[target_feature(enable = "avx2")]
    #[inline]
    fn abs(a: V) -> V {
        _mm256_andnot_ps(splat(-0.0), a)
    }

    /// `a > b` (ordered: false for NaN, as Rust's `>`).
    #[target_feature(enable = "avx2")]
    #[inline]
    fn gt(a: V, b: V) -> M {
        _mm256_cmp_ps::<_CMP_GT_OQ>(a, b)
    }

    #[target_feature(enable = "avx2")]
    #[inline]
    fn lt(a: V, b: V) -> M {
        _mm256_cmp_ps::<_CMP_LT_OQ>(a, b)
    }

    #[target_feature(enable = "avx2")]
    #[inline]
    fn ge(a: V, b: V) -> M {
        _mm256_cmp_ps::<_CMP_GE_OQ>(a, b)
    }

    #[target_feature(enable = "avx2")]
    #[inline]
    fn eq(a: V, b: V) -> M {
        _mm256_cmp_ps::<_CMP_EQ_OQ>(a, b)
    }

    #[target_feature(enable = "avx2")]
    #[inline]
    fn is_nan(a: V) -> M {
        _mm256_cmp_ps::<_CMP_UNORD_Q>(a, a)
    }

    /// The scalar `ftz`: a denormal becomes a zero of its sign.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn ftz(x: V) -> V {
        let tiny = lt(abs(x), splat(f32::MIN_POSITIVE));
        // Clear the magnitude bits of tiny lanes, keep the sign.
        _mm256_andnot_ps(_mm256_andnot_ps(splat(-0.0), tiny), x)
    }

    /// Round towards minus infinity.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn floor(a: V) -> V {
        _mm256_round_ps::<{ _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC }>(a)
    }

    /// 2^`ipart` for integral `ipart` in [-127, 128] (the exponent field built directly).
    #[target_feature(enable = "avx2")]
    #[inline]
    fn power_of_two(ipart: V) -> V {
        let biased = _mm256_add_epi32(_mm256_cvttps_epi32(ipart), _mm256_set1_epi32(127));
        _mm256_castsi256_ps(_mm256_slli_epi32::<23>(biased))
    }

    /// The mantissa in [1, 2), the unbiased exponent as a float, and the lanes whose exponent
    /// field is 0 (zeros and denormals).
    #[target_feature(enable = "avx2")]
    #[inline]
    fn mantissa_exponent(x: V) -> (V, V, M) {
        let bits = _mm256_castps_si256(x);
        let exponent_bits = _mm256_and_si256(bits, _mm256_set1_epi32(0x7f80_0000));
        let exponent = _mm256_sub_epi32(
            _mm256_srli_epi32::<23>(exponent_bits),
            _mm256_set1_epi32(127),
        );
        let mantissa = _mm256_castsi256_ps(_mm256_or_si256(
            _mm256_and_si256(bits, _mm256_set1_epi32(0x007f_ffff)),
            _mm256_set1_epi32(0x3f80_0000),
        ));
        let no_exponent =
            _mm256_castsi256_ps(_mm256_cmpeq_epi32(exponent_bits, _mm256_setzero_si256()));
        (mantissa, _mm256_cvtepi32_ps(exponent), no_exponent)
    }

    #[target_feature(enable = "avx2")]
    #[inline]
    fn lanes_of(values: &[f32; LANES]) -> V {
        // SAFETY: eight f32 are 32 bytes; the load needs no alignment.
        unsafe { _mm256_loadu_ps(values.as_ptr()) }
    }

    #[cfg(test)]
    #[target_feature(enable = "avx2")]
    #[inline]
    fn store_row(v: V, out: &mut [f32; LANES]) {
        // SAFETY: eight f32 are 32 bytes; the store needs no alignment.
        unsafe { _mm256_storeu_ps(out.as_mut_ptr(), v) }
    }

    /// Where the 16-byte load holding a vertex's normal starts (the normal is 12 bytes: the load
    /// begins one float early when it can, to stay inside the vertex), and the lane of `normal[0]`.
    const NORMAL_LOAD_OFFSET: usize = {
        let at = core::mem::offset_of!(ObjVertex, normal);
        if at >= 4 { at - 4 } else { at }
    };
    const NORMAL_LANE: usize = if core::mem::offset_of!(ObjVertex, normal) >= 4 {
        1
    } else {
        0
    };
    const _: () = assert!(NORMAL_LOAD_OFFSET + 16 <= core::mem::size_of::<ObjVertex>());

    /// Eight consecutive quads of f32 (read by `quad(j)`) as four rows of eight lanes.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn rows(quad: impl Fn(usize) -> __m128) -> [V; 4] {
        transpose(core::array::from_fn(|j| {
            _mm256_set_m128(quad(j + 4), quad(j))
        }))
    }

    /// Gather up to eight vertices into lanes (missing lanes are zero and their results dropped).
    /// Only the attributes the plan reads are gathered.
    #[target_feature(enable = "avx2")]
    #[inline]
    pub(super) fn load(vertices: &[ObjVertex], position: bool, color: bool) -> Lanes {
        if vertices.len() == LANES {
            let base = vertices.as_ptr();
            // SAFETY: every read is 16 bytes inside one of the eight vertices (the normal's
            // offset is checked at compile time above).
            let quad = |j: usize, offset: usize| unsafe {
                _mm_loadu_ps((base.add(j) as *const u8).add(offset) as *const f32)
            };
            let n = rows(|j| quad(j, NORMAL_LOAD_OFFSET));
            return Lanes {
                position: if position {
                    rows(|j| quad(j, core::mem::offset_of!(ObjVertex, position)))
                } else {
                    [zero(); 4]
                },
                color: if color {
                    rows(|j| quad(j, core::mem::offset_of!(ObjVertex, color)))
                } else {
                    [zero(); 4]
                },
                normal: [n[NORMAL_LANE], n[NORMAL_LANE + 1], n[NORMAL_LANE + 2]],
            };
        }
        gather(vertices)
    }

    /// Scatter the lanes' results to their vertices.
    #[target_feature(enable = "avx2")]
    #[inline]
    pub(super) fn store(shaded: &Shaded, two_side: bool, separate: bool, out: &mut [ClipVertex]) {
        let front = transpose(shaded.color[0]);
        let back = if two_side {
            transpose(shaded.color[1])
        } else {
            front
        };
        let (front_specular, back_specular) = if separate {
            let f = transpose(shaded.specular[0]);
            (
                f,
                if two_side {
                    transpose(shaded.specular[1])
                } else {
                    f
                },
            )
        } else {
            ([zero(); 4], [zero(); 4])
        };
        let quad = |rows: &[V; 4], lane: usize| {
            let v = rows[lane % 4];
            if lane < 4 {
                _mm256_castps256_ps128(v)
            } else {
                _mm256_extractf128_ps::<1>(v)
            }
        };
        for (lane, o) in out.iter_mut().enumerate() {
            // SAFETY: each destination is an [f32; 4].
            unsafe {
                _mm_storeu_ps(o.color[0].as_mut_ptr(), quad(&front, lane));
                _mm_storeu_ps(o.color[1].as_mut_ptr(), quad(&back, lane));
                _mm_storeu_ps(o.specular[0].as_mut_ptr(), quad(&front_specular, lane));
                _mm_storeu_ps(o.specular[1].as_mut_ptr(), quad(&back_specular, lane));
            }
        }
    }

    lighting_loops!("avx2", std::arch::is_x86_feature_detected!("avx2"));
}

/// Sixteen lanes: AVX-512F (with VL for the eight-lane helpers it shares).
mod lanes16 {
    use super::*;

    /// Vertices per vector step.
    pub(super) const LANES: usize = 16;

    type V = __m512;
    /// A lane mask: one bit per lane.
    type M = __mmask16;

    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn splat(x: f32) -> V {
        _mm512_set1_ps(x)
    }

    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn zero() -> V {
        _mm512_setzero_ps()
    }

    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn add(a: V, b: V) -> V {
        _mm512_add_ps(a, b)
    }

    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn sub(a: V, b: V) -> V {
        _mm512_sub_ps(a, b)
    }

    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn mul(a: V, b: V) -> V {
        _mm512_mul_ps(a, b)
    }

    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn div(a: V, b: V) -> V {
        _mm512_div_ps(a, b)
    }

    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn sqrt(a: V) -> V {
        _mm512_sqrt_ps(a)
    }

    /// VMINPS: the second operand when either is NaN (as the eight-lane MINPS).
    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn min(a: V, b: V) -> V {
        _mm512_min_ps(a, b)
    }

    /// VMAXPS: the second operand when either is NaN.
    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn max(a: V, b: V) -> V {
        _mm512_max_ps(a, b)
    }

    /// `mask ? a : b` per lane.
    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn select(mask: M, a: V, b: V) -> V {
        _mm512_mask_blend_ps(mask, b, a)
    }

    /// `mask ? a : +0` per lane.
    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn and_mask(mask: M, a: V) -> V {
        _mm512_maskz_mov_ps(mask, a)
    }

    /// `mask ? +0 : a` per lane.
    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn zero_where(mask: M, a: V) -> V {
        _mm512_maskz_mov_ps(!mask, a)
    }

    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn either(a: M, b: M) -> M {
        a | b
    }

    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn all_lanes(mask: M) -> bool {
        mask == 0xffff
    }

    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn no_lanes(mask: M) -> bool {
        mask == 0
    }

    /// The sign bits of `a` alone.
    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn sign(a: V) -> V {
        _mm512_castsi512_ps(_mm512_and_si512(
            _mm512_castps_si512(a),
            _mm512_set1_epi32(i32::MIN),
        ))
    }

    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn neg(a: V) -> V {
        _mm512_castsi512_ps(_mm512_xor_si512(
            _mm512_castps_si512(a),
            _mm512_set1_epi32(i32::MIN),
        ))
    }

    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn abs(a: V) -> V {
        _mm512_abs_ps(a)
    }

    /// `a > b` (ordered: false for NaN, as Rust's `>`).
    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn gt(a: V, b: V) -> M {
        _mm512_cmp_ps_mask::<_CMP_GT_OQ>(a, b)
    }

    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn lt(a: V, b: V) -> M {
        _mm512_cmp_ps_mask::<_CMP_LT_OQ>(a, b)
    }

    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn ge(a: V, b: V) -> M {
        _mm512_cmp_ps_mask::<_CMP_GE_OQ>(a, b)
    }

    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn eq(a: V, b: V) -> M {
        _mm512_cmp_ps_mask::<_CMP_EQ_OQ>(a, b)
    }

    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn is_nan(a: V) -> M {
        _mm512_cmp_ps_mask::<_CMP_UNORD_Q>(a, a)
    }

    /// The scalar `ftz`: a denormal becomes a zero of its sign.
    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn ftz(x: V) -> V {
        select(lt(abs(x), splat(f32::MIN_POSITIVE)), sign(x), x)
    }

    /// Round towards minus infinity.
    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn floor(a: V) -> V {
        _mm512_roundscale_ps::<{ _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC }>(a)
    }

    /// 2^`ipart` for integral `ipart` in [-127, 128] (the exponent field built directly).
    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn power_of_two(ipart: V) -> V {
        let biased = _mm512_add_epi32(_mm512_cvttps_epi32(ipart), _mm512_set1_epi32(127));
        _mm512_castsi512_ps(_mm512_slli_epi32::<23>(biased))
    }

    /// The mantissa in [1, 2), the unbiased exponent as a float, and the lanes whose exponent
    /// field is 0 (zeros and denormals).
    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn mantissa_exponent(x: V) -> (V, V, M) {
        let bits = _mm512_castps_si512(x);
        let exponent_bits = _mm512_and_si512(bits, _mm512_set1_epi32(0x7f80_0000));
        let exponent = _mm512_sub_epi32(
            _mm512_srli_epi32::<23>(exponent_bits),
            _mm512_set1_epi32(127),
        );
        let mantissa = _mm512_castsi512_ps(_mm512_or_si512(
            _mm512_and_si512(bits, _mm512_set1_epi32(0x007f_ffff)),
            _mm512_set1_epi32(0x3f80_0000),
        ));
        let no_exponent = _mm512_cmpeq_epi32_mask(exponent_bits, _mm512_setzero_si512());
        (mantissa, _mm512_cvtepi32_ps(exponent), no_exponent)
    }

    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn lanes_of(values: &[f32; LANES]) -> V {
        // SAFETY: sixteen f32 are 64 bytes; the load needs no alignment.
        unsafe { _mm512_loadu_ps(values.as_ptr()) }
    }

    #[cfg(test)]
    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn store_row(v: V, out: &mut [f32; LANES]) {
        // SAFETY: sixteen f32 are 64 bytes; the store needs no alignment.
        unsafe { _mm512_storeu_ps(out.as_mut_ptr(), v) }
    }

    /// Two rows of eight lanes as one of sixteen (`low` in lanes 0..8).
    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn join(low: __m256, high: __m256) -> V {
        _mm512_castpd_ps(_mm512_insertf64x4::<1>(
            _mm512_castps_pd(_mm512_castps256_ps512(low)),
            _mm256_castps_pd(high),
        ))
    }

    /// Lanes 0..8 and 8..16 of a row.
    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn halves(v: V) -> (__m256, __m256) {
        (
            _mm512_castps512_ps256(v),
            _mm256_castpd_ps(_mm512_extractf64x4_pd::<1>(_mm512_castps_pd(v))),
        )
    }

    /// Gather up to sixteen vertices into lanes (missing lanes are zero and their results
    /// dropped): a full chunk as two of the eight-lane loop's gathers.
    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn load(vertices: &[ObjVertex], position: bool, color: bool) -> Lanes {
        if vertices.len() == LANES {
            let (low, high) = vertices.split_at(lanes8::LANES);
            let (low, high) = (
                lanes8::load(low, position, color),
                lanes8::load(high, position, color),
            );
            return Lanes {
                position: core::array::from_fn(|k| join(low.position[k], high.position[k])),
                normal: core::array::from_fn(|k| join(low.normal[k], high.normal[k])),
                color: core::array::from_fn(|k| join(low.color[k], high.color[k])),
            };
        }
        gather(vertices)
    }

    /// Scatter the lanes' results to their vertices, each half as the eight-lane loop does.
    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn store(shaded: &Shaded, two_side: bool, separate: bool, out: &mut [ClipVertex]) {
        let split = |rows: &[[V; 4]; 2]| -> ([[__m256; 4]; 2], [[__m256; 4]; 2]) {
            let low = core::array::from_fn(|f| core::array::from_fn(|c| halves(rows[f][c]).0));
            let high = core::array::from_fn(|f| core::array::from_fn(|c| halves(rows[f][c]).1));
            (low, high)
        };
        let (color_low, color_high) = split(&shaded.color);
        let (specular_low, specular_high) = split(&shaded.specular);
        let (first, rest) = out.split_at_mut(out.len().min(lanes8::LANES));
        lanes8::store(
            &lanes8::Shaded {
                color: color_low,
                specular: specular_low,
            },
            two_side,
            separate,
            first,
        );
        if !rest.is_empty() {
            lanes8::store(
                &lanes8::Shaded {
                    color: color_high,
                    specular: specular_high,
                },
                two_side,
                separate,
                rest,
            );
        }
    }

    lighting_loops!(
        "avx2,avx512f,avx512vl",
        std::arch::is_x86_feature_detected!("avx512f")
            && std::arch::is_x86_feature_detected!("avx512vl")
    );
}
