//! Precision sweep of the lighting equation: our f32 `light_vertices` against an f64
//! evaluation of the same equation on the same (f32) inputs, over exponents 0..128,
//! attenuation 1e-8..1e8, light distances 1e-6..1e6 and angles between normal and light
//! down to 1e-6 rad (and from the spot axis, with cutoffs 1..90 degrees). Prints the
//! distribution of relative error of the diffuse and specular terms and asserts the worst
//! case and that no output is ever NaN or infinite. The figures are quoted in README.md
//! (## Numerical stability).

use fixedgl::Context;
use fixedgl::enums::*;
use fixedgl::pipeline::lighting::light_vertices;
use fixedgl::pipeline::{ClipVertex, ObjVertex};

/// Relative error is measured where the exact term is at least this (an 8-bit colour cannot
/// show anything smaller; below it the absolute error is reported instead).
const VISIBLE: f64 = 1.0 / 4096.0;

fn rotate(r: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    core::array::from_fn(|i| r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2])
}

/// Rotation matrices from Euler angles (a few generic frames, so that dots mix components).
fn frame(a: f64, b: f64, c: f64) -> [[f64; 3]; 3] {
    let (sa, ca, sb, cb, sc, cc) = (a.sin(), a.cos(), b.sin(), b.cos(), c.sin(), c.cos());
    [
        [ca * cb, ca * sb * sc - sa * cc, ca * sb * cc + sa * sc],
        [sa * cb, sa * sb * sc + ca * cc, sa * sb * cc - ca * sc],
        [-sb, cb * sc, cb * cc],
    ]
}

fn f32v(v: [f64; 3]) -> [f32; 3] {
    v.map(|x| x as f32)
}

fn d64(v: [f32; 3]) -> [f64; 3] {
    v.map(|x| x as f64)
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn normalize(v: [f64; 3]) -> [f64; 3] {
    let l = dot(v, v).sqrt();
    v.map(|x| x / l)
}

struct Case {
    shininess: f32,
    attenuation: [f32; 3],
    spot: Option<(f32, f32, [f32; 3])>, // cutoff degrees, exponent, direction
    local_viewer: bool,
}

/// Exact (f64) diffuse and specular terms for one vertex, following GL's equation with
/// Mesa's conventions (strict cone test against the f32 cosine, 0^0 = 1 for shininess 0,
/// and its shininess-0 quirk below).
fn reference(
    case: &Case,
    cos_cutoff: f32,
    pos: [f32; 3],
    normal: [f32; 3],
    light: [f32; 3],
) -> (f64, f64) {
    let (p, n, l) = (d64(pos), d64(normal), d64(light));
    let v = [l[0] - p[0], l[1] - p[1], l[2] - p[2]];
    let d = dot(v, v).sqrt();
    let vp = normalize(v);
    let k = case.attenuation.map(|x| x as f64);
    let mut att = 1.0 / (k[0] + k[1] * d + k[2] * d * d);
    if let Some((_, exponent, dir)) = case.spot {
        let s = -dot(vp, normalize(d64(dir)));
        att *= if (cos_cutoff as f64) < s {
            s.abs().powf(exponent as f64)
        } else {
            0.0
        };
    }
    let ndl = dot(n, vp);
    let eye = if case.local_viewer {
        normalize(p).map(|x| -x)
    } else {
        [0.0, 0.0, 1.0]
    };
    let h = normalize([vp[0] + eye[0], vp[1] + eye[1], vp[2] + eye[2]]);
    let ndh = dot(n, h).max(0.0);
    let diffuse = 0.5 * att * ndl.max(0.0);
    let specular = if ndl > 0.0 {
        0.5 * att
            * if case.shininess == 0.0 {
                // Mesa's shininess-0 key replicates n·VP into LIT's exponent when the light
                // is attenuated or a spot, so the term is (n·VP)^(n·VP) there (reproduced
                // on purpose, see lighting.rs); 1 otherwise.
                let attenuated = case.spot.is_some() || case.attenuation != [1.0, 0.0, 0.0];
                if attenuated { ndl.powf(ndl) } else { 1.0 }
            } else {
                ndh.powf(case.shininess as f64)
            }
    } else {
        0.0
    };
    (diffuse, specular)
}

#[test]
fn lighting_precision_sweep() {
    let exponents = [0.0f32, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 128.0];
    let attenuations: Vec<[f32; 3]> = {
        let mut a = vec![[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        for kq in [1e-8f32, 1e-6, 1e-4, 1e-2, 1.0, 1e2, 1e4, 1e6, 1e8] {
            a.push([0.0, 0.0, kq]);
            a.push([1.0, 0.5, kq]);
        }
        a
    };
    let distances = [1e-6f64, 1e-4, 1e-2, 1.0, 1e2, 1e4, 1e6];
    let angles = [
        0.0f64,
        1e-6,
        1e-4,
        1e-2,
        0.3,
        1.0,
        core::f64::consts::FRAC_PI_2 - 1e-2,
        core::f64::consts::FRAC_PI_2 - 1e-4,
        core::f64::consts::FRAC_PI_2 - 1e-6,
    ];
    let frames = [
        frame(0.0, 0.0, 0.0),
        frame(0.7, -0.4, 1.9),
        frame(2.3, 1.1, -0.6),
    ];
    // (cutoff degrees, angle from the axis as a fraction of the cutoff, or an absolute angle)
    let spots: [Option<(f32, f64)>; 8] = [
        None,
        Some((1.0, 0.0)),
        Some((1.0, 1e-6)),
        Some((1.0, 0.5)),
        Some((10.0, 1e-4)),
        Some((45.0, 0.9)),
        Some((90.0, 0.5)),
        Some((90.0, 0.99)),
    ];

    let mut rel: Vec<f64> = Vec::new();
    let (mut worst_rel, mut worst_abs, mut worst_rel_open) = (0.0f64, 0.0f64, 0.0f64);
    let mut worst_abs_case = String::new();
    let mut worst_case = String::new();
    let (mut samples, mut non_finite, mut below_visible) = (0usize, 0usize, 0usize);
    for (fi, r) in frames.iter().enumerate() {
        let pos = f32v(rotate(r, [0.3, -0.2, -2.0]));
        let normal = f32v(rotate(r, [0.0, 0.0, 1.0]));
        for &shininess in &exponents {
            for spot in &spots {
                for (ai, &attenuation) in attenuations.iter().enumerate() {
                    for local_viewer in [false, true] {
                        if local_viewer && (ai % 3 != 0) {
                            continue;
                        }
                        let mut ctx = Context::new(4, 4, 24, 8);
                        ctx.state.lighting.set_cap(GL_LIGHTING, true);
                        ctx.state.lighting.set_cap(GL_LIGHT0, true);
                        ctx.light_model(GL_LIGHT_MODEL_AMBIENT, &[0.0, 0.0, 0.0, 1.0])
                            .unwrap();
                        ctx.light_model_int(
                            GL_LIGHT_MODEL_COLOR_CONTROL,
                            &[GL_SEPARATE_SPECULAR_COLOR as i32],
                        )
                        .unwrap();
                        ctx.light_model_int(GL_LIGHT_MODEL_LOCAL_VIEWER, &[local_viewer as i32])
                            .unwrap();
                        for (pname, value) in [
                            (GL_AMBIENT, [0.0, 0.0, 0.0, 1.0]),
                            (GL_DIFFUSE, [0.5, 0.5, 0.5, 1.0]),
                            (GL_SPECULAR, [0.5, 0.5, 0.5, 1.0]),
                        ] {
                            ctx.material(GL_FRONT_AND_BACK, pname, &value).unwrap();
                        }
                        ctx.material(GL_FRONT_AND_BACK, GL_SHININESS, &[shininess])
                            .unwrap();
                        ctx.light(GL_LIGHT0, GL_CONSTANT_ATTENUATION, &[attenuation[0]])
                            .unwrap();
                        ctx.light(GL_LIGHT0, GL_LINEAR_ATTENUATION, &[attenuation[1]])
                            .unwrap();
                        ctx.light(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, &[attenuation[2]])
                            .unwrap();
                        for &d in &distances {
                            for &theta in &angles {
                                // Light direction at angle theta from the normal, in the
                                // frame's x-z plane.
                                let dir = rotate(r, [theta.sin(), 0.0, theta.cos()]);
                                let p64 = d64(pos);
                                let light = f32v(core::array::from_fn(|i| p64[i] + d * dir[i]));
                                // Spot axis at the requested angle from the light-to-vertex
                                // direction, so the vertex sits inside the cone.
                                let spot_case = spot.map(|(cutoff, frac)| {
                                    let off = if frac < 1e-3 {
                                        frac
                                    } else {
                                        frac * (cutoff as f64).to_radians()
                                    };
                                    let back = dir.map(|x| -x);
                                    let side = rotate(r, [0.0, 1.0, 0.0]);
                                    let axis: [f64; 3] = core::array::from_fn(|i| {
                                        back[i] * off.cos() + side[i] * off.sin()
                                    });
                                    let exponent = shininess;
                                    (cutoff, exponent, f32v(axis))
                                });
                                if let Some((cutoff, exponent, axis)) = spot_case {
                                    ctx.light(GL_LIGHT0, GL_SPOT_CUTOFF, &[cutoff]).unwrap();
                                    ctx.light(GL_LIGHT0, GL_SPOT_EXPONENT, &[exponent]).unwrap();
                                    ctx.light(GL_LIGHT0, GL_SPOT_DIRECTION, &axis).unwrap();
                                } else {
                                    ctx.light(GL_LIGHT0, GL_SPOT_CUTOFF, &[180.0]).unwrap();
                                }
                                ctx.light(
                                    GL_LIGHT0,
                                    GL_POSITION,
                                    &[light[0], light[1], light[2], 1.0],
                                )
                                .unwrap();
                                let case = Case {
                                    shininess,
                                    attenuation,
                                    spot: spot_case,
                                    local_viewer,
                                };
                                let vertex = ObjVertex {
                                    position: [pos[0], pos[1], pos[2], 1.0],
                                    color: [1.0; 4],
                                    normal,
                                };
                                let mut out = [ClipVertex::default()];
                                light_vertices(&ctx.state, &[vertex], &[], &mut out);
                                let got = [out[0].color[0][0] as f64, out[0].specular[0][0] as f64];
                                let cos_cutoff = ctx.state.lighting.lights[0].cos_cutoff;
                                let (de, se) = reference(&case, cos_cutoff, pos, normal, light);
                                for (k, (g, e)) in got.iter().zip([de, se]).enumerate() {
                                    samples += 1;
                                    let all = out[0].color[0].iter().chain(&out[0].specular[0]);
                                    if all.clone().any(|c| !c.is_finite()) {
                                        non_finite += 1;
                                    }
                                    let e = e.min(1.0);
                                    let abs = (g - e).abs();
                                    if abs > worst_abs {
                                        worst_abs = abs;
                                        worst_abs_case = format!(
                                            "{} shininess/exponent {shininess} spot {spot:?} \
                                             attenuation {attenuation:?} d {d:e} theta {theta:e}: \
                                             got {g:e} exact {e:e}",
                                            ["diffuse", "specular"][k]
                                        );
                                    }
                                    if e < VISIBLE {
                                        below_visible += 1;
                                        continue;
                                    }
                                    let re = abs / e;
                                    rel.push(re);
                                    // Away from grazing light (n·L >= cos 1 rad), where the
                                    // f32 rounding of a dot near 0 is not amplified.
                                    if theta <= 1.0 {
                                        worst_rel_open = worst_rel_open.max(re);
                                    }
                                    if re > worst_rel {
                                        worst_rel = re;
                                        worst_case = format!(
                                            "{} frame {fi} shininess/exponent {shininess} spot {spot:?} \
                                             attenuation {attenuation:?} local {local_viewer} d {d:e} \
                                             theta {theta:e}: got {g:e} exact {e:e}",
                                            ["diffuse", "specular"][k]
                                        );
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    rel.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let pct = |p: f64| rel[((rel.len() - 1) as f64 * p) as usize];
    println!(
        "precision sweep: {samples} terms, {} at or above {VISIBLE:e}, {below_visible} below",
        rel.len()
    );
    println!(
        "relative error: median {:.2e}, p90 {:.2e}, p99 {:.2e}, p99.9 {:.2e}, max {:.2e}",
        pct(0.5),
        pct(0.9),
        pct(0.99),
        pct(0.999),
        worst_rel
    );
    let buckets = [1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2];
    let mut line = String::from("histogram:");
    let mut lo = 0.0;
    for b in buckets {
        let n = rel.iter().filter(|&&x| x >= lo && x < b).count();
        line += &format!(" [{lo:.0e},{b:.0e}) {n}");
        lo = b;
    }
    line += &format!(" [>=1e-2) {}", rel.iter().filter(|&&x| x >= 1e-2).count());
    println!("{line}");
    println!("worst absolute error (all terms, clamped to [0,1]): {worst_abs:.2e}");
    println!("worst relative: {worst_case}");
    println!("worst relative with the light within 1 rad of the normal: {worst_rel_open:.2e}");
    println!("worst absolute: {worst_abs_case}");
    println!("non-finite outputs: {non_finite}");
    assert_eq!(non_finite, 0, "NaN or Inf in a lit colour");
    assert!(
        worst_rel < WORST_RELATIVE_BOUND,
        "worst relative error {worst_rel:e}"
    );
    assert!(
        worst_abs < WORST_ABSOLUTE_BOUND,
        "worst absolute error {worst_abs:e}"
    );
    assert!(
        worst_rel_open < WORST_RELATIVE_OPEN_BOUND,
        "{worst_rel_open:e}"
    );
}

/// Bounds with margin over the measured worst cases (see README.md, ## Numerical stability).
/// Measured 1.5e-2 (grazing light, n·L = 1e-6, amplified by an attenuation of 1e4).
const WORST_RELATIVE_BOUND: f64 = 5e-2;
/// Measured 1.2e-2 (see the printed case).
const WORST_ABSOLUTE_BOUND: f64 = 5e-2;
/// Light within 1 rad of the normal.
const WORST_RELATIVE_OPEN_BOUND: f64 = 1e-3;
