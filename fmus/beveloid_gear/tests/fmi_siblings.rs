//! The four FMUs this project builds (gear pair, marine propeller, drive motor, flexible shaft)
//! loaded together in one process, as in the project's own chains, through their C ABI only:
//!
//! - every function of every library refuses a live instance of each sibling library (`fmi2Error`,
//!   `fmi2FreeInstance` ignores it), writes nothing, logs nothing into the sibling, and leaves the
//!   sibling's instance exactly as it was;
//! - time at large t: at start times 0, 1e5, 1e6, 1e9 and 1e12 s a skipped communication step is
//!   refused, a communication point a few ulps off is accepted, and a step too short to change the
//!   time is `fmi2Discard` (with `fmi2Terminated` true), for each FMU;
//! - each drivetrain library's `fmi2GetDirectionalDerivative` gives its model's exact partial
//!   derivatives bit for bit (their accuracy: `tests/drivetrain_jacobians.rs`).
//!
//! The gear's library is the one `cargo test` builds; the three drivetrain libraries are built
//! here with `cargo build -p ...` into a target directory of their own under
//! `CARGO_TARGET_TMPDIR` (the test's own target directory is locked by the running `cargo test`).

mod common;

use beveloid::drivetrain::motor::MotorFmu;
use beveloid::drivetrain::propeller::PropellerFmu;
use beveloid::drivetrain::shaft::ShaftFmu;
use beveloid::simulation::fmu::GearFmu;
use beveloid_fmi::fmi::types::*;
use beveloid_fmi::fmi::FmuModel;
use common::*;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::ptr::null_mut;
use std::sync::OnceLock;

/// The drivetrain members, built once per test process (debug profile); their library paths.
fn drivetrain_libraries() -> &'static [PathBuf; 3] {
    static LIBS: OnceLock<[PathBuf; 3]> = OnceLock::new();
    LIBS.get_or_init(|| {
        let names = ["marine_propeller", "drive_motor", "flexible_shaft"];
        let target = Path::new(env!("CARGO_TARGET_TMPDIR")).join("drivetrain-fmus");
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let mut cmd = Command::new(cargo);
        cmd.current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
            .args(["build", "--quiet", "--target-dir"])
            .arg(&target);
        for n in names {
            cmd.args(["-p", n]);
        }
        let status = cmd.status().expect("run cargo build");
        assert!(
            status.success(),
            "cargo build of the drivetrain FMUs failed"
        );
        names.map(|n| {
            target.join("debug").join(format!(
                "{}{n}{}",
                std::env::consts::DLL_PREFIX,
                std::env::consts::DLL_SUFFIX
            ))
        })
    })
}

/// One FMU library with its identifier and GUID.
struct Library {
    id: &'static str,
    guid: String,
    fmu: Fmu,
}

fn libraries() -> Vec<Library> {
    let [propeller, motor, shaft] = drivetrain_libraries();
    vec![
        Library {
            id: "beveloid_gear",
            guid: GearFmu::guid().into(),
            fmu: Fmu::load(),
        },
        Library {
            id: "marine_propeller",
            guid: PropellerFmu::guid().into(),
            fmu: Fmu::load_from(propeller),
        },
        Library {
            id: "drive_motor",
            guid: MotorFmu::guid().into(),
            fmu: Fmu::load_from(motor),
        },
        Library {
            id: "flexible_shaft",
            guid: ShaftFmu::guid().into(),
            fmu: Fmu::load_from(shaft),
        },
    ]
}

impl Library {
    fn instance(&self, name: &str) -> Inst<'_> {
        self.fmu
            .try_instance(name, fmi2CoSimulation, &self.guid, true)
            .unwrap_or_else(|log| panic!("{}: fmi2Instantiate: {log:?}", self.id))
    }

    /// The gear with the cheap harmonic model (the other FMUs use their defaults).
    fn cheap(&self, inst: &Inst) {
        if self.id == "beveloid_gear" {
            common::cheap(inst);
        }
    }
}

/// Setup at `start` (no stop time), enter and exit initialization.
fn initialize_at(inst: &Inst, start: f64) {
    let f = &inst.fmu.f;
    // SAFETY: the FMI 2.0 functions of a loaded FMU library; the instance is live (or another
    // FMU's, on purpose: the layer must refuse it) and pointer arguments are live locals.
    unsafe {
        assert_eq!(
            (f.fmi2SetupExperiment)(inst.c, fmi2False, 0.0, start, fmi2False, 0.0),
            OK
        );
        assert_eq!((f.fmi2EnterInitializationMode)(inst.c), OK);
        assert_eq!(
            (f.fmi2ExitInitializationMode)(inst.c),
            OK,
            "{:?}",
            inst.log.messages()
        );
    }
}

fn last_successful_time(inst: &Inst) -> f64 {
    let mut t = f64::NAN;
    // SAFETY: the FMI 2.0 functions of a loaded FMU library; the instance is live (or another
    // FMU's, on purpose: the layer must refuse it) and pointer arguments are live locals.
    let s = unsafe { (inst.fmu.f.fmi2GetRealStatus)(inst.c, fmi2LastSuccessfulTime, &mut t) };
    assert_eq!(s, OK);
    t
}

fn terminated(inst: &Inst) -> bool {
    let mut b = -1;
    // SAFETY: the FMI 2.0 functions of a loaded FMU library; the instance is live (or another
    // FMU's, on purpose: the layer must refuse it) and pointer arguments are live locals.
    let s = unsafe { (inst.fmu.f.fmi2GetBooleanStatus)(inst.c, fmi2Terminated, &mut b) };
    assert_eq!(s, OK);
    b != 0
}

/// The whole state of an instance as bytes (through its own library).
fn state_bytes(inst: &Inst) -> Vec<u8> {
    let mut s = null_mut();
    assert_eq!(inst.get_state(&mut s), OK);
    let bytes = inst.serialize(s);
    // SAFETY: the FMI 2.0 functions of a loaded FMU library; the instance is live (or another
    // FMU's, on purpose: the layer must refuse it) and pointer arguments are live locals.
    assert_eq!(unsafe { (inst.fmu.f.fmi2FreeFMUstate)(inst.c, &mut s) }, OK);
    bytes
}

/// Every function of `f` taking an instance, called with `c`; the statuses (fmi2FreeInstance
/// returns nothing: reported as OK). Output buffers are pre-filled with sentinels and must stay so.
unsafe fn call_every_function(f: &Functions, c: fmi2Component) -> Vec<(&'static str, fmi2Status)> {
    let vr: [fmi2ValueReference; 1] = [0];
    let reals = [1.0f64];
    let ints = [1i32];
    let mut out_real = [f64::MAX];
    let mut out_int = [i32::MIN];
    let mut out_bool = [-7i32];
    let mut out_string: [fmi2String; 1] = [8usize as fmi2String];
    let in_string: [fmi2String; 1] = [c"x".as_ptr()];
    let order = [1i32];
    let mut state: fmi2FMUstate = null_mut();
    let mut size = 12345usize;
    let mut bytes = [0x5a as fmi2Byte; 64];
    let mut status_out: fmi2Status = -9;
    let mut real_status = f64::MAX;
    let mut int_status = i32::MIN;
    let mut bool_status = -7i32;
    let mut string_status: fmi2String = 8usize as fmi2String;
    let cat = [c"logAll".as_ptr()];
    let untouched = fmi2EventInfo {
        newDiscreteStatesNeeded: -7,
        terminateSimulation: -7,
        nominalsOfContinuousStatesChanged: -7,
        valuesOfContinuousStatesChanged: -7,
        nextEventTimeDefined: -7,
        nextEventTime: f64::MAX,
    };
    let mut event_info = untouched;
    let (mut enter_event, mut terminate) = (-7i32, -7i32);
    let results = vec![
        (
            "fmi2SetDebugLogging",
            (f.fmi2SetDebugLogging)(c, fmi2True, 1, cat.as_ptr()),
        ),
        (
            "fmi2SetupExperiment",
            (f.fmi2SetupExperiment)(c, fmi2False, 0.0, 1.0, fmi2False, 0.0),
        ),
        (
            "fmi2EnterInitializationMode",
            (f.fmi2EnterInitializationMode)(c),
        ),
        (
            "fmi2ExitInitializationMode",
            (f.fmi2ExitInitializationMode)(c),
        ),
        (
            "fmi2GetReal",
            (f.fmi2GetReal)(c, vr.as_ptr(), 1, out_real.as_mut_ptr()),
        ),
        (
            "fmi2GetInteger",
            (f.fmi2GetInteger)(c, vr.as_ptr(), 1, out_int.as_mut_ptr()),
        ),
        (
            "fmi2GetBoolean",
            (f.fmi2GetBoolean)(c, vr.as_ptr(), 1, out_bool.as_mut_ptr()),
        ),
        (
            "fmi2GetString",
            (f.fmi2GetString)(c, vr.as_ptr(), 1, out_string.as_mut_ptr()),
        ),
        (
            "fmi2SetReal",
            (f.fmi2SetReal)(c, vr.as_ptr(), 1, reals.as_ptr()),
        ),
        (
            "fmi2SetInteger",
            (f.fmi2SetInteger)(c, vr.as_ptr(), 1, ints.as_ptr()),
        ),
        (
            "fmi2SetBoolean",
            (f.fmi2SetBoolean)(c, vr.as_ptr(), 1, ints.as_ptr()),
        ),
        (
            "fmi2SetString",
            (f.fmi2SetString)(c, vr.as_ptr(), 1, in_string.as_ptr()),
        ),
        ("fmi2GetFMUstate", (f.fmi2GetFMUstate)(c, &mut state)),
        (
            "fmi2SetFMUstate",
            (f.fmi2SetFMUstate)(c, 8usize as fmi2FMUstate),
        ),
        (
            "fmi2FreeFMUstate",
            (f.fmi2FreeFMUstate)(c, &mut (8usize as fmi2FMUstate)),
        ),
        (
            "fmi2SerializedFMUstateSize",
            (f.fmi2SerializedFMUstateSize)(c, 8usize as fmi2FMUstate, &mut size),
        ),
        (
            "fmi2SerializeFMUstate",
            (f.fmi2SerializeFMUstate)(c, 8usize as fmi2FMUstate, bytes.as_mut_ptr(), bytes.len()),
        ),
        (
            "fmi2DeSerializeFMUstate",
            (f.fmi2DeSerializeFMUstate)(c, bytes.as_ptr(), bytes.len(), &mut state),
        ),
        (
            "fmi2GetDirectionalDerivative",
            (f.fmi2GetDirectionalDerivative)(
                c,
                vr.as_ptr(),
                1,
                vr.as_ptr(),
                1,
                reals.as_ptr(),
                out_real.as_mut_ptr(),
            ),
        ),
        (
            "fmi2SetRealInputDerivatives",
            (f.fmi2SetRealInputDerivatives)(c, vr.as_ptr(), 1, order.as_ptr(), reals.as_ptr()),
        ),
        (
            "fmi2GetRealOutputDerivatives",
            (f.fmi2GetRealOutputDerivatives)(
                c,
                vr.as_ptr(),
                1,
                order.as_ptr(),
                out_real.as_mut_ptr(),
            ),
        ),
        ("fmi2DoStep", (f.fmi2DoStep)(c, 0.0, 1e-5, fmi2True)),
        ("fmi2CancelStep", (f.fmi2CancelStep)(c)),
        (
            "fmi2GetStatus",
            (f.fmi2GetStatus)(c, fmi2DoStepStatus, &mut status_out),
        ),
        (
            "fmi2GetRealStatus",
            (f.fmi2GetRealStatus)(c, fmi2LastSuccessfulTime, &mut real_status),
        ),
        (
            "fmi2GetIntegerStatus",
            (f.fmi2GetIntegerStatus)(c, fmi2DoStepStatus, &mut int_status),
        ),
        (
            "fmi2GetBooleanStatus",
            (f.fmi2GetBooleanStatus)(c, fmi2Terminated, &mut bool_status),
        ),
        (
            "fmi2GetStringStatus",
            (f.fmi2GetStringStatus)(c, fmi2PendingStatus, &mut string_status),
        ),
        ("fmi2EnterEventMode", (f.fmi2EnterEventMode)(c)),
        (
            "fmi2NewDiscreteStates",
            (f.fmi2NewDiscreteStates)(c, &mut event_info),
        ),
        (
            "fmi2EnterContinuousTimeMode",
            (f.fmi2EnterContinuousTimeMode)(c),
        ),
        (
            "fmi2CompletedIntegratorStep",
            (f.fmi2CompletedIntegratorStep)(c, fmi2True, &mut enter_event, &mut terminate),
        ),
        ("fmi2SetTime", (f.fmi2SetTime)(c, 1.0)),
        (
            "fmi2SetContinuousStates",
            (f.fmi2SetContinuousStates)(c, reals.as_ptr(), 1),
        ),
        (
            "fmi2GetDerivatives",
            (f.fmi2GetDerivatives)(c, out_real.as_mut_ptr(), 1),
        ),
        (
            "fmi2GetEventIndicators",
            (f.fmi2GetEventIndicators)(c, out_real.as_mut_ptr(), 1),
        ),
        (
            "fmi2GetContinuousStates",
            (f.fmi2GetContinuousStates)(c, out_real.as_mut_ptr(), 1),
        ),
        (
            "fmi2GetNominalsOfContinuousStates",
            (f.fmi2GetNominalsOfContinuousStates)(c, out_real.as_mut_ptr(), 1),
        ),
        ("fmi2Terminate", (f.fmi2Terminate)(c)),
        ("fmi2Reset", (f.fmi2Reset)(c)),
        ("fmi2FreeInstance", {
            (f.fmi2FreeInstance)(c);
            OK
        }),
    ];
    assert_eq!(out_real, [f64::MAX], "a value was written");
    assert_eq!(
        (out_int, out_bool),
        ([i32::MIN], [-7]),
        "a value was written"
    );
    assert_eq!(out_string[0] as usize, 8, "a string was written");
    assert!(state.is_null(), "a state was handed out");
    assert_eq!(size, 12345, "a size was written");
    assert_eq!(
        (status_out, real_status),
        (-9, f64::MAX),
        "a status was written"
    );
    assert_eq!(
        (int_status, bool_status),
        (i32::MIN, -7),
        "a status was written"
    );
    assert_eq!(string_status as usize, 8, "a status was written");
    assert_eq!(
        format!("{event_info:?}"),
        format!("{untouched:?}"),
        "an event info was written"
    );
    assert_eq!((enter_event, terminate), (-7, -7), "a flag was written");
    results
}

#[test]
fn every_function_refuses_a_live_instance_of_each_sibling_fmu() {
    let libs = libraries();
    for victim in &libs {
        // A live, stepped instance with a saved FMU state.
        let inst = victim.instance("victim");
        victim.cheap(&inst);
        initialize_at(&inst, 0.0);
        assert_eq!(inst.do_step(0.0, 1e-5), OK, "{}", victim.id);
        let mut saved = null_mut();
        assert_eq!(inst.get_state(&mut saved), OK);
        let before = state_bytes(&inst);
        for attacker in libs.iter().filter(|l| l.id != victim.id) {
            inst.log.clear();
            // SAFETY: the FMI 2.0 functions of a loaded FMU library; the instance is live (or
            // another FMU's, on purpose: the layer must refuse it) and pointer arguments are live
            // locals.
            let results = unsafe { call_every_function(&attacker.fmu.f, inst.c) };
            assert_eq!(results.len(), 41);
            for (function, status) in results {
                if function != "fmi2FreeInstance" {
                    assert_eq!(
                        status, ERROR,
                        "{}'s {function} accepted an instance of {}",
                        attacker.id, victim.id
                    );
                }
            }
            assert!(
                inst.log.messages().is_empty(),
                "{} logged into {}'s instance: {:?}",
                attacker.id,
                victim.id,
                inst.log.messages()
            );
            // The victim is untouched and alive (not freed, same state, its state handle too).
            assert_eq!(
                state_bytes(&inst),
                before,
                "{} changed {}",
                attacker.id,
                victim.id
            );
            assert_eq!(inst.set_state(saved), OK);
        }
        assert_eq!(
            inst.do_step(1e-5, 1e-5),
            OK,
            "{}: {:?}",
            victim.id,
            inst.log.messages()
        );
        // The victim's own library took it all along (so the refusals above are not those of
        // any pointer).
        assert_eq!(last_successful_time(&inst), 2e-5, "{}", victim.id);
    }
}

#[test]
fn stale_state_handle_does_not_reach_a_new_state() {
    for lib in libraries() {
        let inst = lib.instance("states");
        lib.cheap(&inst);
        initialize_at(&inst, 0.0);
        let mut a = null_mut();
        assert_eq!(inst.get_state(&mut a), OK);
        let stale = a;
        // SAFETY: the FMI 2.0 functions of a loaded FMU library; the instance is live (or another
        // FMU's, on purpose: the layer must refuse it) and pointer arguments are live locals.
        assert_eq!(unsafe { (inst.fmu.f.fmi2FreeFMUstate)(inst.c, &mut a) }, OK);
        assert!(a.is_null());
        // A new state of the same size: the allocator may well reuse the freed memory.
        let mut b = null_mut();
        assert_eq!(inst.get_state(&mut b), OK);
        assert_ne!(b, stale, "{}: a freed handle was handed out again", lib.id);
        let mut copy = stale;
        inst.log.clear();
        // SAFETY: the FMI 2.0 functions of a loaded FMU library; the instance is live (or another
        // FMU's, on purpose: the layer must refuse it) and pointer arguments are live locals.
        assert_eq!(
            unsafe { (inst.fmu.f.fmi2FreeFMUstate)(inst.c, &mut copy) },
            ERROR
        );
        assert_eq!(inst.set_state(stale), ERROR);
        assert!(inst.logged(&["fmi2SetFMUstate", "not an FMU state of this instance"]));
        // Forged neighbours of a live handle are refused too.
        for forged in [b as usize + 1, b as usize - 1, b as usize ^ (1 << 40)] {
            assert_eq!(inst.set_state(forged as fmi2FMUstate), ERROR, "{}", lib.id);
        }
        // The live state is intact.
        assert_eq!(inst.do_step(0.0, 1e-5), OK);
        assert_eq!(inst.set_state(b), OK, "{}", lib.id);
        assert_eq!(last_successful_time(&inst), 0.0);
        // SAFETY: the FMI 2.0 functions of a loaded FMU library; the instance is live (or another
        // FMU's, on purpose: the layer must refuse it) and pointer arguments are live locals.
        assert_eq!(unsafe { (inst.fmu.f.fmi2FreeFMUstate)(inst.c, &mut b) }, OK);
        // A state of another instance of the same library is not this one's.
        let other = lib.instance("other");
        let mut s = null_mut();
        assert_eq!(other.get_state(&mut s), OK);
        assert_eq!(inst.set_state(s), ERROR, "{}", lib.id);
        assert_eq!(other.set_state(s), OK, "{}", lib.id);
    }
}

/// Spacing of the doubles at `t`.
fn ulp(t: f64) -> f64 {
    f64::from_bits(t.abs().to_bits() + 1) - t.abs()
}

fn next_up(t: f64, n: u64) -> f64 {
    f64::from_bits(t.to_bits() + n)
}

#[test]
fn time_at_large_start_times_for_every_fmu() {
    for lib in libraries() {
        for t0 in [0.0, 1e5, 1e6, 1e9, 1e12] {
            let what = format!("{} at t0 = {t0:e}", lib.id);
            let inst = lib.instance("time");
            lib.cheap(&inst);
            initialize_at(&inst, t0);
            // A step well above the resolution of t (0.12 s at 1e12 s).
            let h = (5e-5f64).max(1000.0 * ulp(t0));
            // A skipped communication step is refused, nothing changes.
            inst.log.clear();
            assert_eq!(inst.do_step(t0 + h, h), ERROR, "{what}");
            assert!(
                inst.logged(&["fmi2DoStep", "differs from the FMU's time"]),
                "{what}: {:?}",
                inst.log.messages()
            );
            assert_eq!(last_successful_time(&inst), t0, "{what}");
            // So is one a tenth of a step off.
            assert_eq!(inst.do_step(t0 + 0.1 * h, h), ERROR, "{what}");
            // The right one advances by h; except the gear at 1e12 s, whose solver steps
            // (50 µs at most) are below the resolution of t there (122 µs): its step is
            // the documented step-size underflow, fmi2Discard with fmi2Terminated true.
            if lib.id == "beveloid_gear" && t0 == 1e12 {
                inst.log.clear();
                assert_eq!(inst.do_step(t0, h), DISCARD, "{what}");
                assert!(inst.logged(&["step size underflow"]), "{what}");
                assert!(terminated(&inst), "{what}");
                assert_eq!(last_successful_time(&inst), t0, "{what}");
                continue;
            }
            assert_eq!(inst.do_step(t0, h), OK, "{what}: {:?}", inst.log.messages());
            let t1 = t0 + h;
            assert_eq!(last_successful_time(&inst), t1, "{what}");
            // A communication point two ulps off (the master's rounding) is accepted.
            let t_off = next_up(t1, 2);
            assert_eq!(
                inst.do_step(t_off, h),
                OK,
                "{what}: {:?}",
                inst.log.messages()
            );
            let t2 = t_off + h;
            assert_eq!(last_successful_time(&inst), t2, "{what}");
            // A step that cannot change the time (h below half the spacing of doubles at t; at
            // 1e12 s: 10 µs) is fmi2Discard, and fmi2Terminated says a retry cannot help.
            let tiny = (1e-5f64).min(ulp(t2) / 4.0);
            assert_eq!(t2 + tiny, t2, "{what}");
            inst.log.clear();
            assert_eq!(inst.do_step(t2, tiny), DISCARD, "{what}");
            assert!(
                inst.logged(&["fmi2DoStep", "cannot change the time"]),
                "{what}: {:?}",
                inst.log.messages()
            );
            assert_eq!(last_successful_time(&inst), t2, "{what}");
            assert!(terminated(&inst), "{what}");
            // The instance is in stepFailed: no further step; terminate works.
            assert_eq!(inst.do_step(t2, h), ERROR, "{what}");
            // SAFETY: the FMI 2.0 functions of a loaded FMU library; the instance is live (or
            // another FMU's, on purpose: the layer must refuse it) and pointer arguments are live
            // locals.
            assert_eq!(unsafe { (inst.fmu.f.fmi2Terminate)(inst.c) }, OK, "{what}");
        }
    }
}

/// The partial derivatives of model `M` through its library's `fmi2GetDirectionalDerivative`
/// (a Model Exchange instance at its initial point, with the default parameters) equal the
/// model's own exact derivatives in process, bit for bit, for every unknown (Real outputs and
/// state derivatives) and every known (continuous states and Real inputs).
fn abi_derivatives_are_the_models<M: FmuModel>(lib: &Library) {
    use beveloid::variables::{state_count, Access, Causality, VarType};
    let vars = M::variables();
    let n = state_count(vars);
    let index = |name: &str| vars.iter().position(|v| v.name == name).unwrap() as u32;
    type Getter<O> = fn(&O) -> f64;
    let outputs: Vec<(u32, Getter<M::Outputs>)> = vars
        .iter()
        .enumerate()
        .filter_map(|(i, v)| match v.access {
            Access::Output { get, .. } if v.ty == VarType::Real => Some((i as u32, get)),
            _ => None,
        })
        .collect();
    let mut states = vec![0; n];
    let mut derivatives = vec![0; n];
    for (i, v) in vars.iter().enumerate() {
        if let Access::Derivative { index: k, of, .. } = v.access {
            states[k] = index(of);
            derivatives[k] = i as u32;
        }
    }
    let inputs: Vec<u32> = (0..vars.len() as u32)
        .filter(|&i| {
            let v = &vars[i as usize];
            v.causality == Causality::Input && v.ty == VarType::Real
        })
        .collect();
    let mut unknowns: Vec<u32> = outputs.iter().map(|o| o.0).collect();
    unknowns.extend(&derivatives);
    let knowns: Vec<u32> = states.iter().chain(&inputs).copied().collect();

    let inst = lib
        .fmu
        .try_instance("derivatives", fmi2ModelExchange, &lib.guid, false)
        .unwrap();
    initialize_at(&inst, 0.0);
    let mut model = M::exit_initialization(M::Params::default(), 0.0, None).unwrap();
    model.update_discrete_states();
    for (j, &known) in knowns.iter().enumerate() {
        let mut abi = vec![f64::NAN; unknowns.len()];
        // SAFETY: the FMI 2.0 functions of a loaded FMU library; live arrays of the lengths
        // passed.
        let s = unsafe {
            (inst.fmu.f.fmi2GetDirectionalDerivative)(
                inst.c,
                unknowns.as_ptr(),
                unknowns.len(),
                &known,
                1,
                &1.0,
                abi.as_mut_ptr(),
            )
        };
        assert_eq!(s, OK, "{}: {:?}", lib.id, inst.log.messages());
        let (mut dx, mut du) = (vec![0.0; n], vec![0.0; inputs.len()]);
        if j < n {
            dx[j] = 1.0;
        } else {
            du[j - n] = 1.0;
        }
        let mut dd = vec![0.0; n];
        let o = model.directional_derivative(&dx, &du, &mut dd).unwrap();
        let mut direct: Vec<f64> = outputs.iter().map(|(_, get)| get(&o)).collect();
        direct.extend(dd);
        assert!(
            same_bits(&abi, &direct),
            "{}: d/d{}: {abi:?} vs {direct:?}",
            lib.id,
            vars[known as usize].name
        );
    }
}

#[test]
fn the_drivetrain_libraries_give_their_models_exact_derivatives() {
    let libs = libraries();
    abi_derivatives_are_the_models::<PropellerFmu>(&libs[1]);
    abi_derivatives_are_the_models::<MotorFmu>(&libs[2]);
    abi_derivatives_are_the_models::<ShaftFmu>(&libs[3]);
}
