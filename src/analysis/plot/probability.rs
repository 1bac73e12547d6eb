//! Figures of an ensemble over roughness realizations: the probability of each class of motion
//! stacked over the swept value, and for a regime map the maps of P(chaotic) and
//! P(not period-1).

use super::*;
use crate::analysis::ensemble::Class;
use std::path::{Path, PathBuf};

/// Data of the stacked-probability figure of a 1-D ensemble sweep.
#[derive(Debug, Clone)]
pub struct ProbabilityPlot {
    /// Figure title (operating point); lines separated by '\n', the first in bold.
    pub title: String,
    /// Horizontal-axis label with unit.
    pub x_label: String,
    /// Parameter values (display unit), increasing.
    pub values: Vec<f64>,
    /// Fraction of the realizations in each class ([`Class::ALL`] order) at each value.
    pub fractions: Vec<[f64; 6]>,
}

/// Data of the two probability maps of a 2-D ensemble sweep.
#[derive(Debug, Clone)]
pub struct ProbabilityMaps {
    /// Figure title; lines separated by '\n', the first in bold.
    pub title: String,
    /// Horizontal-axis label with unit.
    pub x_label: String,
    /// Vertical-axis label with unit.
    pub y_label: String,
    /// Horizontal values (display unit), increasing.
    pub x: Vec<f64>,
    /// Vertical values (display unit), increasing.
    pub y: Vec<f64>,
    /// Fractions row by row: `fractions[j * x.len() + i]` at (x_i, y_j).
    pub fractions: Vec<[f64; 6]>,
}

/// The colour of a class (period-n and failed as in the bifurcation diagram's bands).
fn class_colour(c: Class) -> RGBColor {
    match c {
        Class::Period1 => RGBColor(120, 190, 120),
        Class::PeriodN => RGBColor(110, 150, 220),
        Class::QuasiPeriodic => RGBColor(235, 195, 80),
        Class::Chaotic => RGBColor(215, 80, 70),
        Class::Undetermined => RGBColor(170, 140, 200),
        Class::Failed => RGBColor(150, 150, 150),
    }
}

/// Draws the probability of each class stacked over the swept value to `<stem>.png/.svg`.
pub fn probability_stack(stem: &Path, p: &ProbabilityPlot) -> Result<Vec<PathBuf>, PlotError> {
    render!(stem, (1400, 800), |root| draw_stack(root, p))
}

fn draw_stack<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, p: &ProbabilityPlot) -> DrawResult
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(err)?;
    let root = title_block(root, &p.title, 24)?;
    let (legend_area, plot) = root.split_vertically(40);
    let items: Vec<(String, RGBColor)> = Class::ALL
        .iter()
        .map(|&c| (c.label().to_string(), class_colour(c)))
        .collect();
    draw_legend(&legend_area, &items, 200)?;
    let edges = cell_edges(&p.values);
    let xr = cells_span(&edges);
    let mut c = ChartBuilder::on(&plot)
        .margin(15)
        .x_label_area_size(55)
        .y_label_area_size(90)
        .build_cartesian_2d(xr, 0.0..1.0)
        .map_err(err)?;
    let (fx, fy) = axes_format(&c);
    c.draw_series(edges.iter().zip(&p.fractions).flat_map(|(&(lo, hi), f)| {
        let mut base = 0.0;
        Class::ALL
            .iter()
            .enumerate()
            .filter_map(|(k, &class)| {
                let h = if f[k].is_finite() { f[k] } else { 0.0 };
                let r = (h > 0.0).then(|| {
                    Rectangle::new([(lo, base), (hi, base + h)], class_colour(class).filled())
                });
                base += h;
                r
            })
            .collect::<Vec<_>>()
    }))
    .map_err(err)?;
    c.configure_mesh()
        .x_desc(&p.x_label)
        .y_desc("fraction of the realizations")
        .axis_desc_style((FONT, 19))
        .label_style((FONT, 15))
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .light_line_style(TRANSPARENT)
        .draw()
        .map_err(err)?;
    Ok(())
}

/// Draws the maps of P(chaotic) and P(not period-1) side by side to `<stem>.png/.svg`.
pub fn probability_maps(stem: &Path, m: &ProbabilityMaps) -> Result<Vec<PathBuf>, PlotError> {
    render!(stem, (1800, 850), |root| draw_maps(root, m))
}

/// A probability read from the fractions of the classes.
type Of = dyn Fn(&[f64; 6]) -> f64;

/// White (0) to dark red (1); grey for no value.
fn heat(p: f64) -> RGBColor {
    if !p.is_finite() {
        return RGBColor(200, 200, 200);
    }
    let p = p.clamp(0.0, 1.0);
    let mix = |a: f64, b: f64| (a + (b - a) * p).round() as u8;
    RGBColor(mix(255.0, 150.0), mix(255.0, 20.0), mix(255.0, 20.0))
}

fn draw_maps<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, m: &ProbabilityMaps) -> DrawResult
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(err)?;
    let root = title_block(root, &m.title, 24)?;
    let (legend_area, plots) = root.split_vertically(40);
    for k in 0..=10 {
        let x = 10 + 60 * k;
        let p = k as f64 / 10.0;
        legend_area
            .draw(&Rectangle::new([(x, 8), (x + 50, 30)], heat(p).filled()))
            .map_err(err)?;
        legend_area
            .draw(&Rectangle::new(
                [(x, 8), (x + 50, 30)],
                BLACK.stroke_width(1),
            ))
            .map_err(err)?;
        legend_area
            .draw(&Text::new(format!("{p:.1}"), (x + 12, 12), (FONT, 15)))
            .map_err(err)?;
    }
    let panels = plots.split_evenly((1, 2));
    let chaotic = |f: &[f64; 6]| f[3];
    let not_p1 = |f: &[f64; 6]| {
        if f[0].is_finite() {
            1.0 - f[0]
        } else {
            f64::NAN
        }
    };
    let which: [(&str, &Of); 2] = [("P(chaotic)", &chaotic), ("P(not period-1)", &not_p1)];
    for (area, (name, f)) in panels.iter().zip(which) {
        heat_map(
            area,
            Some(name),
            (&m.x, &m.y),
            (&m.x_label, &m.y_label),
            &|k| heat(f(&m.fractions[k])),
        )?;
    }
    Ok(())
}
