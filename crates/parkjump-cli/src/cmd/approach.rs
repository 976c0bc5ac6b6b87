//! `parkjump approach`: speed down an approach (straight slope or measured profile).

use crate::input::ProfileFormatArgs;
use crate::output::{KeyValues, Run, Table};
use crate::rider::RiderArgs;
use anyhow::bail;
use clap::Args;
use parkjump::motion::slide::{slide, SlideOptions};
use parkjump::surfaces::{PiecewiseBuilder, Profile};
use serde_json::json;
use std::path::PathBuf;

/// Fraction of terminal speed in the USTPC landing-length rule.
pub const USTPC_TERMINAL_FRACTION: f64 = parkjump::criteria::USTPC_TERMINAL_FRACTION;

#[derive(Debug, Args, serde::Serialize)]
#[command(allow_negative_numbers = true)]
pub struct ApproachArgs {
    /// Pitch of a straight approach, degrees (positive: descending)
    #[arg(long, value_name = "DEG", required_unless_present = "profile")]
    pub slope_deg: Option<f64>,
    /// Length of the straight approach along the slope, m
    #[arg(long, value_name = "M", required_unless_present = "profile")]
    pub length_m: Option<f64>,
    /// A measured approach profile instead (see --format, --units)
    #[arg(long, value_name = "FILE", conflicts_with_all = ["slope_deg", "length_m"])]
    pub profile: Option<PathBuf>,
    /// Speed at the start, m/s (0 = from rest)
    #[arg(long, default_value_t = 0.0, value_name = "M_S")]
    pub start_speed_m_s: f64,
    /// Distance along the surface between printed samples, m
    #[arg(long, default_value_t = 10.0, value_name = "M")]
    pub sample_m: f64,
    /// Print JSON instead of a table
    #[arg(long)]
    pub json: bool,
    /// Write the samples (every --sample-m along the surface) to a CSV file
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Write a figure (speed along the approach, terminal speed, the USTPC 80 % line) to an SVG file
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    #[command(flatten)]
    #[serde(flatten)]
    pub format: ProfileFormatArgs,
}

pub fn run(a: &ApproachArgs, rider: &RiderArgs, run: &mut Run) -> anyhow::Result<()> {
    let c = rider.conditions()?;
    let (profile, pitch): (Box<dyn Profile>, Option<f64>) = match (&a.profile, a.slope_deg, a.length_m) {
        (Some(path), _, _) => (Box::new(a.format.load("--profile", path, (0.0, 0.0))?.profile), None),
        (None, Some(deg), Some(len)) => {
            (Box::new(PiecewiseBuilder::new(0.0, 0.0, -deg.to_radians()).line(len).build()?), Some(deg.to_radians()))
        }
        _ => bail!("give --slope-deg and --length-m, or --profile FILE"),
    };
    let start_x = profile.x_start_m();
    let s = slide(&profile, start_x, a.start_speed_m_s, &c, &SlideOptions::default())?;
    parkjump::ranges::check_rows("--sample-m", a.sample_m, s.last.s_m)?;
    let samples = s.samples_every_m(&profile, a.sample_m);
    let terminal = pitch.and_then(|p| c.terminal_speed_m_s(p));
    let d80 = pitch.and_then(|p| c.distance_to_terminal_fraction_m(p, USTPC_TERMINAL_FRACTION));
    let check = pitch.map(|p| parkjump::criteria::straight_approach_criterion(&c, p, s.last.s_m));
    if let Some(p) = &a.profile {
        run.input_file(p);
    }
    run.check_outputs(&[("--csv", a.csv.as_deref()), ("--svg", a.svg.as_deref())])?;
    if let Some(path) = &a.csv {
        let rows =
            samples.iter().map(|p| vec![p.s_m, p.x_m, p.y_m, p.t_s, p.speed_m_s, p.radial_accel_g, p.normal_accel_g]);
        run.csv_numbers(path, &["s_m", "x_m", "y_m", "t_s", "speed_m_s", "radial_accel_g", "normal_accel_g"], rows)?;
    }
    if let Some(path) = &a.svg {
        let fine = s.samples_every_m(&profile, (s.last.s_m / 300.0).max(0.05));
        let mut chart = parkjump_plot::Chart::new("", "distance along the approach (m)", "speed (m/s)").line(
            "speed",
            fine.iter().map(|p| (p.s_m, p.speed_m_s)).collect(),
            parkjump_plot::Color::palette(0),
        );
        if let Some(vt) = terminal {
            chart = chart.hline(vt, format!("terminal speed {vt:.1} m/s (Eq. 6)"), parkjump_plot::Color::GREY).hline(
                USTPC_TERMINAL_FRACTION * vt,
                format!("80 % of terminal (USTPC): {:.1} m/s", USTPC_TERMINAL_FRACTION * vt),
                parkjump_plot::Color::CRITERION,
            );
        }
        if let (Some(d), Some(vt)) = (d80.filter(|&d| d <= s.last.s_m), terminal) {
            chart = chart.mark(d, USTPC_TERMINAL_FRACTION * vt, format!("80 % at {d:.0} m"));
        }
        let fig = parkjump_plot::Figure::new(
            "Speed down the approach",
            format!(
                "{}; m = {} kg, C_dA = {} m², ρ = {:.3} kg/m³, μ = {}; from {} m/s",
                pitch.map_or("measured profile".to_string(), |p| format!("{:.1}° slope", p.to_degrees())),
                c.mass_kg,
                c.cda_m2,
                c.air_density_kg_m3,
                c.friction,
                a.start_speed_m_s
            ),
            vec![chart],
        );
        run.figure(path, fig)?;
    }
    for k in check.iter().filter(|k| k.pass == Some(false)) {
        run.warn(crate::cmd::design::criterion_warning(k));
    }
    if s.end == parkjump::motion::slide::SlideEnd::LeftSnow {
        run.warn(format!(
            "the rider leaves the snow at x = {:.2} m ({:.1} m along the surface) and flies from there",
            s.last.x_m, s.last.s_m
        ));
    }
    if a.json {
        run.print_json(json!({
            "end_speed_m_s": s.end_speed_m_s(),
            "terminal_speed_m_s": terminal,
            "distance_to_80pct_terminal_m": d80,
            "air_density_kg_m3": c.air_density_kg_m3,
            "length_along_surface_m": s.last.s_m,
            "criteria": check.iter().collect::<Vec<_>>(),
            "time_s": s.duration_s(),
            "left_snow": s.end == parkjump::motion::slide::SlideEnd::LeftSnow,
            "conditions": c,
            "samples": samples,
        }));
    } else {
        let mut kv = KeyValues::new();
        kv.num("speed at the end", s.end_speed_m_s(), 2, "m/s")
            .num("distance along the surface", s.last.s_m, 1, "m")
            .num("time", s.duration_s(), 2, "s")
            .opt("terminal speed (Eq. 6)", terminal, 2, "m/s")
            .opt("distance to 80 % of terminal (USTPC)", d80, 1, "m")
            .num("air density", c.air_density_kg_m3, 3, "kg/m³")
            .num("friction μ", c.friction, 3, "");
        println!(
            "Approach{}\n{}",
            pitch.map_or(String::new(), |p| format!(" ({:.1}° slope)", p.to_degrees())),
            kv.render()
        );
        let mut t = Table::new(&["s (m)", "x (m)", "y (m)", "t (s)", "v (m/s)", "v²κ (g)", "normal (g)"]);
        for p in &samples {
            t.row(vec![
                format!("{:.1}", p.s_m),
                format!("{:.2}", p.x_m),
                format!("{:.2}", p.y_m),
                format!("{:.2}", p.t_s),
                format!("{:.2}", p.speed_m_s),
                format!("{:.2}", p.radial_accel_g),
                format!("{:.2}", p.normal_accel_g),
            ]);
        }
        print!("{}", t.render());
    }
    Ok(())
}
