//! The claims themselves: one record per number or statement of the paper
//! that parkjump checks, in paper order (as `parkjump reproduce` reports them).

use super::setups::{parent_pitch_rad, FIG6A_WIDE_RADIUS_M, FIGS5_6_RADIUS_M, SEC5_AIR_DENSITY_KG_M3};
use super::{Claim, Expected, Extreme, FrictionEnd, PaperValue, Quantity, TabletopCase, Tolerance};

/// Figure-reading precision of the paper's distances in Figs. 3–4, m.
const FIGURE_READING_M: f64 = 0.5;
/// Figure-reading precision of the paper's EFH values in Figs. 3–4, m.
const FIGURE_READING_EFH_M: f64 = 0.05;
/// Figure-reading precision of approach lengths in Figs. 5–6, m (the curves
/// are shallow: a 5 m reading difference is a line's width).
const APPROACH_READING_M: f64 = 5.0;

/// Why a number printed by the paper for a Fig. 4 knuckle does not agree.
const KNUCKLE_WHY: &str = "Eq. 16 gives the model value exactly; the printed value does not follow from it";

/// One Figs. 3–4 soft-landing statement: figure, case, (H m, D m, θL °, θT °),
/// soft-landing end (m), soft-landing length (m), why the end disagrees (if it does).
struct SoftRow(&'static str, &'static str, (f64, f64, f64, f64), f64, f64, Option<&'static str>);

/// One Fig. 4 knuckle statement: figure, case, (H m, D m, θL °, θT °),
/// (EFH deck side, EFH just after) in m, (whether each agrees).
struct KnuckleRow(&'static str, &'static str, (f64, f64, f64, f64), (f64, f64), (bool, bool));

/// A numeric claim.
#[allow(clippy::too_many_arguments)] // one call per row of the table below reads best flat
fn num(
    item: &'static str,
    statement: impl Into<String>,
    value: f64,
    unit: &'static str,
    quantity: Quantity,
    abs: f64,
    why: &'static str,
    expected: Expected,
) -> Claim {
    Claim {
        item,
        statement: statement.into(),
        paper: PaperValue::Number { value, unit },
        quantity,
        tolerance: Tolerance::Within { abs, why },
        expected,
    }
}

const AGREES: Expected = Expected::Agrees;

const fn disagrees(why: &'static str) -> Expected {
    Expected::Disagrees { why }
}

/// Every claim, in paper order (Eq. 3, Eq. 6, Fig. 2, Figs. 3–4, Figs. 5–6,
/// Sec. IV, Table II, Figs. 7–8, Fig. 9, Fig. 10, Fig. 11).
pub fn claims() -> Vec<Claim> {
    let mut all = Vec::new();
    all.extend(eq3_eq6_fig2());
    all.extend(figs3_4());
    all.extend(figs5_6());
    all.extend(sec4());
    all.extend(table_ii());
    all.extend(figs7_8());
    all.extend(fig9());
    all.extend(fig10());
    all.extend(fig11());
    all
}

fn eq3_eq6_fig2() -> Vec<Claim> {
    let pitch_rad = parent_pitch_rad();
    vec![
        num(
            "Eq. 3",
            "air density at 3000 m and −10 °C",
            0.928,
            "kg/m³",
            Quantity::AirDensity { altitude_m: 3000.0, temperature_c: -10.0 },
            0.0005,
            "",
            disagrees(
                "the equation as printed gives 0.910; the quoted 0.928 does not follow from it (conventions.md). We \
                 implement the equation.",
            ),
        ),
        num(
            "Eq. 6",
            "terminal speed, 15°, μ = 0.04, ρ = 0.928, C_dA = 0.557, 75 kg",
            24.5,
            "m/s",
            Quantity::TerminalSpeed { pitch_rad, friction: 0.04, air_density_kg_m3: SEC5_AIR_DENSITY_KG_M3 },
            0.05,
            "",
            disagrees(
                "Eq. 6 with the stated parameters gives 25.0 m/s; the printed 24.5 does not follow from it \
                 (conventions.md).",
            ),
        ),
        num(
            "Fig. 2",
            "80 % of terminal speed, μ = 0.04",
            20.3,
            "m/s",
            Quantity::TerminalSpeedFraction { pitch_rad, friction: 0.04, fraction: 0.8 },
            0.05,
            "",
            AGREES,
        ),
        num(
            "Fig. 2",
            "distance to reach 80 % of terminal speed, μ = 0.04 (closed form)",
            150.0,
            "m",
            Quantity::DistanceToTerminalFraction { pitch_rad, friction: 0.04, fraction: 0.8 },
            5.0,
            "“approximately 150 m”, read off the figure (±5 m)",
            AGREES,
        ),
        num(
            "Fig. 2",
            "the same distance from the numerical slide (0.1 m resolution)",
            150.0,
            "m",
            Quantity::SlideDistanceToTerminalFraction { pitch_rad, friction: 0.04, fraction: 0.8, resolution_m: 0.1 },
            5.0,
            "numerical Eq. 1 agrees with the closed form",
            AGREES,
        ),
    ]
}

fn figs3_4() -> Vec<Claim> {
    let mut claims = Vec::new();
    // Each sentence of Sec. III.A about Figs. 3–4, against Eq. 16:
    let soft: [SoftRow; 8] = [
        SoftRow("Fig. 3(a)", "H = 1.0 m", (1.0, 6.1, 30.0, 20.0), 16.0, 10.0, None),
        SoftRow("Fig. 3(a)", "H = 2.0 m", (2.0, 6.1, 30.0, 20.0), 13.0, 7.0, None),
        SoftRow("Fig. 3(b)", "θT = 10°", (1.5, 6.1, 30.0, 10.0), 18.0, 12.0, None),
        SoftRow("Fig. 3(b)", "θT = 30°", (1.5, 6.1, 30.0, 30.0), 12.0, 6.0, None),
        SoftRow("Fig. 4(a)", "θL = 10°", (1.5, 6.1, 10.0, 20.0), 9.0, 3.0, None),
        SoftRow(
            "Fig. 4(a)",
            "θL = 30°",
            (1.5, 6.1, 30.0, 20.0),
            14.0,
            8.0,
            Some(
                "Eq. 16 puts the end at the model value; its soft-landing length (the next row) matches the paper's \
                 ≈8 m, so the ≈14 m end is a figure reading",
            ),
        ),
        SoftRow("Fig. 4(b)", "D = 3.0 m", (1.5, 3.0, 30.0, 20.0), 9.0, 6.0, None),
        SoftRow("Fig. 4(b)", "D = 9.1 m", (1.5, 9.1, 30.0, 20.0), 19.0, 10.0, None),
    ];
    for SoftRow(fig, what, (h, d, tl, tt), end, len, end_why) in soft {
        let case = TabletopCase::from_deg(h, d, tl, tt);
        claims.push(num(
            fig,
            format!("{what}: EFH exceeds 1.5 m again at"),
            end,
            "m",
            Quantity::TabletopSoftLandingEnd(case),
            FIGURE_READING_M,
            "",
            end_why.map_or(AGREES, disagrees),
        ));
        claims.push(num(
            fig,
            format!("{what}: soft-landing length after the knuckle"),
            len,
            "m",
            Quantity::TabletopSoftLandingLength(case),
            FIGURE_READING_M,
            "figure reading ±0.5 m",
            AGREES,
        ));
    }
    let knuckle: [KnuckleRow; 4] = [
        KnuckleRow("Fig. 4(a)", "D = 6.1 m, θL = 10°", (1.5, 6.1, 10.0, 20.0), (1.8, 1.1), (true, true)),
        KnuckleRow("Fig. 4(b)", "D = 3.0 m", (1.5, 3.0, 30.0, 20.0), (1.6, 0.4), (true, true)),
        KnuckleRow("Fig. 4(b)", "D = 6.1 m", (1.5, 6.1, 30.0, 20.0), (1.8, 0.2), (true, false)),
        KnuckleRow("Fig. 4(b)", "D = 9.1 m", (1.5, 9.1, 30.0, 20.0), (2.2, 0.1), (false, false)),
    ];
    let verdict = |ok: bool| if ok { AGREES } else { disagrees(KNUCKLE_WHY) };
    for KnuckleRow(fig, what, (h, d, tl, tt), (deck, after), (deck_ok, after_ok)) in knuckle {
        let case = TabletopCase::from_deg(h, d, tl, tt);
        claims.push(num(
            fig,
            format!("{what}: EFH at the knuckle, deck side"),
            deck,
            "m",
            Quantity::TabletopKnuckleEfhDeck(case),
            FIGURE_READING_EFH_M,
            "figure reading ±0.05 m",
            verdict(deck_ok),
        ));
        claims.push(num(
            fig,
            format!("{what}: EFH just after the knuckle"),
            after,
            "m",
            Quantity::TabletopKnuckleEfhLanding(case),
            FIGURE_READING_EFH_M,
            "figure reading ±0.05 m",
            verdict(after_ok),
        ));
    }
    claims
}

fn figs5_6() -> Vec<Claim> {
    [figs5_6_clearing_approach(), fig5b_landing_distance(), fig6_radial_limit_and_dilemma()].concat()
}

/// Figs. 5–6: the approach that reaches the landing (clears the knuckle).
fn figs5_6_clearing_approach() -> Vec<Claim> {
    use FrictionEnd::{High, Low};
    vec![
        num(
            "Fig. 5",
            "approach that reaches the landing, μ = 0.04",
            40.0,
            "m",
            Quantity::ApproachToClearKnuckle(Low),
            APPROACH_READING_M,
            "figure reading ±5 m (Fig. 6b's text says 45 m)",
            AGREES,
        ),
        num(
            "Fig. 6(b)",
            "approach that clears the knuckle, μ = 0.04",
            45.0,
            "m",
            Quantity::ApproachToClearKnuckle(Low),
            APPROACH_READING_M,
            "figure reading ±5 m",
            AGREES,
        ),
        num(
            "Fig. 6(b)",
            "approach that clears the knuckle, μ = 0.12",
            95.0,
            "m",
            Quantity::ApproachToClearKnuckle(High),
            APPROACH_READING_M,
            "figure reading ±5 m",
            AGREES,
        ),
        num(
            "Fig. 5",
            "approach that reaches the landing, μ = 0.12",
            75.0,
            "m",
            Quantity::ApproachToClearKnuckle(High),
            APPROACH_READING_M,
            "",
            disagrees(
                "the paper's own Fig. 6(b) text gives ≈95 m for the same quantity, which the model reproduces; 75 m \
                 is inconsistent with it",
            ),
        ),
    ]
}

/// Fig. 5(b): the landing distance after a 100 m approach.
fn fig5b_landing_distance() -> Vec<Claim> {
    use FrictionEnd::{High, Low};
    vec![
        num(
            "Fig. 5(b)",
            "landing distance after a 100 m approach, μ = 0.04",
            32.0,
            "m",
            Quantity::LandingDistanceAfterApproach { friction: Low, approach_length_m: 100.0 },
            1.0,
            "figure reading ±1 m",
            AGREES,
        ),
        num(
            "Fig. 5(b)",
            "landing distance after a 100 m approach, μ = 0.12",
            18.0,
            "m",
            Quantity::LandingDistanceAfterApproach { friction: High, approach_length_m: 100.0 },
            1.0,
            "",
            disagrees(
                "inconsistent with the paper's Fig. 6(b): at μ = 0.12 a rider needs ≈95 m just to reach the knuckle \
                 at 9.1 m, so 100 m cannot carry 18 m; the model gives 18 m at μ ≈ 0.09",
            ),
        ),
    ]
}

/// Fig. 6: the approach at the radial limit, and the dilemma.
fn fig6_radial_limit_and_dilemma() -> Vec<Claim> {
    vec![
        num(
            "Fig. 6(a)",
            "approach at which v²/R reaches 2 g, R = 15 m, μ = 0.04",
            90.0,
            "m",
            Quantity::ApproachAtRadialLimit { radius_m: FIGS5_6_RADIUS_M },
            APPROACH_READING_M,
            "figure reading ±5 m",
            AGREES,
        ),
        num(
            "Fig. 6(a)",
            "approach at which v²/R reaches 2 g, R = 20 m, μ = 0.04",
            150.0,
            "m",
            Quantity::ApproachAtRadialLimit { radius_m: FIG6A_WIDE_RADIUS_M },
            APPROACH_READING_M,
            "",
            disagrees(
                "the v²/R curve is flat there (2.09 g at 150 m in the model): a small reading difference on the figure",
            ),
        ),
        Claim {
            item: "Fig. 6(b)",
            statement: "no single approach length keeps EFH ≤ 1.5 m for both friction extremes (the dilemma)".into(),
            paper: PaperValue::Words("true"),
            quantity: Quantity::ApproachDilemma,
            tolerance: Tolerance::Holds,
            expected: AGREES,
        },
    ]
}

fn sec4() -> Vec<Claim> {
    let assumed = "θT = θL = 31.5°, x_L = 7.59 m assumed (the paper does not give them)";
    vec![
        num(
            "Sec. IV",
            "inverting rotation in the air, R = 8.1 m, 7.2 m/s",
            63.0,
            "°",
            Quantity::InversionRotation,
            0.5,
            assumed,
            AGREES,
        ),
        num(
            "Sec. IV",
            "total backward angle to the landing normal",
            126.0,
            "°",
            Quantity::InversionTotalBackwardAngle,
            0.5,
            assumed,
            AGREES,
        ),
        num(
            "Sec. IV",
            "minimum straight takeoff at 7.2 m/s (0.3 s, USTPC)",
            2.2,
            "m",
            Quantity::InversionMinimumStraightTakeoff,
            0.05,
            "“about 2.2 m”",
            AGREES,
        ),
    ]
}

fn table_ii() -> Vec<Claim> {
    [(10.0, 15.0, 3.205), (25.0, 15.0, 6.295), (10.0, 20.0, 3.690), (25.0, 20.0, 7.506)]
        .into_iter()
        .map(|(theta_deg, radius_m, h): (f64, f64, f64)| {
            num(
                "Table II",
                format!("height of takeoff, θT = {theta_deg}°, R = {radius_m} m"),
                h,
                "m",
                Quantity::LipHeight { takeoff_angle_rad: theta_deg.to_radians(), radius_m },
                0.0005,
                "",
                AGREES,
            )
        })
        .collect()
}

fn figs7_8() -> Vec<Claim> {
    [("Fig. 7", 10.0, 18.9), ("Fig. 8", 25.0, 15.35)]
        .into_iter()
        .map(|(item, theta_deg, v): (&'static str, f64, f64)| {
            num(
                item,
                format!("takeoff speed of the uppermost path, a 26 m jump, θT = {theta_deg}°"),
                v,
                "m/s",
                Quantity::TakeoffSpeedThrough { x_m: 26.0, y_m: -5.0, takeoff_angle_rad: theta_deg.to_radians() },
                0.05,
                "Eq. 13 through (26 m, −5.0 m): the quoted speed is the path landing 5 m below the lip at 26 m, which \
                 lies between family members (it is not the y_F = −6 m member)",
                AGREES,
            )
        })
        .collect()
}

fn fig9() -> Vec<Claim> {
    vec![
        Claim {
            item: "Fig. 9",
            statement: "pop +1.2 m/s with drag lands close to the no-pop drag-free path (17 m/s)".into(),
            paper: PaperValue::Words("nearly cancels"),
            quantity: Quantity::PopDragRangeResidual,
            tolerance: Tolerance::Below {
                limit: 0.25,
                why: "agrees when drag removes at least 75 % of the range the pop adds",
            },
            expected: AGREES,
        },
        Claim {
            item: "Sec. V",
            statement:
                "the constant-EFH surface with drag differs only marginally from Eq. 20's (θT 25°, h 1 m, to (40, −10))"
                    .into(),
            paper: PaperValue::Words("marginal"),
            quantity: Quantity::DragSurfaceDifference,
            tolerance: Tolerance::Below {
                limit: 0.5,
                why: "largest height difference over a 40 m, 10 m-drop landing; taken as marginal below 0.5 m (1.25 % \
                      of the length)",
            },
            expected: AGREES,
        },
        num(
            "Fig. 9",
            "EFH with pop −1.2 m/s (smallest over 8–18 m/s)",
            0.639,
            "m",
            Quantity::PopEfh { pop_m_s: -1.2, extreme: Extreme::Min },
            0.01,
            "",
            AGREES,
        ),
        num(
            "Fig. 9",
            "EFH with no pop (every speed)",
            1.00,
            "m",
            Quantity::PopEfh { pop_m_s: 0.0, extreme: Extreme::Max },
            1e-6,
            "tolerance ±1e-6 m: the surface's design value",
            AGREES,
        ),
        num(
            "Fig. 9",
            "EFH with pop +1.2 m/s (largest over 8–18 m/s)",
            1.44,
            "m",
            Quantity::PopEfh { pop_m_s: 1.2, extreme: Extreme::Max },
            0.02,
            "the largest value over all speeds; at 17 m/s it is 1.447; below the 1.5 m criterion either way",
            AGREES,
        ),
    ]
}

fn fig10() -> Vec<Claim> {
    let why =
        "the paper reads 15.0 m/s off Fig. 2 (a straight slope) for both angles; the built jump's transition and \
               4 m ramp climb less at 10° than at 25°, so its lip speed is higher there (±5 %)";
    [(10.0, disagrees(why)), (25.0, AGREES)]
        .into_iter()
        .map(|(theta_deg, expected): (f64, Expected)| {
            num(
                "Fig. 10",
                format!("maximum design speed after a 100 m approach (μ = 0.04), θT = {theta_deg}°"),
                15.0,
                "m/s",
                Quantity::DesignSpeed { takeoff_angle_rad: theta_deg.to_radians() },
                0.75,
                why,
                expected,
            )
        })
        .collect()
}

fn fig11() -> Vec<Claim> {
    [fig11_geometry(), fig11_snow_and_drag()].concat()
}

/// Fig. 11: where the two jumps' surfaces run and the tabletop's EFH.
fn fig11_geometry() -> Vec<Claim> {
    vec![
        num(
            "Fig. 11",
            "tabletop landing pitch that meets the parent slope at the design path",
            27.6,
            "°",
            Quantity::Fig11TabletopLandingPitch,
            0.1,
            "",
            AGREES,
        ),
        num(
            "Fig. 11",
            "the landing surfaces end at the parent slope at",
            27.0,
            "m",
            Quantity::Fig11LandingEnd,
            1.0,
            "“x ≃ 27 m”, ±1 m",
            AGREES,
        ),
        num(
            "Fig. 11(b)",
            "tabletop soft only from the knuckle to",
            22.0,
            "m",
            Quantity::Fig11TabletopSoftUntil,
            0.5,
            "figure reading ±0.5 m",
            AGREES,
        ),
        num(
            "Fig. 11(b)",
            "tabletop EFH at x = 30 m (Eq. 16 on its landing line extended)",
            2.4,
            "m",
            Quantity::Fig11TabletopEfhAt { x_m: 30.0 },
            0.1,
            "“about 2.4 m”, ±0.1 m",
            disagrees(
                "Eq. 16 with the caption's tabletop (H = 1.5 m, D = 30 ft, the landing pitch of the first row, θT = \
                 13°) gives the model value; the ≈2.4 m is a figure reading",
            ),
        ),
        num(
            "Fig. 11",
            "the constant-EFH surface reaches the 30° limit at",
            23.0,
            "m",
            Quantity::Fig11EfhSurfaceEnd,
            1.0,
            "",
            AGREES,
        ),
    ]
}

/// Fig. 11: the snow of both jumps, and the EFH with drag.
fn fig11_snow_and_drag() -> Vec<Claim> {
    vec![
        num(
            "Fig. 11",
            "snow per metre of width of the landing, tabletop (lip to where it meets the parent slope)",
            72.3,
            "m²",
            Quantity::Fig11TabletopLandingSnow,
            3.6,
            "±5 %: the paper does not say where its parent line runs under the lip (here Table II's geometry)",
            AGREES,
        ),
        num(
            "Fig. 11",
            "snow per metre of width of the landing, constant-EFH jump (lip to the end of the bucket)",
            76.2,
            "m²",
            Quantity::Fig11ConstantLandingSnow,
            3.8,
            "",
            disagrees(
                "the model's bucket starts at the design landing and is sized to keep N/(mg) under 3 g at a \
                 conservative speed; the paper says neither how its bucket is sized nor where its integration ends; \
                 the ordering (the constant-EFH jump costs more snow than the tabletop) agrees",
            ),
        ),
        num(
            "Fig. 11(b)",
            "largest EFH with drag on the constant-EFH surface, edge to end (“modest” effect)",
            1.0,
            "m",
            Quantity::Fig11MaxEfhWithDrag,
            0.3,
            "with drag the EFH stays within 0.3 m of the design 1.0 m",
            AGREES,
        ),
    ]
}
