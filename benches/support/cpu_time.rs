//! CPU time of this process, for the benchmarks that report simulated time per CPU second.

use std::time::Instant;

/// CPU time of this process (s): the process CPU clock on Unix (clock_gettime, nanosecond
/// resolution; /proc's 10 ms ticks quantised a half-second run's rate by 2–3 %); wall time since
/// `start` elsewhere.
pub fn cpu_seconds(start: Instant) -> f64 {
    #[cfg(unix)]
    {
        let mut ts = libc::timespec {
            tv_sec: 0,
            tv_nsec: 0,
        };
        // SAFETY: `ts` is a valid, writable timespec for the duration of the call.
        if unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut ts) } == 0 {
            return ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9;
        }
    }
    start.elapsed().as_secs_f64()
}
