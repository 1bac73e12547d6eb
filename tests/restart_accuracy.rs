//! Restarts of the adaptive integrator (an input changed: every communication point of a
//! co-simulation whose master moves a torque) against a tight-tolerance reference driven by the
//! same input sequence: the restart keeps the step size the controller had reached, and the
//! result stays within the solver tolerance.

use beveloid::dynamics::Inputs;
use beveloid::params::{DriveMode, Params};
use beveloid::simulation::Simulation;

/// The drivetrain mode (the co-simulation one), the cheap mesh (the restart is what is tested).
fn params() -> Params {
    let mut p = Params::default();
    p.model.drive_mode = DriveMode::Drivetrain;
    p.model.roughness = false;
    p.model.friction = false;
    p.operating.torque_fluctuation = 0.0;
    p.operating.load_torque = p.operating.drive_torque * 50.0 / 32.0;
    p
}

const STEP: f64 = 5e-5;
const STEPS: usize = 2000;

/// Runs STEPS communication steps of STEP with the drive and load torques moved (a slow ramp
/// and a small per-step dither) before every one; returns the DTE at every communication point,
/// the final state and the evaluations.
fn run(p: &Params) -> (Vec<f64>, Vec<f64>, u64) {
    let mut sim = Simulation::new(p.clone()).unwrap();
    let (td, tl) = (p.operating.drive_torque, p.operating.load_torque);
    let mut dte = Vec::with_capacity(STEPS);
    for k in 1..=STEPS {
        let d = 1.0 + 0.05 * k as f64 / STEPS as f64 + 1e-4 * (k % 7) as f64;
        sim.set_inputs(Inputs {
            drive_torque: td * d,
            load_torque: tl * d,
        })
        .unwrap();
        sim.advance_to(k as f64 * STEP).unwrap();
        dte.push(sim.outputs().mesh.dte);
    }
    (dte, sim.state().to_vec(), sim.evaluations())
}

#[test]
fn restarts_at_every_communication_point_stay_within_the_tolerance() {
    let p = params();
    let mut tight = p.clone();
    tight.solver.rel_tol = 1e-11;
    tight.solver.abs_tol = 1e-15;
    let (reference, _, _) = run(&tight);
    let (dte, _, evaluations) = run(&p);
    let range = reference.iter().cloned().fold(f64::MIN, f64::max)
        - reference.iter().cloned().fold(f64::MAX, f64::min);
    let err = dte
        .iter()
        .zip(&reference)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    // Measured over the 0.1 s: 2.1e-10 m, 3.2e-5 of the 6.7 µm range (2.4e-10 m with Hairer's
    // PI step control); restarting with the starting-step heuristic instead gave 2.1e-10 m
    // (3.2e-5, PI): the same global error.
    assert!(
        err < 1e-4 * range,
        "max |dte − dte_ref| = {err:e} m, range {range:e} m"
    );
    // A restart continues with the step size reached instead of the heuristic's first step and
    // the steps growing it back (measured: 34 evaluations per communication step against 48;
    // 34.2 with the H211PI filter).
    let per_step = evaluations as f64 / STEPS as f64;
    assert!(
        per_step < 40.0,
        "{per_step} evaluations per communication step"
    );
}

#[test]
fn a_restart_does_not_change_a_run_whose_inputs_do_not_change() {
    // Setting the same inputs is no restart; setting the state restarts at the same state.
    let p = params();
    let mut a = Simulation::new(p.clone()).unwrap();
    let mut b = Simulation::new(p.clone()).unwrap();
    for k in 1..=200 {
        b.set_inputs(a.inputs()).unwrap();
        a.advance_to(k as f64 * STEP).unwrap();
        b.advance_to(k as f64 * STEP).unwrap();
    }
    assert_eq!(a.state(), b.state());
}
