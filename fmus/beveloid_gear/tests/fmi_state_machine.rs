//! The FMI state machine and a hostile master through the C ABI, table-driven: every row starts an
//! instance in a state, makes one call (in the wrong state, or with a bad argument, value
//! reference, type, value, step size, FMU state or status request, or one that provokes a
//! numerical failure), and checks the status, the logged message (status, category, instance,
//! "fmi2Xxx: ..." with the reason) and that the instance still works afterwards — in the same
//! state, or after a rollback with fmi2SetFMUstate where the row changed the state. Rows use the
//! cheap harmonic model without roughness and friction. No two rows make the same call from the
//! same state with arguments of the same kind. Below the table: what no single call shows
//! (NULL and foreign instances, fmi2Instantiate, refused parameter sets fixed in place, refused
//! multi-value sets, outputs in initialization mode).

mod common;

use beveloid_fmi::fmi::types::*;
use common::*;
use std::ptr::{null, null_mut};

#[derive(Debug, Clone, Copy, PartialEq)]
enum Start {
    Instantiated,
    Initialization,
    StepComplete,
    StepFailed,
    Terminated,
    /// A Model Exchange instance just instantiated.
    MeInstantiated,
    /// A Model Exchange instance in eventMode at the start time.
    Event,
    /// A Model Exchange instance in continuousTimeMode at T.
    Continuous,
}

impl Start {
    /// Rows from this state run on a Model Exchange instance.
    fn exchange(self) -> bool {
        matches!(
            self,
            Start::MeInstantiated | Start::Event | Start::Continuous
        )
    }
}

/// The expected status; for a failed step also what fmi2Terminated must say.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Expect {
    Error,
    Discard,
    StepDiscard { terminated: bool },
}

/// How the instance is shown to work on: in the state it was in, or rolled back first.
#[derive(Debug, Clone, Copy, PartialEq)]
enum After {
    Same,
    Rollback,
}

/// The time of the state saved in stepComplete.
const T: f64 = 2e-5;
const H: f64 = 1e-5;

/// Brings a cheap instance into `from` and saves an FMU state there (stepComplete's at T; the
/// stepFailed row's is that of stepComplete).
fn reach(inst: &Inst, from: Start) -> fmi2FMUstate {
    cheap(inst);
    let mut saved = null_mut();
    if from == Start::Initialization {
        assert_eq!((inst.setup(None), inst.enter()), (OK, OK));
    }
    if matches!(
        from,
        Start::StepComplete | Start::StepFailed | Start::Terminated
    ) {
        inst.initialize(None);
        assert_eq!((inst.do_step(0.0, H), inst.do_step(H, H)), (OK, OK));
    }
    if matches!(from, Start::Event | Start::Continuous) {
        inst.initialize(None);
    }
    if from == Start::Continuous {
        assert_eq!((inst.enter_continuous(), inst.set_time(T)), (OK, OK));
    }
    assert_eq!(inst.get_state(&mut saved), OK);
    match from {
        Start::StepFailed => assert_eq!(inst.do_step(T, 1e6), DISCARD),
        // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live
        // local, NULL or a handle the instance does not own, and the FMI layer must refuse the last
        // two (what the row tests).
        Start::Terminated => assert_eq!(unsafe { (inst.fmu.f.fmi2Terminate)(inst.c) }, OK),
        _ => {}
    }
    inst.log.clear();
    saved
}

/// The instance works on from `from` (stepFailed: after the rollback done before).
fn works_on(inst: &Inst, from: Start) {
    match from {
        Start::Instantiated => {
            inst.initialize(None);
            assert_eq!(inst.do_step(0.0, H), OK);
        }
        Start::Initialization => {
            assert_eq!(inst.exit(), OK, "{:?}", inst.log.messages());
            assert_eq!(inst.do_step(0.0, H), OK);
        }
        Start::StepComplete | Start::StepFailed => {
            assert_eq!(inst.do_step(T, H), OK, "{:?}", inst.log.messages())
        }
        Start::MeInstantiated => {
            inst.initialize(None);
            assert_eq!(inst.enter_continuous(), OK);
            assert_eq!(inst.derivatives(n_states()).0, OK);
        }
        Start::Event => {
            assert_eq!(inst.enter_continuous(), OK, "{:?}", inst.log.messages());
            assert_eq!(inst.derivatives(n_states()).0, OK);
        }
        Start::Continuous => {
            let (s, x) = inst.states(n_states());
            assert_eq!(s, OK, "{:?}", inst.log.messages());
            assert_eq!((inst.set_time(T + H), inst.set_states(&x)), (OK, OK));
            let (s, dx) = inst.derivatives(n_states());
            assert!(s == OK && dx.iter().all(|v| v.is_finite()), "{dx:?}");
        }
        Start::Terminated => {
            assert_eq!(inst.get_reals(&[vr("mesh.force")]).0, OK);
            // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live
            // local, NULL or a handle the instance does not own, and the FMI layer must refuse the
            // last two (what the row tests).
            assert_eq!(unsafe { (inst.fmu.f.fmi2Reset)(inst.c) }, OK);
            inst.initialize(None);
            assert_eq!(inst.do_step(0.0, H), OK);
        }
    }
}

type Call = fn(&Inst) -> fmi2Status;
/// (state reached, call, expected status, how it works on, function, the parts one logged
/// message of that function must contain).
type Row = (
    Start,
    Call,
    Expect,
    After,
    &'static str,
    &'static [&'static str],
);

fn state_of_other_instance(i: &Inst) -> fmi2FMUstate {
    let other = i.fmu.instance("other", false);
    let mut s = null_mut();
    assert_eq!(other.get_state(&mut s), OK);
    std::mem::forget(other); // keep its state alive: the pointer must stay foreign, not freed
    s
}

fn freed_state_is_refused(i: &Inst) -> fmi2Status {
    let mut s = null_mut();
    assert_eq!(i.get_state(&mut s), OK);
    let stale = s;
    // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live local,
    // NULL or a handle the instance does not own, and the FMI layer must refuse the last two (what
    // the row tests).
    assert_eq!(unsafe { (i.fmu.f.fmi2FreeFMUstate)(i.c, &mut s) }, OK);
    i.set_state(stale)
}

/// A Co-Simulation instance's state (stepComplete), serialized and read into a Model Exchange
/// instance, then restored there: refused.
fn cs_state_into_exchange(i: &Inst) -> fmi2Status {
    let other = i.fmu.instance("cs", false);
    cheap(&other);
    other.initialize(None);
    let mut s = null_mut();
    assert_eq!(other.get_state(&mut s), OK);
    let bytes = other.serialize(s);
    let mut mine = null_mut();
    // SAFETY: `bytes` is a live buffer of the length passed; `mine` a live out-pointer.
    let read = unsafe {
        (i.fmu.f.fmi2DeSerializeFMUstate)(i.c, bytes.as_ptr() as _, bytes.len(), &mut mine)
    };
    assert_eq!(read, OK, "{:?}", i.log.messages());
    i.set_state(mine)
}

fn buffer_too_small(i: &Inst) -> fmi2Status {
    let mut s = null_mut();
    assert_eq!(i.get_state(&mut s), OK);
    let mut buf = [0 as fmi2Byte; 64];
    // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live local,
    // NULL or a handle the instance does not own, and the FMI layer must refuse the last two (what
    // the row tests).
    unsafe { (i.fmu.f.fmi2SerializeFMUstate)(i.c, s, buf.as_mut_ptr(), buf.len()) }
}

fn null_buffer(i: &Inst) -> fmi2Status {
    let mut s = null_mut();
    assert_eq!(i.get_state(&mut s), OK);
    // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live local,
    // NULL or a handle the instance does not own, and the FMI layer must refuse the last two (what
    // the row tests).
    unsafe { (i.fmu.f.fmi2SerializeFMUstate)(i.c, s, null_mut(), 1 << 20) }
}

/// The one table.
#[rustfmt::skip]
fn rows() -> Vec<Row> {
    use {After::*, Expect::*, Start::*};
    vec![
        // Calls in the wrong state.
        (Instantiated, |i| i.exit(), Error, Same, "fmi2ExitInitializationMode", &["not allowed in state instantiated"]),
        (Instantiated, |i| i.do_step(0.0, H), Error, Same, "fmi2DoStep", &["not allowed in state instantiated"]),
        // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live
        // local, NULL or a handle the instance does not own, and the FMI layer must refuse the last
        // two (what the row tests).
        (Instantiated, |i| unsafe { (i.fmu.f.fmi2Terminate)(i.c) }, Error, Same, "fmi2Terminate", &["illegal call sequence"]),
        (Instantiated, |i| i.get_reals(&[vr("mesh.force")]).0, Error, Same, "fmi2GetReal", &["not allowed in state instantiated"]),
        (Instantiated, |i| unsafe { (i.fmu.f.fmi2GetStatus)(i.c, fmi2DoStepStatus, &mut 0) }, Error, Same, "fmi2GetStatus", &["not allowed in state instantiated"]),
        (Instantiated, |i| unsafe { (i.fmu.f.fmi2GetRealStatus)(i.c, fmi2LastSuccessfulTime, &mut 0.0) }, Error, Same, "fmi2GetRealStatus", &["illegal call sequence"]),
        (Instantiated, |i| unsafe { (i.fmu.f.fmi2GetRealOutputDerivatives)(i.c, null(), 0, null(), null_mut()) }, Error, Same, "fmi2GetRealOutputDerivatives", &["instantiated"]),
        (Initialization, |i| i.setup(None), Error, Same, "fmi2SetupExperiment", &["not allowed in state initializationMode"]),
        (Initialization, |i| i.enter(), Error, Same, "fmi2EnterInitializationMode", &["initializationMode"]),
        (Initialization, |i| i.do_step(0.0, H), Error, Same, "fmi2DoStep", &["initializationMode"]),
        // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live
        // local, NULL or a handle the instance does not own, and the FMI layer must refuse the last
        // two (what the row tests).
        (Initialization, |i| unsafe { (i.fmu.f.fmi2Terminate)(i.c) }, Error, Same, "fmi2Terminate", &["not allowed in state initializationMode"]),
        (Initialization, |i| unsafe { (i.fmu.f.fmi2GetBooleanStatus)(i.c, fmi2Terminated, &mut 0) }, Error, Same, "fmi2GetBooleanStatus", &["initializationMode"]),
        (StepComplete, |i| i.setup(None), Error, Same, "fmi2SetupExperiment", &["not allowed in state stepComplete"]),
        (StepComplete, |i| i.enter(), Error, Same, "fmi2EnterInitializationMode", &["stepComplete"]),
        (StepComplete, |i| i.exit(), Error, Same, "fmi2ExitInitializationMode", &["not allowed in state stepComplete"]),
        (StepFailed, |i| i.do_step(T, H), Error, Rollback, "fmi2DoStep", &["not allowed in state stepFailed"]),
        (StepFailed, |i| i.set_real("drive.torque", 900.0), Error, Rollback, "fmi2SetReal", &["stepFailed"]),
        (StepFailed, |i| i.exit(), Error, Rollback, "fmi2ExitInitializationMode", &["stepFailed"]),
        (Terminated, |i| i.do_step(T, H), Error, Same, "fmi2DoStep", &["not allowed in state terminated"]),
        (Terminated, |i| i.set_real("drive.torque", 1.0), Error, Same, "fmi2SetReal", &["terminated"]),
        (Terminated, |i| i.set_real("pinion.Ra", 1e-6), Error, Same, "fmi2SetReal", &["not allowed in state terminated"]),
        // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live
        // local, NULL or a handle the instance does not own, and the FMI layer must refuse the last
        // two (what the row tests).
        (Terminated, |i| unsafe { (i.fmu.f.fmi2Terminate)(i.c) }, Error, Same, "fmi2Terminate", &["terminated"]),
        (Terminated, |i| i.exit(), Error, Same, "fmi2ExitInitializationMode", &["not allowed in state terminated"]),
        (Terminated, |i| i.enter(), Error, Same, "fmi2EnterInitializationMode", &["terminated"]),
        (Terminated, |i| i.setup(None), Error, Same, "fmi2SetupExperiment", &["terminated"]),
        // fmi2CancelStep: steps are synchronous, in every state.
        (Instantiated, |i| unsafe { (i.fmu.f.fmi2CancelStep)(i.c) }, Error, Same, "fmi2CancelStep", &["steps are synchronous"]),
        // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live
        // local, NULL or a handle the instance does not own, and the FMI layer must refuse the last
        // two (what the row tests).
        (Initialization, |i| unsafe { (i.fmu.f.fmi2CancelStep)(i.c) }, Error, Same, "fmi2CancelStep", &["steps are synchronous"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2CancelStep)(i.c) }, Error, Same, "fmi2CancelStep", &["in state stepComplete: steps are synchronous", "allowed in: stepInProgress"]),
        (StepFailed, |i| unsafe { (i.fmu.f.fmi2CancelStep)(i.c) }, Error, Rollback, "fmi2CancelStep", &["steps are synchronous"]),
        (Terminated, |i| unsafe { (i.fmu.f.fmi2CancelStep)(i.c) }, Error, Same, "fmi2CancelStep", &["steps are synchronous"]),
        // Model Exchange: calls in the wrong state of its state machine.
        (MeInstantiated, |i| i.set_time(0.0), Error, Same, "fmi2SetTime", &["not allowed in state instantiated (allowed in: eventMode, continuousTimeMode)"]),
        (MeInstantiated, |i| i.derivatives(n_states()).0, Error, Same, "fmi2GetDerivatives", &["not allowed in state instantiated"]),
        (MeInstantiated, |i| i.states(n_states()).0, Error, Same, "fmi2GetContinuousStates", &["instantiated"]),
        (Event, |i| i.do_step(0.0, H), Error, Same, "fmi2DoStep", &["not allowed in state eventMode (allowed in: stepComplete)"]),
        (Event, |i| i.set_states(&vec![0.0; n_states()]), Error, Same, "fmi2SetContinuousStates", &["not allowed in state eventMode"]),
        (Event, |i| unsafe { (i.fmu.f.fmi2CompletedIntegratorStep)(i.c, fmi2True, &mut 0, &mut 0) }, Error, Same, "fmi2CompletedIntegratorStep", &["eventMode"]),
        (Event, |i| i.exit(), Error, Same, "fmi2ExitInitializationMode", &["not allowed in state eventMode"]),
        (Continuous, |i| unsafe { (i.fmu.f.fmi2NewDiscreteStates)(i.c, &mut fmi2EventInfo::default()) }, Error, Same, "fmi2NewDiscreteStates", &["not allowed in state continuousTimeMode (allowed in: eventMode)"]),
        (Continuous, |i| i.enter_continuous(), Error, Same, "fmi2EnterContinuousTimeMode", &["continuousTimeMode"]),
        (Continuous, |i| i.enter(), Error, Same, "fmi2EnterInitializationMode", &["continuousTimeMode"]),
        (Continuous, |i| unsafe { (i.fmu.f.fmi2GetRealStatus)(i.c, fmi2LastSuccessfulTime, &mut 0.0) }, Error, Same, "fmi2GetRealStatus", &["not allowed in state continuousTimeMode"]),
        // The other interface's functions: Co-Simulation ones on Model Exchange and back.
        (Event, |i| unsafe { (i.fmu.f.fmi2SetRealInputDerivatives)(i.c, &vr("drive.torque"), 1, &1, &1.0) }, Error, Same, "fmi2SetRealInputDerivatives", &["a Co-Simulation function, but this instance was instantiated for Model Exchange"]),
        (Initialization, |i| i.states(n_states()).0, Error, Same, "fmi2GetContinuousStates", &["a Model Exchange function, but this instance was instantiated for Co-Simulation"]),
        (Terminated, |i| i.indicators(n_indicators()).0, Error, Same, "fmi2GetEventIndicators", &["a Model Exchange function"]),
        (Initialization, |i| unsafe { (i.fmu.f.fmi2GetNominalsOfContinuousStates)(i.c, vec![0.0; n_states()].as_mut_ptr(), n_states()) }, Error, Same, "fmi2GetNominalsOfContinuousStates", &["instantiated for Co-Simulation"]),
        (StepComplete, |i| i.derivatives(n_states()).0, Error, Same, "fmi2GetDerivatives", &["not allowed in state stepComplete"]),
        (Continuous, cs_state_into_exchange, Error, Same, "fmi2SetFMUstate", &["saved in state stepComplete of Co-Simulation, this instance is a Model Exchange instance"]),
        // Model Exchange arguments: lengths, NULL arrays and pointers, non-finite values.
        (Continuous, |i| i.set_states(&[0.0; 3]), Error, Same, "fmi2SetContinuousStates", &["x[] has length 3, this FMU has 16"]),
        (Continuous, |i| { let mut x = i.states(n_states()).1; x[3] = f64::NAN; i.set_states(&x) }, Error, Same, "fmi2SetContinuousStates", &["x[3] = NaN (state.pinion.theta) is not finite"]),
        (Continuous, |i| unsafe { (i.fmu.f.fmi2SetContinuousStates)(i.c, null(), n_states()) }, Error, Same, "fmi2SetContinuousStates", &["x[] is NULL although its length is 16"]),
        (Continuous, |i| i.derivatives(n_states() + 1).0, Error, Same, "fmi2GetDerivatives", &["derivatives[] has length 17, this FMU has 16"]),
        (Continuous, |i| unsafe { (i.fmu.f.fmi2GetDerivatives)(i.c, null_mut(), n_states()) }, Error, Same, "fmi2GetDerivatives", &["derivatives[] is NULL"]),
        (Continuous, |i| i.indicators(3).0, Error, Same, "fmi2GetEventIndicators", &["eventIndicators[] has length 3, this FMU has 2 (numberOfEventIndicators)"]),
        (Continuous, |i| i.states(0).0, Error, Same, "fmi2GetContinuousStates", &["x[] has length 0, this FMU has 16"]),
        (Continuous, |i| unsafe { (i.fmu.f.fmi2GetNominalsOfContinuousStates)(i.c, null_mut(), n_states()) }, Error, Same, "fmi2GetNominalsOfContinuousStates", &["x_nominal[] is NULL"]),
        // SAFETY: the instance is a live instance of the loaded FMU; the array is a live local of
        // the length passed, which the FMI layer must refuse (what the row tests).
        (Continuous, |i| unsafe { (i.fmu.f.fmi2GetNominalsOfContinuousStates)(i.c, [0.0; 3].as_mut_ptr(), 3) }, Error, Same, "fmi2GetNominalsOfContinuousStates", &["x_nominal[] has length 3, this FMU has 16 (numberOfContinuousStates: the <Derivatives> of the model description)"]),
        (Continuous, |i| unsafe { (i.fmu.f.fmi2CompletedIntegratorStep)(i.c, fmi2True, null_mut(), &mut 0) }, Error, Same, "fmi2CompletedIntegratorStep", &["enterEventMode is NULL"]),
        (Event, |i| unsafe { (i.fmu.f.fmi2NewDiscreteStates)(i.c, null_mut()) }, Error, Same, "fmi2NewDiscreteStates", &["fmi2eventInfo is NULL"]),
        (Continuous, |i| i.set_time(f64::NAN), Error, Same, "fmi2SetTime", &["time = NaN must be finite"]),
        (Event, |i| i.set_time(-1.0), Error, Same, "fmi2SetTime", &["time = -1 must be finite and not before the start time 0 s"]),
        (Continuous, |i| i.set_real("state.pinion.x", 1e-6), Error, Same, "fmi2SetReal", &["state.pinion.x = 0.000001: is computed by the model (a local variable) and cannot be set"]),
        (Event, |i| i.set_real("pinion.Ra", 1e-6), Error, Same, "fmi2SetReal", &["pinion.Ra is a fixed parameter"]),
        (Continuous, |i| { i.set_states(&vec![1e300; n_states()]); i.derivatives(n_states()).0 }, Discard, Rollback, "fmi2GetDerivatives", &["the derivative of", "outside the model's range (retry with a smaller step)"]),
        // Writes to outputs, and to fixed parameters after initialization.
        (Instantiated, |i| i.set_real("mesh.force", 1.0), Error, Same, "fmi2SetReal", &["mesh.force = 1: is an output and cannot be set"]),
        (StepComplete, |i| i.set_real("mesh.force", 1.0), Error, Same, "fmi2SetReal", &["mesh.force = 1: is an output"]),
        (Instantiated, |i| i.set_integer("mesh.contact", 1), Error, Same, "fmi2SetInteger", &["mesh.contact = 1: is an output"]),
        (StepComplete, |i| i.set_boolean("model.friction", true), Error, Same, "fmi2SetBoolean", &["model.friction is a fixed parameter"]),
        (StepComplete, |i| i.set_real("pinion.Ra", 1e-6), Error, Same, "fmi2SetReal", &["pinion.Ra is a fixed parameter"]),
        (StepComplete, |i| i.set_integer("solver.method", 2), Error, Same, "fmi2SetInteger", &["solver.method is a fixed parameter"]),
        // Unknown value references and wrong types.
        // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live
        // local, NULL or a handle the instance does not own, and the FMI layer must refuse the last
        // two (what the row tests).
        (Instantiated, |i| unsafe { (i.fmu.f.fmi2SetReal)(i.c, &100_000, 1, &1.0) }, Error, Same, "fmi2SetReal", &["unknown value reference 100000"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetReal)(i.c, &100_000, 1, &mut 0.0) }, Error, Same, "fmi2GetReal", &["unknown value reference 100000"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetInteger)(i.c, &u32::MAX, 1, &mut 0) }, Error, Same, "fmi2GetInteger", &["unknown value reference 4294967295"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetBoolean)(i.c, &100_000, 1, &mut 0) }, Error, Same, "fmi2GetBoolean", &["unknown value reference 100000 (this FMU has 0 to "]),
        (Instantiated, |i| unsafe { (i.fmu.f.fmi2SetInteger)(i.c, &100_000, 1, &1) }, Error, Same, "fmi2SetInteger", &["unknown value reference 100000"]),
        (Instantiated, |i| unsafe { (i.fmu.f.fmi2SetBoolean)(i.c, &u32::MAX, 1, &1) }, Error, Same, "fmi2SetBoolean", &["unknown value reference"]),
        // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live
        // local, NULL or a handle the instance does not own, and the FMI layer must refuse the last
        // two (what the row tests).
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetString)(i.c, &100_000, 1, &mut null()) }, Error, Same, "fmi2GetString", &["unknown value reference 100000"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2SetRealInputDerivatives)(i.c, &100_000, 1, &1, &1.0) }, Error, Same, "fmi2SetRealInputDerivatives", &["unknown value reference 100000"]),
        (StepComplete, |i| i.get_reals(&[vr("mesh.force"), 100_000]).0, Error, Same, "fmi2GetReal", &["unknown value reference 100000"]),
        (StepComplete, |i| i.get_reals(&[vr("pinion.teeth")]).0, Error, Same, "fmi2GetReal", &["pinion.teeth of type Integer, not Real"]),
        (StepComplete, |i| i.get_reals(&[vr("mesh.contact")]).0, Error, Same, "fmi2GetReal", &["mesh.contact of type Integer, not Real"]),
        (StepComplete, |i| i.get_integers(&[vr("mesh.force")]).0, Error, Same, "fmi2GetInteger", &["mesh.force of type Real, not Integer"]),
        (StepComplete, |i| i.get_integers(&[vr("model.roughness")]).0, Error, Same, "fmi2GetInteger", &["of type Boolean, not Integer"]),
        // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live
        // local, NULL or a handle the instance does not own, and the FMI layer must refuse the last
        // two (what the row tests).
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetBoolean)(i.c, &vr("mesh.force"), 1, &mut 0) }, Error, Same, "fmi2GetBoolean", &["mesh.force of type Real, not Boolean"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetString)(i.c, &0, 1, &mut null()) }, Error, Same, "fmi2GetString", &["not String"]),
        (Instantiated, |i| unsafe { (i.fmu.f.fmi2SetReal)(i.c, &vr("model.friction"), 1, &1.0) }, Error, Same, "fmi2SetReal", &["model.friction of type Boolean, not Real"]),
        (Instantiated, |i| unsafe { (i.fmu.f.fmi2SetReal)(i.c, &vr("pinion.teeth"), 1, &30.0) }, Error, Same, "fmi2SetReal", &["pinion.teeth of type Integer, not Real"]),
        (Instantiated, |i| i.set_integer("mesh.backlash0", 1), Error, Same, "fmi2SetInteger", &["of type Real, not Integer"]),
        (Instantiated, |i| i.set_integer("model.friction", 1), Error, Same, "fmi2SetInteger", &["of type Boolean, not Integer"]),
        // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live
        // local, NULL or a handle the instance does not own, and the FMI layer must refuse the last
        // two (what the row tests).
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2SetBoolean)(i.c, &vr("drive.torque"), 1, &1) }, Error, Same, "fmi2SetBoolean", &["drive.torque of type Real, not Boolean"]),
        (Instantiated, |i| unsafe { (i.fmu.f.fmi2SetString)(i.c, &vr("pinion.teeth"), 1, &c"32".as_ptr()) }, Error, Same, "fmi2SetString", &["not String", "no String variables"]),
        // NULL arrays with a non-zero length.
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetReal)(i.c, null(), 2, &mut 0.0) }, Error, Same, "fmi2GetReal", &["vr[] is NULL although its length is 2"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetReal)(i.c, &0, 1, null_mut()) }, Error, Same, "fmi2GetReal", &["value[] is NULL"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetInteger)(i.c, null(), 1, &mut 0) }, Error, Same, "fmi2GetInteger", &["vr[] is NULL although its length is 1"]),
        // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live
        // local, NULL or a handle the instance does not own, and the FMI layer must refuse the last
        // two (what the row tests).
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetBoolean)(i.c, &vr("model.friction"), 1, null_mut()) }, Error, Same, "fmi2GetBoolean", &["value[] is NULL although its length is 1"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetString)(i.c, &0, 1, null_mut()) }, Error, Same, "fmi2GetString", &["value[] is NULL"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2SetReal)(i.c, null(), 1, &1.0) }, Error, Same, "fmi2SetReal", &["vr[] is NULL"]),
        (Instantiated, |i| unsafe { (i.fmu.f.fmi2SetReal)(i.c, &0, 1, null()) }, Error, Same, "fmi2SetReal", &["value[] is NULL"]),
        (Instantiated, |i| unsafe { (i.fmu.f.fmi2SetInteger)(i.c, null(), 3, &1) }, Error, Same, "fmi2SetInteger", &["vr[] is NULL although its length is 3"]),
        (Instantiated, |i| unsafe { (i.fmu.f.fmi2SetBoolean)(i.c, &vr("model.friction"), 1, null()) }, Error, Same, "fmi2SetBoolean", &["value[] is NULL"]),
        // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live
        // local, NULL or a handle the instance does not own, and the FMI layer must refuse the last
        // two (what the row tests).
        (Instantiated, |i| unsafe { (i.fmu.f.fmi2SetString)(i.c, &0, 1, null()) }, Error, Same, "fmi2SetString", &["value[] is NULL"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2SetRealInputDerivatives)(i.c, &vr("drive.torque"), 1, null(), &1.0) }, Error, Same, "fmi2SetRealInputDerivatives", &["order[] is NULL"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetRealOutputDerivatives)(i.c, &vr("mesh.force"), 1, &1, null_mut()) }, Error, Same, "fmi2GetRealOutputDerivatives", &["value[] is NULL"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2SetDebugLogging)(i.c, fmi2True, 1, null()) }, Error, Same, "fmi2SetDebugLogging", &["categories[] is NULL"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2SetDebugLogging)(i.c, fmi2True, 1, &null()) }, Error, Same, "fmi2SetDebugLogging", &["a category is NULL"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2DeSerializeFMUstate)(i.c, null(), 10, &mut null_mut()) }, Error, Same, "fmi2DeSerializeFMUstate", &["serializedState[] is NULL although its length is 10"]),
        // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live
        // local, NULL or a handle the instance does not own, and the FMI layer must refuse the last
        // two (what the row tests).
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2DeSerializeFMUstate)(i.c, [0 as fmi2Byte; 4].as_ptr(), 4, null_mut()) }, Error, Same, "fmi2DeSerializeFMUstate", &["FMUstate is NULL"]),
        // FMU states that are NULL, not this instance's, freed, or too big for the buffer.
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetFMUstate)(i.c, null_mut()) }, Error, Same, "fmi2GetFMUstate", &["FMUstate is NULL"]),
        (StepComplete, |i| i.get_state(&mut state_of_other_instance(i)), Error, Same, "fmi2GetFMUstate", &["is not an FMU state of this instance"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2SetFMUstate)(i.c, null_mut()) }, Error, Same, "fmi2SetFMUstate", &["not an FMU state of this instance"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2SetFMUstate)(i.c, state_of_other_instance(i)) }, Error, Same, "fmi2SetFMUstate", &["not an FMU state of this instance"]),
        (StepComplete, freed_state_is_refused, Error, Same, "fmi2SetFMUstate", &["(NULL, foreign or freed)"]),
        // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live
        // local, NULL or a handle the instance does not own, and the FMI layer must refuse the last
        // two (what the row tests).
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2FreeFMUstate)(i.c, &mut (8usize as fmi2FMUstate)) }, Error, Same, "fmi2FreeFMUstate", &["not an FMU state of this instance"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2FreeFMUstate)(i.c, &mut state_of_other_instance(i)) }, Error, Same, "fmi2FreeFMUstate", &["not an FMU state of this instance"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2SerializedFMUstateSize)(i.c, null_mut(), null_mut()) }, Error, Same, "fmi2SerializedFMUstateSize", &["size is NULL"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2SerializedFMUstateSize)(i.c, null_mut(), &mut 0) }, Error, Same, "fmi2SerializedFMUstateSize", &["(NULL, foreign or freed)"]),
        (StepComplete, buffer_too_small, Error, Same, "fmi2SerializeFMUstate", &["is smaller than the serialized state"]),
        (StepComplete, null_buffer, Error, Same, "fmi2SerializeFMUstate", &["serializedState[] is NULL"]),
        // Status requests: unknown kinds are errors, unavailable ones discards.
        // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live
        // local, NULL or a handle the instance does not own, and the FMI layer must refuse the last
        // two (what the row tests).
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetStatus)(i.c, fmi2DoStepStatus, &mut 0) }, Discard, Same, "fmi2GetStatus", &["status kind 0 is not available"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetStatus)(i.c, fmi2DoStepStatus, null_mut()) }, Error, Same, "fmi2GetStatus", &["value is NULL"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetRealStatus)(i.c, fmi2DoStepStatus, &mut 0.0) }, Discard, Same, "fmi2GetRealStatus", &["not available"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetRealStatus)(i.c, 17, &mut 0.0) }, Error, Same, "fmi2GetRealStatus", &["invalid fmi2StatusKind 17"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetRealStatus)(i.c, -1, &mut 0.0) }, Error, Same, "fmi2GetRealStatus", &["invalid fmi2StatusKind -1"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetIntegerStatus)(i.c, fmi2DoStepStatus, &mut 0) }, Discard, Same, "fmi2GetIntegerStatus", &["not available"]),
        // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live
        // local, NULL or a handle the instance does not own, and the FMI layer must refuse the last
        // two (what the row tests).
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetBooleanStatus)(i.c, fmi2LastSuccessfulTime, &mut 0) }, Discard, Same, "fmi2GetBooleanStatus", &["not available"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetBooleanStatus)(i.c, fmi2Terminated, null_mut()) }, Error, Same, "fmi2GetBooleanStatus", &["value is NULL"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetStringStatus)(i.c, fmi2PendingStatus, &mut null()) }, Discard, Same, "fmi2GetStringStatus", &["not available"]),
        // Derivatives: directional derivatives of outputs only (vr 0 is a parameter), inputs not
        // interpolated, outputs of order 0 only.
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetDirectionalDerivative)(i.c, &0, 1, &0, 1, &1.0, &mut 0.0) }, Error, Same, "fmi2GetDirectionalDerivative", &["pinion.teeth", "is not an unknown of the partial derivatives"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2SetRealInputDerivatives)(i.c, &vr("drive.torque"), 1, &1, &1.0) }, Error, Same, "fmi2SetRealInputDerivatives", &["canInterpolateInputs"]),
        // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live
        // local, NULL or a handle the instance does not own, and the FMI layer must refuse the last
        // two (what the row tests).
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2SetRealInputDerivatives)(i.c, &vr("mesh.force"), 1, &1, &1.0) }, Error, Same, "fmi2SetRealInputDerivatives", &["mesh.force (vr"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetRealOutputDerivatives)(i.c, &vr("mesh.force"), 1, &0, &mut 0.0) }, Error, Same, "fmi2GetRealOutputDerivatives", &["order = 0 for mesh.force: must be at least 1"]),
        (StepComplete, |i| unsafe { (i.fmu.f.fmi2GetRealOutputDerivatives)(i.c, &vr("mesh.force"), 1, &1, &mut 0.0) }, Error, Same, "fmi2GetRealOutputDerivatives", &["maxOutputDerivativeOrder"]),
        // Bad values: each names the variable, the value and the allowed range.
        (Instantiated, |i| i.set_real("mesh.backlash0", -1.0), Error, Same, "fmi2SetReal", &["mesh.backlash0 = -1: out of range, allowed [0, 0.01]"]),
        (Instantiated, |i| i.set_real("pinion.Ra", f64::NAN), Error, Same, "fmi2SetReal", &["pinion.Ra = NaN: must be finite, allowed [0.00000001, 0.00005] m"]),
        (Instantiated, |i| i.set_real("pinion.Ra", f64::INFINITY), Error, Same, "fmi2SetReal", &["pinion.Ra = inf: must be finite"]),
        (Instantiated, |i| i.set_real("gear.Ra", f64::NEG_INFINITY), Error, Same, "fmi2SetReal", &["gear.Ra = -inf: must be finite"]),
        (Instantiated, |i| i.set_real("pinion.Ra", 0.0), Error, Same, "fmi2SetReal", &["pinion.Ra = 0: out of range, allowed [0.00000001, 0.00005] m"]),
        (Initialization, |i| i.set_real("gear.Ra", -1e-6), Error, Same, "fmi2SetReal", &["gear.Ra = -0.000001: out of range"]),
        (Instantiated, |i| i.set_real("pinion.fractal_dimension", 2.5), Error, Same, "fmi2SetReal", &["pinion.fractal_dimension = 2.5: out of range, allowed (1, 2)"]),
        (Instantiated, |i| i.set_real("gear.fractal_dimension", 1.0), Error, Same, "fmi2SetReal", &["gear.fractal_dimension = 1: out of range, allowed (1, 2)"]),
        (Instantiated, |i| i.set_real("gear.fractal_dimension", 2.0), Error, Same, "fmi2SetReal", &["allowed (1, 2)"]),
        (Instantiated, |i| i.set_real("pinion.fractal_roughness", f64::NAN), Error, Same, "fmi2SetReal", &["pinion.fractal_roughness = NaN"]),
        (Instantiated, |i| i.set_integer("pinion.teeth", 3), Error, Same, "fmi2SetInteger", &["pinion.teeth = 3: out of range, allowed [5, 500]"]),
        (Instantiated, |i| i.set_integer("gear.teeth", -40), Error, Same, "fmi2SetInteger", &["gear.teeth = -40: out of range"]),
        (Initialization, |i| i.set_integer("gear.teeth", 501), Error, Same, "fmi2SetInteger", &["gear.teeth = 501"]),
        (Instantiated, |i| i.set_real("pinion.support_stiffness_x", -1.0), Error, Same, "fmi2SetReal", &["pinion.support_stiffness_x = -1: out of range, allowed [0, 10000000000000]"]),
        (Instantiated, |i| i.set_real("gear.support_stiffness_z", -5e8), Error, Same, "fmi2SetReal", &["gear.support_stiffness_z = -500000000"]),
        (Instantiated, |i| i.set_real("pinion.support_damping_y", -3e3), Error, Same, "fmi2SetReal", &["pinion.support_damping_y = -3000: out of range, allowed [0, 1000000000]"]),
        (Instantiated, |i| i.set_real("mesh.damping_ratio", -0.1), Error, Same, "fmi2SetReal", &["mesh.damping_ratio = -0.1: out of range, allowed [0, 1]"]),
        (Instantiated, |i| i.set_real("mesh.k_mean", -6e8), Error, Same, "fmi2SetReal", &["mesh.k_mean = -600000000"]),
        (Instantiated, |i| i.set_real("pinion.mass", -1.0), Error, Same, "fmi2SetReal", &["pinion.mass = -1: out of range"]),
        (Instantiated, |i| i.set_real("pinion.poisson_ratio", 0.5), Error, Same, "fmi2SetReal", &["pinion.poisson_ratio = 0.5: out of range, allowed (0, 0.5)"]),
        (Instantiated, |i| i.set_real("solver.rel_tol", 0.0), Error, Same, "fmi2SetReal", &["solver.rel_tol = 0: out of range, allowed (0, 1)"]),
        (Instantiated, |i| i.set_real("solver.rel_tol", -1e-7), Error, Same, "fmi2SetReal", &["solver.rel_tol = -0.0000001"]),
        (Instantiated, |i| i.set_real("solver.rel_tol", f64::NAN), Error, Same, "fmi2SetReal", &["solver.rel_tol = NaN: must be finite"]),
        (Instantiated, |i| i.set_real("solver.abs_tol", 0.0), Error, Same, "fmi2SetReal", &["solver.abs_tol = 0: out of range, allowed (0, 1]"]),
        (Instantiated, |i| i.set_real("solver.max_step", 0.0), Error, Same, "fmi2SetReal", &["solver.max_step = 0"]),
        (Instantiated, |i| i.set_real("solver.fixed_step", -1e-6), Error, Same, "fmi2SetReal", &["solver.fixed_step = -0.000001"]),
        (Instantiated, |i| i.set_integer("mesh.stiffness_model", 3), Error, Same, "fmi2SetInteger", &["mesh.stiffness_model = 3: out of range, allowed [1, 2]"]),
        (Instantiated, |i| i.set_integer("solver.method", 0), Error, Same, "fmi2SetInteger", &["solver.method = 0"]),
        (Instantiated, |i| i.set_real("operating.speed", -1.0), Error, Same, "fmi2SetReal", &["operating.speed = -1: out of range, allowed [0, 20000]"]),
        (Instantiated, |i| i.set_real("lubricant.viscosity", 0.0), Error, Same, "fmi2SetReal", &["lubricant.viscosity = 0"]),
        (StepComplete, |i| i.set_real("drive.torque", f64::NAN), Error, Same, "fmi2SetReal", &["drive.torque = NaN: must be finite, allowed [-10000000, 10000000]"]),
        (StepComplete, |i| i.set_real("drive.torque", f64::INFINITY), Error, Same, "fmi2SetReal", &["drive.torque = inf: must be finite"]),
        (StepComplete, |i| i.set_real("load.torque", f64::NEG_INFINITY), Error, Same, "fmi2SetReal", &["load.torque = -inf"]),
        (StepComplete, |i| i.set_real("drive.torque", 1e8), Error, Same, "fmi2SetReal", &["drive.torque = 100000000: out of range"]),
        // fmi2SetupExperiment's tolerance becomes solver.rel_tol; its times must make sense.
        // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live
        // local, NULL or a handle the instance does not own, and the FMI layer must refuse the last
        // two (what the row tests).
        (Instantiated, |i| unsafe { (i.fmu.f.fmi2SetupExperiment)(i.c, fmi2True, 0.0, 0.0, 0, 0.0) }, Error, Same, "fmi2SetupExperiment", &["tolerance = 0: out of range, allowed (0, inf)"]),
        (Instantiated, |i| unsafe { (i.fmu.f.fmi2SetupExperiment)(i.c, fmi2True, f64::NAN, 0.0, 0, 0.0) }, Error, Same, "fmi2SetupExperiment", &["tolerance = NaN"]),
        (Instantiated, |i| unsafe { (i.fmu.f.fmi2SetupExperiment)(i.c, fmi2True, 1.5, 0.0, 0, 0.0) }, Error, Same, "fmi2SetupExperiment", &["solver.rel_tol = 1.5: out of range, allowed (0, 1)"]),
        (Instantiated, |i| unsafe { (i.fmu.f.fmi2SetupExperiment)(i.c, 0, 0.0, f64::NAN, 0, 0.0) }, Error, Same, "fmi2SetupExperiment", &["startTime = NaN must be finite"]),
        (Instantiated, |i| unsafe { (i.fmu.f.fmi2SetupExperiment)(i.c, 0, 0.0, 0.0, fmi2True, f64::INFINITY) }, Error, Same, "fmi2SetupExperiment", &["stopTime = inf must be finite"]),
        // A set that passes each range but gives no model: refused at fmi2ExitInitializationMode
        // (also a_parameter_set_refused_at_exit_initialization_can_be_fixed_in_place below).
        (Initialization, |i| { i.set_integer("mesh.stiffness_model", 1); i.set_integer("pinion.teeth", 12); i.exit() }, Error, Rollback, "fmi2ExitInitializationMode", &["undercuts pinion.teeth = 12; allowed x ≥ x_min"]),
        // fmi2DoStep's arguments.
        (StepComplete, |i| i.do_step(T, 0.0), Error, Same, "fmi2DoStep", &["communicationStepSize = 0 must be positive and finite"]),
        (StepComplete, |i| i.do_step(T, -0.0), Error, Same, "fmi2DoStep", &["communicationStepSize = -0 must be positive"]),
        (StepComplete, |i| i.do_step(T, -H), Error, Same, "fmi2DoStep", &["communicationStepSize = -0.00001", "must be positive"]),
        (StepComplete, |i| i.do_step(T, f64::NAN), Error, Same, "fmi2DoStep", &["communicationStepSize = NaN", "must be positive and finite"]),
        (StepComplete, |i| i.do_step(T, f64::INFINITY), Error, Same, "fmi2DoStep", &["communicationStepSize = inf"]),
        (StepComplete, |i| i.do_step(f64::NAN, H), Error, Same, "fmi2DoStep", &["currentCommunicationPoint = NaN must be finite"]),
        (StepComplete, |i| i.do_step(f64::NEG_INFINITY, H), Error, Same, "fmi2DoStep", &["currentCommunicationPoint = -inf"]),
        (StepComplete, |i| i.do_step(T + 1e-3, H), Error, Same, "fmi2DoStep", &["currentCommunicationPoint = 0.00102 s differs from the FMU's time 0.00002 s"]),
        (StepComplete, |i| i.do_step(0.0, H), Error, Same, "fmi2DoStep", &["currentCommunicationPoint = 0 s differs"]),
        (Instantiated, |i| { i.initialize(Some(1e-4)); i.do_step(0.0, 1.0) }, Error, Rollback, "fmi2DoStep", &["ends after stopTime = 0.0001 s"]),
        // Steps that need more than the per-call budget: a shorter step would do.
        (StepComplete, |i| i.do_step(T, 1e6), StepDiscard { terminated: false }, Rollback, "fmi2DoStep", &["too many solver steps for one call, stopped at t = 0.00002 s; fmi2Terminated stays false"]),
        (StepComplete, |i| i.do_step(T, f64::MAX), StepDiscard { terminated: false }, Rollback, "fmi2DoStep", &["too many solver steps"]),
        (StepComplete, |i| i.do_step(T, 1e6), StepDiscard { terminated: false }, Rollback, "fmi2DoStep", &["the work budget of one fmi2DoStep (", "roll back with fmi2SetFMUstate"]),
        // Numerical failures: final, fmi2Terminated becomes true.
        (StepComplete, |i| i.set_real("drive.torque", 1e7).max(i.do_step(T, 1e-2)), StepDiscard { terminated: true }, Rollback, "fmi2DoStep", &["state diverged after t = "]),
        (Instantiated, |i| { i.set_integer("solver.method", 2); i.set_real("solver.fixed_step", 1e-3); i.initialize(None); i.do_step(0.0, 1.0) }, StepDiscard { terminated: true }, Rollback, "fmi2DoStep", &["non-finite state or derivative"]),
        // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live
        // local, NULL or a handle the instance does not own, and the FMI layer must refuse the last
        // two (what the row tests).
        (Instantiated, |i| { let s = unsafe { (i.fmu.f.fmi2SetupExperiment)(i.c, 0, 0.0, 1e10, 0, 0.0) }; s.max(i.enter()).max(i.exit()).max(i.do_step(1e10, 1e-3)) }, StepDiscard { terminated: true }, Rollback, "fmi2DoStep", &["step size underflow at t = 10000000000 s"]),
    ]
}

fn category(e: Expect) -> (fmi2Status, &'static str) {
    match e {
        Expect::Error => (ERROR, "logStatusError"),
        _ => (DISCARD, "logStatusDiscard"),
    }
}

#[test]
fn every_row_is_refused_with_the_standards_status_a_logged_reason_and_the_instance_works_on() {
    let fmu = Fmu::load();
    let rows = rows();
    for (k, &(from, call, expect, after, function, parts)) in rows.iter().enumerate() {
        // Quiet instances: errors and discards must be reported without loggingOn.
        let inst = match from.exchange() {
            true => fmu.exchange_instance("row"),
            false => fmu.instance("row", false),
        };
        let saved = reach(&inst, from);
        let before = inst.log.messages().len();
        let (status, cat) = category(expect);
        let what = format!("row {k}: {function} from {from:?}");
        assert_eq!(call(&inst), status, "{what}: {:?}", inst.log.messages());
        let log = &inst.log.messages()[before..];
        let prefix = format!("{function}: ");
        assert!(
            log.iter().any(|m| m.status == status
                && m.category == cat
                && m.instance == "row"
                && m.text.starts_with(&prefix)
                && parts.iter().all(|p| m.text.contains(p))),
            "{what}: expected [{cat}] \"{prefix}...{parts:?}...\", got {log:?}"
        );
        if let Expect::StepDiscard { terminated } = expect {
            let (mut flag, mut last) = (fmi2False, f64::NAN);
            // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live
            // local, NULL or a handle the instance does not own, and the FMI layer must refuse the
            // last two (what the row tests).
            unsafe {
                assert_eq!(
                    (fmu.f.fmi2GetBooleanStatus)(inst.c, fmi2Terminated, &mut flag),
                    OK
                );
                assert_eq!(
                    (fmu.f.fmi2GetRealStatus)(inst.c, fmi2LastSuccessfulTime, &mut last),
                    OK
                );
            }
            assert_eq!(flag, terminated as fmi2Boolean, "{what}: fmi2Terminated");
            let (s, out) = inst.get_reals(&[vr("mesh.force"), vr("mesh.dte")]);
            assert_eq!(s, OK, "{what}: outputs in stepFailed");
            assert!(
                last.is_finite() && out.iter().all(|v| v.is_finite()),
                "{what}: {last} {out:?}"
            );
        }
        if after == After::Rollback {
            assert_eq!(
                inst.set_state(saved),
                OK,
                "{what}: rollback {:?}",
                inst.log.messages()
            );
        }
        works_on(&inst, from);
    }
    println!("rows tried: {}", rows.len());
}

#[test]
fn null_instance_is_an_error_for_every_function() {
    let fmu = Fmu::load();
    let f = &fmu.f;
    let c = null_mut();
    let mut state: fmi2FMUstate = null_mut();
    let (mut x, mut n, mut b, mut st, mut size) = (0.0, 0, 0, 0, 0usize);
    let mut s: fmi2String = null();
    // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live local,
    // NULL or a handle the instance does not own, and the FMI layer must refuse the last two (what
    // the row tests).
    unsafe {
        let statuses = [
            (f.fmi2SetDebugLogging)(c, fmi2True, 0, null()),
            (f.fmi2SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0),
            (f.fmi2EnterInitializationMode)(c),
            (f.fmi2ExitInitializationMode)(c),
            (f.fmi2Terminate)(c),
            (f.fmi2Reset)(c),
            (f.fmi2GetReal)(c, &0, 1, &mut x),
            (f.fmi2GetInteger)(c, &0, 1, &mut n),
            (f.fmi2GetBoolean)(c, &0, 1, &mut b),
            (f.fmi2GetString)(c, &0, 1, &mut s),
            (f.fmi2SetReal)(c, &0, 1, &x),
            (f.fmi2SetInteger)(c, &0, 1, &n),
            (f.fmi2SetBoolean)(c, &0, 1, &b),
            (f.fmi2SetString)(c, &0, 1, &s),
            (f.fmi2GetFMUstate)(c, &mut state),
            (f.fmi2SetFMUstate)(c, state),
            (f.fmi2FreeFMUstate)(c, &mut state),
            (f.fmi2SerializedFMUstateSize)(c, state, &mut size),
            (f.fmi2SerializeFMUstate)(c, state, null_mut(), 0),
            (f.fmi2DeSerializeFMUstate)(c, null(), 0, &mut state),
            (f.fmi2GetDirectionalDerivative)(c, null(), 0, null(), 0, null(), null_mut()),
            (f.fmi2SetRealInputDerivatives)(c, null(), 0, null(), null()),
            (f.fmi2GetRealOutputDerivatives)(c, null(), 0, null(), null_mut()),
            (f.fmi2DoStep)(c, 0.0, 1e-5, 1),
            (f.fmi2CancelStep)(c),
            (f.fmi2GetStatus)(c, fmi2DoStepStatus, &mut st),
            (f.fmi2GetRealStatus)(c, fmi2LastSuccessfulTime, &mut x),
            (f.fmi2GetIntegerStatus)(c, fmi2DoStepStatus, &mut n),
            (f.fmi2GetBooleanStatus)(c, fmi2Terminated, &mut b),
            (f.fmi2GetStringStatus)(c, fmi2PendingStatus, &mut s),
            (f.fmi2EnterEventMode)(c),
            (f.fmi2NewDiscreteStates)(c, &mut fmi2EventInfo::default()),
            (f.fmi2EnterContinuousTimeMode)(c),
            (f.fmi2CompletedIntegratorStep)(c, fmi2True, &mut b, &mut b),
            (f.fmi2SetTime)(c, 0.0),
            (f.fmi2SetContinuousStates)(c, &x, 1),
            (f.fmi2GetDerivatives)(c, &mut x, 1),
            (f.fmi2GetEventIndicators)(c, &mut x, 1),
            (f.fmi2GetContinuousStates)(c, &mut x, 1),
            (f.fmi2GetNominalsOfContinuousStates)(c, &mut x, 1),
        ];
        assert_eq!(
            statuses.len(),
            40,
            "every function taking an instance but FreeInstance"
        );
        assert!(statuses.iter().all(|&s| s == ERROR), "{statuses:?}");
        (f.fmi2FreeInstance)(c);
    }
}

/// Handles that are no live instance are refused without a read of their memory (the registry
/// of live instances is consulted first): zeroed memory, a buffer carrying what used to be an
/// instance's header (the FMI 2.0 magic and the model tag), a freed instance (also after the next
/// instance may have got its memory: that instance is left alone), an instance freed twice.
#[test]
fn handles_that_are_no_live_instance_are_refused_without_a_read() {
    use beveloid_fmi::fmi::FmuModel;
    let fmu = Fmu::load();
    let tag = beveloid::simulation::fmu::GearFmu::tag();
    let mut zeroed = [0u64; 64];
    let mut forged = [0u64; 64];
    forged[0] = 0x464d_4932_494e_5354; // "FMI2INST"
    forged[1] = tag;
    let freed = fmu.instance("freed", false);
    let stale = freed.c;
    // SAFETY: a live instance, freed once here (Inst's Drop is skipped below).
    unsafe { (fmu.f.fmi2FreeInstance)(stale) };
    std::mem::forget(freed);
    let next = fmu.instance("next", false);
    cheap(&next);
    next.initialize(None);
    for (what, c) in [
        ("zeroed memory", zeroed.as_mut_ptr() as fmi2Component),
        ("a forged header", forged.as_mut_ptr() as fmi2Component),
        ("a freed instance", stale),
    ] {
        // SAFETY: handles the FMU must refuse without reading through them; argument pointers
        // are live locals.
        unsafe {
            assert_eq!((fmu.f.fmi2DoStep)(c, 0.0, H, fmi2True), ERROR, "{what}");
            assert_eq!((fmu.f.fmi2GetReal)(c, &0, 1, &mut 0.0), ERROR, "{what}");
            assert_eq!((fmu.f.fmi2Reset)(c), ERROR, "{what}");
            let mut state = null_mut();
            assert_eq!((fmu.f.fmi2GetFMUstate)(c, &mut state), ERROR, "{what}");
            assert!(state.is_null(), "{what}");
            assert_eq!((fmu.f.fmi2Terminate)(c), ERROR, "{what}");
            (fmu.f.fmi2FreeInstance)(c);
        }
    }
    assert!(zeroed.iter().all(|&w| w == 0), "nothing written");
    assert_eq!(
        &forged[..2],
        &[0x464d_4932_494e_5354, tag],
        "nothing written"
    );
    assert!(forged[2..].iter().all(|&w| w == 0), "nothing written");
    // The next instance was not driven by the stale handle: it is in stepComplete at 0.
    assert!(next.log.messages().iter().all(|m| m.status == OK));
    assert_eq!(next.do_step(0.0, H), OK, "{:?}", next.log.messages());
}

#[test]
fn instantiate_refuses_wrong_arguments_with_a_message() {
    let fmu = Fmu::load();
    let cases = [
        (
            "a",
            fmi2CoSimulation,
            "{00000000-0000-0000-0000-000000000000}".to_string(),
            "does not match",
        ),
        (
            "a",
            2,
            guid(),
            "is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)",
        ),
        ("a", -1, guid(), "is neither"),
        ("", fmi2CoSimulation, guid(), "instanceName"),
    ];
    for (name, ty, g, reason) in cases {
        match fmu.try_instance(name, ty, &g, false) {
            Ok(_) => panic!("instantiated with {name:?} {ty} {g}"),
            Err(log) => assert!(
                log.iter()
                    .any(|m| m.text.starts_with("fmi2Instantiate: ") && m.text.contains(reason)),
                "{log:?}"
            ),
        }
    }
    // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live local,
    // NULL or a handle the instance does not own, and the FMI layer must refuse the last two (what
    // the row tests).
    let c = unsafe {
        (fmu.f.fmi2Instantiate)(
            c"a".as_ptr(),
            fmi2CoSimulation,
            null(),
            null(),
            null(),
            0,
            0,
        )
    };
    assert!(c.is_null(), "no callbacks");
}

#[test]
fn instantiate_without_logger_or_with_null_strings() {
    let fmu = Fmu::load();
    let guid = std::ffi::CString::new(guid()).unwrap();
    let quiet = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live local,
    // NULL or a handle the instance does not own, and the FMI layer must refuse the last two (what
    // the row tests).
    unsafe {
        let null_name = (fmu.f.fmi2Instantiate)(
            null(),
            fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            &quiet,
            0,
            1,
        );
        assert!(null_name.is_null());
        let null_guid = (fmu.f.fmi2Instantiate)(
            c"a".as_ptr(),
            fmi2CoSimulation,
            null(),
            null(),
            &quiet,
            0,
            1,
        );
        assert!(null_guid.is_null());
        let c = (fmu.f.fmi2Instantiate)(
            c"a".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            &quiet,
            0,
            1,
        );
        assert!(!c.is_null(), "a NULL logger is allowed");
        assert_eq!(
            (fmu.f.fmi2DoStep)(c, 0.0, H, fmi2True),
            ERROR,
            "refused, logged nowhere"
        );
        (fmu.f.fmi2FreeInstance)(c);
    }
}

#[test]
fn a_parameter_set_refused_at_exit_initialization_can_be_fixed_in_place() {
    let fmu = Fmu::load();
    let a = fmu.instance("a", false);
    assert_eq!(a.setup(None), OK);
    assert_eq!(a.enter(), OK);
    // Each harmonic is in range, their sum is not (checked for the harmonic stiffness model).
    assert_eq!(a.set_integer("mesh.stiffness_model", 2), OK);
    for (name, v) in [("mesh.k_amp1", 0.6), ("mesh.k_amp2", 0.5)] {
        assert_eq!(a.set_real(name, v), OK);
    }
    assert_eq!(a.exit(), ERROR);
    assert!(a.log.messages().iter().any(|m| m.status == ERROR
        && m.category == "logStatusError"
        && m.text
            .starts_with("fmi2ExitInitializationMode: the parameters do not give a valid model")
        && m.text.contains("k_amp")
        && m.text.contains("the sum of |k_j| must stay below 1")));
    assert_eq!(
        a.get_reals(&[vr("mesh.force")]).0,
        ERROR,
        "no outputs from invalid parameters"
    );
    assert_eq!(a.set_real("mesh.k_amp1", 0.2), OK);
    assert_eq!(a.exit(), OK, "{:?}", a.log.messages());
    assert_eq!(a.do_step(0.0, 1e-5), OK);
}

#[test]
fn a_refused_multi_value_set_changes_nothing() {
    let fmu = Fmu::load();
    let a = fmu.instance("a", false);
    let vrs = [vr("mesh.backlash0"), vr("mesh.damping_ratio")];
    // SAFETY: the instance is a live instance of the loaded FMU; each pointer argument is a live local,
    // NULL or a handle the instance does not own, and the FMI layer must refuse the last two (what
    // the row tests).
    let s = unsafe { (fmu.f.fmi2SetReal)(a.c, vrs.as_ptr(), 2, [1e-5, 7.0].as_ptr()) };
    assert_eq!(s, ERROR);
    assert!(a.logged(&["fmi2SetReal: mesh.damping_ratio = 7: out of range, allowed [0, 1]"]));
    assert_eq!((a.setup(None), a.enter()), (OK, OK));
    assert_eq!(a.get_real("mesh.backlash0"), 50e-6);
}

#[test]
fn outputs_are_available_in_initialization_mode_and_follow_inputs() {
    let fmu = Fmu::load();
    let a = fmu.instance("a", false);
    assert_eq!((a.setup(None), a.enter()), (OK, OK));
    let f800 = a.get_real("mesh.force");
    assert_eq!(a.set_real("drive.torque", 400.0), OK);
    let f400 = a.get_real("mesh.force");
    assert!(
        f800 > 0.0 && (f400 / f800 - 0.5).abs() < 0.05,
        "{f800} {f400}"
    );
    assert_eq!(a.exit(), OK);
    assert_eq!(a.get_real("mesh.force"), f400);
}

/// The Model Exchange getters in every state of the Model Exchange state machine, from FMI
/// 2.0.4's table of allowed calls (section 3.2.3), written from the standard, not from
/// `crates/fmi/src/fmi/mode.rs`: fmi2GetDerivatives, fmi2GetEventIndicators, fmi2GetContinuousStates and
/// fmi2GetNominalsOfContinuousStates are allowed in initializationMode, eventMode,
/// continuousTimeMode and terminated, and not in instantiated (fmi2GetNominalsOfContinuousStates
/// moved from instantiated to initializationMode in 2.0.3). The derivatives an importer reads in
/// initializationMode are those it reads in eventMode right after, bit for bit.
#[test]
fn model_exchange_getters_are_allowed_exactly_where_fmi_2_0_4_allows_them() {
    #[derive(Debug, Clone, Copy, PartialEq)]
    enum S {
        Instantiated,
        Initialization,
        Event,
        Continuous,
        Terminated,
    }
    use S::*;
    const AFTER_INSTANTIATED: &[S] = &[Initialization, Event, Continuous, Terminated];
    // SAFETY (the nominals row): a live instance and a live buffer of the length passed.
    let rows: [(&str, Call, &[S]); 5] = [
        (
            "fmi2GetDerivatives",
            |i| i.derivatives(n_states()).0,
            AFTER_INSTANTIATED,
        ),
        (
            "fmi2GetEventIndicators",
            |i| i.indicators(n_indicators()).0,
            AFTER_INSTANTIATED,
        ),
        (
            "fmi2GetContinuousStates",
            |i| i.states(n_states()).0,
            AFTER_INSTANTIATED,
        ),
        (
            "fmi2GetNominalsOfContinuousStates",
            |i| unsafe {
                (i.fmu.f.fmi2GetNominalsOfContinuousStates)(
                    i.c,
                    vec![0.0; n_states()].as_mut_ptr(),
                    n_states(),
                )
            },
            AFTER_INSTANTIATED,
        ),
        (
            "fmi2GetReal",
            |i| i.get_reals(&[vr("mesh.force")]).0,
            AFTER_INSTANTIATED,
        ),
    ];
    let fmu = Fmu::load();
    for (function, call, allowed) in rows {
        for state in [Instantiated, Initialization, Event, Continuous, Terminated] {
            let inst = fmu.exchange_instance("me-table");
            cheap(&inst);
            if state != Instantiated {
                assert_eq!((inst.setup(None), inst.enter()), (OK, OK));
            }
            if matches!(state, Event | Continuous | Terminated) {
                assert_eq!(inst.exit(), OK);
            }
            match state {
                Continuous => assert_eq!(inst.enter_continuous(), OK),
                // SAFETY: a live instance.
                Terminated => assert_eq!(unsafe { (inst.fmu.f.fmi2Terminate)(inst.c) }, OK),
                _ => {}
            }
            let status = call(&inst);
            let what = format!("{function} in {state:?}: {:?}", inst.log.messages());
            if allowed.contains(&state) {
                assert_eq!(status, OK, "{what}");
            } else {
                assert_eq!(status, ERROR, "{what}");
                assert!(
                    inst.logged(&[function, "not allowed in state instantiated"]),
                    "{what}"
                );
            }
        }
    }
    let inst = fmu.exchange_instance("consistent-initial-derivatives");
    cheap(&inst);
    assert_eq!((inst.setup(None), inst.enter()), (OK, OK));
    let (s, in_initialization) = inst.derivatives(n_states());
    assert_eq!(s, OK);
    assert!(in_initialization.iter().all(|v| v.is_finite()));
    assert_eq!(inst.exit(), OK);
    assert!(same_bits(
        &inst.derivatives(n_states()).1,
        &in_initialization
    ));
}
