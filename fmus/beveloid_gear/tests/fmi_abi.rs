//! The built FMU library driven through its C ABI only: two instances at once, parameters,
//! varying steps, bit-for-bit agreement with `Simulation` called directly, FMU states (in
//! memory, serialized, and restored in another process), reset, Discard and rollback, logging.

mod common;

use beveloid::params::Params;
use beveloid::simulation::Simulation;
use beveloid_fmi::fmi::signatures::FUNCTIONS;
use beveloid_fmi::fmi::types::*;
use common::*;
use std::ffi::CStr;

#[test]
fn exports_every_common_co_simulation_and_model_exchange_function() {
    let fmu = Fmu::load();
    for name in FUNCTIONS {
        // SAFETY: symbols of the library loaded for this test, with the FMI 2.0 signatures (checked
        // against fmi_headers/ at build time); instances and pointer arguments are live, or invalid
        // on purpose where the FMU must refuse them.
        unsafe { fmu.lib.get::<*const ()>(name.as_bytes()).expect(name) };
    }
    // 34 common and Co-Simulation functions, 10 Model Exchange ones: every function of FMI 2.0.
    assert_eq!(FUNCTIONS.len(), 44);
    assert!(FUNCTIONS.contains(&"fmi2GetDerivatives"));
    // SAFETY: looking a symbol up does not call it.
    assert!(unsafe { fmu.lib.get::<*const ()>(b"fmi2NoSuchFunction") }.is_err());
    let version = unsafe { CStr::from_ptr((fmu.f.fmi2GetVersion)()) };
    // SAFETY: symbols of the library loaded for this test, with the FMI 2.0 signatures (checked
    // against fmi_headers/ at build time); instances and pointer arguments are live, or invalid on
    // purpose where the FMU must refuse them.
    let platform = unsafe { CStr::from_ptr((fmu.f.fmi2GetTypesPlatform)()) };
    assert_eq!(
        (version.to_str().unwrap(), platform.to_str().unwrap()),
        ("2.0", "default")
    );
}

/// The parameter changes of instance B (A keeps the defaults but its backlash).
fn params_b() -> Params {
    let mut p = Params::default();
    p.pinion.teeth = 30;
    p.mesh.damping_ratio = 0.1;
    p.model.friction = false;
    p
}

#[test]
fn two_instances_agree_bit_for_bit_with_direct_simulation() {
    let fmu = Fmu::load();
    let (a, b) = (fmu.instance("a", false), fmu.instance("b", false));
    let stop = 2e-3;
    assert_eq!(a.setup(Some(stop)), OK);
    assert_eq!(a.set_real("mesh.backlash0", 80e-6), OK);
    assert_eq!(b.setup(Some(stop)), OK);
    assert_eq!(b.set_integer("pinion.teeth", 30), OK);
    assert_eq!(b.enter(), OK);
    assert_eq!(b.set_real("mesh.damping_ratio", 0.1), OK);
    assert_eq!(b.set_boolean("model.friction", false), OK);
    assert_eq!(b.exit(), OK);
    assert_eq!((a.enter(), a.exit()), (OK, OK));

    let mut pa = Params::default();
    pa.mesh.backlash0 = 80e-6;
    let mut sims = [
        Simulation::new(pa).unwrap(),
        Simulation::new(params_b()).unwrap(),
    ];
    for s in &mut sims {
        s.set_time_limit(stop);
    }
    assert!(same_bits(&abi_outputs(&a), &direct_outputs(&sims[0])));
    assert!(same_bits(&abi_outputs(&b), &direct_outputs(&sims[1])));
    let steps: [f64; 6] = [1e-5, 3e-5, 7e-6, 1.3e-4, 2e-6, 5e-5];
    let mut t = 0.0;
    let mut k = 0;
    while t < stop {
        let h = steps[k % steps.len()].min(stop - t);
        if k == 7 {
            // An input change mid-run goes through Simulation::set_inputs on both sides.
            assert_eq!(a.set_real("drive.torque", 900.0), OK);
            let mut inputs = sims[0].inputs();
            inputs.drive_torque = 900.0;
            sims[0].set_inputs(inputs).unwrap();
        }
        assert_eq!((a.do_step(t, h), b.do_step(t, h)), (OK, OK));
        for s in &mut sims {
            s.advance_to(t + h).unwrap();
        }
        t += h;
        k += 1;
        let (oa, ob) = (abi_outputs(&a), abi_outputs(&b));
        assert!(
            same_bits(&oa, &direct_outputs(&sims[0])),
            "instance a differs at t = {t}"
        );
        assert!(
            same_bits(&ob, &direct_outputs(&sims[1])),
            "instance b differs at t = {t}"
        );
        assert!(!same_bits(&oa, &ob));
    }
    assert_eq!(a.get_integers(&[vr("pinion.teeth")]), (OK, vec![32]));
    assert_eq!(b.get_integers(&[vr("pinion.teeth")]), (OK, vec![30]));
}

/// Steps `inst` from `t` by `n` steps of `h`, returning the outputs after each.
fn run(inst: &Inst, t: f64, n: usize, h: f64) -> Vec<Vec<f64>> {
    (0..n)
        .map(|i| {
            assert_eq!(inst.do_step(t + i as f64 * h, h), OK);
            abi_outputs(inst)
        })
        .collect()
}

#[test]
fn fmu_states_restore_and_continue_identically() {
    let fmu = Fmu::load();
    let a = fmu.instance("a", false);
    a.initialize(None);
    let h = 2e-5;
    run(&a, 0.0, 20, h);
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(a.get_state(&mut state), OK);
    let t1 = 20.0 * h;
    let first = run(&a, t1, 30, h);
    assert_eq!(a.set_state(state), OK);
    assert_eq!(run(&a, t1, 30, h), first, "rollback with fmi2SetFMUstate");

    // Serialized, deserialized into a fresh instance (still instantiated), set there.
    let bytes = a.serialize(state);
    let b = fmu.instance("b", false);
    let (s, restored) = b.deserialize(&bytes);
    assert_eq!(s, OK);
    assert_eq!(b.set_state(restored), OK);
    assert_eq!(
        run(&b, t1, 30, h),
        first,
        "deserialized state in another instance"
    );
    assert_eq!(
        b.serialize(restored),
        bytes,
        "serialization is deterministic"
    );

    // GetFMUstate into an existing state overwrites it.
    assert_eq!(a.get_state(&mut state), OK);
    let mut again = state;
    assert_eq!(a.get_state(&mut again), OK);
    assert_eq!(again, state);
    // SAFETY: symbols of the library loaded for this test, with the FMI 2.0 signatures (checked
    // against fmi_headers/ at build time); instances and pointer arguments are live, or invalid on
    // purpose where the FMU must refuse them.
    unsafe {
        assert_eq!((fmu.f.fmi2FreeFMUstate)(a.c, &mut state), OK);
        assert!(state.is_null());
        assert_eq!(
            (fmu.f.fmi2FreeFMUstate)(a.c, &mut state),
            OK,
            "freeing NULL is a no-op"
        );
    }
}

#[test]
fn corrupted_truncated_and_foreign_states_are_rejected() {
    let fmu = Fmu::load();
    let a = fmu.instance("a", false);
    a.initialize(None);
    run(&a, 0.0, 5, 1e-5);
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(a.get_state(&mut state), OK);
    let bytes = a.serialize(state);
    let mut flipped = bytes.clone();
    flipped[bytes.len() / 2] ^= 0x40;
    let sim_bytes = Simulation::new(Params::default())
        .unwrap()
        .snapshot()
        .to_bytes();
    let mut other_version = bytes.clone();
    other_version[8] = 9;
    let cases: [(&str, &[u8], &str); 6] = [
        ("corrupted", &flipped, "checksum"),
        ("truncated", &bytes[..bytes.len() - 3], "truncated"),
        ("empty", &[], "truncated"),
        ("foreign", &sim_bytes, "not a serialized FMU state"),
        ("other version", &other_version, "version"),
        (
            "longer",
            &[bytes.as_slice(), &[0]].concat(),
            "truncated or has trailing",
        ),
    ];
    for (what, b, reason) in cases {
        a.log.clear();
        let (s, st) = a.deserialize(b);
        assert_eq!(s, ERROR, "{what}");
        assert!(st.is_null(), "{what}");
        assert!(
            a.logged(&["fmi2DeSerializeFMUstate", reason]),
            "{what}: {:?}",
            a.log.messages()
        );
    }
    // A buffer smaller than fmi2SerializedFMUstateSize.
    let mut small = vec![0u8; 10];
    // SAFETY: symbols of the library loaded for this test, with the FMI 2.0 signatures (checked
    // against fmi_headers/ at build time); instances and pointer arguments are live, or invalid on
    // purpose where the FMU must refuse them.
    let s = unsafe {
        (fmu.f.fmi2SerializeFMUstate)(a.c, state, small.as_mut_ptr() as *mut fmi2Byte, 10)
    };
    assert_eq!(s, ERROR);
    // A state of instance a is not one of instance b.
    let b = fmu.instance("b", false);
    assert_eq!(b.set_state(state), ERROR);
    assert!(b.logged(&["fmi2SetFMUstate", "not an FMU state of this instance"]));
}

/// Restores a serialized state written by the parent test in this (child) process.
#[test]
#[ignore = "run by another_process_restores_a_serialized_state"]
fn child_process_restores_state() {
    let Some(dir) = std::env::var_os("FMI_ABI_CHILD_DIR") else {
        return;
    };
    let dir = std::path::PathBuf::from(dir);
    let bytes = std::fs::read(dir.join("state.bin")).unwrap();
    let fmu = Fmu::load();
    let b = fmu.instance("child", false);
    let (s, state) = b.deserialize(&bytes);
    assert_eq!(s, OK);
    assert_eq!(b.set_state(state), OK);
    let rows = run(&b, 40e-5, 10, 1e-5);
    let text: Vec<String> = rows
        .concat()
        .iter()
        .map(|v| v.to_bits().to_string())
        .collect();
    std::fs::write(dir.join("outputs.txt"), text.join("\n")).unwrap();
}

#[test]
fn another_process_restores_a_serialized_state() {
    let fmu = Fmu::load();
    let a = fmu.instance("a", false);
    a.initialize(None);
    run(&a, 0.0, 40, 1e-5);
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(a.get_state(&mut state), OK);
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("fmi_abi_child");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("state.bin"), a.serialize(state)).unwrap();
    let _ = std::fs::remove_file(dir.join("outputs.txt"));
    // The child's output is captured so that its test summary does not mix with this one's.
    let child = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "child_process_restores_state",
            "--ignored",
            "--test-threads=1",
        ])
        .env("FMI_ABI_CHILD_DIR", &dir)
        .output()
        .unwrap();
    let log = String::from_utf8_lossy(&child.stdout);
    assert!(child.status.success() && log.contains("1 passed"), "{log}");
    let child: Vec<u64> = std::fs::read_to_string(dir.join("outputs.txt"))
        .unwrap()
        .lines()
        .map(|l| l.parse().unwrap())
        .collect();
    let here: Vec<u64> = run(&a, 40e-5, 10, 1e-5)
        .concat()
        .iter()
        .map(|v| v.to_bits())
        .collect();
    assert_eq!(child, here);
}

#[test]
fn reset_returns_to_the_instantiated_state_with_defaults() {
    let fmu = Fmu::load();
    let a = fmu.instance("a", false);
    assert_eq!(a.set_real("mesh.backlash0", 80e-6), OK);
    a.initialize(Some(1.0));
    run(&a, 0.0, 5, 1e-5);
    // SAFETY: symbols of the library loaded for this test, with the FMI 2.0 signatures (checked
    // against fmi_headers/ at build time); instances and pointer arguments are live, or invalid on
    // purpose where the FMU must refuse them.
    assert_eq!(unsafe { (fmu.f.fmi2Reset)(a.c) }, OK);
    assert_eq!(
        a.get_reals(&[vr("mesh.backlash0")]).0,
        ERROR,
        "instantiated: no fmi2GetReal"
    );
    assert_eq!(a.do_step(5e-5, 1e-5), ERROR);
    a.initialize(None);
    assert_eq!(
        a.get_real("mesh.backlash0"),
        Params::default().mesh.backlash0
    );
    let fresh = fmu.instance("fresh", false);
    fresh.initialize(None);
    assert_eq!(run(&a, 0.0, 5, 1e-5), run(&fresh, 0.0, 5, 1e-5));
}

#[test]
fn solver_failure_is_discard_with_last_successful_time_and_rollback() {
    let fmu = Fmu::load();
    let a = fmu.instance("a", true);
    // Fixed-step RK4 far beyond its stability limit blows up: the state becomes non-finite.
    assert_eq!(a.set_integer("solver.method", 2), OK);
    assert_eq!(a.set_real("solver.fixed_step", 1e-3), OK);
    a.initialize(None);
    assert_eq!(a.do_step(0.0, 2e-3), OK);
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(a.get_state(&mut state), OK);
    assert_eq!(a.do_step(2e-3, 1.0), DISCARD);
    assert!(
        a.logged(&["fmi2DoStep", "failed"]),
        "{:?}",
        a.log.messages()
    );
    let (mut last, mut terminated) = (f64::NAN, fmi2False);
    // SAFETY: symbols of the library loaded for this test, with the FMI 2.0 signatures (checked
    // against fmi_headers/ at build time); instances and pointer arguments are live, or invalid on
    // purpose where the FMU must refuse them.
    unsafe {
        assert_eq!(
            (fmu.f.fmi2GetRealStatus)(a.c, fmi2LastSuccessfulTime, &mut last),
            OK
        );
        assert_eq!(
            (fmu.f.fmi2GetBooleanStatus)(a.c, fmi2Terminated, &mut terminated),
            OK
        );
    }
    assert!((2e-3..1.0 + 2e-3).contains(&last), "{last}");
    assert_eq!(terminated, fmi2True);
    assert_eq!(a.do_step(last, 1e-3), ERROR, "stepFailed: no fmi2DoStep");
    assert_eq!(a.set_state(state), OK, "roll back");
    assert_eq!(a.do_step(2e-3, 1e-3), OK);
}

#[test]
fn logger_honours_logging_on_and_categories() {
    let fmu = Fmu::load();
    let quiet = fmu.instance("quiet", false);
    quiet.initialize(None);
    assert!(
        quiet.log.messages().is_empty(),
        "no events without loggingOn"
    );
    assert_eq!(quiet.do_step(1.0, 1e-5), ERROR);
    let m = quiet.log.messages();
    assert_eq!(m.len(), 1, "errors are always reported");
    assert_eq!(
        (m[0].status, m[0].category.as_str(), m[0].instance.as_str()),
        (ERROR, "logStatusError", "quiet")
    );
    assert!(
        m[0].text
            .starts_with("fmi2DoStep: currentCommunicationPoint = 1 s"),
        "{}",
        m[0].text
    );

    let cats = [c"logEvents".as_ptr()];
    // SAFETY: symbols of the library loaded for this test, with the FMI 2.0 signatures (checked
    // against fmi_headers/ at build time); instances and pointer arguments are live, or invalid on
    // purpose where the FMU must refuse them.
    let s = unsafe { (fmu.f.fmi2SetDebugLogging)(quiet.c, fmi2True, 1, cats.as_ptr()) };
    assert_eq!(s, OK);
    assert_eq!(unsafe { (fmu.f.fmi2Terminate)(quiet.c) }, OK);
    let last = quiet.log.messages().pop().unwrap();
    assert_eq!(
        (last.category.as_str(), last.text.as_str()),
        ("logEvents", "terminated at t = 0 s")
    );

    let bad = [c"logNothing".as_ptr()];
    assert_eq!(
        // SAFETY: symbols of the library loaded for this test, with the FMI 2.0 signatures (checked
        // against fmi_headers/ at build time); instances and pointer arguments are live, or invalid
        // on purpose where the FMU must refuse them.
        unsafe { (fmu.f.fmi2SetDebugLogging)(quiet.c, fmi2True, 1, bad.as_ptr()) },
        ERROR
    );
    assert!(quiet.logged(&["fmi2SetDebugLogging", "unknown log category \"logNothing\""]));

    let loud = fmu.instance("loud", true);
    // SAFETY: as above; no categories (NULL with length 0): every category, the trace too.
    let all = unsafe { (fmu.f.fmi2SetDebugLogging)(loud.c, fmi2True, 0, std::ptr::null()) };
    assert_eq!(all, OK);
    assert_eq!(loud.enter(), OK);
    assert!(loud.log.messages().iter().any(|m| m.category == "logAll"
        && m.status == OK
        && m.text == "fmi2EnterInitializationMode called in state instantiated"));
    assert_eq!(loud.set_real("drive.torque", f64::NAN), ERROR);
    assert!(loud.logged(&["fmi2SetReal: drive.torque = NaN: must be finite"]));
}

/// `loggingOn` alone enables every category but the call trace (`logAll`): FMI 2.0 leaves the
/// categories it sets to the FMU, and importers such as libcosim instantiate every FMU with it,
/// where the trace of each call cost several microseconds per step. `fmi2SetDebugLogging` with
/// no categories, or naming `logAll`, switches the trace on; naming `logAll` off, off again.
#[test]
fn the_call_trace_is_on_only_when_asked_for() {
    let fmu = Fmu::load();
    let traced = |inst: &Inst<'_>| inst.log.messages().iter().any(|m| m.category == "logAll");
    let a = fmu.instance("a", true);
    assert_eq!(a.enter(), OK);
    assert_eq!(a.exit(), OK);
    assert!(!traced(&a), "no trace under loggingOn alone");
    assert!(
        a.log.messages().iter().any(|m| m.category == "logEvents"),
        "events under loggingOn"
    );
    let trace = [c"logAll".as_ptr()];
    // SAFETY: symbols of the library loaded for this test, with the FMI 2.0 signatures; a live
    // instance and one valid category string.
    assert_eq!(
        unsafe { (fmu.f.fmi2SetDebugLogging)(a.c, fmi2True, 1, trace.as_ptr()) },
        OK
    );
    assert_eq!(a.do_step(0.0, 1e-5), OK);
    assert!(a
        .log
        .messages()
        .iter()
        .any(|m| m.category == "logAll" && m.text == "fmi2DoStep called in state stepComplete"));
    // SAFETY: as above.
    assert_eq!(
        unsafe { (fmu.f.fmi2SetDebugLogging)(a.c, fmi2False, 1, trace.as_ptr()) },
        OK
    );
    a.log.clear();
    assert_eq!(a.do_step(1e-5, 1e-5), OK);
    assert!(!traced(&a), "the trace switched off again");

    let b = fmu.instance("b", true);
    // SAFETY: as above; no categories (NULL with length 0): every category.
    assert_eq!(
        unsafe { (fmu.f.fmi2SetDebugLogging)(b.c, fmi2True, 0, std::ptr::null()) },
        OK
    );
    assert_eq!(b.enter(), OK);
    assert!(
        traced(&b),
        "fmi2SetDebugLogging(fmi2True, 0 categories) traces"
    );

    let quiet = fmu.instance("quiet", false);
    assert_eq!(quiet.enter(), OK);
    assert!(quiet.log.messages().is_empty(), "nothing without loggingOn");
}

/// A relative tolerance set alone, with the default absolute one, is logged at initialization:
/// the absolute tolerance bounds the accuracy of the angles and rates.
#[test]
fn a_relative_tolerance_without_its_absolute_one_is_a_warning() {
    let fmu = Fmu::load();
    let a = fmu.instance("a", true);
    assert_eq!(a.set_real("solver.rel_tol", 1e-10), OK);
    assert_eq!(a.enter(), OK);
    assert_eq!(a.exit(), OK);
    assert!(a.logged(&[
        "solver.abs_tol = 1e-11 m is looser than solver.rel_tol = 1e-10 asks for",
        "Set solver.abs_tol = 1e-14 m"
    ]));
    let b = fmu.instance("b", true);
    assert_eq!(b.set_real("solver.rel_tol", 1e-10), OK);
    assert_eq!(b.set_real("solver.abs_tol", 1e-14), OK);
    assert_eq!(b.enter(), OK);
    assert_eq!(b.exit(), OK);
    assert!(!b.logged(&["solver.abs_tol"]));
    // The tolerance of fmi2SetupExperiment sets both.
    let c = fmu.instance("c", true);
    assert_eq!(
        // SAFETY: symbols of the library loaded for this test, with the FMI 2.0 signatures (checked
        // against fmi_headers/ at build time); the instance is live.
        unsafe { (fmu.f.fmi2SetupExperiment)(c.c, fmi2True, 1e-10, 0.0, 0, 0.0) },
        OK
    );
    assert_eq!(c.enter(), OK);
    assert_eq!(c.exit(), OK);
    assert!(c.logged(&["initialized at t = 0 s"]), "the log is on");
    assert!(!c.logged(&["solver.abs_tol"]));
}

/// The tolerance of fmi2SetupExperiment leaves the tolerances the importer set itself, before
/// it as after it (FMI 3.0's fmi3EnterInitializationMode always comes after the start values).
#[test]
fn explicitly_set_tolerances_win_over_the_experiments() {
    let fmu = Fmu::load();
    let setup = |i: &Inst, tol: f64| {
        // SAFETY: symbols of the library loaded for this test, with the FMI 2.0 signatures
        // (checked against fmi_headers/ at build time); the instance is live.
        unsafe { (fmu.f.fmi2SetupExperiment)(i.c, fmi2True, tol, 0.0, 0, 0.0) }
    };
    let a = fmu.instance("a", true);
    assert_eq!(a.set_real("solver.rel_tol", 1e-10), OK);
    assert_eq!(a.set_real("solver.abs_tol", 1e-15), OK);
    assert_eq!(setup(&a, 1e-6), OK);
    assert_eq!(a.enter(), OK);
    assert_eq!(a.get_real("solver.rel_tol"), 1e-10);
    assert_eq!(a.get_real("solver.abs_tol"), 1e-15);
    // Only rel_tol set: abs_tol follows the experiment's tolerance, and the mismatch is logged.
    let b = fmu.instance("b", true);
    assert_eq!(b.set_real("solver.rel_tol", 1e-10), OK);
    assert_eq!(setup(&b, 1e-6), OK);
    assert_eq!(b.enter(), OK);
    assert_eq!(b.get_real("solver.rel_tol"), 1e-10);
    assert_eq!(
        b.get_real("solver.abs_tol"),
        1e-6 * Params::default().tolerance_length()
    );
    assert_eq!(b.exit(), OK);
    assert!(b.logged(&["solver.abs_tol = 1e-10 m is looser than solver.rel_tol = 1e-10"]));
    // A tolerance out of range is refused although the explicit values are kept.
    let c = fmu.instance("c", false);
    assert_eq!(c.set_real("solver.rel_tol", 1e-10), OK);
    assert_eq!(setup(&c, 2.0), ERROR);
    // After fmi2Reset nothing is explicit any more.
    // SAFETY: as above; the instance is live.
    assert_eq!(unsafe { (fmu.f.fmi2Reset)(a.c) }, OK);
    assert_eq!(setup(&a, 1e-6), OK);
    assert_eq!(a.enter(), OK);
    assert_eq!(a.get_real("solver.rel_tol"), 1e-6);
}

/// The absolute tolerance the experiment's tolerance sets follows the pair's backlash,
/// abs_tol = tolerance · 2·b₀, whether `mesh.backlash0` is set before `fmi2SetupExperiment` or
/// after it, in initialization mode; an explicit `solver.abs_tol` still wins.
#[test]
fn the_experiments_absolute_tolerance_follows_the_backlash_set_before_or_after() {
    let fmu = Fmu::load();
    let setup = |i: &Inst, tol: f64| {
        // SAFETY: symbols of the library loaded for this test, with the FMI 2.0 signatures
        // (checked against fmi_headers/ at build time); the instance is live.
        unsafe { (fmu.f.fmi2SetupExperiment)(i.c, fmi2True, tol, 0.0, 0, 0.0) }
    };
    let small = 5e-6; // 2·b₀ = 10 µm, below the default pair's bound of 246 µm
    let before = fmu.instance("before", true);
    assert_eq!(before.set_real("mesh.backlash0", small), OK);
    assert_eq!(setup(&before, 1e-6), OK);
    assert_eq!(before.enter(), OK);
    assert_eq!(before.get_real("solver.abs_tol"), 1e-6 * 2.0 * small);
    assert_eq!(before.exit(), OK);
    assert_eq!(before.get_real("solver.abs_tol"), 1e-6 * 2.0 * small);
    assert!(
        !before.logged(&["solver.abs_tol"]),
        "no warning on the derived value"
    );

    let after = fmu.instance("after", true);
    assert_eq!(setup(&after, 1e-6), OK);
    assert_eq!(after.enter(), OK);
    assert_eq!(
        after.get_real("solver.abs_tol"),
        1e-6 * 1e-4,
        "the default pair's"
    );
    assert_eq!(after.set_real("mesh.backlash0", small), OK);
    assert_eq!(after.get_real("solver.abs_tol"), 1e-6 * 2.0 * small);
    assert_eq!(after.exit(), OK);
    assert_eq!(
        after.get_real("solver.abs_tol"),
        1e-6 * 2.0 * small,
        "the model's"
    );

    let explicit = fmu.instance("explicit", true);
    assert_eq!(explicit.set_real("solver.abs_tol", 3e-13), OK);
    assert_eq!(setup(&explicit, 1e-6), OK);
    assert_eq!(explicit.enter(), OK);
    assert_eq!(explicit.set_real("mesh.backlash0", small), OK);
    assert_eq!(explicit.exit(), OK);
    assert_eq!(explicit.get_real("solver.abs_tol"), 3e-13);
    assert_eq!(explicit.get_real("solver.rel_tol"), 1e-6);
}

#[test]
fn start_time_and_tolerance_of_setup_experiment_are_used() {
    let fmu = Fmu::load();
    let a = fmu.instance("a", false);
    let (t0, stop) = (0.5, 0.5 + 1e-3);
    assert_eq!(
        // SAFETY: symbols of the library loaded for this test, with the FMI 2.0 signatures (checked
        // against fmi_headers/ at build time); instances and pointer arguments are live, or invalid
        // on purpose where the FMU must refuse them.
        unsafe { (fmu.f.fmi2SetupExperiment)(a.c, fmi2True, 1e-9, t0, fmi2True, stop) },
        OK
    );
    assert_eq!(a.enter(), OK);
    assert_eq!(
        a.get_real("solver.rel_tol"),
        1e-9,
        "tolerance becomes solver.rel_tol"
    );
    assert_eq!(
        a.get_real("solver.abs_tol"),
        1e-9 * Params::default().tolerance_length(),
        "and, times the tolerance length, solver.abs_tol"
    );
    assert_eq!(a.exit(), OK);
    let mut p = Params::default();
    p.solver.rel_tol = 1e-9;
    p.solver.abs_tol = 1e-9 * Params::default().tolerance_length();
    let mut sim = Simulation::with_start_time(p, t0).unwrap();
    sim.set_time_limit(stop);
    assert_eq!(
        a.do_step(0.0, 1e-5),
        ERROR,
        "the FMU starts at the start time"
    );
    assert_eq!(a.do_step(t0, 2e-5), OK);
    sim.advance_to(t0 + 2e-5).unwrap();
    assert!(same_bits(&abi_outputs(&a), &direct_outputs(&sim)));

    let b = fmu.instance("b", false);
    assert_eq!(
        // SAFETY: symbols of the library loaded for this test, with the FMI 2.0 signatures (checked
        // against fmi_headers/ at build time); instances and pointer arguments are live, or invalid
        // on purpose where the FMU must refuse them.
        unsafe { (fmu.f.fmi2SetupExperiment)(b.c, fmi2True, 2.0, 0.0, 0, 0.0) },
        ERROR
    );
    assert!(b.logged(&[
        "fmi2SetupExperiment: tolerance = 2 rejected",
        "solver.rel_tol = 2"
    ]));
    assert_eq!(
        // SAFETY: symbols of the library loaded for this test, with the FMI 2.0 signatures (checked
        // against fmi_headers/ at build time); instances and pointer arguments are live, or invalid
        // on purpose where the FMU must refuse them.
        unsafe { (fmu.f.fmi2SetupExperiment)(b.c, 0, 0.0, 1.0, fmi2True, 0.5) },
        ERROR
    );
    assert!(b.logged(&["stopTime = 0.5 must be finite and not before startTime = 1"]));
}

#[test]
fn a_state_saved_before_initialization_carries_the_parameters() {
    let fmu = Fmu::load();
    let a = fmu.instance("a", false);
    assert_eq!(a.set_real("mesh.backlash0", 70e-6), OK);
    assert_eq!(a.set_integer("gear.teeth", 48), OK);
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(a.get_state(&mut state), OK);
    let bytes = a.serialize(state);
    let b = fmu.instance("b", false);
    b.initialize(None);
    assert_eq!(b.do_step(0.0, 1e-5), OK);
    let (s, restored) = b.deserialize(&bytes);
    assert_eq!((s, b.set_state(restored)), (OK, OK));
    assert_eq!(b.do_step(1e-5, 1e-5), ERROR, "back in state instantiated");
    assert_eq!((b.setup(None), b.enter()), (OK, OK));
    assert_eq!(b.get_real("mesh.backlash0"), 70e-6);
    assert_eq!(b.get_integers(&[vr("gear.teeth")]), (OK, vec![48]));
}

/// A start time of absurd magnitude (finite, so fmi2SetupExperiment takes it): the model builds
/// there, its outputs are finite, and a step that cannot move the time (1e300 + 1e-5 = 1e300)
/// is a discard with a reason whose time is in scientific notation; a step that can, is taken
/// or refused, never a crash or a hang. A stop time of 1e300 before it is refused in the same notation.
#[test]
fn an_absurd_start_time_gives_an_answer_not_a_crash() {
    let fmu = Fmu::load();
    let a = fmu.instance("absurd-start", true);
    cheap(&a);
    assert_eq!(
        // SAFETY: symbols of the library loaded for this test, with the FMI 2.0 signatures
        // (checked against fmi_headers/ at build time); the instance is live.
        unsafe { (fmu.f.fmi2SetupExperiment)(a.c, fmi2False, 0.0, 1e300, 0, 0.0) },
        OK
    );
    assert_eq!((a.enter(), a.exit()), (OK, OK), "{:?}", a.log.messages());
    let y = abi_outputs(&a);
    assert!(y.iter().all(|v| v.is_finite()), "{y:?}");
    a.log.clear();
    assert_eq!(a.do_step(1e300, 1e-5), DISCARD);
    assert!(
        a.logged(&["the step from 1e300 s", "cannot change the time"]),
        "{:?}",
        a.log.messages()
    );
    // A step long enough to move the time, on a fresh instance at the same start.
    let c = fmu.instance("absurd-long-step", true);
    cheap(&c);
    assert_eq!(
        // SAFETY: as above.
        unsafe { (fmu.f.fmi2SetupExperiment)(c.c, fmi2False, 0.0, 1e300, 0, 0.0) },
        OK
    );
    assert_eq!((c.enter(), c.exit()), (OK, OK));
    let status = c.do_step(1e300, 1e290);
    assert!(
        status == OK || status == ERROR || status == DISCARD,
        "{status}"
    );
    if status != OK {
        assert!(!c.log.messages().is_empty());
    }
    let b = fmu.instance("absurd-stop", true);
    assert_eq!(
        // SAFETY: as above.
        unsafe { (fmu.f.fmi2SetupExperiment)(b.c, 0, 0.0, 1e300, fmi2True, 1e299) },
        ERROR
    );
    assert!(
        b.logged(&["stopTime = 1e299 must be finite and not before startTime = 1e300"]),
        "{:?}",
        b.log.messages()
    );
}
