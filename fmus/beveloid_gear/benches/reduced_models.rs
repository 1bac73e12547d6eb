//! The reduced model against the limit of what an integrator can do on its motion: the
//! torsional-only, spur, harmonic-stiffness pair without roughness or friction in its
//! Kahraman–Singh setting (ζ = 0.05, k₁ = 0.2, Ω = 1, F_m = 0.1, F_a = 0.05, rtol 1e-8),
//! run three ways in one process and compared with a plain C Dormand–Prince 5(4) that
//! integrates the same motion as one relative coordinate (`benches/c/dp5_ks.c`, compiled here
//! with `cc -O2`):
//!
//! - the FMU through its C ABI (the built cdylib, loaded with libloading), communicating
//!   20 times per mesh period;
//! - the Rust stepper (`Simulation::advance_to`) at the same communication points;
//! - the C reference, at the same tolerance (and at 1e-12 for the accuracy reference).
//!
//! Prints mesh periods per CPU s, right-hand-side evaluations per period, ns per evaluation,
//! the accuracy reached (the end point of the run against the tight reference, in units of the
//! half backlash) and the ratios; then, since one end point samples the error of the last few
//! periods only (the damped motion forgets older errors), the Rust stepper's largest and RMS
//! error over every communication point of the first 2000 periods against itself at rtol 1e-12. `cargo bench --bench reduced_models`; BENCH_PERIODS sets the
//! length (default 20000 mesh periods).

#[path = "../tests/common/mod.rs"]
mod common;
#[path = "../../../benches/support/cpu_time.rs"]
mod cpu_time;

use beveloid::params::Params;
use beveloid::simulation::Simulation;
use cpu_time::cpu_seconds;
use std::f64::consts::{PI, TAU};
use std::path::Path;
use std::process::Command;
use std::time::Instant;

const ZETA: f64 = 0.05;
const K1: f64 = 0.2;
const OMEGA: f64 = 1.0;
const F_MEAN: f64 = 0.1;
const F_ALT: f64 = 0.05;
const RTOL: f64 = 1e-8;
const HALF_BACKLASH: f64 = 50e-6;
const PER_PERIOD: usize = 20;

/// The Kahraman–Singh setting of the gear model (as in `tests/dynamics_limits.rs`) and ω_n
/// (rad/s), the time scale τ = ω_n t.
fn ks_params() -> (Params, f64) {
    let mut p = Params::spur_harmonic();
    p.model.translational_dofs = false;
    p.mesh.backlash0 = HALF_BACKLASH;
    p.mesh.k_amp = [K1, 0.0, 0.0];
    p.mesh.damping_ratio = ZETA;
    p.mesh.ste_amplitude = F_ALT * HALF_BACKLASH;
    p.mesh.ste_phase = PI / 2.0;
    p.solver.rel_tol = RTOL;
    p.solver.abs_tol = RTOL * HALF_BACKLASH;
    let rb = |teeth: u32| {
        p.mesh.normal_module * teeth as f64 / 2.0 * libm::cos(p.mesh.normal_pressure_angle)
    };
    let (rbp, rbg) = (rb(p.pinion.teeth), rb(p.gear.teeth));
    let m_e = 1.0 / (rbp * rbp / p.pinion.inertia + rbg * rbg / p.gear.inertia);
    let omega_n = (p.mesh.k_mean / m_e).sqrt();
    p.operating.speed = OMEGA * omega_n / p.pinion.teeth as f64;
    let force = F_MEAN * p.mesh.k_mean * HALF_BACKLASH;
    p.operating.drive_torque = force * rbp;
    p.operating.load_torque = force * rbg;
    (p, omega_n)
}

struct Run {
    label: &'static str,
    cpu: f64,
    evaluations: Option<f64>,
    x_end: f64,
}

/// The C reference: compiled once, run at a tolerance; (CPU s, evaluations, x at the end).
fn c_reference(exe: &Path, x0: f64, periods: usize, rtol: f64) -> (f64, f64, f64) {
    let out = Command::new(exe)
        .args([ZETA, K1, OMEGA, F_MEAN, F_ALT, x0].map(|v| format!("{v:e}")))
        .arg(periods.to_string())
        .args([rtol, rtol].map(|v| format!("{v:e}")))
        .output()
        .expect("run the C reference");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Vec<f64> = String::from_utf8_lossy(&out.stdout)
        .split_whitespace()
        .map(|s| s.parse().unwrap())
        .collect();
    (v[1], v[2], v[4])
}

fn stepper(p: &Params, omega_n: f64, periods: usize) -> Run {
    let mut sim = Simulation::new(p.clone()).unwrap();
    let period = TAU / OMEGA / omega_n;
    let start = Instant::now();
    let c0 = cpu_seconds(start);
    for k in 1..=periods * PER_PERIOD {
        sim.advance_to(k as f64 * period / PER_PERIOD as f64)
            .unwrap();
    }
    let cpu = cpu_seconds(start) - c0;
    Run {
        label: "Rust stepper (direct)",
        cpu,
        evaluations: Some(sim.evaluations() as f64),
        x_end: sim.outputs().mesh.dte / HALF_BACKLASH,
    }
}

/// DTE / half backlash at every communication point of `periods` mesh periods, at `rtol`.
fn dte_series(p: &Params, omega_n: f64, periods: usize, rtol: f64) -> Vec<f64> {
    let mut p = p.clone();
    p.solver.rel_tol = rtol;
    p.solver.abs_tol = rtol * HALF_BACKLASH;
    let mut sim = Simulation::new(p).unwrap();
    let period = TAU / OMEGA / omega_n;
    (1..=periods * PER_PERIOD)
        .map(|k| {
            sim.advance_to(k as f64 * period / PER_PERIOD as f64)
                .unwrap();
            sim.outputs().mesh.dte / HALF_BACKLASH
        })
        .collect()
}

fn through_abi(fmu: &common::Fmu, p: &Params, omega_n: f64, periods: usize) -> Run {
    let inst = fmu.instance("bench", false);
    let ok = common::OK;
    for (name, v) in [
        ("pinion.helix_angle", 0.0),
        ("pinion.cone_angle", 0.0),
        ("gear.helix_angle", 0.0),
        ("gear.cone_angle", 0.0),
        ("mesh.backlash0", p.mesh.backlash0),
        ("mesh.k_amp1", K1),
        ("mesh.k_amp2", 0.0),
        ("mesh.k_amp3", 0.0),
        ("mesh.damping_ratio", ZETA),
        ("mesh.ste_amplitude", p.mesh.ste_amplitude),
        ("mesh.ste_phase", p.mesh.ste_phase),
        ("solver.rel_tol", RTOL),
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
    let h = TAU / OMEGA / omega_n / PER_PERIOD as f64;
    let start = Instant::now();
    let c0 = cpu_seconds(start);
    for k in 0..periods * PER_PERIOD {
        assert_eq!(inst.do_step(k as f64 * h, h), ok);
    }
    let cpu = cpu_seconds(start) - c0;
    Run {
        label: "FMU through the C ABI",
        cpu,
        evaluations: None,
        x_end: inst.get_real("mesh.dte") / HALF_BACKLASH,
    }
}

fn main() {
    let periods: usize = std::env::var("BENCH_PERIODS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(20_000);
    let (p, omega_n) = ks_params();
    let x0 = Simulation::new(p.clone()).unwrap().outputs().mesh.dte / HALF_BACKLASH;

    let dir = std::env::temp_dir().join(format!("beveloid-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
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

    let (_, _, x_exact) = c_reference(&exe, x0, periods, 1e-12);
    let (c_cpu, c_evals, c_x) = c_reference(&exe, x0, periods, RTOL);
    let fmu = common::Fmu::load();
    let direct = stepper(&p, omega_n, periods);
    let abi = through_abi(&fmu, &p, omega_n, periods);
    let _ = std::fs::remove_dir_all(&dir);

    println!(
        "Kahraman-Singh setting (zeta {ZETA}, k1 {K1}, Omega {OMEGA}, F_m {F_MEAN}, F_a {F_ALT}), \
         rtol {RTOL:e}, {periods} mesh periods, {PER_PERIOD} communication points per period"
    );
    println!(
        "{:<24} {:>16} {:>14} {:>10} {:>22}",
        "run", "periods per CPU s", "RHS per period", "ns per RHS", "|x_end - x_exact|"
    );
    let c_rate = periods as f64 / c_cpu.max(1e-9);
    let row = |label: &str, cpu: f64, evals: Option<f64>, x: f64| {
        let rate = periods as f64 / cpu.max(1e-9);
        let per_period = evals.map_or("-".to_string(), |e| format!("{:.1}", e / periods as f64));
        let ns = evals.map_or("-".to_string(), |e| format!("{:.0}", cpu * 1e9 / e));
        println!(
            "{label:<24} {rate:>16.0} {per_period:>14} {ns:>10} {:>22.3e}   ratio to C {:.3}",
            (x - x_exact).abs(),
            rate / c_rate
        );
    };
    row("plain C DP5(4), 1 DOF", c_cpu, Some(c_evals), c_x);
    for r in [&direct, &abi] {
        row(
            r.label,
            r.cpu,
            r.evaluations.or(direct.evaluations),
            r.x_end,
        );
    }
    let n = periods.min(2000);
    let run = dte_series(&p, omega_n, n, RTOL);
    let tight = dte_series(&p, omega_n, n, 1e-12);
    let errors: Vec<f64> = run.iter().zip(&tight).map(|(a, b)| (a - b).abs()).collect();
    let max = errors.iter().cloned().fold(0.0, f64::max);
    let rms = (errors.iter().map(|e| e * e).sum::<f64>() / errors.len() as f64).sqrt();
    println!(
        "Rust stepper at every communication point of the first {n} periods against rtol 1e-12: \
         largest |x - x_tight| {max:.3e}, RMS {rms:.3e}"
    );
}
