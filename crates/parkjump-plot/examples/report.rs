//! Writes a sample three-chart report figure to the path given as the first
//! argument (default `report.svg`), with made-up but plausible numbers.
//!
//! `cargo run -p parkjump-plot --example report -- /tmp/report.svg`

use parkjump_plot::{Chart, Color, Dash, Figure, HLine, Series, Style, PALETTE};

fn main() -> std::io::Result<()> {
    let path = std::env::args().nth(1).unwrap_or_else(|| "report.svg".into());

    // Landing surface: a table top then a 25 % slope, ground below it.
    let surface: Vec<(f64, f64)> = (0..=50)
        .map(|i| {
            let x = i as f64; // m
            let y = if x < 10.0 { 0.0 } else { -0.45 * (x - 10.0) }; // m
            (x, y)
        })
        .collect();
    let ground: Vec<(f64, f64)> = vec![(0.0, -3.0), (50.0, -18.0)];
    let flight: Vec<(f64, f64)> = (0..=60)
        .map(|i| {
            let t = i as f64 * 0.03; // s
            let (vx, vy) = (10.0, 4.0); // m/s
            let x = vx * t;
            let y = 1.0 + vy * t - 4.905 * t * t;
            if y < -0.45 * (x - 10.0).max(0.0) {
                (f64::NAN, f64::NAN)
            } else {
                (x, y)
            }
        })
        .collect();
    let profile = Chart::new("Profile", "x (m)", "y (m)")
        .band("snow", surface.clone(), ground, PALETTE[5])
        .line("landing surface", surface, Color::BLACK)
        .with(Series::line("rider, 12 m/s", flight, PALETTE[1]).dashed(Dash::Dashed))
        .with_equal_aspect();

    let efh: Vec<(f64, f64)> = (1..=12).map(|i| (i as f64 * 3.0, 0.6 + 0.12 * i as f64)).collect();
    let efh_chart = Chart::new("Equivalent fall height", "landing distance (m)", "EFH (m)")
        .bars("EFH", efh, PALETTE[0], 2.0)
        .hline(1.5, "1.5 m criterion", PALETTE[1]);

    let speed: Vec<(f64, f64)> = (0..=40).map(|i| (i as f64, (2.0 * 9.81 * 0.3 * i as f64 + 4.0).sqrt())).collect();
    let mut speed_chart = Chart::new("Approach speed", "distance along approach (m)", "speed (m/s)")
        .with_y2_label("speed (km/h)")
        .line("speed", speed.clone(), PALETTE[2])
        .with(
            Series::new(
                "",
                speed.iter().map(|&(x, v)| (x, v * 3.6)).collect(),
                Style::Line { color: PALETTE[2], width: 0.0, dash: Dash::Solid },
            )
            .on_right(),
        );
    speed_chart.hlines.push(HLine { dash: Dash::Dotted, ..HLine::new(10.0, "target 10 m/s", Color::GREY) });

    let fig = Figure {
        width_px: 820.0,
        height_px_per_chart: 300.0,
        ..Figure::new(
            "Jump J1 <table top> & landing check",
            "takeoff angle 22°, takeoff height 1.0 m, rider mass 75 kg, drag coefficient 0.3, \
             snow friction 0.05; EFH criterion 1.5 m (equivalent to a fall from 1.5 m onto flat ground)",
            vec![profile, efh_chart, speed_chart],
        )
    };
    std::fs::write(&path, fig.to_svg())
}
