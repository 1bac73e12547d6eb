//! The drivetrain FMUs' exact partial derivatives ([`FmuModel::directional_derivative`], the
//! bodies of `fmi2GetDirectionalDerivative` and the fmi3 functions) against central finite
//! differences of their own state derivatives and outputs, through their adapters in process,
//! at several points of each model: the motor inside its torque limits, at the power limit and
//! at the rated torque (integrating or not), the shaft at rest and twisted, the propeller ahead,
//! astern, at bollard pull and where its torque coefficient is floored at 0. (The gear pair's are
//! tested through its C ABI in `fmus/beveloid_gear/tests/directional_derivatives.rs`.)

use beveloid::drivetrain::motor::{MotorFmu, MotorFmuParams};
use beveloid::drivetrain::propeller::{PropellerFmu, PropellerFmuParams};
use beveloid::drivetrain::shaft::{ShaftFmu, ShaftFmuParams};
use beveloid::variables::{state_count, Access, Causality, VarType};
use beveloid_fmi::fmi::FmuModel;

/// The unknowns' values of `m`: its Real outputs (table order), then its state derivatives.
fn values<M: FmuModel>(m: &M) -> Vec<f64> {
    let o = m.outputs();
    let mut v: Vec<f64> = M::variables()
        .iter()
        .filter_map(|var| match var.access {
            Access::Output { get, .. } if var.ty == VarType::Real => Some(get(&o)),
            _ => None,
        })
        .collect();
    let mut dx = vec![0.0; state_count(M::variables())];
    m.derivatives(&mut dx);
    v.extend(dx);
    v
}

/// The exact Jacobian column of known `j` (states first, then the Real inputs).
fn column<M: FmuModel>(m: &M, j: usize) -> Vec<f64> {
    let n = state_count(M::variables());
    let inputs = real_inputs::<M>().len();
    let (mut dx, mut du) = (vec![0.0; n], vec![0.0; inputs]);
    if j < n {
        dx[j] = 1.0;
    } else {
        du[j - n] = 1.0;
    }
    let mut dd = vec![0.0; n];
    let o = m
        .directional_derivative(&dx, &du, &mut dd)
        .expect("the model provides derivatives");
    let mut v: Vec<f64> = M::variables()
        .iter()
        .filter_map(|var| match var.access {
            Access::Output { get, .. } if var.ty == VarType::Real => Some(get(&o)),
            _ => None,
        })
        .collect();
    v.extend(dd);
    v
}

/// The value references of the Real inputs, in table order.
fn real_inputs<M: FmuModel>() -> Vec<usize> {
    M::variables()
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Input && v.ty == VarType::Real)
        .map(|(i, _)| i)
        .collect()
}

/// `m` moved by `h` along known `j`.
fn moved<M: FmuModel + Clone>(m: &M, j: usize, h: f64) -> M {
    let mut p = m.clone();
    let n = state_count(M::variables());
    if j < n {
        let mut x = vec![0.0; n];
        p.continuous_states(&mut x);
        x[j] += h;
        p.set_continuous_states(&x).unwrap();
    } else {
        let vr = real_inputs::<M>()[j - n];
        let Access::Param { get, set, .. } = M::variables()[vr].access else {
            unreachable!()
        };
        let mut params = p.params().clone();
        let value = get(&params) + h;
        set(&mut params, value);
        p.set_inputs(&params).unwrap();
    }
    p
}

/// The worst scaled error of the exact Jacobian of `m` against central differences (per entry
/// the excess over the differences' rounding bound, over the largest entry of its row scaled
/// by the knowns' magnitudes); every entry of a row whose exact entries are all 0 must be 0.
fn worst_error<M: FmuModel + Clone>(m: &M) -> f64 {
    let n = state_count(M::variables());
    let knowns = n + real_inputs::<M>().len();
    let mut x = vec![0.0; n];
    m.continuous_states(&mut x);
    let scale: Vec<f64> = (0..knowns)
        .map(|j| {
            let v = if j < n {
                x[j]
            } else {
                let vr = real_inputs::<M>()[j - n];
                let Access::Param { get, .. } = M::variables()[vr].access else {
                    unreachable!()
                };
                get(m.params())
            };
            v.abs().max(1.0)
        })
        .collect();
    let columns: Vec<Vec<f64>> = (0..knowns).map(|j| column(m, j)).collect();
    let mut worst = 0.0f64;
    for j in 0..knowns {
        let h = 1e-6 * scale[j];
        let (plus, minus) = (values(&moved(m, j, h)), values(&moved(m, j, -h)));
        for i in 0..plus.len() {
            let row: f64 = (0..knowns)
                .map(|k| columns[k][i].abs() * scale[k])
                .fold(0.0, f64::max);
            let fd = (plus[i] - minus[i]) / (2.0 * h);
            let rounding = 8.0 * f64::EPSILON * plus[i].abs().max(minus[i].abs()) / (2.0 * h);
            if row == 0.0 {
                assert!(
                    fd.abs() <= rounding,
                    "row {i}, known {j}: 0 exact, {fd:e} central"
                );
                continue;
            }
            let excess = ((columns[j][i] - fd).abs() - rounding).max(0.0);
            worst = worst.max(excess * scale[j] / row);
        }
    }
    worst
}

#[test]
fn the_motor_jacobian_matches_central_differences() {
    // (set-point, shaft speed, initial torque, rated power): inside the limits (integrating),
    // at the power limit, at the rated torque, and a braking command below −T_limit.
    let points = [
        (155.0, 150.0, 300.0, 250e3),
        (200.0, 150.0, 300.0, 1e4),
        (400.0, 100.0, 900.0, 250e3),
        (-50.0, 150.0, -200.0, 250e3),
    ];
    for (k, &(setpoint, speed, torque, power)) in points.iter().enumerate() {
        let mut p = MotorFmuParams::default();
        p.motor.speed_setpoint = setpoint;
        p.shaft_speed = speed;
        p.initial_torque = torque;
        p.motor.rated_power = power;
        let mut m = MotorFmu::exit_initialization(p, 0.0, None).unwrap();
        m.do_step(1e-3).unwrap();
        m.update_discrete_states();
        let e = worst_error(&m);
        eprintln!("motor point {k}: worst scaled error {e:e}");
        assert!(e < 1e-6, "motor point {k}: {e:e}");
    }
}

#[test]
fn the_shaft_jacobian_matches_central_differences() {
    // (speed_a, torque_b, initial_speed, initial_torque, driven_end): the driven-end inertia
    // at rest and twisted, and the massless coupling of two gear pairs.
    for (k, (speed_a, torque_b, initial_speed, initial_torque, driven_end)) in [
        (167.0, 0.0, 167.0, 0.0, 1),
        (150.0, 1200.0, 100.0, 800.0, 1),
        (150.0, 0.0, 100.0, 800.0, 2),
    ]
    .into_iter()
    .enumerate()
    {
        let p = ShaftFmuParams {
            speed_a,
            torque_b,
            initial_speed,
            initial_torque,
            driven_end,
            speed_b_input: 149.0,
            ..ShaftFmuParams::default()
        };
        let mut m = ShaftFmu::exit_initialization(p, 0.0, None).unwrap();
        m.do_step(1e-3).unwrap();
        let e = worst_error(&m);
        eprintln!("shaft point {k}: worst scaled error {e:e}");
        assert!(e < 1e-6, "shaft point {k}: {e:e}");
    }
}

#[test]
fn the_propeller_jacobian_matches_central_differences() {
    // (shaft speed, ship speed): ahead, astern, bollard pull, K_Q floored at 0 (J large).
    for (k, (speed, ship)) in [(167.0, 10.0), (-120.0, 6.0), (150.0, 0.0), (10.0, 20.0)]
        .into_iter()
        .enumerate()
    {
        let mut p = PropellerFmuParams {
            shaft_speed: speed,
            ..PropellerFmuParams::default()
        };
        p.propeller.ship_speed = ship;
        let m = PropellerFmu::exit_initialization(p, 0.0, None).unwrap();
        let e = worst_error(&m);
        eprintln!("propeller point {k}: worst scaled error {e:e}");
        assert!(e < 1e-6, "propeller point {k}: {e:e}");
    }
}
