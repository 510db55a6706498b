//! Acceptance tests of issue #8 (per-pixel Phong shading and Torrance-Sparrow) against exact
//! references:
//! - a plane of 2x2 quads under a close light: Phong within 1 LSB of the ray-cast reference on
//!   at least 99.9 % of the pixels, Gouraud on the same quads visibly wrong;
//! - a coarse sphere's Phong highlight converging to the reference as the tessellation grows;
//! - Phong where positions and normals are exact at every pixel (a plane under glOrtho) equal to
//!   the lighting equation evaluated per pixel in f64;
//! - Torrance-Sparrow per vertex and per pixel against an evaluation of the documented formulas
//!   written here (not the module under test, not `fixedgl::reference`), and a sweep of roughness,
//!   grazing angles and F0 that must stay finite and agree with it.

use fixedgl::enums::*;
use fixedgl::reference::lighting::{Fresnel, Light, LightModel, Lighting, Material, SpecularModel};
use fixedgl::reference::raycast::{ortho, perspective};
use fixedgl::state::display_list::Command;
use fixedgl::study::{self, Shading, StudyScene, Surface};
use glam::{DMat4, DVec3};

fn point_light(p: DVec3) -> Light {
    Light {
        position: [p.x, p.y, p.z, 1.0],
        ..Light::default()
    }
}

fn shiny(diffuse: [f64; 3], shininess: f64) -> Material {
    Material {
        ambient: [diffuse[0], diffuse[1], diffuse[2], 1.0],
        diffuse: [diffuse[0], diffuse[1], diffuse[2], 1.0],
        specular: [1.0; 4],
        emission: [0.0, 0.0, 0.0, 1.0],
        shininess,
        roughness: 0.3,
        fresnel_f0: 0.04,
    }
}

/// A perspective view of a tilted 3 x 3 square with a light 0.35 above it, off centre.
fn close_light_plane() -> StudyScene {
    let modelview =
        DMat4::from_translation(DVec3::new(0.0, 0.0, -3.5)) * DMat4::from_rotation_x(-0.9);
    StudyScene {
        name: "plane_2x2".to_string(),
        surface: Surface::Plane {
            half_width: 1.5,
            half_height: 1.5,
        },
        modelview,
        projection: perspective(40.0, 1.0, 1.0, 20.0),
        width: 128,
        height: 128,
        lighting: Lighting {
            model: LightModel::default(),
            lights: vec![point_light(
                modelview.transform_point3(DVec3::new(0.2, 0.1, 0.35)),
            )],
        },
        material: shiny([0.2, 0.3, 0.6], 120.0),
        background: [0.0; 4],
    }
}

fn describe(e: &study::Errors) -> String {
    format!(
        "{} px covered ({} edge px differ), mean {:.3} LSB, max {} LSB, {:.3} % > 1 LSB; highlight {} px: mean {:.3}, max {}",
        e.covered,
        e.coverage_mismatch,
        e.mean,
        e.max,
        100.0 * e.off_by_more_than_1,
        e.highlight_pixels,
        e.highlight_mean,
        e.highlight_max
    )
}

#[test]
fn phong_on_2x2_quads_matches_the_exact_plane_and_gouraud_does_not() {
    let scene = close_light_plane();
    let reference = scene.reference();
    let mesh = scene.surface.tessellate(2);
    assert_eq!(mesh.strips.len(), 2);

    let phong = scene.render(&mesh, Shading::Phong, 1);
    assert_eq!(phong.error, None);
    let phong_errors = study::compare(&reference, &phong, 0);
    println!("Phong, 2x2 quads:   {}", describe(&phong_errors));
    let gouraud = scene.render(&mesh, Shading::Gouraud, 1);
    assert_eq!(gouraud.error, None);
    let gouraud_errors = study::compare(&reference, &gouraud, 0);
    println!("Gouraud, 2x2 quads: {}", describe(&gouraud_errors));

    // The scene is what it claims: a large plane with a real highlight.
    assert!(phong_errors.covered > 5000, "{}", phong_errors.covered);
    assert!(phong_errors.highlight_pixels > 200);
    assert!(phong_errors.coverage_mismatch * 100 < phong_errors.covered);
    assert!(
        phong_errors.off_by_more_than_1 <= 0.001,
        "Phong: {:.4} % of pixels more than 1 LSB off",
        100.0 * phong_errors.off_by_more_than_1
    );
    // Gouraud interpolates the 9 vertex colours: the highlight between the vertices is lost.
    assert!(gouraud_errors.off_by_more_than_1 > 0.2);
    assert!(gouraud_errors.max > 100);
    assert!(gouraud_errors.highlight_mean > 20.0);
}

#[test]
fn coarse_sphere_phong_highlight_converges() {
    let scene = study::paper_scenes(128, SpecularModel::BlinnPhong)
        .into_iter()
        .find(|s| s.name == "sphere_bp")
        .unwrap();
    let reference = scene.reference();
    let mut curve = Vec::new();
    for segments in [8, 16, 32, 64, 128] {
        let mesh = scene.surface.tessellate(segments);
        let rendered = scene.render(&mesh, Shading::Phong, 1);
        assert_eq!(rendered.error, None);
        let e = study::compare(&reference, &rendered, 0);
        println!("sphere Phong {segments:>3} segments: {}", describe(&e));
        assert!(e.highlight_pixels > 50);
        curve.push((segments, e.highlight_mean, e.highlight_max));
        // The paper's point: on the same tessellation Gouraud's highlight is further off.
        let gouraud = study::compare(&reference, &scene.render(&mesh, Shading::Gouraud, 1), 0);
        println!(
            "       Gouraud {segments:>3} segments: {}",
            describe(&gouraud)
        );
        assert!(gouraud.highlight_mean > 2.0 * e.highlight_mean);
    }
    println!("highlight mean/max error (LSB) by segments: {curve:?}");
    for pair in curve.windows(2) {
        // Monotone up to a little noise from the pixels entering and leaving the region.
        assert!(
            pair[1].1 <= pair[0].1 * 1.1 + 0.05,
            "error grew from {:?} to {:?}",
            pair[0],
            pair[1]
        );
    }
    let (first, last) = (curve[0].1, curve[curve.len() - 1].1);
    assert!(last * 10.0 < first, "{first} -> {last}");
    assert!(last < 1.0, "{last}");
}

#[test]
fn phong_equals_the_lighting_equation_per_pixel_where_interpolation_is_exact() {
    // Under glOrtho the eye position is affine in window coordinates and a plane's normal is
    // constant, so interpolating them per pixel is exact: Phong must then be the lighting
    // equation at each pixel (here with attenuation, a spot, a directional light, the local
    // viewer and separate specular).
    let modelview = DMat4::from_translation(DVec3::new(0.0, 0.0, -5.0))
        * DMat4::from_rotation_x(-0.6)
        * DMat4::from_rotation_y(0.3);
    let close = modelview.transform_point3(DVec3::new(-0.4, 0.3, 0.6));
    let lights = vec![
        Light {
            attenuation: [1.0, 0.3, 0.2],
            diffuse: [0.9, 0.8, 0.6, 1.0],
            ..point_light(close)
        },
        Light {
            spot_direction: DVec3::new(0.1, 0.0, -1.0),
            spot_cutoff: 60.0,
            spot_exponent: 6.0,
            specular: [0.3, 0.6, 1.0, 1.0],
            ambient: [0.05, 0.05, 0.05, 1.0],
            ..point_light(DVec3::new(0.5, -0.5, 0.0))
        },
        Light {
            position: [1.0, 1.0, 1.0, 0.0],
            diffuse: [0.2, 0.2, 0.3, 1.0],
            specular: [0.5, 0.5, 0.5, 1.0],
            ..Light::default()
        },
    ];
    let scene = StudyScene {
        name: "plane_ortho".to_string(),
        surface: Surface::Plane {
            half_width: 1.8,
            half_height: 1.8,
        },
        modelview,
        projection: ortho(-2.0, 2.0, -2.0, 2.0, 1.0, 20.0),
        width: 128,
        height: 128,
        lighting: Lighting {
            model: LightModel {
                local_viewer: true,
                separate_specular: true,
                ..LightModel::default()
            },
            lights,
        },
        material: Material {
            emission: [0.02, 0.0, 0.03, 1.0],
            ..shiny([0.5, 0.4, 0.3], 50.0)
        },
        background: [0.0; 4],
    };
    let reference = scene.reference();
    for segments in [1, 2, 5] {
        let rendered = scene.render(&scene.surface.tessellate(segments), Shading::Phong, 1);
        assert_eq!(rendered.error, None);
        let e = study::compare(&reference, &rendered, 0);
        println!(
            "ortho plane, Phong, {segments}x{segments}: {}",
            describe(&e)
        );
        assert!(e.covered > 8000 && e.highlight_pixels > 100);
        assert!(e.max <= 1, "max error {} LSB", e.max);
        assert!(e.coverage_mismatch * 200 < e.covered);
    }
}

// ---------------------------------------------------------------------------------------------
// Torrance-Sparrow, evaluated here from the documented formulas (src/reference/lighting.rs):
//   S = pi * D * G * F / (4 nv)  (nl > 0 and nv > 0, else 0), h = normalize(L + v)
//   D = exp(-tan^2(a) / m^2) / (pi m^2 cos^4(a)), cos(a) = nh
//   G = min(1, 2 nh nv / vh, 2 nh nl / vh)
//   F = F0 + (1 - F0)(1 - vh)^5 (Schlick) or the unpolarized dielectric Fresnel equation.
// ---------------------------------------------------------------------------------------------

/// The Fresnel reflectance at cos theta = `c`.
fn fresnel(c: f64, f0: f64, exact: bool) -> f64 {
    if !exact {
        return f0 + (1.0 - f0) * (1.0 - c).powi(5);
    }
    if f0 <= 0.0 {
        return 0.0;
    }
    if f0 >= 1.0 {
        return 1.0;
    }
    let eta = (1.0 + f0.sqrt()) / (1.0 - f0.sqrt());
    let g = (eta * eta - 1.0 + c * c).sqrt();
    let a = (g - c) / (g + c);
    let b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0);
    (0.5 * a * a * (1.0 + b * b)).min(1.0)
}

/// The Torrance-Sparrow factor for unit vectors, by the formulas above.
fn torrance_sparrow(n: DVec3, l: DVec3, v: DVec3, m: f64, f0: f64, exact: bool) -> f64 {
    let m = m.clamp(1e-4, 1.0);
    let f0 = f0.clamp(0.0, 1.0);
    let (nl, nv) = (n.dot(l), n.dot(v));
    if nl <= 0.0 || nv <= 0.0 || (l + v).length() < 1e-9 {
        return 0.0;
    }
    let h = (l + v).normalize();
    let (nh, vh) = (n.dot(h).min(1.0), v.dot(h).min(1.0));
    if nh <= 0.0 || vh <= 0.0 {
        return 0.0;
    }
    let tan2 = (1.0 - nh * nh) / (nh * nh);
    let exponent = tan2 / (m * m);
    if exponent > 700.0 {
        return 0.0;
    }
    let pi = std::f64::consts::PI;
    let d = (-exponent).exp() / (pi * m * m * nh.powi(4));
    let g = 1f64.min(2.0 * nh * nv / vh).min(2.0 * nh * nl / vh);
    pi * d * g * fresnel(vh, f0, exact) / (4.0 * nv)
}

/// One light of the Torrance-Sparrow tests: positional or directional, no spot.
#[derive(Clone, Copy)]
struct TsLight {
    position: [f64; 4],
    ambient: [f64; 3],
    diffuse: [f64; 3],
    specular: [f64; 3],
    attenuation: [f64; 3],
}

/// The primary colour (single colour, one-sided) of the GL equation with the Torrance-Sparrow
/// specular term, clamped to [0, 1].
#[allow(clippy::too_many_arguments)]
fn ts_color(
    material: &Material,
    global_ambient: [f64; 3],
    lights: &[TsLight],
    local_viewer: bool,
    exact: bool,
    position: DVec3,
    normal: DVec3,
) -> [f64; 3] {
    let mut c = [0.0; 3];
    let v = if local_viewer {
        (-position).normalize()
    } else {
        DVec3::Z
    };
    for (k, channel) in c.iter_mut().enumerate() {
        *channel = material.emission[k] + material.ambient[k] * global_ambient[k];
    }
    for light in lights {
        let (l, att) = if light.position[3] == 0.0 {
            (
                DVec3::new(light.position[0], light.position[1], light.position[2]).normalize(),
                1.0,
            )
        } else {
            let p = DVec3::new(light.position[0], light.position[1], light.position[2])
                / light.position[3];
            let d = (p - position).length();
            let [kc, kl, kq] = light.attenuation;
            ((p - position) / d, 1.0 / (kc + kl * d + kq * d * d))
        };
        let nl = normal.dot(l);
        let s = torrance_sparrow(normal, l, v, material.roughness, material.fresnel_f0, exact);
        for (k, channel) in c.iter_mut().enumerate() {
            let mut term = material.ambient[k] * light.ambient[k];
            if nl > 0.0 {
                term += nl * material.diffuse[k] * light.diffuse[k];
                term += s * material.specular[k] * light.specular[k];
            }
            *channel += att * term;
        }
    }
    c.map(|x| x.clamp(0.0, 1.0))
}

fn to_reference_light(l: &TsLight) -> Light {
    let rgba = |c: [f64; 3]| [c[0], c[1], c[2], 1.0];
    Light {
        position: l.position,
        ambient: rgba(l.ambient),
        diffuse: rgba(l.diffuse),
        specular: rgba(l.specular),
        attenuation: l.attenuation,
        ..Light::default()
    }
}

/// A study scene used only for its GL state: a `size` x `size` window with glOrtho(0, size,
/// 0, size, -100, 100), the lights and the material, and Torrance-Sparrow selected.
fn ts_state(
    size: usize,
    material: Material,
    lights: &[TsLight],
    local_viewer: bool,
    exact: bool,
) -> StudyScene {
    StudyScene {
        name: "ts".to_string(),
        surface: Surface::Plane {
            half_width: 1.0,
            half_height: 1.0,
        },
        modelview: DMat4::IDENTITY,
        projection: ortho(0.0, size as f64, 0.0, size as f64, -100.0, 100.0),
        width: size,
        height: size,
        lighting: Lighting {
            model: LightModel {
                local_viewer,
                specular_model: SpecularModel::TorranceSparrow {
                    fresnel: if exact {
                        Fresnel::Exact
                    } else {
                        Fresnel::Schlick
                    },
                },
                ..LightModel::default()
            },
            lights: lights.iter().map(to_reference_light).collect(),
        },
        material,
        background: [0.0; 4],
    }
}

/// Draw one GL point per pixel centre (i + 0.5, j + 0.5, z) with normal `normal(i, j)`, and
/// return the RGBA image rows bottom-first.
fn draw_points(scene: &StudyScene, z: f64, normal: &dyn Fn(usize, usize) -> DVec3) -> Vec<[u8; 4]> {
    let mut ctx = scene.context();
    let size = scene.width;
    for command in [
        Command::ShadeModel(GL_SMOOTH),
        Command::Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT),
        Command::Disable(GL_DEPTH_TEST),
        Command::Begin(GL_POINTS),
    ] {
        let r = ctx.submit(command);
        ctx.record(r);
    }
    for j in 0..size {
        for i in 0..size {
            let n = normal(i, j).as_vec3();
            ctx.normal([n.x, n.y, n.z]);
            ctx.vertex(i as f32 + 0.5, j as f32 + 0.5, z as f32, 1.0);
        }
    }
    let r = ctx.end();
    ctx.record(r);
    let r = ctx.finish();
    ctx.record(r);
    assert_eq!(ctx.take_error(), None);
    // The framebuffer's rows are bottom first.
    let fb = &ctx.framebuffer;
    fb.color[..fb.width * fb.height].to_vec()
}

/// A unit normal at polar angle `theta` from +z and azimuth `phi`.
fn direction(theta: f64, phi: f64) -> DVec3 {
    DVec3::new(
        theta.sin() * phi.cos(),
        theta.sin() * phi.sin(),
        theta.cos(),
    )
}

/// The 8-bit value of `x` in [0, 1], rounded half to even.
fn unorm8(x: f64) -> u8 {
    (x * 255.0).round_ties_even() as u8
}

/// The 8-bit channel `channel` of the formulas at (`position`, `normal`), asserted finite.
fn expected(
    material: &Material,
    lights: &[TsLight],
    local_viewer: bool,
    exact: bool,
    position: DVec3,
    normal: DVec3,
    channel: usize,
) -> u8 {
    let c = ts_color(
        material,
        [0.2; 3],
        lights,
        local_viewer,
        exact,
        position,
        normal,
    );
    assert!(c.iter().all(|x| x.is_finite()), "{c:?}");
    unorm8(c[channel])
}

/// How an image compares with the formulas.
#[derive(Debug, Default)]
struct Mismatches {
    /// Channels compared.
    compared: usize,
    /// Channels more than 1 LSB off.
    failures: usize,
    worst: i32,
}

fn ts_lights() -> [TsLight; 2] {
    [
        TsLight {
            position: [40.0, 60.0, 80.0, 1.0],
            ambient: [0.05, 0.05, 0.05],
            diffuse: [0.6, 0.6, 0.6],
            specular: [1.0, 0.9, 0.8],
            attenuation: [1.0, 0.002, 0.0],
        },
        TsLight {
            position: [-0.3, 0.5, 1.0, 0.0],
            ambient: [0.0; 3],
            diffuse: [0.2, 0.2, 0.25],
            specular: [0.4, 0.5, 0.6],
            attenuation: [1.0, 0.0, 0.0],
        },
    ]
}

/// Compare every pixel of `image` with the formulas at the point `at(i, j)`.
fn ts_mismatches(
    image: &[[u8; 4]],
    size: usize,
    material: &Material,
    lights: &[TsLight],
    local_viewer: bool,
    exact: bool,
    at: &dyn Fn(usize, usize) -> (DVec3, DVec3),
) -> Mismatches {
    let mut m = Mismatches::default();
    for j in 0..size {
        for i in 0..size {
            let (position, normal) = at(i, j);
            let got = image[j * size + i];
            assert_eq!(got[3], 255, "pixel {i} {j} not drawn");
            for (channel, &value) in got.iter().take(3).enumerate() {
                let point = expected(
                    material,
                    lights,
                    local_viewer,
                    exact,
                    position,
                    normal,
                    channel,
                );
                let g = i32::from(value);
                let off = (i32::from(point) - g).abs();
                m.compared += 1;
                m.failures += usize::from(off > 1);
                m.worst = m.worst.max(off);
            }
        }
    }
    m
}

fn ts_material(roughness: f64, f0: f64) -> Material {
    Material {
        ambient: [0.3, 0.2, 0.1, 1.0],
        diffuse: [0.5, 0.3, 0.2, 1.0],
        specular: [1.0, 1.0, 1.0, 1.0],
        emission: [0.01, 0.02, 0.0, 1.0],
        shininess: 0.0,
        roughness,
        fresnel_f0: f0,
    }
}

#[test]
fn torrance_sparrow_per_vertex_matches_the_formulas() {
    let size = 48;
    let lights = ts_lights();
    let z = 2.0;
    // Normals over the visible hemisphere, up to grazing.
    let normal = |i: usize, j: usize| {
        // Up to 1e-4 rad short of grazing.
        let theta = (std::f64::consts::FRAC_PI_2 - 1e-4) * i as f64 / (size - 1) as f64;
        let phi = std::f64::consts::TAU * j as f64 / size as f64;
        direction(theta, phi)
    };
    for (roughness, f0) in [(0.3, 0.04), (0.15, 0.5), (0.6, 0.9)] {
        for exact in [false, true] {
            for local_viewer in [false, true] {
                let material = ts_material(roughness, f0);
                let scene = ts_state(size, material, &lights, local_viewer, exact);
                let image = draw_points(&scene, z, &normal);
                let at = |i: usize, j: usize| {
                    (DVec3::new(i as f64 + 0.5, j as f64 + 0.5, z), normal(i, j))
                };
                let m = ts_mismatches(&image, size, &material, &lights, local_viewer, exact, &at);
                println!(
                    "per vertex m {roughness} F0 {f0} exact {exact} local {local_viewer}: {} of {} channels > 1 LSB off (worst {} LSB)",
                    m.failures, m.compared, m.worst
                );
                assert_eq!(m.failures, 0, "{m:?}");
            }
        }
    }
}

#[test]
fn torrance_sparrow_per_pixel_matches_the_formulas() {
    // A plane under glOrtho, drawn as 2x2 quads with Phong shading: every pixel's position and
    // normal are exact, so each pixel must be the formulas at that point.
    let size = 96;
    let lights = [
        TsLight {
            position: [30.0, 55.0, 25.0, 1.0],
            ..ts_lights()[0]
        },
        ts_lights()[1],
    ];
    let normal = DVec3::new(0.15, -0.25, 1.0).normalize();
    // The plane through (48, 48, 0) with that normal: z = -(nx (x - 48) + ny (y - 48)) / nz.
    let z_at = |x: f64, y: f64| -(normal.x * (x - 48.0) + normal.y * (y - 48.0)) / normal.z;
    for (roughness, f0, exact) in [(0.2, 0.3, false), (0.35, 0.04, true), (0.1, 0.8, false)] {
        let material = ts_material(roughness, f0);
        let scene = ts_state(size, material, &lights, true, exact);
        let mut ctx = scene.context();
        let mut call = |c: Command| {
            let r = ctx.submit(c);
            ctx.record(r);
        };
        call(Command::ShadeModel(GL_PHONG_WIN));
        call(Command::Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT));
        let n = normal.as_vec3();
        call(Command::Normal([n.x, n.y, n.z]));
        // 2x2 quads covering the whole window (edges on pixel boundaries).
        for row in 0..2 {
            call(Command::Begin(GL_QUAD_STRIP));
            for col in 0..=2 {
                for r in [row + 1, row] {
                    let (x, y) = (48.0 * col as f64, 48.0 * r as f64);
                    call(Command::Vertex([
                        x as f32,
                        y as f32,
                        z_at(x, y) as f32,
                        1.0,
                    ]));
                }
            }
            call(Command::End);
        }
        let r = ctx.finish();
        ctx.record(r);
        assert_eq!(ctx.take_error(), None);
        let fb = &ctx.framebuffer;
        let image: Vec<[u8; 4]> = fb.color[..fb.width * fb.height].to_vec();
        let at = |i: usize, j: usize| {
            let (x, y) = (i as f64 + 0.5, j as f64 + 0.5);
            (DVec3::new(x, y, z_at(x, y)), normal)
        };
        let m = ts_mismatches(&image, size, &material, &lights, true, exact, &at);
        println!(
            "per pixel m {roughness} F0 {f0} exact {exact}: {} of {} channels > 1 LSB off (worst {} LSB)",
            m.failures, m.compared, m.worst
        );
        assert_eq!(m.failures, 0, "{m:?}");
    }
}

#[test]
fn torrance_sparrow_stability_sweep() {
    // Roughness 1e-4..1 (and out of range), F0 from 0 to 1, normals from head-on to past
    // grazing, light and viewer both near the horizon: every pixel must stay within 1 LSB of
    // the formulas (finite by construction), which no NaN or Inf could.
    let size = 32;
    let lights = [
        TsLight {
            position: [1.0, 0.0, 0.02, 0.0],
            ambient: [0.0; 3],
            diffuse: [0.3; 3],
            specular: [1.0; 3],
            attenuation: [1.0, 0.0, 0.0],
        },
        TsLight {
            position: [16.0, 16.0, 3.0, 1.0],
            ambient: [0.0; 3],
            diffuse: [0.3; 3],
            specular: [0.5; 3],
            attenuation: [1.0, 0.0, 0.0],
        },
    ];
    let half_pi = std::f64::consts::FRAC_PI_2;
    let normal = |i: usize, j: usize| {
        // Polar angles crowd towards 90 degrees (and a little past it).
        let t = i as f64 / (size - 1) as f64;
        let theta = half_pi * (1.0 + 1e-3 - (1.0 - t).powi(3));
        let phi = std::f64::consts::PI * (j as f64 / (size - 1) as f64 - 0.5);
        direction(theta, phi)
    };
    let roughnesses = [0.0, 1e-4, 3e-4, 1e-3, 1e-2, 0.05, 0.2, 0.5, 1.0, 3.0];
    let f0s = [0.0, 1e-6, 0.04, 0.5, 0.999, 1.0];
    let (mut total, mut total_failures, mut worst) = (0, 0, 0);
    for &roughness in &roughnesses {
        for &f0 in &f0s {
            for exact in [false, true] {
                for local_viewer in [false, true] {
                    let material = ts_material(roughness, f0);
                    let scene = ts_state(size, material, &lights, local_viewer, exact);
                    let image = draw_points(&scene, 0.0, &normal);
                    let at = |i: usize, j: usize| {
                        (
                            DVec3::new(i as f64 + 0.5, j as f64 + 0.5, 0.0),
                            normal(i, j),
                        )
                    };
                    let m =
                        ts_mismatches(&image, size, &material, &lights, local_viewer, exact, &at);
                    if m.failures > 0 {
                        println!("m {roughness} F0 {f0} exact {exact} local {local_viewer}: {m:?}");
                    }
                    total += m.compared;
                    total_failures += m.failures;
                    worst = worst.max(m.worst);
                }
            }
        }
    }
    println!(
        "stability sweep: {total_failures} of {total} channels more than 1 LSB off (worst {worst} LSB)"
    );
    assert_eq!(total_failures, 0);
}

/// Draw `scene` (one light, Blinn-Phong) through the C entry points on an OSMesa buffer.
fn render_through_entry_points(
    scene: &StudyScene,
    segments: usize,
    shading: Shading,
) -> Vec<[u8; 4]> {
    use fixedgl::ffi::osmesa::{
        OSMESA_RGBA, OSMesaCreateContextExt, OSMesaDestroyContext, OSMesaMakeCurrent,
    };
    use fixedgl::ffi::{gl, lighting, vertex};
    let (w, h) = (scene.width, scene.height);
    let mut buffer = vec![0u8; w * h * 4];
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, core::ptr::null_mut());
    assert!(!ctx.is_null());
    // SAFETY: the buffer holds w x h RGBA pixels and outlives the context's use of it.
    let ok = unsafe {
        OSMesaMakeCurrent(
            ctx,
            buffer.as_mut_ptr().cast(),
            GL_UNSIGNED_BYTE,
            w as i32,
            h as i32,
        )
    };
    assert_eq!(ok, GL_TRUE);
    let f32x4 = |v: [f64; 4]| v.map(|x| x as f32);
    let light = &scene.lighting.lights[0];
    let m = &scene.material;
    gl::glViewport(0, 0, w as i32, h as i32);
    gl::glMatrixMode(GL_PROJECTION);
    // SAFETY: every pointer below points to as many values as its pname takes.
    unsafe {
        gl::glLoadMatrixd(scene.projection.to_cols_array().as_ptr());
        gl::glMatrixMode(GL_MODELVIEW);
        gl::glLoadIdentity();
        lighting::glLightfv(GL_LIGHT0, GL_POSITION, f32x4(light.position).as_ptr());
        lighting::glLightfv(GL_LIGHT0, GL_DIFFUSE, f32x4(light.diffuse).as_ptr());
        lighting::glLightfv(GL_LIGHT0, GL_SPECULAR, f32x4(light.specular).as_ptr());
        lighting::glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, f32x4(m.ambient).as_ptr());
        lighting::glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, f32x4(m.diffuse).as_ptr());
        lighting::glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, f32x4(m.specular).as_ptr());
        lighting::glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m.shininess as f32);
        gl::glLoadMatrixd(scene.modelview.to_cols_array().as_ptr());
    }
    gl::glDisable(GL_DITHER);
    gl::glEnable(GL_DEPTH_TEST);
    gl::glEnable(GL_LIGHTING);
    gl::glEnable(GL_LIGHT0);
    gl::glEnable(GL_NORMALIZE);
    gl::glClearColor(0.0, 0.0, 0.0, 0.0);
    gl::glShadeModel(shading.gl_mode());
    gl::glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for strip in &scene.surface.tessellate(segments).strips {
        gl::glBegin(GL_QUAD_STRIP);
        for v in strip {
            vertex::glNormal3d(v.normal.x, v.normal.y, v.normal.z);
            vertex::glVertex3d(v.position.x, v.position.y, v.position.z);
        }
        gl::glEnd();
    }
    gl::glFinish();
    assert_eq!(gl::glGetError(), GL_NO_ERROR);
    // SAFETY: ctx is live and current; destroying it unbinds it.
    unsafe { OSMesaDestroyContext(ctx) };
    buffer
        .chunks_exact(4)
        .map(|p| [p[0], p[1], p[2], p[3]])
        .collect()
}

#[test]
fn the_study_draws_what_the_c_entry_points_draw() {
    // The study submits Context commands; a C program calling the entry points with the same
    // values must get the same bytes.
    let scene = close_light_plane();
    for (segments, shading) in [
        (2, Shading::Gouraud),
        (2, Shading::Phong),
        (5, Shading::Flat),
    ] {
        let study_pixels = scene
            .render(&scene.surface.tessellate(segments), shading, 1)
            .pixels;
        let c_pixels = render_through_entry_points(&scene, segments, shading);
        assert!(study_pixels.iter().any(|p| p[3] != 0));
        assert!(study_pixels == c_pixels, "{shading:?} {segments}");
    }
}
