//! The vector span loop (AVX2, on by default where the host has it, with the AVX-512
//! registers where it has those), the same loop held to AVX2 (`FIXEDGL_SIMD=avx2`) and the
//! scalar loop (`FIXEDGL_SIMD=0`) give byte-identical images: a few scenes of c_tests/scenes/
//! are built against libfixedgl.so and rendered all three ways. Needs a C compiler.

mod common;

use common::lib_dir;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Scenes covering Z16 and Z24, every depth function, colour masks, flat and smooth shading,
/// separate specular, polygon offset, large and tiny triangles, and the fragment-op loop
/// (fog, blending, stencil, logic ops).
const SCENES: &[&str] = &[
    "fill_heavy_512",
    "mesh_jitter_smooth_512",
    "light_sphere_64x32_512",
    "light_separate_specular",
    "depth_funcs",
    "depth_mask_range",
    "color_mask",
    "frag_polygon_offset",
    "cull_modes",
    "frag_lit_fog_blend",
    "frag_fog_modes",
    "frag_stencil",
    "frag_blend_funcs",
    "frag_logic_op",
];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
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

/// Render with `FIXEDGL_SIMD` set to `simd` (unset for `None`).
fn render(exe: &Path, simd: Option<&str>, out: &Path) -> Vec<u8> {
    let mut cmd = Command::new(exe);
    cmd.args(["--frames", "1", "--out"]).arg(out);
    match simd {
        None => cmd.env_remove("FIXEDGL_SIMD"),
        Some(setting) => cmd.env("FIXEDGL_SIMD", setting),
    };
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
fn scenes_are_identical_with_and_without_the_vector_loop() {
    let dir = std::env::temp_dir().join(format!("fixedgl-simd-identity-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("create a temporary directory");
    for scene in SCENES {
        let exe = dir.join(scene);
        build(scene, &exe);
        let vector = render(&exe, None, &dir.join(format!("{scene}.simd.pam")));
        let avx2 = render(&exe, Some("avx2"), &dir.join(format!("{scene}.avx2.pam")));
        let scalar = render(&exe, Some("0"), &dir.join(format!("{scene}.scalar.pam")));
        assert!(!vector.is_empty());
        assert!(
            vector == scalar,
            "{scene}: the vector and scalar loops differ"
        );
        assert!(
            avx2 == scalar,
            "{scene}: the AVX2-only vector loop and the scalar loop differ"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
