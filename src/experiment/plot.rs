//! The report's plots, drawn with plotters into memory (PNG and SVG) so that they can be
//! written atomically like every other file.
//!
//! plotters is built without its system font support; the text is set in Ubuntu Light
//! from `epaint_default_fonts`, registered once as plotters' `sans-serif`.

use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::ExperimentError;

/// Plot size in pixels.
const SIZE: (u32, u32) = (960, 560);

/// A series colour per algorithm (match-up order): ASPL-blue, Q-red as in the paper's
/// figures, then more if ever needed.
pub const COLORS: [RGBColor; 4] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
];

static FONT: Once = Once::new();

fn register_font() {
    FONT.call_once(|| {
        // The bytes are a valid TTF shipped by the crate; failing here would be a build bug.
        if plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            epaint_default_fonts::UBUNTU_LIGHT,
        )
        .is_err()
        {
            unreachable!("epaint's Ubuntu Light is a valid font");
        }
    });
}

/// One curve: its legend name, and per point x, mean and the 95 % interval (if defined).
#[derive(Clone, Debug)]
pub struct Band {
    /// Legend name.
    pub name: String,
    /// Colour index into [`COLORS`].
    pub color: usize,
    /// A dashed line (to tell apart two curves of one colour).
    pub dashed: bool,
    /// `(x, mean, interval)` per point.
    pub points: Vec<(f64, f64, Option<(f64, f64)>)>,
}

/// One group of bars: a label and per bar (legend name, colour, value, interval).
#[derive(Clone, Debug)]
pub struct BarGroup {
    /// The group's label on the x axis.
    pub label: String,
    /// `(name, colour, value, interval)` per bar; `None` values leave a gap.
    pub bars: Vec<(String, RGBAColor, Option<f64>, Option<(f64, f64)>)>,
}

/// A plot as PNG bytes and SVG text.
#[derive(Clone, Debug)]
pub struct Rendered {
    /// The PNG file.
    pub png: Vec<u8>,
    /// The SVG file.
    pub svg: String,
}

fn plot_err(e: impl std::fmt::Display) -> ExperimentError {
    ExperimentError::Invalid(format!("cannot draw a plot: {e}"))
}

/// Draws the same picture with `bitmap` on a bitmap and with `vector` on an SVG canvas (one
/// generic drawing function, instantiated twice: a closure cannot be generic).
fn render(
    bitmap: impl Fn(&DrawingArea<BitMapBackend, Shift>) -> Result<(), String>,
    vector: impl Fn(&DrawingArea<SVGBackend, Shift>) -> Result<(), String>,
) -> Result<Rendered, ExperimentError> {
    register_font();
    let (w, h) = SIZE;
    let mut rgb = vec![0u8; (w * h * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, SIZE).into_drawing_area();
        bitmap(&root).map_err(plot_err)?;
        root.present().map_err(plot_err)?;
    }
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        vector(&root).map_err(plot_err)?;
        root.present().map_err(plot_err)?;
    }
    let mut png_bytes = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut png_bytes, w, h);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        // Plots are flat colours: the best deflate with adaptive filters keeps them small.
        enc.set_compression(png::Compression::High);
        enc.set_filter(png::Filter::Adaptive);
        let mut writer = enc.write_header().map_err(plot_err)?;
        writer.write_image_data(&rgb).map_err(plot_err)?;
    }
    Ok(Rendered {
        png: png_bytes,
        svg,
    })
}

/// The y axis of a band plot: its range, the decimals of its labels, and whether a line
/// marks y = 0.
#[derive(Clone, Copy, Debug)]
struct YAxis {
    min: f64,
    max: f64,
    digits: usize,
    zero_line: bool,
}

/// Curves with shaded confidence bands (the paper's figures 4 to 6): x from 0 to `x_max`,
/// y from 0.
pub fn bands(
    title: &str,
    x_desc: &str,
    y_desc: &str,
    x_max: f64,
    series: &[Band],
) -> Result<Rendered, ExperimentError> {
    let y_max = series
        .iter()
        .flat_map(|s| s.points.iter())
        .map(|&(_, m, ci)| ci.map_or(m, |(_, hi)| hi.max(m)))
        .fold(1.0_f64, f64::max)
        * 1.1;
    let y = YAxis {
        min: 0.0,
        max: y_max,
        digits: 0,
        zero_line: false,
    };
    render(
        |root| draw_bands(root, title, x_desc, y_desc, x_max, y, series),
        |root| draw_bands(root, title, x_desc, y_desc, x_max, y, series),
    )
}

/// Like [`bands`], for a quantity that can be negative (a goal difference): the y range
/// holds every band and 0, which a line marks, with labels to one or two decimals when
/// the range is small.
pub fn signed_bands(
    title: &str,
    x_desc: &str,
    y_desc: &str,
    x_max: f64,
    series: &[Band],
) -> Result<Rendered, ExperimentError> {
    let (mut lo, mut hi) = (0.0_f64, 0.0_f64);
    for &(_, m, ci) in series.iter().flat_map(|s| s.points.iter()) {
        let (a, b) = ci.unwrap_or((m, m));
        lo = lo.min(a.min(m));
        hi = hi.max(b.max(m));
    }
    if hi - lo < 1e-9 {
        (lo, hi) = (-1.0, 1.0);
    }
    let pad = 0.08 * (hi - lo);
    let span = hi - lo;
    let y = YAxis {
        min: lo - pad,
        max: hi + pad,
        digits: if span < 1.0 {
            2
        } else if span < 10.0 {
            1
        } else {
            0
        },
        zero_line: true,
    };
    render(
        |root| draw_bands(root, title, x_desc, y_desc, x_max, y, series),
        |root| draw_bands(root, title, x_desc, y_desc, x_max, y, series),
    )
}

fn draw_bands<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    x_desc: &str,
    y_desc: &str,
    x_max: f64,
    y: YAxis,
    series: &[Band],
) -> Result<(), String> {
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(e)?;
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 22))
        .margin(16)
        .x_label_area_size(44)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..x_max, y.min..y.max)
        .map_err(e)?;
    let digits = y.digits;
    chart
        .configure_mesh()
        .x_label_formatter(&|x| format!("{x:.0}"))
        .y_label_formatter(&|v| format!("{v:.digits$}"))
        .x_desc(x_desc)
        .y_desc(y_desc)
        .label_style(("sans-serif", 15))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(e)?;
    if y.zero_line {
        chart
            .draw_series(LineSeries::new(
                [(0.0, 0.0), (x_max, 0.0)],
                BLACK.mix(0.5).stroke_width(1),
            ))
            .map_err(e)?;
    }
    for s in series {
        let color = COLORS[s.color % COLORS.len()];
        let upper: Vec<(f64, f64)> = s
            .points
            .iter()
            .filter_map(|&(x, _, ci)| ci.map(|(_, hi)| (x, hi)))
            .collect();
        if upper.len() == s.points.len() && !upper.is_empty() {
            let lower = s
                .points
                .iter()
                .rev()
                .filter_map(|&(x, _, ci)| ci.map(|(lo, _)| (x, lo.max(y.min))));
            let outline: Vec<(f64, f64)> = upper.iter().copied().chain(lower).collect();
            chart
                .draw_series(std::iter::once(Polygon::new(outline, color.mix(0.18))))
                .map_err(e)?;
        }
        let points = s.points.iter().map(|&(x, m, _)| (x, m));
        let drawn = if s.dashed {
            chart
                .draw_series(DashedLineSeries::new(points, 10, 6, color.stroke_width(2)))
                .map_err(e)?
        } else {
            chart
                .draw_series(LineSeries::new(points, color.stroke_width(2)))
                .map_err(e)?
        };
        // The legend's line in two pieces, touching (solid) or apart (dashed): one
        // element type either way.
        let gap = if s.dashed { (7, 13) } else { (10, 10) };
        drawn.label(s.name.as_str()).legend(move |(x, y)| {
            EmptyElement::at((x, y))
                + PathElement::new(vec![(0, 0), (gap.0, 0)], color.stroke_width(2))
                + PathElement::new(vec![(gap.1, 0), (20, 0)], color.stroke_width(2))
        });
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerRight)
        .label_font(("sans-serif", 16))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(e)?;
    Ok(())
}

/// Grouped bars with error bars (Table 2 beside the paper's figures).
pub fn bars(title: &str, y_desc: &str, groups: &[BarGroup]) -> Result<Rendered, ExperimentError> {
    render(
        |root| draw_bars(root, title, y_desc, groups),
        |root| draw_bars(root, title, y_desc, groups),
    )
}

fn draw_bars<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    y_desc: &str,
    groups: &[BarGroup],
) -> Result<(), String> {
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(e)?;
    let root = root.titled(title, ("sans-serif", 22)).map_err(e)?;
    // A legend strip on top, then one panel per group, each with its own scale: the
    // figures of one group (e.g. collisions) can be far larger than the others'.
    let (legend, panels) = root.split_vertically(36);
    let mut names: Vec<(String, RGBAColor)> = Vec::new();
    for (name, color, _, _) in groups.iter().flat_map(|g| g.bars.iter()) {
        if !names.iter().any(|(n, _)| n == name) {
            names.push((name.clone(), *color));
        }
    }
    let slot = (SIZE.0 as i32 - 40) / names.len().max(1) as i32;
    for (i, (name, color)) in names.iter().enumerate() {
        let x = 30 + i as i32 * slot;
        legend
            .draw(&Rectangle::new([(x, 10), (x + 16, 24)], color.filled()))
            .map_err(e)?;
        legend
            .draw(&Text::new(name.clone(), (x + 22, 9), ("sans-serif", 16)))
            .map_err(e)?;
    }
    let areas = panels.split_evenly((1, groups.len().max(1)));
    for (i, (group, area)) in groups.iter().zip(&areas).enumerate() {
        let y_max = group
            .bars
            .iter()
            .map(|(_, _, v, ci)| ci.map_or(v.unwrap_or(0.0), |(_, hi)| hi.max(v.unwrap_or(0.0))))
            .fold(1.0_f64, f64::max)
            * 1.15;
        let mut chart = ChartBuilder::on(area)
            .caption(group.label.as_str(), ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(12)
            .y_label_area_size(if i == 0 { 64 } else { 48 })
            .build_cartesian_2d(0.0..1.0, 0.0..y_max)
            .map_err(e)?;
        let mut mesh = chart.configure_mesh();
        mesh.disable_x_mesh()
            .x_labels(0)
            .y_label_formatter(&|y| format!("{y:.0}"))
            .label_style(("sans-serif", 14))
            .light_line_style(RGBColor(235, 235, 235));
        if i == 0 {
            mesh.y_desc(y_desc);
        }
        mesh.draw().map_err(e)?;
        let width = 0.8 / group.bars.len().max(1) as f64;
        for (b, (_, color, value, ci)) in group.bars.iter().enumerate() {
            let Some(v) = *value else { continue };
            let x0 = 0.1 + b as f64 * width;
            let x1 = x0 + width * 0.85;
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(x0, 0.0), (x1, v)],
                    color.filled(),
                )))
                .map_err(e)?;
            if let Some((lo, hi)) = *ci {
                chart
                    .draw_series(std::iter::once(ErrorBar::new_vertical(
                        (x0 + x1) / 2.0,
                        lo.max(0.0),
                        v,
                        hi,
                        BLACK.stroke_width(1),
                        8,
                    )))
                    .map_err(e)?;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plots_render_to_png_and_svg() {
        let band = Band {
            name: "aspl".into(),
            color: 0,
            dashed: false,
            points: (1..=5)
                .map(|i| {
                    (
                        f64::from(i) * 20.0,
                        f64::from(i),
                        Some((0.5, f64::from(i) + 1.0)),
                    )
                })
                .collect(),
        };
        let r = bands("t", "games", "goals", 100.0, &[band]).unwrap();
        assert_eq!(&r.png[1..4], b"PNG");
        assert!(r.png.len() > 1000);
        assert!(r.svg.starts_with("<svg") && r.svg.contains("polygon"));
        let g = BarGroup {
            label: "shots".into(),
            bars: vec![(
                "q".into(),
                COLORS[1].to_rgba(),
                Some(40.0),
                Some((30.0, 50.0)),
            )],
        };
        let r = bars("t", "per 100", &[g]).unwrap();
        assert_eq!(&r.png[1..4], b"PNG");
        assert!(r.svg.contains("shots"));
        // A goal difference below zero, one line dashed: both drawn, with the zero line.
        let diff = |dashed: bool, shift: f64| Band {
            name: format!("d{shift}"),
            color: 1,
            dashed,
            points: (0..=4)
                .map(|i| {
                    let m = f64::from(i) * 0.2 - shift;
                    (f64::from(i), m, Some((m - 0.3, m + 0.3)))
                })
                .collect(),
        };
        let r = signed_bands(
            "t",
            "games",
            "diff",
            4.0,
            &[diff(false, 1.0), diff(true, 0.5)],
        )
        .unwrap();
        assert_eq!(&r.png[1..4], b"PNG");
        assert!(
            r.svg.contains("-1.0") && r.svg.contains("polygon"),
            "labels below 0"
        );
        assert!(r.svg.contains("d0.5") && r.svg.contains("d1"));
    }
}
