//! The paper's four-panel response figure: phase plane, Poincaré map, time response and
//! amplitude spectrum with the mesh-frequency harmonics marked.

use super::*;
use crate::analysis::classify::Classification;
use crate::analysis::spectrum::Spectrum;
use std::path::{Path, PathBuf};

/// Data of the four-panel response figure.
#[derive(Debug, Clone)]
pub struct FourPanel {
    /// Figure title (operating point); lines separated by '\n', the first in bold.
    pub title: String,
    /// Sample times of the time-response panel (s).
    pub time: Vec<f64>,
    /// Displacement x for the phase plane and time response (µm).
    pub x: Vec<f64>,
    /// Velocity ẋ for the phase plane (m/s).
    pub v: Vec<f64>,
    /// Poincaré points (µm, m/s).
    pub poincare: Vec<[f64; 2]>,
    /// Amplitude spectrum of x (µm over Hz).
    pub spectrum: Spectrum,
    /// Mesh frequency f_m (Hz); its harmonics are marked.
    pub mesh_frequency: f64,
    /// Harmonics of f_m marked and shown (the frequency axis ends past the last) (-).
    pub harmonics: usize,
    /// Mesh periods shown in the time-response panel (-).
    pub periods_shown: usize,
    /// Samples per mesh period of `time`, `x`, `v` (-).
    pub samples_per_period: usize,
    /// Classification shown in the Poincaré panel title.
    pub classification: Option<Classification>,
}

/// Draws the four-panel figure (phase plane, Poincaré map, time response, spectrum) to
/// `<stem>.png` and `<stem>.svg`.
pub fn four_panel(stem: &Path, f: &FourPanel) -> Result<Vec<PathBuf>, PlotError> {
    render!(stem, (1400, 1000), |root| draw_four_panel(root, f))
}

/// A panel of the figure in `area`: the caption, a chart over the ranges with its axes drawn
/// and described.
fn panel<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    caption: impl AsRef<str>,
    (x_range, y_range): (std::ops::Range<f64>, std::ops::Range<f64>),
    (x_desc, y_desc): (&str, &str),
) -> Result<Chart<'a, DB>, PlotError>
where
    DB::ErrorType: 'static,
{
    let mut c = ChartBuilder::on(area)
        .caption(caption, (FONT, 20))
        .margin(12)
        .x_label_area_size(48)
        .y_label_area_size(78)
        .build_cartesian_2d(x_range, y_range)
        .map_err(err)?;
    let (fx, fy) = axes_format(&c);
    c.configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .axis_desc_style((FONT, 18))
        .label_style((FONT, 14))
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .draw()
        .map_err(err)?;
    Ok(c)
}

fn draw_four_panel<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, f: &FourPanel) -> DrawResult
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(err)?;
    let root = title_block(root, &f.title, 24)?;
    let panels = root.split_evenly((2, 2));

    // (a) phase plane
    let mut c = panel(
        &panels[0],
        "(a) Phase plane",
        (range(f.x.iter().copied()), range(f.v.iter().copied())),
        ("dynamic transmission error δ (µm)", "dδ/dt (m/s)"),
    )?;
    c.draw_series(LineSeries::new(
        f.x.iter().zip(&f.v).map(|(&a, &b)| (a, b)),
        BLUE.stroke_width(1),
    ))
    .map_err(err)?;

    // (b) Poincaré map
    let what = match &f.classification {
        Some(c) => match c.k {
            Some(k) => format!(
                "(b) Poincaré map: {} ({} points, K = {k:.2})",
                c.motion, c.clusters
            ),
            None => format!("(b) Poincaré map: {} ({} points)", c.motion, c.clusters),
        },
        None => "(b) Poincaré map".into(),
    };
    let span = |v: &[f64]| 0.02 * (range(v.iter().copied()).end - range(v.iter().copied()).start);
    let mut c = panel(
        &panels[1],
        what,
        (
            range_at_least(f.poincare.iter().map(|p| p[0]), span(&f.x)),
            range_at_least(f.poincare.iter().map(|p| p[1]), span(&f.v)),
        ),
        ("δ at t = k·T_m (µm)", "dδ/dt at t = k·T_m (m/s)"),
    )?;
    c.draw_series(
        f.poincare
            .iter()
            .map(|p| Circle::new((p[0], p[1]), 3, RED.filled())),
    )
    .map_err(err)?;

    // (c) time response: the last `periods_shown` mesh periods
    let n = (f.periods_shown * f.samples_per_period).min(f.time.len());
    let (t, x) = (&f.time[f.time.len() - n..], &f.x[f.x.len() - n..]);
    let mut c = panel(
        &panels[2],
        format!("(c) Time response (last {} mesh periods)", f.periods_shown),
        (range(t.iter().copied()), range(x.iter().copied())),
        ("time t (s)", "δ (µm)"),
    )?;
    c.draw_series(LineSeries::new(
        t.iter().zip(x).map(|(&a, &b)| (a, b)),
        BLUE.stroke_width(1),
    ))
    .map_err(err)?;

    // (d) amplitude spectrum with the mesh harmonics marked
    let fmax = (f.harmonics as f64 + 0.5) * f.mesh_frequency;
    let bins: Vec<(f64, f64)> = f
        .spectrum
        .frequency
        .iter()
        .zip(&f.spectrum.amplitude)
        .filter(|(fr, _)| **fr <= fmax)
        .map(|(&a, &b)| (a, b))
        .collect();
    let amax = bins.iter().map(|b| b.1).fold(0.0, f64::max).max(1e-12) * 1.15;
    let mut c = panel(
        &panels[3],
        "(d) Amplitude spectrum of δ (Hann window)",
        (0.0..fmax, 0.0..amax),
        ("frequency f (Hz)", "amplitude (µm)"),
    )?;
    let mark = RGBColor(200, 60, 60);
    for j in 1..=f.harmonics {
        let fj = j as f64 * f.mesh_frequency;
        c.draw_series(DashedLineSeries::new(
            [(fj, 0.0), (fj, amax)],
            6,
            4,
            mark.stroke_width(1),
        ))
        .map_err(err)?;
        let name = if j == 1 {
            "f_m".to_string()
        } else {
            format!("{j}f_m")
        };
        c.draw_series(std::iter::once(Text::new(
            name,
            (fj + 0.01 * fmax, amax * 0.97),
            (FONT, 14).into_font().color(&mark),
        )))
        .map_err(err)?;
    }
    c.draw_series(
        bins.iter()
            .map(|&(fr, a)| PathElement::new([(fr, 0.0), (fr, a)], BLUE.stroke_width(2))),
    )
    .map_err(err)?;
    Ok(())
}
