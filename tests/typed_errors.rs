//! The models' errors are typed: a refused parameter, snapshot or FMU state gives the variant
//! that carries what was refused (the parameter's name, value and range; the part of the bytes
//! that is wrong), and its message is the one the FMI layer logs.

use beveloid::drivetrain::motor::{MotorFmu, MotorFmuParams};
use beveloid::drivetrain::DrivetrainFmuError;
use beveloid::framing::FrameError;
use beveloid::mesh::MeshError;
use beveloid::params::{ranges, Params, SolverMethod};
use beveloid::simulation::fmu::{GearFmu, GearFmuError};
use beveloid::simulation::{PayloadError, SimError, SnapshotError};
use beveloid::variables::{Rejection, Unit};
use beveloid_fmi::fmi::mode::Mode;
use beveloid_fmi::fmi::plain_state::PlainStateError;
use beveloid_fmi::fmi::session::Session;
use beveloid_fmi::fmi::state::{FmuState, Inconsistency, StateError};
use beveloid_fmi::fmi::FmuModel;

#[test]
fn a_parameter_out_of_its_range_names_the_parameter_value_and_range() {
    let mut p = Params::default();
    p.pinion.teeth = 3;
    let e = GearFmu::exit_initialization(p, 0.0, None).err().unwrap();
    let GearFmuError::Simulation(SimError::Invalid(v)) = &e else {
        panic!("not a refused value: {e:?}");
    };
    assert_eq!((v.name.as_str(), v.value), ("pinion.teeth", 3.0));
    assert_eq!(
        v.reason,
        Rejection::OutOfRange {
            bounds: ranges::TEETH.bounds(),
            unit: Unit::One
        }
    );
    assert_eq!(
        e.to_string(),
        "pinion.teeth = 3: out of range, allowed [5, 500]"
    );
}

#[test]
fn a_tolerance_the_solver_refuses_is_the_value_error_of_solver_rel_tol() {
    let mut p = Params::default();
    let e = GearFmu::apply_tolerance(&mut p, 2.0, &|_| false).unwrap_err();
    let GearFmuError::Value(v) = &e else {
        panic!("not a refused value: {e:?}");
    };
    assert_eq!((v.name.as_str(), v.value), ("solver.rel_tol", 2.0));
    assert_eq!(
        e.to_string(),
        "solver.rel_tol = 2: out of range, allowed (0, 1)"
    );
    assert_eq!(p, Params::default(), "a refused tolerance changes nothing");
}

#[test]
fn a_pair_that_does_not_mesh_is_the_geometry_error_of_the_mesh() {
    let mut p = Params::default();
    p.pinion.profile_shift = -1.0;
    let e = GearFmu::exit_initialization(p, 0.0, None).err().unwrap();
    assert!(
        matches!(
            e,
            GearFmuError::Simulation(SimError::Mesh(MeshError::Geometry(_)))
        ),
        "{e:?}"
    );
    assert!(e.to_string().contains("pinion.profile_shift"), "{e}");
}

#[test]
fn a_combination_the_model_refuses_is_a_combination_rejection() {
    let mut p = Params::default();
    p.operating.speed = 0.0;
    let e = GearFmu::exit_initialization(p, 0.0, None).err().unwrap();
    let GearFmuError::Simulation(SimError::Invalid(v)) = &e else {
        panic!("not a refused value: {e:?}");
    };
    assert_eq!((v.name.as_str(), v.value), ("operating.speed", 0.0));
    let Rejection::Combination(why) = &v.reason else {
        panic!("not a combination: {v:?}");
    };
    assert!(why.contains("model.drive_mode"), "{why}");
}

#[test]
fn snapshot_bytes_that_are_not_a_snapshot_give_the_frame_error() {
    let e = GearFmu::snapshot_from_bytes(b"not a snapshot").unwrap_err();
    assert_eq!(
        e,
        GearFmuError::Snapshot(SnapshotError::Frame(FrameError::Truncated))
    );
    let e = MotorFmu::snapshot_from_bytes(b"not a snapshot").unwrap_err();
    assert!(
        matches!(
            e,
            DrivetrainFmuError::State(PlainStateError::Frame(FrameError::Truncated))
        ),
        "{e:?}"
    );
}

#[test]
fn a_drivetrain_parameter_out_of_range_is_the_value_error() {
    let p = MotorFmuParams {
        initial_torque: f64::NAN,
        ..MotorFmuParams::default()
    };
    let e = MotorFmu::exit_initialization(p, 0.0, None).err().unwrap();
    let DrivetrainFmuError::Value(v) = &e else {
        panic!("not a refused value: {e:?}");
    };
    assert!(v.value.is_nan(), "{v:?}");
    assert!(
        matches!(
            v.reason,
            Rejection::NotFinite {
                unit: Unit::NewtonMetre,
                ..
            }
        ),
        "{v:?}"
    );
    assert!(e.to_string().contains("must be finite"), "{e}");
}

/// A snapshot that does not fit the model it is restored into names what does not fit.
#[test]
fn an_inconsistent_gear_snapshot_gives_the_payload_variant() {
    let mut p = Params::default();
    p.model.translational_dofs = false; // the cheap build
    let fmu = GearFmu::exit_initialization(p, 0.0, None).unwrap();
    let snap = fmu.snapshot();
    let mut short = snap.clone();
    short.state.pop();
    let e = GearFmu::snapshot_from_bytes(&short.to_bytes()).unwrap_err();
    assert_eq!(
        e,
        GearFmuError::Snapshot(SnapshotError::Payload(PayloadError::StateLength {
            found: 15
        }))
    );
    assert_eq!(
        e.to_string(),
        "serialized state is inconsistent: state vector has the wrong length"
    );
    // A DOPRI5 state restored as RK4 (solver.method changed in the snapshot).
    let mut other = snap;
    other.params.solver.method = SolverMethod::Rk4;
    let e = GearFmu::from_snapshot(&other).err().unwrap();
    assert_eq!(
        e,
        GearFmuError::Simulation(SimError::Snapshot(SnapshotError::Payload(
            PayloadError::MethodMismatch
        )))
    );
}

/// A saved FMU state's bytes, taken apart: each kind of damage gives its own variant.
#[test]
fn fmu_state_bytes_give_the_variant_of_what_is_wrong() {
    let state = FmuState::<GearFmu>::new(Session::default(), Params::default(), None);
    let bytes = state.to_bytes().to_vec();
    assert!(FmuState::<GearFmu>::from_bytes(&bytes).is_ok());
    let parse = |b: &[u8]| FmuState::<GearFmu>::from_bytes(b).err().unwrap();

    let e = parse(&bytes[..bytes.len() - 1]);
    assert!(
        matches!(e, StateError::BadLength { len } if len == bytes.len() - 1),
        "{e:?}"
    );
    let mut magic = bytes.clone();
    magic[0] ^= 1;
    assert!(matches!(parse(&magic), StateError::NotAState));
    let mut sum = bytes.clone();
    sum[30] ^= 1;
    let e = parse(&sum);
    assert!(matches!(e, StateError::Checksum), "{e:?}");
    assert_eq!(
        e.to_string(),
        "serialized FMU state is corrupted (checksum mismatch)"
    );
    // A state of another FMU (the motor's) is refused by its GUID.
    let motor = FmuState::<MotorFmu>::new(Session::default(), MotorFmuParams::default(), None);
    let e = parse(motor.to_bytes());
    assert!(matches!(e, StateError::OtherFmu), "{e:?}");
    // A state no instance could have saved: initialized without a model.
    let session = Session {
        mode: Mode::StepComplete,
        ..Session::default()
    };
    let orphan = FmuState::<GearFmu>::new(session, Params::default(), None);
    let e = parse(orphan.to_bytes());
    assert!(
        matches!(
            e,
            StateError::Inconsistent(Inconsistency::NoModel {
                mode: "stepComplete"
            })
        ),
        "{e:?}"
    );
    assert_eq!(
        e.to_string(),
        "serialized FMU state is inconsistent: state stepComplete without a model"
    );
}

#[test]
fn a_failed_step_carries_the_models_error_with_its_numbers() {
    use beveloid::drivetrain::motor::MAX_SUBSTEPS_PER_CALL;
    let mut p = MotorFmuParams::default();
    p.motor.time_constant = 1e-300;
    let mut fmu = MotorFmu::exit_initialization(p, 0.0, None).unwrap();
    let e = fmu.do_step(1.0).unwrap_err();
    assert!(e.retryable);
    let Some(DrivetrainFmuError::SubStepBudget { h, budget, .. }) = e.error.downcast_ref() else {
        panic!("not the sub-step budget: {e:?}");
    };
    assert_eq!((*h, *budget), (1.0, MAX_SUBSTEPS_PER_CALL));
}

/// The step function in a failed step's message is the caller's: the model's error names none
/// of its own; the FMI layer gives each standard's (`StepError::message`), and the plain
/// `Display` is FMI 2.0's.
#[test]
fn a_failed_steps_message_names_the_callers_step_function() {
    use beveloid_fmi::fmi::instance::Instance;
    use beveloid_fmi::fmi::logger::Logger;
    use beveloid_fmi::fmi::mode::Interface;
    use beveloid_fmi::fmi::status::Status;
    use beveloid_fmi::fmi::Standard;
    let mut p = MotorFmuParams::default();
    p.motor.time_constant = 1e-300;
    let e = MotorFmu::exit_initialization(p, 0.0, None)
        .unwrap()
        .do_step(1.0)
        .unwrap_err();
    let budget = "more than the work budget of one";
    assert!(
        e.to_string().contains(&format!("{budget} fmi2DoStep (")),
        "{e}"
    );
    let fmi3 = e.message("fmi3DoStep").to_string();
    assert!(fmi3.contains(&format!("{budget} fmi3DoStep (")), "{fmi3}");
    assert!(!fmi3.contains("fmi2"), "{fmi3}");
    for (standard, own, other) in [
        (Standard::Fmi2, "fmi2DoStep", "fmi3"),
        (Standard::Fmi3, "fmi3DoStep", "fmi2"),
    ] {
        let logger = Logger::new(None, std::ptr::null_mut(), "budget", false);
        let mut inst = Instance::<MotorFmu>::new("budget", logger, Interface::CoSimulation);
        inst.set_standard(standard);
        let (vr, _) = beveloid::drivetrain::motor::variables::variables()
            .iter()
            .enumerate()
            .find(|(_, v)| v.name == "motor.time_constant")
            .unwrap();
        let ty = beveloid::variables::VarType::Real;
        inst.set(ty, &[vr as u32], &[1e-300]).unwrap();
        inst.setup_experiment(None, 0.0, None).unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
        let f = inst.do_step(0.0, 1.0).unwrap_err();
        assert_eq!(f.status, Status::Discard, "{standard:?}");
        assert!(
            f.message.contains(&format!("{budget} {own} (")),
            "{standard:?}: {}",
            f.message
        );
        assert!(!f.message.contains(other), "{standard:?}: {}", f.message);
    }
}

#[test]
fn the_experiments_tolerance_is_refused_as_a_value_error() {
    use beveloid_fmi::fmi::instance::check_tolerance;
    let e = check_tolerance(0.0).unwrap_err();
    assert_eq!((e.name.as_str(), e.value), ("tolerance", 0.0));
    assert!(matches!(e.reason, Rejection::OutOfRange { .. }), "{e:?}");
    assert_eq!(
        e.to_string(),
        "tolerance = 0: out of range, allowed (0, inf)"
    );
    let e = check_tolerance(f64::NAN).unwrap_err();
    assert!(matches!(e.reason, Rejection::NotFinite { .. }), "{e:?}");
    assert_eq!(check_tolerance(1e-6), Ok(()));
}
