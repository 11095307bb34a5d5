//! PNG line plots of recorded signals (plotters, bitmap backend). Text is drawn
//! with a TrueType font found on the machine (DejaVu Sans, which Debian's
//! `fonts-dejavu-core` and matplotlib both ship); without one the plots are
//! drawn without text.

use plotters::prelude::*;
use plotters::style::{register_font, FontStyle};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// A plot that could not be drawn or written: the file and what plotters
/// reported (its drawing errors are generic over the backend, so the text
/// is kept).
#[derive(Debug, thiserror::Error)]
#[error("{}: {message}", .path.display())]
pub struct PlotError {
    pub path: PathBuf,
    pub message: String,
}

const FONT_PATHS: [&str; 3] = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    ".venv/lib/python3.11/site-packages/matplotlib/mpl-data/fonts/ttf/DejaVuSans.ttf",
];

/// Registers a sans-serif font once; false when none was found.
fn font_available() -> bool {
    static OK: OnceLock<bool> = OnceLock::new();
    *OK.get_or_init(|| {
        for p in FONT_PATHS {
            if let Ok(bytes) = std::fs::read(p) {
                let leaked: &'static [u8] = Box::leak(bytes.into_boxed_slice());
                if register_font("sans-serif", FontStyle::Normal, leaked).is_ok() {
                    return true;
                }
            }
        }
        false
    })
}

/// One series of a panel.
pub struct Series<'a> {
    pub label: String,
    pub y: &'a [f64],
}

/// One panel: title, y-axis label, log scale or not, series over a shared x.
pub struct Panel<'a> {
    pub title: String,
    pub y_label: String,
    pub log_y: bool,
    pub series: Vec<Series<'a>>,
}

const COLORS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
];

/// Draws panels stacked vertically into `path` (PNG), x axis time in s.
pub fn plot_panels(path: &Path, x: &[f64], panels: &[Panel]) -> Result<(), PlotError> {
    let text = font_available();
    let h = 300 * panels.len() as u32;
    let root = BitMapBackend::new(path, (1000, h)).into_drawing_area();
    let err = |message: String| PlotError {
        path: path.to_path_buf(),
        message,
    };
    root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
    let areas = root.split_evenly((panels.len(), 1));
    let (x0, x1) = (
        x.first().copied().unwrap_or(0.0),
        x.last().copied().unwrap_or(1.0).max(1e-9),
    );
    for (area, p) in areas.iter().zip(panels) {
        let vals = p
            .series
            .iter()
            .flat_map(|s| s.y.iter().copied())
            .filter(|v| v.is_finite());
        let vals: Vec<f64> = if p.log_y {
            vals.map(|v| v.abs()).filter(|v| *v > 0.0).collect()
        } else {
            vals.collect()
        };
        let (mut lo, mut hi) = vals
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(*v), b.max(*v))
            });
        if !lo.is_finite() {
            (lo, hi) = if p.log_y { (1e-12, 1.0) } else { (-1.0, 1.0) };
        }
        if hi <= lo {
            hi = lo + if p.log_y { lo.abs().max(1e-300) } else { 1.0 };
        }
        let mut b = ChartBuilder::on(area);
        b.margin(10);
        if text {
            b.caption(&p.title, ("sans-serif", 20))
                .x_label_area_size(35)
                .y_label_area_size(70);
        }
        macro_rules! draw {
            ($chart:expr, $map:expr) => {{
                let mut chart = $chart.map_err(|e| err(e.to_string()))?;
                let mut mesh = chart.configure_mesh();
                let yfmt = |v: &f64| {
                    if p.log_y {
                        format!("{v:.0e}")
                    } else {
                        let a = v.abs();
                        if a != 0.0 && !(1e-3..1e5).contains(&a) {
                            format!("{v:.1e}")
                        } else {
                            format!("{v:.3}")
                                .trim_end_matches('0')
                                .trim_end_matches('.')
                                .to_string()
                        }
                    }
                };
                if text {
                    mesh.x_desc("t (s)")
                        .y_desc(p.y_label.as_str())
                        .y_label_formatter(&yfmt)
                        .x_label_formatter(&|v| format!("{v:.1}"));
                } else {
                    mesh.disable_x_mesh().disable_y_mesh();
                }
                mesh.draw().map_err(|e| err(e.to_string()))?;
                for (i, s) in p.series.iter().enumerate() {
                    let c = COLORS[i % COLORS.len()];
                    let pts: Vec<(f64, f64)> = x
                        .iter()
                        .zip(s.y)
                        .filter_map(|(a, v)| $map(*v).map(|v| (*a, v)))
                        .collect();
                    let ser = chart
                        .draw_series(LineSeries::new(pts, c.stroke_width(2)))
                        .map_err(|e| err(e.to_string()))?;
                    if text {
                        ser.label(s.label.clone()).legend(move |(x, y)| {
                            PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                        });
                    }
                }
                if text && p.series.len() > 1 {
                    chart
                        .configure_series_labels()
                        .background_style(WHITE.mix(0.8))
                        .border_style(BLACK)
                        .draw()
                        .map_err(|e| err(e.to_string()))?;
                }
            }};
        }
        if p.log_y {
            let floor = lo;
            draw!(
                b.build_cartesian_2d(x0..x1, (lo..hi).log_scale()),
                |v: f64| {
                    let a = v.abs();
                    if a.is_finite() {
                        Some(a.max(floor))
                    } else {
                        None
                    }
                }
            );
        } else {
            draw!(
                b.build_cartesian_2d(x0..x1, lo..hi),
                |v: f64| if v.is_finite() { Some(v) } else { None }
            );
        }
    }
    root.present().map_err(|e| err(e.to_string()))
}
