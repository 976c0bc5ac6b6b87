//! `parkjump inversion`: how far a curved takeoff can rotate a rigid rider (Sec. IV).

use crate::input::ProfileFormatArgs;
use crate::output::{KeyValues, Run};
use crate::rider::RiderArgs;
use anyhow::bail;
use clap::Args;
use parkjump::analysis::inversion::{
    inversion, takeoff_from_survey, InversionSpec, InversionThresholds, DEFAULT_FIT_LENGTH_M,
    DEFAULT_STRAIGHT_CURVATURE_TOL_PER_M,
};
use parkjump::surfaces::Profile;
use serde_json::json;
use std::path::PathBuf;

#[derive(Debug, Args, serde::Serialize)]
#[command(allow_negative_numbers = true)]
pub struct InversionArgs {
    /// Takeoff speed v0 at the lip, m/s (the design speed)
    #[arg(long, value_name = "M_S")]
    pub takeoff_speed_m_s: f64,
    /// Radius of concave curvature of the takeoff R_TO, m (omit for a straight takeoff, or give --profile)
    #[arg(long, value_name = "M", conflicts_with = "profile")]
    pub radius_m: Option<f64>,
    /// A surveyed takeoff (x,y or distance-angle; lip at the origin unless --takeoff-x-m): the radius is fitted
    #[arg(long, value_name = "FILE")]
    pub profile: Option<PathBuf>,
    /// Length of the last stretch before the lip over which the radius is fitted, m
    #[arg(long, default_value_t = DEFAULT_FIT_LENGTH_M, value_name = "M")]
    pub fit_length_m: f64,
    /// x of the lip in the profile's coordinates, m
    #[arg(long, default_value_t = 0.0, value_name = "M")]
    pub takeoff_x_m: f64,
    /// Takeoff angle θ_T at the lip, degrees (default with --profile: the surveyed slope at the lip)
    #[arg(long, value_name = "DEG")]
    pub takeoff_deg: Option<f64>,
    /// Landing pitch θ_L at the landing point, degrees (positive: descending)
    #[arg(long, value_name = "DEG")]
    pub landing_deg: f64,
    /// Horizontal jump distance x_L, m
    #[arg(long, value_name = "M")]
    pub jump_distance_m: f64,
    /// Length of the straight part of the takeoff before the lip, m (measured from --profile if omitted)
    #[arg(long, value_name = "M")]
    pub straight_length_m: Option<f64>,
    /// Total backward angle at which to warn, degrees
    #[arg(long, default_value_t = InversionThresholds::default().warn_rad.to_degrees(), value_name = "DEG")]
    pub warn_deg: f64,
    /// Total backward angle counted as dangerous, degrees
    #[arg(long, default_value_t = InversionThresholds::default().danger_rad.to_degrees(), value_name = "DEG")]
    pub danger_deg: f64,
    /// Print JSON instead of a table
    #[arg(long)]
    pub json: bool,
    /// Write a figure (total backward angle against jump distance, with the warning and danger angles) to an SVG file
    #[arg(long, value_name = "FILE")]
    pub svg: Option<std::path::PathBuf>,
    #[command(flatten)]
    #[serde(flatten)]
    pub format: ProfileFormatArgs,
}

pub fn run(a: &InversionArgs, _rider: &RiderArgs, run: &mut Run) -> anyhow::Result<()> {
    let mut fitted = None;
    let mut straight = a.straight_length_m;
    let (radius, takeoff_rad) = match &a.profile {
        Some(path) => {
            run.input_file(path);
            let loaded = a.format.load("--profile", path, (a.takeoff_x_m, 0.0))?;
            let p = &loaded.profile;
            if p.x_end_m() < -1e-6 || p.x_start_m() > -0.5 {
                bail!(
                    "{}: the takeoff survey must end at the lip (x = 0) and reach back at least 0.5 m",
                    path.display()
                );
            }
            // Only the ramp before the lip is the takeoff: a deck or a drop
            // face surveyed past the lip is left out (it bent the surface at
            // the lip of the project's tabletop example down to −20.8°).
            let lip = p.x_end_m().min(0.0);
            let t = takeoff_from_survey(
                &loaded.points_m,
                lip,
                a.fit_length_m,
                &loaded.smoothing,
                DEFAULT_STRAIGHT_CURVATURE_TOL_PER_M,
            )?;
            if straight.is_none() {
                straight = Some(t.straight_length_m);
            }
            // An inclinometer reads the ramp angle at the lip directly.
            let read =
                if a.format.lip_row.is_some() && a.takeoff_deg.is_none() { loaded.lip_takeoff_rad()? } else { None };
            let angle = a.takeoff_deg.map(f64::to_radians).or(read).unwrap_or(t.takeoff_angle_rad);
            let r = t.radius.takeoff_radius_m();
            fitted = Some(t.radius);
            (r, angle)
        }
        None => {
            let Some(t) = a.takeoff_deg else { bail!("give --takeoff-deg (or --profile FILE)") };
            (a.radius_m.unwrap_or(f64::INFINITY), t.to_radians())
        }
    };
    let spec = InversionSpec {
        takeoff_speed_m_s: a.takeoff_speed_m_s,
        takeoff_radius_m: radius,
        takeoff_angle_rad: takeoff_rad,
        landing_pitch_rad: a.landing_deg.to_radians(),
        jump_distance_m: a.jump_distance_m,
        straight_length_m: straight,
        thresholds: InversionThresholds { warn_rad: a.warn_deg.to_radians(), danger_rad: a.danger_deg.to_radians() },
    };
    let inv = inversion(&spec)?;
    if let Some(path) = &a.svg {
        run.check_outputs(&[("--svg", Some(path.as_path()))])?;
        use parkjump_plot::{Chart, Color, Figure};
        // The same takeoff for shorter and longer jumps: the angle grows with the flight time (Eq. 17–19).
        let (mut curve, mut failed) = (Vec::new(), Vec::new());
        for i in 1..=60 {
            let x = a.jump_distance_m * 2.0 * i as f64 / 60.0;
            match inversion(&InversionSpec { jump_distance_m: x, ..spec }) {
                Ok(r) => curve.push((x, r.total_backward_angle_rad.to_degrees())),
                Err(e) => failed.push(format!("jump distance {x:.2} m: {e}")),
            }
        }
        if let Some(first) = failed.first() {
            run.warn(format!(
                "the figure's curve leaves out {} of its 60 jump distances, which cannot be computed (first: {first})",
                failed.len()
            ));
        }
        let chart = Chart::new("", "jump distance x_L (m)", "total backward angle Φ (°)")
            .line("total backward angle (Eq. 19)", curve, Color::palette(0))
            .hline(a.warn_deg, format!("warning from {}°", a.warn_deg), Color::CRITERION)
            .hline(a.danger_deg, format!("danger from {}°: landing on the back", a.danger_deg), Color::GREY)
            .mark(
                a.jump_distance_m,
                inv.total_backward_angle_rad.to_degrees(),
                format!("this jump: {:.0}°", inv.total_backward_angle_rad.to_degrees()),
            );
        let fig = Figure::new(
            format!(
                "Inversion: {:.0}° total backward angle ({})",
                inv.total_backward_angle_rad.to_degrees(),
                format!("{:?}", inv.risk).to_lowercase()
            ),
            format!(
                "takeoff {:.1}°, R_TO = {}; v0 = {} m/s; landing {}°",
                takeoff_rad.to_degrees(),
                if radius.is_finite() { format!("{radius:.2} m") } else { "straight".to_string() },
                a.takeoff_speed_m_s,
                a.landing_deg
            ),
            vec![chart],
        );
        run.figure(path, fig)?;
    }
    if inv.risk != parkjump::analysis::inversion::InversionRisk::Ok {
        run.warn(format!(
            "inversion risk {}: a total backward angle of {:.0}° (warn at {}°, dangerous at {}°)",
            format!("{:?}", inv.risk).to_lowercase(),
            inv.total_backward_angle_rad.to_degrees(),
            a.warn_deg,
            a.danger_deg
        ));
    }
    for (name, ch) in [("USTPC 0.3 s", &inv.ustpc_straight), ("Nordic 0.25 s", &inv.nordic_straight)] {
        if ch.passes == Some(false) {
            run.warn(format!("the straight takeoff is shorter than the {name} rule asks ({:.2} m)", ch.required_m));
        }
    }
    if a.json {
        let mut v = serde_json::to_value(inv)?;
        v["takeoff_radius_m"] = if radius.is_finite() { json!(radius) } else { json!(null) };
        v["takeoff_deg"] = json!(takeoff_rad.to_degrees());
        v["straight_length_m"] = json!(straight);
        // The fitted radius and where it was fitted, flat and with units (as `analyze`'s `radius_fit_*`).
        if let Some(f) = &fitted {
            v["fitted_radius_m"] = json!(f.radius_m);
            v["radius_fit_from_x_m"] = json!(f.from_x_m);
            v["radius_fit_to_x_m"] = json!(f.to_x_m);
            v["radius_fit_length_along_m"] = json!(f.fit_length_along_m);
            v["radius_fit_length_x_m"] = json!(f.fit_length_x_m);
            v["radius_fit_station_count"] = json!(f.stations);
        }
        run.print_json(v);
        return Ok(());
    }
    let mut kv = KeyValues::new();
    match &fitted {
        Some(f) => kv.text(
            "takeoff radius (fitted)",
            format!(
                "{} over x = {:.2} … {:.2} m ({:.2} m along the surface)",
                fmt_r(radius),
                f.from_x_m,
                f.to_x_m,
                f.fit_length_along_m
            ),
        ),
        None => kv.text("takeoff radius", fmt_r(radius)),
    };
    kv.num("takeoff angle", takeoff_rad.to_degrees(), 1, "°")
        .num("inverting angular speed v0/R", inv.omega_rad_s, 3, "rad/s")
        .num("flight time (Eq. 17)", inv.flight_time_s, 2, "s")
        .num("rotation in the air (Eq. 18)", inv.rotation_rad.to_degrees(), 1, "°")
        .num("total backward angle (Eq. 19)", inv.total_backward_angle_rad.to_degrees(), 1, "°")
        .text("risk (rigid-body bound)", format!("{:?}", inv.risk).to_lowercase());
    for (name, c) in [("USTPC 0.3 s", &inv.ustpc_straight), ("Nordic 0.25 s", &inv.nordic_straight)] {
        let verdict = match c.passes {
            Some(true) => "ok",
            Some(false) => "too short",
            None => "straight length not given",
        };
        kv.text(&format!("straight takeoff ({name})"), format!("needs {:.2} m: {verdict}", c.required_m));
    }
    if let Some(s) = straight {
        kv.num("straight takeoff length", s, 2, "m");
    }
    println!("Inversion hazard of the takeoff (Sec. IV)\n{}", kv.render());
    Ok(())
}

fn fmt_r(r: f64) -> String {
    if r.is_finite() {
        format!("{r:.2} m")
    } else {
        "straight (no concave curvature)".into()
    }
}
