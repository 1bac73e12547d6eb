//! Core-dynamics benchmark: simulated seconds per CPU second and right-hand-side evaluations per
//! simulated second, for the default case and its harmonic-stiffness variant. Set BENCH_PERIODS
//! to change the run length (mesh periods), BENCH_CASE to run only the cases whose label
//! contains it (e.g. `BENCH_CASE=full` for a profile of the full model). The full model's
//! accuracy is measured against the same run at rtol 1e-10, atol 1e-14 over BENCH_ACCURACY_PERIODS
//! mesh periods (default 200; 0 skips it): the largest DTE difference at the communication points
//! and the rejected share of the solver's steps.

use beveloid_gear::params::Params;
use beveloid_gear::params::{SolverMethod, StiffnessModel};
use beveloid_gear::stepper::{Method, Simulation};
use std::time::Instant;

#[path = "support/cpu_time.rs"]
mod cpu_time;
use cpu_time::cpu_seconds;

fn bench(label: &str, params: Params, periods: f64) {
    if let Ok(case) = std::env::var("BENCH_CASE") {
        if !label.contains(case.as_str()) {
            return;
        }
    }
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
    println!(
        "{label:<28} model and table build {:>7.1} ms | {:>8.4} simulated s per CPU s | {:>10.0} RHS evaluations per simulated s | {:>7.0} ns per RHS",
        setup * 1e3,
        t_end / cpu,
        sim.evaluations() as f64 / t_end,
        cpu * 1e9 / sim.evaluations() as f64
    );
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

/// Accuracy of `params` against the same run at rtol 1e-10, atol 1e-14.
fn accuracy(label: &str, params: Params, periods: f64) {
    if periods <= 0.0 {
        return;
    }
    if let Ok(case) = std::env::var("BENCH_CASE") {
        if !label.contains(case.as_str()) {
            return;
        }
    }
    let mut tight = params.clone();
    tight.solver.rel_tol = 1e-10;
    tight.solver.abs_tol = 1e-14;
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
        "{label:<28} accuracy over {periods} mesh periods against rtol 1e-10: max |DTE - DTE_ref| {:.2e} m = {:.2e} of the DTE range | {:.1} % of the steps rejected",
        err,
        err / (hi - lo),
        100.0 * rejected as f64 / (accepted + rejected).max(1) as f64
    );
}

fn main() {
    let periods: f64 = std::env::var("BENCH_PERIODS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(2000.0);
    println!("{periods} mesh periods at the default operating point (2500 rpm), outputs every 1/16 mesh period");
    let mut harmonic = Params::default();
    harmonic.mesh.stiffness_model = StiffnessModel::Harmonic;
    harmonic.model.roughness = false;
    harmonic.model.friction = false;
    bench("harmonic stiffness (core)", harmonic.clone(), periods);
    let mut rk4 = harmonic.clone();
    rk4.solver.method = SolverMethod::Rk4;
    bench("harmonic stiffness, RK4", rk4, periods);
    let mut pe = Params::default();
    pe.model.roughness = false;
    pe.model.friction = false;
    bench("potential-energy stiffness", pe.clone(), periods);
    pe.model.friction = true;
    bench("PE stiffness + friction", pe, periods);
    bench("full model (PE+rough+fric)", Params::default(), periods);
    let accuracy_periods: f64 = std::env::var("BENCH_ACCURACY_PERIODS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(200.0);
    accuracy(
        "full model (PE+rough+fric)",
        Params::default(),
        accuracy_periods,
    );
}
