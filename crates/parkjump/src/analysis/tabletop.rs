//! The tabletop jump (Eqs. 15, 16; Figs. 3–4): its EFH profile, the two
//! sides of the knuckle, and the soft-landing region after it.
//!
//! The paper's *soft-landing region* is measured from the knuckle (x = D) to
//! where the EFH first exceeds the criterion after it (`conventions.md`).
//! At the knuckle the EFH jumps: the deck side (x → D⁻, the paper's "EFH at
//! the knuckle") lands flat on the deck, the landing side (x → D⁺) on the
//! slope.

use serde::Serialize;

use super::landing::{efh_at, efh_profile, EfhProfile, LandingOptions};
use crate::conditions::Conditions;
use crate::error::{finite, Error, Result};
use crate::impact;
use crate::motion::flight::{fly, Launch};
use crate::numerics::root::brent;
use crate::surfaces::{Line, Tabletop};

/// The knuckle's two sides are evaluated this far from it, m, when there is
/// no closed form (drag, or pop): close enough that the EFH differs from the
/// limit by far less than a millimetre of fall height.
pub const KNUCKLE_OFFSET_M: f64 = 1e-6;

/// Shortest deck analysed, m: with less there is no deck side of the knuckle.
pub const MIN_DECK_M: f64 = 1e-3;

/// Width to which the end of the soft-landing region is refined, m.
pub const SOFT_END_TOL_M: f64 = 1e-9;

/// EFH analysis of one tabletop for one rider.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TabletopAnalysis {
    /// Lip height H, m.
    pub lip_height_m: f64,
    /// Deck length D, m.
    pub deck_m: f64,
    /// Landing pitch θ_L, rad (positive descending; serialized as
    /// `landing_deg`, degrees, the flag's name).
    #[serde(rename = "landing_deg", serialize_with = "crate::conventions::serialize_deg")]
    pub landing_pitch_rad: f64,
    /// Takeoff angle θ_T, rad (positive rising; serialized as
    /// `takeoff_deg`, degrees, the flag's name).
    #[serde(rename = "takeoff_deg", serialize_with = "crate::conventions::serialize_deg")]
    pub takeoff_angle_rad: f64,
    /// EFH at every station from one spacing after the lip to the end of the landing.
    pub profile: EfhProfile,
    /// EFH for landing on the deck just short of the knuckle (x → D⁻), m.
    pub knuckle_efh_deck_m: f64,
    /// EFH for landing on the slope just past the knuckle (x → D⁺), m.
    pub knuckle_efh_landing_m: f64,
    /// First x after the knuckle where the EFH exceeds the criterion, m;
    /// `D` itself if it already does just past the knuckle; `None` if it
    /// stays soft over every solved station after the knuckle.
    pub soft_landing_end_x_m: Option<f64>,
    /// Soft-landing length, from the knuckle to `soft_landing_end_x_m`, m
    /// (horizontal, as the paper measures it).
    pub soft_landing_length_m: Option<f64>,
    /// Largest EFH for landing on the deck (stations before D and the
    /// deck-side knuckle value), m.
    pub deck_max_efh_m: f64,
}

/// Analyses tabletop `t` for a takeoff at `takeoff_angle_rad` (positive
/// rising) with pop `pop_m_s` (m/s) under `conditions`: [`efh_profile`] of
/// `t.profile()` from `opts.spacing_m` to the end of the landing, the knuckle
/// values (Eq. 16 when drag-free without pop; otherwise the flights landing
/// [`KNUCKLE_OFFSET_M`] either side of it), and the soft-landing region after
/// the knuckle, its end refined by a root solve (on Eq. 16 when drag-free
/// without pop, on station solves otherwise; linear interpolation between
/// stations if that fails).
///
/// # Errors
/// Invalid tabletop, deck shorter than [`MIN_DECK_M`], anything
/// [`efh_profile`] rejects, and [`Error::NoSolution`] when a side of the
/// knuckle cannot be landed on (e.g. it needs more than the speed limit).
///
/// # Example
/// ```
/// use parkjump::analysis::{landing::LandingOptions, tabletop::analyze_tabletop};
/// use parkjump::surfaces::Tabletop;
/// use parkjump::Conditions;
///
/// let t = Tabletop { lip_height_m: 1.5, deck_m: 3.0, landing_pitch_rad: 30f64.to_radians(), landing_length_x_m: 30.0 };
/// let a = analyze_tabletop(&t, 20f64.to_radians(), 0.0, &Conditions::drag_free(), &LandingOptions::default())?;
/// // Fig. 4(b), D = 3 m: about 1.6 m at the knuckle, 0.4 m after it, 1.5 m again at about 9 m.
/// assert!((a.knuckle_efh_deck_m - 1.6).abs() < 0.05 && (a.knuckle_efh_landing_m - 0.4).abs() < 0.05);
/// assert!((a.soft_landing_end_x_m.unwrap() - 9.0).abs() < 0.5);
/// # Ok::<(), parkjump::Error>(())
/// ```
pub fn analyze_tabletop(
    t: &Tabletop,
    takeoff_angle_rad: f64,
    pop_m_s: f64,
    conditions: &Conditions,
    opts: &LandingOptions,
) -> Result<TabletopAnalysis> {
    let surface = t.profile()?;
    opts.validate()?;
    if t.deck_m < MIN_DECK_M {
        return Err(Error::OutOfRange {
            field: "deck_m",
            value: t.deck_m,
            limit: format!("must be at least {MIN_DECK_M} m for a tabletop analysis (no deck, no knuckle)"),
        });
    }
    let (h, d, tl) = (t.lip_height_m, t.deck_m, t.landing_pitch_rad);
    let x_end = t.deck_m + t.landing_length_x_m;
    let profile =
        efh_profile(&surface, takeoff_angle_rad, pop_m_s, conditions, opts.spacing_m.min(x_end), x_end, opts)?;
    let closed_form = conditions.is_drag_free() && pop_m_s == 0.0;
    let (knuckle_deck, knuckle_landing) = if closed_form {
        (
            impact::tabletop_efh_eq16_deck_m(d, h, takeoff_angle_rad),
            impact::tabletop_efh_eq16_m(d, h, d, tl, takeoff_angle_rad),
        )
    } else {
        knuckle_sides_m(t, takeoff_angle_rad, pop_m_s, conditions, opts)?
    };
    let crit = opts.criterion_m;

    // Walk the stations after the knuckle from its landing side.
    let mut soft_end = None;
    let mut prev = (d, knuckle_landing);
    if knuckle_landing > crit {
        soft_end = Some(d);
    } else {
        // A station on the knuckle itself (to rounding) may land on either
        // side of it; the landing-side limit stands for it.
        for s in profile.stations.iter().filter(|s| s.x_m > d + KNUCKLE_OFFSET_M) {
            let Some(e) = s.efh_m else { break };
            if e > crit {
                let linear = prev.0 + (crit - prev.1) / (e - prev.1) * (s.x_m - prev.0);
                let refined = if closed_form {
                    let f = |x: f64| impact::tabletop_efh_eq16_m(x, h, d, tl, takeoff_angle_rad) - crit;
                    brent(f, prev.0, s.x_m, prev.1 - crit, e - crit, SOFT_END_TOL_M).ok()
                } else {
                    // Station solves; a failed one (NaN) ends the root solve.
                    let f = |x: f64| {
                        efh_at(&surface, takeoff_angle_rad, pop_m_s, conditions, x, opts)
                            .ok()
                            .and_then(|s| s.efh_m)
                            .map_or(f64::NAN, |e| e - crit)
                    };
                    let a = if prev.0 == d { d + KNUCKLE_OFFSET_M } else { prev.0 };
                    brent(f, a, s.x_m, prev.1 - crit, e - crit, opts.landing_tol_m.max(SOFT_END_TOL_M)).ok()
                };
                soft_end = Some(refined.unwrap_or(linear));
                break;
            }
            prev = (s.x_m, e);
        }
    }
    let deck_max = profile.stations.iter().filter(|s| s.x_m < d).filter_map(|s| s.efh_m).fold(knuckle_deck, f64::max);
    Ok(TabletopAnalysis {
        lip_height_m: h,
        deck_m: d,
        landing_pitch_rad: tl,
        takeoff_angle_rad,
        profile,
        knuckle_efh_deck_m: knuckle_deck,
        knuckle_efh_landing_m: knuckle_landing,
        soft_landing_end_x_m: soft_end,
        soft_landing_length_m: soft_end.map(|x| x - d),
        deck_max_efh_m: deck_max,
    })
}

/// Speeds tried, evenly from the slowest to the fastest takeoff, when
/// bracketing the flight onto the knuckle: the deck landing x grows with the
/// takeoff speed, so one sign change is expected; 64 steps put it in a
/// bracket ≤ 0.7 m/s wide at the default 40 m/s limit before Brent refines.
const KNUCKLE_SCAN_SPEEDS: usize = 64;
/// Slowest takeoff the knuckle scan tries, m/s (a rider at rest does not fly).
const KNUCKLE_SCAN_MIN_SPEED_M_S: f64 = 1e-3;
/// Length of the flat deck line the knuckle flights land on, m: longer than
/// any flight at the fastest takeoff speed (100 m/s for 30 s is 3 km).
const KNUCKLE_DECK_LINE_M: f64 = 1e4;

/// The knuckle's EFH on both sides, (deck, landing), m, from the flight that
/// lands exactly on the knuckle corner (D, −H): its impact velocity against
/// the deck (flat) and against the landing line (pitch `landing_pitch_rad`),
/// Eq. 7 both. This is the limit x → D± wherever landings either side of the
/// knuckle exist, and what Eq. 16 gives at x = D; it also exists where they
/// do not — a path shallower than the landing line at the knuckle flies over
/// a shadow of the slope, so no flight lands just after D (low takeoff
/// angles, low lips), although one lands exactly on the knuckle.
///
/// The flight is found on the deck line y = −H continued past D (where the
/// landing x grows continuously with the takeoff speed): a scan of
/// [`KNUCKLE_SCAN_SPEEDS`] speeds brackets it, Brent refines it.
fn knuckle_sides_m(
    t: &Tabletop,
    takeoff_angle_rad: f64,
    pop_m_s: f64,
    conditions: &Conditions,
    opts: &LandingOptions,
) -> Result<(f64, f64)> {
    let (h, d) = (t.lip_height_m, t.deck_m);
    let deck = Line { x0: 0.0, x1: KNUCKLE_DECK_LINE_M, y0: -h, slope: 0.0 };
    let land = |v: f64| fly(&Launch::from_lip(v, takeoff_angle_rad).with_pop(pop_m_s), conditions, &deck, &opts.flight);
    // Landing x − D; a flight that fails (e.g. runs out of time) reads as beyond.
    let miss = |v: f64| land(v).map_or(f64::INFINITY, |f| f.landing.x_m - d);
    let (lo, hi) = (KNUCKLE_SCAN_MIN_SPEED_M_S, opts.max_takeoff_speed_m_s);
    let speeds = (0..=KNUCKLE_SCAN_SPEEDS).map(|i| lo + (hi - lo) * i as f64 / KNUCKLE_SCAN_SPEEDS as f64);
    let mut prev: Option<(f64, f64)> = None;
    let mut bracket = None;
    for v in speeds {
        let m = miss(v);
        if let Some((pv, pm)) = prev.filter(|&(_, pm)| pm < 0.0 && m >= 0.0) {
            bracket = Some((pv, pm, v, m.min(KNUCKLE_DECK_LINE_M)));
            break;
        }
        prev = Some((v, m));
    }
    let Some((a, fa, b, fb)) = bracket else {
        return Err(Error::NoSolution {
            what: "EFH at the knuckle",
            reason: format!(
                "no takeoff speed between {lo} and {hi} m/s lands on the knuckle at x = {d} m; raise the \
                 fastest takeoff speed"
            ),
        });
    };
    let capped = |v: f64| miss(v).min(KNUCKLE_DECK_LINE_M);
    let v = brent(capped, a, b, fa, fb, opts.speed_tol_m_s)?;
    let f = land(v)?;
    let [vx, vy, _] = f.landing.velocity_m_s;
    let g = conditions.gravity_m_s2;
    Ok((impact::efh_m(vx, vy, 0.0, g), impact::efh_m(vx, vy, -t.landing_pitch_rad, g)))
}

/// Which tabletop dimension a sweep varies, and the unit of its values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum TabletopParameter {
    /// Lip height H, values in m.
    LipHeight,
    /// Deck length D, values in m.
    Deck,
    /// Takeoff angle θ_T, values in degrees (positive rising).
    TakeoffAngle,
    /// Landing pitch θ_L, values in degrees (positive descending).
    LandingAngle,
}

/// Analyses `base` (taking off at `takeoff_angle_rad`, no pop) once for each
/// of `values` of `parameter`, the rest held fixed, as in Figs. 3–4. Lengths
/// in m, angles in **degrees** (see [`TabletopParameter`]). Varying D keeps
/// the landing line's horizontal length, so the landing ends at D + that.
///
/// # Errors
/// A non-finite value, or the first analysis that fails ([`analyze_tabletop`]).
pub fn sweep_tabletop(
    base: &Tabletop,
    takeoff_angle_rad: f64,
    parameter: TabletopParameter,
    values: &[f64],
    conditions: &Conditions,
    opts: &LandingOptions,
) -> Result<Vec<TabletopAnalysis>> {
    values
        .iter()
        .map(|&v| {
            finite("sweep value", v)?;
            let (mut t, mut tt) = (*base, takeoff_angle_rad);
            match parameter {
                TabletopParameter::LipHeight => t.lip_height_m = v,
                TabletopParameter::Deck => t.deck_m = v,
                TabletopParameter::TakeoffAngle => tt = v.to_radians(),
                TabletopParameter::LandingAngle => t.landing_pitch_rad = v.to_radians(),
            }
            analyze_tabletop(&t, tt, 0.0, conditions, opts)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::flight::{fly_numeric, FlightOptions};
    use crate::paper::{Quantity as Q, TabletopCase};
    use crate::surfaces::Profile;

    /// Figure-reading precision (conventions.md).
    const X_TOL_M: f64 = 0.5;
    const EFH_TOL_M: f64 = 0.05;

    fn table(h: f64, d: f64, tl_deg: f64) -> Tabletop {
        Tabletop { lip_height_m: h, deck_m: d, landing_pitch_rad: tl_deg.to_radians(), landing_length_x_m: 40.0 }
    }

    fn fig(h: f64, d: f64, tl_deg: f64, tt_deg: f64) -> TabletopAnalysis {
        analyze_tabletop(
            &table(h, d, tl_deg),
            tt_deg.to_radians(),
            0.0,
            &Conditions::drag_free(),
            &LandingOptions::default(),
        )
        .unwrap()
    }

    /// The paper's number for `quantity` of the tabletop (H, D, θL °, θT °),
    /// from its claims ([`crate::paper`]).
    fn paper(quantity: fn(TabletopCase) -> Q, h: f64, d: f64, tl_deg: f64, tt_deg: f64) -> f64 {
        crate::paper::paper_number(&quantity(TabletopCase::from_deg(h, d, tl_deg, tt_deg)))
    }

    fn near(got: f64, paper: f64, tol: f64, what: &str) {
        assert!((got - paper).abs() <= tol, "{what}: computed {got:.3}, paper {paper}");
    }

    fn end(a: &TabletopAnalysis) -> f64 {
        a.soft_landing_end_x_m.unwrap()
    }

    #[test]
    fn fig3a_lip_height() {
        // θT = 20°, D = 6.1 m, θL = 30°.
        let low = fig(1.0, 6.1, 30.0, 20.0);
        // "For H = 1.0 m the EFH for landing on the deck is below 1.5 m for the
        // entire deck length" — 1.38 m at the knuckle.
        assert!(low.deck_max_efh_m < 1.5, "{}", low.deck_max_efh_m);
        // "... increasing to 1.5 m at a distance of about 16 m" — 16.00 m;
        // "a 10 m long soft-landing region" — 9.90 m.
        near(end(&low), paper(Q::TabletopSoftLandingEnd, 1.0, 6.1, 30.0, 20.0), X_TOL_M, "H = 1.0 end");
        near(
            low.soft_landing_length_m.unwrap(),
            paper(Q::TabletopSoftLandingLength, 1.0, 6.1, 30.0, 20.0),
            X_TOL_M,
            "H = 1.0 soft length",
        );
        // "drops rapidly ... after the deck": 0.03 m just past the knuckle.
        assert!(low.knuckle_efh_landing_m < 0.1);
        let high = fig(2.0, 6.1, 30.0, 20.0);
        // "For H = 2.0 m the EFH exceeds 1.5 m for the entire length of the deck"
        // (it starts at H = 2.0 m at the lip).
        let deck: Vec<f64> = high.profile.stations.iter().filter(|s| s.x_m < 6.1).map(|s| s.efh_m.unwrap()).collect();
        assert!(deck.iter().all(|&e| e > 1.5));
        assert!(high.knuckle_efh_landing_m < 1.5, "acceptable after the knuckle");
        // "increasing quickly again to 1.5 m at about 13 m" — 13.12 m; "about 7 m" — 7.02 m.
        near(end(&high), paper(Q::TabletopSoftLandingEnd, 2.0, 6.1, 30.0, 20.0), X_TOL_M, "H = 2.0 end");
        near(
            high.soft_landing_length_m.unwrap(),
            paper(Q::TabletopSoftLandingLength, 2.0, 6.1, 30.0, 20.0),
            X_TOL_M,
            "H = 2.0 soft length",
        );
    }

    #[test]
    fn fig3b_takeoff_angle() {
        // H = 1.5 m, D = 6.1 m, θL = 30°.
        for tt in [10.0, 30.0] {
            let a = fig(1.5, 6.1, 30.0, tt);
            // "in both takeoff angle cases the EFH for landing on the deck exceeds
            // 1.5 m the entire length of the deck" (H = 1.5 at the lip, rising).
            assert!(a.profile.stations.iter().filter(|s| s.x_m < 6.1).all(|s| s.efh_m.unwrap() > 1.5));
        }
        let t10 = fig(1.5, 6.1, 30.0, 10.0);
        // "drops to a very small value" — 0.02 m; "1.5 m again at about 18 m" —
        // 18.20 m; "fairly long, ~12 m" — 12.10 m.
        assert!(t10.knuckle_efh_landing_m < 0.05);
        near(end(&t10), paper(Q::TabletopSoftLandingEnd, 1.5, 6.1, 30.0, 10.0), X_TOL_M, "θT = 10° end");
        near(
            t10.soft_landing_length_m.unwrap(),
            paper(Q::TabletopSoftLandingLength, 1.5, 6.1, 30.0, 10.0),
            X_TOL_M,
            "θT = 10° soft length",
        );
        let t30 = fig(1.5, 6.1, 30.0, 30.0);
        // "rises quickly along the deck" — to 2.12 m; "1.5 m again at about 12 m" —
        // 11.88 m; "about 6 m long" — 5.78 m.
        assert!(t30.knuckle_efh_deck_m > 2.0);
        near(end(&t30), paper(Q::TabletopSoftLandingEnd, 1.5, 6.1, 30.0, 30.0), X_TOL_M, "θT = 30° end");
        near(
            t30.soft_landing_length_m.unwrap(),
            paper(Q::TabletopSoftLandingLength, 1.5, 6.1, 30.0, 30.0),
            X_TOL_M,
            "θT = 30° soft length",
        );
    }

    #[test]
    fn fig4a_landing_angle() {
        // H = 1.5 m, D = 6.1 m, θT = 20°.
        let l10 = fig(1.5, 6.1, 10.0, 20.0);
        let l30 = fig(1.5, 6.1, 30.0, 20.0);
        // "for both cases the EFH for landing on the deck rises with distance to
        // about 1.8 m at the knuckle" — 1.83 m for both.
        near(
            l10.knuckle_efh_deck_m,
            paper(Q::TabletopKnuckleEfhDeck, 1.5, 6.1, 10.0, 20.0),
            EFH_TOL_M,
            "deck at knuckle",
        );
        assert_eq!(l10.knuckle_efh_deck_m, l30.knuckle_efh_deck_m);
        // θL = 10°: "starts at about 1.1 m just after the knuckle" — 1.12 m;
        // "1.5 m at a distance of about 9 m" — 9.03 m; "only ~3 m" — 2.93 m.
        near(
            l10.knuckle_efh_landing_m,
            paper(Q::TabletopKnuckleEfhLanding, 1.5, 6.1, 10.0, 20.0),
            EFH_TOL_M,
            "θL = 10° after knuckle",
        );
        near(end(&l10), paper(Q::TabletopSoftLandingEnd, 1.5, 6.1, 10.0, 20.0), X_TOL_M, "θL = 10° end");
        near(
            l10.soft_landing_length_m.unwrap(),
            paper(Q::TabletopSoftLandingLength, 1.5, 6.1, 10.0, 20.0),
            X_TOL_M,
            "θL = 10° soft length",
        );
        // θL = 30°: "starts considerably lower" — 0.15 m; "fairly long, ~8 m" — 8.47 m.
        assert!(l30.knuckle_efh_landing_m < 0.5 * l10.knuckle_efh_landing_m);
        near(
            l30.soft_landing_length_m.unwrap(),
            paper(Q::TabletopSoftLandingLength, 1.5, 6.1, 30.0, 20.0),
            X_TOL_M,
            "θL = 30° soft length",
        );
        // "rises to 1.5 m at about 14 m": Eq. 16 gives 14.57 m, 0.07 m beyond
        // figure-reading precision; we assert the equation's value (the paper's
        // own "~8 m" soft length, 8.47 m, is consistent with 14.57 m).
        assert!((end(&l30) - paper(Q::TabletopSoftLandingEnd, 1.5, 6.1, 30.0, 20.0)).abs() > X_TOL_M);
        near(end(&l30), 14.571, 0.001, "θL = 30° end (Eq. 16)");
    }

    #[test]
    fn fig4b_deck_length() {
        // H = 1.5 m, θT = 20°, θL = 30°.
        let d3 = fig(1.5, 3.0, 30.0, 20.0);
        // "rises from 1.5 m to 1.6 m along the deck" — 1.50 → 1.61 m; "dropping
        // to about 0.4 m after the deck" — 0.40 m; "rising to 1.5 m at a distance
        // of 9 m" — 9.23 m; "about 6 m long" — 6.23 m.
        near(d3.profile.stations[0].efh_m.unwrap(), 1.5, EFH_TOL_M, "D = 3 deck start");
        near(
            d3.knuckle_efh_deck_m,
            paper(Q::TabletopKnuckleEfhDeck, 1.5, 3.0, 30.0, 20.0),
            EFH_TOL_M,
            "D = 3 knuckle deck side",
        );
        near(
            d3.knuckle_efh_landing_m,
            paper(Q::TabletopKnuckleEfhLanding, 1.5, 3.0, 30.0, 20.0),
            EFH_TOL_M,
            "D = 3 knuckle landing side",
        );
        near(end(&d3), paper(Q::TabletopSoftLandingEnd, 1.5, 3.0, 30.0, 20.0), X_TOL_M, "D = 3 end");
        near(
            d3.soft_landing_length_m.unwrap(),
            paper(Q::TabletopSoftLandingLength, 1.5, 3.0, 30.0, 20.0),
            X_TOL_M,
            "D = 3 soft length",
        );

        let d6 = fig(1.5, 6.1, 30.0, 20.0);
        // "rises to about 1.8 m at the knuckle" — 1.83 m; "about 8 m long" — 8.47 m.
        near(
            d6.knuckle_efh_deck_m,
            paper(Q::TabletopKnuckleEfhDeck, 1.5, 6.1, 30.0, 20.0),
            EFH_TOL_M,
            "D = 6.1 knuckle deck side",
        );
        near(
            d6.soft_landing_length_m.unwrap(),
            paper(Q::TabletopSoftLandingLength, 1.5, 6.1, 30.0, 20.0),
            X_TOL_M,
            "D = 6.1 soft length",
        );
        // "dropping to 0.2 m just after the knuckle": Eq. 16 gives 0.145 m
        // (0.055 m off); "rising to 1.5 m at a distance of 14 m": 14.57 m
        // (0.57 m off). Both slightly beyond figure-reading precision; the
        // equation's values are asserted.
        near(d6.knuckle_efh_landing_m, 0.1447, 1e-3, "D = 6.1 landing side (Eq. 16)");
        near(end(&d6), 14.571, 1e-3, "D = 6.1 end (Eq. 16)");

        let d9 = fig(1.5, 9.1, 30.0, 20.0);
        // "rising to 1.5 m at a distance of ~19 m" — 19.43 m; "quite long, ~10 m"
        // — 10.33 m; "significantly exceeds the USTPC criterion value" before the knuckle.
        near(end(&d9), paper(Q::TabletopSoftLandingEnd, 1.5, 9.1, 30.0, 20.0), X_TOL_M, "D = 9.1 end");
        near(
            d9.soft_landing_length_m.unwrap(),
            paper(Q::TabletopSoftLandingLength, 1.5, 9.1, 30.0, 20.0),
            X_TOL_M,
            "D = 9.1 soft length",
        );
        assert!(d9.deck_max_efh_m > 1.5);
        // "the EFH rises to about 2.2 m at the knuckle": Eq. 16's deck branch
        // gives H + D² tan²θT / (4(D tan θT + H)) = 2.07 m (0.13 m off; likely
        // read off the plotted line's top, which Eq. 16 does not reach);
        // "dropping to ~0.1 m just after the knuckle": 0.044 m. Equation values.
        near(d9.knuckle_efh_deck_m, 2.0701, 1e-3, "D = 9.1 deck side (Eq. 16)");
        near(d9.knuckle_efh_landing_m, 0.0442, 1e-3, "D = 9.1 landing side (Eq. 16)");
        // Longer decks: higher at the knuckle, softer just after it, longer soft region.
        assert!(d3.knuckle_efh_deck_m < d6.knuckle_efh_deck_m && d6.knuckle_efh_deck_m < d9.knuckle_efh_deck_m);
        assert!(d3.knuckle_efh_landing_m > d6.knuckle_efh_landing_m);
        assert!(d6.knuckle_efh_landing_m > d9.knuckle_efh_landing_m);
    }

    #[test]
    fn eq16_matches_numerical_flights() {
        // Drag-free: each station's EFH equals Eq. 16, and a *numerical*
        // (Eq. 9, C_dA = 0) flight at the station's takeoff speed lands there
        // with the same EFH, to 1e-6 m.
        let o = FlightOptions::default();
        for (h, d, tl, tt) in [(1.5, 6.1, 30.0, 20.0), (1.0, 3.0, 10.0, 30.0), (2.0, 9.1, 20.0, 10.0)] {
            let a = fig(h, d, tl, tt);
            // Fly the check over a longer landing so the last station is not its end.
            let p = Tabletop { landing_length_x_m: 45.0, ..table(h, d, tl) }.profile().unwrap();
            for s in a.profile.stations.iter().filter(|s| (s.x_m - d).abs() > 1e-9) {
                let e16 = impact::tabletop_efh_eq16_m(s.x_m, h, d, tl.to_radians(), tt.to_radians());
                let e = s.efh_m.unwrap();
                assert!((e - e16).abs() < 1e-6, "x = {}: {e} vs Eq. 16 {e16}", s.x_m);
                let launch = Launch::from_lip(s.takeoff_speed_m_s.unwrap(), tt.to_radians());
                let f = fly_numeric(&launch, &Conditions::drag_free(), &p, &o).unwrap();
                assert!((f.landing.x_m - s.x_m).abs() < 1e-6, "x = {}: numeric lands at {}", s.x_m, f.landing.x_m);
                assert!((f.landing.efh_m() - e16).abs() < 1e-6, "x = {}", s.x_m);
            }
        }
    }

    #[test]
    fn the_knuckle_flight_gives_eq16_on_both_sides() {
        // Drag-free, the flight found onto the knuckle corner gives Eq. 16's deck
        // and landing values (1e-6 m: the integrator lands within 1e-8 m).
        let o = LandingOptions::default();
        for (h, tt) in [(1.5f64, 13.0f64), (1.5, 20.0), (1.0, 13.0), (1.5, 5.0)] {
            let t = table(h, 9.1, 30.0);
            let (deck, landing) = knuckle_sides_m(&t, tt.to_radians(), 0.0, &Conditions::drag_free(), &o).unwrap();
            let deck16 = impact::tabletop_efh_eq16_deck_m(9.1, h, tt.to_radians());
            let landing16 = impact::tabletop_efh_eq16_m(9.1, h, 9.1, 30f64.to_radians(), tt.to_radians());
            assert!((deck - deck16).abs() < 1e-6 && (landing - landing16).abs() < 1e-6, "{h} {tt}: {deck} {landing}");
        }
    }

    #[test]
    fn low_takeoff_angles_and_low_lips_are_analysed_with_drag() {
        // Issue 8: at θ_T ≤ 13° (or H = 1 m) the path onto the knuckle is shallower
        // than the 30° landing, so no flight lands just past it; the knuckle values
        // come from the flight that lands on it (as `fly` finds), and EFH is finite.
        let o = LandingOptions::default();
        for (h, tt) in [(1.5f64, 13.0f64), (1.5, 10.0), (1.5, 5.0), (1.0, 13.0), (1.0, 20.0)] {
            let a = analyze_tabletop(&table(h, 9.1, 30.0), tt.to_radians(), 0.0, &Conditions::default(), &o)
                .unwrap_or_else(|e| panic!("H = {h} m, θ_T = {tt}°: {e}"));
            assert!(a.knuckle_efh_deck_m.is_finite() && a.knuckle_efh_landing_m.is_finite());
            // Drag takes off less than the ~15 % of the drag-free value (Eq. 16) at the knuckle.
            let free = impact::tabletop_efh_eq16_deck_m(9.1, h, tt.to_radians());
            assert!((a.knuckle_efh_deck_m / free - 1.0).abs() < 0.15, "{h} {tt}: {} vs {free}", a.knuckle_efh_deck_m);
        }
    }

    #[test]
    fn drag_knuckle_sides_and_soft_end_are_consistent() {
        let t = table(1.5, 9.1, 30.0);
        let o = LandingOptions::default();
        let drag = analyze_tabletop(&t, 20f64.to_radians(), 0.0, &Conditions::default(), &o).unwrap();
        let free = analyze_tabletop(&t, 20f64.to_radians(), 0.0, &Conditions::drag_free(), &o).unwrap();
        // Drag-free numerical knuckle sides agree with Eq. 16.
        let free_pop0 = analyze_tabletop(&t, 20f64.to_radians(), 1e-300, &Conditions::drag_free(), &o).unwrap();
        assert!((free_pop0.knuckle_efh_deck_m - free.knuckle_efh_deck_m).abs() < 1e-5);
        assert!((free_pop0.knuckle_efh_landing_m - free.knuckle_efh_landing_m).abs() < 1e-5);
        assert!((end(&free_pop0) - end(&free)).abs() < 1e-5, "{} vs {}", end(&free_pop0), end(&free));
        // With drag the soft end is where a station solve crosses the criterion.
        let x = end(&drag);
        let s = efh_at(&t.profile().unwrap(), 20f64.to_radians(), 0.0, &Conditions::default(), x, &o).unwrap();
        assert!((s.efh_m.unwrap() - 1.5).abs() < 1e-6, "{:?}", s.efh_m);
        // Drag changes the numbers by the ~10 % the paper quotes, not more.
        assert!((drag.knuckle_efh_deck_m / free.knuckle_efh_deck_m - 1.0).abs() < 0.15);
        assert!((end(&drag) / end(&free) - 1.0).abs() < 0.15);
    }

    #[test]
    fn sweeps_vary_one_thing() {
        let base = table(1.5, 6.1, 30.0);
        let c = Conditions::drag_free();
        let o = LandingOptions { spacing_m: 0.5, ..LandingOptions::default() };
        let tt = 20f64.to_radians();
        let by_h = sweep_tabletop(&base, tt, TabletopParameter::LipHeight, &[1.0, 2.0], &c, &o).unwrap();
        near(end(&by_h[0]), paper(Q::TabletopSoftLandingEnd, 1.0, 6.1, 30.0, 20.0), X_TOL_M, "sweep H = 1");
        near(end(&by_h[1]), paper(Q::TabletopSoftLandingEnd, 2.0, 6.1, 30.0, 20.0), X_TOL_M, "sweep H = 2");
        let by_t = sweep_tabletop(&base, tt, TabletopParameter::TakeoffAngle, &[10.0, 30.0], &c, &o).unwrap();
        assert!((by_t[0].takeoff_angle_rad.to_degrees() - 10.0).abs() < 1e-12);
        near(end(&by_t[0]), paper(Q::TabletopSoftLandingEnd, 1.5, 6.1, 30.0, 10.0), X_TOL_M, "sweep θT = 10");
        let by_l = sweep_tabletop(&base, tt, TabletopParameter::LandingAngle, &[10.0], &c, &o).unwrap();
        near(end(&by_l[0]), paper(Q::TabletopSoftLandingEnd, 1.5, 6.1, 10.0, 20.0), X_TOL_M, "sweep θL = 10");
        let by_d = sweep_tabletop(&base, tt, TabletopParameter::Deck, &[3.0, 9.1], &c, &o).unwrap();
        near(end(&by_d[1]), paper(Q::TabletopSoftLandingEnd, 1.5, 9.1, 30.0, 20.0), X_TOL_M, "sweep D = 9.1");
        assert_eq!(by_d[1].profile.stations.last().unwrap().x_m, 49.1);
        assert!(sweep_tabletop(&base, tt, TabletopParameter::Deck, &[f64::NAN], &c, &o).is_err());
        assert!(sweep_tabletop(&base, tt, TabletopParameter::Deck, &[0.0], &c, &o).is_err());
        assert!(sweep_tabletop(&base, tt, TabletopParameter::LandingAngle, &[95.0], &c, &o).is_err());
        assert!(sweep_tabletop(&base, tt, TabletopParameter::LipHeight, &[], &c, &o).unwrap().is_empty());
    }

    #[test]
    fn soft_zone_after_the_knuckle_starts_at_it() {
        let a = fig(1.5, 6.1, 30.0, 20.0);
        let z = a.profile.soft_zones.iter().find(|z| z.end_x_m > 6.1).unwrap();
        assert!((z.start_x_m - 6.1).abs() < 1e-9, "{z:?}");
        assert!((z.end_x_m - end(&a)).abs() < 0.01, "{z:?} vs {}", end(&a));
        let p = table(1.5, 6.1, 30.0).profile().unwrap();
        assert_eq!(p.breakpoints_m(), vec![6.1]);
    }
}
