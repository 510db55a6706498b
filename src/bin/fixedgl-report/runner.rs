//! Building scenes with `cc` and running them with a timeout.

use std::fs::{self, File};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::thread;
use std::time::{Duration, Instant};

use crate::metrics::Img;

/// The C flags every scene is built with.
pub const CFLAGS: &[&str] = &["-std=c99", "-O2", "-Wall", "-Wextra", "-Werror"];

/// The install command printed when OSMesa is missing.
pub const INSTALL_CMD: &str = "apt-get install -y libosmesa6-dev mesa-common-dev";

/// The C compiler: `$CC` or `cc`.
pub fn compiler() -> String {
    std::env::var("CC")
        .ok()
        .filter(|s| !s.trim().is_empty())
        .unwrap_or_else(|| "cc".to_string())
}

/// Describes how a process ended, for status columns.
pub fn describe_status(st: &ExitStatus) -> String {
    use std::os::unix::process::ExitStatusExt;
    if let Some(code) = st.code() {
        format!("exit_{code}")
    } else if let Some(sig) = st.signal() {
        format!("signal_{sig}")
    } else {
        "unknown_exit".to_string()
    }
}

/// Waits for `child` for at most `timeout`; kills it when the time is up.
/// Returns `Ok(status)` or `Err("timeout")` / `Err(io error)`.
pub fn wait_timeout(child: &mut Child, timeout: Duration) -> Result<ExitStatus, String> {
    let start = Instant::now();
    let mut sleep = Duration::from_millis(1);
    loop {
        match child.try_wait() {
            Ok(Some(st)) => return Ok(st),
            Ok(None) => {}
            Err(e) => return Err(format!("wait_error:{e}")),
        }
        if start.elapsed() >= timeout {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!("timeout_{}s", timeout.as_secs()));
        }
        thread::sleep(sleep);
        sleep = (sleep * 2).min(Duration::from_millis(20));
    }
}

/// A build job that has been started.
pub struct Build {
    child: Result<Child, String>,
    pub log: PathBuf,
    pub output: PathBuf,
}

/// Starts `cc` for one scene. `link` holds the flags after the source and output.
pub fn start_build(
    source: &Path,
    output: &Path,
    include: Option<&Path>,
    link: &[String],
    log: &Path,
) -> Build {
    let _ = fs::remove_file(output);
    let child = (|| {
        let logf =
            File::create(log).map_err(|e| format!("cannot create {}: {e}", log.display()))?;
        let logf2 = logf.try_clone().map_err(|e| e.to_string())?;
        let mut cmd = Command::new(compiler());
        cmd.args(CFLAGS);
        if let Some(inc) = include {
            cmd.arg(format!("-I{}", inc.display()));
        }
        cmd.arg(source).arg("-o").arg(output).args(link);
        cmd.stdin(Stdio::null()).stdout(logf).stderr(logf2);
        cmd.spawn()
            .map_err(|e| format!("cannot run {}: {e}", compiler()))
    })();
    Build {
        child,
        log: log.to_path_buf(),
        output: output.to_path_buf(),
    }
}

impl Build {
    /// Waits for the build; `Ok(())` when the binary exists.
    pub fn finish(self, timeout: Duration) -> Result<(), String> {
        let mut child = self.child?;
        let st = wait_timeout(&mut child, timeout)?;
        if st.success() && self.output.exists() {
            Ok(())
        } else {
            Err(format!(
                "{} (log {})",
                describe_status(&st),
                self.log.display()
            ))
        }
    }
}

/// The outcome of running one scene binary once.
#[derive(Debug, Default, Clone)]
pub struct RunResult {
    pub error: Option<String>,
    pub ms_per_frame: Option<f64>,
    pub renderer: String,
    pub gl_error: String,
    pub image: Option<Img>,
    pub stderr_path: PathBuf,
    /// Other `key value` lines of stdout.
    pub extra: Vec<(String, String)>,
}

impl RunResult {
    pub fn ok(&self) -> bool {
        self.error.is_none() && self.image.is_some()
    }
}

/// Runs `exe --frames N --out OUT` with the given environment changes, reading
/// back the stdout protocol and the image.
pub fn run_scene(
    exe: &Path,
    frames: u32,
    out_image: &Path,
    env: &[(&str, String)],
    env_remove: &[&str],
    log_base: &Path,
    timeout: Duration,
) -> RunResult {
    let args = ["--frames".to_string(), frames.to_string()];
    run_program(
        exe,
        &args,
        Some(out_image),
        env,
        env_remove,
        log_base,
        timeout,
    )
}

/// Runs `exe ARGS [--out OUT]` (a scene or a bench program speaking the scene protocol),
/// reading back the stdout protocol and, with `out_image`, the image.
pub fn run_program(
    exe: &Path,
    args: &[String],
    out_image: Option<&Path>,
    env: &[(&str, String)],
    env_remove: &[&str],
    log_base: &Path,
    timeout: Duration,
) -> RunResult {
    let stdout_path = PathBuf::from(format!("{}.stdout", log_base.display()));
    let stderr_path = PathBuf::from(format!("{}.stderr", log_base.display()));
    let mut res = RunResult {
        stderr_path: stderr_path.clone(),
        ..Default::default()
    };
    if let Some(out) = out_image {
        let _ = fs::remove_file(out);
    }
    let spawned = (|| {
        let so = File::create(&stdout_path).map_err(|e| format!("log_error:{e}"))?;
        let se = File::create(&stderr_path).map_err(|e| format!("log_error:{e}"))?;
        let mut cmd = Command::new(exe);
        cmd.args(args);
        if let Some(out) = out_image {
            cmd.arg("--out").arg(out);
        }
        for k in env_remove {
            cmd.env_remove(k);
        }
        for (k, v) in env {
            cmd.env(k, v);
        }
        if let Some(dir) = exe.parent() {
            cmd.current_dir(dir);
        }
        cmd.stdin(Stdio::null()).stdout(so).stderr(se);
        cmd.spawn().map_err(|e| format!("spawn_error:{e}"))
    })();
    let mut child = match spawned {
        Ok(c) => c,
        Err(e) => {
            res.error = Some(e);
            return res;
        }
    };
    match wait_timeout(&mut child, timeout) {
        Ok(st) if st.success() => {}
        Ok(st) => {
            res.error = Some(describe_status(&st));
        }
        Err(e) => {
            res.error = Some(e);
        }
    }
    let stdout = fs::read_to_string(&stdout_path).unwrap_or_default();
    for line in stdout.lines() {
        let (k, v) = line.split_once(' ').unwrap_or((line, ""));
        match k {
            "ms_per_frame" => res.ms_per_frame = v.trim().parse::<f64>().ok(),
            "renderer" => res.renderer = v.trim().to_string(),
            "gl_error" => res.gl_error = v.trim().to_string(),
            _ => res.extra.push((k.to_string(), v.trim().to_string())),
        }
    }
    if res.error.is_some() {
        return res;
    }
    if res.ms_per_frame.is_none() {
        res.error = Some("no_ms_per_frame".to_string());
        return res;
    }
    if let Some(out) = out_image {
        match crate::metrics::read_pam(out) {
            Ok(img) => res.image = Some(img),
            Err(e) => res.error = Some(format!("bad_image:{e}")),
        }
    }
    res
}
