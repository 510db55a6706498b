//! Drop-in programs, each compared with Mesa's OSMesa (at most 0.05 % of pixels with a channel
//! off by more than 1): a C program built with `pkg-config --cflags --libs osmesa` against a
//! `make install` prefix, GLU programs run through LD_PRELOAD (with proof from
//! `LD_DEBUG=bindings` that every gl* symbol bound to us), and a PyOpenGL program on the
//! installed `lib/`. Also: the README's stub lists against `src/ffi/stubs.rs` and against what
//! the library prints, and the stubs' prototypes against Mesa's with GL_GLEXT_PROTOTYPES.

mod common;

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const BUDGET_GT1_PCT: f64 = 0.05;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn work_dir(name: &str) -> PathBuf {
    let dir = common::profile_dir().join("programs").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn our_lib() -> PathBuf {
    common::lib_dir().join("libfixedgl.so")
}

fn run(command: &mut Command) -> Output {
    let output = command
        .output()
        .unwrap_or_else(|e| panic!("cannot run {command:?}: {e}"));
    assert!(
        output.status.success(),
        "{command:?} failed ({}):\n{}\n{}",
        output.status,
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    output
}

/// `make install PREFIX=prefix` of the library this test build made (no cargo run inside).
fn install(prefix: &Path) {
    run(Command::new("make")
        .arg("-C")
        .arg(root())
        .arg("install")
        .arg(format!("PREFIX={}", prefix.display()))
        .arg(format!("LIBFILE={}", our_lib().display()))
        .arg("CARGO=true"));
    let lib = prefix.join("lib");
    for name in [
        "libfixedgl.so.0.1.0",
        "libfixedgl.so",
        "libOSMesa.so.8",
        "libOSMesa.so",
        "pkgconfig/fixedgl.pc",
        "pkgconfig/osmesa.pc",
    ] {
        assert!(lib.join(name).exists(), "make install left no lib/{name}");
    }
    for name in ["gl.h", "osmesa.h"] {
        assert!(prefix.join("include/GL").join(name).exists());
    }
}

/// The `renderer` line of a scene.h-protocol program, after checking its `gl_error` is 0.
fn renderer(output: &Output) -> String {
    let stdout = String::from_utf8_lossy(&output.stdout);
    let value = |key: &str| {
        stdout
            .lines()
            .find_map(|l| l.strip_prefix(key).map(str::to_string))
            .unwrap_or_else(|| panic!("no `{key}` line in:\n{stdout}"))
    };
    assert_eq!(value("gl_error "), "0x0000", "GL error:\n{stdout}");
    value("renderer ")
}

/// RGBA bytes of a PAM file as scene.h writes it.
fn read_pam(path: &Path) -> (usize, usize, Vec<u8>) {
    let data = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let end = data
        .windows(7)
        .position(|w| w == b"ENDHDR\n")
        .expect("PAM header");
    let header = String::from_utf8_lossy(&data[..end]);
    let field = |key: &str| -> usize {
        header
            .lines()
            .find_map(|l| l.strip_prefix(key))
            .and_then(|v| v.trim().parse().ok())
            .unwrap_or_else(|| panic!("PAM {key} in {}", path.display()))
    };
    let (w, h) = (field("WIDTH "), field("HEIGHT "));
    let pixels = data[end + 7..].to_vec();
    assert_eq!(pixels.len(), w * h * 4, "{}", path.display());
    (w, h, pixels)
}

/// Percentage of pixels with some channel off by more than 1.
fn gt1_pct(ours: &Path, mesa: &Path) -> f64 {
    let (w, h, a) = read_pam(ours);
    let (w2, h2, b) = read_pam(mesa);
    assert_eq!((w, h), (w2, h2), "image sizes differ");
    let off = a
        .chunks(4)
        .zip(b.chunks(4))
        .filter(|(p, q)| p.iter().zip(q.iter()).any(|(x, y)| x.abs_diff(*y) > 1))
        .count();
    let distinct: BTreeSet<&[u8]> = b.chunks(4).collect();
    assert!(
        distinct.len() > 50,
        "Mesa's image is nearly flat: a blank scene?"
    );
    100.0 * off as f64 / (w * h) as f64
}

fn compare(name: &str, ours: &Path, mesa: &Path) {
    let pct = gt1_pct(ours, mesa);
    println!("{name}: gt1 {pct:.4} %");
    assert!(
        pct <= BUDGET_GT1_PCT,
        "{name}: {pct:.4} % of pixels off by more than 1 (budget {BUDGET_GT1_PCT} %)"
    );
}

fn pkg_config(path: Option<&Path>) -> Vec<String> {
    let mut command = Command::new("pkg-config");
    command.args(["--cflags", "--libs", "osmesa"]);
    command.env_remove("PKG_CONFIG_PATH");
    if let Some(path) = path {
        command.env("PKG_CONFIG_PATH", path);
    }
    let output = run(&mut command);
    String::from_utf8_lossy(&output.stdout)
        .split_whitespace()
        .map(str::to_string)
        .collect()
}

fn cc(source: &Path, output: &Path, flags: &[String]) {
    run(Command::new("cc")
        .args(["-std=c99", "-O1", "-Wall", "-Wextra", "-Werror"])
        .arg(source)
        .arg("-o")
        .arg(output)
        .args(flags)
        .arg("-lm"));
}

#[test]
fn pkg_config_program_matches_osmesa() {
    let dir = work_dir("pkg_config");
    let prefix = dir.join("prefix");
    install(&prefix);
    let pc = std::fs::read_to_string(prefix.join("lib/pkgconfig/osmesa.pc")).unwrap();
    assert!(pc.contains(&format!("prefix={}", prefix.display())), "{pc}");

    let source = root().join("c_tests/programs/pkgconfig_torus.c");
    let ours_flags = pkg_config(Some(&prefix.join("lib/pkgconfig")));
    assert!(
        ours_flags.contains(&format!("-I{}/include", prefix.display())),
        "{ours_flags:?}"
    );
    let (ours_bin, mesa_bin) = (dir.join("torus_ours"), dir.join("torus_mesa"));
    cc(&source, &ours_bin, &ours_flags);
    cc(&source, &mesa_bin, &pkg_config(None));

    let lib = prefix.join("lib");
    let (ours_pam, mesa_pam, dlopen_pam) = (
        dir.join("ours.pam"),
        dir.join("mesa.pam"),
        dir.join("mesa_bin_on_ours.pam"),
    );
    let ours = run(Command::new(&ours_bin)
        .arg("--out")
        .arg(&ours_pam)
        .env("LD_LIBRARY_PATH", &lib));
    assert!(renderer(&ours).starts_with("fixedgl"));
    let mesa = run(Command::new(&mesa_bin)
        .arg("--out")
        .arg(&mesa_pam)
        .env_remove("LD_LIBRARY_PATH"));
    assert!(renderer(&mesa).contains("llvmpipe"), "{}", renderer(&mesa));
    // The Mesa-built program asks for libOSMesa.so.8: the installed name must serve it.
    let swapped = run(Command::new(&mesa_bin)
        .arg("--out")
        .arg(&dlopen_pam)
        .env("LD_LIBRARY_PATH", &lib));
    assert!(renderer(&swapped).starts_with("fixedgl"));
    compare("pkgconfig_torus", &ours_pam, &mesa_pam);
    compare(
        "pkgconfig_torus (Mesa's binary on our libOSMesa.so.8)",
        &dlopen_pam,
        &mesa_pam,
    );
}

/// Symbols whose every binding must go to fixedgl: GL's (not GLU's) and OSMesa's.
fn is_gl_symbol(symbol: &str) -> bool {
    symbol.starts_with("OSMesa")
        || (symbol.starts_with("gl") && symbol[2..].starts_with(|c: char| c.is_ascii_uppercase()))
}

#[test]
fn glu_programs_match_osmesa_via_ld_preload() {
    let dir = work_dir("glu");
    let source = root().join("c_tests/programs/glu_quadrics.c");
    let bin = dir.join("glu_quadrics");
    cc(&source, &bin, &["-lOSMesa".into(), "-lGLU".into()]);
    let (ours_pam, mesa_pam) = (dir.join("ours.pam"), dir.join("mesa.pam"));
    let mesa = run(Command::new(&bin).arg("--out").arg(&mesa_pam));
    assert!(renderer(&mesa).contains("llvmpipe"));
    let ours = run(Command::new(&bin)
        .arg("--out")
        .arg(&ours_pam)
        .env("LD_PRELOAD", our_lib()));
    assert!(renderer(&ours).starts_with("fixedgl"));
    compare("glu_quadrics", &ours_pam, &mesa_pam);

    // LD_BIND_NOW binds every referenced symbol at start, called or not.
    let traced = run(Command::new(&bin)
        .env("LD_PRELOAD", our_lib())
        .env("LD_BIND_NOW", "1")
        .env("LD_DEBUG", "bindings"));
    let trace = String::from_utf8_lossy(&traced.stderr);
    let mut wrong = BTreeSet::new();
    let mut from_glu = 0;
    let mut from_program = 0;
    for line in trace.lines() {
        // "binding file FROM [0] to TO [0]: normal symbol `NAME'"
        let Some(rest) = line.split("binding file ").nth(1) else {
            continue;
        };
        let Some((from, rest)) = rest.split_once(" to ") else {
            continue;
        };
        let Some((to, symbol)) = rest.split_once(": normal symbol `") else {
            continue;
        };
        let symbol = symbol.split('\'').next().unwrap_or_default();
        if !is_gl_symbol(symbol) {
            continue;
        }
        if !to.contains("libfixedgl.so") {
            wrong.insert(format!("{symbol} from {from} to {to}"));
        } else if from.contains("libGLU") {
            from_glu += 1;
        } else if from.contains("glu_quadrics") {
            from_program += 1;
        }
    }
    assert!(
        wrong.is_empty(),
        "gl* symbols bound to another library:\n{}",
        wrong.into_iter().collect::<Vec<_>>().join("\n")
    );
    assert!(
        from_glu >= 10 && from_program >= 10,
        "too few bindings seen (libGLU {from_glu}, program {from_program}): is LD_DEBUG working?"
    );
}

/// A Python 3 with PyOpenGL (Debian's python3-opengl, which `make deps` installs).
fn python_with_pyopengl() -> PathBuf {
    for candidate in ["/usr/bin/python3", "python3"] {
        let ok = Command::new(candidate)
            .args(["-c", "import OpenGL"])
            .output()
            .is_ok_and(|o| o.status.success());
        if ok {
            return PathBuf::from(candidate);
        }
    }
    panic!("PyOpenGL is needed: `apt-get install -y python3-opengl` (make deps does it)");
}

#[test]
fn pyopengl_program_matches_osmesa() {
    let dir = work_dir("pyopengl");
    let prefix = dir.join("prefix");
    install(&prefix);
    let python = python_with_pyopengl();
    let script = root().join("c_tests/programs/pyopengl_lit.py");
    let (ours_pam, mesa_pam) = (dir.join("ours.pam"), dir.join("mesa.pam"));
    let ours = run(Command::new(&python)
        .arg(&script)
        .arg("--out")
        .arg(&ours_pam)
        .env("PYOPENGL_PLATFORM", "osmesa")
        .env("LD_LIBRARY_PATH", prefix.join("lib")));
    assert!(renderer(&ours).starts_with("fixedgl"));
    let mesa = run(Command::new(&python)
        .arg(&script)
        .arg("--out")
        .arg(&mesa_pam)
        .env("PYOPENGL_PLATFORM", "osmesa")
        .env_remove("LD_LIBRARY_PATH"));
    assert!(renderer(&mesa).contains("llvmpipe"));
    compare("pyopengl_lit", &ours_pam, &mesa_pam);
}

// ---- the stub lists ----------------------------------------------------------------------

/// The extern "C" functions of src/ffi/stubs.rs: (name, body).
fn stubs_source() -> Vec<(String, String)> {
    let text = std::fs::read_to_string(root().join("src/ffi/stubs.rs")).unwrap();
    let mut functions = Vec::new();
    for chunk in text.split("#[unsafe(no_mangle)]").skip(1) {
        let name = chunk
            .split("fn ")
            .nth(1)
            .and_then(|s| s.split('(').next())
            .expect("a function after no_mangle")
            .to_string();
        let body = chunk.split("\n}\n").next().unwrap_or_default().to_string();
        functions.push((name, body));
    }
    functions
}

/// The three lists of README.md's stub section: (stubs, implemented, attribute calls).
fn readme_lists() -> [BTreeSet<String>; 3] {
    let text = std::fs::read_to_string(root().join("README.md")).unwrap();
    let start = text
        .find("## Entry points that are stubs")
        .expect("README section `## Entry points that are stubs`");
    let section = &text[start..];
    let section = &section[..section[3..].find("\n## ").map_or(section.len(), |e| e + 3)];
    let mut lists: [BTreeSet<String>; 3] = Default::default();
    for (i, label) in ["- **Stubs**", "- **Implemented", "- **Attribute calls"]
        .iter()
        .enumerate()
    {
        let item = section
            .split("\n- ")
            .find(|item| {
                label
                    .strip_prefix("- ")
                    .is_some_and(|l| item.starts_with(l))
            })
            .unwrap_or_else(|| panic!("README stub section has no `{label}` item"));
        // Function names are backticked `glName` words ending the item after its prose.
        for word in item.split('`').skip(1).step_by(2) {
            if word.starts_with("gl") && word.chars().all(|c| c.is_ascii_alphanumeric()) {
                lists[i].insert(word.to_string());
            }
        }
    }
    lists
}

#[test]
fn readme_stub_lists_match_the_source() {
    let functions = stubs_source();
    let [stubs, implemented, attributes] = readme_lists();
    let mut pure_stubs = BTreeSet::new();
    for (name, body) in &functions {
        if body.contains("stub!(") {
            assert!(
                body.contains(&format!("stub!(\"{name}\")")),
                "{name} names another function in its stub! call"
            );
            pure_stubs.insert(name.clone());
        }
        // Every name a function prints is its own.
        for literal in body.split('"').skip(1).step_by(2) {
            if literal.starts_with("gl") {
                assert_eq!(literal, name, "{name} prints another function's name");
            }
        }
    }
    let all: BTreeSet<String> = functions.iter().map(|(n, _)| n.clone()).collect();
    assert_eq!(all.len(), functions.len(), "a function is defined twice");
    assert_eq!(
        stubs, pure_stubs,
        "README's stub list differs from src/ffi/stubs.rs"
    );
    let others: BTreeSet<String> = implemented.union(&attributes).cloned().collect();
    let expected: BTreeSet<String> = all.difference(&pure_stubs).cloned().collect();
    assert_eq!(
        others, expected,
        "README's implemented and attribute lists differ from src/ffi/stubs.rs"
    );
    assert!(implemented.is_disjoint(&attributes));
    assert!(stubs.len() > 150, "only {} stubs", stubs.len());
}

/// Our gl.h's function declarations, each on one line, without comments and directives.
fn header_prototypes() -> Vec<String> {
    let text = std::fs::read_to_string(root().join("include/GL/gl.h")).unwrap();
    let mut without_comments = String::new();
    let mut rest = text.as_str();
    while let Some(start) = rest.find("/*") {
        without_comments.push_str(&rest[..start]);
        rest = rest[start..]
            .find("*/")
            .map_or("", |end| &rest[start + end + 2..]);
    }
    without_comments.push_str(rest);
    let code: Vec<&str> = without_comments
        .lines()
        .map(str::trim)
        .filter(|l| !l.starts_with('#') && !l.starts_with("extern \"C\"") && !l.starts_with('}'))
        .collect();
    code.join(" ")
        .split(';')
        .map(|s| s.split_whitespace().collect::<Vec<_>>().join(" "))
        .filter(|s| s.ends_with(')') && !s.starts_with("typedef") && !s.contains('{'))
        .collect()
}

/// Our gl.h's prototypes: (name, parameter types).
fn prototypes() -> Vec<(String, Vec<String>)> {
    header_prototypes()
        .iter()
        .filter_map(|statement| {
            let (head, params) = statement.split_once('(')?;
            let name = head.rsplit([' ', '*']).next()?.to_string();
            let params = params.trim_end_matches(')');
            let types = if params == "void" {
                Vec::new()
            } else {
                params
                    .split(',')
                    .map(|p| {
                        let p = p.trim();
                        let cut = p.rfind([' ', '*']).expect("a named parameter");
                        p[..=cut].trim().to_string()
                    })
                    .collect()
            };
            Some((name, types))
        })
        .collect()
}

/// A call of `name` with zero (or a zeroed buffer) for every argument.
fn zero_call(name: &str, types: &[String]) -> String {
    let args: Vec<String> = types
        .iter()
        .map(|t| {
            if t.contains('*') {
                format!("({t})zeros")
            } else {
                format!("({t})0")
            }
        })
        .collect();
    format!("(void){name}({})", args.join(", "))
}

#[test]
fn library_prints_exactly_the_readme_stub_lines() {
    let [stubs, implemented, attributes] = readme_lists();
    let protos = prototypes();
    let find = |name: &str| {
        protos
            .iter()
            .find(|(n, _)| n == name)
            .unwrap_or_else(|| panic!("{name} is not declared in include/GL/gl.h"))
    };
    // Values we keep, for the calls whose zero argument is not one.
    let kept = |name: &str| -> Option<String> {
        Some(
            match name {
                "glDrawBuffer" | "glReadBuffer" => "glDrawBuffer(GL_FRONT)",
                "glRenderMode" => "(void)glRenderMode(GL_RENDER)",
                "glActiveTexture" | "glClientActiveTexture" => "glActiveTexture(GL_TEXTURE0)",
                "glEdgeFlag" => "glEdgeFlag(GL_TRUE)",
                "glEdgeFlagv" => "glEdgeFlagv(&yes)",
                _ => return None,
            }
            .replace("glDrawBuffer", name)
            .replace("glActiveTexture", name),
        )
    };
    // (name, call, expected line, expected error)
    let mut cases: Vec<(String, String, Option<&str>, &str)> = Vec::new();
    for name in &stubs {
        let (_, types) = find(name);
        let call = zero_call(name, types);
        // Twice: the line is printed once per process.
        cases.push((name.clone(), call.clone(), Some(STUB), "0x0502"));
        cases.push((name.clone(), call, None, "0x0502"));
    }
    for name in implemented.iter().chain(&attributes) {
        let (_, types) = find(name);
        let signed_secondary = name.starts_with("glSecondaryColor3")
            && ["b", "s", "i", "bv", "sv", "iv"]
                .iter()
                .any(|s| name.ends_with(&format!("3{s}")));
        let call = kept(name).unwrap_or_else(|| zero_call(name, types));
        if signed_secondary {
            cases.push((name.clone(), call.clone(), Some(IGNORED), "0x0000"));
            cases.push((name.clone(), call, None, "0x0000"));
        } else {
            cases.push((name.clone(), call, None, "0x0000"));
        }
    }
    // The values of the implemented and attribute calls that are not implemented.
    for (name, call, line, error) in [
        ("glDrawBuffer", "glDrawBuffer(GL_NONE)", STUB, "0x0502"),
        ("glReadBuffer", "glReadBuffer(GL_NONE)", STUB, "0x0502"),
        (
            "glRenderMode",
            "(void)glRenderMode(GL_SELECT)",
            STUB,
            "0x0502",
        ),
        (
            "glActiveTexture",
            "glActiveTexture(GL_TEXTURE1)",
            STUB,
            "0x0502",
        ),
        (
            "glClientActiveTexture",
            "glClientActiveTexture(GL_TEXTURE1)",
            STUB,
            "0x0502",
        ),
        ("glEdgeFlag", "glEdgeFlag(GL_FALSE)", IGNORED, "0x0000"),
        (
            "glSecondaryColor3f",
            "glSecondaryColor3f(1, 0, 0)",
            IGNORED,
            "0x0000",
        ),
        ("glFogCoordd", "glFogCoordd(2.0)", IGNORED, "0x0000"),
    ] {
        cases.push((name.into(), call.into(), Some(line), error));
        cases.push((name.into(), call.into(), None, error));
    }

    let mut program = String::from(
        "#include <GL/gl.h>\n#include <GL/osmesa.h>\n#include <stdio.h>\n\
         static double zeros[64];\nstatic GLboolean yes = GL_TRUE;\n\
         static unsigned char buffer[16 * 16 * 4];\n\
         int main(void) {\n\
         OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);\n\
         if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 16, 16)) return 1;\n\
         (void)yes;\n",
    );
    for (i, (_, call, _, _)) in cases.iter().enumerate() {
        program.push_str(&format!(
            "fprintf(stderr, \"case {i}\\n\"); {call}; \
             fprintf(stderr, \"error 0x%04x\\n\", glGetError());\n"
        ));
    }
    program.push_str("OSMesaDestroyContext(ctx);\nreturn 0;\n}\n");
    let dir = work_dir("stub_lines");
    let source = dir.join("calls.c");
    std::fs::write(&source, program).unwrap();
    let bin = dir.join("calls");
    run(Command::new("cc")
        .args(["-std=c99", "-w"])
        .arg(format!("-I{}", root().join("include").display()))
        .arg(&source)
        .arg("-o")
        .arg(&bin)
        .arg(format!("-L{}", common::lib_dir().display()))
        .arg("-lfixedgl")
        .arg(format!("-Wl,-rpath,{}", common::lib_dir().display())));
    let output = run(&mut Command::new(&bin));
    let stderr = String::from_utf8_lossy(&output.stderr);

    let mut lines = stderr.lines().peekable();
    let mut problems = Vec::new();
    for (i, (name, call, line, error)) in cases.iter().enumerate() {
        assert_eq!(lines.next(), Some(format!("case {i}").as_str()), "{stderr}");
        let mut printed = Vec::new();
        while lines.peek().is_some_and(|l| !l.starts_with("error ")) {
            printed.push(lines.next().unwrap().to_string());
        }
        let expected: Vec<String> = line
            .iter()
            .map(|rest| format!("fixedgl: {name} {rest}"))
            .collect();
        if printed != expected {
            problems.push(format!(
                "{call}: printed {printed:?}, expected {expected:?}"
            ));
        }
        let got = lines.next().unwrap_or_default();
        if got != format!("error {error}") {
            problems.push(format!("{call}: {got}, expected error {error}"));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

const STUB: &str = "is not implemented (GL_INVALID_OPERATION)";
const IGNORED: &str = "is not implemented for this value (ignored, no error)";

/// With GL_GLEXT_PROTOTYPES Mesa's headers declare GL 1.4/1.5 too, so a stub whose signature
/// differs from Mesa's fails to compile.
#[test]
fn stub_prototypes_agree_with_mesa_glext() {
    let functions: BTreeSet<String> = stubs_source().into_iter().map(|(n, _)| n).collect();
    let mut unit =
        String::from("#define GL_GLEXT_PROTOTYPES 1\n#include <GL/gl.h>\n#include <GL/glext.h>\n");
    let mut count = 0;
    for statement in header_prototypes() {
        let head = statement.split('(').next().unwrap_or_default();
        let name = head.rsplit([' ', '*']).next().unwrap_or_default();
        if functions.contains(name) {
            unit.push_str(&statement);
            unit.push_str(";\n");
            count += 1;
        }
    }
    assert_eq!(count, functions.len(), "not every stub is declared in gl.h");
    let dir = work_dir("glext_prototypes");
    let source = dir.join("prototypes.c");
    std::fs::write(&source, unit).unwrap();
    run(Command::new("cc")
        .args(["-std=c99", "-Wall", "-Werror", "-fsyntax-only"])
        .arg(&source));
}

/// The names of Mesa's GL 1.0-1.5 prototypes: `GL/gl.h` up to its extensions, and the
/// GL_VERSION_1_4 and GL_VERSION_1_5 blocks of `GL/glext.h`.
fn mesa_gl15_names() -> BTreeSet<String> {
    let read = |name: &str| {
        std::fs::read_to_string(Path::new("/usr/include/GL").join(name))
            .unwrap_or_else(|e| panic!("/usr/include/GL/{name} (mesa-common-dev): {e}"))
    };
    let gl = read("gl.h");
    let core = &gl[..gl
        .find("GL_ARB_multitexture (ARB extension 1")
        .expect("gl.h's GL_ARB_multitexture section")];
    let glext = read("glext.h");
    let mut text = core.to_string();
    for version in ["GL_VERSION_1_4", "GL_VERSION_1_5"] {
        let start = glext.find(&format!("#ifndef {version}")).unwrap();
        let end = glext.find(&format!("#endif /* {version} */")).unwrap();
        text.push_str(&glext[start..end]);
    }
    let mut names = BTreeSet::new();
    // Declarations may span lines: take each statement from its last GLAPI.
    for statement in text.split(';') {
        let Some(start) = statement.rfind("GLAPI ") else {
            continue;
        };
        let head = statement[start..].split('(').next().unwrap_or_default();
        let name = head
            .trim_end()
            .rsplit(char::is_whitespace)
            .next()
            .unwrap_or_default();
        let name = name.trim_start_matches('*');
        if name.starts_with("gl") {
            names.insert(name.to_string());
        }
    }
    names
}

#[test]
fn every_gl15_entry_point_is_exported() {
    let output = run(Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(our_lib()));
    let exported: BTreeSet<String> = String::from_utf8_lossy(&output.stdout)
        .lines()
        .filter_map(|l| {
            let mut words = l.split_whitespace();
            let (_, kind, name) = (words.next()?, words.next()?, words.next()?);
            (kind == "T").then(|| name.to_string())
        })
        .collect();
    let names = mesa_gl15_names();
    assert!(
        names.len() > 450,
        "only {} GL 1.0-1.5 names found",
        names.len()
    );
    let missing: Vec<_> = names.difference(&exported).collect();
    assert!(
        missing.is_empty(),
        "GL 1.0-1.5 entry points not exported: {missing:?}"
    );
}
