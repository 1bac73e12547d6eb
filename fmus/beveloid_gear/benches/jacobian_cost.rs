//! Cost of the exact partial derivatives through the C ABI (the built cdylib, loaded with
//! libloading), a Model Exchange instance of the full default model (tabulated stiffness,
//! roughness, friction) at its initial point: one `fmi2GetDerivatives`, one
//! `fmi2GetDirectionalDerivative` of the 16 state derivatives along one state, and the whole
//! 16 × 16 Jacobian of the derivatives with respect to the states (16 such calls), against the
//! 16 `fmi2SetContinuousStates` + `fmi2GetDerivatives` pairs a forward-difference Jacobian
//! costs an importer. `cargo bench -p beveloid_gear --bench jacobian_cost`.

#[path = "../tests/common/mod.rs"]
mod common;

use beveloid::simulation::variables::variables;
use beveloid::variables::Access;
use std::hint::black_box;
use std::time::Instant;

const N: usize = 20_000;

/// Nanoseconds per call of `f`, best of three rounds of `N` calls.
fn time(mut f: impl FnMut()) -> f64 {
    (0..3)
        .map(|_| {
            let start = Instant::now();
            for _ in 0..N {
                f();
            }
            start.elapsed().as_secs_f64() * 1e9 / N as f64
        })
        .fold(f64::INFINITY, f64::min)
}

fn main() {
    let fmu = common::Fmu::load();
    let inst = fmu.exchange_instance("bench");
    inst.initialize(None);
    let mut info = beveloid_fmi::fmi::types::fmi2EventInfo::default();
    // SAFETY: a live instance of the loaded library, live locals of the lengths passed.
    unsafe {
        assert_eq!((fmu.f.fmi2NewDiscreteStates)(inst.c, &mut info), common::OK);
    }
    assert_eq!(inst.enter_continuous(), common::OK);
    let n = common::n_states();
    let mut derivatives = Vec::new();
    let mut states = Vec::new();
    for (i, v) in variables().iter().enumerate() {
        if let Access::Derivative { index, of, .. } = v.access {
            assert_eq!(index, derivatives.len());
            derivatives.push(i as u32);
            states.push(common::vr(of));
        }
    }
    let (s, x) = inst.states(n);
    assert_eq!(s, common::OK);
    let mut dx = vec![0.0; n];
    // SAFETY (every closure): a live instance, arrays of the lengths passed.
    let rhs = time(|| unsafe {
        black_box((fmu.f.fmi2GetDerivatives)(inst.c, dx.as_mut_ptr(), n));
    });
    let mut column = vec![0.0; n];
    let one = time(|| unsafe {
        black_box((fmu.f.fmi2GetDirectionalDerivative)(
            inst.c,
            derivatives.as_ptr(),
            n,
            &states[3],
            1,
            &1.0,
            column.as_mut_ptr(),
        ));
    });
    let jacobian = time(|| {
        for known in &states {
            unsafe {
                black_box((fmu.f.fmi2GetDirectionalDerivative)(
                    inst.c,
                    derivatives.as_ptr(),
                    n,
                    known,
                    1,
                    &1.0,
                    column.as_mut_ptr(),
                ));
            }
        }
    });
    let mut y = x.clone();
    let differences = time(|| {
        for j in 0..n {
            y[j] = x[j] * (1.0 + 1e-8) + 1e-12;
            unsafe {
                black_box((fmu.f.fmi2SetContinuousStates)(inst.c, y.as_ptr(), n));
                black_box((fmu.f.fmi2GetDerivatives)(inst.c, dx.as_mut_ptr(), n));
            }
            y[j] = x[j];
        }
    });
    // The model's own derivative, in process (no FMI layer).
    let sim = beveloid::simulation::Simulation::new(beveloid::params::Params::default()).unwrap();
    let mut seed = [0.0; 16];
    seed[3] = 1.0;
    let direct = time(|| {
        black_box(sim.system().directional_derivative(
            sim.time(),
            sim.state(),
            black_box(&seed),
            [0.0, 0.0],
        ));
    });
    println!("full model, Model Exchange, at its initial point (ns per call, best of 3 x {N}):");
    println!("  fmi2GetDerivatives                                 {rhs:8.0}");
    println!(
        "  fmi2GetDirectionalDerivative, 16 unknowns, 1 known {one:8.0}  ({:.1} x fmi2GetDerivatives)",
        one / rhs
    );
    println!(
        "  GearPair::directional_derivative in process        {direct:8.0}  ({:.1} x)",
        direct / rhs
    );
    println!(
        "  exact 16 x 16 Jacobian (16 calls)                  {jacobian:8.0}  ({:.1} x)",
        jacobian / rhs
    );
    println!(
        "  forward differences (16 x set states + derivatives) {differences:7.0}  ({:.1} x)",
        differences / rhs
    );
}
