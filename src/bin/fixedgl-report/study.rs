//! `fixedgl-report shading`: the shading study of issue #8. Renders the paper's scenes (a lit
//! sphere, a plane, a torus) with flat, Gouraud and Phong shading at 8 to 256 segments and both
//! specular models, measures each image against the exact ray-cast reference
//! ([`fixedgl::study`]) and the time per frame, and writes a table, an error-against-time plot
//! and side-by-side figures (like the paper's figures 4 to 11).
//!
//! Usage: `fixedgl-report shading --out DIR [--publish DIR] [--readme FILE] [--size N]
//! [--frames N] [--rounds N]`. Writes DIR/shading/{shading.md, shading.tsv, *.png}; with --publish, also
//! DIR/shading.md and the PNGs; with --readme, the block between `<!-- shading:begin -->` and
//! `<!-- shading:end -->`.

use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use fixedgl::study::{
    self, Errors, ReferenceImage, Rendered, SEGMENTS, SPECULAR_MODELS, Shading, StudyScene,
};
use image::{Rgb, RgbImage};

use crate::plot;

const USAGE: &str = "usage: fixedgl-report shading --out DIR [--publish DIR] [--readme FILE] [--size N] [--frames N]
                               [--rounds N]
  --out DIR       output directory (writes DIR/shading/)
  --publish DIR   also write DIR/shading.md and its PNGs
  --readme FILE   replace the block between <!-- shading:begin --> and <!-- shading:end --> in FILE
  --size N        image size in pixels (default 192)
  --frames N      frames per measurement, the first one untimed (default 6)
  --rounds N      measurements per image, alternating the shading models; the fastest frame counts
                  (default 3)";

struct Args {
    rounds: usize,
    out: PathBuf,
    publish: Option<PathBuf>,
    readme: Option<PathBuf>,
    size: usize,
    frames: usize,
}

fn parse_args(args: impl Iterator<Item = String>) -> Result<Args, String> {
    let mut it = args;
    let (mut out, mut publish, mut readme) = (None, None, None);
    let (mut size, mut frames, mut rounds) = (192, 6, 3);
    while let Some(arg) = it.next() {
        let mut value = || it.next().ok_or(format!("{arg} needs a value"));
        match arg.as_str() {
            "--out" => out = Some(PathBuf::from(value()?)),
            "--publish" => publish = Some(PathBuf::from(value()?)),
            "--readme" => readme = Some(PathBuf::from(value()?)),
            "--size" => size = value()?.parse().map_err(|_| "bad --size".to_string())?,
            "--frames" => frames = value()?.parse().map_err(|_| "bad --frames".to_string())?,
            "--rounds" => rounds = value()?.parse().map_err(|_| "bad --rounds".to_string())?,
            "-h" | "--help" => return Err(String::new()),
            other => return Err(format!("unknown argument '{other}'")),
        }
    }
    if readme.is_some() && publish.is_none() {
        return Err("--readme needs --publish DIR".to_string());
    }
    if !(16..=1024).contains(&size) || frames == 0 || rounds == 0 {
        return Err("--size must be 16..1024, --frames and --rounds at least 1".to_string());
    }
    Ok(Args {
        rounds,
        out: out.ok_or("--out DIR is required")?,
        publish,
        readme,
        size,
        frames,
    })
}

/// One measurement.
struct Row {
    scene: String,
    specular: &'static str,
    shading: Shading,
    segments: usize,
    vertices: usize,
    /// The fastest frame, and the median frame of its round.
    ms: f64,
    ms_median: f64,
    errors: Errors,
    gl_error: bool,
}

/// The segment counts shown in the figures.
const FIGURE_SEGMENTS: [usize; 2] = [8, 32];
/// Difference images are scaled by this for visibility.
const DIFF_GAIN: u32 = 4;

pub fn main(args: impl Iterator<Item = String>) -> ExitCode {
    let args = match parse_args(args) {
        Ok(a) => a,
        Err(e) => {
            if !e.is_empty() {
                eprintln!("fixedgl-report shading: {e}");
            }
            eprintln!("{USAGE}");
            return ExitCode::from(2);
        }
    };
    let dir = args.out.join("shading");
    if let Err(e) = fs::create_dir_all(&dir) {
        eprintln!(
            "fixedgl-report shading: cannot create {}: {e}",
            dir.display()
        );
        return ExitCode::from(2);
    }
    let started = Instant::now();
    let mut rows = Vec::new();
    let mut figures = Vec::new();
    for model in SPECULAR_MODELS {
        for scene in study::paper_scenes(args.size, model) {
            let t = Instant::now();
            let reference = scene.reference();
            let reference_ms = t.elapsed().as_secs_f64() * 1e3;
            let mut panels: Vec<(usize, Vec<Rendered>)> = Vec::new();
            for segments in SEGMENTS {
                let mesh = scene.surface.tessellate(segments);
                // Rounds alternate the shading models so that a slow spell of the shared
                // machine does not land on one of them; the fastest frame of all rounds counts.
                let mut images: Vec<Rendered> = Vec::new();
                for round in 0..args.rounds {
                    for (k, shading) in Shading::ALL.into_iter().enumerate() {
                        let rendered = scene.render(&mesh, shading, args.frames);
                        if round == 0 {
                            images.push(rendered);
                        } else if rendered.ms_per_frame < images[k].ms_per_frame {
                            images[k].ms_per_frame = rendered.ms_per_frame;
                            images[k].ms_median = rendered.ms_median;
                        }
                    }
                }
                for (shading, rendered) in Shading::ALL.into_iter().zip(&images) {
                    let errors = study::compare(&reference, rendered, 0);
                    let row = Row {
                        scene: scene.name.clone(),
                        specular: study::specular_name(model),
                        shading,
                        segments,
                        vertices: mesh.vertex_count(),
                        ms: rendered.ms_per_frame,
                        ms_median: rendered.ms_median,
                        errors,
                        gl_error: rendered.error.is_some(),
                    };
                    println!(
                        "{:<10} {:<16} {:<7} {:>3} seg {:>8.3} ms  mean {:>6.3}  max {:>3}  >1 {:>6.2}%  highlight mean {:>7.3} max {:>3}{}",
                        row.scene,
                        row.specular,
                        shading.name(),
                        segments,
                        row.ms,
                        errors.mean,
                        errors.max,
                        100.0 * errors.off_by_more_than_1,
                        errors.highlight_mean,
                        errors.highlight_max,
                        if row.gl_error { "  GL ERROR" } else { "" }
                    );
                    rows.push(row);
                }
                if FIGURE_SEGMENTS.contains(&segments) {
                    panels.push((segments, images));
                }
            }
            println!("{:<10} reference ray cast {reference_ms:.1} ms", scene.name);
            let png = format!("shading_{}.png", scene.name);
            if let Err(e) = figure(&scene, &reference, &panels).save(dir.join(&png)) {
                eprintln!("fixedgl-report shading: cannot write {png}: {e}");
                return ExitCode::from(2);
            }
            figures.push((scene.name.clone(), study::specular_name(model), png));
        }
    }
    let shininess_png = "shading_shininess.png";
    let (image, shininess) = shininess_figure(args.size);
    if let Err(e) = image.save(dir.join(shininess_png)) {
        eprintln!("fixedgl-report shading: cannot write {shininess_png}: {e}");
        return ExitCode::from(2);
    }
    figures.push((
        "shininess".to_string(),
        "Blinn-Phong",
        shininess_png.to_string(),
    ));
    let plot_png = "shading_error_vs_time.png";
    if let Err(e) = error_plot(&rows).save(dir.join(plot_png)) {
        eprintln!("fixedgl-report shading: cannot write {plot_png}: {e}");
        return ExitCode::from(2);
    }
    let markdown = document(&rows, &figures, &shininess, plot_png, &args);
    let mut failed = write(&dir.join("shading.md"), &markdown);
    failed |= write(&dir.join("shading.tsv"), &tsv(&rows));
    if let Some(publish) = &args.publish {
        if let Err(e) = fs::create_dir_all(publish) {
            eprintln!(
                "fixedgl-report shading: cannot create {}: {e}",
                publish.display()
            );
            return ExitCode::from(2);
        }
        failed |= write(&publish.join("shading.md"), &markdown);
        let pngs = figures.iter().map(|f| f.2.as_str()).chain([plot_png]);
        for png in pngs {
            if let Err(e) = fs::copy(dir.join(png), publish.join(png)) {
                eprintln!("fixedgl-report shading: cannot publish {png}: {e}");
                failed = true;
            }
        }
        if let Some(readme) = &args.readme {
            let block = readme_block(&rows, publish, plot_png);
            let text = fs::read_to_string(readme).unwrap_or_default();
            match splice(&text, &block) {
                Some(updated) => failed |= write(readme, &updated),
                None => {
                    eprintln!(
                        "fixedgl-report shading: {} has no <!-- shading:begin/end --> markers",
                        readme.display()
                    );
                    failed = true;
                }
            }
        }
    }
    let gl_errors = rows.iter().filter(|r| r.gl_error).count();
    println!(
        "fixedgl-report shading: {} measurements in {:.1} s; wrote {}/shading.md{}",
        rows.len(),
        started.elapsed().as_secs_f64(),
        dir.display(),
        if gl_errors > 0 {
            format!(" ({gl_errors} raised a GL error)")
        } else {
            String::new()
        }
    );
    if failed || gl_errors > 0 {
        return ExitCode::from(1);
    }
    ExitCode::SUCCESS
}

fn write(path: &Path, text: &str) -> bool {
    match fs::write(path, text) {
        Ok(()) => false,
        Err(e) => {
            eprintln!(
                "fixedgl-report shading: cannot write {}: {e}",
                path.display()
            );
            true
        }
    }
}

/// Replace the text between the shading markers.
fn splice(readme: &str, block: &str) -> Option<String> {
    const BEGIN: &str = "<!-- shading:begin -->";
    const END: &str = "<!-- shading:end -->";
    let start = readme.find(BEGIN)? + BEGIN.len();
    let end = readme[start..].find(END)? + start;
    Some(format!("{}\n{}{}", &readme[..start], block, &readme[end..]))
}

fn tsv(rows: &[Row]) -> String {
    let mut s = String::from(
        "scene\tspecular\tshading\tsegments\tvertices\tms_fastest\tms_median\tmean_lsb\tmax_lsb\tgt1_pct\thighlight_pixels\thighlight_mean_lsb\thighlight_max_lsb\tcoverage_mismatch\n",
    );
    for r in rows {
        let e = &r.errors;
        let _ = writeln!(
            s,
            "{}\t{}\t{}\t{}\t{}\t{:.4}\t{:.4}\t{:.4}\t{}\t{:.4}\t{}\t{:.4}\t{}\t{}",
            r.scene,
            r.specular,
            r.shading.name(),
            r.segments,
            r.vertices,
            r.ms,
            r.ms_median,
            e.mean,
            e.max,
            100.0 * e.off_by_more_than_1,
            e.highlight_pixels,
            e.highlight_mean,
            e.highlight_max,
            e.coverage_mismatch
        );
    }
    s
}

const DEFINITIONS: &str = "Errors are in 8-bit steps (LSB): per pixel, the largest RGB difference from the exact \
reference (the surface ray-cast and lit in f64 at every pixel centre), over the pixels both images cover \
(\"edge px\" counts the pixels only one covers: the polygonal silhouette against the true one). \
\">1 LSB\" is the share of covered pixels more than 1 LSB off. The highlight region is where the \
reference's specular contribution exceeds 0.1 (about 26 LSB). Times are the fastest timed frame \
(clear, draw, glFinish; the least disturbed measurement on a machine shared with other jobs): \
compare them within a run.";

fn document(
    rows: &[Row],
    figures: &[(String, &'static str, String)],
    shininess: &[(f64, Errors)],
    plot_png: &str,
    args: &Args,
) -> String {
    let mut s =
        String::from("# Shading study: flat, Gouraud and Phong against the exact reference\n\n");
    let _ = writeln!(
        s,
        "Generated by `make report` (`fixedgl-report shading`): the paper's scenes (section 6, figures \
4 to 11) at {0}x{0} pixels, each surface tessellated with its vertices on the true surface and exact \
normals, drawn by fixedgl with glShadeModel GL_FLAT, GL_SMOOTH and GL_PHONG_WIN, with the GL \
Blinn-Phong specular term and with Torrance-Sparrow (GL_FIXEDGL_torrance_sparrow; roughness 0.25, F0 \
0.25, Schlick's Fresnel). Times: the fastest of {1} frames after an untimed one, in each of {2} \
rounds that alternate the shading models.\n\n{DEFINITIONS}\n",
        args.size,
        if args.frames > 1 { args.frames - 1 } else { 1 },
        args.rounds
    );
    let _ = writeln!(s, "![highlight error against time per frame]({plot_png})\n");
    let _ = writeln!(
        s,
        "The plot: one panel per scene and specular model; x is the time per frame (ms, log), y the \
mean error in the highlight region (LSB, log from 0.001; 0 is drawn in the bottom band); one curve per shading \
model, its points the tessellations 8 to 256 segments (labelled at the ends).\n"
    );
    s.push_str(&needed_segments(rows));
    s.push_str("## Figures\n\n");
    let _ = writeln!(
        s,
        "Each figure: the reference, then flat, Gouraud and Phong, then their differences from the \
reference (x{DIFF_GAIN}), at {} and {} segments (one row each).\n",
        FIGURE_SEGMENTS[0], FIGURE_SEGMENTS[1]
    );
    for (scene, specular, png) in figures {
        if scene == "shininess" {
            let _ = writeln!(
                s,
                "### Low and high shininess (the paper's figures 4 and 5)\n\nThe sphere with \
Phong shading at {SHININESS_SEGMENTS} segments, reference and fixedgl side by side for shininess \
{}:\n\n![shininess]({png})\n",
                shininess
                    .iter()
                    .map(|(e, errors)| format!(
                        "{e} (highlight mean error {:.2} LSB, max {})",
                        errors.highlight_mean, errors.highlight_max
                    ))
                    .collect::<Vec<_>>()
                    .join(" and ")
            );
            continue;
        }
        let _ = writeln!(s, "### {scene} ({specular})\n\n![{scene}]({png})\n");
    }
    s.push_str("## All measurements\n\n");
    s.push_str(
        "| scene | specular | shading | segments | vertices | ms/frame | mean | max | >1 LSB % | highlight px | highlight mean | highlight max | edge px |\n",
    );
    s.push_str("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for r in rows {
        let e = &r.errors;
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {:.3} | {:.3} | {} | {:.2} | {} | {:.3} | {} | {} |",
            r.scene,
            r.specular,
            r.shading.name(),
            r.segments,
            r.vertices,
            r.ms,
            e.mean,
            e.max,
            100.0 * e.off_by_more_than_1,
            e.highlight_pixels,
            e.highlight_mean,
            e.highlight_max,
            e.coverage_mismatch
        );
    }
    s
}

/// The README block: the highlight error of each shading model at a few tessellations, the time at
/// 64 segments, and the plot.
fn readme_block(rows: &[Row], publish: &Path, plot_png: &str) -> String {
    let doc = format!("{}/shading.md", publish.display());
    let mut s = format!(
        "Highlight-region mean error (LSB) against the exact ray-cast reference, by segments, and \
the time per frame at 64 segments (full table, definitions and figures: [{doc}]({doc})):\n\n"
    );
    s.push_str("| scene | specular | shading | 8 | 16 | 32 | 64 | 128 | 256 | ms @64 |\n");
    s.push_str("|---|---|---|---|---|---|---|---|---|---|\n");
    let mut keys: Vec<(&str, &str, Shading)> = Vec::new();
    for r in rows {
        let key = (r.scene.as_str(), r.specular, r.shading);
        if !keys.contains(&key) {
            keys.push(key);
        }
    }
    for (scene, specular, shading) in keys {
        let mut line = format!("| {scene} | {specular} | {} |", shading.name());
        for segments in SEGMENTS {
            let value = rows.iter().find(|r| {
                r.scene == scene
                    && r.specular == specular
                    && r.shading == shading
                    && r.segments == segments
            });
            let _ = write!(
                line,
                " {} |",
                value.map_or("NA".to_string(), |r| format!(
                    "{:.2}",
                    r.errors.highlight_mean
                ))
            );
        }
        let ms = rows.iter().find(|r| {
            r.scene == scene && r.specular == specular && r.shading == shading && r.segments == 64
        });
        let _ = writeln!(
            line,
            " {} |",
            ms.map_or("NA".to_string(), |r| format!("{:.2}", r.ms))
        );
        s.push_str(&line);
    }
    s.push_str(&needed_segments(rows));
    let _ = writeln!(
        s,
        "\n![shading error against time]({}/{plot_png})",
        publish.display()
    );
    s
}

/// The fewest segments at which each shading model brings the highlight mean error below 1 LSB,
/// and the time per frame it takes there, per scene and specular model.
fn needed_segments(rows: &[Row]) -> String {
    let mut s = String::from(
        "\nSegments (and ms per frame) each model needs for a highlight mean error below 1 LSB:\n\n",
    );
    let mut keys: Vec<(&str, &str)> = Vec::new();
    for r in rows {
        if !keys.contains(&(r.scene.as_str(), r.specular)) {
            keys.push((r.scene.as_str(), r.specular));
        }
    }
    for (scene, specular) in keys {
        let mut parts = Vec::new();
        for shading in Shading::ALL {
            let first = rows.iter().find(|r| {
                r.scene == scene
                    && r.specular == specular
                    && r.shading == shading
                    && r.errors.highlight_pixels > 0
                    && r.errors.highlight_mean < 1.0
            });
            parts.push(match first {
                Some(r) => format!("{} {} ({:.2} ms)", shading.name(), r.segments, r.ms),
                None => format!(
                    "{} more than {}",
                    shading.name(),
                    SEGMENTS[SEGMENTS.len() - 1]
                ),
            });
        }
        let _ = writeln!(s, "* {scene} ({specular}): {}.", parts.join(", "));
    }
    s
}

fn rgb(p: [u8; 4]) -> Rgb<u8> {
    Rgb([p[0], p[1], p[2]])
}

/// Copy a bottom-first image into `canvas` with its top-left corner at (x, y).
fn blit(
    canvas: &mut RgbImage,
    x: u32,
    y: u32,
    width: usize,
    height: usize,
    pixel: impl Fn(usize) -> Rgb<u8>,
) {
    for row in 0..height {
        for col in 0..width {
            let src = (height - 1 - row) * width + col;
            canvas.put_pixel(x + col as u32, y + row as u32, pixel(src));
        }
    }
}

/// Reference, flat, Gouraud, Phong and the three differences, one row per tessellation.
fn figure(
    scene: &StudyScene,
    reference: &ReferenceImage,
    panels: &[(usize, Vec<Rendered>)],
) -> RgbImage {
    let (w, h) = (scene.width, scene.height);
    let gap = 4u32;
    let label = 16u32;
    let columns = 7u32;
    let width = columns * (w as u32 + gap) + gap;
    let height = panels.len() as u32 * (h as u32 + label + gap) + gap;
    let mut canvas = RgbImage::from_pixel(width, height, Rgb([255, 255, 255]));
    let black = Rgb([0, 0, 0]);
    for (row, (segments, images)) in panels.iter().enumerate() {
        let y = gap + row as u32 * (h as u32 + label + gap);
        let mut titles = vec!["REFERENCE".to_string()];
        titles.extend(
            Shading::ALL
                .iter()
                .map(|s| format!("{} {segments}", s.name())),
        );
        titles.extend(
            Shading::ALL
                .iter()
                .map(|s| format!("{} DIFF X{DIFF_GAIN}", s.name())),
        );
        for (c, title) in titles.iter().enumerate() {
            let x = gap + c as u32 * (w as u32 + gap);
            plot::text(&mut canvas, x as i32, y as i32 + 2, title, 2, black);
        }
        let top = y + label;
        blit(&mut canvas, gap, top, w, h, |k| rgb(reference.pixels[k]));
        for (c, image) in images.iter().enumerate() {
            let x = gap + (c as u32 + 1) * (w as u32 + gap);
            blit(&mut canvas, x, top, w, h, |k| rgb(image.pixels[k]));
            let x = gap + (c as u32 + 4) * (w as u32 + gap);
            blit(&mut canvas, x, top, w, h, |k| {
                let covered = reference.coverage[k] || image.pixels[k][3] != 0;
                if !covered {
                    return Rgb([0, 0, 0]);
                }
                let d = |i: usize| {
                    let v = u32::from(reference.pixels[k][i].abs_diff(image.pixels[k][i]));
                    (v * DIFF_GAIN).min(255) as u8
                };
                Rgb([d(0), d(1), d(2)])
            });
        }
    }
    canvas
}

/// The tessellation of the shininess figure.
const SHININESS_SEGMENTS: usize = 64;

/// The paper's figures 4 and 5: the sphere at a low and a high shininess, reference and Phong.
fn shininess_figure(size: usize) -> (RgbImage, Vec<(f64, Errors)>) {
    let base = study::paper_scenes(
        size,
        fixedgl::reference::lighting::SpecularModel::BlinnPhong,
    )
    .into_iter()
    .next()
    .expect("the sphere scene");
    let exponents = [5.0, 100.0];
    let gap = 4u32;
    let label = 16u32;
    let w = size as u32;
    let mut canvas = RgbImage::from_pixel(
        4 * (w + gap) + gap,
        w + label + 2 * gap,
        Rgb([255, 255, 255]),
    );
    let mut errors = Vec::new();
    for (k, &exponent) in exponents.iter().enumerate() {
        let mut scene = base.clone();
        scene.material.shininess = exponent;
        let reference = scene.reference();
        let mesh = scene.surface.tessellate(SHININESS_SEGMENTS);
        let phong = scene.render(&mesh, Shading::Phong, 1);
        errors.push((exponent, study::compare(&reference, &phong, 0)));
        for (c, (title, pixels)) in [
            (format!("REFERENCE S={exponent}"), &reference.pixels),
            (format!("PHONG S={exponent}"), &phong.pixels),
        ]
        .into_iter()
        .enumerate()
        {
            let x = gap + (2 * k as u32 + c as u32) * (w + gap);
            plot::text(
                &mut canvas,
                x as i32,
                gap as i32 + 2,
                &title,
                2,
                Rgb([0, 0, 0]),
            );
            blit(&mut canvas, x, gap + label, size, size, |i| rgb(pixels[i]));
        }
    }
    (canvas, errors)
}

const PLOT_COLORS: [Rgb<u8>; 3] = [Rgb([200, 40, 40]), Rgb([40, 90, 210]), Rgb([20, 150, 60])];

fn put(img: &mut RgbImage, x: i32, y: i32, c: Rgb<u8>) {
    if x >= 0 && y >= 0 && (x as u32) < img.width() && (y as u32) < img.height() {
        img.put_pixel(x as u32, y as u32, c);
    }
}

fn line(img: &mut RgbImage, (x0, y0): (i32, i32), (x1, y1): (i32, i32), c: Rgb<u8>) {
    let steps = (x1 - x0).abs().max((y1 - y0).abs()).max(1);
    for k in 0..=steps {
        let t = k as f64 / steps as f64;
        let x = x0 as f64 + t * (x1 - x0) as f64;
        let y = y0 as f64 + t * (y1 - y0) as f64;
        put(img, x.round() as i32, y.round() as i32, c);
        put(img, x.round() as i32, y.round() as i32 + 1, c);
    }
}

/// One panel per (scene, specular model): highlight mean error against ms per frame.
fn error_plot(rows: &[Row]) -> RgbImage {
    let mut panels: Vec<(String, &str)> = Vec::new();
    for r in rows {
        let key = (r.scene.clone(), r.specular);
        if !panels.contains(&key) {
            panels.push(key);
        }
    }
    let (pw, ph) = (420i32, 300i32);
    let columns = 3i32;
    let panel_rows = (panels.len() as i32 + columns - 1) / columns;
    let legend = 30i32;
    let mut img = RgbImage::from_pixel(
        (columns * pw) as u32,
        (panel_rows * ph + legend) as u32,
        Rgb([255, 255, 255]),
    );
    let black = Rgb([0, 0, 0]);
    let grid = Rgb([225, 225, 225]);
    // Shared axes: x decades covering every time, y from 0.01 to 100 LSB plus a zero band.
    let times: Vec<f64> = rows.iter().map(|r| r.ms).filter(|t| *t > 0.0).collect();
    let lo = times
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min)
        .max(1e-3);
    let hi = times.iter().copied().fold(0.0, f64::max).max(lo * 10.0);
    let (xe0, xe1) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
    let (ye0, ye1) = (-3i32, 3i32);
    for (index, (scene, specular)) in panels.iter().enumerate() {
        let ox = (index as i32 % columns) * pw;
        let oy = legend + (index as i32 / columns) * ph;
        let (x0, x1) = (ox + 50, ox + pw - 15);
        let (y0, y1) = (oy + 25, oy + ph - 55);
        let zero_y = y1 + 14;
        let xmap = |t: f64| {
            let f = (t.max(1e-9).log10() - xe0 as f64) / (xe1 - xe0) as f64;
            x0 + (f * (x1 - x0) as f64).round() as i32
        };
        let ymap = |v: f64| {
            if v <= 0.0 {
                return zero_y;
            }
            let f = (v.log10().clamp(ye0 as f64, ye1 as f64) - ye0 as f64) / (ye1 - ye0) as f64;
            y1 - (f * (y1 - y0) as f64).round() as i32
        };
        for e in xe0..=xe1 {
            let x = xmap(10f64.powi(e));
            for y in y0..=zero_y + 4 {
                put(&mut img, x, y, grid);
            }
            let l = decade(e);
            plot::text(
                &mut img,
                x - plot::text_width(&l, 2) / 2,
                zero_y + 10,
                &l,
                2,
                black,
            );
        }
        for e in ye0..=ye1 {
            let y = ymap(10f64.powi(e));
            for x in x0..=x1 {
                put(&mut img, x, y, grid);
            }
            let l = decade(e);
            plot::text(
                &mut img,
                x0 - 6 - plot::text_width(&l, 2),
                y - 5,
                &l,
                2,
                black,
            );
        }
        plot::text(
            &mut img,
            x0 - 6 - plot::text_width("0", 2),
            zero_y - 5,
            "0",
            2,
            black,
        );
        let title = format!("{scene} {specular}");
        plot::text(&mut img, x0, oy + 6, &title, 2, black);
        plot::text(
            &mut img,
            x1 - plot::text_width("MS/FRAME", 2),
            zero_y + 26,
            "MS/FRAME",
            2,
            black,
        );
        for (s, shading) in Shading::ALL.iter().enumerate() {
            let points: Vec<(i32, i32, usize)> = rows
                .iter()
                .filter(|r| &r.scene == scene && r.specular == *specular && r.shading == *shading)
                .map(|r| (xmap(r.ms), ymap(r.errors.highlight_mean), r.segments))
                .collect();
            for pair in points.windows(2) {
                line(
                    &mut img,
                    (pair[0].0, pair[0].1),
                    (pair[1].0, pair[1].1),
                    PLOT_COLORS[s],
                );
            }
            for (k, &(x, y, segments)) in points.iter().enumerate() {
                for dy in -2..=2 {
                    for dx in -2..=2 {
                        put(&mut img, x + dx, y + dy, PLOT_COLORS[s]);
                    }
                }
                if k == 0 || k + 1 == points.len() {
                    plot::text(
                        &mut img,
                        x + 4,
                        y - 12,
                        &segments.to_string(),
                        1,
                        PLOT_COLORS[s],
                    );
                }
            }
        }
    }
    let mut x = 10;
    plot::text(
        &mut img,
        x,
        8,
        "HIGHLIGHT MEAN ERROR (LSB) AGAINST MS PER FRAME:",
        2,
        black,
    );
    x += plot::text_width("HIGHLIGHT MEAN ERROR (LSB) AGAINST MS PER FRAME:", 2) + 16;
    for (s, shading) in Shading::ALL.iter().enumerate() {
        for dy in 0..10 {
            for dx in 0..10 {
                put(&mut img, x + dx, 8 + dy, PLOT_COLORS[s]);
            }
        }
        plot::text(&mut img, x + 14, 8, shading.name(), 2, PLOT_COLORS[s]);
        x += 14 + plot::text_width(shading.name(), 2) + 20;
    }
    img
}

fn decade(e: i32) -> String {
    match e {
        e if e >= 0 => 10u64.pow(e as u32).to_string(),
        e => format!("0.{}1", "0".repeat((-e - 1) as usize)),
    }
}
