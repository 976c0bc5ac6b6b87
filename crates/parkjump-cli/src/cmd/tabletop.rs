//! `parkjump tabletop`: EFH along a tabletop (Eqs. 15–16), its knuckle and
//! soft-landing region, one-parameter sweeps (Figs. 3–4) and, with the
//! approach flags, the approach-length study of Sec. III.B (Figs. 5–6).

use crate::cmd::analyze::{emit, ReportArgs};
use crate::cmd::fly::TabletopArgs;
use crate::output::{KeyValues, Run, Table};
use crate::rider::RiderArgs;
use anyhow::bail;
use clap::{Args, ValueEnum};
use parkjump::analysis::approach::{approach_study, ApproachOptions, ApproachStudy, ApproachStudySpec, LengthCrossing};
use parkjump::analysis::tabletop::{analyze_tabletop, sweep_tabletop, TabletopParameter};
use parkjump::ranges::readable as num;
use parkjump::surfaces::StandardTakeoff;
use serde_json::json;

#[derive(Debug, Clone, Copy, ValueEnum, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum SweepParam {
    /// Lip height H, m
    LipHeight,
    /// Deck length D, m
    Deck,
    /// Takeoff angle θ_T, degrees
    Takeoff,
    /// Landing pitch θ_L, degrees
    Landing,
}

/// The range of `--values` for each `--sweep` (as [`sweep`] checks them).
fn values_range(p: SweepParam) -> parkjump::ranges::Range {
    use parkjump::ranges as r;
    match p {
        SweepParam::LipHeight => r::LIP_HEIGHT_M,
        SweepParam::Deck => r::DECK_M,
        SweepParam::Takeoff => r::TAKEOFF_DEG,
        SweepParam::Landing => r::LANDING_DEG,
    }
}

/// `--sweep`'s value as typed (`lip-height`).
fn sweep_name(p: SweepParam) -> String {
    p.to_possible_value().map_or_else(|| format!("{p:?}"), |v| v.get_name().to_string())
}

/// The ranges of `--values`, by `--sweep`, for the parser's message: which
/// quantity is not known while parsing.
fn values_limit() -> String {
    let each: Vec<String> = SweepParam::value_variants()
        .iter()
        .map(|&p| format!("{} {}", sweep_name(p), values_range(p).bounds()))
        .collect();
    format!("finite values (--sweep {})", each.join(", "))
}

#[derive(Debug, Args, serde::Serialize)]
#[command(allow_negative_numbers = true)]
pub struct TabletopCmdArgs {
    #[command(flatten)]
    #[serde(flatten)]
    pub units: crate::units::UnitsArgs,
    /// Takeoff angle θ_T, degrees (positive: rising)
    #[arg(long, value_name = "DEG")]
    pub takeoff_deg: f64,
    #[command(flatten)]
    #[serde(flatten)]
    pub table: TabletopArgs,
    #[command(flatten)]
    #[serde(flatten)]
    pub report: ReportArgs,
    /// Vary one dimension (Figs. 3–4): prints one summary row per value
    #[arg(long, value_enum, requires = "values")]
    pub sweep: Option<SweepParam>,
    /// Values for --sweep, comma separated (m or degrees)
    // Without --sweep they would be ignored in silence (issue 8.1).
    #[arg(long, value_delimiter = ',', value_name = "LIST", requires = "sweep", value_parser = crate::limits::finite(values_limit()))]
    pub values: Vec<f64>,
    /// Approach pitch θ_A, degrees: with --radius-m, adds the approach-length study of Sec. III.B
    #[arg(long, value_name = "DEG", requires = "radius_m")]
    pub approach_deg: Option<f64>,
    /// Transition radius R, m (approach study)
    #[arg(long, value_name = "M", requires = "approach_deg")]
    pub radius_m: Option<f64>,
    /// Straight takeoff length L_TO, m (approach study)
    #[arg(long, default_value_t = 4.0, value_name = "M")]
    pub takeoff_length_m: f64,
    /// Lowest and highest friction of the study (ignored when --friction is given)
    #[arg(long, value_delimiter = ',', value_name = "LO,HI", default_value = "0.04,0.12")]
    pub friction_range: Vec<f64>,
    /// Number of friction values over the range
    #[arg(long, default_value_t = 3, value_name = "N")]
    pub friction_count: usize,
    /// Longest approach length of the study, m
    #[arg(long, default_value_t = 200.0, value_name = "M")]
    pub approach_max_m: f64,
    /// Peak v²/R limit in the transition, g (USTPC: 2)
    #[arg(long, default_value_t = 2.0, value_name = "G")]
    pub radial_limit_g: f64,
}

pub fn run(a: &TabletopCmdArgs, rider: &RiderArgs, run: &mut Run) -> anyhow::Result<()> {
    let c = rider.conditions()?;
    run.check_outputs(&[("--csv", a.report.csv.as_deref()), ("--svg", a.report.svg.as_deref())])?;
    let t = a.table.tabletop();
    parkjump::ranges::check_rows("--spacing-m", a.report.spacing_m, t.deck_m + t.landing_length_x_m)?;
    let opts = a.report.options();
    let theta = a.takeoff_deg.to_radians();
    if let Some(p) = a.sweep {
        return sweep(a, p, &c, run);
    }
    let an = analyze_tabletop(&t, theta, a.report.pop_m_s, &c, &opts)?;
    let mut extra = json!({
        "knuckle_efh_deck_m": an.knuckle_efh_deck_m,
        "knuckle_efh_landing_m": an.knuckle_efh_landing_m,
        "soft_landing_end_x_m": an.soft_landing_end_x_m,
        "soft_landing_length_m": an.soft_landing_length_m,
        "deck_max_efh_m": an.deck_max_efh_m,
        "lip_height_m": t.lip_height_m,
        "deck_m": t.deck_m,
        "landing_deg": a.table.landing_deg,
    });
    let study = match (a.approach_deg, a.radius_m) {
        (Some(deg), Some(r)) => Some(study(a, deg, r, &c, rider.friction)?),
        _ => None,
    };
    if let Some(s) = &study {
        let (clear, radial, acceptable) = headline(s);
        extra["approach_to_clear_knuckle_m"] = json!(clear);
        extra["approach_radial_2g_m"] = json!(radial);
        extra["acceptable_approach_m"] = json!(acceptable);
        extra["dilemma"] = json!(s.dilemma);
        extra["approach_message"] = json!(s.message);
        extra["approach_study"] = approach_json(s);
    }
    let title = format!(
        "Tabletop: lip {} m above a {} m deck, {}° landing, {}° takeoff",
        num(t.lip_height_m),
        num(t.deck_m),
        num(a.table.landing_deg),
        num(a.takeoff_deg)
    );
    if a.report.json {
        return emit(
            &an.profile,
            &t.profile()?,
            None,
            None,
            theta,
            &c,
            &a.report,
            &title,
            extra,
            run,
            crate::units::Display { ft: false },
            &[(t.deck_m, "knuckle")],
        );
    }
    emit(
        &an.profile,
        &t.profile()?,
        None,
        None,
        theta,
        &c,
        &a.report,
        &title,
        json!({}),
        run,
        crate::units::Display { ft: false },
        &[(t.deck_m, "knuckle")],
    )?;
    let mut kv = KeyValues::new();
    kv.num("EFH at the knuckle, deck side", an.knuckle_efh_deck_m, 2, "m")
        .num("EFH at the knuckle, landing side", an.knuckle_efh_landing_m, 2, "m")
        .num("largest EFH on the deck", an.deck_max_efh_m, 2, "m")
        .opt("soft landing ends at x", an.soft_landing_end_x_m, 2, "m")
        .opt("soft-landing length after the knuckle", an.soft_landing_length_m, 2, "m");
    println!("\nKnuckle and soft-landing region (paper's measure)\n{}", kv.render());
    if let Some(s) = &study {
        print_study(s);
    }
    Ok(())
}

fn study(
    a: &TabletopCmdArgs,
    approach_deg: f64,
    radius_m: f64,
    c: &parkjump::Conditions,
    friction: Option<f64>,
) -> anyhow::Result<ApproachStudy> {
    let (range, count) = match friction {
        Some(mu) => ((mu, mu), 1),
        None => {
            if a.friction_range.len() != 2 {
                bail!("--friction-range takes two values LO,HI, got {:?}", a.friction_range);
            }
            if !(1..=100).contains(&a.friction_count) {
                bail!("--friction-count must be between 1 and 100, got {}", a.friction_count);
            }
            if a.friction_range[1] < a.friction_range[0] {
                bail!(
                    "--friction-range: the high end {} is below the low end {}",
                    a.friction_range[1],
                    a.friction_range[0]
                );
            }
            ((a.friction_range[0], a.friction_range[1]), a.friction_count)
        }
    };
    if a.approach_max_m.is_nan() || a.approach_max_m < 10.0 || a.approach_max_m > 2000.0 {
        bail!("--approach-max-m must be between 10 and 2000 m, got {}", a.approach_max_m);
    }
    let spec = ApproachStudySpec {
        geometry: StandardTakeoff {
            approach_pitch_rad: approach_deg.to_radians(),
            approach_length_m: 0.0,
            radius_m,
            takeoff_angle_rad: a.takeoff_deg.to_radians(),
            takeoff_length_m: a.takeoff_length_m,
        },
        tabletop: a.table.tabletop(),
        friction_range: range,
        friction_count: count,
        // 10, 15, … below the maximum, then the maximum (bounded: max ≤ 2000 m).
        approach_lengths_m: (2..)
            .map(|i| 5.0 * i as f64)
            .take_while(|&x| x < a.approach_max_m)
            .chain([a.approach_max_m])
            .collect(),
        conditions: *c,
        criterion_m: a.report.criterion_m,
        radial_limit_g: a.radial_limit_g,
    };
    Ok(approach_study(&spec, &ApproachOptions::default())?)
}

/// The designer's three answers: the approach that clears the knuckle at the
/// highest friction, the one at which v²/R reaches the limit at the lowest,
/// and the approach lengths acceptable at every friction.
fn headline(s: &ApproachStudy) -> (Option<f64>, Option<f64>, Vec<serde_json::Value>) {
    let clear = s.curves.last().and_then(|c| c.approach_to_clear_knuckle.length_m());
    let radial = s.curves.first().and_then(|c| c.approach_at_radial_limit.length_m());
    let acc = s.common_acceptable_m.iter().map(|r| json!({"from_m": r.from_m, "to_m": r.to_m})).collect();
    (clear, radial, acc)
}

fn crossing(c: &LengthCrossing) -> serde_json::Value {
    match c {
        LengthCrossing::At { approach_length_m } => json!(approach_length_m),
        _ => json!(null),
    }
}

fn approach_json(s: &ApproachStudy) -> serde_json::Value {
    let curves: Vec<_> = s
        .curves
        .iter()
        .map(|c| {
            json!({
                "friction": c.friction,
                "approach_to_clear_knuckle_m": crossing(&c.approach_to_clear_knuckle),
                "approach_radial_limit_m": crossing(&c.approach_at_radial_limit),
                "acceptable_m": c.acceptable_m.iter().map(|r| json!({"from_m": r.from_m, "to_m": r.to_m})).collect::<Vec<_>>(),
                "proposed_start": c.proposed_start,
                "grid": c.grid,
            })
        })
        .collect();
    json!({ "radial_limit_g": s.radial_limit_g, "criterion_m": s.criterion_m, "curves": curves })
}

fn print_study(s: &ApproachStudy) {
    println!("\nApproach length study (Sec. III.B)");
    let mut t = Table::new(&[
        "μ",
        "clears knuckle from (m)",
        "v²/R limit at (m)",
        "EFH ≤ criterion for L_A (m)",
        "proposed start (m)",
    ]);
    let f = |c: &LengthCrossing| match c {
        LengthCrossing::At { approach_length_m } => format!("{approach_length_m:.1}"),
        LengthCrossing::AtShortest => "shortest".into(),
        LengthCrossing::BeyondLongest => "beyond".into(),
    };
    for c in &s.curves {
        let acc: Vec<String> = c.acceptable_m.iter().map(|r| format!("{:.1}–{:.1}", r.from_m, r.to_m)).collect();
        t.row(vec![
            format!("{:.3}", c.friction),
            f(&c.approach_to_clear_knuckle),
            f(&c.approach_at_radial_limit),
            if acc.is_empty() { "none".into() } else { acc.join(", ") },
            c.proposed_start.as_ref().map_or("-".into(), |p| format!("{:.1}", p.approach_length_m)),
        ]);
    }
    print!("{}", t.render());
    println!("  {}", s.message);
}

fn sweep(a: &TabletopCmdArgs, p: SweepParam, c: &parkjump::Conditions, run: &mut Run) -> anyhow::Result<()> {
    use parkjump::ranges as r;
    let range = values_range(p);
    for v in &a.values {
        crate::limits::check(&format!("--values (for --sweep {})", sweep_name(p)), *v, range)?;
    }
    if a.values.len() > r::MAX_ROWS {
        bail!("--values: {} values, over the {}-row limit", a.values.len(), r::MAX_ROWS);
    }
    let param = match p {
        SweepParam::LipHeight => TabletopParameter::LipHeight,
        SweepParam::Deck => TabletopParameter::Deck,
        SweepParam::Takeoff => TabletopParameter::TakeoffAngle,
        SweepParam::Landing => TabletopParameter::LandingAngle,
    };
    let runs =
        sweep_tabletop(&a.table.tabletop(), a.takeoff_deg.to_radians(), param, &a.values, c, &a.report.options())?;
    if a.report.json {
        // The values' unit in their key, as everywhere: metres for the lengths, degrees for the angles.
        let key = match p {
            SweepParam::LipHeight | SweepParam::Deck => "values_m",
            SweepParam::Takeoff | SweepParam::Landing => "values_deg",
        };
        run.print_json(json!({ "parameter": param, key: a.values, "runs": runs }));
        return Ok(());
    }
    let mut t = Table::new(&[
        "value",
        "knuckle deck (m)",
        "knuckle landing (m)",
        "soft ends at (m)",
        "soft length (m)",
        "max EFH (m)",
    ]);
    for (v, r) in a.values.iter().zip(&runs) {
        let o = |x: Option<f64>| x.map_or("-".into(), |x| format!("{x:.2}"));
        t.row(vec![
            format!("{v}"),
            format!("{:.2}", r.knuckle_efh_deck_m),
            format!("{:.2}", r.knuckle_efh_landing_m),
            o(r.soft_landing_end_x_m),
            o(r.soft_landing_length_m),
            o(r.profile.max_efh_m),
        ]);
    }
    println!("Tabletop sweep of {p:?}");
    print!("{}", t.render());
    Ok(())
}
