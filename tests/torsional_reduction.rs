//! The torsional-only model (`model.translational_dofs` off) integrates the four torsional
//! states only (issue 16): its right-hand side equals the full 16-state one on those states bit
//! for bit, the translations stay at rest, the integrator state survives a snapshot, and the
//! motion is the full model's within the solver's tolerance.

use beveloid::dynamics::{TorsionalPair, NDOF, NSTATE, THETA_G, THETA_P};
use beveloid::params::Params;
use beveloid::params::{DriveMode, StiffnessModel};
use beveloid::simulation::Simulation;
use beveloid::solver::OdeSystem;

const ACTIVE: [usize; 4] = [THETA_P, THETA_G, NDOF + THETA_P, NDOF + THETA_G];

fn torsional(configure: impl Fn(&mut Params)) -> Params {
    let mut p = Params::default();
    p.model.translational_dofs = false;
    configure(&mut p);
    p
}

#[test]
fn the_reduced_right_hand_side_is_the_full_one_on_the_torsional_states() {
    let cases: [fn(&mut Params); 3] = [
        |p| p.mesh.stiffness_model = StiffnessModel::Harmonic,
        |_| {},
        |p| p.model.drive_mode = DriveMode::Drivetrain,
    ];
    for configure in cases {
        let sim = Simulation::new(torsional(configure)).unwrap();
        let pair = sim.system();
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for _ in 0..200 {
            let base = sim.state();
            let mut full = [0.0; NSTATE];
            let mut reduced = [0.0; 4];
            for (k, &i) in ACTIVE.iter().enumerate() {
                let scale = if i < NDOF { 1e-3 } else { 10.0 };
                full[i] = base[i] + scale * next();
                reduced[k] = full[i];
            }
            let t = 1e-3 * (next() + 0.5);
            let mut d_full = [0.0; NSTATE];
            let mut d_reduced = [0.0; 4];
            pair.rhs(t, &full, &mut d_full);
            TorsionalPair(pair).rhs(t, &reduced, &mut d_reduced);
            for (k, &i) in ACTIVE.iter().enumerate() {
                assert_eq!(d_reduced[k].to_bits(), d_full[i].to_bits(), "state {i}");
            }
            for i in (0..NSTATE).filter(|i| !ACTIVE.contains(i)) {
                assert_eq!(d_full[i], 0.0);
            }
        }
    }
}

#[test]
fn a_snapshot_of_the_reduced_integrator_continues_bit_for_bit() {
    let p = torsional(|_| {});
    let mut sim = Simulation::new(p).unwrap();
    sim.advance_to(1.3e-3).unwrap();
    let snap = sim.snapshot();
    let bytes = snap.to_bytes();
    sim.advance_to(3e-3).unwrap();
    let end = *sim.state();
    let mut again = Simulation::new(torsional(|_| {})).unwrap();
    let back = beveloid::simulation::Snapshot::from_bytes(&bytes).unwrap();
    again.restore(&back).unwrap();
    again.advance_to(3e-3).unwrap();
    assert_eq!(again.state().map(f64::to_bits), end.map(f64::to_bits));
    for i in (0..NSTATE).filter(|i| !ACTIVE.contains(i)) {
        assert_eq!(end[i], 0.0, "translation {i} left rest");
    }
    // The reduced integrator's vectors are the four torsional states'.
    assert!(back.integrator.vectors.iter().all(|v| v.len() == 4));
}

/// The reduced integration converges to the motion: against a run at rtol 1e-11, runs at 1e-6
/// and 1e-8 differ by the order of their tolerance (of the dte's range).
#[test]
fn the_reduced_integration_converges_to_the_tight_solution() {
    let run = |rtol: f64| {
        let mut p = torsional(|p| p.mesh.stiffness_model = StiffnessModel::Harmonic);
        p.solver.rel_tol = rtol;
        p.solver.abs_tol = 1e-11 * rtol / 1e-7;
        let mut sim = Simulation::new(p).unwrap();
        (1..=200)
            .map(|k| {
                sim.advance_to(k as f64 * 2e-5).unwrap();
                sim.outputs().mesh.dte
            })
            .collect::<Vec<f64>>()
    };
    let tight = run(1e-11);
    let range = tight.iter().cloned().fold(f64::MIN, f64::max)
        - tight.iter().cloned().fold(f64::MAX, f64::min);
    for (rtol, bound) in [(1e-6, 1e-3), (1e-8, 1e-5)] {
        let worst = run(rtol)
            .iter()
            .zip(&tight)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(worst < bound * range, "rtol {rtol}: {worst} of {range}");
    }
}
