//! The gear FMU's own experiment as an importer runs it, without the C ABI: the model the
//! FMU's `fmi2ExitInitializationMode` builds ([`GearFmu`] through [`FmuModel`]), stepped with
//! `fmi2DoStep`'s rule from one communication point to the next, and recorded at every output
//! interval as fmpy's `simulate_fmu` and fmusim do: an fmusim-style CSV (`time` and the FMU's
//! variable names, values in SI), whose numbers compare with theirs directly.
//!
//! Communication points are n·H from 0, the last one clipped to the stop time T (fmpy's rule
//! for an FMU that can handle a variable communication step size); a step ending within
//! rounding of T ends at T, as the FMU clamps it.

use super::checkpoint::temporary_name;
use crate::params::Params;
use crate::simulation::fmu::{GearFmu, GearFmuError};
use crate::simulation::variables::{by_name, variables, Variable};
use crate::variables::{Access, Causality};
use beveloid_fmi::fmi::model_description::format_real;
use beveloid_fmi::fmi::{FmuModel, StepError};
use std::io::Write;
use std::path::{Path, PathBuf};

/// Why a recording is refused or fails ([`recorded`], [`communication_points`],
/// [`record_csv`]).
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    /// A variable the model keeps to itself (a state, derivative, event indicator).
    #[error(
        "{name}: a local variable of the model (states, derivatives, event indicators) is \
         not recorded; record outputs or parameters"
    )]
    LocalVariable {
        /// The name given.
        name: String,
    },
    /// No variable has this name (the message suggests the nearest names).
    #[error("{name}: no such variable{}", super::values::did_you_mean_any(.name))]
    Unknown {
        /// The name given.
        name: String,
    },
    /// A stop time that is not above 0 and finite.
    #[error("--stop-time {stop}: must be above 0 and finite")]
    StopTime {
        /// The stop time (s).
        stop: f64,
    },
    /// An output interval that is not above 0 and finite.
    #[error("--output-interval {interval}: must be above 0 and finite")]
    OutputInterval {
        /// The interval (s).
        interval: f64,
    },
    /// More rows than [`MAX_ROWS`].
    #[error("--stop-time {stop} / --output-interval {interval}: more than {MAX_ROWS:e} rows")]
    TooManyRows {
        /// The stop time (s).
        stop: f64,
        /// The interval (s).
        interval: f64,
    },
    /// The parameters give no model.
    #[error(transparent)]
    Model(#[from] GearFmuError),
    /// A step of the model failed.
    #[error("the step from t = {time} s to {t_end} s failed: {error}")]
    Step {
        /// Where the step started (s).
        time: f64,
        /// Where it was to end (s).
        t_end: f64,
        /// The model's error.
        #[source]
        error: StepError,
    },
    /// The file or its folder cannot be written.
    #[error("{}: {error}", .path.display())]
    Io {
        /// The file or folder.
        path: PathBuf,
        /// The system's error.
        #[source]
        error: std::io::Error,
    },
}

/// Most rows of one recording (communication points): beyond them the file would take
/// gigabytes.
pub const MAX_ROWS: f64 = 1e7;

/// fmpy's `isclose` of communication times (relative 1e-9).
fn is_close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs())
}

/// The variables a recording can hold (outputs by default): any output or parameter of the
/// table by name; an unknown name gets the nearest names.
pub fn recorded(names: &[String]) -> Result<Vec<&'static Variable>, RecordError> {
    if names.is_empty() {
        return Ok(variables()
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .collect());
    }
    names
        .iter()
        .map(|n| match by_name(n) {
            Some((_, v)) if matches!(v.access, Access::Output { .. } | Access::Param { .. }) => {
                Ok(v)
            }
            Some(_) => Err(RecordError::LocalVariable { name: n.clone() }),
            None => Err(RecordError::Unknown { name: n.clone() }),
        })
        .collect()
}

/// The communication points 0, H, 2H, ... up to `stop` (the last clipped to it), as fmpy
/// computes them.
pub fn communication_points(stop: f64, interval: f64) -> Result<Vec<f64>, RecordError> {
    if !(stop.is_finite() && stop > 0.0) {
        return Err(RecordError::StopTime { stop });
    }
    if !(interval.is_finite() && interval > 0.0) {
        return Err(RecordError::OutputInterval { interval });
    }
    if stop / interval > MAX_ROWS {
        return Err(RecordError::TooManyRows { stop, interval });
    }
    let mut points = vec![0.0];
    let (mut time, mut n) = (0.0, 0u64);
    while !(time > stop || is_close(time, stop)) {
        let regular = (n + 1) as f64 * interval;
        let next = if regular > stop && !is_close(regular, stop) {
            stop
        } else {
            regular
        };
        points.push(next);
        time = next;
        if is_close(time, regular) {
            n += 1;
        }
    }
    Ok(points)
}

/// The value of `var` in the model's current state.
fn value(var: &Variable, fmu: &GearFmu, outputs: &crate::dynamics::Outputs) -> f64 {
    match var.access {
        Access::Output { get, .. } => get(outputs),
        Access::Param { get, .. } => get(fmu.params()),
        _ => f64::NAN,
    }
}

/// Runs the FMU's model from 0 to `stop` and writes the CSV at `path` (its folder made if
/// missing; through a temporary file renamed into place: a failed run leaves no file): a
/// header `time,NAME,...` and one row per communication point ([`communication_points`]),
/// every value in its shortest form that reads back to the same double. Returns the number of
/// rows.
pub fn record_csv(
    params: Params,
    stop: f64,
    interval: f64,
    vars: &[&'static Variable],
    path: &Path,
) -> Result<usize, RecordError> {
    let points = communication_points(stop, interval)?;
    let mut fmu = GearFmu::exit_initialization(params, 0.0, Some(stop))?;
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|error| RecordError::Io {
            path: dir.to_path_buf(),
            error,
        })?;
    }
    let tmp = temporary_name(path);
    let io = |error: std::io::Error| RecordError::Io {
        path: path.to_path_buf(),
        error,
    };
    let result = (|| {
        let mut w = std::io::BufWriter::new(std::fs::File::create(&tmp).map_err(io)?);
        let names: Vec<&str> = vars.iter().map(|v| v.name).collect();
        writeln!(w, "time,{}", names.join(",")).map_err(io)?;
        let mut row = |t: f64, fmu: &GearFmu| -> Result<(), RecordError> {
            let o = fmu.outputs();
            let cells: Vec<String> = vars
                .iter()
                .map(|v| format_real(value(v, fmu, &o)))
                .collect();
            writeln!(w, "{},{}", format_real(t), cells.join(",")).map_err(io)
        };
        row(points[0], &fmu)?;
        for pair in points.windows(2) {
            let (time, next) = (pair[0], pair[1]);
            // fmi2DoStep(time, next - time): the FMU steps to time + h, clamped to stopTime.
            let t_end = (time + (next - time)).min(stop);
            fmu.do_step(t_end)
                .map_err(|error| RecordError::Step { time, t_end, error })?;
            row(next, &fmu)?;
        }
        w.into_inner()
            .map_err(|e| io(e.into_error()))?
            .sync_all()
            .map_err(io)?;
        std::fs::rename(&tmp, path).map_err(io)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.map(|()| points.len())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn communication_points_follow_fmpy() {
        assert_eq!(communication_points(1e-3, 2.5e-4).unwrap().len(), 5);
        // A stop time off the grid is the last point.
        let p = communication_points(1e-3, 3e-4).unwrap();
        assert_eq!(p.len(), 5);
        assert_eq!(*p.last().unwrap(), 1e-3);
        assert_eq!(p[3], 3.0 * 3e-4);
        // 0.1 / 1e-2 is not a whole number of doubles: the grid still ends at the stop time.
        let p = communication_points(0.1, 1e-2).unwrap();
        assert_eq!(p.len(), 11);
        assert!(is_close(*p.last().unwrap(), 0.1));
        assert!(communication_points(1.0, 0.0).is_err());
        assert!(communication_points(-1.0, 1e-3).is_err());
        assert!(communication_points(1e3, 1e-6).is_err());
    }

    #[test]
    fn recorded_names_are_outputs_or_parameters() {
        let all = recorded(&[]).unwrap();
        assert!(all.iter().all(|v| v.causality == Causality::Output));
        assert!(all.iter().any(|v| v.name == "mesh.dte"));
        let two = recorded(&["mesh.dte".into(), "pinion.Ra".into()]).unwrap();
        assert_eq!(two.len(), 2);
        let e = recorded(&["mesh.dtee".into()]).unwrap_err();
        assert!(
            matches!(&e, RecordError::Unknown { name } if name == "mesh.dtee"),
            "{e:?}"
        );
        assert!(e.to_string().contains("did you mean mesh.dte"), "{e}");
        let e = recorded(&["mesh.dtee".into()]).unwrap_err();
        assert!(
            matches!(&e, RecordError::Unknown { name } if name == "mesh.dtee"),
            "{e:?}"
        );
        let e = communication_points(1e3, 1e-6).unwrap_err();
        assert!(
            matches!(e, RecordError::TooManyRows { stop, interval } if (stop, interval) == (1e3, 1e-6)),
            "{e:?}"
        );
        assert_eq!(
            e.to_string(),
            "--stop-time 1000 / --output-interval 0.000001: more than 1e7 rows"
        );
    }
}
