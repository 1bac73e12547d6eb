//! Figures as PNG and SVG, drawn with plotters and the embedded DejaVu Sans font (no system fonts
//! needed): the paper's four-panel response figure, the bifurcation diagram with motion-type
//! colour bands, and the regime map.

use super::classify::Motion;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{register_font, FontStyle};
use std::sync::Once;

const FONT: &str = "sans-serif";

/// Registers the embedded font once per process.
fn fonts() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let _ = register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
        let _ = register_font(FONT, FontStyle::Bold, dejavu::sans::bold());
    });
}

type DrawResult = Result<(), PlotError>;

/// Draws a title of one or more lines (separated by '\n') centred at the top of `root`, the first
/// in bold, and returns the area below it.
fn title_block<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    size: u32,
) -> Result<DrawingArea<DB, Shift>, PlotError>
where
    DB::ErrorType: 'static,
{
    let lines: Vec<&str> = title.lines().collect();
    let line_h = (size as f64 * 1.35) as u32;
    let (top, rest) = root.split_vertically(line_h * lines.len() as u32 + 8);
    let centre = top.dim_in_pixel().0 as i32 / 2;
    for (i, line) in lines.iter().enumerate() {
        let (sz, style) = if i == 0 {
            (size, FontStyle::Bold)
        } else {
            (size * 4 / 5, FontStyle::Normal)
        };
        let font = TextStyle::from((FONT, sz).into_font().style(style))
            .pos(Pos::new(HPos::Center, VPos::Top));
        top.draw(&Text::new(
            line.to_string(),
            (centre, 6 + (i as u32 * line_h) as i32),
            font,
        ))
        .map_err(err)?;
    }
    Ok(rest)
}

/// Why a figure cannot be drawn or written: the drawing backend's error (bitmap or SVG).
#[derive(Debug, thiserror::Error)]
#[error(transparent)]
pub struct PlotError(Box<dyn std::error::Error + Send + Sync>);

fn err<E: std::error::Error + Send + Sync + 'static>(e: E) -> PlotError {
    PlotError(Box::new(e))
}

/// Renders `draw` into `<stem>.png` and `<stem>.svg`, returning both paths.
macro_rules! render {
    ($stem:expr, $size:expr, $draw:expr) => {{
        fonts();
        let png = $stem.with_extension("png");
        let svg = $stem.with_extension("svg");
        {
            let root = BitMapBackend::new(&png, $size).into_drawing_area();
            $draw(&root)?;
            root.present().map_err(err)?;
        }
        {
            let root = SVGBackend::new(&svg, $size).into_drawing_area();
            $draw(&root)?;
            root.present().map_err(err)?;
        }
        Ok(vec![png, svg])
    }};
}

/// Colour of a motion type (light, for background bands and map cells).
pub fn motion_colour(m: Option<&Motion>) -> RGBColor {
    match m {
        Some(Motion::Period(1)) => RGBColor(200, 235, 200),
        Some(Motion::Period(2)) => RGBColor(190, 215, 245),
        Some(Motion::Period(n)) => {
            let s = (*n as u8).min(8) * 12;
            RGBColor(215u8.saturating_sub(s), 195u8.saturating_sub(s / 2), 240)
        }
        Some(Motion::QuasiPeriodic) => RGBColor(250, 230, 160),
        Some(Motion::Chaotic) => RGBColor(245, 175, 170),
        Some(Motion::Undetermined) => RGBColor(225, 210, 235),
        None => RGBColor(210, 210, 210),
    }
}

/// Range of a data set padded by 5 %, at least `min_span` wide.
fn range_at_least(values: impl Iterator<Item = f64>, min_span: f64) -> std::ops::Range<f64> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if lo.is_infinite() || hi.is_infinite() {
        return 0.0..1.0;
    }
    let span = (1.1 * (hi - lo))
        .max(min_span)
        .max(1e-9 * lo.abs().max(hi.abs()))
        .max(1e-300);
    let mid = 0.5 * (lo + hi);
    (mid - 0.5 * span)..(mid + 0.5 * span)
}

/// Range of a data set padded by 5 % (a small range around a constant).
fn range(values: impl Iterator<Item = f64>) -> std::ops::Range<f64> {
    range_at_least(values, 0.0)
}

/// Tick-label formatter for an axis range: enough digits to tell ticks a tenth of the range
/// apart, scientific notation for very large or small magnitudes, and no "-0".
fn ticks(r: &std::ops::Range<f64>) -> impl Fn(&f64) -> String {
    let step = ((r.end - r.start) / 10.0).abs().max(1e-300);
    let mag = r.start.abs().max(r.end.abs());
    move |v: &f64| {
        let v = if v.abs() < 1e-6 * step { 0.0 } else { *v };
        if v == 0.0 {
            "0".into()
        } else if !(1e-3..1e5).contains(&mag) {
            let digits = (mag / step).log10().ceil().clamp(0.0, 8.0) as usize;
            format!("{v:.digits$e}")
        } else {
            let decimals = (-step.log10()).ceil().clamp(0.0, 8.0) as usize;
            format!("{v:.decimals$}")
        }
    }
}

type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;
type Formatter = Box<dyn Fn(&f64) -> String>;

/// Tick formatters for both axes of a chart.
fn axes_format<DB: DrawingBackend>(c: &Chart<'_, DB>) -> (Formatter, Formatter) {
    let (x, y) = (c.x_range(), c.y_range());
    (Box::new(ticks(&x)), Box::new(ticks(&y)))
}

/// Edges (lo, hi) of the cells centred on `values` (increasing): halfway to each neighbour, the
/// outer cells as wide as their inner half, a single value ±0.5.
fn cell_edges(values: &[f64]) -> Vec<(f64, f64)> {
    let n = values.len();
    (0..n)
        .map(|i| {
            let w = |a: usize, b: usize| 0.5 * (values[b] - values[a]);
            let lo = if i > 0 {
                values[i] - w(i - 1, i)
            } else if n > 1 {
                values[0] - w(0, 1)
            } else {
                values[0] - 0.5
            };
            let hi = if i + 1 < n {
                values[i] + w(i, i + 1)
            } else if n > 1 {
                values[i] + w(i - 1, i)
            } else {
                values[0] + 0.5
            };
            (lo, hi)
        })
        .collect()
}

/// The range the cells of [`cell_edges`] cover, from the first one's lower edge to the last
/// one's upper edge; 0..1 for no cell.
fn cells_span(edges: &[(f64, f64)]) -> std::ops::Range<f64> {
    match (edges.first(), edges.last()) {
        (Some(a), Some(z)) => a.0..z.1,
        _ => 0.0..1.0,
    }
}

/// A legend row in `area`: a swatch of each item's colour with its name after it, the items
/// `spacing` pixels apart.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    items: &[(String, RGBColor)],
    spacing: i32,
) -> DrawResult
where
    DB::ErrorType: 'static,
{
    for (i, (name, colour)) in items.iter().enumerate() {
        let x = 10 + spacing * i as i32;
        area.draw(&Rectangle::new([(x, 8), (x + 26, 30)], colour.filled()))
            .map_err(err)?;
        area.draw(&Text::new(name.clone(), (x + 34, 10), (FONT, 17)))
            .map_err(err)?;
    }
    Ok(())
}

/// A map of cells over the grid `x` × `y` (display units, increasing) in `area`: the cell at
/// (x_i, y_j) filled with `colour(j * x.len() + i)`, the axes labelled, an optional caption.
fn heat_map<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    caption: Option<&str>,
    (x, y): (&[f64], &[f64]),
    (x_label, y_label): (&str, &str),
    colour: &dyn Fn(usize) -> RGBColor,
) -> DrawResult
where
    DB::ErrorType: 'static,
{
    let (ex, ey) = (cell_edges(x), cell_edges(y));
    let mut builder = ChartBuilder::on(area);
    if let Some(caption) = caption {
        builder.caption(caption, (FONT, 20));
    }
    let mut c = builder
        .margin(15)
        .x_label_area_size(55)
        .y_label_area_size(90)
        .build_cartesian_2d(cells_span(&ex), cells_span(&ey))
        .map_err(err)?;
    let (fx, fy) = axes_format(&c);
    let nx = ex.len();
    c.draw_series(ey.iter().enumerate().flat_map(|(j, &(y0, y1))| {
        ex.iter().enumerate().map(move |(i, &(x0, x1))| {
            Rectangle::new([(x0, y0), (x1, y1)], colour(j * nx + i).filled())
        })
    }))
    .map_err(err)?;
    c.configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .axis_desc_style((FONT, 19))
        .label_style((FONT, 15))
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .disable_mesh()
        .draw()
        .map_err(err)?;
    Ok(())
}

mod bifurcation;
mod four_panel;
mod probability;

pub use bifurcation::{bifurcation, regime_map, Bifurcation, RegimePlot};
pub use four_panel::{four_panel, FourPanel};
pub use probability::{probability_maps, probability_stack, ProbabilityMaps, ProbabilityPlot};

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::spectrum::amplitude_spectrum;
    use crate::analysis::Motion;

    #[test]
    fn figures_render_to_png_and_svg_with_embedded_text() {
        let dir = std::env::temp_dir().join(format!("beveloid-plot-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let time: Vec<f64> = (0..256).map(|i| i as f64 * 1e-4).collect();
        let x: Vec<f64> = time.iter().map(|t| (2e4 * t).sin()).collect();
        let fig = FourPanel {
            title: "test µm\nsecond line".into(),
            spectrum: amplitude_spectrum(&x, 1e4),
            v: x.iter().map(|v| 2.0 * v).collect(),
            poincare: vec![[0.0, 1.0]],
            time,
            x,
            mesh_frequency: 1e4 / 32.0,
            harmonics: 4,
            periods_shown: 4,
            samples_per_period: 32,
            classification: None,
        };
        let paths = four_panel(&dir.join("four"), &fig).unwrap();
        let svg = std::fs::read_to_string(&paths[1]).unwrap();
        assert!(svg.contains("Phase plane") && svg.contains("frequency f (Hz)"));
        assert!(std::fs::metadata(&paths[0]).unwrap().len() > 10_000);
        let b = Bifurcation {
            title: "b".into(),
            x_label: "x".into(),
            y_label: "y".into(),
            values: vec![1.0, 2.0, 3.0],
            samples: vec![vec![0.0], vec![0.5, 1.0], vec![]],
            motion: vec![Some(Motion::Period(1)), Some(Motion::Period(2)), None],
        };
        let paths = bifurcation(&dir.join("bif"), &b).unwrap();
        assert!(std::fs::read_to_string(&paths[1])
            .unwrap()
            .contains("period-2"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
