//! Writes a figure of edge cases (narrow width, wide legend, no data, NaN
//! gaps, tiny ranges) to the path given as the first argument, for eyeballing.
//!
//! `cargo run -p parkjump-plot --example edge_cases -- /tmp/edge.svg`

use parkjump_plot::{Chart, Color, Figure, Series, Style, PALETTE};

fn main() -> std::io::Result<()> {
    let path = std::env::args().nth(1).unwrap_or_else(|| "edge_cases.svg".into());
    let gap = Chart::new("NaN gap, long legend labels", "time (s)", "height (mm)")
        .line(
            "a first series with a rather long descriptive label",
            vec![(0.0, 0.001), (0.5, 0.0015), (f64::NAN, 0.0), (1.0, 0.0012), (1.5, 0.002)],
            PALETTE[0],
        )
        .markers("second series, also long-ish", vec![(0.25, 0.0011), (1.25, 0.0018)], PALETTE[1])
        .hline(0.0014, "limit & <threshold>", Color::BLACK);
    let empty = Chart::new("Nothing here", "x (m)", "y (m)").line("empty", vec![], PALETTE[0]);
    let area = Chart::new("", "x (m)", "depth (m)").with(Series::new(
        "area under",
        vec![(-5.0, -2.0), (0.0, 3.0), (5.0, 1.0), (10.0, -1.0)],
        Style::Area { color: PALETTE[3], opacity: 0.4 },
    ));
    let fig = Figure::new("Edge cases", "", vec![gap, empty, area]);
    let fig = Figure { width_px: 460.0, height_px_per_chart: 280.0, ..fig };
    std::fs::write(&path, fig.to_svg())
}
