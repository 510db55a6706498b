//! fixedgl-report: differential harness comparing fixedgl with Mesa's OSMesa.
//!
//! Usage: `fixedgl-report --out DIR [--frames N] [--scenes a,b,...] [--check] [--lib PATH]
//!         [--rounds N] [--lp-threads N] [--timeout SECS]`, or `fixedgl-report --bench ...`
//! for the benchmark (see `bench.rs`).
//!
//! Every scene in `c_tests/scenes/` is built twice (against Mesa's headers with
//! `-lOSMesa`, and against `include/` with `-lfixedgl`), run under Mesa llvmpipe (the
//! reference), Mesa softpipe (the yardstick), fixedgl linked and fixedgl through
//! `LD_PRELOAD`, and compared. See `c_tests/scene.h` for the scene protocol.
//!
//! `fixedgl-report shading ...` runs the shading study instead (see `study.rs`).

mod bench;
mod curves;
mod metrics;
mod plot;
mod report;
mod runner;
mod scenes;
mod study;

use std::fs;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Duration;

use metrics::Img;
use report::{RunInfo, SceneResult};
use runner::{INSTALL_CMD, RunResult};
use scenes::Scene;

const USAGE: &str =
    "usage: fixedgl-report --out DIR [--frames N] [--scenes a,b,...] [--check] [--lib PATH]
                      [--rounds N] [--lp-threads N] [--timeout SECS]
  --out DIR        output directory (build/, images/, report.tsv, report.md, error_vs_time.png)
  --frames N       frames per scene run (default 5)
  --scenes LIST    comma-separated scene names (default: all of c_tests/scenes/*.c)
  --check          exit 1 if any scene's fixedgl (linked or LD_PRELOAD) gt1_pct exceeds its
                   budget or fails to build or run
  --lib PATH       directory holding libfixedgl.so (or the .so itself); default: the
                   directory of this executable (target/release or target/debug)
  --rounds N       alternating timing rounds of llvmpipe and fixedgl (default 3, 1 if frames is 1)
  --lp-threads N   LP_NUM_THREADS for llvmpipe (default: number of CPUs, at most 32)
  --timeout SECS   kill a build or run after SECS seconds (default 60)
  --publish DIR    also write DIR/report.md (summary and compact table) and DIR/error_vs_time.png
  --readme FILE    replace the block between <!-- report:begin --> and <!-- report:end --> in FILE
                   with the summary, the table and the plot (from --publish DIR)
       fixedgl-report shading --help   the shading study (flat, Gouraud, Phong against the exact reference)";

struct Args {
    out: PathBuf,
    frames: u32,
    scenes: Option<Vec<String>>,
    check: bool,
    lib: Option<PathBuf>,
    rounds: Option<u32>,
    lp_threads: Option<u32>,
    timeout: u64,
    publish: Option<PathBuf>,
    readme: Option<PathBuf>,
}

fn parse_args() -> Result<Args, String> {
    let mut it = std::env::args().skip(1);
    let mut a = Args {
        out: PathBuf::new(),
        frames: 5,
        scenes: None,
        check: false,
        lib: None,
        rounds: None,
        lp_threads: None,
        timeout: 60,
        publish: None,
        readme: None,
    };
    let mut out = None;
    fn num<T: std::str::FromStr>(flag: &str, v: Option<String>) -> Result<T, String> {
        let v = v.ok_or_else(|| format!("{flag} needs a value"))?;
        v.parse()
            .map_err(|_| format!("bad value for {flag}: '{v}'"))
    }
    while let Some(arg) = it.next() {
        match arg.as_str() {
            "--out" => out = Some(PathBuf::from(it.next().ok_or("--out needs a value")?)),
            "--frames" => a.frames = num("--frames", it.next())?,
            "--scenes" => {
                let v = it.next().ok_or("--scenes needs a value")?;
                a.scenes = Some(
                    v.split(',')
                        .map(|s| s.trim().trim_end_matches(".c").to_string())
                        .filter(|s| !s.is_empty())
                        .collect(),
                );
            }
            "--check" => a.check = true,
            "--lib" => a.lib = Some(PathBuf::from(it.next().ok_or("--lib needs a value")?)),
            "--rounds" => a.rounds = Some(num("--rounds", it.next())?),
            "--lp-threads" => a.lp_threads = Some(num("--lp-threads", it.next())?),
            "--timeout" => a.timeout = num("--timeout", it.next())?,
            "--publish" => {
                a.publish = Some(PathBuf::from(it.next().ok_or("--publish needs a value")?))
            }
            "--readme" => {
                a.readme = Some(PathBuf::from(it.next().ok_or("--readme needs a value")?))
            }
            "-h" | "--help" => return Err(String::new()),
            other => return Err(format!("unknown argument '{other}'")),
        }
    }
    a.out = out.ok_or("--out DIR is required")?;
    if a.frames == 0 {
        return Err("--frames must be at least 1".to_string());
    }
    if a.readme.is_some() && a.publish.is_none() {
        return Err("--readme needs --publish DIR (the README links the plot there)".to_string());
    }
    if a.rounds == Some(0) {
        return Err("--rounds must be at least 1".to_string());
    }
    Ok(a)
}

pub(crate) fn absolute(p: &Path) -> PathBuf {
    fs::canonicalize(p).unwrap_or_else(|_| {
        if p.is_absolute() {
            p.to_path_buf()
        } else {
            std::env::current_dir()
                .map(|d| d.join(p))
                .unwrap_or_else(|_| p.to_path_buf())
        }
    })
}

fn median(mut v: Vec<f64>) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    v.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
    let n = v.len();
    Some(if n % 2 == 1 {
        v[n / 2]
    } else {
        (v[n / 2 - 1] + v[n / 2]) / 2.0
    })
}

/// Builds and runs a small OSMesa program; Err with a message when OSMesa is unusable.
pub(crate) fn probe_osmesa(build: &Path, timeout: Duration) -> Result<(), String> {
    let src = build.join("osmesa_probe.c");
    let exe = build.join("osmesa_probe");
    let code = "#include <GL/gl.h>\n#include <GL/osmesa.h>\n#include <stddef.h>\n\
        int main(void) {\n  static unsigned char buf[4 * 4 * 4];\n\
        OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);\n\
        if (!c) return 3;\n  if (!OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 4, 4)) return 4;\n\
        glClearColor(1.0f, 0.0f, 0.0f, 1.0f);\n  glClear(GL_COLOR_BUFFER_BIT);\n  glFinish();\n\
        OSMesaDestroyContext(c);\n  return buf[0] == 255 ? 0 : 5;\n}\n";
    fs::write(&src, code).map_err(|e| format!("cannot write {}: {e}", src.display()))?;
    let log = build.join("osmesa_probe.log");
    let b = runner::start_build(&src, &exe, None, &["-lOSMesa".to_string()], &log);
    if let Err(e) = b.finish(timeout) {
        let text = fs::read_to_string(&log).unwrap_or_default();
        return Err(format!(
            "OSMesa (libOSMesa / GL/osmesa.h) not usable: building a probe with `{} -lOSMesa` failed ({e}):\n{}",
            runner::compiler(),
            text.trim()
        ));
    }
    let mut child = std::process::Command::new(&exe)
        .env("GALLIUM_DRIVER", "llvmpipe")
        .spawn()
        .map_err(|e| format!("cannot run OSMesa probe: {e}"))?;
    match runner::wait_timeout(&mut child, timeout) {
        Ok(st) if st.success() => Ok(()),
        Ok(st) => Err(format!(
            "the OSMesa probe program failed ({}): OSMesa context creation or rendering does not work",
            runner::describe_status(&st)
        )),
        Err(e) => Err(format!("the OSMesa probe program failed: {e}")),
    }
}

/// Checks that `lib` defines the entry points a preload must interpose; without them
/// an LD_PRELOAD run would silently render with Mesa and look perfect.
fn preload_exports_problem(lib: &Path, timeout: Duration) -> Option<String> {
    const REQUIRED: &[&str] = &[
        "OSMesaCreateContextExt",
        "OSMesaMakeCurrent",
        "glFinish",
        "glClear",
    ];
    let log = std::env::temp_dir().join(format!("fixedgl-report-nm-{}.txt", std::process::id()));
    let f = fs::File::create(&log).ok()?;
    let child = std::process::Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(lib)
        .stdout(f)
        .stderr(std::process::Stdio::null())
        .spawn();
    let Ok(mut child) = child else {
        let _ = fs::remove_file(&log);
        return None; // no nm: rely on the renderer check
    };
    let ok = matches!(runner::wait_timeout(&mut child, timeout), Ok(st) if st.success());
    let text = fs::read_to_string(&log).unwrap_or_default();
    let _ = fs::remove_file(&log);
    if !ok {
        return Some(format!("`nm -D` cannot read {}", lib.display()));
    }
    let defined: std::collections::HashSet<&str> = text
        .lines()
        .filter_map(|l| l.split_whitespace().last())
        .map(|s| s.split('@').next().unwrap_or(s))
        .collect();
    let missing: Vec<&str> = REQUIRED
        .iter()
        .copied()
        .filter(|s| !defined.contains(s))
        .collect();
    (!missing.is_empty())
        .then(|| format!("{} does not export {}", lib.display(), missing.join(", ")))
}

struct Env {
    headers_problem: Option<String>,
    preload_problem: Option<String>,
    root: PathBuf,
    build: PathBuf,
    images: PathBuf,
    libdir: PathBuf,
    libfile: PathBuf,
    frames: u32,
    rounds: u32,
    lp_threads: u32,
    timeout: Duration,
}

fn save(img: &Img, path: &Path, r: &mut SceneResult) {
    if let Err(e) = metrics::save_png_rgb(img, path) {
        r.notes.push(format!("png_error:{e}"));
    }
}

/// ": <first line mentioning an error>" of a build log, or "".
fn first_error_line(log: &Path) -> String {
    let text = fs::read_to_string(log).unwrap_or_default();
    match text
        .lines()
        .find(|l| l.contains("error") || l.contains("undefined reference"))
    {
        Some(l) => format!(": {}", l.chars().take(240).collect::<String>()),
        None => String::new(),
    }
}

fn run_one(env: &Env, index: usize, scene: Scene) -> SceneResult {
    let mut r = SceneResult::new(index, scene.clone(), &env.images);
    let name = &scene.name;
    let b = &env.build;
    // remove stale images of this scene
    for suffix in [
        "osmesa",
        "fixedgl",
        "diff",
        "softpipe",
        "softpipe.diff",
        "preload",
        "preload.diff",
    ] {
        let _ = fs::remove_file(env.images.join(format!("{name}.{suffix}.png")));
    }
    if let Some(e) = &scene.meta_error {
        r.problems.push("metadata_error".to_string());
        r.check_failures.push(format!("metadata: {e}"));
    }
    let mesa_exe = b.join(format!("{name}.mesa"));
    let fx_exe = b.join(format!("{name}.fixedgl"));
    let libdir = env.libdir.display().to_string();
    let mesa_build = runner::start_build(
        &scene.source,
        &mesa_exe,
        None,
        &["-lOSMesa".to_string(), "-lm".to_string()],
        &b.join(format!("{name}.mesa.build.log")),
    );
    let fx_build = runner::start_build(
        &scene.source,
        &fx_exe,
        Some(&env.root.join("include")),
        &[
            format!("-L{libdir}"),
            "-lfixedgl".to_string(),
            format!("-Wl,-rpath,{libdir}"),
            "-lm".to_string(),
        ],
        &b.join(format!("{name}.fixedgl.build.log")),
    );
    let mesa_ok = mesa_build.finish(env.timeout);
    let fx_ok = fx_build.finish(env.timeout);
    // Without our own headers the build would silently use Mesa's from /usr/include.
    let fx_ok = match (&env.headers_problem, fx_ok) {
        (Some(p), _) => Err(p.clone()),
        (None, res) => res,
    };
    if let Err(e) = &mesa_ok {
        r.problems.push("mesa_build_failed".to_string());
        let first = first_error_line(&b.join(format!("{name}.mesa.build.log")));
        r.check_failures
            .push(format!("scene does not build against Mesa: {e}{first}"));
        return r;
    }
    if let Err(e) = &fx_ok {
        r.problems.push("fixedgl_build_failed".to_string());
        let first = first_error_line(&b.join(format!("{name}.fixedgl.build.log")));
        r.check_failures
            .push(format!("scene does not build against fixedgl: {e}{first}"));
    }

    let threads = env.lp_threads.to_string();
    let llvm_env = vec![
        ("GALLIUM_DRIVER", "llvmpipe".to_string()),
        ("LP_NUM_THREADS", threads.clone()),
    ];
    let no_preload = ["LD_PRELOAD"];
    let mut llvm_runs: Vec<RunResult> = Vec::new();
    let mut fx_runs: Vec<RunResult> = Vec::new();
    for round in 0..env.rounds {
        llvm_runs.push(runner::run_scene(
            &mesa_exe,
            env.frames,
            &b.join(format!("{name}.llvmpipe.r{round}.pam")),
            &llvm_env,
            &no_preload,
            &b.join(format!("{name}.llvmpipe.r{round}")),
            env.timeout,
        ));
        if fx_ok.is_ok() {
            fx_runs.push(runner::run_scene(
                &fx_exe,
                env.frames,
                &b.join(format!("{name}.fixedgl.r{round}.pam")),
                &[],
                &["LD_PRELOAD", "GALLIUM_DRIVER"],
                &b.join(format!("{name}.fixedgl.r{round}")),
                env.timeout,
            ));
        }
    }
    let soft = runner::run_scene(
        &mesa_exe,
        env.frames,
        &b.join(format!("{name}.softpipe.pam")),
        &[("GALLIUM_DRIVER", "softpipe".to_string())],
        &["LD_PRELOAD", "LP_NUM_THREADS"],
        &b.join(format!("{name}.softpipe")),
        env.timeout,
    );
    let pre = if env.preload_problem.is_some() {
        RunResult {
            error: Some("missing_exports".to_string()),
            ..Default::default()
        }
    } else if env.libfile.exists() {
        let mut pre = runner::run_scene(
            &mesa_exe,
            env.frames,
            &b.join(format!("{name}.preload.pam")),
            &[
                ("LD_PRELOAD", env.libfile.display().to_string()),
                ("GALLIUM_DRIVER", "llvmpipe".to_string()),
                ("LP_NUM_THREADS", threads),
            ],
            &[],
            &b.join(format!("{name}.preload")),
            env.timeout,
        );
        let err = fs::read_to_string(&pre.stderr_path).unwrap_or_default();
        if pre.error.is_none() && err.contains("cannot be preloaded") {
            pre.error = Some("preload_ignored_by_ld.so".to_string());
        }
        pre
    } else {
        RunResult {
            error: Some("libfixedgl.so_missing".to_string()),
            ..Default::default()
        }
    };

    // Later rounds' images only serve the determinism checks below; keep round 0 on disk.
    let cleanup = |b: &Path| {
        for round in 1..env.rounds {
            let _ = fs::remove_file(b.join(format!("{name}.llvmpipe.r{round}.pam")));
            let _ = fs::remove_file(b.join(format!("{name}.fixedgl.r{round}.pam")));
        }
    };
    cleanup(b);

    // reference
    let Some(reference) = llvm_runs
        .iter()
        .find(|x| x.ok())
        .and_then(|x| x.image.clone())
    else {
        let e = llvm_runs
            .first()
            .and_then(|x| x.error.clone())
            .unwrap_or_default();
        r.problems.push(format!("llvmpipe_failed:{e}"));
        r.check_failures.push(format!(
            "the Mesa llvmpipe reference run failed ({e}); see {}",
            b.join(format!("{name}.llvmpipe.r0.stderr")).display()
        ));
        return r;
    };
    r.renderer_llvmpipe = llvm_runs[0].renderer.clone();
    if !r.renderer_llvmpipe.contains("llvmpipe") {
        r.notes.push(format!(
            "reference renderer is '{}', not llvmpipe",
            r.renderer_llvmpipe
        ));
    }
    r.llvmpipe_ms = median(
        llvm_runs
            .iter()
            .filter(|x| x.ok())
            .filter_map(|x| x.ms_per_frame)
            .collect(),
    );
    if llvm_runs.iter().any(|x| !x.ok()) {
        r.notes.push("some llvmpipe rounds failed".to_string());
    }
    if llvm_runs
        .iter()
        .filter_map(|x| x.image.as_ref())
        .any(|i| *i != reference)
    {
        r.notes.push("llvmpipe_nondeterministic".to_string());
    }
    if (reference.width, reference.height) != (scene.width, scene.height)
        && scene.meta_error.is_none()
    {
        r.problems.push("metadata_size_mismatch".to_string());
        r.check_failures.push(format!(
            "metadata says {}x{} but the scene renders {}x{}",
            scene.width, scene.height, reference.width, reference.height
        ));
    }
    save(
        &reference,
        &env.images.join(format!("{name}.osmesa.png")),
        &mut r,
    );
    let ref_gl_error = llvm_runs[0].gl_error.clone();

    // fixedgl linked
    let mut linked_img: Option<Img> = None;
    if fx_ok.is_ok() {
        match fx_runs.iter().find(|x| x.ok()) {
            Some(first) => {
                let img = first.image.clone().unwrap_or_else(|| reference.clone());
                r.renderer_fixedgl = first.renderer.clone();
                r.fixedgl_ms = median(
                    fx_runs
                        .iter()
                        .filter(|x| x.ok())
                        .filter_map(|x| x.ms_per_frame)
                        .collect(),
                );
                if first.gl_error != ref_gl_error {
                    r.notes.push(format!(
                        "gl_error: fixedgl {} vs llvmpipe {}",
                        first.gl_error, ref_gl_error
                    ));
                }
                if fx_runs.iter().any(|x| !x.ok()) {
                    let e = fx_runs
                        .iter()
                        .find_map(|x| x.error.clone())
                        .unwrap_or_default();
                    r.problems.push(format!("fixedgl_flaky:{e}"));
                    r.check_failures
                        .push(format!("fixedgl failed in some rounds ({e})"));
                }
                if fx_runs
                    .iter()
                    .filter_map(|x| x.image.as_ref())
                    .any(|i| *i != img)
                {
                    r.problems.push("fixedgl_nondeterministic".to_string());
                    r.check_failures
                        .push("fixedgl images differ between rounds".to_string());
                }
                save(
                    &img,
                    &env.images.join(format!("{name}.fixedgl.png")),
                    &mut r,
                );
                match metrics::compare(&reference, &img) {
                    Ok(m) => {
                        r.linked = Some(m);
                        if m.gt1_pct > scene.budget_gt1_pct {
                            r.check_failures.push(format!(
                                "linked fixedgl gt1 {:.4}% exceeds budget {}% (max diff {})",
                                m.gt1_pct, scene.budget_gt1_pct, m.max_diff
                            ));
                        }
                        if let Some(d) = metrics::diff_image(&reference, &img) {
                            save(&d, &r.diff_png.clone(), &mut r);
                        }
                    }
                    Err(e) => {
                        r.problems.push(format!("fixedgl_{e}"));
                        r.check_failures.push(format!("fixedgl image: {e}"));
                    }
                }
                linked_img = Some(img);
            }
            None => {
                let e = fx_runs
                    .first()
                    .and_then(|x| x.error.clone())
                    .unwrap_or_default();
                r.problems.push(format!("fixedgl_failed:{e}"));
                r.check_failures.push(format!(
                    "fixedgl (linked) run failed ({e}); see {}",
                    b.join(format!("{name}.fixedgl.r0.stderr")).display()
                ));
            }
        }
    }

    // fixedgl preload
    if pre.ok() {
        let img = pre.image.clone().unwrap_or_else(|| reference.clone());
        r.renderer_preload = pre.renderer.clone();
        r.preload_ms = pre.ms_per_frame;
        if !r.renderer_fixedgl.is_empty()
            && r.renderer_fixedgl != r.renderer_llvmpipe
            && r.renderer_preload == r.renderer_llvmpipe
        {
            r.problems.push("preload_not_interposed".to_string());
            r.check_failures.push(format!(
                "LD_PRELOAD run reports renderer '{}' (Mesa's), not fixedgl's '{}'",
                r.renderer_preload, r.renderer_fixedgl
            ));
        }
        match metrics::compare(&reference, &img) {
            Ok(m) => {
                r.preload = Some(m);
                if m.gt1_pct > scene.budget_gt1_pct {
                    r.check_failures.push(format!(
                        "LD_PRELOAD fixedgl gt1 {:.4}% exceeds budget {}% (max diff {})",
                        m.gt1_pct, scene.budget_gt1_pct, m.max_diff
                    ));
                }
                if linked_img.as_ref() != Some(&img) {
                    if linked_img.is_some() {
                        r.notes
                            .push("LD_PRELOAD image differs from the linked image".to_string());
                    }
                    save(
                        &img,
                        &env.images.join(format!("{name}.preload.png")),
                        &mut r,
                    );
                    if let Some(d) = metrics::diff_image(&reference, &img) {
                        save(&d, &r.preload_diff_png.clone(), &mut r);
                    }
                }
            }
            Err(e) => {
                r.problems.push(format!("preload_{e}"));
                r.check_failures.push(format!("LD_PRELOAD image: {e}"));
            }
        }
    } else {
        let e = pre.error.clone().unwrap_or_default();
        r.problems.push(format!("preload_failed:{e}"));
        let detail = match (&env.preload_problem, env.libfile.exists()) {
            (Some(p), _) => p.clone(),
            (None, false) => format!("{} does not exist", env.libfile.display()),
            (None, true) => format!("see {}", pre.stderr_path.display()),
        };
        r.check_failures
            .push(format!("fixedgl via LD_PRELOAD failed ({e}); {detail}"));
    }

    // softpipe yardstick
    if soft.ok() {
        let img = soft.image.clone().unwrap_or_else(|| reference.clone());
        r.renderer_softpipe = soft.renderer.clone();
        r.softpipe_ms = soft.ms_per_frame;
        save(
            &img,
            &env.images.join(format!("{name}.softpipe.png")),
            &mut r,
        );
        match metrics::compare(&reference, &img) {
            Ok(m) => {
                r.softpipe = Some(m);
                if let Some(d) = metrics::diff_image(&reference, &img) {
                    save(
                        &d,
                        &env.images.join(format!("{name}.softpipe.diff.png")),
                        &mut r,
                    );
                }
            }
            Err(e) => r.problems.push(format!("softpipe_{e}")),
        }
        if !r.renderer_softpipe.contains("softpipe") {
            r.notes.push(format!(
                "softpipe run reports renderer '{}'",
                r.renderer_softpipe
            ));
        }
    } else {
        r.problems.push(format!(
            "softpipe_failed:{}",
            soft.error.clone().unwrap_or_default()
        ));
    }
    r
}

fn fmt_pct(m: &Option<metrics::Metrics>) -> String {
    m.map(|m| format!("{:.4}%", m.gt1_pct))
        .unwrap_or_else(|| "NA".to_string())
}

fn main() -> ExitCode {
    let argv: Vec<String> = std::env::args().skip(1).collect();
    if argv.first().map(String::as_str) == Some("--bench") {
        return bench::main(&argv[1..]);
    }
    if std::env::args().nth(1).as_deref() == Some("shading") {
        return study::main(std::env::args().skip(2));
    }
    let args = match parse_args() {
        Ok(a) => a,
        Err(e) => {
            if !e.is_empty() {
                eprintln!("fixedgl-report: {e}");
            }
            eprintln!("{USAGE}");
            return ExitCode::from(2);
        }
    };
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let scene_dir = root.join("c_tests").join("scenes");
    let out = absolute(&args.out);
    let build = out.join("build");
    let images = out.join("images");
    for d in [&out, &build, &images] {
        if let Err(e) = fs::create_dir_all(d) {
            eprintln!("fixedgl-report: cannot create {}: {e}", d.display());
            return ExitCode::from(2);
        }
    }
    let lib_arg = match &args.lib {
        Some(p) => absolute(p),
        None => match std::env::current_exe()
            .ok()
            .and_then(|e| e.parent().map(Path::to_path_buf))
        {
            Some(d) => d,
            None => {
                eprintln!("fixedgl-report: cannot find the executable's directory; pass --lib");
                return ExitCode::from(2);
            }
        },
    };
    let (libdir, libfile) = if lib_arg.is_file() {
        (
            lib_arg.parent().map(Path::to_path_buf).unwrap_or_default(),
            lib_arg.clone(),
        )
    } else {
        (lib_arg.clone(), lib_arg.join("libfixedgl.so"))
    };
    if libfile.file_name().and_then(|n| n.to_str()) != Some("libfixedgl.so") {
        eprintln!("fixedgl-report: --lib must be a directory or a file named libfixedgl.so");
        return ExitCode::from(2);
    }
    let timeout = Duration::from_secs(args.timeout.max(1));
    let ci = std::env::var("CI").map(|v| v == "true").unwrap_or(false);

    // OSMesa must be present: a missing reference is a failure, never a skip.
    if let Err(e) = probe_osmesa(&build, timeout) {
        eprintln!("fixedgl-report: error: {e}");
        if ci {
            eprintln!(
                "fixedgl-report: CI=true: a missing Mesa OSMesa reference is a failure. The CI script must install it: {INSTALL_CMD}"
            );
        } else {
            eprintln!("fixedgl-report: install Mesa's OSMesa with:\n    {INSTALL_CMD}");
        }
        return ExitCode::from(2);
    }

    let mut all = match scenes::discover(&scene_dir) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("fixedgl-report: {e}");
            return ExitCode::from(2);
        }
    };
    if all.is_empty() {
        eprintln!("fixedgl-report: no scenes in {}", scene_dir.display());
        return ExitCode::from(2);
    }
    if let Some(want) = &args.scenes {
        let unknown: Vec<&String> = want
            .iter()
            .filter(|w| !all.iter().any(|s| &s.name == *w))
            .collect();
        if !unknown.is_empty() {
            eprintln!(
                "fixedgl-report: unknown scene(s): {}",
                unknown
                    .iter()
                    .map(|s| s.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            );
            return ExitCode::from(2);
        }
        all.retain(|s| want.contains(&s.name));
    }
    let cpus = std::thread::available_parallelism()
        .map(|n| n.get() as u32)
        .unwrap_or(1);
    let preload_problem = if libfile.exists() {
        preload_exports_problem(&libfile, timeout)
    } else {
        None
    };
    if let Some(p) = &preload_problem {
        eprintln!("fixedgl-report: warning: {p}; LD_PRELOAD runs are marked failed");
    }
    let missing_headers: Vec<String> = ["gl.h", "osmesa.h"]
        .iter()
        .map(|h| root.join("include").join("GL").join(h))
        .filter(|p| !p.is_file())
        .map(|p| p.display().to_string())
        .collect();
    let headers_problem = (!missing_headers.is_empty())
        .then(|| format!("fixedgl headers missing: {}", missing_headers.join(", ")));
    if let Some(p) = &headers_problem {
        eprintln!("fixedgl-report: warning: {p}; fixedgl builds are marked failed");
    }
    let env = Env {
        headers_problem,
        preload_problem,
        root: root.clone(),
        build,
        images: images.clone(),
        libdir,
        libfile,
        frames: args.frames,
        rounds: args.rounds.unwrap_or(if args.frames <= 1 { 1 } else { 3 }),
        lp_threads: args.lp_threads.unwrap_or(cpus.min(32)),
        timeout,
    };
    if !env.libfile.exists() {
        eprintln!(
            "fixedgl-report: warning: {} does not exist; fixedgl builds and runs will fail (build the library with `cargo build --release`, or pass --lib)",
            env.libfile.display()
        );
    }
    println!(
        "fixedgl-report: {} scene(s), {} frame(s), {} round(s), LP_NUM_THREADS={}, lib {}",
        all.len(),
        env.frames,
        env.rounds,
        env.lp_threads,
        env.libfile.display()
    );

    let n = all.len();
    let mut results = Vec::with_capacity(n);
    for (i, scene) in all.into_iter().enumerate() {
        let r = run_one(&env, i + 1, scene);
        println!(
            "[{:>2}/{n}] {:<28} {:<4} gt1 {:>9} preload {:>9} softpipe {:>9} ratio {:>7}  {}",
            i + 1,
            r.scene.name,
            if r.pass() { "pass" } else { "FAIL" },
            fmt_pct(&r.linked),
            fmt_pct(&r.preload),
            fmt_pct(&r.softpipe),
            r.time_ratio()
                .map(|t| format!("{t:.3}"))
                .unwrap_or_else(|| "NA".to_string()),
            r.status()
        );
        results.push(r);
    }

    let info = RunInfo {
        frames: env.frames,
        rounds: env.rounds,
        lp_threads: env.lp_threads,
        lib: env.libfile.clone(),
    };
    let mut write_failed = false;
    let write = |path: PathBuf, text: String| -> bool {
        if let Err(e) = fs::write(&path, text) {
            eprintln!("fixedgl-report: cannot write {}: {e}", path.display());
            return true;
        }
        false
    };
    write_failed |= write(out.join("report.tsv"), report::tsv(&results));
    write_failed |= write(out.join("report.md"), report::markdown(&results, &info));
    let points: Vec<plot::Point> = results
        .iter()
        .filter_map(|r| {
            Some(plot::Point {
                index: r.index,
                ratio: r.time_ratio()?,
                gt1_linked: r.linked.map(|m| m.gt1_pct),
                gt1_preload: r.preload.map(|m| m.gt1_pct),
                pass: r.pass(),
            })
        })
        .collect();
    let plot_path = out.join("error_vs_time.png");
    if let Err(e) = plot::draw(&points, scenes::DEFAULT_BUDGET).save(&plot_path) {
        eprintln!("fixedgl-report: cannot write {}: {e}", plot_path.display());
        write_failed = true;
    }
    if let Some(dir) = &args.publish {
        let block = report::published(&results, &info);
        let copied = fs::create_dir_all(dir)
            .and_then(|_| fs::copy(&plot_path, dir.join("error_vs_time.png")));
        if let Err(e) = copied {
            eprintln!("fixedgl-report: cannot publish to {}: {e}", dir.display());
            write_failed = true;
        }
        let perf = bench::report_section(dir).unwrap_or_default();
        write_failed |= write(
            dir.join("report.md"),
            format!("# fixedgl differential report (summary)\n\n{block}{perf}"),
        );
        if let Some(readme) = &args.readme {
            let plot_link = format!("{}/error_vs_time.png", dir.display());
            let text = fs::read_to_string(readme).unwrap_or_default();
            let block = format!("{block}\n![error against time ratio per scene]({plot_link})\n");
            match report::splice_readme(&text, &block) {
                Some(updated) => write_failed |= write(readme.clone(), updated),
                None => {
                    eprintln!(
                        "fixedgl-report: {} has no <!-- report:begin/end --> markers",
                        readme.display()
                    );
                    write_failed = true;
                }
            }
        }
    }
    let g = report::geomean(results.iter().filter_map(|r| r.time_ratio()));
    println!(
        "fixedgl-report: wrote {}/report.md, report.tsv, error_vs_time.png; geometric-mean time ratio {}",
        out.display(),
        g.map(|g| format!("{g:.3}"))
            .unwrap_or_else(|| "NA".to_string())
    );

    let failing: Vec<&SceneResult> = results.iter().filter(|r| !r.pass()).collect();
    if args.check {
        if failing.is_empty() && !write_failed {
            println!("fixedgl-report: check passed: all {n} scene(s) within budget");
            return ExitCode::SUCCESS;
        }
        for r in &failing {
            for c in &r.check_failures {
                println!("CHECK FAILED: {}: {c}", r.scene.name);
            }
            let mut diffs = vec![r.diff_png.clone()];
            if r.preload_diff_png.exists() {
                diffs.push(r.preload_diff_png.clone());
            }
            for d in diffs {
                if d.exists() {
                    println!("    diff image: {}", d.display());
                } else {
                    println!(
                        "    diff image: {} (not written: no fixedgl image)",
                        d.display()
                    );
                }
            }
        }
        println!(
            "fixedgl-report: check FAILED: {} of {n} scene(s)",
            failing.len()
        );
        return ExitCode::from(1);
    }
    if write_failed {
        return ExitCode::from(2);
    }
    ExitCode::SUCCESS
}
