//! Known answers for the analysis tools: reference systems with documented motion types, and the
//! gear model in its linear (period-1) limit.

use super::classify::{classify, ClassifyOptions, Motion};
use super::poincare::{simulate_gear, SampleSpec};
use super::spectrum::amplitude_spectrum;
use super::sweep::{linspace, sweep, Axis, SweepOptions};
use super::systems::{logistic, strobe, two_frequency, Duffing, KahramanSingh};
use super::values::apply_assignment;
use crate::params::Params;

/// Motion, 0–1 statistic (NaN when not computed) and distinct points.
fn motion(set: &super::PoincareSet) -> (Motion, f64, usize) {
    let c = classify(set, &ClassifyOptions::default());
    (c.motion, c.k.unwrap_or(f64::NAN), c.clusters)
}

fn ks(alt_force: f64) -> KahramanSingh {
    KahramanSingh {
        zeta: 0.05,
        k1: 0.2,
        mean_force: 0.1,
        alt_force,
        omega: 0.8,
    }
}

#[test]
fn kahraman_singh_period_two_with_impacts() {
    let (set, orbit) = strobe(&ks(0.2), [1.1, 0.0], 256, 400, 200);
    let (m, k, clusters) = motion(&set);
    assert_eq!(m, Motion::Period(2), "K = {k}, clusters = {clusters}");
    assert_eq!(clusters, 2);
    let min_x = orbit.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min);
    assert!(min_x < 1.0, "the teeth must separate (min x = {min_x})");
}

#[test]
fn kahraman_singh_period_one() {
    let (set, _) = strobe(&ks(0.1), [1.1, 0.0], 256, 400, 200);
    let (m, k, clusters) = motion(&set);
    assert_eq!(m, Motion::Period(1), "K = {k}, clusters = {clusters}");
}

#[test]
fn golden_mean_two_frequency_signal_is_quasi_periodic() {
    let nu = 0.5 * (1.0 + 5f64.sqrt());
    let set = two_frequency(0.5, nu, 1000);
    let (m, k, clusters) = motion(&set);
    assert_eq!(m, Motion::QuasiPeriodic, "K = {k}");
    assert!(k.abs() < 0.2, "K = {k}");
    assert!(
        clusters > 100,
        "{clusters} distinct points expected on the closed curve"
    );
}

#[test]
fn logistic_map_period_doubling_and_chaos() {
    assert_eq!(motion(&logistic(3.2, 0.3, 1000, 500)).0, Motion::Period(2));
    assert_eq!(motion(&logistic(3.5, 0.3, 1000, 500)).0, Motion::Period(4));
    assert_eq!(motion(&logistic(3.56, 0.3, 1000, 500)).0, Motion::Period(8));
    assert_eq!(motion(&logistic(3.83, 0.3, 1000, 500)).0, Motion::Period(3));
    let (m, k, _) = motion(&logistic(4.0, 0.3, 100, 1000));
    assert_eq!(m, Motion::Chaotic);
    assert!(k > 0.9, "K = {k}");
}

/// δ = 0.3, α = −1, β = 1, ω = 1.2, the double-well Duffing oscillator of Guckenheimer & Holmes
/// (§2.2) and Jordan & Smith (Nonlinear ODEs, ch. 13), started at (1, 0): γ = 0.5 is the standard
/// strange attractor; γ = 0.2, 0.28, 0.29, 0.37 give period 1, 2, 4, 5 (the period-doubling route
/// and the period-5 window).
#[test]
fn duffing_chaos_and_periodic_windows() {
    let duffing = |gamma| Duffing {
        delta: 0.3,
        alpha: -1.0,
        beta: 1.0,
        gamma,
        omega: 1.2,
    };
    let (set, _) = strobe(&duffing(0.5), [1.0, 0.0], 128, 100, 1000);
    let (m, k, clusters) = motion(&set);
    assert_eq!(m, Motion::Chaotic, "K = {k}, clusters = {clusters}");
    for (gamma, n) in [(0.2, 1), (0.28, 2), (0.29, 4), (0.37, 5)] {
        let (set, _) = strobe(&duffing(gamma), [1.0, 0.0], 128, 200, 200);
        assert_eq!(motion(&set).0, Motion::Period(n), "gamma = {gamma}");
    }
}

/// The gear pair as a linear oscillator: harmonic mode with constant stiffness, no roughness, no
/// friction, no torque fluctuation; forced by the harmonic STE only, the teeth never separate.
fn linear_gear() -> Params {
    let mut p = Params::default();
    for a in [
        "mesh.stiffness_model=2",
        "mesh.k_amp1=0",
        "mesh.k_amp2=0",
        "mesh.k_amp3=0",
        "mesh.ste_amplitude=2um",
        "drive.torque_fluctuation=0",
        "model.roughness=0",
        "model.friction=0",
    ] {
        apply_assignment(&mut p, a).unwrap();
    }
    p
}

#[test]
fn linear_gear_oscillator_is_period_one() {
    let spec = SampleSpec {
        transient_periods: 200,
        periods: 64,
        samples_per_period: 16,
    };
    let rec = simulate_gear(&linear_gear(), &spec).unwrap();
    assert_eq!(rec.loss_of_contact(), 0);
    let c = classify(&rec.poincare(), &ClassifyOptions::default());
    assert_eq!(c.motion, Motion::Period(1), "{c:?}");
    assert_eq!(c.clusters, 1);
}

#[test]
fn gear_spectrum_peaks_on_mesh_harmonics() {
    let mut p = linear_gear();
    apply_assignment(&mut p, "mesh.k_amp1=0.2").unwrap();
    apply_assignment(&mut p, "mesh.k_amp2=0.05").unwrap();
    let spec = SampleSpec {
        transient_periods: 200,
        periods: 128,
        samples_per_period: 32,
    };
    let rec = simulate_gear(&p, &spec).unwrap();
    let c = classify(&rec.poincare(), &ClassifyOptions::default());
    assert_eq!(c.motion, Motion::Period(1), "{c:?}");
    let s = amplitude_spectrum(&rec.dte, rec.sample_rate());
    let fm = rec.mesh_frequency();
    // 128 whole periods in the record: the harmonics fall exactly on bins 128·j.
    assert!((s.resolution - fm / 128.0).abs() < 1e-9 * fm);
    for peak in s.largest_peaks(3) {
        let j = peak.frequency / fm;
        assert!(
            (j - j.round()).abs() < 1e-9 && j.round() >= 1.0,
            "peak at {} Hz is not a mesh harmonic (f_m = {fm} Hz)",
            peak.frequency
        );
    }
    assert_eq!(
        s.largest_peaks(1)[0].bin,
        128,
        "the mesh frequency dominates"
    );
}

#[test]
fn sweep_is_identical_on_one_and_two_threads() {
    let mut base = Params::default();
    apply_assignment(&mut base, "mesh.backlash0=2um").unwrap();
    let axis = Axis {
        names: vec!["pinion.Ra".into(), "gear.Ra".into()],
        values: linspace(0.2e-6, 3.0e-6, 6),
    };
    let mut opts = SweepOptions::default();
    opts.sample.transient_periods = 40;
    opts.sample.periods = 40;
    opts.threads = 1;
    let one = sweep(&base, &axis, &opts, &|| {});
    opts.threads = 2;
    let two = sweep(&base, &axis, &opts, &|| {});
    assert_eq!(one.len(), 6);
    for (a, b) in one.iter().zip(&two) {
        assert_eq!(a.value.to_bits(), b.value.to_bits());
        assert!(a.outcome.is_ok(), "{:?}", a.outcome);
        assert_eq!(a.poincare.len(), 40);
        let bits = |p: &Vec<[f64; 2]>| -> Vec<[u64; 2]> {
            p.iter().map(|q| [q[0].to_bits(), q[1].to_bits()]).collect()
        };
        assert_eq!(bits(&a.poincare), bits(&b.poincare));
        assert_eq!(
            format!("{:?}", a.outcome),
            format!("{:?}", b.outcome),
            "classification differs"
        );
    }
    assert!(one.windows(2).all(|w| w[0].value < w[1].value));
}

#[test]
fn lyapunov_exponent_separates_chaos_from_periodic_motion() {
    use super::lyapunov::{gear_lyapunov, oscillator_lyapunov};
    let duffing = |gamma| Duffing {
        delta: 0.3,
        alpha: -1.0,
        beta: 1.0,
        gamma,
        omega: 1.2,
    };
    // Published λ₁ ≈ 0.13–0.16 for the γ = 0.5 attractor.
    let chaotic = oscillator_lyapunov(&duffing(0.5), [1.0, 0.0], 128, 100, 2000);
    assert!((0.08..0.25).contains(&chaotic), "λ₁ = {chaotic}");
    let periodic = oscillator_lyapunov(&duffing(0.2), [1.0, 0.0], 128, 200, 300);
    assert!(periodic < -0.05, "λ₁ = {periodic}");
    let impacts = oscillator_lyapunov(&ks(0.2), [1.1, 0.0], 256, 400, 200);
    assert!(
        impacts < 0.0,
        "period-2 Kahraman–Singh orbit: λ₁ = {impacts}"
    );
    // The linear gear oscillator decays at its damping rate: clearly negative.
    let spec = SampleSpec {
        transient_periods: 100,
        periods: 100,
        samples_per_period: 1,
    };
    let gear = gear_lyapunov(&linear_gear(), &spec, 1e-9).unwrap();
    assert!(gear < -10.0, "λ₁ = {gear} 1/s");
}

#[test]
fn noise_near_the_tolerance_does_not_double_the_period() {
    use super::PoincareSet;
    // A fixed point with alternating scatter of about one tolerance: returns after 1 miss it
    // (by 1.1·tol), returns after 2 pass, but the two cycle points lie within the tolerance.
    let tol = ClassifyOptions::default().rel_tol;
    let jitter = [0.0, 0.9, 0.1, 1.2, 0.2, 1.1, 0.1, 1.0];
    let points = (0..64).map(|i| [1.0 + tol * jitter[i % 8], 0.0]).collect();
    let set = PoincareSet {
        points,
        scale: [1.0, 1.0],
    };
    let c = classify(&set, &ClassifyOptions::default());
    assert_eq!(c.motion, Motion::Period(1), "{c:?}");
    // Two genuinely distinct points stay period-2.
    let set = PoincareSet {
        points: (0..64).map(|i| [(i % 2) as f64, 0.0]).collect(),
        scale: [1.0, 1.0],
    };
    assert_eq!(
        classify(&set, &ClassifyOptions::default()).motion,
        Motion::Period(2)
    );
}

/// A fixed point seen through slowly decaying ringing and integration noise of a few tolerances
/// (what a loose-tolerance run of a lightly damped pair gives): the 0–1 test alone reads it as
/// chaos (K > threshold), the classifier does not, and says why.
#[test]
fn integration_noise_on_a_ringing_fixed_point_is_not_chaos() {
    use super::classify::Doubt;
    use super::PoincareSet;
    let opts = ClassifyOptions::default();
    let tol = opts.rel_tol;
    let mut rng = 0x9e37_79b9_7f4a_7c15_u64;
    let mut noise = || {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        (rng >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let points: Vec<[f64; 2]> = (0..300)
        .map(|k| {
            let ring = 2.0 * tol * 0.995f64.powi(k) * (0.7 * k as f64).cos();
            [0.5 + ring + 6.0 * tol * noise(), 0.2 + 6.0 * tol * noise()]
        })
        .collect();
    let set = PoincareSet {
        points,
        scale: [1.0, 1.0],
    };
    let c = classify(&set, &opts);
    assert!(c.mismatch > tol, "not periodic at the tolerance: {c:?}");
    assert!(
        c.k.unwrap() > opts.k_threshold,
        "the 0-1 test alone says chaos: {c:?}"
    );
    assert_eq!(c.motion, Motion::QuasiPeriodic, "{c:?}");
    assert_eq!(c.doubt, Some(Doubt::NearPeriod(1)));
    assert!(
        c.describe().contains("uncertain: nearly period-1"),
        "{}",
        c.describe()
    );
}

/// Known chaos keeps its label from the section alone (long records of the logistic map at r = 4
/// and the Duffing attractor at γ = 0.5); a short record is flagged.
#[test]
fn known_chaos_is_still_chaotic() {
    let opts = ClassifyOptions::default();
    let c = classify(&logistic(4.0, 0.3, 1000, 500), &opts);
    assert_eq!((c.motion, c.doubt), (Motion::Chaotic, None), "{c:?}");
    let duffing = Duffing {
        delta: 0.3,
        alpha: -1.0,
        beta: 1.0,
        gamma: 0.5,
        omega: 1.2,
    };
    let (set, _) = strobe(&duffing, [1.0, 0.0], 128, 200, 400);
    let c = classify(&set, &opts);
    assert_eq!((c.motion, c.doubt), (Motion::Chaotic, None), "{c:?}");
    let c = classify(&logistic(4.0, 0.3, 1000, 100), &opts);
    assert_eq!(c.motion, Motion::Chaotic);
    assert_eq!(c.doubt, Some(super::classify::Doubt::ShortRecord(100)));
}

/// The model evidence: a chaotic verdict that does not survive the tighter re-run takes the
/// re-run's label and says so (λ₁ not computed); one that survives is chaotic only with λ₁ > 0,
/// which is always computed for it, and quasi-periodic (uncertain, with λ₁) when λ₁ ≤ 0 — also
/// when the section's own verdict was certain, and for a short record; a certain non-chaotic
/// verdict is not re-run.
#[test]
fn chaos_needs_the_tighter_run_and_a_positive_lyapunov_exponent() {
    use super::classify::{confirm, Doubt};
    let opts = ClassifyOptions::default();
    let chaos = || Ok::<_, ()>(classify(&logistic(4.0, 0.3, 1000, 500), &opts));
    let period2 = || Ok::<_, ()>(classify(&logistic(3.2, 0.3, 1000, 500), &opts));
    let never = || -> Result<f64, ()> { panic!("lambda_1 computed for a non-chaotic label") };
    let loose = chaos().unwrap();
    // The 0–1 test reads the fully chaotic logistic map as chaos, with no doubt of its own.
    assert_eq!((loose.motion, loose.doubt), (Motion::Chaotic, None));
    let (c, l) = confirm(loose, period2, never).unwrap();
    assert_eq!(
        (c.motion, c.doubt, l),
        (Motion::Period(2), Some(Doubt::ToleranceSensitive), None)
    );
    let (c, l) = confirm(loose, chaos, || Ok(0.4)).unwrap();
    assert!(c.motion == Motion::Chaotic && c.confirmed && l == Some(0.4));
    assert!(c.describe().contains("lambda_1 > 0"), "{}", c.describe());
    // The 0–1 test calls it chaotic at both tolerances, λ₁ < 0: relabelled.
    let (c, l) = confirm(loose, chaos, || Ok(-3.0)).unwrap();
    assert_eq!(
        (c.motion, c.doubt, c.confirmed, l),
        (
            Motion::QuasiPeriodic,
            Some(Doubt::LyapunovNotPositive(-3.0)),
            false,
            Some(-3.0)
        )
    );
    assert!(
        c.describe().starts_with("quasi-periodic") && c.describe().contains("uncertain"),
        "{}",
        c.describe()
    );
    // λ₁ = 0 or NaN is no proof either.
    for bad in [0.0, f64::NAN] {
        let (c, _) = confirm(loose, chaos, || Ok(bad)).unwrap();
        assert_eq!(c.motion, Motion::QuasiPeriodic);
    }
    // A short record that reads chaotic: chaotic only with λ₁ > 0 (its doubt kept).
    let short = || Ok::<_, ()>(classify(&logistic(4.0, 0.3, 1000, 100), &opts));
    let (c, _) = confirm(short().unwrap(), short, || Ok(0.4)).unwrap();
    assert_eq!(
        (c.motion, c.doubt),
        (Motion::Chaotic, Some(Doubt::ShortRecord(100)))
    );
    let (c, _) = confirm(short().unwrap(), short, || Ok(-1.0)).unwrap();
    assert_eq!(c.motion, Motion::QuasiPeriodic);
    let (c, _) = confirm(
        period2().unwrap(),
        || -> Result<_, ()> { panic!("re-run") },
        never,
    )
    .unwrap();
    assert_eq!(c.motion, Motion::Period(2));
}

/// Too few section points to judge is "undetermined", not a motion type; a period seen on
/// them still counts (period-n on 2n points).
#[test]
fn a_short_section_is_undetermined_unless_it_repeats() {
    let opts = ClassifyOptions::default();
    assert_eq!(opts.min_points(), 20);
    // 5 points of the chaotic logistic map (what `classify --periods 5` records).
    let c = classify(&logistic(4.0, 0.3, 1000, 5), &opts);
    assert_eq!(c.motion, Motion::Undetermined, "{c:?}");
    assert_eq!(c.motion.code(), -2);
    assert_eq!(Motion::from_code(-2), Some(Motion::Undetermined));
    // 19 points, a two-frequency signal (quasi-periodic on a long record): still too few.
    let qp: Vec<[f64; 2]> = (0..19)
        .map(|k| {
            let t = k as f64 * 0.618_033_988_75 * std::f64::consts::TAU;
            [t.sin(), t.cos()]
        })
        .collect();
    let c = classify(&super::PoincareSet::from_points(qp), &opts);
    assert_eq!(c.motion, Motion::Undetermined, "{c:?}");
    // A period-2 orbit on 5 points is period-2.
    let c = classify(&logistic(3.2, 0.3, 1000, 5), &opts);
    assert_eq!(c.motion, Motion::Period(2), "{c:?}");
}

/// On the gear model: the linear oscillator is period-1 without a re-run; a lightly damped pair
/// recorded while its bearing modes still ring (mismatch a few tolerances) is labelled
/// quasi-periodic and uncertain, also after the tighter re-run (the ringing is physical).
#[test]
fn gear_labels_say_when_they_are_uncertain() {
    use super::classify::Doubt;
    use super::sweep::classify_gear;
    let opts = ClassifyOptions::default();
    let spec = |transient_periods| SampleSpec {
        transient_periods,
        periods: 300,
        samples_per_period: 8,
    };
    let (_, c, _) = classify_gear(&linear_gear(), &spec(200), &opts, None).unwrap();
    assert_eq!(
        (c.motion, c.doubt, c.confirmed),
        (Motion::Period(1), None, false)
    );
    let mut p = linear_gear();
    p.mesh.damping_ratio = 0.03;
    p.pinion.support_damping = [300.0; 3];
    p.gear.support_damping = [300.0; 3];
    p.solver.rel_tol = 1e-3;
    p.solver.abs_tol = 1e-8;
    let (_, c, _) = classify_gear(&p, &spec(400), &opts, None).unwrap();
    assert!(c.mismatch > opts.rel_tol, "{c:?}");
    assert_eq!(c.motion, Motion::QuasiPeriodic, "{c:?}");
    assert_eq!(c.doubt, Some(Doubt::NearPeriod(1)), "{c:?}");
}

/// The study functions' errors name what they refuse: an axis of a variable that does not
/// exist or of values that are not finite, and a parameter set the FMU's validation refuses.
#[test]
fn study_errors_carry_what_they_refuse() {
    use super::study::{axis, axis_of_values, load_params, AxisError, LoadError};
    use super::values::AssignmentError;
    let e = axis("pinion.Rb", "1um", "2um", 3).unwrap_err();
    assert!(
        matches!(&e, AxisError::Assignment(AssignmentError::Unknown { name }) if name == "pinion.Rb"),
        "{e:?}"
    );
    assert!(
        e.to_string().starts_with("pinion.Rb: no such variable"),
        "{e}"
    );
    let e = axis("pinion.Ra", "1um", "1e400", 3).unwrap_err();
    assert!(
        matches!(e, AxisError::EndNotFinite { name: "pinion.Ra", end: "to", value } if value == f64::INFINITY),
        "{e:?}"
    );
    let e = axis_of_values("pinion.Ra", vec![]).unwrap_err();
    assert_eq!(e, AxisError::NoValues { name: "pinion.Ra" });
    assert_eq!(e.to_string(), "pinion.Ra: no values to sweep");
    let e = load_params(&[], &["pinion.teeth=3".into()]).unwrap_err();
    let LoadError::Assignment(AssignmentError::Refused { error, .. }) = &e else {
        panic!("not a refused value: {e:?}");
    };
    assert_eq!((error.name.as_str(), error.value), ("pinion.teeth", 3.0));
    let e = load_params(
        &[],
        &["operating.speed=0".into(), "model.drive_mode=1".into()],
    )
    .unwrap_err();
    assert!(
        matches!(&e, LoadError::Invalid(v) if v.name == "operating.speed"),
        "{e:?}"
    );
}
