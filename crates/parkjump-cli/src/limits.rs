//! Every numeric flag's range, from the library's one table
//! ([`parkjump::ranges`]), applied to the parser: a value outside it (or NaN,
//! or ±∞) is refused by clap with the flag as typed, the value and the range,
//! exit code 2; `--help` shows the range after each flag's text.
//!
//! [`range_for`] maps a flag (by its id, the snake_case field name) to its
//! range, per command where the same name means a different quantity. A test
//! below checks that every value-taking flag is either in this table or
//! listed as not a plain number (paths, lists parsed by the command).

use clap::{builder::ValueParser, Arg, Command};
use parkjump::ranges::{self as r, Range};

/// The compare command's tabletop needs a lip and a deck (its library check is `> 0`).
const TABLETOP_LIP_M: Range = Range { min: 0.1, ..r::LIP_HEIGHT_M };
const TABLETOP_DECK_M: Range = Range { min: 0.1, ..r::DECK_M };
/// The longest approach of the tabletop approach study: its grid starts at 10 m.
const APPROACH_STUDY_MAX_M: Range = Range { min: 10.0, ..r::LENGTH_M };
/// Height of the approach start above the lip.
pub const START_HEIGHT_M: Range = Range {
    quantity: "start height above the lip",
    min: 0.1,
    max: 500.0,
    unit: "m",
    reason: "From a roll-in to the top of the highest park run.",
};

/// The range of flag `id` of `command` ("" for the global rider flags).
pub fn range_for(command: &str, id: &str) -> Option<Range> {
    Some(match (command, id) {
        (_, "mass_kg") => r::MASS_KG,
        (_, "cda_m2" | "cda_range_m2") => r::CDA_M2,
        (_, "air_density_kg_m3" | "air_density") => r::AIR_DENSITY_KG_M3,
        (_, "altitude_m") => r::ALTITUDE_M,
        (_, "temperature_c") => r::TEMPERATURE_C,
        (_, "friction" | "friction_range") => r::FRICTION,
        (_, "lift_drag_ratio") => r::LIFT_DRAG_RATIO,
        (_, "wind_m_s") => r::WIND_M_S,
        (_, "smoothing_m") => r::SMOOTHING_M,
        (_, "survey_sigma_m") => r::SURVEY_SIGMA_M,
        (_, "azimuth_deg") => r::AZIMUTH_DEG,
        (_, "slope_deg" | "approach_deg") => r::SLOPE_DEG,
        (_, "takeoff_deg") => r::TAKEOFF_DEG,
        (_, "landing_deg") => r::LANDING_DEG,
        (_, "buildable_deg") => r::BUILDABLE_DEG,
        (_, "speed_m_s" | "takeoff_speed_m_s" | "design_speed_m_s") => r::SPEED_M_S,
        (_, "start_speed_m_s") => r::START_SPEED_M_S,
        (_, "max_takeoff_speed_m_s") => r::MAX_TAKEOFF_SPEED_M_S,
        (_, "pop_m_s" | "design_pop_m_s" | "pop_range_m_s") => r::POP_M_S,
        (_, "lateral_m_s") => r::LATERAL_M_S,
        (_, "efh_m" | "criterion_m") => r::EFH_M,
        ("compare", "lip_height_m") => TABLETOP_LIP_M,
        ("compare", "deck_m") => TABLETOP_DECK_M,
        (_, "lip_height_m") => r::LIP_HEIGHT_M,
        (_, "deck_m") => r::DECK_M,
        ("tabletop", "approach_max_m") => APPROACH_STUDY_MAX_M,
        (_, "length_m" | "approach_length_m" | "landing_length_m" | "fit_length_m") => r::LENGTH_M,
        (_, "takeoff_length_m" | "straight_length_m") => r::TAKEOFF_LENGTH_M,
        (_, "radius_m") => r::RADIUS_M,
        (_, "transition_max_g" | "bucket_max_g") => r::ACCEL_G,
        (_, "radial_limit_g") => r::RADIAL_G,
        (_, "takeoff_width_m") => r::WIDTH_M,
        (_, "max_snow_depth_m") => r::SNOW_DEPTH_M,
        (_, "space_x_m" | "jump_distance_m" | "end_x_m" | "forward_to_x_m") => r::DISTANCE_M,
        (_, "end_y_m") => r::HEIGHT_M,
        (_, "start_height_m") => START_HEIGHT_M,
        (_, "spacing_m" | "sample_m") => r::SPACING_M,
        (_, "max_flight_time_s") => r::FLIGHT_TIME_S,
        (_, "warn_deg" | "danger_deg") => r::BACKWARD_ANGLE_DEG,
        (_, "takeoff_x_m" | "takeoff_y_m") => r::COORDINATE_M,
        (_, "landing_width_m") => crate::cmd::envelope::LANDING_WIDTH_M,
        (_, "straight_takeoff_s") => crate::cmd::envelope::STRAIGHT_TAKEOFF_S,
        (_, "snow_budget_m3") => crate::cmd::envelope::SNOW_BUDGET_M3,
        _ => return None,
    })
}

/// Flags that take a value but are not one plain number in a fixed range:
/// paths, words, lists the command parses and checks itself (each element
/// against its quantity's range), counts, and values in a chosen unit.
#[cfg_attr(not(test), allow(dead_code))]
pub const NOT_A_RANGED_NUMBER: &[&str] = &[
    "profile",
    "landing_profile",
    "terrain",
    "spec",
    "csv",
    "build_sheet",
    "stake",
    "svg",
    "file",
    "out",
    "units",
    "file_units",
    "format",
    "sweep",
    "values",
    "efh_table",
    "speeds_m_s",
    "pops_m_s",
    "frictions",
    "cdas_m2",
    "air_densities_kg_m3",
    "winds_m_s",
    "lift_drag_ratios",
    "masses_kg",
    "friction_count",
    "rider_heights_m",
    "lateral_speeds_m_s",
    "approach_lengths_m",
    "search_takeoff_deg",
    "search_efh_m",
    "search_radii_m",
    "search_approach_fractions",
    "search_takeoff_lengths_m",
    "map",
    "station_step",
    "lip_row",
    "host",
    "port",
];

/// A parser of one number in `range`, with a message naming the range.
fn parser(range: Range) -> ValueParser {
    ValueParser::new(move |s: &str| -> Result<f64, String> {
        let v: f64 = s.trim().parse().map_err(|_| format!("not a number; give {}", range.describe()))?;
        if !v.is_finite() {
            return Err(format!("not a finite number; give {}", range.describe()));
        }
        if range.contains(v) {
            Ok(v)
        } else {
            Err(format!("the {} must be {}", range.quantity, range.describe()))
        }
    })
}

/// The flags (by id) and positionals that name a file the command reads.
pub const INPUT_FILES: &[&str] = &["file", "profile", "terrain", "spec", "landing_profile"];

/// The flags (by id) that name a file the command writes: their values are
/// never taken for a hyphen-led number.
const OUTPUT_FILES: &[&str] = &["csv", "svg", "build_sheet", "out"];

fn with_range(a: Arg, command: &str) -> Arg {
    // A value such as `-inf`, `-1:0.5,3:0.5` or `-2.6,1.2` belongs to its flag
    // (which then names it in its own error), not to clap as an unknown
    // short flag (issue 8.1).
    let id = a.get_id().as_str();
    let a = if !a.is_positional()
        && a.get_action().takes_values()
        && !OUTPUT_FILES.contains(&id)
        && !INPUT_FILES.contains(&id)
    {
        a.allow_hyphen_values(true)
    } else {
        a
    };
    if INPUT_FILES.contains(&a.get_id().as_str()) {
        let help = a.get_help().map(|h| h.to_string()).unwrap_or_default();
        return a.help(format!(
            "{help} [at most {} MB; FIFOs, devices and other special files are refused]",
            parkjump_io::MAX_INPUT_BYTES / 1_000_000
        ));
    }
    let Some(range) = range_for(command, a.get_id().as_str()) else { return a };
    let help = a.get_help().map(|h| h.to_string()).unwrap_or_default();
    a.value_parser(parser(range)).help(format!("{help} [range: {}]", range.bounds()))
}

/// `cli` with every ranged flag's parser and help set from [`range_for`].
pub fn apply(cli: Command) -> Command {
    let names: Vec<String> = cli.get_subcommands().map(|c| c.get_name().to_string()).collect();
    let mut cli = cli.mut_args(|a| with_range(a, ""));
    for name in names {
        let n = name.clone();
        cli = cli.mut_subcommand(&name, move |sc| apply_nested(sc, &n));
    }
    cli
}

/// A subcommand's flags, and those of its own subcommands (`envelope
/// tabletop`), ranged as flags of the top-level command `command`.
fn apply_nested(sc: Command, command: &str) -> Command {
    let names: Vec<String> = sc.get_subcommands().map(|c| c.get_name().to_string()).collect();
    // `--friction -0.1` must reach the flag's own range message, not clap's
    // "unexpected argument '-0'" (issue 8.1): clap does not pass this setting
    // from the top-level command on to its subcommands.
    let mut sc = sc.allow_negative_numbers(true).mut_args(|a| with_range(a, command));
    for name in names {
        sc = sc.mut_subcommand(&name, |s| apply_nested(s, command));
    }
    sc
}

/// A parser of one finite number, for a flag whose range depends on another
/// (`--values`, by `--sweep`) or on the unit (`--station-step`), which the
/// command checks: clap names the flag and the value as typed (`1e999`, not
/// `inf`), and the message gives `limit` ("give ...").
pub fn finite(limit: impl Into<String>) -> ValueParser {
    let limit = limit.into();
    ValueParser::new(move |s: &str| -> Result<f64, String> {
        let v: f64 = s.trim().parse().map_err(|_| format!("not a number; give {limit}"))?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(format!("not a finite number; give {limit}"))
        }
    })
}

/// A number for a message where the text typed is not at hand (a spec
/// file's value): NaN and the infinities as `nan`, `inf` and `-inf`, the
/// spelling a user types (and TOML's), not Rust's `NaN`.
pub fn shown(value: f64) -> String {
    if value.is_nan() {
        "nan".into()
    } else if value.is_infinite() {
        if value > 0.0 { "inf" } else { "-inf" }.into()
    } else {
        r::readable(value)
    }
}

/// Checks a value that does not go through the parser (a spec file's key),
/// naming it as `what` (`key in FILE`); see [`check_typed`] when the text
/// the user typed is at hand.
///
/// # Errors
/// The value is not finite or outside `range`.
pub fn check(what: &str, value: f64, range: Range) -> anyhow::Result<f64> {
    check_typed(what, &shown(value), value, range)
}

/// Checks `value`, read from the text `typed` (an element of a list flag,
/// `--frictions nan:0.1:3`), naming it as `what` and echoing `typed` as the
/// user typed it: `nan`, `1e999`, `2e0`, not `NaN`, `inf`, `2`.
///
/// # Errors
/// The value is not finite or outside `range`.
pub fn check_typed(what: &str, typed: &str, value: f64, range: Range) -> anyhow::Result<f64> {
    if !value.is_finite() {
        anyhow::bail!("{what}: {typed} is not a finite number; give {}", range.describe());
    }
    if !range.contains(value) {
        anyhow::bail!("{what}: {typed} is out of range: the {} must be {}", range.quantity, range.describe());
    }
    Ok(value)
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn every_numeric_flag_has_a_range() {
        let cli = apply(crate::Cli::command());
        let mut checked = 0;
        // Top level, commands, and nested commands (`envelope tabletop`) under their command's name.
        let mut commands: Vec<(&str, &Command)> = vec![("", &cli)];
        for c in cli.get_subcommands() {
            commands.push((c.get_name(), c));
            commands.extend(c.get_subcommands().map(|n| (c.get_name(), n)));
        }
        for (i, (name, c)) in commands.iter().enumerate() {
            let (name, _) = (*name, i);
            for a in c.get_arguments() {
                let id = a.get_id().as_str();
                if !a.get_action().takes_values() || a.is_positional() || NOT_A_RANGED_NUMBER.contains(&id) {
                    continue;
                }
                assert!(range_for(name, id).is_some(), "{name} --{id} takes a value but has no range");
                assert!(a.get_help().unwrap().to_string().contains("[range: "), "{name} --{id}: no range in --help");
                checked += 1;
            }
        }
        assert!(checked > 80, "only {checked} flags checked");
        // Every input file states the size cap (issue 8.4).
        let mut files = 0;
        for (name, c) in &commands {
            for a in c.get_arguments().filter(|a| INPUT_FILES.contains(&a.get_id().as_str())) {
                assert!(
                    a.get_help().unwrap().to_string().contains("at most 200 MB"),
                    "{name} {}: no size cap",
                    a.get_id()
                );
                files += 1;
            }
        }
        assert!(files >= 8, "only {files} input-file arguments found");
    }

    #[test]
    fn a_checked_value_is_named_as_typed() {
        let e = |typed: &str| {
            let v: f64 = typed.parse().unwrap();
            check_typed("--frictions", typed, v, r::FRICTION).unwrap_err().to_string()
        };
        assert_eq!(e("nan"), "--frictions: nan is not a finite number; give between 0 and 1");
        assert!(e("1e999").starts_with("--frictions: 1e999 is not a finite number"), "{}", e("1e999"));
        assert!(e("-inf").starts_with("--frictions: -inf is not"), "{}", e("-inf"));
        assert!(e("2e0").starts_with("--frictions: 2e0 is out of range"), "{}", e("2e0"));
        // Without the text (a spec file's value): the spelling a user types.
        assert_eq!(shown(f64::NAN), "nan");
        assert_eq!(shown(f64::NEG_INFINITY), "-inf");
        assert_eq!(shown(0.5), "0.5");
        let e = check("mass_kg in jump.toml", f64::INFINITY, r::MASS_KG).unwrap_err().to_string();
        assert!(e.starts_with("mass_kg in jump.toml: inf is not a finite number"), "{e}");
    }

    #[test]
    fn refused_values_name_the_flag_the_value_and_the_range() {
        let cli = apply(crate::Cli::command());
        for (args, needle) in [
            (vec!["parkjump", "fly", "--speed-m-s", "10", "--takeoff-deg", "20", "--mass-kg", "nan"], "--mass-kg"),
            (vec!["parkjump", "design", "--bucket-max-g", "0.5"], "--bucket-max-g"),
            (vec!["parkjump", "design", "--cda-range-m2", "0.2,9"], "--cda-range-m2"),
            (
                vec![
                    "parkjump",
                    "efh-surface",
                    "--takeoff-deg",
                    "20",
                    "--efh-m",
                    "1",
                    "--end-x-m",
                    "20",
                    "--end-y-m",
                    "-5",
                    "--buildable-deg",
                    "nan",
                ],
                "--buildable-deg",
            ),
            (vec!["parkjump", "analyze", "x.csv", "--max-takeoff-speed-m-s", "0.0009"], "--max-takeoff-speed-m-s"),
        ] {
            let e = cli.clone().try_get_matches_from(&args).unwrap_err();
            let msg = e.to_string();
            assert!(msg.contains(needle), "{args:?}: {msg}");
            assert!(msg.contains("must be between") || msg.contains("give between"), "{args:?}: {msg}");
            assert_eq!(e.exit_code(), 2);
        }
    }
}

/// The command-line flag that sets a library input, by the field name a
/// [`parkjump::Error::field`] gives (the library speaks of its spec fields;
/// the user typed flags), where the two names differ. A field whose name is
/// a flag's (`deck_m`, `--deck-m`) needs no entry: see [`same_named_flag`].
fn flag_for_field(field: &str) -> Option<&'static str> {
    Some(match field {
        "takeoff_angle_rad" => "--takeoff-deg",
        "landing_transition_max_normal_g" => "--bucket-max-g",
        "space_box.max_x_m" => "--space-x-m",
        "space_box.max_snow_depth_m" => "--max-snow-depth-m",
        "design_speed_override_m_s" => "--design-speed-m-s",
        "start_height_above_lip_m" => "--start-height-m",
        "takeoff_radius_m" => "--radius-m",
        "buildable_pitch_deg" | "buildable_pitch_rad" => "--buildable-deg",
        "landing_pitch_rad" => "--landing-deg",
        "approach_pitch_rad" => "--approach-deg",
        _ => return None,
    })
}

/// The flag spelt like a field (`deck_m` → `--deck-m`): same name, same unit.
fn same_named_flag(field: &str) -> String {
    format!("--{}", field.replace('_', "-"))
}

/// The flags that set the inputs behind a library error that is not about
/// one field (a rider who stops depends on the slope and the snow), in the
/// order to try them; only those the running command takes are named (a
/// design's friction is its `--friction-range`'s lowest, or `--friction`).
fn flags_for_outcome(e: &parkjump::Error) -> &'static [&'static str] {
    use parkjump::Error as E;
    match e {
        E::CannotStart { .. } => {
            &["--friction", "--friction-range", "--slope-deg", "--approach-deg", "--start-speed-m-s"]
        }
        E::RiderStops { .. } | E::StopsBeforeLip { .. } => &[
            "--friction",
            "--friction-range",
            "--slope-deg",
            "--approach-deg",
            "--start-speed-m-s",
            "--approach-length-m",
            "--start-height-m",
            "--length-m",
        ],
        E::FlewPastEnd { .. } => {
            &["--landing-length-m", "--speed-m-s", "--takeoff-speed-m-s", "--speeds-m-s", "--landing-profile"]
        }
        E::NoLanding { .. } => &["--max-flight-time-s"],
        E::NeverAboveSnow { .. } | E::NeverLeavesSnow { .. } => &["--speed-m-s", "--takeoff-speed-m-s", "--pop-m-s"],
        // Only a survey puts snow above the lip (a tabletop's lip is its
        // highest point, whatever --lip-height-m): where the lip sits in it,
        // or the survey itself.
        E::StartsBelowSurface { .. } => &["--takeoff-x-m", "--takeoff-y-m", "--landing-profile", "--profile"],
        // Snow above the takeoff line just past the lip: the takeoff angle,
        // or where the lip sits in the survey.
        E::StrikesRisingSurface { .. } => {
            &["--takeoff-deg", "--takeoff-x-m", "--takeoff-y-m", "--landing-profile", "--profile"]
        }
        E::BoundaryAboveRampLine { .. } => &["--end-y-m", "--end-x-m", "--takeoff-deg"],
        E::TabletopDoesNotFit { .. } => &["--deck-m", "--lip-height-m"],
        E::NoSolution { what: "EFH at the knuckle", .. } => &["--max-takeoff-speed-m-s", "--deck-m"],
        E::LandingNotSteeperThanGround { .. } => &["--efh-m", "--takeoff-deg"],
        _ => &[],
    }
}

/// Whether the running command, `path` from the top (`["envelope",
/// "design"]`), takes the long flag `flag`: one of its own, a global flag of
/// a command above it, or a top-level (rider) flag. A flag of a sibling
/// subcommand (`envelope tabletop --approach-deg` for `envelope design`) is
/// not one the user can give.
fn takes_flag(cli: &Command, path: &[&str], flag: &str) -> bool {
    let Some(long) = flag.strip_prefix("--") else { return false };
    let named = |a: &Arg| a.get_long() == Some(long);
    if cli.get_arguments().any(named) {
        return true;
    }
    let mut c = cli;
    for (depth, name) in path.iter().enumerate() {
        let Some(sc) = c.find_subcommand(name) else { return false };
        let leaf = depth + 1 == path.len();
        if sc.get_arguments().any(|a| named(a) && (leaf || a.is_global_set())) {
            return true;
        }
        c = sc;
    }
    false
}

/// Names the flag behind a library error, so that every refusal reads in
/// the user's own terms: when the error chain holds a [`parkjump::Error`],
/// a field name in its text that is spelt like one of the command's flags
/// (`deck_m`, `warn_deg`) becomes that flag (`--deck-m`), and when the text
/// then names none of the flags that set the inputs behind it (by
/// [`parkjump::Error::field`], or the inputs of an outcome such as a rider
/// who stops), they are added: "(the input to change: --bucket-max-g)".
pub fn name_the_flag(cli: &Command, path: &[&str], e: anyhow::Error) -> anyhow::Error {
    let Some(le) = e.chain().find_map(|c| c.downcast_ref::<parkjump::Error>()) else { return e };
    let takes = |flag: &str| takes_flag(cli, path, flag);
    let own = le.to_string();
    // Field names spelt like a flag of this command become the flag.
    let mut told = String::with_capacity(own.len());
    let mut word = String::new();
    let flush = |word: &mut String, told: &mut String| {
        let flag = same_named_flag(word);
        if word.contains('_') && takes(&flag) {
            told.push_str(&flag);
        } else {
            told.push_str(word);
        }
        word.clear();
    };
    for ch in own.chars() {
        if ch.is_ascii_lowercase() || ch.is_ascii_digit() || ch == '_' {
            word.push(ch);
        } else {
            flush(&mut word, &mut told);
            told.push(ch);
        }
    }
    flush(&mut word, &mut told);
    let text = format!("{e:#}").replace(&own, &told);
    let mut flags: Vec<String> = Vec::new();
    if let Some(field) = le.field() {
        flags.extend(flag_for_field(field).map(String::from));
        flags.push(same_named_flag(field));
    }
    flags.extend(flags_for_outcome(le).iter().map(|f| f.to_string()));
    flags.retain(|f| takes(f));
    flags.dedup();
    if flags.is_empty() || flags.iter().any(|f| text.contains(f.as_str())) {
        return if text == format!("{e:#}") { e } else { anyhow::anyhow!("{text}") };
    }
    let list = flags.join(", ");
    let inputs = if flags.len() == 1 { "input" } else { "inputs" };
    anyhow::anyhow!("{text} (the {inputs} to change: {list})")
}

#[cfg(test)]
mod flag_naming_tests {
    use super::*;

    #[test]
    fn a_library_error_is_told_in_flags() {
        let cli = Command::new("parkjump")
            .subcommand(Command::new("design").arg(Arg::new("bucket_max_g").long("bucket-max-g")));
        let e = anyhow::Error::new(parkjump::Error::BucketCannotJoinTerrain { near_x_from_lip_m: 3.0, radius_m: 20.0 });
        let text = format!("{:#}", name_the_flag(&cli, &["design"], e));
        assert!(text.ends_with("(the input to change: --bucket-max-g)"), "{text}");
        assert!(!text.contains("landing_transition_max_normal_g"), "{text}");
        // A command without that flag is left as it was.
        let e = anyhow::Error::new(parkjump::Error::BucketCannotJoinTerrain { near_x_from_lip_m: 3.0, radius_m: 20.0 });
        assert!(!format!("{:#}", name_the_flag(&cli, &["fly"], e)).contains("--"));
    }

    #[test]
    fn field_names_become_flags_and_outcomes_name_their_inputs() {
        use clap::CommandFactory;
        let cli = apply(crate::Cli::command());
        let e = anyhow::Error::new(parkjump::Error::OutOfRange {
            field: "danger_deg",
            value: 41.0,
            limit: "must not be below warn_deg = 70°".into(),
        });
        let text = format!("{:#}", name_the_flag(&cli, &["inversion"], e));
        assert_eq!(text, "--danger-deg = 41 is out of range: must not be below --warn-deg = 70°");
        // A rider who cannot start: the snow (a global flag) and the slope of this command.
        let e =
            anyhow::Error::new(parkjump::Error::CannotStart { x_m: 0.0, pitch_rad: 0.02, friction_angle_rad: 0.04 })
                .context("approach");
        let text = format!("{:#}", name_the_flag(&cli, &["approach"], e));
        assert!(text.ends_with("(the inputs to change: --friction, --slope-deg, --start-speed-m-s)"), "{text}");
        // A flag the command does not take is not named.
        let e = anyhow::Error::new(parkjump::Error::FlewPastEnd { end_x_m: 69.1, height_above_m: 4.0 });
        let text = format!("{:#}", name_the_flag(&cli, &["fly"], e));
        assert!(text.ends_with("(the inputs to change: --landing-length-m, --speed-m-s, --landing-profile)"), "{text}");
    }

    #[test]
    fn a_flight_starting_inside_a_survey_names_the_lips_position_not_the_tabletop() {
        use clap::CommandFactory;
        let cli = apply(crate::Cli::command());
        let inside = || anyhow::Error::new(parkjump::Error::StartsBelowSurface { x_m: 0.0, depth_m: 0.002 });
        // fly has --lip-height-m (its tabletop), which puts no snow above the lip.
        let text = format!("{:#}", name_the_flag(&cli, &["fly"], inside()));
        assert!(text.ends_with("(the inputs to change: --takeoff-x-m, --takeoff-y-m, --landing-profile)"), "{text}");
        let text = format!("{:#}", name_the_flag(&cli, &["sweep"], inside()));
        assert!(text.ends_with("(the input to change: --landing-profile)"), "{text}");
        for path in [&["fly"][..], &["sweep"], &["tabletop"], &["envelope", "tabletop"], &["analyze"]] {
            let text = format!("{:#}", name_the_flag(&cli, path, inside()));
            assert!(!text.contains("--lip-height-m"), "{path:?}: {text}");
        }
    }

    #[test]
    fn only_the_running_subcommands_flags_are_named() {
        use clap::CommandFactory;
        let cli = apply(crate::Cli::command());
        let stuck =
            || anyhow::Error::new(parkjump::Error::CannotStart { x_m: 0.0, pitch_rad: 0.01, friction_angle_rad: 0.04 });
        // `envelope tabletop` has --approach-deg; `envelope design` has not, and
        // its design's friction is --friction or the lowest of --friction-range.
        let text = format!("{:#}", name_the_flag(&cli, &["envelope", "design"], stuck()));
        assert!(text.ends_with("(the inputs to change: --friction, --friction-range, --slope-deg)"), "{text}");
        let text = format!("{:#}", name_the_flag(&cli, &["envelope", "tabletop"], stuck()));
        assert!(text.ends_with("(the inputs to change: --friction, --approach-deg)"), "{text}");
        let text = format!("{:#}", name_the_flag(&cli, &["design"], stuck()));
        assert!(text.ends_with("(the inputs to change: --friction, --friction-range, --slope-deg)"), "{text}");
        // A global flag of a command above the running one counts; a flag of no command on the path does not.
        assert!(takes_flag(&cli, &["envelope", "profile"], "--lip-row"));
        assert!(!takes_flag(&cli, &["envelope", "profile"], "--approach-deg"));
        assert!(!takes_flag(&cli, &["envelope"], "--approach-deg"));
    }
}
