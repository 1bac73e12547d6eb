//! CSV output of records, spectra, sweeps and regime maps (header line, comma-separated, values
//! in the units named in the header).

use super::poincare::GearRecord;
use super::spectrum::Spectrum;
use super::sweep::{RegimeMap, SweepPoint};
use super::Classification;
use std::io::{self, BufWriter, Write};
use std::path::Path;

fn create(path: &Path) -> io::Result<BufWriter<std::fs::File>> {
    Ok(BufWriter::new(std::fs::File::create(path)?))
}

/// A table of named columns, as written to a CSV file (header names, values in the units they
/// name) and handed to the Python package: `Float` columns are written with `{:e}` (the shortest
/// text that reads back as the same f64), `Int` columns as integers.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// Column names and values, in CSV order.
    pub columns: Vec<(&'static str, Column)>,
}

/// One column of a [`Table`].
#[derive(Debug, Clone, PartialEq)]
pub enum Column {
    /// Real values.
    Float(Vec<f64>),
    /// Integer values (indices, contact states).
    Int(Vec<i64>),
}

impl Column {
    fn len(&self) -> usize {
        match self {
            Column::Float(v) => v.len(),
            Column::Int(v) => v.len(),
        }
    }
}

/// Writes `table` as CSV: a header line, then one comma-separated line per row.
pub fn write_table(path: &Path, table: &Table) -> io::Result<()> {
    let mut w = create(path)?;
    let names: Vec<&str> = table.columns.iter().map(|c| c.0).collect();
    writeln!(w, "{}", names.join(","))?;
    let rows = table.columns.first().map_or(0, |c| c.1.len());
    for i in 0..rows {
        for (j, (_, col)) in table.columns.iter().enumerate() {
            if j > 0 {
                w.write_all(b",")?;
            }
            match col {
                Column::Float(v) => write!(w, "{:e}", v[i])?,
                Column::Int(v) => write!(w, "{}", v[i])?,
            }
        }
        w.write_all(b"\n")?;
    }
    w.flush()
}

/// Time series: t (s), δ (µm), δ̇ (m/s), F_m (N), k (N/m), contact state.
pub fn time_series_table(rec: &GearRecord) -> Table {
    Table {
        columns: vec![
            ("t_s", Column::Float(rec.time.clone())),
            (
                "dte_um",
                Column::Float(rec.dte.iter().map(|x| x * 1e6).collect()),
            ),
            ("dte_rate_m_per_s", Column::Float(rec.dte_rate.clone())),
            ("force_N", Column::Float(rec.force.clone())),
            ("stiffness_N_per_m", Column::Float(rec.stiffness.clone())),
            (
                "contact",
                Column::Int(rec.contact.iter().map(|&c| i64::from(c)).collect()),
            ),
        ],
    }
}

/// Writes [`time_series_table`].
pub fn time_series(path: &Path, rec: &GearRecord) -> io::Result<()> {
    write_table(path, &time_series_table(rec))
}

/// Poincaré points: k, δ (µm), δ̇ (m/s).
pub fn poincare_table(points: &[[f64; 2]]) -> Table {
    Table {
        columns: vec![
            ("k", Column::Int((0..points.len() as i64).collect())),
            (
                "dte_um",
                Column::Float(points.iter().map(|p| p[0] * 1e6).collect()),
            ),
            (
                "dte_rate_m_per_s",
                Column::Float(points.iter().map(|p| p[1]).collect()),
            ),
        ],
    }
}

/// Writes [`poincare_table`].
pub fn poincare(path: &Path, points: &[[f64; 2]]) -> io::Result<()> {
    write_table(path, &poincare_table(points))
}

/// Amplitude spectrum: f (Hz), amplitude (µm, from a spectrum of δ in m).
pub fn spectrum_table(s: &Spectrum) -> Table {
    Table {
        columns: vec![
            ("frequency_Hz", Column::Float(s.frequency.clone())),
            (
                "amplitude_um",
                Column::Float(s.amplitude.iter().map(|a| a * 1e6).collect()),
            ),
        ],
    }
}

/// Writes [`spectrum_table`].
pub fn spectrum(path: &Path, s: &Spectrum) -> io::Result<()> {
    write_table(path, &spectrum_table(s))
}

fn outcome_fields(o: &Result<Classification, String>) -> String {
    match o {
        Ok(c) => format!(
            "{},{},{},{},{:e},,{}",
            c.motion.label(),
            c.motion.code(),
            c.clusters,
            c.k.map(|k| format!("{k:e}")).unwrap_or_default(),
            c.mismatch,
            match (c.doubt, c.confirmed) {
                (Some(d), _) => format!("\"uncertain: {d}\""),
                (None, true) => "confirmed".into(),
                (None, false) => String::new(),
            }
        ),
        Err(e) => format!("failed,,,,,\"{}\",", e.replace('"', "'")),
    }
}

const OUTCOME_HEADER: &str = "motion,code,clusters,K,mismatch,error,evidence";

/// Header line of [`bifurcation`] (with its newline).
pub fn bifurcation_header(unit: &str) -> String {
    format!("value_{unit},k,dte_um,dte_rate_m_per_s\n")
}

/// The lines of [`bifurcation`] for one point (each with its newline).
pub fn bifurcation_rows(p: &SweepPoint, factor: f64) -> String {
    let mut s = String::new();
    for (k, q) in p.poincare.iter().enumerate() {
        s += &format!(
            "{:e},{k},{:e},{:e}\n",
            crate::analysis::units::to_display(p.value, factor),
            q[0] * 1e6,
            q[1]
        );
    }
    s
}

/// Bifurcation samples in long form: value (display unit `unit`, SI × `factor`), k, δ (µm),
/// δ̇ (m/s).
pub fn bifurcation(path: &Path, points: &[SweepPoint], unit: &str, factor: f64) -> io::Result<()> {
    let mut w = create(path)?;
    w.write_all(bifurcation_header(unit).as_bytes())?;
    for p in points {
        w.write_all(bifurcation_rows(p, factor).as_bytes())?;
    }
    w.flush()
}

/// Header line of [`classification`] (with its newline).
pub fn classification_header(unit: &str) -> String {
    format!("value_{unit},{OUTCOME_HEADER},lyapunov_per_s\n")
}

/// The line of [`classification`] for one point (with its newline).
pub fn classification_row(p: &SweepPoint, factor: f64) -> String {
    let lambda = p.lyapunov.map(|l| format!("{l:e}")).unwrap_or_default();
    format!(
        "{:e},{},{lambda}\n",
        crate::analysis::units::to_display(p.value, factor),
        outcome_fields(&p.outcome)
    )
}

/// One line per value: value, motion label, code (n, 0 quasi-periodic, −1 chaotic), clusters,
/// K, mismatch, error, evidence ("confirmed", "uncertain: ..." or empty), λ₁ (1/s, empty unless
/// computed).
pub fn classification(
    path: &Path,
    points: &[SweepPoint],
    unit: &str,
    factor: f64,
) -> io::Result<()> {
    let mut w = create(path)?;
    w.write_all(classification_header(unit).as_bytes())?;
    for p in points {
        w.write_all(classification_row(p, factor).as_bytes())?;
    }
    w.flush()
}

/// Header line of [`regime`] (with its newline).
pub fn regime_header(units: [(&str, f64); 2]) -> String {
    format!("x_{},y_{},{OUTCOME_HEADER}\n", units[0].0, units[1].0)
}

/// The line of [`regime`] for the cell at (x, y) (SI values; with its newline).
pub fn regime_row(
    x: f64,
    y: f64,
    outcome: &Result<Classification, String>,
    units: [(&str, f64); 2],
) -> String {
    format!(
        "{:e},{:e},{}\n",
        x * units[0].1,
        y * units[1].1,
        outcome_fields(outcome)
    )
}

/// Regime map cells: x, y (display units), then the outcome fields.
pub fn regime(path: &Path, map: &RegimeMap, units: [(&str, f64); 2]) -> io::Result<()> {
    let mut w = create(path)?;
    w.write_all(regime_header(units).as_bytes())?;
    for (j, &y) in map.y.values.iter().enumerate() {
        for (i, &x) in map.x.values.iter().enumerate() {
            w.write_all(regime_row(x, y, map.at(i, j), units).as_bytes())?;
        }
    }
    w.flush()
}

/// `lines` (CSV lines, each with its newline) with the field `field` inserted after the first
/// `after` fields of each line: the `seed` column of an ensemble's files
/// ([`crate::analysis::ensemble`]), put after the grid columns.
pub fn insert_field(lines: &str, after: usize, field: &str) -> String {
    let mut out = String::with_capacity(lines.len() + 16);
    for line in lines.split_inclusive('\n') {
        let mut cut = 0;
        for _ in 0..after {
            match line[cut..].find(',') {
                Some(k) => cut += k + 1,
                None => {
                    cut = line.trim_end_matches('\n').len();
                    break;
                }
            }
        }
        let (head, tail) = line.split_at(cut);
        if head.ends_with(',') || head.is_empty() {
            out += &format!("{head}{field},{tail}");
        } else {
            out += &format!("{head},{field}{tail}");
        }
    }
    out
}
