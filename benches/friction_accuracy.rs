//! Accuracy of the tabulated split form of the Xu–Kahraman friction (issue 16): the full
//! default model integrated with the split form ([`GearPair`] as built) and with the law
//! evaluated in full at every contact ([`GearPair::with_exact_friction`]), both at the default
//! tolerance, against the solver's own error at that tolerance (the exact law at rtol 1e-10).
//! Prints, per case: the largest difference of the Poincaré points (dte and its rate once per
//! mesh period), and the RMS difference of the mesh force and of the friction force sampled 20
//! times per period, relative to their RMS. `cargo bench --bench friction_accuracy`;
//! BENCH_PERIODS sets the length (default 200 mesh periods).

use beveloid::dynamics::{GearPair, NDOF, NSTATE, THETA_G, THETA_P, TRANSLATIONS};
use beveloid::mesh;
use beveloid::params::Params;
use beveloid::simulation::Simulation;
use beveloid::solver::{Dopri5, Dopri5Options, Integrator, Tolerances};
use std::f64::consts::TAU;

const PER_PERIOD: usize = 20;

/// The stepper's tolerances (src/simulation/mod.rs `tolerances`) at rtol, atol.
fn tolerances(p: &Params, sys: &GearPair, rtol: f64, atol: f64) -> Tolerances<NSTATE> {
    let omega = p.operating.speed.max(10.0) * p.pinion.teeth as f64;
    let mut tol = Tolerances::uniform(rtol, atol);
    for &i in &TRANSLATIONS {
        tol.atol[NDOF + i] = atol * omega;
    }
    for i in [THETA_P, THETA_G] {
        let arm = sys.normal()[i].abs();
        tol.rtol[i] = 0.0;
        tol.rtol[NDOF + i] = 0.0;
        tol.atol[i] = atol / arm;
        tol.atol[NDOF + i] = atol * omega / arm;
    }
    tol
}

struct Record {
    poincare: Vec<[f64; 2]>,
    force: Vec<f64>,
    friction: Vec<f64>,
    evaluations: u64,
    /// Largest |μ_split − μ_exact| / μ_exact over the pairs, and |ΣF_f split − exact| / F_m,
    /// at the same states (the law alone, no trajectory effect), when a second law is given.
    same_state: [f64; 2],
}

fn run(
    p: &Params,
    sys: &GearPair,
    other: Option<&GearPair>,
    rtol: f64,
    atol: f64,
    periods: usize,
) -> Record {
    let period = TAU / (p.operating.speed * p.pinion.teeth as f64);
    let mut opts = Dopri5Options::new(rtol, atol, p.solver.max_step);
    opts.tol = tolerances(p, sys, rtol, atol);
    let mut ode = Dopri5::new(sys, 0.0, sys.initial_state(0.0), opts);
    let mut rec = Record {
        poincare: Vec::new(),
        force: Vec::new(),
        friction: Vec::new(),
        evaluations: 0,
        same_state: [0.0; 2],
    };
    for k in 1..=periods * PER_PERIOD {
        let t = k as f64 * period / PER_PERIOD as f64;
        while ode.time() < t {
            ode.step(sys, t).expect("integration");
        }
        let y = ode.interpolate(t);
        let m = sys.mesh_state(t, &y);
        if let Some(o) = other {
            let e = o.mesh_state(t, &y);
            for i in 0..m.sample.pairs_in_contact {
                if e.mu[i] > 0.0 {
                    let d = (m.mu[i] - e.mu[i]).abs() / e.mu[i];
                    rec.same_state[0] = rec.same_state[0].max(d);
                }
            }
            let d = (m.friction_force - e.friction_force).abs() / e.force.abs().max(1e-300);
            rec.same_state[1] = rec.same_state[1].max(d);
        }
        rec.force.push(m.force);
        rec.friction.push(m.friction_force);
        if k % PER_PERIOD == 0 {
            rec.poincare.push([m.delta, m.delta_rate]);
        }
    }
    rec.evaluations = ode.evaluations();
    rec
}

fn rms(v: &[f64]) -> f64 {
    (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt()
}

/// (largest Poincaré difference of dte / RMS dte, same for the rate, RMS force difference /
/// RMS force, RMS friction-force difference / RMS friction force).
fn compare(a: &Record, b: &Record) -> [f64; 4] {
    let dte: Vec<f64> = b.poincare.iter().map(|p| p[0]).collect();
    let rate: Vec<f64> = b.poincare.iter().map(|p| p[1]).collect();
    let max_diff = |j: usize| {
        a.poincare
            .iter()
            .zip(&b.poincare)
            .map(|(x, y)| (x[j] - y[j]).abs())
            .fold(0.0, f64::max)
    };
    let diff = |x: &[f64], y: &[f64]| -> Vec<f64> { x.iter().zip(y).map(|(a, b)| a - b).collect() };
    [
        max_diff(0) / rms(&dte),
        max_diff(1) / rms(&rate),
        rms(&diff(&a.force, &b.force)) / rms(&b.force),
        rms(&diff(&a.friction, &b.friction)) / rms(&b.friction),
    ]
}

fn main() {
    let periods: usize = std::env::var("BENCH_PERIODS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(200);
    println!(
        "{periods} mesh periods, Poincaré points once per period, forces {PER_PERIOD} times per period; \
         differences relative to the RMS of the reference"
    );
    println!(
        "{:<34} {:>12} {:>12} {:>12} {:>12} {:>10}",
        "case: run vs reference", "Poincaré dte", "dte rate", "mesh force", "friction", "RHS"
    );
    for (label, ra) in [
        ("default (Ra 0.2 um)", 0.2e-6),
        ("Ra 1.6 um (at the bound)", 1.6e-6),
    ] {
        let mut p = Params::default();
        p.pinion.ra = ra;
        p.gear.ra = ra;
        let sys = Simulation::new(p.clone()).unwrap().system().clone();
        let exact = GearPair::new(&p, mesh::build(&p).unwrap(), sys.friction().clone())
            .with_exact_friction();
        let (rtol, atol) = (p.solver.rel_tol, p.solver.abs_tol);
        let split = run(&p, &sys, Some(&exact), rtol, atol, periods);
        let full = run(&p, &exact, None, rtol, atol, periods);
        let (tight_rtol, tight_atol) = (1e-10, atol * 1e-3);
        let split_tight = run(&p, &sys, None, tight_rtol, tight_atol, periods);
        let tight = run(&p, &exact, None, tight_rtol, tight_atol, periods);
        let tighter = run(&p, &exact, None, 1e-11, tight_atol * 0.1, periods);
        println!(
            "{label}: at the same states, largest |mu_split/mu_exact - 1| {:.2e}, \
             largest |friction force difference| / |F_m| {:.2e}",
            split.same_state[0], split.same_state[1]
        );
        for (name, a, b) in [
            ("  split vs exact law, rtol 1e-10", &split_tight, &tight),
            ("  exact law rtol 1e-10 vs 1e-11", &tight, &tighter),
            ("  split vs exact law, rtol 1e-7", &split, &full),
            ("  exact law rtol 1e-7 vs 1e-10", &full, &tight),
            ("  split rtol 1e-7 vs exact 1e-10", &split, &tight),
        ] {
            let [d, r, f, fr] = compare(a, b);
            println!(
                "{name:<34} {d:>12.2e} {r:>12.2e} {f:>12.2e} {fr:>12.2e} {:>10}",
                a.evaluations
            );
        }
    }
}
