//! Scene discovery and metadata parsing.
//!
//! Every `c_tests/scenes/*.c` file must contain one line with
//! `fixedgl-scene: size WxH budget_gt1_pct P`. A budget other than the default
//! ([`DEFAULT_BUDGET`]) must come with a line containing `budget_reason:`.

use std::fs;
use std::path::{Path, PathBuf};

/// Default budget: percentage of pixels with any channel off by more than 1.
pub const DEFAULT_BUDGET: f64 = 0.02;

#[derive(Debug, Clone)]
pub struct Scene {
    pub name: String,
    pub source: PathBuf,
    pub width: u32,
    pub height: u32,
    pub budget_gt1_pct: f64,
    /// The sentence describing what the scene covers (second comment), if found.
    pub description: String,
    /// A metadata problem, if any; such a scene is reported and fails `--check`.
    pub meta_error: Option<String>,
}

/// Parses the metadata of one scene source text.
pub fn parse_metadata(name: &str, source: &Path, text: &str) -> Scene {
    let mut scene = Scene {
        name: name.to_string(),
        source: source.to_path_buf(),
        width: 0,
        height: 0,
        budget_gt1_pct: DEFAULT_BUDGET,
        description: String::new(),
        meta_error: None,
    };
    let mut lines = text.lines();
    let mut found = false;
    let mut errors: Vec<String> = Vec::new();
    while let Some(line) = lines.next() {
        let Some(pos) = line.find("fixedgl-scene:") else {
            continue;
        };
        found = true;
        let rest = line[pos + "fixedgl-scene:".len()..].trim_end_matches("*/");
        let toks: Vec<&str> = rest.split_whitespace().filter(|t| *t != "*/").collect();
        let mut size = None;
        let mut budget = None;
        let mut i = 0;
        while i < toks.len() {
            match toks[i] {
                "size" if i + 1 < toks.len() => {
                    size = parse_size(toks[i + 1]);
                    if size.is_none() {
                        errors.push(format!("bad size '{}'", toks[i + 1]));
                    }
                    i += 2;
                }
                "budget_gt1_pct" if i + 1 < toks.len() => {
                    budget = toks[i + 1]
                        .parse::<f64>()
                        .ok()
                        .filter(|b| b.is_finite() && *b >= 0.0);
                    if budget.is_none() {
                        errors.push(format!("bad budget '{}'", toks[i + 1]));
                    }
                    i += 2;
                }
                other => {
                    errors.push(format!("unknown metadata token '{other}'"));
                    i += 1;
                }
            }
        }
        match size {
            Some((w, h)) => {
                scene.width = w;
                scene.height = h;
            }
            None => errors.push("metadata has no 'size WxH'".to_string()),
        }
        match budget {
            Some(b) => scene.budget_gt1_pct = b,
            None => errors.push("metadata has no 'budget_gt1_pct P'".to_string()),
        }
        // The description is the next comment line, if any.
        if let Some(next) = lines.next() {
            let d = next.trim();
            if let Some(d) = d.strip_prefix("/*") {
                scene.description = d.trim_end_matches("*/").trim().to_string();
            }
        }
        break;
    }
    if !found {
        errors.push("no 'fixedgl-scene:' metadata line".to_string());
    }
    if (scene.budget_gt1_pct - DEFAULT_BUDGET).abs() > 1e-12 && !text.contains("budget_reason:") {
        errors.push(format!(
            "budget {} differs from {} but the file has no 'budget_reason:' line",
            scene.budget_gt1_pct, DEFAULT_BUDGET
        ));
    }
    if found && (scene.width < 1 || scene.height < 1 || scene.width > 4096 || scene.height > 4096) {
        errors.push(format!("implausible size {}x{}", scene.width, scene.height));
    }
    if !errors.is_empty() {
        scene.meta_error = Some(errors.join("; "));
    }
    scene
}

fn parse_size(s: &str) -> Option<(u32, u32)> {
    let (w, h) = s.split_once('x')?;
    Some((w.parse().ok()?, h.parse().ok()?))
}

/// All scenes in `dir`, sorted by name.
pub fn discover(dir: &Path) -> Result<Vec<Scene>, String> {
    let rd = fs::read_dir(dir).map_err(|e| format!("cannot read {}: {e}", dir.display()))?;
    let mut out = Vec::new();
    for entry in rd.flatten() {
        let path = entry.path();
        if path.extension().and_then(|e| e.to_str()) != Some("c") {
            continue;
        }
        let Some(name) = path
            .file_stem()
            .and_then(|s| s.to_str())
            .map(str::to_string)
        else {
            continue;
        };
        let text = match fs::read_to_string(&path) {
            Ok(t) => t,
            Err(e) => {
                let mut s = parse_metadata(&name, &path, "");
                s.meta_error = Some(format!("cannot read source: {e}"));
                out.push(s);
                continue;
            }
        };
        out.push(parse_metadata(&name, &path, &text));
    }
    out.sort_by(|a, b| a.name.cmp(&b.name));
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_line() {
        let s = parse_metadata(
            "x",
            Path::new("x.c"),
            "/* fixedgl-scene: size 256x128 budget_gt1_pct 0.02 */\n/* Covers things. */\n",
        );
        assert_eq!((s.width, s.height), (256, 128));
        assert!(s.meta_error.is_none(), "{:?}", s.meta_error);
        assert_eq!(s.description, "Covers things.");
    }

    #[test]
    fn budget_needs_reason() {
        let t = "/* fixedgl-scene: size 64x64 budget_gt1_pct 0.5 */\n";
        assert!(
            parse_metadata("x", Path::new("x.c"), t)
                .meta_error
                .is_some()
        );
        let t2 = format!("{t}/* budget_reason: wide lines differ at ends */\n");
        let s = parse_metadata("x", Path::new("x.c"), &t2);
        assert!(s.meta_error.is_none(), "{:?}", s.meta_error);
        assert_eq!(s.budget_gt1_pct, 0.5);
    }
}
