//! The exact partial derivatives of the gear library through its C ABI: every directional
//! derivative of `fmi2GetDirectionalDerivative` (Model Exchange: the state derivatives and the
//! Real outputs with respect to the continuous states and the input torques) equals central
//! finite differences of `fmi2GetDerivatives` and `fmi2GetReal` at many states (drive-flank
//! contact, separated in the dead zone, coast-flank impact) of four parameter sets (the full
//! model in both drive modes, the harmonic stiffness with the tabulated friction, the cheap
//! model without translations); FMI 3.0's `fmi3GetDirectionalDerivative` gives the same bits and
//! `fmi3GetAdjointDerivative` the transposed products; Co-Simulation gives the outputs'
//! derivatives with respect to the inputs; bad arguments (unknown value references, a vr that is
//! neither an unknown nor a known, NULL arrays, wrong sizes, the wrong interface or state) are
//! errors with a logged message, and thousands of random argument sets never crash.

mod common;

use beveloid::simulation::variables::variables;
use beveloid::variables::{Access, VarType};
use common::fmi3::{Fmu3, Inst3};
use common::*;
use std::ptr::{null, null_mut};

/// The unknowns of Model Exchange: every Real output, then every state derivative (vrs).
fn unknowns() -> Vec<u32> {
    let mut u = output_refs(VarType::Real);
    u.extend(
        variables()
            .iter()
            .enumerate()
            .filter_map(|(i, v)| match v.access {
                Access::Derivative { .. } => Some(i as u32),
                _ => None,
            }),
    );
    u
}

/// The knowns of Model Exchange with the scale of each (its nominal): the continuous states in
/// state order, then the two input torques.
fn knowns() -> Vec<(u32, f64)> {
    let vars = variables();
    let mut k: Vec<(u32, f64)> = vars
        .iter()
        .filter_map(|v| match v.access {
            Access::Derivative { of, nominal, .. } => Some((vr(of), nominal)),
            _ => None,
        })
        .collect();
    k.extend(["drive.torque", "load.torque"].map(|n| (vr(n), 100.0)));
    k
}

/// `fmi2GetDirectionalDerivative` of `unknowns` along `seed` over `knowns`.
fn directional(inst: &Inst, unknowns: &[u32], knowns: &[u32], seed: &[f64]) -> (i32, Vec<f64>) {
    let mut out = vec![f64::NAN; unknowns.len()];
    // SAFETY: a live instance; arrays of the lengths passed (seed as long as knowns).
    let s = unsafe {
        (inst.fmu.f.fmi2GetDirectionalDerivative)(
            inst.c,
            unknowns.as_ptr(),
            unknowns.len(),
            knowns.as_ptr(),
            knowns.len(),
            seed.as_ptr(),
            out.as_mut_ptr(),
        )
    };
    (s, out)
}

/// FMI 3.0's directional (`adjoint` false) or adjoint derivative.
fn partial3(
    inst: &Inst3,
    adjoint: bool,
    unknowns: &[u32],
    knowns: &[u32],
    seed: &[f64],
) -> (i32, Vec<f64>) {
    let n_out = if adjoint {
        knowns.len()
    } else {
        unknowns.len()
    };
    let mut out = vec![f64::NAN; n_out];
    let f = if adjoint {
        inst.fmu.f.fmi3GetAdjointDerivative
    } else {
        inst.fmu.f.fmi3GetDirectionalDerivative
    };
    // SAFETY: a live instance; arrays of the lengths passed.
    let s = unsafe {
        f(
            inst.c,
            unknowns.as_ptr(),
            unknowns.len(),
            knowns.as_ptr(),
            knowns.len(),
            seed.as_ptr(),
            seed.len(),
            out.as_mut_ptr(),
            out.len(),
        )
    };
    (s, out)
}

/// The unknowns' values at the instance's current point: Real outputs, then derivatives.
fn values(inst: &Inst, unknowns: &[u32], n_outputs: usize) -> Vec<f64> {
    let (s, mut v) = inst.get_reals(&unknowns[..n_outputs]);
    assert_eq!(s, OK, "{:?}", inst.log.messages());
    let (s, dx) = inst.derivatives(n_states());
    assert_eq!(s, OK);
    v.extend(dx);
    v
}

/// Brings a Model Exchange instance configured by `configure` into continuous-time mode.
fn exchange<'a>(fmu: &'a Fmu, configure: &dyn Fn(&Inst)) -> Inst<'a> {
    let inst = fmu.exchange_instance("jacobian");
    configure(&inst);
    inst.initialize(None);
    let mut info = beveloid_fmi::fmi::types::fmi2EventInfo::default();
    // SAFETY: a live instance and a live out-pointer.
    assert_eq!(
        unsafe { (inst.fmu.f.fmi2NewDiscreteStates)(inst.c, &mut info) },
        OK
    );
    assert_eq!(inst.enter_continuous(), OK);
    // Off the mesh table's grid in the nominal-speed mode, whose phase follows the time.
    assert_eq!(inst.set_time(T), OK);
    inst
}

/// The time of the test states (s).
const T: f64 = 1.234_567e-4;

/// A small deterministic pseudo-random number in [−1, 1).
fn noise(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6_364_136_223_846_793_005)
        .wrapping_add(1_442_695_040_888_963_407);
    (*seed >> 11) as f64 / (1u64 << 52) as f64 - 1.0
}

/// The contact regimes of the test states.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Regime {
    Drive,
    Separated,
    Coast,
}

/// Moves the pinion's rotation so that δ is at `target` (m): Newton on mesh.dte.
fn place_delta(inst: &Inst, x: &mut [f64], target: f64) {
    let theta = 3;
    for _ in 0..6 {
        assert_eq!(inst.set_states(x), OK);
        let d0 = inst.get_real("mesh.dte");
        let h = 1e-7;
        x[theta] += h;
        assert_eq!(inst.set_states(x), OK);
        let slope = (inst.get_real("mesh.dte") - d0) / h;
        x[theta] -= h;
        x[theta] += (target - d0) / slope;
    }
    assert_eq!(inst.set_states(x), OK);
}

/// Test states of a configured instance: drive contact (near the static equilibrium), separated
/// (mid dead zone) and coast impact, each with perturbed translations and rates, kept away from
/// the cell edges of the mesh table (where the derivative of the interpolant jumps) and from the
/// contact thresholds by far more than the finite-difference steps.
fn test_states(inst: &Inst, count: usize, seed: &mut u64) -> Vec<(Regime, Vec<f64>)> {
    let (s, x0) = inst.states(n_states());
    assert_eq!(s, OK);
    let drive = inst.get_real("mesh.drive_threshold");
    let coast = inst.get_real("mesh.coast_threshold");
    let loaded = inst.get_real("mesh.dte") - drive;
    assert!(loaded > 0.0, "the static equilibrium is in drive contact");
    let mut out = Vec::new();
    let mut attempts = 0;
    while out.len() < 3 * count {
        attempts += 1;
        assert!(attempts < 100 * count, "no admissible test states");
        let regime = [Regime::Drive, Regime::Separated, Regime::Coast][out.len() % 3];
        let mut x = x0.clone();
        for (i, xi) in x.iter_mut().enumerate() {
            let scale = [1e-7, 1e-7, 1e-7, 0.0, 1e-7, 1e-7, 1e-7, 1e-5][i % 8];
            let rate = if i >= 8 {
                [1e-3, 1e-3, 1e-3, 0.5, 1e-3, 1e-3, 1e-3, 0.5][i - 8]
            } else {
                0.0
            };
            *xi += scale * noise(seed) + rate * noise(seed);
        }
        let target = match regime {
            Regime::Drive => drive + loaded * (1.0 + 0.3 * noise(seed)),
            Regime::Separated => 0.5 * (drive + coast) + 0.2 * (drive - coast) * noise(seed),
            Regime::Coast => coast - loaded * (1.0 + 0.3 * noise(seed)),
        };
        place_delta(inst, &mut x, target);
        let contact = inst.get_integers(&[vr("mesh.contact")]).1[0];
        let expected = match regime {
            Regime::Drive => 1,
            Regime::Separated => 0,
            Regime::Coast => -1,
        };
        // Away from a cell edge of the table (4096 cells per mesh cycle).
        let cell = (inst.get_real("mesh.phase") * 4096.0).fract();
        if contact == expected && (0.02..0.98).contains(&cell) {
            out.push((regime, x));
        }
    }
    out
}

/// The worst error of the exact Jacobian against central differences at every test state of a
/// configured instance: per entry |J − FD| scaled by the known's nominal, over the largest
/// scaled entry of its row. Also checks FMI 3.0 against FMI 2.0 on the same states.
fn check(name: &str, configure: &dyn Fn(&Inst), configure3: &dyn Fn(&Inst3), count: usize) {
    let (fmu, fmu3) = (Fmu::load(), Fmu3::load());
    let inst = exchange(&fmu, configure);
    let inst3 = fmu3.me_instance("jacobian3");
    configure3(&inst3);
    inst3.initialize(None);
    assert_eq!(inst3.update_discrete_states().0, common::fmi3::OK);
    assert_eq!(inst3.enter_continuous(), common::fmi3::OK);
    assert_eq!(inst3.set_time(T), common::fmi3::OK);
    let unknowns = unknowns();
    let n_outputs = output_refs(VarType::Real).len();
    let knowns = knowns();
    let known_vrs: Vec<u32> = knowns.iter().map(|k| k.0).collect();
    let n = n_states();
    let mut seed = 0x5eed_u64 ^ name.len() as u64;
    let mut worst = (0.0f64, String::new());
    for (regime, x) in test_states(&inst, count, &mut seed) {
        assert_eq!(inst.set_states(&x), OK);
        // The exact Jacobian, one column per known.
        let mut columns = Vec::new();
        for &known in &known_vrs {
            let (s, col) = directional(&inst, &unknowns, &[known], &[1.0]);
            assert_eq!(s, OK, "{:?}", inst.log.messages());
            columns.push(col);
        }
        // Central differences, with the bound of their rounding error.
        let (mut fd, mut rounding) = (Vec::new(), Vec::new());
        for (j, &(known, nominal)) in knowns.iter().enumerate() {
            let h = 1e-4 * nominal;
            let at = |sign: f64| {
                if j < n {
                    let mut y = x.clone();
                    y[j] += sign * h;
                    assert_eq!(inst.set_states(&y), OK);
                } else {
                    let base = inst.get_reals(&[known]).1[0];
                    assert_eq!(
                        unsafe { (inst.fmu.f.fmi2SetReal)(inst.c, &known, 1, &(base + sign * h)) },
                        OK
                    );
                }
                let v = values(&inst, &unknowns, n_outputs);
                if j < n {
                    assert_eq!(inst.set_states(&x), OK);
                } else {
                    let moved = inst.get_reals(&[known]).1[0];
                    let back = moved - sign * h;
                    assert_eq!(
                        unsafe { (inst.fmu.f.fmi2SetReal)(inst.c, &known, 1, &back) },
                        OK
                    );
                }
                v
            };
            let (plus, minus) = (at(1.0), at(-1.0));
            rounding.push(
                plus.iter()
                    .zip(&minus)
                    .map(|(p, m)| 8.0 * f64::EPSILON * p.abs().max(m.abs()) / (2.0 * h))
                    .collect::<Vec<f64>>(),
            );
            fd.push(
                plus.iter()
                    .zip(&minus)
                    .map(|(p, m)| (p - m) / (2.0 * h))
                    .collect::<Vec<f64>>(),
            );
        }
        for (i, &u) in unknowns.iter().enumerate() {
            let row_scale = (0..knowns.len())
                .map(|j| columns[j][i].abs() * knowns[j].1)
                .fold(0.0, f64::max);
            for j in 0..knowns.len() {
                let (exact, numeric) = (columns[j][i], fd[j][i]);
                let excess = ((exact - numeric).abs() - rounding[j][i]).max(0.0);
                let err = excess * knowns[j].1 / row_scale.max(1e-300);
                if row_scale == 0.0 {
                    assert_eq!(
                        numeric,
                        0.0,
                        "{}: d/d{} is 0, not {numeric}",
                        variables()[u as usize].name,
                        variables()[knowns[j].0 as usize].name
                    );
                    continue;
                }
                if err > worst.0 {
                    worst = (
                        err,
                        format!(
                            "{name} {regime:?}: d {} / d {}: exact {exact:e}, central {numeric:e}",
                            variables()[u as usize].name,
                            variables()[knowns[j].0 as usize].name
                        ),
                    );
                }
            }
        }
        // FMI 3.0 at the same point: the same bits, and the adjoint is the transpose.
        assert_eq!(inst3.set_states(&x), common::fmi3::OK);
        let seed_k: Vec<f64> = (0..knowns.len()).map(|_| noise(&mut seed)).collect();
        let (s2, d2) = directional(&inst, &unknowns, &known_vrs, &seed_k);
        let (s3, d3) = partial3(&inst3, false, &unknowns, &known_vrs, &seed_k);
        assert_eq!((s2, s3), (OK, common::fmi3::OK));
        assert!(same_bits(&d2, &d3), "{name}: FMI 3.0 differs from FMI 2.0");
        for (i, d) in d2.iter().enumerate() {
            let sum: f64 = (0..knowns.len()).map(|j| columns[j][i] * seed_k[j]).sum();
            let scale: f64 = (0..knowns.len())
                .map(|j| (columns[j][i] * seed_k[j]).abs())
                .sum();
            assert!((d - sum).abs() <= 1e-12 * scale, "{name}: J·v of row {i}");
        }
        let seed_u: Vec<f64> = (0..unknowns.len()).map(|_| noise(&mut seed)).collect();
        let (s, adjoint) = partial3(&inst3, true, &unknowns, &known_vrs, &seed_u);
        assert_eq!(s, common::fmi3::OK, "{:?}", inst3.log.messages());
        for (j, a) in adjoint.iter().enumerate() {
            let sum: f64 = (0..unknowns.len()).map(|i| columns[j][i] * seed_u[i]).sum();
            let scale: f64 = (0..unknowns.len())
                .map(|i| (columns[j][i] * seed_u[i]).abs())
                .sum();
            assert!(
                (a - sum).abs() <= 1e-12 * scale.max(1e-300),
                "{name}: vᵀJ of column {j}"
            );
        }
    }
    eprintln!("{name}: worst scaled error {:e} ({})", worst.0, worst.1);
    assert!(worst.0 < 1e-6, "{name}: {:e} at {}", worst.0, worst.1);
}

#[test]
fn the_full_model_at_nominal_speed_matches_central_differences() {
    check("nominal", &|_| {}, &|_| {}, 3);
}

#[test]
fn the_full_model_in_the_drivetrain_mode_matches_central_differences() {
    check(
        "drivetrain",
        &|i| assert_eq!(i.set_integer("model.drive_mode", 2), OK),
        &|i| assert_eq!(i.set_int32("model.drive_mode", 2), common::fmi3::OK),
        3,
    );
}

#[test]
fn the_harmonic_stiffness_with_tabulated_friction_matches_central_differences() {
    check(
        "harmonic stiffness",
        &|i| {
            assert_eq!(i.set_integer("model.drive_mode", 2), OK);
            assert_eq!(i.set_integer("mesh.stiffness_model", 2), OK);
            assert_eq!(i.set_real("mesh.ste_amplitude", 5e-6), OK);
        },
        &|i| {
            assert_eq!(i.set_int32("model.drive_mode", 2), common::fmi3::OK);
            assert_eq!(i.set_int32("mesh.stiffness_model", 2), common::fmi3::OK);
            assert_eq!(i.set_float64("mesh.ste_amplitude", 5e-6), common::fmi3::OK);
        },
        2,
    );
}

#[test]
fn the_cheap_torsional_model_matches_central_differences() {
    let both =
        |set_b: &dyn Fn(&str, bool), set_i: &dyn Fn(&str, i32), set_r: &dyn Fn(&str, f64)| {
            set_i("mesh.stiffness_model", 2);
            set_b("model.roughness", false);
            set_b("model.friction", false);
            set_i("model.drive_mode", 2);
            set_b("model.translational_dofs", false);
            set_b("mesh.damping_in_contact_only", true);
            set_r("drive.torque_fluctuation", 20.0);
            set_r("mesh.ste_amplitude", 5e-6);
        };
    check(
        "cheap",
        &|i| {
            both(
                &|n, v| assert_eq!(i.set_boolean(n, v), OK, "{n}"),
                &|n, v| assert_eq!(i.set_integer(n, v), OK, "{n}"),
                &|n, v| assert_eq!(i.set_real(n, v), OK, "{n}"),
            )
        },
        &|i| {
            both(
                &|n, v| assert_eq!(i.set_boolean(n, v), common::fmi3::OK, "{n}"),
                &|n, v| assert_eq!(i.set_int32(n, v), common::fmi3::OK, "{n}"),
                &|n, v| assert_eq!(i.set_float64(n, v), common::fmi3::OK, "{n}"),
            )
        },
        2,
    );
}

/// Co-Simulation: the outputs' derivatives with respect to the inputs (only
/// drive.holding_torque depends on them, with the factors of the speed-holding drive), equal to
/// central differences; states and derivatives are not knowns and unknowns there.
#[test]
fn co_simulation_gives_the_outputs_derivatives_with_respect_to_the_inputs() {
    let fmu = Fmu::load();
    let inst = fmu.instance("cs", false);
    inst.initialize(None);
    assert_eq!(inst.do_step(0.0, 1e-4), OK);
    let outs = output_refs(VarType::Real);
    let holding = outs
        .iter()
        .position(|&v| v == vr("drive.holding_torque"))
        .unwrap();
    for input in ["drive.torque", "load.torque"] {
        let (s, d) = directional(&inst, &outs, &[vr(input)], &[1.0]);
        assert_eq!(s, OK, "{:?}", inst.log.messages());
        let base = inst.get_real(input);
        let h = 1e-2;
        let at = |v: f64| {
            assert_eq!(inst.set_real(input, v), OK);
            inst.get_reals(&outs).1
        };
        let (p, m) = (at(base + h), at(base - h));
        at(base);
        for (i, &di) in d.iter().enumerate() {
            let fd = (p[i] - m[i]) / (2.0 * h);
            if i == holding {
                assert!(
                    di != 0.0 && (di - fd).abs() <= 1e-6 * di.abs(),
                    "{input}: {di} vs {fd}"
                );
            } else {
                assert_eq!(
                    (di, fd),
                    (0.0, 0.0),
                    "{}",
                    variables()[outs[i] as usize].name
                );
            }
        }
    }
    let der = vr("der(state.pinion.omega)");
    assert_eq!(
        directional(&inst, &[der], &[vr("drive.torque")], &[1.0]).0,
        ERROR
    );
    assert!(inst.logged(&[
        "fmi2GetDirectionalDerivative: ",
        "not an unknown",
        "(in Co-Simulation)"
    ]));
    let state = vr("state.pinion.theta");
    assert_eq!(directional(&inst, &outs[..1], &[state], &[1.0]).0, ERROR);
    assert!(inst.logged(&["not a known", "(in Co-Simulation)"]));
}

/// Bad arguments are fmi2Error / fmi3Error with a message naming the problem; nothing crashes
/// and the instance stays usable.
#[test]
fn bad_arguments_are_errors_with_a_message() {
    let fmu = Fmu::load();
    let inst = exchange(&fmu, &|i| cheap(i));
    let (u, k) = (vr("mesh.force"), vr("state.pinion.theta"));
    let n_vars = variables().len() as u32;
    let parameter = vr("mesh.k_mean");
    let state_var = vr("state.pinion.x");
    type Case<'a> = (&'a str, Box<dyn Fn() -> i32 + 'a>, &'a [&'a str]);
    let cases: Vec<Case> = vec![
        (
            "unknown vr",
            Box::new(|| directional(&inst, &[n_vars + 7], &[k], &[1.0]).0),
            &["unknown value reference", "among the unknowns"],
        ),
        (
            "unknown known vr",
            Box::new(|| directional(&inst, &[u], &[u32::MAX], &[1.0]).0),
            &["unknown value reference 4294967295 among the knowns"],
        ),
        (
            "parameter as unknown",
            Box::new(|| directional(&inst, &[parameter], &[k], &[1.0]).0),
            &["mesh.k_mean", "is not an unknown"],
        ),
        (
            "state as unknown",
            Box::new(|| directional(&inst, &[state_var], &[k], &[1.0]).0),
            &["state.pinion.x", "is not an unknown"],
        ),
        (
            "output as known",
            Box::new(|| directional(&inst, &[u], &[u], &[1.0]).0),
            &["mesh.force", "is not a known"],
        ),
        (
            "parameter as known",
            Box::new(|| directional(&inst, &[u], &[parameter], &[1.0]).0),
            &["mesh.k_mean", "is not a known"],
        ),
        (
            "Integer output",
            Box::new(|| directional(&inst, &[vr("mesh.contact")], &[k], &[1.0]).0),
            &["mesh.contact", "is not an unknown"],
        ),
        (
            "non-finite seed",
            Box::new(|| directional(&inst, &[u], &[k], &[f64::NAN]).0),
            &["seed[0] = NaN"],
        ),
        // SAFETY: NULL arrays with non-zero lengths: the FMU must refuse them unread.
        (
            "NULL unknowns",
            Box::new(|| unsafe {
                (inst.fmu.f.fmi2GetDirectionalDerivative)(inst.c, null(), 1, &k, 1, &1.0, &mut 0.0)
            }),
            &["vUnknown_ref[] is NULL"],
        ),
        (
            "NULL knowns",
            Box::new(|| unsafe {
                (inst.fmu.f.fmi2GetDirectionalDerivative)(inst.c, &u, 1, null(), 1, &1.0, &mut 0.0)
            }),
            &["vKnown_ref[] is NULL"],
        ),
        (
            "NULL seed",
            Box::new(|| unsafe {
                (inst.fmu.f.fmi2GetDirectionalDerivative)(inst.c, &u, 1, &k, 1, null(), &mut 0.0)
            }),
            &["dvKnown[] is NULL"],
        ),
        (
            "NULL sensitivity",
            Box::new(|| unsafe {
                (inst.fmu.f.fmi2GetDirectionalDerivative)(inst.c, &u, 1, &k, 1, &1.0, null_mut())
            }),
            &["dvUnknown[] is NULL"],
        ),
        (
            "NULL instance",
            Box::new(|| unsafe {
                (inst.fmu.f.fmi2GetDirectionalDerivative)(null_mut(), &u, 1, &k, 1, &1.0, &mut 0.0)
            }),
            &[],
        ),
    ];
    for (what, call, parts) in cases {
        inst.log.clear();
        assert_eq!(call(), ERROR, "{what}");
        if !parts.is_empty() {
            assert!(
                inst.logged(&["fmi2GetDirectionalDerivative: "]),
                "{what}: {:?}",
                inst.log.messages()
            );
            assert!(inst.logged(parts), "{what}: {:?}", inst.log.messages());
        }
    }
    // Empty requests are fine, and the instance is still usable.
    assert_eq!(directional(&inst, &[], &[], &[]).0, OK);
    let (s, d) = directional(&inst, &[u], &[k], &[1.0]);
    assert!(
        s == OK && d[0].is_finite() && d[0] != 0.0,
        "{:?}",
        inst.log.messages()
    );

    // FMI 3.0: the lengths must be those of the knowns and unknowns.
    let fmu3 = Fmu3::load();
    let i3 = fmu3.me_instance("bad3");
    i3.cheap();
    i3.initialize(None);
    let mut out = [0.0; 4];
    let mut call3 = |adjoint: bool, n_seed: usize, n_sens: usize| {
        let f = if adjoint {
            i3.fmu.f.fmi3GetAdjointDerivative
        } else {
            i3.fmu.f.fmi3GetDirectionalDerivative
        };
        // SAFETY: arrays of at least the lengths passed (out has 4 elements, seed 1).
        unsafe {
            f(
                i3.c,
                &u,
                1,
                [k, k].as_ptr(),
                2,
                [1.0, 2.0, 3.0].as_ptr(),
                n_seed,
                out.as_mut_ptr(),
                n_sens,
            )
        }
    };
    assert_eq!(
        call3(false, 2, 1),
        common::fmi3::OK,
        "{:?}",
        i3.log.messages()
    );
    assert_eq!(call3(false, 3, 1), common::fmi3::ERROR);
    assert!(i3.logged(&["fmi3GetDirectionalDerivative: ", "nSeed = 3", "2 elements"]));
    assert_eq!(call3(false, 2, 2), common::fmi3::ERROR);
    assert!(i3.logged(&["nSensitivity = 2", "1 elements"]));
    assert_eq!(
        call3(true, 1, 2),
        common::fmi3::OK,
        "{:?}",
        i3.log.messages()
    );
    assert_eq!(call3(true, 2, 2), common::fmi3::ERROR);
    assert!(i3.logged(&["fmi3GetAdjointDerivative: ", "nSeed = 2", "1 elements"]));
    // The derivatives of the initialization are not provided (in initialization mode).
    let i4 = fmu3.me_instance("init3");
    i4.cheap();
    assert_eq!(i4.enter(None), common::fmi3::OK);
    assert_eq!(
        partial3(&i4, false, &[u], &[k], &[1.0]).0,
        common::fmi3::ERROR
    );
    assert!(i4.logged(&["fmi3GetDirectionalDerivative: ", "after initialization"]));
    // Before initialization (instantiated): the state machine refuses.
    let i5 = fmu3.me_instance("instantiated3");
    assert_eq!(
        partial3(&i5, false, &[u], &[k], &[1.0]).0,
        common::fmi3::ERROR
    );
    assert!(i5.logged(&["illegal call sequence"]));
}

/// Random arguments (value references in and out of the table, any lengths up to the buffers',
/// seeds with NaN and infinities) on Model Exchange and Co-Simulation instances, FMI 2.0 and
/// 3.0: every call returns OK (with finite sensitivities) or Error with a logged message, and
/// the instance still computes a valid derivative afterwards.
#[test]
fn random_arguments_never_crash() {
    let (fmu, fmu3) = (Fmu::load(), Fmu3::load());
    let me = exchange(&fmu, &|i| cheap(i));
    let cs = fmu.instance("cs", false);
    cheap(&cs);
    cs.initialize(None);
    let me3 = fmu3.me_instance("me3");
    me3.cheap();
    me3.initialize(None);
    let n_vars = variables().len() as u64;
    let mut seed = 0xfade_u64;
    let pick = |seed: &mut u64, n: u64| ((noise(seed) + 1.0) * 0.5 * n as f64) as u64;
    let (u, k) = (vr("mesh.force"), vr("state.pinion.theta"));
    for round in 0..3000 {
        let n_u = pick(&mut seed, 6) as usize;
        let n_k = pick(&mut seed, 6) as usize;
        let refs = |seed: &mut u64, n: usize| -> Vec<u32> {
            (0..n)
                .map(|_| pick(seed, n_vars + 3) as u32)
                .collect::<Vec<u32>>()
        };
        let (unknowns, knowns) = (refs(&mut seed, n_u), refs(&mut seed, n_k));
        let seeds: Vec<f64> = (0..8)
            .map(|_| match pick(&mut seed, 10) {
                0 => f64::NAN,
                1 => f64::INFINITY,
                _ => noise(&mut seed) * 1e3,
            })
            .collect();
        let mut out = vec![f64::NAN; 8];
        let (status, logged, sensitivity) = match round % 3 {
            0 | 1 => {
                let inst = if round % 3 == 0 { &me } else { &cs };
                inst.log.clear();
                // SAFETY: arrays of at least the lengths passed (seed and out have 8 elements).
                let s = unsafe {
                    (inst.fmu.f.fmi2GetDirectionalDerivative)(
                        inst.c,
                        unknowns.as_ptr(),
                        n_u,
                        knowns.as_ptr(),
                        n_k,
                        seeds.as_ptr(),
                        out.as_mut_ptr(),
                    )
                };
                (
                    s,
                    inst.logged(&["fmi2GetDirectionalDerivative: "]),
                    &out[..n_u],
                )
            }
            _ => {
                let adjoint = noise(&mut seed) > 0.0;
                let n_seed = pick(&mut seed, 7) as usize;
                let n_sens = pick(&mut seed, 7) as usize;
                let f = if adjoint {
                    me3.fmu.f.fmi3GetAdjointDerivative
                } else {
                    me3.fmu.f.fmi3GetDirectionalDerivative
                };
                me3.log.clear();
                // SAFETY: arrays of at least the lengths passed.
                let s = unsafe {
                    f(
                        me3.c,
                        unknowns.as_ptr(),
                        n_u,
                        knowns.as_ptr(),
                        n_k,
                        seeds.as_ptr(),
                        n_seed,
                        out.as_mut_ptr(),
                        n_sens,
                    )
                };
                let function = if adjoint {
                    "fmi3GetAdjointDerivative: "
                } else {
                    "fmi3GetDirectionalDerivative: "
                };
                (s, me3.logged(&[function]), &out[..n_sens])
            }
        };
        if status == OK {
            assert!(sensitivity.iter().all(|v| v.is_finite()), "round {round}");
        } else {
            assert_eq!(status, ERROR, "round {round}");
            assert!(logged, "round {round}: an error without a message");
        }
    }
    let (s, d) = directional(&me, &[u], &[k], &[1.0]);
    assert!(s == OK && d[0].is_finite() && d[0] != 0.0);
    assert_eq!(
        partial3(&me3, false, &[u], &[k], &[1.0]).0,
        common::fmi3::OK
    );
}

/// FMI 3.0's `time` is listed among the dependencies of the unknowns that depend on it, but the
/// partial derivatives are along the states and inputs only: its value reference is an error
/// that says so, as a known and as an unknown, in Model Exchange and in Co-Simulation.
#[test]
fn time_is_refused_with_a_message_saying_why() {
    let fmu3 = Fmu3::load();
    let me3 = fmu3.me_instance("me3");
    me3.cheap();
    me3.initialize(None);
    let cs3 = fmu3.instance("cs3");
    cs3.cheap();
    cs3.initialize(None);
    let time = variables().len() as u32;
    let (u, k) = (vr("mesh.force"), vr("drive.torque"));
    for inst in [&me3, &cs3] {
        for (unknown, known) in [(u, time), (time, k)] {
            inst.log.clear();
            let mut out = [f64::NAN];
            // SAFETY: one unknown, one known, one seed and one sensitivity.
            let s = unsafe {
                (inst.fmu.f.fmi3GetDirectionalDerivative)(
                    inst.c,
                    &unknown,
                    1,
                    &known,
                    1,
                    &1.0,
                    1,
                    out.as_mut_ptr(),
                    1,
                )
            };
            assert_eq!(s, common::fmi3::ERROR);
            let messages = inst.log.messages();
            assert!(
                messages
                    .iter()
                    .any(|m| m.text.contains(&format!("value reference {time} is time"))),
                "{messages:?}"
            );
        }
    }
}
