//! `parkjump sweep`: every combination of rider, snow and air values on one
//! jump (Sec. II.C: "the entire space of possible rider outcomes is mapped").

use crate::cmd::fly::TabletopArgs;
use crate::input::ProfileFormatArgs;
use crate::output::{KeyValues, Run};
use crate::rider::RiderArgs;
use anyhow::{bail, Context};
use clap::Args;
use parkjump::motion::flight::FlightOptions;
use parkjump::motion::slide::SlideOptions;
use parkjump::surfaces::{Profile, StandardTakeoff};
use parkjump::sweep::{sweep_flights, sweep_jump, Axis, ConditionAxes, Sweep};
use serde_json::json;
use std::path::PathBuf;

/// Parses `LO:HI:N` (N evenly spaced values, both ends included) or a single value.
fn axis(text: &str, flag: &str) -> anyhow::Result<Axis> {
    let parts: Vec<&str> = text.split(':').map(str::trim).collect();
    let num = |s: &str| {
        s.parse::<f64>().map_err(|_| anyhow::anyhow!("--{flag}: '{s}' is not a number (give LO:HI:N or one value)"))
    };
    match parts.as_slice() {
        [v] => Ok(Axis::fixed(num(v)?)),
        [lo, hi, n] => {
            let n: usize = n.parse().map_err(|_| anyhow::anyhow!("--{flag}: '{n}' is not a whole number of values"))?;
            Ok(Axis { lo: num(lo)?, hi: num(hi)?, count: n })
        }
        _ => bail!("--{flag}: '{text}' is not LO:HI:N or one value"),
    }
}

#[derive(Debug, Args, serde::Serialize)]
#[command(allow_negative_numbers = true)]
pub struct SweepArgs {
    /// Takeoff angle θ_T, degrees (positive: rising)
    #[arg(long, value_name = "DEG")]
    pub takeoff_deg: f64,
    /// Takeoff speeds, m/s, as LO:HI:N (or one value); omit with the approach flags (speeds from slides)
    #[arg(long, value_name = "LO:HI:N", required_unless_present = "approach_deg")]
    pub speeds_m_s: Option<String>,
    /// Pop speeds, m/s, LO:HI:N or one value (McNeil's field range: -2.6:1.2:N)
    #[arg(long, value_name = "LO:HI:N", default_value = "0", allow_hyphen_values = true)]
    pub pops_m_s: String,
    /// Friction coefficients (with the approach flags), LO:HI:N or one value [default: --friction]
    #[arg(long, value_name = "LO:HI:N")]
    pub frictions: Option<String>,
    /// Drag areas, m², LO:HI:N or one value [default: --cda-m2]
    #[arg(long, value_name = "LO:HI:N")]
    pub cdas_m2: Option<String>,
    /// Air densities, kg/m³, LO:HI:N or one value [default: --air-density]
    #[arg(long, value_name = "LO:HI:N")]
    pub air_densities_kg_m3: Option<String>,
    /// Horizontal winds, m/s (positive downhill), LO:HI:N or one value [default: --wind-m-s]
    #[arg(long, value_name = "LO:HI:N", allow_hyphen_values = true)]
    pub winds_m_s: Option<String>,
    /// Lift-to-drag ratios, LO:HI:N or one value [default: --lift-drag-ratio]
    #[arg(long, value_name = "LO:HI:N")]
    pub lift_drag_ratios: Option<String>,
    /// Rider masses, kg, LO:HI:N or one value [default: --mass-kg]
    #[arg(long, value_name = "LO:HI:N")]
    pub masses_kg: Option<String>,
    /// Approach pitch θ_A, degrees: slide each rider down the standard approach to get the lip speed
    #[arg(long, value_name = "DEG", requires_all = ["approach_length_m", "radius_m"], conflicts_with = "speeds_m_s")]
    pub approach_deg: Option<f64>,
    /// Approach length along the slope, m (with --approach-deg)
    #[arg(long, value_name = "M")]
    pub approach_length_m: Option<f64>,
    /// Transition radius, m (with --approach-deg)
    #[arg(long, value_name = "M")]
    pub radius_m: Option<f64>,
    /// Straight takeoff length, m (with --approach-deg)
    #[arg(long, default_value_t = 4.0, value_name = "M")]
    pub takeoff_length_m: f64,
    #[command(flatten)]
    #[serde(flatten)]
    pub table: TabletopArgs,
    /// A measured landing (x,y with the lip at the origin) instead of a tabletop
    #[arg(long, value_name = "FILE")]
    pub landing_profile: Option<PathBuf>,
    /// EFH criterion, m
    #[arg(long, default_value_t = 1.5, value_name = "M")]
    pub criterion_m: f64,
    /// Write every case to a CSV file
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Print JSON (summary and every case) instead of a summary table
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    #[serde(flatten)]
    pub format: ProfileFormatArgs,
}

pub fn run(a: &SweepArgs, rider: &RiderArgs, run: &mut Run) -> anyhow::Result<()> {
    let c = rider.conditions()?;
    let mut axes = ConditionAxes::fixed(c);
    let set = |s: &Option<String>, flag: &str, into: &mut Axis| -> anyhow::Result<()> {
        if let Some(t) = s {
            *into = axis(t, flag)?;
        }
        Ok(())
    };
    set(&a.frictions, "frictions", &mut axes.friction)?;
    set(&a.cdas_m2, "cdas-m2", &mut axes.cda_m2)?;
    set(&a.air_densities_kg_m3, "air-densities-kg-m3", &mut axes.air_density_kg_m3)?;
    set(&a.winds_m_s, "winds-m-s", &mut axes.wind_x_m_s)?;
    set(&a.lift_drag_ratios, "lift-drag-ratios", &mut axes.lift_drag_ratio)?;
    set(&a.masses_kg, "masses-kg", &mut axes.mass_kg)?;
    let pops = axis(&a.pops_m_s, "pops-m-s")?;
    let surface: Box<dyn Profile> = match &a.landing_profile {
        Some(p) => {
            run.input_file(p);
            Box::new(a.format.load(p, (0.0, 0.0))?.profile)
        }
        None => Box::new(a.table.tabletop().profile()?),
    };
    run.check_outputs(&[a.csv.as_deref()])?;
    let theta = a.takeoff_deg.to_radians();
    let started = std::time::Instant::now();
    let s = match (a.approach_deg, &a.speeds_m_s) {
        (Some(deg), _) => {
            let geo = StandardTakeoff {
                approach_pitch_rad: deg.to_radians(),
                approach_length_m: a.approach_length_m.unwrap_or(0.0),
                radius_m: a.radius_m.unwrap_or(0.0),
                takeoff_angle_rad: theta,
                takeoff_length_m: a.takeoff_length_m,
            };
            sweep_jump(&geo, pops, &axes, &surface, a.criterion_m, &SlideOptions::default(), &FlightOptions::default())?
        }
        (None, Some(speeds)) => {
            let speeds = axis(speeds, "speeds-m-s")?;
            sweep_flights(theta, speeds, pops, &axes, &surface, a.criterion_m, &FlightOptions::default())?
        }
        (None, None) => {
            bail!("give --speeds-m-s, or the approach flags (--approach-deg, --approach-length-m, --radius-m)")
        }
    };
    let elapsed = started.elapsed().as_secs_f64();
    if s.summary.landed == 0 {
        let why = s.cases.iter().find_map(|c| c.failure.clone()).unwrap_or_default();
        bail!("none of the {} cases lands on the landing surface (first failure: {why})", s.summary.cases);
    }
    if s.summary.landed < s.summary.cases {
        run.warn(format!(
            "{} of {} cases did not land (see each case's failure)",
            s.summary.cases - s.summary.landed,
            s.summary.cases
        ));
    }
    if s.summary.over_criterion > 0 {
        run.warn(format!(
            "{} of {} landings have an EFH above {} m",
            s.summary.over_criterion, s.summary.landed, s.summary.criterion_m
        ));
    }
    if let Some(path) = &a.csv {
        write_csv(&s, path, run)?;
    }
    if a.json {
        run.print_json(json!({ "summary": s.summary, "cases": s.cases }));
        return Ok(());
    }
    let m = &s.summary;
    let mut kv = KeyValues::new();
    kv.text("cases", format!("{} ({} landed, {} failed)", m.cases, m.landed, m.cases - m.landed))
        .text(
            &format!("EFH above {} m", m.criterion_m),
            format!(
                "{} cases ({:.1} % of landings)",
                m.over_criterion,
                100.0 * m.over_criterion as f64 / m.landed.max(1) as f64
            ),
        )
        .opt("largest EFH", m.max_efh_m, 2, "m");
    if let Some(i) = m.max_efh_case {
        let w = &s.cases[i];
        kv.text(
            "  for",
            format!(
                "takeoff {:.2} m/s, pop {:.3} m/s, μ {:.3}, C_dA {:.3} m², ρ {:.3} kg/m³, wind {:.2} m/s, lift/drag {:.3}, {:.1} kg",
                w.takeoff_speed_m_s.unwrap_or(f64::NAN),
                w.pop_m_s,
                w.conditions.friction,
                w.conditions.cda_m2,
                w.conditions.air_density_kg_m3,
                w.conditions.wind_x_m_s,
                w.conditions.lift_drag_ratio,
                w.conditions.mass_kg
            ),
        );
    }
    if let Some((lo, hi)) = m.landing_x_range_m {
        kv.text("landings", format!("{lo:.2} m to {hi:.2} m from the lip"));
    }
    if let Some((lo, hi)) = m.takeoff_speed_range_m_s {
        kv.text("takeoff speeds", format!("{lo:.2} to {hi:.2} m/s"));
    }
    kv.num("computed in", elapsed * 1e3, 1, "ms");
    if let Some(first) = s.cases.iter().find_map(|c| c.failure.as_ref()) {
        kv.text("first failure", first.clone());
    }
    println!("Sweep of rider, snow and air (takeoff {}°)\n{}", a.takeoff_deg, kv.render());
    Ok(())
}

fn write_csv(s: &Sweep, path: &std::path::Path, run: &mut Run) -> anyhow::Result<()> {
    use parkjump_io::csv_number as n;
    let mut f = run.files.create(path)?;
    std::io::Write::write_all(&mut f, run.csv_header().as_bytes())
        .with_context(|| format!("cannot write {}", path.display()))?;
    let rows = s.cases.iter().map(|c| {
        vec![
            n(c.takeoff_speed_m_s),
            n(Some(c.pop_m_s)),
            n(Some(c.conditions.friction)),
            n(Some(c.conditions.cda_m2)),
            n(Some(c.conditions.air_density_kg_m3)),
            n(Some(c.conditions.wind_x_m_s)),
            n(Some(c.conditions.lift_drag_ratio)),
            n(Some(c.conditions.mass_kg)),
            n(c.landing_x_m),
            n(c.efh_m),
            n(c.impact_speed_m_s),
            n(c.flight_time_s),
            c.failure.clone().unwrap_or_default(),
        ]
    });
    parkjump_io::write_csv_text(
        &mut f,
        &[
            "takeoff_speed_m_s",
            "pop_m_s",
            "friction",
            "cda_m2",
            "air_density_kg_m3",
            "wind_m_s",
            "lift_drag_ratio",
            "mass_kg",
            "landing_x_m",
            "efh_m",
            "impact_speed_m_s",
            "flight_time_s",
            "reason",
        ],
        rows,
    )
    .with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}
