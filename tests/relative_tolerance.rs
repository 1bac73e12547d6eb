//! What the torsional-only model's tolerances control (issue 27): its error norm measures the
//! mesh's relative displacement δ_q = V_θp θ_p + V_θg θ_g and its rate with `abs_tol` +
//! `rel_tol`·|·| (and the rigid-body rotation with `abs_tol`), so that with an absolute
//! tolerance far below `rel_tol`·b₀ the relative tolerance holds the dynamic transmission error,
//! as it does for a solver of the single relative coordinate. Checked in the Kahraman–Singh
//! setting against that equation solved here by a fixed-step RK4, independently of the crate's
//! solvers.

use beveloid::params::{KahramanSingh, Params};
use beveloid::simulation::Simulation;
use std::f64::consts::TAU;

const KS: KahramanSingh = KahramanSingh::REDUCED_MODEL;
const HALF_BACKLASH: f64 = 50e-6;
const PERIODS: usize = 300;
const PER_PERIOD: usize = 20;

/// The torsional-only spur pair in the Kahraman–Singh setting ([`Params::kahraman_singh`], as
/// `benches/reduced_models.rs`) at the tolerances given, and ω_n (rad/s), the time scale
/// τ = ω_n t.
fn ks_params(rel_tol: f64, abs_tol: f64) -> (Params, f64) {
    let (mut p, omega_n) = Params::kahraman_singh(&KS, HALF_BACKLASH);
    p.solver.rel_tol = rel_tol;
    p.solver.abs_tol = abs_tol;
    (p, omega_n)
}

/// x'' + 2ζx' + (1 − k₁cos Ωτ) g(x) = F_m + F_a Ω² cos Ωτ by classical RK4 at the step `dtau`,
/// x at every communication point, from x(0) = x0, x'(0) = 0.
fn kahraman_singh(x0: f64, dtau: f64) -> Vec<f64> {
    let accel = |tau: f64, x: f64, v: f64| {
        let g = if x > 1.0 {
            x - 1.0
        } else if x < -1.0 {
            x + 1.0
        } else {
            0.0
        };
        let c = libm::cos(KS.omega * tau);
        KS.mean_force + KS.alt_force * KS.omega * KS.omega * c
            - 2.0 * KS.zeta * v
            - (1.0 - KS.k1 * c) * g
    };
    let period = TAU / KS.omega;
    let (mut tau, mut x, mut v) = (0.0, x0, 0.0);
    (1..=PERIODS * PER_PERIOD)
        .map(|k| {
            let target = k as f64 * period / PER_PERIOD as f64;
            while tau < target - 1e-12 {
                let h = dtau.min(target - tau);
                let (k1x, k1v) = (v, accel(tau, x, v));
                let (k2x, k2v) = (
                    v + 0.5 * h * k1v,
                    accel(tau + 0.5 * h, x + 0.5 * h * k1x, v + 0.5 * h * k1v),
                );
                let (k3x, k3v) = (
                    v + 0.5 * h * k2v,
                    accel(tau + 0.5 * h, x + 0.5 * h * k2x, v + 0.5 * h * k2v),
                );
                let (k4x, k4v) = (v + h * k3v, accel(tau + h, x + h * k3x, v + h * k3v));
                x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
                v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
                tau += h;
            }
            x
        })
        .collect()
}

/// (largest |x − x_ref| over every communication point, in half backlashes; evaluations).
fn run(rel_tol: f64, abs_tol: f64, reference: &[f64]) -> (f64, u64) {
    let (p, omega_n) = ks_params(rel_tol, abs_tol);
    let mut sim = Simulation::new(p).unwrap();
    let period = TAU / KS.omega / omega_n;
    let mut worst = 0.0f64;
    for (k, x_ref) in (1..=PERIODS * PER_PERIOD).zip(reference) {
        sim.advance_to(k as f64 * period / PER_PERIOD as f64)
            .unwrap();
        worst = worst.max((sim.outputs().mesh.dte / HALF_BACKLASH - x_ref).abs());
    }
    (worst, sim.evaluations())
}

#[test]
fn the_relative_tolerance_holds_the_mesh_deflection_below_a_tight_absolute_one() {
    let (p, _) = ks_params(1e-7, 1e-7 * HALF_BACKLASH);
    let x0 = Simulation::new(p).unwrap().outputs().mesh.dte / HALF_BACKLASH;
    // RK4 at 1/4000 of a period: its own error is far below the errors compared (it agrees
    // with the same RK4 at half the step to 4.9e-8 half backlashes).
    let reference = kahraman_singh(x0, TAU / KS.omega / 4000.0);
    let b = HALF_BACKLASH;
    // abs_tol 10⁴ times below rel_tol·b₀: the relative tolerance is what holds δ.
    let (tight_7, evals_7) = run(1e-7, 1e-11 * b, &reference);
    let (tight_6, evals_6) = run(1e-6, 1e-10 * b, &reference);
    let (loose_7, loose_evals_7) = run(1e-7, 1e-7 * b, &reference);
    // Measured: rtol 1e-7 at abs_tol 1e-11 b₀ is 1.2e-5 b₀ off with 1.5x the evaluations of
    // abs_tol 1e-7 b₀ (5.5e-5 b₀ off); rtol 1e-6 at 1e-10 b₀ 6.5e-5 b₀ with 0.69x. Before the
    // relative coordinates, the angles held δ to abs_tol alone: 5.2e-8 b₀ off (the reference's
    // own error) at 4.3x the evaluations of abs_tol 1e-7 b₀ (1.2e-4 b₀ off).
    assert!(
        tight_7 < loose_7,
        "the tighter abs_tol less accurate: {tight_7:e} against {loose_7:e}"
    );
    assert!(
        (evals_7 as f64) < 2.0 * loose_evals_7 as f64,
        "abs_tol 1e-11 b0 costs {evals_7} evaluations against {loose_evals_7} at 1e-7 b0: \
         δ is held to abs_tol, not to rel_tol"
    );
    assert!(
        tight_7 > 1e-2 * loose_7,
        "abs_tol 1e-11 b0 is {tight_7:e} b0 off against {loose_7:e}: held to abs_tol"
    );
    // The error follows rel_tol: 10x rel_tol, several times the error, fewer evaluations.
    assert!(
        tight_6 > 3.0 * tight_7 && evals_6 < evals_7,
        "rel_tol 1e-6: {tight_6:e} b0, {evals_6} evaluations; 1e-7: {tight_7:e}, {evals_7}"
    );
    // And stays of the order the same tolerances give the C solver of benches/c/dp5_ks.c (over
    // the 20 000 periods of benches/reduced_models.rs: 3.2e-5 b₀ at rtol 1e-7, 1e-11 b₀).
    assert!(tight_7 < 1e-4, "{tight_7:e}");
}
