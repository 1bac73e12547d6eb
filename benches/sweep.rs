//! Bifurcation-sweep benchmark (plain timing, no harness): both gears' Ra swept together
//! (`pinion.Ra,gear.Ra`) on the default parameters, each value run for a transient and then
//! recorded, on 2 threads and on 1 thread.
//!
//! Size by environment variables (defaults are the full benchmark):
//! `BENCH_VALUES` (200), `BENCH_TRANSIENT` (200 mesh periods), `BENCH_PERIODS` (300 mesh periods),
//! e.g. `BENCH_VALUES=20 cargo bench --bench sweep` for a quick run.

use beveloid::analysis::{linspace, sweep, Axis, SweepOptions};
use beveloid::params::Params;
use std::time::Instant;

fn env(name: &str, default: usize) -> usize {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn main() {
    let values = env("BENCH_VALUES", 200);
    let mut opts = SweepOptions::default();
    opts.sample.transient_periods = env("BENCH_TRANSIENT", 200);
    opts.sample.periods = env("BENCH_PERIODS", 300);
    let axis = Axis {
        names: vec!["pinion.Ra".into(), "gear.Ra".into()],
        values: linspace(0.1e-6, 3.0e-6, values),
    };
    let base = Params::default();
    println!(
        "sweep of pinion.Ra,gear.Ra: {values} values x ({} transient + {} recorded mesh periods, {} samples/period), default parameters",
        opts.sample.transient_periods, opts.sample.periods, opts.sample.samples_per_period
    );
    let mut times = Vec::new();
    let mut results = Vec::new();
    for threads in [2, 1] {
        opts.threads = threads;
        let t0 = Instant::now();
        let r = sweep(&base, &axis, &opts, &|| {});
        let dt = t0.elapsed().as_secs_f64();
        println!(
            "{threads} thread(s): {dt:.3} s wall, {:.2} ms per value",
            1e3 * dt / values as f64
        );
        times.push(dt);
        results.push(r);
    }
    println!("speed-up 2 threads / 1 thread: {:.2}x", times[1] / times[0]);
    if let Ok(load) = std::fs::read_to_string("/proc/loadavg") {
        // Other processes on the machine's cores cap the speed-up: report the load.
        println!(
            "load average (1, 5, 15 min): {}",
            load.split_whitespace()
                .take(3)
                .collect::<Vec<_>>()
                .join(" ")
        );
    }
    let same = format!("{:?}", results[0]) == format!("{:?}", results[1]);
    println!("results identical on 1 and 2 threads: {same}");
    let mut counts: Vec<(String, usize)> = Vec::new();
    for p in &results[0] {
        let label = match &p.outcome {
            Ok(c) => c.motion.label(),
            Err(_) => "failed".into(),
        };
        match counts.iter_mut().find(|(l, _)| *l == label) {
            Some((_, n)) => *n += 1,
            None => counts.push((label, 1)),
        }
    }
    println!("motion types: {counts:?}");
}
