//! Fig. 11: a designed constant-EFH jump against a standard tabletop on the
//! same takeoff, slope and design speed.
//!
//! The tabletop (lip frame) has a deck at y = −H for 0 ≤ x < D and a landing
//! line from the knuckle (D, −H) whose pitch is chosen so that it meets the
//! parent ground where the maximum-design-speed path does (Fig. 11 caption).
//! EFH is the drag-free Eq. 14 value for a landing at each x (on the deck the
//! deck-side value, `conventions.md`).

use crate::design::jump::{efh_at_m, JumpDesign};
use crate::design::MAX_LANDING_X_M;
use crate::error::{positive, Error, Result};
use crate::numerics::bracket::first_root;
use crate::numerics::quadrature::simpson;
use crate::surfaces::Profile;
use serde::Serialize;

/// Spacing of the EFH comparison stations, m.
const STATION_M: f64 = 0.1;

/// The tabletop to compare with.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TabletopSpec {
    /// H: lip above the deck, m (Fig. 11: 1.5).
    pub lip_height_m: f64,
    /// D: deck length, m (Fig. 11: 30 ft = 9.144 m).
    pub deck_m: f64,
    /// EFH criterion, m (USTPC: 1.5).
    pub criterion_m: f64,
}

impl Default for TabletopSpec {
    fn default() -> Self {
        Self { lip_height_m: 1.5, deck_m: 9.144, criterion_m: 1.5 }
    }
}

/// EFH at one landing x from the lip.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ComparisonRow {
    /// Landing x from the lip, m.
    pub x_from_lip_m: f64,
    /// On the constant-EFH design, m (`None` before its edge).
    pub efh_constant_m: Option<f64>,
    /// On the tabletop, m.
    pub efh_tabletop_m: f64,
}

/// The result of [`compare_with_tabletop`].
#[derive(Debug, Clone, Serialize)]
pub struct Comparison {
    /// Tabletop landing pitch, rad (positive descending).
    pub tabletop_landing_pitch_rad: f64,
    /// Where the design path meets the ground, from the lip, m (end of the tabletop).
    pub design_path_ground_x_m: f64,
    /// EFH every 0.1 m from the lip to the design-path ground point.
    pub rows: Vec<ComparisonRow>,
    /// Snow per metre of width of the whole constant-EFH jump (to the end of its bucket), m².
    pub constant_snow_area_m2: f64,
    /// The same without the bucket: to where its straight continuation meets the ground, m².
    pub constant_snow_area_to_ground_m2: f64,
    /// Snow of the tabletop jump (same transition and takeoff) to where its landing meets the ground, m².
    pub tabletop_snow_area_m2: f64,
    /// Snow under the transition and takeoff alone (shared by both jumps), m² per metre of width.
    pub takeoff_snow_area_m2: f64,
    /// First x beyond the constant-EFH edge where its EFH exceeds the criterion, m (`None`: never).
    pub constant_exceeds_criterion_from_m: Option<f64>,
    /// x-intervals (from the lip) where the tabletop's EFH is at most the criterion, m.
    pub tabletop_under_criterion_m: Vec<(f64, f64)>,
}

/// Where the design-path search starts, m from the lip (the path starts on the lip).
const PATH_START_X_M: f64 = 1e-6;
/// Scan step for the design path's ground crossing, m (finer than any park feature).
const SCAN_STEP_M: f64 = 0.5;
/// Root tolerance in x, m.
const X_TOL_M: f64 = 1e-10;

/// Compares `design` with a tabletop on its takeoff (Fig. 11).
///
/// # Errors
/// Non-positive H or D or criterion ([`Error::OutOfRange`]); a deck that does not
/// reach the design path's ground point, or lies below the ground
/// ([`Error::TabletopDoesNotFit`]).
pub fn compare_with_tabletop(design: &JumpDesign, tabletop: &TabletopSpec) -> Result<Comparison> {
    let (hh, dd) =
        (positive("tabletop lip_height_m", tabletop.lip_height_m)?, positive("tabletop deck_m", tabletop.deck_m)?);
    positive("criterion_m", tabletop.criterion_m)?;
    let (lx, ly) = design.lip_m;
    let theta = design.takeoff_angle_rad;
    let v = design.design_speed_m_s;
    let g = design.gravity_m_s2;
    let ground = |x: f64| design.ground_y_m(lx + x) - ly;
    let path = |x: f64| x * theta.tan() - g * x * x / (2.0 * v * v * theta.cos().powi(2));
    let gap = |x: f64| path(x) - ground(x);
    let xg =
        first_root(gap, PATH_START_X_M, MAX_LANDING_X_M, SCAN_STEP_M, X_TOL_M)?.ok_or(Error::NoSolutionInBracket {
            what: "crossing of the parent ground by the design path",
            field: "efh_m",
            low: PATH_START_X_M,
            high: MAX_LANDING_X_M,
            unit: "m from the lip",
            goal: String::new(),
        })?;
    if xg <= dd || -hh <= ground(dd) {
        return Err(Error::TabletopDoesNotFit { lip_height_m: hh, deck_m: dd, ground_x_from_lip_m: xg });
    }
    let pitch = ((-hh - ground(xg)) / (xg - dd)).atan();
    let tt = |x: f64| if x < dd { -hh } else { -hh - pitch.tan() * (x - dd) };
    let tt_slope = |x: f64| if x < dd { 0.0 } else { -pitch.tan() };
    let n = (xg / STATION_M).floor() as usize;
    let rows: Vec<ComparisonRow> = (1..=n)
        .map(|i| {
            let x = i as f64 * STATION_M;
            let c = (x >= design.efh_edge_x_from_lip_m).then(|| efh_at_m(design, x)).flatten();
            let t = crate::impact::efh_eq14_m(x, tt(x), tt_slope(x), theta).unwrap_or(f64::NAN);
            ComparisonRow { x_from_lip_m: x, efh_constant_m: c, efh_tabletop_m: t }
        })
        .collect();
    let crit = tabletop.criterion_m;
    let constant_exceeds = rows.iter().find(|r| r.efh_constant_m.is_some_and(|e| e > crit)).map(|r| r.x_from_lip_m);
    let mut under = Vec::new();
    let mut open: Option<f64> = None;
    for r in &rows {
        match (r.efh_tabletop_m <= crit, open) {
            (true, None) => open = Some(r.x_from_lip_m),
            (false, Some(s)) => {
                under.push((s, r.x_from_lip_m - STATION_M));
                open = None;
            }
            _ => {}
        }
    }
    if let (Some(s), Some(r)) = (open, rows.last()) {
        under.push((s, r.x_from_lip_m));
    }
    // Snow: the shared transition and takeoff, then each landing.
    let takeoff = simpson(|x| design.snow_depth_m(x), design.transition_start_x_m, lx);
    let tabletop_area = takeoff + simpson(|x| tt(x) - ground(x), 0.0, xg);
    let land = &design.landing_from_lip;
    let (bs, corner) = (design.bucket_start_x_from_lip_m, design.bucket_corner_x_from_lip_m);
    let y_bs = land.height_m(bs);
    let s_bs = -design.continuation_pitch_rad.tan();
    let line = |x: f64| if x <= bs { land.height_m(x) } else { y_bs + s_bs * (x - bs) };
    let mut knots = [0.0, design.efh_edge_x_from_lip_m, design.efh_end_x_from_lip_m, bs, corner];
    knots.sort_by(f64::total_cmp);
    let to_ground = takeoff + knots.windows(2).map(|w| simpson(|x| line(x) - ground(x), w[0], w[1])).sum::<f64>();
    Ok(Comparison {
        tabletop_landing_pitch_rad: pitch,
        design_path_ground_x_m: xg,
        rows,
        constant_snow_area_m2: design.snow_area_m2,
        constant_snow_area_to_ground_m2: to_ground,
        tabletop_snow_area_m2: tabletop_area,
        takeoff_snow_area_m2: takeoff,
        constant_exceeds_criterion_from_m: constant_exceeds,
        tabletop_under_criterion_m: under,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::jump::{design_jump, JumpSpec, LandingRule};
    use crate::Conditions;

    #[test]
    fn fig_11_tabletop_vs_constant_efh() {
        let spec = JumpSpec {
            takeoff_angle_rad: 13f64.to_radians(),
            takeoff_length_m: Some(4.0),
            cda_range_m2: (0.557, 0.836),
            rider: Conditions { air_density_kg_m3: 0.928, ..Conditions::default() },
            landing_rule: LandingRule::BuildableLineToDesignPath,
            design_speed_override_m_s: Some(15.0),
            ..JumpSpec::default()
        };
        let d = design_jump(&spec).unwrap();
        let c = compare_with_tabletop(&d, &TabletopSpec::default()).unwrap();
        let spec_a = JumpSpec { landing_rule: LandingRule::EfhToDesignPath, ..spec.clone() };
        let da = design_jump(&spec_a).unwrap();
        let ca = compare_with_tabletop(&da, &TabletopSpec::default()).unwrap();
        use crate::paper::{paper_number, Quantity};
        // Fig. 11 caption: landing pitch 27.6° to meet the ground at the design path.
        let pitch_deg = paper_number(&Quantity::Fig11TabletopLandingPitch);
        assert!((c.tabletop_landing_pitch_rad.to_degrees() - pitch_deg).abs() < 0.1);
        // "The landing surfaces end … when intersecting with the parent slope at x ≈ 27 m".
        let end_x = paper_number(&Quantity::Fig11LandingEnd);
        assert!((c.design_path_ground_x_m - end_x).abs() < 1.0, "{}", c.design_path_ground_x_m);
        // The tabletop is under 1.5 m only between the knuckle (9.1 m) and ≈ 22 m.
        assert_eq!(c.tabletop_under_criterion_m.len(), 1);
        let (a, b) = c.tabletop_under_criterion_m[0];
        assert!((a - 9.15).abs() < 0.2 && (b - paper_number(&Quantity::Fig11TabletopSoftUntil)).abs() < 0.5, "{a} {b}");
        // The buildable-line rule (Fig. 11b): the member whose 30° line carries the
        // design landing ends at x = 23.6 m (paper: "≈ 23 m"), the bucket starts
        // where the design path lands (26.6 m), and the EFH rises along the straight
        // part to exceed 1.5 m from 26.8 m (paper: "after ≈ 27 m"). Until issue 8.6
        // the search for this member started at the lip, where the 30° line leaves
        // no room for a bucket, missed the bracket and silently built rule A (the
        // member at 30° on the design path, ending at 25.2 m, EFH h to x_L).
        assert_eq!(d.surface_choice, crate::design::jump::SurfaceChoice::BuildableLine);
        assert!((d.efh_end_x_from_lip_m - 23.57).abs() < 0.05, "{}", d.efh_end_x_from_lip_m);
        assert!((d.bucket_start_x_from_lip_m - d.jump_length_m).abs() < 1e-6);
        let exceeds = c.constant_exceeds_criterion_from_m.expect("EFH rises above 1.5 m on the straight part");
        assert!((exceeds - 27.0).abs() < 0.5, "{exceeds}");
        assert!((da.efh_end_x_from_lip_m - 25.22).abs() < 0.05, "{}", da.efh_end_x_from_lip_m);
        assert!(ca.constant_exceeds_criterion_from_m.is_none());
        // Snow per metre of width: the model gives ≈ 98.7 m² (buildable line, to the
        // bucket end), ≈ 107 m² (rule A) and ≈ 91 m² (tabletop), against the paper's
        // 76.2 and 72.3. All include the transition and the 4 m takeoff from the
        // transition start; the paper's integration range is not stated (likely the
        // landing alone). The ordering and the "small extra cost" (here +8.7 %,
        // paper +5 %) are what the model supports.
        assert!(c.constant_snow_area_m2 > c.tabletop_snow_area_m2);
        assert!((c.tabletop_snow_area_m2 - 90.8).abs() < 0.5 && (c.constant_snow_area_m2 - 98.7).abs() < 0.5);
        assert!((ca.constant_snow_area_m2 - 107.2).abs() < 0.5);
    }
}
