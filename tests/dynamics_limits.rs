//! The 8-DOF model against independent solutions (docs/model.md §7): the Kahraman–Singh single-DOF
//! limit solved by a separate integrator written here, the linear frequency response solved as a
//! complex linear system, and energy conservation.

use beveloid::dynamics::{State, NDOF, THETA_P};
use beveloid::params::DriveMode;
use beveloid::params::{KahramanSingh, Params};
use beveloid::simulation::Simulation;
use nalgebra::{Complex, DMatrix, DVector};
use std::f64::consts::{PI, TAU};

/// A spur pair (β = δ = 0) with harmonic stiffness and STE, no friction and no roughness.
fn spur_harmonic() -> Params {
    let mut p = Params::spur_harmonic();
    p.solver.rel_tol = 1e-10;
    p.solver.abs_tol = 1e-15;
    p
}

/// The default crossed beveloid (helix and cone angles, all 8 DOFs) made linear: constant
/// stiffness, no backlash.
fn beveloid_linear() -> Params {
    let d = Params::default();
    let mut p = spur_harmonic();
    for (g, dg) in [(&mut p.pinion, &d.pinion), (&mut p.gear, &d.gear)] {
        g.helix_angle = dg.helix_angle;
        g.cone_angle = dg.cone_angle;
    }
    p.mesh.backlash0 = 0.0;
    p.mesh.k_amp = [0.0; 3];
    p
}

/// The Kahraman–Singh equation x'' + 2ζx' + (1 − k₁cos Ωτ) g(x) = F_m + F_a Ω² cos Ωτ, solved
/// with classical RK4 at a fixed small step, independently of the crate's solvers.
trait Reference {
    /// x''(τ) at x, x'.
    fn accel(&self, tau: f64, x: f64, v: f64) -> f64;
    /// x(τ) at the sample times, from x(0) = x0, x'(0) = 0.
    fn solve(&self, x0: f64, samples: &[f64], dtau: f64) -> Vec<f64>;
}

impl Reference for KahramanSingh {
    fn accel(&self, tau: f64, x: f64, v: f64) -> f64 {
        let g = if x > 1.0 {
            x - 1.0
        } else if x < -1.0 {
            x + 1.0
        } else {
            0.0
        };
        let w = self.omega;
        self.mean_force + self.alt_force * w * w * (w * tau).cos()
            - 2.0 * self.zeta * v
            - (1.0 - self.k1 * (w * tau).cos()) * g
    }

    fn solve(&self, x0: f64, samples: &[f64], dtau: f64) -> Vec<f64> {
        let (mut tau, mut x, mut v) = (0.0, x0, 0.0);
        let mut out = Vec::with_capacity(samples.len());
        for &ts in samples {
            while tau < ts - 1e-12 {
                let h = dtau.min(ts - tau);
                let k1x = v;
                let k1v = self.accel(tau, x, v);
                let k2x = v + 0.5 * h * k1v;
                let k2v = self.accel(tau + 0.5 * h, x + 0.5 * h * k1x, v + 0.5 * h * k1v);
                let k3x = v + 0.5 * h * k2v;
                let k3v = self.accel(tau + 0.5 * h, x + 0.5 * h * k2x, v + 0.5 * h * k2v);
                let k4x = v + h * k3v;
                let k4v = self.accel(tau + h, x + h * k3x, v + h * k3v);
                x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
                v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
                tau += h;
            }
            out.push(x);
        }
        out
    }
}

/// Runs the 8-DOF model in its Kahraman–Singh limit and the reference equation, and compares the
/// nondimensional dte point by point over the last `compare` forcing periods. Returns the fraction
/// of samples in which the teeth were separated.
fn kahraman_singh_case(ks: KahramanSingh, periods: usize, compare: usize) -> f64 {
    let b = 50e-6;
    let (mut p, omega_n) = Params::kahraman_singh(&ks, b);
    // The tolerances of this file's spur pair.
    p.solver = spur_harmonic().solver;

    let mut sim = Simulation::new(p).unwrap();
    let x0 = sim.outputs().mesh.dte / b;
    let period = TAU / ks.omega;
    let per_period = 64;
    let samples: Vec<f64> = ((periods - compare) * per_period..=periods * per_period)
        .map(|i| i as f64 * period / per_period as f64)
        .collect();
    let reference = ks.solve(x0, &samples, period / 4000.0);
    let (mut worst, mut separated) = (0.0f64, 0);
    for (tau, x_ref) in samples.iter().zip(&reference) {
        sim.advance_to(tau / omega_n).unwrap();
        let o = sim.outputs();
        worst = worst.max((o.mesh.dte / b - x_ref).abs());
        if o.mesh.contact == 0 {
            separated += 1;
        }
    }
    let amplitude = reference.iter().cloned().fold(f64::MIN, f64::max)
        - reference.iter().cloned().fold(f64::MAX, f64::min);
    assert!(
        worst < 1e-4 * amplitude.max(1.0),
        "8-DOF model and Kahraman–Singh reference differ by {worst} (amplitude {amplitude})"
    );
    separated as f64 / samples.len() as f64
}

#[test]
fn kahraman_singh_limit_period_one_without_impacts() {
    let separated = kahraman_singh_case(
        KahramanSingh {
            zeta: 0.05,
            k1: 0.2,
            omega: 0.6,
            mean_force: 0.5,
            alt_force: 0.1,
        },
        150,
        20,
    );
    assert_eq!(separated, 0.0, "this case must stay in contact");
}

#[test]
fn kahraman_singh_limit_with_tooth_separation() {
    let separated = kahraman_singh_case(
        KahramanSingh {
            zeta: 0.05,
            k1: 0.2,
            omega: 0.8,
            mean_force: 0.1,
            alt_force: 0.1,
        },
        150,
        20,
    );
    assert!(
        separated > 0.05,
        "this case must separate (impacts), got {separated}"
    );
}

/// Linear limit: no backlash, constant k, harmonic STE, all 8 DOFs. The steady state of the
/// simulation equals the frequency response (K + kVVᵀ − Ω²M + iΩ(C + c_m VVᵀ)) Q = V(k + iΩc_m)E.
#[test]
fn linear_limit_matches_the_analytic_frequency_response() {
    let mut p = beveloid_linear();
    p.mesh.ste_amplitude = 5e-6;
    p.mesh.ste_phase = 0.0;
    p.solver.rel_tol = 1e-9;
    p.solver.abs_tol = 1e-14;
    for rpm in [900.0, 2500.0, 4000.0] {
        p.operating.speed = rpm * PI / 30.0;
        let mut sim = Simulation::new(p.clone()).unwrap();
        let sys = sim.system().clone();
        let omega = p.operating.speed * p.pinion.teeth as f64;
        // Analytic amplitude of δ.
        let v = DVector::from_row_slice(sys.normal());
        let (k, cm) = (p.mesh.k_mean, sys.mesh_damping());
        let (bp, bg) = (p.pinion.body(&p.mesh), p.gear.body(&p.mesh));
        let mass = [
            bp.mass, bp.mass, bp.mass, bp.inertia, bg.mass, bg.mass, bg.mass, bg.inertia,
        ];
        let ks: Vec<f64> = p
            .pinion
            .support_stiffness
            .iter()
            .chain([&0.0])
            .chain(p.gear.support_stiffness.iter())
            .chain([&0.0])
            .cloned()
            .collect();
        let cs: Vec<f64> = p
            .pinion
            .support_damping
            .iter()
            .chain([&0.0])
            .chain(p.gear.support_damping.iter())
            .chain([&0.0])
            .cloned()
            .collect();
        let mut a = DMatrix::<Complex<f64>>::zeros(NDOF, NDOF);
        for i in 0..NDOF {
            for j in 0..NDOF {
                let vv = v[i] * v[j];
                let diag = if i == j { 1.0 } else { 0.0 };
                a[(i, j)] = Complex::new(
                    diag * (ks[i] - omega * omega * mass[i]) + k * vv,
                    omega * (diag * cs[i] + cm * vv),
                );
            }
        }
        let e = p.mesh.ste_amplitude;
        let rhs = v.map(|vi| Complex::new(vi * k * e, vi * omega * cm * e));
        let q = a.lu().solve(&rhs).unwrap();
        let delta: Complex<f64> =
            (0..NDOF).map(|i| q[i] * v[i]).sum::<Complex<f64>>() - Complex::new(e, 0.0);
        let analytic = delta.norm();
        // Simulated amplitude: Fourier coefficient at Ω over whole periods after the transient.
        let period = TAU / omega;
        let (settle, measure, n) = (400.0, 20.0, 2000);
        sim.advance_to(settle * period).unwrap();
        let (mut s, mut c) = (0.0, 0.0);
        for i in 0..n {
            let t = (settle + measure * i as f64 / n as f64) * period;
            sim.advance_to(t).unwrap();
            let d = sim.outputs().mesh.dte;
            s += d * (omega * t).sin();
            c += d * (omega * t).cos();
        }
        let simulated = 2.0 * (s * s + c * c).sqrt() / n as f64;
        let rel = (simulated - analytic).abs() / analytic;
        assert!(
            rel < 0.005,
            "{rpm} rpm: simulated {simulated:e} vs analytic {analytic:e} ({rel:e})"
        );
    }
}

/// Undamped, unforced, friction-free, constant k, no backlash: energy is conserved.
#[test]
fn energy_is_conserved_without_damping_and_forcing() {
    let mut p = beveloid_linear();
    p.mesh.ste_amplitude = 0.0;
    p.mesh.damping_ratio = 0.0;
    for g in [&mut p.pinion, &mut p.gear] {
        g.support_damping = [0.0; 3];
    }
    p.operating.drive_torque = 0.0;
    p.operating.load_torque = 0.0;
    p.solver.rel_tol = 1e-12;
    p.solver.abs_tol = 1e-17;
    let mut sim = Simulation::new(p.clone()).unwrap();
    let mut y: State = [0.0; 16];
    y[0] = 3e-6;
    y[5] = -2e-6;
    y[THETA_P] = 1e-4;
    y[NDOF + 2] = 1e-3;
    sim.set_state(y).unwrap();
    let e0 = sim.system().energy(0.0, sim.state());
    let mesh_period = TAU / (p.operating.speed * p.pinion.teeth as f64);
    let mut worst = 0.0f64;
    for i in 1..=1000 {
        let t = i as f64 * mesh_period;
        sim.advance_to(t).unwrap();
        worst = worst.max((sim.system().energy(t, sim.state()) - e0).abs() / e0);
    }
    assert!(worst < 1e-6, "relative energy drift {worst:e}");
}

/// Numerical trouble ends the call with an error at the last good time instead of hanging: in
/// the drivetrain mode a huge unbalanced torque spins the pair up until the speed passes the
/// divergence bound, which is reported as divergence, and the simulation keeps a finite state.
#[test]
fn divergence_is_reported_at_the_last_good_time() {
    let mut p = spur_harmonic();
    p.model.drive_mode = DriveMode::Drivetrain;
    p.operating.drive_torque = 1e7;
    p.operating.load_torque = -1e7;
    let mut sim = Simulation::new(p).unwrap();
    let err = sim.advance_to(10.0).unwrap_err();
    let t = sim.time();
    assert!(t > 0.0 && t < 10.0, "stopped at {t}");
    assert!(
        matches!(
            err,
            beveloid::simulation::SimError::Solver(beveloid::solver::SolverError::Diverged { .. })
        ),
        "{err}"
    );
    assert!(sim.outputs().mesh.dte.is_finite());
}
