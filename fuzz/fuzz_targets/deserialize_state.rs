//! libFuzzer target: arbitrary bytes as a serialized FMU state of the gear FMU. Parsing must
//! fail cleanly or give a state that restores into an instance, or is refused, and steps on.

#![no_main]

use beveloid::simulation::fmu::GearFmu;
use beveloid_fmi::fmi::instance::Instance;
use beveloid_fmi::fmi::logger::Logger;
use beveloid_fmi::fmi::mode::Interface;
use beveloid_fmi::fmi::state::FmuState;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let Ok(state) = FmuState::<GearFmu>::from_bytes(data) else {
        return;
    };
    let logger = Logger::new(None, std::ptr::null_mut(), "fuzz", false);
    let mut inst = Instance::<GearFmu>::new("fuzz", logger, Interface::CoSimulation);
    if inst.restore_state(&state).is_ok() {
        let t = inst.time();
        let _ = inst.do_step(t, 1e-5);
    }
});
