//! `parkjump efh-surface`: a constant-EFH landing surface (Eq. 20).

use crate::output::{KeyValues, Run, Table};
use crate::rider::RiderArgs;
use anyhow::bail;
use clap::Args;
use parkjump::design::{
    constant_efh_surface, constant_efh_surface_with_drag, DragEfhSurface, DragEfhSurfaceSpec, DragSurfaceOptions,
    EfhSurface, EfhSurfaceSpec, EfhTarget,
};
use parkjump::motion::flight::{fly, FlightOptions, Launch};
use parkjump::numerics::ode::OdeOptions;
use parkjump::surfaces::Profile;
use parkjump_plot::{Chart, Color, Dash, Figure, Series};
use serde_json::json;
use std::path::PathBuf;

/// Where an EFH-table knot may sit: from the lip to the farthest boundary point.
const KNOT_X_M: parkjump::ranges::Range = parkjump::ranges::Range { min: 0.0, ..parkjump::ranges::DISTANCE_M };

#[derive(Debug, Args, serde::Serialize)]
#[command(allow_negative_numbers = true)]
pub struct EfhSurfaceArgs {
    #[command(flatten)]
    #[serde(flatten)]
    pub units: crate::units::UnitsArgs,
    /// Takeoff angle θ_T, degrees (positive: rising to the lip)
    #[arg(long, value_name = "DEG")]
    pub takeoff_deg: f64,
    /// Equivalent fall height to hold at every landing, m
    #[arg(long, value_name = "M", required_unless_present = "efh_table")]
    pub efh_m: Option<f64>,
    /// A varying EFH instead: x:h knots (m), e.g. 0:0.5,20:1.0,40:1.5 (linear between, constant beyond)
    #[arg(long, value_delimiter = ',', value_name = "X:H,...", conflicts_with = "efh_m")]
    pub efh_table: Vec<String>,
    /// Boundary condition x_F: the far end of the surface, m from the lip
    #[arg(long, value_name = "M")]
    pub end_x_m: f64,
    /// Boundary condition y_L(x_F), m (negative: below the lip)
    #[arg(long, value_name = "M")]
    pub end_y_m: f64,
    /// Continue the surface forward past x_F to this x, m (popped riders land there)
    #[arg(long, value_name = "M")]
    pub forward_to_x_m: Option<f64>,
    /// Pop speed the drag surface is designed for, m/s (with drag only; Eq. 20 assumes none)
    #[arg(long, default_value_t = 0.0, value_name = "M_S")]
    pub pop_m_s: f64,
    /// Spacing of the printed points, m
    #[arg(long, default_value_t = 0.5, value_name = "M")]
    pub spacing_m: f64,
    /// Buildable limit: pitch beyond which snowcats cannot groom, degrees
    #[arg(long, default_value_t = 30.0, value_name = "DEG")]
    pub buildable_deg: f64,
    /// Write the points to a CSV file
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Write an SVG drawing with sample trajectories
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// Print JSON instead of a table
    #[arg(long)]
    pub json: bool,
}

/// A target EFH above the USTPC criterion is a warning naming the flag: the
/// surface is built to be that hard everywhere (issue 11.6, as `design` does).
fn efh_criterion_warnings(efh: &EfhTarget, run: &mut Run) {
    use parkjump::criteria::{classify_efh, EfhClass, USTPC_EFH_M};
    match efh {
        EfhTarget::Constant(h) if classify_efh(*h, USTPC_EFH_M) == EfhClass::Over => run.warn(format!(
            "the target EFH {h} m is above the {USTPC_EFH_M} m USTPC criterion: every landing on this surface is \
             harder than the criterion (--efh-m)"
        )),
        EfhTarget::Table(knots) => {
            for (x, h) in knots.iter().filter(|(_, h)| classify_efh(*h, USTPC_EFH_M) == EfhClass::Over) {
                run.warn(format!(
                    "--efh-table {x}:{h}: the target EFH {h} m at x = {x} m is above the {USTPC_EFH_M} m USTPC \
                     criterion"
                ));
            }
        }
        _ => {}
    }
}

pub fn run(a: &EfhSurfaceArgs, rider: &RiderArgs, run: &mut Run) -> anyhow::Result<()> {
    let c = rider.conditions()?;
    run.check_outputs(&[("--csv", a.csv.as_deref()), ("--svg", a.svg.as_deref())])?;
    parkjump::ranges::check_rows("--spacing-m", a.spacing_m, a.forward_to_x_m.unwrap_or(a.end_x_m).max(a.end_x_m))?;
    let efh = match a.efh_m {
        Some(h) => EfhTarget::Constant(h),
        None => {
            let mut knots = Vec::new();
            for k in &a.efh_table {
                let texts = k.split_once(':').map(|(x, h)| (x.trim(), h.trim()));
                let parsed = texts.and_then(|(x, h)| Some((x.parse::<f64>().ok()?, h.parse::<f64>().ok()?)));
                match (texts, parsed) {
                    (Some((xt, ht)), Some((x, h))) => {
                        crate::limits::check_typed(&format!("--efh-table '{k}': x"), xt, x, KNOT_X_M)?;
                        crate::limits::check_typed(&format!("--efh-table '{k}': h"), ht, h, parkjump::ranges::EFH_M)?;
                        knots.push((x, h))
                    }
                    _ => bail!("--efh-table: '{k}' is not x:h (two numbers in metres)"),
                }
            }
            EfhTarget::Table(knots)
        }
    };
    efh_criterion_warnings(&efh, run);
    let efh_label = match (&efh, a.efh_m) {
        (EfhTarget::Table(k), _) if !k.is_empty() => format!("{}…{}", k[0].1, k[k.len() - 1].1),
        (_, Some(h)) => format!("{h}"),
        _ => "–".to_string(),
    };
    let spec = EfhSurfaceSpec {
        takeoff_angle_rad: a.takeoff_deg.to_radians(),
        efh,
        end_x_m: a.end_x_m,
        end_y_m: a.end_y_m,
        forward_to_x_m: a.forward_to_x_m,
        gravity_m_s2: c.gravity_m_s2,
    };
    let free = constant_efh_surface(&spec, &OdeOptions { rtol: 1e-10, atol: 1e-12, ..OdeOptions::default() })?;
    let drag = if c.is_drag_free() {
        None
    } else {
        let dspec = DragEfhSurfaceSpec { base: spec.clone(), conditions: c, pop_m_s: a.pop_m_s };
        Some(constant_efh_surface_with_drag(&dspec, &DragSurfaceOptions::default())?)
    };
    let s: &dyn EfhLike = match &drag {
        Some(d) => d,
        None => &free,
    };
    let difference = drag.as_ref().map(|d| d.max_difference_from_m(&free)).transpose()?;
    let pts = s.points(a.spacing_m);
    let x30 = s.x_where_angle_reaches(a.buildable_deg.to_radians())?;
    let points: Vec<_> = pts
        .iter()
        .map(|&(x, y)| {
            json!({"x_m": x, "y_m": y, "pitch_deg": -s.angle_rad(x).to_degrees(), "takeoff_speed_m_s": s.takeoff_speed_m_s(x)})
        })
        .collect();
    if let Some(path) = &a.csv {
        let rows = pts.iter().map(|&(x, y)| vec![x, y, -s.angle_rad(x).to_degrees()]);
        run.csv_numbers(path, &["x_m", "y_m", "pitch_deg"], rows)?;
    }
    if let Some(path) = &a.svg {
        let mut chart = Chart::new("", "x from the lip (m)", "y (m)").with_equal_aspect().mark(0.0, 0.0, "lip");
        let fine = s.points(0.1);
        let mut buildable: Vec<_> = fine.iter().copied().filter(|p| x30.is_none_or(|x| p.0 <= x)).collect();
        let mut beyond: Vec<_> = fine.iter().copied().filter(|p| x30.is_some_and(|x| p.0 >= x)).collect();
        if let Some(x) = x30 {
            buildable.push((x, s.height_m(x)));
            beyond.insert(0, (x, s.height_m(x)));
        }
        chart = chart.line(format!("EFH {efh_label} m surface"), buildable, Color::palette(0));
        if !beyond.is_empty() {
            chart = chart.with(
                Series::line(format!("steeper than {}° (not buildable)", a.buildable_deg), beyond, Color::palette(0))
                    .dashed(Dash::Dashed),
            );
        }
        let fractions = [0.25, 0.5, 0.75, 1.0];
        let mut failed = Vec::new();
        for (j, frac) in fractions.iter().enumerate() {
            let x = s.edge().0 + frac * (s.end_x_m() - s.edge().0);
            let Some(v) = s.takeoff_speed_m_s(x) else {
                failed.push(format!("no takeoff speed lands at x = {x:.2} m"));
                continue;
            };
            match fly(&Launch::from_lip(v, spec.takeoff_angle_rad), &c, &s, &FlightOptions::default()) {
                Ok(f) => {
                    let path: Vec<_> = f.samples(60).iter().map(|p| (p.position_m[0], p.position_m[1])).collect();
                    chart = chart
                        .with(Series::line(format!("{v:.1} m/s"), path, Color::palette(j + 1)).dashed(Dash::Dotted));
                }
                Err(e) => failed.push(format!("{v:.1} m/s: {e}")),
            }
        }
        if !failed.is_empty() {
            run.warn(crate::output::omitted_flights(failed.len(), fractions.len(), &failed[0]));
        }
        let fig = Figure::new(
            "Constant-EFH landing surface",
            format!(
                "θT = {}°, EFH = {efh_label} m, boundary ({} m, {} m), {}",
                a.takeoff_deg,
                a.end_x_m,
                a.end_y_m,
                if drag.is_some() { "with drag" } else { "drag-free" }
            ),
            vec![chart],
        );
        run.figure(path, fig)?;
    }
    if a.json {
        run.print_json(json!({
            "takeoff_deg": a.takeoff_deg,
            "efh_m": a.efh_m,
            "efh_table": a.efh_table,
            "edge_x_m": s.edge().0,
            "edge_y_m": s.edge().1,
            "with_drag": drag.is_some(),
            "max_difference_from_drag_free_m": difference.map(|d| d.0),
            "max_difference_at_x_m": difference.map(|d| d.1),
            "buildable_limit_x_m": x30,
            "points": points,
        }));
    } else {
        let mut kv = KeyValues::new();
        kv.num("surface starts at x", s.edge().0, 3, "m").num("surface starts at y", s.edge().1, 3, "m").opt(
            &format!("reaches the {}° buildable limit at x", a.buildable_deg),
            x30,
            2,
            "m",
        );
        if let Some((d, x)) = difference {
            kv.num("largest height difference from the drag-free Eq. 20 surface", d, 3, "m").num("  at x", x, 2, "m");
        }
        let model = if drag.is_some() { "with drag: shooting, Sec. V" } else { "drag-free, Eq. 20" };
        println!("Constant-EFH surface: θT {}°, EFH {efh_label} m ({model})\n{}", a.takeoff_deg, kv.render());
        let mut t = Table::new(&["x (m)", "y (m)", "pitch (°)", "takeoff speed (m/s)"]);
        for &(x, y) in &pts {
            t.row(vec![
                format!("{x:.2}"),
                format!("{y:.3}"),
                format!("{:.2}", -s.angle_rad(x).to_degrees()),
                s.takeoff_speed_m_s(x).map_or("-".into(), |v| format!("{v:.2}")),
            ]);
        }
        print!("{}", t.render());
    }
    Ok(())
}

/// What the command needs of either surface (drag-free Eq. 20, or with drag).
trait EfhLike: Profile {
    fn points(&self, spacing_m: f64) -> Vec<(f64, f64)>;
    fn x_where_angle_reaches(&self, pitch_rad: f64) -> parkjump::Result<Option<f64>>;
    fn takeoff_speed_m_s(&self, x_m: f64) -> Option<f64>;
    fn edge(&self) -> (f64, f64);
    fn end_x_m(&self) -> f64;
}

macro_rules! efh_like {
    ($t:ty) => {
        impl EfhLike for $t {
            fn points(&self, spacing_m: f64) -> Vec<(f64, f64)> {
                <$t>::points(self, spacing_m)
            }
            fn x_where_angle_reaches(&self, pitch_rad: f64) -> parkjump::Result<Option<f64>> {
                <$t>::x_where_angle_reaches(self, pitch_rad)
            }
            fn takeoff_speed_m_s(&self, x_m: f64) -> Option<f64> {
                <$t>::takeoff_speed_m_s(self, x_m)
            }
            fn edge(&self) -> (f64, f64) {
                (self.edge_x_m(), self.edge_y_m())
            }
            fn end_x_m(&self) -> f64 {
                parkjump::design::extent::SurfaceExtent::end_x_m(self)
            }
        }
    };
}
efh_like!(EfhSurface);
efh_like!(DragEfhSurface);
