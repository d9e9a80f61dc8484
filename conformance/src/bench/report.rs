//! The bench report: `index.html` (the table and the plot), `bench.png` (ms/frame
//! against max |Δ| vs llvmpipe) and `bench.csv`.

use super::{memory_lines, threads_text, Diff, Row};
use crate::report::escape;
use std::path::{Path, PathBuf};

/// Largest max |Δ| the plot's y axis shows to scale; larger ones sit in a band above.
const PLOT_MAX_DIFF: f64 = 16.0;

/// Width and height of the report's plot, `bench.png`.
pub const PLOT_SIZE: (u32, u32) = (1000, 640);

/// The files [`write_report`] wrote.
#[derive(Clone, Debug, PartialEq)]
pub struct ReportFiles {
    /// `index.html`: the table and the plot.
    pub html: PathBuf,
    /// `bench.png`: speed against error.
    pub png: PathBuf,
    /// `bench.csv`: the rows.
    pub csv: PathBuf,
}

/// Font files tried for the plot's text, in order (Debian's `fonts-dejavu-core`
/// first). Without any of them the plot is drawn without text; the HTML table
/// carries the same information.
pub const FONT_FILES: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
    "/usr/share/fonts/liberation/LiberationSans-Regular.ttf",
];

/// The font family name the plot registers its font under.
const PLOT_FONT: &str = "minigl-bench-sans";

/// The first of [`FONT_FILES`] that loads and parses, registered with plotters once
/// per process; `None` when there is none.
fn plot_font() -> Option<&'static str> {
    static FONT: std::sync::OnceLock<Option<Vec<u8>>> = std::sync::OnceLock::new();
    static REGISTERED: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    let bytes = FONT
        .get_or_init(|| FONT_FILES.iter().find_map(|p| std::fs::read(p).ok()))
        .as_deref()?;
    let ok = *REGISTERED.get_or_init(|| {
        plotters::style::register_font(PLOT_FONT, plotters::style::FontStyle::Normal, bytes).is_ok()
    });
    ok.then_some(PLOT_FONT)
}

/// A row's label in the plot and the table: `W2 minigl exact ×2`.
pub fn row_label(r: &Row) -> String {
    let mut s = format!("{} {}", r.workload, r.renderer);
    if r.profile != "-" {
        s.push(' ');
        s.push_str(&r.profile);
    }
    match (r.renderer, r.threads) {
        (_, Some(t)) => s.push_str(&format!(" ×{t}")),
        ("llvmpipe", None) => s.push_str(" ×def"),
        _ => {}
    }
    s
}

/// The colour of a renderer (and minigl profile) in the plot.
fn series_colour(r: &Row) -> plotters::style::RGBColor {
    use plotters::style::RGBColor;
    match (r.renderer, r.profile.as_str()) {
        ("minigl", "exact") => RGBColor(0, 114, 178),
        ("minigl", "fast") => RGBColor(213, 94, 0),
        ("minigl", _) => RGBColor(0, 158, 115),
        ("llvmpipe", _) => RGBColor(204, 121, 167),
        _ => RGBColor(86, 86, 86),
    }
}

/// The rows that can be plotted: a positive, finite time and a comparison with
/// llvmpipe.
fn plotted(rows: &[Row]) -> Vec<(&Row, f64, f64)> {
    rows.iter()
        .filter_map(|r| {
            let d = r.vs_llvmpipe?;
            (r.ms_per_frame.is_finite() && r.ms_per_frame > 0.0).then_some((
                r,
                r.ms_per_frame,
                f64::from(d.max),
            ))
        })
        .collect()
}

/// Draws the speed-against-error plot of `rows` into an RGB8 buffer of
/// [`PLOT_SIZE`]: x is ms/frame on a log scale, y the largest channel |Δ| against
/// llvmpipe (`LP_NUM_THREADS=0`), one labelled point per row that has one. With
/// `font` `None` nothing textual is drawn.
pub fn plot_rgb(rows: &[Row], font: Option<&'static str>) -> Result<Vec<u8>, String> {
    use plotters::prelude::*;
    let (w, h) = PLOT_SIZE;
    let mut buf = vec![255u8; (w * h * 3) as usize];
    let points = plotted(rows);
    {
        let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
        let err = |e: DrawingAreaErrorKind<_>| format!("drawing the bench plot: {e}");
        root.fill(&WHITE).map_err(err)?;
        let (mut lo, mut hi) = points.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), p| {
            (lo.min(p.1), hi.max(p.1))
        });
        if points.is_empty() {
            (lo, hi) = (0.1, 1000.0);
        }
        // Whole decades around the times, so the log axis has labelled ticks.
        let x0 = 10f64.powf(lo.log10().floor());
        let x1 = 10f64.powf((hi.log10() + 0.35).ceil()).max(x0 * 10.0);
        let ymax = points.iter().fold(0.0f64, |m, p| m.max(p.2));
        // Errors beyond PLOT_MAX_DIFF (softpipe's other tie rule) would squash the
        // interesting range: they are drawn in a band above it, labelled with their value.
        let off_scale = ymax > PLOT_MAX_DIFF;
        let y1 = if off_scale {
            PLOT_MAX_DIFF + 2.0
        } else {
            (ymax * 1.15).max(ymax + 2.0)
        };
        let shown = |y: f64| {
            if y > PLOT_MAX_DIFF {
                PLOT_MAX_DIFF + 1.0
            } else {
                y
            }
        };
        let mut builder = ChartBuilder::on(&root);
        builder.margin(20);
        if let Some(f) = font {
            builder
                .caption(
                    "minigl bench: speed against error (one point per workload, renderer, profile)",
                    (f, 20),
                )
                .x_label_area_size(45)
                .y_label_area_size(60);
        }
        let mut chart = builder
            .build_cartesian_2d((x0..x1).log_scale(), -0.5f64..y1)
            .map_err(err)?;
        let mut mesh = chart.configure_mesh();
        mesh.light_line_style(RGBColor(235, 235, 235));
        if let Some(f) = font {
            mesh.x_desc("ms per frame (log scale)")
                .y_desc("max |Δ| against llvmpipe (8-bit channel)")
                .label_style((f, 14))
                .axis_desc_style((f, 16))
                .x_label_formatter(&|x| format!("{x}"))
                .y_label_formatter(&|y| format!("{y:.0}"));
        } else {
            mesh.x_labels(0).y_labels(0);
        }
        mesh.draw().map_err(err)?;
        for &(r, x, y) in &points {
            let c = series_colour(r);
            if y > PLOT_MAX_DIFF {
                chart
                    .draw_series(std::iter::once(TriangleMarker::new(
                        (x, shown(y)),
                        7,
                        c.filled(),
                    )))
                    .map_err(err)?;
            } else {
                chart
                    .draw_series(std::iter::once(Circle::new((x, y), 5, c.filled())))
                    .map_err(err)?;
            }
        }
        if let Some(f) = font {
            // Labels of rows on the same spot are stacked rather than drawn over
            // each other.
            let mut seen: Vec<((i32, i32), i32)> = Vec::new();
            for &(r, x, y) in &points {
                let at = chart.backend_coord(&(x, shown(y)));
                let n = match seen
                    .iter_mut()
                    .find(|(p, _)| (p.0 - at.0).abs() < 40 && (p.1 - at.1).abs() < 6)
                {
                    Some((_, n)) => {
                        *n += 1;
                        *n
                    }
                    None => {
                        seen.push((at, 0));
                        0
                    }
                };
                let pos = (at.0 + 8, at.1 - 7 - 13 * n);
                let label = if y > PLOT_MAX_DIFF {
                    format!("{} (max |Δ| {y}, off scale)", row_label(r))
                } else {
                    row_label(r)
                };
                root.draw(&Text::new(
                    label,
                    pos,
                    (f, 12).into_font().color(&series_colour(r)),
                ))
                .map_err(err)?;
            }
            let skipped = rows.len() - points.len();
            if skipped > 0 {
                root.draw(&Text::new(
                    format!("{skipped} rows without a llvmpipe comparison are in the table only"),
                    (90, h as i32 - 18),
                    (f, 13).into_font().color(&RGBColor(90, 90, 90)),
                ))
                .map_err(err)?;
            }
        }
        root.present().map_err(err)?;
    }
    Ok(buf)
}

/// The rows as a CSV (one header line).
pub fn to_csv(rows: &[Row]) -> String {
    let mut csv =
        String::from("workload,renderer,profile,threads,ms_per_frame,max_diff,mean_diff\n");
    for r in rows {
        csv.push_str(&format!(
            "{},{},{},{},{:.4},{},{}\n",
            r.workload,
            r.renderer,
            r.profile,
            threads_text(r.threads),
            r.ms_per_frame,
            r.vs_llvmpipe.map_or(String::new(), |d| d.max.to_string()),
            r.vs_llvmpipe
                .map_or(String::new(), |d| format!("{:.4}", d.mean)),
        ));
    }
    csv
}

/// The report page: the table of `rows` and the plot `png` (a file name beside it).
pub fn to_html(rows: &[Row], png: &str) -> String {
    let diff_cells = |d: Option<Diff>| match d {
        Some(d) => format!(
            "<td>{}</td><td>{:.3}</td><td>{}</td>",
            d.max, d.mean, d.over2
        ),
        None => "<td>-</td><td>-</td><td>-</td>".to_string(),
    };
    let mut s = String::from(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>minigl bench</title>\n<style>\n\
         body { font-family: sans-serif; margin: 2em; }\n\
         table { border-collapse: collapse; }\n\
         th, td { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: right; }\n\
         th { background: #eee; }\n\
         td.t { text-align: left; }\n\
         </style>\n</head>\n<body>\n<h1>minigl bench</h1>\n",
    );
    s.push_str(&format!(
        "<p><img src=\"{}\" width=\"{}\" height=\"{}\" alt=\"ms per frame (log scale) \
         against max |&Delta;| against llvmpipe, one point per row\"></p>\n",
        escape(png),
        PLOT_SIZE.0,
        PLOT_SIZE.1
    ));
    s.push_str(
        "<p>Median ms per frame after a warm-up frame; |&Delta;| is the largest \
         8-bit channel difference, mean |&Delta;| the mean over the RGB channels, px&gt;2 \
         the pixels differing by more than 2, against llvmpipe with \
         <code>LP_NUM_THREADS=0</code> and against minigl's reference profile.</p>\n\
         <table>\n<tr><th>workload</th><th>renderer</th><th>profile</th><th>threads</th>\
         <th>ms/frame</th><th>rate</th><th>&times; llvmpipe</th>\
         <th>max |&Delta;| llvmpipe</th><th>mean |&Delta;| llvmpipe</th><th>px&gt;2 llvmpipe</th>\
         <th>max |&Delta;| reference</th><th>mean |&Delta;| reference</th>\
         <th>px&gt;2 reference</th></tr>\n",
    );
    for r in rows {
        s.push_str(&format!(
            "<tr><td class=\"t\">{}</td><td class=\"t\">{}</td><td class=\"t\">{}</td>\
             <td>{}</td><td>{:.2}</td><td>{:.1} {}</td><td>{}</td>{}{}</tr>\n",
            escape(r.workload),
            escape(r.renderer),
            escape(&r.profile),
            threads_text(r.threads),
            r.ms_per_frame,
            r.rate.1,
            escape(r.rate.0),
            super::ratio_text(r),
            diff_cells(r.vs_llvmpipe),
            diff_cells(r.vs_reference),
        ));
    }
    s.push_str("</table>\n");
    for line in memory_lines(rows).lines() {
        s.push_str(&format!("<p>{}</p>\n", escape(line)));
    }
    s.push_str("<p>The rows as CSV: <a href=\"bench.csv\">bench.csv</a>.</p>\n</body>\n</html>\n");
    s
}

/// Writes the report of `rows` into `dir` (created if missing): `bench.csv`,
/// `bench.png` (see [`plot_rgb`]) and `index.html` (the table and the plot).
pub fn write_report(dir: &Path, rows: &[Row]) -> Result<ReportFiles, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let files = ReportFiles {
        html: dir.join("index.html"),
        png: dir.join("bench.png"),
        csv: dir.join("bench.csv"),
    };
    std::fs::write(&files.csv, to_csv(rows))
        .map_err(|e| format!("{}: {e}", files.csv.display()))?;
    let rgb = plot_rgb(rows, plot_font())?;
    let image = image::RgbImage::from_raw(PLOT_SIZE.0, PLOT_SIZE.1, rgb)
        .ok_or_else(|| "the bench plot buffer has the wrong size".to_string())?;
    image
        .save(&files.png)
        .map_err(|e| format!("{}: {e}", files.png.display()))?;
    std::fs::write(&files.html, to_html(rows, "bench.png"))
        .map_err(|e| format!("{}: {e}", files.html.display()))?;
    Ok(files)
}
