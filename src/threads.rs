//! How many threads fixedgl may use for one draw or flush: `FIXEDGL_THREADS` (read once per
//! process), else the available cores. 1 keeps all work on the calling thread. Shared by the
//! vertex stage and the tiled rasterizer so that one variable governs both.

use std::sync::OnceLock;

/// Upper limit of `FIXEDGL_THREADS`.
pub const MAX_THREADS: usize = 64;

/// `FIXEDGL_THREADS` if it is a positive integer, else the available cores; in 1..=64.
pub fn thread_count() -> usize {
    static COUNT: OnceLock<usize> = OnceLock::new();
    *COUNT.get_or_init(|| {
        let cores = || std::thread::available_parallelism().map_or(1, |n| n.get());
        let count = std::env::var("FIXEDGL_THREADS")
            .ok()
            .and_then(|v| v.trim().parse::<usize>().ok())
            .filter(|&n| n > 0)
            .unwrap_or_else(cores);
        count.clamp(1, MAX_THREADS)
    })
}

/// A non-negative integer from environment variable `name` (read once per call site's
/// `cell`), else `default`: for thresholds that tests lower to force the threaded paths.
pub fn env_usize(cell: &OnceLock<usize>, name: &str, default: usize) -> usize {
    *cell.get_or_init(|| {
        std::env::var(name)
            .ok()
            .and_then(|v| v.trim().parse::<usize>().ok())
            .unwrap_or(default)
    })
}
