//! `parkjump fly`: one flight from the lip onto a tabletop or a measured landing.

use crate::input::ProfileFormatArgs;
use crate::output::{KeyValues, Run};
use crate::rider::RiderArgs;
use anyhow::bail;
use clap::Args;
use parkjump::impact::energy_bound_height_m;
use parkjump::motion::flight::{fly, FlightOptions, Launch};
use parkjump::ranges::readable as num;
use parkjump::surfaces::{Profile, Tabletop};
use serde_json::json;
use std::path::PathBuf;

/// The landing geometry flags shared with other commands.
#[derive(Debug, Clone, Args, serde::Serialize)]
pub struct TabletopArgs {
    /// Height of the lip above the deck H, m (0 with --deck-m 0: a straight landing from the lip)
    #[arg(long, default_value_t = 1.5, value_name = "M")]
    pub lip_height_m: f64,
    /// Deck length D, m
    #[arg(long, default_value_t = 9.1, value_name = "M")]
    pub deck_m: f64,
    /// Landing pitch θ_L, degrees (positive: descending)
    #[arg(long, default_value_t = 30.0, value_name = "DEG")]
    pub landing_deg: f64,
    /// Horizontal length of the landing slope after the knuckle, m
    #[arg(long, default_value_t = 60.0, value_name = "M")]
    pub landing_length_m: f64,
}

impl TabletopArgs {
    pub fn tabletop(&self) -> Tabletop {
        Tabletop {
            lip_height_m: self.lip_height_m,
            deck_m: self.deck_m,
            landing_pitch_rad: self.landing_deg.to_radians(),
            landing_length_x_m: self.landing_length_m,
        }
    }
}

#[derive(Debug, Args, serde::Serialize)]
#[command(allow_negative_numbers = true)]
pub struct FlyArgs {
    /// Takeoff speed v0 along the ramp at the lip, m/s
    #[arg(long, value_name = "M_S")]
    pub speed_m_s: f64,
    /// Takeoff angle θ_T, degrees (positive: rising)
    #[arg(long, value_name = "DEG", allow_hyphen_values = true)]
    pub takeoff_deg: f64,
    /// Pop: extra speed normal to the ramp, m/s (field range −2.6 to +1.2)
    #[arg(long, default_value_t = 0.0, value_name = "M_S", allow_hyphen_values = true)]
    pub pop_m_s: f64,
    /// Sideways takeoff speed, m/s (gives the lateral landing offset)
    #[arg(long, default_value_t = 0.0, value_name = "M_S", allow_hyphen_values = true)]
    pub lateral_m_s: f64,
    #[command(flatten)]
    #[serde(flatten)]
    pub tabletop: TabletopArgs,
    /// A measured landing (x,y with the lip at the origin unless --takeoff-x-m/--takeoff-y-m) instead of a
    /// tabletop
    #[arg(long, value_name = "FILE")]
    pub landing_profile: Option<PathBuf>,
    /// x of the takeoff lip in --landing-profile's coordinates (x,y data), m (also for --units ft files)
    #[arg(long, default_value_t = 0.0, value_name = "X", requires = "landing_profile")]
    pub takeoff_x_m: f64,
    /// y of the takeoff lip in --landing-profile's coordinates (x,y data), m (also for --units ft files)
    #[arg(long, default_value_t = 0.0, value_name = "Y", requires = "landing_profile")]
    pub takeoff_y_m: f64,
    /// Maximum flight time before giving up, s
    #[arg(long, default_value_t = 30.0, value_name = "S")]
    pub max_flight_time_s: f64,
    /// Print JSON instead of a table
    #[arg(long)]
    pub json: bool,
    /// Write the flight path (41 samples from the lip to the landing: time, position, velocity) to a CSV file
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Write a figure (the flight over the landing, the landing point and its EFH) to an SVG file
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    #[command(flatten)]
    #[serde(flatten)]
    pub format: ProfileFormatArgs,
}

/// A landing that starts past the lip, with the gap before its first point
/// (the edge, x and y in m) at the lower of the lip's height and the edge's:
/// what the air height is measured above there. Nothing is surveyed in the
/// gap, so the air height there is a height above a level, the lower of the
/// two ends the rider crosses the gap between: over a gap jump's edge below
/// the lip, the edge's height; over a step-up's edge above it, the lip's.
/// The rider leaves the lip at that level or above it, so the air height is
/// never negative: measured above a step-up's edge, a rider who never rises
/// to it (and strikes the face) read as much as 0.8 m below the snow.
#[derive(Debug)]
struct OverGap<'a> {
    surface: &'a dyn Profile,
    edge: (f64, f64),
}

impl Profile for OverGap<'_> {
    fn x_start_m(&self) -> f64 {
        self.surface.x_start_m()
    }
    fn x_end_m(&self) -> f64 {
        self.surface.x_end_m()
    }
    fn eval(&self, x_m: f64) -> parkjump::surfaces::SurfacePoint {
        if x_m < self.edge.0 {
            parkjump::surfaces::SurfacePoint { y_m: self.edge.1.min(0.0), slope: 0.0, curvature_per_m: 0.0 }
        } else {
            self.surface.eval(x_m)
        }
    }
}

/// The refusal of a flight from the lip that starts inside the snow of the
/// surveyed landing `path`, whose first point is `first` (x, y from the lip,
/// m): the survey, drawn back from its first point to the lip, lies
/// `depth_m` above it (it starts within a few centimetres past the lip and
/// rises steeper than the takeoff). Only a survey puts snow above the lip,
/// so what to check is where the lip sits in it (--takeoff-x-m,
/// --takeoff-y-m) or the survey, not the rider or a tabletop's flags.
fn starts_inside_survey(path: &std::path::Path, (x0, y0): (f64, f64), depth_m: f64) -> anyhow::Error {
    anyhow::anyhow!(
        "{}: the surveyed landing, drawn back from its first point (x = {x0:.3} m, y = {y0:.3} m, in the lip's frame) \
         to the lip, lies {depth_m:.3} m above the lip, so the rider would leave the lip inside the snow; if the file \
         is in site coordinates, give the lip's position in them with --takeoff-x-m and --takeoff-y-m, or give a \
         --landing-profile that starts at or below the lip",
        path.display()
    )
}

/// The refusal of a flight from the lip into the surveyed landing `path`
/// where it rises steeper than the takeoff at `takeoff_deg` past the lip
/// ([`parkjump::Error::StrikesRisingSurface`]: at `x_m` from the lip the
/// survey is `above_m` above the takeoff line and the path `depth_m` below
/// it, the survey's height there `surface_y_m`). Only a survey puts snow
/// above the takeoff line just past the lip, so what to check is the
/// takeoff angle against it, and where the lip sits in it.
fn strikes_survey(
    path: &std::path::Path,
    takeoff_deg: f64,
    (x_m, surface_y_m): (f64, f64),
    depth_m: f64,
    above_m: f64,
) -> anyhow::Error {
    anyhow::anyhow!(
        "{}: the surveyed landing rises steeper than the {}° takeoff past the lip: at x = {x_m:.3} m from the lip it \
         is {above_m:.3} m above the takeoff line (rising at {:.1}° on average from the lip) and the rider's path \
         {depth_m:.3} m inside it, so the rider strikes it there instead of flying (a landing past the rise would be \
         behind a wall the rider has hit); check --takeoff-deg against the surveyed slope at the lip, and the lip's \
         position in the survey (--takeoff-x-m, --takeoff-y-m)",
        path.display(),
        num(takeoff_deg),
        surface_y_m.atan2(x_m).to_degrees()
    )
}

/// The flight over a surveyed landing that starts past the lip at `edge`
/// (x, y from the lip, m), unless it never reaches the landing because the
/// survey is not where the lip is: a first point on or above the takeoff line
/// (the ramp's direction, or the pop's if steeper) is out of reach of every
/// rider who leaves the lip (gravity bends every path below it), so coming down
/// short of it is refused rather than reported as a strike on a 2000 m step;
/// and a flight that never comes down on or beside the landing (the
/// flight-time limit) says where the landing starts. Both suggest
/// --takeoff-x-m/--takeoff-y-m. A step-up below that line (1 m up, 8 m out)
/// is flown as it is, short or not.
///
/// # Errors
/// As said, exit 2; other flight errors as they are.
fn out_of_reach(
    flown: parkjump::Result<parkjump::motion::flight::Flight>,
    (x0, y0): (f64, f64),
    launch: &Launch,
    path: &std::path::Path,
) -> anyhow::Result<parkjump::motion::flight::Flight> {
    // The ramp's direction, or the steeper one a pop gives: a negative pop
    // that makes this rider miss a step-up says nothing of the survey.
    let angle = launch.with_pop_speed_angle().1.max(launch.takeoff_angle_rad);
    let line_y = x0 * angle.tan();
    let above = y0 >= line_y;
    let start = format!(
        "{}: the surveyed landing starts {} m past and {} m {} the lip (its first point, x = {x0:.2} m, y = {y0:.2} m, \
         in the lip's frame)",
        path.display(),
        num((x0 * 100.0).round() / 100.0),
        num((y0.abs() * 100.0).round() / 100.0),
        if y0 >= 0.0 { "above" } else { "below" }
    );
    let hint =
        "if the file is in site coordinates, give the lip's position in them with --takeoff-x-m and --takeoff-y-m";
    let short = match &flown {
        Ok(f) => f.landing.x_m < x0,
        Err(parkjump::Error::NoLanding { .. }) => true,
        Err(_) => false,
    };
    if above && short {
        bail!(
            "{start}: on or above the takeoff line ({:.2} m at that x, leaving the lip at {:.1}°), which no rider \
             leaving the lip can reach; {hint}",
            line_y,
            angle.to_degrees()
        );
    }
    match flown {
        Err(parkjump::Error::NoLanding { limit_s, x_m, y_m }) => bail!(
            "{start}: the rider comes down short of it, where nothing is surveyed, and is still falling at the flight-time limit of {} s (the mass \
             centre is then at x = {x_m:.2} m, y = {y_m:.2} m); {hint} (or raise --max-flight-time-s)",
            num(limit_s)
        ),
        other => Ok(other?),
    }
}

pub fn run(a: &FlyArgs, rider: &RiderArgs, run: &mut Run) -> anyhow::Result<()> {
    let c = rider.conditions()?;
    if !(a.max_flight_time_s > 0.0 && a.max_flight_time_s <= 600.0) {
        bail!("--max-flight-time-s must be between 0 and 600 s, got {}", a.max_flight_time_s);
    }
    // A surveyed landing that starts past the lip is an edge over a gap, as
    // `analyze` and `envelope` take it: a face below its first point, not the
    // survey's first tangent drawn back to the lip.
    let mut gap_edge = None;
    let mut first_point = (0.0, 0.0);
    let surface: Box<dyn Profile> = match &a.landing_profile {
        Some(p) => {
            run.input_file(p);
            // In metres whatever the file's --units (the flag names say so), as in `analyze`.
            let profile = a.format.load("--landing-profile", p, (a.takeoff_x_m, a.takeoff_y_m))?.profile;
            first_point = (profile.x_start_m(), profile.height_m(profile.x_start_m()));
            gap_edge = parkjump::surfaces::offset::gap_edge_of(&profile);
            match gap_edge {
                Some((x0, _)) => {
                    run.warn(crate::cmd::analyze::starts_past_lip(
                        x0,
                        "over the gap the air height is measured above the lower of the lip's height and the edge's",
                    ));
                    let bare = parkjump::surfaces::OffsetProfile::behind_lip(profile, 0.0, a.takeoff_deg.to_radians());
                    Box::new(bare?)
                }
                // A survey whose first point is the lip, smoothed within its
                // error, may lie a few millimetres above it: lowered onto it,
                // as `analyze` lowers it (the rider leaves from the lip).
                None => {
                    use parkjump::analysis::landing::{LandingOptions, OntoLip};
                    Box::new(OntoLip::new(profile, LandingOptions::default().lip_tolerance_m)?)
                }
            }
        }
        None => Box::new(a.tabletop.tabletop().profile()?),
    };
    let launch = Launch {
        pop_m_s: a.pop_m_s,
        lateral_m_s: a.lateral_m_s,
        ..Launch::from_lip(a.speed_m_s, a.takeoff_deg.to_radians())
    };
    let opts = FlightOptions { max_flight_time_s: a.max_flight_time_s, ..FlightOptions::default() };
    let flown = fly(&launch, &c, &surface, &opts);
    if let (Err(parkjump::Error::StartsBelowSurface { depth_m, .. }), Some(path)) = (&flown, &a.landing_profile) {
        return Err(starts_inside_survey(path, first_point, *depth_m));
    }
    if let (Err(parkjump::Error::StrikesRisingSurface { x_m, y_m, depth_m, above_takeoff_line_m }), Some(path)) =
        (&flown, &a.landing_profile)
    {
        return Err(strikes_survey(path, a.takeoff_deg, (*x_m, y_m + depth_m), *depth_m, *above_takeoff_line_m));
    }
    let f = match (gap_edge, a.landing_profile.as_deref()) {
        (Some(edge), Some(path)) => out_of_reach(flown, edge, &launch, path)?,
        _ => flown?,
    };
    let l = f.landing;
    // Over a gap there is no snow: the air height there is above the edge.
    let (air, air_x) = match gap_edge {
        Some(edge) => f.air_height_m(&OverGap { surface: surface.as_ref(), edge })?,
        None => f.air_height_m(&surface)?,
    };
    let (t_apex, x_apex, y_apex) = f.apex();
    let efh = l.efh_m();
    if let Some((x0, y0)) = gap_edge.filter(|&(x0, _)| l.x_m < x0) {
        run.warn(format!(
            "the rider comes down short of the landing, which starts at x = {x0:.2} m, y = {y0:.2} m: the path meets \
             the step's face at x = {:.2} m, y = {:.2} m (strikes the step or falls into the gap); the EFH shown is \
             that of the face",
            l.x_m, l.y_m
        ));
    }
    run.check_outputs(&[("--csv", a.csv.as_deref()), ("--svg", a.svg.as_deref())])?;
    if let Some(path) = &a.csv {
        let rows: Vec<Vec<f64>> = f
            .samples(41)
            .iter()
            .map(|s| {
                let (p, v) = (s.position_m, s.velocity_m_s);
                vec![s.t_s, p[0], p[1], p[2], v[0], v[1], v[2]]
            })
            .collect();
        run.csv_numbers(path, &["t_s", "x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s"], rows)?;
    }
    if let Some(path) = &a.svg {
        use parkjump_plot::{Chart, Color, Dash, Figure, Series};
        // From the landing's first point (a gap's face is not drawn as snow).
        let start = gap_edge.map_or(surface.x_start_m(), |(x0, _)| x0);
        let x1 = (l.x_m * 1.3).max(start + 1.0).min(surface.x_end_m());
        let x0 = start.max(0.0);
        let ground: Vec<(f64, f64)> =
            (0..=300).map(|i| x0 + (x1 - x0) * i as f64 / 300.0).map(|x| (x, surface.height_m(x))).collect();
        let ramp: Vec<(f64, f64)> =
            (0..=10).map(|i| -3.0 + 0.3 * i as f64).map(|x| (x, x * a.takeoff_deg.to_radians().tan())).collect();
        let surveyed = a.landing_profile.is_some();
        let mut chart = Chart::new("", "x from the lip (m)", "y (m)")
            .with(Series::line("takeoff ramp: modelled at θT", ramp, Color::GREY).dashed(Dash::Dashed))
            .line(if surveyed { "surveyed landing (smoothed)" } else { "tabletop landing" }, ground, Color::palette(0))
            .with(
                Series::line(
                    "rider path",
                    f.samples(120).iter().map(|q| (q.position_m[0], q.position_m[1])).collect(),
                    Color::palette(1),
                )
                .dashed(Dash::Dashed),
            )
            .mark(0.0, 0.0, "lip")
            .mark(l.x_m, l.y_m, format!("landing: EFH {efh:.2} m"));
        if !surveyed {
            let t = a.tabletop.tabletop();
            chart = chart.mark(t.deck_m, -t.lip_height_m, "knuckle");
        }
        let class = match parkjump::criteria::classify_efh(efh, parkjump::criteria::USTPC_EFH_M) {
            parkjump::criteria::EfhClass::Within => "within",
            parkjump::criteria::EfhClass::Over => "over",
        };
        let fig = Figure::new(
            format!("Flight at {} m/s: EFH {efh:.2} m, {class} the 1.5 m criterion", num(a.speed_m_s)),
            format!(
                "takeoff {}°, pop {} m/s; {}; m = {} kg, C_dA = {} m², ρ = {:.3} kg/m³",
                num(a.takeoff_deg),
                num(a.pop_m_s),
                if f.is_closed_form() { "no drag" } else { "with drag" },
                num(c.mass_kg),
                num(c.cda_m2),
                c.air_density_kg_m3
            ),
            vec![chart.with_equal_aspect()],
        );
        run.figure(path, fig)?;
    }
    let path: Vec<_> = f
        .samples(41)
        .iter()
        .map(|s| json!({"t_s": s.t_s, "x_m": s.position_m[0], "y_m": s.position_m[1], "z_m": s.position_m[2]}))
        .collect();
    if a.json {
        if efh > 1.5 {
            run.warn(format!("the landing's EFH {efh:.2} m is above the 1.5 m USTPC criterion"));
        }
        run.print_json(json!({
            "landing_x_m": l.x_m,
            "landing_y_m": l.y_m,
            "lateral_offset_m": l.z_m,
            "impact_speed_m_s": l.speed_m_s(),
            "normal_speed_m_s": l.normal_speed_m_s(),
            "landing_angle_deg": l.landing_angle_rad().to_degrees(),
            "efh_m": efh,
            "energy_bound_m": energy_bound_height_m(efh, c.friction),
            "flight_time_s": f.flight_time_s(),
            "air_height_m": air,
            "air_height_x_m": air_x,
            "apex_x_m": x_apex,
            "apex_y_m": y_apex,
            "apex_t_s": t_apex,
            "closed_form": f.is_closed_form(),
            "conditions": c,
            "path": path,
        }));
    } else {
        let mut kv = KeyValues::new();
        kv.num("landing x", l.x_m, 2, "m")
            .num("landing y", l.y_m, 2, "m")
            .num("lateral offset", l.z_m, 2, "m")
            .num("impact speed", l.speed_m_s(), 2, "m/s")
            .num("angle between path and snow", l.landing_angle_rad().to_degrees(), 1, "°")
            .num("equivalent fall height (EFH)", efh, 2, "m")
            .num("energy bound (Eq. 8) as a height", energy_bound_height_m(efh, c.friction), 2, "m")
            .num("flight time", f.flight_time_s(), 2, "s")
            .num("air height", air, 2, "m")
            .num("apex height above the lip", y_apex, 2, "m");
        // The one classification the figures and the checklist use.
        let verdict = match parkjump::criteria::classify_efh(efh, parkjump::criteria::USTPC_EFH_M) {
            parkjump::criteria::EfhClass::Over => "above the 1.5 m USTPC criterion",
            parkjump::criteria::EfhClass::Within => "within the 1.5 m USTPC criterion",
        };
        kv.text("verdict", verdict);
        if efh > 1.5 {
            run.warn(format!("the landing's EFH {efh:.2} m is above the 1.5 m USTPC criterion"));
        }
        println!(
            "Flight at {} m/s, takeoff {}°, pop {} m/s ({})\n{}",
            num(a.speed_m_s),
            num(a.takeoff_deg),
            num(a.pop_m_s),
            if f.is_closed_form() { "no drag: closed form" } else { "with drag" },
            kv.render()
        );
    }
    Ok(())
}
