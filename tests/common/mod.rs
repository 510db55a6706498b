//! Helpers shared by the integration tests.
#![allow(dead_code)] // each test crate uses a different subset

use std::path::{Path, PathBuf};

/// target/<profile> of this test build (test executables live in target/<profile>/deps/).
pub fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("test executable path");
    exe.parent()
        .and_then(Path::parent)
        .expect("target/<profile>/deps/<test>")
        .to_path_buf()
}

/// The directory holding the libfixedgl.so cargo built for this profile.
///
/// `cargo build` copies the cdylib to target/<profile>/, but a plain `cargo test` only
/// leaves it in target/<profile>/deps/; take whichever of the two is newer.
pub fn lib_dir() -> PathBuf {
    let top = profile_dir();
    let deps = top.join("deps");
    let mtime = |d: &Path| {
        std::fs::metadata(d.join("libfixedgl.so"))
            .and_then(|m| m.modified())
            .ok()
    };
    match (mtime(&top), mtime(&deps)) {
        (Some(a), Some(b)) if b > a => deps,
        (Some(_), _) => top,
        (None, Some(_)) => deps,
        (None, None) => panic!(
            "libfixedgl.so is in neither {} nor {}: cargo should build the cdylib",
            top.display(),
            deps.display()
        ),
    }
}
