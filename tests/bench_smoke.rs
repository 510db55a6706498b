//! Smoke test of `fixedgl-report --bench` (the benchmark itself is not a test): every part
//! runs once on tiny inputs and writes its tables. Needs Mesa's OSMesa and a C compiler,
//! as the differential tests do.

mod common;

use common::lib_dir;
use std::process::Command;

#[test]
fn every_bench_part_runs_on_tiny_inputs() {
    let out = common::profile_dir()
        .parent()
        .expect("target dir")
        .join("bench-smoke");
    let _ = std::fs::remove_dir_all(&out);
    let publish = out.join("published");
    let output = Command::new(env!("CARGO_BIN_EXE_fixedgl-report"))
        .arg("--bench")
        .arg("--out")
        .arg(&out)
        .arg("--lib")
        .arg(lib_dir())
        .arg("--publish")
        .arg(&publish)
        .args([
            "--scenes",
            "prim_points_flat",
            "--features",
            "fog",
            "--triangles",
            "1000",
            "--sizes",
            "64",
            "--count",
            "1000",
            "--frames",
            "1",
            "--rounds",
            "2",
            "--no-callgrind",
        ])
        .output()
        .expect("run fixedgl-report --bench");
    let text = format!(
        "{}\n{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(output.status.success(), "{text}");
    let md = std::fs::read_to_string(publish.join("bench.md")).expect("bench.md published");
    let row = md
        .lines()
        .find(|l| l.contains("| prim_points_flat |"))
        .unwrap_or_else(|| panic!("corpus row missing:\n{md}"));
    // frames, three ms columns, a ratio and the byte check (an unlit scene: identical)
    let cells: Vec<&str> = row.split('|').map(str::trim).collect();
    assert_eq!(cells[4], "1", "{row}");
    for c in &cells[5..9] {
        assert!(c.parse::<f64>().is_ok_and(|v| v > 0.0), "{row}");
    }
    assert_eq!(cells[10], "yes", "{row}");
    assert!(md.contains("Geometric mean of the ratios: **"), "{md}");
    assert!(md.contains("| fastest frame |"), "{md}");
    assert!(md.contains("| glNormal3f (normal+vertex loop"), "{md}");
    assert!(md.contains("| 64x64 |"), "resolution curve row:\n{md}");
    let fog = md
        .lines()
        .find(|l| l.starts_with("| fog |"))
        .unwrap_or_else(|| panic!("leave-out row missing:\n{md}"));
    assert!(
        fog.contains("| yes |"),
        "never and off give the same image: {fog}"
    );
    for f in [
        "bench.tsv",
        "bench_scaling.tsv",
        "bench_scaling.png",
        "bench_leaveout.tsv",
    ] {
        assert!(publish.join(f).is_file(), "{f} published");
    }
    let tsv = std::fs::read_to_string(publish.join("bench.tsv")).unwrap();
    assert_eq!(tsv.lines().count(), 2, "{tsv}");
}
