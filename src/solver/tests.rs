//! Convergence-order and non-smooth-RHS checks of the integrators against known solutions.

use super::*;

/// y'' = -y, y(0) = 1, y'(0) = 0: y = cos t.
struct Oscillator;
impl OdeSystem<2> for Oscillator {
    fn rhs(&self, _t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
        dy[0] = y[1];
        dy[1] = -y[0];
    }
}

/// y' = y·cos t: y = exp(sin t) (non-autonomous).
struct ExpSin;
impl OdeSystem<1> for ExpSin {
    fn rhs(&self, t: f64, y: &[f64; 1], dy: &mut [f64; 1]) {
        dy[0] = y[0] * t.cos();
    }
}

fn run_to<I: Integrator<N>, S: OdeSystem<N>, const N: usize>(int: &mut I, sys: &S, t_end: f64) {
    while int.time() < t_end {
        int.step(sys, t_end).unwrap();
    }
}

fn observed_order(errors: &[f64]) -> Vec<f64> {
    errors.windows(2).map(|w| (w[0] / w[1]).log2()).collect()
}

#[test]
fn rk4_converges_with_order_four() {
    let errors: Vec<f64> = [0.2, 0.1, 0.05, 0.025]
        .iter()
        .map(|&h| {
            let mut rk = Rk4::new(&ExpSin, 0.0, [1.0], h);
            run_to(&mut rk, &ExpSin, 4.0);
            (rk.y[0] - 4f64.sin().exp()).abs()
        })
        .collect();
    for p in observed_order(&errors) {
        assert!((p - 4.0).abs() < 0.3, "order {p}, errors {errors:?}");
    }
}

/// With tolerances so loose that no step is rejected, DOPRI5 runs at its maximum step, so the
/// global error shows the method's order 5.
#[test]
fn dopri5_converges_with_order_five() {
    let errors: Vec<f64> = [0.4, 0.2, 0.1, 0.05]
        .iter()
        .map(|&h| {
            let mut opts = Dopri5Options::new(1e6, 1e6, h);
            opts.tol = Tolerances::uniform(1e6, 1e6);
            let mut dp = Dopri5::new(&Oscillator, 0.0, [1.0, 0.0], opts);
            run_to(&mut dp, &Oscillator, 10.0);
            (dp.y[0] - 10f64.cos()).abs()
        })
        .collect();
    for p in observed_order(&errors) {
        assert!((p - 5.0).abs() < 0.4, "order {p}, errors {errors:?}");
    }
}

/// The dense output is a 4th-order interpolant: the error at mid-step points falls by about 2^5
/// per halving of the step (local error O(h^5)).
#[test]
fn dopri5_dense_output_is_fourth_order() {
    let errors: Vec<f64> = [0.4, 0.2, 0.1]
        .iter()
        .map(|&h| {
            let opts = Dopri5Options::new(1e6, 1e6, h);
            let mut dp = Dopri5::new(&Oscillator, 0.0, [1.0, 0.0], opts);
            dp.h = h;
            dp.step(&Oscillator, f64::INFINITY).unwrap();
            let tm = 0.37 * h;
            (dp.interpolate(tm)[0] - tm.cos()).abs()
        })
        .collect();
    for p in observed_order(&errors) {
        assert!(p > 4.5, "local dense order {p}, errors {errors:?}");
    }
}

#[test]
fn dopri5_error_follows_the_tolerance() {
    let mut last = f64::INFINITY;
    for &tol in &[1e-5, 1e-7, 1e-9, 1e-11] {
        let mut dp = Dopri5::new(&ExpSin, 0.0, [1.0], Dopri5Options::new(tol, tol, 1.0));
        run_to(&mut dp, &ExpSin, 20.0);
        let err = (dp.y[0] - 20f64.sin().exp()).abs();
        assert!(err < 200.0 * tol, "tol {tol}: error {err}");
        assert!(err < last, "error must fall with the tolerance");
        last = err;
    }
}

/// Undamped oscillator with a dead zone |x| ≤ b (the backlash nonlinearity). Its period is known in
/// closed form: T = 2π/ω + 4b/(Aω), A the amplitude beyond the dead zone. The kinks of the force
/// must not stall the step control, and the period must come out right.
struct DeadZone {
    b: f64,
}
impl OdeSystem<2> for DeadZone {
    fn rhs(&self, _t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
        let x = y[0];
        let f = if x > self.b {
            x - self.b
        } else if x < -self.b {
            x + self.b
        } else {
            0.0
        };
        dy[0] = y[1];
        dy[1] = -f;
    }
}

#[test]
fn dopri5_handles_the_backlash_kink_and_gets_the_period() {
    let (b, a) = (0.5, 1.0);
    let sys = DeadZone { b };
    let period = 2.0 * std::f64::consts::PI + 4.0 * b / a;
    // Start at the outer turning point x = b + A, v = 0.
    let mut dp = Dopri5::new(
        &sys,
        0.0,
        [b + a, 0.0],
        Dopri5Options::new(1e-10, 1e-12, 0.5),
    );
    let periods = 50.0;
    run_to(&mut dp, &sys, periods * period);
    // Near the turning point the acceleration is -A, so the timing error is |v|/A.
    let timing_error = dp.y[1].abs() / a;
    assert!(
        timing_error / (periods * period) < 1e-7,
        "relative period error {}",
        timing_error / (periods * period)
    );
    assert!(
        (dp.y[0] - (b + a)).abs() < 1e-6,
        "x after 50 periods: {}",
        dp.y[0]
    );
    assert!(
        dp.accepted < 50_000,
        "{} steps: the kink stalls the step control",
        dp.accepted
    );
}

/// A damped oscillator (ω₀ = 1, ζ = 0.05) forced by twelve harmonics ω_n = 1.5ⁿ (up to 86 ω₀)
/// whose amplitudes 1.5^(n/2) grow with frequency, like the mesh damping's force on the
/// fractal STE's rate. Started on its steady-state solution x = Σ Re[A_n e^{i(ω_n t + n)}],
/// A_n = a_n/(ω₀² − ω_n² + 2iζω₀ω_n), it stays on it, so the error is known exactly.
struct BroadbandForced;

const BROADBAND: usize = 12;

fn broadband(n: usize) -> (f64, f64) {
    let omega = 1.5f64.powi(n as i32);
    (omega, omega.sqrt())
}

impl BroadbandForced {
    /// The exact solution (x, ẋ) at t.
    fn exact(t: f64) -> [f64; 2] {
        let (mut x, mut v) = (0.0, 0.0);
        for n in 0..BROADBAND {
            let (w, a) = broadband(n);
            // A = a / (re + i im): |A| and its phase lag.
            let (re, im) = (1.0 - w * w, 2.0 * 0.05 * w);
            let (mag, lag) = (a / re.hypot(im), im.atan2(re));
            let phase = w * t + n as f64 - lag;
            x += mag * phase.cos();
            v -= mag * w * phase.sin();
        }
        [x, v]
    }
}

impl OdeSystem<2> for BroadbandForced {
    fn rhs(&self, t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
        let force: f64 = (0..BROADBAND)
            .map(|n| {
                let (w, a) = broadband(n);
                a * (w * t + n as f64).cos()
            })
            .sum();
        dy[0] = y[1];
        dy[1] = force - 2.0 * 0.05 * y[1] - y[0];
    }
}

/// Under broadband forcing the error estimate grows much faster with the step than h⁵; the
/// H211PI filter steers below that edge and seldom overshoots into a rejected step (1.7 % here;
/// Hairer's PI controller, tuned for h⁵, rejects 12 %), and the solution stays within the
/// tolerance's reach of the exact one.
#[test]
fn dopri5_step_filter_rides_broadband_forcing_with_few_rejections() {
    let sys = BroadbandForced;
    let mut dp = Dopri5::new(
        &sys,
        0.0,
        BroadbandForced::exact(0.0),
        Dopri5Options::new(1e-7, 1e-9, 1.0),
    );
    let mut worst = 0.0f64;
    while dp.t < 200.0 {
        dp.step(&sys, 200.0).unwrap();
        worst = worst.max((dp.y[0] - BroadbandForced::exact(dp.t)[0]).abs());
    }
    let rejected = dp.rejected as f64 / (dp.accepted + dp.rejected) as f64;
    assert!(rejected < 0.04, "rejected share {rejected}");
    assert!(worst < 1e-6, "largest |x - x_exact| {worst:e}");
}

/// Solver errors write times as the FMI layer's log lines do: an absurd time in scientific
/// notation, an ordinary one as Rust writes it.
#[test]
fn solver_errors_write_absurd_times_in_scientific_notation() {
    let huge = SolverError::TooManySteps { t: 1e300 }.to_string();
    assert_eq!(
        huge,
        "too many solver steps for one call, stopped at t = 1e300 s"
    );
    let plain = SolverError::StepSizeUnderflow { t: 1e10, h: 2e-6 }.to_string();
    assert_eq!(
        plain,
        "step size underflow at t = 10000000000 s (h = 2e-6 s)"
    );
}

/// The max norm in mapped coordinates: the largest scaled component of T·e, each scaled by
/// atol + rtol·max(|(T·y)_i|, |(T·y_new)_i|), against the same norm worked out by hand.
#[test]
fn the_error_norm_measures_the_mapped_coordinates() {
    // z = [y0 − y1, (y0 + y1)/2]: a relative coordinate and a mean.
    let tol = Tolerances {
        rtol: [0.1, 0.0],
        atol: [1.0, 2.0],
        coordinates: Some(Box::new([[1.0, -1.0], [0.5, 0.5]])),
        norm: Norm::Max,
    };
    let (err, y, y_new) = ([3.0, 1.0], [10.0, 0.0], [20.0, 30.0]);
    // T·e = [2, 2]; T·y = [10, 5], T·y_new = [−10, 25]: scales 1 + 0.1·10 = 2 and 2.
    assert_eq!(tol.error_norm(&err, &y, &y_new), 1.0);
    let rms = Tolerances {
        norm: Norm::Rms,
        ..tol.clone()
    };
    assert_eq!(rms.error_norm(&err, &y, &y_new), 1.0);
    let (err, y_new) = ([3.0, -1.0], [20.0, -30.0]);
    // T·e = [4, 1]; T·y_new = [50, −5]: scales 1 + 0.1·50 = 6 and 2.
    assert_eq!(tol.error_norm(&err, &y, &y_new), 4.0 / 6.0);
    assert!(tol.error_norm(&[f64::NAN, 0.0], &y, &y_new).is_nan());
    // Without a map, the state's components and the RMS norm.
    let plain = Tolerances::<2>::uniform(0.0, 1.0);
    assert_eq!(plain.error_norm(&[3.0, 4.0], &y, &y_new), (12.5f64).sqrt());
}
