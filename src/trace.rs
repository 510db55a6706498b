//! Opt-in diagnostics on stderr. `FIXEDGL_TRACE=plan` (a comma-separated list; `plan` is
//! the only topic so far) prints every distinct per-draw plan once: the rasterizer's
//! [`RasterPlan`] and, with lighting on, the [`LightingPlan`] that pick the code a draw
//! runs, so one can see which work a scene leaves out. Off, the cost per draw is one
//! load of a cached flag.

use std::collections::HashSet;
use std::io::Write;
use std::sync::{Mutex, OnceLock};

use crate::pipeline::lighting::{LightingPlan, lighting_plan};
use crate::raster::RasterPlan;
use crate::state::State;
use crate::state::lighting::MaterialChange;

/// Whether `FIXEDGL_TRACE` (read once per process) asks for `topic`.
fn wants(value: Option<&str>, topic: &str) -> bool {
    value.is_some_and(|v| v.split(',').any(|t| t.trim() == topic))
}

fn plan_tracing() -> bool {
    static ON: OnceLock<bool> = OnceLock::new();
    *ON.get_or_init(|| wants(std::env::var("FIXEDGL_TRACE").ok().as_deref(), "plan"))
}

/// The plans of one draw under `state`, as printed.
pub fn describe(state: &State, raster: &RasterPlan, material_changes: &[MaterialChange]) -> String {
    let lighting: Option<LightingPlan> = state
        .lighting
        .enabled
        .then(|| lighting_plan(state, material_changes));
    match lighting {
        Some(l) => format!("raster {raster:?}; lighting {l:?}"),
        None => format!("raster {raster:?}; lighting off"),
    }
}

/// The distinct plans printed so far, process-wide (contexts on several threads share it).
#[derive(Default)]
pub struct Seen(Mutex<HashSet<String>>);

impl Seen {
    /// Writes `plan` to `out` as `fixedgl: plan #N: ...` unless it was seen before; returns
    /// whether it was new.
    pub fn record(&self, plan: String, out: &mut dyn Write) -> bool {
        let mut seen = self.0.lock().unwrap_or_else(|e| e.into_inner());
        let n = seen.len() + 1;
        let line = format!("fixedgl: plan #{n}: {plan}");
        if !seen.insert(plan) {
            return false;
        }
        // A failed write to stderr must not become a panic in a GL call.
        let _ = writeln!(out, "{line}");
        true
    }
}

/// Called by the pipeline once per draw, after the raster plan is made.
#[inline]
pub fn draw_plan(state: &State, raster: &RasterPlan, material_changes: &[MaterialChange]) {
    if plan_tracing() {
        static SEEN: OnceLock<Seen> = OnceLock::new();
        SEEN.get_or_init(Seen::default).record(
            describe(state, raster, material_changes),
            &mut std::io::stderr(),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::Framebuffer;

    fn plan_of(state: &State) -> String {
        let fb = Framebuffer::new(8, 8, 24, 8);
        describe(state, &state.raster_plan(&fb), &[])
    }

    #[test]
    fn the_topic_list_is_comma_separated() {
        assert!(wants(Some("plan"), "plan"));
        assert!(wants(Some("x, plan"), "plan"));
        assert!(!wants(Some("planner"), "plan"));
        assert!(!wants(None, "plan"));
    }

    #[test]
    fn the_description_follows_the_state() {
        let mut state = State::new(8, 8);
        let unlit = plan_of(&state);
        assert!(
            unlit.contains("RasterPlan") && unlit.ends_with("lighting off"),
            "{unlit}"
        );
        state.caps.fog = true;
        let fogged = plan_of(&state);
        assert_ne!(fogged, unlit, "fog changes the raster plan");
        state.caps.fog = false;
        assert_eq!(plan_of(&state), unlit, "the same state gives the same plan");
        state.lighting.enabled = true;
        state.lighting.lights[0].enabled = true;
        let one = plan_of(&state);
        assert!(one.contains("LightingPlan"), "{one}");
        state.lighting.lights[3].enabled = true;
        let two = plan_of(&state);
        assert!(two.contains("enabled_count: 2"), "{two}");
        assert_ne!(one, two);
    }

    #[test]
    fn each_distinct_plan_prints_once() {
        let seen = Seen::default();
        let mut out: Vec<u8> = Vec::new();
        assert!(seen.record("a".to_string(), &mut out));
        assert!(!seen.record("a".to_string(), &mut out));
        assert!(seen.record("b".to_string(), &mut out));
        assert_eq!(
            String::from_utf8(out).unwrap(),
            "fixedgl: plan #1: a\nfixedgl: plan #2: b\n"
        );
    }
}
