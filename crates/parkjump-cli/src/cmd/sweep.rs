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
use parkjump::ranges::{self, Range};
use parkjump::surfaces::{Profile, StandardTakeoff};
use parkjump::sweep::{sweep_flights_each, sweep_jump_each, Axis, Case, ConditionAxes, SweepStats, MAX_AXIS_VALUES};
use serde_json::json;
use std::io::Write as _;
use std::ops::ControlFlow;
use std::path::PathBuf;

/// Parses `LO:HI:N` (N evenly spaced values, both ends included, in
/// ascending order whichever end is given first) or a single value, each
/// value inside the quantity's range.
pub fn axis(text: &str, flag: &str, range: Range) -> anyhow::Result<Axis> {
    let parts: Vec<&str> = text.split(':').map(str::trim).collect();
    let num = |s: &str| -> anyhow::Result<f64> {
        let v = s
            .parse::<f64>()
            .map_err(|_| anyhow::anyhow!("--{flag}: '{s}' is not a number (give LO:HI:N or one value)"))?;
        crate::limits::check_typed(&format!("--{flag}"), s, v, range)
    };
    match parts.as_slice() {
        [v] => Ok(Axis::fixed(num(v)?)),
        [lo, hi, n] => {
            // A count that is not a whole number from 1 to the most, said as
            // one rule ('1e9' and '-1' read as "not a whole number" before).
            let n: usize = n.parse().map_err(|_| {
                anyhow::anyhow!(
                    "--{flag}: the number of values must be a whole number from 1 to {MAX_AXIS_VALUES}, got '{n}'"
                )
            })?;
            if !(1..=MAX_AXIS_VALUES).contains(&n) {
                bail!("--{flag}: the number of values must be a whole number from 1 to {MAX_AXIS_VALUES}, got {n}");
            }
            let (lo, hi) = (num(lo)?, num(hi)?);
            // One value between two different ends is no value the user
            // named: 5:10:1 ran 5 alone without a word.
            if n == 1 && lo != hi {
                bail!(
                    "--{flag}: '{text}' asks for 1 value between two different ends; give one value, or LO:HI:N with N of at least 2"
                );
            }
            // N copies of one value are N identical cases (and map cells,
            // schedule rows) that look like a sweep: 0.04:0.04:3.
            if n > 1 && lo == hi {
                bail!(
                    "--{flag}: '{text}' asks for {n} values, but LO and HI are equal ({}); give one value, or LO:HI:N with different ends",
                    parkjump::ranges::readable(lo)
                );
            }
            // The same values either way round, in ascending order: a start
            // schedule's "shortest" and "longest" approach, its marked starts
            // and the maps' grids read them so (150:30:25 gave a schedule from
            // 150 m "to" 100 m, and other marked starts than 30:150:25).
            Ok(Axis { lo: lo.min(hi), hi: lo.max(hi), count: n })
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
    /// Write a speed × pop map of the largest EFH over the other values, with the criterion contour, to an SVG file
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// Print JSON (summary and every case) instead of a summary table
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    #[serde(flatten)]
    pub format: ProfileFormatArgs,
}

/// The CSV columns, one row per case; a case without a landing has empty
/// number cells and its reason.
const CSV_COLUMNS: [&str; 13] = [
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
];

/// A case's CSV cells, each number times its column's display factor
/// (see [`crate::units::Display::column`]).
fn csv_row(c: &Case, factors: &[f64]) -> Vec<String> {
    let cell =
        |i: usize, v: Option<f64>| parkjump_io::csv_number(v.map(|v| v * factors.get(i).copied().unwrap_or(1.0)));
    let values = [
        c.takeoff_speed_m_s,
        Some(c.pop_m_s),
        Some(c.conditions.friction),
        Some(c.conditions.cda_m2),
        Some(c.conditions.air_density_kg_m3),
        Some(c.conditions.wind_x_m_s),
        Some(c.conditions.lift_drag_ratio),
        Some(c.conditions.mass_kg),
        c.landing_x_m,
        c.efh_m,
        c.impact_speed_m_s,
        c.flight_time_s,
    ];
    let mut row: Vec<String> = values.iter().enumerate().map(|(i, v)| cell(i, *v)).collect();
    row.push(c.failure.clone().unwrap_or_default());
    row
}

/// Where the cases go while they are computed: a staged CSV file and/or
/// stdout (JSON), each written case by case, so memory stays bounded.
struct Sinks {
    csv: Option<csv::Writer<std::io::BufWriter<std::fs::File>>>,
    json: Option<std::io::BufWriter<std::io::StdoutLock<'static>>>,
    first_json: bool,
    /// The reader of stdout went away (`parkjump sweep … | head`).
    broken_pipe: bool,
    /// Cases kept for `parkjump serve`, which takes the JSON as one value.
    captured: Option<Vec<serde_json::Value>>,
    error: Option<anyhow::Error>,
    /// The display factor of each CSV column.
    csv_factors: Vec<f64>,
    /// (takeoff speed, pop, EFH) of every landing, for the --svg map.
    map: Option<Vec<(f64, f64, f64)>>,
}

impl Sinks {
    fn case(&mut self, c: &Case) -> ControlFlow<()> {
        if let (Some(m), Some(v), Some(e)) = (&mut self.map, c.takeoff_speed_m_s, c.efh_m) {
            m.push((v, c.pop_m_s, e));
        }
        if let Some(w) = &mut self.csv {
            if let Err(e) = w.write_record(csv_row(c, &self.csv_factors)) {
                self.error = Some(anyhow::anyhow!("cannot write the CSV: {e}"));
                return ControlFlow::Break(());
            }
        }
        if let Some(cases) = &mut self.captured {
            cases.push(json!(c));
        }
        if let Some(out) = &mut self.json {
            let sep = if self.first_json { "\n" } else { ",\n" };
            self.first_json = false;
            let r = out.write_all(sep.as_bytes()).and_then(|_| serde_json::to_writer(&mut *out, c).map_err(Into::into));
            if let Err(e) = r {
                self.broken_pipe = e.kind() == std::io::ErrorKind::BrokenPipe;
                self.error = Some(anyhow::anyhow!("cannot write the JSON: {e}"));
                return ControlFlow::Break(());
            }
        }
        ControlFlow::Continue(())
    }
}

pub fn run(a: &SweepArgs, rider: &RiderArgs, run: &mut Run) -> anyhow::Result<()> {
    let c = rider.conditions()?;
    let mut axes = ConditionAxes::fixed(c);
    let set = |s: &Option<String>, flag: &str, range: Range, into: &mut Axis| -> anyhow::Result<()> {
        if let Some(t) = s {
            *into = axis(t, flag, range)?;
        }
        Ok(())
    };
    set(&a.frictions, "frictions", ranges::FRICTION, &mut axes.friction)?;
    set(&a.cdas_m2, "cdas-m2", ranges::CDA_M2, &mut axes.cda_m2)?;
    set(&a.air_densities_kg_m3, "air-densities-kg-m3", ranges::AIR_DENSITY_KG_M3, &mut axes.air_density_kg_m3)?;
    set(&a.winds_m_s, "winds-m-s", ranges::WIND_M_S, &mut axes.wind_x_m_s)?;
    set(&a.lift_drag_ratios, "lift-drag-ratios", ranges::LIFT_DRAG_RATIO, &mut axes.lift_drag_ratio)?;
    set(&a.masses_kg, "masses-kg", ranges::MASS_KG, &mut axes.mass_kg)?;
    let pops = axis(&a.pops_m_s, "pops-m-s", ranges::POP_M_S)?;
    let speeds = a.speeds_m_s.as_deref().map(|s| axis(s, "speeds-m-s", ranges::SPEED_M_S)).transpose()?;
    if rider.no_drag && a.cdas_m2.is_some() {
        bail!("--no-drag and --cdas-m2 contradict each other: give one");
    }
    let surface: Box<dyn Profile> = match &a.landing_profile {
        Some(p) => {
            run.input_file(p);
            Box::new(a.format.load("--landing-profile", p, (0.0, 0.0))?.profile)
        }
        None => Box::new(a.table.tabletop().profile()?),
    };
    run.check_outputs(&[("--csv", a.csv.as_deref()), ("--svg", a.svg.as_deref())])?;
    let theta = a.takeoff_deg.to_radians();
    let started = std::time::Instant::now();

    // Stage the CSV (header first) and open the JSON before any case is computed.
    let csv_file = match &a.csv {
        Some(path) => {
            let mut f = run.files.create(path)?;
            f.write_all(run.csv_header().as_bytes()).with_context(|| format!("cannot write {}", path.display()))?;
            Some(f)
        }
        None => None,
    };
    let mut sinks = Sinks {
        csv: csv_file.map(|f| csv::WriterBuilder::new().terminator(csv::Terminator::Any(b'\n')).from_writer(f)),
        json: (a.json && !crate::output::capturing()).then(|| std::io::BufWriter::new(std::io::stdout().lock())),
        first_json: true,
        broken_pipe: false,
        captured: (a.json && crate::output::capturing()).then(Vec::new),
        map: a.svg.is_some().then(Vec::new),
        error: None,
        csv_factors: Vec::new(),
    };
    if let Some(w) = &mut sinks.csv {
        let (columns, factors): (Vec<String>, Vec<f64>) =
            CSV_COLUMNS.iter().map(|k| crate::units::current().column(k)).unzip();
        sinks.csv_factors = factors;
        w.write_record(columns).context("cannot write the CSV")?;
    }
    if let Some(out) = &mut sinks.json {
        out.write_all(b"{\"cases\": [")?;
    }
    let mut sink = |c: &Case| sinks.case(c);
    let stats: SweepStats = match (a.approach_deg, speeds) {
        (Some(deg), _) => {
            let geo = StandardTakeoff {
                approach_pitch_rad: deg.to_radians(),
                approach_length_m: a.approach_length_m.unwrap_or(0.0),
                radius_m: a.radius_m.unwrap_or(0.0),
                takeoff_angle_rad: theta,
                takeoff_length_m: a.takeoff_length_m,
            };
            let (so, fo) = (SlideOptions::default(), FlightOptions::default());
            sweep_jump_each(&geo, pops, &axes, &surface, a.criterion_m, &so, &fo, &mut sink)?
        }
        (None, Some(speeds)) => sweep_flights_each(
            theta,
            speeds,
            pops,
            &axes,
            &surface,
            a.criterion_m,
            &FlightOptions::default(),
            &mut sink,
        )?,
        (None, None) => {
            bail!("give --speeds-m-s, or the approach flags (--approach-deg, --approach-length-m, --radius-m)")
        }
    };
    if sinks.broken_pipe {
        // Like other Unix filters, end quietly when the reader has gone; no
        // file is written (dropping the staged set removes its temporary files).
        drop(std::mem::take(&mut run.files));
        std::process::exit(0);
    }
    if let Some(e) = sinks.error.take() {
        return Err(e);
    }
    let elapsed = started.elapsed().as_secs_f64();
    let m = &stats.summary;
    let none_landed = m.landed == 0;
    if none_landed {
        run.warn(format!(
            "none of the {} cases lands on the landing surface (first failure: {})",
            m.cases,
            stats.first_failure.as_deref().unwrap_or("none recorded")
        ));
    } else if m.landed < m.cases {
        run.warn(format!("{} of {} cases did not land (see each case's reason)", m.cases - m.landed, m.cases));
    }
    if m.over_criterion > 0 {
        run.warn(format!("{} of {} landings have an EFH above {} m", m.over_criterion, m.landed, m.criterion_m));
    }
    if let (Some(path), Some(points)) = (&a.svg, sinks.map.take()) {
        run.figure(path, efh_map(&points, a.criterion_m, a.takeoff_deg))?;
    }
    if let Some(w) = sinks.csv.take() {
        let mut f = w.into_inner().map_err(|e| anyhow::anyhow!("cannot write the CSV: {}", e.error()))?;
        for warning in run.csv_warning_lines() {
            f.write_all(warning.as_bytes()).context("cannot write the CSV")?;
        }
        f.flush().context("cannot write the CSV")?;
    }
    if let Some(mut out) = sinks.json.take() {
        // The rest of the envelope after the streamed cases, in one object.
        let rest = run.envelope(json!({ "summary": summary_json(m), "max_efh_case": stats.max_efh }));
        let text = serde_json::to_string_pretty(&rest)?;
        out.write_all(b"\n],\n")?;
        out.write_all(text.trim_start_matches('{').as_bytes())?;
        out.write_all(b"\n")?;
        out.flush()?;
        run.json_done();
    }
    if let Some(cases) = sinks.captured.take() {
        run.print_json(json!({ "cases": cases, "summary": summary_json(m), "max_efh_case": stats.max_efh }));
    }
    if none_landed {
        // Exit 2: the sweep found nothing to report. Any CSV is discarded.
        bail!("none of the {} cases lands on the landing surface (see the warnings)", m.cases);
    }
    if a.json {
        return Ok(());
    }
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
    if let Some(w) = &stats.max_efh {
        kv.text(
            "  for",
            format!(
                "takeoff {}, pop {:.3} m/s, μ {:.3}, C_dA {:.3} m², ρ {:.3} kg/m³, wind {:.2} m/s, lift/drag {:.3}, {:.1} kg",
                w.takeoff_speed_m_s.map_or("-".into(), |v| format!("{v:.2} m/s")),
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
    if let Some(first) = &stats.first_failure {
        kv.text("first failure", first.clone());
    }
    println!("Sweep of rider, snow and air (takeoff {}°)\n{}", a.takeoff_deg, kv.render());
    Ok(())
}

/// The summary as JSON: the library's keys, the index of the worst case
/// named `max_efh_case_index` (`max_efh_case` is the case itself).
fn summary_json(m: &parkjump::sweep::Summary) -> serde_json::Value {
    let mut v = json!(m);
    if let Some(o) = v.as_object_mut() {
        if let Some(i) = o.remove("max_efh_case") {
            o.insert("max_efh_case_index".into(), i);
        }
    }
    v
}

/// The speed × pop map: the largest EFH at each (takeoff speed, pop) over
/// every other swept value, as a heat map (cells coloured within / over the
/// criterion by the same rule as the text, `classify_efh`: a value equal to
/// the criterion is within), with the criterion contour drawn by marching
/// squares on the grid of cell centres.
fn efh_map(points: &[(f64, f64, f64)], criterion_m: f64, takeoff_deg: f64) -> parkjump_plot::Figure {
    use parkjump_plot::{Cells, Chart, Color, ColorScale, Dash, Figure, Series, Style};
    use std::collections::BTreeMap;
    // Largest EFH per (speed, pop), keyed by the values' bits (they come from the same grid).
    let key = |v: f64| (v + 0.0).to_bits();
    let mut worst: BTreeMap<(u64, u64), f64> = BTreeMap::new();
    for &(v, p, e) in points {
        let w = worst.entry((key(v), key(p))).or_insert(e);
        *w = w.max(e);
    }
    let mut speeds: Vec<f64> = points.iter().map(|p| p.0).collect();
    let mut pops: Vec<f64> = points.iter().map(|p| p.1).collect();
    for v in [&mut speeds, &mut pops] {
        v.sort_by(f64::total_cmp);
        v.dedup();
    }
    let values: Vec<Vec<Option<f64>>> =
        pops.iter().map(|&p| speeds.iter().map(|&v| worst.get(&(key(v), key(p))).copied()).collect()).collect();
    let max_efh = worst.values().copied().fold(criterion_m, f64::max);
    let cells = Cells {
        xs: speeds,
        ys: pops,
        values,
        scale: ColorScale::criterion(0.0, criterion_m, max_efh),
        label: "largest EFH (m)".into(),
        missing_label: "no landing".into(),
        labels: Vec::new(),
        centre_ticks: false,
    };
    let contour = cells.contour(criterion_m);
    let mut chart = Chart::new("", "takeoff speed at the lip (m/s)", "pop (m/s)").with_cells(cells);
    if !contour.is_empty() {
        chart = chart.with(Series::new(
            format!("EFH = {} (criterion)", crate::units::limit_text(criterion_m, crate::units::EFH_DECIMALS)),
            contour,
            Style::Line { color: Color::CRITERION, width: 2.0, dash: Dash::Dashed },
        ));
    }
    Figure::new(
        format!("Largest EFH over takeoff speed and pop (takeoff {takeoff_deg}°)"),
        format!(
            "{} landings; each cell: the largest EFH at that speed and pop over every other swept value; \
             green within the {criterion_m} m criterion, orange to brown over it",
            points.len()
        ),
        vec![chart],
    )
}
