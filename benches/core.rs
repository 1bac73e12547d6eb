//! Core-dynamics benchmark: simulated seconds per CPU second and right-hand-side evaluations per
//! simulated second, for the default case, its harmonic-stiffness variant and the full model
//! without friction (which splits the full model's ratio into the roughness's evaluations and the
//! friction's cost per evaluation). Set BENCH_PERIODS
//! to change the run length (mesh periods), BENCH_CASE to run only the cases whose label
//! contains it (e.g. `BENCH_CASE=full` for a profile of the full model), BENCH_REPEATS the runs
//! of each case (default 3, the cases in turn; the fastest is printed). The full model's
//! accuracy is measured against the same run at rtol 1e-10, atol 1e-14 over BENCH_ACCURACY_PERIODS
//! mesh periods (default 200; 0 skips it): the largest DTE difference at the communication points
//! and the rejected share of the solver's steps.
//!
//! The full model's case can be moved off the defaults for work-against-accuracy studies
//! (docs/benchmarks.md): BENCH_RPM (pinion speed, rpm), BENCH_SEED (surface seed), BENCH_RA_SCALE
//! (both flanks' Ra times this), BENCH_CUTOFF (surface cut-off wavelength, m), BENCH_RTOL (rel_tol,
//! with abs_tol = rel_tol × L_tol, `Params::tolerance_length`, 1e-4 m for the default pair),
//! BENCH_ROUGHNESS=0, BENCH_FRICTION=0, BENCH_DRIVETRAIN=1; and BENCH_REFERENCE_RTOL the
//! reference's rel_tol (default 1e-10, its abs_tol × L_tol).

use beveloid::params::Params;
use beveloid::params::{SolverMethod, StiffnessModel};
use beveloid::simulation::{Method, Simulation};
use std::time::Instant;

#[path = "support/cpu_time.rs"]
mod cpu_time;
use cpu_time::cpu_seconds;

/// What one case measured: simulated s per CPU s, RHS evaluations per simulated s, CPU s per
/// RHS evaluation.
#[derive(Clone, Copy)]
struct Rate {
    per_cpu: f64,
    evaluations: f64,
    cost: f64,
}

/// Whether BENCH_CASE leaves the case `label` in.
fn selected(label: &str) -> bool {
    std::env::var("BENCH_CASE").map_or(true, |case| label.contains(case.as_str()))
}

/// One run of a case: its rate and the model and table build time (s).
fn run(params: Params, periods: f64) -> (Rate, f64) {
    let mesh_period = std::f64::consts::TAU / (params.operating.speed * params.pinion.teeth as f64);
    let start = Instant::now();
    let mut sim = Simulation::new(params).expect("valid parameters");
    let setup = start.elapsed().as_secs_f64();
    let c1 = cpu_seconds(start);
    let t_end = periods * mesh_period;
    let n = (periods * 16.0) as usize;
    for i in 1..=n {
        sim.advance_to(t_end * i as f64 / n as f64)
            .expect("integration");
    }
    let c2 = cpu_seconds(start);
    let cpu = (c2 - c1).max(1e-9);
    let rate = Rate {
        per_cpu: t_end / cpu,
        evaluations: sim.evaluations() as f64 / t_end,
        cost: cpu / sim.evaluations() as f64,
    };
    (rate, setup)
}

/// Every case's fastest of `repeats` runs, the cases run in turn within each repeat (so that a
/// change of the machine's speed during the bench reaches every case alike), printed one line a
/// case; None for a case BENCH_CASE leaves out.
fn bench_all(cases: &[(&str, Params)], periods: f64, repeats: usize) -> Vec<Option<Rate>> {
    let mut best: Vec<Option<(Rate, f64)>> = vec![None; cases.len()];
    for _ in 0..repeats {
        for ((label, params), slot) in cases.iter().zip(best.iter_mut()) {
            if !selected(label) {
                continue;
            }
            let (rate, setup) = run(params.clone(), periods);
            if slot.map_or(true, |(b, _)| rate.per_cpu > b.per_cpu) {
                *slot = Some((rate, setup));
            }
        }
    }
    for ((label, _), slot) in cases.iter().zip(&best) {
        if let Some((rate, setup)) = slot {
            println!(
                "{label:<28} model and table build {:>7.1} ms | {:>8.4} simulated s per CPU s | {:>10.0} RHS evaluations per simulated s | {:>7.0} ns per RHS",
                setup * 1e3,
                rate.per_cpu,
                rate.evaluations,
                rate.cost * 1e9
            );
        }
    }
    best.into_iter().map(|b| b.map(|(rate, _)| rate)).collect()
}

/// The machine the absolute figures are of: processor, cores and load.
fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| std::env::consts::ARCH.to_string());
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    let load = std::fs::read_to_string("/proc/loadavg")
        .ok()
        .and_then(|s| s.split_whitespace().next().map(str::to_string))
        .unwrap_or_else(|| "?".into());
    format!("{cpu}, {cores} cores, load average {load}")
}

/// The DTE at 16 communication points per mesh period over `periods` mesh periods, and the
/// accepted and rejected steps of the adaptive solver.
fn dte_run(params: Params, periods: f64) -> (Vec<f64>, u64, u64) {
    let mesh_period = std::f64::consts::TAU / (params.operating.speed * params.pinion.teeth as f64);
    let mut sim = Simulation::new(params).expect("valid parameters");
    let n = (periods * 16.0) as usize;
    let dte = (1..=n)
        .map(|i| {
            sim.advance_to(periods * mesh_period * i as f64 / n as f64)
                .expect("integration");
            sim.outputs().mesh.dte
        })
        .collect();
    let (accepted, rejected) = match sim.method() {
        Method::Dopri5(d) => (d.accepted, d.rejected),
        _ => (0, 0),
    };
    (dte, accepted, rejected)
}

/// Accuracy of `params` against the same run at rtol 1e-10, atol 1e-14 (or BENCH_REFERENCE_RTOL).
fn accuracy(label: &str, params: Params, periods: f64) {
    if periods <= 0.0 {
        return;
    }
    if !selected(label) {
        return;
    }
    let mut tight = params.clone();
    let reference_rtol = env_number("BENCH_REFERENCE_RTOL").unwrap_or(1e-10);
    tight.solver.rel_tol = reference_rtol;
    tight.solver.abs_tol = reference_rtol * tight.tolerance_length();
    let (reference, ..) = dte_run(tight, periods);
    let (dte, accepted, rejected) = dte_run(params, periods);
    let (lo, hi) = reference
        .iter()
        .fold((f64::MAX, f64::MIN), |(lo, hi), &x| (lo.min(x), hi.max(x)));
    let err = dte
        .iter()
        .zip(&reference)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    println!(
        "{label:<28} accuracy over {periods} mesh periods against rtol {reference_rtol:e}: max |DTE - DTE_ref| {:.2e} m = {:.2e} of the DTE range | {:.1} % of the steps rejected",
        err,
        err / (hi - lo),
        100.0 * rejected as f64 / (accepted + rejected).max(1) as f64
    );
}

/// The BENCH_* variables that move the full model's case off the defaults.
const OVERRIDES: [&str; 9] = [
    "BENCH_RPM",
    "BENCH_SEED",
    "BENCH_RA_SCALE",
    "BENCH_CUTOFF",
    "BENCH_RTOL",
    "BENCH_ROUGHNESS",
    "BENCH_FRICTION",
    "BENCH_DRIVETRAIN",
    "BENCH_REFERENCE_RTOL",
];

/// An environment variable parsed as a number, if set.
fn env_number(name: &str) -> Option<f64> {
    std::env::var(name).ok().map(|v| {
        v.parse()
            .unwrap_or_else(|_| panic!("{name} = {v:?} is not a number"))
    })
}

/// The full model's parameters: the defaults, moved by the BENCH_* overrides of the header.
fn full_model() -> Params {
    let mut p = Params::default();
    if let Some(rpm) = env_number("BENCH_RPM") {
        p.operating.speed = rpm * std::f64::consts::PI / 30.0;
    }
    if let Some(seed) = env_number("BENCH_SEED") {
        p.surface.seed = seed as u64;
    }
    if let Some(k) = env_number("BENCH_RA_SCALE") {
        p.pinion.ra *= k;
        p.gear.ra *= k;
    }
    if let Some(cutoff) = env_number("BENCH_CUTOFF") {
        p.surface.cutoff_wavelength = cutoff;
    }
    if let Some(rtol) = env_number("BENCH_RTOL") {
        p.solver.rel_tol = rtol;
        p.solver.abs_tol = rtol * p.tolerance_length();
    }
    if env_number("BENCH_ROUGHNESS") == Some(0.0) {
        p.model.roughness = false;
    }
    if env_number("BENCH_FRICTION") == Some(0.0) {
        p.model.friction = false;
    }
    if env_number("BENCH_DRIVETRAIN") == Some(1.0) {
        p.model.drive_mode = beveloid::params::DriveMode::Drivetrain;
    }
    p
}

fn main() {
    let periods: f64 = std::env::var("BENCH_PERIODS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(2000.0);
    println!("{periods} mesh periods at the default operating point (2500 rpm), outputs every 1/16 mesh period");
    println!("machine: {}", machine());
    let overrides: Vec<String> = OVERRIDES
        .iter()
        .filter_map(|k| std::env::var(k).ok().map(|v| format!("{k}={v}")))
        .collect();
    if !overrides.is_empty() {
        println!("full model moved off the defaults: {}", overrides.join(" "));
    }
    let repeats = env_number("BENCH_REPEATS").map_or(3, |r| r.max(1.0) as usize);
    println!("each case the fastest of {repeats} runs, the cases in turn (BENCH_REPEATS)");
    let mut harmonic = Params::default();
    harmonic.mesh.stiffness_model = StiffnessModel::Harmonic;
    harmonic.model.roughness = false;
    harmonic.model.friction = false;
    let mut rk4 = harmonic.clone();
    rk4.solver.method = SolverMethod::Rk4;
    let mut pe = Params::default();
    pe.model.roughness = false;
    pe.model.friction = false;
    let mut pe_friction = pe.clone();
    pe_friction.model.friction = true;
    let mut rough = full_model();
    rough.model.friction = false;
    let cases = [
        ("harmonic stiffness (core)", harmonic),
        ("harmonic stiffness, RK4", rk4),
        ("potential-energy stiffness", pe),
        ("PE stiffness + friction", pe_friction),
        ("full model (PE+rough+fric)", full_model()),
        ("PE + roughness, no friction", rough),
    ];
    let rates = bench_all(&cases, periods, repeats);
    let (cheap, smooth, friction, full, rough) = (rates[0], rates[2], rates[3], rates[4], rates[5]);
    // Ratios of simulated s per CPU s within this run: they carry over between machines, the
    // absolute rates above do not.
    let ratio = |label: &str, a: Option<Rate>, b: Option<Rate>| {
        if let (Some(a), Some(b)) = (a, b) {
            println!("ratio {label:<46} {:>6.3}", a.per_cpu / b.per_cpu);
        }
    };
    ratio("PE smooth / harmonic smooth", smooth, cheap);
    ratio("PE + friction / PE smooth", friction, smooth);
    ratio("full model / PE smooth", full, smooth);
    ratio("full model / harmonic smooth", full, cheap);
    // The full model's ratio as (evaluations of the smooth model / its own) × (cost of one
    // smooth evaluation / one of its own); without friction it is what the roughness's step
    // count alone leaves, the bound of any cheaper friction at today's evaluations.
    ratio("PE + roughness, no friction / PE smooth", rough, smooth);
    if let (Some(f), Some(s)) = (full, smooth) {
        println!(
            "full model / PE smooth = {:.3} (evaluations) x {:.3} (cost per evaluation)",
            s.evaluations / f.evaluations,
            s.cost / f.cost
        );
    }
    let accuracy_periods: f64 = std::env::var("BENCH_ACCURACY_PERIODS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(200.0);
    accuracy("full model (PE+rough+fric)", full_model(), accuracy_periods);
}
