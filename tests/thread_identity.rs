//! Deferred tiled rasterization gives the same bytes on any number of threads, with and
//! without the vector span loop: every scene of c_tests/scenes/ is built against
//! libfixedgl.so and rendered with FIXEDGL_THREADS = 1, 2, 3, 4 and FIXEDGL_SIMD = 0, 1, every
//! flush forced onto the workers (FIXEDGL_PARALLEL_MIN_WORK=0), and with the draw thread
//! (FIXEDGL_DRAW_THREAD=1 to 5 on two threads, 1 on three). Needs a C compiler.

mod common;

use common::lib_dir;
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn scenes() -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(root().join("c_tests/scenes"))
        .expect("list c_tests/scenes")
        .filter_map(|entry| {
            let path = entry.ok()?.path();
            (path.extension()? == "c").then(|| path.file_stem()?.to_str().map(str::to_string))?
        })
        .collect();
    names.sort();
    names
}

fn build(scene: &str, out: &Path) {
    let lib = lib_dir();
    let cc = std::env::var("CC")
        .ok()
        .filter(|s| !s.trim().is_empty())
        .unwrap_or_else(|| "cc".to_string());
    let status = Command::new(cc)
        .args(["-std=c99", "-O2"])
        .arg("-I")
        .arg(root().join("include"))
        .arg(root().join("c_tests/scenes").join(format!("{scene}.c")))
        .arg("-o")
        .arg(out)
        .arg(format!("-L{}", lib.display()))
        .arg("-lfixedgl")
        .arg(format!("-Wl,-rpath,{}", lib.display()))
        .arg("-lm")
        .status()
        .expect("run the C compiler");
    assert!(status.success(), "{scene} does not build");
}

fn render(exe: &Path, threads: usize, simd: bool, out: &Path) -> Vec<u8> {
    render_with(exe, threads, simd, "0", out)
}

/// [`render`] with `FIXEDGL_DRAW_THREAD=draw_thread`.
fn render_with(exe: &Path, threads: usize, simd: bool, draw_thread: &str, out: &Path) -> Vec<u8> {
    let mut cmd = Command::new(exe);
    cmd.args(["--frames", "2", "--out"]).arg(out);
    cmd.env("FIXEDGL_DRAW_THREAD", draw_thread);
    cmd.env("FIXEDGL_THREADS", threads.to_string());
    cmd.env("FIXEDGL_PARALLEL_MIN_WORK", "0");
    cmd.env("FIXEDGL_SIMD", if simd { "1" } else { "0" });
    let output = cmd.output().expect("run the scene");
    assert!(
        output.status.success(),
        "{} failed: {}",
        exe.display(),
        String::from_utf8_lossy(&output.stderr)
    );
    std::fs::read(out).expect("read the image")
}

#[test]
fn every_scene_is_identical_on_any_thread_count_with_and_without_simd() {
    let dir = std::env::temp_dir().join(format!("fixedgl-thread-identity-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("create a temporary directory");
    let names = scenes();
    assert!(names.len() >= 80, "found {} scenes", names.len());
    for scene in &names {
        let exe = dir.join(scene);
        build(scene, &exe);
        let image = dir.join(format!("{scene}.pam"));
        let reference = render(&exe, 1, true, &image);
        assert!(reference.len() > 64, "{scene}: no image");
        for simd in [true, false] {
            for threads in [1, 2, 3, 4] {
                if threads == 1 && simd {
                    continue;
                }
                let got = render(&exe, threads, simd, &image);
                assert!(
                    got == reference,
                    "{scene}: FIXEDGL_THREADS={threads} FIXEDGL_SIMD={} differs",
                    u8::from(simd)
                );
            }
            // The draw thread (which also helps every flush): every batch handed over
            // (assembled there, or here, or with its primitives left to the flush, or held
            // back and drawn in bands by both threads), and as it starts by itself, on two
            // threads and, beside a flush's spawned worker, on three.
            for (mode, threads) in [("2", 2), ("3", 2), ("4", 2), ("5", 2), ("1", 2), ("1", 3)] {
                let got = render_with(&exe, threads, simd, mode, &image);
                assert!(
                    got == reference,
                    "{scene}: FIXEDGL_DRAW_THREAD={mode} FIXEDGL_THREADS={threads} \
                     FIXEDGL_SIMD={} differs",
                    u8::from(simd)
                );
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
