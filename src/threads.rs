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

/// The CPU the calling thread runs on, if the system says.
pub fn current_cpu() -> Option<usize> {
    // SAFETY: sched_getcpu takes no arguments and only returns a number.
    let cpu = unsafe { libc::sched_getcpu() };
    usize::try_from(cpu).ok()
}

/// The CPUs the first thread kept to one CPU ([`CpuSet::keep_to_one_but`]) was allowed
/// before: what the helpers it or its caller start may use.
static KEPT_FROM: OnceLock<CpuSet> = OnceLock::new();

/// For a helper of a thread on `avoid` (the starter's CPU), once some thread was kept to one
/// CPU: run on the CPUs that thread had been allowed, other than `avoid`, so that the helper
/// shares neither the starter's core nor, when the starter is that kept thread, its one CPU
/// (which a helper inherits). Nothing happens when there is no other CPU or the call fails.
pub fn leave_cpu(avoid: usize) {
    let Some(allowed) = KEPT_FROM.get() else {
        return;
    };
    let mut others = *allowed;
    if others.remove(avoid) {
        others.apply();
    }
}

/// A set of CPUs (a `cpu_set_t`).
#[derive(Clone, Copy)]
pub struct CpuSet(libc::cpu_set_t);

impl CpuSet {
    const SIZE: usize = core::mem::size_of::<libc::cpu_set_t>();

    /// The CPUs the calling thread may run on.
    pub fn of_this_thread() -> Option<CpuSet> {
        // SAFETY: a zeroed cpu_set_t is the empty set; the call writes only the set passed
        // with its size, and pid 0 is the calling thread.
        unsafe {
            let mut set: libc::cpu_set_t = core::mem::zeroed();
            (libc::sched_getaffinity(0, Self::SIZE, &mut set) == 0).then_some(CpuSet(set))
        }
    }

    fn contains(&self, cpu: usize) -> bool {
        // SAFETY: CPU_ISSET reads the set and checks the index against its size.
        cpu < 8 * Self::SIZE && unsafe { libc::CPU_ISSET(cpu, &self.0) }
    }

    /// Take `cpu` out; true when others remain.
    fn remove(&mut self, cpu: usize) -> bool {
        if cpu < 8 * Self::SIZE {
            // SAFETY: the index is within the set.
            unsafe { libc::CPU_CLR(cpu, &mut self.0) };
        }
        // SAFETY: CPU_COUNT reads the set.
        unsafe { libc::CPU_COUNT(&self.0) > 0 }
    }

    /// Let the calling thread run only on these CPUs.
    fn apply(&self) {
        // SAFETY: the set is valid for its size; pid 0 is the calling thread.
        unsafe {
            libc::sched_setaffinity(0, Self::SIZE, &self.0);
        }
    }

    /// Keep the calling thread to one CPU of these, other than `avoid` (the CPU of the thread
    /// it works beside): the next one after it. Without this, Linux often placed a context's
    /// draw thread on its caller's CPU, and the two took turns on one core for many frames
    /// (light_attenuation: 1.17 to 2.74 ms a frame over six runs, 1.16 to 1.34 kept apart).
    /// Nothing happens when there is no other CPU or the call fails.
    pub fn keep_to_one_but(&self, avoid: usize) {
        let cpus = 8 * Self::SIZE;
        let Some(cpu) = (1..cpus)
            .map(|step| (avoid + step) % cpus)
            .find(|&cpu| self.contains(cpu))
        else {
            return;
        };
        // SAFETY: a zeroed cpu_set_t is the empty set; the index is within it.
        let mut one = CpuSet(unsafe { core::mem::zeroed() });
        unsafe { libc::CPU_SET(cpu, &mut one.0) };
        KEPT_FROM.get_or_init(|| *self);
        one.apply();
    }
}

/// The bits of the SSE control register that change results: rounding mode (13-14),
/// flush-to-zero (15) and denormals-are-zero (6). Exception masks and flags are left alone.
#[cfg(target_arch = "x86_64")]
const RESULT_BITS: u32 = 0xe040;

/// The calling thread's floating-point result settings ([`RESULT_BITS`] of MXCSR; 0 off
/// x86-64), to run work for it on another thread under the same ones.
pub fn float_settings() -> u32 {
    #[cfg(target_arch = "x86_64")]
    {
        let mut csr: u32 = 0;
        // SAFETY: stmxcsr stores the 32-bit register at the given address, nothing else.
        unsafe {
            core::arch::asm!("stmxcsr [{}]", in(reg) &mut csr, options(nostack, preserves_flags));
        }
        csr & RESULT_BITS
    }
    #[cfg(not(target_arch = "x86_64"))]
    0
}

/// Give the calling thread the result settings `settings` (from [`float_settings`]).
pub fn set_float_settings(settings: u32) {
    #[cfg(target_arch = "x86_64")]
    {
        let mut csr: u32 = 0;
        // SAFETY: stmxcsr / ldmxcsr move the 32-bit register to and from the given address;
        // only the rounding, flush-to-zero and denormals-are-zero bits change, so no
        // exception becomes unmasked.
        unsafe {
            core::arch::asm!("stmxcsr [{}]", in(reg) &mut csr, options(nostack, preserves_flags));
            let csr = (csr & !RESULT_BITS) | (settings & RESULT_BITS);
            core::arch::asm!("ldmxcsr [{}]", in(reg) &csr, options(nostack, preserves_flags));
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = settings;
}

/// A thread's CPU-time clock: how long it has actually run, against the wall clock, shows
/// whether it has its CPU to itself.
#[derive(Clone, Copy, Debug)]
pub struct CpuClock(libc::clockid_t);

impl CpuClock {
    /// The CPU-time clock of the thread of `handle` (not yet joined).
    pub fn of<T>(handle: &std::thread::JoinHandle<T>) -> Option<CpuClock> {
        use std::os::unix::thread::JoinHandleExt;
        let mut clock: libc::clockid_t = 0;
        // SAFETY: the thread has not been joined, so its pthread_t is valid; the call writes
        // only `clock`.
        let status = unsafe { libc::pthread_getcpuclockid(handle.as_pthread_t(), &mut clock) };
        (status == 0).then_some(CpuClock(clock))
    }

    /// The CPU time the thread has run so far.
    pub fn now(&self) -> Option<std::time::Duration> {
        let mut time = libc::timespec {
            tv_sec: 0,
            tv_nsec: 0,
        };
        // SAFETY: the call writes only `time`.
        let status = unsafe { libc::clock_gettime(self.0, &mut time) };
        let secs = u64::try_from(time.tv_sec).ok()?;
        let nanos = u32::try_from(time.tv_nsec).ok()?;
        (status == 0).then(|| std::time::Duration::new(secs, nanos))
    }
}
