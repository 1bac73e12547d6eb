use super::*;

const UM: f64 = 1e-6;
const MM: f64 = 1e-3;

fn spec(ra: f64, phases: Phases) -> SurfaceSpec {
    SurfaceSpec::from_ra(ra, 1.0 * MM, 10.0 * UM, phases)
}

/// Mean and arithmetic mean deviation of `p.height` on `n` midpoints of [0, L], computed here
/// independently of the calibration code.
fn ra_on_grid(p: &FractalProfile, n: usize) -> f64 {
    let l = p.sampling_length();
    let z: Vec<f64> = (0..n)
        .map(|k| p.height((k as f64 + 0.5) * l / n as f64))
        .collect();
    let mean = z.iter().sum::<f64>() / n as f64;
    z.iter().map(|v| (v - mean).abs()).sum::<f64>() / n as f64
}

#[test]
fn ra_is_calibrated_exactly_on_the_grid_and_closely_on_a_finer_one() {
    for (ra, phases) in [
        (0.2 * UM, Phases::Deterministic),
        (1.6 * UM, Phases::Seeded(7)),
    ] {
        let p = FractalProfile::new(&spec(ra, phases)).unwrap();
        let n = p.calibration_grid_points();
        assert_eq!(n, 2048, "grid for L/lambda_min <= 100 is the minimum");
        let on_grid = ra_on_grid(&p, n);
        assert!((on_grid / ra - 1.0).abs() < 1e-9, "{on_grid} vs {ra}");
        assert!((p.ra() / ra - 1.0).abs() < 1e-12);
        let fine = ra_on_grid(&p, 97 * n + 13);
        assert!(
            (fine / ra - 1.0).abs() < 0.03,
            "fine grid Ra {fine} vs {ra}"
        );
    }
}

#[test]
fn default_dimension_follows_the_ra_formula() {
    let ra = 0.8 * UM;
    let p = FractalProfile::new(&spec(ra, Phases::Deterministic)).unwrap();
    let expected = 1.528 / 0.8f64.powf(0.042);
    assert!((p.fractal_dimension() - expected).abs() < 1e-12);
    assert!((expected - 1.5424).abs() < 1e-3, "{expected}");
    // Rougher surfaces get a lower dimension.
    let rough = FractalProfile::new(&spec(3.2 * UM, Phases::Deterministic)).unwrap();
    assert!(rough.fractal_dimension() < p.fractal_dimension());
}

#[test]
fn harmonic_band_follows_sampling_length_and_cutoff() {
    let p = FractalProfile::new(&spec(UM, Phases::Deterministic)).unwrap();
    let h = p.harmonics();
    // gamma^18 = 1478/m (0.68 mm fits in 1 mm), gamma^28 = 8.5e4/m (11.7 um >= 10 um).
    assert_eq!((h[0].index, h.last().unwrap().index), (18, 28));
    assert!(1.0 / h[0].frequency <= MM && 1.0 / h[0].frequency * GAMMA > MM);
    assert!(p.shortest_wavelength() >= 10.0 * UM);
    assert!(p.shortest_wavelength() / GAMMA < 10.0 * UM);
}

/// Amplitude of the component at frequency f (1/m) of `p` over a long Hann-windowed record.
fn measured_amplitude(p: &FractalProfile, f: f64, window: f64, n: usize) -> f64 {
    let (mut re, mut im, mut wsum) = (0.0, 0.0, 0.0);
    for k in 0..n {
        let s = (k as f64 + 0.5) * window / n as f64;
        let w = 0.5 - 0.5 * (TAU * s / window).cos();
        let z = p.height(s);
        re += w * z * (TAU * f * s).cos();
        im += w * z * (TAU * f * s).sin();
        wsum += w;
    }
    2.0 * (re * re + im * im).sqrt() / wsum
}

/// Least-squares slope of y against x.
fn slope_fit(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx).powi(2)).sum();
    sxy / sxx
}

#[test]
fn spectrum_follows_the_weierstrass_mandelbrot_slope() {
    let d = 1.4;
    let mut sp = SurfaceSpec::from_ra(UM, MM, 20.0 * UM, Phases::Seeded(11));
    sp.fractal_dimension = Some(d);
    let p = FractalProfile::new(&sp).unwrap();
    // Analyse 20 sampling lengths at 8 points per shortest wavelength.
    let window = 20.0 * MM;
    let n = (8.0 * window / p.shortest_wavelength()).ceil() as usize;
    let (mut lf, mut la, mut lpsd) = (vec![], vec![], vec![]);
    for h in p.harmonics() {
        let a = measured_amplitude(&p, h.frequency, window, n);
        // Discrete line spectrum -> PSD: power a²/2 spread over the band (γ−1)f around f.
        lf.push(h.frequency.ln());
        la.push(a.ln());
        lpsd.push((a * a / (2.0 * (GAMMA - 1.0) * h.frequency)).ln());
        let expected = p.amplitude_scale() * GAMMA.powf(-(2.0 - d) * f64::from(h.index));
        assert!(
            (a / expected - 1.0).abs() < 2e-3,
            "n={} {a} vs {expected}",
            h.index
        );
    }
    let amp_slope = slope_fit(&lf, &la);
    assert!(
        (amp_slope + (2.0 - d)).abs() < 2e-3,
        "amplitude slope {amp_slope}"
    );
    let psd_slope = slope_fit(&lf, &lpsd);
    assert!(
        (psd_slope + (5.0 - 2.0 * d)).abs() < 4e-3,
        "PSD slope {psd_slope}"
    );
}

#[test]
fn seeded_phases_are_reproducible_bit_for_bit_and_seed_dependent() {
    let a = FractalProfile::new(&spec(UM, Phases::Seeded(2024))).unwrap();
    let b = FractalProfile::new(&spec(UM, Phases::Seeded(2024))).unwrap();
    let c = FractalProfile::new(&spec(UM, Phases::Seeded(2025))).unwrap();
    let mut max_diff: f64 = 0.0;
    for k in 0..500 {
        let s = k as f64 * 2.1e-6;
        assert_eq!(a.height(s).to_bits(), b.height(s).to_bits());
        max_diff = max_diff.max((a.height(s) - c.height(s)).abs());
    }
    assert_eq!(a, b);
    assert!(
        max_diff > 0.5 * UM,
        "different seeds must give different profiles"
    );
    // Same Ra whatever the phases.
    assert!((c.ra() / UM - 1.0).abs() < 1e-12);
}

#[test]
fn deterministic_profile_peaks_at_the_origin_and_max_bounds_the_flank() {
    let p = FractalProfile::new(&spec(0.4 * UM, Phases::Deterministic)).unwrap();
    assert!(p.harmonics().iter().all(|h| h.phase == 0.0));
    assert!((p.max_height() - p.height(0.0)).abs() < 1e-18);
    let q = FractalProfile::new(&spec(0.4 * UM, Phases::Seeded(5))).unwrap();
    for prof in [&p, &q] {
        let top = (0..20_001)
            .map(|k| prof.height(k as f64 * MM / 20_000.0))
            .fold(f64::MIN, f64::max);
        assert!(
            top <= prof.max_height() + 1e-6 * prof.ra(),
            "{top} > {}",
            prof.max_height()
        );
        assert!(top >= prof.max_height() - 1e-3 * prof.ra());
    }
    // Slope is the derivative of the height.
    let (s, h) = (0.37 * MM, 1e-9);
    let fd = (q.height(s + h) - q.height(s - h)) / (2.0 * h);
    assert!((q.slope(s) - fd).abs() < 1e-5 * q.slope(s).abs().max(1e-3));
}

#[test]
fn given_dimension_and_scale_are_used_directly() {
    let mut sp = spec(UM, Phases::Deterministic);
    sp.fractal_dimension = Some(1.5);
    sp.roughness_scale = Some(1e-10);
    let p = FractalProfile::new(&sp).unwrap();
    assert_eq!(p.fractal_dimension(), 1.5);
    assert!((p.roughness_scale() / 1e-10 - 1.0).abs() < 1e-12);
    assert!((p.amplitude_scale() - 1e-5).abs() < 1e-18);
    // z scales as G^(D−1): quadrupling G doubles every height when D = 1.5.
    sp.roughness_scale = Some(4e-10);
    let q = FractalProfile::new(&sp).unwrap();
    assert!((q.height(1e-4) / p.height(1e-4) - 2.0).abs() < 1e-12);
    assert!((q.ra() / p.ra() - 2.0).abs() < 1e-12);
}

#[test]
fn invalid_specs_are_rejected_with_the_parameter_named() {
    let ok = spec(UM, Phases::Deterministic);
    let cases: Vec<(SurfaceSpec, &str)> = vec![
        (
            SurfaceSpec {
                ra: 0.0,
                ..ok.clone()
            },
            "Ra",
        ),
        (
            SurfaceSpec {
                ra: f64::NAN,
                ..ok.clone()
            },
            "Ra",
        ),
        (
            SurfaceSpec {
                ra: 1.0,
                ..ok.clone()
            },
            "Ra",
        ), // default D below 1
        (
            SurfaceSpec {
                fractal_dimension: Some(2.0),
                ..ok.clone()
            },
            "fractal_dimension",
        ),
        (
            SurfaceSpec {
                fractal_dimension: Some(1.0),
                ..ok.clone()
            },
            "fractal_dimension",
        ),
        (
            SurfaceSpec {
                roughness_scale: Some(-1e-9),
                ..ok.clone()
            },
            "fractal_roughness",
        ),
        (
            SurfaceSpec {
                sampling_length: 0.0,
                ..ok.clone()
            },
            "sampling_length",
        ),
        (
            SurfaceSpec {
                cutoff_wavelength: 2.0 * MM,
                ..ok.clone()
            },
            "cutoff_wavelength",
        ),
        (
            SurfaceSpec {
                cutoff_wavelength: 0.0,
                ..ok.clone()
            },
            "cutoff_wavelength",
        ),
        (
            SurfaceSpec {
                cutoff_wavelength: 1e-9,
                ..ok.clone()
            },
            "cutoff_wavelength",
        ),
        (
            SurfaceSpec {
                cutoff_wavelength: 0.9 * MM,
                ..ok.clone()
            },
            "sampling_length",
        ),
    ];
    for (bad, name) in cases {
        let err = FractalProfile::new(&bad).unwrap_err().to_string();
        assert!(err.contains(&format!("{name} = ")), "{err}");
        assert!(err.contains("allowed"), "{err}");
    }
}
