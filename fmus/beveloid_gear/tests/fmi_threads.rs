//! Thread safety: eight instances of the full model (potential-energy stiffness, roughness,
//! friction), each with its own parameters and inputs, run at the same time on eight threads
//! through the C ABI and give the same outputs, bit for bit, as the same eight runs one after
//! the other. FMU states taken on one thread restore on another. The same for Model Exchange
//! instances driven by an RK4 through the ME functions.

mod common;

use beveloid_fmi::fmi::types::*;
use common::*;

const THREADS: usize = 8;
const STEPS: usize = 250;
const H: f64 = 2e-5;

/// Run `k`: its parameters and input signal differ from the others'. Returns the outputs after
/// every step and the serialized state at the end.
fn run(fmu: &Fmu, k: usize) -> (Vec<u64>, Vec<u8>) {
    let inst = fmu.instance(&format!("thread{k}"), false);
    assert_eq!(
        inst.set_real("mesh.backlash0", (30.0 + 5.0 * k as f64) * 1e-6),
        OK
    );
    assert_eq!(inst.set_integer("surface.seed", k as i32), OK);
    if k % 2 == 1 {
        assert_eq!(inst.set_boolean("model.friction", false), OK);
    }
    inst.initialize(None);
    let mut bits = Vec::new();
    for i in 0..STEPS {
        if i == STEPS / 2 {
            assert_eq!(inst.set_real("drive.torque", 600.0 + 50.0 * k as f64), OK);
        }
        assert_eq!(inst.do_step(i as f64 * H, H), OK);
        bits.extend(abi_outputs(&inst).iter().map(|v| v.to_bits()));
    }
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(inst.get_state(&mut state), OK);
    (bits, inst.serialize(state))
}

#[test]
fn eight_simultaneous_instances_equal_sequential_runs_bit_for_bit() {
    let fmu = Fmu::load();
    let sequential: Vec<_> = (0..THREADS).map(|k| run(&fmu, k)).collect();
    let parallel: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..THREADS)
            .map(|k| {
                let fmu = &fmu;
                s.spawn(move || run(fmu, k))
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for k in 0..THREADS {
        assert!(
            sequential[k].0 == parallel[k].0,
            "thread {k}: outputs differ from the sequential run"
        );
        assert_eq!(sequential[k].1, parallel[k].1, "thread {k}: FMU state");
        if k > 0 {
            assert_ne!(
                sequential[k].0, sequential[0].0,
                "runs {k} and 0 must differ"
            );
        }
    }
    // A state serialized on thread 3 continues on another thread as it does here.
    let bytes = parallel[3].1.clone();
    let resume = |fmu: &Fmu| {
        let inst = fmu.instance("resume", false);
        let (s, state) = inst.deserialize(&bytes);
        assert_eq!((s, inst.set_state(state)), (OK, OK));
        let t = STEPS as f64 * H;
        assert_eq!(inst.do_step(t, H), OK);
        abi_outputs(&inst)
            .iter()
            .map(|v| v.to_bits())
            .collect::<Vec<_>>()
    };
    let there = std::thread::scope(|s| s.spawn(|| resume(&fmu)).join().unwrap());
    assert_eq!(there, resume(&fmu));
    println!("{THREADS} threads x {STEPS} steps: bit-identical to sequential runs");
}

/// Model Exchange run `k` (the full model, its own backlash and seed): RK4 through the ME
/// functions; the states after every block of steps.
fn exchange_run(fmu: &Fmu, k: usize) -> Vec<u64> {
    let inst = fmu.exchange_instance(&format!("me{k}"));
    assert_eq!(
        inst.set_real("mesh.backlash0", (30.0 + 5.0 * k as f64) * 1e-6),
        OK
    );
    assert_eq!(inst.set_integer("surface.seed", k as i32), OK);
    inst.initialize(None);
    assert_eq!(inst.enter_continuous(), OK);
    let mut bits = Vec::new();
    for i in 0..20 {
        let x = exchange_rk4(&inst, i as f64 * 1e-6, 1e-7, 10);
        bits.extend(x.iter().map(|v| v.to_bits()));
    }
    bits
}

#[test]
fn eight_simultaneous_model_exchange_instances_equal_sequential_runs_bit_for_bit() {
    let fmu = Fmu::load();
    let sequential: Vec<_> = (0..THREADS).map(|k| exchange_run(&fmu, k)).collect();
    let parallel: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..THREADS)
            .map(|k| {
                let fmu = &fmu;
                s.spawn(move || exchange_run(fmu, k))
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for k in 0..THREADS {
        assert!(sequential[k] == parallel[k], "ME thread {k} differs");
        assert!(
            k == 0 || sequential[k] != sequential[0],
            "runs {k} and 0 must differ"
        );
    }
}
