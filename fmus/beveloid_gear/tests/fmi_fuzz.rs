//! Fuzzing through the C ABI with proptest (bounded, deterministic seed; `FUZZ_CASES=n` scales
//! the case counts): fmi2DeSerializeFMUstate with random, mutated, truncated and re-framed
//! (checksums recomputed, so the parser's inner checks are reached) byte strings, and random
//! call sequences with random value references, values (NaN, inf, huge) and step sizes, on
//! Co-Simulation and Model Exchange instances (with the Model Exchange calls: random times,
//! state vectors of any length and content, array getters of any length). The FMU
//! must never crash, hang or panic (a caught panic is logged as "internal error"), every status
//! must be a valid one, and a fresh instance must work afterwards.

mod common;

use beveloid::framing::checksum;
use beveloid::simulation::variables::variables;
use beveloid_fmi::fmi::types::*;
use common::*;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::ptr::null_mut;

fn runner(default_cases: u32) -> TestRunner {
    let cases = std::env::var("FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default_cases);
    let config = Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    };
    TestRunner::new_with_rng(config, TestRng::deterministic_rng(RngAlgorithm::ChaCha))
}

/// Valid statuses this FMU may return (it never returns fmi2Fatal or fmi2Pending), and no
/// panic was caught on the way.
fn check(inst: &Inst, s: fmi2Status, what: &str) -> Result<(), TestCaseError> {
    prop_assert!((OK..=ERROR).contains(&s), "{what}: status {s}");
    let log = inst.log.messages();
    prop_assert!(
        !log.iter().any(|m| m.text.contains("internal error")),
        "{what}: {log:?}"
    );
    Ok(())
}

/// A fresh instance works: the property runs leave nothing behind.
fn fresh_instance_works(fmu: &Fmu) {
    let inst = fmu.instance("fresh", false);
    cheap(&inst);
    inst.initialize(None);
    assert_eq!(
        (inst.do_step(0.0, 1e-5), inst.do_step(1e-5, 1e-5)),
        (OK, OK)
    );
    assert!(inst.get_real("mesh.force").is_finite());
}

/// The serialized state of a cheap instance after a few steps (Co-Simulation), or in
/// continuous-time mode at a later time with other states (Model Exchange).
fn valid_state(fmu: &Fmu, exchange: bool) -> Vec<u8> {
    let inst = match exchange {
        true => fmu.exchange_instance("source"),
        false => fmu.instance("source", false),
    };
    cheap(&inst);
    inst.initialize(None);
    if exchange {
        assert_eq!((inst.enter_continuous(), inst.set_time(3e-5)), (OK, OK));
        let mut x = inst.states(n_states()).1;
        x[n_states() / 2 + 3] += 1.0;
        assert_eq!(inst.set_states(&x), OK);
    } else {
        for k in 0..3 {
            assert_eq!(inst.do_step(k as f64 * 1e-5, 1e-5), OK);
        }
    }
    let mut s = null_mut();
    assert_eq!(inst.get_state(&mut s), OK);
    inst.serialize(s)
}

/// Recomputes the lengths and checksums of the FMU-state frame (and of the model snapshot frame
/// inside it), so that mutated contents reach the parser's own checks.
fn reframe(bytes: &mut Vec<u8>) {
    if let Some(p) = find(bytes, b"BVGEARS\0") {
        if p >= 8 && bytes.len() >= p + 28 {
            let json_len = u64::from_le_bytes(bytes[p + 12..p + 20].try_into().unwrap()) as usize;
            let json_end = (p + 20 + json_len).min(bytes.len() - 8);
            let json = bytes[p + 20..json_end].to_vec();
            let mut inner = bytes[p..p + 12].to_vec();
            inner.extend_from_slice(&(json.len() as u64).to_le_bytes());
            inner.extend_from_slice(&json);
            inner.extend_from_slice(&checksum(&inner).to_le_bytes());
            bytes[p - 8..p].copy_from_slice(&(inner.len() as u64).to_le_bytes());
            let tail = (json_end + 8).min(bytes.len() - 8);
            bytes.splice(p..tail, inner);
        }
    }
    // The FMU state's own frame: magic (8), version (4), payload length (8) at 12..20, the
    // payload (GUID hash and body), checksum (8).
    if bytes.len() >= 28 {
        let payload = (bytes.len() - 28) as u64;
        bytes[12..20].copy_from_slice(&payload.to_le_bytes());
        let end = bytes.len() - 8;
        let sum = checksum(&bytes[..end]);
        bytes[end..].copy_from_slice(&sum.to_le_bytes());
    }
}

fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).position(|w| w == needle)
}

/// Replaces the `k`-th number of the snapshot's JSON by `value` (re-framed afterwards).
fn mutate_json_number(bytes: &[u8], k: usize, value: f64) -> Vec<u8> {
    let Some(p) = find(bytes, b"BVGEARS\0") else {
        return bytes.to_vec();
    };
    let len = u64::from_le_bytes(bytes[p + 12..p + 20].try_into().unwrap()) as usize;
    let mut json: serde_json::Value = serde_json::from_slice(&bytes[p + 20..p + 20 + len]).unwrap();
    let mut numbers = Vec::new();
    collect_numbers(&mut json, &mut numbers);
    let n = numbers.len();
    *numbers.swap_remove(k % n) = serde_json::Number::from_f64(value)
        .map(serde_json::Value::Number)
        .unwrap_or(serde_json::Value::Null);
    let text = serde_json::to_vec(&json).unwrap();
    let mut out = bytes[..p + 12].to_vec();
    out.extend_from_slice(&(text.len() as u64).to_le_bytes());
    out.extend_from_slice(&text);
    out.extend_from_slice(&[0; 8]);
    out.extend_from_slice(&bytes[p + 20 + len + 8..]);
    reframe(&mut out);
    out
}

fn collect_numbers<'a>(v: &'a mut serde_json::Value, out: &mut Vec<&'a mut serde_json::Value>) {
    match v {
        serde_json::Value::Number(_) => out.push(v),
        serde_json::Value::Array(a) => a.iter_mut().for_each(|x| collect_numbers(x, out)),
        serde_json::Value::Object(o) => o.values_mut().for_each(|x| collect_numbers(x, out)),
        _ => {}
    }
}

/// Special and random values: NaN, infinities, zeros, extremes, ordinary numbers.
fn value() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => prop_oneof![
            Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY), Just(0.0), Just(-0.0),
            Just(f64::MAX), Just(f64::MIN), Just(f64::MIN_POSITIVE), Just(1e300), Just(-1e300),
            Just(1.0), Just(2.0), Just(-1.0),
        ],
        2 => -1e3..1e3f64,
        2 => 0.0..1e-3f64,
        1 => any::<f64>(),
    ]
}

#[derive(Debug, Clone)]
enum Bytes {
    Random(Vec<u8>),
    Flipped(Vec<(usize, u8)>),
    Truncated(usize),
    /// Flips in the FMU-state body before the model snapshot, frame recomputed.
    Reframed(Vec<(usize, u8)>),
    /// One number of the snapshot's JSON replaced, frames recomputed.
    Json(usize, f64),
}

fn bytes_case() -> impl Strategy<Value = Bytes> {
    let flips = || prop::collection::vec((any::<usize>(), 1..=255u8), 1..6);
    prop_oneof![
        prop::collection::vec(any::<u8>(), 0..400).prop_map(Bytes::Random),
        flips().prop_map(Bytes::Flipped),
        any::<usize>().prop_map(Bytes::Truncated),
        flips().prop_map(Bytes::Reframed),
        (any::<usize>(), value()).prop_map(|(k, v)| Bytes::Json(k, v)),
    ]
}

fn materialize(case: &Bytes, valid: &[u8]) -> Vec<u8> {
    let snapshot_at = find(valid, b"BVGEARS\0").unwrap();
    let flip = |flips: &[(usize, u8)], range: usize| {
        let mut b = valid.to_vec();
        for &(i, x) in flips {
            b[i % range] ^= x;
        }
        b
    };
    match case {
        Bytes::Random(b) => b.clone(),
        Bytes::Flipped(f) => flip(f, valid.len()),
        Bytes::Truncated(n) => valid[..n % valid.len()].to_vec(),
        Bytes::Reframed(f) => {
            // Flips in the body after the frame header, before the snapshot's length field.
            let mut b = flip(
                &f.iter()
                    .map(|&(i, x)| (28 + i % (snapshot_at - 36), x))
                    .collect::<Vec<_>>(),
                valid.len(),
            );
            reframe(&mut b);
            b
        }
        Bytes::Json(k, v) => mutate_json_number(valid, *k, *v),
    }
}

#[test]
fn deserialize_never_crashes_on_random_mutated_or_truncated_bytes() {
    let fmu = Fmu::load();
    let valid = [valid_state(&fmu, false), valid_state(&fmu, true)];
    let reframed_ok = std::cell::Cell::new(0);
    let mut runner = runner(1000);
    // (mutation, the source state is Model Exchange's, the instance reading it is)
    let case = (bytes_case(), any::<bool>(), any::<bool>());
    let result = runner.run(&case, |(case, from_exchange, into_exchange)| {
        let bytes = materialize(&case, &valid[from_exchange as usize]);
        let inst = match into_exchange {
            true => fmu.exchange_instance("fuzz"),
            false => fmu.instance("fuzz", false),
        };
        cheap(&inst);
        let (s, state) = inst.deserialize(&bytes);
        check(&inst, s, "fmi2DeSerializeFMUstate")?;
        prop_assert!(s == OK || s == ERROR);
        prop_assert_eq!(s == OK, !state.is_null());
        if s == OK {
            reframed_ok.set(reframed_ok.get() + 1);
            let s = inst.set_state(state);
            check(&inst, s, "fmi2SetFMUstate")?;
            if into_exchange {
                check(&inst, inst.derivatives(n_states()).0, "fmi2GetDerivatives")?;
                check(
                    &inst,
                    inst.indicators(n_indicators()).0,
                    "fmi2GetEventIndicators",
                )?;
            } else {
                let mut t = 0.0;
                // SAFETY: the FMI 2.0 functions of the loaded FMU with a live instance; pointer
                // arguments are live locals (fuzzed bytes go in as a slice with its length).
                unsafe { (fmu.f.fmi2GetRealStatus)(inst.c, fmi2LastSuccessfulTime, &mut t) };
                check(&inst, inst.do_step(t, 1e-5), "fmi2DoStep")?;
            }
            check(
                &inst,
                inst.get_reals(&[vr("mesh.force"), vr("mesh.dte")]).0,
                "fmi2GetReal",
            )?;
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    fresh_instance_works(&fmu);
    // Re-framed mutations must reach the parser's inner checks (and some pass them): if none
    // is ever accepted, `reframe` no longer matches the byte form and the test proves nothing.
    assert!(
        reframed_ok.get() > 0,
        "no mutated state was accepted: reframe() does not match the frame layout"
    );
    println!(
        "deserialization fuzz cases run: {} ({} accepted)",
        runner.config().cases,
        reframed_ok.get()
    );
}

/// One random FMI call.
#[derive(Debug, Clone)]
enum Op {
    SetReal(u32, f64),
    SetInteger(u32, i32),
    SetBoolean(u32, i32),
    Get(u8, Vec<u32>),
    Setup(bool, f64, f64, bool, f64),
    Enter,
    Exit,
    Terminate,
    Reset,
    /// At the FMU's time (true) or at a random time, by a step size.
    DoStep(bool, f64, f64),
    CancelStep,
    GetState(usize),
    SetState(usize),
    FreeState(usize),
    RoundTrip(usize),
    Status(u8, i32),
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime(f64),
    SetStates(Vec<f64>),
    /// Derivatives, event indicators, states or nominals, into an array of that length.
    GetVector(u8, usize),
}

fn op() -> impl Strategy<Value = Op> {
    let n = variables().len() as u32;
    let vr = move || prop_oneof![8 => 0..n + 2, 1 => any::<u32>()];
    let step = || {
        prop_oneof![
            4 => 1e-7..1e-4f64,
            1 => prop_oneof![
                Just(0.0), Just(-1e-5), Just(f64::NAN), Just(f64::INFINITY), Just(1e300),
                Just(f64::MAX), Just(1e-300), Just(1e-3),
            ],
        ]
    };
    let int = || prop_oneof![-3..600i32, any::<i32>()];
    prop_oneof![
        4 => (vr(), value()).prop_map(|(r, v)| Op::SetReal(r, v)),
        2 => (vr(), int()).prop_map(|(r, v)| Op::SetInteger(r, v)),
        1 => (vr(), -2..3i32).prop_map(|(r, v)| Op::SetBoolean(r, v)),
        3 => (0..3u8, prop::collection::vec(vr(), 0..4)).prop_map(|(t, v)| Op::Get(t, v)),
        1 => (any::<bool>(), value(), value(), any::<bool>(), value())
            .prop_map(|(a, b, c, d, e)| Op::Setup(a, b, c, d, e)),
        2 => Just(Op::Enter),
        2 => Just(Op::Exit),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        5 => (prop::bool::weighted(0.8), value(), step()).prop_map(|(a, t, h)| Op::DoStep(a, t, h)),
        1 => Just(Op::CancelStep),
        1 => (0..3usize).prop_map(Op::GetState),
        1 => (0..3usize).prop_map(Op::SetState),
        1 => (0..3usize).prop_map(Op::FreeState),
        1 => (0..3usize).prop_map(Op::RoundTrip),
        1 => (0..5u8, -1..6i32).prop_map(|(f, k)| Op::Status(f, k)),
        1 => Just(Op::EnterEventMode),
        1 => Just(Op::NewDiscreteStates),
        2 => Just(Op::EnterContinuousTimeMode),
        1 => Just(Op::CompletedIntegratorStep),
        2 => value().prop_map(Op::SetTime),
        2 => prop_oneof![
            3 => prop::collection::vec(-1e-3..1e-3f64, n_states()..=n_states()),
            1 => prop::collection::vec(value(), 0..20),
        ].prop_map(Op::SetStates),
        3 => (0..4u8, prop_oneof![3 => Just(n_states()), 1 => Just(n_indicators()), 1 => 0..20usize])
            .prop_map(|(w, n)| Op::GetVector(w, n)),
    ]
}

fn apply(inst: &Inst, op: &Op, states: &mut [fmi2FMUstate; 3]) -> fmi2Status {
    let f = &inst.fmu.f;
    let c = inst.c;
    // SAFETY: the FMI 2.0 functions of the loaded FMU with a live instance; pointer arguments are
    // live locals (fuzzed bytes go in as a slice with its length).
    unsafe {
        match *op {
            Op::SetReal(r, v) => (f.fmi2SetReal)(c, &r, 1, &v),
            Op::SetInteger(r, v) => (f.fmi2SetInteger)(c, &r, 1, &v),
            Op::SetBoolean(r, v) => (f.fmi2SetBoolean)(c, &r, 1, &v),
            Op::Get(ty, ref vrs) => {
                let n = vrs.len();
                match ty {
                    0 => (f.fmi2GetReal)(c, vrs.as_ptr(), n, vec![0.0; n].as_mut_ptr()),
                    1 => (f.fmi2GetInteger)(c, vrs.as_ptr(), n, vec![0; n].as_mut_ptr()),
                    _ => (f.fmi2GetBoolean)(c, vrs.as_ptr(), n, vec![0; n].as_mut_ptr()),
                }
            }
            Op::Setup(td, tol, start, sd, stop) => {
                (f.fmi2SetupExperiment)(c, td as i32, tol, start, sd as i32, stop)
            }
            Op::Enter => (f.fmi2EnterInitializationMode)(c),
            Op::Exit => (f.fmi2ExitInitializationMode)(c),
            Op::Terminate => (f.fmi2Terminate)(c),
            Op::Reset => (f.fmi2Reset)(c),
            Op::DoStep(at_time, t, h) => {
                let mut now = t;
                if at_time {
                    (f.fmi2GetRealStatus)(c, fmi2LastSuccessfulTime, &mut now);
                }
                (f.fmi2DoStep)(c, now, h, fmi2True)
            }
            Op::CancelStep => (f.fmi2CancelStep)(c),
            Op::GetState(k) => (f.fmi2GetFMUstate)(c, &mut states[k]),
            Op::SetState(k) => (f.fmi2SetFMUstate)(c, states[k]),
            Op::FreeState(k) => (f.fmi2FreeFMUstate)(c, &mut states[k]),
            Op::RoundTrip(k) => {
                let mut size = 0;
                let s = (f.fmi2SerializedFMUstateSize)(c, states[k], &mut size);
                if s != OK {
                    return s;
                }
                let mut buf = vec![0 as fmi2Byte; size];
                let s = (f.fmi2SerializeFMUstate)(c, states[k], buf.as_mut_ptr(), size);
                if s != OK {
                    return s;
                }
                (f.fmi2DeSerializeFMUstate)(c, buf.as_ptr(), size, &mut states[k])
            }
            Op::Status(which, kind) => match which {
                0 => (f.fmi2GetStatus)(c, kind, &mut 0),
                1 => (f.fmi2GetRealStatus)(c, kind, &mut 0.0),
                2 => (f.fmi2GetIntegerStatus)(c, kind, &mut 0),
                3 => (f.fmi2GetBooleanStatus)(c, kind, &mut 0),
                _ => (f.fmi2GetStringStatus)(c, kind, &mut std::ptr::null()),
            },
            Op::EnterEventMode => (f.fmi2EnterEventMode)(c),
            Op::NewDiscreteStates => (f.fmi2NewDiscreteStates)(c, &mut fmi2EventInfo::default()),
            Op::EnterContinuousTimeMode => (f.fmi2EnterContinuousTimeMode)(c),
            Op::CompletedIntegratorStep => {
                (f.fmi2CompletedIntegratorStep)(c, fmi2True, &mut 0, &mut 0)
            }
            Op::SetTime(t) => (f.fmi2SetTime)(c, t),
            Op::SetStates(ref x) => (f.fmi2SetContinuousStates)(c, x.as_ptr(), x.len()),
            Op::GetVector(which, n) => {
                let mut out = vec![0.0; n];
                let p = out.as_mut_ptr();
                match which {
                    0 => (f.fmi2GetDerivatives)(c, p, n),
                    1 => (f.fmi2GetEventIndicators)(c, p, n),
                    2 => (f.fmi2GetContinuousStates)(c, p, n),
                    _ => (f.fmi2GetNominalsOfContinuousStates)(c, p, n),
                }
            }
        }
    }
}

#[test]
fn random_call_sequences_never_crash_hang_or_panic() {
    let fmu = Fmu::load();
    let case = (0..3u8, any::<bool>(), prop::collection::vec(op(), 1..40));
    let calls = std::cell::Cell::new(0usize);
    let mut runner = runner(500);
    let result = runner.run(&case, |(start, exchange, ops)| {
        let ty = if exchange {
            fmi2ModelExchange
        } else {
            fmi2CoSimulation
        };
        let inst = fmu
            .try_instance("fuzz", ty, &guid(), start == 2)
            .expect("an instance");
        cheap(&inst);
        if start >= 1 {
            inst.initialize(None);
        }
        let mut states = [null_mut(); 3];
        for op in &ops {
            let s = apply(&inst, op, &mut states);
            calls.set(calls.get() + 1);
            check(&inst, s, &format!("{op:?}"))?;
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    fresh_instance_works(&fmu);
    println!(
        "call-sequence fuzz cases run: {} ({} calls)",
        runner.config().cases,
        calls.get()
    );
}

/// A restored FMU state must be one the FMU could have reached: re-framed (valid checksums)
/// states whose time lies after their own stop time, or that were saved in state error, are
/// refused with a message, and the instance works on.
#[test]
fn restored_states_must_be_ones_the_fmu_could_have_reached() {
    let fmu = Fmu::load();
    let inst = fmu.instance("reachable", false);
    cheap(&inst);
    inst.initialize(Some(1e-4));
    assert_eq!(
        (inst.do_step(0.0, 2e-5), inst.do_step(2e-5, 2e-5)),
        (OK, OK)
    );
    let mut saved = std::ptr::null_mut();
    assert_eq!(inst.get_state(&mut saved), OK);
    let bytes = inst.serialize(saved);
    // The frame's 20 bytes and the GUID hash (8), then the body: mode (1 byte), start (8), stop
    // (flag, 8), tolerance (flag, 8), time (8), last successful time (8).
    let (mode_at, stop_at) = (28, 38);
    assert_eq!(bytes[mode_at], 2, "stepComplete");
    assert_eq!(
        f64::from_le_bytes(bytes[stop_at..stop_at + 8].try_into().unwrap()),
        1e-4
    );
    let mut beyond = bytes.clone();
    beyond[stop_at..stop_at + 8].copy_from_slice(&1e-5f64.to_le_bytes());
    reframe(&mut beyond);
    let (s, _) = inst.deserialize(&beyond);
    assert_eq!(s, ERROR);
    assert!(inst.logged(&["fmi2DeSerializeFMUstate", "time after the stop time"]));
    let mut error = bytes.clone();
    error[mode_at] = 7;
    reframe(&mut error);
    let (s, state) = inst.deserialize(&error);
    assert_eq!(s, OK, "{:?}", inst.log.messages());
    assert_eq!(inst.set_state(state), ERROR);
    assert!(inst.logged(&["fmi2SetFMUstate", "saved in state error"]));
    // Unchanged and working: the genuine state restores and the run goes on.
    assert_eq!(inst.set_state(saved), OK);
    assert_eq!(inst.do_step(4e-5, 2e-5), OK);
}

/// Model Exchange may pass the stop time (CVode evaluates beyond the end of an interval and
/// interpolates back): fmi2SetTime there is accepted, and a state saved there restores.
#[test]
fn a_model_exchange_state_after_the_stop_time_is_one_the_fmu_reaches() {
    let fmu = Fmu::load();
    let inst = fmu.exchange_instance("beyond");
    cheap(&inst);
    inst.initialize(Some(1e-4));
    assert_eq!(inst.enter_continuous(), OK);
    assert_eq!(inst.set_time(1.5e-4), OK, "{:?}", inst.log.messages());
    let mut saved = std::ptr::null_mut();
    assert_eq!(inst.get_state(&mut saved), OK);
    let (s, copy) = inst.deserialize(&inst.serialize(saved));
    assert_eq!(s, OK, "{:?}", inst.log.messages());
    assert_eq!(inst.set_state(copy), OK, "{:?}", inst.log.messages());
}
