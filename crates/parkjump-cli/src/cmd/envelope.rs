//! `parkjump envelope design|tabletop|profile` and `design --for-envelope`:
//! the whole parameter space of a jump (Sec. II.C) against the criteria,
//! maps of EFH over two parameters, start points per snow condition, and
//! the cheapest design that passes for every rider. Parses, calls
//! [`parkjump::envelope`], prints.

use crate::cmd::design::{spec_from, DesignInputs};
use crate::cmd::fly::TabletopArgs;
use crate::cmd::sweep::axis;
use crate::input::ProfileFormatArgs;
use crate::output::{Cell, KeyValues, Run, Table};
use crate::progress::Progress;
use crate::rider::RiderArgs;
use crate::units::{limit_text, EFH_DECIMALS};
use anyhow::{anyhow, bail};
use clap::{Args, Subcommand};
use parkjump::design::jump::{design_jump, JumpSpec, TransitionSpec};
use parkjump::envelope::{
    case_count, design_for_envelope_with_progress, run_envelope, Criteria, Envelope, EnvelopeJump, EnvelopeOptions,
    Map, MapSpec, Parameter, Parameters, SearchOptions, SearchOutcome, Space, StartSchedule,
};
use parkjump::ranges::{self, Range};
use parkjump::surfaces::StandardTakeoff;
use parkjump::sweep::Axis;
use parkjump::Error;
use parkjump_plot::{Cells, Chart, Color, ColorScale, Dash, Figure, Series, Style};
use serde_json::{json, Value};
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

/// Rider height: the mass centre above the snow.
pub const RIDER_HEIGHT_M: Range = Range {
    quantity: "rider mass-centre height above the snow",
    min: 0.0,
    max: parkjump::surfaces::offset::MAX_RIDER_HEIGHT_M,
    unit: "m",
    reason: "0 is the paper's point rider; a mass centre above 3 m is no rider.",
};
/// Landing width of a tabletop or surveyed landing.
pub const LANDING_WIDTH_M: Range = Range {
    quantity: "landing width",
    min: 0.3,
    max: 150.0,
    unit: "m",
    reason: "3 × the narrowest (0.1 m) to 3 × the widest (50 m) takeoff width.",
};
/// Shortest straight takeoff, in seconds of the lip speed.
pub const STRAIGHT_TAKEOFF_S: Range = Range {
    quantity: "straight takeoff time",
    min: 0.01,
    max: 2.0,
    unit: "s",
    reason: "USTPC asks 0.3 s (nordic 0.25 s); above 2 s no park takeoff passes.",
};
/// Snow budget of a design search.
pub const SNOW_BUDGET_M3: Range = Range {
    quantity: "snow budget",
    min: 1.0,
    max: 1.0e6,
    unit: "m³",
    reason: "From a single roller to a whole big-air jump many times over.",
};

/// The ranges of the parameter space, each `LO:HI:N` (N evenly spaced values,
/// both ends included) or one value. Defaults: the paper's ranges, or the
/// single value of the matching rider flag (`--friction`, `--cda-m2`, …) when
/// that is given.
#[derive(Debug, Clone, Default, Args, serde::Serialize)]
#[command(next_help_heading = "Parameter space (LO:HI:N or one value)")]
pub struct SpaceArgs {
    /// Friction coefficients μ [default: 0.04:0.12:5]
    #[arg(long, value_name = "LO:HI:N")]
    pub frictions: Option<String>,
    /// Drag areas C_dA, m² [default: 0.279:0.836:3]
    #[arg(long, value_name = "LO:HI:N")]
    pub cdas_m2: Option<String>,
    /// Air densities, kg/m³ [default: 0.85:1.2:2]
    #[arg(long, value_name = "LO:HI:N")]
    pub air_densities_kg_m3: Option<String>,
    /// Horizontal winds, m/s (positive downhill) [default: 0]
    #[arg(long, value_name = "LO:HI:N", allow_hyphen_values = true)]
    pub winds_m_s: Option<String>,
    /// Lift-to-drag ratios [default: 0:0.1:2]
    #[arg(long, value_name = "LO:HI:N")]
    pub lift_drag_ratios: Option<String>,
    /// Rider masses, kg [default: 75]
    #[arg(long, value_name = "LO:HI:N")]
    pub masses_kg: Option<String>,
    /// Rider mass-centre heights above the snow, m [default: 0.9]
    #[arg(long, value_name = "LO:HI:N")]
    pub rider_heights_m: Option<String>,
    /// Pop speeds, m/s [default: -2.6:1.2:5, McNeil's field range]
    #[arg(long, value_name = "LO:HI:N", allow_hyphen_values = true)]
    pub pops_m_s: Option<String>,
    /// Sideways takeoff speeds, m/s [default: 0:1:2]
    #[arg(long, value_name = "LO:HI:N", allow_hyphen_values = true)]
    pub lateral_speeds_m_s: Option<String>,
    /// Start points: approach lengths along the slope, m [default: the jump's own start]; with several,
    /// the start schedule per snow condition
    #[arg(long, value_name = "LO:HI:N")]
    pub approach_lengths_m: Option<String>,
    /// EFH criterion, m: every case is held to it, and `design`'s checklist (text, JSON, report)
    #[arg(long, default_value_t = 1.5, value_name = "M")]
    pub criterion_m: f64,
    /// Largest peak radial acceleration v²/R in the transition, g: every case and `design`'s checklist are
    /// held to it, and a designed jump's default transition (no --radius-m or --transition-max-g) is sized to it
    #[arg(long, default_value_t = 2.0, value_name = "G")]
    pub radial_limit_g: f64,
    /// Shortest straight takeoff, in seconds of the rider's lip speed (USTPC: 0.3): every case and
    /// `design`'s checklist are held to it, and a designed jump's takeoff (no --takeoff-length-m) is sized to it
    /// at the design speed
    #[arg(long, default_value_t = 0.3, value_name = "S")]
    pub straight_takeoff_s: f64,
    /// No progress bar on stderr
    #[arg(long)]
    pub quiet: bool,
}

/// Starts searched by `design --for-envelope`, as fractions of the approach.
const APPROACH_FRACTION: Range = Range {
    quantity: "start as a fraction of the approach length",
    min: 0.05,
    max: 1.0,
    unit: "",
    reason: "1 is the top of the site; below a twentieth the approach is no approach.",
};

/// Most candidate designs `design --for-envelope` tries: each is a full
/// design and a full envelope run (about 0.1 s for the default space), so
/// 2 000 is a few minutes on two cores.
pub const MAX_SEARCH_DESIGNS: usize = 2000;

/// The grid of design variables `design --for-envelope` searches, each
/// `LO:HI:N` or one value; a flag not given keeps the library's default
/// ([`SearchOptions::default`]).
#[derive(Debug, Clone, Default, Args, serde::Serialize)]
#[command(next_help_heading = "Design search (with --for-envelope; LO:HI:N or one value)")]
pub struct SearchArgs {
    /// Takeoff angles θ_T searched, degrees [default: 12.5:32.5:5]
    #[arg(long, value_name = "LO:HI:N", requires = "for_envelope")]
    pub search_takeoff_deg: Option<String>,
    /// Design EFHs searched, m [default: 0.5:1:3]
    #[arg(long, value_name = "LO:HI:N", requires = "for_envelope")]
    pub search_efh_m: Option<String>,
    /// Circular transition radii searched, m: every candidate gets a circular transition of one of them
    /// [default: 15:30:3 with --radius-m; otherwise no radii: the transition sized to --radial-limit-g
    /// at each candidate's design speed, or with --transition-max-g the clothoid sized by its g limit]
    #[arg(long, value_name = "LO:HI:N", requires = "for_envelope")]
    pub search_radii_m: Option<String>,
    /// Starts searched, as fractions of the approach length (1: the top of the site) [default: 1 and 0.75]
    #[arg(long, value_name = "LO:HI:N", requires = "for_envelope")]
    pub search_approach_fractions: Option<String>,
    /// Straight takeoff lengths searched, m [default: each candidate's takeoff sized to
    /// --straight-takeoff-s at its design speed, the space's fastest rider's: the shortest that passes;
    /// a longer one costs snow and slows every rider]
    #[arg(long, value_name = "LO:HI:N", requires = "for_envelope")]
    pub search_takeoff_lengths_m: Option<String>,
}

impl SearchArgs {
    /// The search options for `spec`: the given grids over the library's
    /// defaults. Without `--search-radii-m` the radii are the default grid
    /// when the spec has a fixed radius (`--radius-m`), else none: the spec's
    /// own transition (sized to a radial limit, or a clothoid) is searched.
    ///
    /// # Errors
    /// A grid that is not LO:HI:N or one value, a value out of its range;
    /// `--search-radii-m` with a clothoid transition.
    pub fn options(&self, snow_budget_m3: Option<f64>, spec: &JumpSpec) -> anyhow::Result<SearchOptions> {
        let mut o = SearchOptions { snow_budget_m3, ..SearchOptions::default() };
        match (spec.transition, self.search_radii_m.is_some()) {
            (TransitionSpec::ClothoidCircleClothoid { .. }, true) => bail!(
                "--search-radii-m searches circular transitions, and --transition-max-g (or transition_max_g in \
                 the --spec file) asks for a clothoid transition sized by its g limit: give one of them"
            ),
            (TransitionSpec::Circular { .. }, _) | (_, true) => {}
            (_, false) => o.radii_m = Vec::new(),
        }
        let grid = |text: &Option<String>, flag: &str, range: Range, into: &mut Vec<f64>| -> anyhow::Result<()> {
            if let Some(t) = text {
                let a = axis(t, flag, range)?;
                *into = a.values().collect();
            }
            Ok(())
        };
        if let Some(t) = &self.search_takeoff_deg {
            let a = axis(t, "search-takeoff-deg", ranges::TAKEOFF_DEG)?;
            o.takeoff_angles_rad = a.values().map(f64::to_radians).collect();
        }
        grid(&self.search_efh_m, "search-efh-m", ranges::EFH_M, &mut o.efh_m)?;
        grid(&self.search_radii_m, "search-radii-m", ranges::RADIUS_M, &mut o.radii_m)?;
        grid(
            &self.search_approach_fractions,
            "search-approach-fractions",
            APPROACH_FRACTION,
            &mut o.approach_fractions,
        )?;
        grid(
            &self.search_takeoff_lengths_m,
            "search-takeoff-lengths-m",
            ranges::TAKEOFF_LENGTH_M,
            &mut o.takeoff_lengths_m,
        )?;
        Ok(o)
    }
}

/// Refuses a search of more than [`MAX_SEARCH_DESIGNS`] designs, counted as
/// the library will search them (the design pops and the transitions included).
fn check_design_count(spec: &JumpSpec, space: &Space, o: &SearchOptions) -> anyhow::Result<()> {
    let designs = parkjump::envelope::candidate_count(spec, space, o).map_err(flag_error)?;
    if designs > MAX_SEARCH_DESIGNS {
        bail!(
            "--search-takeoff-deg × --search-efh-m × --search-radii-m × --search-approach-fractions (× the design \
             pops): {designs} designs, at most {MAX_SEARCH_DESIGNS} (each is a full design and a full envelope run)"
        );
    }
    Ok(())
}

/// The flag that widens the search along `variable` (a [`parkjump::envelope::SearchEdge`]'s).
fn search_flag(variable: &str) -> Option<&'static str> {
    Some(match variable {
        "takeoff_deg" => "--search-takeoff-deg",
        "efh_m" => "--search-efh-m",
        "transition_radius_m" => "--search-radii-m",
        "takeoff_length_m" => "--search-takeoff-lengths-m",
        "approach_length_m" => "--search-approach-fractions",
        _ => return None,
    })
}

/// The flags of `SpaceArgs` that describe the space (not the criteria).
const SPACE_FLAGS: [&str; 10] = [
    "frictions",
    "cdas-m2",
    "air-densities-kg-m3",
    "winds-m-s",
    "lift-drag-ratios",
    "masses-kg",
    "rider-heights-m",
    "pops-m-s",
    "lateral-speeds-m-s",
    "approach-lengths-m",
];

impl SpaceArgs {
    fn values(&self) -> [&Option<String>; 10] {
        [
            &self.frictions,
            &self.cdas_m2,
            &self.air_densities_kg_m3,
            &self.winds_m_s,
            &self.lift_drag_ratios,
            &self.masses_kg,
            &self.rider_heights_m,
            &self.pops_m_s,
            &self.lateral_speeds_m_s,
            &self.approach_lengths_m,
        ]
    }

    /// The first range flag given, if any (for commands where they need another flag).
    pub fn first_given(&self) -> Option<&'static str> {
        self.values().iter().zip(SPACE_FLAGS).find(|(v, _)| v.is_some()).map(|(_, f)| f)
    }

    /// The space: each range flag, else the matching rider flag's single value, else the paper's range.
    pub fn space(&self, rider: &RiderArgs) -> anyhow::Result<Space> {
        let mut s = Space::paper();
        let c = rider.conditions()?;
        s.conditions.base = c;
        let pick = |text: &Option<String>,
                    flag: &str,
                    range: Range,
                    pinned: Option<f64>,
                    into: &mut Axis|
         -> anyhow::Result<()> {
            match (text, pinned) {
                (Some(t), _) => *into = axis(t, flag, range)?,
                (None, Some(v)) => *into = Axis::fixed(v),
                (None, None) => {}
            }
            Ok(())
        };
        let cda_pin = if rider.no_drag { Some(0.0) } else { rider.cda_m2 };
        let air_pin = (rider.air_density_kg_m3.is_some() || rider.altitude_m.is_some()).then_some(c.air_density_kg_m3);
        pick(&self.frictions, "frictions", ranges::FRICTION, rider.friction, &mut s.conditions.friction)?;
        pick(&self.cdas_m2, "cdas-m2", ranges::CDA_M2, cda_pin, &mut s.conditions.cda_m2)?;
        pick(
            &self.air_densities_kg_m3,
            "air-densities-kg-m3",
            ranges::AIR_DENSITY_KG_M3,
            air_pin,
            &mut s.conditions.air_density_kg_m3,
        )?;
        pick(&self.winds_m_s, "winds-m-s", ranges::WIND_M_S, rider.wind_m_s, &mut s.conditions.wind_x_m_s)?;
        pick(
            &self.lift_drag_ratios,
            "lift-drag-ratios",
            ranges::LIFT_DRAG_RATIO,
            rider.lift_drag_ratio,
            &mut s.conditions.lift_drag_ratio,
        )?;
        pick(&self.masses_kg, "masses-kg", ranges::MASS_KG, rider.mass_kg, &mut s.conditions.mass_kg)?;
        pick(&self.rider_heights_m, "rider-heights-m", RIDER_HEIGHT_M, None, &mut s.rider_height_m)?;
        pick(&self.pops_m_s, "pops-m-s", ranges::POP_M_S, None, &mut s.pop_m_s)?;
        pick(&self.lateral_speeds_m_s, "lateral-speeds-m-s", ranges::LATERAL_M_S, None, &mut s.lateral_speed_m_s)?;
        if let Some(t) = &self.approach_lengths_m {
            s.approach_length_m = Some(axis(t, "approach-lengths-m", ranges::LENGTH_M)?);
        }
        s.validate().map_err(flag_error)?;
        Ok(s)
    }

    /// The criteria, validated with the flags' names.
    pub fn criteria(&self) -> anyhow::Result<Criteria> {
        let c = Criteria {
            efh_max_m: self.criterion_m,
            transition_radial_max_g: self.radial_limit_g,
            straight_takeoff_min_s: self.straight_takeoff_s,
        };
        for (flag, v) in [
            ("--criterion-m", self.criterion_m),
            ("--radial-limit-g", self.radial_limit_g),
            ("--straight-takeoff-s", self.straight_takeoff_s),
        ] {
            if !(v.is_finite() && v > 0.0) {
                bail!("{flag}: {v} must be a number > 0");
            }
        }
        Ok(c)
    }
}

/// A library error about a space axis, named by its flag.
fn flag_error(e: Error) -> anyhow::Error {
    let field = match &e {
        Error::OutOfRange { field, .. } | Error::NotFinite { field, .. } => *field,
        _ => return anyhow!(e),
    };
    // The library's field names where they differ from the parameters'.
    let name = match field {
        "wind_x_m_s" => "wind_m_s",
        "speed_m_s" => "takeoff_speed_m_s",
        f => f,
    };
    let Some(flag) = parameter_flag(name) else { return anyhow!(e) };
    anyhow!("{flag}: {e}")
}

/// Output flags of `envelope`.
#[derive(Debug, Clone, Args, serde::Serialize)]
#[command(next_help_heading = "Output")]
pub struct EnvelopeOutputArgs {
    /// An EFH map over two parameters, e.g. pop_m_s,friction (repeatable), each swept over two or more values
    /// (an axis of one value, such as the default --masses-kg, is refused). Names: friction, cda_m2,
    /// air_density_kg_m3, wind_m_s, lift_drag_ratio, mass_kg, rider_height_m, pop_m_s, lateral_speed_m_s,
    /// approach_length_m (with --approach-lengths-m), takeoff_speed_m_s (envelope profile, whose riders are
    /// given at the lip: it has no friction or approach_length_m to map)
    #[arg(long, value_name = "X,Y")]
    pub map: Vec<String>,
    /// Write the maps' cells to a CSV file
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Write the maps as an SVG figure (worst EFH per cell, pass/fail, the criterion contour)
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// Print JSON instead of tables
    #[arg(long)]
    pub json: bool,
}

/// The map parameters a surveyed landing (`envelope profile`) does not
/// have, and why: its riders are given at the lip, with no snow before it.
const SURVEY_HAS_NO: &[(Parameter, &str)] = &[
    (
        Parameter::Friction,
        "a surveyed landing has no approach (its riders are given at the lip by --speeds-m-s), and friction acts \
         only on the snow before the lip, so every friction would draw the same column",
    ),
    (
        Parameter::ApproachLengthM,
        "a surveyed landing has no approach to start on; its riders' speeds at the lip are --speeds-m-s (map \
         takeoff_speed_m_s)",
    ),
];

/// The map parameters a jump with an approach (`envelope design`,
/// `envelope tabletop`) does not have, and why: its riders slide to the lip.
fn approach_has_no(space: &SpaceArgs) -> Vec<(Parameter, &'static str)> {
    let mut no = vec![(
        Parameter::TakeoffSpeedMS,
        "this jump's riders slide down its approach, so their takeoff speed follows from the snow, the air and the \
         start: map friction, or approach_length_m with --approach-lengths-m",
    )];
    if space.approach_lengths_m.is_none() {
        no.push((
            Parameter::ApproachLengthM,
            "every rider starts at the jump's own start: give --approach-lengths-m as LO:HI:N to sweep the start",
        ));
    }
    no
}

impl EnvelopeOutputArgs {
    /// The `--map` values parsed, each refused (named as typed, with why)
    /// when it maps a parameter in `absent`, one this form of jump does not have.
    fn maps(&self, absent: &[(Parameter, &str)]) -> anyhow::Result<Vec<MapSpec>> {
        self.map
            .iter()
            .map(|m| {
                let parts: Vec<&str> = m.split(',').map(str::trim).collect();
                let [x, y] = parts.as_slice() else { bail!("--map: '{m}' is not two parameter names X,Y") };
                let p = |n: &str| {
                    let p = Parameter::from_name(n).ok_or_else(|| {
                        let names: Vec<&str> = Parameter::ALL.iter().map(|p| p.name()).collect();
                        anyhow!("--map: '{n}' is not a parameter (one of {})", names.join(", "))
                    })?;
                    match absent.iter().find(|(q, _)| *q == p) {
                        Some((_, why)) => bail!("--map {m}: cannot map {n}: {why}"),
                        None => Ok(p),
                    }
                };
                Ok(MapSpec { x: p(x)?, y: p(y)? })
            })
            .collect()
    }

    /// A library error about `maps` (parsed from `--map`) named by the
    /// `--map` value as typed and, for an axis of one value, the flag that
    /// sweeps it; any other error as [`flag_error`] names it.
    fn map_error(&self, maps: &[MapSpec], e: Error) -> anyhow::Error {
        let typed = |x: &str, y: &str| {
            let i = maps.iter().position(|m| (m.x.name(), m.y.name()) == (x, y));
            i.and_then(|i| self.map.get(i)).map_or_else(|| format!("{x},{y}"), Clone::clone)
        };
        match e {
            Error::MapNeedsTwoParameters { x, y } => anyhow!("--map {}: {e}", typed(x, y)),
            Error::MapAxisFixed { map, x, y, x_value, y_value } => {
                let typed = self.map.get(map).cloned().unwrap_or_else(|| format!("{x},{y}"));
                let fixed: Vec<(&str, f64)> =
                    [(x, x_value), (y, y_value)].into_iter().filter_map(|(n, v)| Some((n, v?))).collect();
                let axes: Vec<String> = fixed
                    .iter()
                    .map(|(n, _)| format!("the {n} axis ({})", parameter_flag(n).unwrap_or("its range flag")))
                    .collect();
                let values: Vec<String> = fixed.iter().map(|(_, v)| ranges::readable(*v)).collect();
                let flags: Vec<&str> =
                    fixed.iter().map(|(n, _)| parameter_flag(n).unwrap_or("its range flag")).collect();
                let (has, shape) = match (x_value, y_value) {
                    (Some(_), Some(_)) => ("each have", "one cell"),
                    (Some(_), None) => ("has", "one column"),
                    _ => ("has", "one row"),
                };
                anyhow!(
                    "--map {typed}: {} {has} one value ({}), so the map would be {shape}: give {} as LO:HI:N with \
                     N of 2 or more",
                    axes.join(" and "),
                    values.join(" and "),
                    flags.join(" and ")
                )
            }
            e => flag_error(e),
        }
    }
}

/// The flag that sweeps the parameter `name` (a [`Parameter::name`]).
fn parameter_flag(name: &str) -> Option<&'static str> {
    Some(match name {
        "friction" => "--frictions",
        "cda_m2" => "--cdas-m2",
        "air_density_kg_m3" => "--air-densities-kg-m3",
        "wind_m_s" => "--winds-m-s",
        "lift_drag_ratio" => "--lift-drag-ratios",
        "mass_kg" => "--masses-kg",
        "rider_height_m" => "--rider-heights-m",
        "pop_m_s" => "--pops-m-s",
        "lateral_speed_m_s" => "--lateral-speeds-m-s",
        "approach_length_m" => "--approach-lengths-m",
        "takeoff_speed_m_s" => "--speeds-m-s",
        _ => return None,
    })
}

#[derive(Debug, Args, serde::Serialize)]
pub struct EnvelopeArgs {
    #[command(subcommand)]
    #[serde(flatten)]
    pub form: EnvelopeForm,
}

/// In `inputs`: `"form": "design"` beside the form's flags.
#[derive(Debug, Subcommand, serde::Serialize)]
#[serde(tag = "form", rename_all = "snake_case")]
#[allow(clippy::large_enum_variant)] // parsed once per run
pub enum EnvelopeForm {
    /// A constant-EFH jump designed by the `design` flags
    Design(EnvelopeDesignArgs),
    /// The paper's tabletop behind the standard approach (Sec. III.B)
    Tabletop(EnvelopeTabletopArgs),
    /// A surveyed landing (as `analyze` reads it) with the riders' takeoff speeds
    Profile(EnvelopeProfileArgs),
}

#[derive(Debug, Args, serde::Serialize)]
#[command(allow_negative_numbers = true)]
pub struct EnvelopeDesignArgs {
    #[command(flatten)]
    #[serde(flatten)]
    pub inputs: DesignInputs,
    /// Read the design inputs from a TOML file
    #[arg(long, value_name = "FILE")]
    pub spec: Option<PathBuf>,
    #[command(flatten)]
    #[serde(flatten)]
    pub space: SpaceArgs,
    #[command(flatten)]
    #[serde(flatten)]
    pub out: EnvelopeOutputArgs,
    #[command(flatten)]
    #[serde(flatten)]
    pub format: ProfileFormatArgs,
}

#[derive(Debug, Args, serde::Serialize)]
#[command(allow_negative_numbers = true)]
pub struct EnvelopeTabletopArgs {
    #[command(flatten)]
    #[serde(flatten)]
    pub units: crate::units::UnitsArgs,
    /// Takeoff angle θ_T, degrees (positive: rising)
    #[arg(long, default_value_t = 20.0, value_name = "DEG")]
    pub takeoff_deg: f64,
    #[command(flatten)]
    #[serde(flatten)]
    pub table: TabletopArgs,
    /// Approach pitch θ_A, degrees
    #[arg(long, default_value_t = 15.0, value_name = "DEG")]
    pub approach_deg: f64,
    /// The riders' start: approach length along the slope, m (--approach-lengths-m sweeps it)
    #[arg(long, default_value_t = 100.0, value_name = "M")]
    pub approach_length_m: f64,
    /// Transition radius R, m
    #[arg(long, default_value_t = 15.0, value_name = "M")]
    pub radius_m: f64,
    /// Straight takeoff length L_TO, m
    #[arg(long, default_value_t = 4.0, value_name = "M")]
    pub takeoff_length_m: f64,
    /// Landing width, m (the guideline: 3 × the takeoff width)
    #[arg(long, default_value_t = 12.0, value_name = "M")]
    pub landing_width_m: f64,
    #[command(flatten)]
    #[serde(flatten)]
    pub space: SpaceArgs,
    #[command(flatten)]
    #[serde(flatten)]
    pub out: EnvelopeOutputArgs,
}

#[derive(Debug, Args, serde::Serialize)]
#[command(allow_negative_numbers = true)]
pub struct EnvelopeProfileArgs {
    /// Surveyed profile: x,y (takeoff lip at the origin, landing at x > 0) or distance,angle
    pub file: PathBuf,
    /// Takeoff angle at the lip, degrees (positive: rising). Default for distance-angle data: the first reading
    #[arg(long, value_name = "DEG")]
    pub takeoff_deg: Option<f64>,
    /// x of the takeoff lip in the file's coordinates (x,y data), m
    #[arg(long, default_value_t = 0.0, value_name = "X")]
    pub takeoff_x_m: f64,
    /// y of the takeoff lip in the file's coordinates (x,y data), m
    #[arg(long, default_value_t = 0.0, value_name = "Y")]
    pub takeoff_y_m: f64,
    /// No-pop takeoff speeds at the lip, m/s, LO:HI:N or one value (the survey has no approach to slide down)
    #[arg(long, value_name = "LO:HI:N")]
    pub speeds_m_s: String,
    /// Landing width, m
    #[arg(long, default_value_t = 12.0, value_name = "M")]
    pub landing_width_m: f64,
    #[command(flatten)]
    #[serde(flatten)]
    pub space: SpaceArgs,
    #[command(flatten)]
    #[serde(flatten)]
    pub out: EnvelopeOutputArgs,
    #[command(flatten)]
    #[serde(flatten)]
    pub format: ProfileFormatArgs,
}

fn run_with_progress(
    jump: &EnvelopeJump,
    space: &Space,
    criteria: &Criteria,
    out: &EnvelopeOutputArgs,
    maps: &[MapSpec],
    quiet: bool,
    json: bool,
) -> anyhow::Result<(Envelope, f64)> {
    let total = case_count(jump, space).map_err(flag_error)?;
    let p = Progress::new(total, "cases", quiet, json);
    let t0 = Instant::now();
    let env = run_envelope(jump, space, criteria, maps, &EnvelopeOptions::default(), &|n| p.tick(n));
    p.finish();
    Ok((env.map_err(|e| out.map_error(maps, e))?, t0.elapsed().as_secs_f64()))
}

pub fn run(a: &EnvelopeArgs, rider: &RiderArgs, run: &mut Run) -> anyhow::Result<()> {
    match &a.form {
        EnvelopeForm::Design(d) => run_design(d, rider, run),
        EnvelopeForm::Tabletop(t) => run_tabletop(t, rider, run),
        EnvelopeForm::Profile(p) => run_profile(p, rider, run),
    }
}

fn longest(space: &Space) -> Option<f64> {
    space.approach_length_m.map(|a| a.lo.max(a.hi))
}

fn run_design(a: &EnvelopeDesignArgs, rider: &RiderArgs, run: &mut Run) -> anyhow::Result<()> {
    run.check_outputs(&[("--csv", a.out.csv.as_deref()), ("--svg", a.out.svg.as_deref())])?;
    let space = a.space.space(rider)?;
    let criteria = a.space.criteria()?;
    let maps = a.out.maps(&approach_has_no(&a.space))?;
    // The default transition sized to the envelope's radial limit, as `design` sizes it.
    let spec = crate::cmd::design::sized_to(spec_from(&a.inputs, a.spec.as_deref(), &a.format, rider)?, &criteria);
    crate::cmd::design::record_effective(&spec, &a.inputs, a.spec.as_deref(), rider, run)?;
    let d = design_jump(&spec)?;
    let jump = EnvelopeJump::design(&d, longest(&space)).map_err(flag_error)?;
    let title = format!(
        "Envelope of a constant-EFH jump (EFH {} m, takeoff {:.1}°, design speed {:.2} m/s)",
        d.efh_m,
        d.takeoff_angle_rad.to_degrees(),
        d.design_speed_m_s
    );
    let (env, secs) = run_with_progress(&jump, &space, &criteria, &a.out, &maps, a.space.quiet, a.out.json)?;
    report(&env, &space, &a.out, &title, secs, run)
}

fn run_tabletop(a: &EnvelopeTabletopArgs, rider: &RiderArgs, run: &mut Run) -> anyhow::Result<()> {
    run.check_outputs(&[("--csv", a.out.csv.as_deref()), ("--svg", a.out.svg.as_deref())])?;
    let space = a.space.space(rider)?;
    let criteria = a.space.criteria()?;
    let maps = a.out.maps(&approach_has_no(&a.space))?;
    let geometry = StandardTakeoff {
        approach_pitch_rad: a.approach_deg.to_radians(),
        approach_length_m: a.approach_length_m,
        radius_m: a.radius_m,
        takeoff_angle_rad: a.takeoff_deg.to_radians(),
        takeoff_length_m: a.takeoff_length_m,
    };
    let jump = EnvelopeJump::tabletop(&geometry, &a.table.tabletop(), a.landing_width_m, longest(&space)).map_err(
        |e| match &e {
            Error::OutOfRange { field: "landing_width_m", .. } => anyhow!("--landing-width-m: {e}"),
            _ => anyhow!(e),
        },
    )?;
    let title = format!(
        "Envelope of a tabletop: lip {} m above a {} m deck, {}° landing, {}° takeoff, {}° approach",
        a.table.lip_height_m, a.table.deck_m, a.table.landing_deg, a.takeoff_deg, a.approach_deg
    );
    let (env, secs) = run_with_progress(&jump, &space, &criteria, &a.out, &maps, a.space.quiet, a.out.json)?;
    report(&env, &space, &a.out, &title, secs, run)
}

fn run_profile(a: &EnvelopeProfileArgs, rider: &RiderArgs, run: &mut Run) -> anyhow::Result<()> {
    run.input_file(&a.file);
    run.check_outputs(&[("--csv", a.out.csv.as_deref()), ("--svg", a.out.svg.as_deref())])?;
    if let Some(flag) = a.space.approach_lengths_m.as_ref().map(|_| "approach-lengths-m") {
        bail!("--{flag}: a surveyed landing has no approach to start on; its riders' speeds are --speeds-m-s");
    }
    if a.space.frictions.is_some() {
        bail!("--frictions: a surveyed landing has no approach, and friction acts only on the snow before the lip");
    }
    let space = a.space.space(rider)?;
    let criteria = a.space.criteria()?;
    let maps = a.out.maps(SURVEY_HAS_NO)?;
    let survey =
        crate::cmd::analyze::read_survey_landing(&a.file, &a.format, (a.takeoff_x_m, a.takeoff_y_m), a.takeoff_deg)?;
    let speeds = axis(&a.speeds_m_s, "speeds-m-s", ranges::SPEED_M_S)?;
    // What `analyze` says of the same survey: its gaps, its scatter; and a
    // landing that starts past the lip is one over a gap.
    use parkjump::surfaces::Profile;
    let (x0, x1) = (survey.surface.x_start_m(), survey.surface.x_end_m());
    crate::cmd::analyze::survey_warnings(
        &survey.surface,
        (x0, x1),
        "the landings there depend on the shape assumed between the points",
        run,
    );
    let gap = parkjump::surfaces::offset::gap_edge_of(&survey.surface);
    if gap.is_none() {
        // A landing that starts at the lip (or within 3 cm of it) must not lie
        // above it by more than `analyze` allows there.
        use parkjump::analysis::landing::{check_lip_height, LandingOptions};
        let tolerance = LandingOptions::default().lip_tolerance_m;
        check_lip_height(survey.surface.height_m(x0.max(0.0)), tolerance).map_err(flag_error)?;
    }
    if let Some((x0, _)) = gap {
        run.warn(crate::cmd::analyze::starts_past_lip(x0, "fails the landing criteria"));
    }
    let jump = EnvelopeJump::landing_only(survey.takeoff_rad, Arc::new(survey.surface), speeds, a.landing_width_m)
        .map_err(|e| match &e {
            Error::OutOfRange { field: "landing_width_m", .. } => anyhow!("--landing-width-m: {e}"),
            _ => flag_error(e),
        })?;
    let title = format!(
        "Envelope of the surveyed landing {} (takeoff {:.1}°)",
        a.file.display(),
        survey.takeoff_rad.to_degrees()
    );
    // A step-up's edge too close to the lip for some riders: every case of
    // theirs fails, which is the answer, but it is a fact of the survey worth
    // saying before the table.
    let strikes = parkjump::envelope::takeoff_failures(&jump, &space).map_err(flag_error)?;
    if let Some((_, first)) = strikes.first() {
        let heights: Vec<String> = strikes.iter().map(|(h, _)| format!("{h:.2}")).collect();
        run.warn(format!(
            "{first}; {} of the {} rider heights in the space ({} m) take off inside the landing, and every case of \
             theirs fails the landing criteria",
            strikes.len(),
            space.rider_height_m.count,
            heights.join(", ")
        ));
    }
    let (env, secs) = run_with_progress(&jump, &space, &criteria, &a.out, &maps, a.space.quiet, a.out.json)?;
    report(&env, &space, &a.out, &title, secs, run)
}

/// The envelope as JSON: the library's result with degrees and names added.
pub fn envelope_json(env: &Envelope, space: &Space) -> anyhow::Result<Value> {
    let mut v = serde_json::to_value(env)?;
    // The limits under the flags' names, as every other command spells them.
    if let Some(l) = v.get_mut("limits").and_then(Value::as_object_mut) {
        for (lib, flag) in [
            ("efh_max_m", "criterion_m"),
            ("transition_radial_max_g", "radial_limit_g"),
            ("straight_takeoff_min_s", "straight_takeoff_s"),
        ] {
            if let Some(x) = l.remove(lib) {
                l.insert(flag.into(), x);
            }
        }
    }
    v["space"] = serde_json::to_value(space)?;
    if let Some(s) = &env.start_schedule {
        v["start_schedule"] = serde_json::to_value(&s.bands)?;
        v["start_points_per_friction"] = serde_json::to_value(&s.per_friction)?;
        v["single_start"] = json!(s.single_start);
        v["frictions_without_start"] = json!(s.frictions_without_start);
    }
    Ok(v)
}

/// A case's parameters in words, lengths and speeds in the display units.
fn describe(p: &Parameters) -> String {
    let d = crate::units::current();
    let mut s = format!(
        "μ {:.3}, C_dA {:.3} m², ρ {:.3} kg/m³, wind {}, lift/drag {:.3}, {:.0} kg, height {}, pop {}, sideways {}",
        p.friction,
        p.cda_m2,
        p.air_density_kg_m3,
        d.format(p.wind_m_s, 2, "m/s"),
        p.lift_drag_ratio,
        p.mass_kg,
        d.format(p.rider_height_m, 2, "m"),
        d.format(p.pop_m_s, 2, "m/s"),
        d.format(p.lateral_speed_m_s, 2, "m/s")
    );
    if let Some(l) = p.approach_length_m {
        s += &format!(", start {}", d.format(l, 1, "m"));
    }
    if let Some(v) = p.takeoff_speed_m_s {
        s += &format!(", takeoff {}", d.format(v, 2, "m/s"));
    }
    s
}

/// Prints the envelope (JSON or tables) and stages the map files.
fn report(
    env: &Envelope,
    space: &Space,
    out: &EnvelopeOutputArgs,
    title: &str,
    secs: f64,
    run: &mut Run,
) -> anyhow::Result<()> {
    if env.pass_fraction < 1.0 {
        if let Some(b) = env.binding() {
            run.warn(format!(
                "{:.1} % of the cases fail at least one criterion; {} binds (passes {:.1} %)",
                100.0 * (1.0 - env.pass_fraction),
                b.name.name(),
                100.0 * b.pass_fraction
            ));
        }
    }
    if let Some(w) = env.start_schedule.as_ref().and_then(|s| frictions_without_start(s, space)) {
        run.warn(w);
    }
    if let Some(path) = &out.csv {
        let mut rows = Vec::new();
        // A parameter's values in the display units, its name saying so (`pop_m_s` → `pop_mph`).
        let d = crate::units::current();
        for (i, m) in env.maps.iter().enumerate() {
            let ((xn, kx), (yn, ky)) = (d.column(m.x.name()), d.column(m.y.name()));
            for (iy, y) in m.y_values.iter().enumerate() {
                for (ix, x) in m.x_values.iter().enumerate() {
                    rows.push(vec![
                        (i + 1).to_string(),
                        xn.clone(),
                        parkjump_io::csv_number(Some(*x * kx)),
                        yn.clone(),
                        parkjump_io::csv_number(Some(*y * ky)),
                        parkjump_io::csv_number(m.worst_efh_m[iy][ix]),
                        parkjump_io::csv_number(Some(m.pass_fraction[iy][ix])),
                    ]);
                }
            }
        }
        run.csv(path, &["map", "x_parameter", "x", "y_parameter", "y", "worst_efh_m", "pass_fraction"], rows)?;
    }
    if let Some(path) = &out.svg {
        if env.maps.is_empty() {
            bail!("--svg draws the maps: give at least one --map X,Y");
        }
        for m in &env.maps {
            let cells = m.x_values.len() * m.y_values.len();
            let empty = m.worst_efh_m.iter().flatten().filter(|e| e.is_none()).count();
            if empty > 0 {
                run.warn(format!(
                    "the {} × {} map has {empty} of {cells} cells where no case lands: the figure marks them \
                     'no case landed' and its worst-EFH lines skip them",
                    m.x, m.y
                ));
            }
        }
        run.figure(path, map_figure(env, title))?;
    }
    if out.json {
        let mut v = envelope_json(env, space)?;
        v["computed_in_s"] = json!(secs);
        run.print_json(v);
        return Ok(());
    }
    println!("{title}\n{}", summary(env, secs).render());
    print!("{}", criteria_table(env).render());
    if let Some(t) = measured_table(env) {
        println!("\nWorst measured case of each criterion whose worst case above could not be measured");
        print!("{}", t.render());
    }
    if let Some(s) = &env.start_schedule {
        print_schedule(s, space);
    }
    for m in &env.maps {
        print!("{}", map_table(m));
    }
    Ok(())
}

/// A map as a text table: the worst EFH of each cell, the x parameter's
/// values across and the y parameter's down, each in the display units and
/// named by its label ("pop (mph)"). Every number is converted here, before
/// it is rounded; the table's own column rule converts none (its headers
/// are values).
fn map_table(m: &Map) -> String {
    let d = crate::units::current();
    let (x_label, y_label) = (d.label(&m.x.label()).0, d.label(&m.y.label()).0);
    let value = |p: Parameter, v: f64| format!("{:.3}", d.quantity(v, p.quantity().1).0);
    let mut header = vec![format!("{y_label} \\ {x_label}")];
    header.extend(m.x_values.iter().map(|&x| value(m.x, x)));
    let refs: Vec<&str> = header.iter().map(String::as_str).collect();
    let mut t = Table::new(&refs);
    for (iy, &y) in m.y_values.iter().enumerate() {
        let mut row = vec![value(m.y, y)];
        row.extend((0..m.x_values.len()).map(|ix| {
            let mark = if m.pass_fraction[iy][ix] == 1.0 { "*" } else { "" };
            m.worst_efh_m[iy][ix]
                .map_or("-".into(), |e| format!("{}{mark}", crate::units::fixed(d.len(e), EFH_DECIMALS)))
        }));
        t.row(row);
    }
    format!(
        "\nWorst EFH ({}) over {x_label} (columns) and {y_label} (rows); * marks cells where every case passes\n{}",
        d.len_unit(),
        t.render()
    )
}

/// The swept approach lengths in words: "30.0 to 40.0 m, 3 lengths".
fn swept_lengths(space: &Space) -> String {
    match space.approach_length_m {
        Some(a) if a.count > 1 => format!("{:.1} to {:.1} m, {} lengths", a.lo, a.hi, a.count),
        Some(a) => format!("{:.1} m", a.lo),
        None => "the jump's own start".into(),
    }
}

/// The frictions for which no swept approach length passes, as a warning
/// that names them, the range swept, what fails and what to change (`None`
/// when every friction has a start).
fn frictions_without_start(s: &StartSchedule, space: &Space) -> Option<String> {
    if s.frictions_without_start.is_empty() {
        return None;
    }
    let mu: Vec<String> = s.frictions_without_start.iter().map(|f| format!("{f:.3}")).collect();
    let which = if s.bands.is_empty() {
        format!("any friction swept (μ {})", mu.join(", "))
    } else {
        format!("μ {} ({} of the {} frictions swept)", mu.join(", "), mu.len(), s.per_friction.len())
    };
    Some(format!(
        "no approach length swept ({}) passes every case for {which}: widen --approach-lengths-m (longer \
         starts for riders who land short or stop, shorter ones for those who overshoot; the criteria table \
         shows what fails), or narrow the riders and snow that must pass (--frictions, --pops-m-s, --cdas-m2, …)",
        swept_lengths(space)
    ))
}

/// The start schedule's tables: the passing lengths per friction, then the
/// marked starts; when no friction has one, says so in place of an empty table.
fn print_schedule(s: &StartSchedule, space: &Space) {
    println!("\nStart points per snow condition (approach length along the slope)");
    let mut t = Table::new(&["friction", "passing approach lengths (m)"]);
    for f in &s.per_friction {
        t.row(vec![
            format!("{:.3}", f.friction),
            match (f.approach_length_low_m, f.approach_length_high_m) {
                (Some(a), Some(b)) => format!("{a:.1} to {b:.1}"),
                _ => "none".into(),
            },
        ]);
    }
    print!("{}", t.render());
    if s.bands.is_empty() {
        println!(
            "No start to mark: no approach length swept ({}) passes every case for any friction (see the warning)",
            swept_lengths(space)
        );
        return;
    }
    let mut t = Table::new(&["friction from", "to", "mark the start at (m)", "start above the lip (m)"]);
    for b in &s.bands {
        t.row_cells(vec![
            Cell::Number(Some(b.friction_low), 3),
            Cell::Number(Some(b.friction_high), 3),
            Cell::Number(Some(b.marked_approach_length_m), 1),
            Cell::Number(Some(b.marked_start_height_above_lip_m), 2),
        ]);
    }
    let none = if s.frictions_without_start.is_empty() {
        String::new()
    } else {
        let mu: Vec<String> = s.frictions_without_start.iter().map(|f| format!("{f:.3}")).collect();
        format!(" (none for μ {}: see the warning)", mu.join(", "))
    };
    println!(
        "{}",
        if s.single_start {
            "One start serves every friction:".to_string()
        } else if s.bands.len() == 1 {
            format!("One marked start serves the frictions that have one{none}:")
        } else {
            format!("No single start serves every friction: {} marked starts{none}", s.bands.len())
        }
    );
    print!("{}", t.render());
}

fn summary(env: &Envelope, secs: f64) -> KeyValues {
    let mut kv = KeyValues::new();
    kv.text("cases", env.cases.to_string())
        .text("pass every criterion", format!("{} ({:.1} %)", env.passed, 100.0 * env.pass_fraction));
    let r = &env.ranges;
    let range = |kv: &mut KeyValues, name: &str, r: Option<parkjump::envelope::Range>, unit: &str| {
        if let Some(r) = r {
            // Each end converted before it is rounded.
            let (d, lo) = (crate::units::current(), crate::units::current().quantity(r.min, unit).0);
            kv.text(name, format!("{} to {}", crate::units::fixed(lo, 2), d.format(r.max, 2, unit)));
        }
    };
    range(&mut kv, "takeoff speeds", r.takeoff_speed_m_s, "m/s");
    range(&mut kv, "transition peak v²/R", r.transition_g, "g");
    range(&mut kv, "jump distance (landing x from the lip)", r.landing_x_m, "m");
    range(&mut kv, "straight line, lip to landing", r.lip_to_landing_m, "m");
    range(&mut kv, "EFH", r.efh_m, "m");
    range(&mut kv, "sideways landing offset", r.lateral_offset_m, "m");
    range(&mut kv, "flight time", r.flight_time_s, "s");
    range(&mut kv, "leaves the snow, x from the lip", r.leave_x_from_lip_m, "m");
    kv.text("leave the snow before the lip", format!("{} cases", env.left_snow_before_lip_cases));
    kv.num("computed in", secs * 1e3, 1, "ms");
    kv
}

fn criteria_table(env: &Envelope) -> Table {
    let mut t = Table::new(&["criterion", "pass %", "worst", "limit", "margin", "worst case"]);
    for c in &env.criteria {
        let w = c.worst.as_ref();
        let num = |v: Option<f64>| v.map_or("-".into(), |v| crate::units::current().format(v, 3, c.unit));
        t.row(vec![
            c.name.name().into(),
            format!("{:.1}", 100.0 * c.pass_fraction),
            num(w.and_then(|w| w.value)),
            num(w.and_then(|w| w.limit)),
            num(w.and_then(|w| w.margin)),
            w.map_or(String::new(), |w| match &w.failure {
                Some(f) => format!("{} ({f})", describe(&w.parameters)),
                None => describe(&w.parameters),
            }),
        ]);
    }
    t
}

/// The worst measured case of every criterion with cases that could not be
/// measured (its worst case in [`criteria_table`] is then one of those),
/// with how many and the commonest reason; `None` when every case was
/// measured for every criterion.
fn measured_table(env: &Envelope) -> Option<Table> {
    let mut t = Table::new(&["criterion", "worst measured", "limit", "margin", "not measured", "worst measured case"]);
    let mut any = false;
    for c in env.criteria.iter().filter(|c| c.unmeasured_cases > 0) {
        any = true;
        let w = c.worst_measured.as_ref();
        let num = |v: Option<f64>| v.map_or("-".into(), |v| crate::units::current().format(v, 3, c.unit));
        let why = c.commonest_unmeasured.map_or(c.unmeasured_cases.to_string(), |u| {
            if u.cases == c.unmeasured_cases {
                u.reason.cases_phrase(u.cases)
            } else {
                format!("{}, of which {}", c.unmeasured_cases, u.reason.cases_phrase(u.cases))
            }
        });
        t.row(vec![
            c.name.name().into(),
            num(w.and_then(|w| w.value)),
            num(w.and_then(|w| w.limit)),
            num(w.and_then(|w| w.margin)),
            why,
            w.map_or("no case measured".into(), |w| describe(&w.parameters)),
        ]);
    }
    any.then_some(t)
}

/// Most worst-EFH lines a map's first chart draws (one per y value, evenly
/// spaced from the lowest to the highest when there are more).
const MAX_MAP_LINES: usize = 12;

/// Each map, three charts: the worst EFH against the x parameter, one line
/// per y value (a sequential colour scale, low to high); the (x, y) plane
/// as a heat map of the worst EFH, with the contour where it reaches the
/// criterion; and the plane as the share of each cell's cases that pass
/// every criterion, written in each cell, so that a cell whose worst case
/// fails but most riders pass reads differently from one where none does.
/// Axis and legend words are the parameters' own ([`Parameter::label`]),
/// in SI; `--units ft` converts them with the figure.
fn map_figure(env: &Envelope, title: &str) -> Figure {
    let mut charts = Vec::new();
    for m in &env.maps {
        charts.push(map_lines(m));
        charts.push(map_efh_plane(m));
        charts.push(map_share_plane(m, env.cases));
    }
    let subtitle =
        format!("{title}; {} cases, {:.1} % pass every criterion", thousands(env.cases), 100.0 * env.pass_fraction);
    Figure::new("Envelope maps: the worst EFH and the share of cases that pass", subtitle, charts)
}

/// `12345` as `12 345`.
fn thousands(n: usize) -> String {
    let s = n.to_string();
    let mut out = String::new();
    for (i, ch) in s.chars().enumerate() {
        if i > 0 && (s.len() - i).is_multiple_of(3) {
            out.push('\u{2009}');
        }
        out.push(ch);
    }
    out
}

/// The rows a map's line chart draws: all of `n` up to [`MAX_MAP_LINES`],
/// else that many evenly spaced, the first and last always among them.
fn line_rows(n: usize) -> Vec<usize> {
    if n <= MAX_MAP_LINES {
        return (0..n).collect();
    }
    let k = MAX_MAP_LINES - 1;
    (0..=k).map(|j| (j * (n - 1) + k / 2) / k).collect()
}

/// The worst EFH against x, one line per y value, dark to light from low to high.
fn map_lines(m: &Map) -> Chart {
    let (y_name, ..) = m.y.quantity();
    let (x_name, ..) = m.x.quantity();
    let mut lines = Chart::new(
        format!("Worst EFH against {x_name}, one line per {y_name}"),
        m.x.label(),
        "worst EFH (m)",
    )
    .hline(m.criterion_m, format!("{} criterion", limit_text(m.criterion_m, EFH_DECIMALS)), Color::CRITERION);
    let rows = line_rows(m.y_values.len());
    for (j, &iy) in rows.iter().enumerate() {
        let pts: Vec<(f64, f64)> =
            m.x_values.iter().zip(&m.worst_efh_m[iy]).filter_map(|(x, e)| e.map(|e| (*x, e))).collect();
        let color = Color::sequential(j, rows.len());
        lines = lines.with(Series::new(
            m.y.value_text(m.y_values[iy]),
            pts,
            Style::Line { color, width: 2.0, dash: Dash::Solid },
        ));
    }
    lines
}

/// The (x, y) plane as a heat map of the worst EFH (within / over the
/// criterion by the text's rule), the criterion contour, and a dot where
/// the EFH is within it but another criterion fails (in the cell's upper
/// right, clear of its label).
fn map_efh_plane(m: &Map) -> Chart {
    let (dx, dy) = (corner_offsets(&m.x_values), corner_offsets(&m.y_values));
    let other_fails: Vec<(f64, f64)> = m
        .y_values
        .iter()
        .enumerate()
        .flat_map(|(iy, y)| m.x_values.iter().enumerate().map(move |(ix, x)| (ix, iy, *x, *y)))
        .filter(|&(ix, iy, ..)| {
            m.pass_fraction[iy][ix] < 1.0 && m.worst_efh_m[iy][ix].is_some_and(|e| e <= m.criterion_m)
        })
        .map(|(ix, iy, x, y)| (x + dx[ix], y + dy[iy]))
        .collect();
    let max_efh = m.worst_efh_m.iter().flatten().flatten().copied().fold(m.criterion_m, f64::max);
    let cells = Cells {
        xs: m.x_values.clone(),
        ys: m.y_values.clone(),
        values: m.worst_efh_m.clone(),
        scale: ColorScale::criterion(0.0, m.criterion_m, max_efh),
        label: "worst EFH (m)".into(),
        missing_label: "no case landed".into(),
        // In the unit of the colour bar: `--units ft` converts them with it.
        centre_ticks: true,
        labels: m
            .worst_efh_m
            .iter()
            .map(|r| r.iter().map(|e| e.map_or("-".into(), |e| format!("{e:.EFH_DECIMALS$}"))).collect())
            .collect(),
    };
    let contour = cells.contour(m.criterion_m);
    let mut plane = Chart::new("Worst EFH of each cell (its worst case)", m.x.label(), m.y.label()).with_cells(cells);
    if !contour.is_empty() {
        plane = plane.with(contour_halo(&contour)).with(criterion_contour(m, contour));
    }
    if !other_fails.is_empty() {
        plane = plane.with(Series::new(
            "EFH within the criterion, another criterion fails",
            other_fails,
            Style::Markers { color: Color::BLACK, radius: 2.5 },
        ));
    }
    plane
}

/// For each cell centre, two thirds of the way to the cell's upper edge (the
/// cells' edges lie halfway between centres, ±0.5 around a single one).
fn corner_offsets(centres: &[f64]) -> Vec<f64> {
    (0..centres.len())
        .map(|i| {
            let up = centres.get(i + 1).map(|n| (n - centres[i]) / 2.0);
            let down = i.checked_sub(1).map(|p| (centres[i] - centres[p]) / 2.0);
            up.or(down).unwrap_or(0.5) * 0.65
        })
        .collect()
}

/// A white line under the criterion contour, so that it shows on dark cells too.
fn contour_halo(contour: &[(f64, f64)]) -> Series {
    Series::new("", contour.to_vec(), Style::Line { color: Color::WHITE, width: 4.5, dash: Dash::Solid })
}

fn criterion_contour(m: &Map, contour: Vec<(f64, f64)>) -> Series {
    Series::new(
        format!("worst EFH = {} (criterion)", limit_text(m.criterion_m, EFH_DECIMALS)),
        contour,
        Style::Line { color: Color::CRITERION, width: 2.0, dash: Dash::Dashed },
    )
}

/// A share of cases as a cell label: "0 %" only when none passes and
/// "100 %" only when all do (a rounded 99.6 % reads "99 %").
fn share_text(fraction: f64) -> String {
    let p = 100.0 * fraction;
    let p = if fraction <= 0.0 {
        0.0
    } else if fraction >= 1.0 {
        100.0
    } else {
        p.round().clamp(1.0, 99.0)
    };
    format!("{p:.0} %")
}

/// The (x, y) plane as the share of each cell's cases that pass every
/// criterion, written in each cell, with the EFH criterion's contour.
fn map_share_plane(m: &Map, cases: usize) -> Chart {
    let cells_n = m.x_values.len() * m.y_values.len();
    let per_cell = if cells_n > 0 && cases.is_multiple_of(cells_n) {
        format!(" {}", thousands(cases / cells_n))
    } else {
        String::new()
    };
    let values: Vec<Vec<Option<f64>>> =
        m.pass_fraction.iter().map(|r| r.iter().map(|f| Some(100.0 * f)).collect()).collect();
    let labels = m.pass_fraction.iter().map(|r| r.iter().map(|&f| share_text(f)).collect()).collect();
    let cells = Cells {
        xs: m.x_values.clone(),
        ys: m.y_values.clone(),
        values,
        scale: ColorScale::share(),
        label: "cases passing every criterion (%)".into(),
        missing_label: String::new(),
        labels,
        centre_ticks: true,
    };
    let mut worst = Cells { values: m.worst_efh_m.clone(), labels: Vec::new(), ..cells.clone() };
    worst.scale = ColorScale::criterion(0.0, m.criterion_m, m.criterion_m);
    let contour = worst.contour(m.criterion_m);
    let mut plane =
        Chart::new(format!("Share of each cell's{per_cell} cases that pass every criterion"), m.x.label(), m.y.label())
            .with_cells(cells);
    if !contour.is_empty() {
        plane = plane.with(contour_halo(&contour)).with(criterion_contour(m, contour));
    }
    plane
}

/// `design --for-envelope`: the cheapest design whose own envelope passes.
pub fn run_for_envelope(
    spec: &JumpSpec,
    space_args: &SpaceArgs,
    options: SearchOptions,
    rider: &RiderArgs,
    json: bool,
    chosen_design: impl FnOnce(&JumpSpec, &parkjump::design::jump::JumpDesign, &mut Run) -> anyhow::Result<Value>,
    run: &mut Run,
) -> anyhow::Result<()> {
    if space_args.approach_lengths_m.is_some() {
        bail!("--approach-lengths-m: a design search starts every rider at the top of each candidate's approach");
    }
    if let Some(b) = options.snow_budget_m3 {
        if !(b.is_finite() && b > 0.0) {
            bail!("--snow-budget-m3: {b} must be a number > 0");
        }
    }
    let space = space_args.space(rider)?;
    let criteria = space_args.criteria()?;
    check_design_count(spec, &space, &options)?;
    let total = parkjump::envelope::candidate_count(spec, &space, &options).map_err(flag_error)?;
    let p = Progress::new(total, "designs", space_args.quiet, json);
    let t0 = Instant::now();
    let s = design_for_envelope_with_progress(spec, &space, &criteria, &options, &|n| p.tick(n));
    p.finish();
    let s = s.map_err(flag_error)?;
    let secs = t0.elapsed().as_secs_f64();
    let chosen = match (&s.outcome, &s.chosen) {
        (SearchOutcome::Chosen, Some(c)) => c,
        (SearchOutcome::NothingPasses(b), _) => bail!("{}{}", b.message, relax_hint(b)),
        (SearchOutcome::Chosen, None) => bail!("the design search chose nothing"),
    };
    for e in &s.at_search_edges {
        match search_flag(e.variable) {
            Some(flag) => run.warn(format!("{e} (widen it with {flag})")),
            None => run.warn(e.to_string()),
        }
    }
    // The chosen design's own outputs (its build sheet) and its design keys.
    let mut v = chosen_design(&chosen.spec, &chosen.design, run)?;
    // `envelope` + these: the chosen design's own envelope over the space searched.
    if let Some(design) = v["rebuild"].as_array() {
        let space_words = space_args_of(&space, &criteria);
        let name = |w: &str| w.split('=').next().unwrap_or(w).to_string();
        let given: Vec<String> = space_words.iter().map(|w| name(w)).collect();
        // The design's `--radial-limit-g` (its transition's sizing) is the criteria's.
        let mut words: Vec<Value> =
            design.iter().filter(|w| w.as_str().is_none_or(|w| !given.contains(&name(w)))).cloned().collect();
        words.extend(space_words.into_iter().map(Value::from));
        v["rebuild_envelope"] = Value::from(words);
    }
    if json {
        v["envelope"] = envelope_json(&chosen.envelope, &space)?;
        v["alternatives"] = serde_json::to_value(&s.alternatives)?;
        v["search"] = json!({
            "tried": s.tried,
            "built": s.built,
            // The radii searched; null: the spec's own transition (`transition`) in every candidate.
            "radii_m": (!options.radii_m.is_empty()).then_some(&options.radii_m),
            // The takeoff lengths searched; null: each candidate's sized to its straight time.
            "takeoff_lengths_m": (!options.takeoff_lengths_m.is_empty()).then_some(&options.takeoff_lengths_m),
            "transition": if options.radii_m.is_empty() { json!(spec.transition) } else { Value::Null },
            "snow_budget_m3": options.snow_budget_m3,
            "computed_in_s": secs,
            "margins": chosen.margins,
            "at_search_edges": s.at_search_edges,
        });
        run.print_json(v);
        return Ok(());
    }
    let d = &chosen.design;
    let mut kv = KeyValues::new();
    kv.text("designs tried", format!("{} ({} could be built)", s.tried, s.built))
        .num("takeoff angle", d.takeoff_angle_rad.to_degrees(), 1, "°")
        .num("design EFH", d.efh_m, 2, "m")
        .num("design pop", chosen.design_pop_m_s, 2, "m/s")
        .num("transition radius", d.transition_radius_m, 1, "m")
        .num("takeoff length", d.takeoff_length_m, 2, "m")
        .num("approach length", d.approach_length_m, 1, "m")
        .num("design speed", d.design_speed_m_s, 2, "m/s")
        .num("jump length", d.jump_length_m, 2, "m")
        .num("snow volume", d.snow_volume_m3, 0, "m³")
        .num("computed in", secs, 2, "s");
    println!("Cheapest constant-EFH design that passes every case of the envelope\n{}", kv.render());
    println!("Its envelope ({} cases, {:.1} % pass)", chosen.envelope.cases, 100.0 * chosen.envelope.pass_fraction);
    print!("{}", criteria_table(&chosen.envelope).render());
    println!("\nRunners-up (passing designs not beaten on snow, jump length and worst EFH together)");
    let mut t = Table::new(&[
        "takeoff (°)",
        "EFH (m)",
        "pop (m/s)",
        "R (m)",
        "ramp (m)",
        "approach (m)",
        "snow (m³)",
        "jump (m)",
        "worst EFH (m)",
    ]);
    // Numbers in SI, converted with their column before they are rounded.
    for c in &s.alternatives {
        t.row_cells(vec![
            Cell::Number(Some(c.takeoff_angle_rad.to_degrees()), 1),
            Cell::Number(Some(c.efh_m), 2),
            Cell::Number(Some(c.design_pop_m_s), 2),
            Cell::Number(Some(c.transition_radius_m), 1),
            Cell::Number(Some(c.takeoff_length_m), 2),
            Cell::Number(Some(c.approach_length_m), 1),
            Cell::Number(Some(c.snow_volume_m3), 0),
            Cell::Number(Some(c.jump_length_m), 2),
            Cell::Number(c.worst_efh_m, EFH_DECIMALS),
        ]);
    }
    print!("{}", t.render());
    let line = |key: &str| {
        let words: Vec<String> =
            v[key].as_array().into_iter().flatten().filter_map(Value::as_str).map(crate::output::shell_word).collect();
        words.join(" ")
    };
    println!(
        "\nThe chosen design (sized for the space's fastest rider), for `design` or `report design`:\nparkjump {}\n\
         Its envelope over the space searched:\nparkjump envelope {}",
        line("rebuild"),
        line("rebuild_envelope")
    );
    Ok(())
}

/// The range flags (`--frictions=LO:HI:N`, …) and criteria flags that give
/// `space` and `criteria` again: with the design's own flags (whose single
/// rider values would otherwise pin the ranges), its envelope over the
/// space a search verified it on.
fn space_args_of(space: &Space, criteria: &Criteria) -> Vec<String> {
    let c = &space.conditions;
    let axes = [
        c.friction,
        c.cda_m2,
        c.air_density_kg_m3,
        c.wind_x_m_s,
        c.lift_drag_ratio,
        c.mass_kg,
        space.rider_height_m,
        space.pop_m_s,
        space.lateral_speed_m_s,
    ];
    let mut out: Vec<String> = SPACE_FLAGS
        .iter()
        .zip(axes)
        .map(|(flag, a)| {
            if a.count == 1 {
                format!("--{flag}={}", a.lo)
            } else {
                format!("--{flag}={}:{}:{}", a.lo, a.hi, a.count)
            }
        })
        .collect();
    out.push(format!("--criterion-m={}", criteria.efh_max_m));
    out.push(format!("--radial-limit-g={}", criteria.transition_radial_max_g));
    out.push(format!("--straight-takeoff-s={}", criteria.straight_takeoff_min_s));
    out
}

/// The flag and value that relax a binding criterion's limit enough for
/// [`parkjump::envelope::Binding::relaxed`]'s design to pass, rounded
/// outwards to the thousandth (up for a largest value, down for a least).
fn relax_hint(b: &parkjump::envelope::Binding) -> String {
    let Some(r) = &b.relaxed else { return String::new() };
    let (flag, at_least) = match b.name.as_str() {
        "efh" => ("--criterion-m", false),
        "transition_g" => ("--radial-limit-g", false),
        "straight_takeoff" => ("--straight-takeoff-s", true),
        _ => return String::new(),
    };
    let v = if at_least { (r.limit * 1e3).floor() / 1e3 } else { (r.limit * 1e3).ceil() / 1e3 };
    format!(" ({flag} {v})")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A map over `nx` approach lengths (30 m up) and `ny` frictions, its
    /// worst EFH rising with the length and the first cell within the criterion.
    fn map(nx: usize, ny: usize) -> Map {
        let x_values: Vec<f64> = (0..nx).map(|i| 30.0 + 10.0 * i as f64).collect();
        let y_values: Vec<f64> = (0..ny).map(|j| 0.04 + 0.01 * j as f64).collect();
        let worst_efh_m =
            (0..ny).map(|j| (0..nx).map(|i| Some(1.0 + 0.5 * i as f64 + 0.01 * j as f64)).collect()).collect();
        let pass_fraction =
            (0..ny).map(|j| (0..nx).map(|i| if i == 0 { 1.0 } else { 1.0 / (1 + i + j) as f64 }).collect()).collect();
        Map {
            x: Parameter::ApproachLengthM,
            y: Parameter::Friction,
            x_values,
            y_values,
            worst_efh_m,
            pass_fraction,
            criterion_m: 1.5,
        }
    }

    fn texts(svg: &str) -> Vec<String> {
        let doc = roxmltree::Document::parse(svg).expect("valid SVG");
        doc.descendants().filter(|n| n.has_tag_name("text")).map(|n| n.text().unwrap_or("").to_string()).collect()
    }

    #[test]
    fn map_axes_read_as_words_with_units_and_follow_units_ft() {
        let m = map(4, 3);
        for chart in [map_lines(&m), map_efh_plane(&m), map_share_plane(&m, 120)] {
            let t = texts(&chart.to_svg(800.0, 320.0));
            assert!(t.iter().any(|s| s == "approach length (m)"), "{t:?}");
            assert!(!t.iter().any(|s| s.contains("approach_length_m") || s == "friction"), "{t:?}");
        }
        let lines = texts(&map_lines(&m).to_svg(800.0, 320.0));
        assert!(lines.iter().any(|s| s == "friction μ = 0.040"), "{lines:?}");
        // --units ft: the length axis, its values and the EFH labels in feet.
        let ft = crate::units::Display { ft: true };
        let f = crate::units::figure_in(ft, Figure::new("t", "s", vec![map_lines(&m), map_efh_plane(&m)]));
        let t = texts(&f.to_svg());
        assert!(t.iter().any(|s| s == "approach length (ft)") && t.iter().any(|s| s == "worst EFH (ft)"), "{t:?}");
        assert!(t.iter().any(|s| s == "98") && t.iter().any(|s| s == "3.28"), "30 m and a 1 m EFH in feet: {t:?}");
        // The 1.5 m criterion to the cells' two decimals: 4.92 ft, not 4.9 ft.
        assert!(t.iter().any(|s| s == "4.92 ft criterion") && t.iter().any(|s| s == "worst EFH = 4.92 ft (criterion)"));
    }

    #[test]
    fn the_map_table_is_in_the_display_units_headed_by_labels() {
        let mut m = map(2, 2);
        m.x = Parameter::PopMS;
        m.x_values = vec![-1.0, 1.2];
        m.worst_efh_m[0][0] = Some(1.5049);
        let t = map_table(&m);
        assert!(t.contains("Worst EFH (m) over pop (m/s) (columns) and friction μ (rows)"), "{t}");
        assert!(t.contains("friction μ \\ pop (m/s)") && t.contains("1.200") && t.contains("1.50*"), "{t}");
        let _ft = crate::units::scoped(crate::units::Display { ft: true });
        let t = map_table(&m);
        assert!(t.contains("Worst EFH (ft) over pop (mph) (columns) and friction μ (rows)"), "{t}");
        // Converted before rounding: 1.5049 m is 4.94 ft (not 4.92 from "1.50"), 1.2 m/s 2.684 mph.
        assert!(t.contains("friction μ \\ pop (mph)") && t.contains("2.684") && t.contains("4.94*"), "{t}");
        assert!(t.contains("0.040") && !t.contains("pop_m_s"), "{t}");
    }

    #[test]
    fn twelve_lines_have_twelve_colours_in_order() {
        let m = map(3, 12);
        let svg = map_lines(&m).to_svg(800.0, 320.0);
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let colours: Vec<&str> = doc
            .descendants()
            .filter(|n| n.attribute("class") == Some("series-line"))
            .filter_map(|n| n.attribute("stroke"))
            .collect();
        assert_eq!(colours.len(), 12);
        let mut distinct = colours.clone();
        distinct.sort_unstable();
        distinct.dedup();
        assert_eq!(distinct.len(), 12, "{colours:?}");
        // The legend lists them low to high.
        let t = texts(&svg);
        let at = |s: &str| t.iter().position(|x| x == s).unwrap_or_else(|| panic!("{s} missing: {t:?}"));
        assert!(
            at("friction μ = 0.040") < at("friction μ = 0.100") && at("friction μ = 0.100") < at("friction μ = 0.150")
        );
        // More rows than lines: evenly spaced, both ends drawn.
        let rows = line_rows(40);
        assert_eq!((rows.len(), rows[0], rows[rows.len() - 1]), (MAX_MAP_LINES, 0, 39));
        assert!(rows.windows(2).all(|w| w[1] > w[0]));
    }

    #[test]
    fn the_share_panel_writes_each_cells_passing_share() {
        let m = map(4, 3);
        let t = texts(&map_share_plane(&m, 120).to_svg(800.0, 320.0));
        assert!(t.iter().any(|s| s == "Share of each cell's 10 cases that pass every criterion"), "{t:?}");
        assert!(t.iter().any(|s| s == "cases passing every criterion (%)"));
        // Cell (1, 0) passes 1/2, (3, 2) 1/6; the first column passes whole.
        for want in ["50 %", "17 %", "100 %"] {
            assert!(t.iter().any(|s| s == want), "{want} missing: {t:?}");
        }
        assert_eq!(t.iter().filter(|s| s.ends_with(" %")).count(), 12);
        assert_eq!(
            (share_text(0.996), share_text(0.004), share_text(0.0)),
            ("99 %".into(), "1 %".into(), "0 %".into())
        );
        // The worst-EFH panel keeps its criterion contour and writes the EFH.
        let efh = map_efh_plane(&m).to_svg(800.0, 320.0);
        assert!(
            texts(&efh).iter().any(|s| s == "worst EFH = 1.50 m (criterion)")
                && texts(&efh).iter().any(|s| s == "2.50")
        );
    }
}
