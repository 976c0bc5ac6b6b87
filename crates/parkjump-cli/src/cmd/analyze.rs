//! `parkjump analyze FILE`: the EFH of every landing on a surveyed jump.

use crate::input::{LoadedProfile, ProfileFormatArgs};
use crate::output::{KeyValues, Run, Table};
use crate::rider::RiderArgs;
use anyhow::bail;
use clap::Args;
use parkjump::analysis::landing::{
    station_flight, survey_efh_profile, EfhProfile, LandingOptions, DEFAULT_GAP_WARNING_M,
};
use parkjump::surfaces::measured::SmoothingChoice;
use parkjump::surfaces::{MeasuredProfile, Profile};
use parkjump::Conditions;
use parkjump_plot::{Chart, Color, Dash, Figure, Series};
use serde_json::json;
use std::path::{Path, PathBuf};

/// Output flags shared by the analysis commands.
#[derive(Debug, Clone, Args, serde::Serialize)]
pub struct ReportArgs {
    /// Spacing of the landing stations, m
    #[arg(long, default_value_t = 0.2, value_name = "M")]
    pub spacing_m: f64,
    /// EFH limit of a soft landing, m (USTPC: 1.5)
    #[arg(long, default_value_t = 1.5, value_name = "M")]
    pub criterion_m: f64,
    /// Pop speed normal to the ramp, m/s
    #[arg(long, default_value_t = 0.0, value_name = "M_S")]
    pub pop_m_s: f64,
    /// Fastest takeoff to consider, m/s; stations needing more are reported as such
    #[arg(long, default_value_t = 40.0, value_name = "M_S")]
    pub max_takeoff_speed_m_s: f64,
    /// Write the stations to a CSV file
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Write a figure (profile, trajectories, EFH bars) to an SVG file
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// Print JSON instead of a table
    #[arg(long)]
    pub json: bool,
}

impl ReportArgs {
    pub fn options(&self) -> LandingOptions {
        LandingOptions {
            spacing_m: self.spacing_m,
            criterion_m: self.criterion_m,
            max_takeoff_speed_m_s: self.max_takeoff_speed_m_s,
            ..LandingOptions::default()
        }
    }
}

#[derive(Debug, Args, serde::Serialize)]
#[command(allow_negative_numbers = true)]
pub struct AnalyzeArgs {
    /// Surveyed profile: x,y (takeoff lip at the origin, landing at x > 0) or distance,angle
    pub file: PathBuf,
    /// Takeoff angle at the lip, degrees (positive: rising). Default for distance-angle data: the first reading
    #[arg(long, value_name = "DEG")]
    pub takeoff_deg: Option<f64>,
    /// x of the takeoff lip in the file's coordinates (x,y data), m (also for --units ft files)
    #[arg(long, default_value_t = 0.0, value_name = "X")]
    pub takeoff_x_m: f64,
    /// y of the takeoff lip in the file's coordinates (x,y data), m (also for --units ft files)
    #[arg(long, default_value_t = 0.0, value_name = "Y")]
    pub takeoff_y_m: f64,
    #[command(flatten)]
    #[serde(flatten)]
    pub report: ReportArgs,
    #[command(flatten)]
    #[serde(flatten)]
    pub format: ProfileFormatArgs,
}

/// A surveyed landing analysed: what `analyze` prints and `report analyze` renders.
pub struct Analysis {
    pub conditions: Conditions,
    pub profile: EfhProfile,
    pub surface: MeasuredProfile,
    /// The survey points after the lip, m, lip at the origin.
    pub landing: Vec<(f64, f64)>,
    /// The surveyed takeoff ramp (x ≤ 0), possibly empty.
    pub ramp_points: Vec<(f64, f64)>,
    pub takeoff_rad: f64,
    pub title: String,
    /// JSON keys merged into the result (takeoff angle, inversion, survey quality…).
    pub extra: serde_json::Value,
    /// The surveyed takeoff ramp's checks, when the survey has one.
    pub ramp: Option<parkjump::criteria::SurveyedRamp>,
    /// Points read from the file.
    pub points_in_file: usize,
    /// The knuckle of the surveyed landing (x from the lip, m), if it has one.
    pub knuckle_x_m: Option<f64>,
}

impl Analysis {
    /// The landmarks the survey shows besides the lip, for the figure.
    pub fn landmarks(&self) -> Vec<(f64, &'static str)> {
        self.knuckle_x_m.map(|x| (x, "knuckle")).into_iter().collect()
    }
}

pub fn run(a: &AnalyzeArgs, rider: &RiderArgs, run: &mut Run) -> anyhow::Result<()> {
    run.input_file(&a.file);
    run.check_outputs(&[("--csv", a.report.csv.as_deref()), ("--svg", a.report.svg.as_deref())])?;
    let an = compute(a, rider, run)?;
    let disp = crate::units::current();
    let ramp = (an.ramp_points.len() >= 2).then_some(an.ramp_points.as_slice());
    emit(
        &an.profile,
        &an.surface,
        Some(&an.landing),
        ramp,
        an.takeoff_rad,
        &an.conditions,
        &a.report,
        &an.title,
        an.extra.clone(),
        run,
        disp,
        &an.landmarks(),
    )
}

/// Reads and analyses the survey of `a`.
pub fn compute(a: &AnalyzeArgs, rider: &RiderArgs, run: &mut Run) -> anyhow::Result<Analysis> {
    let c = rider.conditions()?;
    // In metres whatever the file's --units (the flag names say so).
    let origin = (a.takeoff_x_m, a.takeoff_y_m);
    run.input_file(&a.file);
    run.check_outputs(&[("--csv", a.report.csv.as_deref()), ("--svg", a.report.svg.as_deref())])?;
    let SurveyLanding { loaded, landing, surface, takeoff_rad } =
        read_survey_landing(&a.file, &a.format, origin, a.takeoff_deg)?;
    let opts = a.report.options();
    let x0 = surface.x_start_m().max(a.report.spacing_m.min(surface.x_end_m()));
    parkjump::ranges::check_rows("--spacing-m", a.report.spacing_m, surface.x_end_m() - x0)?;
    let x1 = surface.x_end_m();
    let p = survey_efh_profile(&surface, takeoff_rad, a.report.pop_m_s, &c, x0, x1, &opts)?;
    reachable(&p, &surface, takeoff_rad, opts.lip_tolerance_m)?;
    survey_warnings(
        &surface,
        (x0, x1),
        "the EFH there depends on the shape assumed between the points (see efh_low_m … efh_high_m)",
        run,
    );
    if let Some((x0, _)) = parkjump::surfaces::offset::gap_edge_of(&surface) {
        run.warn(starts_past_lip(x0, "has no EFH: the stations are on the surveyed landing alone"));
    }
    let title =
        format!("EFH along {}", a.file.file_name().map_or("the landing".into(), |n| n.to_string_lossy().into_owned()));
    let mut extra = json!({
        "takeoff_deg": takeoff_rad.to_degrees(),
        "survey": survey_json(&surface, &loaded, &landing),
    });
    if let Some(first) = loaded.first_angle_rad {
        extra["first_reading_angle_deg"] = json!(first.to_degrees());
    }
    // The survey's takeoff (x < 0), if it has one: the inversion risk at the lip for
    // the fastest rider who still lands on the surveyed landing.
    let ramp: Vec<(f64, f64)> = loaded.points_m.iter().copied().filter(|p| p.0 <= 1e-9).collect();
    let mut ramp_check = None;
    if let Some((inv, check)) = lip_inversion(&loaded.points_m, &ramp, &p, &surface, takeoff_rad, &loaded.smoothing)? {
        extra["inversion"] = inv;
        ramp_check = Some(check);
    }
    let knuckle_x_m = parkjump::analysis::landmarks::knuckle_x_m(&surface, &Default::default());
    Ok(Analysis {
        knuckle_x_m,
        conditions: c,
        profile: p,
        surface,
        landing,
        ramp_points: ramp,
        takeoff_rad,
        title,
        extra,
        ramp: ramp_check,
        points_in_file: loaded.points_m.len(),
    })
}

/// Refuses an analysis in which no station can be reached from the lip:
/// there is nothing to report, and the cause is usually the survey's
/// coordinates (a landing in site elevations, lying far above the lip) or
/// snow that rises in front of the lip faster than the takeoff. Names the
/// commonest reason and, when the landing's first point lies above the line
/// of the takeoff ramp, the flags that place the lip in the survey's frame.
fn reachable(
    p: &parkjump::analysis::landing::EfhProfile,
    surface: &MeasuredProfile,
    takeoff_rad: f64,
    lip_tolerance_m: f64,
) -> anyhow::Result<()> {
    if p.stations.iter().any(|s| s.efh_m.is_some()) {
        return Ok(());
    }
    let mut reasons: Vec<(String, usize)> = Vec::new();
    for r in p.stations.iter().filter_map(|s| s.reason.as_ref()) {
        let m = r.message();
        match reasons.iter_mut().find(|(k, _)| *k == m) {
            Some((_, n)) => *n += 1,
            None => reasons.push((m, 1)),
        }
    }
    // The commonest; of equals, the first met along the landing (max_by_key
    // keeps the last of equals, so the list is read backwards).
    let (why, n) = reasons.iter().rev().max_by_key(|(_, n)| *n).cloned().unwrap_or(("no station was solved".into(), 0));
    let (x0, y0) = (surface.x_start_m(), surface.height_m(surface.x_start_m()));
    let above_m = y0 - x0.max(0.0) * takeoff_rad.tan();
    // Above it by more than a first point at the lip may be.
    let hint = if above_m > lip_tolerance_m {
        format!(
            "; the landing's first point (x = {x0:.2} m, y = {y0:.2} m) lies {above_m:.2} m above the line of the takeoff \
             ramp: if the survey is in site coordinates, give the lip's position in them with --takeoff-x-m and --takeoff-y-m"
        )
    } else {
        String::new()
    };
    bail!(
        "no station of the surveyed landing can be reached from the lip ({n} of {} stations: {why}){hint}",
        p.stations.len()
    )
}

/// The warning for a surveyed landing whose first point lies `x0` m past
/// the lip, with what a rider who comes down short of it `then` does to the
/// command's answer (`analyze`, `fly` and `envelope profile` say the same).
pub fn starts_past_lip(x0: f64, then: &str) -> String {
    format!(
        "the surveyed landing starts {x0:.2} m past the lip: nothing is assumed in between (a gap or a step-up); a rider \
         who comes down short of its first point strikes the step or falls in, and {then}"
    )
}

/// Warnings about the survey of a landing analysed over `[x0, x1]`: gaps
/// longer than [`DEFAULT_GAP_WARNING_M`] (each with `what_depends`, what of
/// the command's answer depends on the shape assumed there), scatter beyond
/// the stated survey error, a smoothing that had to fall back to
/// interpolation.
pub fn survey_warnings(surface: &MeasuredProfile, (x0, x1): (f64, f64), what_depends: &str, run: &mut Run) {
    for g in surface.gaps(DEFAULT_GAP_WARNING_M, x0, x1) {
        run.warn(format!(
            "the survey has a {:.2} m gap in the landing, from x = {:.2} m to {:.2} m: {what_depends}",
            g.length_m, g.from_x_m, g.to_x_m
        ));
    }
    let r = surface.report();
    if r.estimated_noise_m > r.survey_sigma_m {
        run.warn(format!(
            "the survey points scatter by about {:.3} m (estimated noise), more than the survey error of {} m (--survey-sigma-m): the surface follows the scatter; give the survey's real error",
            r.estimated_noise_m, r.survey_sigma_m
        ));
    }
    if let Some(d) = r.widest_duplicate.filter(|d| d.exceeds(r.survey_sigma_m)) {
        run.warn(format!(
            "the {} points at x = {:.2} m differ in height by {:.3} m, more than the survey error of {} m explains: they \
             are merged to their mean, y = {:.3} m (a height over x cannot hold a vertical face: survey a step's top and \
             foot a few centimetres apart)",
            d.points, d.x_m, d.spread_m, r.survey_sigma_m, d.mean_y_m
        ));
    }
    if r.smoothing.chosen_by == SmoothingChoice::Interpolated && r.stations > 2 {
        run.warn("the survey could not be smoothed within its stated error; it is interpolated");
    }
}

/// The `survey` object of the JSON: the library's report, with file rows for
/// the farthest points, the lip row and an enz projection.
fn survey_json(surface: &MeasuredProfile, loaded: &LoadedProfile, landing: &[(f64, f64)]) -> serde_json::Value {
    let mut v = serde_json::to_value(surface.report()).unwrap_or_default();
    if let Some(far) = v["farthest_points"].as_array_mut() {
        for (f, r) in far.iter_mut().zip(&surface.report().farthest_points) {
            f["row"] = json!(loaded.row_of(landing, r.point));
        }
    }
    if let Some(d) = &surface.report().widest_duplicate {
        v["widest_duplicate"]["row"] = json!(loaded.row_of(landing, d.first_point));
    }
    v["points_in_file"] = json!(loaded.points_m.len());
    v["ramp_points"] = json!(loaded.points_m.iter().filter(|p| p.0 < -1e-9).count());
    v["lip_row"] = json!(loaded.lip_row);
    if let Some(p) = &loaded.projection {
        v["projection"] = json!(p);
    }
    v
}

/// A survey read as `analyze` reads it: the file, the landing after the lip
/// and its smoothed profile, and the takeoff angle.
pub struct SurveyLanding {
    /// Everything read from the file (origin at the lip).
    pub loaded: LoadedProfile,
    /// The landing's points (x ≥ 0, the foot of a vertical face at the lip kept), m.
    pub landing: Vec<(f64, f64)>,
    /// The landing, smoothed.
    pub surface: MeasuredProfile,
    /// Takeoff angle at the lip, rad (given, or a distance-angle file's first reading).
    pub takeoff_rad: f64,
}

/// Reads a surveyed jump with the lip at `origin` (m, in the file's x,y
/// frame) and `--takeoff-deg` (if given): the landing is the part of the
/// survey after the lip; where the survey has a vertical face at the lip
/// (several points at x = 0) its foot is kept.
///
/// # Errors
/// The file (the command's `FILE`, so named) cannot be read; no takeoff angle; fewer than 2 points after the lip.
pub fn read_survey_landing(
    file: &Path,
    format: &ProfileFormatArgs,
    origin: (f64, f64),
    takeoff_deg: Option<f64>,
) -> anyhow::Result<SurveyLanding> {
    let loaded = format.load_with("FILE", file, origin, true)?;
    let takeoff_rad = match takeoff_deg {
        Some(d) => d.to_radians(),
        None => match loaded.lip_takeoff_rad()? {
            Some(lip) => lip,
            None => bail!("give --takeoff-deg (the ramp angle at the lip, degrees)"),
        },
    };
    let mut landing: Vec<(f64, f64)> = loaded.points_m.iter().copied().filter(|p| p.0 > 1e-9).collect();
    if let Some(foot) = loaded.points_m.iter().filter(|p| p.0.abs() <= 1e-9).map(|p| p.1).reduce(f64::min) {
        landing.insert(0, (0.0, foot));
    }
    if landing.len() < 2 {
        bail!(
            "{}: fewer than 2 survey points after the lip (x > 0); is the lip at the origin? (see --takeoff-x-m, --lip-row)",
            file.display()
        );
    }
    let surface = MeasuredProfile::fit(&landing, &loaded.smoothing)?;
    Ok(SurveyLanding { loaded, landing, surface, takeoff_rad })
}

/// Inversion at the lip (Sec. IV) when the survey includes at least 1 m of the
/// takeoff ramp: the concave radius fitted over the last 3 m (or all of the
/// ramp surveyed), the straight length before the lip, for the fastest rider
/// that lands on the surveyed landing (its takeoff speed and jump distance).
fn lip_inversion(
    points: &[(f64, f64)],
    ramp: &[(f64, f64)],
    p: &EfhProfile,
    landing: &impl Profile,
    takeoff_rad: f64,
    smoothing: &parkjump::surfaces::SmoothingOptions,
) -> anyhow::Result<Option<(serde_json::Value, parkjump::criteria::SurveyedRamp)>> {
    use parkjump::analysis::inversion::{
        inversion, takeoff_from_survey, InversionSpec, InversionThresholds, DEFAULT_FIT_LENGTH_M,
        DEFAULT_STRAIGHT_CURVATURE_TOL_PER_M,
    };
    let span = ramp.iter().map(|q| -q.0).fold(0.0, f64::max);
    if ramp.len() < 5 || span < 1.0 {
        return Ok(None);
    }
    let Some((fast, fast_speed_m_s)) = p.stations.iter().rev().find_map(|s| s.takeoff_speed_m_s.map(|v| (s, v))) else {
        return Ok(None);
    };
    let t = takeoff_from_survey(points, 0.0, DEFAULT_FIT_LENGTH_M, smoothing, DEFAULT_STRAIGHT_CURVATURE_TOL_PER_M)?;
    let (fit, straight) = (t.radius, t.straight_length_m);
    let spec = InversionSpec {
        takeoff_speed_m_s: fast_speed_m_s,
        takeoff_radius_m: fit.takeoff_radius_m(),
        takeoff_angle_rad: takeoff_rad,
        landing_pitch_rad: (-landing.angle_rad(fast.x_m)).clamp(0.0, 80f64.to_radians()),
        jump_distance_m: fast.x_m,
        straight_length_m: Some(straight),
        thresholds: InversionThresholds::default(),
    };
    let inv = inversion(&spec)?;
    let check = parkjump::criteria::SurveyedRamp {
        straight_length_m: straight,
        speed_m_s: spec.takeoff_speed_m_s,
        total_backward_angle_rad: inv.total_backward_angle_rad,
        risk: inv.risk,
    };
    let mut v = serde_json::to_value(inv)?;
    v["takeoff_radius_m"] =
        if fit.takeoff_radius_m().is_finite() { json!(fit.takeoff_radius_m()) } else { json!(null) };
    v["radius_fit_from_x_m"] = json!(fit.from_x_m);
    v["radius_fit_to_x_m"] = json!(fit.to_x_m);
    v["straight_length_m"] = json!(straight);
    v["for_takeoff_speed_m_s"] = json!(spec.takeoff_speed_m_s);
    v["for_jump_distance_m"] = json!(spec.jump_distance_m);
    Ok(Some((v, check)))
}

/// Prints/writes an EFH profile in every requested form; `extra` JSON keys are merged in.
#[allow(clippy::too_many_arguments)]
pub fn emit(
    p: &EfhProfile,
    surface: &impl Profile,
    survey: Option<&[(f64, f64)]>,
    ramp: Option<&[(f64, f64)]>,
    takeoff_rad: f64,
    c: &Conditions,
    r: &ReportArgs,
    title: &str,
    extra: serde_json::Value,
    run: &mut Run,
    disp: crate::units::Display,
    landmarks: &[(f64, &str)],
) -> anyhow::Result<()> {
    let over: Vec<_> = p.stations.iter().filter(|s| s.efh_m.is_some_and(|e| e > p.criterion_m)).collect();
    let largest = over.iter().filter_map(|s| s.efh_m).reduce(f64::max);
    if let (Some(first), Some(last), Some(largest)) = (over.first(), over.last(), largest) {
        run.warn(format!(
            "{} of {} stations have an EFH above the {} m criterion (from x = {:.2} m to {:.2} m, largest {:.2} m)",
            over.len(),
            p.stations.len(),
            p.criterion_m,
            first.x_m,
            last.x_m,
            largest
        ));
    }
    if let Some(path) = &r.csv {
        write_csv(p, path, run, disp)?;
    }
    if let Some(path) = &r.svg {
        let mut omitted = Vec::new();
        let fig = figure(p, surface, survey, ramp, takeoff_rad, c, title, landmarks, &mut omitted);
        omitted.into_iter().for_each(|w| run.warn(w));
        run.figure(path, fig)?;
    }
    if r.json {
        let mut v = serde_json::to_value(p)?;
        if let (Some(o), Some(e)) = (v.as_object_mut(), extra.as_object()) {
            for (k, val) in e {
                o.insert(k.clone(), val.clone());
            }
            o.insert("conditions".into(), json!(c));
            o.insert("takeoff_deg".into(), json!(takeoff_rad.to_degrees()));
        }
        run.print_json(v);
        return Ok(());
    }
    let mut kv = KeyValues::new();
    kv.num("takeoff angle", takeoff_rad.to_degrees(), 1, "°")
        .num("pop", p.pop_m_s, 2, "m/s")
        .text("model", if p.drag_free { "drag-free (Eq. 14)" } else { "with drag (numerical, Eq. 9)" })
        .opt("largest EFH", p.max_efh_m, 2, "m")
        .num("criterion", p.criterion_m, 2, "m");
    if p.soft_zones.is_empty() {
        kv.text("soft-landing zones", "none");
    }
    for z in &p.soft_zones {
        kv.text("soft-landing zone", format!("{:.2} m to {:.2} m ({:.2} m long)", z.start_x_m, z.end_x_m, z.length_m));
    }
    // The numbers below come from the JSON just built; one that is missing
    // prints as "–", never as NaN.
    let n = |v: &serde_json::Value, digits: usize| v.as_f64().map_or("–".to_string(), |x| format!("{x:.digits$}"));
    let sv = &extra["survey"];
    if sv.is_object() {
        survey_lines(&mut kv, sv);
    }
    let inv = &extra["inversion"];
    if inv.is_object() {
        let r = inv["takeoff_radius_m"].as_f64().map_or("straight or convex".to_string(), |r| format!("{r:.2} m"));
        kv.text(
            "takeoff curvature at the lip",
            format!(
                "radius {r}, fitted over x = {} … {} m",
                n(&inv["radius_fit_from_x_m"], 2),
                n(&inv["radius_fit_to_x_m"], 2)
            ),
        )
        .text(
            "inversion (Sec. IV, rigid rider)",
            format!(
                "{}° in the air, {}° total backward angle: {} (fastest landing: {} m/s to x = {} m)",
                n(&inv["rotation_deg"], 0),
                n(&inv["total_backward_angle_deg"], 0),
                inv["risk"].as_str().unwrap_or("–"),
                n(&inv["for_takeoff_speed_m_s"], 1),
                n(&inv["for_jump_distance_m"], 1)
            ),
        )
        .text(
            "straight takeoff before the lip",
            format!(
                "{} m (USTPC asks {} m at that speed)",
                n(&inv["straight_length_m"], 2),
                n(&inv["ustpc_straight"]["required_m"], 2)
            ),
        );
    }
    println!("{title}\n{}", kv.render());
    let (u, sp) = (disp.len_unit(), disp.speed_unit());
    let h = [
        format!("x ({u})"),
        format!("y ({u})"),
        format!("takeoff ({sp})"),
        format!("impact ({sp})"),
        format!("EFH ({u})"),
        format!("EFH low … high ({u})"),
        format!("nearest point ({u})"),
    ];
    let mut t = Table::new(&[&h[0], &h[1], &h[2], &h[3], &h[4], &h[5], &h[6], "note"]);
    let (l, v) = (|x: f64| disp.len(x), |x: f64| disp.speed(x));
    let stride = (p.stations.len() / 60).max(1);
    for s in p.stations.iter().step_by(stride) {
        let f = |v: Option<f64>, d: usize| v.map_or("-".to_string(), |x| format!("{x:.d$}"));
        t.row(vec![
            format!("{:.2}", l(s.x_m)),
            format!("{:.2}", l(s.y_m)),
            f(s.takeoff_speed_m_s.map(v), 2),
            f(s.impact_speed_m_s.map(v), 2),
            f(s.efh_m.map(l), 2),
            match (s.efh_low_m, s.efh_high_m) {
                (Some(lo), Some(hi)) => format!("{:.2} … {:.2}", l(lo), l(hi)),
                _ => "-".into(),
            },
            f(s.nearest_survey_point_m.map(l), 2),
            s.reason.as_ref().map_or(String::new(), |r| r.message()),
        ]);
    }
    print!("{}", t.render());
    if stride > 1 {
        println!("  (one station in {stride} shown; --json or --csv for all)");
    }
    Ok(())
}

/// The survey's lines of `analyze`'s summary, from its `survey` JSON: the
/// points and their spacing, the representation, the farthest point, the
/// centre line. A missing number prints as "–", never as NaN.
fn survey_lines(kv: &mut KeyValues, sv: &serde_json::Value) {
    let n = |v: &serde_json::Value, digits: usize| v.as_f64().map_or("–".to_string(), |x| format!("{x:.digits$}"));
    // Lengths of a fine survey (a point every 0.4 mm) are not "0.00 m":
    // each is shown to 3 significant digits below 1 cm, and a span's
    // ends to the decimals of its length.
    let d = |v: &serde_json::Value| length_decimals(v.as_f64().unwrap_or(f64::NAN), 2);
    let (extent, gap) = (&sv["extent"], &sv["largest_gap"]);
    let span = extent["to_x_m"].as_f64().zip(extent["from_x_m"].as_f64()).map(|(b, a)| json!(b - a));
    let span = d(&span.unwrap_or_default());
    let gap_d = d(&gap["length_m"]);
    kv.text(
        "survey",
        format!(
            "{} points over x = {} … {} m, median spacing {} m, largest gap {} m (x = {} … {} m){}",
            sv["points"],
            n(&extent["from_x_m"], span),
            n(&extent["to_x_m"], span),
            n(&sv["median_spacing_m"], d(&sv["median_spacing_m"])),
            n(&gap["length_m"], gap_d),
            n(&gap["from_x_m"], gap_d),
            n(&gap["to_x_m"], gap_d),
            // Points before the lip are the takeoff ramp, not the landing:
            // say how many, so that a survey whose lip is misplaced shows.
            match sv["ramp_points"].as_u64() {
                Some(0) | None => String::new(),
                Some(1) => "; 1 point before the lip (x < 0), read as the takeoff ramp".to_string(),
                Some(k) => format!("; {k} points before the lip (x < 0), read as the takeoff ramp"),
            }
        ),
    )
    .text(
        "survey representation",
        format!(
            "smoothing spline, bandwidth {} m ({}), estimated noise {} m; passes within {} m of every point (survey error {} m)",
            n(&sv["smoothing"]["bandwidth_m"], d(&sv["smoothing"]["bandwidth_m"])),
            sv["smoothing"]["chosen_by"].as_str().unwrap_or("–"),
            n(&sv["estimated_noise_m"], 3),
            n(&sv["max_residual_m"], 3),
            sv["survey_sigma_m"].as_f64().map_or("–".to_string(), |x| format!("{x}"))
        ),
    );
    if let Some(far) = sv["farthest_points"].as_array().and_then(|f| f.first()) {
        let off = far["residual_m"].as_f64().map_or("–".to_string(), |r| format!("{:+.3}", -r));
        // Each coordinate with its unit, in the display units before it is
        // rounded (a "(x, y) m" pair was left in metres by `--units ft`).
        let at = |v: &serde_json::Value, digits: usize| {
            v.as_f64().map_or("–".to_string(), |x| crate::units::current().format(x, digits, "m"))
        };
        kv.text(
            "farthest point",
            format!(
                "row {}: x = {}, y = {}, surface {off} m from it",
                far["row"],
                at(&far["x_m"], 2),
                at(&far["y_m"], 3)
            ),
        );
    }
    if sv["projection"].is_object() {
        let pr = &sv["projection"];
        kv.text(
            "centre line (enz)",
            format!(
                "azimuth {}° ({}), cross-track scatter {} m rms, {} m largest",
                n(&pr["azimuth_deg"], 2),
                if pr["fitted"].as_bool() == Some(true) { "fitted" } else { "given" },
                n(&pr["cross_track_rms_m"], 3),
                n(&pr["cross_track_max_m"], 3)
            ),
        );
    }
}

/// Decimals that show `len_m` to 3 significant digits when it is under
/// 1 cm, else `decimals`: a survey with a point every 0.4 mm has a median
/// spacing of "0.000400 m", not "0.00 m" (which reads as points on top of
/// each other). Not a positive finite length: `decimals`.
fn length_decimals(len_m: f64, decimals: usize) -> usize {
    if len_m.is_finite() && len_m > 0.0 && len_m < 0.01 {
        (2 - len_m.log10().floor() as i64).clamp(0, 12) as usize
    } else {
        decimals
    }
}

/// The stations as CSV; a station that cannot be landed on has empty number
/// cells and says why in its `reason` column.
fn write_csv(p: &EfhProfile, path: &Path, run: &mut Run, disp: crate::units::Display) -> anyhow::Result<()> {
    use parkjump_io::csv_number as n;
    let (l, v) = (|x: f64| disp.len(x), |x: f64| disp.speed(x));
    let rows = p
        .stations
        .iter()
        .map(|s| {
            vec![
                n(Some(l(s.x_m))),
                n(Some(l(s.y_m))),
                n(s.takeoff_speed_m_s.map(v)),
                n(s.impact_speed_m_s.map(v)),
                n(s.landing_angle_rad.map(f64::to_degrees)),
                n(s.efh_m.map(l)),
                n(s.energy_bound_m.map(l)),
                n(s.efh_low_m.map(l)),
                n(s.efh_high_m.map(l)),
                n(s.nearest_survey_point_m.map(l)),
                s.reason.as_ref().map_or(String::new(), |r| r.message()),
            ]
        })
        .collect();
    run.csv(
        path,
        &[
            &format!("x_{}", disp.len_unit()),
            &format!("y_{}", disp.len_unit()),
            &format!("takeoff_speed_{}", disp.speed_key()),
            &format!("impact_speed_{}", disp.speed_key()),
            "landing_angle_deg",
            &format!("efh_{}", disp.len_unit()),
            &format!("energy_bound_{}", disp.len_unit()),
            &format!("efh_low_{}", disp.len_unit()),
            &format!("efh_high_{}", disp.len_unit()),
            &format!("nearest_survey_point_{}", disp.len_unit()),
            "reason",
        ],
        rows,
    )
}

/// Profile (to scale) with a few trajectories, and EFH bars with the
/// criterion line. The lip is marked, and each of `landmarks` (x from the
/// lip, m, and its name) on the surface.
/// A trajectory that cannot be drawn (its flight fails) is left out and
/// said so in `omitted` (a warning for the caller to show).
#[allow(clippy::too_many_arguments)]
pub fn figure(
    p: &EfhProfile,
    surface: &impl Profile,
    survey: Option<&[(f64, f64)]>,
    ramp: Option<&[(f64, f64)]>,
    takeoff_rad: f64,
    c: &Conditions,
    title: &str,
    landmarks: &[(f64, &str)],
    omitted: &mut Vec<String>,
) -> Figure {
    let (a, b) = (surface.x_start_m(), surface.x_end_m());
    let pts: Vec<(f64, f64)> =
        (0..=400).map(|i| a + (b - a) * i as f64 / 400.0).map(|x| (x, surface.height_m(x))).collect();
    let mut top = Chart::new("", "x from the lip (m)", "y (m)").line("landing surface", pts, Color::palette(0));
    // The ramp as surveyed; without a surveyed ramp, only the takeoff
    // direction (1 m at θT), labelled as such: no invented ramp.
    match ramp {
        Some(r) => top = top.with(Series::line("takeoff ramp (surveyed)", r.to_vec(), Color::GREY)),
        None => {
            let dir = vec![(-takeoff_rad.cos(), -takeoff_rad.sin()), (0.0, 0.0)];
            top = top.with(
                Series::line(format!("takeoff direction ({:.1}°)", takeoff_rad.to_degrees()), dir, Color::GREY)
                    .dashed(Dash::Dotted),
            );
        }
    }
    if let Some(pts) = survey {
        let mut all = ramp.map(<[_]>::to_vec).unwrap_or_default();
        all.extend_from_slice(pts);
        // Light markers, thinned to at most SURVEY_MARKERS so they stay points, under the surface line.
        let step = all.len().div_ceil(SURVEY_MARKERS).max(1);
        let shown: Vec<(f64, f64)> = all.iter().copied().step_by(step).collect();
        let label = if step > 1 { format!("survey points (one in {step} shown)") } else { "survey points".to_string() };
        let line = top.series.remove(0);
        top = top
            .with(Series::new(label, shown, parkjump_plot::Style::Markers { color: Color::SURVEY, radius: 1.8 }))
            .with(Series { label: "surveyed landing (smoothed)".into(), ..line });
    }
    top = top.mark(0.0, 0.0, "lip");
    for &(x, name) in landmarks {
        top = top.mark(x, surface.height_m(x), name);
    }
    let landed: Vec<_> = p.stations.iter().filter(|s| s.takeoff_speed_m_s.is_some()).collect();
    let mut failed = Vec::new();
    let mut tried = 0;
    for (j, k) in [0.2, 0.5, 0.8, 1.0].iter().enumerate() {
        let Some(s) = landed.get(((landed.len() as f64 - 1.0) * k).round() as usize) else { continue };
        let (Some(v), Some(efh)) = (s.takeoff_speed_m_s, s.efh_m) else { continue };
        tried += 1;
        match station_flight(surface, takeoff_rad, p.pop_m_s, c, v, &LandingOptions::default()) {
            Ok(f) => {
                let path = f.samples(80).iter().map(|q| (q.position_m[0], q.position_m[1])).collect();
                let label = format!("{v:.1} m/s: EFH {efh:.2} m");
                top = top.with(Series::line(label, path, Color::palette(j + 1)).dashed(Dash::Dashed));
            }
            Err(e) => failed.push(format!("{v:.1} m/s: {e}")),
        }
    }
    if !failed.is_empty() {
        omitted.push(crate::output::omitted_flights(failed.len(), tried, &failed[0]));
    }
    // A side view to scale: the figure makes it as tall as the landing needs at the shared width.
    let top = top.with_equal_aspect();
    let spacing = if p.stations.len() > 1 { p.stations[1].x_m - p.stations[0].x_m } else { 0.2 };
    let bar = |keep: &dyn Fn(f64) -> bool| -> Vec<(f64, f64)> {
        p.stations.iter().map(|s| (s.x_m, s.efh_m.filter(|&e| keep(e)).unwrap_or(f64::NAN))).collect()
    };
    let crit = p.criterion_m;
    let crit_text = crate::units::limit_text(crit, crate::units::EFH_DECIMALS);
    // The same classification as the text and the checklist.
    use parkjump::criteria::{classify_efh, EfhClass};
    let mut bottom = Chart::new("", "landing point x from the lip (m)", "equivalent fall height (m)")
        .bars(
            format!("EFH within the {crit_text} criterion"),
            bar(&|e| classify_efh(e, crit) == EfhClass::Within),
            Color::palette(2),
            spacing * 0.8,
        )
        .bars(
            format!("EFH over the {crit_text} criterion"),
            bar(&|e| classify_efh(e, crit) == EfhClass::Over),
            Color::palette(1),
            spacing * 0.8,
        )
        .hline(crit, format!("{crit_text} criterion (USTPC)"), Color::CRITERION);
    // The EFH band over the plausible surfaces between the survey points.
    let band = |f: &dyn Fn(&parkjump::analysis::landing::Station) -> Option<f64>| -> Vec<(f64, f64)> {
        p.stations.iter().map(|s| (s.x_m, f(s).unwrap_or(f64::NAN))).collect()
    };
    let (hi, lo) = (band(&|s| s.efh_high_m), band(&|s| s.efh_low_m));
    if hi.iter().zip(&lo).any(|(h, l)| h.1 - l.1 > 1e-3) {
        bottom = bottom.band("EFH range over the plausible surfaces", hi, lo, Color::BLACK);
    }
    let unlandable: Vec<(f64, f64)> = p.stations.iter().filter(|s| s.efh_m.is_none()).map(|s| (s.x_m, 0.0)).collect();
    if !unlandable.is_empty() {
        bottom = bottom.markers("cannot be landed on (see CSV/JSON reason)", unlandable, Color::GREY);
    }
    let subtitle = format!(
        "takeoff {:.1}°, pop {} m/s; {}; m = {} kg, C_dA = {} m², ρ = {:.3} kg/m³, μ = {}",
        takeoff_rad.to_degrees(),
        p.pop_m_s,
        if p.drag_free { "no drag" } else { "with drag" },
        c.mass_kg,
        c.cda_m2,
        c.air_density_kg_m3,
        c.friction
    );
    Figure::new(title, subtitle, vec![top, bottom]).with_shared_x()
}

/// Most survey markers drawn: more would merge into a bar at figure scale.
const SURVEY_MARKERS: usize = 120;

#[cfg(test)]
mod tests {
    use super::length_decimals;

    #[test]
    fn short_lengths_keep_three_significant_digits() {
        let show = |x: f64| format!("{x:.d$}", d = length_decimals(x, 2));
        assert_eq!(show(0.0004), "0.000400");
        assert_eq!(show(0.00123), "0.00123");
        assert_eq!(show(0.0099), "0.00990");
        // From 1 cm up, and for no length, the given decimals.
        assert_eq!(show(0.01), "0.01");
        assert_eq!(show(0.1), "0.10");
        assert_eq!(show(12.345), "12.35");
        assert_eq!(show(0.0), "0.00");
        assert_eq!(length_decimals(f64::NAN, 2), 2);
        assert_eq!(length_decimals(1e-300, 2), 12);
    }
}
