//! report.tsv and report.md.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::metrics::Metrics;
use crate::scenes::Scene;

/// Everything measured for one scene.
#[derive(Debug, Clone)]
pub struct SceneResult {
    pub index: usize,
    pub scene: Scene,
    /// Problems for the status column ("ok" when empty).
    pub problems: Vec<String>,
    /// Reasons this scene fails `--check` (empty: passes).
    pub check_failures: Vec<String>,
    pub notes: Vec<String>,
    pub llvmpipe_ms: Option<f64>,
    pub fixedgl_ms: Option<f64>,
    pub preload_ms: Option<f64>,
    pub softpipe_ms: Option<f64>,
    pub linked: Option<Metrics>,
    pub preload: Option<Metrics>,
    pub softpipe: Option<Metrics>,
    pub diff_png: PathBuf,
    pub preload_diff_png: PathBuf,
    pub renderer_llvmpipe: String,
    pub renderer_softpipe: String,
    pub renderer_fixedgl: String,
    pub renderer_preload: String,
}

impl SceneResult {
    pub fn new(index: usize, scene: Scene, images: &Path) -> Self {
        let diff_png = images.join(format!("{}.diff.png", scene.name));
        let preload_diff_png = images.join(format!("{}.preload.diff.png", scene.name));
        SceneResult {
            index,
            scene,
            problems: Vec::new(),
            check_failures: Vec::new(),
            notes: Vec::new(),
            llvmpipe_ms: None,
            fixedgl_ms: None,
            preload_ms: None,
            softpipe_ms: None,
            linked: None,
            preload: None,
            softpipe: None,
            diff_png,
            preload_diff_png,
            renderer_llvmpipe: String::new(),
            renderer_softpipe: String::new(),
            renderer_fixedgl: String::new(),
            renderer_preload: String::new(),
        }
    }
    pub fn status(&self) -> String {
        if self.problems.is_empty() {
            "ok".to_string()
        } else {
            self.problems.join(";")
        }
    }
    pub fn pass(&self) -> bool {
        self.check_failures.is_empty()
    }
    pub fn time_ratio(&self) -> Option<f64> {
        match (self.fixedgl_ms, self.llvmpipe_ms) {
            (Some(f), Some(o)) if o > 0.0 => Some(f / o),
            _ => None,
        }
    }
    /// The larger of the linked and preload gt1 percentages.
    pub fn worst_gt1(&self) -> Option<f64> {
        let a = self.linked.map(|m| m.gt1_pct);
        let b = self.preload.map(|m| m.gt1_pct);
        match (a, b) {
            (Some(x), Some(y)) => Some(x.max(y)),
            (x, y) => x.or(y),
        }
    }
}

const NA: &str = "NA";

fn f(v: Option<f64>, prec: usize) -> String {
    match v {
        Some(x) if x.is_infinite() => "inf".to_string(),
        Some(x) => format!("{x:.prec$}"),
        None => NA.to_string(),
    }
}

fn metric_cols(m: &Option<Metrics>) -> [String; 5] {
    match m {
        Some(m) => [
            m.max_diff.to_string(),
            format!("{:.5}", m.mean_diff),
            format!("{:.4}", m.identical_pct),
            format!("{:.4}", m.gt1_pct),
            f(Some(m.psnr_db), 2),
        ],
        None => std::array::from_fn(|_| NA.to_string()),
    }
}

/// Column names of report.tsv, in order.
pub const TSV_COLUMNS: &[&str] = &[
    "index",
    "scene",
    "status",
    "check",
    "budget_gt1_pct",
    "fixedgl_ms",
    "osmesa_ms",
    "time_ratio",
    "max_diff",
    "mean_diff",
    "identical_pct",
    "gt1_pct",
    "psnr_db",
    "preload_ms",
    "preload_max_diff",
    "preload_mean_diff",
    "preload_identical_pct",
    "preload_gt1_pct",
    "preload_psnr_db",
    "softpipe_ms",
    "softpipe_max_diff",
    "softpipe_mean_diff",
    "softpipe_identical_pct",
    "softpipe_gt1_pct",
    "softpipe_psnr_db",
    "width",
    "height",
    "notes",
];

pub fn tsv(results: &[SceneResult]) -> String {
    let mut s = TSV_COLUMNS.join("\t");
    s.push('\n');
    for r in results {
        let mut row: Vec<String> = vec![
            r.index.to_string(),
            r.scene.name.clone(),
            r.status(),
            if r.pass() { "pass" } else { "FAIL" }.to_string(),
            format!("{}", r.scene.budget_gt1_pct),
            f(r.fixedgl_ms, 4),
            f(r.llvmpipe_ms, 4),
            f(r.time_ratio(), 4),
        ];
        row.extend(metric_cols(&r.linked));
        row.push(f(r.preload_ms, 4));
        row.extend(metric_cols(&r.preload));
        row.push(f(r.softpipe_ms, 4));
        row.extend(metric_cols(&r.softpipe));
        row.push(r.scene.width.to_string());
        row.push(r.scene.height.to_string());
        let notes = if r.notes.is_empty() {
            "-".to_string()
        } else {
            r.notes.join("; ")
        };
        row.push(notes.replace(['\t', '\n'], " "));
        s.push_str(&row.join("\t"));
        s.push('\n');
    }
    s
}

/// Geometric mean of the positive finite values.
pub fn geomean(v: impl Iterator<Item = f64>) -> Option<f64> {
    let (mut sum, mut n) = (0.0, 0usize);
    for x in v.filter(|x| *x > 0.0 && x.is_finite()) {
        sum += x.ln();
        n += 1;
    }
    (n > 0).then(|| (sum / n as f64).exp())
}

/// Settings shown at the top of report.md.
pub struct RunInfo {
    pub frames: u32,
    pub rounds: u32,
    pub lp_threads: u32,
    pub lib: PathBuf,
}

fn esc(s: &str) -> String {
    s.replace('|', "\\|")
}

fn first_nonempty<'a>(
    results: &'a [SceneResult],
    get: impl Fn(&'a SceneResult) -> &'a str,
) -> &'a str {
    results
        .iter()
        .map(get)
        .find(|s| !s.is_empty())
        .unwrap_or("(not run)")
}

pub fn markdown(results: &[SceneResult], info: &RunInfo) -> String {
    let mut s = String::new();
    let n = results.len();
    let passed = results.iter().filter(|r| r.pass()).count();
    let _ = writeln!(s, "# fixedgl differential report\n");
    let _ = writeln!(s, "## Summary\n");
    let _ = writeln!(
        s,
        "* Scenes: {n}; passing their budget (linked and LD_PRELOAD): {passed}; failing: {}.",
        n - passed
    );
    match geomean(results.iter().filter_map(|r| r.time_ratio())) {
        Some(g) => {
            let k = results.iter().filter(|r| r.time_ratio().is_some()).count();
            let _ = writeln!(
                s,
                "* Geometric-mean time ratio fixedgl/llvmpipe: **{g:.3}** over {k} scenes (below 1 = fixedgl faster)."
            );
        }
        None => {
            let _ = writeln!(
                s,
                "* Geometric-mean time ratio fixedgl/llvmpipe: NA (no scene has both timings)."
            );
        }
    }
    let worst = results
        .iter()
        .filter_map(|r| r.worst_gt1().map(|g| (g, r)))
        .max_by(|a, b| a.0.partial_cmp(&b.0).unwrap_or(std::cmp::Ordering::Equal));
    match worst {
        Some((g, _)) if g <= 0.0 => {
            let _ = writeln!(
                s,
                "* Worst gt1 scene: none: every fixedgl image is within 1 of llvmpipe everywhere."
            );
        }
        Some((g, r)) => {
            let _ = writeln!(
                s,
                "* Worst gt1 scene (fixedgl vs llvmpipe, linked or preload): **{}** (#{}) with {g:.4}% (budget {}%).",
                r.scene.name, r.index, r.scene.budget_gt1_pct
            );
        }
        None => {
            let _ = writeln!(s, "* Worst gt1 scene: NA (no fixedgl image).");
        }
    }
    let sp_worst = results
        .iter()
        .filter_map(|r| r.softpipe.map(|m| (m.gt1_pct, r)))
        .max_by(|a, b| a.0.partial_cmp(&b.0).unwrap_or(std::cmp::Ordering::Equal));
    if let Some((g, r)) = sp_worst {
        let _ = writeln!(
            s,
            "* Yardstick: softpipe vs llvmpipe worst gt1 is {} with {g:.4}%; geometric-mean softpipe/llvmpipe time {}.",
            r.scene.name,
            f(
                geomean(
                    results
                        .iter()
                        .filter_map(|r| match (r.softpipe_ms, r.llvmpipe_ms) {
                            (Some(a), Some(b)) if b > 0.0 => Some(a / b),
                            _ => None,
                        })
                ),
                3
            )
        );
    }
    let _ = writeln!(
        s,
        "* Threads: llvmpipe runs with `LP_NUM_THREADS={}` (`GALLIUM_DRIVER=llvmpipe`); softpipe is single-threaded (`GALLIUM_DRIVER=softpipe`); fixedgl runs as it is.",
        info.lp_threads
    );
    let _ = writeln!(
        s,
        "* Timing: {} frame(s) per run, {} alternating round(s) of llvmpipe and fixedgl (linked); median of each program's own `ms_per_frame` (frame loop only). Preload and softpipe: one run each.",
        info.frames, info.rounds
    );
    let _ = writeln!(
        s,
        "* Renderers: llvmpipe `{}`; softpipe `{}`; fixedgl linked `{}`; fixedgl preload `{}`.",
        esc(first_nonempty(results, |r| &r.renderer_llvmpipe)),
        esc(first_nonempty(results, |r| &r.renderer_softpipe)),
        esc(first_nonempty(results, |r| &r.renderer_fixedgl)),
        esc(first_nonempty(results, |r| &r.renderer_preload))
    );
    let _ = writeln!(s, "* Library: `{}`.", info.lib.display());
    let _ = writeln!(
        s,
        "\nMetrics compare all four channels (RGBA) of the final buffer against llvmpipe. gt1 = % of pixels with some channel off by more than 1; PSNR over all channel values (peak 255). `osmesa ms` is llvmpipe.\n"
    );

    let _ = writeln!(s, "## Results\n");
    let _ = writeln!(
        s,
        "| # | scene | status | check | budget % | fixedgl ms | osmesa ms | ratio | max | mean | identical % | gt1 % | PSNR dB | preload gt1 % | preload max | softpipe gt1 % | softpipe max | softpipe PSNR | images |"
    );
    let _ = writeln!(
        s,
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
    );
    for r in results {
        let m = metric_cols(&r.linked);
        let p = metric_cols(&r.preload);
        let sp = metric_cols(&r.softpipe);
        let name = &r.scene.name;
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | [ref](images/{name}.osmesa.png) [fixedgl](images/{name}.fixedgl.png) [diff](images/{name}.diff.png) [softpipe](images/{name}.softpipe.diff.png) |",
            r.index,
            name,
            esc(&r.status()),
            if r.pass() { "pass" } else { "**FAIL**" },
            r.scene.budget_gt1_pct,
            f(r.fixedgl_ms, 3),
            f(r.llvmpipe_ms, 3),
            f(r.time_ratio(), 3),
            m[0],
            m[1],
            m[2],
            m[3],
            m[4],
            p[3],
            p[0],
            sp[3],
            sp[0],
            sp[4],
        );
    }
    let notes: Vec<&SceneResult> = results
        .iter()
        .filter(|r| !r.notes.is_empty() || !r.check_failures.is_empty())
        .collect();
    if !notes.is_empty() {
        let _ = writeln!(s, "\n## Notes and failures\n");
        for r in notes {
            for c in &r.check_failures {
                let _ = writeln!(s, "* #{} {}: **{}**", r.index, r.scene.name, esc(c));
            }
            for c in &r.notes {
                let _ = writeln!(s, "* #{} {}: {}", r.index, r.scene.name, esc(c));
            }
        }
    }
    let _ = writeln!(s, "\n## Error versus time\n");
    let _ = writeln!(s, "![error vs time](error_vs_time.png)\n");
    let _ = writeln!(
        s,
        "Each scene is drawn at x = time ratio (log), y = gt1 % (log; 0 in the band at the bottom), labelled with its index: a dot for the linked build (green: scene passes, red: fails), a blue square for LD_PRELOAD. The dashed red line is the default budget.\n"
    );
    let _ = writeln!(
        s,
        "Diff images: faint grey = identical (a dim copy of the reference), blue = off by exactly 1, red to yellow = off by 2 to 32 and more.\n"
    );
    let _ = writeln!(s, "## Scenes\n");
    for r in results {
        let _ = writeln!(
            s,
            "{}. **{}** ({}x{}): {}",
            r.index,
            r.scene.name,
            r.scene.width,
            r.scene.height,
            esc(&r.scene.description)
        );
    }
    s
}

/// The summary and a compact per-scene table, for the README and `docs/`: no absolute paths
/// and no links into the (uncommitted) output directory.
pub fn published(results: &[SceneResult], info: &RunInfo) -> String {
    let full = markdown(results, info);
    let mut s = String::new();
    for line in full
        .lines()
        .skip_while(|l| !l.starts_with("## Summary"))
        .skip(1)
        .take_while(|l| !l.starts_with("Metrics compare"))
        .filter(|l| !l.starts_with("* Library:") && !l.trim().is_empty())
    {
        let _ = writeln!(s, "{line}");
    }
    let _ = writeln!(
        s,
        "\n| # | scene | fixedgl ms | llvmpipe ms | ratio | max diff | gt1 % | preload gt1 % | softpipe gt1 % |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|");
    for r in results {
        let ratio = r
            .time_ratio()
            .map(|t| format!("{t:.3}"))
            .unwrap_or_else(|| "NA".to_string());
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {ratio} | {} | {} | {} | {} |",
            r.index,
            r.scene.name,
            f(r.fixedgl_ms, 3),
            f(r.llvmpipe_ms, 3),
            r.linked
                .map_or("NA".to_string(), |m| m.max_diff.to_string()),
            f(r.linked.map(|m| m.gt1_pct), 4),
            f(r.preload.map(|m| m.gt1_pct), 4),
            f(r.softpipe.map(|m| m.gt1_pct), 4),
        );
    }
    s
}

/// Replace the text between `<!-- report:begin -->` and `<!-- report:end -->` in `readme`.
pub fn splice_readme(readme: &str, block: &str) -> Option<String> {
    const BEGIN: &str = "<!-- report:begin -->";
    const END: &str = "<!-- report:end -->";
    let start = readme.find(BEGIN)? + BEGIN.len();
    let end = readme[start..].find(END)? + start;
    Some(format!("{}\n{}{}", &readme[..start], block, &readme[end..]))
}
