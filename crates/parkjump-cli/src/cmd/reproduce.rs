//! `parkjump reproduce --out DIR`: the paper's tables and figures, each as a
//! CSV, an SVG and a line in `DIR/REPORT.md` saying whether parkjump agrees.
//!
//! This module only renders. The claims (paper value, how computed,
//! tolerance, expected verdict), their model values and the paper's
//! configurations the figures are drawn from all live in the library's
//! [`parkjump::paper`].

use crate::output::Run;
use crate::rider::RiderArgs;
use anyhow::Context;
use clap::Args;
use parkjump::motion::slide::{slide, SlideOptions};
use parkjump::paper::{
    self, setups, Claim, Evaluator, Expected, ModelResult, ModelValue, PaperValue, Quantity, TabletopCase, Tolerance,
};
use parkjump::surfaces::PiecewiseBuilder;
use parkjump::{air_density_kg_m3, Conditions};
use parkjump_plot::{Chart, Color, Dash, Figure, HLine, Series};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

#[derive(Debug, Args, serde::Serialize)]
#[command(allow_negative_numbers = true)]
pub struct ReproduceArgs {
    /// Folder to write the CSVs, SVGs and REPORT.md into (created if missing)
    #[arg(long, value_name = "DIR", default_value = "reproduce-out")]
    pub out: PathBuf,
    /// Write into --out even if it is not empty (files of the same names are replaced)
    #[arg(long)]
    pub force: bool,
}

/// A staged output of the folder.
enum Staged {
    Csv { header: Vec<String>, rows: Vec<Vec<f64>> },
    Svg(String),
}

/// Output folder helper: files are collected, then written all at once
/// when every item has been reproduced.
pub struct Out<'a> {
    dir: &'a Path,
    files: std::cell::RefCell<Vec<(PathBuf, Staged)>>,
}

impl Out<'_> {
    /// Stages a CSV file.
    pub fn csv(&self, name: &str, header: &[&str], rows: Vec<Vec<f64>>) -> anyhow::Result<()> {
        let header = header.iter().map(|h| h.to_string()).collect();
        self.files.borrow_mut().push((self.dir.join(name), Staged::Csv { header, rows }));
        Ok(())
    }
    /// Stages an SVG file.
    pub fn svg(&self, name: &str, svg: &str) -> anyhow::Result<()> {
        self.files.borrow_mut().push((self.dir.join(name), Staged::Svg(svg.into())));
        Ok(())
    }
}

/// Draws one item's figures and tables; the paper's studies come from the
/// evaluator, so the figures and the checked numbers are computed once.
type Item = fn(&Out, &mut Evaluator) -> anyhow::Result<()>;

/// Every reproduced figure or table, in paper order.
const ITEMS: &[(&str, Item)] = &[
    ("Eq. 3", eq3),
    ("Eq. 6", eq6),
    ("Fig. 2", fig2),
    ("Figs. 3-4", figs3_4),
    ("Figs. 5-6", figs5_6),
    ("Sec. IV", sec4),
    ("Table II", table2),
    ("Figs. 7-8", figs7_8),
    ("Fig. 9", fig9),
    ("Fig. 10", fig10),
    ("Fig. 11", fig11),
];

pub fn run(a: &ReproduceArgs, _rider: &RiderArgs, run: &mut Run) -> anyhow::Result<()> {
    if a.out.exists() && !a.out.is_dir() {
        anyhow::bail!("--out {}: exists and is not a directory", a.out.display());
    }
    if !a.force {
        if let Ok(mut entries) = std::fs::read_dir(&a.out) {
            if entries.next().is_some() {
                anyhow::bail!(
                    "--out {}: the directory is not empty; choose an empty or new one, or add --force to replace \
                     the files parkjump writes there",
                    a.out.display()
                );
            }
        }
    }
    std::fs::create_dir_all(&a.out).with_context(|| format!("cannot create {}", a.out.display()))?;
    let out = Out { dir: &a.out, files: Default::default() };
    let mut ev = Evaluator::new();
    for (name, f) in ITEMS {
        f(&out, &mut ev).with_context(|| format!("reproducing {name}"))?;
    }
    let mut report = String::from(
        "# parkjump reproduces the paper\n\nMcNeil, Hubbard & Swedberg, *Designing tomorrow's snow park jump*. \
         Each row: the paper's claim, its number, parkjump's, and whether they agree. Where they do not, the note \
         says why (see `conventions.md`: some printed numbers do not follow from the paper's own equations).\n\n\
         | item | claim | paper | parkjump | agrees | note |\n|---|---|---|---|---|---|\n",
    );
    let claims = paper::claims();
    let mut n_ok = 0;
    for c in &claims {
        let model = ev.evaluate(&c.quantity).with_context(|| format!("{} {}", c.item, c.statement))?;
        let row = ReportRow::new(c, &model);
        n_ok += usize::from(row.agrees);
        let _ = writeln!(
            report,
            "| {} | {} | {} | {} | {} | {} |",
            c.item,
            c.statement,
            row.paper,
            row.ours,
            if row.agrees { "yes" } else { "no" },
            row.note
        );
    }
    let n = claims.len();
    let _ = writeln!(report, "\n{n_ok} of {n} claims agree; every disagreement is explained in its note.");
    for (path, f) in out.files.into_inner() {
        match f {
            Staged::Csv { header, rows } => {
                let h: Vec<&str> = header.iter().map(String::as_str).collect();
                run.csv_numbers(&path, &h, rows)?;
            }
            Staged::Svg(svg) => run.file(&path, svg.as_bytes())?,
        }
    }
    run.file(&a.out.join("REPORT.md"), report.as_bytes())?;
    println!("wrote {} ({n_ok}/{n} claims agree)", a.out.join("REPORT.md").display());
    Ok(())
}

/// One claim as REPORT.md shows it.
struct ReportRow {
    paper: String,
    ours: String,
    agrees: bool,
    note: String,
}

impl ReportRow {
    fn new(c: &Claim, model: &ModelResult) -> Self {
        let unit = c.unit();
        let paper = match c.paper {
            PaperValue::Number { value, unit } => format!("{value} {unit}"),
            PaperValue::Words(w) => w.to_string(),
        };
        let ours = match (model.value, &model.detail) {
            (ModelValue::Number(_), Some(d)) => d.clone(),
            (ModelValue::Number(v), None) => format!("{v:.3} {unit}"),
            (ModelValue::Flag(b), _) => b.to_string(),
        };
        let agrees = c.judge(model);
        let note = match (agrees, c.expected, c.tolerance) {
            (false, Expected::Disagrees { why }, _) => why.to_string(),
            (false, Expected::Agrees, _) => {
                "expected to agree: the model has changed (the library's paper test fails)".into()
            }
            (true, _, Tolerance::Within { abs, why: "" }) => format!("tolerance ±{abs} {unit}"),
            (true, _, Tolerance::Within { why, .. } | Tolerance::Below { why, .. }) => why.to_string(),
            (true, _, Tolerance::Holds) => model.detail.clone().unwrap_or_default(),
        };
        Self { paper, ours, agrees, note }
    }
}

fn eq3(out: &Out, _ev: &mut Evaluator) -> anyhow::Result<()> {
    let temps = [-20.0, -10.0, 0.0];
    let mut rows = Vec::new();
    for i in 0..=40 {
        let alt = i as f64 * 100.0;
        let mut r = vec![alt];
        for t in temps {
            r.push(air_density_kg_m3(alt, t)?);
        }
        rows.push(r);
    }
    out.csv(
        "eq3_air_density.csv",
        &["altitude_m", "rho_minus20C_kg_m3", "rho_minus10C_kg_m3", "rho_0C_kg_m3"],
        rows.clone(),
    )?;
    let mut chart = Chart::new("", "altitude (m)", "air density (kg/m³)");
    for (j, t) in temps.iter().enumerate() {
        chart = chart.line(format!("{t} °C"), rows.iter().map(|r| (r[0], r[j + 1])).collect(), Color::palette(j));
    }
    let fig = Figure::new(
        "Eq. 3: air density vs altitude",
        "ρ = ρ0 (T0/T) exp(−(T0/T) Y/Y0), ρ0 = 1.1839 kg/m³, T0 = 298.15 K, Y0 = 8772 m",
        vec![chart],
    );
    out.svg("eq3_air_density.svg", &fig.to_svg())
}

fn eq6(out: &Out, _ev: &mut Evaluator) -> anyhow::Result<()> {
    let rider = setups::sec5_rider();
    let mut rows = Vec::new();
    for i in 0..=30 {
        let deg = 5.0 + i as f64;
        let mut r = vec![deg];
        for mu in setups::FRICTIONS {
            r.push(Conditions { friction: mu, ..rider }.terminal_speed_m_s(f64::to_radians(deg)).unwrap_or(f64::NAN));
        }
        rows.push(r);
    }
    out.csv("eq6_terminal_speed.csv", &["pitch_deg", "vt_mu004_m_s", "vt_mu008_m_s", "vt_mu012_m_s"], rows.clone())?;
    let mut chart = Chart::new("", "approach pitch (°)", "terminal speed (m/s)");
    for (j, mu) in setups::FRICTIONS.iter().enumerate() {
        chart = chart.line(format!("μ = {mu}"), rows.iter().map(|r| (r[0], r[j + 1])).collect(), Color::palette(j));
    }
    let fig = Figure::new(
        "Eq. 6: terminal speed on a straight slope",
        "m = 75 kg, C_dA = 0.557 m², ρ = 0.928 kg/m³",
        vec![chart],
    );
    out.svg("eq6_terminal_speed.svg", &fig.to_svg())
}

fn fig2(out: &Out, _ev: &mut Evaluator) -> anyhow::Result<()> {
    let pitch = setups::parent_pitch_rad();
    let p = setups::fig2_slope()?;
    let mut series = Vec::new();
    let mut chart = Chart::new("", "distance along the approach (m)", "speed (m/s)");
    for (j, mu) in setups::FRICTIONS.iter().enumerate() {
        let cm = Conditions { friction: *mu, ..Conditions::default() };
        let s = slide(&p, 0.0, 0.0, &cm, &SlideOptions::default())?;
        let pts: Vec<(f64, f64)> = s.samples_every_m(&p, 2.0).iter().map(|s| (s.s_m, s.speed_m_s)).collect();
        chart = chart.line(format!("μ = {mu}"), pts.clone(), Color::palette(j));
        if let Some(vt) = cm.terminal_speed_m_s(pitch) {
            chart
                .hlines
                .push(HLine {
                    dash: Dash::Dashed, ..HLine::new(vt, format!("terminal, μ = {mu}"), Color::palette(j))
                });
        }
        series.push(pts);
    }
    let rows =
        (0..series[0].len()).map(|i| vec![series[0][i].0, series[0][i].1, series[1][i].1, series[2][i].1]).collect();
    out.csv("fig2_approach_speed.csv", &["distance_m", "speed_mu004_m_s", "speed_mu008_m_s", "speed_mu012_m_s"], rows)?;
    let fig = Figure::new(
        "Fig. 2: approach to terminal speed on a 15° slope",
        "m = 75 kg, C_dA = 0.557 m², ρ = 0.90 kg/m³, from rest; dashed: Eq. 6 terminal speeds",
        vec![chart],
    );
    out.svg("fig2_approach_speed.svg", &fig.to_svg())
}

fn table2(out: &Out, _ev: &mut Evaluator) -> anyhow::Result<()> {
    use parkjump::surfaces::Profile;
    let mut rows = Vec::new();
    let mut chart = Chart::new("", "x (m)", "y (m)").with_equal_aspect();
    let cases = paper::claims().into_iter().filter_map(|c| match (c.quantity, c.paper) {
        (Quantity::LipHeight { takeoff_angle_rad, radius_m }, PaperValue::Number { value, .. }) => {
            Some((takeoff_angle_rad, radius_m, value))
        }
        _ => None,
    });
    for (j, (t, r, h)) in cases.enumerate() {
        let geo = setups::table_ii_geometry(t, r);
        let ours = geo.lip_height_m();
        let t_deg = t.to_degrees().round();
        rows.push(vec![t_deg, r, h, ours]);
        let p = geo.profile()?;
        let pts: Vec<(f64, f64)> = (0..=200)
            .map(|i| p.x_start_m() + (p.x_end_m() - p.x_start_m()) * i as f64 / 200.0)
            .map(|x| (x, p.height_m(x)))
            .collect();
        chart =
            chart.line(format!("θT = {t_deg}°, R = {r} m: lip {ours:.3} m above the slope"), pts, Color::palette(j));
    }
    let parent: Vec<(f64, f64)> =
        (0..=2).map(|i| i as f64 * 15.0).map(|x| (x, -x * setups::parent_pitch_rad().tan())).collect();
    chart = chart.with(Series::line("parent slope (15°)", parent, Color::GREY).dashed(Dash::Dashed));
    out.csv("table2_lip_height.csv", &["takeoff_deg", "radius_m", "paper_height_m", "parkjump_height_m"], rows)?;
    let fig = Figure::new(
        "Table II: height of the takeoff above the parent slope",
        "approach 15°, circular transition of radius R, straight takeoff 4 m",
        vec![chart],
    );
    out.svg("table2_lip_height.svg", &fig.to_svg())
}

fn figs7_8(out: &Out, _ev: &mut Evaluator) -> anyhow::Result<()> {
    use parkjump::design::efh_surface_family;
    let g = Conditions::default().gravity_m_s2;
    for (fig, theta) in [("Fig. 7", 10.0f64), ("Fig. 8", 25.0f64)] {
        let mut charts = Vec::new();
        let mut rows = Vec::new();
        for h in [1.0, 1.5] {
            let fam = efh_surface_family(theta.to_radians(), h, 30.0, (-12.0, -6.0), 7, g, &setups::tight_ode())?;
            let mut chart = Chart::new(format!("h = {h} m"), "x from the lip (m)", "y (m)")
                .with_equal_aspect()
                .mark(0.0, 0.0, "lip");
            for (j, s) in fam.iter().enumerate() {
                let x30 = s.x_where_angle_reaches(30f64.to_radians())?;
                let pts = s.points(0.25);
                for &(x, y) in &pts {
                    rows.push(vec![h, s.end_y_m(), x, y]);
                }
                let (a, b): (Vec<_>, Vec<_>) = pts.iter().partition(|p| x30.is_none_or(|x| p.0 <= x));
                chart = chart.line(format!("y_F = {:.0} m", s.end_y_m()), a, Color::palette(j));
                if !b.is_empty() {
                    chart = chart.with(Series::line("", b, Color::palette(j)).dashed(Dash::Dashed));
                }
            }
            charts.push(chart);
        }
        let name = format!("{}_efh_family", fig.replace(". ", "").to_lowercase());
        out.csv(&format!("{name}.csv"), &["efh_m", "boundary_y_m", "x_m", "y_m"], rows)?;
        let fig_svg = Figure::new(
            format!("{fig}: constant-EFH landing surfaces, θT = {theta}°"),
            "Eq. 20 integrated backward from x_F = 30 m, y_F from −12 to −6 m; dashed where steeper than 30°",
            charts,
        );
        out.svg(&format!("{name}.svg"), &fig_svg.to_svg())?;
    }
    Ok(())
}

fn fig9(out: &Out, ev: &mut Evaluator) -> anyhow::Result<()> {
    use parkjump::motion::flight::{fly, FlightOptions, Launch};
    let theta = setups::fig9_surface_spec().takeoff_angle_rad;
    let paper::Fig9 { surface: s, rows } = ev.fig9()?;
    let csv_rows: Vec<Vec<f64>> = rows
        .iter()
        .map(|r| std::iter::once(r.speed_m_s).chain(r.landings.iter().flat_map(|&(x, e)| [x, e])).collect())
        .collect();
    out.csv(
        "fig9_pop_efh.csv",
        &[
            "takeoff_speed_m_s",
            "x_pop_m1p2_m",
            "efh_pop_m1p2_m",
            "x_pop0_m",
            "efh_pop0_m",
            "x_pop_p1p2_m",
            "efh_pop_p1p2_m",
        ],
        csv_rows,
    )?;
    let free = Conditions::drag_free();
    let v = setups::FIG9_SPEED_M_S;
    let mut top = Chart::new("", "x from the lip (m)", "y (m)").with_equal_aspect().mark(0.0, 0.0, "lip");
    top = top.line(
        "constant EFH 1.0 m surface",
        s.points(0.25).into_iter().filter(|p| p.0 <= 45.0).collect(),
        Color::GREY,
    );
    for (k, pop) in setups::FIG9_POPS_M_S.iter().enumerate() {
        let f = fly(&Launch::from_lip(v, theta).with_pop(*pop), &free, s, &FlightOptions::default())?;
        let path = f.samples(80).iter().map(|q| (q.position_m[0], q.position_m[1])).collect();
        top = top.line(format!("{v} m/s, pop {pop} m/s: EFH {:.2} m", f.landing.efh_m()), path, Color::palette(k));
    }
    let pop = setups::FIG9_POPS_M_S[2];
    let f = fly(&Launch::from_lip(v, theta).with_pop(pop), &Conditions::default(), s, &FlightOptions::default())?;
    let path = f.samples(80).iter().map(|q| (q.position_m[0], q.position_m[1])).collect();
    top = top.with(
        Series::line(format!("pop +{pop} m/s with drag: EFH {:.2} m", f.landing.efh_m()), path, Color::palette(2))
            .dashed(Dash::Dashed),
    );
    let mut bottom = Chart::new("", "no-pop takeoff speed (m/s)", "EFH (m)").hline(
        1.5,
        format!("{} criterion", crate::units::limit_text(1.5, crate::units::EFH_DECIMALS)),
        Color::CRITERION,
    );
    for (k, pop) in setups::FIG9_POPS_M_S.iter().enumerate() {
        bottom = bottom.line(
            format!("pop {pop} m/s"),
            rows.iter().map(|r| (r.speed_m_s, r.landings[k].1)).collect(),
            Color::palette(k),
        );
    }
    let fig = Figure::new(
        "Fig. 9: pop on a constant-EFH surface",
        "θT = 25°, h = 1.0 m, boundary (40 m, −10 m); drag-free unless marked",
        vec![top, bottom],
    );
    out.svg("fig9_pop_efh.svg", &fig.to_svg())
}

/// (file stem, title, curves: (label, case)).
type Panel = (&'static str, &'static str, Vec<(String, TabletopCase)>);

fn figs3_4(out: &Out, _ev: &mut Evaluator) -> anyhow::Result<()> {
    let case = TabletopCase::from_deg;
    let panels: [Panel; 4] = [
        (
            "fig3a",
            "Fig. 3(a): varying the lip height H (θT = 20°, D = 6.1 m, θL = 30°)",
            [1.0, 1.5, 2.0].iter().map(|&h| (format!("H = {h} m"), case(h, 6.1, 30.0, 20.0))).collect(),
        ),
        (
            "fig3b",
            "Fig. 3(b): varying the takeoff angle θT (H = 1.5 m, D = 6.1 m, θL = 30°)",
            [10.0, 20.0, 30.0].iter().map(|&t| (format!("θT = {t}°"), case(1.5, 6.1, 30.0, t))).collect(),
        ),
        (
            "fig4a",
            "Fig. 4(a): varying the landing angle θL (H = 1.5 m, D = 6.1 m, θT = 20°)",
            [10.0, 20.0, 30.0].iter().map(|&l| (format!("θL = {l}°"), case(1.5, 6.1, l, 20.0))).collect(),
        ),
        (
            "fig4b",
            "Fig. 4(b): varying the deck length D (H = 1.5 m, θT = 20°, θL = 30°)",
            [3.0, 6.1, 9.1].iter().map(|&d| (format!("D = {d} m"), case(1.5, d, 30.0, 20.0))).collect(),
        ),
    ];
    for (name, title, curves) in &panels {
        let mut chart = Chart::new("", "jump distance x (m)", "EFH (m)").hline(
            1.5,
            format!("{} USTPC criterion", crate::units::limit_text(1.5, crate::units::EFH_DECIMALS)),
            Color::CRITERION,
        );
        let mut header = vec!["x_m".to_string()];
        let mut cols: Vec<Vec<(f64, f64)>> = Vec::new();
        for (j, (label, t)) in curves.iter().enumerate() {
            let a = t.analyze()?;
            let pts: Vec<(f64, f64)> =
                a.profile.stations.iter().map(|s| (s.x_m, s.efh_m.unwrap_or(f64::NAN))).collect();
            // Break the line at the knuckle, where Eq. 16 jumps.
            let (deck, slope): (Vec<_>, Vec<_>) = pts.iter().partition(|p| p.0 < t.deck_m);
            chart = chart.line(label.clone(), deck, Color::palette(j));
            chart = chart.with(Series::line("", slope, Color::palette(j)));
            header.push(format!("efh_{}_m", label.replace([' ', '=', '°', '.'], "")));
            cols.push(pts);
        }
        let rows = (0..cols[0].len())
            .map(|i| {
                std::iter::once(cols[0][i].0).chain(cols.iter().map(|c| c.get(i).map_or(f64::NAN, |p| p.1))).collect()
            })
            .collect();
        let h: Vec<&str> = header.iter().map(String::as_str).collect();
        out.csv(&format!("{name}_tabletop_efh.csv"), &h, rows)?;
        let fig = Figure::new(*title, "tabletop EFH, Eq. 16 (drag-free), landing distance from the lip", vec![chart]);
        out.svg(&format!("{name}_tabletop_efh.svg"), &fig.to_svg())?;
    }
    Ok(())
}

fn figs5_6(out: &Out, ev: &mut Evaluator) -> anyhow::Result<()> {
    use parkjump::analysis::approach::GridPoint;
    let study = ev.approach_study(15.0)?.clone();
    let study20 = ev.approach_study(20.0)?;
    let mut speed = Chart::new("(a) takeoff speed", "approach length L_A (m)", "takeoff speed (m/s)");
    let mut dist = Chart::new("(b) landing distance", "approach length L_A (m)", "landing distance x_J (m)").hline(
        9.1,
        "knuckle (D = 9.1 m)",
        Color::GREY,
    );
    let mut radial = Chart::new("(a) peak radial acceleration, μ = 0.04", "approach length L_A (m)", "peak v²/R (g)")
        .hline(2.0, "2 g USTPC limit", Color::CRITERION);
    let mut efh = Chart::new("(b) EFH at landing", "approach length L_A (m)", "EFH (m)").hline(
        1.5,
        format!("{} criterion", crate::units::limit_text(1.5, crate::units::EFH_DECIMALS)),
        Color::CRITERION,
    );
    let mut rows = Vec::new();
    for (j, curve) in study.curves.iter().enumerate() {
        let pts: Vec<_> = curve.grid.iter().filter_map(GridPoint::point).collect();
        let label = format!("μ = {:.2}", curve.friction);
        speed = speed.line(
            label.clone(),
            pts.iter().map(|p| (p.approach_length_m, p.takeoff_speed_m_s)).collect(),
            Color::palette(j),
        );
        dist = dist.line(
            label.clone(),
            pts.iter().map(|p| (p.approach_length_m, p.landing_x_m)).collect(),
            Color::palette(j),
        );
        efh = efh.line(label, pts.iter().map(|p| (p.approach_length_m, p.landing_efh_m)).collect(), Color::palette(j));
        for p in &pts {
            rows.push(vec![
                p.friction,
                p.approach_length_m,
                p.takeoff_speed_m_s,
                p.landing_x_m,
                p.landing_efh_m,
                p.peak_radial_accel_g,
            ]);
        }
    }
    for (j, (st, r)) in [(&study, 15.0), (study20, 20.0)].iter().enumerate() {
        let pts: Vec<_> = st.curves[0]
            .grid
            .iter()
            .filter_map(GridPoint::point)
            .map(|p| (p.approach_length_m, p.peak_radial_accel_g))
            .collect();
        radial = radial.line(format!("R = {r} m"), pts, Color::palette(j + 4));
    }
    out.csv(
        "fig5_6_approach.csv",
        &["friction", "approach_length_m", "takeoff_speed_m_s", "landing_x_m", "landing_efh_m", "peak_radial_accel_g"],
        rows,
    )?;
    let sub = "tabletop H = 1.5 m, D = 9.1 m, θL = 30°; θA = 15°, R = 15 m, θT = 20°, L_TO = 4 m; m = 75 kg, C_dA = 0.557 m², ρ = 0.90 kg/m³";
    out.svg(
        "fig5_takeoff_speed_landing.svg",
        &Figure::new("Fig. 5: takeoff speed and landing distance vs approach length", sub, vec![speed, dist]).to_svg(),
    )?;
    out.svg(
        "fig6_radial_efh.svg",
        &Figure::new("Fig. 6: transition acceleration and landing EFH vs approach length", sub, vec![radial, efh])
            .to_svg(),
    )
}

fn sec4(out: &Out, _ev: &mut Evaluator) -> anyhow::Result<()> {
    use parkjump::analysis::inversion::inversion;
    let rows: Vec<Vec<f64>> = (1..=30)
        .map(|i| i as f64 * 0.5)
        .map(|x| {
            let r = inversion(&setups::sec4_inversion_spec(x))
                .map(|v| (v.rotation_rad.to_degrees(), v.total_backward_angle_rad.to_degrees()))
                .unwrap_or((f64::NAN, f64::NAN));
            vec![x, r.0, r.1]
        })
        .collect();
    out.csv("sec4_inversion.csv", &["jump_distance_m", "rotation_deg", "total_backward_angle_deg"], rows.clone())?;
    let chart = Chart::new("", "jump distance x_L (m)", "angle (°)")
        .line("rotation in the air φ (Eq. 18)", rows.iter().map(|r| (r[0], r[1])).collect(), Color::palette(0))
        .line("total backward angle Φ (Eq. 19)", rows.iter().map(|r| (r[0], r[2])).collect(), Color::palette(1))
        .hline(90.0, "90°: landing on the back", Color::CRITERION);
    out.svg(
        "sec4_inversion.svg",
        &Figure::new(
            "Sec. IV: inversion by a curved takeoff",
            "R_TO = 8.1 m, v0 = 7.2 m/s, θT = θL = 31.5° (rigid rider)",
            vec![chart],
        )
        .to_svg(),
    )
}

fn fig10(out: &Out, ev: &mut Evaluator) -> anyhow::Result<()> {
    use parkjump::design::{constant_efh_surface, EfhSurfaceSpec, EfhTarget};
    use parkjump::motion::flight::{fly_drag_free, FlightOptions, Launch};
    let g = Conditions::default().gravity_m_s2;
    let mut charts = Vec::new();
    let mut rows = Vec::new();
    for theta in [10.0f64, 25.0] {
        let t = theta.to_radians();
        let d = ev.sec5_design(t)?;
        let (lx, ly) = d.lip_m;
        let ground = |x: f64| d.ground_y_m(lx + x) - ly;
        let v = d.design_speed_m_s;
        let mut chart = Chart::new(format!("(θT = {theta}°)"), "x from the lip (m)", "y (m)")
            .with_equal_aspect()
            .mark(0.0, 0.0, "lip");
        let gx: Vec<(f64, f64)> = (0..=50).map(|i| -5.0 + i as f64).map(|x| (x, ground(x))).collect();
        chart = chart.with(Series::line("parent slope (15°)", gx, Color(140, 90, 40)));
        // Ten members through points of the parent slope 20–38 m from the lip.
        for k in 0..10 {
            let xf = 20.0 + 2.0 * k as f64;
            let spec = EfhSurfaceSpec {
                takeoff_angle_rad: t,
                efh: EfhTarget::Constant(1.0),
                end_x_m: xf,
                end_y_m: ground(xf),
                forward_to_x_m: None,
                gravity_m_s2: g,
            };
            // The paper's own members: one that cannot be computed is an error, never a gap in the figure.
            let s = constant_efh_surface(&spec, &setups::tight_ode()).map_err(|e| {
                anyhow::anyhow!("Fig. 10: the member through x = {xf} m (θT = {theta}°) cannot be computed: {e}")
            })?;
            let x30 = s.x_where_angle_reaches(30f64.to_radians())?;
            let pts = s.points(0.25);
            for &(x, y) in &pts {
                rows.push(vec![theta, xf, x, y]);
            }
            let (a, b): (Vec<_>, Vec<_>) = pts.iter().partition(|p| x30.is_none_or(|x| p.0 <= x));
            chart =
                chart.with(Series::line(if k == 0 { "constant EFH 1.0 m surfaces" } else { "" }, a, Color::palette(0)));
            if !b.is_empty() {
                chart = chart.with(
                    Series::line(if k == 0 { "steeper than 30°" } else { "" }, b, Color::palette(0))
                        .dashed(Dash::Dashed),
                );
            }
        }
        // The design path: the drag-free flight at the design speed onto the parent slope.
        let slope = PiecewiseBuilder::new(0.0, ground(0.0), -setups::parent_pitch_rad()).line_to_x(100.0).build()?;
        let path = fly_drag_free(&Launch::from_lip(v, t), g, &slope, &FlightOptions::default())?;
        let pp: Vec<(f64, f64)> = path.samples(101).iter().map(|q| (q.position_m[0], q.position_m[1])).collect();
        chart =
            chart.with(Series::line(format!("design path, {v:.1} m/s"), pp, Color::palette(1)).dashed(Dash::Dotted));
        let chosen = d.efh_surface.points(0.25);
        chart = chart.with(Series::new(
            "chosen (cheapest) surface",
            chosen,
            parkjump_plot::Style::Line { color: Color::palette(3), width: 3.0, dash: Dash::Solid },
        ));
        charts.push(chart);
    }
    out.csv("fig10_efh_surfaces.csv", &["takeoff_deg", "boundary_x_m", "x_m", "y_m"], rows)?;
    let fig = Figure::new(
        "Fig. 10: constant-EFH surfaces (h = 1.0 m) on a 15° parent slope",
        "members through points of the parent slope; the cheapest member meets the design path at the 30° limit or at the slope",
        charts,
    );
    out.svg("fig10_efh_surfaces.svg", &fig.to_svg())
}

fn fig11(out: &Out, ev: &mut Evaluator) -> anyhow::Result<()> {
    use parkjump::design::compare::TabletopSpec;
    use parkjump::surfaces::{Profile, Tabletop};
    let paper::Fig11 { design: d, comparison: cmp, with_drag: drag } = ev.fig11()?;
    let rows: Vec<Vec<f64>> =
        cmp.rows.iter().map(|r| vec![r.x_from_lip_m, r.efh_constant_m.unwrap_or(f64::NAN), r.efh_tabletop_m]).collect();
    out.csv("fig11_constant_vs_tabletop.csv", &["x_from_lip_m", "efh_constant_m", "efh_tabletop_m"], rows)?;
    let (lx, ly) = d.lip_m;
    let xs: Vec<f64> = (0..=400).map(|i| -10.0 + 45.0 * i as f64 / 400.0).collect();
    let pitch = cmp.tabletop_landing_pitch_rad;
    let spec = TabletopSpec::default();
    let tabletop = Tabletop {
        lip_height_m: spec.lip_height_m,
        deck_m: spec.deck_m,
        landing_pitch_rad: pitch,
        landing_length_x_m: cmp.design_path_ground_x_m - spec.deck_m,
    }
    .profile()?;
    let top = Chart::new("(a) surfaces", "x from the lip (m)", "y (m)")
        .with(Series::line(
            "parent slope",
            xs.iter().map(|&x| (x, d.ground_y_m(lx + x) - ly)).collect(),
            Color(140, 90, 40),
        ))
        .line(
            "constant EFH (h = 1 m)",
            xs.iter().filter(|&&x| x >= 0.0).map(|&x| (x, d.landing_from_lip.height_m(x))).collect(),
            Color::palette(0),
        )
        .line(
            format!("tabletop (landing {:.1}°)", pitch.to_degrees()),
            xs.iter()
                .filter(|&&x| (0.0..=cmp.design_path_ground_x_m).contains(&x))
                .map(|&x| (x, tabletop.height_m(x)))
                .collect(),
            Color::palette(3),
        )
        .with_equal_aspect();
    let bottom = Chart::new("(b) EFH", "landing x from the lip (m)", "EFH (m)")
        .line(
            "constant EFH, no drag",
            cmp.rows.iter().map(|r| (r.x_from_lip_m, r.efh_constant_m.unwrap_or(f64::NAN))).collect(),
            Color::palette(0),
        )
        .with(
            Series::line(
                "constant EFH, with drag",
                drag.stations.iter().map(|s| (s.x_m, s.efh_m.unwrap_or(f64::NAN))).collect(),
                Color::palette(0),
            )
            .dashed(Dash::Dashed),
        )
        .line(
            "tabletop, no drag",
            cmp.rows.iter().map(|r| (r.x_from_lip_m, r.efh_tabletop_m)).collect(),
            Color::palette(3),
        )
        .hline(
            1.5,
            format!("{} criterion", crate::units::limit_text(1.5, crate::units::EFH_DECIMALS)),
            Color::CRITERION,
        );
    out.svg(
        "fig11_constant_vs_tabletop.svg",
        &Figure::new(
            "Fig. 11: constant-EFH jump vs tabletop, θT = 13°, design speed 15 m/s",
            "tabletop H = 1.5 m, D = 30 ft; 15° parent slope; 100 m approach",
            vec![top, bottom],
        )
        .to_svg(),
    )
}
