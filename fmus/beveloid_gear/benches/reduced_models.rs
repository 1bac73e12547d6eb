//! The reduced model against the limit of what an integrator can do on its motion: the
//! torsional-only, spur, harmonic-stiffness pair without roughness or friction in its
//! Kahraman–Singh setting (ζ = 0.05, k₁ = 0.2, Ω = 1, F_m = 0.1, F_a = 0.05, rtol 1e-8),
//! compared in one process with a plain C Dormand–Prince 5(4) that integrates the same motion as
//! one relative coordinate (`benches/c/dp5_ks.c`, compiled here with `cc -O2`), at two
//! conventions for the absolute tolerance, the same for both solvers: atol = rtol · b₀ and
//! atol = 10⁻⁴ · rtol · b₀ (b₀ the half backlash; a user asking for accuracy near the zero
//! crossings of the deflection). For each:
//!
//! - the plain C DP5(4) (x in half backlashes: its atol is the physical one over b₀);
//! - the Rust stepper (`Simulation::advance_to`) at 20 communication points per mesh period;
//! - the FMU through its C ABI (the built cdylib, loaded with libloading), `fmi2DoStep` of one
//!   communication interval at a time; and the same at both tolerances × 0.8 (an accuracy
//!   margin: the largest error over the run is a tail statistic, which moves by ±20 % and more
//!   with a small change of the tolerances, for both solvers).
//!
//! Each is timed `BENCH_REPEATS` times (default 3), alternating, and its fastest run kept.
//! Printed: mesh periods per CPU s and the ratio to the C solver's, right-hand-side evaluations,
//! accepted and rejected steps per period, ns per evaluation, and the accuracy of each solver
//! over the run: the largest and the RMS |x − x_ref| over every communication point and the one
//! at the end, in half backlashes, against the C solver at rtol 1e-12, atol 1e-16 b₀ (the C solver's x by its dense
//! output, the stepper's and the FMU's `mesh.dte` after every step, in runs apart from the timed
//! ones: reading changes no solver's steps; the FMU's communication times k·h + h round apart
//! from the stepper's (k + 1)·h, so the two agree to about 1e-12 only). The reference's own error is bounded by printing it against
//! the C solver at rtol 1e-11 and against the Rust stepper at rtol 1e-12 (another integrator of
//! the same motion). `cargo bench -p beveloid_gear --bench reduced_models`; BENCH_PERIODS sets
//! the length (default 20000 mesh periods).

#[path = "../tests/common/mod.rs"]
mod common;
#[path = "../../../benches/support/cpu_time.rs"]
mod cpu_time;

use beveloid::params::{KahramanSingh, Params};
use beveloid::simulation::{Method, Simulation};
use cpu_time::cpu_seconds;
use std::f64::consts::TAU;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

const KS: KahramanSingh = KahramanSingh::REDUCED_MODEL;
const RTOL: f64 = 1e-8;
const HALF_BACKLASH: f64 = 50e-6;
const PER_PERIOD: usize = 20;
/// The tolerances of the reference run: rtol, and atol over rtol · b₀.
const REFERENCE_RTOL: f64 = 1e-12;
const REFERENCE_ATOL_FACTOR: f64 = 1e-4;
/// The FMU is also run at both tolerances times this, for its speed at an accuracy of the
/// C solver's or better where the same tolerances leave it just short of it.
const TIGHTER: f64 = 0.8;

/// The Kahraman–Singh setting of the gear model ([`Params::kahraman_singh`], as in
/// `tests/dynamics_limits.rs`) at rtol `rtol` and abs_tol `atol_factor` · rtol · b₀, and ω_n
/// (rad/s), the time scale τ = ω_n t.
fn ks_params(rtol: f64, atol_factor: f64) -> (Params, f64) {
    let (mut p, omega_n) = Params::kahraman_singh(&KS, HALF_BACKLASH);
    p.solver.rel_tol = rtol;
    p.solver.abs_tol = atol_factor * rtol * HALF_BACKLASH;
    (p, omega_n)
}

/// One run of the C reference.
struct CRun {
    cpu: f64,
    evaluations: f64,
    accepted: f64,
    rejected: f64,
    x_end: f64,
    /// x at every communication point, when asked for.
    series: Option<Vec<f64>>,
}

/// The C reference at rtol `rtol` and (dimensionless) atol `atol`, with x at every
/// communication point written to `out` if given.
fn c_run(exe: &Path, x0: f64, periods: usize, rtol: f64, atol: f64, out: Option<&Path>) -> CRun {
    let mut cmd = Command::new(exe);
    let setting = [KS.zeta, KS.k1, KS.omega, KS.mean_force, KS.alt_force];
    cmd.args(setting.into_iter().chain([x0]).map(|v| format!("{v:e}")))
        .arg(periods.to_string())
        .args([rtol, atol].map(|v| format!("{v:e}")));
    if let Some(out) = out {
        cmd.arg(PER_PERIOD.to_string()).arg(out);
    }
    let run = cmd.output().expect("run the C reference");
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let v: Vec<f64> = String::from_utf8_lossy(&run.stdout)
        .split_whitespace()
        .map(|s| s.parse().unwrap())
        .collect();
    let series = out.map(|out| {
        let bytes = std::fs::read(out).expect("the C reference's output");
        let series: Vec<f64> = bytes
            .chunks_exact(8)
            .map(|b| f64::from_ne_bytes(b.try_into().unwrap()))
            .collect();
        assert_eq!(series.len(), periods * PER_PERIOD);
        series
    });
    CRun {
        cpu: v[1],
        evaluations: v[2],
        accepted: v[3],
        rejected: v[4],
        x_end: v[5],
        series,
    }
}

/// One timed run of the Rust stepper: (CPU s, evaluations, accepted and rejected steps, x at
/// the end).
fn stepper(p: &Params, omega_n: f64, periods: usize) -> (f64, f64, f64, f64, f64) {
    let mut sim = Simulation::new(p.clone()).unwrap();
    let period = TAU / KS.omega / omega_n;
    let start = Instant::now();
    let c0 = cpu_seconds(start);
    for k in 1..=periods * PER_PERIOD {
        sim.advance_to(k as f64 * period / PER_PERIOD as f64)
            .unwrap();
    }
    let cpu = cpu_seconds(start) - c0;
    let (accepted, rejected) = match sim.method() {
        Method::TorsionalDopri5(r) => (r.inner.accepted, r.inner.rejected),
        Method::Dopri5(d) => (d.accepted, d.rejected),
        _ => unreachable!("an adaptive solver"),
    };
    (
        cpu,
        sim.evaluations() as f64,
        accepted as f64,
        rejected as f64,
        sim.outputs().mesh.dte / HALF_BACKLASH,
    )
}

/// An initialized FMU instance of the setting `p`.
fn fmu_instance<'a>(fmu: &'a common::Fmu, p: &Params) -> common::Inst<'a> {
    let inst = fmu.instance("bench", false);
    let ok = common::OK;
    for (name, v) in [
        ("pinion.helix_angle", 0.0),
        ("pinion.cone_angle", 0.0),
        ("gear.helix_angle", 0.0),
        ("gear.cone_angle", 0.0),
        ("mesh.backlash0", p.mesh.backlash0),
        ("mesh.k_amp1", KS.k1),
        ("mesh.k_amp2", 0.0),
        ("mesh.k_amp3", 0.0),
        ("mesh.damping_ratio", KS.zeta),
        ("mesh.ste_amplitude", p.mesh.ste_amplitude),
        ("mesh.ste_phase", p.mesh.ste_phase),
        ("solver.rel_tol", p.solver.rel_tol),
        ("solver.abs_tol", p.solver.abs_tol),
        ("operating.speed", p.operating.speed),
        ("drive.torque", p.operating.drive_torque),
        ("load.torque", p.operating.load_torque),
        // The bodies of `Params::spur_harmonic`, given: with β = 0 the FMU's bodies from the
        // geometry would be the spur pair's, another system than the C reference's.
        ("pinion.mass", p.pinion.mass),
        ("pinion.inertia", p.pinion.inertia),
        ("gear.mass", p.gear.mass),
        ("gear.inertia", p.gear.inertia),
    ] {
        assert_eq!(inst.set_real(name, v), ok, "{name}");
    }
    assert_eq!(inst.set_integer("mesh.stiffness_model", 2), ok);
    for (name, v) in [
        ("model.friction", false),
        ("model.roughness", false),
        ("model.translational_dofs", false),
    ] {
        assert_eq!(inst.set_boolean(name, v), ok, "{name}");
    }
    // fmi2SetupExperiment's tolerance would override solver.rel_tol: none is given.
    inst.initialize(None);
    inst
}

/// The FMU through its C ABI: CPU s of the timed run (no output read), or x at every
/// communication point (mesh.dte read after each step, untimed); and x at the end.
fn through_abi(
    fmu: &common::Fmu,
    p: &Params,
    omega_n: f64,
    periods: usize,
    record: bool,
) -> (f64, Vec<f64>, f64) {
    let inst = fmu_instance(fmu, p);
    let ok = common::OK;
    let dte = [common::vr("mesh.dte")];
    let h = TAU / KS.omega / omega_n / PER_PERIOD as f64;
    let mut series = Vec::new();
    let start = Instant::now();
    let c0 = cpu_seconds(start);
    if record {
        series.reserve(periods * PER_PERIOD);
        for k in 0..periods * PER_PERIOD {
            assert_eq!(inst.do_step(k as f64 * h, h), ok);
            let (s, v) = inst.get_reals(&dte);
            assert_eq!(s, ok);
            series.push(v[0] / HALF_BACKLASH);
        }
    } else {
        for k in 0..periods * PER_PERIOD {
            assert_eq!(inst.do_step(k as f64 * h, h), ok);
        }
    }
    let cpu = cpu_seconds(start) - c0;
    (cpu, series, inst.get_real("mesh.dte") / HALF_BACKLASH)
}

/// x at every communication point of the Rust stepper (untimed).
fn stepper_series(p: &Params, omega_n: f64, periods: usize) -> Vec<f64> {
    let mut sim = Simulation::new(p.clone()).unwrap();
    let period = TAU / KS.omega / omega_n;
    (1..=periods * PER_PERIOD)
        .map(|k| {
            sim.advance_to(k as f64 * period / PER_PERIOD as f64)
                .unwrap();
            sim.outputs().mesh.dte / HALF_BACKLASH
        })
        .collect()
}

/// The largest |a − b| over the run.
fn max_error(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
}

/// The RMS of a − b over the run.
fn rms_error(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let sum: f64 = a.iter().zip(b).map(|(a, b)| (a - b) * (a - b)).sum();
    (sum / a.len() as f64).sqrt()
}

fn c_compile(dir: &Path) -> PathBuf {
    let exe = dir.join("dp5_ks");
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let src = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../..")).join("benches/c/dp5_ks.c");
    let built = Command::new(cc)
        .args(["-O2", "-o"])
        .arg(&exe)
        .arg(&src)
        .arg("-lm")
        .status()
        .expect("a C compiler (cc or $CC)");
    assert!(built.success());
    exe
}

fn main() {
    let periods: usize = std::env::var("BENCH_PERIODS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(20_000);
    let repeats: usize = std::env::var("BENCH_REPEATS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(3)
        .max(1);
    let (p, omega_n) = ks_params(RTOL, 1.0);
    let x0 = Simulation::new(p.clone()).unwrap().outputs().mesh.dte / HALF_BACKLASH;

    let dir = std::env::temp_dir().join(format!("beveloid-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let exe = c_compile(&dir);
    let out = dir.join("x.bin");
    let fmu = common::Fmu::load();

    let reference = c_run(
        &exe,
        x0,
        periods,
        REFERENCE_RTOL,
        REFERENCE_ATOL_FACTOR * REFERENCE_RTOL,
        Some(&out),
    )
    .series
    .unwrap();
    let c_looser = c_run(&exe, x0, periods, 10.0 * REFERENCE_RTOL, 1e-15, Some(&out))
        .series
        .unwrap();
    let (p_tight, _) = ks_params(REFERENCE_RTOL, REFERENCE_ATOL_FACTOR);
    let rust_tight = stepper_series(&p_tight, omega_n, periods);

    println!(
        "Kahraman-Singh setting (zeta {}, k1 {}, Omega {}, F_m {}, F_a {}), \
         rtol {RTOL:e}, {periods} mesh periods, {PER_PERIOD} communication points per period, \
         fastest of {repeats} alternating runs",
        KS.zeta, KS.k1, KS.omega, KS.mean_force, KS.alt_force
    );
    println!(
        "reference: the C solver at rtol {REFERENCE_RTOL:e}, atol {:e} b0; it differs from the C \
         solver at rtol {:e}, atol 1e-15 b0 by {:.2e} and from the Rust stepper at its \
         tolerances by {:.2e} (largest over every communication point, half backlashes)",
        REFERENCE_ATOL_FACTOR * REFERENCE_RTOL,
        10.0 * REFERENCE_RTOL,
        max_error(&c_looser, &reference),
        max_error(&rust_tight, &reference),
    );
    for (convention, factor) in [("atol = rtol b0", 1.0), ("atol = 1e-4 rtol b0", 1e-4)] {
        let (p, _) = ks_params(RTOL, factor);
        let (p_tighter, _) = ks_params(TIGHTER * RTOL, factor);
        let atol = factor * RTOL;
        let mut tighter_cpu = f64::INFINITY;
        let (mut c_cpu, mut rust_cpu, mut abi_cpu) = (f64::INFINITY, f64::INFINITY, f64::INFINITY);
        let mut c = None;
        let mut rust = None;
        let mut abi_end = f64::NAN;
        for _ in 0..repeats {
            let run = c_run(&exe, x0, periods, RTOL, atol, None);
            c_cpu = c_cpu.min(run.cpu);
            c = Some(run);
            let run = stepper(&p, omega_n, periods);
            rust_cpu = rust_cpu.min(run.0);
            rust = Some(run);
            let (cpu, _, end) = through_abi(&fmu, &p, omega_n, periods, false);
            abi_cpu = abi_cpu.min(cpu);
            abi_end = end;
            let (cpu, _, _) = through_abi(&fmu, &p_tighter, omega_n, periods, false);
            tighter_cpu = tighter_cpu.min(cpu);
        }
        let (c, rust) = (c.unwrap(), rust.unwrap());
        let c_series = c_run(&exe, x0, periods, RTOL, atol, Some(&out));
        assert_eq!(
            c_series.x_end.to_bits(),
            c.x_end.to_bits(),
            "the C outputs change its steps"
        );
        let c_series = c_series.series.unwrap();
        let (_, abi_series, abi_end_recorded) = through_abi(&fmu, &p, omega_n, periods, true);
        assert_eq!(
            abi_end_recorded.to_bits(),
            abi_end.to_bits(),
            "reading mesh.dte changes the FMU's steps"
        );
        let x_ref_end = *reference.last().unwrap();
        println!("\n{convention} (atol {atol:e} b0), both solvers");
        println!(
            "{:<24} {:>12} {:>9} {:>9} {:>9} {:>7} {:>10} {:>10} {:>10} {:>8}",
            "run",
            "periods/CPU s",
            "RHS/per",
            "steps/per",
            "rej/per",
            "ns/RHS",
            "max |err|",
            "RMS err",
            "end |err|",
            "ratio"
        );
        let n = periods as f64;
        let c_rate = n / c_cpu.max(1e-9);
        let row = |label: &str, cpu: f64, counts: [f64; 3], series: &[f64], end: f64| {
            let [evals, acc, rej] = counts;
            let rate = n / cpu.max(1e-9);
            println!(
                "{label:<24} {rate:>12.0} {:>9.1} {:>9.1} {:>9.1} {:>7.1} {:>10.2e} {:>10.2e} \
                 {:>10.2e} {:>8.3}",
                evals / n,
                (acc + rej) / n,
                rej / n,
                cpu * 1e9 / evals,
                max_error(series, &reference),
                rms_error(series, &reference),
                (end - x_ref_end).abs(),
                rate / c_rate
            );
        };
        row(
            "plain C DP5(4), 1 DOF",
            c_cpu,
            [c.evaluations, c.accepted, c.rejected],
            &c_series,
            c.x_end,
        );
        let rust_series = stepper_series(&p, omega_n, periods);
        row(
            "Rust stepper (direct)",
            rust_cpu,
            [rust.1, rust.2, rust.3],
            &rust_series,
            rust.4,
        );
        row(
            "FMU through the C ABI",
            abi_cpu,
            [rust.1, rust.2, rust.3],
            &abi_series,
            abi_end,
        );
        let (_, tighter_series, tighter_end) =
            through_abi(&fmu, &p_tighter, omega_n, periods, true);
        let counts = stepper(&p_tighter, omega_n, periods);
        row(
            "FMU, tolerances x 0.8",
            tighter_cpu,
            [counts.1, counts.2, counts.3],
            &tighter_series,
            tighter_end,
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
