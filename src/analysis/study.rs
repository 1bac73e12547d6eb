//! The studies of the `beveloid` command line as library functions, shared with the Python
//! package (`pybeveloid/`): parameters from a file, a table and `name=value` overrides, sweep
//! axes by variable name, the record kept for each point of a sweep or regime map (what
//! `.sweep/points/` holds and the final CSVs are made of), the manifest that a resumed sweep
//! must match, what to do with another run's kept points ([`Existing`]), and the report of
//! `classify`. Both front ends call these, so they give the same numbers and the same files.

/// What a sweep does with the points another run kept in its output directory (refuse,
/// `--resume`, `--restart`): the command line's and the Python package's one choice, taken by
/// [`super::checkpoint::Checkpoint::open`].
pub use super::checkpoint::Existing;

use super::export;
use super::poincare::SampleSpec;
use super::sweep::{linspace, run_point, Axis, SweepOptions, SweepPoint};
use super::values::parse_value;
use super::values::AssignmentError;
use super::values::{apply_assignment, apply_file, display_unit, linked_names, parameter};
use super::{Classification, ClassifyOptions};
use crate::params::Params;
use crate::simulation::SimError;
use crate::variables::ValueError;
use std::path::{Path, PathBuf};

/// Why a parameter file cannot be read ([`read_params_file`]); the message starts with the
/// file's path.
#[derive(Debug, thiserror::Error)]
pub enum ParamsFileError {
    /// The file cannot be read.
    #[error("{}: {error}", .path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The system's error.
        #[source]
        error: std::io::Error,
    },
    /// A `.json` file that is not JSON.
    #[error("{}: {error}", .path.display())]
    Json {
        /// The file.
        path: PathBuf,
        /// The parser's error.
        #[source]
        error: serde_json::Error,
    },
    /// A TOML file that is not TOML, or holds what JSON cannot (a date).
    #[error("{}: {error}", .path.display())]
    Toml {
        /// The file.
        path: PathBuf,
        /// The parser's error.
        #[source]
        error: toml::de::Error,
    },
    /// A TOML value JSON cannot hold.
    #[error("{}: {error}", .path.display())]
    TomlValue {
        /// The file.
        path: PathBuf,
        /// The conversion's error.
        #[source]
        error: serde_json::Error,
    },
}

/// Why a parameter set from tables and overrides is refused ([`load_params`]).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LoadError {
    /// An entry of a table or an override is refused on its own.
    #[error(transparent)]
    Assignment(#[from] AssignmentError),
    /// The values together make no valid parameter set (the FMU's validation).
    #[error(transparent)]
    Invalid(#[from] ValueError),
}

/// Why a sweep axis is refused ([`axis`], [`axis_of_values`]).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AxisError {
    /// A name of the axis, or a value text, is refused.
    #[error(transparent)]
    Assignment(#[from] AssignmentError),
    /// The `from` or `to` value is not finite.
    #[error("{name}: the {end} value {value} is not finite")]
    EndNotFinite {
        /// The axis's first variable.
        name: &'static str,
        /// "from" or "to".
        end: &'static str,
        /// The value (SI).
        value: f64,
    },
    /// A given value is not finite.
    #[error("{name}: the value {value} is not finite")]
    NotFinite {
        /// The axis's first variable.
        name: &'static str,
        /// The value (SI).
        value: f64,
    },
    /// No values were given.
    #[error("{name}: no values to sweep")]
    NoValues {
        /// The axis's first variable.
        name: &'static str,
    },
}

/// The sampling and classifier settings every study takes (the command line's common options
/// other than the parameters and the output directory).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunOptions {
    /// Mesh periods discarded as transient.
    pub transient: usize,
    /// Mesh periods recorded, one Poincaré point each.
    pub periods: usize,
    /// Longest period reported as period-n.
    pub max_period: usize,
    /// Same-point tolerance relative to the attractor size (above 0, below 1).
    pub rel_tol: f64,
}

impl Default for RunOptions {
    /// The command line's defaults.
    fn default() -> Self {
        Self {
            transient: 200,
            periods: 256,
            max_period: 8,
            rel_tol: 1e-3,
        }
    }
}

impl RunOptions {
    /// The classifier's settings.
    pub fn classify_options(&self) -> ClassifyOptions {
        ClassifyOptions {
            rel_tol: self.rel_tol,
            max_period: self.max_period as u32,
            ..ClassifyOptions::default()
        }
    }

    /// The sampling of a run with `samples_per_period` samples per mesh period.
    pub fn spec(&self, samples_per_period: usize) -> SampleSpec {
        SampleSpec {
            transient_periods: self.transient,
            periods: self.periods,
            samples_per_period,
        }
    }

    /// The settings of a sweep's runs (8 samples per mesh period, λ₁ with d₀ = 1e-9 m when
    /// `lyapunov`).
    pub fn sweep_options(&self, threads: usize, lyapunov: bool) -> SweepOptions {
        SweepOptions {
            sample: self.spec(8),
            classify: self.classify_options(),
            threads,
            lyapunov_d0: lyapunov.then_some(1e-9),
        }
    }
}

/// Reads a parameter file (TOML, or JSON by the `.json` extension) into a table for
/// [`load_params`].
pub fn read_params_file(path: &Path) -> Result<serde_json::Value, ParamsFileError> {
    let path_buf = || path.to_path_buf();
    let text = std::fs::read_to_string(path).map_err(|error| ParamsFileError::Read {
        path: path_buf(),
        error,
    })?;
    if path.extension().is_some_and(|e| e == "json") {
        serde_json::from_str(&text).map_err(|error| ParamsFileError::Json {
            path: path_buf(),
            error,
        })
    } else {
        let t: toml::Value = toml::from_str(&text).map_err(|error| ParamsFileError::Toml {
            path: path_buf(),
            error,
        })?;
        serde_json::to_value(t).map_err(|error| ParamsFileError::TomlValue {
            path: path_buf(),
            error,
        })
    }
}

/// The default parameters with, in this order, the values of the tables (each with the name
/// its errors cite: a file, or the caller's table) and the `name=value` assignments applied,
/// validated as the FMU validates them.
pub fn load_params(
    tables: &[(&serde_json::Value, &str)],
    assignments: &[String],
) -> Result<Params, LoadError> {
    let mut p = Params::default();
    for (table, source) in tables {
        apply_file(&mut p, table, source)?;
    }
    for a in assignments {
        apply_assignment(&mut p, a)?;
    }
    crate::simulation::variables::validate(&p)?;
    Ok(p)
}

/// A sweep axis: the linked variable names (`pinion.Ra,gear.Ra`) and `steps` values from `from`
/// to `to` (SI, or with a display unit: `0.2um`, `1000rpm`).
pub fn axis(names: &str, from: &str, to: &str, steps: usize) -> Result<Axis, AxisError> {
    let names = linked_names(names)?;
    let var = parameter(&names[0])?;
    let (a, b) = (parse_value(var, from)?, parse_value(var, to)?);
    for (end, value) in [("from", a), ("to", b)] {
        if !value.is_finite() {
            return Err(AxisError::EndNotFinite {
                name: var.name,
                end,
                value,
            });
        }
    }
    Ok(Axis {
        names,
        values: linspace(a, b, steps),
    })
}

/// A sweep axis over given values (SI).
pub fn axis_of_values(names: &str, values: Vec<f64>) -> Result<Axis, AxisError> {
    let names = linked_names(names)?;
    let var = parameter(&names[0])?;
    if values.is_empty() {
        return Err(AxisError::NoValues { name: var.name });
    }
    if let Some(&value) = values.iter().find(|v| !v.is_finite()) {
        return Err(AxisError::NotFinite {
            name: var.name,
            value,
        });
    }
    Ok(Axis { names, values })
}

/// Axis label "name (unit)", the display unit and the SI → display factor.
pub fn axis_label(axis: &Axis) -> (String, String, f64) {
    let (unit, factor) = parameter(&axis.names[0])
        .map(display_unit)
        .unwrap_or(("".into(), 1.0));
    (format!("{} ({unit})", axis.names.join(" = ")), unit, factor)
}

/// A display unit as it appears in a CSV column name (`µm` → `um`, `rad/s` → `rad_per_s`).
pub fn csv_unit(unit: &str) -> String {
    unit.replace('µ', "u")
        .replace('/', "_per_")
        .replace('·', "")
}

/// The settings that decide a sweep's results (not the thread count): a resumed run must have
/// the same.
/// With `seeds` (an ensemble over roughness realizations) the manifest also holds the seeds; a
/// single run's manifest is as before ensembles existed.
pub fn manifest(
    command: &str,
    p: &Params,
    axes: &[&Axis],
    run: &RunOptions,
    lyapunov: bool,
    seeds: Option<&[u64]>,
) -> String {
    let mut m = serde_json::json!({
        "command": command,
        "params": p,
        "axes": axes,
        "transient": run.transient,
        "periods": run.periods,
        "max_period": run.max_period,
        "rel_tol": run.rel_tol,
        "lyapunov": lyapunov,
    });
    if let Some(seeds) = seeds {
        m["seeds"] = serde_json::json!(seeds);
    }
    m.to_string()
}

fn sweep_record_of(pt: &SweepPoint, unit: &str, factor: f64, seed: Option<u64>) -> String {
    let line = match &pt.outcome {
        Ok(k) => match pt.lyapunov {
            Some(l) => format!(
                "{:12.5} {unit}: {}, λ₁ = {l:.4} 1/s",
                crate::analysis::units::to_display(pt.value, factor),
                k.describe()
            ),
            None => format!(
                "{:12.5} {unit}: {}",
                crate::analysis::units::to_display(pt.value, factor),
                k.describe()
            ),
        },
        Err(e) => format!(
            "{:12.5} {unit}: failed: {e}",
            crate::analysis::units::to_display(pt.value, factor)
        ),
    };
    let (classification, bifurcation, line) = match seed {
        None => (
            export::classification_row(pt, factor),
            export::bifurcation_rows(pt, factor),
            line,
        ),
        Some(s) => {
            let f = s.to_string();
            let (value, rest) = line.split_once(':').unwrap_or((&line, ""));
            (
                export::insert_field(&export::classification_row(pt, factor), 1, &f),
                export::insert_field(&export::bifurcation_rows(pt, factor), 1, &f),
                format!("{value}, seed {s}:{rest}"),
            )
        }
    };
    let mut r = serde_json::json!({
        "classification": classification,
        "bifurcation": bifurcation,
        "motion": pt.outcome.as_ref().ok().map(|k| k.motion.code()),
        "error": pt.outcome.as_ref().err(),
        "line": line,
        "dte_um": pt.poincare.iter().map(|q| q[0] * 1e6).collect::<Vec<f64>>(),
    });
    if let Some(s) = seed {
        r["seed"] = serde_json::json!(s);
    }
    r.to_string()
}

/// The record of point `i` of a 1-D sweep (JSON text): its `classification.csv` row, its
/// `bifurcation.csv` rows, the motion code (null when failed), the error, the line printed and
/// the Poincaré δ values (µm) of the figure. `unit` and `factor` are the axis' display unit and
/// SI → display factor ([`axis_label`]).
pub fn sweep_record(
    p: &Params,
    ax: &Axis,
    i: usize,
    opts: &SweepOptions,
    unit: &str,
    factor: f64,
) -> String {
    let pt = run_point(p, &[(&ax.names, ax.values[i])], opts);
    sweep_record_of(&pt, unit, factor, None)
}

/// The grid point and the seed of point `i` of an ensemble of `seeds.len()` realizations per
/// grid point (grid point `i / seeds.len()`, seed `seeds[i % seeds.len()]`): the points are
/// ordered by grid point, then by seed as given.
pub fn ensemble_point(seeds: &[u64], i: usize) -> (usize, u64) {
    let n = seeds.len().max(1);
    (i / n, seeds.get(i % n).copied().unwrap_or(0))
}

/// The variable names of the seed setting.
fn seed_names() -> Vec<String> {
    vec![super::ensemble::SEED_VARIABLE.to_string()]
}

/// The record of point `i` of a 1-D ensemble sweep ([`ensemble_point`]): as [`sweep_record`]
/// at its grid value with `surface.seed` set to its seed, with a `seed` column after the value
/// in its `classification.csv` and `bifurcation.csv` rows, and the seed in the record.
#[allow(clippy::too_many_arguments)]
pub fn ensemble_sweep_record(
    p: &Params,
    ax: &Axis,
    seeds: &[u64],
    i: usize,
    opts: &SweepOptions,
    unit: &str,
    factor: f64,
) -> String {
    let (g, seed) = ensemble_point(seeds, i);
    let names = seed_names();
    let pt = run_point(p, &[(&ax.names, ax.values[g]), (&names, seed as f64)], opts);
    sweep_record_of(&pt, unit, factor, Some(seed))
}

/// The record of a point of a 1-D ensemble sweep that could not be run at all.
pub fn failed_ensemble_sweep_record(
    ax: &Axis,
    seeds: &[u64],
    i: usize,
    message: &str,
    unit: &str,
    factor: f64,
) -> String {
    let (g, seed) = ensemble_point(seeds, i);
    let pt = SweepPoint {
        value: ax.values[g],
        poincare: Vec::new(),
        outcome: Err(message.to_string()),
        lyapunov: None,
    };
    sweep_record_of(&pt, unit, factor, Some(seed))
}

/// The motion of a point record (None: failed).
pub fn record_motion(record: &serde_json::Value) -> Option<super::Motion> {
    record["motion"].as_i64().and_then(super::Motion::from_code)
}

/// `regime_probability.csv` of an ensemble from its point records in order (`per` realizations
/// per grid point, [`ensemble_point`]): the header `grid_header` (the grid columns of the
/// per-realization file, e.g. `value_um`, `x_um,y_rpm`), then one line per grid point with its
/// grid fields (the first `grid_columns` fields of its first record's row under `row_key`), the
/// number of realizations and each class's count, fraction and 95 % Wilson score interval
/// ([`super::ensemble::probability_row`]).
pub fn regime_probability(
    records: &[serde_json::Value],
    per: usize,
    row_key: &str,
    grid_header: &str,
    grid_columns: usize,
) -> String {
    let mut out = super::ensemble::probability_header(grid_header);
    for group in records.chunks(per.max(1)) {
        let row = group[0][row_key].as_str().unwrap_or_default();
        let grid: Vec<&str> = row.trim_end().split(',').take(grid_columns).collect();
        let counts = super::ensemble::counts(group.iter().map(record_motion));
        out += &super::ensemble::probability_row(&grid.join(","), &counts);
    }
    out
}

/// The fractions of each class at each grid point of an ensemble's records (`per` per point).
pub fn class_fractions(records: &[serde_json::Value], per: usize) -> Vec<[f64; 6]> {
    records
        .chunks(per.max(1))
        .map(|g| super::ensemble::fractions(&super::ensemble::counts(g.iter().map(record_motion))))
        .collect()
}

/// The record of a point of a 1-D sweep that could not be run at all (e.g. its worker process
/// died): a failed row with `message`, like a point whose run failed.
pub fn failed_sweep_record(value: f64, message: &str, unit: &str, factor: f64) -> String {
    let pt = SweepPoint {
        value,
        poincare: Vec::new(),
        outcome: Err(message.to_string()),
        lyapunov: None,
    };
    sweep_record_of(&pt, unit, factor, None)
}

/// The x and y values of cell `k` of a regime map (row by row: x fastest).
pub fn regime_cell(ax: &Axis, ay: &Axis, k: usize) -> (f64, f64) {
    let nx = ax.values.len();
    (ax.values[k % nx], ay.values[k / nx])
}

fn regime_record_of(
    (vx, vy): (f64, f64),
    outcome: &Result<Classification, String>,
    units: [(&str, f64); 2],
    seed: Option<u64>,
) -> String {
    let row = export::regime_row(vx, vy, outcome, units);
    let mut r = serde_json::json!({
        "regime": match seed {
            Some(s) => export::insert_field(&row, 2, &s.to_string()),
            None => row,
        },
        "motion": outcome.as_ref().ok().map(|k| k.motion.code()),
        "error": outcome.as_ref().err(),
    });
    if let Some(s) = seed {
        r["seed"] = serde_json::json!(s);
    }
    r.to_string()
}

/// The record of point `k` of a regime-map ensemble (cell `k / seeds.len()`, seed
/// `seeds[k % seeds.len()]`, [`ensemble_point`]): as [`regime_record`] with `surface.seed` set,
/// a `seed` column after x and y in its `regime.csv` row, and the seed in the record.
pub fn ensemble_regime_record(
    p: &Params,
    (ax, ay): (&Axis, &Axis),
    seeds: &[u64],
    k: usize,
    opts: &SweepOptions,
    units: [(&str, f64); 2],
) -> String {
    let (cell, seed) = ensemble_point(seeds, k);
    let (vx, vy) = regime_cell(ax, ay, cell);
    let names = seed_names();
    let outcome = run_point(
        p,
        &[(&ax.names, vx), (&ay.names, vy), (&names, seed as f64)],
        opts,
    )
    .outcome;
    regime_record_of((vx, vy), &outcome, units, Some(seed))
}

/// The record of a point of a regime-map ensemble that could not be run, failed with `message`.
pub fn failed_ensemble_regime_record(
    (ax, ay): (&Axis, &Axis),
    seeds: &[u64],
    k: usize,
    message: &str,
    units: [(&str, f64); 2],
) -> String {
    let (cell, seed) = ensemble_point(seeds, k);
    let (x, y) = regime_cell(ax, ay, cell);
    regime_record_of((x, y), &Err(message.to_string()), units, Some(seed))
}

/// The record of cell `k` of a regime map (JSON text): its `regime.csv` row, the motion code
/// (null when failed) and the error. `units` are the axes' CSV units and SI → display factors.
pub fn regime_record(
    p: &Params,
    ax: &Axis,
    ay: &Axis,
    k: usize,
    opts: &SweepOptions,
    units: [(&str, f64); 2],
) -> String {
    let (vx, vy) = regime_cell(ax, ay, k);
    let outcome = run_point(p, &[(&ax.names, vx), (&ay.names, vy)], opts).outcome;
    regime_record_of((vx, vy), &outcome, units, None)
}

/// The record of a regime-map cell that could not be run at all, failed with `message`.
pub fn failed_regime_record(x: f64, y: f64, message: &str, units: [(&str, f64); 2]) -> String {
    regime_record_of((x, y), &Err(message.to_string()), units, None)
}

/// What `beveloid classify` reports of one operating point (the keys of `classify.json`), and
/// the classification.
pub fn classify_report(
    p: &Params,
    run: &RunOptions,
    lyapunov: bool,
    d0: f64,
) -> Result<(serde_json::Value, Classification), SimError> {
    let (rec, cls, lambda) = super::sweep::classify_gear(
        p,
        &run.spec(8),
        &run.classify_options(),
        lyapunov.then_some(d0),
    )?;
    let json = serde_json::json!({
        "motion": cls.motion.label(),
        "code": cls.motion.code(),
        "clusters": cls.clusters,
        "k": cls.k,
        "lyapunov_per_s": lambda,
        "lyapunov_per_mesh_period": lambda.map(|l| l * rec.mesh_period),
        "mismatch": cls.mismatch,
        "uncertain": cls.doubt.map(|d| d.to_string()),
        "confirmed": cls.confirmed,
        "mesh_frequency_hz": rec.mesh_frequency(),
        "loss_of_contact_samples": rec.loss_of_contact(),
        "transient_periods": run.transient,
        "periods": run.periods,
    });
    Ok((json, cls))
}

/// One operating point simulated as `beveloid simulate` does it: the record at
/// `samples_per_period`, its classification (with the confirming re-run), its Poincaré section
/// and the amplitude spectrum of δ.
#[derive(Debug, Clone)]
pub struct Simulated {
    /// The time series after the transient.
    pub record: super::GearRecord,
    /// The motion type.
    pub classification: Classification,
    /// One point per mesh period.
    pub poincare: super::PoincareSet,
    /// Amplitude spectrum of δ (m).
    pub spectrum: super::Spectrum,
}

/// Simulates and classifies one operating point (see [`Simulated`]).
pub fn simulate(
    p: &Params,
    run: &RunOptions,
    samples_per_period: usize,
) -> Result<Simulated, SimError> {
    let (record, classification, _) = super::sweep::classify_gear(
        p,
        &run.spec(samples_per_period),
        &run.classify_options(),
        None,
    )?;
    let poincare = record.poincare();
    let spectrum = super::amplitude_spectrum(&record.dte, record.sample_rate());
    Ok(Simulated {
        record,
        classification,
        poincare,
        spectrum,
    })
}
