//! `parkjump report analyze FILE …` and `parkjump report design …`: one
//! self-contained HTML document (inline SVG and CSS, printable to A4 and
//! Letter) or its data as JSON: what was analysed and with which version,
//! the criteria checklist, the figures, the stations, the survey quality,
//! the assumptions and equations, and every warning.
//!
//! Nothing here computes physics: the checks come from
//! [`parkjump::criteria`], the numbers from the commands' own computations.

use crate::cmd::analyze::{self, AnalyzeArgs};
use crate::cmd::design::{self, DesignArgs};
use crate::output::{Run, VERSION};
use crate::rider::RiderArgs;
use clap::{Args, Subcommand};
use parkjump::criteria::{Bound, Criterion};
use serde_json::{json, Value};
use sha2::{Digest, Sha256};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Which report (in `inputs`: `"report": "design"` beside the command's flags).
#[derive(Debug, Subcommand, serde::Serialize)]
#[serde(tag = "report", rename_all = "snake_case")]
pub enum ReportCommand {
    /// A surveyed jump: the flags of `parkjump analyze`, plus --out
    Analyze(Box<ReportAnalyzeArgs>),
    /// A designed jump: the flags of `parkjump design`, plus --out
    Design(Box<ReportDesignArgs>),
}

/// `report analyze`.
#[derive(Debug, Args, serde::Serialize)]
#[command(allow_negative_numbers = true)]
pub struct ReportAnalyzeArgs {
    #[command(flatten)]
    #[serde(flatten)]
    pub analyze: AnalyzeArgs,
    #[command(flatten)]
    #[serde(flatten)]
    pub out: OutArgs,
}

/// `report design`.
#[derive(Debug, Args, serde::Serialize)]
#[command(allow_negative_numbers = true)]
pub struct ReportDesignArgs {
    #[command(flatten)]
    #[serde(flatten)]
    pub design: DesignArgs,
    #[command(flatten)]
    #[serde(flatten)]
    pub out: OutArgs,
}

/// Where the report goes.
#[derive(Debug, Clone, Args, serde::Serialize)]
pub struct OutArgs {
    /// Write the report to this HTML file (self-contained: inline SVG and CSS; print it to PDF from a browser)
    #[arg(long, value_name = "FILE.html", required_unless_present = "json")]
    pub out: Option<PathBuf>,
}

/// The parts of a report, filled by the analyze or design side.
struct Report {
    title: String,
    kind: &'static str,
    /// (label, value) rows of what was analysed.
    provenance: Vec<(String, String)>,
    criteria: Vec<Criterion>,
    /// (caption, SVG) figures.
    figures: Vec<(String, String)>,
    /// Station table: header and rows.
    stations: (Vec<String>, Vec<Vec<String>>),
    stations_note: String,
    /// Survey quality, when the analysis reports it.
    survey: Option<Value>,
    /// Notes that are not warnings (e.g. the snow cost of designing for pop).
    notes: Vec<String>,
    /// Extra HTML sections (the build sheet page).
    extra_html: String,
    /// The command's own JSON result.
    result: Value,
    equations: &'static [(&'static str, &'static str)],
}

/// The paper's equations an analysis uses, with what they give.
const ANALYZE_EQUATIONS: &[(&str, &str)] = &[
    ("Eq. 2", "air drag −m η |v − w|(v − w), η = C_dA ρ / 2m"),
    ("Eq. 3", "air density from altitude and temperature (when given)"),
    ("Eq. 7", "equivalent fall height h = v⊥² / 2g at the landing point"),
    ("Eq. 8", "bound on the landing energy, [2 − (1 − μ)²]·h"),
    ("Eq. 9", "the flight with drag and lift (numerical)"),
    ("Eq. 10–11", "the drag-free flight (closed form, with --no-drag)"),
    ("Eq. 12", "pop added perpendicular to the takeoff"),
    ("Eq. 14", "drag-free EFH of a landing at any point of the surface"),
    ("Eq. 17–19", "flight time, rotation in the air and total backward angle (inversion, Sec. IV)"),
];

/// The paper's equations a design uses.
const DESIGN_EQUATIONS: &[(&str, &str)] = &[
    ("Eq. 1, 4, 5", "sliding down the approach and transition: friction on the normal force g cos α + κv²"),
    ("Eq. 2", "air drag on the approach"),
    ("Eq. 6", "terminal speed on a straight approach (the USTPC 80 % criterion)"),
    ("Eq. 7", "equivalent fall height h = v⊥² / 2g"),
    ("Eq. 10–13", "drag-free flights from the lip (design paths, EFH checks)"),
    ("Eq. 12", "pop added perpendicular to the takeoff"),
    ("Eq. 14", "drag-free EFH of a landing at any point"),
    ("Eq. 17", "flight time at the design speed"),
    ("Eq. 20", "the constant-EFH landing surface, integrated backward from its end point"),
];

/// The modelling assumptions every report states.
const ASSUMPTIONS: &[&str] = &[
    "The rider is a point mass starting from rest, making no speed checks and not turning: the largest speed \
     for the given snow and air.",
    "Kinetic (Coulomb) friction on the normal force including the surface curvature (Eq. 4); quadratic air drag \
     on the air-relative velocity (Eq. 2); lift only in the air.",
    "The landing is the first downward crossing of the surface by the rider's path; its hardness is the \
     equivalent fall height with the surface angle at the landing point (Eq. 7).",
    "The USTPC criterion is EFH ≤ 1.5 m; a landing at or under it is within the criterion, one above it is not.",
    "Inversion is bounded by a rigid rider rotating at v/R_TO from a concave takeoff (Sec. IV); a straight takeoff \
     gives no rotation.",
    "Surveyed profiles are smoothed by a weighted local quadratic over a window; only what was surveyed is analysed.",
    "Every number is in SI units inside; degrees and feet are conversions at the edges.",
];

/// The report writes one file, `--out`: an output flag of the command it
/// reports on would otherwise be accepted and silently not written (issue 8).
fn refuse_other_outputs(flags: &[(&str, bool)], command: &str) -> anyhow::Result<()> {
    if let Some((flag, _)) = flags.iter().find(|(_, given)| *given) {
        anyhow::bail!(
            "{flag}: `report {command}` writes only the report (--out; its figures and tables are inside it); \
             run `parkjump {command} … {flag} FILE` for that file"
        );
    }
    Ok(())
}

pub fn run(cmd: &ReportCommand, rider: &RiderArgs, run: &mut Run) -> anyhow::Result<()> {
    let (report, out, json_out) = match cmd {
        ReportCommand::Analyze(a) => {
            let r = &a.analyze.report;
            refuse_other_outputs(&[("--csv", r.csv.is_some()), ("--svg", r.svg.is_some())], "analyze")?;
            run.input_file(&a.analyze.file);
            run.check_outputs(&[("--out", a.out.out.as_deref())])?;
            (analyze_report(&a.analyze, rider, run)?, &a.out, a.analyze.report.json)
        }
        ReportCommand::Design(a) => {
            let d = &a.design;
            let others =
                [("--csv", d.csv.is_some()), ("--svg", d.svg.is_some()), ("--build-sheet", d.build_sheet.is_some())];
            refuse_other_outputs(&others, "design")?;
            // The spec and terrain before --out is checked: `--spec s.toml --out s.toml` must not
            // overwrite the spec (issue 8.4).
            design::register_inputs(&d.inputs, d.spec.as_deref(), run);
            run.check_outputs(&[("--out", a.out.out.as_deref())])?;
            (design_report(&a.design, rider, run)?, &a.out, a.design.json)
        }
    };
    let envelope = run.envelope(json!({}));
    let warnings: Vec<String> = envelope["warnings"]
        .as_array()
        .map(|w| w.iter().filter_map(|s| s.as_str().map(String::from)).collect())
        .unwrap_or_default();
    if let Some(path) = &out.out {
        let html = render_html(&report, &envelope, &warnings);
        run.file(path, html.as_bytes())?;
    }
    if json_out {
        run.print_json(json!({
            "report": report.kind,
            "title": report.title,
            "provenance": report.provenance.iter().map(|(k, v)| json!({"name": k, "value": v})).collect::<Vec<_>>(),
            "criteria": report.criteria.iter().map(criterion_json).collect::<Vec<_>>(),
            "survey": report.survey,
            "notes": report.notes,
            "assumptions": ASSUMPTIONS,
            "equations": report.equations.iter().map(|(n, w)| json!({"equation": n, "use": w})).collect::<Vec<_>>(),
            "result": report.result,
        }));
    } else if let Some(path) = &out.out {
        let pass = report.criteria.iter().filter(|c| c.pass == Some(true)).count();
        let fail = report.criteria.iter().filter(|c| c.pass == Some(false)).count();
        println!(
            "Report written to {}: {pass} criteria pass, {fail} fail, {} not assessed; {} warnings",
            path.display(),
            report.criteria.len() - pass - fail,
            warnings.len()
        );
    }
    Ok(())
}

/// A criterion as the report's JSON gives it: `{name, value, limit, unit, pass}` plus how it was found.
fn criterion_json(c: &Criterion) -> Value {
    json!({
        "name": c.name,
        "value": c.value,
        "limit": if c.limit.is_finite() { json!(c.limit) } else { Value::Null },
        "unit": c.unit,
        "pass": c.pass,
        "bound": c.bound,
        "basis": c.basis,
    })
}

/// SHA-256 of a file, hex.
fn sha256_hex(path: &Path) -> anyhow::Result<String> {
    let bytes = std::fs::read(path).map_err(|e| anyhow::anyhow!("cannot read '{}': {e}", path.display()))?;
    Ok(Sha256::digest(&bytes).iter().fold(String::new(), |mut s, b| {
        let _ = write!(s, "{b:02x}");
        s
    }))
}

/// The date of the report, UTC: now, or `SOURCE_DATE_EPOCH` (seconds) when
/// set, the reproducible-builds convention, so a report can be regenerated
/// byte for byte.
fn report_date() -> String {
    let t = std::env::var("SOURCE_DATE_EPOCH")
        .ok()
        .and_then(|s| s.trim().parse::<u64>().ok())
        .map(|s| std::time::UNIX_EPOCH + std::time::Duration::from_secs(s))
        .unwrap_or_else(std::time::SystemTime::now);
    humantime::format_rfc3339_seconds(t).to_string()
}

/// The command line as typed, quoted where a word needs it.
fn command_line() -> String {
    let mut words = vec!["parkjump".to_string()];
    words.extend(std::env::args().skip(1).map(|w| crate::output::shell_word(&w)));
    words.join(" ")
}

fn common_provenance(rows: &mut Vec<(String, String)>) {
    rows.push(("parkjump version".into(), VERSION.into()));
    rows.push(("date (UTC)".into(), report_date()));
    rows.push(("command line".into(), command_line()));
}

fn analyze_report(a: &AnalyzeArgs, rider: &RiderArgs, run: &mut Run) -> anyhow::Result<Report> {
    let an = analyze::compute(a, rider, run)?;
    let mut provenance = vec![
        (
            "survey file".to_string(),
            a.file.file_name().map_or(a.file.display().to_string(), |n| n.to_string_lossy().into()),
        ),
        ("survey SHA-256".to_string(), sha256_hex(&a.file)?),
        ("survey points".to_string(), an.points_in_file.to_string()),
        (
            "file units and layout".to_string(),
            format!("{}, {}", a.format.file_units.as_deref().unwrap_or(&a.format.units.units), a.format.format),
        ),
    ];
    common_provenance(&mut provenance);
    let criteria = parkjump::criteria::survey_criteria(&an.profile, an.ramp);
    for c in criteria.iter().filter(|c| c.pass == Some(false)) {
        run.warn(design::criterion_warning(c));
    }
    let disp = crate::units::current();
    let mut omitted = Vec::new();
    let fig = analyze::figure(
        &an.profile,
        &an.surface,
        Some(&an.landing),
        (an.ramp_points.len() >= 2).then_some(an.ramp_points.as_slice()),
        an.takeoff_rad,
        &an.conditions,
        &an.title,
        &an.landmarks(),
        &mut omitted,
    );
    omitted.into_iter().for_each(|w| run.warn(w));
    let svg = crate::units::figure_in(disp, fig).to_svg();
    let header = ["x (m)", "y (m)", "takeoff (m/s)", "impact (m/s)", "landing angle (°)", "EFH (m)", "note"];
    let stride = (an.profile.stations.len() / 80).max(1);
    let f = |v: Option<f64>, d: usize| v.map_or("–".to_string(), |x| format!("{x:.d$}"));
    let rows = an
        .profile
        .stations
        .iter()
        .step_by(stride)
        .map(|s| {
            vec![
                format!("{:.2}", s.x_m),
                format!("{:.2}", s.y_m),
                f(s.takeoff_speed_m_s, 2),
                f(s.impact_speed_m_s, 2),
                f(s.landing_angle_rad.map(f64::to_degrees), 1),
                f(s.efh_m, 2),
                s.reason.as_ref().map_or(String::new(), |r| r.message()),
            ]
        })
        .collect();
    let mut result = serde_json::to_value(&an.profile)?;
    if let (Some(o), Some(e)) = (result.as_object_mut(), an.extra.as_object()) {
        o.extend(e.clone());
        o.insert("takeoff_deg".into(), json!(an.takeoff_rad.to_degrees()));
    }
    Ok(Report {
        title: an.title.clone(),
        kind: "analyze",
        provenance,
        criteria,
        figures: vec![(
            "The surveyed landing with flights onto it (top) and the EFH of a landing at each station (bottom)".into(),
            svg,
        )],
        stations: (header.iter().map(|s| s.to_string()).collect(), rows),
        stations_note: if stride > 1 {
            format!("One station in {stride} shown; the JSON (--json) and CSV (--csv) outputs hold all of them.")
        } else {
            String::new()
        },
        survey: an.extra.get("survey").cloned(),
        notes: Vec::new(),
        extra_html: String::new(),
        result,
        equations: ANALYZE_EQUATIONS,
    })
}

fn design_report(a: &DesignArgs, rider: &RiderArgs, run: &mut Run) -> anyhow::Result<Report> {
    let dz = design::compute(a, rider, run)?;
    let d = &dz.design;
    let mut provenance = Vec::new();
    if let Some(t) = &a.inputs.terrain {
        provenance.push(("terrain file".into(), t.display().to_string()));
        provenance.push(("terrain SHA-256".into(), sha256_hex(t)?));
    }
    if let Some(s) = &a.spec {
        provenance.push(("spec file".into(), s.display().to_string()));
        provenance.push(("spec SHA-256".into(), sha256_hex(s)?));
    }
    common_provenance(&mut provenance);
    let disp = crate::units::current();
    let mut omitted = Vec::new();
    let criterion_m = dz.limits.efh_max_m;
    let fig = design::drawing(d, criterion_m, &mut omitted);
    omitted.into_iter().for_each(|w| run.warn(w));
    let svg = crate::units::figure_in(disp, fig).to_svg();
    let within_header = format!("within {} m", parkjump::ranges::readable(criterion_m));
    let header = [
        "design speed share",
        "speed (m/s)",
        "pop (m/s)",
        "landing x from the lip (m)",
        "EFH (m)",
        within_header.as_str(),
    ];
    let rows = d
        .efh_along_landing
        .iter()
        .map(|s| {
            let within = parkjump::criteria::classify_efh(s.efh_m, criterion_m) == parkjump::criteria::EfhClass::Within;
            vec![
                format!("{:.0} %", 100.0 * s.speed_m_s / d.design_speed_m_s),
                format!("{:.2}", s.speed_m_s),
                format!("{:+.1}", s.pop_m_s),
                format!("{:.2}", s.landing_x_m),
                format!("{:.2}", s.efh_m),
                if within { "yes".into() } else { "NO".into() },
            ]
        })
        .collect();
    let result = design::design_result_json(&dz.spec, d)?;
    Ok(Report {
        title: format!(
            "Constant-EFH jump: EFH {} m, takeoff {:.1}°, design speed {:.1} m/s",
            d.efh_m,
            d.takeoff_angle_rad.to_degrees(),
            d.design_speed_m_s
        ),
        kind: "design",
        provenance,
        criteria: dz.criteria.clone(),
        figures: vec![(
            "The jump to scale with the design paths (top) and the EFH of every landing over speeds and pops (bottom)"
                .into(),
            svg,
        )],
        stations: (header.iter().map(|s| s.to_string()).collect(), rows),
        stations_note: "Drag-free flights from the lip at shares of the design speed, over the pop range, onto the \
                        built landing."
            .into(),
        survey: None,
        notes: dz.notes.clone(),
        extra_html: design::build_sheet_html(&dz, a)?,
        result,
        equations: DESIGN_EQUATIONS,
    })
}

/// Escapes text for HTML.
pub fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// An SVG document as an inline element (without its XML declaration).
pub fn inline_svg(svg: &str) -> &str {
    match svg.find("<svg") {
        Some(i) => &svg[i..],
        None => svg,
    }
}

fn number(v: f64) -> String {
    if v.abs() >= 100.0 {
        format!("{v:.1}")
    } else if v.abs() >= 1.0 {
        format!("{v:.2}")
    } else {
        format!("{v:.3}")
    }
}

/// The print stylesheet: one column that fits A4 (210 mm) and Letter (216 mm)
/// with 15 mm margins; figures and table rows never split across pages.
const CSS: &str = r#"
@page { margin: 15mm; }
* { box-sizing: border-box; }
body { font-family: "DejaVu Sans", "Helvetica Neue", Arial, sans-serif; font-size: 10pt; line-height: 1.35;
       color: #111; max-width: 180mm; margin: 0 auto; padding: 8mm 0; }
h1 { font-size: 16pt; margin: 0 0 2mm; }
h2 { font-size: 12.5pt; margin: 7mm 0 2mm; border-bottom: 0.4mm solid #333; padding-bottom: 1mm;
     break-after: avoid; page-break-after: avoid; }
h3 { font-size: 11pt; margin: 4mm 0 1.5mm; break-after: avoid; }
p { margin: 1.5mm 0; }
table { border-collapse: collapse; width: 100%; margin: 2mm 0; font-size: 8.5pt; }
thead { display: table-header-group; }
tr { break-inside: avoid; page-break-inside: avoid; }
th, td { border: 0.25mm solid #999; padding: 0.8mm 1.2mm; text-align: left; vertical-align: top;
         overflow-wrap: anywhere; }
td.nowrap { white-space: nowrap; }
td.num, th.num { text-align: right; font-variant-numeric: tabular-nums; }
td.num { white-space: nowrap; }
th { background: #eee; }
.pass { color: #0a5c0a; font-weight: bold; }
.fail { color: #b00000; font-weight: bold; }
.na { color: #555; font-style: italic; }
.verdict { padding: 2mm 3mm; border: 0.4mm solid #333; margin: 3mm 0; }
.verdict.bad { border-color: #b00000; background: #fff3f3; }
.verdict.good { border-color: #0a5c0a; background: #f3fff3; }
figure { margin: 3mm 0; break-inside: avoid; page-break-inside: avoid; }
figure svg { width: 100%; height: auto; display: block; }
figcaption { font-size: 8.5pt; color: #333; margin-top: 1mm; }
code, .mono { font-family: "DejaVu Sans Mono", Menlo, monospace; font-size: 8pt; word-break: break-all; }
ul { margin: 1mm 0 1mm 5mm; padding: 0; }
li { margin: 0.5mm 0; }
.page { break-before: page; page-break-before: always; }
.small { font-size: 8pt; color: #333; }
"#;

fn render_html(r: &Report, envelope: &Value, warnings: &[String]) -> String {
    // Lengths and speeds in the --units of the command (the inputs appendix keeps the flags' SI).
    let d = crate::units::current();
    let title = d.text(&r.title);
    let warnings: Vec<String> = warnings.iter().map(|w| d.text(w)).collect();
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>{CSS}</style>\n</head>\n<body>\n",
        esc(&title)
    );
    let _ = writeln!(h, "<h1>{}</h1>", esc(&title));
    let pass = r.criteria.iter().filter(|c| c.pass == Some(true)).count();
    let fail = r.criteria.iter().filter(|c| c.pass == Some(false)).count();
    let na = r.criteria.len() - pass - fail;
    let _ = writeln!(
        h,
        "<div class=\"verdict {}\"><b>{}</b> {pass} of {} criteria pass, {fail} fail, {na} not assessed; {} warning{}.</div>",
        if fail > 0 { "bad" } else { "good" },
        if fail > 0 { "Does not meet every criterion." } else { "Meets every criterion assessed." },
        r.criteria.len(),
        warnings.len(),
        if warnings.len() == 1 { "" } else { "s" }
    );

    h.push_str("<h2>1. What was analysed</h2>\n<table>\n");
    for (k, v) in &r.provenance {
        let cls = if k.contains("SHA-256") || k == "command line" { " class=\"mono\"" } else { "" };
        let _ = writeln!(h, "<tr><th>{}</th><td{cls}>{}</td></tr>", esc(k), esc(v));
    }
    h.push_str(
        "</table>\n<p class=\"small\">Every effective input, defaults included, is listed in the appendix.</p>\n",
    );

    h.push_str("<h2>2. Criteria</h2>\n<table>\n<thead><tr><th>criterion</th><th class=\"num\">value</th><th class=\"num\">limit</th><th>result</th><th>how it was found</th></tr></thead>\n<tbody>\n");
    for c in &r.criteria {
        let (k, shown_unit) = d.quantity(1.0, c.unit);
        let unit = if c.unit.is_empty() { String::new() } else { format!(" {shown_unit}") };
        let value = c.value.map(|v| v * k).map_or("–".into(), |v| {
            if c.unit.is_empty() && c.name.contains("fraction") {
                format!("{:.0} %", 100.0 * v)
            } else {
                format!("{}{unit}", number(v))
            }
        });
        let cmp = match c.bound {
            Bound::AtMost => "≤",
            Bound::AtLeast => "≥",
        };
        let limit = if !c.limit.is_finite() {
            "–".into()
        } else if c.unit.is_empty() && c.name.contains("fraction") {
            format!("{cmp} {:.0} %", 100.0 * c.limit)
        } else {
            format!("{cmp} {}{unit}", number(c.limit * k))
        };
        let result = match c.pass {
            Some(true) => "<span class=\"pass\">PASS</span>",
            Some(false) => "<span class=\"fail\">FAIL</span>",
            None => "<span class=\"na\">not assessed</span>",
        };
        let _ = writeln!(
            h,
            "<tr><td>{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"nowrap\">{result}</td><td>{}</td></tr>",
            esc(&c.name),
            esc(&value),
            esc(&limit),
            esc(&d.text(&c.basis))
        );
    }
    h.push_str("</tbody>\n</table>\n");

    h.push_str("<h2>3. Warnings</h2>\n");
    if warnings.is_empty() {
        h.push_str("<p>None.</p>\n");
    } else {
        h.push_str("<ul>\n");
        for w in &warnings {
            let _ = writeln!(h, "<li>{}</li>", esc(w));
        }
        h.push_str("</ul>\n");
    }
    if !r.notes.is_empty() {
        h.push_str("<h3>Notes</h3>\n<ul>\n");
        for n in &r.notes {
            let _ = writeln!(h, "<li>{}</li>", esc(&d.text(n)));
        }
        h.push_str("</ul>\n");
    }

    h.push_str("<h2>4. Figures</h2>\n");
    for (i, (caption, svg)) in r.figures.iter().enumerate() {
        let _ = writeln!(
            h,
            "<figure>\n{}\n<figcaption>Figure {}. {}</figcaption>\n</figure>",
            inline_svg(svg),
            i + 1,
            esc(&d.text(caption))
        );
    }

    h.push_str("<h2>5. Stations</h2>\n");
    if !r.stations_note.is_empty() {
        let _ = writeln!(h, "<p class=\"small\">{}</p>", esc(&r.stations_note));
    }
    h.push_str(&html_table(&r.stations.0, &r.stations.1));

    h.push_str("<h2>6. Survey quality</h2>\n");
    match &r.survey {
        Some(v) => h.push_str(&inputs_table(v, d)),
        None if r.kind == "design" => {
            h.push_str("<p>No survey: a designed jump (the parent slope is the input).</p>\n")
        }
        None => h.push_str("<p>This analysis reports no survey-quality figures.</p>\n"),
    }

    h.push_str("<h2>7. Modelling assumptions and the paper's equations</h2>\n<p>McNeil, Hubbard &amp; Swedberg, <i>Designing tomorrow's snow park jump</i>. The conventions and assumptions are described in full in the repository's <code>docs/conventions.md</code> and <code>docs/modelling.md</code>.</p>\n<ul>\n");
    for a in ASSUMPTIONS {
        let _ = writeln!(h, "<li>{}</li>", esc(&d.text(a)));
    }
    h.push_str("</ul>\n<table>\n<thead><tr><th>equation</th><th>used for</th></tr></thead>\n<tbody>\n");
    for (n, w) in r.equations {
        let _ = writeln!(h, "<tr><td>{}</td><td>{}</td></tr>", esc(n), esc(w));
    }
    h.push_str("</tbody>\n</table>\n");
    h.push_str(&r.extra_html);
    h.push_str("<section class=\"page\">\n<h2>Appendix: effective inputs (defaults included)</h2>\n");
    h.push_str(&inputs_table(&envelope["inputs"], crate::units::Display::default()));
    h.push_str("</section>\n</body>\n</html>\n");
    h
}

/// A plain table; numeric-looking cells right-aligned; a column whose
/// header has `(m)` or `(m/s)` in the display units (as [`crate::output::Table`]).
pub fn html_table(header: &[String], rows: &[Vec<String>]) -> String {
    let d = crate::units::current();
    let (header, factors): (Vec<String>, Vec<f64>) =
        header.iter().map(|c| d.label(c)).map(|(h, k)| (d.text(&h), k)).unzip();
    let mut h = String::from("<table>\n<thead><tr>");
    for c in &header {
        let _ = write!(h, "<th class=\"num\">{}</th>", esc(c));
    }
    h.push_str("</tr></thead>\n<tbody>\n");
    for r in rows {
        h.push_str("<tr>");
        for (i, c) in r.iter().enumerate() {
            let c = &crate::units::scale_cell(c, factors.get(i).copied().unwrap_or(1.0));
            let numeric = c.chars().next().is_some_and(|ch| ch.is_ascii_digit() || "-+–.".contains(ch));
            let _ = write!(h, "<td{}>{}</td>", if numeric { " class=\"num\"" } else { "" }, esc(c));
        }
        h.push_str("</tr>\n");
    }
    h.push_str("</tbody>\n</table>\n");
    h
}

/// A JSON object as a two-column table (nested objects flattened with dots),
/// keys ending in `_m`/`_m_s` and their numbers in the display units `d`.
fn inputs_table(v: &Value, d: crate::units::Display) -> String {
    fn walk(prefix: &str, v: &Value, out: &mut Vec<(String, String)>, d: crate::units::Display) {
        match v {
            Value::Object(m) => {
                for (k, x) in m {
                    // The report's own subcommand wraps the command's flags: not a name a reader needs.
                    let key = if prefix.is_empty() && (k == "Analyze" || k == "Design") {
                        String::new()
                    } else if prefix.is_empty() {
                        k.clone()
                    } else {
                        format!("{prefix}.{k}")
                    };
                    walk(&key, x, out, d);
                }
            }
            Value::Null => {}
            Value::String(s) => out.push((prefix.into(), s.clone())),
            Value::Number(n) => {
                let (key, k) = d.column(prefix);
                out.push((key, n.as_f64().map_or(n.to_string(), |x| number(x * k))))
            }
            Value::Array(items) => {
                let (key, k) = d.column(prefix);
                out.push((key, items.iter().map(|x| plain(x, d, k)).collect::<Vec<_>>().join("; ")))
            }
            other => out.push((prefix.into(), other.to_string())),
        }
    }
    /// A value as words for paper: an object as `key value, …`, numbers rounded
    /// (a JSON array of objects is one unbreakable word a page cannot hold).
    /// Keys and numbers in the display units `d`; `k` the factor of a number's own key.
    fn plain(v: &Value, d: crate::units::Display, k: f64) -> String {
        match v {
            Value::Object(m) => m
                .iter()
                .map(|(key, x)| {
                    let (key, k) = d.column(key);
                    format!("{} {}", key.replace('_', " "), plain(x, d, k))
                })
                .collect::<Vec<_>>()
                .join(", "),
            Value::Array(items) => items.iter().map(|x| plain(x, d, k)).collect::<Vec<_>>().join(", "),
            Value::Number(n) => n.as_f64().map_or(n.to_string(), |x| number(x * k)),
            Value::String(s) => s.clone(),
            other => other.to_string(),
        }
    }
    let mut rows = Vec::new();
    walk("", v, &mut rows, d);
    if rows.is_empty() {
        return "<p>–</p>\n".into();
    }
    let mut h = String::from("<table>\n");
    for (k, x) in rows {
        let _ = writeln!(h, "<tr><th>{}</th><td>{}</td></tr>", esc(&k), esc(&x));
    }
    h.push_str("</table>\n");
    h
}
