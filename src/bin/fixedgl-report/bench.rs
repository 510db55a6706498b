//! `fixedgl-report --bench`: frame times of fixedgl against Mesa llvmpipe (issue #7).
//!
//! Every measured program is built for both implementations and run with the scene protocol
//! (`ms_per_frame` on stdout, see `c_tests/scene.h`): the corpus scenes, and the
//! parametrised programs of `c_tests/bench/bench.c` (scaling mesh, fixed per-frame cost,
//! immediate-mode call cost, leave-out variants). llvmpipe runs twice per measurement, with
//! its default thread count (`LP_NUM_THREADS` unset) and with `LP_NUM_THREADS=0`; the
//! baseline of a measurement is the faster of the two configurations (the lower median over
//! rounds), as issue #7 defines it. Runs are interleaved: every round visits every
//! measurement, and within a measurement the order of the implementations rotates from round
//! to round, so slow drifts of the shared machine's load hit all of them alike. A
//! measurement's figure is the median over rounds (for ratios: the median of the per-round
//! ratios against the baseline configuration's run of the same round).
//!
//! The corpus table also gives the stricter ratio against the faster llvmpipe run of each
//! round: on a loaded machine the better of two noisy runs is faster than either
//! configuration's typical run, so that figure leans against fixedgl, which runs once.

use std::collections::hash_map::DefaultHasher;
use std::fmt::Write as _;
use std::fs;
use std::hash::{Hash, Hasher};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::{Duration, Instant};

use crate::curves::{Panel, Series};
use crate::runner::{self, RunResult};
use crate::scenes;

pub const USAGE: &str = "usage: fixedgl-report --bench --out DIR [--parts LIST] [--scenes LIST]
                      [--rounds N] [--frames N] [--target-ms MS] [--publish DIR] [--lib PATH]
  --out DIR        output directory (build/, bench.md, bench.tsv, bench_scaling.tsv,
                   bench_leaveout.tsv, bench_scaling.png)
  --parts LIST     any of corpus,scaling,fixed,calls,leaveout (default: all)
  --scenes LIST    corpus scenes (default: every c_tests/scenes/*.c)
  --rounds N       interleaved rounds (default 5)
  --frames N       timed frames per run (default: enough for about --target-ms per run,
                   from one calibration run per measurement)
  --target-ms MS   wall time of the timed frames per run when --frames is not given (default 80)
  --triangles LIST triangle counts of the triangle-scaling curve at 512x512
                   (default 1000,4000,16000,64000,256000,1000000)
  --sizes LIST     window sizes of the resolution curve at 16000 triangles
                   (default 128,256,512,1024,2048)
  --count N        calls per frame of the call-cost programs (default 200000)
  --features LIST  leave-out features (default: all)
  --no-callgrind   leave-out without the instruction counts (valgrind; skipped when missing)
  --timeout SECS   kill a build or run after SECS seconds (default 120)
  --publish DIR    also copy bench.md, the TSVs and bench_scaling.png to DIR
  --lib PATH       directory holding libfixedgl.so (default: this executable's directory)";

/// The optional features of the leave-out table, as `c_tests/bench/bench.c` names them,
/// with what "off" means there.
pub const FEATURES: &[(&str, &str)] = &[
    (
        "light2",
        "light 2 positional, spot, attenuated, coloured; then disabled",
    ),
    ("light3", "as light2, for light 3"),
    ("light4", "as light2, for light 4"),
    ("light5", "as light2, for light 5"),
    ("light6", "as light2, for light 6"),
    ("light7", "as light2, for light 7"),
    (
        "specular",
        "material specular 0.6, shininess 30; then specular black",
    ),
    (
        "attenuation",
        "light 1 attenuation (1.5, 0.3, 0.1); then (1, 0, 0)",
    ),
    (
        "spot",
        "light 1 spot direction, exponent 8, cutoff 50; then cutoff 180",
    ),
    (
        "local_viewer",
        "GL_LIGHT_MODEL_LOCAL_VIEWER true; then false",
    ),
    ("two_side", "GL_LIGHT_MODEL_TWO_SIDE true; then false"),
    (
        "color_material",
        "glColorMaterial(FRONT, DIFFUSE) enabled; then disabled",
    ),
    ("normalize", "GL_NORMALIZE enabled; then disabled"),
    (
        "depth_test",
        "glDepthFunc(LEQUAL), depth test enabled; then disabled",
    ),
    (
        "depth_write",
        "depth test on with GL_ALWAYS, then glDepthMask(FALSE): no effect",
    ),
    (
        "blend",
        "glBlendFunc(SRC_ALPHA, 1-SRC_ALPHA) enabled; then disabled",
    ),
    (
        "alpha_test",
        "glAlphaFunc(GREATER, 0.25) enabled; then disabled",
    ),
    ("fog", "linear fog with colour enabled; then disabled"),
    (
        "scissor",
        "a scissor box 16 px inside the window enabled; then disabled",
    ),
    ("stencil", "stencil ALWAYS/REPLACE enabled; then disabled"),
    ("color_mask", "glColorMask(1,1,0,1); then (1,1,1,1)"),
];

const PARTS: &[&str] = &["corpus", "scaling", "fixed", "calls", "leaveout"];
const DEFAULT_TRIANGLES: &[u64] = &[1000, 4000, 16000, 64000, 256000, 1_000_000];
const DEFAULT_SIZES: &[u32] = &[128, 256, 512, 1024, 2048];
const SCALING_SIZE: u32 = 512;
const RESOLUTION_TRIANGLES: u64 = 16000;
const FIXED_SIZE: u32 = 512;
const LEAVEOUT_SIZE: u32 = 512;

struct Args {
    out: PathBuf,
    parts: Vec<String>,
    scenes: Option<Vec<String>>,
    rounds: u32,
    frames: Option<u32>,
    target_ms: f64,
    triangles: Vec<u64>,
    sizes: Vec<u32>,
    count: u64,
    features: Vec<String>,
    callgrind: bool,
    timeout: u64,
    publish: Option<PathBuf>,
    lib: Option<PathBuf>,
}

fn list(v: &str) -> Vec<String> {
    v.split(',')
        .map(|s| s.trim().trim_end_matches(".c").to_string())
        .filter(|s| !s.is_empty())
        .collect()
}

fn parse_list<T: std::str::FromStr>(flag: &str, v: &str) -> Result<Vec<T>, String> {
    list(v)
        .iter()
        .map(|s| s.parse().map_err(|_| format!("bad value in {flag}: '{s}'")))
        .collect()
}

fn parse_args(argv: &[String]) -> Result<Args, String> {
    let mut a = Args {
        out: PathBuf::new(),
        parts: PARTS.iter().map(|s| s.to_string()).collect(),
        scenes: None,
        rounds: 5,
        frames: None,
        target_ms: 80.0,
        triangles: DEFAULT_TRIANGLES.to_vec(),
        sizes: DEFAULT_SIZES.to_vec(),
        count: 200_000,
        features: FEATURES.iter().map(|f| f.0.to_string()).collect(),
        callgrind: true,
        timeout: 120,
        publish: None,
        lib: None,
    };
    let mut out = None;
    let mut it = argv.iter().cloned();
    fn num<T: std::str::FromStr>(flag: &str, v: Option<String>) -> Result<T, String> {
        let v = v.ok_or_else(|| format!("{flag} needs a value"))?;
        v.parse()
            .map_err(|_| format!("bad value for {flag}: '{v}'"))
    }
    let value = |it: &mut dyn Iterator<Item = String>, flag: &str| {
        it.next().ok_or_else(|| format!("{flag} needs a value"))
    };
    while let Some(arg) = it.next() {
        match arg.as_str() {
            "--out" => out = Some(PathBuf::from(value(&mut it, "--out")?)),
            "--parts" => {
                a.parts = list(&value(&mut it, "--parts")?);
                if let Some(bad) = a.parts.iter().find(|p| !PARTS.contains(&p.as_str())) {
                    return Err(format!("unknown part '{bad}' (parts: {})", PARTS.join(",")));
                }
            }
            "--scenes" => a.scenes = Some(list(&value(&mut it, "--scenes")?)),
            "--rounds" => a.rounds = num("--rounds", it.next())?,
            "--frames" => a.frames = Some(num("--frames", it.next())?),
            "--target-ms" => a.target_ms = num("--target-ms", it.next())?,
            "--triangles" => {
                a.triangles = parse_list("--triangles", &value(&mut it, "--triangles")?)?
            }
            "--sizes" => a.sizes = parse_list("--sizes", &value(&mut it, "--sizes")?)?,
            "--count" => a.count = num("--count", it.next())?,
            "--features" => {
                a.features = list(&value(&mut it, "--features")?);
                if let Some(bad) = a
                    .features
                    .iter()
                    .find(|f| !FEATURES.iter().any(|(n, _)| n == f))
                {
                    return Err(format!("unknown leave-out feature '{bad}'"));
                }
            }
            "--timeout" => a.timeout = num("--timeout", it.next())?,
            "--no-callgrind" => a.callgrind = false,
            "--publish" => a.publish = Some(PathBuf::from(value(&mut it, "--publish")?)),
            "--lib" => a.lib = Some(PathBuf::from(value(&mut it, "--lib")?)),
            "-h" | "--help" => return Err(String::new()),
            other => return Err(format!("unknown argument '{other}'")),
        }
    }
    a.out = out.ok_or("--out DIR is required")?;
    if a.rounds == 0 || a.frames == Some(0) || a.count == 0 {
        return Err("--rounds, --frames and --count must be at least 1".to_string());
    }
    if a.target_ms.is_nan() || a.target_ms <= 0.0 {
        return Err("--target-ms must be positive".to_string());
    }
    if a.triangles.iter().any(|&t| t < 2) || a.sizes.iter().any(|&s| s == 0 || s > 4096) {
        return Err("triangle counts must be >= 2 and sizes in 1..=4096".to_string());
    }
    Ok(a)
}

/// One of the three implementations timed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Impl {
    Fixedgl,
    /// llvmpipe with `LP_NUM_THREADS` unset (its default: one thread per CPU).
    LlvmDefault,
    /// llvmpipe with `LP_NUM_THREADS=0` (rasterises on the calling thread).
    LlvmSingle,
}

const ALL_IMPLS: [Impl; 3] = [Impl::Fixedgl, Impl::LlvmDefault, Impl::LlvmSingle];

impl Impl {
    fn tag(self) -> &'static str {
        match self {
            Impl::Fixedgl => "fixedgl",
            Impl::LlvmDefault => "llvmpipe",
            Impl::LlvmSingle => "llvmpipe_t0",
        }
    }
}

/// One measured program with its arguments, built for both implementations.
struct Job {
    /// Unique name, used for log files.
    name: String,
    fixedgl_exe: PathBuf,
    mesa_exe: PathBuf,
    /// Arguments before `--frames N`.
    args: Vec<String>,
    /// Also write and hash the final image (for the byte checks).
    image: bool,
    /// A GL error after the frames fails the run.
    clean_gl: bool,
    impls: Vec<Impl>,
    frames: u32,
}

/// The timings of one job: `ms[impl index in job.impls][round]`, and a hash of each
/// implementation's round-0 image.
#[derive(Default, Clone)]
struct Timing {
    ms: Vec<Vec<Option<f64>>>,
    image_hash: Vec<Option<u64>>,
    error: Option<String>,
    /// The other `key value` lines of stdout, `[impl][round]`.
    extra: Vec<Vec<Vec<(String, String)>>>,
}

impl Timing {
    fn median(&self, job: &Job, which: Impl) -> Option<f64> {
        let i = job.impls.iter().position(|&x| x == which)?;
        median(self.ms[i].iter().flatten().copied().collect())
    }

    fn rounds(&self, job: &Job, which: Impl) -> Vec<Option<f64>> {
        job.impls
            .iter()
            .position(|&x| x == which)
            .map(|i| self.ms[i].clone())
            .unwrap_or_default()
    }

    /// The llvmpipe configuration of the baseline: the one with the lower median over rounds
    /// (the default thread count on a tie or when only it ran).
    fn baseline(&self, job: &Job) -> Impl {
        match (
            self.median(job, Impl::LlvmDefault),
            self.median(job, Impl::LlvmSingle),
        ) {
            (Some(d), Some(s)) if s < d => Impl::LlvmSingle,
            (None, Some(_)) => Impl::LlvmSingle,
            _ => Impl::LlvmDefault,
        }
    }

    /// Per round: the faster of the two llvmpipe runs.
    fn llvm_fastest_rounds(&self, job: &Job) -> Vec<Option<f64>> {
        let d = self.rounds(job, Impl::LlvmDefault);
        let s = self.rounds(job, Impl::LlvmSingle);
        (0..d.len().max(s.len()))
            .map(|r| {
                let a = d.get(r).copied().flatten();
                let b = s.get(r).copied().flatten();
                match (a, b) {
                    (Some(a), Some(b)) => Some(a.min(b)),
                    (a, b) => a.or(b),
                }
            })
            .collect()
    }

    /// The per-round ratios fixedgl / the baseline configuration's run.
    fn ratios(&self, job: &Job) -> Vec<f64> {
        per_round_ratios(
            &self.rounds(job, Impl::Fixedgl),
            &self.rounds(job, self.baseline(job)),
        )
    }

    /// Median of the per-round ratios.
    fn ratio(&self, job: &Job) -> Option<f64> {
        median(self.ratios(job))
    }

    /// Median of the per-round ratios fixedgl / the faster llvmpipe run of the round.
    fn strict_ratio(&self, job: &Job) -> Option<f64> {
        median(per_round_ratios(
            &self.rounds(job, Impl::Fixedgl),
            &self.llvm_fastest_rounds(job),
        ))
    }

    /// "min-max" of the per-round ratios.
    fn ratio_range(&self, job: &Job) -> String {
        let r = self.ratios(job);
        if r.is_empty() {
            return "NA".to_string();
        }
        let lo = r.iter().cloned().fold(f64::INFINITY, f64::min);
        let hi = r.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        format!("{lo:.3}-{hi:.3}")
    }

    /// A numeric `key value` stdout line of `which` in round `round`.
    fn extra_value(&self, job: &Job, which: Impl, round: usize, key: &str) -> Option<f64> {
        let i = job.impls.iter().position(|&x| x == which)?;
        self.extra
            .get(i)?
            .get(round)?
            .iter()
            .find(|(k, _)| k == key)?
            .1
            .parse()
            .ok()
    }

    /// Median over rounds of a stdout value of fixedgl (`llvm`: of the baseline llvmpipe
    /// configuration).
    fn extra_median(&self, job: &Job, llvm: bool, key: &str) -> Option<f64> {
        let rounds = self.ms.first().map(Vec::len).unwrap_or(0);
        let which = if llvm {
            self.baseline(job)
        } else {
            Impl::Fixedgl
        };
        median(
            (0..rounds)
                .filter_map(|r| self.extra_value(job, which, r, key))
                .collect(),
        )
    }

    /// The baseline configuration's median.
    fn llvm_best(&self, job: &Job) -> Option<f64> {
        self.median(job, self.baseline(job))
    }
}

/// `a / b` for the rounds where both ran (and `b` is positive).
fn per_round_ratios(a: &[Option<f64>], b: &[Option<f64>]) -> Vec<f64> {
    a.iter()
        .zip(b)
        .filter_map(|(a, b)| Some(a.as_ref()? / b.filter(|b| *b > 0.0)?))
        .collect()
}

pub fn median(mut v: Vec<f64>) -> Option<f64> {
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

pub fn geomean(v: impl Iterator<Item = f64>) -> Option<f64> {
    let (s, n) = v
        .filter(|x| *x > 0.0 && x.is_finite())
        .fold((0.0, 0usize), |(s, n), x| (s + x.ln(), n + 1));
    (n > 0).then(|| (s / n as f64).exp())
}

struct Ctx {
    build: PathBuf,
    timeout: Duration,
    rounds: u32,
    frames: Option<u32>,
    target_ms: f64,
}

fn hash_image(r: &RunResult) -> Option<u64> {
    let img = r.image.as_ref()?;
    let mut h = DefaultHasher::new();
    (img.width, img.height, &img.rgba).hash(&mut h);
    Some(h.finish())
}

fn run(ctx: &Ctx, job: &Job, which: Impl, frames: u32, tag: &str) -> RunResult {
    let (exe, env, remove): (&Path, Vec<(&str, String)>, Vec<&str>) = match which {
        Impl::Fixedgl => (
            &job.fixedgl_exe,
            vec![],
            vec!["LD_PRELOAD", "GALLIUM_DRIVER"],
        ),
        Impl::LlvmDefault => (
            &job.mesa_exe,
            vec![("GALLIUM_DRIVER", "llvmpipe".to_string())],
            vec!["LD_PRELOAD", "LP_NUM_THREADS"],
        ),
        Impl::LlvmSingle => (
            &job.mesa_exe,
            vec![
                ("GALLIUM_DRIVER", "llvmpipe".to_string()),
                ("LP_NUM_THREADS", "0".to_string()),
            ],
            vec!["LD_PRELOAD"],
        ),
    };
    let mut args = job.args.clone();
    args.push("--frames".to_string());
    args.push(frames.to_string());
    let base = ctx
        .build
        .join(format!("{}.{}.{tag}", job.name, which.tag()));
    let image = PathBuf::from(format!("{}.pam", base.display()));
    let mut r = runner::run_program(
        exe,
        &args,
        job.image.then_some(image.as_path()),
        &env,
        &remove,
        &base,
        ctx.timeout,
    );
    // Corpus scenes may raise GL errors on purpose; the bench programs must not.
    if job.clean_gl && r.error.is_none() && r.gl_error != "0x0000" {
        r.error = Some(format!("gl_error_{}", r.gl_error));
    }
    let _ = fs::remove_file(&image);
    r
}

/// Picks each job's frame count (one calibration run on the first two implementations
/// unless --frames is given), then runs every job on each of its implementations once per
/// round, rounds outermost.
fn measure(ctx: &Ctx, label: &str, jobs: &mut [Job]) -> Vec<Timing> {
    let mut timings: Vec<Timing> = jobs
        .iter()
        .map(|j| Timing {
            ms: vec![vec![None; ctx.rounds as usize]; j.impls.len()],
            image_hash: vec![None; j.impls.len()],
            extra: vec![vec![Vec::new(); ctx.rounds as usize]; j.impls.len()],
            error: None,
        })
        .collect();
    let start = Instant::now();
    for (job, t) in jobs.iter_mut().zip(&mut timings) {
        job.frames = match ctx.frames {
            Some(f) => f,
            None => {
                let mut slowest: f64 = 0.0;
                for &which in job.impls.iter().take(2) {
                    let r = run(ctx, job, which, 1, "cal");
                    match (r.error, r.ms_per_frame) {
                        (None, Some(ms)) => slowest = slowest.max(ms),
                        (e, _) => {
                            t.error = Some(format!(
                                "{} calibration: {}",
                                which.tag(),
                                e.unwrap_or_else(|| "no ms_per_frame".to_string())
                            ))
                        }
                    }
                }
                (ctx.target_ms / slowest.max(0.001))
                    .ceil()
                    .clamp(1.0, 2000.0) as u32
            }
        };
    }
    for round in 0..ctx.rounds as usize {
        for (j, (job, t)) in jobs.iter().zip(&mut timings).enumerate() {
            if t.error.is_some() {
                continue;
            }
            let n = job.impls.len();
            for k in 0..n {
                let i = (k + round + j) % n;
                let which = job.impls[i];
                let r = run(ctx, job, which, job.frames, "run");
                match (&r.error, r.ms_per_frame) {
                    (None, Some(ms)) => {
                        t.ms[i][round] = Some(ms);
                        t.extra[i][round] = r.extra.clone();
                        if round == 0 {
                            t.image_hash[i] = hash_image(&r);
                        }
                    }
                    (e, _) => {
                        t.error = Some(format!(
                            "{} run failed: {} (see {}.{}.run.stderr)",
                            which.tag(),
                            e.clone().unwrap_or_else(|| "no ms_per_frame".to_string()),
                            job.name,
                            which.tag()
                        ))
                    }
                }
            }
        }
        println!(
            "bench: {label}: round {}/{} done ({:.0} s)",
            round + 1,
            ctx.rounds,
            start.elapsed().as_secs_f64()
        );
    }
    for (job, t) in jobs.iter().zip(&timings) {
        if let Some(e) = &t.error {
            eprintln!("bench: {label}: {}: {e}", job.name);
        }
    }
    timings
}

/// Builds `source` for Mesa and for fixedgl, two compilers at a time; returns the two
/// executables or the first build error.
fn build_pair(
    root: &Path,
    build: &Path,
    libdir: &Path,
    name: &str,
    source: &Path,
    timeout: Duration,
) -> Result<(PathBuf, PathBuf), String> {
    let mesa = build.join(format!("{name}.mesa"));
    let fx = build.join(format!("{name}.fixedgl"));
    let libdir = libdir.display().to_string();
    let mb = runner::start_build(
        source,
        &mesa,
        None,
        &["-lOSMesa".to_string(), "-lm".to_string()],
        &build.join(format!("{name}.mesa.build.log")),
    );
    let fb = runner::start_build(
        source,
        &fx,
        Some(&root.join("include")),
        &[
            format!("-L{libdir}"),
            "-lfixedgl".to_string(),
            format!("-Wl,-rpath,{libdir}"),
            "-lm".to_string(),
        ],
        &build.join(format!("{name}.fixedgl.build.log")),
    );
    let m = mb.finish(timeout);
    let f = fb.finish(timeout);
    m.map_err(|e| format!("{name} does not build against Mesa: {e}"))?;
    f.map_err(|e| format!("{name} does not build against fixedgl: {e}"))?;
    Ok((fx, mesa))
}

fn fmt_ms(v: Option<f64>) -> String {
    v.map(|v| format!("{v:.3}"))
        .unwrap_or_else(|| "NA".to_string())
}

fn fmt_ratio(v: Option<f64>) -> String {
    v.map(|v| format!("{v:.3}"))
        .unwrap_or_else(|| "NA".to_string())
}

/// The results of the parts that ran, for the markdown.
#[derive(Default)]
struct Sections {
    corpus: Option<String>,
    scaling: Option<String>,
    fixed: Option<String>,
    calls: Option<String>,
    leaveout: Option<String>,
}

fn corpus_part(
    ctx: &Ctx,
    root: &Path,
    libdir: &Path,
    want: &Option<Vec<String>>,
    out: &Path,
) -> Result<String, String> {
    let mut all = scenes::discover(&root.join("c_tests").join("scenes"))?;
    if let Some(want) = want {
        if let Some(bad) = want.iter().find(|w| !all.iter().any(|s| &s.name == *w)) {
            return Err(format!("unknown scene '{bad}'"));
        }
        all.retain(|s| want.contains(&s.name));
    }
    println!("bench: building {} scene(s)", all.len());
    let mut jobs = Vec::new();
    let mut failed = Vec::new();
    for s in &all {
        match build_pair(root, &ctx.build, libdir, &s.name, &s.source, ctx.timeout) {
            Ok((fx, mesa)) => jobs.push(Job {
                name: s.name.clone(),
                fixedgl_exe: fx,
                mesa_exe: mesa,
                args: vec![],
                image: true,
                clean_gl: false,
                impls: ALL_IMPLS.to_vec(),
                frames: 1,
            }),
            Err(e) => failed.push(e),
        }
    }
    let timings = measure(ctx, "corpus", &mut jobs);
    let mut md = String::new();
    let mut tsv = String::from(
        "scene\twidth\theight\tframes\tfixedgl_ms\tllvmpipe_ms\tllvmpipe_t0_ms\tratio\tratio_range\tsame_bytes\tratio_faster_run\n",
    );
    let _ = writeln!(
        md,
        "| # | scene | size | frames | fixedgl ms | llvmpipe ms (default threads) | llvmpipe ms (LP_NUM_THREADS=0) | ratio | ratio range | same bytes | ratio against the faster run of each round |\n|---|---|---|---|---|---|---|---|---|---|---|"
    );
    let mut ratios = Vec::new();
    let mut strict_ratios = Vec::new();
    for (i, (job, t)) in jobs.iter().zip(&timings).enumerate() {
        let s = all.iter().find(|s| s.name == job.name);
        let (w, h) = s.map(|s| (s.width, s.height)).unwrap_or((0, 0));
        let ratio = t.ratio(job);
        if let Some(r) = ratio {
            ratios.push((job.name.clone(), r));
        }
        let strict = t.strict_ratio(job);
        strict_ratios.extend(strict);
        let same = match (t.image_hash[0], t.image_hash[1]) {
            (Some(a), Some(b)) if a == b => "yes",
            (Some(_), Some(_)) => "NO",
            _ => "NA",
        };
        // The measured columns, in the order both tables give them.
        let cells = [
            fmt_ms(t.median(job, Impl::Fixedgl)),
            fmt_ms(t.median(job, Impl::LlvmDefault)),
            fmt_ms(t.median(job, Impl::LlvmSingle)),
            fmt_ratio(ratio),
            t.ratio_range(job),
            same.to_string(),
            fmt_ratio(strict),
        ];
        let _ = writeln!(
            md,
            "| {} | {} | {w}x{h} | {} | {} |",
            i + 1,
            job.name,
            job.frames,
            cells.join(" | ")
        );
        let _ = writeln!(
            tsv,
            "{}\t{w}\t{h}\t{}\t{}",
            job.name,
            job.frames,
            cells.join("\t")
        );
    }
    write(&out.join("bench.tsv"), &tsv)?;
    let g = geomean(ratios.iter().map(|r| r.1));
    let worst = ratios
        .iter()
        .cloned()
        .fold(None::<(String, f64)>, |acc, r| match acc {
            Some(a) if a.1 >= r.1 => Some(a),
            _ => Some(r),
        });
    let above = ratios.iter().filter(|r| r.1 > 0.5).count();
    let strict_g = geomean(strict_ratios.iter().copied());
    let strict_above = strict_ratios.iter().filter(|&&r| r > 0.5).count();
    let mut head = String::new();
    let _ = writeln!(
        head,
        "* Scenes: {} timed{}. Geometric mean of the ratios: **{}** (target <= 0.33); worst: {} ({}); scenes above 0.5: {above} (target 0).",
        ratios.len(),
        if failed.is_empty() && timings.iter().all(|t| t.error.is_none()) {
            String::new()
        } else {
            format!(
                ", {} failed to build or run (see the bench output)",
                failed.len() + timings.iter().filter(|t| t.error.is_some()).count()
            )
        },
        fmt_ratio(g),
        worst.as_ref().map(|w| w.0.as_str()).unwrap_or("NA"),
        fmt_ratio(worst.as_ref().map(|w| w.1)),
    );
    let _ = writeln!(
        head,
        "* ratio = median over rounds of fixedgl ms / the ms of the same round's run of the faster llvmpipe configuration (default threads or LP_NUM_THREADS=0, whichever has the lower median); ms columns are medians over rounds. \"same bytes\": fixedgl's final image equals llvmpipe's (round 0).\n* Stricter, against the faster of the two llvmpipe runs in each round (the better of two noisy runs against one of fixedgl): geometric mean **{}**, scenes above 0.5: {strict_above}.\n",
        fmt_ratio(strict_g)
    );
    for e in &failed {
        eprintln!("bench: {e}");
    }
    println!(
        "bench: corpus: geometric-mean ratio {} over {} scene(s), worst {} {}, {above} above 0.5",
        fmt_ratio(g),
        ratios.len(),
        worst.as_ref().map(|w| w.0.as_str()).unwrap_or("NA"),
        fmt_ratio(worst.as_ref().map(|w| w.1))
    );
    Ok(format!("{head}{md}"))
}

fn bench_job(
    name: String,
    exes: &(PathBuf, PathBuf),
    args: &[&str],
    image: bool,
    impls: &[Impl],
) -> Job {
    Job {
        name,
        fixedgl_exe: exes.0.clone(),
        mesa_exe: exes.1.clone(),
        args: args.iter().map(|s| s.to_string()).collect(),
        image,
        clean_gl: true,
        impls: impls.to_vec(),
        frames: 1,
    }
}

fn scaling_part(
    ctx: &Ctx,
    exes: &(PathBuf, PathBuf),
    a: &Args,
    out: &Path,
) -> Result<String, String> {
    let mut jobs = Vec::new();
    for &t in &a.triangles {
        let ts = t.to_string();
        let ss = SCALING_SIZE.to_string();
        jobs.push(bench_job(
            format!("mesh_t{t}_s{SCALING_SIZE}"),
            exes,
            &["mesh", "--triangles", &ts, "--size", &ss],
            false,
            &ALL_IMPLS,
        ));
    }
    let ntri = jobs.len();
    for &s in &a.sizes {
        let ts = RESOLUTION_TRIANGLES.to_string();
        let ss = s.to_string();
        jobs.push(bench_job(
            format!("mesh_t{RESOLUTION_TRIANGLES}_s{s}"),
            exes,
            &["mesh", "--triangles", &ts, "--size", &ss],
            false,
            &ALL_IMPLS,
        ));
    }
    let timings = measure(ctx, "scaling", &mut jobs);
    let mut md = String::new();
    let mut tsv = String::from(
        "curve\ttriangles\tsize\tframes\tfixedgl_ms\tllvmpipe_ms\tllvmpipe_t0_ms\tratio\n",
    );
    let mut panels = Vec::new();
    for (curve, range, title, xlabel) in [
        (
            "triangles",
            0..ntri,
            format!("MS PER FRAME VS TRIANGLES ({SCALING_SIZE}X{SCALING_SIZE})"),
            "TRIANGLES",
        ),
        (
            "resolution",
            ntri..jobs.len(),
            format!("MS PER FRAME VS PIXELS ({RESOLUTION_TRIANGLES} TRIANGLES)"),
            "PIXELS (WINDOW SIDE SQUARED)",
        ),
    ] {
        if range.is_empty() {
            continue;
        }
        let _ = writeln!(
            md,
            "\n{}:\n\n| triangles | size | frames | fixedgl ms | llvmpipe ms | llvmpipe ms (LP_NUM_THREADS=0) | ratio |\n|---|---|---|---|---|---|---|",
            if curve == "triangles" {
                format!("Against triangle count at {SCALING_SIZE}x{SCALING_SIZE}")
            } else {
                format!("Against resolution at about {RESOLUTION_TRIANGLES} triangles")
            }
        );
        let mut series: Vec<Series> = ALL_IMPLS
            .iter()
            .map(|&i| Series {
                label: match i {
                    Impl::Fixedgl => "FIXEDGL",
                    Impl::LlvmDefault => "LLVMPIPE",
                    Impl::LlvmSingle => "LLVMPIPE LP_NUM_THREADS=0",
                }
                .to_string(),
                color: match i {
                    Impl::Fixedgl => [0, 140, 0],
                    Impl::LlvmDefault => [200, 30, 30],
                    Impl::LlvmSingle => [40, 70, 220],
                },
                points: Vec::new(),
            })
            .collect();
        for j in range {
            let (job, t) = (&jobs[j], &timings[j]);
            let tris = t.extra_median(job, false, "triangles").unwrap_or(0.0);
            let size: u32 = job.args[4].parse().unwrap_or(0);
            let x = if curve == "triangles" {
                tris
            } else {
                f64::from(size) * f64::from(size)
            };
            for (k, &i) in ALL_IMPLS.iter().enumerate() {
                if let Some(ms) = t.median(job, i) {
                    series[k].points.push((x, ms));
                }
            }
            let cells = [
                fmt_ms(t.median(job, Impl::Fixedgl)),
                fmt_ms(t.median(job, Impl::LlvmDefault)),
                fmt_ms(t.median(job, Impl::LlvmSingle)),
                fmt_ratio(t.ratio(job)),
            ];
            let _ = writeln!(
                md,
                "| {tris} | {size}x{size} | {} | {} | {} | {} | {} |",
                job.frames, cells[0], cells[1], cells[2], cells[3]
            );
            let _ = writeln!(
                tsv,
                "{curve}\t{tris}\t{size}\t{}\t{}\t{}\t{}\t{}",
                job.frames, cells[0], cells[1], cells[2], cells[3]
            );
        }
        // Growth exponents: d log(ms) / d log(x), over the whole curve and its last step.
        let slope = |pts: &[(f64, f64)], from: usize| -> String {
            match (pts.get(from), pts.last()) {
                (Some(a), Some(b)) if b.0 > a.0 && a.1 > 0.0 && b.1 > 0.0 => {
                    format!("{:.2}", (b.1 / a.1).ln() / (b.0 / a.0).ln())
                }
                _ => "NA".to_string(),
            }
        };
        let _ = writeln!(
            md,
            "\nlog-log slope (1 = linear growth), whole curve / last step: {}",
            series
                .iter()
                .map(|s| format!(
                    "{} {} / {}",
                    s.label
                        .to_lowercase()
                        .replace("lp_num_threads", "LP_NUM_THREADS"),
                    slope(&s.points, 0),
                    slope(&s.points, s.points.len().saturating_sub(2))
                ))
                .collect::<Vec<_>>()
                .join("; ")
        );
        panels.push(Panel {
            title,
            xlabel: xlabel.to_string(),
            series,
        });
    }
    write(&out.join("bench_scaling.tsv"), &tsv)?;
    let png = out.join("bench_scaling.png");
    crate::curves::draw(&panels)
        .save(&png)
        .map_err(|e| format!("cannot write {}: {e}", png.display()))?;
    Ok(format!(
        "A lit wavy grid (one directional light, specular; every triangle front-facing, covering about 80% of the window; one triangle strip per row, glNormal3fv + glVertex3fv) from `c_tests/bench/bench.c mesh`. ms columns are medians over rounds.\n\n![ms per frame against triangles and resolution](bench_scaling.png)\n{md}"
    ))
}

fn fixed_part(ctx: &Ctx, exes: &(PathBuf, PathBuf)) -> Result<String, String> {
    let ss = FIXED_SIZE.to_string();
    let mut jobs = vec![bench_job(
        format!("clear_s{FIXED_SIZE}"),
        exes,
        &["clear", "--size", &ss],
        false,
        &ALL_IMPLS,
    )];
    let t = measure(ctx, "fixed", &mut jobs);
    let (job, t) = (&jobs[0], &t[0]);
    let us = |v: Option<f64>| {
        v.map(|ms| format!("{:.1}", ms * 1000.0))
            .unwrap_or_else(|| "NA".to_string())
    };
    let mean = |i| us(t.median(job, i));
    let fastest = |i| {
        us(median(
            (0..ctx.rounds as usize)
                .filter_map(|r| t.extra_value(job, i, r, "min_frame_ms"))
                .collect(),
        ))
    };
    println!(
        "bench: fixed cost at {FIXED_SIZE}x{FIXED_SIZE}: fixedgl {} us (fastest frame {} us)",
        mean(Impl::Fixedgl),
        fastest(Impl::Fixedgl)
    );
    Ok(format!(
        "glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT) + glFinish per frame, no geometry, at {FIXED_SIZE}x{FIXED_SIZE} RGBA with 24-bit depth and 8-bit stencil (`bench.c clear`; {} frames per run; target: fixedgl under 50 us). Medians over rounds of each run's mean frame and of its fastest frame.\n\n| us per frame | fixedgl | llvmpipe | llvmpipe (LP_NUM_THREADS=0) |\n|---|---|---|---|\n| mean | {} | {} | {} |\n| fastest frame | {} | {} | {} |\n",
        job.frames,
        mean(Impl::Fixedgl),
        mean(Impl::LlvmDefault),
        mean(Impl::LlvmSingle),
        fastest(Impl::Fixedgl),
        fastest(Impl::LlvmDefault),
        fastest(Impl::LlvmSingle),
    ))
}

fn calls_part(ctx: &Ctx, exes: &(PathBuf, PathBuf), count: u64) -> Result<String, String> {
    let cs = count.to_string();
    let modes = ["vertex", "normal", "color", "drawarrays"];
    let mut jobs: Vec<Job> = modes
        .iter()
        .map(|m| {
            bench_job(
                format!("calls_{m}"),
                exes,
                &[m, "--count", &cs],
                false,
                &ALL_IMPLS,
            )
        })
        .collect();
    let t = measure(ctx, "calls", &mut jobs);
    let per = |ms: Option<f64>| ms.map(|ms| ms * 1.0e6 / count as f64);
    // ns per vertex of job k, whole frame: fixedgl, or llvmpipe's faster configuration.
    let total = |k: usize, llvm: bool| {
        per(if llvm {
            t[k].llvm_best(&jobs[k])
        } else {
            t[k].median(&jobs[k], Impl::Fixedgl)
        })
    };
    // ns per vertex of job k spent between glBegin and glEnd.
    let inside =
        |k: usize, llvm: bool| per(t[k].extra_median(&jobs[k], llvm, "calls_ms_per_frame"));
    let diff = |a: Option<f64>, b: Option<f64>| Some(a? - b?);
    let fmt = |v: Option<f64>| {
        v.map(|v| format!("{v:.1}"))
            .unwrap_or_else(|| "NA".to_string())
    };
    type Row<'a> = (&'a str, Box<dyn Fn(bool) -> Option<f64> + 'a>);
    let rows: Vec<Row> = vec![
        (
            "glVertex3f, whole frame (calls + glEnd + glFinish) / N",
            Box::new(|l| total(0, l)),
        ),
        (
            "glVertex3f, part between glBegin and glEnd: the calls",
            Box::new(|l| inside(0, l)),
        ),
        (
            "glVertex3f, part in glEnd + glFinish: the draw of the clipped points",
            Box::new(|l| diff(total(0, l), inside(0, l))),
        ),
        (
            "glNormal3f (normal+vertex loop - vertex loop, between glBegin and glEnd)",
            Box::new(|l| diff(inside(1, l), inside(0, l))),
        ),
        (
            "glColor3f (color+vertex loop - vertex loop, between glBegin and glEnd)",
            Box::new(|l| diff(inside(2, l), inside(0, l))),
        ),
        (
            "glNormal3f + glVertex3f, whole frame / N",
            Box::new(|l| total(1, l)),
        ),
        (
            "glColor3f + glVertex3f, whole frame / N",
            Box::new(|l| total(2, l)),
        ),
        (
            "the same points through one glDrawArrays, whole frame / N",
            Box::new(|l| total(3, l)),
        ),
    ];
    let mut md = format!(
        "{count} calls per frame inside one glBegin(GL_POINTS)/glEnd, every point outside the view volume (clipped, nothing rasterised), lighting off (`bench.c vertex|normal|color|drawarrays`, {} frames per run). ns per call from medians over rounds; Mesa: the faster of its two thread settings in each round. Mesa's vbo draws each full vertex buffer while the calls are still being made, so its \"calls\" part includes some drawing; fixedgl draws at glEnd / glFinish.\n\n| ns per call | fixedgl | Mesa |\n|---|---|---|\n",
        jobs[0].frames
    );
    for (label, f) in &rows {
        let _ = writeln!(md, "| {label} | {} | {} |", fmt(f(false)), fmt(f(true)));
    }
    println!(
        "bench: ns per call fixedgl/Mesa: glVertex3f {}/{} (calls {}/{}), glNormal3f {}/{}, glColor3f {}/{}",
        fmt(total(0, false)),
        fmt(total(0, true)),
        fmt(inside(0, false)),
        fmt(inside(0, true)),
        fmt(diff(inside(1, false), inside(0, false))),
        fmt(diff(inside(1, true), inside(0, true))),
        fmt(diff(inside(2, false), inside(0, false))),
        fmt(diff(inside(2, true), inside(0, true))),
    );
    Ok(md)
}

/// Instructions per frame of `job` under callgrind (`FIXEDGL_THREADS=1`, counting only
/// `bench_frame`, i.e. draw + glFinish, over the warm-up frame and one timed frame).
fn callgrind_ir_per_frame(ctx: &Ctx, job: &Job) -> Result<f64, String> {
    let base = ctx.build.join(format!("{}.callgrind", job.name));
    let cg_out = PathBuf::from(format!("{}.out", base.display()));
    let _ = fs::remove_file(&cg_out);
    let log = |ext: &str| PathBuf::from(format!("{}.{ext}", base.display()));
    let so = fs::File::create(log("stdout")).map_err(|e| e.to_string())?;
    let se = fs::File::create(log("stderr")).map_err(|e| e.to_string())?;
    let mut child = std::process::Command::new("valgrind")
        .arg("--tool=callgrind")
        .arg(format!("--callgrind-out-file={}", cg_out.display()))
        .args(["--collect-atstart=no", "--toggle-collect=bench_frame"])
        .arg(&job.fixedgl_exe)
        .args(&job.args)
        .args(["--frames", "1"])
        .env("FIXEDGL_THREADS", "1")
        .env_remove("LD_PRELOAD")
        .stdin(std::process::Stdio::null())
        .stdout(so)
        .stderr(se)
        .spawn()
        .map_err(|e| format!("cannot run valgrind: {e}"))?;
    match runner::wait_timeout(&mut child, ctx.timeout) {
        Ok(st) if st.success() => {}
        Ok(st) => return Err(format!("valgrind {}", runner::describe_status(&st))),
        Err(e) => return Err(e),
    }
    let text = fs::read_to_string(&cg_out).map_err(|e| format!("{}: {e}", cg_out.display()))?;
    let total: f64 = text
        .lines()
        .find_map(|l| {
            l.strip_prefix("totals:")
                .or_else(|| l.strip_prefix("summary:"))
        })
        .and_then(|v| v.split_whitespace().next()?.parse().ok())
        .ok_or_else(|| format!("no totals in {}", cg_out.display()))?;
    Ok(total / 2.0)
}

fn valgrind_available() -> bool {
    std::process::Command::new("valgrind")
        .arg("--version")
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

fn leaveout_part(
    ctx: &Ctx,
    exes: &(PathBuf, PathBuf),
    features: &[String],
    callgrind: bool,
    out: &Path,
) -> Result<String, String> {
    let ss = LEAVEOUT_SIZE.to_string();
    let mut jobs = Vec::new();
    for f in features {
        for v in ["never", "off", "on"] {
            jobs.push(bench_job(
                format!("leaveout_{f}_{v}"),
                exes,
                &["leaveout", "--size", &ss, "--feature", f, "--variant", v],
                true,
                &[Impl::Fixedgl],
            ));
        }
    }
    let t = measure(ctx, "leaveout", &mut jobs);
    let callgrind = callgrind && valgrind_available();
    let mut ir: Vec<Option<f64>> = vec![None; jobs.len()];
    if callgrind {
        let start = Instant::now();
        for (k, job) in jobs.iter().enumerate() {
            if k % 3 == 2 {
                continue; // "on" is only for scale
            }
            match callgrind_ir_per_frame(ctx, job) {
                Ok(v) => ir[k] = Some(v),
                Err(e) => eprintln!("bench: leaveout: {} under callgrind: {e}", job.name),
            }
        }
        println!(
            "bench: leaveout: callgrind counts done ({:.0} s)",
            start.elapsed().as_secs_f64()
        );
    }
    // The fastest frame of each run (preemption on the shared machine only ever adds time).
    let min_frame = |k: usize| -> Vec<Option<f64>> {
        (0..ctx.rounds as usize)
            .map(|r| t[k].extra_value(&jobs[k], Impl::Fixedgl, r, "min_frame_ms"))
            .collect()
    };
    let mut md = format!(
        "fixedgl only. A lit scene at {LEAVEOUT_SIZE}x{LEAVEOUT_SIZE} (`bench.c leaveout`: 4 large quads and a 64x32 sphere, back faces culled, a directional and a positional light, glColor + glNormal per vertex, no depth test) in three variants per feature: **never** (the feature never touched), **off** (set up, then switched off as described), **on** (left on; for scale). Times are each run's fastest frame (ms), medians over rounds; diff = median of the per-round (off - never); noise = half the range of the per-round differences; \"within noise\" when |diff| <= noise or |diff| < 1% of never; \"timing noise (Ir equal)\" when not, but the instruction counts agree to 0.1%. {}\"same image\": never and off give identical bytes.\n\n| feature | off means | never ms | off ms | diff ms | diff % | noise ms | verdict | {}same image | on ms |\n|---|---|---|---|---|---|---|---|{}---|---|\n",
        if callgrind {
            "Ir: instructions per frame (draw + glFinish) counted by callgrind with FIXEDGL_THREADS=1, never / off, and their difference: deterministic, so any difference is real work. "
        } else {
            "(valgrind not found: no instruction counts.) "
        },
        if callgrind {
            "Ir never | Ir off | Ir diff | "
        } else {
            ""
        },
        if callgrind { "---|---|---|" } else { "" },
    );
    let mut tsv = String::from(
        "feature\tnever_ms\toff_ms\ton_ms\tdiff_ms\tnoise_ms\twithin_noise\tsame_image\tir_never\tir_off\n",
    );
    let mut summary = (0, 0, 0);
    for (k, f) in features.iter().enumerate() {
        let (n, o, on) = (3 * k, 3 * k + 1, 3 * k + 2);
        let never_r = min_frame(n);
        let off_r = min_frame(o);
        let diffs: Vec<f64> = never_r
            .iter()
            .zip(&off_r)
            .filter_map(|(a, b)| Some((*b)? - (*a)?))
            .collect();
        let never = median(never_r.iter().flatten().copied().collect());
        let off = median(off_r.iter().flatten().copied().collect());
        let on_ms = median(min_frame(on).into_iter().flatten().collect());
        let diff = median(diffs.clone());
        let noise = (diffs.len() >= 2).then(|| {
            let lo = diffs.iter().cloned().fold(f64::INFINITY, f64::min);
            let hi = diffs.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
            (hi - lo) / 2.0
        });
        let within = match (diff, noise, never) {
            (Some(d), Some(nz), Some(nv)) => Some(d.abs() <= nz || d.abs() < 0.01 * nv),
            (Some(d), None, Some(nv)) => Some(d.abs() < 0.01 * nv),
            _ => None,
        };
        let same = match (t[n].image_hash[0], t[o].image_hash[0]) {
            (Some(a), Some(b)) if a == b => "yes",
            (Some(_), Some(_)) => "NO",
            _ => "NA",
        };
        // Equal instruction counts (to 0.1%) mean the same work: a time difference beyond
        // the rounds' spread is then the machine's, not the code's.
        let same_work = match (ir[n], ir[o]) {
            (Some(a), Some(b)) => Some((b - a).abs() <= 0.001 * a),
            _ => None,
        };
        let verdict = match (within, same_work) {
            (Some(true), _) => "within noise",
            (Some(false), Some(true)) => "timing noise (Ir equal)",
            (Some(false), _) => "ABOVE NOISE",
            (None, _) => "NA",
        };
        summary.0 += 1;
        summary.1 += usize::from(within == Some(true));
        let pct = match (diff, never) {
            (Some(d), Some(nv)) if nv > 0.0 => format!("{:+.1}%", 100.0 * d / nv),
            _ => "NA".to_string(),
        };
        let what = FEATURES
            .iter()
            .find(|x| x.0 == f)
            .map(|x| x.1)
            .unwrap_or("");
        let fmt_ir = |v: Option<f64>| {
            v.map(|v| format!("{:.0}", v))
                .unwrap_or_else(|| "NA".to_string())
        };
        let ir_cells = if callgrind {
            let d = match (ir[n], ir[o]) {
                (Some(a), Some(b)) if a > 0.0 => {
                    if b == a {
                        summary.2 += 1;
                    }
                    format!("{:+.0} ({:+.3}%)", b - a, 100.0 * (b - a) / a)
                }
                _ => "NA".to_string(),
            };
            format!("{} | {} | {d} | ", fmt_ir(ir[n]), fmt_ir(ir[o]))
        } else {
            String::new()
        };
        let _ = writeln!(
            md,
            "| {f} | {what} | {} | {} | {} | {pct} | {} | {verdict} | {ir_cells}{same} | {} |",
            fmt_ms(never),
            fmt_ms(off),
            diff.map(|d| format!("{d:+.3}"))
                .unwrap_or_else(|| "NA".to_string()),
            fmt_ms(noise),
            fmt_ms(on_ms)
        );
        let _ = writeln!(
            tsv,
            "{f}\t{}\t{}\t{}\t{}\t{}\t{}\t{same}\t{}\t{}",
            fmt_ms(never),
            fmt_ms(off),
            fmt_ms(on_ms),
            diff.map(|d| format!("{d:.4}"))
                .unwrap_or_else(|| "NA".to_string()),
            fmt_ms(noise),
            within
                .map(|w| w.to_string())
                .unwrap_or_else(|| "NA".to_string()),
            fmt_ir(ir[n]),
            fmt_ir(ir[o]),
        );
    }
    write(&out.join("bench_leaveout.tsv"), &tsv)?;
    println!(
        "bench: leaveout: {} of {} features within noise{}",
        summary.1,
        summary.0,
        if callgrind {
            format!("; {} with identical instruction counts", summary.2)
        } else {
            String::new()
        }
    );
    Ok(md)
}

fn write(path: &Path, text: &str) -> Result<(), String> {
    fs::write(path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// The markdown of the sections that ran.
fn markdown(s: &Sections, header: &str) -> String {
    let mut md = format!("# fixedgl performance (`make bench`)\n\n{header}\n");
    for (title, body) in [
        ("Corpus: fixedgl against llvmpipe", &s.corpus),
        ("Per-frame fixed cost", &s.fixed),
        ("Immediate-mode call cost", &s.calls),
        ("Scaling", &s.scaling),
        (LEAVEOUT_HEADING, &s.leaveout),
    ] {
        if let Some(b) = body {
            let _ = write!(md, "\n## {title}\n\n{b}\n");
        }
    }
    md
}

/// The heading of the leave-out section of bench.md (the report copies that section).
pub const LEAVEOUT_HEADING: &str = "Leave-out: features set up then switched off";

pub fn main(argv: &[String]) -> ExitCode {
    let a = match parse_args(argv) {
        Ok(a) => a,
        Err(e) => {
            if !e.is_empty() {
                eprintln!("fixedgl-report --bench: {e}");
            }
            eprintln!("{USAGE}");
            return ExitCode::from(2);
        }
    };
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let out = crate::absolute(&a.out);
    let build = out.join("build");
    if let Err(e) = fs::create_dir_all(&build) {
        eprintln!(
            "fixedgl-report --bench: cannot create {}: {e}",
            build.display()
        );
        return ExitCode::from(2);
    }
    let libdir = match &a.lib {
        Some(p) if p.is_file() => crate::absolute(p)
            .parent()
            .map(Path::to_path_buf)
            .unwrap_or_default(),
        Some(p) => crate::absolute(p),
        None => match std::env::current_exe()
            .ok()
            .and_then(|e| e.parent().map(Path::to_path_buf))
        {
            Some(d) => d,
            None => {
                eprintln!(
                    "fixedgl-report --bench: cannot find the executable's directory; pass --lib"
                );
                return ExitCode::from(2);
            }
        },
    };
    if !libdir.join("libfixedgl.so").exists() {
        eprintln!(
            "fixedgl-report --bench: {} does not exist (cargo build --release, or pass --lib)",
            libdir.join("libfixedgl.so").display()
        );
        return ExitCode::from(2);
    }
    let timeout = Duration::from_secs(a.timeout.max(1));
    if let Err(e) = crate::probe_osmesa(&build, timeout) {
        eprintln!("fixedgl-report --bench: error: {e}");
        return ExitCode::from(2);
    }
    let ctx = Ctx {
        build: build.clone(),
        timeout,
        rounds: a.rounds,
        frames: a.frames,
        target_ms: a.target_ms,
    };
    let cpus = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1);
    let env_of = |k: &str| std::env::var(k).unwrap_or_else(|_| "unset".to_string());
    let header = format!(
        "{} CPU(s); {} interleaved round(s); {}; fixedgl {} (FIXEDGL_THREADS {}, FIXEDGL_SIMD {}); llvmpipe: Mesa's OSMesa with LP_NUM_THREADS unset (default) and 0.\n",
        cpus,
        a.rounds,
        match a.frames {
            Some(f) => format!("{f} timed frame(s) per run"),
            None => format!(
                "frames per run chosen for about {} ms of timed frames (one calibration run), after one untimed warm-up frame",
                a.target_ms
            ),
        },
        {
            let lib = libdir.join("libfixedgl.so");
            lib.strip_prefix(&root)
                .unwrap_or(&lib)
                .display()
                .to_string()
        },
        env_of("FIXEDGL_THREADS"),
        env_of("FIXEDGL_SIMD"),
    );
    let started = Instant::now();
    let has = |p: &str| a.parts.iter().any(|x| x == p);
    let mut s = Sections::default();
    let mut failed = false;
    let mut note = |r: Result<String, String>| match r {
        Ok(md) => Some(md),
        Err(e) => {
            eprintln!("fixedgl-report --bench: {e}");
            failed = true;
            None
        }
    };
    if has("corpus") {
        s.corpus = note(corpus_part(&ctx, &root, &libdir, &a.scenes, &out));
    }
    let needs_bench = ["scaling", "fixed", "calls", "leaveout"]
        .iter()
        .any(|p| has(p));
    if needs_bench {
        let source = root.join("c_tests").join("bench").join("bench.c");
        match build_pair(&root, &build, &libdir, "bench", &source, timeout) {
            Ok(exes) => {
                if has("fixed") {
                    s.fixed = note(fixed_part(&ctx, &exes));
                }
                if has("calls") {
                    s.calls = note(calls_part(&ctx, &exes, a.count));
                }
                if has("scaling") {
                    s.scaling = note(scaling_part(&ctx, &exes, &a, &out));
                }
                if has("leaveout") {
                    s.leaveout = note(leaveout_part(&ctx, &exes, &a.features, a.callgrind, &out));
                }
            }
            Err(e) => {
                eprintln!("fixedgl-report --bench: {e}");
                failed = true;
            }
        }
    }
    let md = markdown(&s, &header);
    let mut files = vec!["bench.md"];
    if let Err(e) = write(&out.join("bench.md"), &md) {
        eprintln!("fixedgl-report --bench: {e}");
        failed = true;
    }
    for f in [
        "bench.tsv",
        "bench_scaling.tsv",
        "bench_scaling.png",
        "bench_leaveout.tsv",
    ] {
        if out.join(f).exists() {
            files.push(f);
        }
    }
    println!("{md}");
    if let Some(dir) = &a.publish {
        for f in &files {
            if let Err(e) = fs::create_dir_all(dir).and_then(|_| fs::copy(out.join(f), dir.join(f)))
            {
                eprintln!(
                    "fixedgl-report --bench: cannot publish {f} to {}: {e}",
                    dir.display()
                );
                failed = true;
            }
        }
    }
    println!(
        "bench: wrote {} in {}/ ({:.0} s)",
        files.join(", "),
        out.display(),
        started.elapsed().as_secs_f64()
    );
    if failed {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    }
}

/// The performance section the published differential report carries when `make bench`
/// has published into the same directory: the corpus summary, a link to bench.md, the
/// scaling plot and the leave-out table.
pub fn report_section(dir: &Path) -> Option<String> {
    let md = fs::read_to_string(dir.join("bench.md")).ok()?;
    let mut s = String::from(
        "\n## Performance (from `make bench`)\n\nFull tables: [bench.md](bench.md) (corpus ratios against llvmpipe, fixed cost, call cost, scaling, leave-out).\n\n",
    );
    for l in md.lines().filter(|l| l.starts_with("* Scenes:")) {
        let _ = writeln!(s, "{l}");
    }
    if dir.join("bench_scaling.png").exists() {
        s.push_str("\n![ms per frame against triangles and resolution](bench_scaling.png)\n");
    }
    let heading = format!("## {LEAVEOUT_HEADING}");
    if let Some(start) = md.find(&heading) {
        let rest = &md[start + heading.len()..];
        let end = rest.find("\n## ").unwrap_or(rest.len());
        let _ = write!(s, "\n### {LEAVEOUT_HEADING}\n{}", &rest[..end]);
    }
    Some(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn job(impls: &[Impl]) -> Job {
        Job {
            name: "j".to_string(),
            fixedgl_exe: PathBuf::new(),
            mesa_exe: PathBuf::new(),
            args: vec![],
            image: false,
            clean_gl: true,
            impls: impls.to_vec(),
            frames: 1,
        }
    }

    #[test]
    fn the_ratio_is_the_median_of_per_round_ratios_against_the_faster_llvmpipe() {
        let j = job(&ALL_IMPLS);
        let t = Timing {
            ms: vec![
                vec![Some(1.0), Some(2.0), Some(9.0)],
                vec![Some(4.0), Some(2.0), Some(3.0)],
                vec![Some(2.0), Some(8.0), Some(30.0)],
            ],
            ..Default::default()
        };
        // The default configuration's median (3) is below the single-threaded one's (8): the
        // rounds' ratios against it are 1/4, 2/2 and 9/3.
        assert_eq!(t.ratio(&j), Some(1.0));
        assert_eq!(t.llvm_best(&j), Some(3.0));
        // Against the faster run of each round: 1/min(4,2) = 0.5, 2/min(2,8) = 1, 9/min(3,30) = 3.
        assert_eq!(t.strict_ratio(&j), Some(1.0));
        // The baseline is one configuration for every round; the stricter figure takes the
        // faster run of each round. Single-threaded: median 3 against 4.
        let t = Timing {
            ms: vec![
                vec![Some(2.0), Some(2.0), Some(2.0)],
                vec![Some(4.0), Some(1.0), Some(5.0)],
                vec![Some(3.0), Some(4.0), Some(2.0)],
            ],
            ..Default::default()
        };
        assert_eq!(t.baseline(&j), Impl::LlvmSingle);
        // 2/3, 2/4, 2/2 against min(4,3), min(1,4), min(5,2): 2/3, 2, 1.
        assert_eq!(t.ratio(&j), Some(2.0 / 3.0));
        assert_eq!(t.strict_ratio(&j), Some(1.0));
        assert_eq!(t.llvm_best(&j), Some(3.0));
        assert_eq!(t.median(&j, Impl::Fixedgl), Some(2.0));
        assert_eq!(geomean([0.5, 2.0, 1.0].into_iter()), Some(1.0));
    }

    #[test]
    fn the_report_section_carries_summary_plot_and_leaveout() {
        let dir = std::env::temp_dir().join(format!("fixedgl-bench-sec-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        assert!(report_section(&dir).is_none());
        let md = markdown(
            &Sections {
                corpus: Some("* Scenes: 2 timed.\n".to_string()),
                leaveout: Some("| fog | x |\n".to_string()),
                ..Default::default()
            },
            "header",
        );
        fs::write(dir.join("bench.md"), md).unwrap();
        fs::write(dir.join("bench_scaling.png"), b"").unwrap();
        let s = report_section(&dir).unwrap();
        let _ = fs::remove_dir_all(&dir);
        assert!(s.contains("* Scenes: 2 timed."), "{s}");
        assert!(s.contains("(bench_scaling.png)"), "{s}");
        assert!(s.contains("| fog | x |"), "{s}");
    }

    #[test]
    fn arguments_are_checked() {
        let a = |v: &[&str]| parse_args(&v.iter().map(|s| s.to_string()).collect::<Vec<_>>());
        assert!(a(&["--out", "x"]).is_ok());
        assert!(a(&[]).is_err());
        assert!(a(&["--out", "x", "--parts", "corpus,nope"]).is_err());
        assert!(a(&["--out", "x", "--features", "fog,zzz"]).is_err());
        assert!(a(&["--out", "x", "--rounds", "0"]).is_err());
        let ok = a(&["--out", "x", "--triangles", "10,20", "--sizes", "64"]).unwrap();
        assert_eq!((ok.triangles, ok.sizes), (vec![10, 20], vec![64]));
    }
}
