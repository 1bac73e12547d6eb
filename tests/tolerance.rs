//! The accuracy follows the tolerances: the angles and rates are held to the absolute tolerance
//! only, so a tighter `solver.rel_tol` buys accuracy only with `solver.abs_tol` = rel_tol ·
//! L_tol beside it (what the tolerance of fmi2SetupExperiment sets; L_tol the pair's
//! `Params::tolerance_length`), and a relative tolerance alone is warned about.

use beveloid::params::Params;
use beveloid::simulation::variables::{initialization_warnings, tolerance_warning};
use beveloid::simulation::Simulation;

/// mesh.dte every 10 µs over 20 ms of the full default model at these tolerances.
fn dte(rel_tol: f64, abs_tol: f64) -> Vec<f64> {
    dte_of(&Params::default(), rel_tol, abs_tol, 20e-3)
}

/// mesh.dte at 2000 points over `duration` (s) of pair `p` at these tolerances.
fn dte_of(p: &Params, rel_tol: f64, abs_tol: f64, duration: f64) -> Vec<f64> {
    let mut p = p.clone();
    p.solver.rel_tol = rel_tol;
    p.solver.abs_tol = abs_tol;
    let mut sim = Simulation::new(p).unwrap();
    (1..=2000)
        .map(|i| {
            sim.advance_to(i as f64 * duration / 2000.0).unwrap();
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
    let length = Params::default().tolerance_length();
    let reference = dte(1e-12, 1e-12 * length);
    let default = error(&dte(1e-7, 1e-11), &reference);
    let both = error(&dte(1e-10, 1e-10 * length), &reference);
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

#[test]
fn the_default_pairs_tolerance_length_is_its_full_backlash() {
    let p = Params::default();
    assert_eq!(2.0 * 50e-6, 1e-4, "exact in f64");
    assert_eq!(p.mesh.backlash0, 50e-6);
    assert_eq!(
        p.tolerance_length(),
        1e-4,
        "so abs_tol = 1e-11 m goes with rel_tol = 1e-7"
    );
    assert_eq!(p.solver.abs_tol, p.solver.rel_tol * p.tolerance_length());
    // A backlash 10 times smaller: its own; 10 times wider: the elastic bound.
    let mut q = p.clone();
    q.mesh.backlash0 = 5e-6;
    assert_eq!(q.tolerance_length(), 1e-5);
    q.mesh.backlash0 = 500e-6;
    assert_eq!(q.tolerance_length(), 10.0 * q.mesh_displacement_scale());
    assert!(q.tolerance_length() < 1e-3);
    // No backlash: the elastic bound alone; nothing at all to move the mesh: none.
    q.mesh.backlash0 = 0.0;
    assert_eq!(q.tolerance_length(), 10.0 * q.mesh_displacement_scale());
    q.operating.drive_torque = 0.0;
    q.operating.load_torque = 0.0;
    q.mesh.ste_amplitude = 0.0;
    q.model.roughness = false;
    assert_eq!(q.tolerance_length(), 0.0);
}

#[test]
fn the_mesh_displacement_scale_estimates_the_runs_static_deflection() {
    // The estimate from the parameters against the model's own mesh: the mean mesh force over
    // the mean mesh stiffness of 2 ms of the default run, plus e_a + Ra_p + Ra_g.
    let p = Params::default();
    let mut sim = Simulation::new(p.clone()).unwrap();
    let (mut force, mut stiffness) = (0.0, 0.0);
    for i in 1..=200 {
        sim.advance_to(i as f64 * 1e-5).unwrap();
        force += sim.outputs().mesh.force;
        stiffness += sim.outputs().mesh.stiffness;
    }
    let deflection = force / stiffness;
    let per_width = stiffness / 200.0 / p.mesh.face_width * 1e-9; // N/(mm·µm)
    let run = deflection + p.mesh.ste_amplitude + p.pinion.ra + p.gear.ra;
    let estimate = p.mesh_displacement_scale();
    // Measured: 24.6 µm estimated (22.2 µm of it the deflection), 23.6 µm the run's deflection
    // at 18.9 N/(mm·µm) (ISO's c_γ is 20), 25.8 µm with e_a + Ra_p + Ra_g.
    let near = |x: f64, y: f64, rel: f64| (x / y - 1.0).abs() < rel;
    assert!(near(estimate, 24.6e-6, 2e-3), "{estimate:e}");
    assert!(near(deflection, 23.6e-6, 5e-3), "{deflection:e}");
    assert!(near(per_width, 18.9, 5e-3), "{per_width}");
    assert!(near(estimate, run, 0.1), "{estimate:e} against {run:e}");
    assert!(
        10.0 * estimate > 2.0 * p.mesh.backlash0,
        "the default stays on 2 b0"
    );
}

/// The default pair scaled by `s`: lengths (and Ra, the STE, the cut-off) × s, torques × s³,
/// speed ÷ s, bearing stiffness × s, damping × s², the largest step × s; smooth flanks and no
/// friction, whose laws are not scale-free. Its motion is the default's, lengths × s and
/// times × s.
fn scaled(s: f64) -> Params {
    let mut p = Params::default();
    p.mesh.normal_module *= s;
    p.mesh.face_width *= s;
    p.mesh.backlash0 *= s;
    p.mesh.ste_amplitude *= s;
    for g in [&mut p.pinion, &mut p.gear] {
        g.bore_radius *= s;
        g.ra *= s;
        g.support_stiffness.iter_mut().for_each(|k| *k *= s);
        g.support_damping.iter_mut().for_each(|c| *c *= s * s);
    }
    p.surface.cutoff_wavelength *= s;
    p.operating.drive_torque *= s.powi(3);
    p.operating.load_torque *= s.powi(3);
    p.operating.speed /= s;
    p.solver.max_step *= s;
    p.model.roughness = false;
    p.model.friction = false;
    p
}

/// The error of `p` at rel_tol 1e-7 and `abs_tol` over `duration`, against rel_tol 1e-12 with
/// abs_tol 1e-12 · L_tol / 1000, relative to the reference's range.
fn accuracy(p: &Params, abs_tol: f64, duration: f64) -> f64 {
    let tight = 1e-12 * p.tolerance_length() * 1e-3;
    let reference = dte_of(p, 1e-12, tight, duration);
    error(&dte_of(p, 1e-7, abs_tol, duration), &reference)
}

#[test]
fn the_derived_absolute_tolerance_keeps_the_accuracy_of_a_small_and_a_large_pair() {
    // A pair a tenth (b₀ = 5 µm, m_n = 0.4 mm) and ten times (b₀ = 0.5 mm, m_n = 40 mm) the
    // default, over 20 ms × s, at the tolerance 1e-7 of an FMI importer.
    let mut derived = Vec::new();
    let mut fixed = Vec::new();
    for s in [0.1, 1.0, 10.0] {
        let p = scaled(s);
        assert_eq!(p.tolerance_length(), 2.0 * p.mesh.backlash0);
        derived.push(accuracy(&p, 1e-7 * p.tolerance_length(), 20e-3 * s));
        fixed.push(accuracy(&p, 1e-11, 20e-3 * s));
    }
    // Measured: 2.2e-5, 2.2e-5, 2.4e-5 with abs_tol = 1e-7 · 2·b₀; 1.4e-4, 2.2e-5, 4.4e-6 with
    // the default pair's 1e-11 m for all three.
    let spread = |e: &[f64]| {
        e.iter().fold(0.0, |a: f64, &x| a.max(x)) / e.iter().fold(1.0, |a: f64, &x| a.min(x))
    };
    assert!(spread(&derived) < 1.5, "{derived:?}");
    assert!(spread(&fixed) > 10.0, "{fixed:?}");
    assert!(derived.iter().all(|&e| e < 1e-4), "{derived:?}");
}

#[test]
fn a_wide_backlash_in_contact_keeps_the_elastic_bound() {
    // The default pair stays in contact: a backlash 10 times wider does not widen its motion
    // (the DTE's range stays 6.75 µm), so 2·b₀ = 1 mm would loosen abs_tol tenfold.
    let mut p = Params::default();
    p.mesh.backlash0 = 500e-6;
    let length = p.tolerance_length();
    let bounded = accuracy(&p, 1e-7 * length, 20e-3);
    let backlash = accuracy(&p, 1e-7 * 2.0 * p.mesh.backlash0, 20e-3);
    let default = accuracy(&Params::default(), 1e-11, 20e-3);
    // Measured: 2.2e-5 with L_tol = 246 µm, 9.9e-4 with 2·b₀, 6.5e-6 for the default pair.
    assert!(bounded < 5.0 * default, "{bounded:e} against {default:e}");
    assert!(
        backlash > 20.0 * bounded,
        "{backlash:e} against {bounded:e}"
    );
}

#[test]
fn a_default_absolute_tolerance_on_a_small_pair_is_warned() {
    // The default 1e-11 m on a pair with b₀ = 2 µm: L_tol = 4 µm asks for 4e-13 m.
    let mut p = Params::default();
    p.mesh.backlash0 = 2e-6;
    let w = tolerance_warning(&p).expect("mis-scaled for this pair");
    assert!(
        w.contains("solver.abs_tol = 1e-11 m") && w.contains("solver.abs_tol = 4e-13 m"),
        "{w}"
    );
    assert!(w.contains("2 x mesh.backlash0 = 4e-6 m"), "{w}");
    p.solver.abs_tol = 1e-7 * p.tolerance_length();
    assert_eq!(tolerance_warning(&p), None);
    // A wide backlash in contact: the elastic bound, so 1e-11 m still fits, 1e-9 m does not.
    p.mesh.backlash0 = 500e-6;
    p.solver.abs_tol = 1e-11;
    assert_eq!(tolerance_warning(&p), None);
    p.solver.abs_tol = 1e-9;
    let w = tolerance_warning(&p).expect("too loose");
    assert!(w.contains("solver.abs_tol = 2.46e-11 m"), "{w}");
}
