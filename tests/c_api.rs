//! Builds the C API tests in `c_tests/api/` against Mesa's headers (they must compile
//! cleanly there too) and against ours linked with libfixedgl.so, then runs them.

mod common;

use common::lib_dir;
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn compile(source: &Path, output: &Path, ours: bool) -> Result<(), String> {
    let mut command = Command::new("cc");
    command.args(["-std=c99", "-O1", "-g", "-Wall", "-Wextra", "-Werror"]);
    if ours {
        let lib = lib_dir();
        command.arg("-I").arg(root().join("include"));
        command.arg(source).arg("-o").arg(output);
        command
            .arg("-L")
            .arg(&lib)
            .arg("-lfixedgl")
            .arg(format!("-Wl,-rpath,{}", lib.display()));
    } else {
        command.arg("-fsyntax-only").arg(source);
    }
    // extreme_input.c runs a second thread.
    command.arg("-lm").arg("-lpthread");
    let result = command
        .output()
        .map_err(|e| format!("cannot run cc: {e}"))?;
    if result.status.success() {
        Ok(())
    } else {
        Err(String::from_utf8_lossy(&result.stderr).into_owned())
    }
}

fn api_tests() -> Vec<PathBuf> {
    let mut tests: Vec<PathBuf> = std::fs::read_dir(root().join("c_tests/api"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "c"))
        .collect();
    tests.sort();
    assert!(!tests.is_empty());
    tests
}

#[test]
fn c_api_tests_pass_on_fixedgl() {
    assert!(
        Path::new("/usr/include/GL/osmesa.h").exists(),
        "Mesa's headers are needed: apt-get install -y libosmesa6-dev mesa-common-dev"
    );
    let build = root().join("target/c_api");
    std::fs::create_dir_all(&build).unwrap();
    let mut failures = Vec::new();
    for source in api_tests() {
        let name = source.file_stem().unwrap().to_string_lossy().into_owned();
        if let Err(e) = compile(&source, &build.join(&name), false) {
            failures.push(format!(
                "{name}: does not compile against Mesa's headers:\n{e}"
            ));
            continue;
        }
        let binary = build.join(format!("{name}.fixedgl"));
        if let Err(e) = compile(&source, &binary, true) {
            failures.push(format!("{name}: does not compile against ours:\n{e}"));
            continue;
        }
        let output = Command::new(&binary).output().unwrap();
        let stdout = String::from_utf8_lossy(&output.stdout);
        let stderr = String::from_utf8_lossy(&output.stderr);
        println!("{name}: {}", stdout.trim());
        if !output.status.success() {
            failures.push(format!(
                "{name}: failed ({})\n{stdout}{stderr}",
                output.status
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
