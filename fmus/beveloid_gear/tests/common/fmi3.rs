//! The FMI 3.0 importer of the tests: the library of [`super`] driven through its fmi3*
//! functions only ([`Functions3`], loaded from `fmi3_table!`).

use super::text;
#[allow(unused_imports)]
pub use super::{guid, n_indicators, n_states, vr, Args, Functions3, Instance, Loaded, Ret};
use beveloid_fmi::fmi3::types::*;
use std::ffi::{c_void, CString};

pub const OK: fmi3Status = fmi3OK;
pub const DISCARD: fmi3Status = fmi3Discard;
pub const ERROR: fmi3Status = fmi3Error;

/// The library driven through FMI 3.0.
pub type Fmu3 = Loaded<Functions3>;

impl super::Standard for Functions3 {
    type Message = Message3;
    type Keep = ();
    unsafe fn free(&self, c: *mut c_void) {
        (self.fmi3FreeInstance)(c)
    }
}

impl Fmu3 {
    /// A new Co-Simulation instance of the gear pair; panics if instantiation fails.
    pub fn instance(&self, name: &str) -> Inst3<'_> {
        self.try_instance(name, &guid(), false)
            .unwrap_or_else(|log| panic!("fmi3InstantiateCoSimulation returned NULL: {log:?}"))
    }

    /// A new Model Exchange instance of the gear pair; panics if instantiation fails.
    pub fn me_instance(&self, name: &str) -> Inst3<'_> {
        let log = Box::new(Log3::default());
        let (name_c, token_c) = (CString::new(name).unwrap(), CString::new(guid()).unwrap());
        // SAFETY: live strings; the environment is the boxed log, owned with the instance.
        let c = unsafe {
            (self.f.fmi3InstantiateModelExchange)(
                name_c.as_ptr(),
                token_c.as_ptr(),
                std::ptr::null(),
                fmi3False,
                fmi3False,
                &*log as *const Log3 as *mut c_void,
                Some(log_message),
            )
        };
        assert!(
            !c.is_null(),
            "fmi3InstantiateModelExchange: {:?}",
            log.messages()
        );
        Inst3 {
            fmu: self,
            c,
            log,
            _keep: (),
        }
    }

    /// `fmi3InstantiateCoSimulation`; on NULL, the messages it logged.
    pub fn try_instance(
        &self,
        name: &str,
        token: &str,
        event_mode_used: bool,
    ) -> Result<Inst3<'_>, Vec<Message3>> {
        let log = Box::new(Log3::default());
        let (name_c, token_c) = (CString::new(name).unwrap(), CString::new(token).unwrap());
        // SAFETY: live NUL-terminated strings; the environment is the boxed log, alive as long as
        // the instance (Inst3 owns both).
        let c = unsafe {
            (self.f.fmi3InstantiateCoSimulation)(
                name_c.as_ptr(),
                token_c.as_ptr(),
                std::ptr::null(),
                fmi3False,
                fmi3False,
                event_mode_used as fmi3Boolean,
                fmi3False,
                std::ptr::null(),
                0,
                &*log as *const Log3 as *mut c_void,
                Some(log_message),
                None,
            )
        };
        if c.is_null() {
            return Err(log.messages());
        }
        Ok(Inst3 {
            fmu: self,
            c,
            log,
            _keep: (),
        })
    }
}

/// One logged message (FMI 3.0's callback has no instance name).
#[derive(Debug, Clone, PartialEq)]
pub struct Message3 {
    pub status: fmi3Status,
    pub category: String,
    pub text: String,
}

/// The messages of one FMI 3.0 instance (its instanceEnvironment).
pub type Log3 = super::Log<Message3>;

/// The test's fmi3LogMessageCallback (not variadic, unlike FMI 2.0's).
pub unsafe extern "C" fn log_message(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    let log = &*(env as *const Log3);
    log.0.lock().unwrap().push(Message3 {
        status,
        category: text(category),
        text: text(message),
    });
}

/// An FMI 3.0 instance; freed on drop.
pub type Inst3<'a> = Instance<'a, Functions3>;

// SAFETY (for every method below): `self.c` is a live instance of the loaded library until
// `Drop`; the function pointers have the FMI 3.0 signatures; pointer arguments are live locals
// with the lengths passed.
impl Inst3<'_> {
    pub fn enter(&self, stop: Option<f64>) -> fmi3Status {
        let (defined, stop) = (stop.is_some() as fmi3Boolean, stop.unwrap_or(0.0));
        unsafe {
            (self.fmu.f.fmi3EnterInitializationMode)(self.c, fmi3False, 0.0, 0.0, defined, stop)
        }
    }
    pub fn exit(&self) -> fmi3Status {
        unsafe { (self.fmu.f.fmi3ExitInitializationMode)(self.c) }
    }
    /// Enter and exit Initialization Mode.
    pub fn initialize(&self, stop: Option<f64>) {
        assert_eq!(self.enter(stop), OK, "{:?}", self.log.messages());
        assert_eq!(self.exit(), OK, "{:?}", self.log.messages());
    }
    pub fn terminate(&self) -> fmi3Status {
        unsafe { (self.fmu.f.fmi3Terminate)(self.c) }
    }
    pub fn reset(&self) -> fmi3Status {
        unsafe { (self.fmu.f.fmi3Reset)(self.c) }
    }
    pub fn set_float64(&self, name: &str, v: f64) -> fmi3Status {
        unsafe { (self.fmu.f.fmi3SetFloat64)(self.c, &vr(name), 1, &v, 1) }
    }
    pub fn set_int32(&self, name: &str, v: i32) -> fmi3Status {
        unsafe { (self.fmu.f.fmi3SetInt32)(self.c, &vr(name), 1, &v, 1) }
    }
    pub fn set_boolean(&self, name: &str, v: bool) -> fmi3Status {
        unsafe { (self.fmu.f.fmi3SetBoolean)(self.c, &vr(name), 1, &(v as fmi3Boolean), 1) }
    }
    pub fn get_float64s(&self, vrs: &[u32]) -> (fmi3Status, Vec<f64>) {
        let mut out = vec![f64::NAN; vrs.len()];
        let n = vrs.len();
        let s =
            unsafe { (self.fmu.f.fmi3GetFloat64)(self.c, vrs.as_ptr(), n, out.as_mut_ptr(), n) };
        (s, out)
    }
    pub fn get_int32s(&self, vrs: &[u32]) -> (fmi3Status, Vec<i32>) {
        let mut out = vec![i32::MIN; vrs.len()];
        let n = vrs.len();
        let s = unsafe { (self.fmu.f.fmi3GetInt32)(self.c, vrs.as_ptr(), n, out.as_mut_ptr(), n) };
        (s, out)
    }
    /// `fmi3DoStep`: status, terminateSimulation, lastSuccessfulTime (and checks that
    /// eventHandlingNeeded and earlyReturn are false).
    pub fn step(&self, t: f64, h: f64) -> (fmi3Status, bool, f64) {
        let (mut event, mut terminate, mut early, mut last) = (9u8, 9u8, 9u8, f64::NAN);
        let s = unsafe {
            (self.fmu.f.fmi3DoStep)(
                self.c,
                t,
                h,
                fmi3False,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        if s == OK || s == DISCARD {
            assert_eq!(
                (event, early),
                (fmi3False, fmi3False),
                "eventHandlingNeeded, earlyReturn"
            );
        }
        (s, terminate != 0, last)
    }
    pub fn do_step(&self, t: f64, h: f64) -> fmi3Status {
        self.step(t, h).0
    }
    pub fn get_state(&self, state: &mut fmi3FMUState) -> fmi3Status {
        unsafe { (self.fmu.f.fmi3GetFMUState)(self.c, state) }
    }
    pub fn set_state(&self, state: fmi3FMUState) -> fmi3Status {
        unsafe { (self.fmu.f.fmi3SetFMUState)(self.c, state) }
    }
    pub fn free_state(&self, state: &mut fmi3FMUState) -> fmi3Status {
        unsafe { (self.fmu.f.fmi3FreeFMUState)(self.c, state) }
    }
    /// The serialized bytes of a state.
    pub fn serialize(&self, state: fmi3FMUState) -> Vec<u8> {
        let mut size = 0usize;
        let s = unsafe { (self.fmu.f.fmi3SerializedFMUStateSize)(self.c, state, &mut size) };
        assert_eq!(s, OK, "{:?}", self.log.messages());
        let mut buf = vec![0u8; size];
        let s =
            unsafe { (self.fmu.f.fmi3SerializeFMUState)(self.c, state, buf.as_mut_ptr(), size) };
        assert_eq!(s, OK);
        buf
    }
    /// Deserializes into a new state of this instance.
    pub fn deserialize(&self, bytes: &[u8]) -> (fmi3Status, fmi3FMUState) {
        let mut state: fmi3FMUState = std::ptr::null_mut();
        let s = unsafe {
            (self.fmu.f.fmi3DeserializeFMUState)(self.c, bytes.as_ptr(), bytes.len(), &mut state)
        };
        (s, state)
    }
    /// Model Exchange: `fmi3GetContinuousStates`.
    pub fn states(&self) -> (fmi3Status, Vec<f64>) {
        let mut x = vec![f64::NAN; n_states()];
        let s = unsafe { (self.fmu.f.fmi3GetContinuousStates)(self.c, x.as_mut_ptr(), x.len()) };
        (s, x)
    }
    /// Model Exchange: `fmi3GetContinuousStateDerivatives`.
    pub fn derivatives(&self) -> (fmi3Status, Vec<f64>) {
        let mut dx = vec![f64::NAN; n_states()];
        let s = unsafe {
            (self.fmu.f.fmi3GetContinuousStateDerivatives)(self.c, dx.as_mut_ptr(), dx.len())
        };
        (s, dx)
    }
    /// Model Exchange: `fmi3GetEventIndicators`.
    pub fn indicators(&self) -> (fmi3Status, Vec<f64>) {
        let mut z = vec![f64::NAN; n_indicators()];
        let s = unsafe { (self.fmu.f.fmi3GetEventIndicators)(self.c, z.as_mut_ptr(), z.len()) };
        (s, z)
    }
    pub fn set_states(&self, x: &[f64]) -> fmi3Status {
        unsafe { (self.fmu.f.fmi3SetContinuousStates)(self.c, x.as_ptr(), x.len()) }
    }
    pub fn set_time(&self, t: f64) -> fmi3Status {
        unsafe { (self.fmu.f.fmi3SetTime)(self.c, t) }
    }
    pub fn enter_continuous(&self) -> fmi3Status {
        unsafe { (self.fmu.f.fmi3EnterContinuousTimeMode)(self.c) }
    }
    pub fn enter_event(&self) -> fmi3Status {
        unsafe { (self.fmu.f.fmi3EnterEventMode)(self.c) }
    }
    /// `fmi3CompletedIntegratorStep`: status, enterEventMode, terminateSimulation.
    pub fn completed(&self) -> (fmi3Status, bool, bool) {
        let (mut enter, mut terminate) = (9u8, 9u8);
        let s = unsafe {
            (self.fmu.f.fmi3CompletedIntegratorStep)(self.c, fmi3True, &mut enter, &mut terminate)
        };
        (s, enter != 0, terminate != 0)
    }
    /// `fmi3UpdateDiscreteStates`: status and the five flags.
    pub fn update_discrete_states(&self) -> (fmi3Status, [bool; 5]) {
        let mut f = [9u8; 5];
        let mut next = f64::NAN;
        let [a, b, c, d, e] = &mut f;
        let s = unsafe { (self.fmu.f.fmi3UpdateDiscreteStates)(self.c, a, b, c, d, e, &mut next) };
        (s, f.map(|v| v != 0))
    }

    /// Whether some logged message contains every one of `parts`.
    pub fn logged(&self, parts: &[&str]) -> bool {
        self.log
            .messages()
            .iter()
            .any(|m| parts.iter().all(|p| m.text.contains(p)))
    }
    /// The gear pair's cheap model: harmonic mesh stiffness, no roughness, no friction.
    pub fn cheap(&self) {
        assert_eq!(self.set_int32("mesh.stiffness_model", 2), OK);
        assert_eq!(self.set_boolean("model.roughness", false), OK);
        assert_eq!(self.set_boolean("model.friction", false), OK);
    }
    /// Every output (vr order): Float64s with one fmi3GetFloat64, Int32s with one fmi3GetInt32.
    pub fn outputs(&self) -> Vec<f64> {
        use beveloid::variables::VarType;
        let (s1, r) = self.get_float64s(&super::output_refs(VarType::Real));
        let (s2, i) = self.get_int32s(&super::output_refs(VarType::Integer));
        assert_eq!((s1, s2), (OK, OK), "{:?}", self.log.messages());
        super::in_vr_order(r, i)
    }
}
