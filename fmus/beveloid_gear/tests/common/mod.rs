//! Loads the built cdylib with `libloading` and drives it through its C ABI only, like an
//! importer. The library is the one `cargo test` builds next to the test executable
//! (`target/<profile>/deps/`), from the same sources and profile as this test; it exports both
//! standards. The functions of each are loaded from the library's own signature tables
//! (`fmi2_table!`, `fmi3_table!`: [`Functions`], [`Functions3`], each with a generic call of
//! every function for the hostile-master tests); this module drives FMI 2.0, [`fmi3`] FMI 3.0.

#![allow(dead_code)]

pub mod fmi3;

use beveloid::simulation::variables::by_name;
use beveloid_fmi::fmi::signatures::*;
use beveloid_fmi::fmi::types::*;
use libloading::Library;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::PathBuf;
use std::sync::Mutex;

pub const OK: fmi2Status = 0;
pub const DISCARD: fmi2Status = 2;
pub const ERROR: fmi2Status = 3;

/// The cdylib: in `deps/` beside the test executable, else in the profile folder.
pub fn library_path() -> PathBuf {
    let name = format!(
        "{}beveloid_gear{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    );
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap();
    [deps.join(&name), deps.parent().unwrap().join(&name)]
        .into_iter()
        .find(|p| p.exists())
        .unwrap_or_else(|| panic!("{name} not found beside {}", exe.display()))
}

/// How [`Functions::call_all`] fills the arguments other than the instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Args {
    /// Every pointer NULL, every number 0.
    Zero,
    /// Every pointer NULL, every number 1 (so every array is NULL with length 1).
    One,
}

/// One argument of a C function, made from [`Args`]; the instance (`c` in FMI 2.0, `instance`
/// in FMI 3.0) is passed as given.
pub trait Arg {
    fn make(args: Args, name: &str, instance: *mut c_void) -> Self;
}

impl<T> Arg for *mut T {
    fn make(_: Args, name: &str, instance: *mut c_void) -> Self {
        if name == "instance" || name == "c" {
            instance.cast()
        } else {
            std::ptr::null_mut()
        }
    }
}

impl<T> Arg for *const T {
    fn make(_: Args, _: &str, _: *mut c_void) -> Self {
        std::ptr::null()
    }
}

macro_rules! default_args {
    ($($t:ty),*) => {$(
        impl Arg for $t {
            fn make(_: Args, _: &str, _: *mut c_void) -> Self {
                Default::default()
            }
        }
    )*};
}
default_args!(
    beveloid_fmi::fmi3::types::fmi3LogMessageCallback,
    beveloid_fmi::fmi3::types::fmi3ClockUpdateCallback,
    beveloid_fmi::fmi3::types::fmi3IntermediateUpdateCallback,
    beveloid_fmi::fmi3::types::fmi3LockPreemptionCallback
);

macro_rules! number_args {
    ($($t:ty),*) => {$(
        impl Arg for $t {
            fn make(args: Args, _: &str, _: *mut c_void) -> Self {
                match args {
                    Args::Zero => 0 as $t,
                    Args::One => 1 as $t,
                }
            }
        }
    )*};
}
number_args!(u8, u32, i32, usize, f64);

/// What a function returned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ret {
    /// A status (`fmi2Status`, `fmi3Status`: both C ints).
    Status(c_int),
    /// An instance (`fmi2Component`, `fmi3Instance`): whether it was NULL.
    Instance { null: bool },
    /// `void` or a string.
    Other,
}

pub trait Outcome {
    fn outcome(self) -> Ret;
}
impl Outcome for c_int {
    fn outcome(self) -> Ret {
        Ret::Status(self)
    }
}
impl Outcome for *mut c_void {
    fn outcome(self) -> Ret {
        Ret::Instance {
            null: self.is_null(),
        }
    }
}
impl Outcome for () {
    fn outcome(self) -> Ret {
        Ret::Other
    }
}
impl Outcome for *const c_char {
    fn outcome(self) -> Ret {
        Ret::Other
    }
}

/// One standard's functions, loaded from a library.
pub trait Load {
    /// Every function of `lib`.
    unsafe fn load(lib: &Library) -> Self;
}

/// What an instance of one standard needs besides its functions.
pub trait Standard: Load {
    /// A logged message.
    type Message;
    /// What the instance must keep alive (FMI 2.0: the callback struct it was given).
    type Keep;
    /// Frees the instance `c` (`fmi2FreeInstance`, `fmi3FreeInstance`).
    unsafe fn free(&self, c: *mut c_void);
}

impl Standard for Functions {
    type Message = Message;
    type Keep = Box<fmi2CallbackFunctions>;
    unsafe fn free(&self, c: *mut c_void) {
        (self.fmi2FreeInstance)(c)
    }
}

/// The importer's view of one standard's signature table (`fmi2_table!`/`fmi3_table!` of the
/// library, the table `build.rs` checks against the standard's headers): a struct of every
/// exported function, loaded with the types of `signatures.rs`, and a call of each.
macro_rules! importer {
    ($functions:ident; $($name:ident : $ty:ident ( $($p:ident : $pt:ty),* ) -> $ret:ty = $body:tt $(($reason:ident))? ;)*) => {
        /// Every exported function of one standard, loaded with the types of `signatures.rs`.
        #[allow(non_snake_case)]
        pub struct $functions { $(pub $name: $ty),* }
        impl Load for $functions {
            unsafe fn load(lib: &Library) -> Self {
                Self { $($name: *lib.get::<$ty>(stringify!($name).as_bytes()).expect(stringify!($name))),* }
            }
        }
        impl $functions {
            /// Calls every function but those in `skip` on `instance` with the arguments `args`;
            /// the name and what it returned.
            pub unsafe fn call_all(
                &self,
                instance: *mut c_void,
                args: Args,
                skip: &[&str],
            ) -> Vec<(&'static str, Ret)> {
                let mut out = Vec::new();
                $(
                    if !skip.contains(&stringify!($name)) {
                        let r = (self.$name)($(<$pt as Arg>::make(args, stringify!($p), instance)),*);
                        out.push((stringify!($name), Outcome::outcome(r)));
                    }
                )*
                out
            }
        }
    };
}
macro_rules! fmi2_importer {
    ($($entries:tt)*) => { importer!(Functions; $($entries)*); };
}
macro_rules! fmi3_importer {
    ($($entries:tt)*) => { importer!(Functions3; $($entries)*); };
}
use beveloid_fmi::fmi::types::size_t;
use beveloid_fmi::fmi3::{signatures::*, types::*};
include!("../../../../crates/fmi/src/fmi/signatures_table.rs");
include!("../../../../crates/fmi/src/fmi3/signatures_table.rs");
fmi2_table!(fmi2_importer);
fmi3_table!(fmi3_importer);

/// The gear pair's number of continuous states (Model Exchange).
pub fn n_states() -> usize {
    beveloid::variables::state_count(beveloid::simulation::variables::variables())
}

/// The gear pair's number of event indicators.
pub fn n_indicators() -> usize {
    beveloid::variables::event_indicator_count(beveloid::simulation::variables::variables())
}

/// The loaded library, with the functions of one standard ([`Functions`], [`Functions3`]).
pub struct Loaded<F> {
    pub lib: Library,
    pub f: F,
}

/// The library driven through FMI 2.0.
pub type Fmu = Loaded<Functions>;

impl<F: Load> Loaded<F> {
    /// The library `cargo test` built beside the tests.
    pub fn load() -> Self {
        Self::load_from(&library_path())
    }

    /// The FMU library at `path`.
    pub fn load_from(path: &std::path::Path) -> Self {
        // SAFETY: a library of this workspace; its symbols have the signatures of the tables
        // (build.rs checks them against fmi_headers/).
        unsafe {
            let lib = Library::new(path).unwrap_or_else(|e| panic!("load {}: {e}", path.display()));
            let f = F::load(&lib);
            Self { lib, f }
        }
    }
}

/// An instance of one standard; freed on drop.
pub struct Instance<'a, F: Standard> {
    pub fmu: &'a Loaded<F>,
    pub c: *mut c_void,
    pub log: Box<Log<F::Message>>,
    _keep: F::Keep,
}

impl<F: Standard> Drop for Instance<'_, F> {
    fn drop(&mut self) {
        // SAFETY: `self.c` is a live instance of the loaded library until now.
        unsafe { self.fmu.f.free(self.c) }
    }
}

impl Fmu {
    /// A new instance (its log collected separately); panics if instantiation fails.
    pub fn instance(&self, name: &str, logging_on: bool) -> Inst<'_> {
        match self.try_instance(name, fmi2CoSimulation, &guid(), logging_on) {
            Ok(inst) => inst,
            Err(log) => panic!("fmi2Instantiate returned NULL: {log:?}"),
        }
    }

    /// A new Model Exchange instance; panics if instantiation fails.
    pub fn exchange_instance(&self, name: &str) -> Inst<'_> {
        match self.try_instance(name, fmi2ModelExchange, &guid(), false) {
            Ok(inst) => inst,
            Err(log) => panic!("fmi2Instantiate returned NULL: {log:?}"),
        }
    }

    /// `fmi2Instantiate`; on NULL, the messages it logged.
    pub fn try_instance(
        &self,
        name: &str,
        ty: fmi2Type,
        guid: &str,
        on: bool,
    ) -> Result<Inst<'_>, Vec<Message>> {
        let log = Box::new(Log::default());
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(logger_callback()),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*log as *const Log as *mut c_void,
        });
        let (name_c, guid_c) = (CString::new(name).unwrap(), CString::new(guid).unwrap());
        // SAFETY: `self.c` is an instance of the loaded library, alive until `Drop`; the function
        // pointers have the FMI 2.0 signatures (build.rs checks them against fmi_headers/); pointer
        // arguments are live locals.
        let c = unsafe {
            (self.f.fmi2Instantiate)(
                name_c.as_ptr(),
                ty,
                guid_c.as_ptr(),
                std::ptr::null(),
                &*callbacks,
                fmi2False,
                on as fmi2Boolean,
            )
        };
        if c.is_null() {
            return Err(log.messages());
        }
        Ok(Inst {
            fmu: self,
            c,
            log,
            _keep: callbacks,
        })
    }
}

pub fn guid() -> String {
    use beveloid_fmi::fmi::FmuModel;
    beveloid::simulation::fmu::GearFmu::guid().to_string()
}

/// One logged message.
#[derive(Debug, Clone, PartialEq)]
pub struct Message {
    pub instance: String,
    pub status: fmi2Status,
    pub category: String,
    pub text: String,
}

/// Messages of one instance (its componentEnvironment, FMI 3.0's instanceEnvironment), of
/// either standard's message type.
pub struct Log<T = Message>(pub Mutex<Vec<T>>);

impl<T> Default for Log<T> {
    fn default() -> Self {
        Self(Mutex::new(Vec::new()))
    }
}

impl<T: Clone> Log<T> {
    pub fn messages(&self) -> Vec<T> {
        self.0.lock().unwrap().clone()
    }
    pub fn clear(&self) {
        self.0.lock().unwrap().clear();
    }
}

pub unsafe fn text(p: *const c_char) -> String {
    if p.is_null() {
        "<NULL>".into()
    } else {
        CStr::from_ptr(p).to_string_lossy().into_owned()
    }
}

/// The logger is variadic in C; Rust cannot define a variadic function, so this one takes the
/// single argument the FMU passes after its "%s" format. Calling it through the variadic pointer
/// type is fine on the System V x86-64 and AArch64 Linux ABIs, where variadic and fixed
/// arguments travel alike. (The C master test uses a real variadic logger.)
unsafe extern "C" fn logger(
    env: fmi2ComponentEnvironment,
    instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    arg: *const c_char,
) {
    let format = self::text(format);
    let text = if format == "%s" {
        self::text(arg)
    } else {
        format
    };
    let log = &*(env as *const Log);
    log.0.lock().unwrap().push(Message {
        instance: self::text(instance),
        status,
        category: self::text(category),
        text,
    });
}

/// The test logger as the variadic callback type.
pub fn logger_callback() -> fmi2CallbackLogger {
    type Fixed = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        *const c_char,
    );
    // SAFETY: `self.c` is an instance of the loaded library, alive until `Drop`; the function
    // pointers have the FMI 2.0 signatures (build.rs checks them against fmi_headers/); pointer
    // arguments are live locals.
    unsafe { std::mem::transmute::<Fixed, fmi2CallbackLogger>(logger as Fixed) }
}

/// Value reference of a variable.
pub fn vr(name: &str) -> fmi2ValueReference {
    by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .0 as fmi2ValueReference
}

/// An FMI 2.0 instance; freed on drop.
pub type Inst<'a> = Instance<'a, Functions>;

impl Inst<'_> {
    pub fn setup(&self, stop: Option<f64>) -> fmi2Status {
        let (defined, stop) = (stop.is_some() as fmi2Boolean, stop.unwrap_or(0.0));
        // SAFETY: `self.c` is an instance of the loaded library, alive until `Drop`; the function
        // pointers have the FMI 2.0 signatures (build.rs checks them against fmi_headers/); pointer
        // arguments are live locals.
        unsafe { (self.fmu.f.fmi2SetupExperiment)(self.c, fmi2False, 0.0, 0.0, defined, stop) }
    }
    pub fn enter(&self) -> fmi2Status {
        unsafe { (self.fmu.f.fmi2EnterInitializationMode)(self.c) }
    }
    pub fn exit(&self) -> fmi2Status {
        // SAFETY: `self.c` is an instance of the loaded library, alive until `Drop`; the function
        // pointers have the FMI 2.0 signatures (build.rs checks them against fmi_headers/); pointer
        // arguments are live locals.
        unsafe { (self.fmu.f.fmi2ExitInitializationMode)(self.c) }
    }
    /// Setup (stop time given), enter and exit initialization.
    pub fn initialize(&self, stop: Option<f64>) {
        assert_eq!(self.setup(stop), OK);
        assert_eq!(self.enter(), OK);
        assert_eq!(self.exit(), OK, "{:?}", self.log.messages());
    }
    pub fn set_real(&self, name: &str, v: f64) -> fmi2Status {
        // SAFETY: `self.c` is an instance of the loaded library, alive until `Drop`; the function
        // pointers have the FMI 2.0 signatures (build.rs checks them against fmi_headers/); pointer
        // arguments are live locals.
        unsafe { (self.fmu.f.fmi2SetReal)(self.c, &vr(name), 1, &v) }
    }
    pub fn set_integer(&self, name: &str, v: i32) -> fmi2Status {
        unsafe { (self.fmu.f.fmi2SetInteger)(self.c, &vr(name), 1, &v) }
    }
    pub fn set_boolean(&self, name: &str, v: bool) -> fmi2Status {
        // SAFETY: `self.c` is an instance of the loaded library, alive until `Drop`; the function
        // pointers have the FMI 2.0 signatures (build.rs checks them against fmi_headers/); pointer
        // arguments are live locals.
        unsafe { (self.fmu.f.fmi2SetBoolean)(self.c, &vr(name), 1, &(v as fmi2Boolean)) }
    }
    pub fn get_reals(&self, vrs: &[fmi2ValueReference]) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![f64::NAN; vrs.len()];
        let s =
            unsafe { (self.fmu.f.fmi2GetReal)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }
    pub fn get_real(&self, name: &str) -> f64 {
        let (s, v) = self.get_reals(&[vr(name)]);
        assert_eq!(s, OK, "{:?}", self.log.messages());
        v[0]
    }
    pub fn get_integers(&self, vrs: &[fmi2ValueReference]) -> (fmi2Status, Vec<i32>) {
        let mut out = vec![i32::MIN; vrs.len()];
        let s =
            // SAFETY: `self.c` is an instance of the loaded library, alive until `Drop`; the
            // function pointers have the FMI 2.0 signatures (build.rs checks them against
            // fmi_headers/); pointer arguments are live locals.
            unsafe { (self.fmu.f.fmi2GetInteger)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }
    /// Model Exchange: `fmi2EnterContinuousTimeMode`.
    pub fn enter_continuous(&self) -> fmi2Status {
        // SAFETY: `self.c` is an instance of the loaded library, alive until `Drop`.
        unsafe { (self.fmu.f.fmi2EnterContinuousTimeMode)(self.c) }
    }
    /// Model Exchange: `fmi2SetTime`.
    pub fn set_time(&self, t: f64) -> fmi2Status {
        // SAFETY: `self.c` is an instance of the loaded library, alive until `Drop`.
        unsafe { (self.fmu.f.fmi2SetTime)(self.c, t) }
    }
    /// Model Exchange: `fmi2SetContinuousStates` of `x`.
    pub fn set_states(&self, x: &[f64]) -> fmi2Status {
        // SAFETY: `x` is a live slice of the length passed.
        unsafe { (self.fmu.f.fmi2SetContinuousStates)(self.c, x.as_ptr(), x.len()) }
    }
    /// Model Exchange: `fmi2GetContinuousStates` into `n` values.
    pub fn states(&self, n: usize) -> (fmi2Status, Vec<f64>) {
        let mut x = vec![f64::NAN; n];
        // SAFETY: `x` is a live buffer of the length passed.
        let s = unsafe { (self.fmu.f.fmi2GetContinuousStates)(self.c, x.as_mut_ptr(), n) };
        (s, x)
    }
    /// Model Exchange: `fmi2GetDerivatives` into `n` values.
    pub fn derivatives(&self, n: usize) -> (fmi2Status, Vec<f64>) {
        let mut dx = vec![f64::NAN; n];
        // SAFETY: `dx` is a live buffer of the length passed.
        let s = unsafe { (self.fmu.f.fmi2GetDerivatives)(self.c, dx.as_mut_ptr(), n) };
        (s, dx)
    }
    /// Model Exchange: `fmi2GetEventIndicators` into `n` values.
    pub fn indicators(&self, n: usize) -> (fmi2Status, Vec<f64>) {
        let mut z = vec![f64::NAN; n];
        // SAFETY: `z` is a live buffer of the length passed.
        let s = unsafe { (self.fmu.f.fmi2GetEventIndicators)(self.c, z.as_mut_ptr(), n) };
        (s, z)
    }
    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { (self.fmu.f.fmi2DoStep)(self.c, t, h, fmi2True) }
    }
    pub fn get_state(&self, state: &mut fmi2FMUstate) -> fmi2Status {
        // SAFETY: `self.c` is an instance of the loaded library, alive until `Drop`; the function
        // pointers have the FMI 2.0 signatures (build.rs checks them against fmi_headers/); pointer
        // arguments are live locals.
        unsafe { (self.fmu.f.fmi2GetFMUstate)(self.c, state) }
    }
    pub fn set_state(&self, state: fmi2FMUstate) -> fmi2Status {
        unsafe { (self.fmu.f.fmi2SetFMUstate)(self.c, state) }
    }
    /// The serialized bytes of a state.
    pub fn serialize(&self, state: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0usize;
        assert_eq!(
            // SAFETY: `self.c` is an instance of the loaded library, alive until `Drop`; the
            // function pointers have the FMI 2.0 signatures (build.rs checks them against
            // fmi_headers/); pointer arguments are live locals.
            unsafe { (self.fmu.f.fmi2SerializedFMUstateSize)(self.c, state, &mut size) },
            OK
        );
        let mut buf = vec![0u8; size];
        let s = unsafe {
            (self.fmu.f.fmi2SerializeFMUstate)(
                self.c,
                state,
                buf.as_mut_ptr() as *mut fmi2Byte,
                size,
            )
        };
        assert_eq!(s, OK);
        buf
    }
    /// Deserializes into a new state of this instance.
    pub fn deserialize(&self, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: `self.c` is an instance of the loaded library, alive until `Drop`; the function
        // pointers have the FMI 2.0 signatures (build.rs checks them against fmi_headers/); pointer
        // arguments are live locals.
        let s = unsafe {
            (self.fmu.f.fmi2DeSerializeFMUstate)(
                self.c,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                &mut state,
            )
        };
        (s, state)
    }
    /// Whether some logged message contains every one of `parts`.
    pub fn logged(&self, parts: &[&str]) -> bool {
        self.log
            .messages()
            .iter()
            .any(|m| parts.iter().all(|p| m.text.contains(p)))
    }
}

/// The gear pair's cheap model: harmonic mesh stiffness, no roughness, no friction.
pub fn cheap(inst: &Inst) {
    assert_eq!(inst.set_integer("mesh.stiffness_model", 2), OK);
    assert_eq!(inst.set_boolean("model.roughness", false), OK);
    assert_eq!(inst.set_boolean("model.friction", false), OK);
}

/// The value references of the gear's outputs of type `ty`, ascending.
pub fn output_refs(ty: beveloid::variables::VarType) -> Vec<u32> {
    use beveloid::simulation::variables::variables;
    use beveloid::variables::Causality;
    variables()
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output && v.ty == ty)
        .map(|(i, _)| i as u32)
        .collect()
}

/// Every output value (vr order) read through the ABI: Reals with one fmi2GetReal, Integers with
/// one fmi2GetInteger.
pub fn abi_outputs(inst: &Inst) -> Vec<f64> {
    use beveloid::variables::VarType;
    let (reals, ints) = (output_refs(VarType::Real), output_refs(VarType::Integer));
    let (s1, r) = inst.get_reals(&reals);
    let (s2, i) = inst.get_integers(&ints);
    assert_eq!((s1, s2), (OK, OK), "{:?}", inst.log.messages());
    in_vr_order(r, i)
}

/// The outputs in value-reference order, from the Real ones and the Integer ones (each in
/// value-reference order, as [`output_refs`] lists them).
pub fn in_vr_order(reals: Vec<f64>, integers: Vec<i32>) -> Vec<f64> {
    use beveloid::simulation::variables::variables;
    use beveloid::variables::{Causality, VarType};
    let (mut r, mut i) = (reals.into_iter(), integers.into_iter());
    variables()
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| match v.ty {
            VarType::Real => r.next().unwrap(),
            _ => i.next().unwrap() as f64,
        })
        .collect()
}

/// Every output value (vr order) of a simulation called directly.
pub fn direct_outputs(sim: &beveloid::simulation::Simulation) -> Vec<f64> {
    use beveloid::simulation::variables::variables;
    use beveloid::variables::Access;
    let o = sim.outputs();
    variables()
        .iter()
        .filter_map(|v| match v.access {
            Access::Output { get, .. } => Some(get(&o)),
            _ => None,
        })
        .collect()
}

/// Bitwise equality of two output vectors.
pub fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

/// A classical fixed-step RK4 driven through the Model Exchange functions (the importer's
/// solver, written here independently of the FMU's own integrators): from the instance's
/// current time `t0` and states to `t0 + n h`, in continuous-time mode, with an event
/// iteration after each step where an event indicator changed sign (not located within the
/// step). Returns the final states, which it leaves set in the instance with the time.
pub fn exchange_rk4(inst: &Inst, t0: f64, h: f64, n: usize) -> Vec<f64> {
    let eval = |t: f64, x: &[f64]| {
        assert_eq!((inst.set_time(t), inst.set_states(x)), (OK, OK));
        let (s, dx) = inst.derivatives(x.len());
        assert_eq!(s, OK, "{:?}", inst.log.messages());
        dx
    };
    let axpy = |x: &[f64], a: f64, k: &[f64]| -> Vec<f64> {
        x.iter().zip(k).map(|(x, k)| x + a * k).collect()
    };
    let (s, mut x) = inst.states(n_states());
    assert_eq!(s, OK);
    for i in 0..n {
        let t = t0 + i as f64 * h;
        let k1 = eval(t, &x);
        let k2 = eval(t + h / 2.0, &axpy(&x, h / 2.0, &k1));
        let k3 = eval(t + h / 2.0, &axpy(&x, h / 2.0, &k2));
        let k4 = eval(t + h, &axpy(&x, h, &k3));
        for j in 0..x.len() {
            x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
    }
    assert_eq!(
        (inst.set_time(t0 + n as f64 * h), inst.set_states(&x)),
        (OK, OK)
    );
    x
}

/// Model Exchange inputs of absurd magnitude, finite so that SetTime and SetContinuousStates
/// take them: (name, time (s), state scale; 0 keeps the states).
pub const ABSURD_INPUTS: [(&str, f64, f64); 6] = [
    ("states 1e300", 0.0, 1e300),
    ("states -1e300", 0.0, -1e300),
    ("states 1e150", 1e-3, 1e150),
    ("time 1e300", 1e300, 0.0),
    ("time f64::MAX", f64::MAX, 0.0),
    ("time 1e300, states 1e300", 1e300, 1e300),
];

/// Overwrites the states with `scale` × (1 + 0.1 j), signs alternating (unchanged for 0).
pub fn scale_states(x: &mut [f64], scale: f64) {
    if scale != 0.0 {
        for (j, v) in x.iter_mut().enumerate() {
            *v = scale * (1.0 + 0.1 * j as f64) * if j % 2 == 0 { 1.0 } else { -1.0 };
        }
    }
}

/// One answer to absurd input, under either standard (both status types are C ints, OK = 0,
/// Discard = 2 and Error = 3 in FMI 2.0 and 3.0): OK with finite numbers (true), or Discard or
/// Error with a logged reason (false); anything else (a non-finite number reported as OK,
/// another status) fails.
pub fn finite_or_refused(what: &str, status: fmi2Status, values: &[f64], logged: bool) -> bool {
    match status {
        OK => {
            assert!(
                values.iter().all(|v| v.is_finite()),
                "{what}: OK with non-finite values {values:?}"
            );
            true
        }
        DISCARD | ERROR => {
            assert!(logged, "{what}: status {status} without a log message");
            false
        }
        s => panic!("{what}: status {s}"),
    }
}
