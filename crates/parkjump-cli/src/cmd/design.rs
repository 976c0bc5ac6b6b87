//! `parkjump design` and `parkjump compare`: a constant-EFH jump on a real
//! slope with its build sheet (Sec. V), and the same slope with a tabletop
//! (Fig. 11).

use crate::input::ProfileFormatArgs;
use crate::output::{KeyValues, Run, Table};
use crate::rider::RiderArgs;
use anyhow::bail;
use clap::Args;
use parkjump::criteria::{self, Criterion};
use parkjump::design::compare::{compare_with_tabletop, TabletopSpec};
use parkjump::design::jump::{design_jump, JumpDesign, JumpSpec, LandingRule, Parent, SpaceBox, TransitionSpec};
use parkjump::design::stakes::{stake_sheet, Landmark, Stake, StakeRow};
use parkjump::motion::flight::{fly, FlightOptions, Launch};
use parkjump::surfaces::Profile;
use parkjump_plot::{Chart, Color, Dash, Figure, Series};
use serde::Deserialize;
use serde_json::json;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::units::M_PER_FT;

/// What the park wants. Every flag can also be given in a TOML file
/// (`--spec`), with the flag's name in snake_case as the key
/// (`slope_deg = 15`); flags given on the command line win. Of two
/// alternatives (`slope_deg`/`terrain`, `approach_length_m`/`start_height_m`,
/// `radius_m`/`transition_max_g`) a flag replaces the file's other one; a
/// file giving both is an error.
#[derive(Debug, Clone, Default, Args, Deserialize, serde::Serialize)]
#[serde(default, deny_unknown_fields)]
pub struct DesignInputs {
    /// Pitch of a straight parent slope, degrees (positive: descending)
    #[arg(long, value_name = "DEG")]
    pub slope_deg: Option<f64>,
    /// A measured parent slope instead: x,y of the ground with the start of the approach at x = 0 (see --units)
    #[arg(long, value_name = "FILE", conflicts_with = "slope_deg")]
    pub terrain: Option<PathBuf>,
    /// Approach length along the slope from the start (rest) to the transition, m
    #[arg(long, value_name = "M")]
    pub approach_length_m: Option<f64>,
    /// Or: height of the start above the lip, m (the approach length is solved for)
    #[arg(long, value_name = "M", conflicts_with = "approach_length_m")]
    pub start_height_m: Option<f64>,
    /// Takeoff angle θ_T, degrees (positive: rising)
    #[arg(long, value_name = "DEG")]
    pub takeoff_deg: Option<f64>,
    /// Equivalent fall height the landing holds at every speed, m
    #[arg(long, value_name = "M")]
    pub efh_m: Option<f64>,
    /// Circular transition radius, m [default: sized from the design speed to --radial-limit-g, the USTPC 2 g]
    #[arg(long, value_name = "M", conflicts_with = "transition_max_g")]
    pub radius_m: Option<f64>,
    /// Clothoid–circle–clothoid transition sized so that the normal acceleration stays under this, g
    #[arg(long, value_name = "G")]
    pub transition_max_g: Option<f64>,
    /// Straight takeoff length, m [default: --straight-takeoff-s (USTPC 0.3 s) × design speed]
    #[arg(long, value_name = "M")]
    pub takeoff_length_m: Option<f64>,
    /// Friction range LO,HI [default: 0.04,0.12]; the design speed uses LO (a single --friction pins it)
    #[arg(long, value_delimiter = ',', value_name = "LO,HI")]
    pub friction_range: Option<Vec<f64>>,
    /// Drag-area range LO,HI, m² [default: 0.279,0.836]; the design speed uses LO (--cda-m2 or --no-drag pins it)
    #[arg(long, value_delimiter = ',', value_name = "LO,HI")]
    pub cda_range_m2: Option<Vec<f64>>,
    /// Pop range LO,HI, m/s [default: -2.6,1.2]
    #[arg(long, value_delimiter = ',', value_name = "LO,HI", allow_hyphen_values = true)]
    pub pop_range_m_s: Option<Vec<f64>>,
    /// Steepest pitch a snowcat can groom, degrees [default: 30]
    #[arg(long, value_name = "DEG")]
    pub buildable_deg: Option<f64>,
    /// Limit on the normal acceleration in the landing transition (bucket), g [default: 3]
    #[arg(long, value_name = "G")]
    pub bucket_max_g: Option<f64>,
    /// Takeoff width, m [default: 4]; the landing is 3× as wide at the design landing point
    #[arg(long, value_name = "M")]
    pub takeoff_width_m: Option<f64>,
    /// Space box: the landing must rejoin the ground within this x from the lip, m
    #[arg(long, value_name = "M")]
    pub space_x_m: Option<f64>,
    /// Space box: deepest snow allowed, m
    #[arg(long, value_name = "M")]
    pub max_snow_depth_m: Option<f64>,
    /// Build-sheet station spacing, in the --units unit [default: 1]
    #[arg(long, value_name = "STEP", value_parser = crate::limits::finite("0.05 m to 50 m between stations, in the --units unit"))]
    pub station_step: Option<f64>,
    /// Use this design speed instead of the computed lip speed, m/s
    #[arg(long, value_name = "M_S")]
    pub design_speed_m_s: Option<f64>,
    /// Pop included in the design path, m/s: e.g. 1.2 keeps riders who pop at the design speed on the
    /// constant-EFH landing [default: 0, the paper's rule, unless a pop in --pop-range-m-s would then land
    /// above 1.5 m EFH: then the top of the pop range, and the snow cost is stated]
    #[arg(long, value_name = "M_S", allow_hyphen_values = true)]
    pub design_pop_m_s: Option<f64>,
    /// Cheaper Fig. 11 rule: the buildable-limit line (not the EFH curve) catches the design path
    #[arg(long)]
    #[serde(default)]
    pub buildable_line: bool,
}

impl DesignInputs {
    /// Flags over file values; of two alternatives, a flag drops the file's other one.
    fn merged(&self, file: &DesignInputs) -> DesignInputs {
        let mut file = file.clone();
        if self.slope_deg.is_some() {
            file.terrain = None;
        }
        if self.terrain.is_some() {
            file.slope_deg = None;
        }
        if self.approach_length_m.is_some() {
            file.start_height_m = None;
        }
        if self.start_height_m.is_some() {
            file.approach_length_m = None;
        }
        if self.radius_m.is_some() {
            file.transition_max_g = None;
        }
        if self.transition_max_g.is_some() {
            file.radius_m = None;
        }
        macro_rules! pick {
            ($($f:ident),*) => { DesignInputs { $($f: self.$f.clone().or_else(|| file.$f.clone()),)* buildable_line: self.buildable_line || file.buildable_line } };
        }
        pick!(
            slope_deg,
            terrain,
            approach_length_m,
            start_height_m,
            takeoff_deg,
            efh_m,
            radius_m,
            transition_max_g,
            takeoff_length_m,
            friction_range,
            cda_range_m2,
            pop_range_m_s,
            buildable_deg,
            bucket_max_g,
            takeoff_width_m,
            space_x_m,
            max_snow_depth_m,
            station_step,
            design_speed_m_s,
            design_pop_m_s
        )
    }
}

#[derive(Debug, Args, serde::Serialize)]
#[command(allow_negative_numbers = true)]
pub struct DesignArgs {
    #[command(flatten)]
    #[serde(flatten)]
    pub inputs: DesignInputs,
    /// Read the inputs from a TOML file (keys: the flag names in snake_case)
    #[arg(long, value_name = "FILE")]
    pub spec: Option<PathBuf>,
    /// Write the full jump profile (ground, surface, snow depth every 0.1 m) to a CSV file
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Write an SVG drawing of the jump with trajectories and the EFH along the landing
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// Write the groomer's build sheet to a CSV file: a station every --station-step along the slope
    /// from the --stake, with the landmarks as named rows, to the centimetre (with --for-envelope: the
    /// chosen design's)
    #[arg(long, value_name = "FILE.csv")]
    pub build_sheet: Option<PathBuf>,
    /// Where the build sheet's stations are measured from, along the slope: start (of the approach),
    /// takeoff (the foot of the takeoff, where the transition starts) or lip
    #[arg(long, default_value = "lip", value_name = "STAKE")]
    pub stake: String,
    /// Print JSON instead of a table
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    #[serde(flatten)]
    pub format: ProfileFormatArgs,
    /// Search takeoff angle and length, design EFH, design pop, transition radius and start for the jump with the least
    /// snow that passes every case of the envelope (the range flags; defaults: the paper's ranges)
    #[arg(long)]
    pub for_envelope: bool,
    /// Most snow the jump may take, m³ (with --for-envelope)
    #[arg(long, value_name = "M3", requires = "for_envelope")]
    pub snow_budget_m3: Option<f64>,
    #[command(flatten)]
    #[serde(flatten)]
    pub envelope: crate::cmd::envelope::SpaceArgs,
    #[command(flatten)]
    #[serde(flatten)]
    pub search: crate::cmd::envelope::SearchArgs,
}

/// Build-sheet station spacing (the library's limits): finer than 5 cm is
/// not staked, coarser than 50 m misses the jump.
const STATION_STEP_M: parkjump::ranges::Range = parkjump::ranges::Range {
    quantity: "station spacing",
    min: 0.05,
    max: 50.0,
    unit: "m",
    reason: "Finer than 5 cm is not staked; coarser than 50 m misses the jump.",
};

fn pair(name: &str, v: &Option<Vec<f64>>, default: (f64, f64)) -> anyhow::Result<(f64, f64)> {
    match v {
        None => Ok(default),
        Some(v) if v.len() == 2 && v[1] < v[0] => {
            bail!("--{name}: the high end {} is below the low end {}", v[1], v[0])
        }
        Some(v) if v.len() == 2 => Ok((v[0], v[1])),
        Some(v) => bail!("--{name} takes two values LO,HI, got {v:?}"),
    }
}

fn units_ft(format: &ProfileFormatArgs) -> anyhow::Result<bool> {
    Ok(format.units.display()?.ft)
}

/// The spec file's values, each checked against its flag's range (naming
/// the key and the file), merged under the flags.
///
/// # Errors
/// The file cannot be read or parsed, a value is out of range, or the file
/// gives two alternatives (e.g. `approach_length_m` and `start_height_m`).
pub fn design_inputs(args: &DesignInputs, spec_file: Option<&Path>) -> anyhow::Result<DesignInputs> {
    let Some(p) = spec_file else { return Ok(args.clone()) };
    let text = parkjump_io::read_text(p).map_err(|e| crate::input::read_error("--spec", p, e))?;
    let (file, _) = parse_spec(&text, p)?;
    // Checked on the TOML values themselves (JSON has no NaN or infinity),
    // rider keys included.
    if let Ok(table) = text.parse::<toml::Table>() {
        for (key, value) in table {
            let Some(range) = crate::limits::range_for("design", &key) else { continue };
            let number = |v: &toml::Value| v.as_float().or_else(|| v.as_integer().map(|i| i as f64));
            let values: Vec<f64> = match &value {
                toml::Value::Array(a) => a.iter().filter_map(number).collect(),
                v => number(v).into_iter().collect(),
            };
            for v in values {
                crate::limits::check(&format!("{key} in {}", p.display()), v, range)?;
            }
        }
    }
    for (a, b, x, y) in [
        ("slope_deg", "terrain", file.slope_deg.is_some(), file.terrain.is_some()),
        ("approach_length_m", "start_height_m", file.approach_length_m.is_some(), file.start_height_m.is_some()),
        ("radius_m", "transition_max_g", file.radius_m.is_some(), file.transition_max_g.is_some()),
    ] {
        if x && y {
            bail!("{}: give {a} or {b}, not both (they are alternatives)", p.display());
        }
    }
    Ok(args.merged(&file))
}

/// A spec file's design keys, and its rider keys (the rider flags' names:
/// `friction = 0.06`, `cda_m2 = 0.3`, …), so that one file holds a whole design.
fn parse_spec(text: &str, p: &Path) -> anyhow::Result<(DesignInputs, RiderArgs)> {
    let in_file = |e: &dyn std::fmt::Display| anyhow::anyhow!("in {}: {}", p.display(), plain_serde(&e.to_string()));
    let mut design: toml::Table = toml::from_str(text).map_err(|e| in_file(&e))?;
    let mut rider = toml::Table::new();
    for key in RiderArgs::SPEC_KEYS {
        if let Some(v) = design.remove(*key) {
            rider.insert((*key).to_string(), v);
        }
    }
    let design: DesignInputs = toml::Value::Table(design).try_into().map_err(|e| in_file(&e))?;
    let rider: RiderArgs = toml::Value::Table(rider).try_into().map_err(|e| in_file(&e))?;
    Ok((design, rider))
}

/// A TOML/serde message in the user's words: "expected a number", not
/// "expected f64" (issue 8: no Rust type names in messages).
fn plain_serde(message: &str) -> String {
    let mut m = message.to_string();
    for (rust, plain) in [
        ("expected f64", "expected a number"),
        ("expected f32", "expected a number"),
        ("expected u64", "expected a whole number"),
        ("expected u32", "expected a whole number"),
        ("expected usize", "expected a whole number"),
        ("expected i64", "expected a whole number"),
        ("expected a sequence", "expected a list such as [0.04, 0.12]"),
        ("invalid type: sequence", "invalid type: a list"),
        ("invalid type: floating point", "invalid type: number"),
        ("invalid type: integer", "invalid type: number"),
        ("invalid type: map", "invalid type: a table"),
    ] {
        m = m.replace(rust, plain);
    }
    m
}

/// The rider flags over the spec file's rider keys (range-checked like the flags).
///
/// # Errors
/// The file cannot be read or parsed, or a value is out of its range.
pub fn spec_rider(rider: &RiderArgs, spec_file: Option<&Path>) -> anyhow::Result<RiderArgs> {
    let Some(p) = spec_file else { return Ok(rider.clone()) };
    let (_, file) = parse_spec(&parkjump_io::read_text(p).map_err(|e| crate::input::read_error("--spec", p, e))?, p)?;
    if let serde_json::Value::Object(keys) = serde_json::to_value(&file)? {
        for (key, value) in keys {
            if let (Some(range), Some(v)) = (crate::limits::range_for("design", &key), value.as_f64()) {
                crate::limits::check(&format!("{key} in {}", p.display()), v, range)?;
            }
        }
    }
    Ok(rider.merged(&file))
}

/// Builds the library spec from the flags (and the TOML file, if any).
pub fn spec_from(
    args: &DesignInputs,
    spec_file: Option<&Path>,
    format: &ProfileFormatArgs,
    rider: &RiderArgs,
) -> anyhow::Result<JumpSpec> {
    let i = design_inputs(args, spec_file)?;
    let rider = &spec_rider(rider, spec_file)?;
    let d = JumpSpec::default();
    let ft = units_ft(format)?;
    let parent = match (&i.terrain, i.slope_deg) {
        (Some(path), _) => Parent::Terrain(Arc::new(format.load("--terrain", path, (0.0, 0.0))?.profile)),
        (None, Some(deg)) => Parent::Slope { pitch_rad: deg.to_radians() },
        (None, None) => d.parent.clone(),
    };
    // Mass, air, lift and wind; a single --friction / --cda-m2 / --no-drag pins the range below.
    let rider_c = rider.conditions()?;
    let friction_range = if let Some(mu) = rider.friction {
        (mu, mu)
    } else {
        pair("friction-range", &i.friction_range, d.friction_range)?
    };
    let cda_range = if rider.no_drag {
        (0.0, 0.0)
    } else if let Some(c) = rider.cda_m2 {
        (c, c)
    } else {
        pair("cda-range-m2", &i.cda_range_m2, d.cda_range_m2)?
    };
    if let Some(step) = i.station_step {
        // The library's limit, 0.05–50 m, named with the flag as typed.
        let m = if ft { step * M_PER_FT } else { step };
        if !(0.05..=50.0).contains(&m) {
            bail!(
                "--station-step must give 0.05 m to 50 m between stations, got {} {}",
                crate::limits::shown(step),
                if ft { "ft" } else { "m" }
            );
        }
    }
    let station = i.station_step.map_or(if ft { M_PER_FT } else { 1.0 }, |s| if ft { s * M_PER_FT } else { s });
    crate::limits::check("--station-step (in metres)", station, STATION_STEP_M)?;
    Ok(JumpSpec {
        parent,
        approach_length_m: i.approach_length_m.unwrap_or(d.approach_length_m),
        start_height_above_lip_m: i.start_height_m,
        transition: match (i.transition_max_g, i.radius_m) {
            (Some(g), _) => TransitionSpec::ClothoidCircleClothoid { max_normal_accel_g: g },
            (None, Some(r)) => TransitionSpec::Circular { radius_m: r },
            // Safe default: the radius follows the design speed to the USTPC 2 g radial limit.
            (None, None) => TransitionSpec::CircularRadialLimit { max_radial_g: criteria::USTPC_RADIAL_G },
        },
        takeoff_angle_rad: i.takeoff_deg.map_or(d.takeoff_angle_rad, f64::to_radians),
        takeoff_length_m: i.takeoff_length_m,
        // Sized to --straight-takeoff-s by `sized_to`, where the limits are known.
        straight_takeoff_s: d.straight_takeoff_s,
        efh_m: i.efh_m.unwrap_or(d.efh_m),
        friction_range,
        cda_range_m2: cda_range,
        rider: rider_c,
        buildable_pitch_rad: i.buildable_deg.map_or(d.buildable_pitch_rad, f64::to_radians),
        landing_transition_max_normal_g: i.bucket_max_g.unwrap_or(d.landing_transition_max_normal_g),
        takeoff_width_m: i.takeoff_width_m.unwrap_or(d.takeoff_width_m),
        space_box: match (i.space_x_m, i.max_snow_depth_m) {
            (None, None) => None,
            (x, depth) => Some(SpaceBox {
                max_x_m: x.unwrap_or(parkjump::design::jump::MAX_LANDING_X_M),
                max_snow_depth_m: depth,
            }),
        },
        pop_range_m_s: pair("pop-range-m-s", &i.pop_range_m_s, d.pop_range_m_s)?,
        station_spacing_m: station,
        landing_rule: if i.buildable_line {
            LandingRule::BuildableLineToDesignPath
        } else {
            LandingRule::EfhToDesignPath
        },
        design_pop_m_s: i.design_pop_m_s.unwrap_or(d.design_pop_m_s),
        design_speed_override_m_s: i.design_speed_m_s,
    })
}

pub fn run(a: &DesignArgs, rider: &RiderArgs, run: &mut Run) -> anyhow::Result<()> {
    register_inputs(&a.inputs, a.spec.as_deref(), run);
    run.check_outputs(&[
        ("--csv", a.csv.as_deref()),
        ("--svg", a.svg.as_deref()),
        ("--build-sheet", a.build_sheet.as_deref()),
    ])?;
    if a.for_envelope {
        return run_for_envelope(a, rider, run);
    }
    let Designed { spec, design: d, criteria: checks, notes, limits } = compute(a, rider, run)?;
    let ft = units_ft(&a.format)?;
    if let Some(path) = &a.csv {
        write_profile_csv(&d, path, run, units_ft(&a.format)?)?;
    }
    if let Some(path) = &a.svg {
        let mut omitted = Vec::new();
        let fig = drawing(&d, limits.efh_max_m, &mut omitted);
        omitted.into_iter().for_each(|w| run.warn(w));
        run.figure(path, fig)?;
    }
    write_build_sheet(&d, a, &spec, run)?;
    if a.json {
        run.print_json(design_json(&spec, &d, &checks, &notes, ft)?);
        return Ok(());
    }
    let mut kv = KeyValues::new();
    kv.num("approach length", d.approach_length_m, 2, "m")
        .num("start above the lip", d.start_height_above_lip_m, 2, "m")
        .num("design speed (fastest snow and air)", d.design_speed_m_s, 2, "m/s")
        .num("takeoff angle built", d.takeoff_angle_rad.to_degrees(), 1, "°");
    if d.takeoff_angle_steps_lowered > 0 {
        kv.text("note", format!("takeoff angle lowered by {}° to fit the space box", d.takeoff_angle_steps_lowered));
    }
    kv.num("takeoff length (straight)", d.takeoff_length_m, 2, "m")
        .num("transition radius", d.transition_radius_m, 2, "m")
        .opt(
            "peak radial acceleration v²/R in the transition",
            checks.iter().find(|c| c.name == criteria::names::RADIAL).and_then(|c| c.value),
            2,
            "g",
        )
        .num("peak normal acceleration in the transition", d.transition_peak_normal_g, 2, "g")
        .num("lip height above the ground", d.lip_height_m, 2, "m")
        .num(
            &if spec.design_pop_m_s == 0.0 {
                "jump length at the design speed".to_string()
            } else {
                format!(
                    "jump length at the design speed with pop {} m/s",
                    parkjump::ranges::readable(spec.design_pop_m_s)
                )
            },
            d.jump_length_m,
            2,
            "m",
        )
        .num("flight time at the design speed", d.flight_time_s, 2, "s")
        .num("air height at the design speed", d.air_height_m, 2, "m")
        .num("constant-EFH landing from", d.efh_edge_x_from_lip_m, 2, "m")
        .num("constant-EFH landing to", d.efh_end_x_from_lip_m, 2, "m")
        .num("bucket radius", d.bucket_radius_m, 2, "m")
        .num("landing rejoins the ground at", d.bucket_end_x_from_lip_m, 2, "m")
        .text("snow cross-section", format!("{:.1} m² per m of width", d.snow_area_m2))
        .text("snow volume", format!("{:.0} m³", d.snow_volume_m3))
        .num("deepest snow", d.max_snow_depth_m, 2, "m");
    let efh_max = d.efh_along_landing.iter().map(|s| s.efh_m).fold(0.0, f64::max);
    kv.num("largest EFH over speeds and pops (drag-free)", efh_max, 2, "m");
    for n in &notes {
        kv.text("note", n.clone());
    }
    println!(
        "Constant-EFH jump, EFH {} m (x from the start of the approach; lip-frame distances from the lip)\n{}",
        d.efh_m,
        kv.render()
    );
    println!(
        "Build sheet: height of snow above the ground at each station (every {} {}, plus each landmark)",
        if ft { 1.0 } else { spec.station_spacing_m },
        if ft { "ft" } else { "m" }
    );
    let mut t = Table::new(&["x (m)", "ground (m)", "surface (m)", "snow depth (m)", "width (m)", "part"]);
    for r in &d.build_sheet {
        t.row(vec![
            format!("{:.2}", r.x_m),
            format!("{:.2}", r.ground_y_m),
            format!("{:.2}", r.surface_y_m),
            format!("{:.2}", r.snow_depth_m),
            format!("{:.1}", r.width_m),
            r.part.to_string(),
        ]);
    }
    print!("{}", t.render());
    Ok(())
}

/// `design --for-envelope`: the search, and the chosen design's build sheet
/// (`--build-sheet`, written as by a plain `design`).
fn run_for_envelope(a: &DesignArgs, rider: &RiderArgs, run: &mut Run) -> anyhow::Result<()> {
    if a.csv.is_some() || a.svg.is_some() {
        bail!("--for-envelope prints the chosen design; run `design` on it for --csv and --svg");
    }
    stake(a)?;
    let limits = a.envelope.criteria()?;
    let spec = sized_to(spec_from(&a.inputs, a.spec.as_deref(), &a.format, rider)?, &limits);
    record_effective(&spec, &a.inputs, a.spec.as_deref(), rider, run)?;
    let ft = units_ft(&a.format)?;
    let options = a.search.options(a.snow_budget_m3, &spec)?;
    crate::cmd::envelope::run_for_envelope(
        &spec,
        &a.envelope,
        options,
        rider,
        a.json,
        |spec, d, run| {
            write_build_sheet(d, a, spec, run)?;
            let terrain = design_inputs(&a.inputs, a.spec.as_deref())?.terrain;
            let rebuild = rebuild_args(spec, terrain.as_deref(), &a.format, ft);
            let mut v = design_json(spec, d, &criteria::design_criteria_within(spec, d, &limits)?, &[], ft)?;
            v["rebuild"] = json!(rebuild);
            Ok(v)
        },
        run,
    )
}

/// The spec sized to `limits`: a transition sized to a radial limit (the
/// default) sized to `limits`' radial limit (`--radial-limit-g`, default the
/// USTPC 2 g), and a takeoff whose length is not given sized to its straight
/// time (`--straight-takeoff-s`, default the USTPC 0.3 s): the checklist's and
/// the envelope's limits are the ones the design is sized to.
pub fn sized_to(spec: JumpSpec, limits: &criteria::Limits) -> JumpSpec {
    let spec = JumpSpec { straight_takeoff_s: limits.straight_takeoff_min_s, ..spec };
    match spec.transition {
        TransitionSpec::CircularRadialLimit { .. } => JumpSpec {
            transition: TransitionSpec::CircularRadialLimit { max_radial_g: limits.transition_radial_max_g },
            ..spec
        },
        _ => spec,
    }
}

/// The build sheet of the flags, staged for `--build-sheet` when given.
fn write_build_sheet(d: &JumpDesign, a: &DesignArgs, spec: &JumpSpec, run: &mut Run) -> anyhow::Result<()> {
    let sheet = build_sheet(d, a, spec)?;
    if let Some(path) = &a.build_sheet {
        let (header, rows) = build_sheet_rows(&sheet, units_ft(&a.format)?);
        let header: Vec<&str> = header.iter().map(String::as_str).collect();
        run.csv(path, &header, rows)?;
    }
    Ok(())
}

/// Every effective value of a design spec, defaults included, under the
/// flags' names (degrees for angles, SI otherwise).
fn spec_inputs(s: &JumpSpec) -> serde_json::Value {
    let mut v = json!({
        "approach_length_m": s.approach_length_m,
        "start_height_m": s.start_height_above_lip_m,
        "transition": s.transition,
        "takeoff_deg": input_deg(s.takeoff_angle_rad),
        "takeoff_length_m": s.takeoff_length_m,
        "straight_takeoff_s": s.straight_takeoff_s,
        "efh_m": s.efh_m,
        "friction_range": [s.friction_range.0, s.friction_range.1],
        "cda_range_m2": [s.cda_range_m2.0, s.cda_range_m2.1],
        "pop_range_m_s": [s.pop_range_m_s.0, s.pop_range_m_s.1],
        "buildable_deg": input_deg(s.buildable_pitch_rad),
        "bucket_max_g": s.landing_transition_max_normal_g,
        "takeoff_width_m": s.takeoff_width_m,
        "space_box": s.space_box,
        "station_step_m": s.station_spacing_m,
        "landing_rule": s.landing_rule,
        "design_pop_m_s": s.design_pop_m_s,
        "design_speed_m_s": s.design_speed_override_m_s,
        "rider": s.rider,
    });
    match &s.parent {
        Parent::Slope { pitch_rad } => v["slope_deg"] = json!(input_deg(*pitch_rad)),
        Parent::Terrain(_) => v["parent"] = json!("terrain"),
    }
    v
}

/// The `parkjump design` arguments that rebuild `spec` (every field that has
/// a flag, as `--flag=value` so that a negative value reads as one; numbers
/// in Rust's shortest round-trip form, angles as [`input_deg`]): the search's
/// chosen design, whose design rider (the space's thinnest air, heaviest
/// rider and strongest tailwind) and searched values differ from the
/// command's own flags. A terrain parent is the file and layout flags of
/// `format`, as given.
pub fn rebuild_args(spec: &JumpSpec, terrain: Option<&Path>, format: &ProfileFormatArgs, ft: bool) -> Vec<String> {
    let mut out = vec!["design".to_string()];
    let mut flag = |name: &str, value: String| out.push(format!("--{name}={value}"));
    let pair = |(lo, hi): (f64, f64)| format!("{lo},{hi}");
    match &spec.parent {
        Parent::Slope { pitch_rad } => flag("slope-deg", input_deg(*pitch_rad).to_string()),
        Parent::Terrain(_) => terrain_args(terrain, format, &mut flag),
    }
    match spec.start_height_above_lip_m {
        Some(h) => flag("start-height-m", h.to_string()),
        None => flag("approach-length-m", spec.approach_length_m.to_string()),
    }
    match spec.transition {
        TransitionSpec::Circular { radius_m } => flag("radius-m", radius_m.to_string()),
        TransitionSpec::ClothoidCircleClothoid { max_normal_accel_g } => {
            flag("transition-max-g", max_normal_accel_g.to_string())
        }
        // The radius is sized to this limit: `--radial-limit-g` sets it.
        TransitionSpec::CircularRadialLimit { max_radial_g } => flag("radial-limit-g", max_radial_g.to_string()),
    }
    flag("takeoff-deg", input_deg(spec.takeoff_angle_rad).to_string());
    match spec.takeoff_length_m {
        Some(l) => flag("takeoff-length-m", l.to_string()),
        // The takeoff is sized to this straight time: `--straight-takeoff-s` sets it.
        None => flag("straight-takeoff-s", spec.straight_takeoff_s.to_string()),
    }
    flag("efh-m", spec.efh_m.to_string());
    flag("friction-range", pair(spec.friction_range));
    flag("cda-range-m2", pair(spec.cda_range_m2));
    flag("pop-range-m-s", pair(spec.pop_range_m_s));
    flag("design-pop-m-s", spec.design_pop_m_s.to_string());
    if let Some(v) = spec.design_speed_override_m_s {
        flag("design-speed-m-s", v.to_string());
    }
    let r = &spec.rider;
    flag("mass-kg", r.mass_kg.to_string());
    flag("air-density-kg-m3", r.air_density_kg_m3.to_string());
    flag("lift-drag-ratio", r.lift_drag_ratio.to_string());
    flag("wind-m-s", r.wind_x_m_s.to_string());
    flag("buildable-deg", input_deg(spec.buildable_pitch_rad).to_string());
    flag("bucket-max-g", spec.landing_transition_max_normal_g.to_string());
    flag("takeoff-width-m", spec.takeoff_width_m.to_string());
    if let Some(b) = spec.space_box {
        flag("space-x-m", b.max_x_m.to_string());
        if let Some(d) = b.max_snow_depth_m {
            flag("max-snow-depth-m", d.to_string());
        }
    }
    if spec.landing_rule == LandingRule::BuildableLineToDesignPath {
        out.push("--buildable-line".into());
    }
    if ft {
        out.push("--units=ft".into());
    }
    let step = if ft { spec.station_spacing_m / M_PER_FT } else { spec.station_spacing_m };
    out.push(format!("--station-step={step}"));
    out
}

/// The terrain file and its layout flags of `format`, as given, for [`rebuild_args`].
fn terrain_args(terrain: Option<&Path>, format: &ProfileFormatArgs, flag: &mut impl FnMut(&str, String)) {
    if let Some(p) = terrain {
        flag("terrain", p.display().to_string());
    }
    flag("format", format.format.clone());
    if let Some(u) = &format.file_units {
        flag("file-units", u.clone());
    }
    if let Some(r) = format.lip_row {
        flag("lip-row", r.to_string());
    }
    if let Some(a) = format.azimuth_deg {
        flag("azimuth-deg", a.to_string());
    }
    flag("survey-sigma-m", format.survey_sigma_m.to_string());
    if let Some(s) = format.smoothing_m {
        flag("smoothing-m", s.to_string());
    }
}

/// An input angle of the spec (held in radians) back in the degrees it was
/// given in: 15° goes to radians and back as 14.999999999999998°, so the
/// provenance rounds to 1e-9° (2e-11 rad, far below any tolerance) and a
/// flag's value reads as typed.
fn input_deg(angle_rad: f64) -> f64 {
    (angle_rad.to_degrees() * 1e9).round() / 1e9
}

/// Records what the design used in the run's `inputs`: every flag's key
/// holds its effective value (the command line over the `--spec` file over
/// the defaults), the rider keys and `conditions` those of the spec's rider,
/// and `effective` the whole library spec.
///
/// # Errors
/// The spec file cannot be read (already reported by [`spec_from`]).
pub fn record_effective(
    spec: &JumpSpec,
    flags: &DesignInputs,
    spec_file: Option<&Path>,
    rider: &RiderArgs,
    run: &mut Run,
) -> anyhow::Result<()> {
    let all = spec_inputs(spec);
    let given = serde_json::to_value(design_inputs(flags, spec_file)?)?;
    if let Some(given) = given.as_object() {
        for (key, value) in given {
            // A flag (or spec key) as given; else the value the library used, when it has the flag's key.
            let v =
                if value.is_null() { all.get(key).cloned().unwrap_or(serde_json::Value::Null) } else { value.clone() };
            run.input(key, v);
        }
    }
    if flags.station_step.is_none() {
        // In the --units unit, as the flag.
        run.input("station_step", crate::units::current().len(spec.station_spacing_m));
    }
    let merged = spec_rider(rider, spec_file)?;
    run.inputs_from(&merged);
    run.input("conditions", spec.rider);
    run.input("effective", all);
    Ok(())
}

/// Registers the design's input files (terrain, spec) so no output overwrites them.
pub(crate) fn register_inputs(inputs: &DesignInputs, spec: Option<&Path>, run: &mut Run) {
    if let Some(p) = spec {
        run.input_file(p);
    }
    // The terrain may come from the spec file; an unreadable spec is reported later.
    let terrain = design_inputs(inputs, spec).ok().and_then(|i| i.terrain).or_else(|| inputs.terrain.clone());
    if let Some(p) = terrain {
        run.input_file(&p);
    }
}

/// A design with its checklist and notes: what `design` prints and `report design` renders.
pub struct Designed {
    pub spec: JumpSpec,
    pub design: JumpDesign,
    pub criteria: Vec<Criterion>,
    pub notes: Vec<String>,
    /// The limits of the checklist (`--criterion-m`, `--radial-limit-g`, `--straight-takeoff-s`).
    pub limits: criteria::Limits,
}

/// Designs the jump of the flags (by default for the pop range when the
/// paper's rule would leave popped riders above the criterion), records the
/// effective inputs and warns about every failed check.
pub fn compute(a: &DesignArgs, rider: &RiderArgs, run: &mut Run) -> anyhow::Result<Designed> {
    if a.for_envelope {
        bail!("--for-envelope searches designs: run `parkjump design --for-envelope`, then report the chosen design");
    }
    if let Some(flag) = a.envelope.first_given() {
        bail!(
            "--{flag} describes the envelope's parameter space: give it with --for-envelope, or run \
             `parkjump envelope design` for the envelope of this design"
        );
    }
    stake(a)?;
    let limits = a.envelope.criteria()?;
    let spec = sized_to(spec_from(&a.inputs, a.spec.as_deref(), &a.format, rider)?, &limits);
    let pop_given = a.inputs.design_pop_m_s.is_some() || spec.design_pop_m_s != 0.0;
    let (spec, d, notes) = if pop_given {
        let d = design_jump(&spec)?;
        (spec, d, Vec::new())
    } else {
        let safe = criteria::design_for_pop_range_within(&spec, limits.efh_max_m)?;
        let mut notes = Vec::new();
        if let Some(before) = safe.without_pop_snow_area_m2 {
            let after = safe.design.snow_area_m2;
            notes.push(format!(
                "designed for pop up to {:+} m/s (the paper's rule, --design-pop-m-s 0, lets a rider who pops it \
                 land above {} m EFH): snow {after:.1} m² per m of width instead of {before:.1} m² per m of width (+{:.0} %)",
                safe.spec.design_pop_m_s,
                parkjump::ranges::readable(limits.efh_max_m),
                100.0 * (after / before - 1.0)
            ));
        }
        (safe.spec, safe.design, notes)
    };
    record_effective(&spec, &a.inputs, a.spec.as_deref(), rider, run)?;
    if spec.takeoff_length_m.is_none() {
        run.input("takeoff_length_m", d.takeoff_length_m);
    }
    let checks = criteria::design_criteria_within(&spec, &d, &limits)?;
    design_warnings(&spec, &d, &checks, &limits, run);
    Ok(Designed { spec, design: d, criteria: checks, notes, limits })
}

/// `--stake`, checked before anything is designed or searched.
fn stake(a: &DesignArgs) -> anyhow::Result<Stake> {
    a.stake.parse().map_err(|e| anyhow::anyhow!("--stake: {e}"))
}

/// One failed checklist line as a sentence.
pub fn criterion_warning(c: &Criterion) -> String {
    let (cmp, side) = match c.bound {
        criteria::Bound::AtMost => (">", "above"),
        criteria::Bound::AtLeast => ("<", "below"),
    };
    let unit = if c.unit.is_empty() { String::new() } else { format!(" {}", c.unit) };
    match c.value {
        Some(v) => format!("{}: {v:.2}{unit} {cmp} {:.2}{unit}, {side} the limit ({})", c.name, c.limit, c.basis),
        None => format!("{}: could not be measured against the limit {:.2}{unit} ({})", c.name, c.limit, c.basis),
    }
}

/// The name of an EFH criterion in a sentence: "the 1.5 m USTPC criterion",
/// or "the 1 m EFH criterion (--criterion-m)" for another.
fn criterion_words(criterion_m: f64) -> String {
    if criterion_m == criteria::USTPC_EFH_M {
        format!("the {criterion_m} m USTPC criterion")
    } else {
        format!("the {} m EFH criterion (--criterion-m)", parkjump::ranges::readable(criterion_m))
    }
}

/// An EFH criterion's label in a figure: "1.50 m USTPC criterion", or
/// "1.00 m criterion", to the decimals of the EFHs it is read against (see
/// [`crate::units::limit_text`]: "4.92 ft" with `--units ft`).
pub fn criterion_label(criterion_m: f64) -> String {
    let c = crate::units::limit_text(criterion_m, crate::units::EFH_DECIMALS);
    if criterion_m == criteria::USTPC_EFH_M {
        format!("{c} USTPC criterion")
    } else {
        format!("{c} criterion")
    }
}

/// The design's checks against `limits` (`--criterion-m`, …; by default the
/// USTPC's), as warnings (lengths in metres).
fn design_warnings(spec: &JumpSpec, d: &JumpDesign, checks: &[Criterion], limits: &criteria::Limits, run: &mut Run) {
    let c = limits.efh_max_m;
    if criteria::classify_efh(d.efh_m, c) == criteria::EfhClass::Over {
        run.warn(format!(
            "the design EFH {} m is above {}: every landing on this jump is harder than the criterion (--efh-m)",
            d.efh_m,
            criterion_words(c)
        ));
    }
    if let Some(w) = d
        .efh_along_landing
        .iter()
        .filter(|s| criteria::classify_efh(s.efh_m, c) == criteria::EfhClass::Over)
        .max_by(|a, b| a.efh_m.total_cmp(&b.efh_m))
    {
        // Only when the pop is not designed for already (then the checklist's warning says it).
        if w.pop_m_s > spec.design_pop_m_s && d.efh_m <= c {
            run.warn(format!(
                "a rider at {:.1} m/s with pop {} m/s lands at {:.1} m from the lip (the constant-EFH landing ends at \
                 {:.1} m) with EFH {:.2} m, above {}: design for the pop (--design-pop-m-s {}) or limit the speed",
                w.speed_m_s,
                w.pop_m_s,
                w.landing_x_m,
                d.jump_length_m,
                w.efh_m,
                criterion_words(c),
                w.pop_m_s
            ));
        }
    }
    for c in checks.iter().filter(|c| c.pass == Some(false)) {
        run.warn(criterion_warning(c));
    }
    if let Some(l) = d.left_snow_before_lip {
        run.warn(format!(
            "the design rider leaves the snow at x = {:.2} m, {:.2} m before the lip, at {:.2} m/s (a crest of the \
             approach taken fast); the transition's numbers assume they land again on the approach: smooth the \
             approach there",
            l.x_m, l.before_lip_m, l.speed_m_s
        ));
    }
}

/// A design as JSON (the `design --json` keys): the design, its checklist and notes.
pub fn design_json(
    spec: &JumpSpec,
    d: &JumpDesign,
    checks: &[Criterion],
    notes: &[String],
    ft: bool,
) -> anyhow::Result<serde_json::Value> {
    let mut v = design_result_json(spec, d)?;
    // The largest EFH over the speeds and pops of `efh_along_landing` (drag-free).
    v["max_efh_m"] = json!(d.efh_along_landing.iter().map(|s| s.efh_m).fold(0.0, f64::max));
    v["criteria"] = json!(checks);
    v["notes"] = json!(notes);
    if ft {
        v["build_sheet_ft"] = json!(d
            .build_sheet
            .iter()
            .map(|r| json!({"x_ft": r.x_m / M_PER_FT, "ground_y_ft": r.ground_y_m / M_PER_FT, "surface_y_ft": r.surface_y_m / M_PER_FT, "snow_depth_ft": r.snow_depth_m / M_PER_FT, "part": r.part}))
            .collect::<Vec<_>>());
    }
    Ok(v)
}

/// The design's own keys: the library's design with its angles in degrees
/// under the flags' names (`takeoff_deg`, not `takeoff_angle_rad`), shared by
/// `design --json` and `report design --json`.
pub fn design_result_json(spec: &JumpSpec, d: &JumpDesign) -> anyhow::Result<serde_json::Value> {
    let mut v = serde_json::to_value(d)?;
    if let Some(o) = v.as_object_mut() {
        o.remove("takeoff_angle_rad");
        if let Some(p) = o.remove("continuation_pitch_rad").and_then(|p| p.as_f64()) {
            o.insert("continuation_pitch_deg".into(), json!(p.to_degrees()));
        }
    }
    v["takeoff_deg"] = json!(d.takeoff_angle_rad.to_degrees());
    v["design_pop_m_s"] = json!(spec.design_pop_m_s);
    Ok(v)
}

fn write_profile_csv(d: &JumpDesign, path: &Path, run: &mut Run, ft: bool) -> anyhow::Result<()> {
    let disp = crate::units::Display { ft };
    let (a, b) = (0.0, d.snow_end_x_m() + 10.0);
    let n = ((b - a) / 0.1).ceil() as usize;
    let rows = (0..=n).map(|i| a + (b - a) * i as f64 / n as f64).map(|x| {
        let s = d.surface.height_m(x);
        let l = |v: f64| disp.len(v);
        vec![l(x), l(d.ground_y_m(x)), l(s), l((s - d.ground_y_m(x)).max(0.0)), -d.surface.angle_rad(x).to_degrees()]
    });
    let u = disp.len_unit();
    let header = [format!("x_{u}"), format!("ground_y_{u}"), format!("surface_y_{u}"), format!("snow_depth_{u}")];
    run.csv_numbers(path, &[&header[0], &header[1], &header[2], &header[3], "pitch_deg"], rows)
}

/// The jump drawn to scale with trajectories, and the EFH along the landing.
/// A trajectory whose flight fails is left out and said so in `omitted`.
pub fn drawing(d: &JumpDesign, criterion_m: f64, omitted: &mut Vec<String>) -> Figure {
    let (lx, ly) = d.lip_m;
    let x0 = (d.transition_start_x_m - 10.0).max(0.0);
    let x1 = d.snow_end_x_m() + 15.0;
    let xs: Vec<f64> = (0..=600).map(|i| x0 + (x1 - x0) * i as f64 / 600.0).collect();
    let surface: Vec<(f64, f64)> = xs.iter().map(|&x| (x, d.surface.height_m(x))).collect();
    let ground: Vec<(f64, f64)> = xs.iter().map(|&x| (x, d.ground_y_m(x))).collect();
    let mut top = Chart::new("", "x from the start of the approach (m)", "height (m)")
        .band("snow", surface.clone(), ground.clone(), Color(120, 170, 230))
        .with(Series::line("parent ground", ground, Color(140, 90, 40)))
        .line("finished snow surface", surface, Color::palette(0));
    let theta = d.takeoff_angle_rad;
    let examples = [(0.6, 0.0), (0.8, 0.0), (1.0, 0.0), (1.0, 1.2)];
    let mut failed = Vec::new();
    for (j, (frac, pop)) in examples.iter().enumerate() {
        let v = d.design_speed_m_s * frac;
        let flight = fly(
            &Launch::from_lip(v, theta).with_pop(*pop),
            &parkjump::Conditions::drag_free(),
            &d.landing_from_lip,
            &FlightOptions::default(),
        );
        if let Err(e) = &flight {
            failed.push(format!("{v:.1} m/s, pop {pop} m/s: {e}"));
        }
        if let Ok(f) = flight {
            let path = f.samples(60).iter().map(|p| (p.position_m[0] + lx, p.position_m[1] + ly)).collect();
            let label = if *pop == 0.0 {
                format!("{v:.1} m/s: EFH {:.2} m", f.landing.efh_m())
            } else {
                format!("{v:.1} m/s, pop {pop}: EFH {:.2} m", f.landing.efh_m())
            };
            top = top.with(Series::line(label, path, Color::palette(j + 1)).dashed(Dash::Dashed));
        }
    }
    if !failed.is_empty() {
        omitted.push(crate::output::omitted_flights(failed.len(), examples.len(), &failed[0]));
    }
    // Landmarks, on the finished surface. A constant-EFH landing has no
    // knuckle: it starts at the foot of the short drop below the lip.
    for (m, x) in parkjump::design::stakes::landmarks(d) {
        if let Some(name) = landmark_figure_name(m) {
            let y = if m == Landmark::Lip { ly } else { d.surface.height_m(x) };
            top = top.mark(x, y, name);
        }
    }
    let top = top.with_equal_aspect();
    // The same x as the drawing above (from the start of the approach), so a landing reads down to its EFH.
    let mut bottom = Chart::new("", "landing point x from the start of the approach (m)", "EFH (m)")
        .hline(criterion_m, criterion_label(criterion_m), Color::CRITERION)
        .hline(d.efh_m, "design EFH", Color::GREY);
    let mut pops: Vec<f64> = d.efh_along_landing.iter().map(|s| s.pop_m_s).collect();
    pops.sort_by(f64::total_cmp);
    pops.dedup();
    for (j, p) in pops.iter().enumerate() {
        let pts: Vec<(f64, f64)> =
            d.efh_along_landing.iter().filter(|s| s.pop_m_s == *p).map(|s| (s.landing_x_m + lx, s.efh_m)).collect();
        bottom = bottom.with(Series::markers(format!("pop {p} m/s"), pts, Color::palette(j + 1)));
    }
    Figure::new(
        format!("Constant-EFH jump: EFH {} m, takeoff {:.1}°, design speed {:.1} m/s", d.efh_m, theta.to_degrees(), d.design_speed_m_s),
        format!(
            "lip {:.2} m above the ground; jump {:.1} m; snow {:.1} m² per m of width, {:.0} m³; drag-free trajectories",
            d.lip_height_m, d.jump_length_m, d.snow_area_m2, d.snow_volume_m3
        ),
        vec![top, bottom],
    )
    .with_shared_x()
}

/// `compare` takes no criteria flags but `--criterion-m`: its design is
/// sized to the USTPC limits, and its help says so where `design`'s names
/// `--radial-limit-g` and `--straight-takeoff-s`.
#[derive(Debug, Args, serde::Serialize)]
#[command(allow_negative_numbers = true)]
#[command(mut_arg("radius_m", |a| a.help(
    "Circular transition radius, m [default: sized from the design speed to the USTPC 2 g peak radial acceleration]"
)))]
#[command(mut_arg("takeoff_length_m", |a| a.help(
    "Straight takeoff length, m [default: the USTPC 0.3 s × design speed]"
)))]
pub struct CompareArgs {
    #[command(flatten)]
    #[serde(flatten)]
    pub inputs: DesignInputs,
    /// Read the design inputs from a TOML file
    #[arg(long, value_name = "FILE")]
    pub spec: Option<PathBuf>,
    /// Tabletop lip height above its deck, m
    #[arg(long, default_value_t = 1.5, value_name = "M")]
    pub lip_height_m: f64,
    /// Tabletop deck length, m (Fig. 11: 30 ft)
    #[arg(long, default_value_t = 9.144, value_name = "M")]
    pub deck_m: f64,
    /// EFH criterion, m
    #[arg(long, default_value_t = 1.5, value_name = "M")]
    pub criterion_m: f64,
    /// Write an SVG of both EFH curves
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// Print JSON instead of a table
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    #[serde(flatten)]
    pub format: ProfileFormatArgs,
}

pub fn run_compare(a: &CompareArgs, rider: &RiderArgs, run: &mut Run) -> anyhow::Result<()> {
    register_inputs(&a.inputs, a.spec.as_deref(), run);
    run.check_outputs(&[("--svg", a.svg.as_deref())])?;
    // No --radial-limit-g or --straight-takeoff-s here: a transition and a
    // takeoff the user did not give are sized to the USTPC limits (2 g,
    // 0.3 s), as `design` sizes them by default, and the output says so.
    let limits = criteria::Limits { efh_max_m: a.criterion_m, ..criteria::Limits::default() };
    let spec = sized_to(spec_from(&a.inputs, a.spec.as_deref(), &a.format, rider)?, &limits);
    record_effective(&spec, &a.inputs, a.spec.as_deref(), rider, run)?;
    let d = design_jump(&spec)?;
    let sizing = compare_sizing(&spec, &d);
    let c = compare_with_tabletop(
        &d,
        &TabletopSpec { lip_height_m: a.lip_height_m, deck_m: a.deck_m, criterion_m: a.criterion_m },
    )?;
    if let Some(path) = &a.svg {
        let chart = Chart::new("", "landing x from the lip (m)", "EFH (m)")
            .line(
                "constant-EFH jump",
                c.rows.iter().map(|r| (r.x_from_lip_m, r.efh_constant_m.unwrap_or(f64::NAN))).collect(),
                Color::palette(0),
            )
            .line("tabletop", c.rows.iter().map(|r| (r.x_from_lip_m, r.efh_tabletop_m)).collect(), Color::palette(3))
            .hline(a.criterion_m, criterion_label(a.criterion_m), Color::CRITERION);
        // Landmarks: the tabletop's knuckle (where its EFH drops, landing side) and the design landing.
        let after_knuckle = c.rows.iter().find(|r| r.x_from_lip_m >= a.deck_m);
        // The constant-EFH jump's EFH at x (the nearest row; NaN leaves the mark out).
        let efh_at = |x: f64| {
            c.rows
                .iter()
                .min_by(|p, q| (p.x_from_lip_m - x).abs().total_cmp(&(q.x_from_lip_m - x).abs()))
                .and_then(|r| r.efh_constant_m)
                .unwrap_or(f64::NAN)
        };
        let chart = match after_knuckle {
            Some(r) => chart.mark(a.deck_m, r.efh_tabletop_m, "tabletop knuckle"),
            None => chart,
        }
        .mark(d.jump_length_m, efh_at(d.jump_length_m), "design landing");
        let fig = Figure::new(
            "Constant-EFH jump vs tabletop on the same slope (Fig. 11)",
            format!(
                "design speed {:.1} m/s, takeoff {:.1}°; tabletop H {} m, D {} m, landing {:.1}°; snow {:.1} vs {:.1} m² per m",
                d.design_speed_m_s,
                d.takeoff_angle_rad.to_degrees(),
                a.lip_height_m,
                a.deck_m,
                c.tabletop_landing_pitch_rad.to_degrees(),
                c.constant_snow_area_m2,
                c.tabletop_snow_area_m2
            ),
            vec![chart],
        );
        run.figure(path, fig)?;
    }
    if a.json {
        let mut v = serde_json::to_value(&c)?;
        if let Some(o) = v.as_object_mut() {
            o.remove("tabletop_landing_pitch_rad");
        }
        v["tabletop_landing_deg"] = json!(c.tabletop_landing_pitch_rad.to_degrees());
        v["design_speed_m_s"] = json!(d.design_speed_m_s);
        v["jump_length_m"] = json!(d.jump_length_m);
        v["transition_radius_m"] = json!(d.transition_radius_m);
        v["takeoff_length_m"] = json!(d.takeoff_length_m);
        // The limits the transition and takeoff were sized to (null: given by a flag).
        v["sized_to"] = json!({
            "radial_limit_g": sizing.radial_limit_g,
            "straight_takeoff_s": sizing.straight_takeoff_s,
        });
        run.print_json(v);
        return Ok(());
    }
    let mut kv = KeyValues::new();
    kv.num("design speed", d.design_speed_m_s, 2, "m/s")
        .text("transition (both jumps)", sizing.transition)
        .text("straight takeoff (both jumps)", sizing.takeoff)
        .num(
            "tabletop landing pitch (meets the design path at the ground)",
            c.tabletop_landing_pitch_rad.to_degrees(),
            1,
            "°",
        )
        .num("snow, constant-EFH jump", c.constant_snow_area_m2, 1, "m² per m of width")
        .num("snow, constant-EFH jump without its bucket", c.constant_snow_area_to_ground_m2, 1, "m² per m of width")
        .num("snow, tabletop", c.tabletop_snow_area_m2, 1, "m² per m of width")
        .num("  of which the shared transition and takeoff", c.takeoff_snow_area_m2, 1, "m² per m of width")
        .opt("constant-EFH jump exceeds the criterion from x", c.constant_exceeds_criterion_from_m, 2, "m");
    let under: Vec<String> = c.tabletop_under_criterion_m.iter().map(|(a, b)| format!("{a:.1}–{b:.1} m")).collect();
    kv.text("tabletop under the criterion", if under.is_empty() { "nowhere".into() } else { under.join(", ") });
    println!("Constant-EFH jump vs tabletop (Fig. 11)\n{}", kv.render());
    let mut t = Table::new(&["x from lip (m)", "EFH constant (m)", "EFH tabletop (m)"]);
    for r in c.rows.iter().step_by(10) {
        t.row(vec![
            format!("{:.1}", r.x_from_lip_m),
            r.efh_constant_m.map_or("-".into(), |e| format!("{e:.2}")),
            format!("{:.2}", r.efh_tabletop_m),
        ]);
    }
    print!("{}", t.render());
    Ok(())
}

/// How `compare`'s transition and takeoff were sized: the limit each was
/// sized to (`None`: given by a flag), and each in words for the table.
/// `compare` has no `--radial-limit-g` or `--straight-takeoff-s`, so a
/// sized one says which limit it used and the flag that replaces it.
struct CompareSizing {
    radial_limit_g: Option<f64>,
    straight_takeoff_s: Option<f64>,
    transition: String,
    takeoff: String,
}

fn compare_sizing(spec: &JumpSpec, d: &JumpDesign) -> CompareSizing {
    // In metres: stdout shows it in the --units unit.
    let radius = format!("{:.2} m", d.transition_radius_m);
    let (radial_limit_g, transition) = match spec.transition {
        TransitionSpec::CircularRadialLimit { max_radial_g } => (
            Some(max_radial_g),
            format!(
                "radius {radius}, sized to {} g peak radial acceleration at the design speed (USTPC; compare has \
                 no --radial-limit-g: give --radius-m or --transition-max-g for another)",
                parkjump::ranges::readable(max_radial_g)
            ),
        ),
        TransitionSpec::Circular { .. } => (None, format!("radius {radius} (--radius-m)")),
        TransitionSpec::ClothoidCircleClothoid { max_normal_accel_g } => (
            None,
            format!(
                "clothoid–circle–clothoid, radius {radius}, under {} g (--transition-max-g)",
                parkjump::ranges::readable(max_normal_accel_g)
            ),
        ),
    };
    let length = format!("{:.2} m", d.takeoff_length_m);
    let (straight_takeoff_s, takeoff) = match spec.takeoff_length_m {
        None => (
            Some(spec.straight_takeoff_s),
            format!(
                "{length}, sized to {} s at the design speed (USTPC; compare has no --straight-takeoff-s: give \
                 --takeoff-length-m for another)",
                parkjump::ranges::readable(spec.straight_takeoff_s)
            ),
        ),
        Some(_) => (None, format!("{length} (--takeoff-length-m)")),
    };
    CompareSizing { radial_limit_g, straight_takeoff_s, transition, takeoff }
}

/// The build sheet of the flags: `--station-step` (in the --units unit) along the slope from `--stake`.
pub fn build_sheet(d: &JumpDesign, a: &DesignArgs, spec: &JumpSpec) -> anyhow::Result<Vec<StakeRow>> {
    stake_sheet(d, stake(a)?, spec.station_spacing_m).map_err(|e| anyhow::anyhow!("--station-step: {e}"))
}

/// A length rounded to the centimetre (or to 0.01 ft), without `-0.00`.
pub fn cm(v_m: f64, ft: bool) -> String {
    let v = crate::units::Display { ft }.len(v_m);
    let r = (v * 100.0).round() / 100.0 + 0.0;
    format!("{r:.2}")
}

/// The build sheet's CSV header and rows (lengths in m, or ft with `ft`).
pub fn build_sheet_rows(sheet: &[StakeRow], ft: bool) -> (Vec<String>, Vec<Vec<String>>) {
    let u = if ft { "ft" } else { "m" };
    let header = ["station_along_slope", "x", "ground_y", "surface_y", "snow_depth", "width"]
        .iter()
        .map(|h| format!("{h}_{u}"))
        .chain(["part".to_string(), "landmark".to_string()])
        .collect();
    let rows = sheet
        .iter()
        .map(|r| {
            vec![
                cm(r.station_along_slope_m, ft),
                cm(r.x_m, ft),
                cm(r.ground_y_m, ft),
                cm(r.surface_y_m, ft),
                cm(r.snow_depth_m, ft),
                cm(r.width_m, ft),
                part_key(r.part),
                r.landmarks.iter().map(|m| landmark_key(*m)).collect::<Vec<_>>().join("+"),
            ]
        })
        .collect();
    (header, rows)
}

fn part_key(p: parkjump::design::snow::JumpPart) -> String {
    serde_json::to_value(p).ok().and_then(|v| v.as_str().map(String::from)).unwrap_or_default()
}

/// The name of a landmark in a figure; `None` for those left unmarked there
/// (the takeoff start, the end of the constant-EFH part and the run-out,
/// which the build sheet stakes, would crowd the side view).
fn landmark_figure_name(m: Landmark) -> Option<&'static str> {
    match m {
        Landmark::TransitionStart => Some("transition"),
        Landmark::Lip => Some("lip"),
        Landmark::LandingStart => Some("landing starts"),
        Landmark::DesignLandingPoint => Some("design landing"),
        Landmark::Bucket => Some("bucket"),
        _ => None,
    }
}

fn landmark_key(m: Landmark) -> String {
    serde_json::to_value(m).ok().and_then(|v| v.as_str().map(String::from)).unwrap_or_default()
}

/// The printable build-sheet page of the report: a side view with the stake
/// marks, the table, and why the landing starts with a short steep drop.
pub fn build_sheet_html(dz: &Designed, a: &DesignArgs) -> anyhow::Result<String> {
    use crate::cmd::report::{esc, html_table, inline_svg};
    let d = &dz.design;
    let ft = units_ft(&a.format)?;
    let sheet = build_sheet(d, a, &dz.spec)?;
    // The side view in SI, converted with the figure; the text's numbers in the display units.
    let disp = crate::units::current();
    let (u, k) = (disp.len_unit(), disp.len(1.0));
    let (x0, x1) = (d.transition_start_x_m - 3.0, d.snow_end_x_m() + 3.0);
    let xs: Vec<f64> = (0..=500).map(|i| x0 + (x1 - x0) * i as f64 / 500.0).collect();
    let ground: Vec<(f64, f64)> = xs.iter().map(|&x| (x, d.ground_y_m(x))).collect();
    let surface: Vec<(f64, f64)> = xs.iter().map(|&x| (x, d.surface.height_m(x).max(d.ground_y_m(x)))).collect();
    // Each stake as a post from the ground up to the finished surface: its height is the snow to build there.
    let stakes: Vec<(f64, f64)> = sheet
        .iter()
        .filter(|r| r.landmarks.is_empty())
        .flat_map(|r| [(r.x_m, r.ground_y_m), (r.x_m, r.surface_y_m), (f64::NAN, f64::NAN)])
        .collect();
    let marks: Vec<(f64, f64, &str)> = sheet
        .iter()
        .filter_map(|r| Some((r.x_m, r.surface_y_m, r.landmarks.iter().find_map(|m| landmark_figure_name(*m))?)))
        .collect();
    let side = Chart::new("", "x from the start of the approach (m)", "height (m)")
        .band("snow to build", surface.clone(), ground.clone(), Color(120, 170, 230))
        .with(Series::line("parent ground", ground, Color(140, 90, 40)))
        .line("finished snow surface", surface, Color::palette(0))
        .with(Series::new(
            "stakes (ground to finished surface)",
            stakes,
            parkjump_plot::Style::Line { color: Color::palette(6), width: 0.7, dash: Dash::Solid },
        ))
        .with_equal_aspect();
    let side = marks.into_iter().fold(side, |c, (x, y, name)| c.mark(x, y, name));
    let stake_name = match a.stake.as_str() {
        "start" => "the start of the approach",
        "takeoff" => "the foot of the takeoff (where the transition leaves the approach)",
        _ => "the lip (on the ground below it)",
    };
    let step = disp.len(dz.spec.station_spacing_m);
    let fig = Figure::new(
        "Build sheet: side view",
        format!("stakes every {step:.2} {u} along the slope from {stake_name}; landmarks marked"),
        vec![side],
    );
    let (header, rows) = build_sheet_rows(&sheet, ft);
    let mut h = String::new();
    h.push_str("<section class=\"page\">\n<h2>8. Build sheet</h2>\n");
    h.push_str(&format!(
        "<p>Stations every {step:.2} {u} measured <b>along the slope</b> (the parent ground, before any snow is moved) \
         from {}; negative stations are uphill of it. Heights are to the centimetre. Landmark rows are named.</p>\n",
        esc(stake_name)
    ));
    h.push_str(&format!("<figure>\n{}\n</figure>\n", inline_svg(&crate::units::figure_in(disp, fig).to_svg())));
    h.push_str(&format!(
        "<p><b>The short steep drop after the lip.</b> A constant-EFH landing (Eq. 20) holds the same EFH for every \
         takeoff speed, down to a rider who barely leaves the lip. Such a rider has almost no forward speed, so \
         the surface under them must fall away almost vertically: the family of constant-EFH surfaces converges \
         on the point {h:.2} {u} below the lip. The landing therefore starts {edge:.2} {u} beyond the lip, joined \
         to it by a short steep face. Nobody leaving the lip at a riding speed lands on that face; it is not a \
         landing zone. Build it as steep as the snow stands.</p>\n",
        h = d.efh_m * k,
        edge = d.efh_edge_x_from_lip_m * k
    ));
    let header: Vec<String> = header
        .iter()
        .map(|c| match c.rsplit_once('_') {
            Some((name, unit)) if unit == "m" || unit == "ft" => format!("{} ({unit})", name.replace('_', " ")),
            _ => c.replace('_', " "),
        })
        .collect();
    // Words, not keys, on paper: `constant_efh_landing` reads "constant efh landing".
    let rows: Vec<Vec<String>> =
        rows.into_iter().map(|r| r.into_iter().map(|c| c.replace('_', " ").replace('+', ", ")).collect()).collect();
    h.push_str(&html_table(&header, &rows));
    h.push_str("</section>\n");
    Ok(h)
}
