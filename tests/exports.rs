//! `nm -D --defined-only` on libfixedgl.so lists every entry point the headers declare and
//! every one the foundation and lighting issues name.

mod common;

use std::collections::BTreeSet;
use std::path::PathBuf;
use std::process::Command;

fn exported() -> BTreeSet<String> {
    let lib = common::lib_dir().join("libfixedgl.so");
    let output = Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(&lib)
        .output()
        .expect("nm (binutils) is needed");
    assert!(output.status.success(), "nm failed on {}", lib.display());
    String::from_utf8_lossy(&output.stdout)
        .lines()
        .filter_map(|line| {
            let mut words = line.split_whitespace();
            let (_, kind, name) = (words.next()?, words.next()?, words.next()?);
            (kind == "T").then(|| name.to_string())
        })
        .collect()
}

/// Names declared in our headers.
fn declared() -> BTreeSet<String> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut names = BTreeSet::new();
    for header in ["gl.h", "osmesa.h"] {
        let text = std::fs::read_to_string(root.join("include/GL").join(header)).unwrap();
        for prototype in prototypes(&text) {
            let before_paren = prototype.split('(').next().unwrap();
            if let Some(name) = before_paren.split_whitespace().last() {
                names.insert(name.trim_start_matches('*').to_string());
            }
        }
    }
    names
}

/// The function declarations of a header, each joined onto one line.
fn prototypes(text: &str) -> Vec<String> {
    strip_comments_and_directives(text)
        .split(';')
        .map(|s| s.split_whitespace().collect::<Vec<_>>().join(" "))
        .filter(|s| {
            s.ends_with(')') && !s.starts_with("typedef") && !s.contains('{') && !s.contains('}')
        })
        .collect()
}

/// Expand "glVertex{2,3,4}{s,i,f,d}[v]"-style patterns.
fn expand(pattern: &str) -> Vec<String> {
    if let Some(start) = pattern.find(['{', '[']) {
        let (open, close) = if pattern.as_bytes()[start] == b'{' {
            ('{', '}')
        } else {
            ('[', ']')
        };
        let end = start + pattern[start..].find(close).unwrap();
        let (head, inner, tail) = (
            &pattern[..start],
            &pattern[start + 1..end],
            &pattern[end + 1..],
        );
        let mut options: Vec<&str> = inner.split(',').collect();
        if open == '[' {
            options.insert(0, "");
        }
        options
            .iter()
            .flat_map(|o| expand(&format!("{head}{o}{tail}")))
            .collect()
    } else {
        vec![pattern.to_string()]
    }
}

#[test]
fn every_declared_function_is_exported() {
    let exported = exported();
    let missing: Vec<_> = declared()
        .into_iter()
        .filter(|n| !exported.contains(n))
        .collect();
    assert!(missing.is_empty(), "declared but not exported: {missing:?}");
}

#[test]
fn every_named_entry_point_is_exported() {
    let required = [
        "OSMesaCreateContext",
        "OSMesaCreateContextExt",
        "OSMesaCreateContextAttribs",
        "OSMesaDestroyContext",
        "OSMesaMakeCurrent",
        "OSMesaGetCurrentContext",
        "OSMesaPixelStore",
        "OSMesaGetIntegerv",
        "OSMesaGetDepthBuffer",
        "OSMesaGetColorBuffer",
        "OSMesaGetProcAddress",
        "OSMesaColorClamp",
        "OSMesaPostprocess",
        "gl{Enable,Disable,IsEnabled,GetError,GetString,Hint,Flush,Finish,PixelStorei}",
        "glGet{Boolean,Integer,Float,Double}v",
        "gl{Viewport,DepthRange,ClearColor,ClearDepth,Clear,ColorMask,DepthMask,DepthFunc,Scissor,ReadPixels}",
        "gl{MatrixMode,LoadIdentity,PushMatrix,PopMatrix,Frustum,Ortho}",
        "gl{Load,Mult}Matrix{f,d}",
        "gl{Load,Mult}TransposeMatrix{f,d}",
        "gl{Translate,Rotate,Scale}{f,d}",
        "gl{Begin,End}",
        "glVertex{2,3,4}{s,i,f,d}[v]",
        "glColor{3,4}{b,s,i,f,d,ub,us,ui}[v]",
        "glNormal3{b,s,i,f,d}[v]",
        "glRect{s,i,f,d}[v]",
        "gl{FrontFace,CullFace,PolygonMode,ShadeModel,LineWidth,PointSize}",
        "glLight{f,i}[v]",
        "glGetLight{f,i}v",
        "glLightModel{f,i}[v]",
        "glMaterial{f,i}[v]",
        "glGetMaterial{f,i}v",
        "glColorMaterial",
    ];
    let exported = exported();
    let mut missing = Vec::new();
    let mut count = 0;
    for pattern in required {
        for name in expand(pattern) {
            count += 1;
            if !exported.contains(&name) {
                missing.push(name);
            }
        }
    }
    assert!(missing.is_empty(), "not exported: {missing:?}");
    assert!(count > 150, "only {count} names checked");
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
