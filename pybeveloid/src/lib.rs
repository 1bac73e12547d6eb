//! `beveloid._core`: the Rust half of the Python package `beveloid`. Thin wrappers over
//! `beveloid::analysis::study`, the functions the `beveloid` command line runs, so the
//! package gives the command line's numbers bit for bit. Parameters travel as the JSON of
//! `Params` (serde_json with exact float round trips), sweep points as the command line's
//! point records (JSON text); the pure-Python half (`python/beveloid/`) makes DataFrames of
//! them and spreads sweeps over Dask. Every long computation releases the GIL.

use beveloid::analysis::checkpoint::{write_atomic, Checkpoint as RustCheckpoint, Existing};
use beveloid::analysis::export::{self, Column, Table};
use beveloid::analysis::limits;
use beveloid::analysis::study::{self, RunOptions};
use beveloid::analysis::sweep::par_map;
use beveloid::analysis::{ensemble, values, Axis};
use beveloid::params::Params;
use beveloid::simulation::variables::{initialization_warnings, set_by_name, validate, variables};
use beveloid::variables::{Access, VarType};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::collections::BTreeMap;
use std::path::PathBuf;

/// A `ValueError` with the message of `e` (a typed error of the library, or a text): bad input.
fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// A `RuntimeError` with the message of `e`: a run that failed (the solver, the file system).
fn runtime_error(e: impl std::fmt::Display) -> PyErr {
    PyRuntimeError::new_err(e.to_string())
}

fn params_of(json: &str) -> PyResult<Params> {
    serde_json::from_str(json).map_err(|e| PyValueError::new_err(format!("parameters: {e}")))
}

/// A sweep axis as Python sees it: (linked names, values in SI units).
type PyAxis = (Vec<String>, Vec<f64>);

/// The run options as (transient, periods, max_period, rel_tol).
type Run = (usize, usize, usize, f64);

/// The run options, checked against the command line's limits (`analysis::limits`).
fn run_of((transient, periods, max_period, rel_tol): Run) -> PyResult<RunOptions> {
    limits::run(transient as u64, periods as u64, max_period as u64, rel_tol)
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    Ok(RunOptions {
        transient,
        periods,
        max_period,
        rel_tol,
    })
}

fn axis_of((names, values): PyAxis) -> Axis {
    Axis { names, values }
}

fn table<'py>(py: Python<'py>, t: &Table) -> PyResult<Bound<'py, PyList>> {
    let out = PyList::empty(py);
    for (name, col) in &t.columns {
        let values = match col {
            Column::Float(v) => PyList::new(py, v)?,
            Column::Int(v) => PyList::new(py, v)?,
        };
        out.append((*name, values))?;
    }
    Ok(out)
}

/// A value given from Python for a parameter: a number (SI units, checked as the FMU checks a
/// value set through `fmi2SetReal`/`fmi2SetInteger`, with the FMU's message) or a text (a
/// number with a display unit, `true`/`false`, read as `--set` reads it).
#[derive(FromPyObject)]
enum Given {
    /// A number in SI units.
    Number(f64),
    /// A text: a number with an optional display unit, or a boolean.
    Text(String),
}

/// Sets one parameter from Python: an unknown name gets the command line's "did you mean", a
/// bad number the FMU's own message (`drive.torque = NaN: must be finite, allowed [..]`).
fn set_given(p: &mut Params, name: &str, value: &Given) -> PyResult<()> {
    let var = values::parameter(name).map_err(value_error)?;
    let v = match value {
        Given::Number(x) => *x,
        Given::Text(t) => values::parse_value(var, t).map_err(value_error)?,
    };
    set_by_name(p, var.name, v).map_err(value_error)
}

/// Loads parameters: the defaults, then the parameter file at `params_file` (TOML or JSON) if
/// given, then each `(name, value)` of `entries` in order (a number in SI units or a text with
/// a unit), then the `name=value` assignments; validated as the FMU validates them. Returns the
/// parameters' JSON.
#[pyfunction]
#[pyo3(signature = (params_file, entries, assignments))]
fn load_params(
    params_file: Option<PathBuf>,
    entries: Vec<(String, Given)>,
    assignments: Vec<String>,
) -> PyResult<String> {
    let mut p = Params::default();
    if let Some(path) = &params_file {
        let table = study::read_params_file(path).map_err(value_error)?;
        values::apply_file(&mut p, &table, &path.display().to_string()).map_err(value_error)?;
    }
    for (name, value) in &entries {
        set_given(&mut p, name, value)?;
    }
    for a in &assignments {
        values::apply_assignment(&mut p, a).map_err(value_error)?;
    }
    validate(&p).map_err(value_error)?;
    serde_json::to_string(&p).map_err(|e| PyRuntimeError::new_err(e.to_string()))
}

/// The settable parameters and inputs of a parameter set by the FMU's variable names, in the
/// variable table's order, with their values in SI units (`float`; `int` for Integer variables,
/// `bool` for Boolean ones): what `load_params` takes back unchanged.
#[pyfunction]
fn parameter_values<'py>(py: Python<'py>, params_json: &str) -> PyResult<Bound<'py, PyDict>> {
    let p = params_of(params_json)?;
    let out = PyDict::new(py);
    for var in variables() {
        if let Access::Param { get, .. } = var.access {
            let v = get(&p);
            match var.ty {
                VarType::Real => out.set_item(var.name, v)?,
                VarType::Integer => out.set_item(var.name, v as i64)?,
                VarType::Boolean => out.set_item(var.name, v != 0.0)?,
            }
        }
    }
    Ok(out)
}

/// The calculated parameters of a parameter set by the FMU's variable names, in SI units: the
/// bodies in use (`pinion.body_mass`, `pinion.body_inertia`, `gear.body_mass`,
/// `gear.body_inertia`), as the FMU reports them after initialization.
#[pyfunction]
fn calculated_values<'py>(py: Python<'py>, params_json: &str) -> PyResult<Bound<'py, PyDict>> {
    let p = params_of(params_json)?;
    let out = PyDict::new(py);
    for var in variables() {
        if let Access::Calculated { get } = var.access {
            out.set_item(var.name, get(&p))?;
        }
    }
    Ok(out)
}

/// The warnings the FMU logs at initialization for this parameter set (unbalanced input torques
/// in the nominal-speed mode, an absolute tolerance looser than the relative one asks for), one
/// per line, or None.
#[pyfunction]
fn initialization_warning(params_json: &str) -> PyResult<Option<String>> {
    let warnings = initialization_warnings(&params_of(params_json)?);
    Ok((!warnings.is_empty()).then(|| warnings.join("\n")))
}

/// Simulates one operating point as `beveloid simulate` does: returns a dict with the tables
/// `time_series`, `poincare` and `spectrum` (lists of (column, values), the columns of the
/// command line's CSVs), `classification` (dict), `description` and `mesh_frequency_hz`.
#[pyfunction]
fn simulate<'py>(
    py: Python<'py>,
    params_json: &str,
    run: Run,
    samples_per_period: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let p = params_of(params_json)?;
    let run = run_of(run)?;
    limits::samples(run.periods as u64, samples_per_period as u64)
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    let s = py
        .detach(|| study::simulate(&p, &run, samples_per_period))
        .map_err(runtime_error)?;
    let out = PyDict::new(py);
    out.set_item(
        "time_series",
        table(py, &export::time_series_table(&s.record))?,
    )?;
    out.set_item(
        "poincare",
        table(py, &export::poincare_table(&s.poincare.points))?,
    )?;
    out.set_item("spectrum", table(py, &export::spectrum_table(&s.spectrum))?)?;
    let c = &s.classification;
    let cls = PyDict::new(py);
    cls.set_item("motion", c.motion.label())?;
    cls.set_item("code", c.motion.code())?;
    cls.set_item("clusters", c.clusters)?;
    cls.set_item("k", c.k)?;
    cls.set_item("mismatch", c.mismatch)?;
    cls.set_item("uncertain", c.doubt.map(|d| d.to_string()))?;
    cls.set_item("confirmed", c.confirmed)?;
    out.set_item("classification", cls)?;
    out.set_item("description", c.describe())?;
    out.set_item("mesh_frequency_hz", s.record.mesh_frequency())?;
    out.set_item("loss_of_contact_samples", s.record.loss_of_contact())?;
    Ok(out)
}

/// Classifies one operating point as `beveloid classify` does; returns the JSON of
/// `classify.json`.
#[pyfunction]
fn classify(
    py: Python<'_>,
    params_json: &str,
    run: Run,
    lyapunov: bool,
    d0: f64,
) -> PyResult<String> {
    let p = params_of(params_json)?;
    let run = run_of(run)?;
    limits::D0
        .check("d0", d0)
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    let (json, _) = py
        .detach(|| study::classify_report(&p, &run, lyapunov, d0))
        .map_err(runtime_error)?;
    serde_json::to_string_pretty(&json).map_err(|e| PyRuntimeError::new_err(e.to_string()))
}

/// A sweep axis `(names, values)` from linked names and `steps` values from `start` to `stop`
/// (SI, or with a display unit), as the command line's `--from/--to/--steps`.
#[pyfunction]
fn axis(names: &str, start: &str, stop: &str, steps: usize) -> PyResult<PyAxis> {
    limits::count("steps", steps as u64, 1, limits::POINTS)
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    let a = study::axis(names, start, stop, steps).map_err(value_error)?;
    Ok((a.names, a.values))
}

/// A sweep axis `(names, values)` over given values (SI floats, or strings with a unit).
#[pyfunction]
fn axis_of_values(names: &str, values: Vec<String>) -> PyResult<PyAxis> {
    let linked = beveloid::analysis::values::linked_names(names).map_err(value_error)?;
    let var = beveloid::analysis::values::parameter(&linked[0]).map_err(value_error)?;
    let parsed = values
        .iter()
        .map(|v| beveloid::analysis::values::parse_value(var, v))
        .collect::<Result<Vec<f64>, _>>()
        .map_err(value_error)?;
    let a = study::axis_of_values(names, parsed).map_err(value_error)?;
    Ok((a.names, a.values))
}

/// `(label, display unit, CSV unit, SI → display factor)` of an axis.
#[pyfunction]
fn axis_label(ax: PyAxis) -> (String, String, String, f64) {
    let (label, unit, factor) = study::axis_label(&axis_of(ax));
    let csv = study::csv_unit(&unit);
    (label, unit, csv, factor)
}

/// The manifest of a sweep ("sweep" with one axis, "sweep2d" with two), byte for byte the
/// command line's: a sweep kept in a directory resumes from either front end.
/// `seeds`: the realizations of an ensemble (None: one run per grid point).
#[pyfunction]
#[pyo3(signature = (command, params_json, axes, run, lyapunov, seeds = None))]
fn manifest(
    command: &str,
    params_json: &str,
    axes: Vec<PyAxis>,
    run: Run,
    lyapunov: bool,
    seeds: Option<Vec<u64>>,
) -> PyResult<String> {
    let p = params_of(params_json)?;
    let axes: Vec<Axis> = axes.into_iter().map(axis_of).collect();
    let refs: Vec<&Axis> = axes.iter().collect();
    Ok(study::manifest(
        command,
        &p,
        &refs,
        &run_of(run)?,
        lyapunov,
        seeds.as_deref(),
    ))
}

/// The seeds of the command line's `--seeds` text (`A..B` or a list), checked as it checks
/// them.
#[pyfunction]
fn parse_seeds(text: &str) -> PyResult<Vec<u64>> {
    ensemble::parse_seeds(text, limits::POINTS as usize)
        .map_err(|e| value_error(e.to_string().replace("--seeds ", "seeds ")))
}

/// `regime_probability.csv` of an ensemble from its point records in order (JSON texts), `per`
/// realizations per grid point, for a sweep (one axis) or a regime map (two), byte for byte the
/// command line's.
#[pyfunction]
fn regime_probability(records: Vec<String>, per: usize, axes: Vec<PyAxis>) -> PyResult<String> {
    let parsed = records
        .iter()
        .map(|r| serde_json::from_str(r))
        .collect::<Result<Vec<serde_json::Value>, _>>()
        .map_err(|e| value_error(format!("point record: {e}")))?;
    let axes: Vec<Axis> = axes.into_iter().map(axis_of).collect();
    match axes.as_slice() {
        [a] => {
            let (_, unit, _) = study::axis_label(a);
            let u = study::csv_unit(&unit);
            Ok(study::regime_probability(
                &parsed,
                per,
                "classification",
                &format!("value_{u}"),
                1,
            ))
        }
        [a, b] => {
            let u = regime_units(a, b);
            Ok(study::regime_probability(
                &parsed,
                per,
                "regime",
                &format!("x_{},y_{}", u[0].0, u[1].0),
                2,
            ))
        }
        _ => Err(PyValueError::new_err("one or two axes")),
    }
}

/// The records (JSON text) of the points `indices` of a 1-D sweep, computed on `threads`
/// threads (0: one per core), in the order of `indices`.
/// With `seeds` (an ensemble) point i is grid value i / len(seeds) at seed
/// seeds[i % len(seeds)], as `beveloid sweep --seeds`.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
#[pyo3(signature = (params_json, ax, indices, run, lyapunov, threads, seeds = None))]
fn sweep_points(
    py: Python<'_>,
    params_json: &str,
    ax: PyAxis,
    indices: Vec<usize>,
    run: Run,
    lyapunov: bool,
    threads: usize,
    seeds: Option<Vec<u64>>,
) -> PyResult<Vec<String>> {
    let p = params_of(params_json)?;
    let ax = axis_of(ax);
    let per = seeds.as_ref().map_or(1, |s| s.len().max(1));
    if let Some(i) = indices.iter().find(|&&i| i >= ax.values.len() * per) {
        return Err(PyValueError::new_err(format!(
            "point {i} is not on the axis"
        )));
    }
    let opts = run_of(run)?.sweep_options(threads, lyapunov);
    let (_, unit, factor) = study::axis_label(&ax);
    Ok(py.detach(|| {
        par_map(&indices, threads, &|| {}, |&i| match &seeds {
            Some(s) => study::ensemble_sweep_record(&p, &ax, s, i, &opts, &unit, factor),
            None => study::sweep_record(&p, &ax, i, &opts, &unit, factor),
        })
    }))
}

/// The record of a 1-D sweep point that could not be run (its row says `message`).
#[pyfunction]
#[pyo3(signature = (ax, index, message, seeds = None))]
fn failed_sweep_record(
    ax: PyAxis,
    index: usize,
    message: &str,
    seeds: Option<Vec<u64>>,
) -> PyResult<String> {
    let ax = axis_of(ax);
    if let Some(s) = seeds.filter(|s| !s.is_empty()) {
        if index >= ax.values.len() * s.len() {
            return Err(PyValueError::new_err(format!(
                "point {index} is not in the ensemble"
            )));
        }
        let (_, unit, factor) = study::axis_label(&ax);
        return Ok(study::failed_ensemble_sweep_record(
            &ax, &s, index, message, &unit, factor,
        ));
    }
    let value = *ax
        .values
        .get(index)
        .ok_or_else(|| PyValueError::new_err(format!("point {index} is not on the axis")))?;
    let (_, unit, factor) = study::axis_label(&ax);
    Ok(study::failed_sweep_record(value, message, &unit, factor))
}

fn regime_units(ax: &Axis, ay: &Axis) -> [(String, f64); 2] {
    let (_, ux, fx) = study::axis_label(ax);
    let (_, uy, fy) = study::axis_label(ay);
    [(study::csv_unit(&ux), fx), (study::csv_unit(&uy), fy)]
}

/// The records (JSON text) of the cells `indices` of a regime map (row by row, x fastest).
/// With `seeds` (an ensemble) point k is cell k / len(seeds) at seed seeds[k % len(seeds)].
#[pyfunction]
#[pyo3(signature = (params_json, axes, indices, run, threads, seeds = None))]
fn regime_points(
    py: Python<'_>,
    params_json: &str,
    axes: (PyAxis, PyAxis),
    indices: Vec<usize>,
    run: Run,
    threads: usize,
    seeds: Option<Vec<u64>>,
) -> PyResult<Vec<String>> {
    let p = params_of(params_json)?;
    let (ax, ay) = (axis_of(axes.0), axis_of(axes.1));
    let per = seeds.as_ref().map_or(1, |s| s.len().max(1));
    let n = ax.values.len() * ay.values.len() * per;
    if let Some(i) = indices.iter().find(|&&i| i >= n) {
        return Err(PyValueError::new_err(format!("cell {i} is not on the map")));
    }
    let opts = run_of(run)?.sweep_options(threads, false);
    let u = regime_units(&ax, &ay);
    let units = [(u[0].0.as_str(), u[0].1), (u[1].0.as_str(), u[1].1)];
    Ok(py.detach(|| {
        par_map(&indices, threads, &|| {}, |&k| match &seeds {
            Some(s) => study::ensemble_regime_record(&p, (&ax, &ay), s, k, &opts, units),
            None => study::regime_record(&p, &ax, &ay, k, &opts, units),
        })
    }))
}

/// The record of a regime-map cell that could not be run (its row says `message`).
#[pyfunction]
#[pyo3(signature = (axes, index, message, seeds = None))]
fn failed_regime_record(
    axes: (PyAxis, PyAxis),
    index: usize,
    message: &str,
    seeds: Option<Vec<u64>>,
) -> PyResult<String> {
    let (ax, ay) = (axis_of(axes.0), axis_of(axes.1));
    if let Some(s) = seeds.filter(|s| !s.is_empty()) {
        if index >= ax.values.len() * ay.values.len() * s.len() {
            return Err(PyValueError::new_err(format!(
                "point {index} is not in the ensemble"
            )));
        }
        let u = regime_units(&ax, &ay);
        let units = [(u[0].0.as_str(), u[0].1), (u[1].0.as_str(), u[1].1)];
        return Ok(study::failed_ensemble_regime_record(
            (&ax, &ay),
            &s,
            index,
            message,
            units,
        ));
    }
    if index >= ax.values.len() * ay.values.len() {
        return Err(PyValueError::new_err(format!(
            "cell {index} is not on the map"
        )));
    }
    let (x, y) = study::regime_cell(&ax, &ay, index);
    let u = regime_units(&ax, &ay);
    let units = [(u[0].0.as_str(), u[0].1), (u[1].0.as_str(), u[1].1)];
    Ok(study::failed_regime_record(x, y, message, units))
}

/// CSV header lines (with the newline) of the command line's final files: `classification`
/// and `bifurcation` (for a sweep axis), `regime` (for two axes).
/// With `seeded` (an ensemble) each has the `seed` column after the grid columns.
#[pyfunction]
#[pyo3(signature = (axes, seeded = false))]
fn headers(axes: Vec<PyAxis>, seeded: bool) -> PyResult<BTreeMap<String, String>> {
    let axes: Vec<Axis> = axes.into_iter().map(axis_of).collect();
    let mut out = BTreeMap::new();
    match axes.as_slice() {
        [a] => {
            let (_, unit, _) = study::axis_label(a);
            let u = study::csv_unit(&unit);
            out.insert("classification".into(), export::classification_header(&u));
            out.insert("bifurcation".into(), export::bifurcation_header(&u));
        }
        [a, b] => {
            let u = regime_units(a, b);
            let units = [(u[0].0.as_str(), u[0].1), (u[1].0.as_str(), u[1].1)];
            out.insert("regime".into(), export::regime_header(units));
        }
        _ => return Err(PyValueError::new_err("one or two axes")),
    }
    if seeded {
        let after = axes.len();
        for v in out.values_mut() {
            *v = export::insert_field(v, after, "seed");
        }
    }
    Ok(out)
}

/// Writes `text` to `path` atomically (temporary file, flushed, renamed into place).
#[pyfunction]
fn write_file(path: PathBuf, text: &str) -> PyResult<()> {
    write_atomic(&path, text.as_bytes())
        .map_err(|e| PyRuntimeError::new_err(format!("{}: {e}", path.display())))
}

/// The points of a sweep kept in `out/.sweep` (the command line's layout: a manifest and one
/// file per finished point), so that an interrupted sweep resumes.
#[pyclass(module = "beveloid._core")]
struct Checkpoint {
    inner: Option<RustCheckpoint>,
    out: PathBuf,
}

#[pymethods]
impl Checkpoint {
    /// Opens `out/.sweep` (see `analysis::checkpoint::Checkpoint::open`) as the command line
    /// does: with a checkpoint of another run in `out`, `resume=True` continues it (same
    /// manifest), `restart=True` discards it, neither raises `ValueError` (naming --resume and
    /// --restart) and leaves it untouched; both at once is a `ValueError`. Returns the
    /// checkpoint and the records of the points already finished, by index.
    #[staticmethod]
    #[pyo3(signature = (out, manifest, resume = false, restart = false))]
    fn open(
        out: PathBuf,
        manifest: &str,
        resume: bool,
        restart: bool,
    ) -> PyResult<(Checkpoint, BTreeMap<usize, String>)> {
        let existing = Existing::from_flags(resume, restart).map_err(value_error)?;
        std::fs::create_dir_all(&out)
            .map_err(|e| PyRuntimeError::new_err(format!("{}: {e}", out.display())))?;
        // The command line's flags as this function's keywords.
        let (ck, done) = RustCheckpoint::open(&out, manifest, existing).map_err(|e| {
            value_error(
                e.to_string()
                    .replace("--resume", "resume=True")
                    .replace("--restart", "restart=True")
                    .replace("--out", "out"),
            )
        })?;
        Ok((
            Checkpoint {
                inner: Some(ck),
                out,
            },
            done,
        ))
    }

    /// Keeps the record of point `index`.
    fn record(&self, index: usize, text: &str) -> PyResult<()> {
        let ck = self
            .inner
            .as_ref()
            .ok_or_else(|| PyRuntimeError::new_err("the checkpoint was removed"))?;
        ck.record(index, text).map_err(|e| {
            PyRuntimeError::new_err(format!(
                "{}: cannot keep point {index}: {e}",
                self.out.display()
            ))
        })
    }

    /// Removes the kept points (once the final files are written).
    fn remove(&mut self) -> PyResult<()> {
        match self.inner.take() {
            Some(ck) => ck
                .remove()
                .map_err(|e| PyRuntimeError::new_err(format!("{}: {e}", self.out.display()))),
            None => Ok(()),
        }
    }
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    // The command line's limits (`analysis::limits`), for the checks made in Python.
    let lim = PyDict::new(m.py());
    for (name, value) in limits::ALL {
        lim.set_item(name, value)?;
    }
    m.add("LIMITS", lim)?;
    m.add_function(wrap_pyfunction!(load_params, m)?)?;
    m.add_function(wrap_pyfunction!(parameter_values, m)?)?;
    m.add_function(wrap_pyfunction!(calculated_values, m)?)?;
    m.add_function(wrap_pyfunction!(initialization_warning, m)?)?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(classify, m)?)?;
    m.add_function(wrap_pyfunction!(axis, m)?)?;
    m.add_function(wrap_pyfunction!(axis_of_values, m)?)?;
    m.add_function(wrap_pyfunction!(axis_label, m)?)?;
    m.add_function(wrap_pyfunction!(manifest, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_points, m)?)?;
    m.add_function(wrap_pyfunction!(failed_sweep_record, m)?)?;
    m.add_function(wrap_pyfunction!(regime_points, m)?)?;
    m.add_function(wrap_pyfunction!(failed_regime_record, m)?)?;
    m.add_function(wrap_pyfunction!(headers, m)?)?;
    m.add_function(wrap_pyfunction!(parse_seeds, m)?)?;
    m.add_function(wrap_pyfunction!(regime_probability, m)?)?;
    m.add_function(wrap_pyfunction!(write_file, m)?)?;
    m.add_class::<Checkpoint>()?;
    Ok(())
}
