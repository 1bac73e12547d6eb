use super::*;

const CP: f64 = 1e-3; // Pa·s
const UM: f64 = 1e-6;
const GPA: f64 = 1e9;

fn law(s: f64) -> XuKahraman {
    XuKahraman::new(&XuKahramanSpec::steel(10.0 * CP, s)).unwrap()
}

/// The formula as printed in docs/model.md §6, written out term by term in the regression's units.
fn by_hand(sr: f64, ph_gpa: f64, ve: f64, nu0_cp: f64, r: f64, s_um: f64) -> f64 {
    let (b1, b2, b3, b4, b5) = (-8.916465, 1.03303, 1.036077, -0.354068, 2.812084);
    let (b6, b7, b8, b9) = (-0.100601, 0.752755, -0.390958, 0.620305);
    let x = sr.abs() * ph_gpa * nu0_cp.log10();
    let f = b1 + b4 * x + b5 * (-x).exp() + b9 * s_um.exp();
    f.exp() * ph_gpa.powf(b2) * sr.abs().powf(b3) * ve.powf(b6) * nu0_cp.powf(b7) * r.powf(b8)
}

#[test]
fn check_value_matches_the_published_one() {
    let mu = law(0.3 * UM).mu_at(1.0 * GPA, 0.3, 10.0, 0.01);
    let hand = by_hand(0.3, 1.0, 10.0, 10.0, 0.01, 0.3);
    assert!((mu / hand - 1.0).abs() < 1e-12, "{mu} vs {hand}");
    // Published 0.0175 to 3 significant figures: half a unit in the last digit.
    assert!((mu - 0.0175).abs() <= 5e-5, "{mu}");
    assert!((mu - 0.017467).abs() < 1e-6, "{mu}");
}

#[test]
fn zero_at_the_pitch_point_and_for_no_load() {
    let k = law(0.3 * UM);
    let c = ContactKinematics::from_rotation(250.0, 0.02, 160.0, 0.03125, 2e5);
    assert_eq!(c.slide_to_roll(), 0.0);
    assert_eq!(k.mu(&c), 0.0);
    // Just off the pitch point μ is small and grows with the sliding.
    let near = ContactKinematics::from_rotation(250.0, 0.0201, 160.0, 0.03115, 2e5);
    let far = ContactKinematics::from_rotation(250.0, 0.025, 160.0, 0.02625, 2e5);
    assert!(
        k.mu(&near) > 0.0 && k.mu(&near) < 0.1 * k.mu(&far),
        "{near:?}"
    );
    for w in [0.0, -1e5, f64::NAN] {
        assert_eq!(
            k.mu(&ContactKinematics {
                load_per_length: w,
                ..far
            }),
            0.0
        );
    }
    // Approach and recess mirror each other: μ depends on |SR| only.
    let a = k.mu_at(1.2 * GPA, far.slide_to_roll(), 6.0, 0.012);
    assert!(a > 0.0 && a == k.mu_at(1.2 * GPA, -far.slide_to_roll(), 6.0, 0.012));
}

#[test]
fn figure_8_trends_roughness_up_speed_down() {
    let mut last = 0.0;
    for s_um in [0.0, 0.2, 0.4, 0.8, 1.2] {
        let mu = law(s_um * UM).mu_at(1.0 * GPA, 0.3, 10.0, 0.01);
        assert!(mu > last, "S = {s_um} um: {mu}");
        last = mu;
    }
    let k = law(0.3 * UM);
    let mut last = f64::MAX;
    for ve in [1.0, 2.0, 5.0, 10.0, 20.0, 40.0] {
        let mu = k.mu_at(1.0 * GPA, 0.3, ve, 0.01);
        assert!(mu < last, "V_e = {ve}: {mu}");
        last = mu;
    }
}

#[test]
fn hertz_pressure_uses_johnsons_reduced_modulus() {
    let k = law(0.0);
    let e_star = 206e9 / (2.0 * (1.0 - 0.09));
    assert!((k.reduced_modulus() / e_star - 1.0).abs() < 1e-12);
    // Independent route: half-width a = sqrt(4wR/(πE*)), P_h = 2w/(πa).
    let (w, r) = (1e6, 0.01);
    let a = (4.0 * w * r / (std::f64::consts::PI * e_star)).sqrt();
    let p0 = 2.0 * w / (std::f64::consts::PI * a);
    assert!((k.hertz_pressure(w, r) / p0 - 1.0).abs() < 1e-12);
    assert!((p0 / GPA - 1.898).abs() < 1e-3, "{p0}");
    // mu() is mu_at() on those kinematics.
    let c = ContactKinematics::from_rotation(300.0, 0.018, 200.0, 0.024, w);
    let r_eff = 0.018 * 0.024 / 0.042;
    assert!((c.effective_radius() / r_eff - 1.0).abs() < 1e-14);
    let expected = k.mu_at(k.hertz_pressure(w, r_eff), (5.4 - 4.8) / 5.1, 5.1, r_eff);
    assert!((k.mu(&c) / expected - 1.0).abs() < 1e-12);
}

#[test]
fn degenerate_contacts_stay_finite_and_bounded() {
    let k = law(0.3 * UM);
    let base = ContactKinematics::from_rotation(300.0, 0.018, 200.0, 0.024, 1e6);
    let cases = [
        ContactKinematics {
            curvature_radius_pinion: 0.0,
            rolling_speed_pinion: 0.0,
            ..base
        },
        ContactKinematics {
            curvature_radius_gear: f64::INFINITY,
            ..base
        },
        ContactKinematics {
            rolling_speed_pinion: 0.0,
            rolling_speed_gear: 0.0,
            ..base
        },
        ContactKinematics {
            rolling_speed_pinion: 3.0,
            rolling_speed_gear: -3.0,
            ..base
        },
        ContactKinematics {
            rolling_speed_pinion: 1e-300,
            rolling_speed_gear: 0.0,
            ..base
        },
        ContactKinematics {
            load_per_length: f64::INFINITY,
            ..base
        },
        ContactKinematics {
            load_per_length: 1e-300,
            ..base
        },
        ContactKinematics {
            rolling_speed_gear: f64::NAN,
            ..base
        },
    ];
    for c in cases {
        let mu = k.mu(&c);
        assert!(
            mu.is_finite() && (0.0..=k.mu_max()).contains(&mu),
            "{c:?}: {mu}"
        );
    }
    // V_e -> 0 is clamped to the validity minimum rather than blowing up.
    let v = ValidityBox::default();
    let at_min = k.mu_at(GPA, 0.3, v.entrainment_speed_min, 0.01);
    assert_eq!(k.mu_at(GPA, 0.3, 1e-9, 0.01), at_min);
    assert_eq!(k.mu_at(GPA, 0.3, 0.0, 0.01), at_min);
    assert_eq!(
        k.mu_at(GPA, 0.3, 10.0, 0.0),
        k.mu_at(GPA, 0.3, 10.0, v.radius_min)
    );
    assert_eq!(
        k.mu_at(1e30, 0.3, 10.0, 0.01),
        k.mu_at(v.pressure_max, 0.3, 10.0, 0.01)
    );
    // Load -> 0 drives μ continuously to 0.
    assert!(k.mu_at(1e3, 0.3, 10.0, 0.01) < 1e-7);
}

#[test]
fn upper_bound_is_honoured() {
    // The paper's roughest case, Ra = 2.8 um, would give μ ≈ 200 unclamped.
    assert!(by_hand(0.3, 1.0, 10.0, 10.0, 0.01, 2.8) > 100.0);
    let rough = law(2.8 * UM);
    assert_eq!(rough.mu_at(GPA, 0.3, 10.0, 0.01), DEFAULT_MU_MAX);
    let mut spec = XuKahramanSpec::steel(10.0 * CP, 0.3 * UM);
    spec.mu_max = 0.01;
    let k = XuKahraman::new(&spec).unwrap();
    assert_eq!(k.mu_at(GPA, 0.3, 10.0, 0.01), 0.01);
    assert!(k.mu_at(GPA, 0.01, 10.0, 0.01) < 0.01);
}

#[test]
fn invalid_specs_name_the_parameter() {
    let ok = XuKahramanSpec::steel(10.0 * CP, 0.3 * UM);
    let mut cases: Vec<(XuKahramanSpec, &str)> = vec![
        (
            XuKahramanSpec {
                inlet_viscosity: 0.0,
                ..ok.clone()
            },
            "inlet_viscosity",
        ),
        (
            XuKahramanSpec {
                composite_roughness: -1e-7,
                ..ok.clone()
            },
            "composite_roughness",
        ),
        (
            XuKahramanSpec {
                young_modulus_gear: f64::NAN,
                ..ok.clone()
            },
            "young_modulus_gear",
        ),
        (
            XuKahramanSpec {
                poisson_ratio_pinion: 0.6,
                ..ok.clone()
            },
            "poisson_ratio_pinion",
        ),
        (
            XuKahramanSpec {
                mu_max: -0.1,
                ..ok.clone()
            },
            "mu_max",
        ),
    ];
    let boxes = [
        (
            ValidityBox {
                entrainment_speed_min: 0.0,
                ..ok.validity
            },
            "validity.entrainment_speed_min",
        ),
        (
            ValidityBox {
                radius_max: 1e-4,
                ..ok.validity
            },
            "validity.radius_max",
        ),
        (
            ValidityBox {
                pressure_min: -1.0,
                ..ok.validity
            },
            "validity.pressure_min",
        ),
        (
            ValidityBox {
                slide_to_roll_max: 0.0,
                ..ok.validity
            },
            "validity.slide_to_roll_max",
        ),
    ];
    for (validity, name) in boxes {
        cases.push((
            XuKahramanSpec {
                validity,
                ..ok.clone()
            },
            name,
        ));
    }
    for (bad, name) in cases {
        let err = XuKahraman::new(&bad).unwrap_err().to_string();
        assert!(
            err.contains(&format!("{name} = ")) && err.contains("allowed"),
            "{err}"
        );
    }
}

/// Outside the roughness range where the regression stays below the bound, μ is the bound: at the
/// check-value conditions the saturating roughness S* solves by_hand(S*) = μ_max, μ is the
/// regression below S* and exactly μ_max above it, continuous at S*.
#[test]
fn roughness_saturation_is_where_the_regression_meets_the_bound() {
    let (ph, sr, ve, r) = (GPA, 0.3, 10.0, 0.01);
    let s_star = law(0.3 * UM).saturating_roughness(ph, sr, ve, r).unwrap();
    // The law's own S does not matter.
    let other = law(2.0 * UM).saturating_roughness(ph, sr, ve, r).unwrap();
    assert!((other / s_star - 1.0).abs() < 1e-12, "{other:e}");
    let at = by_hand(sr, 1.0, ve, 10.0, r, s_star / UM);
    assert!((at / DEFAULT_MU_MAX - 1.0).abs() < 1e-12, "{at}");
    assert!((1.3 * UM..1.45 * UM).contains(&s_star), "S* = {s_star:e} m");
    let below = law(s_star - 0.01 * UM).mu_at(ph, sr, ve, r);
    let above = law(s_star + 0.01 * UM).mu_at(ph, sr, ve, r);
    assert!(
        below < DEFAULT_MU_MAX && below > 0.95 * DEFAULT_MU_MAX,
        "{below}"
    );
    assert_eq!(above, DEFAULT_MU_MAX);
    // More sliding or load saturates earlier; none at the pitch point.
    let k = law(0.3 * UM);
    assert!(k.saturating_roughness(ph, 0.6, ve, r).unwrap() < s_star);
    assert_eq!(k.saturating_roughness(ph, 0.0, ve, r), None);
    // A bound the regression already exceeds at S = 0.
    let mut spec = XuKahramanSpec::steel(10.0 * CP, 0.3 * UM);
    spec.mu_max = 1e-3;
    let tight = XuKahraman::new(&spec).unwrap();
    assert_eq!(tight.saturating_roughness(ph, sr, ve, r), Some(0.0));
}

/// The split form (tabulated contact terms, shared force terms) is the regression of `mu` at
/// round-off: over a grid of loads, radii and rolling speeds inside the validity box the two
/// agree to 1e-13 relative; where an input would be clamped the split form declines (None).
#[test]
fn split_form_equals_the_law_inside_the_box() {
    for s_um in [0.0, 0.2, 1.4, 2.0] {
        let k = law(s_um * UM);
        let (mut compared, mut declined) = (0, 0);
        for force in [10.0, 1e3, 3e4, 1e5] {
            let f = k.force_terms(force);
            for share in [0.05, 0.5, 1.0] {
                for length in [5e-3, 3e-2] {
                    for (rho_p, rho_g) in [(4e-3, 30e-3), (12e-3, 14e-3), (0.5e-3, 20e-3)] {
                        let c = k.contact_terms(share / length, rho_p, rho_g);
                        for (wp, wg) in [(262.0, 167.0), (262.0, 220.0), (5.0, 3.0), (262.0, 0.0)] {
                            let w = share * force / length;
                            let kin = ContactKinematics::from_rotation(wp, rho_p, wg, rho_g, w);
                            let exact = k.mu(&kin);
                            let (vp, vg) = (kin.rolling_speed_pinion, kin.rolling_speed_gear);
                            match k.mu_split(c, &f, vp, vg) {
                                Some(mu) => {
                                    compared += 1;
                                    assert!(
                                        (mu - exact).abs() <= 1e-13 * exact,
                                        "{mu} vs {exact} at {kin:?}"
                                    );
                                }
                                None => declined += 1,
                            }
                        }
                    }
                }
            }
        }
        assert!(compared > 100 && declined > 10, "{compared} {declined}");
    }
    // No share, no length or a contact at a base circle: no terms, the law decides.
    let k = law(0.3 * UM);
    for c in [
        k.contact_terms(0.0, 0.01, 0.02),
        k.contact_terms(10.0, 0.0, 0.02),
        k.contact_terms(f64::INFINITY, 0.01, 0.02),
    ] {
        assert_eq!(c.pressure_factor.to_bits(), f64::NAN.to_bits());
        assert_eq!(k.mu_split(c, &k.force_terms(1e3), 2.0, 1.0), None);
    }
    // At the pitch point the split form gives the law's 0.
    let c = k.contact_terms(20.0, 0.02, 0.03125);
    assert_eq!(k.mu_split(c, &k.force_terms(1e3), 5.0, 5.0), Some(0.0));
}

/// The tabulated e^x agrees with libm's to a few ulp inside its interval (and the part of a cell
/// beyond its end) and is libm's outside.
#[test]
fn exp_table_is_libm_to_a_few_ulp() {
    let t = ExpTable::new(-7.0, 2.0);
    let mut worst = 0.0f64;
    for i in 0..=200_000 {
        let x = -7.5 + 10.0 * i as f64 / 200_000.0;
        let (a, b) = (t.eval(x), libm::exp(x));
        worst = worst.max((a - b).abs() / b);
        if !(-7.0..2.1).contains(&x) {
            assert_eq!(a, b, "{x}");
        }
    }
    assert!(worst <= 4.0 * f64::EPSILON, "{worst:e}");
    // An interval too wide for a table falls back to libm everywhere.
    let wide = ExpTable::new(-1e9, 1e9);
    assert_eq!(wide.eval(0.3), libm::exp(0.3));
}

/// The tabulated ln x agrees with libm's to a few 1e-16 absolute (a few ulp of the friction law's
/// ln μ) from 1e-12 to 1e12, across the cell and octave boundaries, and is libm's where it falls
/// back (zero, subnormal, negative, non-finite).
#[test]
fn ln_table_is_libm_to_a_few_ulp() {
    let t = LnTable::new();
    let mut worst = 0.0f64;
    for i in 0..=400_000 {
        let x = libm::exp(-27.6 + 55.2 * i as f64 / 400_000.0);
        for x in [
            x,
            libm::nextafter(x, 0.0),
            libm::nextafter(x, f64::INFINITY),
        ] {
            let (a, b) = (t.eval(x), libm::log(x));
            worst = worst.max((a - b).abs() / b.abs().max(1.0));
        }
    }
    for k in -40..=40 {
        for m in 0..=128 {
            let x = libm::ldexp(1.0 + m as f64 / 128.0, k);
            let (a, b) = (t.eval(x), libm::log(x));
            worst = worst.max((a - b).abs() / b.abs().max(1.0));
        }
    }
    assert!(worst <= 3.0 * f64::EPSILON, "{worst:e}");
    for x in [0.0, -0.0, 1e-310, -1.0, f64::INFINITY, f64::NAN] {
        let (a, b) = (t.eval(x), libm::log(x));
        assert!(a == b || (a.is_nan() && b.is_nan()), "{x:e}: {a} vs {b}");
    }
}
