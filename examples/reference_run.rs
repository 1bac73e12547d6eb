//! The experiment fmpy's `simulate_fmu` runs on the FMU, done with `Simulation` called directly;
//! prints a CSV (time and every output) for `tests/python/test_fmu.py` to compare with.
//!
//! ```text
//! reference_run --stop 0.01 --interval 1e-4 [--start 0] [--tolerance 1e-7]
//!               [--set name=value]... [--input name=t0:v0,t1:v1,...]
//! ```
//! Communication points are start + n·interval, the last one clipped to the stop time (fmpy's
//! rule for `canHandleVariableCommunicationStepSize`); the input is interpolated linearly at the
//! start of each step as fmpy does, and held outside the table.

use beveloid::dynamics::Inputs;
use beveloid::params::Params;
use beveloid::simulation::variables::{set_by_name, variables};
use beveloid::simulation::Simulation;
use beveloid::variables::{Access, Causality};

/// fmpy's interpolation of a continuous input (no repeated times).
fn interpolate(table: &[(f64, f64)], time: f64) -> f64 {
    let i0 = table.partition_point(|&(t, _)| t < time);
    if i0 == 0 {
        return table[0].1;
    }
    if i0 == table.len() {
        return table[i0 - 1].1;
    }
    let ((t0, v0), (t1, v1)) = (table[i0 - 1], table[i0]);
    let w0 = (t1 - time) / (t1 - t0);
    w0 * v0 + (1.0 - w0) * v1
}

fn is_close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs())
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (mut start, mut stop, mut interval, mut tolerance) = (0.0, f64::NAN, f64::NAN, None);
    let mut params = Params::default();
    let mut input: Option<(String, Vec<(f64, f64)>)> = None;
    let mut explicit: Vec<String> = Vec::new();
    let num = |s: &str| s.parse::<f64>().map_err(|e| format!("{s}: {e}"));
    let mut it = args.iter();
    while let Some(flag) = it.next() {
        let value = it.next().ok_or(format!("{flag} needs a value"))?;
        match flag.as_str() {
            "--start" => start = num(value)?,
            "--stop" => stop = num(value)?,
            "--interval" => interval = num(value)?,
            "--tolerance" => tolerance = Some(num(value)?),
            "--set" | "--input" => {
                let (name, v) = value
                    .split_once('=')
                    .ok_or(format!("{value}: name=value"))?;
                if flag == "--set" {
                    set_by_name(&mut params, name, num(v)?).map_err(|e| e.to_string())?;
                    explicit.push(name.to_string());
                } else {
                    let mut table = Vec::new();
                    for pair in v.split(',') {
                        let (t, x) = pair.split_once(':').ok_or(format!("{pair}: t:v"))?;
                        table.push((num(t)?, num(x)?));
                    }
                    input = Some((name.to_string(), table));
                }
            }
            other => return Err(format!("unknown option {other}")),
        }
    }
    // As the FMU applies the experiment's tolerance: to the final parameters, rel_tol = tol and
    // abs_tol = tol · L_tol of the pair, either one set explicitly kept.
    if let Some(tol) = tolerance {
        let abs_tol = tol * params.tolerance_length();
        for (name, value) in [("solver.rel_tol", tol), ("solver.abs_tol", abs_tol)] {
            if !explicit.iter().any(|e| e == name) {
                set_by_name(&mut params, name, value).map_err(|e| e.to_string())?;
            }
        }
    }
    let apply = |params: &mut Params, time: f64| -> Result<(), String> {
        if let Some((name, table)) = &input {
            set_by_name(params, name, interpolate(table, time)).map_err(|e| e.to_string())?;
        }
        Ok(())
    };
    apply(&mut params, start)?;
    let mut sim = Simulation::with_start_time(params.clone(), start).map_err(|e| e.to_string())?;
    sim.set_time_limit(stop);
    let outputs: Vec<_> = variables()
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    let names: Vec<&str> = outputs.iter().map(|v| v.name).collect();
    println!("time,{}", names.join(","));
    let print = |t: f64, sim: &Simulation| {
        let o = sim.outputs();
        let row: Vec<String> = outputs
            .iter()
            .map(|v| match v.access {
                Access::Output { get, .. } => format!("{:e}", get(&o)),
                _ => String::new(),
            })
            .collect();
        println!("{t:e},{}", row.join(","));
    };
    print(start, &sim);
    let (mut time, mut n) = (start, 0u64);
    while !(time > stop || is_close(time, stop)) {
        let regular = start + (n + 1) as f64 * interval;
        let mut next = regular;
        if next > stop && !is_close(next, stop) {
            next = stop;
        }
        apply(&mut params, time)?;
        let inputs = Inputs {
            drive_torque: params.operating.drive_torque,
            load_torque: params.operating.load_torque,
        };
        sim.set_inputs(inputs).map_err(|e| e.to_string())?;
        // The FMU clamps a step ending within rounding of the stop time to the stop time.
        sim.advance_to((time + (next - time)).min(stop))
            .map_err(|e| e.to_string())?;
        time = next;
        print(time, &sim);
        if is_close(time, regular) {
            n += 1;
        }
    }
    Ok(())
}
