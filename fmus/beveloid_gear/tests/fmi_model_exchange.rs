//! FMI 2.0 Model Exchange through the C ABI of the gear library: the continuous states are the
//! equations of motion's, the derivatives are their right-hand side bit for bit, the event
//! indicators bracket the contact state, an importer's solver (a plain RK4 here, fmpy's CVode in
//! `tests/python/test_model_exchange.py`) reproduces the Co-Simulation result, and FMU states
//! round-trip in continuous-time mode. The drivetrain FMUs' continuous equations are checked
//! against their exact Co-Simulation steps at the model level.

mod common;

use beveloid::drivetrain::motor::{MotorFmu, MotorFmuParams};
use beveloid::drivetrain::shaft::ShaftFmu;
use beveloid::params::{DriveMode, Params};
use beveloid::simulation::Simulation;
use beveloid_fmi::fmi::types::*;
use beveloid_fmi::fmi::FmuModel;
use common::*;
use std::ptr::null_mut;

/// Initializes a Model Exchange instance and brings it into continuous-time mode; the event
/// iteration converges at once (no discrete states, no time events).
fn start(inst: &Inst) {
    inst.initialize(None);
    let mut info = fmi2EventInfo {
        newDiscreteStatesNeeded: fmi2True,
        nextEventTimeDefined: fmi2True,
        ..Default::default()
    };
    // SAFETY: a live instance of the loaded library and a live out-pointer.
    assert_eq!(
        unsafe { (inst.fmu.f.fmi2NewDiscreteStates)(inst.c, &mut info) },
        OK
    );
    assert_eq!(
        (
            info.newDiscreteStatesNeeded,
            info.terminateSimulation,
            info.nextEventTimeDefined
        ),
        (fmi2False, fmi2False, fmi2False)
    );
    assert_eq!(inst.enter_continuous(), OK);
}

#[test]
fn states_and_derivatives_are_the_equations_of_motion_bit_for_bit() {
    let fmu = Fmu::load();
    for drivetrain in [false, true] {
        // The full default model (tabulated stiffness, roughness, friction).
        let inst = fmu.exchange_instance("me");
        let mut params = Params::default();
        if drivetrain {
            assert_eq!(inst.set_integer("model.drive_mode", 2), OK);
            params.model.drive_mode = DriveMode::Drivetrain;
        }
        start(&inst);
        let mut sim = Simulation::new(params).unwrap();
        let (s, x) = inst.states(n_states());
        assert_eq!(s, OK);
        assert!(
            same_bits(&x, sim.state()),
            "initial state: the static equilibrium"
        );
        // A point away from equilibrium, at a later time.
        let mut y = *sim.state();
        for (j, v) in y.iter_mut().enumerate() {
            *v += 1e-7 * (j as f64 + 1.0);
        }
        let t = 1.234e-4;
        assert_eq!((inst.set_time(t), inst.set_states(&y)), (OK, OK));
        sim.place(t, y);
        let (s, dx) = inst.derivatives(n_states());
        assert_eq!(s, OK);
        assert!(
            same_bits(&dx, &sim.derivatives()),
            "drivetrain {drivetrain}"
        );
        assert!(same_bits(&inst.states(n_states()).1, &y));
        // The outputs are those of the same point, and the state variables read the states.
        assert!(same_bits(&abi_outputs(&inst), &direct_outputs(&sim)));
        assert_eq!(inst.get_real("state.gear.omega").to_bits(), y[15].to_bits());
        assert_eq!(
            inst.get_real("der(state.pinion.vx)").to_bits(),
            dx[8].to_bits()
        );
        // Nominals: from the table, already in initialization mode; not in instantiated (FMI
        // 2.0.4's table; FMI 2.0.0 to 2.0.2 had it the other way round).
        let fresh = fmu.exchange_instance("nominals");
        let mut nominals = vec![0.0; n_states()];
        // SAFETY: a live instance and a live buffer of the length passed.
        let s = unsafe {
            (fmu.f.fmi2GetNominalsOfContinuousStates)(fresh.c, nominals.as_mut_ptr(), n_states())
        };
        assert_eq!(s, ERROR);
        assert_eq!((fresh.setup(None), fresh.enter()), (OK, OK));
        // SAFETY: as above.
        let s = unsafe {
            (fmu.f.fmi2GetNominalsOfContinuousStates)(fresh.c, nominals.as_mut_ptr(), n_states())
        };
        assert_eq!(s, OK);
        assert_eq!((nominals[0], nominals[3], nominals[15]), (1e-5, 1e-4, 1.0));
    }
}

#[test]
fn event_indicators_bracket_the_contact_state() {
    let fmu = Fmu::load();
    let inst = fmu.exchange_instance("me");
    cheap(&inst);
    start(&inst);
    // The pinion rotation moves δ through the drive contact, the dead zone and the coast
    // contact: the indicators' signs must say which, as mesh.contact does.
    let x0 = inst.states(n_states()).1;
    let z0 = inst.indicators(n_indicators()).1;
    let mut x = x0.clone();
    x[3] += 1e-6;
    assert_eq!(inst.set_states(&x), OK);
    let per_radian = (inst.indicators(n_indicators()).1[0] - z0[0]) / 1e-6;
    let gap = z0[1] - z0[0]; // δ_d − δ_c: the width of the dead zone
    assert!(per_radian > 0.0 && gap > 0.0, "{per_radian} {gap}");
    let mut seen = [0usize; 3];
    for k in -40..=40 {
        let shift = -z0[0] - gap / 2.0 + k as f64 * gap / 30.0; // δ from deep coast to deep drive
        let mut x = x0.clone();
        x[3] += shift / per_radian;
        assert_eq!(inst.set_states(&x), OK);
        let (s, z) = inst.indicators(n_indicators());
        assert_eq!(s, OK);
        let contact = inst.get_integers(&[vr("mesh.contact")]).1[0];
        let expected = if z[0] > 0.0 {
            1
        } else if z[1] < 0.0 {
            -1
        } else {
            0
        };
        assert_eq!(contact, expected, "k = {k}: z = {z:?}");
        assert!(
            z[0] < z[1],
            "the drive threshold lies above the coast threshold: {z:?}"
        );
        assert_eq!(
            inst.get_real("mesh.drive_indicator").to_bits(),
            z[0].to_bits()
        );
        assert_eq!(
            inst.get_real("mesh.coast_indicator").to_bits(),
            z[1].to_bits()
        );
        seen[(contact + 1) as usize] += 1;
    }
    assert!(
        seen.iter().all(|&n| n > 5),
        "coast, dead zone and drive: {seen:?}"
    );
}

#[test]
fn an_rk4_over_the_model_exchange_functions_reproduces_co_simulation() {
    let fmu = Fmu::load();
    let stop = 1.5e-3;
    let cs = fmu.instance("cs", false);
    cheap(&cs);
    assert_eq!(cs.set_real("solver.rel_tol", 1e-11), OK);
    assert_eq!(cs.set_real("solver.abs_tol", 1e-14), OK);
    cs.initialize(None);
    assert_eq!(cs.do_step(0.0, stop), OK);
    let me = fmu.exchange_instance("me");
    cheap(&me);
    start(&me);
    let n = 7500;
    exchange_rk4(&me, 0.0, stop / n as f64, n);
    for name in ["mesh.dte", "mesh.force", "gear.speed", "pinion.x"] {
        let (a, b) = (cs.get_real(name), me.get_real(name));
        let scale = match name {
            "mesh.dte" => 1e-6,
            "mesh.force" => 1e4,
            "gear.speed" => 100.0,
            _ => 1e-6,
        };
        assert!((a - b).abs() < 1e-6 * scale, "{name}: CS {a} vs ME {b}");
    }
}

#[test]
fn fmu_states_round_trip_in_continuous_time_mode() {
    let fmu = Fmu::load();
    let inst = fmu.exchange_instance("me");
    cheap(&inst);
    start(&inst);
    exchange_rk4(&inst, 0.0, 1e-7, 20);
    let (x, t) = (inst.states(n_states()).1, 2e-6);
    let mut saved = null_mut();
    assert_eq!(inst.get_state(&mut saved), OK);
    let bytes = inst.serialize(saved);
    exchange_rk4(&inst, t, 1e-7, 20);
    assert!(!same_bits(&inst.states(n_states()).1, &x));
    assert_eq!(inst.set_state(saved), OK);
    assert!(same_bits(&inst.states(n_states()).1, &x));
    let dx = inst.derivatives(n_states()).1;
    // Serialized and read into another Model Exchange instance: the same point, in the same
    // mode (continuousTimeMode: fmi2SetTime is allowed at once).
    let other = fmu.exchange_instance("other");
    let (s, state) = other.deserialize(&bytes);
    assert_eq!((s, other.set_state(state)), (OK, OK));
    assert!(same_bits(&other.states(n_states()).1, &x));
    assert!(same_bits(&other.derivatives(n_states()).1, &dx));
    assert_eq!(other.set_time(t), OK);
}

/// The shaft's continuous equations, integrated by RK4 through the model's Model Exchange
/// methods, follow the exact propagator of its Co-Simulation steps.
#[test]
fn shaft_model_exchange_equations_follow_the_exact_co_simulation_step() {
    let p = beveloid::drivetrain::shaft::ShaftFmuParams {
        speed_a: 150.0,
        torque_b: 1200.0,
        initial_speed: 100.0,
        ..Default::default()
    };
    let mut cs = ShaftFmu::exit_initialization(p.clone(), 0.0, None).unwrap();
    let mut me = ShaftFmu::exit_initialization(p, 0.0, None).unwrap();
    let (h, n) = (1e-5, 5000);
    cs.do_step(h * n as f64).unwrap();
    let x = rk4_model(&mut me, h, n);
    let mut exact = [0.0; 2];
    cs.continuous_states(&mut exact);
    assert!(
        (x[0] - exact[0]).abs() < 1e-10,
        "twist {} vs {}",
        x[0],
        exact[0]
    );
    assert!(
        (x[1] - exact[1]).abs() < 1e-8,
        "speed {} vs {}",
        x[1],
        exact[1]
    );
}

/// The motor's continuous equations (conditional integration, limited command, first-order
/// lag) and its Co-Simulation sub-steps (of τ/20) converge to the same run.
#[test]
fn motor_model_exchange_equations_agree_with_co_simulation() {
    let mut p = MotorFmuParams::default();
    p.motor.speed_setpoint = 200.0;
    p.shaft_speed = 150.0; // a 50 rad/s error saturates the command at first
    let mut cs = MotorFmu::exit_initialization(p.clone(), 0.0, None).unwrap();
    let mut me = MotorFmu::exit_initialization(p, 0.0, None).unwrap();
    let (h, n) = (1e-6, 100_000);
    cs.do_step(h * n as f64).unwrap();
    let x = rk4_model(&mut me, h, n);
    let mut y = [0.0; 2];
    cs.continuous_states(&mut y);
    let mut z = [0.0; 2];
    me.event_indicators(&mut z);
    assert!(
        z[0] < 0.0,
        "the command is saturated at the upper limit: {z:?}"
    );
    // The Co-Simulation sub-steps stop integrating one sub-step (τ/20) before the command
    // reaches the limit: they differ by at most that step's integral, e h_sub (and K_i times it
    // in torque), not more.
    let e = 200.0 - 150.0;
    let h_sub = MotorFmuParams::default().motor.time_constant / 20.0;
    let ki = MotorFmuParams::default().motor.ki;
    // ME stops integrating at u = T_rated, within one RK4 step (this fixed-step solver does not
    // locate the switch; an importer's event handling would, with the indicators).
    assert!(
        (x[0] - 0.5).abs() <= e * h,
        "ME saturates at u = T_rated: {x:?}"
    );
    assert!(
        (x[0] - y[0]).abs() <= e * h_sub * 1.01,
        "integral ME {x:?} vs CS {y:?}"
    );
    assert!(
        (x[1] - y[1]).abs() <= ki * e * h_sub * 1.01,
        "torque ME {x:?} vs CS {y:?}"
    );
    assert!((x[1] - 1200.0).abs() < 1e-6, "ME torque at T_rated: {x:?}");
}

/// RK4 through a model's own Model Exchange methods, with an importer's event handling at the
/// step where an event indicator changes sign (no location within the step): the model's
/// switches are updated there.
fn rk4_model<M: FmuModel>(m: &mut M, h: f64, n: usize) -> Vec<f64> {
    let vars = M::variables();
    let k = beveloid::variables::state_count(vars);
    let nz = beveloid::variables::event_indicator_count(vars);
    let mut x = vec![0.0; k];
    m.continuous_states(&mut x);
    let mut z = vec![0.0; nz];
    m.event_indicators(&mut z);
    let eval = |m: &mut M, t: f64, x: &[f64]| {
        m.set_time(t);
        m.set_continuous_states(x).unwrap();
        let mut dx = vec![0.0; k];
        m.derivatives(&mut dx);
        dx
    };
    for i in 0..n {
        let t = i as f64 * h;
        let k1 = eval(m, t, &x);
        let x2: Vec<f64> = x.iter().zip(&k1).map(|(x, d)| x + h / 2.0 * d).collect();
        let k2 = eval(m, t + h / 2.0, &x2);
        let x3: Vec<f64> = x.iter().zip(&k2).map(|(x, d)| x + h / 2.0 * d).collect();
        let k3 = eval(m, t + h / 2.0, &x3);
        let x4: Vec<f64> = x.iter().zip(&k3).map(|(x, d)| x + h * d).collect();
        let k4 = eval(m, t + h, &x4);
        for j in 0..k {
            x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
        m.set_time(t + h);
        m.set_continuous_states(&x).unwrap();
        let mut after = vec![0.0; nz];
        m.event_indicators(&mut after);
        if z.iter().zip(&after).any(|(a, b)| (*a > 0.0) != (*b > 0.0)) {
            m.update_discrete_states();
        }
        z = after;
    }
    x
}

/// Model Exchange states and times of absurd magnitude (finite, so accepted by fmi2SetTime and
/// fmi2SetContinuousStates) on the full default model: the derivatives, event indicators and
/// outputs come back finite with OK or are refused with fmi2Error and a log line; no panic
/// crosses the ABI, nothing hangs (the mesh phase loses all precision there, but no loop of the
/// right-hand side depends on the values).
#[test]
fn absurd_states_and_times_give_an_answer_not_a_crash() {
    let outputs = output_refs(beveloid::variables::VarType::Real);
    let fmu = Fmu::load();
    let mut refused = 0;
    for (name, t, scale) in ABSURD_INPUTS {
        let inst = fmu.exchange_instance(name);
        start(&inst);
        let (_, mut x) = inst.states(n_states());
        scale_states(&mut x, scale);
        assert_eq!((inst.set_time(t), inst.set_states(&x)), (OK, OK), "{name}");
        let (s, dx) = inst.derivatives(n_states());
        let logged = |i: &Inst| !i.log.messages().is_empty();
        let answered = finite_or_refused(&format!("{name}: derivatives"), s, &dx, logged(&inst));
        // Finite states that overflow the model: a Discard (the importer may retry from a
        // smaller step), never an Error.
        assert_ne!(
            s, ERROR,
            "{name}: derivatives refused with Error, not Discard"
        );
        refused += !answered as usize;
        if !answered && t == 1e300 {
            // The time in the message in scientific notation, not written out in 301 digits.
            assert!(inst.logged(&["at t = 1e300 s", "outside the model's range"]));
        }
        if answered {
            let (s, z) = inst.indicators(n_indicators());
            finite_or_refused(&format!("{name}: indicators"), s, &z, logged(&inst));
            let (s, y) = inst.get_reals(&outputs);
            finite_or_refused(&format!("{name}: outputs"), s, &y, logged(&inst));
        }
    }
    // The huge states overflow the mesh force: at least those are refused.
    assert!(
        refused >= 2,
        "{refused} of {} cases refused",
        ABSURD_INPUTS.len()
    );
}
