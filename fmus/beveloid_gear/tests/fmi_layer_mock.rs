//! The FMI layer with another model: a tiny mock driven through the generic C-ABI bodies of
//! `beveloid_fmi::fmi::abi` and `abi2` (the functions `export_fmi2!` exports). Covers what the gear model
//! cannot be made to do on purpose: a panic inside a call.

mod common;

use beveloid::variables::{Access, Bounds, Causality, Unit, VarType, Variable};
use beveloid_fmi::fmi::abi::{StateCall, Transition};
use beveloid_fmi::fmi::instance::Derivative;
use beveloid_fmi::fmi::types::*;
use beveloid_fmi::fmi::{
    abi, abi2, model_description, DefaultExperiment, FmuModel, ModelInfo, Standard,
};
use common::{logger_callback, Log, ERROR, OK};

const F2: Standard = Standard::Fmi2;
use std::sync::OnceLock;

#[derive(Clone)]
struct P {
    gain: f64,
    u: f64,
}

impl Default for P {
    fn default() -> Self {
        Self { gain: 1.0, u: 2.0 }
    }
}

#[derive(Clone)]
struct O {
    y: f64,
}

struct Mock {
    p: P,
    t: f64,
}

static INFO: ModelInfo = ModelInfo {
    model_name: "Mock",
    model_identifier: "mock",
    description: "y = gain u t",
    generation_tool: "test",
    default_experiment: DefaultExperiment {
        start_time: 0.0,
        stop_time: 1.0,
        tolerance: 1e-6,
        step_size: 0.1,
    },
    user_guide: &[],
};

/// The mock's one error: snapshot bytes that are not three numbers.
#[derive(Debug)]
struct BadSnapshot;

impl std::fmt::Display for BadSnapshot {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("bad mock snapshot")
    }
}

impl std::error::Error for BadSnapshot {}

impl FmuModel for Mock {
    type Params = P;
    type Outputs = O;
    type Snapshot = (P, f64);
    type Error = BadSnapshot;
    fn info() -> &'static ModelInfo {
        &INFO
    }
    fn variables() -> &'static [Variable<P, O>] {
        static V: OnceLock<Vec<Variable<P, O>>> = OnceLock::new();
        V.get_or_init(|| {
            let var = |name, causality, access| Variable {
                name,
                description: name,
                ty: VarType::Real,
                causality,
                unit: Unit::One,
                display_unit: None,
                access,
            };
            vec![
                var(
                    "gain",
                    Causality::Parameter,
                    Access::Param {
                        get: |p| p.gain,
                        set: |p, v| p.gain = v,
                        bounds: Bounds::closed(-10.0, 10.0),
                    },
                ),
                var(
                    "u",
                    Causality::Input,
                    Access::Param {
                        get: |p| p.u,
                        set: |p, v| p.u = v,
                        bounds: Bounds::closed(-10.0, 10.0),
                    },
                ),
                var(
                    "y",
                    Causality::Output,
                    Access::Output {
                        get: |o| o.y,
                        feedthrough: beveloid::variables::Feedthrough::NONE,
                    },
                ),
            ]
        })
    }
    fn guid() -> &'static str {
        static G: OnceLock<String> = OnceLock::new();
        G.get_or_init(model_description::guid_of::<Self>)
    }
    fn exit_initialization(p: P, t: f64, _: Option<f64>) -> Result<Self, BadSnapshot> {
        Ok(Self { p, t })
    }
    fn params(&self) -> &P {
        &self.p
    }
    fn set_inputs(&mut self, p: &P) -> Result<(), BadSnapshot> {
        self.p.u = p.u;
        Ok(())
    }
    fn outputs(&self) -> O {
        O {
            y: self.p.gain * self.p.u * self.t,
        }
    }
    fn time(&self) -> f64 {
        self.t
    }
    fn do_step(&mut self, t_end: f64) -> Result<(), beveloid_fmi::fmi::StepError> {
        assert!(self.p.u != 7.0, "u = 7 makes the mock panic");
        self.t = t_end;
        Ok(())
    }
    fn snapshot(&self) -> (P, f64) {
        (self.p.clone(), self.t)
    }
    fn restore(&mut self, s: &(P, f64)) -> Result<(), BadSnapshot> {
        (self.p, self.t) = (s.0.clone(), s.1);
        Ok(())
    }
    fn from_snapshot(s: &(P, f64)) -> Result<Self, BadSnapshot> {
        Ok(Self {
            p: s.0.clone(),
            t: s.1,
        })
    }
    fn snapshot_to_bytes(s: &(P, f64)) -> Vec<u8> {
        [s.0.gain, s.0.u, s.1]
            .iter()
            .flat_map(|v| v.to_le_bytes())
            .collect()
    }
    fn snapshot_from_bytes(b: &[u8]) -> Result<(P, f64), BadSnapshot> {
        let v: Vec<f64> = b
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
            .collect();
        match v.as_slice() {
            [gain, u, t] => Ok((P { gain: *gain, u: *u }, *t)),
            _ => Err(BadSnapshot),
        }
    }
    fn set_time(&mut self, t: f64) {
        self.t = t;
    }
    fn continuous_states(&self, _: &mut [f64]) {}
    fn set_continuous_states(&mut self, _: &[f64]) -> Result<(), BadSnapshot> {
        Ok(())
    }
    fn derivatives(&self, _: &mut [f64]) {}
}

fn instantiate(log: &Log) -> fmi2Component {
    let callbacks = fmi2CallbackFunctions {
        logger: Some(logger_callback()),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: log as *const Log as *mut _,
    };
    let guid = std::ffi::CString::new(Mock::guid()).unwrap();
    // SAFETY: the mock model's own exported functions, called with a live instance and live local
    // pointers.
    let c = unsafe {
        abi2::instantiate::<Mock>(
            c"m".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            &callbacks,
            0,
        )
    };
    assert!(!c.is_null());
    c
}

/// Sets up the experiment (from 0, no tolerance, no stop time) of `c` and takes it through
/// initialization mode, each call answered `fmi2OK`.
///
/// # Safety
///
/// `c` is a live instance of [`instantiate`] that has not been initialized.
unsafe fn initialize(c: fmi2Component) {
    // SAFETY: the mock model's own exported functions, called with the caller's live instance.
    unsafe {
        assert_eq!(
            abi::setup_experiment::<Mock>(F2, c, "fmi2SetupExperiment", false, None, 0.0, None),
            OK
        );
        assert_eq!(
            abi::transition::<Mock>(
                F2,
                c,
                "fmi2EnterInitializationMode",
                Transition::EnterInitialization
            ),
            OK
        );
        assert_eq!(
            abi::transition::<Mock>(
                F2,
                c,
                "fmi2ExitInitializationMode",
                Transition::ExitInitialization
            ),
            OK
        );
    }
}

#[test]
fn another_model_runs_through_the_same_layer() {
    let log = Log::default();
    let c = instantiate(&log);
    // SAFETY: the mock model's own exported functions, called with a live instance and live local
    // pointers.
    unsafe {
        assert_eq!(
            abi::set::<Mock, f64>(F2, c, "fmi2SetReal", VarType::Real, &0, 1, &3.0, 1, |v| v),
            OK
        );
        initialize(c);
        assert_eq!(abi2::do_step::<Mock>(c, 0.0, 0.5), OK);
        let mut y = 0.0;
        assert_eq!(
            abi::get::<Mock, f64>(F2, c, "fmi2GetReal", VarType::Real, &2, 1, &mut y, 1, |v| v),
            OK
        );
        assert_eq!(y, 3.0 * 2.0 * 0.5);
        // A model without derivatives (FmuModel's defaults): refused with the reason.
        let arrays = abi::DerivativeArrays {
            unknowns: (&2, 1),
            knowns: (&1, 1),
            seed: (&1.0, None),
            sensitivity: (&mut y, None),
        };
        assert_eq!(
            abi::partial_derivatives::<Mock>(
                F2,
                c,
                "fmi2GetDirectionalDerivative",
                Derivative::Directional,
                arrays
            ),
            ERROR
        );
        assert!(log.messages().iter().any(|m| m.text
            == "fmi2GetDirectionalDerivative: directional derivatives are not provided \
                (providesDirectionalDerivative=\"false\")"));
        abi::free_instance::<Mock>(F2, c, "fmi2FreeInstance");
    }
    let xml = model_description::model_description::<Mock>();
    assert!(
        xml.contains("modelIdentifier=\"mock\"")
            && xml.contains("<Unknown index=\"3\" dependencies=\"\"/>")
            && xml.contains("providesDirectionalDerivative=\"false\"")
            && !xml.contains("providesDirectionalDerivative=\"true\"")
            && !xml.contains("dependenciesKind")
    );
}

#[test]
fn a_panic_inside_a_call_is_an_error_and_enters_state_error() {
    let log = Log::default();
    let c = instantiate(&log);
    // SAFETY: the mock model's own exported functions, called with a live instance and live local
    // pointers.
    unsafe {
        initialize(c);
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            abi::fmu_state::<Mock>(F2, c, "fmi2GetFMUstate", StateCall::Get, &mut state),
            OK
        );
        assert_eq!(
            abi::set::<Mock, f64>(F2, c, "fmi2SetReal", VarType::Real, &1, 1, &7.0, 1, |v| v),
            OK
        );
        assert_eq!(abi2::do_step::<Mock>(c, 0.0, 0.1), ERROR);
        let m = log.messages();
        assert!(
            m.last()
                .unwrap()
                .text
                .contains("fmi2DoStep: internal error (u = 7 makes the mock panic)"),
            "{m:?}"
        );
        // In state error: no step, but get, SetFMUstate and reset are allowed.
        assert_eq!(abi2::do_step::<Mock>(c, 0.0, 0.1), ERROR);
        assert!(log
            .messages()
            .last()
            .unwrap()
            .text
            .contains("not allowed in state error"));
        let mut y = 0.0;
        assert_eq!(
            abi::get::<Mock, f64>(F2, c, "fmi2GetReal", VarType::Real, &2, 1, &mut y, 1, |v| v),
            OK
        );
        assert_eq!(
            abi::set_fmu_state::<Mock>(F2, c, "fmi2SetFMUstate", state),
            OK
        );
        assert_eq!(
            abi2::do_step::<Mock>(c, 0.0, 0.1),
            OK,
            "restored to stepComplete"
        );
        assert_eq!(
            abi::transition::<Mock>(F2, c, "fmi2Reset", Transition::Reset),
            OK
        );
        abi::free_instance::<Mock>(F2, c, "fmi2FreeInstance");
    }
}
