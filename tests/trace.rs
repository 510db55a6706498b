//! `FIXEDGL_TRACE=plan` end to end: this test binary re-runs itself with the variable set,
//! the child draws under three states (one of them twice), and its stderr must list each
//! distinct per-draw plan exactly once; without the variable nothing is printed.

use std::process::Command;

use fixedgl::Context;
use fixedgl::enums::*;

fn triangle(ctx: &mut Context) {
    ctx.begin(GL_TRIANGLES).unwrap();
    ctx.normal([0.0, 0.0, 1.0]);
    ctx.vertex(-1.0, -1.0, 0.0, 1.0);
    ctx.vertex(1.0, -1.0, 0.0, 1.0);
    ctx.vertex(0.0, 1.0, 0.0, 1.0);
    ctx.end().unwrap();
    ctx.finish().unwrap();
    ctx.flush_vertices();
}

/// The child's work; does nothing unless run by the test below.
#[test]
fn trace_child_draws() {
    if std::env::var_os("FIXEDGL_TRACE_CHILD").is_none() {
        return;
    }
    let mut ctx = Context::new(16, 16, 24, 8);
    triangle(&mut ctx);
    triangle(&mut ctx);
    ctx.set_enabled(GL_FOG, true).unwrap();
    triangle(&mut ctx);
    ctx.set_enabled(GL_LIGHTING, true).unwrap();
    ctx.set_enabled(GL_LIGHT0, true).unwrap();
    triangle(&mut ctx);
}

fn child_stderr(trace: Option<&str>) -> String {
    let mut cmd = Command::new(std::env::current_exe().expect("test binary"));
    cmd.args([
        "--exact",
        "trace_child_draws",
        "--nocapture",
        "--test-threads=1",
    ])
    .env("FIXEDGL_TRACE_CHILD", "1")
    .env_remove("FIXEDGL_TRACE");
    if let Some(t) = trace {
        cmd.env("FIXEDGL_TRACE", t);
    }
    let out = cmd.output().expect("run the child");
    assert!(out.status.success(), "child failed: {out:?}");
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn plan_trace_prints_each_distinct_plan_once() {
    let err = child_stderr(Some("plan"));
    let plans: Vec<&str> = err
        .lines()
        .filter(|l| l.starts_with("fixedgl: plan #"))
        .collect();
    assert_eq!(plans.len(), 3, "unlit, fogged, lit:\n{err}");
    for (i, p) in plans.iter().enumerate() {
        assert!(
            p.starts_with(&format!("fixedgl: plan #{}: raster RasterPlan {{", i + 1)),
            "{p}"
        );
    }
    assert!(plans[0].ends_with("lighting off") && plans[1].ends_with("lighting off"));
    assert_ne!(
        plans[0][16..],
        plans[1][16..],
        "fog changes the raster plan"
    );
    assert!(plans[2].contains("lighting LightingPlan {"), "{}", plans[2]);
}

#[test]
fn no_trace_without_the_variable() {
    let err = child_stderr(None);
    assert!(!err.contains("fixedgl: plan"), "{err}");
    let other = child_stderr(Some("something_else"));
    assert!(!other.contains("fixedgl: plan"), "{other}");
}
