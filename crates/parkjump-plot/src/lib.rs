#![doc = include_str!("../README.md")]
//!
//! ## Conventions for callers
//!
//! - Data are plain `(x, y)` pairs in whatever SI unit the axis label names;
//!   pixel sizes (line width, marker radius, figure size) are in px, bar widths
//!   are in data units of x.
//! - Non-finite coordinates never panic: they break lines, and are skipped by
//!   markers, bars and bands. A chart with nothing finite says "no data".
//! - All text is XML-escaped; the caller passes plain strings.
//! - The legend lists every series and reference line with a non-empty label
//!   and sits outside the plot area (right, or below when it is wide).
#![warn(missing_docs)]

mod cells;
mod chart;
mod color;
mod figure;
mod svg;
pub mod ticks;

pub use cells::{Cells, ColorScale};
pub use chart::{Axis, Chart, Dash, HLine, Mark, Series, Style};
pub use color::{Color, PALETTE};
pub use figure::Figure;

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(svg: &str) -> roxmltree::Document<'_> {
        match roxmltree::Document::parse(svg) {
            Ok(d) => d,
            Err(e) => panic!("invalid XML: {e}\n{svg}"),
        }
    }

    /// Parses and checks the document wrapper; returns the document.
    fn check_svg(svg: &str) -> roxmltree::Document<'_> {
        let doc = parse(svg);
        let root = doc.root_element();
        assert_eq!(root.tag_name().name(), "svg");
        assert_eq!(root.tag_name().namespace(), Some("http://www.w3.org/2000/svg"));
        for a in ["width", "height", "viewBox", "font-family"] {
            assert!(root.attribute(a).is_some(), "missing {a}");
        }
        assert_eq!(root.attribute("version"), Some("1.1"));
        let bg = root.first_element_child().expect("background rect");
        assert_eq!(bg.tag_name().name(), "rect");
        assert_eq!(bg.attribute("fill"), Some("#ffffff"));
        doc
    }

    fn texts(doc: &roxmltree::Document) -> Vec<String> {
        doc.descendants().filter(|n| n.has_tag_name("text")).map(|n| n.text().unwrap_or("").to_string()).collect()
    }

    fn count(doc: &roxmltree::Document, tag: &str) -> usize {
        doc.descendants().filter(|n| n.has_tag_name(tag)).count()
    }

    fn f(n: roxmltree::Node, a: &str) -> f64 {
        n.attribute(a).unwrap_or_else(|| panic!("missing {a}")).parse().expect("number")
    }

    fn sample() -> Chart {
        Chart::new("Profile", "x (m)", "y (m)")
            .line("surface", vec![(0.0, 0.0), (10.0, -3.0), (20.0, -8.0)], PALETTE[0])
            .markers("samples", vec![(5.0, -1.0)], PALETTE[1])
            .hline(-2.0, "reference", Color::BLACK)
    }

    #[test]
    fn normal_chart_is_valid_svg_with_labels_and_legend() {
        let svg = sample().to_svg(640.0, 360.0);
        let doc = check_svg(&svg);
        let t = texts(&doc);
        for want in ["Profile", "x (m)", "y (m)", "surface", "samples", "reference"] {
            assert!(t.iter().any(|s| s == want), "{want:?} missing from {t:?}");
        }
        assert!(!t.iter().any(|s| s == "no data"));
    }

    #[test]
    fn text_is_escaped() {
        let chart = Chart::new("A & B <test>", "x \"quoted\" (m)", "it's y").line(
            "<&>",
            vec![(0.0, 0.0), (1.0, 1.0)],
            PALETTE[0],
        );
        let svg = chart.to_svg(400.0, 300.0);
        assert!(svg.contains("A &amp; B &lt;test&gt;"));
        assert!(svg.contains("x &quot;quoted&quot; (m)"));
        let doc = check_svg(&svg);
        let t = texts(&doc);
        for want in ["A & B <test>", "x \"quoted\" (m)", "it's y", "<&>"] {
            assert!(t.iter().any(|s| s == want), "{want:?} missing from {t:?}");
        }
    }

    #[test]
    fn empty_chart_and_empty_series_say_no_data() {
        for chart in [
            Chart::new("", "", ""),
            Chart::new("t", "x (m)", "y (m)").line("empty", vec![], PALETTE[0]),
            Chart::new("t", "x (m)", "y (m)").line("nan", vec![(f64::NAN, 1.0)], PALETTE[0]),
        ] {
            let svg = chart.to_svg(300.0, 200.0);
            let doc = check_svg(&svg);
            assert!(texts(&doc).iter().any(|s| s == "no data"), "{svg}");
        }
    }

    #[test]
    fn nan_in_the_middle_splits_a_line_in_two() {
        let chart = Chart::new("", "x (m)", "y (m)").line(
            "broken",
            vec![(0.0, 0.0), (1.0, 1.0), (f64::NAN, 2.0), (3.0, f64::INFINITY), (4.0, 1.0), (5.0, 0.0)],
            PALETTE[0],
        );
        let svg = chart.to_svg(400.0, 300.0);
        let doc = check_svg(&svg);
        assert_eq!(count(&doc, "polyline"), 2);
        assert!(!svg.contains("NaN") && !svg.contains("inf"));
    }

    #[test]
    fn nan_points_are_skipped_for_markers_and_bars() {
        let chart = Chart::new("", "x", "y")
            .markers("m", vec![(0.0, 1.0), (f64::NAN, 1.0), (2.0, 3.0)], PALETTE[0])
            .bars("b", vec![(1.0, 2.0), (f64::NEG_INFINITY, 1.0)], PALETTE[1], 0.5);
        let svg = chart.to_svg(400.0, 300.0);
        let doc = check_svg(&svg);
        let in_group = |class: &str, tag: &str| {
            doc.descendants()
                .filter(|n| n.attribute("class") == Some(class))
                .flat_map(|g| g.children().filter(|c| c.has_tag_name(tag)).collect::<Vec<_>>())
                .count()
        };
        assert_eq!(in_group("series-markers", "circle"), 2);
        assert_eq!(in_group("series-bars", "rect"), 1);
    }

    #[test]
    fn single_point_inputs_render() {
        let line = Chart::new("one", "x (m)", "y (m)").line("p", vec![(5.0, 5.0)], PALETTE[0]);
        let doc_svg = line.to_svg(300.0, 200.0);
        let doc = check_svg(&doc_svg);
        assert_eq!(count(&doc, "polyline"), 0);
        assert!(doc.descendants().any(|n| n.has_tag_name("circle")), "single point is a dot");
        let bars = Chart::new("", "x", "y").bars("b", vec![(0.0, 2.0)], PALETTE[0], 1.0);
        check_svg(&bars.to_svg(300.0, 200.0));
        let eq = Chart::new("", "x", "y").markers("m", vec![(1.0, 1.0)], PALETTE[0]).with_equal_aspect();
        check_svg(&eq.to_svg(300.0, 200.0));
    }

    #[test]
    fn equal_aspect_gives_equal_pixels_per_unit() {
        for (w, h) in [(800.0, 300.0), (300.0, 800.0), (500.0, 500.0)] {
            let chart = Chart::new("profile", "x (m)", "y (m)")
                .line("s", vec![(0.0, 0.0), (60.0, -20.0)], PALETTE[0])
                .with_equal_aspect();
            let l = chart.layout(w, h);
            let px_x = l.x.map(1.0) - l.x.map(0.0);
            let px_y = l.y.map(0.0) - l.y.map(1.0);
            assert!((px_x - px_y).abs() < 1e-9 * px_x, "{w}×{h}: 1 m is {px_x} px in x but {px_y} px in y");
            // The data still fits.
            assert!(l.x.lo <= 0.0 && l.x.hi >= 60.0 && l.y.lo <= -20.0 && l.y.hi >= 0.0);
        }
    }

    #[test]
    fn bars_start_at_zero() {
        let chart = Chart::new("EFH", "x (m)", "EFH (m)").bars("EFH", vec![(1.0, 2.0), (2.0, 1.0)], PALETTE[0], 0.5);
        let l = chart.layout(400.0, 300.0);
        assert_eq!(l.y.lo, 0.0, "autoscale includes 0 without a margin below it");
        let zero_px = l.y.map(0.0);
        let svg = chart.to_svg(400.0, 300.0);
        let doc = check_svg(&svg);
        let bars: Vec<_> = doc
            .descendants()
            .filter(|n| n.attribute("class") == Some("series-bars"))
            .flat_map(|g| g.children().filter(|c| c.has_tag_name("rect")).collect::<Vec<_>>())
            .collect();
        assert_eq!(bars.len(), 2);
        for (bar, value) in bars.iter().zip([2.0, 1.0]) {
            let bottom = f(*bar, "y") + f(*bar, "height");
            assert!((bottom - zero_px).abs() < 0.01, "bar bottom {bottom} vs y=0 at {zero_px}");
            assert!((f(*bar, "y") - l.y.map(value)).abs() < 0.01);
            let w_px = f(*bar, "width");
            assert!((w_px - (l.x.map(0.5) - l.x.map(0.0))).abs() < 0.02, "width in x units");
        }
    }

    #[test]
    fn bars_above_a_fixed_range_start_at_the_axis_bottom() {
        let chart = Chart::new("", "x", "y").bars("b", vec![(1.0, 3.0)], PALETTE[0], 0.5).with_y_range(2.0, 4.0);
        let l = chart.layout(400.0, 300.0);
        let doc_svg = chart.to_svg(400.0, 300.0);
        let doc = check_svg(&doc_svg);
        let bar = doc
            .descendants()
            .find(|n| n.attribute("class") == Some("series-bars"))
            .and_then(|g| g.first_element_child())
            .expect("one bar");
        let bottom = f(bar, "y") + f(bar, "height");
        assert!((bottom - (l.frame.y + l.frame.h)).abs() < 0.01);
    }

    #[test]
    fn autoscale_covers_points_and_hlines() {
        let chart = Chart::new("", "x", "y")
            .line("l", vec![(-3.0, 1.0), (7.0, 2.0), (f64::NAN, 100.0)], PALETTE[0])
            .hline(5.0, "h", Color::BLACK);
        let l = chart.layout(400.0, 300.0);
        assert!(l.x.lo < -3.0 && l.x.hi > 7.0);
        assert!(l.y.lo < 1.0 && l.y.hi > 5.0 && l.y.hi < 6.0);
    }

    #[test]
    fn legend_is_outside_the_plot_area() {
        let long = "a label that is much too long to sit at the right of a small chart";
        for chart in [sample(), sample().line(long, vec![(0.0, 1.0)], PALETTE[2])] {
            let l = chart.layout(500.0, 300.0);
            let g = l.legend.expect("legend");
            let p = l.frame;
            let overlaps =
                g.rect.x < p.x + p.w && p.x < g.rect.x + g.rect.w && g.rect.y < p.y + p.h && p.y < g.rect.y + g.rect.h;
            assert!(!overlaps, "legend {:?} overlaps plot {:?}", g.rect, p);
            assert!(g.rect.x >= 0.0 && g.rect.x + g.rect.w <= 500.0 && g.rect.y + g.rect.h <= 300.0);
        }
    }

    #[test]
    fn right_axis_is_scaled_independently() {
        let chart = Chart::new("", "x (m)", "speed (m/s)")
            .with_y2_label("EFH (m)")
            .line("speed", vec![(0.0, 0.0), (10.0, 20.0)], PALETTE[0])
            .with(Series::line("efh", vec![(0.0, 0.5), (10.0, 1.0)], PALETTE[1]).on_right());
        let l = chart.layout(600.0, 300.0);
        let y2 = l.y2.expect("right axis");
        assert!(y2.hi < 2.0 && l.y.hi > 19.0);
        let svg = chart.to_svg(600.0, 300.0);
        let doc = check_svg(&svg);
        assert!(texts(&doc).iter().any(|s| s == "EFH (m)"));
    }

    #[test]
    fn figure_has_title_subtitle_and_all_charts() {
        let fig = Figure::new(
            "Jump <J1>",
            "takeoff 25° & speed 12 m/s\nsecond line",
            vec![sample(), Chart::new("", "x", "y"), sample()],
        );
        let svg = fig.to_svg();
        let doc = check_svg(&svg);
        let t = texts(&doc);
        assert!(t.iter().any(|s| s == "Jump <J1>"));
        assert!(t.iter().any(|s| s == "takeoff 25° & speed 12 m/s"));
        assert!(t.iter().any(|s| s == "second line"));
        assert_eq!(t.iter().filter(|s| *s == "surface").count(), 2);
        // Clip-path ids are unique within the document.
        let mut ids: Vec<_> = doc.descendants().filter_map(|n| n.attribute("id")).collect();
        let n = ids.len();
        ids.sort();
        ids.dedup();
        assert_eq!(ids.len(), n);
        assert_eq!(n, 3);
    }

    #[test]
    fn empty_figure_is_valid() {
        let fig = Figure::new("", "", vec![]);
        let svg = fig.to_svg();
        check_svg(&svg);
        let bad = Figure { width_px: f64::NAN, height_px_per_chart: -5.0, ..Figure::new("t", "s", vec![sample()]) };
        check_svg(&bad.to_svg());
    }

    #[test]
    fn output_is_deterministic_with_fixed_decimals() {
        let a = sample().to_svg(640.0, 360.0);
        let b = sample().to_svg(640.0, 360.0);
        assert_eq!(a, b);
        let doc = parse(&a);
        let polyline = doc.descendants().find(|n| n.has_tag_name("polyline")).expect("line");
        for pair in polyline.attribute("points").expect("points").split(' ') {
            for coord in pair.split(',') {
                let decimals = coord.split('.').nth(1).map(str::len);
                assert_eq!(decimals, Some(2), "{coord}");
            }
        }
    }

    #[test]
    fn area_and_band_render_polygons() {
        let chart = Chart::new("", "x (m)", "y (m)")
            .with(Series::new(
                "area",
                vec![(0.0, 1.0), (1.0, 2.0), (f64::NAN, 0.0), (2.0, 1.0), (3.0, 1.5)],
                Style::Area { color: PALETTE[0], opacity: 0.3 },
            ))
            .band("snow", vec![(0.0, 3.0), (3.0, 2.0)], vec![(0.0, 2.5), (3.0, 0.5)], PALETTE[5]);
        let svg = chart.to_svg(400.0, 300.0);
        let doc = check_svg(&svg);
        assert_eq!(count(&doc, "polygon"), 3, "two area pieces and one band");
    }

    fn grid(nx: usize, labels: bool) -> Cells {
        let xs: Vec<f64> = (0..nx).map(|i| -2.6 + 0.95 * i as f64).collect();
        let ys = vec![0.04, 0.08, 0.12];
        let values: Vec<Vec<Option<f64>>> = ys
            .iter()
            .enumerate()
            .map(|(j, _)| (0..nx).map(|i| Some(100.0 * (i + j) as f64 / (nx + 1) as f64)).collect())
            .collect();
        let text = if labels {
            values.iter().map(|r| r.iter().map(|v| format!("{:.0} %", v.unwrap())).collect()).collect()
        } else {
            Vec::new()
        };
        Cells {
            xs,
            ys,
            values,
            scale: ColorScale::share(),
            label: "share (%)".into(),
            missing_label: String::new(),
            labels: text,
            centre_ticks: true,
        }
    }

    #[test]
    fn cell_labels_are_written_in_contrast_or_not_at_all() {
        let svg = Chart::new("", "pop (m/s)", "friction μ").with_cells(grid(5, true)).to_svg(800.0, 320.0);
        let doc = check_svg(&svg);
        let g = doc.descendants().find(|n| n.attribute("class") == Some("cell-labels")).expect("labels");
        let labels: Vec<_> = g.children().filter(|c| c.has_tag_name("text")).collect();
        assert_eq!(labels.len(), 15);
        // The darkest cell (0 %, dark brown) is written in white, the pale middle in black.
        let ink = |s: &str| labels.iter().find(|n| n.text() == Some(s)).and_then(|n| n.attribute("fill")).unwrap();
        assert_eq!((ink("0 %"), ink("50 %")), ("#ffffff", "#000000"));
        // The 50 % level of a share is not a criterion: no level line on its colour bar.
        assert!(!svg.contains("colorbar-level"));
        // Too narrow for its labels: none drawn, rather than some.
        let crowded = Chart::new("", "x", "y").with_cells(grid(60, true)).to_svg(400.0, 320.0);
        assert!(!crowded.contains("cell-labels"));
    }

    #[test]
    fn centre_ticks_label_the_cells_values() {
        let chart = Chart::new("", "pop (m/s)", "friction μ").with_cells(grid(5, false));
        let t = texts(&check_svg(&chart.to_svg(800.0, 320.0)));
        for want in ["-2.60", "-1.65", "-0.70", "0.25", "1.20", "0.040", "0.080", "0.120"] {
            assert!(t.iter().any(|s| s == want), "{want} missing from {t:?}");
        }
        // Crowded: every k-th centre, the first kept, labels apart.
        let l = Chart::new("", "x", "y").with_cells(grid(60, false)).layout(400.0, 320.0);
        assert!(l.x_ticks.values.len() < 20 && (l.x_ticks.values[0] + 2.6).abs() < 1e-12, "{:?}", l.x_ticks.values);
    }
}
