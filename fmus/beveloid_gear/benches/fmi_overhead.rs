//! Overhead of one `fmi2DoStep` through the C ABI (the built cdylib, loaded with libloading)
//! against `Simulation::advance_to` called directly, with a tiny step so that the integrator
//! mostly interpolates its dense output and the call itself dominates; the same call with the
//! caller in upward rounding with flush-to-zero (the floating-point guard then writes MXCSR on
//! entry and return); and the floating-point guard alone (`fmi::fpenv::FpGuard`, entered and
//! dropped) in both cases; the lookup of a handle in the registry of live instances alone
//! (`fmi::registry::lookup`, with 100 instances live). `cargo bench --bench fmi_overhead`.

#[path = "../tests/common/mod.rs"]
mod common;

use beveloid::params::Params;
use beveloid::simulation::Simulation;
use beveloid_fmi::fmi::fpenv::FpGuard;
use beveloid_fmi::fmi::registry::{self, Kind};
use std::hint::black_box;
use std::time::Instant;

const H: f64 = 1e-8;
const N: usize = 200_000;

fn direct() -> f64 {
    let mut sim = Simulation::new(Params::default()).unwrap();
    let start = Instant::now();
    for k in 0..N {
        sim.advance_to((k + 1) as f64 * H).unwrap();
        black_box(sim.time());
    }
    start.elapsed().as_secs_f64() * 1e9 / N as f64
}

fn through_abi(fmu: &common::Fmu) -> f64 {
    let inst = fmu.instance("bench", false);
    inst.initialize(None);
    let start = Instant::now();
    for k in 0..N {
        let status = inst.do_step(k as f64 * H, H);
        black_box(status);
    }
    let ns = start.elapsed().as_secs_f64() * 1e9 / N as f64;
    assert_eq!(inst.do_step(N as f64 * H, H), common::OK);
    ns
}

/// MXCSR of a caller in upward rounding with flush-to-zero (exceptions masked).
#[cfg(target_arch = "x86_64")]
const HOSTILE_MXCSR: u32 = 0x1F80 | 0x4000 | 0x8000;

/// Sets MXCSR (x86-64; elsewhere nothing) and returns the previous value.
fn set_mxcsr(v: u32) -> u32 {
    #[cfg(target_arch = "x86_64")]
    {
        let mut old = 0u32;
        // SAFETY: stores and loads MXCSR with valid values (reserved bits clear).
        unsafe {
            std::arch::asm!("stmxcsr [{}]", in(reg) &mut old, options(nostack));
            std::arch::asm!("ldmxcsr [{}]", in(reg) &v, options(nostack, readonly));
        }
        old
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        v
    }
}

/// fmi2DoStep with the caller's MXCSR set to `mxcsr` around the loop.
fn through_abi_under(fmu: &common::Fmu, mxcsr: u32) -> f64 {
    let inst = fmu.instance("bench", false);
    inst.initialize(None);
    let times: Vec<f64> = (0..N).map(|k| k as f64 * H).collect();
    let old = set_mxcsr(mxcsr);
    let start = Instant::now();
    for &t in &times {
        black_box(inst.do_step(t, H));
    }
    let elapsed = start.elapsed();
    set_mxcsr(old);
    elapsed.as_secs_f64() * 1e9 / N as f64
}

/// The guard alone, entered and dropped `10 N` times with the caller's MXCSR at `mxcsr`.
fn guard_alone(mxcsr: u32) -> f64 {
    let old = set_mxcsr(mxcsr);
    let start = Instant::now();
    for _ in 0..10 * N {
        drop(black_box(FpGuard::enter()));
    }
    let elapsed = start.elapsed();
    set_mxcsr(old);
    elapsed.as_secs_f64() * 1e9 / (10 * N) as f64
}

/// One registry lookup, `10 N` times, with 100 instances of a dummy kind registered.
fn lookup_alone() -> f64 {
    let kind = Kind {
        standard: 2,
        tag: 0x5eed_0000_0000_0001,
    };
    let mut cells = [0u8; 100];
    let handles: Vec<_> = cells
        .iter_mut()
        .map(|c| registry::register(kind, c as *mut u8 as *mut std::ffi::c_void))
        .collect();
    let h = handles[37];
    let start = Instant::now();
    for _ in 0..10 * N {
        black_box(registry::lookup(black_box(h), kind));
    }
    let ns = start.elapsed().as_secs_f64() * 1e9 / (10 * N) as f64;
    for h in handles {
        registry::remove(h, kind);
    }
    ns
}

fn main() {
    let fmu = common::Fmu::load();
    // Warm up both paths once, then take the best of three runs of each.
    direct();
    through_abi(&fmu);
    let d = (0..3).map(|_| direct()).fold(f64::INFINITY, f64::min);
    let a = (0..3)
        .map(|_| through_abi(&fmu))
        .fold(f64::INFINITY, f64::min);
    println!("step h = {H:e} s, {N} calls, best of 3");
    println!("Simulation::advance_to (direct): {d:8.1} ns/call");
    println!("fmi2DoStep through the C ABI:    {a:8.1} ns/call");
    println!("ratio ABI/direct:                {:8.3}", a / d);
    let lookup = (0..3).map(|_| lookup_alone()).fold(f64::INFINITY, f64::min);
    println!("registry lookup alone (100 live): {lookup:7.1} ns/call");
    println!(
        "registry lookup / fmi2DoStep overhead (ABI - direct): {:.3}",
        lookup / (a - d)
    );
    #[cfg(target_arch = "x86_64")]
    {
        let best = |f: &dyn Fn() -> f64| (0..3).map(|_| f()).fold(f64::INFINITY, f64::min);
        let hostile = best(&|| through_abi_under(&fmu, HOSTILE_MXCSR));
        let (quiet, written) = (
            best(&|| guard_alone(0x1F80)),
            best(&|| guard_alone(HOSTILE_MXCSR)),
        );
        println!("fmi2DoStep, caller upward + FTZ: {hostile:8.1} ns/call");
        println!("FP guard alone, caller default:  {quiet:8.1} ns/call");
        println!("FP guard alone, caller upward:   {written:8.1} ns/call");
        println!(
            "FP guard / fmi2DoStep overhead (ABI - direct): {:.3} (default caller), {:.3} (upward caller)",
            quiet / (a - d),
            written / (a - d)
        );
    }
}
