//! The FMU's results do not depend on the floating-point environment the master leaves, and the
//! master gets its environment back from every call (issue 24): the full model (potential-energy
//! stiffness, roughness, friction) through FMI 2.0 and FMI 3.0, Co-Simulation and Model
//! Exchange, with every call (instantiation and freeing included) made under each of the four
//! rounding modes with and without flush-to-zero and denormals-are-zero, with every exception
//! unmasked, and with another x87 control word; outputs, states, derivatives and event
//! indicators bit for bit against round-to-nearest, and MXCSR and the x87 control word after each
//! call exactly as before it. A direct run of the model (no FFI guard) under upward rounding is
//! checked to differ from round-to-nearest, so the comparison can fail. x86-64 only: the test
//! sets the environment with inline assembly.

#![cfg(target_arch = "x86_64")]

mod common;

use beveloid::params::Params;
use beveloid::simulation::Simulation;
use common::fmi3::Fmu3;
use common::{abi_outputs, Fmu, OK};
use std::arch::asm;

/// The x86-64 environment: MXCSR and the x87 control word.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Env {
    mxcsr: u32,
    x87: u16,
}

/// Round to nearest, no FTZ/DAZ, every exception masked (the System V default).
const DEFAULT: Env = Env {
    mxcsr: 0x1F80,
    x87: 0x037F,
};

fn read() -> Env {
    let (mut mxcsr, mut x87) = (0u32, 0u16);
    // SAFETY: stores the two control registers into locals.
    unsafe {
        asm!("stmxcsr [{}]", in(reg) &mut mxcsr, options(nostack, preserves_flags));
        asm!("fnstcw [{}]", in(reg) &mut x87, options(nostack, preserves_flags));
    }
    Env { mxcsr, x87 }
}

fn write(env: Env) {
    // SAFETY: loads valid control values (reserved bits clear).
    unsafe {
        asm!("ldmxcsr [{}]", in(reg) &env.mxcsr, options(nostack, preserves_flags, readonly));
        asm!("fldcw [{}]", in(reg) &env.x87, options(nostack, preserves_flags, readonly));
    }
}

/// Runs `f` (one FMI call and nothing else that computes in floating point) under `env`, then
/// returns to [`DEFAULT`] and checks that the call left `env` exactly as it was.
fn under<R>(env: Env, what: &str, f: impl FnOnce() -> R) -> R {
    write(env);
    let r = f();
    let after = read();
    write(DEFAULT);
    assert_eq!(
        after, env,
        "{what}: the caller's environment {env:x?} came back as {after:x?}"
    );
    r
}

/// Every environment of the test, with its name.
fn environments() -> Vec<(String, Env)> {
    let rounding = [
        (0x0000, "to nearest"),
        (0x2000, "downward"),
        (0x4000, "upward"),
        (0x6000, "toward zero"),
    ];
    let flush = [
        (0, ""),
        (0x8000, ", FTZ"),
        (0x0040, ", DAZ"),
        (0x8040, ", FTZ and DAZ"),
    ];
    let mut out = Vec::new();
    for (rc, r) in rounding {
        for (fz, f) in flush {
            let env = Env {
                mxcsr: 0x1F80 | rc | fz,
                x87: DEFAULT.x87,
            };
            out.push((format!("rounding {r}{f}"), env));
        }
    }
    out.push((
        "every SSE and x87 exception unmasked, toward zero, FTZ, DAZ, x87 24-bit".into(),
        Env {
            mxcsr: 0x6000 | 0x8040,
            x87: 0x0C40,
        },
    ));
    out.push((
        "x87 rounding downward, 53-bit precision".into(),
        Env {
            mxcsr: DEFAULT.mxcsr,
            x87: 0x067F,
        },
    ));
    out
}

const STEPS: usize = 12;
const H_CS: f64 = 1e-4;
const H_ME: f64 = 1e-7;

/// FMI 2.0 Co-Simulation: the outputs after each step.
fn fmi2_cs(fmu: &Fmu, env: Env) -> Vec<Vec<f64>> {
    let inst = under(env, "fmi2Instantiate", || fmu.instance("fp", false));
    assert_eq!(under(env, "fmi2SetupExperiment", || inst.setup(None)), OK);
    assert_eq!(
        under(env, "fmi2EnterInitializationMode", || inst.enter()),
        OK
    );
    assert_eq!(under(env, "fmi2ExitInitializationMode", || inst.exit()), OK);
    let mut out = vec![under(env, "fmi2GetReal", || abi_outputs(&inst))];
    for k in 0..STEPS {
        let t = k as f64 * H_CS;
        assert_eq!(under(env, "fmi2DoStep", || inst.do_step(t, H_CS)), OK);
        out.push(under(env, "fmi2GetReal", || abi_outputs(&inst)));
    }
    under(env, "fmi2FreeInstance", || drop(inst));
    out
}

/// FMI 2.0 Model Exchange: states, derivatives and event indicators along explicit Euler steps
/// (the importer's arithmetic in round-to-nearest).
fn fmi2_me(fmu: &Fmu, env: Env) -> Vec<Vec<f64>> {
    let n = beveloid::variables::state_count(beveloid::simulation::variables::variables());
    let ni =
        beveloid::variables::event_indicator_count(beveloid::simulation::variables::variables());
    let inst = under(env, "fmi2Instantiate", || fmu.exchange_instance("fp"));
    assert_eq!(under(env, "fmi2SetupExperiment", || inst.setup(None)), OK);
    assert_eq!(
        under(env, "fmi2EnterInitializationMode", || inst.enter()),
        OK
    );
    let (s, dx0) = under(env, "fmi2GetDerivatives", || inst.derivatives(n));
    assert_eq!(s, OK);
    assert_eq!(under(env, "fmi2ExitInitializationMode", || inst.exit()), OK);
    assert_eq!(
        under(env, "fmi2EnterContinuousTimeMode", || inst
            .enter_continuous()),
        OK
    );
    let (s, mut x) = under(env, "fmi2GetContinuousStates", || inst.states(n));
    assert_eq!(s, OK);
    let mut out = vec![dx0, x.clone()];
    for k in 0..STEPS {
        let (s, dx) = under(env, "fmi2GetDerivatives", || inst.derivatives(n));
        assert_eq!(s, OK);
        let (s, z) = under(env, "fmi2GetEventIndicators", || inst.indicators(ni));
        assert_eq!(s, OK);
        for (xi, di) in x.iter_mut().zip(&dx) {
            *xi += H_ME * di;
        }
        let t = (k + 1) as f64 * H_ME;
        assert_eq!(under(env, "fmi2SetTime", || inst.set_time(t)), OK);
        assert_eq!(
            under(env, "fmi2SetContinuousStates", || inst.set_states(&x)),
            OK
        );
        out.extend([dx, z]);
    }
    out.push(under(env, "fmi2GetReal", || abi_outputs(&inst)));
    under(env, "fmi2FreeInstance", || drop(inst));
    out
}

/// FMI 3.0 Co-Simulation: the outputs after each step.
fn fmi3_cs(fmu: &Fmu3, env: Env) -> Vec<Vec<f64>> {
    let inst = under(env, "fmi3InstantiateCoSimulation", || fmu.instance("fp"));
    assert_eq!(
        under(env, "fmi3EnterInitializationMode", || inst.enter(None)),
        OK
    );
    assert_eq!(under(env, "fmi3ExitInitializationMode", || inst.exit()), OK);
    let mut out = vec![under(env, "fmi3GetFloat64", || inst.outputs())];
    for k in 0..STEPS {
        let t = k as f64 * H_CS;
        assert_eq!(under(env, "fmi3DoStep", || inst.do_step(t, H_CS)), OK);
        out.push(under(env, "fmi3GetFloat64", || inst.outputs()));
    }
    under(env, "fmi3FreeInstance", || drop(inst));
    out
}

/// FMI 3.0 Model Exchange, as [`fmi2_me`].
fn fmi3_me(fmu: &Fmu3, env: Env) -> Vec<Vec<f64>> {
    let inst = under(env, "fmi3InstantiateModelExchange", || {
        fmu.me_instance("fp")
    });
    assert_eq!(
        under(env, "fmi3EnterInitializationMode", || inst.enter(None)),
        OK
    );
    let (s, dx0) = under(env, "fmi3GetContinuousStateDerivatives", || {
        inst.derivatives()
    });
    assert_eq!(s, OK, "{:?}", inst.log.messages());
    assert_eq!(under(env, "fmi3ExitInitializationMode", || inst.exit()), OK);
    assert_eq!(
        under(env, "fmi3EnterContinuousTimeMode", || inst
            .enter_continuous()),
        OK
    );
    let (s, mut x) = under(env, "fmi3GetContinuousStates", || inst.states());
    assert_eq!(s, OK);
    let mut out = vec![dx0, x.clone()];
    for k in 0..STEPS {
        let (s, dx) = under(env, "fmi3GetContinuousStateDerivatives", || {
            inst.derivatives()
        });
        assert_eq!(s, OK);
        let (s, z) = under(env, "fmi3GetEventIndicators", || inst.indicators());
        assert_eq!(s, OK);
        for (xi, di) in x.iter_mut().zip(&dx) {
            *xi += H_ME * di;
        }
        let t = (k + 1) as f64 * H_ME;
        assert_eq!(under(env, "fmi3SetTime", || inst.set_time(t)), OK);
        assert_eq!(
            under(env, "fmi3SetContinuousStates", || inst.set_states(&x)),
            OK
        );
        out.extend([dx, z]);
    }
    out.push(under(env, "fmi3GetFloat64", || inst.outputs()));
    under(env, "fmi3FreeInstance", || drop(inst));
    out
}

/// One interface's run under an environment: the values it read.
type Run<'a> = dyn Fn(Env) -> Vec<Vec<f64>> + 'a;

fn bits(v: &[Vec<f64>]) -> Vec<Vec<u64>> {
    v.iter()
        .map(|r| r.iter().map(|x| x.to_bits()).collect())
        .collect()
}

#[test]
fn results_are_the_same_bits_under_every_floating_point_environment() {
    assert_eq!(
        read(),
        DEFAULT,
        "the test starts in the default environment"
    );
    let (fmu2, fmu3) = (Fmu::load(), Fmu3::load());
    let runs: [(&str, &Run); 4] = [
        ("FMI 2.0 Co-Simulation", &|e| fmi2_cs(&fmu2, e)),
        ("FMI 2.0 Model Exchange", &|e| fmi2_me(&fmu2, e)),
        ("FMI 3.0 Co-Simulation", &|e| fmi3_cs(&fmu3, e)),
        ("FMI 3.0 Model Exchange", &|e| fmi3_me(&fmu3, e)),
    ];
    for (interface, run) in runs {
        let reference = bits(&run(DEFAULT));
        assert!(reference.iter().flatten().count() > 100, "{interface}");
        for (name, env) in environments() {
            assert_eq!(
                bits(&run(env)),
                reference,
                "{interface} under {name} differs from round-to-nearest"
            );
        }
    }
}

/// The outputs of the model run directly (pure Rust, no FFI guard) for 1 ms.
fn direct_run() -> Vec<f64> {
    let mut sim = Simulation::new(Params::default()).unwrap();
    sim.advance_to(1e-3).unwrap();
    common::direct_outputs(&sim)
}

/// Without the guard the environment changes the numbers: the comparison above can fail.
#[test]
fn the_model_itself_depends_on_the_rounding_mode() {
    let nearest = direct_run();
    write(Env {
        mxcsr: 0x1F80 | 0x4000,
        x87: DEFAULT.x87,
    });
    let upward = direct_run();
    write(DEFAULT);
    assert!(
        !common::same_bits(&nearest, &upward),
        "upward rounding gave the same bits as round-to-nearest"
    );
}
