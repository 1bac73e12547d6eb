//! Bifurcation diagram with colour bands for the motion type, and the 2-D regime map.

use super::*;
use std::path::{Path, PathBuf};

/// Data of a bifurcation diagram.
#[derive(Debug, Clone)]
pub struct Bifurcation {
    /// Figure title (operating point); lines separated by '\n', the first in bold.
    pub title: String,
    /// Horizontal-axis label with unit.
    pub x_label: String,
    /// Vertical-axis label with unit.
    pub y_label: String,
    /// Parameter values (display unit), increasing.
    pub values: Vec<f64>,
    /// Section samples at each value (display unit).
    pub samples: Vec<Vec<f64>>,
    /// Motion type at each value (None: the run failed).
    pub motion: Vec<Option<Motion>>,
}

/// Draws the bifurcation diagram with colour bands for the motion type to `<stem>.png/.svg`.
pub fn bifurcation(stem: &Path, b: &Bifurcation) -> Result<Vec<PathBuf>, PlotError> {
    render!(stem, (1400, 800), |root| draw_bifurcation(root, b))
}

/// Legend entries for the motion types present.
fn legend(motion: &[Option<Motion>]) -> Vec<(String, RGBColor)> {
    let mut seen: Vec<Option<Motion>> = Vec::new();
    for m in motion {
        if !seen.contains(m) {
            seen.push(*m);
        }
    }
    seen.sort_by_key(|m| match m {
        Some(Motion::Period(n)) => *n as i32,
        Some(Motion::QuasiPeriodic) => 100,
        Some(Motion::Chaotic) => 101,
        Some(Motion::Undetermined) => 102,
        None => 103,
    });
    seen.iter()
        .map(|m| {
            let name = m.map(|m| m.label()).unwrap_or_else(|| "failed".into());
            (name, motion_colour(m.as_ref()))
        })
        .collect()
}

fn draw_bifurcation<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    b: &Bifurcation,
) -> DrawResult
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(err)?;
    let root = title_block(root, &b.title, 24)?;
    let (legend_area, plot) = root.split_vertically(40);
    draw_legend(&legend_area, &legend(&b.motion), 190)?;
    let edges = cell_edges(&b.values);
    let xr = cells_span(&edges);
    let yr = range(b.samples.iter().flatten().copied());
    let mut c = ChartBuilder::on(&plot)
        .margin(15)
        .x_label_area_size(55)
        .y_label_area_size(90)
        .build_cartesian_2d(xr, yr.clone())
        .map_err(err)?;
    let (fx, fy) = axes_format(&c);
    c.draw_series(edges.iter().zip(&b.motion).map(|(&(lo, hi), m)| {
        Rectangle::new(
            [(lo, yr.start), (hi, yr.end)],
            motion_colour(m.as_ref()).filled(),
        )
    }))
    .map_err(err)?;
    c.configure_mesh()
        .x_desc(&b.x_label)
        .y_desc(&b.y_label)
        .axis_desc_style((FONT, 19))
        .label_style((FONT, 15))
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .light_line_style(TRANSPARENT)
        .draw()
        .map_err(err)?;
    c.draw_series(b.values.iter().zip(&b.samples).flat_map(|(&v, s)| {
        s.iter()
            .map(move |&y| Circle::new((v, y), 2, BLACK.filled()))
    }))
    .map_err(err)?;
    Ok(())
}

/// Data of a regime map.
#[derive(Debug, Clone)]
pub struct RegimePlot {
    /// Figure title (operating point); lines separated by '\n', the first in bold.
    pub title: String,
    /// Horizontal-axis label with unit.
    pub x_label: String,
    /// Vertical-axis label with unit.
    pub y_label: String,
    /// Horizontal values (display unit), increasing.
    pub x: Vec<f64>,
    /// Vertical values (display unit), increasing.
    pub y: Vec<f64>,
    /// Motion row by row: `motion[j * x.len() + i]` at (x_i, y_j).
    pub motion: Vec<Option<Motion>>,
}

/// Draws the regime map (a heat map of the motion type) to `<stem>.png/.svg`.
pub fn regime_map(stem: &Path, r: &RegimePlot) -> Result<Vec<PathBuf>, PlotError> {
    render!(stem, (1200, 900), |root| draw_regime(root, r))
}

fn draw_regime<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, r: &RegimePlot) -> DrawResult
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(err)?;
    let root = title_block(root, &r.title, 24)?;
    let (legend_area, plot) = root.split_vertically(40);
    draw_legend(&legend_area, &legend(&r.motion), 190)?;
    heat_map(&plot, None, (&r.x, &r.y), (&r.x_label, &r.y_label), &|k| {
        motion_colour(r.motion[k].as_ref())
    })
}
