//! Differential tests: every scene in c_tests/scenes/ rendered by fixedgl must match Mesa
//! llvmpipe within its budget (see src/bin/fixedgl-report). Needs Mesa's OSMesa
//! (`apt-get install -y libosmesa6-dev mesa-common-dev`) and a C compiler; a missing
//! OSMesa is a failure, never a skip.

mod common;

use common::lib_dir;
use std::path::{Path, PathBuf};
use std::process::Command;

/// target/<profile>, where cargo puts both the report binary and libfixedgl.so.
fn profile_dir() -> PathBuf {
    let exe = PathBuf::from(env!("CARGO_BIN_EXE_fixedgl-report"));
    exe.parent()
        .expect("binary has a parent directory")
        .to_path_buf()
}

/// A fresh output directory under target/.
fn out_dir(name: &str) -> PathBuf {
    let dir = profile_dir()
        .parent()
        .expect("target dir")
        .join("differential")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create output dir");
    dir
}

fn run_report(args: &[&str], out: &Path) -> (bool, String) {
    let lib = lib_dir();
    let output = Command::new(env!("CARGO_BIN_EXE_fixedgl-report"))
        .arg("--out")
        .arg(out)
        .arg("--lib")
        .arg(&lib)
        .args(args)
        .output()
        .expect("run fixedgl-report");
    let text = format!(
        "status: {}\n--- stdout ---\n{}\n--- stderr ---\n{}",
        output.status,
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    println!("{text}");
    (output.status.success(), text)
}

#[test]
fn all_scenes_within_budget() {
    let out = out_dir("check");
    let (ok, text) = run_report(&["--check", "--frames", "1"], &out);
    assert!(
        ok,
        "fixedgl-report --check failed; report in {}\n{text}",
        out.display()
    );
}

#[test]
fn report_files_for_two_scenes() {
    let out = out_dir("two");
    let (_ok, text) = run_report(
        &[
            "--frames",
            "2",
            "--scenes",
            "prim_triangles_smooth,depth_funcs",
        ],
        &out,
    );
    for f in ["report.tsv", "report.md", "error_vs_time.png", "images"] {
        assert!(
            out.join(f).exists(),
            "{} missing\n{text}",
            out.join(f).display()
        );
    }
    for f in ["depth_funcs.osmesa.png", "prim_triangles_smooth.osmesa.png"] {
        assert!(
            out.join("images").join(f).exists(),
            "images/{f} missing\n{text}"
        );
    }
    let tsv = std::fs::read_to_string(out.join("report.tsv")).expect("read report.tsv");
    let mut lines = tsv.lines();
    let header: Vec<&str> = lines.next().expect("header").split('\t').collect();
    for col in [
        "scene",
        "fixedgl_ms",
        "osmesa_ms",
        "time_ratio",
        "max_diff",
        "mean_diff",
        "identical_pct",
        "gt1_pct",
        "psnr_db",
    ] {
        assert!(
            header.contains(&col),
            "column {col} missing from {header:?}"
        );
    }
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split('\t').collect()).collect();
    assert_eq!(rows.len(), 2, "expected 2 data rows:\n{tsv}");
    let col = |name: &str| header.iter().position(|c| *c == name).unwrap();
    let status = col("status");
    for row in &rows {
        assert_eq!(row.len(), header.len(), "row width: {row:?}");
        // Mesa's own timing must always be there.
        let osmesa: f64 = row[col("osmesa_ms")]
            .parse()
            .expect("osmesa_ms is a number");
        assert!(osmesa > 0.0, "osmesa_ms {osmesa}");
        for (i, name) in header.iter().enumerate() {
            let numeric = name.ends_with("_ms")
                || name.ends_with("_diff")
                || name.ends_with("_pct")
                || name.ends_with("_db")
                || *name == "time_ratio"
                || *name == "index"
                || *name == "width"
                || *name == "height";
            if !numeric {
                continue;
            }
            let v = row[i];
            // "NA" only where a run failed, and then the status says so.
            if v == "NA" {
                assert_ne!(row[status], "ok", "{name} is NA in an ok row: {row:?}");
                continue;
            }
            let x: f64 = v
                .parse()
                .unwrap_or_else(|_| panic!("{name} = '{v}' is not a number"));
            assert!(!x.is_nan(), "{name} is NaN");
        }
        // The numbers must be what the written images give.
        let scene = row[col("scene")];
        let reference = out.join("images").join(format!("{scene}.osmesa.png"));
        for (image, prefix) in [("fixedgl", ""), ("softpipe", "softpipe_")] {
            let other = out.join("images").join(format!("{scene}.{image}.png"));
            let (max_diff, identical_pct, gt1_pct) = image_metrics(&reference, &other);
            let reported =
                |name: &str| -> f64 { row[col(&format!("{prefix}{name}"))].parse().unwrap() };
            assert_eq!(
                reported("max_diff"),
                max_diff as f64,
                "{scene} {image} max_diff"
            );
            assert!(
                (reported("identical_pct") - identical_pct).abs() < 1e-3,
                "{scene} {image} identical_pct"
            );
            assert!(
                (reported("gt1_pct") - gt1_pct).abs() < 1e-3,
                "{scene} {image} gt1_pct"
            );
        }
    }
}

/// Max channel difference, % identical pixels and % pixels off by more than 1, recomputed
/// from two PNGs written by the report.
fn image_metrics(a: &Path, b: &Path) -> (u8, f64, f64) {
    let a = image::open(a)
        .unwrap_or_else(|e| panic!("{}: {e}", a.display()))
        .to_rgba8();
    let b = image::open(b)
        .unwrap_or_else(|e| panic!("{}: {e}", b.display()))
        .to_rgba8();
    assert_eq!(a.dimensions(), b.dimensions());
    let (mut max_diff, mut identical, mut gt1) = (0u8, 0usize, 0usize);
    for (p, q) in a.pixels().zip(b.pixels()) {
        let d =
            p.0.iter()
                .zip(q.0.iter())
                .map(|(x, y)| x.abs_diff(*y))
                .max()
                .unwrap();
        max_diff = max_diff.max(d);
        identical += usize::from(d == 0);
        gt1 += usize::from(d > 1);
    }
    let n = (a.width() * a.height()) as f64;
    (
        max_diff,
        100.0 * identical as f64 / n,
        100.0 * gt1 as f64 / n,
    )
}
