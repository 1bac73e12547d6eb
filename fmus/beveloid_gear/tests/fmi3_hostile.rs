//! A hostile master against the FMI 3.0 layer, table-driven like the FMI 2.0 tests
//! (`tests/fmi_state_machine.rs`, `tests/fmi_fuzz.rs`):
//!
//! - the state table: each row is one function with valid arguments and the FMI 3.0 states
//!   that allow it; it is called in each of the five states an FMI 3.0 Co-Simulation instance
//!   can be in, and is `fmi3OK` exactly where allowed, else `fmi3Error` with "illegal call
//!   sequence" logged, the state unchanged and the instance working on;
//! - bad arguments: rows of one call each (NULL arrays, lengths, value references, types,
//!   values, step sizes, FMU states, refused features), each `fmi3Error` (or `fmi3Discard`)
//!   with "fmi3Xxx: reason" logged and the instance working on;
//! - every function of the signature table, generically: with a NULL instance, with pointers
//!   that are no FMI 3.0 instance (zeroed memory, a forged instance header, a freed instance,
//!   a live FMI 2.0 instance of the same library,
//!   and the reverse: an FMI 3.0 instance given to the fmi2 functions), and with a live
//!   instance in every state with all arguments NULL/0 and NULL/1: never a crash or a panic,
//!   only valid statuses, nothing written through foreign pointers;
//! - the same for a Model Exchange instance: its state table (Event Mode, Continuous-Time
//!   Mode), its bad arguments, and every function in each of its states; states and times of
//!   absurd magnitude on the full model answered with finite values or refused with a reason;
//! - instantiation refusals; fuzzed serialized FMU states (proptest, deterministic seed,
//!   `FUZZ_CASES=n` scales it).

mod common;

use beveloid_fmi::fmi3::types::*;
use common::fmi3::*;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::ptr::{null, null_mut};

/// The states an FMI 3.0 Co-Simulation instance of this FMU can be in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum State {
    Instantiated,
    Initialization,
    Step,
    StepDiscarded,
    Terminated,
}
use State::*;
const STATES: [State; 5] = [
    Instantiated,
    Initialization,
    Step,
    StepDiscarded,
    Terminated,
];

const H: f64 = 1e-5;

/// A cheap instance brought into `state`; the FMU state saved in Step Mode at 2H (for
/// rollbacks), NULL before initialization.
fn reach<'a>(fmu: &'a Fmu3, state: State) -> (Inst3<'a>, fmi3FMUState) {
    let inst = fmu.instance("hostile");
    inst.cheap();
    let mut saved = null_mut();
    match state {
        Instantiated => {}
        Initialization => assert_eq!(inst.enter(None), OK),
        Step | StepDiscarded | Terminated => {
            inst.initialize(None);
            assert_eq!((inst.do_step(0.0, H), inst.do_step(H, H)), (OK, OK));
            assert_eq!(inst.get_state(&mut saved), OK);
        }
    }
    match state {
        StepDiscarded => assert_eq!(inst.step(2.0 * H, 1e6).0, DISCARD),
        Terminated => assert_eq!(inst.terminate(), OK),
        _ => {}
    }
    inst.log.clear();
    (inst, saved)
}

/// The instance still works from `state` (after a refused call: the state is unchanged).
fn works_on(inst: &Inst3, state: State, saved: fmi3FMUState) {
    let log = || inst.log.messages();
    match state {
        Instantiated => {
            inst.initialize(None);
            assert_eq!(inst.do_step(0.0, H), OK, "{:?}", log());
        }
        Initialization => {
            assert_eq!(inst.exit(), OK, "{:?}", log());
            assert_eq!(inst.do_step(0.0, H), OK, "{:?}", log());
        }
        Step => assert_eq!(inst.do_step(2.0 * H, H), OK, "{:?}", log()),
        StepDiscarded => {
            assert_eq!(inst.set_state(saved), OK, "{:?}", log());
            assert_eq!(inst.do_step(2.0 * H, H), OK, "{:?}", log());
        }
        Terminated => {
            assert_eq!(inst.get_float64s(&[vr("mesh.force")]).0, OK, "{:?}", log());
            assert_eq!(inst.reset(), OK);
            inst.initialize(None);
            assert_eq!(inst.do_step(0.0, H), OK);
        }
    }
}

type Call = fn(&Inst3) -> fmi3Status;

/// (function, a call of it with valid arguments, the states that allow it). A row's call in an
/// allowed state changes the state at most as the standard says; the row is then not checked
/// with [`works_on`].
fn state_rows() -> Vec<(&'static str, Call, &'static [State])> {
    // SAFETY (every closure): a live instance of the loaded library; pointer arguments are
    // live locals with the lengths passed.
    vec![
        (
            "fmi3EnterInitializationMode",
            |i| i.enter(None),
            &[Instantiated],
        ),
        (
            "fmi3ExitInitializationMode",
            |i| i.exit(),
            &[Initialization],
        ),
        ("fmi3DoStep", |i| i.do_step(2.0 * H, H), &[Step]),
        ("fmi3Terminate", |i| i.terminate(), &[Step, StepDiscarded]),
        (
            "fmi3GetFloat64",
            |i| i.get_float64s(&[vr("mesh.k_mean"), vr("mesh.force")]).0,
            &[Initialization, Step, StepDiscarded, Terminated],
        ),
        (
            "fmi3GetInt32",
            |i| i.get_int32s(&[vr("mesh.contact")]).0,
            &[Initialization, Step, StepDiscarded, Terminated],
        ),
        (
            "fmi3SetFloat64",
            |i| i.set_float64("drive.torque", 700.0),
            &[Instantiated, Initialization, Step],
        ),
        (
            "fmi3SetBoolean",
            |i| {
                let v = [fmi3True];
                unsafe { (i.fmu.f.fmi3SetBoolean)(i.c, null(), 0, v.as_ptr(), 0) }
            },
            &[Instantiated, Initialization, Step],
        ),
        (
            "fmi3GetOutputDerivatives",
            |i| unsafe {
                (i.fmu.f.fmi3GetOutputDerivatives)(i.c, null(), 0, null(), null_mut(), 0)
            },
            &[Step, StepDiscarded, Terminated],
        ),
        (
            "fmi3GetFMUState",
            |i| {
                let mut s = null_mut();
                i.get_state(&mut s)
            },
            &STATES,
        ),
        (
            "fmi3SetDebugLogging",
            |i| unsafe { (i.fmu.f.fmi3SetDebugLogging)(i.c, fmi3False, 0, null()) },
            &STATES,
        ),
        ("fmi3Reset", |i| i.reset(), &STATES),
        // Features this FMU does not have: refused everywhere.
        (
            "fmi3EnterEventMode",
            |i| unsafe { (i.fmu.f.fmi3EnterEventMode)(i.c) },
            &[],
        ),
        (
            "fmi3EnterStepMode",
            |i| unsafe { (i.fmu.f.fmi3EnterStepMode)(i.c) },
            &[],
        ),
        (
            "fmi3EnterConfigurationMode",
            |i| unsafe { (i.fmu.f.fmi3EnterConfigurationMode)(i.c) },
            &[],
        ),
        (
            "fmi3UpdateDiscreteStates",
            |i| {
                let (mut a, mut b, mut c, mut d, mut e, mut t) = (0, 0, 0, 0, 0, 0.0);
                unsafe {
                    (i.fmu.f.fmi3UpdateDiscreteStates)(
                        i.c, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t,
                    )
                }
            },
            &[],
        ),
        (
            "fmi3GetClock",
            |i| unsafe { (i.fmu.f.fmi3GetClock)(i.c, null(), 0, null_mut()) },
            &[],
        ),
        (
            "fmi3EnterContinuousTimeMode",
            |i| unsafe { (i.fmu.f.fmi3EnterContinuousTimeMode)(i.c) },
            &[],
        ),
        // Empty requests: the partial derivatives are allowed where the values are.
        (
            "fmi3GetDirectionalDerivative",
            |i| unsafe {
                (i.fmu.f.fmi3GetDirectionalDerivative)(
                    i.c,
                    null(),
                    0,
                    null(),
                    0,
                    null(),
                    0,
                    null_mut(),
                    0,
                )
            },
            &[Initialization, Step, StepDiscarded, Terminated],
        ),
        (
            "fmi3GetAdjointDerivative",
            |i| unsafe {
                (i.fmu.f.fmi3GetAdjointDerivative)(
                    i.c,
                    null(),
                    0,
                    null(),
                    0,
                    null(),
                    0,
                    null_mut(),
                    0,
                )
            },
            &[Initialization, Step, StepDiscarded, Terminated],
        ),
    ]
}

#[test]
fn every_function_is_allowed_exactly_in_its_fmi3_states() {
    let fmu = Fmu3::load();
    for (function, call, allowed) in state_rows() {
        for state in STATES {
            let (inst, saved) = reach(&fmu, state);
            let s = call(&inst);
            let what = format!("{function} in {state:?}: {:?}", inst.log.messages());
            if allowed.contains(&state) {
                assert_eq!(s, OK, "{what}");
                continue;
            }
            assert_eq!(s, ERROR, "{what}");
            let m = inst.log.messages();
            assert!(
                m.iter().any(|m| m.status == ERROR
                    && m.category == "logStatusError"
                    && m.text.starts_with(&format!("{function}: "))),
                "{what}"
            );
            if !allowed.is_empty() {
                assert!(
                    inst.logged(&["illegal call sequence: not allowed in state"]),
                    "{what}"
                );
            }
            works_on(&inst, state, saved);
        }
    }
}

/// (the state, a call with a bad argument, the status, the parts of its logged message).
type BadRow = (State, Call, fmi3Status, &'static [&'static str]);

fn bad_rows() -> Vec<BadRow> {
    // SAFETY (every closure): a live instance; each pointer is a live local, NULL, or a handle
    // the instance does not own, which the FMU must refuse (what the row tests).
    vec![
        (
            Step,
            |i| unsafe { (i.fmu.f.fmi3GetFloat64)(i.c, null(), 2, [0.0; 2].as_mut_ptr(), 2) },
            ERROR,
            &["fmi3GetFloat64: valueReferences[] is NULL although its length is 2"],
        ),
        (
            Step,
            |i| unsafe { (i.fmu.f.fmi3GetFloat64)(i.c, &vr("mesh.force"), 1, null_mut(), 1) },
            ERROR,
            &["fmi3GetFloat64: values[] is NULL"],
        ),
        (
            Step,
            |i| unsafe { (i.fmu.f.fmi3GetFloat64)(i.c, &vr("mesh.force"), 1, &mut 0.0, 2) },
            ERROR,
            &["nValues = 2 differs from nValueReferences = 1"],
        ),
        (
            Step,
            |i| i.get_float64s(&[9999]).0,
            ERROR,
            &["fmi3GetFloat64: unknown value reference 9999"],
        ),
        (
            Step,
            |i| i.get_float64s(&[vr("mesh.contact")]).0,
            ERROR,
            &["mesh.contact of type Int32, not Float64"],
        ),
        (
            Instantiated,
            |i| i.set_float64("pinion.Ra", f64::NAN),
            ERROR,
            &["fmi3SetFloat64: pinion.Ra = NaN: must be finite"],
        ),
        (
            Initialization,
            |i| i.set_int32("pinion.teeth", 3),
            ERROR,
            &["fmi3SetInt32: pinion.teeth = 3: out of range, allowed [5, 500]"],
        ),
        (
            Step,
            |i| i.set_float64("mesh.backlash0", 1e-5),
            ERROR,
            &["mesh.backlash0 is a fixed parameter"],
        ),
        (
            Step,
            |i| i.set_float64("mesh.force", 1.0),
            ERROR,
            &["fmi3SetFloat64: ", "output"],
        ),
        (
            Step,
            |i| {
                let time = beveloid_fmi::fmi3::abi::time_vr::<beveloid::simulation::fmu::GearFmu>();
                unsafe { (i.fmu.f.fmi3SetFloat64)(i.c, &time, 1, &1.0, 1) }
            },
            ERROR,
            &[
                "fmi3SetFloat64: value reference",
                "is time, the independent variable",
            ],
        ),
        (
            Step,
            |i| unsafe { (i.fmu.f.fmi3GetInt8)(i.c, &vr("pinion.teeth"), 1, &mut 0, 1) },
            ERROR,
            &["fmi3GetInt8: value reference 0 is pinion.teeth of type Int32, not Int8"],
        ),
        (
            Instantiated,
            |i| unsafe { (i.fmu.f.fmi3SetUInt64)(i.c, &vr("pinion.Ra"), 1, &7, 1) },
            ERROR,
            &["fmi3SetUInt64: ", "pinion.Ra of type Float64, not UInt64"],
        ),
        (
            Step,
            |i| unsafe { (i.fmu.f.fmi3GetString)(i.c, &0, 1, &mut null(), 1) },
            ERROR,
            &["fmi3GetString: ", "not String"],
        ),
        (
            Step,
            |i| unsafe { (i.fmu.f.fmi3GetBinary)(i.c, &0, 1, &mut 0, &mut null(), 1) },
            ERROR,
            &["fmi3GetBinary: ", "not Binary"],
        ),
        (
            Step,
            |i| unsafe { (i.fmu.f.fmi3GetFloat32)(i.c, &vr("mesh.force"), 1, &mut 0.0, 1) },
            ERROR,
            &["fmi3GetFloat32: ", "not Float32"],
        ),
        (
            Step,
            |i| unsafe {
                (i.fmu.f.fmi3GetOutputDerivatives)(i.c, &vr("mesh.force"), 1, &1, &mut 0.0, 1)
            },
            ERROR,
            &["fmi3GetOutputDerivatives: output derivatives are not provided"],
        ),
        (
            Step,
            |i| unsafe {
                (i.fmu.f.fmi3GetOutputDerivatives)(i.c, &vr("mesh.force"), 1, &0, &mut 0.0, 1)
            },
            ERROR,
            &["order = 0 for mesh.force: must be at least 1"],
        ),
        (
            Step,
            |i| unsafe {
                (i.fmu.f.fmi3DoStep)(i.c, 2.0 * H, H, 0, null_mut(), &mut 0, &mut 0, &mut 0.0)
            },
            ERROR,
            &["fmi3DoStep: eventHandlingNeeded is NULL"],
        ),
        (
            Step,
            |i| unsafe {
                (i.fmu.f.fmi3DoStep)(i.c, 2.0 * H, H, 0, &mut 0, &mut 0, &mut 0, null_mut())
            },
            ERROR,
            &["fmi3DoStep: lastSuccessfulTime is NULL"],
        ),
        (
            Step,
            |i| i.do_step(2.0 * H, 0.0),
            ERROR,
            &["communicationStepSize = 0 must be positive"],
        ),
        (
            Step,
            |i| i.do_step(2.0 * H, f64::NAN),
            ERROR,
            &["communicationStepSize = NaN"],
        ),
        (
            Step,
            |i| i.do_step(7.0 * H, H),
            ERROR,
            &[
                "currentCommunicationPoint = ",
                "differs from the FMU's time",
            ],
        ),
        (
            Step,
            |i| i.do_step(f64::INFINITY, H),
            ERROR,
            &["currentCommunicationPoint = inf must be finite"],
        ),
        (
            Instantiated,
            |i| unsafe { (i.fmu.f.fmi3EnterInitializationMode)(i.c, fmi3True, 2.0, 0.0, 0, 0.0) },
            ERROR,
            &["fmi3EnterInitializationMode: tolerance = 2 rejected"],
        ),
        (
            Instantiated,
            |i| unsafe { (i.fmu.f.fmi3EnterInitializationMode)(i.c, 0, 0.0, 1.0, fmi3True, 0.5) },
            ERROR,
            &["stopTime = 0.5 must be finite and not before startTime = 1"],
        ),
        (
            Step,
            |i| i.set_state(null_mut()),
            ERROR,
            &["fmi3SetFMUState: FMUstate 0x0 is not an FMU state of this instance"],
        ),
        (
            Step,
            |i| i.set_state(0x1234 as fmi3FMUState),
            ERROR,
            &["fmi3SetFMUState: ", "(NULL, foreign or freed)"],
        ),
        (
            Step,
            |i| {
                let other = i.fmu.instance("other");
                let mut s = null_mut();
                assert_eq!(other.get_state(&mut s), OK);
                let r = i.set_state(s);
                drop(other); // frees its state: the handle stays foreign, never reused
                r
            },
            ERROR,
            &["fmi3SetFMUState: ", "not an FMU state of this instance"],
        ),
        (
            Step,
            |i| {
                let mut s = null_mut();
                assert_eq!(i.get_state(&mut s), OK);
                let stale = s;
                assert_eq!(i.free_state(&mut s), OK);
                i.set_state(stale)
            },
            ERROR,
            &["fmi3SetFMUState: ", "(NULL, foreign or freed)"],
        ),
        (
            Step,
            |i| {
                let mut s = 0x1234 as fmi3FMUState;
                i.free_state(&mut s)
            },
            ERROR,
            &["fmi3FreeFMUState: *FMUstate = 0x1234 is not an FMU state of this instance"],
        ),
        (
            Step,
            |i| unsafe { (i.fmu.f.fmi3GetFMUState)(i.c, null_mut()) },
            ERROR,
            &["fmi3GetFMUState: FMUstate is NULL"],
        ),
        (
            Step,
            |i| {
                let mut s = null_mut();
                assert_eq!(i.get_state(&mut s), OK);
                let mut buf = [0u8; 64];
                unsafe { (i.fmu.f.fmi3SerializeFMUState)(i.c, s, buf.as_mut_ptr(), buf.len()) }
            },
            ERROR,
            &["fmi3SerializeFMUState: size = 64 is smaller than the serialized state"],
        ),
        (
            Step,
            |i| {
                let mut s = null_mut();
                assert_eq!(i.get_state(&mut s), OK);
                unsafe { (i.fmu.f.fmi3SerializedFMUStateSize)(i.c, s, null_mut()) }
            },
            ERROR,
            &["fmi3SerializedFMUStateSize: size is NULL"],
        ),
        (
            Step,
            |i| i.deserialize(b"not a state").0,
            ERROR,
            &["fmi3DeserializeFMUState: "],
        ),
        (
            Step,
            |i| unsafe { (i.fmu.f.fmi3DeserializeFMUState)(i.c, null(), 100, &mut null_mut()) },
            ERROR,
            &["fmi3DeserializeFMUState: serializedState[] is NULL although its length is 100"],
        ),
        (
            Step,
            |i| {
                let names = [c"logEvents".as_ptr(), null()];
                unsafe { (i.fmu.f.fmi3SetDebugLogging)(i.c, fmi3True, 2, names.as_ptr()) }
            },
            ERROR,
            &["fmi3SetDebugLogging: a category is NULL"],
        ),
        (
            Step,
            |i| i.step(2.0 * H, 1e6).0,
            DISCARD,
            &[
                "fmi3DoStep: ",
                "too many solver steps",
                "the work budget of one fmi3DoStep",
                "terminateSimulation stays false: roll back with fmi3SetFMUState",
            ],
        ),
    ]
}

/// FMI 3.0 messages speak FMI 3.0: no FMI 2.0 function, type or state name in any of them.
fn speaks_fmi3(inst: &Inst3, what: &str) {
    const FMI2_WORDS: [&str; 10] = [
        "fmi2",
        "stepComplete",
        "stepFailed",
        "initializationMode",
        "eventMode",
        "continuousTimeMode",
        "of type Real",
        "of type Integer",
        "not Real",
        "not Integer",
    ];
    for m in inst.log.messages() {
        for word in FMI2_WORDS {
            assert!(!m.text.contains(word), "{what}: {word} in {:?}", m.text);
        }
    }
}

#[test]
fn every_bad_argument_is_refused_with_a_logged_reason_and_the_instance_works_on() {
    let fmu = Fmu3::load();
    for (k, (state, call, status, parts)) in bad_rows().into_iter().enumerate() {
        let (inst, saved) = reach(&fmu, state);
        let s = call(&inst);
        let what = format!("row {k} ({state:?}, {parts:?}): {:?}", inst.log.messages());
        assert_eq!(s, status, "{what}");
        assert!(inst.logged(parts), "{what}");
        speaks_fmi3(&inst, &what);
        let category = if status == DISCARD {
            "logStatusDiscard"
        } else {
            "logStatusError"
        };
        assert!(
            inst.log
                .messages()
                .iter()
                .any(|m| m.status == status && m.category == category),
            "{what}"
        );
        // A discarded step leaves the instance in stepDiscarded: roll back first.
        works_on(
            &inst,
            if status == DISCARD {
                StepDiscarded
            } else {
                state
            },
            saved,
        );
    }
}

/// The functions of the table that take no instance (or free it).
const NO_INSTANCE: [&str; 5] = [
    "fmi3GetVersion",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
];

fn all_refused(calls: &[(&'static str, Ret)], what: &str) {
    assert_eq!(calls.len(), 75 - NO_INSTANCE.len());
    for (name, r) in calls {
        assert_eq!(*r, Ret::Status(ERROR), "{name} with {what}");
    }
}

#[test]
fn every_function_refuses_a_null_or_foreign_instance_without_touching_it() {
    let (fmu3, fmu2) = (Fmu3::load(), common::Fmu::load());
    for args in [Args::Zero, Args::One] {
        // SAFETY: every function of the library with NULL (or zeroed) arguments: the FMU must
        // check each pointer before using it, which is what the test shows.
        unsafe {
            all_refused(
                &fmu3.f.call_all(null_mut(), args, &NO_INSTANCE),
                "a NULL instance",
            );
            let mut fake = [0u64; 64];
            let c = fake.as_mut_ptr() as fmi3Instance;
            all_refused(&fmu3.f.call_all(c, args, &NO_INSTANCE), "zeroed memory");
            (fmu3.f.fmi3FreeInstance)(c);
            assert!(fake.iter().all(|&w| w == 0), "nothing written");
            // What used to be an instance's header (the FMI 3.0 magic and the model tag): no
            // instance either (fmi3GetFMUState and fmi3Reset took it, fmi3FreeInstance crashed).
            let tag = <beveloid::simulation::fmu::GearFmu as beveloid_fmi::fmi::FmuModel>::tag();
            let mut forged = [0u64; 64];
            forged[..2].copy_from_slice(&[0x464d_4933_494e_5354, tag]);
            let c = forged.as_mut_ptr() as fmi3Instance;
            all_refused(&fmu3.f.call_all(c, args, &NO_INSTANCE), "a forged header");
            (fmu3.f.fmi3FreeInstance)(c);
            assert_eq!(
                &forged[..2],
                &[0x464d_4933_494e_5354, tag],
                "nothing written"
            );
            assert!(forged[2..].iter().all(|&w| w == 0), "nothing written");
            // A freed instance, while the next one is live (it may have the same memory).
            let freed = fmu3.instance("freed");
            let stale = freed.c;
            drop(freed);
            let next = fmu3.instance("next");
            all_refused(
                &fmu3.f.call_all(stale, args, &NO_INSTANCE),
                "a freed instance",
            );
            (fmu3.f.fmi3FreeInstance)(stale);
            next.initialize(None);
            assert_eq!(next.do_step(0.0, H), OK, "the next instance is untouched");
            // An FMI 2.0 instance of the same model is no FMI 3.0 instance ...
            let i2 = fmu2.instance("fmi2", false);
            all_refused(
                &fmu3.f.call_all(i2.c, args, &NO_INSTANCE),
                "an FMI 2.0 instance",
            );
            (fmu3.f.fmi3FreeInstance)(i2.c);
            // Its logger is reachable: the refusals are logged there, in the fmi3 functions'
            // names.
            assert!(i2.logged(&[
                "fmi3DoStep: this is an FMI 2.0 instance of this FMU (made by fmi2Instantiate)"
            ]));
            assert!(i2.logged(&["fmi3FreeInstance: this is an FMI 2.0 instance"]));
            assert_eq!(
                i2.setup(None),
                common::OK,
                "the FMI 2.0 instance is untouched"
            );
            // ... and an FMI 3.0 instance is no FMI 2.0 one.
            let i3 = fmu3.instance("fmi3");
            assert_eq!(
                (fmu2.f.fmi2SetupExperiment)(i3.c, 0, 0.0, 0.0, 0, 0.0),
                common::ERROR
            );
            assert_eq!((fmu2.f.fmi2DoStep)(i3.c, 0.0, H, 0), common::ERROR);
            assert_eq!((fmu2.f.fmi2GetReal)(i3.c, &0, 1, &mut 0.0), common::ERROR);
            (fmu2.f.fmi2FreeInstance)(i3.c);
            assert!(i3.logged(&["fmi2DoStep: this is an FMI 3.0 instance of this FMU"]));
            assert!(i3.logged(&["fmi2FreeInstance: this is an FMI 3.0 instance"]));
            i3.initialize(None);
            assert_eq!(i3.do_step(0.0, H), OK, "the FMI 3.0 instance is untouched");
        }
    }
}

#[test]
fn every_function_with_null_arguments_in_every_state_never_crashes() {
    let fmu = Fmu3::load();
    for state in STATES {
        for args in [Args::Zero, Args::One] {
            let (inst, _) = reach(&fmu, state);
            // SAFETY: a live instance; every other pointer NULL (lengths 0 or 1): the FMU must
            // check them all.
            let calls = unsafe { fmu.f.call_all(inst.c, args, &NO_INSTANCE) };
            for (name, r) in &calls {
                let Ret::Status(s) = *r else {
                    panic!("{name}: {r:?}")
                };
                assert!(
                    s == OK || s == ERROR,
                    "{name} in {state:?} with {args:?}: {s}"
                );
                if s == ERROR && args == Args::One {
                    assert!(
                        inst.log
                            .messages()
                            .iter()
                            .any(|m| m.text.starts_with(&format!("{name}: "))),
                        "{name} refused silently in {state:?}"
                    );
                }
            }
            assert!(
                !inst.logged(&["internal error"]),
                "{:?}",
                inst.log.messages()
            );
            // The instance works on (whatever state the calls left it in: reset it).
            assert_eq!(
                inst.reset(),
                OK,
                "{state:?} {args:?}: {:?}",
                inst.log.messages()
            );
            inst.cheap();
            inst.initialize(None);
            assert_eq!(inst.do_step(0.0, H), OK);
        }
    }
}

#[test]
fn instantiation_refuses_wrong_arguments_with_a_message() {
    let fmu = Fmu3::load();
    let refused = |r: Result<Inst3, Vec<Message3>>, parts: &[&str]| {
        let log = r.err().expect("instantiated");
        assert!(
            log.iter()
                .any(|m| m.status == ERROR && parts.iter().all(|p| m.text.contains(p))),
            "{parts:?}: {log:?}"
        );
    };
    refused(
        fmu.try_instance("a", "{00000000-0000-0000-0000-000000000000}", false),
        &[
            "fmi3InstantiateCoSimulation: instantiationToken",
            "does not match",
        ],
    );
    refused(
        fmu.try_instance("  ", &guid(), false),
        &["instanceName is NULL, blank or not UTF-8"],
    );
    refused(
        fmu.try_instance("a", &guid(), true),
        &["eventModeUsed = true", "hasEventMode"],
    );
    let log = Box::new(Log3::default());
    let env = &*log as *const Log3 as *mut std::ffi::c_void;
    let token = std::ffi::CString::new(guid()).unwrap();
    // SAFETY: live strings and environment; the FMU must return NULL (checked).
    unsafe {
        let c = (fmu.f.fmi3InstantiateModelExchange)(
            c"  ".as_ptr(),
            token.as_ptr(),
            null(),
            0,
            0,
            env,
            Some(log_message),
        );
        assert!(c.is_null());
        let c = (fmu.f.fmi3InstantiateScheduledExecution)(
            c"se".as_ptr(),
            token.as_ptr(),
            null(),
            0,
            0,
            env,
            Some(log_message),
            None,
            None,
            None,
        );
        assert!(c.is_null());
        let c = (fmu.f.fmi3InstantiateCoSimulation)(
            c"cs".as_ptr(),
            token.as_ptr(),
            null(),
            0,
            0,
            0,
            0,
            null(),
            3,
            env,
            Some(log_message),
            None,
        );
        assert!(c.is_null());
        // No logger at all: still NULL, nothing to call.
        let c = (fmu.f.fmi3InstantiateCoSimulation)(
            null(),
            token.as_ptr(),
            null(),
            0,
            0,
            0,
            0,
            null(),
            0,
            null_mut(),
            None,
            None,
        );
        assert!(c.is_null());
    }
    let m = log.messages();
    assert!(
        m.iter().any(|m| m
            .text
            .contains("fmi3InstantiateModelExchange: instanceName is NULL, blank")),
        "{m:?}"
    );
    assert!(m.iter().any(|m| m
        .text
        .contains("fmi3InstantiateScheduledExecution: this FMU has no Scheduled Execution")));
    assert!(m.iter().any(|m| m
        .text
        .contains("nRequiredIntermediateVariables = 3 with requiredIntermediateVariables NULL")));
}

fn runner(default_cases: u32) -> TestRunner {
    let cases = std::env::var("FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default_cases);
    let config = Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    };
    TestRunner::new_with_rng(config, TestRng::deterministic_rng(RngAlgorithm::ChaCha))
}

#[test]
fn deserialize_never_crashes_on_random_mutated_or_truncated_states() {
    let fmu = Fmu3::load();
    let (source, _) = reach(&fmu, Step);
    let mut s = null_mut();
    assert_eq!(source.get_state(&mut s), OK);
    let valid = source.serialize(s);
    let target = fmu.instance("target");
    let case = (
        0..valid.len(),
        any::<u8>(),
        0..valid.len() + 8,
        any::<bool>(),
    );
    runner(200)
        .run(&case, |(at, byte, cut, random)| {
            let bytes: Vec<u8> = if random {
                (0..cut).map(|k| (k as u8).wrapping_mul(byte)).collect()
            } else {
                let mut b = valid.clone();
                b[at] ^= byte.max(1);
                b.truncate(cut.max(1));
                b
            };
            let (st, state) = target.deserialize(&bytes);
            prop_assert!(st == OK || st == ERROR, "status {st}");
            if st == OK {
                prop_assert_eq!(target.set_state(state), OK);
                let mut state = state;
                prop_assert_eq!(target.free_state(&mut state), OK);
                prop_assert_eq!(target.reset(), OK);
            }
            prop_assert!(!target.logged(&["internal error"]));
            Ok(())
        })
        .unwrap();
    // The valid bytes are accepted, and the target works on.
    let (st, state) = target.deserialize(&valid);
    assert_eq!(st, OK);
    assert_eq!(target.set_state(state), OK);
    assert_eq!(target.do_step(2.0 * H, H), OK);
}

/// The states a Model Exchange instance can be in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum MeState {
    MeInstantiated,
    MeInitialization,
    Event,
    Continuous,
    MeTerminated,
}
use MeState::*;
const ME_STATES: [MeState; 5] = [
    MeInstantiated,
    MeInitialization,
    Event,
    Continuous,
    MeTerminated,
];

fn reach_me(fmu: &Fmu3, state: MeState) -> Inst3<'_> {
    let inst = fmu.me_instance("hostile-me");
    inst.cheap();
    match state {
        MeInstantiated => {}
        MeInitialization => assert_eq!(inst.enter(None), OK),
        Event | Continuous | MeTerminated => inst.initialize(None),
    }
    match state {
        Continuous => assert_eq!(inst.enter_continuous(), OK),
        MeTerminated => assert_eq!(inst.terminate(), OK),
        _ => {}
    }
    inst.log.clear();
    inst
}

/// The Model Exchange instance still works from `state`.
fn me_works_on(inst: &Inst3, state: MeState) {
    let log = || inst.log.messages();
    match state {
        MeInstantiated => inst.initialize(None),
        MeInitialization => assert_eq!(inst.exit(), OK, "{:?}", log()),
        Event => assert_eq!(inst.enter_continuous(), OK, "{:?}", log()),
        Continuous => {
            assert_eq!(inst.set_time(H), OK, "{:?}", log());
            assert_eq!(inst.completed().0, OK, "{:?}", log());
        }
        MeTerminated => {
            assert_eq!(inst.reset(), OK);
            inst.initialize(None);
        }
    }
    assert_eq!(inst.derivatives().0, OK, "{:?}", log());
}

fn me_state_rows() -> Vec<(&'static str, Call, &'static [MeState])> {
    const ALL: &[MeState] = &ME_STATES;
    vec![
        (
            "fmi3EnterInitializationMode",
            |i| i.enter(None),
            &[MeInstantiated],
        ),
        (
            "fmi3ExitInitializationMode",
            |i| i.exit(),
            &[MeInitialization],
        ),
        (
            "fmi3EnterEventMode",
            |i| i.enter_event(),
            &[Event, Continuous],
        ),
        (
            "fmi3EnterContinuousTimeMode",
            |i| i.enter_continuous(),
            &[Event],
        ),
        (
            "fmi3UpdateDiscreteStates",
            |i| i.update_discrete_states().0,
            &[Event],
        ),
        (
            "fmi3CompletedIntegratorStep",
            |i| i.completed().0,
            &[Continuous],
        ),
        ("fmi3SetTime", |i| i.set_time(H), &[Event, Continuous]),
        (
            "fmi3SetContinuousStates",
            |i| i.set_states(&vec![0.0; n_states()]),
            &[Continuous],
        ),
        (
            "fmi3GetContinuousStates",
            |i| i.states().0,
            &[MeInitialization, Event, Continuous, MeTerminated],
        ),
        (
            "fmi3GetContinuousStateDerivatives",
            |i| i.derivatives().0,
            // FMI 3.0.2, section 2.3.3 (Initialization Mode), 2.3.5 (Event Mode), 3.2.1
            // (Continuous-Time Mode), 2.3.10 (Terminated): allowed in all four.
            &[MeInitialization, Event, Continuous, MeTerminated],
        ),
        (
            "fmi3GetEventIndicators",
            |i| i.indicators().0,
            &[MeInitialization, Event, Continuous, MeTerminated],
        ),
        (
            "fmi3GetNominalsOfContinuousStates",
            |i| {
                let mut v = vec![0.0; n_states()];
                unsafe { (i.fmu.f.fmi3GetNominalsOfContinuousStates)(i.c, v.as_mut_ptr(), v.len()) }
            },
            // FMI 3.0.2: listed in Initialization Mode, the Initialized super state (Event and
            // Continuous-Time Mode) and Terminated, not in Instantiated.
            &[MeInitialization, Event, Continuous, MeTerminated],
        ),
        (
            "fmi3GetNumberOfContinuousStates",
            |i| {
                let mut n = 0;
                let s = unsafe { (i.fmu.f.fmi3GetNumberOfContinuousStates)(i.c, &mut n) };
                assert_eq!(n, n_states());
                s
            },
            ALL,
        ),
        (
            "fmi3GetFloat64",
            |i| {
                i.get_float64s(&[vr("mesh.force"), vr("mesh.drive_indicator")])
                    .0
            },
            &[MeInitialization, Event, Continuous, MeTerminated],
        ),
        ("fmi3Terminate", |i| i.terminate(), &[Event, Continuous]),
        (
            "fmi3GetFMUState",
            |i| {
                let mut s = null_mut();
                i.get_state(&mut s)
            },
            ALL,
        ),
        ("fmi3Reset", |i| i.reset(), ALL),
        ("fmi3DoStep", |i| i.do_step(0.0, H), &[]),
        (
            "fmi3EnterStepMode",
            |i| unsafe { (i.fmu.f.fmi3EnterStepMode)(i.c) },
            &[],
        ),
    ]
}

#[test]
fn every_model_exchange_function_is_allowed_exactly_in_its_states() {
    let fmu = Fmu3::load();
    for (function, call, allowed) in me_state_rows() {
        for state in ME_STATES {
            let inst = reach_me(&fmu, state);
            let s = call(&inst);
            let what = format!("{function} in {state:?}: {:?}", inst.log.messages());
            if allowed.contains(&state) {
                assert_eq!(s, OK, "{what}");
                continue;
            }
            assert_eq!(s, ERROR, "{what}");
            assert!(
                inst.log.messages().iter().any(|m| m.status == ERROR
                    && m.category == "logStatusError"
                    && m.text.starts_with(&format!("{function}: "))),
                "{what}"
            );
            me_works_on(&inst, state);
        }
    }
}

fn me_bad_rows() -> Vec<(MeState, Call, &'static [&'static str])> {
    vec![
        (
            Continuous,
            |i| i.set_states(&[0.0; 3]),
            &[
                "fmi3SetContinuousStates: continuousStates[] has length 3, this FMU has 16",
                "(the <ContinuousStateDerivative> elements of the model description)",
            ],
        ),
        (
            Continuous,
            |i| unsafe { (i.fmu.f.fmi3SetContinuousStates)(i.c, null(), 16) },
            &["fmi3SetContinuousStates: continuousStates[] is NULL although its length is 16"],
        ),
        (
            Continuous,
            |i| {
                let (_, mut x) = i.states();
                x[3] = f64::NAN;
                i.set_states(&x)
            },
            &[
                "fmi3SetContinuousStates: continuousStates[3] = NaN",
                "is not finite",
            ],
        ),
        (
            Event,
            |i| unsafe {
                (i.fmu.f.fmi3GetContinuousStateDerivatives)(i.c, [0.0; 2].as_mut_ptr(), 2)
            },
            &[
                "fmi3GetContinuousStateDerivatives: derivatives[] has length 2",
                "(the <ContinuousStateDerivative> elements of the model description)",
            ],
        ),
        (
            Event,
            |i| unsafe {
                (i.fmu.f.fmi3GetNominalsOfContinuousStates)(i.c, [0.0; 3].as_mut_ptr(), 3)
            },
            &[
                "fmi3GetNominalsOfContinuousStates: nominals[] has length 3, this FMU has 16",
                "(the <ContinuousStateDerivative> elements of the model description)",
            ],
        ),
        (
            Event,
            |i| unsafe { (i.fmu.f.fmi3GetEventIndicators)(i.c, [0.0; 3].as_mut_ptr(), 3) },
            &[
                "fmi3GetEventIndicators: eventIndicators[] has length 3, this FMU has 2",
                "(the <EventIndicator> elements of the model description)",
            ],
        ),
        (
            Event,
            |i| unsafe { (i.fmu.f.fmi3GetEventIndicators)(i.c, null_mut(), 2) },
            &["fmi3GetEventIndicators: eventIndicators[] is NULL although its length is 2"],
        ),
        (
            Event,
            |i| i.set_time(f64::NAN),
            &["fmi3SetTime: time = NaN must be finite"],
        ),
        (
            Event,
            |i| i.set_time(-1.0),
            &["fmi3SetTime: time = -1 must be finite and not before the start time"],
        ),
        (
            Event,
            |i| unsafe { (i.fmu.f.fmi3GetNumberOfEventIndicators)(i.c, null_mut()) },
            &["fmi3GetNumberOfEventIndicators: the count is NULL"],
        ),
        (
            Continuous,
            |i| unsafe { (i.fmu.f.fmi3CompletedIntegratorStep)(i.c, 0, null_mut(), &mut 0) },
            &["fmi3CompletedIntegratorStep: enterEventMode is NULL"],
        ),
        (
            Event,
            |i| unsafe {
                let mut f = 0u8;
                (i.fmu.f.fmi3UpdateDiscreteStates)(
                    i.c,
                    &mut f,
                    &mut f,
                    null_mut(),
                    &mut f,
                    &mut f,
                    &mut 0.0,
                )
            },
            &["fmi3UpdateDiscreteStates: nominalsOfContinuousStatesChanged is NULL"],
        ),
        (
            Event,
            |i| {
                // A Co-Simulation state is refused by a Model Exchange instance.
                let cs = i.fmu.instance("cs");
                cs.initialize(None);
                let mut s = null_mut();
                assert_eq!(cs.get_state(&mut s), OK);
                let bytes = cs.serialize(s);
                let (st, restored) = i.deserialize(&bytes);
                assert_eq!(st, OK);
                i.set_state(restored)
            },
            &["fmi3SetFMUState: the FMU state was saved in state Step Mode of Co-Simulation"],
        ),
    ]
}

#[test]
fn every_bad_model_exchange_argument_is_refused_and_the_instance_works_on() {
    let fmu = Fmu3::load();
    for (k, (state, call, parts)) in me_bad_rows().into_iter().enumerate() {
        let inst = reach_me(&fmu, state);
        let s = call(&inst);
        let what = format!("row {k} ({state:?}, {parts:?}): {:?}", inst.log.messages());
        assert_eq!(s, ERROR, "{what}");
        assert!(inst.logged(parts), "{what}");
        speaks_fmi3(&inst, &what);
        me_works_on(&inst, state);
    }
}

#[test]
fn every_function_on_a_model_exchange_instance_in_every_state_never_crashes() {
    let fmu = Fmu3::load();
    for state in ME_STATES {
        for args in [Args::Zero, Args::One] {
            let inst = reach_me(&fmu, state);
            // SAFETY: a live instance; every other pointer NULL (lengths 0 or 1).
            let calls = unsafe { fmu.f.call_all(inst.c, args, &NO_INSTANCE) };
            for (name, r) in &calls {
                let Ret::Status(s) = *r else {
                    panic!("{name}: {r:?}")
                };
                assert!(
                    s == OK || s == ERROR,
                    "{name} in {state:?} with {args:?}: {s}"
                );
            }
            assert!(
                !inst.logged(&["internal error"]),
                "{:?}",
                inst.log.messages()
            );
            assert_eq!(inst.reset(), OK);
            inst.cheap();
            inst.initialize(None);
            assert_eq!(inst.enter_continuous(), OK);
            assert_eq!(inst.derivatives().0, OK);
        }
    }
}

/// Model Exchange through FMI 3.0 with states and times of absurd magnitude (finite, so
/// fmi3SetTime and fmi3SetContinuousStates take them), on the full default model: every
/// derivative, indicator and output call answers with finite values or refuses with
/// fmi3Error and a log line (the time in scientific notation), never a panic or a hang; the
/// huge states, which overflow the mesh force, are refused.
#[test]
fn model_exchange_absurd_states_and_times_give_an_answer_not_a_crash() {
    let fmu = Fmu3::load();
    let mut refused = 0;
    for (name, t, scale) in common::ABSURD_INPUTS {
        let inst = fmu.me_instance(name);
        inst.initialize(None);
        assert_eq!(inst.enter_continuous(), OK, "{name}");
        let (_, mut x) = inst.states();
        common::scale_states(&mut x, scale);
        inst.log.clear();
        assert_eq!((inst.set_time(t), inst.set_states(&x)), (OK, OK), "{name}");
        let (s, dx) = inst.derivatives();
        let logged = |i: &Inst3| !i.log.messages().is_empty();
        let what = format!("{name}: derivatives");
        let answered = common::finite_or_refused(&what, s, &dx, logged(&inst));
        // Finite states that overflow the model: a Discard (the importer may retry from a
        // smaller step), never an Error.
        assert_ne!(
            s,
            common::ERROR,
            "{name}: derivatives refused with Error, not Discard"
        );
        refused += !answered as usize;
        if !answered && t == 1e300 {
            assert!(inst.logged(&["at t = 1e300 s", "outside the model's range"]));
        }
        if answered {
            let (s, z) = inst.indicators();
            common::finite_or_refused(&format!("{name}: indicators"), s, &z, logged(&inst));
            // Outputs: fmi3OK (the helper asserts it) with finite values.
            let ys = inst.outputs();
            assert!(ys.iter().all(|v| v.is_finite()), "{name}: outputs {ys:?}");
        }
    }
    let cases = common::ABSURD_INPUTS.len();
    assert!(refused >= 2, "{refused} of {cases} cases refused");
}

/// The messages of the shared instance name FMI 3.0's functions, types and states on an FMI 3.0
/// instance: a step past the stop time, a fixed parameter set after initialization, a wrong
/// type, a state of the other interface's machine.
#[test]
fn fmi3_messages_name_fmi3_functions_types_and_states() {
    let fmu = Fmu3::load();
    let inst = fmu.instance("words");
    inst.cheap();
    inst.initialize(Some(1e-4));
    assert_eq!(inst.do_step(0.0, 2e-4), ERROR);
    assert!(inst.logged(&[
        "fmi3DoStep: ",
        "ends after stopTime = 0.0001 s of fmi3EnterInitializationMode"
    ]));
    assert_eq!(inst.set_float64("pinion.Ra", 1e-6), ERROR);
    assert!(inst.logged(&["it can be set only before fmi3ExitInitializationMode"]));
    assert_eq!(inst.get_int32s(&[vr("mesh.force")]).0, ERROR);
    assert!(inst.logged(&["mesh.force of type Float64, not Int32"]));
    speaks_fmi3(&inst, "words");
}
