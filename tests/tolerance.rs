//! The accuracy follows the tolerances: the angles and rates are held to the absolute tolerance
//! only, so a tighter `solver.rel_tol` buys accuracy only with `solver.abs_tol` = rel_tol ·
//! TOLERANCE_LENGTH beside it (what the tolerance of fmi2SetupExperiment sets), and a relative
//! tolerance alone is warned about.

use beveloid::params::{Params, TOLERANCE_LENGTH};
use beveloid::simulation::variables::{initialization_warnings, tolerance_warning};
use beveloid::simulation::Simulation;

/// mesh.dte every 10 µs over 20 ms of the full default model at these tolerances.
fn dte(rel_tol: f64, abs_tol: f64) -> Vec<f64> {
    let mut p = Params::default();
    p.solver.rel_tol = rel_tol;
    p.solver.abs_tol = abs_tol;
    let mut sim = Simulation::new(p).unwrap();
    (1..=2000)
        .map(|i| {
            sim.advance_to(i as f64 * 1e-5).unwrap();
            sim.outputs().mesh.dte
        })
        .collect()
}

/// The largest difference over the range of the reference.
fn error(run: &[f64], reference: &[f64]) -> f64 {
    let (lo, hi) = reference
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    let worst = run
        .iter()
        .zip(reference)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    worst / (hi - lo)
}

#[test]
fn a_tighter_tolerance_pair_converges_where_the_relative_one_alone_does_not() {
    let reference = dte(1e-12, 1e-12 * TOLERANCE_LENGTH);
    let default = error(&dte(1e-7, 1e-11), &reference);
    let both = error(&dte(1e-10, 1e-10 * TOLERANCE_LENGTH), &reference);
    let relative_only = error(&dte(1e-10, 1e-11), &reference);
    // Measured: 6.5e-6 at the defaults (1e-7, 1e-11 m), 7.3e-7 with both at 1e-10 (abs_tol
    // 1e-14 m), 5.3e-6 with rel_tol 1e-10 alone: the defaults' order.
    assert!(both < default / 4.0, "{both:e} against {default:e}");
    assert!(
        relative_only > 4.0 * both,
        "rel_tol alone {relative_only:e}, both {both:e}"
    );
}

#[test]
fn only_an_absolute_tolerance_looser_than_the_relative_one_asks_for_is_warned() {
    let mut p = Params::default();
    assert_eq!(tolerance_warning(&p), None, "the defaults match");
    p.solver.rel_tol = 1e-10;
    let w = tolerance_warning(&p).expect("rel_tol alone");
    assert!(
        w.contains("solver.abs_tol = 1e-11 m") && w.contains("solver.abs_tol = 1e-14 m"),
        "{w}"
    );
    assert_eq!(initialization_warnings(&p), vec![w]);
    p.solver.abs_tol = 1e-13; // 10 x 1e-14: still admissible
    assert_eq!(tolerance_warning(&p), None);
    p.solver.abs_tol = 1.1e-13;
    assert!(tolerance_warning(&p).is_some());
    p.solver.rel_tol = 1e-3; // a loose relative tolerance with a tight absolute one is fine
    p.solver.abs_tol = 1e-15;
    assert_eq!(tolerance_warning(&p), None);
}
