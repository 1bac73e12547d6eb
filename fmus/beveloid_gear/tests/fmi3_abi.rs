//! The FMI 3.0 functions of the built library, through its C ABI only: every function of
//! `fmi3Functions.h` is exported beside the FMI 2.0 ones; an FMI 3.0 Co-Simulation run gives the
//! same bits as the same run through FMI 2.0 (one instance state machine under both); FMU states
//! save, restore, serialize and deserialize; a failed step reports `terminateSimulation` and
//! `lastSuccessfulTime`; the logger callback gets finished messages; instances on threads equal
//! sequential runs bit for bit; a Model Exchange run (the test integrates) gives the same
//! derivatives, states and event indicators through FMI 3.0 as through FMI 2.0.

mod common;

use beveloid_fmi::fmi3::types::*;
use common::fmi3::*;

#[test]
fn exports_every_fmi3_function_beside_the_fmi2_ones() {
    let fmu = Fmu3::load();
    for name in beveloid_fmi::fmi3::signatures::FUNCTIONS {
        // SAFETY: looking a symbol up reads no memory of it.
        unsafe { fmu.lib.get::<*const ()>(name.as_bytes()) }.expect(name);
    }
    assert_eq!(beveloid_fmi::fmi3::signatures::FUNCTIONS.len(), 75);
    for name in beveloid_fmi::fmi::signatures::FUNCTIONS {
        unsafe { fmu.lib.get::<*const ()>(name.as_bytes()) }.expect(name);
    }
    // SAFETY: fmi3GetVersion takes no argument and returns a static string.
    let version = unsafe { std::ffi::CStr::from_ptr((fmu.f.fmi3GetVersion)()) };
    assert_eq!(version.to_str().unwrap(), "3.0");
}

/// Steps an FMI 2.0 and an FMI 3.0 instance of the same library side by side, with varying
/// steps and an input change; every output is the same bits after every step.
fn fmi3_equals_fmi2(cheap: bool, stop: f64) {
    let (fmu2, fmu3) = (common::Fmu::load(), Fmu3::load());
    let (a, b) = (fmu2.instance("fmi2", false), fmu3.instance("fmi3"));
    if cheap {
        common::cheap(&a);
        b.cheap();
    }
    a.initialize(Some(stop));
    b.initialize(Some(stop));
    assert!(common::same_bits(&common::abi_outputs(&a), &b.outputs()));
    let steps: [f64; 5] = [1e-5, 3e-5, 7e-6, 1.3e-4, 2e-6];
    let (mut t, mut k) = (0.0, 0);
    while t < stop {
        let h = steps[k % steps.len()].min(stop - t);
        if k == 5 {
            assert_eq!(a.set_real("drive.torque", 900.0), common::OK);
            assert_eq!(b.set_float64("drive.torque", 900.0), OK);
        }
        assert_eq!(a.do_step(t, h), common::OK);
        let (s, terminate, last) = b.step(t, h);
        assert_eq!((s, terminate), (OK, false));
        t += h;
        assert_eq!(last.to_bits(), t.to_bits());
        assert!(
            common::same_bits(&common::abi_outputs(&a), &b.outputs()),
            "FMI 3.0 differs from FMI 2.0 at t = {t}"
        );
        k += 1;
    }
    // time, the independent variable, reads the instance's time.
    let (s, time) = b.get_float64s(&[beveloid_fmi::fmi3::abi::time_vr::<
        beveloid::simulation::fmu::GearFmu,
    >()]);
    assert_eq!((s, time[0].to_bits()), (OK, t.to_bits()));
}

#[test]
fn a_run_through_fmi3_equals_the_run_through_fmi2_bit_for_bit() {
    fmi3_equals_fmi2(true, 2e-3);
    fmi3_equals_fmi2(false, 3e-4);
}

#[test]
fn fmu_states_restore_serialize_and_continue_identically() {
    let fmu = Fmu3::load();
    let a = fmu.instance("a");
    a.cheap();
    a.initialize(None);
    let h = 2e-5;
    let run = |inst: &Inst3, t0: f64| -> Vec<Vec<f64>> {
        (0..20)
            .map(|i| {
                assert_eq!(inst.do_step(t0 + i as f64 * h, h), OK);
                inst.outputs()
            })
            .collect()
    };
    run(&a, 0.0);
    let mut state = std::ptr::null_mut();
    assert_eq!(a.get_state(&mut state), OK);
    let t1 = 20.0 * h;
    let first = run(&a, t1);
    assert_eq!(a.set_state(state), OK);
    assert_eq!(run(&a, t1), first, "rollback with fmi3SetFMUState");
    let bytes = a.serialize(state);
    let b = fmu.instance("b");
    let (s, restored) = b.deserialize(&bytes);
    assert_eq!(s, OK);
    assert_eq!(b.set_state(restored), OK);
    assert_eq!(run(&b, t1), first, "deserialized into another instance");
    assert_eq!(
        b.serialize(restored),
        bytes,
        "serialization is deterministic"
    );
    // Overwritten in place, freed (and NULLed), then refused as stale.
    let mut again = state;
    assert_eq!(a.get_state(&mut again), OK);
    assert_eq!(again, state);
    assert_eq!(a.free_state(&mut again), OK);
    assert!(again.is_null());
    assert_eq!(a.set_state(state), ERROR);
    assert!(a.logged(&["fmi3SetFMUState: ", "not an FMU state of this instance"]));
    // A state of another instance is foreign.
    assert_eq!(a.set_state(restored), ERROR);
}

#[test]
fn a_failed_step_is_a_discard_with_terminate_simulation_and_the_last_successful_time() {
    let fmu = Fmu3::load();
    let a = fmu.instance("a");
    a.cheap();
    assert_eq!(a.set_float64("drive.torque", 1e7), OK);
    a.initialize(None);
    let (s, terminate, last) = a.step(0.0, 1e-2);
    assert_eq!(s, DISCARD, "{:?}", a.log.messages());
    assert!(terminate);
    assert!(last > 0.0 && last < 1e-2, "{last}");
    assert!(a.logged(&["fmi3DoStep: ", "state diverged"]));
    let m = a.log.messages();
    assert!(m
        .iter()
        .any(|m| m.status == DISCARD && m.category == "logStatusDiscard"));
    // Step Mode after a discarded step: no further step, but values, states, terminate.
    assert_eq!(a.do_step(last, 1e-5), ERROR);
    assert!(a.logged(&["fmi3DoStep: illegal call sequence", "stepDiscarded"]));
    assert_eq!(a.get_float64s(&[vr("mesh.force")]).0, OK);
    assert_eq!(a.terminate(), OK);
}

#[test]
fn messages_reach_the_fmi3_logger_with_status_and_category() {
    let fmu = Fmu3::load();
    let a = fmu.instance("a");
    let categories = [c"logEvents".as_ptr()];
    // SAFETY: a live instance; one valid category string.
    let s = unsafe { (fmu.f.fmi3SetDebugLogging)(a.c, fmi3True, 1, categories.as_ptr()) };
    assert_eq!(s, OK);
    a.cheap();
    a.initialize(None);
    let m = a.log.messages();
    assert!(
        m.iter()
            .any(|m| m.category == "logEvents" && m.text.contains("initialized")),
        "{m:?}"
    );
    assert_eq!(a.set_float64("mesh.damping_ratio", 0.5), ERROR);
    let m = a.log.messages();
    let last = m.last().unwrap();
    assert_eq!(
        (last.status, last.category.as_str()),
        (ERROR, "logStatusError")
    );
    assert!(last.text.starts_with("fmi3SetFloat64: "), "{last:?}");
    let unknown = [c"noSuchCategory".as_ptr()];
    let s = unsafe { (fmu.f.fmi3SetDebugLogging)(a.c, fmi3True, 1, unknown.as_ptr()) };
    assert_eq!(s, ERROR);
    assert!(a.logged(&["fmi3SetDebugLogging: unknown log category \"noSuchCategory\""]));
}

#[test]
fn four_instances_on_threads_equal_sequential_runs_bit_for_bit() {
    let fmu = Fmu3::load();
    let run = |k: usize| -> Vec<u64> {
        let inst = fmu.instance(&format!("t{k}"));
        inst.cheap();
        assert_eq!(
            inst.set_float64("drive.torque", 600.0 + 100.0 * k as f64),
            OK
        );
        inst.initialize(None);
        let mut bits = Vec::new();
        for i in 0..40 {
            assert_eq!(inst.do_step(i as f64 * 2.5e-5, 2.5e-5), OK);
            bits.extend(inst.outputs().iter().map(|v| v.to_bits()));
        }
        bits
    };
    let sequential: Vec<_> = (0..4).map(run).collect();
    let threaded: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..4).map(|k| s.spawn(move || run(k))).collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(sequential, threaded);
    assert_ne!(sequential[0], sequential[1]);
}

/// The FMI 2.0 Model Exchange functions of the library (types of `fmi::signatures`).
struct Me2 {
    get_derivatives: beveloid_fmi::fmi::signatures::fmi2GetDerivativesTYPE,
    get_indicators: beveloid_fmi::fmi::signatures::fmi2GetEventIndicatorsTYPE,
    get_states: beveloid_fmi::fmi::signatures::fmi2GetContinuousStatesTYPE,
    set_states: beveloid_fmi::fmi::signatures::fmi2SetContinuousStatesTYPE,
    set_time: beveloid_fmi::fmi::signatures::fmi2SetTimeTYPE,
    new_discrete_states: beveloid_fmi::fmi::signatures::fmi2NewDiscreteStatesTYPE,
    enter_continuous: beveloid_fmi::fmi::signatures::fmi2EnterContinuousTimeModeTYPE,
}

#[test]
fn a_model_exchange_run_through_fmi3_equals_the_one_through_fmi2_bit_for_bit() {
    use beveloid_fmi::fmi::types::{fmi2EventInfo, fmi2ModelExchange};
    let (fmu2, fmu3) = (common::Fmu::load(), Fmu3::load());
    // SAFETY: symbols of the loaded library with the FMI 2.0 signatures.
    let me2 = unsafe {
        let l = &fmu2.lib;
        Me2 {
            get_derivatives: *l.get(b"fmi2GetDerivatives").unwrap(),
            get_indicators: *l.get(b"fmi2GetEventIndicators").unwrap(),
            get_states: *l.get(b"fmi2GetContinuousStates").unwrap(),
            set_states: *l.get(b"fmi2SetContinuousStates").unwrap(),
            set_time: *l.get(b"fmi2SetTime").unwrap(),
            new_discrete_states: *l.get(b"fmi2NewDiscreteStates").unwrap(),
            enter_continuous: *l.get(b"fmi2EnterContinuousTimeMode").unwrap(),
        }
    };
    let a = fmu2
        .try_instance("me2", fmi2ModelExchange, &common::guid(), false)
        .unwrap();
    let b = fmu3.me_instance("me3");
    common::cheap(&a);
    b.cheap();
    a.initialize(None);
    b.initialize(None);
    let (n, m) = (n_states(), n_indicators());
    assert!(n > 0 && m > 0);
    let mut count = 0usize;
    // SAFETY: SetFMUState-free calls on live instances with arrays of the model's lengths.
    unsafe {
        let mut info = std::mem::zeroed::<fmi2EventInfo>();
        assert_eq!((me2.new_discrete_states)(a.c, &mut info), common::OK);
        assert_eq!(b.update_discrete_states(), (OK, [false; 5]));
        assert_eq!((me2.enter_continuous)(a.c), common::OK);
        assert_eq!(b.enter_continuous(), OK);
        let (mut x2, mut dx2, mut z2) = (vec![0.0; n], vec![0.0; n], vec![0.0; m]);
        assert_eq!((me2.get_states)(a.c, x2.as_mut_ptr(), n), common::OK);
        let (s, x3) = b.states();
        assert_eq!(s, OK);
        assert!(common::same_bits(&x2, &x3));
        // Explicit Euler with a small step, done by the test (the importer's solver).
        let h = 2e-8;
        let mut x = x2.clone();
        for k in 1..=200 {
            assert_eq!((me2.get_derivatives)(a.c, dx2.as_mut_ptr(), n), common::OK);
            let (s, dx3) = b.derivatives();
            assert_eq!(s, OK, "{:?}", b.log.messages());
            assert!(
                common::same_bits(&dx2, &dx3),
                "derivatives differ at step {k}"
            );
            assert_eq!((me2.get_indicators)(a.c, z2.as_mut_ptr(), m), common::OK);
            let (s, z3) = b.indicators();
            assert_eq!(s, OK);
            assert!(
                common::same_bits(&z2, &z3),
                "event indicators differ at step {k}"
            );
            for (xi, di) in x.iter_mut().zip(&dx3) {
                *xi += h * di;
            }
            let t = k as f64 * h;
            assert_eq!((me2.set_time)(a.c, t), common::OK);
            assert_eq!(b.set_time(t), OK);
            assert_eq!((me2.set_states)(a.c, x.as_ptr(), n), common::OK);
            assert_eq!(b.set_states(&x), OK);
            assert_eq!(b.completed(), (OK, false, false));
            count += 1;
        }
        assert!(common::same_bits(&common::abi_outputs(&a), &b.outputs()));
    }
    assert_eq!(count, 200);
    // Co-Simulation functions are refused on a Model Exchange instance, and vice versa.
    assert_eq!(b.do_step(0.0, 1e-5), ERROR);
    let c = fmu3.instance("cs");
    c.initialize(None);
    assert_eq!(c.derivatives().0, ERROR);
    assert!(c.logged(&["fmi3GetContinuousStateDerivatives: "]));
}

/// The tolerance of fmi3EnterInitializationMode sets `solver.rel_tol` and `solver.abs_tol` =
/// tolerance · L_tol, L_tol the pair's tolerance length (`Params::tolerance_length`: 2·b₀ for
/// this small backlash), as fmi2SetupExperiment does: with `mesh.backlash0` set before it and
/// after it (in Initialization Mode, where FMI 3.0 lets an importer still set it); a
/// `solver.abs_tol` the importer set itself wins.
#[test]
fn the_tolerance_of_enter_initialization_mode_follows_the_pair() {
    let fmu = Fmu3::load();
    // SAFETY: the instance is live; fmi3EnterInitializationMode takes its arguments by value.
    let enter = |i: &Inst3, tol: f64| unsafe {
        (i.fmu.f.fmi3EnterInitializationMode)(i.c, fmi3True, tol, 0.0, fmi3False, 0.0)
    };
    let get = |i: &Inst3, name: &str| {
        let (status, v) = i.get_float64s(&[common::vr(name)]);
        assert_eq!(status, OK, "{name}");
        v[0]
    };
    let small = 5e-6; // 2·b₀ = 10 µm, below the default pair's bound of 246 µm
    let default = fmu.instance("default");
    assert_eq!(enter(&default, 1e-6), OK);
    assert_eq!(get(&default, "solver.rel_tol"), 1e-6);
    assert_eq!(get(&default, "solver.abs_tol"), 1e-6 * 1e-4);

    let before = fmu.instance("before");
    assert_eq!(before.set_float64("mesh.backlash0", small), OK);
    assert_eq!(enter(&before, 1e-6), OK);
    assert_eq!(get(&before, "solver.abs_tol"), 1e-6 * 2.0 * small);
    assert_eq!(before.exit(), OK);
    assert_eq!(get(&before, "solver.abs_tol"), 1e-6 * 2.0 * small);

    let after = fmu.instance("after");
    assert_eq!(enter(&after, 1e-6), OK);
    assert_eq!(after.set_float64("mesh.backlash0", small), OK);
    assert_eq!(get(&after, "solver.abs_tol"), 1e-6 * 2.0 * small);
    assert_eq!(after.exit(), OK);
    assert_eq!(get(&after, "solver.abs_tol"), 1e-6 * 2.0 * small);

    let explicit = fmu.instance("explicit");
    assert_eq!(explicit.set_float64("solver.abs_tol", 1e-15), OK);
    assert_eq!(explicit.set_float64("mesh.backlash0", small), OK);
    assert_eq!(enter(&explicit, 1e-6), OK);
    assert_eq!(explicit.exit(), OK);
    assert_eq!(get(&explicit, "solver.rel_tol"), 1e-6);
    assert_eq!(get(&explicit, "solver.abs_tol"), 1e-15);
}
