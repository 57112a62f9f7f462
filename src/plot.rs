//! SVG plots like the paper's figures: thrust curves compared (Fig. 7), trajectories compared
//! (Fig. 8), and a Fourier fit over its data (Fig. 5); and a campaign's apogee histogram and
//! impact points. Drawn with plotters' SVG backend;
//! text is left to the SVG viewer's fonts.

use std::path::Path;

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::flight::Sample;

/// One named line of a chart.
pub struct Series<'a> {
    pub label: &'a str,
    pub points: Vec<(f64, f64)>,
}

/// A trajectory and its label.
pub struct Run<'a> {
    pub label: &'a str,
    pub samples: &'a [Sample],
}

/// Points drawn per line at most: finer curves are decimated (the last point is kept).
const MAX_POINTS: usize = 2000;
const PANEL: (u32, u32) = (800, 500);
/// Colours of the series in order (black, blue, red, green, purple, orange).
const PALETTE: [RGBColor; 6] = [
    RGBColor(0, 0, 0),
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
];

type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

fn error(path: &Path, e: impl std::fmt::Display) -> String {
    format!("{}: {e}", path.display())
}

/// Fig. 7: the thrust curves, F in N against t in s.
pub fn thrust_curves(path: &Path, title: &str, curves: &[Series]) -> Result<(), String> {
    thrust_panel(path, title, curves, &[])
}

/// One panel of thrust against time: curves and, optionally, data points.
fn thrust_panel(
    path: &Path,
    title: &str,
    curves: &[Series],
    points: &[(f64, f64)],
) -> Result<(), String> {
    let root = SVGBackend::new(path, PANEL).into_drawing_area();
    root.fill(&WHITE).map_err(|e| error(path, e))?;
    let axes = Axes {
        title,
        x: "time, s",
        y: "thrust, N",
    };
    lines(&root, &axes, curves, points).map_err(|e| error(path, e))?;
    root.present().map_err(|e| error(path, e))
}

/// Fig. 8: altitude and speed against time, side by side, and altitude against downrange
/// when the flight is not nearly vertical.
pub fn trajectories(path: &Path, title: &str, runs: &[Run]) -> Result<(), String> {
    let pick = |f: fn(&Sample) -> (f64, f64)| -> Vec<Series> {
        runs.iter()
            .map(|r| Series {
                label: r.label,
                points: r.samples.iter().map(f).collect(),
            })
            .collect()
    };
    let mut panels = vec![
        (
            Axes {
                title: "altitude",
                x: "time, s",
                y: "altitude, km",
            },
            pick(|s| (s.t, s.h / 1e3)),
        ),
        (
            Axes {
                title: "speed",
                x: "time, s",
                y: "speed, m/s",
            },
            pick(|s| (s.t, s.v)),
        ),
    ];
    if downrange_matters(runs) {
        let axes = Axes {
            title: "altitude vs downrange",
            x: "downrange, km",
            y: "altitude, km",
        };
        panels.push((axes, pick(|s| (s.r / 1e3, s.h / 1e3))));
    }
    let size = (PANEL.0 * panels.len() as u32 * 3 / 4, PANEL.1);
    let root = SVGBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(|e| error(path, e))?;
    let root = root
        .titled(title, ("sans-serif", 22))
        .map_err(|e| error(path, e))?;
    for (area, (axes, series)) in root.split_evenly((1, panels.len())).iter().zip(&panels) {
        lines(area, axes, series, &[]).map_err(|e| error(path, e))?;
    }
    root.present().map_err(|e| error(path, e))
}

/// Downrange is worth a panel when it reaches 5 % of the altitude.
fn downrange_matters(runs: &[Run]) -> bool {
    let max = |f: fn(&Sample) -> f64| {
        runs.iter()
            .flat_map(|r| r.samples.iter().map(f))
            .fold(0.0, f64::max)
    };
    max(|s| s.r.abs()) > 0.05 * max(|s| s.h)
}

/// Fig. 5: the tabulated points and the fitted curve.
pub fn fit(path: &Path, title: &str, data: &[(f64, f64)], fitted: Series) -> Result<(), String> {
    thrust_panel(path, title, &[fitted], data)
}

/// Bins of a campaign's histogram.
const BINS: usize = 50;

/// A histogram of `values` (a campaign's apogees) with the nominal value marked by a
/// vertical red line.
pub fn histogram(
    path: &Path,
    title: &str,
    x_label: &str,
    values: &[f64],
    nominal: f64,
) -> Result<(), String> {
    let (x0, x1) = padded(values.iter().copied().chain([nominal]), 0.02);
    let width = (x1 - x0) / BINS as f64;
    let mut counts = [0usize; BINS];
    for v in values.iter().filter(|v| v.is_finite()) {
        counts[(((v - x0) / width) as usize).min(BINS - 1)] += 1;
    }
    let top = counts.iter().copied().max().unwrap_or(1).max(1) as f64 * 1.08;
    let axes = Axes {
        title,
        x: x_label,
        y: "flights",
    };
    campaign_panel(path, &axes, (x0, x1), (0.0, top), 60, false, |chart| {
        let bar = ShapeStyle {
            color: PALETTE[1].mix(0.6),
            filled: true,
            stroke_width: 0,
        };
        chart.draw_series(counts.iter().enumerate().map(|(k, &c)| {
            let left = x0 + k as f64 * width;
            Rectangle::new([(left, 0.0), (left + width, c as f64)], bar)
        }))?;
        chart
            .draw_series(LineSeries::new(
                [(nominal, 0.0), (nominal, top)],
                line_style(2),
            ))?
            .label("nominal flight")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], line_style(2)));
        Ok(())
    })
}

/// A campaign's landing zone on the ground, metres east and north of the pad at the same
/// scale on both axes: the landing points (an even subset of at most 20,000), closed rings
/// (the confidence ellipses, labelled), the pad at (0, 0), the mean landing point and the
/// nominal flight's landing point.
pub fn landing_map(
    path: &Path,
    title: &str,
    points: &[(f64, f64)],
    rings: &[(String, Vec<(f64, f64)>)],
    mean: Option<(f64, f64)>,
    nominal: (f64, f64),
) -> Result<(), String> {
    const SIZE: (u32, u32) = (800, 720);
    const TITLE: u32 = 36;
    const MARGIN: u32 = 12;
    const X_LABELS: u32 = 40;
    const Y_LABELS: u32 = 80;
    let all = || {
        points
            .iter()
            .chain(rings.iter().flat_map(|r| r.1.iter()))
            .chain(mean.iter())
            .chain([&(0.0, 0.0), &nominal])
            .filter(|p| p.0.is_finite() && p.1.is_finite())
    };
    let (e0, e1) = all().fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.0), b.max(p.0)));
    let (n0, n1) = all().fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.1), b.max(p.1)));
    // One metre is as many pixels east as north: the wider extent sets the scale.
    let (w, h) = (
        f64::from(SIZE.0 - 2 * MARGIN - Y_LABELS),
        f64::from(SIZE.1 - TITLE - 2 * MARGIN - X_LABELS),
    );
    let per_px = ((e1 - e0) / w).max((n1 - n0) / h).max(1e-3) * 1.1;
    let (ce, cn) = (0.5 * (e0 + e1), 0.5 * (n0 + n1));
    let (x0, x1) = (ce - 0.5 * w * per_px, ce + 0.5 * w * per_px);
    let (y0, y1) = (cn - 0.5 * h * per_px, cn + 0.5 * h * per_px);
    let stride = points.len().div_ceil(20_000).max(1);
    let root = SVGBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(|e| error(path, e))?;
    let plot = || -> DrawResult {
        let (top, body) = root.split_vertically(TITLE);
        top.titled(title, ("sans-serif", 20))?;
        let mut chart = ChartBuilder::on(&body)
            .margin(MARGIN)
            .x_label_area_size(X_LABELS)
            .y_label_area_size(Y_LABELS)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        let (fx, fy) = (tick_format(x1 - x0), tick_format(y1 - y0));
        chart
            .configure_mesh()
            .x_desc("east of the pad, m")
            .y_desc("north of the pad, m")
            .x_label_formatter(&fx)
            .y_label_formatter(&fy)
            .light_line_style(WHITE.mix(0.0))
            .draw()?;
        let dot = ShapeStyle {
            color: PALETTE[1].mix(0.4),
            filled: true,
            stroke_width: 0,
        };
        let label = if stride > 1 {
            format!("landing points (every {stride})")
        } else {
            "landing points".into()
        };
        chart
            .draw_series(
                points
                    .iter()
                    .step_by(stride)
                    .map(|&p| Circle::new(p, 2, dot)),
            )?
            .label(label)
            .legend(move |(x, y)| Circle::new((x + 12, y), 2, dot));
        for (k, (name, ring)) in rings.iter().enumerate() {
            let style = line_style([3, 5, 4][k % 3]);
            chart
                .draw_series(LineSeries::new(ring.iter().copied(), style))?
                .label(name.as_str())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], style));
        }
        let pad = ShapeStyle {
            color: BLACK.to_rgba(),
            filled: true,
            stroke_width: 1,
        };
        chart
            .draw_series([TriangleMarker::new((0.0, 0.0), 7, pad)])?
            .label("pad")
            .legend(move |(x, y)| TriangleMarker::new((x + 12, y), 5, pad));
        if let Some(m) = mean {
            let style = ShapeStyle {
                color: PALETTE[3].to_rgba(),
                filled: true,
                stroke_width: 1,
            };
            chart
                .draw_series([Circle::new(m, 4, style)])?
                .label("mean landing point")
                .legend(move |(x, y)| Circle::new((x + 12, y), 4, style));
        }
        let mark = ShapeStyle {
            color: PALETTE[2].to_rgba(),
            filled: true,
            stroke_width: 2,
        };
        chart
            .draw_series([Cross::new(nominal, 8, mark)])?
            .label("nominal landing")
            .legend(move |(x, y)| Cross::new((x + 12, y), 6, mark));
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.4))
            .draw()?;
        root.present()
    };
    plot().map_err(|e| error(path, e))
}

type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// One campaign plot in `path`: the axes (the y ticks formatted to the range when
/// `format_y`), the series `draw` puts on them, and a boxed legend.
fn campaign_panel(
    path: &Path,
    axes: &Axes,
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
    y_label_area: u32,
    format_y: bool,
    draw: impl FnOnce(&mut Chart) -> DrawResult,
) -> Result<(), String> {
    let root = SVGBackend::new(path, PANEL).into_drawing_area();
    root.fill(&WHITE).map_err(|e| error(path, e))?;
    let plot = || -> DrawResult {
        let mut chart = ChartBuilder::on(&root)
            .caption(axes.title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(y_label_area)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        let (fx, fy) = (tick_format(x1 - x0), tick_format(y1 - y0));
        let mut mesh = chart.configure_mesh();
        mesh.x_desc(axes.x)
            .y_desc(axes.y)
            .x_label_formatter(&fx)
            .light_line_style(WHITE.mix(0.0));
        if format_y {
            mesh.y_label_formatter(&fy);
        }
        mesh.draw()?;
        draw(&mut chart)?;
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()?;
        root.present()
    };
    plot().map_err(|e| error(path, e))
}

/// Title and axis labels of a panel.
struct Axes<'a> {
    title: &'a str,
    x: &'a str,
    y: &'a str,
}

type DrawResult =
    Result<(), DrawingAreaErrorKind<<SVGBackend<'static> as DrawingBackend>::ErrorType>>;

/// One panel: the lines, and `marks` as circles labelled "data".
fn lines(area: &Area, axes: &Axes, series: &[Series], marks: &[(f64, f64)]) -> DrawResult {
    let all = || series.iter().flat_map(|s| s.points.iter()).chain(marks);
    let (x0, x1) = padded(all().map(|p| p.0), 0.02);
    let (y0, y1) = padded(all().map(|p| p.1), 0.05);
    let mut chart = ChartBuilder::on(area)
        .caption(axes.title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    let (fx, fy) = (tick_format(x1 - x0), tick_format(y1 - y0));
    chart
        .configure_mesh()
        .x_desc(axes.x)
        .y_desc(axes.y)
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .light_line_style(WHITE.mix(0.0))
        .draw()?;
    let curves: Vec<Vec<(f64, f64)>> = series.iter().map(|s| decimate(&s.points)).collect();
    for (k, (s, pts)) in series.iter().zip(&curves).enumerate() {
        let style = line_style(k);
        let pts = pts.iter().copied();
        // Every line after the second is dashed, so that coinciding curves stay visible.
        if k >= 2 {
            chart.draw_series(DashedLineSeries::new(pts, 10, 6, style))?
        } else {
            chart.draw_series(LineSeries::new(pts, style))?
        }
        .label(s.label)
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], style));
    }
    if !marks.is_empty() {
        let style = ShapeStyle {
            color: PALETTE[2].to_rgba(),
            filled: false,
            stroke_width: 1,
        };
        chart
            .draw_series(marks.iter().map(|&p| Circle::new(p, 3, style)))?
            .label("data")
            .legend(move |(x, y)| Circle::new((x + 12, y), 3, style));
    }
    // The legend's size in pixels, as the labels are drawn (about 7 px a character).
    let labels = series
        .iter()
        .map(|s| s.label)
        .chain((!marks.is_empty()).then_some("data"));
    let (count, longest) = labels.fold((0, 0), |(n, w), l| (n + 1, w.max(l.chars().count())));
    let (w, h) = chart.plotting_area().dim_in_pixel();
    let size = (
        (longest * 7 + 60) as f64 / w as f64,
        (count * 19 + 20) as f64 / h as f64,
    );
    let mut paths: Vec<&[(f64, f64)]> = curves.iter().map(|c| c.as_slice()).collect();
    paths.push(marks);
    let position = legend_spot(&paths, (x0, x1), (y0, y1), size);
    chart
        .configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.4))
        .draw()
}

/// Tick labels with as many decimals as a tenth of the axis range needs.
fn tick_format(range: f64) -> impl Fn(&f64) -> String {
    let decimals = (-(range / 10.0).log10().floor()).clamp(0.0, 6.0) as usize;
    move |v| format!("{v:.decimals$}")
}

/// Where the legend covers the fewest points of the lines (sampled along their segments):
/// `size` is the legend's width and height as fractions of the plot.
fn legend_spot(
    paths: &[&[(f64, f64)]],
    xr: (f64, f64),
    yr: (f64, f64),
    size: (f64, f64),
) -> SeriesLabelPosition {
    use SeriesLabelPosition::*;
    let (w, h) = (size.0.min(1.0), size.1.min(1.0));
    // (position, left, bottom) of each candidate box, in fractions of the plot; y upward.
    let spots = [
        (UpperRight, 1.0 - w, 1.0 - h),
        (UpperLeft, 0.0, 1.0 - h),
        (LowerRight, 1.0 - w, 0.0),
        (LowerLeft, 0.0, 0.0),
        (UpperMiddle, 0.5 - w / 2.0, 1.0 - h),
        (LowerMiddle, 0.5 - w / 2.0, 0.0),
        (MiddleRight, 1.0 - w, 0.5 - h / 2.0),
        (MiddleLeft, 0.0, 0.5 - h / 2.0),
    ];
    let norm = |p: (f64, f64)| ((p.0 - xr.0) / (xr.1 - xr.0), (p.1 - yr.0) / (yr.1 - yr.0));
    let mut samples = Vec::new();
    for path in paths {
        samples.extend(path.iter().map(|&p| norm(p)));
        for seg in path.windows(2) {
            let (a, b) = (norm(seg[0]), norm(seg[1]));
            samples.extend((1..8).map(|k| {
                let s = k as f64 / 8.0;
                (a.0 + s * (b.0 - a.0), a.1 + s * (b.1 - a.1))
            }));
        }
    }
    let covered = |&(_, x, y): &(SeriesLabelPosition, f64, f64)| {
        let pad = 0.02;
        samples
            .iter()
            .filter(|p| p.0 > x - pad && p.0 < x + w + pad && p.1 > y - pad && p.1 < y + h + pad)
            .count()
    };
    // min_by_key keeps the first of equals: the order above is the preference.
    spots
        .into_iter()
        .min_by_key(covered)
        .map_or(UpperRight, |s| s.0)
}

fn line_style(k: usize) -> ShapeStyle {
    ShapeStyle {
        color: PALETTE[k % PALETTE.len()].to_rgba(),
        filled: false,
        stroke_width: 2,
    }
}

/// The range of the values, widened by `pad` of its width above (and below, if it does not
/// start at zero or less): zero stays on the axis when the data start there.
fn padded(values: impl Iterator<Item = f64>, pad: f64) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::MAX, f64::MIN), |(lo, hi), v| (lo.min(v), hi.max(v)));
    if lo > hi {
        return (0.0, 1.0);
    }
    let lo = lo.min(0.0);
    let width = if hi > lo { hi - lo } else { hi.abs().max(1.0) };
    let below = if lo < 0.0 { pad * width } else { 0.0 };
    (lo - below, hi + pad * width)
}

/// At most MAX_POINTS of the points, evenly strided, with the last one kept.
fn decimate(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let stride = points.len().div_ceil(MAX_POINTS).max(1);
    let mut out: Vec<(f64, f64)> = points.iter().copied().step_by(stride).collect();
    if let (Some(&last), Some(&kept)) = (points.last(), out.last()) {
        if last != kept {
            out.push(last);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimation_keeps_the_ends() {
        let pts: Vec<(f64, f64)> = (0..20_001).map(|k| (k as f64, 0.0)).collect();
        let d = decimate(&pts);
        assert!(d.len() <= MAX_POINTS + 1);
        assert_eq!(d[0], pts[0]);
        assert_eq!(d.last(), pts.last());
    }

    #[test]
    fn ranges_start_at_zero_for_positive_data() {
        assert_eq!(padded([2.0, 10.0].into_iter(), 0.0), (0.0, 10.0));
        let (lo, hi) = padded([-1.0, 9.0].into_iter(), 0.1);
        assert!((lo + 2.0).abs() < 1e-12 && (hi - 10.0).abs() < 1e-12);
    }

    #[test]
    fn a_plot_is_written() {
        let dir = std::env::temp_dir().join(format!("apogee-plot-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("f.svg");
        let s = Series {
            label: "line",
            points: vec![(0.0, 1.0), (1.0, 2.0)],
        };
        fit(&path, "test", &[(0.5, 1.5)], s).unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(text.starts_with("<svg") && text.contains("polyline") && text.contains("circle"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
