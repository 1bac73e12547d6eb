//! The bodies of the FMI 2.0 Model Exchange functions, generic over the model, with the same
//! checks as [`super::abi`]: live instance, state table, NULL arrays, array lengths equal to
//! the model's numbers of states and event indicators, finite values. A Model Exchange function
//! called on a Co-Simulation instance is refused.

#![allow(clippy::missing_safety_doc)]

use super::abi::{call, out, slice, slice_mut};
use super::instance::EventInfo;
use super::mode;
use super::status::Status;
use super::types::*;
use super::FmuModel;

/// `fmi2EnterEventMode`.
pub unsafe fn enter_event_mode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, "fmi2EnterEventMode", mode::EVENT_OR_CONTINUOUS, |i| {
        i.enter_event_mode()
    })
}

/// `fmi2NewDiscreteStates`.
pub unsafe fn new_discrete_states<M: FmuModel>(
    c: fmi2Component,
    info: *mut fmi2EventInfo,
) -> fmi2Status {
    call::<M>(c, "fmi2NewDiscreteStates", mode::EVENT, |i| {
        let info = out(info, "fmi2eventInfo")?;
        let e = i.new_discrete_states()?;
        *info = fmi2EventInfo {
            newDiscreteStatesNeeded: e.new_discrete_states_needed as fmi2Boolean,
            terminateSimulation: e.terminate_simulation as fmi2Boolean,
            nominalsOfContinuousStatesChanged: e.nominals_changed as fmi2Boolean,
            valuesOfContinuousStatesChanged: e.values_changed as fmi2Boolean,
            nextEventTimeDefined: e.next_event_time.is_some() as fmi2Boolean,
            nextEventTime: e.next_event_time.unwrap_or(0.0),
        };
        Ok(Status::Ok)
    })
}

/// `fmi2EnterContinuousTimeMode`.
pub unsafe fn enter_continuous_time_mode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, "fmi2EnterContinuousTimeMode", mode::EVENT, |i| {
        i.enter_continuous_time_mode()
    })
}

/// `fmi2CompletedIntegratorStep`.
pub unsafe fn completed_integrator_step<M: FmuModel>(
    c: fmi2Component,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    call::<M>(c, "fmi2CompletedIntegratorStep", mode::CONTINUOUS, |i| {
        let enter = out(enter_event_mode, "enterEventMode")?;
        let terminate = out(terminate_simulation, "terminateSimulation")?;
        let EventInfo {
            new_discrete_states_needed,
            terminate_simulation,
            ..
        } = i.completed_integrator_step()?;
        *enter = new_discrete_states_needed as fmi2Boolean;
        *terminate = terminate_simulation as fmi2Boolean;
        Ok(Status::Ok)
    })
}

/// `fmi2SetTime`.
pub unsafe fn set_time<M: FmuModel>(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    call::<M>(c, "fmi2SetTime", mode::EVENT_OR_CONTINUOUS, |i| {
        i.set_time(time)
    })
}

/// `fmi2SetContinuousStates`.
pub unsafe fn set_continuous_states<M: FmuModel>(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: size_t,
) -> fmi2Status {
    call::<M>(c, "fmi2SetContinuousStates", mode::CONTINUOUS, |i| {
        i.set_continuous_states(slice(x, nx, "x[]")?)
    })
}

/// Which array getter of Model Exchange: `fmi2GetDerivatives`, `fmi2GetEventIndicators`,
/// `fmi2GetContinuousStates` or `fmi2GetNominalsOfContinuousStates`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Vector {
    /// dx/dt.
    Derivatives,
    /// z.
    EventIndicators,
    /// x.
    States,
    /// The nominal magnitudes of x.
    Nominals,
}

/// The Model Exchange array getters.
pub unsafe fn get_vector<M: FmuModel>(
    c: fmi2Component,
    which: Vector,
    values: *mut fmi2Real,
    n: size_t,
) -> fmi2Status {
    let (function, allowed, what) = match which {
        Vector::Derivatives => ("fmi2GetDerivatives", mode::GET_DERIVATIVES, "derivatives[]"),
        Vector::EventIndicators => (
            "fmi2GetEventIndicators",
            mode::GET_STATES,
            "eventIndicators[]",
        ),
        Vector::States => ("fmi2GetContinuousStates", mode::GET_STATES, "x[]"),
        Vector::Nominals => (
            "fmi2GetNominalsOfContinuousStates",
            mode::GET_NOMINALS,
            "x_nominal[]",
        ),
    };
    call::<M>(c, function, allowed, |i| {
        let values = slice_mut(values, n, what)?;
        match which {
            Vector::Derivatives => i.derivatives(values),
            Vector::EventIndicators => i.event_indicators(values),
            Vector::States => i.continuous_states(values),
            Vector::Nominals => i.nominals(values),
        }
    })
}
