//! `parkjump takeoff`: the standard approach–transition–takeoff geometry.

use crate::output::{KeyValues, Run};
use crate::rider::RiderArgs;
use clap::Args;
use parkjump::motion::slide::{slide, SlideOptions};
use parkjump::ranges::readable as num;
use parkjump::surfaces::{Profile, StandardTakeoff};
use serde_json::json;

/// USTPC: straight takeoff at least 0.3 s × design speed (1.5 reaction times).
pub const USTPC_STRAIGHT_S: f64 = 0.3;

#[derive(Debug, Args, serde::Serialize)]
#[command(allow_negative_numbers = true)]
pub struct TakeoffArgs {
    #[command(flatten)]
    #[serde(flatten)]
    pub units: crate::units::UnitsArgs,
    /// Approach pitch θ_A, degrees (positive: descending)
    #[arg(long, value_name = "DEG")]
    pub approach_deg: f64,
    /// Takeoff angle θ_T, degrees (positive: rising to the lip)
    #[arg(long, value_name = "DEG")]
    pub takeoff_deg: f64,
    /// Transition radius R, m
    #[arg(long, value_name = "M")]
    pub radius_m: f64,
    /// Straight takeoff length L_TO along the ramp, m
    #[arg(long, default_value_t = 4.0, value_name = "M")]
    pub takeoff_length_m: f64,
    /// Approach length L_A along the slope from a standing start, m: adds speeds and accelerations
    #[arg(long, value_name = "M")]
    pub approach_length_m: Option<f64>,
    /// Print JSON instead of a table
    #[arg(long)]
    pub json: bool,
    /// Write a figure (the approach, transition and takeoff to scale; radial acceleration along it with the
    /// USTPC 2 g limit) to an SVG file; needs --approach-length-m
    #[arg(long, value_name = "FILE", requires = "approach_length_m")]
    pub svg: Option<std::path::PathBuf>,
}

pub fn run(a: &TakeoffArgs, rider: &RiderArgs, run: &mut Run) -> anyhow::Result<()> {
    let geo = StandardTakeoff {
        approach_pitch_rad: a.approach_deg.to_radians(),
        approach_length_m: a.approach_length_m.unwrap_or(0.0),
        radius_m: a.radius_m,
        takeoff_angle_rad: a.takeoff_deg.to_radians(),
        takeoff_length_m: a.takeoff_length_m,
    };
    geo.validate()?;
    let mut out = json!({
        "lip_height_m": geo.lip_height_m(),
        "approach_deg": a.approach_deg,
        "takeoff_deg": a.takeoff_deg,
        "radius_m": a.radius_m,
        "takeoff_length_m": a.takeoff_length_m,
    });
    let mut kv = KeyValues::new();
    kv.num("height of takeoff above the parent slope (Table II)", geo.lip_height_m(), 3, "m");
    if let Some(len) = a.approach_length_m {
        if len.is_nan() || len <= 0.0 {
            anyhow::bail!("--approach-length-m must be > 0, got {len}");
        }
        let c = rider.conditions()?;
        let p = geo.profile()?;
        let s = slide(&p, 0.0, 0.0, &c, &SlideOptions::default())?;
        let (x0, x1) = geo.transition_x_range_m();
        // A slide that does not cross the transition has no peak: an error, never a made-up 0 g.
        let peak = |what: &'static str, f: fn(&parkjump::motion::slide::SlideSample) -> f64| {
            s.peak_between(&p, x0, x1, what, f)?.map(|s| f(&s)).ok_or_else(|| {
                anyhow::anyhow!("{what}: the slide does not cross the transition (x = {x0:.2} m to {x1:.2} m)")
            })
        };
        let radial = peak("the peak radial acceleration", |s| s.radial_accel_g)?;
        let normal = peak("the peak normal acceleration", |s| s.normal_accel_g)?;
        let v = s.end_speed_m_s();
        let need = USTPC_STRAIGHT_S * v;
        let (lx, ly) = geo.lip_m();
        out["takeoff_speed_m_s"] = json!(v);
        out["peak_radial_accel_g"] = json!(radial);
        out["peak_normal_accel_g"] = json!(normal);
        out["straight_takeoff_required_m"] = json!(need);
        out["straight_takeoff_ok"] = json!(a.takeoff_length_m >= need);
        out["lip_x_m"] = json!(lx);
        out["lip_y_m"] = json!(ly);
        out["start_height_above_lip_m"] = json!(-ly);
        out["conditions"] = json!(c);
        if a.takeoff_length_m < need {
            run.warn(format!(
                "the straight takeoff {:.2} m is shorter than the USTPC 0.3 s × speed = {:.2} m",
                a.takeoff_length_m, need
            ));
        }
        if let Some(path) = &a.svg {
            run.check_outputs(&[("--svg", Some(path.as_path()))])?;
            let samples = s.samples_every_m(&p, (s.last.s_m / 400.0).max(0.05));
            let (lx, ly) = geo.lip_m();
            let lo = (x0 - 15.0).max(0.0);
            let near: Vec<_> = samples.iter().filter(|q| q.x_m >= lo).collect();
            use parkjump_plot::{Chart, Color, Figure};
            let side = Chart::new("", "x from the start of the approach (m)", "height (m)")
                .line("snow surface", near.iter().map(|q| (q.x_m, q.y_m)).collect(), Color::palette(0))
                .mark(x0, p.height_m(x0), "transition")
                .mark(x1, p.height_m(x1), "takeoff")
                .mark(lx, ly, "lip")
                .with_equal_aspect();
            let acc = Chart::new("", "x from the start of the approach (m)", "acceleration (g)")
                .line("radial v²/R", near.iter().map(|q| (q.x_m, q.radial_accel_g)).collect(), Color::palette(1))
                .line(
                    "normal g cos α + v²/R",
                    near.iter().map(|q| (q.x_m, q.normal_accel_g)).collect(),
                    Color::palette(2),
                )
                .hline(parkjump::criteria::USTPC_RADIAL_G, "2 g USTPC radial limit", Color::CRITERION);
            let fig = Figure::new(
                format!("Takeoff: peak radial acceleration {radial:.2} g, takeoff speed {v:.1} m/s"),
                format!(
                    "approach {}° × {len} m; transition R = {} m; takeoff {}° × {} m",
                    num(a.approach_deg),
                    num(a.radius_m),
                    num(a.takeoff_deg),
                    num(a.takeoff_length_m)
                ),
                vec![side, acc],
            )
            .with_shared_x();
            run.figure(path, fig)?;
        }
        let checks = [
            parkjump::criteria::radial_criterion(radial, "peak v²/R in the transition"),
            parkjump::criteria::straight_approach_criterion(&c, a.approach_deg.to_radians(), len),
        ];
        for k in checks.iter().filter(|k| k.pass == Some(false)) {
            run.warn(crate::cmd::design::criterion_warning(k));
        }
        out["criteria"] = json!(checks);
        kv.num("takeoff speed", v, 2, "m/s")
            .num("peak radial acceleration v²/R", radial, 2, "g")
            .num("peak normal acceleration g cos α + v²/R", normal, 2, "g")
            .num("straight takeoff needed (0.3 s × speed)", need, 2, "m")
            .text(
                "straight takeoff check",
                if a.takeoff_length_m >= need {
                    "ok".to_string()
                } else {
                    format!("too short: {:.2} m < {:.2} m", a.takeoff_length_m, need)
                },
            )
            .num("start above the lip", -ly, 2, "m");
    }
    if a.json {
        run.print_json(out);
    } else {
        println!(
            "Takeoff: approach {}°, transition R = {} m, takeoff {}° × {} m\n{}",
            num(a.approach_deg),
            num(a.radius_m),
            num(a.takeoff_deg),
            num(a.takeoff_length_m),
            kv.render()
        );
    }
    Ok(())
}
