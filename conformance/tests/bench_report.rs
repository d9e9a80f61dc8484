//! `minigl bench --report DIR` on a made-up table (no Mesa needed): the plot decodes at
//! its size with a point of each renderer's colour, and the page holds the table and
//! the plot.

use minigl_conformance::bench::{self, Diff, Row, PLOT_SIZE};
use std::path::PathBuf;

fn row(workload: &'static str, renderer: &'static str, profile: &str, ms: f64) -> Row {
    Row {
        workload,
        renderer,
        profile: profile.to_string(),
        threads: Some(1),
        ms_per_frame: ms,
        rate: ("Mtri/s", 1.5),
        vs_llvmpipe: Some(Diff {
            max: (ms.round() as u32 % 7) as u8,
            mean: ms / 100.0,
            over2: 3,
        }),
        vs_reference: None,
        ratio: Some(ms / 10.0),
        ratio_spread: None,
        instructions: None,
        memory: None,
    }
}

fn table() -> Vec<Row> {
    let mut no_mesa = row("W5", "minigl", "exact", 4.0);
    no_mesa.vs_llvmpipe = None;
    vec![
        row("W1", "minigl", "exact", 1.2),
        row("W1", "minigl", "fast", 0.9),
        row("W1", "llvmpipe", "-", 2.5),
        row("W3", "minigl", "reference", 95.0),
        row("W3", "softpipe", "-", 410.0),
        no_mesa,
    ]
}

fn scratch(name: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("minigl-bench-report-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

#[test]
fn the_report_has_a_plot_of_its_size_and_a_page_that_shows_it() {
    let dir = scratch("files");
    let rows = table();
    let files = bench::write_report(&dir, &rows).expect("the report is written");
    assert_eq!(files.html, dir.join("index.html"));

    let png = image::open(&files.png)
        .expect("bench.png decodes")
        .to_rgb8();
    assert_eq!((png.width(), png.height()), PLOT_SIZE);
    // Each plotted renderer's marker colour is present; the page background is white.
    let colours: std::collections::HashSet<[u8; 3]> = png.pixels().map(|p| p.0).collect();
    for c in [
        [0, 114, 178],
        [213, 94, 0],
        [0, 158, 115],
        [204, 121, 167],
        [86, 86, 86],
    ] {
        assert!(colours.contains(&c), "no point of colour {c:?}");
    }
    assert_eq!(png.get_pixel(0, 0).0, [255, 255, 255]);

    let html = std::fs::read_to_string(&files.html).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>"), "{html}");
    assert!(html.contains("<img src=\"bench.png\""), "{html}");
    assert_eq!(html.matches("<tr><td").count(), rows.len(), "{html}");
    assert!(html.contains("<td>95.00</td>"), "{html}");
    assert!(html.contains("<td class=\"t\">softpipe</td>"), "{html}");
    assert!(html.ends_with("</html>\n"));

    let csv = std::fs::read_to_string(&files.csv).unwrap();
    assert_eq!(csv.lines().count(), rows.len() + 1);
    assert!(csv.contains("W3,softpipe,-,1,410.0000,4,4.1000"), "{csv}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_plot_draws_without_a_font_and_with_one() {
    let rows = table();
    let (w, h) = PLOT_SIZE;
    let bare = bench::plot_rgb(&rows, None).expect("no font: points and axes only");
    assert_eq!(bare.len(), (w * h * 3) as usize);
    // Without text the plot still has its points.
    assert!(bare.chunks_exact(3).any(|p| p == [213, 94, 0]));
    if let Some(font) = bench::FONT_FILES
        .iter()
        .find(|p| std::path::Path::new(p).exists())
    {
        let dir = scratch("font");
        let files = bench::write_report(&dir, &rows).unwrap();
        let labelled = image::open(&files.png).unwrap().to_rgb8().into_raw();
        assert_ne!(labelled, bare, "with {font} the plot carries text");
        let _ = std::fs::remove_dir_all(&dir);
    }
}

#[test]
fn an_empty_table_still_makes_a_report() {
    let dir = scratch("empty");
    let files = bench::write_report(&dir, &[]).unwrap();
    let png = image::open(&files.png).unwrap();
    assert_eq!((png.width(), png.height()), PLOT_SIZE);
    let html = std::fs::read_to_string(&files.html).unwrap();
    assert!(html.contains("bench.png") && !html.contains("<tr><td"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn labels_name_the_row() {
    let r = row("W2", "minigl", "exact", 3.0);
    assert_eq!(bench::row_label(&r), "W2 minigl exact ×1");
    let mut s = row("W2", "softpipe", "-", 3.0);
    s.threads = None;
    assert_eq!(bench::row_label(&s), "W2 softpipe");
    let mut l = row("W2", "llvmpipe", "-", 3.0);
    l.threads = None;
    assert_eq!(bench::row_label(&l), "W2 llvmpipe ×def");
}

#[test]
fn errors_beyond_the_scale_sit_in_a_band_above_it() {
    let mut rows = table();
    let mut soft = row("W4", "softpipe", "-", 6700.0);
    soft.threads = None;
    soft.vs_llvmpipe = Some(Diff {
        max: 255,
        mean: 0.09,
        over2: 1056,
    });
    rows.push(soft);
    let (w, h) = PLOT_SIZE;
    let with_band = bench::plot_rgb(&rows, None).unwrap();
    let without = bench::plot_rgb(&table(), None).unwrap();
    // The grey softpipe marker of the 255 row lies in the top tenth of the plot; the
    // other points keep their scale (the W3 softpipe point at |Δ| 4 is drawn in both).
    let grey_rows = |buf: &[u8]| -> Vec<u32> {
        buf.chunks_exact(3)
            .enumerate()
            .filter(|(_, p)| *p == [86, 86, 86])
            .map(|(i, _)| i as u32 / w)
            .collect()
    };
    let top = grey_rows(&with_band).into_iter().min().unwrap();
    assert!(top < h / 10, "top grey row {top}");
    assert!(grey_rows(&without).into_iter().min().unwrap() > h / 10);
    let dir = scratch("band");
    let files = bench::write_report(&dir, &rows).unwrap();
    assert!(files.png.exists());
    let _ = std::fs::remove_dir_all(&dir);
}
