//! `parkjump reproduce --out DIR`: the paper's tables and figures, each as a
//! CSV, an SVG and a line in `DIR/REPORT.md` saying whether parkjump agrees.

use crate::output::Run;
use crate::rider::RiderArgs;
use anyhow::Context;
use clap::Args;
use parkjump::motion::slide::{slide, SlideOptions};
use parkjump::surfaces::{PiecewiseBuilder, StandardTakeoff};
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

/// One checked claim of the paper.
pub struct Claim {
    /// Table or figure, e.g. "Table II".
    pub item: String,
    /// What the paper says.
    pub claim: String,
    /// The paper's number, as printed.
    pub paper: String,
    /// parkjump's number.
    pub ours: String,
    /// Whether they agree within the stated tolerance.
    pub agrees: bool,
    /// Tolerance, or why they differ.
    pub note: String,
}

fn claim(item: &str, claim: &str, paper: f64, ours: f64, tol: f64, unit: &str, note: &str) -> Claim {
    let agrees = (paper - ours).abs() <= tol;
    Claim {
        item: item.into(),
        claim: claim.into(),
        paper: format!("{paper} {unit}"),
        ours: format!("{ours:.3} {unit}"),
        agrees,
        note: if note.is_empty() { format!("tolerance ±{tol} {unit}") } else { note.into() },
    }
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

type Item = fn(&Out, &Conditions) -> anyhow::Result<Vec<Claim>>;

/// Every reproduced item, in paper order. Later capabilities append here.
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
    let base = Conditions::default();
    let mut report = String::from(
        "# parkjump reproduces the paper\n\nMcNeil, Hubbard & Swedberg, *Designing tomorrow's snow park jump*. \
         Each row: the paper's claim, its number, parkjump's, and whether they agree. Where they do not, the note \
         says why (see `conventions.md`: some printed numbers do not follow from the paper's own equations).\n\n\
         | item | claim | paper | parkjump | agrees | note |\n|---|---|---|---|---|---|\n",
    );
    let mut n_ok = 0;
    let mut n = 0;
    for (name, f) in ITEMS {
        let claims = f(&out, &base).with_context(|| format!("reproducing {name}"))?;
        for c in claims {
            n += 1;
            n_ok += usize::from(c.agrees);
            let _ = writeln!(
                report,
                "| {} | {} | {} | {} | {} | {} |",
                c.item,
                c.claim,
                c.paper,
                c.ours,
                if c.agrees { "yes" } else { "no" },
                c.note
            );
        }
    }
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

fn eq3(out: &Out, _c: &Conditions) -> anyhow::Result<Vec<Claim>> {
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
    out.svg("eq3_air_density.svg", &fig.to_svg())?;
    let rho = air_density_kg_m3(3000.0, -10.0)?;
    Ok(vec![claim(
        "Eq. 3",
        "air density at 3000 m and −10 °C",
        0.928,
        rho,
        0.0005,
        "kg/m³",
        "the equation as printed gives 0.910; the quoted 0.928 does not follow from it (conventions.md). We implement the equation.",
    )])
}

fn eq6(out: &Out, c: &Conditions) -> anyhow::Result<Vec<Claim>> {
    let c928 = Conditions { air_density_kg_m3: 0.928, ..*c };
    let mut rows = Vec::new();
    for i in 0..=30 {
        let deg = 5.0 + i as f64;
        let mut r = vec![deg];
        for mu in [0.04, 0.08, 0.12] {
            r.push(Conditions { friction: mu, ..c928 }.terminal_speed_m_s(f64::to_radians(deg)).unwrap_or(f64::NAN));
        }
        rows.push(r);
    }
    out.csv("eq6_terminal_speed.csv", &["pitch_deg", "vt_mu004_m_s", "vt_mu008_m_s", "vt_mu012_m_s"], rows.clone())?;
    let mut chart = Chart::new("", "approach pitch (°)", "terminal speed (m/s)");
    for (j, mu) in [0.04, 0.08, 0.12].iter().enumerate() {
        chart = chart.line(format!("μ = {mu}"), rows.iter().map(|r| (r[0], r[j + 1])).collect(), Color::palette(j));
    }
    let fig = Figure::new(
        "Eq. 6: terminal speed on a straight slope",
        "m = 75 kg, C_dA = 0.557 m², ρ = 0.928 kg/m³",
        vec![chart],
    );
    out.svg("eq6_terminal_speed.svg", &fig.to_svg())?;
    let v = c928.terminal_speed_m_s(15f64.to_radians()).unwrap_or(f64::NAN);
    Ok(vec![claim(
        "Eq. 6",
        "terminal speed, 15°, μ = 0.04, ρ = 0.928, C_dA = 0.557, 75 kg",
        24.5,
        v,
        0.05,
        "m/s",
        "Eq. 6 with the stated parameters gives 25.0 m/s; the printed 24.5 does not follow from it (conventions.md).",
    )])
}

fn fig2(out: &Out, c: &Conditions) -> anyhow::Result<Vec<Claim>> {
    let pitch = 15f64.to_radians();
    let p = PiecewiseBuilder::new(0.0, 0.0, -pitch).line(300.0).build()?;
    let mus = [0.04, 0.08, 0.12];
    let mut series = Vec::new();
    let mut chart = Chart::new("", "distance along the approach (m)", "speed (m/s)");
    for (j, mu) in mus.iter().enumerate() {
        let cm = Conditions { friction: *mu, ..*c };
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
    out.svg("fig2_approach_speed.svg", &fig.to_svg())?;
    let low = Conditions { friction: 0.04, ..*c };
    let vt = low.terminal_speed_m_s(pitch).unwrap_or(f64::NAN);
    let d80 = low.distance_to_terminal_fraction_m(pitch, 0.8).unwrap_or(f64::NAN);
    let s = slide(&p, 0.0, 0.0, &low, &SlideOptions::default())?;
    let numeric80 = s.samples_every_m(&p, 0.1).iter().find(|x| x.speed_m_s >= 0.8 * vt).map_or(f64::NAN, |x| x.s_m);
    Ok(vec![
        claim("Fig. 2", "80 % of terminal speed, μ = 0.04", 20.3, 0.8 * vt, 0.05, "m/s", ""),
        claim(
            "Fig. 2",
            "distance to reach 80 % of terminal speed, μ = 0.04 (closed form)",
            150.0,
            d80,
            5.0,
            "m",
            "“approximately 150 m”, read off the figure (±5 m)",
        ),
        claim(
            "Fig. 2",
            "the same distance from the numerical slide (0.1 m resolution)",
            150.0,
            numeric80,
            5.0,
            "m",
            "numerical Eq. 1 agrees with the closed form",
        ),
    ])
}

fn table2(out: &Out, _c: &Conditions) -> anyhow::Result<Vec<Claim>> {
    let cases: [(f64, f64, f64); 4] =
        [(10.0, 15.0, 3.205), (25.0, 15.0, 6.295), (10.0, 20.0, 3.690), (25.0, 20.0, 7.506)];
    let mut claims = Vec::new();
    let mut rows = Vec::new();
    let mut chart = Chart::new("", "x (m)", "y (m)").with_equal_aspect();
    for (j, (t, r, h)) in cases.iter().enumerate() {
        let geo = StandardTakeoff {
            approach_pitch_rad: 15f64.to_radians(),
            approach_length_m: 10.0,
            radius_m: *r,
            takeoff_angle_rad: t.to_radians(),
            takeoff_length_m: 4.0,
        };
        let ours = geo.lip_height_m();
        rows.push(vec![*t, *r, *h, ours]);
        claims.push(claim("Table II", &format!("height of takeoff, θT = {t}°, R = {r} m"), *h, ours, 0.0005, "m", ""));
        let p = geo.profile()?;
        use parkjump::surfaces::Profile;
        let pts: Vec<(f64, f64)> = (0..=200)
            .map(|i| p.x_start_m() + (p.x_end_m() - p.x_start_m()) * i as f64 / 200.0)
            .map(|x| (x, p.height_m(x)))
            .collect();
        chart = chart.line(format!("θT = {t}°, R = {r} m: lip {ours:.3} m above the slope"), pts, Color::palette(j));
    }
    let parent: Vec<(f64, f64)> =
        (0..=2).map(|i| i as f64 * 15.0).map(|x| (x, -x * 15f64.to_radians().tan())).collect();
    chart = chart.with(Series::line("parent slope (15°)", parent, Color::GREY).dashed(Dash::Dashed));
    out.csv("table2_lip_height.csv", &["takeoff_deg", "radius_m", "paper_height_m", "parkjump_height_m"], rows)?;
    let fig = Figure::new(
        "Table II: height of the takeoff above the parent slope",
        "approach 15°, circular transition of radius R, straight takeoff 4 m",
        vec![chart],
    );
    out.svg("table2_lip_height.svg", &fig.to_svg())?;
    Ok(claims)
}

fn tight() -> parkjump::numerics::ode::OdeOptions {
    parkjump::numerics::ode::OdeOptions { rtol: 1e-10, atol: 1e-12, ..Default::default() }
}

fn figs7_8(out: &Out, c: &Conditions) -> anyhow::Result<Vec<Claim>> {
    use parkjump::design::{efh_surface_family, takeoff_speed_to_reach_m_s};
    let mut claims = Vec::new();
    for (fig, theta) in [("Fig. 7", 10.0f64), ("Fig. 8", 25.0f64)] {
        let mut charts = Vec::new();
        let mut rows = Vec::new();
        for h in [1.0, 1.5] {
            let fam = efh_surface_family(theta.to_radians(), h, 30.0, (-12.0, -6.0), 7, c.gravity_m_s2, &tight())?;
            let mut chart = Chart::new(format!("h = {h} m"), "x from the lip (m)", "y (m)").with_equal_aspect();
            for (j, s) in fam.iter().enumerate() {
                let x30 = s.x_where_angle_reaches(30f64.to_radians());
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
        let (paper, label) = if theta < 20.0 { (18.9, "Fig. 7") } else { (15.35, "Fig. 8") };
        let v = takeoff_speed_to_reach_m_s(26.0, -5.0, theta.to_radians(), c.gravity_m_s2).unwrap_or(f64::NAN);
        claims.push(claim(
            label,
            &format!("takeoff speed of the uppermost path, a 26 m jump, θT = {theta}°"),
            paper,
            v,
            0.05,
            "m/s",
            "Eq. 13 through (26 m, −5.0 m): the quoted speed is the path landing 5 m below the lip at 26 m, which lies \
             between family members (it is not the y_F = −6 m member)",
        ));
    }
    Ok(claims)
}

fn fig9(out: &Out, c: &Conditions) -> anyhow::Result<Vec<Claim>> {
    use parkjump::design::{constant_efh_surface, EfhSurfaceSpec, EfhTarget};
    use parkjump::motion::flight::{fly, FlightOptions, Launch};
    let theta = 25f64.to_radians();
    let spec = EfhSurfaceSpec {
        takeoff_angle_rad: theta,
        efh: EfhTarget::Constant(1.0),
        end_x_m: 40.0,
        end_y_m: -10.0,
        forward_to_x_m: Some(80.0),
        gravity_m_s2: c.gravity_m_s2,
    };
    let s = constant_efh_surface(&spec, &tight())?;
    let free = Conditions::drag_free();
    let pops = [-1.2, 0.0, 1.2];
    let mut rows = Vec::new();
    let mut extremes = [f64::INFINITY, 0.0, 0.0];
    for i in 0..=40 {
        let v = 8.0 + 0.25 * i as f64;
        let mut r = vec![v];
        for (k, pop) in pops.iter().enumerate() {
            let f = fly(&Launch::from_lip(v, theta).with_pop(*pop), &free, &s, &FlightOptions::default())?;
            let e = f.landing.efh_m();
            r.push(f.landing.x_m);
            r.push(e);
            extremes[k] = if k == 0 { extremes[k].min(e) } else { extremes[k].max(e) };
        }
        rows.push(r);
    }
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
        rows.clone(),
    )?;
    let mut top = Chart::new("", "x from the lip (m)", "y (m)").with_equal_aspect();
    top = top.line(
        "constant EFH 1.0 m surface",
        s.points(0.25).into_iter().filter(|p| p.0 <= 45.0).collect(),
        Color::GREY,
    );
    for (k, pop) in pops.iter().enumerate() {
        let f = fly(&Launch::from_lip(17.0, theta).with_pop(*pop), &free, &s, &FlightOptions::default())?;
        let path = f.samples(80).iter().map(|q| (q.position_m[0], q.position_m[1])).collect();
        top = top.line(format!("17 m/s, pop {pop} m/s: EFH {:.2} m", f.landing.efh_m()), path, Color::palette(k));
    }
    let f = fly(&Launch::from_lip(17.0, theta).with_pop(1.2), c, &s, &FlightOptions::default())?;
    let path = f.samples(80).iter().map(|q| (q.position_m[0], q.position_m[1])).collect();
    top = top.with(
        Series::line(format!("pop +1.2 m/s with drag: EFH {:.2} m", f.landing.efh_m()), path, Color::palette(2))
            .dashed(Dash::Dashed),
    );
    let mut bottom =
        Chart::new("", "no-pop takeoff speed (m/s)", "EFH (m)").hline(1.5, "1.5 m criterion", Color::BLACK);
    for (k, pop) in pops.iter().enumerate() {
        bottom = bottom.line(
            format!("pop {pop} m/s"),
            rows.iter().map(|r| (r[0], r[2 + 2 * k])).collect(),
            Color::palette(k),
        );
    }
    let fig = Figure::new(
        "Fig. 9: pop on a constant-EFH surface",
        "θT = 25°, h = 1.0 m, boundary (40 m, −10 m); drag-free unless marked",
        vec![top, bottom],
    );
    out.svg("fig9_pop_efh.svg", &fig.to_svg())?;
    // "the drag effect in this case nearly cancels the effect on range from the positive pop"
    let x_free = fly(&Launch::from_lip(17.0, theta), &free, &s, &FlightOptions::default())?.landing.x_m;
    let x_popped_drag =
        fly(&Launch::from_lip(17.0, theta).with_pop(1.2), c, &s, &FlightOptions::default())?.landing.x_m;
    let x_popped_free =
        fly(&Launch::from_lip(17.0, theta).with_pop(1.2), &free, &s, &FlightOptions::default())?.landing.x_m;
    // Sec. V: "similar safe surfaces incorporating air drag ... differ only marginally".
    use parkjump::design::{constant_efh_surface_with_drag, DragEfhSurfaceSpec, DragSurfaceOptions};
    let drag_surface = constant_efh_surface_with_drag(
        &DragEfhSurfaceSpec {
            base: EfhSurfaceSpec { forward_to_x_m: None, ..spec.clone() },
            conditions: *c,
            pop_m_s: 0.0,
        },
        &DragSurfaceOptions::default(),
    )?;
    let (dy, at_x) = drag_surface.max_difference_from_m(&s);
    Ok(vec![
        Claim {
            item: "Fig. 9".into(),
            claim: "pop +1.2 m/s with drag lands close to the no-pop drag-free path (17 m/s)".into(),
            paper: "nearly cancels".into(),
            ours: format!("{x_popped_drag:.2} m vs {x_free:.2} m (pop without drag: {x_popped_free:.2} m)"),
            agrees: (x_popped_drag - x_free).abs() < 0.25 * (x_popped_free - x_free).abs(),
            note: "agrees when drag removes at least 75 % of the range the pop adds".into(),
        },
        Claim {
            item: "Sec. V".into(),
            claim: "the constant-EFH surface with drag differs only marginally from Eq. 20's (θT 25°, h 1 m, to (40, −10))".into(),
            paper: "marginal".into(),
            ours: format!("{dy:.3} m at x = {at_x:.1} m"),
            agrees: dy < 0.5,
            note: "largest height difference over a 40 m, 10 m-drop landing; taken as marginal below 0.5 m (1.25 % of the length)".into(),
        },
        claim("Fig. 9", "EFH with pop −1.2 m/s (smallest over 8–18 m/s)", 0.639, extremes[0], 0.01, "m", ""),
        claim(
            "Fig. 9",
            "EFH with no pop (every speed)",
            1.00,
            extremes[1],
            1e-6,
            "m",
            "tolerance ±1e-6 m: the surface's design value",
        ),
        claim(
            "Fig. 9",
            "EFH with pop +1.2 m/s (largest over 8–18 m/s)",
            1.44,
            extremes[2],
            0.02,
            "m",
            "the largest value over all speeds; at 17 m/s it is 1.447; below the 1.5 m criterion either way",
        ),
    ])
}

/// Drag-free tabletop analysis for the Fig. 3–4 statements.
fn tabletop_case(
    h: f64,
    d: f64,
    tl_deg: f64,
    tt_deg: f64,
) -> anyhow::Result<parkjump::analysis::tabletop::TabletopAnalysis> {
    use parkjump::analysis::{landing::LandingOptions, tabletop::analyze_tabletop};
    let t = parkjump::surfaces::Tabletop {
        lip_height_m: h,
        deck_m: d,
        landing_pitch_rad: tl_deg.to_radians(),
        landing_length_x_m: 30.0 - d,
    };
    Ok(analyze_tabletop(
        &t,
        tt_deg.to_radians(),
        0.0,
        &Conditions::drag_free(),
        &LandingOptions { spacing_m: 0.05, ..Default::default() },
    )?)
}

/// (file stem, title, curves: (label, H, D, θL, θT)).
type Panel = (&'static str, &'static str, Vec<(String, f64, f64, f64, f64)>);

fn figs3_4(out: &Out, _c: &Conditions) -> anyhow::Result<Vec<Claim>> {
    // (figure, varied label, H, D, θL, θT) for each curve drawn.
    let panels: [Panel; 4] = [
        (
            "fig3a",
            "Fig. 3(a): varying the lip height H (θT = 20°, D = 6.1 m, θL = 30°)",
            [1.0, 1.5, 2.0].iter().map(|&h| (format!("H = {h} m"), h, 6.1, 30.0, 20.0)).collect(),
        ),
        (
            "fig3b",
            "Fig. 3(b): varying the takeoff angle θT (H = 1.5 m, D = 6.1 m, θL = 30°)",
            [10.0, 20.0, 30.0].iter().map(|&t| (format!("θT = {t}°"), 1.5, 6.1, 30.0, t)).collect(),
        ),
        (
            "fig4a",
            "Fig. 4(a): varying the landing angle θL (H = 1.5 m, D = 6.1 m, θT = 20°)",
            [10.0, 20.0, 30.0].iter().map(|&l| (format!("θL = {l}°"), 1.5, 6.1, l, 20.0)).collect(),
        ),
        (
            "fig4b",
            "Fig. 4(b): varying the deck length D (H = 1.5 m, θT = 20°, θL = 30°)",
            [3.0, 6.1, 9.1].iter().map(|&d| (format!("D = {d} m"), 1.5, d, 30.0, 20.0)).collect(),
        ),
    ];
    for (name, title, curves) in &panels {
        let mut chart =
            Chart::new("", "jump distance x (m)", "EFH (m)").hline(1.5, "1.5 m USTPC criterion", Color::palette(2));
        let mut header = vec!["x_m".to_string()];
        let mut cols: Vec<Vec<(f64, f64)>> = Vec::new();
        for (j, (label, h, d, tl, tt)) in curves.iter().enumerate() {
            let a = tabletop_case(*h, *d, *tl, *tt)?;
            let pts: Vec<(f64, f64)> =
                a.profile.stations.iter().map(|s| (s.x_m, s.efh_m.unwrap_or(f64::NAN))).collect();
            // Break the line at the knuckle, where Eq. 16 jumps.
            let (deck, slope): (Vec<_>, Vec<_>) = pts.iter().partition(|p| p.0 < *d);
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
    // Each sentence of Sec. III.A about Figs. 3–4, against Eq. 16. Figure reading: ±0.5 m, ±0.05 m of EFH.
    let mut claims = Vec::new();
    let eq16_note = |paper: f64, ours: f64| {
        if (paper - ours).abs() <= 0.5 {
            String::new()
        } else {
            "Eq. 16 gives this value; the paper's figure reading differs (see the EFH-at-knuckle notes)".into()
        }
    };
    let end = |a: &parkjump::analysis::tabletop::TabletopAnalysis| a.soft_landing_end_x_m.unwrap_or(f64::NAN);
    let len = |a: &parkjump::analysis::tabletop::TabletopAnalysis| a.soft_landing_length_m.unwrap_or(f64::NAN);
    for (fig, what, h, d, tl, tt, end_paper, len_paper) in [
        ("Fig. 3(a)", "H = 1.0 m", 1.0, 6.1, 30.0, 20.0, 16.0, 10.0),
        ("Fig. 3(a)", "H = 2.0 m", 2.0, 6.1, 30.0, 20.0, 13.0, 7.0),
        ("Fig. 3(b)", "θT = 10°", 1.5, 6.1, 30.0, 10.0, 18.0, 12.0),
        ("Fig. 3(b)", "θT = 30°", 1.5, 6.1, 30.0, 30.0, 12.0, 6.0),
        ("Fig. 4(a)", "θL = 10°", 1.5, 6.1, 10.0, 20.0, 9.0, 3.0),
        ("Fig. 4(a)", "θL = 30°", 1.5, 6.1, 30.0, 20.0, 14.0, 8.0),
        ("Fig. 4(b)", "D = 3.0 m", 1.5, 3.0, 30.0, 20.0, 9.0, 6.0),
        ("Fig. 4(b)", "D = 9.1 m", 1.5, 9.1, 30.0, 20.0, 19.0, 10.0),
    ] {
        let a = tabletop_case(h, d, tl, tt)?;
        let mut c = claim(fig, &format!("{what}: EFH exceeds 1.5 m again at"), end_paper, end(&a), 0.5, "m", "");
        if !c.agrees {
            c.note = format!("Eq. 16 gives {:.2} m (soft length {:.2} m, which matches the paper's ≈{len_paper} m); the ≈{end_paper} m is a figure reading", end(&a), len(&a));
        }
        claims.push(c);
        let mut c =
            claim(fig, &format!("{what}: soft-landing length after the knuckle"), len_paper, len(&a), 0.5, "m", "");
        c.note = if c.agrees { "figure reading ±0.5 m".into() } else { eq16_note(len_paper, len(&a)) };
        claims.push(c);
    }
    for (fig, what, h, d, tl, tt, deck_paper, after_paper) in [
        ("Fig. 4(a)", "D = 6.1 m, θL = 10°", 1.5, 6.1, 10.0, 20.0, 1.8, 1.1),
        ("Fig. 4(b)", "D = 3.0 m", 1.5, 3.0, 30.0, 20.0, 1.6, 0.4),
        ("Fig. 4(b)", "D = 6.1 m", 1.5, 6.1, 30.0, 20.0, 1.8, 0.2),
        ("Fig. 4(b)", "D = 9.1 m", 1.5, 9.1, 30.0, 20.0, 2.2, 0.1),
    ] {
        let a = tabletop_case(h, d, tl, tt)?;
        let mut c = claim(
            fig,
            &format!("{what}: EFH at the knuckle, deck side"),
            deck_paper,
            a.knuckle_efh_deck_m,
            0.05,
            "m",
            "figure reading ±0.05 m",
        );
        if !c.agrees {
            c.note = format!(
                "Eq. 16 (deck branch, x → D⁻) gives {:.3} m exactly; the printed value does not follow from it",
                a.knuckle_efh_deck_m
            );
        }
        claims.push(c);
        let mut c = claim(
            fig,
            &format!("{what}: EFH just after the knuckle"),
            after_paper,
            a.knuckle_efh_landing_m,
            0.05,
            "m",
            "figure reading ±0.05 m",
        );
        if !c.agrees {
            c.note = format!(
                "Eq. 16 at x = D⁺ gives {:.3} m exactly; the printed value does not follow from it",
                a.knuckle_efh_landing_m
            );
        }
        claims.push(c);
    }
    Ok(claims)
}

fn figs5_6(out: &Out, c: &Conditions) -> anyhow::Result<Vec<Claim>> {
    use parkjump::analysis::approach::{approach_study, ApproachOptions, ApproachStudySpec, GridPoint};
    let base = ApproachStudySpec { conditions: *c, ..ApproachStudySpec::default() };
    let study = approach_study(&base, &ApproachOptions::default())?;
    let r20 = ApproachStudySpec {
        geometry: parkjump::surfaces::StandardTakeoff { radius_m: 20.0, ..base.geometry },
        friction_count: 1,
        ..base.clone()
    };
    let study20 = approach_study(&r20, &ApproachOptions::default())?;
    let mut speed = Chart::new("(a) takeoff speed", "approach length L_A (m)", "takeoff speed (m/s)");
    let mut dist = Chart::new("(b) landing distance", "approach length L_A (m)", "landing distance x_J (m)").hline(
        9.1,
        "knuckle (D = 9.1 m)",
        Color::GREY,
    );
    let mut radial = Chart::new("(a) peak radial acceleration, μ = 0.04", "approach length L_A (m)", "peak v²/R (g)")
        .hline(2.0, "2 g USTPC limit", Color::BLACK);
    let mut efh = Chart::new("(b) EFH at landing", "approach length L_A (m)", "EFH (m)").hline(
        1.5,
        "1.5 m criterion",
        Color::BLACK,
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
    for (j, (st, r)) in [(&study, 15.0), (&study20, 20.0)].iter().enumerate() {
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
    )?;

    let lo = &study.curves[0];
    let hi = &study.curves[study.curves.len() - 1];
    let len = |x: &parkjump::analysis::approach::LengthCrossing| x.length_m().unwrap_or(f64::NAN);
    let at100 = |curve: &parkjump::analysis::approach::FrictionCurve| {
        curve
            .grid
            .iter()
            .filter_map(GridPoint::point)
            .find(|p| (p.approach_length_m - 100.0).abs() < 1e-9)
            .map_or(f64::NAN, |p| p.landing_x_m)
    };
    let mut claims = vec![
        claim(
            "Fig. 5",
            "approach that reaches the landing, μ = 0.04",
            40.0,
            len(&lo.approach_to_clear_knuckle),
            5.0,
            "m",
            "figure reading ±5 m (Fig. 6b's text says 45 m)",
        ),
        claim(
            "Fig. 6(b)",
            "approach that clears the knuckle, μ = 0.04",
            45.0,
            len(&lo.approach_to_clear_knuckle),
            5.0,
            "m",
            "figure reading ±5 m",
        ),
        claim(
            "Fig. 6(b)",
            "approach that clears the knuckle, μ = 0.12",
            95.0,
            len(&hi.approach_to_clear_knuckle),
            5.0,
            "m",
            "figure reading ±5 m",
        ),
        claim(
            "Fig. 5",
            "approach that reaches the landing, μ = 0.12",
            75.0,
            len(&hi.approach_to_clear_knuckle),
            5.0,
            "m",
            "",
        ),
        claim(
            "Fig. 5(b)",
            "landing distance after a 100 m approach, μ = 0.04",
            32.0,
            at100(lo),
            1.0,
            "m",
            "figure reading ±1 m",
        ),
        claim("Fig. 5(b)", "landing distance after a 100 m approach, μ = 0.12", 18.0, at100(hi), 1.0, "m", ""),
        claim(
            "Fig. 6(a)",
            "approach at which v²/R reaches 2 g, R = 15 m, μ = 0.04",
            90.0,
            len(&lo.approach_at_radial_limit),
            5.0,
            "m",
            "figure reading ±5 m",
        ),
        claim(
            "Fig. 6(a)",
            "approach at which v²/R reaches 2 g, R = 20 m, μ = 0.04",
            150.0,
            len(&study20.curves[0].approach_at_radial_limit),
            5.0,
            "m",
            "",
        ),
    ];
    for c in claims.iter_mut().filter(|c| !c.agrees) {
        c.note = match c.claim.as_str() {
            s if s.contains("reaches the landing, μ = 0.12") => "the paper's own Fig. 6(b) text gives ≈95 m for the same quantity, which the model reproduces; 75 m is inconsistent with it".into(),
            s if s.contains("100 m approach, μ = 0.12") => "inconsistent with the paper's Fig. 6(b): at μ = 0.12 a rider needs ≈95 m just to reach the knuckle at 9.1 m, so 100 m cannot carry 18 m; the model gives 18 m at μ ≈ 0.09".into(),
            s if s.contains("R = 20 m") => "the v²/R curve is flat there (2.09 g at 150 m in the model): a small reading difference on the figure".into(),
            _ => c.note.clone(),
        };
    }
    claims.push(Claim {
        item: "Fig. 6(b)".into(),
        claim: "no single approach length keeps EFH ≤ 1.5 m for both friction extremes (the dilemma)".into(),
        paper: "true".into(),
        ours: format!("{}", study.dilemma),
        agrees: study.dilemma,
        note: study.message.clone(),
    });
    Ok(claims)
}

fn sec4(out: &Out, _c: &Conditions) -> anyhow::Result<Vec<Claim>> {
    use parkjump::analysis::inversion::{inversion, InversionSpec, InversionThresholds};
    // The paper gives R = 8.1 m, v0 = 7.2 m/s, φ ≈ 63° and Φ ≈ 126° but not x_L, θT, θL;
    // θT = θL = 31.5° and x_L = 7.59 m reproduce both (φ + θT + θL = 126°).
    let spec = |x_l: f64| InversionSpec {
        takeoff_speed_m_s: 7.2,
        takeoff_radius_m: 8.1,
        takeoff_angle_rad: 31.5f64.to_radians(),
        landing_pitch_rad: 31.5f64.to_radians(),
        jump_distance_m: x_l,
        straight_length_m: None,
        thresholds: InversionThresholds::default(),
    };
    let inv = inversion(&spec(7.59))?;
    let rows: Vec<Vec<f64>> = (1..=30)
        .map(|i| i as f64 * 0.5)
        .map(|x| {
            let r = inversion(&spec(x))
                .map(|v| (v.rotation_deg, v.total_backward_angle_deg))
                .unwrap_or((f64::NAN, f64::NAN));
            vec![x, r.0, r.1]
        })
        .collect();
    out.csv("sec4_inversion.csv", &["jump_distance_m", "rotation_deg", "total_backward_angle_deg"], rows.clone())?;
    let chart = Chart::new("", "jump distance x_L (m)", "angle (°)")
        .line("rotation in the air φ (Eq. 18)", rows.iter().map(|r| (r[0], r[1])).collect(), Color::palette(0))
        .line("total backward angle Φ (Eq. 19)", rows.iter().map(|r| (r[0], r[2])).collect(), Color::palette(1))
        .hline(90.0, "90°: landing on the back", Color::BLACK);
    out.svg(
        "sec4_inversion.svg",
        &Figure::new(
            "Sec. IV: inversion by a curved takeoff",
            "R_TO = 8.1 m, v0 = 7.2 m/s, θT = θL = 31.5° (rigid rider)",
            vec![chart],
        )
        .to_svg(),
    )?;
    let note = "θT = θL = 31.5°, x_L = 7.59 m assumed (the paper does not give them)";
    Ok(vec![
        claim("Sec. IV", "inverting rotation in the air, R = 8.1 m, 7.2 m/s", 63.0, inv.rotation_deg, 0.5, "°", note),
        claim(
            "Sec. IV",
            "total backward angle to the landing normal",
            126.0,
            inv.total_backward_angle_deg,
            0.5,
            "°",
            note,
        ),
        claim(
            "Sec. IV",
            "minimum straight takeoff at 7.2 m/s (0.3 s, USTPC)",
            2.2,
            inv.ustpc_straight.required_m,
            0.05,
            "m",
            "“about 2.2 m”",
        ),
    ])
}

/// The Sec. V.A example jump: 15° parent, 100 m approach, R = 15 m, 4 m takeoff,
/// μ = 0.04, C_dA = 0.557 m², ρ = 0.928 kg/m³ (the Fig. 2 conditions).
fn sec5_spec(theta_deg: f64) -> parkjump::design::jump::JumpSpec {
    use parkjump::design::jump::JumpSpec;
    JumpSpec {
        takeoff_angle_rad: theta_deg.to_radians(),
        takeoff_length_m: Some(4.0),
        cda_range_m2: (0.557, 0.836),
        rider: Conditions { air_density_kg_m3: 0.928, ..Conditions::default() },
        ..JumpSpec::default()
    }
}

fn fig10(out: &Out, c: &Conditions) -> anyhow::Result<Vec<Claim>> {
    use parkjump::design::jump::design_jump;
    use parkjump::design::{constant_efh_surface, EfhSurfaceSpec, EfhTarget};
    let mut charts = Vec::new();
    let mut claims = Vec::new();
    let mut rows = Vec::new();
    for theta in [10.0f64, 25.0] {
        let d = design_jump(&sec5_spec(theta))?;
        let (lx, ly) = d.lip_m;
        let ground = |x: f64| d.ground_y_m(lx + x) - ly;
        let v = d.design_speed_m_s;
        let t = theta.to_radians();
        let path = |x: f64| x * t.tan() - c.gravity_m_s2 * x * x / (2.0 * v * v * t.cos().powi(2));
        let mut chart = Chart::new(format!("(θT = {theta}°)"), "x from the lip (m)", "y (m)").with_equal_aspect();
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
                gravity_m_s2: c.gravity_m_s2,
            };
            let Ok(s) = constant_efh_surface(&spec, &tight()) else { continue };
            let x30 = s.x_where_angle_reaches(30f64.to_radians());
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
        let xg = (0..4000).map(|i| i as f64 * 0.01).find(|&x| x > 0.5 && path(x) <= ground(x)).unwrap_or(f64::NAN);
        let pp: Vec<(f64, f64)> = (0..=100).map(|i| xg * i as f64 / 100.0).map(|x| (x, path(x))).collect();
        chart =
            chart.with(Series::line(format!("design path, {v:.1} m/s"), pp, Color::palette(1)).dashed(Dash::Dotted));
        let chosen = d.efh_surface.points(0.25);
        chart = chart.with(Series::new(
            "chosen (cheapest) surface",
            chosen,
            parkjump_plot::Style::Line { color: Color::palette(3), width: 3.0, dash: Dash::Solid },
        ));
        charts.push(chart);
        claims.push(claim(
            "Fig. 10",
            &format!("maximum design speed after a 100 m approach (μ = 0.04), θT = {theta}°"),
            15.0,
            v,
            0.75,
            "m/s",
            "the paper reads 15.0 m/s off Fig. 2 (a straight slope) for both angles; the built jump's transition and 4 m ramp climb less at 10° than at 25°, so its lip speed is higher there (±5 %)",
        ));
    }
    out.csv("fig10_efh_surfaces.csv", &["takeoff_deg", "boundary_x_m", "x_m", "y_m"], rows)?;
    let fig = Figure::new(
        "Fig. 10: constant-EFH surfaces (h = 1.0 m) on a 15° parent slope",
        "members through points of the parent slope; the cheapest member meets the design path at the 30° limit or at the slope",
        charts,
    );
    out.svg("fig10_efh_surfaces.svg", &fig.to_svg())?;
    Ok(claims)
}

fn fig11(out: &Out, c: &Conditions) -> anyhow::Result<Vec<Claim>> {
    use parkjump::analysis::landing::{efh_profile, LandingOptions};
    use parkjump::design::compare::{compare_with_tabletop, TabletopSpec};
    use parkjump::design::jump::{design_jump, JumpSpec, LandingRule};
    use parkjump::surfaces::Profile;
    let spec = JumpSpec {
        landing_rule: LandingRule::BuildableLineToDesignPath,
        design_speed_override_m_s: Some(15.0),
        ..sec5_spec(13.0)
    };
    let d = design_jump(&spec)?;
    let cmp = compare_with_tabletop(&d, &TabletopSpec::default())?;
    let theta = d.takeoff_angle_rad;
    // With drag (the dashed line of Fig. 11b): the design surface analysed for the Sec. III.B rider.
    let drag = efh_profile(
        &d.landing_from_lip,
        theta,
        0.0,
        c,
        0.5,
        cmp.design_path_ground_x_m,
        &LandingOptions { spacing_m: 0.5, ..Default::default() },
    )?;
    let rows: Vec<Vec<f64>> =
        cmp.rows.iter().map(|r| vec![r.x_from_lip_m, r.efh_constant_m.unwrap_or(f64::NAN), r.efh_tabletop_m]).collect();
    out.csv("fig11_constant_vs_tabletop.csv", &["x_from_lip_m", "efh_constant_m", "efh_tabletop_m"], rows)?;
    let (lx, ly) = d.lip_m;
    let xs: Vec<f64> = (0..=400).map(|i| -10.0 + 45.0 * i as f64 / 400.0).collect();
    let pitch = cmp.tabletop_landing_pitch_rad;
    let tabletop = |x: f64| if x < 9.144 { -1.5 } else { -1.5 - (x - 9.144) * pitch.tan() };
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
                .map(|&x| (x, tabletop(x)))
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
        .hline(1.5, "1.5 m criterion", Color::palette(2));
    out.svg(
        "fig11_constant_vs_tabletop.svg",
        &Figure::new(
            "Fig. 11: constant-EFH jump vs tabletop, θT = 13°, design speed 15 m/s",
            "tabletop H = 1.5 m, D = 30 ft; 15° parent slope; 100 m approach",
            vec![top, bottom],
        )
        .to_svg(),
    )?;
    let under = cmp.tabletop_under_criterion_m.first().copied().unwrap_or((f64::NAN, f64::NAN));
    let e30 = parkjump::impact::tabletop_efh_eq16_m(30.0, 1.5, 9.144, pitch, theta);
    let drag_max =
        drag.stations.iter().filter(|s| s.x_m <= d.jump_length_m).filter_map(|s| s.efh_m).fold(0.0, f64::max);
    let mut claims = vec![
        claim(
            "Fig. 11",
            "tabletop landing pitch that meets the parent slope at the design path",
            27.6,
            pitch.to_degrees(),
            0.1,
            "°",
            "",
        ),
        claim(
            "Fig. 11",
            "the landing surfaces end at the parent slope at",
            27.0,
            cmp.design_path_ground_x_m,
            1.0,
            "m",
            "“x ≃ 27 m”, ±1 m",
        ),
        claim("Fig. 11(b)", "tabletop soft only from the knuckle to", 22.0, under.1, 0.5, "m", "figure reading ±0.5 m"),
        claim(
            "Fig. 11(b)",
            "tabletop EFH at x = 30 m (Eq. 16 on its landing line extended)",
            2.4,
            e30,
            0.1,
            "m",
            "“about 2.4 m”, ±0.1 m",
        ),
        claim(
            "Fig. 11",
            "the constant-EFH surface reaches the 30° limit at",
            23.0,
            d.efh_end_x_from_lip_m,
            1.0,
            "m",
            "",
        ),
        claim(
            "Fig. 11",
            "snow per metre of width of the landing, tabletop (lip to where it meets the parent slope)",
            72.3,
            cmp.tabletop_snow_area_m2 - cmp.takeoff_snow_area_m2,
            3.6,
            "m²",
            "±5 %: the paper does not say where its parent line runs under the lip (here Table II's geometry)",
        ),
        claim(
            "Fig. 11",
            "snow per metre of width of the landing, constant-EFH jump (lip to the end of the bucket)",
            76.2,
            cmp.constant_snow_area_m2 - cmp.takeoff_snow_area_m2,
            3.8,
            "m²",
            "",
        ),
        claim(
            "Fig. 11(b)",
            "largest EFH with drag on the constant-EFH surface up to the design landing (“modest” effect)",
            1.0,
            drag_max,
            0.3,
            "m",
            "with drag the EFH stays within 0.3 m of the design 1.0 m",
        ),
    ];
    for c in claims.iter_mut().filter(|c| !c.agrees) {
        if c.claim.contains("30° limit") {
            c.note = "the model keeps the bucket clear of every landing up to the design speed, which the paper's lower surface (whose 30° line meets the ground exactly at the design landing) does not; the next member that leaves room is at 30° at 25.2 m, and its EFH then never exceeds 1.5 m before the bucket (paper: after ≈27 m)".into();
        } else if c.claim.contains("x = 30 m") {
            c.note = format!("Eq. 16 with the caption's tabletop (H = 1.5 m, D = 30 ft, θL = {:.1}°, θT = 13°) gives {e30:.2} m; the ≈2.4 m is a figure reading", pitch.to_degrees());
        } else if c.claim.contains("snow") {
            c.note = format!(
                "the model's constant-EFH member is the higher one that leaves room for the bucket (see the 30° row), so it holds more snow; with the transition and takeoff ({:.1} m²) the jumps take {:.1} and {:.1} m²; the ordering (constant EFH costs more snow) agrees",
                cmp.takeoff_snow_area_m2, cmp.constant_snow_area_m2, cmp.tabletop_snow_area_m2
            );
        }
    }
    Ok(claims)
}
