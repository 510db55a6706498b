//! The committed C headers are what build.rs generates from the sources, their enum values
//! are Mesa's, and their prototypes agree with Mesa's `GL/gl.h` (mesa-common-dev).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn generated(name: &str) -> String {
    std::fs::read_to_string(Path::new(env!("OUT_DIR")).join(name))
        .expect("build.rs writes the headers")
}

fn committed(name: &str) -> String {
    std::fs::read_to_string(root().join("include/GL").join(name)).unwrap_or_default()
}

/// Mesa's own header, which the tests need (never skipped: a missing one fails).
fn mesa_header(name: &str) -> String {
    let path = Path::new("/usr/include/GL").join(name);
    std::fs::read_to_string(&path).unwrap_or_else(|_| {
        panic!(
            "{} is missing: install it with `apt-get install -y mesa-common-dev libosmesa6-dev`",
            path.display()
        )
    })
}

/// `#define NAME VALUE` lines with a numeric value.
fn defines(text: &str) -> BTreeMap<String, u64> {
    let mut map = BTreeMap::new();
    for line in text.lines() {
        let mut words = line.split_whitespace();
        if words.next() != Some("#define") {
            continue;
        }
        let (Some(name), Some(value), None) = (words.next(), words.next(), words.next()) else {
            continue;
        };
        let number = if let Some(hex) = value
            .strip_prefix("0x")
            .or_else(|| value.strip_prefix("0X"))
        {
            u64::from_str_radix(hex, 16).ok()
        } else {
            value.parse().ok()
        };
        if let Some(number) = number {
            map.insert(name.to_string(), number);
        }
    }
    map
}

#[test]
fn committed_headers_are_current() {
    for name in ["gl.h", "osmesa.h"] {
        assert!(
            generated(name) == committed(name),
            "include/GL/{name} differs from what build.rs generates: run `make headers` and commit"
        );
    }
}

#[test]
fn gl_enum_values_match_mesa() {
    let ours = defines(&committed("gl.h"));
    let mut mesa = defines(&mesa_header("gl.h"));
    mesa.extend(defines(&mesa_header("glext.h")));
    let mut checked = 0;
    for (name, value) in &ours {
        if !name.starts_with("GL_") || name.starts_with("GL_VERSION_") {
            continue;
        }
        // Our own extension enums are not in Mesa's header.
        if name.starts_with("GL_FIXEDGL_") {
            continue;
        }
        let mesa_value = mesa
            .get(name)
            .unwrap_or_else(|| panic!("{name} is not in Mesa's GL headers"));
        assert_eq!(
            value, mesa_value,
            "{name}: ours 0x{value:X}, Mesa's 0x{mesa_value:X}"
        );
        checked += 1;
    }
    assert!(checked > 800, "only {checked} enums checked");
}

#[test]
fn osmesa_constants_match_mesa() {
    let ours = defines(&committed("osmesa.h"));
    let mesa = defines(&mesa_header("osmesa.h"));
    for (name, value) in &mesa {
        if name.starts_with("OSMESA_") && name != "OSMESA_H" {
            assert_eq!(ours.get(name), Some(value), "{name}");
        }
    }
}

/// The prototypes of our headers, compiled after Mesa's headers in one translation unit:
/// any declaration that conflicts with Mesa's is a compile error.
#[test]
fn prototypes_agree_with_mesa() {
    let mut unit =
        String::from("#include <GL/gl.h>\n#include <GL/glext.h>\n#include <GL/osmesa.h>\n");
    let mut count = 0;
    for name in ["gl.h", "osmesa.h"] {
        let text = committed(name);
        for statement in strip_comments_and_directives(&text).split(';') {
            let statement = statement.split_whitespace().collect::<Vec<_>>().join(" ");
            let is_prototype = statement.ends_with(')')
                && !statement.starts_with("typedef")
                && !statement.contains('{')
                && !statement.contains('}');
            if is_prototype {
                unit.push_str(&statement);
                unit.push_str(";\n");
                count += 1;
            }
        }
    }
    assert!(count > 100, "only {count} prototypes found");
    let dir = root().join("target/header-check");
    std::fs::create_dir_all(&dir).unwrap();
    let source = dir.join("prototypes.c");
    std::fs::write(&source, unit).unwrap();
    let output = Command::new("cc")
        // `m[16]` against `*m` is the same type; only the spelling differs.
        .args([
            "-std=c99",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-Wno-array-parameter",
            "-fsyntax-only",
        ])
        .arg(&source)
        .output()
        .expect("a C compiler (cc) is needed");
    assert!(
        output.status.success(),
        "prototypes conflict with Mesa's:\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
}

/// Header text without comments, preprocessor lines and `extern "C"` braces.
fn strip_comments_and_directives(text: &str) -> String {
    let mut without_comments = String::new();
    let mut rest = text;
    while let Some(start) = rest.find("/*") {
        without_comments.push_str(&rest[..start]);
        rest = rest[start..]
            .find("*/")
            .map_or("", |end| &rest[start + end + 2..]);
    }
    without_comments.push_str(rest);
    without_comments
        .lines()
        .map(str::trim)
        .filter(|l| !l.starts_with('#') && !l.starts_with("extern \"C\"") && !l.starts_with('}'))
        .collect::<Vec<_>>()
        .join(" ")
}

#[test]
fn our_extension_enums_collide_with_no_mesa_enum() {
    let ours = defines(&committed("gl.h"));
    let mut mesa = defines(&mesa_header("gl.h"));
    mesa.extend(defines(&mesa_header("glext.h")));
    let mesa_values: BTreeMap<u64, &String> = mesa
        .iter()
        .filter(|(name, _)| name.starts_with("GL_") && !name.starts_with("GL_VERSION_"))
        .map(|(name, value)| (*value, name))
        .collect();
    let mut checked = 0;
    for (name, value) in ours
        .iter()
        .filter(|(name, _)| name.starts_with("GL_FIXEDGL_"))
    {
        assert!(
            !mesa_values.contains_key(value),
            "{name} = 0x{value:X} is also Mesa's {}",
            mesa_values[value]
        );
        checked += 1;
    }
    assert_eq!(checked, 8, "the GL_FIXEDGL_torrance_sparrow enums");
}
